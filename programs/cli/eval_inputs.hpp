// What `setplay eval` and `setplay select` work on: a file or a folder of setplays, each
// with its sibling NAME.scenario.json (or one scenario for all, or the default one).
#pragma once

#include <deque>
#include <string>
#include <vector>

#include "setplay/eval/eval.hpp"
#include "source_file.hpp"

namespace setplay::cli {

struct EvalInputs {
  std::deque<SourceFile> sources;     // kept in place: the cases point into them
  std::vector<eval::EvalCase> cases;  // one per setplay, in file and then setplay order
};

// Prints what is wrong (located) to stderr and returns false on bad input.
bool load_eval_inputs(const std::string& path, const std::string& scenario_file, EvalInputs& inputs);

// The scenario a command runs a setplay file in, by one rule for preview, eval, select
// and the editors (docs/eval.md): the one given, else NAME.scenario.json beside
// NAME.setplay, else none (the default scenario). `why` says which, for people.
struct ScenarioChoice {
  std::string path;  // empty: the default scenario
  std::string why;
};
ScenarioChoice choose_scenario(const std::string& file, const std::string& given);
std::string sibling_scenario(const std::string& file);  // empty when there is none

// A scenario file with its variations; prints what is wrong and returns false.
bool load_scenario_file(const std::string& path, eval::ScenarioFile& out);

}  // namespace setplay::cli
