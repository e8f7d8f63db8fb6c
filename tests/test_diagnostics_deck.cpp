// The [diagnostics] deck section: defaults from the object named `projectile`, overrides, the
// resolved echo reloading to the same controls, and errors naming key, value and range.
#include <gtest/gtest.h>

#include <sstream>
#include <string>

#include "setup/deck.hpp"

namespace crater {
namespace {

const std::string kMeshAndMaterials = R"([problem]
geometry = "axisymmetric"
[mesh]
x = { lo = 0.0, hi = 1.0e-3, cell_size = 50.0e-6 }
y = { lo = -1.0e-3, hi = 0.6e-3, cell_size = 40.0e-6 }
[time]
end = 1e-7
[materials.steel]
eos = "ideal_gas"
[materials.graphite]
eos = "ideal_gas"
[objects.plate]
shape = "layer"
material = "graphite"
y = [-1.0e-3, 0.0]
density = 2.0
)";

const std::string kProjectile = R"([objects.projectile]
shape = "sphere"
material = "steel"
center = [0.0, 0.25e-3]
radius = 0.2e-3
density = 8.0
)";

std::vector<std::string> errors_of(const std::string& deck,
                                   const std::vector<std::string>& sets = {}) {
  try {
    (void)parse_deck(deck, sets, "deck.toml");
  } catch (const DeckError& e) {
    return e.messages;
  }
  ADD_FAILURE() << "deck was accepted";
  return {};
}

void expect_error(const std::string& deck, const std::vector<std::string>& sets,
                  const std::vector<std::string>& fragments) {
  const auto msgs = errors_of(deck, sets);
  ASSERT_EQ(msgs.size(), 1u) << (msgs.empty() ? "" : msgs[0]);
  for (const auto& f : fragments) EXPECT_NE(msgs[0].find(f), std::string::npos) << msgs[0];
}

Problem reload(const Problem& p) {
  std::ostringstream os;
  os << p.resolved;
  return parse_deck(os.str(), {}, "resolved.toml");
}

std::vector<std::string> names(const Problem& p, const std::vector<int>& mats) {
  std::vector<std::string> out;
  for (int m : mats) out.push_back(p.materials[static_cast<std::size_t>(m)].name);
  return out;
}

// The resolved deck lists materials sorted by name, so indices may differ: compare names.
void expect_same(const Problem& a, const Problem& b) {
  const auto &da = a.diagnostics, &db = b.diagnostics;
  EXPECT_EQ(da.enabled, db.enabled);
  EXPECT_EQ(names(a, da.projectile_materials), names(b, db.projectile_materials));
  EXPECT_EQ(names(a, da.target_materials), names(b, db.target_materials));
  EXPECT_EQ(da.surface, db.surface);
  EXPECT_EQ(da.projectile_diameter, db.projectile_diameter);
  EXPECT_EQ(da.fraction_threshold, db.fraction_threshold);
  EXPECT_EQ(da.outline_fraction, db.outline_fraction);
  EXPECT_EQ(da.crater_min_depth, db.crater_min_depth);
}

TEST(DiagnosticsDeck, DefaultsComeFromTheProjectileObject) {
  const Problem p = parse_deck(kMeshAndMaterials + kProjectile, {}, "deck.toml");
  const auto& d = p.diagnostics;
  EXPECT_TRUE(d.enabled);
  EXPECT_EQ(d.projectile_materials, std::vector<int>{1});  // steel
  EXPECT_EQ(d.target_materials, std::vector<int>{2});      // graphite
  EXPECT_EQ(d.surface, 0.0);
  EXPECT_DOUBLE_EQ(d.projectile_diameter, 0.4e-3);
  EXPECT_EQ(d.fraction_threshold, 0.5);
  EXPECT_EQ(d.outline_fraction, 0.5);
  EXPECT_NEAR(d.crater_min_depth, 40e-6, 1e-18);  // one cell of y at the surface
  const auto* echo = p.resolved["diagnostics"].as_table();
  ASSERT_TRUE(echo);
  EXPECT_EQ((*echo)["projectile_materials"][0].value_or(std::string()), "steel");
  EXPECT_EQ((*echo)["target_materials"][0].value_or(std::string()), "graphite");
  expect_same(reload(p), p);
}

TEST(DiagnosticsDeck, NoProjectileNoSectionMeansOff) {
  const Problem p = parse_deck(kMeshAndMaterials, {}, "deck.toml");
  EXPECT_FALSE(p.diagnostics.enabled);
  EXPECT_FALSE(reload(p).diagnostics.enabled);
}

TEST(DiagnosticsDeck, SectionOverridesTheDefaults) {
  const Problem p =
      parse_deck(kMeshAndMaterials,
                 {"diagnostics.projectile_materials=[\"graphite\"]",
                  "diagnostics.target_materials=[\"steel\"]", "diagnostics.surface=-1e-4",
                  "diagnostics.projectile_diameter=3e-4", "diagnostics.fraction_threshold=0.3",
                  "diagnostics.outline_fraction=0.4", "diagnostics.crater_min_depth=1e-5"},
                 "deck.toml");
  const auto& d = p.diagnostics;
  EXPECT_TRUE(d.enabled);  // projectile_materials given: on without a projectile object
  EXPECT_EQ(d.projectile_materials, std::vector<int>{2});
  EXPECT_EQ(d.target_materials, std::vector<int>{1});
  EXPECT_EQ(d.surface, -1e-4);
  EXPECT_EQ(d.projectile_diameter, 3e-4);
  EXPECT_EQ(d.fraction_threshold, 0.3);
  EXPECT_EQ(d.outline_fraction, 0.4);
  EXPECT_EQ(d.crater_min_depth, 1e-5);
  expect_same(reload(p), p);
  // Switched off explicitly despite the projectile object.
  EXPECT_FALSE(
      parse_deck(kMeshAndMaterials + kProjectile, {"diagnostics.enabled=false"}, "deck.toml")
          .diagnostics.enabled);
}

TEST(DiagnosticsDeck, ErrorsNameKeyValueAndRange) {
  const std::string deck = kMeshAndMaterials + kProjectile;
  expect_error(deck, {"diagnostics.fraction_threshold=1.5"},
               {"diagnostics.fraction_threshold = 1.5", "out of range", "(0, 1)"});
  expect_error(deck, {"diagnostics.crater_min_depth=-1.0"},
               {"diagnostics.crater_min_depth = -1.0", "[0, inf)"});
  expect_error(deck, {"diagnostics.surface=0.7e-3"},
               {"diagnostics.surface = 0.000699", "out of range", "[-0.001, 0.0006]"});
  expect_error(deck, {"diagnostics.projectile_materials=[\"tin\"]"},
               {"diagnostics.projectile_materials = [ 'tin' ]", "\"tin\"", "steel, graphite"});
  expect_error(deck, {"diagnostics.projectile_materials=[\"void\"]"}, {"not a non-void"});
  expect_error(deck, {"diagnostics.projectile_materials=[]"}, {"non-empty array"});
  expect_error(deck, {"diagnostics.target_materials=[\"steel\"]"},
               {"diagnostics.target_materials", "\"steel\" is also a projectile material"});
  expect_error(deck, {"diagnostics.colour=1"}, {"diagnostics.colour = 1", "unknown key"});
  expect_error(kMeshAndMaterials, {"diagnostics.enabled=true"},
               {"diagnostics.projectile_materials: required key is missing", "projectile"});
  expect_error(kMeshAndMaterials, {"diagnostics.projectile_materials=[\"steel\"]"},
               {"diagnostics.projectile_diameter: required key is missing", "(0, inf)"});
  // A projectile whose shape has no diameter needs one given.
  expect_error(kMeshAndMaterials +
                   "[objects.projectile]\nshape = \"layer\"\nmaterial = \"steel\"\n"
                   "y = [0.1e-3, 0.2e-3]\ndensity = 8.0\n",
               {}, {"diagnostics.projectile_diameter", "not a sphere"});
}

}  // namespace
}  // namespace crater
