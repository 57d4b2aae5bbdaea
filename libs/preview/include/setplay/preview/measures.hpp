// CAMBADA's coordination measures (seed 000, section 6, Tables 5-8) taken from a preview
// trace (docs/formations.md): our field robots' time in each role,
// overall and per game-state class, time in each behaviour overall and as striker, role
// and positioning changes per minute, the striker inconsistency (two robots that both
// believe they are striker) and the mean distance of supporters to their targets.
#pragma once

#include <cstdint>
#include <map>
#include <string>

#include "setplay/preview/preview.hpp"

namespace setplay::preview {

struct Measures {
  double cycle_seconds = 0;
  std::uint64_t cycles = 0;        // frames seen
  std::uint64_t robot_cycles = 0;  // field robots of ours with a role, summed over frames
  std::map<std::string, std::uint64_t> role_cycles;  // role -> robot-cycles
  // "openPlay", "setPieceFor", "setPieceAgainst" -> role -> robot-cycles
  std::map<std::string, std::map<std::string, std::uint64_t>> role_cycles_by_state;
  std::map<std::string, std::uint64_t> behaviour_cycles, striker_behaviour_cycles;
  std::uint64_t role_changes = 0, positioning_changes = 0;
  std::uint64_t inconsistent_cycles = 0;  // two or more robots of ours striker at once
  // Integers (millimetres), so that sums over trials are the same in any order.
  std::uint64_t target_distance_mm = 0;   // supporters' distance to their targets
  std::uint64_t target_samples = 0;
  // Table 8: our field robot nearest the ball (frames with one), and the frames in which
  // one of ours has the ball at its body (CAMBADA's "engaged" in the grabber). The ball
  // is always seen in the preview, so "visible" is 100 % and not counted.
  std::uint64_t ball_distance_mm = 0;
  std::uint64_t ball_samples = 0, engaged_cycles = 0;
  void add(const Measures& other);  // another run's (setplay eval's trials)
};

// Feeds on trace records one by one (a record sink can call it as the run goes).
class MeasuresCollector {
 public:
  void add(const TraceRecord& record);
  const Measures& measures() const { return measures_; }

 private:
  Measures measures_;
  std::map<std::uint32_t, std::string> last_role_, last_positioning_;
  double ball_reach_ = 0;  // player + ball radius + 5 cm: the ball at a robot's body
};

// The paper's tables, as text (percentages of robot time, per minute figures) and JSON.
std::string measures_text(const Measures& measures);
std::string measures_json(const Measures& measures);

}  // namespace setplay::preview
