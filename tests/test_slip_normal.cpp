// The interface normal of the projectile side at a node (state/slip_velocity.hpp side_normal),
// which free slip slides along and the slip remap removes du's normal part with: the gradient of
// the side's volume fraction over the 4 x 4 cells around the node (session 22).
//  - A straight interface at 30 degrees to the mesh, its cells' fractions the exact areas: at
//    every node whose four cells hold some of the side, the normal is within 4 degrees of the
//    true one (measured: 1.9), where the node's own 2 x 2 gradient (the normal before session
//    22) points along the diagonal, 15 degrees off, at the nodes where one cell alone holds the
//    side (45 - theta for an interface at theta < 45 degrees to the mesh).
//  - On the axis of an axisymmetric mesh the normal is along the axis to round-off.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "mesh/mesh.hpp"
#include "state/slip_velocity.hpp"

namespace crater {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::vector<double> unit_nodes(int n) {
  std::vector<double> x(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) x[static_cast<std::size_t>(i)] = i;
  return x;
}

// Area fraction of unit cell (i, j) on the side where nx x + ny y > d, by 400 x 400 midpoint
// samples (error below 1e-5 of the cell for a straight line).
double half_plane_fraction(int i, int j, double nx, double ny, double d) {
  constexpr int k = 400;
  int inside = 0;
  for (int b = 0; b < k; ++b)
    for (int a = 0; a < k; ++a) {
      const double x = i + (a + 0.5) / k, y = j + (b + 0.5) / k;
      inside += nx * x + ny * y > d ? 1 : 0;
    }
  return static_cast<double>(inside) / (k * k);
}

double angle_deg(double ax, double ay, double bx, double by) {
  return std::acos(std::clamp(ax * bx + ay * by, -1.0, 1.0)) * 180.0 / kPi;
}

TEST(SlipNormal, StraightInterfaceAt30DegreesWithinFourDegrees) {
  const int n = 16;
  const Mesh m(Geometry::planar, unit_nodes(n), unit_nodes(n));
  // The side lies where n . x > d, n at 30 degrees to x: its volume fraction grows along n.
  const double tx = std::cos(kPi / 6.0), ty = std::sin(kPi / 6.0), d = 9.3;
  std::vector<double> f(m.cell_count(), 0.0);
  for (int j = -1; j <= n; ++j)
    for (int i = -1; i <= n; ++i) f[m.cell(i, j)] = half_plane_fraction(i, j, tx, ty, d);
  double worst_new = 0.0, worst_old = 0.0;
  int nodes = 0, single = 0;
  for (int j = 3; j <= n - 3; ++j)
    for (int i = 3; i <= n - 3; ++i) {
      const double c[4] = {f[m.cell(i - 1, j - 1)], f[m.cell(i, j - 1)], f[m.cell(i - 1, j)],
                           f[m.cell(i, j)]};
      const int holding =
          static_cast<int>(std::count_if(c, c + 4, [](double v) { return v > 0.0; }));
      const bool partial = holding > 0 && std::any_of(c, c + 4, [](double v) { return v < 1.0; });
      if (!partial) continue;
      double nx, ny;
      ASSERT_TRUE(side_normal(m, f, i, j, nx, ny)) << i << ", " << j;
      EXPECT_NEAR(std::hypot(nx, ny), 1.0, 1e-12);
      worst_new = std::max(worst_new, angle_deg(nx, ny, tx, ty));
      // The node's own 2 x 2 gradient (sw, se, nw, ne), as before session 22.
      const double gx = (c[1] + c[3]) - (c[0] + c[2]), gy = (c[2] + c[3]) - (c[0] + c[1]);
      const double g = std::hypot(gx, gy);
      const double old_err = angle_deg(gx / g, gy / g, tx, ty);
      worst_old = std::max(worst_old, old_err);
      ++nodes;
      if (holding == 1) {
        ++single;
        EXPECT_NEAR(old_err, 15.0, 1e-9);  // a diagonal (45 degrees) against the true 30
      }
    }
  std::printf(
      "[slip normal] 30-degree interface: %d nodes (%d with one cell holding the side); "
      "worst angle %.2f degrees (node's own 2 x 2 gradient: %.2f)\n",
      nodes, single, worst_new, worst_old);
  ASSERT_GT(single, 0);  // the nodes the wide stencil is for are in the sample
  EXPECT_LT(worst_new, 4.0);
  EXPECT_GT(worst_old, 10.0);
}

TEST(SlipNormal, AlongTheAxisOnTheAxis) {
  const int n = 12;
  const Mesh m(Geometry::axisymmetric, unit_nodes(n), unit_nodes(n));
  // A sphere of radius 5.3 centred on the axis at z = 6: fractions by sampling, ghosts mirrored
  // across the axis (r < 0).
  std::vector<double> f(m.cell_count(), 0.0);
  for (int j = -1; j <= n; ++j)
    for (int i = -1; i <= n; ++i) {
      const int ii = i < 0 ? -1 - i : i;
      constexpr int k = 50;
      int inside = 0;
      for (int b = 0; b < k; ++b)
        for (int a = 0; a < k; ++a) {
          const double r = ii + (a + 0.5) / k, z = j + (b + 0.5) / k - 6.0;
          inside += r * r + z * z < 5.3 * 5.3 ? 1 : 0;
        }
      f[m.cell(i, j)] = static_cast<double>(inside) / (k * k);
    }
  int checked = 0;
  for (int j = 0; j <= n; ++j) {
    double nx, ny;
    if (!side_normal(m, f, 0, j, nx, ny)) continue;
    ++checked;
    EXPECT_NEAR(nx, 0.0, 1e-12) << "node (0, " << j << ")";
    EXPECT_NEAR(std::abs(ny), 1.0, 1e-12);
    EXPECT_GT(ny * (6.0 - j), 0.0) << "points into the sphere";
  }
  EXPECT_GE(checked, 2);  // the poles at z = 0.7 and 11.3 lie in rows 0 and 11
}

}  // namespace
}  // namespace crater
