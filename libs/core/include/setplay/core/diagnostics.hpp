// Findings of the parser and the validator: values collected in a list, never thrown.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/core/model.hpp"

namespace setplay {

enum class Severity : std::uint8_t { error, warning };

struct Diagnostic {
  Severity severity = Severity::error;
  std::string code;     // stable, documented in docs/diagnostics.md, e.g. "E201"
  std::string message;  // names the thing: "role `recever` is not declared"
  Span span;            // where; begin == end marks a position
  std::string hint;     // optional: "did you mean `receiver`?"
};

using Diagnostics = std::vector<Diagnostic>;

bool has_errors(const Diagnostics& diagnostics);

// The findings shown of one file or one request are at most kMaxFindingsShown; the rest
// are counted, and told by one closing finding, E198 (W198 when only warnings were
// left out): "N more findings not shown". Without the bound a hostile file (40,000 bad
// steps) made output and memory grow without limit (docs/diagnostics.md, issue 23).
inline constexpr std::size_t kMaxFindingsShown = 10000;

class FindingCap {
 public:
  // Counts the finding; true when it is to be shown.
  bool admit(const Diagnostic& diagnostic) {
    (diagnostic.severity == Severity::error ? errors_ : warnings_)++;
    if (shown_ < kMaxFindingsShown) {
      ++shown_;
      return true;
    }
    dropped_error_ = dropped_error_ || diagnostic.severity == Severity::error;
    return false;
  }
  std::size_t errors() const { return errors_; }      // every one admitted, shown or not
  std::size_t warnings() const { return warnings_; }
  std::size_t dropped() const { return errors_ + warnings_ - shown_; }
  // The closing finding, at `end` (the text's size), when any was left out.
  std::optional<Diagnostic> summary(std::uint32_t end) const;

 private:
  std::size_t shown_ = 0, errors_ = 0, warnings_ = 0;
  bool dropped_error_ = false;
};

// 1-based line and column; columns count characters (UTF-8 code points), not bytes.
struct LineColumn {
  std::uint32_t line = 1;
  std::uint32_t column = 1;
};

// Turns byte offsets into line:column on demand (the parser stores offsets only).
// Each locate costs a binary search and at most one chunk of bytes, whatever the line
// length, so thousands of diagnostics on one long line stay linear in the text.
class SourceMap {
 public:
  explicit SourceMap(std::string_view text);
  LineColumn locate(std::uint32_t offset) const;
  // The same, starting the line search at line index `line_hint` (updated): a writer of
  // findings in source order finds each one's line at or just past the previous one's.
  LineColumn locate(std::uint32_t offset, std::uint32_t& line_hint) const;

 private:
  void add_long_line(std::uint32_t line_start, std::uint32_t line_end);

  struct LongLine {
    std::uint32_t line;         // its index
    std::uint32_t first_chunk;  // its first entry in chunk_code_points_
  };
  std::string_view text_;
  std::vector<std::uint32_t> line_starts_;
  std::vector<LongLine> long_lines_;              // the lines a chunk long or longer, in order
  std::vector<std::uint32_t> chunk_code_points_;  // code points from their start to each chunk
};

// "FILE:LINE:COL: error|warning: message [code]" and, when there is one, a hint line.
std::string format_diagnostic(const Diagnostic& diagnostic, std::string_view file_name,
                              const SourceMap& source);
// The same, appended to `out` (no line end); `line_hint` as for SourceMap::locate.
void append_diagnostic(std::string& out, const Diagnostic& diagnostic, std::string_view file_name,
                       const SourceMap& source, std::uint32_t* line_hint = nullptr);

}  // namespace setplay
