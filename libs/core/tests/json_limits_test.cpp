// What no JSON input may do to the decoder: nest deeper than the documented bound (a
// stack overflow once), carry numbers that do not fit, or differ from the text on names.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

using nlohmann::json;

// `not` wrapped `levels` times around `(true)`: levels + 1 objects, built in place.
json nested_not(std::size_t levels) {
  json condition = {{"cond", "true"}};
  for (std::size_t i = 0; i < levels; ++i) {
    json outer = {{"cond", "not"}, {"operands", json::array()}};
    outer["operands"].push_back(std::move(condition));
    condition = std::move(outer);
  }
  return condition;
}

std::string operands_path(std::size_t levels) {
  std::string path;
  for (std::size_t i = 0; i < levels; ++i) path += "/operands/0";
  return path;
}

TEST(JsonLimits, TheObjectBoundIsTheTextParsersDepth) {
  EXPECT_EQ(kMaxJsonObjectDepth, ParseLimits{}.max_depth);
}

TEST(JsonLimits, ConditionsUpToTheBoundDecode) {
  const auto condition = from_json<Condition>(nested_not(kMaxJsonObjectDepth - 1));
  EXPECT_TRUE(condition) << condition.error().message;
}

TEST(JsonLimits, OneObjectPastTheBoundIsAPathedError) {
  const auto condition = from_json<Condition>(nested_not(kMaxJsonObjectDepth));
  ASSERT_FALSE(condition);
  EXPECT_EQ(condition.error().where, operands_path(kMaxJsonObjectDepth));
  EXPECT_NE(condition.error().message.find("nested deeper than 256"), std::string::npos)
      << condition.error().message;
}

// Was a stack overflow (SIGSEGV) at about 11,000 levels: the bound stops the descent.
TEST(JsonLimits, TwentyThousandLevelsInMemoryAreRefusedWithoutCrashing) {
  const auto condition = from_json<Condition>(nested_not(20000));
  ASSERT_FALSE(condition);
  EXPECT_EQ(condition.error().where, operands_path(kMaxJsonObjectDepth));
}

TEST(JsonLimits, ParseJsonTextRefusesDeepTextBeforeBuildingIt) {
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  const auto j = parse_json_text(deep);
  ASSERT_FALSE(j);
  EXPECT_NE(j.error().message.find("nested deeper than 514 levels"), std::string::npos)
      << j.error().message;
  std::string expected;
  for (std::size_t i = 0; i < kMaxJsonTextDepth; ++i) expected += "/0";
  EXPECT_EQ(j.error().where, expected);
}

TEST(JsonLimits, ParseJsonTextTakesExactlyTheBound) {
  const std::size_t n = kMaxJsonTextDepth;
  const auto at_bound = parse_json_text(std::string(n, '[') + std::string(n, ']'));
  EXPECT_TRUE(at_bound) << at_bound.error().message;
  EXPECT_FALSE(parse_json_text(std::string(n + 1, '[') + std::string(n + 1, ']')));
}

TEST(JsonLimits, ParseJsonTextNamesTheKeysOnTheWayDown) {
  const std::string text = R"({"a": {"b/c": [1, 2, )" + std::string(600, '[');
  const auto j = parse_json_text(text);
  ASSERT_FALSE(j);
  EXPECT_EQ(j.error().where.rfind("/a/b~1c/2/0/0", 0), 0u) << j.error().where.substr(0, 80);
}

TEST(JsonLimits, ParseJsonTextKeepsWhatNlohmannBuilds) {
  const std::string text = R"({"a": [1, -2, 3.5, "x", true, null, {"b": {}}, []], "a2": {"k": 18446744073709551615}})";
  const auto j = parse_json_text(text);
  ASSERT_TRUE(j) << j.error().message;
  EXPECT_EQ(*j, json::parse(text));
  const auto trailing = parse_json_text(R"({"a": 1} x)");
  ASSERT_FALSE(trailing);
  EXPECT_EQ(trailing.error().message.rfind("not valid JSON: parse error", 0), 0u)
      << trailing.error().message;
  EXPECT_FALSE(parse_json_text(""));
}

// nlohmann throws out_of_range (not parse_error) for these; they escaped as rc 134.
TEST(JsonLimits, NumbersThatFitNoDoubleNameTheirField) {
  const auto ball = parse_json_text(R"({"ball": {"x": 1e999, "y": 0}})");
  ASSERT_FALSE(ball);
  EXPECT_EQ(ball.error().where, "/ball/x");
  EXPECT_NE(ball.error().message.find("1e999"), std::string::npos) << ball.error().message;
  const auto points = parse_json_text(R"({"points": [0, -1e400]})");
  ASSERT_FALSE(points);
  EXPECT_EQ(points.error().where, "/points/1");
}

TEST(JsonLimits, IntegersBeyondSixtyFourBitsAreTooLargeNotFractions) {
  const auto j = parse_json_text(R"({"id": 0, "waitTime": 99999999999999999999})");
  ASSERT_TRUE(j);
  const auto step = from_json<Step>(*j);
  ASSERT_FALSE(step);
  EXPECT_EQ(step.error().where, "/waitTime");
  EXPECT_NE(step.error().message.find("larger"), std::string::npos) << step.error().message;
  const auto compare =
      from_json<Condition>(json{{"cond", "compare"}, {"subject", "time"}, {"op", "<"}, {"value", -1e30}});
  ASSERT_FALSE(compare);
  EXPECT_EQ(compare.error().where, "/value");
  EXPECT_NE(compare.error().message.find("out of range"), std::string::npos) << compare.error().message;
}

TEST(JsonLimits, NonFiniteNumbersInATreeAreRefused) {
  for (double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    const auto p = from_json<Point>(json{{"point", "xy"}, {"x", 1}, {"y", bad}});
    ASSERT_FALSE(p);
    EXPECT_EQ(p.error().where, "/y");
    EXPECT_NE(p.error().message.find("finite"), std::string::npos) << p.error().message;
  }
}

// D2: the path of a deep error is exact (it is built from the chain only when needed).
TEST(JsonLimits, ThePathOfADeepErrorIsExact) {
  json condition = nested_not(200);
  json* innermost = &condition;
  for (int i = 0; i < 200; ++i) innermost = &(*innermost)["operands"][0];
  (*innermost)["cond"] = "maybe";
  const auto c = from_json<Condition>(condition);
  ASSERT_FALSE(c);
  EXPECT_EQ(c.error().where, operands_path(200) + "/cond");
}

// D9: the decoder takes every name the parser takes.
TEST(JsonNames, RolesTheParserAcceptsDecode) {
  for (const char* name : {"3x", "-", "_", "9", "-5", "a-b_c", "2nd_striker"}) {
    const auto player = from_json<PlayerRef>(json{{"role", name}});
    ASSERT_TRUE(player) << name << ": " << player.error().message;
    EXPECT_EQ(player->role, name);
  }
  EXPECT_FALSE(from_json<PlayerRef>(json{{"role", "two words"}}));
  EXPECT_FALSE(from_json<PlayerRef>(json{{"role", "a.b"}}));
}

// Where a number may stand, a name that starts like one would read back as a number.
TEST(JsonNames, ParameterReferencesMustNotStartLikeANumber) {
  const auto numeric = from_json<Point>(json{{"point", "xy"}, {"x", {{"param", "3x"}}}, {"y", 0}});
  ASSERT_FALSE(numeric);
  EXPECT_EQ(numeric.error().where, "/x/param");
  EXPECT_FALSE(from_json<Point>(json{{"point", "param"}, {"name", "-1a"}}));
  const auto dash = from_json<Point>(json{{"point", "param"}, {"name", "-a"}});
  EXPECT_TRUE(dash) << dash.error().message;
  EXPECT_FALSE(from_json<Region>(json{{"region", "param"}, {"name", "7"}}));
  const auto named = from_json<Region>(json{{"region", "named"}, {"name", "7"}});
  EXPECT_TRUE(named) << named.error().message;
}

TEST(JsonNames, TextToJsonToTextKeepsARoleThatStartsWithADigit) {
  const std::string text =
      "(setplay :name a :players (list 3x) :steps (seq (step :id 0 :participants (list 3x) "
      ":leadPlayer 3x :transitions (list (finish)))))";
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  const auto decoded = from_json<Document>(to_json(parsed.document));
  ASSERT_TRUE(decoded) << describe(decoded.error());
  const Document& back = *decoded;
  EXPECT_TRUE(back == parsed.document);
  const std::string printed = print(back);
  EXPECT_TRUE(reads_back(back, printed)) << printed;
}

}  // namespace
}  // namespace setplay
