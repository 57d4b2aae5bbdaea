// The token level of the parser: one Spirit X3 grammar for a token, run token after token
// until a batch is full. Attributes are never built: every token is taken as a pair of
// iterators from raw[] in a semantic action, so the grammar allocates nothing but the
// token vector, which every batch reuses.
#include "parser_lexer.hpp"
#include "setplay/core/diagnostic_codes.hpp"

#include "setplay/core/text_bytes.hpp"

#include <boost/spirit/home/x3.hpp>

#include <algorithm>
#include <array>
#include <string>

namespace setplay::parser {
namespace {

namespace x3 = boost::spirit::x3;

// A class of bytes as a 256-entry table: one load per byte, where x3::char_("a-z...")
// tests a bitset with a range check.
struct ByteClass {
  std::array<bool, 256> member{};
  constexpr explicit ByteClass(std::string_view ranges) {
    for (std::size_t i = 0; i < ranges.size(); ++i) {
      if (i + 2 < ranges.size() && ranges[i + 1] == '-') {
        for (int c = static_cast<unsigned char>(ranges[i]); c <= static_cast<unsigned char>(ranges[i + 2]); ++c)
          member[static_cast<std::size_t>(c)] = true;
        i += 2;
      } else {
        member[static_cast<unsigned char>(ranges[i])] = true;
      }
    }
  }
  constexpr bool operator()(char c) const { return member[static_cast<unsigned char>(c)]; }
};

inline constexpr ByteClass kSpace(" \t\r\n\v\f");
inline constexpr ByteClass kNameChar("A-Za-z0-9_");
inline constexpr ByteClass kWordChar("A-Za-z0-9_.+-");
inline constexpr ByteClass kOpChar("<>=!*/");

// An X3 primitive: one or more bytes of a class, without an attribute (the lexer takes
// tokens through raw[]). The lexer's innermost loop.
struct RunOf : x3::parser<RunOf> {
  using attribute_type = x3::unused_type;
  static constexpr bool has_attribute = false;
  const ByteClass* bytes;
  constexpr explicit RunOf(const ByteClass& of) : bytes(&of) {}
  template <class It, class Context, class RContext, class Attribute>
  bool parse(It& first, const It& last, const Context&, RContext&, Attribute&) const {
    It it = first;
    while (it != last && (*bytes)(*it)) ++it;
    if (it == first) return false;
    first = it;
    return true;
  }
};

}  // namespace

class Tokenizer::Lexer {
 public:
  Lexer(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics)
      : text_(text), limits_(limits), diagnostics_(diagnostics), first_(text.data()) {}

  bool next(TokenStream& stream) {
    if (done_) return false;
    out_ = &stream;
    stream.tokens.clear();
    // Room for a batch and the form that ends it; a giant form grows the vector. Not
    // the whole text's worth: the heap writes at the far end of so large a block too,
    // and every fresh page it touches is one more for the kernel to fault in and zero.
    if (first_ == text_.data()) stream.tokens.reserve(std::min<std::size_t>(text_.size() + 1, 4 * kBatchTokens));
    lex_batch();
    const bool at_end = first_ == text_.data() + text_.size();
    const auto end = offset(first_);
    const auto end_index = static_cast<std::uint32_t>(stream.tokens.size());
    stream.tokens.emplace_back(TokenKind::end, end, end);
    if (!at_end) return true;
    done_ = true;
    stream.last_batch = true;
    if (!open_stack_.empty()) {  // a batch ends inside a form only at the end of the text
      stream.unclosed = true;
      for (std::uint32_t index : open_stack_) stream.tokens[index].set_match(end_index);
      const Token& innermost = stream.tokens[open_stack_.back()];
      const LineColumn where = SourceMap(text_).locate(innermost.begin);
      report(Severity::error, diagnostic_code("E106"),
             "the file ends inside " + std::to_string(open_stack_.size()) +
                 " unclosed `(`; the innermost opened at line " + std::to_string(where.line) +
                 ", column " + std::to_string(where.column),
             {end, end}, "the file looks truncated: add the missing `)`");
    }
    return true;
  }

 private:
  // Enough tokens that a batch is worth its call, few enough that they stay in cache.
  static constexpr std::size_t kBatchTokens = 4096;

  void lex_batch() {
    const char* const last = text_.data() + text_.size();
    const auto on_open = [this](auto& ctx) { open(offset(x3::_attr(ctx).begin())); };
    const auto on_close = [this](auto& ctx) { close(offset(x3::_attr(ctx).begin())); };
    const auto on_keyword = [this](auto& ctx) { push(TokenKind::keyword, x3::_attr(ctx)); };
    const auto on_word = [this](auto& ctx) { push(TokenKind::word, x3::_attr(ctx)); };
    const auto on_op = [this](auto& ctx) { push(TokenKind::op, x3::_attr(ctx)); };
    const auto on_free_text = [this](auto& ctx) {
      const auto& range = x3::_attr(ctx);
      check_text(offset(range.begin()), offset(range.end()));
      push(TokenKind::free_text, range);
    };
    const auto on_comment = [this](auto& ctx) {
      const auto& range = x3::_attr(ctx);
      comment(offset(range.begin()), offset(range.end()));
    };
    const auto on_bad = [this](auto& ctx) { bad_byte(offset(x3::_attr(ctx).begin())); };

    const auto space = RunOf(kSpace);
    // A comment ends at a line end, LF or CR alike: a lone CR (old Mac files) ends it
    // too, so its text never holds a CR that the printer would have to turn into a space.
    const auto comment_text = x3::raw[';' >> *~x3::char_("\r\n")][on_comment];
    const auto open_paren = x3::raw[x3::lit('(')][on_open];
    const auto close_paren = x3::raw[x3::lit(')')][on_close];
    // SPlanner's `:comment ( free text )`: anything but `)` between the parentheses.
    const auto free_text =
        x3::raw[x3::lit(":comment") >> !RunOf(kNameChar) >> -space >> '(' >> *~x3::char_(')') >> ')']
               [on_free_text];
    const auto keyword = x3::raw[':' >> RunOf(kNameChar)][on_keyword];
    const auto word = x3::raw[RunOf(kWordChar)][on_word];
    const auto op = x3::raw[RunOf(kOpChar)][on_op];
    const auto bad = x3::raw[x3::char_][on_bad];

    // Blanks, then one token: `bad` takes any byte, so only blanks at the end of the text
    // fail. The most frequent tokens come first; `:comment` before any other keyword.
    const auto token =
        -space >> (word | open_paren | close_paren | free_text | keyword | comment_text | op | bad);
    // A batch ends after the top-level form that fills it (top-level words, which only
    // junk has, never end one).
    batch_full_ = false;
    const char* at = first_;  // a local, which the grammar's loops keep in a register
    while (at != last && !batch_full_)
      if (!x3::parse(at, last, token)) at = last;  // nothing but blanks was left
    first_ = at;
  }

  template <class It>
  std::uint32_t offset(It it) const {
    return static_cast<std::uint32_t>(&*it - text_.data());
  }
  template <class Range>
  void push(TokenKind kind, const Range& range) {
    out_->tokens.emplace_back(kind, offset(range.begin()), offset(range.end()));
  }

  [[gnu::always_inline]] void open(std::uint32_t at) {
    open_stack_.push_back(static_cast<std::uint32_t>(out_->tokens.size()));
    out_->tokens.emplace_back(TokenKind::open, at, at + 1);
    if (open_stack_.size() > limits_.max_depth && !depth_reported_) too_deep(at);
  }
  [[gnu::cold]] void too_deep(std::uint32_t at) {
    depth_reported_ = true;
    out_->too_deep = true;
    report(Severity::error, diagnostic_code("E105"),
           "parentheses nested deeper than " + std::to_string(limits_.max_depth) + " levels",
           {at, at + 1}, "no setplay needs this depth; is a `)` missing?");
  }

  [[gnu::always_inline]] void close(std::uint32_t at) {
    if (open_stack_.empty()) return stray_close(at);
    out_->tokens[open_stack_.back()].set_match(static_cast<std::uint32_t>(out_->tokens.size()));
    open_stack_.pop_back();
    out_->tokens.emplace_back(TokenKind::close, at, at + 1);
    if (open_stack_.empty()) {  // a top-level form ends: the batch may end after it
      depth_reported_ = false;
      batch_full_ = out_->tokens.size() >= kBatchTokens;
    }
  }
  [[gnu::cold]] void stray_close(std::uint32_t at) {
    report(Severity::error, diagnostic_code("E107"), "`)` without a matching `(`", {at, at + 1});
  }

  void comment(std::uint32_t begin, std::uint32_t end) {
    check_text(begin, end);
    out_->comments.push_back({std::string(text_.substr(begin + 1, end - begin - 1)), {begin, end}});
  }

  // Comments and free text may hold any UTF-8 text, but no NUL and no broken sequence.
  void check_text(std::uint32_t begin, std::uint32_t end) {
    for (std::uint32_t i = begin; i < end;) {
      const auto byte = static_cast<unsigned char>(text_[i]);
      if (byte == 0) {
        report_bad(Severity::error, diagnostic_code("E102"), "NUL byte in the text", i, 1);
        ++i;
      } else if (byte < 0x80) {
        ++i;
      } else if (std::uint32_t width = utf8_sequence_at(text_, i)) {
        i += width;
      } else {
        report_bad(Severity::error, diagnostic_code("E103"), "invalid UTF-8", i, 1);
        ++i;
      }
    }
  }

  void bad_byte(std::uint32_t at) {
    if (at < skip_until_) return;  // a continuation byte of a character already reported
    const auto byte = static_cast<unsigned char>(text_[at]);
    if (byte == 0) return report_bad(Severity::error, diagnostic_code("E102"), "NUL byte in the text", at, 1);
    if (byte >= 0x80) {
      const std::uint32_t width = utf8_sequence_at(text_, at);
      if (width == 0) return report_bad(Severity::error, diagnostic_code("E103"), "invalid UTF-8", at, 1);
      skip_until_ = at + width;
      return report_bad(Severity::error, diagnostic_code("E101"),
                        "unexpected character `" + std::string(text_.substr(at, width)) + "`",
                        at, width);
    }
    report_bad(Severity::error, diagnostic_code("E101"), "unexpected character `" + std::string(1, text_[at]) + "`",
               at, 1);
  }

  // Adjacent bad bytes of one kind make one diagnostic, so a binary file stays readable.
  void report_bad(Severity severity, const char* code, std::string message, std::uint32_t at,
                  std::uint32_t width) {
    if (!diagnostics_.empty() && diagnostics_.back().code == code &&
        diagnostics_.back().span.end == at) {
      diagnostics_.back().span.end = at + width;
      if (code == std::string_view(diagnostic_code("E101"))) diagnostics_.back().message = "unexpected characters";
      return;
    }
    report(severity, code, std::move(message), {at, at + width});
  }

  void report(Severity severity, const char* code, std::string message, Span span,
              std::string hint = {}) {
    if (diagnostics_.size() >= kMaxDiagnostics) {
      out_->truncated = true;
      return;
    }
    diagnostics_.push_back({severity, code, std::move(message), span, std::move(hint)});
  }

  std::string_view text_;
  const ParseLimits& limits_;
  Diagnostics& diagnostics_;
  const char* first_;             // where the next batch begins
  TokenStream* out_ = nullptr;    // the stream the current batch goes to
  std::vector<std::uint32_t> open_stack_;  // indices into the current batch
  bool done_ = false;
  bool batch_full_ = false;
  bool depth_reported_ = false;
  std::uint32_t skip_until_ = 0;
};

Tokenizer::Tokenizer(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics)
    : lexer_(std::make_unique<Lexer>(text, limits, diagnostics)) {}
Tokenizer::~Tokenizer() = default;
bool Tokenizer::next(TokenStream& stream) { return lexer_->next(stream); }

bool valid_utf8(std::string_view text, std::size_t& bad) {
  for (std::size_t i = 0; i < text.size();) {
    const std::uint32_t width = utf8_sequence_at(text, i);
    if (width == 0) {
      bad = i;
      return false;
    }
    i += width;
  }
  return true;
}

}  // namespace setplay::parser
