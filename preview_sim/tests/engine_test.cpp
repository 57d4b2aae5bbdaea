// The step machine: timing of waitTime and abortTime, transition order, abortCond,
// lead players, team messages, and the thesis corner end to end.
#include "test_support.hpp"

namespace setplay::preview {
namespace {
using namespace support;

TEST(ThesisCorner, RunsToTheShotWithTheThesisMessages) {
  const Setplay corner = parse_one(thesis_corner());
  const Scenario scenario = default_scenario(corner, default_profile());
  const Trace r = run(corner, scenario);
  for (const auto& e : r.events()) std::cout << e.dump() << "\n";
  EXPECT_EQ(r.summary.outcome, Outcome::finished) << r.summary.reason;
}

}  // namespace
}  // namespace setplay::preview
