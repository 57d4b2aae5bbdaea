// The trace records' one encoder and one decoder (docs/preview.md, "The trace").
#include <algorithm>
#include <array>

#include <nlohmann/json.hpp>

#include "json_line.hpp"
#include "setplay/preview/preview.hpp"

namespace setplay::preview {

namespace {
using EK = TraceEventKind;
constexpr auto kTraceEventNames = enum_names<TraceEventKind>({
    {EK::message, "message"},
    {EK::message_lost, "message_lost"},
    {EK::message_heard, "message_heard"},
    {EK::message_resent, "message_resent"},
    {EK::belief, "belief"},
    {EK::step_entered, "step_entered"},
    {EK::transition_fired, "transition_fired"},
    {EK::abort, "abort"},
    {EK::unsupported_condition, "unsupported_condition"},
    {EK::unsupported_action, "unsupported_action"},
    {EK::no_receiver, "no_receiver"},
    {EK::nothing_to_mark, "nothing_to_mark"},
    {EK::htype, "htype"},
    {EK::pass, "pass"},
    {EK::shot, "shot"},
    {EK::clear, "clear"},
    {EK::kick, "kick"},
    {EK::shot_ended, "shot_ended"},
    {EK::ball_lost, "ball_lost"},
    {EK::possession, "possession"},
    {EK::tackle, "tackle"},
    {EK::goal, "goal"},
    {EK::ball_out, "ball_out"},
    {EK::play_mode, "play_mode"},
    {EK::offside, "offside"},
    {EK::role_changed, "role_changed"},
    {EK::set_piece_role, "set_piece_role"},
    {EK::started, "started"},
    {EK::finished, "finished"},
    {EK::aborted, "aborted"},
    {EK::not_started, "not_started"},
});
static_assert(kTraceEventNames.in_order() && kTraceEventNames.size() == static_cast<std::size_t>(EK::not_started) + 1);
constexpr auto kTraceEventList = kTraceEventNames.names();
}  // namespace

std::string_view trace_event_name(TraceEventKind kind) { return kTraceEventNames.name(kind); }
std::optional<TraceEventKind> parse_trace_event(std::string_view name) { return kTraceEventNames.parse(name); }
std::span<const std::string_view> trace_event_names() { return kTraceEventList; }
namespace {

using nlohmann::json;


void write_optional(JsonLine& line, std::optional<std::uint32_t> value) {
  if (value) line.value(*value);
  else line.null();
}

void write_belief(JsonLine& line, const TraceBelief& belief) {
  line.begin_object().key("step");
  write_optional(line, belief.step);
  line.key("awaited");
  write_optional(line, belief.awaited);
  line.field("lead", belief.lead).field("role", belief.role).field("phase", belief.phase).end_object();
}

void write_report(JsonLine& line, const exec::ConditionReport& report) {
  line.begin_object().field("cond", report.name).field("value", report.value);
  if (!report.operands.empty()) {
    line.key("operands").begin_array();
    for (const exec::ConditionReport& operand : report.operands) write_report(line, operand);
    line.end_array();
  }
  line.end_object();
}

void encode(JsonLine& line, const TraceHeader& h) {
  line.begin_object().field("type", "header").field("profile", h.profile).field("setplay", h.setplay);
  if (h.setplay_id) line.field("setplayId", *h.setplay_id);
  line.key("roles").begin_object();
  for (const auto& [role, number] : h.roles) line.field(role, number);
  line.end_object();
  line.key("field").begin_object().field("length", h.length).field("width", h.width)
      .field("goalWidth", h.goal_width).end_object();
  line.field("cycleSeconds", h.cycle_seconds).field("playerRadius", h.player_radius)
      .field("ballRadius", h.ball_radius).field("seed", static_cast<std::int64_t>(h.seed))
      .field("assignment", h.assignment).field("semantics", h.semantics).field("playMode", h.play_mode)
      .field("timeLimit", h.time_limit);
  if (h.engine != "preview") line.field("engine", h.engine);
  if (h.trial) line.field("trial", static_cast<std::int64_t>(*h.trial));
  line.end_object();
}

void encode(JsonLine& line, const TraceFrame& f) {
  line.begin_object().field("type", "frame").field("cycle", f.cycle);
  line.key("ball").begin_object().field("x", f.ball.x).field("y", f.ball.y)
      .field("vx", f.ball_velocity.x).field("vy", f.ball_velocity.y).end_object();
  line.key("players").begin_array();
  for (const TracePlayer& p : f.players) {
    line.begin_object().field("team", p.team == Team::our ? "our" : "opp").field("number", p.number);
    if (!p.role.empty()) line.field("role", p.role);
    line.field("x", p.position.x).field("y", p.position.y).field("heading", p.heading_deg, 1);
    if (p.belief) {
      line.key("belief");
      write_belief(line, *p.belief);
    }
    if (!p.team_role.empty()) line.field("teamRole", p.team_role);
    if (!p.positioning.empty()) line.field("positioning", p.positioning);
    if (p.target) line.key("target").begin_object().field("x", p.target->x).field("y", p.target->y).end_object();
    if (!p.behaviour.empty()) line.field("behaviour", p.behaviour);
    line.end_object();
  }
  line.end_array();
  line.key("step");
  write_optional(line, f.step);
  line.field("lead", f.lead).field("playMode", f.play_mode);
  if (!f.conditions.empty()) {
    line.key("conditions").begin_object();
    for (const TraceTruth& truth : f.conditions) line.field(truth.path, truth.value);
    line.end_object();
  }
  line.end_object();
}

void encode(JsonLine& line, const TraceEvent& e) {
  line.begin_object().field("type", "event").field("cycle", e.cycle).field("event", trace_event_name(e.event));
  auto text = [&](const char* key, const std::optional<std::string>& v) {
    if (v) line.field(key, *v);
  };
  auto number = [&](const char* key, const std::optional<std::uint32_t>& v) {
    if (v) line.field(key, *v);
  };
  text("text", e.text);
  number("sender", e.sender);
  number("step", e.step);
  number("lead", e.lead);
  text("kind", e.kind);
  number("nextStep", e.next_step);
  if (e.event == TraceEventKind::transition_fired) {
    line.key("condition");
    if (e.condition) write_report(line, *e.condition);
    else line.null();
  }
  if (e.condition_name) line.field("condition", *e.condition_name).field("value", false);
  number("player", e.player);
  number("to", e.to);
  text("target", e.target);
  if (e.speed) line.field("speed", *e.speed, 2);
  if (e.x) line.field("x", *e.x);
  if (e.y) line.field("y", *e.y);
  text("playMode", e.play_mode);
  text("team", e.team);
  if (e.our_goals) line.field("our_goals", *e.our_goals);
  if (e.opp_goals) line.field("opp_goals", *e.opp_goals);
  number("from", e.from);
  text("reason", e.reason);
  text("action", e.action);
  if (e.value) line.field("value", *e.value);
  text("ignored", e.ignored);
  if (e.belief) {
    line.key("belief");
    write_belief(line, *e.belief);
  }
  line.end_object();
}

void encode(JsonLine& line, const PreviewSummary& s) {
  line.begin_object().field("type", "summary").field("outcome", outcome_name(s.outcome))
      .field("reason", s.reason).field("cycles", s.cycles);
  line.key("steps_visited").begin_array();
  for (std::uint32_t id : s.steps_visited) line.value(id);
  line.end_array();
  if (s.outcome != Outcome::error) {
    line.key("roles").begin_object();
    for (const auto& [role, number] : s.roles) line.field(role, number);
    line.end_object();
    line.key("messages").begin_array();
    for (const std::string& text : s.messages) line.value(text);
    line.end_array();
  }
  line.end_object();
}

// ---- condition paths: abortCond | step<N> | step<N>.t<K>, then .<K> per operand.
void append_truths(const exec::ConditionReport& report, std::string& path, std::vector<TraceTruth>& out) {
  out.push_back({path, report.value});
  const std::size_t length = path.size();
  for (std::size_t k = 0; k < report.operands.size(); ++k) {
    path += '.';
    path += std::to_string(k);
    append_truths(report.operands[k], path, out);
    path.resize(length);
  }
}

bool digits(std::string_view text, std::size_t& at) {
  const std::size_t start = at;
  while (at < text.size() && text[at] >= '0' && text[at] <= '9') ++at;
  return at > start && at - start <= 9;
}

bool valid_condition_path(std::string_view path) {
  std::size_t at = 0;
  if (path.starts_with("abortCond")) {
    at = 9;
  } else if (path.starts_with("step")) {
    at = 4;
    if (!digits(path, at)) return false;
    if (path.substr(at).starts_with(".t")) {
      at += 2;
      if (!digits(path, at)) return false;
    }
  } else {
    return false;
  }
  while (at < path.size()) {
    if (path[at++] != '.' || !digits(path, at)) return false;
  }
  return true;
}

// ---- decoding: every field checked, the first problem named (a later one keeps it).
struct Reader {
  std::optional<Failure>& failure;
  bool fail(const std::string& field, const std::string& expected) {
    if (!failure) failure = Failure{field + ": expected " + expected, {}};
    return false;
  }
  bool string(const json& j, const char* key, std::string& out, bool required = true) {
    auto it = j.find(key);
    if (it == j.end()) return !required || fail(key, "a string");
    if (!it->is_string()) return fail(key, "a string");
    out = it->get<std::string>();
    return true;
  }
  bool string(const json& j, const char* key, std::optional<std::string>& out) {
    auto it = j.find(key);
    if (it == j.end()) return true;
    if (!it->is_string()) return fail(key, "a string");
    out = it->get<std::string>();
    return true;
  }
  bool number(const json& j, const char* key, double& out, bool required = true) {
    auto it = j.find(key);
    if (it == j.end()) return !required || fail(key, "a number");
    if (!it->is_number()) return fail(key, "a number");
    out = it->get<double>();
    return true;
  }
  bool number(const json& j, const char* key, std::optional<double>& out) {
    if (!j.contains(key)) return true;
    double v = 0;
    if (!number(j, key, v)) return false;
    out = v;
    return true;
  }
  bool unsigned_(const json& j, const char* key, std::uint32_t& out, bool required = true) {
    auto it = j.find(key);
    if (it == j.end()) return !required || fail(key, "a whole number");
    if (!it->is_number_unsigned() && !(it->is_number_integer() && it->get<std::int64_t>() >= 0))
      return fail(key, "a whole number");
    const auto v = it->get<std::uint64_t>();
    if (v > 0xffffffffull) return fail(key, "a whole number below 2^32");
    out = static_cast<std::uint32_t>(v);
    return true;
  }
  bool unsigned_(const json& j, const char* key, std::optional<std::uint32_t>& out, bool null_ok = false) {
    auto it = j.find(key);
    if (it == j.end() || (null_ok && it->is_null())) return true;
    std::uint32_t v = 0;
    if (!unsigned_(j, key, v)) return false;
    out = v;
    return true;
  }
  bool integer(const json& j, const char* key, std::optional<int>& out) {
    auto it = j.find(key);
    if (it == j.end()) return true;
    if (!it->is_number_integer()) return fail(key, "an integer");
    out = it->get<int>();
    return true;
  }
  bool roles(const json& j, const char* key, std::vector<std::pair<std::string, std::uint32_t>>& out, bool required) {
    auto it = j.find(key);
    if (it == j.end()) return !required || fail(key, "an object of role: number");
    if (!it->is_object()) return fail(key, "an object of role: number");
    for (auto role = it->begin(); role != it->end(); ++role) {
      if (!role->is_number_unsigned()) return fail(std::string(key) + "." + role.key(), "a player number");
      out.emplace_back(role.key(), role->get<std::uint32_t>());
    }
    return true;
  }
  bool belief(const json& j, const std::string& where, TraceBelief& out) {
    if (!j.is_object()) return fail(where, "an object");
    return unsigned_(j, "step", out.step, true) && unsigned_(j, "awaited", out.awaited, true) &&
           unsigned_(j, "lead", out.lead) && string(j, "role", out.role) && string(j, "phase", out.phase);
  }
  bool report(const json& j, exec::ConditionReport& out) {
    if (!j.is_object()) return fail("condition", "a condition report");
    if (!string(j, "cond", out.name)) return false;
    auto value = j.find("value");
    if (value == j.end() || !value->is_boolean()) return fail("condition.value", "true or false");
    out.value = value->get<bool>();
    if (auto operands = j.find("operands"); operands != j.end()) {
      if (!operands->is_array()) return fail("condition.operands", "an array");
      for (const json& operand : *operands) {
        out.operands.emplace_back();
        if (!report(operand, out.operands.back())) return false;
      }
    }
    return true;
  }
  bool point(const json& j, const char* key, Vec2& out) {
    auto it = j.find(key);
    if (it == j.end() || !it->is_object()) return fail(key, "an object {x, y}");
    auto x = it->find("x"), y = it->find("y");
    if (x == it->end() || y == it->end() || !x->is_number() || !y->is_number()) return fail(key, "an object {x, y}");
    out = {x->get<double>(), y->get<double>()};
    return true;
  }
};

std::optional<TraceRecord> decode(const json& j, std::optional<Failure>& failure) {
  Reader r{failure};
  if (!j.is_object()) {
    r.fail("line", "a JSON object");
    return std::nullopt;
  }
  std::string type;
  if (!r.string(j, "type", type)) return std::nullopt;
  if (type == "header") {
    TraceHeader h;
    auto field = j.find("field");
    // Only the names are required: traces written by hand or by older engines say less.
    if (!r.string(j, "profile", h.profile) || !r.string(j, "setplay", h.setplay) ||
        !r.unsigned_(j, "setplayId", h.setplay_id) || !r.roles(j, "roles", h.roles, false))
      return std::nullopt;
    static const json no_field = json::object();
    if (field != j.end() && !field->is_object()) {
      r.fail("field", "an object {length, width, goalWidth}");
      return std::nullopt;
    }
    const json& sizes = field == j.end() ? no_field : *field;
    double seed = 0;
    if (!r.number(sizes, "length", h.length, false) || !r.number(sizes, "width", h.width, false) ||
        !r.number(sizes, "goalWidth", h.goal_width, false) || !r.number(j, "cycleSeconds", h.cycle_seconds, false) ||
        !r.number(j, "playerRadius", h.player_radius, false) || !r.number(j, "ballRadius", h.ball_radius, false) ||
        !r.number(j, "seed", seed, false) || !r.string(j, "assignment", h.assignment, false) ||
        !r.string(j, "semantics", h.semantics, false) ||
        !r.string(j, "playMode", h.play_mode, false) || !r.unsigned_(j, "timeLimit", h.time_limit, false) ||
        !r.string(j, "engine", h.engine, false))
      return std::nullopt;
    std::optional<std::uint32_t> trial;
    if (!r.unsigned_(j, "trial", trial)) return std::nullopt;
    if (trial) h.trial = *trial;
    h.seed = static_cast<std::uint64_t>(seed);
    return h;
  }
  if (type == "frame") {
    TraceFrame f;
    if (!r.unsigned_(j, "cycle", f.cycle) || !r.point(j, "ball", f.ball)) return std::nullopt;
    const json& ball = j["ball"];
    if (!r.number(ball, "vx", f.ball_velocity.x, false) || !r.number(ball, "vy", f.ball_velocity.y, false))
      return std::nullopt;
    auto players = j.find("players");
    if (players == j.end() || !players->is_array()) {
      r.fail("players", "an array");
      return std::nullopt;
    }
    for (std::size_t i = 0; i < players->size(); ++i) {
      const json& p = (*players)[i];
      const std::string where = "players[" + std::to_string(i) + "]";
      if (!p.is_object()) {
        r.fail(where, "an object");
        return std::nullopt;
      }
      TracePlayer player;
      std::string team;
      if (!r.string(p, "team", team) || (team != "our" && team != "opp")) {
        r.fail(where + ".team", "our or opp");
        return std::nullopt;
      }
      player.team = team == "our" ? Team::our : Team::opp;
      if (!r.unsigned_(p, "number", player.number) || !r.string(p, "role", player.role, false) ||
          !r.number(p, "x", player.position.x) || !r.number(p, "y", player.position.y) ||
          !r.number(p, "heading", player.heading_deg, false))
        return std::nullopt;
      if (auto belief = p.find("belief"); belief != p.end()) {
        player.belief.emplace();
        if (!r.belief(*belief, where + ".belief", *player.belief)) return std::nullopt;
      }
      if (!r.string(p, "teamRole", player.team_role, false) || !r.string(p, "positioning", player.positioning, false) ||
          !r.string(p, "behaviour", player.behaviour, false))
        return std::nullopt;
      if (auto target = p.find("target"); target != p.end()) {
        player.target.emplace();
        if (!target->is_object() || !r.number(*target, "x", player.target->x) || !r.number(*target, "y", player.target->y)) {
          r.fail(where + ".target", "an object {x, y}");
          return std::nullopt;
        }
      }
      f.players.push_back(std::move(player));
    }
    if (!r.unsigned_(j, "step", f.step, true) || !r.unsigned_(j, "lead", f.lead, false) ||
        !r.string(j, "playMode", f.play_mode, false))
      return std::nullopt;
    if (auto conditions = j.find("conditions"); conditions != j.end()) {
      if (!conditions->is_object()) {
        r.fail("conditions", "an object of condition path: true or false");
        return std::nullopt;
      }
      for (auto truth = conditions->begin(); truth != conditions->end(); ++truth) {
        if (!valid_condition_path(truth.key())) {
          r.fail("conditions." + truth.key(), "a condition path (abortCond, stepN or stepN.tK, then .K per operand)");
          return std::nullopt;
        }
        if (!truth->is_boolean()) {
          r.fail("conditions." + truth.key(), "true or false");
          return std::nullopt;
        }
        f.conditions.push_back({truth.key(), truth->get<bool>()});
      }
    }
    return f;
  }
  if (type == "event") {
    TraceEvent e;
    std::string event;
    if (!r.unsigned_(j, "cycle", e.cycle) || !r.string(j, "event", event)) return std::nullopt;
    if (auto kind = parse_trace_event(event)) e.event = *kind;
    else {
      r.fail("event", "a trace event (" + kTraceEventNames.list(" or ") + "), not `" + event + "`");
      return std::nullopt;
    }
    if (!r.string(j, "text", e.text) || !r.string(j, "kind", e.kind) || !r.string(j, "target", e.target) ||
        !r.string(j, "reason", e.reason) || !r.string(j, "playMode", e.play_mode) || !r.string(j, "team", e.team) ||
        !r.string(j, "action", e.action) || !r.string(j, "ignored", e.ignored) ||
        !r.unsigned_(j, "sender", e.sender) || !r.unsigned_(j, "step", e.step) ||
        !r.unsigned_(j, "nextStep", e.next_step) || !r.unsigned_(j, "lead", e.lead) ||
        !r.unsigned_(j, "player", e.player, true) || !r.unsigned_(j, "to", e.to) || !r.unsigned_(j, "from", e.from) ||
        !r.number(j, "speed", e.speed) || !r.number(j, "x", e.x) || !r.number(j, "y", e.y) ||
        !r.integer(j, "our_goals", e.our_goals) || !r.integer(j, "opp_goals", e.opp_goals))
      return std::nullopt;
    if (auto condition = j.find("condition"); condition != j.end()) {
      if (condition->is_string()) {
        e.condition_name = condition->get<std::string>();
      } else if (!condition->is_null()) {
        e.condition.emplace();
        if (!r.report(*condition, *e.condition)) return std::nullopt;
      }
    }
    if (auto value = j.find("value"); value != j.end() && value->is_number()) e.value = value->get<double>();
    if (auto belief = j.find("belief"); belief != j.end()) {
      e.belief.emplace();
      if (!r.belief(*belief, "belief", *e.belief)) return std::nullopt;
    }
    return e;
  }
  if (type == "summary") {
    PreviewSummary s;
    std::string outcome;
    if (!r.string(j, "outcome", outcome)) return std::nullopt;
    const std::optional<Outcome> known = kOutcomeNames.parse(outcome);
    if (known) s.outcome = *known;
    if (!known) {
      r.fail("outcome", kOutcomeNames.list(" or "));
      return std::nullopt;
    }
    if (!r.string(j, "reason", s.reason, false) || !r.unsigned_(j, "cycles", s.cycles, false) ||
        !r.roles(j, "roles", s.roles, false))
      return std::nullopt;
    if (auto steps = j.find("steps_visited"); steps != j.end()) {
      if (!steps->is_array()) {
        r.fail("steps_visited", "an array of step ids");
        return std::nullopt;
      }
      for (const json& id : *steps) {
        if (!id.is_number_unsigned()) {
          r.fail("steps_visited", "an array of step ids");
          return std::nullopt;
        }
        s.steps_visited.push_back(id.get<std::uint32_t>());
      }
    }
    if (auto messages = j.find("messages"); messages != j.end()) {
      if (!messages->is_array()) {
        r.fail("messages", "an array of strings");
        return std::nullopt;
      }
      for (const json& m : *messages) {
        if (!m.is_string()) {
          r.fail("messages", "an array of strings");
          return std::nullopt;
        }
        s.messages.push_back(m.get<std::string>());
      }
    }
    return s;
  }
  r.fail("type", "header, frame, event or summary");
  return std::nullopt;
}

}  // namespace

void condition_truths(const std::vector<exec::EvaluatedCondition>& evaluated, std::vector<TraceTruth>& out) {
  using Source = exec::EvaluatedCondition::Source;
  out.clear();
  std::string path;
  for (const exec::EvaluatedCondition& condition : evaluated) {
    switch (condition.source) {
      case Source::abort_condition: path = "abortCond"; break;
      case Source::step_condition: path = "step" + std::to_string(condition.step); break;
      case Source::transition:
        path = "step" + std::to_string(condition.step) + ".t" + std::to_string(condition.transition);
        break;
    }
    append_truths(condition.report, path, out);
  }
  // Each path is evaluated at most once a cycle; sorted, the line decodes to the same order.
  std::sort(out.begin(), out.end(), [](const TraceTruth& a, const TraceTruth& b) { return a.path < b.path; });
}

std::string_view trace_record_type(const TraceRecord& record) {
  static constexpr std::string_view names[] = {"header", "frame", "event", "summary"};
  return names[record.index()];
}

std::string encode_trace_record(const TraceRecord& record) {
  JsonLine line;
  std::visit([&](const auto& r) { encode(line, r); }, record);
  return line.take();
}

// GCC 12 at -O2 takes the moved record's PreviewSummary::outcome (initialised in its
// declaration) for "maybe uninitialized" once it is moved into the Result: a false report.
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic push
#pragma GCC diagnostic ignored "-Wmaybe-uninitialized"
#endif
Result<TraceRecord> decode_trace_record(std::string_view json_line) {
  const json j = json::parse(json_line, nullptr, /*allow_exceptions=*/false);
  if (j.is_discarded() || !j.is_object()) return Failure{"not a JSON object", {}};
  std::optional<Failure> failure;
  std::optional<TraceRecord> record = decode(j, failure);
  if (!record) return failure.value_or(Failure{"not a trace record"});
  return std::move(*record);
}
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic pop
#endif

void set_field(TraceHeader& header, const FieldProfile& profile) {
  header.profile = std::string(profile.name);
  header.length = profile.length;
  header.width = profile.width;
  header.goal_width = profile.goal_width;
  header.cycle_seconds = profile.cycle_seconds;
  header.player_radius = profile.player_radius;
  header.ball_radius = profile.ball_radius;
}

}  // namespace setplay::preview
