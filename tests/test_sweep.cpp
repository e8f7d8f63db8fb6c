// crater sweep: --param parsing (lists, inclusive ranges with round-off), the product and run
// names, summary.json reading and results.csv, the recorded definition, stopping a leftover run,
// and the command itself on small decks (product, bad input, a failing run, resume after SIGKILL,
// SIGINT).
#include <fcntl.h>
#include <gtest/gtest.h>
#include <sys/wait.h>
#include <toml++/toml.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/sweep_definition.hpp"
#include "app/sweep_params.hpp"
#include "app/sweep_processes.hpp"
#include "app/sweep_results.hpp"

namespace fs = std::filesystem;
using namespace crater::app;

namespace {

std::vector<std::string> values_of(const std::string& arg) {
  return parse_sweep_param(arg).values;
}

// --- parameters ---------------------------------------------------------------------------

TEST(SweepParams, ListKeepsValuesAsWritten) {
  const SweepParam p = parse_sweep_param(" objects.projectile.speed = 2685, 3e3 ,1000.0 ");
  EXPECT_EQ(p.key, "objects.projectile.speed");
  EXPECT_EQ(p.values, (std::vector<std::string>{"2685", "3e3", "1000.0"}));
  // Bare strings (material names) stay strings; a single value is a one-run list.
  EXPECT_EQ(values_of("objects.projectile.material=steel_52100_epp,graphite_dense"),
            (std::vector<std::string>{"steel_52100_epp", "graphite_dense"}));
  EXPECT_EQ(values_of("time.end=1e-5"), (std::vector<std::string>{"1e-5"}));
}

TEST(SweepParams, ListDoesNotSplitInsideArraysTablesOrQuotes) {
  EXPECT_EQ(values_of("objects.ball.velocity=[0.0, -1000.0],[0.0,-2000.0]"),
            (std::vector<std::string>{"[0.0, -1000.0]", "[0.0,-2000.0]"}));
  EXPECT_EQ(
      values_of("mesh.x={ lo = 0.0, hi = 1.0, cells = 10 },{ lo = 0.0, hi = 2.0, cells = 20 }")
          .size(),
      2u);
  EXPECT_EQ(values_of(R"(problem.name="a,b","c\",d")"),
            (std::vector<std::string>{R"("a,b")", R"("c\",d")"}));
  // A quoted value with colons is a string, not a range.
  EXPECT_EQ(values_of(R"(k="1:2:3")"), (std::vector<std::string>{R"("1:2:3")"}));
}

TEST(SweepParams, IntegerRangeIsInclusive) {
  EXPECT_EQ(values_of("objects.projectile.speed=1000:3000:500"),
            (std::vector<std::string>{"1000", "1500", "2000", "2500", "3000"}));
  EXPECT_EQ(values_of("mesh.x.cells=3:1:-1"), (std::vector<std::string>{"3", "2", "1"}));
  EXPECT_EQ(values_of("mesh.x.cells=10:25:10"), (std::vector<std::string>{"10", "20"}));
  EXPECT_EQ(values_of("mesh.x.cells=5:5:1"), (std::vector<std::string>{"5"}));
  EXPECT_EQ(values_of("k=-2:+2:2"), (std::vector<std::string>{"-2", "0", "2"}));
}

TEST(SweepParams, FloatRangeIncludesStopDespiteRoundOff) {
  // (1 - 0) / 0.1 = 9.999999999999998 in doubles: stop is still the 11th value.
  const auto v = values_of("time.cfl=0:1:0.1");
  ASSERT_EQ(v.size(), 11u);
  EXPECT_EQ(v.front(), "0.0");
  EXPECT_EQ(v[3], "0.3");  // not 0.30000000000000004 (= 3 * 0.1)
  EXPECT_EQ(v.back(), "1.0");
  for (std::size_t i = 0; i < v.size(); ++i)
    EXPECT_NEAR(std::stod(v[i]), 0.1 * static_cast<double>(i), 1e-15) << v[i];
  // (0.3 - 0) / 0.1 = 2.9999999999999996: 0.3 included.
  EXPECT_EQ(values_of("k=0:0.3:0.1"), (std::vector<std::string>{"0.0", "0.1", "0.2", "0.3"}));
  // A stop that is not on the grid is not reached.
  EXPECT_EQ(values_of("k=0:0.25:0.1"), (std::vector<std::string>{"0.0", "0.1", "0.2"}));
  // Through zero: -0.3 + 3 * 0.1 = 5.6e-17 is written as 0.
  const auto z = values_of("k=-0.3:0.3:0.1");
  ASSERT_EQ(z.size(), 7u);
  EXPECT_EQ(z[3], "0.0");
  EXPECT_EQ(z.back(), "0.3");
  // Integral floats stay TOML floats; descending ranges work.
  EXPECT_EQ(values_of("k=1.0:2:0.5"), (std::vector<std::string>{"1.0", "1.5", "2.0"}));
  EXPECT_EQ(values_of("k=2e3:1e3:-500"), (std::vector<std::string>{"2000.0", "1500.0", "1000.0"}));
  // Just past the tolerance (1e-9 of a step) the stop is excluded.
  EXPECT_EQ(values_of("k=0:2.000001:1.0"), (std::vector<std::string>{"0.0", "1.0", "2.0"}));
  EXPECT_EQ(values_of("k=0:1.9999999999:1.0").back(), "1.9999999999");  // within 1e-9 of a step
  EXPECT_EQ(values_of("k=0:1.99999:1.0"), (std::vector<std::string>{"0.0", "1.0"}));
}

TEST(SweepParams, RejectsBadInputNamingTheArgument) {
  for (const char* bad : {"no_equals_sign", "=1,2", "k=", "k=1,,2", "k=1,", "bad key=1", "a..b=1",
                          "k=1:2", "k=1:2:3:4", "k=0:1:0", "k=0:1:0.0", "k=1:0:0.5", "k=0:x:1",
                          "k=0:inf:1", "k=0:1e9:1", "k=1:0:1"}) {
    try {
      (void)parse_sweep_param(bad);
      ADD_FAILURE() << "accepted: " << bad;
    } catch (const SweepParamError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find(bad), std::string::npos) << msg;
    }
  }
}

TEST(SweepParams, ProductOrderAndRunNames) {
  const std::vector<SweepParam> ps = {parse_sweep_param("objects.projectile.speed=1000,2000,3000"),
                                      parse_sweep_param("objects.projectile.material=a/b c,d")};
  ASSERT_EQ(sweep_size(ps), 6u);
  // The last parameter varies fastest.
  EXPECT_EQ(sweep_values(ps, 0), (std::vector<std::string>{"1000", "a/b c"}));
  EXPECT_EQ(sweep_values(ps, 1), (std::vector<std::string>{"1000", "d"}));
  EXPECT_EQ(sweep_values(ps, 5), (std::vector<std::string>{"3000", "d"}));
  EXPECT_EQ(sweep_run_name(ps, sweep_values(ps, 0), 0, 6), "run_0000_speed=1000_material=a_b_c");
  EXPECT_EQ(sweep_run_name(ps, sweep_values(ps, 3), 3, 6), "run_0003_speed=2000_material=d");
  // Wider indices when needed; long values are cut.
  EXPECT_EQ(sweep_run_name(ps, sweep_values(ps, 5), 5, 20000).substr(0, 10), "run_00005_");
  const std::vector<SweepParam> longp = {parse_sweep_param("k=" + std::string(300, 'x'))};
  EXPECT_LE(sweep_run_name(longp, longp[0].values, 0, 1).size(), 130u);
  // More than kMaxSweepRuns runs are refused.
  const std::vector<SweepParam> big = {parse_sweep_param("a=1:1000:1"),
                                       parse_sweep_param("b=1:1000:1")};
  EXPECT_THROW((void)sweep_size(big), SweepParamError);
}

// --- results ------------------------------------------------------------------------------

TEST(SweepResults, SummaryScalarsAndColumnOrder) {
  const auto s = parse_run_summary(R"({
    "status": "failed", "reason": "negative density, at \"x\"",
    "zeta": 1, "steps": 42, "wall_s": 0.25, "t_end": 1e-05, "projectile_failed": true,
    "ppd_m": 0.0012, "problem": "ball", "totals_final": {"mass": 1.0}, "list": [1, 2],
    "nothing": null})");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->status, "failed");
  EXPECT_EQ(s->reason, "negative density, at \"x\"");
  EXPECT_EQ(s->scalars.size(), 7u);  // no status, reason, table, array or null
  EXPECT_EQ(s->scalars.at("steps"), "42");
  EXPECT_EQ(s->scalars.at("t_end"), "1e-05");
  EXPECT_EQ(s->scalars.at("projectile_failed"), "true");
  EXPECT_EQ(s->scalars.at("problem"), "ball");
  EXPECT_EQ(std::stod(s->scalars.at("wall_s")), 0.25);

  RunRecord a{"run_0000_speed=1", {"1"}, s->status, s->reason, s->scalars};
  RunRecord b{"run_0001_speed=2", {"2"}, "completed", "", {{"alpha", "3"}, {"steps", "7"}}};
  RunRecord c{"run_0002_speed=3", {"3"}, "not_run", "", {}};
  const std::vector<RunRecord> recs = {a, b, c};
  // Known keys in their fixed order, then the others sorted by name.
  EXPECT_EQ(summary_columns(recs),
            (std::vector<std::string>{"ppd_m", "projectile_failed", "steps", "t_end", "wall_s",
                                      "alpha", "problem", "zeta"}));
  const std::string csv = results_csv({"objects.ball.speed"}, recs);
  std::istringstream lines(csv);
  std::string header, r0, r1, r2;
  std::getline(lines, header);
  std::getline(lines, r0);
  std::getline(lines, r1);
  std::getline(lines, r2);
  EXPECT_EQ(header,
            "run,objects.ball.speed,status,reason,ppd_m,projectile_failed,steps,t_end,wall_s,"
            "alpha,problem,zeta");
  EXPECT_EQ(r0, R"(run_0000_speed=1,1,failed,"negative density, at ""x""",0.0012,true,42,1e-05,)"
                "0.25,,ball,1");
  EXPECT_EQ(r1, "run_0001_speed=2,2,completed,,,,7,,,3,,");
  EXPECT_EQ(r2, "run_0002_speed=3,3,not_run,,,,,,,,,");
}

TEST(SweepResults, ReadsOnlyJsonObjects) {
  EXPECT_FALSE(parse_run_summary("{\"status\": \"completed\""));  // truncated
  EXPECT_FALSE(parse_run_summary("[1, 2]"));
  EXPECT_FALSE(parse_run_summary(""));
  EXPECT_FALSE(read_run_summary("/nonexistent_crater_dir/summary.json"));
  const auto s = parse_run_summary("{\"steps\": 3}");
  ASSERT_TRUE(s);
  EXPECT_TRUE(s->status.empty());  // no status: an unfinished run
  EXPECT_EQ(csv_field("plain"), "plain");
  EXPECT_EQ(csv_field("a\nb"), "\"a\nb\"");
}

// --- definition ---------------------------------------------------------------------------

TEST(SweepDefinition, SameDefinitionResumesAndChangesAreNamed) {
  SweepDefinition d;
  d.deck = "/decks/ball.toml";
  d.deck_hash = deck_fingerprint("[problem]\n");
  d.sets = {"time.end=1e-5"};
  d.params = {parse_sweep_param("objects.ball.speed=1000:2000:500")};
  d.command = "crater sweep ball.toml --param objects.ball.speed=1000:2000:500 -o s";
  const std::string text = definition_toml(d);
  EXPECT_EQ(definition_difference(d, text, "sweep.toml"), "");
  SweepDefinition same_values = d;  // the same values written as a list: the same sweep
  same_values.params = {parse_sweep_param("objects.ball.speed=1000,1500,2000")};
  same_values.command = "other";
  EXPECT_EQ(definition_difference(same_values, text, "sweep.toml"), "");

  SweepDefinition v = d;
  v.params = {parse_sweep_param("objects.ball.speed=1000:2500:500")};
  EXPECT_NE(definition_difference(v, text, "sweep.toml").find("2500"), std::string::npos);
  SweepDefinition e = d;
  e.deck_hash = deck_fingerprint("[problem]\nname = \"x\"\n");
  EXPECT_NE(definition_difference(e, text, "sweep.toml").find("edited"), std::string::npos);
  SweepDefinition s = d;
  s.sets = {};
  EXPECT_NE(definition_difference(s, text, "sweep.toml").find("--set"), std::string::npos);
  SweepDefinition k = d;
  k.deck = "/decks/other.toml";
  EXPECT_NE(definition_difference(k, text, "sweep.toml").find("other.toml"), std::string::npos);
  EXPECT_NE(definition_difference(d, "not toml [", "sweep.toml"), "");
  EXPECT_NE(deck_fingerprint("a"), deck_fingerprint("b"));
  EXPECT_EQ(shell_command({"crater", "sweep", "k=[1, 2]", "it's"}),
            R"(crater sweep 'k=[1, 2]' 'it'\''s')");
}

// --- a process left over from a killed sweep ----------------------------------------------

pid_t spawn_sleeper(const std::string& marker) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Its own process group (the test kills it whole, sleep included) and no share in the
    // test's output pipes. "sleep; true" keeps sh alive (no exec of the last command): its argv
    // keeps `marker`.
    ::setpgid(0, 0);
    const int null_fd = ::open("/dev/null", O_RDWR);
    for (int fd = 0; fd <= 2; ++fd) ::dup2(null_fd, fd);
    ::execl("/bin/sh", "sh", "-c", "sleep 30; true", marker.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

TEST(SweepProcesses, StopsALeftoverRunButNotOtherProcesses) {
  const fs::path dir =
      fs::temp_directory_path() / ("crater_sweep_left_" + std::to_string(getpid()));
  fs::remove_all(dir);
  fs::create_directories(dir);
  const fs::path run_dir = dir / "runs" / "run_0001_x=1";
  const pid_t leftover = spawn_sleeper(run_dir.string());
  const pid_t other = spawn_sleeper((dir / "runs" / "run_0002_x=2").string());
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // let both exec
  write_pid_file(dir / "left.pid", leftover);
  write_pid_file(dir / "other.pid", other);
  // The pid of a process with another command line (reused pid) is left alone.
  EXPECT_TRUE(stop_leftover_run(dir / "other.pid", run_dir));
  EXPECT_EQ(::kill(other, 0), 0);
  EXPECT_TRUE(stop_leftover_run(dir / "left.pid", run_dir));
  int status = 0;
  ASSERT_EQ(::waitpid(leftover, &status, 0), leftover);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL);
  EXPECT_TRUE(stop_leftover_run(dir / "missing.pid", run_dir));  // nothing recorded
  ::kill(-leftover, SIGKILL);                                    // the orphaned sleep
  ::kill(-other, SIGKILL);
  ::waitpid(other, &status, 0);
  fs::remove_all(dir);
}

// --- the command --------------------------------------------------------------------------

struct Result {
  int code;
  std::string out, err;
};

// A 1D two-state gas strip: `cells` cells, the two halves moving apart at `speed`.
std::string strip_deck(int cells, double speed) {
  std::ostringstream d;
  d << "[problem]\nname = \"strip\"\n[mesh]\nx = { lo = 0.0, hi = 1.0, cells = " << cells
    << " }\ny = { lo = 0.0, hi = 0.02, cells = 1 }\n[time]\nend = 0.2\n"
       "[materials.gas]\neos = \"ideal_gas\"\ngamma = 1.4\n[output]\nsnapshots = false\n"
       "[objects.left]\nshape = \"box\"\nmaterial = \"gas\"\nx = [0.0, 0.5]\ny = [0.0, 1.0]\n"
       "density = 1.0\npressure = 1.0\nvelocity = ["
    << std::to_string(-speed)
    << ", 0.0]\n[objects.right]\nshape = \"box\"\nmaterial = \"gas\"\nx = [0.5, 1.0]\n"
       "y = [0.0, 1.0]\ndensity = 0.125\npressure = 0.1\nvelocity = ["
    << std::to_string(speed) << ", 0.0]\n";
  return d.str();
}

// results.csv as rows of fields (RFC 4180 quotes), the header first.
std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string s = ss.str();
  std::vector<std::vector<std::string>> rows;
  std::vector<std::string> row;
  std::string field;
  bool quoted = false;
  for (std::size_t i = 0; i < s.size(); ++i) {
    const char c = s[i];
    if (quoted) {
      if (c == '"' && i + 1 < s.size() && s[i + 1] == '"') {
        field += '"';
        ++i;
      } else if (c == '"') {
        quoted = false;
      } else {
        field += c;
      }
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      row.push_back(field);
      field.clear();
    } else if (c == '\n') {
      row.push_back(field);
      field.clear();
      rows.push_back(row);
      row.clear();
    } else {
      field += c;
    }
  }
  return rows;
}

// The rows of results.csv as column -> value maps.
std::vector<std::map<std::string, std::string>> read_results(const fs::path& p) {
  const auto rows = read_csv(p);
  std::vector<std::map<std::string, std::string>> out;
  for (std::size_t r = 1; r < rows.size(); ++r) {
    std::map<std::string, std::string> m;
    for (std::size_t c = 0; c < rows[0].size() && c < rows[r].size(); ++c)
      m[rows[0][c]] = rows[r][c];
    out.push_back(m);
  }
  return out;
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("crater_sweep_" + std::to_string(::getpid()) + "_" +
            ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }

  void write(const std::string& name, const std::string& text) {
    std::ofstream(dir_ / name) << text;
  }
  static std::string slurp(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
  }
  Result run_shell(const std::string& command_line) {
    const std::string cmd =
        "cd '" + dir_.string() + "' && " + command_line + " >stdout.txt 2>stderr.txt";
    const int status = std::system(cmd.c_str());
    return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, slurp(dir_ / "stdout.txt"),
            slurp(dir_ / "stderr.txt")};
  }
  Result crater(const std::string& args) {
    return run_shell("'" + std::string(CRATER_BINARY) + "' " + args);
  }
  // Starts `crater ARGS...` in the background (in the temp dir, stderr to bg_stderr.txt).
  pid_t start(const std::vector<std::string>& args) {
    std::vector<std::string> all = {CRATER_BINARY};
    all.insert(all.end(), args.begin(), args.end());
    std::vector<char*> argv;
    for (auto& a : all) argv.push_back(a.data());
    argv.push_back(nullptr);
    const std::string err = (dir_ / "bg_stderr.txt").string();
    const pid_t pid = ::fork();
    if (pid == 0) {
      if (::chdir(dir_.c_str()) != 0) _exit(127);
      const int fd = ::open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
      ::dup2(fd, STDERR_FILENO);
      ::dup2(fd, STDOUT_FILENO);
      ::execv(argv[0], argv.data());
      _exit(127);
    }
    return pid;
  }
  // Waits (up to 30 s) until results.csv lists `n` finished (completed) runs.
  bool wait_for_completed(std::size_t n) {
    for (int i = 0; i < 1500; ++i) {
      std::size_t done = 0;
      if (fs::exists(dir_ / "s" / "results.csv"))
        for (const auto& r : read_results(dir_ / "s" / "results.csv"))
          if (r.at("status") == "completed") ++done;
      if (done >= n) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    return false;
  }
  fs::path dir_;
};

TEST_F(SweepCli, TwoByTwoProductMakesFourRunsAndResults) {
  write("deck.toml", strip_deck(50, 0.0));
  const auto r = crater(
      "sweep deck.toml --param time.cfl=0.4,0.5 --param objects.right.pressure=0.1,0.2 "
      "--set time.end=0.1 --jobs 2 -o s");
  ASSERT_EQ(r.code, 0) << r.err;
  const std::vector<std::string> names = {
      "run_0000_cfl=0.4_pressure=0.1", "run_0001_cfl=0.4_pressure=0.2",
      "run_0002_cfl=0.5_pressure=0.1", "run_0003_cfl=0.5_pressure=0.2"};
  std::size_t dirs = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir_ / "s" / "runs")) ++dirs;
  EXPECT_EQ(dirs, 4u);
  const auto header = read_csv(dir_ / "s" / "results.csv").at(0);
  ASSERT_GE(header.size(), 5u);
  EXPECT_EQ(
      std::vector<std::string>(header.begin(), header.begin() + 5),
      (std::vector<std::string>{"run", "time.cfl", "objects.right.pressure", "status", "reason"}));
  // The summary's cost and conservation keys in their fixed order, then the rest sorted.
  std::vector<std::size_t> at;
  for (const char* k : {"steps", "t_end", "wall_s", "ns_per_cell_update", "mass_error_rel",
                        "energy_error_rel", "energy_error_net_rel"}) {
    const auto it = std::find(header.begin(), header.end(), k);
    ASSERT_NE(it, header.end()) << k;
    at.push_back(static_cast<std::size_t>(it - header.begin()));
  }
  EXPECT_TRUE(std::is_sorted(at.begin(), at.end()));
  EXPECT_TRUE(std::is_sorted(header.begin() + static_cast<long>(at.back()) + 1, header.end()));
  EXPECT_NE(std::find(header.begin(), header.end(), "cell_updates"), header.end());
  const auto rows = read_results(dir_ / "s" / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  const char* cfl[] = {"0.4", "0.4", "0.5", "0.5"};
  const char* pressure[] = {"0.1", "0.2", "0.1", "0.2"};
  for (std::size_t i = 0; i < 4; ++i) {
    const fs::path run = dir_ / "s" / "runs" / names[i];
    EXPECT_EQ(rows[i].at("run"), names[i]);
    EXPECT_EQ(rows[i].at("time.cfl"), cfl[i]);
    EXPECT_EQ(rows[i].at("objects.right.pressure"), pressure[i]);
    EXPECT_EQ(rows[i].at("status"), "completed");
    EXPECT_EQ(rows[i].at("reason"), "");
    EXPECT_TRUE(fs::exists(run / "run.log"));
    EXPECT_FALSE(fs::exists(run / "run.pid"));
    // The run really used its values (the sweep's --set too) and the row is its summary.
    const toml::table resolved = toml::parse_file((run / "deck.resolved.toml").string());
    EXPECT_EQ(resolved["time"]["cfl"].value_or(0.0), std::stod(cfl[i]));
    EXPECT_EQ(resolved["time"]["end"].value_or(0.0), 0.1);
    EXPECT_EQ(resolved["objects"]["right"]["pressure"].value_or(0.0), std::stod(pressure[i]));
    const auto summary = read_run_summary(run / "summary.json");
    ASSERT_TRUE(summary);
    EXPECT_EQ(rows[i].at("steps"), summary->scalars.at("steps"));
    EXPECT_EQ(rows[i].at("t_end"), summary->scalars.at("t_end"));
  }
  EXPECT_NE(r.err.find("[4/4] run_"), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(dir_ / "s" / "sweep.toml"));
  // The same command again keeps everything: nothing to run.
  const std::string before = slurp(dir_ / "s" / "runs" / names[0] / "summary.json");
  const auto again = crater(
      "sweep deck.toml --param time.cfl=0.4,0.5 --param objects.right.pressure=0.1,0.2 "
      "--set time.end=0.1 --jobs 2 -o s");
  EXPECT_EQ(again.code, 0) << again.err;
  EXPECT_NE(again.err.find("4 finished before, kept"), std::string::npos) << again.err;
  EXPECT_EQ(slurp(dir_ / "s" / "runs" / names[0] / "summary.json"), before);
}

TEST_F(SweepCli, BadInputIsRefusedBeforeAnyRun) {
  write("deck.toml", strip_deck(50, 0.0));
  const auto key = crater("sweep deck.toml --param time.ennd=0.1,0.2 -o s");
  EXPECT_EQ(key.code, 2);
  EXPECT_NE(key.err.find("time.ennd"), std::string::npos) << key.err;
  EXPECT_NE(key.err.find("no run started"), std::string::npos) << key.err;
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  const auto range = crater("sweep deck.toml --param time.cfl=0.1:0.5 -o s");
  EXPECT_EQ(range.code, 2);
  EXPECT_NE(range.err.find("time.cfl=0.1:0.5"), std::string::npos) << range.err;
  EXPECT_EQ(crater("sweep deck.toml --param time.cfl=0.1,0.2 --param time.cfl=0.3 -o s").code, 2);
  EXPECT_EQ(crater("sweep deck.toml --param time.cfl=0.1 --set time.cfl=0.3 -o s").code, 2);
  EXPECT_EQ(crater("sweep missing.toml --param time.cfl=0.1 -o s").code, 2);
  EXPECT_EQ(crater("sweep deck.toml -o s").code, 2);  // --param is required
  EXPECT_FALSE(fs::exists(dir_ / "s"));
  // A directory that is not a sweep's is not written into.
  fs::create_directories(dir_ / "busy");
  write("busy/notes.txt", "mine");
  EXPECT_EQ(crater("sweep deck.toml --param time.cfl=0.5 -o busy").code, 2);
  EXPECT_FALSE(fs::exists(dir_ / "busy" / "runs"));
}

TEST_F(SweepCli, RefusesToResumeADifferentSweep) {
  write("deck.toml", strip_deck(50, 0.0));
  ASSERT_EQ(crater("sweep deck.toml --param time.cfl=0.5 --set time.end=0.05 -o s").code, 0);
  const auto other = crater("sweep deck.toml --param time.cfl=0.4 --set time.end=0.05 -o s");
  EXPECT_EQ(other.code, 2);
  EXPECT_NE(other.err.find("different sweep"), std::string::npos) << other.err;
  write("deck.toml", strip_deck(50, 0.0) + "# edited\n");
  const auto edited = crater("sweep deck.toml --param time.cfl=0.5 --set time.end=0.05 -o s");
  EXPECT_EQ(edited.code, 2);
  EXPECT_NE(edited.err.find("edited"), std::string::npos) << edited.err;
  EXPECT_EQ(read_results(dir_ / "s" / "results.csv").size(), 1u);
}

TEST_F(SweepCli, FailingCombinationsAreRecordedWhileOthersComplete) {
  write("deck.toml", strip_deck(50, 0.0));
  // 1e200 m/s overflows the kinetic energy: the solver's first time step collapses (status
  // failed, exit 1). time.cfl = 2 is outside (0, 1]: the deck loader rejects that combination.
  const auto r = crater(
      "sweep deck.toml --param 'objects.left.velocity=[0.0,0.0],[1e200,0.0]' "
      "--param time.cfl=0.5,2 --set time.end=0.05 --jobs 2 -o s");
  EXPECT_EQ(r.code, 1) << r.err;
  const auto rows = read_results(dir_ / "s" / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].at("objects.left.velocity"), "[0.0,0.0]");
  EXPECT_EQ(rows[0].at("status"), "completed");
  EXPECT_EQ(rows[1].at("status"), "failed");
  EXPECT_NE(rows[1].at("reason").find("time.cfl = 2"), std::string::npos) << rows[1].at("reason");
  EXPECT_EQ(rows[2].at("status"), "failed");
  EXPECT_NE(rows[2].at("reason").find("time step collapsed"), std::string::npos)
      << rows[2].at("reason");
  EXPECT_EQ(rows[2].at("steps"), "0");
  EXPECT_EQ(rows[3].at("status"), "failed");
  // The invalid combination has its run directory, log and summary too: it is finished.
  const fs::path invalid = dir_ / "s" / "runs" / rows[1].at("run");
  EXPECT_NE(slurp(invalid / "run.log").find("time.cfl"), std::string::npos);
  EXPECT_EQ(read_run_summary(invalid / "summary.json")->status, "failed");
  EXPECT_NE(r.err.find("2 failed"), std::string::npos) << r.err;
}

const std::vector<std::string> kSlowSweep = {
    "sweep",  "deck.toml", "--param", "objects.right.density=0.1:0.13:0.01",
    "--jobs", "1",         "-o",      "s"};

TEST_F(SweepCli, ResumesAfterSigkillKeepingFinishedRuns) {
  write("deck.toml", strip_deck(100, 100.0));  // about 0.6 s a run
  const pid_t sweep = start(kSlowSweep);
  ASSERT_TRUE(wait_for_completed(1)) << slurp(dir_ / "bg_stderr.txt");
  ::kill(sweep, SIGKILL);
  int status = 0;
  ASSERT_EQ(::waitpid(sweep, &status, 0), sweep);
  ASSERT_TRUE(WIFSIGNALED(status));
  const auto killed = read_results(dir_ / "s" / "results.csv");
  ASSERT_EQ(killed.size(), 4u);
  EXPECT_EQ(killed[0].at("status"), "completed");  // complete for what had finished
  EXPECT_EQ(killed[3].at("status"), "not_run");

  // The finished run's files, contents and times, before the resume.
  const fs::path first = dir_ / "s" / "runs" / killed[0].at("run");
  std::map<std::string, std::pair<std::string, fs::file_time_type>> files;
  for (const auto& e : fs::directory_iterator(first))
    files[e.path().filename().string()] = {slurp(e.path()), e.last_write_time()};
  ASSERT_TRUE(files.count("summary.json"));

  std::string again = "'" + std::string(CRATER_BINARY) + "'";
  for (const auto& a : kSlowSweep) again += " " + a;
  const auto r = run_shell(again);
  ASSERT_EQ(r.code, 0) << r.err;
  EXPECT_NE(r.err.find("finished before, kept"), std::string::npos) << r.err;
  const auto rows = read_results(dir_ / "s" / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  for (const auto& row : rows) {
    EXPECT_EQ(row.at("status"), "completed") << row.at("run");
    EXPECT_FALSE(row.at("steps").empty());
  }
  EXPECT_EQ(rows[0].at("objects.right.density"), "0.1");
  EXPECT_EQ(rows[3].at("objects.right.density"), "0.13");
  std::size_t n = 0;
  for (const auto& e : fs::directory_iterator(first)) {
    const std::string name = e.path().filename().string();
    ASSERT_TRUE(files.count(name)) << "new file in a finished run: " << name;
    EXPECT_EQ(slurp(e.path()), files[name].first) << name;
    EXPECT_EQ(e.last_write_time(), files[name].second) << name;
    ++n;
  }
  EXPECT_EQ(n, files.size());
  // The run cut off by the kill was redone from scratch: one clean history.
  const fs::path second = dir_ / "s" / "runs" / rows[1].at("run");
  EXPECT_FALSE(fs::exists(second / "run.pid"));
  EXPECT_EQ(read_run_summary(second / "summary.json")->status, "completed");
}

TEST_F(SweepCli, SigintStopsCleanlyAndPrintsTheResumeCommand) {
  write("deck.toml", strip_deck(100, 100.0));
  const pid_t sweep = start(kSlowSweep);
  ASSERT_TRUE(wait_for_completed(1)) << slurp(dir_ / "bg_stderr.txt");
  ::kill(sweep, SIGINT);  // the sweep only, as `kill -INT`; Ctrl-C would also reach its runs
  int status = 0;
  ASSERT_EQ(::waitpid(sweep, &status, 0), sweep);
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130);
  const std::string err = slurp(dir_ / "bg_stderr.txt");
  const std::string marker = "with the same command:\n  ";
  const auto at = err.find(marker);
  ASSERT_NE(at, std::string::npos) << err;
  const std::string command =
      err.substr(at + marker.size(), err.find('\n', at + marker.size()) - (at + marker.size()));
  EXPECT_NE(command.find("sweep deck.toml --param objects.right.density=0.1:0.13:0.01"),
            std::string::npos)
      << command;
  const auto rows = read_results(dir_ / "s" / "results.csv");
  ASSERT_EQ(rows.size(), 4u);
  EXPECT_EQ(rows[0].at("status"), "completed");
  std::size_t not_run = 0;
  for (const auto& row : rows) not_run += row.at("status") == "not_run";
  EXPECT_GE(not_run, 2u);  // the interrupted run and at least the last one
  // No run process is left behind, and the printed command finishes the sweep.
  for (const auto& row : rows)
    EXPECT_FALSE(fs::exists(dir_ / "s" / "runs" / row.at("run") / "run.pid"));
  const auto r = run_shell(command);
  EXPECT_EQ(r.code, 0) << r.err;
  for (const auto& row : read_results(dir_ / "s" / "results.csv"))
    EXPECT_EQ(row.at("status"), "completed") << row.at("run");
}

}  // namespace
