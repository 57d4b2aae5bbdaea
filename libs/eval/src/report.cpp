// An evaluation's result as JSON (and back), as a table and as CSV.
#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <iterator>
#include <nlohmann/json.hpp>

#include "setplay/eval/eval.hpp"

namespace setplay::eval {
namespace {

using nlohmann::json;

json optional_step(const std::optional<std::uint32_t>& step) { return step ? json(*step) : json(nullptr); }

std::string percent(double fraction) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.1f", fraction * 100);
  return buffer;
}

// Strict decoding of what to_json writes; the derived figures (rate, interval, mean)
// are not read back: they follow from the counts. The first problem goes to `failure`,
// its JSON Pointer in where (empty: the whole document).
class Reader {
 public:
  explicit Reader(Failure& failure) : failure_(failure) {}
  bool fail(const std::string& pointer, const std::string& message) {
    failure_ = Failure{message, pointer};
    return false;
  }
  const json* field(const json& j, const std::string& pointer, const char* name) {
    if (!j.is_object()) return fail(pointer, "expected an object"), nullptr;
    auto it = j.find(name);
    if (it == j.end()) return fail(pointer + "/" + name, "missing"), nullptr;
    return &*it;
  }
  bool count(const json& j, const std::string& pointer, const char* name, std::uint64_t& out) {
    const json* v = field(j, pointer, name);
    if (!v) return false;
    if (!v->is_number_unsigned()) return fail(pointer + "/" + name, "expected a non-negative integer");
    out = v->get<std::uint64_t>();
    return true;
  }
  bool text(const json& j, const std::string& pointer, const char* name, std::string& out) {
    const json* v = field(j, pointer, name);
    if (!v) return false;
    if (!v->is_string()) return fail(pointer + "/" + name, "expected a string");
    out = v->get<std::string>();
    return true;
  }
  bool step(const json& j, const std::string& pointer, const char* name, std::optional<std::uint32_t>& out) {
    const json* v = field(j, pointer, name);
    if (!v) return false;
    if (v->is_null()) return out.reset(), true;
    if (!v->is_number_unsigned() || v->get<std::uint64_t>() > 0xffffffffULL)
      return fail(pointer + "/" + name, "expected a step number or null");
    out = static_cast<std::uint32_t>(v->get<std::uint64_t>());
    return true;
  }
  const json* array(const json& j, const std::string& pointer, const char* name) {
    const json* v = field(j, pointer, name);
    if (v && !v->is_array()) return fail(pointer + "/" + name, "expected an array"), nullptr;
    return v;
  }

 private:
  Failure& failure_;
};

// The measures' integer sums (setplay/preview/measures.hpp); the percentages follow from them.
json measures_to_json(const preview::Measures& m) {
  json states = json::object();
  for (const auto& [state, roles] : m.role_cycles_by_state) states[state] = roles;
  return {{"cycleSeconds", m.cycle_seconds},
          {"cycles", m.cycles},
          {"robotCycles", m.robot_cycles},
          {"roleCycles", m.role_cycles},
          {"roleCyclesByState", states},
          {"behaviourCycles", m.behaviour_cycles},
          {"strikerBehaviourCycles", m.striker_behaviour_cycles},
          {"roleChanges", m.role_changes},
          {"positioningChanges", m.positioning_changes},
          {"inconsistentCycles", m.inconsistent_cycles},
          {"targetDistanceMm", m.target_distance_mm},
          {"targetSamples", m.target_samples},
          {"ballDistanceMm", m.ball_distance_mm},
          {"ballSamples", m.ball_samples},
          {"engagedCycles", m.engaged_cycles}};
}

}  // namespace

json to_json(const EvalResult& result) {
  json out;
  out["formatVersion"] = kResultFormatVersion;
  out["possessionSeconds"] = result.possession_seconds;
  out["measures"] = result.measures;
  out["trials"] = result.trials;
  // The default semantics writes nothing new: its results stay byte for byte as before.
  const bool thesis = result.semantics == "thesis";
  if (!thesis) out["semantics"] = result.semantics;
  if (result.shard) out["shard"] = {{"index", result.shard->first}, {"count", result.shard->second}};
  json plays = json::array();
  for (const PlayResult& play : result.plays) {
    json p;
    p["file"] = play.file;
    p["setplay"] = play.setplay;
    p["scenario"] = play.scenario;
    p["seed"] = play.seed;
    p["field"] = play.field;
    p["trials"] = play.trials;
    p["finished"] = play.finished;
    p["withGoal"] = play.with_goal;
    json shots = json::object();
    for (std::string_view end : kShotEnds) shots[std::string(end)] = shots_of(play, end);
    p["shots"] = shots;
    p["shotsOnTarget"] = shots_on_target(play);
    p["saves"] = shots_of(play, "saved");
    json results = json::object();
    for (std::string_view r : kSetPieceResults) results[std::string(r)] = trials_with_result(play, r);
    p["result"] = results;
    if (result.measures) p["measures"] = measures_to_json(play.measures.value_or(preview::Measures{}));
    if (!thesis) p["mirrored"] = play.mirrored;
    p["successRate"] = success_rate(play);
    const Interval interval = wilson_interval(play.finished, play.trials);
    p["interval95"] = {interval.low, interval.high};
    json failures = json::array();
    for (const auto& [key, n] : play.failures)
      failures.push_back({{"cause", key.cause},
                          {"step", optional_step(key.step)},
                          {"detail", key.detail},
                          {"trials", n},
                          {"exampleTrial", play.example_trial.count(key) ? play.example_trial.at(key) : 0}});
    p["failures"] = failures;
    json cells = json::array();
    for (const auto& [cell, n] : play.failure_cells) cells.push_back({cell.first, cell.second, n});
    p["failureCells"] = {{"cellOfLength", kHeatCell}, {"cells", cells}};
    const auto common = most_common_failure(play);
    p["mostCommonFailure"] = common ? json(describe(*common)) : json(nullptr);
    json reached = json::array();
    for (const auto& [step, n] : play.reached) reached.push_back({{"step", step}, {"trials", n}});
    json transitions = json::array();
    for (const auto& [key, n] : play.transitions)
      transitions.push_back({{"step", key.step}, {"kind", key.kind}, {"next", optional_step(key.next)}, {"trials", n}});
    p["funnel"] = {{"reached", reached}, {"transitions", transitions}};
    json histogram = json::array();
    for (const auto& [cycles, n] : play.cycles_to_finish) histogram.push_back({cycles, n});
    const auto mean = mean_cycles(play);
    const auto p90 = p90_cycles(play);
    p["cyclesToFinish"] = {{"histogram", histogram},
                           {"mean", mean ? json(*mean) : json(nullptr)},
                           {"p90", p90 ? json(*p90) : json(nullptr)}};
    plays.push_back(std::move(p));
  }
  out["plays"] = std::move(plays);
  return out;
}

namespace {

// {"name": count, ...} with only the names of `names` (each at most once, by JSON).
template <std::size_t N>
bool decode_counts(Reader& r, const json& j, const std::string& at, const char* name,
                   const std::string_view (&names)[N], std::map<std::string, std::uint64_t>& out) {
  const json* v = r.field(j, at, name);
  if (!v) return false;
  if (!v->is_object()) return r.fail(at + "/" + name, "expected an object");
  for (auto it = v->begin(); it != v->end(); ++it) {
    const std::string here = at + "/" + name + "/" + it.key();
    if (std::find(std::begin(names), std::end(names), it.key()) == std::end(names)) return r.fail(here, "unknown name");
    if (!it->is_number_unsigned()) return r.fail(here, "expected a non-negative integer");
    if (it->get<std::uint64_t>() > 0) out[it.key()] = it->get<std::uint64_t>();
  }
  return true;
}

// {"name": count, ...} with any names (roles, behaviours).
bool decode_named_counts(Reader& r, const json& v, const std::string& here,
                         std::map<std::string, std::uint64_t>& out) {
  if (!v.is_object()) return r.fail(here, "expected an object");
  for (auto it = v.begin(); it != v.end(); ++it) {
    if (!it->is_number_unsigned()) return r.fail(here + "/" + it.key(), "expected a non-negative integer");
    out[it.key()] = it->get<std::uint64_t>();
  }
  return true;
}

bool decode_measures(Reader& r, const json& j, const std::string& at, preview::Measures& m) {
  const json* v = r.field(j, at, "cycleSeconds");
  if (!v) return false;
  if (!v->is_number() || v->get<double>() < 0) return r.fail(at + "/cycleSeconds", "expected a number");
  m.cycle_seconds = v->get<double>();
  struct Count {
    const char* name;
    std::uint64_t& out;
  };
  for (const Count& c : {Count{"cycles", m.cycles}, Count{"robotCycles", m.robot_cycles},
                         Count{"roleChanges", m.role_changes}, Count{"positioningChanges", m.positioning_changes},
                         Count{"inconsistentCycles", m.inconsistent_cycles},
                         Count{"targetDistanceMm", m.target_distance_mm}, Count{"targetSamples", m.target_samples},
                         Count{"ballDistanceMm", m.ball_distance_mm}, Count{"ballSamples", m.ball_samples},
                         Count{"engagedCycles", m.engaged_cycles}})
    if (!r.count(j, at, c.name, c.out)) return false;
  for (const auto& [name, out] :
       {std::pair<const char*, std::map<std::string, std::uint64_t>*>{"roleCycles", &m.role_cycles},
        {"behaviourCycles", &m.behaviour_cycles},
        {"strikerBehaviourCycles", &m.striker_behaviour_cycles}}) {
    const json* counts = r.field(j, at, name);
    if (!counts || !decode_named_counts(r, *counts, at + "/" + name, *out)) return false;
  }
  const json* states = r.field(j, at, "roleCyclesByState");
  if (!states) return false;
  if (!states->is_object()) return r.fail(at + "/roleCyclesByState", "expected an object");
  for (auto it = states->begin(); it != states->end(); ++it)
    if (!decode_named_counts(r, *it, at + "/roleCyclesByState/" + it.key(), m.role_cycles_by_state[it.key()]))
      return false;
  return true;
}

bool decode(const json& j, EvalResult& result, Failure& failure) {
  Reader r(failure);
  EvalResult out;
  std::uint64_t version = 0;
  if (j.is_object() && !j.contains("formatVersion"))
    return r.fail("/formatVersion", "missing: a result of an older setplay eval (format 1); run it again");
  if (!r.count(j, "", "formatVersion", version)) return false;
  if (version != kResultFormatVersion)
    return r.fail("/formatVersion", "format " + std::to_string(version) + ", this program reads format " +
                                        std::to_string(kResultFormatVersion));
  std::uint64_t possession = 0;
  if (!r.count(j, "", "possessionSeconds", possession)) return false;
  if (possession > kMaxPossessionSeconds)
    return r.fail("/possessionSeconds", "expected at most " + std::to_string(kMaxPossessionSeconds));
  out.possession_seconds = static_cast<std::uint32_t>(possession);
  const json* measures = r.field(j, "", "measures");
  if (!measures) return false;
  if (!measures->is_boolean()) return r.fail("/measures", "expected true or false");
  out.measures = measures->get<bool>();
  if (!r.count(j, "", "trials", out.trials)) return false;
  if (j.contains("semantics")) {
    if (!r.text(j, "", "semantics", out.semantics)) return false;
    if (!exec::semantics_named(out.semantics)) return r.fail("/semantics", "expected thesis or fcportugal");
  }
  if (j.contains("shard")) {
    std::uint64_t index = 0, count = 0;
    if (!r.count(j["shard"], "/shard", "index", index) || !r.count(j["shard"], "/shard", "count", count)) return false;
    if (count == 0 || index >= count || count > 1'000'000) return r.fail("/shard", "expected 0 <= index < count");
    out.shard = {static_cast<std::uint32_t>(index), static_cast<std::uint32_t>(count)};
  }
  const json* plays = r.array(j, "", "plays");
  if (!plays) return false;
  for (std::size_t k = 0; k < plays->size(); ++k) {
    const json& p = (*plays)[k];
    const std::string at = "/plays/" + std::to_string(k);
    PlayResult play;
    if (!r.text(p, at, "file", play.file) || !r.text(p, at, "setplay", play.setplay) ||
        !r.text(p, at, "scenario", play.scenario) || !r.count(p, at, "seed", play.seed) ||
        !r.text(p, at, "field", play.field) ||
        !r.count(p, at, "trials", play.trials) || !r.count(p, at, "finished", play.finished) ||
        !r.count(p, at, "withGoal", play.with_goal))
      return false;
    if (p.contains("mirrored") && !r.count(p, at, "mirrored", play.mirrored)) return false;
    if (!decode_counts(r, p, at, "shots", kShotEnds, play.shots) ||
        !decode_counts(r, p, at, "result", kSetPieceResults, play.results))
      return false;
    if (out.measures) {
      const json* m = r.field(p, at, "measures");
      if (!m || !decode_measures(r, *m, at + "/measures", play.measures.emplace())) return false;
    }
    const json* failures = r.array(p, at, "failures");
    if (!failures) return false;
    for (std::size_t f = 0; f < failures->size(); ++f) {
      const std::string here = at + "/failures/" + std::to_string(f);
      FailureKey key;
      std::uint64_t n = 0, example = 0;
      if (!r.text((*failures)[f], here, "cause", key.cause) || !r.step((*failures)[f], here, "step", key.step) ||
          !r.text((*failures)[f], here, "detail", key.detail) || !r.count((*failures)[f], here, "trials", n) ||
          !r.count((*failures)[f], here, "exampleTrial", example))
        return false;
      play.failures[key] += n;
      play.example_trial[key] = example;
    }
    const json* funnel = r.field(p, at, "funnel");
    if (!funnel) return false;
    const json* reached = r.array(*funnel, at + "/funnel", "reached");
    const json* transitions = reached ? r.array(*funnel, at + "/funnel", "transitions") : nullptr;
    if (!transitions) return false;
    for (std::size_t f = 0; f < reached->size(); ++f) {
      const std::string here = at + "/funnel/reached/" + std::to_string(f);
      std::optional<std::uint32_t> step;
      std::uint64_t n = 0;
      if (!r.step((*reached)[f], here, "step", step) || !step || !r.count((*reached)[f], here, "trials", n))
        return step ? false : r.fail(here + "/step", "expected a step number");
      play.reached[*step] += n;
    }
    for (std::size_t f = 0; f < transitions->size(); ++f) {
      const std::string here = at + "/funnel/transitions/" + std::to_string(f);
      std::optional<std::uint32_t> step;
      TransitionKey key;
      std::uint64_t n = 0;
      if (!r.step((*transitions)[f], here, "step", step) || !r.text((*transitions)[f], here, "kind", key.kind) ||
          !r.step((*transitions)[f], here, "next", key.next) || !r.count((*transitions)[f], here, "trials", n))
        return false;
      if (!step) return r.fail(here + "/step", "expected a step number");
      key.step = *step;
      play.transitions[key] += n;
    }
    const json* heat = r.field(p, at, "failureCells");
    const json* cells = heat ? r.array(*heat, at + "/failureCells", "cells") : nullptr;
    if (!cells) return false;
    for (std::size_t f = 0; f < cells->size(); ++f) {
      const json& cell = (*cells)[f];
      if (!cell.is_array() || cell.size() != 3 || !cell[0].is_number_integer() || !cell[1].is_number_integer() ||
          !cell[2].is_number_unsigned() || std::abs(cell[0].get<std::int64_t>()) > 1000 ||
          std::abs(cell[1].get<std::int64_t>()) > 1000)
        return r.fail(at + "/failureCells/cells/" + std::to_string(f), "expected [column, row, trials]");
      play.failure_cells[{static_cast<std::int32_t>(cell[0].get<std::int64_t>()),
                          static_cast<std::int32_t>(cell[1].get<std::int64_t>())}] += cell[2].get<std::uint64_t>();
    }
    const json* cycles = r.field(p, at, "cyclesToFinish");
    const json* histogram = cycles ? r.array(*cycles, at + "/cyclesToFinish", "histogram") : nullptr;
    if (!histogram) return false;
    for (std::size_t f = 0; f < histogram->size(); ++f) {
      const json& pair = (*histogram)[f];
      if (!pair.is_array() || pair.size() != 2 || !pair[0].is_number_unsigned() || !pair[1].is_number_unsigned() ||
          pair[0].get<std::uint64_t>() > 0xffffffffULL)
        return r.fail(at + "/cyclesToFinish/histogram/" + std::to_string(f), "expected [cycles, trials]");
      play.cycles_to_finish[static_cast<std::uint32_t>(pair[0].get<std::uint64_t>())] += pair[1].get<std::uint64_t>();
    }
    out.plays.push_back(std::move(play));
  }
  result = std::move(out);
  return true;
}

}  // namespace

Result<EvalResult> decode_result(const json& j) {
  Failure failure;
  if (EvalResult result; decode(j, result, failure)) return result;
  return failure;
}

std::string format_table(const EvalResult& result) {
  // CAMBADA's set-piece tables (seed 000, Tables 9-12): set piece, occurrences, correct
  // executions and their share; then our interval, goals, speed and the chief failure.
  // Beside "correct" (the setplay's finish fired), what came of the set piece, and the shots.
  std::string out;
  char line[640];
  const auto ull = [](std::uint64_t v) { return static_cast<unsigned long long>(v); };
  const std::string kept = "kept " + std::to_string(result.possession_seconds) + " s";
  std::snprintf(line, sizeof line, "%-28s %11s %8s %9s %15s  %-32s  %s\n", "", "", "", "", "",
                "result of the set piece", "our shots");
  out += line;
  std::snprintf(line, sizeof line, "%-28s %11s %8s %9s %15s  %6s %9s %8s %6s  %5s %9s %5s  %15s  %s\n", "set piece",
                "occurrences", "correct", "% correct", "95 % interval", "goal", "on target", kept.c_str(), "lost",
                "shots", "on target", "saves", "cycles mean/p90", "most common failure");
  out += line;
  for (const PlayResult& play : result.plays) {
    const Interval interval = wilson_interval(play.finished, play.trials);
    const auto mean = mean_cycles(play);
    const auto p90 = p90_cycles(play);
    const auto common = most_common_failure(play);
    char cycles[48] = "-";
    if (mean && p90) std::snprintf(cycles, sizeof cycles, "%.1f/%u", *mean, *p90);
    const std::string range = percent(interval.low) + "-" + percent(interval.high);
    std::uint64_t shots = 0;
    for (const auto& [end, k] : play.shots) shots += k;
    // Unknown (rcssserver's trials): a dash in each column, not counts of 0.
    const bool known = results_known(play);
    const auto count = [&](std::uint64_t n) { return known ? std::to_string(n) : std::string("-"); };
    std::snprintf(line, sizeof line, "%-28s %11llu %8llu %9s %15s  %6s %9s %8s %6s  %5s %9s %5s  %15s  %s\n",
                  play.setplay.c_str(), ull(play.trials), ull(play.finished), percent(success_rate(play)).c_str(),
                  range.c_str(), count(trials_with_result(play, "goal")).c_str(),
                  count(trials_with_result(play, "shotOnTarget")).c_str(), count(trials_with_result(play, "kept")).c_str(),
                  count(trials_with_result(play, "lost")).c_str(), count(shots).c_str(),
                  count(shots_on_target(play)).c_str(), count(shots_of(play, "saved")).c_str(), cycles,
                  common ? describe(*common).c_str() : "-");
    out += line;
  }
  for (const PlayResult& play : result.plays) {
    out += "\n" + play.setplay + " (" + play.file + ", scenario " + play.scenario + ", seed " +
           std::to_string(play.seed) + ")\n";
    if (result.semantics != "thesis")
      out += "  semantics " + result.semantics + "; the mirrored copy ran in " + std::to_string(play.mirrored) +
             " of " + std::to_string(play.trials) + " trials\n";
    out += "  outcome by cause:\n";
    auto row = [&](const std::string& what, std::uint64_t n, std::optional<std::uint64_t> example) {
      const double share = play.trials ? static_cast<double>(n) / static_cast<double>(play.trials) : 0;
      std::snprintf(line, sizeof line, "    %-44s %9llu %6s %%", what.c_str(), static_cast<unsigned long long>(n),
                    percent(share).c_str());
      out += line;
      if (example) out += "  e.g. trial " + std::to_string(*example);
      out += "\n";
    };
    row("finished", play.finished, std::nullopt);
    for (const auto& [key, n] : play.failures)
      row(describe(key), n, play.example_trial.count(key) ? std::optional(play.example_trial.at(key)) : std::nullopt);
    if (!results_known(play)) {
      out += "  result of the set piece and our shots: not judged by these trials (rcssserver's: docs/rcss.md)\n";
    } else {
      out += "  result of the set piece (the first that holds):\n";
      row("goal", trials_with_result(play, "goal"), std::nullopt);
      row("shot on target (saved)", trials_with_result(play, "shotOnTarget"), std::nullopt);
      row("possession kept for " + std::to_string(result.possession_seconds) + " s", trials_with_result(play, "kept"),
          std::nullopt);
      row("lost", trials_with_result(play, "lost"), std::nullopt);
      out += "  our shots:";
      for (std::string_view end : kShotEnds) out += " " + std::string(end) + " " + std::to_string(shots_of(play, end));
      out += "\n";
    }
    if (play.measures) {
      std::string text = preview::measures_text(*play.measures);
      out += "  ";
      for (std::size_t k = 0; k < text.size(); ++k) {
        out += text[k];
        if (text[k] == '\n' && k + 1 < text.size()) out += text[k + 1] == '\n' ? "" : "  ";
      }
    }
    out += "  step funnel:\n";
    for (const auto& [step, n] : play.reached) {
      std::snprintf(line, sizeof line, "    step %-5u reached %9llu\n", step, static_cast<unsigned long long>(n));
      out += line;
      for (const auto& [key, taken] : play.transitions) {
        if (key.step != step) continue;
        const std::string what = key.kind + (key.next ? " " + std::to_string(*key.next) : std::string());
        std::snprintf(line, sizeof line, "      %-20s %9llu\n", what.c_str(), static_cast<unsigned long long>(taken));
        out += line;
      }
    }
  }
  if (result.shard)
    out += "\n(shard " + std::to_string(result.shard->first) + "/" + std::to_string(result.shard->second) +
           ": a partial result; `setplay eval merge` sums the shards)\n";
  return out;
}

std::string format_table_side_by_side(const EvalResult& a, const EvalResult& b) {
  std::string out;
  char line[640];
  const std::string ha = "% correct " + a.semantics, hb = "% correct " + b.semantics;
  std::snprintf(line, sizeof line, "%-28s %8s %22s %22s  %-40s  %s\n", "set piece", "trials", ha.c_str(), hb.c_str(),
                ("most common failure, " + a.semantics).c_str(), ("most common failure, " + b.semantics).c_str());
  out += line;
  for (std::size_t k = 0; k < a.plays.size() && k < b.plays.size(); ++k) {
    const PlayResult& pa = a.plays[k];
    const PlayResult& pb = b.plays[k];
    auto cell = [](const PlayResult& play) {
      const Interval interval = wilson_interval(play.finished, play.trials);
      return percent(success_rate(play)) + " (" + percent(interval.low) + "-" + percent(interval.high) + ")";
    };
    auto failure = [](const PlayResult& play) {
      const auto common = most_common_failure(play);
      return common ? describe(*common) : std::string("-");
    };
    std::snprintf(line, sizeof line, "%-28s %8llu %22s %22s  %-40s  %s\n", pa.setplay.c_str(),
                  static_cast<unsigned long long>(pa.trials), cell(pa).c_str(), cell(pb).c_str(), failure(pa).c_str(),
                  failure(pb).c_str());
    out += line;
  }
  for (const EvalResult* r : {&a, &b})
    for (const PlayResult& play : r->plays)
      if (play.mirrored > 0)
        out += "(" + r->semantics + ": " + play.setplay + " ran its mirrored copy in " + std::to_string(play.mirrored) +
               " of " + std::to_string(play.trials) + " trials)\n";
  return out;
}

nlohmann::json to_json_side_by_side(const EvalResult& a, const EvalResult& b) {
  return json{{a.semantics, to_json(a)}, {b.semantics, to_json(b)}};
}

std::string format_csv_side_by_side(const EvalResult& a, const EvalResult& b) {
  std::string out;
  for (const EvalResult* r : {&a, &b}) {
    const std::string csv = format_csv(*r);
    std::size_t at = 0;
    bool header = true;
    while (at < csv.size()) {
      const std::size_t end = csv.find('\n', at);
      const std::string row = csv.substr(at, end - at);
      if (header && r == &a) out += "semantics," + row + "\n";
      else if (!header) out += r->semantics + "," + row + "\n";
      header = false;
      at = end == std::string::npos ? csv.size() : end + 1;
    }
  }
  return out;
}

std::string format_csv(const EvalResult& result) {
  auto quoted = [](const std::string& text) {
    std::string q = "\"";
    for (char c : text) q += c == '"' ? std::string("\"\"") : std::string(1, c);
    return q + "\"";
  };
  std::string out = "file,setplay,scenario,seed,trials,finished,success_rate,interval_low,interval_high,with_goal,"
                    "mean_cycles,p90_cycles,most_common_failure,result_goal,result_shot_on_target,result_kept,"
                    "result_lost,shots,shots_on_target,saves\n";
  for (const PlayResult& play : result.plays) {
    const Interval interval = wilson_interval(play.finished, play.trials);
    const auto mean = mean_cycles(play);
    const auto p90 = p90_cycles(play);
    const auto common = most_common_failure(play);
    char numbers[256];
    std::snprintf(numbers, sizeof numbers, "%llu,%llu,%llu,%.6f,%.6f,%.6f,%llu,",
                  static_cast<unsigned long long>(play.seed), static_cast<unsigned long long>(play.trials),
                  static_cast<unsigned long long>(play.finished), success_rate(play), interval.low, interval.high,
                  static_cast<unsigned long long>(play.with_goal));
    out += quoted(play.file) + "," + quoted(play.setplay) + "," + quoted(play.scenario) + "," + numbers;
    if (mean) {
      char m[32];
      std::snprintf(m, sizeof m, "%.3f", *mean);
      out += m;
    }
    out += ",";
    if (p90) out += std::to_string(*p90);
    std::uint64_t shots = 0;
    for (const auto& [end, k] : play.shots) shots += k;
    out += "," + quoted(common ? describe(*common) : "");
    for (std::uint64_t v : {trials_with_result(play, "goal"), trials_with_result(play, "shotOnTarget"),
                            trials_with_result(play, "kept"), trials_with_result(play, "lost"), shots,
                            shots_on_target(play), shots_of(play, "saved")})
      out += "," + std::to_string(v);
    out += "\n";
  }
  return out;
}

}  // namespace setplay::eval
