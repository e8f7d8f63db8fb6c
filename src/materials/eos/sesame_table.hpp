#pragma once
// Tabular EOS from a LANL SESAME-format ASCII file, table 301 (total EOS on a density x
// temperature grid), read by read_sesame (sesame_reader.cpp) and evaluated by bilinear
// interpolation in (rho, T) (sesame_table.cpp). Units in memory are SI; the file's g/cm^3, K,
// GPa and MJ/kg are converted on read. Outside the table rho and T are clamped to its edges.
#include <istream>
#include <memory>
#include <string>
#include <vector>

#include "materials/eos/point.hpp"

namespace crater::eos {

// The ceiling of the table's c^2 (m^2/s^2): the speed of light squared. Far inside an odd but
// accepted table (energies nearly equal across temperatures, densities near 0) the interpolant's
// derivatives can overflow; no sound speed exceeds c_light, so eval never returns inf.
inline constexpr double kSesameC2Max = 299792458.0 * 299792458.0;

struct SesameData {
  int material_id = 0;
  std::vector<double> rho;  // kg/m^3, increasing
  std::vector<double> T;    // K, increasing
  std::vector<double> P;    // Pa, P[iT * nrho + irho]
  std::vector<double> E;    // J/kg, E[iT * nrho + irho]
  // Reference (zero-pressure) density: table 201's rho0 when the file has one, else the
  // zero-pressure density on the 293 K isotherm, else the smallest positive table density.
  double rho_ref = 0.0;
  // c^2 floor (m^2/s^2): 1e-4 times c^2 at (rho_ref, 293 K), which the reader requires in
  // (0, kSesameC2Max].
  double c2_floor = 1.0;
};

struct SesameTable {
  static constexpr const char* kName = "sesame";
  std::shared_ptr<const SesameData> data;
  std::string path;

  [[nodiscard]] Point eval(double rho, double e) const;
  [[nodiscard]] double temperature(double rho, double e) const;
  [[nodiscard]] double energy_from_temperature(double rho, double T) const;
  [[nodiscard]] double reference_density() const;
};

// Reads table 301 of `material_id` from a SESAME ASCII file. Throws std::runtime_error naming the
// file, the line, the material and the entry on any problem: a missing or non-regular file, a
// malformed record, a truncated or non-numeric entry, a word count that does not fit the grid,
// grids (densities >= 0, temperatures >= 0) not strictly increasing, energy decreasing with
// temperature, values beyond double range in SI, or no positive sound speed at the reference
// state.
SesameTable read_sesame(const std::string& path, int material_id);
// The same from a stream; `name` stands for the file in messages and SesameTable::path.
SesameTable read_sesame(std::istream& in, const std::string& name, int material_id);

// c^2 of the interpolant without the floor (used by the reader to set the floor; tests).
[[nodiscard]] Point sesame_eval_unfloored(const SesameData& d, double rho, double e);

}  // namespace crater::eos
