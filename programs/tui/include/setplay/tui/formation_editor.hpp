// The terminal's formation editor (docs/tui.md, "Strategy files"): a strategy file
// (docs/formations.md) shown on the field with every positioning's home, region and
// target for the ball; the ball and the selected home move with the keys, and the mouse
// drags a home, a corner of the selected region or the ball. Edits are team's strategy
// patches (only the changed numbers), undone by their inverse (a drag is one); saving
// follows the editor's rule: a file changed on disk since it was read is never
// overwritten without the user's choice. Pure like Editor: keys in, a Grid out, files
// through the Host.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "setplay/core/edit.hpp"
#include "setplay/team/strategy_edit.hpp"
#include "setplay/team/strategy.hpp"
#include "setplay/core/vocabulary.hpp"
#include "setplay/tui/editor.hpp"
#include "setplay/tui/field_view.hpp"
#include "setplay/tui/grid.hpp"
#include "setplay/tui/patch_history.hpp"

namespace setplay::tui {

class FormationEditor {
 public:
  FormationEditor(Host& host, bool ascii);

  // Reads and decodes the file; a Failure whose message is "FILE: /pointer: why; not
  // opened" (where: FILE) otherwise.
  Result<void> open(const std::string& path);

  enum class Outcome { stay, quit, library };
  Outcome handle(const Key& key);
  void tick();  // follows the file on disk
  void render(Grid& grid) const;

  // For tests and the status line.
  const std::string& text() const { return text_; }
  bool dirty() const { return text_ != disk_.text(); }
  const std::string& message() const { return message_; }
  team::Vec ball() const { return ball_; }
  std::size_t selected() const { return selected_; }
  const team::Strategy& strategy() const { return strategy_; }
  const team::Formation& formation() const { return strategy_.formations[formation_]; }
  bool dragging() const { return drag_.has_value(); }
  // The field pane's cells <-> metres for a screen this size (hit testing of the mouse).
  FieldPlacement field_placement(int width, int height) const;

 private:
  void set_text(std::string text);  // decodes; keeps the selection in range
  bool run(const team::StrategyCommand& command, const std::string& what);
  void move_home(double dx, double dy);
  void move_ball(double dx, double dy);
  void change_attraction(double dx, double dy);
  void move_priority(int delta);
  void handle_mouse(const Key& key);
  void drag_to(Vec2 at);   // applies the drag at `at` (metres), from its base text
  void end_drag();         // records the drag as one undo step
  void undo();
  void redo();
  void save();
  void write_now();
  void reload(const std::string& disk);
  void check_disk();
  team::FormationGrid grid() const;  // of the file's profile

  Host& host_;
  bool ascii_ = false;
  std::string path_, text_;
  DiskFile disk_;
  std::optional<std::string> conflict_disk_;  // a save found this on disk: r reload, w overwrite
  bool confirm_quit_ = false;
  bool confirm_recreate_ = false;  // s found the file deleted on disk: y writes it again
  team::Strategy strategy_;
  const FieldProfile* profile_ = nullptr;
  std::size_t formation_ = 0, selected_ = 0;
  bool ball_mode_ = false;  // the arrows move the ball instead of the home
  team::Vec ball_;
  PatchHistory history_;
  // A mouse drag: what it holds, and the text when the button went down. Each motion
  // applies the command to that text (so the targets follow), and the release records
  // the last patch as one undo step.
  struct Drag {
    enum class What : std::uint8_t { home, corner, ball } what = What::ball;
    std::size_t positioning = 0;
    team::Bound corner_x = team::Bound::min, corner_y = team::Bound::min;
    std::string base;
    edit::Patch patch, undo;  // base -> text_ and back; empty before a motion changed it
    std::string done;         // the message of the release
  };
  std::optional<Drag> drag_;
  mutable int last_width_ = 0, last_height_ = 0;  // the last render's size, for the mouse
  std::string message_;
  bool message_is_error_ = false;
};

}  // namespace setplay::tui
