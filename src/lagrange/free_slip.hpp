#pragma once
// numerics.slip_acceleration = "free": a frictionless contact between the projectile's materials
// and the rest in the Lagrange phase, on top of numerics.projectile_slip (state/slip_velocity.hpp).
//
// With one acceleration per node ("shared"), the shear that the projectile's cells put on a node
// they share with a target or a fluid drags that node's other mass along: a numerical friction
// over a layer one cell thick, which falls with the cell size. On a nearly rigid sphere in a
// fluid it is the part of the drag that does not converge (docs/numerics.md, "Session 16"). Here
// each side of such a node takes its own tangential acceleration from its own stresses:
//   F_p = the corner forces of the projectile side's partial stresses (sum over its materials of
//         vf_k p_k, its volume share of q, vf_k S_k), F_t = F - F_p,
//   du += dt [(F_p / m_p - F_t / m_t) . t] t,   t the interface tangent (the side fraction's
//         normal rotated), so the normal motion stays shared (contact) and the mean velocity,
//         u += dt F / m, is unchanged: momentum is conserved as before. The side with the
//         smaller share of the node takes, in place of its own F . t / m, the sum of its F . t
//         over the sliding nodes of the node's 3 x 3 block over the sum of its masses there
//         (session 25: a sliver's own force/mass is ill-conditioned and reversed the sliding
//         beside a rigid sphere's equator at 12.5 um).
// The projectile side's solids are strained by their side's velocity u + (1 - chi) du and the
// other side's by u - chi du (stress_update.cpp), and the work each side's stresses do on the
// relative motion, dt (1 - chi) du_mid F_p.t and -dt chi du_mid F_t.t, which is the change of
// the relative motion's kinetic energy, comes out of that side's internal energy in the node's
// four cells (shared by their side masses), so the total energy is kept.
//
// numerics.slip_friction = mu > 0 adds Coulomb friction to the sliding: the sides press on each
// other with N = chi F.n - F_p.n, and friction takes at most mu N dt of impulse a step from the
// relative motion (sticking where that stops it); its work becomes heat on both sides by mass.
//
// Only interior nodes where each side holds at least kMinSideShare of the mass slide: a side
// with a sliver of mass would take an acceleration F / m of no meaning. Nor do nodes whose cells
// are mostly void (kMaxVoidShare): there the sides are not in contact.
#include "core/workspace.hpp"
#include "setup/problem.hpp"

namespace crater {

inline constexpr double kMinSideShare = 0.02;
// ... and where void fills less than this share of the node's four cells (the sides touch).
inline constexpr double kMaxVoidShare = 0.9;

// At the start of the step (the state's masses, which the Lagrange phase does not change): each
// cell's side masses (ws.slip_cell_mass_p/t), each node's four cells' sums (slip_mass_p/t), the
// sliding nodes and their side-velocity weights 1 - chi and -chi (slip_wp/wt, 0 at the others),
// and the relative velocity at the start (slip_du0/dv0).
void free_slip_shares(const Problem& pb, const State& s, Workspace& ws);

// After `accelerate`: the relative velocity's tangential update at the sliding nodes (s.slip_u,
// s.slip_v) and the work of each side on it (ws.slip_work_p/t). Needs the predictor's half-step
// pressures and deviators, and the cell forces q that accelerate used.
void free_slip_accelerate(const Problem& pb, State& s, double dt, Workspace& ws);

// After `lagrange_correct`: that work taken from each side's internal energy in the node's cells.
void free_slip_work(const Problem& pb, State& s, const Workspace& ws);

}  // namespace crater
