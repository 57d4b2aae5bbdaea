// The editor's buffer and selection: opening a file, the text re-read and re-checked
// after every change, which setplay, step and participant the panes show, and running a
// command of the edit engine as one undo step. The rest of its behaviour is in the files
// editor_parts.hpp lists; drawing is in screen.cpp.
#include <algorithm>

#include "editor_parts.hpp"
#include "setplay/tui/editor.hpp"
#include "setplay/tui/formation_editor.hpp"

namespace setplay::tui {

Editor::Editor(Host& host, EditorOptions options) : host_(host), options_(std::move(options)), disk_(host) {
  profile_ = &default_profile();
  profile_name_ = std::string(profile_->name);
}

Editor::Editor(Editor&&) = default;
Editor::~Editor() = default;

bool Editor::dirty() const {
  if (mode_ == Mode::formation && formation_) return formation_->dirty();
  return text_ != disk_.text();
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
  disk_.holds(path, *text);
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

}  // namespace setplay::tui
