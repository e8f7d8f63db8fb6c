#pragma once
// Reading a TOML deck into a ready-to-run Problem (schema: docs/deck.md).
#include <toml++/toml.h>

#include <cstddef>
#include <filesystem>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "setup/problem.hpp"

namespace crater {

// Every problem found in a deck (syntax, unknown keys, types, ranges, missing keys, bad --set),
// one line each: "file:line:col: error: key = value: what is allowed".
struct DeckError : std::runtime_error {
  std::vector<std::string> messages;
  explicit DeckError(std::vector<std::string> msgs);
};

// Reads, overrides (`--set dotted.key=value`, each as "key=value") and validates a deck file.
// Relative paths in the deck (SESAME files) are taken from the deck's directory; the problem
// name defaults to the file's stem.
Problem load_deck(const std::filesystem::path& file,
                  const std::vector<std::string>& overrides = {});

// The largest mesh (interior cells) a deck may ask for: beyond it the initial state alone would
// take tens of GB, so the deck is refused before any allocation.
inline constexpr std::size_t kMaxDeckCells = 100'000'000;

// The same from deck text; `deck_path` names it in messages and sets the stem and directory.
// `max_cells` lowers the mesh limit (the fuzz target keeps each input cheap with it).
Problem parse_deck(std::string_view text, const std::vector<std::string>& overrides = {},
                   const std::filesystem::path& deck_path = "deck.toml",
                   std::size_t max_cells = kMaxDeckCells);

// Applies one "dotted.key=value" override to a parsed deck: the value is parsed as a TOML value
// (number, bool, string, array, inline table), else taken as a bare string; missing tables on
// the path are created. Problems are appended to `errors`.
void apply_override(toml::table& deck, std::string_view assignment,
                    std::vector<std::string>& errors);

// A one-paragraph human summary (geometry, mesh, materials, objects), as `crater check` prints.
std::string describe(const Problem& problem);

}  // namespace crater
