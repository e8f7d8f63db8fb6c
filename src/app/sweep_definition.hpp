#pragma once
// A sweep's definition, recorded in DIR/sweep.toml when the sweep starts: a later `crater sweep`
// into DIR resumes it only when its definition is the same (deck, deck text, --set, --param
// keys and values); --jobs may differ.
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "app/sweep_params.hpp"

namespace crater::app {

struct SweepDefinition {
  std::filesystem::path deck;  // absolute
  std::string deck_hash;       // deck_fingerprint of the deck file's text
  std::vector<std::string> sets;
  std::vector<SweepParam> params;
  std::string command;  // the command line, for people (not compared)
};

// FNV-1a (64 bit) of the text, as 16 hex digits: notices an edited deck.
[[nodiscard]] std::string deck_fingerprint(std::string_view text);

// The sweep.toml text.
[[nodiscard]] std::string definition_toml(const SweepDefinition& def);

// Empty when the sweep.toml text `recorded` (from `file`, named in messages) holds the same
// definition as `current`; otherwise what differs, in words.
[[nodiscard]] std::string definition_difference(const SweepDefinition& current,
                                                std::string_view recorded,
                                                const std::filesystem::path& file);

// The arguments as one shell command line, quoting those that need it.
[[nodiscard]] std::string shell_command(const std::vector<std::string>& argv);

}  // namespace crater::app
