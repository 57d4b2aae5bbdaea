// Role assignment: the Hungarian method against brute force, CAMBADA's greedy order,
// and the engine binding roles and explicit players.
#include <algorithm>
#include <numeric>
#include <random>

#include "setplay/exec/assignment.hpp"
#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;
using exec::assign_optimal;
using exec::assign_greedy;
using exec::assignment_cost;

double brute_force_minimum(const std::vector<std::vector<double>>& cost) {
  const std::size_t rows = cost.size(), cols = cost[0].size();
  std::vector<std::size_t> columns(cols);
  std::iota(columns.begin(), columns.end(), 0);
  double best = 1e300;
  // Every ordering of the columns; the first `rows` of each are one assignment.
  do {
    double total = 0;
    for (std::size_t r = 0; r < rows; ++r) total += cost[r][columns[r]];
    best = std::min(best, total);
  } while (std::next_permutation(columns.begin(), columns.end()));
  return best;
}

TEST(Assignment, HungarianMatchesBruteForceOnRandomCases) {
  std::mt19937_64 engine(12345);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t rows = 1 + engine() % 5;
    const std::size_t cols = rows + engine() % 3;
    std::vector<std::vector<double>> cost(rows, std::vector<double>(cols));
    for (auto& row : cost)
      for (double& c : row) c = static_cast<double>(engine() % 1000) / 10.0;  // ties happen
    const auto chosen = assign_optimal(cost);
    ASSERT_EQ(chosen.size(), rows);
    std::vector<std::size_t> sorted = chosen;
    std::sort(sorted.begin(), sorted.end());
    EXPECT_EQ(std::adjacent_find(sorted.begin(), sorted.end()), sorted.end()) << "a player got two roles";
    EXPECT_NEAR(assignment_cost(cost, chosen), brute_force_minimum(cost), 1e-9) << "trial " << trial;
  }
}

TEST(Assignment, HungarianIsDeterministicOnTies) {
  const std::vector<std::vector<double>> cost = {{1, 1, 1}, {1, 1, 1}};
  EXPECT_EQ(assign_optimal(cost), assign_optimal(cost));
}

TEST(Assignment, GreedyTakesRolesInPriorityOrder) {
  // Role 0 takes its nearest (column 1) although the total would be lower otherwise.
  const std::vector<std::vector<double>> cost = {{2, 1}, {10, 2}};
  EXPECT_EQ(assign_greedy(cost), (std::vector<std::size_t>{1, 0}));
  EXPECT_EQ(assign_optimal(cost), (std::vector<std::size_t>{0, 1}));
}

const char* kTwoRoles = R"((setplay :name two :players (list (playerRole :roleName taker) (playerRole :roleName runner))
 :steps (seq (step :id 0 :participants (list (at taker (pt :x 0 :y 0)) (at runner (pt :x 10 :y 0)))
   :leadPlayer taker :transitions (list (finish)))))
)";

TEST(Assignment, TheEngineMinimisesTotalDistanceOrFollowsPriority) {
  const Setplay setplay = parse_one(kTwoRoles);
  // Player 5 is nearest the taker's spot and the ball; player 6 is far from both spots.
  Scenario s = scenario_with({{5, 1, 0}, {6, -9, 0}}, {}, {0, 0});
  PreviewOptions optimal;
  const Trace a = run(setplay, s, optimal);
  // Optimal: 5 -> runner (9) + 6 -> taker (9) = 18 beats 5 -> taker (1) + 6 -> runner (19) = 20.
  EXPECT_EQ(a.summary.roles, (std::vector<std::pair<std::string, std::uint32_t>>{{"taker", 6}, {"runner", 5}}));
  PreviewOptions greedy;
  greedy.assignment = Assignment::greedy;
  const Trace b = run(setplay, s, greedy);
  // Greedy: the taker's spot is nearest the ball, so it chooses first and takes 5.
  EXPECT_EQ(b.summary.roles, (std::vector<std::pair<std::string, std::uint32_t>>{{"taker", 5}, {"runner", 6}}));
}

TEST(Assignment, ExplicitPlayersBindAndUnplacedRolesTakeTheNearestToTheBall) {
  const Setplay setplay = parse_one(R"((setplay :name bind :id 4
 :players (list (player :team our :number 9) (playerRole :roleName helper) (playerRole :roleName spare))
 :steps (seq (step :id 0 :participants (list (at (player :team our :number 9) (pt :x 30 :y 0)) (at helper (pt :x 20 :y 0)))
   :leadPlayer (player :team our :number 9) :transitions (list (finish)))))
)");
  // 9 is far from its spot but bound; 3 is nearest the helper's spot; 4 nearest the ball.
  Scenario s = scenario_with({{9, -40, 0}, {3, 19, 0}, {4, -4, 0}, {7, 30, 0}}, {}, {-5, 0});
  const Trace t = run(setplay, s);
  EXPECT_EQ(t.summary.roles, (std::vector<std::pair<std::string, std::uint32_t>>{{"helper", 3}, {"spare", 4}}));
  ASSERT_FALSE(t.summary.messages.empty());
  EXPECT_EQ(t.summary.messages.front(), "S4 9 3 4");
}

TEST(Assignment, TooFewPlayersIsAnError) {
  const Setplay setplay = parse_one(kTwoRoles);
  const Trace t = run(setplay, scenario_with({{5, 0, 0}}, {}, {0, 0}));
  EXPECT_EQ(t.summary.outcome, Outcome::error);
  EXPECT_NE(t.summary.reason.find("2 roles"), std::string::npos) << t.summary.reason;
}

}  // namespace
}  // namespace setplay::preview
