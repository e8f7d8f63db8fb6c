// The run driver: output files, summary keys and values, snapshot schedule, history rows, the
// max_steps stop, the failure path (PhysicsError) and the error path (other exceptions).
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "core/driver.hpp"
#include "test_io_problem.hpp"

namespace fs = std::filesystem;
using namespace crater;

namespace {

// A uniform ideal gas at rest (rho = 1, e = 2.5, p = 1, c = 1.18) in a closed 4 x 3 box: the
// solver must keep it exactly uniform, so every total is conserved to round-off.
Problem gas_at_rest() {
  Problem p;
  p.name = "gas_at_rest";
  p.mesh = Mesh(Geometry::planar, {0.0, 0.25, 0.5, 0.75, 1.0}, {0.0, 0.25, 0.5, 0.75});
  p.materials.resize(2);
  p.materials[0].name = "void";
  p.materials[0].is_void = true;
  p.materials[1].name = "gas";
  p.materials[1].eos = eos::IdealGas{};
  p.time.t_end = 0.3;
  p.output.snapshot_interval = 0.1;
  p.initial.resize(2, p.mesh.cell_count(), p.mesh.node_count());
  for (std::size_t c = 0; c < p.mesh.cell_count(); ++c) {
    p.initial.mat[1].vf[c] = 1.0;
    p.initial.mat[1].rho[c] = 1.0;
    p.initial.mat[1].sie[c] = 2.5;
  }
  p.resolved = toml::table{{"name", "gas_at_rest"}, {"time", toml::table{{"t_end", 0.3}}}};
  return p;
}

std::vector<std::string> lines_of(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::string> out;
  for (std::string line; std::getline(in, line);) out.push_back(line);
  return out;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

bool have_python() {
  return std::system("/usr/bin/python3 -c 'import json' > /dev/null 2>&1") == 0;
}

// Runs Python assertions against summary.json loaded strictly as `d`.
int check_summary(const fs::path& dir, const std::string& asserts) {
  const fs::path script = dir / "check_summary.py";
  std::ofstream(script) << "import json, sys\n"
                           "def bad(c): raise ValueError(c)\n"
                           "d = json.load(open(sys.argv[1]), parse_constant=bad)\n"
                        << asserts << "\n";
  const std::string cmd =
      "/usr/bin/python3 " + script.string() + " " + (dir / "summary.json").string();
  const int rc = std::system(cmd.c_str());
  fs::remove(script);
  return rc;
}

RunOptions quiet(const fs::path& dir) {
  RunOptions o;
  o.outdir = dir;
  o.progress = false;
  o.print_result = false;
  return o;
}

}  // namespace

TEST(IoDriver, RelativeChange) {
  EXPECT_DOUBLE_EQ(relative_change(1.5, 1.0), 0.5);
  EXPECT_DOUBLE_EQ(relative_change(-3.0, -2.0), 0.5);
  EXPECT_DOUBLE_EQ(relative_change(0.25, 0.0), 0.25);  // no scale: absolute
}

TEST(IoDriver, CompletedRunWritesEveryOutput) {
  const auto dir = iotest::fresh_dir("driver_ok") / "out";  // outdir is created by the driver
  auto opts = quiet(dir);
  opts.diagnostics.push_back([](const Simulation& sim, toml::table& d) {
    d.insert("final_step_seen", static_cast<int64_t>(sim.steps()));
  });
  const Problem p = gas_at_rest();
  const RunReport r = run_problem(p, opts);

  EXPECT_EQ(r.status, "completed");
  EXPECT_TRUE(r.reason.empty());
  EXPECT_NEAR(r.t_end, 0.3, 0.3 * 1e-12);
  EXPECT_GT(r.steps, 3);  // at least one step per snapshot interval
  EXPECT_EQ(r.cells, 12u);
  EXPECT_EQ(r.threads, omp_get_max_threads());
  EXPECT_GT(r.ns_per_cell_update, 0.0);
  EXPECT_LE(r.mass_error_rel, 1e-13);  // closed box, no flow: round-off only
  EXPECT_LE(r.energy_error_rel, 1e-12);

  // deck.resolved.toml is the resolved table, re-readable as TOML.
  const auto deck = toml::parse_file((dir / "deck.resolved.toml").string());
  EXPECT_EQ(deck, p.resolved);

  // history: header, then the initial row and one row per step (history_interval = 0).
  const auto hist = lines_of(dir / "history.csv");
  ASSERT_EQ(hist.size(), static_cast<std::size_t>(r.steps) + 2);
  EXPECT_EQ(hist[0],
            "step,time,dt,mass,momentum_x,momentum_y,internal_energy,kinetic_energy,total_energy,"
            "mass_error_rel,energy_error_rel,dt_limit_x,dt_limit_y,mass_out,energy_out,"
            "mass_error_net_rel,energy_error_net_rel");
  EXPECT_EQ(hist[1].substr(0, 4), "0,0,");
  EXPECT_EQ(hist.back().substr(0, hist.back().find(',')), std::to_string(r.steps));

  // Snapshots at t = 0, 0.1, 0.2 and 0.3 (the end coincides with the last interval: no duplicate).
  const std::string xdmf = slurp(dir / "fields.xdmf");
  for (int k = 0; k < 4; ++k) {
    const auto snap = dir / "snapshots" / (std::string("snapshot_0000") + char('0' + k) + ".h5");
    EXPECT_TRUE(fs::exists(snap)) << snap;
    EXPECT_NE(xdmf.find(snap.filename().string()), std::string::npos);
  }
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "snapshot_00004.h5"));
  for (const auto& e : fs::recursive_directory_iterator(dir))
    EXPECT_EQ(e.path().string().find(".tmp."), std::string::npos) << e.path();

  if (!have_python()) GTEST_SKIP() << "python3 not available for the JSON checks";
  const std::string asserts = fmt::format(
      "req = ['status','steps','t_end','wall_s','threads','cells','ns_per_cell_update',\n"
      "       'mass_error_rel','energy_error_rel','totals_initial','totals_final','problem',\n"
      "       'geometry','nx','ny','diagnostics','stopped_by','mass_error_rel_final',\n"
      "       'energy_error_rel_final','cell_updates','snapshots','history_rows']\n"
      "missing = [k for k in req if k not in d]\n"
      "assert not missing, missing\n"
      "assert d['status'] == 'completed' and 'reason' not in d and d['stopped_by'] == 't_end'\n"
      "assert d['problem'] == 'gas_at_rest' and d['geometry'] == 'planar'\n"
      "assert d['nx'] == 4 and d['ny'] == 3 and d['cells'] == 12 and d['steps'] == {}\n"
      "assert d['snapshots'] == 4 and d['history_rows'] == {}\n"
      "assert abs(d['ns_per_cell_update'] - d['wall_s'] * d['threads'] * 1e9 / d['cell_updates'])"
      " <= 1e-12 * d['ns_per_cell_update']\n"
      "assert d['cell_updates'] == 12 * d['steps']\n"
      "ti, tf = d['totals_initial'], d['totals_final']\n"
      "assert abs(ti['mass'] - 1.0 * 0.75) < 1e-15, ti\n"  // rho = 1 over a 1 x 0.75 box
      "assert abs(ti['internal_energy'] - 2.5 * 0.75) < 1e-14, ti\n"
      "assert set(ti) == {{'mass','momentum_x','momentum_y','internal_energy','kinetic_energy',"
      "'total_energy'}}\n"
      "assert d['diagnostics'] == {{'final_step_seen': {}}}, d['diagnostics']\n",
      r.steps, r.steps + 1, r.steps);
  EXPECT_EQ(check_summary(dir, asserts), 0) << slurp(dir / "summary.json");
  fs::remove_all(dir.parent_path());
}

TEST(IoDriver, MaxStepsStopsEarlyWithFinalOutputs) {
  const auto dir = iotest::fresh_dir("driver_max");
  auto opts = quiet(dir);
  opts.max_steps = 2;
  Problem p = gas_at_rest();
  p.output.snapshot_interval = 0.0;  // only start and end
  p.output.history_interval = 1.0;   // longer than the run: only the first and last rows
  const RunReport r = run_problem(p, opts);
  EXPECT_EQ(r.status, "completed");
  EXPECT_EQ(r.steps, 2);
  EXPECT_LT(r.t_end, 0.3);
  EXPECT_EQ(lines_of(dir / "history.csv").size(), 3u);  // header, step 0, step 2
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "snapshot_00001.h5"));
  EXPECT_FALSE(fs::exists(dir / "snapshots" / "snapshot_00002.h5"));
  EXPECT_NE(slurp(dir / "summary.json").find("\"stopped_by\" : \"max_steps\""), std::string::npos);
  fs::remove_all(dir);
}

TEST(IoDriver, PhysicsErrorEndsRunAsFailedWithLastSnapshot) {
  const auto dir = iotest::fresh_dir("driver_fail");
  auto opts = quiet(dir);
  opts.on_step = [](const Simulation& sim) {
    if (sim.steps() == 3)
      throw PhysicsError("negative density in material 'gas' at cell (2, 1)", sim.steps(),
                         sim.time(), 2, 1, "gas");
  };
  Problem p = gas_at_rest();
  p.output.snapshot_interval = 0.0;
  const RunReport r = run_problem(p, opts);  // no exception
  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.reason, "negative density in material 'gas' at cell (2, 1)");
  EXPECT_EQ(r.steps, 3);
  // Snapshots: t = 0 and the failed state at step 3.
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "snapshot_00001.h5"));
  EXPECT_NE(slurp(dir / "fields.xdmf").find("Name=\"step_3\""), std::string::npos);
  EXPECT_EQ(lines_of(dir / "history.csv").size(), 5u);  // header + steps 0..3
  if (!have_python()) GTEST_SKIP();
  EXPECT_EQ(check_summary(dir,
                          "assert d['status'] == 'failed' and d['stopped_by'] == 'error'\n"
                          "assert d['reason'].startswith('negative density')\n"
                          "assert d['failure'] == {'step': 3, 'time': d['failure']['time'], 'i': 2,"
                          " 'j': 1, 'material': 'gas'}\n"
                          "assert d['steps'] == 3\n"),
            0)
      << slurp(dir / "summary.json");
  fs::remove_all(dir);
}

TEST(IoDriver, OtherExceptionsAreRecordedThenRethrown) {
  const auto dir = iotest::fresh_dir("driver_error");
  auto opts = quiet(dir);
  opts.on_step = [](const Simulation&) { throw std::runtime_error("disk on fire"); };
  EXPECT_THROW(run_problem(gas_at_rest(), opts), std::runtime_error);
  const std::string summary = slurp(dir / "summary.json");
  EXPECT_NE(summary.find("\"status\" : \"error\""), std::string::npos) << summary;
  EXPECT_NE(summary.find("\"reason\" : \"disk on fire\""), std::string::npos) << summary;
  fs::remove_all(dir);
}
