// What the benchmarks that drive a real `setplay serve` child share: starting it on a
// library, its RSS, and percentiles. Loopback only.
#pragma once

#include <signal.h>
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace setplay::bench {

// RSS in KiB as megabytes for the report (a KiB count fits a double exactly).
inline double megabytes(long kib) { return static_cast<double>(kib) / 1024.0; }

inline std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

inline long rss_kib(pid_t pid) {
  std::ifstream status("/proc/" + std::to_string(pid) + "/status");
  for (std::string line; std::getline(status, line);) {
    if (line.rfind("VmRSS:", 0) == 0) return std::atol(line.c_str() + 6);
  }
  return -1;
}

inline double percentile(std::vector<double> values, double p) {
  if (values.empty()) return 0;
  std::sort(values.begin(), values.end());
  auto index = static_cast<std::size_t>(p / 100.0 * static_cast<double>(values.size() - 1) + 0.5);
  return values[std::min(index, values.size() - 1)];
}

struct ServeProcess {
  pid_t pid = -1;
  int port = -1;
  void stop(int* exit_status = nullptr) {
    if (pid <= 0) return;
    ::kill(pid, SIGTERM);
    int status = 0;
    ::waitpid(pid, &status, 0);
    if (exit_status) *exit_status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    pid = -1;
  }
};

// Starts `SETPLAY serve --host 127.0.0.1 --port 0` on `library` with SETPLAY_TOKEN=token
// (a build from before the token ignores it) and reads the port of the address it prints
// ("Setplay editor: http://127.0.0.1:PORT/?token=T").
inline ServeProcess start_serve(const std::string& setplay, const std::filesystem::path& library,
                                const std::string& web, const std::string& token) {
  int out[2];
  if (::pipe(out) != 0) return {};
  ServeProcess server;
  server.pid = ::fork();
  if (server.pid == 0) {
    ::dup2(out[1], STDOUT_FILENO);
    if (!std::freopen("/dev/null", "w", stderr)) ::_exit(127);  // its banner would interleave with the figures
    ::close(out[0]);
    ::close(out[1]);
    const std::string lib = library.string();
    ::setenv("SETPLAY_TOKEN", token.c_str(), 1);
    ::execl(setplay.c_str(), setplay.c_str(), "serve", "--host", "127.0.0.1", "--port", "0", "--library", lib.c_str(),
            "--web", web.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  std::string text;
  char buffer[256];
  while (text.find('\n') == std::string::npos) {
    ssize_t n = ::read(out[0], buffer, sizeof buffer);
    if (n <= 0) break;
    text.append(buffer, static_cast<std::size_t>(n));
  }
  ::close(out[0]);
  auto colon = text.find(':', text.find("//"));
  if (colon != std::string::npos) server.port = std::atoi(text.c_str() + colon + 1);
  return server;
}

}  // namespace setplay::bench
