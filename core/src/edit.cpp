// The edit engine (setplay/edit.hpp): each command changes a copy of one setplay; the
// splicer (edit_splice.hpp) writes the difference as the smallest reprinted nodes; the
// result is checked by parsing it back before anyone sees it.
#include "setplay/edit.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <set>

#include "edit_splice.hpp"
#include "printer_fragment.hpp"
#include "setplay/setplay.hpp"
#include "text_rules.hpp"

namespace setplay::edit {
namespace {

using text_rules::Overloaded;

// A step of a command gives a value or the command's Failure (setplay/support/result.hpp).
template <class T>
using Outcome = std::variant<T, Failure>;

std::string num(std::uint32_t n) { return std::to_string(n); }

// Edited coordinates are kept to a micrometre, so that 0.1 + 0.2 is written 0.3.
double tidy(double v) {
  const double r = std::round(v * 1e6) / 1e6;
  return r == 0 ? 0 : r;
}
// Radii and angles a drag computes are kept to a tenth (of a metre, of a degree).
double tenth(double v) {
  const double r = std::round(v * 10) / 10;
  return r == 0 ? 0 : r;
}

Number literal(double v) { return Number{tidy(v), {}}; }

Point xy_point(double x, double y) {
  Point p;
  p.value = PointXY{literal(x), literal(y)};
  return p;
}

// ------------------------------------------------------------------- addressing
Outcome<Step*> find_step(Setplay& s, std::uint32_t index) {
  if (index >= s.steps.size())
    return Failure{"step " + num(index) + " does not exist in setplay `" + s.name + "` (it has " +
                   num(static_cast<std::uint32_t>(s.steps.size())) + " steps)"};
  return &s.steps[index];
}

Outcome<Participant*> find_participant(Step& step, std::uint32_t index) {
  if (index >= step.participants.size())
    return Failure{"participant " + num(index) + " does not exist in step " + num(step.id)};
  return &step.participants[index];
}

Outcome<Transition*> find_transition(Step& step, std::uint32_t index) {
  if (index >= step.transitions.size())
    return Failure{"transition " + num(index) + " does not exist in step " + num(step.id)};
  return &step.transitions[index];
}

bool has_step_id(const Setplay& s, std::uint32_t id) {
  return std::any_of(s.steps.begin(), s.steps.end(), [&](const Step& st) { return st.id == id; });
}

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

template <class Visit>
void each_region(Condition& c, Visit&& visit) {
  if (c.region) each_region_in(**c.region, visit);
  for (Condition& sub : c.operands) each_region(sub, visit);
}
template <class Visit>
void each_region(Action& a, Visit&& visit) {
  if (a.region) each_region_in(**a.region, visit);
  for (Action& sub : a.actions) each_region(sub, visit);
}
template <class Visit>
void each_region(Setplay& s, Visit&& visit) {
  if (s.abort_condition) each_region(*s.abort_condition, visit);
  for (Step& step : s.steps) {
    for (Participant& p : step.participants)
      if (p.at) each_region_in(*p.at, visit);
    if (step.condition) each_region(*step.condition, visit);
    for (Transition& t : step.transitions) {
      if (t.condition) each_region(*t.condition, visit);
      for (Directive& d : t.directives)
        for (Action& a : d.actions) each_region(a, visit);
    }
  }
}

// Every point written directly in a region (not inside a nested region).
template <class Visit>
void each_point_of(Region& r, Visit&& visit) {
  std::visit(Overloaded{
                 [&](Point& p) { each_point(p, visit); },
                 [&](Arc& a) { each_point(a.center, visit); },
                 [&](Triangle& t) {
                   for (Point& p : t.points) each_point(p, visit);
                 },
                 [&](Rectangle& t) {
                   for (Point& p : t.points) each_point(p, visit);
                 },
                 [](auto&) {},
             },
             r.value);
}

template <class Visit>
void each_player(Region& r, Visit&& visit) {
  each_region_in(r, [&](Region& sub) {
    each_point_of(sub, [&](Point& p) {
      if (auto* of = std::get_if<PointOfPlayer>(&p.value)) visit(of->player);
    });
  });
}
template <class Visit>
void each_player(Action& a, Visit&& visit) {
  if (a.region) each_player(**a.region, visit);
  for (PlayerRef& p : a.players) visit(p);
  for (AttentionObject& o : a.objects)
    if (o.kind == AttentionObject::Kind::player) visit(o.player);
  for (Action& sub : a.actions) each_player(sub, visit);
}
template <class Visit>
void each_player(Condition& c, Visit&& visit) {
  for (PlayerRef& p : c.players) visit(p);
  for (PlayerRef& p : c.to_players) visit(p);
  if (c.region) each_player(**c.region, visit);
  for (Condition& sub : c.operands) each_player(sub, visit);
}
template <class Visit>
void each_player(Setplay& s, Visit&& visit) {
  for (PlayerRef& p : s.players) visit(p);
  if (s.abort_condition) each_player(*s.abort_condition, visit);
  for (Step& step : s.steps) {
    for (Participant& p : step.participants) {
      visit(p.player);
      if (p.at) each_player(*p.at, visit);
    }
    if (step.condition) each_player(*step.condition, visit);
    if (step.lead_player) visit(*step.lead_player);
    for (Transition& t : step.transitions) {
      if (t.condition) each_player(*t.condition, visit);
      for (Directive& d : t.directives) {
        for (PlayerRef& p : d.players) visit(p);
        for (Action& a : d.actions) each_player(a, visit);
      }
    }
  }
}

// ------------------------------------------------------------------ geometry
bool literal_xy(const Point& p, double& x, double& y) {
  const auto* v = std::get_if<PointXY>(&p.value);
  if (v == nullptr || v->x.is_param() || v->y.is_param()) return false;
  x = v->x.value;
  y = v->y.value;
  return true;
}

// Shifts a point by (dx, dy): a literal point or a ptRel's offset. False: it cannot.
bool shift_point(Point& p, double dx, double dy) {
  if (auto* v = std::get_if<PointXY>(&p.value)) {
    if (v->x.is_param() || v->y.is_param()) return false;
    // An axis not moved keeps its number as it is (a nudge along x leaves y's text alone).
    if (dx != 0) v->x = literal(v->x.value + dx);
    if (dy != 0) v->y = literal(v->y.value + dy);
    return true;
  }
  if (auto* v = std::get_if<PointRelative>(&p.value)) {
    if (v->x.is_param() || v->y.is_param()) return false;
    if (dx != 0) v->x = literal(v->x.value + dx);
    if (dy != 0) v->y = literal(v->y.value + dy);
    return true;
  }
  return false;
}

std::optional<Failure> shift_region(Region& r, double dx, double dy) {
  const Failure cannot{"this region cannot be moved: it is not made of literal points or "
                       "ptRel offsets"};
  return std::visit(
      Overloaded{
          [&](Point& p) -> std::optional<Failure> {
            if (!shift_point(p, dx, dy)) return cannot;
            return std::nullopt;
          },
          [&](Arc& a) -> std::optional<Failure> {
            if (!shift_point(a.center, dx, dy)) return cannot;
            return std::nullopt;
          },
          [&](Triangle& t) -> std::optional<Failure> {
            for (Point& p : t.points)
              if (!shift_point(p, dx, dy)) return cannot;
            return std::nullopt;
          },
          [&](Rectangle& t) -> std::optional<Failure> {
            for (Point& p : t.points)
              if (!shift_point(p, dx, dy)) return cannot;
            return std::nullopt;
          },
          [&](auto&) -> std::optional<Failure> {
            return Failure{"a named, variable or parameter region cannot be moved"};
          },
      },
      r.value);
}

// Where a region made of literal points sits: its point, rec middle, triang centroid,
// arc centre.
std::optional<std::pair<double, double>> literal_centre(const Region& r) {
  double x = 0, y = 0;
  if (const auto* p = std::get_if<Point>(&r.value)) {
    if (literal_xy(*p, x, y)) return std::pair{x, y};
    return std::nullopt;
  }
  if (const auto* a = std::get_if<Arc>(&r.value)) {
    if (literal_xy(a->center, x, y)) return std::pair{x, y};
    return std::nullopt;
  }
  const std::vector<Point>* points = nullptr;
  if (const auto* t = std::get_if<Triangle>(&r.value)) points = &t->points;
  if (const auto* t = std::get_if<Rectangle>(&r.value)) points = &t->points;
  if (points == nullptr || points->empty()) return std::nullopt;
  double sx = 0, sy = 0;
  for (const Point& p : *points) {
    if (!literal_xy(p, x, y)) return std::nullopt;
    sx += x;
    sy += y;
  }
  const double n = static_cast<double>(points->size());
  return std::pair{sx / n, sy / n};
}

// --------------------------------------------------------------- fragments
// A fragment is parsed inside a minimal setplay; its own span must then be the whole
// fragment, so that text like `(true)) (x` cannot reach outside the node.
constexpr std::string_view kStepHead =
    "(setplay :name fragment :invertible false :steps (seq (step :id 0 :waitTime 0 "
    ":abortTime 0 ";

std::string_view trimmed(std::string_view s) {
  const auto blank = [](char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; };
  while (!s.empty() && blank(s.front())) s.remove_prefix(1);
  while (!s.empty() && blank(s.back())) s.remove_suffix(1);
  return s;
}

Outcome<Document> parse_wrapped(std::string_view what, std::string_view fragment,
                                const std::string& prefix, std::string_view suffix) {
  std::string text = prefix;
  text += fragment;
  text += suffix;
  ParseResult parsed = parse(text);
  for (const Diagnostic& d : parsed.diagnostics) {
    if (d.severity != Severity::error) continue;
    const std::uint32_t at = d.span.begin > prefix.size()
                                 ? d.span.begin - static_cast<std::uint32_t>(prefix.size())
                                 : 0;
    return Failure{std::string(what) + " fragment, column " +
                   num(std::min<std::uint32_t>(at, static_cast<std::uint32_t>(fragment.size())) +
                       1) +
                   ": " + d.message};
  }
  return std::move(parsed.document);
}

Outcome<Condition> parse_condition(std::string_view source) {
  const std::string_view fragment = trimmed(source);
  if (fragment.empty()) return Failure{"the condition fragment is empty"};
  const std::string prefix = std::string(kStepHead) + ":condition ";
  auto doc = parse_wrapped("condition", fragment, prefix, ")))");
  if (auto* f = std::get_if<Failure>(&doc)) return *f;
  Document& d = std::get<Document>(doc);
  if (d.setplays.size() != 1 || d.setplays[0].steps.size() != 1 ||
      !d.setplays[0].steps[0].condition)
    return Failure{"the condition fragment is not one condition"};
  Condition c = *d.setplays[0].steps[0].condition;
  if (c.span.begin != prefix.size() || c.span.end != prefix.size() + fragment.size())
    return Failure{"the condition fragment must be exactly one condition, `(...)`"};
  return c;
}

Outcome<Directive> parse_directive(std::string_view source) {
  const std::string_view fragment = trimmed(source);
  if (fragment.empty()) return Failure{"the directive fragment is empty"};
  const std::string prefix = std::string(kStepHead) + ":transitions (list (finish :directives (list ";
  auto doc = parse_wrapped("directive", fragment, prefix, "))))))");
  if (auto* f = std::get_if<Failure>(&doc)) return *f;
  Document& d = std::get<Document>(doc);
  if (d.setplays.size() != 1 || d.setplays[0].steps.size() != 1 ||
      d.setplays[0].steps[0].transitions.size() != 1 ||
      d.setplays[0].steps[0].transitions[0].directives.size() != 1)
    return Failure{"the directive fragment is not one directive"};
  Directive r = d.setplays[0].steps[0].transitions[0].directives[0];
  if (r.span.begin != prefix.size() || r.span.end != prefix.size() + fragment.size())
    return Failure{"the directive fragment must be exactly one `(do ...)` or `(dont ...)`"};
  return r;
}

// A structured node is taken as the parser would read its print: what the text will say.
Outcome<Condition> resolve(const Source<Condition>& source) {
  if (const auto* text = std::get_if<std::string>(&source)) return parse_condition(*text);
  return parse_condition(print(std::get<Condition>(source)));
}
Outcome<Directive> resolve(const Source<Directive>& source) {
  if (const auto* text = std::get_if<std::string>(&source)) return parse_directive(*text);
  return parse_directive(print(std::get<Directive>(source)));
}

// An action fragment, parsed inside a directive as the directive's one action.
Outcome<Action> parse_action(std::string_view source) {
  const std::string_view fragment = trimmed(source);
  if (fragment.empty()) return Failure{"the action fragment is empty"};
  const std::string prefix = std::string(kStepHead) +
                             ":transitions (list (finish :directives (list (do :players (list p) "
                             ":actions (list ";
  auto doc = parse_wrapped("action", fragment, prefix, "))))))))");
  if (auto* f = std::get_if<Failure>(&doc)) return *f;
  const Document& d = std::get<Document>(doc);
  if (d.setplays.size() != 1 || d.setplays[0].steps.size() != 1 ||
      d.setplays[0].steps[0].transitions.size() != 1 ||
      d.setplays[0].steps[0].transitions[0].directives.size() != 1 ||
      d.setplays[0].steps[0].transitions[0].directives[0].actions.size() != 1)
    return Failure{"the action fragment is not one action"};
  Action a = d.setplays[0].steps[0].transitions[0].directives[0].actions[0];
  if (a.span.begin != prefix.size() || a.span.end != prefix.size() + fragment.size())
    return Failure{"the action fragment must be exactly one action, `(...)`"};
  return a;
}
Outcome<Action> resolve(const Source<Action>& source) {
  if (const auto* text = std::get_if<std::string>(&source)) return parse_action(*text);
  return parse_action(print(std::get<Action>(source)));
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


// ----------------------------------------------------------- every node, mutable
// Calls visit(node) for every node with a span below (and including) the argument.
template <class Visit>
void every_node(PlayerRef& p, Visit&& visit) {
  visit(p);
}
template <class Visit>
void every_node(Point& p, Visit&& visit) {
  visit(p);
  std::visit(Overloaded{
                 [&](PointOfPlayer& v) { every_node(v.player, visit); },
                 [&](PointRelative& v) { every_node(*v.origin, visit); },
                 [&](PointVariable& v) {
                   if (v.value) every_node(**v.value, visit);
                 },
                 [&](PointArithmetic& v) {
                   every_node(*v.lhs, visit);
                   every_node(*v.rhs, visit);
                 },
                 [](auto&) {},
             },
             p.value);
}
template <class Visit>
void every_node(Region& r, Visit&& visit) {
  visit(r);
  std::visit(Overloaded{
                 [&](Point& p) { every_node(p, visit); },
                 [&](RegionVariable& v) {
                   if (v.value) every_node(**v.value, visit);
                 },
                 [&](Arc& a) { every_node(a.center, visit); },
                 [&](Triangle& t) {
                   for (Point& p : t.points) every_node(p, visit);
                 },
                 [&](Rectangle& t) {
                   for (Point& p : t.points) every_node(p, visit);
                 },
                 [](auto&) {},
             },
             r.value);
}
template <class Visit>
void every_node(Action& a, Visit&& visit) {
  visit(a);
  if (a.region) every_node(**a.region, visit);
  for (PlayerRef& p : a.players) every_node(p, visit);
  for (AttentionObject& o : a.objects)
    if (o.kind == AttentionObject::Kind::player) every_node(o.player, visit);
  for (Action& sub : a.actions) every_node(sub, visit);
}
template <class Visit>
void every_node(Condition& c, Visit&& visit) {
  visit(c);
  for (PlayerRef& p : c.players) every_node(p, visit);
  for (PlayerRef& p : c.to_players) every_node(p, visit);
  if (c.region) every_node(**c.region, visit);
  for (Condition& sub : c.operands) every_node(sub, visit);
}
template <class Visit>
void every_node(Directive& d, Visit&& visit) {
  visit(d);
  for (PlayerRef& p : d.players) every_node(p, visit);
  for (Action& a : d.actions) every_node(a, visit);
}
template <class Visit>
void every_node(Participant& p, Visit&& visit) {
  visit(p);
  every_node(p.player, visit);
  if (p.at) every_node(*p.at, visit);
}
template <class Visit>
void every_node(Transition& t, Visit&& visit) {
  visit(t);
  if (t.condition) every_node(*t.condition, visit);
  for (Directive& d : t.directives) every_node(d, visit);
}
template <class Visit>
void every_node(Step& s, Visit&& visit) {
  visit(s);
  for (Participant& p : s.participants) every_node(p, visit);
  if (s.condition) every_node(*s.condition, visit);
  if (s.lead_player) every_node(*s.lead_player, visit);
  for (Transition& t : s.transitions) every_node(t, visit);
}
template <class Visit>
void every_node(Setplay& s, Visit&& visit) {
  visit(s);
  for (PlayerRef& p : s.players) every_node(p, visit);
  if (s.abort_condition) every_node(*s.abort_condition, visit);
  for (Step& st : s.steps) every_node(st, visit);
}

std::string_view node_kind_name(const AnyNode& node) {
  static constexpr std::string_view kNames[] = {"setplay", "step", "transition", "directive",
                                                "participant", "action", "condition", "region",
                                                "point", "player"};
  return kNames[node.index()];
}

// --------------------------------------------------------------------- commands
// Each changes `s` (a copy) or fails; `doc` is the whole document (copy) for context.
using Change = std::optional<Failure>;

#define TRY_ASSIGN(var, expr)                                   \
  auto var##_outcome = (expr);                                  \
  if (auto* f = std::get_if<Failure>(&var##_outcome)) return *f; \
  auto var = std::get<0>(var##_outcome)

Change locate_participant(Setplay& s, const ParticipantAddress& at, Participant*& out) {
  TRY_ASSIGN(step, find_step(s, at.step));
  TRY_ASSIGN(participant, find_participant(*step, at.participant));
  out = participant;
  return std::nullopt;
}

Change run(Setplay& s, const MoveParticipant& c) {
  Participant* p = nullptr;
  if (auto f = locate_participant(s, c.at, p)) return f;
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) return Failure{"x and y must be finite numbers"};
  if (!p->at) {
    Region r;
    r.value = xy_point(c.x, c.y);
    p->at = std::move(r);
    return std::nullopt;
  }
  if (auto* point = std::get_if<Point>(&p->at->value);
      point != nullptr && std::holds_alternative<PointXY>(point->value)) {
    double x = 0, y = 0;
    if (!literal_xy(*point, x, y)) return Failure{"the participant's point is given by a parameter"};
    *point = xy_point(c.x, c.y);
    return std::nullopt;
  }
  const auto centre = literal_centre(*p->at);
  if (!centre)
    return Failure{"the participant's position is not made of literal points; move it by an "
                   "offset (translateParticipant)"};
  return shift_region(*p->at, c.x - centre->first, c.y - centre->second);
}

Change run(Setplay& s, const TranslateParticipant& c) {
  Participant* p = nullptr;
  if (auto f = locate_participant(s, c.at, p)) return f;
  if (!std::isfinite(c.dx) || !std::isfinite(c.dy)) return Failure{"dx and dy must be finite"};
  if (!p->at) return Failure{"the participant has no position to move; place it first"};
  return shift_region(*p->at, c.dx, c.dy);
}

Change run(Setplay& s, const NudgeParticipant& c) {
  Participant* p = nullptr;
  if (auto f = locate_participant(s, c.at, p)) return f;
  if (!p->at) return Failure{"the participant has no position to nudge; place it first"};
  const auto [dx, dy] = nudge_delta(c.direction, c.size);
  return shift_region(*p->at, dx, dy);
}

Change run(Setplay& s, const MoveRegionHandle& c) {
  if (!std::isfinite(c.x) || !std::isfinite(c.y)) return Failure{"x and y must be finite numbers"};
  Region* region = nullptr;
  each_region(s, [&](Region& r) {
    if (region == nullptr && r.span.begin == c.region_offset) region = &r;
  });
  if (region == nullptr)
    return Failure{"no region starts at byte " + num(c.region_offset) + " of setplay `" + s.name +
                   "`"};
  if (c.handle == RegionHandle::body) return shift_region(*region, c.x, c.y);
  if (c.handle == RegionHandle::point) {
    std::vector<Point>* points = nullptr;
    if (auto* t = std::get_if<Triangle>(&region->value)) points = &t->points;
    if (auto* t = std::get_if<Rectangle>(&region->value)) points = &t->points;
    if (points == nullptr) return Failure{"only a rec or triang has corner handles"};
    if (c.index >= points->size())
      return Failure{"the region has no corner " + num(c.index)};
    Point& p = (*points)[c.index];
    if (std::holds_alternative<PointXY>(p.value)) {
      double x = 0, y = 0;
      if (!literal_xy(p, x, y)) return Failure{"that corner is given by a parameter"};
      p = xy_point(c.x, c.y);
      return std::nullopt;
    }
    return Failure{"that corner is not a literal point"};
  }
  auto* arc = std::get_if<Arc>(&region->value);
  if (arc == nullptr) return Failure{"only an arc has centre, radius and angle handles"};
  double cx = 0, cy = 0;
  const bool literal_centre_point = literal_xy(arc->center, cx, cy);
  if (c.handle == RegionHandle::center) {
    if (!literal_centre_point) return Failure{"the arc's centre is not a literal point"};
    arc->center = xy_point(c.x, c.y);
    return std::nullopt;
  }
  if (!literal_centre_point) return Failure{"the arc's centre is not a literal point"};
  const double dist = std::hypot(c.x - cx, c.y - cy);
  const double angle = std::atan2(c.y - cy, c.x - cx) * 180 / std::numbers::pi;
  const auto modulo360 = [](double a) { return std::fmod(std::fmod(a, 360) + 360, 360); };
  switch (c.handle) {
    case RegionHandle::radius_small:
      if (arc->radius_large.is_param()) return Failure{"the arc's radii are parameters"};
      arc->radius_small = Number{tenth(std::min(dist, arc->radius_large.value)), {}};
      return std::nullopt;
    case RegionHandle::radius_large:
      if (arc->radius_small.is_param()) return Failure{"the arc's radii are parameters"};
      arc->radius_large = Number{tenth(std::max(dist, arc->radius_small.value)), {}};
      return std::nullopt;
    case RegionHandle::angle_begin: {
      if (arc->angle_begin.is_param() || arc->angle_span.is_param())
        return Failure{"the arc's angles are parameters"};
      const double end = arc->angle_begin.value + arc->angle_span.value;
      const double begin = tenth(angle);
      arc->angle_begin = Number{begin, {}};
      arc->angle_span = Number{tenth(modulo360(end - begin)), {}};
      return std::nullopt;
    }
    case RegionHandle::angle_end:
      if (arc->angle_begin.is_param()) return Failure{"the arc's angles are parameters"};
      arc->angle_span = Number{tenth(modulo360(angle - arc->angle_begin.value)), {}};
      return std::nullopt;
    default: return Failure{"unknown region handle"};
  }
}

// nextStep transitions to `from` lead to `to` instead.
void retarget(Setplay& s, std::uint32_t from, std::uint32_t to) {
  for (Step& st : s.steps)
    for (Transition& t : st.transitions)
      if (t.kind == TransitionKind::next_step && t.next_step == from) t.next_step = to;
}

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

Change check_player(const PlayerRef& p) {
  if (p.is_role() && !text_rules::is_name(p.role))
    return Failure{"`" + p.role + "` is not a role name (letters, digits, `_` and `-`)"};
  return std::nullopt;
}

Change run(Setplay& s, const SetLeadPlayer& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  if (c.player) {
    if (auto f = check_player(*c.player)) return f;
    PlayerRef p = *c.player;
    p.span = {};
    step->lead_player = p;
  } else {
    step->lead_player.reset();
  }
  return std::nullopt;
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

bool same_player(const PlayerRef& a, const PlayerRef& b) {
  if (a.is_role() || b.is_role()) return a.role == b.role;
  return a.team == b.team && a.number == b.number;
}

Change run(Setplay& s, const AddParticipant& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  if (auto f = check_player(c.player)) return f;
  if (c.x.has_value() != c.y.has_value()) return Failure{"give both x and y, or neither"};
  for (const Participant& p : step->participants)
    if (same_player(p.player, c.player))
      return Failure{"`" + print(c.player) + "` already takes part in step " + num(step->id)};
  Participant p;
  p.player = c.player;
  p.player.span = {};
  if (c.x) {
    if (!std::isfinite(*c.x) || !std::isfinite(*c.y)) return Failure{"x and y must be finite"};
    Region r;
    r.value = xy_point(*c.x, *c.y);
    p.at = std::move(r);
  }
  step->participants.push_back(std::move(p));
  if (c.player.is_role() && std::none_of(s.players.begin(), s.players.end(), [&](const PlayerRef& d) {
        return d.role == c.player.role;
      })) {
    PlayerRef d;
    d.role = c.player.role;
    s.players.push_back(d);
  }
  return std::nullopt;
}

Change run(Setplay& s, const RemoveParticipant& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(p, find_participant(*step, c.at.participant));
  (void)p;
  step->participants.erase(step->participants.begin() + c.at.participant);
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

Change run(Setplay& s, const SetCondition& c) {
  OptionalBox<Condition>* slot = nullptr;
  if (c.place == ConditionPlace::abort) {
    slot = &s.abort_condition;
  } else {
    TRY_ASSIGN(step, find_step(s, c.at.step));
    if (c.place == ConditionPlace::step) {
      slot = &step->condition;
    } else {
      TRY_ASSIGN(t, find_transition(*step, c.at.transition));
      slot = &t->condition;
    }
  }
  if (!c.condition) {
    if (c.place == ConditionPlace::step) return Failure{"a step's condition cannot be removed; set (true)"};
    slot->reset();
    return std::nullopt;
  }
  TRY_ASSIGN(condition, resolve(*c.condition));
  *slot = std::move(condition);
  return std::nullopt;
}

Change run(Setplay& s, const SetDirective& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  if (c.directive > t->directives.size())
    return Failure{"directive " + num(c.directive) + " does not exist in that transition"};
  TRY_ASSIGN(directive, resolve(c.value));
  if (c.directive == t->directives.size())
    t->directives.push_back(std::move(directive));
  else
    t->directives[c.directive] = std::move(directive);
  return std::nullopt;
}

Change run(Setplay& s, const RemoveDirective& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  if (c.directive >= t->directives.size())
    return Failure{"directive " + num(c.directive) + " does not exist in that transition"};
  t->directives.erase(t->directives.begin() + c.directive);
  return std::nullopt;
}

Change run(Setplay& s, const AddAction& c) {
  TRY_ASSIGN(step, find_step(s, c.at.step));
  TRY_ASSIGN(t, find_transition(*step, c.at.transition));
  if (auto f = check_player(c.player)) return f;
  TRY_ASSIGN(action, resolve(c.action));
  PlayerRef player = c.player;
  player.span = {};
  for (auto d = t->directives.rbegin(); d != t->directives.rend(); ++d) {
    if (!d->forbid && d->players.size() == 1 && same_player(d->players.front(), player)) {
      d->actions.push_back(std::move(action));
      return std::nullopt;
    }
  }
  Directive directive;
  directive.players.push_back(std::move(player));
  directive.actions.push_back(std::move(action));
  t->directives.push_back(std::move(directive));
  return std::nullopt;
}

Change run(Setplay& s, const RenameRole& c) {
  if (!text_rules::is_name(c.to) || text_rules::looks_numeric(c.to))
    return Failure{"`" + c.to + "` is not a role name (letters, digits, `_` and `-`)"};
  bool found = false, taken = false;
  each_player(s, [&](PlayerRef& p) {
    if (!p.is_role()) return;
    found = found || p.role == c.from;
    taken = taken || p.role == c.to;
  });
  if (!found) return Failure{"role `" + c.from + "` does not occur in setplay `" + s.name + "`"};
  if (c.from == c.to) return std::nullopt;
  if (taken) return Failure{"role `" + c.to + "` is already used in setplay `" + s.name + "`"};
  each_player(s, [&](PlayerRef& p) {
    if (p.is_role() && p.role == c.from) p.role = c.to;
  });
  return std::nullopt;
}

// --------------------------------------------------------------------- mirror
// left <-> right inside a named region's name: far_left <-> far_right, our_leftwing_back
// <-> our_rightwing_back, left_box <-> right_box.
std::string swap_sides(std::string_view name) {
  std::string out;
  for (std::size_t i = 0; i < name.size();) {
    if (name.substr(i, 4) == "left") {
      out += "right";
      i += 4;
    } else if (name.substr(i, 5) == "right") {
      out += "left";
      i += 5;
    } else {
      out += name[i++];
    }
  }
  return out;
}

std::optional<Failure> mirror_point(Point& p) {
  std::optional<Failure> failure;
  each_point(p, [&](Point& q) {
    if (failure) return;
    if (auto* v = std::get_if<PointXY>(&q.value)) {
      if (v->y.is_param()) {
        failure = Failure{"cannot mirror: a y given by the parameter `" + v->y.param + "`"};
        return;
      }
      v->y = literal(-v->y.value);
    } else if (auto* r = std::get_if<PointRelative>(&q.value)) {
      if (r->y.is_param()) {
        failure = Failure{"cannot mirror: a ptRel offset given by the parameter `" + r->y.param + "`"};
        return;
      }
      r->y = literal(-r->y.value);
    } else if (auto* a = std::get_if<PointArithmetic>(&q.value)) {
      if (a->op == '*' || a->op == '/')
        failure = Failure{std::string("cannot mirror point arithmetic `") + a->op + "`"};
    }
  });
  return failure;
}

std::optional<Failure> mirror_region(Region& r) {
  std::optional<Failure> failure;
  each_region_in(r, [&](Region& sub) {
    if (failure) return;
    if (auto* n = std::get_if<RegionNamed>(&sub.value)) {
      n->name = swap_sides(n->name);
      return;
    }
    if (auto* a = std::get_if<Arc>(&sub.value)) {
      if (a->angle_begin.is_param() || a->angle_span.is_param()) {
        failure = Failure{"cannot mirror an arc whose angles are parameters"};
        return;
      }
      // The angles [b, b + s] become [-(b + s), -b].
      a->angle_begin = literal(-(a->angle_begin.value + a->angle_span.value));
    }
    std::visit(Overloaded{
                   [&](Point& p) { failure = mirror_point(p); },
                   [&](Arc& a) { failure = mirror_point(a.center); },
                   [&](Triangle& t) {
                     for (Point& p : t.points)
                       if (!failure) failure = mirror_point(p);
                   },
                   [&](Rectangle& t) {
                     for (Point& p : t.points)
                       if (!failure) failure = mirror_point(p);
                   },
                   [](auto&) {},
               },
               sub.value);
  });
  return failure;
}

Change run(Setplay& s, const Mirror&) {
  if (!s.invertible)
    return Failure{"setplay `" + s.name + "` is not `:invertible true`; the library mirrors only "
                   "invertible setplays"};
  // The outermost regions; mirror_region descends into regVar values.
  std::optional<Failure> failure;
  auto visit_top = [&](Region& r) {
    if (!failure) failure = mirror_region(r);
  };
  auto conditions = [&](auto&& self, Condition& c) -> void {
    if (c.region) visit_top(**c.region);
    for (Condition& sub : c.operands) self(self, sub);
  };
  auto actions = [&](auto&& self, Action& a) -> void {
    if (a.region) visit_top(**a.region);
    for (Action& sub : a.actions) self(self, sub);
  };
  if (s.abort_condition) conditions(conditions, *s.abort_condition);
  for (Step& st : s.steps) {
    for (Participant& p : st.participants)
      if (p.at) visit_top(*p.at);
    if (st.condition) conditions(conditions, *st.condition);
    for (Transition& t : st.transitions) {
      if (t.condition) conditions(conditions, *t.condition);
      for (Directive& d : t.directives)
        for (Action& a : d.actions) actions(actions, a);
    }
  }
  return failure;
}


Change run(Setplay& s, const ReplaceNode& c) {
  bool found = false;
  std::visit(
      [&](const auto& replacement) {
        using Node = std::decay_t<decltype(replacement)>;
        every_node(s, [&](auto& n) {
          if constexpr (std::is_same_v<std::decay_t<decltype(n)>, Node>) {
            if (!found && n.span.begin == c.offset) {
              found = true;
              const Span keep = n.span;
              if constexpr (std::is_same_v<Node, Setplay>) {
                // The comments before a setplay lie outside its text: they stay.
                auto comments = std::move(n.comments);
                n = replacement;
                n.comments = std::move(comments);
              } else {
                n = replacement;
              }
              n.span = keep;
            }
          }
        });
      },
      c.node);
  if (!found)
    return Failure{"no " + std::string(node_kind_name(c.node)) + " starts at byte " +
                   num(c.offset) + " of setplay `" + s.name + "`"};
  return std::nullopt;
}

Change run_command(Setplay& s, const Command& command) {
  return std::visit([&](const auto& c) { return run(s, c); }, command);
}

std::uint32_t setplay_of(const Command& command) {
  return std::visit(
      Overloaded{
          [](const MoveParticipant& c) { return c.at.setplay; },
          [](const TranslateParticipant& c) { return c.at.setplay; },
          [](const NudgeParticipant& c) { return c.at.setplay; },
          [](const RemoveParticipant& c) { return c.at.setplay; },
          [](const MoveRegionHandle& c) { return c.setplay; },
          [](const AddStep& c) { return c.setplay; },
          [](const RenumberSteps& c) { return c.setplay; },
          [](const RenameRole& c) { return c.setplay; },
          [](const Mirror& c) { return c.setplay; },
          [](const ReplaceNode& c) { return c.setplay; },
          [](const auto& c) { return c.at.setplay; },
      },
      command);
}

// ------------------------------------------------------------------ assembling
Patch merge(std::string_view text, std::vector<edit_detail::Splice> splices) {
  std::sort(splices.begin(), splices.end(),
            [](const auto& a, const auto& b) { return a.begin < b.begin || (a.begin == b.begin && a.end < b.end); });
  Patch patch;
  if (splices.empty()) return patch;
  patch.begin = splices.front().begin;
  std::uint32_t at = patch.begin;
  for (const auto& s : splices) {
    patch.replacement.append(text.substr(at, s.begin - at));
    patch.replacement += s.text;
    at = std::max(at, s.end);
  }
  patch.end = at;
  return patch;
}

bool disjoint(const std::vector<edit_detail::Splice>& splices) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spans;
  for (const auto& s : splices) spans.emplace_back(s.begin, s.end);
  std::sort(spans.begin(), spans.end());
  for (std::size_t i = 1; i < spans.size(); ++i)
    if (spans[i].first < spans[i - 1].second) return false;
  return true;
}

// The patch's text parses without errors into `expected`.
bool reads_as(std::string_view text, const Patch& patch, const Document& expected, ParseResult& got) {
  const std::string after = apply_patch(text, patch);
  ParseResult parsed = parse(after);
  if (has_errors(parsed.diagnostics)) return false;
  if (!(parsed.document == expected)) return false;
  got = std::move(parsed);
  return true;
}

Failure failed(std::string message) { return Failure{std::move(message), {}}; }

}  // namespace

std::string apply_patch(std::string_view text, const Patch& patch) {
  const std::size_t begin = std::min<std::size_t>(patch.begin, text.size());
  const std::size_t end = std::clamp<std::size_t>(patch.end, begin, text.size());
  std::string out;
  out.reserve(text.size() - (end - begin) + patch.replacement.size());
  out.append(text.substr(0, begin));
  out += patch.replacement;
  out.append(text.substr(end));
  return out;
}

Patch inverse(std::string_view text, const Patch& patch) {
  const std::size_t begin = std::min<std::size_t>(patch.begin, text.size());
  const std::size_t end = std::clamp<std::size_t>(patch.end, begin, text.size());
  Patch back;
  back.begin = static_cast<std::uint32_t>(begin);
  back.end = static_cast<std::uint32_t>(begin + patch.replacement.size());
  back.replacement = std::string(text.substr(begin, end - begin));
  return back;
}

std::string_view command_name(const Command& command) {
  return std::visit(Overloaded{
                        [](const MoveParticipant&) { return "moveParticipant"; },
                        [](const TranslateParticipant&) { return "translateParticipant"; },
                        [](const NudgeParticipant&) { return "nudgeParticipant"; },
                        [](const MoveRegionHandle&) { return "moveRegionHandle"; },
                        [](const SetStepNumber&) { return "setStepNumber"; },
                        [](const SetLeadPlayer&) { return "setLeadPlayer"; },
                        [](const AddStep&) { return "addStep"; },
                        [](const RemoveStep&) { return "removeStep"; },
                        [](const RenumberSteps&) { return "renumberSteps"; },
                        [](const AddParticipant&) { return "addParticipant"; },
                        [](const RemoveParticipant&) { return "removeParticipant"; },
                        [](const AddTransition&) { return "addTransition"; },
                        [](const RemoveTransition&) { return "removeTransition"; },
                        [](const MoveTransition&) { return "moveTransition"; },
                        [](const SetTransitionTarget&) { return "setTransitionTarget"; },
                        [](const SetCondition&) { return "setCondition"; },
                        [](const SetDirective&) { return "setDirective"; },
                        [](const RemoveDirective&) { return "removeDirective"; },
                        [](const RenameRole&) { return "renameRole"; },
                        [](const Mirror&) { return "mirror"; },
                        [](const ReplaceNode&) { return "replaceNode"; },
                        [](const AddAction&) { return "addAction"; },
                    },
                    command);
}

double nudge_metres(NudgeSize size) {
  for (const NudgeSizeInfo& row : kNudgeSizes)
    if (row.size == size) return row.metres;
  return 0;
}

std::pair<double, double> nudge_delta(Direction direction, NudgeSize size) {
  const double m = nudge_metres(size);
  switch (direction) {
    case Direction::left: return {-m, 0.0};
    case Direction::right: return {m, 0.0};
    case Direction::up: return {0.0, -m};
    case Direction::down: return {0.0, m};
  }
  return {0.0, 0.0};
}

Result<Edited> apply(std::string_view text, const Command& command) {
  if (text.size() > 0xFFFFFFF0u) return failed("the text is too large to edit");
  ParseResult parsed = parse(text);
  if (has_errors(parsed.diagnostics)) {
    const Diagnostic& first =
        *std::find_if(parsed.diagnostics.begin(), parsed.diagnostics.end(),
                      [](const Diagnostic& d) { return d.severity == Severity::error; });
    const LineColumn at = SourceMap(text).locate(first.span.begin);
    return failed("the text does not parse (" + num(at.line) + ":" + num(at.column) + ": " +
                  first.message + "); fix it before a graphical edit");
  }
  Result<Edited> result = apply(text, parsed.document, command);
  if (result && result->patch.empty()) result->diagnostics = std::move(parsed.diagnostics);
  return result;
}

Result<Edited> apply(std::string_view text, const Document& document, const Command& command) {
  const std::uint32_t index = setplay_of(command);
  if (index >= document.setplays.size())
    return failed("setplay " + num(index) + " does not exist (the file has " +
                  num(static_cast<std::uint32_t>(document.setplays.size())) + ")");
  const Setplay& before = document.setplays[index];
  Setplay after = before;
  if (auto failure = run_command(after, command)) return failed(std::move(failure->message));

  Edited result;
  if (after == before) {
    result.document = document;
    return result;
  }
  Document expected = document;
  expected.setplays[index] = after;

  const bool roles_before = fragment::some_role_is_prefix_of_another(before);
  const bool roles_after = fragment::some_role_is_prefix_of_another(after);
  ParseResult got;
  // The smallest splices, unless the prefix-role rule flips: then every role reference
  // in the setplay changes its spelling, and the setplay is written whole.
  if (roles_before == roles_after) {
    auto splices = edit_detail::diff_setplay(text, before, after, roles_after);
    if (disjoint(splices)) {
      Patch patch = merge(text, std::move(splices));
      if (reads_as(text, patch, expected, got)) {
        result.undo = inverse(text, patch);
        result.patch = std::move(patch);
        result.document = std::move(got.document);
        result.diagnostics = std::move(got.diagnostics);
        return result;
      }
    }
  }
  Patch whole{before.span.begin, before.span.end,
              edit_detail::reindent(fragment::print_setplay_body(after), text, before.span.begin)};
  if (reads_as(text, whole, expected, got)) {
    result.undo = inverse(text, whole);
    result.patch = std::move(whole);
    result.document = std::move(got.document);
    result.diagnostics = std::move(got.diagnostics);
    return result;
  }
  return failed("the edited setplay does not read back as the edit describes (a printer "
                "limit); nothing was changed");
}

Result<Setplay> mirrored_setplay(const Setplay& setplay) {
  Setplay copy = setplay;
  if (Change failure = run(copy, Mirror{})) return *failure;
  return copy;
}

std::string new_setplay_text(std::string_view name) {
  std::string id;
  for (char c : name) id += text_rules::is_name_char(c) ? c : '_';
  if (id.empty() || text_rules::looks_numeric(id)) id = "setplay_" + id;
  const std::string text = "(setplay :name " + id +
                           " :id 0 :invertible false"
                           " :players (list kicker receiver)"
                           " :steps (seq (step :id 0 :waitTime 10 :abortTime 100"
                           " :participants (list (at kicker (pt :x 0 :y 0)) (at receiver (pt :x 15 :y 8)))"
                           " :condition (playm ko_our) :leadPlayer kicker"
                           " :transitions (list (finish"
                           " :directives (list (do :players (list kicker) :actions (list (bto :players (list receiver))))))))))";
  return print(parse(text).document);
}

}  // namespace setplay::edit
