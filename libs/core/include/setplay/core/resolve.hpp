// Points, regions and numbers of a setplay resolved to metres, once, for everything that
// places things on a field: the executor's conditions, the preview's skills, render's
// figures and the browser's field (through the server). What a point refers to (the
// ball, a player, a parameter) comes from a PlaceContext.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/core/geometry.hpp"
#include "setplay/core/model.hpp"
#include "setplay/core/vocabulary.hpp"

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
  // False when the ball's place is unknown (a drawing without a trace): the strict
  // functions then leave `(pt ball)` unknown; the others use ball_position() anyway.
  virtual bool knows_ball() const { return true; }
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

// Strict: nullopt where the value depends on something unknown instead of a default: a
// parameter without a value (or of another kind), a player the context cannot place,
// the ball when !knows_ball(), a named region the field lacks (aliases resolve to their
// region), a division by a zero component, a rectangle without two corners. For figures
// and editors, which leave out what they cannot know.
std::optional<double> resolve_number_strict(const Number& number, const PlaceContext& context);
std::optional<Vec2> resolve_point_strict(const Point& point, const PlaceContext& context);
std::optional<Shape> resolve_region_strict(const Region& region, const PlaceContext& context);

// Where a drawing puts a player sent to the shape: centre(), or nullopt for `outside`
// (no one point: it depends on where the player comes from) and for an empty shape.
std::optional<Vec2> shape_centre(const Shape& shape);

// The points a region is written with, resolved strictly in the order written: a
// rectangle's two corners, a triangle's three vertices, an arc's centre (a variable's
// value's); empty for other regions. Editors put their handles there.
std::vector<std::optional<Vec2>> resolve_region_points(const Region& region, const PlaceContext& context);

// ---------------------------------------------------------------- the editor's field
// A region of a step: where its text begins (Region::span) and its JSON path below the
// step in the model's JSON form (docs/json.md), e.g. "participants/0/at" or
// "transitions/1/directives/0/actions/0/region".
struct PlacedRegion {
  std::uint32_t at = 0;
  std::string path;
  std::optional<Shape> shape;                // strict; nullopt: unknown
  std::vector<std::optional<Vec2>> points;   // resolve_region_points
};

struct StepGeometry {
  std::vector<std::optional<Vec2>> participants;  // by participant index; nullopt: unknown
  // Every region the step writes (participants' places, the step's and its transitions'
  // conditions, the actions), outermost only, in that order.
  std::vector<PlacedRegion> regions;
};

// What the browser's field view draws, by step in file order (docs/api.md, "The
// field's geometry"): each participant stands at the shape_centre() of its `at`,
// resolved with the places given before it (earlier participants of the step, earlier
// steps in file order); one without `at` keeps its place of the nearest earlier step. The regions are resolved
// with the step's final places. `ball`: the scenario's ball, if the editor has one.
std::vector<StepGeometry> editor_step_geometry(const Setplay& setplay, const FieldProfile& field,
                                               std::optional<Vec2> ball);

}  // namespace setplay
