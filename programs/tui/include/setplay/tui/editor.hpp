// The terminal editor's state and behaviour, apart from any terminal: keys and mouse
// events come in as values, the screen goes out as a Grid (render()), and every file,
// clock and $EDITOR access goes through a Host, so tests drive it in memory.
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "setplay/render/svg.hpp"
#include "setplay/core/edit.hpp"
#include "setplay/eval/variations.hpp"
#include "setplay/exec/semantics.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay/support/result.hpp"
#include "setplay/tui/field_view.hpp"
#include "setplay/tui/grid.hpp"
#include "setplay/tui/patch_history.hpp"
#include "setplay/tui/preview_player.hpp"
#include "setplay/tui/tui.hpp"

namespace setplay::tui {

class FormationEditor;

// ------------------------------------------------------------------------ input
enum class KeyKind : std::uint8_t {
  character, up, down, left, right, page_up, page_down, home, end, enter, escape, tab,
  backtab, backspace, delete_, resize, mouse
};
enum class MouseKind : std::uint8_t { press, drag, release };

struct Key {
  KeyKind kind = KeyKind::character;
  char32_t ch = 0;     // for character (control keys as their codes: Ctrl-R = 0x12)
  bool shift = false;  // arrows with Shift
  MouseKind mouse = MouseKind::press;
  int x = 0, y = 0;    // mouse cell
  static Key of(char32_t c) { return Key{KeyKind::character, c}; }
  static Key of(KeyKind kind, bool shift = false) { return Key{kind, 0, shift}; }
  static Key mouse_at(MouseKind kind, int x, int y) { return Key{KeyKind::mouse, 0, false, kind, x, y}; }
};
constexpr char32_t ctrl(char c) { return static_cast<char32_t>(c & 0x1f); }

// -------------------------------------------------------------------------- host
struct FileStamp {
  std::int64_t mtime_ns = 0;
  std::uint64_t size = 0, inode = 0;
  bool operator==(const FileStamp&) const = default;
};

class Host {
 public:
  virtual ~Host() = default;
  virtual Result<std::string> read_file(const std::string& path) = 0;
  // Atomic, as every writer of this project writes (programs/cli/io.cpp).
  virtual Result<void> write_file(const std::string& path, std::string_view text) = 0;
  virtual Result<void> remove_file(const std::string& path) = 0;
  virtual std::optional<FileStamp> stamp(const std::string& path) = 0;
  virtual bool exists(const std::string& path) = 0;
  virtual bool is_directory(const std::string& path) = 0;
  virtual std::vector<std::string> list_setplays(const std::string& dir) = 0;  // file names, sorted
  // The profile for a file (docs/profiles.md): the option, the sibling scenario, the coordinates.
  virtual ProfileChoice choose_profile(const ParseResult& parsed, const std::string& path,
                                      const std::string& option) = 0;
  // Lets the user edit `text` in $EDITOR (the terminal handed over meanwhile); the
  // edited text, or a Failure saying why that failed.
  virtual Result<std::string> edit_externally(const std::string& text, const std::string& file_name) = 0;
  virtual double now_seconds() = 0;
};

// ------------------------------------------------------------------ the file on disk
// What both terminal editors know of the file their buffer stands for: the text the disk
// held when it was last read or written, its stamp, and whether it changed since. One
// save rule and one watch for the setplay and the formation editor: a file changed or
// deleted on disk since it was read is never overwritten without the user's choice.
class DiskFile {
 public:
  explicit DiskFile(Host& host) : host_(host) {}

  // The disk holds `text` at `path` now: just opened, reloaded or written.
  void holds(const std::string& path, std::string text);
  const std::string& text() const { return text_; }
  bool changed() const { return changed_; }  // changed on disk, not taken in
  void set_changed() { changed_ = true; }

  // What a save finds: the disk as read (write), the file deleted (ask before writing it
  // again), a file that cannot be read, or another text on disk (the user chooses).
  struct Clear {};
  struct Deleted {};
  struct Unreadable {
    std::string message;
  };
  struct Conflict {
    std::string disk;
  };
  using SaveCheck = std::variant<Clear, Deleted, Unreadable, Conflict>;
  SaveCheck before_save(const std::string& path) const;

  // The watch, once per `period` seconds of the host's clock (due), then look: nothing
  // new (the stamp, or the text, is the same), the file gone, or its new text.
  bool due(double period);
  struct Gone {};
  struct Changed {
    std::string disk;
  };
  using Look = std::variant<std::monostate, Gone, Changed>;
  Look look(const std::string& path);

 private:
  Host& host_;
  std::string text_;
  std::optional<FileStamp> stamp_;
  bool changed_ = false;
  double last_look_ = 0;
};

struct EditorOptions {
  bool ascii = false;
  std::string profile_option;  // --profile
  // --semantics: how the preview's robots judge the world (docs/preview.md, "Two semantics")
  exec::SemanticsKind semantics = exec::SemanticsKind::thesis;
};

// ------------------------------------------------------------------------ editor
enum class Focus : std::uint8_t { field, inspector, diagnostics, text };
enum class Mode : std::uint8_t {
  library, normal, help, prompt, confirm_quit, confirm_delete, confirm_recreate, conflict, preview,
  formation  // a strategy file in the FormationEditor (setplay/tui/formation_editor.hpp)
};

// One row of the inspector: a field of the step, a participant or a transition.
struct InspectorRow {
  enum class Kind : std::uint8_t { step_id, wait_time, abort_time, lead, condition, participant, transition, directive } kind;
  std::uint32_t index = 0;  // participant or transition index (a directive's transition)
  std::string label, value;
  std::uint32_t directive = 0;  // for a directive row: its index in the transition's list
};

class Editor {
 public:
  Editor(Host& host, EditorOptions options);
  Editor(Editor&&);
  ~Editor();

  // Opens a file or a folder; a Failure when it cannot be (unreadable, binary, a folder
  // without setplays), whose message names the file: the caller prints it and starts no
  // screen.
  Result<void> open(const std::string& path);

  void handle(const Key& key);
  void tick();                      // polls the file on disk, advances the preview, runs the live preview
  const std::string& live_status() const { return live_status_; }  // "" when off or not run yet
  int timeout_ms() const;           // how long the main loop may wait for a key
  bool quit_requested() const { return quit_; }
  bool wants_redraw() const { return redraw_; }
  void render(Grid& grid) const;    // the whole screen into `grid` (its size is the terminal's)

  // For tests and the status line.
  Mode mode() const { return mode_; }
  Focus focus() const { return focus_; }
  const std::string& text() const { return text_; }
  bool dirty() const;
  const std::string& message() const { return message_; }
  const Diagnostics& diagnostics() const { return diagnostics_; }
  std::optional<std::size_t> selected_participant() const { return participant_; }
  std::size_t selected_step() const { return step_; }
  std::size_t selected_setplay() const { return setplay_; }  // index in the file
  std::size_t setplay_count() const { return parsed_.document.setplays.size(); }
  const std::string& profile_name() const { return profile_name_; }
  std::vector<InspectorRow> inspector_rows() const;
  std::string keys_hint() const;  // the keys that apply now

  // Hit testing of the field pane as laid out by the last render() of a grid this size.
  FieldPlacement field_placement(int width, int height) const;

 private:
  // Where each pane goes for a terminal size (screen.cpp).
  struct Layout {
    Rect title, field, text, steps, inspector, diagnostics, message, status;
    bool text_shown = false;
  };
  Layout layout(int width, int height) const;

  // buffer
  Result<void> load_file(const std::string& path);
  void set_text(std::string text);  // re-parse, re-check, keep the selection in range
  bool run_command(const edit::Command& command, std::string_view what);
  void apply_patch(const edit::Patch& patch);
  void record_patch(const edit::Patch& patch, const edit::Patch& undo);  // applies it as an undo step
  void undo();
  void redo();
  void save();
  void write_now(const std::string& path);
  void reload_from_disk(const std::string& disk);
  void check_disk();
  void open_external_editor();

  // selection and views
  const Setplay* setplay() const;
  std::uint32_t play_index() const { return static_cast<std::uint32_t>(setplay_); }
  void select_setplay(std::size_t index);
  void choose_setplay();  // asks a number or a name
  void mirror();
  void add_directive();
  void remove_directive();
  const Step* step() const;
  const render::StepFigure* figure() const;
  void select_step(std::size_t index);
  void cycle_participant(int delta);
  void move_selected(edit::Direction direction, edit::NudgeSize size);
  void handle_mouse(const Key& key);
  void jump_to_diagnostic();
  void scroll_text_to(std::uint32_t offset);
  void edit_inspector_row();
  void retarget_transition();
  std::string position_text(std::size_t participant) const;  // "40 25": where the field shows it
  FieldScene field_scene() const;

  // modes
  void handle_normal(const Key& key);
  void handle_library(const Key& key);
  void handle_preview(const Key& key);
  void handle_conflict(const Key& key);
  void prompt(std::string label, std::string initial, std::function<void(const std::string&)> done);
  void start_preview();
  void request_quit();
  void refresh_library();
  std::string library_path(const std::string& name) const;

  // rendering parts
  void render_library(Grid& grid) const;
  void render_help(Grid& grid) const;
  void render_steps(Grid& grid, const Rect& rect) const;
  void render_inspector(Grid& grid, const Rect& rect) const;
  void render_diagnostics(Grid& grid, const Rect& rect) const;
  void render_text(Grid& grid, const Rect& rect) const;
  void render_preview_log(Grid& grid, const Rect& rect) const;
  void render_conflict(Grid& grid) const;
  void render_status(Grid& grid) const;

  Host& host_;
  EditorOptions options_;
  bool quit_ = false;
  mutable bool redraw_ = true;
  Mode mode_ = Mode::normal;
  Mode mode_before_prompt_ = Mode::normal;
  Focus focus_ = Focus::field;
  std::string message_;
  bool message_is_error_ = false;

  // the file
  std::string path_;
  std::string text_;
  DiskFile disk_;
  ParseResult parsed_;
  Diagnostics diagnostics_;  // parse errors, then the validator's, by position
  std::string profile_name_, profile_source_;
  const FieldProfile* profile_ = nullptr;
  std::vector<render::StepFigure> figures_;  // one per step, in step order
  PatchHistory history_;
  std::optional<std::pair<std::uint32_t, std::uint32_t>> flash_;  // the last edit's bytes

  // selection
  std::size_t setplay_ = 0;  // which setplay of the file the panes show
  std::size_t step_ = 0;
  std::optional<std::size_t> participant_;
  std::size_t inspector_row_ = 0;
  std::size_t diagnostic_ = 0;
  int text_top_ = 0;  // first line shown
  struct Drag {
    std::size_t participant = 0;
    Vec2 position;
  };
  std::optional<Drag> drag_;
  mutable int last_width_ = 0, last_height_ = 0;

  // prompt
  std::string prompt_label_, prompt_text_;
  std::function<void(const std::string&)> prompt_done_;

  // conflict
  std::string conflict_disk_;

  // the sibling scenario (NAME.scenario.json): its opponents and ball show on the field
  std::optional<preview::Scenario> scenario_;
  std::string scenario_path_, scenario_error_;
  void load_scenario();

  eval::Variations variations_;  // the sibling scenario's, for the live estimate

  // The live preview (`v` turns it off): after a key changes the text, once the screen
  // shows the key's effect and no other key waits, one run to the setplay's end and a
  // quick estimate, on the status line.
  bool live_ = true;
  bool live_due_ = false, live_wait_ = false;
  std::string live_for_, live_status_;
  void handle_key(const Key& key);
  void toggle_live();
  void run_live();

  // preview
  std::optional<PreviewRun> preview_;
  std::size_t preview_frame_ = 0;
  bool preview_playing_ = false;
  double preview_speed_ = 1;
  double preview_clock_ = 0;  // when the current frame was shown

  // library
  std::string library_dir_;
  std::vector<std::string> library_files_;
  std::size_t library_selected_ = 0;
  std::string pending_delete_;

  // a strategy file (NAME.strategy.json) opened: it has the screen and the keys
  std::unique_ptr<FormationEditor> formation_;

 public:
  const FormationEditor* formation_editor() const { return formation_.get(); }
};

}  // namespace setplay::tui
