// setplay-helios-player: a helios-base player that plays our setplays (docs/rcss.md).
//
//   setplay-helios-player --setplay-file F [--cbr FILE] [--setplay-log FILE] [--goalie N]
//                         [helios-base's and librcsc's player options...]
//
// Our options are taken out before librcsc reads the rest (-t TEAM, --host, --port,
// -g for the goalie, --config_dir, ...).
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include <rcsc/common/abstract_client.h>
#include <rcsc/param/cmd_line_parser.h>

#include "setplay_player.hpp"

namespace {

void on_signal(int) {
  // Leave at once: the server sees a player disconnect; nothing here must be kept.
  std::_Exit(EXIT_FAILURE);
}

}  // namespace

int main(int argc, char** argv) {
  setplay::helios::PlayerOptions options;
  std::vector<char*> rest{argv[0]};
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&](std::string& into) {
      if (i + 1 >= argc) {
        std::cerr << "setplay-helios-player: " << arg << " needs a value\n";
        std::exit(2);
      }
      into = argv[++i];
    };
    if (arg == "--setplay-file") value(options.setplay_file);
    else if (arg == "--cbr") value(options.cbr_file);
    else if (arg == "--setplay-log") value(options.log_file);
    else if (arg == "--goalie") {
      std::string n;
      value(n);
      options.goalie = static_cast<std::uint32_t>(std::strtoul(n.c_str(), nullptr, 10));
    } else rest.push_back(argv[i]);
  }
  if (options.setplay_file.empty()) {
    std::cerr << "usage: setplay-helios-player --setplay-file F [--cbr FILE] [--setplay-log FILE] [--goalie N] "
                 "[player options]\n";
    return 2;
  }
  std::signal(SIGINT, on_signal);
  std::signal(SIGTERM, on_signal);
  std::signal(SIGHUP, on_signal);

  static setplay::helios::SetplayPlayer agent(options);
  {
    rcsc::CmdLineParser parser(static_cast<int>(rest.size()), rest.data());
    if (!agent.init(parser)) return EXIT_FAILURE;
  }
  if (!agent.load()) return EXIT_FAILURE;
  std::shared_ptr<rcsc::AbstractClient> client = agent.createConsoleClient();
  agent.setClient(client);
  // helios-base's notice, which its licence asks every derived player to keep.
  std::cout << "This program is based on agent2d created by Hidehisa Akiyama.\n"
               "Copyright 2006 - 2011. Hidehisa Akiyama and Hiroki Shimora. All rights reserved.\n"
            << std::flush;
  client->run(&agent);
  return EXIT_SUCCESS;
}
