// The FC Portugal library's case base for setplay selection (`cbr.conf`, one case a
// line), the situation features a case is filed under, and the ranking `setplay select`
// makes from it (docs/eval.md, "Selection from a case base").
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "setplay/support/result.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::eval {

// Where the ball is, the play mode and the opponent: what a case is filed under.
struct Features {
  std::string transverse;    // leftwing | middle | rightwing (across the field)
  std::string longitudinal;  // our_back | our_middle | our_front | their_front | their_middle | their_back
  std::string radial;        // near | mid | far (from the centre of their goal)
  std::string game_mode;     // a play mode of core's table
  std::string adversary;     // the opponent's name; "any" when unknown
  bool operator==(const Features&) const = default;
};

// The bands of a ball position on a profile's field (the bands are named regions of the
// profile; docs/eval.md gives their bounds).
Features features_at(const FieldProfile& profile, Vec2 ball, std::string_view play_mode, std::string_view adversary);
// The centre of the transverse and longitudinal bands (for --situation).
std::optional<Vec2> band_centre(const FieldProfile& profile, const Features& features);
// Checks each band name: a Failure says which is unknown and what it may be.
Result<void> check_features(const Features& features);

struct Case {
  std::string setplay_name;
  Features features;
  std::uint64_t num_tries = 0, num_fail = 0, num_tries_this_game = 0, num_fail_this_game = 0;
  bool operator==(const Case&) const = default;
};

// A case base as read: each line a case or blank; lines not changed print as they were.
struct CaseBase {
  struct Line {
    std::optional<Case> value;  // none: a blank line
    std::string text;           // as read (without the newline); empty once changed
  };
  std::vector<Line> lines;
};

// A file's cases; a Failure's `where` is "LINE:COL" (1-based), so that a caller writes
// "FILE:LINE:COL: error: MESSAGE".
Result<CaseBase> parse_case_base(std::string_view text);
std::string print_case(const Case& c);  // the library's order of fields
std::string print_case_base(const CaseBase& base);

// Adds `tries` trials with `fails` failures to the case of (setplay, features), made if
// there is none. The "this game" counters are the game's business and stay.
void record_trials(CaseBase& base, const std::string& setplay_name, const Features& features, std::uint64_t tries,
                   std::uint64_t fails);

// The ranking (docs/eval.md): the cases in the same play mode weigh by how many of the
// other features match; the estimate is (successes + 1) / (tries + 2) over them, and the
// score adds an exploration term for plays tried little.
// A play's record in a situation (docs/eval.md, "Ranking"). `estimate` is its success
// rate, in [0, 1] (Laplace: ½ untried); `low`-`high` the 95 % Wilson interval of the
// weighted record ([0, 1] untried); `bonus` the exploration term. By default plays rank
// by `low`, what the record shows for sure, so an untried play comes after a proven
// one; with exploration (`select --explore`) by `score` = estimate + bonus (UCB1).
struct Ranking {
  std::string setplay_name;
  double score = 0, estimate = 0, bonus = 0;
  double low = 0, high = 1;
  double tries = 0, successes = 0;  // weighted
  std::vector<std::string> reasons;
};
inline constexpr double kExploration = 0.5;
// The key the plays are ordered by, highest first.
inline double ranking_key(const Ranking& r, bool explore) { return explore ? r.score : r.low; }
Ranking rank_setplay(const CaseBase& base, const std::string& setplay_name, const Features& situation,
                     double total_tries);
// The weighted tries of a play in a situation (the exploration term's N sums them).
double weighted_tries(const CaseBase& base, const std::string& setplay_name, const Features& situation);

}  // namespace setplay::eval
