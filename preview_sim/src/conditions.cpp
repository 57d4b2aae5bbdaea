// Conditions on the simulated world, and the points and regions they are made of.
#include <algorithm>
#include <cmath>
#include <limits>

#include "simulation.hpp"

namespace setplay::preview {
namespace {

double compare_value(std::string_view subject, std::uint32_t cycle, int our, int opp) {
  if (subject == "time") return cycle;
  if (subject == "our_goals") return our;
  if (subject == "opp_goals") return opp;
  return our - opp;  // goal_diff
}

bool compare(double lhs, CompareOp op, double rhs) {
  switch (op) {
    case CompareOp::lt: return lhs < rhs;
    case CompareOp::le: return lhs <= rhs;
    case CompareOp::eq: return lhs == rhs;
    case CompareOp::ne: return lhs != rhs;
    case CompareOp::ge: return lhs >= rhs;
    case CompareOp::gt: return lhs > rhs;
  }
  return false;
}

std::string condition_name(const Condition& c) {
  if (c.kind == ConditionKind::compare)
    return c.subject + " " + std::string(compare_op_text(c.op)) + " " + std::to_string(c.operand);
  if (!c.name.empty()) return c.name;
  return std::string(condition_shape(c.kind).name);
}

}  // namespace

double Simulation::resolve_number(const Number& number) {
  if (!number.is_param()) return number.value;
  auto it = scenario_.parameters.find(number.param);
  if (it == scenario_.parameters.end()) return 0;
  return it->second.number;
}

Vec2 Simulation::resolve_point(const Point& point) {
  return std::visit(
      [&](const auto& p) -> Vec2 {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, PointXY>) {
          return {resolve_number(p.x), resolve_number(p.y)};
        } else if constexpr (std::is_same_v<T, PointBall>) {
          return ball_position_;
        } else if constexpr (std::is_same_v<T, PointOfPlayer>) {
          Agent* agent = p.player.is_role() ? find_role(p.player.role)
                                            : find_agent(p.player.team, p.player.number);
          return agent ? agent->position : ball_position_;
        } else if constexpr (std::is_same_v<T, PointRelative>) {
          return resolve_point(*p.origin) + Vec2{resolve_number(p.x), resolve_number(p.y)};
        } else if constexpr (std::is_same_v<T, PointVariable> || std::is_same_v<T, PointParam>) {
          if constexpr (std::is_same_v<T, PointVariable>) {
            if (p.value) return resolve_point(**p.value);
          }
          auto it = scenario_.parameters.find(p.name);
          if (it == scenario_.parameters.end()) return ball_position_;
          if (it->second.kind == ParameterValue::Kind::region && it->second.region)
            return centre(resolve_region(*it->second.region), ball_position_);
          return it->second.point;
        } else {  // PointArithmetic: component by component
          const Vec2 a = resolve_point(*p.lhs), b = resolve_point(*p.rhs);
          switch (p.op) {
            case '-': return a - b;
            case '*': return {a.x * b.x, a.y * b.y};
            case '/': return {b.x != 0 ? a.x / b.x : a.x, b.y != 0 ? a.y / b.y : a.y};
            default: return a + b;
          }
        }
      },
      point.value);
}

Shape Simulation::resolve_region(const Region& region) {
  Shape shape;
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, Point>) {
          shape.kind = Shape::Kind::point;
          shape.point = resolve_point(r);
        } else if constexpr (std::is_same_v<T, RegionNamed>) {
          if (const NamedRegionGeometry* named = find_named_region(profile_, r.name)) {
            shape.kind = named->outside ? Shape::Kind::outside : Shape::Kind::polygon;
            shape.polygon = named->polygon;
          }
        } else if constexpr (std::is_same_v<T, RegionVariable> || std::is_same_v<T, RegionParam>) {
          if constexpr (std::is_same_v<T, RegionVariable>) {
            if (r.value) {
              shape = resolve_region(**r.value);
              return;
            }
          }
          auto it = scenario_.parameters.find(r.name);
          if (it == scenario_.parameters.end()) return;
          if (it->second.kind == ParameterValue::Kind::region && it->second.region) {
            shape = resolve_region(*it->second.region);
          } else {
            shape.kind = Shape::Kind::point;
            shape.point = it->second.point;
          }
        } else if constexpr (std::is_same_v<T, Arc>) {
          shape.kind = Shape::Kind::arc;
          shape.point = resolve_point(r.center);
          shape.radius_small = resolve_number(r.radius_small);
          shape.radius_large = resolve_number(r.radius_large);
          shape.angle_begin = resolve_number(r.angle_begin);
          shape.angle_span = resolve_number(r.angle_span);
        } else if constexpr (std::is_same_v<T, Triangle>) {
          shape.kind = Shape::Kind::polygon;
          for (const Point& p : r.points) shape.polygon.push_back(resolve_point(p));
        } else {  // Rectangle: two opposite corners
          if (r.points.size() < 2) return;
          const Vec2 a = resolve_point(r.points[0]), b = resolve_point(r.points[1]);
          const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
          const double y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
          shape.kind = Shape::Kind::polygon;
          shape.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
        }
      },
      region.value);
  return shape;
}

std::vector<Agent*> Simulation::resolve_players(const std::vector<PlayerRef>& refs) {
  std::vector<Agent*> result;
  auto add = [&](Agent* agent) {
    if (agent && std::find(result.begin(), result.end(), agent) == result.end())
      result.push_back(agent);
  };
  for (const PlayerRef& ref : refs) {
    if (ref.is_role()) {
      add(find_role(ref.role));
    } else if (ref.number == 0) {  // the wildcard: every player of that team
      for (Agent& agent : agents_)
        if (agent.team == ref.team) add(&agent);
    } else {
      add(find_agent(ref.team, ref.number));
    }
  }
  return result;
}

double Simulation::pass_speed(double distance, std::string_view type) const {
  // The ball should arrive with a speed that depends on the type; from the decay
  // d per cycle, a kick of v0 (per cycle) covers d (v0 - v_end) / (1 - d) until it has
  // slowed to v_end.
  const double max_per_cycle = profile_.ball_speed_max * dt();
  const double arrive = max_per_cycle * (type == "fast" ? 0.5 : type == "slow" ? 0.1 : 0.25);
  const double d = profile_.ball_decay;
  const double v0 = d < 1 ? arrive + distance * (1 - d) / d : arrive;
  return std::min(v0, max_per_cycle) / dt();
}

namespace {
// Cycles a ball kicked at v0 (m per cycle) needs to cover s metres; infinity if it stops first.
double cycles_to_travel(double s, double v0, double decay) {
  if (s <= 0) return 0;
  if (v0 <= 0) return std::numeric_limits<double>::infinity();
  if (decay >= 1) return s / v0;
  const double remaining = 1 - s * (1 - decay) / (decay * v0);
  if (remaining <= 0) return std::numeric_limits<double>::infinity();
  return std::log(remaining) / std::log(decay);
}
}  // namespace

bool Simulation::lane_free(Vec2 from, Vec2 to, double speed, bool to_receiver) {
  const double total = distance(from, to);
  if (total < 1e-6) return true;
  // Opponents need a moment to read a kick: 0.3 s, as a human-like reaction.
  const double reaction = 0.3 / dt();
  // Ties go to the passer: an opponent must be a cycle ahead of the ball and the receiver.
  // (A shot has no receiver to win ties for, and the keeper is as quick as the reaction.)
  const double margin = to_receiver ? 1.0 : 0.0;
  const double run_per_cycle = profile_.player_speed_max * dt();
  const double reach = profile_.kickable_distance;
  // Points within the receiver's control range are the receiver's.
  const double end = to_receiver ? total - reach : total;
  if (end <= 0) return true;
  const int samples = std::clamp(static_cast<int>(std::ceil(end)), 4, 64);
  for (int i = 1; i <= samples; ++i) {
    const double s = end * i / samples;
    const Vec2 q = from + (to - from) * (s / total);
    const double ball_cycles = cycles_to_travel(s, speed * dt(), profile_.ball_decay);
    if (!std::isfinite(ball_cycles)) return false;  // the kick dies before it gets there
    const double receiver_cycles = to_receiver ? std::max(0.0, distance(to, q) - reach) / run_per_cycle
                                               : std::numeric_limits<double>::infinity();
    for (const Agent& agent : agents_) {
      if (agent.team != Team::opp) continue;
      const double gap = distance(agent.position, q) - reach;
      // Standing on the path: the ball runs into its reach (and the engine lets it take it).
      if (gap <= 0 && receiver_cycles > 0) return false;
      const double opp_cycles = gap / run_per_cycle + reaction;
      if (opp_cycles + margin <= ball_cycles && opp_cycles + margin <= receiver_cycles) return false;
    }
  }
  return true;
}

std::optional<Vec2> Simulation::open_goal_point(Vec2 from) {
  const double x = profile_.length / 2;
  const double half = profile_.goal_width / 2 - 2 * profile_.ball_radius;
  std::optional<Vec2> best;
  double best_clearance = -1;
  // From the centre outwards, so that ties go to the middle of the goal.
  for (int i = 0; i <= 14; ++i) {
    const int k = (i + 1) / 2 * (i % 2 == 1 ? 1 : -1);
    const Vec2 g{x, half * k / 7.0};
    if (distance(from, g) > shoot_range()) continue;
    if (!lane_free(from, g, profile_.ball_speed_max, false)) continue;
    double clearance = std::numeric_limits<double>::infinity();
    for (const Agent& agent : agents_)
      if (agent.team == Team::opp) clearance = std::min(clearance, distance_to_segment(agent.position, from, g));
    if (!best || clearance > best_clearance + 1e-9) {
      best = g;
      best_clearance = clearance;
    }
  }
  return best;
}

double Simulation::offside_line_x() {
  std::vector<double> xs;
  for (const Agent& agent : agents_)
    if (agent.team == Team::opp) xs.push_back(agent.position.x);
  std::sort(xs.begin(), xs.end(), std::greater<>());
  // Missing defenders count as standing on their goal line.
  while (xs.size() < 2) xs.push_back(profile_.length / 2);
  return std::max({xs[1], ball_position_.x, 0.0});
}

bool Simulation::evaluate(const Condition& c, ConditionReport* report) {
  auto sub = [&](const Condition& operand) -> bool {
    if (!report) return evaluate(operand, nullptr);
    report->operands.emplace_back();
    return evaluate(operand, &report->operands.back());
  };
  const double point_tolerance = std::max(profile_.kickable_distance, 2 * profile_.player_radius);
  bool value = false;
  switch (c.kind) {
    case ConditionKind::true_: value = true; break;
    case ConditionKind::false_: value = false; break;
    case ConditionKind::ppos: {
      const auto players = resolve_players(c.players);
      const Shape shape = c.region ? resolve_region(**c.region) : Shape{};
      std::uint32_t inside = 0;
      for (const Agent* agent : players)
        if (contains(shape, agent->position, point_tolerance)) ++inside;
      bool wildcard = false;
      for (const PlayerRef& ref : c.players) wildcard = wildcard || (!ref.is_role() && ref.number == 0);
      const std::uint32_t min = c.min.value_or(wildcard ? 1u : static_cast<std::uint32_t>(players.size()));
      const std::uint32_t max = c.max.value_or(std::numeric_limits<std::uint32_t>::max());
      value = !players.empty() && inside >= min && inside <= max;
      break;
    }
    case ConditionKind::bpos: {
      const Shape shape = c.region ? resolve_region(**c.region) : Shape{};
      value = contains(shape, ball_position_, profile_.kickable_distance);
      break;
    }
    case ConditionKind::bowner: {
      const auto players = resolve_players(c.players);
      value = owner_ && std::find(players.begin(), players.end(), owner_) != players.end();
      break;
    }
    case ConditionKind::playm: value = play_mode_ == c.play_mode; break;
    case ConditionKind::canShoot: {
      for (Agent* agent : resolve_players(c.players)) {
        const Vec2 from = owner_ == agent ? ball_position_ : agent->position;
        if (distance(from, their_goal()) <= shoot_range() + profile_.goal_width / 2 &&
            open_goal_point(from)) {
          value = true;
          break;
        }
      }
      break;
    }
    case ConditionKind::canPassPl:
    case ConditionKind::canPassReg: {
      std::vector<Vec2> targets;
      if (c.kind == ConditionKind::canPassPl) {
        for (Agent* to : resolve_players(c.to_players)) targets.push_back(to->position);
      } else if (c.region) {
        targets.push_back(centre(resolve_region(**c.region), ball_position_));
      }
      for (Agent* from : resolve_players(c.players)) {
        const Vec2 origin = owner_ == from ? ball_position_ : from->position;
        for (Vec2 target : targets) {
          const double d = distance(origin, target);
          if (d < 1e-6 || d > profile_.max_pass_distance) continue;
          if (lane_free(origin, target, pass_speed(d, "normal"))) value = true;
        }
        if (value) break;
      }
      break;
    }
    case ConditionKind::and_: {
      value = true;
      for (const Condition& operand : c.operands) {
        const bool v = sub(operand);
        value = value && v;
        if (!value && !report) break;
      }
      break;
    }
    case ConditionKind::or_: {
      for (const Condition& operand : c.operands) {
        const bool v = sub(operand);
        value = value || v;
        if (value && !report) break;
      }
      break;
    }
    case ConditionKind::not_: value = c.operands.empty() ? true : !sub(c.operands[0]); break;
    case ConditionKind::compare:
      value = compare(compare_value(c.subject, cycle_, our_goals_, opp_goals_), c.op,
                      static_cast<double>(c.operand));
      break;
    case ConditionKind::nearOffsideLine: {
      const double line = offside_line_x();
      const double tolerance = 4 * profile_.player_radius;
      for (const Agent* agent : resolve_players(c.players))
        if (std::fabs(agent->position.x - line) <= tolerance) value = true;
      break;
    }
    case ConditionKind::extension: {
      if (std::find(unsupported_conditions_.begin(), unsupported_conditions_.end(), c.name) ==
          unsupported_conditions_.end()) {
        unsupported_conditions_.push_back(c.name);
        JsonLine line = event("unsupported_condition");
        line.field("condition", c.name).field("value", false).end_object();
        emit(line);
      }
      value = false;
      break;
    }
  }
  if (report) {
    report->name = condition_name(c);
    report->value = value;
  }
  return value;
}

}  // namespace setplay::preview
