#include "diagnostics/impact_files.hpp"

#include <fmt/format.h>

#include <iterator>
#include <string>

#include "io/atomic_file.hpp"

namespace crater::diagnostics {

// %.17g as history.csv: every value round-trips.
void write_crater_profile_csv(const std::filesystem::path& path, const CraterProfile& p) {
  std::string out = "r,depth\n";
  for (std::size_t k = 0; k < p.r.size(); ++k)
    fmt::format_to(std::back_inserter(out), "{:.17g},{:.17g}\n", p.r[k], p.depth[k]);
  io::write_file_atomic(path, out);
}

void write_outline_csv(const std::filesystem::path& path, const std::vector<Polyline>& lines) {
  std::string out = "contour,r,z\n";
  for (std::size_t l = 0; l < lines.size(); ++l)
    for (std::size_t k = 0; k < lines[l].x.size(); ++k)
      fmt::format_to(std::back_inserter(out), "{},{:.17g},{:.17g}\n", l, lines[l].x[k],
                     lines[l].y[k]);
  io::write_file_atomic(path, out);
}

}  // namespace crater::diagnostics
