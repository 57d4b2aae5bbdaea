// An evaluation's result as JSON (and back), as a table and as CSV.
#include <cstdio>
#include <cstdlib>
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

}  // namespace

json to_json(const EvalResult& result) {
  json out;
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

bool decode(const json& j, EvalResult& result, Failure& failure) {
  Reader r(failure);
  EvalResult out;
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
  std::string out;
  char line[512];
  std::snprintf(line, sizeof line, "%-28s %11s %8s %9s %15s %6s %15s  %s\n", "set piece", "occurrences", "correct",
                "% correct", "95 % interval", "goals", "cycles mean/p90", "most common failure");
  out += line;
  for (const PlayResult& play : result.plays) {
    const Interval interval = wilson_interval(play.finished, play.trials);
    const auto mean = mean_cycles(play);
    const auto p90 = p90_cycles(play);
    const auto common = most_common_failure(play);
    char cycles[48] = "-";
    if (mean && p90) std::snprintf(cycles, sizeof cycles, "%.1f/%u", *mean, *p90);
    const std::string range = percent(interval.low) + "-" + percent(interval.high);
    std::snprintf(line, sizeof line, "%-28s %11llu %8llu %9s %15s %6llu %15s  %s\n", play.setplay.c_str(),
                  static_cast<unsigned long long>(play.trials), static_cast<unsigned long long>(play.finished),
                  percent(success_rate(play)).c_str(), range.c_str(), static_cast<unsigned long long>(play.with_goal),
                  cycles, common ? describe(*common).c_str() : "-");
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
                    "mean_cycles,p90_cycles,most_common_failure\n";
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
    out += "," + quoted(common ? describe(*common) : "") + "\n";
  }
  return out;
}

}  // namespace setplay::eval
