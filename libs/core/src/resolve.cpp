// Points and regions in metres (docs/preview.md, "Regions"). One resolver serves both
// modes: the lenient one (the executor, the preview) puts a default where something is
// unknown, the strict one (render, the editor's field) says "unknown" there instead.
#include "setplay/core/resolve.hpp"

#include <algorithm>
#include <map>
#include <string>
#include <type_traits>
#include <variant>

namespace setplay {
namespace {

class Resolver {
 public:
  Resolver(const PlaceContext& context, bool strict) : context_(context), strict_(strict) {}

  std::optional<double> number(const Number& number) const {
    if (!number.is_param()) return number.value;
    const ParameterValue* value = context_.parameter(number.param);
    if (strict_ && (!value || value->kind != ParameterValue::Kind::number)) return std::nullopt;
    return value ? value->number : 0;
  }

  std::optional<Vec2> ball() const {
    if (strict_ && !context_.knows_ball()) return std::nullopt;
    return context_.ball_position();
  }

  std::optional<Vec2> point(const Point& point) const {
    return std::visit([&](const auto& p) { return point_of(p); }, point.value);
  }

  std::optional<Shape> region(const Region& region) const {
    return std::visit([&](const auto& r) { return region_of(r); }, region.value);
  }

 private:
  std::optional<Vec2> xy(const Number& x, const Number& y) const {
    const auto a = number(x), b = number(y);
    if (!a || !b) return std::nullopt;
    return Vec2{*a, *b};
  }

  std::optional<Vec2> point_of(const PointXY& p) const { return xy(p.x, p.y); }
  std::optional<Vec2> point_of(const PointBall&) const { return ball(); }
  std::optional<Vec2> point_of(const PointOfPlayer& p) const {
    if (auto at = context_.player_position(p.player)) return at;
    if (strict_) return std::nullopt;
    return context_.ball_position();  // a player who is not there stands at the ball
  }
  std::optional<Vec2> point_of(const PointRelative& p) const {
    const auto origin = point(*p.origin);
    const auto offset = xy(p.x, p.y);
    if (!origin || !offset) return std::nullopt;
    return *origin + *offset;
  }
  std::optional<Vec2> point_of(const PointVariable& p) const {
    if (p.value) return point(**p.value);
    return parameter_point(p.name);
  }
  std::optional<Vec2> point_of(const PointParam& p) const { return parameter_point(p.name); }
  std::optional<Vec2> point_of(const PointArithmetic& p) const {  // component by component
    const auto a = point(*p.lhs), b = point(*p.rhs);
    if (!a || !b) return std::nullopt;
    switch (p.op) {
      case '-': return *a - *b;
      case '*': return Vec2{a->x * b->x, a->y * b->y};
      case '/':
        // A zero component leaves the other side's as it is; strictly, it is unknown.
        if (strict_ && (b->x == 0 || b->y == 0)) return std::nullopt;
        return Vec2{b->x != 0 ? a->x / b->x : a->x, b->y != 0 ? a->y / b->y : a->y};
      default: return *a + *b;
    }
  }

  std::optional<Vec2> parameter_point(std::string_view name) const {
    const ParameterValue* value = context_.parameter(name);
    if (!value) return strict_ ? std::nullopt : std::optional<Vec2>(context_.ball_position());
    if (value->kind == ParameterValue::Kind::region && value->region) {
      const auto shape = region(*value->region);
      if (!shape) return std::nullopt;
      if (strict_) return shape_centre(*shape);
      return centre(*shape, context_.ball_position());
    }
    if (strict_ && value->kind != ParameterValue::Kind::point) return std::nullopt;
    return value->point;
  }

  std::optional<Shape> region_of(const Point& p) const {
    const auto at = point(p);
    if (!at) return std::nullopt;
    Shape shape;
    shape.kind = Shape::Kind::point;
    shape.point = *at;
    return shape;
  }
  std::optional<Shape> region_of(const RegionNamed& r) const {
    Shape shape;
    if (const NamedRegionGeometry* named = find_named_region(context_.field(), r.name)) {  // aliases too
      shape.kind = named->outside ? Shape::Kind::outside : Shape::Kind::polygon;
      shape.polygon = named->polygon;
    } else if (strict_) {
      return std::nullopt;
    }
    return shape;
  }
  std::optional<Shape> region_of(const RegionVariable& r) const {
    if (r.value) return region(**r.value);
    return parameter_region(r.name);
  }
  std::optional<Shape> region_of(const RegionParam& r) const { return parameter_region(r.name); }
  std::optional<Shape> region_of(const Arc& r) const {
    const auto at = point(r.center);
    const auto small = number(r.radius_small), large = number(r.radius_large);
    const auto begin = number(r.angle_begin), span = number(r.angle_span);
    if (!at || !small || !large || !begin || !span) return std::nullopt;
    Shape shape;
    shape.kind = Shape::Kind::arc;
    shape.point = *at;
    shape.radius_small = *small;
    shape.radius_large = *large;
    shape.angle_begin = *begin;
    shape.angle_span = *span;
    return shape;
  }
  std::optional<Shape> region_of(const Triangle& r) const {
    Shape shape;
    shape.kind = Shape::Kind::polygon;
    for (const Point& p : r.points) {
      const auto corner = point(p);
      if (!corner) return std::nullopt;
      shape.polygon.push_back(*corner);
    }
    return shape;
  }
  std::optional<Shape> region_of(const Rectangle& r) const {  // two opposite corners
    if (r.points.size() < 2) return strict_ ? std::nullopt : std::optional<Shape>(Shape{});
    const auto a = point(r.points[0]), b = point(r.points[1]);
    if (!a || !b) return std::nullopt;
    // Counter-clockwise from the lowest corner, whatever order the corners were written in.
    const double x0 = std::min(a->x, b->x), x1 = std::max(a->x, b->x);
    const double y0 = std::min(a->y, b->y), y1 = std::max(a->y, b->y);
    Shape shape;
    shape.kind = Shape::Kind::polygon;
    shape.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
    return shape;
  }

  std::optional<Shape> parameter_region(std::string_view name) const {
    const ParameterValue* value = context_.parameter(name);
    if (!value) return strict_ ? std::nullopt : std::optional<Shape>(Shape{});
    if (value->kind == ParameterValue::Kind::region && value->region) return region(*value->region);
    if (strict_ && value->kind != ParameterValue::Kind::point) return std::nullopt;
    Shape shape;
    shape.kind = Shape::Kind::point;
    shape.point = value->point;
    return shape;
  }

  const PlaceContext& context_;
  bool strict_;
};

std::string place_key(const PlayerRef& player) {
  if (player.is_role()) return "r:" + player.role;
  return (player.team == Team::our ? "o:" : "t:") + std::to_string(player.number);
}

// The places known so far while an editor's steps are laid out.
class StepPlaces final : public PlaceContext {
 public:
  StepPlaces(const FieldProfile& field, std::optional<Vec2> ball) : field_(field), ball_(ball) {}
  const FieldProfile& field() const override { return field_; }
  Vec2 ball_position() const override { return ball_.value_or(Vec2{}); }
  bool knows_ball() const override { return ball_.has_value(); }
  std::optional<Vec2> player_position(const PlayerRef& player) const override {
    const auto found = places_.find(place_key(player));
    if (found == places_.end()) return std::nullopt;
    return found->second;
  }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }
  void place(const PlayerRef& player, Vec2 at) { places_[place_key(player)] = at; }

 private:
  const FieldProfile& field_;
  std::optional<Vec2> ball_;
  std::map<std::string, Vec2> places_;
};

void add_region(const Region& region, std::string path, const PlaceContext& context, StepGeometry& out) {
  out.regions.push_back({region.span.begin, std::move(path), resolve_region_strict(region, context),
                         resolve_region_points(region, context)});
}

// The JSON form's field names (docs/json.md), so that a client finds the region's node.
void add_regions(const Condition& condition, const std::string& path, const PlaceContext& context,
                 StepGeometry& out) {
  if (condition.region) add_region(**condition.region, path + "/region", context, out);
  for (std::size_t i = 0; i < condition.operands.size(); ++i)
    add_regions(condition.operands[i], path + "/operands/" + std::to_string(i), context, out);
}

void add_regions(const Action& action, const std::string& path, const PlaceContext& context, StepGeometry& out) {
  if (action.region) add_region(**action.region, path + "/region", context, out);
  for (std::size_t i = 0; i < action.actions.size(); ++i)
    add_regions(action.actions[i], path + "/actions/" + std::to_string(i), context, out);
}

}  // namespace

double resolve_number(const Number& number, const PlaceContext& context) {
  return *Resolver(context, false).number(number);
}

Vec2 resolve_point(const Point& point, const PlaceContext& context) {
  return *Resolver(context, false).point(point);
}

Shape resolve_region(const Region& region, const PlaceContext& context) {
  return *Resolver(context, false).region(region);
}

std::optional<double> resolve_number_strict(const Number& number, const PlaceContext& context) {
  return Resolver(context, true).number(number);
}

std::optional<Vec2> resolve_point_strict(const Point& point, const PlaceContext& context) {
  return Resolver(context, true).point(point);
}

std::optional<Shape> resolve_region_strict(const Region& region, const PlaceContext& context) {
  return Resolver(context, true).region(region);
}

std::optional<Vec2> shape_centre(const Shape& shape) {
  if (shape.kind == Shape::Kind::outside || shape.kind == Shape::Kind::nothing) return std::nullopt;
  if (shape.kind == Shape::Kind::polygon && shape.polygon.empty()) return std::nullopt;
  return centre(shape, Vec2{});
}

std::vector<std::optional<Vec2>> resolve_region_points(const Region& region, const PlaceContext& context) {
  const Resolver strict(context, true);
  std::vector<std::optional<Vec2>> points;
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, Triangle> || std::is_same_v<T, Rectangle>) {
          for (const Point& p : r.points) points.push_back(strict.point(p));
        } else if constexpr (std::is_same_v<T, Arc>) {
          points.push_back(strict.point(r.center));
        } else if constexpr (std::is_same_v<T, RegionVariable>) {
          if (r.value) points = resolve_region_points(**r.value, context);
        }
      },
      region.value);
  return points;
}

std::vector<StepGeometry> editor_step_geometry(const Setplay& setplay, const FieldProfile& field,
                                               std::optional<Vec2> ball) {
  std::vector<StepGeometry> steps;
  steps.reserve(setplay.steps.size());
  StepPlaces places(field, ball);
  for (const Step& step : setplay.steps) {
    // In the participants' order, each seeing the places given before it.
    for (const Participant& participant : step.participants) {
      if (!participant.at) continue;
      const auto shape = resolve_region_strict(*participant.at, places);
      if (const auto at = shape ? shape_centre(*shape) : std::nullopt) places.place(participant.player, *at);
    }
    StepGeometry out;
    for (const Participant& participant : step.participants)
      out.participants.push_back(places.player_position(participant.player));
    for (std::size_t p = 0; p < step.participants.size(); ++p)
      if (step.participants[p].at)
        add_region(*step.participants[p].at, "participants/" + std::to_string(p) + "/at", places, out);
    if (step.condition) add_regions(*step.condition, "condition", places, out);
    for (std::size_t t = 0; t < step.transitions.size(); ++t) {
      const Transition& transition = step.transitions[t];
      const std::string at = "transitions/" + std::to_string(t);
      if (transition.condition) add_regions(*transition.condition, at + "/condition", places, out);
      for (std::size_t d = 0; d < transition.directives.size(); ++d)
        for (std::size_t a = 0; a < transition.directives[d].actions.size(); ++a)
          add_regions(transition.directives[d].actions[a],
                      at + "/directives/" + std::to_string(d) + "/actions/" + std::to_string(a), places, out);
    }
    steps.push_back(std::move(out));
  }
  return steps;
}

}  // namespace setplay
