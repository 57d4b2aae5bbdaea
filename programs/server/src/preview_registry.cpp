#include "preview_registry.hpp"
#include "prepared_preview.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

#include "api_error.hpp"
#include "language_api.hpp"
#include "strategy_api.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"

#include "setplay/preview/preview.hpp"
#include "setplay/eval/eval.hpp"
#include "setplay/eval/variations.hpp"

namespace setplay::server {

using nlohmann::json;

namespace {

std::string new_preview_id() {
  static std::mutex mutex;
  static std::mt19937_64 generator{std::random_device{}()};
  std::lock_guard lock(mutex);
  char id[20];
  std::snprintf(id, sizeof id, "p%016llx", static_cast<unsigned long long>(generator()));
  return id;
}

Setplay choose_setplay(Document& document, const json& request) {
  if (document.setplays.empty()) throw ApiError(422, "the document has no setplay to preview");
  std::string wanted = optional_string(request, "setplay", "");
  if (wanted.empty()) return std::move(document.setplays.front());
  for (auto& setplay : document.setplays) {
    if (setplay.name == wanted) return std::move(setplay);
  }
  throw ApiError(400, "the document has no setplay named \"" + wanted + "\"");
}

// "editorScenario": the browser's scenario text (POST /api/scenario/edit), holding only
// what the user placed: its ball, when it has one, and its opponents replace the default
// scenario's; our players and the play mode stay the setplay's.
void apply_editor_scenario(const json& request, preview::Scenario& scenario) {
  auto it = request.find("editorScenario");
  if (it == request.end() || it->is_null()) return;
  if (request.contains("scenario") && !request.at("scenario").is_null())
    throw ApiError(400, "give \"scenario\" or \"editorScenario\", not both");
  if (!it->is_string()) throw ApiError(400, "field \"editorScenario\" must be the scenario's JSON text");
  const std::string& text = it->get_ref<const std::string&>();
  Result<preview::Scenario> decoded = preview::parse_scenario(text);
  if (!decoded) throw ApiError(400, "editorScenario: " + describe(decoded.error()));
  preview::Scenario own = std::move(decoded).value();
  // It decoded, so it is a bounded JSON object.
  if (json::parse(text).contains("ball")) scenario.ball = own.ball;
  scenario.opponents = std::move(own.opponents);
}

// Trial i of `setplay eval` (docs/eval.md): the scenario's variations drawn from
// seed + i, the seed the request's or the scenario's, as `setplay preview --trial` does.
void use_trial(PreparedPreview& prepared, const json& request, std::uint64_t trial, bool real) {
  eval::Variations variations;
  if (auto scenario = request.find("scenario"); scenario != request.end() && scenario->is_object()) {
    if (auto found = scenario->find("variations"); found != scenario->end()) {
      Result<eval::Variations> decoded = eval::decode_variations(*found);
      if (!decoded) throw ApiError(400, "scenario: " + describe(decoded.error()));
      variations = std::move(*decoded);
    }
  }
  const std::uint64_t base = prepared.options.seed.value_or(prepared.scenario.seed);
  if (real) prepared.real = PreparedPreview::Real{prepared.scenario, variations, base, trial};
  prepared.scenario = eval::trial_scenario(prepared.scenario, variations, base, trial);
  prepared.options.seed.reset();  // the trial's kick-noise seed is part of its scenario
  // As eval's trial, it watches what came of the set piece after the setplay.
  prepared.options.possession_cycles = eval::possession_cycles(prepared.scenario.profile, eval::kDefaultPossessionSeconds);
}

std::shared_ptr<PreparedPreview> prepare(const json& request, const LibraryStore* library) {
  Document document;
  if (request.contains("document")) {
    document = decode_document(request.at("document"));
  } else if (request.contains("text")) {
    document = parse_cleanly(required_string(request, "text")).document;
  } else {
    throw ApiError(400, "expected a field \"text\" or \"document\"");
  }
  auto prepared = std::make_shared<PreparedPreview>();
  prepared->setplay = choose_setplay(document, request);
  const std::string profile = checked_profile(request);
  prepared->scenario = preview::default_scenario(prepared->setplay, *find_profile(profile));
  if (auto scenario = request.find("scenario"); scenario != request.end() && !scenario->is_null()) {
    if (!scenario->is_object()) throw ApiError(400, "field \"scenario\" must be an object");
    Result<preview::Scenario> decoded = preview::decode_scenario(*scenario);
    if (!decoded) throw ApiError(400, "scenario: " + describe(decoded.error()));
    prepared->scenario = std::move(decoded).value();
  }
  apply_editor_scenario(request, prepared->scenario);
  if (!prepared->scenario.strategy_file.empty()) {
    if (!library) throw ApiError(400, "scenario: /strategy: strategy files are read from a library");
    attach_library_strategy(prepared->scenario, *library);
  }
  if (request.contains("profile")) prepared->options.profile_override = profile;
  prepared->options.semantics = checked_semantics(request);
  if (auto seed = request.find("seed"); seed != request.end() && !seed->is_null()) {
    if (!seed->is_number_unsigned()) throw ApiError(400, "field \"seed\" must be an unsigned integer");
    prepared->options.seed = seed->get<std::uint64_t>();
  }
  // "engine": "preview" (the default) or "rcssserver", a trial run for real (real_trial_api.hpp).
  bool real = false;
  if (auto engine = request.find("engine"); engine != request.end() && !engine->is_null()) {
    if (!engine->is_string() || (*engine != "preview" && *engine != "rcssserver"))
      throw ApiError(400, "field \"engine\" must be \"preview\" or \"rcssserver\"");
    real = *engine == "rcssserver";
  }
  auto trial = request.find("trial");
  const bool has_trial = trial != request.end() && !trial->is_null();
  if (real && !has_trial)
    throw ApiError(400, "engine \"rcssserver\" runs a trial of an evaluation: give \"trial\"");
  if (real && prepared->scenario.profile != "rcss2d")
    throw ApiError(400, "engine \"rcssserver\" plays the rcss2d field, not " + prepared->scenario.profile);
  if (has_trial) {
    if (!trial->is_number_unsigned()) throw ApiError(400, "field \"trial\" must be an unsigned integer");
    use_trial(*prepared, request, trial->get<std::uint64_t>(), real);
  }
  return prepared;
}

}  // namespace

std::shared_ptr<PreparedPreview> prepare_preview(const json& request, const LibraryStore* library) {
  return prepare(request, library);
}

PreviewRegistry::PreviewRegistry(std::chrono::milliseconds expiry, std::size_t capacity, std::size_t max_bytes,
                                 const LibraryStore* library)
    : expiry_(expiry), capacity_(std::max<std::size_t>(capacity, 1)), max_bytes_(max_bytes), library_(library) {}

PreviewRegistry::~PreviewRegistry() = default;

void PreviewRegistry::expire_locked(std::chrono::steady_clock::time_point now, std::size_t incoming) {
  for (auto it = entries_.begin(); it != entries_.end();) {
    if (now - it->second.last_used > expiry_) {
      bytes_ -= it->second.request.size();
      it = entries_.erase(it);
    } else {
      ++it;
    }
  }
  while (!entries_.empty() && (entries_.size() >= capacity_ || bytes_ + incoming > max_bytes_)) {
    auto oldest = entries_.begin();
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->second.last_used < oldest->second.last_used) oldest = it;
    }
    bytes_ -= oldest->second.request.size();
    entries_.erase(oldest);
  }
}

std::size_t PreviewRegistry::kept_bytes() {
  std::lock_guard lock(mutex_);
  return bytes_;
}

std::string PreviewRegistry::create(const json& request) {
  prepare(request, library_);  // refuses a bad request now, not when its stream opens
  std::string kept = request.dump(-1, ' ', false, json::error_handler_t::replace);
  if (kept.size() > max_bytes_) {
    throw ApiError(413, "preview request of " + std::to_string(kept.size()) + " bytes is larger than the " +
                            std::to_string(max_bytes_) + " bytes kept for previews");
  }
  auto now = std::chrono::steady_clock::now();
  std::lock_guard lock(mutex_);
  expire_locked(now, kept.size());
  std::string id = new_preview_id();
  bytes_ += kept.size();
  entries_[id] = Entry{std::move(kept), now};
  return id;
}

std::shared_ptr<const PreparedPreview> PreviewRegistry::find(const std::string& id) {
  auto now = std::chrono::steady_clock::now();
  std::string request;
  {
    std::lock_guard lock(mutex_);
    auto it = entries_.find(id);
    if (it == entries_.end()) return nullptr;
    if (now - it->second.last_used > expiry_) {
      bytes_ -= it->second.request.size();
      entries_.erase(it);
      return nullptr;
    }
    it->second.last_used = now;
    request = it->second.request;
  }
  return prepare(json::parse(request), library_);  // outside the lock: a big text takes a while
}

PreviewRunResult PreviewRegistry::run(const PreparedPreview& preview, const TraceEmitter& emit) {
  PreviewRunResult result;
  // The SSE event name is the record's type; the data is the engine's own encoding.
  auto sink = [&](const preview::TraceRecord& record, const std::string& line) {
    const std::string kind(preview::trace_record_type(record));
    if (kind == "summary") result.summary_sent = true;
    if (!emit(kind, line)) {
      result.stopped = true;
      return false;
    }
    return true;
  };
  preview::PreviewSummary summary =
      preview::run_preview_records(preview.setplay, preview.scenario, preview.options, sink);
  if (!result.summary_sent && !result.stopped) {
    result.error = summary.reason.empty() ? "the preview ended without a summary" : summary.reason;
  }
  return result;
}

}  // namespace setplay::server
