// `crater sweep DECK --param KEY=a,b,c|start:stop:step [--param ...] [--set k=v ...] [--jobs N]
// -o DIR`: runs the cartesian product of the --param values as `crater run` child processes (at
// most N at a time, one thread each), one directory DIR/runs/<run> per run, and keeps
// DIR/results.csv up to date after every finished run. Started again with the same command it
// resumes: finished runs are kept, unfinished ones redone. Exit 0 when every run completed, 1
// when any did not, 2 on bad input (nothing started), 130 when stopped by SIGINT/SIGTERM.
#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <deque>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <thread>

#include "app/commands.hpp"
#include "app/sweep_definition.hpp"
#include "app/sweep_params.hpp"
#include "app/sweep_processes.hpp"
#include "app/sweep_results.hpp"
#include "io/atomic_file.hpp"
#include "io/summary_json.hpp"
#include "setup/deck.hpp"

namespace crater::app {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

struct SweepArgs {
  std::string deck;
  std::string outdir;
  std::vector<std::string> params;
  std::vector<std::string> sets;
  int jobs = 0;
};

// Bad input found before any run started: reported by the callback, exit 2.
struct SweepInputError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  if (!in) throw SweepInputError(fmt::format("{}: cannot read the deck file", p.string()));
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string_view::npos) return {};
  return std::string(s.substr(b, s.find_last_not_of(" \t") - b + 1));
}

std::string join(const std::vector<std::string>& v, std::string_view sep) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : std::string(sep)) + x;
  return s;
}

// The last non-empty line of a run's log: where `crater run` says why it stopped. A progress
// line rewritten in place with '\r' counts by its final version.
std::string last_log_line(const fs::path& log) {
  std::ifstream in(log);
  std::string line, last;
  while (std::getline(in, line)) {
    while (!line.empty() && (line.back() == '\r' || line.back() == ' ')) line.pop_back();
    if (const auto cr = line.rfind('\r'); cr != std::string::npos) line.erase(0, cr + 1);
    if (!line.empty()) last = line;
  }
  if (last.size() > 500) last.resize(500);
  return last;
}

const char* signal_name(int sig) {
  return sig == SIGINT ? "SIGINT" : "SIGTERM";
}

class Sweep {
 public:
  Sweep(SweepArgs args, std::vector<SweepParam> params, fs::path deck, fs::path dir,
        std::string command)
      : args_(std::move(args)),
        params_(std::move(params)),
        deck_(std::move(deck)),
        dir_(std::move(dir)),
        command_(std::move(command)) {
    for (const auto& p : params_) keys_.push_back(p.key);
    const std::size_t n = sweep_size(params_);
    for (std::size_t i = 0; i < n; ++i) {
      Run r;
      r.record.values = sweep_values(params_, i);
      r.record.name = sweep_run_name(params_, r.record.values, i, n);
      r.dir = dir_ / "runs" / r.record.name;
      r.overrides = args_.sets;
      for (std::size_t k = 0; k < params_.size(); ++k)
        r.overrides.push_back(params_[k].key + "=" + r.record.values[k]);
      runs_.push_back(std::move(r));
    }
  }

  // Keeps every finished run, clears the unfinished ones, then runs those; returns the exit code.
  int execute(SweepSignals& signals) {
    std::deque<std::size_t> pending;
    std::size_t kept = 0;
    for (std::size_t i = 0; i < runs_.size(); ++i) {
      if (keep_finished(runs_[i])) {
        ++kept;
        continue;
      }
      clear_unfinished(runs_[i]);
      pending.push_back(i);
    }
    finished_ = kept;
    write_results();
    const std::size_t jobs = static_cast<std::size_t>(args_.jobs);
    std::cerr << fmt::format(
        "crater sweep: {} run{}{}, {} to run, {} at a time; results in {}\n", runs_.size(),
        runs_.size() == 1 ? "" : "s",
        kept ? fmt::format(" ({} finished before, kept)", kept) : std::string(), pending.size(),
        std::min(jobs, std::max<std::size_t>(pending.size(), 1)), (dir_ / "results.csv").string());

    for (;;) {
      for (const ChildExit& e : reap_children()) {
        const auto it = running_.find(e.pid);
        if (it == running_.end()) continue;
        const Active a = it->second;
        running_.erase(it);
        finish(a, e.status);
      }
      bool child_ended = false;  // its SIGCHLD taken by the poll below: reap before waiting
      while (stop_signal_ == 0 && running_.size() < jobs && !pending.empty()) {
        // A signal that came while the previous runs were set up stops before the next one.
        const int sig = signals.wait(std::chrono::milliseconds(0));
        child_ended = child_ended || sig == SIGCHLD;
        if (sig == SIGINT || sig == SIGTERM) {
          stop(sig);
          break;
        }
        const std::size_t i = pending.front();
        pending.pop_front();
        launch(i);
      }
      if (running_.empty() && (stop_signal_ != 0 || pending.empty())) break;
      if (child_ended) continue;
      if (const int sig = signals.wait(std::chrono::milliseconds(500)); sig != SIGCHLD && sig)
        stop(sig);
    }
    write_results();
    return report();
  }

 private:
  struct Run {
    RunRecord record;
    std::vector<std::string> overrides;  // the sweep's --set, then key=value per parameter
    fs::path dir;
  };
  struct Active {
    std::size_t index;
    Clock::time_point start;
  };

  static bool finished_status(const std::string& s) { return s == "completed" || s == "failed"; }

  bool keep_finished(Run& r) {
    const auto s = read_run_summary(r.dir / "summary.json");
    if (!s || !finished_status(s->status)) return false;
    set_from_summary(r.record, *s);
    return true;
  }

  void clear_unfinished(const Run& r) {
    if (!fs::exists(r.dir)) return;
    if (!stop_leftover_run(r.dir / "run.pid", r.dir))
      throw std::runtime_error(fmt::format(
          "a crater run of an earlier sweep still runs in {} and does not stop", r.dir.string()));
    fs::remove_all(r.dir);
  }

  static void set_from_summary(RunRecord& rec, const RunSummary& s) {
    rec.status = s.status;
    rec.reason = s.reason;
    for (auto& c : rec.reason)
      if (c == '\n' || c == '\r') c = ' ';
    rec.scalars = s.scalars;
  }

  void launch(std::size_t i) {
    const auto t0 = Clock::now();
    try {
      start(i, t0);
    } catch (const std::exception& e) {  // e.g. fork or the file system failed: the others go on
      runs_[i].record.status = "error";
      runs_[i].record.reason = std::string("could not start: ") + e.what();
      done(runs_[i], t0);
    }
  }

  void start(std::size_t i, Clock::time_point t0) {
    Run& r = runs_[i];
    // Each combination through the solver's deck loader first: an invalid one is a failed run.
    try {
      (void)load_deck(deck_, r.overrides);
    } catch (const DeckError& e) {
      record_invalid(r, "invalid deck: " + join(e.messages, "; "), join(e.messages, "\n"), t0);
      return;
    } catch (const std::exception& e) {
      record_invalid(r, std::string("invalid deck: ") + e.what(), e.what(), t0);
      return;
    }
    fs::create_directories(r.dir);
    std::vector<std::string> argv = {"run", deck_.string(), "-o", r.dir.string(), "--threads", "1"};
    for (const auto& o : r.overrides) argv.push_back("--set=" + o);
    const pid_t pid = spawn_self(argv, r.dir / "run.log");
    running_[pid] = {i, t0};
    try {
      write_pid_file(r.dir / "run.pid", pid);
    } catch (const std::exception& e) {  // only a leftover after a kill would go unnoticed
      std::cerr << "crater sweep: warning: " << e.what() << '\n';
    }
  }

  void record_invalid(Run& r, const std::string& reason, const std::string& log,
                      Clock::time_point t0) {
    fs::create_directories(r.dir);
    io::write_file_atomic(r.dir / "run.log",
                          "crater sweep: this combination is invalid:\n" + log + "\n");
    toml::table summary;
    summary.insert("status", "failed");
    summary.insert("reason", reason);
    io::write_json_atomic(r.dir / "summary.json", summary);
    r.record.status = "failed";
    r.record.reason = reason;
    done(r, t0);
  }

  void finish(const Active& a, int wait_status) {
    Run& r = runs_[a.index];
    std::error_code ec;
    fs::remove(r.dir / "run.pid", ec);
    const auto s = read_run_summary(r.dir / "summary.json");
    if (s && !s->status.empty()) {
      set_from_summary(r.record, *s);
    } else if (stop_signal_ != 0) {
      r.record.status = "not_run";
      r.record.reason = "interrupted (" + describe_exit(wait_status) + ")";
      std::cerr << fmt::format("[{}/{}] {} interrupted after {:.1f} s\n", finished_, runs_.size(),
                               r.record.name, seconds_since(a.start));
      write_results();
      return;
    } else {
      // `crater run` exits 1 when the run failed, 2 on bad input; it writes summary.json in
      // both cases unless it could not get that far.
      const bool exited = WIFEXITED(wait_status);
      const int code = exited ? WEXITSTATUS(wait_status) : -1;
      const std::string why = last_log_line(r.dir / "run.log");
      r.record.status = exited && (code == 1 || code == 2) ? "failed" : "error";
      r.record.reason = describe_exit(wait_status) + ", no summary.json" +
                        (why.empty() ? std::string() : ": " + why);
    }
    done(r, a.start);
  }

  static double seconds_since(Clock::time_point t0) {
    return std::chrono::duration<double>(Clock::now() - t0).count();
  }

  void done(const Run& r, Clock::time_point t0) {
    ++finished_;
    std::cerr << fmt::format("[{}/{}] {} {} in {:.1f} s{}\n", finished_, runs_.size(),
                             r.record.name, r.record.status, seconds_since(t0),
                             r.record.reason.empty() ? std::string() : ": " + r.record.reason);
    write_results();
  }

  void write_results() {
    std::vector<RunRecord> records;
    records.reserve(runs_.size());
    for (const auto& r : runs_) records.push_back(r.record);
    try {
      io::write_file_atomic(dir_ / "results.csv", results_csv(keys_, records));
    } catch (const std::exception& e) {
      std::cerr << "crater sweep: warning: " << e.what() << '\n';  // the runs go on
    }
  }

  void stop(int sig) {
    if (stop_signal_ == 0) {
      stop_signal_ = sig;
      std::cerr << fmt::format(
          "crater sweep: {} received: no more runs start; stopping the {} running (again to "
          "kill them at once)\n",
          signal_name(sig), running_.size());
      for (const auto& [pid, a] : running_) ::kill(pid, sig);
    } else {
      for (const auto& [pid, a] : running_) ::kill(pid, SIGKILL);
    }
  }

  int report() const {
    std::map<std::string, int> count;
    for (const auto& r : runs_) ++count[r.record.status];
    std::string counts;
    for (const auto& [status, n] : count)
      counts += fmt::format("{}{} {}", counts.empty() ? "" : ", ", n, status);
    const std::string csv = (dir_ / "results.csv").string();
    if (stop_signal_ != 0) {
      std::cerr << fmt::format(
          "crater sweep: stopped by {}: {} of {} runs finished ({}); results in {}\n"
          "Resume (finished runs are kept) with the same command:\n  {}\n",
          signal_name(stop_signal_), finished_, runs_.size(), counts, csv, command_);
      return 130;
    }
    std::cerr << fmt::format("crater sweep: {} runs: {}; results in {}\n", runs_.size(), counts,
                             csv);
    return count["completed"] == static_cast<int>(runs_.size()) ? kExitOk : kExitRunFailed;
  }

  SweepArgs args_;
  std::vector<SweepParam> params_;
  std::vector<std::string> keys_;
  fs::path deck_;
  fs::path dir_;
  std::string command_;
  std::vector<Run> runs_;
  std::map<pid_t, Active> running_;
  std::size_t finished_ = 0;
  int stop_signal_ = 0;
};

std::vector<SweepParam> parse_params(const SweepArgs& a) {
  std::vector<SweepParam> params;
  for (const auto& text : a.params) {
    SweepParam p;
    try {
      p = parse_sweep_param(text);
    } catch (const SweepParamError& e) {
      throw SweepInputError(e.what());
    }
    for (const auto& q : params)
      if (q.key == p.key) throw SweepInputError(fmt::format("--param {} is given twice", p.key));
    for (const auto& s : a.sets)
      if (trim(s.substr(0, s.find('='))) == p.key)
        throw SweepInputError(
            fmt::format("{} is both swept (--param) and set (--set {}): give it once", p.key, s));
    params.push_back(std::move(p));
  }
  try {
    (void)sweep_size(params);
  } catch (const SweepParamError& e) {
    throw SweepInputError(e.what());
  }
  return params;
}

// Holds DIR/sweep.lock (flock) so two sweeps never share a directory; the kernel drops the
// lock when this process ends, however it ends.
class DirLock {
 public:
  explicit DirLock(const fs::path& dir) {
    const fs::path file = dir / "sweep.lock";
    fd_ = ::open(file.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw std::runtime_error("cannot create " + file.string());
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      ::close(fd_);
      throw SweepInputError(fmt::format("another crater sweep is running in {}", dir.string()));
    }
  }
  ~DirLock() { ::close(fd_); }
  DirLock(const DirLock&) = delete;
  DirLock& operator=(const DirLock&) = delete;

 private:
  int fd_ = -1;
};

// Creates DIR, or checks that it holds this same sweep (a resume); records the definition.
std::unique_ptr<DirLock> prepare_directory(const fs::path& dir, const SweepDefinition& def) {
  fs::create_directories(dir);
  auto lock = std::make_unique<DirLock>(dir);
  const fs::path file = dir / "sweep.toml";
  if (fs::exists(file)) {
    std::ifstream in(file, std::ios::binary);
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string diff = definition_difference(def, ss.str(), file);
    if (!diff.empty())
      throw SweepInputError(fmt::format(
          "{} holds a different sweep ({}): it resumes only with the same definition; give "
          "another -o DIR, or remove {} to start over",
          dir.string(), diff, dir.string()));
  } else {
    for (const auto& e : fs::directory_iterator(dir))
      if (e.path().filename() != "sweep.lock")
        throw SweepInputError(fmt::format(
            "{} exists and is not a crater sweep directory (no sweep.toml): give a new or "
            "empty -o DIR",
            dir.string()));
  }
  io::write_file_atomic(file, definition_toml(def));  // the command line may have changed
  fs::create_directories(dir / "runs");
  return lock;
}

int sweep(const SweepArgs& a, const std::vector<std::string>& argv) {
  // Before anything can start a thread: SIGINT/SIGTERM/SIGCHLD are taken by signals.wait().
  SweepSignals signals;
  apply_threads(1);  // the sweep itself only loads decks; its runs get --threads 1 each
  const std::vector<SweepParam> params = parse_params(a);
  const fs::path deck = fs::weakly_canonical(fs::absolute(a.deck));
  const std::string deck_text = read_text(deck);

  // The deck once, with every override and the first value of each parameter.
  std::vector<std::string> first = a.sets;
  std::vector<std::string> shown;
  const auto values = sweep_values(params, 0);
  for (std::size_t k = 0; k < params.size(); ++k) {
    first.push_back(params[k].key + "=" + values[k]);
    shown.push_back(first.back());
  }
  try {
    (void)load_deck(deck, first);
  } catch (const DeckError& e) {
    throw SweepInputError(
        fmt::format("the deck with the first combination of --param values ({}) is invalid; no run "
                    "started:\n{}",
                    join(shown, ", "), join(e.messages, "\n")));
  }

  SweepDefinition def;
  def.deck = deck;
  def.deck_hash = deck_fingerprint(deck_text);
  def.sets = a.sets;
  def.params = params;
  def.command = shell_command(argv);
  const fs::path dir = fs::weakly_canonical(fs::absolute(a.outdir));
  const auto lock = prepare_directory(dir, def);
  Sweep s(a, params, deck, dir, def.command);
  return s.execute(signals);
}

}  // namespace

void add_sweep_command(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<SweepArgs>();
  CLI::App* cmd = app.add_subcommand(
      "sweep", "Run a deck over the cartesian product of parameter values, in parallel processes");
  cmd->add_option("DECK", args->deck, "Deck file (TOML)")->required();
  cmd->add_option("--param", args->params,
                  "Swept deck key: KEY=a,b,c (a list) or KEY=start:stop:step (inclusive range); "
                  "repeatable, the runs are the product")
      ->type_name("KEY=VALUES")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll)
      ->required();
  add_set_option(*cmd, args->sets);
  const unsigned cores = std::thread::hardware_concurrency();
  args->jobs = cores > 0 ? static_cast<int>(cores) : 1;
  cmd->add_option("-j,--jobs", args->jobs, "Runs at a time (default: the number of cores)")
      ->check(CLI::Range(1, 1024));
  cmd->add_option("-o,--outdir", args->outdir,
                  "Sweep directory: sweep.toml, results.csv, runs/<run>/ (required)")
      ->required();
  cmd->callback([args, &ctx] {
    try {
      ctx.exit_code = sweep(*args, ctx.argv);
    } catch (const SweepInputError& e) {
      std::cerr << "crater sweep: " << e.what() << '\n';
      ctx.exit_code = kExitBadInput;
    } catch (const std::exception& e) {
      std::cerr << "crater sweep: error: " << e.what() << '\n';
      ctx.exit_code = kExitRunFailed;
    }
  });
}

}  // namespace crater::app
