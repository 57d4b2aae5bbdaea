// The JSON form of the model (docs/json.md), written: encoding mirrors the model field for
// field. Variants get an explicit tag ("point": "xy") and enums are strings, so the form
// stays readable and stable when the C++ enums change. json_decode.cpp reads it back,
// json_text.cpp reads JSON text within a depth bound.
#include "setplay/core/json.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>
#include <set>
#include <span>
#include <string>
#include <string_view>
#include <variant>

#include "setplay/core/vocabulary.hpp"
#include "structure_fields.hpp"
#include "text_rules.hpp"

namespace setplay {

using nlohmann::json;

namespace {

using text_rules::Overloaded;
using SF = structure::Field;
// The JSON key of a structural node's field (structure_fields.hpp).
std::string key(SF field) { return std::string(structure::json_key(field)); }

// ===================================================================== encoding
json encode_span(const Span& s) { return json::array({s.begin, s.end}); }

json encode(const Comment& c) { return {{"text", c.text}, {"span", encode_span(c.span)}}; }

json encode_comments(const std::vector<Comment>& list) {
  json out = json::array();
  for (const Comment& c : list) out.push_back(encode(c));
  return out;
}

json encode(const Number& n) {
  if (n.is_param()) return {{"param", n.param}};
  return n.value;
}

json encode(const PlayerRef& p) {
  if (p.is_role()) return {{"role", p.role}, {"span", encode_span(p.span)}};
  return {{"team", p.team == Team::our ? "our" : "opp"},
          {"number", p.number},
          {"span", encode_span(p.span)}};
}

json encode_players(const std::vector<PlayerRef>& list) {
  json out = json::array();
  for (const PlayerRef& p : list) out.push_back(encode(p));
  return out;
}

json encode(const Point& pt);

json encode_point_value(const Point& pt) {
  return std::visit(
      Overloaded{
          [](const PointXY& v) -> json {
            return {{"point", "xy"}, {"x", encode(v.x)}, {"y", encode(v.y)}};
          },
          [](const PointBall&) -> json { return {{"point", "ball"}}; },
          [](const PointOfPlayer& v) -> json {
            return {{"point", "player"}, {"player", encode(v.player)}};
          },
          [](const PointRelative& v) -> json {
            return {{"point", "rel"}, {"x", encode(v.x)}, {"y", encode(v.y)},
                    {"origin", encode(*v.origin)}};
          },
          [](const PointVariable& v) -> json {
            json out = {{"point", "var"}, {"name", v.name}};
            if (v.value) out["value"] = encode(**v.value);
            return out;
          },
          [](const PointParam& v) -> json { return {{"point", "param"}, {"name", v.name}}; },
          [](const PointArithmetic& v) -> json {
            return {{"point", "arith"}, {"op", std::string(1, v.op)}, {"lhs", encode(*v.lhs)},
                    {"rhs", encode(*v.rhs)}};
          },
      },
      pt.value);
}

json encode(const Point& pt) {
  json out = encode_point_value(pt);
  out["span"] = encode_span(pt.span);
  return out;
}

json encode_points(const std::vector<Point>& list) {
  json out = json::array();
  for (const Point& p : list) out.push_back(encode(p));
  return out;
}

json encode(const Region& r) {
  json out = std::visit(
      Overloaded{
          [](const Point& v) -> json { return {{"region", "point"}, {"point", encode(v)}}; },
          [](const RegionNamed& v) -> json { return {{"region", "named"}, {"name", v.name}}; },
          [](const RegionVariable& v) -> json {
            json o = {{"region", "var"}, {"name", v.name}};
            if (v.value) o["value"] = encode(**v.value);
            return o;
          },
          [](const RegionParam& v) -> json { return {{"region", "param"}, {"name", v.name}}; },
          [](const Arc& v) -> json {
            return {{"region", "arc"},
                    {"center", encode(v.center)},
                    {"radiusSmall", encode(v.radius_small)},
                    {"radiusLarge", encode(v.radius_large)},
                    {"angleBegin", encode(v.angle_begin)},
                    {"angleSpan", encode(v.angle_span)}};
          },
          [](const Triangle& v) -> json {
            return {{"region", "triang"}, {"points", encode_points(v.points)}};
          },
          [](const Rectangle& v) -> json {
            return {{"region", "rec"}, {"points", encode_points(v.points)}};
          },
      },
      r.value);
  out["span"] = encode_span(r.span);
  return out;
}

const char* object_kind_name(AttentionObject::Kind kind) {
  switch (kind) {
    case AttentionObject::Kind::ball: return "ball";
    case AttentionObject::Kind::opp_goal: return "oppGoal";
    case AttentionObject::Kind::own_goal: return "ownGoal";
    case AttentionObject::Kind::player: return "player";
  }
  return "ball";
}

json encode(const AttentionObject& o) {
  json out = {{"object", object_kind_name(o.kind)}};
  if (o.kind == AttentionObject::Kind::player) out["player"] = encode(o.player);
  out["span"] = encode_span(o.span);
  return out;
}

json encode(const Action& a) {
  json out;
  if (a.kind == ActionKind::extension) {
    out["action"] = a.name;
    out["extension"] = true;
  } else {
    out["action"] = std::string(action_shape(a.kind).name);
  }
  if (a.region) out["region"] = encode(**a.region);
  if (!a.players.empty()) out["players"] = encode_players(a.players);
  if (a.type) out["type"] = *a.type;
  if (!a.objects.empty()) {
    json objects = json::array();
    for (const AttentionObject& o : a.objects) objects.push_back(encode(o));
    out["objects"] = std::move(objects);
  }
  if (a.value) out["value"] = encode(*a.value);
  if (!a.actions.empty()) {
    json actions = json::array();
    for (const Action& sub : a.actions) actions.push_back(encode(sub));
    out["actions"] = std::move(actions);
  }
  out["span"] = encode_span(a.span);
  return out;
}

json encode(const Condition& c) {
  json out;
  if (c.kind == ConditionKind::extension) {
    out["cond"] = c.name;
    out["extension"] = true;
  } else if (c.kind == ConditionKind::compare) {
    out["cond"] = "compare";
  } else {
    out["cond"] = std::string(condition_shape(c.kind).name);
  }
  if (!c.players.empty()) out["players"] = encode_players(c.players);
  if (!c.to_players.empty()) out["to"] = encode_players(c.to_players);
  if (c.region) out["region"] = encode(**c.region);
  if (c.min) out["min"] = *c.min;
  if (c.max) out["max"] = *c.max;
  if (c.kind == ConditionKind::playm || !c.play_mode.empty()) out["playMode"] = c.play_mode;
  // A comparison's fields; other kinds carry them only if someone set them.
  if (c.kind == ConditionKind::compare || !c.subject.empty()) out["subject"] = c.subject;
  if (c.kind == ConditionKind::compare || c.op != CompareOp::eq)
    out["op"] = std::string(compare_op_text(c.op));
  if (c.kind == ConditionKind::compare || c.operand != 0) out["value"] = c.operand;
  if (c.type) out["type"] = *c.type;
  if (!c.operands.empty()) {
    json operands = json::array();
    for (const Condition& sub : c.operands) operands.push_back(encode(sub));
    out["operands"] = std::move(operands);
  }
  out["span"] = encode_span(c.span);
  return out;
}

json encode(const Directive& d) {
  json actions = json::array();
  for (const Action& a : d.actions) actions.push_back(encode(a));
  return {{"kind", d.forbid ? "dont" : "do"},
          {key(SF::directive_players), encode_players(d.players)},
          {key(SF::directive_actions), std::move(actions)},
          {"span", encode_span(d.span)}};
}

const char* transition_kind_name(TransitionKind kind) {
  switch (kind) {
    case TransitionKind::next_step: return "nextStep";
    case TransitionKind::finish: return "finish";
    case TransitionKind::abort: return "abort";
  }
  return "finish";
}

json encode(const Transition& t) {
  json out = {{"kind", transition_kind_name(t.kind)}};
  if (t.kind == TransitionKind::next_step) out[key(SF::transition_id)] = t.next_step;
  if (t.condition) out[key(SF::transition_condition)] = encode(*t.condition);
  json directives = json::array();
  for (const Directive& d : t.directives) directives.push_back(encode(d));
  out[key(SF::transition_directives)] = std::move(directives);
  out["comments"] = encode_comments(t.comments);
  out["span"] = encode_span(t.span);
  return out;
}

json encode(const Participant& p) {
  json out = {{"player", encode(p.player)}};
  if (p.at) out["at"] = encode(*p.at);
  out["span"] = encode_span(p.span);
  return out;
}

json encode(const Step& s) {
  json out = {{key(SF::step_id), s.id}, {key(SF::step_wait), s.wait_time}, {key(SF::step_abort), s.abort_time}};
  json participants = json::array();
  for (const Participant& p : s.participants) participants.push_back(encode(p));
  out[key(SF::step_participants)] = std::move(participants);
  if (s.condition) out[key(SF::step_condition)] = encode(*s.condition);
  if (s.lead_player) out[key(SF::step_lead)] = encode(*s.lead_player);
  json transitions = json::array();
  for (const Transition& t : s.transitions) transitions.push_back(encode(t));
  out[key(SF::step_transitions)] = std::move(transitions);
  out["comments"] = encode_comments(s.comments);
  out["span"] = encode_span(s.span);
  return out;
}

json encode(const Parameter& p) {
  return {{"name", p.name},
          {"type", std::string(param_type_name(p.type))},
          {"span", encode_span(p.span)}};
}

json encode(const Setplay& s) {
  json out = {{key(SF::setplay_name), s.name}};
  if (s.id) out[key(SF::setplay_id)] = *s.id;
  out[key(SF::setplay_invertible)] = s.invertible;
  if (!s.version.empty()) out[key(SF::setplay_version)] = s.version;
  if (s.comment) out[key(SF::setplay_comment)] = *s.comment;
  json parameters = json::array();
  for (const Parameter& p : s.parameters) parameters.push_back(encode(p));
  out[key(SF::setplay_parameters)] = std::move(parameters);
  out[key(SF::setplay_players)] = encode_players(s.players);
  if (s.abort_condition) out[key(SF::setplay_abort)] = encode(*s.abort_condition);
  json steps = json::array();
  for (const Step& st : s.steps) steps.push_back(encode(st));
  out[key(SF::setplay_steps)] = std::move(steps);
  out["comments"] = encode_comments(s.comments);
  out["trailingComments"] = encode_comments(s.trailing_comments);
  out["span"] = encode_span(s.span);
  return out;
}

json encode(const Document& d) {
  json setplays = json::array();
  for (const Setplay& s : d.setplays) setplays.push_back(encode(s));
  return {{"setplays", std::move(setplays)},
          {"trailingComments", encode_comments(d.trailing_comments)}};
}


}  // namespace

// ===================================================================== public API
json to_json(const Document& document) { return encode(document); }
json to_json(const Setplay& setplay) { return encode(setplay); }
json to_json(const Step& step) { return encode(step); }
json to_json(const Transition& transition) { return encode(transition); }
json to_json(const Directive& directive) { return encode(directive); }
json to_json(const Participant& participant) { return encode(participant); }
json to_json(const Action& action) { return encode(action); }
json to_json(const Condition& condition) { return encode(condition); }
json to_json(const Region& region) { return encode(region); }
json to_json(const Point& point) { return encode(point); }
json to_json(const PlayerRef& player) { return encode(player); }

json to_json(const Diagnostic& diagnostic, const SourceMap& source) {
  const LineColumn begin = source.locate(diagnostic.span.begin);
  const LineColumn end = source.locate(diagnostic.span.end);
  json out = {{"severity", diagnostic.severity == Severity::error ? "error" : "warning"},
              {"code", diagnostic.code},
              {"message", diagnostic.message}};
  if (!diagnostic.hint.empty()) out["hint"] = diagnostic.hint;
  out["span"] = encode_span(diagnostic.span);
  out["line"] = begin.line;
  out["column"] = begin.column;
  out["endLine"] = end.line;
  out["endColumn"] = end.column;
  return out;
}

}  // namespace setplay
