// print_number of setplay/support/number_text.hpp.
#include "setplay/support/number_text.hpp"

#include <charconv>
#include <cmath>

namespace setplay {

std::string print_number(double value) {
  if (!std::isfinite(value)) return "0";  // not a number the language can write
  if (value == 0) return "0";              // also -0
  // Fixed notation without a precision: the shortest digits that read back exactly.
  char buffer[400];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value, std::chars_format::fixed);
  return std::string(buffer, result.ptr);
}

}  // namespace setplay
