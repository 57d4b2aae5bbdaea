// Decoding a scenario's `variations` and drawing one trial's scenario from them.
#include "setplay/eval/variations.hpp"

#include <cmath>
#include <span>
#include <nlohmann/json.hpp>

#include "ball_only_places.hpp"
#include "setplay/core/json.hpp"
#include "setplay/support/random.hpp"
#include "setplay/core/resolve.hpp"
#include "setplay/support/json_pointer.hpp"

namespace setplay::eval {
namespace {

using nlohmann::json;

class Decoder {
 public:
  explicit Decoder(Failure& failure) : failure_(failure) {}

  bool fail(const std::string& pointer, const std::string& message) {
    failure_ = {message, pointer};
    return false;
  }
  bool object(const json& j, const std::string& pointer, std::initializer_list<std::string_view> allowed) {
    return object(j, pointer, std::span<const std::string_view>(allowed.begin(), allowed.size()));
  }
  bool object(const json& j, const std::string& pointer, std::span<const std::string_view> allowed) {
    if (!j.is_object()) return fail(pointer, "expected an object");
    for (auto it = j.begin(); it != j.end(); ++it) {
      bool known = false;
      for (std::string_view name : allowed) known = known || name == it.key();
      if (known) continue;
      std::string names;
      for (std::string_view name : allowed) names += (names.empty() ? "" : ", ") + std::string(name);
      return fail(pointer_child(pointer, it.key()), "unknown field (expected one of " + names + ")");
    }
    return true;
  }
  // A finite number in [low, high].
  bool number(const json& j, const std::string& pointer, double low, double high, double& out) {
    if (!j.is_number()) return fail(pointer, "expected a number");
    out = j.get<double>();
    if (!std::isfinite(out) || out < low || out > high)
      return fail(pointer, "expected a number from " + format(low) + " to " + format(high));
    return true;
  }
  bool count(const json& j, const std::string& pointer, std::uint32_t high, std::uint32_t& out) {
    if (!j.is_number_integer() || j.get<std::int64_t>() < 0 || j.get<std::int64_t>() > high)
      return fail(pointer, "expected an integer from 0 to " + std::to_string(high));
    out = static_cast<std::uint32_t>(j.get<std::int64_t>());
    return true;
  }

 private:
  static std::string format(double value) {
    std::string text = std::to_string(value);
    while (text.back() == '0') text.pop_back();
    if (text.back() == '.') text.pop_back();
    return text;
  }
  Failure& failure_;
};

// The bounds: beyond them a trial is no longer the same play.
constexpr double kMaxJitter = 10;              // metres
constexpr std::uint32_t kMaxExtraDefenders = 11;
constexpr std::uint32_t kMaxReactionDelay = 1000;  // cycles

bool decode_mix(Decoder& d, const json& j, const std::string& pointer, BehaviourMix& mix) {
  // The mix's entries are the behaviours in their table's order.
  static_assert(std::tuple_size_v<BehaviourMix> == preview::kBehaviourNames.size());
  std::array<std::string_view, preview::kBehaviourNames.size()> names;
  for (std::size_t i = 0; i < names.size(); ++i) names[i] = preview::kBehaviourNames.name(preview::OpponentBehaviour(i));
  if (!d.object(j, pointer, names)) return false;
  mix = {};
  double total = 0;
  for (std::size_t i = 0; i < mix.size(); ++i) {
    const std::string name(names[i]);
    if (j.contains(name) && !d.number(j[name], pointer + "/" + name, 0, 1, mix[i])) return false;
    total += mix[i];
  }
  if (std::abs(total - 1) > 1e-9) return d.fail(pointer, "the probabilities must add up to 1 (they add up to " +
                                                             std::to_string(total) + ")");
  return true;
}

// Where the extra defenders stand: a shape's bounding box, sampled until a point is in it.
Vec2 random_point_in(const Shape& shape, Random& random) {
  if (shape.kind == Shape::Kind::point) return shape.point;
  double x0 = 0, x1 = 0, y0 = 0, y1 = 0;
  if (shape.kind == Shape::Kind::arc) {
    x0 = shape.point.x - shape.radius_large, x1 = shape.point.x + shape.radius_large;
    y0 = shape.point.y - shape.radius_large, y1 = shape.point.y + shape.radius_large;
  } else if (!shape.polygon.empty()) {
    x0 = x1 = shape.polygon.front().x;
    y0 = y1 = shape.polygon.front().y;
    for (Vec2 p : shape.polygon) {
      x0 = std::min(x0, p.x), x1 = std::max(x1, p.x);
      y0 = std::min(y0, p.y), y1 = std::max(y1, p.y);
    }
  }
  Vec2 p{x0, y0};
  // Bounded: a degenerate region (a line) gets its last draw, still inside its box.
  for (int attempt = 0; attempt < 64; ++attempt) {
    p = {x0 + random.uniform() * (x1 - x0), y0 + random.uniform() * (y1 - y0)};
    if (contains(shape, p, 0)) break;
  }
  return p;
}

preview::OpponentBehaviour draw_behaviour(const BehaviourMix& mix, Random& random) {
  const double u = random.uniform();
  double sum = 0;
  for (std::size_t i = 0; i < mix.size(); ++i) {
    sum += mix[i];
    if (u < sum) return static_cast<preview::OpponentBehaviour>(i);
  }
  for (std::size_t i = mix.size(); i-- > 0;)  // rounding: the last one that can happen
    if (mix[i] > 0) return static_cast<preview::OpponentBehaviour>(i);
  return preview::OpponentBehaviour::static_;
}

std::uint64_t mix64(std::uint64_t x) {  // splitmix64's finaliser: a seed from a seed
  x += 0x9e3779b97f4a7c15ULL;
  x = (x ^ (x >> 30)) * 0xbf58476d1ce4e5b9ULL;
  x = (x ^ (x >> 27)) * 0x94d049bb133111ebULL;
  return x ^ (x >> 31);
}

bool decode(const json& j, Variations& out, Failure& failure);

}  // namespace

Result<Variations> decode_variations(const json& j) {
  Failure failure;
  if (Variations v; decode(j, v, failure)) return v;
  return failure;
}

namespace {

bool decode(const json& j, Variations& out, Failure& failure) {
  Decoder d(failure);
  const std::string at = "/variations";
  Variations v;
  if (!d.object(j, at, {"kickNoise", "ourJitter", "opponentJitter", "behaviourMix", "extraDefenders",
                        "reactionDelayCycles"}))
    return false;
  if (j.contains("kickNoise")) {
    const json& n = j["kickNoise"];
    if (!d.object(n, at + "/kickNoise", {"kickDirectionDeg", "kickSpeedFraction"})) return false;
    preview::KickNoise noise;
    if (n.contains("kickDirectionDeg") &&
        !d.number(n["kickDirectionDeg"], at + "/kickNoise/kickDirectionDeg", 0, 90, noise.direction_deg_stddev))
      return false;
    if (n.contains("kickSpeedFraction") &&
        !d.number(n["kickSpeedFraction"], at + "/kickNoise/kickSpeedFraction", 0, 1, noise.speed_fraction_stddev))
      return false;
    v.kick_noise = noise;
  }
  if (j.contains("ourJitter") && !d.number(j["ourJitter"], at + "/ourJitter", 0, kMaxJitter, v.our_jitter))
    return false;
  if (j.contains("opponentJitter") &&
      !d.number(j["opponentJitter"], at + "/opponentJitter", 0, kMaxJitter, v.opponent_jitter))
    return false;
  if (j.contains("behaviourMix")) {
    BehaviourMix mix{};
    if (!decode_mix(d, j["behaviourMix"], at + "/behaviourMix", mix)) return false;
    v.behaviour_mix = mix;
  }
  if (j.contains("extraDefenders")) {
    const json& e = j["extraDefenders"];
    const std::string here = at + "/extraDefenders";
    if (!d.object(e, here, {"count", "region"})) return false;
    ExtraDefenders extra;
    if (!e.contains("count")) return d.fail(here + "/count", "missing (how many defenders to add)");
    if (!d.count(e["count"], here + "/count", kMaxExtraDefenders, extra.count)) return false;
    if (!e.contains("region")) return d.fail(here + "/region", "missing (where to place them, core's region form)");
    Result<Region> region = setplay::from_json<Region>(e["region"]);
    if (!region) return d.fail(here + "/region" + region.error().where, region.error().message);
    extra.region = std::move(*region);
    v.extra_defenders = std::move(extra);
  }
  if (j.contains("reactionDelayCycles") &&
      !d.count(j["reactionDelayCycles"], at + "/reactionDelayCycles", kMaxReactionDelay, v.reaction_delay_cycles))
    return false;
  out = std::move(v);
  return true;
}

}  // namespace

Result<ScenarioFile> parse_scenario_file(std::string_view json_text) {
  Result<json> parsed = parse_json_text(json_text);
  if (!parsed) return parsed.error();
  const json& j = *parsed;
  ScenarioFile file;
  Result<preview::Scenario> scenario = preview::decode_scenario(j);
  if (!scenario) return scenario.error();
  file.scenario = std::move(scenario).value();
  if (j.is_object() && j.contains("variations")) {
    Result<Variations> variations = decode_variations(j["variations"]);
    if (!variations) return variations.error();
    file.variations = std::move(*variations);
  }
  return file;
}

preview::Scenario trial_scenario(const preview::Scenario& base, const Variations& variations,
                                 std::uint64_t base_seed, std::uint64_t trial) {
  preview::Scenario s = base;
  Random random(base_seed + trial);
  // The kick noise inside the run has its own stream, so that drawing the start does not
  // shift it.
  s.seed = mix64(base_seed + trial);
  if (variations.kick_noise) s.noise = *variations.kick_noise;
  // Every draw happens whether or not its σ is 0, so that a trial's numbers do not depend
  // on which variations are on.
  for (auto& player : s.our_players) {
    const double dx = random.gaussian(), dy = random.gaussian();
    if (s.goalkeeper && *s.goalkeeper == player.number) continue;  // the keeper keeps its goal
    player.x += dx * variations.our_jitter;
    player.y += dy * variations.our_jitter;
  }
  for (auto& opponent : s.opponents) {
    const double dx = random.gaussian(), dy = random.gaussian();
    opponent.x += dx * variations.opponent_jitter;
    opponent.y += dy * variations.opponent_jitter;
    const preview::OpponentBehaviour drawn =
        variations.behaviour_mix ? draw_behaviour(*variations.behaviour_mix, random) : opponent.behaviour;
    if (opponent.behaviour != preview::OpponentBehaviour::keeper) opponent.behaviour = drawn;
    opponent.reaction_cycles = variations.reaction_delay_cycles;
  }
  if (variations.extra_defenders && variations.extra_defenders->count > 0) {
    const FieldProfile* field = find_profile(s.profile);
    if (!field) field = &default_profile();
    const Shape shape = resolve_region(variations.extra_defenders->region, BallOnlyPlaces(*field, s.ball));
    std::uint32_t number = 0;
    for (const auto& opponent : s.opponents) number = std::max(number, opponent.number);
    for (std::uint32_t k = 0; k < variations.extra_defenders->count; ++k) {
      preview::ScenarioOpponent extra;
      extra.number = ++number;
      const Vec2 at = random_point_in(shape, random);
      extra.x = at.x;
      extra.y = at.y;
      extra.behaviour = variations.behaviour_mix ? draw_behaviour(*variations.behaviour_mix, random)
                                                 : preview::OpponentBehaviour::mark_nearest;
      if (extra.behaviour == preview::OpponentBehaviour::keeper) extra.behaviour = preview::OpponentBehaviour::mark_nearest;
      extra.reaction_cycles = variations.reaction_delay_cycles;
      s.opponents.push_back(extra);
    }
  }
  return s;
}

}  // namespace setplay::eval
