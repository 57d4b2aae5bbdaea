// Strategy-side edits: the exact patch on a hand-laid-out text, the rest byte for byte,
// undo byte for byte, and refusals that name the field.
#include "setplay/team/strategy_edit.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "setplay/team/strategy.hpp"

namespace setplay::team {
namespace {

const std::string kStrategy =
    "{\n"
    "  \"profile\": \"msl\",\n"
    "  \"formations\": {\n"
    "    \"f\": {\n"
    "      \"positionings\": [\n"
    "        {\"name\": \"a\", \"home\": [ 1.0,  0.0], \"region\": {\"min\": [-7.0, -5.5], \"max\": [8.5, 5.5]}, \"attraction\": [0.6, 0.6]},\n"
    "        {\"name\": \"b\", \"home\": [-6.0,  0.0], \"region\": {\"min\": [-8.0, -3.0], \"max\": [-1.0, 3.0]}, \"attraction\": [0.3, 0.4]},\n"
    "        {\"name\": \"c\", \"home\": [-2.0,  3.5], \"region\": {\"min\": [-6.5,  0.5], \"max\": [6.0, 5.5]}, \"attraction\": [0.5, 0.3]}\n"
    "      ],\n"
    "      \"priority\": [\"a\", \"b\",  \"c\"]\n"
    "    }\n"
    "  },\n"
    "  \"our\": \"f\",\n"
    "  \"opponents\": \"f\"\n"
    "}\n";

std::string edited(const Result<StrategyEdit>& r) { return text_patch::apply_patch(kStrategy, r->patch); }

// Everything outside the patch is the old text, and undo gives the old text back.
void expect_only_patch_changed(const Result<StrategyEdit>& r) {
  const std::string after = edited(r);
  EXPECT_EQ(kStrategy.substr(0, r->patch.begin), after.substr(0, r->patch.begin));
  EXPECT_EQ(kStrategy.substr(r->patch.end), after.substr(r->patch.begin + r->patch.replacement.size()));
  EXPECT_EQ(text_patch::apply_patch(after, r->undo), kStrategy);
}

TEST(StrategyEdit, SetHomeRewritesOnlyTheChangedNumber) {
  const auto r = apply_strategy_edit(kStrategy, SetHome{{"f", 1}, -5.25, 0});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->patch.replacement, "-5.25");  // y reads as 0 already: "0.0" stays
  expect_only_patch_changed(r);
  const auto decoded = team::decode_strategy(edited(r));
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(decoded->formations[0].positionings[1].home, (team::Vec{-5.25, 0}));
  EXPECT_EQ(decoded->formations[0].positionings[0], team::decode_strategy(kStrategy)->formations[0].positionings[0]);
}

// Issue 26: a dragged value was written -5 beside the file's -6.0.
TEST(StrategyEdit, ANewValueKeepsTheDecimalsOfTheNumberItReplaces) {
  const auto r = apply_strategy_edit(kStrategy, SetHome{{"f", 1}, -5, 0});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(kStrategy.substr(r->patch.begin, r->patch.end - r->patch.begin), "-6.0");
  EXPECT_EQ(r->patch.replacement, "-5.0");
  const auto twice = apply_strategy_edit(kStrategy, SetHome{{"f", 1}, -5.25, 0});
  EXPECT_EQ(twice->patch.replacement, "-5.25");
}

TEST(StrategyEdit, BothCoordinatesAreOnePatchWithTheTextBetweenKept) {
  const auto r = apply_strategy_edit(kStrategy, SetHome{{"f", 2}, -1.5, 3});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->patch.replacement, "-1.5,  3.0");  // 3.5 was written with one decimal
  expect_only_patch_changed(r);
}

TEST(StrategyEdit, UnchangedValuesGiveAnEmptyPatch) {
  const auto r = apply_strategy_edit(kStrategy, SetAttraction{{"f", 0}, 0.6, 0.6});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_TRUE(r->patch.empty());
}

TEST(StrategyEdit, ARegionCornerSetsOneBoundPerAxis) {
  // The corner at max x, min y of positioning b.
  const auto r = apply_strategy_edit(kStrategy, SetRegionCorner{{"f", 1}, Bound::max, Bound::min, 0.5, -3.5});
  ASSERT_TRUE(r.ok()) << r.error().message;
  expect_only_patch_changed(r);
  const auto s = team::decode_strategy(edited(r));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->formations[0].positionings[1].region, (team::Rect{{-8, -3.5}, {0.5, 3}}));
}

TEST(StrategyEdit, AttractionOutsideItsRangeIsRefusedAtTheField) {
  const auto r = apply_strategy_edit(kStrategy, SetAttraction{{"f", 2}, 1.5, 0.3});
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "/formations/f/positionings/2/attraction/0");
}

TEST(StrategyEdit, ARegionTurnedInsideOutIsRefused) {
  const auto r = apply_strategy_edit(kStrategy, SetRegionCorner{{"f", 1}, Bound::min, Bound::min, 0, -3});
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().where.find("/formations/f/positionings/1/region"), std::string::npos) << r.error().where;
}

TEST(StrategyEdit, MovePriorityRewritesTheEntriesThatMoved) {
  const auto r = apply_strategy_edit(kStrategy, MovePriority{"f", 2, 0});
  ASSERT_TRUE(r.ok()) << r.error().message;
  EXPECT_EQ(r->patch.replacement, "\"c\", \"a\",  \"b\"");
  expect_only_patch_changed(r);
  const auto s = team::decode_strategy(edited(r));
  ASSERT_TRUE(s.ok());
  EXPECT_EQ(s->formations[0].priority, (std::vector<int>{2, 0, 1}));
  const auto back = apply_strategy_edit(edited(r), MovePriority{"f", 0, 2});
  ASSERT_TRUE(back.ok());
  EXPECT_EQ(text_patch::apply_patch(edited(r), back->patch), kStrategy);
}

TEST(StrategyEdit, UnknownAddressesAndBadTextsAreRefused) {
  auto r = apply_strategy_edit(kStrategy, SetHome{{"g", 0}, 1, 1});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "/formations/g");
  r = apply_strategy_edit(kStrategy, SetHome{{"f", 3}, 1, 1});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "/formations/f/positionings/3");
  r = apply_strategy_edit(kStrategy, MovePriority{"f", 0, 3});
  EXPECT_FALSE(r.ok());
  EXPECT_EQ(r.error().where, "/formations/f/priority");
  EXPECT_FALSE(apply_strategy_edit(kStrategy, SetHome{{"f", 0}, std::nan(""), 1}).ok());
  r = apply_strategy_edit("{\"profile\": ", SetHome{{"f", 0}, 1, 1});
  EXPECT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("does not decode"), std::string::npos);
}

// The editors' grid: the browser's unit test (programs/web/tests/unit/strategy.test.mjs, "a dragged
// handle sends a value on the grid") checks its handleValue on the same values, and the
// server's routes test each profile's export of it.
TEST(FormationGrid, IsATenthOfAMetreUnderFiftyMetresElseHalfAMetreAndAttractionsTwentieths) {
  EXPECT_DOUBLE_EQ(formation_grid(18).metres, 0.1);   // msl
  EXPECT_DOUBLE_EQ(formation_grid(49.9).metres, 0.1);
  EXPECT_DOUBLE_EQ(formation_grid(50).metres, 0.5);
  EXPECT_DOUBLE_EQ(formation_grid(105).metres, 0.5);  // rcss2d
  for (const double length : {18.0, 105.0}) EXPECT_DOUBLE_EQ(formation_grid(length).attraction, 0.05);
}

TEST(FormationGrid, SnapsToTheGridThenClampsToTheBounds) {
  EXPECT_DOUBLE_EQ(snap_to_grid(-4.04, 0.1, -9, 9), -4);
  EXPECT_DOUBLE_EQ(snap_to_grid(30.3, 0.5, -52.5, 52.5), 30.5);
  EXPECT_DOUBLE_EQ(snap_to_grid(-0.26, 0.5, -34, 34), -0.5);
  EXPECT_DOUBLE_EQ(snap_to_grid(12, 0.1, -9, 9), 9);
  EXPECT_DOUBLE_EQ(snap_to_grid(0.52, 0.1, -1, 9), 0.5);
  // A bound off the grid is reached, not passed: 3.27 would snap to 3.3, past 3.25.
  EXPECT_DOUBLE_EQ(snap_to_grid(3.27, 0.1, -6, 3.25), 3.25);
  EXPECT_DOUBLE_EQ(snap_to_grid(0.26, 0.05, 0, 1), 0.25);
  EXPECT_DOUBLE_EQ(snap_to_grid(1.3, 0.05, 0, 1), 1);
  // Two decimals at most: the printed number is 0.3, not 0.30000000000000004.
  EXPECT_EQ(snap_to_grid(0.30000000000000004, 0.1, -9, 9), 0.3);
  EXPECT_EQ(snap_to_grid(0.7, 0.1, -9, 9), 0.7);  // 7 * 0.1 is 0.7000000000000001
}

}  // namespace
}  // namespace setplay::team
