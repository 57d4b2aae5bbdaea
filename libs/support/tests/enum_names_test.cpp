// The name tables (enum_names.hpp) and SETPLAY_TRY (result.hpp).
#include "setplay/support/enum_names.hpp"

#include <gtest/gtest.h>

#include "setplay/support/result.hpp"

namespace setplay {
namespace {

enum class Colour : unsigned char { red, green, blue };
constexpr auto kColourNames = enum_names<Colour>({{Colour::red, "red"}, {Colour::green, "green"}, {Colour::blue, "blue"}});
static_assert(kColourNames.in_order());
static_assert(kColourNames.name(Colour::green) == "green");
static_assert(kColourNames.parse("blue") == Colour::blue);
static_assert(!enum_names<Colour>({{Colour::green, "green"}, {Colour::red, "red"}}).in_order());

TEST(EnumNames, NamesAndParsesBothWaysAndListsItsNames) {
  for (const auto& [value, name] : kColourNames) EXPECT_EQ(kColourNames.parse(kColourNames.name(value)), value);
  EXPECT_EQ(kColourNames.parse("purple"), std::nullopt);
  EXPECT_EQ(kColourNames.parse(""), std::nullopt);
  EXPECT_EQ(kColourNames.list(), "red, green, blue");
  EXPECT_EQ(kColourNames.list(" or "), "red, green or blue");
  EXPECT_EQ(kColourNames.name(static_cast<Colour>(7)), "");
}

Result<int> half(int n) {
  if (n % 2) return Failure{std::to_string(n) + " is odd"};
  return n / 2;
}

Result<int> quarter(int n) {
  SETPLAY_TRY(h, half(n));
  SETPLAY_TRY(q, half(h));
  return q;
}

TEST(Try, PassesTheValueOnAndReturnsTheFirstFailure) {
  EXPECT_EQ(*quarter(12), 3);
  ASSERT_FALSE(quarter(6));
  EXPECT_EQ(quarter(6).error().message, "3 is odd");
  EXPECT_EQ(quarter(5).error().message, "5 is odd");
}

}  // namespace
}  // namespace setplay
