// What differs between two texts, line by line: shown when a save finds the file
// changed on disk since it was read.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::tui {

struct DiffLine {
  enum class Kind : unsigned char { same, removed, added } kind = Kind::same;
  std::size_t line = 0;  // 1-based: in the old text for same/removed, in the new one for added
  std::string text;
};

// The changed lines of `before` -> `after` (a longest common subsequence of lines),
// each run of changes with up to `context` unchanged lines around it. Between the
// common start and end, inputs of more than `max_lines` lines on either side are shown
// as one replaced block instead (the table would be too large).
std::vector<DiffLine> diff_lines(std::string_view before, std::string_view after, std::size_t context = 1,
                                 std::size_t max_lines = 4000);

}  // namespace setplay::tui
