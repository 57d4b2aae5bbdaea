// setplay serve: the web editor's server (docs/api.md) on a loopback port. The server
// itself is the program setplay-serve (programs/cli/serve/serve_main.cpp), executed in place.
#include <stdlib.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <filesystem>
#include <iostream>

#include "command.hpp"
#include "install_layout.hpp"

namespace setplay::cli {
namespace {

namespace fs = std::filesystem;

struct ServeOptions {
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string library;  // empty: the installed library (install_layout.hpp)
  std::string web;      // empty: the installed web editor
  std::string token;    // empty: setplay-serve makes one
  bool no_token = false;
};

int run_serve(const ServeOptions& options) {
  const std::string library = options.library.empty() ? data_dir("setplays").string() : options.library;
  const std::string web = options.web.empty() ? data_dir("web").string() : options.web;
  std::error_code error;
  if (options.web.empty() && !fs::is_regular_file(fs::path(web) / "index.html", error)) {
    std::cerr << "setplay serve: no web editor in " << web
              << " (no index.html; build it, or give --web)\n";
    return exit_findings;
  }
  if (!fs::is_directory(library, error)) {
    std::cerr << "setplay serve: no setplay library in " << library << " (give --library)\n";
    return exit_findings;
  }
  const fs::path server = helper_program("setplay-serve");
  const std::string port = std::to_string(options.port);
  // The token goes in the environment: another user can read a process's arguments (ps),
  // not its environment.
  if (!options.token.empty()) ::setenv("SETPLAY_TOKEN", options.token.c_str(), 1);
  else ::unsetenv("SETPLAY_TOKEN");
  const char* arguments[] = {"setplay serve", "--host", options.host.c_str(), "--port", port.c_str(),
                             "--library", library.c_str(), "--web", web.c_str(),
                             options.no_token ? "--no-token" : nullptr, nullptr};
  ::execv(server.c_str(), const_cast<char* const*>(arguments));
  std::cerr << "setplay serve: cannot run " << server.string() << ": " << std::strerror(errno) << '\n';
  return exit_findings;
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
      app.add_option("--library", options->library,
                     "folder of .setplay files (default: share/setplay/setplays beside the program's bin/)")
          ->check(CLI::ExistingDirectory);
      app.add_option("--web", options->web,
                     "folder of the web editor's static files (default: share/setplay/web beside bin/)")
          ->check(CLI::ExistingDirectory);
      app.add_option("--token", options->token,
                     "the token every API request must show (default: a random one, printed in the address)")
          ->envname("SETPLAY_TOKEN");
      app.add_flag("--no-token", options->no_token,
                   "no token: any process or user of this machine can use the API (a warning is printed)")
          ->excludes("--token");
      app.footer("Prints \"Setplay editor: http://HOST:PORT/?token=TOKEN\" once listening; open that address.\n"
                 "Scripts send \"Authorization: Bearer TOKEN\" or ?token=TOKEN. A --host that is not a loopback\n"
                 "address needs a token. SIGINT/SIGTERM stop it.");
      return [options] { return run_serve(*options); };
    }}};

}  // namespace
}  // namespace setplay::cli
