// Everything a route needs, and the one function that installs all routes.
#pragma once

#include <atomic>

#include "connection_guard.hpp"
#include "eval_api.hpp"
#include "library_store.hpp"
#include "live_api.hpp"
#include "preview_registry.hpp"
#include "real_trial_api.hpp"
#include "static_files.hpp"
#include "setplay/server/server.hpp"

namespace httplib {
class Server;
}

namespace setplay::server {

struct ServerContext {
  explicit ServerContext(ServerOptions server_options)
      : options(std::move(server_options)),
        library(options.library_dir),
        watcher(library, options.library_poll_interval),
        previews(options.preview_expiry, 256, options.max_preview_bytes, &library),
        evals(options.max_waiting_evals, options.preview_expiry, options.eval_follow_timeout),
        web_files(options.web_dir),
        streams(options.max_streams, options.max_streams_per_client),
        real_trials(options.rcss_player) {}

  ServerOptions options;
  LibraryStore library;
  LibraryWatcher watcher;
  PreviewRegistry previews;
  LiveRuns live;  // POST /api/live: the newest run of each page
  EvalQueue evals;  // one runner thread below the HTTP workers' priority
  StaticFiles web_files;  // share/setplay/web, cached with ETags and gzip copies
  StreamLimiter streams;
  RealTrials real_trials;  // "engine": "rcssserver" previews
  std::atomic<bool> stopping{false};  // open streams end when this is set
};

// The API of docs/api.md, static files, the JSON error envelope and 404/405 handling.
void register_routes(httplib::Server& server, ServerContext& context);

}  // namespace setplay::server
