// Private to core/: the token level of the parser. A Spirit X3 grammar cuts the text
// into flat tokens (byte offsets only, no strings); the model builder walks them.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "setplay/diagnostics.hpp"
#include "setplay/model.hpp"
#include "setplay/setplay.hpp"

namespace setplay::parser {

enum class TokenKind : std::uint8_t {
  open,       // (
  close,      // )
  keyword,    // :name, the text includes the ':'
  word,       // letters, digits and _ . + - : identifiers, numbers, `+`, `-`
  op,         // a run of < > = ! * /
  free_text,  // `:comment ( ... )` as one token, parentheses included
  end,        // the end of the input; always the last token
};

struct Token {
  std::uint32_t begin = 0;
  std::uint32_t end = 0;
  std::uint32_t match = 0;  // open: index of the matching close (or of the end token)
  TokenKind kind = TokenKind::end;
};

struct TokenStream {
  std::vector<Token> tokens;
  std::vector<Comment> comments;  // `;` comments in source order, kept out of the tokens
  bool unclosed = false;          // the input ended inside an open parenthesis (reported)
  bool too_deep = false;          // some nesting crossed the limit (reported)
  bool truncated = false;         // more problems than kMaxDiagnostics; the rest were dropped
};

// A binary file must not turn into millions of diagnostics.
inline constexpr std::size_t kMaxDiagnostics = 1000;

// Never fails: bad bytes, stray `)` and unclosed `(` become diagnostics, and the tokens
// around them are still delivered.
TokenStream tokenize(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics);

// True when [begin, end) is well-formed UTF-8; otherwise `bad` is the offending offset.
bool valid_utf8(std::string_view text, std::size_t& bad);

}  // namespace setplay::parser
