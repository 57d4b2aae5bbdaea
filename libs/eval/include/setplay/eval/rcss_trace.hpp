// A real trial as the preview's trace (docs/rcss.md, "A real trial in the preview
// player"): rcssserver's game log (.rcg) turned into frames, our players' setplay logs
// into events, the trial's result into the summary. The browser's player, `setplay
// preview --engine rcssserver` and `setplay render --trace` read it as they read a
// preview's.
#pragma once

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/preview/preview.hpp"
#include "setplay/eval/rcss.hpp"
#include "setplay/support/result.hpp"

namespace setplay::eval::rcss {

struct RcgPlayer {
  char side = 'l';  // l | r
  std::uint32_t unum = 0;
  bool goalie = false;
  Vec2 position, velocity;
  double body_deg = 0;
};

// One `(show ...)` of the log: one cycle of the server.
struct RcgFrame {
  int time = 0;
  Vec2 ball, ball_velocity;
  std::vector<RcgPlayer> players;
};

struct RcgPlayMode {
  std::size_t frame = 0;  // it holds from this frame on
  std::string mode;       // rcss's name: corner_kick_l, play_on, goal_l, ...
};

struct RcgScore {
  std::size_t frame = 0;
  int left = 0, right = 0;
};

struct RcgGame {
  int version = 0;  // 4, 5 or 6 (ULG4..ULG6)
  std::vector<RcgFrame> frames;
  std::vector<RcgPlayMode> play_modes;
  std::vector<RcgScore> scores;
};

// The bounds a log is read within (a 6,000-cycle game is about 30 MB and 6,000 frames).
constexpr std::size_t kMaxRcgBytes = std::size_t{256} << 20;
constexpr std::size_t kMaxRcgFrames = 72'000;

// Reads a text game log, versions 4 to 6 (rcssserver 19 writes 6). A Failure's message
// is "NAME:LINE:COL: what", or names the bound that was passed.
Result<RcgGame> read_rcg(std::string_view text, std::string_view name);
Result<RcgGame> read_rcg_file(const std::filesystem::path& path);

// A trial folder as `--keep` leaves it (trial.rcg, roster.json, events.jsonl,
// result.json) as trace records: header, then per cycle its events and its frame, then
// the summary. Numbers are the scenario's, as in the preview; the team messages' texts
// are as they were said, in rcss's numbers.
Result<std::vector<preview::TraceRecord>> trial_trace(const std::filesystem::path& trial_dir);

// Runs trial `trial` of the case for real and gives its trace; `result` is its
// TrialResult (as eval counts it) whatever happens. The folder goes unless
// `options.keep_rcg` asks to keep it.
Result<std::vector<preview::TraceRecord>> run_trial_trace(const Options& options, const EvalCase& c,
                                                          std::uint64_t seed, std::uint64_t trial,
                                                          TrialResult& result);

}  // namespace setplay::eval::rcss
