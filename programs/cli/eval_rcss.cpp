#include "eval_rcss.hpp"

#include <cstdlib>
#include <iostream>

#include "install_layout.hpp"

namespace setplay::cli {
namespace fs = std::filesystem;

void add_engine_options(CLI::App& app, RcssArguments& args) {
  app.add_option("--engine", args.engine,
                 "preview: the Box2D preview; rcssserver: real trials in rcssserver with helios-base players "
                 "(docs/rcss.md; tools/scripts/setup-rcss.sh builds them)")
      ->check(CLI::IsMember({"preview", "rcssserver"}))
      ->capture_default_str();
  app.add_option("--keep", args.keep, "rcssserver: keep each trial's .rcg, .rcl and our players' logs here");
  app.add_option("--port", args.port, "rcssserver: first UDP port (3 a job; default: free ones from 20000)");
  app.add_option("--max-cycles", args.max_cycles, "rcssserver: a trial's cycles at most (and the scenario's timeLimit)")
      ->check(CLI::Range(10u, 6000u))
      ->capture_default_str();
  app.add_option("--cbr", args.cbr,
                 "rcssserver: our players choose by this case base and record each try in it, as in a game "
                 "(docs/rcss.md; one job at a time writes it)");
}

std::shared_ptr<eval::rcss::Options> rcss_options(const RcssArguments& args, const std::atomic<bool>* cancel) {
  Result<eval::rcss::Stack> stack = eval::rcss::find_stack(helper_program("setplay-helios-player"));
  if (!stack) {
    std::cerr << "setplay: " << stack.error().message << '\n';
    return nullptr;
  }
  auto options = std::make_shared<eval::rcss::Options>();
  options->stack = std::move(*stack);
  auto folder = eval::rcss::make_work_folder();
  if (!folder) {
    std::cerr << "setplay: " << folder.error().message << '\n';
    return nullptr;
  }
  options->work_dir = std::move(*folder);
  if (!args.keep.empty()) options->keep_rcg = fs::absolute(args.keep);
  options->first_port = args.port;
  options->max_cycles = args.max_cycles;
  options->cancel = cancel;
  if (!args.cbr.empty()) options->cbr_file = fs::absolute(args.cbr);
  return options;
}

void use_real_trials(const std::shared_ptr<eval::rcss::Options>& rcss, eval::EvalOptions& options) {
  options.runner = [rcss](const eval::EvalCase& c, std::uint64_t seed, std::uint64_t trial, std::uint32_t worker) {
    return eval::rcss::run_trial(*rcss, c, seed, trial, worker);
  };
}

void clean_up(const eval::rcss::Options& rcss) {
  eval::rcss::stop_all();
  std::error_code ec;
  fs::remove(rcss.work_dir, ec);  // only when empty: an error trial's folder stays, named in its detail
}

}  // namespace setplay::cli
