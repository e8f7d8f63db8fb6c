// The spall criterion with a cell's failed mass fraction (materials/damage/spall.hpp), against
// hand values: capacity = (1 - D) Sigma below D = 1/2, Sigma for failed cells.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "materials/damage/spall.hpp"

namespace crater {
namespace {

constexpr double kSigma = 6e9;  // the paper's steel spall strength

TEST(DamageSpall, IntactCellHasTheFullSpallStrength) {
  EXPECT_DOUBLE_EQ(damage::tensile_capacity(kSigma, 0.0), 6e9);
  EXPECT_TRUE(damage::spall_fails(6.1e9, kSigma, 0.0));
  EXPECT_FALSE(damage::spall_fails(5.9e9, kSigma, 0.0));
}

TEST(DamageSpall, PartlyFailedCellCarriesTensionOnItsIntactFraction) {
  // 30 % of the cell's mass failed: the intact 70 % breaks at 0.7 x 6 GPa = 4.2 GPa.
  EXPECT_DOUBLE_EQ(damage::tensile_capacity(kSigma, 0.3), 4.2e9);
  EXPECT_TRUE(damage::spall_fails(4.5e9, kSigma, 0.3));
  EXPECT_FALSE(damage::spall_fails(4.0e9, kSigma, 0.3));
  // Just below the failed threshold: half the strength.
  EXPECT_NEAR(damage::tensile_capacity(kSigma, 0.4999), 3.0006e9, 1.0);
}

TEST(DamageSpall, FailedCellKeepsTheMaterialsValue) {
  // D >= 1/2 carries no tension anyway (stress_update zeroes it); the criterion only re-sets D.
  EXPECT_DOUBLE_EQ(damage::tensile_capacity(kSigma, 0.5), 6e9);
  EXPECT_DOUBLE_EQ(damage::tensile_capacity(kSigma, 1.0), 6e9);
}

TEST(DamageSpall, NoCriterionNeverFails) {
  const double none = std::numeric_limits<double>::infinity();
  for (double d : {0.0, 0.3, 0.7, 1.0}) EXPECT_FALSE(damage::spall_fails(1e30, none, d)) << d;
}

TEST(DamageSpall, PressureKeepsNoTensionBeyondTheCapacity) {
  // Intact: -6 GPa at most; 30 % failed: -4.2 GPa; a pressure above the floor is untouched.
  EXPECT_DOUBLE_EQ(damage::limit_tension(-3.7e13, kSigma, 0.0), -6e9);
  EXPECT_DOUBLE_EQ(damage::limit_tension(-5e9, kSigma, 0.3), -4.2e9);
  EXPECT_DOUBLE_EQ(damage::limit_tension(-1e9, kSigma, 0.3), -1e9);
  EXPECT_DOUBLE_EQ(damage::limit_tension(2e10, kSigma, 0.0), 2e10);
  // Failed: no tension at all (the paper's cavitation), compression kept.
  EXPECT_DOUBLE_EQ(damage::limit_tension(-1e9, kSigma, 0.6), 0.0);
  EXPECT_DOUBLE_EQ(damage::limit_tension(3e9, kSigma, 1.0), 3e9);
  // No criterion: the EOS tension stands, whatever the damage below 1/2.
  const double none = std::numeric_limits<double>::infinity();
  EXPECT_DOUBLE_EQ(damage::limit_tension(-3.7e13, none, 0.0), -3.7e13);
  EXPECT_DOUBLE_EQ(damage::limit_tension(-3.7e13, none, 0.49), -3.7e13);
  // A NaN pressure is not hidden behind the floor: the end-of-step check must see it.
  const double nan = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(std::isnan(damage::limit_tension(nan, kSigma, 0.0)));
  EXPECT_TRUE(std::isnan(damage::limit_tension(nan, kSigma, 1.0)));
}

TEST(DamageSpall, MeanTensionBeyondTheCapacityBreaksTheCell) {
  // Intact: 6 GPa; 30 % failed: 4.2 GPa. At the capacity exactly it holds (the criterion is
  // "exceeds").
  EXPECT_TRUE(damage::tension_breaks(-6.1e9, kSigma, 0.0));
  EXPECT_FALSE(damage::tension_breaks(-6e9, kSigma, 0.0));
  EXPECT_TRUE(damage::tension_breaks(-4.3e9, kSigma, 0.3));
  EXPECT_FALSE(damage::tension_breaks(-4.1e9, kSigma, 0.3));
  EXPECT_FALSE(damage::tension_breaks(5e9, kSigma, 0.0));
  // A failed cell is not failed again; no criterion breaks nothing; NaN breaks nothing (the
  // end-of-step check names it).
  EXPECT_FALSE(damage::tension_breaks(-1e10, kSigma, 0.6));
  EXPECT_FALSE(damage::tension_breaks(-3.7e13, std::numeric_limits<double>::infinity(), 0.0));
  EXPECT_FALSE(damage::tension_breaks(std::numeric_limits<double>::quiet_NaN(), kSigma, 0.0));
}

}  // namespace
}  // namespace crater
