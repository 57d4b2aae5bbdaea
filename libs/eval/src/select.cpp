// Judging a setplay's step-0 condition on a scenario's world, or on features alone.
#include "setplay/eval/select.hpp"

#include <algorithm>

#include "ball_only_places.hpp"
#include "setplay/exec/executor.hpp"
#include "setplay/core/geometry.hpp"
#include "setplay/core/resolve.hpp"

namespace setplay::eval {
namespace {

const Step* step_zero(const Setplay& setplay) {
  for (const Step& step : setplay.steps)
    if (step.id == 0) return &step;
  return nullptr;
}

// The scenario at cycle 0, as a robot's world model would give it.
class ScenarioWorld final : public exec::WorldView {
 public:
  ScenarioWorld(const preview::Scenario& scenario, const FieldProfile& profile) : scenario_(scenario), profile_(profile) {
    for (const auto& p : scenario.our_players) players_.push_back({Team::our, p.number, {p.x, p.y}, {}});
    for (const auto& p : scenario.opponents) players_.push_back({Team::opp, p.number, {p.x, p.y}, {}});
    double best = profile.kickable_distance;
    for (const auto& p : players_) {
      const double d = distance(p.position, scenario.ball);
      if (d <= best) best = d, owner_ = exec::PlayerId{p.team, p.number};
    }
  }
  const FieldProfile& profile() const override { return profile_; }
  Vec2 ball() const override { return scenario_.ball; }
  Vec2 ball_velocity() const override { return {}; }
  std::span<const exec::PlayerState> players() const override { return players_; }
  std::optional<exec::PlayerId> ball_owner() const override { return owner_; }
  std::string_view play_mode() const override {
    return scenario_.play_mode.empty() ? std::string_view("play_on") : std::string_view(scenario_.play_mode);
  }
  std::uint32_t time() const override { return 0; }
  exec::Score score() const override { return {scenario_.our_goals, scenario_.opp_goals}; }
  const ParameterValue* parameter(std::string_view name) const override {
    const auto it = scenario_.parameters.find(std::string(name));
    return it == scenario_.parameters.end() ? nullptr : &it->second;
  }

 private:
  const preview::Scenario& scenario_;
  const FieldProfile& profile_;
  std::vector<exec::PlayerState> players_;
  std::optional<exec::PlayerId> owner_;
};

std::string report_text(const exec::ConditionReport& report) {
  std::string text = report.name + " = " + (report.value ? "true" : "false");
  if (report.operands.empty()) return text;
  text += " (";
  for (std::size_t i = 0; i < report.operands.size(); ++i) text += (i ? ", " : "") + report_text(report.operands[i]);
  return text + ")";
}

// Three values: true, false, or nullopt (not judged without players).
std::optional<bool> judge(const Condition& c, const BallOnlyPlaces& places, const Features& situation,
                          std::vector<std::string>& unjudged) {
  switch (c.kind) {
    case ConditionKind::true_: return true;
    case ConditionKind::false_: return false;
    case ConditionKind::playm: return c.play_mode == situation.game_mode;
    case ConditionKind::bpos:
      if (!c.region) return std::nullopt;
      return contains(resolve_region(**c.region, places), places.ball_position(), places.field().kickable_distance);
    case ConditionKind::not_: {
      if (c.operands.empty()) return std::nullopt;
      const auto value = judge(c.operands.front(), places, situation, unjudged);
      return value ? std::optional<bool>(!*value) : std::nullopt;
    }
    case ConditionKind::and_:
    case ConditionKind::or_: {
      const bool is_and = c.kind == ConditionKind::and_;
      bool unknown = false;
      for (const Condition& operand : c.operands) {
        const auto value = judge(operand, places, situation, unjudged);
        if (!value) unknown = true;
        else if (*value != is_and) return !is_and;  // a false in an and, a true in an or
      }
      return unknown ? std::nullopt : std::optional<bool>(is_and);
    }
    default:
      unjudged.push_back(c.name.empty() ? std::string(condition_shape(c.kind).name) : c.name);
      return std::nullopt;
  }
}

}  // namespace

Applicability applies_in_scenario(const Setplay& setplay, const preview::Scenario& scenario,
                                  exec::SemanticsKind semantics) {
  const FieldProfile* profile = find_profile(scenario.profile);
  if (!profile) return {false, true, "unknown field profile " + scenario.profile};
  const Step* zero = step_zero(setplay);
  if (!zero) return {false, true, "no step 0"};
  const ScenarioWorld world(scenario, *profile);
  exec::SelectionOptions options;
  options.goalkeeper = scenario.goalkeeper;
  const exec::Semantics& row = exec::semantics_of(semantics);
  const auto staffed = exec::select_participants(setplay, world, options);
  if (!staffed) return {false, true, "cannot be staffed: " + staffed.error().message};
  exec::RoleTable roles = *staffed;
  // The starter's own staffing where the semantics has one (the ball owner's).
  if (auto found = exec::starts(setplay, world, options, row); found && !found->empty())
    roles = std::move(found->front().roles);
  if (!zero->condition) return {true, true, "step 0 has no condition"};
  exec::ConditionReport report;
  const bool holds = exec::Situation(world, roles, row).evaluate(*zero->condition, &report);
  return {holds, true, "step 0: " + report_text(report)};
}

Applicability applies_in_situation(const Setplay& setplay, const FieldProfile& profile, const Features& situation) {
  const Step* zero = step_zero(setplay);
  if (!zero) return {false, true, "no step 0"};
  if (!zero->condition) return {true, true, "step 0 has no condition"};
  const auto ball = band_centre(profile, situation);
  if (!ball) return {false, true, "unknown bands"};
  std::vector<std::string> unjudged;
  const auto value = judge(*zero->condition, BallOnlyPlaces(profile, *ball), situation, unjudged);
  if (value) return {*value, true, std::string("step 0's condition is ") + (*value ? "true" : "false") + " there"};
  std::string names;
  for (const auto& name : unjudged) names += (names.empty() ? "" : ", ") + name;
  return {false, false, "step 0's condition cannot be judged without players (" + names + " not judged)"};
}

}  // namespace setplay::eval
