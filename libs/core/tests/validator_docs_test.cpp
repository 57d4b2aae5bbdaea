// Every validation code is documented, tested, and documented codes are emitted (or
// marked retired): docs/diagnostics.md and the validator cannot drift apart.
#include <gtest/gtest.h>

#include "setplay/core/diagnostic_codes.hpp"

#include <fstream>
#include <regex>
#include <set>
#include <sstream>
#include <string>

namespace {

std::string read(const std::string& relative) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/" + relative);
  EXPECT_TRUE(in.good()) << relative;
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::set<std::string> matches(const std::string& text, const std::regex& pattern) {
  std::set<std::string> found;
  for (std::sregex_iterator it(text.begin(), text.end(), pattern), end; it != end; ++it)
    found.insert((*it)[1].str());
  return found;
}

// Validation (2xx) and target (3xx) codes.
const std::regex kCodeLiteral(R"re("([EW][23][0-9][0-9])")re");
const std::regex kHeading(R"(\n### ([EW][23][0-9][0-9]) )");
const std::regex kRetired(R"(\n### ([EW][23][0-9][0-9]) [^\n]*retired)");

std::set<std::string> emitted_codes() {
  std::set<std::string> codes = matches(read("libs/core/src/validator.cpp"), kCodeLiteral);
  codes.merge(matches(read("libs/core/src/target.cpp"), kCodeLiteral));
  codes.merge(matches(read("libs/core/src/agent_checks.cpp"), kCodeLiteral));
  return codes;
}

TEST(DiagnosticDocs, EveryEmittedCodeIsDocumentedAndTested) {
  const std::set<std::string> emitted = emitted_codes();
  const std::set<std::string> documented = matches(read("docs/diagnostics.md"), kHeading);
  std::set<std::string> tested = matches(read("libs/core/tests/validator_model_test.cpp"), kCodeLiteral);
  tested.merge(matches(read("libs/core/tests/target_fcportugal_test.cpp"), kCodeLiteral));
  ASSERT_GT(emitted.size(), 30u);
  for (const std::string& code : emitted) {
    EXPECT_TRUE(documented.count(code)) << code << " has no `### " << code << "` in docs/diagnostics.md";
    EXPECT_TRUE(tested.count(code)) << code << " has no row in validator_model_test.cpp or target_fcportugal_test.cpp";
  }
}

TEST(DiagnosticDocs, EveryDocumentedCodeIsEmittedOrRetired) {
  const std::string docs = read("docs/diagnostics.md");
  const std::set<std::string> emitted = emitted_codes();
  const std::set<std::string> retired = matches(docs, kRetired);
  for (const std::string& code : matches(docs, kHeading))
    EXPECT_TRUE(emitted.count(code) || retired.count(code))
        << code << " is documented but never emitted; mark it retired, never reuse it";
}

// The code table (setplay/core/diagnostic_codes.hpp) and the docs agree row for row: each
// row is the heading `### CODE — title` (retired ones say so), each heading a row, and
// the letter is the severity.
TEST(DiagnosticDocs, TheCodeTableIsTheDocsHeadings) {
  const std::string docs = read("docs/diagnostics.md");
  const std::regex heading(R"(\n### ([EW][0-9]{3}) — ([^\n]*))");
  std::set<std::string> headed;
  for (std::sregex_iterator it(docs.begin(), docs.end(), heading), end; it != end; ++it) {
    const std::string code = (*it)[1].str();
    headed.insert(code);
    const setplay::DiagnosticCode* row = setplay::find_diagnostic_code(code);
    ASSERT_NE(row, nullptr) << code << " is documented but has no row in kDiagnosticCodes";
    EXPECT_EQ((*it)[2].str(), std::string(row->title) + (row->retired ? " (retired)" : "")) << code;
  }
  for (const setplay::DiagnosticCode& row : setplay::kDiagnosticCodes) {
    EXPECT_TRUE(headed.count(row.code)) << row.code << " has a row but no heading in docs/diagnostics.md";
    EXPECT_EQ(row.severity, row.code[0] == 'E' ? setplay::Severity::error : setplay::Severity::warning) << row.code;
  }
}

}  // namespace
