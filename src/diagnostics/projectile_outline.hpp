#pragma once
// The projectile's outline: the level line (outline_fraction, default 0.5) of the projectile
// materials' summed volume fraction, taken through the interior cell centres. In RZ the
// lattice gets a mirror column at r = -r_0 (the axis is a symmetry line), so the outline meets
// the axis instead of stopping half a cell short; points are then clamped to r >= 0.
#include <vector>

#include "diagnostics/contour.hpp"
#include "setup/problem.hpp"

namespace crater::diagnostics {

[[nodiscard]] std::vector<Polyline> projectile_outline(const Mesh& m, const State& s,
                                                       const ImpactDiagnosticsControls& d);

}  // namespace crater::diagnostics
