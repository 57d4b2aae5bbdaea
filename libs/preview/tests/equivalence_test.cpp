// At zero loss and zero delay the preview with one executor per robot gives the results
// the single, omniscient step machine gave before issue 10: the same header, events,
// frames (hashed) and summary, on every library play in each of its scenarios, in the
// default scenario and with the greedy assignment. The golden file was recorded from the
// engine before the change (SETPLAY_RECORD_GOLDEN=FILE writes it anew). Fields and event
// kinds added since (beliefs, message_sent/heard/lost) are left out of the comparison, and
// so is the play after the setplay (frames and events after the summary's cycle): the
// default scenario has the profile's default strategy since, under which a preview goes
// on to the time limit (docs/preview.md), while the setplay itself runs as before. The
// end's text is the one thing issue 22 changed on purpose (the thesis' `<s> -1` became
// libsetplay's `-1 1` / `-1 -1`, docs/engine.md): both read as "end" here. Issue 25
// re-recorded the file on purpose: a shot plays on to its end (the goal kick's goal, 3 s
// and more after the kick) and, with no free lane, aims at the least covered point of the
// goal mouth, not at its centre (the frames of the msl plays that shoot so).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "setplay/preview/preview.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::preview {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;

const fs::path library_dir = fs::path(SETPLAY_SOURCE_DIR) / "setplays";
const fs::path golden_path = fs::path(SETPLAY_SOURCE_DIR) / "libs/preview/tests/golden/equivalence.jsonl";

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// The trace as it was before issue 10: these keys and event kinds only.
json project(const json& line) {
  static const std::set<std::string> old_events = {
      "message", "step_entered", "transition_fired", "pass", "shot", "clear", "play_mode", "goal",
      "ball_out", "tackle", "abort", "unsupported_action", "unsupported_condition", "htype",
      "no_receiver", "nothing_to_mark"};
  auto keep = [](const json& object, std::initializer_list<const char*> keys) {
    json out = json::object();
    for (const char* key : keys)
      if (object.contains(key)) out[key] = object[key];
    return out;
  };
  const std::string type = line.value("type", "");
  if (type == "frame") {
    json out = keep(line, {"type", "cycle", "ball", "step", "lead", "playMode"});
    out["players"] = json::array();
    for (const json& player : line["players"])
      out["players"].push_back(keep(player, {"team", "number", "role", "x", "y", "heading"}));
    return out;
  }
  if (type == "event") {
    if (!old_events.count(line.value("event", ""))) return json();
    if (line.value("event", "") != "abort") return line;
    json out = line;  // later additions to the abort event: its cause and the ball (setplay eval)
    for (const char* key : {"kind", "x", "y"}) out.erase(key);
    return out;
  }
  if (type == "summary")
    return keep(line, {"type", "outcome", "reason", "cycles", "steps_visited", "roles", "messages"});
  if (type == "header")
    return keep(line, {"type", "profile", "setplay", "setplayId", "roles", "field", "cycleSeconds",
                       "playerRadius", "ballRadius", "seed", "assignment", "playMode", "timeLimit"});
  return json();
}

std::uint64_t fnv1a(std::uint64_t hash, const std::string& text) {
  for (unsigned char c : text) {
    hash ^= c;
    hash *= 1099511628211ull;
  }
  return hash;
}

// The end message, whichever form: "end" (the golden file has the thesis' `<s> -1`).
void same_end_form(json& record) {
  auto end = [](json& text) {
    const std::string t = text.get<std::string>();
    if (t == "-1 1" || t == "-1 -1" || (t.ends_with(" -1") && t.find_first_not_of("0123456789") == t.size() - 3))
      text = "end";
  };
  if (record.contains("summary") && record["summary"].contains("messages"))
    for (json& text : record["summary"]["messages"]) end(text);
  for (json& event : record["events"])
    if (event["event"] == "message") end(event["text"]);
}

struct Case {
  std::string name;  // "thesis_corner.blocked", "thesis_corner.default", ...
  std::string setplay_file;
  std::string scenario_file;  // empty: the default scenario
  Assignment assignment = Assignment::optimal;
};

std::vector<Case> library_cases() {
  std::vector<std::string> plays;
  for (const auto& entry : fs::directory_iterator(library_dir))
    if (entry.path().extension() == ".setplay") plays.push_back(entry.path().stem().string());
  std::sort(plays.begin(), plays.end());
  std::vector<Case> cases;
  for (const std::string& play : plays) {
    std::vector<std::string> scenarios;
    for (const auto& entry : fs::directory_iterator(library_dir)) {
      const std::string file = entry.path().filename().string();
      if (file.rfind(play + ".", 0) == 0 && file.size() > 14 && file.ends_with(".scenario.json"))
        scenarios.push_back(file);
    }
    std::sort(scenarios.begin(), scenarios.end());
    for (const std::string& scenario : scenarios)
      cases.push_back({scenario.substr(0, scenario.size() - 14), play + ".setplay", scenario});
    cases.push_back({play + ".default", play + ".setplay", ""});
    cases.push_back({play + ".greedy", play + ".setplay", play + ".scenario.json", Assignment::greedy});
  }
  return cases;
}

// `after_frames`: the frames after the setplay's end (play under a strategy).
json run_case(const Case& c, std::size_t* after_frames = nullptr) {
  ParseResult parsed = parse(read_text(library_dir / c.setplay_file));
  EXPECT_FALSE(parsed.document.setplays.empty()) << c.setplay_file;
  if (parsed.document.setplays.empty()) return json();
  const Setplay& setplay = parsed.document.setplays.front();
  Scenario scenario;
  if (c.scenario_file.empty()) {
    // The default scenario on the profile of the play's own scenario.
    const Result<Scenario> own =
        parse_scenario(read_text(library_dir / (c.setplay_file.substr(0, c.setplay_file.size() - 8) + ".scenario.json")));
    scenario = default_scenario(setplay, *find_profile(own ? own->profile : Scenario{}.profile));
  } else {
    Result<Scenario> decoded = parse_scenario(read_text(library_dir / c.scenario_file));
    EXPECT_TRUE(decoded) << describe(decoded.error());
    if (decoded) scenario = std::move(decoded).value();
  }
  PreviewOptions options;
  options.assignment = c.assignment;
  json record = {{"case", c.name}, {"events", json::array()}};
  std::vector<json> frames, events;
  const PreviewSummary summary = run_preview(setplay, scenario, options, [&](const std::string& text) {
    const json projected = project(json::parse(text));
    if (projected.is_null()) return true;
    const std::string type = projected["type"];
    if (type == "frame") frames.push_back(projected);
    else if (type == "event") events.push_back(projected);
    else record[type] = projected;
    return true;
  });
  // The setplay's part: up to the cycle it ended at.
  std::uint64_t frames_hash = 14695981039346656037ull;
  std::size_t frame_count = 0;
  for (const json& frame : frames) {
    if (frame["cycle"].get<std::uint32_t>() > summary.cycles) break;
    frames_hash = fnv1a(frames_hash, frame.dump() + "\n");
    ++frame_count;
  }
  if (after_frames) *after_frames = frames.size() - frame_count;
  for (const json& event : events)
    if (event["cycle"].get<std::uint32_t>() <= summary.cycles) record["events"].push_back(event);
  std::ostringstream hex;
  hex << std::hex << frames_hash;
  record["frames"] = {{"count", frame_count}, {"fnv1a", hex.str()}};
  return record;
}

TEST(Equivalence, ZeroLossZeroDelayGivesTheSingleStepMachineResultsOnTheLibrary) {
  const std::vector<Case> cases = library_cases();
  ASSERT_GE(cases.size(), 27u);
  if (const char* record_to = std::getenv("SETPLAY_RECORD_GOLDEN")) {
    std::ofstream out(record_to, std::ios::binary);
    for (const Case& c : cases) out << run_case(c).dump() << '\n';
    GTEST_SKIP() << "recorded " << cases.size() << " cases to " << record_to;
  }
  std::ifstream in(golden_path);
  ASSERT_TRUE(in.good()) << golden_path;
  std::vector<json> golden;
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) golden.push_back(json::parse(line));
  ASSERT_EQ(golden.size(), cases.size()) << "the library changed: record the golden file anew";
  for (std::size_t i = 0; i < cases.size(); ++i) {
    std::size_t played_on = 0;
    json now = run_case(cases[i], &played_on);
    same_end_form(golden[i]);
    same_end_form(now);
    // The library's scenarios name no strategy: the run ends with the setplay. The default
    // scenario's strategy plays on to the time limit (600 cycles, one frame each).
    if (cases[i].scenario_file.empty())
      EXPECT_EQ(played_on + now["frames"]["count"].get<std::size_t>(), 601u) << cases[i].name;
    else
      EXPECT_EQ(played_on, 0u) << cases[i].name;
    ASSERT_EQ(golden[i]["case"], now["case"]);
    EXPECT_EQ(golden[i]["header"], now["header"]) << cases[i].name;
    EXPECT_EQ(golden[i]["summary"], now["summary"]) << cases[i].name;
    const json& before = golden[i]["events"];
    const json& after = now["events"];
    for (std::size_t e = 0; e < std::max(before.size(), after.size()); ++e) {
      const json a = e < before.size() ? before[e] : json(), b = e < after.size() ? after[e] : json();
      if (a != b) {
        ADD_FAILURE() << cases[i].name << ": event " << e << " was\n  " << a.dump() << "\nis\n  " << b.dump();
        break;
      }
    }
    EXPECT_EQ(golden[i]["frames"], now["frames"]) << cases[i].name;
  }
}

}  // namespace
}  // namespace setplay::preview
