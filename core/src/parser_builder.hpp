// Private to core/: the model builder, a recursive descent over the X3 token stream.
#pragma once

#include <string_view>

#include "check_stream.hpp"
#include "parser_lexer.hpp"
#include "setplay/setplay.hpp"

namespace setplay::parser {

// Builds the document from the tokens, appending every syntax problem to `diagnostics`.
// Recovers at setplay, step and field boundaries; never throws on bad input.
Document build_document(std::string_view text, TokenStream& tokens, const ParseLimits& limits,
                        Diagnostics& diagnostics);
// The same walk, handing each setplay to `each` as soon as it is built instead of keeping
// it (parse_each()); the document's trailing comments are dropped.
void build_each(std::string_view text, TokenStream& tokens, const ParseLimits& limits,
                Diagnostics& diagnostics, const SetplayHandler& each);

}  // namespace setplay::parser
