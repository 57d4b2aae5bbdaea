// POST /api/parse latency with many concurrent clients on the library's files.
// A plain program printing figures (not a test):
//   server_bench [clients] [requests-per-client] [requests-per-second-per-client]
// Two runs: closed loop (each client sends its next request as soon as the answer comes:
// saturation, throughput) and paced (each client sends at a typing rate, default 20/s:
// the latency an editor sees while 50 browsers re-parse as their users type).
#include <httplib.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>
#include <vector>

#include "setplay/server/server.hpp"

namespace {

std::vector<std::string> library_bodies() {
  std::vector<std::string> bodies;
  for (const auto& entry : std::filesystem::directory_iterator(SETPLAY_SOURCE_DIR "/setplays")) {
    if (entry.path().extension() != ".setplay") continue;
    std::ifstream in(entry.path(), std::ios::binary);
    std::ostringstream text;
    text << in.rdbuf();
    bodies.push_back(nlohmann::json{{"text", text.str()}}.dump());
  }
  return bodies;
}

double percentile(const std::vector<double>& sorted, double p) {
  if (sorted.empty()) return 0;
  std::size_t index = static_cast<std::size_t>(p / 100.0 * static_cast<double>(sorted.size() - 1) + 0.5);
  return sorted[std::min(index, sorted.size() - 1)];
}

}  // namespace

int main(int argc, char** argv) {
  const int clients = argc > 1 ? std::max(1, std::atoi(argv[1])) : 50;
  const int requests = argc > 2 ? std::max(1, std::atoi(argv[2])) : 200;
  const double paced_rate = argc > 3 ? std::max(0.1, std::atof(argv[3])) : 20.0;
  const auto bodies = library_bodies();
  if (bodies.empty()) {
    std::cerr << "no .setplay files in " SETPLAY_SOURCE_DIR "/setplays\n";
    return 1;
  }
  std::size_t total_bytes = 0;
  for (const auto& body : bodies) total_bytes += body.size();

  auto library = std::filesystem::temp_directory_path() / "setplay-server-bench";
  std::filesystem::create_directories(library);
  setplay::server::ServerOptions options;
  options.port = 0;
  options.library_dir = library;
  options.token = setplay::server::random_token();  // as `setplay serve` runs: every request shows it
  const std::string authorization = "Bearer " + options.token;
  setplay::server::EditorServer server(options);
  if (const auto bound = server.bind(); !bound) {
    std::cerr << bound.error().message << '\n';
    return 1;
  }
  server.start();
  const int port = server.port();

  auto run = [&](double rate_per_client) {
    std::vector<std::vector<double>> latencies(clients);
    std::vector<int> failures(clients, 0);
    std::vector<std::thread> threads;
    const auto started = std::chrono::steady_clock::now();
    for (int c = 0; c < clients; ++c) {
      threads.emplace_back([&, c] {
        httplib::Client client("127.0.0.1", port);
        client.set_keep_alive(true);
        client.set_tcp_nodelay(true);  // as browsers do; else Nagle adds 40 ms per request
        client.set_read_timeout(30, 0);
        client.set_default_headers({{"Authorization", authorization}});
        for (int i = 0; i < 10; ++i) client.Post("/api/parse", bodies[i % bodies.size()], "application/json");
        latencies[c].reserve(requests);
        const auto interval = rate_per_client > 0
                                  ? std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                                        std::chrono::duration<double>(1.0 / rate_per_client))
                                  : std::chrono::steady_clock::duration::zero();
        // Spread the paced clients' first sends over one interval.
        auto next = std::chrono::steady_clock::now() + interval * c / clients;
        for (int i = 0; i < requests; ++i) {
          if (rate_per_client > 0) {
            std::this_thread::sleep_until(next);
            next += interval;
          }
          const auto& body = bodies[(c + i) % bodies.size()];
          auto begin = std::chrono::steady_clock::now();
          auto res = client.Post("/api/parse", body, "application/json");
          auto end = std::chrono::steady_clock::now();
          if (!res || res->status != 200) ++failures[c];
          latencies[c].push_back(std::chrono::duration<double, std::milli>(end - begin).count());
        }
      });
    }
    for (auto& t : threads) t.join();
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    std::vector<double> all;
    int failed = 0;
    for (int c = 0; c < clients; ++c) {
      all.insert(all.end(), latencies[c].begin(), latencies[c].end());
      failed += failures[c];
    }
    std::sort(all.begin(), all.end());
    std::cout << (rate_per_client > 0 ? "paced at " + std::to_string(rate_per_client) + " requests/s per client"
                                      : std::string("closed loop"))
              << ": " << all.size() << " requests\n";
    std::cout << "  p50 " << percentile(all, 50) << " ms, p90 " << percentile(all, 90) << " ms, p99 "
              << percentile(all, 99) << " ms, max " << all.back() << " ms\n";
    std::cout << "  throughput " << static_cast<double>(all.size()) / seconds << " requests/s, failures "
              << failed << '\n';
    return failed;
  };
  std::cout << "POST /api/parse, " << clients << " concurrent keep-alive clients over " << bodies.size()
            << " library files (mean body " << total_bytes / bodies.size() << " bytes), "
            << std::thread::hardware_concurrency() << " cores (clients and server share them)\n";
  int failed = run(0);
  failed += run(paced_rate);
  server.stop();
  std::filesystem::remove_all(library);
  return failed == 0 ? 0 : 1;
}
