#include "connection_guard.hpp"

#include <arpa/inet.h>
#include <dirent.h>
#include <netdb.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdlib>

namespace setplay::server {

StreamLimiter::StreamLimiter(std::size_t max_total, std::size_t max_per_client)
    : max_total_(max_total), max_per_client_(max_per_client) {}

StreamLimiter::Ticket StreamLimiter::try_open(const std::string& client) {
  {
    std::lock_guard lock(mutex_);
    std::size_t& mine = per_client_[client];
    if (total_ >= max_total_ || mine >= max_per_client_) {
      if (mine == 0) per_client_.erase(client);
      return nullptr;
    }
    ++mine;
    ++total_;
  }
  return Ticket(this, [client](StreamLimiter* limiter) { limiter->close(client); });
}

void StreamLimiter::close(const std::string& client) {
  std::lock_guard lock(mutex_);
  --total_;
  auto it = per_client_.find(client);
  if (it != per_client_.end() && --it->second == 0) per_client_.erase(it);
}

std::size_t StreamLimiter::open_streams() const {
  std::lock_guard lock(mutex_);
  return total_;
}

// ------------------------------------------------------------------------- worker pool

WorkerPool::WorkerPool(std::size_t max_threads) : max_threads_(std::max<std::size_t>(max_threads, 1)) {}

WorkerPool::~WorkerPool() { shutdown(); }

void WorkerPool::enqueue(std::function<void()> task) {
  std::lock_guard lock(mutex_);
  tasks_.push_back(std::move(task));
  // A thread is started only when none is idle: the pool grows with the load it has seen.
  if (idle_ < tasks_.size() && threads_.size() < max_threads_ && !stopping_) {
    threads_.emplace_back([this] { work(); });
  }
  wake_.notify_one();
}

void WorkerPool::shutdown() {
  std::vector<std::thread> threads;
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    threads.swap(threads_);
  }
  wake_.notify_all();
  for (auto& thread : threads) thread.join();
}

std::size_t WorkerPool::threads() const {
  std::lock_guard lock(mutex_);
  return threads_.size();
}

void WorkerPool::work() {
  std::unique_lock lock(mutex_);
  while (true) {
    ++idle_;
    wake_.wait(lock, [this] { return stopping_ || !tasks_.empty(); });
    --idle_;
    if (tasks_.empty()) return;  // stopping, and nothing left to run
    auto task = std::move(tasks_.front());
    tasks_.pop_front();
    lock.unlock();
    task();
    lock.lock();
  }
}

// ------------------------------------------------------------------- connection watchdog

namespace {

std::string numeric_address(const sockaddr_storage& address, socklen_t length, int& port) {
  char host[NI_MAXHOST];
  char service[NI_MAXSERV];
  if (::getnameinfo(reinterpret_cast<const sockaddr*>(&address), length, host, sizeof host, service,
                    sizeof service, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    return {};
  }
  port = std::atoi(service);
  return host;
}

// Calls `visit(fd, inode, peer)` for each accepted socket of the server on `port`: connected,
// with `port` as its local port. The descriptors are the process's, read from /proc.
template <class Visit>
void for_each_server_socket(int port, Visit visit) {
  DIR* fds = ::opendir("/proc/self/fd");
  if (!fds) return;
  const int own = ::dirfd(fds);
  while (dirent* entry = ::readdir(fds)) {
    char* end = nullptr;
    long fd = std::strtol(entry->d_name, &end, 10);
    if (*end != '\0' || entry->d_name[0] == '\0' || fd == own) continue;
    struct stat st {};
    if (::fstat(static_cast<int>(fd), &st) != 0 || !S_ISSOCK(st.st_mode)) continue;
    sockaddr_storage local{}, remote{};
    socklen_t local_length = sizeof local, remote_length = sizeof remote;
    if (::getsockname(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&local), &local_length) != 0) continue;
    if (local.ss_family != AF_INET && local.ss_family != AF_INET6) continue;
    int local_port = 0;
    numeric_address(local, local_length, local_port);
    if (local_port != port) continue;
    if (::getpeername(static_cast<int>(fd), reinterpret_cast<sockaddr*>(&remote), &remote_length) != 0) continue;
    int peer_port = 0;
    std::string address = numeric_address(remote, remote_length, peer_port);
    if (address.empty()) continue;
    visit(static_cast<int>(fd), static_cast<std::uint64_t>(st.st_ino), address + ":" + std::to_string(peer_port));
  }
  ::closedir(fds);
}

}  // namespace

ConnectionWatchdog::ConnectionWatchdog(ConnectionLimits limits) : limits_(limits) {}

ConnectionWatchdog::~ConnectionWatchdog() { stop(); }

void ConnectionWatchdog::start(int listening_port) {
  std::lock_guard lock(mutex_);
  port_ = listening_port;
  stopping_ = false;
  if (!thread_.joinable()) thread_ = std::thread([this] { loop(); });
}

void ConnectionWatchdog::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
  }
  wake_.notify_all();
  if (thread_.joinable()) thread_.join();
}

void ConnectionWatchdog::headers_read(const std::string& peer) {
  std::lock_guard lock(mutex_);
  peers_[peer] = PeerState{true, std::chrono::steady_clock::now()};
}

void ConnectionWatchdog::response_written(const std::string& peer) {
  std::lock_guard lock(mutex_);
  peers_[peer] = PeerState{false, std::chrono::steady_clock::now()};
}

void ConnectionWatchdog::close_connection(const std::string& peer) {
  int port;
  {
    std::lock_guard lock(mutex_);
    port = port_;
  }
  if (port <= 0) return;
  for_each_server_socket(port, [&](int fd, std::uint64_t, const std::string& socket_peer) {
    if (socket_peer == peer) ::shutdown(fd, SHUT_RDWR);
  });
}

std::size_t ConnectionWatchdog::open_connections() const {
  std::lock_guard lock(mutex_);
  return connections_.size();
}

std::uint64_t ConnectionWatchdog::connections_cut() const {
  std::lock_guard lock(mutex_);
  return cut_;
}

void ConnectionWatchdog::loop() {
  std::unique_lock lock(mutex_);
  while (!stopping_) {
    wake_.wait_for(lock, limits_.scan_interval, [this] { return stopping_; });
    if (stopping_) break;
    lock.unlock();
    scan_now();
    lock.lock();
  }
}

void ConnectionWatchdog::scan_now() { scan(false); }

void ConnectionWatchdog::cut_all_waiting() { scan(true); }

void ConnectionWatchdog::scan(bool cut_all_waiting) {
  const auto now = std::chrono::steady_clock::now();
  int port;
  {
    std::lock_guard lock(mutex_);
    port = port_;
  }
  if (port <= 0) return;

  // The accepted sockets of this server: connected, with our port as their local port.
  struct Seen {
    int fd;
    std::string peer;
  };
  std::map<std::uint64_t, Seen> seen;
  for_each_server_socket(port, [&](int fd, std::uint64_t inode, std::string peer) {
    seen[inode] = Seen{fd, std::move(peer)};
  });

  std::vector<std::pair<int, std::uint64_t>> to_cut;  // (fd, inode)
  {
    std::lock_guard lock(mutex_);
    for (auto it = connections_.begin(); it != connections_.end();) {
      it = seen.count(it->first) ? std::next(it) : connections_.erase(it);
    }
    for (const auto& [inode, socket] : seen) {
      auto [it, added] = connections_.try_emplace(inode, Connection{socket.fd, socket.peer, now});
      if (!added) it->second.fd = socket.fd;
    }
    // Forget peers whose connection is gone (a request may report before the first scan sees it).
    std::map<std::string, int> live;
    for (const auto& [inode, connection] : connections_) live[connection.peer]++;
    for (auto it = peers_.begin(); it != peers_.end();) {
      const bool stale = !live.count(it->first) && now - it->second.since > std::chrono::seconds(30);
      it = stale ? peers_.erase(it) : std::next(it);
    }

    // Waiting: no request being handled. How long since accept or since the last response.
    struct Waiting {
      std::chrono::steady_clock::time_point since;
      int fd;
      std::uint64_t inode;
    };
    std::vector<Waiting> waiting;
    for (const auto& [inode, connection] : connections_) {
      auto since = connection.first_seen;
      if (auto peer = peers_.find(connection.peer); peer != peers_.end()) {
        if (peer->second.in_handler) continue;
        since = std::max(since, peer->second.since);
      }
      waiting.push_back({since, connection.fd, inode});
    }
    std::sort(waiting.begin(), waiting.end(), [](const Waiting& a, const Waiting& b) { return a.since < b.since; });
    std::size_t open = connections_.size();
    for (const auto& w : waiting) {
      const bool too_slow = cut_all_waiting || now - w.since > limits_.header_timeout;
      const bool over_cap = open > limits_.max_connections;
      if (!too_slow && !over_cap) continue;
      to_cut.push_back({w.fd, w.inode});
      --open;
    }
  }
  for (const auto& [fd, inode] : to_cut) {
    // The fd may have been closed and reused since the scan: cut only the same socket.
    struct stat st {};
    if (::fstat(fd, &st) != 0 || static_cast<std::uint64_t>(st.st_ino) != inode) continue;
    // shutdown, not close: the worker still owns the descriptor and closes it when its read fails.
    if (::shutdown(fd, SHUT_RDWR) == 0) {
      std::lock_guard lock(mutex_);
      ++cut_;
      connections_.erase(inode);
    }
  }
}

}  // namespace setplay::server
