// Strict decoding: every bad input names the JSON path of the offending field and says
// what was expected. One row per kind of mistake.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <string>

#include "setplay/core/json.hpp"

namespace setplay {
namespace {

using nlohmann::json;

struct ErrorRow {
  const char* name;
  const char* document;  // a whole Document as JSON text
  const char* path;
  const char* message_part;
};

void PrintTo(const ErrorRow& row, std::ostream* os) { *os << row.name; }

class JsonDecodeErrors : public testing::TestWithParam<ErrorRow> {};

TEST_P(JsonDecodeErrors, NamesThePathOfTheBadField) {
  const auto d = from_json<Document>(json::parse(GetParam().document));
  ASSERT_FALSE(d);
  const Failure& error = d.error();
  EXPECT_EQ(error.where, GetParam().path) << error.message;
  EXPECT_NE(error.message.find(GetParam().message_part), std::string::npos) << error.message;
}

#define STEP0 R"js({"id":0,"waitTime":1})js"

INSTANTIATE_TEST_SUITE_P(
    Rows, JsonDecodeErrors,
    testing::Values(
        ErrorRow{"document_not_object", "[]", "", "expected an object, got an array"},
        ErrorRow{"setplays_missing", "{}", "/setplays", "missing required field"},
        ErrorRow{"setplays_not_array", R"js({"setplays":{}})js", "/setplays", "expected an array"},
        // An empty document has no text form (E111): decoding and printing agree.
        ErrorRow{"setplays_empty", R"js({"setplays":[]})js", "/setplays", "a document holds at least one setplay"},
        ErrorRow{"setplays_empty_with_comments", R"js({"setplays":[],"trailingComments":[{"text":" a"}]})js",
                 "/setplays", "at least one setplay"},
        ErrorRow{"unknown_document_field", R"js({"setplays":[],"extra":1})js", "/extra",
                 "unknown field"},
        ErrorRow{"pointer_escapes_key", R"js({"setplays":[],"a/b~c":1})js", "/a~1b~0c",
                 "unknown field"},
        ErrorRow{"setplay_name_missing", R"js({"setplays":[{"steps":[]}]})js", "/setplays/0/name",
                 "missing required field"},
        ErrorRow{"setplay_name_not_identifier", R"js({"setplays":[{"name":"two words"}]})js",
                 "/setplays/0/name", "not a name"},
        ErrorRow{"setplay_unknown_field", R"js({"setplays":[{"name":"a","stepz":[]}]})js",
                 "/setplays/0/stepz", "unknown field"},
        ErrorRow{"invertible_not_bool", R"js({"setplays":[{"name":"a","invertible":"yes"}]})js",
                 "/setplays/0/invertible", "expected a boolean, got a string"},
        ErrorRow{"id_too_big", R"js({"setplays":[{"name":"a","id":4294967296}]})js",
                 "/setplays/0/id", "below 2^32"},
        ErrorRow{"wait_time_negative",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0},{"id":1},{"id":2,"waitTime":-3}]}]})js",
                 "/setplays/0/steps/2/waitTime", "expected an unsigned integer"},
        ErrorRow{"wait_time_fraction",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"waitTime":1.5}]}]})js",
                 "/setplays/0/steps/0/waitTime", "expected an unsigned integer"},
        ErrorRow{"step_id_missing", R"js({"setplays":[{"name":"a","steps":[{"waitTime":1}]}]})js",
                 "/setplays/0/steps/0/id", "missing required field"},
        ErrorRow{"comment_with_paren", R"js({"setplays":[{"name":"a","comment":"x)"}]})js",
                 "/setplays/0/comment", "must not contain `)`"},
        ErrorRow{"comment_with_nul", R"js({"setplays":[{"name":"a","comment":"x\u0000y"}]})js",
                 "/setplays/0/comment", "NUL"},
        ErrorRow{"line_comment_two_lines",
                 R"js({"setplays":[],"trailingComments":[{"text":"a\nb"}]})js",
                 "/trailingComments/0/text", "one line"},
        ErrorRow{"parameter_type_unknown",
                 R"js({"setplays":[{"name":"a","parameters":[{"name":"P","type":"string"}]}]})js",
                 "/setplays/0/parameters/0/type", "expected integer, decimal, region or point"},
        ErrorRow{"team_unknown", R"js({"setplays":[{"name":"a","players":[{"team":"ours","number":1}]}]})js",
                 "/setplays/0/players/0/team", "expected \"our\" or \"opp\""},
        ErrorRow{"player_number_missing",
                 R"js({"setplays":[{"name":"a","players":[{"team":"our"}]}]})js",
                 "/setplays/0/players/0/number", "missing required field"},
        ErrorRow{"role_and_team_mixed",
                 R"js({"setplays":[{"name":"a","players":[{"role":"r","team":"our"}]}]})js",
                 "/setplays/0/players/0/team", "unknown field"},
        ErrorRow{"span_wrong_shape", R"js({"setplays":[{"name":"a","span":[1]}]})js",
                 "/setplays/0/span", "expected [begin, end]"},
        ErrorRow{"span_backwards", R"js({"setplays":[{"name":"a","span":[5,2]}]})js",
                 "/setplays/0/span", "end lies before begin"},
        ErrorRow{"transition_kind_unknown",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"next"}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/kind", "expected \"nextStep\""},
        ErrorRow{"finish_with_next_step",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"finish","nextStep":1}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/nextStep", "unknown field"},
        ErrorRow{"next_step_missing_target",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"nextStep"}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/nextStep", "missing required field"},
        ErrorRow{"directive_kind_unknown",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"abort","directives":[{"kind":"maybe"}]}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/directives/0/kind", "expected \"do\" or \"dont\""},
        ErrorRow{"action_unknown",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"abort","directives":[{"kind":"do","actions":[{"action":"fly"}]}]}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/directives/0/actions/0/action",
                 "needs \"extension\": true"},
        ErrorRow{"extension_with_known_head",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"abort","directives":[{"kind":"do","actions":[{"action":"hold","extension":true}]}]}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/directives/0/actions/0/action",
                 "is a known action"},
        ErrorRow{"extension_false",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"abort","directives":[{"kind":"do","actions":[{"action":"hold","extension":false}]}]}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/directives/0/actions/0/extension",
                 "write true"},
        ErrorRow{"seq_member_bad",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"abort","directives":[{"kind":"do","actions":[{"action":"seq","actions":[{"action":"hold"},7]}]}]}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/directives/0/actions/0/actions/1",
                 "expected an object, got an integer"},
        ErrorRow{"object_unknown",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"abort","directives":[{"kind":"do","actions":[{"action":"attentionTo","objects":[{"object":"flag"}]}]}]}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/directives/0/actions/0/objects/0/object",
                 "unknown object"},
        ErrorRow{"condition_unknown", R"js({"setplays":[{"name":"a","abortCond":{"cond":"maybe"}}]})js",
                 "/setplays/0/abortCond/cond", "unknown condition"},
        ErrorRow{"compare_needs_op",
                 R"js({"setplays":[{"name":"a","abortCond":{"cond":"compare","subject":"time","value":3}}]})js",
                 "/setplays/0/abortCond/op", "missing required field"},
        ErrorRow{"compare_bad_op",
                 R"js({"setplays":[{"name":"a","abortCond":{"cond":"compare","subject":"time","op":"=<","value":3}}]})js",
                 "/setplays/0/abortCond/op", "expected one of < <= == != >= >"},
        ErrorRow{"compare_bad_subject",
                 R"js({"setplays":[{"name":"a","abortCond":{"cond":"compare","subject":"clock","op":"<","value":3}}]})js",
                 "/setplays/0/abortCond/subject", "expected time, our_goals"},
        ErrorRow{"compare_subject_as_head",
                 R"js({"setplays":[{"name":"a","abortCond":{"cond":"time","op":"<","value":3}}]})js",
                 "/setplays/0/abortCond/cond", "\"cond\": \"compare\""},
        ErrorRow{"compare_value_fraction",
                 R"js({"setplays":[{"name":"a","abortCond":{"cond":"compare","subject":"time","op":"<","value":3.5}}]})js",
                 "/setplays/0/abortCond/value", "expected an integer"},
        ErrorRow{"playm_needs_mode", R"js({"setplays":[{"name":"a","abortCond":{"cond":"playm"}}]})js",
                 "/setplays/0/abortCond/playMode", "missing required field"},
        ErrorRow{"nested_operand_bad",
                 R"js({"setplays":[{"name":"a","abortCond":{"cond":"not","operands":[{"cond":"and","operands":[{"cond":"true","min":-1}]}]}}]})js",
                 "/setplays/0/abortCond/operands/0/operands/0/min", "expected an unsigned integer"},
        ErrorRow{"point_kind_unknown",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"point","point":{"point":"xyz"}}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/point/point", "unknown point kind"},
        ErrorRow{"ball_with_coordinates",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"point","point":{"point":"ball","x":1}}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/point/x", "unknown field"},
        ErrorRow{"number_is_string",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"point","point":{"point":"xy","x":"1","y":2}}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/point/x",
                 "expected a number or {\"param\": NAME}"},
        ErrorRow{"number_param_not_identifier",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"point","point":{"point":"xy","x":{"param":"1x"},"y":2}}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/point/x/param", "starts like a number"},
        ErrorRow{"arith_bad_op",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"point","point":{"point":"arith","op":"%","lhs":{"point":"ball"},"rhs":{"point":"ball"}}}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/point/op", "expected one of + - * /"},
        ErrorRow{"arc_missing_radius",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"arc","center":{"point":"ball"},"radiusSmall":0,"angleBegin":0,"angleSpan":90}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/radiusLarge", "missing required field"},
        ErrorRow{"region_point_that_is_a_parameter",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"point","point":{"point":"param","name":"P"}}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/point", "{\"region\": \"param\""},
        ErrorRow{"region_kind_unknown",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"circle"}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/region", "unknown region kind"},
        ErrorRow{"rec_points_missing",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"rec"}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/points", "missing required field"},
        ErrorRow{"triang_point_bad",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"participants":[{"player":{"role":"r"},"at":{"region":"triang","points":[{"point":"ball"},{"point":"ball"},{}]}}]}]}]})js",
                 "/setplays/0/steps/0/participants/0/at/points/2/point", "missing required field"},
        ErrorRow{"lead_player_bad",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"leadPlayer":"cornerP"}]}]})js",
                 "/setplays/0/steps/0/leadPlayer", "expected an object, got a string"},
        ErrorRow{"action_type_not_token",
                 R"js({"setplays":[{"name":"a","steps":[{"id":0,"transitions":[{"kind":"abort","directives":[{"kind":"do","actions":[{"action":"bto","type":"very fast"}]}]}]}]}]})js",
                 "/setplays/0/steps/0/transitions/0/directives/0/actions/0/type",
                 "not a single word"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

// Argument rules per kind, the ones the parser enforces, so that a decoded node always
// prints as text that parses. Paths are relative to the node decoded.
struct ShapeErrorRow {
  const char* name;
  bool is_action;  // else a condition
  const char* node;
  const char* path;
  const char* message_part;
};

void PrintTo(const ShapeErrorRow& row, std::ostream* os) { *os << row.name; }

class JsonShapeErrors : public testing::TestWithParam<ShapeErrorRow> {};

TEST_P(JsonShapeErrors, RefusesArgumentsTheTextCannotCarry) {
  const json j = json::parse(GetParam().node);
  Failure error;
  if (GetParam().is_action) {
    const auto a = from_json<Action>(j);
    ASSERT_FALSE(a);
    error = a.error();
  } else {
    const auto c = from_json<Condition>(j);
    ASSERT_FALSE(c);
    error = c.error();
  }
  EXPECT_EQ(error.where, GetParam().path) << error.message;
  EXPECT_NE(error.message.find(GetParam().message_part), std::string::npos) << error.message;
}

#define ROLE_A R"js({"role":"a"})js"
#define BALL_REGION R"js({"region":"point","point":{"point":"ball"}})js"

INSTANTIATE_TEST_SUITE_P(
    Rows, JsonShapeErrors,
    testing::Values(
        ShapeErrorRow{"pos_without_region", true, R"js({"action":"pos"})js", "/region",
                      "`pos` needs `region`"},
        ShapeErrorRow{"hold_with_region", true, R"js({"action":"hold","region":)js" BALL_REGION "}",
                      "/region", "`hold` takes no `region`"},
        ShapeErrorRow{"bto_without_target", true, R"js({"action":"bto","type":"fast"})js", "",
                      "`bto` needs `region` or `players`"},
        ShapeErrorRow{"bto_with_both", true,
                      R"js({"action":"bto","players":[)js" ROLE_A R"js(],"region":)js" BALL_REGION "}",
                      "", "not several"},
        ShapeErrorRow{"pos_with_type", true, R"js({"action":"pos","type":"fast","region":)js" BALL_REGION "}",
                      "/type", "`pos` takes no `type`"},
        ShapeErrorRow{"mark_with_empty_players", true, R"js({"action":"mark","players":[]})js",
                      "/players", "`mark` needs `players`"},
        ShapeErrorRow{"attentionTo_without_target", true, R"js({"action":"attentionTo"})js", "",
                      "needs `objects` or `region`"},
        ShapeErrorRow{"htype_without_value", true, R"js({"action":"htype"})js", "/value",
                      "`htype` needs `value`"},
        ShapeErrorRow{"seq_with_region", true, R"js({"action":"seq","region":)js" BALL_REGION "}",
                      "/region", "`seq` takes no `region`"},
        ShapeErrorRow{"extension_with_both", true,
                      R"js({"action":"chip","extension":true,"players":[)js" ROLE_A
                      R"js(],"region":)js" BALL_REGION "}",
                      "", "not several"},
        ShapeErrorRow{"extension_named_list", true, R"js({"action":"list","extension":true})js",
                      "/action", "`list` cannot be"},
        ShapeErrorRow{"extension_type_alone", true,
                      R"js({"action":"chip","extension":true,"type":"high"})js", "/type",
                      "only with `region` or `players`"},
        ShapeErrorRow{"extension_with_value", true,
                      R"js({"action":"chip","extension":true,"value":1})js", "/value",
                      "`chip` takes no `value`"},
        ShapeErrorRow{"ppos_without_region", false, R"js({"cond":"ppos","players":[)js" ROLE_A "]}",
                      "/region", "`ppos` needs `region`"},
        ShapeErrorRow{"bowner_without_players", false, R"js({"cond":"bowner"})js", "/players",
                      "`bowner` needs `players`"},
        ShapeErrorRow{"true_with_players", false, R"js({"cond":"true","players":[)js" ROLE_A "]}",
                      "/players", "`true` takes no `players`"},
        ShapeErrorRow{"canPassPl_without_to", false,
                      R"js({"cond":"canPassPl","players":[)js" ROLE_A "]}", "/to",
                      "`canPassPl` needs `to`"},
        ShapeErrorRow{"canPassReg_with_to_players", false,
                      R"js({"cond":"canPassReg","players":[)js" ROLE_A R"js(],"to":[)js" ROLE_A
                      R"js(],"region":)js" BALL_REGION "}",
                      "/to", "`canPassReg` takes no `to`"},
        ShapeErrorRow{"not_with_two_operands", false,
                      R"js({"cond":"not","operands":[{"cond":"true"},{"cond":"false"}]})js",
                      "/operands", "exactly one operand"},
        ShapeErrorRow{"not_without_operand", false, R"js({"cond":"not"})js", "/operands",
                      "exactly one operand"},
        ShapeErrorRow{"op_on_non_compare", false, R"js({"cond":"true","op":"<"})js", "/op",
                      "`true` takes no `op`"},
        ShapeErrorRow{"compare_with_players", false,
                      R"js({"cond":"compare","subject":"time","op":"<","value":1,"players":[)js" ROLE_A "]}",
                      "/players", "takes no `players`"},
        ShapeErrorRow{"extension_condition_both", false,
                      R"js({"cond":"windy","extension":true,"players":[)js" ROLE_A
                      R"js(],"region":)js" BALL_REGION "}",
                      "", "not several"}),
    [](const auto& test_info) { return std::string(test_info.param.name); });

// Single-node decoders report paths relative to the node they were given.
TEST(JsonDecodeErrors, NodeDecoderPathsStartAtTheNode) {
  const auto point =
      from_json<Point>(json::parse(R"js({"point":"rel","x":1,"y":2,"origin":{"point":"var"}})js"));
  ASSERT_FALSE(point);
  EXPECT_EQ(point.error().where, "/origin/name");
  const auto condition = from_json<Condition>(json::parse(R"js({"cond":"bowner","players":[{"role":""}]})js"));
  ASSERT_FALSE(condition);
  EXPECT_EQ(condition.error().where, "/players/0/role");
}

}  // namespace
}  // namespace setplay
