// The trainer's side of rcssserver: a UDP socket to the coach port on 127.0.0.1, what the
// server tells it (see_global, the referee), and a port check. Private to eval's real
// trials (rcss_engine.cpp) and the measure of helios-base's places (rcss_places.cpp).
#pragma once

#include <netinet/in.h>

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "setplay/core/vocabulary.hpp"

namespace setplay::eval::rcss {

inline constexpr const char* kOurTeam = "setplay";
inline constexpr const char* kTheirTeam = "helios";

struct SeenPlayer {
  bool ours = false;  // of kOurTeam
  int unum = 0;
  bool goalie = false;
  Vec2 position, velocity;
  bool kicked = false, tackled = false;
};

struct Seen {
  int time = -1;
  Vec2 ball, ball_velocity;
  std::vector<SeenPlayer> players;
};

// Talks only to the loopback address (the server binds every interface); follows the port
// the server answers from.
class Trainer {
 public:
  explicit Trainer(std::uint16_t port);
  ~Trainer();
  Trainer(const Trainer&) = delete;
  Trainer& operator=(const Trainer&) = delete;

  bool ok() const { return fd_ >= 0; }
  void send(const std::string& command);
  // The next datagram within `seconds`, or none.
  std::optional<std::string> receive(double seconds);

 private:
  int fd_ = -1;
  sockaddr_in server_{};
};

// What the server told the trainer, message by message.
struct ServerState {
  Seen seen;
  bool fresh = false;                // a see_global since the last look
  std::vector<std::string> referee;  // new referee messages, in order
  bool init_ok = false;
};

// Takes in one message; answers (think) with (done), as synch mode asks.
void absorb(const std::string& message, ServerState& state, Trainer& trainer);

// Reads the server until a new see_global, for at most `seconds`; false on a timeout or
// when `cancel` is set. `idle`: a player socket of ours that only answers (think) (synch
// mode waits for every client).
bool await_cycle(Trainer& trainer, ServerState& state, double seconds, const std::atomic<bool>* cancel,
                 Trainer* idle = nullptr);

// Whether a UDP port is free on every interface (where rcssserver binds).
bool port_free(std::uint16_t port);
// The first port p from `from` up (by 3) with p, p+1 and p+2 free; 0 if none.
std::uint16_t free_port_triple(std::uint32_t from);

// rcssserver's arguments for one run: synch mode, players on `port`, the trainer on
// port+1, the online coach on port+2, the referee on, logs named `trial` in `dir`.
std::vector<std::string> server_argv(const std::filesystem::path& server, std::uint16_t port,
                                     const std::filesystem::path& dir);

}  // namespace setplay::eval::rcss
