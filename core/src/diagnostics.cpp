#include "setplay/diagnostics.hpp"

#include <algorithm>

namespace setplay {

bool has_errors(const Diagnostics& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::error; });
}

namespace {
constexpr std::uint32_t kChunkBytes = 256;

bool starts_code_point(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }
}  // namespace

SourceMap::SourceMap(std::string_view text) : text_(text) {
  line_starts_.push_back(0);
  chunk_code_points_.reserve(text.size() / kChunkBytes + 1);
  std::uint32_t code_points = 0;
  for (std::uint32_t i = 0; i < text.size(); ++i) {
    if (i % kChunkBytes == 0) chunk_code_points_.push_back(code_points);
    if (text[i] == '\n') line_starts_.push_back(i + 1);
    if (starts_code_point(text[i])) ++code_points;
  }
}

// Code points in text[0, offset): the chunk's count plus the bytes since its start.
std::uint32_t SourceMap::code_points_before(std::uint32_t offset) const {
  if (chunk_code_points_.empty()) return 0;  // empty text
  // offset may be the end of the text, one past the last chunk
  const auto chunk = std::min<std::uint32_t>(
      offset / kChunkBytes, static_cast<std::uint32_t>(chunk_code_points_.size() - 1));
  std::uint32_t count = chunk_code_points_[chunk];
  for (std::uint32_t i = chunk * kChunkBytes; i < offset; ++i)
    if (starts_code_point(text_[i])) ++count;
  return count;
}

LineColumn SourceMap::locate(std::uint32_t offset) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  auto next_line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
  const auto line_index = static_cast<std::uint32_t>(next_line - line_starts_.begin() - 1);
  // Columns count code points: every byte that is not a UTF-8 continuation byte.
  const std::uint32_t column =
      code_points_before(offset) - code_points_before(line_starts_[line_index]) + 1;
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
