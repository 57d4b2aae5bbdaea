// The simulated team channel: one endpoint per robot (exec::TeamChannel); the messages
// sent in a cycle go out together at its end, each lost per listener with the scenario's
// probability and heard `delay_cycles` later. Its own random stream, so that kick noise
// does not change with the traffic.
#pragma once

#include <cstdint>
#include <deque>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "setplay/preview/preview.hpp"
#include "setplay/support/random.hpp"

namespace setplay::preview {

class SimulatedChannel {
 public:
  struct Loss {
    std::string text;
    std::uint32_t sender = 0;
    std::optional<std::uint32_t> listener;  // none: dropped for the whole team (channel full)
    std::string reason;
  };

  SimulatedChannel(const Comms& comms, std::uint64_t seed) : comms_(comms), random_(seed ^ 0x5e791a7c0ffeeull) {}

  // A new endpoint for robot `number`.
  exec::TeamChannel& join(std::uint32_t number);

  // The cycle's messages go out: heard at `now + delay_cycles` by each listener that
  // does not lose them. Returns what was lost.
  std::vector<Loss> dispatch(std::uint32_t now);
  // Moves the messages due by `now` into the listeners' inboxes.
  void deliver(std::uint32_t now);
  std::uint32_t sent() const { return sent_; }

 private:
  struct Pending {
    std::string text;
    std::uint32_t sender = 0;
    bool resend = false;
  };
  struct InFlight {
    std::uint32_t due = 0;
    std::size_t listener = 0;
    exec::Heard heard;
  };
  class Endpoint final : public exec::TeamChannel {
   public:
    Endpoint(SimulatedChannel& channel, std::uint32_t number) : channel_(channel), number_(number) {}
    void send(std::string_view text) override;
    std::optional<exec::Heard> receive() override;
    std::uint32_t number() const { return number_; }
    std::deque<exec::Heard> inbox;
    std::string last_sent;  // a repeat of it is a re-send (lower priority when the channel is full)

   private:
    SimulatedChannel& channel_;
    std::uint32_t number_;
  };

  Comms comms_;
  Random random_;
  std::vector<std::unique_ptr<Endpoint>> endpoints_;
  std::vector<Pending> pending_;
  std::deque<InFlight> in_flight_;  // in order of due cycle
  std::uint32_t sent_ = 0;
};

}  // namespace setplay::preview
