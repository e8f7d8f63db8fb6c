// libFuzzer target: arbitrary bytes as deck text through crater::parse_deck (docs/fuzzing.md).
//
// A DeckError is the deck reader's answer to bad input and ends the input quietly. Any other
// exception escapes to libFuzzer (an "uncaught exception" crash), as do sanitizer reports, hangs
// and out-of-memory: each is a bug in the reader.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "setup/deck.hpp"

namespace {

// Meshes beyond this are refused like the production limit (same code path, same message), so
// every input stays a fraction of a millisecond to paint.
constexpr std::size_t kFuzzMaxCells = 4096;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    // Relative SESAME paths resolve against the corpus directory of seeds that name one.
    (void)crater::parse_deck(text, {}, "fuzz/corpus/deck/fuzz.toml", kFuzzMaxCells);
  } catch (const crater::DeckError&) {
  }
  return 0;
}
