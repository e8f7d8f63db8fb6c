#pragma once
// Child processes of `crater sweep`: starting `crater run` (this same executable) with its output
// in a log file, reaping finished children, waiting for signals without being killed by them, and
// stopping a run process left over from an earlier, killed sweep.
#include <sys/types.h>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <string>
#include <vector>

namespace crater::app {

// Blocks SIGINT, SIGTERM and SIGCHLD in the calling thread (and threads it starts later) for the
// object's lifetime, so the sweep takes them with wait() instead of dying on them. Construct it
// before any other thread exists (OpenMP) so no thread is left where they would be delivered.
class SweepSignals {
 public:
  SweepSignals();
  ~SweepSignals();
  SweepSignals(const SweepSignals&) = delete;
  SweepSignals& operator=(const SweepSignals&) = delete;
  // Waits up to `timeout` for one of the three; returns its number, or 0 after the timeout.
  int wait(std::chrono::milliseconds timeout);

 private:
  sigset_t set_{};
  sigset_t old_{};
};

// Starts "/proc/self/exe ARGS..." (argv[0] "crater") with stdin from /dev/null, stdout and stderr
// to `log` (created or truncated), the default signal mask and dispositions, and SIGTERM sent to
// it should this process die first (PR_SET_PDEATHSIG). Throws std::runtime_error.
pid_t spawn_self(const std::vector<std::string>& args, const std::filesystem::path& log);

struct ChildExit {
  pid_t pid;
  int status;  // as waitpid(2) reports it
};
// Every child that has ended, reaped without blocking.
[[nodiscard]] std::vector<ChildExit> reap_children();

// "exit code 1", "killed by signal 9 (Killed)".
[[nodiscard]] std::string describe_exit(int status);

// A run directory's record of the process running in it (written by the sweep at start).
void write_pid_file(const std::filesystem::path& file, pid_t pid);

// When `pid_file` names a process that is still running with `run_dir` on its command line (a
// `crater run` of an earlier sweep that was killed), kills it (SIGKILL) and waits up to 10 s for
// it to end. Returns false only when it is still running after that.
[[nodiscard]] bool stop_leftover_run(const std::filesystem::path& pid_file,
                                     const std::filesystem::path& run_dir);

}  // namespace crater::app
