// The world as one robot sees it, and the conditions of a setplay evaluated on it.
// A team implements WorldView over its own world model; the preview implements it over
// its simulated world. No I/O, no physics: setplay::exec depends on core only.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "setplay/exec/semantics.hpp"
#include "setplay/core/geometry.hpp"
#include "setplay/core/model.hpp"
#include "setplay/core/resolve.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::exec {

struct PlayerState {
  Team team = Team::our;
  std::uint32_t number = 0;
  Vec2 position, velocity;  // metres, m/s; profile coordinates (x towards their goal)
};

struct PlayerId {
  Team team = Team::our;
  std::uint32_t number = 0;
  bool operator==(const PlayerId&) const = default;
};

struct Score {
  int our = 0, opp = 0;
};

class WorldView {
 public:
  virtual ~WorldView() = default;
  virtual const FieldProfile& profile() const = 0;
  virtual Vec2 ball() const = 0;
  virtual Vec2 ball_velocity() const = 0;                // m/s
  virtual std::span<const PlayerState> players() const = 0;  // both teams, any order
  virtual std::optional<PlayerId> ball_owner() const = 0;
  virtual std::string_view play_mode() const = 0;        // core's play-mode names
  virtual std::uint32_t time() const = 0;                // cycles since the start
  virtual Score score() const = 0;
  virtual const ParameterValue* parameter(std::string_view name) const = 0;
};

// role -> our player number, roles in the setplay's order (also in semantics.hpp).
using RoleTable = std::vector<std::pair<std::string, std::uint32_t>>;
std::optional<std::uint32_t> number_of(const RoleTable& roles, std::string_view role);

// A condition's value with its sub-conditions, for the trace of a fired transition.
struct ConditionReport {
  std::string name;
  bool value = false;
  std::vector<ConditionReport> operands;
};

// The world seen through one robot's role table: what the conditions, points and
// regions of the setplay refer to. Cheap to make; keeps references to both. Judged as
// `semantics` has it, by robot `viewer` (0: the team as a whole, who knows everything).
class Situation final : public PlaceContext {
 public:
  Situation(const WorldView& world, const RoleTable& roles) : Situation(world, roles, semantics_of(SemanticsKind::thesis)) {}
  Situation(const WorldView& world, const RoleTable& roles, const Semantics& semantics, std::uint32_t viewer = 0)
      : world_(world), roles_(roles), semantics_(semantics), viewer_(viewer) {}

  const WorldView& world() const { return world_; }
  const RoleTable& roles() const { return roles_; }
  const Semantics& semantics() const { return semantics_; }
  std::uint32_t viewer() const { return viewer_; }
  const PlayerState* viewer_state() const;  // the viewer's own state (nullptr: none)

  // Whether the viewer knows this player's number and position: itself, an opponent, or
  // a team mate within the semantics' sight.
  bool knows(const PlayerState& player) const;
  // Marks that the viewer dereferenced the position of `player`, which it does not know
  // (a crash where the semantics says so; the evaluation's value is then meaningless).
  void dereference_unknown(const PlayerState& player) const;
  bool crash() const { return crashed_ != 0; }
  std::string crash_reason() const;

  const PlayerState* find(Team team, std::uint32_t number) const;
  const PlayerState* find_role(std::string_view role) const;
  // The players a list names, each once, in the list's order (`:number 0`: the whole team).
  std::vector<const PlayerState*> resolve_players(const std::vector<PlayerRef>& refs) const;
  bool owns(const PlayerState* player) const;

  // PlaceContext
  const FieldProfile& field() const override { return world_.profile(); }
  Vec2 ball_position() const override { return world_.ball(); }
  std::optional<Vec2> player_position(const PlayerRef& player) const override;
  const ParameterValue* parameter(std::string_view name) const override { return world_.parameter(name); }

  // ---- pass and shot judgement (docs/preview.md, "Conditions on the simulated world")
  double pass_speed(double distance, std::string_view type) const;  // m/s at the kick
  double pass_arrival_speed(std::string_view type) const;           // m/s at the receiver (the profile's)
  // True when no opponent can reach the ball's path from `from` to `to` before the ball,
  // for a kick of `speed` m/s. With `to_receiver`, a mate stands at `to`: the last
  // kickable distance of the path is its own, and it wins any point it reaches first.
  bool lane_free(Vec2 from, Vec2 to, double speed, bool to_receiver = true) const;
  std::optional<Vec2> open_goal_point(Vec2 from) const;  // the most open point of their goal
  double shoot_range() const { return world_.profile().max_pass_distance; }
  double offside_line_x() const;

  // Extension conditions are false; their names are added to `unsupported` (if given).
  bool evaluate(const Condition& condition, ConditionReport* report = nullptr,
                std::vector<std::string>* unsupported = nullptr) const;

 private:
  const WorldView& world_;
  const RoleTable& roles_;
  const Semantics& semantics_;
  std::uint32_t viewer_ = 0;
  mutable std::uint32_t crashed_ = 0;  // the unknown team mate dereferenced first
};

// The conditions of each semantics' row (situation.cpp).
bool thesis_bowner(const Situation& situation, const PlayerState& player);
bool thesis_can_shoot(const Situation& situation, const PlayerState& player);
bool thesis_can_pass_to(const Situation& situation, const PlayerState& from, const PlayerState& to);
bool fcportugal_bowner(const Situation& situation, const PlayerState& player);
bool fcportugal_can_shoot(const Situation& situation, const PlayerState& player);
bool fcportugal_can_pass_to(const Situation& situation, const PlayerState& from, const PlayerState& to);

}  // namespace setplay::exec
