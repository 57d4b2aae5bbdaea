// The vocabulary tables: every play mode, action and condition known once, and every
// profile's named regions shaped as docs/profiles.md says.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>

#include "setplay/core/vocabulary.hpp"

namespace setplay {
namespace {

// ------------------------------------------------------------------------ play modes
TEST(PlayModes, EveryRcssModeIsKnown) {
  const char* modes[] = {"bko",          "time_over",     "play_on",       "ko_our",
                         "ko_our_after", "ko_opp",        "ko_opp_after",  "ki_our",
                         "ki_our_after", "ki_opp",        "ki_opp_after",  "fk_our",
                         "fk_our_after", "fk_opp",        "fk_opp_after",  "ifk_our",
                         "ifk_our_after", "ifk_opp",      "ifk_opp_after", "ck_our",
                         "ck_our_after", "ck_opp",        "ck_opp_after",  "gk_our",
                         "gk_our_after", "gk_opp",        "gk_opp_after",  "gc_our",
                         "gc_opp",       "ag_our",        "ag_opp"};
  for (const char* mode : modes) EXPECT_TRUE(is_play_mode(mode)) << mode;
  EXPECT_EQ(play_modes().size(), std::size(modes));
}

TEST(PlayModes, UnknownAndNearMissesAreRejected) {
  for (const char* mode : {"", "ck", "CK_OUR", "ck_our ", "corner", "play-on"})
    EXPECT_FALSE(is_play_mode(mode)) << mode;
}

TEST(PlayModes, NoDuplicates) {
  std::set<std::string_view> seen(play_modes().begin(), play_modes().end());
  EXPECT_EQ(seen.size(), play_modes().size());
}

// ---------------------------------------------------------------------------- actions
TEST(ActionShapes, EveryKindButExtensionHasExactlyOneShape) {
  for (int k = 0; k < static_cast<int>(ActionKind::extension); ++k) {
    const auto kind = static_cast<ActionKind>(k);
    int count = 0;
    for (const ActionShape& shape : action_shapes()) count += shape.kind == kind;
    EXPECT_EQ(count, 1) << "kind " << k;
    const ActionShape& shape = action_shape(kind);
    EXPECT_EQ(shape.kind, kind);
    ASSERT_NE(find_action(shape.name), nullptr) << shape.name;
    EXPECT_EQ(find_action(shape.name)->kind, kind);
  }
  EXPECT_EQ(action_shapes().size(), static_cast<std::size_t>(ActionKind::extension));
  EXPECT_EQ(action_shape(ActionKind::extension).kind, ActionKind::extension);
}

struct ActionRow {
  const char* name;
  const char* summary;
  bool takes_type;
  bool with_ball;
};

class ActionShapeRows : public ::testing::TestWithParam<ActionRow> {};

TEST_P(ActionShapeRows, MatchesTheLanguage) {
  const ActionRow& row = GetParam();
  const ActionShape* shape = find_action(row.name);
  ASSERT_NE(shape, nullptr);
  EXPECT_EQ(action_summary(*shape), row.summary);
  EXPECT_EQ(shape->takes(ActionArgument::type), row.takes_type);
  EXPECT_EQ(shape->with_ball, row.with_ball);
}

INSTANTIATE_TEST_SUITE_P(
    All, ActionShapeRows,
    ::testing::Values(ActionRow{"pos", ":region R", false, false},
                      ActionRow{"bto", ":region R | :players L [:type T]", true, true},
                      ActionRow{"mark", ":players L", false, false},
                      ActionRow{"markl", ":region R | :players L", false, false},
                      ActionRow{"markGoal", "", false, false},
                      ActionRow{"oline", ":region R", false, false},
                      ActionRow{"clear", ":region R", false, true},
                      ActionRow{"hold", "", false, true},
                      ActionRow{"dribble", ":region R", false, true},
                      ActionRow{"shoot", "", false, true},
                      ActionRow{"tackle", ":players L", false, false},
                      ActionRow{"intercept", "", false, false},
                      ActionRow{"receiveBall", "", false, false},
                      ActionRow{"stop", "", false, false},
                      ActionRow{"attentionTo", ":object O | :region R", false, false},
                      ActionRow{"htype", "N", false, false},
                      ActionRow{"seq", "A A ...", false, false},
                      ActionRow{"moveToOffSideLine", ":y D", false, false}));

TEST(ActionShapes, TheExtensionTakesAtMostRegionOrPlayersAndAType) {
  EXPECT_EQ(action_summary(action_shape(ActionKind::extension)), "[:region R | :players L] [:type T]");
}

// Each argument row is in the enum's order, and an argument that fills the same model
// field as another says so by sharing its JSON key.
TEST(ActionArguments, RowsAreInOrderAndKeysNameTheModelField) {
  ASSERT_EQ(action_arguments().size(), kActionArgumentCount);
  for (std::size_t i = 0; i < kActionArgumentCount; ++i)
    EXPECT_EQ(static_cast<std::size_t>(action_arguments()[i].argument), i);
  EXPECT_EQ(action_argument(ActionArgument::y).json_key, action_argument(ActionArgument::value).json_key);
  EXPECT_EQ(action_argument(ActionArgument::objects).keyword, "object");
}

TEST(ActionArguments, HasArgumentReadsTheFieldEachRowNames) {
  Action a;
  for (const ActionArgumentInfo& info : action_arguments()) EXPECT_FALSE(has_argument(a, info.argument));
  a.value = Number{1, {}};
  EXPECT_TRUE(has_argument(a, ActionArgument::y));
  EXPECT_TRUE(has_argument(a, ActionArgument::value));
  EXPECT_FALSE(has_argument(a, ActionArgument::region));
  a.objects.push_back(AttentionObject{});
  EXPECT_TRUE(has_argument(a, ActionArgument::objects));
}

TEST(ActionShapes, UnknownNamesAreNotFound) {
  EXPECT_EQ(find_action("passTo"), nullptr);
  EXPECT_EQ(find_action("BTO"), nullptr);
  EXPECT_EQ(find_action(""), nullptr);
}

// ------------------------------------------------------------------------- conditions
TEST(ConditionShapes, EveryKindButExtensionHasOneShape) {
  for (int k = 0; k < static_cast<int>(ConditionKind::extension); ++k) {
    const auto kind = static_cast<ConditionKind>(k);
    int count = 0;
    for (const ConditionShape& shape : condition_shapes()) count += shape.kind == kind;
    EXPECT_EQ(count, 1) << "kind " << k;
    EXPECT_EQ(condition_shape(kind).kind, kind);
  }
}

TEST(ConditionShapes, NamesFindTheirKind) {
  const std::pair<const char*, ConditionKind> rows[] = {
      {"true", ConditionKind::true_},       {"false", ConditionKind::false_},
      {"ppos", ConditionKind::ppos},        {"bpos", ConditionKind::bpos},
      {"bowner", ConditionKind::bowner},    {"playm", ConditionKind::playm},
      {"canShoot", ConditionKind::canShoot}, {"canPassPl", ConditionKind::canPassPl},
      {"canPassReg", ConditionKind::canPassReg}, {"and", ConditionKind::and_},
      {"or", ConditionKind::or_},           {"not", ConditionKind::not_},
      {"nearOffsideLine", ConditionKind::nearOffsideLine},
      {"time", ConditionKind::compare},     {"goal_diff", ConditionKind::compare}};
  for (const auto& [name, kind] : rows) {
    const ConditionShape* shape = find_condition(name);
    ASSERT_NE(shape, nullptr) << name;
    EXPECT_EQ(shape->kind, kind) << name;
  }
  EXPECT_EQ(find_condition(""), nullptr);
  EXPECT_EQ(find_condition("canpass"), nullptr);
}

TEST(Compare, SubjectsAndOperatorsRoundTrip) {
  EXPECT_EQ(compare_subjects().size(), 4u);
  for (CompareOp op : {CompareOp::lt, CompareOp::le, CompareOp::eq, CompareOp::ne, CompareOp::ge,
                       CompareOp::gt}) {
    const auto parsed = parse_compare_op(compare_op_text(op));
    ASSERT_TRUE(parsed.has_value());
    EXPECT_EQ(*parsed, op);
  }
  EXPECT_EQ(compare_op_text(CompareOp::le), "<=");
  EXPECT_FALSE(parse_compare_op("=").has_value());
  EXPECT_FALSE(parse_compare_op("<>").has_value());
}

TEST(PassTypesAndParams, Names) {
  ASSERT_EQ(pass_types().size(), 3u);
  EXPECT_EQ(pass_types()[0], "normal");
  EXPECT_EQ(pass_types()[1], "fast");
  EXPECT_EQ(pass_types()[2], "slow");
  EXPECT_EQ(param_type_name(ParamType::integer), "integer");
  EXPECT_EQ(param_type_name(ParamType::decimal), "decimal");
  EXPECT_EQ(param_type_name(ParamType::region), "region");
  EXPECT_EQ(param_type_name(ParamType::point), "point");
}

}  // namespace
}  // namespace setplay

// Every play mode's side and kick come from the table, as its name spells them; a name the
// table does not know is nobody's (rcssserver's own names, "").
TEST(PlayModeTable, SideAndAfterAreThoseItsNameSpells) {
  for (std::string_view mode : setplay::play_modes()) {
    SCOPED_TRACE(std::string(mode));
    const setplay::PlayModeInfo info = setplay::play_mode_info(mode);
    EXPECT_EQ(info.name, mode);
    EXPECT_EQ(info.after, mode.ends_with("_after"));
    const bool ours = mode.find("_our") != std::string_view::npos, theirs = mode.find("_opp") != std::string_view::npos;
    EXPECT_EQ(info.side, ours ? setplay::ModeSide::our : theirs ? setplay::ModeSide::opp : setplay::ModeSide::none);
    EXPECT_EQ(setplay::is_restart_of(mode, setplay::ModeSide::our), ours && !info.after);
  }
  EXPECT_EQ(setplay::play_mode_info("corner_kick_l").side, setplay::ModeSide::none);
  EXPECT_EQ(setplay::play_mode_info("").side, setplay::ModeSide::none);
  EXPECT_EQ(setplay::play_mode_info("play_on").side, setplay::ModeSide::none);
}
