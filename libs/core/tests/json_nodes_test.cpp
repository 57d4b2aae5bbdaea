// The JSON form of every node kind: the exact shape docs/json.md promises, decoding back
// to an equal model, and JSON -> model -> JSON giving the same JSON (spans included).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <functional>
#include <string>
#include <vector>

#include "printer_build_helpers.hpp"
#include "setplay/core/json.hpp"

namespace setplay {
namespace {

using namespace build;
using nlohmann::json;

// Decodes `j` as a Node, re-encodes it, and checks both directions.
template <class Node>
void expect_identity(const json& j) {
  const Result<Node> decoded = from_json<Node>(j);
  ASSERT_TRUE(decoded) << describe(decoded.error()) << "\n" << j.dump(2);
  const Node& node = *decoded;
  EXPECT_EQ(to_json(node), j) << "re-encoded:\n" << to_json(node).dump(2);
}

struct ShapeRow {
  std::string name;
  std::function<json()> encode;
  std::function<void(const json&)> identity;
  json expected;
};

void PrintTo(const ShapeRow& row, std::ostream* os) { *os << row.name; }

template <class Node>
ShapeRow row(std::string name, Node node, json expected) {
  return {std::move(name), [node] { return to_json(node); },
          [](const json& j) { expect_identity<Node>(j); }, std::move(expected)};
}

class JsonShape : public testing::TestWithParam<ShapeRow> {};

TEST_P(JsonShape, EncodesAsDocumented) { EXPECT_EQ(GetParam().encode(), GetParam().expected); }
TEST_P(JsonShape, DecodesAndEncodesToTheSameJson) { GetParam().identity(GetParam().expected); }

const json kNoSpan = json::array({0, 0});

template <class T>
T spanned(T node, std::uint32_t b, std::uint32_t e) {
  node.span = {b, e};
  return node;
}

std::vector<ShapeRow> player_and_point_rows() {
  return {
      row("role", spanned(role("receiver"), 3, 11),
          json{{"role", "receiver"}, {"span", {3, 11}}}),
      row("explicit_player", player(Team::opp, 0),
          json{{"team", "opp"}, {"number", 0}, {"span", kNoSpan}}),
      row("xy", spanned(xy(52, -29.5), 1, 20),
          json{{"point", "xy"}, {"x", 52.0}, {"y", -29.5}, {"span", {1, 20}}}),
      row("xy_param", xy(param_num("X"), num(1)),
          json{{"point", "xy"}, {"x", {{"param", "X"}}}, {"y", 1.0}, {"span", kNoSpan}}),
      row("ball", ball(), json{{"point", "ball"}, {"span", kNoSpan}}),
      row("of_player", of_player(role("a")),
          json{{"point", "player"}, {"player", {{"role", "a"}, {"span", kNoSpan}}},
               {"span", kNoSpan}}),
      row("rel", rel(1, 2, ball()),
          json{{"point", "rel"},
               {"x", 1.0},
               {"y", 2.0},
               {"origin", {{"point", "ball"}, {"span", kNoSpan}}},
               {"span", kNoSpan}}),
      row("var", point_var("T"), json{{"point", "var"}, {"name", "T"}, {"span", kNoSpan}}),
      row("var_value", point_var("T", ball()),
          json{{"point", "var"},
               {"name", "T"},
               {"value", {{"point", "ball"}, {"span", kNoSpan}}},
               {"span", kNoSpan}}),
      row("param", point_param("P"), json{{"point", "param"}, {"name", "P"}, {"span", kNoSpan}}),
      row("arith", arith('/', ball(), point_param("P")),
          json{{"point", "arith"},
               {"op", "/"},
               {"lhs", {{"point", "ball"}, {"span", kNoSpan}}},
               {"rhs", {{"point", "param"}, {"name", "P"}, {"span", kNoSpan}}},
               {"span", kNoSpan}}),
  };
}
INSTANTIATE_TEST_SUITE_P(PlayersAndPoints, JsonShape, testing::ValuesIn(player_and_point_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

json ball_json() { return {{"point", "ball"}, {"span", kNoSpan}}; }

std::vector<ShapeRow> region_rows() {
  return {
      row("point", spanned(at_point(spanned(ball(), 5, 13)), 5, 13),
          json{{"region", "point"},
               {"point", {{"point", "ball"}, {"span", {5, 13}}}},
               {"span", {5, 13}}}),
      row("named", named("field"), json{{"region", "named"}, {"name", "field"}, {"span", kNoSpan}}),
      row("var", region_var("Z"), json{{"region", "var"}, {"name", "Z"}, {"span", kNoSpan}}),
      row("var_value", region_var("Z", named("field")),
          json{{"region", "var"},
               {"name", "Z"},
               {"value", {{"region", "named"}, {"name", "field"}, {"span", kNoSpan}}},
               {"span", kNoSpan}}),
      row("param", region_param("Z"), json{{"region", "param"}, {"name", "Z"}, {"span", kNoSpan}}),
      row("arc", arc(ball(), 0, 5, -90, 180),
          json{{"region", "arc"},
               {"center", ball_json()},
               {"radiusSmall", 0.0},
               {"radiusLarge", 5.0},
               {"angleBegin", -90.0},
               {"angleSpan", 180.0},
               {"span", kNoSpan}}),
      row("triang", triangle({ball(), ball(), ball()}),
          json{{"region", "triang"},
               {"points", {ball_json(), ball_json(), ball_json()}},
               {"span", kNoSpan}}),
      row("rec", rectangle({ball(), ball()}),
          json{{"region", "rec"}, {"points", {ball_json(), ball_json()}}, {"span", kNoSpan}}),
  };
}
INSTANTIATE_TEST_SUITE_P(Regions, JsonShape, testing::ValuesIn(region_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

json role_json(const char* name) { return {{"role", name}, {"span", kNoSpan}}; }

std::vector<ShapeRow> action_rows() {
  using K = ActionKind;
  Action bto = with_players(action(K::bto, "bto"), {role("r")});
  bto.type = "fast";
  Action attention = action(K::attentionTo, "attentionTo");
  attention.objects = {AttentionObject{AttentionObject::Kind::ball, {}, {}},
                       AttentionObject{AttentionObject::Kind::opp_goal, {}, {}},
                       AttentionObject{AttentionObject::Kind::own_goal, {}, {}},
                       AttentionObject{AttentionObject::Kind::player, role("a"), {2, 3}}};
  Action htype = action(K::htype, "htype");
  htype.value = num(3);
  Action offside = action(K::moveToOffSideLine, "moveToOffSideLine");
  offside.value = param_num("Y");
  Action seq = action(K::seq, "seq");
  seq.actions = {action(K::hold, "hold"), action(K::shoot, "shoot")};
  Action ext = with_region(action(K::extension, "chipTo"), ball());
  ext.type = "high";
  return {
      row("hold", action(K::hold, "hold"), json{{"action", "hold"}, {"span", kNoSpan}}),
      row("pos", with_region(action(K::pos, "pos"), named("field")),
          json{{"action", "pos"},
               {"region", {{"region", "named"}, {"name", "field"}, {"span", kNoSpan}}},
               {"span", kNoSpan}}),
      row("bto_players_type", bto,
          json{{"action", "bto"}, {"players", {role_json("r")}}, {"type", "fast"}, {"span", kNoSpan}}),
      row("attentionTo_objects", attention,
          json{{"action", "attentionTo"},
               {"objects",
                {{{"object", "ball"}, {"span", kNoSpan}},
                 {{"object", "oppGoal"}, {"span", kNoSpan}},
                 {{"object", "ownGoal"}, {"span", kNoSpan}},
                 {{"object", "player"}, {"player", role_json("a")}, {"span", {2, 3}}}}},
               {"span", kNoSpan}}),
      row("htype", htype, json{{"action", "htype"}, {"value", 3.0}, {"span", kNoSpan}}),
      row("moveToOffSideLine_param", offside,
          json{{"action", "moveToOffSideLine"}, {"value", {{"param", "Y"}}}, {"span", kNoSpan}}),
      row("seq", seq,
          json{{"action", "seq"},
               {"actions",
                {{{"action", "hold"}, {"span", kNoSpan}}, {{"action", "shoot"}, {"span", kNoSpan}}}},
               {"span", kNoSpan}}),
      row("extension", ext,
          json{{"action", "chipTo"},
               {"extension", true},
               {"region", {{"region", "point"}, {"point", ball_json()}, {"span", kNoSpan}}},
               {"type", "high"},
               {"span", kNoSpan}}),
  };
}
INSTANTIATE_TEST_SUITE_P(Actions, JsonShape, testing::ValuesIn(action_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

std::vector<ShapeRow> condition_rows() {
  using K = ConditionKind;
  Condition ppos = cond(K::ppos, "ppos");
  ppos.players = {role("a")};
  ppos.min = 1;
  ppos.max = 2;
  ppos.region = Box<Region>(named("field"));
  Condition pass = cond(K::canPassPl, "canPassPl");
  pass.players = {role("a")};
  pass.to_players = {role("b")};
  Condition compare = cond(K::compare, "goal_diff");
  compare.subject = "goal_diff";
  compare.op = CompareOp::lt;
  compare.operand = -2;
  Condition both = cond(K::and_, "and");
  both.operands = {cond(K::true_, "true"), playm("play_on")};
  Condition ext = cond(K::extension, "windy");
  ext.players = {role("a")};
  ext.type = "strong";
  return {
      row("true", cond(K::true_, "true"), json{{"cond", "true"}, {"span", kNoSpan}}),
      row("ppos", ppos,
          json{{"cond", "ppos"},
               {"players", {role_json("a")}},
               {"region", {{"region", "named"}, {"name", "field"}, {"span", kNoSpan}}},
               {"min", 1},
               {"max", 2},
               {"span", kNoSpan}}),
      row("canPassPl", pass,
          json{{"cond", "canPassPl"}, {"players", {role_json("a")}}, {"to", {role_json("b")}},
               {"span", kNoSpan}}),
      row("playm", playm("ck_our"), json{{"cond", "playm"}, {"playMode", "ck_our"}, {"span", kNoSpan}}),
      row("compare", compare,
          json{{"cond", "compare"},
               {"subject", "goal_diff"},
               {"op", "<"},
               {"value", -2},
               {"span", kNoSpan}}),
      row("and", both,
          json{{"cond", "and"},
               {"operands",
                {{{"cond", "true"}, {"span", kNoSpan}},
                 {{"cond", "playm"}, {"playMode", "play_on"}, {"span", kNoSpan}}}},
               {"span", kNoSpan}}),
      row("extension", ext,
          json{{"cond", "windy"}, {"extension", true}, {"players", {role_json("a")}},
               {"type", "strong"}, {"span", kNoSpan}}),
  };
}
INSTANTIATE_TEST_SUITE_P(Conditions, JsonShape, testing::ValuesIn(condition_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

std::vector<ShapeRow> block_rows() {
  Transition next;
  next.kind = TransitionKind::next_step;
  next.next_step = 2;
  next.condition = cond(ConditionKind::true_, "true");
  next.directives = {directive(true, {role("a")}, {action(ActionKind::shoot, "shoot")})};
  next.comments = {Comment{" go", {10, 13}}};
  next.span = {14, 40};
  Transition finish;
  finish.kind = TransitionKind::finish;
  Step step;
  step.id = 1;
  step.wait_time = 5;
  step.abort_time = 70;
  step.participants = {Participant{role("a"), named("field"), {1, 2}},
                       Participant{role("b"), std::nullopt, {}}};
  step.lead_player = role("a");
  step.transitions = {finish};
  return {
      row("directive", directive(false, {role("a")}, {action(ActionKind::hold, "hold")}),
          json{{"kind", "do"},
               {"players", {role_json("a")}},
               {"actions", {{{"action", "hold"}, {"span", kNoSpan}}}},
               {"span", kNoSpan}}),
      row("participant_at", Participant{role("a"), named("field"), {4, 9}},
          json{{"player", role_json("a")},
               {"at", {{"region", "named"}, {"name", "field"}, {"span", kNoSpan}}},
               {"span", {4, 9}}}),
      row("participant_bare", Participant{role("a"), std::nullopt, {}},
          json{{"player", role_json("a")}, {"span", kNoSpan}}),
      row("next_step", next,
          json{{"kind", "nextStep"},
               {"nextStep", 2},
               {"condition", {{"cond", "true"}, {"span", kNoSpan}}},
               {"directives",
                {{{"kind", "dont"},
                  {"players", {role_json("a")}},
                  {"actions", {{{"action", "shoot"}, {"span", kNoSpan}}}},
                  {"span", kNoSpan}}}},
               {"comments", {{{"text", " go"}, {"span", {10, 13}}}}},
               {"span", {14, 40}}}),
      row("finish", finish,
          json{{"kind", "finish"}, {"directives", json::array()}, {"comments", json::array()},
               {"span", kNoSpan}}),
      row("step", step,
          json{{"id", 1},
               {"waitTime", 5},
               {"abortTime", 70},
               {"participants",
                {{{"player", role_json("a")},
                  {"at", {{"region", "named"}, {"name", "field"}, {"span", kNoSpan}}},
                  {"span", {1, 2}}},
                 {{"player", role_json("b")}, {"span", kNoSpan}}}},
               {"leadPlayer", role_json("a")},
               {"transitions",
                {{{"kind", "finish"}, {"directives", json::array()}, {"comments", json::array()},
                  {"span", kNoSpan}}}},
               {"comments", json::array()},
               {"span", kNoSpan}}),
  };
}
INSTANTIATE_TEST_SUITE_P(Blocks, JsonShape, testing::ValuesIn(block_rows()),
                         [](const auto& test_info) { return test_info.param.name; });

// ------------------------------------------------------------ setplay and document
Setplay full_setplay() {
  Setplay s;
  s.name = "corner";
  s.id = 4;
  s.invertible = true;
  s.version = "splanner_1.5";
  s.comment = "near post, short";
  s.parameters = {Parameter{"Depth", ParamType::decimal, {30, 50}},
                  Parameter{"Zone", ParamType::region, {}}};
  s.players = {role("a"), player(Team::our, 7)};
  s.abort_condition = cond(ConditionKind::false_, "false");
  Step step;
  step.id = 0;
  s.steps = {step};
  s.comments = {Comment{" first", {0, 7}}};
  s.trailing_comments = {Comment{" last", {90, 96}}};
  s.span = {8, 120};
  return s;
}

TEST(JsonSetplay, EncodesEveryHeaderField) {
  const json j = to_json(full_setplay());
  EXPECT_EQ(j.at("name"), "corner");
  EXPECT_EQ(j.at("id"), 4);
  EXPECT_EQ(j.at("invertible"), true);
  EXPECT_EQ(j.at("version"), "splanner_1.5");
  EXPECT_EQ(j.at("comment"), "near post, short");
  EXPECT_EQ(j.at("parameters"),
            json::parse(R"([{"name":"Depth","type":"decimal","span":[30,50]},
                            {"name":"Zone","type":"region","span":[0,0]}])"));
  EXPECT_EQ(j.at("players").size(), 2u);
  EXPECT_EQ(j.at("abortCond").at("cond"), "false");
  EXPECT_EQ(j.at("steps").size(), 1u);
  EXPECT_EQ(j.at("comments"), json::parse(R"([{"text":" first","span":[0,7]}])"));
  EXPECT_EQ(j.at("trailingComments"), json::parse(R"([{"text":" last","span":[90,96]}])"));
  EXPECT_EQ(j.at("span"), json::array({8, 120}));
  const auto decoded = from_json<Setplay>(j);
  ASSERT_TRUE(decoded) << describe(decoded.error());
  const Setplay& back = *decoded;
  EXPECT_EQ(back, full_setplay());
  EXPECT_EQ(back.span.begin, 8u);
  EXPECT_EQ(back.span.end, 120u);
  EXPECT_EQ(back.parameters[0].span.end, 50u);
  EXPECT_EQ(to_json(back), j);
}

TEST(JsonSetplay, OptionalHeaderFieldsAreOmittedNotNull) {
  Setplay s;
  s.name = "bare";
  EXPECT_EQ(to_json(s), json::parse(R"({"name":"bare","invertible":false,"parameters":[],
      "players":[],"steps":[],"comments":[],"trailingComments":[],"span":[0,0]})"));
}

TEST(JsonDocument, RoundTripsWithTrailingComments) {
  Document d;
  d.setplays = {full_setplay(), full_setplay()};
  d.trailing_comments = {Comment{" eof", {200, 205}}};
  const json j = to_json(d);
  EXPECT_EQ(j.at("trailingComments").at(0).at("text"), " eof");
  const auto decoded = from_json<Document>(j);
  ASSERT_TRUE(decoded) << describe(decoded.error());
  const Document& back = *decoded;
  EXPECT_EQ(back, d);
  EXPECT_EQ(to_json(back), j);
}

TEST(JsonDecode, SpanIsOptionalOnInputAndMissingListsAreEmpty) {
  const auto step = from_json<Step>(json::parse(R"({"id": 3})"));
  ASSERT_TRUE(step) << step.error().message;
  EXPECT_EQ(step->id, 3u);
  EXPECT_TRUE(step->participants.empty());
  EXPECT_TRUE(step->span.empty());
}

TEST(JsonDecode, SetplayCommentIsNormalizedTheWayTheParserReadsIt) {
  const auto s = from_json<Setplay>(json::parse(R"({"name":"a","comment":"  near \t post  "})"));
  ASSERT_TRUE(s) << s.error().message;
  EXPECT_EQ(s->comment, "near post");
}

TEST(JsonDecode, SignedNonNegativeIntegersAreUnsigned) {
  json j = json::object();
  j["id"] = static_cast<int>(2);  // built in C++ rather than parsed: a signed integer
  const auto step = from_json<Step>(j);
  ASSERT_TRUE(step) << step.error().message;
  EXPECT_EQ(step->id, 2u);
}

TEST(JsonDecode, AFailureCarriesNoNode) {
  const auto step = from_json<Step>(json::parse(R"({"id": -1})"));
  ASSERT_FALSE(step);
  EXPECT_EQ(step.error().where, "/id");
  EXPECT_THROW((void)step.value(), std::bad_variant_access);
}

// ------------------------------------------------------------------------ diagnostics
TEST(JsonDiagnostic, CarriesLineAndColumnOfBothEnds) {
  const std::string text = "(setplay\n  :name é bad)";
  SourceMap map(text);
  Diagnostic d;
  d.severity = Severity::warning;
  d.code = "E201";
  d.message = "bad thing";
  d.span = {20, 23};  // "bad" on line 2, after a two-byte character
  EXPECT_EQ(to_json(d, map), json::parse(R"({"severity":"warning","code":"E201",
      "message":"bad thing","span":[20,23],"line":2,"column":11,"endLine":2,"endColumn":14})"));
  d.hint = "did you mean `good`?";
  d.severity = Severity::error;
  const json j = to_json(d, map);
  EXPECT_EQ(j.at("hint"), "did you mean `good`?");
  EXPECT_EQ(j.at("severity"), "error");
}

}  // namespace
}  // namespace setplay
