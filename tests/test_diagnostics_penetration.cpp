// Penetration depth and projectile size on hand-built states: a projectile block at known
// depths (the sub-cell rule of diagnostics/subcell_extent.hpp is exact for a flat bottom, in
// whichever cell the bottom lies and in the stretched zone too).
#include <gtest/gtest.h>

#include <cmath>

#include "diagnostics/projectile_extent.hpp"
#include "support/impact_scene.hpp"

namespace crater {
namespace {

using testing::kGraphite;
using testing::kSteel;

// A steel block r in [0, rb], z in [zb, zt] in a graphite layer z < 0 (the block replaces it).
testing::ImpactScene block_scene(double rb, double zb, double zt) {
  auto s = testing::make_impact_scene();
  const Mesh& m = s.mesh;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double block = testing::box_fraction(m, i, j, 0.0, rb, zb, zt);
      const double layer = testing::box_fraction(m, i, j, 0.0, 1.0, -1.0, 0.0) -
                           testing::box_fraction(m, i, j, 0.0, rb, zb, std::min(zt, 0.0));
      s.vf(kSteel, i, j) = block;
      s.vf(kGraphite, i, j) = std::max(0.0, layer);
    }
  testing::finish_scene(s);
  return s;
}

TEST(DiagnosticsPenetration, ProjectileBlockGivesExactDepthAndSize) {
  const double h = 25e-6;
  const double rb = 0.2113e-3, zt = 0.1234e-3;
  // A node of the fine zone (z = -13 h), then bottoms 0.3 and 0.7 cells below it (the bottom
  // cell then holds less / more than the 0.5 threshold), and one in the stretched zone.
  for (const double zb : {-13 * h, -13.3 * h, -13.7 * h, -1.2345e-3}) {
    const auto s = block_scene(rb, zb, zt);
    const auto e = diagnostics::projectile_extent(s.mesh, s.state, s.controls);
    ASSERT_TRUE(e.found);
    // Round-off only: the fractions are exact overlap volumes.
    const double tol = 1e-9 * h;
    EXPECT_NEAR(e.bottom, zb, tol) << zb;
    EXPECT_NEAR(diagnostics::penetration_depth(e.bottom, s.controls), -zb, tol);
    EXPECT_NEAR(diagnostics::projectile_tip_z(s.mesh, s.state, s.controls), zb, tol);
    EXPECT_NEAR(e.height(), zt - zb, tol);
    EXPECT_NEAR(e.width(), 2.0 * rb, tol);  // radial rule exact for a cylinder's side (RZ r^2)
  }
}

TEST(DiagnosticsPenetration, ProjectileAboveTheSurfaceHasZeroDepth) {
  const auto s = block_scene(0.1e-3, 0.0371e-3, 0.3e-3);
  const auto e = diagnostics::projectile_extent(s.mesh, s.state, s.controls);
  EXPECT_NEAR(e.bottom, 0.0371e-3, 1e-15);
  EXPECT_EQ(diagnostics::penetration_depth(e.bottom, s.controls), 0.0);
}

TEST(DiagnosticsPenetration, BelowThresholdProjectileIsNotFound) {
  auto s = block_scene(0.1e-3, -0.1e-3, 0.1e-3);
  for (auto& f : s.state.mat[kSteel].vf) f *= 0.4;  // smeared below the 0.5 threshold
  const auto e = diagnostics::projectile_extent(s.mesh, s.state, s.controls);
  EXPECT_FALSE(e.found);
  EXPECT_TRUE(std::isnan(diagnostics::penetration_depth(e.bottom, s.controls)));
  s.controls.fraction_threshold = 0.3;  // ... but found at a lower threshold
  EXPECT_TRUE(diagnostics::projectile_extent(s.mesh, s.state, s.controls).found);
}

}  // namespace
}  // namespace crater
