// [materials.NAME.porosity] (POREQST): a good section gives the model's fields, the dense
// reference constants defaulted from the dense EOS and the derived L1, rho_1; each bad value is
// a deck error naming the key and the value.
#include <gtest/gtest.h>

#include <string>
#include <utility>
#include <vector>

#include "setup/deck.hpp"

namespace {

using namespace crater;

const std::string kHead = R"([mesh]
x = { lo = 0.0, hi = 1.0, cells = 4 }
y = { lo = 0.0, hi = 1.0, cells = 4 }
[time]
end = 0.1
[objects.all]
shape = "box"
material = "edm3"
x = [0.0, 1.0]
y = [0.0, 1.0]
[materials.edm3]
eos = "linear_mie_gruneisen"
rho_s = 2265.0
K_s = 34.4e9
gamma = 0.24
)";

const std::string kStrength = R"([materials.edm3.strength]
model = "pressure_dependent"
pressure = [0.0, 0.2e9, 0.5e9, 1.0e9, 2.0e9, 5.0e9, 10e9]
yield_table = [0.10e9, 0.20e9, 0.35e9, 0.50e9, 0.70e9, 1.00e9, 1.20e9]
shear_pressure = [0.0, 5e9, 10e9, 20e9, 50e9]
shear_table = [10e9, 15e9, 20e9, 28e9, 45e9]
melt_energy = 5e6
)";

// The porosity table with lines replaced ({key, "key = ..."}; an empty line deletes the key) or
// added when the key is absent.
using Changes = std::vector<std::pair<std::string, std::string>>;
std::string porosity(const Changes& changes = {}) {
  std::vector<std::string> lines = {
      "model = \"poreqst\"",
      "rho0 = 1754.0",
      "K0 = 9.6e9",
      "G0 = 4.6e9",
      "Y0 = 140e6",
      "compaction_density = [1777.0, 1850.0, 1950.0, 2050.0, 2150.0, 2265.0, 2400.0]",
      "compaction_stress = [0.20e9, 0.35e9, 0.60e9, 0.95e9, 1.40e9, 2.00e9, 2.80e9]",
      "P_l = 150e6",
      "eps_g = 0.10"};
  for (const auto& [key, line] : changes) {
    bool replaced = false;
    for (auto& l : lines)
      if (l.rfind(key + " ", 0) == 0) {
        l = line;
        replaced = true;
      }
    if (!replaced) lines.push_back(line);
  }
  std::string s = "[materials.edm3.porosity]\n";
  for (const auto& l : lines)
    if (!l.empty()) s += l + "\n";
  return s;
}

std::vector<std::string> errors_of(const std::string& deck) {
  try {
    (void)parse_deck(deck, {}, "deck.toml");
  } catch (const DeckError& e) {
    return e.messages;
  }
  ADD_FAILURE() << "deck was accepted";
  return {};
}

void expect_error(const std::string& deck, const std::vector<std::string>& fragments) {
  const auto msgs = errors_of(deck);
  ASSERT_EQ(msgs.size(), 1u) << (msgs.empty() ? "" : msgs[0] + "\n" + msgs.back());
  for (const auto& f : fragments) EXPECT_NE(msgs[0].find(f), std::string::npos) << msgs[0];
}

TEST(PorosityDeck, FieldsDefaultsAndDerivedConstants) {
  const Problem p = parse_deck(kHead + kStrength + porosity());
  const Material& m = p.materials.at(1);
  ASSERT_TRUE(m.porosity.has_value());
  const auto& pm = *m.porosity;
  EXPECT_EQ(pm.rho0, 1754.0);
  EXPECT_EQ(pm.K0, 9.6e9);
  EXPECT_EQ(pm.G0, 4.6e9);
  EXPECT_EQ(pm.Y0, 140e6);
  EXPECT_EQ(pm.P_l, 150e6);
  EXPECT_EQ(pm.eps_g, 0.10);
  EXPECT_TRUE(pm.tensile_failure);  // default
  // rho_s, K_s, gamma from the dense eq. (2.2) EOS; melt_energy from the strength table.
  EXPECT_EQ(pm.rho_s, 2265.0);
  EXPECT_EQ(pm.K_s, 34.4e9);
  EXPECT_EQ(pm.gamma, 0.24);
  EXPECT_EQ(pm.e_melt, 5e6);
  ASSERT_EQ(pm.compaction.x.size(), 7u);
  EXPECT_EQ(pm.compaction.y.back(), 2.80e9);
  // L1 = (34.4 / 9.6 - 2265 / 1754) / (2265 / 1754 - 1) = 7.867254; rho_1 = 2255.1287 (see
  // test_porosity_poreqst.cpp for the derivations).
  EXPECT_NEAR(pm.L1, 7.867254, 1e-6);
  EXPECT_NEAR(pm.rho_1, 2255.1287, 1e-3);
  // Objects of the material start at rho0 (not the dense reference density).
  EXPECT_EQ(m.default_density(), 1754.0);
  // Echoed in the resolved deck, defaults filled in.
  const auto* t = p.resolved["materials"]["edm3"]["porosity"].as_table();
  ASSERT_NE(t, nullptr);
  EXPECT_EQ((*t)["tensile_failure"].value<bool>(), true);
  EXPECT_EQ((*t)["K_s"].value<double>(), 34.4e9);
}

TEST(PorosityDeck, RhoZeroMustBeBelowRhoS) {
  expect_error(kHead + kStrength + porosity({{"rho0", "rho0 = 2300.0"}}),
               {"deck.toml:", "materials.edm3.porosity.rho0 = 2300", "rho_s = 2265"});
}

TEST(PorosityDeck, KsOverK0MustExceedAlphaZero) {
  // K_s / K0 = 34.4 / 30 = 1.147 <= alpha0 = 1.291: L1 of eq. (2.5) would be negative.
  expect_error(kHead + kStrength + porosity({{"K0", "K0 = 30e9"}}),
               {"materials.edm3.porosity.K0 = 3e+10", "K_s / K0", "alpha0"});
}

TEST(PorosityDeck, CompactionTableMustIncrease) {
  expect_error(
      kHead + kStrength +
          porosity({{"compaction_density",
                     "compaction_density = [1777.0, 1850.0, 1850.0, 2050.0, 2150.0, "
                     "2265.0, 2400.0]"}}),
      {"materials.edm3.porosity.compaction_density", "strictly increasing", "entry 2 = 1850"});
  expect_error(
      kHead + kStrength + porosity({{"compaction_stress", "compaction_stress = [0.2e9, 0.35e9]"}}),
      {"materials.edm3.porosity.compaction_stress", "lengths must be equal"});
}

TEST(PorosityDeck, CompactionTableNeedsTwoPoints) {
  expect_error(kHead + kStrength +
                   porosity({{"compaction_density", "compaction_density = [1777.0]"},
                             {"compaction_stress", "compaction_stress = [0.2e9]"}}),
               {"materials.edm3.porosity.compaction_density", "at least 2 points"});
  expect_error(kHead + kStrength + porosity({{"compaction_stress", ""}}),
               {"materials.edm3.porosity.compaction_stress", "required key is missing"});
}

TEST(PorosityDeck, NeedsAStrengthTable) {
  expect_error(kHead + porosity(), {"materials.edm3.strength", "porous"});
}

TEST(PorosityDeck, UnknownKeyAndModel) {
  expect_error(kHead + kStrength + porosity({{"P_L", "P_L = 2e8"}}),
               {"materials.edm3.porosity.P_L = 200000000", "unknown key", "P_l"});
  expect_error(kHead + kStrength + porosity({{"model", "model = \"p_alpha\""}}),
               {"materials.edm3.porosity.model = \"p_alpha\"", "poreqst"});
  expect_error(kHead + kStrength + porosity({{"eps_g", "eps_g = -0.1"}}),
               {"materials.edm3.porosity.eps_g = -0.1", "out of range"});
}

}  // namespace
