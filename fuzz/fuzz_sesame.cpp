// libFuzzer target: arbitrary bytes as a SESAME ASCII file through crater::eos::read_sesame
// (docs/fuzzing.md).
//
// The material id asked for is the one in the input's first record header (else 1), so inputs
// that start like a real file reach the table-301 checks. std::runtime_error is the reader's
// answer to a bad file; any other exception, a sanitizer report, a hang or running out of memory
// is a bug. A table that reads must evaluate to finite values inside and outside its grid.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <sstream>
#include <stdexcept>
#include <string>

#include "materials/eos/sesame_table.hpp"

namespace {

int first_material_id(const std::string& text) {
  std::istringstream in(text.substr(0, text.find('\n')));
  long flag = 0, id = 0;
  if (in >> flag >> id && id >= 1 && id <= 999999) return static_cast<int>(id);
  return 1;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  std::istringstream in(text);
  crater::eos::SesameTable table;
  try {
    table = crater::eos::read_sesame(in, "fuzz.ses", first_material_id(text));
  } catch (const std::runtime_error&) {
    return 0;
  }
  // A table the reader accepted: its reference state and a few probes must be finite.
  const auto& d = *table.data;
  const double rho_ref = table.reference_density();
  for (const double rho : {rho_ref, d.rho.front(), d.rho.back(), 0.5 * rho_ref, 2.0 * rho_ref})
    for (const double T : {d.T.front(), d.T.back(), 293.0}) {
      const double e = table.energy_from_temperature(rho, T);
      const auto pt = table.eval(rho, e);
      if (!std::isfinite(e) || !std::isfinite(pt.p) || !std::isfinite(pt.c2) || !(pt.c2 > 0.0) ||
          !std::isfinite(table.temperature(rho, e)))
        std::abort();
    }
  return 0;
}
