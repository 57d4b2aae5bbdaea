// Core's resolution of points and regions: the strict mode figures and the editor use
// (unknown stays unknown), beside the lenient one of the executor (defaults).
#include <gtest/gtest.h>

#include <map>
#include <string>

#include "setplay/core/resolve.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

// A field, maybe a ball, some placed roles and some parameter values.
class TestPlaces final : public PlaceContext {
 public:
  explicit TestPlaces(std::string_view profile = "rcss2d") : field_(*find_profile(profile)) {}
  const FieldProfile& field() const override { return field_; }
  Vec2 ball_position() const override { return ball.value_or(Vec2{-1, -1}); }
  bool knows_ball() const override { return ball.has_value(); }
  std::optional<Vec2> player_position(const PlayerRef& player) const override {
    const auto found = roles.find(player.role);
    if (!player.is_role() || found == roles.end()) return std::nullopt;
    return found->second;
  }
  const ParameterValue* parameter(std::string_view name) const override {
    const auto found = parameters.find(std::string(name));
    return found == parameters.end() ? nullptr : &found->second;
  }

  std::optional<Vec2> ball;
  std::map<std::string, Vec2> roles;
  std::map<std::string, ParameterValue> parameters;

 private:
  const FieldProfile& field_;
};

// The region of `(at a REGION)` in a one-step setplay; `extra` are more participants.
Setplay setplay_with(std::string_view region, std::string_view extra = "") {
  const std::string text = "(setplay :name t :invertible false :players (list (playerRole :roleName a) "
                           "(playerRole :roleName b)) :steps (seq (step :id 0 :waitTime 0 :abortTime 0 "
                           ":participants (list (at a " + std::string(region) + ") " + std::string(extra) +
                           ") :leadPlayer a)))";
  ParseResult parsed = parse(text);
  EXPECT_FALSE(has_errors(parsed.diagnostics)) << text;
  if (parsed.document.setplays.empty()) return {};
  return std::move(parsed.document.setplays.front());
}

Region region_of(std::string_view text) {
  Setplay setplay = setplay_with(text);
  if (setplay.steps.empty() || !setplay.steps[0].participants[0].at) return {};
  return *setplay.steps[0].participants[0].at;
}

Point point_of(std::string_view text) {
  const Region region = region_of(text);
  const auto* point = std::get_if<Point>(&region.value);
  EXPECT_NE(point, nullptr) << text;
  return point ? *point : Point{};
}

ParameterValue number_value(double v) {
  ParameterValue value;
  value.number = v;
  return value;
}

ParameterValue point_value(Vec2 p) {
  ParameterValue value;
  value.kind = ParameterValue::Kind::point;
  value.point = p;
  return value;
}

TEST(ResolveStrict, LiteralPointsAndOffsets) {
  TestPlaces places;
  EXPECT_EQ(resolve_point_strict(point_of("(pt :x 3 :y -4)"), places), (Vec2{3, -4}));
  places.roles["b"] = {10, 5};
  EXPECT_EQ(resolve_point_strict(point_of("(ptRel :x 1 :y -2 :pt (pt :player b))"), places), (Vec2{11, 3}));
  EXPECT_EQ(resolve_point_strict(point_of("(ptVar :name V :value (pt :x 7 :y 8))"), places), (Vec2{7, 8}));
  EXPECT_EQ(resolve_point_strict(point_of("(- (pt :x 7 :y 8) (pt :x 1 :y 1))"), places), (Vec2{6, 7}));
  EXPECT_EQ(resolve_point_strict(point_of("(* (pt :x 2 :y 3) (pt :x 4 :y 5))"), places), (Vec2{8, 15}));
  EXPECT_EQ(resolve_point_strict(point_of("(/ (pt :x 8 :y 9) (pt :x 2 :y 3))"), places), (Vec2{4, 3}));
}

TEST(ResolveStrict, AParameterWithoutValueIsUnknownNotADefault) {
  TestPlaces places;
  places.ball = Vec2{5, 5};
  const Point by_number = point_of("(pt :x Far :y 2)");
  EXPECT_EQ(resolve_point_strict(by_number, places), std::nullopt);
  EXPECT_EQ(resolve_point(by_number, places), (Vec2{0, 2}));  // lenient: 0
  const Point by_name = point_of("(ptVar :name Spot)");
  EXPECT_EQ(resolve_point_strict(by_name, places), std::nullopt);
  EXPECT_EQ(resolve_point(by_name, places), (Vec2{5, 5}));  // lenient: the ball
  const Region region = region_of("(regVar :name Zone)");
  EXPECT_EQ(resolve_region_strict(region, places), std::nullopt);
  EXPECT_EQ(resolve_region(region, places).kind, Shape::Kind::nothing);
  // With values they resolve, of the right kind only.
  places.parameters["Far"] = number_value(30);
  EXPECT_EQ(resolve_point_strict(by_number, places), (Vec2{30, 2}));
  places.parameters["Spot"] = number_value(1);
  EXPECT_EQ(resolve_point_strict(by_name, places), std::nullopt);
  places.parameters["Spot"] = point_value({-3, 4});
  EXPECT_EQ(resolve_point_strict(by_name, places), (Vec2{-3, 4}));
  places.parameters["Zone"] = point_value({1, 1});
  const auto zone = resolve_region_strict(region, places);
  ASSERT_TRUE(zone);
  EXPECT_EQ(zone->kind, Shape::Kind::point);
  EXPECT_EQ(zone->point, (Vec2{1, 1}));
  // A region parameter given a region; a point variable given that region: its centre.
  ParameterValue box;
  box.kind = ParameterValue::Kind::region;
  box.region = region_of("(rec :points (list (pt :x 0 :y 0) (pt :x 4 :y 2)))");
  places.parameters["Zone"] = box;
  places.parameters["Spot"] = box;
  ASSERT_TRUE(resolve_region_strict(region, places));
  EXPECT_EQ(resolve_region_strict(region, places)->polygon.size(), 4u);
  EXPECT_EQ(resolve_point_strict(by_name, places), (Vec2{2, 1}));
}

TEST(ResolveStrict, AnUnplacedPlayerAndAnUnknownBallAreUnknown) {
  TestPlaces places;
  const Point player = point_of("(pt :player b)");
  const Point ball = point_of("(pt ball)");
  EXPECT_EQ(resolve_point_strict(player, places), std::nullopt);
  EXPECT_EQ(resolve_point_strict(ball, places), std::nullopt);
  // Lenient: the player stands at the ball, and the ball is wherever the context says.
  EXPECT_EQ(resolve_point(player, places), (Vec2{-1, -1}));
  EXPECT_EQ(resolve_point(ball, places), (Vec2{-1, -1}));
  // Unknown spreads: an offset from it, arithmetic with it, a region built on it.
  EXPECT_EQ(resolve_point_strict(point_of("(ptRel :x 1 :y 1 :pt (pt :player b))"), places), std::nullopt);
  EXPECT_EQ(resolve_point_strict(point_of("(+ (pt :player b) (pt :x 1 :y 1))"), places), std::nullopt);
  EXPECT_EQ(resolve_region_strict(region_of("(triang :points (list (pt :x 0 :y 0) (pt :player b) (pt :x 1 :y 0)))"), places),
            std::nullopt);
  EXPECT_EQ(resolve_region_strict(region_of("(arc :center (pt ball) :radius_small 0 :radius_large 1 :angle_begin 0 :angle_span 90)"),
                                  places),
            std::nullopt);
  places.roles["b"] = {2, 3};
  places.ball = Vec2{9, 9};
  EXPECT_EQ(resolve_point_strict(player, places), (Vec2{2, 3}));
  EXPECT_EQ(resolve_point_strict(ball, places), (Vec2{9, 9}));
}

TEST(ResolveStrict, DivisionByAZeroComponentIsUnknown) {
  TestPlaces places;
  const Point divided = point_of("(/ (pt :x 8 :y 9) (pt :x 0 :y 3))");
  EXPECT_EQ(resolve_point_strict(divided, places), std::nullopt);
  EXPECT_EQ(resolve_point(divided, places), (Vec2{8, 3}));  // lenient: that component stays
}

TEST(ResolveStrict, NamedRegionsAndTheirAliases) {
  for (const FieldProfile& profile : field_profiles()) {
    TestPlaces places(profile.name);
    for (const NamedRegionGeometry& named : profile.named_regions) {
      const auto shape = resolve_region_strict(region_of("(regNamed :name " + std::string(named.name) + ")"), places);
      ASSERT_TRUE(shape) << profile.name << " " << named.name;
      EXPECT_EQ(shape->kind, named.outside ? Shape::Kind::outside : Shape::Kind::polygon);
      EXPECT_EQ(shape->polygon, named.polygon);
      // `outside` has no one centre; every other region has its own.
      EXPECT_EQ(shape_centre(*shape).has_value(), !named.outside) << named.name;
    }
    for (const RegionAlias& alias : profile.aliases) {
      const auto shape = resolve_region_strict(region_of("(regNamed :name " + std::string(alias.alias) + ")"), places);
      ASSERT_TRUE(shape) << alias.alias;
      EXPECT_EQ(shape->polygon, find_named_region(profile, alias.canonical)->polygon) << alias.alias;
    }
    const Region unknown = region_of("(regNamed :name no_such_place)");
    EXPECT_EQ(resolve_region_strict(unknown, places), std::nullopt);
    EXPECT_EQ(resolve_region(unknown, places).kind, Shape::Kind::nothing);
  }
}

TEST(ResolveStrict, OutlinesAndTheirOrder) {
  TestPlaces places;
  // A rectangle is counter-clockwise from its lowest corner whichever corner comes first;
  // its written corners, in order, are what resolve_region_points gives (the handles).
  for (const char* text : {"(rec :points (list (pt :x 30 :y 30) (pt :x 20 :y 20)))",
                           "(rec :points (list (pt :x 20 :y 30) (pt :x 30 :y 20)))"}) {
    const Region region = region_of(text);
    const auto rect = resolve_region_strict(region, places);
    ASSERT_TRUE(rect) << text;
    EXPECT_EQ(rect->kind, Shape::Kind::polygon);
    const std::vector<Vec2> ccw{{20, 20}, {30, 20}, {30, 30}, {20, 30}};
    EXPECT_EQ(rect->polygon, ccw) << text;
    EXPECT_EQ(rect->polygon, resolve_region(region, places).polygon);
    EXPECT_EQ(shape_centre(*rect), (Vec2{25, 25}));
    const auto corners = resolve_region_points(region, places);
    ASSERT_EQ(corners.size(), 2u);
    EXPECT_EQ(corners[0]->x, std::get<PointXY>(std::get<Rectangle>(region.value).points[0].value).x.value);
  }
  // A triangle keeps the order of its vertices.
  const Region triangle = region_of("(triang :points (list (pt :x 0 :y 0) (pt :x 0 :y 6) (pt :x 3 :y 0)))");
  const auto tri = resolve_region_strict(triangle, places);
  ASSERT_TRUE(tri);
  EXPECT_EQ(tri->polygon, (std::vector<Vec2>{{0, 0}, {0, 6}, {3, 0}}));
  EXPECT_EQ(resolve_region_points(triangle, places).size(), 3u);
  EXPECT_EQ(shape_centre(*tri), (Vec2{1, 2}));
  // An arc: its numbers; a sector's centre is halfway out at its middle angle, a whole
  // disc's is its centre.
  const Region sector = region_of("(arc :center (pt :x 10 :y 0) :radius_small 2 :radius_large 4 :angle_begin 0 :angle_span 180)");
  const auto arc = resolve_region_strict(sector, places);
  ASSERT_TRUE(arc);
  EXPECT_EQ(arc->kind, Shape::Kind::arc);
  EXPECT_EQ(arc->point, (Vec2{10, 0}));
  EXPECT_EQ(arc->radius_large, 4);
  EXPECT_NEAR(shape_centre(*arc)->x, 10, 1e-9);
  EXPECT_NEAR(shape_centre(*arc)->y, 3, 1e-9);
  EXPECT_EQ(resolve_region_points(sector, places), (std::vector<std::optional<Vec2>>{Vec2{10, 0}}));
  const auto disc = resolve_region_strict(
      region_of("(arc :center (pt :x 30 :y -10) :radius_small 0 :radius_large 4 :angle_begin 0 :angle_span 360)"), places);
  EXPECT_EQ(shape_centre(*disc), (Vec2{30, -10}));
  // A point region, and a variable holding a region.
  const auto point = resolve_region_strict(region_of("(pt :x 1 :y 2)"), places);
  ASSERT_TRUE(point);
  EXPECT_EQ(point->kind, Shape::Kind::point);
  EXPECT_EQ(shape_centre(*point), (Vec2{1, 2}));
  const Region held = region_of("(regVar :name R :value (triang :points (list (pt :x 0 :y 0) (pt :x 0 :y 6) (pt :x 3 :y 0))))");
  EXPECT_EQ(resolve_region_strict(held, places)->polygon, tri->polygon);
  EXPECT_EQ(resolve_region_points(held, places).size(), 3u);
  EXPECT_TRUE(resolve_region_points(region_of("(regNamed :name field)"), places).empty());
}

TEST(EditorStepGeometry, PlacesCarryOverAndFollowEarlierParticipants) {
  const std::string text = R"((setplay :name g :invertible false
    :players (list (playerRole :roleName a) (playerRole :roleName b) (playerRole :roleName c))
    :steps (seq
      (step :id 0 :waitTime 0 :abortTime 0
        :participants (list (at a (pt :x 10 :y 0)) (at b (ptRel :x 0 :y 5 :pt (pt :player a))) (at c (pt :player z)))
        :leadPlayer a
        :transitions (list (nextStep :id 1 :condition (bpos :region (regNamed :name their_penalty_box))
          :directives (list (do :players (list a) :actions (list (pos :region (rec :points (list (pt :x 1 :y 1) (pt :x 3 :y 3)))))))))) 
      (step :id 1 :waitTime 0 :abortTime 0
        :participants (list a (at b (pt ball)))
        :leadPlayer a))))";
  ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  const Setplay& setplay = parsed.document.setplays.front();
  const auto steps = editor_step_geometry(setplay, *find_profile("rcss2d"), std::nullopt);
  ASSERT_EQ(steps.size(), 2u);
  EXPECT_EQ(steps[0].participants, (std::vector<std::optional<Vec2>>{Vec2{10, 0}, Vec2{10, 5}, std::nullopt}));
  // Three places, then the transition's condition, then the action's rectangle.
  ASSERT_EQ(steps[0].regions.size(), 5u);
  const auto& transition = setplay.steps[0].transitions[0];
  EXPECT_EQ(steps[0].regions[3].at, (*transition.condition).region.value()->span.begin);
  EXPECT_EQ(steps[0].regions[0].path, "participants/0/at");
  EXPECT_EQ(steps[0].regions[3].path, "transitions/0/condition/region");
  EXPECT_EQ(steps[0].regions[4].path, "transitions/0/directives/0/actions/0/region");
  EXPECT_EQ(steps[0].regions[2].shape, std::nullopt);
  EXPECT_EQ(steps[0].regions[4].points.size(), 2u);
  // Step 1: a keeps its place, b's ball is unknown until the editor has a ball.
  EXPECT_EQ(steps[1].participants, (std::vector<std::optional<Vec2>>{Vec2{10, 0}, Vec2{10, 5}}));
  const auto with_ball = editor_step_geometry(setplay, *find_profile("rcss2d"), Vec2{-4, 2});
  EXPECT_EQ(with_ball[1].participants[1], (Vec2{-4, 2}));
}

}  // namespace
}  // namespace setplay
