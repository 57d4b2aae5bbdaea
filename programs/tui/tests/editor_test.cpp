// The editor without a terminal: keys in, grid out, files in memory.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "setplay/tui/editor.hpp"
#include "memory_host.hpp"
#include "repository_files.hpp"

namespace setplay::tui {
namespace {

class EditorTest : public ::testing::Test {
 protected:
  void SetUp() override {
    corner = test_support::read_repository_file("setplays/thesis_corner.setplay");
    host.files["lib/corner.setplay"] = corner;
    host.versions["lib/corner.setplay"] = 1;
  }
  Editor open(const std::string& path = "lib/corner.setplay", EditorOptions options = {}) {
    Editor editor(host, options);
    const auto opened = editor.open(path);
    EXPECT_TRUE(opened) << opened.error().message;
    return editor;
  }
  static std::string screen(const Editor& editor, int width = 120, int height = 40) {
    Grid grid(width, height);
    editor.render(grid);
    return grid.dump();
  }
  void type(Editor& editor, std::string_view keys) {
    for (char c : keys) editor.handle(Key::of(static_cast<char32_t>(c)));
  }
  MemoryHost host;
  std::string corner;
};

TEST_F(EditorTest, DrawsEveryPaneAt120x40) {
  Editor editor = open();
  const std::string text = screen(editor);
  for (const char* pane : {"Field - step 0", "Steps", "Inspector", "Diagnostics (0)", "Text"})
    EXPECT_NE(text.find(pane), std::string::npos) << pane << "\n" << text;
  EXPECT_NE(text.find("CP"), std::string::npos);  // cornerP's initials
  EXPECT_NE(text.find("Re"), std::string::npos);
  EXPECT_NE(text.find("finish if (canShoot"), std::string::npos);
  EXPECT_NE(text.find("⡇"), std::string::npos);  // braille lines
}

TEST_F(EditorTest, AsciiModeDrawsNoCodePointAboveAscii) {
  EditorOptions options;
  options.ascii = true;
  Editor editor = open("lib/corner.setplay", options);
  const std::string text = screen(editor, 80, 24);
  for (unsigned char c : text) ASSERT_LT(c, 0x80) << text;
  EXPECT_NE(text.find("+ Field"), std::string::npos) << text;
}

TEST_F(EditorTest, At80x24TheFieldStepsAndStatusFit) {
  Editor editor = open();
  Grid grid(80, 24);
  editor.render(grid);
  EXPECT_NE(grid.row(1).find("Field"), std::string::npos);
  EXPECT_NE(grid.row(1).find("Steps"), std::string::npos);
  EXPECT_NE(grid.row(23).find("Tab player"), std::string::npos);
  // The field keeps its proportions: 68/105 of its width, in half rows.
  const FieldPlacement placement = editor.field_placement(80, 24);
  EXPECT_GE(placement.area.width, 45);
  EXPECT_GE(placement.area.height, 14);
}

TEST_F(EditorTest, ALargeTerminalGivesTheFieldMoreRoomAndKeepsTheTextView) {
  Editor editor = open();
  const FieldPlacement small = editor.field_placement(120, 40), large = editor.field_placement(200, 60);
  EXPECT_LT(large.metres_per_dot, small.metres_per_dot * 0.8);
  EXPECT_NE(screen(editor, 200, 60).find("Text"), std::string::npos);
}

// Issue 26 F4: Right on (-6.8, 1.39) gave (-6.5, 1.5) here and (-6.3, 1.4) in the browser.
TEST_F(EditorTest, ArrowAlongXMovesByTheEnginesStepAndLeavesYAsWritten) {
  std::string text = corner;
  const std::string before = "(at receiver (pt :x 40 :y 25))";
  text.replace(text.find(before), before.size(), "(at receiver (pt :x -6.8 :y 1.39))");
  host.files["lib/odd.setplay"] = text;
  host.versions["lib/odd.setplay"] = 1;
  Editor editor = open("lib/odd.setplay");
  editor.handle(Key::of(KeyKind::tab));  // receiver
  editor.handle(Key::of(KeyKind::right));
  EXPECT_NE(editor.text().find("(at receiver (pt :x -6.3 :y 1.39))"), std::string::npos) << editor.text();
  editor.handle(Key::of(KeyKind::down));
  EXPECT_NE(editor.text().find("(at receiver (pt :x -6.3 :y 1.89))"), std::string::npos) << editor.text();
}

// Issue 26: the outcome and the estimate on the status line after each key that edits.
TEST_F(EditorTest, TheLivePreviewPutsTheOutcomeAndAnEstimateOnTheStatusLine) {
  host.files["lib/corner.scenario.json"] = test_support::read_repository_file("setplays/thesis_corner.scenario.json");
  Editor editor = open();
  editor.handle(Key::of(KeyKind::tab));
  editor.handle(Key::of(KeyKind::right));
  EXPECT_EQ(editor.timeout_ms(), 0) << "the live run waits for the screen only";
  editor.tick();  // the screen shows the key first
  EXPECT_EQ(editor.live_status(), "");
  editor.tick();
  EXPECT_EQ(editor.live_status().rfind("live: finished at ", 0), 0u) << editor.live_status();
  EXPECT_NE(editor.live_status().find(" trials)"), std::string::npos) << editor.live_status();
  EXPECT_NE(screen(editor).find(editor.live_status()), std::string::npos) << screen(editor);
  // v turns it off: nothing runs, nothing is shown.
  type(editor, "v");
  editor.tick();
  editor.tick();
  EXPECT_EQ(editor.live_status(), "");
}

// Issue 26: the Steps pane wrote a stray `;` after a step's last transition ("finish;").
TEST_F(EditorTest, TheStepsPaneSeparatesTransitionsWithoutATrailingSemicolon) {
  Editor editor = open();
  const std::string text = screen(editor, 200, 60);
  EXPECT_NE(text.find("finish if (canShoot"), std::string::npos) << text;
  EXPECT_EQ(text.find("(list shooter));"), std::string::npos) << text;
}

TEST_F(EditorTest, TooSmallTerminalSaysSo) {
  Editor editor = open();
  EXPECT_NE(screen(editor, 40, 10).find("terminal too small: 40x10"), std::string::npos);
}

TEST_F(EditorTest, ArrowMovesTheSelectedParticipantByHalfAMetreThroughTheEngine) {
  Editor editor = open();
  ASSERT_EQ(editor.selected_participant(), std::optional<std::size_t>(0));
  editor.handle(Key::of(KeyKind::tab));  // receiver
  editor.handle(Key::of(KeyKind::right));
  EXPECT_NE(editor.text().find("(at receiver (pt :x 40.5 :y 25))"), std::string::npos);
  editor.handle(Key::of(KeyKind::up, true));  // Shift: 5 m
  EXPECT_NE(editor.text().find("(at receiver (pt :x 40.5 :y 20))"), std::string::npos);
  EXPECT_TRUE(editor.dirty());
  // Outside the patch, the text is what it was.
  std::string expected = corner;
  const std::string before = "(at receiver (pt :x 40 :y 25))";
  expected.replace(expected.find(before), before.size(), "(at receiver (pt :x 40.5 :y 20))");
  EXPECT_EQ(editor.text(), expected);
  EXPECT_EQ(host.writes, 0);  // nothing written before a save
  editor.handle(Key::of(U'u'));
  editor.handle(Key::of(ctrl('z')));
  EXPECT_EQ(editor.text(), corner);
  editor.handle(Key::of(ctrl('y')));
  EXPECT_NE(editor.text().find("(at receiver (pt :x 40.5 :y 25))"), std::string::npos);
  editor.handle(Key::of(ctrl('r')));
  EXPECT_EQ(editor.text(), expected);
}

TEST_F(EditorTest, MouseDragMovesAPlayerInOneUndoStep) {
  Editor editor = open();
  Grid grid(120, 40);
  editor.render(grid);
  const FieldPlacement placement = editor.field_placement(120, 40);
  const auto from = placement.to_cell({40, 25});
  const auto to = placement.to_cell({20, -10});
  ASSERT_TRUE(from && to);
  editor.handle(Key::mouse_at(MouseKind::press, from->first, from->second));
  EXPECT_EQ(editor.selected_participant(), std::optional<std::size_t>(1));
  editor.handle(Key::mouse_at(MouseKind::drag, (from->first + to->first) / 2, (from->second + to->second) / 2));
  EXPECT_EQ(editor.text(), corner);  // a drag in progress changes no text
  editor.handle(Key::mouse_at(MouseKind::release, to->first, to->second));
  const Vec2 dropped = placement.to_field(to->first, to->second);
  const std::string expected_x = print_number(std::round(dropped.x * 2) / 2);
  EXPECT_NE(editor.text().find("(at receiver (pt :x " + expected_x), std::string::npos) << editor.message();
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(editor.text(), corner);
}

TEST_F(EditorTest, AClickInTheStepListSelectsThatStep) {
  Editor editor = open();
  Grid grid(120, 40);
  editor.render(grid);
  int row = -1;
  for (int y = 0; y < 40; ++y)
    if (grid.row(y).find("  2: finish if") != std::string::npos) row = y;
  ASSERT_GE(row, 0) << grid.dump();
  editor.handle(Key::mouse_at(MouseKind::press, 100, row));
  EXPECT_EQ(editor.selected_step(), 2u);
  editor.render(grid);
  EXPECT_NE(grid.dump().find("Field - step 2"), std::string::npos);
}

TEST_F(EditorTest, SaveWritesTheBufferAndAConflictIsNeverOverwrittenSilently) {
  Editor editor = open();
  editor.handle(Key::of(KeyKind::right));
  editor.handle(Key::of(U's'));
  EXPECT_EQ(host.files["lib/corner.setplay"], editor.text());
  EXPECT_FALSE(editor.dirty());
  // Someone else changes the file; our next save stops and shows the difference.
  editor.handle(Key::of(KeyKind::right));
  host.files["lib/corner.setplay"] += "; theirs\n";
  ++host.versions["lib/corner.setplay"];
  const std::string theirs = host.files["lib/corner.setplay"];
  editor.handle(Key::of(U's'));
  EXPECT_EQ(editor.mode(), Mode::conflict);
  EXPECT_EQ(host.files["lib/corner.setplay"], theirs);
  const std::string shown = screen(editor);
  EXPECT_NE(shown.find("changed on disk"), std::string::npos);
  // The one added line, numbered as on disk.
  std::string number = std::to_string(std::count(theirs.begin(), theirs.end(), '\n'));
  number.insert(0, 4 - number.size(), ' ');
  EXPECT_NE(shown.find("- " + number + " ; theirs"), std::string::npos) << shown;
  // c: a copy beside it, the file left alone.
  editor.handle(Key::of(U'c'));
  EXPECT_EQ(host.files["lib/corner.setplay"], theirs);
  EXPECT_EQ(host.files["lib/corner-copy.setplay"], editor.text());
  // o: overwrite, after asking again.
  editor.handle(Key::of(U's'));
  ASSERT_EQ(editor.mode(), Mode::conflict);
  editor.handle(Key::of(U'o'));
  EXPECT_EQ(host.files["lib/corner.setplay"], editor.text());
}

TEST_F(EditorTest, SaveAsksBeforeWritingAFileDeletedOnDisk) {
  Editor editor = open();
  editor.handle(Key::of(KeyKind::right));
  host.files.erase("lib/corner.setplay");
  editor.handle(Key::of(U's'));
  EXPECT_EQ(editor.mode(), Mode::confirm_recreate);
  EXPECT_EQ(host.files.count("lib/corner.setplay"), 0u);
  EXPECT_NE(screen(editor).find("was deleted on disk: y write it again"), std::string::npos) << screen(editor);
  editor.handle(Key::of(U'n'));
  EXPECT_EQ(editor.mode(), Mode::normal);
  EXPECT_EQ(host.files.count("lib/corner.setplay"), 0u);
  EXPECT_TRUE(editor.dirty());
  editor.handle(Key::of(U's'));
  editor.handle(Key::of(U'y'));
  EXPECT_EQ(host.files["lib/corner.setplay"], editor.text());
  EXPECT_FALSE(editor.dirty());
}

TEST_F(EditorTest, ConflictReloadTakesTheDiskTextAndUndoBringsOursBack) {
  Editor editor = open();
  editor.handle(Key::of(KeyKind::right));
  const std::string ours = editor.text();
  host.files["lib/corner.setplay"] = corner + "; theirs\n";
  ++host.versions["lib/corner.setplay"];
  editor.handle(Key::of(U's'));
  editor.handle(Key::of(U'r'));
  EXPECT_EQ(editor.text(), corner + "; theirs\n");
  EXPECT_FALSE(editor.dirty());
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(editor.text(), ours);
}

TEST_F(EditorTest, ACleanBufferFollowsTheFileOnDisk) {
  Editor editor = open();
  host.files["lib/corner.setplay"] = corner + "; from the browser\n";
  ++host.versions["lib/corner.setplay"];
  host.clock += 1;
  editor.tick();
  EXPECT_EQ(editor.text(), corner + "; from the browser\n");
  EXPECT_NE(editor.message().find("reloaded"), std::string::npos);
  // A dirty one does not: it says so, and the save asks.
  editor.handle(Key::of(KeyKind::right));
  host.files["lib/corner.setplay"] = corner;
  ++host.versions["lib/corner.setplay"];
  host.clock += 1;
  editor.tick();
  EXPECT_NE(editor.text(), corner);
  EXPECT_NE(editor.message().find("changed on disk"), std::string::npos);
}

TEST_F(EditorTest, AFileWithErrorsOpensWithDiagnosticsAndRefusesGraphicalEdits) {
  host.files["bad.setplay"] = corner.substr(0, corner.find(":steps")) + ":steps (seq (step :id zero)))\n";
  Editor editor = open("bad.setplay");
  EXPECT_FALSE(editor.diagnostics().empty());
  const std::string text = screen(editor);
  EXPECT_NE(text.find("error"), std::string::npos) << text;
  editor.handle(Key::of(U'g'));
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_EQ(editor.focus(), Focus::text);
  EXPECT_NE(editor.message().find("at "), std::string::npos);
  editor.handle(Key::of(KeyKind::escape));
  editor.handle(Key::of(KeyKind::right));
  EXPECT_EQ(host.writes, 0);
}

TEST_F(EditorTest, BinaryAndMissingFilesAreRefusedWithAReason) {
  host.files["blob.setplay"] = std::string("\x7f" "ELF\0\0", 6);
  Editor editor(host, {});
  const auto binary = editor.open("blob.setplay");
  ASSERT_FALSE(binary);
  EXPECT_NE(binary.error().message.find("binary file"), std::string::npos) << binary.error().message;
  EXPECT_EQ(binary.error().where, "blob.setplay");
  const auto missing = editor.open("missing.setplay");
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("cannot open"), std::string::npos) << missing.error().message;
}

TEST_F(EditorTest, InspectorEditsAStepFieldInPlace) {
  Editor editor = open();
  editor.handle(Key::of(U'i'));
  editor.handle(Key::of(KeyKind::down));  // waitTime
  editor.handle(Key::of(KeyKind::enter));
  ASSERT_EQ(editor.mode(), Mode::prompt);
  editor.handle(Key::of(KeyKind::backspace));
  editor.handle(Key::of(KeyKind::backspace));
  type(editor, "20");
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_NE(editor.text().find("(step :id 0 :waitTime 20 :abortTime 70"), std::string::npos) << editor.message();
}

TEST_F(EditorTest, InspectorPlacesAParticipantAtTypedCoordinates) {
  Editor editor = open();
  editor.handle(Key::of(U'i'));
  for (int i = 0; i < 6; ++i) editor.handle(Key::of(KeyKind::down));  // cornerP, receiver
  ASSERT_EQ(editor.selected_participant(), std::optional<std::size_t>(1));
  editor.handle(Key::of(KeyKind::enter));
  ASSERT_EQ(editor.mode(), Mode::prompt);
  Grid grid(120, 40);
  editor.render(grid);
  EXPECT_NE(grid.row(38).find("position of receiver (x y): 40 25"), std::string::npos) << grid.row(38);
  for (int i = 0; i < 5; ++i) editor.handle(Key::of(KeyKind::backspace));
  type(editor, "-3 7.25");
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_NE(editor.text().find("(at receiver (pt :x -3 :y 7.25))"), std::string::npos) << editor.message();
}

TEST_F(EditorTest, TransitionsAreAddedRetargetedAndRemovedFromTheInspector) {
  Editor editor = open();
  editor.handle(Key::of(U'T'));
  type(editor, "finish");
  editor.handle(Key::of(KeyKind::enter));
  const Setplay before = parse(editor.text()).document.setplays.front();
  ASSERT_EQ(before.steps[0].transitions.size(), 2u) << editor.message();
  EXPECT_EQ(before.steps[0].transitions[1].kind, TransitionKind::finish);
  editor.handle(Key::of(U'i'));
  const auto rows = editor.inspector_rows();
  for (std::size_t i = 0; i + 1 < rows.size(); ++i) editor.handle(Key::of(KeyKind::down));  // the new one, last
  editor.handle(Key::of(U'R'));
  for (int i = 0; i < 6; ++i) editor.handle(Key::of(KeyKind::backspace));
  type(editor, "2");
  editor.handle(Key::of(KeyKind::enter));
  const Setplay retargeted = parse(editor.text()).document.setplays.front();
  EXPECT_EQ(retargeted.steps[0].transitions[1].kind, TransitionKind::next_step) << editor.message();
  EXPECT_EQ(retargeted.steps[0].transitions[1].next_step, 2u);
  editor.handle(Key::of(U'X'));
  EXPECT_EQ(parse(editor.text()).document.setplays.front().steps[0].transitions.size(), 1u) << editor.message();
}

TEST_F(EditorTest, StepsAndParticipantsAreAddedAndRemoved) {
  Editor editor = open();
  const std::size_t steps_before = 3;
  editor.handle(Key::of(U'n'));
  EXPECT_EQ(editor.selected_step(), steps_before);
  EXPECT_NE(editor.text().find("(step :id 3"), std::string::npos) << editor.message();
  editor.handle(Key::of(U'D'));
  EXPECT_EQ(editor.text().find("(step :id 3"), std::string::npos);
  editor.handle(Key::of(U'a'));
  type(editor, "winger");
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_NE(editor.text().find("winger"), std::string::npos) << editor.message();
}

TEST_F(EditorTest, ExternalEditorTextIsTakenBackAndChecked) {
  Editor editor = open();
  host.editor_result = corner + "(setplay :name broken\n";
  editor.handle(Key::of(U'e'));
  EXPECT_EQ(editor.text(), *host.editor_result);
  EXPECT_NE(editor.message().find("error(s)"), std::string::npos);
  EXPECT_EQ(host.files["lib/corner.setplay"], corner);
}

TEST_F(EditorTest, QuitAsksWhenThereAreUnsavedChanges) {
  Editor editor = open();
  editor.handle(Key::of(KeyKind::right));
  editor.handle(Key::of(U'q'));
  EXPECT_FALSE(editor.quit_requested());
  EXPECT_EQ(editor.mode(), Mode::confirm_quit);
  editor.handle(Key::of(KeyKind::escape));
  EXPECT_EQ(editor.mode(), Mode::normal);
  editor.handle(Key::of(ctrl('c')));
  editor.handle(Key::of(U'y'));
  EXPECT_TRUE(editor.quit_requested());
  EXPECT_EQ(host.writes, 0);
}

TEST_F(EditorTest, PreviewPlaysToTheOutcome) {
  Editor editor = open();
  editor.handle(Key::of(U'p'));
  ASSERT_EQ(editor.mode(), Mode::preview) << editor.message();
  // No sibling scenario: the default one, with the profile's default strategy, so play
  // goes on after the outcome (45 cycles) to the time limit under the formation.
  editor.handle(Key::of(KeyKind::end));
  const std::string end = screen(editor);
  EXPECT_NE(end.find("preview cycle 600/600"), std::string::npos) << end;
  EXPECT_NE(end.find("outcome: finished"), std::string::npos) << end;
  EXPECT_NE(end.find("formation play, our striker "), std::string::npos) << end;
  EXPECT_EQ(end.find("our striker none"), std::string::npos) << end;
  EXPECT_NE(end.find(" is striker"), std::string::npos) << end;  // role_changed, read
  // At the outcome's cycle: the outcome and the setplay's messages, no formation play yet.
  editor.handle(Key::of(KeyKind::home));
  for (int i = 0; i < 4; ++i) editor.handle(Key::of(KeyKind::right, true));
  for (int i = 0; i < 5; ++i) editor.handle(Key::of(KeyKind::right));
  const std::string text = screen(editor);
  EXPECT_NE(text.find("preview cycle 45/600"), std::string::npos) << text;
  EXPECT_NE(text.find("outcome: finished"), std::string::npos) << text;
  EXPECT_NE(text.find("message <"), std::string::npos) << text;
  EXPECT_EQ(text.find("formation play"), std::string::npos) << text;
  // Played by the clock: at x1, 4.6 s for 46 cycles.
  editor.handle(Key::of(KeyKind::home));
  editor.handle(Key::of(U' '));  // play from the start
  host.clock += 2.0;
  editor.tick();
  EXPECT_NE(screen(editor).find("preview cycle 20/"), std::string::npos) << screen(editor);
  EXPECT_EQ(screen(editor).find("outcome:"), std::string::npos) << "not before it is decided";
}

TEST_F(EditorTest, ThePreviewRunsUnderTheSemanticsOfTheCommandLine) {
  EditorOptions options;
  options.semantics = exec::SemanticsKind::fcportugal;
  Editor editor = open("lib/corner.setplay", options);
  editor.handle(Key::of(U'p'));
  ASSERT_EQ(editor.mode(), Mode::preview) << editor.message();
  EXPECT_NE(editor.message().find("fcportugal semantics"), std::string::npos) << editor.message();
  Editor thesis = open();
  thesis.handle(Key::of(U'p'));
  EXPECT_EQ(thesis.message().find("semantics"), std::string::npos) << thesis.message();
}

// Issue 26: the header counted strategy files as setplays.
TEST_F(EditorTest, TheLibraryHeaderCountsStrategyFilesApart) {
  host.files["lib/team.strategy.json"] = test_support::read_repository_file("setplays/rcss2d_442.strategy.json");
  Editor editor = open("lib");
  EXPECT_NE(screen(editor).find("(1 setplay, 1 strategy file)"), std::string::npos) << screen(editor);
}

TEST_F(EditorTest, LibraryListsCreatesDuplicatesAndDeletes) {
  Editor editor = open("lib");
  EXPECT_EQ(editor.mode(), Mode::library);
  EXPECT_NE(screen(editor).find("corner.setplay"), std::string::npos);
  editor.handle(Key::of(U'n'));
  type(editor, "fresh");
  editor.handle(Key::of(KeyKind::enter));
  ASSERT_TRUE(host.files.count("lib/fresh.setplay")) << editor.message();
  EXPECT_FALSE(has_errors(parse(host.files["lib/fresh.setplay"]).diagnostics));
  editor.handle(Key::of(U'c'));
  editor.handle(Key::of(KeyKind::enter));  // fresh-copy
  EXPECT_TRUE(host.files.count("lib/fresh-copy.setplay")) << editor.message();
  editor.handle(Key::of(U'D'));
  editor.handle(Key::of(U'n'));  // not deleted
  EXPECT_TRUE(host.files.count("lib/fresh-copy.setplay"));
  editor.handle(Key::of(U'D'));
  editor.handle(Key::of(U'y'));
  EXPECT_FALSE(host.files.count("lib/fresh-copy.setplay"));
  editor.handle(Key::of(KeyKind::up));
  editor.handle(Key::of(KeyKind::up));
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_EQ(editor.mode(), Mode::normal);
}

TEST_F(EditorTest, EmptyLibraryIsRefused) {
  Editor editor(host, {});
  host.files.clear();
  const auto refused = editor.open("empty");
  ASSERT_FALSE(refused);
  EXPECT_NE(refused.error().message.find("holds no .setplay files"), std::string::npos) << refused.error().message;
}

TEST_F(EditorTest, TheSiblingScenarioPutsItsOpponentsOnTheField) {
  host.files["lib/corner.scenario.json"] = test_support::read_repository_file("setplays/thesis_corner.blocked.scenario.json");
  Editor editor = open();
  const Result<preview::Scenario> decoded = preview::parse_scenario(host.files["lib/corner.scenario.json"]);
  ASSERT_TRUE(decoded) << decoded.error().message;
  const preview::Scenario& scenario = *decoded;
  ASSERT_FALSE(scenario.opponents.empty());
  Grid grid(120, 40);
  editor.render(grid);
  const auto& first = scenario.opponents.front();
  const auto cell = editor.field_placement(120, 40).to_cell({first.x, first.y});
  ASSERT_TRUE(cell);
  EXPECT_EQ(grid.at(cell->first, cell->second).style, Style::opponent);
  EXPECT_EQ(grid.at(cell->first, cell->second).glyph, static_cast<char32_t>(std::to_string(first.number)[0]));
}

// The thesis corner, then a second, invertible setplay of the same plays whose last step
// has id 7: a file of two setplays for the chooser, renumber and mirror.
std::string two_setplays(const std::string& corner) {
  std::string second = corner.substr(corner.find("(setplay "));
  const auto swap = [&second](const std::string& from, const std::string& to) {
    for (std::size_t at = second.find(from); at != std::string::npos; at = second.find(from, at + to.size()))
      second.replace(at, from.size(), to);
  };
  swap("simpleCorner :id 0 :invertible false", "mirrorCorner :id 1 :invertible true");
  swap("(step :id 2 ", "(step :id 7 ");
  swap("(nextStep :id 2 ", "(nextStep :id 7 ");
  return corner + "\n" + second;
}

TEST_F(EditorTest, AFileOfSeveralSetplaysHasAChooser) {
  host.files["lib/two.setplay"] = two_setplays(corner);
  Editor editor = open("lib/two.setplay");
  std::string shown = screen(editor);
  EXPECT_NE(shown.find("setplay simpleCorner (1 of 2)"), std::string::npos) << shown;
  Grid grid(120, 40);
  editor.render(grid);
  EXPECT_EQ(grid.row(39).rfind("{ } setplay 1/2", 0), 0u) << grid.row(39);
  EXPECT_NE(grid.row(1).find("Field - step 0"), std::string::npos);
  editor.handle(Key::of(U'}'));
  EXPECT_EQ(editor.selected_setplay(), 1u);
  shown = screen(editor);
  EXPECT_NE(shown.find("setplay mirrorCorner (2 of 2)"), std::string::npos) << shown;
  EXPECT_NE(shown.find("1: -> 7 if"), std::string::npos) << shown;  // its own steps
  EXPECT_NE(shown.find("7: finish if"), std::string::npos) << shown;
  // An edit goes to the setplay shown, not to the first one.
  const std::string before = editor.text();
  editor.handle(Key::of(KeyKind::right));
  const std::size_t second = before.find("(setplay :name mirrorCorner");
  EXPECT_EQ(editor.text().substr(0, second), before.substr(0, second));
  EXPECT_NE(editor.text().substr(second).find("(pt :x 52.5 :y 34)"), std::string::npos);
  // { wraps round; S picks by number or by name.
  editor.handle(Key::of(U'{'));
  EXPECT_EQ(editor.selected_setplay(), 0u);
  editor.handle(Key::of(U'{'));
  EXPECT_EQ(editor.selected_setplay(), 1u);
  editor.handle(Key::of(U'S'));
  ASSERT_EQ(editor.mode(), Mode::prompt);
  type(editor, "simpleCorner");
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_EQ(editor.selected_setplay(), 0u);
  EXPECT_NE(editor.message().find("(1 of 2)"), std::string::npos) << editor.message();
  editor.handle(Key::of(U'S'));
  type(editor, "3");
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_EQ(editor.selected_setplay(), 0u);
  EXPECT_NE(editor.message().find("no setplay `3`"), std::string::npos) << editor.message();
  // One setplay: no chooser in the title or the status line.
  Editor single = open();
  shown = screen(single);
  EXPECT_EQ(shown.find("(1 of 1)"), std::string::npos);
  EXPECT_EQ(shown.find("{ } setplay"), std::string::npos);
}

TEST_F(EditorTest, ADiagnosticInTheSecondSetplayShowsThatSetplay) {
  std::string text = two_setplays(corner);
  text.replace(text.rfind("(nextStep :id 7 "), 16, "(nextStep :id 9 ");
  host.files["lib/two.setplay"] = text;
  Editor editor = open("lib/two.setplay");
  ASSERT_FALSE(editor.diagnostics().empty());
  EXPECT_GE(editor.diagnostics().back().span.begin, text.find("(setplay :name mirrorCorner"));
  editor.handle(Key::of(U'g'));
  for (std::size_t i = 0; i < editor.diagnostics().size(); ++i) editor.handle(Key::of(KeyKind::down));
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_EQ(editor.selected_setplay(), 1u);
  // The step of the second setplay whose text holds the place.
  const std::uint32_t place = editor.diagnostics().back().span.begin;
  const ParseResult parsed = parse(text);  // kept: `steps` refers into it
  const auto& steps = parsed.document.setplays[1].steps;
  std::size_t holder = steps.size();
  for (std::size_t i = 0; i < steps.size(); ++i)
    if (place >= steps[i].span.begin && place < steps[i].span.end) holder = i;
  ASSERT_LT(holder, steps.size());
  EXPECT_EQ(editor.selected_step(), holder);
  EXPECT_NE(screen(editor).find("setplay mirrorCorner (2 of 2)"), std::string::npos);
}

TEST_F(EditorTest, RenumberAndMirrorGoThroughTheEngineAndUndo) {
  host.files["lib/two.setplay"] = two_setplays(corner);
  Editor editor = open("lib/two.setplay");
  // The first setplay is not invertible: refused, nothing changed.
  const std::string original = editor.text();
  editor.handle(Key::of(U'M'));
  EXPECT_EQ(editor.text(), original);
  EXPECT_NE(editor.message().find("not :invertible"), std::string::npos) << editor.message();
  EXPECT_NE(screen(editor).find("simpleCorner is not :invertible"), std::string::npos);
  // N on the first changes nothing (0, 1, 2 already).
  editor.handle(Key::of(U'N'));
  EXPECT_EQ(editor.text(), original);
  editor.handle(Key::of(U'}'));
  editor.handle(Key::of(U'N'));
  std::string shown = screen(editor);
  EXPECT_NE(shown.find("1: -> 2 if"), std::string::npos) << shown;
  EXPECT_NE(shown.find("2: finish if"), std::string::npos) << shown;
  const std::size_t second = original.find("(setplay :name mirrorCorner");
  EXPECT_EQ(editor.text().substr(0, second), original.substr(0, second));
  EXPECT_EQ(editor.text().find("(step :id 7"), std::string::npos);
  // Mirror: every y negated in the second setplay only.
  const std::string renumbered = editor.text();
  editor.handle(Key::of(U'M'));
  EXPECT_EQ(editor.text().substr(0, second), original.substr(0, second));
  EXPECT_NE(editor.text().substr(second).find("(at cornerP (pt :x 52 :y -34))"), std::string::npos) << editor.text();
  EXPECT_NE(editor.message().find("mirrored mirrorCorner"), std::string::npos);
  shown = screen(editor);
  EXPECT_NE(shown.find("cornerP    (pt :x 52 :y -34)"), std::string::npos) << shown;
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(editor.text(), renumbered);
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(editor.text(), original);
}

TEST_F(EditorTest, DirectivesAreAddedEditedAndRemovedInTheInspector) {
  Editor editor = open();
  editor.handle(Key::of(U'i'));
  auto rows = editor.inspector_rows();
  // Step 0: id waitTime abortTime leadPlayer condition, 3 participants, -> 1 and its 2 directives.
  ASSERT_EQ(rows.size(), 11u);
  EXPECT_EQ(rows[9].kind, InspectorRow::Kind::directive);
  EXPECT_EQ(rows[9].value, "(do :players (list cornerP) :actions (list (bto :players (list receiver))))");
  std::string shown = screen(editor);
  EXPECT_NE(shown.find("  dir 2    (do :players (list receiver)"), std::string::npos) << shown;
  // Edit directive 2 in place: the prompt starts with its text.
  for (int i = 0; i < 10; ++i) editor.handle(Key::of(KeyKind::down));
  EXPECT_NE(editor.keys_hint().find("Enter edit directive"), std::string::npos);
  editor.handle(Key::of(KeyKind::enter));
  ASSERT_EQ(editor.mode(), Mode::prompt);
  EXPECT_NE(screen(editor).find("directive 2 of the transition: (do :players (list receiver) :actions (list (intercept)))"),
            std::string::npos);
  for (int i = 0; i < 13; ++i) editor.handle(Key::of(KeyKind::backspace));  // "(intercept)))"
  type(editor, "(receiveBall)))");
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_NE(editor.text().find("(do :players (list receiver) :actions (list (receiveBall)))"), std::string::npos)
      << editor.message();
  const std::string edited = editor.text();
  // Add one from a fragment, on the transition row.
  editor.handle(Key::of(KeyKind::up));
  editor.handle(Key::of(KeyKind::up));
  ASSERT_EQ(editor.inspector_rows()[8].kind, InspectorRow::Kind::transition);
  editor.handle(Key::of(U'A'));
  ASSERT_EQ(editor.mode(), Mode::prompt);
  type(editor, "(do :players (list shooter) :actions (list (pos :region (pt :x 40 :y 5))))");
  editor.handle(Key::of(KeyKind::enter));
  rows = editor.inspector_rows();
  ASSERT_EQ(rows.size(), 12u) << editor.message();
  EXPECT_EQ(rows[11].value, "(do :players (list shooter) :actions (list (pos :region (pt :x 40 :y 5))))");
  shown = screen(editor);
  EXPECT_NE(shown.find("  dir 3    (do :players (list shooter)"), std::string::npos) << shown;
  // A fragment that is not a directive is refused with the engine's reason.
  editor.handle(Key::of(U'A'));
  type(editor, "(do :players");
  editor.handle(Key::of(KeyKind::enter));
  EXPECT_EQ(editor.inspector_rows().size(), 12u);
  EXPECT_EQ(editor.message().rfind("directive added: ", 0), 0u) << editor.message();
  // Remove directive 1 (the pass; the new directive is chosen, two rows below), then undo the three edits.
  editor.handle(Key::of(KeyKind::up));
  editor.handle(Key::of(KeyKind::up));
  EXPECT_NE(editor.keys_hint().find("X remove directive"), std::string::npos);
  editor.handle(Key::of(U'X'));
  EXPECT_EQ(editor.text().find("(bto :players (list receiver))"), std::string::npos);
  EXPECT_EQ(editor.inspector_rows().size(), 11u);
  EXPECT_NE(editor.message().find("directive 1 removed"), std::string::npos) << editor.message();
  editor.handle(Key::of(U'u'));
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(editor.text(), edited);
  editor.handle(Key::of(U'u'));
  EXPECT_EQ(editor.text(), corner);
}

TEST_F(EditorTest, HelpShowsTheKeySheet) {
  Editor editor = open();
  editor.handle(Key::of(U'?'));
  EXPECT_NE(screen(editor).find("Key sheet"), std::string::npos);
  editor.handle(Key::of(U'x'));
  EXPECT_EQ(editor.mode(), Mode::normal);
}

}  // namespace
}  // namespace setplay::tui
