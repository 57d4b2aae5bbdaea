// The edit engine on a 20-step setplay (the browser's drag benchmark file): microseconds
// per command, each applied to the same text (parse, change, splice, read back). Also the
// parse alone, the floor under every command. Figures, not tests.
//
//   build/bin/edit_bench
#include <benchmark/benchmark.h>

#include <stdexcept>
#include <string>

#include "setplay/core/edit.hpp"
#include "setplay/core/setplay.hpp"

namespace {

using namespace setplay;

// The same file as tools/bench/web_bench.mjs's twentySteps(): four roles passing along 20
// steps, a fifth on the bench in every step.
std::string twenty_steps() {
  const char* roles[] = {"taker", "wing", "pivot", "striker"};
  std::string out = "; benchmark setplay: 20 steps\n(setplay :name bench20 :id 9 :invertible true\n  :players (list ";
  for (const char* r : {"taker", "wing", "pivot", "striker", "sub"})
    out += std::string("(playerRole :roleName ") + r + ") ";
  out += ")\n  :steps (seq\n";
  for (int i = 0; i < 20; ++i) {
    const std::string from = roles[i % 4], to = roles[(i + 1) % 4];
    out += "    (step :id " + std::to_string(i) + " :waitTime 5 :abortTime 60\n      :participants (list";
    for (int k = 0; k < 4; ++k)
      out += " (at " + std::string(roles[k]) + " (pt :x " + std::to_string(10 + k * 8 + i % 5) + " :y " +
             std::to_string(-20 + k * 12 + i % 3) + "))\n                         ";
    out += " sub)\n      :leadPlayer " + from + "\n      :transitions (list\n        ";
    if (i < 19)
      out += "(nextStep :id " + std::to_string(i + 1) + "\n          :condition (canPassPl :from " + from +
             " :to " + to + ")\n          :directives (list (do :players " + from +
             " :actions (bto :players " + to + "))))";
    else
      out += "(finish :condition (canShoot :players " + from + ")\n          :directives (list (do :players " +
             from + " :actions (shoot))))";
    out += "))\n";
  }
  return out + "))\n";
}

const std::string& text() {
  static const std::string t = twenty_steps();
  return t;
}

void run(benchmark::State& state, const edit::Command& command) {
  const std::string& t = text();
  for (auto _ : state) {
    Result<edit::Edited> r = edit::apply(t, command);
    if (!r) {
      state.SkipWithError(r.error().message.c_str());
      return;
    }
    benchmark::DoNotOptimize(r->patch);
  }
  state.counters["us_per_command"] =
      benchmark::Counter(static_cast<double>(state.iterations()) * 1e-6,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * t.size()));
}

void BM_Parse(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(parse(text()));
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * text().size()));
}
BENCHMARK(BM_Parse);

void BM_MoveParticipant(benchmark::State& s) { run(s, edit::MoveParticipant{{0, 10, 1}, 12.5, -3}); }
void BM_PlaceBenchPlayer(benchmark::State& s) { run(s, edit::MoveParticipant{{0, 10, 4}, 1, 1}); }
void BM_SetWaitTime(benchmark::State& s) { run(s, edit::SetStepNumber{{0, 10}, edit::StepField::wait_time, 9}); }
void BM_AddStep(benchmark::State& s) { run(s, edit::AddStep{0, 19u}); }
void BM_RemoveStep(benchmark::State& s) { run(s, edit::RemoveStep{{0, 10}}); }
void BM_RenumberSteps(benchmark::State& s) {
  // Renumbering an already numbered file changes nothing: start from ids shifted by one.
  static const std::string shifted = [] {
    const Result<edit::Edited> r = edit::apply(text(), edit::SetStepNumber{{0, 0}, edit::StepField::id, 100});
    if (!r) throw std::runtime_error(r.error().message);
    return edit::apply_patch(text(), r->patch);
  }();
  for (auto _ : s) benchmark::DoNotOptimize(edit::apply(shifted, edit::RenumberSteps{0}));
  s.counters["us_per_command"] = benchmark::Counter(static_cast<double>(s.iterations()) * 1e-6,
                                                    benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
void BM_AddTransition(benchmark::State& s) { run(s, edit::AddTransition{{0, 10}, TransitionKind::abort, 0}); }
void BM_SetConditionFromText(benchmark::State& s) {
  edit::SetCondition c;
  c.place = edit::ConditionPlace::transition;
  c.at = {0, 10, 0};
  c.condition = std::string("(and (playm play_on) (time > 20))");
  run(s, c);
}
void BM_RenameRole(benchmark::State& s) { run(s, edit::RenameRole{0, "pivot", "centre"}); }
// An arrow drawn on the field: a run for a player of step 10's transition.
void BM_AddAction(benchmark::State& s) {
  PlayerRef striker;
  striker.role = "striker";
  run(s, edit::AddAction{{0, 10, 0}, striker, std::string("(pos :region (pt :x 30 :y -6))")});
}
void BM_Mirror(benchmark::State& s) { run(s, edit::Mirror{0}); }
BENCHMARK(BM_MoveParticipant);
BENCHMARK(BM_PlaceBenchPlayer);
BENCHMARK(BM_SetWaitTime);
BENCHMARK(BM_AddStep);
BENCHMARK(BM_AddAction);
BENCHMARK(BM_RemoveStep);
BENCHMARK(BM_RenumberSteps);
BENCHMARK(BM_AddTransition);
BENCHMARK(BM_SetConditionFromText);
BENCHMARK(BM_RenameRole);
BENCHMARK(BM_Mirror);

}  // namespace

BENCHMARK_MAIN();
