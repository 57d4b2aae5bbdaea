// The terminal editor's key table (programs/tui/src/keys.cpp): one action per key and mode, the
// `?` sheet docs/tui.md shows, the status-line hint written from it (issue 26). The keys
// it shares with the browser are checked by programs/web/tests/unit/keymap.test.mjs.
#include <gtest/gtest.h>

#include <fstream>
#include <set>
#include <sstream>

#include "setplay/tui/editor.hpp"
#include "setplay/tui/keys.hpp"

namespace setplay::tui {
namespace {

TEST(Keys, EveryKeyHasOneActionInItsMode) {
  std::set<std::pair<KeyMode, char32_t>> seen;
  for (const KeyRow& row : key_rows()) {
    for (char32_t key : row.keys) {
      EXPECT_TRUE(seen.insert({row.mode, key}).second) << row.name << " binds a key another row has";
      EXPECT_EQ(action_for(row.mode, key), row.action) << row.name;
    }
    EXPECT_EQ(&row_of(row.action), &row) << row.name << ": one row per action";
  }
  EXPECT_EQ(action_for(KeyMode::panes, U'v'), Action::live);
  EXPECT_EQ(action_for(KeyMode::panes, U'j'), Action::focus_problems);
  EXPECT_FALSE(action_for(KeyMode::panes, U'~').has_value());
}

TEST(Keys, TheSheetInDocsIsTheOneTheEditorDraws) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/docs/tui.md");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string doc = buffer.str();
  const std::string open = "```text\n Key sheet";
  const auto begin = doc.find(open);
  ASSERT_NE(begin, std::string::npos) << "docs/tui.md shows the key sheet in a ```text block";
  const auto end = doc.find("\n```", begin + 8);
  std::string expected;
  for (const std::string& line : key_sheet()) expected += (line.empty() ? "" : " " + line) + "\n";
  EXPECT_EQ(doc.substr(begin + 8, end + 1 - (begin + 8)), expected);
}

TEST(Keys, TheFieldHintNamesTheTablesKeys) {
  const std::string hint = field_hint();
  for (const char* part : {"u undo", "s save", "p preview", "v live", "q quit", "n/D step", "i g t panes"})
    EXPECT_NE(hint.find(part), std::string::npos) << part << " in " << hint;
}

}  // namespace
}  // namespace setplay::tui
