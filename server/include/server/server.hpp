// The editor's HTTP server (docs/api.md): the JSON API over core and preview_sim, the
// setplay library on disk, previews and library changes as Server-Sent Events, and the
// static web/ files. The HTTP library stays behind this header.
#pragma once

#include <chrono>
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>

namespace setplay::server {

struct ServerOptions {
  std::string host = "127.0.0.1";  // loopback unless asked otherwise
  int port = 8080;                  // 0: any free port (see EditorServer::port())
  std::filesystem::path library_dir;  // the *.setplay files GET/PUT /api/library serve
  std::filesystem::path web_dir;      // static files; empty: none
  std::chrono::milliseconds library_poll_interval{250};
  std::chrono::milliseconds keep_alive_interval{15000};  // SSE comment lines
  std::chrono::milliseconds preview_expiry{10 * 60 * 1000};
  // Every open SSE stream holds a worker: 50 streams plus ordinary requests need room.
  std::size_t worker_threads = 128;
  std::size_t max_body_bytes = 8u << 20;
};

class EditorServer {
 public:
  explicit EditorServer(ServerOptions options);
  ~EditorServer();  // stops and joins whatever is still running
  EditorServer(const EditorServer&) = delete;
  EditorServer& operator=(const EditorServer&) = delete;

  // Binds the listening socket; false with a reason in `error`.
  bool bind(std::string& error);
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
