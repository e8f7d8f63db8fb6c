// CLI smoke tests: run the built crater binary on decks in a temporary directory.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

namespace fs = std::filesystem;

namespace {

struct Result {
  int code;
  std::string out, err;
};

class CliSmoke : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("crater_cli_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  fs::path write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
    return dir_ / name;
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  // Runs `crater ARGS` in the temp dir, capturing stdout, stderr and the exit status.
  Result crater(const std::string& args) {
    const std::string cmd = "cd '" + dir_.string() + "' && '" + std::string(CRATER_BINARY) + "' " +
                            args + " >stdout.txt 2>stderr.txt";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout.txt"),
            slurp(dir_ / "stderr.txt")};
  }
  fs::path dir_;
};

// A pure single-material gas at rest: a few cheap steps whatever the solver's state.
const char* kDeck = R"([problem]
name = "smoke"
[mesh]
x = { lo = 0.0, hi = 1.0, cells = 8 }
y = { lo = 0.0, hi = 1.0, cells = 8 }
[time]
end = 1e-3
[materials.gas]
eos = "ideal_gas"
[objects.gas]
shape = "box"
material = "gas"
x = [0.0, 1.0]
y = [0.0, 1.0]
pressure = 1.0
)";

TEST_F(CliSmoke, CheckAcceptsAValidDeck) {
  write("ok.toml", kDeck);
  const auto r = crater("check ok.toml");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("ok"), std::string::npos);
  EXPECT_NE(r.out.find("8 x 8"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("gas (ideal_gas)"), std::string::npos) << r.out;
}

TEST_F(CliSmoke, CheckReportsAllErrorsAndExits2) {
  std::string deck = kDeck;
  deck += "colour = \"red\"\n";
  deck.replace(deck.find("end = 1e-3"), 10, "end = -1.0");
  write("bad.toml", deck);
  const auto r = crater("check bad.toml");
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.err.find("bad.toml:7:7: error: time.end = -1.0"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("objects.gas.colour = \"red\": unknown key"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("2 errors"), std::string::npos) << r.err;
  // --set fixes the range error; the unknown key remains: one error.
  const auto fixed = crater("check bad.toml --set time.end=1e-3");
  EXPECT_EQ(fixed.code, 2);
  EXPECT_NE(fixed.err.find("1 error"), std::string::npos) << fixed.err;
  // --set before DECK takes exactly one value and leaves DECK as the positional.
  write("ok.toml", kDeck);
  const auto ok = crater("check --set time.end=2e-3 --set problem.name=renamed ok.toml");
  EXPECT_EQ(ok.code, 0) << ok.err;
  EXPECT_NE(ok.out.find("Problem 'renamed'"), std::string::npos) << ok.out;
}

TEST_F(CliSmoke, RunWritesSummary) {
  write("smoke.toml", kDeck);
  const auto r = crater("run smoke.toml -o result --threads 1");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "result" / "summary.json")) << r.err;
  const std::string summary = slurp(dir_ / "result" / "summary.json");
  EXPECT_NE(summary.find("\"completed\""), std::string::npos) << summary;
  // Default output directory out/<problem name>.
  const auto d = crater("run smoke.toml --max-steps 2");
  EXPECT_EQ(d.code, 0) << d.err;
  EXPECT_TRUE(fs::exists(dir_ / "out" / "smoke" / "summary.json"));
  // Bad input: exit 2, nothing run.
  EXPECT_EQ(crater("run smoke.toml --set mesh.x.cells=0 -o bad").code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "bad" / "summary.json"));
  EXPECT_EQ(crater("run missing.toml").code, 2);
}

TEST_F(CliSmoke, VersionHelpAndBadArguments) {
  const auto v = crater("--version");
  EXPECT_EQ(v.code, 0);
  EXPECT_NE(v.out.find("crater " CRATER_VERSION), std::string::npos) << v.out;
  const auto h = crater("--help");
  EXPECT_EQ(h.code, 0);
  for (const char* cmd : {"run", "check", "bench"})
    EXPECT_NE(h.out.find(cmd), std::string::npos) << h.out;
  EXPECT_EQ(crater("").code, 2);  // a subcommand is required
  EXPECT_EQ(crater("run").code, 2);
  EXPECT_EQ(crater("frobnicate").code, 2);
  EXPECT_EQ(crater("bench --steps 0").code, 2);
}

TEST_F(CliSmoke, BenchJson) {
  const auto r = crater("bench --json --steps 1 --threads 1 --only ideal_gas_512");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"name\": \"ideal_gas_512\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"cells\": 262144"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"threads\": 1"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"ns_per_cell_update\""), std::string::npos) << r.out;
}

// The study's bench case is the example deck at 50 um: the same mesh (its cell count from
// `crater check` on the deck), and it runs through its warm-up into the timed steps.
TEST_F(CliSmoke, BenchStudyImpactMatchesTheDeck) {
  const std::string deck = std::string(CRATER_SOURCE_DIR) + "/examples/steel_on_edm3.toml";
  const auto c = crater("check '" + deck + "' --set mesh.cell_size=50e-6");
  ASSERT_EQ(c.code, 0) << c.err;
  const auto eq = c.out.find(" = ");
  const auto end = c.out.find(" cells", eq);
  ASSERT_NE(end, std::string::npos) << c.out;
  const std::string cells = c.out.substr(eq + 3, end - eq - 3);
  const auto r = crater("bench --json --steps 1 --threads 1 --only impact_steel_graphite");
  EXPECT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.out.find("\"name\": \"impact_steel_graphite\""), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("\"cells\": " + cells + ","), std::string::npos) << cells << "\n" << r.out;
}

}  // namespace
