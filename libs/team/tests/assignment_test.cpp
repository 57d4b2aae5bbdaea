// The coach's priority assignment (CAMBADA's Fig. 4) against an independent enumeration
// of its rule, and targets against values computed by hand.
#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

#include "setplay/team/strategy.hpp"

namespace setplay::team {
namespace {

Positioning make_positioning(std::string name, Vec home, Rect region, Vec attraction) {
  return Positioning{std::move(name), home, region, attraction};
}

// The rule restated: among every way of giving the field robots distinct positionings in
// priority order (as many as there are robots and positionings), the one whose sequence
// (distance of the robot to the 1st priority's target, its number, distance to the 2nd
// priority's, its number, ...) is smallest. Enumerated over all orderings of the robots.
std::vector<int> brute_force(const Formation& f, Vec ball, const std::vector<Robot>& robots, Side side) {
  std::vector<std::size_t> field;
  for (std::size_t r = 0; r < robots.size(); ++r)
    if (!robots[r].goalie) field.push_back(r);
  std::sort(field.begin(), field.end());
  const std::size_t covered = std::min(field.size(), f.priority.size());
  std::vector<double> best_key;
  std::vector<int> best(robots.size(), -1);
  do {
    std::vector<double> key;
    for (std::size_t k = 0; k < covered; ++k) {
      const Positioning& p = f.positionings[static_cast<std::size_t>(f.priority[k])];
      const Vec t = target_of(p, ball, side);
      const Robot& robot = robots[field[k]];
      key.push_back((robot.position.x - t.x) * (robot.position.x - t.x) +
                    (robot.position.y - t.y) * (robot.position.y - t.y));
      key.push_back(robot.number);
    }
    if (best_key.empty() || key < best_key) {
      best_key = key;
      std::fill(best.begin(), best.end(), -1);
      for (std::size_t k = 0; k < covered; ++k) best[field[k]] = f.priority[k];
    }
  } while (std::next_permutation(field.begin(), field.end()));
  return best;
}

Formation random_formation(std::mt19937_64& engine) {
  Formation f;
  f.name = "random";
  const int size = 1 + static_cast<int>(engine() % 6);
  auto grid = [&](int span) { return static_cast<double>(static_cast<int>(engine() % static_cast<unsigned>(2 * span + 1)) - span); };
  for (int i = 0; i < size; ++i) {
    const Vec home{grid(6), grid(4)};
    const Rect region{{home.x - static_cast<double>(engine() % 4), home.y - static_cast<double>(engine() % 3)},
                      {home.x + static_cast<double>(engine() % 4), home.y + static_cast<double>(engine() % 3)}};
    f.positionings.push_back(make_positioning("p" + std::to_string(i), home, region,
                                              {static_cast<double>(engine() % 5) / 4.0, static_cast<double>(engine() % 5) / 4.0}));
    f.priority.push_back(i);
  }
  std::shuffle(f.priority.begin(), f.priority.end(), engine);
  return f;
}

TEST(PositioningAssignment, MatchesTheEnumeratedRuleOnRandomTeamsWithOneRobotRemoved) {
  std::mt19937_64 engine(20081);
  int ties_seen = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const Formation f = random_formation(engine);
    const Side side = trial % 2 ? Side::theirs : Side::ours;
    // Integer positions on a small grid, so equal distances (ties) happen often.
    const Vec ball{static_cast<double>(static_cast<int>(engine() % 9) - 4), static_cast<double>(static_cast<int>(engine() % 7) - 3)};
    const int field_robots = 1 + static_cast<int>(engine() % 5);
    std::vector<int> numbers(static_cast<std::size_t>(field_robots) + 1);
    std::iota(numbers.begin(), numbers.end(), 1);
    std::shuffle(numbers.begin(), numbers.end(), engine);
    std::vector<Robot> robots;
    for (int n : numbers)
      robots.push_back(Robot{n, {static_cast<double>(static_cast<int>(engine() % 5) - 2), static_cast<double>(static_cast<int>(engine() % 5) - 2)}, false});
    robots[engine() % robots.size()].goalie = true;

    const auto check = [&](const std::vector<Robot>& team) {
      const auto chosen = assign_positionings(f, ball, team, side);
      ASSERT_EQ(chosen, brute_force(f, ball, team, side)) << "trial " << trial;
      std::size_t field = 0, assigned = 0;
      for (std::size_t r = 0; r < team.size(); ++r) {
        if (team[r].goalie) EXPECT_EQ(chosen[r], -1);
        else ++field;
        if (chosen[r] >= 0) ++assigned;
      }
      // The most important positionings are the ones covered.
      EXPECT_EQ(assigned, std::min(field, f.positionings.size()));
      for (std::size_t k = 0; k < assigned; ++k)
        EXPECT_NE(std::find(chosen.begin(), chosen.end(), f.priority[k]), chosen.end());
      // A tie somewhere: two field robots equally far from one target.
      for (int index : f.priority) {
        const Vec t = target_of(f.positionings[static_cast<std::size_t>(index)], ball, side);
        std::vector<double> d;
        for (const Robot& r : team)
          if (!r.goalie) d.push_back(std::hypot(r.position.x - t.x, r.position.y - t.y));
        std::sort(d.begin(), d.end());
        if (std::adjacent_find(d.begin(), d.end()) != d.end()) ++ties_seen;
      }
    };
    check(robots);
    // A robot breaks down (or is sent off): the rest are assigned again.
    std::vector<Robot> fewer = robots;
    fewer.erase(fewer.begin() + static_cast<std::ptrdiff_t>(engine() % fewer.size()));
    check(fewer);
  }
  EXPECT_GT(ties_seen, 100);
}

TEST(PositioningAssignment, ATieGoesToTheLowerUniformNumber) {
  Formation f;
  f.positionings = {make_positioning("striker", {0, 0}, {{-9, -6}, {9, 6}}, {0, 0})};
  f.priority = {0};
  const std::vector<Robot> robots{{7, {1, 0}, false}, {3, {-1, 0}, false}, {5, {0, 1}, false}};
  EXPECT_EQ(assign_positionings(f, {0, 0}, robots), (std::vector<int>{-1, 0, -1}));
}

TEST(PositioningAssignment, TheGoalieTakesNoPartAndTheHighestPriorityComesFirst) {
  Formation f;
  f.positionings = {make_positioning("wing", {2, 3}, {{-9, -6}, {9, 6}}, {0, 0}),
                    make_positioning("striker", {1, 0}, {{-9, -6}, {9, 6}}, {0, 0}),
                    make_positioning("defender", {-6, 0}, {{-9, -6}, {9, 6}}, {0, 0})};
  f.priority = {1, 2, 0};
  // Robot 2 is nearest the wing, but the striker's positioning is assigned first and
  // robot 2 is nearest it too; robot 4 (nearer the defender) then takes the defender.
  const std::vector<Robot> robots{{1, {-8, 0}, true}, {2, {1.5, 1.5}, false}, {4, {-5, 0}, false}};
  EXPECT_EQ(assign_positionings(f, {0, 0}, robots), (std::vector<int>{-1, 1, 2}));
}

TEST(Targets, FollowTheBallByTheAttractionAndStayInTheRegion) {
  const Positioning striker = make_positioning("striker", {1, 0}, {{-7, -5.5}, {8.5, 5.5}}, {0.6, 0.6});
  EXPECT_EQ(target_of(striker, {0, 0}), (Vec{1, 0}));
  // 1 + 0.6 * 5 = 4, 0.6 * 3 = 1.8 (up to rounding of 0.6 * 3).
  const Vec t = target_of(striker, {5, 3});
  EXPECT_DOUBLE_EQ(t.x, 4.0);
  EXPECT_DOUBLE_EQ(t.y, 1.8);
  // 1 + 0.6 * 9 = 6.4; 0.6 * 10 = 6 is clipped to 5.5.
  const Vec clipped = target_of(striker, {9, 10});
  EXPECT_DOUBLE_EQ(clipped.x, 6.4);
  EXPECT_DOUBLE_EQ(clipped.y, 5.5);
  // 1 + 0.6 * -15 = -8 is clipped to -7.
  EXPECT_DOUBLE_EQ(target_of(striker, {-15, 0}).x, -7.0);

  const Positioning defender = make_positioning("defender", {-6, 0}, {{-8, -3}, {-1, 3}}, {0.3, 0.4});
  // -6 + 0.3 * 8 = -3.6; 0.4 * -5 = -2.
  const Vec d = target_of(defender, {8, -5});
  EXPECT_DOUBLE_EQ(d.x, -3.6);
  EXPECT_DOUBLE_EQ(d.y, -2.0);
}

TEST(Targets, TheOpponentsPlayTheFormationTurnedHalfACircle) {
  const Positioning striker = make_positioning("striker", {1, 0}, {{-7, -5.5}, {8.5, 5.5}}, {0.6, 0.6});
  // Their ball is (-5, -3): target (1 - 3, -1.8) = (-2, -1.8), in our coordinates (2, 1.8).
  const Vec t = target_of(striker, {5, 3}, Side::theirs);
  EXPECT_DOUBLE_EQ(t.x, 2.0);
  EXPECT_DOUBLE_EQ(t.y, 1.8);
  // Their region's max x 8.5 is our -8.5.
  EXPECT_DOUBLE_EQ(target_of(striker, {-20, 0}, Side::theirs).x, -8.5);
  EXPECT_EQ(half_turn({3, -2}), (Vec{-3, 2}));
}

}  // namespace
}  // namespace setplay::team
