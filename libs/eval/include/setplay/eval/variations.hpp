// A scenario's `variations` (docs/eval.md): what changes from one evaluation trial to the
// next. Trial i of a scenario draws only from a generator seeded with `base + i`, so any
// one trial can be re-run on its own (`setplay preview --trial i`).
#pragma once

#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include <nlohmann/json_fwd.hpp>

#include "setplay/preview/preview.hpp"
#include "setplay/core/model.hpp"
#include "setplay/support/result.hpp"

namespace setplay::eval {

// Probabilities of the opponents' behaviours, by preview::OpponentBehaviour in its
// table's order (static, mark_nearest, press_ball, keeper, helios); they sum to 1.
using BehaviourMix = std::array<double, preview::kBehaviourNames.size()>;

struct ExtraDefenders {
  std::uint32_t count = 0;
  Region region;  // core's region form: where they are placed, uniformly at random
};

struct Variations {
  std::optional<preview::KickNoise> kick_noise;  // replaces the scenario's noise
  double our_jitter = 0;       // σ in metres of our players' start positions
  double opponent_jitter = 0;  // σ in metres of the opponents' start positions
  std::optional<BehaviourMix> behaviour_mix;  // drawn for each opponent but a keeper
  std::optional<ExtraDefenders> extra_defenders;
  std::uint32_t reaction_delay_cycles = 0;    // opponents keep their place this long
  bool operator==(const Variations&) const = default;
};

// Whether trials differ by more than their seed (the live estimate says "no variations").
inline bool varies(const Variations& v) {
  return v.kick_noise || v.our_jitter > 0 || v.opponent_jitter > 0 || v.behaviour_mix || v.extra_defenders ||
         v.reaction_delay_cycles > 0;
}

// Strict, like the scenario decoder: an unknown field, a wrong type or a bad value fails
// and the failure names the field by its JSON Pointer (`where`: "/variations/ourJitter").
Result<Variations> decode_variations(const nlohmann::json& variations);

// The scenario file's own fields, and its `variations` (none: every trial is the same
// scenario but for the seed).
struct ScenarioFile {
  preview::Scenario scenario;
  Variations variations;
};
Result<ScenarioFile> parse_scenario_file(std::string_view json_text);

// The scenario of trial `trial`: positions jittered, behaviours drawn, extra defenders
// placed, and its own kick-noise seed, all drawn from a generator seeded with
// `base_seed + trial`.
preview::Scenario trial_scenario(const preview::Scenario& base, const Variations& variations,
                                 std::uint64_t base_seed, std::uint64_t trial);

}  // namespace setplay::eval
