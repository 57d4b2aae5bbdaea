// validate() over parsed text: each row edits the library-dialect thesis corner and
// expects a code at a line and column (1-based, via SourceMap).
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <string>
#include <vector>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

// The thesis corner (Fig. 4.7) as the FC Portugal library reads it. Line numbers in
// the rows below refer to this layout.
constexpr std::string_view kCorner = R"((setplay :name simpleCorner :id 0
 :players (list (playerRole :roleName cornerP)
  (playerRole :roleName receiver) (playerRole :roleName shooter))
 :steps (seq
  (step :id 0 :waitTime 15 :abortTime 70
   :participants (list (at cornerP (pt :x 52 :y 34))
    (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
   :condition (playm ck_our) :leadPlayer cornerP
   :transitions (list (nextStep :id 1
    :condition (canPassPl :from cornerP :to receiver)
    :directives (list (do :players cornerP :actions (bto :players receiver))
     (do :players receiver :actions (intercept))))))
  (step :id 1 :waitTime 5 :abortTime 70
   :participants (list (at cornerP (pt :x 52 :y 34))
    (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
   :condition (and (bowner :players receiver) (playm play_on))
   :leadPlayer receiver
   :transitions (list (nextStep :id 2
    :condition (canPassPl :from receiver :to shooter)
    :directives (list (do :players receiver :actions (bto :players shooter))
     (do :players shooter :actions (intercept))))))
  (step :id 2 :waitTime 0 :abortTime 70
   :participants (list (at cornerP (pt :x 52 :y 34))
    (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
   :condition (and (bowner :players shooter) (playm play_on))
   :leadPlayer shooter
   :transitions (list (finish
    :condition (canShoot :players shooter)
    :directives (list (do :players shooter :actions (shoot))))))))
)";

std::string describe(const Diagnostics& diagnostics, const SourceMap& map) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += format_diagnostic(d, "corner", map) + "\n";
  return out;
}

TEST(ValidateText, ThesisCornerParsesAndValidatesClean) {
  const ParseResult parsed = parse(kCorner);
  const SourceMap map(kCorner);
  ASSERT_TRUE(parsed.diagnostics.empty()) << describe(parsed.diagnostics, map);
  ASSERT_EQ(parsed.document.setplays.size(), 1u);
  const Diagnostics diagnostics = validate(parsed.document);
  EXPECT_TRUE(diagnostics.empty()) << describe(diagnostics, map);
}

// The thesis' own text (BNF spellings aside: it has :leadPlayer, bare directives).
TEST(ValidateText, ThesisFigureAsPrintedValidatesClean) {
  constexpr std::string_view figure = R"((setplay :name simpleCorner
:players (list (playerRole :roleName cornerP)
(playerRole :roleName receiver) (playerRole :roleName shooter))
:steps
(seq (step :id 0 :waitTime 15 :abortTime 70
:participants (list (at cornerP (pt :x 52 :y 34))
(at receiver (pt :x 40 :y 25))(at shooter (pt :x 36 :y 2)))
:condition (playm ck_our) :leadPlayer cornerP
:transitions (list
(nextStep :id 1
:condition (canPassPl :from cornerP :to receiver)
:directives (list
(do :players cornerP :actions (bto :players receiver))
(do :players receiver :actions (intercept))))))
(step :id 1 :waitTime 5 :abortTime 70
:participants (list (at cornerP (pt :x 52 :y 34))
(at receiver (pt :x 40 :y 25))(at shooter (pt :x 36 :y 2)))
:condition (and (bowner :players receiver) (playm play_on))
:leadPlayer receiver
:transitions (list
(nextStep :id 2
:condition (canPassPl :from receiver :to shooter)
:directives (list
(do :players receiver :actions (bto :players shooter))
(do :players shooter:actions (intercept))))))
(step :id 2 :abortTime 70
:participants (list (at cornerP (pt :x 52 :y 34))
(at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
:condition (and (bowner :players shooter) (playm play_on) )
:leadPlayer shooter
:transitions (list
(finish :condition (canShoot :players shooter)
:directives (do :players shooter :actions (shoot)))))))
)";
  const ParseResult parsed = parse(figure);
  const SourceMap map(figure);
  ASSERT_FALSE(has_errors(parsed.diagnostics)) << describe(parsed.diagnostics, map);
  // The figure has no `:id`, which only the FC Portugal library needs (W304).
  const Diagnostics diagnostics = validate(parsed.document);
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics, map);
  EXPECT_EQ(diagnostics.front().code, "W304");
}

struct TextRow {
  const char* name;
  const char* find;     // first occurrence in kCorner ...
  const char* replace;  // ... replaced by this
  const char* code;
  std::uint32_t line, column;
  const char* hint_contains = "";
  const char* profile = "rcss2d";
  const char* parameters = "";  // declared after `:id 0` when not empty
};

std::string edited(const TextRow& row) {
  std::string text(kCorner);
  const std::size_t at = text.find(row.find);
  if (at == std::string::npos) {
    ADD_FAILURE() << row.name << ": `" << row.find << "` is not in the corner text";
    return text;
  }
  text.replace(at, std::string_view(row.find).size(), row.replace);
  if (*row.parameters != '\0') {
    // Same line as `:id 0`, so that the rows' line numbers still hold.
    const std::size_t header = text.find(":id 0\n");
    text.insert(header + 5, std::string(" :parameters (list ") + row.parameters + ")");
  }
  return text;
}

class ValidateTextRows : public ::testing::TestWithParam<TextRow> {};

TEST_P(ValidateTextRows, CodeLineAndColumn) {
  const TextRow& row = GetParam();
  const std::string text = edited(row);
  const ParseResult parsed = parse(text);
  const SourceMap map(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics)) << row.name << "\n" << describe(parsed.diagnostics, map);
  const Diagnostics diagnostics = validate(parsed.document, {row.profile});
  const auto found = std::find_if(diagnostics.begin(), diagnostics.end(),
                                  [&](const Diagnostic& d) { return d.code == row.code; });
  ASSERT_NE(found, diagnostics.end()) << row.name << "\n" << describe(diagnostics, map);
  const LineColumn where = map.locate(found->span.begin);
  EXPECT_EQ(where.line, row.line) << row.name << "\n" << describe(diagnostics, map);
  EXPECT_EQ(where.column, row.column) << row.name << "\n" << describe(diagnostics, map);
  EXPECT_NE(found->hint.find(row.hint_contains), std::string::npos) << found->hint;
}

const TextRow kTextRows[] = {
    {"misspelt participant", "(at receiver (pt :x 40 :y 25))", "(at recever (pt :x 40 :y 25))",
     "E201", 7, 9, "did you mean `receiver`?"},
    {"misspelt lead player", ":leadPlayer cornerP", ":leadPlayer cornerp", "E201", 8, 42,
     "did you mean `cornerP`?"},
    {"misspelt directive player", "(do :players cornerP", "(do :players corner", "E201", 11, 36},
    {"role declared twice", "(playerRole :roleName shooter))",
     "(playerRole :roleName shooter) (playerRole :roleName shooter))", "E202", 3, 66},
    {"role prefix", "(playerRole :roleName shooter))",
     "(playerRole :roleName shooter) (playerRole :roleName shooter2))", "W203", 3, 35},
    {"player 12", "(playerRole :roleName shooter))",
     "(playerRole :roleName shooter) (player :team opp :number 12))", "E204", 3, 66},
    {"lead player outside the step", ":leadPlayer cornerP", ":leadPlayer (player :team our :number 9)",
     "E210", 8, 42},
    {"no lead player", " :leadPlayer cornerP", "", "W211", 5, 3},
    {"no step 0", "(step :id 0 ", "(step :id 3 ", "E212", 1, 1},
    {"step id twice", "(step :id 2 ", "(step :id 1 ", "E213", 22, 3},
    {"next step missing", "(nextStep :id 2", "(nextStep :id 9", "E214", 18, 23,
     "the steps are 0, 1, 2"},
    {"step 2 unreachable", "(nextStep :id 2", "(finish", "W215", 22, 3},
    {"never finishes", "(list (finish", "(list (abort", "W217", 1, 1},
    {"wait beyond abort", ":waitTime 5 :abortTime 70", ":waitTime 80 :abortTime 70", "E218", 13, 3},
    {"undeclared parameter", "(at cornerP (pt :x 52 :y 34))", "(at cornerP Corner)", "E220", 6, 36},
    {"decimal as region", "(at cornerP (pt :x 52 :y 34))", "(at cornerP Depth)", "E222", 6, 36, "",
     "rcss2d", "(decimal :name Depth)"},
    {"region as a number", "(pt :x 52 :y 34)", "(pt :x Zone :y 34)", "E222", 6, 36, "", "rcss2d",
     "(regVar :name Zone)"},
    {"point as a region", "(at cornerP (pt :x 52 :y 34))", "(at cornerP Spot)", "W223", 6, 36,
     "ptVar", "rcss2d", "(ptVar :name Spot)"},
    {"parameter twice", "simpleCorner", "simpleCorner", "E221", 1, 72, "", "rcss2d",
     "(ptVar :name Spot) (ptVar :name Spot)"},
    {"unknown region", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (regNamed :name their_penalty_bx))", "E230", 6, 36,
     "did you mean `their_penalty_box`?"},
    {"SPlanner alias", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (regNamed :name opp_penalty_box))", "W231", 6, 36, "their_penalty_box"},
    {"unknown play mode", "(playm ck_our)", "(playm ck_ours)", "E232", 8, 15,
     "did you mean `ck_our`?"},
    {"rec with three points", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (rec :points (list (pt :x 0 :y 0) (pt :x 1 :y 1) (pt :x 2 :y 2) )))", "E240", 6,
     36},
    {"arc radii swapped", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (arc :center (pt :x 40 :y 0) :radius_small 5 :radius_large 2 :angle_begin 0 "
     ":angle_span 90))",
     "E242", 6, 36, "swap"},
    {"off the field", "(pt :x 36 :y 2)", "(pt :x 60 :y 2)", "W245", 7, 48},
    {"ppos min above max", "(playm ck_our)",
     "(ppos :players (list (player :team opp :number 0)) :min 3 :max 1 :region (regNamed :name "
     "their_penalty_box))",
     "E250", 8, 15},
    {"pass type", "(bto :players receiver)", "(bto :players receiver :type fastt)", "W254", 11, 53,
     "did you mean `fast`?"},
    {"opponent in a directive", "(do :players cornerP", "(do :players (player :team opp :number 4)",
     "E206", 11, 36, "opponents"},
    {"participant twice", "(at shooter (pt :x 36 :y 2)))",
     "(at shooter (pt :x 36 :y 2)) (at receiver (pt :x 30 :y 20)))", "E219", 7, 69},
    {"variable without parameter", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (regVar :name Somewhere))", "W224", 6, 36},
    {"triang with two points", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (triang :points (list (pt :x 0 :y 0) (pt :x 1 :y 1) )))", "E241", 6, 36},
    {"arc negative radius", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (arc :center (pt :x 40 :y 0) :radius_small -1 :radius_large 2 :angle_begin 0 "
     ":angle_span 90))",
     "E243", 6, 36},
    {"arc span beyond a turn", "(at cornerP (pt :x 52 :y 34))",
     "(at cornerP (arc :center (pt :x 40 :y 0) :radius_small 1 :radius_large 2 :angle_begin 0 "
     ":angle_span 720))",
     "E244", 6, 36},
    {"empty and", "(playm ck_our)", "(and)", "E252", 8, 15},
    {"ppos min above the list", "(playm ck_our)",
     "(ppos :players (list receiver shooter) :min 3 :region (regNamed :name field))", "W256", 8, 15},
    {"step without transitions",
     ":transitions (list (finish\n    :condition (canShoot :players shooter)\n"
     "    :directives (list (do :players shooter :actions (shoot)))))",
     "", "W216", 22, 3},
    {"clear", "(bto :players receiver)", "(clear :region (regNamed :name far_left))", "W271", 11, 53},
    {"step id wraps", "(step :id 2 ", "(step :id 65538 ", "W270", 22, 3},
    {"unknown profile", "simpleCorner", "simpleCorner", "E260", 1, 1, "did you mean `msl`?", "msll"},
};

INSTANTIATE_TEST_SUITE_P(Corner, ValidateTextRows, ::testing::ValuesIn(kTextRows),
                         [](const ::testing::TestParamInfo<TextRow>& test_info) {
                           std::string name = std::string(test_info.param.code) + "_";
                           for (const char* c = test_info.param.name; *c; ++c)
                             name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
                           return name;
                         });

TEST(ValidateText, DuplicateSetplaysPointAtTheSecond) {
  std::string text(kCorner);
  text += text;  // the second copy starts on line 30
  const ParseResult parsed = parse(text);
  const SourceMap map(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics)) << describe(parsed.diagnostics, map);
  const Diagnostics diagnostics = validate(parsed.document);
  ASSERT_EQ(diagnostics.size(), 2u) << describe(diagnostics, map);
  for (const Diagnostic& d : diagnostics) {
    EXPECT_TRUE(d.code == "W261" || d.code == "W262") << d.code;
    EXPECT_EQ(map.locate(d.span.begin).line, 30u);
    EXPECT_EQ(map.locate(d.span.begin).column, 1u);
  }
}

// Repeats are found pairwise among a few players and by sorting among many: both ways
// report each repeat, and only the repeats, at the later one.
TEST(ValidateText, RepeatedPlayersAreFoundAmongFewAndAmongMany) {
  for (const int roles : {5, 32, 33, 200}) {
    std::string players, participants;
    for (int i = 0; i < roles; ++i) players += " r" + std::to_string(i);
    players += " r2 (player :team our :number 3) (player :team our :number 3)";
    for (int i = 0; i < roles; ++i) participants += " r" + std::to_string(i);
    participants += " r1";
    const std::string text = "(setplay :name s :id 1 :players (list" + players +
                             ") :steps (seq (step :id 0 :participants (list" + participants +
                             ") :leadPlayer r0 :transitions (list (finish)))))";
    const ParseResult parsed = parse(text);
    ASSERT_FALSE(has_errors(parsed.diagnostics)) << roles;
    std::vector<std::uint32_t> e202, e219;
    for (const Diagnostic& d : validate(parsed.document)) {
      if (d.code == "E202") e202.push_back(d.span.begin);
      if (d.code == "E219") e219.push_back(d.span.begin);
    }
    ASSERT_EQ(e202.size(), 2u) << roles;  // the second r2 and the second number 3
    EXPECT_EQ(e202[0], text.find(" r2 (player") + 1) << roles;
    EXPECT_EQ(e202[1], text.rfind("(player :team our :number 3)")) << roles;
    ASSERT_EQ(e219.size(), 1u) << roles;
    EXPECT_EQ(e219[0], text.rfind(" r1)") + 1) << roles;
  }
}

TEST(ValidateText, FindingsComeInSourceOrder) {
  std::string text(kCorner);
  text.replace(text.find("(playm ck_our)"), 14, "(playm ck_ours)");  // line 8
  text.replace(text.find("(at receiver (pt :x 40 :y 25))"), 30, "(at recever (pt :x 40 :y 25))");  // line 7
  const Diagnostics diagnostics = validate(parse(text).document);
  ASSERT_GE(diagnostics.size(), 2u);
  for (std::size_t i = 1; i < diagnostics.size(); ++i)
    EXPECT_LE(diagnostics[i - 1].span.begin, diagnostics[i].span.begin);
  EXPECT_EQ(diagnostics[0].code, "E201");
  EXPECT_EQ(diagnostics[1].code, "E232");
}

TEST(ValidateText, FormattedDiagnosticNamesFileLineColumnCodeAndHint) {
  TextRow row{"", "(at receiver (pt :x 40 :y 25))", "(at recever (pt :x 40 :y 25))", "E201", 0, 0};
  const std::string text = edited(row);
  const Diagnostics diagnostics = validate(parse(text).document);
  ASSERT_FALSE(diagnostics.empty());
  EXPECT_EQ(format_diagnostic(diagnostics.front(), "corner.setplay", SourceMap(text)),
            "corner.setplay:7:9: error: role `recever` is not declared [E201]\n"
            "corner.setplay:7:9: note: did you mean `receiver`?");
}

}  // namespace
}  // namespace setplay
