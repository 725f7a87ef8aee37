// `undex validate`: the validation cases are Python (validation/validate.py drives undex and
// the plot scripts), so the subcommand only finds the script and this binary and runs it.
#include "validate_command.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#ifndef UNDEX_SOURCE_DIR
#error "UNDEX_SOURCE_DIR must name the source tree (CMakeLists.txt defines it for the undex target)"
#endif

namespace undex::app {
namespace {

constexpr const char* kPython = "/usr/bin/python3";  // the system interpreter: numpy and matplotlib

/// This executable's absolute path (/proc/self/exe), else argv[0] made absolute.
std::filesystem::path selfPath(const char* argv0) {
  std::error_code ec;
  auto p = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) return p;
  return std::filesystem::absolute(argv0, ec);
}

}  // namespace

int runValidate(const ValidateOptions& o, const char* argv0) {
  const std::filesystem::path script = std::filesystem::path(UNDEX_SOURCE_DIR) / "validation" / "validate.py";
  if (!std::filesystem::is_regular_file(script)) {
    std::cerr << "undex: error: validate: no " << script.string()
              << " (this binary was built from " << UNDEX_SOURCE_DIR
              << "; the validation cases live in that source tree)\n";
    return 2;
  }
  if (access(kPython, X_OK) != 0) {
    std::cerr << "undex: error: validate: " << kPython
              << " not found (the validation needs it, with numpy and matplotlib: make deps)\n";
    return 2;
  }
  std::vector<std::string> args{kPython, script.string(), "--undex", selfPath(argv0).string()};
  if (o.quick) args.emplace_back("--quick");
  if (!o.only.empty()) {
    args.emplace_back("--only");
    args.insert(args.end(), o.only.begin(), o.only.end());
  }
  if (o.threads > 0) {
    args.emplace_back("--threads");
    args.push_back(std::to_string(o.threads));
  }
  if (o.reuseRuns) args.emplace_back("--reuse-runs");

  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::cout.flush();
  const pid_t pid = fork();
  if (pid < 0) {
    std::cerr << "undex: error: validate: fork failed: " << std::strerror(errno) << "\n";
    return 2;
  }
  if (pid == 0) {
    // The script works in the source tree (runs/validation/, validation/report.md).
    if (chdir(UNDEX_SOURCE_DIR) != 0) _exit(127);
    execv(kPython, argv.data());
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) {
      std::cerr << "undex: error: validate: waitpid failed: " << std::strerror(errno) << "\n";
      return 2;
    }
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return 128 + (WIFSIGNALED(status) ? WTERMSIG(status) : 0);
}

}  // namespace undex::app
