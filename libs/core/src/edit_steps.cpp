// The edit commands on a setplay's steps and their transitions (setplay/core/edit.hpp): a
// step's numbers, adding one (with the context defaults of the step it follows),
// removing and renumbering them; adding, removing, moving and retargeting a transition.
// Every nextStep follows its step's id wherever the id changes or goes.
#include <algorithm>
#include <optional>
#include <utility>
#include <vector>

#include "edit_command.hpp"

namespace setplay::edit::detail {
namespace {

bool has_step_id(const Setplay& s, std::uint32_t id) {
  return std::any_of(s.steps.begin(), s.steps.end(), [&](const Step& st) { return st.id == id; });
}

// ------------------------------------------------------------ context defaults
// The player a `do` directive of the step passes to (`bto :players`, first listed, also
// inside a seq), in file order: who has the ball once the step's transition has fired.
std::optional<PlayerRef> pass_receiver(const Action& a) {
  if (a.kind == ActionKind::bto && !a.players.empty()) return a.players.front();
  for (const Action& sub : a.actions)
    if (auto p = pass_receiver(sub)) return p;
  return std::nullopt;
}
std::optional<PlayerRef> pass_receiver(const Step& step) {
  for (const Transition& t : step.transitions)
    for (const Directive& d : t.directives) {
      if (d.forbid) continue;
      for (const Action& a : d.actions)
        if (auto p = pass_receiver(a)) {
          p->span = {};
          return p;
        }
    }
  return std::nullopt;
}

// (bowner :players (list P)): the step begins once P has the ball.
Outcome<Condition> ball_owned_by(const PlayerRef& player) {
  Condition c;
  c.kind = ConditionKind::bowner;
  c.name = "bowner";
  c.players.push_back(player);
  return resolve(Source<Condition>(c));
}

// nextStep transitions to `from` lead to `to` instead.
void retarget(Setplay& s, std::uint32_t from, std::uint32_t to) {
  for (Step& st : s.steps)
    for (Transition& t : st.transitions)
      if (t.kind == TransitionKind::next_step && t.next_step == from) t.next_step = to;
}

}  // namespace

Change run(Setplay& s, const SetStepNumber& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  switch (c.field) {
    case StepField::id:
      if (step->id == c.value) return std::nullopt;
      if (has_step_id(s, c.value))
        return Failure{"step id " + num(c.value) + " is already used in setplay `" + s.name + "`"};
      retarget(s, step->id, c.value);
      step->id = c.value;
      return std::nullopt;
    case StepField::wait_time: step->wait_time = c.value; return std::nullopt;
    case StepField::abort_time: step->abort_time = c.value; return std::nullopt;
  }
  return Failure{"unknown step field"};
}

Change run(Setplay& s, const AddStep& c) {
  Step step;
  std::uint32_t id = 0;
  for (const Step& st : s.steps) id = std::max(id, st.id + 1);
  step.id = id;
  if (c.copy_from) {
    TRY_ASSIGN(from, find_step(s, *c.copy_from));
    for (const Participant& p : from->participants) {
      Participant q;
      q.player = p.player;
      q.at = p.at;
      step.participants.push_back(std::move(q));
    }
    step.lead_player = from->lead_player;
    if (auto receiver = pass_receiver(*from)) {
      TRY_ASSIGN(condition, ball_owned_by(*receiver));
      step.lead_player = *receiver;
      step.condition = std::move(condition);
    }
  }
  s.steps.push_back(std::move(step));
  return std::nullopt;
}

Change run(Setplay& s, const RemoveStep& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  if (s.steps.size() == 1) return Failure{"a setplay needs at least one step"};
  const std::uint32_t id = step->id;
  s.steps.erase(s.steps.begin() + c.at.step);
  if (!has_step_id(s, id)) {
    for (Step& st : s.steps)
      std::erase_if(st.transitions, [&](const Transition& t) {
        return t.kind == TransitionKind::next_step && t.next_step == id;
      });
  }
  return std::nullopt;
}

Change run(Setplay& s, const RenumberSteps&) {
  // The first step of each id gives that id its new number.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> renames;
  for (std::uint32_t i = 0; i < s.steps.size(); ++i) {
    const std::uint32_t old = s.steps[i].id;
    if (std::none_of(renames.begin(), renames.end(), [&](const auto& r) { return r.first == old; }))
      renames.emplace_back(old, i);
  }
  for (Step& st : s.steps)
    for (Transition& t : st.transitions)
      if (t.kind == TransitionKind::next_step)
        for (const auto& [from, to] : renames)
          if (t.next_step == from) {
            t.next_step = to;
            break;
          }
  for (std::uint32_t i = 0; i < s.steps.size(); ++i) s.steps[i].id = i;
  return std::nullopt;
}

Change run(Setplay& s, const AddTransition& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  Transition t;
  t.kind = c.kind;
  if (c.kind == TransitionKind::next_step) t.next_step = c.next_step;
  // No :condition: unconditional. `(true)` says the same, but the FC Portugal library
  // rejects a constant condition (W303).
  step->transitions.push_back(std::move(t));
  return std::nullopt;
}

Change run(Setplay& s, const RemoveTransition& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  (void)t;
  step->transitions.erase(step->transitions.begin() + c.at.transition);
  return std::nullopt;
}

Change run(Setplay& s, const MoveTransition& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  (void)t;
  if (c.to >= step->transitions.size())
    return Failure{"position " + num(c.to) + " is past the last transition of step " + num(step->id)};
  auto& list = step->transitions;
  Transition moved = std::move(list[c.at.transition]);
  list.erase(list.begin() + c.at.transition);
  list.insert(list.begin() + c.to, std::move(moved));
  return std::nullopt;
}

Change run(Setplay& s, const SetTransitionTarget& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  t->kind = c.kind;
  t->next_step = c.kind == TransitionKind::next_step ? c.next_step : 0;
  return std::nullopt;
}

}  // namespace setplay::edit::detail
