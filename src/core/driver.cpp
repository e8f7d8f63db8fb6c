#include "core/driver.hpp"

#include <fmt/format.h>
#include <omp.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <memory>
#include <sstream>

#include "io/atomic_file.hpp"
#include "io/checkpoint.hpp"
#include "io/history_csv.hpp"
#include "io/snapshot_hdf5.hpp"
#include "io/summary_json.hpp"

namespace crater {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

// A target time counts as reached within a relative 1e-12 (as Simulation::run_to), so a step
// clipped to the target that lands one ulp short does not trigger an extra sliver step.
bool reached(double t, double target) {
  return t >= target - 1e-12 * std::abs(target);
}

const std::vector<std::string> kHistoryColumns = {"step",
                                                  "time",
                                                  "dt",
                                                  "mass",
                                                  "momentum_x",
                                                  "momentum_y",
                                                  "internal_energy",
                                                  "kinetic_energy",
                                                  "total_energy",
                                                  "mass_error_rel",
                                                  "energy_error_rel",
                                                  "dt_limit_x",
                                                  "dt_limit_y",
                                                  "mass_out",
                                                  "energy_out",
                                                  "mass_error_net_rel",
                                                  "energy_error_net_rel"};

toml::table totals_table(const ConservedTotals& t) {
  return toml::table{{"mass", t.mass},
                     {"momentum_x", t.momentum_x},
                     {"momentum_y", t.momentum_y},
                     {"internal_energy", t.internal_energy},
                     {"kinetic_energy", t.kinetic_energy},
                     {"total_energy", t.total_energy()}};
}

// Progress on stderr: at most once a second, only once the run has lasted 2 s; \r-overwritten
// on a terminal, one line per update otherwise (logs, CI).
class Progress {
 public:
  Progress(bool enabled, double t_end, long max_steps)
      : enabled_(enabled),
        tty_(::isatty(::fileno(stderr)) == 1),
        t_end_(t_end),
        max_steps_(max_steps) {}

  void start(double t0, long step0) {
    start_ = Clock::now();
    t0_ = t0;
    step0_ = step0;
  }

  void update(double t, long step, double dt) {
    if (!enabled_) return;
    const auto now = Clock::now();
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    if (elapsed < 2.0 || std::chrono::duration<double>(now - last_).count() < 1.0) return;
    last_ = now;
    // ETA from the wall rate so far, by simulated time or by steps, whichever ends first.
    double eta = INFINITY;
    if (t > t0_) eta = elapsed * (t_end_ - t) / (t - t0_);
    if (step > step0_ && max_steps_ > 0)
      eta = std::min(eta, elapsed * static_cast<double>(max_steps_ - step) /
                              static_cast<double>(step - step0_));
    const std::string line =
        fmt::format("crater: t = {:.4e} s ({:.1f}%), step {}, dt = {:.3e} s, ETA {}", t,
                    t_end_ > 0 ? 100.0 * t / t_end_ : 0.0, step, dt, format_eta(eta));
    if (tty_)
      std::fprintf(stderr, "\r%s\033[K", line.c_str());
    else
      std::fprintf(stderr, "%s\n", line.c_str());
    std::fflush(stderr);
    printed_ = true;
  }

  void finish() {
    if (printed_ && tty_) std::fputc('\n', stderr);
    printed_ = false;
  }

 private:
  static std::string format_eta(double s) {
    if (!std::isfinite(s)) return "?";
    if (s < 60) return fmt::format("{:.0f} s", s);
    if (s < 3600) return fmt::format("{:.0f} min {:02.0f} s", std::floor(s / 60), std::fmod(s, 60));
    return fmt::format("{:.0f} h {:02.0f} min", std::floor(s / 3600), std::fmod(s, 3600) / 60);
  }

  bool enabled_, tty_;
  double t_end_;
  long max_steps_;
  Clock::time_point start_{}, last_{};
  double t0_ = 0.0;
  long step0_ = 0;
  bool printed_ = false;
};

}  // namespace

double relative_change(double x, double x0) {
  const double d = std::abs(x - x0);
  return x0 != 0.0 ? d / std::abs(x0) : d;
}

double net_mass_error(const ConservedTotals& now, const ConservedTotals& initial) {
  return relative_change(now.mass + now.mass_out, initial.mass + initial.mass_out);
}

double net_energy_error(const ConservedTotals& now, const ConservedTotals& initial) {
  return relative_change(now.total_energy() + now.energy_out,
                         initial.total_energy() + initial.energy_out);
}

namespace {

// Each material's EOS and models with its parameter set and per-parameter tags (paper /
// literature / reconstructed, from materials/library.toml), so a result says what it rests on.
toml::table materials_table(const Problem& problem) {
  toml::table out;
  for (std::size_t k = 1; k < problem.materials.size(); ++k) {
    const Material& m = problem.materials[k];
    toml::table t{{"eos", eos::name(m.eos)},
                  {"strength", m.strength.has_value()},
                  {"porous", m.porosity.has_value()}};
    if (!m.parameter_set.empty()) t.insert("parameter_set", m.parameter_set);
    if (!m.tags.empty()) {
      toml::table tags;
      for (const auto& [key, tag] : m.tags) tags.insert(key, tag);
      t.insert("tags", std::move(tags));
    }
    out.insert(m.name, std::move(t));
  }
  return out;
}

}  // namespace

RunReport run_problem(const Problem& problem, const RunOptions& opts) {
  namespace fs = std::filesystem;
  const auto wall0 = Clock::now();
  fs::create_directories(opts.outdir);
  {
    std::ostringstream deck;
    deck << toml::toml_formatter{problem.resolved} << '\n';
    io::write_file_atomic(opts.outdir / "deck.resolved.toml", deck.str());
  }

  RunReport rep;
  rep.threads = omp_get_max_threads();
  rep.cells = problem.mesh.interior_cells();
  const double t_end = problem.time.t_end;
  const long max_steps = opts.max_steps >= 0 ? opts.max_steps : problem.time.max_steps;

  // A restart from a checkpoint in the output directory continues its history and snapshots.
  const bool continuing =
      !opts.restart.empty() && fs::exists(opts.restart) &&
      fs::equivalent(fs::absolute(opts.restart).parent_path(), fs::absolute(opts.outdir));
  std::unique_ptr<io::SnapshotWriter> snaps;
  if (problem.output.snapshots) snaps = std::make_unique<io::SnapshotWriter>(opts.outdir, problem);
  std::vector<std::string> history_columns = kHistoryColumns;
  history_columns.insert(history_columns.end(), opts.history_columns.begin(),
                         opts.history_columns.end());
  io::HistoryWriter history(opts.outdir / "history.csv", history_columns, continuing);
  std::unique_ptr<Simulation> sim;
  double updates_at_start = 0.0;

  ConservedTotals initial, final_totals;
  double mass_err = 0.0, energy_err = 0.0;  // max over history rows
  double mass_net_err = 0.0, energy_net_err = 0.0;
  double io_wall = 0.0;
  long last_history_step = -1, last_snapshot_step = -1;
  std::vector<double> row(history_columns.size());  // reused: no allocation per row
  toml::table failure;
  std::string stopped_by;

  auto record_history = [&] {
    const auto t0 = Clock::now();
    const ConservedTotals c = sim->totals();
    const double me = relative_change(c.mass, initial.mass);
    const double ee = relative_change(c.total_energy(), initial.total_energy());
    const double mn = net_mass_error(c, initial), en = net_energy_error(c, initial);
    // NaN compares false: keep it visible rather than silently keeping the old maximum.
    mass_err = std::isnan(me) ? me : std::max(mass_err, me);
    energy_err = std::isnan(ee) ? ee : std::max(energy_err, ee);
    mass_net_err = std::isnan(mn) ? mn : std::max(mass_net_err, mn);
    energy_net_err = std::isnan(en) ? en : std::max(energy_net_err, en);
    // Centre of the cell that set the last step's stability limit; NaN before the first step.
    const TimestepLimit& lim = sim->last_limit();
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const Mesh& mesh = sim->mesh();
    const std::array<double, 17> standard = {static_cast<double>(sim->steps()),
                                             sim->time(),
                                             sim->last_dt(),
                                             c.mass,
                                             c.momentum_x,
                                             c.momentum_y,
                                             c.internal_energy,
                                             c.kinetic_energy,
                                             c.total_energy(),
                                             me,
                                             ee,
                                             lim.i >= 0 ? mesh.x_cell(lim.i) : nan,
                                             lim.j >= 0 ? mesh.y_cell(lim.j) : nan,
                                             c.mass_out,
                                             c.energy_out,
                                             mn,
                                             en};
    std::copy(standard.begin(), standard.end(), row.begin());
    if (opts.history_values)
      opts.history_values(*sim, std::span<double>(row).subspan(standard.size()));
    history.append(row);
    last_history_step = sim->steps();
    io_wall += seconds_since(t0);
  };
  auto record_snapshot = [&] {
    if (!snaps) return;
    const auto t0 = Clock::now();
    snaps->write(sim->state());
    last_snapshot_step = sim->steps();
    io_wall += seconds_since(t0);
  };
  auto record_checkpoint = [&] {
    if (!opts.checkpoints) return;
    const auto t0 = Clock::now();
    io::RunBookkeeping run{initial, mass_err, energy_err, mass_net_err, energy_net_err, {}};
    if (snaps) run.snapshots = snaps->snapshots();
    io::write_checkpoint(opts.outdir / "checkpoint.h5", *sim, run);
    io_wall += seconds_since(t0);
  };

  Progress progress(opts.progress, t_end, max_steps);
  std::exception_ptr pending;  // a non-physics error, rethrown once summary.json is written
  try {
    try {
      sim = std::make_unique<Simulation>(problem);
      if (opts.restart.empty()) {
        initial = sim->totals();
      } else {
        io::Checkpoint ck = io::read_checkpoint(opts.restart, problem);
        sim->restore(ck.state, ck.last_dt, ck.cell_updates);
        initial = ck.run.initial;
        mass_err = ck.run.mass_error_max;
        energy_err = ck.run.energy_error_max;
        mass_net_err = ck.run.mass_error_net_max;
        energy_net_err = ck.run.energy_error_net_max;
        if (continuing && snaps) snaps->resume(std::move(ck.run.snapshots));
      }
      updates_at_start = sim->cell_updates();
      if (continuing) {
        last_history_step = last_snapshot_step = sim->steps();  // already written there
      } else {
        record_history();
        record_snapshot();
      }
      progress.start(sim->time(), sim->steps());

      const double snap_dt = problem.output.snapshot_interval;
      const double hist_dt = problem.output.history_interval;
      // Next output times are k * interval (not accumulated sums, which drift).
      long snap_k = 1, hist_k = 1;
      while (snaps && snap_dt > 0 && reached(sim->time(), snap_dt * static_cast<double>(snap_k)))
        ++snap_k;
      while (hist_dt > 0 && reached(sim->time(), hist_dt * static_cast<double>(hist_k))) ++hist_k;
      const double ckpt_dt = problem.output.checkpoint_interval;
      long ckpt_k = 1;
      while (ckpt_dt > 0 && reached(sim->time(), ckpt_dt * static_cast<double>(ckpt_k))) ++ckpt_k;

      while (!reached(sim->time(), t_end) && sim->steps() < max_steps) {
        double t_stop = t_end;
        // Land exactly on snapshot times so fields are written at the requested instants.
        if (snaps && snap_dt > 0) t_stop = std::min(t_stop, snap_dt * static_cast<double>(snap_k));
        const double dt = sim->step(t_stop);
        if (!(dt > 0.0) || !std::isfinite(dt))
          throw PhysicsError(fmt::format("time step {} is not positive and finite", dt),
                             sim->steps(), sim->time(), -1, -1, "");
        if (opts.on_step) opts.on_step(*sim);
        const double t = sim->time();
        if (hist_dt <= 0 || reached(t, hist_dt * static_cast<double>(hist_k))) {
          record_history();
          while (hist_dt > 0 && reached(t, hist_dt * static_cast<double>(hist_k))) ++hist_k;
        }
        if (snaps && snap_dt > 0 && reached(t, snap_dt * static_cast<double>(snap_k))) {
          record_snapshot();
          while (reached(t, snap_dt * static_cast<double>(snap_k))) ++snap_k;
        }
        if (ckpt_dt > 0 && reached(t, ckpt_dt * static_cast<double>(ckpt_k))) {
          record_checkpoint();
          while (reached(t, ckpt_dt * static_cast<double>(ckpt_k))) ++ckpt_k;
        }
        progress.update(t, sim->steps(), dt);
      }
      stopped_by = reached(sim->time(), t_end) ? "t_end" : "max_steps";
      if (last_history_step != sim->steps()) record_history();
      if (last_snapshot_step != sim->steps()) record_snapshot();
      record_checkpoint();
      rep.status = "completed";
    } catch (const PhysicsError& e) {
      progress.finish();
      rep.status = "failed";
      rep.reason = e.what();
      stopped_by = "error";
      failure = toml::table{{"step", static_cast<int64_t>(e.step)},
                            {"time", e.time},
                            {"i", e.i},
                            {"j", e.j},
                            {"material", e.material}};
      // The state that failed is the most useful picture of why; keep what can be kept.
      if (sim) {
        try {
          if (last_history_step != sim->steps()) record_history();
          if (last_snapshot_step != sim->steps()) record_snapshot();
        } catch (const std::exception& e2) {
          rep.reason += std::string("; writing the last outputs failed: ") + e2.what();
        }
      }
    }
  } catch (const std::exception& e) {
    progress.finish();
    rep.status = "error";
    rep.reason = e.what();
    stopped_by = "error";
    pending = std::current_exception();
  }
  progress.finish();

  // Summary (written for every outcome).
  rep.wall_s = seconds_since(wall0);
  if (sim) {
    rep.steps = sim->steps();
    rep.t_end = sim->time();
    try {
      final_totals = sim->totals();
    } catch (const std::exception&) {
      final_totals = ConservedTotals{NAN, NAN, NAN, NAN, NAN};
    }
    // This invocation's updates only (a restart carries the earlier ones in cell_updates()).
    const double updates = sim->cell_updates() - updates_at_start;
    rep.ns_per_cell_update = updates > 0 ? rep.wall_s * rep.threads * 1e9 / updates : 0.0;
  }
  // The same cost without snapshot/history I/O (fsync dominates tiny runs).
  const double ns_excl_io =
      rep.wall_s > 0 ? rep.ns_per_cell_update * std::max(0.0, 1.0 - io_wall / rep.wall_s) : 0.0;
  rep.mass_error_rel = mass_err;
  rep.energy_error_rel = energy_err;
  rep.mass_error_net_rel = mass_net_err;
  rep.energy_error_net_rel = energy_net_err;

  toml::table diagnostics;
  if (sim)
    for (const auto& hook : opts.diagnostics) {
      try {
        if (hook) hook(*sim, diagnostics);
      } catch (const std::exception& e) {
        diagnostics.insert_or_assign("error", e.what());
      }
    }

  toml::table top_level;  // the summary_keys hooks' keys
  if (sim)
    for (const auto& hook : opts.summary_keys) {
      try {
        if (hook) hook(*sim, top_level);
      } catch (const std::exception& e) {
        diagnostics.insert_or_assign("error", e.what());
      }
    }

  toml::table s{{"status", rep.status},
                {"stopped_by", stopped_by},
                {"problem", problem.name},
                {"geometry", to_string(problem.mesh.geometry)},
                {"nx", problem.mesh.nx},
                {"ny", problem.mesh.ny},
                {"cells", static_cast<int64_t>(rep.cells)},
                {"steps", static_cast<int64_t>(rep.steps)},
                {"t_end", rep.t_end},
                {"t_end_requested", t_end},
                {"max_steps", static_cast<int64_t>(max_steps)},
                {"last_dt", sim ? sim->last_dt() : 0.0},
                {"wall_s", rep.wall_s},
                {"io_wall_s", io_wall},
                {"threads", rep.threads},
                {"cell_updates", sim ? sim->cell_updates() : 0.0},
                {"ns_per_cell_update", rep.ns_per_cell_update},
                {"ns_per_cell_update_excl_io", ns_excl_io},
                {"mass_error_rel", rep.mass_error_rel},
                {"energy_error_rel", rep.energy_error_rel},
                {"mass_error_rel_final", relative_change(final_totals.mass, initial.mass)},
                {"energy_error_rel_final",
                 relative_change(final_totals.total_energy(), initial.total_energy())},
                {"mass_out", final_totals.mass_out},
                {"energy_out", final_totals.energy_out},
                {"mass_error_net_rel", rep.mass_error_net_rel},
                {"energy_error_net_rel", rep.energy_error_net_rel},
                {"totals_initial", totals_table(initial)},
                {"totals_final", totals_table(final_totals)},
                {"history_rows", static_cast<int64_t>(history.rows())},
                {"snapshots", static_cast<int64_t>(snaps ? snaps->snapshots().size() : 0)},
                {"crater_version", CRATER_VERSION},
                {"diagnostics", std::move(diagnostics)}};
  if (!rep.reason.empty()) s.insert("reason", rep.reason);
  s.insert("materials", materials_table(problem));
  if (!opts.restart.empty()) s.insert("restarted_from", opts.restart.string());
  if (!failure.empty()) s.insert("failure", std::move(failure));
  for (auto&& [k, v] : top_level) s.insert(k, std::move(v));  // never replaces the driver's keys
  io::write_json_atomic(opts.outdir / "summary.json", s);

  if (pending) std::rethrow_exception(pending);
  if (opts.print_result) {
    if (rep.status == "completed")
      std::printf(
          "completed: %ld steps, t = %.6g s, wall %.3g s, %.4g ns/cell-update, "
          "mass err %.2e, energy err %.2e (net of boundary flow %.2e, %.2e), output %s\n",
          rep.steps, rep.t_end, rep.wall_s, rep.ns_per_cell_update, rep.mass_error_rel,
          rep.energy_error_rel, rep.mass_error_net_rel, rep.energy_error_net_rel,
          opts.outdir.c_str());
    else
      std::printf("failed: step %ld, t = %.6g s: %s (output %s)\n", rep.steps, rep.t_end,
                  rep.reason.c_str(), opts.outdir.c_str());
    std::fflush(stdout);
  }
  return rep;
}

}  // namespace crater
