#include "setplay/tui/preview_player.hpp"

#include <nlohmann/json.hpp>

namespace setplay::tui {
namespace {

Vec2 read_vec(const nlohmann::json& object) {
  return {object.value("x", 0.0), object.value("y", 0.0)};
}

std::string describe_event(const nlohmann::json& line) {
  const std::string event = line.value("event", "");
  std::string out;
  if (event == "message") return "message <" + line.value("text", "") + "> from " + std::to_string(line.value("sender", 0));
  if (event == "step_entered")
    return "entered step " + std::to_string(line.value("step", 0)) + ", lead " + std::to_string(line.value("lead", 0));
  if (event == "transition_fired") {
    out = "step " + std::to_string(line.value("step", 0)) + " fired " + line.value("kind", "");
    if (line.contains("nextStep") && line["nextStep"].is_number()) out += " " + std::to_string(line["nextStep"].get<int>());
    if (line.contains("condition") && line["condition"].is_object())
      out += " (" + line["condition"].value("cond", "") + ")";
    return out;
  }
  if (event == "pass" || event == "shot" || event == "clear" || event == "kick") {
    out = event + " by " + std::to_string(line.value("player", 0));
    if (line.contains("to") && line["to"].is_number()) out += " to " + std::to_string(line["to"].get<int>());
    else if (line.contains("target") && line["target"].is_string()) out += " to " + line["target"].get<std::string>();
    return out;
  }
  if (event == "shot_ended") return "shot ended: " + line.value("kind", "");
  if (event == "abort") return "abort: " + line.value("reason", "");
  if (event == "goal") return "goal " + line.value("team", "") + " " + std::to_string(line.value("our_goals", 0)) + ":" +
                              std::to_string(line.value("opp_goals", 0));
  if (event == "play_mode") return "play mode " + line.value("playMode", "");
  if (event == "role_changed")  // under a strategy (docs/formations.md)
    return line.value("team", "") + " " + std::to_string(line.value("player", 0)) + " is " + line.value("kind", "");
  out = event;
  for (auto it = line.begin(); it != line.end(); ++it)
    if (it.key() != "type" && it.key() != "cycle" && it.key() != "event") out += " " + it.key() + "=" + it.value().dump();
  return out;
}

}  // namespace

PreviewRun record_preview(const Setplay& setplay, const preview::Scenario& scenario,
                          const preview::PreviewOptions& options) {
  PreviewRun run;
  preview::PreviewOptions with_frames = options;
  with_frames.frames = true;
  const preview::PreviewSummary summary =
      preview::run_preview(setplay, scenario, with_frames, [&](const std::string& text) {
        const auto line = nlohmann::json::parse(text, nullptr, false);
        if (line.is_discarded()) return true;
        const std::string type = line.value("type", "");
        if (type == "header") {
          run.cycle_seconds = line.value("cycleSeconds", 0.1);
          run.header = line.value("setplay", "") + " on " + line.value("profile", "") + ", seed " +
                       std::to_string(line.value("seed", 0)) + ", roles";
          if (line.contains("roles") && line["roles"].is_object())
            for (auto it = line["roles"].begin(); it != line["roles"].end(); ++it)
              run.header += " " + it.key() + "=" + std::to_string(it.value().get<int>());
        } else if (type == "frame") {
          PreviewFrame frame;
          frame.cycle = line.value("cycle", 0u);
          if (line.contains("ball")) frame.ball = read_vec(line["ball"]);
          for (const auto& player : line.value("players", nlohmann::json::array())) {
            PreviewPlayerState state;
            state.team = player.value("team", "our") == "our" ? Team::our : Team::opp;
            state.number = player.value("number", 0u);
            if (player.contains("role") && player["role"].is_string()) state.role = player["role"];
            state.position = read_vec(player);
            if (player.contains("teamRole") && player["teamRole"].is_string()) state.team_role = player["teamRole"];
            frame.players.push_back(std::move(state));
          }
          if (line.contains("step") && line["step"].is_number()) frame.step = line["step"].get<std::uint32_t>();
          frame.lead = line.value("lead", 0u);
          frame.play_mode = line.value("playMode", "");
          run.frames.push_back(std::move(frame));
        } else if (type == "event") {
          // Each robot's belief, and the hearings and re-sends of the team channel, are per
          // robot and per cycle: the log keeps the team's events and the messages sent.
          const auto kind = preview::parse_trace_event(line.value("event", ""));
          if (kind && preview::is_robot_detail(*kind)) return true;
          run.events.push_back({line.value("cycle", 0u), describe_event(line), line.value("event", "") == "message"});
        }
        return true;
      });
  if (summary.outcome == preview::Outcome::error) run.error = summary.reason;
  run.outcome = std::string(preview::outcome_name(summary.outcome)) + " (" + summary.reason + ") after " +
                std::to_string(summary.cycles) + " cycles";
  run.outcome_cycle = summary.cycles;
  return run;
}

}  // namespace setplay::tui
