// "No allocation in the time loop" (DESIGN, performance rules), checked: this file replaces the
// global operator new for the whole test program with one that counts, while a test has
// switched counting on, every allocation made by any thread. Each test builds the study deck
// (examples/steel_on_edm3.toml) at 50 um with one option set, steps it past its start (where
// the OpenMP team and the per-run buffers come into being), then counts over further steps of
// the solver and the impact diagnostics' step hook, which is what the run loop does between
// history rows. The count must be zero: a vector built per step is the kind of slip this
// catches (session 17 found one in the slip code; put back, it fails the slip tests with 100
// allocations in 100 steps).
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>
#include <string>
#include <vector>

#include "core/driver.hpp"
#include "core/simulation.hpp"
#include "diagnostics/impact_hooks.hpp"
#include "setup/deck.hpp"

namespace {

std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};

void* counted_allocation(std::size_t size) {
  if (g_counting.load(std::memory_order_relaxed))
    g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}

}  // namespace

void* operator new(std::size_t size) {
  return counted_allocation(size);
}
void* operator new[](std::size_t size) {
  return counted_allocation(size);
}
void operator delete(void* p) noexcept {
  std::free(p);
}
void operator delete[](void* p) noexcept {
  std::free(p);
}
void operator delete(void* p, std::size_t) noexcept {
  std::free(p);
}
void operator delete[](void* p, std::size_t) noexcept {
  std::free(p);
}

namespace {

// Allocations made by `steps` steps of the study deck with `overrides`, after `warmup` steps
// (2685 m/s: the counted steps run from about 0.55 to 0.85 us, the sphere deep in the target,
// yielding, its steel sliding and mixing along the channel).
long allocations_per_steps(const std::vector<std::string>& overrides, int warmup, int steps) {
  std::vector<std::string> sets = {"mesh.cell_size=50e-6"};
  sets.insert(sets.end(), overrides.begin(), overrides.end());
  const crater::Problem pb =
      crater::load_deck(std::string(CRATER_SOURCE_DIR) + "/examples/steel_on_edm3.toml", sets);
  crater::Simulation sim(pb);
  crater::RunOptions opts;
  opts.outdir = "unused";  // the hooks write files only at the end of a run, never called here
  EXPECT_TRUE(crater::diagnostics::attach_impact_diagnostics(pb, opts));
  const double t_stop = pb.time.t_end;
  std::vector<double> row(opts.history_columns.size());
  auto advance = [&] {
    sim.step(t_stop);
    opts.on_step(sim);
    opts.history_values(sim, row);  // as if every step wrote a history row
  };
  for (int k = 0; k < warmup; ++k) advance();
  g_allocations = 0;
  g_counting = true;
  for (int k = 0; k < steps; ++k) advance();
  g_counting = false;
  EXPECT_GT(sim.time(), 0.0);
  return g_allocations.load();
}

TEST(TimeLoopAllocations, CounterSeesAnAllocation) {
  // The counter itself works: a vector built while counting is seen.
  g_allocations = 0;
  g_counting = true;
  std::vector<double> v(100, 1.0);
  g_counting = false;
  EXPECT_GE(g_allocations.load(), 1);
  EXPECT_EQ(v.size(), 100U);
}

TEST(TimeLoopAllocations, StudyDeckAllocatesNothingPerStep) {
  EXPECT_EQ(allocations_per_steps({}, 200, 100), 0);
}

TEST(TimeLoopAllocations, StudyDeckWithFreeSlipAllocatesNothingPerStep) {
  EXPECT_EQ(
      allocations_per_steps({"numerics.projectile_slip=true", "numerics.slip_acceleration=\"free\"",
                             "numerics.slip_friction=0.2"},
                            200, 100),
      0);
}

TEST(TimeLoopAllocations, StudyDeckWithSharedSlipAndCrackOpeningAllocatesNothingPerStep) {
  EXPECT_EQ(allocations_per_steps({"numerics.projectile_slip=true", "numerics.crack_opening=true"},
                                  200, 100),
            0);
}

}  // namespace
