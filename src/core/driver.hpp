#pragma once
// The run driver: one Problem in, one output directory out (layout: docs/output.md).
// It owns the time loop around Simulation::step: snapshots, history rows, the progress line,
// failure handling and summary.json. The physics lives in Simulation; this file only schedules.
#include <toml++/toml.h>

#include <cstddef>
#include <filesystem>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "core/simulation.hpp"

namespace crater {

// Fills keys of summary.json's `diagnostics` table (or, in RunOptions::summary_keys, of its top
// level) from the final simulation. Called once at the end of every run, completed or failed.
using DiagnosticsHook = std::function<void(const Simulation& sim, toml::table& diagnostics)>;
// Called after every step (per-step diagnostics such as a projectile-tip history). May throw
// PhysicsError to stop the run as failed.
using StepHook = std::function<void(const Simulation& sim)>;
// Fills the values of the extra history.csv columns (RunOptions::history_columns), one per
// column, at every history row. Must not allocate (it runs inside the time loop).
using HistoryHook = std::function<void(const Simulation& sim, std::span<double> values)>;

struct RunOptions {
  std::filesystem::path outdir;
  long max_steps = -1;       // -1: the deck's
  bool progress = true;      // progress line on stderr for runs longer than ~2 s
  bool print_result = true;  // the one-line result on stdout
  std::vector<DiagnosticsHook> diagnostics;
  // Like `diagnostics`, but their keys go at the top level of summary.json (the impact
  // diagnostics, docs/diagnostics.md); a key the driver writes itself is never replaced.
  std::vector<DiagnosticsHook> summary_keys;
  StepHook on_step;
  // Extra history.csv columns after the standard ones (docs/output.md), filled by history_values.
  std::vector<std::string> history_columns;
  HistoryHook history_values;
  // Continue from this checkpoint file instead of the problem's initial state. When it lies in
  // `outdir`, the run continues that directory's history and snapshot index.
  std::filesystem::path restart;
  // Write outdir/checkpoint.h5 when the run stops (t_end or max_steps), and every
  // problem.output.checkpoint_interval of simulated time.
  bool checkpoints = true;
};

struct RunReport {
  std::string status;  // "completed", "failed" (PhysicsError) or "error" (other exception)
  std::string reason;  // why it failed; empty when completed
  long steps = 0;
  double t_end = 0.0;  // simulated time reached (s)
  double wall_s = 0.0;
  int threads = 1;
  std::size_t cells = 0;            // interior cells
  double ns_per_cell_update = 0.0;  // wall_s * threads * 1e9 / cell updates
  double mass_error_rel = 0.0;      // max over the history rows of |M(t) - M(0)| / |M(0)|
  double energy_error_rel = 0.0;    // same for total energy
  // The same with what left through the boundary added back: M(t) + M_out(t) against M(0)
  // (core/boundary_flow.hpp); equal to the above where no boundary is open.
  double mass_error_net_rel = 0.0;
  double energy_error_net_rel = 0.0;
};

// Runs `problem` to its t_end (or max_steps) writing outdir/{deck.resolved.toml, history.csv,
// summary.json, fields.xdmf, snapshots/, checkpoint.h5}. A PhysicsError ends the run with status
// "failed" (last snapshot and summary written, no exception). Any other exception (I/O, bad input)
// is recorded as status "error" in summary.json when possible and rethrown.
RunReport run_problem(const Problem& problem, const RunOptions& opts);

// |x - x0| / |x0|, or |x - x0| when x0 == 0 (a quantity that starts at zero has no scale).
[[nodiscard]] double relative_change(double x, double x0);
// relative_change of mass (total energy) plus what has left through the boundary.
[[nodiscard]] double net_mass_error(const ConservedTotals& now, const ConservedTotals& initial);
[[nodiscard]] double net_energy_error(const ConservedTotals& now, const ConservedTotals& initial);

}  // namespace crater
