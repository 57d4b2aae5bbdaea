// print_number: the shortest plain decimal that reads back to the same double. The old
// library rejects `.5`, `5.` and exponent forms, so none of them may ever appear.
#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

struct NumberRow {
  const char* name;
  double value;
  const char* expected;
};

class PrintNumber : public testing::TestWithParam<NumberRow> {};

TEST_P(PrintNumber, WritesShortestPlainDecimal) {
  EXPECT_EQ(print_number(GetParam().value), GetParam().expected);
}

INSTANTIATE_TEST_SUITE_P(
    Edges, PrintNumber,
    testing::Values(NumberRow{"integer", 52, "52"}, NumberRow{"negative_half", -29.5, "-29.5"},
                    NumberRow{"below_one_has_leading_zero", 0.5, "0.5"},
                    NumberRow{"negative_below_one", -0.25, "-0.25"},
                    NumberRow{"zero", 0, "0"}, NumberRow{"negative_zero_is_zero", -0.0, "0"},
                    NumberRow{"tenth", 0.1, "0.1"},
                    NumberRow{"not_exactly_representable_sum", 0.1 + 0.2, "0.30000000000000004"},
                    NumberRow{"third", 1.0 / 3, "0.3333333333333333"},
                    NumberRow{"tiny_without_exponent", 1e-7, "0.0000001"},
                    NumberRow{"large_without_exponent", 1e21, "1000000000000000000000"},
                    NumberRow{"large_integer", 123456789, "123456789"},
                    NumberRow{"field_coordinate", 52.5, "52.5"},
                    NumberRow{"many_digits", 123456.789, "123456.789"},
                    NumberRow{"nan_falls_back_to_zero", std::numeric_limits<double>::quiet_NaN(),
                              "0"},
                    NumberRow{"infinity_falls_back_to_zero",
                              std::numeric_limits<double>::infinity(), "0"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

// Deterministic spread of doubles over many magnitudes: every one must read back exactly
// and look like [-]digits[.digits].
TEST(PrintNumber, EveryFiniteValueReadsBackExactlyInPlainForm) {
  std::uint64_t state = 0x9E3779B97F4A7C15ull;
  const auto next = [&state] {
    state ^= state << 13;
    state ^= state >> 7;
    state ^= state << 17;
    return state;
  };
  std::vector<double> values = {std::numeric_limits<double>::max(),
                                std::numeric_limits<double>::denorm_min(),
                                -std::numeric_limits<double>::min(), 5e-324, 1.7976931348623157e308};
  for (int i = 0; i < 20000; ++i) {
    const double mantissa = static_cast<double>(next() % 2000001) / 1000.0 - 1000.0;
    const int exponent = static_cast<int>(next() % 41) - 20;
    values.push_back(mantissa * std::pow(10.0, exponent));
  }
  for (double value : values) {
    const std::string text = print_number(value);
    ASSERT_FALSE(text.empty());
    std::size_t i = text[0] == '-' ? 1 : 0;
    ASSERT_LT(i, text.size()) << text;
    ASSERT_TRUE(std::isdigit(static_cast<unsigned char>(text[i]))) << text;  // never `.5`
    const auto dot = text.find('.');
    if (dot != std::string::npos) {
      ASSERT_LT(dot + 1, text.size()) << text;  // never `5.`
      ASSERT_NE(text.back(), '0') << text;      // shortest: no trailing zero
    }
    ASSERT_EQ(text.find_first_not_of("-0123456789."), std::string::npos) << text;
    double back = 0;
    const auto result = std::from_chars(text.data(), text.data() + text.size(), back);
    ASSERT_EQ(result.ec, std::errc()) << text;
    ASSERT_EQ(back, value == 0 ? 0.0 : value) << text;
  }
}

}  // namespace
}  // namespace setplay
