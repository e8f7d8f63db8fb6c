#include "app/sweep_processes.hpp"

#include <fcntl.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <thread>

#include "io/atomic_file.hpp"

namespace crater::app {

SweepSignals::SweepSignals() {
  sigemptyset(&set_);
  sigaddset(&set_, SIGINT);
  sigaddset(&set_, SIGTERM);
  sigaddset(&set_, SIGCHLD);
  pthread_sigmask(SIG_BLOCK, &set_, &old_);
}

SweepSignals::~SweepSignals() {
  pthread_sigmask(SIG_SETMASK, &old_, nullptr);
}

int SweepSignals::wait(std::chrono::milliseconds timeout) {
  const auto ms = timeout.count();
  timespec ts{static_cast<time_t>(ms / 1000), static_cast<long>((ms % 1000) * 1000000)};
  const int sig = sigtimedwait(&set_, nullptr, &ts);
  return sig > 0 ? sig : 0;  // -1: timeout (EAGAIN) or EINTR
}

pid_t spawn_self(const std::vector<std::string>& args, const std::filesystem::path& log) {
  // Everything the child needs is prepared before fork: between fork and exec only
  // async-signal-safe calls are allowed.
  std::vector<std::string> storage;
  storage.reserve(args.size() + 1);
  storage.emplace_back("crater");
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& s : storage) argv.push_back(s.data());
  argv.push_back(nullptr);

  const int log_fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (log_fd < 0)
    throw std::runtime_error("cannot create '" + log.string() + "': " + std::strerror(errno));
  const int null_fd = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    sigset_t none;
    sigemptyset(&none);
    pthread_sigmask(SIG_SETMASK, &none, nullptr);
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    sigaction(SIGINT, &dfl, nullptr);
    sigaction(SIGTERM, &dfl, nullptr);
    // The run should not outlive a killed sweep; the check closes the race where the sweep died
    // before prctl.
    prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) _exit(127);
    if (null_fd >= 0) ::dup2(null_fd, STDIN_FILENO);
    ::dup2(log_fd, STDOUT_FILENO);
    ::dup2(log_fd, STDERR_FILENO);
    ::execv("/proc/self/exe", argv.data());
    static const char msg[] = "crater sweep: cannot execute /proc/self/exe\n";
    (void)!::write(STDERR_FILENO, msg, sizeof msg - 1);
    _exit(127);
  }
  const int err = errno;
  ::close(log_fd);
  if (null_fd >= 0) ::close(null_fd);
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(err));
  return pid;
}

std::vector<ChildExit> reap_children() {
  std::vector<ChildExit> out;
  for (;;) {
    int status = 0;
    const pid_t pid = ::waitpid(-1, &status, WNOHANG);
    if (pid > 0) {
      out.push_back({pid, status});
      continue;
    }
    if (pid < 0 && errno == EINTR) continue;
    break;  // 0: children still running; -1 ECHILD: none left
  }
  return out;
}

std::string describe_exit(int status) {
  if (WIFEXITED(status)) return "exit code " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status)) {
    const int sig = WTERMSIG(status);
    return "killed by signal " + std::to_string(sig) + " (" + strsignal(sig) + ")";
  }
  return "ended with wait status " + std::to_string(status);
}

void write_pid_file(const std::filesystem::path& file, pid_t pid) {
  io::write_file_atomic(file, std::to_string(pid) + "\n");
}

namespace {

// The process's arguments, or empty when it is gone (a zombie has none).
std::vector<std::string> command_line(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/cmdline", std::ios::binary);
  std::vector<std::string> args;
  std::string a;
  while (std::getline(in, a, '\0')) args.push_back(a);
  return args;
}

bool runs_in(pid_t pid, const std::string& run_dir) {
  for (const auto& a : command_line(pid))
    if (a == run_dir) return true;
  return false;
}

}  // namespace

bool stop_leftover_run(const std::filesystem::path& pid_file,
                       const std::filesystem::path& run_dir) {
  std::ifstream in(pid_file);
  long pid = 0;
  if (!(in >> pid) || pid <= 1) return true;
  const auto p = static_cast<pid_t>(pid);
  const std::string dir = run_dir.string();
  if (!runs_in(p, dir)) return true;  // gone, or the pid was reused by something else
  ::kill(p, SIGKILL);
  for (int i = 0; i < 200; ++i) {
    if (!runs_in(p, dir)) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  return false;
}

}  // namespace crater::app
