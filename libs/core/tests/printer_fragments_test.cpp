// The canonical text of every construct, one row each: points, regions, players,
// actions, conditions, directives, participants and transitions, printed as fragments.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "printer_build_helpers.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

using namespace build;

struct Row {
  std::string name;
  std::function<std::string()> print_it;
  std::string expected;
};

void PrintTo(const Row& row, std::ostream* os) { *os << row.name; }

class PrinterFragment : public testing::TestWithParam<Row> {};

TEST_P(PrinterFragment, PrintsCanonicalText) {
  EXPECT_EQ(GetParam().print_it(), GetParam().expected);
}

template <class Node>
std::function<std::string()> of(Node node) {
  return [node = std::move(node)] { return print(node); };
}

// ------------------------------------------------------------------------------ points
std::vector<Row> point_rows() {
  return {
      {"xy", of(xy(52, 34)), "(pt :x 52 :y 34)"},
      {"xy_negative_fraction", of(xy(-29.5, 0.25)), "(pt :x -29.5 :y 0.25)"},
      {"xy_parameters", of(xy(param_num("X"), param_num("Y"))), "(pt :x X :y Y)"},
      {"ball", of(ball()), "(pt ball)"},
      {"of_role", of(of_player(role("receiver"))), "(pt :player receiver)"},
      {"of_explicit_player", of(of_player(player(Team::opp, 1))),
       "(pt :player (player :team opp :number 1))"},
      {"relative", of(rel(2, -3, ball())), "(ptRel :x 2 :y -3 :pt (pt ball))"},
      {"relative_nested", of(rel(1, 1, rel(0.5, 0, of_player(role("a"))))),
       "(ptRel :x 1 :y 1 :pt (ptRel :x 0.5 :y 0 :pt (pt :player a)))"},
      {"variable", of(point_var("Target")), "(ptVar :name Target)"},
      {"variable_with_value", of(point_var("Target", xy(1, 2))),
       "(ptVar :name Target :value (pt :x 1 :y 2))"},
      {"parameter", of(point_param("Spot")), "Spot"},
      {"plus", of(arith('+', ball(), xy(3, 0))), "(+ (pt ball) (pt :x 3 :y 0))"},
      {"minus", of(arith('-', point_param("A"), point_param("B"))), "(- A B)"},
      {"times", of(arith('*', xy(2, 2), ball())), "(* (pt :x 2 :y 2) (pt ball))"},
      {"divide_nested", of(arith('/', arith('+', ball(), ball()), xy(2, 2))),
       "(/ (+ (pt ball) (pt ball)) (pt :x 2 :y 2))"},
  };
}
INSTANTIATE_TEST_SUITE_P(Points, PrinterFragment, testing::ValuesIn(point_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

// ----------------------------------------------------------------------------- regions
std::vector<Row> region_rows() {
  return {
      {"point", of(at_point(xy(40, 25))), "(pt :x 40 :y 25)"},
      {"point_arithmetic", of(at_point(arith('+', ball(), xy(1, 0)))),
       "(+ (pt ball) (pt :x 1 :y 0))"},
      {"named", of(named("their_penalty_box")), "(regNamed :name their_penalty_box)"},
      {"variable", of(region_var("Zone")), "(regVar :name Zone)"},
      {"variable_with_value", of(region_var("Zone", named("field"))),
       "(regVar :name Zone :value (regNamed :name field))"},
      {"parameter", of(region_param("Area")), "Area"},
      {"arc_every_field", of(arc(ball(), 0, 5, 0, 360)),
       "(arc :center (pt ball) :radius_small 0 :radius_large 5 :angle_begin 0 :angle_span 360)"},
      {"arc_fractions", of(arc(xy(1, 2), 0.5, 2.25, -45, 90)),
       "(arc :center (pt :x 1 :y 2) :radius_small 0.5 :radius_large 2.25 :angle_begin -45 "
       ":angle_span 90)"},
      // The FC Portugal library rejects anything between the last point and `))` (W106).
      {"triangle_list_closes_on_its_last_point", of(triangle({xy(0, 0), xy(10, 0), xy(0, 10)})),
       "(triang :points (list (pt :x 0 :y 0) (pt :x 10 :y 0) (pt :x 0 :y 10)))"},
      {"rectangle_list_closes_on_its_last_point", of(rectangle({xy(-1, -2), xy(3, 4)})),
       "(rec :points (list (pt :x -1 :y -2) (pt :x 3 :y 4)))"},
      {"rectangle_of_parameters", of(rectangle({point_param("A"), point_param("B")})),
       "(rec :points (list A B))"},
  };
}
INSTANTIATE_TEST_SUITE_P(Regions, PrinterFragment, testing::ValuesIn(region_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

// ----------------------------------------------------------------------------- players
std::vector<Row> player_rows() {
  return {
      {"role_bare", of(role("receiver")), "receiver"},
      {"our_player", of(player(Team::our, 7)), "(player :team our :number 7)"},
      {"opp_wildcard", of(player(Team::opp, 0)), "(player :team opp :number 0)"},
  };
}
INSTANTIATE_TEST_SUITE_P(Players, PrinterFragment, testing::ValuesIn(player_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

// ----------------------------------------------------------------------------- actions
Action attention_to(std::vector<AttentionObject> objects) {
  Action a = action(ActionKind::attentionTo, "attentionTo");
  a.objects = std::move(objects);
  return a;
}
AttentionObject object(AttentionObject::Kind kind) { return AttentionObject{kind, {}, {}}; }
AttentionObject object_player(PlayerRef p) {
  return AttentionObject{AttentionObject::Kind::player, std::move(p), {}};
}
Action typed(Action a, std::string type) {
  a.type = std::move(type);
  return a;
}
Action valued(Action a, Number n) {
  a.value = std::move(n);
  return a;
}
Action seq(std::vector<Action> actions) {
  Action a = action(ActionKind::seq, "seq");
  a.actions = std::move(actions);
  return a;
}

std::vector<Row> action_rows() {
  using K = ActionKind;
  return {
      {"pos", of(with_region(action(K::pos, "pos"), xy(40, 25))),
       "(pos :region (pt :x 40 :y 25))"},
      {"bto_region", of(with_region(action(K::bto, "bto"), named("their_penalty_box"))),
       "(bto :region (regNamed :name their_penalty_box))"},
      {"bto_players_typed",
       of(typed(with_players(action(K::bto, "bto"), {role("receiver")}), "fast")),
       "(bto :players (list receiver) :type fast)"},
      {"bto_region_typed", of(typed(with_region(action(K::bto, "bto"), ball()), "slow")),
       "(bto :region (pt ball) :type slow)"},
      {"mark", of(with_players(action(K::mark, "mark"), {player(Team::opp, 9), role("x")})),
       "(mark :players (list (player :team opp :number 9) x))"},
      {"markl_players", of(with_players(action(K::markl, "markl"), {player(Team::opp, 0)})),
       "(markl :players (list (player :team opp :number 0)))"},
      {"markl_region", of(with_region(action(K::markl, "markl"), named("our_penalty_box"))),
       "(markl :region (regNamed :name our_penalty_box))"},
      {"markGoal", of(action(K::markGoal, "markGoal")), "(markGoal)"},
      {"oline", of(with_region(action(K::oline, "oline"), named("our_back"))),
       "(oline :region (regNamed :name our_back))"},
      {"clear", of(with_region(action(K::clear, "clear"), named("field"))),
       "(clear :region (regNamed :name field))"},
      {"hold", of(action(K::hold, "hold")), "(hold)"},
      {"dribble", of(with_region(action(K::dribble, "dribble"), xy(30, -5))),
       "(dribble :region (pt :x 30 :y -5))"},
      {"shoot", of(action(K::shoot, "shoot")), "(shoot)"},
      {"tackle", of(with_players(action(K::tackle, "tackle"), {player(Team::opp, 4)})),
       "(tackle :players (list (player :team opp :number 4)))"},
      {"intercept", of(action(K::intercept, "intercept")), "(intercept)"},
      {"receiveBall", of(action(K::receiveBall, "receiveBall")), "(receiveBall)"},
      {"stop", of(action(K::stop, "stop")), "(stop)"},
      {"attentionTo_one_object", of(attention_to({object(AttentionObject::Kind::ball)})),
       "(attentionTo :object (ball))"},
      {"attentionTo_objects",
       of(attention_to({object(AttentionObject::Kind::opp_goal),
                        object(AttentionObject::Kind::own_goal), object_player(role("b"))})),
       "(attentionTo :object (list (oppGoal) (ownGoal) b))"},
      {"attentionTo_region",
       of(with_region(action(K::attentionTo, "attentionTo"), named("their_back"))),
       "(attentionTo :region (regNamed :name their_back))"},
      {"htype", of(valued(action(K::htype, "htype"), num(3))), "(htype 3)"},
      {"htype_parameter", of(valued(action(K::htype, "htype"), param_num("Kind"))),
       "(htype Kind)"},
      {"moveToOffSideLine", of(valued(action(K::moveToOffSideLine, "moveToOffSideLine"),
                                      num(-29.5))),
       "(moveToOffSideLine :y -29.5)"},
      {"seq", of(seq({action(K::hold, "hold"), action(K::shoot, "shoot")})),
       "(seq (hold) (shoot))"},
      {"seq_nested", of(seq({seq({action(K::stop, "stop")}), action(K::intercept, "intercept")})),
       "(seq (seq (stop)) (intercept))"},
      {"extension_bare", of(action(K::extension, "celebrate")), "(celebrate)"},
      {"extension_region_typed",
       of(typed(with_region(action(K::extension, "chipTo"), xy(1, 2)), "high")),
       "(chipTo :region (pt :x 1 :y 2) :type high)"},
      {"extension_players", of(with_players(action(K::extension, "screen"), {role("a")})),
       "(screen :players (list a))"},
  };
}
INSTANTIATE_TEST_SUITE_P(Actions, PrinterFragment, testing::ValuesIn(action_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

// -------------------------------------------------------------------------- conditions
Condition compare(std::string subject, CompareOp op, std::int64_t operand) {
  Condition c = cond(ConditionKind::compare, subject);
  c.subject = std::move(subject);
  c.op = op;
  c.operand = operand;
  return c;
}
Condition with_operands(ConditionKind kind, std::string name, std::vector<Condition> operands) {
  Condition c = cond(kind, std::move(name));
  c.operands = std::move(operands);
  return c;
}
Condition ppos(std::vector<PlayerRef> players, std::optional<std::uint32_t> min,
               std::optional<std::uint32_t> max, Region r) {
  Condition c = cond(ConditionKind::ppos, "ppos");
  c.players = std::move(players);
  c.min = min;
  c.max = max;
  c.region = Box<Region>(std::move(r));
  return c;
}
Condition region_condition(ConditionKind kind, std::string name, Region r) {
  Condition c = cond(kind, std::move(name));
  c.region = Box<Region>(std::move(r));
  return c;
}
Condition region_condition(ConditionKind kind, std::string name, Point p) {
  return region_condition(kind, std::move(name), at_point(std::move(p)));
}
Condition ppos(std::vector<PlayerRef> players, std::optional<std::uint32_t> min,
               std::optional<std::uint32_t> max, Point p) {
  return ppos(std::move(players), min, max, at_point(std::move(p)));
}
Condition players_condition(ConditionKind kind, std::string name, std::vector<PlayerRef> l) {
  Condition c = cond(kind, std::move(name));
  c.players = std::move(l);
  return c;
}

std::vector<Row> condition_rows() {
  using K = ConditionKind;
  Condition can_pass_pl = players_condition(K::canPassPl, "canPassPl", {role("cornerP")});
  can_pass_pl.to_players = {role("receiver"), role("shooter")};
  Condition can_pass_reg = region_condition(K::canPassReg, "canPassReg", named("their_back"));
  can_pass_reg.players = {role("a")};
  Condition extension = region_condition(K::extension, "ballSpeed", ball());
  extension.players = {role("a")};
  extension.type = "fast";
  return {
      {"true", of(cond(K::true_, "true")), "(true)"},
      {"false", of(cond(K::false_, "false")), "(false)"},
      {"ppos_min_max", of(ppos({role("a"), role("b")}, 1, 2, named("their_back"))),
       "(ppos :players (list a b) :min 1 :max 2 :region (regNamed :name their_back))"},
      {"ppos_no_bounds", of(ppos({player(Team::opp, 0)}, std::nullopt, std::nullopt, ball())),
       "(ppos :players (list (player :team opp :number 0)) :region (pt ball))"},
      {"bpos", of(region_condition(K::bpos, "bpos", named("our_middle_field"))),
       "(bpos :region (regNamed :name our_middle_field))"},
      {"bowner", of(bowner({role("receiver")})), "(bowner :players (list receiver))"},
      {"playm", of(playm("ck_our")), "(playm ck_our)"},
      {"canShoot", of(players_condition(K::canShoot, "canShoot", {role("shooter")})),
       "(canShoot :players (list shooter))"},
      {"canPassPl", of(can_pass_pl),
       "(canPassPl :from (list cornerP) :to (list receiver shooter))"},
      {"canPassReg", of(can_pass_reg),
       "(canPassReg :from (list a) :to (regNamed :name their_back))"},
      {"and", of(with_operands(K::and_, "and", {bowner({role("r")}), playm("play_on")})),
       "(and (bowner :players (list r)) (playm play_on))"},
      {"or_three", of(with_operands(K::or_, "or",
                                    {cond(K::true_, "true"), cond(K::false_, "false"),
                                     playm("play_on")})),
       "(or (true) (false) (playm play_on))"},
      {"not", of(with_operands(K::not_, "not", {playm("play_on")})), "(not (playm play_on))"},
      {"nested",
       of(with_operands(K::not_, "not",
                        {with_operands(K::and_, "and",
                                       {with_operands(K::or_, "or", {cond(K::true_, "true")}),
                                        compare("time", CompareOp::gt, 100)})})),
       "(not (and (or (true)) (time > 100)))"},
      {"compare_time", of(compare("time", CompareOp::gt, 100)), "(time > 100)"},
      {"compare_our_goals", of(compare("our_goals", CompareOp::eq, 1)), "(our_goals == 1)"},
      {"compare_opp_goals", of(compare("opp_goals", CompareOp::le, 2)), "(opp_goals <= 2)"},
      {"compare_goal_diff_negative", of(compare("goal_diff", CompareOp::lt, -1)),
       "(goal_diff < -1)"},
      {"compare_ne", of(compare("time", CompareOp::ne, 0)), "(time != 0)"},
      {"compare_ge", of(compare("time", CompareOp::ge, 6000)), "(time >= 6000)"},
      {"nearOffsideLine",
       of(players_condition(K::nearOffsideLine, "nearOffsideLine", {role("striker")})),
       "(nearOffsideLine :players (list striker))"},
      {"extension_bare", of(cond(K::extension, "windy")), "(windy)"},
      {"extension_all_fields", of(extension),
       "(ballSpeed :players (list a) :region (pt ball) :type fast)"},
  };
}
INSTANTIATE_TEST_SUITE_P(Conditions, PrinterFragment, testing::ValuesIn(condition_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

// ---------------------------------------------- directives, participants, transitions
Transition transition(TransitionKind kind, std::uint32_t next, OptionalBox<Condition> c,
                      std::vector<Directive> directives) {
  Transition t;
  t.kind = kind;
  t.next_step = next;
  t.condition = std::move(c);
  t.directives = std::move(directives);
  return t;
}

std::vector<Row> block_rows() {
  using K = ActionKind;
  Participant bare{role("receiver"), std::nullopt, {}};
  Participant placed{role("cornerP"), at_point(xy(52, 34)), {}};
  Participant explicit_player{player(Team::our, 1), named("our_goalie_area"), {}};
  Transition with_comment =
      transition(TransitionKind::finish, 0, cond(ConditionKind::true_, "true"), {});
  with_comment.comments = {comment(" not part of the fragment")};
  return {
      {"do", of(directive(false, {role("cornerP")},
                          {with_players(action(K::bto, "bto"), {role("receiver")})})),
       "(do :players (list cornerP) :actions (list (bto :players (list receiver))))"},
      {"dont_two_actions",
       of(directive(true, {role("a"), role("b")},
                    {action(K::shoot, "shoot"), action(K::dribble, "dribble")})),
       "(dont :players (list a b) :actions (list (shoot) (dribble)))"},
      {"empty_directive_keeps_both_fields", of(directive(false, {}, {})),
       "(do :players (list) :actions (list))"},
      {"participant_bare", of(bare), "receiver"},
      {"participant_at", of(placed), "(at cornerP (pt :x 52 :y 34))"},
      {"participant_explicit", of(explicit_player),
       "(at (player :team our :number 1) (regNamed :name our_goalie_area))"},
      {"next_step_full",
       of(transition(TransitionKind::next_step, 1, bowner({role("receiver")}),
                     {directive(false, {role("cornerP")}, {action(K::hold, "hold")}),
                      directive(false, {role("receiver")}, {action(K::intercept, "intercept")})})),
       "(nextStep :id 1 :condition (bowner :players (list receiver))\n"
       "  :directives (list \n"
       "    (do :players (list cornerP) :actions (list (hold)))\n"
       "    (do :players (list receiver) :actions (list (intercept)))))"},
      {"finish_empty", of(transition(TransitionKind::finish, 0, std::nullopt, {})), "(finish)"},
      {"abort_condition_only",
       of(transition(TransitionKind::abort, 0, compare("time", CompareOp::gt, 200), {})),
       "(abort :condition (time > 200))"},
      {"transition_own_comments_are_outside_its_text", of(with_comment),
       "(finish :condition (true))"},
  };
}
INSTANTIATE_TEST_SUITE_P(Blocks, PrinterFragment, testing::ValuesIn(block_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

}  // namespace
}  // namespace setplay
