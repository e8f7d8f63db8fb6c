// One time step of crater: the algorithm in one place (DESIGN §3).
//
//   Lagrange phase (staggered, predictor-corrector)
//     1. artificial viscosity from u^n
//     2. predictor: half-step volume change with u^n -> p^{n+1/2} of every material
//     3. accelerate: u^{n+1} from the forces of p^{n+1/2} + q
//     4. corrector: energies and densities from the volume change of (u^n + u^{n+1})/2;
//        solids: deviatoric work, then the stress update (Jaumann, radial return, damage)
//     5. mixed-cell pressure relaxation; failed solids stretched below zero pressure open
//        into void (cracks, optional)
//   Remap phase (directionally split, the order alternating each step)
//     6. sweep 1: material volume/mass/energy fluxes (Youngs PLIC), cell update, momentum
//     7. sweep 2: the same in the other direction, back to the fixed mesh volumes
//     8. clean-up of tiny fractions; artificial heat conduction (optional); EOS and mixture
//        for the next step
#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "core/boundary_flow.hpp"
#include "core/simulation.hpp"
#include "lagrange/absorbing_boundary.hpp"
#include "lagrange/crack_opening.hpp"
#include "lagrange/eos_update.hpp"
#include "lagrange/free_slip.hpp"
#include "lagrange/heat_conduction.hpp"
#include "lagrange/lagrange_step.hpp"
#include "lagrange/pressure_relaxation.hpp"
#include "lagrange/strain_partition.hpp"
#include "lagrange/stress_update.hpp"
#include "lagrange/viscosity.hpp"
#include "remap/cleanup.hpp"
#include "remap/sweep.hpp"
#include "state/slip_velocity.hpp"

namespace crater {

void Simulation::throw_inverted_cell(std::size_t c, double dt) const {
  const Mesh& m = problem_.mesh;
  const auto [i, j] = m.cell_ij(c);
  double speed = 0.0;  // the fastest of its nodes at the end of the step
  for (const std::size_t n :
       {m.node(i, j), m.node(i + 1, j), m.node(i, j + 1), m.node(i + 1, j + 1)})
    speed = std::max(speed, std::hypot(ws_.u1[n], ws_.v1[n]));
  throw PhysicsError(
      fmt::format(
          "cell ({}, {}) [x = {:.6g}, y = {:.6g}] turned inside out in the Lagrange phase "
          "of step {}, t = {:.6g} s (dt = {:.3g} s): its volume, or a material's share of "
          "it, is not positive; its fastest node moves at {:.4g} m/s, {:.3g} cells per step",
          i, j, m.x_cell(i), m.y_cell(j), state_.step, state_.time, dt, speed,
          speed * dt / std::min(m.width_x(i), m.width_y(j))),
      state_.step, state_.time, i, j, "");
}

void Simulation::hydro_step(double dt) {
  const Mesh& m = problem_.mesh;
  const auto& mats = problem_.materials;
  const auto& bc = problem_.boundaries;
  State& s = state_;

  // Lagrange phase. (Viscosity was computed with the time step, from u^n.)
  const bool area_weighted = m.axisymmetric() && problem_.numerics.rz_area_weighted;
  compute_node_mass(m, bc, s, area_weighted, ws_);
  if (ws_.free_slip) free_slip_shares(problem_, s, ws_);
  compute_face_fluxes(m, 0.5 * dt, s.u, s.v, s.u, s.v, ws_);
  lagrange_predict(mats, m, s, 0.5 * dt, ws_);
  fill_cell_ghosts(m, bc, ws_.p_force);
  fill_cell_ghosts(m, bc, ws_.q_x);
  fill_cell_ghosts(m, bc, ws_.q_y);
  if (ws_.has_strength) {
    compute_strain_shares(problem_, s, ws_);
    cell_deviators(problem_, s, ws_, dt);
  }
  boundary_impedances(problem_, s, ws_);
  accelerate(m, bc, s, dt, area_weighted, ws_);
  if (ws_.free_slip) free_slip_accelerate(problem_, s, dt, ws_);
  compute_face_fluxes(m, dt, s.u, s.v, ws_.u1, ws_.v1, ws_);
  compute_work_fluxes(m, dt, s.u, s.v, ws_.u1, ws_.v1, area_weighted, ws_);
  add_boundary_work(problem_, ws_, dt, s);
  if (const long bad = lagrange_correct(mats, m, area_weighted, dt, s, ws_); bad >= 0)
    throw_inverted_cell(static_cast<std::size_t>(bad), dt);
  if (ws_.free_slip) free_slip_work(problem_, s, ws_);
  if (ws_.has_strength) update_stresses(problem_, s, ws_, dt);
  if (problem_.numerics.pressure_relaxation) relax_pressures(problem_, s, ws_);
  if (problem_.numerics.crack_opening && ws_.has_strength) open_cracks(problem_, s);
  s.u.swap(ws_.u1);
  s.v.swap(ws_.v1);

  // Remap phase.
  const bool x_first = (s.step % 2) == 0;
  const Direction first = x_first ? Direction::x : Direction::y;
  const Direction second = x_first ? Direction::y : Direction::x;
  remap_cells(first, false, problem_, s, ws_);
  add_boundary_remap_flow(first, problem_, ws_, s);
  remap_momentum(first, problem_, s, ws_);
  remap_cells(second, true, problem_, s, ws_);
  add_boundary_remap_flow(second, problem_, ws_, s);
  remap_momentum(second, problem_, s, ws_);
  // With slip, mass the clean-up hands to the other side takes its side's momentum along.
  if (!s.slip_u.empty())
    side_cell_masses(problem_.mesh, ws_.slip_side, s, ws_.cell_mass_post, ws_.cell_mass_post_p);
  clean_small_fractions(problem_, s);
  if (!s.slip_u.empty())
    merge_side_mass_changes(problem_.mesh, ws_.slip_side, ws_.cell_mass_post, ws_.cell_mass_post_p,
                            ws_.ke_defect, s);
  conduct_heat(m, problem_.numerics, dt, s, ws_);

  prepare_state();
}

}  // namespace crater
