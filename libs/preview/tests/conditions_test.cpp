// Conditions evaluated on the simulated world, with real region geometry.
#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

constexpr OpponentBehaviour kStatic = OpponentBehaviour::static_;

struct RegionCase {
  const char* region;
  Vec2 inside, outside;
};

class BallPosition : public ::testing::TestWithParam<RegionCase> {};

TEST_P(BallPosition, FollowsTheRegionsGeometry) {
  const RegionCase& c = GetParam();
  for (const auto& [where, expected] : {std::pair{c.inside, true}, std::pair{c.outside, false}}) {
    Harness h(scenario_with({{7, -50, -30}}, {}, where));
    EXPECT_EQ(h.holds(std::string("(bpos :region ") + c.region + ")"), expected)
        << c.region << " at (" << where.x << ", " << where.y << ")";
  }
}

INSTANTIATE_TEST_SUITE_P(
    Regions, BallPosition,
    ::testing::Values(
        RegionCase{"(pt :x 10 :y 10)", {10.5, 10}, {12, 10}},
        RegionCase{"(rec :points (list (pt :x 20 :y 0) (pt :x 10 :y 10)))", {15, 5}, {15, 11}},
        RegionCase{"(triang :points (list (pt :x 0 :y 0) (pt :x 10 :y 0) (pt :x 0 :y 10)))", {2, 2}, {6, 6}},
        RegionCase{"(arc :center (pt :x 0 :y 0) :radius_small 5 :radius_large 10 :angle_begin 0 :angle_span 90)",
                   {5, 5}, {-5, 5}},
        RegionCase{"(arc :center (pt :x 0 :y 0) :radius_small 5 :radius_large 10 :angle_begin 0 :angle_span 90)",
                   {5, 5}, {2, 2}},
        RegionCase{"(arc :center (pt :x 0 :y 0) :radius_small 0 :radius_large 10 :angle_begin 350 :angle_span 20)",
                   {8, 0.5}, {8, 3}},
        RegionCase{"(arc :center (pt :x 0 :y 0) :radius_small 0 :radius_large 10 :angle_begin 90 :angle_span -90)",
                   {3, 3}, {-3, 3}},
        RegionCase{"(regNamed :name their_penalty_box)", {45, 0}, {30, 0}},
        RegionCase{"(regNamed :name our_middle_field)", {-10, 5}, {10, 5}},
        RegionCase{"(ptRel :x 2 :y 0 :pt (pt :player (player :team our :number 7)))", {-48, -30}, {-45, -30}},
        RegionCase{"(+ (pt :x 1 :y 2) (pt :x 3 :y 4))", {4, 6}, {1, 2}}));

TEST(Conditions, OutsideIsTheComplementOfTheField) {
  Harness in(scenario_with({{7, 0, 0}}, {}, {10, 10}));
  EXPECT_FALSE(in.holds("(bpos :region (regNamed :name outside))"));
  Harness out(scenario_with({{7, 0, 0}}, {}, {53.5, 10}));
  EXPECT_TRUE(out.holds("(bpos :region (regNamed :name outside))"));
}

TEST(Conditions, PlayerPositionCountsWithMinAndMax) {
  Harness h(scenario_with({{2, 10, 10}, {3, 12, 12}, {4, -30, 0}}, {{5, 11, 11, kStatic}}, {0, 0}));
  const std::string region = " :region (rec :points (list (pt :x 5 :y 5) (pt :x 15 :y 15)))";
  const std::string all = "(list (player :team our :number 2) (player :team our :number 3) (player :team our :number 4))";
  EXPECT_FALSE(h.holds("(ppos :players " + all + region + ")"));  // default: all listed
  EXPECT_TRUE(h.holds("(ppos :players " + all + " :min 2" + region + ")"));
  EXPECT_FALSE(h.holds("(ppos :players " + all + " :min 3" + region + ")"));
  EXPECT_FALSE(h.holds("(ppos :players " + all + " :min 1 :max 1" + region + ")"));
  EXPECT_TRUE(h.holds("(ppos :players (list (player :team our :number 2) (player :team our :number 3))" + region + ")"));
  EXPECT_TRUE(h.holds("(ppos :players (player :team opp :number 0)" + region + ")"));  // wildcard: at least one
  EXPECT_TRUE(h.holds("(ppos :players (player :team our :number 0) :min 2 :max 2" + region + ")"));
}

TEST(Conditions, BallOwnerIsTheClosestWithinReach) {
  Harness h(scenario_with({{2, 0, 0}, {3, 0.9, 0}}, {{5, 0.5, 0.5, kStatic}}, {0.3, 0}));
  EXPECT_TRUE(h.holds("(bowner :players (player :team our :number 2))"));
  EXPECT_FALSE(h.holds("(bowner :players (player :team our :number 3))"));
  EXPECT_FALSE(h.holds("(bowner :players (player :team opp :number 0))"));
  Harness far(scenario_with({{2, 0, 0}}, {}, {2, 0}));
  EXPECT_FALSE(far.holds("(bowner :players (player :team our :number 2))"));
}

TEST(Conditions, CanPassNeedsRangeAndAFreeLane) {
  const std::string pass = "(canPassPl :from (player :team our :number 2) :to (player :team our :number 3))";
  Harness open(scenario_with({{2, 0, 0}, {3, 20, 0}}, {{5, 10, 15, kStatic}}, {0.3, 0}));
  EXPECT_TRUE(open.holds(pass));
  Harness blocked(scenario_with({{2, 0, 0}, {3, 20, 0}}, {{5, 10, 1.5, kStatic}}, {0.3, 0}));
  EXPECT_FALSE(blocked.holds(pass));
  Harness far(scenario_with({{2, 0, 0}, {3, 40, 0}}, {}, {0.3, 0}));  // beyond 35 m
  EXPECT_FALSE(far.holds(pass));
  Harness region(scenario_with({{2, 0, 0}}, {{5, 10, 1, kStatic}}, {0.3, 0}));
  EXPECT_TRUE(region.holds("(canPassReg :from (player :team our :number 2) :to (pt :x 0 :y 20))"));
  EXPECT_FALSE(region.holds("(canPassReg :from (player :team our :number 2) :to (pt :x 20 :y 0))"));
}

TEST(Conditions, CanShootNeedsRangeAndAnOpenPartOfTheGoal) {
  const std::string shoot = "(canShoot :players (player :team our :number 9))";
  Harness open(scenario_with({{9, 38, 0}}, {{1, 52, -3, kStatic}}, {38.3, 0}));
  EXPECT_TRUE(open.holds(shoot));
  Harness far(scenario_with({{9, -10, 0}}, {}, {-9.7, 0}));
  EXPECT_FALSE(far.holds(shoot));
  // A wall across the goal mouth closes every line.
  std::vector<ScenarioOpponent> wall;
  for (std::uint32_t n = 1; n <= 7; ++n) wall.push_back({n, 48, -6.0 + 2.0 * (n - 1), kStatic});
  Harness closed(scenario_with({{9, 38, 0}}, wall, {38.3, 0}));
  EXPECT_FALSE(closed.holds(shoot));
}

TEST(Conditions, PlayModeTurnsToPlayOnWithTheKick) {
  Scenario s = scenario_with({{2, 0, 0}}, {}, {0.3, 0});
  s.play_mode = "fk_our";
  Harness h(s);
  EXPECT_TRUE(h.holds("(playm fk_our)"));
  h.give(2, "(bto :region (pt :x 15 :y 0))");
  h.advance(1);
  EXPECT_TRUE(h.holds("(playm play_on)"));
  EXPECT_FALSE(h.holds("(playm fk_our)"));
}

TEST(Conditions, BallOutChangesThePlayMode) {
  Harness h(scenario_with({{2, 0, 30}}, {}, {0, 33.5}));
  h.give(2, "(bto :region (pt :x 0 :y 40) :type fast)");
  h.advance(25);
  EXPECT_EQ(h.count_events("ball_out"), 1);
  EXPECT_TRUE(h.holds("(playm ki_opp)"));
}

TEST(Conditions, TimeAndScoreComparisons) {
  Scenario s = scenario_with({{2, 0, 0}}, {}, {10, 10});
  s.our_goals = 2;
  s.opp_goals = 1;
  Harness h(s);
  EXPECT_TRUE(h.holds("(our_goals == 2)"));
  EXPECT_TRUE(h.holds("(opp_goals < 2)"));
  EXPECT_TRUE(h.holds("(goal_diff > 0)"));
  EXPECT_FALSE(h.holds("(time > 3)"));
  h.advance(4);
  EXPECT_TRUE(h.holds("(time > 3)"));
  EXPECT_TRUE(h.holds("(time >= 4)"));
  EXPECT_TRUE(h.holds("(time != 5)"));
  EXPECT_FALSE(h.holds("(time <= 3)"));
}

TEST(Conditions, LogicCombinesTheRest) {
  Harness h(scenario_with({{2, 0, 0}}, {}, {10, 10}));
  EXPECT_TRUE(h.holds("(true)"));
  EXPECT_FALSE(h.holds("(false)"));
  EXPECT_TRUE(h.holds("(and (true) (not (false)))"));
  EXPECT_FALSE(h.holds("(and (true) (false))"));
  EXPECT_TRUE(h.holds("(or (false) (true))"));
  EXPECT_FALSE(h.holds("(or (false) (false))"));
}

TEST(Conditions, NearOffsideLineUsesTheSecondLastOpponent) {
  Harness h(scenario_with({{9, 29, 0}, {10, 20, 0}}, {{1, 50, 0, kStatic}, {4, 30, 5, kStatic}, {5, 10, 0, kStatic}}, {0, 0}));
  EXPECT_DOUBLE_EQ(h.sim().offside_line_x(), 30);
  EXPECT_TRUE(h.holds("(nearOffsideLine :players (player :team our :number 9))"));
  EXPECT_FALSE(h.holds("(nearOffsideLine :players (player :team our :number 10))"));
}

TEST(Conditions, ParametersComeFromTheScenario) {
  Scenario s = scenario_with({{2, 0, 0}}, {}, {20, 5});
  ParameterValue target;
  target.kind = ParameterValue::Kind::region;
  auto xy = [](double x, double y) {
    PointXY v;
    v.x.value = x;
    v.y.value = y;
    Point p;
    p.value = v;
    return p;
  };
  Rectangle box;
  box.points = {xy(18, 0), xy(22, 10)};
  Region region;
  region.value = box;
  target.region = region;
  s.parameters["Target"] = target;
  ParameterValue spot;
  spot.kind = ParameterValue::Kind::point;
  spot.point = {20, 5};
  s.parameters["Spot"] = spot;
  ParameterValue width;
  width.number = 20;
  s.parameters["X"] = width;
  Harness h(s);
  EXPECT_TRUE(h.holds("(bpos :region (regVar :name Target))"));
  EXPECT_TRUE(h.holds("(bpos :region (ptVar :name Spot))"));
  EXPECT_TRUE(h.holds("(bpos :region (pt :x X :y 5))"));
  EXPECT_FALSE(h.holds("(bpos :region (pt :x X :y -5))"));
}

TEST(Conditions, ExtensionConditionsAreFalseAndReported) {
  Harness h(scenario_with({{2, 0, 0}}, {}, {10, 10}));
  EXPECT_FALSE(h.holds("(teamMood :players (player :team our :number 2))"));
  EXPECT_EQ(h.count_events("unsupported_condition"), 1);
}

}  // namespace
}  // namespace setplay::preview
