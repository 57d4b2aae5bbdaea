// The editor's HTTP server (docs/api.md): the JSON API over core and preview, the
// setplay library on disk, previews and library changes as Server-Sent Events, and the
// static programs/web/ files. The HTTP library stays behind this header.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

#include "setplay/support/result.hpp"

namespace setplay::server {

struct ServerOptions {
  std::string host = "127.0.0.1";  // loopback unless asked otherwise
  int port = 8080;                  // 0: any free port (see EditorServer::port())
  std::filesystem::path library_dir;  // the *.setplay files GET/PUT /api/library serve
  std::filesystem::path web_dir;      // static files; empty: none
  // Every /api request must show this token (docs/api.md, "The token"); empty: no check,
  // which bind() refuses unless `host` is a loopback address.
  std::string token;
  // Our setplay-helios-player, for previews of a trial run for real in rcssserver
  // (docs/rcss.md; it finds rcssserver and helios-base as `setplay eval --engine
  // rcssserver` does); empty: none.
  std::filesystem::path rcss_player;
  // Only used where inotify is unavailable: the library watcher polls then.
  std::chrono::milliseconds library_poll_interval{250};
  std::chrono::milliseconds keep_alive_interval{15000};  // SSE comment lines
  // Prepared previews (docs/api.md): dropped this long after their last use, and the
  // oldest go first once the kept requests exceed max_preview_bytes.
  std::chrono::milliseconds preview_expiry{2 * 60 * 1000};
  std::size_t max_preview_bytes = 32u << 20;
  // Evaluations (POST /api/eval) run one at a time; beyond this many waiting: 429.
  std::size_t max_waiting_evals = 4;
  // An evaluation nobody follows (no stream opened on it, no GET of its state) this long
  // after its POST or its last GET is cancelled.
  std::chrono::milliseconds eval_follow_timeout{5000};
  // Every connection and every open SSE stream holds a worker; workers start on demand up
  // to this many: max_streams for streams, max_connections for connections waiting for a
  // request, and the rest (64) in reserve for requests being answered.
  std::size_t worker_threads = 512;
  // Open event streams (library, preview, evaluation) in all and per client address;
  // beyond them a stream is refused with 429 (a browser holds at most 6 per server).
  std::size_t max_streams = 128;
  std::size_t max_streams_per_client = 64;
  // Connections waiting for a request beyond this are cut, the longest-waiting first.
  std::size_t max_connections = 320;
  std::size_t max_body_bytes = 8u << 20;
  // A request's headers must arrive within header_timeout of the connection's accept (or
  // of its previous response), its body within body_timeout; a single read or write
  // waits at most io_timeout.
  std::chrono::milliseconds header_timeout{10000};
  std::chrono::milliseconds body_timeout{30000};
  std::chrono::seconds io_timeout{5};
};

// A fresh random token: 48 hex digits from getrandom(2), as Jupyter's.
std::string random_token();

class EditorServer {
 public:
  explicit EditorServer(ServerOptions options);
  ~EditorServer();  // stops and joins whatever is still running
  EditorServer(const EditorServer&) = delete;
  EditorServer& operator=(const EditorServer&) = delete;

  // Binds the listening socket; a Failure says why not.
  Result<void> bind();
  int port() const;  // the bound port, once bind() succeeded

  void run();    // serves until stop(); bind() first
  void start();  // run() on a background thread, joined by stop()
  // Ends open streams, stops listening, joins. Safe from any thread, more than once.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace setplay::server
