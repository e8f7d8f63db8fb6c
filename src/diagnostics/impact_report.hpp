#pragma once
// All impact diagnostics of one state (the end of a run, completed or failed), and their
// summary.json keys (docs/diagnostics.md lists every key and its definition).
#include <toml++/toml.h>

#include <vector>

#include "diagnostics/contour.hpp"
#include "diagnostics/crater_profile.hpp"
#include "diagnostics/damage_zone.hpp"
#include "diagnostics/projectile_condition.hpp"
#include "diagnostics/projectile_extent.hpp"
#include "diagnostics/projectile_outline.hpp"
#include "setup/problem.hpp"

namespace crater::diagnostics {

struct ImpactReport {
  ProjectileExtent extent;
  double ppd = NAN;  // penetration depth below the surface (m)
  ProjectileCondition projectile;
  CraterProfile profile;
  CraterMeasures crater;
  bool has_target = false;  // false: no target material, crater keys are NaN
  DamageZone damage;
  std::vector<Polyline> outline;
};

[[nodiscard]] ImpactReport impact_report(const Mesh& m, const State& s,
                                         const ImpactDiagnosticsControls& d);

// Inserts the summary keys (top level of summary.json). `max_strain_rate_run` is the largest
// projectile strain rate seen over the run (ImpactTracker); the report's own final-state value
// is used when it is larger.
void insert_summary_keys(const ImpactReport& r, const ImpactDiagnosticsControls& d,
                         double max_strain_rate_run, toml::table& out);

}  // namespace crater::diagnostics
