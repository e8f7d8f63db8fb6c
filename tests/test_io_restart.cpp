// Checkpoint/restart: a run stopped by max_steps and restarted from its checkpoint ends bitwise
// identical to one that was never interrupted.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/driver.hpp"
#include "io/checkpoint.hpp"
#include "setup/deck.hpp"
#include "test_io_problem.hpp"

namespace crater {
namespace {

// A 2D multi-material RZ problem with void: a dense gas sphere moving into a stiffened-gas layer
// with strength and a spall criterion (so the solid arrays must be restored too), three sides
// open (so the boundary-flow totals must be restored too).
const char* kDeck = R"(
[problem]
name = "restart"
geometry = "axisymmetric"
[mesh]
x = { lo = 0.0, hi = 1.0, cells = 24 }
y = { lo = -0.5, hi = 1.0, cells = 36 }
[time]
end = 2e-4
[materials.gas]
eos = "ideal_gas"
gamma = 1.4
[materials.water]
eos = "stiffened_gas"
[materials.water.strength]
model = "elastic_plastic"
shear_modulus = 2e9
yield = 2e7
[materials.water.damage]
spall_strength = 5e6
[output]
snapshot_interval = 5e-5
[objects.layer]
shape = "layer"
material = "water"
y = [-0.5, 0.0]
density = 1000.0
pressure = 1e5
[objects.ball]
shape = "sphere"
material = "gas"
center = [0.0, 0.25]
radius = 0.2
density = 5.0
pressure = 1e6
velocity = [0.0, -300.0]
[boundaries]
x_hi = "outflow"
y_lo = "outflow"
y_hi = "outflow"
)";

void expect_same_state(const State& a, const State& b) {
  ASSERT_EQ(a.step, b.step);
  EXPECT_EQ(a.time, b.time);
  EXPECT_EQ(a.u, b.u);
  EXPECT_EQ(a.v, b.v);
  ASSERT_EQ(a.mat.size(), b.mat.size());
  for (std::size_t k = 0; k < a.mat.size(); ++k) {
    EXPECT_EQ(a.mat[k].vf, b.mat[k].vf) << "material " << k;
    EXPECT_EQ(a.mat[k].rho, b.mat[k].rho) << "material " << k;
    EXPECT_EQ(a.mat[k].sie, b.mat[k].sie) << "material " << k;
    EXPECT_EQ(a.mat[k].sxx, b.mat[k].sxx) << "material " << k;
    EXPECT_EQ(a.mat[k].syy, b.mat[k].syy) << "material " << k;
    EXPECT_EQ(a.mat[k].sxy, b.mat[k].sxy) << "material " << k;
    EXPECT_EQ(a.mat[k].eps_p, b.mat[k].eps_p) << "material " << k;
    EXPECT_EQ(a.mat[k].damage, b.mat[k].damage) << "material " << k;
  }
}

void expect_restart_is_bitwise(const Problem& p) {
  const auto whole = iotest::fresh_dir("restart_whole");
  const auto parts = iotest::fresh_dir("restart_parts");
  RunOptions o;
  o.progress = o.print_result = false;
  o.outdir = whole;
  const RunReport full = run_problem(p, o);
  ASSERT_EQ(full.status, "completed");
  ASSERT_GT(full.steps, 40);

  o.outdir = parts;
  o.max_steps = 37;  // odd: the restart must also resume the sweep-order parity
  const RunReport first = run_problem(p, o);
  ASSERT_EQ(first.steps, 37);
  o.max_steps = -1;
  o.restart = parts / "checkpoint.h5";
  const RunReport second = run_problem(p, o);
  ASSERT_EQ(second.status, "completed");
  EXPECT_EQ(second.steps, full.steps);
  EXPECT_EQ(second.mass_error_rel, full.mass_error_rel);
  EXPECT_EQ(second.energy_error_rel, full.energy_error_rel);
  EXPECT_EQ(second.mass_error_net_rel, full.mass_error_net_rel);
  EXPECT_EQ(second.energy_error_net_rel, full.energy_error_net_rel);

  const io::Checkpoint a = io::read_checkpoint(whole / "checkpoint.h5", p);
  const io::Checkpoint b = io::read_checkpoint(parts / "checkpoint.h5", p);
  // The solid layer did yield: the comparison covers a non-trivial plastic state.
  double eps_max = 0.0;
  for (double e : a.state.mat[2].eps_p) eps_max = std::max(eps_max, e);
  EXPECT_GT(eps_max, 1e-4);
  expect_same_state(a.state, b.state);
  EXPECT_NE(a.state.mass_out, 0.0);  // mass crossed the open sides (here more came in)
  EXPECT_EQ(a.state.mass_out, b.state.mass_out);
  EXPECT_EQ(a.state.energy_out, b.state.energy_out);
  EXPECT_EQ(a.last_dt, b.last_dt);
  // The interrupted run's directory holds the uninterrupted run's snapshots (times), plus the
  // one written when it stopped at step 37.
  EXPECT_EQ(b.run.snapshots.size(), a.run.snapshots.size() + 1);
  std::filesystem::remove_all(whole);
  std::filesystem::remove_all(parts);
}

TEST(IoRestart, RestartedRunEndsBitwiseIdentical) {
  expect_restart_is_bitwise(parse_deck(kDeck));
}

// Absorbing sides hold the far field at the initial pressure (the water's 1 bar at y_lo): the
// restart rebuilds it from the deck, not from the checkpointed state, so it is the same.
TEST(IoRestart, RestartWithAbsorbingSidesEndsBitwiseIdentical) {
  expect_restart_is_bitwise(
      parse_deck(kDeck, {"boundaries.x_hi=absorbing", "boundaries.y_lo=absorbing"}));
}

TEST(IoRestart, CheckpointForAnotherMeshIsRefused) {
  const Problem p = parse_deck(kDeck);
  const auto dir = iotest::fresh_dir("restart_mismatch");
  RunOptions o;
  o.progress = o.print_result = false;
  o.outdir = dir;
  o.max_steps = 3;
  ASSERT_EQ(run_problem(p, o).status, "completed");
  const Problem other = parse_deck(kDeck, {"mesh.x.cells=25"});
  try {
    (void)io::read_checkpoint(dir / "checkpoint.h5", other);
    FAIL() << "a checkpoint of a 24-cell mesh was accepted for 25 cells";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nx = 24, the deck gives 25"), std::string::npos)
        << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace crater
