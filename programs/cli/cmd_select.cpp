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
  bool explore = false;  // rank by estimate + exploration bonus instead of the sure record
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
  const auto base = eval::parse_case_base(*text);
  if (!base) {
    std::cerr << display_name(args.cases_file) << ':' << base.error().where << ": error: " << base.error().message
              << '\n';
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
  // The plays that apply, best first; then those that cannot be judged; then the rest.
  const auto group = [](const Candidate& c) { return c.applicability.applies ? 0 : c.applicability.judged ? 2 : 1; };
  std::stable_sort(candidates.begin(), candidates.end(), [&](const Candidate& a, const Candidate& b) {
    if (group(a) != group(b)) return group(a) < group(b);
    if (group(a) != 0) return false;
    const double ka = eval::ranking_key(a.ranking, args.explore), kb = eval::ranking_key(b.ranking, args.explore);
    if (ka != kb) return ka > kb;
    return a.ranking.estimate > b.ranking.estimate;
  });

  std::string out;
  if (args.format == "json") {
    nlohmann::json j = nlohmann::json::array();
    for (const Candidate& c : candidates)
      j.push_back({{"setplay", c.setplay}, {"file", c.file}, {"applies", c.applicability.applies},
                   {"judged", c.applicability.judged}, {"why", c.applicability.why},
                   {"estimate", c.ranking.estimate}, {"low", c.ranking.low}, {"high", c.ranking.high},
                   {"bonus", c.ranking.bonus}, {"score", c.ranking.score}, {"tries", c.ranking.tries},
                   {"successes", c.ranking.successes}, {"cases", c.ranking.reasons}});
    out = j.dump(2) + "\n";
  } else {
    char line[512];
    std::snprintf(line, sizeof line, "situation: %s / %s / %s, %s, adversary %s\n", situation.transverse.c_str(),
                  situation.longitudinal.c_str(), situation.radial.c_str(), situation.game_mode.c_str(),
                  situation.adversary.c_str());
    out += line;
    out += args.explore ? "ranked by estimate + exploration bonus (--explore)\n"
                        : "ranked by the low end of the record's 95 % interval (--explore: estimate + bonus)\n";
    std::size_t width = 8;
    for (const Candidate& c : candidates) width = std::max(width, c.setplay.size());
    std::snprintf(line, sizeof line, "    %-*s  estimate  95 %% interval  bonus  weighted tries\n",
                  static_cast<int>(width), "setplay");
    out += line;
    int rank = 0;
    for (const Candidate& c : candidates) {
      if (c.applicability.applies) {
        const std::string number = std::to_string(++rank) + ".";
        std::snprintf(line, sizeof line, "%-3s %-*s  %8.3f    %.3f-%.3f  %5.3f  %14.1f\n", number.c_str(),
                      static_cast<int>(width), c.setplay.c_str(), c.ranking.estimate, c.ranking.low,
                      c.ranking.high, c.ranking.bonus, c.ranking.tries);
      } else if (!c.applicability.judged) {
        std::snprintf(line, sizeof line, "?   %s cannot be judged here\n", c.setplay.c_str());
      } else {
        std::snprintf(line, sizeof line, "-   %s does not apply\n", c.setplay.c_str());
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
      app.add_flag("--explore", args->explore,
                   "rank by estimate + exploration bonus, so that untried plays get tried");
      app.footer(
          "Plays rank by the low end of their record's 95 % interval, so an untried play\n"
          "comes after a proven one unless --explore. Exit status: 0 ranked, 1 bad input,\n"
          "2 usage. The formula, with an example, is in docs/eval.md.");
      return [args] { return run_select(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
