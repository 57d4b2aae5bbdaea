// The strategy file (docs/formations.md): strict decoding, the encoder, targets and the
// coach's priority assignment.
#include "setplay/team/strategy.hpp"
#include "setplay/support/json_pointer.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <set>

namespace setplay::team {
namespace {

using Json = nlohmann::ordered_json;

// The deepest valid strategy is 6 brackets; anything much deeper is not one.
constexpr int kMaxDepth = 32;
// At most the largest team (11) less its goalie; more would never be assigned.
constexpr std::size_t kMaxPositionings = 10;

std::string child(const std::string& path, std::string_view key) { return pointer_child(path, key); }
std::string child(const std::string& path, std::size_t index) { return path + "/" + std::to_string(index); }

struct DecodeError {
  Failure failure;
};

// The pointer stays in Failure::where (the whole file: empty), as in every other decoder;
// describe() joins the two.
[[noreturn]] void fail(const std::string& path, const std::string& message) {
  throw DecodeError{Failure{message, path}};
}

// Tracks where the parser is, so that a repeated key and too deep a nesting name their
// JSON Pointer (nlohmann keeps the last of two equal keys without a word).
class KeyGuard {
 public:
  bool operator()(int depth, nlohmann::detail::parse_event_t event, Json& parsed) {
    using Event = nlohmann::detail::parse_event_t;
    if (depth > kMaxDepth) fail(path(), "nested deeper than " + std::to_string(kMaxDepth));
    switch (event) {
      case Event::object_start: frames_.push_back({false, 0, {}, {}}); break;
      case Event::array_start: frames_.push_back({true, 0, {}, {}}); break;
      case Event::key: {
        Frame& top = frames_.back();
        top.key = parsed.get<std::string>();
        if (!top.keys.insert(top.key).second) fail(path(), "repeated key");
        break;
      }
      case Event::object_end:
      case Event::array_end:
        frames_.pop_back();
        end_value();
        break;
      case Event::value: end_value(); break;
    }
    return true;
  }

 private:
  struct Frame {
    bool array;
    std::size_t index;
    std::string key;
    std::set<std::string> keys;
  };
  void end_value() {
    if (!frames_.empty() && frames_.back().array) ++frames_.back().index;
  }
  std::string path() const {
    std::string out;
    for (const Frame& f : frames_) out = f.array ? child(out, f.index) : (f.key.empty() && f.keys.empty() ? out : child(out, f.key));
    return out;
  }
  std::vector<Frame> frames_;
};

const Json& field(const Json& object, const std::string& path, const char* name) {
  auto it = object.find(name);
  if (it == object.end()) fail(child(path, name), "missing");
  return *it;
}

void only_fields(const Json& j, const std::string& path, std::initializer_list<std::string_view> allowed) {
  if (!j.is_object()) fail(path, "expected an object");
  for (auto it = j.begin(); it != j.end(); ++it) {
    if (std::find(allowed.begin(), allowed.end(), it.key()) != allowed.end()) continue;
    std::string known;
    for (std::string_view name : allowed) known += (known.empty() ? "" : ", ") + std::string(name);
    fail(child(path, it.key()), "unknown field (expected one of " + known + ")");
  }
}

double number(const Json& j, const std::string& path) {
  if (!j.is_number()) fail(path, "expected a number");
  const double value = j.get<double>();
  if (!std::isfinite(value)) fail(path, "expected a finite number");
  return value;
}

std::string text(const Json& j, const std::string& path) {
  if (!j.is_string()) fail(path, "expected a string");
  return j.get<std::string>();
}

Vec pair(const Json& j, const std::string& path) {
  if (!j.is_array() || j.size() != 2) fail(path, "expected [x, y]");
  return {number(j[0], child(path, std::size_t{0})), number(j[1], child(path, std::size_t{1}))};
}

Positioning positioning(const Json& j, const std::string& path) {
  only_fields(j, path, {"name", "home", "region", "attraction"});
  Positioning p;
  p.name = text(field(j, path, "name"), child(path, "name"));
  if (p.name.empty()) fail(child(path, "name"), "must not be empty");
  p.home = pair(field(j, path, "home"), child(path, "home"));
  const std::string region_path = child(path, "region");
  const Json& region = field(j, path, "region");
  only_fields(region, region_path, {"min", "max"});
  p.region.min = pair(field(region, region_path, "min"), child(region_path, "min"));
  p.region.max = pair(field(region, region_path, "max"), child(region_path, "max"));
  if (p.region.min.x > p.region.max.x) fail(child(child(region_path, "min"), std::size_t{0}), "exceeds max x");
  if (p.region.min.y > p.region.max.y) fail(child(child(region_path, "min"), std::size_t{1}), "exceeds max y");
  const std::string attraction_path = child(path, "attraction");
  p.attraction = pair(field(j, path, "attraction"), attraction_path);
  if (p.attraction.x < 0 || p.attraction.x > 1) fail(child(attraction_path, std::size_t{0}), "must be in [0, 1]");
  if (p.attraction.y < 0 || p.attraction.y > 1) fail(child(attraction_path, std::size_t{1}), "must be in [0, 1]");
  return p;
}

Formation formation(const std::string& name, const Json& j, const std::string& path) {
  only_fields(j, path, {"positionings", "priority"});
  Formation f;
  f.name = name;
  const std::string list_path = child(path, "positionings");
  const Json& list = field(j, path, "positionings");
  if (!list.is_array()) fail(list_path, "expected an array");
  if (list.empty()) fail(list_path, "needs at least one positioning");
  if (list.size() > kMaxPositionings)
    fail(list_path, "has " + std::to_string(list.size()) + " positionings (at most " + std::to_string(kMaxPositionings) + ")");
  for (std::size_t i = 0; i < list.size(); ++i) {
    Positioning p = positioning(list[i], child(list_path, i));
    for (const Positioning& earlier : f.positionings)
      if (earlier.name == p.name) fail(child(child(list_path, i), "name"), "repeats the name `" + p.name + "`");
    f.positionings.push_back(std::move(p));
  }
  const std::string priority_path = child(path, "priority");
  const Json& priority = field(j, path, "priority");
  if (!priority.is_array()) fail(priority_path, "expected an array of positioning names");
  std::vector<bool> seen(f.positionings.size(), false);
  for (std::size_t i = 0; i < priority.size(); ++i) {
    const std::string entry = text(priority[i], child(priority_path, i));
    auto it = std::find_if(f.positionings.begin(), f.positionings.end(),
                           [&](const Positioning& p) { return p.name == entry; });
    if (it == f.positionings.end()) fail(child(priority_path, i), "`" + entry + "` is no positioning of this formation");
    const auto index = static_cast<std::size_t>(it - f.positionings.begin());
    if (seen[index]) fail(child(priority_path, i), "`" + entry + "` is listed twice");
    seen[index] = true;
    f.priority.push_back(static_cast<int>(index));
  }
  for (std::size_t i = 0; i < seen.size(); ++i)
    if (!seen[i]) fail(priority_path, "does not list `" + f.positionings[i].name + "` (every positioning once)");
  return f;
}

int formation_index(const Strategy& s, const Json& j, const std::string& path) {
  const std::string name = text(j, path);
  for (std::size_t i = 0; i < s.formations.size(); ++i)
    if (s.formations[i].name == name) return static_cast<int>(i);
  fail(path, "`" + name + "` is no formation of this file");
}

Strategy strategy(const Json& j, std::span<const std::string_view> known_profiles) {
  only_fields(j, "", {"profile", "formations", "our", "opponents", "timing"});
  Strategy s;
  s.profile = text(field(j, "", "profile"), "/profile");
  if (!known_profiles.empty() &&
      std::find(known_profiles.begin(), known_profiles.end(), s.profile) == known_profiles.end()) {
    std::string known;
    for (std::string_view name : known_profiles) known += (known.empty() ? "" : ", ") + std::string(name);
    fail("/profile", "unknown profile `" + s.profile + "` (expected one of " + known + ")");
  }
  const Json& formations = field(j, "", "formations");
  if (!formations.is_object()) fail("/formations", "expected an object of formations by name");
  if (formations.empty()) fail("/formations", "needs at least one formation");
  for (auto it = formations.begin(); it != formations.end(); ++it) {
    if (it.key().empty()) fail("/formations/", "a formation needs a name");
    s.formations.push_back(formation(it.key(), it.value(), child("/formations", it.key())));
  }
  s.our = formation_index(s, field(j, "", "our"), "/our");
  s.opponents = formation_index(s, field(j, "", "opponents"), "/opponents");
  if (auto it = j.find("timing"); it != j.end()) {
    only_fields(*it, "/timing", {"coachPeriod", "backupStrikerAfter"});
    if (auto c = it->find("coachPeriod"); c != it->end()) {
      s.timing.coach_period = number(*c, "/timing/coachPeriod");
      if (s.timing.coach_period <= 0) fail("/timing/coachPeriod", "must be more than 0 s");
    }
    if (auto b = it->find("backupStrikerAfter"); b != it->end()) {
      s.timing.backup_striker_after = number(*b, "/timing/backupStrikerAfter");
      if (s.timing.backup_striker_after < 0) fail("/timing/backupStrikerAfter", "must be at least 0 s");
    }
  }
  return s;
}

double distance_squared(Vec a, Vec b) {
  const double dx = a.x - b.x, dy = a.y - b.y;
  return dx * dx + dy * dy;
}

Json pair_json(Vec v) { return Json::array({v.x, v.y}); }

}  // namespace

const Formation* Strategy::find(std::string_view name) const {
  for (const Formation& f : formations)
    if (f.name == name) return &f;
  return nullptr;
}

Result<Strategy> decode_strategy(std::string_view json_text) { return decode_strategy(json_text, {}); }

Result<Strategy> decode_strategy(std::string_view json_text, std::span<const std::string_view> known_profiles) {
  try {
    Json root;
    try {
      root = Json::parse(json_text.begin(), json_text.end(), KeyGuard{});
    } catch (const Json::parse_error& e) {
      return Failure{std::string("not JSON: ") + e.what(), ""};
    }
    return strategy(root, known_profiles);
  } catch (const DecodeError& e) {
    return e.failure;
  }
}

std::string encode_strategy(const Strategy& s) {
  Json formations = Json::object();
  for (const Formation& f : s.formations) {
    Json list = Json::array();
    for (const Positioning& p : f.positionings)
      list.push_back(Json{{"name", p.name},
                          {"home", pair_json(p.home)},
                          {"region", Json{{"min", pair_json(p.region.min)}, {"max", pair_json(p.region.max)}}},
                          {"attraction", pair_json(p.attraction)}});
    Json priority = Json::array();
    for (int index : f.priority) priority.push_back(f.positionings[static_cast<std::size_t>(index)].name);
    formations[f.name] = Json{{"positionings", std::move(list)}, {"priority", std::move(priority)}};
  }
  Json root{{"profile", s.profile},
            {"formations", std::move(formations)},
            {"our", s.our_formation().name},
            {"opponents", s.opponent_formation().name},
            {"timing", Json{{"coachPeriod", s.timing.coach_period},
                            {"backupStrikerAfter", s.timing.backup_striker_after}}}};
  return root.dump(2) + "\n";
}

Vec target_of(const Positioning& p, Vec ball) {
  const double x = p.home.x + p.attraction.x * ball.x;
  const double y = p.home.y + p.attraction.y * ball.y;
  return {std::clamp(x, p.region.min.x, p.region.max.x), std::clamp(y, p.region.min.y, p.region.max.y)};
}

Vec target_of(const Positioning& p, Vec ball, Side side) {
  return side == Side::ours ? target_of(p, ball) : half_turn(target_of(p, half_turn(ball)));
}

std::vector<int> assign_positionings(const Formation& formation, Vec ball, std::span<const Robot> robots) {
  return assign_positionings(formation, ball, robots, Side::ours);
}

std::vector<int> assign_positionings(const Formation& formation, Vec ball, std::span<const Robot> robots, Side side) {
  std::vector<int> assignment(robots.size(), -1);
  std::vector<bool> free(robots.size());
  for (std::size_t r = 0; r < robots.size(); ++r) free[r] = !robots[r].goalie;
  for (int index : formation.priority) {
    const Vec target = target_of(formation.positionings[static_cast<std::size_t>(index)], ball, side);
    std::size_t best = robots.size();
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t r = 0; r < robots.size(); ++r) {
      if (!free[r]) continue;
      const double d = distance_squared(robots[r].position, target);
      if (best == robots.size() || d < best_distance ||
          (d == best_distance && robots[r].number < robots[best].number)) {
        best = r;
        best_distance = d;
      }
    }
    if (best == robots.size()) break;  // no free robot left
    assignment[best] = index;
    free[best] = false;
  }
  return assignment;
}

}  // namespace setplay::team
