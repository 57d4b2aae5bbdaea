#include "validator_suggest.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string>
#include <vector>

namespace setplay::detail {

// Optimal string alignment: insertions, deletions, substitutions and swaps of two
// neighbours (`fsat` for `fast`) each cost one.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  // Three rows of the table (the swap looks two rows back), and each letter folded once:
  // the validator asks this for every unknown name of a large file. Names are short: on
  // the stack then, which spares three allocations a call.
  constexpr std::size_t kOnStack = 256;
  const std::size_t columns = b.size() + 1;
  std::array<std::size_t, 3 * kOnStack> stack_rows;
  std::array<char, 2 * kOnStack> stack_letters;
  std::vector<std::size_t> heap_rows;
  std::string heap_letters;
  const bool small = a.size() < kOnStack && b.size() < kOnStack;
  if (!small) {
    heap_rows.resize(3 * columns);
    heap_letters.resize(a.size() + b.size());
  }
  std::size_t* before = small ? stack_rows.data() : heap_rows.data();  // row i - 2
  std::size_t* previous = before + columns;                            // row i - 1
  std::size_t* current = previous + columns;                           // row i
  char* const lower_a = small ? stack_letters.data() : heap_letters.data();
  char* const lower_b = lower_a + a.size();
  const auto fold = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  std::transform(a.begin(), a.end(), lower_a, fold);
  std::transform(b.begin(), b.end(), lower_b, fold);
  for (std::size_t j = 0; j <= b.size(); ++j) previous[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    current[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = lower_a[i - 1] == lower_b[j - 1] ? 0 : 1;
      current[j] = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + cost});
      if (i > 1 && j > 1 && lower_a[i - 1] == lower_b[j - 2] && lower_a[i - 2] == lower_b[j - 1])
        current[j] = std::min(current[j], before[j - 2] + 1);
    }
    std::swap(before, previous);  // row i - 1 becomes the one two back
    std::swap(previous, current);
  }
  return previous[b.size()];
}

namespace {
template <class Range>
std::optional<std::string> nearest(std::string_view name, const Range& candidates) {
  // Nobody mistypes a 200-character name; and a huge token must not cost quadratic time.
  constexpr std::size_t kLongestName = 128;
  if (name.size() > kLongestName) return std::nullopt;
  const std::size_t limit = std::max<std::size_t>(1, name.size() / 3);
  std::optional<std::string> best;
  std::size_t best_distance = limit + 1;
  for (const auto& candidate : candidates) {
    const std::string_view text(candidate);
    if (text == name) continue;
    const std::size_t length_gap =
        text.size() > name.size() ? text.size() - name.size() : name.size() - text.size();
    if (length_gap > limit) continue;  // the distance is at least the length difference
    const std::size_t d = edit_distance(name, text);
    if (d < best_distance) {
      best_distance = d;
      best = std::string(text);
    }
  }
  return best;
}

template <class Range>
std::string hint_for(std::string_view name, const Range& candidates) {
  const auto best = nearest(name, candidates);
  return best ? "did you mean `" + *best + "`?" : std::string();
}
}  // namespace

std::optional<std::string> nearest_name(std::string_view name,
                                        std::span<const std::string_view> candidates) {
  return nearest(name, candidates);
}
std::optional<std::string> nearest_name(std::string_view name,
                                        const std::vector<std::string>& candidates) {
  return nearest(name, candidates);
}
std::string did_you_mean(std::string_view name, std::span<const std::string_view> candidates) {
  return hint_for(name, candidates);
}
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates) {
  return hint_for(name, candidates);
}

}  // namespace setplay::detail
