// Scenario files (docs/preview.md): strict JSON decoding with the failing field named,
// the writer, and the scenario used when none is given.
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <set>

#include "setplay/core/json.hpp"
#include "json_line.hpp"
#include "simulation.hpp"
#include "setplay/support/json_pointer.hpp"

namespace setplay::preview {
namespace {

using nlohmann::json;

// Decoding stops at the first problem; `failure` then holds it: the message, and where
// the path, a JSON Pointer (RFC 6901) as core's decoder writes it: "/opponents/1/behaviour".
class Decoder {
 public:
  explicit Decoder(Failure& failure) : failure_(failure) {}

  bool fail(const std::string& path, const std::string& message) {
    failure_ = Failure{message, path};
    return false;
  }

  bool object(const json& j, const std::string& path, std::initializer_list<std::string_view> allowed) {
    if (!j.is_object()) return fail(path, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
      if (std::find(allowed.begin(), allowed.end(), it.key()) == allowed.end()) {
        std::string known;
        for (std::string_view name : allowed) known += (known.empty() ? "" : ", ") + std::string(name);
        return fail(child(path, it.key()), "unknown field (expected one of " + known + ")");
      }
    }
    return true;
  }

  bool number(const json& j, const std::string& path, double& out) {
    if (!j.is_number()) return fail(path, "expected a number");
    out = j.get<double>();
    if (!std::isfinite(out)) return fail(path, "expected a finite number");
    return true;
  }

  bool unsigned_integer(const json& j, const std::string& path, std::uint64_t& out, std::uint64_t max) {
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0))
      return fail(path, "expected a non-negative integer");
    out = j.get<std::uint64_t>();
    if (out > max) return fail(path, std::to_string(out) + " is too large (at most " + std::to_string(max) + ")");
    return true;
  }

  bool string(const json& j, const std::string& path, std::string& out) {
    if (!j.is_string()) return fail(path, "expected a string");
    out = j.get<std::string>();
    return true;
  }

  // A point: {"x": X, "y": Y} or [X, Y].
  bool point(const json& j, const std::string& path, Vec2& out) {
    if (j.is_array()) {
      if (j.size() != 2) return fail(path, "expected [x, y]");
      return number(j[0], child(path, 0), out.x) && number(j[1], child(path, 1), out.y);
    }
    if (!object(j, path, {"x", "y"})) return fail(path, "expected a point {\"x\": X, \"y\": Y} or [X, Y]");
    if (!j.contains("x")) return fail(child(path, "x"), "missing");
    if (!j.contains("y")) return fail(child(path, "y"), "missing");
    return number(j["x"], child(path, "x"), out.x) && number(j["y"], child(path, "y"), out.y);
  }

  // A region in core's JSON form (docs/json.md), its errors placed under `path`.
  bool region(const json& j, const std::string& path, Region& out) {
    Result<Region> decoded = from_json<Region>(j);
    if (!decoded) return fail(path + decoded.error().where, decoded.error().message);
    out = std::move(*decoded);
    return true;
  }

  static std::string child(const std::string& path, std::string_view key) { return pointer_child(path, key); }
  static std::string child(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

 private:
  Failure& failure_;
};

bool position_on_pitch(Decoder& d, const FieldProfile& profile, const std::string& path, double x, double y) {
  const double hl = profile.length / 2 + 5, hw = profile.width / 2 + 5;
  if (std::fabs(x) > hl)
    return d.fail(path + "/x", print_plain(x) + " is off the pitch (x within +-" + print_plain(hl) + ")");
  if (std::fabs(y) > hw)
    return d.fail(path + "/y", print_plain(y) + " is off the pitch (y within +-" + print_plain(hw) + ")");
  return true;
}

}  // namespace

std::string print_plain(double value) {
  std::string out;
  append_number(out, value, 3);
  return out;
}

namespace {

// The scenario's fields into `out`, or false with `failure` set.
bool decode_fields(const nlohmann::json& j, Scenario& out, Failure& failure) {
  Decoder d(failure);
  Scenario s;
  if (!j.is_object()) return d.fail("", "expected a scenario object");
  // `variations` belongs to setplay eval (libs/eval/, docs/eval.md), which decodes it; a
  // single preview runs the scenario as written.
  if (!d.object(j, "", {"profile", "playMode", "ball", "ourPlayers", "opponents", "seed", "noise", "timeLimit",
                        "score", "parameters", "goalkeeper", "comms", "strategy", "variations"}))
    return false;
  if (j.contains("profile") && !d.string(j["profile"], "/profile", s.profile)) return false;
  const FieldProfile* profile = find_profile(s.profile);
  if (!profile) {
    return d.fail("/profile", "unknown field profile `" + s.profile + "` (known: " + profile_names_text() + ")");
  }
  if (j.contains("playMode")) {
    if (!d.string(j["playMode"], "/playMode", s.play_mode)) return false;
    if (!is_play_mode(s.play_mode)) return d.fail("/playMode", "`" + s.play_mode + "` is not a play mode");
  }
  if (j.contains("ball")) {
    if (!d.point(j["ball"], "/ball", s.ball)) return false;
    if (!position_on_pitch(d, *profile, "/ball", s.ball.x, s.ball.y)) return false;
  }
  auto players = [&](const char* field, bool opponents) -> bool {
    if (!j.contains(field)) return true;
    const json& list = j[field];
    if (!list.is_array()) return d.fail("/" + std::string(field), "expected a list of players");
    std::set<std::uint64_t> numbers;
    for (std::size_t i = 0; i < list.size(); ++i) {
      const std::string path = Decoder::child("/" + std::string(field), i);
      const json& p = list[i];
      if (opponents ? !d.object(p, path, {"number", "x", "y", "behaviour"}) : !d.object(p, path, {"number", "x", "y"}))
        return false;
      for (const char* required : {"number", "x", "y"})
        if (!p.contains(required)) return d.fail(Decoder::child(path, required), "missing");
      std::uint64_t number = 0;
      double x = 0, y = 0;
      if (!d.unsigned_integer(p["number"], path + "/number", number, 99)) return false;
      if (number == 0) return d.fail(path + "/number", "player numbers start at 1");
      if (!numbers.insert(number).second) return d.fail(path + "/number", std::to_string(number) + " appears twice");
      if (!d.number(p["x"], path + "/x", x) || !d.number(p["y"], path + "/y", y)) return false;
      if (!position_on_pitch(d, *profile, path, x, y)) return false;
      if (opponents) {
        ScenarioOpponent o{static_cast<std::uint32_t>(number), x, y, OpponentBehaviour::static_};
        if (p.contains("behaviour")) {
          std::string name;
          if (!d.string(p["behaviour"], path + "/behaviour", name)) return false;
          const std::optional<OpponentBehaviour> known = kBehaviourNames.parse(name);
          if (!known) return d.fail(path + "/behaviour", "expected one of " + kBehaviourNames.list());
          o.behaviour = *known;
        }
        s.opponents.push_back(o);
      } else {
        s.our_players.push_back({static_cast<std::uint32_t>(number), x, y});
      }
    }
    if (list.size() > static_cast<std::size_t>(profile->players_per_team))
      return d.fail("/" + std::string(field), std::to_string(list.size()) + " players, but a " + std::string(profile->name) +
                               " team has at most " + std::to_string(profile->players_per_team));
    return true;
  };
  if (!players("ourPlayers", false) || !players("opponents", true)) return false;
  if (j.contains("goalkeeper")) {
    std::uint64_t keeper = 0;
    if (!d.unsigned_integer(j["goalkeeper"], "/goalkeeper", keeper, 99)) return false;
    const bool ours = std::any_of(s.our_players.begin(), s.our_players.end(),
                                  [&](const ScenarioPlayer& p) { return p.number == keeper; });
    if (!ours)
      return d.fail("/goalkeeper", "our player " + std::to_string(keeper) + " is not in ourPlayers");
    s.goalkeeper = static_cast<std::uint32_t>(keeper);
  }
  if (j.contains("strategy")) {
    if (!d.string(j["strategy"], "/strategy", s.strategy_file)) return false;
    if (s.strategy_file.empty()) return d.fail("/strategy", "expected the name of a strategy file");
  }
  if (j.contains("seed") && !d.unsigned_integer(j["seed"], "/seed", s.seed, UINT64_MAX)) return false;
  if (j.contains("noise")) {
    const json& n = j["noise"];
    if (!d.object(n, "/noise", {"kickDirectionDeg", "kickSpeedFraction"})) return false;
    if (n.contains("kickDirectionDeg")) {
      if (!d.number(n["kickDirectionDeg"], "/noise/kickDirectionDeg", s.noise.direction_deg_stddev)) return false;
      if (s.noise.direction_deg_stddev < 0 || s.noise.direction_deg_stddev > 90)
        return d.fail("/noise/kickDirectionDeg", "expected a standard deviation in degrees between 0 and 90");
    }
    if (n.contains("kickSpeedFraction")) {
      if (!d.number(n["kickSpeedFraction"], "/noise/kickSpeedFraction", s.noise.speed_fraction_stddev)) return false;
      if (s.noise.speed_fraction_stddev < 0 || s.noise.speed_fraction_stddev > 1)
        return d.fail("/noise/kickSpeedFraction", "expected a fraction between 0 and 1");
    }
  }
  if (j.contains("comms")) {
    const json& c = j["comms"];
    if (!d.object(c, "/comms", {"loss", "delayCycles", "perCycle"})) return false;
    Comms comms;
    if (c.contains("loss")) {
      if (!d.number(c["loss"], "/comms/loss", comms.loss)) return false;
      if (comms.loss < 0 || comms.loss > 1) return d.fail("/comms/loss", "expected a probability between 0 and 1");
    }
    if (c.contains("delayCycles")) {
      std::uint64_t delay = 0;
      if (!d.unsigned_integer(c["delayCycles"], "/comms/delayCycles", delay, 1000)) return false;
      comms.delay_cycles = static_cast<std::uint32_t>(delay);
    }
    if (c.contains("perCycle")) {
      std::uint64_t per_cycle = 0;
      if (!d.unsigned_integer(c["perCycle"], "/comms/perCycle", per_cycle, 1000)) return false;
      comms.per_cycle = static_cast<std::uint32_t>(per_cycle);
    }
    s.comms = comms;
  }
  if (j.contains("timeLimit")) {
    std::uint64_t limit = 0;
    if (!d.unsigned_integer(j["timeLimit"], "/timeLimit", limit, 100000)) return false;
    if (limit == 0) return d.fail("/timeLimit", "expected at least 1 cycle");
    s.time_limit = static_cast<std::uint32_t>(limit);
  }
  if (j.contains("score")) {
    const json& sc = j["score"];
    if (!d.object(sc, "/score", {"our", "opp"})) return false;
    std::uint64_t v = 0;
    if (sc.contains("our")) {
      if (!d.unsigned_integer(sc["our"], "/score/our", v, 1000)) return false;
      s.our_goals = static_cast<int>(v);
    }
    if (sc.contains("opp")) {
      if (!d.unsigned_integer(sc["opp"], "/score/opp", v, 1000)) return false;
      s.opp_goals = static_cast<int>(v);
    }
  }
  if (j.contains("parameters")) {
    const json& ps = j["parameters"];
    if (!ps.is_object()) return d.fail("/parameters", "expected an object of name: value");
    for (auto it = ps.begin(); it != ps.end(); ++it) {
      const std::string path = Decoder::child("/parameters", it.key());
      ParameterValue value;
      const json& v = it.value();
      if (v.is_number()) {
        value.kind = ParameterValue::Kind::number;
        if (!d.number(v, path, value.number)) return false;
      } else if (v.is_array() || (v.is_object() && (v.contains("x") || v.contains("y")))) {
        value.kind = ParameterValue::Kind::point;
        if (!d.point(v, path, value.point)) return false;
      } else if (v.is_object()) {
        value.kind = ParameterValue::Kind::region;
        Region region;
        if (!d.region(v, path, region)) return false;
        value.region = std::move(region);
      } else {
        return d.fail(path, "expected a number, a point or a region");
      }
      s.parameters[it.key()] = std::move(value);
    }
  }
  out = std::move(s);
  return true;
}

}  // namespace

Result<Scenario> parse_scenario(std::string_view json_text) {
  // Core's bounded parse: no exception escapes (1e999 is out_of_range, not a parse_error,
  // and once aborted the CLI), and no tree deeper than a scenario can be is built.
  const Result<json> j = parse_json_text(json_text);
  if (!j) {
    const Failure& failure = j.error();
    if (failure.where.empty()) return Failure{"scenario is " + failure.message, {}};  // "not valid JSON: ..."
    return failure;
  }
  return decode_scenario(*j);
}

Result<Scenario> decode_scenario(const nlohmann::json& j) {
  Scenario scenario;
  Failure failure;
  if (!decode_fields(j, scenario, failure)) return failure;
  return scenario;
}

namespace {
json point_json(Vec2 v) { return json::array({v.x, v.y}); }

// Core's JSON form of the region without its source spans, which a scenario has no text for.
json without_spans(json j) {
  if (j.is_object()) {
    j.erase("span");
    for (auto& [key, value] : j.items()) value = without_spans(std::move(value));
  } else if (j.is_array()) {
    for (json& item : j) item = without_spans(std::move(item));
  }
  return j;
}

json region_json(const Region& region) { return without_spans(to_json(region)); }
}  // namespace

std::string scenario_to_json(const Scenario& s) {
  json j;
  j["profile"] = s.profile;
  if (!s.play_mode.empty()) j["playMode"] = s.play_mode;
  j["ball"] = {{"x", s.ball.x}, {"y", s.ball.y}};
  j["ourPlayers"] = json::array();
  for (const ScenarioPlayer& p : s.our_players) j["ourPlayers"].push_back({{"number", p.number}, {"x", p.x}, {"y", p.y}});
  j["opponents"] = json::array();
  for (const ScenarioOpponent& p : s.opponents)
    j["opponents"].push_back({{"number", p.number}, {"x", p.x}, {"y", p.y}, {"behaviour", behaviour_name(p.behaviour)}});
  j["seed"] = s.seed;
  j["noise"] = {{"kickDirectionDeg", s.noise.direction_deg_stddev}, {"kickSpeedFraction", s.noise.speed_fraction_stddev}};
  j["timeLimit"] = s.time_limit;
  if (s.goalkeeper) j["goalkeeper"] = *s.goalkeeper;
  if (!s.strategy_file.empty()) j["strategy"] = s.strategy_file;
  if (s.comms)
    j["comms"] = {{"loss", s.comms->loss}, {"delayCycles", s.comms->delay_cycles}, {"perCycle", s.comms->per_cycle}};
  j["score"] = {{"our", s.our_goals}, {"opp", s.opp_goals}};
  j["parameters"] = json::object();
  for (const auto& [name, value] : s.parameters) {
    switch (value.kind) {
      case ParameterValue::Kind::number: j["parameters"][name] = value.number; break;
      case ParameterValue::Kind::point: j["parameters"][name] = point_json(value.point); break;
      case ParameterValue::Kind::region:
        j["parameters"][name] = region_json(value.region.value_or(Region{RegionNamed{"field"}, {}}));
        break;
    }
  }
  return j.dump(2);
}

namespace {
// The play mode a condition asks for, searching inside and/or (not under not).
std::optional<std::string> wanted_play_mode(const Condition& c) {
  if (c.kind == ConditionKind::playm) return c.play_mode;
  if (c.kind == ConditionKind::and_ || c.kind == ConditionKind::or_)
    for (const Condition& operand : c.operands)
      if (auto mode = wanted_play_mode(operand)) return mode;
  return std::nullopt;
}
}  // namespace

Scenario default_scenario(const Setplay& setplay, const FieldProfile& profile) {
  Scenario s;
  s.profile = std::string(profile.name);
  // The rest of the team plays the profile's default strategy (docs/formations.md), for
  // every caller: the CLI, the browser's and the terminal's previews and eval alike.
  s.strategy = default_strategy(profile.name);
  for (const Parameter& parameter : setplay.parameters) {
    ParameterValue value;
    switch (parameter.type) {
      case ParamType::integer:
      case ParamType::decimal: value.kind = ParameterValue::Kind::number; break;
      case ParamType::point: value.kind = ParameterValue::Kind::point; break;
      case ParamType::region:
        value.kind = ParameterValue::Kind::region;
        value.region = Region{RegionNamed{"field"}, {}};
        break;
    }
    s.parameters[parameter.name] = std::move(value);
  }
  if (setplay.steps.empty()) return s;
  const Step* first = &setplay.steps.front();
  for (const Step& step : setplay.steps)
    if (step.id == 0) first = &step;
  if (first->condition)
    if (auto mode = wanted_play_mode(*first->condition)) s.play_mode = *mode;

  // Resolve step-0 places with an empty world (no players, ball at the centre).
  const WorldState probe(s, profile, s.seed);
  std::vector<std::string> roles;
  std::set<std::uint32_t> used;
  for (const PlayerRef& ref : setplay.players) {
    if (ref.is_role()) {
      if (std::find(roles.begin(), roles.end(), ref.role) == roles.end()) roles.push_back(ref.role);
    } else if (ref.team == Team::our && ref.number != 0) {
      used.insert(ref.number);
    }
  }
  for (const Participant& participant : first->participants)
    if (participant.player.is_role() &&
        std::find(roles.begin(), roles.end(), participant.player.role) == roles.end())
      roles.push_back(participant.player.role);

  auto place_of = [&](const PlayerRef& ref) -> std::optional<Vec2> {
    for (const Step* step : {first}) {
      for (const Participant& participant : step->participants) {
        const bool match = participant.player.is_role() ? ref.is_role() && participant.player.role == ref.role
                                                        : !ref.is_role() && participant.player.number == ref.number;
        if (match && participant.at) return centre(probe.resolve_region(*participant.at), Vec2{0, 0});
      }
    }
    return std::nullopt;
  };
  std::uint32_t next_number = 2;  // 1 is the goalkeeper's
  std::optional<Vec2> lead_place;
  auto lead_is = [&](const PlayerRef& ref) {
    return first->lead_player && first->lead_player->is_role() == ref.is_role() &&
           (ref.is_role() ? first->lead_player->role == ref.role : first->lead_player->number == ref.number);
  };
  std::vector<std::pair<PlayerRef, std::uint32_t>> everyone;
  for (const std::string& role : roles) {
    while (used.count(next_number)) ++next_number;
    PlayerRef ref;
    ref.role = role;
    everyone.emplace_back(ref, next_number);
    used.insert(next_number);
  }
  for (const PlayerRef& ref : setplay.players)
    if (!ref.is_role() && ref.team == Team::our && ref.number != 0) everyone.emplace_back(ref, ref.number);
  double spare = 0;
  for (const auto& [ref, number] : everyone) {
    std::optional<Vec2> place = place_of(ref);
    // Without a place in step 0: a little behind the centre spot, side by side.
    const Vec2 where = place.value_or(Vec2{-5, -6 + 3 * spare});
    if (!place) spare += 1;
    s.our_players.push_back({number, where.x, where.y});
    if (lead_is(ref)) lead_place = where;
  }
  if (lead_place) {
    s.ball = *lead_place;
  } else if (!s.our_players.empty()) {
    s.ball = {s.our_players.front().x, s.our_players.front().y};
  }
  return s;
}

}  // namespace setplay::preview
