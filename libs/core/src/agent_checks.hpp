// Private to libs/core/: the FC Portugal agent's rules K-Q (docs/language.md, "What the FC
// Portugal agent does in a match"). The library loads these constructs, but in a real
// rcssserver match they kill the agent or make it play otherwise than the file means.
// Which of them are reported without a target is the target table's word
// (TargetRule::without_target), so the validator, check_each and the export agree.
#pragma once

#include <optional>

#include "setplay/core/setplay.hpp"

namespace setplay::detail {

// K, K', L, M, N, O, Q for one setplay. Returns whether it looked at the profile (the
// places of players), as SetplayChecker::read_profile() does for check_each().
bool check_agent_rules(const Setplay& setplay, const FieldProfile& profile, Target target,
                       std::optional<Vec2> ball, Diagnostics& out);

// P: a file whose setplays read as different profiles (docs/profiles.md's inference, one
// setplay at a time). Only with a target.
void check_profile_mix(const Document& document, Target target, Diagnostics& out);

// The profile one setplay's coordinates fit (infer_profile of it alone); nullptr when it
// writes no literal point, and so fits any.
const FieldProfile* setplay_profile(const Setplay& setplay);

}  // namespace setplay::detail
