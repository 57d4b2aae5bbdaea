// Private to libs/core/: the token level of the parser. A Spirit X3 grammar cuts the text
// into flat tokens (byte offsets only, no strings), a batch of whole top-level forms at a
// time; the model builder walks each batch before the next is cut.
#pragma once

#include <cstdint>
#include <memory>
#include <string_view>
#include <vector>

#include "setplay/core/diagnostics.hpp"
#include "setplay/core/model.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::parser {

enum class TokenKind : std::uint8_t {
  open,       // (
  close,      // )
  keyword,    // :name, the text includes the ':'
  word,       // letters, digits and _ . + - : identifiers, numbers, `+`, `-`
  op,         // a run of < > = ! * /
  free_text,  // `:comment ( ... )` as one token, parentheses included
  end,        // the end of the batch (of the input, in the last one); always the last token
};

// 8 bytes, for a file of `(a) ` has three tokens in four bytes: the kind in the top
// three bits and, below them, the length of the token, or for `open` (always one byte
// long) the index of its matching close, or of the end token when it is never closed.
class Token {
 public:
  static constexpr std::uint32_t kFieldLimit = (1u << 29) - 1;  // lengths and indices

  Token() = default;
  Token(TokenKind kind, std::uint32_t first, std::uint32_t last)
      : begin(first), packed_(static_cast<std::uint32_t>(kind) << 29 |
                              (kind == TokenKind::open ? 0 : last - first)) {}

  std::uint32_t begin = 0;
  TokenKind kind() const { return static_cast<TokenKind>(packed_ >> 29); }
  std::uint32_t end() const { return begin + (kind() == TokenKind::open ? 1 : packed_ & kFieldLimit); }
  std::uint32_t match() const { return packed_ & kFieldLimit; }  // open only
  void set_match(std::uint32_t index) { packed_ = (packed_ & ~kFieldLimit) | index; }

 private:
  std::uint32_t packed_ = static_cast<std::uint32_t>(TokenKind::end) << 29;
};
static_assert(sizeof(Token) == 8);

struct TokenStream {
  std::vector<Token> tokens;      // the current batch's, indices from 0
  std::vector<Comment> comments;  // `;` comments in source order, kept out of the tokens
  bool last_batch = false;        // its end token is the end of the input
  bool unclosed = false;          // the input ended inside an open parenthesis (reported)
  bool too_deep = false;          // some nesting crossed the limit (reported)
  bool truncated = false;         // more problems than kMaxDiagnostics; the rest were dropped
};

// A binary file must not turn into millions of diagnostics.
inline constexpr std::size_t kMaxDiagnostics = 1000;

// Cuts a text into batches of tokens. A batch ends only between top-level forms, so
// every form lies whole in one batch and an `open`'s match indexes the same batch: the
// builder never sees a batch's end token inside a form, only at the top level (and at
// the real end of a truncated input). Batches are small (a few setplays), so the tokens
// of a 50 MB file never exist at once: the pages the next batch fills are hot.
//
// Never fails: bad bytes, stray `)` and unclosed `(` become diagnostics, appended to
// `diagnostics` as each batch is cut, and the tokens around them are still delivered.
class Tokenizer {
 public:
  Tokenizer(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics);
  ~Tokenizer();
  Tokenizer(const Tokenizer&) = delete;
  Tokenizer& operator=(const Tokenizer&) = delete;

  // The next batch into `stream`: its tokens replace the last batch's and its comments
  // are appended. False, and `stream` untouched, once the last batch was delivered.
  bool next(TokenStream& stream);

 private:
  class Lexer;
  std::unique_ptr<Lexer> lexer_;
};

// True when [begin, end) is well-formed UTF-8; otherwise `bad` is the offending offset.
bool valid_utf8(std::string_view text, std::size_t& bad);

}  // namespace setplay::parser
