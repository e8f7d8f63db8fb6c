#pragma once
// The crater subcommands. Each lives in its own file (src/app/<command>.cpp) and registers one
// CLI11 subcommand whose callback stores the process exit code in `CommandContext`.
#include <CLI/CLI.hpp>
#include <string>
#include <vector>

namespace crater::app {

// Exit codes shared by every command.
inline constexpr int kExitOk = 0;
inline constexpr int kExitRunFailed = 1;
inline constexpr int kExitBadInput = 2;

struct CommandContext {
  int exit_code = kExitOk;
  std::vector<std::string> argv;  // the command line as given (sweep records it)
};

void add_run_command(CLI::App& app, CommandContext& ctx);
void add_check_command(CLI::App& app, CommandContext& ctx);
void add_bench_command(CLI::App& app, CommandContext& ctx);
void add_material_command(CLI::App& app, CommandContext& ctx);
void add_sweep_command(CLI::App& app, CommandContext& ctx);

// Shared option helpers.
// Adds `--set dotted.key=value` (repeatable; one value per --set).
CLI::Option* add_set_option(CLI::App& cmd, std::vector<std::string>& sets);
// Sets the OpenMP thread count when n > 0; returns the count the solver will use.
int apply_threads(int n);

}  // namespace crater::app
