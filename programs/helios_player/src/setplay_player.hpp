// A helios-base player whose set plays run on setplay::exec (docs/rcss.md): helios-base's
// SamplePlayer, with our decision first. While a setplay is active for this player, it
// carries out the executor's directives with helios-base's behaviours (skills.cpp) or
// goes to its place; otherwise it plays helios-base's own game.
#pragma once

#include <cstdint>
#include <deque>
#include <fstream>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "sample_player.h"
#include "setplay/eval/cases.hpp"
#include "setplay/exec/executor.hpp"
#include "setplay/core/model.hpp"
#include "skills.hpp"

namespace setplay::helios {

struct PlayerOptions {
  std::string setplay_file;  // the setplays this team plays (all of the file's, rcss2d)
  std::string cbr_file;      // the case base the starter ranks by and updates; may be empty
  std::string log_file;      // JSON Lines of what the executors did; may be empty
  std::uint32_t goalie = 1;  // the goalie's number when librcsc does not know it
};

// The team channel over rcss say and hear: what an executor sends waits in the player's
// say queue (one say a cycle, communicationImpl); what the player heard is handed to
// every executor's endpoint.
class AirChannel final : public exec::TeamChannel {
 public:
  explicit AirChannel(std::deque<std::string>& outbox) : outbox_(outbox) {}
  void send(std::string_view text) override;
  std::optional<exec::Heard> receive() override;
  void deliver(const exec::Heard& heard) { inbox_.push_back(heard); }
  void clear() { inbox_.clear(); }

 private:
  std::deque<std::string>& outbox_;
  std::deque<exec::Heard> inbox_;
};

class SetplayPlayer : public SamplePlayer {
 public:
  explicit SetplayPlayer(PlayerOptions options);
  // Reads the setplays; false (and a message on stderr) when they cannot be played.
  bool load();

  // Heard by our say parser: a teammate's 9 characters.
  void heard(int sender, std::string_view air);

 protected:
  void actionImpl() override;
  void communicationImpl() override;

 private:
  struct Play {
    const Setplay* setplay = nullptr;
    std::unique_ptr<AirChannel> channel;
    std::unique_ptr<exec::Executor> executor;
  };
  // What the player is doing of the active executor's directive.
  struct Doing {
    std::uint64_t serial = 0;
    std::vector<Action> actions;  // the directive's actions, seq flattened
    std::size_t next = 0;
    SkillState state;             // of actions[next]
  };

  void reset_executors();
  void maybe_start(const exec::WorldView& view);
  void record_outcome(const Play& play);
  bool act(const exec::WorldView& view, Play& play);  // false: play helios-base's game
  void log(const std::string& json_line);
  void log_events(Play& play);
  std::uint32_t goalie() const;

  PlayerOptions options_;
  Document document_;
  std::vector<Play> plays_;
  std::deque<std::string> outbox_;
  std::vector<exec::Heard> heard_this_cycle_;
  std::uint32_t cycle_ = 0;
  std::string last_mode_;
  bool tried_this_set_piece_ = false;
  std::uint32_t start_tries_ = 0;             // cycles of this set piece spent looking for a play
  std::optional<std::size_t> started_;       // the play this player started, until its end
  std::optional<eval::Features> started_at_;  // its situation, for the case base
  Doing doing_;
  std::set<std::string> reported_;           // actions it cannot do, reported once each
  std::ofstream log_;
};

}  // namespace setplay::helios
