// Turns a generated setplay into one the validator finds no error in, keeping everything
// else the generator chose (regions, conditions, actions, comments): for property tests
// of what runs after validation (the export), which an invalid model never reaches.
#pragma once

#include "setplay/core/model.hpp"

namespace setplay::testgen {

// Repairs, in place: no step 0 (ids shifted), opponents taking part, leading or given
// directives (dropped), a player twice in a step, a lead that is not a participant,
// waitTime above abortTime, arc radii and spans out of order, ppos :min above :max.
void make_valid(Setplay& setplay);

}  // namespace setplay::testgen
