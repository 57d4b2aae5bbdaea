#include "setplay/tui/line_diff.hpp"

#include <algorithm>
#include <cstdint>

namespace setplay::tui {
namespace {

std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t nl = std::min(text.find('\n', pos), text.size());
    lines.push_back(text.substr(pos, nl - pos));
    pos = nl + 1;
  }
  return lines;
}

}  // namespace

std::vector<DiffLine> diff_lines(std::string_view before, std::string_view after, std::size_t context,
                                 std::size_t max_lines) {
  const auto a = split_lines(before), b = split_lines(after);
  std::size_t head = 0;
  while (head < a.size() && head < b.size() && a[head] == b[head]) ++head;
  std::size_t tail = 0;
  while (tail + head < a.size() && tail + head < b.size() && a[a.size() - 1 - tail] == b[b.size() - 1 - tail]) ++tail;
  const std::size_t n = a.size() - head - tail, m = b.size() - head - tail;

  // The full edit script, as (kind, index in a or b).
  std::vector<DiffLine> script;
  for (std::size_t i = 0; i < head; ++i) script.push_back({DiffLine::Kind::same, i + 1, std::string(a[i])});
  if (n <= max_lines && m <= max_lines) {
    // lengths[i][j]: the LCS of a[head+i..] and b[head+j..].
    std::vector<std::uint32_t> lengths((n + 1) * (m + 1), 0);
    const auto at = [&](std::size_t i, std::size_t j) -> std::uint32_t& { return lengths[i * (m + 1) + j]; };
    for (std::size_t i = n; i-- > 0;)
      for (std::size_t j = m; j-- > 0;)
        at(i, j) = a[head + i] == b[head + j] ? at(i + 1, j + 1) + 1 : std::max(at(i + 1, j), at(i, j + 1));
    std::size_t i = 0, j = 0;
    while (i < n || j < m) {
      if (i < n && j < m && a[head + i] == b[head + j]) {
        script.push_back({DiffLine::Kind::same, head + i + 1, std::string(a[head + i])});
        ++i, ++j;
      } else if (i < n && (j == m || at(i + 1, j) >= at(i, j + 1))) {
        script.push_back({DiffLine::Kind::removed, head + i + 1, std::string(a[head + i])});
        ++i;
      } else {
        script.push_back({DiffLine::Kind::added, head + j + 1, std::string(b[head + j])});
        ++j;
      }
    }
  } else {
    for (std::size_t i = 0; i < n; ++i) script.push_back({DiffLine::Kind::removed, head + i + 1, std::string(a[head + i])});
    for (std::size_t j = 0; j < m; ++j) script.push_back({DiffLine::Kind::added, head + j + 1, std::string(b[head + j])});
  }
  for (std::size_t i = a.size() - tail; i < a.size(); ++i) script.push_back({DiffLine::Kind::same, i + 1, std::string(a[i])});

  // Keep the changes and `context` unchanged lines on each side of them.
  std::vector<bool> keep(script.size(), false);
  for (std::size_t k = 0; k < script.size(); ++k) {
    if (script[k].kind == DiffLine::Kind::same) continue;
    const std::size_t from = k >= context ? k - context : 0;
    const std::size_t to = std::min(script.size(), k + context + 1);
    for (std::size_t x = from; x < to; ++x) keep[x] = true;
  }
  std::vector<DiffLine> out;
  for (std::size_t k = 0; k < script.size(); ++k)
    if (keep[k]) out.push_back(std::move(script[k]));
  return out;
}

}  // namespace setplay::tui
