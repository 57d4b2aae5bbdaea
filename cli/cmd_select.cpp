// `setplay select --cases cbr.conf (--scenario S | --situation K=V,...) [--adversary A]
//  FILE|DIR [--format table|json]`: the setplays that apply in a situation, best first by
// their record in the case base (docs/eval.md, "Selection from a case base").
#include <algorithm>
#include <cstdio>
#include <iostream>
#include <nlohmann/json.hpp>

#include "command.hpp"
#include "eval_inputs.hpp"
#include "io.hpp"
#include "setplay/eval/cases.hpp"
#include "setplay/eval/select.hpp"

namespace setplay::cli {
namespace {

struct SelectArguments {
  std::string path, cases_file, scenario_file, situation, adversary, profile;
  std::string format = "table";
};

// "transverse=middle,longitudinal=their_front,radial=mid,gameMode=ck_our"
Result<eval::Features> parse_situation(const std::string& text) {
  eval::Features features;
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    const std::string item = text.substr(start, comma - start);
    const std::size_t equals = item.find('=');
    if (equals == std::string::npos) return Failure{"`" + item + "`: expected KEY=VALUE"};
    const std::string key = item.substr(0, equals), value = item.substr(equals + 1);
    if (key == "transverse") features.transverse = value;
    else if (key == "longitudinal") features.longitudinal = value;
    else if (key == "radial") features.radial = value;
    else if (key == "gameMode") features.game_mode = value;
    else if (key == "adversary") features.adversary = value;
    else return Failure{"`" + key + "`: expected transverse, longitudinal, radial, gameMode or adversary"};
    start = comma + 1;
  }
  if (features.adversary.empty()) features.adversary = "any";
  if (auto checked = eval::check_features(features); !checked) return checked.error();
  return features;
}

struct Candidate {
  std::string setplay, file;
  eval::Applicability applicability;
  eval::Ranking ranking;
};

int run_select(const SelectArguments& args) {
  if (args.scenario_file.empty() == args.situation.empty()) {
    std::cerr << "setplay select: give either --scenario S or --situation K=V,...\n";
    return exit_usage;
  }
  const Result<std::string> text = read_input(args.cases_file);
  if (!text) {
    std::cerr << "setplay select: " << text.error().message << '\n';
    return exit_findings;
  }
  eval::CaseError case_error;
  const auto base = eval::parse_case_base(*text, case_error);
  if (!base) {
    std::cerr << display_name(args.cases_file) << ':' << case_error.line << ':' << case_error.column
              << ": error: " << case_error.message << '\n';
    return exit_findings;
  }
  EvalInputs inputs;
  if (!load_eval_inputs(args.path, args.scenario_file, inputs)) return exit_findings;

  eval::Features situation;
  if (!args.situation.empty()) {
    Result<eval::Features> parsed = parse_situation(args.situation);
    if (!parsed) {
      std::cerr << "setplay select: --situation: " << parsed.error().message << '\n';
      return exit_usage;
    }
    situation = std::move(*parsed);
    if (!args.adversary.empty()) situation.adversary = args.adversary;
  }
  std::vector<Candidate> candidates;
  for (const eval::EvalCase& c : inputs.cases) {
    Candidate candidate;
    candidate.setplay = c.setplay->name;
    candidate.file = c.file;
    const FieldProfile* profile = find_profile(args.profile.empty() ? c.scenario.profile : args.profile);
    if (!profile) profile = &default_profile();
    if (!args.scenario_file.empty()) {
      situation = eval::features_at(*profile, c.scenario.ball, c.scenario.play_mode, args.adversary);
      candidate.applicability = eval::applies_in_scenario(*c.setplay, c.scenario);
    } else {
      candidate.applicability = eval::applies_in_situation(*c.setplay, *profile, situation);
    }
    candidates.push_back(std::move(candidate));
  }
  double total = 0;  // the exploration term's N: the tries of the plays that apply
  for (const Candidate& c : candidates)
    if (c.applicability.applies) total += eval::weighted_tries(*base, c.setplay, situation);
  for (Candidate& c : candidates) c.ranking = eval::rank_setplay(*base, c.setplay, situation, total);
  std::stable_sort(candidates.begin(), candidates.end(), [](const Candidate& a, const Candidate& b) {
    if (a.applicability.applies != b.applicability.applies) return a.applicability.applies;
    return a.ranking.score > b.ranking.score;
  });

  std::string out;
  if (args.format == "json") {
    nlohmann::json j = nlohmann::json::array();
    for (const Candidate& c : candidates)
      j.push_back({{"setplay", c.setplay}, {"file", c.file}, {"applies", c.applicability.applies},
                   {"why", c.applicability.why}, {"score", c.ranking.score}, {"estimate", c.ranking.estimate},
                   {"tries", c.ranking.tries}, {"successes", c.ranking.successes}, {"cases", c.ranking.reasons}});
    out = j.dump(2) + "\n";
  } else {
    char line[512];
    std::snprintf(line, sizeof line, "situation: %s / %s / %s, %s, adversary %s\n", situation.transverse.c_str(),
                  situation.longitudinal.c_str(), situation.radial.c_str(), situation.game_mode.c_str(),
                  situation.adversary.c_str());
    out += line;
    int rank = 0;
    for (const Candidate& c : candidates) {
      if (c.applicability.applies) {
        std::snprintf(line, sizeof line, "%d. %s  score %.3f (estimate %.3f from %.1f weighted tries)\n", ++rank,
                      c.setplay.c_str(), c.ranking.score, c.ranking.estimate, c.ranking.tries);
      } else {
        std::snprintf(line, sizeof line, "-  %s does not apply\n", c.setplay.c_str());
      }
      out += line;
      out += "     " + c.applicability.why + "\n";
      if (c.applicability.applies)
        for (const std::string& reason : c.ranking.reasons) out += "     " + reason + "\n";
    }
  }
  std::cout << out;
  return flush_stdout() ? exit_ok : exit_findings;
}

const CommandRegistration registration{{
    "select", "rank the setplays that apply in a situation by their record in a cbr.conf case base", 46,
    [](CLI::App& app) {
      auto args = std::make_shared<SelectArguments>();
      app.add_option("path", args->path, "setplay file or folder of them")->required();
      app.add_option("--cases", args->cases_file, "the case base (cbr.conf, one case a line)")->required();
      app.add_option("--scenario", args->scenario_file, "the situation as a scenario file: its world at cycle 0");
      app.add_option("--situation", args->situation,
                     "the situation as features: transverse=T,longitudinal=L,radial=R,gameMode=M[,adversary=A]");
      app.add_option("--adversary", args->adversary, "the opponent's name (default: any)");
      app.add_option("--profile", args->profile, "field profile for --situation (default: each file's)");
      app.add_option("--format", args->format, "table or json")
          ->check(CLI::IsMember({"table", "json"}))
          ->capture_default_str();
      app.footer("Exit status: 0 ranked, 1 bad input, 2 usage. The formula is in docs/eval.md.");
      return [args] { return run_select(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
