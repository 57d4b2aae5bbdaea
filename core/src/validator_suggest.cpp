#include "validator_suggest.hpp"

#include <algorithm>
#include <cctype>

namespace setplay::detail {

namespace {
bool same_letter(char a, char b) {
  return std::tolower(static_cast<unsigned char>(a)) == std::tolower(static_cast<unsigned char>(b));
}
}  // namespace

// Optimal string alignment: insertions, deletions, substitutions and swaps of two
// neighbours (`fsat` for `fast`) each cost one.
std::size_t edit_distance(std::string_view a, std::string_view b) {
  const std::size_t columns = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * columns);
  const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * columns + j]; };
  for (std::size_t i = 0; i <= a.size(); ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= b.size(); ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = same_letter(a[i - 1], b[j - 1]) ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && same_letter(a[i - 1], b[j - 2]) && same_letter(a[i - 2], b[j - 1]))
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
    }
  }
  return at(a.size(), b.size());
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
