#include "diagnostics/crater_profile.hpp"

#include <algorithm>

#include "diagnostics/material_classes.hpp"
#include "diagnostics/subcell_extent.hpp"

namespace crater::diagnostics {

namespace {

// The interior cell row just below the surface (its top face is the first node at or above it).
int surface_row(const Mesh& m, double surface) {
  for (int j = 0; j < m.ny; ++j)
    if (m.y_node(j + 1) >= surface) return j;
  return m.ny - 1;
}

}  // namespace

CraterProfile crater_profile(const Mesh& m, const State& s, const ImpactDiagnosticsControls& d) {
  CraterProfile p;
  p.r.resize(static_cast<std::size_t>(m.nx));
  p.depth.resize(static_cast<std::size_t>(m.nx));
  const int js = surface_row(m, d.surface);
  for (int i = 0; i < m.nx; ++i) {
    double top = m.y_node(0);  // no intact target: open to the bottom of the mesh
    for (int j = js; j >= 0; --j) {
      const double f = target_fraction(s, d, m.cell(i, j), false);
      if (!present(f, d)) continue;
      const bool last = j + 1 >= m.ny;
      const double f_above = last ? 0.0 : target_fraction(s, d, m.cell(i, j + 1), false);
      top = stacked_edge(m.y_node(j), 1.0, f, m.width_y(j), f_above, last ? 0.0 : m.width_y(j + 1));
      break;
    }
    p.r[static_cast<std::size_t>(i)] = m.x_cell(i);
    p.depth[static_cast<std::size_t>(i)] = std::max(0.0, d.surface - top);
  }
  return p;
}

CraterMeasures crater_measures(const Mesh& m, const CraterProfile& p,
                               const ImpactDiagnosticsControls& d) {
  CraterMeasures c;
  const double h = d.crater_min_depth;
  const int n = static_cast<int>(p.depth.size());
  while (c.columns < n && p.depth[static_cast<std::size_t>(c.columns)] > h) {
    const auto k = static_cast<std::size_t>(c.columns);
    c.depth = std::max(c.depth, p.depth[k]);
    c.volume += m.box_volume(m.x_node(c.columns), m.x_node(c.columns + 1), 0.0, p.depth[k]);
    ++c.columns;
  }
  if (c.columns == 0) return c;
  if (c.columns == n) {
    c.radius = m.x_node(n);  // the crater reaches the outer edge of the mesh
  } else {
    // The profile falls through h between the last crater column centre and the next one:
    // linear interpolation between the two centres.
    const auto k = static_cast<std::size_t>(c.columns - 1);
    const double d0 = p.depth[k], d1 = p.depth[k + 1];
    c.radius = p.r[k] + (d0 - h) / (d0 - d1) * (p.r[k + 1] - p.r[k]);
  }
  return c;
}

}  // namespace crater::diagnostics
