#include "setplay/core/diagnostics.hpp"
#include "setplay/core/diagnostic_codes.hpp"

#include <algorithm>
#include <charconv>
#include <cstring>
#include <limits>

namespace setplay {

bool has_errors(const Diagnostics& diagnostics) {
  return std::any_of(diagnostics.begin(), diagnostics.end(),
                     [](const Diagnostic& d) { return d.severity == Severity::error; });
}

std::optional<Diagnostic> FindingCap::summary(std::uint32_t end) const {
  if (dropped() == 0) return std::nullopt;
  return Diagnostic{dropped_error_ ? Severity::error : Severity::warning,
                    dropped_error_ ? diagnostic_code("E198") : diagnostic_code("W198"),
                    std::to_string(dropped()) + " more findings not shown; only the first " +
                        std::to_string(kMaxFindingsShown) + " are",
                    {end, end},
                    "fix those first, or split the file"};
}

namespace {
constexpr std::uint32_t kChunkBytes = 256;

bool starts_code_point(char c) { return (static_cast<unsigned char>(c) & 0xC0) != 0x80; }

// Bytes of text[begin, end) that are not UTF-8 continuation bytes (10xxxxxx), eight at
// a time: a continuation byte has its top bit set and the next one clear.
std::uint32_t count_code_points(std::string_view text, std::size_t begin, std::size_t end) {
  std::uint32_t count = 0;
  std::size_t i = begin;
  for (; i + 8 <= end; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, text.data() + i, 8);
    // One bit per continuation byte at its bottom; the multiply sums the eight bytes.
    const std::uint64_t continuation = (word & ~(word << 1) & 0x8080808080808080ull) >> 7;
    count += 8 - static_cast<std::uint32_t>((continuation * 0x0101010101010101ull) >> 56);
  }
  for (; i < end; ++i) count += starts_code_point(text[i]) ? 1 : 0;
  return count;
}
}  // namespace

SourceMap::SourceMap(std::string_view text) : text_(text) {
  // The line ends by memchr: `check` maps a 5 MB file.
  line_starts_.push_back(0);
  const char* const begin = text.data();
  const char* const end = begin + text.size();
  for (const char* at = begin;;) {
    const void* newline = std::memchr(at, '\n', static_cast<std::size_t>(end - at));
    const char* const line_end = newline == nullptr ? end : static_cast<const char*>(newline);
    if (line_end - at >= kChunkBytes) add_long_line(static_cast<std::uint32_t>(at - begin),
                                                    static_cast<std::uint32_t>(line_end - begin));
    if (newline == nullptr) break;
    at = line_end + 1;
    line_starts_.push_back(static_cast<std::uint32_t>(at - begin));
  }
}

// A column on a line shorter than a chunk is counted from the line's start; on a longer
// one (a minified file) from the chunk it falls in, whose code points are counted here.
void SourceMap::add_long_line(std::uint32_t line_start, std::uint32_t line_end) {
  long_lines_.push_back({static_cast<std::uint32_t>(line_starts_.size() - 1),
                         static_cast<std::uint32_t>(chunk_code_points_.size())});
  std::uint32_t code_points = 0;
  for (std::uint32_t chunk = line_start; chunk <= line_end; chunk += kChunkBytes) {
    chunk_code_points_.push_back(code_points);
    code_points += count_code_points(text_, chunk, std::min(chunk + kChunkBytes, line_end));
  }
}

LineColumn SourceMap::locate(std::uint32_t offset) const {
  std::uint32_t line_hint = 0;
  return locate(offset, line_hint);
}

LineColumn SourceMap::locate(std::uint32_t offset, std::uint32_t& line_hint) const {
  offset = std::min<std::uint32_t>(offset, static_cast<std::uint32_t>(text_.size()));
  const auto lines = static_cast<std::uint32_t>(line_starts_.size());
  std::uint32_t line_index;
  if (line_hint < lines && line_starts_[line_hint] <= offset &&
      (line_hint + 1 == lines || offset < line_starts_[line_hint + 1])) {
    line_index = line_hint;  // on the hinted line
  } else if (line_hint < lines && line_starts_[line_hint] <= offset) {
    // Further on: gallop from the hint (the next finding is mostly a few lines on), then
    // search the last stride.
    std::uint32_t low = line_hint, step = 1;
    while (low + step < lines && line_starts_[low + step] <= offset) {
      low += step;
      step *= 2;
    }
    const std::uint32_t high = std::min(lines, low + step);
    const auto next_line = std::upper_bound(line_starts_.begin() + low, line_starts_.begin() + high, offset);
    line_index = static_cast<std::uint32_t>(next_line - line_starts_.begin() - 1);
  } else {
    const auto next_line = std::upper_bound(line_starts_.begin(), line_starts_.end(), offset);
    line_index = static_cast<std::uint32_t>(next_line - line_starts_.begin() - 1);
  }
  line_hint = line_index;
  // Columns count code points: every byte that is not a UTF-8 continuation byte.
  const std::uint32_t line_start = line_starts_[line_index];
  std::uint32_t column = 1;
  if (offset - line_start < kChunkBytes) {
    column += count_code_points(text_, line_start, offset);
  } else {
    const auto long_line = std::lower_bound(long_lines_.begin(), long_lines_.end(), line_index,
                                            [](const LongLine& l, std::uint32_t line) { return l.line < line; });
    const std::uint32_t chunk = (offset - line_start) / kChunkBytes;
    column += chunk_code_points_[long_line->first_chunk + chunk] +
              count_code_points(text_, line_start + chunk * kChunkBytes, offset);
  }
  return {line_index + 1, column};
}

void append_diagnostic(std::string& out, const Diagnostic& diagnostic, std::string_view file_name,
                       const SourceMap& source, std::uint32_t* line_hint) {
  std::uint32_t no_hint = 0;
  const LineColumn where = source.locate(diagnostic.span.begin, line_hint != nullptr ? *line_hint : no_hint);
  // Sized once and copied piece by piece: a large check writes tens of thousands, and
  // an append per piece checked the capacity each time.
  char line[std::numeric_limits<std::uint32_t>::digits10 + 2];
  char column[std::numeric_limits<std::uint32_t>::digits10 + 2];
  const std::string_view line_text(line, static_cast<std::size_t>(std::to_chars(line, line + sizeof line, where.line).ptr - line));
  const std::string_view column_text(
      column, static_cast<std::size_t>(std::to_chars(column, column + sizeof column, where.column).ptr - column));
  const std::string_view severity = diagnostic.severity == Severity::error ? "error: " : "warning: ";
  const std::string_view note = "note: ";
  const std::size_t location = file_name.size() + 1 + line_text.size() + 1 + column_text.size() + 2;
  std::size_t size = location + severity.size() + diagnostic.message.size() + 2 + diagnostic.code.size() + 1;
  if (!diagnostic.hint.empty()) size += 1 + location + note.size() + diagnostic.hint.size();
  const std::size_t at = out.size();
  out.resize(at + size);
  char* cursor = out.data() + at;
  const auto put = [&](std::string_view piece) {
    std::memcpy(cursor, piece.data(), piece.size());
    cursor += piece.size();
  };
  put(file_name);
  *cursor++ = ':';
  put(line_text);
  *cursor++ = ':';
  put(column_text);
  put(": ");
  put(severity);
  put(diagnostic.message);
  put(" [");
  put(diagnostic.code);
  *cursor++ = ']';
  if (!diagnostic.hint.empty()) {
    *cursor++ = '\n';
    put(std::string_view(out.data() + at, location));  // the same "FILE:LINE:COL: " again
    put(note);
    put(diagnostic.hint);
  }
}

std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view file_name,
                              const SourceMap& source) {
  std::string out;
  append_diagnostic(out, diagnostic, file_name, source);
  return out;
}

}  // namespace setplay
