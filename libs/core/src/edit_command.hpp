// Private to libs/core/: what the edit engine's command files share. Each command is one
// run() overload that changes a copy of the setplay or fails; edit.cpp dispatches to
// them and turns the changed copy into a patch. The overloads live by what they change:
// edit_geometry.cpp (positions, region handles, the mirror), edit_steps.cpp (steps and
// transitions), edit_players.cpp (participants, the lead, roles) and edit_fragments.cpp
// (conditions, directives, actions and whole nodes).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <variant>

#include "setplay/core/edit.hpp"
#include "setplay/core/model.hpp"
#include "setplay/support/result.hpp"
#include "text_rules.hpp"

namespace setplay::edit::detail {

using text_rules::Overloaded;

// A step of a command gives a value or the command's Failure (setplay/support/result.hpp).
template <class T>
using Outcome = std::variant<T, Failure>;

// Each command changes `s` (a copy) or fails.
using Change = std::optional<Failure>;

#define TRY_ASSIGN(var, expr)                                   \
  auto var##_outcome = (expr);                                  \
  if (auto* f = std::get_if<Failure>(&var##_outcome)) return *f; \
  auto var = std::get<0>(var##_outcome)

inline std::string num(std::uint32_t n) { return std::to_string(n); }

// ------------------------------------------------------------------- addressing
// (edit.cpp) The addressed node, or a Failure that says what the setplay has instead.
Outcome<Step*> find_step(Setplay& s, std::uint32_t index);
Outcome<Participant*> find_participant(Step& step, std::uint32_t index);
Outcome<Transition*> find_transition(Step& step, std::uint32_t index);

// ---------------------------------------------------------------- mutable walks
template <class Visit>
void each_point(Point& p, Visit&& visit) {
  visit(p);
  std::visit(Overloaded{
                 [&](PointRelative& v) { each_point(*v.origin, visit); },
                 [&](PointVariable& v) {
                   if (v.value) each_point(**v.value, visit);
                 },
                 [&](PointArithmetic& v) {
                   each_point(*v.lhs, visit);
                   each_point(*v.rhs, visit);
                 },
                 [](auto&) {},
             },
             p.value);
}

// Every region below a region, itself first (regVar values).
template <class Visit>
void each_region_in(Region& r, Visit&& visit) {
  visit(r);
  if (auto* v = std::get_if<RegionVariable>(&r.value); v != nullptr && v->value)
    each_region_in(**v->value, visit);
}

// ------------------------------------------------------------ shared pieces
// (edit_geometry.cpp) (pt :x X :y Y), its numbers kept to a micrometre.
Point xy_point(double x, double y);
// (edit_players.cpp) A role reference must be a role name; two references, the same player.
Change check_player(const PlayerRef& p);
bool same_player(const PlayerRef& a, const PlayerRef& b);
// (edit_fragments.cpp) A structured node is taken as the parser would read its print.
Outcome<Condition> resolve(const Source<Condition>& source);
Outcome<Directive> resolve(const Source<Directive>& source);
Outcome<Action> resolve(const Source<Action>& source);

// --------------------------------------------------------------------- commands
// edit_geometry.cpp
Change run(Setplay& s, const MoveParticipant& c);
Change run(Setplay& s, const TranslateParticipant& c);
Change run(Setplay& s, const NudgeParticipant& c);
Change run(Setplay& s, const MoveRegionHandle& c);
Change run(Setplay& s, const Mirror&);
// edit_steps.cpp
Change run(Setplay& s, const SetStepNumber& c);
Change run(Setplay& s, const AddStep& c);
Change run(Setplay& s, const RemoveStep& c);
Change run(Setplay& s, const RenumberSteps&);
Change run(Setplay& s, const AddTransition& c);
Change run(Setplay& s, const RemoveTransition& c);
Change run(Setplay& s, const MoveTransition& c);
Change run(Setplay& s, const SetTransitionTarget& c);
// edit_players.cpp
Change run(Setplay& s, const SetLeadPlayer& c);
Change run(Setplay& s, const AddParticipant& c);
Change run(Setplay& s, const RemoveParticipant& c);
Change run(Setplay& s, const RenameRole& c);
// edit_fragments.cpp
Change run(Setplay& s, const SetCondition& c);
Change run(Setplay& s, const SetDirective& c);
Change run(Setplay& s, const RemoveDirective& c);
Change run(Setplay& s, const AddAction& c);
Change run(Setplay& s, const ReplaceNode& c);
Change run(Setplay& s, const NewNode& c);

}  // namespace setplay::edit::detail
