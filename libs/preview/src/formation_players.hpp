// The rest of the team under a strategy (docs/formations.md): our players outside the
// setplay (all of ours once it is over) and the opponents follow their formation. The
// coach assigns positionings by priority every coachPeriod; every cycle each robot picks
// its role: the striker (nearest the ball, as the robot believes it) goes to the ball,
// supporters to their positioning's target, a backup striker steps in after the ball has
// stayed behind the striker for backupStrikerAfter; the goalie keeps its goal.
// Our robots believe their team mates where they last heard of them (the scenario's
// message loss), which is what lets two of them be striker at once.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "setplay/preview/preview.hpp"
#include "setplay/support/random.hpp"
#include "setplay/team/roles.hpp"
#include "skills.hpp"

namespace setplay::preview {

class WorldState;
class TraceWriter;
struct Agent;

class FormationPlayers {
 public:
  FormationPlayers(WorldState& world, TraceWriter& trace, const team::Strategy& strategy, const Comms& comms,
                   std::uint64_t seed);

  // Once a cycle, before the agents decide. `setplay_over`: all of ours play the formation.
  void update(bool setplay_over);
  // Whether the formation moves `agent` this cycle; its command then.
  bool controls(const Agent& agent) const;
  Command command(Agent& agent);

 private:
  struct Robot {
    bool ours = true;
    bool goalie = false;
    bool participant = false;  // of ours: staffed by the setplay
    bool controlled = false;
    // Theirs: a scenario behaviour that moves (mark_nearest, press_ball), which the
    // formation leaves alone, as it leaves their keeper.
    bool own_behaviour = false;
    int positioning = -1;
    team::OpenPlayRole role = team::OpenPlayRole::supporter;
    std::uint32_t behind_cycles = 0;  // the ball behind the striker this robot believes in
    std::uint32_t believed_striker = 0;
    std::vector<Vec2> heard;  // ours: where it last heard of each robot of ours (ours' order)
  };

  std::size_t index_of(const Agent& agent) const;
  void hear_team_mates();
  void assign_positionings();
  void choose_roles(bool setplay_over);
  void describe(bool setplay_over);
  void report_set_piece_roles();
  Vec2 target_of(std::size_t index) const;
  Command to_ball(Agent& agent, const Robot& robot);

  WorldState& world_;
  TraceWriter& trace_;
  const team::Strategy& strategy_;
  double loss_ = 0;
  Random random_;
  std::vector<Robot> robots_;        // by agent index
  std::vector<std::size_t> ours_;    // agent indices of our robots
  std::uint32_t coach_cycles_ = 1, backup_cycles_ = 1;
  bool first_update_ = true;
};

}  // namespace setplay::preview
