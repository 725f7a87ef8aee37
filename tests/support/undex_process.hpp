// Helpers for tests that run the `undex` program as a child process: start it with extra
// environment variables or a file-size limit, wait for it, read what it wrote.
#pragma once

#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

extern char** environ;

namespace undex::testing {

inline const std::string kUndex = std::string(UNDEX_BINARY_DIR) + "/bin/undex";

/// How the child runs besides its arguments.
struct ProcessOptions {
  std::vector<std::string> env{};  ///< "NAME=value" added to this process's environment
  /// RLIMIT_FSIZE [bytes], 0 for none: a write past it fails with EFBIG, as a full disk
  /// fails with ENOSPC (SIGXFSZ is ignored, so the write returns the error).
  rlim_t fileSizeLimit = 0;
  std::string program = kUndex;  ///< the executable (a copy of undex elsewhere, say)
};

/// The arguments of `undex run cases/<name>.toml --set S... --threads 1 -q -o out`, then `extra`.
inline std::vector<std::string> runCaseArgs(const std::string& name, const std::vector<std::string>& sets,
                                            const std::filesystem::path& out,
                                            const std::vector<std::string>& extra = {}) {
  std::vector<std::string> a{"run", std::string(UNDEX_SOURCE_DIR) + "/cases/" + name + ".toml"};
  for (const std::string& s : sets) a.insert(a.end(), {"--set", s});
  a.insert(a.end(), {"--threads", "1", "-q", "-o", out.string()});
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

/// Starts `undex args...` with stdout and stderr to `log`; returns its pid (−1 on failure).
inline pid_t spawnUndex(const std::vector<std::string>& args, const std::filesystem::path& log,
                        const ProcessOptions& options = {}) {
  std::vector<std::string> argStore{options.program};
  argStore.insert(argStore.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (auto& a : argStore) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::vector<std::string> envStore;
  for (char** e = environ; *e != nullptr; ++e) envStore.emplace_back(*e);
  envStore.insert(envStore.end(), options.env.begin(), options.env.end());
  std::vector<char*> envp;
  for (auto& e : envStore) envp.push_back(e.data());
  envp.push_back(nullptr);

  const pid_t pid = fork();
  if (pid != 0) return pid;
  // The child: only async-signal-safe calls until exec.
  const int fd = open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  if (fd < 0 || dup2(fd, STDOUT_FILENO) < 0 || dup2(fd, STDERR_FILENO) < 0) _exit(127);
  if (options.fileSizeLimit > 0) {
    const rlimit limit{options.fileSizeLimit, options.fileSizeLimit};
    signal(SIGXFSZ, SIG_IGN);
    if (setrlimit(RLIMIT_FSIZE, &limit) != 0) _exit(127);
  }
  execve(options.program.c_str(), argv.data(), envp.data());
  _exit(127);
}

/// The exit status, or 1000 + the signal that killed it.
inline int exitStatus(int status) { return WIFEXITED(status) ? WEXITSTATUS(status) : 1000 + WTERMSIG(status); }

inline int waitFor(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return exitStatus(status);
}

/// Runs `undex args...` to its end; returns its exit status as exitStatus() does.
inline int runUndex(const std::vector<std::string>& args, const std::filesystem::path& log,
                    const ProcessOptions& options = {}) {
  const pid_t pid = spawnUndex(args, log, options);
  return pid > 0 ? waitFor(pid) : -1;
}

/// Waits until `ready()` holds, then sends `signal`; returns the child's exit status. Fails
/// (status −1) if the child ends first or `ready` does not hold within a minute; `what`
/// says what was waited for, in the failure.
inline int signalWhen(pid_t pid, const std::function<bool()>& ready, const std::string& what, int signal) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(60);
  while (!ready()) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) {
      ADD_FAILURE() << "undex ended (status " << exitStatus(status) << ") before " << what;
      return -1;
    }
    if (std::chrono::steady_clock::now() > deadline) {
      kill(pid, SIGKILL);
      waitFor(pid);
      ADD_FAILURE() << "no " << what << " within a minute";
      return -1;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  kill(pid, signal);
  return waitFor(pid);
}

/// Waits until `file` exists, then sends `signal`, as above.
inline int signalWhen(pid_t pid, const std::filesystem::path& file, int signal) {
  return signalWhen(pid, [&] { return std::filesystem::exists(file); }, file.string() + " appeared", signal);
}

/// Sends `signal` once `delay` has passed since now, unless the child has ended by then;
/// returns its exit status either way (1000 + the signal when the signal ended it).
inline int signalAfter(pid_t pid, std::chrono::duration<double> delay, int signal) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration_cast<std::chrono::nanoseconds>(delay);
  for (;;) {
    int status = 0;
    if (waitpid(pid, &status, WNOHANG) == pid) return exitStatus(status);
    const auto now = std::chrono::steady_clock::now();
    if (now >= deadline) break;
    std::this_thread::sleep_for(std::min<std::chrono::steady_clock::duration>(deadline - now, std::chrono::milliseconds(1)));
  }
  kill(pid, signal);
  return waitFor(pid);
}

inline std::string slurp(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

/// What a finished `undex` said: its exit status (as exitStatus) and its stdout and stderr.
struct Outcome {
  int status;
  std::string output;
};

/// Runs `undex args...` to its end, its output to `log`; returns the status and the output.
inline Outcome runUndexOutput(const std::vector<std::string>& args, const std::filesystem::path& log,
                              const ProcessOptions& options = {}) {
  const int status = runUndex(args, log, options);
  return {status, slurp(log)};
}

/// Every file under `dir` and its bytes, by its path in `dir` ("snapshots/0001.csv"), but
/// those whose path is in `except`.
inline std::map<std::string, std::string> filesUnder(const std::filesystem::path& dir,
                                                     const std::set<std::string>& except = {}) {
  std::map<std::string, std::string> files;
  for (const auto& entry : std::filesystem::recursive_directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    const std::string rel = std::filesystem::relative(entry.path(), dir).generic_string();
    if (except.count(rel) == 0) files[rel] = slurp(entry.path());
  }
  return files;
}

inline nlohmann::json summaryOf(const std::filesystem::path& dir) {
  return nlohmann::json::parse(slurp(dir / "summary.json"));
}

}  // namespace undex::testing
