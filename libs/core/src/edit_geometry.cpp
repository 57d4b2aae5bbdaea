// The edit commands that move things on the field (setplay/core/edit.hpp): a participant's
// position (placed, shifted, nudged), a region's drag handles, and the mirror left <->
// right. What they write is tidied, so that the text reads as a person would type it.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "edit_command.hpp"

namespace setplay::edit::detail {
namespace {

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

}  // namespace

Point xy_point(double x, double y) {
  Point p;
  p.value = PointXY{literal(x), literal(y)};
  return p;
}

namespace {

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

Change locate_participant(Setplay& s, const ParticipantAddress& at, Participant*& out) {
  TRY_ASSIGN(step, find_step(s, at.step));
  TRY_ASSIGN(participant, find_participant(*step, at.participant));
  out = participant;
  return std::nullopt;
}

}  // namespace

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

// --------------------------------------------------------------------- mirror
namespace {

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

}  // namespace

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

}  // namespace setplay::edit::detail
