// Running the trials, summing them, and merging shards.
#include "setplay/eval/eval.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <mutex>
#include <thread>

#include "setplay/core/edit.hpp"
#include "setplay/eval/select.hpp"
#include "setplay/support/random.hpp"

namespace setplay::eval {

void PlayResult::add(const TrialResult& trial) {
  ++trials;
  if (trial.outcome == preview::Outcome::finished) {
    ++finished;
    ++cycles_to_finish[trial.cycles];
  }
  if (trial.our_goals > 0) ++with_goal;
  if (trial.failure) {
    ++failures[*trial.failure];
    auto [it, fresh] = example_trial.try_emplace(*trial.failure, trial.trial);
    if (!fresh) it->second = std::min(it->second, trial.trial);
  }
  if (trial.failure_ball) {
    const FieldProfile* profile = find_profile(field);
    if (profile) {
      const double cell = profile->length * kHeatCell;
      ++failure_cells[{static_cast<std::int32_t>(std::floor((trial.failure_ball->x + profile->length / 2) / cell)),
                       static_cast<std::int32_t>(std::floor((trial.failure_ball->y + profile->width / 2) / cell))}];
    }
  }
  for (std::uint32_t step : trial.steps_reached) ++reached[step];
  for (const TransitionKey& transition : trial.transitions) ++transitions[transition];
  if (trial.mirrored) ++mirrored;
  for (const std::string& end : trial.shots) ++shots[end];
  if (!trial.result.empty()) ++results[trial.result];
  if (trial.measures) {
    if (!measures) measures.emplace();
    measures->add(*trial.measures);
  }
}

void PlayResult::add(const PlayResult& other) {
  trials += other.trials;
  finished += other.finished;
  with_goal += other.with_goal;
  for (const auto& [key, n] : other.failures) failures[key] += n;
  for (const auto& [key, n] : other.reached) reached[key] += n;
  for (const auto& [key, n] : other.transitions) transitions[key] += n;
  for (const auto& [key, n] : other.cycles_to_finish) cycles_to_finish[key] += n;
  for (const auto& [key, n] : other.failure_cells) failure_cells[key] += n;
  mirrored += other.mirrored;
  for (const auto& [key, n] : other.shots) shots[key] += n;
  for (const auto& [key, n] : other.results) results[key] += n;
  if (other.measures) {
    if (!measures) measures.emplace();
    measures->add(*other.measures);
  }
  for (const auto& [key, trial] : other.example_trial) {
    auto [it, fresh] = example_trial.try_emplace(key, trial);
    if (!fresh) it->second = std::min(it->second, trial);
  }
}

std::uint32_t possession_cycles(const std::string& profile_name, std::uint32_t seconds) {
  const FieldProfile* profile = find_profile(profile_name);
  if (!profile) return 1;  // the trial fails on its profile anyway
  return std::max<std::uint32_t>(1, static_cast<std::uint32_t>(std::lround(seconds / profile->cycle_seconds)));
}

std::uint64_t base_seed(const EvalCase& c, const EvalOptions& options) {
  return options.seed.value_or(c.scenario.seed);
}

std::shared_ptr<const Setplay> competing_mirror(const Setplay& setplay, exec::SemanticsKind semantics) {
  if (!exec::semantics_of(semantics).mirrored_candidates || !setplay.invertible) return nullptr;
  auto mirrored = edit::mirrored_setplay(setplay);
  if (!mirrored) return nullptr;  // a y given by a parameter: the library could not either
  return std::make_shared<const Setplay>(std::move(*mirrored));
}

TrialResult run_trial(const EvalCase& c, std::uint64_t seed, std::uint64_t trial, exec::SemanticsKind semantics) {
  const auto mirrored = competing_mirror(*c.setplay, semantics);
  TrialOptions options;
  options.semantics = semantics;
  return run_trial(c, mirrored.get(), seed, trial, options);
}

TrialResult run_trial(const EvalCase& c, const Setplay* mirrored, std::uint64_t seed, std::uint64_t trial,
                      const TrialOptions& trial_options) {
  const exec::SemanticsKind semantics = trial_options.semantics;
  const preview::Scenario scenario = trial_scenario(c.scenario, c.variations, seed, trial);
  preview::PreviewOptions options;
  options.semantics = semantics;
  const Setplay* chosen = c.setplay;
  if (mirrored) {
    // The library's selection tests only step 0's condition; of two feasible copies it
    // draws one (both untried: equal weights), from a stream of its own per trial.
    const bool original = applies_in_scenario(*c.setplay, scenario, semantics).applies;
    const bool copy = applies_in_scenario(*mirrored, scenario, semantics).applies;
    Random draw((seed + trial) ^ 0x6d6972726f72ull);  // "mirror"
    if (copy && (!original || draw.uniform() < 0.5)) chosen = mirrored, options.inverted = true;
  }
  options.frames = trial_options.measures;  // the measures read the frames
  options.lines = false;
  // After the outcome the run watches whether the ball stays ours (the set piece's result).
  options.possession_cycles = possession_cycles(scenario.profile, trial_options.possession_seconds);
  std::optional<preview::MeasuresCollector> collector;
  if (trial_options.measures) collector.emplace();
  // A trial is the setplay's: it ends at the outcome. Under a strategy (the default
  // scenario has one) the preview would play on to timeLimit, which costs time and whose
  // events (a later goal, a ball lost after an abort) are no part of the result.
  options.play_on_after_end = false;
  TrialResult result;
  std::optional<std::uint32_t> step;  // the team's, as the events tell it
  std::optional<FailureKey> ball_lost, ball_out, abort;
  std::optional<Vec2> lost_at, out_at, abort_at;
  std::uint32_t out_cycle = 0;
  bool kept = false;
  auto where = [](const preview::TraceEvent& e) {
    return e.x && e.y ? std::optional<Vec2>(Vec2{*e.x, *e.y}) : std::nullopt;
  };
  result.trial = trial;
  result.mirrored = options.inverted;
  const preview::PreviewSummary summary = preview::run_preview_records(
      *chosen, scenario, options, [&](const preview::TraceRecord& record, const std::string&) {
        if (collector && !std::holds_alternative<preview::PreviewSummary>(record)) collector->add(record);
        const auto* e = std::get_if<preview::TraceEvent>(&record);
        if (!e) return true;
        using K = preview::TraceEventKind;
        const K name = e->event;
        if (name == K::step_entered) {
          step = e->step;
        } else if (name == K::transition_fired) {
          result.transitions.push_back({e->step.value_or(0), e->kind.value_or(""), e->next_step});
        } else if (name == K::ball_lost) {
          if (!ball_lost) ball_lost = FailureKey{"ballLost", step, e->kind.value_or("")}, lost_at = where(*e);
        } else if (name == K::ball_out) {
          if (!ball_out) ball_out = FailureKey{"ballOut", step, ""}, out_at = where(*e), out_cycle = e->cycle;
        } else if (name == K::goal) {
          if (e->team && *e->team == "our") ++result.our_goals;
        } else if (name == K::shot_ended) {
          if (e->team && *e->team == "our") result.shots.push_back(e->kind.value_or(""));
        } else if (name == K::possession) {
          kept = e->kind && *e->kind == "kept";
        } else if (name == K::abort) {
          abort = FailureKey{e->kind.value_or("aborted"), step, ""}, abort_at = where(*e);
        }
        return true;
      });
  // A ball out while the run watched the possession came after the setplay's end.
  if (ball_out && out_cycle > summary.cycles) ball_out.reset();
  result.outcome = summary.outcome;
  result.cycles = summary.cycles;
  const bool on_target = std::find(result.shots.begin(), result.shots.end(), "saved") != result.shots.end();
  result.result = result.our_goals > 0 ? "goal" : on_target ? "shotOnTarget" : kept ? "kept" : "lost";
  if (collector) result.measures = collector->measures();
  result.steps_reached = summary.steps_visited;
  std::sort(result.steps_reached.begin(), result.steps_reached.end());
  result.steps_reached.erase(std::unique(result.steps_reached.begin(), result.steps_reached.end()),
                             result.steps_reached.end());
  switch (summary.outcome) {
    case preview::Outcome::finished: break;
    case preview::Outcome::error: result.failure = FailureKey{"error", std::nullopt, summary.reason}; break;
    case preview::Outcome::aborted:
    case preview::Outcome::timeout:
      if (ball_lost) result.failure = ball_lost, result.failure_ball = lost_at;
      else if (ball_out) result.failure = ball_out, result.failure_ball = out_at;
      else if (summary.outcome == preview::Outcome::aborted)
        result.failure = abort.value_or(FailureKey{"aborted", step, ""}), result.failure_ball = abort_at;
      else result.failure = FailureKey{"timeout", step, ""};
      break;
  }
  return result;
}

std::optional<PlayResult> trials_within(const EvalCase& c, std::uint64_t base_seed, double budget_ms,
                                        std::uint64_t max_trials, const std::function<bool()>& stop) {
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::duration<double, std::milli>(budget_ms);
  PlayResult sums;
  do {
    if (stop && stop()) return std::nullopt;
    sums.add(run_trial(c, base_seed, sums.trials));
  } while (sums.trials < max_trials && std::chrono::steady_clock::now() < deadline);
  return sums;
}

namespace {

// The trial numbers of a shard: index, index + count, ... below trials.
std::uint64_t shard_trials(const EvalOptions& options) {
  if (options.shard_index >= options.trials) return 0;
  return (options.trials - options.shard_index + options.shard_count - 1) / options.shard_count;
}

}  // namespace

std::optional<EvalResult> evaluate(const std::vector<EvalCase>& cases, const EvalOptions& options) {
  EvalResult result;
  result.trials = options.trials;
  result.semantics = std::string(exec::semantics_of(options.semantics).name);
  if (options.shard_count > 1) result.shard = {options.shard_index, options.shard_count};
  const std::uint64_t per_case = shard_trials(options);
  result.possession_seconds = options.possession_seconds;
  result.measures = options.measures;
  TrialOptions trial_options;
  trial_options.semantics = options.semantics;
  trial_options.possession_seconds = options.possession_seconds;
  trial_options.measures = options.measures;
  const std::uint64_t total = per_case * cases.size();
  std::atomic<std::uint64_t> done{0};
  const std::uint32_t jobs = std::max<std::uint32_t>(1, options.jobs);
  auto cancelled = [&] { return options.cancel && options.cancel->load(std::memory_order_relaxed); };

  for (const EvalCase& c : cases) {
    const std::uint64_t seed = base_seed(c, options);
    const auto mirrored = competing_mirror(*c.setplay, options.semantics);
    std::atomic<std::uint64_t> next{0};
    std::vector<PlayResult> partial(jobs);
    for (PlayResult& sums : partial) sums.field = c.scenario.profile;
    auto work = [&](PlayResult& sums, std::uint32_t worker) {
      // Fewer atomic operations, still balanced; a real trial (seconds) one at a time.
      const std::uint64_t chunk = options.runner ? 1 : 8;
      for (;;) {
        const std::uint64_t begin = next.fetch_add(chunk, std::memory_order_relaxed);
        if (begin >= per_case) return;
        const std::uint64_t end = std::min(per_case, begin + chunk);
        for (std::uint64_t j = begin; j < end; ++j) {
          if (cancelled()) return;
          const std::uint64_t trial = options.shard_index + j * options.shard_count;
          sums.add(options.runner ? options.runner(c, seed, trial, worker)
                                  : run_trial(c, mirrored.get(), seed, trial, trial_options));
          done.fetch_add(1, std::memory_order_relaxed);
        }
      }
    };
    // The workers tell the calling thread when the last of them is done; until then it
    // reports progress about every 100 ms.
    std::mutex mutex;
    std::condition_variable all_done;
    std::uint32_t running = jobs;
    std::vector<std::thread> workers;
    for (std::uint32_t k = 0; k < jobs; ++k)
      workers.emplace_back([&, k] {
        work(partial[k], k);
        const std::lock_guard lock(mutex);
        if (--running == 0) all_done.notify_one();
      });
    {
      std::unique_lock lock(mutex);
      while (running > 0) {
        if (options.progress) {
          lock.unlock();
          options.progress(done.load(std::memory_order_relaxed), total);
          lock.lock();
        }
        all_done.wait_for(lock, std::chrono::milliseconds(100), [&] { return running == 0; });
      }
    }
    for (auto& worker : workers) worker.join();
    if (cancelled()) return std::nullopt;
    PlayResult play;
    play.file = c.file;
    play.setplay = c.setplay->name;
    play.scenario = c.scenario_name;
    play.seed = seed;
    play.field = c.scenario.profile;
    for (const PlayResult& sums : partial) play.add(sums);
    result.plays.push_back(std::move(play));
  }
  if (options.progress) options.progress(done.load(), total);
  return result;
}

Result<EvalResult> merge(const std::vector<EvalResult>& shards) {
  if (shards.empty()) return Failure{"no results to merge", ""};
  const EvalResult& first = shards.front();
  const std::uint32_t count = first.shard ? first.shard->second : 1;
  std::vector<bool> seen(count, false);
  EvalResult merged;
  merged.trials = first.trials;
  merged.semantics = first.semantics;
  merged.possession_seconds = first.possession_seconds;
  merged.measures = first.measures;
  for (const PlayResult& play : first.plays) {
    PlayResult empty;
    empty.file = play.file, empty.setplay = play.setplay, empty.scenario = play.scenario, empty.seed = play.seed;
    empty.field = play.field;
    merged.plays.push_back(std::move(empty));
  }
  for (std::size_t n = 0; n < shards.size(); ++n) {
    const EvalResult& shard = shards[n];
    const std::string which = "result " + std::to_string(n + 1);
    if (!shard.shard || shard.shard->second != count) {
      const std::string of = std::to_string(count);
      return Failure{which + ": not a shard of " + of + " (run with --shard K/" + of + ")", ""};
    }
    if (shard.semantics != first.semantics) {
      return Failure{which + ": semantics " + shard.semantics + ", the first has " + first.semantics, ""};
    }
    if (shard.possession_seconds != first.possession_seconds) {
      return Failure{which + ": possession kept for " + std::to_string(shard.possession_seconds) +
                         " s, the first has " + std::to_string(first.possession_seconds) + " s", ""};
    }
    if (shard.measures != first.measures) {
      return Failure{which + (shard.measures ? ": has" : ": has no") + std::string(" measures, the first ") +
                         (first.measures ? "has" : "has none"), ""};
    }
    if (shard.trials != first.trials) {
      return Failure{
          which + ": " + std::to_string(shard.trials) + " trials, the first has " + std::to_string(first.trials), ""};
    }
    if (seen[shard.shard->first]) {
      return Failure{which + ": shard " + std::to_string(shard.shard->first) + " given twice", ""};
    }
    seen[shard.shard->first] = true;
    if (shard.plays.size() != merged.plays.size()) {
      return Failure{which + ": other setplays than the first result", ""};
    }
    for (std::size_t k = 0; k < shard.plays.size(); ++k) {
      const PlayResult& play = shard.plays[k];
      PlayResult& into = merged.plays[k];
      if (play.file != into.file || play.setplay != into.setplay || play.scenario != into.scenario ||
          play.seed != into.seed || play.field != into.field) {
        return Failure{
            which + ": setplay " + std::to_string(k + 1) + " (" + play.setplay + ") differs from the first result's", ""};
      }
      into.add(play);
    }
  }
  for (std::uint32_t k = 0; k < count; ++k)
    if (!seen[k]) {
      return Failure{"shard " + std::to_string(k) + "/" + std::to_string(count) + " is missing", ""};
    }
  return merged;
}

Interval weighted_wilson_interval(double successes, double n, double z) {
  if (n <= 0) return {};
  const double p = std::clamp(successes / n, 0.0, 1.0);
  const double z2 = z * z;
  const double centre = (p + z2 / (2 * n)) / (1 + z2 / n);
  const double half = z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4 * n * n));
  // The ends are exact where they must be: none or all of the trials worked.
  return {p == 0 ? 0.0 : std::max(0.0, centre - half), p == 1 ? 1.0 : std::min(1.0, centre + half)};
}

Interval wilson_interval(std::uint64_t successes, std::uint64_t n, double z) {
  return weighted_wilson_interval(static_cast<double>(successes), static_cast<double>(n), z);
}

double success_rate(const PlayResult& play) {
  return play.trials == 0 ? 0 : static_cast<double>(play.finished) / static_cast<double>(play.trials);
}

std::optional<double> mean_cycles(const PlayResult& play) {
  if (play.finished == 0) return std::nullopt;
  std::uint64_t sum = 0;  // integers: the same in any order
  for (const auto& [cycles, n] : play.cycles_to_finish) sum += cycles * n;
  return static_cast<double>(sum) / static_cast<double>(play.finished);
}

std::optional<std::uint32_t> p90_cycles(const PlayResult& play) {
  if (play.finished == 0) return std::nullopt;
  // The smallest value with at least 90 % of the finished trials at or below it.
  const std::uint64_t rank = (play.finished * 9 + 9) / 10;
  std::uint64_t seen = 0;
  for (const auto& [cycles, n] : play.cycles_to_finish) {
    seen += n;
    if (seen >= rank) return cycles;
  }
  return play.cycles_to_finish.rbegin()->first;
}

std::optional<FailureKey> most_common_failure(const PlayResult& play) {
  std::optional<FailureKey> best;
  std::uint64_t best_n = 0;
  for (const auto& [key, n] : play.failures)  // ties: the first in key order
    if (n > best_n) best = key, best_n = n;
  return best;
}

std::uint64_t shots_of(const PlayResult& play, std::string_view end) {
  const auto it = play.shots.find(std::string(end));
  return it == play.shots.end() ? 0 : it->second;
}

std::uint64_t shots_on_target(const PlayResult& play) { return shots_of(play, "goal") + shots_of(play, "saved"); }

bool results_known(const PlayResult& play) {
  for (std::string_view r : kSetPieceResults)
    if (trials_with_result(play, r) > 0) return true;
  return play.trials == 0;
}

std::uint64_t trials_with_result(const PlayResult& play, std::string_view result) {
  const auto it = play.results.find(std::string(result));
  return it == play.results.end() ? 0 : it->second;
}

std::string describe(const FailureKey& failure) {
  std::string text = failure.cause;
  if (!failure.detail.empty() && failure.cause != "error") text += " (" + failure.detail + ")";
  if (failure.step) text += " in step " + std::to_string(*failure.step);
  else if (failure.cause != "error") text += " before step 0";
  if (failure.cause == "error") text += ": " + failure.detail;
  return text;
}

}  // namespace setplay::eval
