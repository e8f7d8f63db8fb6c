#include "diagnostics/projectile_outline.hpp"

#include <algorithm>
#include <cmath>

#include "diagnostics/material_classes.hpp"

namespace crater::diagnostics {

std::vector<Polyline> projectile_outline(const Mesh& m, const State& s,
                                         const ImpactDiagnosticsControls& d) {
  const int mirror = m.axisymmetric() ? 1 : 0;
  const auto nxl = static_cast<std::size_t>(m.nx + mirror);
  std::vector<double> xs, ys, f;
  xs.reserve(nxl);
  if (mirror) xs.push_back(-m.x_cell(0));
  for (int i = 0; i < m.nx; ++i) xs.push_back(m.x_cell(i));
  for (int j = 0; j < m.ny; ++j) ys.push_back(m.y_cell(j));
  f.reserve(nxl * ys.size());
  for (int j = 0; j < m.ny; ++j)
    for (int i = -mirror; i < m.nx; ++i) {
      const double v = projectile_fraction(s, d, m.cell(std::max(i, 0), j));
      f.push_back(std::isfinite(v) ? v : 0.0);
    }
  std::vector<Polyline> lines = contour_lines(xs, ys, f, d.outline_fraction);
  for (auto& pl : lines)
    for (double& x : pl.x) x = std::max(x, 0.0);
  return lines;
}

}  // namespace crater::diagnostics
