// Shared by the preview tests: setplays from text, runs that collect their trace.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "preview_sim/preview.hpp"
#include "setplay/setplay.hpp"

namespace setplay::preview::support {

inline Setplay parse_one(const std::string& text) {
  ParseResult result = parse(text);
  for (const Diagnostic& d : result.diagnostics) ADD_FAILURE() << d.code << ": " << d.message;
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
