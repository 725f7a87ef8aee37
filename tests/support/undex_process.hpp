// Helpers for tests that run the `undex` binary as a process: start it, wait for it,
// signal it, and read what it wrote.
#pragma once

#include <fcntl.h>
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <nlohmann/json.hpp>

extern char** environ;

namespace undex::testing {

inline const std::string kUndex = std::string(UNDEX_BINARY_DIR) + "/bin/undex";

/// Starts `undex args...` with stdout and stderr to `log`; −1 if it cannot start.
inline pid_t spawnUndex(const std::vector<std::string>& args, const std::filesystem::path& log) {
  std::vector<std::string> all{kUndex};
  all.insert(all.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : all) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_addopen(&fa, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&fa, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, kUndex.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  return rc == 0 ? pid : -1;
}

/// The exit status, or 1000 + the signal that killed it.
inline int exitStatus(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status); }

inline int waitFor(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return exitStatus(status);
}

/// Waits until `file` exists, then sends `signal`; returns the child's exit status. Fails
/// (status −1) if the child ends first or nothing appears within a minute.
inline int signalWhen(pid_t pid, const std::filesystem::path& file, int signal) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!std::filesystem::exists(file)) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ADD_FAILURE() << "undex ended (status " << exitStatus(status) << ") before " << file << " appeared";
      return -1;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitFor(pid);
      ADD_FAILURE() << file << " did not appear within a minute";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, signal);
  return waitFor(pid);
}

/// The whole file, as bytes.
inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline nlohmann::json summary(const std::filesystem::path& dir) {
  return nlohmann::json::parse(slurp(dir / "summary.json"));
}

}  // namespace undex::testing
