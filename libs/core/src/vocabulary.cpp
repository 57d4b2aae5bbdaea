// The tables behind vocabulary.hpp. Each vocabulary is written once, here; the region
// geometry of a profile is computed from its own dimensions so that rcss2d and msl
// never drift apart. docs/profiles.md describes every region and the convention.
#include "setplay/core/vocabulary.hpp"
#include "text_rules.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <string>

namespace setplay {

// ------------------------------------------------------------------------ play modes
namespace {

using PM = PlayMode;
constexpr auto kPlayModeNames = enum_names<PlayMode>({
    {PM::bko, "bko"},                     {PM::time_over, "time_over"},         {PM::play_on, "play_on"},
    {PM::ko_our, "ko_our"},               {PM::ko_our_after, "ko_our_after"},   {PM::ko_opp, "ko_opp"},
    {PM::ko_opp_after, "ko_opp_after"},   {PM::ki_our, "ki_our"},               {PM::ki_our_after, "ki_our_after"},
    {PM::ki_opp, "ki_opp"},               {PM::ki_opp_after, "ki_opp_after"},   {PM::fk_our, "fk_our"},
    {PM::fk_our_after, "fk_our_after"},   {PM::fk_opp, "fk_opp"},               {PM::fk_opp_after, "fk_opp_after"},
    {PM::ifk_our, "ifk_our"},             {PM::ifk_our_after, "ifk_our_after"}, {PM::ifk_opp, "ifk_opp"},
    {PM::ifk_opp_after, "ifk_opp_after"}, {PM::ck_our, "ck_our"},               {PM::ck_our_after, "ck_our_after"},
    {PM::ck_opp, "ck_opp"},               {PM::ck_opp_after, "ck_opp_after"},   {PM::gk_our, "gk_our"},
    {PM::gk_our_after, "gk_our_after"},   {PM::gk_opp, "gk_opp"},               {PM::gk_opp_after, "gk_opp_after"},
    {PM::gc_our, "gc_our"},               {PM::gc_opp, "gc_opp"},               {PM::ag_our, "ag_our"},
    {PM::ag_opp, "ag_opp"},
});
static_assert(kPlayModeNames.in_order() && kPlayModeNames.size() == static_cast<std::size_t>(PM::ag_opp) + 1);

constexpr auto kPlayModes = kPlayModeNames.names();

}  // namespace

std::string_view play_mode_name(PlayMode mode) { return kPlayModeNames.name(mode); }
std::optional<PlayMode> parse_play_mode(std::string_view name) { return kPlayModeNames.parse(name); }
std::span<const std::string_view> play_modes() { return kPlayModes; }

bool is_play_mode(std::string_view name) {
  const auto modes = play_modes();
  return std::find(modes.begin(), modes.end(), name) != modes.end();
}

namespace {
// The properties spelled in a name of the table: KIND_SIDE[_after].
constexpr PlayModeInfo describe_mode(std::string_view name) {
  PlayModeInfo info{name};
  std::string_view rest = name;
  if (rest.ends_with("_after")) {
    info.after = true;
    rest.remove_suffix(6);
  }
  if (rest.ends_with("_our")) info.side = ModeSide::our;
  else if (rest.ends_with("_opp")) info.side = ModeSide::opp;
  return info;
}
constexpr auto kPlayModeInfo = [] {
  std::array<PlayModeInfo, kPlayModes.size()> table{};
  for (std::size_t i = 0; i < kPlayModes.size(); ++i) table[i] = describe_mode(kPlayModes[i]);
  return table;
}();
static_assert(kPlayModeInfo[3].side == ModeSide::our && !kPlayModeInfo[3].after);  // ko_our
static_assert(kPlayModeInfo[6].side == ModeSide::opp && kPlayModeInfo[6].after);   // ko_opp_after
}  // namespace

PlayModeInfo play_mode_info(PlayMode mode) { return kPlayModeInfo[static_cast<std::size_t>(mode)]; }

PlayModeInfo play_mode_info(std::string_view name) {
  for (const PlayModeInfo& info : kPlayModeInfo)
    if (info.name == name) return info;
  return PlayModeInfo{name};
}

// ----------------------------------------------------------------------------- shapes
namespace {

using AA = ActionArgument;
using AV = ArgumentValue;
constexpr std::array<ActionArgumentInfo, kActionArgumentCount> kActionArguments = {{
    {AA::region, "region", "region", "region", AV::region, "R", "the region"},
    {AA::players, "players", "players", "players", AV::players, "L", "the players"},
    {AA::type, "type", "type", "type", AV::word, "T", "the type"},
    {AA::objects, "objects", "object", "objects", AV::objects, "O", "the object"},
    {AA::y, "y", "y", "value", AV::number, "D", "`:y`"},
    {AA::value, "value", "", "value", AV::number, "N", "a number"},
    {AA::actions, "actions", "", "actions", AV::actions, "A A ...", "at least one action"},
}};

static_assert([] {
  for (std::size_t i = 0; i < kActionArguments.size(); ++i)
    if (static_cast<std::size_t>(kActionArguments[i].argument) != i) return false;
  return true;
}());

// A shape's parameters: needed, optional, one of a needed group, at most one of a group.
template <class A>
constexpr ShapeParameter<A> need(A argument) { return {argument, true}; }
template <class A>
constexpr ShapeParameter<A> may(A argument) { return {argument, false}; }
template <class A>
constexpr ShapeParameter<A> one_of(A argument) { return {argument, true, true}; }
template <class A>
constexpr ShapeParameter<A> at_most_one_of(A argument) { return {argument, false, true}; }

constexpr std::array<ActionShape, 18> kActionShapes = {{
    {ActionKind::pos, "pos", {need(AA::region)}, 1, false},
    {ActionKind::bto, "bto", {one_of(AA::region), one_of(AA::players), may(AA::type)}, 3, true},
    {ActionKind::mark, "mark", {need(AA::players)}, 1, false},
    {ActionKind::markl, "markl", {one_of(AA::region), one_of(AA::players)}, 2, false},
    {ActionKind::markGoal, "markGoal", {}, 0, false},
    {ActionKind::oline, "oline", {need(AA::region)}, 1, false},
    {ActionKind::clear, "clear", {need(AA::region)}, 1, true},
    {ActionKind::hold, "hold", {}, 0, true},
    {ActionKind::dribble, "dribble", {need(AA::region)}, 1, true},
    {ActionKind::shoot, "shoot", {}, 0, true},
    {ActionKind::tackle, "tackle", {need(AA::players)}, 1, false},
    {ActionKind::intercept, "intercept", {}, 0, false},
    {ActionKind::receiveBall, "receiveBall", {}, 0, false},
    {ActionKind::stop, "stop", {}, 0, false},
    {ActionKind::attentionTo, "attentionTo", {one_of(AA::objects), one_of(AA::region)}, 2, false},
    {ActionKind::htype, "htype", {need(AA::value)}, 1, false},
    {ActionKind::seq, "seq", {need(AA::actions)}, 1, false},
    {ActionKind::moveToOffSideLine, "moveToOffSideLine", {need(AA::y)}, 1, false},
}};

// (name), (name :region R [:type T]) or (name :players L [:type T]): the type only with
// one of the two (the parser and the JSON decoder check that pairing themselves).
constexpr ActionShape kExtensionAction = {
    ActionKind::extension, "", {at_most_one_of(AA::region), at_most_one_of(AA::players), may(AA::type)}, 3, false};

using CA = ConditionArgument;
constexpr std::array<ConditionArgumentInfo, kConditionArgumentCount> kConditionArguments = {{
    {CA::players, "players", "players", "players", AV::players, "L", "the players"},
    {CA::from, "from", "from", "players", AV::players, "L", "`:from`"},
    {CA::to_players, "toPlayers", "to", "to", AV::players, "L", "`:to`"},
    {CA::to_region, "toRegion", "to", "region", AV::region, "R", "`:to`"},
    {CA::region, "region", "region", "region", AV::region, "R", "the region"},
    {CA::min, "min", "min", "min", AV::count, "N", "`:min`"},
    {CA::max, "max", "max", "max", AV::count, "N", "`:max`"},
    {CA::type, "type", "type", "type", AV::word, "T", "the type"},
    {CA::play_mode, "playMode", "", "playMode", AV::play_mode, "PLAY_MODE", "a play mode"},
    {CA::operands, "operands", "", "operands", AV::conditions, "C C ...", "the conditions"},
    {CA::operand, "operand", "", "operands", AV::condition, "C", "the condition"},
    {CA::comparison, "comparison", "", "subject", AV::comparison, "SUBJECT OP N", "the comparison"},
}};


constexpr std::array<ConditionShape, 14> kConditionShapes = {{
    {ConditionKind::true_, "true", {}, 0},
    {ConditionKind::false_, "false", {}, 0},
    {ConditionKind::ppos, "ppos", {need(CA::players), may(CA::min), may(CA::max), need(CA::region)}, 4},
    {ConditionKind::bpos, "bpos", {need(CA::region)}, 1},
    {ConditionKind::bowner, "bowner", {need(CA::players)}, 1},
    {ConditionKind::playm, "playm", {need(CA::play_mode)}, 1},
    {ConditionKind::canShoot, "canShoot", {need(CA::players)}, 1},
    {ConditionKind::canPassPl, "canPassPl", {need(CA::from), need(CA::to_players)}, 2},
    {ConditionKind::canPassReg, "canPassReg", {need(CA::from), need(CA::to_region)}, 2},
    {ConditionKind::and_, "and", {may(CA::operands)}, 1},
    {ConditionKind::or_, "or", {may(CA::operands)}, 1},
    {ConditionKind::not_, "not", {need(CA::operand)}, 1},
    {ConditionKind::compare, "", {need(CA::comparison)}, 1},
    {ConditionKind::nearOffsideLine, "nearOffsideLine", {need(CA::players)}, 1},
}};

// (name), (name :players L [:type T]) or (name :region R [:type T]): at most one of
// players and region, and the type only with one of them (the parser and the JSON
// decoder check that pairing themselves).
constexpr ConditionShape kExtensionCondition = {
    ConditionKind::extension, "", {at_most_one_of(CA::players), at_most_one_of(CA::region), may(CA::type)}, 3};

constexpr std::array<std::string_view, 4> kCompareSubjects = {"time", "our_goals", "opp_goals",
                                                             "goal_diff"};
constexpr std::array<std::string_view, 6> kCompareOps = {"<", "<=", "==", "!=", ">=", ">"};
constexpr std::array<std::string_view, 3> kPassTypes = {"normal", "fast", "slow"};

}  // namespace

std::span<const ActionShape> action_shapes() { return kActionShapes; }

std::span<const ActionArgumentInfo> action_arguments() { return kActionArguments; }

const ActionArgumentInfo& action_argument(ActionArgument argument) {
  return kActionArguments[static_cast<std::size_t>(argument)];
}

namespace {
// ":keyword P", or the placeholder alone for a positional argument.
std::string argument_text(std::string_view keyword, std::string_view placeholder) {
  return keyword.empty() ? std::string(placeholder) : ":" + std::string(keyword) + " " + std::string(placeholder);
}

// A shape's arguments as text: optional ones in brackets, an `either` group as one: A | B.
template <class Shape, class Info>
std::string summary_of(const Shape& shape, Info&& info_of) {
  std::string out, group;
  bool group_required = false;
  const auto flush = [&] {
    if (group.empty()) return;
    if (!out.empty()) out += ' ';
    out += group_required ? group : "[" + group + "]";
    group.clear();
  };
  bool in_either = false;
  for (const auto& p : shape.arguments()) {
    const auto& info = info_of(p.argument);
    const std::string part = argument_text(info.keyword, info.placeholder);
    if (p.either && in_either) {
      group += " | " + part;
      continue;
    }
    flush();
    in_either = p.either;
    group = part;
    group_required = p.required;
  }
  flush();
  return out;
}
}  // namespace

std::string action_summary(const ActionShape& shape) { return summary_of(shape, action_argument); }

bool has_argument(const Action& action, ActionArgument argument) {
  switch (argument) {
    case ActionArgument::region: return action.region.has_value();
    case ActionArgument::players: return !action.players.empty();
    case ActionArgument::type: return action.type.has_value();
    case ActionArgument::objects: return !action.objects.empty();
    case ActionArgument::y:
    case ActionArgument::value: return action.value.has_value();
    case ActionArgument::actions: return !action.actions.empty();
  }
  return false;
}

const ActionShape* find_action(std::string_view name) {
  for (const ActionShape& shape : kActionShapes)
    if (text_rules::same_text(shape.name, name)) return &shape;
  return nullptr;
}

const ActionShape& action_shape(ActionKind kind) {
  for (const ActionShape& shape : kActionShapes)
    if (shape.kind == kind) return shape;
  return kExtensionAction;
}

std::span<const ConditionShape> condition_shapes() { return kConditionShapes; }

std::span<const ConditionArgumentInfo> condition_arguments() { return kConditionArguments; }

const ConditionArgumentInfo& condition_argument(ConditionArgument argument) {
  return kConditionArguments[static_cast<std::size_t>(argument)];
}

const ConditionShape* find_condition_json(std::string_view cond) {
  for (const ConditionShape& shape : kConditionShapes)
    if (shape.json_name() == cond) return &shape;
  return nullptr;
}

std::string condition_summary(const ConditionShape& shape) { return summary_of(shape, condition_argument); }

bool has_argument(const Condition& c, ConditionArgument argument) {
  switch (argument) {
    case CA::players:
    case CA::from: return !c.players.empty();
    case CA::to_players: return !c.to_players.empty();
    case CA::to_region:
    case CA::region: return c.region.has_value();
    case CA::min: return c.min.has_value();
    case CA::max: return c.max.has_value();
    case CA::type: return c.type.has_value();
    case CA::play_mode: return !c.play_mode.empty();
    case CA::operands:
    case CA::operand: return !c.operands.empty();
    case CA::comparison: return c.kind == ConditionKind::compare || !c.subject.empty();
  }
  return false;
}

const ConditionShape* find_condition(std::string_view name) {
  if (name.empty()) return nullptr;
  for (const ConditionShape& shape : kConditionShapes)
    if (text_rules::same_text(shape.name, name)) return &shape;
  // A comparison's head is its subject: `(time > 100)`.
  if (std::find(kCompareSubjects.begin(), kCompareSubjects.end(), name) != kCompareSubjects.end())
    return &condition_shape(ConditionKind::compare);
  return nullptr;
}

const ConditionShape& condition_shape(ConditionKind kind) {
  for (const ConditionShape& shape : kConditionShapes)
    if (shape.kind == kind) return shape;
  return kExtensionCondition;
}

std::span<const std::string_view> compare_subjects() { return kCompareSubjects; }

std::span<const std::string_view> compare_ops() { return kCompareOps; }

std::string_view compare_op_text(CompareOp op) {
  const auto index = static_cast<std::size_t>(op);
  return index < kCompareOps.size() ? kCompareOps[index] : "==";  // a cast beyond the enum
}

std::optional<CompareOp> parse_compare_op(std::string_view text) {
  for (std::size_t i = 0; i < kCompareOps.size(); ++i)
    if (kCompareOps[i] == text) return static_cast<CompareOp>(i);
  return std::nullopt;
}

std::span<const std::string_view> pass_types() { return kPassTypes; }

// --------------------------------------------------------------------- field profiles
namespace {

// Kick-ins and corners are taken on or just outside the lines: the outer bands and
// halves reach this far beyond the field.
constexpr double kOuterMargin = 1.0;

// Counter-clockwise in the (x, y) plane; rectangles start at their minimum corner.
std::vector<Vec2> rectangle(double x0, double y0, double x1, double y1) {
  return {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
}

// Also snaps rounding noise (sin 180 degrees) and -0 to a plain 0, so that JSON and
// printed coordinates read `0`.
std::vector<Vec2> counter_clockwise(std::vector<Vec2> polygon) {
  for (Vec2& v : polygon) {
    if (std::abs(v.x) < 1e-9) v.x = 0;
    if (std::abs(v.y) < 1e-9) v.y = 0;
  }
  double twice_area = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    twice_area += a.x * b.y - b.x * a.y;
  }
  if (twice_area < 0) std::reverse(polygon.begin(), polygon.end());
  return polygon;
}

// Names are string_views into the profile's own storage of composed names, because the
// thesis names are built from parts (our_ + leftwing + _back).
struct RegionBuilder {
  std::vector<NamedRegionGeometry>& regions;
  std::vector<std::string>& names;  // stable storage: reserved up front

  void add(std::string name, std::vector<Vec2> polygon, bool outside = false) {
    names.push_back(std::move(name));
    regions.push_back({names.back(), counter_clockwise(std::move(polygon)), outside});
  }
};

// The composed names must outlive the profiles; one store per profile, never resized
// after it has been filled (reserve covers every region).
struct ProfileStorage {
  std::vector<std::string> names;
};

FieldProfile make_profile(std::string_view name, std::string_view description, double length,
                          double width, double goal_width, double penalty_length,
                          double penalty_width, double goal_area_length, double goal_area_width,
                          double centre_circle, ProfileStorage& storage) {
  FieldProfile p;
  p.name = name;
  p.description = description;
  p.length = length;
  p.width = width;
  p.goal_width = goal_width;
  p.penalty_area_length = penalty_length;
  p.penalty_area_width = penalty_width;
  p.goal_area_length = goal_area_length;
  p.goal_area_width = goal_area_width;
  p.center_circle_radius = centre_circle;

  storage.names.reserve(256);
  RegionBuilder b{p.named_regions, storage.names};
  const double hl = length / 2, hw = width / 2, m = kOuterMargin;

  // --- shared by both vocabularies
  b.add("field", rectangle(-hl, -hw, hl, hw));
  b.add("outside", rectangle(-hl, -hw, hl, hw), /*outside=*/true);
  b.add("our_middle_field", rectangle(-hl, -hw, 0, hw));
  b.add("their_middle_field", rectangle(0, -hw, hl, hw));
  b.add("our_penalty_box", rectangle(-hl, -penalty_width / 2, -hl + penalty_length, penalty_width / 2));
  b.add("their_penalty_box", rectangle(hl - penalty_length, -penalty_width / 2, hl, penalty_width / 2));

  // --- the library's (agent2d) geometry
  b.add("left", rectangle(-hl - m, -hw - m, hl + m, 0));
  b.add("right", rectangle(-hl - m, 0, hl + m, hw + m));
  {
    const std::array<std::string_view, 6> y_bands = {"far_left",     "mid_left",  "centre_left",
                                                     "centre_right", "mid_right", "far_right"};
    for (int i = 0; i < 6; ++i) {
      double y0 = -hw + width * i / 6, y1 = -hw + width * (i + 1) / 6;
      if (i == 0) y0 -= m;
      if (i == 5) y1 += m;
      b.add(std::string(y_bands[i]), rectangle(-hl, y0, hl, y1));
    }
    // our_middle/their_middle are these bands; the thesis' middle lanes are named
    // only in their composed forms (our_middle_back ...), see docs/profiles.md.
    const std::array<std::string_view, 6> x_bands = {"our_back",    "our_middle",   "our_front",
                                                     "their_front", "their_middle", "their_back"};
    for (int i = 0; i < 6; ++i)
      b.add(std::string(x_bands[i]),
            rectangle(-hl + length * i / 6, -hw, -hl + length * (i + 1) / 6, hw));
  }
  {
    // Nine 10-degree slices each side, from their goal's centre out to a third of the
    // field length; sl_1/sr_1 lie along the goal line, sl_9/sr_9 along the x axis.
    const Vec2 apex{hl, 0};
    const double radius = length / 3;
    const auto ray = [&](double degrees) {
      const double a = degrees * std::numbers::pi / 180;
      return Vec2{apex.x + radius * std::cos(a), apex.y + radius * std::sin(a)};
    };
    for (int k = 1; k <= 9; ++k)
      b.add("sl_" + std::to_string(k), {apex, ray(-90.0 - 10 * (k - 1)), ray(-90.0 - 10 * k)});
    for (int k = 9; k >= 1; --k)
      b.add("sr_" + std::to_string(k), {apex, ray(90.0 + 10 * (k - 1)), ray(90.0 + 10 * k)});
  }

  // --- the thesis BNF names. Lanes across y: a wing is outside the penalty area's
  // width, the middle lane within it. Depth bands in a half: back (nearest that side's
  // own goal line), middle, front (nearest the halfway line), as the agent2d x-bands.
  {
    const double lane = penalty_width / 2;
    struct Lane {
      std::string_view name;
      double y0, y1;
    };
    const std::array<Lane, 3> lanes = {{{"leftwing", -hw, -lane},
                                        {"middle", -lane, lane},
                                        {"rightwing", lane, hw}}};
    struct Side {
      std::string_view prefix;
      double sign;  // -1: our half (x < 0), +1: their half
    };
    const std::array<Side, 2> sides = {{{"our_", -1}, {"their_", 1}}};
    const double third = hl / 3;  // depth of a back/middle/front band in a half
    for (const Side& side : sides) {
      // x extent of depth band d (0 back, 1 middle, 2 front) in this half
      const auto depth = [&](int d) {
        const double near_goal = side.sign * (hl - third * d);
        const double towards_centre = side.sign * (hl - third * (d + 1));
        return std::pair{std::min(near_goal, towards_centre), std::max(near_goal, towards_centre)};
      };
      const double half_x0 = side.sign < 0 ? -hl : 0, half_x1 = side.sign < 0 ? 0 : hl;
      for (const Lane& l : lanes) {
        if (l.name != "middle")  // our_middle is the agent2d x-band (added above)
          b.add(std::string(side.prefix) + std::string(l.name),
                rectangle(half_x0, l.y0, half_x1, l.y1));
        const std::array<std::string_view, 3> depth_names = {"_back", "_middle", "_front"};
        for (int d = 0; d < 3; ++d) {
          if (l.name == "middle" && d == 1) continue;  // no our_middle_middle in the BNF
          const auto [x0, x1] = depth(d);
          b.add(std::string(side.prefix) + std::string(l.name) + std::string(depth_names[d]),
                rectangle(x0, l.y0, x1, l.y1));
        }
      }
      // The middle lane's back and front bands split at y = 0 into left and right.
      for (int d : {0, 2}) {
        const auto [x0, x1] = depth(d);
        const std::string base =
            std::string(side.prefix) + (d == 0 ? "middle_back" : "middle_front");
        b.add(base + "_left", rectangle(x0, -lane, x1, 0));
        b.add(base + "_right", rectangle(x0, 0, x1, lane));
      }
      // The penalty box across y: left and right of the goal area, and the goal
      // area's width in between; the goal area itself; three target strips in the
      // goal mouth, one goal-line-deep strip each.
      const double line = side.sign * hl;
      const double box_inner = side.sign * (hl - penalty_length);
      const double goal_area_inner = side.sign * (hl - goal_area_length);
      const double strip_inner = side.sign * (hl - std::min(1.0, goal_area_length / 4));
      const double ga = goal_area_width / 2, pa = penalty_width / 2, g = goal_width / 2;
      const auto span_x = [&](double a, double c) { return std::pair{std::min(a, c), std::max(a, c)}; };
      const auto [bx0, bx1] = span_x(line, box_inner);
      b.add(std::string(side.prefix) + "left_box", rectangle(bx0, -pa, bx1, -ga));
      b.add(std::string(side.prefix) + "center_box", rectangle(bx0, -ga, bx1, ga));
      b.add(std::string(side.prefix) + "right_box", rectangle(bx0, ga, bx1, pa));
      const auto [gx0, gx1] = span_x(line, goal_area_inner);
      b.add(std::string(side.prefix) + "goalie_area", rectangle(gx0, -ga, gx1, ga));
      const auto [sx0, sx1] = span_x(line, strip_inner);
      b.add(std::string(side.prefix) + "goal_left", rectangle(sx0, -g, sx1, -g / 3));
      b.add(std::string(side.prefix) + "goal_center", rectangle(sx0, -g / 3, sx1, g / 3));
      b.add(std::string(side.prefix) + "goal_right", rectangle(sx0, g / 3, sx1, g));
    }
  }
  b.add("defensive_third", rectangle(-hl, -hw, -hl / 3, hw));
  b.add("middle_third", rectangle(-hl / 3, -hw, hl / 3, hw));
  b.add("attacking_third", rectangle(hl / 3, -hw, hl, hw));

  p.aliases = {{"opp_penalty_box", "their_penalty_box"},
               {"our_goal_box", "our_goalie_area"},
               {"opp_goal_box", "their_goalie_area"}};
  return p;
}

std::vector<FieldProfile> build_profiles() {
  static ProfileStorage rcss_storage, msl_storage;
  std::vector<FieldProfile> profiles;

  FieldProfile rcss = make_profile("rcss2d", "RoboCup 2D simulation league (rcssserver defaults)",
                                   105, 68, 14.02, 16.5, 40.32, 5.5, 18.32, 9.15, rcss_storage);
  rcss.cycle_seconds = 0.1;
  rcss.player_speed_max = 10.5;  // 1.05 m/cycle
  rcss.player_radius = 0.3;
  rcss.player_accel_max = 60;  // dash_power_rate 0.006 × power 100: 0.6 m a cycle, each cycle
  rcss.player_decay = 0.4;
  rcss.keeper_catch_distance = 1.3;
  rcss.offside = true;
  rcss.kick_seen_after_cycles = 2;
  rcss.turn_cycles = 1;
  rcss.ball_speed_max = 30.0;  // 3.0 m/cycle
  rcss.ball_decay = 0.94;
  rcss.ball_radius = 0.085;
  rcss.kickable_distance = 0.7;
  rcss.max_pass_distance = 35;
  // As our helios-base player kicks (programs/helios_player): 0.6, 1.0 and 1.5 m a cycle.
  rcss.pass_arrival_slow = 6.0;
  rcss.pass_arrival_normal = 10.0;
  rcss.pass_arrival_fast = 15.0;
  rcss.players_per_team = 11;
  profiles.push_back(std::move(rcss));

  FieldProfile msl = make_profile("msl", "RoboCup Middle-Size league (CAMBADA robots)", 18, 12, 2,
                                  2.25, 6.5, 0.75, 3.5, 2, msl_storage);
  msl.cycle_seconds = 0.04;
  msl.player_speed_max = 2.0;
  msl.player_radius = 0.485 / 2;
  msl.ball_speed_max = 8.0;
  msl.ball_decay = 0.985;  // per 40 ms cycle: a rolling ball on carpet
  msl.ball_radius = 0.11;
  msl.kickable_distance = msl.player_radius + msl.ball_radius + 0.05;
  msl.max_pass_distance = 12;
  msl.pass_arrival_slow = 0.8;  // a tenth, a quarter and half of the top speed
  msl.pass_arrival_normal = 2.0;
  msl.pass_arrival_fast = 4.0;
  msl.players_per_team = 5;
  profiles.push_back(std::move(msl));
  return profiles;
}

const std::vector<FieldProfile>& profiles_table() {
  static const std::vector<FieldProfile> table = build_profiles();
  return table;
}

}  // namespace

std::span<const FieldProfile> field_profiles() { return profiles_table(); }

std::span<const std::string_view> profile_names() {
  static const std::vector<std::string_view> names = [] {
    std::vector<std::string_view> out;
    for (const FieldProfile& profile : profiles_table()) out.push_back(profile.name);
    return out;
  }();
  return names;
}

const std::string& profile_names_text() {
  static const std::string text = [] {
    std::string out;
    for (std::string_view name : profile_names()) out += (out.empty() ? "" : ", ") + std::string(name);
    return out;
  }();
  return text;
}

const FieldProfile* find_profile(std::string_view name) {
  for (const FieldProfile& profile : profiles_table())
    if (text_rules::same_text(profile.name, name)) return &profile;
  return nullptr;
}

const FieldProfile& default_profile() { return profiles_table().front(); }

// Aliases resolve to their canonical region, so a preview of an SPlanner file still
// finds `opp_penalty_box`; the validator warns about the alias separately.
const NamedRegionGeometry* find_named_region(const FieldProfile& profile, std::string_view name) {
  for (const NamedRegionGeometry& region : profile.named_regions)
    if (text_rules::same_text(region.name, name)) return &region;
  for (const RegionAlias& alias : profile.aliases)
    if (text_rules::same_text(alias.alias, name)) return find_named_region(profile, alias.canonical);
  return nullptr;
}

}  // namespace setplay
