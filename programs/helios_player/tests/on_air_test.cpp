#include "on_air.hpp"

#include <gtest/gtest.h>

namespace setplay::helios {
namespace {

TEST(OnAir, theStartIsWrittenAsTheFcPortugalAgentWritesIt) {
  EXPECT_EQ(to_air("S0 10 7 11"), "S  0a7b  ");
  EXPECT_EQ(to_air("S-6 11 7"), "S -6b7   ");
  EXPECT_EQ(from_air("S  0a7b  "), "S0 10 7 11");
  EXPECT_EQ(from_air("S -6b7   "), "S-6 11 7");
}

TEST(OnAir, stepMessagesTravelAsTextPaddedToNineCharacters) {
  EXPECT_EQ(to_air("1 2"), "1 2      ");
  EXPECT_EQ(to_air("12 -1"), "12 -1    ");
  EXPECT_EQ(from_air("2 -1     "), "2 -1");
}

TEST(OnAir, whatDoesNotFitIsRefusedNotCut) {
  EXPECT_EQ(to_air("S0 1 2 3 4 5 6"), std::nullopt);  // 6 roles: 10 characters
  EXPECT_EQ(to_air("S1000 2"), std::nullopt);
  EXPECT_EQ(to_air("S0 12"), std::nullopt);
  EXPECT_NE(to_air("S0 1 2 3 4 5"), std::nullopt);
}

TEST(OnAir, whatIsNotOurFormIsNotHeard) {
  EXPECT_EQ(from_air("hello    "), std::nullopt);
  EXPECT_EQ(from_air("S  0x    "), std::nullopt);
  EXPECT_EQ(from_air("S   "), std::nullopt);  // not 9 characters
  EXPECT_EQ(from_air("S        "), std::nullopt);
  EXPECT_EQ(from_air("S  x1    "), std::nullopt);  // an id that is no number
}

}  // namespace
}  // namespace setplay::helios
