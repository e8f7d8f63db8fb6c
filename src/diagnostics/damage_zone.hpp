#pragma once
// Extent of the damaged target: the largest radius and the largest depth below the original
// surface of the cells below the surface where damaged (>= 0.5) target material is present.
// Cell resolution: the zone reaches the outer (r) and lower (z) faces of those cells.
#include "setup/problem.hpp"

namespace crater::diagnostics {

struct DamageZone {
  long cells = 0;       // interior cells below the surface holding damaged target
  double radius = 0.0;  // m; 0 when no cell is damaged
  double depth = 0.0;   // m below the surface
};

[[nodiscard]] DamageZone target_damage_zone(const Mesh& m, const State& s,
                                            const ImpactDiagnosticsControls& d);

}  // namespace crater::diagnostics
