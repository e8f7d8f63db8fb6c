// Extent of the damaged target on a hand-built state: a damaged block below the surface, damaged
// ejecta above it (ignored) and a damaged cell whose target fraction is below the threshold
// (ignored until the threshold drops below it).
#include <gtest/gtest.h>

#include "diagnostics/damage_zone.hpp"
#include "support/impact_scene.hpp"

namespace crater {
namespace {

using testing::kGraphite;

TEST(DiagnosticsDamageZone, DamagedRegionGivesRadiusAndDepth) {
  auto s = testing::make_impact_scene();
  const Mesh& m = s.mesh;
  const double h = s.h;
  const double Rd = 14 * h, Dd = 18 * h;  // the damaged block's outer and lower faces (nodes)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      s.vf(kGraphite, i, j) = testing::box_fraction(m, i, j, 0.0, 1.0, -1.0, 0.0);
      if (m.x_cell(i) < Rd && m.y_cell(j) > -Dd && m.y_cell(j) < 0.0) s.damage(kGraphite, i, j) = 1;
    }
  // Damaged graphite thrown above the surface, far out: not target damage.
  const int ie = testing::column_at(m, 0.7e-3), je = testing::row_at(m, 0.2e-3);
  s.vf(kGraphite, ie, je) = 1.0;
  s.damage(kGraphite, ie, je) = 1.0;
  // A deep, far cell with 30 % damaged graphite (the rest void): below the 0.5 threshold.
  const int id = testing::column_at(m, 0.9e-3), jd = testing::row_at(m, -0.9e-3);
  s.vf(kGraphite, id, jd) = 0.3;
  s.damage(kGraphite, id, jd) = 1.0;
  // Damage just under one half is not failure (state/state.hpp is_failed).
  s.damage(kGraphite, testing::column_at(m, 0.5e-3), testing::row_at(m, -0.5e-3)) = 0.4999;
  testing::finish_scene(s);

  const auto z = diagnostics::target_damage_zone(m, s.state, s.controls);
  EXPECT_EQ(z.cells, 14 * 18);
  EXPECT_NEAR(z.radius, Rd, 1e-9 * h);
  EXPECT_NEAR(z.depth, Dd, 1e-9 * h);

  s.controls.fraction_threshold = 0.25;
  const auto z2 = diagnostics::target_damage_zone(m, s.state, s.controls);
  EXPECT_EQ(z2.cells, 14 * 18 + 1);
  EXPECT_NEAR(z2.radius, m.x_node(id + 1), 1e-12);
  EXPECT_NEAR(z2.depth, -m.y_node(jd), 1e-12);
}

TEST(DiagnosticsDamageZone, NoDamageGivesZero) {
  auto s = testing::make_impact_scene();
  for (int j = 0; j < s.mesh.ny; ++j)
    for (int i = 0; i < s.mesh.nx; ++i)
      s.vf(kGraphite, i, j) = testing::box_fraction(s.mesh, i, j, 0.0, 1.0, -1.0, 0.0);
  testing::finish_scene(s);
  const auto z = diagnostics::target_damage_zone(s.mesh, s.state, s.controls);
  EXPECT_EQ(z.cells, 0);
  EXPECT_EQ(z.radius, 0.0);
  EXPECT_EQ(z.depth, 0.0);
}

}  // namespace
}  // namespace crater
