// setplay serve: the web editor's server (docs/api.md) on a loopback port.
#include <pthread.h>
#include <signal.h>

#include <filesystem>
#include <iostream>
#include <thread>

#include "command.hpp"
#include "server/server.hpp"

namespace setplay::cli {
namespace {

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string library = SETPLAY_SOURCE_DIR "/setplays";
  std::string web;  // empty: web/dist if it has an index.html, else web/
};

std::filesystem::path default_web_dir() {
  const std::filesystem::path web = SETPLAY_SOURCE_DIR "/web";
  std::error_code error;
  if (std::filesystem::is_regular_file(web / "dist" / "index.html", error)) return web / "dist";
  return web;
}

int run_serve(const ServeOptions& options) {
  // Block the stop signals in every thread (the server's workers inherit this mask) and
  // take them synchronously in one thread, so no handler runs inside the server.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  ::signal(SIGPIPE, SIG_IGN);  // a browser that closes a stream must not kill the server

  server::ServerOptions server_options;
  server_options.host = options.host;
  server_options.port = options.port;
  server_options.library_dir = options.library;
  server_options.web_dir = options.web.empty() ? default_web_dir() : std::filesystem::path(options.web);
  server::EditorServer editor(server_options);
  std::string error;
  if (!editor.bind(error)) {
    std::cerr << "setplay serve: " << error << '\n';
    return exit_findings;
  }
  std::cout << "Setplay editor: http://" << options.host << ':' << editor.port() << "/" << std::endl;
  std::cerr << "library: " << server_options.library_dir.string()
            << "\nweb: " << server_options.web_dir.string() << "\n(Ctrl-C stops)" << std::endl;

  std::thread serving([&editor] { editor.run(); });
  int received = 0;
  sigwait(&stop_signals, &received);
  editor.stop();
  serving.join();
  std::cerr << "setplay serve: stopped" << std::endl;
  return exit_ok;
}

const CommandRegistration registration{{
    "serve", "serve the web editor and its HTTP API (docs/api.md)", 80,
    [](CLI::App& app) {
      auto options = std::make_shared<ServeOptions>();
      app.add_option("--host", options->host, "address to listen on (keep it loopback)")
          ->capture_default_str();
      app.add_option("--port", options->port, "TCP port; 0 picks a free one")
          ->check(CLI::Range(0, 65535))
          ->capture_default_str();
      app.add_option("--library", options->library, "folder of .setplay files")
          ->check(CLI::ExistingDirectory)
          ->capture_default_str();
      app.add_option("--web", options->web,
                     "folder of the web editor's static files (default: web/dist if built, else web/)")
          ->check(CLI::ExistingDirectory);
      app.footer("Prints \"Setplay editor: http://HOST:PORT/\" once listening. SIGINT/SIGTERM stop it.");
      return [options] { return run_serve(*options); };
    }}};

}  // namespace
}  // namespace setplay::cli
