// Points, regions and numbers of a setplay resolved to metres, once, for everything that
// places things on a field: the executor's conditions, the preview's skills. What a
// point refers to (the ball, a player, a parameter) comes from a PlaceContext.
#pragma once

#include <optional>
#include <string_view>

#include "setplay/geometry.hpp"
#include "setplay/model.hpp"
#include "setplay/vocabulary.hpp"

namespace setplay {

// A value for a setplay parameter: (integer|decimal) number, (ptVar) point, (regVar) region.
struct ParameterValue {
  enum class Kind : std::uint8_t { number, point, region } kind = Kind::number;
  double number = 0;
  Vec2 point;
  std::optional<Region> region;  // for Kind::region, in the model's own form
};

// What the points of a setplay refer to at this moment.
class PlaceContext {
 public:
  virtual ~PlaceContext() = default;
  virtual const FieldProfile& field() const = 0;
  virtual Vec2 ball_position() const = 0;
  // The position of a player (a role as the context binds it); nullopt if unknown.
  virtual std::optional<Vec2> player_position(const PlayerRef& player) const = 0;
  // The value given to a parameter; nullptr if none.
  virtual const ParameterValue* parameter(std::string_view name) const = 0;
};

// Unknown parameters resolve to 0 (numbers), the ball (points) or nothing (regions);
// a player who is not there stands at the ball.
double resolve_number(const Number& number, const PlaceContext& context);
Vec2 resolve_point(const Point& point, const PlaceContext& context);
Shape resolve_region(const Region& region, const PlaceContext& context);

}  // namespace setplay
