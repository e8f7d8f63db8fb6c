// `crater bench [--json] [--steps N] [--threads N]`: time Simulation::step on problems built
// in code. Cost = wall x threads x 1e9 / (cells x steps) ns per cell update (DESIGN section 7).
#include <fmt/format.h>

#include <chrono>
#include <iostream>
#include <memory>

#include "app/bench_problems.hpp"
#include "app/commands.hpp"
#include "core/simulation.hpp"
#include "setup/deck.hpp"

namespace crater::app {

namespace {

struct BenchArgs {
  bool json = false;
  long steps = 20;
  int threads = 0;
  std::string only;
};

struct BenchResult {
  std::string name;
  std::size_t cells = 0;
  long steps = 0;
  int threads = 1;
  double wall_s = 0.0;
  double ns_per_cell_update = 0.0;
};

BenchResult time_problem(const BenchProblem& b, long steps, int threads) {
  const Problem p = build_bench_problem(b);
  Simulation sim(p);
  // Warm-up: first-touch pages, caches and any lazily built tables out of the timing.
  for (long k = 0; k < b.warmup_steps; ++k) sim.step(p.time.t_end);
  const auto t0 = std::chrono::steady_clock::now();
  for (long k = 0; k < steps; ++k) sim.step(p.time.t_end);
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  BenchResult r;
  r.name = b.name;
  r.cells = p.mesh.interior_cells();
  r.steps = steps;
  r.threads = threads;
  r.wall_s = wall;
  r.ns_per_cell_update =
      wall * threads * 1e9 / (static_cast<double>(r.cells) * static_cast<double>(steps));
  return r;
}

}  // namespace

void add_bench_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<BenchArgs>();
  CLI::App* cmd = app.add_subcommand("bench", "Time the solver on built-in problems");
  cmd->add_flag("--json", args->json, "Print a JSON list instead of a table");
  cmd->add_option("--steps", args->steps,
                  "Timed steps per problem (after the problem's warm-up steps)")
      ->check(CLI::Range(1L, 1000000L));
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: OMP_NUM_THREADS)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--only", args->only, "Run only the named problem");
  cmd->callback([args, &ctx] {
    const int threads = apply_threads(args->threads);
    std::vector<BenchResult> results;
    bool found = false, failed = false;
    for (const auto& b : bench_problems()) {
      if (!args->only.empty() && b.name != args->only) continue;
      found = true;
      try {
        results.push_back(time_problem(b, args->steps, threads));
      } catch (const std::exception& e) {
        // One failing problem does not hide the others' timings.
        std::cerr << "crater bench: " << b.name << ": error: " << e.what() << '\n';
        failed = true;
      }
    }
    if (!found) {
      std::cerr << "crater bench: no problem named '" << args->only << "'\n";
      ctx.exit_code = kExitBadInput;
      return;
    }
    if (args->json) {
      std::cout << "[";
      for (std::size_t k = 0; k < results.size(); ++k) {
        const auto& r = results[k];
        std::cout << fmt::format(
            "{}\n  {{\"name\": \"{}\", \"cells\": {}, \"steps\": {}, \"threads\": {}, "
            "\"wall_s\": {:.6g}, \"ns_per_cell_update\": {:.6g}}}",
            k ? "," : "", r.name, r.cells, r.steps, r.threads, r.wall_s, r.ns_per_cell_update);
      }
      std::cout << "\n]\n";
    } else {
      std::cout << fmt::format("{:<26} {:>10} {:>7} {:>8} {:>10} {:>12}\n", "problem", "cells",
                               "steps", "threads", "wall (s)", "ns/cell/upd");
      for (const auto& r : results)
        std::cout << fmt::format("{:<26} {:>10} {:>7} {:>8} {:>10.4f} {:>12.2f}\n", r.name, r.cells,
                                 r.steps, r.threads, r.wall_s, r.ns_per_cell_update);
    }
    ctx.exit_code = failed ? kExitRunFailed : kExitOk;
  });
}

}  // namespace crater::app
