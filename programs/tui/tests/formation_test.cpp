// The terminal's formation editor without a terminal: a strategy file opened directly and
// from library mode, the selected home moved with the keys (only that number changes),
// the ball moving the targets, priority, undo, save and the conflict rule; mouse drags of
// a home, a region corner and the ball (one undo step each), and the shared PatchHistory.
#include <gtest/gtest.h>

#include <cmath>

#include "setplay/team/strategy.hpp"
#include "setplay/tui/editor.hpp"
#include "setplay/tui/formation_editor.hpp"
#include "memory_host.hpp"
#include "repository_files.hpp"
#include "setplay/tui/patch_history.hpp"

namespace setplay::tui {
namespace {

class FormationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    strategy = test_support::read_repository_file("setplays/cambada_2008.strategy.json");
    host.files["lib/cambada.strategy.json"] = strategy;
    host.versions["lib/cambada.strategy.json"] = 1;
    host.files["lib/corner.setplay"] = test_support::read_repository_file("setplays/thesis_corner.setplay");
  }
  static std::string screen(const Editor& editor, int width = 120, int height = 40) {
    Grid grid(width, height);
    editor.render(grid);
    return grid.dump();
  }
  MemoryHost host;
  std::string strategy;
};

TEST_F(FormationTest, OpensAStrategyFileWithHomesTargetsAndPriority) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  EXPECT_EQ(editor.mode(), Mode::formation);
  const std::string text = screen(editor);
  EXPECT_NE(text.find("formation cambada_2008"), std::string::npos) << text;
  EXPECT_NE(text.find("field msl"), std::string::npos) << text;
  EXPECT_NE(text.find("1 striker (St)"), std::string::npos) << text;
  EXPECT_NE(text.find("home (1, 0) -> (1, 0)"), std::string::npos) << text;
}

TEST_F(FormationTest, ArrowsMoveTheSelectedHomeAndOnlyThatNumberChanges) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  editor.handle(Key::of(KeyKind::tab));  // the defender
  editor.handle(Key::of(KeyKind::right));
  editor.handle(Key::of(KeyKind::right));
  const FormationEditor* f = editor.formation_editor();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->formation().positionings[1].home, (team::Vec{-5.8, 0})) << f->message();
  // The text differs from the file in that number alone.
  std::string want = strategy;
  const std::string old_home = "\"home\": [-6.0,  0.0]";
  const auto at = want.find(old_home);
  ASSERT_NE(at, std::string::npos);
  want.replace(at, old_home.size(), "\"home\": [-5.8,  0.0]");
  EXPECT_EQ(f->text(), want);
  EXPECT_TRUE(editor.dirty());
  editor.handle(Key::of(U'u'));
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(f->text(), strategy);
  editor.handle(Key::of(U'U'));
  editor.handle(Key::of(U's'));
  EXPECT_EQ(host.files["lib/cambada.strategy.json"], f->text());
  EXPECT_FALSE(editor.dirty());
}

TEST_F(FormationTest, TheBallMovesTheTargets) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  editor.handle(Key::of(U'b'));
  for (int i = 0; i < 3; ++i) editor.handle(Key::of(KeyKind::right, true));  // 3 m
  const FormationEditor* f = editor.formation_editor();
  EXPECT_EQ(f->ball(), (team::Vec{3, 0}));
  EXPECT_EQ(f->text(), strategy);  // the ball is not in the file
  const team::Vec t = team::target_of(f->formation().positionings[0], f->ball());
  EXPECT_DOUBLE_EQ(t.x, 1 + 0.6 * 3);
  EXPECT_NE(screen(editor).find("home (1, 0) -> (2.8, 0)"), std::string::npos) << screen(editor);
}

TEST_F(FormationTest, XAndYKeysSetTheAttractionKeptInZeroToOne) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  editor.handle(Key::of(KeyKind::tab));  // the defender: attraction [0.3, 0.4]
  editor.handle(Key::of(U'X'));
  editor.handle(Key::of(U'y'));
  const FormationEditor* f = editor.formation_editor();
  ASSERT_NE(f, nullptr);
  EXPECT_EQ(f->formation().positionings[1].attraction, (team::Vec{0.4, 0.3})) << f->message();
  std::string want = strategy;
  const std::string old_attraction = "\"attraction\": [0.3, 0.4]}";
  const auto at = want.find(old_attraction);
  ASSERT_NE(at, std::string::npos);
  ASSERT_NE(want.find("\"defender\""), std::string::npos);
  ASSERT_LT(want.find("\"defender\""), at);  // the defender's is the first [0.3, 0.4]
  want.replace(at, old_attraction.size(), "\"attraction\": [0.4, 0.3]}");
  EXPECT_EQ(f->text(), want);
  // The targets follow: the ball at (3, 0) pulls the defender 0.4 * 3 on x.
  editor.handle(Key::of(U'b'));
  for (int i = 0; i < 3; ++i) editor.handle(Key::of(KeyKind::right, true));
  EXPECT_DOUBLE_EQ(team::target_of(f->formation().positionings[1], f->ball()).x, -6.0 + 0.4 * 3);
  // Kept in [0, 1]: eight more X stop at 1; each key that changes the file is one undo
  // step (6 here, and the 2 above).
  editor.handle(Key::of(U'b'));
  for (int i = 0; i < 8; ++i) editor.handle(Key::of(U'X'));
  EXPECT_EQ(f->formation().positionings[1].attraction.x, 1.0);
  for (int i = 0; i < 8; ++i) editor.handle(Key::of(U'u'));
  EXPECT_EQ(f->text(), strategy);
}

TEST_F(FormationTest, PriorityMovesAndAChangeOnDiskIsNeverOverwrittenSilently) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  editor.handle(Key::of(KeyKind::tab));
  editor.handle(Key::of(U'+'));  // the defender before the striker
  const FormationEditor* f = editor.formation_editor();
  EXPECT_EQ(f->formation().priority.front(), 1) << f->message();
  // Someone else writes the file meanwhile: s does not overwrite it.
  const std::string theirs = strategy + "\n";
  host.files["lib/cambada.strategy.json"] = theirs;
  ++host.versions["lib/cambada.strategy.json"];
  editor.handle(Key::of(U's'));
  EXPECT_EQ(host.files["lib/cambada.strategy.json"], theirs);
  EXPECT_NE(f->message().find("changed on disk"), std::string::npos) << f->message();
  editor.handle(Key::of(U'r'));  // take theirs; u brings mine back
  EXPECT_EQ(f->text(), theirs);
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(f->formation().priority.front(), 1);
  editor.handle(Key::of(U's'));
  EXPECT_EQ(host.files["lib/cambada.strategy.json"], f->text());
}

// `after` is `before` with only the numbers inside the array `needle` (once in `before`)
// rewritten: every byte outside the brackets is the old one.
::testing::AssertionResult only_array_changed(const std::string& before, const std::string& after, const std::string& needle) {
  const auto at = before.find(needle);
  if (at == std::string::npos || before.find(needle, at + 1) != std::string::npos) {
    return ::testing::AssertionFailure() << needle << " is not once in the text";
  }
  const std::size_t head = at + needle.find('[') + 1, tail = before.size() - (at + needle.size() - 1);
  if (after.size() < head + tail || after.compare(0, head, before, 0, head) != 0 ||
      after.compare(after.size() - tail, tail, before, before.size() - tail, tail) != 0) {
    return ::testing::AssertionFailure() << "more than " << needle << " changed:\n" << after;
  }
  if (after == before) return ::testing::AssertionFailure() << needle << " did not change";
  return ::testing::AssertionSuccess();
}

// Within the snapping step (0.1 m on the msl field) of where the pointer was released.
void expect_near(team::Vec got, Vec2 want, const char* what) {
  EXPECT_NEAR(got.x, want.x, 0.051) << what;
  EXPECT_NEAR(got.y, want.y, 0.051) << what;
}

TEST_F(FormationTest, SaveAsksBeforeWritingAFileDeletedOnDisk) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  editor.handle(Key::of(KeyKind::right));
  const FormationEditor* f = editor.formation_editor();
  host.files.erase("lib/cambada.strategy.json");
  editor.handle(Key::of(U's'));
  EXPECT_EQ(host.files.count("lib/cambada.strategy.json"), 0u);
  EXPECT_NE(f->message().find("was deleted on disk: y writes it again"), std::string::npos) << f->message();
  editor.handle(Key::of(U'n'));
  EXPECT_EQ(host.files.count("lib/cambada.strategy.json"), 0u);
  EXPECT_NE(f->message().find("stays deleted"), std::string::npos) << f->message();
  editor.handle(Key::of(U's'));
  editor.handle(Key::of(U'y'));
  EXPECT_EQ(host.files["lib/cambada.strategy.json"], f->text());
  EXPECT_FALSE(editor.dirty());
}

TEST_F(FormationTest, AMouseDragOfAHomeChangesOnlyThatNumberAndIsOneUndoStep) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  screen(editor);  // the mouse hits what the last render drew
  const FormationEditor* f = editor.formation_editor();
  const FieldPlacement placement = f->field_placement(120, 40);
  const auto from = placement.to_cell({-6, 0});  // the defender's home
  const auto mid = placement.to_cell({-5, 1});
  const auto to = placement.to_cell({-4, 2});
  ASSERT_TRUE(from && mid && to);
  editor.handle(Key::mouse_at(MouseKind::press, from->first + 1, from->second));  // the second initial
  EXPECT_EQ(f->selected(), 1u) << f->message();
  EXPECT_TRUE(f->dragging());
  editor.handle(Key::mouse_at(MouseKind::drag, mid->first, mid->second));
  // While dragging the home (and so its target) follows the pointer.
  expect_near(f->formation().positionings[1].home, placement.to_field(mid->first, mid->second), "home during the drag");
  editor.handle(Key::mouse_at(MouseKind::release, to->first, to->second));
  EXPECT_FALSE(f->dragging());
  expect_near(f->formation().positionings[1].home, placement.to_field(to->first, to->second), "home dropped");
  EXPECT_NE(f->message().find("defender home dragged to ("), std::string::npos) << f->message();
  EXPECT_TRUE(only_array_changed(strategy, f->text(), "\"home\": [-6.0,  0.0]"));
  const std::string dragged = f->text();
  editor.handle(Key::of(U'u'));  // the whole drag is one step
  EXPECT_EQ(f->text(), strategy);
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(f->message(), "nothing to undo");
  editor.handle(Key::of(U'U'));
  EXPECT_EQ(f->text(), dragged);
}

TEST_F(FormationTest, AMouseDragOfARegionCornerChangesOnlyThatCorner) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  screen(editor);
  const FormationEditor* f = editor.formation_editor();
  ASSERT_EQ(f->selected(), 0u);  // the striker: its region min (-7, -5.5), max (8.5, 5.5)
  const team::Positioning before = f->formation().positionings[0];
  const FieldPlacement placement = f->field_placement(120, 40);
  const auto from = placement.to_cell({8.5, 5.5});
  const auto to = placement.to_cell({6.5, 4});
  ASSERT_TRUE(from && to);
  editor.handle(Key::mouse_at(MouseKind::press, from->first, from->second));
  editor.handle(Key::mouse_at(MouseKind::drag, to->first, to->second));
  editor.handle(Key::mouse_at(MouseKind::release, to->first, to->second));
  const team::Positioning& p = f->formation().positionings[0];
  expect_near(p.region.max, placement.to_field(to->first, to->second), "the dragged corner");
  EXPECT_EQ(p.region.min, before.region.min);
  EXPECT_EQ(p.home, before.home);
  EXPECT_EQ(p.attraction, before.attraction);
  EXPECT_TRUE(only_array_changed(strategy, f->text(), "\"max\": [8.5,  5.5]"));
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(f->text(), strategy);

  // A corner dragged past the opposite one stops at it: the min stays at most the max.
  const auto corner = placement.to_cell({-7, -5.5});
  ASSERT_TRUE(corner);
  editor.handle(Key::mouse_at(MouseKind::press, corner->first, corner->second));
  editor.handle(Key::mouse_at(MouseKind::release, placement.area.x + placement.area.width - 1, placement.area.y + placement.area.height - 1));
  const team::Rect& r = f->formation().positionings[0].region;
  EXPECT_LE(r.min.x, r.max.x) << f->message();
  EXPECT_LE(r.min.y, r.max.y) << f->message();
  EXPECT_EQ(r.max, before.region.max);
}

TEST_F(FormationTest, ACornerDraggedPastAnOffGridBoundStopsAtIt) {
  // The defender's region max y written by hand off the 0.1 grid.
  std::string text = strategy;
  const std::string max = "\"max\": [-1.0, 3.0]";
  text.replace(text.find(max), max.size(), "\"max\": [-1.0, 3.25]");
  host.files["lib/cambada.strategy.json"] = text;
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  editor.handle(Key::of(KeyKind::tab));  // the defender
  screen(editor);
  const FormationEditor* f = editor.formation_editor();
  const FieldPlacement placement = f->field_placement(120, 40);
  const auto corner = placement.to_cell({-8, -3});
  const auto past = placement.to_cell({2, 5});
  ASSERT_TRUE(corner && past);
  editor.handle(Key::mouse_at(MouseKind::press, corner->first, corner->second));
  editor.handle(Key::mouse_at(MouseKind::release, past->first, past->second));
  EXPECT_EQ(f->formation().positionings[1].region.min, (team::Vec{-1, 3.25})) << f->message();
  EXPECT_NE(f->message().find("defender region corner dragged to (-1, 3.25)"), std::string::npos) << f->message();
}

TEST_F(FormationTest, AMouseDragOfTheBallMovesEveryTargetAndNotTheFile) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  screen(editor);
  const FormationEditor* f = editor.formation_editor();
  std::vector<team::Vec> targets;
  for (const team::Positioning& p : f->formation().positionings) targets.push_back(team::target_of(p, f->ball()));
  const FieldPlacement placement = f->field_placement(120, 40);
  const auto from = placement.to_cell({0, 0});
  const auto to = placement.to_cell({5, -3});
  ASSERT_TRUE(from && to);
  editor.handle(Key::mouse_at(MouseKind::press, from->first, from->second));
  editor.handle(Key::mouse_at(MouseKind::drag, to->first, to->second));
  editor.handle(Key::mouse_at(MouseKind::release, to->first, to->second));
  expect_near(f->ball(), placement.to_field(to->first, to->second), "the ball");
  const auto& positionings = f->formation().positionings;
  for (std::size_t i = 0; i < positionings.size(); ++i) {
    EXPECT_NE(team::target_of(positionings[i], f->ball()), targets[i]) << positionings[i].name << "'s target follows the ball";
  }
  EXPECT_EQ(f->text(), strategy);
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(f->message(), "nothing to undo");
  // A press on empty grass holds nothing, and moves nothing.
  editor.handle(Key::mouse_at(MouseKind::press, placement.area.x, placement.area.y));
  EXPECT_FALSE(f->dragging());
}

TEST_F(FormationTest, AKeyDuringADragKeepsItAsOneStepAndTheKeySheetOpens) {
  Editor editor(host, {});
  const auto opened = editor.open("lib/cambada.strategy.json");
  ASSERT_TRUE(opened) << opened.error().message;
  screen(editor);
  const FormationEditor* f = editor.formation_editor();
  const FieldPlacement placement = f->field_placement(120, 40);
  const auto from = placement.to_cell({3.5, 0});  // the forward's home
  const auto to = placement.to_cell({5, -2});
  ASSERT_TRUE(from && to);
  editor.handle(Key::mouse_at(MouseKind::press, from->first, from->second));
  editor.handle(Key::mouse_at(MouseKind::drag, to->first, to->second));
  editor.handle(Key::of(U'u'));  // ends the drag (kept, one step), then undoes it
  EXPECT_FALSE(f->dragging());
  EXPECT_EQ(f->text(), strategy);
  editor.handle(Key::of(U'U'));
  EXPECT_TRUE(only_array_changed(strategy, f->text(), "\"home\": [ 3.5,  0.0]"));
  editor.handle(Key::of(U'?'));
  EXPECT_EQ(editor.mode(), Mode::help);
  const std::string sheet = screen(editor);
  EXPECT_NE(sheet.find("Strategy files"), std::string::npos) << sheet;
  EXPECT_NE(sheet.find("a corner of the selected region or the ball (one undo step)"), std::string::npos) << sheet;
  editor.handle(Key::of(U'x'));
  EXPECT_EQ(editor.mode(), Mode::formation);
  EXPECT_NE(screen(editor).find("formation cambada_2008"), std::string::npos);
}

TEST(PatchHistory, UndoAndRedoGiveThePatchesBackInOrder) {
  std::string text = "home 1 0";
  PatchHistory history;
  EXPECT_FALSE(history.undo());
  const auto edit = [&](edit::Patch p) {
    history.record(p, edit::inverse(text, p));
    text = edit::apply_patch(text, p);
  };
  edit({5, 6, "2.5"});
  edit({9, 10, "-1"});
  ASSERT_EQ(text, "home 2.5 -1");
  text = edit::apply_patch(text, *history.undo());
  EXPECT_EQ(text, "home 2.5 0");
  text = edit::apply_patch(text, *history.undo());
  EXPECT_EQ(text, "home 1 0");
  EXPECT_FALSE(history.undo());
  text = edit::apply_patch(text, *history.redo());
  EXPECT_EQ(text, "home 2.5 0");
  EXPECT_EQ(history.redo_depth(), 1u);
  edit({0, 4, "away"});  // a new edit: the undone one cannot be redone
  EXPECT_FALSE(history.redo());
  EXPECT_EQ(history.undo_depth(), 2u);
  history.clear();
  EXPECT_FALSE(history.undo());
}

TEST_F(FormationTest, LibraryModeListsStrategyFilesAndBadOnesAreRefusedAtTheirField) {
  host.files["lib/broken.strategy.json"] = "{\"profile\": \"msl\", \"formations\": {}}";
  Editor editor(host, {});
  const auto opened = editor.open("lib");
  ASSERT_TRUE(opened) << opened.error().message;
  const std::string list = screen(editor);
  EXPECT_NE(list.find("cambada.strategy.json"), std::string::npos) << list;
  EXPECT_NE(list.find("corner.setplay"), std::string::npos) << list;
  editor.handle(Key::of(KeyKind::enter));  // broken, the first by name
  EXPECT_EQ(editor.mode(), Mode::library);
  EXPECT_NE(editor.message().find("/"), std::string::npos) << editor.message();
  editor.handle(Key::of(KeyKind::down));
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_EQ(editor.mode(), Mode::formation);
  editor.handle(Key::of(U'l'));
  EXPECT_EQ(editor.mode(), Mode::library);
  Editor direct(host, {});
  const auto refused = direct.open("lib/broken.strategy.json");
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().message, "lib/broken.strategy.json: /formations: needs at least one formation; not opened");
  EXPECT_EQ(refused.error().where, "lib/broken.strategy.json");
}

}  // namespace
}  // namespace setplay::tui
