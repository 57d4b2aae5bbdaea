// Where helios-base puts its players, measured in rcssserver (libs/preview/data/
// helios_places.json, docs/calibration.md): for its player number and the ball, at our set
// piece and in play. The preview's helios opponents go there.
#pragma once

#include <cstdint>
#include <optional>

#include "setplay/core/vocabulary.hpp"

namespace setplay::preview {

enum class HeliosSituation { set_piece, play_on };

// The place of helios-base's player `number` (1..11, rcssserver's: connected keeper first,
// then in the scenario's order) for the ball at `ball`, interpolated between the grid's
// measured points, on rcssserver's 105 x 68 m field with us attacking +x; nullopt for a
// number not measured or a ball where it is always at the ball.
std::optional<Vec2> helios_place(HeliosSituation situation, std::uint32_t number, Vec2 ball);

}  // namespace setplay::preview
