// Monte Carlo evaluation of setplays (docs/eval.md): many trials of the preview, each
// with its own draw of the scenario's variations, summed into counts that do not depend
// on the order the trials ran in, so any number of threads or shards gives the same result.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <tuple>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "setplay/preview/measures.hpp"
#include "setplay/preview/preview.hpp"
#include "setplay/eval/variations.hpp"
#include "setplay/core/model.hpp"

namespace setplay::eval {

inline constexpr std::uint64_t kMaxTrials = 100'000'000;  // per setplay, for the CLI
inline constexpr double kHeatCell = 1.0 / 21;              // a heat-map cell, of the field length
// The result file's format (docs/eval.md, "Formats"); 2 added the shots, the set piece's
// result and the measures. Results of another version do not decode (nor merge).
inline constexpr std::uint32_t kResultFormatVersion = 2;
inline constexpr std::uint32_t kDefaultPossessionSeconds = 5, kMaxPossessionSeconds = 600;

// How a shot of ours ended (the trace's shot_ended kinds, docs/preview.md).
inline constexpr std::string_view kShotEnds[] = {"goal", "saved", "blocked", "wide", "out", "short", "recovered"};
// What came of a set piece, one per trial, the first that holds (docs/eval.md).
inline constexpr std::string_view kSetPieceResults[] = {"goal", "shotOnTarget", "kept", "lost"};

// Why a trial that did not finish failed, and where: the cause's name (below), the step
// the team was in (none before step 0) and a detail (how the ball was lost).
//   abortTime, abortCond, abortTransition, leadEnded, missingStep: the setplay aborted so
//   ballLost: an opponent took the ball (detail interception, tackle or keeper) and the
//     setplay did not finish after it
//   ballOut: the ball left the field and the setplay did not finish after it
//   timeout: the time limit passed; error: the trial could not run
struct FailureKey {
  std::string cause;
  std::optional<std::uint32_t> step;
  std::string detail;
  auto operator<=>(const FailureKey&) const = default;
};

struct TransitionKey {
  std::uint32_t step = 0;
  std::string kind;                     // nextStep, finish, abort
  std::optional<std::uint32_t> next;    // nextStep's target
  auto operator<=>(const TransitionKey&) const = default;
};

// One trial, classified.
struct TrialResult {
  preview::Outcome outcome = preview::Outcome::error;
  std::uint32_t cycles = 0;
  std::uint32_t our_goals = 0;
  std::optional<FailureKey> failure;       // none when it finished
  std::optional<Vec2> failure_ball;        // the ball when it failed (none: a timeout)
  std::uint64_t trial = 0;                 // its number
  std::vector<std::uint32_t> steps_reached;
  std::vector<TransitionKey> transitions;  // in the order they fired
  bool mirrored = false;                   // the setplay's mirrored copy was chosen and ran
  std::vector<std::string> shots;          // how each of our shots ended (kShotEnds)
  std::string result;                      // kSetPieceResults; empty: not known (rcssserver)
  std::optional<preview::Measures> measures;  // with EvalOptions::measures
};

// The sums over the trials of one setplay with one scenario.
struct PlayResult {
  std::string file, setplay, scenario;     // scenario: its file, or "default"
  std::uint64_t seed = 0;                  // trial i ran with seed + i
  std::string field = "rcss2d";            // the field profile (the heat map's cells)
  std::uint64_t trials = 0, finished = 0, with_goal = 0;
  std::map<FailureKey, std::uint64_t> failures;
  std::map<std::uint32_t, std::uint64_t> reached;           // step -> trials that entered it
  std::map<TransitionKey, std::uint64_t> transitions;       // -> trials that took it
  std::map<std::uint32_t, std::uint64_t> cycles_to_finish;  // cycles -> finished trials
  std::map<FailureKey, std::uint64_t> example_trial;        // the lowest trial number of each
  // Where trials failed: the ball in cells of kHeatCell of the field length, by
  // (column, row) from the (-length/2, -width/2) corner.
  std::map<std::pair<std::int32_t, std::int32_t>, std::uint64_t> failure_cells;
  std::uint64_t mirrored = 0;  // trials that ran the mirrored copy (fcportugal semantics)
  std::map<std::string, std::uint64_t> shots;    // shot end (kShotEnds) -> shots
  std::map<std::string, std::uint64_t> results;  // set-piece result (kSetPieceResults) -> trials
  std::optional<preview::Measures> measures;     // summed over the trials (--measures)
  void add(const TrialResult& trial);
  void add(const PlayResult& other);  // the same play's other trials
};

struct EvalResult {
  std::uint64_t trials = 0;  // asked for, per setplay (a shard runs its part of them)
  std::optional<std::pair<std::uint32_t, std::uint32_t>> shard;  // (K, N) of a partial result
  std::string semantics = "thesis";  // how the trials judged the world (exec's semantics.hpp)
  std::uint32_t possession_seconds = kDefaultPossessionSeconds;  // "kept" means kept this long
  bool measures = false;             // the plays carry the paper's measures
  std::vector<PlayResult> plays;
};

// What to evaluate: a setplay and its scenario (with its variations).
struct EvalCase {
  std::string file, scenario_name;
  const Setplay* setplay = nullptr;
  preview::Scenario scenario;
  Variations variations;
};

struct EvalOptions {
  std::uint64_t trials = 1000;
  std::optional<std::uint64_t> seed;  // base seed; none: each scenario's own seed
  std::uint32_t jobs = 1;
  std::uint32_t shard_index = 0, shard_count = 1;  // trials i with i % count == index
  // Called on the calling thread about every 100 ms with the trials done and to do.
  std::function<void(std::uint64_t done, std::uint64_t total)> progress;
  const std::atomic<bool>* cancel = nullptr;  // set: stop soon; evaluate returns nullopt
  // How the robots judge the world; under fcportugal an invertible setplay's mirrored
  // copy competes with it in every trial (docs/eval.md, "Semantics").
  exec::SemanticsKind semantics = exec::SemanticsKind::thesis;
  // Runs one trial on worker thread `worker` (0..jobs-1); none: the preview's run_trial.
  // `setplay eval --engine rcssserver` gives rcss::run_trial (setplay/eval/rcss.hpp).
  std::function<TrialResult(const EvalCase&, std::uint64_t seed, std::uint64_t trial, std::uint32_t worker)> runner;
  // A set piece's result is `kept` when our team keeps the ball this long after it.
  std::uint32_t possession_seconds = kDefaultPossessionSeconds;
  // Also collect CAMBADA's Tables 5-8 measures over the trials (frames on: slower).
  bool measures = false;
};

// The live preview's quick estimate (the browser's and the terminal editor's): trials 0,
// 1, 2 ... of `c` from `base_seed` until `budget_ms` has passed or `max_trials` ran; at
// least one trial. nullopt when `stop` (checked before each trial) says a newer edit came.
std::optional<PlayResult> trials_within(const EvalCase& c, std::uint64_t base_seed, double budget_ms,
                                        std::uint64_t max_trials, const std::function<bool()>& stop = {});

// How a trial runs besides its case and number.
struct TrialOptions {
  exec::SemanticsKind semantics = exec::SemanticsKind::thesis;
  std::uint32_t possession_seconds = kDefaultPossessionSeconds;
  bool measures = false;
};
// One trial of a case: the scenario of `trial_scenario(..., trial)`, frames off (on with
// measures).
TrialResult run_trial(const EvalCase& c, std::uint64_t base_seed, std::uint64_t trial,
                      exec::SemanticsKind semantics = exec::SemanticsKind::thesis);
// The same with the case's mirrored copy made beforehand (nullptr: none competes).
TrialResult run_trial(const EvalCase& c, const Setplay* mirrored, std::uint64_t base_seed, std::uint64_t trial,
                      const TrialOptions& options);
// The setplay's mirrored copy when `semantics` lets it compete (an invertible setplay
// that can be mirrored); else none.
std::shared_ptr<const Setplay> competing_mirror(const Setplay& setplay, exec::SemanticsKind semantics);
// The cycles of `seconds` on a profile (at least 1): how long a trial watches the ball.
std::uint32_t possession_cycles(const std::string& profile, std::uint32_t seconds);
// The base seed a case uses under `options`.
std::uint64_t base_seed(const EvalCase& c, const EvalOptions& options);

std::optional<EvalResult> evaluate(const std::vector<EvalCase>& cases, const EvalOptions& options);

// Shards of one run (the same trials, seed and plays, every shard 0..N-1 once) summed
// into the single run's result, or a failure saying what does not fit.
Result<EvalResult> merge(const std::vector<EvalResult>& shards);

// The Wilson score interval of `successes` in `n` (z 1.96: 95 %); [0, 1] when n is 0.
struct Interval {
  double low = 0, high = 1;
};
Interval wilson_interval(std::uint64_t successes, std::uint64_t n, double z = 1.959963984540054);
// The same for weighted counts (select's cases count with weights ½ᵏ); [0, 1] when n is 0.
Interval weighted_wilson_interval(double successes, double n, double z = 1.959963984540054);

// Readings of a play's sums.
double success_rate(const PlayResult& play);            // finished / trials
std::optional<double> mean_cycles(const PlayResult& play);
std::optional<std::uint32_t> p90_cycles(const PlayResult& play);
std::optional<FailureKey> most_common_failure(const PlayResult& play);
std::string describe(const FailureKey& failure);       // "abortTime in step 0"
std::uint64_t shots_of(const PlayResult& play, std::string_view end);     // 0 when none
std::uint64_t shots_on_target(const PlayResult& play);                    // goal + saved
std::uint64_t trials_with_result(const PlayResult& play, std::string_view result);
// Whether the trials judged the set piece's result and our shots: the preview's do,
// rcssserver's do not (their results are empty).
bool results_known(const PlayResult& play);

// The result as JSON (keys sorted, so equal results give equal bytes) and back (strict,
// errors with JSON Pointers), a table in the shape of CAMBADA's set-piece tables, CSV.
nlohmann::json to_json(const EvalResult& result);
Result<EvalResult> decode_result(const nlohmann::json& json);
std::string format_table(const EvalResult& result);
std::string format_csv(const EvalResult& result);
// Two results of the same plays under two semantics, side by side (`--semantics both`):
// a table with each play's success and most common failure under each, JSON
// {"<name>": result, ...}, CSV with a leading semantics column.
std::string format_table_side_by_side(const EvalResult& a, const EvalResult& b);
nlohmann::json to_json_side_by_side(const EvalResult& a, const EvalResult& b);
std::string format_csv_side_by_side(const EvalResult& a, const EvalResult& b);

}  // namespace setplay::eval
