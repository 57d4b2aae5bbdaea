// setplay::validate: reference and consistency checks over a parsed document. Every
// finding is a Diagnostic with a stable code, documented in docs/diagnostics.md; codes
// are never reused. The walk carries the innermost span seen so far, so a node that was
// built without a span (C++ or JSON input) still gets the nearest located parent.
#include <algorithm>
#include <array>
#include <bitset>
#include <charconv>
#include <cmath>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "agent_checks.hpp"
#include "setplay/core/diagnostic_codes.hpp"
#include "check_stream.hpp"
#include "finding_text.hpp"
#include "setplay/core/setplay.hpp"
#include "model_walk.hpp"
#include "text_rules.hpp"
#include "validator_suggest.hpp"

namespace setplay {
namespace {

using detail::did_you_mean;
using text_rules::concat;

using finding_text::most_specific;
using finding_text::player_text;
using finding_text::quoted;
using finding_text::same_player;
using finding_text::shown;

// Equal for the same role or the same explicit player.
struct PlayerKey {
  std::string_view role;  // empty for an explicit player
  Team team = Team::our;
  std::uint32_t number = 0;
  auto operator<=>(const PlayerKey&) const = default;
};
PlayerKey player_key(const PlayerRef& player) {
  if (player.is_role()) return {player.role};
  return {{}, player.team, player.number};
}

// For each of `keys`, in order, whether it repeats an earlier one. Sorted with their
// indices rather than inserted into a node-based set: a setplay's players or steps cost
// one allocation, not one each.
template <class Key>
std::vector<bool> repeats(std::vector<std::pair<Key, std::uint32_t>>& keys) {
  std::sort(keys.begin(), keys.end());
  std::vector<bool> repeated(keys.size(), false);
  for (std::size_t i = 1; i < keys.size(); ++i)
    if (keys[i].first == keys[i - 1].first) repeated[keys[i].second] = true;
  return repeated;
}
// The same for items and their keys, without allocating for the few that a setplay's
// players, parameters or a step's participants mostly are: compared pairwise then.
class Repeats {
 public:
  template <class Item, class KeyOf>
  Repeats(const std::vector<Item>& items, KeyOf key_of) : count_(items.size()) {
    if (count_ <= kFew) {
      for (std::size_t i = 1; i < count_; ++i)
        for (std::size_t j = 0; j < i && !few_[i]; ++j) few_[i] = key_of(items[j]) == key_of(items[i]);
      return;
    }
    std::vector<std::pair<decltype(key_of(items.front())), std::uint32_t>> keys;
    keys.reserve(count_);
    for (std::size_t i = 0; i < count_; ++i) keys.emplace_back(key_of(items[i]), static_cast<std::uint32_t>(i));
    many_ = repeats(keys);
  }
  bool operator[](std::size_t i) const { return count_ <= kFew ? few_[i] : many_[i]; }

 private:
  static constexpr std::size_t kFew = 32;
  std::size_t count_;
  std::bitset<kFew> few_;
  std::vector<bool> many_;
};

// A setplay's steps by id (the first of each id), sorted.
using StepIds = std::vector<std::pair<std::uint32_t, const Step*>>;
constexpr std::size_t kStepIdsListed = 10;  // in E214's note
const Step* step_with(const StepIds& by_id, std::uint32_t id) {
  const auto at = std::lower_bound(by_id.begin(), by_id.end(), id,
                                   [](const auto& entry, std::uint32_t wanted) { return entry.first < wanted; });
  return at != by_id.end() && at->first == id ? at->second : nullptr;
}

// Sorted names: a few are scanned (same_text mostly stops at the length), more are
// searched.
bool contains(const std::vector<std::string_view>& sorted, std::string_view name) {
  if (sorted.size() <= 16)
    return std::any_of(sorted.begin(), sorted.end(), [&](std::string_view s) { return text_rules::same_text(s, name); });
  return std::binary_search(sorted.begin(), sorted.end(), name);
}


// Checks one setplay. Holds what the references are resolved against.
class SetplayChecker {
 public:
  SetplayChecker(const Setplay& setplay, const FieldProfile& profile, Diagnostics& out)
      : setplay_(setplay), field_(profile), out_(out) {}

  bool read_profile() const { return profile_read_; }

  void run() {
    const Span here = setplay_.span;
    declare_parameters(here);
    declare_players(here);
    if (setplay_.abort_condition) check_condition(*setplay_.abort_condition, here);
    check_steps(here);
  }

 private:
  // ----------------------------------------------------------------------- reporting
  // By reference down to the one move into the finding: tens of thousands of findings,
  // each passed through two calls.
  void report(Severity severity, std::string_view code, Span span, std::string&& message,
              std::string&& hint = {}) {
    // Braces, not emplace_back's parentheses: clang before 16 has no aggregate init by ().
    out_.push_back({severity, std::string(code), std::move(message), span, std::move(hint)});
  }
  void error(std::string_view code, Span span, std::string&& message, std::string&& hint = {}) {
    report(Severity::error, code, span, std::move(message), std::move(hint));
  }
  void warning(std::string_view code, Span span, std::string&& message, std::string&& hint = {}) {
    report(Severity::warning, code, span, std::move(message), std::move(hint));
  }

  // ---------------------------------------------------------------------- declarations
  void declare_parameters(Span outer) {
    const auto& declared = setplay_.parameters;
    const Repeats repeated(declared, [](const Parameter& p) { return std::string_view(p.name); });
    for (std::size_t i = 0; i < declared.size(); ++i) {
      const Parameter& parameter = declared[i];
      const Span here = most_specific(parameter.span, outer);
      if (repeated[i]) {
        error(diagnostic_code("E221"), here, "parameter " + quoted(parameter.name) + " is declared twice");
        continue;
      }
      parameters_.emplace_back(parameter.name, parameter.type);
      parameter_names_.push_back(parameter.name);
      if (parameter.type == ParamType::point)
        warning(diagnostic_code("W301"), here,
                "point parameter " + quoted(parameter.name) +
                    " (ptVar): the FC Portugal library builds it wrongly, and throws "
                    "std::bad_alloc when it is not the first parameter",
                "write the points themselves, or make it a region parameter "
                "(regVar :name " + shown(parameter.name) + ")");
    }
    std::sort(parameters_.begin(), parameters_.end());
  }

  const ParamType* parameter_type(std::string_view name) const {
    const auto at = std::lower_bound(parameters_.begin(), parameters_.end(), name,
                                     [](const auto& entry, std::string_view wanted) { return entry.first < wanted; });
    return at != parameters_.end() && at->first == name ? &at->second : nullptr;
  }

  void declare_players(Span outer) {
    const auto& declared = setplay_.players;
    const Repeats repeated(declared, player_key);
    std::vector<std::pair<std::string_view, const PlayerRef*>> roles;  // sorted below
    for (std::size_t i = 0; i < declared.size(); ++i) {
      const PlayerRef& player = declared[i];
      const Span here = most_specific(player.span, outer);
      if (repeated[i]) {
        error(diagnostic_code("E202"), here, "player " + player_text(player) + " is declared twice");
        continue;
      }
      if (player.is_role()) {
        role_names_.push_back(player.role);
        roles.emplace_back(player.role, &player);
      } else {
        check_explicit_player(player, here);
      }
    }
    std::sort(roles.begin(), roles.end());  // a name's extensions follow it
    roles_.reserve(roles.size());
    for (const auto& [role, _] : roles) roles_.push_back(role);
    // The FC Portugal library resolves a bare role name by prefix: `Player1` would
    // silently stand for `Player10` there.
    for (auto it = roles.begin(); it != roles.end(); ++it) {
      const auto next = std::next(it);
      if (next == roles.end() || !next->first.starts_with(it->first)) continue;
      warning(diagnostic_code("W203"), most_specific(it->second->span, outer),
              "role " + quoted(it->first) + " is a prefix of role " + quoted(next->first) +
                  "; the FC Portugal library matches bare role names by prefix",
              "rename one of them so that neither name starts with the other (`setplay fmt` "
              "then writes every reference as (playerRole :roleName ...), which is safe)");
    }
  }

  void check_explicit_player(const PlayerRef& player, Span here) {
    if (player.number > 11) {
      error(diagnostic_code("E204"), here,
            "player number " + std::to_string(player.number) + " is out of range",
            "numbers are 1 to 11, or 0 for all players of the team");
    } else if (player.number > static_cast<std::uint32_t>(profile().players_per_team)) {
      warning(diagnostic_code("W205"), here,
              "player number " + std::to_string(player.number) + " does not exist in profile " +
                  quoted(profile().name),
              "a team has " + std::to_string(profile().players_per_team) + " players there");
    }
  }

  // ------------------------------------------------------------------------- nesting
  // Text is capped at 256 parentheses by the parser, but a model built in code or
  // decoded from JSON is not; the walk is recursive, so it stops at a depth no real
  // setplay reaches and says so once, instead of exhausting the stack.
  static constexpr int kMaxNesting = 512;

  class NestingGuard {
   public:
    NestingGuard(SetplayChecker& checker, Span here) : checker_(checker) {
      if (++checker_.nesting_ > kMaxNesting && !checker_.nesting_reported_) {
        checker_.nesting_reported_ = true;
        checker_.error(diagnostic_code("E263"), here,
                       "conditions, actions, points or regions are nested more than " +
                           std::to_string(kMaxNesting) + " levels deep; the rest is not checked");
      }
    }
    ~NestingGuard() { --checker_.nesting_; }
    NestingGuard(const NestingGuard&) = delete;
    NestingGuard& operator=(const NestingGuard&) = delete;
    bool too_deep() const { return checker_.nesting_ > kMaxNesting; }

   private:
    SetplayChecker& checker_;
  };

  // ------------------------------------------------------------------------- players
  void check_player(const PlayerRef& player, Span outer) {
    const Span here = most_specific(player.span, outer);
    if (!player.is_role()) {
      check_explicit_player(player, here);
      return;
    }
    if (contains(roles_, player.role)) return;
    std::string hint = did_you_mean(player.role, role_names_);
    if (hint.empty()) hint = "declare it in the setplay's :players list";
    error(diagnostic_code("E201"), here, "role " + quoted(player.role) + " is not declared", std::move(hint));
  }

  // Only our own players can be told what to do.
  void check_our_player(const PlayerRef& player, Span outer, std::string_view what) {
    if (player.is_role() || player.team == Team::our) return;
    error(diagnostic_code("E206"), most_specific(player.span, outer),
          concat("opponent ", player_text(player), " cannot ", what),
          "opponents appear only in conditions and in actions such as mark or tackle");
  }

  void check_players(const std::vector<PlayerRef>& players, Span outer) {
    for (const PlayerRef& player : players) check_player(player, outer);
  }

  // ---------------------------------------------------------------------- parameters
  // What a bare name must be, where it is used.
  enum class Use { number, point, region };

  static std::string_view use_text(Use use) {
    switch (use) {
      case Use::number: return "a number";
      case Use::point: return "a point";
      case Use::region: return "a region";
    }
    return "";
  }

  void check_parameter_use(const std::string& name, Use use, Span here) {
    const ParamType* found = parameter_type(name);
    if (found == nullptr) {
      std::string hint = did_you_mean(name, parameter_names_);
      // A bare name that means something else is the likelier mistake.
      if (use != Use::number && contains(roles_, name))
        hint = quoted(name) + " is a role; its position is (pt :player " + shown(name) + ")";
      else if (use == Use::region && find_named_region(profile(), name) != nullptr)
        hint = "a named region is written (regNamed :name " + shown(name) + ")";
      if (hint.empty()) hint = "declare it in the setplay's :parameters list";
      error(diagnostic_code("E220"), here, "parameter " + quoted(name) + " is not declared", std::move(hint));
      return;
    }
    const ParamType type = *found;
    const bool numeric = type == ParamType::integer || type == ParamType::decimal;
    const bool fits = (use == Use::number && numeric) ||
                      (use == Use::point && type == ParamType::point) ||
                      (use == Use::region && (type == ParamType::region || type == ParamType::point));
    if (!fits) {
      error(diagnostic_code("E222"), here,
            std::string(param_type_name(type)) + " parameter " + quoted(name) + " is used as " +
                std::string(use_text(use)));
      return;
    }
    if (use == Use::region && type == ParamType::point)
      warning(diagnostic_code("W223"), here,
              "point parameter " + quoted(name) + " is used as a region; the FC Portugal library "
              "crashes on a bare point parameter where a region is expected",
              "write it as a point: (ptVar :name " + shown(name) + ")");
  }

  // A variable without a value refers to a parameter of that name.
  void check_variable_use(const std::string& name, Use use, Span here) {
    const ParamType* found = parameter_type(name);
    if (found == nullptr) {
      std::string hint = did_you_mean(name, parameter_names_);
      if (hint.empty()) hint = "declare it in :parameters or give it a :value";
      warning(diagnostic_code("W224"), here, concat("variable `", name, "` has no value and no parameter of that name"),
              std::move(hint));
      return;
    }
    const ParamType type = *found;
    const bool fits = (use == Use::point && type == ParamType::point) ||
                      (use == Use::region && (type == ParamType::region || type == ParamType::point));
    if (!fits)
      error(diagnostic_code("E222"), here,
            std::string(param_type_name(type)) + " parameter " + quoted(name) + " is used as " +
                std::string(use_text(use)));
  }

  void check_number(const Number& number, Span here) {
    if (number.is_param()) check_parameter_use(number.param, Use::number, here);
  }

  // -------------------------------------------------------------------------- points
  // `position`: the point stands for a place on the pitch (not an operand of arithmetic).
  void check_point(const Point& point, Span outer, bool position) {
    const Span here = most_specific(point.span, outer);
    const NestingGuard nesting(*this, here);
    if (nesting.too_deep()) return;
    std::visit(
        [&](const auto& p) {
          using T = std::decay_t<decltype(p)>;
          if constexpr (std::is_same_v<T, PointXY>) {
            check_number(p.x, here);
            check_number(p.y, here);
            if (position && !p.x.is_param() && !p.y.is_param()) check_on_field(p.x.value, p.y.value, here);
          } else if constexpr (std::is_same_v<T, PointOfPlayer>) {
            check_player(p.player, here);
          } else if constexpr (std::is_same_v<T, PointRelative>) {
            check_number(p.x, here);
            check_number(p.y, here);
            check_point(*p.origin, here, position);
          } else if constexpr (std::is_same_v<T, PointVariable>) {
            if (p.value) check_point(**p.value, here, position);
            else check_variable_use(p.name, Use::point, here);
          } else if constexpr (std::is_same_v<T, PointParam>) {
            check_parameter_use(p.name, Use::point, here);
          } else if constexpr (std::is_same_v<T, PointArithmetic>) {
            check_point(*p.lhs, here, false);
            check_point(*p.rhs, here, false);
          }
        },
        point.value);
  }

  void check_on_field(double x, double y, Span here) {
    // Kick-ins and corners are taken on the lines; allow a little beyond them.
    const double tolerance = std::min(2.0, profile().length / 36);
    if (std::abs(x) <= profile().length / 2 + tolerance && std::abs(y) <= profile().width / 2 + tolerance)
      return;
    warning(diagnostic_code("W245"), here,
            concat("point (", print_coordinate(x), ", ", print_coordinate(y), ") is outside the ",
                   profile().name, " field"),
            concat("the field spans x ", print_coordinate(-profile().length / 2), " to ",
                   print_coordinate(profile().length / 2), ", y ", print_coordinate(-profile().width / 2),
                   " to ", print_coordinate(profile().width / 2)));
  }

  static std::string print_coordinate(double value) {
    // Fixed, 6 decimals: std::to_string's "%f" without its vsnprintf (33,000 findings of
    // a large file hold many coordinates).
    char digits[64];
    const auto [end, error] = std::isfinite(value)
                                  ? std::to_chars(digits, digits + sizeof digits, value, std::chars_format::fixed, 6)
                                  : std::to_chars_result{digits, std::errc::value_too_large};
    std::string text = error == std::errc() ? std::string(digits, end) : std::to_string(value);
    while (!text.empty() && text.back() == '0') text.pop_back();
    if (!text.empty() && text.back() == '.') text.pop_back();
    return text == "-0" ? "0" : text;
  }

  // ------------------------------------------------------------------------- regions
  void check_region(const Region& region, Span outer) {
    const Span here = most_specific(region.span, outer);
    const NestingGuard nesting(*this, here);
    if (nesting.too_deep()) return;
    std::visit(
        [&](const auto& r) {
          using T = std::decay_t<decltype(r)>;
          if constexpr (std::is_same_v<T, Point>) {
            check_point(r, here, true);
          } else if constexpr (std::is_same_v<T, RegionNamed>) {
            check_named_region(r.name, here);
          } else if constexpr (std::is_same_v<T, RegionVariable>) {
            if (r.value) check_region(**r.value, here);
            else check_variable_use(r.name, Use::region, here);
          } else if constexpr (std::is_same_v<T, RegionParam>) {
            check_parameter_use(r.name, Use::region, here);
          } else if constexpr (std::is_same_v<T, Arc>) {
            check_arc(r, here);
          } else if constexpr (std::is_same_v<T, Triangle>) {
            if (r.points.size() != 3)
              error(diagnostic_code("E241"), here,
                    "triang has " + std::to_string(r.points.size()) + " points; it takes exactly 3");
            else if (const auto corners = literal_points(r.points)) {
              const Vec2 a = (*corners)[0], b = (*corners)[1], c = (*corners)[2];
              const double twice_area = std::abs((b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x));
              if (twice_area < kDegenerateArea)
                warning(diagnostic_code("W246"), here, "triang has no area: its corners lie on one line",
                        "move one corner off the line through the other two");
            }
            for (const Point& p : r.points) check_point(p, here, true);
          } else if constexpr (std::is_same_v<T, Rectangle>) {
            if (r.points.size() != 2)
              error(diagnostic_code("E240"), here,
                    "rec has " + std::to_string(r.points.size()) +
                        " points; it takes exactly 2 opposite corners");
            else if (const auto corners = literal_points(r.points)) {
              const Vec2 a = (*corners)[0], b = (*corners)[1];
              if (std::abs((b.x - a.x) * (b.y - a.y)) < kDegenerateArea)
                warning(diagnostic_code("W246"), here, "rec has no area: its corners share an x or a y",
                        "the two points are opposite corners; move one diagonally");
            }
            for (const Point& p : r.points) check_point(p, here, true);
          }
        },
        region.value);
  }

  // A region smaller than this (m^2) holds nobody: a drag that merged two corners.
  static constexpr double kDegenerateArea = 1e-6;

  // The coordinates of points written as plain (pt :x X :y Y), or nothing.
  static std::optional<std::vector<Vec2>> literal_points(const std::vector<Point>& points) {
    std::vector<Vec2> out;
    for (const Point& point : points) {
      const auto* xy = std::get_if<PointXY>(&point.value);
      if (xy == nullptr || xy->x.is_param() || xy->y.is_param()) return std::nullopt;
      out.push_back({xy->x.value, xy->y.value});
    }
    return out;
  }

  void check_named_region(const std::string& name, Span here) {
    for (const NamedRegionGeometry& region : profile().named_regions)
      if (text_rules::same_text(region.name, name)) return;
    for (const RegionAlias& alias : profile().aliases) {
      if (text_rules::same_text(alias.alias, name)) {
        warning(diagnostic_code("W231"), here,
                "region " + quoted(name) + " is SPlanner's name for " + quoted(alias.canonical) +
                    "; the FC Portugal library does not know it",
                "write " + quoted(alias.canonical));
        return;
      }
    }
    // Aliases are candidates too (SPlanner users type `opp_...`), but the suggestion is
    // always the canonical name.
    std::vector<std::string_view> names;
    for (const NamedRegionGeometry& region : profile().named_regions) names.push_back(region.name);
    for (const RegionAlias& alias : profile().aliases) names.push_back(alias.alias);
    std::string hint;
    if (auto nearest = detail::nearest_name(name, names)) {
      for (const RegionAlias& alias : profile().aliases)
        if (alias.alias == *nearest) nearest = std::string(alias.canonical);
      hint = "did you mean " + quoted(*nearest) + "?";
    } else {
      hint = "docs/profiles.md lists every named region";
    }
    error(diagnostic_code("E230"), here, "region " + quoted(name) + " is not a named region of profile " +
                            quoted(profile().name), std::move(hint));
  }

  void check_arc(const Arc& arc, Span here) {
    check_point(arc.center, here, true);
    for (const Number* n : {&arc.radius_small, &arc.radius_large, &arc.angle_begin, &arc.angle_span})
      check_number(*n, here);
    const auto literal = [](const Number& n) { return !n.is_param(); };
    if ((literal(arc.radius_small) && arc.radius_small.value < 0) ||
        (literal(arc.radius_large) && arc.radius_large.value < 0))
      error(diagnostic_code("E243"), here, "arc radius is negative");
    else if (literal(arc.radius_small) && literal(arc.radius_large) &&
             arc.radius_small.value > arc.radius_large.value)
      error(diagnostic_code("E242"), here,
            concat("arc :radius_small ", print_coordinate(arc.radius_small.value),
                   " is larger than :radius_large ", print_coordinate(arc.radius_large.value)),
            "swap the two radii");
    if (literal(arc.angle_span) && std::abs(arc.angle_span.value) > 360)
      error(diagnostic_code("E244"), here,
            "arc :angle_span " + print_coordinate(arc.angle_span.value) +
                " is outside [-360, 360] degrees");
  }

  // ------------------------------------------------------------------------- actions
  void check_action(const Action& action, Span outer) {
    const Span here = most_specific(action.span, outer);
    const NestingGuard nesting(*this, here);
    if (nesting.too_deep()) return;
    if (action.kind != ActionKind::extension) {
      const ActionShape& shape = action_shape(action.kind);
      const std::string missing = missing_arguments(shape, action);
      if (!missing.empty())
        error(diagnostic_code("E255"), here, "action " + quoted(shape.name) + " needs " + missing);
      if (shape.takes(ActionArgument::type) && action.type) check_pass_type(*action.type, here);
      if (action.kind == ActionKind::attentionTo && action.objects.size() > 1)
        warning(diagnostic_code("W302"), here,
                "`attentionTo` with a list of " + std::to_string(action.objects.size()) +
                    " objects; the FC Portugal library reads one object only and rejects "
                    "the setplay",
                "write one (attentionTo :object O) action per object");
      if (action.kind == ActionKind::clear)
        warning(diagnostic_code("W271"), here,
                "the FC Portugal library cannot read `clear`; it rejects the whole setplay",
                "kick the ball away with (bto :region R) for the old library");
    }
    if (action.region) check_region(**action.region, here);
    check_players(action.players, here);
    for (const AttentionObject& object : action.objects)
      if (object.kind == AttentionObject::Kind::player)
        check_player(object.player, most_specific(object.span, here));
    if (action.value) check_number(*action.value, here);
    for (const Action& inner : action.actions) check_action(inner, here);
  }

  // What a required argument of the row lacks: ":region", ":region or :players", "a number"; empty: nothing.
  static std::string missing_arguments(const ActionShape& shape, const Action& action) {
    std::string missing, either;
    bool either_given = false;
    for (const ActionParameter& p : shape.arguments()) {
      if (!p.required) continue;
      const ActionArgumentInfo& info = action_argument(p.argument);
      const std::string what = info.keyword.empty() ? std::string(info.what) : ":" + std::string(info.keyword);
      if (p.either) {
        either += (either.empty() ? "" : " or ") + what;
        either_given = either_given || has_argument(action, p.argument);
      } else if (!has_argument(action, p.argument) && missing.empty()) {
        missing = what;
      }
    }
    return missing.empty() && !either_given ? either : missing;
  }

  void check_pass_type(const std::string& type, Span here) {
    const auto types = pass_types();
    if (std::find(types.begin(), types.end(), type) != types.end()) return;
    std::string hint = did_you_mean(type, types);
    if (hint.empty()) hint = "the library knows normal, fast and slow";
    warning(diagnostic_code("W254"), here, "pass type " + quoted(type) + " is not normal, fast or slow",
            std::move(hint));
  }

  // ---------------------------------------------------------------------- conditions
  void check_condition(const Condition& condition, Span outer) {
    const Span here = most_specific(condition.span, outer);
    const NestingGuard nesting(*this, here);
    if (nesting.too_deep()) return;
    const auto need = [&](bool present, std::string_view what) {
      if (!present)
        error(diagnostic_code("E255"), here, "condition " + quoted(condition_name(condition)) + " needs " +
                                std::string(what));
    };
    // The arguments the kind's row in vocabulary.hpp requires; a `not`'s operand and a
    // comparison are checked below with their own codes.
    for (const ConditionParameter& p : condition_shape(condition.kind).arguments()) {
      const ConditionArgumentInfo& info = condition_argument(p.argument);
      if (!p.required || info.value == ArgumentValue::condition ||
          info.value == ArgumentValue::comparison)
        continue;
      need(has_argument(condition, p.argument),
           info.keyword.empty() ? std::string(info.what) : ":" + std::string(info.keyword));
    }
    switch (condition.kind) {
      case ConditionKind::ppos:
        if (condition.min && condition.max && *condition.min > *condition.max)
          error(diagnostic_code("E250"), here,
                "ppos :min " + std::to_string(*condition.min) + " is larger than :max " +
                    std::to_string(*condition.max));
        else if (condition.min && *condition.min > listed_players(condition.players))
          warning(diagnostic_code("W256"), here,
                  "ppos :min " + std::to_string(*condition.min) + " asks for more players than the " +
                      std::to_string(listed_players(condition.players)) + " it lists; it can never hold",
                  "lower :min, or list more players (number 0 stands for a whole team)");
        break;
      case ConditionKind::bpos:
      case ConditionKind::bowner:
      case ConditionKind::canShoot:
      case ConditionKind::nearOffsideLine:
      case ConditionKind::canPassPl:
      case ConditionKind::canPassReg: break;  // their arguments: the loop above
      case ConditionKind::playm:
        if (!condition.play_mode.empty() && !is_play_mode(condition.play_mode)) {
          std::string hint = did_you_mean(condition.play_mode, play_modes());
          if (hint.empty()) hint = "docs/diagnostics.md (E232) lists the play modes";
          error(diagnostic_code("E232"), here,
                "play mode " + quoted(condition.play_mode) +
                    " is unknown; the FC Portugal library crashes on it",
                std::move(hint));
        }
        break;
      case ConditionKind::and_:
      case ConditionKind::or_:
        if (condition.operands.empty())
          error(diagnostic_code("E252"), here, "condition " + quoted(condition_name(condition)) + " has no operands");
        break;
      case ConditionKind::not_:
        if (condition.operands.size() != 1)
          error(diagnostic_code("E251"), here,
                "`not` takes exactly one condition, not " + std::to_string(condition.operands.size()));
        break;
      case ConditionKind::compare: {
        const auto subjects = compare_subjects();
        if (std::find(subjects.begin(), subjects.end(), condition.subject) == subjects.end()) {
          std::string hint = did_you_mean(condition.subject, subjects);
          if (hint.empty()) {
            hint = "compare";
            for (std::size_t i = 0; i < subjects.size(); ++i)
              hint += std::string(i == 0 ? " " : i + 1 == subjects.size() ? " or " : ", ") +
                      std::string(subjects[i]);
          }
          error(diagnostic_code("E253"), here, "comparison subject " + quoted(condition.subject) + " is unknown",
                std::move(hint));
        }
        break;
      }
      case ConditionKind::true_:
        warning(diagnostic_code("W303"), here,
                "constant condition `(true)`; the FC Portugal library has none and rejects the "
                "setplay",
                "drop it from its `and`, or leave out the `:condition`: a transition without "
                "one is unconditional");
        break;
      case ConditionKind::false_:
        warning(diagnostic_code("W303"), here,
                "constant condition `(false)`; the FC Portugal library has none and rejects the "
                "setplay",
                "drop it from its `or`, or remove what it guards: it never holds");
        break;
      case ConditionKind::extension: break;
    }
    check_players(condition.players, here);
    check_players(condition.to_players, here);
    if (condition.region) check_region(**condition.region, here);
    for (const Condition& operand : condition.operands) check_condition(operand, here);
  }

  // How many players a list names, with the `:number 0` wildcard counted as a team.
  std::uint32_t listed_players(const std::vector<PlayerRef>& players) {
    std::uint32_t count = 0;
    for (const PlayerRef& p : players)
      count += !p.is_role() && p.number == 0 ? static_cast<std::uint32_t>(profile().players_per_team) : 1;
    return count;
  }

  static std::string condition_name(const Condition& condition) {
    if (!condition.name.empty()) return condition.name;
    const std::string_view name = condition_shape(condition.kind).name;
    return name.empty() ? condition.subject : std::string(name);
  }

  // --------------------------------------------------------------------------- steps
  void check_steps(Span outer) {
    const auto& steps = setplay_.steps;
    std::vector<std::pair<std::uint32_t, std::uint32_t>> ids;  // (id, index)
    ids.reserve(steps.size());
    for (std::size_t i = 0; i < steps.size(); ++i) ids.emplace_back(steps[i].id, static_cast<std::uint32_t>(i));
    const std::vector<bool> repeated = repeats(ids);  // sorts `ids`
    StepIds by_id;
    by_id.reserve(ids.size());
    for (const auto& [id, index] : ids)
      if (!repeated[index]) by_id.emplace_back(id, &steps[index]);
    for (std::size_t i = 0; i < steps.size(); ++i) {
      const Step& step = steps[i];
      const Span here = most_specific(step.span, outer);
      if (repeated[i])
        error(diagnostic_code("E213"), here, "step " + std::to_string(step.id) + " is defined twice",
              "give each step its own :id");
      if (step.id > kLibraryLargestStepId)
        warning(diagnostic_code("W270"), here,
                "step id " + std::to_string(step.id) +
                    " is above 65535; the FC Portugal library wraps it to " +
                    std::to_string(step.id & kLibraryLargestStepId),
                "number steps from 0 upwards");
    }
    if (step_with(by_id, 0) == nullptr)
      error(diagnostic_code("E212"), outer, "setplay " + quoted(setplay_.name) + " has no step 0",
            "execution starts at the step with :id 0");

    for (const Step& step : setplay_.steps) check_step(step, by_id, outer);
    check_reachability(by_id, outer);
  }

  void check_step(const Step& step, const StepIds& by_id, Span outer) {
    const Span here = most_specific(step.span, outer);
    const std::string step_name = concat("step ", std::to_string(step.id));
    const Repeats again(step.participants, [](const Participant& p) { return player_key(p.player); });
    for (std::size_t i = 0; i < step.participants.size(); ++i) {
      const Participant& participant = step.participants[i];
      const Span at = most_specific(participant.span, here);
      check_player(participant.player, at);
      check_our_player(participant.player, at, "take part in a step");
      if (participant.at) check_region(*participant.at, at);
      if (again[i])
        error(diagnostic_code("E219"), most_specific(participant.player.span, at),
              concat(player_text(participant.player), " takes part in ", step_name, " twice"),
              "a player has one place in a step; remove one of them");
    }
    if (!step.lead_player) {
      warning(diagnostic_code("W211"), here, step_name + " has no :leadPlayer; the FC Portugal library refuses it",
              "name the participant who decides the transitions");
    } else {
      const PlayerRef& lead = *step.lead_player;
      const Span lead_span = most_specific(lead.span, here);
      check_player(lead, here);
      check_our_player(lead, here, "lead a step");
      const bool participates =
          std::any_of(step.participants.begin(), step.participants.end(),
                      [&](const Participant& p) { return same_player(p.player, lead); });
      if (!participates)
        error(diagnostic_code("E210"), lead_span,
              concat("lead player ", player_text(lead), " is not a participant of ", step_name),
              "add it to the step's :participants");
    }
    if (step.condition) {
      check_condition(*step.condition, here);
      if (step.id == 0) check_step_zero_roles(*step.condition, here);
    }
    if (step.abort_time != 0 && step.wait_time > step.abort_time)
      error(diagnostic_code("E218"), here,
            step_name + " waits " + std::to_string(step.wait_time) +
                " cycles but aborts after " + std::to_string(step.abort_time),
            "make :abortTime larger than :waitTime, or 0 for no timeout");
    if (step.transitions.empty())
      warning(diagnostic_code("W216"), here, concat(step_name, " has no transition; the setplay can only time out there"),
              "add a nextStep, finish or abort");
    for (const Transition& transition : step.transitions) {
      const Span t = most_specific(transition.span, here);
      if (transition.kind == TransitionKind::next_step && step_with(by_id, transition.next_step) == nullptr) {
        // A few ids and how many more: listing all of them made each of 40,000 such
        // findings as long as the file (quadratic output, issue 23).
        std::string ids;
        const std::size_t listed = std::min(by_id.size(), kStepIdsListed);
        for (std::size_t i = 0; i < listed; ++i)
          ids += (ids.empty() ? "" : ", ") + std::to_string(by_id[i].first);
        if (listed < by_id.size()) ids += concat(" and ", std::to_string(by_id.size() - listed), " more");
        error(diagnostic_code("E214"), t,
              step_name + " goes to step " + std::to_string(transition.next_step) +
                  ", which does not exist",
              ids.empty() ? std::string() : "the steps are " + ids);
      }
      if (transition.condition) check_condition(*transition.condition, t);
      for (const Directive& directive : transition.directives) {
        const Span d = most_specific(directive.span, t);
        check_players(directive.players, d);
        for (const PlayerRef& p : directive.players) check_our_player(p, d, "be given directives");
        for (const Action& action : directive.actions) check_action(action, d);
        check_pass_lengths(step, directive, d);
      }
    }
  }

  // The FC Portugal team agent evaluates step 0's condition to decide whether the setplay
  // can start, before any player is bound to a role: a role there kills the agent.
  void check_step_zero_roles(const Condition& condition, Span outer) {
    std::set<std::string_view> reported;
    walk::players(condition, [&](const PlayerRef& player) {
      if (!player.is_role() || !reported.insert(player.role).second) return;
      warning(diagnostic_code("W306"), most_specific(player.span, outer),
              "role " + quoted(player.role) +
                  " in step 0's condition; the FC Portugal agent evaluates it before roles are "
                  "bound and dies",
              "condition step 0 on the play mode or on (player :team our :number N), or move "
              "the test to step 1");
    });
  }

  // Where a player stands in a step, when it is written as a plain point.
  static std::optional<Vec2> literal_position(const Step& step, const PlayerRef& player) {
    for (const Participant& participant : step.participants) {
      if (!same_player(participant.player, player) || !participant.at) continue;
      const auto* point = std::get_if<Point>(&participant.at->value);
      if (point == nullptr) return std::nullopt;
      if (auto xy = literal_points({*point})) return xy->front();
      return std::nullopt;
    }
    return std::nullopt;
  }

  // A pass between two players whose places in the step are known: longer than the
  // league's longest sensible pass, it will not arrive (SPlanner capped passes the same).
  void check_pass_lengths(const Step& step, const Directive& directive, Span outer) {
    for (const Action& action : directive.actions) {
      if (action.kind != ActionKind::bto || directive.forbid) continue;
      for (const PlayerRef& passer : directive.players) {
        const auto from = literal_position(step, passer);
        if (!from) continue;
        for (const PlayerRef& receiver : action.players) {
          const auto to = literal_position(step, receiver);
          if (!to) continue;
          const double length = std::hypot(to->x - from->x, to->y - from->y);
          if (length <= profile().max_pass_distance) continue;
          warning(diagnostic_code("W257"), most_specific(action.span, outer),
                  "pass from " + player_text(passer) + " to " + player_text(receiver) + " is " +
                      print_coordinate(std::round(length * 10) / 10) + " m long; " +
                      std::string(profile().name) + " passes reach about " +
                      print_coordinate(profile().max_pass_distance) + " m",
                  "bring the receiver closer, or add a step with an intermediate pass");
        }
      }
    }
  }

  void check_reachability(const StepIds& by_id, Span outer) {
    if (step_with(by_id, 0) == nullptr) return;  // E212 already says it all
    const auto position = [&](std::uint32_t id) -> std::size_t {
      const auto at = std::lower_bound(by_id.begin(), by_id.end(), id,
                                       [](const auto& entry, std::uint32_t wanted) { return entry.first < wanted; });
      return at != by_id.end() && at->first == id ? static_cast<std::size_t>(at - by_id.begin()) : by_id.size();
    };
    std::vector<bool> reached(by_id.size(), false);  // by position in by_id
    std::vector<std::size_t> pending{position(0)};
    reached[pending.front()] = true;
    bool finish_reached = false;
    while (!pending.empty()) {
      const Step& step = *by_id[pending.back()].second;
      pending.pop_back();
      for (const Transition& transition : step.transitions) {
        if (transition.kind == TransitionKind::finish) finish_reached = true;
        if (transition.kind != TransitionKind::next_step) continue;
        const std::size_t next = position(transition.next_step);
        if (next < by_id.size() && !reached[next]) {
          reached[next] = true;
          pending.push_back(next);
        }
      }
    }
    for (std::size_t i = 0; i < by_id.size(); ++i)
      if (const auto& [id, step] = by_id[i]; !reached[i])
        warning(diagnostic_code("W215"), most_specific(step->span, outer),
                concat("step ", std::to_string(id), " cannot be reached from step 0"),
                "add a nextStep to it, or remove it");
    if (!finish_reached)
      warning(diagnostic_code("W217"), outer, "setplay " + quoted(setplay_.name) + " can never finish",
              "no step reachable from step 0 has a finish transition");
  }

  // The library stores step ids in 16 bits.
  static constexpr std::uint32_t kLibraryLargestStepId = 65535;

  const Setplay& setplay_;
  const FieldProfile& profile() {
    profile_read_ = true;
    return field_;
  }
  // Read only through profile(): a setplay that never asks has the same findings under
  // every profile (check_each() then checks it once).
  const FieldProfile& field_;
  bool profile_read_ = false;
  Diagnostics& out_;
  // Views into setplay_, which outlives the checker.
  std::vector<std::pair<std::string_view, ParamType>> parameters_;  // sorted by name
  std::vector<std::string_view> parameter_names_;                   // as declared
  std::vector<std::string_view> roles_;                             // sorted
  std::vector<std::string_view> role_names_;                        // as declared
  int nesting_ = 0;
  bool nesting_reported_ = false;
};

// The FC Portugal library joins lines and has no comment syntax: one `;` anywhere and
// the file does not load. Reported once, at the first comment.
void report_comments(const Document& document, Diagnostics& out) {
  std::vector<Span> spans;
  const auto add = [&](const std::vector<Comment>& comments) {
    for (const Comment& c : comments) spans.push_back(c.span);
  };
  for (const Setplay& setplay : document.setplays) {
    add(setplay.comments);
    add(setplay.trailing_comments);
    for (const Step& step : setplay.steps) {
      add(step.comments);
      for (const Transition& t : step.transitions) add(t.comments);
    }
  }
  add(document.trailing_comments);
  if (spans.empty()) return;
  const Span first = *std::min_element(spans.begin(), spans.end(), [](Span a, Span b) {
    return a.begin < b.begin;
  });
  out.push_back({Severity::warning, diagnostic_code("W305"),
                 std::to_string(spans.size()) + " `;` comment(s); the FC Portugal library has no "
                 "comment syntax and rejects the file",
                 first, "`setplay export --to fcportugal` (or `fmt --strict`) drops them"});
}

}  // namespace

namespace {

// Source order reads best; checks that look at a whole setplay (E212, W217) point at its
// start and so come before its steps.
// A setplay's batch is a few findings: their order is found on (position, index) pairs
// on the stack, and each finding is then moved once, along the permutation's cycles.
// std::stable_sort would move every finding into a buffer it allocates, and back.
void sort_by_position(Diagnostics& findings) {
  const auto by_position = [](const Diagnostic& a, const Diagnostic& b) { return a.span.begin < b.span.begin; };
  constexpr std::size_t kSmall = 64;
  if (findings.size() > kSmall) return std::stable_sort(findings.begin(), findings.end(), by_position);
  std::array<std::uint64_t, kSmall> keys;  // position << 32 | index: unique, so sorting them is stable
  const std::size_t n = findings.size();
  for (std::size_t i = 0; i < n; ++i) keys[i] = std::uint64_t{findings[i].span.begin} << 32 | i;
  std::sort(keys.begin(), keys.begin() + static_cast<std::ptrdiff_t>(n));
  std::array<std::uint32_t, kSmall> from;  // position k takes the finding at from[k]
  bool moved = false;
  for (std::size_t k = 0; k < n; ++k) {
    from[k] = static_cast<std::uint32_t>(keys[k] & 0xFFFFFFFFu);
    moved = moved || from[k] != k;
  }
  if (!moved) return;
  for (std::size_t start = 0; start < n; ++start) {
    if (from[start] == start) continue;
    Diagnostic held = std::move(findings[start]);
    std::size_t k = start;
    while (from[k] != start) {
      const std::size_t next = from[k];
      findings[k] = std::move(findings[next]);
      from[k] = static_cast<std::uint32_t>(k);
      k = next;
    }
    findings[k] = std::move(held);
    from[k] = static_cast<std::uint32_t>(k);
  }
}

}  // namespace

namespace detail {

std::string_view SeenKeys::key(std::uint32_t index) const {
  const std::uint32_t begin = index == 0 ? 0 : ends_[index - 1];
  return std::string_view(text_).substr(begin, ends_[index] - begin);
}

void SeenKeys::grow() {
  slots_.assign(std::max<std::size_t>(64, 2 * slots_.size()), 0);
  const std::size_t mask = slots_.size() - 1;
  for (std::uint32_t index = 0; index < ends_.size(); ++index) {
    std::size_t slot = std::hash<std::string_view>{}(key(index)) & mask;
    while (slots_[slot] != 0) slot = (slot + 1) & mask;
    slots_[slot] = index + 1;
  }
}

bool SeenKeys::insert(std::string_view candidate) {
  if (2 * (ends_.size() + 1) > slots_.size()) grow();  // at most half full
  const std::size_t mask = slots_.size() - 1;
  std::size_t slot = std::hash<std::string_view>{}(candidate) & mask;
  for (; slots_[slot] != 0; slot = (slot + 1) & mask)
    if (key(slots_[slot] - 1) == candidate) return false;
  text_.append(candidate);
  ends_.push_back(static_cast<std::uint32_t>(text_.size()));
  slots_[slot] = static_cast<std::uint32_t>(ends_.size());
  return true;
}

}  // namespace detail

void SetplayValidator::header(const Setplay& setplay, Diagnostics& out) {
  // The first setplay of a name or an id is no repeat; the ones after it are.
  if (!setplay.name.empty() && !names_.insert(setplay.name))
    out.push_back({Severity::warning, diagnostic_code("W261"),
                   "setplay name " + quoted(setplay.name) + " is used twice in this file",
                   setplay.span, "the library selects setplays by name; rename one"});
  if (!setplay.id)
    out.push_back({Severity::warning, diagnostic_code("W304"),
                   concat("setplay ", quoted(setplay.name), " has no `:id`; the FC Portugal library refuses its header"),
                   setplay.span,
                   "add `:id N` after `:name` (`setplay export --to fcportugal` chooses a free one)"});
  else if (const std::uint32_t id = *setplay.id;
           !ids_.insert(std::string_view(reinterpret_cast<const char*>(&id), sizeof id)))
    out.push_back({Severity::warning, diagnostic_code("W262"),
                   "setplay id " + std::to_string(*setplay.id) + " is used twice in this file",
                   setplay.span, "team messages name a setplay by its id (S<id>); renumber one"});
}

void SetplayValidator::check_unsorted(const Setplay& setplay, const FieldProfile& profile,
                                      Diagnostics& out, Target target, std::optional<Vec2> ball) {
  header(setplay, out);
  SetplayChecker(setplay, profile, out).run();
  detail::check_agent_rules(setplay, profile, target, ball, out);
}

bool SetplayValidator::check(const Setplay& setplay, std::span<const FieldProfile* const> profiles,
                             std::span<Diagnostics> batches) {
  // Filled in place: a batch keeps its capacity from one setplay to the next, so that
  // the ~20 findings of each do not grow a new vector every time.
  batches[0].clear();
  header(setplay, batches[0]);
  for (std::size_t i = 1; i < profiles.size(); ++i) batches[i] = batches[0];
  for (std::size_t i = 0; i < profiles.size(); ++i) {
    Diagnostics& batch = batches[i];
    SetplayChecker checker(setplay, *profiles[i], batch);
    checker.run();
    const bool placed = detail::check_agent_rules(setplay, *profiles[i], Target::none, std::nullopt, batch);
    sort_by_position(batch);
    if (!checker.read_profile() && !placed) return true;  // the same under the others
  }
  return profiles.size() == 1;
}

void validate(const Document& document, const ValidateOptions& options, const FindingSink& sink) {
  Diagnostics out;
  // The comment findings of the fcportugal target lie between setplays: one batch then.
  const bool per_setplay = options.target != Target::fcportugal;
  const auto hand_over = [&] {
    apply_target(out, options.target);
    sort_by_position(out);
    if (!out.empty()) sink(out);
    out.clear();
  };
  const FieldProfile* profile = find_profile(options.profile);
  if (profile == nullptr) {
    std::string hint = did_you_mean(options.profile, profile_names());
    out.push_back({Severity::error, diagnostic_code("E260"),
                   "profile " + quoted(options.profile) + " is unknown; checked against " +
                       quoted(default_profile().name) + " instead",
                   Span{}, hint.empty() ? "the profiles are " + profile_names_text() : hint});
    profile = &default_profile();
  }

  SetplayValidator validator;
  for (const Setplay& setplay : document.setplays) {
    validator.check_unsorted(setplay, *profile, out, options.target, options.ball);
    if (per_setplay) hand_over();
  }
  if (options.target == Target::fcportugal) report_comments(document, out);
  detail::check_profile_mix(document, options.target, out);
  hand_over();
}

Diagnostics validate(const Document& document, const ValidateOptions& options) {
  Diagnostics all;
  validate(document, options, [&](Diagnostics& batch) {
    all.insert(all.end(), std::make_move_iterator(batch.begin()), std::make_move_iterator(batch.end()));
  });
  // A model from JSON may carry any spans: the whole list in source order, as ever.
  sort_by_position(all);
  return all;
}

}  // namespace setplay
