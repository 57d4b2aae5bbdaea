// New nodes (new_node.hpp) and the edit engine's newNode: every kind's new node has what
// its row requires, decodes as strictly as a file, and reads back from its text.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <string>

#include "setplay/core/edit.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/new_node.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay {
namespace {

const std::string kText =
    "(setplay :name demo :invertible false\n"
    "  :players (list (playerRole :roleName kicker) (playerRole :roleName receiver))\n"
    "  :steps (seq\n"
    "    (step :id 0 :waitTime 5 :abortTime 50\n"
    "      :participants (list (at kicker (pt :x 1 :y 2)) (at receiver (pt :x 9 :y 2)))\n"
    "      :condition (playm ko_our)\n"
    "      :leadPlayer kicker\n"
    "      :transitions (list\n"
    "        (finish :condition (canPassPl :from kicker :to receiver)\n"
    "          :directives (list (do :players kicker :actions (bto :players receiver))))))))\n";

Setplay demo() { return parse(kText).document.setplays.at(0); }

TEST(NewNode, EveryActionHasWhatItsRowRequiresAndDecodes) {
  for (const ActionShape& shape : action_shapes()) {
    const auto action = new_action(shape.name, demo());
    ASSERT_TRUE(action) << shape.name;
    EXPECT_EQ(action->kind, shape.kind);
    bool either_given = false, has_either = false;
    for (const ActionParameter& p : shape.arguments()) {
      if (!p.required) continue;
      if (p.either) {
        has_either = true;
        either_given = either_given || has_argument(*action, p.argument);
      } else {
        EXPECT_TRUE(has_argument(*action, p.argument)) << shape.name << " " << action_argument(p.argument).name;
      }
    }
    if (has_either) {
      EXPECT_TRUE(either_given) << shape.name;
    }
    EXPECT_TRUE(from_json<Action>(to_json(*action))) << shape.name << ": " << to_json(*action).dump();
  }
}

TEST(NewNode, ActionsTakeThePlayersFirstRoleAndTheBall) {
  const auto bto = new_action("bto", demo());
  ASSERT_EQ(bto->players.size(), 1u);
  EXPECT_EQ(bto->players[0].role, "kicker");  // a player before a region
  EXPECT_FALSE(bto->region);
  EXPECT_EQ(print(*new_action("attentionTo", demo())), "(attentionTo :object (ball))");
  EXPECT_EQ(print(*new_action("pos", demo())), "(pos :region (pt :x 0 :y 0))");
  EXPECT_EQ(print(*new_action("htype", demo())), "(htype 0)");
  EXPECT_EQ(print(*new_action("seq", demo())), "(seq (hold))");
  EXPECT_EQ(print(*new_action("moveToOffSideLine", demo())), "(moveToOffSideLine :y 0)");
  EXPECT_EQ(print(*new_action("hold", demo())), "(hold)");
  EXPECT_EQ(print(*new_action("mark", Setplay{})), "(mark :players (list (player :team our :number 1)))");
  EXPECT_FALSE(new_action("passTo", demo()));
}

TEST(NewNode, EveryConditionDecodes) {
  for (const ConditionShape& shape : condition_shapes()) {
    const auto condition = new_condition(shape.json_name(), demo());
    ASSERT_TRUE(condition) << shape.json_name();
    EXPECT_EQ(condition->kind, shape.kind);
    EXPECT_TRUE(from_json<Condition>(to_json(*condition))) << to_json(*condition).dump();
  }
}

TEST(NewNode, ConditionsFillTheirRequiredArguments) {
  EXPECT_EQ(print(*new_condition("canPassPl", demo())), "(canPassPl :from (list kicker) :to (list receiver))");
  EXPECT_EQ(print(*new_condition("playm", demo())), "(playm play_on)");
  EXPECT_EQ(print(*new_condition("and", demo())), "(and (true) (true))");
  EXPECT_EQ(print(*new_condition("not", demo())), "(not (true))");
  EXPECT_EQ(print(*new_condition("compare", demo())), "(time > 0)");
  EXPECT_EQ(print(*new_condition("bpos", demo())), "(bpos :region (regNamed :name field))");
  EXPECT_EQ(print(*new_condition("teamCond", demo())), "(teamCond)");
  EXPECT_FALSE(new_condition("time", demo()));  // a comparison's subject, not a head
  EXPECT_FALSE(new_condition("not a name", demo()));
}

std::uint32_t offset_of(const std::string& text) { return static_cast<std::uint32_t>(kText.find(text)); }

TEST(EditEngine, NewNodeReplacesTheNodeWithANewOneOfTheKind) {
  const auto r = edit::apply(kText, edit::NewNode{0, offset_of("(bto"), edit::NewNodeKind::action, "shoot"});
  ASSERT_TRUE(r) << r.error().message;
  EXPECT_EQ(r->document.setplays[0].steps[0].transitions[0].directives[0].actions[0].kind, ActionKind::shoot);
  const auto c = edit::apply(kText, edit::NewNode{0, offset_of("(playm"), edit::NewNodeKind::condition, "bowner"});
  ASSERT_TRUE(c) << c.error().message;
  EXPECT_NE(edit::apply_patch(kText, c->patch).find(":condition (bowner :players (list kicker))"), std::string::npos);
}

// The engine checks that the new text reads back as the edited model: every kind's new
// node does, in an action's place and in a step condition's.
TEST(EditEngine, NewNodeOfEveryKindReadsBack) {
  for (const ActionShape& shape : action_shapes()) {
    const auto r = edit::apply(kText, edit::NewNode{0, offset_of("(bto"), edit::NewNodeKind::action, std::string(shape.name)});
    EXPECT_TRUE(r) << shape.name << ": " << r.error().message;
  }
  for (const ConditionShape& shape : condition_shapes()) {
    const std::string name(shape.json_name());
    const auto r = edit::apply(kText, edit::NewNode{0, offset_of("(playm"), edit::NewNodeKind::condition, name});
    EXPECT_TRUE(r) << name << ": " << r.error().message;
  }
}

TEST(EditEngine, NewNodeAppendsAnActionToTheDirective) {
  const auto r = edit::apply(kText, edit::NewNode{0, offset_of("(do "), edit::NewNodeKind::action, "hold", true});
  ASSERT_TRUE(r) << r.error().message;
  const auto& actions = r->document.setplays[0].steps[0].transitions[0].directives[0].actions;
  ASSERT_EQ(actions.size(), 2u);
  EXPECT_EQ(actions[1].kind, ActionKind::hold);
}

TEST(EditEngine, NewNodeRefusesWhatItCannotMake) {
  EXPECT_EQ(edit::apply(kText, edit::NewNode{0, offset_of("(bto"), edit::NewNodeKind::action, "passTo"}).error().message,
            "no action is written `passTo`");
  EXPECT_EQ(edit::apply(kText, edit::NewNode{0, 3, edit::NewNodeKind::action, "hold", true}).error().message,
            "no directive starts at byte 3 of setplay `demo`");
  EXPECT_FALSE(edit::apply(kText, edit::NewNode{0, offset_of("(playm"), edit::NewNodeKind::condition, "and", true}));
}

}  // namespace
}  // namespace setplay
