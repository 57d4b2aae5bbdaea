// Points and regions in metres (docs/preview.md, "Regions").
#include "setplay/resolve.hpp"

#include <algorithm>
#include <type_traits>
#include <variant>

namespace setplay {

double resolve_number(const Number& number, const PlaceContext& context) {
  if (!number.is_param()) return number.value;
  const ParameterValue* value = context.parameter(number.param);
  return value ? value->number : 0;
}

Vec2 resolve_point(const Point& point, const PlaceContext& context) {
  return std::visit(
      [&](const auto& p) -> Vec2 {
        using T = std::decay_t<decltype(p)>;
        if constexpr (std::is_same_v<T, PointXY>) {
          return {resolve_number(p.x, context), resolve_number(p.y, context)};
        } else if constexpr (std::is_same_v<T, PointBall>) {
          return context.ball_position();
        } else if constexpr (std::is_same_v<T, PointOfPlayer>) {
          return context.player_position(p.player).value_or(context.ball_position());
        } else if constexpr (std::is_same_v<T, PointRelative>) {
          return resolve_point(*p.origin, context) +
                 Vec2{resolve_number(p.x, context), resolve_number(p.y, context)};
        } else if constexpr (std::is_same_v<T, PointVariable> || std::is_same_v<T, PointParam>) {
          if constexpr (std::is_same_v<T, PointVariable>) {
            if (p.value) return resolve_point(**p.value, context);
          }
          const ParameterValue* value = context.parameter(p.name);
          if (!value) return context.ball_position();
          if (value->kind == ParameterValue::Kind::region && value->region)
            return centre(resolve_region(*value->region, context), context.ball_position());
          return value->point;
        } else {  // PointArithmetic: component by component
          const Vec2 a = resolve_point(*p.lhs, context), b = resolve_point(*p.rhs, context);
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

Shape resolve_region(const Region& region, const PlaceContext& context) {
  Shape shape;
  std::visit(
      [&](const auto& r) {
        using T = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<T, Point>) {
          shape.kind = Shape::Kind::point;
          shape.point = resolve_point(r, context);
        } else if constexpr (std::is_same_v<T, RegionNamed>) {
          if (const NamedRegionGeometry* named = find_named_region(context.field(), r.name)) {
            shape.kind = named->outside ? Shape::Kind::outside : Shape::Kind::polygon;
            shape.polygon = named->polygon;
          }
        } else if constexpr (std::is_same_v<T, RegionVariable> || std::is_same_v<T, RegionParam>) {
          if constexpr (std::is_same_v<T, RegionVariable>) {
            if (r.value) {
              shape = resolve_region(**r.value, context);
              return;
            }
          }
          const ParameterValue* value = context.parameter(r.name);
          if (!value) return;
          if (value->kind == ParameterValue::Kind::region && value->region) {
            shape = resolve_region(*value->region, context);
          } else {
            shape.kind = Shape::Kind::point;
            shape.point = value->point;
          }
        } else if constexpr (std::is_same_v<T, Arc>) {
          shape.kind = Shape::Kind::arc;
          shape.point = resolve_point(r.center, context);
          shape.radius_small = resolve_number(r.radius_small, context);
          shape.radius_large = resolve_number(r.radius_large, context);
          shape.angle_begin = resolve_number(r.angle_begin, context);
          shape.angle_span = resolve_number(r.angle_span, context);
        } else if constexpr (std::is_same_v<T, Triangle>) {
          shape.kind = Shape::Kind::polygon;
          for (const Point& p : r.points) shape.polygon.push_back(resolve_point(p, context));
        } else {  // Rectangle: two opposite corners
          if (r.points.size() < 2) return;
          const Vec2 a = resolve_point(r.points[0], context), b = resolve_point(r.points[1], context);
          const double x0 = std::min(a.x, b.x), x1 = std::max(a.x, b.x);
          const double y0 = std::min(a.y, b.y), y1 = std::max(a.y, b.y);
          shape.kind = Shape::Kind::polygon;
          shape.polygon = {{x0, y0}, {x1, y0}, {x1, y1}, {x0, y1}};
        }
      },
      region.value);
  return shape;
}

}  // namespace setplay
