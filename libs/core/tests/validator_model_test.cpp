// validate() over documents built in C++: one row per diagnostic code, each a small
// change to the thesis corner setplay (Fig. 4.7), which itself must come out clean.
#include <gtest/gtest.h>

#include <algorithm>
#include <cctype>
#include <functional>
#include <string>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

// ------------------------------------------------------------------- model builders
PlayerRef role(std::string name, std::uint32_t at = 0) {
  PlayerRef p;
  p.role = std::move(name);
  p.span = {at, at + 1};
  return p;
}
PlayerRef player(Team team, std::uint32_t number, std::uint32_t at = 0) {
  PlayerRef p;
  p.team = team;
  p.number = number;
  p.span = {at, at + 1};
  return p;
}
Number num(double v) { return Number{v, {}}; }
Number num_param(std::string name) { return Number{0, std::move(name)}; }

Point pt(double x, double y, std::uint32_t at = 0) {
  return Point{PointXY{num(x), num(y)}, {at, at + 1}};
}
Region region_of(Point p) {
  const Span s = p.span;
  return Region{std::move(p), s};
}
Region named(std::string name, std::uint32_t at = 0) {
  return Region{RegionNamed{std::move(name)}, {at, at + 1}};
}

Condition cond(ConditionKind kind, std::uint32_t at = 0) {
  Condition c;
  c.kind = kind;
  c.span = {at, at + 1};
  return c;
}
Condition playm(std::string mode, std::uint32_t at = 0) {
  Condition c = cond(ConditionKind::playm, at);
  c.play_mode = std::move(mode);
  return c;
}
Condition players_cond(ConditionKind kind, std::vector<PlayerRef> players) {
  Condition c = cond(kind);
  c.players = std::move(players);
  return c;
}
Condition and_of(std::vector<Condition> operands) {
  Condition c = cond(ConditionKind::and_);
  c.operands = std::move(operands);
  return c;
}

Action act(ActionKind kind, std::uint32_t at = 0) {
  Action a;
  a.kind = kind;
  a.name = std::string(action_shape(kind).name);
  a.span = {at, at + 1};
  return a;
}
Action pass_to(std::string receiver) {
  Action a = act(ActionKind::bto);
  a.players.push_back(role(std::move(receiver)));
  return a;
}
Directive do_(std::vector<PlayerRef> players, std::vector<Action> actions) {
  Directive d;
  d.players = std::move(players);
  d.actions = std::move(actions);
  return d;
}
Participant at(std::string name, Point p) {
  Participant participant;
  participant.player = role(std::move(name));
  participant.at = region_of(std::move(p));
  return participant;
}

Step corner_step(std::uint32_t id, std::string lead) {
  Step s;
  s.id = id;
  s.wait_time = id == 2 ? 0 : 15;
  s.abort_time = 70;
  s.participants = {at("cornerP", pt(52, 34)), at("receiver", pt(40, 25)),
                    at("shooter", pt(36, 2))};
  s.lead_player = role(std::move(lead));
  s.span = {1000 + id * 100, 1000 + id * 100 + 99};
  return s;
}

// The thesis corner (Fig. 4.7), with the library's :leadPlayer in every step.
Document thesis_corner() {
  Setplay sp;
  sp.name = "simpleCorner";
  sp.id = 0;
  sp.players = {role("cornerP"), role("receiver"), role("shooter")};
  sp.span = {0, 5000};

  Step s0 = corner_step(0, "cornerP");
  s0.condition = playm("ck_our");
  Transition t0;
  t0.next_step = 1;
  t0.condition = cond(ConditionKind::canPassPl);
  t0.condition->players = {role("cornerP")};
  t0.condition->to_players = {role("receiver")};
  t0.directives = {do_({role("cornerP")}, {pass_to("receiver")}),
                   do_({role("receiver")}, {act(ActionKind::intercept)})};
  s0.transitions = {t0};

  Step s1 = corner_step(1, "receiver");
  s1.wait_time = 5;
  s1.condition = and_of({players_cond(ConditionKind::bowner, {role("receiver")}), playm("play_on")});
  Transition t1;
  t1.next_step = 2;
  t1.condition = cond(ConditionKind::canPassPl);
  t1.condition->players = {role("receiver")};
  t1.condition->to_players = {role("shooter")};
  t1.directives = {do_({role("receiver")}, {pass_to("shooter")}),
                   do_({role("shooter")}, {act(ActionKind::intercept)})};
  s1.transitions = {t1};

  Step s2 = corner_step(2, "shooter");
  s2.condition = and_of({players_cond(ConditionKind::bowner, {role("shooter")}), playm("play_on")});
  Transition t2;
  t2.kind = TransitionKind::finish;
  t2.condition = players_cond(ConditionKind::canShoot, {role("shooter")});
  t2.directives = {do_({role("shooter")}, {act(ActionKind::shoot)})};
  s2.transitions = {t2};

  sp.steps = {s0, s1, s2};
  Document d;
  d.setplays.push_back(std::move(sp));
  return d;
}

Setplay& only(Document& d) { return d.setplays.front(); }
Step& step(Document& d, std::size_t i) { return only(d).steps.at(i); }
Transition& first_transition(Document& d, std::size_t i) { return step(d, i).transitions.front(); }
Action& first_action(Document& d, std::size_t i) {
  return first_transition(d, i).directives.front().actions.front();
}

std::string describe(const Diagnostics& diagnostics) {
  std::string out;
  for (const Diagnostic& d : diagnostics)
    out += d.code + " @" + std::to_string(d.span.begin) + " " + d.message + " | " + d.hint + "\n";
  return out;
}

// ---------------------------------------------------------------------- clean input
TEST(ValidateModel, ThesisCornerIsClean) {
  const Diagnostics diagnostics = validate(thesis_corner());
  EXPECT_TRUE(diagnostics.empty()) << describe(diagnostics);
}

TEST(ValidateModel, ThesisCornerIsCleanInMslCoordinatesToo) {
  Document d = thesis_corner();
  for (Step& s : only(d).steps)
    for (Participant& p : s.participants) p.at = region_of(pt(3, 2));
  EXPECT_TRUE(validate(d, {"msl"}).empty()) << describe(validate(d, {"msl"}));
}

TEST(ValidateModel, EmptyDocumentIsClean) { EXPECT_TRUE(validate(Document{}).empty()); }

// ------------------------------------------------------------------ one row per code
struct Row {
  const char* name;
  std::string_view code;
  Severity severity;
  std::uint32_t span_begin;  // where the diagnostic must point
  std::function<void(Document&)> change;
  const char* hint_contains = "";
  const char* profile = "rcss2d";
};

class ValidateRows : public ::testing::TestWithParam<Row> {};

TEST_P(ValidateRows, ReportsTheCodeAtTheNode) {
  const Row& row = GetParam();
  Document d = thesis_corner();
  row.change(d);
  const Diagnostics diagnostics = validate(d, {row.profile});
  const auto found = std::find_if(diagnostics.begin(), diagnostics.end(),
                                  [&](const Diagnostic& x) { return x.code == row.code; });
  ASSERT_NE(found, diagnostics.end()) << row.name << "\n" << describe(diagnostics);
  EXPECT_EQ(found->severity, row.severity) << row.name;
  EXPECT_EQ(found->span.begin, row.span_begin) << row.name << "\n" << describe(diagnostics);
  EXPECT_FALSE(found->message.empty());
  EXPECT_NE(found->hint.find(row.hint_contains), std::string::npos)
      << row.name << ": hint was `" << found->hint << "`";
  // Exactly one finding of that code: a row changes one thing.
  EXPECT_EQ(std::count_if(diagnostics.begin(), diagnostics.end(),
                          [&](const Diagnostic& x) { return x.code == row.code; }),
            1)
      << describe(diagnostics);
}

constexpr Severity E = Severity::error;
constexpr Severity W = Severity::warning;

const Row kRows[] = {
    {"undeclared participant role", "E201", E, 777,
     [](Document& d) { step(d, 0).participants[1].player = role("recever", 777); },
     "did you mean `receiver`?"},
    {"undeclared lead player", "E201", E, 778,
     [](Document& d) { step(d, 2).lead_player = role("shooterX", 778); },
     "did you mean"},
    {"undeclared directive player", "E201", E, 781,
     [](Document& d) { first_transition(d, 0).directives[0].players = {role("Cornerp", 781)}; },
     "did you mean `cornerP`?"},
    {"undeclared condition player", "E201", E, 782,
     [](Document& d) { first_transition(d, 1).condition->to_players = {role("goalie", 782)}; },
     "declare it"},
    {"undeclared point-of-player", "E201", E, 783,
     [](Document& d) {
       step(d, 0).participants[2].at =
           region_of(Point{PointOfPlayer{role("keeper", 783)}, {784, 785}});
     }},
    {"undeclared attentionTo player", "E201", E, 786,
     [](Document& d) {
       Action a = act(ActionKind::attentionTo, 787);
       AttentionObject o;
       o.kind = AttentionObject::Kind::player;
       o.player = role("striker", 786);
       a.objects.push_back(o);
       first_transition(d, 0).directives[1].actions = {a};
     }},
    {"duplicate role", "E202", E, 790,
     [](Document& d) { only(d).players.push_back(role("receiver", 790)); }},
    {"role prefix of another", "W203", W, 791,
     [](Document& d) {
       only(d).players.push_back(role("Player1", 791));
       only(d).players.push_back(role("Player10", 792));
     },
     "rename"},
    {"player number 12", "E204", E, 793,
     [](Document& d) { only(d).players.push_back(player(Team::opp, 12, 793)); }},
    {"player number 7 in msl", "W205", W, 794,
     [](Document& d) {
       for (Step& s : only(d).steps)
         for (Participant& p : s.participants) p.at = region_of(pt(3, 2));
       first_transition(d, 0).directives[0].players.push_back(player(Team::our, 7, 794));
     },
     "5 players", "msl"},
    {"opponent given a directive", "E206", E, 847,
     [](Document& d) { first_transition(d, 0).directives[1].players = {player(Team::opp, 4, 847)}; },
     "opponents appear only"},
    {"lead player not a participant", "E210", E, 795,
     [](Document& d) { step(d, 1).lead_player = role("shooter", 795); step(d, 1).participants.pop_back(); },
     "participants"},
    {"no lead player", "W211", W, 1100, [](Document& d) { step(d, 1).lead_player.reset(); }},
    {"no step 0", "E212", E, 0, [](Document& d) { step(d, 0).id = 7; first_transition(d, 0).next_step = 1; }},
    {"duplicate step id", "E213", E, 1200, [](Document& d) { step(d, 2).id = 1; }},
    {"next step missing", "E214", E, 796,
     [](Document& d) {
       first_transition(d, 1).next_step = 9;
       first_transition(d, 1).span = {796, 797};
     },
     "the steps are 0, 1, 2"},
    {"unreachable step", "W215", W, 1200,
     [](Document& d) {
       Transition finish;
       finish.kind = TransitionKind::finish;
       first_transition(d, 1) = finish;
     }},
    {"step without transitions", "W216", W, 1200,
     [](Document& d) { step(d, 2).transitions.clear(); }},
    {"no finish reachable", "W217", W, 0,
     [](Document& d) { first_transition(d, 2).kind = TransitionKind::abort; }},
    {"waitTime above abortTime", "E218", E, 1100,
     [](Document& d) { step(d, 1).wait_time = 80; }},
    {"participant twice", "E219", E, 841,
     [](Document& d) {
       step(d, 1).participants.push_back(at("receiver", pt(30, 20)));
       step(d, 1).participants.back().player.span = {841, 842};
     },
     "remove one"},
    {"undeclared parameter as region", "E220", E, 800,
     [](Document& d) { step(d, 0).participants[0].at = Region{RegionParam{"Corner"}, {800, 801}}; },
     "declare it"},
    {"undeclared parameter as number", "E220", E, 802,
     [](Document& d) {
       only(d).parameters.push_back({"Depth", ParamType::decimal, {803, 804}});
       step(d, 0).participants[0].at = region_of(Point{PointXY{num_param("Dept"), num(3)}, {802, 803}});
     },
     "did you mean `Depth`?"},
    {"role written where a region is expected", "E220", E, 845,
     [](Document& d) { step(d, 0).participants[0].at = Region{RegionParam{"shooter"}, {845, 846}}; },
     "(pt :player shooter)"},
    {"bare region name", "E220", E, 846,
     [](Document& d) { step(d, 0).participants[0].at = Region{RegionParam{"far_left"}, {846, 847}}; },
     "(regNamed :name far_left)"},
    {"duplicate parameter", "E221", E, 806,
     [](Document& d) {
       only(d).parameters.push_back({"Target", ParamType::region, {805, 806}});
       only(d).parameters.push_back({"Target", ParamType::point, {806, 807}});
     }},
    {"decimal parameter as a region", "E222", E, 808,
     [](Document& d) {
       only(d).parameters.push_back({"Depth", ParamType::decimal, {807, 808}});
       step(d, 0).participants[0].at = Region{RegionParam{"Depth"}, {808, 809}};
     }},
    {"region parameter as a number", "E222", E, 810,
     [](Document& d) {
       only(d).parameters.push_back({"Zone", ParamType::region, {809, 810}});
       step(d, 0).participants[0].at = region_of(Point{PointXY{num(3), num_param("Zone")}, {810, 811}});
     }},
    {"point parameter as a region", "W223", W, 812,
     [](Document& d) {
       only(d).parameters.push_back({"Spot", ParamType::point, {811, 812}});
       step(d, 0).participants[0].at = Region{RegionParam{"Spot"}, {812, 813}};
     },
     "ptVar"},
    {"variable without value or parameter", "W224", W, 814,
     [](Document& d) {
       step(d, 0).participants[0].at = Region{RegionVariable{"Somewhere", std::nullopt}, {814, 815}};
     }},
    {"unknown named region", "E230", E, 816,
     [](Document& d) { step(d, 0).participants[0].at = named("their_penalty_bx", 816); },
     "did you mean `their_penalty_box`?"},
    {"misspelt SPlanner alias", "E230", E, 848,
     [](Document& d) { step(d, 0).participants[0].at = named("opp_penalty_bx", 848); },
     "did you mean `their_penalty_box`?"},
    {"SPlanner alias", "W231", W, 817,
     [](Document& d) { step(d, 0).participants[0].at = named("opp_penalty_box", 817); },
     "their_penalty_box"},
    {"unknown play mode", "E232", E, 818,
     [](Document& d) { step(d, 0).condition = playm("ck_ours", 818); }, "did you mean `ck_our`?"},
    {"rec with three points", "E240", E, 819,
     [](Document& d) {
       step(d, 0).participants[0].at = Region{Rectangle{{pt(0, 0), pt(1, 1), pt(2, 2)}}, {819, 820}};
     }},
    {"triang with two points", "E241", E, 821,
     [](Document& d) {
       step(d, 0).participants[0].at = Region{Triangle{{pt(0, 0), pt(1, 1)}}, {821, 822}};
     }},
    {"arc radii swapped", "E242", E, 823,
     [](Document& d) {
       step(d, 0).participants[0].at =
           Region{Arc{pt(0, 0), num(5), num(2), num(0), num(90)}, {823, 824}};
     },
     "swap"},
    {"arc negative radius", "E243", E, 825,
     [](Document& d) {
       step(d, 0).participants[0].at =
           Region{Arc{pt(0, 0), num(-1), num(2), num(0), num(90)}, {825, 826}};
     }},
    {"arc span beyond a turn", "E244", E, 827,
     [](Document& d) {
       step(d, 0).participants[0].at =
           Region{Arc{pt(0, 0), num(1), num(2), num(0), num(400)}, {827, 828}};
     }},
    {"flat rec", "W246", W, 850,
     [](Document& d) {
       step(d, 0).participants[0].at = Region{Rectangle{{pt(40, 20), pt(50, 20)}}, {850, 851}};
     },
     "diagonally"},
    {"flat triang", "W246", W, 851,
     [](Document& d) {
       step(d, 0).participants[0].at =
           Region{Triangle{{pt(0, 0), pt(10, 10), pt(20, 20)}}, {851, 852}};
     },
     "off the line"},
    {"point off the field", "W245", W, 829,
     [](Document& d) { step(d, 0).participants[2].at = region_of(pt(60, 2, 829)); }, "x -52.5 to 52.5"},
    {"rec corner off the field", "W245", W, 830,
     [](Document& d) {
       step(d, 0).participants[0].at = Region{Rectangle{{pt(40, 20), pt(50, 40, 830)}}, {831, 832}};
     }},
    {"ppos min above max", "E250", E, 833,
     [](Document& d) {
       Condition c = cond(ConditionKind::ppos, 833);
       c.players = {player(Team::opp, 0)};
       c.region = named("their_penalty_box");
       c.min = 3;
       c.max = 1;
       step(d, 0).condition = c;
     }},
    {"not with two operands", "E251", E, 834,
     [](Document& d) {
       Condition c = cond(ConditionKind::not_, 834);
       c.operands = {cond(ConditionKind::true_), cond(ConditionKind::false_)};
       step(d, 0).condition = c;
     }},
    {"empty and", "E252", E, 835,
     [](Document& d) { step(d, 1).condition = cond(ConditionKind::and_, 835); }},
    {"unknown comparison subject", "E253", E, 836,
     [](Document& d) {
       Condition c = cond(ConditionKind::compare, 836);
       c.subject = "tme";
       c.op = CompareOp::gt;
       c.operand = 100;
       only(d).abort_condition = c;
     },
     "did you mean `time`?"},
    {"pass type unknown", "W254", W, 837,
     [](Document& d) {
       first_action(d, 0).type = "fats";
       first_action(d, 0).span = {837, 838};
     },
     "did you mean `fast`?"},
    {"pos without region", "E255", E, 839,
     [](Document& d) { first_transition(d, 0).directives[1].actions = {act(ActionKind::pos, 839)}; }},
    {"bpos without region", "E255", E, 840,
     [](Document& d) { step(d, 0).condition = cond(ConditionKind::bpos, 840); }},
    {"ppos min above the players listed", "W256", W, 843,
     [](Document& d) {
       Condition c = cond(ConditionKind::ppos, 843);
       c.players = {role("receiver"), role("shooter")};
       c.region = named("their_penalty_box");
       c.min = 3;
       step(d, 2).condition = c;
     },
     "lower :min"},
    {"step id beyond 16 bits", "W270", W, 1200,
     [](Document& d) {
       step(d, 2).id = 65536 + 2;
       first_transition(d, 1).next_step = 65536 + 2;
     },
     "number steps"},
    {"clear", "W271", W, 844,
     [](Document& d) {
       Action a = act(ActionKind::clear, 844);
       a.region = named("far_left");
       first_transition(d, 0).directives[0].actions = {a};
     },
     "bto"},
    {"absurdly deep nesting", "E263", E, 849,
     [](Document& d) {
       Condition c = cond(ConditionKind::true_);
       for (int i = 0; i < 600; ++i) {
         Condition outer = cond(ConditionKind::not_, i == 599 ? 849 : 0);
         outer.span = i == 599 ? Span{849, 850} : Span{};
         outer.operands.push_back(std::move(c));
         c = std::move(outer);
       }
       only(d).abort_condition = std::move(c);
     }},
    {"pass too long", "W257", W, 852,
     [](Document& d) {
       step(d, 0).participants[1].at = region_of(pt(-10, 0));  // receiver 70 m from the corner
       first_action(d, 0).span = {852, 853};
     },
     "closer"},
    {"unknown profile", "E260", E, 0, [](Document&) {}, "did you mean `msl`?", "msll"},
    {"duplicate setplay name", "W261", W, 5001,
     [](Document& d) {
       Setplay copy = only(d);
       copy.id = 1;
       copy.span = {5001, 9000};
       d.setplays.push_back(copy);
     }},
    {"duplicate setplay id", "W262", W, 5001,
     [](Document& d) {
       Setplay copy = only(d);
       copy.name = "otherCorner";
       copy.span = {5001, 9000};
       d.setplays.push_back(copy);
     }},
};

INSTANTIATE_TEST_SUITE_P(EveryCode, ValidateRows, ::testing::ValuesIn(kRows),
                         [](const ::testing::TestParamInfo<Row>& test_info) {
                           std::string name = std::string(test_info.param.code) + "_";
                           for (const char* c = test_info.param.name; *c; ++c)
                             name += std::isalnum(static_cast<unsigned char>(*c)) ? *c : '_';
                           return name;
                         });

// ------------------------------------------------------------------ behaviour details
TEST(ValidateModel, SpanFallsBackToTheNearestLocatedParent) {
  Document d = thesis_corner();
  PlayerRef unlocated = role("ghost");
  unlocated.span = {};
  first_transition(d, 0).directives[0].players = {unlocated};
  first_transition(d, 0).directives[0].span = {4242, 4250};
  const Diagnostics diagnostics = validate(d);
  ASSERT_EQ(diagnostics.size(), 1u) << describe(diagnostics);
  EXPECT_EQ(diagnostics[0].span.begin, 4242u);
}

TEST(ValidateModel, KickInPositionsJustOutsideTheLineAreFine) {
  Document d = thesis_corner();
  step(d, 0).participants[0].at = region_of(pt(52.5 + 1.5, 34 + 1.5));
  EXPECT_TRUE(validate(d).empty()) << describe(validate(d));
}

TEST(ValidateModel, ArithmeticOperandsAreNotPositions) {
  Document d = thesis_corner();
  Point sum{PointArithmetic{'*', pt(40, 0), pt(2, 1)}, {}};
  step(d, 0).participants[1].at = region_of(sum);
  EXPECT_TRUE(validate(d).empty()) << describe(validate(d));
}

TEST(ValidateModel, DeclaredParametersOfTheRightTypeAreFine) {
  Document d = thesis_corner();
  only(d).parameters = {{"Depth", ParamType::decimal, {}}, {"Zone", ParamType::region, {}},
                        {"Spot", ParamType::point, {}}};
  step(d, 0).participants[0].at = Region{RegionParam{"Zone"}, {}};
  step(d, 0).participants[1].at = region_of(Point{PointXY{num_param("Depth"), num(3)}, {}});
  step(d, 0).participants[2].at = region_of(Point{PointParam{"Spot"}, {}});
  // Only the FC Portugal library's limit: it cannot hold a point parameter.
  const Diagnostics found = validate(d);
  ASSERT_EQ(found.size(), 1u) << describe(found);
  EXPECT_EQ(found.front().code, "W301");
}

TEST(ValidateModel, WildcardAndExplicitPlayersNeedNoDeclaration) {
  Document d = thesis_corner();
  Condition c = cond(ConditionKind::ppos);
  c.players = {player(Team::opp, 0)};
  c.region = named("their_penalty_box");
  c.max = 2;
  only(d).abort_condition = c;
  EXPECT_TRUE(validate(d).empty()) << describe(validate(d));
}

TEST(ValidateModel, PposWildcardCountsAWholeTeam) {
  Document d = thesis_corner();
  Condition c = cond(ConditionKind::ppos);
  c.players = {player(Team::opp, 0)};
  c.region = named("their_penalty_box");
  c.min = 6;
  step(d, 0).condition = c;
  for (Step& s : only(d).steps)
    for (Participant& p : s.participants) p.at = region_of(pt(3, 2));
  EXPECT_TRUE(validate(d).empty()) << describe(validate(d));
  const Diagnostics msl = validate(d, {"msl"});  // five robots a team there
  ASSERT_EQ(msl.size(), 1u) << describe(msl);
  EXPECT_EQ(msl[0].code, "W256");
}

TEST(ValidateModel, ThesisPassesAreWithinReach) {
  // 15 m and 24 m passes: fine in rcss2d; the same coordinates in msl are off the field.
  Document d = thesis_corner();
  const Diagnostics msl = validate(d, {"msl"});
  EXPECT_EQ(std::count_if(msl.begin(), msl.end(), [](const Diagnostic& x) { return x.code == "W257"; }),
            2)
      << describe(msl);
  EXPECT_TRUE(validate(d).empty());
}

TEST(ValidateModel, DontPassIsNotMeasured) {
  Document d = thesis_corner();
  step(d, 0).participants[1].at = region_of(pt(-10, 0));
  first_transition(d, 0).directives[0].forbid = true;
  EXPECT_TRUE(validate(d).empty()) << describe(validate(d));
}

// E255's words come from the action's row: each required argument, a one-of group as
// "A or B" (docs/diagnostics.md). A model built by an edit can lack what the parser demands.
struct MissingArgumentRow {
  ActionKind kind;
  const char* message;  // empty: nothing is missing
};
class ActionArgumentsMissing : public ::testing::TestWithParam<MissingArgumentRow> {};
TEST_P(ActionArgumentsMissing, NamesWhatTheRowRequires) {
  Document d = thesis_corner();
  first_transition(d, 0).directives[1].actions = {act(GetParam().kind, 839)};
  std::string found;
  for (const Diagnostic& diagnostic : validate(d))
    if (diagnostic.code == "E255") found = diagnostic.message;
  EXPECT_EQ(found, GetParam().message);
}
INSTANTIATE_TEST_SUITE_P(
    EveryShape, ActionArgumentsMissing,
    ::testing::Values(MissingArgumentRow{ActionKind::pos, "action `pos` needs :region"},
                      MissingArgumentRow{ActionKind::bto, "action `bto` needs :region or :players"},
                      MissingArgumentRow{ActionKind::mark, "action `mark` needs :players"},
                      MissingArgumentRow{ActionKind::attentionTo, "action `attentionTo` needs :object or :region"},
                      MissingArgumentRow{ActionKind::htype, "action `htype` needs a number"},
                      MissingArgumentRow{ActionKind::seq, "action `seq` needs at least one action"},
                      MissingArgumentRow{ActionKind::moveToOffSideLine, "action `moveToOffSideLine` needs :y"},
                      MissingArgumentRow{ActionKind::hold, ""}));

TEST(ValidateModel, AGivenMemberOfTheGroupIsEnough) {
  Document d = thesis_corner();
  Action a = act(ActionKind::attentionTo, 839);
  a.objects.push_back(AttentionObject{});
  first_transition(d, 0).directives[1].actions = {a};
  for (const Diagnostic& diagnostic : validate(d)) EXPECT_NE(diagnostic.code, "E255") << diagnostic.message;
}

TEST(ValidateModel, ExtensionsAreNotShapeChecked) {
  Document d = thesis_corner();
  Action a = act(ActionKind::extension);
  a.name = "backHeel";
  a.type = "spin";  // a team's own type: no W254
  first_transition(d, 0).directives[1].actions = {a};
  EXPECT_TRUE(validate(d).empty()) << describe(validate(d));
}

TEST(ValidateModel, ASecondUnknownRoleIsReportedWhereverItIsUsed) {
  Document d = thesis_corner();
  for (Step& s : only(d).steps) s.participants[0].player = role("corner");
  only(d).steps[0].lead_player = role("corner");
  const Diagnostics diagnostics = validate(d);
  // 3 participants + 1 lead: each use is a located finding, not one for the whole file.
  EXPECT_EQ(std::count_if(diagnostics.begin(), diagnostics.end(),
                          [](const Diagnostic& x) { return x.code == "E201"; }),
            4)
      << describe(diagnostics);
}

}  // namespace
}  // namespace setplay
