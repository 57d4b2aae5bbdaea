// The terminal editor's budgets (issue 8): a key press to an updated screen within 16 ms
// for a 20-step setplay, start-up to the first screen within 100 ms. In-process, on the
// same Editor the terminal runs, with the files in memory; tools/bench/tui_terminal.sh measures
// the whole program in tmux (start-up, and the CPU share of the preview at x1). The
// formation editor's mouse drag: one motion (the strategy edit from the drag's base text,
// the decode, render, diff) against an arrow key moving the same home.
#include <benchmark/benchmark.h>

#include <fstream>
#include <sstream>

#include "setplay/core/edit.hpp"
#include "setplay/tui/editor.hpp"
#include "setplay/tui/formation_editor.hpp"
#include "memory_host.hpp"  // programs/tui/tests: the tests' in-memory Host

namespace {

using namespace setplay;

std::string source_file(const std::string& name) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + name, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The thesis corner grown to 20 steps by the edit engine (copies of its last step).
std::string twenty_steps() {
  std::string text = source_file("thesis_corner.setplay");
  while (parse(text).document.setplays.front().steps.size() < 20) {
    const Result<edit::Edited> result = edit::apply(text, edit::AddStep{0, 2});
    if (!result) throw std::runtime_error(result.error().message);
    text = edit::apply_patch(text, result->patch);
  }
  return text;
}

void BM_KeyPressToScreen(benchmark::State& state) {
  tui::MemoryHost host;
  host.files["lib/twenty.setplay"] = twenty_steps();
  tui::Editor editor(host, {});
  if (const auto opened = editor.open("lib/twenty.setplay"); !opened) state.SkipWithError(opened.error().message.c_str());
  editor.handle(tui::Key::of(U']'));  // step 1: a middle step
  tui::Grid previous(120, 40), next(120, 40);
  editor.render(previous);
  // The key must really edit: Right moves the participant, Left brings the text back.
  const std::string before = editor.text();
  editor.handle(tui::Key::of(tui::KeyKind::right));
  const bool moved = editor.text() != before;
  editor.handle(tui::Key::of(tui::KeyKind::left));
  if (!moved || editor.text() != before) state.SkipWithError("the arrow key did not move the participant");
  bool right = true;
  std::size_t changed = 0;
  for (auto _ : state) {
    // An arrow key: the engine's patch, re-parse, re-check, layout, render, diff.
    editor.handle(tui::Key::of(right ? tui::KeyKind::right : tui::KeyKind::left));
    right = !right;
    editor.render(next);
    changed += tui::diff(previous, next).size();
    std::swap(previous, next);
  }
  state.counters["steps"] = 20;
  state.counters["changed_runs"] = benchmark::Counter(static_cast<double>(changed), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_KeyPressToScreen)->Unit(benchmark::kMillisecond);

void BM_RenderOnly(benchmark::State& state) {
  tui::MemoryHost host;
  host.files["lib/twenty.setplay"] = twenty_steps();
  tui::Editor editor(host, {});
  if (!editor.open("lib/twenty.setplay")) state.SkipWithError("cannot open " "lib/twenty.setplay");
  tui::Grid grid(120, 40);
  for (auto _ : state) {
    editor.render(grid);
    benchmark::DoNotOptimize(grid.at(0, 0));
  }
}
BENCHMARK(BM_RenderOnly)->Unit(benchmark::kMillisecond);

void BM_StartupToFirstScreen(benchmark::State& state) {
  tui::MemoryHost host;
  host.files["lib/twenty.setplay"] = twenty_steps();
  for (auto _ : state) {
    tui::Editor editor(host, {});
    if (!editor.open("lib/twenty.setplay")) state.SkipWithError("cannot open " "lib/twenty.setplay");
    tui::Grid grid(120, 40);
    editor.render(grid);
    benchmark::DoNotOptimize(grid.at(0, 0));
  }
}
BENCHMARK(BM_StartupToFirstScreen)->Unit(benchmark::kMillisecond);

// The defender's home of cambada_2008 moved to and fro, by `arrow` keys or by drag motions.
void formation_moves(benchmark::State& state, bool drag) {
  tui::MemoryHost host;
  host.files["lib/cambada.strategy.json"] = source_file("cambada_2008.strategy.json");
  tui::Editor editor(host, {});
  if (const auto opened = editor.open("lib/cambada.strategy.json"); !opened) state.SkipWithError(opened.error().message.c_str());
  tui::Grid previous(120, 40), next(120, 40);
  editor.render(previous);
  const tui::FormationEditor* f = editor.formation_editor();
  const tui::FieldPlacement placement = f->field_placement(120, 40);
  const auto home = placement.to_cell({-6, 0}), away = placement.to_cell({-4, 2});
  if (!home || !away) state.SkipWithError("the defender's home is off the field");
  editor.handle(tui::Key::of(tui::KeyKind::tab));
  if (drag) editor.handle(tui::Key::mouse_at(tui::MouseKind::press, home->first, home->second));
  bool there = true;
  const auto move = [&] {
    if (drag) {
      const auto& cell = there ? *away : *home;
      editor.handle(tui::Key::mouse_at(tui::MouseKind::drag, cell.first, cell.second));
    } else {
      editor.handle(tui::Key::of(there ? tui::KeyKind::right : tui::KeyKind::left));
    }
    there = !there;
  };
  // The move must really edit the file's text.
  const std::string before = f->text();
  move();
  if (f->text() == before) state.SkipWithError("the home did not move");
  move();
  std::size_t changed = 0;
  for (auto _ : state) {
    move();
    editor.render(next);
    changed += tui::diff(previous, next).size();
    std::swap(previous, next);
  }
  state.counters["changed_runs"] = benchmark::Counter(static_cast<double>(changed), benchmark::Counter::kAvgIterations);
}

void BM_FormationKeyToScreen(benchmark::State& state) { formation_moves(state, false); }
BENCHMARK(BM_FormationKeyToScreen)->Unit(benchmark::kMillisecond);
void BM_FormationDragMotionToScreen(benchmark::State& state) { formation_moves(state, true); }
BENCHMARK(BM_FormationDragMotionToScreen)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
