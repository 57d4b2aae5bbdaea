#include "rcss_trainer.hpp"

#include <arpa/inet.h>
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>

#include "sexpr.hpp"

namespace setplay::eval::rcss {

Trainer::Trainer(std::uint16_t port) {
  fd_ = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  server_.sin_family = AF_INET;
  server_.sin_port = htons(port);
  server_.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  sockaddr_in local{};
  local.sin_family = AF_INET;
  local.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  if (fd_ >= 0) bind(fd_, reinterpret_cast<sockaddr*>(&local), sizeof local);
}

Trainer::~Trainer() {
  if (fd_ >= 0) close(fd_);
}

void Trainer::send(const std::string& command) {
  sendto(fd_, command.c_str(), command.size() + 1, 0, reinterpret_cast<const sockaddr*>(&server_), sizeof server_);
}

std::optional<std::string> Trainer::receive(double seconds) {
  pollfd p{fd_, POLLIN, 0};
  if (poll(&p, 1, static_cast<int>(seconds * 1000)) <= 0) return std::nullopt;
  char buffer[8192];
  sockaddr_in from{};
  socklen_t len = sizeof from;
  const ssize_t n = recvfrom(fd_, buffer, sizeof buffer - 1, 0, reinterpret_cast<sockaddr*>(&from), &len);
  if (n <= 0 || from.sin_addr.s_addr != htonl(INADDR_LOOPBACK)) return std::nullopt;
  // The server answers from its coach port; keep talking to where it answers from.
  server_.sin_port = from.sin_port;
  return std::string(buffer, static_cast<std::size_t>(n));
}

void absorb(const std::string& message, ServerState& state, Trainer& trainer) {
  std::size_t i = 0;
  Node node;
  if (!parse_node(message, i, node) || !node.is_list || node.list.empty()) return;
  const std::string& head = node.list[0].atom;
  if (head == "think") {
    trainer.send("(done)");
  } else if (head == "init") {
    state.init_ok = node.list.size() > 1 && node.list[1].atom == "ok";
  } else if (head == "hear" && node.list.size() >= 4 && node.list[1].atom == "referee") {
    state.referee.push_back(node.list[3].atom);
  } else if (head == "see_global" && node.list.size() >= 2) {
    Seen seen;
    seen.time = static_cast<int>(number(node.list[1]));
    for (std::size_t k = 2; k < node.list.size(); ++k) {
      const Node& object = node.list[k];
      if (!object.is_list || object.list.size() < 5 || !object.list[0].is_list || object.list[0].list.empty()) continue;
      const Node& name = object.list[0];
      if (name.list[0].atom == "b") {
        seen.ball = {number(object.list[1]), number(object.list[2])};
        seen.ball_velocity = {number(object.list[3]), number(object.list[4])};
      } else if (name.list[0].atom == "p" && name.list.size() >= 3) {
        SeenPlayer p;
        p.ours = name.list[1].atom == kOurTeam;
        p.unum = static_cast<int>(number(name.list[2]));
        p.goalie = name.list.size() >= 4 && name.list[3].atom == "goalie";
        p.position = {number(object.list[1]), number(object.list[2])};
        p.velocity = {number(object.list[3]), number(object.list[4])};
        for (std::size_t f = 5; f < object.list.size(); ++f) {
          if (object.list[f].atom == "k") p.kicked = true;
          if (object.list[f].atom == "t") p.tackled = true;
        }
        seen.players.push_back(p);
      }
    }
    state.seen = std::move(seen);
    state.fresh = true;
  }
}

bool await_cycle(Trainer& trainer, ServerState& state, double seconds, const std::atomic<bool>* cancel,
                 Trainer* idle) {
  using Clock = std::chrono::steady_clock;
  const auto until = Clock::now() + std::chrono::duration<double>(seconds);
  state.fresh = false;
  while (Clock::now() < until) {
    if (cancel && cancel->load()) return false;
    if (idle)
      while (auto m = idle->receive(0))
        if (m->starts_with("(think")) idle->send("(done)");
    const double left = std::chrono::duration<double>(until - Clock::now()).count();
    const auto message = trainer.receive(std::min(left, idle ? 0.01 : 0.2));
    if (!message) continue;
    absorb(*message, state, trainer);
    if (state.fresh) return true;
  }
  return false;
}

bool port_free(std::uint16_t port) {
  const int fd = socket(AF_INET, SOCK_DGRAM | SOCK_CLOEXEC, 0);
  if (fd < 0) return false;
  sockaddr_in a{};
  a.sin_family = AF_INET;
  a.sin_port = htons(port);
  a.sin_addr.s_addr = htonl(INADDR_ANY);
  const bool ok = bind(fd, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  close(fd);
  return ok;
}

std::uint16_t free_port_triple(std::uint32_t from) {
  for (std::uint32_t p = from; p + 2 < 60000; p += 3)
    if (port_free(static_cast<std::uint16_t>(p)) && port_free(static_cast<std::uint16_t>(p + 1)) &&
        port_free(static_cast<std::uint16_t>(p + 2)))
      return static_cast<std::uint16_t>(p);
  return 0;
}

std::vector<std::string> server_argv(const std::filesystem::path& server, std::uint16_t port,
                                     const std::filesystem::path& dir) {
  const std::string P = std::to_string(port), T = std::to_string(port + 1), O = std::to_string(port + 2);
  return {server.string(), "server::port=" + P, "server::coach_port=" + T, "server::olcoach_port=" + O,
          "server::synch_mode=true", "server::coach=true", "server::coach_w_referee=true", "server::auto_mode=false",
          "server::game_logging=true", "server::text_logging=true", "server::game_log_dir=" + dir.string(),
          "server::text_log_dir=" + dir.string(), "server::game_log_fixed=true", "server::text_log_fixed=true",
          "server::game_log_fixed_name=trial", "server::text_log_fixed_name=trial", "server::game_log_compression=0",
          "server::text_log_compression=0", "server::keepaway=false", "server::penalty_shoot_outs=false",
          "server::nr_extra_halfs=0"};
}

}  // namespace setplay::eval::rcss
