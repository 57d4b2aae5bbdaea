// The team's view for the skills and the tests: conditions, points and regions are
// setplay::exec's and core's (one implementation), seen through the initiator's staffing.
#include "simulation.hpp"

namespace setplay::preview {

double Simulation::resolve_number(const Number& number) { return setplay::resolve_number(number, situation()); }
Vec2 Simulation::resolve_point(const Point& point) { return setplay::resolve_point(point, situation()); }
Shape Simulation::resolve_region(const Region& region) { return setplay::resolve_region(region, situation()); }

std::vector<Agent*> Simulation::resolve_players(const std::vector<PlayerRef>& refs) {
  std::vector<Agent*> result;
  for (const exec::PlayerState* state : situation().resolve_players(refs))
    result.push_back(&agents_[static_cast<std::size_t>(state - states_.data())]);
  return result;
}

double Simulation::pass_speed(double distance, std::string_view type) const {
  return situation().pass_speed(distance, type);
}
bool Simulation::lane_free(Vec2 from, Vec2 to, double speed, bool to_receiver) const {
  return situation().lane_free(from, to, speed, to_receiver);
}
std::optional<Vec2> Simulation::open_goal_point(Vec2 from) const { return situation().open_goal_point(from); }
double Simulation::offside_line_x() const { return situation().offside_line_x(); }

bool Simulation::evaluate(const Condition& condition, ConditionReport* report) {
  std::vector<std::string> unsupported;
  const bool value = situation().evaluate(condition, report, &unsupported);
  for (const std::string& name : unsupported) report_unsupported(name);
  return value;
}

void Simulation::report_unsupported(const std::string& name) {
  if (std::find(unsupported_conditions_.begin(), unsupported_conditions_.end(), name) !=
      unsupported_conditions_.end())
    return;
  unsupported_conditions_.push_back(name);
  TraceEvent e = event("unsupported_condition");
  e.condition_name = name;
  emit(e);
}

}  // namespace setplay::preview
