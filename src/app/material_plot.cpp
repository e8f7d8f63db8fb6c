#include "app/material_plot.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdlib>
#include <cstring>
#include <vector>

namespace crater::app {

namespace {

std::filesystem::path tools_dir() {
  if (const char* env = std::getenv("CRATER_TOOLS_DIR"); env && *env) return env;
  return CRATER_TOOLS_DIR;
}

// Debian's interpreter has numpy/matplotlib; another python3 first on PATH may not.
std::string python() {
  return ::access("/usr/bin/python3", X_OK) == 0 ? "/usr/bin/python3" : "python3";
}

}  // namespace

bool plot_material_csv(const std::filesystem::path& csv, std::string& why) {
  const std::filesystem::path script = tools_dir() / "plot_material_csv.py";
  if (!std::filesystem::exists(script)) {
    why = fmt::format("{} not found (set CRATER_TOOLS_DIR)", script.string());
    return false;
  }
  const std::string py = python(), s = script.string(), c = csv.string();
  const std::string log = (csv.parent_path() / "plot.log").string();
  std::vector<char*> argv = {const_cast<char*>(py.c_str()), const_cast<char*>(s.c_str()),
                             const_cast<char*>(c.c_str()), nullptr};
  const pid_t pid = ::fork();
  if (pid < 0) {
    why = fmt::format("fork failed: {}", std::strerror(errno));
    return false;
  }
  if (pid == 0) {
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (fd >= 0) {
      ::dup2(fd, STDOUT_FILENO);
      ::dup2(fd, STDERR_FILENO);
      ::close(fd);
    }
    ::execvp(argv[0], argv.data());
    ::_exit(127);
  }
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  if (WIFEXITED(status) && WEXITSTATUS(status) == 0) return true;
  why = fmt::format("{} {} failed (see {})", py, s, log);
  return false;
}

}  // namespace crater::app
