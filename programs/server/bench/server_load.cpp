// A bounded mixed load against a real `setplay serve` on loopback (issue 12): parse,
// validate, format, library listing/reads/saves, preview runs streamed to the end, and a
// few slow-header clients holding connections. Prints the server's RSS before, during
// and after, and p50/p99 latency per kind of request. A program printing figures, not a
// test; it targets 127.0.0.1 only and stops by itself.
//   server_load [--seconds 300] [--clients 16] [--slow 20]
#include <httplib.h>
#include <netinet/in.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <thread>
#include <vector>

#include "serve_process.hpp"

namespace {

using Clock = std::chrono::steady_clock;
using nlohmann::json;
using setplay::bench::megabytes;
using setplay::bench::percentile;
using setplay::bench::read_file;
using setplay::bench::rss_kib;

// The clients show it (docs/api.md, "The token").
constexpr const char* load_token = "server-load-token";

class Latencies {
 public:
  void add(const std::string& kind, double ms, bool ok) {
    std::lock_guard lock(mutex_);
    values_[kind].push_back(ms);
    if (!ok) ++failures_[kind];
  }
  void print() {
    std::lock_guard lock(mutex_);
    std::vector<double> all;
    std::printf("  %-16s %9s %9s %9s %9s %9s\n", "request", "count", "failed", "p50 ms", "p99 ms", "max ms");
    for (const auto& [kind, values] : values_) {
      all.insert(all.end(), values.begin(), values.end());
      std::printf("  %-16s %9zu %9d %9.2f %9.2f %9.2f\n", kind.c_str(), values.size(), failures_[kind],
                  percentile(values, 50), percentile(values, 99), *std::max_element(values.begin(), values.end()));
    }
    int failed = 0;
    for (const auto& [kind, n] : failures_) failed += n;
    if (!all.empty()) {
      std::printf("  %-16s %9zu %9d %9.2f %9.2f %9.2f\n", "all", all.size(), failed, percentile(all, 50),
                  percentile(all, 99), *std::max_element(all.begin(), all.end()));
    }
  }
  int failures() {
    std::lock_guard lock(mutex_);
    int failed = 0;
    for (const auto& [kind, n] : failures_) failed += n;
    return failed;
  }

 private:
  std::mutex mutex_;
  std::map<std::string, std::vector<double>> values_;
  std::map<std::string, int> failures_;
};

}  // namespace

int main(int argc, char** argv) {
  int seconds = 300, clients = 16, slow = 20;
  for (int i = 1; i + 1 < argc; i += 2) {
    std::string flag = argv[i];
    int value = std::atoi(argv[i + 1]);
    if (flag == "--seconds") seconds = std::max(1, value);
    else if (flag == "--clients") clients = std::max(1, value);
    else if (flag == "--slow") slow = std::max(0, value);
    else {
      std::cerr << "usage: server_load [--seconds 300] [--clients 16] [--slow 20]\n";
      return 2;
    }
  }
  ::signal(SIGPIPE, SIG_IGN);

  // A private copy of the library: the load saves files.
  auto library = std::filesystem::temp_directory_path() / ("setplay-load-" + std::to_string(::getpid()));
  std::filesystem::create_directories(library);
  std::vector<std::string> texts;
  for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_SOURCE_DIR "/setplays")) {
    if (entry.path().extension() != ".setplay" && entry.path().string().find(".scenario.json") == std::string::npos) continue;
    std::filesystem::copy_file(entry.path(), library / entry.path().filename());
    if (entry.path().extension() == ".setplay") texts.push_back(read_file(entry.path()));
  }
  for (int c = 0; c < clients; ++c) {
    std::ofstream(library / ("load" + std::to_string(c) + ".setplay")) << texts[c % texts.size()];
  }

  setplay::bench::ServeProcess server = setplay::bench::start_serve(SETPLAY_BIN, library, SETPLAY_WEB_DIR, load_token);
  if (server.port <= 0) {
    std::cerr << "could not start " SETPLAY_BIN " serve\n";
    return 1;
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const long rss_before = rss_kib(server.pid);

  std::atomic<bool> running{true};
  std::atomic<long> rss_peak{rss_before};
  std::vector<long> rss_samples;
  std::thread sampler([&] {
    while (running) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      long rss = rss_kib(server.pid);
      rss_samples.push_back(rss);
      rss_peak = std::max(rss_peak.load(), rss);
    }
  });

  // Slow-header clients: connect, send half a request, hold it, reconnect when cut.
  std::vector<std::thread> slow_threads;
  std::atomic<long> slow_cut{0};
  for (int s = 0; s < slow; ++s) {
    slow_threads.emplace_back([&] {
      while (running) {
        int fd = ::socket(AF_INET, SOCK_STREAM, 0);
        sockaddr_in address{};
        address.sin_family = AF_INET;
        address.sin_port = htons(static_cast<uint16_t>(server.port));
        address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
        if (::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address) == 0) {
          const std::string start = "GET /api/profiles HTTP/1.1\r\nHost: 127.0.0.1\r\n";
          ::send(fd, start.data(), start.size(), MSG_NOSIGNAL);
          while (running) {
            std::this_thread::sleep_for(std::chrono::seconds(1));
            if (::send(fd, "X-Slow: 1\r\n", 11, MSG_NOSIGNAL) <= 0) {
              ++slow_cut;
              break;
            }
            char byte;
            if (::recv(fd, &byte, 1, MSG_DONTWAIT) == 0) {
              ++slow_cut;
              break;
            }
          }
        }
        ::close(fd);
      }
    });
  }

  Latencies latencies;
  const auto deadline = Clock::now() + std::chrono::seconds(seconds);
  std::vector<std::thread> workers;
  for (int c = 0; c < clients; ++c) {
    workers.emplace_back([&, c] {
      httplib::Client client("127.0.0.1", server.port);
      client.set_keep_alive(true);
      client.set_tcp_nodelay(true);
      client.set_read_timeout(30, 0);
      client.set_default_headers({{"Authorization", std::string("Bearer ") + load_token}});
      std::mt19937 random(static_cast<unsigned>(c));
      const std::string mine = "load" + std::to_string(c);
      std::string etag = "*";
      while (Clock::now() < deadline) {
        const std::string& text = texts[random() % texts.size()];
        const int pick = static_cast<int>(random() % 100);
        std::string kind;
        bool ok = false;
        const auto begin = Clock::now();
        if (pick < 30) {
          kind = "parse";
          auto res = client.Post("/api/parse", json{{"text", text}}.dump(), "application/json");
          ok = res && res->status == 200;
        } else if (pick < 45) {
          kind = "validate";
          auto res = client.Post("/api/validate", json{{"text", text}}.dump(), "application/json");
          ok = res && res->status == 200;
        } else if (pick < 60) {
          kind = "format";
          auto res = client.Post("/api/format", json{{"text", text}}.dump(), "application/json");
          ok = res && res->status == 200;
        } else if (pick < 70) {
          kind = "library list";
          auto res = client.Get("/api/library");
          ok = res && res->status == 200;
        } else if (pick < 80) {
          kind = "library read";
          auto res = client.Get("/api/library/" + mine);
          ok = res && res->status == 200;
          if (ok) etag = res->get_header_value("ETag");
        } else if (pick < 90) {
          kind = "library save";
          auto res = client.Put("/api/library/" + mine, {{"If-Match", etag}}, json{{"text", text}}.dump(),
                                "application/json");
          ok = res && res->status == 200;
          if (ok) etag = res->get_header_value("ETag");
          else etag = "*";
        } else {
          kind = "preview run";
          auto res = client.Post("/api/preview", json{{"text", text}}.dump(), "application/json");
          if (res && res->status == 200) {
            httplib::Client stream("127.0.0.1", server.port);
            stream.set_read_timeout(30, 0);
            stream.set_default_headers({{"Authorization", std::string("Bearer ") + load_token}});
            std::string received;
            auto events = stream.Get(json::parse(res->body)["events"].get<std::string>() + "?rate=0",
                                     [&](const char* data, std::size_t size) {
                                       received.append(data, size);
                                       return true;
                                     });
            ok = events && events->status == 200 && received.find("event: summary") != std::string::npos;
          }
        }
        latencies.add(kind, std::chrono::duration<double, std::milli>(Clock::now() - begin).count(), ok);
      }
    });
  }
  for (auto& worker : workers) worker.join();
  const long rss_end_of_load = rss_kib(server.pid);
  running = false;
  for (auto& thread : slow_threads) thread.join();
  sampler.join();
  std::this_thread::sleep_for(std::chrono::seconds(3));  // connections close, previews stay
  const long rss_after = rss_kib(server.pid);

  int exit_status = -1;
  server.stop(&exit_status);
  std::filesystem::remove_all(library);

  std::vector<long> during = rss_samples;
  std::sort(during.begin(), during.end());
  std::printf("setplay serve under %d s of mixed load: %d clients, %d slow-header clients, %u cores shared\n",
              seconds, clients, slow, std::thread::hardware_concurrency());
  latencies.print();
  std::printf("  server RSS: before %.1f MB, during median %.1f MB / peak %.1f MB, end of load %.1f MB, "
              "after %.1f MB\n",
              megabytes(rss_before), during.empty() ? 0.0 : megabytes(during[during.size() / 2]),
              megabytes(rss_peak), megabytes(rss_end_of_load), megabytes(rss_after));
  std::printf("  slow-header connections cut by the server: %ld; server exit status %d\n", slow_cut.load(),
              exit_status);
  return latencies.failures() == 0 ? 0 : 1;
}
