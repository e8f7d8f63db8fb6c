// The apparent crater on hand-built states: a hemispherical crater carved into the target, a
// flat crater holding projectile material and damaged target (neither counts as intact), and a
// column open to the bottom of the mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "diagnostics/crater_profile.hpp"
#include "support/impact_scene.hpp"

namespace crater {
namespace {

using testing::kGraphite;
using testing::kSteel;

TEST(DiagnosticsCrater, HemisphereGivesDiameterDepthVolume) {
  auto s = testing::make_impact_scene();
  const Mesh& m = s.mesh;
  const double h = s.h, R = 0.4e-3;  // 16 cells
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      s.vf(kGraphite, i, j) = testing::sampled_fraction(
          m, i, j, [&](double r, double z) { return z < 0.0 && r * r + z * z > R * R; });
  testing::finish_scene(s);
  const auto p = diagnostics::crater_profile(m, s.state, s.controls);
  const auto c = diagnostics::crater_measures(m, p, s.controls);

  // Per column: the sub-cell rule is within one cell of the exact depth at the column centre;
  // outside the crater the undisturbed surface reads zero.
  double worst = 0.0;
  for (int i = 0; i < m.nx; ++i) {
    const double r = p.r[static_cast<std::size_t>(i)], d = p.depth[static_cast<std::size_t>(i)];
    const double exact = r < R ? std::sqrt(R * R - r * r) : 0.0;
    worst = std::max(worst, std::abs(d - exact));
    EXPECT_LE(std::abs(d - exact), h) << "column " << i;
    if (r > R + h) {
      EXPECT_NEAR(d, 0.0, 1e-12 * h) << "column " << i;
    }
  }
  const double hmin = s.controls.crater_min_depth;
  const double radius = std::sqrt(R * R - hmin * hmin);  // where the exact profile is hmin deep
  const double volume = 2.0 / 3.0 * std::numbers::pi * R * R * R;
  std::printf(
      "[diagnostics] hemisphere R = 16 h: worst column %.3f h, diameter %+.3f h, depth "
      "%+.4f h, volume %+.3f %%\n",
      worst / h, (c.diameter() - 2 * radius) / h, (c.depth - R) / h, 100 * (c.volume / volume - 1));
  // The crossing of hmin is interpolated between column centres one cell apart.
  EXPECT_NEAR(c.diameter(), 2.0 * radius, 2.0 * h);
  // The axis column's bottom is flat to within its sag (h/2)^2 / 2R < h/100, sampled on 32
  // sub-rows (1/32 cell).
  EXPECT_NEAR(c.depth, R, h / 16);
  // Every column within one cell: the volume within the crater's footprint times one cell.
  EXPECT_NEAR(c.volume, volume, std::numbers::pi * R * R * h);
  EXPECT_GE(c.columns, 15);
}

TEST(DiagnosticsCrater, ProjectileAndDamagedTargetAreNotIntact) {
  auto s = testing::make_impact_scene();
  const Mesh& m = s.mesh;
  const double h = s.h;
  // Crater r < R1 (a node), void down to D1 with steel in its lower half, then damaged graphite
  // down to D2 (a node: one material state per cell), intact graphite below.
  const double R1 = 12 * h, D1 = 6.148 * h, D2 = 11 * h;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const double hole = testing::box_fraction(m, i, j, 0.0, R1, -D1, 0.0);
      s.vf(kSteel, i, j) = testing::box_fraction(m, i, j, 0.0, R1, -D1, -0.5 * D1);
      s.vf(kGraphite, i, j) = testing::box_fraction(m, i, j, 0.0, 1.0, -1.0, 0.0) - hole;
      if (m.x_node(i + 1) <= R1 + 1e-9 * h && m.y_node(j) >= -D2 - 1e-9 * h &&
          s.vf(kGraphite, i, j) > 0.0)
        s.damage(kGraphite, i, j) = 1.0;
    }
  testing::finish_scene(s);
  const auto p = diagnostics::crater_profile(m, s.state, s.controls);
  for (int i = 0; i < m.nx; ++i)
    EXPECT_NEAR(p.depth[static_cast<std::size_t>(i)], m.x_cell(i) < R1 ? D2 : 0.0, 1e-9 * h)
        << "column " << i;
  const auto c = diagnostics::crater_measures(m, p, s.controls);
  EXPECT_EQ(c.columns, 12);
  EXPECT_NEAR(c.depth, D2, 1e-9 * h);
  EXPECT_NEAR(c.volume, std::numbers::pi * R1 * R1 * D2, 1e-9 * c.volume);
  // Linear between the last crater column centre (depth D2) and the next (depth 0).
  const double hmin = s.controls.crater_min_depth;
  EXPECT_NEAR(c.radius, m.x_cell(11) + (D2 - hmin) / D2 * (m.x_cell(12) - m.x_cell(11)), 1e-9 * h);
  // A minimum depth beyond the deepest column leaves no crater.
  s.controls.crater_min_depth = 1.01 * D2;
  EXPECT_EQ(diagnostics::crater_measures(m, p, s.controls).columns, 0);
}

TEST(DiagnosticsCrater, ColumnWithoutTargetIsOpenToTheMeshBottom) {
  auto s = testing::make_impact_scene();
  const Mesh& m = s.mesh;
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i)
      s.vf(kGraphite, i, j) = testing::box_fraction(m, i, j, 0.0, 1.0, -1.0, 0.0) -
                              testing::box_fraction(m, i, j, 0.0, 3 * s.h, -1.0, 0.0);
  testing::finish_scene(s);
  const auto p = diagnostics::crater_profile(m, s.state, s.controls);
  EXPECT_NEAR(p.depth[0], -m.y_node(0), 1e-15);
  EXPECT_NEAR(p.depth[2], -m.y_node(0), 1e-15);
  EXPECT_NEAR(p.depth[3], 0.0, 1e-15);
}

}  // namespace
}  // namespace crater
