#pragma once
// Absorbing (viscous, Lysmer–Kuhlemeyer) boundaries: `boundaries.SIDE = "absorbing"`.
//
// The world outside an absorbing side is the same material at rest, holding the pressure it
// started with. A boundary node feels the stresses of its interior cells only, the far field's
// initial pressure in place of its ghost cells', and the traction of a dashpot on its share of
// the boundary faces,
//     t = -Z_p u_n n - Z_s u_t,   Z_p = rho c_p,  Z_s = sqrt(rho G)   (Lysmer & Kuhlemeyer 1969),
// with rho, c_p (the longitudinal sound speed of the time step) and G of the boundary cell. For
// a plane wave at normal incidence that traction is the one the material beyond would exert, so
// the wave leaves without reflection; oblique waves and wavelengths of a few cells reflect a
// little. The dashpot is time-centred (Crank–Nicolson on the node's velocity: no time-step
// limit, and its work is exactly what the totals lose). Mass and energy still leave
// through the face with the remap, as at an outflow side; the ghost cells the remap reads stay
// zero-gradient copies.
//
// Why: the outflow side copies the interior velocity onto its nodes, which restrains nothing.
// In the study deck the far target drifts inward through the bottom and outer sides after the
// impact's waves reach them (KE in the outer cells 0.009 -> 0.039 J from 11 to 15 us, with the
// boundary flow turning into an inflow), the net energy error reaching 6-8e-3 (docs/numerics.md).
#include "core/workspace.hpp"
#include "setup/problem.hpp"
#include "state/boundary.hpp"
#include "state/state.hpp"

namespace crater {

struct AbsorbingSides {
  bool side[4] = {false, false, false, false};
  bool any = false;
  int nx = 0, ny = 0;

  // Node (i, j) lies on an absorbing side.
  [[nodiscard]] bool node_on(int i, int j) const {
    return (side[x_lo] && i == 0) || (side[x_hi] && i == nx) || (side[y_lo] && j == 0) ||
           (side[y_hi] && j == ny);
  }
  // Cell (i, j) is a ghost beyond an absorbing side (its stresses are the far field's).
  [[nodiscard]] bool beyond(int i, int j) const {
    return (side[x_lo] && i < 0) || (side[x_hi] && i >= nx) || (side[y_lo] && j < 0) ||
           (side[y_hi] && j >= ny);
  }
};

AbsorbingSides absorbing_sides(const Mesh& mesh, const Boundaries& bc);

// The dashpot of one boundary node: its force is (-cx u, -cy v).
struct NodeDashpot {
  double cx = 0.0, cy = 0.0;
};

// Z_p and Z_s of the interior cells along the absorbing sides (ws.impedance_p, _s; the far-field
// pressure ws.far_pressure was set once from the initial state). Every step, before accelerate.
void boundary_impedances(const Problem& pb, const State& s, Workspace& ws);

// Dashpot coefficients of node (i, j) on an absorbing side: Z times half of each of its boundary
// faces, face areas as the node forces use them (`area_weighted`: planar widths). With
// `ghost_faces` (the node's motion) also the faces beside ghost cells that its mass counts (the
// images across a wall or the axis at a corner); without (the energy the totals see leave) the
// interior faces only.
NodeDashpot node_dashpot(const Mesh& m, const AbsorbingSides& sides, const Workspace& ws, int i,
                         int j, bool area_weighted, bool ghost_faces);

}  // namespace crater
