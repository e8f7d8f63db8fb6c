#pragma once
// numerics.projectile_slip: two momenta at the nodes the projectile shares with the rest
// (docs/numerics.md, "Projectile slip"): the relative velocity's definition, initial value,
// boundary conditions and kinetic energy here; its remap in remap/remap_momentum.cpp.
//
// With one velocity per node, a node shared by the projectile and the target pools their
// momenta, and every remap sweep carries that pooled velocity out with both sides' mass: the
// tangential velocity jump of the interface (a slip line in an inviscid fluid) spreads over the
// cells beside it and its kinetic energy becomes heat there (slab_slide.toml: 1.6 % of the
// slab's KE over 20 rows). With slip, such a node also carries the relative velocity of the two
// sides, du = u_p - u_t (State::slip_u, slip_v), tangential to their interface; the node velocity
// (u, v) stays the mass-weighted mean, u = (m_p u_p + m_t u_t) / m, so
//     u_p = u + (1 - chi) du,   u_t = u - chi du,   chi = m_p / m,
// and the node's kinetic energy is m u^2 / 2 + mu du^2 / 2 with mu = m_p m_t / m.
//  - Lagrange phase: the sides share the node's acceleration, so du is unchanged (no friction;
//    the mesh, the volume changes and the work use the mean velocity, which keeps the energy
//    balance of the phase exact). The materials are transported with the mean velocity too:
//    per-side transport was tried (branch experiment/slip-transport) and is not used (its
//    sides' fluxes do not add up to the mesh's in tilted mixed cells; docs/numerics.md).
//  - Remap: each side's mass leaves a node with its own side's velocity (limited donor value of
//    that side), and each side's momentum is updated with its own mass fluxes; the new du is
//    the difference of the two new side velocities (each bounded by its side's old velocities
//    at the node and its two neighbours along the sweep, as the mean velocity is), with its
//    component along the interface normal (the gradient of the projectile side's volume
//    fraction) removed: the sides slide along the interface and do not pass through it. Where a
//    side has left the node (less than 1e-6 of its mass), du = 0. The kinetic energy the remap
//    loses, the relative motion's included, becomes heat (numerics.kinetic_energy_fix).
// Boundaries: du has no normal component at walls and the axis, zero gradient at outflow sides
// and is 0 at fixed-velocity ones.
#include <cstddef>
#include <vector>

#include "mesh/mesh.hpp"
#include "setup/problem.hpp"
#include "state/boundary.hpp"
#include "state/state.hpp"

namespace crater {

// Per material, 1 on the projectile's side (diagnostics.projectile_materials), 0 otherwise.
std::vector<char> projectile_side(const Problem& pb);

// Interior cell (i, j)'s mass and its projectile side's mass, as totals() counts them; 0 for a
// cell outside the interior (ghost). `side`: projectile_side().
void cell_side_masses(const Mesh& m, const State& s, const std::vector<char>& side, int i, int j,
                      double& total, double& projectile);

// Per cell, the projectile side's mass and momentum per unit volume and its volume fraction:
// what setup knows of the sides before the first step.
struct SideMoments {
  std::vector<double> mass, mom_x, mom_y, fraction;
  void resize(std::size_t ncells) {
    for (auto* a : {&mass, &mom_x, &mom_y, &fraction}) a->assign(ncells, 0.0);
  }
};

// The initial relative velocities (State::slip_u, slip_v, allocated here) at the nodes both
// sides share: each side's mass-weighted velocity over the node's interior cells, as the node
// velocity itself (setup/objects.hpp node_velocities_from_cells), their difference less its
// normal component. `mom_x`, `mom_y`: the cells' total momentum per unit volume.
void initial_slip_velocities(const Mesh& m, const Boundaries& bc, const std::vector<double>& mom_x,
                             const std::vector<double>& mom_y, SideMoments& sides, State& s);

// Each interior cell's mass and its projectile side's mass (0 in ghost cells), as totals() and
// slip_kinetic_energy() count them. `side`: projectile_side(), built once (Workspace::slip_side)
// so that the time loop allocates nothing.
void side_cell_masses(const Mesh& m, const std::vector<char>& side, const State& s,
                      std::vector<double>& total, std::vector<double>& projectile);

// After a step that moved mass between the sides within cells (the clean-up hands slivers and
// dust to another material): at each node with relative motion whose projectile share changed
// from what `total_before`, `projectile_before` (side_cell_masses) gave, the mass that changed
// sides joins its new side with its old side's velocity (momentum kept per side, the mean
// velocity unchanged), and the relative motion's kinetic energy that this merge frees heats the
// node's cells in proportion to their mass, so the total stays exact. `node_heat` (node-sized)
// holds on return the energy each node freed per unit of its mass.
void merge_side_mass_changes(const Mesh& m, const std::vector<char>& side,
                             const std::vector<double>& total_before,
                             const std::vector<double>& projectile_before,
                             std::vector<double>& node_heat, State& s);

// The relative velocity's boundary conditions (above), on the boundary and ghost nodes.
void apply_slip_boundaries(const Mesh& m, const Boundaries& bc, std::vector<double>& du,
                           std::vector<double>& dv);

// Unit normal (nx, ny) at node (i, j) of the projectile side's volume fraction `fraction`
// (cell-sized, one ghost layer filled): the gradient over the 4 x 4 cells around the node;
// false where the node's own four cells give the fraction no gradient.
bool side_normal(const Mesh& m, const std::vector<double>& fraction, int i, int j, double& nx,
                 double& ny);

// Kinetic energy of the relative motion, sum over the nodes of mu du^2 / 2 with the nodal side
// masses (a quarter of each interior cell's), the part State::u, v do not carry.
double slip_kinetic_energy(const Mesh& m, const std::vector<char>& side, const State& s);

}  // namespace crater
