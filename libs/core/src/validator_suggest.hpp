// "Did you mean ...?" for the validator: the closest known name by edit distance.
#pragma once

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::detail {

// Levenshtein distance that ignores letter case: names are case-sensitive, but a name
// that differs only in case is the likeliest typo of all (`Receiver` for `receiver`).
std::size_t edit_distance(std::string_view a, std::string_view b);

// The candidate nearest to `name`, if it is near enough to be a plausible typo:
// at most a third of the name's length (and at least one edit) away.
std::optional<std::string> nearest_name(std::string_view name,
                                        std::span<const std::string_view> candidates);
std::optional<std::string> nearest_name(std::string_view name,
                                        const std::vector<std::string>& candidates);

// "did you mean `x`?" or an empty string.
std::string did_you_mean(std::string_view name, std::span<const std::string_view> candidates);
std::string did_you_mean(std::string_view name, const std::vector<std::string>& candidates);

}  // namespace setplay::detail
