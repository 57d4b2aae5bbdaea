// reads_back: the printer's promise parse(print(x)) == x, checked on the real document
// before a command writes the text anywhere.
#include "setplay/core/setplay.hpp"

namespace setplay {
Document without_comments(Document document) {
  document.trailing_comments.clear();
  for (Setplay& setplay : document.setplays) {
    setplay.comments.clear();
    setplay.trailing_comments.clear();
    for (Step& step : setplay.steps) {
      step.comments.clear();
      for (Transition& transition : step.transitions) transition.comments.clear();
    }
  }
  return document;
}

bool reads_back(const Document& document, std::string_view text, const PrintOptions& options) {
  const ParseResult parsed = parse(text);
  if (has_errors(parsed.diagnostics)) return false;
  if (options.keep_comments) return parsed.document == document;
  return parsed.document == without_comments(document);
}

}  // namespace setplay
