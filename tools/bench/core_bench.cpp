// libs/core/ throughput: parse+model, validate, print, to_json, and nlohmann parsing the JSON
// form of the same setplays (the yardstick our parser must beat). Figures, not tests.
//
//   build/bin/core_bench --benchmark_repetitions=3
//   SETPLAY_BENCH_DEFAULT_MALLOC=1 build/bin/core_bench   (see main below)
//
// Every case reports bytes/s of its own input and setplays/s, so the text parser and
// the JSON parser can be compared on the same documents.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <cstdlib>
#include <fstream>
#include <optional>
#include <nlohmann/json.hpp>
#include <sstream>
#include <stdexcept>
#include <string>

#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"

#if __has_include("setplay_generator.hpp")
#include "setplay_generator.hpp"
#define SETPLAY_HAVE_GENERATOR 1
#endif

namespace {

constexpr std::size_t kBigInputBytes = 5u << 20;

std::string read_fixture(const std::string& name) {
  std::ifstream in(std::string(SETPLAY_SOURCE_DIR) + "/tests/fixtures/" + name, std::ios::binary);
  if (!in) throw std::runtime_error("missing fixture " + name);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The typical file: one realistic 3-4 KB setplay in the library's own style.
const std::string& typical_text() {
  static const std::string text = read_fixture("library_freekick.setplay");
  return text;
}

// The typical setplay again and again under fresh names, for when no generator exists.
std::string repeated_text(std::size_t bytes) {
  const std::string& one = typical_text();
  const std::string name = ":name rightWingFreeKick";
  const std::size_t at = one.find(name);
  std::string out;
  out.reserve(bytes + one.size());
  for (std::size_t i = 0; out.size() < bytes; ++i) {
    out.append(one, 0, at);
    out += ":name freeKick" + std::to_string(i);
    out.append(one, at + name.size());
    out += '\n';
  }
  return out;
}

// ~5 MB of generated setplays (random, covering every construct) if the generator is
// built, else the repeated typical file.
const std::string& big_text() {
  static const std::string text = [] {
#ifdef SETPLAY_HAVE_GENERATOR
    std::string generated = setplay::testgen::generate_setplay_file(2026, kBigInputBytes);
    const setplay::ParseResult check = setplay::parse(generated);
    if (generated.size() >= kBigInputBytes / 2 && !setplay::has_errors(check.diagnostics) &&
        !check.document.setplays.empty())
      return generated;
#endif
    return repeated_text(kBigInputBytes);
  }();
  return text;
}

const setplay::Document& big_document() {
  static const setplay::Document document = setplay::parse(big_text()).document;
  return document;
}

const std::string& big_json_text() {
  static const std::string text = setplay::to_json(big_document()).dump();
  return text;
}

void report(benchmark::State& state, std::size_t bytes, std::size_t setplays) {
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * setplays));
  state.counters["input_bytes"] = static_cast<double>(bytes);
}

void BM_parse_typical_file(benchmark::State& state) {
  const std::string& text = typical_text();
  for (auto _ : state) {
    setplay::ParseResult result = setplay::parse(text);
    benchmark::DoNotOptimize(result);
  }
  report(state, text.size(), 1);
}
BENCHMARK(BM_parse_typical_file);

// Parse and build the model; freeing the 30 MB model is timed apart, below.
void BM_parse_big_file(benchmark::State& state) {
  const std::string& text = big_text();
  std::size_t setplays = 0;
  for (auto _ : state) {
    std::optional<setplay::ParseResult> result(setplay::parse(text));
    setplays = result->document.setplays.size();
    benchmark::DoNotOptimize(*result);
    state.PauseTiming();
    result.reset();
    state.ResumeTiming();
  }
  state.counters["source"] =
#ifdef SETPLAY_HAVE_GENERATOR
      text.find(":name freeKick0") == std::string::npos ? 1 : 0;  // 1: generated, 0: repeated
#else
      0;
#endif
  report(state, text.size(), setplays);
}
BENCHMARK(BM_parse_big_file)->Unit(benchmark::kMillisecond);

// The same including the destruction of the result, as a one-shot caller pays it.
void BM_parse_and_free_big_file(benchmark::State& state) {
  const std::string& text = big_text();
  std::size_t setplays = 0;
  for (auto _ : state) {
    setplay::ParseResult result = setplay::parse(text);
    setplays = result.document.setplays.size();
    benchmark::DoNotOptimize(result);
  }
  report(state, text.size(), setplays);
}
BENCHMARK(BM_parse_and_free_big_file)->Unit(benchmark::kMillisecond);

void BM_validate_big_file(benchmark::State& state) {
  const setplay::Document& document = big_document();
  for (auto _ : state) {
    setplay::Diagnostics diagnostics = setplay::validate(document);
    benchmark::DoNotOptimize(diagnostics);
  }
  report(state, big_text().size(), document.setplays.size());
}
BENCHMARK(BM_validate_big_file)->Unit(benchmark::kMillisecond);

void BM_print_big_file(benchmark::State& state) {
  const setplay::Document& document = big_document();
  std::size_t bytes = 0;
  for (auto _ : state) {
    std::string text = setplay::print(document);
    bytes = text.size();
    benchmark::DoNotOptimize(text);
  }
  report(state, bytes, document.setplays.size());
}
BENCHMARK(BM_print_big_file)->Unit(benchmark::kMillisecond);

void BM_to_json_big_file(benchmark::State& state) {
  const setplay::Document& document = big_document();
  for (auto _ : state) {
    std::string text = setplay::to_json(document).dump();
    benchmark::DoNotOptimize(text);
  }
  report(state, big_json_text().size(), document.setplays.size());
}
BENCHMARK(BM_to_json_big_file)->Unit(benchmark::kMillisecond);

// The yardstick: nlohmann::json::parse of the JSON form of the same setplays (a DOM
// only, not even our model). Compare setplays/s with BM_parse_big_file.
void BM_nlohmann_parse_same_setplays_as_json(benchmark::State& state) {
  const std::string& text = big_json_text();
  for (auto _ : state) {
    nlohmann::json json = nlohmann::json::parse(text);
    benchmark::DoNotOptimize(json);
  }
  report(state, text.size(), big_document().setplays.size());
}
BENCHMARK(BM_nlohmann_parse_same_setplays_as_json)->Unit(benchmark::kMillisecond);

}  // namespace

// glibc gives a freed multi-megabyte model back to the kernel after every iteration and
// the next iteration faults every page in again; on the project's VM one fault costs
// ~9 us, so with default settings the 5 MB figures mostly measure the kernel. By default
// we keep freed memory in the process (what a long-running server sees after its first
// parse); SETPLAY_BENCH_DEFAULT_MALLOC=1 measures the cold-memory case instead.
int main(int argc, char** argv) {
  if (std::getenv("SETPLAY_BENCH_DEFAULT_MALLOC") == nullptr) {
    mallopt(M_MMAP_THRESHOLD, 32 << 20);
    mallopt(M_TRIM_THRESHOLD, 1 << 30);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
