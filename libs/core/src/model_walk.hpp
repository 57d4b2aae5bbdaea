// Private to libs/core/: visits every player reference below a node, wherever the grammar
// allows one (lists, points of players, regions built from such points, sub-actions
// and sub-conditions). One walk, so that the printer's prefix-role rule and the
// validator's step-0 rule see the same references.
#pragma once

#include <variant>

#include "setplay/core/model.hpp"
#include "text_rules.hpp"

namespace setplay::walk {

// Every point node of a region or point, the nested ones included (a ptRel's origin, a
// variable's value, arithmetic operands, arc centres, polygon corners).
template <class Visit>
void points(const Point& point, Visit&& visit) {
  visit(point);
  std::visit(text_rules::Overloaded{
                 [&](const PointRelative& v) { points(*v.origin, visit); },
                 [&](const PointVariable& v) {
                   if (v.value) points(**v.value, visit);
                 },
                 [&](const PointArithmetic& v) {
                   points(*v.lhs, visit);
                   points(*v.rhs, visit);
                 },
                 [](const auto&) {},
             },
             point.value);
}

template <class Visit>
void points(const Region& region, Visit&& visit) {
  std::visit(text_rules::Overloaded{
                 [&](const Point& v) { points(v, visit); },
                 [&](const RegionVariable& v) {
                   if (v.value) points(**v.value, visit);
                 },
                 [&](const Arc& v) { points(v.center, visit); },
                 [&](const Triangle& v) {
                   for (const Point& p : v.points) points(p, visit);
                 },
                 [&](const Rectangle& v) {
                   for (const Point& p : v.points) points(p, visit);
                 },
                 [](const auto&) {},
             },
             region.value);
}

template <class Visit>
void players(const Region& region, Visit&& visit) {
  points(region, [&](const Point& p) {
    if (const auto* of = std::get_if<PointOfPlayer>(&p.value)) visit(of->player);
  });
}

template <class Visit>
void players(const Action& action, Visit&& visit) {
  if (action.region) players(**action.region, visit);
  for (const PlayerRef& p : action.players) visit(p);
  for (const AttentionObject& o : action.objects)
    if (o.kind == AttentionObject::Kind::player) visit(o.player);
  for (const Action& sub : action.actions) players(sub, visit);
}

template <class Visit>
void players(const Condition& condition, Visit&& visit) {
  for (const PlayerRef& p : condition.players) visit(p);
  for (const PlayerRef& p : condition.to_players) visit(p);
  if (condition.region) players(**condition.region, visit);
  for (const Condition& sub : condition.operands) players(sub, visit);
}

template <class Visit>
void players(const Setplay& setplay, Visit&& visit) {
  for (const PlayerRef& p : setplay.players) visit(p);
  if (setplay.abort_condition) players(*setplay.abort_condition, visit);
  for (const Step& step : setplay.steps) {
    for (const Participant& p : step.participants) {
      visit(p.player);
      if (p.at) players(*p.at, visit);
    }
    if (step.condition) players(*step.condition, visit);
    if (step.lead_player) visit(*step.lead_player);
    for (const Transition& t : step.transitions) {
      if (t.condition) players(*t.condition, visit);
      for (const Directive& d : t.directives) {
        for (const PlayerRef& p : d.players) visit(p);
        for (const Action& a : d.actions) players(a, visit);
      }
    }
  }
}

// Every region written in a setplay: participants' places, conditions' and actions'
// regions (nested ones are the visitor's to descend into).
template <class Visit>
void regions(const Condition& condition, Visit&& visit) {
  if (condition.region) visit(**condition.region);
  for (const Condition& sub : condition.operands) regions(sub, visit);
}

template <class Visit>
void regions(const Action& action, Visit&& visit) {
  if (action.region) visit(**action.region);
  for (const Action& sub : action.actions) regions(sub, visit);
}

template <class Visit>
void regions(const Setplay& setplay, Visit&& visit) {
  if (setplay.abort_condition) regions(*setplay.abort_condition, visit);
  for (const Step& step : setplay.steps) {
    for (const Participant& p : step.participants)
      if (p.at) visit(*p.at);
    if (step.condition) regions(*step.condition, visit);
    for (const Transition& t : step.transitions) {
      if (t.condition) regions(*t.condition, visit);
      for (const Directive& d : t.directives)
        for (const Action& a : d.actions) regions(a, visit);
    }
  }
}

// The literal (x, y) points of a region, wherever they are nested.
template <class Visit>
void literal_points(const Region& region, Visit&& visit) {
  points(region, [&](const Point& p) {
    const auto* xy = std::get_if<PointXY>(&p.value);
    if (xy != nullptr && !xy->x.is_param() && !xy->y.is_param()) visit(xy->x.value, xy->y.value);
  });
}

}  // namespace setplay::walk
