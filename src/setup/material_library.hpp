#pragma once
// The shipped material library (materials/library.toml; docs/materials.md): named, tagged
// parameter sets a deck uses by name instead of spelling every parameter out.
#include <toml++/toml.h>

#include <filesystem>
#include <string>
#include <vector>

namespace crater::setup {

// The library file: $CRATER_MATERIAL_LIBRARY when set, else the source tree's
// materials/library.toml (compiled in).
[[nodiscard]] std::filesystem::path material_library_path();

// Brings library entries into a parsed deck (before validation):
//  - a material an object names that the deck does not define is copied in from the library;
//  - a [materials.NAME] table without `eos` whose NAME is a library entry starts from that
//    entry, the deck's keys (and --set overrides) replacing the entry's, table by table.
// A deck material with its own `eos` is the deck's alone. Problems (unreadable library) are
// appended to `errors`; an unknown name is left for the deck reader to report.
void merge_library_materials(toml::table& deck, std::vector<std::string>& errors);

}  // namespace crater::setup
