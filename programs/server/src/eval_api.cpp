#include "eval_api.hpp"

#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <nlohmann/json.hpp>
#include <random>

#include "api_error.hpp"
#include "language_api.hpp"
#include "strategy_api.hpp"
#include "library_store.hpp"
#include "setplay/eval/eval.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/json.hpp"
#include "setplay/eval/variations.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::server {

using nlohmann::json;
using Clock = std::chrono::steady_clock;

struct PreparedEval {
  std::deque<Document> documents;  // kept in place: the cases point into them
  std::vector<eval::EvalCase> cases;
  eval::EvalOptions options;
};

struct EvalQueue::Job {
  std::string id;
  std::unique_ptr<PreparedEval> prepared;  // dropped once it ran
  EvalState state = EvalState::queued;
  std::atomic<bool> cancel{false};
  std::uint64_t done = 0, total = 0, version = 0;
  Clock::time_point started, finished;
  std::string result, error;
  int watchers = 0;
  bool streamed = false;             // a stream was opened on it once
  Clock::time_point last_followed;   // its POST, or the last GET of its state
};

const char* eval_state_name(EvalState state) {
  switch (state) {
    case EvalState::queued: return "queued";
    case EvalState::running: return "running";
    case EvalState::done: return "done";
    case EvalState::cancelled: return "cancelled";
    case EvalState::failed: return "failed";
  }
  return "failed";
}

namespace {

std::string new_eval_id() {
  static std::mutex mutex;
  static std::mt19937_64 generator{std::random_device{}()};
  std::lock_guard lock(mutex);
  char id[20];
  std::snprintf(id, sizeof id, "e%016llx", static_cast<unsigned long long>(generator()));
  return id;
}

std::uint64_t bounded_count(const json& request, const char* field, std::uint64_t low, std::uint64_t high) {
  const json& value = request.at(field);
  if (!value.is_number_unsigned() || value.get<std::uint64_t>() < low || value.get<std::uint64_t>() > high) {
    throw ApiError(400, std::string("field \"") + field + "\" must be an integer from " + std::to_string(low) +
                            " to " + std::to_string(high));
  }
  return value.get<std::uint64_t>();
}

eval::ScenarioFile scenario_from_text(const std::string& text, const std::string& what) {
  Result<eval::ScenarioFile> file = eval::parse_scenario_file(text);
  if (!file) throw ApiError(400, what + ": " + describe(file.error()));
  return std::move(*file);
}

std::string checked_scenario_name(const json& value) {
  if (!value.is_string()) throw ApiError(400, "field \"libraryScenario\" must be a string");
  auto name = scenario_name(value.get<std::string>());
  if (!name) throw ApiError(400, "invalid library scenario name in \"libraryScenario\"");
  return *name;
}

std::unique_ptr<PreparedEval> prepare_eval(const json& request, const LibraryStore& library) {
  auto prepared = std::make_unique<PreparedEval>();
  if (!request.contains("trials")) throw ApiError(400, "missing field \"trials\"");
  prepared->options.trials = bounded_count(request, "trials", 1, kMaxEvalTrials);
  // The trial threads never outnumber the cores: more would only share them.
  const std::uint64_t cores = std::max(1u, std::thread::hardware_concurrency());
  const std::uint64_t jobs = request.contains("jobs") && !request["jobs"].is_null()
                                 ? bounded_count(request, "jobs", 1, 256)
                                 : 1;
  prepared->options.jobs = static_cast<std::uint32_t>(std::min(jobs, cores));
  if (auto seed = request.find("seed"); seed != request.end() && !seed->is_null()) {
    if (!seed->is_number_unsigned()) throw ApiError(400, "field \"seed\" must be an unsigned integer");
    prepared->options.seed = seed->get<std::uint64_t>();
  }
  prepared->options.semantics = checked_semantics(request);

  // The setplays: a text, or a library file with its sibling scenario.
  const bool has_text = request.contains("text"), has_file = request.contains("file");
  if (has_text == has_file) throw ApiError(400, "give one of the fields \"text\" and \"file\"");
  std::string file_name, text;
  std::optional<std::string> sibling;
  if (has_file) {
    const std::string& requested = required_string(request, "file");
    auto name = library_name(requested);
    if (!name) throw ApiError(400, "invalid library name in \"file\"");
    auto file = library.read(*name);
    if (!file) throw ApiError(404, "no library file named \"" + *name + "\"");
    text = std::move(file->text);
    file_name = *name + ".setplay";
    sibling = *name;
  } else {
    text = required_string(request, "text");
    file_name = optional_string(request, "name", "<text>");
  }
  Document& document = prepared->documents.emplace_back(parse_cleanly(text).document);
  const std::string wanted = optional_string(request, "setplay", "");

  // The scenario: given, named in the library, the file's sibling, or the default one.
  const bool has_scenario = request.contains("scenario") && !request["scenario"].is_null();
  const bool has_library_scenario = request.contains("libraryScenario") && !request["libraryScenario"].is_null();
  if (has_scenario && has_library_scenario) throw ApiError(400, "give \"scenario\" or \"libraryScenario\", not both");
  std::optional<eval::ScenarioFile> scenario;
  std::string scenario_label = "default";
  if (has_scenario) {
    if (!request["scenario"].is_object()) throw ApiError(400, "field \"scenario\" must be an object");
    scenario = scenario_from_text(request["scenario"].dump(), "scenario");
    scenario_label = "request";
  } else if (has_library_scenario || sibling) {
    const std::string name = has_library_scenario ? checked_scenario_name(request["libraryScenario"]) : *sibling;
    auto scenario_text = library.read_scenario(name);
    if (!scenario_text && has_library_scenario) throw ApiError(404, "no library scenario " + name + ".scenario.json");
    if (scenario_text) {
      scenario = scenario_from_text(*scenario_text, name + ".scenario.json");
      scenario_label = name + ".scenario.json";
    }
  }
  const FieldProfile* profile = request.contains("profile") ? find_profile(checked_profile(request))
                                                            : &infer_profile(document);

  for (const Setplay& setplay : document.setplays) {
    if (!wanted.empty() && setplay.name != wanted) continue;
    eval::EvalCase c;
    c.file = file_name;
    c.setplay = &setplay;
    c.scenario_name = scenario_label;
    if (scenario) {
      c.scenario = scenario->scenario;
      c.variations = scenario->variations;
      attach_library_strategy(c.scenario, library);
    } else {
      c.scenario = preview::default_scenario(setplay, *profile);
    }
    prepared->cases.push_back(std::move(c));
  }
  if (prepared->cases.empty()) {
    throw ApiError(wanted.empty() ? 422 : 400, wanted.empty() ? std::string("the document has no setplay to evaluate")
                                                              : "the document has no setplay named \"" + wanted + "\"");
  }
  if (prepared->options.trials * prepared->cases.size() > kMaxEvalTotalTrials) {
    throw ApiError(400, std::to_string(prepared->options.trials) + " trials of " +
                            std::to_string(prepared->cases.size()) + " setplays are more than " +
                            std::to_string(kMaxEvalTotalTrials) + " trials in all");
  }
  return prepared;
}

}  // namespace

EvalQueue::EvalQueue(std::size_t max_waiting, std::chrono::milliseconds keep_finished,
                     std::chrono::milliseconds follow_timeout)
    : max_waiting_(max_waiting), keep_finished_(keep_finished), follow_timeout_(follow_timeout) {
  runner_ = std::thread([this] { run_loop(); });
}

EvalQueue::~EvalQueue() { stop(); }

void EvalQueue::stop() {
  {
    std::lock_guard lock(mutex_);
    stopping_ = true;
    for (auto& [id, job] : jobs_) job->cancel = true;
  }
  changed_.notify_all();
  if (runner_.joinable() && runner_.get_id() != std::this_thread::get_id()) runner_.join();
}

void EvalQueue::run_loop() {
  // Below the HTTP workers: a nice value is per thread on Linux and the trial threads
  // that eval::evaluate starts inherit it, so a running evaluation takes the cores only
  // when previews and parses leave them idle.
  ::setpriority(PRIO_PROCESS, static_cast<id_t>(::gettid()), 10);
  for (;;) {
    std::shared_ptr<Job> job;
    {
      std::unique_lock lock(mutex_);
      changed_.wait(lock, [&] { return stopping_ || !waiting_.empty(); });
      if (stopping_) return;
      cancel_unfollowed_locked(Clock::now());  // the next one may have waited unfollowed
      if (waiting_.empty()) continue;
      job = waiting_.front();
      waiting_.pop_front();
      job->state = EvalState::running;
      job->started = Clock::now();
      ++job->version;
      for (auto& other : waiting_) ++other->version;  // their place in the queue moved
    }
    changed_.notify_all();
    eval::EvalOptions options = job->prepared->options;
    options.cancel = &job->cancel;
    options.progress = [&](std::uint64_t done, std::uint64_t total) {
      {
        std::lock_guard lock(mutex_);
        job->done = done;
        job->total = total;
        ++job->version;
        cancel_unfollowed_locked(Clock::now());  // about every 100 ms while one runs
      }
      changed_.notify_all();
    };
    std::optional<eval::EvalResult> result;
    std::string error;
    try {
      result = eval::evaluate(job->prepared->cases, options);
    } catch (const std::exception& failure) {
      error = failure.what();
    }
    std::string encoded = result ? eval::to_json(*result).dump(-1, ' ', false, json::error_handler_t::replace) : "";
    {
      std::lock_guard lock(mutex_);
      job->state = result ? EvalState::done : error.empty() ? EvalState::cancelled : EvalState::failed;
      job->result = std::move(encoded);
      job->error = std::move(error);
      job->finished = Clock::now();
      job->prepared.reset();
      ++job->version;
    }
    changed_.notify_all();
  }
}

void EvalQueue::expire_locked(Clock::time_point now) {
  std::vector<std::shared_ptr<Job>> finished;
  for (auto it = jobs_.begin(); it != jobs_.end();) {
    const bool over = it->second->state != EvalState::queued && it->second->state != EvalState::running;
    if (over && now - it->second->finished > keep_finished_) {
      it = jobs_.erase(it);
      continue;
    }
    if (over) finished.push_back(it->second);
    ++it;
  }
  constexpr std::size_t kept = 16;
  if (finished.size() <= kept) return;
  std::sort(finished.begin(), finished.end(), [](const auto& a, const auto& b) { return a->finished < b->finished; });
  for (std::size_t k = 0; k + kept < finished.size(); ++k) jobs_.erase(finished[k]->id);
}

// An evaluation whose client went before it opened the stream (a POST and nothing more)
// would otherwise run to its end and hold the queue: past follow_timeout_ without a stream
// or a GET it is cancelled. Once a stream was opened, closing the last one cancels
// (unwatch).
void EvalQueue::cancel_unfollowed_locked(Clock::time_point now) {
  auto unfollowed = [&](const Job& job) {
    return !job.streamed && job.watchers == 0 && now - job.last_followed > follow_timeout_;
  };
  std::vector<std::shared_ptr<Job>> dropped;
  for (const auto& job : waiting_)
    if (unfollowed(*job)) dropped.push_back(job);
  for (const auto& job : dropped) cancel_queued_locked(job);
  for (auto& [id, job] : jobs_)
    if (job->state == EvalState::running && unfollowed(*job)) job->cancel = true;  // ends within a trial
  if (!dropped.empty()) changed_.notify_all();
}

void EvalQueue::cancel_queued_locked(const std::shared_ptr<Job>& job) {
  waiting_.erase(std::find(waiting_.begin(), waiting_.end(), job));
  job->state = EvalState::cancelled;
  job->finished = Clock::now();
  job->prepared.reset();
  ++job->version;
  for (auto& other : waiting_) ++other->version;  // their place in the queue moved
}

std::string EvalQueue::submit(const json& request, const LibraryStore& library) {
  auto prepared = prepare_eval(request, library);  // outside the lock: parsing takes a while
  std::unique_lock lock(mutex_);
  expire_locked(Clock::now());
  cancel_unfollowed_locked(Clock::now());
  if (stopping_) throw ApiError(503, "the server is stopping");
  if (waiting_.size() >= max_waiting_) {
    throw ApiError(429, std::to_string(waiting_.size()) + " evaluations are waiting already (the limit); " +
                            "wait for one to end or cancel one");
  }
  auto job = std::make_shared<Job>();
  job->id = new_eval_id();
  job->prepared = std::move(prepared);
  job->total = job->prepared->options.trials * job->prepared->cases.size();
  job->last_followed = Clock::now();
  jobs_[job->id] = job;
  waiting_.push_back(job);
  lock.unlock();
  changed_.notify_all();
  return job->id;
}

bool EvalQueue::exists(const std::string& id) {
  std::lock_guard lock(mutex_);
  expire_locked(Clock::now());
  return jobs_.count(id) != 0;
}

EvalSnapshot EvalQueue::snapshot_locked(const Job& job) const {
  EvalSnapshot s;
  s.state = job.state;
  s.done = job.done;
  s.total = job.total;
  s.version = job.version;
  if (job.state != EvalState::queued) {
    const auto end = job.state == EvalState::running ? Clock::now() : job.finished;
    s.seconds = std::chrono::duration<double>(end - job.started).count();
  } else {
    s.queue_position = static_cast<std::size_t>(
        std::find_if(waiting_.begin(), waiting_.end(), [&](const auto& j) { return j.get() == &job; }) -
        waiting_.begin());
  }
  s.result = job.result;
  s.error = job.error;
  return s;
}

std::optional<EvalSnapshot> EvalQueue::wait(const std::string& id, std::uint64_t seen_version,
                                            std::chrono::milliseconds timeout) {
  std::unique_lock lock(mutex_);
  auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  std::shared_ptr<Job> job = it->second;
  // A follower that comes back after the timeout finds the evaluation cancelled: the sweep
  // runs here too, so it does not wait on the running evaluation's next progress report
  // (which a loaded machine can hold up for seconds: the evaluation runs niced).
  cancel_unfollowed_locked(Clock::now());
  job->last_followed = Clock::now();
  changed_.wait_for(lock, timeout, [&] { return stopping_ || job->version != seen_version; });
  return snapshot_locked(*job);
}

std::optional<EvalState> EvalQueue::cancel(const std::string& id) {
  std::unique_lock lock(mutex_);
  auto it = jobs_.find(id);
  if (it == jobs_.end()) return std::nullopt;
  std::shared_ptr<Job> job = it->second;
  if (job->state == EvalState::queued) {
    cancel_queued_locked(job);
  } else if (job->state == EvalState::running) {
    job->cancel = true;
    // Each trial thread stops after its current trial: a few milliseconds.
    changed_.wait_for(lock, std::chrono::seconds(5), [&] { return job->state != EvalState::running; });
  }
  const EvalState state = job->state;
  lock.unlock();
  changed_.notify_all();
  return state;
}

void EvalQueue::watch(const std::string& id) {
  std::lock_guard lock(mutex_);
  if (auto it = jobs_.find(id); it != jobs_.end()) {
    ++it->second->watchers;
    it->second->streamed = true;
  }
}

void EvalQueue::unwatch(const std::string& id) {
  std::string to_cancel;
  {
    std::lock_guard lock(mutex_);
    auto it = jobs_.find(id);
    if (it == jobs_.end()) return;
    Job& job = *it->second;
    if (--job.watchers == 0 && (job.state == EvalState::queued || job.state == EvalState::running)) to_cancel = id;
  }
  if (!to_cancel.empty()) cancel(to_cancel);
}

}  // namespace setplay::server
