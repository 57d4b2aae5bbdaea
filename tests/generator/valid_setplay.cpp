#include "valid_setplay.hpp"

#include <algorithm>
#include <set>
#include <string>
#include <utility>

namespace setplay::testgen {
namespace {

bool is_opponent(const PlayerRef& p) { return !p.is_role() && p.team == Team::opp; }

// Roles never contain '#', so no role collides with an explicit player's key.
std::string key_of(const PlayerRef& p) {
  if (p.is_role()) return p.role;
  std::string key = std::to_string(p.number);
  key += '#';
  return key;
}

void repair(Region& region);

void repair(Point& point) {
  if (auto* rel = std::get_if<PointRelative>(&point.value)) repair(*rel->origin);
  if (auto* var = std::get_if<PointVariable>(&point.value); var && var->value) repair(**var->value);
  if (auto* arith = std::get_if<PointArithmetic>(&point.value)) {
    repair(*arith->lhs);
    repair(*arith->rhs);
  }
}

void repair(Region& region) {
  if (auto* arc = std::get_if<Arc>(&region.value)) {
    repair(arc->center);
    Number& small = arc->radius_small;
    Number& large = arc->radius_large;
    if (!small.is_param() && small.value < 0) small.value = -small.value;
    if (!large.is_param() && large.value < 0) large.value = -large.value;
    if (!small.is_param() && !large.is_param() && small.value > large.value) std::swap(small, large);
    Number& span = arc->angle_span;
    if (!span.is_param()) span.value = std::clamp(span.value, -360.0, 360.0);
  }
  if (auto* point = std::get_if<Point>(&region.value)) repair(*point);
  if (auto* var = std::get_if<RegionVariable>(&region.value); var && var->value) repair(**var->value);
  if (auto* tri = std::get_if<Triangle>(&region.value))
    for (Point& p : tri->points) repair(p);
  if (auto* rec = std::get_if<Rectangle>(&region.value))
    for (Point& p : rec->points) repair(p);
}

void repair(Condition& condition) {
  if (condition.region) repair(**condition.region);
  if (condition.min && condition.max && *condition.min > *condition.max)
    std::swap(*condition.min, *condition.max);
  for (Condition& sub : condition.operands) repair(sub);
}

void repair(Action& action) {
  if (action.region) repair(**action.region);
  for (Action& sub : action.actions) repair(sub);
}

void repair(Step& step, const PlayerRef* fallback) {
  std::set<std::string> seen;
  std::erase_if(step.participants, [&](const Participant& p) {
    return is_opponent(p.player) || !seen.insert(key_of(p.player)).second;
  });
  for (Participant& p : step.participants)
    if (p.at) repair(*p.at);
  if (step.participants.empty() && fallback != nullptr) step.participants.push_back({*fallback, {}, {}});
  const bool lead_takes_part =
      step.lead_player && std::any_of(step.participants.begin(), step.participants.end(),
                                      [&](const Participant& p) { return p.player == *step.lead_player; });
  if (!lead_takes_part && !step.participants.empty()) step.lead_player = step.participants.front().player;
  if (step.abort_time != 0 && step.wait_time > step.abort_time) step.wait_time = step.abort_time;
  if (step.condition) repair(*step.condition);
  for (Transition& t : step.transitions) {
    if (t.condition) repair(*t.condition);
    for (Directive& d : t.directives) {
      std::erase_if(d.players, is_opponent);
      for (Action& a : d.actions) repair(a);
    }
    std::erase_if(t.directives, [](const Directive& d) { return d.players.empty(); });
  }
}

}  // namespace

void make_valid(Setplay& setplay) {
  if (setplay.steps.empty()) return;
  // Execution starts at step 0: shift the ids (and the transitions to them) down.
  std::uint32_t lowest = setplay.steps.front().id;
  for (const Step& s : setplay.steps) lowest = std::min(lowest, s.id);
  for (Step& s : setplay.steps) {
    s.id -= lowest;
    for (Transition& t : s.transitions)
      if (t.kind == TransitionKind::next_step && t.next_step >= lowest) t.next_step -= lowest;
  }
  const PlayerRef* fallback = nullptr;
  for (const PlayerRef& p : setplay.players)
    if (!is_opponent(p)) {
      fallback = &p;
      break;
    }
  for (Step& s : setplay.steps) repair(s, fallback);
  if (setplay.abort_condition) repair(*setplay.abort_condition);
}

}  // namespace setplay::testgen
