// Small constructors for model nodes, so that printer and JSON tests read like the text
// they expect. Header-only; included by libs/core/tests/printer_*_test.cpp and json_*_test.cpp.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "setplay/core/model.hpp"

namespace setplay::build {

inline Number num(double v) { return Number{v, {}}; }
inline Number param_num(std::string name) { return Number{0, std::move(name)}; }

inline PlayerRef role(std::string name) {
  PlayerRef p;
  p.role = std::move(name);
  return p;
}
inline PlayerRef player(Team team, std::uint32_t number) {
  PlayerRef p;
  p.team = team;
  p.number = number;
  return p;
}

inline Point xy(double x, double y) { return Point{PointXY{num(x), num(y)}, {}}; }
inline Point xy(Number x, Number y) { return Point{PointXY{std::move(x), std::move(y)}, {}}; }
inline Point ball() { return Point{PointBall{}, {}}; }
inline Point of_player(PlayerRef p) { return Point{PointOfPlayer{std::move(p)}, {}}; }
inline Point rel(double x, double y, Point origin) {
  return Point{PointRelative{num(x), num(y), Box<Point>(std::move(origin))}, {}};
}
inline Point point_var(std::string name) { return Point{PointVariable{std::move(name), {}}, {}}; }
inline Point point_var(std::string name, Point value) {
  return Point{PointVariable{std::move(name), Box<Point>(std::move(value))}, {}};
}
inline Point point_param(std::string name) { return Point{PointParam{std::move(name)}, {}}; }
inline Point arith(char op, Point lhs, Point rhs) {
  return Point{PointArithmetic{op, Box<Point>(std::move(lhs)), Box<Point>(std::move(rhs))}, {}};
}

inline Region at_point(Point p) { return Region{std::move(p), {}}; }
inline Region named(std::string name) { return Region{RegionNamed{std::move(name)}, {}}; }
inline Region region_var(std::string name) {
  return Region{RegionVariable{std::move(name), {}}, {}};
}
inline Region region_var(std::string name, Region value) {
  return Region{RegionVariable{std::move(name), Box<Region>(std::move(value))}, {}};
}
inline Region region_param(std::string name) { return Region{RegionParam{std::move(name)}, {}}; }
inline Region arc(Point center, double r1, double r2, double a1, double a2) {
  return Region{Arc{std::move(center), num(r1), num(r2), num(a1), num(a2)}, {}};
}
inline Region triangle(std::vector<Point> points) { return Region{Triangle{std::move(points)}, {}}; }
inline Region rectangle(std::vector<Point> points) {
  return Region{Rectangle{std::move(points)}, {}};
}

inline Action action(ActionKind kind, std::string name) {
  Action a;
  a.kind = kind;
  a.name = std::move(name);
  return a;
}
inline Action with_region(Action a, Region r) {
  a.region = Box<Region>(std::move(r));
  return a;
}
inline Action with_region(Action a, Point p) { return with_region(std::move(a), at_point(std::move(p))); }
inline Action with_players(Action a, std::vector<PlayerRef> players) {
  a.players = std::move(players);
  return a;
}

inline Condition cond(ConditionKind kind, std::string name) {
  Condition c;
  c.kind = kind;
  c.name = std::move(name);
  return c;
}
inline Condition playm(std::string mode) {
  Condition c = cond(ConditionKind::playm, "playm");
  c.play_mode = std::move(mode);
  return c;
}
inline Condition bowner(std::vector<PlayerRef> players) {
  Condition c = cond(ConditionKind::bowner, "bowner");
  c.players = std::move(players);
  return c;
}

inline Directive directive(bool forbid, std::vector<PlayerRef> players,
                           std::vector<Action> actions) {
  Directive d;
  d.forbid = forbid;
  d.players = std::move(players);
  d.actions = std::move(actions);
  return d;
}

inline Comment comment(std::string text) { return Comment{std::move(text), {}}; }

}  // namespace setplay::build
