// setplay eval's speed (docs/eval.md, "Speed"): trials per second of the thesis corner
// with its scenario's variations on 1 and 2 threads (frames off, as eval runs them), and
// 10,000 trials of the whole library folder; and the thesis corner in the default scenario
// (a play without a scenario file, as `setplay eval FILE` runs it); and both semantics.
#include <benchmark/benchmark.h>

#include <time.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "setplay/eval/eval.hpp"
#include "setplay/core/setplay.hpp"

namespace {

using namespace setplay;

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// The library's setplays with their sibling scenarios, parsed once.
struct Library {
  std::vector<Document> documents;
  std::vector<eval::EvalCase> cases;
  explicit Library(const std::string& only) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(std::string(SETPLAY_SOURCE_DIR) + "/setplays"))
      if (entry.path().extension() == ".setplay" && (only.empty() || entry.path().stem() == only))
        files.push_back(entry.path());
    std::sort(files.begin(), files.end());
    documents.reserve(files.size());
    for (const auto& file : files) {
      documents.push_back(parse(read(file)).document);
      std::filesystem::path scenario_path = file;
      scenario_path.replace_extension(".scenario.json");
      Result<eval::ScenarioFile> parsed = eval::parse_scenario_file(read(scenario_path));
      if (!parsed) throw std::runtime_error(parsed.error().message);
      const eval::ScenarioFile& scenario = *parsed;
      eval::EvalCase c;
      c.file = file.filename().string();
      c.scenario_name = scenario_path.filename().string();
      c.setplay = &documents.back().setplays.front();
      c.scenario = scenario.scenario;
      c.variations = scenario.variations;
      cases.push_back(std::move(c));
    }
  }
};

// The CPU time of every thread of this process, in seconds.
double process_cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_nsec) * 1e-9;
}

// Runs `cases` under `options` for the benchmark and reports trials per second, wall clock
// and of CPU time summed over the threads: the figure per core, which other programs on a
// shared machine disturb far less than the wall-clock rate.
void evaluate_and_count(benchmark::State& state, const std::vector<eval::EvalCase>& cases,
                        const eval::EvalOptions& options) {
  const double cpu_before = process_cpu_seconds();
  for (auto _ : state) benchmark::DoNotOptimize(eval::evaluate(cases, options));
  const double cpu = process_cpu_seconds() - cpu_before;
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(options.trials), benchmark::Counter::kIsIterationInvariantRate);
  if (cpu > 0)
    state.counters["trials_per_cpu_s"] =
        static_cast<double>(options.trials) * static_cast<double>(state.iterations()) / cpu;
}

void BM_Eval_ThesisCorner(benchmark::State& state) {
  static const Library corner("thesis_corner");
  eval::EvalOptions options;
  options.trials = 2000;
  options.jobs = static_cast<std::uint32_t>(state.range(0));
  evaluate_and_count(state, corner.cases, options);
}
BENCHMARK(BM_Eval_ThesisCorner)->ArgName("jobs")->Arg(1)->Arg(2)->UseRealTime()->Unit(benchmark::kMillisecond);

// No scenario file: default_scenario on the play's field (docs/preview.md, "The default
// scenario"), no variations, so every trial differs only by its kick-noise seed.
void BM_Eval_ThesisCornerDefaultScenario(benchmark::State& state) {
  static const Library corner("thesis_corner");
  static const std::vector<eval::EvalCase> cases = [] {
    eval::EvalCase c = corner.cases.front();
    c.scenario_name = "default";
    c.scenario = preview::default_scenario(*c.setplay, *find_profile(corner.cases.front().scenario.profile));
    c.variations = {};
    return std::vector<eval::EvalCase>{c};
  }();
  eval::EvalOptions options;
  options.trials = 2000;
  options.jobs = 1;
  for (auto _ : state) benchmark::DoNotOptimize(eval::evaluate(cases, options));
  state.counters["trials_per_s"] =
      benchmark::Counter(static_cast<double>(options.trials), benchmark::Counter::kIsIterationInvariantRate);
}
BENCHMARK(BM_Eval_ThesisCornerDefaultScenario)->UseRealTime()->Unit(benchmark::kMillisecond);

// The two semantics on the same plays in the same run (issue 22: the agent's within 20 %
// of the thesis' trials per second): the thesis corner and the 5dpo free kick (invertible:
// under fcportugal each trial also judges its mirrored copy), one thread, CPU-time rate.
void BM_Eval_Semantics(benchmark::State& state) {
  static const Library corner("thesis_corner");
  static const Library fivedpo("fivedpo_free_kick");
  const eval::EvalCase& c = state.range(0) == 0 ? corner.cases.front() : fivedpo.cases.front();
  eval::EvalOptions options;
  options.trials = 1000;
  options.jobs = 1;
  options.semantics = state.range(1) == 0 ? exec::SemanticsKind::thesis : exec::SemanticsKind::fcportugal;
  state.SetLabel(std::string(state.range(0) == 0 ? "thesis_corner " : "fivedpo_free_kick ") +
                 std::string(exec::semantics_of(options.semantics).name));
  const double cpu_before = process_cpu_seconds();
  evaluate_and_count(state, {c}, options);
  const double cpu = process_cpu_seconds() - cpu_before;
  // The semantics change how long a trial lasts (a play the agent never finishes runs to
  // its abortTime): the simulated cycles per CPU second compare the cost of a cycle.
  const auto mirror = eval::competing_mirror(*c.setplay, options.semantics);
  std::uint64_t cycles = 0;
  for (std::uint64_t trial = 0; trial < options.trials; ++trial)
    cycles += eval::run_trial(c, mirror.get(), eval::base_seed(c, options), trial, eval::TrialOptions{options.semantics}).cycles;
  state.counters["cycles_per_trial"] = static_cast<double>(cycles) / static_cast<double>(options.trials);
  if (cpu > 0)
    state.counters["cycles_per_cpu_s"] =
        static_cast<double>(cycles) * static_cast<double>(state.iterations()) / cpu;
}
BENCHMARK(BM_Eval_Semantics)
    ->ArgNames({"play", "semantics"})
    ->ArgsProduct({{0, 1}, {0, 1}})
    ->UseRealTime()
    ->Unit(benchmark::kMillisecond);

void BM_Eval_Library10k(benchmark::State& state) {
  static const Library library("");
  eval::EvalOptions options;
  options.trials = 10000 / library.cases.size();  // 10,000 trials in all, shared by the plays
  options.jobs = 2;
  for (auto _ : state) benchmark::DoNotOptimize(eval::evaluate(library.cases, options));
  state.counters["trials"] = static_cast<double>(options.trials * library.cases.size());
}
BENCHMARK(BM_Eval_Library10k)->UseRealTime()->Unit(benchmark::kMillisecond)->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
