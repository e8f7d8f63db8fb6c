// SESAME table-301 reader and bilinear (rho, T) interpolation.
//  - tests/data/ideal_gas_301.ses (tools/make_sesame_ideal_gas.py): p = 0.4 rho cv T and
//    e = cv T are bilinear in (rho, T), so the interpolant must match the gas to round-off;
//  - tests/data/mie_gruneisen_301.ses (tools/make_sesame_mie_gruneisen.py): the Mie-Grueneisen
//    steel on 7, 13, 25 densities; the interpolation error must fall ~4x per halving of drho;
//  - every malformed-file case throws std::runtime_error naming the file, line and problem.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "materials/eos/mie_gruneisen.hpp"
#include "materials/eos/sesame_table.hpp"
#include "support/sesame_text.hpp"

namespace crater::eos {
namespace {

const std::string kData = std::string(CRATER_SOURCE_DIR) + "/tests/data/";

TEST(SesameEos, ReadsIdealGasTableInSI) {
  const SesameTable t = read_sesame(kData + "ideal_gas_301.ses", 9001);
  ASSERT_TRUE(t.data);
  const SesameData& d = *t.data;
  ASSERT_EQ(d.rho.size(), 30u);
  ASSERT_EQ(d.T.size(), 30u);
  EXPECT_NEAR(d.rho.front(), 1e-3, 1e-18);  // 1e-6 g/cm^3 -> kg/m^3
  EXPECT_NEAR(d.rho.back(), 10.0, 1e-13);
  EXPECT_NEAR(d.T.front(), 10.0, 1e-13);
  // Node (irho = 29, iT = 29): p = 0.4 * 10 * 717.5 * 1e4 = 2.87e7 Pa, E = 7.175e6 J/kg.
  EXPECT_NEAR(d.P.back(), 2.87e7, 1e-6);
  EXPECT_NEAR(d.E.back(), 7.175e6, 1e-7);
  EXPECT_DOUBLE_EQ(t.reference_density(), 1.2);  // table 201 rho0 = 1.2e-3 g/cm^3
}

TEST(SesameEos, IdealGasInterpolationIsExact) {
  const SesameTable t = read_sesame(kData + "ideal_gas_301.ses", 9001);
  const double cv = 717.5, g = 1.4;
  for (double rho : {1.7e-3, 0.0123, 1.2, 3.3, 9.9}) {
    for (double T : {11.0, 77.7, 293.0, 1234.5, 9876.0}) {
      const double e = cv * T;
      const Point pt = t.eval(rho, e);
      // File values carry 16 significant digits; interpolation adds a few ulps.
      EXPECT_NEAR(pt.p, (g - 1.0) * rho * e, 1e-12 * (g - 1.0) * rho * e) << rho << " " << T;
      EXPECT_NEAR(pt.c2, g * (g - 1.0) * e, 1e-10 * g * (g - 1.0) * e) << rho << " " << T;
      EXPECT_NEAR(t.temperature(rho, e), T, 1e-10 * T);
      EXPECT_NEAR(t.energy_from_temperature(rho, T), e, 1e-10 * e);
    }
  }
}

TEST(SesameEos, ClampsOutsideTheTable) {
  const SesameTable t = read_sesame(kData + "ideal_gas_301.ses", 9001);
  const double cv = 717.5;
  // Energy above the table's top (T = 1e4 K): T clamped to 1e4, p = p(rho, 1e4 K).
  EXPECT_NEAR(t.temperature(1.0, cv * 2e4), 1e4, 1e-8);
  EXPECT_NEAR(t.eval(1.0, cv * 2e4).p, 0.4 * 1.0 * cv * 1e4, 1e-6);
  // Below the bottom (T = 10 K).
  EXPECT_NEAR(t.temperature(1.0, 0.0), 10.0, 1e-12);
  // Density above the top: evaluated at rho = 10; c^2 stays positive (no rho dependence there).
  EXPECT_NEAR(t.eval(50.0, cv * 300.0).p, 0.4 * 10.0 * cv * 300.0, 1e-6);
  EXPECT_GT(t.eval(50.0, cv * 300.0).c2, 0.0);
  EXPECT_GE(t.eval(1e-9, -1.0).c2, t.data->c2_floor);
  EXPECT_FALSE(std::isnan(t.eval(0.0, 1.0).c2));
}

// Max p error, relative to rho0 c0^2 = 164 GPa, of the n-density steel table against the analytic
// model on a set of off-node states (rho in 0.92 .. 1.48 rho0, T in 50 .. 2900 K).
constexpr double kK = 7830.0 * 4578.0 * 4578.0;

double mg_table_error(int n) {
  const SesameTable t = read_sesame(kData + "mie_gruneisen_301.ses", 9000 + n);
  const MieGruneisen m;
  double worst = 0.0;
  for (int i = 0; i < 281; ++i) {
    const double rho = m.rho0 * (0.92 + 0.002 * i + 0.00037);
    for (double T : {50.0, 600.0, 2900.0}) {
      const double e = m.energy_from_temperature(rho, T);
      EXPECT_NEAR(t.temperature(rho, e), T, 1e-9 * T);  // e linear in T: exact
      const double p = m.eval(rho, e).p;
      worst = std::max(worst, std::abs(t.eval(rho, e).p - p) / kK);
    }
  }
  return worst;
}

TEST(SesameEos, MieGruneisenTableConvergesSecondOrder) {
  const double e7 = mg_table_error(7), e13 = mg_table_error(13), e25 = mg_table_error(25);
  // Measured (max |dp| / rho0 c0^2): n = 7: 5.8e-3, n = 13: 1.6e-3, n = 25: 3.8e-4, i.e. ratios
  // 3.6 and 4.3 -- second order in drho (h^2 p''/8; p'' grows with compression, so the coarsest
  // pair falls a little short of 4). n = 25 means ~60 MPa on a 164 GPa scale.
  std::printf("MG table max rel p error: n=7 %.3e  n=13 %.3e  n=25 %.3e\n", e7, e13, e25);
  EXPECT_LT(e25, 5e-4);
  EXPECT_GT(e7 / e13, 3.0);
  EXPECT_LT(e7 / e13, 5.0);
  EXPECT_GT(e13 / e25, 3.0);
  EXPECT_LT(e13 / e25, 5.0);
}

TEST(SesameEos, MieGruneisenTableSoundSpeedAndReference) {
  const SesameTable t = read_sesame(kData + "mie_gruneisen_301.ses", 9025);
  const MieGruneisen m;
  EXPECT_DOUBLE_EQ(t.reference_density(), 7830.0);
  // c^2 of the interpolant vs the model at an off-node state: O(drho) error from the cell
  // slope, drho = 0.025 rho0 -> a few per cent.
  const double rho = 1.2 * m.rho0 + 10.0, e = m.energy_from_temperature(rho, 800.0);
  EXPECT_NEAR(t.eval(rho, e).c2, m.eval(rho, e).c2, 0.05 * m.eval(rho, e).c2);
  // And c^2 equals the isentropic finite difference of the interpolant itself (inside one cell).
  const double h = 1e-6 * rho;
  auto p_s = [&](double dr) {
    const double p0 = t.eval(rho, e).p;
    return t.eval(rho + dr, e + dr * p0 / (rho * rho)).p;
  };
  EXPECT_NEAR(t.eval(rho, e).c2, (p_s(h) - p_s(-h)) / (2.0 * h), 1e-4 * t.eval(rho, e).c2);
}

// ---- malformed files ----

using testing::small301;
std::string fmt_words(const std::vector<double>& w) {
  return testing::sesame_words(w);
}
std::string header(int mat, int table, std::size_t n) {
  return testing::sesame_header(mat, table, n);
}

std::string write_temp(const std::string& name, const std::string& text) {
  const std::string path = ::testing::TempDir() + "crater_eos_" + name + ".ses";
  std::ofstream(path) << text;
  return path;
}

void expect_error(const std::string& path, int mat, const std::vector<std::string>& needles) {
  try {
    (void)read_sesame(path, mat);
    ADD_FAILURE() << "no exception for " << path;
  } catch (const std::runtime_error& err) {
    const std::string msg = err.what();
    for (const auto& n : needles)
      EXPECT_NE(msg.find(n), std::string::npos) << msg << " [" << n << "]";
  }
}

TEST(SesameEosErrors, SmallValidTableReads) {
  const auto w = small301();
  const SesameTable t = read_sesame(write_temp("ok", header(77, 301, w.size()) + fmt_words(w)), 77);
  EXPECT_EQ(t.data->rho.size(), 3u);
  // No table 201: reference density falls back to the smallest density (P > 0 everywhere).
  EXPECT_DOUBLE_EQ(t.reference_density(), 1000.0);
  // Node (rho = 2 g/cc, 600 K): P = 5 GPa.
  EXPECT_NEAR(t.eval(2000.0, 0.5e6).p, 5e9, 1e-3);
}

TEST(SesameEosErrors, MissingFile) {
  expect_error("/nonexistent/dir/none.ses", 1, {"/nonexistent/dir/none.ses", "cannot open"});
}

TEST(SesameEosErrors, NoSuchMaterial) {
  const auto w = small301();
  const auto path = write_temp("nomat", header(77, 301, w.size()) + fmt_words(w));
  expect_error(path, 1234, {path, "no material 1234", "materials in file: 77"});
}

TEST(SesameEosErrors, NoTable301) {
  const auto path = write_temp("no301", header(77, 201, 5) + fmt_words({1, 2, 3, 4, 5}));
  expect_error(path, 77, {"material 77 has no table 301", "its tables: 201"});
}

TEST(SesameEosErrors, TruncatedData) {
  auto w = small301();
  const std::string body = fmt_words(w);
  const auto cut = body.substr(0, body.find('\n') + 1);  // only the first line of 19 words
  const auto path = write_temp("trunc", header(77, 301, w.size()) + cut);
  expect_error(path, 77, {path, "line 2", "end of file after 5 of 19 words", "truncated"});
  // A record cut short by the next header.
  const auto path2 =
      write_temp("trunc2", header(77, 301, w.size()) + cut + header(78, 301, w.size()) + body);
  expect_error(path2, 77, {"line 3", "record header found after 5 of 19", "truncated"});
}

TEST(SesameEosErrors, WordCountTooSmallForGrid) {
  auto w = small301();
  w.resize(15);
  const auto path = write_temp("short", header(77, 301, w.size()) + fmt_words(w));
  expect_error(path, 77, {"line 1", "word count 15 is less than the 19 words"});
}

TEST(SesameEosErrors, NonNumericToken) {
  const auto w = small301();
  std::string body = fmt_words(w);
  const auto second = body.find('\n') + 1;
  body.replace(second + 22 * 2, 22, "          1.0x0000E+00");
  const auto path = write_temp("nan", header(77, 301, w.size()) + body);
  expect_error(path, 77, {path, "line 3", "non-numeric token '1.0x0000E+00'"});
}

TEST(SesameEosErrors, NonMonotonicGrids) {
  auto w = small301();
  w[3] = 0.5;  // densities 1, 0.5, 3
  expect_error(write_temp("rho", header(77, 301, w.size()) + fmt_words(w)), 77,
               {"line 2", "density grid not strictly increasing at index 1"});
  w = small301();
  w[6] = 200;  // temperatures 200, 200
  expect_error(write_temp("temp", header(77, 301, w.size()) + fmt_words(w)), 77,
               {"line 3", "temperature grid not strictly increasing at index 1"});
}

TEST(SesameEosErrors, NegativeDensity) {
  auto w = small301();
  w[2] = -1;
  expect_error(write_temp("neg", header(77, 301, w.size()) + fmt_words(w)), 77,
               {"line 2", "negative density -1"});
}

TEST(SesameEosErrors, BadHeaderAndCounts) {
  expect_error(write_temp("hdr", "this is not a sesame file\n"), 1,
               {"line 1", "expected a record header"});
  auto w = small301();
  w[0] = 2.5;
  expect_error(write_temp("nr", header(77, 301, w.size()) + fmt_words(w)), 77,
               {"line 2", "number of densities nr = 2.5 must be an integer >= 2"});
}

TEST(SesameEosErrors, SkipsOtherRecordsAndReadsFortranExponents) {
  // A text record, another material, then ours with D exponents and a 3-digit exponent.
  std::string body = fmt_words(small301());
  body.replace(body.find("E+00"), 4, "D+00");  // first word "3.0...D+00"
  const std::string text = " 0    77   101    20   r\nsome comment text 01\n";
  const std::string other = header(5, 301, 19) + fmt_words(small301());
  const SesameTable t = read_sesame(
      write_temp("mixed", text + other + " 1    77   301    19   r\n" + body + " 2\n"), 77);
  EXPECT_EQ(t.data->rho.size(), 3u);
  EXPECT_DOUBLE_EQ(t.data->rho[2], 3000.0);
}

TEST(SesameEosErrors, MessagesNameTheMaterialAndEntry) {
  auto w = small301();
  w[3] = 0.5;
  expect_error(write_temp("ctx", header(77, 301, w.size()) + fmt_words(w)), 77,
               {"material 77, table 301: density grid not strictly increasing at index 1"});
  std::string body = fmt_words(small301());
  body.replace(body.find('\n') + 1 + 22, 22, "                 abcde");
  expect_error(write_temp("ctx2", header(77, 301, 19) + body), 77,
               {"line 3", "non-numeric token 'abcde' (word 7 of 19 of table 301, material 77)"});
}

TEST(SesameEosErrors, EnergyDecreasingWithTemperature) {
  auto w = small301();
  w[17] = 0.05;  // E(rho = 2 g/cc): 0.2 MJ/kg at 200 K, then 0.05 at 600 K
  expect_error(write_temp("edec", header(77, 301, w.size()) + fmt_words(w)), 77,
               {"line 5",
                "material 77, table 301: energy decreases with temperature at density "
                "index 1 (2 g/cm^3): 0.2 MJ/kg at T = 200 K, then 0.05 MJ/kg at T = 600"});
}

TEST(SesameEosErrors, ValuesBeyondDoubleRangeInSI) {
  auto w = small301();
  w[8] = 1e300;  // 1e300 GPa = 1e309 Pa overflows
  expect_error(
      write_temp("big", header(77, 301, w.size()) + fmt_words(w)), 77,
      {"line 3", "pressure 1e+300 GPa at density index 1, temperature index 0 is out of range"});
  w = small301();
  w[4] = 1e307;  // 1e307 g/cc = 1e310 kg/m^3
  expect_error(
      write_temp("bigrho", header(77, 301, w.size()) + fmt_words(w)), 77,
      {"line 2", "density 1e+307 (grid index 2) is out of range (|value| <= 1e+300 in SI)"});
}

TEST(SesameEosErrors, NoPositiveSoundSpeedAtTheReferenceState) {
  auto w = small301();
  for (int k = 7; k < 13; ++k) w[k] = 1.0;  // P = 1 GPa everywhere: dP/drho = dP/de = 0
  expect_error(write_temp("c2", header(77, 301, w.size()) + fmt_words(w)), 77,
               {"material 77, table 301: no positive sound speed at the reference state",
                "rho = 1000 kg/m^3, T = 293 K", "c^2 = 0"});
}

TEST(SesameEosErrors, NotARegularFileAndOutOfRangeIds) {
  expect_error(::testing::TempDir(), 1, {"not a regular file"});
  expect_error("/dev/null", 1, {"/dev/null", "not a regular file"});
  // A material id beyond int range is no header (it must not wrap around to a valid id).
  const auto path = write_temp("bigid", " 0 4294967373   301    19\n" + fmt_words(small301()));
  expect_error(path, 77, {"line 1", "expected a record header"});
}

TEST(SesameEosErrors, ReadsFromAStream) {
  std::istringstream in(header(77, 301, 19) + fmt_words(small301()));
  const SesameTable t = read_sesame(in, "in-memory", 77);
  EXPECT_EQ(t.path, "in-memory");
  EXPECT_EQ(t.data->T.size(), 2u);
  std::istringstream bad(header(77, 301, 19) + "1.0\n");
  EXPECT_THROW((void)read_sesame(bad, "in-memory", 77), std::runtime_error);
}

// Found by fuzz/fuzz_sesame.cpp: a table the reader accepts (a pressure of -1.2e201 GPa, within
// range) whose interpolant's c^2 overflowed to inf at some states. eval now caps c^2 at c_light^2
// and floors NaN, so every state of an accepted table evaluates finite.
TEST(SesameEos, FuzzFoundOverflowEvaluatesFinite) {
  const SesameTable t = read_sesame(kData + "fuzz_sesame_c2_overflow.ses", 9005);
  const SesameData& d = *t.data;
  int capped = 0;
  for (double rho : {d.rho.front(), t.reference_density(), 0.5 * (d.rho[0] + d.rho[1]),
                     d.rho.back(), 2.0 * d.rho.back(), 1e-30})
    for (double T : {d.T.front(), 293.0, 0.5 * (d.T[1] + d.T[2]), d.T.back(), 1e6}) {
      const double e = t.energy_from_temperature(rho, T);
      const Point pt = t.eval(rho, e);
      EXPECT_TRUE(std::isfinite(e) && std::isfinite(pt.p)) << rho << " " << T;
      EXPECT_GE(pt.c2, d.c2_floor) << rho << " " << T;
      EXPECT_LE(pt.c2, kSesameC2Max) << rho << " " << T;
      capped += pt.c2 == kSesameC2Max ? 1 : 0;
    }
  EXPECT_GT(capped, 0);  // the overflow is real: some states hit the ceiling
}

}  // namespace
}  // namespace crater::eos
