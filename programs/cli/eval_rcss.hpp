// `--engine rcssserver` of `setplay eval` and `setplay preview --trial` (docs/rcss.md):
// the options and the glue to eval::rcss, kept apart from the commands' own files.
#pragma once

#include <atomic>
#include <cstdint>
#include <memory>
#include <string>

#include <CLI/CLI.hpp>

#include "setplay/eval/eval.hpp"
#include "setplay/eval/rcss.hpp"

namespace setplay::cli {

struct RcssArguments {
  std::string engine = "preview";  // preview | rcssserver
  std::string keep;                // keep each trial's .rcg and logs in this folder
  std::uint16_t port = 0;          // the first of the ports (3 a job); 0: free ones from 20000
  std::uint32_t max_cycles = 300;
  std::string cbr;                 // our players' case base, read and updated as in a game
};

void add_engine_options(CLI::App& app, RcssArguments& args);
inline bool real_engine(const RcssArguments& args) { return args.engine == "rcssserver"; }

// The real trials' settings (programs found, a work folder made); nullptr, with the
// message printed, when the stack is missing.
std::shared_ptr<eval::rcss::Options> rcss_options(const RcssArguments& args, const std::atomic<bool>* cancel);
// Makes `options` run real trials (and one job unless --jobs says otherwise: a trial
// keeps both cores of a small machine busy).
void use_real_trials(const std::shared_ptr<eval::rcss::Options>& rcss, eval::EvalOptions& options);
// The work folder, if only empty trial folders are left in it.
void clean_up(const eval::rcss::Options& rcss);

}  // namespace setplay::cli
