// The two semantics (libs/exec/include/setplay/exec/semantics.hpp) on hand-built worlds: each
// condition the FC Portugal agent judges otherwise, its staffing, who starts, and the
// crash on a team mate's position the robot does not know (../shared/notes/rcss.md).
#include <gtest/gtest.h>

#include <deque>

#include "exec_test_support.hpp"
#include "setplay/exec/executor.hpp"

namespace setplay::exec {
namespace {

// A condition over the roles a, b and c.
Condition condition_of(const std::string& text) {
  const Setplay s = parse_one(
      "(setplay :name c :players (list (playerRole :roleName a) (playerRole :roleName b) (playerRole :roleName c))"
      " :steps (seq (step :id 0 :leadPlayer a :transitions (list (finish :condition " +
      text + ")))))");
  if (s.steps.empty() || s.steps[0].transitions.empty() || !s.steps[0].transitions[0].condition) return {};
  return *s.steps[0].transitions[0].condition;
}

class HandWorld final : public WorldView {
 public:
  HandWorld() : profile_(*find_profile("rcss2d")) {}
  const FieldProfile& profile() const override { return profile_; }
  Vec2 ball() const override { return ball_at; }
  Vec2 ball_velocity() const override { return ball_speed; }
  std::span<const PlayerState> players() const override { return players_; }
  std::optional<PlayerId> ball_owner() const override { return owner; }
  std::string_view play_mode() const override { return "fk_our"; }
  std::uint32_t time() const override { return now; }
  Score score() const override { return {}; }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }

  void our(std::uint32_t number, Vec2 at) { players_.push_back({Team::our, number, at, {}}); }
  void opp(std::uint32_t number, Vec2 at) { players_.push_back({Team::opp, number, at, {}}); }

  Vec2 ball_at, ball_speed;  // m, m/s
  std::optional<PlayerId> owner;
  std::uint32_t now = 0;

 private:
  const FieldProfile& profile_;
  std::vector<PlayerState> players_;
};

const Semantics& thesis() { return semantics_of(SemanticsKind::thesis); }
const Semantics& library() { return semantics_of(SemanticsKind::fcportugal); }

bool holds(const HandWorld& world, const RoleTable& roles, const Semantics& semantics, std::uint32_t viewer,
           const std::string& condition, bool* crashed = nullptr) {
  const Situation seen(world, roles, semantics, viewer);
  const bool value = seen.evaluate(condition_of(condition));
  if (crashed) *crashed = seen.crash();
  else EXPECT_FALSE(seen.crash()) << condition;
  return value;
}

TEST(SemanticsTable, NamesEachRowOnceWithTheThesisFirst) {
  EXPECT_EQ(semantics_names(), (std::vector<std::string>{"thesis", "fcportugal"}));
  EXPECT_EQ(semantics_named("fcportugal"), SemanticsKind::fcportugal);
  EXPECT_FALSE(semantics_named("both"));
  EXPECT_EQ(library().sight, 20.0);
  EXPECT_FALSE(thesis().unknown_position_crashes);
}

TEST(LibraryBowner, EveryListedMateWithinTwoMetresOfASlowBallOwnsIt) {
  HandWorld world;
  world.ball_at = {0, 0};
  world.our(2, {1.9, 0});    // the nearest: the world's owner
  world.our(3, {-1.95, 0});  // a second player within 2 m
  world.our(4, {0, 2.1});    // just outside
  world.owner = PlayerId{Team::our, 2};
  const RoleTable roles{{"a", 2}, {"b", 3}, {"c", 4}};
  EXPECT_TRUE(holds(world, roles, library(), 2, "(bowner :players (list a))"));
  EXPECT_TRUE(holds(world, roles, library(), 2, "(bowner :players (list b))"));  // two owners at once
  EXPECT_FALSE(holds(world, roles, library(), 2, "(bowner :players (list c))"));
  EXPECT_TRUE(holds(world, roles, library(), 2, "(bowner :players (list c b))"));  // any of a list
  // The thesis has one owner, the world's.
  EXPECT_TRUE(holds(world, roles, thesis(), 2, "(bowner :players (list a))"));
  EXPECT_FALSE(holds(world, roles, thesis(), 2, "(bowner :players (list b))"));
  // A ball at 2 m a cycle or more (20 m/s in rcss2d) is nobody's: a pass rolling by.
  world.ball_speed = {20.5, 0};
  EXPECT_FALSE(holds(world, roles, library(), 2, "(bowner :players (list a b))"));
  world.ball_speed = {19.0, 0};
  EXPECT_TRUE(holds(world, roles, library(), 2, "(bowner :players (list a b))"));
}

TEST(LibraryKnowledge, AKnownMateIsJudgedAndAnUnknownOneKillsTheRobot) {
  HandWorld world;
  world.ball_at = {0, 0};
  world.our(2, {0, 0});   // the evaluating robot
  world.our(3, {15, 0});  // known: within 20 m
  world.our(4, {30, 0});  // unknown: no number seen beyond 20 m
  const RoleTable roles{{"a", 2}, {"b", 3}, {"c", 4}};
  EXPECT_TRUE(holds(world, roles, library(), 2, "(ppos :players (list b) :region (pt :x 15 :y 0))"));
  bool crashed = false;
  holds(world, roles, library(), 2, "(ppos :players (list c) :region (pt :x 30 :y 0))", &crashed);
  EXPECT_TRUE(crashed);
  crashed = false;
  holds(world, roles, library(), 2, "(bpos :region (arc :center (pt :player c) :radius_small 0 :radius_large 3 "
                                    ":angle_begin 0 :angle_span 360))", &crashed);
  EXPECT_TRUE(crashed);
  crashed = false;
  holds(world, roles, library(), 2, "(canShoot :players (list c))", &crashed);
  EXPECT_TRUE(crashed);
  // Robot 4 itself, or robot 3 (15 m from it), knows where 4 is.
  EXPECT_TRUE(holds(world, roles, library(), 4, "(ppos :players (list c) :region (pt :x 30 :y 0))"));
  EXPECT_TRUE(holds(world, roles, library(), 3, "(ppos :players (list c) :region (pt :x 30 :y 0))"));
  // The thesis knows everyone.
  EXPECT_TRUE(holds(world, roles, thesis(), 2, "(ppos :players (list c) :region (pt :x 30 :y 0))"));
  const Situation seen(world, roles, library(), 2);
  seen.evaluate(condition_of("(ppos :players (list c) :region (pt :x 30 :y 0))"));
  EXPECT_NE(seen.crash_reason().find("player 4"), std::string::npos) << seen.crash_reason();
}

TEST(LibraryCanShoot, TheBallOwnerInTheirBoxWithNoLaneOrGoalCheck) {
  HandWorld world;
  world.our(2, {35, 0});
  world.ball_at = {35.5, 0};
  world.owner = PlayerId{Team::our, 2};
  const RoleTable roles{{"a", 2}};
  EXPECT_FALSE(holds(world, roles, library(), 2, "(canShoot :players (list a))"));  // x 35: outside the box
  EXPECT_TRUE(holds(world, roles, thesis(), 2, "(canShoot :players (list a))"));    // the thesis shoots from there
  HandWorld inside;
  inside.our(2, {37, 0});
  inside.ball_at = {37.5, 0};
  inside.owner = PlayerId{Team::our, 2};
  for (int y = -8; y <= 8; ++y) inside.opp(static_cast<std::uint32_t>(20 + y), {45, static_cast<double>(y)});
  EXPECT_TRUE(holds(inside, roles, library(), 2, "(canShoot :players (list a))"));  // x 37: in the box; the wall is no matter
  EXPECT_FALSE(holds(inside, roles, thesis(), 2, "(canShoot :players (list a))"));  // no free lane
  HandWorld side;
  side.our(2, {40, 21});
  side.ball_at = {40, 21.5};
  EXPECT_FALSE(holds(side, roles, library(), 2, "(canShoot :players (list a))"));
}

TEST(LibraryCanPassPl, TheOwnerItselfReachingASeenMateThroughAnyOpponent) {
  HandWorld world;
  world.our(2, {0, 0});
  world.ball_at = {0.5, 0};
  world.owner = PlayerId{Team::our, 2};
  world.our(3, {15, 0});
  world.opp(5, {7, 0});  // on the line of the pass
  world.our(4, {-25, 0});  // beyond 20 m: its position is unknown to the passer
  const RoleTable roles{{"a", 2}, {"b", 3}, {"c", 4}};
  EXPECT_TRUE(holds(world, roles, library(), 2, "(canPassPl :from (list a) :to (list b))"));
  EXPECT_FALSE(holds(world, roles, thesis(), 2, "(canPassPl :from (list a) :to (list b))"));  // the opponent
  // "I own the ball": the receiver judging it is not the passer.
  EXPECT_FALSE(holds(world, roles, library(), 3, "(canPassPl :from (list a) :to (list b))"));
  // A receiver the passer does not see is no candidate (and kills nobody).
  EXPECT_FALSE(holds(world, roles, library(), 2, "(canPassPl :from (list a) :to (list c))"));
}

// kicker leads; near and far are placed 10 m and 30 m up the field.
const char* kStaffed = R"((setplay :name staffed :id 5
 :players (list (playerRole :roleName kicker) (playerRole :roleName near) (playerRole :roleName far))
 :steps (seq (step :id 0 :condition (playm fk_our) :leadPlayer kicker
   :participants (list (at kicker (pt :x 0 :y 0)) (at near (pt :x 10 :y 0)) (at far (pt :x 30 :y 0)))
   :transitions (list (finish)))))
)";

// Our players 1 (the goalie), 7 (the starter, at the ball), 3 and 9, where given.
HandWorld staffing_world(Vec2 goalie, Vec2 three, Vec2 nine) {
  HandWorld world;
  world.ball_at = {0, 0};
  world.our(1, goalie);
  world.our(7, {0.5, 0});
  world.our(3, three);
  world.our(9, nine);
  return world;
}

TEST(LibraryStaffing, TheStarterLeadsAndTheOthersGoToTheNearestKnownMateNeverTheGoalie) {
  const Setplay play = parse_one(kStaffed);
  // The goalie nearest to near's place; 3 known to 7 (12 m); 9 at far's place, but 29 m
  // from 7: unknown.
  const HandWorld world = staffing_world({10.5, 0}, {12, 0}, {29, 0});
  EXPECT_EQ(fcportugal_staffing(play, world, 7, {}, 20), (RoleTable{{"kicker", 7}, {"near", 3}, {"far", 1}}));
  // The thesis' staffing by distance to the places gives far to 9.
  auto thesis_roles = select_participants(play, world, {Assignment::optimal, 1});
  ASSERT_TRUE(thesis_roles) << thesis_roles.error().message;
  EXPECT_EQ(number_of(*thesis_roles, "far"), 9u);
  // A starter that knows nobody gives player 1 two roles.
  EXPECT_EQ(fcportugal_staffing(play, staffing_world({-50, 0}, {25, 0}, {29, 0}), 7, {}, 20),
            (RoleTable{{"kicker", 7}, {"near", 1}, {"far", 1}}));
}

TEST(LibraryStarts, EveryBallOwnerOfOursStartsItsOwnSetplay) {
  const Setplay play = parse_one(kStaffed);
  HandWorld world;
  world.ball_at = {0, 0};
  world.our(1, {-50, 0});
  world.our(7, {0.5, 0});
  world.our(8, {1.5, 1.2});  // 1.9 m from the ball
  world.our(3, {12, 0});
  world.owner = PlayerId{Team::our, 7};
  auto found = starts(play, world, {}, library());
  ASSERT_TRUE(found) << found.error().message;
  ASSERT_EQ(found->size(), 2u);
  EXPECT_EQ((*found)[0].starter, 7u);
  EXPECT_EQ(number_of((*found)[0].roles, "kicker"), 7u);
  EXPECT_EQ((*found)[1].starter, 8u);
  EXPECT_EQ(number_of((*found)[1].roles, "kicker"), 8u);
  // The thesis: one start, by step 0's lead player.
  found = starts(play, world, {}, thesis());
  ASSERT_TRUE(found) << found.error().message;
  ASSERT_EQ(found->size(), 1u);
  EXPECT_EQ((*found)[0].starter, number_of((*found)[0].roles, "kicker"));
  // Nobody of ours within 2 m of the ball: nobody starts.
  HandWorld empty;
  empty.our(7, {5, 0});
  found = starts(play, empty, {}, library());
  ASSERT_TRUE(found);
  EXPECT_TRUE(found->empty());
}

class Silent final : public TeamChannel {
 public:
  void send(std::string_view text) override { sent.emplace_back(text); }
  std::optional<Heard> receive() override { return std::nullopt; }
  std::vector<std::string> sent;
};

// A directive to go to a spot beside a mate's position (the preview's test has the dribble).
const char* kBesideMate = R"((setplay :name beside :id 2
 :players (list (playerRole :roleName runner) (playerRole :roleName mate))
 :steps (seq
  (step :id 0 :leadPlayer runner :participants (list (at runner (pt :x 0 :y 0)))
   :transitions (list (nextStep :id 1 :directives (list (do :players (list runner)
     :actions (list (pos :region (ptRel :x -2 :y 0 :pt (pt :player mate)))))))))
  (step :id 1 :abortTime 50 :condition (false) :leadPlayer runner :participants (list runner mate))))
)";

TEST(LibraryCrash, ADirectiveRegionOnAMateOutOfSightKillsTheRobotThatChecksIt) {
  const Setplay play = parse_one(kBesideMate);
  for (const SemanticsKind kind : {SemanticsKind::thesis, SemanticsKind::fcportugal}) {
    HandWorld world;
    world.ball_at = {0.5, 0};
    world.our(2, {0, 0});
    world.our(3, {30, 0});
    Silent channel;
    ExecutorOptions options;
    options.semantics = kind;
    Executor runner(play, 2, channel, options);
    runner.start({{"runner", 2}, {"mate", 3}}, world);
    for (std::uint32_t t = 0; t < 5; ++t) {
      world.now = t;
      runner.update(world);
    }
    const std::string name(semantics_of(kind).name);
    if (kind == SemanticsKind::thesis) {
      EXPECT_EQ(runner.phase(), Phase::running) << name;
      EXPECT_EQ(runner.directives().actions.size(), 1u) << name;
      continue;
    }
    EXPECT_EQ(runner.phase(), Phase::aborted);
    EXPECT_EQ(runner.end_cause(), EndCause::agent_crash);
    EXPECT_EQ(end_cause_name(runner.end_cause()), "agentCrash");
    EXPECT_TRUE(runner.crashed());
    EXPECT_TRUE(runner.directives().actions.empty());  // it stands still
    // A dead agent says nothing more: the start and the transition only.
    EXPECT_EQ(channel.sent, (std::vector<std::string>{"S2 2 3", "0 1"}));
  }
}

}  // namespace
}  // namespace setplay::exec
