#include "setplay/core/geometry.hpp"

#include <cmath>

#include <algorithm>

namespace setplay {
namespace {
constexpr double kPi = 3.14159265358979323846;

double normalize_degrees(double degrees) {
  double d = std::fmod(degrees, 360.0);
  if (d < 0) d += 360.0;
  return d;
}

Vec2 nearest_on_polygon_boundary(const std::vector<Vec2>& polygon, Vec2 p) {
  Vec2 best = polygon.empty() ? p : polygon[0];
  double best_distance = 1e300;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2 q = closest_on_segment(p, polygon[i], polygon[(i + 1) % polygon.size()]);
    const double d = distance(p, q);
    if (d < best_distance) {
      best_distance = d;
      best = q;
    }
  }
  return best;
}

bool arc_contains(const Shape& s, Vec2 p) {
  const Vec2 d = p - s.point;
  const double r = length(d);
  const double lo = std::min(s.radius_small, s.radius_large);
  const double hi = std::max(s.radius_small, s.radius_large);
  if (r < lo - 1e-9 || r > hi + 1e-9) return false;
  if (std::fabs(s.angle_span) >= 360.0 || r < 1e-9) return true;
  const double angle = std::atan2(d.y, d.x) * 180.0 / kPi;
  // A negative span sweeps clockwise from angle_begin.
  const double begin = s.angle_span >= 0 ? s.angle_begin : s.angle_begin + s.angle_span;
  return normalize_degrees(angle - begin) <= std::fabs(s.angle_span) + 1e-9;
}

Vec2 arc_point(const Shape& s, double radius, double degrees) {
  return s.point + from_angle(degrees * kPi / 180.0) * radius;
}

}  // namespace

Vec2 velocity_towards(Vec2 from, Vec2 target, double max_speed, double dt) {
  const Vec2 d = target - from;
  const double l = length(d);
  if (l < 1e-9) return {0, 0};
  const double speed = std::min(max_speed, l / dt);
  return d * (speed / l);
}

Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b) {
  const Vec2 ab = b - a;
  const double l2 = dot(ab, ab);
  if (l2 < 1e-18) return a;
  const double t = std::clamp(dot(p - a, ab) / l2, 0.0, 1.0);
  return a + ab * t;
}

double distance_to_segment(Vec2 p, Vec2 a, Vec2 b) { return distance(p, closest_on_segment(p, a, b)); }

bool point_in_polygon(const std::vector<Vec2>& polygon, Vec2 p) {
  // Crossing number, with points on an edge counted inside.
  bool inside = false;
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0, j = n - 1; i < n; j = i++) {
    const Vec2 a = polygon[i], b = polygon[j];
    if (distance_to_segment(p, a, b) < 1e-9) return true;
    if ((a.y > p.y) != (b.y > p.y)) {
      const double x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
      if (p.x < x) inside = !inside;
    }
  }
  return inside;
}

bool contains(const Shape& shape, Vec2 p, double point_tolerance) {
  switch (shape.kind) {
    case Shape::Kind::point: return distance(shape.point, p) <= point_tolerance;
    case Shape::Kind::polygon: return point_in_polygon(shape.polygon, p);
    case Shape::Kind::arc: return arc_contains(shape, p);
    case Shape::Kind::outside: return !point_in_polygon(shape.polygon, p);
    case Shape::Kind::nothing: return false;
  }
  return false;
}

Vec2 centre(const Shape& shape, Vec2 from) {
  switch (shape.kind) {
    case Shape::Kind::point: return shape.point;
    case Shape::Kind::polygon: {
      Vec2 sum{0, 0};
      for (Vec2 v : shape.polygon) sum = sum + v;
      return shape.polygon.empty() ? from : sum * (1.0 / static_cast<double>(shape.polygon.size()));
    }
    case Shape::Kind::arc: {
      // A whole disc's centre is its centre, not a point halfway out at some angle.
      if (std::fabs(shape.angle_span) >= 360.0 && std::min(shape.radius_small, shape.radius_large) <= 0)
        return shape.point;
      const double r = (shape.radius_small + shape.radius_large) / 2;
      return arc_point(shape, r, shape.angle_begin + shape.angle_span / 2);
    }
    case Shape::Kind::outside: {
      if (!point_in_polygon(shape.polygon, from)) return from;
      const Vec2 edge = nearest_on_polygon_boundary(shape.polygon, from);
      return edge + normalized(edge - from) * 1.0;
    }
    case Shape::Kind::nothing: return from;
  }
  return from;
}

Vec2 nearest_point(const Shape& shape, Vec2 from) {
  if (contains(shape, from, 1e-9)) return from;
  switch (shape.kind) {
    case Shape::Kind::point: return shape.point;
    case Shape::Kind::polygon: return nearest_on_polygon_boundary(shape.polygon, from);
    case Shape::Kind::arc: {
      // Sample the arc's outline; exact enough for steering a player.
      Vec2 best = centre(shape, from);
      double best_distance = distance(best, from);
      for (int i = 0; i <= 36; ++i) {
        const double a = shape.angle_begin + shape.angle_span * i / 36.0;
        for (double r : {shape.radius_small, shape.radius_large}) {
          const Vec2 q = arc_point(shape, r, a);
          if (distance(q, from) < best_distance) {
            best_distance = distance(q, from);
            best = q;
          }
        }
      }
      return best;
    }
    case Shape::Kind::outside: return centre(shape, from);
    case Shape::Kind::nothing: return from;
  }
  return from;
}

}  // namespace setplay
