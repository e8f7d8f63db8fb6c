// A corrupted SESAME file named by a deck: `crater check` exits 2 with one message that names the
// key materials.NAME.file, the file, the line and the problem (issue #6, material tables); the
// deck reader reports it like every other deck error. Also the reference-state sound speed check
// that every EOS must pass.
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "setup/deck.hpp"
#include "support/sesame_text.hpp"

namespace fs = std::filesystem;
using crater::testing::sesame_301;
using crater::testing::sesame_header;
using crater::testing::sesame_words;
using crater::testing::small301;

namespace {

const std::string kDeck = R"([mesh]
x = { lo = 0.0, hi = 1.0, cells = 4 }
y = { lo = 0.0, hi = 1.0, cells = 4 }
[time]
end = 1e-6
[materials.rock]
eos = "sesame"
file = "table.ses"
material_id = 77
[objects.all]
shape = "box"
material = "rock"
x = [0.0, 1.0]
y = [0.0, 1.0]
)";

class DeckSesameErrors : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("crater_deck_sesame_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ofstream(dir_ / "deck.toml") << kDeck;
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write_table(const std::string& text) { std::ofstream(dir_ / "table.ses") << text; }

  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }

  // `crater check deck.toml` in the temp dir: exit status and stderr.
  std::pair<int, std::string> check(const std::string& extra = "") {
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(CRATER_BINARY) +
                            "' check deck.toml " + extra + " >stdout.txt 2>stderr.txt";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stderr.txt")};
  }

  // Exit status 2 and one error naming the key, the file and each fragment.
  void expect_refused(const std::vector<std::string>& fragments, const std::string& extra = "") {
    const auto [code, err] = check(extra);
    EXPECT_EQ(code, 2) << err;
    EXPECT_NE(err.find("deck.toml:8:8: error: materials.rock.file = \"table.ses\""),
              std::string::npos)
        << err;
    EXPECT_NE(err.find("1 error"), std::string::npos) << err;
    for (const auto& f : fragments) EXPECT_NE(err.find(f), std::string::npos) << err << "[" << f;
  }

  fs::path dir_;
};

TEST_F(DeckSesameErrors, ValidTableIsAccepted) {
  write_table(sesame_301(77, small301()));
  const auto [code, err] = check();
  EXPECT_EQ(code, 0) << err;
}

TEST_F(DeckSesameErrors, MissingFileAndDirectory) {
  expect_refused({"table.ses", "cannot open file: it does not exist"});
  fs::create_directories(dir_ / "table.ses");
  expect_refused({"not a regular file"});
}

TEST_F(DeckSesameErrors, TruncatedFile) {
  const std::string full = sesame_301(77, small301());
  write_table(full.substr(0, full.size() / 2));
  expect_refused({"table.ses', line 3", "line has 4 numbers, expected 5",
                  "of 19 words of table 301, material 77): truncated data"});
  // Cut at a line end: the file ends before the record does.
  write_table(full.substr(0, full.find('\n', full.size() / 2) + 1));
  expect_refused({"table.ses', line 3",
                  "end of file after 10 of 19 words of table 301 "
                  "(material 77): truncated data"});
}

TEST_F(DeckSesameErrors, NonNumericToken) {
  std::string text = sesame_301(77, small301());
  text.replace(text.find("E+00"), 4, "E+0x");
  write_table(text);
  expect_refused({"line 2", "non-numeric token '3.000000000000000E+0x'", "material 77"});
}

TEST_F(DeckSesameErrors, NonMonotonicGrid) {
  auto w = small301();
  w[4] = 1.5;  // densities 1, 2, 1.5 g/cc
  write_table(sesame_301(77, w));
  expect_refused({"line 2",
                  "material 77, table 301: density grid not strictly increasing at "
                  "index 2 (2 then 1.5)"});
}

TEST_F(DeckSesameErrors, MissingMaterialId) {
  write_table(sesame_301(78, small301()));
  expect_refused({"no material 77 (materials in file: 78)"});
  // --set can point the deck at the material that is there.
  const auto [code, err] = check("--set materials.rock.material_id=78");
  EXPECT_EQ(code, 0) << err;
}

TEST_F(DeckSesameErrors, WrongWordCount) {
  auto w = small301();
  w.resize(17);  // the header says 17 words; 3 x 2 needs 19
  write_table(sesame_header(77, 301, w.size()) + sesame_words(w));
  expect_refused({"line 1", "material 77, table 301: word count 17 is less than the 19 words"});
  // A count larger than the data runs off the end of the file.
  write_table(sesame_header(77, 301, 25) + sesame_words(small301()));
  expect_refused({"line 5",
                  "line has 4 numbers, expected 5 (after 19 of 25 words of table 301, "
                  "material 77): truncated data"});
}

// ---- the reference-state sound speed of analytic EOS parameters ----

std::vector<std::string> deck_errors(const std::string& material) {
  const std::string deck = R"([mesh]
x = { lo = 0.0, hi = 1.0, cells = 2 }
y = { lo = 0.0, hi = 1.0, cells = 2 }
[time]
end = 1e-6
)" + material + R"(
[objects.all]
shape = "box"
material = "m"
x = [0.0, 1.0]
y = [0.0, 1.0]
)";
  try {
    (void)crater::parse_deck(deck, {}, "deck.toml");
  } catch (const crater::DeckError& e) {
    return e.messages;
  }
  return {};
}

TEST(DeckEosReferenceState, TillotsonWithoutBulkModulusIsRefused) {
  // c^2 at (rho0, e = 0) is A / rho0: A = 0 leaves no sound speed.
  const auto msgs = deck_errors("[materials.m]\neos = \"tillotson\"\nA = 0.0\n");
  ASSERT_EQ(msgs.size(), 1u);
  EXPECT_NE(msgs[0].find("materials.m.A = 0.0: out of range, allowed (0, inf)"), std::string::npos)
      << msgs[0];
}

TEST(DeckEosReferenceState, OverflowingParametersAreRefused) {
  // Each value is in range, but c0^2 overflows: p and c^2 are not finite at the reference state.
  const auto msgs = deck_errors("[materials.m]\neos = \"mie_gruneisen\"\nc0 = 1e200\n");
  ASSERT_EQ(msgs.size(), 1u);
  EXPECT_NE(msgs[0].find("materials.m: the mie_gruneisen parameters give"), std::string::npos)
      << msgs[0];
  EXPECT_NE(msgs[0].find("at the reference state (rho = 7830 kg/m^3, T = 293 K"), std::string::npos)
      << msgs[0];
  EXPECT_NE(msgs[0].find("c^2 must be positive and finite"), std::string::npos) << msgs[0];
  // The defaults pass.
  EXPECT_TRUE(deck_errors("[materials.m]\neos = \"mie_gruneisen\"\n").empty());
  EXPECT_TRUE(deck_errors("[materials.m]\neos = \"tillotson\"\n").empty());
}

}  // namespace
