// setplay-serve: the web editor's server, a program of its own so that the `setplay`
// command does not load cpp-httplib, OpenSSL and Brotli at every start (8 ms of the
// 16 ms a small `setplay check` took). `setplay serve` parses the options, resolves the
// defaults and executes this program in its own place (same PID, same streams).
#include <pthread.h>
#include <signal.h>

#include <CLI/CLI.hpp>
#include <filesystem>
#include <iostream>
#include <thread>

#include "setplay/server/server.hpp"

namespace {

int run_server(const std::string& host, int port, const std::string& library, const std::string& web,
               const std::string& token) {
  // Block the stop signals in every thread (the server's workers inherit this mask) and
  // take them synchronously in one thread, so no handler runs inside the server.
  sigset_t stop_signals;
  sigemptyset(&stop_signals);
  sigaddset(&stop_signals, SIGINT);
  sigaddset(&stop_signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &stop_signals, nullptr);
  ::signal(SIGPIPE, SIG_IGN);  // a browser that closes a stream must not kill the server

  setplay::server::ServerOptions server_options;
  server_options.host = host;
  server_options.port = port;
  server_options.library_dir = library;
  server_options.web_dir = web;
  server_options.token = token;
  // Real trials (docs/rcss.md) need our helios-base player, built beside this program
  // when librcsc was found; without it GET /api/profiles says why.
  std::error_code ec;
  const auto self = std::filesystem::read_symlink("/proc/self/exe", ec);
  if (!ec) server_options.rcss_player = self.parent_path() / "setplay-helios-player";
  setplay::server::EditorServer editor(server_options);
  if (const auto bound = editor.bind(); !bound) {
    std::cerr << "setplay serve: " << bound.error().message << '\n';
    return 1;
  }
  const std::string shown_host = host.find(':') != std::string::npos ? "[" + host + "]" : host;
  std::cout << "Setplay editor: http://" << shown_host << ':' << editor.port() << "/"
            << (token.empty() ? "" : "?token=" + token) << std::endl;
  std::cerr << "library: " << server_options.library_dir.string()
            << "\nweb: " << server_options.web_dir.string() << "\n(Ctrl-C stops)" << std::endl;

  std::thread serving([&editor] { editor.run(); });
  int received = 0;
  sigwait(&stop_signals, &received);
  editor.stop();
  serving.join();
  std::cerr << "setplay serve: stopped" << std::endl;
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"the Setplay editor's server; run it as `setplay serve` (see its --help)", "setplay-serve"};
  std::string host, library, web, token;
  bool no_token = false;
  int port = 0;
  app.add_option("--host", host)->required();
  app.add_option("--port", port)->required()->check(CLI::Range(0, 65535));
  app.add_option("--library", library)->required()->check(CLI::ExistingDirectory);
  app.add_option("--web", web)->required()->check(CLI::ExistingDirectory);
  // The token comes in the environment, not the arguments, which every user can read (ps).
  app.add_option("--token", token)->envname("SETPLAY_TOKEN");
  app.add_flag("--no-token", no_token)->excludes("--token");
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int status = app.exit(e);
    return status == 0 ? 0 : 2;
  }
  if (no_token) {
    token.clear();
    std::cerr << "setplay serve: warning: --no-token: any process or user of this machine can read, change and "
                 "delete the library through the API\n";
  } else if (token.empty()) {
    token = setplay::server::random_token();
  }
  return run_server(host, port, library, web, token);
}
