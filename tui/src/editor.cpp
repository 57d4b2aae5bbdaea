// The editor's behaviour: keys to commands of the edit engine, saves, the file watch,
// the preview clock. Drawing is in screen.cpp.
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "preview_sim/preview.hpp"
#include "setplay/eval/eval.hpp"
#include "tui/editor.hpp"
#include "tui/formation_editor.hpp"
#include "tui/keys.hpp"

namespace setplay::tui {

std::string player_label(const PlayerRef& ref);  // screen.cpp

namespace {

constexpr double kDiskPollSeconds = 0.2;

// Binary input is refused before it reaches the screen: a NUL byte or bytes that are
// not UTF-8.
std::optional<std::string> binary_reason(std::string_view text) {
  const std::size_t nul = text.find('\0');
  if (nul != std::string_view::npos) return "binary file (NUL byte at offset " + std::to_string(nul) + ")";
  std::size_t pos = 0;
  while (pos < text.size()) {
    const std::size_t at = pos;
    if (decode_utf8(text, pos) == U'\uFFFD' && text.compare(at, 3, "\xEF\xBF\xBD") != 0)
      return "not UTF-8 text (byte " + std::to_string(at) + ")";
  }
  return std::nullopt;
}

PlayerRef role_ref(const std::string& role) {
  PlayerRef ref;
  ref.role = role;
  return ref;
}

constexpr double kLiveBudgetMs = 15;  // the live estimate's budget per edit
constexpr std::uint64_t kLiveMaxTrials = 500;

double round_half(double value) { return std::round(value * 2) / 2; }

std::string file_stem(const std::string& path) { return std::filesystem::path(path).stem().string(); }

}  // namespace

Editor::Editor(Host& host, EditorOptions options) : host_(host), options_(std::move(options)) {
  profile_ = &default_profile();
  profile_name_ = std::string(profile_->name);
}

Editor::Editor(Editor&&) = default;
Editor::~Editor() = default;

bool Editor::dirty() const {
  if (mode_ == Mode::formation && formation_) return formation_->dirty();
  return text_ != disk_text_;
}

Result<void> Editor::open(const std::string& path) {
  if (host_.is_directory(path)) {
    library_dir_ = path;
    refresh_library();
    if (library_files_.empty())
      return Failure{path + ": holds no .setplay files, nor .strategy.json (library mode lists NAME.setplay and NAME.strategy.json files)", path};
    mode_ = Mode::library;
    return {};
  }
  return load_file(path);
}

Result<void> Editor::load_file(const std::string& path) {
  if (path.ends_with(".strategy.json")) {
    auto formation = std::make_unique<FormationEditor>(host_, options_.ascii);
    if (auto opened = formation->open(path); !opened) return opened;
    formation_ = std::move(formation);
    mode_ = Mode::formation;
    return {};
  }
  formation_.reset();
  auto text = host_.read_file(path);
  if (!text) return text.error();
  if (auto reason = binary_reason(*text)) return Failure{path + ": " + *reason + "; not opened", path};
  path_ = path;
  load_scenario();
  disk_text_ = *text;
  disk_stamp_ = host_.stamp(path);
  disk_changed_ = false;
  history_.clear();
  flash_.reset();
  setplay_ = 0;
  step_ = 0;
  participant_.reset();
  text_top_ = 0;
  set_text(std::move(*text));
  mode_ = Mode::normal;
  focus_ = Focus::field;
  const std::size_t errors = static_cast<std::size_t>(
      std::count_if(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
  message_ = errors ? std::to_string(errors) + " error(s): showing what could be read; g lists them" : "opened " + path;
  message_is_error_ = errors != 0;
  if (setplay() && !setplay()->steps.empty() && !setplay()->steps.front().participants.empty())
    participant_ = 0;
  return {};
}

void Editor::set_text(std::string text) {
  text_ = std::move(text);
  parsed_ = parse(text_);
  ProfileChoice choice = host_.choose_profile(parsed_, path_, options_.profile_option);
  profile_name_ = std::move(choice.name);
  profile_source_ = std::move(choice.source);
  profile_ = find_profile(profile_name_);
  if (!profile_) profile_ = &default_profile();
  diagnostics_ = parsed_.diagnostics;
  if (!has_errors(diagnostics_)) {
    ValidateOptions validate_options;
    validate_options.profile = profile_->name;
    auto found = validate(parsed_.document, validate_options);
    diagnostics_.insert(diagnostics_.end(), found.begin(), found.end());
  }
  std::stable_sort(diagnostics_.begin(), diagnostics_.end(),
                   [](const Diagnostic& a, const Diagnostic& b) { return a.span.begin < b.span.begin; });
  // An edit (or $EDITOR, or a reload) may leave fewer setplays than the one shown.
  const std::size_t plays = parsed_.document.setplays.size();
  if (setplay_ >= plays) setplay_ = plays ? plays - 1 : 0;
  figures_.clear();
  if (const Setplay* play = setplay()) figures_ = render::layout_setplay(*play, *profile_);
  const Setplay* play = setplay();
  const std::size_t steps = play ? play->steps.size() : 0;
  if (step_ >= steps) step_ = steps ? steps - 1 : 0;
  const Step* current = step();
  if (participant_ && (!current || *participant_ >= current->participants.size()))
    participant_ = current && !current->participants.empty() ? std::optional<std::size_t>(current->participants.size() - 1) : std::nullopt;
  if (diagnostic_ >= diagnostics_.size()) diagnostic_ = diagnostics_.empty() ? 0 : diagnostics_.size() - 1;
  redraw_ = true;
}

const Setplay* Editor::setplay() const {
  return setplay_ < parsed_.document.setplays.size() ? &parsed_.document.setplays[setplay_] : nullptr;
}
const Step* Editor::step() const {
  const Setplay* play = setplay();
  return play && step_ < play->steps.size() ? &play->steps[step_] : nullptr;
}
const render::StepFigure* Editor::figure() const { return step_ < figures_.size() ? &figures_[step_] : nullptr; }

void Editor::select_setplay(std::size_t index) {
  const std::size_t count = setplay_count();
  if (count == 0) return;
  setplay_ = index % count;
  step_ = 0;
  inspector_row_ = 0;
  participant_.reset();
  drag_.reset();
  set_text(std::string(text_));  // the figures of the chosen setplay
  const Setplay* play = setplay();
  if (!play->steps.empty() && !play->steps.front().participants.empty()) participant_ = 0;
  scroll_text_to(play->span.begin);
  message_ = "setplay " + play->name + " (" + std::to_string(setplay_ + 1) + " of " + std::to_string(count) + ")";
  message_is_error_ = false;
}

void Editor::choose_setplay() {
  const std::size_t count = setplay_count();
  if (count < 2) {
    message_ = count ? "this file holds one setplay" : "this file holds no setplay";
    message_is_error_ = false;
    return;
  }
  std::string names;
  for (std::size_t i = 0; i < count && names.size() < 60; ++i)
    names += (i ? " " : "") + std::to_string(i + 1) + ":" + parsed_.document.setplays[i].name;
  prompt("setplay (number or name; " + names + ")", "", [this, count](const std::string& value) {
    for (std::size_t i = 0; i < count; ++i)
      if (parsed_.document.setplays[i].name == value || std::to_string(i + 1) == value) {
        select_setplay(i);
        return;
      }
    message_ = "setplay: no setplay `" + value + "` in this file (1 to " + std::to_string(count) + " or a name)";
    message_is_error_ = true;
  });
}

void Editor::mirror() {
  const Setplay* play = setplay();
  if (!play) return;
  if (!play->invertible) {
    message_ = "mirror: setplay " + play->name + " is not :invertible, so it is not mirrored (the library only inverts invertible setplays)";
    message_is_error_ = true;
    return;
  }
  run_command(edit::Mirror{play_index()}, "mirrored " + play->name + " left <-> right (y negated)");
}

// A directive from a text fragment, appended to the chosen transition's list.
void Editor::add_directive() {
  const auto rows = inspector_rows();
  if (focus_ != Focus::inspector || inspector_row_ >= rows.size() ||
      (rows[inspector_row_].kind != InspectorRow::Kind::transition && rows[inspector_row_].kind != InspectorRow::Kind::directive)) {
    message_ = "choose a transition in the inspector (i) first";
    message_is_error_ = true;
    return;
  }
  const InspectorRow row = rows[inspector_row_];
  const auto index = static_cast<std::uint32_t>(step_);
  const auto count = static_cast<std::uint32_t>(step()->transitions[row.index].directives.size());
  prompt("add directive, e.g. (do :players (list R) :actions (list (mark :players (list S))))", "",
         [this, index, row, count](const std::string& value) {
           if (value.empty()) return;
           if (run_command(edit::SetDirective{{play_index(), index, row.index}, count, edit::Source<Directive>{value}}, "directive added"))
             for (std::size_t i = 0; const auto& candidate : inspector_rows()) {
               if (candidate.kind == InspectorRow::Kind::directive && candidate.index == row.index && candidate.directive == count)
                 inspector_row_ = i;
               ++i;
             }
         });
}

void Editor::remove_directive() {
  const auto rows = inspector_rows();
  const InspectorRow row = rows[inspector_row_];
  run_command(edit::RemoveDirective{{play_index(), static_cast<std::uint32_t>(step_), row.index}, row.directive},
              "directive " + std::to_string(row.directive + 1) + " removed");
  const std::size_t now = inspector_rows().size();
  if (inspector_row_ >= now) inspector_row_ = now ? now - 1 : 0;
}

// ------------------------------------------------------------------------ editing
bool Editor::run_command(const edit::Command& command, std::string_view what) {
  if (has_errors(parsed_.diagnostics)) {
    message_ = "the text has errors: fix them first (g lists them, e opens $EDITOR)";
    message_is_error_ = true;
    return false;
  }
  const Result<edit::Edited> applied = edit::apply(text_, parsed_.document, command);
  if (!applied) {
    message_ = std::string(what) + ": " + applied.error().message;
    message_is_error_ = true;
    return false;
  }
  const edit::Edited& result = *applied;
  if (result.patch.empty()) {
    message_ = std::string(what) + ": nothing to change";
    message_is_error_ = false;
    return true;
  }
  record_patch(result.patch, result.undo);
  message_ = std::string(what);
  message_is_error_ = false;
  return true;
}

void Editor::record_patch(const edit::Patch& patch, const edit::Patch& undo) {
  history_.record(patch, undo);
  apply_patch(patch);
}

void Editor::apply_patch(const edit::Patch& patch) {
  flash_ = std::pair{patch.begin, static_cast<std::uint32_t>(patch.begin + patch.replacement.size())};
  set_text(edit::apply_patch(text_, patch));
  scroll_text_to(patch.begin);
}

void Editor::undo() {
  const auto patch = history_.undo();
  if (!patch) {
    message_ = "nothing to undo";
    return;
  }
  apply_patch(*patch);
  message_ = "undone";
  message_is_error_ = false;
}

void Editor::redo() {
  const auto patch = history_.redo();
  if (!patch) {
    message_ = "nothing to redo";
    return;
  }
  apply_patch(*patch);
  message_ = "redone";
  message_is_error_ = false;
}

void Editor::select_step(std::size_t index) {
  const Setplay* play = setplay();
  if (!play || play->steps.empty()) return;
  step_ = std::min(index, play->steps.size() - 1);
  const Step* current = step();
  participant_ = current->participants.empty() ? std::nullopt : std::optional<std::size_t>(0);
  inspector_row_ = 0;
  scroll_text_to(current->span.begin);
}

void Editor::cycle_participant(int delta) {
  const Step* current = step();
  if (!current || current->participants.empty()) {
    message_ = "this step has no participants (a adds one)";
    return;
  }
  const auto count = static_cast<long>(current->participants.size());
  const long now = participant_ ? static_cast<long>(*participant_) : (delta > 0 ? -1 : 0);
  participant_ = static_cast<std::size_t>(((now + delta) % count + count) % count);
  scroll_text_to(current->participants[*participant_].span.begin);
}

void Editor::move_selected(edit::Direction direction, edit::NudgeSize size) {
  const Step* current = step();
  if (!current || !participant_) {
    message_ = "select a participant first (Tab)";
    return;
  }
  const Participant& chosen = current->participants[*participant_];
  const std::string label = player_label(chosen.player);
  edit::ParticipantAddress at{play_index(), static_cast<std::uint32_t>(step_), static_cast<std::uint32_t>(*participant_)};
  // The edit engine's nudge: the browser's arrow keys run the same command.
  if (!run_command(edit::NudgeParticipant{at, direction, size}, label) || message_is_error_) return;
  if (const render::StepFigure* fig = figure())
    for (const auto& player : fig->players)
      if (player.label == label && player.known)
        message_ = label + " to (" + print_number(player.position.x) + ", " + print_number(player.position.y) + ")";
}

void Editor::scroll_text_to(std::uint32_t offset) {
  const int line = static_cast<int>(SourceMap(text_).locate(offset).line) - 1;
  // Keep the line in the middle third of a typical view.
  if (line < text_top_ || line > text_top_ + 6) text_top_ = std::max(0, line - 3);
}

void Editor::jump_to_diagnostic() {
  if (diagnostics_.empty()) return;
  const Diagnostic chosen = diagnostics_[diagnostic_];
  // A place in another setplay of the file shows that setplay first.
  for (std::size_t i = 0; i < setplay_count(); ++i) {
    const Span& span = parsed_.document.setplays[i].span;
    if (i != setplay_ && chosen.span.begin >= span.begin && chosen.span.begin < span.end) select_setplay(i);
  }
  scroll_text_to(chosen.span.begin);
  flash_ = std::pair{chosen.span.begin, std::max(chosen.span.end, chosen.span.begin + 1)};
  // Select the step (and the participant) whose text holds the place.
  if (const Setplay* play = setplay())
    for (std::size_t i = 0; i < play->steps.size(); ++i) {
      const Step& candidate = play->steps[i];
      if (chosen.span.begin < candidate.span.begin || chosen.span.begin >= candidate.span.end) continue;
      step_ = i;
      participant_.reset();
      for (std::size_t p = 0; p < candidate.participants.size(); ++p)
        if (chosen.span.begin >= candidate.participants[p].span.begin && chosen.span.begin < candidate.participants[p].span.end)
          participant_ = p;
    }
  focus_ = Focus::text;
  const LineColumn place = SourceMap(text_).locate(chosen.span.begin);
  message_ = "at " + std::to_string(place.line) + ":" + std::to_string(place.column) + ": " + chosen.message;
  message_is_error_ = chosen.severity == Severity::error;
}

std::vector<InspectorRow> Editor::inspector_rows() const {
  std::vector<InspectorRow> rows;
  const Step* current = step();
  if (!current) return rows;
  using Kind = InspectorRow::Kind;
  rows.push_back({Kind::step_id, 0, "id", std::to_string(current->id), 0});
  rows.push_back({Kind::wait_time, 0, "waitTime", std::to_string(current->wait_time), 0});
  rows.push_back({Kind::abort_time, 0, "abortTime", std::to_string(current->abort_time), 0});
  rows.push_back({Kind::lead, 0, "leadPlayer", current->lead_player ? print(*current->lead_player) : "-", 0});
  rows.push_back({Kind::condition, 0, "condition", current->condition ? print(*current->condition) : "-", 0});
  const render::StepFigure* fig = figure();
  for (std::size_t i = 0; i < current->participants.size(); ++i) {
    const Participant& p = current->participants[i];
    std::string value = p.at ? print(*p.at) : "(no position)";
    rows.push_back({Kind::participant, static_cast<std::uint32_t>(i), print(p.player), value, 0});
    (void)fig;
  }
  for (std::size_t i = 0; i < current->transitions.size(); ++i) {
    const Transition& t = current->transitions[i];
    std::string label = t.kind == TransitionKind::next_step ? "-> " + std::to_string(t.next_step)
                        : t.kind == TransitionKind::finish ? "finish" : "abort";
    rows.push_back({Kind::transition, static_cast<std::uint32_t>(i), label, t.condition ? print(*t.condition) : "(true)", 0});
    // Its directives, one row each under it (Enter edits, X removes, A adds one).
    for (std::size_t d = 0; d < t.directives.size(); ++d)
      rows.push_back({Kind::directive, static_cast<std::uint32_t>(i), "  dir " + std::to_string(d + 1),
                      print(t.directives[d]), static_cast<std::uint32_t>(d)});
  }
  return rows;
}

// Asks where the chosen transition leads: a step id, finish or abort.
void Editor::retarget_transition() {
  const auto rows = inspector_rows();
  if (inspector_row_ >= rows.size() || rows[inspector_row_].kind != InspectorRow::Kind::transition) {
    message_ = "choose a transition in the inspector first";
    return;
  }
  const InspectorRow row = rows[inspector_row_];
  const auto index = static_cast<std::uint32_t>(step_);
  std::string current = row.label.rfind("-> ", 0) == 0 ? row.label.substr(3) : row.label;
  prompt("transition leads to (step id, finish or abort)", current, [this, index, row](const std::string& value) {
    edit::SetTransitionTarget command{{play_index(), index, row.index}, TransitionKind::next_step, 0};
    if (value == "finish") command.kind = TransitionKind::finish;
    else if (value == "abort") command.kind = TransitionKind::abort;
    else if (!value.empty() && value.find_first_not_of("0123456789") == std::string::npos && value.size() < 10)
      command.next_step = static_cast<std::uint32_t>(std::stoul(value));
    else {
      message_ = "transition: `" + value + "` is not a step id, finish or abort";
      message_is_error_ = true;
      return;
    }
    run_command(command, "transition now leads to " + value);
  });
}

std::string Editor::position_text(std::size_t participant) const {
  const Step* current = step();
  const render::StepFigure* fig = figure();
  if (!current || !fig || participant >= current->participants.size()) return {};
  const std::string label = player_label(current->participants[participant].player);
  for (const auto& player : fig->players)
    if (player.label == label && player.known) return print_number(player.position.x) + " " + print_number(player.position.y);
  return {};
}

void Editor::edit_inspector_row() {
  const auto rows = inspector_rows();
  if (inspector_row_ >= rows.size()) return;
  const InspectorRow row = rows[inspector_row_];
  const std::uint32_t index = static_cast<std::uint32_t>(step_);
  const edit::StepAddress at{play_index(), index};
  using Kind = InspectorRow::Kind;
  const auto number_field = [this, at](edit::StepField field, std::string name) {
    return [this, at, field, name](const std::string& value) {
      std::uint32_t number = 0;
      try {
        std::size_t used = 0;
        const unsigned long parsed = std::stoul(value, &used);
        if (used != value.size() || parsed > 0xFFFFFFFFul) throw std::out_of_range("");
        number = static_cast<std::uint32_t>(parsed);
      } catch (const std::exception&) {
        message_ = name + ": `" + value + "` is not a whole number";
        message_is_error_ = true;
        return;
      }
      run_command(edit::SetStepNumber{at, field, number}, name + " " + value);
    };
  };
  switch (row.kind) {
    case Kind::step_id: prompt("step id", row.value, number_field(edit::StepField::id, "id")); break;
    case Kind::wait_time: prompt("waitTime", row.value, number_field(edit::StepField::wait_time, "waitTime")); break;
    case Kind::abort_time: prompt("abortTime", row.value, number_field(edit::StepField::abort_time, "abortTime")); break;
    case Kind::lead:
      prompt("leadPlayer (role; empty removes)", row.value == "-" ? "" : row.value, [this, at](const std::string& value) {
        std::optional<PlayerRef> player;
        if (!value.empty()) player = role_ref(value);
        run_command(edit::SetLeadPlayer{at, player}, "leadPlayer " + (value.empty() ? "removed" : value));
      });
      break;
    case Kind::condition:
      prompt("condition", row.value == "-" ? "" : row.value, [this, at](const std::string& value) {
        edit::SetCondition command{edit::ConditionPlace::step, {at.setplay, at.step, 0}, edit::Source<Condition>{value}};
        run_command(command, "step condition set");
      });
      break;
    case Kind::participant:
      participant_ = row.index;
      prompt("position of " + row.label + " (x y)", position_text(row.index), [this, index, row](const std::string& value) {
        double x = 0, y = 0;
        char extra = 0;
        if (std::sscanf(value.c_str(), "%lf %lf %c", &x, &y, &extra) != 2) {
          message_ = "position: write two numbers, x and y";
          message_is_error_ = true;
          return;
        }
        run_command(edit::MoveParticipant{{play_index(), index, row.index}, x, y}, row.label + " placed");
      });
      break;
    case Kind::directive:
      prompt("directive " + std::to_string(row.directive + 1) + " of the transition", row.value, [this, index, row](const std::string& value) {
        if (value.empty()) {
          message_ = "directive: empty text (X removes a directive)";
          message_is_error_ = true;
          return;
        }
        run_command(edit::SetDirective{{play_index(), index, row.index}, row.directive, edit::Source<Directive>{value}},
                    "directive " + std::to_string(row.directive + 1) + " set");
      });
      break;
    case Kind::transition:
      prompt("condition of " + row.label, row.value, [this, index, row](const std::string& value) {
        edit::SetCondition command{edit::ConditionPlace::transition, {play_index(), index, row.index}, edit::Source<Condition>{value}};
        run_command(command, "transition condition set");
      });
      break;
  }
}

// ------------------------------------------------------------------- files
void Editor::save() {
  if (path_.empty()) return;
  // The file was there when it was opened: deleted meanwhile, writing it again is the
  // user's choice, asked first (issue 23).
  if (!host_.exists(path_)) {
    mode_ = Mode::confirm_recreate;
    redraw_ = true;
    return;
  }
  auto disk = host_.read_file(path_);
  if (!disk) {
    message_ = "save: " + disk.error().message;
    message_is_error_ = true;
    return;
  }
  if (*disk != disk_text_) {
    conflict_disk_ = *disk;
    mode_ = Mode::conflict;
    return;
  }
  write_now(path_);
}

void Editor::write_now(const std::string& path) {
  if (const Result<void> written = host_.write_file(path, text_); !written) {
    message_ = "save: " + written.error().message;
    message_is_error_ = true;
    return;
  }
  if (path == path_) {
    disk_text_ = text_;
    disk_stamp_ = host_.stamp(path_);
    disk_changed_ = false;
  }
  message_ = "saved " + path;
  message_is_error_ = false;
  redraw_ = true;
}

void Editor::reload_from_disk(const std::string& disk) {
  if (disk != text_) {
    const edit::Patch whole{0, static_cast<std::uint32_t>(text_.size()), disk};
    record_patch(whole, edit::inverse(text_, whole));
  }
  disk_text_ = disk;
  disk_stamp_ = host_.stamp(path_);
  disk_changed_ = false;
}

void Editor::check_disk() {
  if (path_.empty() || mode_ == Mode::library) return;
  const auto now = host_.stamp(path_);
  if (now == disk_stamp_) return;
  disk_stamp_ = now;
  const auto disk = now ? host_.read_file(path_) : Result<std::string>(Failure{path_ + " is gone", path_});
  if (!disk) {
    message_ = path_ + " is gone from disk; s asks before writing it again";
    message_is_error_ = true;
    redraw_ = true;
    return;
  }
  if (*disk == disk_text_) return;
  if (!dirty() && !binary_reason(*disk)) {
    reload_from_disk(*disk);
    message_ = "reloaded: " + path_ + " changed on disk";
    message_is_error_ = false;
  } else {
    disk_changed_ = true;
    message_ = path_ + " changed on disk; s shows the difference";
    message_is_error_ = true;
  }
  redraw_ = true;
}

void Editor::open_external_editor() {
  const std::string name = path_.empty() ? "setplay.setplay" : std::filesystem::path(path_).filename().string();
  auto edited = host_.edit_externally(text_, name);
  redraw_ = true;
  if (!edited) {
    message_ = "$EDITOR: " + edited.error().message;
    message_is_error_ = true;
    return;
  }
  if (*edited == text_) {
    message_ = "$EDITOR: no change";
    message_is_error_ = false;
    return;
  }
  const edit::Patch whole{0, static_cast<std::uint32_t>(text_.size()), *edited};
  record_patch(whole, edit::inverse(text_, whole));
  const std::size_t errors = static_cast<std::size_t>(
      std::count_if(diagnostics_.begin(), diagnostics_.end(), [](const Diagnostic& d) { return d.severity == Severity::error; }));
  message_ = "$EDITOR: text taken back, " + std::to_string(errors) + " error(s), " +
             std::to_string(diagnostics_.size() - errors) + " warning(s)";
  message_is_error_ = errors != 0;
}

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

void Editor::toggle_live() {
  live_ = !live_;
  live_status_.clear();
  live_for_.clear();
  message_ = live_ ? "live preview on" : "live preview off";
  message_is_error_ = false;
}

void Editor::run_live() {
  live_due_ = false;
  live_for_ = text_;
  redraw_ = true;
  const Setplay* play = setplay();
  if (!play) return live_status_.clear();
  if (has_errors(parsed_.diagnostics)) {
    live_status_ = "live: the text has errors";
    return;
  }
  const preview::Scenario scenario = scenario_ ? *scenario_ : preview::default_scenario(*play, *profile_);
  preview::PreviewOptions options;
  options.profile_override = options_.profile_option;
  options.frames = false;
  options.lines = false;
  options.play_on_after_end = false;
  const preview::PreviewSummary summary =
      preview::run_preview_records(*play, scenario, options, [](const preview::TraceRecord&, const std::string&) { return true; });
  live_status_ = "live: " + std::string(preview::outcome_name(summary.outcome)) + " at " + std::to_string(summary.cycles);
  eval::EvalCase c;
  c.setplay = play;
  c.scenario = scenario;
  c.variations = variations_;
  // The same quick estimate as the browser's (eval::trials_within), on a smaller budget:
  // it runs between keys, on the editor's one thread.
  if (const auto sums = eval::trials_within(c, eval::base_seed(c, {}), kLiveBudgetMs, kLiveMaxTrials)) {
    const eval::Interval interval = eval::wilson_interval(sums->finished, sums->trials);
    const auto pct = [](double v) { return std::to_string(static_cast<int>(std::lround(v * 100))); };
    live_status_ += " · " + pct(eval::success_rate(*sums)) + " % (" + pct(interval.low) + "-" + pct(interval.high) + " %, " +
                    std::to_string(sums->trials) + (eval::varies(variations_) ? " trials)" : " runs, no variations)");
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

void Editor::handle_conflict(const Key& key) {
  if (key.kind != KeyKind::character) {
    if (key.kind == KeyKind::escape) mode_ = Mode::normal, message_ = "not saved";
    return;
  }
  switch (key.ch) {
    case U'r':
      reload_from_disk(conflict_disk_);
      mode_ = Mode::normal;
      message_ = "reloaded from disk (u takes your version back)";
      break;
    case U'o':
      mode_ = Mode::normal;
      write_now(path_);
      break;
    case U'c': {
      mode_ = Mode::normal;
      const std::filesystem::path original(path_);
      std::string copy;
      for (int n = 1; n < 1000; ++n) {
        const std::string suffix = n == 1 ? "-copy" : "-copy" + std::to_string(n);
        copy = (original.parent_path() / (original.stem().string() + suffix + ".setplay")).string();
        if (!host_.exists(copy)) break;
      }
      write_now(copy);
      if (!message_is_error_) {
        // The buffer now stands for the disk's file again, so the copy holds the edits.
        message_ = "saved a copy as " + copy + "; the buffer still has your edits";
        disk_changed_ = true;
      }
      break;
    }
    default:
      mode_ = Mode::normal;
      message_ = "not saved";
  }
}

void Editor::handle_normal(const Key& key) {
  if (key.kind == KeyKind::mouse) {
    handle_mouse(key);
    return;
  }
  const Setplay* play = setplay();
  const std::uint32_t step_index = static_cast<std::uint32_t>(step_);
  // Keys that work in every pane: tui/src/keys.cpp's table.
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

// ------------------------------------------------------------------- preview
void Editor::load_scenario() {
  scenario_.reset();
  variations_ = {};
  scenario_error_.clear();
  std::filesystem::path sibling(path_);
  if (path_.empty() || sibling.extension() != ".setplay") return;
  sibling.replace_extension(".scenario.json");
  scenario_path_ = sibling.string();
  if (!host_.exists(scenario_path_)) return;
  auto text = host_.read_file(scenario_path_);
  if (!text) {
    scenario_error_ = scenario_path_ + ": " + text.error().message;
    return;
  }
  Result<preview::Scenario> decoded = preview::parse_scenario(*text);
  if (!decoded) {
    scenario_error_ = scenario_path_ + ": " + describe(decoded.error());
    return;
  }
  scenario_ = std::move(decoded).value();
  // Its variations, for the live estimate (a file eval refuses has none here: the
  // preview runs it all the same).
  if (Result<eval::ScenarioFile> file = eval::parse_scenario_file(*text)) variations_ = std::move(file->variations);
}

void Editor::start_preview() {
  const Setplay* play = setplay();
  if (!play || has_errors(parsed_.diagnostics)) {
    message_ = "preview: the text has errors";
    message_is_error_ = true;
    return;
  }
  load_scenario();  // it may have changed since the file was opened
  if (!scenario_error_.empty()) {
    message_ = "preview: " + scenario_error_;
    message_is_error_ = true;
    return;
  }
  const bool from_file = scenario_.has_value();
  preview::Scenario scenario = from_file ? *scenario_ : preview::Scenario{};
  if (!from_file) scenario = preview::default_scenario(*play, *profile_);
  preview::PreviewOptions options;
  options.profile_override = options_.profile_option;
  options.semantics = options_.semantics;
  preview_ = record_preview(*play, scenario, options);
  if (!preview_->error.empty()) {
    message_ = "preview: " + preview_->error;
    message_is_error_ = true;
    preview_.reset();
    return;
  }
  mode_ = Mode::preview;
  preview_frame_ = 0;
  preview_playing_ = true;
  preview_clock_ = host_.now_seconds();
  message_ = std::string("preview with ") +
             (from_file ? std::filesystem::path(scenario_path_).filename().string() : "the default scenario");
  if (options_.semantics != exec::SemanticsKind::thesis)
    message_ += ", " + std::string(exec::semantics_of(options_.semantics).name) + " semantics";
  message_is_error_ = false;
}

void Editor::handle_preview(const Key& key) {
  if (!preview_) {
    mode_ = Mode::normal;
    return;
  }
  const std::size_t last = preview_->frames.empty() ? 0 : preview_->frames.size() - 1;
  const std::size_t jump = key.shift ? 10 : 1;
  const auto action = key.kind == KeyKind::character ? action_for(KeyMode::preview, key.ch) : std::nullopt;
  if (key.kind == KeyKind::escape || action == Action::close_preview) {
    mode_ = Mode::normal;
    preview_playing_ = false;
    message_ = "preview closed";
    return;
  }
  if (key.kind == KeyKind::character) {
    if (action) switch (*action) {
      case Action::play_pause:
        if (preview_frame_ >= last) preview_frame_ = 0;
        preview_playing_ = !preview_playing_;
        preview_clock_ = host_.now_seconds();
        break;
      case Action::cycle_forward: preview_playing_ = false; preview_frame_ = std::min(last, preview_frame_ + 1); break;
      case Action::cycle_back: preview_playing_ = false; preview_frame_ = preview_frame_ > 0 ? preview_frame_ - 1 : 0; break;
      case Action::faster: preview_speed_ = std::min(16.0, preview_speed_ * 2); break;
      case Action::slower: preview_speed_ = std::max(0.125, preview_speed_ / 2); break;
      default: break;
    }
    return;
  }
  if (key.kind == KeyKind::right) preview_playing_ = false, preview_frame_ = std::min(last, preview_frame_ + jump);
  else if (key.kind == KeyKind::left) preview_playing_ = false, preview_frame_ = preview_frame_ > jump ? preview_frame_ - jump : 0;
  else if (key.kind == KeyKind::home) preview_frame_ = 0;
  else if (key.kind == KeyKind::end) preview_playing_ = false, preview_frame_ = last;
}

void Editor::tick() {
  if (mode_ == Mode::formation && formation_) {
    formation_->tick();
    redraw_ = true;
    return;
  }
  // The first tick after a key lets the screen show it; the next one runs the live preview.
  if (live_wait_) live_wait_ = false;
  else if (live_due_ && live_ && (mode_ == Mode::normal || mode_ == Mode::preview)) run_live();
  const double now = host_.now_seconds();
  if (now - last_disk_check_ >= kDiskPollSeconds) {
    last_disk_check_ = now;
    if (mode_ == Mode::normal) check_disk();
  }
  if (mode_ == Mode::preview && preview_ && preview_playing_ && !preview_->frames.empty()) {
    const double per_frame = preview_->cycle_seconds / preview_speed_;
    const auto due = static_cast<std::size_t>((now - preview_clock_) / per_frame);
    if (due > 0) {
      preview_frame_ = std::min(preview_->frames.size() - 1, preview_frame_ + due);
      preview_clock_ += static_cast<double>(due) * per_frame;
      if (preview_frame_ + 1 >= preview_->frames.size()) preview_playing_ = false;
      redraw_ = true;
    }
  }
}

int Editor::timeout_ms() const {
  if (live_due_) return 0;  // the live run waits only for the screen, not for a key
  if (mode_ == Mode::preview && preview_playing_ && preview_) {
    const double per_frame = preview_->cycle_seconds / preview_speed_;
    const double left = preview_clock_ + per_frame - host_.now_seconds();
    return std::clamp(static_cast<int>(left * 1000) + 1, 1, 1000);
  }
  return static_cast<int>(kDiskPollSeconds * 1000);
}

// ------------------------------------------------------------------- library
std::string Editor::library_path(const std::string& name) const {
  return (std::filesystem::path(library_dir_) / name).string();
}

void Editor::refresh_library() {
  library_files_ = host_.list_setplays(library_dir_);
  if (library_selected_ >= library_files_.size()) library_selected_ = library_files_.empty() ? 0 : library_files_.size() - 1;
}

void Editor::handle_library(const Key& key) {
  const auto valid_name = [](const std::string& name) {
    if (name.empty() || name.size() > 100) return false;
    return std::all_of(name.begin(), name.end(), [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-'; });
  };
  const auto create = [this, valid_name](const std::string& name, const std::string& text) {
    if (!valid_name(name)) {
      message_ = "`" + name + "`: a library name is letters, digits, _ and - only";
      message_is_error_ = true;
      return;
    }
    const std::string path = library_path(name + ".setplay");
    if (host_.exists(path)) {
      message_ = name + ".setplay exists already";
      message_is_error_ = true;
      return;
    }
    if (const Result<void> written = host_.write_file(path, text); !written) {
      message_ = written.error().message;
      message_is_error_ = true;
      return;
    }
    refresh_library();
    library_selected_ = static_cast<std::size_t>(std::find(library_files_.begin(), library_files_.end(), name + ".setplay") - library_files_.begin());
    message_ = "created " + name + ".setplay";
    message_is_error_ = false;
  };
  if (key.kind == KeyKind::up && library_selected_ > 0) --library_selected_;
  else if (key.kind == KeyKind::down && library_selected_ + 1 < library_files_.size()) ++library_selected_;
  else if (key.kind == KeyKind::enter && library_selected_ < library_files_.size()) {
    if (const auto opened = load_file(library_path(library_files_[library_selected_])); !opened) {
      message_ = opened.error().message;
      message_is_error_ = true;
    }
  } else if (key.kind == KeyKind::character) {
    switch (key.ch) {
      case U'q': case ctrl('c'): quit_ = true; break;
      case U'n':
        prompt("new setplay from the template: name", "", [create](const std::string& name) {
          create(name, edit::new_setplay_text(name));
        });
        break;
      case U'c':
        if (library_selected_ < library_files_.size()) {
          const std::string source = library_files_[library_selected_];
          prompt("duplicate " + source + " as", file_stem(source) + "-copy", [this, create, source](const std::string& name) {
            auto text = host_.read_file(library_path(source));
            if (!text) {
              message_ = text.error().message;
              message_is_error_ = true;
              return;
            }
            create(name, *text);
          });
        }
        break;
      case U'D':
        if (library_selected_ < library_files_.size()) {
          pending_delete_ = library_files_[library_selected_];
          mode_ = Mode::confirm_delete;
        }
        break;
      default: break;
    }
  }
}

}  // namespace setplay::tui
