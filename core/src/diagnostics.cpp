#include "setplay/diagnostics.hpp"

#include <algorithm>

namespace setplay {

bool has_errors(const Diagnostics& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::error; });
}

SourceMap::SourceMap(std::string_view text) : text_(text) {
  line_starts_.push_back(0);
  for (std::uint32_t i = 0; i < text.size(); ++i)
    if (text[i] == '\n') line_starts_.push_back(i + 1);
}

LineColumn SourceMap::locate(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  auto next_line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const auto line_index = static_cast<std::uint32_t>(next_line - line_starts_.begin() - 1);
  // Columns count code points: every byte that is not a UTF-8 continuation byte.
  std::uint32_t column = 1;
  for (std::uint32_t i = line_starts_[line_index]; i < offset; ++i)
    if ((static_cast<unsigned char>(text_[i]) & 0xC0) != 0x80) ++column;
  return {line_index + 1, column};
}

std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view file_name,
                              const SourceMap& source) {
  const LineColumn where = source.locate(diagnostic.span.begin);
  std::string out;
  out.append(file_name);
  out += ':' + std::to_string(where.line) + ':' + std::to_string(where.column) + ": ";
  out += diagnostic.severity == Severity::error ? "error: " : "warning: ";
  out += diagnostic.message;
  out += " [" + diagnostic.code + "]";
  if (!diagnostic.hint.empty()) {
    out += '\n';
    out.append(file_name);
    out += ':' + std::to_string(where.line) + ':' + std::to_string(where.column) + ": note: ";
    out += diagnostic.hint;
  }
  return out;
}

}  // namespace setplay
