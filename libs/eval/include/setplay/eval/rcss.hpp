// Real trials: `setplay eval --engine rcssserver` (docs/rcss.md, "Real trials"). Each
// trial starts an rcssserver in synch mode on loopback ports of its own, our players
// (setplay-helios-player, playing the case's setplay) and helios-base opponents, and
// a trainer on the coach port that sets the scenario; the outcome comes from what the
// server and our players' logs tell. Plain POSIX and UDP: no librcsc here.
#pragma once

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json_fwd.hpp>

#include "setplay/eval/eval.hpp"
#include "setplay/support/result.hpp"

namespace setplay::eval::rcss {

struct Stack {
  std::filesystem::path server;    // rcssserver
  std::filesystem::path player;    // our setplay-helios-player
  std::filesystem::path opponent;  // helios-base's sample_player
  std::filesystem::path helios_bin;  // its folder: player.conf, formations-dt/
};

// The programs, from SETPLAY_RCSS_PREFIX (else ~/.cache/setplay-rcss: what
// tools/scripts/setup-rcss.sh builds; its rcss.env), and our player at `player` (empty: none
// needed); a Failure saying what is missing and how to get it.
Result<Stack> find_stack(const std::filesystem::path& player);

struct Options {
  Stack stack;
  std::filesystem::path work_dir;         // a folder per trial under it (removed unless kept)
  std::optional<std::filesystem::path> keep_rcg;  // copy each trial's .rcg (and logs) here
  std::uint16_t first_port = 0;           // 0: the first free triple from 20000 up
  std::uint32_t max_cycles = 300;         // a trial's cycles at most (also the scenario's timeLimit)
  double connect_seconds = 20;            // for the server and every client to be up
  double cycle_seconds = 5;               // for one cycle of the server (synch mode)
  const std::atomic<bool>* cancel = nullptr;
  // Our players' case base (--cbr of setplay-helios-player): read to choose the play and
  // updated with the try when it ends, as in a game. One trial at a time writes it.
  std::optional<std::filesystem::path> cbr_file;
};

// One real trial of the case (trial i of base seed `seed`, on worker `worker`'s ports).
// Any failure to run it (a process that dies, a wait that times out) is an `error`
// trial whose detail names its log.
TrialResult run_trial(const Options& options, const EvalCase& c, std::uint64_t seed, std::uint64_t trial,
                      std::uint32_t worker);

// One trial's result as a line of JSON: trial, outcome, cycles, ourGoals, and for a
// failure its cause, step and detail (also the trial folder's result.json).
nlohmann::json trial_json(const TrialResult& result);

// Where helios-base's players 1..11 (1 its goalie) stand for the ball held at each point of
// a grid, at our free kick and in play: measured in one rcssserver with helios-base alone
// (docs/calibration.md, "helios-base's places"). {"version", "grid": {"x", "y"},
// "setPiece" and "playOn": [x index][y index][unum - 1] = [x, y] or null (at the ball)}.
struct PlacesGrid {
  std::vector<double> x, y;
  std::uint32_t max_settle_cycles = 60;  // at each point, for the players to stand still
  std::uint32_t repeats = 1;  // walks forwards and backwards through the grid, averaged
};
Result<nlohmann::json> measure_helios_places(const Options& options, const PlacesGrid& grid);

// A new, empty work folder for trials: $TMPDIR/setplay-rcss-XXXXXX (else /tmp).
Result<std::filesystem::path> make_work_folder();

// Stops every process that real trials started and that still runs (SIGTERM, then
// SIGKILL), by PID; for a signal handler's caller (not async-signal-safe itself).
void stop_all();

}  // namespace setplay::eval::rcss
