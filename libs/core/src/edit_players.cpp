// The edit commands on who takes part (setplay/core/edit.hpp): a step's participants (added
// and removed; moving one is edit_geometry.cpp's), its lead player, and a role renamed in
// every reference to it.
#include <algorithm>
#include <cmath>

#include "edit_command.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::edit::detail {
namespace {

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

}  // namespace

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

}  // namespace setplay::edit::detail
