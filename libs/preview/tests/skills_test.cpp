// Every action kind does something measurable in the world.
#include <cmath>

#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

constexpr OpponentBehaviour kStatic = OpponentBehaviour::static_;

// The table of skills is keyed by the kind; a kind added to the vocabulary without a skill
// fails here (one after `extension`, which the table's own static_assert cannot see).
TEST(Skills, EveryActionKindOfTheVocabularyHasASkill) {
  EXPECT_EQ(action_shapes().size() + 1, kActionKindCount) << "ActionKind::extension must stay the last kind";
  for (const ActionShape& shape : action_shapes()) EXPECT_NE(skill_for(shape.kind), nullptr) << shape.name;
  EXPECT_NE(skill_for(ActionKind::extension), nullptr);
  EXPECT_EQ(skill_for(static_cast<ActionKind>(kActionKindCount)), nullptr);
}

TEST(Skills, PosWalksToThePointAndStops) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {30, 30}));
  h.give(7, "(pos :region (pt :x 10 :y -5))");
  h.advance(30);
  EXPECT_NEAR(h.our(7).position.x, 10, 0.3);
  EXPECT_NEAR(h.our(7).position.y, -5, 0.3);
  EXPECT_TRUE(h.our(7).state.done);
}

TEST(Skills, PosToARectangleGoesToItsCentre) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {30, 30}));
  h.give(7, "(pos :region (rec :points (list (pt :x 10 :y 10) (pt :x 20 :y 20))))");
  h.advance(40);
  EXPECT_NEAR(h.our(7).position.x, 15, 0.3);
  EXPECT_NEAR(h.our(7).position.y, 15, 0.3);
}

TEST(Skills, PassToAPlayerGetsTheBallToHim) {
  // Two of theirs stand deep so that 9 is onside: the pass runs into him (docs/preview.md, Offside).
  Harness h(scenario_with({{7, 0, 0}, {9, 20, 0}}, {{1, 50, 30}, {2, 50, -30}}, {0.3, 0}));
  h.give(7, "(bto :players (list (player :team our :number 9)))");
  h.give(9, "(receiveBall)");
  h.advance(1);
  EXPECT_EQ(h.count_events("pass"), 1);
  EXPECT_GT(h.sim().ball_velocity().x, 5);
  h.advance(40);
  EXPECT_EQ(h.sim().ball_owner(), &h.our(9));
  EXPECT_EQ(h.sim().play_mode(), PlayMode::play_on);
}

// As rcssserver: a pass that runs into a receiver standing offside (here beyond the ball
// with nobody of theirs behind him) is called at that touch, before he can play it.
TEST(Skills, APassIntoAnOffsideReceiverIsCalledAtTheTouch) {
  Harness h(scenario_with({{7, 0, 0}, {9, 20, 0}}, {}, {0.3, 0}));
  h.give(7, "(bto :players (list (player :team our :number 9)))");
  h.give(9, "(receiveBall)");
  h.advance(40);
  EXPECT_EQ(h.count_events("offside"), 1);
  EXPECT_EQ(h.sim().play_mode(), PlayMode::fk_opp);
}

TEST(Skills, FastPassesAreFasterThanSlowOnes) {
  double speeds[2];
  int i = 0;
  for (const char* type : {"slow", "fast"}) {
    Harness h(scenario_with({{7, 0, 0}, {9, 20, 0}}, {}, {0.3, 0}));
    h.give(7, std::string("(bto :players (list (player :team our :number 9)) :type ") + type + ")");
    h.advance(1);
    speeds[i++] = h.sim().ball_velocity().x;
  }
  EXPECT_LT(speeds[0], speeds[1]);
}

TEST(Skills, PassToARegionSendsTheBallThere) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {0.3, 0}));
  h.give(7, "(bto :region (pt :x 0 :y 15))");
  h.advance(60);
  EXPECT_NEAR(h.sim().ball().x, 0.3, 2.0);
  EXPECT_GT(h.sim().ball().y, 11);
}

TEST(Skills, DribbleCarriesTheBallIntoTheRegion) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {0.3, 0}));
  h.give(7, "(dribble :region (rec :points (list (pt :x 14 :y -2) (pt :x 18 :y 2))))");
  h.advance(40);
  EXPECT_GT(h.our(7).position.x, 13.5);
  EXPECT_LT(distance(h.sim().ball(), h.our(7).position), h.sim().profile().kickable_distance);
  EXPECT_TRUE(h.our(7).state.done);
}

TEST(Skills, ShootScoresIntoAnEmptyGoal) {
  Harness h(scenario_with({{9, 40, 5}}, {}, {40.3, 5}));
  h.give(9, "(shoot)");
  h.advance(30);
  EXPECT_EQ(h.count_events("shot"), 1);
  EXPECT_EQ(h.count_events("goal"), 1);
}

TEST(Skills, ShootAimsAwayFromTheKeeper) {
  Harness h(scenario_with({{9, 40, 0}}, {{1, 52, -2.5, kStatic}}, {40.3, 0}));
  h.give(9, "(shoot)");
  h.advance(1);
  EXPECT_GT(h.sim().ball_velocity().y, 0);  // towards the far side from the keeper
}

TEST(Skills, HoldKeepsTheBallAwayFromAnOpponent) {
  Harness h(scenario_with({{7, 0, 0}}, {{4, 1.5, 0, kStatic}}, {0.3, 0}));
  h.give(7, "(hold)");
  h.advance(5);
  EXPECT_EQ(h.sim().ball_owner(), &h.our(7));
  EXPECT_LT(h.sim().ball().x, h.our(7).position.x);  // shielded: on the far side
}

TEST(Skills, InterceptRunsToTheBallAndTrapsIt) {
  Harness h(scenario_with({{7, 10, 8}}, {}, {0, 0}));
  h.sim().refresh();
  h.give(7, "(intercept)");
  h.advance(30);
  EXPECT_EQ(h.sim().ball_owner(), &h.our(7));
  EXPECT_LT(length(h.sim().ball_velocity()), 10.6);
}

TEST(Skills, ReceiveBallStopsARollingBall) {
  Harness h(scenario_with({{7, 0, 0}, {9, 15, 1}}, {}, {0.3, 0}));
  h.give(7, "(bto :region (pt :x 25 :y 0) :type fast)");
  h.give(9, "(receiveBall)");
  h.advance(25);
  EXPECT_EQ(h.sim().ball_owner(), &h.our(9));
  EXPECT_LT(h.sim().ball().x, 17);
}

TEST(Skills, StopStandsStill) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {20, 20}));
  h.give(7, "(pos :region (pt :x 20 :y 0))");
  h.advance(3);
  h.give(7, "(stop)");
  const Vec2 before = h.our(7).position;
  h.advance(5);
  EXPECT_LT(distance(before, h.our(7).position), 1.1);  // at most one cycle of coasting
  EXPECT_LT(length(h.our(7).velocity), 1e-6);
}

TEST(Skills, MarkStandsBetweenTheOpponentAndOurGoal) {
  Harness h(scenario_with({{5, 0, 10}}, {{9, -20, 0, kStatic}}, {20, 20}));
  h.give(5, "(mark :players (list (player :team opp :number 9)))");
  h.advance(40);
  const Vec2 p = h.our(5).position;
  EXPECT_LT(p.x, -20);
  EXPECT_NEAR(p.y, 0, 0.5);
  EXPECT_LT(distance(p, {-20, 0}), 2.0);
}

TEST(Skills, MarkLineBlocksThePassingLane) {
  Harness h(scenario_with({{5, 0, 10}}, {{9, -20, -20, kStatic}}, {0, -20}));
  h.give(5, "(markl :players (list (player :team opp :number 9)))");
  h.advance(40);
  EXPECT_NEAR(h.our(5).position.y, -20, 0.5);
  EXPECT_LT(h.our(5).position.x, 0);
  EXPECT_GT(h.our(5).position.x, -20);
}

TEST(Skills, MarkLineWithARegionGuardsTheBallsWayToGoal) {
  Harness h(scenario_with({{5, 0, 10}}, {}, {0, 0}));
  h.give(5, "(markl :region (pt :x -30 :y 10))");
  h.advance(60);
  EXPECT_NEAR(h.our(5).position.y, 0, 0.5);
  EXPECT_NEAR(h.our(5).position.x, -30, 0.5);
}

TEST(Skills, MarkGoalStandsOnTheBallToGoalLine) {
  Harness h(scenario_with({{1, -40, 10}}, {}, {-30, -10}));
  h.give(1, "(markGoal)");
  h.advance(30);
  const Vec2 p = h.our(1).position;
  const Vec2 goal{-52.5, 0};
  EXPECT_LT(distance_to_segment(p, goal, h.sim().ball()), 0.3);
  EXPECT_LT(distance(p, goal), 6);
}

TEST(Skills, OlineHoldsTheLineOfTheRegion) {
  Harness h(scenario_with({{4, -30, 12}}, {}, {20, 0}));
  h.give(4, "(oline :region (rec :points (list (pt :x -20 :y -30) (pt :x -18 :y 30))))");
  h.advance(30);
  EXPECT_NEAR(h.our(4).position.x, -19, 0.3);
  EXPECT_NEAR(h.our(4).position.y, 12, 0.3);
}

TEST(Skills, ClearKicksTheBallFarUpfield) {
  Harness h(scenario_with({{4, -40, 0}}, {}, {-39.7, 0}));
  h.give(4, "(clear :region (regNamed :name their_middle_field))");
  h.advance(40);
  EXPECT_EQ(h.count_events("clear"), 1);
  EXPECT_GT(h.sim().ball().x, -10);
}

TEST(Skills, TackleTakesTheBallFromAnOpponent) {
  Harness h(scenario_with({{4, -3, 0}}, {{9, 0, 0, kStatic}}, {0.2, 0}));
  h.sim().refresh();
  ASSERT_EQ(h.sim().ball_owner(), &h.opp(9));
  h.give(4, "(tackle :players (list (player :team opp :number 9)))");
  h.advance(20);
  EXPECT_EQ(h.count_events("tackle"), 1);
  EXPECT_EQ(h.sim().ball_owner(), &h.our(4));
}

TEST(Skills, AttentionToTurnsTheHeading) {
  Harness h(scenario_with({{4, 0, 0}}, {}, {20, 20}));
  h.give(4, "(attentionTo :object (oppGoal))");
  h.advance(2);
  EXPECT_NEAR(h.our(4).heading, 0, 1e-6);
  h.give(4, "(attentionTo :object (ownGoal))");
  h.advance(2);
  EXPECT_NEAR(std::fabs(h.our(4).heading), 3.14159265, 1e-6);
}

TEST(Skills, MoveToOffSideLineStaysJustOnside) {
  Harness h(scenario_with({{9, 0, 0}}, {{2, 30, 5, kStatic}, {3, 25, -5, kStatic}, {1, 50, 0, kStatic}}, {0, 30}));
  h.give(9, "(moveToOffSideLine :y -12.5)");
  h.advance(40);
  EXPECT_NEAR(h.our(9).position.y, -12.5, 0.3);
  EXPECT_LT(h.our(9).position.x, 30);  // the second-last opponent's line
  EXPECT_GT(h.our(9).position.x, 28.5);
}

TEST(Skills, SeqPerformsItsActionsInOrder) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {30, 30}));
  h.give(7, "(seq (pos :region (pt :x 5 :y 0)) (pos :region (pt :x 5 :y 10)))");
  bool visited_first = false;
  for (int i = 0; i < 40; ++i) {
    h.advance(1);
    if (distance(h.our(7).position, {5, 0}) < 0.4) visited_first = true;
  }
  EXPECT_TRUE(visited_first);
  EXPECT_NEAR(h.our(7).position.y, 10, 0.3);
}

TEST(Skills, HtypeAndExtensionActionsAreReported) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {30, 30}));
  h.give(7, "(htype 3)");
  h.advance(2);
  EXPECT_EQ(h.count_events("htype"), 1);
  h.give(7, "(myTeamsSpecialMove)");
  h.advance(3);
  EXPECT_EQ(h.count_events("unsupported_action"), 1);  // once, not every cycle
  EXPECT_NE(h.lines.back().find("myTeamsSpecialMove"), std::string::npos);
}

TEST(Opponents, PressBallRunsToTheBallAndKeepsIt) {
  Harness h(scenario_with({{7, -30, 0}}, {{5, 10, 10, OpponentBehaviour::press_ball}}, {0, 0}));
  h.advance(30);
  EXPECT_EQ(h.sim().ball_owner(), &h.opp(5));
}

TEST(Opponents, MarkNearestShadowsOurPlayer) {
  Harness h(scenario_with({{7, 20, 0}}, {{5, 0, 10, OpponentBehaviour::mark_nearest}}, {-20, 20}));
  h.advance(40);
  EXPECT_LT(distance(h.opp(5).position, {21.4, 0}), 0.5);
}

TEST(Opponents, KeeperGuardsTheGoal) {
  Harness h(scenario_with({{7, 30, 10}}, {{1, 40, 0, OpponentBehaviour::keeper}}, {30, 10}));
  h.advance(40);
  EXPECT_GT(h.opp(1).position.x, 47);
  EXPECT_GT(h.opp(1).position.y, 0);
}

// rcssserver's referee at our restart (docs/calibration.md): an opponent inside 9.15 m
// (plus its radius) is put on the circle's edge nearest it, every cycle until the kick.
TEST(Referee, OurRestartKeepsOpponentsOutsideTheDistance) {
  Scenario s = scenario_with({{7, 0, 0}}, {{5, 4, 3, kStatic}}, {0.3, 0});
  s.play_mode = "fk_our";
  Harness h(std::move(s));
  h.advance(1);
  const Vec2 ball = h.sim().ball();
  const double clear = h.sim().profile().center_circle_radius + h.sim().profile().player_radius;
  EXPECT_NEAR(distance(h.opp(5).position, ball), clear, 0.05);
  // Nearest its spot: on the same side of the ball.
  EXPECT_GT(h.opp(5).position.x, ball.x);
  EXPECT_GT(h.opp(5).position.y, 0);
  h.advance(20);  // a static one keeps walking home, and is kept out
  EXPECT_GE(distance(h.opp(5).position, ball), clear - 0.05);
}

TEST(Referee, AtACornerTheEdgeOffTheFieldBecomesTheFarSide) {
  // Behind the ball, off the field's corner: the edge nearest it is off the field.
  Scenario s = scenario_with({{10, 51.5, 33.5}}, {{6, 52.45, 33.95, kStatic}}, {52.4, 33.9});
  s.play_mode = "ck_our";
  Harness h(std::move(s));
  h.advance(1);
  EXPECT_LT(h.opp(6).position.x, 52.4);
  EXPECT_LT(h.opp(6).position.y, 33.9);
  EXPECT_GE(distance(h.opp(6).position, h.sim().ball()), 9.15);
}

TEST(Referee, TheOpponentsRestartLeavesTheirPlayersAlone) {
  Scenario s = scenario_with({{7, -20, 0}}, {{5, 4, 3, kStatic}}, {0, 0});
  s.play_mode = "fk_opp";
  Harness h(std::move(s));
  h.advance(1);
  EXPECT_LT(distance(h.opp(5).position, {4, 3}), 0.5);
}

// rcssserver's offside: our free kick's pass to a player beyond the ball (no defender
// behind him) marks him, and his own kick is offside: their free kick at the line.
TEST(Referee, AMarkedPlayersKickIsOffside) {
  for (const char* mode : {"fk_our", "ck_our"}) {
    SCOPED_TRACE(mode);
    Scenario s = scenario_with({{7, 29.7, 0}, {9, 40, 5}}, {{1, 51, 0, OpponentBehaviour::keeper, 100}}, {30, 0});
    s.play_mode = mode;
    Harness h(std::move(s));
    h.give(7, "(bto :players (list (player :team our :number 9)))");
    h.give(9, "(bto :region (pt :x 45 :y -5))");
    h.advance(40);
    if (std::string(mode) == "fk_our") {
      EXPECT_EQ(h.count_events("offside"), 1);
      EXPECT_EQ(h.sim().play_mode(), PlayMode::fk_opp);
      EXPECT_NEAR(h.sim().ball().x, 30, 0.01);  // at the line: the ball's x when 7 kicked
    } else {
      EXPECT_EQ(h.count_events("offside"), 0) << "no offside from a corner kick";
    }
  }
}

// helios-base's defender: at our set piece to its zone in their penalty area, and in play
// to the ball when it is the first there.
TEST(Opponents, HeliosDefenderWaitsInItsZoneAtOurSetPiece) {
  Scenario s = scenario_with({{10, 51.5, 33.5}, {7, 40, 25}}, {{2, 41.5, 24, OpponentBehaviour::helios}}, {52.4, 33.9});
  s.play_mode = "ck_our";
  Harness h(std::move(s));
  h.advance(60);
  const FieldProfile& f = h.sim().profile();
  const Vec2 at = h.opp(2).position;
  EXPECT_GE(at.x, f.length / 2 - f.penalty_area_length);
  EXPECT_LE(std::fabs(at.y), f.penalty_area_width / 2);
  EXPECT_EQ(h.sim().play_mode(), PlayMode::ck_our);  // nobody kicked
}

TEST(Opponents, HeliosDefenderGoesForABallItReachesFirst) {
  // A loose ball 3 m from it and 15 m from our player: it takes it.
  Harness h(scenario_with({{7, 20, 0}}, {{4, 38, 3, OpponentBehaviour::helios}}, {38, 0}));
  h.advance(15);
  EXPECT_EQ(h.sim().ball_owner(), &h.opp(4));
}

TEST(Opponents, HeliosDefenderLeavesABallOursReachFirst) {
  // Our player stands on the ball; the defender, 12 m off, holds its zone.
  Harness h(scenario_with({{7, 30, 0}}, {{4, 42, 0, OpponentBehaviour::helios}}, {30.4, 0}));
  h.advance(10);
  EXPECT_GT(distance(h.opp(4).position, h.our(7).position), 5);
}

// rcss2d players take cycles to get up to speed (a dash adds 0.6 m a cycle).
TEST(Physics, PlayersAccelerateOverCycles) {
  Harness h(scenario_with({{7, 0, 0}}, {}, {30, 30}));
  h.give(7, "(pos :region (pt :x 20 :y 0))");
  h.advance(1);
  const double first = h.our(7).position.x;
  EXPECT_GT(first, 0.3);
  EXPECT_LT(first, 0.7);
  h.advance(3);
  EXPECT_GT(h.our(7).position.x - first, 2.5);  // near the top speed, 1.05 m a cycle
}

// Their keeper catches a ball passing 1.1 m from it in its area (rcss's catchable area),
// beyond any field player's reach, and the ball stops in its hands; 1.6 m off it does not.
// (It stands still for the test: its reaction delay outlasts it.)
TEST(Physics, TheirKeeperCatchesWithinItsCatchableArea) {
  for (const double off : {1.1, 1.6}) {
    Harness h(scenario_with({{9, 40, off}}, {{1, 50, 0, OpponentBehaviour::keeper, 100}}, {40.3, off}));
    h.give(9, "(bto :region (pt :x 60 :y " + std::to_string(off) + "))");
    h.advance(12);
    if (off < 1.3) {
      EXPECT_EQ(h.sim().ball_owner(), &h.opp(1));
      EXPECT_LT(length(h.sim().ball_velocity()), 1.0);
    } else {
      EXPECT_EQ(h.count_events("goal"), 1) << "past the keeper and in";
    }
  }
}

}  // namespace
}  // namespace setplay::preview
