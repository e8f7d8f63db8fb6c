// remap/cleanup: slivers below numerics.vf_min and failed solids (dust) below
// numerics.rho_min_fraction of their reference density leave their cell with mass and energy kept.
// Hand values in a steel/graphite cell of sphere_into_plate.toml (steel rho0 = 7830 kg/m^3).
#include <gtest/gtest.h>

#include "remap/cleanup.hpp"
#include "support/verification_support.hpp"

namespace crater {
namespace {

// Steel 0.7 at 7830 kg/m^3 and 1e5 J/kg, graphite 0.3 at `rho_g` and `sie_g`, no void.
struct DustCell : testing::SteelGraphiteCell {
  double floor = 0.0;  // the graphite's dust density
  DustCell(double rho_g, double sie_g) {
    floor = pb.numerics.rho_min_fraction * pb.materials[graphite].default_density();
    s.mat[0].vf[c] = 0.0;
    s.mat[steel].vf[c] = 0.7;
    s.mat[steel].rho[c] = 7830.0;
    s.mat[steel].sie[c] = 1e5;
    s.mat[graphite].vf[c] = 0.3;
    s.mat[graphite].rho[c] = rho_g;
    s.mat[graphite].sie[c] = sie_g;
    s.mat[graphite].damage[c] = 1.0;  // failed
  }
};

TEST(Cleanup, DustBecomesVoidAndItsMassAndEnergyGoToTheOtherMaterial) {
  // The state that stopped EPP at 4500 m/s, 12.5 um: graphite at 1.8e-30 kg/m^3 and 6e36 J/kg.
  DustCell t(1.8e-30, 6e36);
  ASSERT_GT(t.floor, 1.0);  // 1e-3 of a graphite's reference density
  clean_small_fractions(t.pb, t.s);
  const MaterialState& st = t.s.mat[t.steel];
  EXPECT_EQ(t.s.mat[t.graphite].vf[t.c], 0.0);
  EXPECT_DOUBLE_EQ(t.s.mat[0].vf[t.c], 0.3);  // its volume is void now
  EXPECT_DOUBLE_EQ(st.vf[t.c], 0.7);          // the steel keeps its volume...
  // ... and takes the dust's mass 0.3 * 1.8e-30 and energy 0.3 * 1.8e-30 * 6e36 = 3.24e6 J/m^3
  // (per unit cell volume): sie = (0.7 * 7830 * 1e5 + 3.24e6) / (0.7 * 7830) = 100591.1 J/kg.
  EXPECT_DOUBLE_EQ(st.rho[t.c], 7830.0);
  EXPECT_NEAR(st.sie[t.c], 1e5 + 3.24e6 / (0.7 * 7830.0), 1e-9);
  EXPECT_NEAR(st.sie[t.c], 100591.1, 0.1);
}

TEST(Cleanup, GraphiteAboveItsDustDensityIsLeftAlone) {
  DustCell probe(1.0, 0.0);
  DustCell t(1.01 * probe.floor, 2e5);
  clean_small_fractions(t.pb, t.s);
  EXPECT_DOUBLE_EQ(t.s.mat[t.graphite].vf[t.c], 0.3);
  EXPECT_DOUBLE_EQ(t.s.mat[t.graphite].rho[t.c], 1.01 * probe.floor);
  EXPECT_DOUBLE_EQ(t.s.mat[t.steel].sie[t.c], 1e5);
  EXPECT_DOUBLE_EQ(t.s.mat[0].vf[t.c], 0.0);
}

TEST(Cleanup, DustAloneInAVoidCellIsDiscarded) {
  DustCell t(1.0, 0.0);
  t.s.mat[t.steel].vf[t.c] = 0.0;
  t.s.mat[t.steel].rho[t.c] = 0.0;
  t.s.mat[0].vf[t.c] = 0.7;
  t.s.mat[t.graphite].rho[t.c] = 0.5 * t.floor;
  clean_small_fractions(t.pb, t.s);
  EXPECT_EQ(t.s.mat[t.graphite].vf[t.c], 0.0);
  EXPECT_EQ(t.s.mat[t.graphite].rho[t.c], 0.0);
  EXPECT_DOUBLE_EQ(t.s.mat[0].vf[t.c], 1.0);
  EXPECT_EQ(t.s.mat[t.steel].vf[t.c], 0.0);
}

TEST(Cleanup, IntactSolidIsNeverDust) {
  DustCell t(1.8e-30, 6e36);
  t.s.mat[t.graphite].damage[t.c] = 0.4;  // below the failed threshold 0.5
  clean_small_fractions(t.pb, t.s);
  EXPECT_DOUBLE_EQ(t.s.mat[t.graphite].vf[t.c], 0.3);
  EXPECT_DOUBLE_EQ(t.s.mat[t.steel].sie[t.c], 1e5);
}

TEST(Cleanup, ZeroDustFractionTurnsItOff) {
  DustCell t(1.8e-30, 6e36);
  t.pb.numerics.rho_min_fraction = 0.0;
  clean_small_fractions(t.pb, t.s);
  EXPECT_DOUBLE_EQ(t.s.mat[t.graphite].vf[t.c], 0.3);
  EXPECT_DOUBLE_EQ(t.s.mat[t.steel].sie[t.c], 1e5);
}

TEST(Cleanup, SliverGivesVolumeMassAndEnergyToTheDominantMaterial) {
  // Graphite 1e-10 (below vf_min 1e-9) at 2000 kg/m^3 and 1e6 J/kg in steel 1 - 1e-10.
  DustCell t(2000.0, 1e6);
  t.s.mat[t.graphite].vf[t.c] = 1e-10;
  t.s.mat[t.steel].vf[t.c] = 1.0 - 1e-10;
  clean_small_fractions(t.pb, t.s);
  const MaterialState& st = t.s.mat[t.steel];
  EXPECT_EQ(t.s.mat[t.graphite].vf[t.c], 0.0);
  EXPECT_DOUBLE_EQ(st.vf[t.c], 1.0);
  const double mass = (1.0 - 1e-10) * 7830.0 + 1e-10 * 2000.0;
  EXPECT_NEAR(st.rho[t.c], mass, 1e-12 * mass);
  EXPECT_NEAR(st.rho[t.c] * st.sie[t.c], (1.0 - 1e-10) * 7830.0 * 1e5 + 1e-10 * 2000.0 * 1e6,
              1e-12 * 7830.0 * 1e5);
  EXPECT_EQ(t.s.mat[0].vf[t.c], 0.0);
}

}  // namespace
}  // namespace crater
