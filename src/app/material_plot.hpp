#pragma once
// The PNG of a `crater material` CSV: runs tools/plot_material_csv.py (matplotlib) on it.
#include <filesystem>
#include <string>

namespace crater::app {

// Writes csv with the extension .png next to it. Returns false, with the reason in `why`, when
// the plot could not be made (no Python 3 / matplotlib, script missing or failing); its output
// goes to plot.log in the CSV's directory. The script is $CRATER_TOOLS_DIR/plot_material_csv.py
// when that is set, else the source tree's tools/ (compiled in as CRATER_TOOLS_DIR).
bool plot_material_csv(const std::filesystem::path& csv, std::string& why);

}  // namespace crater::app
