// Every construct of the language and every dialect spelling, read into the model.
// Constructs are parsed inside a minimal setplay and the model fields are checked.
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "repository_files.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

std::string read_fixture(const std::string& name) {
  return test_support::read_repository_file("tests/fixtures/" + name);
}

std::string codes_of(const Diagnostics& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics) out += d.code + " " + d.message + "\n";
  return out;
}

// The text of a setplay whose only step has `condition` and a finish transition whose
// only directive runs `action`.
std::string setplay_with(const std::string& action, const std::string& condition = "(true)") {
  return "(setplay :name t :players (list a b c) :steps (seq (step :id 0 :condition " + condition +
         " :leadPlayer a :transitions (list (finish :directives (list (do :players a :actions " +
         action + ")))))))";
}

ParseResult parse_clean(const std::string& text) {
  ParseResult result = parse(text);
  EXPECT_FALSE(has_errors(result.diagnostics)) << text << "\n" << codes_of(result.diagnostics);
  return result;
}

const Action& only_action(const ParseResult& result) {
  static const Action none;
  const Document& d = result.document;
  if (d.setplays.empty() || d.setplays[0].steps.empty() ||
      d.setplays[0].steps[0].transitions.empty() ||
      d.setplays[0].steps[0].transitions[0].directives.empty() ||
      d.setplays[0].steps[0].transitions[0].directives[0].actions.empty())
    return none;
  return d.setplays[0].steps[0].transitions[0].directives[0].actions[0];
}

const Condition& only_condition(const ParseResult& result) {
  static const Condition none;
  const Document& d = result.document;
  if (d.setplays.empty() || d.setplays[0].steps.empty() || !d.setplays[0].steps[0].condition)
    return none;
  return *d.setplays[0].steps[0].condition;
}

// ------------------------------------------------------------------------ thesis
TEST(ParserThesis, Figure47VerbatimReadsIntoTheModel) {
  const std::string text = read_fixture("thesis_corner.setplay");
  ASSERT_FALSE(text.empty());
  const ParseResult result = parse(text);
  EXPECT_FALSE(has_errors(result.diagnostics)) << codes_of(result.diagnostics);
  ASSERT_EQ(result.document.setplays.size(), 1u);
  const Setplay& sp = result.document.setplays[0];
  EXPECT_EQ(sp.name, "simpleCorner");
  EXPECT_FALSE(sp.id.has_value());
  ASSERT_EQ(sp.players.size(), 3u);
  EXPECT_EQ(sp.players[0].role, "cornerP");
  EXPECT_EQ(sp.players[2].role, "shooter");
  ASSERT_EQ(sp.steps.size(), 3u);

  const Step& s0 = sp.steps[0];
  EXPECT_EQ(s0.id, 0u);
  EXPECT_EQ(s0.wait_time, 15u);
  EXPECT_EQ(s0.abort_time, 70u);
  ASSERT_EQ(s0.participants.size(), 3u);
  EXPECT_EQ(s0.participants[1].player.role, "receiver");
  ASSERT_TRUE(s0.participants[1].at.has_value());
  const auto& at = std::get<Point>(s0.participants[1].at->value);
  EXPECT_EQ(std::get<PointXY>(at.value).x.value, 40);
  EXPECT_EQ(std::get<PointXY>(at.value).y.value, 25);
  ASSERT_TRUE(s0.condition.has_value());
  EXPECT_EQ(s0.condition->kind, ConditionKind::playm);
  EXPECT_EQ(s0.condition->play_mode, "ck_our");
  ASSERT_TRUE(s0.lead_player.has_value());
  EXPECT_EQ(s0.lead_player->role, "cornerP");
  ASSERT_EQ(s0.transitions.size(), 1u);
  const Transition& t0 = s0.transitions[0];
  EXPECT_EQ(t0.kind, TransitionKind::next_step);
  EXPECT_EQ(t0.next_step, 1u);
  EXPECT_EQ(t0.condition->kind, ConditionKind::canPassPl);
  EXPECT_EQ(t0.condition->players[0].role, "cornerP");
  EXPECT_EQ(t0.condition->to_players[0].role, "receiver");
  ASSERT_EQ(t0.directives.size(), 2u);
  EXPECT_FALSE(t0.directives[0].forbid);
  EXPECT_EQ(t0.directives[0].actions[0].kind, ActionKind::bto);
  EXPECT_EQ(t0.directives[0].actions[0].players[0].role, "receiver");
  EXPECT_EQ(t0.directives[1].actions[0].kind, ActionKind::intercept);

  // `(do :players shooter:actions (intercept))`: the role ends where the keyword starts.
  const Directive& glued = sp.steps[1].transitions[0].directives[1];
  EXPECT_EQ(glued.players[0].role, "shooter");
  EXPECT_EQ(glued.actions[0].kind, ActionKind::intercept);

  const Step& s2 = sp.steps[2];
  EXPECT_EQ(s2.wait_time, 0u);  // not written
  EXPECT_EQ(s2.condition->kind, ConditionKind::and_);
  EXPECT_EQ(s2.condition->operands.size(), 2u);
  ASSERT_EQ(s2.transitions.size(), 1u);
  EXPECT_EQ(s2.transitions[0].kind, TransitionKind::finish);
  EXPECT_EQ(s2.transitions[0].condition->kind, ConditionKind::canShoot);
  ASSERT_EQ(s2.transitions[0].directives.size(), 1u);  // `:directives (do ...)` without list
  EXPECT_EQ(s2.transitions[0].directives[0].actions[0].kind, ActionKind::shoot);

  ASSERT_EQ(result.diagnostics.size(), 1u) << codes_of(result.diagnostics);
  EXPECT_EQ(result.diagnostics[0].code, "W105");
}

TEST(ParserDialects, ThesisBnfSpellingsGiveTheLibraryModel) {
  const std::string bnf = R"((setplay :name p
  :parameters (list (parameter :name Spot :type point) (parameter :name N :type integer))
  :players (list (playerRole :name kicker) (player :team our :number 9))
  :abortCond (false)
  :steps (list
    (step :order 0 :waitTime 2 :abortTime 30 :participants (list (at kicker Spot))
      :condition (true)
      :transitions (list (nextStep :nextStepNumber 1 :condition (true)
        :directives (list (do :players (list kicker) :actions (list (hold)))))))
    (step :order 1 :waitTime 0 :abortTime 0 :participants (list kicker) :condition (true)
      :transitions (finish :condition (true) :directives (list (do :players kicker :actions (shoot))))))))";
  const std::string library = R"((setplay :name p
  :parameters (list (ptVar :name Spot) (integer :name N))
  :players (list (playerRole :roleName kicker) (player :team our :number 9))
  :abortCond (false)
  :steps (seq
    (step :id 0 :waitTime 2 :abortTime 30 :participants (list (at kicker Spot))
      :condition (true)
      :transitions (list (nextStep :id 1 :condition (true)
        :directives (list (do :players kicker :actions (hold))))))
    (step :id 1 :participants kicker :condition (true)
      :transitions (list (finish :condition (true) :directives (list (do :players kicker :actions (shoot)))))))))";
  const ParseResult a = parse_clean(bnf);
  const ParseResult b = parse_clean(library);
  EXPECT_EQ(a.document, b.document);
  ASSERT_EQ(a.document.setplays.size(), 1u);
  const Setplay& sp = a.document.setplays[0];
  ASSERT_EQ(sp.parameters.size(), 2u);
  EXPECT_EQ(sp.parameters[0].name, "Spot");
  EXPECT_EQ(sp.parameters[0].type, ParamType::point);
  EXPECT_EQ(sp.parameters[1].type, ParamType::integer);
  EXPECT_EQ(sp.players[1].team, Team::our);
  EXPECT_EQ(sp.players[1].number, 9u);
  EXPECT_EQ(sp.steps[1].id, 1u);
  EXPECT_EQ(std::get<RegionParam>(sp.steps[0].participants[0].at->value).name, "Spot");
}

TEST(ParserDialects, SplannerHeaderWithInvertableVersionAndComment) {
  const std::string text = read_fixture("splanner_1_0_kickin.setplay");
  ASSERT_FALSE(text.empty());
  const ParseResult result = parse(text);
  EXPECT_FALSE(has_errors(result.diagnostics)) << codes_of(result.diagnostics);
  ASSERT_EQ(result.document.setplays.size(), 2u);
  const Setplay& sp = result.document.setplays[0];
  EXPECT_EQ(sp.name, "kickInLeft");
  EXPECT_EQ(sp.id, 7u);
  EXPECT_TRUE(sp.invertible);
  EXPECT_EQ(sp.version, "splanner_1.0");
  EXPECT_EQ(sp.comment, "kick in near the halfway line, pass back then forward");
  bool warned = false;
  for (const Diagnostic& d : result.diagnostics) warned |= d.code == "W104";
  EXPECT_TRUE(warned);
  EXPECT_FALSE(result.document.setplays[1].invertible);
}

TEST(ParserDialects, CommentTextIsTrimmedAndItsWhitespaceCollapsed) {
  const ParseResult result = parse_clean(
      "(setplay :name t :comment (\n  two  lines,\n\tone text ; not a comment\n) :players a :steps (step :id 0))");
  EXPECT_EQ(result.document.setplays[0].comment, "two lines, one text ; not a comment");
  EXPECT_EQ(parse(print(result.document)).document, result.document);
}

TEST(ParserDialects, HeaderFieldsInAnyOrderAndSeveralSetplays) {
  const ParseResult result = parse_clean(
      "(setplay :steps (seq (step :id 0)) :players (list a) :id 3 :invertible true :name late)\n"
      "(setplay :name second :id 4 :players a :steps (step :id 5))");
  ASSERT_EQ(result.document.setplays.size(), 2u);
  const Setplay& first = result.document.setplays[0];
  EXPECT_EQ(first.name, "late");
  EXPECT_EQ(first.id, 3u);
  EXPECT_TRUE(first.invertible);
  EXPECT_EQ(first.steps.size(), 1u);
  EXPECT_EQ(result.document.setplays[1].players[0].role, "a");
  EXPECT_EQ(result.document.setplays[1].steps[0].id, 5u);  // one step without (seq ...)
}

TEST(ParserDialects, WhitespaceIsOptionalBetweenTokens) {
  const ParseResult result = parse_clean(setplay_with("(pos :region(pt:x 1:y 2))"));
  const Action& a = only_action(result);
  const Point& p = std::get<Point>(a.region.value()->value);
  EXPECT_EQ(std::get<PointXY>(p.value).x.value, 1);
  EXPECT_EQ(std::get<PointXY>(p.value).y.value, 2);
}

TEST(ParserDialects, IdentifiersKeepCaseDashesAndDigits) {
  const ParseResult result = parse_clean(
      "(setplay :name Corner-2b :players (list left-back Player1 Player10 player1) :steps (seq (step :id 0)))");
  const Setplay& sp = result.document.setplays[0];
  EXPECT_EQ(sp.name, "Corner-2b");
  ASSERT_EQ(sp.players.size(), 4u);
  EXPECT_EQ(sp.players[0].role, "left-back");
  EXPECT_EQ(sp.players[1].role, "Player1");
  EXPECT_EQ(sp.players[2].role, "Player10");
  EXPECT_EQ(sp.players[3].role, "player1");
}

// --------------------------------------------------------------------- actions
struct ActionRow {
  const char* name;
  const char* text;
  std::function<void(const Action&)> check;
};
void PrintTo(const ActionRow& row, std::ostream* os) { *os << row.name; }

class ParserActions : public testing::TestWithParam<ActionRow> {};

TEST_P(ParserActions, ReadIntoTheModel) {
  const ParseResult result = parse_clean(setplay_with(GetParam().text));
  GetParam().check(only_action(result));
}

const Region& region_of(const Action& a) { return **a.region; }

INSTANTIATE_TEST_SUITE_P(
    Rows, ParserActions,
    testing::Values(
        ActionRow{"pos", "(pos :region (regNamed :name field))",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::pos);
                    EXPECT_EQ(a.name, "pos");
                    EXPECT_EQ(std::get<RegionNamed>(region_of(a).value).name, "field");
                  }},
        ActionRow{"bto_region_type", "(bto :region (pt :x 3 :y 4) :type fast)",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::bto);
                    EXPECT_EQ(a.type, "fast");
                    EXPECT_TRUE(a.players.empty());
                  }},
        ActionRow{"bto_players", "(bto :players (list b c))",
                  [](const Action& a) {
                    ASSERT_EQ(a.players.size(), 2u);
                    EXPECT_EQ(a.players[1].role, "c");
                    EXPECT_FALSE(a.type.has_value());
                  }},
        ActionRow{"mark_explicit_player", "(mark :players (player :team opp :number 0))",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::mark);
                    EXPECT_EQ(a.players[0].team, Team::opp);
                    EXPECT_EQ(a.players[0].number, 0u);
                    EXPECT_FALSE(a.players[0].is_role());
                  }},
        ActionRow{"markl_region", "(markl :region (regNamed :name our_back))",
                  [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::markl); }},
        ActionRow{"markl_players", "(markl :players b)",
                  [](const Action& a) { EXPECT_EQ(a.players[0].role, "b"); }},
        ActionRow{"markGoal", "(markGoal)", [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::markGoal); }},
        ActionRow{"oline", "(oline :region (regNamed :name our_back))",
                  [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::oline); }},
        ActionRow{"clear", "(clear :region (regNamed :name their_back))",
                  [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::clear); }},
        ActionRow{"hold", "(hold)", [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::hold); }},
        ActionRow{"dribble", "(dribble :region (pt :x 40 :y 0))",
                  [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::dribble); }},
        ActionRow{"shoot", "(shoot)", [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::shoot); }},
        ActionRow{"tackle", "(tackle :players (player :team opp :number 10))",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::tackle);
                    EXPECT_EQ(a.players[0].number, 10u);
                  }},
        ActionRow{"intercept", "(intercept)", [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::intercept); }},
        ActionRow{"receiveBall", "(receiveBall)",
                  [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::receiveBall); }},
        ActionRow{"stop", "(stop)", [](const Action& a) { EXPECT_EQ(a.kind, ActionKind::stop); }},
        ActionRow{"attentionTo_ball", "(attentionTo :object (ball))",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::attentionTo);
                    ASSERT_EQ(a.objects.size(), 1u);
                    EXPECT_EQ(a.objects[0].kind, AttentionObject::Kind::ball);
                  }},
        ActionRow{"attentionTo_list", "(attentionTo :object (list (oppGoal) (ownGoal) b (player :team opp :number 1)))",
                  [](const Action& a) {
                    ASSERT_EQ(a.objects.size(), 4u);
                    EXPECT_EQ(a.objects[0].kind, AttentionObject::Kind::opp_goal);
                    EXPECT_EQ(a.objects[1].kind, AttentionObject::Kind::own_goal);
                    EXPECT_EQ(a.objects[2].kind, AttentionObject::Kind::player);
                    EXPECT_EQ(a.objects[2].player.role, "b");
                    EXPECT_EQ(a.objects[3].player.number, 1u);
                  }},
        ActionRow{"attentionTo_region", "(attentionTo :region (regNamed :name field))",
                  [](const Action& a) {
                    EXPECT_TRUE(a.objects.empty());
                    EXPECT_TRUE(a.region.has_value());
                  }},
        ActionRow{"htype", "(htype 3)",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::htype);
                    EXPECT_EQ(a.value->value, 3);
                  }},
        ActionRow{"seq", "(seq (pos :region (pt :x 1 :y 1)) (seq (hold) (shoot)))",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::seq);
                    ASSERT_EQ(a.actions.size(), 2u);
                    EXPECT_EQ(a.actions[1].kind, ActionKind::seq);
                    EXPECT_EQ(a.actions[1].actions[1].kind, ActionKind::shoot);
                  }},
        ActionRow{"moveToOffSideLine_glued_sign", "(moveToOffSideLine :y-29.5)",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::moveToOffSideLine);
                    EXPECT_EQ(a.value->value, -29.5);
                  }},
        ActionRow{"moveToOffSideLine_param", "(moveToOffSideLine :y Depth)",
                  [](const Action& a) { EXPECT_EQ(a.value->param, "Depth"); }},
        ActionRow{"extension_bare", "(celebrate)",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::extension);
                    EXPECT_EQ(a.name, "celebrate");
                  }},
        ActionRow{"extension_region_type", "(chipKick :region (pt :x 40 :y 5) :type high)",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::extension);
                    EXPECT_EQ(a.name, "chipKick");
                    EXPECT_EQ(a.type, "high");
                    EXPECT_TRUE(a.region.has_value());
                  }},
        ActionRow{"extension_players", "(screen :players (list b c))",
                  [](const Action& a) {
                    EXPECT_EQ(a.kind, ActionKind::extension);
                    EXPECT_EQ(a.players.size(), 2u);
                  }}));

TEST(ParserActionsExtension, WarnsW101AndRoundTrips) {
  const std::string text = setplay_with("(chipKick :players b :type high)");
  const ParseResult result = parse(text);
  ASSERT_EQ(result.diagnostics.size(), 1u) << codes_of(result.diagnostics);
  EXPECT_EQ(result.diagnostics[0].code, "W101");
  EXPECT_EQ(result.diagnostics[0].severity, Severity::warning);
  const ParseResult again = parse(print(result.document));
  EXPECT_EQ(again.document, result.document);
}

// ------------------------------------------------------------------- conditions
struct ConditionRow {
  const char* name;
  const char* text;
  std::function<void(const Condition&)> check;
};
void PrintTo(const ConditionRow& row, std::ostream* os) { *os << row.name; }

class ParserConditions : public testing::TestWithParam<ConditionRow> {};

TEST_P(ParserConditions, ReadIntoTheModel) {
  const ParseResult result = parse_clean(setplay_with("(hold)", GetParam().text));
  GetParam().check(only_condition(result));
}

INSTANTIATE_TEST_SUITE_P(
    Rows, ParserConditions,
    testing::Values(
        ConditionRow{"true", "(true)", [](const Condition& c) { EXPECT_EQ(c.kind, ConditionKind::true_); }},
        ConditionRow{"false", "(false)", [](const Condition& c) { EXPECT_EQ(c.kind, ConditionKind::false_); }},
        ConditionRow{"ppos_full", "(ppos :players (list a b) :min 1 :max 2 :region (regNamed :name field))",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::ppos);
                       EXPECT_EQ(c.players.size(), 2u);
                       EXPECT_EQ(c.min, 1u);
                       EXPECT_EQ(c.max, 2u);
                       EXPECT_TRUE(c.region.has_value());
                     }},
        ConditionRow{"ppos_without_bounds", "(ppos :region (regNamed :name field) :players a)",
                     [](const Condition& c) {
                       EXPECT_FALSE(c.min.has_value());
                       EXPECT_FALSE(c.max.has_value());
                     }},
        ConditionRow{"bpos", "(bpos :region (rec :points (list (pt :x 0 :y 0) (pt :x 10 :y 10))))",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::bpos);
                       EXPECT_EQ(std::get<Rectangle>((*c.region)->value).points.size(), 2u);
                     }},
        ConditionRow{"bowner_wildcard", "(bowner :players (player :team opp :number 0))",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::bowner);
                       EXPECT_EQ(c.players[0].team, Team::opp);
                     }},
        ConditionRow{"playm", "(playm ko_our)",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::playm);
                       EXPECT_EQ(c.play_mode, "ko_our");
                     }},
        ConditionRow{"canShoot", "(canShoot :players b)",
                     [](const Condition& c) { EXPECT_EQ(c.kind, ConditionKind::canShoot); }},
        ConditionRow{"canPassPl", "(canPassPl :from a :to (list b c))",
                     [](const Condition& c) {
                       EXPECT_EQ(c.players[0].role, "a");
                       EXPECT_EQ(c.to_players.size(), 2u);
                     }},
        ConditionRow{"canPassReg", "(canPassReg :from a :to (regNamed :name their_penalty_box))",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::canPassReg);
                       EXPECT_EQ(std::get<RegionNamed>((*c.region)->value).name, "their_penalty_box");
                       EXPECT_TRUE(c.to_players.empty());
                     }},
        ConditionRow{"and_positional", "(and (true) (false) (playm play_on))",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::and_);
                       EXPECT_EQ(c.operands.size(), 3u);
                     }},
        ConditionRow{"or_in_list", "(or (list (true) (not (false))))",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::or_);
                       ASSERT_EQ(c.operands.size(), 2u);
                       EXPECT_EQ(c.operands[1].kind, ConditionKind::not_);
                       EXPECT_EQ(c.operands[1].operands[0].kind, ConditionKind::false_);
                     }},
        ConditionRow{"or_single_operand", "(or (true))",
                     [](const Condition& c) { EXPECT_EQ(c.operands.size(), 1u); }},
        ConditionRow{"time_greater", "(time > 100)",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::compare);
                       EXPECT_EQ(c.subject, "time");
                       EXPECT_EQ(c.op, CompareOp::gt);
                       EXPECT_EQ(c.operand, 100);
                     }},
        ConditionRow{"our_goals_equal", "(our_goals == 1)",
                     [](const Condition& c) {
                       EXPECT_EQ(c.subject, "our_goals");
                       EXPECT_EQ(c.op, CompareOp::eq);
                     }},
        ConditionRow{"goal_diff_negative_glued", "(goal_diff>=-1)",
                     [](const Condition& c) {
                       EXPECT_EQ(c.subject, "goal_diff");
                       EXPECT_EQ(c.op, CompareOp::ge);
                       EXPECT_EQ(c.operand, -1);
                     }},
        ConditionRow{"opp_goals_not_equal", "(opp_goals != 0)",
                     [](const Condition& c) { EXPECT_EQ(c.op, CompareOp::ne); }},
        ConditionRow{"bnf_mirrored_comparison", "(< 2 our_goals)",  // 2 < our_goals
                     [](const Condition& c) {
                       EXPECT_EQ(c.subject, "our_goals");
                       EXPECT_EQ(c.op, CompareOp::gt);
                       EXPECT_EQ(c.operand, 2);
                     }},
        ConditionRow{"bnf_mirrored_le", "(<= 30 time)",
                     [](const Condition& c) { EXPECT_EQ(c.op, CompareOp::ge); }},
        ConditionRow{"nearOffsideLine", "(nearOffsideLine :players b)",
                     [](const Condition& c) { EXPECT_EQ(c.kind, ConditionKind::nearOffsideLine); }},
        ConditionRow{"extension_bare", "(ballIsWet)",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::extension);
                       EXPECT_EQ(c.name, "ballIsWet");
                     }},
        ConditionRow{"extension_region_type", "(crowded :region (regNamed :name field) :type opp)",
                     [](const Condition& c) {
                       EXPECT_EQ(c.kind, ConditionKind::extension);
                       EXPECT_EQ(c.type, "opp");
                     }}));

// ---------------------------------------------------------------- points, regions
struct RegionRow {
  const char* name;
  const char* text;
  std::function<void(const Region&)> check;
};
void PrintTo(const RegionRow& row, std::ostream* os) { *os << row.name; }

class ParserRegions : public testing::TestWithParam<RegionRow> {};

TEST_P(ParserRegions, ReadIntoTheModel) {
  const ParseResult result =
      parse_clean(setplay_with(std::string("(pos :region ") + GetParam().text + ")"));
  const Action& a = only_action(result);
  ASSERT_TRUE(a.region.has_value());
  GetParam().check(**a.region);
}

const Point& point_of(const Region& r) { return std::get<Point>(r.value); }

INSTANTIATE_TEST_SUITE_P(
    Rows, ParserRegions,
    testing::Values(
        RegionRow{"pt_xy", "(pt :x -52.5 :y 34)",
                  [](const Region& r) {
                    const auto& xy = std::get<PointXY>(point_of(r).value);
                    EXPECT_EQ(xy.x.value, -52.5);
                    EXPECT_EQ(xy.y.value, 34);
                  }},
        RegionRow{"pt_xy_params", "(pt :y Y :x X)",
                  [](const Region& r) {
                    const auto& xy = std::get<PointXY>(point_of(r).value);
                    EXPECT_EQ(xy.x.param, "X");
                    EXPECT_EQ(xy.y.param, "Y");
                  }},
        RegionRow{"pt_ball", "(pt ball)",
                  [](const Region& r) { EXPECT_TRUE(std::holds_alternative<PointBall>(point_of(r).value)); }},
        RegionRow{"pt_player", "(pt :player b)",
                  [](const Region& r) {
                    EXPECT_EQ(std::get<PointOfPlayer>(point_of(r).value).player.role, "b");
                  }},
        RegionRow{"ptRel", "(ptRel :x 1.5 :y -2 :pt (pt ball))",
                  [](const Region& r) {
                    const auto& rel = std::get<PointRelative>(point_of(r).value);
                    EXPECT_EQ(rel.x.value, 1.5);
                    EXPECT_EQ(rel.y.value, -2);
                    EXPECT_TRUE(std::holds_alternative<PointBall>(rel.origin->value));
                  }},
        RegionRow{"ptVar", "(ptVar :name Spot)",
                  [](const Region& r) {
                    const auto& var = std::get<PointVariable>(point_of(r).value);
                    EXPECT_EQ(var.name, "Spot");
                    EXPECT_FALSE(var.value.has_value());
                  }},
        RegionRow{"ptVar_value", "(ptVar :name Spot :value (pt :x 1 :y 2))",
                  [](const Region& r) {
                    const auto& var = std::get<PointVariable>(point_of(r).value);
                    ASSERT_TRUE(var.value.has_value());
                    EXPECT_EQ(std::get<PointXY>((*var.value)->value).y.value, 2);
                  }},
        RegionRow{"arithmetic", "(+ (pt ball) (* (pt :x 2 :y 2) (- Spot (/ (pt :x 1 :y 1) Other))))",
                  [](const Region& r) {
                    const auto& sum = std::get<PointArithmetic>(point_of(r).value);
                    EXPECT_EQ(sum.op, '+');
                    const auto& product = std::get<PointArithmetic>(sum.rhs->value);
                    EXPECT_EQ(product.op, '*');
                    const auto& difference = std::get<PointArithmetic>(product.rhs->value);
                    EXPECT_EQ(difference.op, '-');
                    EXPECT_EQ(std::get<PointParam>(difference.lhs->value).name, "Spot");
                    EXPECT_EQ(std::get<PointArithmetic>(difference.rhs->value).op, '/');
                  }},
        RegionRow{"regNamed", "(regNamed :name our_penalty_box)",
                  [](const Region& r) { EXPECT_EQ(std::get<RegionNamed>(r.value).name, "our_penalty_box"); }},
        RegionRow{"regVar", "(regVar :name Zone)",
                  [](const Region& r) { EXPECT_EQ(std::get<RegionVariable>(r.value).name, "Zone"); }},
        RegionRow{"regVar_value", "(regVar :name Zone :value (regNamed :name field))",
                  [](const Region& r) {
                    const auto& var = std::get<RegionVariable>(r.value);
                    ASSERT_TRUE(var.value.has_value());
                    EXPECT_EQ(std::get<RegionNamed>((*var.value)->value).name, "field");
                  }},
        RegionRow{"param", "Zone",
                  [](const Region& r) { EXPECT_EQ(std::get<RegionParam>(r.value).name, "Zone"); }},
        RegionRow{"arc", "(arc :center (pt :x 52.5 :y 0) :radius_small 1 :radius_large 20 :angle_begin 90 :angle_span 180)",
                  [](const Region& r) {
                    const Arc& arc = std::get<Arc>(r.value);
                    EXPECT_EQ(std::get<PointXY>(arc.center.value).x.value, 52.5);
                    EXPECT_EQ(arc.radius_small.value, 1);
                    EXPECT_EQ(arc.radius_large.value, 20);
                    EXPECT_EQ(arc.angle_begin.value, 90);
                    EXPECT_EQ(arc.angle_span.value, 180);
                  }},
        RegionRow{"triang", "(triang :points (list (pt :x 0 :y 0) (pt :x 1 :y 0) (pt :x 0 :y 1) ))",
                  [](const Region& r) { EXPECT_EQ(std::get<Triangle>(r.value).points.size(), 3u); }},
        RegionRow{"rec", "(rec :points (list (pt :x 0 :y 0) (pt ball)))",
                  [](const Region& r) { EXPECT_EQ(std::get<Rectangle>(r.value).points.size(), 2u); }}));

// ------------------------------------------------------------------ numbers, lists
struct NumberRow {
  const char* text;
  double value;
};
class ParserNumbers : public testing::TestWithParam<NumberRow> {};

TEST_P(ParserNumbers, ReadAsExactDoubles) {
  const ParseResult result = parse_clean(
      setplay_with(std::string("(pos :region (pt :x ") + GetParam().text + " :y 0))"));
  const Point& p = std::get<Point>((*only_action(result).region)->value);
  EXPECT_EQ(std::get<PointXY>(p.value).x.value, GetParam().value) << GetParam().text;
}

INSTANTIATE_TEST_SUITE_P(Rows, ParserNumbers,
                         testing::Values(NumberRow{"52", 52}, NumberRow{"-29.5", -29.5},
                                         NumberRow{"+3", 3}, NumberRow{"0.1", 0.1},
                                         NumberRow{".5", 0.5}, NumberRow{"5.", 5},
                                         NumberRow{"1e2", 100},
                                         NumberRow{"0.30000000000000004", 0.30000000000000004},
                                         NumberRow{"-0.000001", -0.000001}));

TEST(ParserLists, SingleElementsStandForListsEverywhere) {
  const ParseResult result = parse_clean(
      "(setplay :name t :players a :steps (seq (step :id 0 :participants (at a (pt ball))"
      " :condition (and (true)) :leadPlayer a"
      " :transitions (nextStep :id 1 :directives (list (do :players a :actions (hold)))))))");
  const Step& s = result.document.setplays[0].steps[0];
  EXPECT_EQ(result.document.setplays[0].players.size(), 1u);
  EXPECT_EQ(s.participants.size(), 1u);
  EXPECT_EQ(s.transitions.size(), 1u);
  EXPECT_EQ(s.transitions[0].directives[0].players.size(), 1u);
  EXPECT_EQ(s.transitions[0].directives[0].actions.size(), 1u);
}

TEST(ParserLists, EmptyListsAreAccepted) {
  const ParseResult result = parse_clean(
      "(setplay :name t :parameters (list) :players (list a) :steps (seq (step :id 0 :participants (list) "
      ":transitions (list (finish :directives (list))))))");
  EXPECT_TRUE(result.document.setplays[0].parameters.empty());
  EXPECT_TRUE(result.document.setplays[0].steps[0].transitions[0].directives.empty());
}

TEST(ParserParameters, EveryParameterSpelling) {
  const ParseResult result = parse_clean(
      "(setplay :name t :parameters (list (integer :name A) (decimal :name B) (regVar :name C)"
      " (ptVar :name D) (parameter :name E :type decimal) (parameter :type region :name F))"
      " :players a :steps (step :id 0))");
  const auto& params = result.document.setplays[0].parameters;
  ASSERT_EQ(params.size(), 6u);
  const ParamType expected[] = {ParamType::integer, ParamType::decimal, ParamType::region,
                                ParamType::point,   ParamType::decimal, ParamType::region};
  const char* names[] = {"A", "B", "C", "D", "E", "F"};
  for (std::size_t i = 0; i < params.size(); ++i) {
    EXPECT_EQ(params[i].type, expected[i]) << i;
    EXPECT_EQ(params[i].name, names[i]);
  }
}

TEST(ParserSteps, ParticipantsTimesLeadAndTransitionKinds) {
  const ParseResult result = parse_clean(
      "(setplay :name t :players (list a b) :steps (seq (step :abortTime 40 :leadPlayer b :id 2 :waitTime 7"
      " :participants (list a (at b (regNamed :name field)) (playerRole :roleName a))"
      " :transitions (list (abort :condition (false)) (finish) (nextStep :id 0 :condition (true))))))");
  const Step& s = result.document.setplays[0].steps[0];
  EXPECT_EQ(s.id, 2u);
  EXPECT_EQ(s.wait_time, 7u);
  EXPECT_EQ(s.abort_time, 40u);
  EXPECT_EQ(s.lead_player->role, "b");
  ASSERT_EQ(s.participants.size(), 3u);
  EXPECT_FALSE(s.participants[0].at.has_value());
  EXPECT_TRUE(s.participants[1].at.has_value());
  EXPECT_EQ(s.participants[2].player.role, "a");
  ASSERT_EQ(s.transitions.size(), 3u);
  EXPECT_EQ(s.transitions[0].kind, TransitionKind::abort);
  EXPECT_EQ(s.transitions[1].kind, TransitionKind::finish);
  EXPECT_FALSE(s.transitions[1].condition.has_value());
  EXPECT_EQ(s.transitions[2].kind, TransitionKind::next_step);
  EXPECT_EQ(s.transitions[2].next_step, 0u);
}

TEST(ParserDirectives, DoAndDont) {
  const ParseResult result = parse_clean(
      "(setplay :name t :players (list a b) :steps (step :id 0 :transitions (finish :directives (list"
      " (do :players a :actions (list (hold) (shoot))) (dont :actions (mark :players b) :players (list a b))))))");
  const auto& ds = result.document.setplays[0].steps[0].transitions[0].directives;
  ASSERT_EQ(ds.size(), 2u);
  EXPECT_FALSE(ds[0].forbid);
  EXPECT_EQ(ds[0].actions.size(), 2u);
  EXPECT_TRUE(ds[1].forbid);
  EXPECT_EQ(ds[1].players.size(), 2u);
  EXPECT_EQ(ds[1].actions[0].kind, ActionKind::mark);
}

// ------------------------------------------------------------------------ comments
TEST(ParserComments, AttachToTheNextSetplayStepOrTransition) {
  const std::string text =
      "; before the setplay\n"
      "(setplay :name t ; in the header, before step 0\n"
      "  :players a\n"
      "  :steps (seq\n"
      "    (step :id 0 :transitions (list\n"
      "      ; before the transition\r\n"
      "      (finish)))\n"
      "    ; before step 1\n"
      "    (step :id 1)\n"
      "    ; after the last step\n"
      "  ))\n"
      "; between setplays\n"
      "(setplay :name u :players a :steps (step :id 0))\n"
      ";at the end";
  const ParseResult result = parse_clean(text);
  ASSERT_EQ(result.document.setplays.size(), 2u);
  const Setplay& t = result.document.setplays[0];
  ASSERT_EQ(t.comments.size(), 1u);
  EXPECT_EQ(t.comments[0].text, " before the setplay");
  ASSERT_EQ(t.steps[0].comments.size(), 1u);
  EXPECT_EQ(t.steps[0].comments[0].text, " in the header, before step 0");
  ASSERT_EQ(t.steps[0].transitions[0].comments.size(), 1u);
  EXPECT_EQ(t.steps[0].transitions[0].comments[0].text, " before the transition");  // no \r
  ASSERT_EQ(t.steps[1].comments.size(), 1u);
  EXPECT_EQ(t.steps[1].comments[0].text, " before step 1");
  ASSERT_EQ(t.trailing_comments.size(), 1u);
  EXPECT_EQ(t.trailing_comments[0].text, " after the last step");
  ASSERT_EQ(result.document.setplays[1].comments.size(), 1u);
  EXPECT_EQ(result.document.setplays[1].comments[0].text, " between setplays");
  ASSERT_EQ(result.document.trailing_comments.size(), 1u);
  EXPECT_EQ(result.document.trailing_comments[0].text, "at the end");
  const Comment& first = t.comments[0];
  EXPECT_EQ(text.substr(first.span.begin, first.span.end - first.span.begin), "; before the setplay");
}

TEST(ParserComments, UnicodeTextIsKept) {
  const ParseResult result = parse_clean("; canto — pénalty ⚽\n(setplay :name t :players a :steps (step :id 0))");
  EXPECT_EQ(result.document.setplays[0].comments[0].text, " canto — pénalty ⚽");
}

// ----------------------------------------------------------------------- round trip
TEST(ParserRoundTrip, PrintedFixturesParseBackToTheSameModel) {
  for (const char* name : {"thesis_corner.setplay", "library_freekick.setplay",
                           "splanner_1_0_kickin.setplay"}) {
    const ParseResult first = parse(read_fixture(name));
    ASSERT_FALSE(has_errors(first.diagnostics)) << name << codes_of(first.diagnostics);
    const std::string printed = print(first.document);
    const ParseResult second = parse(printed);
    EXPECT_TRUE(second.diagnostics.empty()) << name << codes_of(second.diagnostics);
    EXPECT_EQ(second.document, first.document) << name << "\n" << printed;
  }
}

}  // namespace
}  // namespace setplay
