// The "did you mean" helper behind the validator's hints.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "../src/validator_suggest.hpp"

namespace setplay::detail {
namespace {

TEST(EditDistance, CountsEditsSwapsAndIgnoresCase) {
  EXPECT_EQ(edit_distance("", ""), 0u);
  EXPECT_EQ(edit_distance("abc", ""), 3u);
  EXPECT_EQ(edit_distance("recever", "receiver"), 1u);   // insertion
  EXPECT_EQ(edit_distance("fsat", "fast"), 1u);          // neighbours swapped
  EXPECT_EQ(edit_distance("ck_ours", "ck_our"), 1u);     // deletion
  EXPECT_EQ(edit_distance("Receiver", "receiver"), 0u);  // case only
  EXPECT_EQ(edit_distance("kitten", "sitting"), 3u);
}

TEST(NearestName, PicksTheClosePlausibleCandidate) {
  const std::vector<std::string> roles = {"cornerP", "receiver", "shooter"};
  EXPECT_EQ(nearest_name("recever", roles), "receiver");
  EXPECT_EQ(nearest_name("Shooter", roles), "shooter");
  EXPECT_FALSE(nearest_name("goalkeeper", roles).has_value());  // too far: no guess
  EXPECT_FALSE(nearest_name("receiver", roles).has_value());    // itself is no suggestion
  EXPECT_EQ(did_you_mean("recever", roles), "did you mean `receiver`?");
  EXPECT_EQ(did_you_mean("zzz", roles), "");
}

TEST(NearestName, AHugeTokenGetsNoGuessInsteadOfQuadraticWork) {
  const std::string huge(1 << 20, 'a');
  const std::vector<std::string> names = {std::string(1 << 20, 'b'), "a"};
  EXPECT_FALSE(nearest_name(huge, names).has_value());
}

}  // namespace
}  // namespace setplay::detail
