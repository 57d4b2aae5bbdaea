// Issue 23's benchmark: the server's RSS under the attacks of the new tests (100 slow
// readers of an 8 MiB file, 600 event streams held) and /api/parse latency with the
// token check, for this build and an earlier one side by side, in the same run. A
// program printing figures, not a test; loopback only.
//   security_bench [--before PREFIX] [--parses 2000]
// PREFIX holds an earlier build's bin/setplay and share/setplay/web (e.g. a copy of main's
// build of 7fa681b); without it only this build is measured.
#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/resource.h>
#include <sys/socket.h>

#include <chrono>
#include <iostream>
#include <tuple>
#include <nlohmann/json.hpp>
#include <thread>

#include "raw_socket.hpp"
#include "serve_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using setplay::server::testing::connect_raw;
using setplay::server::testing::read_response_head;
using setplay::bench::megabytes;
using setplay::bench::percentile;
using setplay::bench::rss_kib;

constexpr const char* bench_token = "security-bench-token";

struct Figures {
  double idle_mb = 0;
  double parse_p50 = 0, parse_p99 = 0, parse_mean = 0;
  int parse_failed = 0;
  double readers_mb = 0;
  int readers_answered = 0;
  double streams_mb = 0;
  int streams_open = 0;
  int normal_answered = 0;
  double normal_max_ms = 0;
  int after_answered = 0;
};

// `count` connections that send `request` and then read nothing more.
std::vector<int> hold(int port, const std::string& request, int count, int& answered_200) {
  std::vector<int> fds;
  for (int i = 0; i < count; ++i) {
    const int fd = connect_raw(port, 4096);
    if (fd < 0) break;
    ::send(fd, request.data(), request.size(), MSG_NOSIGNAL);
    fds.push_back(fd);
  }
  answered_200 = 0;
  for (int fd : fds) answered_200 += read_response_head(fd, std::chrono::seconds(2)).rfind("HTTP/1.1 200", 0) == 0;
  return fds;
}

// 20 ordinary requests, each given 1 s: how many were answered, the slowest.
std::pair<int, double> ordinary_requests(int port) {
  int answered = 0;
  double slowest = 0;
  for (int i = 0; i < 20; ++i) {
    httplib::Client client("127.0.0.1", port);
    client.set_connection_timeout(1, 0);
    client.set_read_timeout(1, 0);
    client.set_default_headers({{"Authorization", std::string("Bearer ") + bench_token}});
    const auto begin = Clock::now();
    auto res = client.Get("/api/profiles");
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - begin).count();
    if (res && res->status == 200) ++answered;
    slowest = std::max(slowest, ms);
  }
  return {answered, slowest};
}

Figures measure(const std::string& setplay, const std::string& web, int parses) {
  Figures f;
  auto library = std::filesystem::temp_directory_path() / ("setplay-security-bench-" + std::to_string(::getpid()));
  std::filesystem::create_directories(library);
  std::string large(8u << 20, ' ');
  for (std::size_t i = 0; i + 1 < large.size(); i += 64) large[i] = ';';
  std::ofstream(library / "large.setplay", std::ios::binary) << large;
  const std::string corner = setplay::bench::read_file(SETPLAY_SOURCE_DIR "/setplays/thesis_corner.setplay");
  std::ofstream(library / "corner.setplay", std::ios::binary) << corner;

  // Each phase on a fresh server: memory a phase leaves behind is not the next one's.
  auto start = [&] {
    setplay::bench::ServeProcess server = setplay::bench::start_serve(setplay, library, web, bench_token);
    if (server.port <= 0) {
      std::cerr << "could not start " << setplay << " serve\n";
      std::exit(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    return server;
  };
  const std::string auth = std::string("Authorization: Bearer ") + bench_token + "\r\n";

  // /api/parse, one keep-alive client showing the token (the check runs on every request).
  {
    setplay::bench::ServeProcess server = start();
    f.idle_mb = megabytes(rss_kib(server.pid));
    httplib::Client client("127.0.0.1", server.port);
    client.set_keep_alive(true);
    client.set_tcp_nodelay(true);
    client.set_default_headers({{"Authorization", std::string("Bearer ") + bench_token}});
    const std::string body = nlohmann::json{{"text", corner}}.dump();
    for (int i = 0; i < 50; ++i) client.Post("/api/parse", body, "application/json");
    std::vector<double> ms;
    for (int i = 0; i < parses; ++i) {
      const auto begin = Clock::now();
      auto res = client.Post("/api/parse", body, "application/json");
      ms.push_back(std::chrono::duration<double, std::milli>(Clock::now() - begin).count());
      if (!res || res->status != 200) ++f.parse_failed;
    }
    f.parse_p50 = percentile(ms, 50);
    f.parse_p99 = percentile(ms, 99);
    double sum = 0;
    for (double v : ms) sum += v;
    f.parse_mean = sum / static_cast<double>(ms.size());
    server.stop();
  }
  {
    setplay::bench::ServeProcess server = start();
    const std::string host = "Host: 127.0.0.1:" + std::to_string(server.port) + "\r\n";
    auto readers = hold(server.port, "GET /api/library/large HTTP/1.1\r\n" + host + auth + "\r\n", 100,
                        f.readers_answered);
    std::this_thread::sleep_for(std::chrono::seconds(1));
    f.readers_mb = megabytes(rss_kib(server.pid));
    for (int fd : readers) ::close(fd);
    server.stop();
  }
  {
    setplay::bench::ServeProcess server = start();
    const std::string host = "Host: 127.0.0.1:" + std::to_string(server.port) + "\r\n";
    auto streams = hold(server.port, "GET /api/library/events HTTP/1.1\r\n" + host + auth + "\r\n", 600,
                        f.streams_open);
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    f.streams_mb = megabytes(rss_kib(server.pid));
    std::tie(f.normal_answered, f.normal_max_ms) = ordinary_requests(server.port);
    for (int fd : streams) ::close(fd);
    f.after_answered = ordinary_requests(server.port).first;
    server.stop();
  }
  std::filesystem::remove_all(library);
  return f;
}

}  // namespace

int main(int argc, char** argv) {
  std::string before;
  int parses = 2000;
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string flag = argv[i];
    if (flag == "--before") before = argv[i + 1];
    else if (flag == "--parses") parses = std::max(10, std::atoi(argv[i + 1]));
    else {
      std::cerr << "usage: security_bench [--before PREFIX] [--parses 2000]\n";
      return 2;
    }
  }
  ::signal(SIGPIPE, SIG_IGN);
  rlimit limit{};
  ::getrlimit(RLIMIT_NOFILE, &limit);
  limit.rlim_cur = limit.rlim_max;
  ::setrlimit(RLIMIT_NOFILE, &limit);

  std::vector<std::pair<std::string, Figures>> runs;
  if (!before.empty()) {
    runs.emplace_back("before (" + before + ")",
                      measure(before + "/bin/setplay", before + "/share/setplay/web", parses));
  }
  runs.emplace_back("this build", measure(SETPLAY_BIN, SETPLAY_WEB_DIR, parses));

  std::printf("issue 23: the server under the new tests, %u cores shared by client and server\n",
              std::thread::hardware_concurrency());
  std::printf("  %-52s", "");
  for (const auto& [name, f] : runs) std::printf(" %28s", name.substr(0, 28).c_str());
  std::printf("\n");
  auto row = [&](const char* label, auto value) {
    std::printf("  %-52s", label);
    for (const auto& run : runs) std::printf(" %28s", value(run.second).c_str());
    std::printf("\n");
  };
  auto fixed = [](double v, const char* unit) {
    char text[64];
    std::snprintf(text, sizeof text, "%.3f %s", v, unit);
    return std::string(text);
  };
  auto mb = [](double v) {
    char text[64];
    std::snprintf(text, sizeof text, "%.1f MB", v);
    return std::string(text);
  };
  row("RSS idle", [&](const Figures& f) { return mb(f.idle_mb); });
  row("POST /api/parse p50 (one keep-alive client, token)", [&](const Figures& f) { return fixed(f.parse_p50, "ms"); });
  row("POST /api/parse p99", [&](const Figures& f) { return fixed(f.parse_p99, "ms"); });
  row("POST /api/parse mean", [&](const Figures& f) { return fixed(f.parse_mean, "ms"); });
  row("POST /api/parse failed", [&](const Figures& f) { return std::to_string(f.parse_failed); });
  row("RSS with 100 slow readers of an 8 MiB file", [&](const Figures& f) { return mb(f.readers_mb); });
  row("  slow readers answered 200", [&](const Figures& f) { return std::to_string(f.readers_answered); });
  row("RSS with 600 library event streams held", [&](const Figures& f) { return mb(f.streams_mb); });
  row("  streams opened (200)", [&](const Figures& f) { return std::to_string(f.streams_open); });
  row("  ordinary requests answered within 1 s, of 20", [&](const Figures& f) { return std::to_string(f.normal_answered); });
  row("  slowest of them", [&](const Figures& f) { return fixed(f.normal_max_ms, "ms"); });
  row("  answered within 1 s after the streams closed, of 20",
      [&](const Figures& f) { return std::to_string(f.after_answered); });
  return 0;
}
