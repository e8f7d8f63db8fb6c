// Reader for LANL SESAME ASCII files (the "standard" card-deck layout; LA-UR-19-24891, Sesame
// ASCII File Format). A file is a sequence of records; each starts with a header line
//   flag  material-id  table-id  word-count  [date, version ...]
// (flag 0 or 1; a line whose flag is 2 ends the file), followed by ceil(word-count / 5) lines of
// five numbers in fixed-width E-format fields, 22 characters wide (E22.15; the older 15-wide
// E15.8 cards with a 5-character tag in columns 76-80 are detected from the record's first
// line). Text records (tables 101-199) are skipped up to the next header line.
// Table 301: nr, nt, nr densities (g/cm^3), nt temperatures (K), then nr*nt pressures (GPa) and
// nr*nt specific energies (MJ/kg), density varying fastest; further arrays are ignored.
// Table 201 (optional): zbar, abar, rho0 (g/cm^3), bulk modulus, thermal expansion coefficient.
//
// Checks (each a std::runtime_error naming the file, line, material and entry): the file exists,
// is a regular file and parses; table 301's word count fits its grid; densities and temperatures
// are >= 0 and strictly increasing (so only the first may be 0, as in many LANL tables); the
// energy does not decrease with temperature at any density (the e -> T inversion of
// sesame_table.cpp needs that); every value is within +-1e300 in SI; and the table gives a sound
// speed at its reference state, 0 < c^2 <= c_light^2.
#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <tuple>
#include <vector>

#include "materials/eos/c2_floor.hpp"
#include "materials/eos/sesame_table.hpp"

namespace crater::eos {

namespace {

constexpr double kGcc = 1000.0;  // g/cm^3 -> kg/m^3
constexpr double kGPa = 1e9;     // GPa -> Pa
constexpr double kMJkg = 1e6;    // MJ/kg -> J/kg
constexpr double kTref = 293.0;  // K, isotherm used for the reference density and c^2 floor
// Largest |value| accepted in SI: far above any physical state, and small enough that the
// differences the interpolation takes (x[i+1] - x[i], e - E) cannot overflow.
constexpr double kMaxMagnitude = 1e300;

bool in_range(double x_si) {
  return std::abs(x_si) <= kMaxMagnitude;
}  // false for NaN, inf

struct Header {
  int flag = 0, material = 0, table = 0;
  long words = 0;
};

bool parse_int(const std::string& s, long& out) {
  if (s.empty()) return false;
  char* end = nullptr;
  out = std::strtol(s.c_str(), &end, 10);
  return *end == '\0';
}

// A header line has at least four integer tokens, the first 0, 1 or 2; a lone "2" ends the file.
std::optional<Header> parse_header(const std::string& line) {
  std::istringstream in(line);
  std::vector<std::string> tok;
  for (std::string t; tok.size() < 4 && in >> t;) tok.push_back(t);
  long v[4] = {0, 0, 0, 0};
  if (tok.empty() || !parse_int(tok[0], v[0]) || v[0] < 0 || v[0] > 2) return std::nullopt;
  if (v[0] == 2) return Header{2, 0, 0, 0};
  if (tok.size() < 4) return std::nullopt;
  for (int k = 1; k < 4; ++k)
    if (!parse_int(tok[k], v[k])) return std::nullopt;
  // Material and table ids are ints: anything else is not a header (no silent wrap-around).
  for (int k = 1; k < 3; ++k)
    if (v[k] < 0 || v[k] > INT_MAX) return std::nullopt;
  return Header{static_cast<int>(v[0]), static_cast<int>(v[1]), static_cast<int>(v[2]), v[3]};
}

bool blank(const std::string& s) {
  return std::all_of(s.begin(), s.end(), [](unsigned char ch) { return std::isspace(ch); });
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return {};
  return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// One Fortran E-format field: accepts D exponents and the exponent-without-letter form that
// Fortran writes for 3-digit exponents ("1.234567-100").
bool parse_real(std::string s, double& out) {
  s = trim(s);
  if (s.empty()) return false;
  for (char& ch : s)
    if (ch == 'd' || ch == 'D') ch = 'E';
  if (s.find_first_of("eE") == std::string::npos) {
    const auto k = s.find_last_of("+-");
    if (k != std::string::npos && k > 0) s = s.substr(0, k) + 'E' + s.substr(k);
  }
  char* end = nullptr;
  out = std::strtod(s.c_str(), &end);
  return *end == '\0' && std::isfinite(out);
}

[[noreturn]] void fail_file(const std::string& path, long line, const std::string& why) {
  std::ostringstream m;
  m << "SESAME file '" << path << "'";
  if (line > 0) m << ", line " << line;
  m << ": " << why;
  throw std::runtime_error(m.str());
}

class Reader {
 public:
  Reader(std::istream& in, std::string path) : path_(std::move(path)), in_(in) {
    if (!in_) fail(0, "cannot open file (unreadable)");
  }

  // Messages about one record's contents start with its material and table (set_context).
  [[noreturn]] void fail(long line, const std::string& why) const {
    fail_file(path_, line, context_ + why);
  }
  void set_context(const Header& h) {
    context_ =
        "material " + std::to_string(h.material) + ", table " + std::to_string(h.table) + ": ";
  }
  void clear_context() { context_.clear(); }

  bool next_line(std::string& s) {
    if (!std::getline(in_, s)) return false;
    if (!s.empty() && s.back() == '\r') s.pop_back();
    ++line_;
    return true;
  }
  [[nodiscard]] long line() const { return line_; }

  // Next non-blank line, which must be a record header; nullopt at end of file.
  std::optional<Header> next_header() {
    std::string s;
    if (!pending_.empty()) {
      s.swap(pending_);
      ++line_;
    } else {
      do {
        if (!next_line(s)) return std::nullopt;
      } while (blank(s));
    }
    auto h = parse_header(s);
    if (!h)
      fail(line_, "expected a record header (flag, material id, table id, word count), got '" +
                      trim(s) + "'");
    if (h->flag != 2 && h->words < 0) fail(line_, "negative word count in record header");
    return h;
  }

  // Skips a record's body: everything up to the next header line.
  void skip_record() {
    std::string s;
    while (next_line(s)) {
      if (!blank(s) && parse_header(s)) {
        pending_ = s;
        --line_;  // counted again when next_header consumes it
        return;
      }
    }
  }

  // Reads `n` numbers of a record (material, table for messages), with the line of each.
  void read_words(long n, const Header& h, std::vector<double>& w, std::vector<long>& lines) {
    w.clear();
    lines.clear();
    int width = 22;
    bool first = true;
    std::string s;
    while (static_cast<long>(w.size()) < n) {
      if (!next_line(s)) {
        std::ostringstream m;
        m << "end of file after " << w.size() << " of " << n << " words of table " << h.table
          << " (material " << h.material << "): truncated data";
        fail(line_, m.str());
      }
      if (parse_header(s)) {
        std::ostringstream m;
        m << "record header found after " << w.size() << " of " << n << " words of table "
          << h.table << " (material " << h.material << "): truncated data";
        fail(line_, m.str());
      }
      const std::string t = s.substr(0, s.find_last_not_of(" \t") + 1);
      if (first) {
        // E15.8 cards are 75 characters of data plus an optional 5-character tag.
        if (n - static_cast<long>(w.size()) >= 5 && t.size() >= 75 && t.size() <= 80) width = 15;
        first = false;
      }
      const long want = std::min<long>(5, n - static_cast<long>(w.size()));
      for (long k = 0; k < want; ++k) {
        const auto pos = static_cast<std::size_t>(k * width);
        if (pos >= t.size()) {
          std::ostringstream m;
          m << "line has " << k << " numbers, expected " << want << " (after " << w.size() << " of "
            << n << " words of table " << h.table << ", material " << h.material
            << "): truncated data";
          fail(line_, m.str());
        }
        const std::string field = s.substr(pos, static_cast<std::size_t>(width));
        double x = 0.0;
        if (!parse_real(field, x)) {
          std::ostringstream m;
          m << "non-numeric token '" << trim(field) << "' (word " << w.size() + 1 << " of " << n
            << " of table " << h.table << ", material " << h.material << ")";
          fail(line_, m.str());
        }
        w.push_back(x);
        lines.push_back(line_);
      }
    }
  }

 private:
  std::string path_;
  std::istream& in_;
  std::string context_;
  long line_ = 0;
  std::string pending_;  // a header line read ahead by skip_record
};

long as_count(const Reader& r, double x, long line, const char* what) {
  if (!(x >= 2.0) || x != std::floor(x) || x > 1e7) {
    std::ostringstream m;
    m << what << " = " << x << " must be an integer >= 2";
    r.fail(line, m.str());
  }
  return static_cast<long>(x);
}

void check_grid(const Reader& r, const std::vector<double>& w, const std::vector<long>& lines,
                std::size_t start, std::size_t n, const char* what, double to_si) {
  for (std::size_t k = 0; k < n; ++k) {
    const double x = w[start + k];
    if (!in_range(x * to_si)) {
      std::ostringstream m;
      m << what << " " << x << " (grid index " << k
        << ") is out of range (|value| <= " << kMaxMagnitude << " in SI)";
      r.fail(lines[start + k], m.str());
    }
    if (x < 0.0) {
      std::ostringstream m;
      m << "negative " << what << " " << x << " (grid index " << k << ")";
      r.fail(lines[start + k], m.str());
    }
    if (k > 0 && !(x > w[start + k - 1])) {
      std::ostringstream m;
      m << what << " grid not strictly increasing at index " << k << " (" << w[start + k - 1]
        << " then " << x << ")";
      r.fail(lines[start + k], m.str());
    }
  }
}

// Every P and E entry in range in SI, and E(rho_i, T_j) non-decreasing in j at every density i.
void check_surfaces(const Reader& r, const std::vector<double>& w, const std::vector<long>& lines,
                    std::size_t nr, std::size_t nt) {
  const std::size_t t0 = 2 + nr, p0 = t0 + nt, e0 = p0 + nr * nt;
  for (std::size_t j = 0; j < nt; ++j)
    for (std::size_t i = 0; i < nr; ++i) {
      const std::size_t k = j * nr + i;
      for (const auto& [start, scale, what, unit] :
           {std::tuple{p0, kGPa, "pressure", "GPa"}, std::tuple{e0, kMJkg, "energy", "MJ/kg"}})
        if (!in_range(w[start + k] * scale)) {
          std::ostringstream m;
          m << what << " " << w[start + k] << " " << unit << " at density index " << i
            << ", temperature index " << j << " is out of range (|value| <= " << kMaxMagnitude
            << " in SI)";
          r.fail(lines[start + k], m.str());
        }
      if (j > 0 && w[e0 + k] < w[e0 + k - nr]) {
        std::ostringstream m;
        m << "energy decreases with temperature at density index " << i << " (" << w[2 + i]
          << " g/cm^3): " << w[e0 + k - nr] << " MJ/kg at T = " << w[t0 + j - 1] << " K, then "
          << w[e0 + k] << " MJ/kg at T = " << w[t0 + j]
          << " K (the energy must not decrease with temperature)";
        r.fail(lines[e0 + k], m.str());
      }
    }
}

std::string join(const std::set<int>& s) {
  std::ostringstream m;
  bool first = true;
  for (int v : s) m << (first ? "" : ", ") << v, first = false;
  return s.empty() ? std::string("none") : m.str();
}

// Zero crossing of P(rho, kTref) going up in density, else the smallest positive density.
double reference_density_of(const std::shared_ptr<const SesameData>& data, double rho0_201) {
  if (rho0_201 > 0.0) return rho0_201;
  const SesameData& d = *data;
  const SesameTable t{data, ""};
  double prev_rho = 0.0, prev_p = 0.0;
  bool have_prev = false;
  for (double rho : d.rho) {
    if (!(rho > 0.0)) continue;
    const double p = sesame_eval_unfloored(d, rho, t.energy_from_temperature(rho, kTref)).p;
    if (have_prev && prev_p < 0.0 && p >= 0.0)
      return prev_rho - prev_p * (rho - prev_rho) / (p - prev_p);
    prev_rho = rho, prev_p = p, have_prev = true;
  }
  for (double rho : d.rho)
    if (rho > 0.0) return rho;
  return d.rho.back();
}

}  // namespace

SesameTable read_sesame(const std::string& path, int material_id) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (!fs::exists(st)) fail_file(path, 0, "cannot open file: it does not exist");
  // A directory, FIFO or device (/dev/zero, /dev/stdin) would read forever or not at all.
  if (!fs::is_regular_file(st))
    fail_file(path, 0, "cannot open file: not a regular file (a directory or device)");
  std::ifstream in(path, std::ios::binary);
  if (!in) fail_file(path, 0, "cannot open file (unreadable)");
  return read_sesame(in, path, material_id);
}

SesameTable read_sesame(std::istream& in, const std::string& path, int material_id) {
  Reader r(in, path);
  std::set<int> materials, tables;
  std::vector<double> w;
  std::vector<long> lines;
  bool found301 = false;
  double rho0_201 = 0.0;
  auto data = std::make_shared<SesameData>();
  data->material_id = material_id;

  while (auto h = r.next_header()) {
    if (h->flag == 2) break;
    materials.insert(h->material);
    const bool mine = h->material == material_id;
    if (mine) tables.insert(h->table);
    if (!mine || (h->table != 301 && h->table != 201) || (h->table == 301 && found301)) {
      r.skip_record();
      continue;
    }
    const long header_line = r.line();
    if (h->table == 201) {
      r.read_words(h->words, *h, w, lines);
      if (w.size() >= 3 && w[2] > 0.0) rho0_201 = w[2] * kGcc;
      if (!in_range(rho0_201)) {
        r.set_context(*h);
        std::ostringstream m;
        m << "reference density " << w[2] << " g/cm^3 is out of range (|value| <= " << kMaxMagnitude
          << " in SI)";
        r.fail(lines[2], m.str());
      }
      continue;
    }
    // Table 301: read the whole record, then check its layout.
    r.read_words(h->words, *h, w, lines);
    r.set_context(*h);
    if (w.size() < 2) r.fail(header_line, "word count " + std::to_string(h->words) + " < 2");
    const long nr = as_count(r, w[0], lines[0], "number of densities nr");
    const long nt = as_count(r, w[1], lines[1], "number of temperatures nt");
    const long need = 2 + nr + nt + 2 * nr * nt;
    if (h->words < need) {
      std::ostringstream m;
      m << "word count " << h->words << " is less than the " << need << " words that nr = " << nr
        << ", nt = " << nt << " need (2 + nr + nt + 2 nr nt)";
      r.fail(header_line, m.str());
    }
    const auto unr = static_cast<std::size_t>(nr), unt = static_cast<std::size_t>(nt);
    check_grid(r, w, lines, 2, unr, "density", kGcc);
    check_grid(r, w, lines, 2 + unr, unt, "temperature", 1.0);
    check_surfaces(r, w, lines, unr, unt);
    const std::size_t p0 = 2 + unr + unt, e0 = p0 + unr * unt;
    data->rho.resize(unr);
    data->T.resize(unt);
    data->P.resize(unr * unt);
    data->E.resize(unr * unt);
    for (std::size_t k = 0; k < unr; ++k) data->rho[k] = w[2 + k] * kGcc;
    for (std::size_t k = 0; k < unt; ++k) data->T[k] = w[2 + unr + k];
    for (std::size_t k = 0; k < unr * unt; ++k) {
      data->P[k] = w[p0 + k] * kGPa;
      data->E[k] = w[e0 + k] * kMJkg;
    }
    found301 = true;
    r.clear_context();
  }
  if (materials.count(material_id) == 0)
    r.fail(0, "no material " + std::to_string(material_id) +
                  " (materials in file: " + join(materials) + ")");
  if (!found301)
    r.fail(0, "material " + std::to_string(material_id) +
                  " has no table 301 (its tables: " + join(tables) + ")");

  data->rho_ref = reference_density_of(data, rho0_201);
  const double T_ref = std::clamp(kTref, data->T.front(), data->T.back());
  SesameTable probe{data, path};
  const double c2_ref = sesame_eval_unfloored(*data, data->rho_ref,
                                              probe.energy_from_temperature(data->rho_ref, T_ref))
                            .c2;
  if (!(c2_ref > 0.0) || !(c2_ref <= kSesameC2Max)) {
    std::ostringstream m;
    m << "material " << material_id << ", table 301: no positive sound speed at the reference "
      << "state (rho = " << data->rho_ref << " kg/m^3, T = " << T_ref << " K): c^2 = " << c2_ref
      << " m^2/s^2";
    r.fail(0, m.str());
  }
  data->c2_floor = kC2FloorFraction * c2_ref;
  return {data, path};
}

}  // namespace crater::eos
