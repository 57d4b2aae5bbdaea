// Private to core/: the lexical rules that the parser, the printer and the JSON decoder
// must agree on, written once so that what one accepts the others write and read back.
#pragma once

#include <string>
#include <string_view>

namespace setplay::text_rules {

// Identifiers are letters, digits, `_` and `-` (case-sensitive).
inline bool is_name_char(char c) {
  return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || (c >= '0' && c <= '9') || c == '_' ||
         c == '-';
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

// std::visit over several lambdas.
template <class... F>
struct Overloaded : F... {
  using F::operator()...;
};
template <class... F>
Overloaded(F...) -> Overloaded<F...>;

}  // namespace setplay::text_rules
