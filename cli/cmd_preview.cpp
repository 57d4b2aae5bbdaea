// `setplay preview FILE [--setplay NAME] [--scenario S.json] [--seed N] [--profile P]
//  [--assignment optimal|greedy] [--format jsonl|summary]`: run a setplay in the preview
// engine and print its trace (JSON Lines) or a readable account of it.
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "command.hpp"
#include "io.hpp"
#include "preview_sim/preview.hpp"
#include "source_file.hpp"

namespace setplay::cli {
namespace {

struct PreviewArguments {
  std::string file;
  std::string setplay_name;
  std::string scenario_file;
  std::optional<std::uint64_t> seed;
  std::string profile;
  std::string assignment = "optimal";
  std::string format = "jsonl";
};

// The readable account: who took which role, steps, messages, passes, the outcome.
void describe(std::ostream& out, const nlohmann::json& line) {
  const std::string type = line.value("type", "");
  if (type == "header") {
    out << "setplay " << line.value("setplay", "") << " on " << line.value("profile", "") << " (seed "
        << line.value("seed", 0) << ", " << line.value("assignment", "") << " assignment, play mode "
        << line.value("playMode", "") << ")\n";
    out << "roles:";
    for (auto it = line["roles"].begin(); it != line["roles"].end(); ++it)
      out << ' ' << it.key() << "=" << it.value().get<int>();
    out << '\n';
    return;
  }
  if (type == "summary") {
    out << "outcome: " << line.value("outcome", "") << " (" << line.value("reason", "") << ") after "
        << line.value("cycles", 0) << " cycles; steps visited:";
    for (const auto& id : line["steps_visited"]) out << ' ' << id.get<int>();
    out << '\n';
    return;
  }
  if (type != "event") return;
  const std::string event = line.value("event", "");
  out << "cycle " << line.value("cycle", 0) << ": ";
  if (event == "message") {
    out << "message <" << line.value("text", "") << "> from player " << line.value("sender", 0);
  } else if (event == "step_entered") {
    out << "entered step " << line.value("step", 0) << ", lead player " << line.value("lead", 0);
  } else if (event == "transition_fired") {
    out << "step " << line.value("step", 0) << " fired " << line.value("kind", "");
    if (line.contains("nextStep")) out << ' ' << line["nextStep"].get<int>();
    if (line["condition"].is_object())
      out << " (" << line["condition"].value("cond", "") << " = " << (line["condition"].value("value", false) ? "true" : "false") << ")";
  } else if (event == "pass" || event == "shot" || event == "clear" || event == "kick") {
    out << event << " by player " << line.value("player", 0);
    if (line.contains("to")) out << " to player " << line["to"].get<int>();
    else if (line.contains("target")) out << " to " << line["target"].get<std::string>();
    out << " at " << line.value("speed", 0.0) << " m/s";
  } else if (event == "abort") {
    out << "abort: " << line.value("reason", "");
  } else {
    out << event;
    for (auto it = line.begin(); it != line.end(); ++it)
      if (it.key() != "type" && it.key() != "cycle" && it.key() != "event") out << ' ' << it.key() << "=" << it.value().dump();
  }
  out << '\n';
}

int run_preview_command(const PreviewArguments& args) {
  auto source = load_source(args.file, std::cerr);
  if (!source) return exit_findings;
  if (has_errors(source->parsed.diagnostics)) {
    print_diagnostics(std::cerr, source->name, source->text, source->parsed.diagnostics);
    return exit_findings;
  }
  int status = exit_ok;
  const Setplay* chosen = choose_setplay(*source, args.setplay_name, status, std::cerr);
  if (!chosen) return status;

  preview::Scenario scenario;
  if (!args.scenario_file.empty()) {
    std::string error;
    auto text = read_input(args.scenario_file, error);
    if (!text) {
      std::cerr << "setplay: " << error << '\n';
      return exit_findings;
    }
    if (!preview::parse_scenario(*text, scenario, error)) {
      std::cerr << display_name(args.scenario_file) << ": error: " << error << '\n';
      return exit_findings;
    }
  } else {
    // No scenario file given: the default scenario on the field the file belongs to.
    const FieldProfile* profile = find_profile(choose_profile(*source, args.file, args.profile).name);
    scenario = preview::default_scenario(*chosen, *profile);
  }

  preview::PreviewOptions options;
  options.profile_override = args.profile;
  options.seed = args.seed;
  options.assignment = args.assignment == "greedy" ? preview::Assignment::greedy : preview::Assignment::optimal;
  const bool summary_only = args.format == "summary";
  options.frames = !summary_only;
  const preview::PreviewSummary summary =
      preview::run_preview(*chosen, scenario, options, [&](const std::string& line) {
        if (summary_only) describe(std::cout, nlohmann::json::parse(line));
        else std::cout << line << '\n';
        return static_cast<bool>(std::cout);
      });
  std::cout.flush();
  if (summary.outcome == preview::Outcome::error) std::cerr << source->name << ": error: " << summary.reason << '\n';
  return summary.outcome == preview::Outcome::finished ? exit_ok : exit_findings;
}

const CommandRegistration registration{{
    "preview", "run a setplay in the simulated preview and print its trace", 40,
    [](CLI::App& app) {
      auto args = std::make_shared<PreviewArguments>();
      app.add_option("file", args->file, "setplay file ('-' reads stdin)")->required();
      app.add_option("--setplay", args->setplay_name, "which setplay of the file");
      app.add_option("--scenario", args->scenario_file, "scenario JSON (docs/preview.md); default: the step-0 positions");
      app.add_option("--seed", args->seed, "random seed for kick noise (replaces the scenario's)");
      std::vector<std::string> names;
      for (const auto& known : field_profiles()) names.emplace_back(known.name);
      app.add_option("--profile", args->profile, "field profile (replaces the scenario's)")->check(CLI::IsMember(names));
      app.add_option("--assignment", args->assignment, "role assignment")
          ->check(CLI::IsMember({"optimal", "greedy"}))
          ->capture_default_str();
      app.add_option("--format", args->format, "jsonl: the trace; summary: a readable account")
          ->check(CLI::IsMember({"jsonl", "summary"}))
          ->capture_default_str();
      app.footer("Exit status: 0 the setplay finished, 1 aborted, timed out or failed, 2 usage.");
      return [args] { return run_preview_command(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
