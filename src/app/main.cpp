// crater command line: one subcommand per file in src/app/, registered here.
// Exit codes: 0 ok, 1 a run failed, 2 bad input (deck or command line).
#include <CLI/CLI.hpp>

#include "app/commands.hpp"

int main(int argc, char** argv) {
  using namespace crater::app;
  CLI::App app{"crater: a 2D Eulerian multi-material shock-physics code (hydrocode)", "crater"};
  app.set_version_flag("--version", std::string("crater ") + CRATER_VERSION);
  app.require_subcommand(1);
  CommandContext ctx;
  ctx.argv.assign(argv, argv + argc);
  add_run_command(app, ctx);
  add_check_command(app, ctx);
  add_bench_command(app, ctx);
  add_material_command(app, ctx);
  add_sweep_command(app, ctx);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help/version, or the parse error
    return code == 0 ? kExitOk : kExitBadInput;
  }
  return ctx.exit_code;
}
