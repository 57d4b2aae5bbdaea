// The condition shape table (vocabulary.hpp) drives the parser, the printer, the JSON
// decoder and the validator: every kind has a row, and a node built from its row alone
// goes text -> node and JSON -> node unchanged, with the row's keywords in the row's order.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <set>
#include <string>

#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay {
namespace {

PlayerRef role(std::string name) {
  PlayerRef p;
  p.role = std::move(name);
  return p;
}

Condition leaf(ConditionKind kind) {
  Condition c;
  c.kind = kind;
  c.name = std::string(condition_shape(kind).name);
  return c;
}

// A node with every argument of its row set (`with_optional`) or only the required ones.
Condition from_row(const ConditionShape& shape, bool with_optional) {
  Condition c;
  c.kind = shape.kind;
  c.name = shape.kind == ConditionKind::extension ? "teamCond" : std::string(shape.name);
  for (const ConditionParameter& p : shape.arguments()) {
    if (!p.required && !with_optional) continue;
    // The extension row allows players or region, not both; the type goes with players.
    if (shape.kind == ConditionKind::extension && p.argument == ConditionArgument::region) continue;
    switch (p.argument) {
      case ConditionArgument::players:
      case ConditionArgument::from: c.players = {role("kicker")}; break;
      case ConditionArgument::to_players: c.to_players = {role("receiver")}; break;
      case ConditionArgument::region:
      case ConditionArgument::to_region: {
        Region r;
        r.value = RegionNamed{"their_penalty_box"};
        c.region = Box<Region>(std::move(r));
        break;
      }
      case ConditionArgument::min: c.min = 1; break;
      case ConditionArgument::max: c.max = 2; break;
      case ConditionArgument::type: c.type = "fast"; break;
      case ConditionArgument::play_mode: c.play_mode = "play_on"; break;
      case ConditionArgument::operands:
        c.operands = {leaf(ConditionKind::true_), leaf(ConditionKind::false_)};
        break;
      case ConditionArgument::operand: c.operands = {leaf(ConditionKind::false_)}; break;
      case ConditionArgument::comparison:
        c.subject = "goal_diff";
        c.name = c.subject;
        c.op = CompareOp::ge;
        c.operand = -1;
        break;
    }
  }
  return c;
}

std::string in_setplay(const std::string& condition) {
  return "(setplay :name t :id 0 :players (list kicker receiver) :steps (seq (step :id 0 "
         ":waitTime 1 :abortTime 10 :participants (list kicker receiver) :condition " +
         condition + " :transitions (list (finish)))))";
}

ParseResult parse_condition(const std::string& condition) { return parse(in_setplay(condition)); }

std::vector<const ConditionShape*> every_row() {
  std::vector<const ConditionShape*> rows;
  for (const ConditionShape& shape : condition_shapes()) rows.push_back(&shape);
  rows.push_back(&condition_shape(ConditionKind::extension));
  return rows;
}

TEST(ConditionShapeTable, EveryKindHasOneRow) {
  for (int k = 0; k <= static_cast<int>(ConditionKind::extension); ++k) {
    const auto kind = static_cast<ConditionKind>(k);
    EXPECT_EQ(condition_shape(kind).kind, kind) << "kind " << k;
    int rows = 0;
    for (const ConditionShape& shape : condition_shapes()) rows += shape.kind == kind;
    EXPECT_EQ(rows, kind == ConditionKind::extension ? 0 : 1) << "kind " << k;
  }
}

TEST(ConditionShapeTable, ArgumentsAreDescribedInEnumOrder) {
  const auto infos = condition_arguments();
  ASSERT_EQ(infos.size(), kConditionArgumentCount);
  for (std::size_t i = 0; i < infos.size(); ++i) {
    EXPECT_EQ(static_cast<std::size_t>(infos[i].argument), i);
    EXPECT_FALSE(infos[i].json_key.empty());
    EXPECT_FALSE(infos[i].name.empty());
  }
  for (const ConditionShape* shape : every_row()) {
    std::set<ConditionArgument> seen;
    for (const ConditionParameter& p : shape->arguments())
      EXPECT_TRUE(seen.insert(p.argument).second) << shape->json_name();
  }
}

TEST(ConditionShapeTable, PrintWritesTheRowsKeywordsInOrderAndParsesBack) {
  for (const ConditionShape* shape : every_row()) {
    for (bool with_optional : {false, true}) {
      const Condition built = from_row(*shape, with_optional);
      const std::string text = print(built);
      std::size_t at = 0;
      for (const ConditionParameter& p : shape->arguments()) {
        const std::string_view keyword = condition_argument(p.argument).keyword;
        if (keyword.empty() || !has_argument(built, p.argument)) continue;
        const std::size_t found = text.find(" :" + std::string(keyword) + " ", at);
        ASSERT_NE(found, std::string::npos) << text << " lacks :" << keyword;
        at = found + 1;
      }
      const ParseResult parsed = parse_condition(text);
      ASSERT_FALSE(has_errors(parsed.diagnostics)) << text;
      ASSERT_EQ(parsed.document.setplays.size(), 1u);
      const auto& read = parsed.document.setplays[0].steps.at(0).condition;
      ASSERT_TRUE(read.has_value()) << text;
      EXPECT_EQ(*read, built) << text;
      EXPECT_EQ(print(*read), text);
    }
  }
}

TEST(ConditionShapeTable, TextWithoutARequiredKeywordArgumentIsRefused) {
  for (const ConditionShape* shape : every_row()) {
    for (const ConditionParameter& p : shape->arguments()) {
      const std::string_view keyword = condition_argument(p.argument).keyword;
      if (!p.required || keyword.empty()) continue;
      Condition c = from_row(*shape, false);
      switch (p.argument) {
        case ConditionArgument::players:
        case ConditionArgument::from: c.players.clear(); break;
        case ConditionArgument::to_players: c.to_players.clear(); break;
        default: c.region.reset(); break;
      }
      const ParseResult parsed = parse_condition(print(c));
      EXPECT_TRUE(has_errors(parsed.diagnostics)) << print(c);
    }
  }
}

TEST(ConditionShapeTable, JsonRoundTripCarriesTheRowsFieldsOnly) {
  for (const ConditionShape* shape : every_row()) {
    const Condition built = from_row(*shape, true);
    const nlohmann::json j = to_json(built);
    std::set<std::string> expected = {"cond", "span"};
    if (shape->kind == ConditionKind::extension) expected.insert("extension");
    for (const ConditionParameter& p : shape->arguments()) {
      if (!has_argument(built, p.argument)) continue;
      expected.insert(std::string(condition_argument(p.argument).json_key));
      if (p.argument == ConditionArgument::comparison) expected.insert({"op", "value"});
    }
    std::set<std::string> keys;
    for (const auto& [key, value] : j.items()) keys.insert(key);
    EXPECT_EQ(keys, expected) << j.dump();
    const auto decoded = from_json<Condition>(j);
    ASSERT_TRUE(decoded) << j.dump() << ": " << decoded.error().message;
    EXPECT_EQ(*decoded, built) << j.dump();
  }
}

TEST(ConditionShapeTable, JsonRefusesAFieldOutsideTheRowAndAMissingRequiredOne) {
  const nlohmann::json players = nlohmann::json::array({{{"role", "kicker"}}});
  for (const ConditionShape* shape : every_row()) {
    if (shape->kind == ConditionKind::extension) continue;
    const nlohmann::json j = to_json(from_row(*shape, false));
    for (const ConditionParameter& p : shape->arguments()) {
      const ConditionArgumentInfo& info = condition_argument(p.argument);
      if (!p.required || info.value == ArgumentValue::comparison) continue;
      nlohmann::json without = j;
      without.erase(std::string(info.json_key));
      EXPECT_FALSE(from_json<Condition>(without)) << without.dump();
    }
    if (!shape->takes(ConditionArgument::players) && !shape->takes(ConditionArgument::from)) {
      nlohmann::json extra = j;
      extra["players"] = players;
      EXPECT_FALSE(from_json<Condition>(extra)) << extra.dump();
    }
  }
}

TEST(ConditionShapeTable, SummariesFollowTheRows) {
  EXPECT_EQ(condition_summary(condition_shape(ConditionKind::ppos)),
            ":players L [:min N] [:max N] :region R");
  EXPECT_EQ(condition_summary(condition_shape(ConditionKind::canPassReg)), ":from L :to R");
  EXPECT_EQ(condition_summary(condition_shape(ConditionKind::playm)), "PLAY_MODE");
  // An extension takes :players or :region, not both: one group.
  EXPECT_EQ(condition_summary(condition_shape(ConditionKind::extension)),
            "[:players L | :region R] [:type T]");
  EXPECT_EQ(find_condition_json("compare")->kind, ConditionKind::compare);
  EXPECT_EQ(find_condition_json("time"), nullptr);  // JSON writes a comparison "compare"
}

}  // namespace
}  // namespace setplay
