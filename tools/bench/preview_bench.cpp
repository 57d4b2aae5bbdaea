// libs/preview/ speed: whole previews against real time, and raw world steps with 22
// players and a ball. Figures, not tests.
//
//   build/bin/preview_bench
//
// Targets (docs/preview.md): a preview at >= 2,000x real time (20 s of play in <= 10 ms),
// >= 50,000 world steps/s. `x_realtime` is simulated seconds per wall-clock second.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>
#include <string>

#include "setplay/preview/preview.hpp"
#include "../../libs/preview/src/world.hpp"
#include "setplay/core/setplay.hpp"

namespace {
using namespace setplay;

// The library's thesis corner (seed 001, Fig. 4.7), as a user runs it.
std::string read_library_file(const std::string& name) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// A step that keeps everyone busy for the whole time limit: passes that wait on a
// condition which never holds, 11 against 11 with every opponent behaviour.
const char* kTwentySeconds = R"((setplay :name keepBusy :id 1
 :players (list (playerRole :roleName a) (playerRole :roleName b) (playerRole :roleName c))
 :steps (seq
  (step :id 0 :waitTime 5
   :participants (list (at a (pt :x -10 :y 0)) (at b (pt :x 0 :y 10)) (at c (pt :x 10 :y -10)))
   :condition (playm fk_our) :leadPlayer a
   :transitions (list (nextStep :id 1 :condition (canPassPl :from a :to b)
     :directives (list (do :players a :actions (bto :players b)) (do :players b :actions (intercept))))))
  (step :id 1 :condition (false) :leadPlayer b
   :transitions (list (finish)))))
)";

preview::Scenario eleven_a_side() {
  preview::Scenario s;
  s.play_mode = "fk_our";
  s.ball = {-10, 0};
  s.time_limit = 200;  // 20 s of rcss2d play
  s.noise = {2.0, 0.05};
  for (std::uint32_t n = 1; n <= 11; ++n) {
    const double x = -45.0 + 8.5 * n, y = (n % 2 ? -1.0 : 1.0) * 3.0 * n - 16;
    s.our_players.push_back({n, x, y * 0.9});
    const preview::OpponentBehaviour behaviours[] = {
        preview::OpponentBehaviour::static_, preview::OpponentBehaviour::mark_nearest,
        preview::OpponentBehaviour::press_ball};
    s.opponents.push_back({n, -x * 0.8 + 5, -y * 0.8,
                           n == 1 ? preview::OpponentBehaviour::keeper : behaviours[n % 3]});
  }
  s.opponents[0].x = 50;
  s.opponents[0].y = 0;
  return s;
}

}  // namespace

namespace {

Setplay parse_setplay(const char* text) {
  auto result = parse(text);
  return result.document.setplays.at(0);
}

void run_and_count(benchmark::State& state, const Setplay& setplay, const preview::Scenario& scenario, bool frames) {
  preview::PreviewOptions options;
  options.frames = frames;
  std::size_t bytes = 0;
  std::uint32_t cycles = 0;
  for (auto _ : state) {
    const auto summary = preview::run_preview(setplay, scenario, options, [&](const std::string& line) {
      bytes += line.size() + 1;
      return true;
    });
    cycles = summary.cycles;
    benchmark::DoNotOptimize(summary);
  }
  const double simulated = cycles * default_profile().cycle_seconds;
  state.counters["cycles"] = cycles;
  state.counters["x_realtime"] = benchmark::Counter(simulated * static_cast<double>(state.iterations()),
                                                     benchmark::Counter::kIsRate);
  state.counters["cycles_per_s"] = benchmark::Counter(static_cast<double>(cycles) * static_cast<double>(state.iterations()),
                                                       benchmark::Counter::kIsRate);
  state.counters["trace_bytes"] = static_cast<double>(bytes) / static_cast<double>(state.iterations());
}

void BM_Preview_ThesisCorner(benchmark::State& state) {
  const Setplay corner = parse_setplay(read_library_file("thesis_corner.setplay").c_str());
  auto scenario = preview::default_scenario(corner, default_profile());
  // The setplay alone, as the figures of docs/preview.md were taken: without the default
  // strategy's play after the setplay to the time limit.
  scenario.strategy.reset();
  run_and_count(state, corner, scenario, state.range(0) != 0);
}
// frames:1 is the figure before issue 10 was measured with; frames:0 is the issue's
// target (>= 20,000x with one executor per robot). Both in one run, for the note.
BENCHMARK(BM_Preview_ThesisCorner)->Arg(1)->Arg(0)->ArgName("frames")->Unit(benchmark::kMillisecond);

void BM_Preview_TwentySeconds_22Players(benchmark::State& state) {
  const Setplay busy = parse_setplay(kTwentySeconds);
  run_and_count(state, busy, eleven_a_side(), state.range(0) != 0);
}
BENCHMARK(BM_Preview_TwentySeconds_22Players)->Arg(1)->Arg(0)->ArgName("frames")->Unit(benchmark::kMillisecond);

// The same 20 s, 11 v 11, with the rest of both teams under the rcss2d default strategy
// (the 4-4-2 of docs/formations.md): 8 of ours and 10 of theirs follow the formation,
// with the coach, roles every cycle and per-robot beliefs. Beside the setplay-only run
// above, for the note (target >= 2,000x real time).
void BM_Preview_TwentySeconds_22Players_Formations(benchmark::State& state) {
  const Setplay busy = parse_setplay(kTwentySeconds);
  preview::Scenario scenario = eleven_a_side();
  scenario.goalkeeper = 1;
  scenario.strategy = preview::default_strategy("rcss2d");
  run_and_count(state, busy, scenario, state.range(0) != 0);
}
BENCHMARK(BM_Preview_TwentySeconds_22Players_Formations)->Arg(1)->Arg(0)->ArgName("frames")->Unit(benchmark::kMillisecond);

// Raw physics: 22 players driven every cycle and a rolling ball, rcss2d's world
// (one cycle = `substeps` Box2D steps).
void BM_WorldCycle_22Players(benchmark::State& state) {
  const auto config = preview::world_config_for(default_profile());
  preview::World world(config);
  for (int i = 0; i < 22; ++i) world.add_player({-40.0 + 4.0 * i, (i % 5) * 6.0 - 12.0});
  world.set_ball({0, 0}, {20, 5});
  std::uint64_t tick = 0;
  for (auto _ : state) {
    for (int i = 0; i < 22; ++i) {
      const double phase = static_cast<double>((tick + static_cast<std::uint64_t>(i) * 7) % 40) / 40.0;
      world.set_player_velocity(i, {phase < 0.5 ? 5.0 : -5.0, (i % 2 ? 3.0 : -3.0)});
    }
    if (tick % 50 == 0) world.set_ball(world.ball_position(), {(tick % 100 ? -20.0 : 20.0), 4});
    world.step();
    ++tick;
  }
  state.counters["world_cycles_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["box2d_steps_per_s"] = benchmark::Counter(static_cast<double>(state.iterations()) * config.substeps,
                                                            benchmark::Counter::kIsRate);
  state.counters["substeps"] = config.substeps;
}
BENCHMARK(BM_WorldCycle_22Players);

}  // namespace

BENCHMARK_MAIN();
