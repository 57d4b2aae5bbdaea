// How a robot judges the world and who starts a setplay: one row per semantics
// (docs/preview.md, "Two semantics"). `thesis` is the Setplay thesis' reading (and
// this library's since it began); `fcportugal` is the FC Portugal agent's, as measured
// in real rcssserver matches (libsetplay inside FC Portugal's integration). The rows
// hold functions and numbers; nothing else in libs/exec/ asks which semantics it runs.
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "setplay/core/model.hpp"
#include "setplay/support/result.hpp"

namespace setplay::exec {

class Situation;
class WorldView;
struct PlayerState;
using RoleTable = std::vector<std::pair<std::string, std::uint32_t>>;

enum class SemanticsKind : std::uint8_t { thesis, fcportugal };

enum class Assignment : std::uint8_t {
  optimal,  // minimum total distance of roles to step-0 positions (Hungarian method)
  greedy    // CAMBADA: roles in priority order, each takes the closest free player
};

struct SelectionOptions {
  Assignment assignment = Assignment::optimal;
  std::optional<std::uint32_t> goalkeeper;  // never given a role
};

// A robot that starts the setplay, with the staffing its S message tells.
struct Start {
  std::uint32_t starter = 0;  // 0: a coach
  RoleTable roles;
};

struct Semantics {
  SemanticsKind kind = SemanticsKind::thesis;
  std::string_view name;     // "thesis", "fcportugal"
  std::string_view summary;  // for people (--help)
  // A robot knows a team mate's number and position within `sight` metres of itself
  // (rcss: unum_far_length); infinity: always.
  double sight = 0;
  // Dereferencing a team mate's position the robot does not know kills the robot (the
  // library's inclusion tests do): its executor stops with EndCause::agent_crash.
  bool unknown_position_crashes = false;
  // The conditions that differ, for one player of the condition's list.
  bool (*bowner)(const Situation& situation, const PlayerState& player) = nullptr;
  bool (*can_shoot)(const Situation& situation, const PlayerState& player) = nullptr;
  bool (*can_pass_to)(const Situation& situation, const PlayerState& from, const PlayerState& to) = nullptr;
  // Who starts, each with its staffing; empty: nobody may start now.
  Result<std::vector<Start>> (*starts)(const Setplay& setplay, const WorldView& world,
                                       const SelectionOptions& options) = nullptr;
  // `bto :players`: lead the receiver along its path (thesis), or kick at its current
  // position + 0.5 m in x (the library).
  bool pass_leads_receiver = true;
  // setplay eval: an `:invertible true` setplay's mirrored copy competes with it in
  // every trial (the library loads both and tests only step 0's condition).
  bool mirrored_candidates = false;
};

const Semantics& semantics_of(SemanticsKind kind);
std::span<const Semantics> all_semantics();                     // in SemanticsKind order
std::optional<SemanticsKind> semantics_named(std::string_view name);
std::vector<std::string> semantics_names();                     // "thesis", "fcportugal"

}  // namespace setplay::exec
