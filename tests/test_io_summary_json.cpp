// summary.json formatting: doubles round-trip exactly, non-finite values stay valid JSON.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "io/summary_json.hpp"

namespace {

// Extracts the number after `"key" : ` in our formatter's output (one key per line).
std::string raw_value(const std::string& json, const std::string& key) {
  const auto k = json.find("\"" + key + "\" : ");
  if (k == std::string::npos) return {};
  const auto start = k + key.size() + 5;
  const auto end = json.find_first_of(",\n}", start);
  return json.substr(start, end - start);
}

}  // namespace

TEST(IoSummaryJson, DoublesRoundTripExactly) {
  // Values whose shortest decimal forms need all 17 digits, plus extremes of the range.
  const double values[] = {0.1,   1.0 / 3.0, 2.0 / 3.0 * 1e-7,        6.02214076e23,
                           1e300, 5e-324,    2.2250738585072014e-308, -123456.78901234567,
                           0.0,   -0.0};
  // Built with append, not "v" + to_string(k): g++ 12 warns falsely (-Wrestrict) on that at -O3.
  const auto key = [](std::size_t k) { return std::string("v").append(std::to_string(k)); };
  toml::table t;
  for (std::size_t k = 0; k < std::size(values); ++k) t.insert(key(k), values[k]);
  const std::string json = crater::io::to_json(t);
  for (std::size_t k = 0; k < std::size(values); ++k) {
    const std::string raw = raw_value(json, key(k));
    ASSERT_FALSE(raw.empty()) << json;
    const double back = std::strtod(raw.c_str(), nullptr);
    EXPECT_EQ(back, values[k]) << raw;  // bit-exact (0.0 == -0.0 is checked by sign below)
    EXPECT_EQ(std::signbit(back), std::signbit(values[k])) << raw;
  }
}

TEST(IoSummaryJson, NonFiniteBecomeStrings) {
  toml::table t{{"nan", std::nan("")},
                {"inf", std::numeric_limits<double>::infinity()},
                {"minf", -std::numeric_limits<double>::infinity()}};
  const std::string json = crater::io::to_json(t);
  EXPECT_EQ(raw_value(json, "nan"), "\"NaN\"");
  EXPECT_EQ(raw_value(json, "inf"), "\"Infinity\"");
  EXPECT_EQ(raw_value(json, "minf"), "\"-Infinity\"");
}

// A strict JSON parser (Python's json with bare NaN/Infinity rejected) accepts the whole file,
// nested tables, arrays, escapes and special values included.
TEST(IoSummaryJson, StrictParserAcceptsFile) {
  if (std::system("/usr/bin/python3 -c 'import json' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3 not available";
  const auto path = std::filesystem::temp_directory_path() /
                    ("crater_summary_" + std::to_string(::getpid()) + ".json");
  toml::table t{{"status", "completed"},
                {"quote", "a\"b\\c\nd\t\x01"},
                {"x", 0.1},
                {"bad", std::nan("")},
                {"big", std::numeric_limits<double>::infinity()},
                {"n", 42}};
  t.insert("diagnostics",
           toml::table{{"list", toml::array{1.5, 2, "s"}}, {"empty", toml::table{}}});
  crater::io::write_json_atomic(path, t);
  const std::string cmd =
      "/usr/bin/python3 -c \"import json,sys\n"
      "def bad(c): raise ValueError(c)\n"
      "d=json.load(open(sys.argv[1]),parse_constant=bad)\n"
      "assert d['x']==0.1 and d['bad']=='NaN' and d['big']=='Infinity' and d['n']==42\n"
      "assert d['quote']=='a\\\"b\\\\\\\\c\\\\nd\\\\t\\\\x01', repr(d['quote'])\n"
      "assert d['diagnostics']['list']==[1.5,2,'s'] and d['diagnostics']['empty']=={}\n\" " +
      path.string();
  EXPECT_EQ(std::system(cmd.c_str()), 0) << crater::io::to_json(t);
  std::filesystem::remove(path);
}
