#include "rcss_process.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <mutex>
#include <set>
#include <thread>

#include "setplay/eval/rcss.hpp"

extern char** environ;

namespace setplay::eval::rcss {
namespace {

std::mutex& registry_mutex() {
  static std::mutex mutex;
  return mutex;
}
std::set<pid_t>& registry() {
  static std::set<pid_t> pids;
  return pids;
}

void forget(pid_t pid) {
  const std::lock_guard lock(registry_mutex());
  registry().erase(pid);
}

}  // namespace

std::optional<pid_t> spawn(const std::vector<std::string>& argv, const std::filesystem::path& cwd,
                           const std::filesystem::path& log, const std::string& library_path, std::string& error) {
  std::vector<char*> args;
  for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  // The environment, with our LD_LIBRARY_PATH in front of any there is.
  std::vector<std::string> env_text;
  std::string old_path;
  for (char** e = environ; *e; ++e) {
    if (std::strncmp(*e, "LD_LIBRARY_PATH=", 16) == 0) old_path = *e + 16;
    else env_text.emplace_back(*e);
  }
  env_text.push_back("LD_LIBRARY_PATH=" + library_path + (old_path.empty() ? "" : ":" + old_path));
  std::vector<char*> env;
  for (std::string& e : env_text) env.push_back(e.data());
  env.push_back(nullptr);

  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDIN_FILENO, "/dev/null", O_RDONLY, 0);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  posix_spawn_file_actions_addchdir_np(&actions, cwd.c_str());
  pid_t pid = 0;
  int rc = 0;
  {
    // Registered under the lock, so that stop_all() never misses a process just started.
    const std::lock_guard lock(registry_mutex());
    rc = posix_spawn(&pid, args[0], &actions, nullptr, args.data(), env.data());
    if (rc == 0) registry().insert(pid);
  }
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    error = argv[0] + ": cannot start: " + std::strerror(rc);
    return std::nullopt;
  }
  return pid;
}

bool running(pid_t pid, int* status) {
  int s = 0;
  const pid_t r = waitpid(pid, &s, WNOHANG);
  if (r == 0) return true;
  if (r == pid) {
    if (status) *status = s;
    forget(pid);
  }
  return false;
}

void stop(pid_t pid, int first_signal, double grace_seconds) {
  if (!running(pid)) return;
  kill(pid, first_signal);
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(grace_seconds);
  while (std::chrono::steady_clock::now() < until) {
    if (!running(pid)) return;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  forget(pid);
}

std::string describe_status(int status) {
  if (WIFEXITED(status)) return "exited with status " + std::to_string(WEXITSTATUS(status));
  if (WIFSIGNALED(status))
    return "killed by signal " + std::to_string(WTERMSIG(status)) + " (" + strsignal(WTERMSIG(status)) + ")";
  return "ended (status " + std::to_string(status) + ")";
}

void stop_all() {
  std::set<pid_t> pids;
  {
    const std::lock_guard lock(registry_mutex());
    pids = registry();
  }
  for (pid_t pid : pids) kill(pid, SIGTERM);
  for (pid_t pid : pids) stop(pid, SIGTERM, 1.0);
}

}  // namespace setplay::eval::rcss
