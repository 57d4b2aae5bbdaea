// Placeholder until the engine lands: keeps the target linkable for its users.
#include "preview_sim/preview.hpp"

namespace setplay::preview {

std::string_view behaviour_name(OpponentBehaviour behaviour) {
  switch (behaviour) {
    case OpponentBehaviour::static_: return "static";
    case OpponentBehaviour::mark_nearest: return "mark_nearest";
    case OpponentBehaviour::press_ball: return "press_ball";
    case OpponentBehaviour::keeper: return "keeper";
  }
  return "static";
}

std::string_view outcome_name(Outcome outcome) {
  switch (outcome) {
    case Outcome::finished: return "finished";
    case Outcome::aborted: return "aborted";
    case Outcome::timeout: return "timeout";
    case Outcome::error: return "error";
  }
  return "error";
}

bool parse_scenario(std::string_view, Scenario&, std::string& error) {
  error = "scenario parsing is not implemented yet";
  return false;
}
std::string scenario_to_json(const Scenario&) { return "{}"; }
Scenario default_scenario(const Setplay&, const FieldProfile& profile) {
  Scenario scenario;
  scenario.profile = std::string(profile.name);
  return scenario;
}

PreviewSummary run_preview(const Setplay&, const Scenario&, const PreviewOptions&,
                           const TraceSink&) {
  PreviewSummary summary;
  summary.reason = "the preview engine is not implemented yet";
  return summary;
}

}  // namespace setplay::preview
