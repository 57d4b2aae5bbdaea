// The preview as the terminal plays it: the engine's typed trace records (docs/preview.md)
// read once into frames and readable events, then shown at a chosen speed. All trace
// reading of the terminal editor is here.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "setplay/preview/preview.hpp"
#include "setplay/core/model.hpp"

namespace setplay::tui {

struct PreviewPlayerState {
  Team team = Team::our;
  std::uint32_t number = 0;
  std::string role;  // empty for players without a role
  Vec2 position;
  std::string team_role;  // under a strategy: striker, supporter, goalie, ... (docs/formations.md)
};

struct PreviewFrame {
  std::uint32_t cycle = 0;
  Vec2 ball;
  std::vector<PreviewPlayerState> players;
  std::optional<std::uint32_t> step;  // the step being executed
  std::uint32_t lead = 0;
  std::string play_mode;
};

struct PreviewEvent {
  std::uint32_t cycle = 0;
  std::string text;  // "message <0 1> from player 10", "pass by player 10 to player 7"
  bool message = false;  // a team message
};

struct PreviewRun {
  std::string header;  // "simpleCorner on rcss2d, seed 1, roles cornerP=10 ..."
  std::vector<PreviewFrame> frames;
  std::vector<PreviewEvent> events;
  std::string outcome;  // "finished (step 2 finished) after 44 cycles"; empty: none
  // The cycle the setplay ended at; under a strategy the frames go on after it.
  std::uint32_t outcome_cycle = 0;
  double cycle_seconds = 0.1;
  std::string error;  // the run could not be made
};

// Runs the engine with frames on, exactly as `setplay preview` does for the same
// setplay, scenario and options.
PreviewRun record_preview(const Setplay& setplay, const preview::Scenario& scenario,
                          const preview::PreviewOptions& options = {});

}  // namespace setplay::tui
