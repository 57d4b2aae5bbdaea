#include <httplib.h>
#include <sys/socket.h>

#include <atomic>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

#include "connection_guard.hpp"
#include "request_guard.hpp"
#include "routes.hpp"
#include "setplay/server/server.hpp"

namespace setplay::server {

namespace {

// httplib's task queue over our WorkerPool (threads on demand, up to a maximum).
class PoolTaskQueue : public httplib::TaskQueue {
 public:
  explicit PoolTaskQueue(std::size_t max_threads) : pool_(max_threads) {}
  void enqueue(std::function<void()> fn) override { pool_.enqueue(std::move(fn)); }
  void shutdown() override { pool_.shutdown(); }

 private:
  WorkerPool pool_;
};

std::optional<std::string_view> header(const httplib::Request& req, const char* name) {
  auto it = req.headers.find(name);
  if (it == req.headers.end()) return std::nullopt;
  return std::string_view(it->second);
}

// Scripts: our bundle only (no inline script, no eval). Styles: CodeMirror sets element
// styles from script. Images: the favicon and figures are data: and blob: URLs.
constexpr const char* content_security_policy =
    "default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
    "connect-src 'self'; object-src 'none'; base-uri 'none'; form-action 'self'; frame-ancestors 'none'";

std::string peer_of(const httplib::Request& req) { return req.remote_addr + ":" + std::to_string(req.remote_port); }

}  // namespace

struct EditorServer::Impl {
  explicit Impl(ServerOptions options)
      : context(std::move(options)),
        watchdog(ConnectionLimits{context.options.header_timeout, context.options.max_connections}) {}

  ServerContext context;
  ConnectionWatchdog watchdog;
  std::optional<RequestGuard> guard;  // set by bind(), which knows the port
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
  const auto& settings = impl_->context.options;
  const std::size_t workers = std::max<std::size_t>(settings.worker_threads, 4);
  http.new_task_queue = [workers] { return new PoolTaskQueue(workers); };
  // Bodies are read through the routes' capped reader (which drops what is over the limit
  // and answers 413); past 4x the limit the guard refuses before reading, so httplib's
  // own skip-the-body path, which has no deadline, is never taken.
  http.set_payload_max_length(4 * settings.max_body_bytes);
  http.set_tcp_nodelay(true);
  http.set_keep_alive_max_count(10000);
  http.set_keep_alive_timeout(3);
  http.set_read_timeout(settings.io_timeout.count(), 0);
  // On every response (docs/api.md, "Security"): no page of another origin may frame the
  // editor (clickjacking), only our own scripts run, and the token in the page's address
  // is never sent on as a Referer.
  http.set_default_headers({{"X-Frame-Options", "DENY"},
                            {"Content-Security-Policy", content_security_policy},
                            {"X-Content-Type-Options", "nosniff"},
                            {"Referrer-Policy", "no-referrer"}});
  http.set_write_timeout(settings.io_timeout.count(), 0);
  // Before any route and before the body is read: Host, Origin, content type, size.
  http.set_pre_routing_handler([impl = impl_.get()](const httplib::Request& req, httplib::Response& res) {
    impl->watchdog.headers_read(peer_of(req));
    // httplib would cut every response to the Range header's ranges, as many as asked
    // (2,000 ranges of "0-" made an 800 MB answer). Static files serve one range themselves.
    const_cast<httplib::Request&>(req).ranges.clear();
    RequestFacts facts{req.method, req.path, header(req, "Host"), header(req, "Origin"),
                       header(req, "Sec-Fetch-Site"), header(req, "Content-Type"),
                       header(req, "Content-Encoding"), header(req, "Content-Length"),
                       header(req, "Authorization"), header(req, "Cookie"), std::nullopt};
    auto query_token = req.params.find("token");
    if (query_token != req.params.end()) facts.query_token = std::string_view(query_token->second);
    auto rejection = impl->guard ? impl->guard->check(facts) : std::nullopt;
    if (!rejection) {
      // The page's address carries ?token=T: the page comes with the cookie that stands
      // for it, so that its own requests (fetch, EventSource) need no token in them.
      if (impl->guard && facts.query_token && !is_api_path(req.path) && impl->guard->token_matches(*facts.query_token))
        res.set_header("Set-Cookie", impl->guard->set_cookie_value());
      return httplib::Server::HandlerResponse::Unhandled;
    }
    res.status = rejection->status;
    if (rejection->status == 401) res.set_header("WWW-Authenticate", "Bearer");
    res.set_header("Cache-Control", "no-store");
    // The body (if any) is left unread: the connection cannot carry another request.
    res.set_header("Connection", "close");
    res.set_content(nlohmann::json{{"error", rejection->message}}.dump(-1, ' ', false,
                                                                      nlohmann::json::error_handler_t::replace),
                    "application/json");
    return httplib::Server::HandlerResponse::Handled;
  });
  http.set_logger([impl = impl_.get()](const httplib::Request& req, const httplib::Response& res) {
    impl->watchdog.response_written(peer_of(req));
    // Our rejections say "Connection: close" when a body may be left on the wire.
    if (res.get_header_value("Connection") == "close") impl->watchdog.close_connection(peer_of(req));
  });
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

Result<void> EditorServer::bind() {
  const auto& options = impl_->context.options;
  std::error_code fs_error;
  if (!std::filesystem::is_directory(options.library_dir, fs_error))
    return Failure{"library folder " + options.library_dir.string() + " does not exist",
                   options.library_dir.string()};
  if (options.token.empty() && !is_loopback_host(options.host))
    return Failure{"--host " + options.host + " is not a loopback address: the library would be open to the "
                       "network without a token (give --token T, or keep the default token)",
                   ""};
  impl_->context.library.remove_stale_temporaries();  // a killed writer's leftovers
  int port = options.port;
  if (port == 0) {
    port = impl_->http.bind_to_any_port(options.host);
  } else if (!impl_->http.bind_to_port(options.host, port)) {
    port = -1;
  }
  if (port <= 0) {
    return Failure{"cannot listen on " + options.host + ":" + std::to_string(options.port) +
                       " (address in use, or not a local address?)",
                   ""};
  }
  impl_->bound_port = port;
  impl_->guard.emplace(options.host, port, options.max_body_bytes, options.token);
  if (impl_->listen_socket >= 0) ::listen(impl_->listen_socket, 1024);  // Linux: updates the backlog
  return {};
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
  impl_->watchdog.start(impl_->bound_port);
  impl_->http.listen_after_bind();
  impl_->watchdog.stop();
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
  impl_->context.evals.stop();    // the running evaluation ends within a trial
  if (impl_->run_entered) {
    // listen_after_bind() may not have set is_running yet, and a stop() before that is lost.
    while (!impl_->run_exited && !impl_->http.is_running()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(1));
    }
    impl_->http.stop();
    impl_->watchdog.cut_all_waiting();  // workers waiting on slow or idle clients return now
  }
  if (impl_->thread.joinable() && impl_->thread.get_id() != std::this_thread::get_id()) impl_->thread.join();
}

}  // namespace setplay::server
