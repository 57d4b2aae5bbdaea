// Keys and the mouse, mode by mode: the prompt, the confirmations, and the panes' keys
// (programs/tui/src/keys.cpp's table) to the editor's commands; a click selects a step or a
// participant, a drag moves it. The save conflict's and the library's keys are
// editor_files.cpp's, the preview's editor_preview.cpp's.
#include <algorithm>
#include <cmath>

#include "editor_parts.hpp"
#include "setplay/tui/editor.hpp"
#include "setplay/tui/formation_editor.hpp"
#include "setplay/tui/keys.hpp"

namespace setplay::tui {
namespace {

double round_half(double value) { return std::round(value * 2) / 2; }

}  // namespace

// ------------------------------------------------------------------- modes
void Editor::prompt(std::string label, std::string initial, std::function<void(const std::string&)> done) {
  mode_before_prompt_ = mode_;
  mode_ = Mode::prompt;
  prompt_label_ = std::move(label);
  prompt_text_ = std::move(initial);
  prompt_done_ = std::move(done);
}

void Editor::request_quit() {
  if (dirty()) mode_ = Mode::confirm_quit;
  else quit_ = true;
}

void Editor::handle(const Key& key) {
  handle_key(key);
  // A changed text (or setplay) gets a live run once the screen has shown this key.
  if (live_ && mode_ != Mode::formation && mode_ != Mode::library &&
      (live_for_ != text_ || live_status_.empty())) {
    live_due_ = true;
    live_wait_ = true;
  }
}

void Editor::handle_key(const Key& key) {
  redraw_ = true;
  if (key.kind == KeyKind::resize) return;
  if (mode_ == Mode::formation && formation_) {
    // The one key sheet (its "Strategy files" lines), as from the setplay panes.
    if (key.kind == KeyKind::character && action_for(KeyMode::panes, key.ch) == Action::help && !formation_->dragging()) {
      mode_before_prompt_ = mode_;
      mode_ = Mode::help;
      return;
    }
    switch (formation_->handle(key)) {
      case FormationEditor::Outcome::quit: quit_ = true; break;
      case FormationEditor::Outcome::library:
        if (!library_dir_.empty()) {
          formation_.reset();
          refresh_library();
          mode_ = Mode::library;
        }
        break;
      case FormationEditor::Outcome::stay: break;
    }
    return;
  }
  if (mode_ != Mode::prompt && mode_ != Mode::help && key.kind == KeyKind::character && action_for(KeyMode::panes, key.ch) == Action::help) {
    mode_before_prompt_ = mode_;
    mode_ = Mode::help;
    return;
  }
  switch (mode_) {
    case Mode::help:
      mode_ = mode_before_prompt_;
      return;
    case Mode::prompt: {
      if (key.kind == KeyKind::escape) {
        mode_ = mode_before_prompt_;
        message_ = "cancelled";
      } else if (key.kind == KeyKind::enter) {
        mode_ = mode_before_prompt_;
        auto done = std::move(prompt_done_);
        done(prompt_text_);
      } else if (key.kind == KeyKind::backspace) {
        while (!prompt_text_.empty() && (static_cast<unsigned char>(prompt_text_.back()) & 0xC0) == 0x80) prompt_text_.pop_back();
        if (!prompt_text_.empty()) prompt_text_.pop_back();
      } else if (key.kind == KeyKind::character && key.ch >= 0x20 && key.ch != 0x7f) {
        append_utf8(prompt_text_, key.ch);
      } else if (key.kind == KeyKind::character && key.ch == ctrl('c')) {
        mode_ = mode_before_prompt_;
      }
      return;
    }
    case Mode::confirm_quit:
      if (key.kind == KeyKind::character && (key.ch == U'y' || key.ch == U'q')) quit_ = true;
      else if (key.kind == KeyKind::character && key.ch == U's') {
        mode_ = Mode::normal;
        save();
        if (!dirty()) quit_ = true;
      } else mode_ = library_dir_.empty() || !path_.empty() ? Mode::normal : Mode::library;
      return;
    case Mode::confirm_delete:
      if (key.kind == KeyKind::character && key.ch == U'y') {
        if (const Result<void> removed = host_.remove_file(library_path(pending_delete_)))
          message_ = "deleted " + pending_delete_;
        else message_ = "delete: " + removed.error().message, message_is_error_ = true;
        refresh_library();
      } else {
        message_ = "not deleted";
      }
      mode_ = Mode::library;
      return;
    case Mode::confirm_recreate:
      mode_ = Mode::normal;
      if (key.kind == KeyKind::character && key.ch == U'y') {
        write_now(path_);
      } else {
        message_ = "not saved: " + path_ + " stays deleted";
        message_is_error_ = true;
      }
      return;
    case Mode::conflict: handle_conflict(key); return;
    case Mode::library: handle_library(key); return;
    case Mode::preview: handle_preview(key); return;
    case Mode::normal: handle_normal(key); return;
    case Mode::formation: return;
  }
}

void Editor::handle_normal(const Key& key) {
  if (key.kind == KeyKind::mouse) {
    handle_mouse(key);
    return;
  }
  const Setplay* play = setplay();
  const std::uint32_t step_index = static_cast<std::uint32_t>(step_);
  // Keys that work in every pane: programs/tui/src/keys.cpp's table.
  if (key.kind == KeyKind::character) {
    if (const auto action = action_for(KeyMode::panes, key.ch)) switch (*action) {
      case Action::quit: request_quit(); return;
      case Action::undo: undo(); return;
      case Action::redo: redo(); return;
      case Action::save: save(); return;
      case Action::external_editor: open_external_editor(); return;
      case Action::preview: start_preview(); return;
      case Action::live: toggle_live(); return;
      case Action::previous_step: if (step_ > 0) select_step(step_ - 1); return;
      case Action::next_step: select_step(step_ + 1); return;
      case Action::focus_field: focus_ = Focus::field; return;
      case Action::focus_inspector: focus_ = focus_ == Focus::inspector ? Focus::field : Focus::inspector; return;
      case Action::focus_problems: focus_ = focus_ == Focus::diagnostics ? Focus::field : Focus::diagnostics; return;
      case Action::focus_text: focus_ = focus_ == Focus::text ? Focus::field : Focus::text; return;
      case Action::library:
        if (!library_dir_.empty()) {
          if (dirty()) {
            message_ = "unsaved changes: s saves, u undoes them";
            message_is_error_ = true;
          } else {
            refresh_library();
            mode_ = Mode::library;
          }
        }
        return;
      case Action::add_step:
        if (play) run_command(edit::AddStep{play_index(), play->steps.empty() ? std::nullopt : std::optional<std::uint32_t>(step_index)}, "step added");
        if (play && !has_errors(parsed_.diagnostics)) select_step(setplay()->steps.size() - 1);
        return;
      case Action::remove_step:
        if (step()) run_command(edit::RemoveStep{{play_index(), step_index}}, "step " + std::to_string(step()->id) + " removed");
        return;
      case Action::add_participant:
        if (step())
          prompt("add participant (role)", "", [this, step_index](const std::string& role) {
            if (role.empty()) return;
            const Vec2 centre{0, 0};
            run_command(edit::AddParticipant{{play_index(), step_index}, role_ref(role), centre.x, centre.y}, role + " added");
          });
        return;
      case Action::remove_participant:
        if (step() && participant_)
          run_command(edit::RemoveParticipant{{play_index(), step_index, static_cast<std::uint32_t>(*participant_)}}, "participant removed");
        return;
      case Action::add_transition:
        if (step())
          prompt("add transition (step id, finish or abort)", "", [this, step_index](const std::string& value) {
            edit::AddTransition command{{play_index(), step_index}, TransitionKind::next_step, 0};
            if (value == "finish") command.kind = TransitionKind::finish;
            else if (value == "abort") command.kind = TransitionKind::abort;
            else {
              try {
                command.next_step = static_cast<std::uint32_t>(std::stoul(value));
              } catch (const std::exception&) {
                message_ = "transition: `" + value + "` is not a step id, finish or abort";
                message_is_error_ = true;
                return;
              }
            }
            run_command(command, "transition added");
          });
        return;
      case Action::remove_selected: {
        const auto rows = inspector_rows();
        if (focus_ == Focus::inspector && inspector_row_ < rows.size() && rows[inspector_row_].kind == InspectorRow::Kind::directive)
          remove_directive();
        else if (focus_ == Focus::inspector && inspector_row_ < rows.size() && rows[inspector_row_].kind == InspectorRow::Kind::transition)
          run_command(edit::RemoveTransition{{play_index(), step_index, rows[inspector_row_].index}}, "transition removed");
        else message_ = "select a transition or a directive in the inspector (i) first";
        return;
      }
      case Action::add_directive: add_directive(); return;
      case Action::previous_setplay: if (setplay_count() > 1) select_setplay(setplay_ + setplay_count() - 1); else choose_setplay(); return;
      case Action::next_setplay: if (setplay_count() > 1) select_setplay(setplay_ + 1); else choose_setplay(); return;
      case Action::choose_setplay: choose_setplay(); return;
      case Action::renumber: if (play) run_command(edit::RenumberSteps{play_index()}, "steps renumbered 0, 1, 2 ... (nextSteps follow)"); return;
      case Action::mirror: mirror(); return;
      default: break;
    }
  }
  if (key.kind == KeyKind::escape) {
    focus_ = Focus::field;
    return;
  }
  if (key.kind == KeyKind::tab || key.kind == KeyKind::backtab) {
    cycle_participant(key.kind == KeyKind::tab ? 1 : -1);
    return;
  }
  if (key.kind == KeyKind::page_up) {
    if (focus_ == Focus::text) text_top_ = std::max(0, text_top_ - 10);
    else if (step_ > 0) select_step(step_ - 1);
    return;
  }
  if (key.kind == KeyKind::page_down) {
    if (focus_ == Focus::text) text_top_ += 10;
    else select_step(step_ + 1);
    return;
  }
  const edit::NudgeSize size = key.shift ? edit::NudgeSize::coarse : edit::NudgeSize::normal;
  switch (focus_) {
    case Focus::field:
      if (key.kind == KeyKind::left) move_selected(edit::Direction::left, size);
      else if (key.kind == KeyKind::right) move_selected(edit::Direction::right, size);
      else if (key.kind == KeyKind::up) move_selected(edit::Direction::up, size);
      else if (key.kind == KeyKind::down) move_selected(edit::Direction::down, size);
      return;
    case Focus::inspector: {
      const std::size_t rows = inspector_rows().size();
      if (key.kind == KeyKind::up && inspector_row_ > 0) --inspector_row_;
      else if (key.kind == KeyKind::down && inspector_row_ + 1 < rows) ++inspector_row_;
      else if (key.kind == KeyKind::enter) edit_inspector_row();
      else if (key.kind == KeyKind::character && key.ch == U'R') retarget_transition();
      const auto all = inspector_rows();
      if (inspector_row_ < all.size() && all[inspector_row_].kind == InspectorRow::Kind::participant)
        participant_ = all[inspector_row_].index;
      return;
    }
    case Focus::diagnostics:
      if (key.kind == KeyKind::up && diagnostic_ > 0) --diagnostic_;
      else if (key.kind == KeyKind::down && diagnostic_ + 1 < diagnostics_.size()) ++diagnostic_;
      else if (key.kind == KeyKind::enter) jump_to_diagnostic();
      return;
    case Focus::text:
      if (key.kind == KeyKind::up) text_top_ = std::max(0, text_top_ - 1);
      else if (key.kind == KeyKind::down) ++text_top_;
      else if (key.kind == KeyKind::home) text_top_ = 0;
      return;
  }
}

void Editor::handle_mouse(const Key& key) {
  const FieldPlacement placement = field_placement(last_width_, last_height_);
  const Step* current = step();
  const render::StepFigure* fig = figure();
  if (!current || !fig) return;
  if (key.mouse == MouseKind::press) {
    drag_.reset();
    // A click in the step list selects that step.
    const Rect steps = layout(last_width_, last_height_).steps;
    if (steps.contains(key.x, key.y) && key.y > steps.y && key.y < steps.y + steps.height - 1) {
      const int rows = steps.height - 2;
      const int first = std::max(0, static_cast<int>(step_) - rows + 1);
      select_step(static_cast<std::size_t>(first + key.y - steps.y - 1));
      return;
    }
    if (!placement.area.contains(key.x, key.y)) return;
    // The participant whose label covers the cell, else the nearest within 2 cells.
    std::optional<std::size_t> best;
    double best_distance = 3;
    for (std::size_t i = 0; i < current->participants.size(); ++i) {
      const PlayerRef& ref = current->participants[i].player;
      const std::string label = player_label(ref);
      for (const auto& player : fig->players) {
        if (player.label != label || !player.known) continue;
        const auto cell = placement.to_cell(player.position);
        if (!cell) continue;
        const double d = (key.y == cell->second && (key.x == cell->first || key.x == cell->first + 1))
                             ? 0 : std::hypot(key.x - cell->first, 2.0 * (key.y - cell->second));
        if (d < best_distance) best_distance = d, best = i;
      }
    }
    if (!best) return;
    participant_ = best;
    drag_ = Drag{*best, placement.to_field(key.x, key.y)};
    focus_ = Focus::field;
    return;
  }
  if (!drag_) return;
  const Vec2 at = placement.to_field(std::clamp(key.x, placement.area.x, placement.area.x + placement.area.width - 1),
                                     std::clamp(key.y, placement.area.y, placement.area.y + placement.area.height - 1));
  drag_->position = {round_half(at.x), round_half(at.y)};
  if (key.mouse == MouseKind::release) {
    const Drag done = *drag_;
    drag_.reset();
    const std::string label = print(current->participants[done.participant].player);
    run_command(edit::MoveParticipant{{play_index(), static_cast<std::uint32_t>(step_), static_cast<std::uint32_t>(done.participant)},
                                      done.position.x, done.position.y},
                label + " dragged to (" + print_number(done.position.x) + ", " + print_number(done.position.y) + ")");
  }
}

}  // namespace setplay::tui
