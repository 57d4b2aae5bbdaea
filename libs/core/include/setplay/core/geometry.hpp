// Plane geometry: vector arithmetic on setplay::Vec2 and resolved region shapes (what a
// Region means once its points are known). Used by the executor, the preview and render.
#pragma once

#include <cmath>
#include <vector>

#include "setplay/core/vocabulary.hpp"

namespace setplay {

inline Vec2 operator+(Vec2 a, Vec2 b) { return {a.x + b.x, a.y + b.y}; }
inline Vec2 operator-(Vec2 a, Vec2 b) { return {a.x - b.x, a.y - b.y}; }
inline Vec2 operator*(Vec2 a, double k) { return {a.x * k, a.y * k}; }
inline Vec2 operator*(double k, Vec2 a) { return {a.x * k, a.y * k}; }
inline double dot(Vec2 a, Vec2 b) { return a.x * b.x + a.y * b.y; }
inline double cross(Vec2 a, Vec2 b) { return a.x * b.y - a.y * b.x; }
inline double length(Vec2 a) { return std::sqrt(dot(a, a)); }
inline double distance(Vec2 a, Vec2 b) { return length(a - b); }
inline Vec2 normalized(Vec2 a) {
  const double l = length(a);
  return l > 1e-12 ? Vec2{a.x / l, a.y / l} : Vec2{0, 0};
}
inline Vec2 from_angle(double radians) { return {std::cos(radians), std::sin(radians)}; }
// Velocity to reach `target` from `from` within one cycle of `dt` s, at most `max_speed`.
// Their penalty area (at +x): x from min_x to the goal line, |y| up to half_width. Its
// bounds are worked out here only: the keeper's catch, helios-base's zones and canShoot's
// hint read them.
struct PenaltyArea {
  double min_x = 0, goal_line = 0, half_width = 0;
  // Up to its side and front lines; a player past the goal line is still in it.
  bool holds(Vec2 p) const { return p.x >= min_x && std::fabs(p.y) <= half_width; }
};
inline PenaltyArea their_penalty_area(const FieldProfile& profile) {
  return {profile.length / 2 - profile.penalty_area_length, profile.length / 2, profile.penalty_area_width / 2};
}

Vec2 velocity_towards(Vec2 from, Vec2 target, double max_speed, double dt);
// The point of segment [a, b] nearest p, and the distance to it.
Vec2 closest_on_segment(Vec2 p, Vec2 a, Vec2 b);
double distance_to_segment(Vec2 p, Vec2 a, Vec2 b);

// A region with its points resolved.
struct Shape {
  enum class Kind { point, polygon, arc, outside, nothing } kind = Kind::nothing;
  Vec2 point;                  // point: the point; arc: the centre
  std::vector<Vec2> polygon;   // polygon and outside (the field)
  double radius_small = 0, radius_large = 0;
  double angle_begin = 0, angle_span = 0;  // degrees, counter-clockwise from +x
};

// `point_tolerance`: how near a point region counts as "in" it.
bool contains(const Shape& shape, Vec2 p, double point_tolerance);
// Where a player sent to the region goes: its centre (a point: itself; a polygon: the
// mean of its vertices; an arc: halfway between its radii at its middle angle, a whole
// disc: its centre; outside: the nearest point just beyond the field from `from`).
Vec2 centre(const Shape& shape, Vec2 from);
// The point of the region nearest `from` (itself when inside).
Vec2 nearest_point(const Shape& shape, Vec2 from);
bool point_in_polygon(const std::vector<Vec2>& polygon, Vec2 p);

}  // namespace setplay
