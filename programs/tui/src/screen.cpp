// The editor drawn into a grid: the layout of the panes for a terminal size, and each
// pane as a pure function of the editor's state.
#include <algorithm>
#include <cmath>

#include "editor_parts.hpp"
#include "setplay/tui/editor.hpp"
#include "setplay/tui/formation_editor.hpp"
#include "setplay/tui/keys.hpp"
#include "setplay/tui/line_diff.hpp"

namespace setplay::tui {

// "receiver", or "#7" for an explicit player: the labels render's figures use.
std::string player_label(const PlayerRef& ref) {
  if (ref.is_role()) return ref.role;
  std::string label(1, '#');
  label.append(std::to_string(ref.number));
  return label;
}

namespace {

constexpr int kMinWidth = 60, kMinHeight = 20;

std::string transition_summary(const Transition& t) {
  std::string out = t.kind == TransitionKind::next_step ? "-> " : t.kind == TransitionKind::finish ? "finish" : "abort";
  if (t.kind == TransitionKind::next_step) out.append(std::to_string(t.next_step));
  if (t.condition) out += " if " + print(*t.condition);
  return out;
}



// A long single-line summary cut to the pane with an ellipsis.
std::string fit(std::string text, int width, bool ascii) {
  for (char& c : text)
    if (c == '\n' || c == '\t') c = ' ';
  std::size_t cells = 0, pos = 0, cut = 0;
  while (pos < text.size()) {
    decode_utf8(text, pos);
    ++cells;
    if (static_cast<int>(cells) == std::max(0, width - 1)) cut = pos;
  }
  if (static_cast<int>(cells) <= width) return text;
  return text.substr(0, cut) + (ascii ? "~" : "…");
}

}  // namespace

Editor::Layout Editor::layout(int width, int height) const {
  Layout out;
  out.title = {0, 0, width, 1};
  out.message = {0, height - 2, width, 1};
  out.status = {0, height - 1, width, 1};
  const int top = 1, content = height - 3;
  const int right = std::clamp(width * 36 / 100, 30, 52);
  const int left = width - right;
  // The field keeps its proportions: rows = columns * (width / length) / 2.
  const double ratio = (profile_->width + 4) / (profile_->length + 4);
  int field_rows = std::min(content - 2, static_cast<int>(std::lround((left - 2) * ratio / 2)));
  // A tall terminal keeps ten rows for the text view below the field.
  if (content >= 30) field_rows = std::min(field_rows, content - 12);
  const int rest = content - (field_rows + 2);
  if (focus_ == Focus::text && rest < 10) {
    out.text = {0, top, left, content};
    out.text_shown = true;
  } else {
    out.field = {0, top, left, field_rows + 2};
    if (rest >= 4) {
      out.text = {0, top + field_rows + 2, left, rest};
      out.text_shown = true;
    }
  }
  const Setplay* play = setplay();
  const int steps = play ? static_cast<int>(play->steps.size()) : 0;
  const int steps_rows = std::clamp(steps + 2, 4, content / 3);
  const int diagnostics_rows = std::max(4, content / 4);
  out.steps = {left, top, right, steps_rows};
  out.inspector = {left, top + steps_rows, right, content - steps_rows - diagnostics_rows};
  out.diagnostics = {left, top + content - diagnostics_rows, right, diagnostics_rows};
  return out;
}

FieldPlacement Editor::field_placement(int width, int height) const {
  const Layout l = layout(width, height);
  return place_field(*profile_, {l.field.x + 1, l.field.y + 1, std::max(0, l.field.width - 2), std::max(0, l.field.height - 2)},
                     options_.ascii);
}

FieldScene Editor::field_scene() const {
  FieldScene scene;
  const render::StepFigure* fig = nullptr;
  if (mode_ == Mode::preview && preview_ && preview_frame_ < preview_->frames.size()) {
    const PreviewFrame& frame = preview_->frames[preview_frame_];
    if (frame.step)
      for (std::size_t i = 0; i < figures_.size(); ++i)
        if (figures_[i].step_id == *frame.step) fig = &figures_[i];
    if (fig) scene.regions = fig->regions;
    for (const auto& player : frame.players) {
      FieldMarker marker;
      marker.position = player.position;
      if (player.team == Team::opp) {
        marker.label = std::to_string(player.number);
        marker.style = Style::opponent;
      } else {
        marker.label = player.role.empty() ? std::to_string(player.number) : role_initials(player.role);
        marker.style = player.number == frame.lead ? Style::our_lead : Style::our;
      }
      scene.players.push_back(marker);
    }
    scene.ball = frame.ball;
    return scene;
  }
  fig = figure();
  const Step* current = step();
  if (!fig) return scene;
  scene.regions = fig->regions;
  scene.arrows = fig->arrows;
  scene.ball = fig->ball;
  std::string selected_label, lead_label;
  if (current && participant_ && *participant_ < current->participants.size())
    selected_label = player_label(current->participants[*participant_].player);
  if (current && current->lead_player) lead_label = player_label(*current->lead_player);
  for (const auto& player : fig->players) {
    if (!player.known) continue;
    FieldMarker marker;
    // Explicit opponents are labelled "opp #3": their number is the marker.
    marker.label = player.team == Team::opp ? player.label.substr(player.label.rfind('#') + 1) : role_initials(player.label);
    marker.position = player.position;
    marker.style = player.team == Team::opp ? Style::opponent
                   : player.label == selected_label ? Style::our_selected
                   : player.label == lead_label ? Style::our_lead : Style::our;
    if (drag_ && player.label == selected_label) marker.position = drag_->position;
    scene.players.push_back(marker);
  }
  // The scenario's opponents (and its ball when the step places none).
  if (scenario_) {
    for (const auto& opponent : scenario_->opponents)
      scene.players.push_back({std::to_string(opponent.number), {opponent.x, opponent.y}, Style::opponent});
    if (!scene.ball) scene.ball = scenario_->ball;
  }
  // The selected participant is drawn last, on top of any neighbour.
  std::stable_partition(scene.players.begin(), scene.players.end(), [](const FieldMarker& m) { return m.style != Style::our_selected; });
  return scene;
}

std::string Editor::keys_hint() const {
  switch (mode_) {
    case Mode::library: return "Up/Down choose  Enter open  n new  c duplicate  D delete  ? keys  q quit";
    case Mode::help: return "any key closes the key sheet";
    case Mode::prompt: return "Enter accept  Esc cancel  Backspace erase";
    case Mode::confirm_quit: return "unsaved changes: y discard and quit  s save and quit  Esc stay";
    case Mode::confirm_delete: return "delete " + pending_delete_ + "? y delete  any other key keeps it";
    case Mode::confirm_recreate: return path_ + " was deleted on disk: y write it again  any other key cancels";
    case Mode::conflict: return "changed on disk: r reload  c save as a copy  o overwrite  Esc cancel";
    case Mode::preview: return "Space play/pause  . , one cycle  Left/Right scrub  +/- speed  Home/End  p/Esc close";
    case Mode::formation: return "the formation editor's keys are on its status line";
    case Mode::normal: break;
  }
  // A file of several setplays: which one, and how to change it, comes first.
  const std::string several = setplay_count() > 1 ? "{ } setplay " + std::to_string(setplay_ + 1) + "/" +
                                                        std::to_string(setplay_count()) + "  " : std::string();
  switch (focus_) {
    case Focus::field:
      // The most used first: at 80 columns the end is cut.
      return several + field_hint();
    case Focus::inspector: {
      const auto rows = inspector_rows();
      const bool on_directive = inspector_row_ < rows.size() && rows[inspector_row_].kind == InspectorRow::Kind::directive;
      const bool on_transition = inspector_row_ < rows.size() && rows[inspector_row_].kind == InspectorRow::Kind::transition;
      if (on_directive) return several + "Up/Down field  Enter edit directive  X remove directive  A add directive  Esc field  u undo  s save  ? keys";
      if (on_transition) return several + "Up/Down field  Enter edit condition  A add directive  R retarget  X remove transition  Esc field  u undo  ? keys";
      return several + "Up/Down field  Enter edit  Esc field  u undo  s save  ? keys";
    }
    case Focus::diagnostics: return "Up/Down choose  Enter jump to the place  Esc field  e $EDITOR  ? keys";
    case Focus::text: return "Up/Down PgUp/PgDn scroll  Home top  Esc field  e $EDITOR  ? keys";
  }
  return {};
}

void Editor::render(Grid& grid) const {
  last_width_ = grid.width();
  last_height_ = grid.height();
  redraw_ = false;
  grid.clear();
  const bool ascii = options_.ascii;
  if (grid.width() < kMinWidth || grid.height() < kMinHeight) {
    const std::string lines[] = {"terminal too small: " + std::to_string(grid.width()) + "x" + std::to_string(grid.height()),
                                 "setplay tui needs at least " + std::to_string(kMinWidth) + "x" + std::to_string(kMinHeight),
                                 "(80x24 or more is best); q quits"};
    for (int i = 0; i < 3; ++i) grid.text(0, i, lines[i], i == 0 ? Style::error : Style::normal);
    return;
  }
  if (mode_ == Mode::formation && formation_) {
    formation_->render(grid);
    return;
  }
  if (mode_ == Mode::help) {
    render_help(grid);
    return;
  }
  if (mode_ == Mode::library || (mode_ == Mode::prompt && mode_before_prompt_ == Mode::library) ||
      mode_ == Mode::confirm_delete) {
    render_library(grid);
    render_status(grid);
    return;
  }
  const Layout l = layout(grid.width(), grid.height());
  // Title: file, state, setplay, profile and why.
  const Setplay* play = setplay();
  std::string title = " setplay tui  " + (path_.empty() ? std::string("(no file)") : path_) + (dirty() ? " [modified]" : "");
  if (disk_.changed()) title += " [changed on disk]";
  if (play) title += "  setplay " + play->name;
  if (play && setplay_count() > 1) title += " (" + std::to_string(setplay_ + 1) + " of " + std::to_string(setplay_count()) + ")";
  title += "  field " + profile_name_ + " (" + profile_source_ + ")";
  grid.fill(l.title, U' ', Style::title);
  grid.text(0, 0, title, Style::title);

  if (l.field.width > 0) {
    const bool previewing = mode_ == Mode::preview && preview_;
    std::string field_title = "Field";
    if (previewing && preview_frame_ < preview_->frames.size()) {
      const PreviewFrame& frame = preview_->frames[preview_frame_];
      field_title += " - preview cycle " + std::to_string(frame.cycle) + "/" +
                     std::to_string(preview_->frames.back().cycle) + (frame.step ? " step " + std::to_string(*frame.step) : "") +
                     " " + frame.play_mode;
    } else if (const Step* current = step()) {
      field_title += " - step " + std::to_string(current->id);
    }
    grid.frame(l.field, field_title, focus_ == Focus::field ? Style::focus_frame : Style::frame, ascii);
    draw_field(grid, field_placement(grid.width(), grid.height()), *profile_, field_scene(), ascii);
  }
  if (l.text_shown) render_text(grid, l.text);
  render_steps(grid, l.steps);
  render_inspector(grid, l.inspector);
  if (mode_ == Mode::preview) render_preview_log(grid, l.diagnostics);
  else render_diagnostics(grid, l.diagnostics);
  if (mode_ == Mode::conflict) render_conflict(grid);
  render_status(grid);
}

void Editor::render_status(Grid& grid) const {
  const int h = grid.height();
  if (mode_ == Mode::prompt) {
    const std::string line = prompt_label_ + ": " + prompt_text_;
    grid.text(0, h - 2, line, Style::key);
    grid.put(std::min(grid.width() - 1, static_cast<int>(line.size())), h - 2, U'_', Style::key);
  } else {
    grid.text(0, h - 2, message_, message_is_error_ ? Style::error : Style::normal);
    // The live preview's outcome and estimate, at the row's end (after a long message).
    if (!live_status_.empty() && (mode_ == Mode::normal || mode_ == Mode::preview)) {
      const auto cells = [](const std::string& text) {
        int n = 0;
        for (std::size_t pos = 0; pos < text.size(); ++n) decode_utf8(text, pos);
        return n;
      };
      const int x = std::max(cells(message_) + 2, grid.width() - cells(live_status_) - 1);
      if (x < grid.width()) grid.text(x, h - 2, fit(live_status_, grid.width() - x, options_.ascii), Style::dim);
    }
  }
  grid.fill({0, h - 1, grid.width(), 1}, U' ', Style::status);
  grid.text(0, h - 1, fit(keys_hint(), grid.width(), options_.ascii), Style::status);
}

void Editor::render_steps(Grid& grid, const Rect& rect) const {
  const bool ascii = options_.ascii;
  grid.frame(rect, "Steps", Style::frame, ascii);
  const Setplay* play = setplay();
  if (!play) {
    grid.text(rect.x + 1, rect.y + 1, "(no setplay could be read)", Style::dim, rect.width - 2);
    return;
  }
  const int rows = rect.height - 2;
  const int first = std::max(0, static_cast<int>(step_) - rows + 1);
  for (int row = 0; row < rows; ++row) {
    const std::size_t index = static_cast<std::size_t>(first + row);
    if (index >= play->steps.size()) break;
    const Step& s = play->steps[index];
    std::string line = index == step_ ? (ascii ? "> " : "▸ ") : "  ";
    line.append(std::to_string(s.id)).append(":");
    // `;` between transitions, none after the last (issue 26: "finish;").
    for (std::size_t k = 0; k < s.transitions.size(); ++k) line.append(k ? "; " : " ").append(transition_summary(s.transitions[k]));
    if (s.transitions.empty()) line += " (no transitions)";
    grid.text(rect.x + 1, rect.y + 1 + row, fit(line, rect.width - 2, ascii), index == step_ ? Style::selected : Style::normal,
              rect.width - 2);
  }
}

void Editor::render_inspector(Grid& grid, const Rect& rect) const {
  const bool ascii = options_.ascii;
  if (rect.height < 3) return;
  if (mode_ == Mode::preview && preview_) {
    grid.frame(rect, "Preview", Style::frame, ascii);
    const PreviewFrame* frame = preview_frame_ < preview_->frames.size() ? &preview_->frames[preview_frame_] : nullptr;
    std::vector<std::string> lines = {preview_->header, std::string(preview_playing_ ? "playing" : "paused") + " at x" + print_number(preview_speed_)};
    if (frame) lines.push_back("cycle " + std::to_string(frame->cycle) + ", play mode " + frame->play_mode);
    // The outcome from the cycle it was decided in; under a strategy play goes on after it.
    if (frame ? frame->cycle >= preview_->outcome_cycle : preview_frame_ + 1 >= preview_->frames.size())
      lines.push_back("outcome: " + preview_->outcome);
    if (frame && frame->cycle > preview_->outcome_cycle) {
      std::string striker = "none";
      for (const PreviewPlayerState& player : frame->players)
        if (player.team == Team::our && player.team_role == "striker") striker = std::to_string(player.number);
      lines.push_back("formation play, our striker " + striker);
    }
    int y = rect.y + 1;
    for (const auto& line : lines) {
      if (y >= rect.y + rect.height - 1) break;
      grid.text(rect.x + 1, y++, fit(line, rect.width - 2, ascii), line.rfind("outcome", 0) == 0 ? Style::key : Style::normal, rect.width - 2);
    }
    return;
  }
  grid.frame(rect, "Inspector", focus_ == Focus::inspector ? Style::focus_frame : Style::frame, ascii);
  const auto rows = inspector_rows();
  if (rows.empty()) {
    grid.text(rect.x + 1, rect.y + 1, "(no step)", Style::dim, rect.width - 2);
    return;
  }
  const int visible = rect.height - 2;
  const int first = std::max(0, static_cast<int>(inspector_row_) - visible + 1);
  for (int i = 0; i < visible; ++i) {
    const std::size_t index = static_cast<std::size_t>(first + i);
    if (index >= rows.size()) break;
    const InspectorRow& row = rows[index];
    const bool chosen = focus_ == Focus::inspector && index == inspector_row_;
    const bool selected_participant = row.kind == InspectorRow::Kind::participant && participant_ && *participant_ == row.index;
    std::string label = row.label;
    if (label.size() < 10) label.resize(10, ' ');
    Style style = chosen ? Style::selected : selected_participant ? Style::our_selected : Style::normal;
    grid.text(rect.x + 1, rect.y + 1 + i, fit(label + " " + row.value, rect.width - 2, ascii), style, rect.width - 2);
  }
}

void Editor::render_diagnostics(Grid& grid, const Rect& rect) const {
  const bool ascii = options_.ascii;
  grid.frame(rect, "Diagnostics (" + std::to_string(diagnostics_.size()) + ")",
             focus_ == Focus::diagnostics ? Style::focus_frame : Style::frame, ascii);
  if (diagnostics_.empty()) {
    grid.text(rect.x + 1, rect.y + 1, "no findings", Style::dim, rect.width - 2);
    return;
  }
  const SourceMap source(text_);
  const int visible = rect.height - 2;
  const int first = std::max(0, static_cast<int>(diagnostic_) - visible + 1);
  for (int i = 0; i < visible; ++i) {
    const std::size_t index = static_cast<std::size_t>(first + i);
    if (index >= diagnostics_.size()) break;
    const Diagnostic& d = diagnostics_[index];
    const LineColumn place = source.locate(d.span.begin);
    const std::string line = std::to_string(place.line) + ":" + std::to_string(place.column) + " " +
                             (d.severity == Severity::error ? "error" : "warning") + " " + d.code + " " + d.message;
    Style style = d.severity == Severity::error ? Style::error : Style::warning;
    if (focus_ == Focus::diagnostics && index == diagnostic_) style = Style::selected;
    grid.text(rect.x + 1, rect.y + 1 + i, fit(line, rect.width - 2, ascii), style, rect.width - 2);
  }
}

void Editor::render_text(Grid& grid, const Rect& rect) const {
  const bool ascii = options_.ascii;
  grid.frame(rect, "Text", focus_ == Focus::text ? Style::focus_frame : Style::frame, ascii);
  const int visible = rect.height - 2, width = rect.width - 2;
  // Walk to the first shown line, then draw bytes with the flash span lit.
  std::size_t pos = 0;
  int line = 0;
  while (line < text_top_ && pos < text_.size()) {
    const std::size_t nl = text_.find('\n', pos);
    if (nl == std::string::npos) {
      pos = text_.size();
      break;
    }
    pos = nl + 1;
    ++line;
  }
  const int number_width = 4;
  for (int row = 0; row < visible && pos <= text_.size(); ++row) {
    const std::size_t nl = std::min(text_.find('\n', pos), text_.size());
    if (pos == text_.size() && row > 0) break;
    std::string number = std::to_string(line + row + 1);
    number.insert(0, static_cast<std::size_t>(std::max(0, number_width - 1 - static_cast<int>(number.size()))), ' ');
    grid.text(rect.x + 1, rect.y + 1 + row, number, Style::dim, number_width);
    int x = rect.x + 1 + number_width;
    std::size_t at = pos;
    while (at < nl && x < rect.x + 1 + width) {
      const std::size_t begin = at;
      char32_t glyph = decode_utf8(text_, at);
      if (glyph < 0x20 || glyph == 0x7f) glyph = U' ';
      const bool lit = flash_ && begin >= flash_->first && begin < flash_->second;
      grid.put(x++, rect.y + 1 + row, glyph, lit ? Style::flash : Style::normal);
    }
    pos = nl + 1;
  }
}

void Editor::render_preview_log(Grid& grid, const Rect& rect) const {
  const bool ascii = options_.ascii;
  grid.frame(rect, "Events and messages", Style::frame, ascii);
  if (!preview_) return;
  const std::uint32_t cycle = preview_frame_ < preview_->frames.size() ? preview_->frames[preview_frame_].cycle : 0;
  std::vector<const PreviewEvent*> shown;
  for (const auto& event : preview_->events)
    if (event.cycle <= cycle) shown.push_back(&event);
  const int visible = rect.height - 2;
  const std::size_t first = shown.size() > static_cast<std::size_t>(visible) ? shown.size() - static_cast<std::size_t>(visible) : 0;
  int y = rect.y + 1;
  for (std::size_t i = first; i < shown.size(); ++i)
    grid.text(rect.x + 1, y++, fit(std::to_string(shown[i]->cycle) + " " + shown[i]->text, rect.width - 2, ascii),
              shown[i]->message ? Style::key : Style::normal, rect.width - 2);
}

void Editor::render_conflict(Grid& grid) const {
  const bool ascii = options_.ascii;
  const Rect box{2, 3, grid.width() - 4, grid.height() - 7};
  grid.fill(box, U' ', Style::normal);
  grid.frame(box, "The file changed on disk since it was read", Style::error, ascii);
  std::vector<std::pair<std::string, Style>> lines;
  lines.push_back({path_ + ": what differs between the disk (-) and this buffer (+):", Style::normal});
  for (const DiffLine& line : diff_lines(conflict_disk_, text_)) {
    const char* mark = line.kind == DiffLine::Kind::removed ? "- " : line.kind == DiffLine::Kind::added ? "+ " : "  ";
    std::string number = std::to_string(line.line);
    number.insert(0, number.size() < 4 ? 4 - number.size() : 0, ' ');
    lines.push_back({mark + number + " " + line.text, line.kind == DiffLine::Kind::removed ? Style::error
                                                      : line.kind == DiffLine::Kind::added ? Style::our : Style::dim});
  }
  lines.push_back({"", Style::normal});
  lines.push_back({"r reload from disk (u undoes)   c save as a copy   o overwrite   Esc cancel", Style::key});
  const int rows = box.height - 2;
  for (int i = 0; i < rows && i < static_cast<int>(lines.size()); ++i) {
    const auto& [text, style] = i == rows - 1 ? lines.back() : lines[static_cast<std::size_t>(i)];
    grid.text(box.x + 1, box.y + 1 + i, fit(text, box.width - 2, ascii), style, box.width - 2);
  }
}

void Editor::render_library(Grid& grid) const {
  const bool ascii = options_.ascii;
  grid.fill({0, 0, grid.width(), 1}, U' ', Style::title);
  // Strategy files are listed too, but they are not setplays (issue 26).
  const auto strategies = static_cast<std::size_t>(std::count_if(library_files_.begin(), library_files_.end(), [](const std::string& f) {
    return f.ends_with(".strategy.json");
  }));
  const std::size_t setplays = library_files_.size() - strategies;
  const auto plural = [](std::size_t n, const char* one, const char* many) { return std::to_string(n) + " " + (n == 1 ? one : many); };
  grid.text(0, 0, " setplay tui  library " + library_dir_ + "  (" + plural(setplays, "setplay", "setplays") +
                      (strategies ? ", " + plural(strategies, "strategy file", "strategy files") : std::string()) + ")",
            Style::title);
  const Rect list{0, 1, grid.width(), grid.height() - 3};
  grid.frame(list, "Library", Style::focus_frame, ascii);
  const int visible = list.height - 2;
  const int first = std::max(0, static_cast<int>(library_selected_) - visible + 1);
  for (int i = 0; i < visible; ++i) {
    const std::size_t index = static_cast<std::size_t>(first + i);
    if (index >= library_files_.size()) break;
    const bool chosen = index == library_selected_;
    grid.text(2, 2 + i, (chosen ? (ascii ? "> " : "▸ ") : "  ") + library_files_[index], chosen ? Style::selected : Style::normal,
              grid.width() - 4);
  }
  const int h = grid.height();
  if (mode_ == Mode::prompt) return;  // render_status draws the prompt
  grid.text(0, h - 2, message_, message_is_error_ ? Style::error : Style::normal);
}

void Editor::render_help(Grid& grid) const {
  const std::vector<std::string> sheet = key_sheet();
  int y = 0;
  for (const std::string& line : sheet) {
    grid.text(1, y, line, y == 0 ? Style::title : Style::normal, grid.width() - 2);
    ++y;
  }
  grid.fill({0, grid.height() - 1, grid.width(), 1}, U' ', Style::status);
  grid.text(0, grid.height() - 1, keys_hint(), Style::status);
}

}  // namespace setplay::tui
