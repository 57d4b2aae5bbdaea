// What no JSON input may do to the decoder: nest deeper than the documented bound (a
// stack overflow once), carry numbers that do not fit, or differ from the text on names.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <limits>
#include <string>

#include "setplay/json.hpp"
#include "setplay/setplay.hpp"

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
  Condition condition;
  JsonDecodeError error;
  EXPECT_TRUE(from_json(nested_not(kMaxJsonObjectDepth - 1), condition, error)) << error.message;
}

TEST(JsonLimits, OneObjectPastTheBoundIsAPathedError) {
  Condition condition;
  JsonDecodeError error;
  ASSERT_FALSE(from_json(nested_not(kMaxJsonObjectDepth), condition, error));
  EXPECT_EQ(error.path, operands_path(kMaxJsonObjectDepth));
  EXPECT_NE(error.message.find("nested deeper than 256"), std::string::npos) << error.message;
}

// Was a stack overflow (SIGSEGV) at about 11,000 levels: the bound stops the descent.
TEST(JsonLimits, TwentyThousandLevelsInMemoryAreRefusedWithoutCrashing) {
  Condition condition;
  JsonDecodeError error;
  EXPECT_FALSE(from_json(nested_not(20000), condition, error));
  EXPECT_EQ(error.path, operands_path(kMaxJsonObjectDepth));
}

TEST(JsonLimits, ParseJsonTextRefusesDeepTextBeforeBuildingIt) {
  json j;
  JsonDecodeError error;
  const std::string deep = std::string(20000, '[') + std::string(20000, ']');
  ASSERT_FALSE(parse_json_text(deep, j, error));
  EXPECT_NE(error.message.find("nested deeper than 514 levels"), std::string::npos) << error.message;
  std::string expected;
  for (std::size_t i = 0; i < kMaxJsonTextDepth; ++i) expected += "/0";
  EXPECT_EQ(error.path, expected);
}

TEST(JsonLimits, ParseJsonTextTakesExactlyTheBound) {
  json j;
  JsonDecodeError error;
  const std::size_t n = kMaxJsonTextDepth;
  EXPECT_TRUE(parse_json_text(std::string(n, '[') + std::string(n, ']'), j, error)) << error.message;
  EXPECT_FALSE(parse_json_text(std::string(n + 1, '[') + std::string(n + 1, ']'), j, error));
}

TEST(JsonLimits, ParseJsonTextNamesTheKeysOnTheWayDown) {
  json j;
  JsonDecodeError error;
  const std::string text = R"({"a": {"b/c": [1, 2, )" + std::string(600, '[');
  ASSERT_FALSE(parse_json_text(text, j, error));
  EXPECT_EQ(error.path.rfind("/a/b~1c/2/0/0", 0), 0u) << error.path.substr(0, 80);
}

TEST(JsonLimits, ParseJsonTextKeepsWhatNlohmannBuilds) {
  const std::string text = R"({"a": [1, -2, 3.5, "x", true, null, {"b": {}}, []], "a2": {"k": 18446744073709551615}})";
  json j;
  JsonDecodeError error;
  ASSERT_TRUE(parse_json_text(text, j, error)) << error.message;
  EXPECT_EQ(j, json::parse(text));
  EXPECT_FALSE(parse_json_text(R"({"a": 1} x)", j, error));
  EXPECT_EQ(error.message.rfind("not valid JSON: parse error", 0), 0u) << error.message;
  EXPECT_FALSE(parse_json_text("", j, error));
}

// nlohmann throws out_of_range (not parse_error) for these; they escaped as rc 134.
TEST(JsonLimits, NumbersThatFitNoDoubleNameTheirField) {
  json j;
  JsonDecodeError error;
  ASSERT_FALSE(parse_json_text(R"({"ball": {"x": 1e999, "y": 0}})", j, error));
  EXPECT_EQ(error.path, "/ball/x");
  EXPECT_NE(error.message.find("1e999"), std::string::npos) << error.message;
  ASSERT_FALSE(parse_json_text(R"({"points": [0, -1e400]})", j, error));
  EXPECT_EQ(error.path, "/points/1");
}

TEST(JsonLimits, IntegersBeyondSixtyFourBitsAreTooLargeNotFractions) {
  json j;
  JsonDecodeError error;
  ASSERT_TRUE(parse_json_text(R"({"id": 0, "waitTime": 99999999999999999999})", j, error));
  Step step;
  ASSERT_FALSE(from_json(j, step, error));
  EXPECT_EQ(error.path, "/waitTime");
  EXPECT_NE(error.message.find("larger"), std::string::npos) << error.message;
  Condition compare;
  ASSERT_FALSE(from_json(json{{"cond", "compare"}, {"subject", "time"}, {"op", "<"}, {"value", -1e30}},
                         compare, error));
  EXPECT_EQ(error.path, "/value");
  EXPECT_NE(error.message.find("out of range"), std::string::npos) << error.message;
}

TEST(JsonLimits, NonFiniteNumbersInATreeAreRefused) {
  for (double bad : {std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity(),
                     std::numeric_limits<double>::quiet_NaN()}) {
    const json point = {{"point", "xy"}, {"x", 1}, {"y", bad}};
    Point p;
    JsonDecodeError error;
    ASSERT_FALSE(from_json(point, p, error));
    EXPECT_EQ(error.path, "/y");
    EXPECT_NE(error.message.find("finite"), std::string::npos) << error.message;
  }
}

// D2: the path of a deep error is exact (it is built from the chain only when needed).
TEST(JsonLimits, ThePathOfADeepErrorIsExact) {
  json condition = nested_not(200);
  json* innermost = &condition;
  for (int i = 0; i < 200; ++i) innermost = &(*innermost)["operands"][0];
  (*innermost)["cond"] = "maybe";
  Condition c;
  JsonDecodeError error;
  ASSERT_FALSE(from_json(condition, c, error));
  EXPECT_EQ(error.path, operands_path(200) + "/cond");
}

// D9: the decoder takes every name the parser takes.
TEST(JsonNames, RolesTheParserAcceptsDecode) {
  for (const char* name : {"3x", "-", "_", "9", "-5", "a-b_c", "2nd_striker"}) {
    PlayerRef player;
    JsonDecodeError error;
    EXPECT_TRUE(from_json(json{{"role", name}}, player, error)) << name << ": " << error.message;
    EXPECT_EQ(player.role, name);
  }
  PlayerRef player;
  JsonDecodeError error;
  EXPECT_FALSE(from_json(json{{"role", "two words"}}, player, error));
  EXPECT_FALSE(from_json(json{{"role", "a.b"}}, player, error));
}

// Where a number may stand, a name that starts like one would read back as a number.
TEST(JsonNames, ParameterReferencesMustNotStartLikeANumber) {
  JsonDecodeError error;
  Point point;
  EXPECT_FALSE(from_json(json{{"point", "xy"}, {"x", {{"param", "3x"}}}, {"y", 0}}, point, error));
  EXPECT_EQ(error.path, "/x/param");
  EXPECT_FALSE(from_json(json{{"point", "param"}, {"name", "-1a"}}, point, error));
  EXPECT_TRUE(from_json(json{{"point", "param"}, {"name", "-a"}}, point, error)) << error.message;
  Region region;
  EXPECT_FALSE(from_json(json{{"region", "param"}, {"name", "7"}}, region, error));
  EXPECT_TRUE(from_json(json{{"region", "named"}, {"name", "7"}}, region, error)) << error.message;
}

TEST(JsonNames, TextToJsonToTextKeepsARoleThatStartsWithADigit) {
  const std::string text =
      "(setplay :name a :players (list 3x) :steps (seq (step :id 0 :participants (list 3x) "
      ":leadPlayer 3x :transitions (list (finish)))))";
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  Document back;
  JsonDecodeError error;
  ASSERT_TRUE(from_json(to_json(parsed.document), back, error)) << error.path << ": " << error.message;
  EXPECT_TRUE(back == parsed.document);
  const std::string printed = print(back);
  EXPECT_TRUE(reads_back(back, printed)) << printed;
}

}  // namespace
}  // namespace setplay
