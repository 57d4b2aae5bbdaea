#include "live_api.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>

#include "api_error.hpp"
#include "library_store.hpp"
#include "preview_registry.hpp"
#include "prepared_preview.hpp"
#include "setplay/eval/eval.hpp"

namespace setplay::server {

using nlohmann::json;

namespace {

constexpr std::size_t kMaxSessions = 1024;   // sessions remembered (the oldest go first)
constexpr std::uint32_t kMaxPathPoints = 80;  // per path: enough for a light overlay, cheap to draw each frame
constexpr double kDefaultBudgetMs = 40, kMaxBudgetMs = 2000;
constexpr std::uint64_t kMaxEstimateTrials = 2000;

json point(Vec2 p) { return json::array({std::round(p.x * 100) / 100, std::round(p.y * 100) / 100}); }

// Every k-th point of a path, and its last: at most kMaxPathPoints.
json thinned(const std::vector<Vec2>& path) {
  json out = json::array();
  if (path.empty()) return out;
  const std::size_t every = std::max<std::size_t>(1, (path.size() + kMaxPathPoints - 1) / kMaxPathPoints);
  for (std::size_t i = 0; i < path.size(); i += every) out.push_back(point(path[i]));
  if ((path.size() - 1) % every != 0) out.push_back(point(path.back()));
  return out;
}

[[noreturn]] void superseded() { throw ApiError(409, "superseded", {{"superseded", true}}); }

}  // namespace

std::uint64_t LiveRuns::begin(const std::string& session) {
  std::lock_guard lock(mutex_);
  if (newest_.size() >= kMaxSessions && !newest_.contains(session)) {
    auto oldest = std::min_element(newest_.begin(), newest_.end(), [](const auto& a, const auto& b) { return a.second < b.second; });
    newest_.erase(oldest);
  }
  return newest_[session] = ++next_;
}

bool LiveRuns::current(const std::string& session, std::uint64_t run) {
  std::lock_guard lock(mutex_);
  auto it = newest_.find(session);
  return it != newest_.end() && it->second == run;
}

json live_route(const json& request, const LibraryStore& library, LiveRuns& runs) {
  const auto started = std::chrono::steady_clock::now();
  auto session_field = request.find("session");
  if (session_field == request.end() || !session_field->is_string() || session_field->get_ref<const std::string&>().empty() ||
      session_field->get_ref<const std::string&>().size() > 100)
    throw ApiError(400, "field \"session\" must be a string of 1 to 100 characters");
  const std::string session = session_field->get<std::string>();
  double budget_ms = kDefaultBudgetMs;
  if (auto b = request.find("budgetMs"); b != request.end() && !b->is_null()) {
    if (!b->is_number() || b->get<double>() < 0 || b->get<double>() > kMaxBudgetMs)
      throw ApiError(400, "field \"budgetMs\" must be a number from 0 to " + std::to_string(static_cast<int>(kMaxBudgetMs)));
    budget_ms = b->get<double>();
  }
  const std::uint64_t run = runs.begin(session);
  std::shared_ptr<PreparedPreview> prepared = prepare_preview(request, &library);
  if (!runs.current(session, run)) superseded();

  // The run to the setplay's end: outcome and paths (no encoded lines, no play after it).
  preview::PreviewOptions options = prepared->options;
  options.lines = false;
  options.play_on_after_end = false;
  std::vector<Vec2> ball;
  std::map<std::uint32_t, std::pair<std::string, std::vector<Vec2>>> players;
  std::uint32_t checked = 0;
  const auto sink = [&](const preview::TraceRecord& record, const std::string&) {
    if (const auto* frame = std::get_if<preview::TraceFrame>(&record)) {
      ball.push_back(frame->ball);
      for (const auto& p : frame->players) {
        if (p.team != Team::our) continue;
        auto& [role, path] = players[p.number];
        if (role.empty()) role = p.role;
        path.push_back(p.position);
      }
      // A newer edit stops this run (looked at every 20 cycles: the lock is cheap, not free).
      if (++checked % 20 == 0 && !runs.current(session, run)) return false;
    }
    return true;
  };
  const preview::PreviewSummary summary = preview::run_preview_records(prepared->setplay, prepared->scenario, options, sink);
  if (summary.stopped_by_sink || !runs.current(session, run)) superseded();
  const double preview_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();

  json paths = json::array();
  for (const auto& [number, entry] : players)
    paths.push_back({{"number", number}, {"role", entry.first}, {"points", thinned(entry.second)}});

  // The quick estimate: trials of the scenario's variations within the budget.
  eval::EvalCase c;
  c.setplay = &prepared->setplay;
  c.scenario = prepared->scenario;
  // The variations: the scenario's own, else those of the library scenario named in
  // `variationsFrom` (the file's own scenario, while the field's ball and opponents play).
  json variations_source = request.contains("scenario") ? request["scenario"] : json(nullptr);
  if (auto from = request.find("variationsFrom"); from != request.end() && !from->is_null() &&
                                                   !(variations_source.is_object() && variations_source.contains("variations"))) {
    if (!from->is_string()) throw ApiError(400, "field \"variationsFrom\" must be a library scenario's name");
    const auto name = scenario_name(from->get<std::string>());
    if (!name) throw ApiError(400, "invalid library scenario name in \"variationsFrom\"");
    const auto text = library.read_scenario(*name);
    if (!text) throw ApiError(404, "no library scenario " + *name + ".scenario.json");
    variations_source = json::parse(*text, nullptr, false);
  }
  if (variations_source.is_object()) {
    if (auto found = variations_source.find("variations"); found != variations_source.end()) {
      Result<eval::Variations> decoded = eval::decode_variations(*found);
      if (!decoded) throw ApiError(400, "scenario: " + describe(decoded.error()));
      c.variations = std::move(*decoded);
    }
  }
  eval::EvalOptions eval_options;
  eval_options.seed = prepared->options.seed;
  const std::uint64_t seed = eval::base_seed(c, eval_options);
  const std::optional<eval::PlayResult> sums = eval::trials_within(c, seed, budget_ms, kMaxEstimateTrials,
                                                                 [&] { return !runs.current(session, run); });
  if (!sums) superseded();
  const eval::Interval interval = eval::wilson_interval(sums->finished, sums->trials);
  const json estimate = {{"trials", sums->trials}, {"finished", sums->finished}, {"rate", eval::success_rate(*sums)},
                         {"interval95", {interval.low, interval.high}}, {"varied", eval::varies(c.variations)}};
  const double total_ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - started).count();
  return {{"outcome", preview::outcome_name(summary.outcome)},
          {"reason", summary.reason},
          {"cycles", summary.cycles},
          {"steps", summary.steps_visited},
          {"ball", thinned(ball)},
          {"players", paths},
          {"estimate", estimate},
          {"ms", {{"preview", std::round(preview_ms * 10) / 10}, {"total", std::round(total_ms * 10) / 10}}}};
}

}  // namespace setplay::server
