// The patch, splice and merge of setplay/support/text_patch.hpp.
#include "setplay/support/text_patch.hpp"

#include <algorithm>
#include <utility>

namespace setplay::text_patch {

std::string apply_patch(std::string_view text, const Patch& patch) {
  const std::size_t begin = std::min<std::size_t>(patch.begin, text.size());
  const std::size_t end = std::clamp<std::size_t>(patch.end, begin, text.size());
  std::string out;
  out.reserve(text.size() - (end - begin) + patch.replacement.size());
  out.append(text.substr(0, begin));
  out += patch.replacement;
  out.append(text.substr(end));
  return out;
}

Patch inverse(std::string_view text, const Patch& patch) {
  const std::size_t begin = std::min<std::size_t>(patch.begin, text.size());
  const std::size_t end = std::clamp<std::size_t>(patch.end, begin, text.size());
  Patch back;
  back.begin = static_cast<std::uint32_t>(begin);
  back.end = static_cast<std::uint32_t>(begin + patch.replacement.size());
  back.replacement = std::string(text.substr(begin, end - begin));
  return back;
}

bool disjoint(const std::vector<Splice>& splices) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> spans;
  spans.reserve(splices.size());
  for (const Splice& s : splices) spans.emplace_back(s.begin, s.end);
  std::sort(spans.begin(), spans.end());
  for (std::size_t i = 1; i < spans.size(); ++i)
    if (spans[i].first < spans[i - 1].second) return false;
  return true;
}

Patch merge(std::string_view text, std::vector<Splice> splices) {
  // By begin, then end: an insertion comes before a replacement that starts where it is.
  std::sort(splices.begin(), splices.end(),
            [](const Splice& a, const Splice& b) { return a.begin < b.begin || (a.begin == b.begin && a.end < b.end); });
  Patch patch;
  if (splices.empty()) return patch;
  patch.begin = splices.front().begin;
  std::uint32_t at = patch.begin;
  for (const Splice& s : splices) {
    patch.replacement.append(text.substr(at, s.begin - at));
    patch.replacement += s.text;
    at = std::max(at, s.end);
  }
  patch.end = at;
  return patch;
}

}  // namespace setplay::text_patch
