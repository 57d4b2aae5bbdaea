// The terminal's formation editor (setplay/tui/formation_editor.hpp).
#include "setplay/tui/formation_editor.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "setplay/core/setplay.hpp"
#include "setplay/tui/field_view.hpp"

namespace setplay::tui {

namespace {

constexpr double kDiskPollSeconds = 0.5;

std::string metres(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.2f", v);
  std::string out = buffer;
  while (out.back() == '0') out.pop_back();
  if (out.back() == '.') out.pop_back();
  return out == "-0" ? "0" : out;
}

std::string pair_text(team::Vec v) {
  std::string out = "(";
  out += metres(v.x);
  out += ", ";
  out += metres(v.y);
  out += ')';
  return out;
}

// Keys and drags alike go to team's formation grid, the browser's too (handleValue,
// programs/web/src/strategy.js, reads it from GET /api/profiles).
using team::snap_to_grid;

std::vector<Vec2> rectangle(const team::Rect& r) {
  return {{r.min.x, r.min.y}, {r.max.x, r.min.y}, {r.max.x, r.max.y}, {r.min.x, r.max.y}};
}

}  // namespace

FormationEditor::FormationEditor(Host& host, bool ascii) : host_(host), ascii_(ascii), disk_(host) {}

Result<void> FormationEditor::open(const std::string& path) {
  auto text = host_.read_file(path);
  if (!text) return text.error();
  auto decoded = team::decode_strategy(*text, profile_names());
  if (!decoded) return Failure{path + ": " + describe(decoded.error()) + "; not opened", path};
  path_ = path;
  disk_.holds(path, *text);
  history_.clear();
  drag_.reset();
  formation_ = static_cast<std::size_t>(decoded->our);
  selected_ = 0;
  ball_ = {};
  set_text(std::move(*text));
  message_ = "opened " + path + ": Tab picks a positioning, arrows move its home, b moves the ball; the mouse drags them";
  message_is_error_ = false;
  return {};
}

void FormationEditor::set_text(std::string text) {
  text_ = std::move(text);
  auto decoded = team::decode_strategy(text_, profile_names());
  if (!decoded) {  // only a reload from disk can bring this; the edits check their result
    message_ = "does not decode: " + describe(decoded.error());
    message_is_error_ = true;
    return;
  }
  strategy_ = std::move(decoded).value();
  profile_ = find_profile(strategy_.profile);
  if (profile_ == nullptr) profile_ = &default_profile();
  formation_ = std::min(formation_, strategy_.formations.size() - 1);
  selected_ = std::min(selected_, formation().positionings.size() - 1);
}

bool FormationEditor::run(const team::StrategyCommand& command, const std::string& what) {
  const auto applied = team::apply_strategy_edit(text_, command);
  if (!applied) {
    message_ = what + ": " + describe(applied.error());
    message_is_error_ = true;
    return false;
  }
  const team::StrategyEdit& result = *applied;
  if (!result.patch.empty()) {
    history_.record(result.patch, result.undo);
    set_text(edit::apply_patch(text_, result.patch));
  }
  message_ = what;
  message_is_error_ = false;
  return true;
}

team::FormationGrid FormationEditor::grid() const {
  return team::formation_grid((profile_ != nullptr ? *profile_ : default_profile()).length);
}

void FormationEditor::move_home(double dx, double dy) {
  const team::Positioning& p = formation().positionings[selected_];
  // To the step's grid, so that repeated keys give round numbers in the file.
  const double s = grid().metres, half_l = profile_->length / 2, half_w = profile_->width / 2;
  const double cx = snap_to_grid(p.home.x + dx, s, -half_l, half_l), cy = snap_to_grid(p.home.y + dy, s, -half_w, half_w);
  run(team::SetHome{{formation().name, static_cast<std::uint32_t>(selected_)}, cx, cy},
      p.name + " home to " + pair_text({cx, cy}));
}

void FormationEditor::change_attraction(double dx, double dy) {
  const team::Positioning& p = formation().positionings[selected_];
  // To the attraction's grid, within [0, 1].
  const double s = grid().attraction;
  const team::Vec a{snap_to_grid(p.attraction.x + dx, s, 0, 1), snap_to_grid(p.attraction.y + dy, s, 0, 1)};
  run(team::SetAttraction{{formation().name, static_cast<std::uint32_t>(selected_)}, a.x, a.y},
      p.name + " attraction " + pair_text(a));
}

void FormationEditor::move_ball(double dx, double dy) {
  const double half_l = profile_->length / 2, half_w = profile_->width / 2;
  ball_.x = std::round(std::clamp(ball_.x + dx, -half_l, half_l) * 100) / 100;
  ball_.y = std::round(std::clamp(ball_.y + dy, -half_w, half_w) * 100) / 100;
  message_ = "ball at " + pair_text(ball_);
  message_is_error_ = false;
}

void FormationEditor::move_priority(int delta) {
  const auto& priority = formation().priority;
  const auto at = std::find(priority.begin(), priority.end(), static_cast<int>(selected_));
  if (at == priority.end()) return;
  const auto from = static_cast<std::size_t>(at - priority.begin());
  if ((delta < 0 && from == 0) || (delta > 0 && from + 1 >= priority.size())) return;
  const std::size_t to = delta < 0 ? from - 1 : from + 1;
  run(team::MovePriority{formation().name, static_cast<std::uint32_t>(from), static_cast<std::uint32_t>(to)},
      formation().positionings[selected_].name + " to priority " + std::to_string(to + 1));
}

void FormationEditor::undo() {
  const auto patch = history_.undo();
  if (!patch) {
    message_ = "nothing to undo";
    return;
  }
  set_text(edit::apply_patch(text_, *patch));
  message_ = "undone";
  message_is_error_ = false;
}

void FormationEditor::redo() {
  const auto patch = history_.redo();
  if (!patch) {
    message_ = "nothing to redo";
    return;
  }
  set_text(edit::apply_patch(text_, *patch));
  message_ = "redone";
  message_is_error_ = false;
}

FieldPlacement FormationEditor::field_placement(int width, int height) const {
  const int side = std::clamp(width / 3, 30, 48);
  const Rect field{0, 1, width - side, height - 3};
  return place_field(*profile_, {field.x + 1, field.y + 1, std::max(0, field.width - 2), std::max(0, field.height - 2)}, ascii_);
}

// A press takes the home under the pointer (its two initials), else the nearest home, a
// corner of the selected region or the ball within 2 cells (rows count double: a cell is
// about twice as tall as wide); motions move it, the release ends the drag.
void FormationEditor::handle_mouse(const Key& key) {
  const FieldPlacement placement = field_placement(last_width_, last_height_);
  if (key.mouse == MouseKind::press) {
    if (drag_) end_drag();
    if (!placement.area.contains(key.x, key.y)) return;
    const team::Formation& f = formation();
    std::optional<Drag> best;
    double best_distance = 3;
    const auto consider = [&](team::Vec at, bool two_cells, Drag candidate) {
      const auto cell = placement.to_cell({at.x, at.y});
      if (!cell) return;
      const bool on = key.y == cell->second && (key.x == cell->first || (two_cells && key.x == cell->first + 1));
      const double d = on ? 0 : std::hypot(key.x - cell->first, 2.0 * (key.y - cell->second));
      if (d < best_distance) best_distance = d, best = std::move(candidate);
    };
    const auto holding = [](Drag::What what, std::size_t positioning, team::Bound bx, team::Bound by) {
      Drag d;
      d.what = what;
      d.positioning = positioning;
      d.corner_x = bx;
      d.corner_y = by;
      return d;
    };
    using team::Bound;
    for (std::size_t i = 0; i < f.positionings.size(); ++i) {
      consider(f.positionings[i].home, true, holding(Drag::What::home, i, Bound::min, Bound::min));
    }
    const team::Rect& r = f.positionings[selected_].region;
    const std::pair<Bound, Bound> corners[] = {{Bound::min, Bound::min}, {Bound::max, Bound::min}, {Bound::max, Bound::max}, {Bound::min, Bound::max}};
    for (const auto& [bx, by] : corners) {
      consider({bx == Bound::min ? r.min.x : r.max.x, by == Bound::min ? r.min.y : r.max.y}, false,
               holding(Drag::What::corner, selected_, bx, by));
    }
    consider(ball_, false, holding(Drag::What::ball, selected_, Bound::min, Bound::min));
    if (!best) return;
    if (best->what == Drag::What::home) selected_ = best->positioning;
    ball_mode_ = best->what == Drag::What::ball;
    best->base = text_;
    drag_ = std::move(best);
    const team::Positioning& p = formation().positionings[drag_->positioning];
    message_ = drag_->what == Drag::What::ball ? "dragging the ball"
               : drag_->what == Drag::What::home ? "dragging the home of " + p.name
                                                 : "dragging a corner of the region of " + p.name;
    message_is_error_ = false;
    return;
  }
  if (!drag_) return;
  const Rect& a = placement.area;
  drag_to(placement.to_field(std::clamp(key.x, a.x, a.x + a.width - 1), std::clamp(key.y, a.y, a.y + a.height - 1)));
  if (key.mouse == MouseKind::release) end_drag();
}

void FormationEditor::drag_to(Vec2 at) {
  const double s = grid().metres, half_l = profile_->length / 2, half_w = profile_->width / 2;
  const auto snap = [s](double v, double lo, double hi) { return snap_to_grid(v, s, lo, hi); };
  if (drag_->what == Drag::What::ball) {
    ball_ = {snap(at.x, -half_l, half_l), snap(at.y, -half_w, half_w)};
    message_ = "ball at " + pair_text(ball_);
    message_is_error_ = false;
    return;
  }
  const team::Positioning& p = formation().positionings[drag_->positioning];
  const team::PositioningAddress address{formation().name, static_cast<std::uint32_t>(drag_->positioning)};
  team::StrategyCommand command;
  std::string what, value;
  if (drag_->what == Drag::What::home) {
    const team::Vec home{snap(at.x, -half_l, half_l), snap(at.y, -half_w, half_w)};
    command = team::SetHome{address, home.x, home.y};
    what = p.name + " home";
    value = pair_text(home);
  } else {
    // A corner stays on its side of the opposite one: the region's min is at most its max.
    using team::Bound;
    const bool min_x = drag_->corner_x == Bound::min, min_y = drag_->corner_y == Bound::min;
    const team::Vec corner{snap(at.x, min_x ? -half_l : p.region.min.x, min_x ? p.region.max.x : half_l),
                           snap(at.y, min_y ? -half_w : p.region.min.y, min_y ? p.region.max.y : half_w)};
    command = team::SetRegionCorner{address, drag_->corner_x, drag_->corner_y, corner.x, corner.y};
    what = p.name + " region corner";
    value = pair_text(corner);
  }
  const auto applied = team::apply_strategy_edit(drag_->base, command);
  if (!applied) {
    message_ = what + " to " + value + ": " + describe(applied.error());
    message_is_error_ = true;
    return;
  }
  const team::StrategyEdit& result = *applied;
  drag_->patch = result.patch;
  drag_->undo = result.undo;
  drag_->done = what + " dragged to " + value;
  set_text(edit::apply_patch(drag_->base, result.patch));
  message_ = what + " to " + value;
  message_is_error_ = false;
}

void FormationEditor::end_drag() {
  Drag done = std::move(*drag_);
  drag_.reset();
  if (done.what == Drag::What::ball) return;
  if (done.patch.empty()) return;  // back where it was (or never moved): no step
  history_.record(std::move(done.patch), std::move(done.undo));
  message_ = done.done;
}

// The editor's save rule: the disk must still hold what was read, else the user chooses.
void FormationEditor::save() {
  DiskFile::SaveCheck found = disk_.before_save(path_);
  if (std::holds_alternative<DiskFile::Clear>(found)) return write_now();
  message_is_error_ = true;
  if (std::holds_alternative<DiskFile::Deleted>(found)) {
    confirm_recreate_ = true;
    message_ = path_ + " was deleted on disk: y writes it again, any other key cancels";
  } else if (auto* failed = std::get_if<DiskFile::Unreadable>(&found)) {
    message_ = "save: " + failed->message;
  } else {
    conflict_disk_ = std::move(std::get<DiskFile::Conflict>(found).disk);
    message_ = path_ + " changed on disk since it was read: r takes the disk's version (u brings yours back), "
               "w writes yours over it, Esc keeps both as they are";
  }
}

void FormationEditor::write_now() {
  if (const Result<void> written = host_.write_file(path_, text_); !written) {
    message_ = "save: " + written.error().message;
    message_is_error_ = true;
    return;
  }
  disk_.holds(path_, text_);
  message_ = "saved " + path_;
  message_is_error_ = false;
}

void FormationEditor::reload(const std::string& disk) {
  if (disk != text_) {
    const edit::Patch whole{0, static_cast<std::uint32_t>(text_.size()), disk};
    history_.record(whole, edit::inverse(text_, whole));
    set_text(disk);
  }
  disk_.holds(path_, disk);
}

void FormationEditor::check_disk() {
  DiskFile::Look seen = disk_.look(path_);
  if (std::holds_alternative<std::monostate>(seen)) return;
  if (std::holds_alternative<DiskFile::Gone>(seen)) {
    message_ = path_ + " is gone from disk; s writes it again";
    message_is_error_ = true;
    return;
  }
  const std::string disk = std::move(std::get<DiskFile::Changed>(seen).disk);
  if (!dirty() && team::decode_strategy(disk, profile_names())) {
    reload(disk);
    message_ = "reloaded: " + path_ + " changed on disk";
    message_is_error_ = false;
  } else {
    disk_.set_changed();
    message_ = path_ + " changed on disk; s asks what to do";
    message_is_error_ = true;
  }
}

void FormationEditor::tick() {
  if (!disk_.due(kDiskPollSeconds)) return;
  // Not during a drag: its base text must stay the buffer's.
  if (!conflict_disk_ && !drag_) check_disk();
}

FormationEditor::Outcome FormationEditor::handle(const Key& key) {
  if (key.kind == KeyKind::resize) return Outcome::stay;
  if (key.kind == KeyKind::mouse) {
    if (!conflict_disk_ && !confirm_quit_ && !confirm_recreate_) handle_mouse(key);
    return Outcome::stay;
  }
  if (drag_) end_drag();  // a key during a drag keeps what was dragged, as one step
  if (conflict_disk_) {
    if (key.kind == KeyKind::escape) {
      conflict_disk_.reset();
      message_ = "not saved";
      message_is_error_ = false;
    } else if (key.kind == KeyKind::character && key.ch == U'r') {
          if (!team::decode_strategy(*conflict_disk_, profile_names())) {
        message_ = "the disk's version does not decode; w writes yours, Esc keeps both";
        return Outcome::stay;
      }
      reload(*conflict_disk_);
      conflict_disk_.reset();
      message_ = "took the disk's version; u brings yours back";
      message_is_error_ = false;
    } else if (key.kind == KeyKind::character && key.ch == U'w') {
      conflict_disk_.reset();
      write_now();
    }
    return Outcome::stay;
  }
  if (confirm_recreate_) {
    confirm_recreate_ = false;
    if (key.kind == KeyKind::character && key.ch == U'y') {
      write_now();
    } else {
      message_ = "not saved: " + path_ + " stays deleted";
      message_is_error_ = true;
    }
    return Outcome::stay;
  }
  if (confirm_quit_) {
    confirm_quit_ = false;
    if (key.kind == KeyKind::character && key.ch == U'y') return Outcome::quit;
    if (key.kind == KeyKind::character && key.ch == U's') {
      save();
      return dirty() ? Outcome::stay : Outcome::quit;
    }
    message_ = "not quit";
    return Outcome::stay;
  }
  const double step = grid().metres * (key.shift ? 10 : 1);
  const std::size_t count = formation().positionings.size();
  switch (key.kind) {
    case KeyKind::tab: selected_ = (selected_ + 1) % count; ball_mode_ = false; break;
    case KeyKind::backtab: selected_ = (selected_ + count - 1) % count; ball_mode_ = false; break;
    case KeyKind::left: ball_mode_ ? move_ball(-step, 0) : move_home(-step, 0); break;
    case KeyKind::right: ball_mode_ ? move_ball(step, 0) : move_home(step, 0); break;
    // y grows downward on screen (the field's convention, docs/tui.md).
    case KeyKind::up: ball_mode_ ? move_ball(0, -step) : move_home(0, -step); break;
    case KeyKind::down: ball_mode_ ? move_ball(0, step) : move_home(0, step); break;
    case KeyKind::character:
      switch (key.ch) {
        case U'b':
          ball_mode_ = !ball_mode_;
          message_ = ball_mode_ ? "the arrows move the ball" : "the arrows move the home of " + formation().positionings[selected_].name;
          message_is_error_ = false;
          break;
        case U'u': undo(); break;
        case U'U': case ctrl('r'): redo(); break;
        case U's': save(); break;
        case U'+': move_priority(-1); break;
        case U'-': move_priority(1); break;
        case U'x': change_attraction(-0.1, 0); break;
        case U'X': change_attraction(0.1, 0); break;
        case U'y': change_attraction(0, -0.1); break;
        case U'Y': change_attraction(0, 0.1); break;
        case U'f':
          formation_ = (formation_ + 1) % strategy_.formations.size();
          selected_ = 0;
          message_ = "formation " + formation().name;
          break;
        case U'l':
          if (dirty()) {
            message_ = "unsaved changes: s saves first";
            message_is_error_ = true;
            break;
          }
          return Outcome::library;
        case U'q': case ctrl('c'):
          if (!dirty()) return Outcome::quit;
          confirm_quit_ = true;
          message_ = "unsaved changes: y quits without saving, s saves and quits, any other key stays";
          message_is_error_ = true;
          break;
        default: break;
      }
      break;
    default: break;
  }
  return Outcome::stay;
}

void FormationEditor::render(Grid& grid) const {
  grid.clear();
  const int w = grid.width(), h = grid.height();
  const team::Formation& f = formation();
  std::string title = " setplay tui  " + path_ + (dirty() ? " [modified]" : "") + (disk_.changed() ? " [changed on disk]" : "") +
                      "  formation " + f.name + "  field " + std::string(profile_->name);
  grid.fill({0, 0, w, 1}, U' ', Style::title);
  grid.text(0, 0, title, Style::title);

  last_width_ = w;
  last_height_ = h;
  const int side = std::clamp(w / 3, 30, 48);
  const Rect field{0, 1, w - side, h - 3};
  const Rect list{w - side, 1, side, h - 3};
  grid.frame(field, "Formation - ball " + pair_text(ball_), Style::focus_frame, ascii_);
  const FieldPlacement placement = field_placement(w, h);
  FieldScene scene;
  scene.ball = Vec2{ball_.x, ball_.y};
  // Targets (team::target_of for the ball) as crosses first, so that the homes, by their
  // positioning's initials, stay readable where the two meet.
  for (const team::Positioning& p : f.positionings) {
    const team::Vec t = team::target_of(p, ball_);
    scene.players.push_back({ascii_ ? "x" : "✕", {t.x, t.y}, Style::arrow});
  }
  for (std::size_t i = 0; i < f.positionings.size(); ++i) {
    const team::Positioning& p = f.positionings[i];
    if (i == selected_) scene.regions.push_back({rectangle(p.region), false, p.name});
    scene.players.push_back({role_initials(p.name), {p.home.x, p.home.y}, i == selected_ ? Style::our_selected : Style::our});
  }
  draw_field(grid, placement, *profile_, scene, ascii_);

  grid.frame(list, "Priority", Style::frame, ascii_);
  int y = list.y + 1;
  const int inner = list.width - 2;
  for (std::size_t k = 0; k < f.priority.size() && y < list.y + list.height - 1; ++k) {
    const auto i = static_cast<std::size_t>(f.priority[k]);
    const team::Positioning& p = f.positionings[i];
    const bool sel = i == selected_;
    const std::string head = std::string(sel ? (ascii_ ? "> " : "▸ ") : "  ") + std::to_string(k + 1) + " " + p.name + " (" +
                             role_initials(p.name) + ")";
    grid.text(list.x + 1, y++, head, sel ? Style::selected : Style::normal, inner);
    if (y >= list.y + list.height - 1) break;
    grid.text(list.x + 1, y++, "    home " + pair_text(p.home) + " -> " + pair_text(team::target_of(p, ball_)), Style::normal, inner);
    if (sel && y + 1 < list.y + list.height - 1) {
      grid.text(list.x + 1, y++, "    region " + pair_text(p.region.min) + " " + pair_text(p.region.max), Style::dim, inner);
      grid.text(list.x + 1, y++, "    attraction " + pair_text(p.attraction), Style::dim, inner);
    }
  }

  grid.text(0, h - 2, message_, message_is_error_ ? Style::error : Style::normal);
  grid.fill({0, h - 1, w, 1}, U' ', Style::status);
  const std::string keys = conflict_disk_ ? "r take the disk's version  w overwrite  Esc cancel"
                           : std::string("Tab positioning  arrows move ") + (ball_mode_ ? "ball" : "home") +
                                 "  b ball/home  drag home/corner/ball  xXyY attraction  +/- priority  u/U undo/redo  s save  ? keys  q quit";
  grid.text(0, h - 1, keys, Style::status);
}

}  // namespace setplay::tui
