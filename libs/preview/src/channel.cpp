#include "channel.hpp"

#include <algorithm>

namespace setplay::preview {

Comms default_comms(std::string_view profile) {
  Comms comms;
  if (profile == "rcss2d") comms.per_cycle = 1;  // rcss2d: one message per team and cycle
  return comms;
}

exec::TeamChannel& SimulatedChannel::join(std::uint32_t number) {
  endpoints_.push_back(std::make_unique<Endpoint>(*this, number));
  return *endpoints_.back();
}

void SimulatedChannel::Endpoint::send(std::string_view text) {
  const bool resend = text == last_sent;
  last_sent = std::string(text);
  channel_.pending_.push_back({std::string(text), number_, resend});
}

std::optional<exec::Heard> SimulatedChannel::Endpoint::receive() {
  if (inbox.empty()) return std::nullopt;
  exec::Heard heard = std::move(inbox.front());
  inbox.pop_front();
  return heard;
}

std::vector<SimulatedChannel::Loss> SimulatedChannel::dispatch(std::uint32_t now) {
  std::vector<Loss> losses;
  if (pending_.empty()) return losses;
  // First sends before re-sends, each in the order sent.
  std::stable_partition(pending_.begin(), pending_.end(), [](const Pending& p) { return !p.resend; });
  for (std::size_t i = 0; i < pending_.size(); ++i) {
    const Pending& message = pending_[i];
    if (comms_.per_cycle > 0 && i >= comms_.per_cycle) {
      // A re-send that does not fit is simply not sent (its robot tries again); a first
      // send that does not fit is lost for the whole team.
      if (!message.resend) losses.push_back({message.text, message.sender, std::nullopt, "channel full"});
      continue;
    }
    ++sent_;
    for (std::size_t l = 0; l < endpoints_.size(); ++l) {
      if (endpoints_[l]->number() == message.sender) continue;
      if (comms_.loss > 0 && random_.uniform() < comms_.loss) {
        losses.push_back({message.text, message.sender, endpoints_[l]->number(), "lost"});
        continue;
      }
      in_flight_.push_back({now + comms_.delay_cycles, l, {message.text, message.sender}});
    }
  }
  pending_.clear();
  deliver(now);
  return losses;
}

void SimulatedChannel::deliver(std::uint32_t now) {
  // All messages share one delay, so the queue stays in order of due cycle.
  while (!in_flight_.empty() && in_flight_.front().due <= now) {
    endpoints_[in_flight_.front().listener]->inbox.push_back(std::move(in_flight_.front().heard));
    in_flight_.pop_front();
  }
}

}  // namespace setplay::preview
