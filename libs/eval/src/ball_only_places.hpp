// A PlaceContext that knows only the field and the ball: points that name players or
// parameters resolve to the ball (libs/eval/ places things before any player moves).
#pragma once

#include <optional>
#include <string_view>

#include "setplay/core/resolve.hpp"

namespace setplay::eval {

class BallOnlyPlaces final : public PlaceContext {
 public:
  BallOnlyPlaces(const FieldProfile& field, Vec2 ball) : field_(field), ball_(ball) {}
  const FieldProfile& field() const override { return field_; }
  Vec2 ball_position() const override { return ball_; }
  std::optional<Vec2> player_position(const PlayerRef&) const override { return std::nullopt; }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }

 private:
  const FieldProfile& field_;
  Vec2 ball_;
};

}  // namespace setplay::eval
