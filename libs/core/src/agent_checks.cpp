// The FC Portugal agent's rules K-Q: what the agent (libsetplay inside its rcssserver
// team) does with a file it loads, as measured in real matches (shared notes, rcss.md).
// Places come from the editor's geometry (each participant at its region's centre, or
// where an earlier step put it), so what these rules see is what the field view draws.
#include "agent_checks.hpp"
#include "setplay/core/diagnostic_codes.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "check_stream.hpp"
#include "finding_text.hpp"
#include "model_walk.hpp"
#include "setplay/core/resolve.hpp"
#include "text_rules.hpp"

namespace setplay::detail {
namespace {

using text_rules::concat;

// Facts of the agent and of rcssserver (rcss.md).
constexpr double kUniformNumberRange = 20.0;  // unum_far_length: numbers read only this near
constexpr double kBallOwnerRange = 2.0;       // bowner: within 2.0 m of the ball
constexpr double kCentreLine = 1.0;           // a ball this far off y = 0 is on one side

using finding_text::most_specific;
using finding_text::quoted;
using finding_text::same_player;
using finding_text::shown;
std::string who(const PlayerRef& player) { return finding_text::player_text(player); }

std::string metres(double d) { return print_number(std::round(d * 10) / 10); }

// A teammate the agent must locate by number: a role, or one of our players by number
// (not the "all eleven" wildcard, which the library expands to players it scans).
bool one_teammate(const PlayerRef& player) {
  return player.is_role() || (player.team == Team::our && player.number != 0);
}

bool reported_without_target(std::string_view code) {
  for (const TargetRule& rule : target_rules(Target::fcportugal))
    if (rule.code == code) return rule.without_target;
  return false;
}

// The play modes of which one must hold for `condition` to hold; nullopt when it does not
// restrict the play mode (a playm under an `or` with other tests, under a `not`, none).
std::optional<std::vector<const Condition*>> required_play_modes(const Condition& condition) {
  switch (condition.kind) {
    case ConditionKind::playm: return std::vector<const Condition*>{&condition};
    case ConditionKind::and_: {
      std::optional<std::vector<const Condition*>> most;  // the tightest operand's
      for (const Condition& operand : condition.operands)
        if (auto modes = required_play_modes(operand); modes && (!most || modes->size() < most->size()))
          most = std::move(modes);
      return most;
    }
    case ConditionKind::or_: {
      std::vector<const Condition*> any;
      for (const Condition& operand : condition.operands) {
        auto modes = required_play_modes(operand);
        if (!modes) return std::nullopt;
        any.insert(any.end(), modes->begin(), modes->end());
      }
      if (any.empty()) return std::nullopt;
      return any;
    }
    default: return std::nullopt;
  }
}

bool opponents_mode(std::string_view mode) { return play_mode_info(mode).side == ModeSide::opp; }

template <class Visit>
void each_condition_node(const Condition& condition, Visit&& visit) {
  visit(condition);
  for (const Condition& operand : condition.operands) each_condition_node(operand, visit);
}

// The conditions a step's lead evaluates: the step's own (for step 0, whether the
// setplay may start) and its transitions'.
template <class Visit>
void lead_conditions(const Step& step, Visit&& visit) {
  if (step.condition) visit(*step.condition, step.span);
  for (const Transition& t : step.transitions)
    if (t.condition) visit(*t.condition, most_specific(t.span, step.span));
}

class AgentChecker {
 public:
  AgentChecker(const Setplay& setplay, const FieldProfile& profile, Target target,
               std::optional<Vec2> ball, Diagnostics& out)
      : setplay_(setplay), profile_(profile), target_(target), ball_(ball), out_(out) {}

  bool read_profile() const { return geometry_.has_value(); }

  void run() {
    check_player_points_in_actions();   // K
    check_far_positions();              // K'
    const Step* zero = step_zero();
    if (zero == nullptr) return;        // E212 says it
    check_second_owner(*zero);          // L
    check_shooters_outside_the_box();   // M
    check_play_mode_of_step_zero(*zero);  // N, Q
    check_mirrored_copy(*zero);         // O
  }

 private:
  bool reports(std::string_view code) const {
    return target_ == Target::fcportugal || reported_without_target(code);
  }
  void warning(std::string_view code, Span span, std::string&& message, std::string&& hint) {
    out_.push_back({Severity::warning, std::string(code), std::move(message), span, std::move(hint)});
  }

  const Step* step_zero() const {
    for (const Step& step : setplay_.steps)
      if (step.id == 0) return &step;
    return nullptr;
  }

  // Where the field view draws a step's participants; computed once, when first needed.
  const std::vector<StepGeometry>& geometry() {
    if (!geometry_) geometry_ = editor_step_geometry(setplay_, profile_, ball_);
    return *geometry_;
  }
  std::optional<Vec2> place(const Step& step, const PlayerRef& player) {
    const std::size_t index = static_cast<std::size_t>(&step - setplay_.steps.data());
    const auto& steps = geometry();
    if (index >= steps.size()) return std::nullopt;
    for (std::size_t i = 0; i < step.participants.size(); ++i)
      if (same_player(step.participants[i].player, player) && i < steps[index].participants.size())
        return steps[index].participants[i];
    return std::nullopt;
  }

  // ------------------------------------------------------------------------------ K
  // The agent tests whether a point lies in an action's region every cycle (a dribble's
  // "accomplished"), with the position of a teammate it may not know: it dies.
  void check_player_points_in_actions() {
    if (!reports(diagnostic_code("W307"))) return;
    for (const Step& step : setplay_.steps)
      for (const Transition& t : step.transitions)
        for (const Directive& d : t.directives)
          if (!d.forbid)
            for (const Action& action : d.actions) check_action_points(action, d, most_specific(d.span, t.span));
  }
  void check_action_points(const Action& action, const Directive& directive, Span outer) {
    for (const Action& sub : action.actions) check_action_points(sub, directive, outer);
    if (!action.region || action.kind == ActionKind::attentionTo) return;  // a look tests no inclusion
    const Span here = most_specific(action.span, outer);
    bool reported = false;
    walk::points(**action.region, [&](const Point& point) {
      const auto* of = std::get_if<PointOfPlayer>(&point.value);
      if (reported || of == nullptr || !one_teammate(of->player)) return;
      const bool own = std::any_of(directive.players.begin(), directive.players.end(),
                                   [&](const PlayerRef& p) { return same_player(p, of->player); });
      if (own) return;  // its own position: always known
      reported = true;
      warning(diagnostic_code("W307"), most_specific(point.span, here),
              concat("`(pt :player ", of->player.is_role() ? shown(of->player.role) : who(of->player),
                     ")` in the region of `", shown(action.name), "`; the FC Portugal agent tests the region with ",
                     who(of->player), "'s position, which it has not when it cannot read that number, and dies"),
              "use a fixed point, or a point relative to the ball: (ptRel :x X :y Y :pt (pt ball))");
    });
  }

  // ----------------------------------------------------------------------------- K'
  // A lead evaluates another player's position: known only within 20 m.
  void check_far_positions() {
    if (!reports(diagnostic_code("W308"))) return;
    for (const Step& step : setplay_.steps) {
      if (!step.lead_player) continue;
      const PlayerRef& lead = *step.lead_player;
      std::vector<const PlayerRef*> reported;
      lead_conditions(step, [&](const Condition& root, Span outer) {
        each_condition_node(root, [&](const Condition& c) {
          const Span here = most_specific(c.span, outer);
          const auto consider = [&](const PlayerRef& player, std::string_view through) {
            if (!one_teammate(player) || same_player(player, lead)) return;
            if (std::any_of(reported.begin(), reported.end(), [&](const PlayerRef* p) { return same_player(*p, player); }))
              return;
            const auto from = place(step, lead), to = place(step, player);
            if (!from || !to) return;
            const double distance = std::hypot(to->x - from->x, to->y - from->y);
            if (distance <= kUniformNumberRange) return;
            reported.push_back(&player);
            warning(diagnostic_code("W308"), most_specific(player.span, here),
                    concat(std::string(through), " of ", who(player), ", who stands ", metres(distance), " m from ",
                           who(lead), " (step ", std::to_string(step.id),
                           "'s lead); agents read numbers only within 20 m, so the FC Portugal agent may "
                           "not know that position and dies"),
                    "test what the lead sees for sure (bowner, bpos), or keep the player within 20 m of the lead");
          };
          if (c.kind == ConditionKind::ppos || c.kind == ConditionKind::canShoot)
            for (const PlayerRef& p : c.players) consider(p, quoted(c.name));
          if (c.region)
            walk::players(**c.region, [&](const PlayerRef& p) { consider(p, "a region around the position"); });
        });
      });
    }
  }

  // ------------------------------------------------------------------------------ L
  std::optional<std::pair<Vec2, std::string>> set_piece_ball(const Step& zero) {
    if (ball_) return std::pair{*ball_, std::string("the scenario's")};
    if (zero.condition) {
      std::optional<Vec2> at;
      each_condition_node(*zero.condition, [&](const Condition& c) {
        if (at || c.kind != ConditionKind::bpos || !c.region) return;
        if (const auto* point = std::get_if<Point>(&(**c.region).value))
          if (const auto* xy = std::get_if<PointXY>(&point->value); xy && !xy->x.is_param() && !xy->y.is_param())
            at = Vec2{xy->x.value, xy->y.value};
      });
      if (at) return std::pair{*at, std::string("step 0's bpos point")};
    }
    if (zero.lead_player)
      if (const auto lead = place(zero, *zero.lead_player))
        return std::pair{*lead, concat("taken at ", who(*zero.lead_player), "'s place")};
    return std::nullopt;
  }

  // Two players within 2 m of the ball both own it, and each starts its own setplay.
  void check_second_owner(const Step& zero) {
    if (!reports(diagnostic_code("W309")) || !zero.lead_player) return;
    const auto ball = set_piece_ball(zero);
    if (!ball) return;
    for (const Participant& p : zero.participants) {
      if (same_player(p.player, *zero.lead_player)) continue;
      const auto at = place(zero, p.player);
      if (!at) continue;
      const double distance = std::hypot(at->x - ball->first.x, at->y - ball->first.y);
      if (distance > kBallOwnerRange + 1e-9) continue;
      warning(diagnostic_code("W309"), most_specific(p.span, zero.span),
              concat(who(p.player), " stands ", metres(distance), " m from the ball (", ball->second,
                     ") in step 0; the FC Portugal agent counts every player within 2 m as the ball "
                     "owner, and both start a setplay of their own"),
              concat("place ", who(p.player), " more than 2 m from the ball; only step 0's lead should own it"));
    }
  }

  // ------------------------------------------------------------------------------ M
  void check_shooters_outside_the_box() {
    if (!reports(diagnostic_code("W310"))) return;
    const NamedRegionGeometry* box = find_named_region(profile_, "their_penalty_box");
    if (box == nullptr) return;
    for (const Step& step : setplay_.steps)
      lead_conditions(step, [&](const Condition& root, Span outer) {
        each_condition_node(root, [&](const Condition& c) {
          if (c.kind != ConditionKind::canShoot) return;
          for (const PlayerRef& shooter : c.players) {
            const auto at = place(step, shooter);
            if (!at || inside(box->polygon, *at)) continue;
            warning(diagnostic_code("W310"), most_specific(shooter.span, most_specific(c.span, outer)),
                    concat("`canShoot` of ", who(shooter), ", who stands at (", metres(at->x), ", ", metres(at->y),
                           ") in step ", std::to_string(step.id),
                           ", outside their penalty box; the FC Portugal agent finds canShoot true only "
                           "inside it, so this never holds"),
                    concat("place ", who(shooter), " inside their_penalty_box (", std::string(profile_.name),
                           ": x >= ", print_number(their_penalty_area(profile_).min_x),
                           ", |y| <= ", print_number(their_penalty_area(profile_).half_width), ")"));
          }
        });
      });
  }
  // The box's edges count as inside: a shooter written on the line is in it.
  static bool inside(const std::vector<Vec2>& polygon, Vec2 p) {
    if (point_in_polygon(polygon, p)) return true;
    for (std::size_t i = 0; i < polygon.size(); ++i) {
      const Vec2 a = polygon[i], b = polygon[(i + 1) % polygon.size()];
      const double dx = b.x - a.x, dy = b.y - a.y, length = std::hypot(dx, dy);
      if (length == 0) continue;
      const double t = std::clamp(((p.x - a.x) * dx + (p.y - a.y) * dy) / (length * length), 0.0, 1.0);
      if (std::hypot(a.x + t * dx - p.x, a.y + t * dy - p.y) < 1e-6) return true;
    }
    return false;
  }

  // --------------------------------------------------------------------------- N, Q
  void check_play_mode_of_step_zero(const Step& zero) {
    const auto modes = zero.condition ? required_play_modes(*zero.condition) : std::nullopt;
    if (!modes) {
      if (reports(diagnostic_code("W311")))
        warning(diagnostic_code("W311"), zero.condition ? most_specific(zero.condition->span, zero.span) : zero.span,
                "step 0 does not name a play mode; the FC Portugal agent finds it feasible in every "
                "play mode and starts it at corners and in open play",
                "add (playm M) to step 0's condition, e.g. (and (playm fk_our) ...)");
      return;
    }
    if (!reports(diagnostic_code("W314"))) return;
    if (std::all_of(modes->begin(), modes->end(), [](const Condition* c) { return opponents_mode(c->play_mode); }))
      warning(diagnostic_code("W314"), most_specific(modes->front()->span, zero.span),
              concat("step 0 starts in the opponents' play mode ", quoted(modes->front()->play_mode),
                     "; the FC Portugal agent starts a setplay only as the ball owner, so this one never starts"),
              "a defensive play needs an agent that starts it without the ball; the FC Portugal agent has none");
  }

  // ------------------------------------------------------------------------------ O
  // The agent loads an invertible setplay twice and tests only step 0: unless step 0
  // tests where the ball is, the mirrored copy is as feasible on a one-sided set piece.
  void check_mirrored_copy(const Step& zero) {
    if (!setplay_.invertible || !reports(diagnostic_code("W312"))) return;
    bool tests_ball = false;
    if (zero.condition)
      each_condition_node(*zero.condition, [&](const Condition& c) { tests_ball = tests_ball || c.kind == ConditionKind::bpos; });
    if (tests_ball) return;
    std::string side;
    const auto modes = zero.condition ? required_play_modes(*zero.condition) : std::nullopt;
    if (modes && std::all_of(modes->begin(), modes->end(),
                             [](const Condition* c) { return c->play_mode.rfind("ck_", 0) == 0; }))
      side = "a corner";
    else if (const auto ball = set_piece_ball(zero); ball && std::abs(ball->first.y) >= kCentreLine)
      side = concat("a ball off the centre line (y ", metres(ball->first.y), "; ", ball->second, ")");
    if (side.empty()) return;
    warning(diagnostic_code("W312"), setplay_.span,
            concat("invertible setplay ", quoted(setplay_.name), " starts at ", side,
                   " and step 0 does not test where the ball is; the FC Portugal agent finds its "
                   "mirrored copy as feasible and often plays that one"),
            "write `:invertible false`, or add a bpos condition to step 0 (the copy mirrors it)");
  }

  const Setplay& setplay_;
  const FieldProfile& profile_;
  Target target_;
  std::optional<Vec2> ball_;
  Diagnostics& out_;
  std::optional<std::vector<StepGeometry>> geometry_;
};

}  // namespace

bool check_agent_rules(const Setplay& setplay, const FieldProfile& profile, Target target,
                       std::optional<Vec2> ball, Diagnostics& out) {
  AgentChecker checker(setplay, profile, target, ball, out);
  checker.run();
  return checker.read_profile();
}

const FieldProfile* setplay_profile(const Setplay& setplay) {
  ProfileInference inference;
  inference.add(setplay);
  return inference.any() ? &inference.result() : nullptr;
}

void check_profile_mix(const Document& document, Target target, Diagnostics& out) {
  if (target != Target::fcportugal) return;
  const Setplay* first = nullptr;
  const FieldProfile* first_profile = nullptr;
  for (const Setplay& setplay : document.setplays) {
    const FieldProfile* profile = setplay_profile(setplay);
    if (profile == nullptr) continue;
    if (first == nullptr) {
      first = &setplay;
      first_profile = profile;
      continue;
    }
    if (profile == first_profile) continue;
    out.push_back({Severity::warning, diagnostic_code("W313"),
                   concat("setplay ", quoted(setplay.name), " is written for ", profile->name, " and ",
                          quoted(first->name), " for ", first_profile->name,
                          "; the FC Portugal agent plays every setplay of a file in its league, so an ",
                          profile->name, " play can win a ", first_profile->name, " set piece"),
                   setplay.span,
                   concat("one file per profile: `setplay export --profile ", first_profile->name,
                          "` keeps its plays and says what it drops")});
  }
}

}  // namespace setplay::detail
