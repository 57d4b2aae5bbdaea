// The public entry to core/: parse, validate, print, and the JSON form.
// A user of core needs these names and the model types, nothing else.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

#include "setplay/diagnostics.hpp"
#include "setplay/model.hpp"
#include "setplay/vocabulary.hpp"

namespace setplay {

// --------------------------------------------------------------------------- parsing
struct ParseLimits {
  std::size_t max_input_bytes = 64u << 20;  // 64 MiB
  std::size_t max_depth = 256;              // nesting of parentheses
};

struct ParseResult {
  Document document;        // everything that could be recovered
  Diagnostics diagnostics;  // every syntax error found, in source order
};

// Reads every spelling in the wild (thesis BNF, library, SPlanner, our `;` comments).
// Never throws on bad input; all problems come back as located diagnostics.
ParseResult parse(std::string_view text, const ParseLimits& limits = {});

// -------------------------------------------------------------------------- checking
struct ValidateOptions {
  std::string_view profile = "rcss2d";
};

// Reference and consistency checks over a parsed document (roles, steps, parameters,
// regions, play modes, geometry). Appends to nothing: returns its own findings.
Diagnostics validate(const Document& document, const ValidateOptions& options = {});

// -------------------------------------------------------------------------- printing
struct PrintOptions {
  bool keep_comments = true;  // false (--strict): drop `;` comments for the old library
};

// The canonical form, loadable by the FC Portugal library and SPlanner 1.5.
std::string print(const Document& document, const PrintOptions& options = {});
std::string print(const Setplay& setplay, const PrintOptions& options = {});
// Whether `text`, print(document, options)'s output, parses without errors back into
// `document` (less its comments when options drop them). fmt and /api/format hand out
// no text for which this fails: a printer bug must not become a file that cannot load.
bool reads_back(const Document& document, std::string_view text, const PrintOptions& options = {});
// Fragments, for an editor that replaces the text of exactly one node.
std::string print(const Step& step);
std::string print(const Transition& transition);
std::string print(const Directive& directive);
std::string print(const Participant& participant);
std::string print(const Action& action);
std::string print(const Condition& condition);
std::string print(const Region& region);
std::string print(const Point& point);
std::string print(const PlayerRef& player);
std::string print_number(double value);  // shortest exact plain decimal: 52, -29.5

}  // namespace setplay
