// The preview and its clock: the sibling scenario, the recorded preview played frame by
// frame, the live run and estimate after an edit, and tick(), which also polls the file
// on disk (editor_files.cpp).
#include <algorithm>
#include <cmath>
#include <filesystem>

#include "setplay/preview/preview.hpp"
#include "setplay/eval/eval.hpp"
#include "setplay/tui/editor.hpp"
#include "setplay/tui/formation_editor.hpp"
#include "setplay/tui/keys.hpp"

namespace setplay::tui {
namespace {

constexpr double kDiskPollSeconds = 0.2;

constexpr double kLiveBudgetMs = 15;  // the live estimate's budget per edit
constexpr std::uint64_t kLiveMaxTrials = 500;

}  // namespace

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
  if (disk_.due(kDiskPollSeconds) && mode_ == Mode::normal) check_disk();
  const double now = host_.now_seconds();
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

}  // namespace setplay::tui
