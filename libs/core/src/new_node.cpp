// New nodes from the kinds' rows: each required argument gets the value its kind of value
// has in a new node (new_node.hpp says which).
#include "setplay/core/new_node.hpp"

#include <algorithm>

#include "setplay/core/vocabulary.hpp"
#include "text_rules.hpp"

namespace setplay {
namespace {

// The setplay's n-th declared role (n = 0, 1), else its first, else our player 1.
std::vector<PlayerRef> role_list(const Setplay& setplay, std::size_t n) {
  std::vector<const PlayerRef*> roles;
  for (const PlayerRef& p : setplay.players)
    if (p.is_role()) roles.push_back(&p);
  PlayerRef player;
  if (roles.empty()) {
    player.number = 1;
  } else {
    player.role = roles[std::min(n, roles.size() - 1)]->role;
  }
  return {player};
}

Region point_region(double x, double y) {
  Region region;
  region.value = Point{PointXY{Number{x, {}}, Number{y, {}}}, {}};
  return region;
}

Region named_region(std::string name) {
  Region region;
  region.value = RegionNamed{std::move(name)};
  return region;
}

// Of a one-of group: a player before an object before the rest, else the first listed.
int preference(ArgumentValue value) {
  switch (value) {
    case ArgumentValue::players: return 0;
    case ArgumentValue::objects: return 1;
    default: return 2;
  }
}

}  // namespace

std::optional<Action> new_action(std::string_view name, const Setplay& setplay) {
  const ActionShape* shape = find_action(name);
  if (shape == nullptr) return std::nullopt;
  Action action;
  action.kind = shape->kind;
  action.name = std::string(shape->name);
  const ActionParameter* chosen = nullptr;
  for (const ActionParameter& p : shape->arguments())
    if (p.either && p.required &&
        (!chosen || preference(action_argument(p.argument).value) < preference(action_argument(chosen->argument).value)))
      chosen = &p;
  for (const ActionParameter& p : shape->arguments()) {
    if (!p.required || (p.either && &p != chosen)) continue;
    switch (p.argument) {
      case ActionArgument::region: action.region = Box<Region>(point_region(0, 0)); break;
      case ActionArgument::players: action.players = role_list(setplay, 0); break;
      case ActionArgument::type: action.type = std::string(pass_types().front()); break;
      case ActionArgument::objects: action.objects = {AttentionObject{}}; break;  // the ball
      case ActionArgument::y:
      case ActionArgument::value: action.value = Number{0, {}}; break;
      case ActionArgument::actions: {
        Action hold;
        hold.kind = ActionKind::hold;
        hold.name = std::string(action_shape(ActionKind::hold).name);
        action.actions = {hold};
        break;
      }
    }
  }
  return action;
}

std::optional<Condition> new_condition(std::string_view name, const Setplay& setplay) {
  const ConditionShape* shape = find_condition_json(name);
  Condition condition;
  if (shape == nullptr) {
    // A head no row has, written as an identifier: a team's own condition, kept as is.
    if (!text_rules::is_name(name) || find_condition(name) != nullptr) return std::nullopt;
    condition.kind = ConditionKind::extension;
    condition.name = std::string(name);
    return condition;
  }
  condition.kind = shape->kind;
  condition.name = std::string(shape->name);
  const auto truth = [] {
    Condition t;
    t.kind = ConditionKind::true_;
    t.name = std::string(condition_shape(ConditionKind::true_).name);
    return t;
  };
  for (const ConditionParameter& p : shape->arguments()) {
    const ConditionArgumentInfo& info = condition_argument(p.argument);
    // and/or: two operands, though none is required (one would be the operand itself).
    if (!p.required && info.value != ArgumentValue::conditions) continue;
    switch (p.argument) {
      case ConditionArgument::players:
      case ConditionArgument::from: condition.players = role_list(setplay, 0); break;
      case ConditionArgument::to_players: condition.to_players = role_list(setplay, 1); break;
      case ConditionArgument::to_region:
      case ConditionArgument::region: condition.region = Box<Region>(named_region("field")); break;
      case ConditionArgument::min: condition.min = 0; break;
      case ConditionArgument::max: condition.max = 0; break;
      case ConditionArgument::type: condition.type = std::string(pass_types().front()); break;
      case ConditionArgument::play_mode: condition.play_mode = std::string(play_mode_name(PlayMode::play_on)); break;
      case ConditionArgument::operands: condition.operands = {truth(), truth()}; break;
      case ConditionArgument::operand: condition.operands = {truth()}; break;
      case ConditionArgument::comparison:
        condition.subject = std::string(compare_subjects().front());
        condition.name = condition.subject;  // as the parser names a comparison
        condition.op = CompareOp::gt;
        condition.operand = 0;
        break;
    }
  }
  return condition;
}

}  // namespace setplay
