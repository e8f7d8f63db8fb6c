#include "diagnostics/impact_hooks.hpp"

#include <cmath>
#include <memory>

#include "diagnostics/impact_files.hpp"
#include "diagnostics/impact_report.hpp"

namespace crater::diagnostics {

namespace {

// The largest value seen over the run (the widest projectile body, the deepest tip), and when;
// NaN until a state with projectile is seen (a state without any, a NaN value, never replaces
// it).
struct RunMax {
  double value = NAN;
  double time = NAN;
  void see(double v, double t) {
    if (!std::isnan(v) && !(value >= v)) {
      value = v;
      time = t;
    }
  }
};

// Peak over the steps of this invocation (a restart starts again from the checkpointed state,
// whose own strain rates are seen at its first step).
struct PeakTracker {
  double max_strain_rate = 0.0;
  double max_tension = 0.0;
  // Failure is an event: once damaged material was present the projectile has failed, even if
  // the remap later mixes the damaged cells below the 0.5 threshold (docs/diagnostics.md).
  bool failed = false;
  double failed_time = NAN;
  double damaged_peak = 0.0;
  // The widest the projectile's body was, and when: a flattening projectile can narrow again as
  // its rim is torn off or folds back, so the final width alone does not say how flat it got.
  RunMax widest;
  // The deepest the tip went: a projectile that rebounds up its open channel after stopping
  // ends shallower than it got, by an amount that grows with the simulated time.
  RunMax deepest;
  // This step's values, for the history row written right after on_step (no second pass).
  long step = -1;
  double tension = 0.0, damaged_fraction = NAN, width = NAN, tip_z = NAN;
};

}  // namespace

bool attach_impact_diagnostics(const Problem& problem, RunOptions& opts) {
  if (!problem.diagnostics.enabled) return false;
  auto peak = std::make_shared<PeakTracker>();
  StepHook previous = std::move(opts.on_step);
  opts.on_step = [previous, peak](const Simulation& sim) {
    if (previous) previous(sim);
    const double rate =
        projectile_max_strain_rate(sim.mesh(), sim.state(), sim.problem().diagnostics);
    peak->max_strain_rate = std::fmax(peak->max_strain_rate, rate);
    peak->step = sim.steps();
    peak->tension = projectile_max_tension(sim.mesh(), sim.state(), sim.problem().diagnostics);
    peak->max_tension = std::fmax(peak->max_tension, peak->tension);
    const ProjectileDamage dmg =
        projectile_damage(sim.mesh(), sim.state(), sim.problem().diagnostics);
    peak->damaged_fraction = dmg.damaged_mass_fraction;
    if (dmg.failed && !peak->failed) {
      peak->failed = true;
      peak->failed_time = sim.time();
    }
    peak->damaged_peak = std::fmax(peak->damaged_peak, dmg.damaged_mass_fraction);
    peak->width = 2.0 * projectile_radius(sim.mesh(), sim.state(), sim.problem().diagnostics);
    peak->widest.see(peak->width, sim.time());
    peak->tip_z = projectile_tip_z(sim.mesh(), sim.state(), sim.problem().diagnostics);
    peak->deepest.see(penetration_depth(peak->tip_z, sim.problem().diagnostics), sim.time());
  };
  const std::size_t earlier_columns = opts.history_columns.size();
  HistoryHook earlier_values = std::move(opts.history_values);
  opts.history_columns.insert(opts.history_columns.end(),
                              {"projectile_tip_z", "projectile_velocity_z",
                               "projectile_max_tension", "projectile_damaged_mass_fraction",
                               "projectile_width", "projectile_dispersed_mass_fraction"});
  opts.history_values = [earlier_values, earlier_columns, peak](const Simulation& sim,
                                                                std::span<double> v) {
    if (earlier_values) earlier_values(sim, v.first(earlier_columns));
    const ImpactDiagnosticsControls& d = sim.problem().diagnostics;
    // on_step has just evaluated this step's state; rows written without a step before them
    // (the first row, a restart's) evaluate it here.
    const bool fresh = peak->step == sim.steps();
    v[earlier_columns] = fresh ? peak->tip_z : projectile_tip_z(sim.mesh(), sim.state(), d);
    v[earlier_columns + 1] = projectile_velocity_z(sim.mesh(), sim.state(), d);
    v[earlier_columns + 2] =
        fresh ? peak->tension : projectile_max_tension(sim.mesh(), sim.state(), d);
    v[earlier_columns + 3] =
        fresh ? peak->damaged_fraction
              : projectile_damage(sim.mesh(), sim.state(), d).damaged_mass_fraction;
    v[earlier_columns + 4] =
        fresh ? peak->width : 2.0 * projectile_radius(sim.mesh(), sim.state(), d);
    v[earlier_columns + 5] = projectile_dispersed_mass_fraction(sim.mesh(), sim.state(), d);
  };
  const std::filesystem::path outdir = opts.outdir;
  opts.summary_keys.push_back([peak, outdir](const Simulation& sim, toml::table& out) {
    const ImpactDiagnosticsControls& d = sim.problem().diagnostics;
    const ImpactReport r = impact_report(sim.mesh(), sim.state(), d);
    insert_summary_keys(r, d, peak->max_strain_rate, out);
    const bool failed = peak->failed || r.projectile.failed;
    out.insert_or_assign("projectile_failed", failed);
    out.insert_or_assign("projectile_failed_at_end", r.projectile.failed);
    out.insert_or_assign("projectile_failed_time_s",
                         peak->failed ? peak->failed_time : (failed ? sim.time() : NAN));
    out.insert_or_assign("projectile_damaged_mass_fraction_peak",
                         std::fmax(peak->damaged_peak, r.projectile.damaged_mass_fraction));
    // The final state (a run of zero steps, a restart's first) counts too.
    RunMax widest = peak->widest;
    widest.see(r.extent.width(), sim.time());
    out.insert_or_assign("projectile_max_width_m", widest.value);
    out.insert_or_assign("projectile_max_width_time_s", widest.time);
    RunMax deepest = peak->deepest;
    deepest.see(r.ppd, sim.time());
    out.insert_or_assign("ppd_max_m", deepest.value);
    out.insert_or_assign("ppd_max_over_dp", deepest.value / d.projectile_diameter);
    out.insert_or_assign("ppd_max_time_s", deepest.time);
    out.insert_or_assign(
        "projectile_max_tension_pa",
        std::fmax(peak->max_tension, projectile_max_tension(sim.mesh(), sim.state(), d)));
    write_crater_profile_csv(outdir / "crater_profile.csv", r.profile);
    write_outline_csv(outdir / "projectile_outline.csv", r.outline);
  });
  return true;
}

}  // namespace crater::diagnostics
