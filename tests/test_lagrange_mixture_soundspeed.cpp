// lagrange/eos_update: the mixture sound speed of the time step,
// c_l^2 = max_k (c_k^2 min(1, rho_k / rho_cell) + 4 G_k / (3 max(rho_k, rho_cell))): a material
// lighter than its cell adds at most its moduli per unit of the cell's mass. Why it matters: a
// failed graphite sliver that had opened to 0.005 kg/m^3 in a steel cell counted 4 G / (3 rho)
// with its own density, c = 1.3e6 m/s, and collapsed the study's time step to 4e-13 s at 0.53 us
// (12.5 um, 2685 m/s); its bulk term did the same to the 25 um EPP run at 3500 m/s (below). A
// pure cell keeps c^2 + 4 G / (3 rho).
#include <gtest/gtest.h>

#include <cmath>

#include "lagrange/eos_update.hpp"
#include "lagrange/material_response.hpp"
#include "support/verification_support.hpp"

namespace crater {
namespace {

struct SliverCell : testing::SteelGraphiteCell {
  SliverCell() {
    // Steel at its reference state, a graphite sliver opened far below its density at p = 0.
    s.mat[0].vf[c] = 0.0;
    s.mat[steel].vf[c] = 1.0 - 2e-4;
    s.mat[steel].rho[c] = 7830.0;
    s.mat[steel].p[c] = 0.0;
    s.mat[steel].c2[c] = 4578.0 * 4578.0;
    s.mat[graphite].vf[c] = 2e-4;
    s.mat[graphite].rho[c] = 5e-3;
    s.mat[graphite].p[c] = 0.0;
    s.mat[graphite].c2[c] = 0.0;
  }
  double steel_longitudinal() const {
    const double G = material_shear_modulus(pb.materials[steel], s.mat[steel], c);
    return std::sqrt(4578.0 * 4578.0 + 4.0 * G / (3.0 * 7830.0));
  }
};

TEST(MixtureSoundSpeed, LightSliverInADenseCellDoesNotSetTheSpeed) {
  for (const double damage : {0.0, 1.0}) {
    SliverCell t;
    t.s.mat[t.graphite].damage[t.c] = damage;
    update_mixture(t.pb.materials, t.pb.mesh, t.s);
    // The sliver adds at most 4 G_g / (3 rho_cell) = 4 * 10e9 / (3 * 7828) = 1.7e6 m^2/s^2; the
    // steel (G = 80 GPa) sets c_l = sqrt(4578^2 + 4 * 80e9 / (3 * 7830)) = sqrt(2.0958e7 +
    // 1.3623e7) = 5880.6 m/s. (With the sliver's own density: ~1.6e6 m/s.)
    EXPECT_NEAR(t.s.soundspeed[t.c], t.steel_longitudinal(), 1e-9 * t.steel_longitudinal());
    EXPECT_NEAR(t.s.soundspeed[t.c], 5880.6, 0.1) << "damage " << damage;
  }
}

// The bulk term too: a sliver of 1e-35 kg in a steel cell (3.3e-14 kg/m^3, fraction 2.2e-8)
// carrying a round-off energy has c^2 = 2e23 m^2/s^2 (c = 4.5e11 m/s, which collapsed the 25 um
// EPP run at 3500 m/s); it adds at most rho_k c_k^2 / rho_cell = 3.3e-14 * 2e23 / 7830 =
// 0.84 m^2/s^2, so the steel still sets the speed.
TEST(MixtureSoundSpeed, MasslessHotSliverDoesNotSetTheSpeed) {
  SliverCell t;
  t.s.mat[t.steel].vf[t.c] = 1.0 - 2.2e-8;
  t.s.mat[t.graphite].vf[t.c] = 2.2e-8;
  t.s.mat[t.graphite].rho[t.c] = 3.3e-14;
  t.s.mat[t.graphite].c2[t.c] = 2e23;
  t.s.mat[t.graphite].damage[t.c] = 1.0;
  update_mixture(t.pb.materials, t.pb.mesh, t.s);
  EXPECT_NEAR(t.s.soundspeed[t.c], t.steel_longitudinal(), 1e-6 * t.steel_longitudinal());
}

TEST(MixtureSoundSpeed, PureSolidCellKeepsItsLongitudinalSpeed) {
  SliverCell t;
  t.s.mat[t.steel].vf[t.c] = 1.0;
  t.s.mat[t.graphite].vf[t.c] = 0.0;
  update_mixture(t.pb.materials, t.pb.mesh, t.s);
  EXPECT_NEAR(t.s.soundspeed[t.c], 5880.6, 0.1);
}

// Loose debris: a failed solid expanded below a quarter of its zero-pressure density (here the
// graphite's reference density, 2265 kg/m^3, at e = 0) carries no stress and no step can more
// than double its density, so it does not limit the step. Intact at 5 kg/m^3 its shear term is
// 4 G / (3 rho) = 4 * 10e9 / (3 * 5) = 2.667e9 m^2/s^2, c = 51 640 m/s; failed, nothing.
struct DebrisCell : SliverCell {
  explicit DebrisCell(double rho, double damage) {
    s.mat[steel].vf[c] = 0.0;
    s.mat[graphite].vf[c] = 1.0;
    s.mat[graphite].rho[c] = rho;
    s.mat[graphite].damage[c] = damage;
    update_mixture(pb.materials, pb.mesh, s);
  }
};

TEST(MixtureSoundSpeed, LooseFailedDebrisDoesNotSetTheSpeed) {
  const DebrisCell intact(5.0, 0.0);
  EXPECT_NEAR(intact.s.soundspeed[intact.c], 51640.0, 1.0);
  const DebrisCell failed(5.0, 1.0);
  EXPECT_EQ(failed.s.soundspeed[failed.c], 0.0);
  // In compression (p > 0) the same failed material is in contact again and counts.
  DebrisCell pressed(5.0, 1.0);
  pressed.s.mat[pressed.graphite].p[pressed.c] = 1e5;
  update_mixture(pressed.pb.materials, pressed.pb.mesh, pressed.s);
  EXPECT_NEAR(pressed.s.soundspeed[pressed.c], 51640.0, 1.0);
}

TEST(MixtureSoundSpeed, FailedSolidAboveAQuarterOfItsZeroPressureDensityCounts) {
  // 0.26 x 2265 = 588.9 kg/m^3: 4 G / (3 rho) = 4e10 / 1766.7 = 2.2641e7, c = 4758 m/s.
  const DebrisCell near(0.26 * 2265.0, 1.0);
  EXPECT_NEAR(near.s.soundspeed[near.c], 4758.3, 0.5);
  const DebrisCell below(0.24 * 2265.0, 1.0);
  EXPECT_EQ(below.s.soundspeed[below.c], 0.0);
}

}  // namespace
}  // namespace crater
