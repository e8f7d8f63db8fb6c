#pragma once
// The apparent crater: per radial column, the depth below the original surface of the first
// intact target material found going down from the surface (projectile material, void and
// damaged target above it do not count), and the crater's diameter, depth and volume from that
// profile. Definitions: docs/diagnostics.md.
#include <vector>

#include "setup/problem.hpp"

namespace crater::diagnostics {

struct CraterProfile {
  std::vector<double> r;      // column centres (m)
  std::vector<double> depth;  // profile depth >= 0 (m); a column without intact target below the
                              // surface is open to the mesh bottom: depth = surface - y_lo
};

struct CraterMeasures {
  int columns = 0;      // columns from the axis out whose depth exceeds crater_min_depth
  double radius = 0.0;  // where the profile falls to crater_min_depth (m)
  double depth = 0.0;   // deepest profile point of those columns (m)
  double volume = 0.0;  // integral of the profile over those columns: sum of depth x footprint
                        // (RZ: pi (r1^2 - r0^2); planar: x width, per unit length) (m^3)
  [[nodiscard]] double diameter() const { return 2.0 * radius; }
};

[[nodiscard]] CraterProfile crater_profile(const Mesh& m, const State& s,
                                           const ImpactDiagnosticsControls& d);

[[nodiscard]] CraterMeasures crater_measures(const Mesh& m, const CraterProfile& p,
                                             const ImpactDiagnosticsControls& d);

}  // namespace crater::diagnostics
