// Whole setplays and documents: the canonical layout, the header order, the line-end rule
// the old library needs, the prefix-role rule, and `;` comments with and without --strict.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <vector>

#include "printer_build_helpers.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

using namespace build;

Transition next_step(std::uint32_t id, Condition c, std::vector<Directive> directives) {
  Transition t;
  t.kind = TransitionKind::next_step;
  t.next_step = id;
  t.condition = std::move(c);
  t.directives = std::move(directives);
  return t;
}

Condition can_pass(std::string from, std::string to) {
  Condition c = cond(ConditionKind::canPassPl, "canPassPl");
  c.players = {role(std::move(from))};
  c.to_players = {role(std::move(to))};
  return c;
}

Directive pass_and_intercept_do(std::string from) {
  return directive(false, {role(std::move(from))}, {action(ActionKind::intercept, "intercept")});
}

// The thesis corner (Fig. 4.7), two steps of it, with every header field.
Setplay corner() {
  Setplay s;
  s.name = "simpleCorner";
  s.id = 0;
  s.invertible = true;
  s.version = "splanner_1.5";
  s.comment = "corner to the near post";
  s.parameters = {{"Depth", ParamType::decimal, {}}, {"Zone", ParamType::region, {}},
                  {"Spot", ParamType::point, {}}, {"Count", ParamType::integer, {}}};
  s.players = {role("cornerP"), role("receiver"), player(Team::our, 9)};
  s.abort_condition = cond(ConditionKind::false_, "false");

  Step first;
  first.id = 0;
  first.wait_time = 15;
  first.abort_time = 70;
  first.participants = {{role("cornerP"), at_point(xy(52, 34)), {}},
                        {role("receiver"), at_point(xy(40, 25)), {}}};
  first.condition = playm("ck_our");
  first.lead_player = role("cornerP");
  first.transitions = {next_step(
      1, can_pass("cornerP", "receiver"),
      {directive(false, {role("cornerP")},
                 {with_players(action(ActionKind::bto, "bto"), {role("receiver")})}),
       pass_and_intercept_do("receiver")})};

  Step second;
  second.id = 1;
  second.wait_time = 5;
  second.abort_time = 0;
  second.participants = {{role("receiver"), std::nullopt, {}}};
  second.lead_player = role("receiver");
  Transition finish;
  finish.kind = TransitionKind::finish;
  finish.directives = {directive(false, {role("receiver")}, {action(ActionKind::shoot, "shoot")})};
  second.transitions = {finish};

  s.steps = {first, second};
  return s;
}

const char* const kCornerText =
    "(setplay :name simpleCorner :id 0 :invertible true :version splanner_1.5 \n"
    "  :comment (corner to the near post)\n"
    "  :parameters (list (decimal :name Depth) (regVar :name Zone) (ptVar :name Spot) "
    "(integer :name Count))\n"
    "  :players (list (playerRole :roleName cornerP) (playerRole :roleName receiver) "
    "(player :team our :number 9))\n"
    "  :abortCond (false)\n"
    "  :steps (seq \n"
    "    (step :id 0 :waitTime 15 :abortTime 70 \n"
    "      :participants (list (at cornerP (pt :x 52 :y 34)) (at receiver (pt :x 40 :y 25)))\n"
    "      :condition (playm ck_our)\n"
    "      :leadPlayer cornerP \n"
    "      :transitions (list \n"
    "        (nextStep :id 1 :condition (canPassPl :from (list cornerP) :to (list receiver))\n"
    "          :directives (list \n"
    "            (do :players (list cornerP) :actions (list (bto :players (list receiver))))\n"
    "            (do :players (list receiver) :actions (list (intercept)))))))\n"
    "    (step :id 1 :waitTime 5 :abortTime 0 \n"
    "      :participants (list receiver)\n"
    "      :leadPlayer receiver \n"
    "      :transitions (list \n"
    "        (finish \n"
    "          :directives (list \n"
    "            (do :players (list receiver) :actions (list (shoot)))))))))";

TEST(PrintSetplay, WritesTheCanonicalLayoutInTheFixedHeaderOrder) {
  EXPECT_EQ(print(corner()), kCornerText);
}

TEST(PrintSetplay, MinimalSetplayStillWritesInvertibleAndSteps) {
  Setplay s;
  s.name = "empty";
  EXPECT_EQ(print(s), "(setplay :name empty :invertible false \n  :steps (seq))");
}

TEST(PrintSetplay, StepFragmentIsTheBlockOfAFullPrintAtIndentZero) {
  Setplay s = corner();
  EXPECT_EQ(print(s.steps[1]),
            "(step :id 1 :waitTime 5 :abortTime 0 \n"
            "  :participants (list receiver)\n"
            "  :leadPlayer receiver \n"
            "  :transitions (list \n"
            "    (finish \n"
            "      :directives (list \n"
            "        (do :players (list receiver) :actions (list (shoot)))))))");
}

// The library reads files line by line and glues the lines together.
void expect_every_line_ends_safely(const std::string& text, bool comments_allowed) {
  std::istringstream lines(text);
  std::string line;
  int number = 0;
  while (std::getline(lines, line)) {
    ++number;
    if (line.empty()) continue;  // a blank line glues nothing
    const auto first = line.find_first_not_of(' ');
    if (first != std::string::npos && line[first] == ';') {
      EXPECT_TRUE(comments_allowed) << "comment on line " << number << ": " << line;
      continue;
    }
    const char last = line.back();
    EXPECT_TRUE(last == ' ' || last == '(' || last == ')')
        << "line " << number << " ends in a token: [" << line << "]";
  }
}

TEST(PrintSetplay, EveryLineEndsWithSpaceOrParenthesis) {
  Document d;
  d.setplays = {corner(), corner()};
  d.setplays[1].name = "second";
  d.setplays[1].comments = {comment(" second one")};
  d.setplays[1].steps[0].comments = {comment(" step comment")};
  expect_every_line_ends_safely(print(d), true);
  expect_every_line_ends_safely(print(d, {.keep_comments = false}), false);
}

// ------------------------------------------------------------------------ prefix rule
TEST(PrintSetplay, BareRoleNamesWhenNoNameIsAPrefixOfAnother) {
  Setplay s;
  s.name = "p";
  s.players = {role("Player1"), role("Player2")};
  Step step;
  step.participants = {{role("Player1"), std::nullopt, {}}};
  step.lead_player = role("Player2");
  s.steps = {step};
  const std::string text = print(s);
  EXPECT_NE(text.find(":participants (list Player1)"), std::string::npos) << text;
  EXPECT_NE(text.find(":leadPlayer Player2)"), std::string::npos) << text;
}

TEST(PrintSetplay, EveryRoleReferenceIsSpelledOutWhenANameIsAPrefixOfAnother) {
  Setplay s;
  s.name = "p";
  s.players = {role("Player1"), role("Player10")};
  Step step;
  step.participants = {{role("Player1"), at_point(of_player(role("Player10"))), {}}};
  step.lead_player = role("Player10");
  step.condition = bowner({role("Player1")});
  Transition t;
  t.kind = TransitionKind::finish;
  t.directives = {directive(false, {role("Player1")},
                            {with_players(action(ActionKind::bto, "bto"), {role("Player10")})})};
  step.transitions = {t};
  s.steps = {step};
  EXPECT_EQ(print(s),
            "(setplay :name p :invertible false \n"
            "  :players (list (playerRole :roleName Player1) (playerRole :roleName Player10))\n"
            "  :steps (seq \n"
            "    (step :id 0 :waitTime 0 :abortTime 0 \n"
            "      :participants (list (at (playerRole :roleName Player1) (pt :player "
            "(playerRole :roleName Player10))))\n"
            "      :condition (bowner :players (list (playerRole :roleName Player1)))\n"
            "      :leadPlayer (playerRole :roleName Player10)\n"
            "      :transitions (list \n"
            "        (finish \n"
            "          :directives (list \n"
            "            (do :players (list (playerRole :roleName Player1)) :actions (list (bto "
            ":players (list (playerRole :roleName Player10)))))))))))");
}

TEST(PrintSetplay, PrefixRuleAlsoSeesUndeclaredReferences) {
  Setplay s;
  s.name = "p";
  s.players = {role("a")};
  Step step;
  step.lead_player = role("ab");  // undeclared, but the library would still mix them up
  s.steps = {step};
  EXPECT_NE(print(s).find(":leadPlayer (playerRole :roleName ab)"), std::string::npos);
}

TEST(PrintSetplay, PrefixRuleIsPerSetplay) {
  Document d;
  Setplay risky;
  risky.name = "risky";
  risky.players = {role("a"), role("ab")};
  Setplay safe;
  safe.name = "safe";
  safe.players = {role("a")};
  Step step;
  step.lead_player = role("a");
  safe.steps = {step};
  d.setplays = {risky, safe};
  const std::string text = print(d);
  EXPECT_NE(text.find(":leadPlayer a)"), std::string::npos) << text;
}

// --------------------------------------------------------------------------- comments
Document commented() {
  Document d;
  Setplay s;
  s.name = "c";
  s.comments = {comment(" before the setplay"), comment("")};
  Step step;
  step.comments = {comment(" before the step")};
  Transition t;
  t.kind = TransitionKind::abort;
  t.comments = {comment(" before the transition")};
  step.transitions = {t};
  s.steps = {step};
  s.trailing_comments = {comment(" end of c"), comment(" really")};
  d.setplays = {s};
  d.trailing_comments = {comment(" end of file")};
  return d;
}

TEST(PrintComments, EachCommentOnItsOwnLineBeforeWhatItIsAttachedTo) {
  EXPECT_EQ(print(commented()),
            "; before the setplay\n"
            ";\n"
            "(setplay :name c :invertible false \n"
            "  :steps (seq \n"
            "    ; before the step\n"
            "    (step :id 0 :waitTime 0 :abortTime 0 \n"
            "      :transitions (list \n"
            "        ; before the transition\n"
            "        (abort))))\n"
            "  ; end of c\n"
            "  ; really\n"
            ")\n"
            "; end of file\n");
}

TEST(PrintComments, StrictDropsEveryComment) {
  EXPECT_EQ(print(commented(), {.keep_comments = false}),
            "(setplay :name c :invertible false \n"
            "  :steps (seq \n"
            "    (step :id 0 :waitTime 0 :abortTime 0 \n"
            "      :transitions (list \n"
            "        (abort)))))\n");
}

TEST(PrintComments, CommentTextNeverBreaksTheLine) {
  Document d;
  d.trailing_comments = {comment(" two\nlines")};
  EXPECT_EQ(print(d), "; two lines\n");
}

TEST(PrintSetplay, FreeTextCommentIsWrittenTheWayTheParserReadsIt) {
  Setplay s;
  s.name = "c";
  s.comment = "  near \t post\n  run ";
  EXPECT_EQ(print(s), "(setplay :name c :invertible false \n  :comment (near post run)\n  :steps (seq))");
}

TEST(PrintDocument, SetplaysAreSeparatedByABlankLine) {
  Document d;
  Setplay a;
  a.name = "a";
  Setplay b;
  b.name = "b";
  d.setplays = {a, b};
  EXPECT_EQ(print(d),
            "(setplay :name a :invertible false \n  :steps (seq))\n"
            "\n"
            "(setplay :name b :invertible false \n  :steps (seq))\n");
}

TEST(PrintDocument, EmptyDocumentIsEmptyText) { EXPECT_EQ(print(Document{}), ""); }

}  // namespace
}  // namespace setplay
