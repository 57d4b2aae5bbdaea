// Keeps slow and greedy clients from starving the server (docs/api.md, "Limits").
//
// httplib serves one connection per worker thread and lets a client take as long as it
// likes over its request headers, as long as each byte comes within the read timeout.
// Two pieces answer that without touching httplib:
// - WorkerPool: the workers, started on demand up to a maximum well above the connection
//   cap, so that slow clients and open streams do not take the last worker.
// - ConnectionWatchdog: looks at the server's accepted sockets a few times a second and
//   shuts down those that have waited too long for a request's headers (a slow sender,
//   or an idle connection beyond the cap). A connection inside a handler (a parse, an
//   event stream) is never cut here. Routes report "headers read" and "response written"
//   by the peer address, which is how a socket is matched to its request.
#pragma once

#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

namespace setplay::server {

class WorkerPool {
 public:
  explicit WorkerPool(std::size_t max_threads);
  ~WorkerPool();
  WorkerPool(const WorkerPool&) = delete;
  WorkerPool& operator=(const WorkerPool&) = delete;

  void enqueue(std::function<void()> task);
  void shutdown();  // runs what is queued, then joins every thread
  std::size_t threads() const;

 private:
  void work();

  std::size_t max_threads_;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  std::deque<std::function<void()>> tasks_;
  std::vector<std::thread> threads_;
  std::size_t idle_ = 0;
  bool stopping_ = false;
};

// Caps the open event streams, in all and per client address, so that streams never take
// the workers that ordinary requests need (one client held 600 streams, more than the
// workers, and every other request failed).
class StreamLimiter {
 public:
  StreamLimiter(std::size_t max_total, std::size_t max_per_client);
  // Held for as long as the stream is open; nullptr when a cap is reached.
  using Ticket = std::shared_ptr<void>;
  Ticket try_open(const std::string& client);
  std::size_t open_streams() const;
  std::size_t max_total() const { return max_total_; }
  std::size_t max_per_client() const { return max_per_client_; }

 private:
  void close(const std::string& client);
  std::size_t max_total_, max_per_client_;
  mutable std::mutex mutex_;
  std::size_t total_ = 0;
  std::map<std::string, std::size_t> per_client_;
};

struct ConnectionLimits {
  std::chrono::milliseconds header_timeout{10000};  // accept or last response -> headers read
  std::size_t max_connections = 448;                // waiting connections beyond: cut, oldest first
  std::chrono::milliseconds scan_interval{200};
};

class ConnectionWatchdog {
 public:
  explicit ConnectionWatchdog(ConnectionLimits limits);
  ~ConnectionWatchdog();

  void start(int listening_port);
  void stop();

  // From the server's hooks; `peer` is "ADDRESS:PORT" of the client.
  void headers_read(const std::string& peer);
  void response_written(const std::string& peer);
  // Ends a connection whose response is written but whose request body was left unread:
  // httplib would otherwise parse the rest of the body as the next request, and read it all.
  void close_connection(const std::string& peer);

  void scan_now();  // one look at the sockets (the thread calls it; tests may too)
  // Shuts down every connection that is not inside a handler: on stop, so that the
  // workers waiting for slow or idle clients return at once instead of at their timeout.
  void cut_all_waiting();
  std::size_t open_connections() const;
  std::uint64_t connections_cut() const;

 private:
  struct Connection {
    int fd = -1;
    std::string peer;
    std::chrono::steady_clock::time_point first_seen;
  };
  struct PeerState {
    bool in_handler = false;
    std::chrono::steady_clock::time_point since;
  };
  void loop();
  void scan(bool cut_all_waiting);

  ConnectionLimits limits_;
  int port_ = -1;
  mutable std::mutex mutex_;
  std::condition_variable wake_;
  bool stopping_ = false;
  std::map<std::uint64_t, Connection> connections_;  // by socket inode
  std::map<std::string, PeerState> peers_;
  std::uint64_t cut_ = 0;
  std::thread thread_;
};

}  // namespace setplay::server
