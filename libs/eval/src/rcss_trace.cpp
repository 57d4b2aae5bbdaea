#include "setplay/eval/rcss_trace.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include <nlohmann/json.hpp>

#include "setplay/eval/eval.hpp"
#include "setplay/support/files.hpp"
#include "setplay/core/vocabulary.hpp"
#include "rcss_modes.hpp"
#include "sexpr.hpp"

namespace setplay::eval::rcss {
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

Failure at(std::string_view name, std::size_t line, std::size_t column, const std::string& what) {
  return Failure{std::string(name) + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + what,
                 std::string(name)};
}

// `((b) x y vx vy)`: the ball; `((l 3) type state x y vx vy body neck ...)`: a player.
bool read_object(const Node& object, RcgFrame& frame) {
  if (!object.is_list || object.list.empty() || !object.list[0].is_list || object.list[0].list.empty()) return true;
  const Node& name = object.list[0];
  const std::string& head = name.list[0].atom;
  if (head == "b") {
    if (object.list.size() < 5) return false;
    frame.ball = {number(object.list[1]), number(object.list[2])};
    frame.ball_velocity = {number(object.list[3]), number(object.list[4])};
    return true;
  }
  if ((head == "l" || head == "r") && name.list.size() >= 2) {
    if (object.list.size() < 8) return false;
    RcgPlayer p;
    p.side = head[0];
    const double unum = number(name.list[1]);
    if (!(unum >= 1 && unum <= 11)) return false;
    p.unum = static_cast<std::uint32_t>(unum);
    // The state: 0 is a slot no client holds (the log lists all 22); bit 0x8 the goalie's.
    const unsigned long state = std::strtoul(object.list[2].atom.c_str(), nullptr, 0);
    if (state == 0) return true;
    p.goalie = (state & 0x8u) != 0;
    p.position = {number(object.list[3]), number(object.list[4])};
    p.velocity = {number(object.list[5]), number(object.list[6])};
    p.body_deg = number(object.list[7]);
    frame.players.push_back(p);
  }
  return true;  // (pm N), (tm ...) and what a later version adds: not needed here
}

}  // namespace

Result<RcgGame> read_rcg(std::string_view text, std::string_view name) {
  if (text.size() > kMaxRcgBytes)
    return Failure{std::string(name) + ": " + std::to_string(text.size()) + " bytes, more than the " +
                       std::to_string(kMaxRcgBytes) + " a game log may have",
                   std::string(name)};
  RcgGame game;
  std::size_t line_number = 0, begin = 0;
  bool saw_header = false;
  while (begin < text.size()) {
    std::size_t end = text.find('\n', begin);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(begin, end - begin);
    begin = end + 1;
    ++line_number;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    if (!saw_header) {
      if (line.size() >= 4 && line.substr(0, 3) == "ULG" && line[3] >= '4' && line[3] <= '6') {
        game.version = line[3] - '0';
        saw_header = true;
        continue;
      }
      if (line.front() == '[' || line.front() == '{')
        return at(name, line_number, 1, "a JSON game log: run rcssserver with server::game_log_version=6");
      if (line.substr(0, 3) == "ULG")
        return at(name, line_number, 4, "game log version " + std::string(line.substr(3)) + ": versions 4 to 6 are read");
      return at(name, line_number, 1, "not a text game log of rcssserver (it starts with ULG4, ULG5 or ULG6)");
    }
    std::size_t i = 0;
    Node node;
    if (!parse_node(line, i, node) || !node.is_list || node.list.empty())
      return at(name, line_number, std::min(i, line.size()) + 1, "not an s-expression");
    const std::string& head = node.list[0].atom;
    if (head == "show") {
      if (game.frames.size() >= kMaxRcgFrames)
        return at(name, line_number, 1, "more than " + std::to_string(kMaxRcgFrames) + " cycles");
      RcgFrame frame;
      if (node.list.size() < 2) return at(name, line_number, 1, "a show without its time");
      frame.time = static_cast<int>(number(node.list[1]));
      for (std::size_t k = 2; k < node.list.size(); ++k)
        if (!read_object(node.list[k], frame)) return at(name, line_number, 1, "a ball or player with too few numbers");
      game.frames.push_back(std::move(frame));
    } else if (head == "playmode" && node.list.size() >= 3) {
      game.play_modes.push_back({game.frames.size(), node.list[2].atom});
    } else if (head == "team" && node.list.size() >= 6) {
      game.scores.push_back(
          {game.frames.size(), static_cast<int>(number(node.list[4])), static_cast<int>(number(node.list[5]))});
    }
    // server_param, player_param, player_type, msg, draw: nothing the frames need.
  }
  if (!saw_header) return Failure{std::string(name) + ": empty, not a game log", std::string(name)};
  return game;
}

Result<RcgGame> read_rcg_file(const fs::path& path) {
  SETPLAY_TRY(text, support::read_file(path, kMaxRcgBytes));
  return read_rcg(text, path.string());
}

namespace {

Result<std::vector<preview::TraceRecord>> read_trial(const fs::path& dir);

}  // namespace

Result<std::vector<preview::TraceRecord>> trial_trace(const fs::path& dir) {
  try {
    return read_trial(dir);
  } catch (const json::exception& e) {
    // A field of the wrong type in one of the folder's files (value() throws).
    return Failure{dir.string() + ": a file of the trial folder has a field of the wrong kind: " + e.what(),
                   dir.string()};
  }
}

namespace {

Result<std::vector<preview::TraceRecord>> read_trial(const fs::path& dir) {
  auto roster_text = support::read_file(dir / "roster.json", 1 << 20);
  if (!roster_text)
    return Failure{roster_text.error().message + " (a trial folder of `setplay eval --engine rcssserver --keep`)",
                   dir.string()};
  const json roster = json::parse(*roster_text, nullptr, false);
  if (!roster.is_object() || roster.value("version", 0) != 1 || !roster.contains("ours") || !roster["ours"].is_array() ||
      !roster.contains("theirs") || !roster["theirs"].is_array())
    return Failure{(dir / "roster.json").string() + ": not a trial's roster (version 1)", dir.string()};
  SETPLAY_TRY(game, read_rcg_file(dir / "trial.rcg"));
  const auto result_text = support::read_file(dir / "result.json", 1 << 20);
  const json result = result_text ? json::parse(*result_text, nullptr, false) : json();
  if (!result.is_object()) return Failure{(dir / "result.json").string() + ": not a trial's result", dir.string()};

  // rcss numbers (1..11, in the order of connection) to the scenario's, each side.
  std::vector<std::uint32_t> ours, theirs;
  for (const json& n : roster["ours"]) ours.push_back(n.is_number_unsigned() ? n.get<std::uint32_t>() : 0);
  for (const json& n : roster["theirs"]) theirs.push_back(n.is_number_unsigned() ? n.get<std::uint32_t>() : 0);
  // (A number past the roster is no player of the trial's: 0.)
  auto our_number = [&](std::uint32_t unum) { return unum >= 1 && unum <= ours.size() ? ours[unum - 1] : 0u; };
  auto their_number = [&](std::uint32_t unum) { return unum >= 1 && unum <= theirs.size() ? theirs[unum - 1] : 0u; };

  // Our players' setplay log lines, by the trial cycle the trial read them in.
  std::vector<json> logged;
  std::uint32_t last_cycle = 0;
  {
    SETPLAY_TRY(text, support::read_file(dir / "events.jsonl", std::size_t{64} << 20));
    std::string_view rest = text;
    while (!rest.empty()) {
      const std::size_t end = std::min(rest.find('\n'), rest.size());
      json e = json::parse(rest.substr(0, end), nullptr, false);
      rest.remove_prefix(std::min(end + 1, rest.size()));
      if (!e.is_object()) continue;
      const auto cycle = e.value("trialCycle", 0u);
      if (e.value("event", "") == "end") last_cycle = cycle;
      else logged.push_back(std::move(e));
    }
  }

  const FieldProfile& profile = *find_profile("rcss2d");
  preview::TraceHeader header;
  header.engine = "rcssserver";
  preview::set_field(header, profile);
  header.setplay = roster.value("setplay", "");
  if (roster.contains("setplayId") && roster["setplayId"].is_number_unsigned())
    header.setplay_id = roster["setplayId"].get<std::uint32_t>();
  header.seed = static_cast<std::uint64_t>(roster.value("seed", std::int64_t{0}));
  header.trial = roster.value("trial", std::uint64_t{0});
  header.assignment = "helios";  // our players staff the play themselves (docs/rcss.md)
  header.play_mode = roster.value("playMode", "");
  header.time_limit = roster.value("timeLimit", 0u);
  for (const json& e : logged)
    if (e.value("event", "") == "started" && e.contains("roles") && e["roles"].is_object()) {
      for (const auto& [role, n] : e["roles"].items())
        if (n.is_number_unsigned()) header.roles.emplace_back(role, our_number(n.get<std::uint32_t>()));
      break;
    }
  std::map<std::uint32_t, std::string> role_of;
  for (const auto& [role, n] : header.roles) role_of[n] = role;

  // Frame 0 is the first show at the trial's start time; a cycle a show after it.
  const int start_time = roster.value("startTime", 0);
  std::size_t first = 0;
  while (first < game.frames.size() && game.frames[first].time < start_time) ++first;
  if (first == game.frames.size())
    return Failure{(dir / "trial.rcg").string() + ": no cycle at or after the trial's start (time " +
                       std::to_string(start_time) + ")",
                   dir.string()};
  const std::size_t frames = std::min<std::size_t>(game.frames.size() - first, std::size_t{last_cycle} + 1);

  std::vector<preview::TraceRecord> records;
  records.emplace_back(header);
  preview::PreviewSummary summary;
  summary.roles = header.roles;
  std::optional<std::uint32_t> step;
  std::uint32_t lead = 0;
  std::size_t next_event = 0, next_mode = 0, next_score = 0;
  std::string mode = header.play_mode;
  int goals_l = 0, goals_r = 0;
  while (next_mode < game.play_modes.size() && game.play_modes[next_mode].frame <= first)
    mode = core_mode(game.play_modes[next_mode++].mode);
  while (next_score < game.scores.size() && game.scores[next_score].frame <= first)
    goals_l = game.scores[next_score].left, goals_r = game.scores[next_score].right, ++next_score;
  for (std::size_t k = 0; k < frames; ++k) {
    const auto cycle = static_cast<std::uint32_t>(k);
    const std::size_t index = first + k;
    // The players' events of this cycle, in our numbers and the preview's names.
    for (; next_event < logged.size() && logged[next_event].value("trialCycle", 0u) <= cycle; ++next_event) {
      const json& e = logged[next_event];
      const std::string kind = e.value("event", "");
      preview::TraceEvent ev;
      ev.cycle = cycle;
      ev.player = our_number(e.value("player", 0u));
      if (kind == "step") {
        ev.event = preview::TraceEventKind::step_entered;
        ev.step = e.value("step", 0u);
        ev.lead = our_number(e.value("lead", 0u));
        step = ev.step, lead = *ev.lead;
        if (summary.steps_visited.empty() || summary.steps_visited.back() != *ev.step)
          if (std::find(summary.steps_visited.begin(), summary.steps_visited.end(), *ev.step) ==
              summary.steps_visited.end())
            summary.steps_visited.push_back(*ev.step);
      } else if (kind == "transition") {
        ev.event = preview::TraceEventKind::transition_fired;
        ev.step = e.value("step", 0u);
        ev.kind = e.value("kind", "nextStep");
        if (e.contains("next") && e["next"].is_number_unsigned()) ev.next_step = e["next"].get<std::uint32_t>();
      } else if (kind == "sent" || kind == "resent") {
        ev.event = kind == "sent" ? preview::TraceEventKind::message : preview::TraceEventKind::message_resent;
        ev.text = e.value("text", "");
        ev.sender = ev.player;
        ev.player.reset();
        if (kind == "sent" && std::find(summary.messages.begin(), summary.messages.end(), *ev.text) == summary.messages.end())
          summary.messages.push_back(*ev.text);
      } else if (kind == "heard") {
        ev.event = preview::TraceEventKind::message_heard;
        ev.text = e.value("text", "");
        ev.sender = our_number(e.value("sender", 0u));
      } else if (kind == "started" || kind == "finished" || kind == "aborted" || kind == "not_started" ||
                 kind == "unsupported_action" || kind == "unsupported_condition") {
        ev.event = *preview::parse_trace_event(kind);  // the names above are the table's
        if (e.contains("step") && e["step"].is_number_unsigned()) ev.step = e["step"].get<std::uint32_t>();
        if (kind == "aborted") ev.reason = e.value("cause", "");
        if (kind == "not_started") ev.reason = e.value("why", "");
        if (e.contains("text") && e["text"].is_string()) ev.text = e["text"].get<std::string>();
      } else {
        continue;  // air, said, mode, ignored: the player's own bookkeeping
      }
      records.emplace_back(std::move(ev));
    }
    for (; next_mode < game.play_modes.size() && game.play_modes[next_mode].frame <= index; ++next_mode) {
      mode = core_mode(game.play_modes[next_mode].mode);
      preview::TraceEvent ev;
      ev.cycle = cycle;
      ev.event = preview::TraceEventKind::play_mode;
      ev.play_mode = mode;
      records.emplace_back(std::move(ev));
    }
    for (; next_score < game.scores.size() && game.scores[next_score].frame <= index; ++next_score) {
      const RcgScore& s = game.scores[next_score];
      if (s.left != goals_l || s.right != goals_r) {
        preview::TraceEvent ev;
        ev.cycle = cycle;
        ev.event = preview::TraceEventKind::goal;
        ev.team = s.left > goals_l ? "our" : "opp";
        ev.our_goals = s.left;
        ev.opp_goals = s.right;
        records.emplace_back(std::move(ev));
      }
      goals_l = s.left, goals_r = s.right;
    }
    const RcgFrame& f = game.frames[index];
    preview::TraceFrame frame;
    frame.cycle = cycle;
    frame.ball = f.ball;
    frame.ball_velocity = f.ball_velocity;
    frame.step = step;
    frame.lead = lead;
    frame.play_mode = mode;
    for (const RcgPlayer& p : f.players) {
      preview::TracePlayer player;
      const bool our = p.side == 'l';
      player.team = our ? Team::our : Team::opp;
      player.number = our ? our_number(p.unum) : their_number(p.unum);
      if (!player.number) continue;
      if (our)
        if (auto r = role_of.find(player.number); r != role_of.end()) player.role = r->second;
      player.position = p.position;
      player.heading_deg = p.body_deg;  // both from +x in the same axes (ours are rcss's)
      frame.players.push_back(std::move(player));
    }
    records.emplace_back(std::move(frame));
  }

  const std::string outcome = result.value("outcome", "error");
  summary.outcome = preview::kOutcomeNames.parse(outcome).value_or(preview::Outcome::error);
  summary.cycles = result.value("cycles", 0u);
  summary.reason = "rcssserver: " + outcome;
  if (result.contains("cause")) {
    summary.reason += " (" + result.value("cause", "");
    if (const std::string detail = result.value("detail", ""); !detail.empty()) summary.reason += ": " + detail;
    summary.reason += ")";
  }
  records.emplace_back(std::move(summary));
  return records;
}

}  // namespace

Result<std::vector<preview::TraceRecord>> run_trial_trace(const Options& options, const EvalCase& c,
                                                          std::uint64_t seed, std::uint64_t trial,
                                                          TrialResult& result) {
  Options kept = options;
  const bool user_keeps = options.keep_rcg.has_value();
  if (!user_keeps) kept.keep_rcg = options.work_dir / ("trace-" + std::to_string(trial));
  result = run_trial(kept, c, seed, trial, 0);
  const fs::path dir = *kept.keep_rcg / ("trial-" + std::to_string(trial));
  auto records = trial_trace(dir);
  // An error trial's folder stays: its detail names the log in it.
  if (!user_keeps && result.outcome != preview::Outcome::error) {
    std::error_code ec;
    fs::remove_all(*kept.keep_rcg, ec);
  }
  if (!records && result.outcome == preview::Outcome::error && result.failure)
    return Failure{"the trial did not run: " + result.failure->detail, records.error().where};
  return records;
}

}  // namespace setplay::eval::rcss
