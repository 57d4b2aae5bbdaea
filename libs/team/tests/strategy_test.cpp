// The strategy file's decoder: the shipped files decode and encode back, and every error
// names the field (its JSON Pointer) it is about.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "setplay/team/strategy.hpp"

namespace setplay::team {
namespace {

std::string read_library(const std::string& name) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

const char* const kSmall = R"({
  "profile": "msl",
  "formations": {
    "two": {
      "positionings": [
        {"name": "striker",  "home": [ 1.0, 0.0], "region": {"min": [-7.0, -5.5], "max": [8.5, 5.5]}, "attraction": [0.6, 0.6]},
        {"name": "defender", "home": [-6.0, 0.0], "region": {"min": [-8.0, -3.0], "max": [-1.0, 3.0]}, "attraction": [0.3, 0.4]}
      ],
      "priority": ["striker", "defender"]
    },
    "one": {
      "positionings": [{"name": "keep", "home": [0, 0], "region": {"min": [0, 0], "max": [0, 0]}, "attraction": [0, 0]}],
      "priority": ["keep"]
    }
  },
  "our": "two",
  "opponents": "one"
})";

std::string replace(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  if (at != std::string::npos) text.replace(at, from.size(), to);
  return text;
}

TEST(StrategyFile, TheShippedFilesDecodeAndEncodeBackToTheSameStrategy) {
  for (const char* name : {"cambada_2008.strategy.json", "rcss2d_442.strategy.json"}) {
    const std::string text = read_library(name);
    ASSERT_FALSE(text.empty()) << name;
    const std::string_view profiles[] = {"rcss2d", "msl"};
    auto strategy = decode_strategy(text, profiles);
    ASSERT_TRUE(strategy.ok()) << name << ": " << strategy.error().message;
    auto again = decode_strategy(encode_strategy(*strategy));
    ASSERT_TRUE(again.ok()) << again.error().message;
    EXPECT_EQ(*again, *strategy);
  }
  auto cambada = decode_strategy(read_library("cambada_2008.strategy.json"));
  ASSERT_TRUE(cambada.ok());
  EXPECT_EQ(cambada->profile, "msl");
  EXPECT_EQ(cambada->our_formation().positionings.size(), 5u);
  EXPECT_EQ(cambada->our_formation().positionings[static_cast<std::size_t>(cambada->our_formation().priority[0])].name, "striker");
  auto four_four_two = decode_strategy(read_library("rcss2d_442.strategy.json"));
  ASSERT_TRUE(four_four_two.ok());
  EXPECT_EQ(four_four_two->our_formation().positionings.size(), 10u);
}

// docs/profiles.md: y points to the right of a player attacking +x. A positioning named
// for a side stands on it, home and region both.
TEST(StrategyFile, TheShippedFilesPutLeftAtNegativeYAndRightAtPositiveY) {
  for (const char* name : {"cambada_2008.strategy.json", "rcss2d_442.strategy.json"}) {
    auto strategy = decode_strategy(read_library(name));
    ASSERT_TRUE(strategy.ok()) << name;
    int sided = 0;
    for (const Formation& formation : strategy->formations)
      for (const Positioning& p : formation.positionings) {
        const bool left = p.name.find("left") != std::string::npos;
        const bool right = p.name.find("right") != std::string::npos;
        if (left == right) continue;
        ++sided;
        const double centre = (p.region.min.y + p.region.max.y) / 2;
        if (left) {
          EXPECT_LT(p.home.y, 0) << name << " " << p.name;
          EXPECT_LT(centre, 0) << name << " " << p.name << "'s region";
        } else {
          EXPECT_GT(p.home.y, 0) << name << " " << p.name;
          EXPECT_GT(centre, 0) << name << " " << p.name << "'s region";
        }
      }
    EXPECT_GE(sided, 2) << name;
  }
}

TEST(StrategyFile, DecodesFieldsAndDefaults) {
  auto s = decode_strategy(kSmall);
  ASSERT_TRUE(s.ok()) << s.error().message;
  ASSERT_EQ(s->formations.size(), 2u);
  EXPECT_EQ(s->formations[0].name, "two");  // the file's order
  EXPECT_EQ(s->our_formation().name, "two");
  EXPECT_EQ(s->opponent_formation().name, "one");
  EXPECT_EQ(s->our_formation().positionings[1].region.min, (Vec{-8.0, -3.0}));
  EXPECT_EQ(s->our_formation().positionings[1].attraction, (Vec{0.3, 0.4}));
  EXPECT_EQ(s->our_formation().priority, (std::vector<int>{0, 1}));
  EXPECT_EQ(s->timing.coach_period, 1.0);
  EXPECT_EQ(s->timing.backup_striker_after, 2.0);
  EXPECT_NE(s->find("one"), nullptr);
  EXPECT_EQ(s->find("three"), nullptr);
}

struct BadCase {
  std::string from, to;   // the change to kSmall
  std::string where;      // the JSON Pointer the failure names
  std::string message;    // a part of its message
};

TEST(StrategyFile, EveryErrorNamesTheField) {
  const std::vector<BadCase> cases = {
      {R"("attraction": [0.3, 0.4])", R"("attraction": [1.5, 0.4])", "/formations/two/positionings/1/attraction/0", "must be in [0, 1]"},
      {R"("attraction": [0.3, 0.4])", R"("attraction": [0.3, -0.1])", "/formations/two/positionings/1/attraction/1", "must be in [0, 1]"},
      {R"("attraction": [0.3, 0.4])", R"("attraction": [0.3])", "/formations/two/positionings/1/attraction", "expected [x, y]"},
      {R"("name": "defender")", R"("name": "striker")", "/formations/two/positionings/1/name", "repeats the name"},
      {R"(["striker", "defender"])", R"(["striker", "striker"])", "/formations/two/priority/1", "listed twice"},
      {R"(["striker", "defender"])", R"(["striker"])", "/formations/two/priority", "does not list `defender`"},
      {R"(["striker", "defender"])", R"(["striker", "goalie"])", "/formations/two/priority/1", "no positioning"},
      {R"("home": [-6.0, 0.0])", R"("home": [-6.0, "0"])", "/formations/two/positionings/1/home/1", "expected a number"},
      {R"("home": [-6.0, 0.0], )", "", "/formations/two/positionings/1/home", "missing"},
      {R"("max": [-1.0, 3.0])", R"("max": [-9.0, 3.0])", "/formations/two/positionings/1/region/min/0", "exceeds max x"},
      {R"("max": [-1.0, 3.0])", R"("max": [-1.0, 3.0], "mid": [0, 0])", "/formations/two/positionings/1/region/mid", "unknown field"},
      {R"("name": "keep", )", R"("name": "keep", "colour": 1, )", "/formations/one/positionings/0/colour", "unknown field"},
      {R"("positionings": [{"name": "keep", "home": [0, 0], "region": {"min": [0, 0], "max": [0, 0]}, "attraction": [0, 0]}],)",
       R"("positionings": [],)", "/formations/one/positionings", "at least one"},
      {R"("our": "two")", R"("our": "three")", "/our", "no formation"},
      {R"("opponents": "one")", R"("opponents": 1)", "/opponents", "expected a string"},
      {R"("profile": "msl",)", "", "/profile", "missing"},
      {R"("opponents": "one")", R"("opponents": "one", "timing": {"coachPeriod": 0})", "/timing/coachPeriod", "more than 0"},
      {R"("opponents": "one")", R"("opponents": "one", "timing": {"backupStriker": 2})", "/timing/backupStriker", "unknown field"},
      {R"("opponents": "one")", R"("opponents": "one", "our": "one")", "/our", "repeated key"},
      {R"("name": "keep", )", R"("name": "keep", "name": "again", )", "/formations/one/positionings/0/name", "repeated key"},
      {R"("formations": {)", R"("formations": {"a/b": 3, )", "/formations/a~1b", "expected an object"},
  };
  for (const BadCase& c : cases) {
    auto s = decode_strategy(replace(kSmall, c.from, c.to));
    ASSERT_FALSE(s.ok()) << c.where;
    EXPECT_EQ(s.error().where, c.where) << s.error().message;
    // The pointer is in where only; describe() puts it first.
    EXPECT_EQ(s.error().message.find(c.where), std::string::npos) << s.error().message;
    EXPECT_EQ(describe(s.error()).rfind(c.where + ": ", 0), 0u) << describe(s.error());
    EXPECT_NE(s.error().message.find(c.message), std::string::npos) << s.error().message;
  }
}

TEST(StrategyFile, RefusesAProfileOutsideTheGivenTableAndTextThatIsNoStrategy) {
  const std::string_view profiles[] = {"rcss2d", "msl"};
  auto unknown = decode_strategy(replace(kSmall, R"("msl")", R"("ssl")"), profiles);
  ASSERT_FALSE(unknown.ok());
  EXPECT_EQ(unknown.error().where, "/profile");
  EXPECT_NE(unknown.error().message.find("rcss2d, msl"), std::string::npos);

  auto syntax = decode_strategy("{\"profile\": ");
  ASSERT_FALSE(syntax.ok());
  EXPECT_EQ(syntax.error().where, "");
  EXPECT_EQ(syntax.error().message.rfind("not JSON: ", 0), 0u) << syntax.error().message;

  auto array = decode_strategy("[]");
  ASSERT_FALSE(array.ok());
  EXPECT_EQ(array.error().where, "");
  EXPECT_EQ(describe(array.error()), "expected an object");

  const std::string deep = std::string(100000, '[') + std::string(100000, ']');
  auto too_deep = decode_strategy(deep);
  ASSERT_FALSE(too_deep.ok());
  EXPECT_NE(too_deep.error().message.find("nested deeper"), std::string::npos);
}

}  // namespace
}  // namespace setplay::team
