#include "setplay/diagnostics.hpp"

#include <algorithm>
#include <charconv>
#include <limits>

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

namespace {

// "FILE:LINE:COL: " without temporaries: a large check writes tens of thousands.
void append_number(std::string& out, std::uint32_t value) {
  char digits[std::numeric_limits<std::uint32_t>::digits10 + 2];
  out.append(digits, std::to_chars(digits, digits + sizeof digits, value).ptr);
}

void append_location(std::string& out, std::string_view file_name, LineColumn where) {
  out.append(file_name);
  out += ':';
  append_number(out, where.line);
  out += ':';
  append_number(out, where.column);
  out += ": ";
}

}  // namespace

void append_diagnostic(std::string& out, const Diagnostic& diagnostic, std::string_view file_name,
                       const SourceMap& source) {
  const LineColumn where = source.locate(diagnostic.span.begin);
  append_location(out, file_name, where);
  out += diagnostic.severity == Severity::error ? "error: " : "warning: ";
  out += diagnostic.message;
  out += " [";
  out += diagnostic.code;
  out += ']';
  if (!diagnostic.hint.empty()) {
    out += '\n';
    append_location(out, file_name, where);
    out += "note: ";
    out += diagnostic.hint;
  }
}

std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view file_name,
                              const SourceMap& source) {
  std::string out;
  append_diagnostic(out, diagnostic, file_name, source);
  return out;
}

}  // namespace setplay
