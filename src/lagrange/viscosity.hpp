#pragma once
// Directional artificial viscosity (quadratic + linear, compression only) with a Christensen
// monotonic limiter, so smooth convergent flow (e.g. Noh's pre-shock region) is not heated:
//   q_x = rho (1 - psi_x) (c_q du^2 + c_l c |du|)   when du < 0 and the x-flux divergence < 0,
// du the x-velocity jump across the cell, psi_x = max(0, min(1, (r_l + r_r)/2, 2 r_l, 2 r_r)),
// r the ratios of neighbouring velocity gradients (Caramana, Shashkov & Whalen 1998, §3; Benson
// 1992, §3.4). q_x acts on x faces only and q_y on y faces, so the energy stays compatible.
// Optionally (numerics.q_expansion = c_e > 0) a linear term also acts in expansion, as a tension
//   q_x = -rho (1 - psi_x) c_e c du                when du > 0 and the x-flux divergence > 0,
// with the same limiter: it damps the lattice ringing of a sudden release (a stiff liquid against
// a light gas) and vanishes in a smooth rarefaction (psi = 1); its work -q dV is >= 0 (heating).
// With numerics.q_expansion_limiter = "oscillation" the expansion term takes instead
//   psi_x = clamp(1 + min(r_l, r_r), 0, 1):
// 1 unless a neighbour's jump has the opposite sign (0 for odd-even ringing), so the kinks at a
// rarefaction's head and tail (r = 0) are not smeared.
// With numerics.q_expansion_interface > 0 the cells within q_expansion_interface_cells of a
// material interface take that coefficient instead (lagrange/interface_band.hpp); the band must
// be marked before this is called.
#include "core/workspace.hpp"
#include "setup/problem.hpp"

namespace crater {

// The expansion coefficient c_e of cell c: numerics.q_expansion_interface inside the interface
// band (when that option is on, `band`), numerics.q_expansion elsewhere.
[[nodiscard]] inline double expansion_coefficient(const Numerics& num, const Workspace& ws,
                                                  std::size_t c, bool band) {
  return band && ws.interface_band[c] ? num.q_expansion_interface : num.q_expansion;
}

void compute_viscosity(const Mesh& mesh, const State& s, const Numerics& num, Workspace& ws);

}  // namespace crater
