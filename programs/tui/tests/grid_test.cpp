#include <gtest/gtest.h>

#include <algorithm>

#include "setplay/tui/field_view.hpp"
#include "setplay/tui/grid.hpp"

namespace setplay::tui {
namespace {

TEST(Grid, TextIsClippedAndControlBytesNeverReachTheScreen) {
  Grid grid(10, 2);
  EXPECT_EQ(grid.text(0, 0, "abc\x1b[2Jdefghijk", Style::normal), 10);
  EXPECT_EQ(grid.row(0), "abc?[2Jdef");
  EXPECT_EQ(grid.text(8, 1, "xyz", Style::normal), 2);
  EXPECT_EQ(grid.row(1), "        xy");
}

TEST(Grid, Utf8IsDecodedAndInvalidBytesBecomeReplacementCharacters) {
  Grid grid(6, 1);
  grid.text(0, 0, "é▸\xff" "a", Style::normal);
  EXPECT_EQ(grid.row(0), "é▸\xEF\xBF\xBD" "a");
}

TEST(Grid, DiffFindsOnlyTheChangedRuns) {
  Grid a(20, 3), b(20, 3);
  a.text(0, 1, "hello world", Style::normal);
  b.text(0, 1, "hello there", Style::normal);
  const auto changes = diff(a, b);
  ASSERT_EQ(changes.size(), 1u);
  EXPECT_EQ(changes[0].y, 1);
  EXPECT_EQ(changes[0].x, 6);
  EXPECT_EQ(changes[0].length, 5);
  b.restyle({0, 0, 1, 1}, Style::error);
  EXPECT_EQ(diff(a, b).size(), 2u);  // a style change counts
  EXPECT_EQ(diff(Grid(3, 3), b).size(), 3u);  // a new size: every row
}

TEST(Grid, FrameDrawsBoxDrawingOrAscii) {
  Grid grid(12, 3);
  grid.frame({0, 0, 12, 3}, "Title", Style::frame, false);
  EXPECT_EQ(grid.row(0), "┌ Title ───┐");
  EXPECT_EQ(grid.row(2), "└──────────┘");
  grid.frame({0, 0, 12, 3}, "Title", Style::frame, true);
  EXPECT_EQ(grid.row(0), "+ Title ---+");
  EXPECT_EQ(grid.row(1), "|          |");
}

TEST(FieldView, TheFieldIsToScaleAndCellsMapBackToMetres) {
  const FieldProfile& rcss = *find_profile("rcss2d");
  const FieldPlacement placement = place_field(rcss, {1, 1, 80, 26}, false);
  // Square dots: the field and its margins fit both ways (here the width is the limit).
  EXPECT_NEAR(placement.metres_per_dot, std::max((105 + 2 * 2.1) / 160, (68 + 2 * 2.1) / 104), 1e-9);
  const auto centre = placement.to_cell({0, 0});
  ASSERT_TRUE(centre);
  const Vec2 back = placement.to_field(centre->first, centre->second);
  EXPECT_NEAR(back.x, 0, placement.metres_per_dot * 2);
  EXPECT_NEAR(back.y, 0, placement.metres_per_dot * 4);
  EXPECT_FALSE(placement.to_cell({200, 0}));
  const FieldProfile& msl = *find_profile("msl");
  const FieldPlacement small = place_field(msl, {0, 0, 80, 26}, false);
  EXPECT_LT(small.metres_per_dot, 0.2);  // 18 m across 160 dots
}

TEST(FieldView, DrawsLinesPlayersBallAndArrows) {
  const FieldProfile& rcss = *find_profile("rcss2d");
  Grid grid(60, 22);
  const FieldPlacement placement = place_field(rcss, {0, 0, 60, 22}, false);
  FieldScene scene;
  scene.players.push_back({"Re", {0, 10}, Style::our_lead});
  scene.ball = Vec2{-20, 0};
  scene.arrows.push_back({render::MoveKind::pass, {-20, 0}, {0, 10}, 0});
  draw_field(grid, placement, rcss, scene, false);
  const std::string text = grid.dump();
  EXPECT_NE(text.find("Re"), std::string::npos);
  EXPECT_NE(text.find("●"), std::string::npos);
  EXPECT_NE(text.find("⡇"), std::string::npos);  // the halfway line in braille
  const auto at = placement.to_cell({0, 10});
  EXPECT_EQ(grid.at(at->first, at->second).style, Style::our_lead);
  Grid ascii(60, 22);
  draw_field(ascii, place_field(rcss, {0, 0, 60, 22}, true), rcss, scene, true);
  for (unsigned char c : ascii.dump()) ASSERT_LT(c, 0x80);
  EXPECT_NE(ascii.dump().find('o'), std::string::npos);
}

TEST(FieldView, RoleInitials) {
  EXPECT_EQ(role_initials("cornerP"), "CP");
  EXPECT_EQ(role_initials("receiver"), "Re");
  EXPECT_EQ(role_initials("#7"), "7");
  EXPECT_EQ(role_initials("w2"), "W2");
}

}  // namespace
}  // namespace setplay::tui

#include "setplay/tui/line_diff.hpp"

namespace setplay::tui {
namespace {

TEST(LineDiff, ShowsOnlyTheChangedLinesWithContext) {
  const std::string before = "a\nb\nc\nd\ne\nf\ng\n";
  const std::string after = "a\nb\nC\nd\ne\nf\ng\nh\n";
  const auto lines = diff_lines(before, after, 1);
  std::string shown;
  for (const auto& line : lines)
    shown += (line.kind == DiffLine::Kind::same ? " " : line.kind == DiffLine::Kind::removed ? "-" : "+") +
             std::to_string(line.line) + line.text + "\n";
  EXPECT_EQ(shown, " 2b\n-3c\n+3C\n 4d\n 7g\n+8h\n");
}

TEST(LineDiff, LargeMiddlesBecomeOneReplacedBlock) {
  std::string before, after;
  for (int i = 0; i < 50; ++i) before += "x" + std::to_string(i) + "\n", after += "y" + std::to_string(i) + "\n";
  const auto lines = diff_lines(before, after, 0, 10);
  ASSERT_EQ(lines.size(), 100u);
  EXPECT_EQ(lines.front().kind, DiffLine::Kind::removed);
  EXPECT_EQ(lines.back().kind, DiffLine::Kind::added);
}

}  // namespace
}  // namespace setplay::tui
