#include "diagnostics/damage_zone.hpp"

#include <algorithm>

#include "diagnostics/material_classes.hpp"

namespace crater::diagnostics {

DamageZone target_damage_zone(const Mesh& m, const State& s, const ImpactDiagnosticsControls& d) {
  DamageZone z;
  for (int j = 0; j < m.ny; ++j) {
    // Only the target below the original surface: damaged ejecta and rim above it do not count.
    if (!(m.y_cell(j) < d.surface)) continue;
    for (int i = 0; i < m.nx; ++i) {
      if (!present(target_fraction(s, d, m.cell(i, j), true), d)) continue;
      ++z.cells;
      z.radius = std::max(z.radius, m.x_node(i + 1));
      z.depth = std::max(z.depth, d.surface - m.y_node(j));
    }
  }
  return z;
}

}  // namespace crater::diagnostics
