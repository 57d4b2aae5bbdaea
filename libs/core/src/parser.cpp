// setplay::parse: the X3 token level (parser_lexer.cpp) feeding the model builder
// (parser_builder.cpp), batch by batch. Only limits that make tokenizing pointless are
// checked here.
#include <algorithm>
#include <limits>
#include <string>

#include "parser_builder.hpp"
#include "setplay/core/diagnostic_codes.hpp"
#include "parser_lexer.hpp"
#include "check_stream.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {

namespace {

// Tokens hold lengths and indices in 29 bits (parser_lexer.hpp), whatever the caller
// allows: at most 512 MiB. False (and E104) for a larger text.
bool within_limit(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics) {
  const std::size_t max_bytes =
      std::min<std::size_t>(limits.max_input_bytes, parser::Token::kFieldLimit - 1);
  if (text.size() <= max_bytes) return true;
  const auto at = static_cast<std::uint32_t>(max_bytes);
  diagnostics.push_back({Severity::error, diagnostic_code("E104"),
                         "the input is " + std::to_string(text.size()) + " bytes; the limit is " +
                             std::to_string(max_bytes) + " bytes",
                         {at, at}, "split the file: setplay files are a few kilobytes each"});
  return false;
}

}  // namespace

void parse_each(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics,
                const SetplayHandler& each) {
  if (!within_limit(text, limits, diagnostics)) return;
  parser::build_each(text, limits, diagnostics, each);
}

ParseResult parse(std::string_view text, const ParseLimits& limits) {
  ParseResult result;
  if (!within_limit(text, limits, result.diagnostics)) return result;
  result.document = parser::build_document(text, limits, result.diagnostics);
  // The lexer and the builder report batch by batch; readers want them in source order.
  std::stable_sort(result.diagnostics.begin(), result.diagnostics.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.span.begin < b.span.begin; });
  return result;
}

}  // namespace setplay
