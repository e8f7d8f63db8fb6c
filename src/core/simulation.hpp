#pragma once
// The solver object: owns the state of one problem and advances it by Lagrange + remap steps.
#include <stdexcept>
#include <string>

#include "core/workspace.hpp"
#include "lagrange/timestep.hpp"
#include "setup/problem.hpp"

namespace crater {

// Domain totals. In RZ all integrals are over the true (2 pi r) volume.
struct ConservedTotals {
  double mass = 0.0;
  double momentum_x = 0.0;  // x (or r) momentum; not conserved in RZ (axis reaction)
  double momentum_y = 0.0;  // y (or z) momentum
  double internal_energy = 0.0;
  double kinetic_energy = 0.0;
  // Cumulative flow out through the mesh boundary (core/boundary_flow.hpp); not part of the
  // totals above, which are what the mesh holds.
  double mass_out = 0.0;
  double energy_out = 0.0;
  [[nodiscard]] double total_energy() const { return internal_energy + kinetic_energy; }
};

// Thrown when a cell goes unphysical (NaN, negative density or energy ...). `what()` says where
// and when.
struct PhysicsError : std::runtime_error {
  long step;
  double time;
  int i, j;
  std::string material;
  PhysicsError(const std::string& msg, long step_, double time_, int i_, int j_, std::string mat)
      : std::runtime_error(msg), step(step_), time(time_), i(i_), j(j_), material(std::move(mat)) {}
};

class Simulation {
 public:
  explicit Simulation(const Problem& problem);

  // Advances one step with the stable time step (clipped so t does not pass `t_stop`); returns dt.
  double step(double t_stop);
  // Continues from a checkpointed state (padded vf/rho/sie and node velocities, time, step)
  // with the time step and cost counter it had: the run then proceeds bitwise as if never
  // interrupted.
  void restore(const State& state, double last_dt, double cell_updates);
  // Advances until time() >= t_end or steps() >= max_steps.
  void run_to(double t_end, long max_steps);

  [[nodiscard]] const State& state() const { return state_; }
  [[nodiscard]] State& state() { return state_; }
  [[nodiscard]] const Problem& problem() const { return problem_; }
  [[nodiscard]] const Mesh& mesh() const { return problem_.mesh; }
  [[nodiscard]] double time() const { return state_.time; }
  [[nodiscard]] long steps() const { return state_.step; }
  [[nodiscard]] double last_dt() const { return dt_; }
  // The cell whose stability limit set the last step (i = j = -1 before the first step since
  // start or restart).
  [[nodiscard]] const TimestepLimit& last_limit() const { return last_limit_; }
  [[nodiscard]] ConservedTotals totals() const;
  // Interior cells updated so far, summed over steps (for ns per cell update).
  [[nodiscard]] double cell_updates() const { return cell_updates_; }

 private:
  void prepare_state();  // ghosts, EOS and mixture of the current cell state
  void check_state() const;
  void hydro_step(double dt);
  // Stops the run (PhysicsError) at cell `c` (m.cell index) that lagrange_correct found inverted.
  [[noreturn]] void throw_inverted_cell(std::size_t c, double dt) const;

  Problem problem_;
  State state_;
  Workspace ws_;
  double dt_ = 0.0;
  double first_limit_ = 0.0;  // stability limit of the first step since start or restart
  TimestepLimit last_limit_{0.0, -1, -1};
  static constexpr double kCollapseFraction = 1e-4;
  double cell_updates_ = 0.0;
};

}  // namespace crater
