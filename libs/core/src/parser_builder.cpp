// The model builder: a recursive descent over the token stream of parser_lexer.cpp.
// Every construct is `(head :field value ...)` or `(head positional ...)`; fields come in
// any order. An error throws SyntaxError after it is recorded, and the nearest recovery
// point (a setplay or step field, a step, a setplay) skips to the next boundary.
#include "parser_builder.hpp"
#include "setplay/core/diagnostic_codes.hpp"

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <initializer_list>
#include <limits>
#include <optional>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include "setplay/core/vocabulary.hpp"
#include "structure_fields.hpp"
#include "text_rules.hpp"

namespace setplay::parser {

// A field the form does not have (a default argument below: clang wants the immediate
// call of diagnostic_code outside the parameter list).
constexpr const char* kUnknownFieldCode = diagnostic_code("E112");

namespace {

struct SyntaxError {};  // thrown after the diagnostic is recorded (or knowingly without one)

// One `:key` a construct accepts. Aliases (old spellings) share the id of the canonical key.
struct FieldSpec {
  std::string_view key;
  std::uint8_t id;
  std::string_view what;  // "the step id", for "expected ... after the step id"
};

template <std::size_t N>
using Fields = std::array<FieldSpec, N>;

constexpr std::uint32_t bit(std::uint8_t id) { return 1u << id; }
constexpr std::uint32_t kAllFields = ~0u;

// ------------------------------------------------------------------------ field tables
// The four structural nodes' fields come from structure_fields.hpp: the field id is the
// structure::Field, aliases included.
using SF = structure::Field;
constexpr std::uint32_t bit(SF field) { return bit(static_cast<std::uint8_t>(field)); }

template <structure::Node node>
constexpr Fields<structure::row_count(node)> structure_fields() {
  Fields<structure::row_count(node)> specs{};
  std::size_t i = 0;
  for (const structure::FieldInfo& row : structure::kFields)
    if (row.node == node) specs[i++] = {row.keyword, static_cast<std::uint8_t>(row.field), row.what};
  return specs;
}
constexpr auto kSetplayFields = structure_fields<structure::Node::setplay>();
constexpr auto kStepFields = structure_fields<structure::Node::step>();
constexpr auto kTransitionFields = structure_fields<structure::Node::transition>();
constexpr auto kDirectiveFields = structure_fields<structure::Node::directive>();

// An action's and a condition's keyword arguments come from vocabulary.hpp's rows: the
// field id is the ActionArgument or ConditionArgument, so a shape's row gives the allowed
// and needed masks directly.
template <class Argument>
constexpr std::uint8_t field_id(Argument argument) { return static_cast<std::uint8_t>(argument); }

template <std::size_t N, class Rows>
Fields<N> argument_fields(const Rows& rows) {
  Fields<N> specs{};
  for (const auto& info : rows) specs[field_id(info.argument)] = {info.keyword, field_id(info.argument), info.what};
  return specs;
}
const Fields<kConditionArgumentCount>& condition_fields() {
  static const auto table = argument_fields<kConditionArgumentCount>(condition_arguments());
  return table;
}
const Fields<kActionArgumentCount>& action_fields() {
  static const auto table = argument_fields<kActionArgumentCount>(action_arguments());
  return table;
}

// The keyword arguments of a shape, as field masks; positional ones are read apart.
// `either`: the shape's one-of group (bto's :region | :players).
struct ArgumentMasks {
  std::uint32_t allowed = 0, needed = 0, either = 0;
};
template <class Shape, class Info>
ArgumentMasks keyword_masks(const Shape& shape, Info&& info_of) {
  ArgumentMasks masks;
  for (const auto& p : shape.arguments()) {
    if (info_of(p.argument).keyword.empty()) continue;
    masks.allowed |= bit(field_id(p.argument));
    if (p.required) masks.needed |= bit(field_id(p.argument));
    if (p.either) masks.either |= bit(field_id(p.argument));
  }
  return masks;
}
ArgumentMasks keyword_masks(const ConditionShape& shape) { return keyword_masks(shape, condition_argument); }
ArgumentMasks keyword_masks(const ActionShape& shape) { return keyword_masks(shape, action_argument); }

enum PointField : std::uint8_t { pt_x, pt_y, pt_player, pt_pt, pt_name, pt_value };
constexpr Fields<6> kPointFields{{
    {"x", pt_x, "`:x`"},
    {"y", pt_y, "`:y`"},
    {"player", pt_player, "the player"},
    {"pt", pt_pt, "the origin point"},
    {"name", pt_name, "the name"},
    {"value", pt_value, "the value"},
}};

enum RegionField : std::uint8_t {
  rg_name, rg_value, rg_center, rg_radius_small, rg_radius_large, rg_angle_begin, rg_angle_span,
  rg_points
};
constexpr Fields<8> kRegionFields{{
    {"name", rg_name, "the name"},
    {"value", rg_value, "the value"},
    {"center", rg_center, "the centre"},
    {"radius_small", rg_radius_small, "`:radius_small`"},
    {"radius_large", rg_radius_large, "`:radius_large`"},
    {"angle_begin", rg_angle_begin, "`:angle_begin`"},
    {"angle_span", rg_angle_span, "`:angle_span`"},
    {"points", rg_points, "the points"},
}};

enum PlayerField : std::uint8_t { pl_role, pl_team, pl_number };
constexpr Fields<4> kPlayerFields{{
    {"roleName", pl_role, "the role name"},
    {"team", pl_team, "the team"},
    {"number", pl_number, "the number"},
    {"name", pl_role, "the role name"},  // thesis BNF
}};

enum ParameterField : std::uint8_t { pa_name, pa_type };
constexpr Fields<2> kParameterFields{{
    {"name", pa_name, "the name"},
    {"type", pa_type, "the type"},
}};

// ---------------------------------------------------------------------- small helpers
using text_rules::is_name_char;

// The JSON decoder shares these rules, so both read the same names.
bool is_identifier(std::string_view text) { return text_rules::is_name(text); }
using text_rules::looks_numeric;

bool is_digit(char c) { return c >= '0' && c <= '9'; }

bool to_double(std::string_view text, double& value) {
  if (!text.empty() && text[0] == '+') text.remove_prefix(1);
  if (text.empty() || !(is_digit(text[0]) || text[0] == '.' ||
                        (text[0] == '-' && text.size() > 1 &&
                         (is_digit(text[1]) || text[1] == '.'))))
    return false;  // no inf, nan or double signs
  const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
  return error == std::errc() && end == text.data() + text.size();
}

std::string quoted(std::string_view text) {
  constexpr std::size_t kMaxShown = 40;
  if (text.size() > kMaxShown) return "`" + std::string(text.substr(0, kMaxShown)) + "...`";
  return "`" + std::string(text) + "`";
}

// "`a`, `b` or `c`"
std::string one_of(std::span<const std::string_view> items) {
  std::string out;
  std::size_t i = 0;
  for (std::string_view item : items) {
    if (i > 0) out += (i + 1 == items.size()) ? " or " : ", ";
    out += "`";
    out += item;
    out += "`";
    ++i;
  }
  return out;
}
std::string one_of(std::initializer_list<std::string_view> items) {
  return one_of(std::span<const std::string_view>(items.begin(), items.size()));
}

// The `:comment ( ... )` text, trimmed, every run of whitespace (line ends too) made one
// space: the library reads files as one joined line, and printing stays idempotent.
using text_rules::normalized_free_text;

CompareOp mirrored(CompareOp op) {
  switch (op) {
    case CompareOp::lt: return CompareOp::gt;
    case CompareOp::le: return CompareOp::ge;
    case CompareOp::ge: return CompareOp::le;
    case CompareOp::gt: return CompareOp::lt;
    default: return op;
  }
}

bool is_point_head(std::string_view head) {
  using text_rules::same_text;
  return same_text(head, "pt") || same_text(head, "ptRel") || same_text(head, "ptVar") ||
         same_text(head, "+") || same_text(head, "-") || same_text(head, "*") || same_text(head, "/");
}

bool is_compare_subject(std::string_view word) {
  const ConditionShape* shape = find_condition(word);
  return shape != nullptr && shape->kind == ConditionKind::compare;
}

// ---------------------------------------------------------------------------- builder
class Builder {
 public:
  Builder(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics)
      : text_(text), tokenizer_(text, limits, diagnostics), limits_(limits),
        diagnostics_(diagnostics) {
    tokenizer_.next(stream_);
  }

  // `each`: hands every setplay over once built (recovered ones too) and keeps none.
  Document document(const SetplayHandler* each = nullptr) {
    Document doc;
    std::size_t built = 0;
    bool in_junk = false;
    for (;;) {
      if (tok().kind() == TokenKind::end) {
        if (!next_batch()) break;
        if (each == nullptr) reserve_setplays(doc.setplays);
        continue;
      }
      if (tok().kind() == TokenKind::open && head_is("setplay")) {
        in_junk = false;
        const std::uint32_t open_index = pos_;
        const std::size_t depth = depth_;
        ++built;
        try {
          setplay(doc.setplays.emplace_back());
        } catch (const SyntaxError&) {
          depth_ = depth;
          skip_past(open_index);
        }
        if (each != nullptr) {
          (*each)(doc.setplays.back(), tok().begin);
          doc.setplays.pop_back();
        }
        continue;
      }
      if (!in_junk) {
        report(Severity::error, diagnostic_code("E110"),
               built == 0
                   ? "expected `(setplay`, found " + describe(pos_)
                   : "expected `(setplay` or the end of the file after the last setplay, found " +
                         describe(pos_),
               token_span(pos_));
      }
      in_junk = true;
      skip_form();
    }
    take_comments(static_cast<std::uint32_t>(text_.size()) + 1, doc.trailing_comments);
    if (built == 0 && !has_errors(diagnostics_)) {
      const auto end = static_cast<std::uint32_t>(text_.size());
      report(Severity::error, diagnostic_code("E111"), "the file contains no setplay", {end, end},
             "a setplay file holds one or more `(setplay :name N ...)`");
    }
    if (dropped_error_ || dropped_warning_ || stream_.truncated) {
      const bool errors = dropped_error_ || stream_.truncated;
      diagnostics_.push_back({errors ? Severity::error : Severity::warning,
                              errors ? diagnostic_code("E199") : diagnostic_code("W199"),
                              std::string(errors ? "too many problems" : "too many warnings") +
                                  "; only the first " + std::to_string(kMaxDiagnostics) +
                                  " are reported",
                              {static_cast<std::uint32_t>(text_.size()),
                               static_cast<std::uint32_t>(text_.size())},
                              {}});
    }
    return doc;
  }

 private:
  // ------------------------------------------------------------------ token access
  // At the end token of a batch (only ever met between top-level forms): false at the
  // end of the text, else on to the first token of the next batch. Comments not yet
  // taken are kept: they come before the next batch's tokens.
  bool next_batch() {
    if (stream_.last_batch) return false;
    stream_.comments.erase(stream_.comments.begin(),
                           stream_.comments.begin() + static_cast<std::ptrdiff_t>(next_comment_));
    next_comment_ = 0;
    tokenizer_.next(stream_);
    pos_ = 0;
    return true;
  }
  // Room for the batch's setplays, growing geometrically: batches are small.
  void reserve_setplays(std::vector<Setplay>& setplays) const {
    const std::size_t needed = setplays.size() + count_setplays();
    if (needed > setplays.capacity()) setplays.reserve(std::max(needed, 2 * setplays.capacity()));
  }

  const Token& tok() const { return toks_[pos_]; }
  const Token& tok_at(std::uint32_t index) const { return toks_[index]; }
  // Tokens lie inside the text: no bounds check (substr's would throw).
  std::string_view text_of(const Token& t) const { return {text_.data() + t.begin, t.end() - t.begin}; }
  std::string_view text_of(std::uint32_t index) const { return text_of(toks_[index]); }
  Span token_span(std::uint32_t index) const { return {toks_[index].begin, toks_[index].end()}; }
  Span form_span(std::uint32_t open_index) const {
    return {toks_[open_index].begin, toks_[toks_[open_index].match()].end()};
  }
  // Inlined, and for a literal of known length, so that the compiler compares the bytes
  // in place: the builder asks these of nearly every token (a call to memcmp each, before).
  [[gnu::always_inline]] bool is_word(std::string_view text) const {
    return tok().kind() == TokenKind::word && text_rules::same_text(text_of(tok()), text);
  }
  template <std::size_t N>
  [[gnu::always_inline]] bool is_word(const char (&text)[N]) const {
    return is_word(std::string_view(text, N - 1));
  }
  // Whether the current token opens a form whose head is `head`.
  [[gnu::always_inline]] bool head_is(std::string_view head) const {
    return tok().kind() == TokenKind::open && text_rules::same_text(text_of(pos_ + 1), head) &&
           toks_[pos_ + 1].kind() != TokenKind::free_text;
  }
  template <std::size_t N>
  [[gnu::always_inline]] bool head_is(const char (&head)[N]) const {
    return head_is(std::string_view(head, N - 1));
  }

  std::string describe(std::uint32_t index) const {
    const Token& t = toks_[index];
    switch (t.kind()) {
      case TokenKind::end: return "the end of the file";
      case TokenKind::open: {
        const Token& next = toks_[index + 1];
        if (next.kind() == TokenKind::word || next.kind() == TokenKind::op)
          return quoted("(" + std::string(text_of(next)));
        return "`(`";
      }
      case TokenKind::free_text: return quoted(":comment");
      default: return quoted(text_of(t));
    }
  }

  // ----------------------------------------------------------------------- errors
  void report(Severity severity, const char* code, std::string message, Span span,
              std::string hint = {}) {
    if (diagnostics_.size() >= kMaxDiagnostics) {
      (severity == Severity::error ? dropped_error_ : dropped_warning_) = true;
      return;
    }
    diagnostics_.push_back({severity, code, std::move(message), span, std::move(hint)});
  }
  void warn(const char* code, std::string message, Span span, std::string hint = {}) {
    report(Severity::warning, code, std::move(message), span, std::move(hint));
  }
  [[noreturn]] void fail(const char* code, std::string message, Span span, std::string hint = {}) {
    report(Severity::error, code, std::move(message), span, std::move(hint));
    throw SyntaxError{};
  }
  // At the end token of a truncated file the lexer has already said what is wrong.
  [[noreturn]] void fail_expected(const char* code, std::string_view what, std::string hint = {}) {
    if (tok().kind() == TokenKind::end && stream_.unclosed) throw SyntaxError{};
    fail(code, "expected " + std::string(what) + ", found " + describe(pos_), token_span(pos_),
         std::move(hint));
  }

  // ------------------------------------------------------------------- navigation
  std::uint32_t open_form() {
    if (tok().kind() != TokenKind::open) fail_expected(diagnostic_code("E110"), "`(`");
    if (++depth_ > limits_.max_depth) throw SyntaxError{};  // E105 came from the lexer
    return pos_++;
  }
  // The head word of the form just opened.
  std::string_view head(std::string_view what) {
    if (tok().kind() != TokenKind::word && tok().kind() != TokenKind::op) fail_expected(diagnostic_code("E110"), what);
    return text_of(toks_[pos_++]);
  }
  void close_form(std::uint32_t open_index, std::string_view after) {
    if (tok().kind() != TokenKind::close) {
      fail_expected(diagnostic_code("E110"), "`)` after " + std::string(after));
    }
    (void)open_index;
    ++pos_;
    --depth_;
  }
  // Moves past the form opened at open_index (or to the end of a truncated file).
  void skip_past(std::uint32_t open_index) {
    pos_ = toks_[open_index].match();
    if (tok().kind() == TokenKind::close) ++pos_;
  }
  void skip_form() {
    if (tok().kind() == TokenKind::open) return skip_past(pos_);
    if (tok().kind() != TokenKind::end) ++pos_;
  }
  // After an error in a field's value: on to the next `:key` or `)` of the same form.
  void skip_field(std::uint32_t key_index) {
    pos_ = key_index + 1;
    while (tok().kind() != TokenKind::keyword && tok().kind() != TokenKind::free_text &&
           tok().kind() != TokenKind::close && tok().kind() != TokenKind::end)
      skip_form();
  }

  // ----------------------------------------------------------------------- fields
  template <std::size_t N>
  std::string expected_fields(const Fields<N>& specs, std::uint32_t allowed, std::uint32_t seen,
                              bool with_close) const {
    std::string out;
    std::uint32_t listed = 0;
    std::vector<std::string_view> keys;
    for (const FieldSpec& spec : specs) {
      if (!(allowed & bit(spec.id)) || (seen & bit(spec.id)) || (listed & bit(spec.id))) continue;
      listed |= bit(spec.id);
      keys.push_back(spec.key);
    }
    for (std::size_t i = 0; i < keys.size(); ++i) {
      if (i > 0) out += (i + 1 == keys.size() && !with_close) ? " or " : ", ";
      out += "`:";
      out += keys[i];
      out += "`";
    }
    if (with_close) out += keys.empty() ? "`)`" : " or `)`";
    return out;
  }

  // Reads `:key value` pairs up to the `)` of the form opened at open_index (not consumed).
  // on_field(id, key_index) reads the value. With `recover`, a bad field is reported and
  // skipped and the loop goes on; otherwise the first error propagates.
  template <std::size_t N, class OnField>
  std::uint32_t fields(const Fields<N>& specs, std::uint32_t open_index, bool recover,
                       OnField&& on_field, std::uint32_t allowed = kAllFields,
                       const char* unknown_code = kUnknownFieldCode) {
    std::uint32_t seen = 0;
    std::string_view after;  // what the last field was; empty: right after the head
    const auto after_text = [&] {
      return after.empty() ? construct_of(open_index) : std::string(after);
    };
    bool in_junk = false;
    for (;;) {
      const Token& t = tok();
      if (t.kind() == TokenKind::close) return seen;
      if (t.kind() == TokenKind::end) {
        if (recover) return seen;
        fail_expected(diagnostic_code("E110"), "`)`");
      }
      if (t.kind() == TokenKind::keyword || t.kind() == TokenKind::free_text) {
        in_junk = false;
        const std::uint32_t key_index = pos_;
        const std::size_t depth = depth_;
        std::string_view key = t.kind() == TokenKind::free_text ? std::string_view("comment")
                                                              : text_of(t).substr(1);
        const FieldSpec* spec = nullptr;
        for (const FieldSpec& candidate : specs)
          if (text_rules::same_text(candidate.key, key) && (allowed & bit(candidate.id))) spec = &candidate;
        try {
          if (spec == nullptr) {
            fail(unknown_code,
                 quoted(text_of(t).substr(0, key.size() + 1)) + " is not a field of " +
                     construct_of(open_index) + "; expected " +
                     expected_fields(specs, allowed, seen, true),
                 token_span(key_index));
          }
          if (seen & bit(spec->id)) {
            report(Severity::error, diagnostic_code("E113"),
                   quoted(text_of(t).substr(0, key.size() + 1)) + " is given twice in " +
                       construct_of(open_index),
                   token_span(key_index), "the second one is used");
          }
          seen |= bit(spec->id);
          if (t.kind() == TokenKind::keyword) ++pos_;  // free text is key and value in one
          on_field(spec->id, key_index);
          after = spec->what;
        } catch (const SyntaxError&) {
          if (!recover) throw;
          depth_ = depth;
          skip_field(key_index);
        }
        continue;
      }
      if (!recover) {
        fail_expected(diagnostic_code("E110"), expected_fields(specs, allowed, seen, true) + " after " + after_text());
      }
      if (!in_junk) {
        report(Severity::error, diagnostic_code("E110"),
               "expected " + expected_fields(specs, allowed, seen, true) + " after " + after_text() +
                   ", found " + describe(pos_),
               token_span(pos_));
      }
      in_junk = true;
      skip_form();
    }
  }
  // "`(head`" of the form opened at open_index, for messages.
  std::string construct_of(std::uint32_t open_index) const {
    return quoted("(" + std::string(text_of(open_index + 1)));
  }

  void require(bool present, std::uint32_t open_index, std::string_view what) {
    if (!present)
      fail(diagnostic_code("E127"), construct_of(open_index) + " needs " + std::string(what), form_span(open_index));
  }

  // ------------------------------------------------------------------ atoms
  std::uint32_t unsigned_integer(std::string_view what) {
    const Token& t = tok();
    if (t.kind() == TokenKind::word) {
      const std::string_view text = text_of(t);
      std::uint64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (is_digit(text[0]) && error == std::errc() && end == text.data() + text.size() &&
          value <= std::numeric_limits<std::uint32_t>::max()) {
        ++pos_;
        return static_cast<std::uint32_t>(value);
      }
      if (is_digit(text[0]) && end == text.data() + text.size() &&
          (error == std::errc::result_out_of_range || error == std::errc()))
        fail(diagnostic_code("E114"), std::string(what) + " " + quoted(text) + " is too large", token_span(pos_));
    }
    fail_expected(diagnostic_code("E114"), std::string(what) + " (an unsigned integer)");
  }

  std::int64_t signed_integer(std::string_view what) {
    const Token& t = tok();
    if (t.kind() == TokenKind::word) {
      std::string_view text = text_of(t);
      if (text.size() > 1 && text[0] == '+') text.remove_prefix(1);
      std::int64_t value = 0;
      const auto [end, error] = std::from_chars(text.data(), text.data() + text.size(), value);
      if (error == std::errc() && end == text.data() + text.size()) {
        ++pos_;
        return value;
      }
    }
    fail_expected(diagnostic_code("E114"), std::string(what) + " (an integer)");
  }

  // A real number, or the name of an integer/decimal parameter.
  Number number(std::string_view what) {
    const Token& t = tok();
    if (t.kind() == TokenKind::word) {
      const std::string_view text = text_of(t);
      Number n;
      if (looks_numeric(text)) {
        if (to_double(text, n.value)) {
          ++pos_;
          return n;
        }
      } else if (is_identifier(text)) {
        n.param = std::string(text);
        ++pos_;
        return n;
      }
    }
    fail_expected(diagnostic_code("E115"), std::string(what) + " (a number or a parameter name)");
  }

  std::string name(std::string_view what) {
    const Token& t = tok();
    if (t.kind() == TokenKind::word && is_identifier(text_of(t))) return std::string(text_of(toks_[pos_++]));
    fail_expected(diagnostic_code("E116"), std::string(what) + " (letters, digits, `_` and `-`)");
  }

  bool boolean(std::string_view what) {
    if (is_word("true")) return ++pos_, true;
    if (is_word("false")) return ++pos_, false;
    fail_expected(diagnostic_code("E121"), std::string(what) + " (`true` or `false`)");
  }

  // (list E ...) or a single E. Returns whether the list form was written.
  // How many elements (tokens or whole forms) follow `from` up to the `)` of their form.
  std::size_t count_elements(std::uint32_t from) const {
    std::size_t count = 0;
    for (std::uint32_t i = from; toks_[i].kind() != TokenKind::close && toks_[i].kind() != TokenKind::end;
         ++count)
      i = toks_[i].kind() != TokenKind::open                  ? i + 1
          : toks_[toks_[i].match()].kind() == TokenKind::end ? toks_[i].match()  // unclosed
                                                         : toks_[i].match() + 1;
    return count;
  }

  // The batch's top-level forms that are setplays: junk such as `(a) ` reserves nothing.
  std::size_t count_setplays() const {
    std::size_t count = 0;
    for (std::uint32_t i = 0; toks_[i].kind() != TokenKind::end;) {
      if (toks_[i].kind() != TokenKind::open) {
        ++i;
        continue;
      }
      if (toks_[i + 1].kind() == TokenKind::word && text_rules::same_text(text_of(i + 1), "setplay")) ++count;
      const std::uint32_t close = toks_[i].match();
      i = toks_[close].kind() == TokenKind::end ? close : close + 1;
    }
    return count;
  }

  // Sizing a list once spares the model builder most of its reallocations.
  template <class T, class OnElement>
  bool list_or_one(std::vector<T>& out, OnElement&& element) {
    if (head_is("list")) {
      const std::uint32_t open_index = open_form();
      ++pos_;
      out.reserve(out.size() + count_elements(pos_));
      while (tok().kind() != TokenKind::close) {
        if (tok().kind() == TokenKind::end) fail_expected(diagnostic_code("E110"), "`)`");
        element();
      }
      close_form(open_index, "the list");
      return true;
    }
    element();
    return false;
  }

  // --------------------------------------------------------------------- players
  PlayerRef player(std::string_view what = "a player (a role name or `(player :team T :number N)`)") {
    PlayerRef ref;
    const Token& t = tok();
    if (t.kind() == TokenKind::word && is_identifier(text_of(t))) {
      ref.role = std::string(text_of(t));
      ref.span = token_span(pos_++);
      return ref;
    }
    if (head_is("playerRole")) {
      const std::uint32_t open_index = open_form();
      ++pos_;
      const std::uint32_t seen = fields(kPlayerFields, open_index, false,
          [&](std::uint8_t, std::uint32_t) { ref.role = name("a role name"); },
          bit(pl_role));
      require(seen & bit(pl_role), open_index, "`:roleName`");
      ref.span = form_span(open_index);
      close_form(open_index, "the role");
      return ref;
    }
    if (head_is("player")) {
      const std::uint32_t open_index = open_form();
      ++pos_;
      const std::uint32_t seen = fields(kPlayerFields, open_index, false,
          [&](std::uint8_t id, std::uint32_t) {
            if (id == pl_number) {
              ref.number = unsigned_integer("a player number");
            } else if (is_word("our") || is_word("opp")) {
              ref.team = is_word("our") ? Team::our : Team::opp;
              ++pos_;
            } else {
              fail_expected(diagnostic_code("E116"), "a team (`our` or `opp`)");
            }
          },
          bit(pl_team) | bit(pl_number));
      require(seen & bit(pl_team), open_index, "`:team`");
      require(seen & bit(pl_number), open_index, "`:number`");
      ref.span = form_span(open_index);
      close_form(open_index, "the player number");
      return ref;
    }
    fail_expected(diagnostic_code("E120"), what);
  }

  std::vector<PlayerRef> players() {
    std::vector<PlayerRef> out;
    list_or_one(out, [&] { out.push_back(player()); });
    return out;
  }

  // ---------------------------------------------------------------------- points
  Point point() {
    Point p;
    const Token& t = tok();
    if (t.kind() == TokenKind::word && is_identifier(text_of(t)) && !looks_numeric(text_of(t))) {
      p.value = PointParam{std::string(text_of(t))};
      p.span = token_span(pos_++);
      return p;
    }
    if (t.kind() != TokenKind::open) fail_expected(diagnostic_code("E119"), "a point such as `(pt :x 10 :y 5)`");
    const std::uint32_t open_index = open_form();
    const std::uint32_t head_index = pos_;
    const std::string_view h = head("a point such as `(pt :x 10 :y 5)`");
    if (!is_point_head(h)) {
      fail(diagnostic_code("E119"),
           quoted("(" + std::string(h)) + " is not a point; expected " +
               one_of({"(pt", "(ptRel", "(ptVar", "(+"}) + " or a parameter name",
           token_span(head_index));
    }
    point_body(open_index, h, p);
    return p;
  }

  // The rest of a point form after its head, up to and including its `)`.
  void point_body(std::uint32_t open_index, std::string_view h, Point& p) {
    if (text_rules::same_text(h, "pt")) {
      if (is_word("ball")) {
        ++pos_;
        p.value = PointBall{};
      } else {
        PointXY xy;
        PointOfPlayer of;
        const std::uint32_t seen = fields(kPointFields, open_index, false,
            [&](std::uint8_t id, std::uint32_t) {
              if (id == pt_x) xy.x = number("`:x`");
              else if (id == pt_y) xy.y = number("`:y`");
              else of.player = player();
            },
            bit(pt_x) | bit(pt_y) | bit(pt_player));
        if (seen & bit(pt_player)) {
          if (seen & (bit(pt_x) | bit(pt_y)))
            fail(diagnostic_code("E127"), "`(pt` takes `:player` or `:x` and `:y`, not both", form_span(open_index));
          p.value = std::move(of);
        } else {
          require(seen & bit(pt_x), open_index, "`:x` and `:y` (or `ball`, or `:player P`)");
          require(seen & bit(pt_y), open_index, "`:y`");
          p.value = std::move(xy);
        }
      }
      p.span = form_span(open_index);
      close_form(open_index, "the point");
      return;
    }
    if (text_rules::same_text(h, "ptRel")) {
      PointRelative rel;
      const std::uint32_t seen = fields(kPointFields, open_index, false,
          [&](std::uint8_t id, std::uint32_t) {
            if (id == pt_x) rel.x = number("`:x`");
            else if (id == pt_y) rel.y = number("`:y`");
            else *rel.origin = point();
          },
          bit(pt_x) | bit(pt_y) | bit(pt_pt));
      require(seen & bit(pt_x), open_index, "`:x`");
      require(seen & bit(pt_y), open_index, "`:y`");
      require(seen & bit(pt_pt), open_index, "`:pt`");
      p.value = std::move(rel);
    } else if (text_rules::same_text(h, "ptVar")) {
      PointVariable var;
      const std::uint32_t seen = fields(kPointFields, open_index, false,
          [&](std::uint8_t id, std::uint32_t) {
            if (id == pt_name) var.name = name("a point variable name");
            else var.value = Box<Point>(point());
          },
          bit(pt_name) | bit(pt_value));
      require(seen & bit(pt_name), open_index, "`:name`");
      p.value = std::move(var);
    } else {
      PointArithmetic arithmetic;
      arithmetic.op = h[0];
      *arithmetic.lhs = point();
      *arithmetic.rhs = point();
      p.value = std::move(arithmetic);
    }
    p.span = form_span(open_index);
    close_form(open_index, "the point");
  }

  // --------------------------------------------------------------------- regions
  Region region() {
    Region r;
    const Token& t = tok();
    if (t.kind() == TokenKind::word && is_identifier(text_of(t)) && !looks_numeric(text_of(t))) {
      r.value = RegionParam{std::string(text_of(t))};
      r.span = token_span(pos_++);
      return r;
    }
    if (t.kind() != TokenKind::open)
      fail_expected(diagnostic_code("E119"), "a region such as `(regNamed :name field)` or a point");
    const std::uint32_t open_index = open_form();
    const std::uint32_t head_index = pos_;
    const std::string_view h = head("a region such as `(regNamed :name field)` or a point");
    r.span = form_span(open_index);
    if (is_point_head(h)) {
      Point p;
      point_body(open_index, h, p);
      r.value = std::move(p);
      return r;
    }
    if (text_rules::same_text(h, "regNamed")) {
      RegionNamed named;
      const std::uint32_t seen = fields(kRegionFields, open_index, false,
          [&](std::uint8_t, std::uint32_t) { named.name = name("a region name"); }, bit(rg_name));
      require(seen & bit(rg_name), open_index, "`:name`");
      r.value = std::move(named);
    } else if (text_rules::same_text(h, "regVar")) {
      RegionVariable var;
      const std::uint32_t seen = fields(kRegionFields, open_index, false,
          [&](std::uint8_t id, std::uint32_t) {
            if (id == rg_name) var.name = name("a region variable name");
            else var.value = Box<Region>(region());
          },
          bit(rg_name) | bit(rg_value));
      require(seen & bit(rg_name), open_index, "`:name`");
      r.value = std::move(var);
    } else if (text_rules::same_text(h, "arc")) {
      Arc arc;
      const std::uint32_t seen = fields(kRegionFields, open_index, false,
          [&](std::uint8_t id, std::uint32_t) {
            switch (id) {
              case rg_center: arc.center = point(); break;
              case rg_radius_small: arc.radius_small = number("`:radius_small`"); break;
              case rg_radius_large: arc.radius_large = number("`:radius_large`"); break;
              case rg_angle_begin: arc.angle_begin = number("`:angle_begin`"); break;
              default: arc.angle_span = number("`:angle_span`"); break;
            }
          },
          bit(rg_center) | bit(rg_radius_small) | bit(rg_radius_large) | bit(rg_angle_begin) |
              bit(rg_angle_span));
      const std::uint32_t all = bit(rg_center) | bit(rg_radius_small) | bit(rg_radius_large) |
                                bit(rg_angle_begin) | bit(rg_angle_span);
      if ((seen & all) != all) {
        fail(diagnostic_code("E127"),
             "`(arc` needs all of " +
                 expected_fields(kRegionFields, all & ~seen, 0, false),
             form_span(open_index), "the FC Portugal library crashes on an incomplete arc");
      }
      r.value = std::move(arc);
    } else if (text_rules::same_text(h, "triang") || text_rules::same_text(h, "rec")) {
      std::vector<Point> points;
      const std::uint32_t seen = fields(kRegionFields, open_index, false,
          [&](std::uint8_t, std::uint32_t) {
            const std::uint32_t list_index = pos_;
            list_or_one(points, [&] { points.push_back(point()); });
            warn_spaced_point_list_close(list_index);
          },
          bit(rg_points));
      require(seen & bit(rg_points), open_index, "`:points`");
      if (text_rules::same_text(h, "rec")) r.value = Rectangle{std::move(points)};
      else r.value = Triangle{std::move(points)};
    } else {
      fail(diagnostic_code("E119"),
           quoted("(" + std::string(h)) + " is not a region; expected " +
               one_of({"(regNamed", "(regVar", "(arc", "(triang", "(rec"}) +
               ", a point or a parameter name",
           token_span(head_index));
    }
    close_form(open_index, "the region");
    return r;
  }

  // The FC Portugal library rejects a rec/triang whose point list has anything between
  // its last point and the `)` closing the list (`(pt :x 3 :y 4) ))`), although it
  // writes that spacing itself (docs/language.md).
  void warn_spaced_point_list_close(std::uint32_t list_index) {
    const Token& open = toks_[list_index];
    if (open.kind() != TokenKind::open || !text_rules::same_text(text_of(list_index + 1), "list")) return;
    const std::uint32_t close_index = open.match();
    if (close_index != pos_ - 1 || close_index < list_index + 3) return;  // an empty list
    const std::uint32_t gap_begin = toks_[close_index - 1].end();
    const std::uint32_t gap_end = toks_[close_index].begin;
    if (gap_begin == gap_end) return;
    warn(diagnostic_code("W106"), "space before the `)` that closes a rec/triang point list",
         Span{gap_begin, toks_[close_index].end()},
         "the FC Portugal library rejects the setplay; write the last point and `))` "
         "together, e.g. `(pt :x 3 :y 4)))` (`setplay fmt` does)");
  }

  // A positional list up to the form's `)`: `(seq A A ...)`, `(and C C ...)`, each item
  // or a `(list ...)` of them.
  template <class List, class ReadOne>
  void rest_of_form(List& list, ReadOne&& read_one) {
    list.reserve(count_elements(pos_));
    while (tok().kind() != TokenKind::close) {
      if (tok().kind() == TokenKind::end) fail_expected(diagnostic_code("E110"), "`)`");
      list_or_one(list, read_one);
    }
  }

  // --------------------------------------------------------------------- actions
  Action action() {
    Action a;
    if (tok().kind() != TokenKind::open) fail_expected(diagnostic_code("E117"), "an action such as `(pos :region R)`");
    const std::uint32_t open_index = open_form();
    const std::uint32_t head_index = pos_;
    const std::string_view h = head("an action name");
    a.span = form_span(open_index);
    const ActionShape* shape = find_action(h);
    if (shape == nullptr) {
      extension_action(open_index, head_index, a);
      return a;
    }
    a.kind = shape->kind;
    a.name = std::string(shape->name);
    bool positional = false;
    for (const ActionParameter& p : shape->arguments()) {
      switch (p.argument) {
        case ActionArgument::value: a.value = number("the value"); break;
        case ActionArgument::actions:
          rest_of_form(a.actions, [&] { a.actions.push_back(action()); });
          break;
        default: continue;  // keyword arguments, read below
      }
      positional = true;
    }
    // Keywords are read even for a shape that takes none, so that `(hold :region R)` is
    // told that `:region` is no field of `(hold`.
    const ArgumentMasks masks = keyword_masks(*shape);
    if (!positional) {
      const std::uint32_t seen = fields(action_fields(), open_index, false,
          [&](std::uint8_t id, std::uint32_t) { action_field(id, a); }, masks.allowed);
      const std::uint32_t given = seen & masks.either;
      if ((given & (given - 1)) != 0) {
        fail(diagnostic_code("E127"),
             construct_of(open_index) + " takes " + expected_fields(action_fields(), masks.either, 0, false) +
                 ", not several",
             a.span);
      }
      // The one-of group counts as given when one of it is; no shape has a second need.
      const std::uint32_t missing = masks.needed & ~(given != 0 ? masks.either : 0u) & ~seen;
      if (missing != 0) {
        fail(diagnostic_code("E127"),
             construct_of(open_index) + " needs " + expected_fields(action_fields(), missing, 0, false), a.span);
      }
    }
    close_form(open_index, "the action");
    return a;
  }

  void action_field(std::uint8_t id, Action& a) {
    switch (static_cast<ActionArgument>(id)) {
      case ActionArgument::region: a.region = Box<Region>(region()); break;
      case ActionArgument::players: a.players = players(); break;
      case ActionArgument::type: a.type = name("a type such as `normal`, `fast` or `slow`"); break;
      case ActionArgument::y: a.value = number("`:y`"); break;
      case ActionArgument::objects:
        list_or_one(a.objects, [&] { a.objects.push_back(attention_object()); });
        break;
      default: break;  // positional arguments have no keyword
    }
  }

  AttentionObject attention_object() {
    AttentionObject object;
    static constexpr std::pair<std::string_view, AttentionObject::Kind> kStatic[] = {
        {"ball", AttentionObject::Kind::ball},
        {"oppGoal", AttentionObject::Kind::opp_goal},
        {"ownGoal", AttentionObject::Kind::own_goal},
    };
    for (const auto& [word, kind] : kStatic) {
      if (head_is(word)) {
        const std::uint32_t open_index = open_form();
        ++pos_;
        object.kind = kind;
        object.span = form_span(open_index);
        close_form(open_index, "the object");
        return object;
      }
    }
    object.kind = AttentionObject::Kind::player;
    object.player = player("an object: `(ball)`, `(oppGoal)`, `(ownGoal)` or a player");
    object.span = object.player.span;
    return object;
  }

  // An unknown head of a known shape: (name), (name :region R [:type T]) or
  // (name :players L [:type T]). Kept, with a warning; anything else is an error.
  void extension_action(std::uint32_t open_index, std::uint32_t head_index, Action& a) {
    const std::string_view h = text_of(head_index);
    const std::string unknown = "unknown action " + quoted(h);
    if (!is_identifier(h)) fail(diagnostic_code("E117"), unknown, token_span(head_index));
    a.kind = ActionKind::extension;
    a.name = std::string(h);
    const std::string shape_hint =
        "an unknown action is kept only in the shape `(name)`, `(name :region R [:type T])` or "
        "`(name :players L [:type T])`";
    if (tok().kind() != TokenKind::close && tok().kind() != TokenKind::keyword)
      fail(diagnostic_code("E117"), unknown + " with " + describe(pos_), token_span(head_index), shape_hint);
    const ArgumentMasks masks = keyword_masks(action_shape(ActionKind::extension));
    const std::uint32_t seen = fields(action_fields(), open_index, false,
        [&](std::uint8_t id, std::uint32_t) { action_field(id, a); }, masks.allowed, diagnostic_code("E117"));
    check_extension_pairs(seen, masks, bit(field_id(ActionArgument::type)), diagnostic_code("E117"), unknown, a.span,
                          shape_hint);
    close_form(open_index, "the action");
    warn(diagnostic_code("W101"), unknown + ", kept as a team extension", a.span,
         "known actions: pos bto mark markl markGoal oline clear hold dribble shoot tackle "
         "intercept receiveBall stop attentionTo htype seq moveToOffSideLine");
  }

  // An extension's keywords, as its row in vocabulary.hpp has them: at most one of its
  // `either` group (`:region`, `:players`), and `:type` only with one of them.
  void check_extension_pairs(std::uint32_t seen, const ArgumentMasks& masks, std::uint32_t type_bit,
                             const char* code, const std::string& unknown, Span span, const std::string& hint) {
    if ((seen & masks.either) == masks.either)
      fail(code, unknown + " with both `:region` and `:players`", span, hint);
    if ((seen & type_bit) && !(seen & masks.either))
      fail(code, unknown + " with `:type` but no `:region` or `:players`", span, hint);
  }

  // ------------------------------------------------------------------ conditions
  Condition condition() {
    Condition c;
    if (tok().kind() != TokenKind::open)
      fail_expected(diagnostic_code("E118"), "a condition such as `(playm play_on)`");
    const std::uint32_t open_index = open_form();
    const std::uint32_t head_index = pos_;
    const std::string_view h = head("a condition name");
    c.span = form_span(open_index);
    if (toks_[head_index].kind() == TokenKind::op || is_compare_subject(h)) {
      comparison(head_index, c);
      close_form(open_index, "the comparison");
      return c;
    }
    const ConditionShape* shape = find_condition(h);
    if (shape == nullptr) {
      extension_condition(open_index, head_index, c);
      return c;
    }
    c.kind = shape->kind;
    c.name = std::string(shape->name);
    for (const ConditionParameter& p : shape->arguments()) {
      switch (p.argument) {
        case ConditionArgument::play_mode:
          c.play_mode = name("a play mode such as `play_on`");
          break;
        case ConditionArgument::operands:
          rest_of_form(c.operands, [&] { c.operands.push_back(condition()); });
          break;
        case ConditionArgument::operand: c.operands.push_back(condition()); break;
        default: break;  // keyword arguments, read below
      }
    }
    const ArgumentMasks masks = keyword_masks(*shape);
    if (masks.allowed != 0) {
      const std::uint32_t seen = fields(condition_fields(), open_index, false,
          [&](std::uint8_t id, std::uint32_t) { condition_field(id, c); }, masks.allowed);
      if ((seen & masks.needed) != masks.needed) {
        fail(diagnostic_code("E127"),
             construct_of(open_index) + " needs " +
                 expected_fields(condition_fields(), masks.needed & ~seen, 0, false),
             c.span);
      }
    }
    close_form(open_index, "the condition");
    return c;
  }

  void condition_field(std::uint8_t id, Condition& c) {
    switch (static_cast<ConditionArgument>(id)) {
      case ConditionArgument::players:
      case ConditionArgument::from: c.players = players(); break;
      case ConditionArgument::to_players: c.to_players = players(); break;
      case ConditionArgument::min: c.min = unsigned_integer("`:min`"); break;
      case ConditionArgument::max: c.max = unsigned_integer("`:max`"); break;
      case ConditionArgument::region:
      case ConditionArgument::to_region: c.region = Box<Region>(region()); break;
      case ConditionArgument::type: c.type = name("a type"); break;
      default: break;  // positional arguments have no keyword
    }
  }

  // (time > 100), and the BNF's mirrored (< 2 our_goals), read as (our_goals > 2).
  void comparison(std::uint32_t head_index, Condition& c) {
    c.kind = ConditionKind::compare;
    const auto subject = [&] {
      if (tok().kind() == TokenKind::word && is_compare_subject(text_of(tok())))
        return std::string(text_of(toks_[pos_++]));
      fail_expected(diagnostic_code("E126"), "a subject: " + one_of(compare_subjects()));
    };
    const auto op = [&](std::uint32_t index) {
      const std::optional<CompareOp> parsed =
          toks_[index].kind() == TokenKind::op ? parse_compare_op(text_of(index)) : std::nullopt;
      if (!parsed)
        fail(diagnostic_code("E126"),
             "expected a comparison " + one_of(compare_ops()) + ", found " +
                 describe(index),
             token_span(index));
      return *parsed;
    };
    if (toks_[head_index].kind() == TokenKind::op) {
      const CompareOp written = op(head_index);
      c.operand = signed_integer("the value compared");
      c.subject = subject();
      c.op = mirrored(written);
    } else {
      c.subject = std::string(text_of(head_index));
      c.op = op(pos_);
      ++pos_;
      c.operand = signed_integer("the value compared");
    }
    c.name = c.subject;
  }

  void extension_condition(std::uint32_t open_index, std::uint32_t head_index, Condition& c) {
    const std::string_view h = text_of(head_index);
    const std::string unknown = "unknown condition " + quoted(h);
    if (!is_identifier(h)) fail(diagnostic_code("E118"), unknown, token_span(head_index));
    c.kind = ConditionKind::extension;
    c.name = std::string(h);
    const std::string shape_hint =
        "an unknown condition is kept only in the shape `(name)`, `(name :region R [:type T])` "
        "or `(name :players L [:type T])`";
    if (tok().kind() != TokenKind::close && tok().kind() != TokenKind::keyword)
      fail(diagnostic_code("E118"), unknown + " with " + describe(pos_), token_span(head_index), shape_hint);
    const ArgumentMasks masks = keyword_masks(condition_shape(ConditionKind::extension));
    const std::uint32_t seen = fields(condition_fields(), open_index, false,
        [&](std::uint8_t id, std::uint32_t) { condition_field(id, c); }, masks.allowed, diagnostic_code("E118"));
    check_extension_pairs(seen, masks, bit(field_id(ConditionArgument::type)), diagnostic_code("E118"), unknown,
                          c.span, shape_hint);
    close_form(open_index, "the condition");
    warn(diagnostic_code("W102"), unknown + ", kept as a team extension", c.span);
  }

  // ---------------------------------------------------------- directives, transitions
  Directive directive() {
    Directive d;
    if (head_is("do") || head_is("dont")) {
      const std::uint32_t open_index = open_form();
      d.forbid = text_rules::same_text(text_of(toks_[pos_++]), "dont");
      d.span = form_span(open_index);
      const std::uint32_t seen = fields(kDirectiveFields, open_index, false,
          [&](std::uint8_t id, std::uint32_t) {
            if (static_cast<SF>(id) == SF::directive_players) d.players = players();
            else list_or_one(d.actions, [&] { d.actions.push_back(action()); });
          });
      require(seen & bit(SF::directive_players), open_index, "`:players`");
      require(seen & bit(SF::directive_actions), open_index, "`:actions`");
      close_form(open_index, "the directive");
      return d;
    }
    fail_expected(diagnostic_code("E124"), "a directive `(do :players L :actions A)` or `(dont ...)`");
  }

  Transition transition() {
    Transition t;
    if (head_is("nextStep")) t.kind = TransitionKind::next_step;
    else if (head_is("finish")) t.kind = TransitionKind::finish;
    else if (head_is("abort")) t.kind = TransitionKind::abort;
    else fail_expected(diagnostic_code("E122"), "a transition: " + one_of({"(nextStep", "(finish", "(abort"}));
    take_comments(tok().begin, t.comments);  // after the check: a bad form keeps none
    const std::uint32_t open_index = open_form();
    ++pos_;
    t.span = form_span(open_index);
    const std::uint32_t allowed = t.kind == TransitionKind::next_step
                                      ? kAllFields
                                      : bit(SF::transition_condition) | bit(SF::transition_directives);
    const std::uint32_t seen = fields(kTransitionFields, open_index, false,
        [&](std::uint8_t id, std::uint32_t key_index) {
          if (static_cast<SF>(id) == SF::transition_id) {
            t.next_step = unsigned_integer("the next step id");
          } else if (static_cast<SF>(id) == SF::transition_condition) {
            t.condition = condition();
          } else {
            const bool listed = list_or_one(t.directives, [&] { t.directives.push_back(directive()); });
            if (!listed) {
              warn(diagnostic_code("W105"), "`:directives` without `(list ...)`", token_span(key_index),
                   "the FC Portugal library then drops the whole setplay; `setplay fmt` writes "
                   "`(list ...)`");
            }
          }
        },
        allowed);
    if (t.kind == TransitionKind::next_step)
      require(seen & bit(SF::transition_id), open_index, "`:id` (the next step)");
    close_form(open_index, "the transition");
    return t;
  }

  Participant participant() {
    Participant p;
    if (head_is("at")) {
      const std::uint32_t open_index = open_form();
      ++pos_;
      p.span = form_span(open_index);
      p.player = player();
      p.at = region();
      close_form(open_index, "the region of `(at`");
      return p;
    }
    p.player = player("a participant: a role, `(at ROLE REGION)` or `(player ...)`");
    p.span = p.player.span;
    return p;
  }

  // -------------------------------------------------------------------------- steps
  void step(Setplay& setplay) {
    if (!head_is("step")) {
      fail_expected(diagnostic_code("E123"), "a step `(step :id N ...)`");
    }
    Step& s = setplay.steps.emplace_back();
    take_comments(tok().begin, s.comments);
    const std::uint32_t open_index = open_form();
    ++pos_;
    s.span = form_span(open_index);
    fields(kStepFields, open_index, true, [&](std::uint8_t id, std::uint32_t /*key_index*/) {
      switch (static_cast<SF>(id)) {
        case SF::step_id:
          s.id = unsigned_integer("the step id");  // ids above 65535: the validator's W270
          break;
        case SF::step_wait: s.wait_time = unsigned_integer("the wait time"); break;
        case SF::step_abort: s.abort_time = unsigned_integer("the abort time"); break;
        case SF::step_participants:
          s.participants.clear();
          list_or_one(s.participants, [&] { s.participants.push_back(participant()); });
          break;
        case SF::step_condition: s.condition = condition(); break;
        case SF::step_lead: s.lead_player = player(); break;
        default:
          s.transitions.clear();
          list_or_one(s.transitions, [&] { s.transitions.push_back(transition()); });
          break;
      }
    });
    close_form(open_index, "the step");
  }

  void steps(Setplay& setplay) {
    if (head_is("seq") || head_is("list")) {
      const std::uint32_t open_index = open_form();
      ++pos_;
      setplay.steps.reserve(count_elements(pos_));
      bool in_junk = false;
      while (tok().kind() != TokenKind::close && tok().kind() != TokenKind::end) {
        if (tok().kind() != TokenKind::open || !head_is("step")) {
          if (!in_junk) {
            report(Severity::error, diagnostic_code("E123"), "expected a step `(step :id N ...)`, found " + describe(pos_),
                   token_span(pos_));
          }
          in_junk = true;
          skip_form();
          continue;
        }
        in_junk = false;
        guarded_step(setplay);
      }
      close_form(open_index, "the steps");
      return;
    }
    if (head_is("step")) return guarded_step(setplay);
    fail_expected(diagnostic_code("E123"), "the steps `(seq (step ...) ...)`");
  }

  void guarded_step(Setplay& setplay) {
    const std::uint32_t open_index = pos_;
    const std::size_t depth = depth_;
    try {
      step(setplay);
    } catch (const SyntaxError&) {
      depth_ = depth;
      skip_past(open_index);
    }
  }

  // ---------------------------------------------------------------------- setplay
  Parameter parameter() {
    Parameter param;
    static constexpr std::pair<std::string_view, ParamType> kHeads[] = {
        {"integer", ParamType::integer}, {"decimal", ParamType::decimal},
        {"regVar", ParamType::region},   {"ptVar", ParamType::point},
        {"region", ParamType::region},   {"point", ParamType::point},
        {"parameter", ParamType::integer},
    };
    for (const auto& [word, type] : kHeads) {
      if (!head_is(word)) continue;
      const std::uint32_t open_index = open_form();
      ++pos_;
      param.type = type;
      param.span = form_span(open_index);
      const bool generic = word == "parameter";
      const std::uint32_t seen = fields(kParameterFields, open_index, false,
          [&](std::uint8_t id, std::uint32_t) {
            if (id == pa_name) {
              param.name = name("a parameter name");
              return;
            }
            static constexpr std::pair<std::string_view, ParamType> kTypes[] = {
                {"integer", ParamType::integer}, {"decimal", ParamType::decimal},
                {"region", ParamType::region}, {"point", ParamType::point}};
            for (const auto& [type_name, type_value] : kTypes) {
              if (is_word(type_name)) {
                param.type = type_value;
                ++pos_;
                return;
              }
            }
            fail_expected(diagnostic_code("E125"), "a parameter type: " +
                                      one_of({"integer", "decimal", "region", "point"}));
          },
          generic ? bit(pa_name) | bit(pa_type) : bit(pa_name));
      require(seen & bit(pa_name), open_index, "`:name`");
      if (generic) require(seen & bit(pa_type), open_index, "`:type`");
      close_form(open_index, "the parameter");
      return param;
    }
    fail_expected(diagnostic_code("E125"), "a parameter such as `(integer :name N)` or `(ptVar :name P)`");
  }

  void setplay(Setplay& sp) {
    take_comments(tok().begin, sp.comments);
    const std::uint32_t open_index = open_form();
    ++pos_;
    sp.span = form_span(open_index);
    const std::uint32_t seen =
        fields(kSetplayFields, open_index, true, [&](std::uint8_t id, std::uint32_t key_index) {
      switch (static_cast<SF>(id)) {
        case SF::setplay_name: sp.name = name("the setplay name"); break;
        case SF::setplay_id: sp.id = unsigned_integer("the setplay id"); break;
        case SF::setplay_invertable:
          warn(diagnostic_code("W104"), "`:invertable` is the SPlanner 1.0 spelling of `:invertible`",
               token_span(key_index), "the FC Portugal library accepts only `:invertible`");
          [[fallthrough]];
        case SF::setplay_invertible: sp.invertible = boolean("`:invertible`"); break;
        case SF::setplay_version:
          if (tok().kind() != TokenKind::word) fail_expected(diagnostic_code("E116"), "a version such as `splanner_1.5`");
          sp.version = std::string(text_of(toks_[pos_++]));
          break;
        case SF::setplay_comment: {
          if (tok_at(key_index).kind() != TokenKind::free_text)
            fail(diagnostic_code("E110"), "expected `( free text )` after `:comment`, closed by a `)`",
                 token_span(key_index));
          std::string_view inner = text_of(key_index);
          inner = inner.substr(inner.find('(') + 1);
          inner.remove_suffix(1);
          sp.comment = normalized_free_text(inner);
          ++pos_;
          break;
        }
        case SF::setplay_parameters:
          sp.parameters.clear();
          list_or_one(sp.parameters, [&] { sp.parameters.push_back(parameter()); });
          break;
        case SF::setplay_players:
          sp.players.clear();
          list_or_one(sp.players, [&] { sp.players.push_back(player()); });
          break;
        case SF::setplay_abort: sp.abort_condition = condition(); break;
        default: steps(sp); break;
      }
    });
    // Without a name the printed `(setplay :name  ...` would not read back.
    require(seen & bit(SF::setplay_name), open_index, "`:name`");
    take_comments(toks_[toks_[open_index].match()].begin, sp.trailing_comments);
    close_form(open_index, "the setplay");
  }

  // ---------------------------------------------------------------------- comments
  // Moves every comment that starts before `offset` into `out`.
  void take_comments(std::uint32_t offset, std::vector<Comment>& out) {
    auto& comments = stream_.comments;
    while (next_comment_ < comments.size() && comments[next_comment_].span.begin < offset)
      out.push_back(std::move(comments[next_comment_++]));
  }

  std::string_view text_;
  Tokenizer tokenizer_;
  TokenStream stream_;
  const std::vector<Token>& toks_ = stream_.tokens;
  const ParseLimits& limits_;
  Diagnostics& diagnostics_;
  std::uint32_t pos_ = 0;
  std::size_t depth_ = 0;
  std::size_t next_comment_ = 0;
  bool dropped_error_ = false;
  bool dropped_warning_ = false;
};

}  // namespace

Document build_document(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics) {
  return Builder(text, limits, diagnostics).document();
}

void build_each(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics,
                const SetplayHandler& each) {
  Builder(text, limits, diagnostics).document(&each);
}

}  // namespace setplay::parser
