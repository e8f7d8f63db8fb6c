// Deck validation: every class of error names the full dotted key, the value and what is
// allowed, with the deck line; all errors are collected before reporting.
#include <gtest/gtest.h>

#include <string>

#include "setup/deck.hpp"

namespace {

const std::string kBase = R"([mesh]
x = { lo = 0.0, hi = 1.0, cells = 10 }
y = { lo = 0.0, hi = 0.5, cells = 5 }
[time]
end = 0.1
[materials.gas]
eos = "ideal_gas"
[objects.all]
shape = "box"
material = "gas"
x = [0.0, 1.0]
y = [0.0, 0.5]
)";

// The messages of the DeckError a deck raises (fails the test if it raises none).
std::vector<std::string> errors_of(const std::string& deck,
                                   const std::vector<std::string>& sets = {}) {
  try {
    (void)crater::parse_deck(deck, sets, "deck.toml");
  } catch (const crater::DeckError& e) {
    return e.messages;
  }
  ADD_FAILURE() << "deck was accepted";
  return {};
}

// The single error of a deck, checked to contain every fragment.
void expect_error(const std::string& deck, const std::vector<std::string>& fragments,
                  const std::vector<std::string>& sets = {}) {
  const auto msgs = errors_of(deck, sets);
  ASSERT_EQ(msgs.size(), 1u) << (msgs.empty() ? "" : msgs[0]);
  for (const auto& f : fragments) EXPECT_NE(msgs[0].find(f), std::string::npos) << msgs[0];
}

TEST(DeckErrors, UnknownKeyNamesKeyValueLineAndAllowedSet) {
  expect_error(kBase + "[numerics]\nq_quadratc = 1.0\n",
               {"deck.toml:14:1", "numerics.q_quadratc = 1.0", "unknown key", "q_quadratic"});
  expect_error(kBase + "[diagnostix]\n", {"diagnostix", "unknown key", "objects"});
  // Keys of another shape are unknown for this one.
  expect_error(kBase + "radius = 0.1\n", {"objects.all.radius = 0.1", "unknown key"});
}

TEST(DeckErrors, WrongType) {
  expect_error(kBase + "[output]\nsnapshots = \"yes\"\n",
               {"deck.toml:14:", "output.snapshots = \"yes\"", "expected a boolean", "string"});
  expect_error(kBase + "density = [1.0]\n",
               {"objects.all.density = [ 1.0 ]", "expected a number", "array"});
  expect_error(kBase + "velocity = [1.0, \"a\"]\n",
               {"objects.all.velocity", "expected an array of two numbers"});
}

TEST(DeckErrors, OutOfRangeGivesAllowedRange) {
  expect_error(kBase + "[numerics]\nvf_min = 0.5\n",
               {"deck.toml:14:", "numerics.vf_min = 0.5", "out of range", "[0, 0.1]"});
  expect_error(kBase + "[numerics]\nrho_min_fraction = -1e-3\n",
               {"deck.toml:14:", "numerics.rho_min_fraction = -0.001", "out of range", "[0, 0.1]"});
  expect_error(kBase + "[numerics]\nheat_linear = -0.1\n",
               {"deck.toml:14:", "numerics.heat_linear = -0.1", "out of range", "[0, 2]"});
  expect_error(kBase + "[numerics]\nheat_quadratic = 3.0\n",
               {"deck.toml:14:", "numerics.heat_quadratic = 3.0", "out of range", "[0, 2]"});
  std::string deck = kBase;
  deck.replace(deck.find("end = 0.1"), 9, "end = 0.1\ncfl = 1.5");
  expect_error(deck, {"deck.toml:6:", "time.cfl = 1.5", "(0, 1]"});
  deck = kBase;
  deck.replace(deck.find("cells = 10"), 10, "cells = 0");
  expect_error(deck, {"deck.toml:2:", "mesh.x.cells = 0", "[1, 1000000]"});
  expect_error(kBase, {"materials.gas.gamma = 1.0", "(1, inf)"}, {"materials.gas.gamma=1.0"});
}

TEST(DeckErrors, MissingRequired) {
  std::string deck = kBase;
  deck.replace(deck.find("end = 0.1"), 9, "cfl = 0.5");
  expect_error(deck, {"time.end", "required key is missing"});
  deck = kBase;
  deck.replace(deck.find("shape = \"box\"\n"), 14, "");
  expect_error(deck, {"objects.all.shape", "required key is missing", "sphere"});
  deck = kBase;
  deck.replace(deck.find("hi = 1.0, "), 10, "");
  expect_error(deck, {"deck.toml:2:", "mesh.x.hi: required key is missing"});
  deck = kBase;
  deck.replace(deck.find(", cells = 10"), 12, "");
  expect_error(deck, {"mesh.x: required key is missing: cells"});
}

// Slip needs to know which side is the projectile's (kBase has no object named projectile).
TEST(DeckErrors, ProjectileSlipWithoutAProjectile) {
  expect_error(
      kBase + "[numerics]\nprojectile_slip = true\n",
      {"numerics.projectile_slip = true", "projectile", "diagnostics.projectile_materials"});
}

// The free slip accelerates the relative velocity that projectile_slip carries.
TEST(DeckErrors, FreeSlipNeedsProjectileSlip) {
  expect_error(kBase + "[numerics]\nslip_acceleration = \"free\"\n",
               {"numerics.slip_acceleration = \"free\"", "numerics.projectile_slip = true"});
  expect_error(kBase + "[numerics]\nslip_acceleration = \"frictionless\"\n",
               {"numerics.slip_acceleration", "frictionless", "shared", "free"});
  expect_error(kBase + "[numerics]\nslip_friction = 0.2\n",
               {"numerics.slip_friction > 0", "numerics.slip_acceleration = \"free\""});
  expect_error(kBase + "[numerics]\nslip_friction = 3.0\n", {"numerics.slip_friction", "3"});
}

TEST(DeckErrors, UnknownMaterialListsTheDefinedOnes) {
  std::string deck = kBase;
  deck.replace(deck.find("material = \"gas\""), 16, "material = \"steel\"");
  expect_error(
      deck, {"deck.toml:10:", "objects.all.material = \"steel\"", "unknown material", "void, gas"});
  expect_error(kBase + "[materials.void]\neos = \"ideal_gas\"\n", {"materials.void", "reserved"});
  expect_error(kBase + "[materials.Bad]\neos = \"ideal_gas\"\n", {"materials.Bad", "a-z"});
  expect_error(kBase + "[materials.x]\neos = \"perfect_gas\"\n",
               {"materials.x.eos = \"perfect_gas\"", "ideal_gas, stiffened_gas"});
}

TEST(DeckErrors, BadSet) {
  expect_error(kBase, {"--set time.end", "expected dotted.key=value"}, {"time.end"});
  expect_error(kBase, {"--set mesh.x.lo.z=1", "'mesh.x.lo' is a float, not a table"},
               {"mesh.x.lo.z=1"});
  expect_error(kBase, {"bad key"}, {"time..end=1"});
  // A well-formed --set whose value is then invalid is reported like a deck value.
  expect_error(kBase, {"deck.toml (--set)", "time.end = -1.0", "out of range"}, {"time.end=-1.0"});
  // An unknown key created by --set is an unknown key.
  expect_error(kBase, {"time.stop = 3", "unknown key"}, {"time.stop=3"});
}

TEST(DeckErrors, SyntaxErrorGivesFileLineColumn) {
  const auto msgs = errors_of("[time]\nend = 0.1\ncfl = = 2\n");
  ASSERT_EQ(msgs.size(), 1u);
  EXPECT_NE(msgs[0].find("deck.toml:3:"), std::string::npos) << msgs[0];
  EXPECT_NE(msgs[0].find("TOML syntax"), std::string::npos) << msgs[0];
}

TEST(DeckErrors, AllErrorsAreCollected) {
  std::string deck = kBase + "[numerics]\nq_linear = -1.0\nfoo = 1\n";
  deck.replace(deck.find("end = 0.1"), 9, "end = \"soon\"");
  const auto msgs = errors_of(deck);
  ASSERT_EQ(msgs.size(), 3u);
  std::string all;
  for (const auto& m : msgs) all += m + "\n";
  for (const char* f : {"time.end = \"soon\"", "numerics.q_linear = -1.0", "numerics.foo = 1"})
    EXPECT_NE(all.find(f), std::string::npos) << all;
}

TEST(DeckErrors, GeometryAndObjectConsistency) {
  const std::string rz = R"([problem]
geometry = "axisymmetric"
[mesh]
x = { lo = 0.0, hi = 1.0, cells = 10 }
y = { lo = 0.0, hi = 1.0, cells = 10 }
[time]
end = 1.0
[materials.gas]
eos = "ideal_gas"
[objects.ball]
shape = "sphere"
material = "gas"
center = [0.2, 0.5]
radius = 0.1
)";
  expect_error(rz, {"objects.ball.center = [0.2, 0.5]", "on the axis"});
  expect_error(rz, {"boundaries.x_lo = \"outflow\"", "axis, reflective"},
               {"objects.ball.center=[0.0, 0.5]", "boundaries.x_lo=outflow"});
  expect_error(kBase, {"boundaries.x_hi = \"axis\"", "only boundaries.x_lo"},
               {"boundaries.x_hi=axis"});
  expect_error(kBase, {"boundaries.y_lo", "absorbent", "absorbing"}, {"boundaries.y_lo=absorbent"});
  expect_error(kBase, {"mesh.x", "radius must start at >= 0"},
               {"problem.geometry=axisymmetric", "mesh.x.lo=-1.0"});
  expect_error(kBase + "pressure = 1.0\nsie = 2.0\n", {"objects.all", "at most one of pressure"});
  expect_error(kBase + "velocity = [1.0, 0.0]\nspeed = 2.0\n", {"objects.all", "not both"});
  expect_error(kBase, {"objects.all.x = [1, 0]", "less than"}, {"objects.all.x=[1.0, 0.0]"});
  expect_error(kBase + "pressure = -1.0\n", {"objects.all.pressure", "negative temperature"});
  std::string hi = kBase;
  hi.replace(hi.find("hi = 1.0"), 8, "hi = 0.0");
  expect_error(hi, {"mesh.x.hi = 0", "must exceed"});
}

}  // namespace
