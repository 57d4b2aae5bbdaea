// Private to libs/core/: the lexical rules that the parser, the printer and the JSON decoder
// must agree on, written once so that what one accepts the others write and read back.
#pragma once

#include <cstring>
#include <string>
#include <string_view>

namespace setplay::text_rules {

// Identifiers are letters, digits, `_` and `-` (case-sensitive).
inline bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
}

// A name (role, setplay, parameter, region, variable, play mode, extension head): one or
// more name characters. Parser and JSON decoder both use this, so text -> JSON -> text
// keeps every name the parser accepts, `3x` and `-` too.
inline bool is_name(std::string_view text) {
  if (text.empty()) return false;
  for (char c : text)
    if (!is_name_char(c)) return false;
  return true;
}

// Whether a word is meant as a number: it starts like one. Where a number may stand,
// such a word is read as a number, never as a parameter name.
inline bool looks_numeric(std::string_view text) {
  const std::size_t i = !text.empty() && (text[0] == '+' || text[0] == '-') ? 1 : 0;
  return i < text.size() && ((text[i] >= '0' && text[i] <= '9') || text[i] == '.');
}

// `:comment ( ... )` text as the model keeps it: trimmed, each whitespace run one space,
// so that printing and reading it back is a fixed point whatever the line breaks were.
inline std::string normalized_free_text(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  bool pending_space = false;
  for (char c : text) {
    if (c == ' ' || c == '\t' || c == '\r' || c == '\n' || c == '\v' || c == '\f') {
      pending_space = !out.empty();
      continue;
    }
    if (pending_space) out += ' ';
    pending_space = false;
    out += c;
  }
  return out;
}

// Byte equality, inlined: `a == b` on string_views calls compare() out of line, and the
// parser and the vocabulary lookups ask it of nearly every token. Most words of equal
// length differ in their first byte.
[[gnu::always_inline]] inline bool same_text(std::string_view a, std::string_view b) {
  return a.size() == b.size() &&
         (b.empty() || (a[0] == b[0] && std::memcmp(a.data(), b.data(), b.size()) == 0));
}

// A message of several pieces in one allocation: each `+` of `a + b + c` past the first
// piece's capacity reallocates and copies (a third of `check`'s allocations were these).
template <class... Pieces>
std::string concat(const Pieces&... pieces) {
  const std::string_view views[] = {std::string_view(pieces)...};
  std::size_t size = 0;
  for (std::string_view view : views) size += view.size();
  std::string out;
  out.reserve(size);
  for (std::string_view view : views) out.append(view);
  return out;
}

// std::visit over several lambdas.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace setplay::text_rules
