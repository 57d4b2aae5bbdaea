// Conditions on a robot's view of the world, and the pass and shot judgement they use
// (docs/preview.md, "Conditions on the simulated world"). Moved here from the preview so
// that the preview and a team's agent evaluate them with one implementation.
#include <algorithm>
#include <cmath>
#include <limits>

#include "setplay/exec/world.hpp"

namespace setplay::exec {
namespace {

double compare_value(std::string_view subject, std::uint32_t cycle, Score score) {
  if (subject == "time") return cycle;
  if (subject == "our_goals") return score.our;
  if (subject == "opp_goals") return score.opp;
  return score.our - score.opp;  // goal_diff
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

std::optional<std::uint32_t> number_of(const RoleTable& roles, std::string_view role) {
  for (const auto& [name, number] : roles)
    if (name == role) return number;
  return std::nullopt;
}

const PlayerState* Situation::find(Team team, std::uint32_t number) const {
  for (const PlayerState& player : world_.players())
    if (player.team == team && player.number == number) return &player;
  return nullptr;
}

const PlayerState* Situation::find_role(std::string_view role) const {
  const auto number = number_of(roles_, role);
  return number ? find(Team::our, *number) : nullptr;
}

std::vector<const PlayerState*> Situation::resolve_players(const std::vector<PlayerRef>& refs) const {
  std::vector<const PlayerState*> result;
  auto add = [&](const PlayerState* player) {
    if (player && std::find(result.begin(), result.end(), player) == result.end()) result.push_back(player);
  };
  for (const PlayerRef& ref : refs) {
    if (ref.is_role()) {
      add(find_role(ref.role));
    } else if (ref.number == 0) {  // the wildcard: every player of that team
      for (const PlayerState& player : world_.players())
        if (player.team == ref.team) add(&player);
    } else {
      add(find(ref.team, ref.number));
    }
  }
  return result;
}

bool Situation::owns(const PlayerState* player) const {
  const auto owner = world_.ball_owner();
  return player && owner && owner->team == player->team && owner->number == player->number;
}

std::optional<Vec2> Situation::player_position(const PlayerRef& player) const {
  const PlayerState* found = player.is_role() ? find_role(player.role) : find(player.team, player.number);
  if (!found) return std::nullopt;
  if (!knows(*found)) {
    dereference_unknown(*found);
    return std::nullopt;
  }
  return found->position;
}

const PlayerState* Situation::viewer_state() const { return viewer_ ? find(Team::our, viewer_) : nullptr; }

bool Situation::knows(const PlayerState& player) const {
  if (viewer_ == 0 || player.team != Team::our || player.number == viewer_ || !std::isfinite(semantics_.sight))
    return true;
  const PlayerState* self = viewer_state();
  return !self || distance(self->position, player.position) <= semantics_.sight;
}

void Situation::dereference_unknown(const PlayerState& player) const {
  if (semantics_.unknown_position_crashes && crashed_ == 0) crashed_ = player.number;
}

std::string Situation::crash_reason() const {
  return "player " + std::to_string(viewer_) + " used the position of player " + std::to_string(crashed_) +
         ", which it does not know (beyond " + std::to_string(static_cast<int>(semantics_.sight)) +
         " m), and crashed";
}

// ---- the rows' conditions
bool thesis_bowner(const Situation& situation, const PlayerState& player) { return situation.owns(&player); }

bool thesis_can_shoot(const Situation& situation, const PlayerState& player) {
  const FieldProfile& profile = situation.field();
  const Vec2 goal{profile.length / 2, 0};
  const Vec2 from = situation.owns(&player) ? situation.ball_position() : player.position;
  return distance(from, goal) <= situation.shoot_range() + profile.goal_width / 2 &&
         situation.open_goal_point(from).has_value();
}

bool thesis_can_pass_to(const Situation& situation, const PlayerState& from, const PlayerState& to) {
  const Vec2 origin = situation.owns(&from) ? situation.ball_position() : from.position;
  const double d = distance(origin, to.position);
  if (d < 1e-6 || d > situation.field().max_pass_distance) return false;
  return situation.lane_free(origin, to.position, situation.pass_speed(d, "normal"));
}

namespace {
// The library's ball owner: within 2.0 m of the ball, the ball slower than 2 m a cycle.
constexpr double kLibraryOwnerDistance = 2.0;
constexpr double kLibraryOwnerBallSpeed = 2.0;  // m per cycle
}  // namespace

bool fcportugal_bowner(const Situation& situation, const PlayerState& player) {
  if (!situation.knows(player)) return false;  // no position: not the owner (no crash)
  const FieldProfile& profile = situation.field();
  const double per_cycle = length(situation.world().ball_velocity()) * profile.cycle_seconds;
  return per_cycle < kLibraryOwnerBallSpeed &&
         distance(player.position, situation.ball_position()) <= kLibraryOwnerDistance;
}

bool fcportugal_can_shoot(const Situation& situation, const PlayerState& player) {
  // `bowner L` and L in their penalty box; the box test dereferences L's position, so
  // both are judged (no lane, no goal check).
  if (!situation.knows(player)) {
    situation.dereference_unknown(player);
    return false;
  }
  Region box;
  box.value = RegionNamed{"their_penalty_box"};
  const bool inside = contains(resolve_region(box, situation), player.position, 0);
  return fcportugal_bowner(situation, player) && inside;
}

bool fcportugal_can_pass_to(const Situation& situation, const PlayerState& from, const PlayerState& to) {
  // "I own the ball, I am in :from, and a kick reaches a receiver's seen position":
  // the evaluating robot itself, no opponent and no lane check.
  if (situation.viewer() != 0 && (from.team != Team::our || from.number != situation.viewer())) return false;
  if (&from == &to || !fcportugal_bowner(situation, from) || !situation.knows(to)) return false;
  const FieldProfile& profile = situation.field();
  // A full-speed kick's whole travel: v0 / (1 - decay) (rcss2d: 3.0 m a cycle, 0.94: 50 m).
  const double v0 = profile.ball_speed_max * profile.cycle_seconds;
  const double reach = profile.ball_decay < 1 ? v0 / (1 - profile.ball_decay) : profile.max_pass_distance;
  const double d = distance(situation.ball_position(), to.position);
  return d > 1e-6 && d <= reach;
}

double Situation::pass_arrival_speed(std::string_view type) const {
  const FieldProfile& profile = world_.profile();
  return type == "fast" ? profile.pass_arrival_fast : type == "slow" ? profile.pass_arrival_slow : profile.pass_arrival_normal;
}

double Situation::pass_speed(double distance, std::string_view type) const {
  // The ball should arrive with a speed that depends on the type; from the decay
  // d per cycle, a kick of v0 (per cycle) covers d (v0 - v_end) / (1 - d) until it has
  // slowed to v_end.
  const FieldProfile& profile = world_.profile();
  const double dt = profile.cycle_seconds;
  const double max_per_cycle = profile.ball_speed_max * dt;
  const double arrive = pass_arrival_speed(type) * dt;
  const double d = profile.ball_decay;
  const double v0 = d < 1 ? arrive + distance * (1 - d) / d : arrive;
  return std::min(v0, max_per_cycle) / dt;
}

bool Situation::lane_free(Vec2 from, Vec2 to, double speed, bool to_receiver) const {
  const FieldProfile& profile = world_.profile();
  const double dt = profile.cycle_seconds;
  const double total = distance(from, to);
  if (total < 1e-6) return true;
  // Opponents need a moment to read a kick: 0.3 s, as a human-like reaction.
  const double reaction = 0.3 / dt;
  // Ties go to the passer: an opponent must be a cycle ahead of the ball and the receiver.
  // (A shot has no receiver to win ties for, and the keeper is as quick as the reaction.)
  const double margin = to_receiver ? 1.0 : 0.0;
  const double run_per_cycle = profile.player_speed_max * dt;
  const double reach = profile.kickable_distance;
  // Points within the receiver's control range are the receiver's.
  const double end = to_receiver ? total - reach : total;
  if (end <= 0) return true;
  const int samples = std::clamp(static_cast<int>(std::ceil(end)), 4, 64);
  // Without opponents only the kick's reach can close the lane, and the ball that gets to
  // the last sample got to every one before it: one sample instead of up to 64 logarithms.
  const bool any_opponent = std::any_of(world_.players().begin(), world_.players().end(),
                                        [](const PlayerState& player) { return player.team == Team::opp; });
  // (The loop's last sample, end * i / samples at i = samples, written the same way so the
  // answer is bit for bit the loop's.)
  if (!any_opponent) return std::isfinite(cycles_to_travel(end * samples / samples, speed * dt, profile.ball_decay));
  for (int i = 1; i <= samples; ++i) {
    const double s = end * i / samples;
    const Vec2 q = from + (to - from) * (s / total);
    const double ball_cycles = cycles_to_travel(s, speed * dt, profile.ball_decay);
    if (!std::isfinite(ball_cycles)) return false;  // the kick dies before it gets there
    const double receiver_cycles = to_receiver ? std::max(0.0, distance(to, q) - reach) / run_per_cycle
                                               : std::numeric_limits<double>::infinity();
    for (const PlayerState& player : world_.players()) {
      if (player.team != Team::opp) continue;
      const double gap = distance(player.position, q) - reach;
      // Standing on the path: the ball runs into its reach (and the engine lets it take it).
      if (gap <= 0 && receiver_cycles > 0) return false;
      const double opp_cycles = gap / run_per_cycle + reaction;
      if (opp_cycles + margin <= ball_cycles && opp_cycles + margin <= receiver_cycles) return false;
    }
  }
  return true;
}

std::optional<Vec2> Situation::open_goal_point(Vec2 from) const {
  const FieldProfile& profile = world_.profile();
  const double x = profile.length / 2;
  const double half = profile.goal_width / 2 - 2 * profile.ball_radius;
  std::optional<Vec2> best;
  double best_clearance = -1;
  // From the centre outwards, so that ties go to the middle of the goal.
  for (int i = 0; i <= 14; ++i) {
    const int k = (i + 1) / 2 * (i % 2 == 1 ? 1 : -1);
    const Vec2 g{x, half * k / 7.0};
    if (distance(from, g) > shoot_range()) continue;
    if (!lane_free(from, g, profile.ball_speed_max, false)) continue;
    double clearance = std::numeric_limits<double>::infinity();
    for (const PlayerState& player : world_.players())
      if (player.team == Team::opp) clearance = std::min(clearance, distance_to_segment(player.position, from, g));
    if (!best || clearance > best_clearance + 1e-9) {
      best = g;
      best_clearance = clearance;
    }
  }
  return best;
}

double Situation::offside_line_x() const {
  std::vector<double> xs;
  for (const PlayerState& player : world_.players())
    if (player.team == Team::opp) xs.push_back(player.position.x);
  std::sort(xs.begin(), xs.end(), std::greater<>());
  // Missing defenders count as standing on their goal line.
  while (xs.size() < 2) xs.push_back(world_.profile().length / 2);
  return std::max({xs[1], world_.ball().x, 0.0});
}

namespace {

// One evaluation's context: the operands are judged through `sub` (which records their
// reports when a report is asked for), extensions are listed in `unsupported`.
struct Judging {
  const Situation& situation;
  ConditionReport* report = nullptr;
  std::vector<std::string>* unsupported = nullptr;
  const FieldProfile& profile() const { return situation.world().profile(); }
  bool reporting() const { return report != nullptr; }
  bool sub(const Condition& operand) const {
    if (!report) return situation.evaluate(operand, nullptr, unsupported);
    report->operands.emplace_back();
    return situation.evaluate(operand, &report->operands.back(), unsupported);
  }
};

bool judge_true(const Judging&, const Condition&) { return true; }
bool judge_false(const Judging&, const Condition&) { return false; }

bool judge_ppos(const Judging& j, const Condition& c) {
  const Situation& s = j.situation;
  const auto players = s.resolve_players(c.players);
  // The library tests each listed mate's position: one it does not know kills it.
  for (const PlayerState* player : players)
    if (!s.knows(*player)) s.dereference_unknown(*player);
  const Shape shape = c.region ? resolve_region(**c.region, s) : Shape{};
  const double point_tolerance = std::max(j.profile().kickable_distance, 2 * j.profile().player_radius);
  std::uint32_t inside = 0;
  for (const PlayerState* player : players)
    if (contains(shape, player->position, point_tolerance)) ++inside;
  bool wildcard = false;
  for (const PlayerRef& ref : c.players) wildcard = wildcard || (!ref.is_role() && ref.number == 0);
  const std::uint32_t min = c.min.value_or(wildcard ? 1u : static_cast<std::uint32_t>(players.size()));
  const std::uint32_t max = c.max.value_or(std::numeric_limits<std::uint32_t>::max());
  return !players.empty() && inside >= min && inside <= max;
}

bool judge_bpos(const Judging& j, const Condition& c) {
  const Shape shape = c.region ? resolve_region(**c.region, j.situation) : Shape{};
  return contains(shape, j.situation.world().ball(), j.profile().kickable_distance);
}

bool judge_bowner(const Judging& j, const Condition& c) {
  bool value = false;
  for (const PlayerState* player : j.situation.resolve_players(c.players))
    if (j.situation.semantics().bowner(j.situation, *player)) value = true;
  return value;
}

bool judge_playm(const Judging& j, const Condition& c) { return j.situation.world().play_mode() == c.play_mode; }

bool judge_can_shoot(const Judging& j, const Condition& c) {
  for (const PlayerState* player : j.situation.resolve_players(c.players))
    if (j.situation.semantics().can_shoot(j.situation, *player)) return true;
  return false;
}

bool judge_can_pass_to_players(const Judging& j, const Condition& c) {
  const auto receivers = j.situation.resolve_players(c.to_players);
  for (const PlayerState* from : j.situation.resolve_players(c.players)) {
    bool value = false;
    for (const PlayerState* to : receivers)
      if (j.situation.semantics().can_pass_to(j.situation, *from, *to)) value = true;
    if (value) return true;
  }
  return false;
}

bool judge_can_pass_to_region(const Judging& j, const Condition& c) {
  const Situation& s = j.situation;
  const Vec2 ball = s.world().ball();
  std::vector<Vec2> targets;
  if (c.region) targets.push_back(centre(resolve_region(**c.region, s), ball));
  for (const PlayerState* from : s.resolve_players(c.players)) {
    const Vec2 origin = s.owns(from) ? ball : from->position;
    bool value = false;
    for (Vec2 target : targets) {
      const double d = distance(origin, target);
      if (d < 1e-6 || d > j.profile().max_pass_distance) continue;
      if (s.lane_free(origin, target, s.pass_speed(d, "normal"))) value = true;
    }
    if (value) return true;
  }
  return false;
}

// and/or judge every operand when a report is asked for (each gets its value), else stop
// at the first that decides.
bool judge_and(const Judging& j, const Condition& c) {
  bool value = true;
  for (const Condition& operand : c.operands) {
    const bool v = j.sub(operand);
    value = value && v;
    if (!value && !j.reporting()) break;
  }
  return value;
}

bool judge_or(const Judging& j, const Condition& c) {
  bool value = false;
  for (const Condition& operand : c.operands) {
    const bool v = j.sub(operand);
    value = value || v;
    if (value && !j.reporting()) break;
  }
  return value;
}

bool judge_not(const Judging& j, const Condition& c) { return c.operands.empty() ? true : !j.sub(c.operands[0]); }

bool judge_compare(const Judging& j, const Condition& c) {
  const WorldView& world = j.situation.world();
  return compare(compare_value(c.subject, world.time(), world.score()), c.op, static_cast<double>(c.operand));
}

bool judge_near_offside_line(const Judging& j, const Condition& c) {
  const double line = j.situation.offside_line_x();
  const double tolerance = 4 * j.profile().player_radius;
  for (const PlayerState* player : j.situation.resolve_players(c.players))
    if (std::fabs(player->position.x - line) <= tolerance) return true;
  return false;
}

// Extension conditions are false; their names are listed.
bool judge_extension(const Judging& j, const Condition& c) {
  if (j.unsupported) j.unsupported->push_back(c.name);
  return false;
}

// One evaluator per condition kind, in the kind's order (like the preview's skill table).
struct ConditionEvaluator {
  ConditionKind kind;
  bool (*judge)(const Judging&, const Condition&);
};
constexpr ConditionEvaluator kEvaluators[] = {
    {ConditionKind::true_, judge_true},
    {ConditionKind::false_, judge_false},
    {ConditionKind::ppos, judge_ppos},
    {ConditionKind::bpos, judge_bpos},
    {ConditionKind::bowner, judge_bowner},
    {ConditionKind::playm, judge_playm},
    {ConditionKind::canShoot, judge_can_shoot},
    {ConditionKind::canPassPl, judge_can_pass_to_players},
    {ConditionKind::canPassReg, judge_can_pass_to_region},
    {ConditionKind::and_, judge_and},
    {ConditionKind::or_, judge_or},
    {ConditionKind::not_, judge_not},
    {ConditionKind::compare, judge_compare},
    {ConditionKind::nearOffsideLine, judge_near_offside_line},
    {ConditionKind::extension, judge_extension},
};
constexpr bool evaluators_complete() {
  for (std::size_t i = 0; i < std::size(kEvaluators); ++i)
    if (static_cast<std::size_t>(kEvaluators[i].kind) != i) return false;
  return std::size(kEvaluators) == static_cast<std::size_t>(ConditionKind::extension) + 1;
}
static_assert(evaluators_complete(), "one evaluator per ConditionKind, in its order");

}  // namespace

bool Situation::evaluate(const Condition& c, ConditionReport* report, std::vector<std::string>* unsupported) const {
  const Judging judging{*this, report, unsupported};
  const bool value = kEvaluators[static_cast<std::size_t>(c.kind)].judge(judging, c);
  if (report) {
    report->name = condition_name(c);
    report->value = value;
  }
  return value;
}

}  // namespace setplay::exec
