// Shared by the preview tests: setplays from text, runs that collect their trace.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "setplay/preview/preview.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::preview::support {

// The scenario `json_text` decodes to; a test failure (and the default scenario) if none.
inline Scenario decoded_scenario(std::string_view json_text) {
  Result<Scenario> decoded = parse_scenario(json_text);
  if (!decoded) {
    ADD_FAILURE() << describe(decoded.error());
    return {};
  }
  return std::move(decoded).value();
}

inline Setplay parse_one(const std::string& text) {
  ParseResult result = parse(text);
  for (const Diagnostic& d : result.diagnostics)
    if (d.severity == Severity::error) ADD_FAILURE() << d.code << ": " << d.message;
  if (result.document.setplays.empty()) {
    ADD_FAILURE() << "no setplay in the text";
    return {};
  }
  return result.document.setplays.front();
}

// The thesis' corner kick (seed 001, Fig. 4.7), with (list ...) around the last directive.
inline const char* thesis_corner() {
  return R"((setplay :name simpleCorner :id 0
 :players (list (playerRole :roleName cornerP) (playerRole :roleName receiver) (playerRole :roleName shooter))
 :steps (seq
  (step :id 0 :waitTime 15 :abortTime 70
   :participants (list (at cornerP (pt :x 52 :y 34)) (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
   :condition (playm ck_our) :leadPlayer cornerP
   :transitions (list (nextStep :id 1 :condition (canPassPl :from cornerP :to receiver)
     :directives (list (do :players cornerP :actions (bto :players receiver))
                       (do :players receiver :actions (intercept))))))
  (step :id 1 :waitTime 5 :abortTime 70
   :participants (list (at cornerP (pt :x 52 :y 34)) (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
   :condition (and (bowner :players receiver) (playm play_on)) :leadPlayer receiver
   :transitions (list (nextStep :id 2 :condition (canPassPl :from receiver :to shooter)
     :directives (list (do :players receiver :actions (bto :players shooter))
                       (do :players shooter :actions (intercept))))))
  (step :id 2 :abortTime 70
   :participants (list (at cornerP (pt :x 52 :y 34)) (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
   :condition (and (bowner :players shooter) (playm play_on)) :leadPlayer shooter
   :transitions (list (finish :condition (canShoot :players shooter)
     :directives (list (do :players shooter :actions (shoot))))))))
)";
}

struct Trace {
  PreviewSummary summary;
  std::vector<std::string> lines;
  std::vector<nlohmann::json> events(const std::string& name = "") const {
    std::vector<nlohmann::json> out;
    for (const std::string& line : lines) {
      nlohmann::json j = nlohmann::json::parse(line);
      if (j["type"] == "event" && (name.empty() || j["event"] == name)) out.push_back(j);
    }
    return out;
  }
  std::string text() const {
    std::string all;
    for (const std::string& line : lines) all += line + "\n";
    return all;
  }
};

inline Trace run(const Setplay& setplay, const Scenario& scenario, PreviewOptions options = {}) {
  Trace result;
  result.summary = run_preview(setplay, scenario, options, [&](const std::string& line) {
    result.lines.push_back(line);
    return true;
  });
  return result;
}

}  // namespace setplay::preview::support

#include <memory>

#include "simulation.hpp"

namespace setplay::preview::support {

// A setplay around one directive's action or one transition's condition, for pulling
// model nodes out of text.
inline Action action_of(const std::string& text) {
  const Setplay s = parse_one("(setplay :name t :players (list (playerRole :roleName r)) :steps (seq (step :id 0 "
                              ":leadPlayer r :transitions (list (finish :directives (list (do :players r :actions " +
                              text + ")))))))");
  if (s.steps.empty() || s.steps[0].transitions.empty() || s.steps[0].transitions[0].directives.empty()) return {};
  return s.steps[0].transitions[0].directives[0].actions.at(0);
}

inline Condition condition_of(const std::string& text) {
  const Setplay s = parse_one("(setplay :name t :players (list (playerRole :roleName r)) :steps (seq (step :id 0 "
                              ":leadPlayer r :transitions (list (finish :condition " + text + ")))))");
  if (s.steps.empty() || s.steps[0].transitions.empty() || !s.steps[0].transitions[0].condition) return {};
  return *s.steps[0].transitions[0].condition;
}

// A world with the scenario's players and no setplay steps to drive them: tests give
// actions to players and advance the world cycle by cycle.
class Harness {
 public:
  explicit Harness(Scenario scenario, std::string setplay_text = "(setplay :name t :steps (seq (step :id 0)))")
      : setplay_(parse_one(setplay_text)), scenario_(std::move(scenario)) {
    sim_ = std::make_unique<Simulation>(setplay_, scenario_, *find_profile(scenario_.profile), PreviewOptions{},
                                        [this](const std::string& line) {
                                          lines.push_back(line);
                                          return true;
                                        });
    const auto ready = sim_->setup();
    EXPECT_TRUE(ready) << ready.error().message;
  }
  Simulation& sim() { return *sim_; }
  Agent& our(std::uint32_t number) { return *sim_->find_agent(Team::our, number); }
  Agent& opp(std::uint32_t number) { return *sim_->find_agent(Team::opp, number); }
  void give(std::uint32_t number, const std::string& action_text) {
    sim_->give_actions(our(number), {action_of(action_text)});
  }
  void advance(int cycles) {
    for (int i = 0; i < cycles; ++i) sim_->advance();
  }
  bool holds(const std::string& condition_text) { return sim_->evaluate(condition_of(condition_text)); }
  int count_events(const std::string& name) const {
    int n = 0;
    for (const std::string& line : lines)
      if (line.find("\"event\":\"" + name + "\"") != std::string::npos) ++n;
    return n;
  }
  std::vector<std::string> lines;

 private:
  Setplay setplay_;
  Scenario scenario_;
  std::unique_ptr<Simulation> sim_;
};

inline Scenario scenario_with(std::vector<ScenarioPlayer> ours, std::vector<ScenarioOpponent> opponents = {},
                              Vec2 ball = {0, 0}) {
  Scenario s;
  s.our_players = std::move(ours);
  s.opponents = std::move(opponents);
  s.ball = ball;
  return s;
}

}  // namespace setplay::preview::support
