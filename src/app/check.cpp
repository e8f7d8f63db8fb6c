// `crater check DECK [--set k=v ...]`: validate a deck and summarise it, or list every error.
#include <iostream>
#include <memory>

#include "app/commands.hpp"
#include "setup/boundary_advice.hpp"
#include "setup/deck.hpp"

namespace crater::app {

namespace {
struct CheckArgs {
  std::string deck;
  std::vector<std::string> sets;
};
}  // namespace

void add_check_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<CheckArgs>();
  CLI::App* cmd = app.add_subcommand("check",
                                     "Validate a deck: print a summary and \"ok\", or "
                                     "every error (exit 2)");
  cmd->add_option("DECK", args->deck, "Deck file (TOML)")->required();
  add_set_option(*cmd, args->sets);
  cmd->callback([args, &ctx] {
    try {
      const Problem p = load_deck(args->deck, args->sets);
      for (const std::string& note : boundary_advice(p)) std::cerr << note << '\n';
      std::cout << describe(p) << "\nok\n";
      ctx.exit_code = kExitOk;
    } catch (const DeckError& e) {
      for (const auto& m : e.messages) std::cerr << m << '\n';
      std::cerr << e.messages.size() << (e.messages.size() == 1 ? " error" : " errors") << '\n';
      ctx.exit_code = kExitBadInput;
    }
  });
}

}  // namespace crater::app
