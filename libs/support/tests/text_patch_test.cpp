// The text-patch kit: a patch and its inverse, and splices merged into one patch.
#include "setplay/support/text_patch.hpp"

#include <gtest/gtest.h>

namespace setplay::text_patch {
namespace {

TEST(TextPatch, theInverseTurnsTheNewTextBackByteForByte) {
  const std::string text = "(step 0 (do (pass 9)))";
  const Patch patch{12, 20, "shoot"};
  const std::string after = apply_patch(text, patch);
  EXPECT_EQ(after, "(step 0 (do shoot))");
  EXPECT_EQ(apply_patch(after, inverse(text, patch)), text);
}

TEST(TextPatch, aPatchPastTheEndIsClampedToIt) {
  EXPECT_EQ(apply_patch("abc", Patch{2, 99, "Z"}), "abZ");
  EXPECT_EQ(apply_patch("abc", Patch{7, 9, "!"}), "abc!");
  const Patch back = inverse("abc", Patch{2, 99, "Z"});
  EXPECT_EQ(back.begin, 2u);
  EXPECT_EQ(back.end, 3u);
  EXPECT_EQ(back.replacement, "c");
}

TEST(TextPatch, splicesInAnyOrderMergeIntoOnePatchThatCopiesTheBytesBetween) {
  const std::string text = "x: 1, y: 2, z: 3";
  const Patch patch = merge(text, {{15, 16, "30"}, {3, 4, "10"}});
  EXPECT_EQ(patch.begin, 3u);
  EXPECT_EQ(patch.end, 16u);
  EXPECT_EQ(apply_patch(text, patch), "x: 10, y: 2, z: 30");
  EXPECT_TRUE(merge(text, {}).empty());
}

TEST(TextPatch, anInsertionGoesBeforeTheReplacementThatStartsWhereItIs) {
  const std::string text = "[1]";
  const Patch patch = merge(text, {{1, 2, "2"}, {1, 1, "0, "}});
  EXPECT_EQ(apply_patch(text, patch), "[0, 2]");
}

TEST(TextPatch, overlappingSplicesAreNotDisjointButTouchingOnesAre) {
  EXPECT_TRUE(disjoint({{0, 2, "a"}, {2, 4, "b"}, {2, 2, "c"}}));
  EXPECT_FALSE(disjoint({{0, 3, "a"}, {2, 4, "b"}}));
}

}  // namespace
}  // namespace setplay::text_patch
