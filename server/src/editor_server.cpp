#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <thread>

#include "routes.hpp"
#include "server/server.hpp"

namespace setplay::server {

struct EditorServer::Impl {
  explicit Impl(ServerOptions options) : context(std::move(options)) {}

  ServerContext context;
  httplib::Server http;
  int bound_port = -1;
  int listen_socket = -1;
  std::atomic<bool> run_entered{false};
  std::atomic<bool> run_exited{false};
  std::mutex stop_mutex;
  std::thread thread;
};

EditorServer::EditorServer(ServerOptions options) : impl_(std::make_unique<Impl>(std::move(options))) {
  auto& http = impl_->http;
  const std::size_t workers = std::max<std::size_t>(impl_->context.options.worker_threads, 4);
  http.new_task_queue = [workers] { return new httplib::ThreadPool(workers); };
  http.set_payload_max_length(impl_->context.options.max_body_bytes);
  http.set_tcp_nodelay(true);
  http.set_keep_alive_max_count(10000);
  http.set_keep_alive_timeout(3);
  // httplib listens with a backlog of 5: a burst of connections (50 browsers reconnecting
  // their streams) overflows it and clients see failed writes. Note the socket to widen it.
  http.set_socket_options([impl = impl_.get()](socket_t sock) {
    int yes = 1;
    ::setsockopt(sock, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    impl->listen_socket = sock;
  });
  register_routes(http, impl_->context);
}

EditorServer::~EditorServer() { stop(); }

bool EditorServer::bind(std::string& error) {
  const auto& options = impl_->context.options;
  std::error_code fs_error;
  if (!std::filesystem::is_directory(options.library_dir, fs_error)) {
    error = "library folder " + options.library_dir.string() + " does not exist";
    return false;
  }
  int port = options.port;
  if (port == 0) {
    port = impl_->http.bind_to_any_port(options.host);
  } else if (!impl_->http.bind_to_port(options.host, port)) {
    port = -1;
  }
  if (port <= 0) {
    error = "cannot listen on " + options.host + ":" + std::to_string(options.port) +
            " (address in use, or not a local address?)";
    return false;
  }
  impl_->bound_port = port;
  if (impl_->listen_socket >= 0) ::listen(impl_->listen_socket, 1024);  // Linux: updates the backlog
  return true;
}

int EditorServer::port() const { return impl_->bound_port; }

void EditorServer::run() {
  // Entered before `stopping` is read, so that stop() either sees us or we see it.
  impl_->run_entered = true;
  if (impl_->bound_port <= 0 || impl_->context.stopping) {
    impl_->run_exited = true;
    return;
  }
  impl_->context.watcher.start();
  impl_->http.listen_after_bind();
  impl_->context.watcher.stop();
  impl_->run_exited = true;
}

void EditorServer::start() {
  std::lock_guard lock(impl_->stop_mutex);
  if (!impl_->thread.joinable()) impl_->thread = std::thread([this] { run(); });
}

void EditorServer::stop() {
  std::lock_guard lock(impl_->stop_mutex);
  impl_->context.stopping = true;
  impl_->context.watcher.stop();  // wakes the library streams, which see `stopping`
  if (impl_->run_entered) {
    // listen_after_bind() may not have set is_running yet, and a stop() before that is lost.
    while (!impl_->run_exited && !impl_->http.is_running()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    impl_->http.stop();
  }
  if (impl_->thread.joinable() && impl_->thread.get_id() != std::this_thread::get_id()) impl_->thread.join();
}

}  // namespace setplay::server
