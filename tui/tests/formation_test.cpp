// The terminal's formation editor without a terminal: a strategy file opened directly and
// from library mode, the selected home moved with the keys (only that number changes),
// the ball moving the targets, priority, undo, save and the conflict rule.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "setplay/team/strategy.hpp"
#include "tui/editor.hpp"
#include "tui/formation_editor.hpp"
#include "tui/memory_host.hpp"

namespace setplay::tui {
namespace {

std::string read_source(const std::string& relative) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/" + relative, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

class FormationTest : public ::testing::Test {
 protected:
  void SetUp() override {
    strategy = read_source("setplays/cambada_2008.strategy.json");
    host.files["lib/cambada.strategy.json"] = strategy;
    host.versions["lib/cambada.strategy.json"] = 1;
    host.files["lib/corner.setplay"] = read_source("setplays/thesis_corner.setplay");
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
  std::string error;
  ASSERT_TRUE(editor.open("lib/cambada.strategy.json", error)) << error;
  EXPECT_EQ(editor.mode(), Mode::formation);
  const std::string text = screen(editor);
  EXPECT_NE(text.find("formation cambada_2008"), std::string::npos) << text;
  EXPECT_NE(text.find("field msl"), std::string::npos) << text;
  EXPECT_NE(text.find("1 striker (St)"), std::string::npos) << text;
  EXPECT_NE(text.find("home (1, 0) -> (1, 0)"), std::string::npos) << text;
}

TEST_F(FormationTest, ArrowsMoveTheSelectedHomeAndOnlyThatNumberChanges) {
  Editor editor(host, {});
  std::string error;
  ASSERT_TRUE(editor.open("lib/cambada.strategy.json", error)) << error;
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
  std::string error;
  ASSERT_TRUE(editor.open("lib/cambada.strategy.json", error)) << error;
  editor.handle(Key::of(U'b'));
  for (int i = 0; i < 3; ++i) editor.handle(Key::of(KeyKind::right, true));  // 3 m
  const FormationEditor* f = editor.formation_editor();
  EXPECT_EQ(f->ball(), (team::Vec{3, 0}));
  EXPECT_EQ(f->text(), strategy);  // the ball is not in the file
  const team::Vec t = team::target_of(f->formation().positionings[0], f->ball());
  EXPECT_DOUBLE_EQ(t.x, 1 + 0.6 * 3);
  EXPECT_NE(screen(editor).find("home (1, 0) -> (2.8, 0)"), std::string::npos) << screen(editor);
}

TEST_F(FormationTest, PriorityMovesAndAChangeOnDiskIsNeverOverwrittenSilently) {
  Editor editor(host, {});
  std::string error;
  ASSERT_TRUE(editor.open("lib/cambada.strategy.json", error)) << error;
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

TEST_F(FormationTest, LibraryModeListsStrategyFilesAndBadOnesAreRefusedAtTheirField) {
  host.files["lib/broken.strategy.json"] = "{\"profile\": \"msl\", \"formations\": {}}";
  Editor editor(host, {});
  std::string error;
  ASSERT_TRUE(editor.open("lib", error)) << error;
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
  EXPECT_FALSE(direct.open("lib/broken.strategy.json", error));
  EXPECT_NE(error.find("lib/broken.strategy.json: /"), std::string::npos) << error;
}

}  // namespace
}  // namespace setplay::tui
