// End to end: `crater run` of the small sphere-into-plate deck writes every impact key to
// summary.json (finite, physically bounded), the two CSV files and the two history columns; a
// failed run still gets the diagnostics of its last state; a deck without a projectile keeps
// the standard history columns and gets no impact keys.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "core/driver.hpp"
#include "diagnostics/impact_hooks.hpp"
#include "support/verification_support.hpp"
#include "test_io_problem.hpp"

namespace fs = std::filesystem;

namespace crater {
namespace {

const char* const kStandardHistory =
    "step,time,dt,mass,momentum_x,momentum_y,internal_energy,kinetic_energy,total_energy,"
    "mass_error_rel,energy_error_rel,dt_limit_x,dt_limit_y,mass_out,energy_out,"
    "mass_error_net_rel,energy_error_net_rel";

std::string first_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line;
  std::getline(in, line);
  return line;
}

bool have_python() {
  return std::system("/usr/bin/python3 -c 'import json' > /dev/null 2>&1") == 0;
}

// Runs Python assertions with `d` = summary.json (strict JSON) and `out` = the directory.
int check(const fs::path& dir, const std::string& asserts) {
  const fs::path script = dir / "check.py";
  std::ofstream(script) << "import json, math, sys, csv\n"
                           "out = sys.argv[1]\n"
                           "def bad(c): raise ValueError(c)\n"
                           "d = json.load(open(out + '/summary.json'), parse_constant=bad)\n"
                        << asserts << "\n";
  const std::string cmd = "/usr/bin/python3 " + script.string() + " " + dir.string();
  return std::system(cmd.c_str());
}

const char* const kKeysExist =
    "keys = ['ppd_m', 'ppd_over_dp', 'crater_diameter_m', 'crater_diameter_over_dp',\n"
    "        'crater_depth_m', 'crater_volume_m3', 'crater_volume_over_vp', 'projectile_failed',\n"
    "        'projectile_damaged_mass_fraction', 'projectile_max_plastic_strain',\n"
    "        'max_strain_rate', 'target_damage_radius_m', 'target_damage_depth_m']\n"
    "missing = [k for k in keys if k not in d]\n"
    "assert not missing, missing\n"
    "assert isinstance(d['projectile_failed'], bool)\n"
    "for k in keys[:6] + keys[6:7] + keys[8:]:\n"
    "    assert isinstance(d[k], float) and math.isfinite(d[k]), (k, d[k])\n";

RunOptions quiet(const fs::path& dir) {
  RunOptions o;
  o.outdir = dir;
  o.progress = false;
  o.print_result = false;
  return o;
}

TEST(DiagnosticsRun, SphereIntoPlateWritesEveryImpactOutput) {
  const fs::path dir = iotest::fresh_dir("diag_run") / "out";
  const double t_end = 0.05e-6, v0 = 2000.0, dp = 0.5e-3, h = 25e-6;
  const std::string cmd = "OMP_NUM_THREADS=1 '" + std::string(CRATER_BINARY) + "' run '" +
                          CRATER_SOURCE_DIR "/examples/verification/sphere_into_plate.toml' -o '" +
                          dir.string() + "' --set time.end=" + fmt::format("{}", t_end) +
                          " > /dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << cmd;
  EXPECT_EQ(first_line(dir / "crater_profile.csv"), "r,depth");
  EXPECT_EQ(first_line(dir / "projectile_outline.csv"), "contour,r,z");
  EXPECT_EQ(first_line(dir / "history.csv"),
            std::string(kStandardHistory) +
                ",projectile_tip_z,projectile_velocity_z,projectile_max_tension,projectile_damaged_"
                "mass_fraction,projectile_width,projectile_dispersed_mass_fraction");
  if (!have_python()) GTEST_SKIP() << "python3 not available for the JSON checks";
  // Physical bounds: the sphere starts touching the surface at v0 and only slows down, so
  // neither its tip nor the target under it can be deeper than v0 t; the crater is no wider than
  // the mesh (r <= 1 mm); fractions lie in [0, 1]; the history's last row is the final state.
  const std::string asserts = std::string(kKeysExist) + fmt::format(R"(
t, v0, dp, h = {}, {}, {}, {}
assert d['status'] == 'completed'
assert 0 < d['ppd_m'] <= v0 * t, d['ppd_m']
assert abs(d['ppd_over_dp'] - d['ppd_m'] / dp) <= 1e-12 * d['ppd_over_dp']
assert 0 < d['crater_depth_m'] <= v0 * t, d['crater_depth_m']
assert 0 < d['crater_diameter_m'] <= 2e-3, d['crater_diameter_m']
assert abs(d['crater_diameter_over_dp'] - d['crater_diameter_m'] / dp) <= 1e-12 * d['crater_diameter_over_dp']
vp = math.pi * dp**3 / 6
assert 0 < d['crater_volume_m3'] and abs(d['crater_volume_over_vp'] - d['crater_volume_m3'] / vp) <= 1e-12 * d['crater_volume_over_vp']
assert 0 <= d['projectile_damaged_mass_fraction'] <= 1
assert d['projectile_failed'] == (d['projectile_damaged_mass_fraction_peak'] > 0)
assert d['projectile_max_plastic_strain'] > 0 and d['max_strain_rate'] > 0
assert d['target_damage_radius_m'] >= 0 and d['target_damage_depth_m'] >= 0
assert 0 < d['projectile_residual_height_m'] <= dp + h and 0 < d['projectile_residual_width_m'] <= 2e-3
rows = list(csv.DictReader(open(out + '/history.csv')))
tip = [float(r['projectile_tip_z']) for r in rows]
vel = [float(r['projectile_velocity_z']) for r in rows]
assert tip[-1] == d['projectile_tip_z_m'] and abs(tip[0]) < h and tip[-1] < tip[0]
assert -v0 <= vel[0] < vel[-1] < 0, (vel[0], vel[-1])
# The widest body over every step is at least the widest of the rows and of the final state; a
# sphere that only flattens is no narrower at the end than at the start.
width = [float(r['projectile_width']) for r in rows]
assert width[-1] == d['projectile_residual_width_m'] and width[0] <= width[-1], (width[0], width[-1])
assert max(width) <= d['projectile_max_width_m'] <= 2e-3, (max(width), d['projectile_max_width_m'])
assert 0 < d['projectile_max_width_time_s'] <= t
# Still going down at the end: the deepest tip over the run is the last one.
assert d['ppd_max_m'] == d['ppd_m'] and d['ppd_max_time_s'] == t, (d['ppd_max_m'], d['ppd_max_time_s'])
assert abs(d['ppd_max_over_dp'] - d['ppd_max_m'] / dp) <= 1e-12 * d['ppd_max_over_dp']
disp = [float(r['projectile_dispersed_mass_fraction']) for r in rows]
assert all(0 <= x < 0.5 for x in disp) and disp[-1] == d['projectile_dispersed_mass_fraction']
# The cell that set each step's time step: none before the first step, then inside the mesh.
assert math.isnan(float(rows[0]['dt_limit_x'])) and math.isnan(float(rows[0]['dt_limit_y']))
assert all(0 < float(r['dt_limit_x']) < 2e-3 and math.isfinite(float(r['dt_limit_y'])) for r in rows[1:])
prof = list(csv.DictReader(open(out + '/crater_profile.csv')))
assert len(prof) == d['nx'] and max(float(p['depth']) for p in prof) == d['crater_depth_m']
pts = list(csv.DictReader(open(out + '/projectile_outline.csv')))
assert len(pts) > 10 and all(float(p['r']) >= 0 for p in pts)
)",
                                                                    t_end, v0, dp, h);
  EXPECT_EQ(check(dir, asserts), 0);
  fs::remove_all(dir.parent_path());
}

// A 200 m/s sphere bounces off the plate: it is deepest at 1.11 us (0.130 mm, 0.26 d_p) and back
// up to 0.111 mm by 2 us (measured). ppd_max_m keeps the deepest tip of every step, so it is at
// least the deepest of the history rows, which are a subset of the steps, and more than the
// final PPD by much more than round-off (bound: a tenth of a 25 um cell; measured 18 um).
TEST(DiagnosticsRun, ReboundingSphereKeepsItsDeepestTip) {
  const fs::path dir = iotest::fresh_dir("diag_rebound");
  const Problem p = testing::load_verification_deck(
      "sphere_into_plate.toml", {"objects.projectile.velocity=[0.0, -200.0]", "time.end=2e-6"});
  auto opts = quiet(dir);
  ASSERT_TRUE(diagnostics::attach_impact_diagnostics(p, opts));
  EXPECT_EQ(run_problem(p, opts).status, "completed");
  if (!have_python()) GTEST_SKIP() << "python3 not available for the JSON checks";
  EXPECT_EQ(check(dir, R"(
rows = list(csv.DictReader(open(out + '/history.csv')))
deepest_row = max(-float(r['projectile_tip_z']) for r in rows)
assert deepest_row <= d['ppd_max_m'], (deepest_row, d['ppd_max_m'])
assert d['ppd_max_m'] - d['ppd_m'] > 2.5e-6, (d['ppd_max_m'], d['ppd_m'])
assert 0 < d['ppd_max_time_s'] < 2e-6 and abs(d['ppd_max_over_dp'] * 0.5e-3 - d['ppd_max_m']) < 1e-15
)"),
            0);
  fs::remove_all(dir);
}

TEST(DiagnosticsRun, FailedRunGetsTheDiagnosticsOfItsLastState) {
  const fs::path dir = iotest::fresh_dir("diag_failed");
  const Problem p = testing::load_verification_deck("sphere_into_plate.toml", {"time.end=1e-7"});
  auto opts = quiet(dir);
  opts.on_step = [](const Simulation& sim) {
    if (sim.steps() == 5)
      throw PhysicsError("stopped by the test", sim.steps(), sim.time(), 0, 0, "");
  };
  ASSERT_TRUE(diagnostics::attach_impact_diagnostics(p, opts));
  const RunReport r = run_problem(p, opts);
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.steps, 5);  // the test's hook ran before the impact hook, which kept it
  EXPECT_TRUE(fs::exists(dir / "crater_profile.csv"));
  EXPECT_TRUE(fs::exists(dir / "projectile_outline.csv"));
  if (!have_python()) GTEST_SKIP() << "python3 not available for the JSON checks";
  EXPECT_EQ(check(dir, std::string(kKeysExist) + "assert d['status'] == 'failed'\n"), 0);
  fs::remove_all(dir);
}

TEST(DiagnosticsRun, DeckWithoutProjectileKeepsTheStandardOutputs) {
  const fs::path dir = iotest::fresh_dir("diag_none");
  const Problem p = testing::load_verification_deck("sod.toml");
  auto opts = quiet(dir);
  opts.max_steps = 2;
  EXPECT_FALSE(diagnostics::attach_impact_diagnostics(p, opts));
  EXPECT_EQ(run_problem(p, opts).status, "completed");
  EXPECT_EQ(first_line(dir / "history.csv"), kStandardHistory);
  EXPECT_FALSE(fs::exists(dir / "crater_profile.csv"));
  if (have_python()) {
    EXPECT_EQ(check(dir, "assert 'ppd_m' not in d and d['diagnostics'] == {}\n"), 0);
  }
  fs::remove_all(dir);
}

}  // namespace
}  // namespace crater
