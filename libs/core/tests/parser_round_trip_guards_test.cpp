// Inputs whose printed form once failed to read back (issue 12): a setplay without a
// name, a lone CR in a `;` comment. The parser now reads them so that print is a fixed
// point, and reads_back catches any text that would still not read back.
#include <gtest/gtest.h>

#include <string>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

const Diagnostic* find_code(const Diagnostics& diagnostics, const std::string& code) {
  for (const Diagnostic& d : diagnostics)
    if (d.code == code) return &d;
  return nullptr;
}

// D8: `(setplay)` parsed cleanly and printed as `(setplay :name  :invertible ...`.
TEST(RoundTripGuards, ASetplayWithoutANameIsAnError) {
  for (const std::string text : {"(setplay)", "(setplay :steps (seq))", "(setplay :id 3)"}) {
    const ParseResult parsed = parse(text);
    const Diagnostic* missing = find_code(parsed.diagnostics, "E127");
    ASSERT_NE(missing, nullptr) << text;
    EXPECT_NE(missing->message.find("`:name`"), std::string::npos) << missing->message;
    EXPECT_EQ(missing->span.begin, 0u);
  }
}

TEST(RoundTripGuards, ReadsBackRefusesTextThatDoesNotParse) {
  Document document;
  document.setplays.emplace_back();  // no name: printed as `:name ` and refused on reading
  const std::string text = print(document);
  EXPECT_FALSE(reads_back(document, text));
  document.setplays.front().name = "named";
  EXPECT_TRUE(reads_back(document, print(document)));
  EXPECT_FALSE(reads_back(document, "(setplay :name other :steps (seq))"));
}

TEST(RoundTripGuards, ReadsBackWithoutCommentsComparesTheDocumentLessItsComments) {
  const std::string text =
      "; before\n(setplay :name a :players (list k) :steps (seq\n ; step\n (step :id 0 "
      ":participants (list k) :leadPlayer k :transitions (list (finish)))\n ; trailing\n))\n; end\n";
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  const PrintOptions strict{.keep_comments = false};
  EXPECT_TRUE(reads_back(parsed.document, print(parsed.document, strict), strict));
  EXPECT_TRUE(reads_back(parsed.document, print(parsed.document)));
  EXPECT_FALSE(reads_back(parsed.document, print(parsed.document, strict)));  // comments lost
}

// D14: a lone CR ends a comment like a line feed, so no comment text holds a CR.
TEST(RoundTripGuards, ALoneCarriageReturnEndsAComment) {
  const std::string text = ";note\r(setplay :name c :steps (seq))";
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  ASSERT_EQ(parsed.document.setplays.size(), 1u);
  ASSERT_EQ(parsed.document.setplays[0].comments.size(), 1u);
  EXPECT_EQ(parsed.document.setplays[0].comments[0].text, "note");
  EXPECT_TRUE(reads_back(parsed.document, print(parsed.document)));
}

TEST(RoundTripGuards, CrLfStillEndsACommentWithoutTheCr) {
  const ParseResult parsed = parse(";a comment\r\n(setplay :name c :steps (seq))\r\n");
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  ASSERT_EQ(parsed.document.setplays.at(0).comments.size(), 1u);
  EXPECT_EQ(parsed.document.setplays[0].comments[0].text, "a comment");
  EXPECT_EQ(parsed.document.setplays[0].comments[0].span.end, 10u);
}

// The issue's 20 bytes: what follows the CR is code now (a stray `r`), so they do not
// parse and fmt leaves them alone instead of printing a different document.
TEST(RoundTripGuards, TheIssuesTwentyBytesNoLongerChangeMeaningWhenPrinted) {
  const std::string text = ";\rr\n(setplay:name c)";
  ASSERT_EQ(text.size(), 20u);
  const ParseResult parsed = parse(text);
  if (!has_errors(parsed.diagnostics)) {
    EXPECT_TRUE(reads_back(parsed.document, print(parsed.document)));
  }
  for (const Setplay& s : parsed.document.setplays)
    for (const Comment& c : s.comments) EXPECT_EQ(c.text.find('\r'), std::string::npos);
}

}  // namespace
}  // namespace setplay
