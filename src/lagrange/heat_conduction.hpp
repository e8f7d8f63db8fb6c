#pragma once
// Artificial heat conduction (Noh 1987, J. Comput. Phys. 72, §5): a conservative flux of internal
// energy between neighbouring cells that hold the same single material, active only where the
// flow is shocked (a face whose neighbour cells carry artificial viscosity):
//   H = -kappa grad e,  kappa = rho h (c_h1 c + c_h2 |du|),
// h the cell width across the face, c the sound speed, du the compressive velocity jump across
// the cell in that direction; kappa on a face is the mean of its two cells. It spreads the
// excess entropy a converging shock leaves where it forms (wall heating) instead of letting it
// sit in a few cells. Each face moves energy from one cell to the other, so total energy is
// exact; each face's transfer is capped at a quarter of what would equalise its two cells, so
// every new e is a convex combination of old ones (no new extrema, any time step). Off when
// numerics.heat_linear = heat_quadratic = 0 (the default).
#include "core/workspace.hpp"
#include "setup/problem.hpp"
#include "state/state.hpp"

namespace crater {

// Applies one step dt of conduction to the cell energies of s (after the remap, on the fixed
// mesh), with the viscosity of this step in ws.q_x, ws.q_y and the velocities in s.u, s.v.
void conduct_heat(const Mesh& mesh, const Numerics& num, double dt, State& s, Workspace& ws);

}  // namespace crater
