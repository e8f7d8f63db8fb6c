// A run that goes unphysical (issue #6): one cell of a gas box is given a NaN energy after the
// deck is read, and the real detection path -- Simulation::check_state after the step, not a
// hook that throws -- must stop the run with a message naming the step, the time, the cell, the
// material and its state; write a last snapshot at the failed step; and leave summary.json with
// status "failed", the reason and the failure record.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <string>

#include "core/driver.hpp"
#include "setup/deck.hpp"
#include "test_io_problem.hpp"

namespace fs = std::filesystem;
using namespace crater;

namespace {

const char* kDeck = R"([problem]
name = "forced_nan"
[mesh]
x = { lo = 0.0, hi = 1.0, cells = 8 }
y = { lo = 0.0, hi = 1.0, cells = 8 }
[time]
end = 1.0
[output]
snapshot_interval = 0.0
[materials.gas]
eos = "ideal_gas"
[objects.gas]
shape = "box"
material = "gas"
x = [0.0, 1.0]
y = [0.0, 1.0]
pressure = 1e5
)";

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

void expect_has(const std::string& text, const std::string& fragment) {
  EXPECT_NE(text.find(fragment), std::string::npos) << "[" << fragment << "] in\n" << text;
}

TEST(IoForcedNan, UnphysicalCellStopsTheRunWithWhereWhenAndState) {
  Problem p = parse_deck(kDeck);
  // Cell (0, 0): its pressure is NaN from the first EOS call.
  p.initial.mat[1].sie[p.mesh.cell(0, 0)] = std::numeric_limits<double>::quiet_NaN();

  const fs::path dir = iotest::fresh_dir("forced_nan");
  RunOptions opts;
  opts.outdir = dir;
  opts.progress = false;
  opts.print_result = false;
  const RunReport r = run_problem(p, opts);  // a physics failure is a result, not an exception

  EXPECT_EQ(r.status, "failed");
  EXPECT_EQ(r.steps, 1);
  // "non-finite state in material 'gas' at cell (i, j) [x = .., y = ..], step 1, t = .. s:
  //  vf = .., rho = .., sie = .., p = ..". The step turns the NaN cell and its neighbours into
  // void (vf = 0: their mass is lost, see docs/verification.md), so the first bad cell the check
  // finds is the nearest NaN beyond them, two cells from the forced one.
  expect_has(r.reason, "non-finite state in material 'gas' at cell (");
  expect_has(r.reason, "], step 1, t = ");
  expect_has(r.reason, " s: vf = 1, rho = 1, sie = nan, p = nan");
  int i = -1, j = -1;
  ASSERT_EQ(std::sscanf(r.reason.c_str() + r.reason.find("cell (") + 6, "%d, %d", &i, &j), 2);
  EXPECT_LE(std::max(i, j), 2) << r.reason;
  EXPECT_GE(std::min(i, j), 0) << r.reason;

  // The last snapshot is the failed state (step 1), indexed with the initial one.
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "snapshot_00000.h5"));
  EXPECT_TRUE(fs::exists(dir / "snapshots" / "snapshot_00001.h5"));
  expect_has(slurp(dir / "fields.xdmf"), "Name=\"step_1\"");

  const std::string summary = slurp(dir / "summary.json");
  expect_has(summary, "\"status\" : \"failed\"");
  expect_has(summary, "\"stopped_by\" : \"error\"");
  expect_has(summary, "\"reason\" : \"non-finite state in material 'gas' at cell (");
  expect_has(summary, "\"material\" : \"gas\"");
  expect_has(summary, "\"step\" : 1");
  expect_has(summary, "\"i\" : " + std::to_string(i));
  expect_has(summary, "\"j\" : " + std::to_string(j));
  fs::remove_all(dir);
}

}  // namespace
