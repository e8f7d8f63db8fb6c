// Deck values that are each in range but would exhaust memory or overflow double precision
// downstream (found by reading the reader with the fuzz target in mind, docs/fuzzing.md): each is
// refused up front with a message naming the key and the problem.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "setup/deck.hpp"

namespace {

const std::string kRest = R"([time]
end = 1e-3
[materials.gas]
eos = "ideal_gas"
[objects.gas]
shape = "box"
material = "gas"
x = [0.0, 1.0]
y = [0.0, 1.0]
)";

std::vector<std::string> errors_of(const std::string& deck, std::size_t max_cells) {
  try {
    (void)crater::parse_deck(deck, {}, "deck.toml", max_cells);
  } catch (const crater::DeckError& e) {
    return e.messages;
  }
  return {};
}

std::vector<std::string> errors_of(const std::string& deck) {
  return errors_of(deck, crater::kMaxDeckCells);
}

void expect_one_error(const std::vector<std::string>& msgs, const std::string& fragment) {
  ASSERT_EQ(msgs.size(), 1u) << (msgs.empty() ? "no error" : msgs[0]);
  EXPECT_NE(msgs[0].find(fragment), std::string::npos) << msgs[0];
}

TEST(DeckLimits, TooManyCellsIsRefusedBeforeAllocation) {
  // 10^12 cells: each axis is within its 10^6 limit, the product is not (the state alone would
  // take ~100 TB: the deck must be refused before any array is allocated).
  expect_one_error(errors_of("[mesh]\nx = { lo = 0.0, hi = 1.0, cells = 1000000 }\n"
                             "y = { lo = 0.0, hi = 1.0, cells = 1000000 }\n" +
                             kRest),
                   "deck.toml:1:1: error: mesh: 1000000 x 1000000 = 1000000000000 cells, more "
                   "than the allowed 100000000");
  // The limit is a parameter (the fuzz target lowers it); at the limit the deck passes.
  const std::string small =
      "[mesh]\nx = { lo = 0.0, hi = 1.0, cells = 4 }\n"
      "y = { lo = 0.0, hi = 1.0, cells = 3 }\n" +
      kRest;
  EXPECT_TRUE(errors_of(small, 12).empty());
  expect_one_error(errors_of(small, 11), "mesh: 4 x 3 = 12 cells, more than the allowed 11");
}

TEST(DeckLimits, AxisLengthThatOverflows) {
  // lo and hi are finite, hi - lo is not: the cell count estimate was NaN and passed. An
  // extension to 1.7e308 m has a finite length, but its mirrored ghost cells overflow.
  expect_one_error(errors_of("[mesh]\nx = { lo = -1e308, hi = 1e308, cells = 10 }\n"
                             "y = { lo = 0.0, hi = 1.0, cells = 10 }\n" +
                             kRest),
                   "deck.toml:2:25: error: mesh.x: the axis from lo - extend_lo = -1e+308 to hi + "
                   "extend_hi = 1e+308 m is too long for double precision");
  expect_one_error(errors_of("[mesh]\nx = { lo = 0.0, hi = 1.0, cells = 10 }\n"
                             "y = { lo = 0.0, hi = 1.0, cells = 10, extend_hi = 1.7e308 }\n" +
                             kRest),
                   "mesh.y: the axis from lo - extend_lo = 0 to hi + extend_hi = 1.7e+308 m");
}

TEST(DeckLimits, CellVolumesOutsideDoublePrecision) {
  expect_one_error(errors_of("[mesh]\nx = { lo = 0.0, hi = 1e-200, cells = 10 }\n"
                             "y = { lo = 0.0, hi = 1e-200, cells = 10 }\n" +
                             kRest),
                   "mesh: cell (0, 0) has volume 0 m^3 (coordinates too large or cells too "
                   "small for double precision)");
  expect_one_error(errors_of("[mesh]\nx = { lo = 0.0, hi = 1e200, cells = 10 }\n"
                             "y = { lo = 0.0, hi = 1e200, cells = 10 }\n" +
                             kRest),
                   "mesh: cell (0, 0) has volume inf m^3");
}

TEST(DeckLimits, ObjectEnergyBelowZeroTemperature) {
  const std::string mesh =
      "[mesh]\nx = { lo = 0.0, hi = 1.0, cells = 2 }\n"
      "y = { lo = 0.0, hi = 1.0, cells = 2 }\n";
  expect_one_error(errors_of(mesh + kRest + "sie = -1.0\n"),
                   "deck.toml:13:7: error: objects.gas.sie = -1: gives temperature -0.00139373 K "
                   "for material gas (ideal_gas); allowed: an energy with T >= 0");
  // A Mie-Grueneisen solid below its reference energy is still above 0 K: accepted.
  EXPECT_TRUE(errors_of(mesh + "[time]\nend = 1e-3\n[materials.steel]\neos = \"mie_gruneisen\"\n"
                               "[objects.s]\nshape = \"layer\"\nmaterial = \"steel\"\n"
                               "y = [0.0, 1.0]\nsie = -1e4\n")
                  .empty());
}

TEST(DeckLimits, StrengthTablesNeedFiniteEntries) {
  // TOML has nan and inf literals; every table entry must be finite (and moduli positive).
  const std::string mat =
      "[mesh]\nx = { lo = 0.0, hi = 1.0, cells = 2 }\n"
      "y = { lo = 0.0, hi = 1.0, cells = 2 }\n[time]\nend = 1e-3\n"
      "[materials.g]\neos = \"linear_mie_gruneisen\"\n"
      "[materials.g.strength]\nmodel = \"pressure_dependent\"\n";
  expect_one_error(errors_of(mat + "pressure = [0.0, nan]\nyield_table = [1e8, 2e8]\n"
                                   "shear_pressure = [0.0]\nshear_table = [1e10]\n"),
                   "materials.g.strength.pressure = [ 0.0, nan ]: entry 1 = nan out of range");
  expect_one_error(errors_of(mat + "pressure = [0.0]\nyield_table = [1e8]\n"
                                   "shear_pressure = [0.0]\nshear_table = [inf]\n"),
                   "materials.g.strength.shear_table = [ inf ]: entry 0 = inf out of range, each "
                   "entry allowed in (0, inf)");
  expect_one_error(errors_of(mat + "pressure = [0.0]\nyield_table = [1e8]\n"
                                   "shear_pressure = [0.0, 1e9]\nshear_table = [1e10, -1.0]\n"),
                   "materials.g.strength.shear_table = [ 10000000000.0, -1.0 ]: entry 1 = -1 out "
                   "of range");
}

}  // namespace
