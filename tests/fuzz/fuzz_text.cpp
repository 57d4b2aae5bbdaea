// Text parser + validator + printer. Whatever parses without errors must print to text
// that parses back to the same model (node equality ignores spans), and printing the
// result again must give the same text.
#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "setplay/core/setplay.hpp"

namespace {

void check_round_trip(const setplay::Document& model, const setplay::PrintOptions& options) {
  const std::string printed = setplay::print(model, options);
  const setplay::ParseResult again = setplay::parse(printed);
  setplay::fuzz::check(!setplay::has_errors(again.diagnostics), "the parser rejects the printed text", printed);
  setplay::fuzz::check(again.document == model, "parse(print(x)) != x", printed);
  setplay::fuzz::check(setplay::print(again.document, options) == printed, "print is not a fixed point", printed);
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  const setplay::ParseResult parsed = setplay::parse(text);

  // Every diagnostic must be locatable in the text it came from.
  const setplay::SourceMap map(text);
  for (const setplay::Diagnostic& d : parsed.diagnostics) {
    setplay::fuzz::check(d.span.begin <= d.span.end && d.span.end <= size, "diagnostic span outside the text");
    (void)setplay::format_diagnostic(d, "fuzz", map);
  }

  // The validator sees recovered documents too: it must cope with any model the parser builds.
  for (const setplay::Diagnostic& d : setplay::validate(parsed.document)) {
    setplay::fuzz::check(d.span.begin <= d.span.end && d.span.end <= size, "validator span outside the text");
    (void)setplay::format_diagnostic(d, "fuzz", map);
  }
  // Recovered documents must print too; only error-free ones must read back.
  if (setplay::has_errors(parsed.diagnostics)) {
    (void)setplay::print(parsed.document);
    return 0;
  }
  check_round_trip(parsed.document, {});
  // --strict drops the comments: what is left must still read back (a third parse only
  // when the text differs, to keep executions cheap).
  setplay::PrintOptions strict;
  strict.keep_comments = false;
  const std::string stripped = setplay::print(parsed.document, strict);
  if (stripped != setplay::print(parsed.document))
    setplay::fuzz::check(!setplay::has_errors(setplay::parse(stripped).diagnostics),
                         "the parser rejects the --strict text", stripped);
  return 0;
}
