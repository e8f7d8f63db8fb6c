#pragma once
// Mass and energy that cross the mesh boundary (outward positive), accumulated in
// State::mass_out and State::energy_out so that the conservation diagnostics can tell what left
// through an outflow (or entered through a fixed-velocity) boundary from what the scheme lost
// (docs/output.md, "Conservation"). Only outflow and fixed-velocity sides count: walls and the
// axis carry no flux.
//
// Per step: the Lagrange phase's work of the boundary cells' normal stress on the volume their
// boundary faces sweep, (p + q - s_nn) dV_out (the p dV of an open boundary), plus the shear
// traction's -s_nt u_t A dt, and in each remap
// sweep the material mass, internal energy and kinetic energy through the boundary faces of
// that direction, the kinetic energy as the face's mass flux times half the square of the mean
// velocity of the face's two nodes. The mass is exact (the cell update uses these fluxes); the
// energy is exact for uniform flow and otherwise approximates the scheme's discrete boundary
// terms (measured in tests/test_boundary_flow.cpp).
#include "core/workspace.hpp"
#include "remap/sweep.hpp"
#include "setup/problem.hpp"
#include "state/state.hpp"

namespace crater {

// After the corrector's face fluxes (ws.vol_flux_x/y over dt with the time-centred velocity),
// with the half-step driving pressure, viscosity and deviator of the cells, and s.u, s.v (u^n)
// and ws.u1, ws.v1 (u^{n+1}).
void add_boundary_work(const Problem& pb, const Workspace& ws, double dt, State& s);
// After remap_cells(dir) and before remap_momentum(dir).
void add_boundary_remap_flow(Direction dir, const Problem& pb, const Workspace& ws, State& s);

}  // namespace crater
