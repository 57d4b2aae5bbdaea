// SourceMap: line and column (in code points) of any byte offset, the same as counting
// from the start of the line, and cheap on very long lines (issue 12, D6).
#include <gtest/gtest.h>

#include <string>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

// The obvious way: count lines, then code points since the line start.
LineColumn naive_locate(std::string_view text, std::uint32_t offset) {
  LineColumn at;
  for (std::uint32_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++at.line;
      at.column = 1;
    } else if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) {
      ++at.column;
    }
  }
  return at;
}

TEST(SourceMap, AgreesWithCountingOnEveryOffset) {
  // Multi-byte characters straddle the internal chunk boundaries; lines long and short.
  std::string text;
  for (int i = 0; i < 2000; ++i) {
    text += (i % 7 == 0) ? "é" : (i % 11 == 0) ? "→" : (i % 13 == 0) ? "\xF0\x9F\x98\x80" : "a";
    if (i % 397 == 0) text += '\n';
    if (i % 600 == 300) text += "\nshort\n\n";  // short lines between the long ones
  }
  const SourceMap map(text);
  for (std::uint32_t offset = 0; offset <= text.size() + 2; ++offset) {
    const LineColumn expected = naive_locate(text, offset);
    const LineColumn got = map.locate(offset);
    ASSERT_EQ(got.line, expected.line) << offset;
    ASSERT_EQ(got.column, expected.column) << offset;
  }
}

// The writer of findings passes the last one's line as a hint: offsets further on,
// just behind, far behind, on the same line and past the end all land on the right line.
TEST(SourceMap, AHintedLineGivesTheSameAnswerWhereverTheOffsetIs) {
  std::string text;
  for (int i = 0; i < 3000; ++i) text += std::string(static_cast<std::size_t>(i % 9), 'x') + (i % 5 ? "\n" : "\n\n");
  const SourceMap map(text);
  std::uint64_t state = 7;
  std::uint32_t hint = 0, offset = 0;
  for (int k = 0; k < 20000; ++k) {
    state = state * 6364136223846793005ull + 1442695040888963407ull;
    const std::uint32_t step = static_cast<std::uint32_t>(state >> 40) % 64;
    offset = (k % 7 == 0) ? static_cast<std::uint32_t>(state >> 33) % static_cast<std::uint32_t>(text.size() + 3)
                          : std::min<std::uint32_t>(offset + step, static_cast<std::uint32_t>(text.size() + 2));
    const LineColumn expected = naive_locate(text, offset);
    const LineColumn got = map.locate(offset, hint);
    ASSERT_EQ(got.line, expected.line) << offset;
    ASSERT_EQ(got.column, expected.column) << offset;
  }
}

TEST(SourceMap, AgreesWithCountingOnArbitraryBytes) {
  // Any byte, valid UTF-8 or not (the map counts eight bytes at a time), many lengths.
  std::uint64_t state = 2026;
  for (std::size_t length = 0; length < 600; length += 37) {
    std::string text;
    for (std::size_t i = 0; i < length; ++i) {
      state = state * 6364136223846793005ull + 1442695040888963407ull;
      const auto byte = static_cast<unsigned char>(state >> 56);
      text += byte % 17 == 0 ? '\n' : static_cast<char>(byte);
    }
    const SourceMap map(text);
    for (std::uint32_t offset = 0; offset <= text.size() + 1; ++offset) {
      const LineColumn expected = naive_locate(text, offset);
      const LineColumn got = map.locate(offset);
      ASSERT_EQ(got.line, expected.line) << length << " " << offset;
      ASSERT_EQ(got.column, expected.column) << length << " " << offset;
    }
  }
}

TEST(SourceMap, EmptyTextAndEndOfText) {
  const SourceMap empty("");
  EXPECT_EQ(empty.locate(0).line, 1u);
  EXPECT_EQ(empty.locate(5).column, 1u);
  const std::string exact(512, 'x');  // the end offset falls on a chunk boundary
  EXPECT_EQ(SourceMap(exact).locate(512).column, 513u);
}

// 40,000 steps on one line, each with two findings: every one located where it is.
TEST(SourceMap, ManyDiagnosticsOnOneLongLineAreLocatedExactly) {
  std::string text = "(setplay :name a :id 0 :players (list k) :steps (seq";
  for (int i = 0; i < 40000; ++i)
    text += " (step :id " + std::to_string(i) + " :participants (list q) :leadPlayer q "
            ":transitions (list (nextStep :id " + std::to_string(i + 1) + ")))";
  text += " (step :id 40000 :participants (list k) :leadPlayer k :transitions (list (finish)))))";
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  const Diagnostics found = validate(parsed.document);
  ASSERT_GE(found.size(), 80000u);
  // Every one of them, begin and end, as `check --format json` does: this took about a
  // minute when each locate rescanned the line (not asserted; the figures are in issue 12).
  const SourceMap map(text);
  for (const Diagnostic& d : found) {
    const LineColumn begin = map.locate(d.span.begin), end = map.locate(d.span.end);
    ASSERT_EQ(begin.line, 1u);
    ASSERT_EQ(begin.column, d.span.begin + 1);  // ASCII: column = offset + 1
    ASSERT_EQ(end.column, d.span.end + 1);
    ASSERT_EQ(text[d.span.begin], 'q');
  }
}

}  // namespace
}  // namespace setplay
