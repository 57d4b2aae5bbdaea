// setplay eval's statistics, trials, determinism and shards, and its two semantics.
#include <gtest/gtest.h>

#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "setplay/eval/cases.hpp"
#include "setplay/eval/eval.hpp"
#include "setplay/eval/select.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::eval {
namespace {

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

struct Loaded {
  Document document;
  ScenarioFile scenario;
};

Loaded load(const std::string& setplay_file, const std::string& scenario_file) {
  Loaded loaded;
  ParseResult parsed = parse(read(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + setplay_file));
  EXPECT_FALSE(has_errors(parsed.diagnostics));
  loaded.document = std::move(parsed.document);
  Result<ScenarioFile> scenario = parse_scenario_file(read(std::string(SETPLAY_SOURCE_DIR) + "/setplays/" + scenario_file));
  EXPECT_TRUE(scenario) << describe(scenario.error());
  if (scenario) loaded.scenario = std::move(*scenario);
  return loaded;
}

EvalCase case_of(const Loaded& loaded, const std::string& name = "thesis") {
  EvalCase c;
  c.file = name;
  c.scenario_name = name;
  c.setplay = &loaded.document.setplays.front();
  c.scenario = loaded.scenario.scenario;
  c.variations = loaded.scenario.variations;
  return c;
}

// The shards K of N = order.size(), in that order, each through JSON as shards travel
// between machines.
std::vector<EvalResult> shards_through_json(const EvalCase& c, EvalOptions options, std::vector<std::uint32_t> order) {
  std::vector<EvalResult> shards;
  for (std::uint32_t k : order) {
    options.shard_index = k;
    options.shard_count = static_cast<std::uint32_t>(order.size());
    const auto part = evaluate({c}, options);
    EXPECT_TRUE(part);
    if (!part) return shards;
    const Result<EvalResult> decoded = decode_result(nlohmann::json::parse(to_json(*part).dump()));
    EXPECT_TRUE(decoded) << describe(decoded.error());
    if (decoded) shards.push_back(*decoded);
  }
  return shards;
}

TEST(Wilson, MatchesNewcombesPublishedIntervals) {
  // Newcombe (1998), Statistics in Medicine 17, Table I, method 3 (score, no correction).
  const Interval a = wilson_interval(81, 263);
  EXPECT_NEAR(a.low, 0.2553, 5e-5);
  EXPECT_NEAR(a.high, 0.3662, 5e-5);
  const Interval b = wilson_interval(15, 148);
  EXPECT_NEAR(b.low, 0.0624, 5e-5);
  EXPECT_NEAR(b.high, 0.1605, 5e-5);
  const Interval c = wilson_interval(0, 10);
  EXPECT_EQ(c.low, 0);
  EXPECT_NEAR(c.high, 0.2775, 5e-5);
  const Interval d = wilson_interval(10, 10);
  EXPECT_NEAR(d.low, 0.7225, 5e-5);
  EXPECT_EQ(d.high, 1);
  const Interval none = wilson_interval(0, 0);
  EXPECT_EQ(none.low, 0);
  EXPECT_EQ(none.high, 1);
}

TEST(Variations, DecodingNamesTheFieldByPointer) {
  auto error_of = [](const char* text) {
    const Result<Variations> v = decode_variations(nlohmann::json::parse(text));
    EXPECT_FALSE(v) << text;
    return v ? std::string() : describe(v.error());
  };
  EXPECT_EQ(error_of(R"({"ourJiter": 1})").substr(0, 22), "/variations/ourJiter: ");
  EXPECT_EQ(error_of(R"({"ourJitter": -1})"), "/variations/ourJitter: expected a number from 0 to 10");
  EXPECT_EQ(error_of(R"({"behaviourMix": {"static": 0.5}})").substr(0, 25), "/variations/behaviourMix:");
  EXPECT_EQ(error_of(R"({"extraDefenders": {"count": 2}})"),
            "/variations/extraDefenders/region: missing (where to place them, core's region form)");
  EXPECT_NE(error_of(R"({"extraDefenders": {"count": 2, "region": {"region": "nowhere"}}})").find(
                "/variations/extraDefenders/region"),
            std::string::npos);
  EXPECT_EQ(error_of(R"({"reactionDelayCycles": 1.5})"),
            "/variations/reactionDelayCycles: expected an integer from 0 to 1000");
}

TEST(Variations, EachTrialIsReproducibleAndTrialsDiffer) {
  const Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  Variations v;
  v.our_jitter = 0.5;
  v.opponent_jitter = 0.5;
  v.behaviour_mix = BehaviourMix{0, 0, 1, 0};
  const preview::Scenario a = trial_scenario(loaded.scenario.scenario, v, 7, 3);
  const preview::Scenario b = trial_scenario(loaded.scenario.scenario, v, 7, 3);
  const preview::Scenario c = trial_scenario(loaded.scenario.scenario, v, 7, 4);
  EXPECT_EQ(preview::scenario_to_json(a), preview::scenario_to_json(b));
  EXPECT_NE(preview::scenario_to_json(a), preview::scenario_to_json(c));
  EXPECT_NE(a.our_players.front().x, loaded.scenario.scenario.our_players.front().x);
  for (const auto& opponent : a.opponents) {
    if (opponent.behaviour != preview::OpponentBehaviour::keeper) {
      EXPECT_EQ(opponent.behaviour, preview::OpponentBehaviour::press_ball);
    }
  }
  EXPECT_EQ(trial_scenario(loaded.scenario.scenario, v, 7, 3).seed, trial_scenario(loaded.scenario.scenario, v, 6, 4).seed)
      << "trial i of base b is trial i+1 of base b-1";
}

TEST(Variations, ExtraDefendersStandInTheirRegion) {
  const Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  const Result<Variations> decoded = decode_variations(nlohmann::json::parse(R"({"extraDefenders": {"count": 3,
      "region": {"region": "rec", "points": [{"point": "xy", "x": 30, "y": 10}, {"point": "xy", "x": 40, "y": 20}]}}})"));
  ASSERT_TRUE(decoded) << describe(decoded.error());
  const Variations& v = *decoded;
  const std::size_t before = loaded.scenario.scenario.opponents.size();
  for (std::uint64_t trial = 0; trial < 20; ++trial) {
    const preview::Scenario s = trial_scenario(loaded.scenario.scenario, v, 1, trial);
    ASSERT_EQ(s.opponents.size(), before + 3);
    for (std::size_t k = before; k < s.opponents.size(); ++k) {
      EXPECT_GE(s.opponents[k].x, 30);
      EXPECT_LE(s.opponents[k].x, 40);
      EXPECT_GE(s.opponents[k].y, 10);
      EXPECT_LE(s.opponents[k].y, 20);
    }
  }
}

TEST(Evaluate, APlayThatNeverWorksGivesZeroOfN) {
  ParseResult parsed = parse(R"((setplay :name never :id 9
    :steps (seq (step :id 0 :waitTime 1 :abortTime 20
      :participants (list (at (playerRole :roleName kicker) (pt :x 0 :y 0)))
      :transitions (list (finish :condition (false)))))))");
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  EvalCase c;
  c.file = "never";
  c.scenario_name = "default";
  c.setplay = &parsed.document.setplays.front();
  c.scenario = preview::default_scenario(*c.setplay, default_profile());
  EvalOptions options;
  options.trials = 25;
  const auto result = evaluate({c}, options);
  ASSERT_TRUE(result);
  const PlayResult& play = result->plays.front();
  EXPECT_EQ(play.trials, 25u);
  EXPECT_EQ(play.finished, 0u);
  EXPECT_EQ(success_rate(play), 0);
  ASSERT_EQ(play.failures.size(), 1u);
  EXPECT_EQ(play.failures.begin()->first.cause, "abortTime");
  EXPECT_EQ(play.failures.begin()->first.step, 0u);
  EXPECT_EQ(play.failures.begin()->second, 25u);
  EXPECT_EQ(wilson_interval(0, 25).low, 0);
}

// Two helios-base defenders between the receiver and the shooter (a calibration situation,
// docs/calibration.md): the second pass is cut out or never made.
TEST(Evaluate, TheCornerAgainstDefendersInTheSecondLaneWorksLessOften) {
  const Loaded open = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  const Loaded blocked = load("thesis_corner.setplay", "../libs/eval/calibration/situations/thesis_corner.lane.scenario.json");
  EvalOptions options;
  options.trials = 40;
  const auto a = evaluate({case_of(open)}, options);
  const auto b = evaluate({case_of(blocked)}, options);
  ASSERT_TRUE(a && b);
  EXPECT_GT(success_rate(a->plays.front()), 0.5);
  EXPECT_LT(success_rate(b->plays.front()), success_rate(a->plays.front()));
  // Every trial is counted once: finished plus the failures.
  for (const auto& r : {*a, *b}) {
    std::uint64_t sum = r.plays.front().finished;
    for (const auto& [key, n] : r.plays.front().failures) sum += n;
    EXPECT_EQ(sum, 40u);
    EXPECT_EQ(r.plays.front().reached.at(0), 40u);
  }
}

TEST(Evaluate, PressingOpponentsTakeTheBallAndItIsCounted) {
  Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  const Result<Variations> pressing = decode_variations(nlohmann::json::parse(R"({"behaviourMix": {"press_ball": 1},
      "extraDefenders": {"count": 3, "region": {"region": "rec", "points": [{"point": "xy", "x": 36, "y": 10},
                                                                         {"point": "xy", "x": 46, "y": 30}]}}})"));
  ASSERT_TRUE(pressing) << describe(pressing.error());
  loaded.scenario.variations = *pressing;
  EvalOptions options;
  options.trials = 30;
  const auto result = evaluate({case_of(loaded)}, options);
  ASSERT_TRUE(result);
  std::uint64_t lost = 0;
  for (const auto& [key, n] : result->plays.front().failures)
    if (key.cause == "ballLost") {
      lost += n;
      EXPECT_TRUE(key.detail == "interception" || key.detail == "tackle" || key.detail == "keeper") << key.detail;
    }
  EXPECT_GT(lost, 0u);
}

TEST(Evaluate, ResultsDoNotDependOnJobsOrShards) {
  const Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  EvalOptions options;
  options.trials = 37;  // not a multiple of the shard count
  const auto one = evaluate({case_of(loaded)}, options);
  options.jobs = 2;
  const auto two = evaluate({case_of(loaded)}, options);
  ASSERT_TRUE(one && two);
  const std::string single = to_json(*one).dump(2);
  EXPECT_EQ(single, to_json(*two).dump(2));

  std::vector<EvalResult> shards = shards_through_json(case_of(loaded), options, {2, 1, 0, 3});  // any order
  const Result<EvalResult> merged = merge(shards);
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(to_json(*merged).dump(2), single);

  shards.pop_back();
  const Result<EvalResult> missing = merge(shards);
  ASSERT_FALSE(missing);
  EXPECT_NE(missing.error().message.find("is missing"), std::string::npos) << missing.error().message;
  shards.push_back(shards.front());
  const Result<EvalResult> twice = merge(shards);
  ASSERT_FALSE(twice);
  EXPECT_NE(twice.error().message.find("given twice"), std::string::npos) << twice.error().message;
}

// The new counts and the measures are integer sums: jobs and shards (through JSON, in any
// order) give the single run's bytes.
TEST(Evaluate, ShardsMergedWithShotsResultsAndMeasuresAreTheSingleRunsBytes) {
  const Loaded loaded = load("cambada_corner_kick.setplay", "cambada_corner_kick.scenario.json");
  EvalOptions options;
  options.trials = 23;
  options.measures = true;
  const auto one = evaluate({case_of(loaded)}, options);
  ASSERT_TRUE(one);
  const PlayResult& play = one->plays.front();
  ASSERT_TRUE(play.measures);
  EXPECT_GT(play.measures->ball_samples, 0u);
  EXPECT_GT(play.measures->role_cycles.at("toucher"), 0u);
  std::uint64_t shots = 0;
  for (const auto& [end, n] : play.shots) shots += n;
  EXPECT_GT(shots, 0u);
  const std::string single = to_json(*one).dump(2);
  options.jobs = 2;
  EXPECT_EQ(to_json(*evaluate({case_of(loaded)}, options)).dump(2), single);
  options.jobs = 1;
  std::vector<EvalResult> shards = shards_through_json(case_of(loaded), options, {2, 0, 1});
  const Result<EvalResult> merged = merge(shards);
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(to_json(*merged).dump(2), single);
  // Shards of another possession time, or without the measures, are not of this run.
  shards[1].possession_seconds = 3;
  EXPECT_FALSE(merge(shards));
  shards[1].possession_seconds = kDefaultPossessionSeconds;
  shards[1].measures = false;
  EXPECT_FALSE(merge(shards));
}

// CAMBADA's plays end in shots at a keeper: every shot has its end, the keeper saves most,
// some go in (issue 25: an msl shot once stopped near the keeper with no event, and
// eval counted neither shots nor saves).
TEST(Evaluate, CambadaPlaysCountGoalsShotsOnTargetAndSaves) {
  for (const char* name : {"cambada_corner_kick", "cambada_throw_in"}) {
    const Loaded loaded = load(std::string(name) + ".setplay", std::string(name) + ".scenario.json");
    EvalOptions options;
    options.trials = 300;
    options.jobs = 2;
    const auto result = evaluate({case_of(loaded)}, options);
    ASSERT_TRUE(result);
    const PlayResult& play = result->plays.front();
    EXPECT_GT(play.with_goal, 0u) << name;
    EXPECT_EQ(shots_of(play, "goal"), play.with_goal) << name;  // each goal was a shot's
    EXPECT_GT(shots_of(play, "saved"), 0u) << name;
    EXPECT_EQ(shots_on_target(play), shots_of(play, "goal") + shots_of(play, "saved"));
    std::uint64_t shots = 0, results = 0;
    for (const auto& [end, n] : play.shots) shots += n;
    for (const auto& [r, n] : play.results) results += n;
    EXPECT_GE(shots, play.finished) << name << ": every finish is a shot, and each shot has an end";
    EXPECT_EQ(results, play.trials) << name << ": one result per trial";
    EXPECT_EQ(trials_with_result(play, "goal"), play.with_goal) << name;
    EXPECT_EQ(trials_with_result(play, "shotOnTarget"), shots_of(play, "saved")) << name;
  }
}

// "correct" is the finish; the result is what came of it: a play that finishes with a
// pass into the opponents' feet is correct and lost.
TEST(Evaluate, ACorrectSetPieceCanStillBeLost) {
  ParseResult parsed = parse(R"((setplay :name giveAway :players (list (playerRole :roleName k))
    :steps (seq (step :id 0 :participants (list (at k (pt :x 0 :y 0))) :leadPlayer k
      :transitions (list (finish :directives (list (do :players k :actions (bto :region (pt :x 10 :y 0))))))))))");
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  Result<ScenarioFile> scenario = parse_scenario_file(R"({"ball": [0.3, 0], "ourPlayers": [{"number": 2, "x": 0, "y": 0}],
      "opponents": [{"number": 4, "x": 10, "y": 0}]})");
  ASSERT_TRUE(scenario) << describe(scenario.error());
  EvalCase c;
  c.file = c.scenario_name = "giveAway";
  c.setplay = &parsed.document.setplays.front();
  c.scenario = scenario->scenario;
  EvalOptions options;
  options.trials = 3;
  const auto lost = evaluate({c}, options);
  ASSERT_TRUE(lost);
  EXPECT_EQ(lost->plays.front().finished, 3u);
  EXPECT_EQ(trials_with_result(lost->plays.front(), "lost"), 3u);
  c.scenario.opponents.clear();  // nobody there: the ball stays ours
  const auto kept = evaluate({c}, options);
  ASSERT_TRUE(kept);
  EXPECT_EQ(trials_with_result(kept->plays.front(), "kept"), 3u);
  EXPECT_NE(format_table(*kept).find("possession kept for 5 s"), std::string::npos);
}

TEST(Report, AResultOfAnotherFormatVersionIsRefusedByPointer) {
  const Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  EvalOptions options;
  options.trials = 2;
  nlohmann::json j = to_json(*evaluate({case_of(loaded)}, options));
  EXPECT_EQ(j["formatVersion"], kResultFormatVersion);
  nlohmann::json old = j;
  old.erase("formatVersion");
  const auto refused = decode_result(old);
  ASSERT_FALSE(refused);
  EXPECT_EQ(refused.error().where, "/formatVersion");
  EXPECT_NE(refused.error().message.find("older"), std::string::npos) << refused.error().message;
  j["plays"][0]["shots"]["lob"] = 1;
  EXPECT_EQ(decode_result(j).error().where, "/plays/0/shots/lob");
}

TEST(Evaluate, TrialIIsTheSameRunInsideAndOutside) {
  const Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  const EvalCase c = case_of(loaded);
  for (std::uint64_t i : {0u, 5u, 11u}) {
    const TrialResult inside = run_trial(c, 100, i);
    preview::PreviewOptions options;
    const preview::PreviewSummary outside =
        preview::run_preview(*c.setplay, trial_scenario(c.scenario, c.variations, 100, i), options, nullptr);
    EXPECT_EQ(inside.outcome, outside.outcome);
    EXPECT_EQ(inside.cycles, outside.cycles);
  }
}

// A play without a scenario runs in the default scenario, which has the profile's default
// strategy: a preview plays on after the setplay, a trial stops at the outcome. The goal
// kick's long shot rolls for more than 3 s: it plays on to its goal, which is the
// setplay's (it was once cut off after 3 s and its goal left to the after-play).
TEST(Evaluate, APlayWithoutAScenarioStopsAtTheOutcomeUnderTheDefaultStrategy) {
  ParseResult parsed = parse(read(std::string(SETPLAY_SOURCE_DIR) + "/setplays/cambada_goal_kick.setplay"));
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  EvalCase c;
  c.file = "cambada_goal_kick.setplay";
  c.scenario_name = "default";
  c.setplay = &parsed.document.setplays.front();
  c.scenario = preview::default_scenario(*c.setplay, *find_profile("msl"));
  ASSERT_NE(c.scenario.strategy, nullptr);

  std::uint32_t goal_cycle = 0, last_frame = 0;
  preview::PreviewOptions options;
  const preview::PreviewSummary alone = preview::run_preview_records(
      *c.setplay, c.scenario, options, [&](const preview::TraceRecord& record, const std::string&) {
        if (const auto* e = std::get_if<preview::TraceEvent>(&record); e && e->event == preview::TraceEventKind::goal) goal_cycle = e->cycle;
        if (const auto* f = std::get_if<preview::TraceFrame>(&record)) last_frame = f->cycle;
        return true;
      });
  ASSERT_EQ(alone.outcome, preview::Outcome::finished) << alone.reason;
  EXPECT_EQ(last_frame, c.scenario.time_limit);  // the preview plays on to the time limit
  EXPECT_EQ(goal_cycle, alone.cycles);           // the shot's goal ends the setplay's run
  EXPECT_GT(goal_cycle, 75u);                     // 3 s of msl after the shot at cycle 48

  const TrialResult trial = run_trial(c, c.scenario.seed, 0);
  EXPECT_EQ(trial.outcome, preview::Outcome::finished);
  EXPECT_EQ(trial.cycles, alone.cycles);
  EXPECT_EQ(trial.our_goals, 1u);
  EXPECT_EQ(trial.result, "goal");

  EvalOptions eval_options;
  eval_options.trials = 24;
  const auto one = evaluate({c}, eval_options);
  eval_options.jobs = 2;
  const auto two = evaluate({c}, eval_options);
  ASSERT_TRUE(one && two);
  EXPECT_EQ(to_json(*one).dump(2), to_json(*two).dump(2));
  const PlayResult& play = one->plays.front();
  EXPECT_EQ(play.finished, 24u);
  EXPECT_EQ(play.with_goal, 24u);
  EXPECT_EQ(play.cycles_to_finish.begin()->first, alone.cycles);
}

TEST(Evaluate, CancellingStopsWithoutAResult) {
  const Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  std::atomic<bool> cancel{true};
  EvalOptions options;
  options.trials = 100000;
  options.cancel = &cancel;
  EXPECT_FALSE(evaluate({case_of(loaded)}, options));
}

TEST(Report, JsonRoundTripsAndBadJsonIsLocated) {
  const Loaded loaded = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  EvalOptions options;
  options.trials = 5;
  const auto result = evaluate({case_of(loaded)}, options);
  ASSERT_TRUE(result);
  const nlohmann::json j = to_json(*result);
  const Result<EvalResult> back = decode_result(j);
  ASSERT_TRUE(back) << describe(back.error());
  EXPECT_EQ(to_json(*back), j);
  nlohmann::json broken = j;
  broken["plays"][0]["failures"] = 3;
  const Result<EvalResult> refused = decode_result(broken);
  ASSERT_FALSE(refused);
  EXPECT_EQ(describe(refused.error()), "/plays/0/failures: expected an array");
  // The pointer only in where, as every decoder: the whole document's is empty.
  EXPECT_EQ(refused.error().where, "/plays/0/failures");
  const Result<EvalResult> not_object = decode_result(nlohmann::json::array());
  ASSERT_FALSE(not_object);
  EXPECT_EQ(not_object.error().where, "");
  EXPECT_EQ(describe(not_object.error()), "expected an object");
  const std::string table = format_table(*result);
  EXPECT_NE(table.find("occurrences"), std::string::npos);
  EXPECT_NE(table.find("% correct"), std::string::npos);
  EXPECT_EQ(format_csv(*result).substr(0, 21), "file,setplay,scenario");
}

TEST(CaseBase, RoundTripsByteForByteAndRecordsTrials) {
  const std::string text =
      "(case :setplayName simpleCorner :transverse rightwing :longitudinal their_back :radial near :gameMode ck_our "
      ":adversary helios :numTries 10 :numFail 3 :numTriesThisGame 2 :numFailThisGame 1)\n"
      "\n"
      "(case   :setplayName other :transverse middle :longitudinal our_back :radial far :gameMode fk_our :adversary any "
      ":numTries 1 :numFail 0 :numTriesThisGame 0 :numFailThisGame 0)\n";
  auto base = parse_case_base(text);
  ASSERT_TRUE(base) << base.error().where << ": " << base.error().message;
  EXPECT_EQ(print_case_base(*base), text);
  ASSERT_TRUE(base->lines[0].value);
  EXPECT_EQ(base->lines[0].value->num_fail, 3u);
  record_trials(*base, "simpleCorner", base->lines[0].value->features, 5, 1);
  Features elsewhere = base->lines[0].value->features;
  elsewhere.radial = "mid";
  record_trials(*base, "simpleCorner", elsewhere, 4, 4);
  const std::string printed = print_case_base(*base);
  EXPECT_NE(printed.find(":numTries 15 :numFail 4 :numTriesThisGame 2 :numFailThisGame 1)"), std::string::npos);
  EXPECT_NE(printed.find("(case   :setplayName other"), std::string::npos) << "untouched lines stay as written";
  EXPECT_NE(printed.find(":radial mid :gameMode ck_our :adversary helios :numTries 4 :numFail 4"), std::string::npos);
  auto again = parse_case_base(printed);
  ASSERT_TRUE(again);
  EXPECT_EQ(print_case_base(*again), printed);
}

TEST(CaseBase, BadLinesAreLocated) {
  auto error_of = [](const std::string& text) {
    const auto base = parse_case_base(text);
    EXPECT_FALSE(base) << text;
    return base ? std::string() : base.error().where + ": " + base.error().message;
  };
  const std::string good =
      "(case :setplayName a :transverse middle :longitudinal our_back :radial far :gameMode ck_our :adversary any "
      ":numTries 1 :numFail 0 :numTriesThisGame 0 :numFailThisGame 0)\n";
  EXPECT_EQ(error_of(good + "(case :setplayName a :numTries x)\n"), "2:32: expected a non-negative integer after `:numTries`");
  EXPECT_EQ(error_of(good + "(caso)\n"), "2:2: expected `case` after `(`");
  EXPECT_EQ(error_of("(case :setplayName a :colour red)"), "1:22: `:colour` is not a field of a case");
  EXPECT_EQ(error_of("(case :setplayName a"), "1:21: expected `)` to close the case");
  EXPECT_EQ(error_of("(case :setplayName a)"), "1:21: the case has no `:transverse`");
  std::string swapped = good;
  swapped.replace(swapped.find("middle"), 6, "centre");
  EXPECT_EQ(error_of(swapped).substr(0, 17), "1:1: transverse `");
}

TEST(Selection, AClearlyBetterPlayRanksFirstAndOnlyPlaysThatApply) {
  const Loaded corner = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  const FieldProfile& profile = *find_profile("rcss2d");
  const Features here = features_at(profile, corner.scenario.scenario.ball, "ck_our", "any");
  EXPECT_EQ(here.transverse, "rightwing");
  EXPECT_EQ(here.longitudinal, "their_back");
  EXPECT_EQ(here.radial, "mid");
  EXPECT_TRUE(applies_in_scenario(corner.document.setplays.front(), corner.scenario.scenario).applies);
  EXPECT_TRUE(applies_in_situation(corner.document.setplays.front(), profile, here).applies);
  Features kick_off = here;
  kick_off.game_mode = "ko_our";
  EXPECT_FALSE(applies_in_situation(corner.document.setplays.front(), profile, kick_off).applies)
      << applies_in_situation(corner.document.setplays.front(), profile, kick_off).why;

  CaseBase base;
  record_trials(base, "good", here, 100, 10);
  record_trials(base, "poor", here, 100, 70);
  Features other_wing = here;
  other_wing.transverse = "leftwing";
  record_trials(base, "poor", other_wing, 1000, 0);  // elsewhere: it counts for less
  const double total = weighted_tries(base, "good", here) + weighted_tries(base, "poor", here);
  const Ranking good = rank_setplay(base, "good", here, total);
  const Ranking poor = rank_setplay(base, "poor", here, total);
  EXPECT_GT(good.score, poor.score);
  EXPECT_NEAR(good.estimate, 91.0 / 102.0, 1e-12);
  EXPECT_EQ(poor.reasons.size(), 2u);
  // A play never tried gets the prior and the largest exploration bonus.
  const Ranking untried = rank_setplay(base, "new", here, total);
  EXPECT_EQ(untried.estimate, 0.5);
  EXPECT_GT(untried.score - untried.estimate, good.score - good.estimate);
}

// Issue 25: at a corner, an untried open-play drill ranked above a corner that worked 100
// times in 100. By default the sure record ranks; exploration is asked for.
TEST(Selection, AnUntriedPlayRanksAboveAProvenOneOnlyWhenExplorationIsAskedFor) {
  const Loaded corner = load("thesis_corner.setplay", "thesis_corner.scenario.json");
  const Features here = features_at(*find_profile("rcss2d"), corner.scenario.scenario.ball, "ck_our", "any");
  CaseBase base;
  record_trials(base, "proven", here, 100, 0);
  const double total = weighted_tries(base, "proven", here) + weighted_tries(base, "drill", here);
  const Ranking proven = rank_setplay(base, "proven", here, total);
  const Ranking drill = rank_setplay(base, "drill", here, total);
  for (const Ranking* r : {&proven, &drill}) {
    EXPECT_GE(r->estimate, 0.0);
    EXPECT_LE(r->estimate, 1.0);
    EXPECT_LE(r->low, r->estimate);
    EXPECT_GE(r->high, r->estimate);
    EXPECT_NEAR(r->score, r->estimate + r->bonus, 1e-12) << "the bonus is its own column";
  }
  EXPECT_EQ(drill.low, 0.0);
  EXPECT_EQ(drill.high, 1.0);
  EXPECT_GT(ranking_key(proven, false), ranking_key(drill, false));
  EXPECT_GT(ranking_key(drill, true), ranking_key(proven, true));
}

TEST(Selection, AStepZeroThatCannotBeJudgedWithoutPlayersIsNotTakenAsApplying) {
  const ParseResult parsed = parse(R"((setplay :name drill :id 3 :players (list a b)
  :steps (seq (step :id 0 :leadPlayer a :participants (list a b)
    :condition (and (playm ck_our) (bowner :players (list (player :team our :number 0))))
    :transitions (list (finish))))))");
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  const FieldProfile& profile = *find_profile("rcss2d");
  Features corner = features_at(profile, {52, 34}, "ck_our", "any");
  const Applicability unknown = applies_in_situation(parsed.document.setplays.front(), profile, corner);
  EXPECT_FALSE(unknown.applies);
  EXPECT_FALSE(unknown.judged);
  EXPECT_NE(unknown.why.find("bowner"), std::string::npos) << unknown.why;
  corner.game_mode = "ko_our";
  const Applicability judged_false = applies_in_situation(parsed.document.setplays.front(), profile, corner);
  EXPECT_FALSE(judged_false.applies);
  EXPECT_TRUE(judged_false.judged) << "a false part decides an and: " << judged_false.why;
}

// ---- under the FC Portugal agent's semantics: mirrored copies compete, the result names
// its semantics (and the default's stays as it was), both side by side.
// The 5dpo free kick as it was before issue 22 (libs/preview/tests/fixtures/README.md):
// invertible, step 0 without a ball-position condition.
struct Fivedpo {
  Fivedpo() {
    const std::string dir = std::string(SETPLAY_SOURCE_DIR) + "/libs/preview/tests/fixtures/";
    ParseResult parsed = parse(read(dir + "fivedpo_free_kick.setplay"));
    EXPECT_FALSE(has_errors(parsed.diagnostics));
    document = std::move(parsed.document);
    Result<ScenarioFile> scenario = parse_scenario_file(read(dir + "fivedpo_free_kick.scenario.json"));
    EXPECT_TRUE(scenario) << describe(scenario.error());
    c.file = "fivedpo_free_kick.setplay";
    c.scenario_name = "fivedpo_free_kick.scenario.json";
    c.setplay = &document.setplays.front();
    if (scenario) c.scenario = scenario->scenario, c.variations = scenario->variations;
  }
  Document document;
  EvalCase c;
};

EvalResult evaluated(const EvalCase& c, exec::SemanticsKind semantics, std::uint64_t trials = 24) {
  EvalOptions options;
  options.trials = trials;
  options.jobs = 2;
  options.semantics = semantics;
  auto result = evaluate({c}, options);
  EXPECT_TRUE(result);
  return result ? *result : EvalResult{};
}

TEST(EvalSemantics, TheMirroredCopyOfAnInvertibleSetplayCompetesUnderTheAgent) {
  const Fivedpo play;
  ASSERT_TRUE(play.c.setplay->invertible);
  const EvalResult library = evaluated(play.c, exec::SemanticsKind::fcportugal);
  ASSERT_EQ(library.plays.size(), 1u);
  // Both copies are feasible in a free kick (only `playm fk_our`): each trial draws one.
  EXPECT_GT(library.plays[0].mirrored, 0u);
  EXPECT_LT(library.plays[0].mirrored, library.plays[0].trials);
  EXPECT_EQ(library.plays[0].finished, 0u);  // the kicker at x 34 never shoots
  const EvalResult thesis = evaluated(play.c, exec::SemanticsKind::thesis);
  EXPECT_EQ(thesis.plays[0].mirrored, 0u);
  EXPECT_GT(thesis.plays[0].finished, 0u);
  // A trial's draw is its own: the same trial picks the same copy.
  const auto mirror = competing_mirror(*play.c.setplay, exec::SemanticsKind::fcportugal);
  ASSERT_TRUE(mirror);
  EXPECT_FALSE(competing_mirror(*play.c.setplay, exec::SemanticsKind::thesis));
  for (std::uint64_t trial = 0; trial < 6; ++trial)
    EXPECT_EQ(run_trial(play.c, mirror.get(), 1, trial, TrialOptions{exec::SemanticsKind::fcportugal}).mirrored,
              run_trial(play.c, 1, trial, exec::SemanticsKind::fcportugal).mirrored);
}

TEST(EvalSemantics, TheResultNamesTheAgentsSemanticsAndTheDefaultsStaysAsItWas) {
  const Fivedpo play;
  const nlohmann::json thesis = to_json(evaluated(play.c, exec::SemanticsKind::thesis, 8));
  EXPECT_FALSE(thesis.contains("semantics"));
  EXPECT_FALSE(thesis["plays"][0].contains("mirrored"));
  const EvalResult library = evaluated(play.c, exec::SemanticsKind::fcportugal, 8);
  const nlohmann::json j = to_json(library);
  EXPECT_EQ(j["semantics"], "fcportugal");
  EXPECT_EQ(j["plays"][0]["mirrored"], library.plays[0].mirrored);
  const auto back = decode_result(j);
  ASSERT_TRUE(back) << describe(back.error());
  EXPECT_EQ(back->semantics, "fcportugal");
  EXPECT_EQ(back->plays[0].mirrored, library.plays[0].mirrored);
  EXPECT_NE(format_table(library).find("semantics fcportugal"), std::string::npos);
  nlohmann::json bad = j;
  bad["semantics"] = "cambada";
  EXPECT_EQ(decode_result(bad).error().where, "/semantics");
}

TEST(EvalSemantics, ShardsOfTheAgentsRunMergeAndMixedSemanticsDoNot) {
  const Fivedpo play;
  EvalOptions options;
  options.trials = 8;
  options.semantics = exec::SemanticsKind::fcportugal;
  std::vector<EvalResult> shards;
  for (std::uint32_t k = 0; k < 2; ++k) {
    options.shard_index = k, options.shard_count = 2;
    shards.push_back(*evaluate({play.c}, options));
  }
  options.shard_index = 0, options.shard_count = 1;
  const EvalResult whole = *evaluate({play.c}, options);
  const auto merged = merge(shards);
  ASSERT_TRUE(merged) << merged.error().message;
  EXPECT_EQ(to_json(*merged), to_json(whole));
  shards[1].semantics = "thesis";
  EXPECT_FALSE(merge(shards));
}

TEST(EvalSemantics, BothSideBySideShowEachSemanticsOfEachPlay) {
  const Fivedpo play;
  const EvalResult thesis = evaluated(play.c, exec::SemanticsKind::thesis, 8);
  const EvalResult library = evaluated(play.c, exec::SemanticsKind::fcportugal, 8);
  const std::string table = format_table_side_by_side(thesis, library);
  EXPECT_NE(table.find("% correct thesis"), std::string::npos) << table;
  EXPECT_NE(table.find("% correct fcportugal"), std::string::npos) << table;
  EXPECT_NE(table.find("fivedpoFreeKick"), std::string::npos) << table;
  const nlohmann::json j = to_json_side_by_side(thesis, library);
  EXPECT_EQ(j["thesis"], to_json(thesis));
  EXPECT_EQ(j["fcportugal"], to_json(library));
  const std::string csv = format_csv_side_by_side(thesis, library);
  EXPECT_TRUE(csv.starts_with("semantics,file,")) << csv;
  EXPECT_NE(csv.find("\nthesis,\"fivedpo_free_kick.setplay\""), std::string::npos) << csv;
  EXPECT_NE(csv.find("\nfcportugal,\"fivedpo_free_kick.setplay\""), std::string::npos) << csv;
}

}  // namespace
}  // namespace setplay::eval
