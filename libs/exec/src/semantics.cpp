// The two semantics' rows (docs/preview.md, "Two semantics"): the thesis' reading, and
// the FC Portugal agent's as measured in rcssserver (../shared/notes/rcss.md).
#include "setplay/exec/semantics.hpp"

#include <array>
#include <limits>

#include "setplay/exec/executor.hpp"

namespace setplay::exec {
namespace {

Result<std::vector<Start>> library_starts(const Setplay& setplay, const WorldView& world,
                                          const SelectionOptions& options);

// rcss's unum_far_length: beyond it a seen team mate has no number.
constexpr double kLibrarySight = 20.0;

const std::array<Semantics, 2> kRows{{
    {SemanticsKind::thesis, "thesis", "the Setplay thesis' reading (the preview's own)",
     std::numeric_limits<double>::infinity(), false, thesis_bowner, thesis_can_shoot, thesis_can_pass_to,
     thesis_starts, true, false},
    {SemanticsKind::fcportugal, "fcportugal", "as the FC Portugal agent (libsetplay) runs it in rcssserver",
     kLibrarySight, true, fcportugal_bowner, fcportugal_can_shoot, fcportugal_can_pass_to, library_starts, false,
     true},
}};

Result<std::vector<Start>> library_starts(const Setplay& setplay, const WorldView& world,
                                          const SelectionOptions& options) {
  // Every robot of ours that owns the ball (the library's owner) starts its own setplay.
  if (setplay.steps.empty()) return Failure{"setplay `" + setplay.name + "` has no steps", {}};
  const RoleTable none;
  const Situation seen(world, none, kRows[1]);
  std::vector<Start> out;
  for (const PlayerState& player : world.players()) {
    if (player.team != Team::our || !fcportugal_bowner(seen, player)) continue;
    out.push_back({player.number, fcportugal_staffing(setplay, world, player.number, options, kLibrarySight)});
  }
  return out;
}

}  // namespace

const Semantics& semantics_of(SemanticsKind kind) { return kRows[static_cast<std::size_t>(kind)]; }

std::span<const Semantics> all_semantics() { return kRows; }

std::optional<SemanticsKind> semantics_named(std::string_view name) {
  for (const Semantics& row : kRows)
    if (row.name == name) return row.kind;
  return std::nullopt;
}

std::vector<std::string> semantics_names() {
  std::vector<std::string> names;
  for (const Semantics& row : kRows) names.emplace_back(row.name);
  return names;
}

}  // namespace setplay::exec
