#pragma once
// Per-cell volume fractions of the classes of material the impact diagnostics measure: the
// projectile (all its materials, damaged or not), intact target (target materials with damage
// < 0.5) and damaged target (>= 0.5, state/state.hpp is_failed). Materials without a strength
// model have no damage and count as intact. Cell index c is a padded Mesh::cell index.
#include <cstddef>

#include "setup/problem.hpp"

namespace crater::diagnostics {

inline bool material_failed(const MaterialState& ms, std::size_t c) {
  return ms.has_strength() && is_failed(ms.damage[c]);
}

// Whether a class fraction counts as "material present" (false for NaN, as in a failed state).
inline bool present(double fraction, const ImpactDiagnosticsControls& d) {
  return fraction >= d.fraction_threshold;
}

// Sum of the projectile materials' volume fractions in cell c.
inline double projectile_fraction(const State& s, const ImpactDiagnosticsControls& d,
                                  std::size_t c) {
  double f = 0.0;
  for (int m : d.projectile_materials) f += s.mat[static_cast<std::size_t>(m)].vf[c];
  return f;
}

// Sum of the volume fractions of target materials that are intact (`failed` false) or damaged
// (`failed` true) in cell c.
inline double target_fraction(const State& s, const ImpactDiagnosticsControls& d, std::size_t c,
                              bool failed) {
  double f = 0.0;
  for (int m : d.target_materials) {
    const MaterialState& ms = s.mat[static_cast<std::size_t>(m)];
    if (material_failed(ms, c) == failed) f += ms.vf[c];
  }
  return f;
}

}  // namespace crater::diagnostics
