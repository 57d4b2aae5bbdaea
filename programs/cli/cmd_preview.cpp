// `setplay preview FILE [--setplay NAME] [--scenario S.json] [--seed N] [--trial I] [--profile P]
//  [--assignment optimal|greedy] [--semantics thesis|fcportugal] [--format jsonl|summary]`: run a setplay in the preview
// engine and print its trace (JSON Lines) or a readable account of it. With --engine rcssserver
// --trial I, that trial runs for real; `--open-trial DIR` prints a kept real trial's trace.
#include <iostream>
#include <sstream>
#include <variant>

#include <nlohmann/json.hpp>

#include "command.hpp"
#include "eval_inputs.hpp"
#include "eval_rcss.hpp"
#include "io.hpp"
#include "setplay/preview/measures.hpp"
#include "setplay/preview/preview.hpp"
#include "setplay/eval/rcss_trace.hpp"
#include "setplay/eval/variations.hpp"
#include "setplay/core/json.hpp"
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
  std::string semantics = "thesis";
  std::string format = "jsonl";
  std::optional<std::uint64_t> trial;  // setplay eval's trial i of the scenario's variations
  RcssArguments rcss;                  // --engine rcssserver: that trial for real (eval_rcss.hpp)
  std::string open_trial;              // a kept real trial's folder: its trace
};

// The readable account, from the typed trace records: who took which role, steps,
// messages (sent, lost, heard), passes, beliefs, the outcome.
struct Describer {
  std::ostream& out;

  void operator()(const preview::TraceHeader& h) const {
    out << "setplay " << h.setplay << " on " << h.profile;
    if (h.engine != "preview") out << " in " << h.engine << (h.trial ? ", trial " + std::to_string(*h.trial) : "");
    out << " (seed " << h.seed << ", " << h.assignment << " assignment, play mode " << h.play_mode;
    if (h.semantics != "thesis") out << ", " << h.semantics << " semantics";
    out << ")\n";
    out << "roles:";
    for (const auto& [role, number] : h.roles) out << ' ' << role << "=" << number;
    out << '\n';
  }
  void operator()(const preview::TraceFrame&) const {}
  void operator()(const preview::PreviewSummary& s) const {
    out << "outcome: " << preview::outcome_name(s.outcome) << " (" << s.reason << ") after " << s.cycles
        << " cycles; steps visited:";
    for (std::uint32_t id : s.steps_visited) out << ' ' << id;
    out << '\n';
  }
  void operator()(const preview::TraceEvent& e) const {
    using K = preview::TraceEventKind;
    // Each robot's hearing and belief, and the re-sends, are the trace's detail: the
    // account shows the team's story, and the messages lost.
    if (preview::is_robot_detail(e.event)) return;
    out << "cycle " << e.cycle << ": ";
    if (e.event == K::message) {
      out << "message <" << e.text.value_or("") << "> from player " << e.sender.value_or(0);
    } else if (e.event == K::message_lost) {
      out << "message <" << e.text.value_or("") << "> from player " << e.sender.value_or(0) << " lost";
      if (e.player) out << " for player " << *e.player;
      if (e.reason && *e.reason != "lost") out << " (" << *e.reason << ")";
    } else if (e.event == K::step_entered) {
      out << "entered step " << e.step.value_or(0) << ", lead player " << e.lead.value_or(0);
    } else if (e.event == K::transition_fired) {
      out << "step " << e.step.value_or(0) << " fired " << e.kind.value_or("");
      if (e.next_step) out << ' ' << *e.next_step;
      if (e.condition) out << " (" << e.condition->name << " = " << (e.condition->value ? "true" : "false") << ")";
    } else if (e.event == K::pass || e.event == K::shot || e.event == K::clear || e.event == K::kick) {
      out << preview::trace_event_name(e.event) << " by player " << e.player.value_or(0);
      if (e.to) out << " to player " << *e.to;
      else if (e.target) out << " to " << *e.target;
      out << " at " << e.speed.value_or(0) << " m/s";
    } else if (e.event == K::shot_ended) {
      const bool ours = e.team.value_or("our") == "our";
      out << "shot by " << (ours ? "player " : "opponent ") << e.from.value_or(0) << " ended: " << e.kind.value_or("");
      if (e.player) out << " by " << (ours == (*e.kind != "recovered") ? "opponent " : "player ") << *e.player;
    } else if (e.event == K::possession) {
      out << "possession " << e.kind.value_or("");
    } else if (e.event == K::abort) {
      out << "abort: " << e.reason.value_or("");
    } else {
      out << preview::trace_event_name(e.event);
      auto text = [&](const char* key, const std::optional<std::string>& v) {
        if (v) out << ' ' << key << "=\"" << *v << '"';
      };
      auto number = [&](const char* key, const auto& v) {
        if (v) out << ' ' << key << "=" << *v;
      };
      text("action", e.action);
      text("condition", e.condition_name);
      number("from", e.from);
      number("opp_goals", e.opp_goals);
      number("our_goals", e.our_goals);
      number("player", e.player);
      text("playMode", e.play_mode);
      text("reason", e.reason);
      text("team", e.team);
      text("text", e.text);
      number("value", e.value);
      number("x", e.x);
      number("y", e.y);
    }
    out << '\n';
  }
};

// A real trial's trace (rcss_trace.hpp) as the preview's: JSON lines or the account.
int print_real_trace(const std::vector<preview::TraceRecord>& records, const std::string& format) {
  preview::Outcome outcome = preview::Outcome::error;
  for (const preview::TraceRecord& record : records) {
    if (format == "summary") std::visit(Describer{std::cout}, record);
    else std::cout << preview::encode_trace_record(record) << '\n';
    if (const auto* summary = std::get_if<preview::PreviewSummary>(&record)) outcome = summary->outcome;
  }
  std::cout.flush();
  return outcome == preview::Outcome::finished ? exit_ok : exit_findings;
}

// Trial i of `setplay eval --engine rcssserver`, run for real: its trace, the .rcg
// turned into frames (docs/rcss.md, "A real trial in the preview player").
int run_real_trial(const RcssArguments& rcss_args, const std::string& file, const Setplay& setplay,
                   const preview::Scenario& scenario, const eval::Variations& variations, std::uint64_t seed,
                   std::uint64_t trial, const std::string& format) {
  const auto rcss = rcss_options(rcss_args, nullptr);
  if (!rcss) return exit_findings;
  const eval::EvalCase c{file, "", &setplay, scenario, variations};
  eval::TrialResult result;
  auto records = eval::rcss::run_trial_trace(*rcss, c, seed, trial, result);
  clean_up(*rcss);
  if (!records) {
    std::cerr << "setplay preview: " << records.error().message << '\n';
    return exit_findings;
  }
  const int status = print_real_trace(*records, format);
  if (format == "summary")
    std::cout << "eval counts trial " << trial << " as: "
              << (result.failure ? eval::describe(*result.failure) : std::string("finished")) << '\n';
  return status;
}

int run_preview_command(const PreviewArguments& args) {
  const bool measures_format = args.format == "measures" || args.format == "measures-json";
  if (!args.open_trial.empty()) {
    // A kept trial folder: its trace, without running anything.
    if (!args.file.empty() || real_engine(args.rcss) || measures_format) {
      std::cerr << "setplay preview: --open-trial DIR takes no FILE, --engine or measures format\n";
      return exit_usage;
    }
    auto records = eval::rcss::trial_trace(args.open_trial);
    if (!records) {
      std::cerr << "setplay preview: " << records.error().message << '\n';
      return exit_findings;
    }
    return print_real_trace(*records, args.format);
  }
  if (args.file.empty()) {
    std::cerr << "setplay preview: give a setplay FILE (or --open-trial DIR)\n";
    return exit_usage;
  }
  if (real_engine(args.rcss) && measures_format) {
    std::cerr << "setplay preview: the measures need the preview's formations: not with --engine rcssserver\n";
    return exit_usage;
  }
  if (real_engine(args.rcss) && !args.trial) {
    std::cerr << "setplay preview: --engine rcssserver runs a trial of setplay eval: give --trial I\n";
    return exit_usage;
  }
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
  eval::Variations variations;
  // The scenario eval takes for the same file, so that --trial i is eval's trial i.
  const ScenarioChoice choice = choose_scenario(args.file, args.scenario_file);
  if (args.format == "summary")
    std::cout << "scenario: " << (choice.path.empty() ? "default" : display_name(choice.path)) << " (" << choice.why
              << ")\n";
  if (!choice.path.empty()) {
    eval::ScenarioFile file;
    if (!load_scenario_file(choice.path, file)) return exit_findings;
    scenario = std::move(file.scenario);
    variations = std::move(file.variations);
  } else {
    // No scenario file given: the default scenario on the field the file belongs to.
    const FieldProfile* profile = find_profile(choose_profile(*source, args.file, args.profile).name);
    scenario = preview::default_scenario(*chosen, *profile);  // with the profile's default strategy
  }

  if (real_engine(args.rcss)) return run_real_trial(args.rcss, source->name, *chosen, scenario, variations,
                                                    args.seed.value_or(scenario.seed), *args.trial, args.format);

  preview::PreviewOptions options;
  options.profile_override = args.profile;
  std::optional<eval::TrialResult> as_eval_counts_it;
  if (args.trial) {
    // Exactly trial i of `setplay eval` with the same --seed (docs/eval.md): its scenario,
    // and it ends at the setplay's outcome, as eval's trial does.
    const std::uint64_t base = args.seed.value_or(scenario.seed);
    eval::EvalCase trial_case{args.file, choice.path, chosen, scenario, variations};
    if (args.profile.empty() && args.assignment == "optimal")  // eval runs neither otherwise
      as_eval_counts_it = eval::run_trial(trial_case, base, *args.trial);
    scenario = eval::trial_scenario(scenario, variations, base, *args.trial);
    options.play_on_after_end = false;
    options.possession_cycles = eval::possession_cycles(scenario.profile, eval::kDefaultPossessionSeconds);
  } else {
    options.seed = args.seed;
  }
  options.assignment = args.assignment == "greedy" ? preview::Assignment::greedy : preview::Assignment::optimal;
  options.semantics = *exec::semantics_named(args.semantics);  // checked by the option
  const bool summary_only = args.format == "summary";
  // measures: CAMBADA's Tables 5-8 from the frames of a run with formations (docs/formations.md).
  const bool measures = args.format == "measures" || args.format == "measures-json";
  options.frames = !summary_only;
  options.lines = !measures;
  preview::MeasuresCollector collector;
  const preview::PreviewSummary summary =
      preview::run_preview_records(*chosen, scenario, options,
                                   [&](const preview::TraceRecord& record, const std::string& line) {
                                     if (measures) {
                                       collector.add(record);
                                       return true;
                                     }
                                     if (summary_only) std::visit(Describer{std::cout}, record);
                                     else std::cout << line << '\n';
                                     return static_cast<bool>(std::cout);
                                   });
  if (summary_only && as_eval_counts_it)
    std::cout << "eval counts trial " << *args.trial << " as: "
              << (as_eval_counts_it->failure ? eval::describe(*as_eval_counts_it->failure) : std::string("finished"))
              << "; result: " << as_eval_counts_it->result << '\n';
  if (args.format == "measures") std::cout << preview::measures_text(collector.measures());
  if (args.format == "measures-json") std::cout << preview::measures_json(collector.measures()) << '\n';
  std::cout.flush();
  if (summary.outcome == preview::Outcome::error) std::cerr << source->name << ": error: " << summary.reason << '\n';
  return summary.outcome == preview::Outcome::finished ? exit_ok : exit_findings;
}

const CommandRegistration registration{{
    "preview", "run a setplay in the simulated preview and print its trace", 40,
    [](CLI::App& app) {
      auto args = std::make_shared<PreviewArguments>();
      app.add_option("file", args->file, "setplay file ('-' reads stdin)");
      app.add_option("--open-trial", args->open_trial,
                     "a trial folder kept by `setplay eval --engine rcssserver --keep DIR` (DIR/trial-I): print its "
                     "trace, the .rcg turned into frames, instead of running the preview");
      app.add_option("--setplay", args->setplay_name, "which setplay of the file");
      app.add_option("--scenario", args->scenario_file,
                     "scenario JSON (docs/preview.md); default: NAME.scenario.json beside the file, as eval "
                     "takes it, else the step-0 positions");
      app.add_option("--seed", args->seed, "random seed for kick noise (replaces the scenario's); with --trial, "
                                           "setplay eval's base seed");
      app.add_option("--trial", args->trial, "run trial i of setplay eval: the scenario's variations drawn from seed + i");
      const std::vector<std::string> names(profile_names().begin(), profile_names().end());
      app.add_option("--profile", args->profile, "field profile (replaces the scenario's)")->check(CLI::IsMember(names));
      app.add_option("--assignment", args->assignment, "role assignment")
          ->check(CLI::IsMember({"optimal", "greedy"}))
          ->capture_default_str();
      app.add_option("--semantics", args->semantics,
                     "how the robots judge the world: thesis (the thesis' reading) or fcportugal (as the FC Portugal "
                     "agent runs it; docs/preview.md, \"Two semantics\")")
          ->check(CLI::IsMember(exec::semantics_names()))
          ->capture_default_str();
      app.add_option("--format", args->format,
                     "jsonl: the trace; summary: a readable account; measures, measures-json: the coordination "
                     "measures of the formations (docs/formations.md)")
          ->check(CLI::IsMember({"jsonl", "summary", "measures", "measures-json"}))
          ->capture_default_str();
      add_engine_options(app, args->rcss);
      app.footer("Exit status: 0 the setplay finished, 1 aborted, timed out or failed, 2 usage.");
      return [args] { return run_preview_command(*args); };
    }}};

}  // namespace
}  // namespace setplay::cli
