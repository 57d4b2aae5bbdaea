// The text-patch kit every editor shares: a patch replaces one byte range of a text, a
// splice is one of several disjoint replacements that merge into one patch, and undo is
// the inverse patch. The setplay edits (core's edit engine), the scenario edits and the
// strategy edits all end in one Patch; pure text, no I/O, below core.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::text_patch {

// Replace the bytes [begin, end) of the text by `replacement`.
struct Patch {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::string replacement;
  bool operator==(const Patch&) const = default;
  bool empty() const { return begin == end && replacement.empty(); }
};

// Replace the bytes [begin, end) by `text`: one of the disjoint pieces of one edit.
struct Splice {
  std::uint32_t begin = 0, end = 0;
  std::string text;
};

// The text with `patch` applied. A patch outside the text is clamped to its end.
std::string apply_patch(std::string_view text, const Patch& patch);
// The patch that turns apply_patch(text, patch) back into `text`.
Patch inverse(std::string_view text, const Patch& patch);

// No two splices overlap (an insertion may touch a neighbour).
bool disjoint(const std::vector<Splice>& splices);
// The disjoint splices as one patch from the first to the last, the bytes between them
// copied; order does not matter (sorted by position here).
Patch merge(std::string_view text, std::vector<Splice> splices);

}  // namespace setplay::text_patch
