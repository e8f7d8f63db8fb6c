// `crater run DECK [-o OUTDIR] [--set k=v ...] [--max-steps N] [--threads N]`: validate the deck,
// run it, write the outputs. `crater run --restart OUTDIR [-o NEWDIR]` continues OUTDIR's run
// from its checkpoint (its resolved deck, --set still applies). Exit 0 when the run completes,
// 1 when it fails, 2 on bad input.
#include <fmt/format.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <memory>
#include <nlohmann/json.hpp>

#include "app/commands.hpp"
#include "core/driver.hpp"
#include "diagnostics/impact_hooks.hpp"
#include "setup/boundary_advice.hpp"
#include "setup/deck.hpp"

namespace crater::app {

namespace {

struct RunArgs {
  std::string deck;
  std::string outdir;
  std::string restart;  // a run directory holding deck.resolved.toml and checkpoint.h5
  std::vector<std::string> sets;
  long max_steps = -1;
  int threads = 0;
};

// The study's headline numbers (summary.json, docs/diagnostics.md) on one line of stdout.
void print_impact_result(const std::filesystem::path& outdir) {
  std::ifstream in(outdir / "summary.json");
  const auto j = nlohmann::json::parse(in, nullptr, false);
  if (j.is_discarded() || !j.contains("ppd_over_dp")) return;
  auto num = [&](const char* k) { return j.value(k, std::nan("")); };
  std::printf(
      "impact: PPD/d_p = %.3f (PPD %.4g mm), crater diameter/d_p = %.3f (%.4g mm), crater "
      "depth %.4g mm, projectile %s (damaged mass fraction %.3g), max strain rate %.3g /s\n",
      num("ppd_over_dp"), 1e3 * num("ppd_m"), num("crater_diameter_over_dp"),
      1e3 * num("crater_diameter_m"), 1e3 * num("crater_depth_m"),
      j.value("projectile_failed", false) ? "failed" : "intact",
      num("projectile_damaged_mass_fraction"), num("max_strain_rate"));
  std::fflush(stdout);
}

int run(const Problem& p, const RunArgs& a) {
  RunOptions opts;
  opts.outdir = a.outdir;
  opts.max_steps = a.max_steps;
  if (!a.restart.empty()) opts.restart = std::filesystem::path(a.restart) / "checkpoint.h5";
  const bool impact = diagnostics::attach_impact_diagnostics(p, opts);
  const RunReport report = run_problem(p, opts);
  if (impact) print_impact_result(opts.outdir);
  if (report.status != "completed")
    std::cerr << "crater run: " << report.status << ": " << report.reason << '\n';
  return report.status == "completed" ? kExitOk : kExitRunFailed;
}

}  // namespace

void add_run_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<RunArgs>();
  CLI::App* cmd = app.add_subcommand("run", "Run a deck and write its outputs");
  cmd->add_option("DECK", args->deck, "Deck file (TOML)");
  cmd->add_option("--restart", args->restart,
                  "Continue the run in this output directory from its checkpoint");
  cmd->add_option("-o,--outdir", args->outdir, "Output directory (default: out/<problem name>)");
  add_set_option(*cmd, args->sets);
  cmd->add_option("--max-steps", args->max_steps, "Stop after N steps (default: the deck's)")
      ->check(CLI::Range(0L, 1000000000000L));
  cmd->add_option("--threads", args->threads, "OpenMP threads (default: OMP_NUM_THREADS)")
      ->check(CLI::Range(1, 4096));
  cmd->callback([args, &ctx] {
    Problem p;
    if (args->deck.empty() == args->restart.empty()) {
      std::cerr << "crater run: give either DECK or --restart OUTDIR\n";
      ctx.exit_code = kExitBadInput;
      return;
    }
    if (!args->restart.empty()) {
      const std::filesystem::path dir(args->restart);
      if (!std::filesystem::exists(dir / "checkpoint.h5")) {
        std::cerr << "crater run: --restart " << args->restart
                  << ": no checkpoint.h5 there (runs write one when they stop)\n";
        ctx.exit_code = kExitBadInput;
        return;
      }
      args->deck = (dir / "deck.resolved.toml").string();
      if (args->outdir.empty()) args->outdir = args->restart;
    }
    try {
      p = load_deck(args->deck, args->sets);
    } catch (const DeckError& e) {
      for (const auto& m : e.messages) std::cerr << m << '\n';
      ctx.exit_code = kExitBadInput;
      return;
    }
    if (args->outdir.empty()) args->outdir = "out/" + p.name;
    const int threads = apply_threads(args->threads);
    std::cerr << fmt::format("crater run: '{}', {} x {} cells, {} thread{}, output in {}\n", p.name,
                             p.mesh.nx, p.mesh.ny, threads, threads == 1 ? "" : "s", args->outdir);
    for (const std::string& note : boundary_advice(p)) std::cerr << note << '\n';
    try {
      ctx.exit_code = run(p, *args);
    } catch (const std::exception& e) {
      std::cerr << "crater run: error: " << e.what() << '\n';
      ctx.exit_code = kExitRunFailed;
    }
  });
}

}  // namespace crater::app
