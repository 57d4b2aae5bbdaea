// Private to libs/core/: the model builder, a recursive descent over the X3 token batches.
#pragma once

#include <string_view>

#include "check_stream.hpp"
#include "parser_lexer.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::parser {

// Builds the document, tokenizing as it goes, appending every syntax problem to
// `diagnostics` (the tokenizer's of a batch before the builder's; not sorted).
// Recovers at setplay, step and field boundaries; never throws on bad input.
Document build_document(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics);
// The same walk, handing each setplay to `each` as soon as it is built instead of keeping
// it (parse_each()); the document's trailing comments are dropped.
void build_each(std::string_view text, const ParseLimits& limits, Diagnostics& diagnostics,
                const SetplayHandler& each);

}  // namespace setplay::parser
