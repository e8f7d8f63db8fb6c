#include "core/simulation.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

#include "lagrange/absorbing_boundary.hpp"
#include "lagrange/eos_update.hpp"
#include "lagrange/interface_band.hpp"
#include "lagrange/timestep.hpp"
#include "lagrange/viscosity.hpp"
#include "state/boundary.hpp"
#include "state/slip_velocity.hpp"

namespace crater {

namespace {

// Sum of a cell's volume fractions (void included), and whether it is 1 to within 1e-6 (a NaN
// fraction fails).
double fraction_sum(const State& s, std::size_t c) {
  double sum = 0.0;
  for (const MaterialState& ms : s.mat) sum += ms.vf[c];
  return sum;
}
bool sums_to_one(double sum) {
  return std::abs(sum - 1.0) < 1e-6;
}

}  // namespace

Simulation::Simulation(const Problem& problem) : problem_(problem), state_(problem.initial) {
  if (problem_.materials.size() > 32)
    throw std::invalid_argument("crater supports at most 31 materials plus void");
  std::vector<bool> solid(problem_.materials.size(), false);
  for (std::size_t k = 1; k < solid.size(); ++k) {
    solid[k] = problem_.materials[k].strength.has_value();
    MaterialState& ms = state_.mat[k];
    if (solid[k] && !ms.has_strength()) ms.enable_strength(problem_.mesh.cell_count());
    // Porous solids start on the virgin intermediate surface, rho_i = rho0.
    if (solid[k] && problem_.materials[k].porosity)
      for (std::size_t c = 0; c < ms.rho_i.size(); ++c)
        if (ms.vf[c] > 0.0 && ms.rho_i[c] <= 0.0)
          ms.rho_i[c] = problem_.materials[k].porosity->rho0;
  }
  if (problem_.mesh.axisymmetric() && problem_.numerics.rz_area_weighted &&
      std::find(solid.begin(), solid.end(), true) != solid.end())
    throw std::invalid_argument(
        "numerics.rz_forces = \"area_weighted\" has no deviatoric (strength) forces yet: use "
        "\"volume\" with solid materials");
  ws_.allocate(problem_.mesh, solid);
  if (problem_.numerics.projectile_slip) {
    ws_.allocate_slip(problem_.mesh, projectile_side(problem_));
    if (problem_.numerics.free_slip) ws_.allocate_free_slip(problem_.mesh);
    if (state_.slip_u.size() != state_.u.size()) {
      state_.slip_u.assign(state_.u.size(), 0.0);
      state_.slip_v.assign(state_.u.size(), 0.0);
    }
  }
  prepare_state();
  // The far field beyond absorbing sides holds the initial pressure (a restart builds the
  // Simulation from the deck first, so it is the same).
  if (absorbing_sides(problem_.mesh, problem_.boundaries).any)
    ws_.allocate_absorbing(problem_.mesh, state_.pressure);
}

void Simulation::restore(const State& state, double last_dt, double cell_updates) {
  if (state.mat.size() != state_.mat.size() || state.u.size() != state_.u.size())
    throw std::invalid_argument("restore: the state does not fit this problem");
  state_ = state;
  // A state without the slip velocities (slip off when it was written) starts with none.
  if (problem_.numerics.projectile_slip && state_.slip_u.size() != state_.u.size()) {
    state_.slip_u.assign(state_.u.size(), 0.0);
    state_.slip_v.assign(state_.u.size(), 0.0);
  } else if (!problem_.numerics.projectile_slip) {
    state_.slip_u.clear();
    state_.slip_v.clear();
  }
  dt_ = last_dt;
  cell_updates_ = cell_updates;
  prepare_state();
}

void Simulation::prepare_state() {
  const Mesh& m = problem_.mesh;
  const auto& bc = problem_.boundaries;
  for (std::size_t k = 0; k < state_.mat.size(); ++k) {
    fill_cell_ghosts(m, bc, state_.mat[k].vf);
    if (k == 0) continue;
    fill_cell_ghosts(m, bc, state_.mat[k].rho);
    fill_cell_ghosts(m, bc, state_.mat[k].sie);
    if (!state_.mat[k].has_strength()) continue;
    MaterialState& ms = state_.mat[k];
    for (auto* a : {&ms.sxx, &ms.syy, &ms.eps_p, &ms.damage, &ms.rho_i})
      fill_cell_ghosts(m, bc, *a);
    fill_cell_ghosts(m, bc, ms.sxy, true, true);  // shear flips sign in a mirror
  }
  update_material_eos(problem_.materials, m, state_);
  update_mixture(problem_.materials, m, state_);
  apply_node_boundaries(m, bc, state_.u, state_.v);
  if (!state_.slip_u.empty()) apply_slip_boundaries(m, bc, state_.slip_u, state_.slip_v);
}

void Simulation::check_state() const {
  const Mesh& m = problem_.mesh;
  // Every step: a parallel scan that only says whether anything is wrong; the serial scan
  // below, which names the first bad cell, runs only when it is.
  bool bad = false;
#pragma omp parallel for schedule(static) reduction(|| : bad)
  for (int j = 0; j <= m.ny; ++j) {
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      bad = bad || !std::isfinite(state_.u[n]) || !std::isfinite(state_.v[n]);
      if (i == m.nx || j == m.ny) continue;
      const std::size_t c = m.cell(i, j);
      bad = bad || !sums_to_one(fraction_sum(state_, c));
      for (std::size_t k = 1; k < state_.mat.size(); ++k) {
        const MaterialState& ms = state_.mat[k];
        if (ms.vf[c] > 0.0)
          bad = bad || !std::isfinite(ms.rho[c]) || !std::isfinite(ms.sie[c]) ||
                !std::isfinite(ms.p[c]) || ms.rho[c] <= 0.0;
      }
    }
  }
  if (!bad) return;
  for (std::size_t k = 1; k < state_.mat.size(); ++k) {
    const MaterialState& ms = state_.mat[k];
    for (int j = 0; j < m.ny; ++j)
      for (int i = 0; i < m.nx; ++i) {
        const std::size_t c = m.cell(i, j);
        if (ms.vf[c] <= 0.0) continue;
        const char* what = nullptr;
        if (!std::isfinite(ms.rho[c]) || !std::isfinite(ms.sie[c]) || !std::isfinite(ms.p[c]))
          what = "non-finite state";
        else if (ms.rho[c] <= 0.0)
          what = "non-positive density";
        if (what == nullptr) continue;
        throw PhysicsError(
            fmt::format("{} in material '{}' at cell ({}, {}) [x = {:.6g}, y = {:.6g}], step {}, "
                        "t = {:.6g} s: vf = {:.6g}, rho = {:.6g}, sie = {:.6g}, p = {:.6g}",
                        what, problem_.materials[k].name, i, j, m.x_cell(i), m.y_cell(j),
                        state_.step, state_.time, ms.vf[c], ms.rho[c], ms.sie[c], ms.p[c]),
            state_.step, state_.time, i, j, problem_.materials[k].name);
      }
  }
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      const double fsum = fraction_sum(state_, c);
      if (!sums_to_one(fsum))
        throw PhysicsError(
            fmt::format("volume fractions sum to {:.9g} (not 1) at cell ({}, {}) [x = {:.6g}, y = "
                        "{:.6g}], step {}, t = {:.6g} s",
                        fsum, i, j, m.x_cell(i), m.y_cell(j), state_.step, state_.time),
            state_.step, state_.time, i, j, "");
    }
  for (int j = 0; j <= m.ny; ++j)
    for (int i = 0; i <= m.nx; ++i) {
      const std::size_t n = m.node(i, j);
      if (!std::isfinite(state_.u[n]) || !std::isfinite(state_.v[n]))
        throw PhysicsError(
            fmt::format("non-finite velocity at node ({}, {}), step {}, t = {:.6g} s", i, j,
                        state_.step, state_.time),
            state_.step, state_.time, i, j, "");
    }
}

double Simulation::step(double t_stop) {
  const TimeControls& tc = problem_.time;
  if (problem_.numerics.q_expansion_interface > 0.0)
    mark_interface_band(problem_.mesh, state_, problem_.numerics.q_expansion_interface_cells,
                        ws_.interface_band, ws_.band_dominant, ws_.band_scratch);
  compute_viscosity(problem_.mesh, state_, problem_.numerics, ws_);
  const TimestepLimit lim = stable_timestep(problem_.mesh, state_, ws_, problem_.numerics);
  double dt = tc.cfl * lim.dt;
  if (state_.step == 0 || dt_ <= 0.0) {
    if (tc.dt_initial > 0.0)
      dt = std::min(dt, tc.dt_initial);
    else
      dt *= 0.1;
  } else {
    dt = std::min(dt, tc.dt_growth * dt_);
  }
  dt = std::min(dt, tc.dt_max);
  const double remaining = t_stop - state_.time;
  if (remaining <= 0.0) return 0.0;
  // Land exactly on t_stop, and avoid a sliver step just before it.
  if (dt >= remaining)
    dt = remaining;
  else if (dt > 0.5 * remaining)
    dt = 0.5 * remaining;
  // The stability limit of the first step (after a start or a restart) sets the scale: a limit
  // ten thousand times smaller means the run has gone unphysical (a runaway velocity or sound
  // speed), and stepping on would never reach t_end.
  if (first_limit_ <= 0.0) first_limit_ = lim.dt;
  if (!(dt > 0.0) || !std::isfinite(dt) || lim.dt < kCollapseFraction * first_limit_)
    throw PhysicsError(
        fmt::format("time step collapsed (dt = {:.3g}, stability limit {:.3g} s, "
                    "{:.3g} at the first step) at step {}, t = {:.6g} s, limited "
                    "by cell ({}, {})",
                    dt, lim.dt, first_limit_, state_.step, state_.time, lim.i, lim.j),
        state_.step, state_.time, lim.i, lim.j, "");
  hydro_step(dt);
  dt_ = dt;
  last_limit_ = lim;
  state_.time += dt;
  ++state_.step;
  cell_updates_ += static_cast<double>(problem_.mesh.interior_cells());
  check_state();
  return dt;
}

void Simulation::run_to(double t_end, long max_steps) {
  while (state_.time < t_end && state_.step < max_steps) step(t_end);
}

ConservedTotals Simulation::totals() const {
  const Mesh& m = problem_.mesh;
  ConservedTotals t;
  double mass = 0.0, ie = 0.0, ke = 0.0, px = 0.0, py = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : mass, ie, ke, px, py)
  for (int j = 0; j < m.ny; ++j)
    for (int i = 0; i < m.nx; ++i) {
      const std::size_t c = m.cell(i, j);
      double mc = 0.0, ec = 0.0;
      for (std::size_t k = 1; k < state_.mat.size(); ++k) {
        const MaterialState& ms = state_.mat[k];
        if (ms.vf[c] <= 0.0) continue;
        const double mk = ms.vf[c] * ms.rho[c] * m.volume[c];
        mc += mk;
        ec += mk * ms.sie[c];
      }
      mass += mc;
      ie += ec;
      // A quarter of the cell's mass moves with each of its nodes.
      double u2 = 0.0, us = 0.0, vs = 0.0;
      for (const std::size_t n :
           {m.node(i, j), m.node(i + 1, j), m.node(i, j + 1), m.node(i + 1, j + 1)}) {
        u2 += state_.u[n] * state_.u[n] + state_.v[n] * state_.v[n];
        us += state_.u[n];
        vs += state_.v[n];
      }
      ke += 0.125 * mc * u2;
      px += 0.25 * mc * us;
      py += 0.25 * mc * vs;
    }
  t.mass = mass;
  t.internal_energy = ie;
  t.kinetic_energy = ke + slip_kinetic_energy(problem_.mesh, ws_.slip_side, state_);
  t.momentum_x = px;
  t.momentum_y = py;
  t.mass_out = state_.mass_out;
  t.energy_out = state_.energy_out;
  return t;
}

}  // namespace crater
