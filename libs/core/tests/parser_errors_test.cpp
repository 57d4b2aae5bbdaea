// Syntax diagnostics: every E1xx/W1xx code with its line and column, several errors in
// one file, recovery at step and setplay boundaries, and the limits no input can cross.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

std::string listing(const Diagnostics& diagnostics, std::string_view text) {
  const SourceMap map(text);
  std::string out;
  for (const Diagnostic& d : diagnostics) out += format_diagnostic(d, "in", map) + "\n";
  return out;
}

struct CodeRow {
  const char* code;
  std::string text;
  std::uint32_t line, column;
  const char* message_part;
};
void PrintTo(const CodeRow& row, std::ostream* os) { *os << row.code << " " << row.message_part; }

class ParserCodes : public testing::TestWithParam<CodeRow> {};

// The row's code is reported at the row's line and column, with a message that says what.
TEST_P(ParserCodes, ReportedWithLineAndColumn) {
  const CodeRow& row = GetParam();
  const ParseResult result = parse(row.text);
  const SourceMap map(row.text);
  const Diagnostic* found = nullptr;
  for (const Diagnostic& d : result.diagnostics)
    if (d.code == row.code && !found) found = &d;
  ASSERT_NE(found, nullptr) << listing(result.diagnostics, row.text);
  const LineColumn at = map.locate(found->span.begin);
  EXPECT_EQ(at.line, row.line) << listing(result.diagnostics, row.text);
  EXPECT_EQ(at.column, row.column) << listing(result.diagnostics, row.text);
  EXPECT_NE(found->message.find(row.message_part), std::string::npos) << found->message;
  EXPECT_EQ(found->severity, row.code[0] == 'E' ? Severity::error : Severity::warning);
}

// A setplay whose second line is `line2`, the rest closed around it.
std::string with_step(const std::string& line2) {
  return "(setplay :name t :players (list a b) :steps (seq\n" + line2 + "\n))";
}

INSTANTIATE_TEST_SUITE_P(
    Rows, ParserCodes,
    testing::Values(
        CodeRow{"E101", with_step("(step :id 0 :waitTime #3)"), 2, 23, "unexpected character `#`"},
        CodeRow{"E101", with_step("(step :id 0) \xC3\xA9"), 2, 14, "unexpected character `\xC3\xA9`"},
        CodeRow{"E102", with_step("(step :id 0)") + std::string("\0", 1), 3, 3, "NUL"},
        CodeRow{"E102", with_step(std::string("(step :id 0) ; a\0b", 18)), 2, 17, "NUL"},
        CodeRow{"E103", with_step("(step :id 0) \xFF"), 2, 14, "invalid UTF-8"},
        CodeRow{"E103", with_step("(step :id 0) ; caf\xC3"), 2, 19, "invalid UTF-8"},
        CodeRow{"E105", std::string(300, '('), 1, 257, "deeper than 256"},
        CodeRow{"E106", "(setplay :name t\n  :players (list a", 2, 19, "2 unclosed"},
        CodeRow{"E107", "(setplay :name t :players a :steps (step :id 0)))", 1, 49, "without a matching"},
        CodeRow{"E110", "junk (setplay :name t :players a :steps (step :id 0))", 1, 1,
                "expected `(setplay`, found `junk`"},
        CodeRow{"E110", "(setplay :name t :players a :steps (step :id 0))\n(hold)", 2, 1,
                "after the last setplay, found `(hold`"},
        CodeRow{"E110", with_step("(step :id 0 :transitions (nextStep :id 1 junk))"), 2, 42,
                "expected `:condition`, `:directives` or `)` after the next step id, found `junk`"},
        CodeRow{"E111", "; only a comment\n", 2, 1, "no setplay"},
        CodeRow{"E111", "", 1, 1, "no setplay"},
        CodeRow{"E112", with_step("(step :id 0 :wait 3)"), 2, 13, "`:wait` is not a field of `(step`"},
        CodeRow{"E113", with_step("(step :id 0 :id 1)"), 2, 13, "`:id` is given twice"},
        CodeRow{"E114", with_step("(step :id 0 :waitTime 1.5)"), 2, 23, "unsigned integer"},
        CodeRow{"E114", with_step("(step :id -1)"), 2, 11, "unsigned integer"},
        CodeRow{"E114", with_step("(step :id 4294967296)"), 2, 11, "too large"},
        CodeRow{"E114", with_step("(step :id 0 :condition (ppos :players a :min x :region R))"), 2, 46,
                "`:min`"},
        CodeRow{"E115", with_step("(step :id 0 :participants (at a (pt :x 1..2 :y 0)))"), 2, 40,
                "expected `:x` (a number"},
        CodeRow{"E116", "(setplay :name 3.5x :players a :steps (step :id 0))", 1, 16, "the setplay name"},
        CodeRow{"E117", with_step("(step :id 0 :transitions (finish :directives (list (do :players a "
                                  ":actions (kick 3))))))"),
                2, 77, "unknown action `kick` with `3`"},
        CodeRow{"E117", with_step("(step :id 0 :transitions (finish :directives (list (do :players a "
                                  ":actions (kick :power 3))))))"),
                2, 82, "`:power` is not a field of `(kick`"},
        CodeRow{"E118", with_step("(step :id 0 :condition (rainy :region R :players a))"), 2, 24,
                "unknown condition `rainy` with both"},
        CodeRow{"E119", with_step("(step :id 0 :participants (at a (circle :r 1)))"), 2, 34,
                "`(circle` is not a region"},
        CodeRow{"E119", with_step("(step :id 0 :participants (at a (ptRel :x 1 :y 1 :pt 7)))"), 2, 54,
                "expected a point"},
        CodeRow{"E120", with_step("(step :id 0 :leadPlayer (role x))"), 2, 25, "expected a player"},
        CodeRow{"E121", "(setplay :name t :invertible yes :players a :steps (step :id 0))", 1, 30,
                "`true` or `false`"},
        CodeRow{"E122", with_step("(step :id 0 :transitions (list (goto :id 1)))"), 2, 32,
                "expected a transition"},
        CodeRow{"E123", with_step("(step :id 0) (stp :id 1)"), 2, 14, "expected a step"},
        CodeRow{"E123", "(setplay :name t :players a :steps 5)", 1, 36, "the steps"},
        CodeRow{"E124", with_step("(step :id 0 :transitions (finish :directives (list (does :players a))))"),
                2, 52, "expected a directive"},
        CodeRow{"E125", "(setplay :name t :parameters (list (real :name X)) :players a :steps (step :id 0))",
                1, 36, "expected a parameter"},
        CodeRow{"E125", "(setplay :name t :parameters (parameter :name X :type colour) :players a :steps (step :id 0))",
                1, 55, "a parameter type"},
        CodeRow{"E126", with_step("(step :id 0 :condition (time = 3))"), 2, 30, "expected a comparison"},
        CodeRow{"E126", with_step("(step :id 0 :condition (< 3 minutes))"), 2, 29, "a subject"},
        CodeRow{"E127", with_step("(step :id 0 :participants (at a (pt :x 1)))"), 2, 33, "`(pt` needs `:y`"},
        CodeRow{"E127", with_step("(step :id 0 :transitions (nextStep :condition (true)))"), 2, 26,
                "`(nextStep` needs `:id`"},
        CodeRow{"E127", with_step("(step :id 0 :participants (at a (arc :center (pt ball) :radius_small 1)))"), 2,
                33, "`:radius_large`"},
        CodeRow{"E127", with_step("(step :id 0 :transitions (finish :directives (list (do :players a "
                                  ":actions (bto :region R :players b))))))"),
                2, 76, "not several"},
        CodeRow{"W101", with_step("(step :id 0 :transitions (finish :directives (list (do :players a "
                                  ":actions (chip :players b))))))"),
                2, 76, "unknown action `chip`, kept"},
        CodeRow{"W102", with_step("(step :id 0 :condition (windy))"), 2, 24, "unknown condition `windy`, kept"},
        CodeRow{"W104", "(setplay :name t\n :invertable true :players a :steps (step :id 0))", 2, 2,
                "`:invertable`"},
        CodeRow{"W105", with_step("(step :id 0 :transitions (finish :directives (do :players a :actions (hold))))"),
                2, 34, "without `(list ...)`"}));

TEST(ParserCodes, EveryCodeIsDocumentedInDiagnosticsMd) {
  std::string doc;
  {
    FILE* f = std::fopen((std::string(SETPLAY_SOURCE_DIR) + "/docs/diagnostics.md").c_str(), "rb");
    ASSERT_NE(f, nullptr);
    char buffer[4096];
    for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, f)) > 0;) doc.append(buffer, n);
    std::fclose(f);
  }
  for (const char* code : {"E101", "E102", "E103", "E104", "E105", "E106", "E107", "E110", "E111",
                           "E112", "E113", "E114", "E115", "E116", "E117", "E118", "E119", "E120",
                           "E121", "E122", "E123", "E124", "E125", "E126", "E127", "E199", "W101",
                           "W102", "W103", "W104", "W105", "W199"})
    EXPECT_NE(doc.find(std::string("### ") + code), std::string::npos) << code;
}

// ------------------------------------------------------------------ many errors
TEST(ParserRecovery, AllErrorsOfAFileAreReportedInSourceOrder) {
  const std::string text =
      "(setplay :name t :players (list a b) :steps (seq\n"
      "  (step :id 0 :waitTime x)\n"                            // E114 at 2:24
      "  (step :id 1 :bogus 2 :abortTime 3)\n"                  // E112 at 3:15
      "  (step :id 2 :condition (playm))\n"                     // E116 at 4:32
      "  (step :id 3 :participants (at a (pt :x 1 :y 2)) #)\n"  // E101 at 5:51
      "))\n"
      "(setplay :name u :id -4 :players a :steps (step :id 0))\n";  // E114 at 7:22
  const ParseResult result = parse(text);
  const SourceMap map(text);
  struct Expected {
    const char* code;
    std::uint32_t line, column;
  };
  const Expected expected[] = {{"E114", 2, 25}, {"E112", 3, 15}, {"E116", 4, 32}, {"E101", 5, 51},
                               {"E114", 7, 22}};
  ASSERT_EQ(result.diagnostics.size(), std::size(expected)) << listing(result.diagnostics, text);
  for (std::size_t i = 0; i < std::size(expected); ++i) {
    const LineColumn at = map.locate(result.diagnostics[i].span.begin);
    EXPECT_EQ(result.diagnostics[i].code, expected[i].code) << i;
    EXPECT_EQ(at.line, expected[i].line) << i;
    EXPECT_EQ(at.column, expected[i].column) << i;
  }
  // Everything around the errors is still there for the validator.
  ASSERT_EQ(result.document.setplays.size(), 2u);
  const Setplay& t = result.document.setplays[0];
  ASSERT_EQ(t.steps.size(), 4u);
  EXPECT_EQ(t.steps[1].abort_time, 3u);  // the field after the bad one is read
  EXPECT_EQ(t.steps[3].participants.size(), 1u);
  EXPECT_EQ(result.document.setplays[1].name, "u");
  EXPECT_EQ(result.document.setplays[1].steps.size(), 1u);
}

TEST(ParserRecovery, AnErrorInStepOneStillYieldsStepsZeroAndTwo) {
  const std::string text =
      "(setplay :name t :players (list a b) :steps (seq\n"
      "  (step :id 0 :leadPlayer a)\n"
      "  (stepp :id 1 :leadPlayer a)\n"
      "  (step :id 2 :leadPlayer b)))";
  const ParseResult result = parse(text);
  ASSERT_EQ(result.diagnostics.size(), 1u) << listing(result.diagnostics, text);
  EXPECT_EQ(result.diagnostics[0].code, "E123");
  const Setplay& t = result.document.setplays.at(0);
  ASSERT_EQ(t.steps.size(), 2u);
  EXPECT_EQ(t.steps[0].id, 0u);
  EXPECT_EQ(t.steps[1].id, 2u);
  EXPECT_EQ(t.steps[1].lead_player->role, "b");
}

TEST(ParserRecovery, ADeepErrorInsideAStepKeepsTheStepsOtherFields) {
  const std::string text = "(setplay :name t :players (list a b) :steps (seq\n"
                           "  (step :id 1 :condition (and (true) (bowner :players (list a 7.5)))\n"
                           "     :leadPlayer b :waitTime 4)))";
  const ParseResult result = parse(text);
  ASSERT_EQ(result.diagnostics.size(), 1u) << listing(result.diagnostics, text);
  EXPECT_EQ(result.diagnostics[0].code, "E120");
  const Step& s = result.document.setplays.at(0).steps.at(0);
  EXPECT_EQ(s.id, 1u);
  EXPECT_FALSE(s.condition.has_value());
  EXPECT_EQ(s.lead_player->role, "b");
  EXPECT_EQ(s.wait_time, 4u);
}

TEST(ParserRecovery, ABrokenSetplayDoesNotHideTheNextOne) {
  const std::string text = "(setplay :name a :players x :steps (seq (step :id 0 :condition (bowner))) :oops 1)\n"
                           "(setplay :name b :players x :steps (step :id 0))";
  const ParseResult result = parse(text);
  ASSERT_EQ(result.document.setplays.size(), 2u);
  EXPECT_EQ(result.document.setplays[1].name, "b");
  ASSERT_EQ(result.diagnostics.size(), 2u) << listing(result.diagnostics, text);
  EXPECT_EQ(result.diagnostics[0].code, "E127");  // (bowner) needs :players
  EXPECT_EQ(result.diagnostics[1].code, "E112");
}

// ------------------------------------------------------------------------ limits
const Diagnostic* find_code(const Diagnostics& diagnostics, std::string_view code) {
  for (const Diagnostic& d : diagnostics)
    if (d.code == code) return &d;
  return nullptr;
}

TEST(ParserLimits, TenThousandNestedParenthesesGiveALocatedErrorAndNoCrash) {
  const std::string head = "(setplay :name t :players a :steps (step :id 0 :condition ";
  const std::string text = head + std::string(10000, '(') + std::string(10000, ')') + "))";
  const ParseResult result = parse(text);
  const Diagnostic* depth = find_code(result.diagnostics, "E105");
  ASSERT_NE(depth, nullptr);
  // setplay and step are levels 1 and 2: level 257 is the 255th parenthesis of the run.
  EXPECT_EQ(depth->span.begin, head.size() + 254);
  EXPECT_EQ(result.document.setplays.size(), 1u);
  EXPECT_EQ(result.document.setplays[0].steps.size(), 1u);
}

// Each recursive construct in its own place: conditions, actions, points.
TEST(ParserLimits, DeepNestingInEveryRecursiveConstruct) {
  struct Case {
    std::string before, open, after;
  };
  const std::string head = "(setplay :name t :players a :steps (step :id 0 ";
  const Case cases[] = {
      {":condition ", "(not ", "(true)"},
      {":transitions (finish :directives (list (do :players a :actions ", "(seq ", "(hold)"},
      {":participants (at a ", "(ptRel :x 1 :y 1 :pt ", "(pt ball)"},
      {":participants (at a ", "(+ (pt ball) ", "(pt ball)"},
  };
  for (const Case& c : cases) {
    std::string text = head + c.before;
    for (int i = 0; i < 5000; ++i) text += c.open;
    text += c.after + std::string(5000 + 8, ')');
    const ParseResult result = parse(text);
    EXPECT_NE(find_code(result.diagnostics, "E105"), nullptr) << c.open;
    EXPECT_EQ(result.document.setplays.size(), 1u) << c.open;
  }
}

TEST(ParserLimits, UnclosedNestingAtDepthGivesLocatedErrors) {
  const ParseResult result = parse(std::string(100000, '('));
  ASSERT_EQ(result.diagnostics.size(), 3u);
  EXPECT_EQ(result.diagnostics[0].code, "E110");  // `(` is not `(setplay`
  EXPECT_EQ(result.diagnostics[1].code, "E105");
  EXPECT_EQ(result.diagnostics[1].span.begin, 256u);
  EXPECT_EQ(result.diagnostics[2].code, "E106");
  EXPECT_EQ(result.diagnostics[2].span.begin, 100000u);
}

TEST(ParserLimits, ASmallerDepthLimitIsHonoured) {
  ParseLimits limits;
  limits.max_depth = 6;  // (true) is at level 7
  const std::string text = "(setplay :name t :players a :steps (seq (step :id 0 :condition (and (or (not (true)))))))";
  EXPECT_TRUE(parse(text).diagnostics.empty());
  const ParseResult result = parse(text, limits);
  ASSERT_FALSE(result.diagnostics.empty());
  EXPECT_EQ(result.diagnostics[0].code, "E105");
  EXPECT_EQ(result.diagnostics[0].span.begin, text.find("(true)"));
}

TEST(ParserLimits, InputLargerThanTheLimitIsRefusedWithoutReadingIt) {
  ParseLimits limits;
  limits.max_input_bytes = 100;
  const std::string text = "(setplay :name t :players a :steps (step :id 0))" + std::string(60, ' ');
  const ParseResult result = parse(text, limits);
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].code, "E104");
  EXPECT_EQ(result.diagnostics[0].span.begin, 100u);
  EXPECT_TRUE(result.document.setplays.empty());
  limits.max_input_bytes = text.size();
  EXPECT_TRUE(parse(text, limits).diagnostics.empty());
}

TEST(ParserLimits, TheDefaultLimitIs64MiB) {
  std::string text = "(setplay :name t :players a :steps (step :id 0))";
  text.resize((64u << 20) + 1, ' ');
  const ParseResult result = parse(text);
  ASSERT_EQ(result.diagnostics.size(), 1u);
  EXPECT_EQ(result.diagnostics[0].code, "E104");
}

TEST(ParserLimits, ABinaryFileGivesABoundedNumberOfDiagnostics) {
  std::string text;
  for (int i = 0; i < 200000; ++i) text += (i % 3 == 0) ? "# " : "x\xFF ";
  const ParseResult result = parse(text);
  EXPECT_LE(result.diagnostics.size(), 1001u);
  EXPECT_EQ(result.diagnostics.back().code, "E199");
}

TEST(ParserLimits, ManyWarningsAreCappedWithAWarning) {
  std::string steps;
  for (int i = 0; i < 1200; ++i) steps += "(step :id " + std::to_string(i) + " :condition (windy))";
  const ParseResult result = parse("(setplay :name t :players a :steps (seq " + steps + "))");
  ASSERT_EQ(result.diagnostics.size(), 1001u);
  EXPECT_EQ(result.diagnostics.back().code, "W199");
  EXPECT_FALSE(has_errors(result.diagnostics));
  EXPECT_EQ(result.document.setplays.at(0).steps.size(), 1200u);
}

// The tokenizer cuts a file into batches of whole top-level forms (a few thousand tokens
// each): a file of many setplays, comments and junk between them, reads as its setplays
// read one by one, whatever batch each falls in.
TEST(ParserBatches, ManySetplaysReadAsEachReadsAlone) {
  std::string text;
  std::vector<std::string> alone;
  int junk_runs = 0;
  for (int i = 0; i < 400; ++i) {
    text += "; before " + std::to_string(i) + "\n";
    if (i % 97 == 50) {  // junk between setplays: one E110 for the run
      text += "(junk 1 2) stray words\n";
      ++junk_runs;
    }
    std::string one = "(setplay :name s" + std::to_string(i) + " :players (list a b) :steps (seq";
    for (int k = 0; k < 6; ++k)
      one += " (step :id " + std::to_string(k) + " :leadPlayer a :participants (list a (at b (pt :x 1 :y " +
             std::to_string(k) + "))) ; in " + std::to_string(k) + "\n" +
             " :transitions (list (nextStep :id " + std::to_string(k + 1) + ")))";
    one += " (step :id 6 :leadPlayer a :transitions (list (finish)))))";
    alone.push_back(one);
    text += one + "\n";
  }
  text += "; the end\n";
  const ParseResult result = parse(text);
  ASSERT_EQ(result.document.setplays.size(), alone.size());
  std::size_t e110 = 0;
  for (const Diagnostic& d : result.diagnostics) e110 += d.code == "E110";
  EXPECT_EQ(e110, static_cast<std::size_t>(junk_runs));
  EXPECT_EQ(e110, result.diagnostics.size()) << listing(result.diagnostics, text);
  for (std::size_t i = 0; i < alone.size(); ++i) {
    const Setplay& setplay = result.document.setplays[i];
    const ParseResult one = parse(alone[i]);
    ASSERT_EQ(one.document.setplays.size(), 1u);
    EXPECT_EQ(print(setplay, {.keep_comments = false}), print(one.document.setplays[0], {.keep_comments = false}));
    ASSERT_EQ(setplay.comments.size(), 1u) << i;
    EXPECT_EQ(setplay.comments[0].text, " before " + std::to_string(i));
    EXPECT_EQ(text.substr(setplay.span.begin, setplay.span.end - setplay.span.begin), alone[i]);
  }
  ASSERT_EQ(result.document.trailing_comments.size(), 1u);
  EXPECT_EQ(result.document.trailing_comments[0].text, " the end");
}

// With more problems than the cap, the first ones reported are those nearest the start of
// the file, the tokenizer's and the builder's alike: a file full of bad bytes still shows
// the misspelt fields of its first setplays.
TEST(ParserLimits, TheCapKeepsTheBuildersProblemsNearTheStart) {
  std::string text;
  for (int i = 0; i < 1500; ++i)
    text += "(setplay :name s" + std::to_string(i) + " :players a :steps (step :id 0 :bogus 1)) # \n";
  const ParseResult result = parse(text);
  ASSERT_EQ(result.diagnostics.size(), 1001u);
  EXPECT_EQ(result.diagnostics.back().code, "E199");
  const auto first_of = [&](std::string_view code) {
    for (const Diagnostic& d : result.diagnostics)
      if (d.code == code) return d.span.begin;
    return std::uint32_t{0};
  };
  EXPECT_NE(first_of("E101"), 0u);
  EXPECT_LT(first_of("E112"), text.find("s1 "));  // the first setplay's `:bogus`
}

TEST(ParserLimits, TruncatedFileKeepsWhatWasReadAndSaysWhereItEnds) {
  const std::string full = "(setplay :name t :players (list a b) :steps (seq (step :id 0 :leadPlayer a) "
                           "(step :id 1 :leadPlayer b :transitions (list (finish)))))";
  const std::string text = full.substr(0, full.find("(finish") + 7);
  const ParseResult result = parse(text);
  ASSERT_EQ(result.diagnostics.size(), 1u) << listing(result.diagnostics, text);
  EXPECT_EQ(result.diagnostics[0].code, "E106");
  EXPECT_EQ(result.diagnostics[0].span.begin, text.size());
  ASSERT_EQ(result.document.setplays.size(), 1u);
  EXPECT_EQ(result.document.setplays[0].name, "t");
  EXPECT_EQ(result.document.setplays[0].steps.size(), 2u);
}

TEST(ParserLimits, EveryPrefixOfAFileParsesWithoutCrashing) {
  const std::string full =
      "; c\n(setplay :name t :id 1 :invertible true :version v1 :comment ( c ) :parameters (list (ptVar :name P))"
      " :players (list a (player :team opp :number 3)) :abortCond (time > 9) :steps (seq (step :id 0 :waitTime 1"
      " :participants (list (at a (arc :center P :radius_small 0 :radius_large 2 :angle_begin 0 :angle_span 9)))"
      " :condition (and (ppos :players a :min 1 :region (rec :points (list (pt ball) (pt :x 1 :y 2))))) :leadPlayer a"
      " :transitions (list (nextStep :id 1 :directives (list (do :players a :actions (seq (moveToOffSideLine :y-1)"
      " (attentionTo :object (list (ball) a))))))))))";
  ASSERT_TRUE(parse(full).diagnostics.empty()) << listing(parse(full).diagnostics, full);
  for (std::size_t n = 0; n < full.size(); ++n) {
    const ParseResult result = parse(std::string_view(full).substr(0, n));
    EXPECT_TRUE(has_errors(result.diagnostics)) << n;
  }
}

}  // namespace
}  // namespace setplay
