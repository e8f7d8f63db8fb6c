// The mixed-cell volume share (src/lagrange/volume_share.hpp) on one cell, against hand-derived
// volumes. Units are arbitrary: V = 1, rho = 1 and c^2 = K, so a material's modulus is K.
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "lagrange/volume_share.hpp"

namespace crater {
namespace {

struct Cell {
  State s;
  std::vector<double> p;  // material pressures, index 0 = void (unused)

  // vf[0] is the void fraction; K[m] and p[m] for the materials m >= 1.
  Cell(const std::vector<double>& vf, const std::vector<double>& K, const std::vector<double>& pm)
      : p(pm) {
    s.resize(vf.size(), 1, 4);
    for (std::size_t m = 0; m < vf.size(); ++m) {
      s.mat[m].vf[0] = vf[m];
      s.mat[m].rho[0] = m == 0 ? 0.0 : 1.0;
      s.mat[m].c2[0] = K[m];
    }
  }

  std::array<double, kMaxMaterials> share(double dV, double stretch = 0.0) const {
    std::array<double, kMaxMaterials> dvm{};
    const CellShare cs = cell_share(s, 0, s.mat.size());
    share_volume(cs, s, 0, s.mat.size(), 1.0, dV, stretch, dvm,
                 [&](std::size_t m) { return p[m]; });
    return dvm;
  }
};

constexpr double kTol = 1e-14;

TEST(VolumeShare, WithoutVoidByCompressibility) {
  // Weights f/K = 0.5/100 and 0.5/300: shares 3/4 and 1/4, whatever the pressures.
  const Cell cell({0.0, 0.5, 0.5}, {0.0, 100.0, 300.0}, {0.0, 1.0, -1.0});
  const auto dv = cell.share(-0.01);
  EXPECT_NEAR(dv[0], 0.0, kTol);
  EXPECT_NEAR(dv[1], -0.0075, kTol);
  EXPECT_NEAR(dv[2], -0.0025, kTol);
}

// A soft sliver (fraction 5e-5, modulus 1) in a stiff cell (modulus 1e4): its compressibility
// weight is 5e-5 / 1 against (1 - 5e-5) / 1e4, a share of 0.3333444, so it would take 1.0e-4 of
// a closing of 3e-4, twice its volume (a negative volume, and its mass and energy lost). Limited
// to half its volume (2.5e-5), the stiff material takes the other 2.75e-4; the total is
// unchanged.
TEST(VolumeShare, SliverLosesAtMostHalfItsVolumeInOneShare) {
  const Cell cell({0.0, 1.0 - 5e-5, 5e-5}, {0.0, 1e4, 1.0}, {0.0, 1.0, 0.0});
  const auto dv = cell.share(-3e-4);
  EXPECT_NEAR(dv[2], -2.5e-5, 1e-18);
  EXPECT_NEAR(dv[1], -2.75e-4, 1e-18);
  EXPECT_NEAR(dv[1] + dv[2], -3e-4, 1e-18);
  // A closing it can take is shared by compressibility as before.
  const double share = 5e-5 / (5e-5 + (1.0 - 5e-5) / 1e4);
  const auto small = cell.share(-3e-5);
  EXPECT_NEAR(small[2], -3e-5 * share, 1e-18);
  EXPECT_NEAR(small[1], -3e-5 * (1.0 - share), 1e-18);
}

TEST(VolumeShare, ClosingVoidClosesBeforeCompressedMaterial) {
  const Cell cell({0.1, 0.9}, {0.0, 100.0}, {0.0, 1.0});
  auto dv = cell.share(-0.05);  // within the void's 0.1: all of it to the void
  EXPECT_NEAR(dv[0], -0.05, kTol);
  EXPECT_NEAR(dv[1], 0.0, kTol);
  dv = cell.share(-0.15);  // the void closes (to 1e-12 of itself), the material takes the rest
  EXPECT_NEAR(dv[0], -0.1, 1e-12);
  EXPECT_NEAR(dv[1], -0.05, 1e-12);
  EXPECT_NEAR(dv[0] + dv[1], -0.15, kTol);
}

TEST(VolumeShare, ClosingCellFirstRelievesMaterialInTension) {
  // p = -2, K = 100, V_m = 0.5: the material reaches zero pressure after contracting by 0.01.
  const Cell cell({0.5, 0.5}, {0.0, 100.0}, {0.0, -2.0});
  auto dv = cell.share(-0.004);
  EXPECT_NEAR(dv[1], -0.004, kTol);
  EXPECT_NEAR(dv[0], 0.0, kTol);
  dv = cell.share(-0.03);  // beyond 0.01, the void closes
  EXPECT_NEAR(dv[1], -0.01, kTol);
  EXPECT_NEAR(dv[0], -0.02, kTol);
}

// The study's sliver (25 um, free slip, 3500 m/s, 3.4 us): steel of fraction 1.8e-8 at half its
// density, in a void cell, at -6 GPa with K = 8.4 MPa, where the linearised relief V_m |p| / K
// is 700 times its volume. Scaled here: fraction 1e-3, p = -2, K = 0.01 (relief 0.2, 200 times
// V_m). Closing by 0.01: the sliver takes half its volume, 5e-4, and the void the rest.
TEST(VolumeShare, ClosingCellRelievesTensionByAtMostHalfTheMaterialsVolume) {
  const Cell cell({1.0 - 1e-3, 1e-3}, {0.0, 0.01}, {0.0, -2.0});
  const auto dv = cell.share(-0.01);
  EXPECT_NEAR(dv[1], -5e-4, kTol);
  EXPECT_NEAR(dv[0], -0.0095, kTol);
  // A relief within the limit is the linearised one: K = 100 gives 2e-5.
  const Cell stiff({1.0 - 1e-3, 1e-3}, {0.0, 100.0}, {0.0, -2.0});
  const auto ds = stiff.share(-0.01);
  EXPECT_NEAR(ds[1], -2e-5, kTol);
  EXPECT_NEAR(ds[0], -0.01 + 2e-5, kTol);
}

TEST(VolumeShare, OpeningCellRelievesCompressionThenStretchesTensionAlongTheInterface) {
  // Material 1 compressed (p = 1, K = 100, V_m = 0.4: relieved by 0.004); material 2 in tension
  // (V_m = 0.4). Of the remaining 0.02, material 2 takes V_m x stretch; the void the rest.
  const Cell cell({0.2, 0.4, 0.4}, {0.0, 100.0, 100.0}, {0.0, 1.0, -1.0});
  auto dv = cell.share(0.024, 0.01);
  EXPECT_NEAR(dv[1], 0.004, kTol);
  EXPECT_NEAR(dv[2], 0.004, kTol);
  EXPECT_NEAR(dv[0], 0.016, kTol);
  dv = cell.share(0.024, 0.1);  // a stretch beyond the rest: material 2 takes all of it
  EXPECT_NEAR(dv[2], 0.02, kTol);
  EXPECT_NEAR(dv[0], 0.0, kTol);
  dv = cell.share(0.024, 0.0);  // no stretch along the interface (XY): the void opens
  EXPECT_NEAR(dv[2], 0.0, kTol);
  EXPECT_NEAR(dv[0], 0.02, kTol);
  // A small opening only relieves the compressed material.
  const auto small = cell.share(0.003, 0.01);
  EXPECT_NEAR(small[1], 0.003, kTol);
  EXPECT_NEAR(small[0], 0.0, kTol);
  EXPECT_NEAR(small[2], 0.0, kTol);
}

// The study's graphite trace (12.5 um, free slip, 2000 m/s, 0.49 us): fraction 3.2e-9 in a cell
// of steel and void, at a half-step pressure 2.4e6 times its modulus, so the linearised relief
// V_m p / K asked for 2.4e6 times its volume and took the whole opening. Scaled here: fraction
// 1e-3, p = 2, K = 1e-3 (relief 2 000 V_m), beside steel at zero pressure. Opening by 0.01:
// the trace takes its own volume, 1e-3, and the void the rest; the steel (not in tension, no
// stretch) none.
TEST(VolumeShare, OpeningCellRelievesCompressionByAtMostTheMaterialsVolume) {
  const Cell cell({0.5, 0.5 - 1e-3, 1e-3}, {0.0, 100.0, 1e-3}, {0.0, 0.0, 2.0});
  const auto dv = cell.share(0.01);
  EXPECT_NEAR(dv[2], 1e-3, kTol);
  EXPECT_NEAR(dv[1], 0.0, kTol);
  EXPECT_NEAR(dv[0], 0.009, kTol);
  // A relief within the limit is the linearised one: K = 1e4 gives 1e-3 x 2 / 1e4 = 2e-7.
  const Cell stiff({0.5, 0.5 - 1e-3, 1e-3}, {0.0, 100.0, 1e4}, {0.0, 0.0, 2.0});
  const auto ds = stiff.share(0.01);
  EXPECT_NEAR(ds[2], 2e-7, kTol);
  EXPECT_NEAR(ds[0], 0.01 - 2e-7, kTol);
}

TEST(VolumeShare, AllVoidCellGivesEverythingToVoid) {
  const Cell cell({1.0, 0.0}, {0.0, 100.0}, {0.0, 0.0});
  const auto dv = cell.share(0.3);
  EXPECT_DOUBLE_EQ(dv[0], 0.3);
  EXPECT_DOUBLE_EQ(dv[1], 0.0);
}

}  // namespace
}  // namespace crater
