#include "support/impact_scene.hpp"

#include <algorithm>

namespace crater::testing {

ImpactScene make_impact_scene() {
  ImpactScene s;
  s.h = 25e-6;
  AxisSpec x{0.0, 1e-3, s.h, 0.0, 0.5e-3, 1.1, 0.0};
  AxisSpec y{-1e-3, 0.5e-3, s.h, 0.5e-3, 0.0, 1.1, 0.0};
  s.mesh = Mesh(Geometry::axisymmetric, build_axis(x), build_axis(y));
  s.state.resize(3, s.mesh.cell_count(), s.mesh.node_count());
  for (int m : {kSteel, kGraphite})
    s.state.mat[static_cast<std::size_t>(m)].enable_strength(s.mesh.cell_count());
  ImpactDiagnosticsControls& d = s.controls;
  d.enabled = true;
  d.projectile_materials = {kSteel};
  d.target_materials = {kGraphite};
  d.surface = 0.0;
  d.projectile_diameter = 0.5e-3;
  d.fraction_threshold = 0.5;
  d.outline_fraction = 0.5;
  d.crater_min_depth = s.h;
  return s;
}

double box_fraction(const Mesh& m, int i, int j, double x0, double x1, double y0, double y1) {
  const double a0 = std::max(x0, m.x_node(i)), a1 = std::min(x1, m.x_node(i + 1));
  const double b0 = std::max(y0, m.y_node(j)), b1 = std::min(y1, m.y_node(j + 1));
  if (!(a1 > a0) || !(b1 > b0)) return 0.0;
  return m.box_volume(a0, a1, b0, b1) / m.volume[m.cell(i, j)];
}

double sampled_fraction(const Mesh& m, int i, int j,
                        const std::function<bool(double, double)>& inside, int n) {
  double in = 0.0, all = 0.0;
  for (int b = 0; b < n; ++b)
    for (int a = 0; a < n; ++a) {
      const double x = m.x_node(i) + (a + 0.5) / n * m.width_x(i);
      const double y = m.y_node(j) + (b + 0.5) / n * m.width_y(j);
      const double w = m.axisymmetric() ? x : 1.0;
      all += w;
      if (inside(x, y)) in += w;
    }
  return in / all;
}

int column_at(const Mesh& m, double x) {
  for (int i = 0; i < m.nx; ++i)
    if (x < m.x_node(i + 1)) return i;
  return m.nx - 1;
}

int row_at(const Mesh& m, double y) {
  for (int j = 0; j < m.ny; ++j)
    if (y < m.y_node(j + 1)) return j;
  return m.ny - 1;
}

void finish_scene(ImpactScene& s) {
  const double rho0[3] = {0.0, 7830.0, 2265.0};
  for (int j = 0; j < s.mesh.ny; ++j)
    for (int i = 0; i < s.mesh.nx; ++i) {
      double rest = 1.0;
      for (int m : {kSteel, kGraphite}) {
        const double f = s.vf(m, i, j);
        rest -= f;
        s.state.mat[static_cast<std::size_t>(m)].rho[s.mesh.cell(i, j)] = f > 0.0 ? rho0[m] : 0.0;
      }
      s.vf(0, i, j) = std::max(0.0, rest);
    }
}

}  // namespace crater::testing
