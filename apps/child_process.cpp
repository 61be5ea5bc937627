#include "apps/child_process.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstring>
#include <filesystem>
#include <stdexcept>
#include <thread>

extern char** environ;

namespace fprm::cli {

namespace {

/// How often a running child is polled (s): short against runs of seconds, long enough not to
/// cost CPU.
constexpr double kPollInterval = 0.02;

}  // namespace

ChildResult run_child(const std::vector<std::string>& argv, const std::string& out_file,
                      const std::string& err_file, double limit, const std::atomic<bool>* cancel) {
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 0, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 1, out_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  posix_spawn_file_actions_addopen(&actions, 2, err_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC,
                                   0644);
  std::vector<char*> args;
  for (const std::string& arg : argv) args.push_back(const_cast<char*>(arg.c_str()));
  args.push_back(nullptr);
  const auto started = std::chrono::steady_clock::now();
  pid_t pid = 0;
  const int error = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (error != 0) throw std::runtime_error("cannot run " + argv[0] + ": " + std::strerror(error));
  ChildResult result;
  const auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
  };
  int status = 0;
  rusage usage{};
  double cancelled_at = 0.0;
  for (;;) {
    const pid_t done = ::wait4(pid, &status, WNOHANG, &usage);
    if (done == pid) break;
    if (done < 0 && errno != EINTR) throw std::runtime_error("waitpid failed");
    if (!result.killed && elapsed() > limit) {
      ::kill(pid, SIGKILL);
      result.killed = true;
    }
    if (cancel && cancel->load() && !result.cancelled) {
      ::kill(pid, SIGTERM);
      result.cancelled = true;
      cancelled_at = elapsed();
    }
    if (result.cancelled && !result.killed && elapsed() > cancelled_at + kCancelGrace) {
      ::kill(pid, SIGKILL);
      result.killed = true;
    }
    std::this_thread::sleep_for(std::chrono::duration<double>(kPollInterval));
  }
  result.seconds = elapsed();
  // A signal to the whole process group (Ctrl-C) may end the child before the loop saw the flag.
  result.cancelled = result.cancelled || (cancel && cancel->load());
  const auto seconds = [](const timeval& t) { return double(t.tv_sec) + 1e-6 * double(t.tv_usec); };
  result.cpu_seconds = seconds(usage.ru_utime) + seconds(usage.ru_stime);
  if (WIFEXITED(status)) result.exit_code = WEXITSTATUS(status);
  if (WIFSIGNALED(status)) result.signal = WTERMSIG(status);
  return result;
}

std::string own_executable() { return std::filesystem::read_symlink("/proc/self/exe").string(); }

}  // namespace fprm::cli
