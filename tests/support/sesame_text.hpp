#pragma once
// Small SESAME ASCII files written in the tests (the layout of materials/eos/sesame_reader.cpp):
// a record header line, then the words five to a line in E22.15.
#include <cstdio>
#include <string>
#include <vector>

namespace crater::testing {

inline std::string sesame_words(const std::vector<double>& w) {
  std::string out;
  char buf[32];
  for (std::size_t k = 0; k < w.size(); ++k) {
    std::snprintf(buf, sizeof buf, "%22.15E", w[k]);
    out += buf;
    if (k % 5 == 4 || k + 1 == w.size()) out += "\n";
  }
  return out;
}

inline std::string sesame_header(int mat, int table, std::size_t n) {
  char buf[80];
  std::snprintf(buf, sizeof buf, " 0%6d%6d%6zu   r  250101\n", mat, table, n);
  return buf;
}

// A valid 3 x 2 table 301 (rho 1, 2, 3 g/cc; T 200, 600 K; P 1 .. 6 GPa, E 0.1 .. 0.6 MJ/kg,
// both increasing with T) whose reference state (1 g/cc, 293 K) lies inside the T range, so
// c^2 there is positive.
inline std::vector<double> small301() {
  return {3, 2, 1, 2, 3, 200, 600, 1, 2, 3, 4, 5, 6, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6};
}

// Header + body of one table-301 record.
inline std::string sesame_301(int mat, const std::vector<double>& w) {
  return sesame_header(mat, 301, w.size()) + sesame_words(w);
}

}  // namespace crater::testing
