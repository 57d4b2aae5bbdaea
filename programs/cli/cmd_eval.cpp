// `setplay eval FILE|DIR [--scenario S] [--trials N] [--jobs J] [--seed B] [--shard K/N]
//  [--format table|json|csv] [-o OUT]` and `setplay eval merge A.json B.json ...`:
// how often setplays work in the preview, and why they fail (docs/eval.md).
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <nlohmann/json.hpp>
#include <thread>
#include <unistd.h>

#include "command.hpp"
#include "io.hpp"
#include "setplay/eval/cases.hpp"
#include "setplay/eval/eval.hpp"
#include "setplay/core/json.hpp"
#include "eval_inputs.hpp"
#include "eval_rcss.hpp"
#include "source_file.hpp"

namespace setplay::cli {
namespace {

namespace fs = std::filesystem;

struct EvalArguments {
  std::string path;
  std::string scenario_file;
  std::uint64_t trials = 1000;
  std::uint32_t jobs = 0;  // 0: one per core
  std::optional<std::uint64_t> seed;
  std::string shard;
  std::string format = "table";
  std::string output;
  std::vector<std::string> merge_inputs;
  std::string semantics = "thesis";  // thesis, fcportugal or both
  std::string update_cases;  // a cbr.conf to record the outcomes in
  std::string adversary;
  RcssArguments rcss;  // --engine rcssserver (eval_rcss.hpp)
  std::uint32_t possession_seconds = eval::kDefaultPossessionSeconds;
  bool measures = false;
};

std::atomic<bool> interrupted{false};
extern "C" void on_interrupt(int) { interrupted.store(true); }

std::string format_result(const eval::EvalResult& result, const std::string& format) {
  if (format == "json") return eval::to_json(result).dump(2) + "\n";
  if (format == "csv") return eval::format_csv(result);
  return eval::format_table(result);
}

// "K/N" with 0 <= K < N.
bool parse_shard(const std::string& text, std::uint32_t& index, std::uint32_t& count) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    std::size_t used = 0;
    const unsigned long k = std::stoul(text.substr(0, slash), &used);
    if (used != slash) return false;
    const std::string rest = text.substr(slash + 1);
    const unsigned long n = std::stoul(rest, &used);
    if (used != rest.size() || n == 0 || k >= n || n > 1'000'000) return false;
    index = static_cast<std::uint32_t>(k);
    count = static_cast<std::uint32_t>(n);
    return true;
  } catch (const std::exception&) {
    return false;
  }
}

// The progress line on a terminal: done/total, trials per second, time left.
class ProgressBar {
 public:
  ProgressBar() : start_(std::chrono::steady_clock::now()) {}
  void operator()(std::uint64_t done, std::uint64_t total) {
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
    const double rate = seconds > 0 ? static_cast<double>(done) / seconds : 0;
    const double left = rate > 0 ? static_cast<double>(total - std::min(done, total)) / rate : 0;
    constexpr int width = 30;
    const int filled = total ? static_cast<int>(static_cast<double>(done) / static_cast<double>(total) * width) : width;
    std::string bar(static_cast<std::size_t>(filled), '#');
    bar.resize(width, '.');
    std::fprintf(stderr, "\r[%s] %llu/%llu trials  %.0f/s  %.0f s left ", bar.c_str(),
                 static_cast<unsigned long long>(done), static_cast<unsigned long long>(total), rate, left);
    std::fflush(stderr);
  }
  ~ProgressBar() { std::fputs("\n", stderr); }

 private:
  std::chrono::steady_clock::time_point start_;
};

// Each setplay's trials as one case under its scenario's features (docs/eval.md). A base
// that does not read is left alone: nothing is written then.
bool update_case_base(const EvalArguments& args, const std::vector<eval::EvalCase>& cases,
                      const eval::EvalResult& result) {
  eval::CaseBase base;
  std::error_code ec;
  if (fs::exists(args.update_cases, ec)) {
    const Result<std::string> text = read_input(args.update_cases);
    if (!text) {
      std::cerr << "setplay eval: " << text.error().message << '\n';
      return false;
    }
    auto parsed = eval::parse_case_base(*text);
    if (!parsed) {
      std::cerr << display_name(args.update_cases) << ':' << parsed.error().where << ": error: "
                << parsed.error().message << '\n';
      return false;
    }
    base = std::move(*parsed);
  }
  for (std::size_t k = 0; k < cases.size(); ++k) {
    const eval::EvalCase& c = cases[k];
    const FieldProfile* profile = find_profile(c.scenario.profile);
    if (!profile) continue;
    const eval::PlayResult& play = result.plays[k];
    eval::record_trials(base, c.setplay->name,
                        eval::features_at(*profile, c.scenario.ball, c.scenario.play_mode, args.adversary), play.trials,
                        play.trials - play.finished);
  }
  const Result<void> written = write_file_atomically(args.update_cases, eval::print_case_base(base));
  if (!written) {
    std::cerr << "setplay eval: " << written.error().message << '\n';
    return false;
  }
  return true;
}

int run_merge(const EvalArguments& args) {
  std::vector<eval::EvalResult> shards;
  for (const std::string& path : args.merge_inputs) {
    const Result<std::string> text = read_input(path);
    if (!text) {
      std::cerr << "setplay eval merge: " << text.error().message << '\n';
      return exit_findings;
    }
    const Result<nlohmann::json> j = parse_json_text(*text);
    if (!j) {
      std::cerr << display_name(path) << ": error: " << describe(j.error()) << '\n';
      return exit_findings;
    }
    Result<eval::EvalResult> result = eval::decode_result(*j);
    if (!result) {
      std::cerr << display_name(path) << ": error: " << describe(result.error()) << '\n';
      return exit_findings;
    }
    shards.push_back(std::move(*result));
  }
  const Result<eval::EvalResult> merged = eval::merge(shards);
  if (!merged) {
    std::cerr << "setplay eval merge: " << merged.error().message << '\n';
    return exit_findings;
  }
  return write_output(args.output, format_result(*merged, args.format), "eval merge") ? exit_ok : exit_findings;
}

int run_eval(const EvalArguments& args) {
  if (args.path.empty()) {
    std::cerr << "setplay eval: a FILE or DIR is required (or `setplay eval merge A.json ...`)\n";
    return exit_usage;
  }
  eval::EvalOptions options;
  options.trials = args.trials;
  options.seed = args.seed;
  options.jobs = args.jobs ? args.jobs : std::max(1u, std::thread::hardware_concurrency());
  options.possession_seconds = args.possession_seconds;
  options.measures = args.measures;
  if (!args.shard.empty() && !parse_shard(args.shard, options.shard_index, options.shard_count)) {
    std::cerr << "setplay eval: --shard " << args.shard << ": expected K/N with 0 <= K < N\n";
    return exit_usage;
  }

  EvalInputs inputs;
  if (!load_eval_inputs(args.path, args.scenario_file, inputs)) return exit_findings;
  const std::vector<eval::EvalCase>& cases = inputs.cases;

  interrupted.store(false);
  options.cancel = &interrupted;
  std::shared_ptr<eval::rcss::Options> real;
  if (real_engine(args.rcss)) {
    if (!args.rcss.cbr.empty() && args.jobs > 1) {
      std::cerr << "setplay eval: --cbr is read and written by one trial at a time: not with --jobs " << args.jobs
                << '\n';
      return exit_usage;
    }
    real = rcss_options(args.rcss, &interrupted);
    if (!real) return exit_findings;
    use_real_trials(real, options);
    if (!args.jobs) options.jobs = 1;
  }
  auto previous_int = std::signal(SIGINT, on_interrupt);
  auto previous_term = std::signal(SIGTERM, on_interrupt);
  // `both`: the thesis' run, then the library's, printed side by side.
  const bool both = args.semantics == "both";
  std::vector<exec::SemanticsKind> runs;
  if (both) runs = {exec::SemanticsKind::thesis, exec::SemanticsKind::fcportugal};
  else runs = {*exec::semantics_named(args.semantics)};
  std::vector<eval::EvalResult> results;
  for (const exec::SemanticsKind semantics : runs) {
    options.semantics = semantics;
    std::optional<eval::EvalResult> result;
    if (isatty(STDERR_FILENO)) {
      ProgressBar bar;
      options.progress = [&bar](std::uint64_t done, std::uint64_t total) { bar(done, total); };
      result = eval::evaluate(cases, options);
    } else {
      result = eval::evaluate(cases, options);
    }
    if (!result) break;
    results.push_back(std::move(*result));
  }
  std::signal(SIGINT, previous_int);
  std::signal(SIGTERM, previous_term);
  if (real) clean_up(*real);
  if (results.size() != runs.size()) {
    std::cerr << "setplay eval: interrupted; nothing written\n";
    return exit_findings;
  }
  // The case base learns what the agent would do when that is what was asked for.
  if (!args.update_cases.empty() && !update_case_base(args, cases, results.back())) return exit_findings;
  std::string text;
  if (!both) text = format_result(results.front(), args.format);
  else if (args.format == "json") text = eval::to_json_side_by_side(results[0], results[1]).dump(2) + "\n";
  else if (args.format == "csv") text = eval::format_csv_side_by_side(results[0], results[1]);
  else text = eval::format_table_side_by_side(results[0], results[1]);
  if (!write_output(args.output, text, "eval")) return exit_findings;
  return flush_stdout() ? exit_ok : exit_findings;
}

const CommandRegistration registration{{
    "eval", "how often setplays work in the preview, and why they fail (Monte Carlo)", 45,
    [](CLI::App& app) {
      auto args = std::make_shared<EvalArguments>();
      app.add_option("path", args->path, "setplay file ('-' reads stdin) or folder of them");
      app.add_option("--scenario", args->scenario_file,
                     "scenario JSON with its variations (docs/eval.md); default: each file's NAME.scenario.json, "
                     "else the default scenario");
      app.add_option("--trials", args->trials, "trials per setplay")
          ->check(CLI::Range(std::uint64_t{1}, eval::kMaxTrials))
          ->capture_default_str();
      app.add_option("--jobs", args->jobs, "threads (default: one per core); results do not depend on it")
          ->check(CLI::Range(1u, 256u));
      app.add_option("--seed", args->seed, "base seed: trial i uses seed + i (default: the scenario's seed)");
      app.add_option("--shard", args->shard, "K/N: run only the trials i with i % N == K, for `eval merge`");
      app.add_option("--format", args->format, "table (CAMBADA's form), json or csv")
          ->check(CLI::IsMember({"table", "json", "csv"}))
          ->capture_default_str();
      app.add_option("-o,--output", args->output, "write the result here (atomically) instead of stdout");
      std::vector<std::string> semantics = exec::semantics_names();
      semantics.emplace_back("both");
      app.add_option("--semantics", args->semantics,
                     "how the robots judge the world: thesis, fcportugal (as the FC Portugal agent runs it, mirrored "
                     "copies competing; docs/eval.md), or both side by side")
          ->check(CLI::IsMember(semantics))
          ->capture_default_str();
      app.add_option("--update-cases", args->update_cases,
                     "add each setplay's trials to this cbr.conf case base (made if missing), under its scenario's "
                     "situation");
      app.add_option("--adversary", args->adversary, "the opponent's name for --update-cases (default: any)");
      app.add_option("--possession", args->possession_seconds,
                     "seconds our team must keep the ball after the set piece for its result to be `kept`")
          ->check(CLI::Range(0u, eval::kMaxPossessionSeconds))
          ->capture_default_str();
      app.add_flag("--measures", args->measures,
                   "also sum CAMBADA's Tables 5-8 measures over the trials (roles, behaviours, the ball; slower: "
                   "frames on)");
      add_engine_options(app, args->rcss);
      CLI::App* merge = app.add_subcommand("merge", "sum the JSON results of --shard runs into the single run's result");
      merge->add_option("results", args->merge_inputs, "the shards' JSON results (every K of K/N once)")->required();
      merge->add_option("--format", args->format, "table, json or csv")
          ->check(CLI::IsMember({"table", "json", "csv"}))
          ->capture_default_str();
      merge->add_option("-o,--output", args->output, "write the result here (atomically) instead of stdout");
      app.footer("Exit status: 0 evaluated, 1 bad input or interrupted, 2 usage. The trials of a setplay are the "
                 "same for any --jobs and --shard: trial i draws from seed + i.");
      return [args, merge] { return merge->parsed() ? run_merge(*args) : run_eval(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
