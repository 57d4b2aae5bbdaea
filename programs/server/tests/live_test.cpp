// POST /api/live: one run to the setplay's end with its paths, a quick estimate within its
// budget, and a newer request of the same session stopping an older one (issue 26).
#include <future>
#include <tuple>
#include <thread>

#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

class Live : public ServerTest {};

TEST_F(Live, AnswersTheOutcomeThePathsAndAnEstimateOfTheScenariosVariations) {
  write_file(library_ / "thesis_corner.scenario.json", read_file(SETPLAY_SOURCE_DIR "/setplays/thesis_corner.scenario.json"));
  auto res = post_json("/api/live", {{"text", thesis_corner()}, {"session", "a"}, {"libraryScenario", "thesis_corner"}, {"budgetMs", 30}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const json body = body_json(res);
  EXPECT_EQ(body["outcome"], "finished") << body.dump();
  EXPECT_GT(body["cycles"].get<int>(), 0);
  EXPECT_GE(body["ball"].size(), 2u);
  EXPECT_LE(body["ball"].size(), 81u);
  ASSERT_FALSE(body["players"].empty());
  bool receiver = false;
  for (const json& p : body["players"]) receiver = receiver || (p["role"] == "receiver" && p["points"].size() >= 2);
  EXPECT_TRUE(receiver) << body["players"].dump();
  const json& estimate = body["estimate"];
  EXPECT_GE(estimate["trials"].get<int>(), 1);
  EXPECT_TRUE(estimate["varied"].get<bool>());
  EXPECT_LE(estimate["interval95"][0].get<double>(), estimate["rate"].get<double>());
  EXPECT_GE(estimate["interval95"][1].get<double>(), estimate["rate"].get<double>());
  // The field's scenario takes the file's scenario's variations when asked to.
  res = post_json("/api/live", {{"text", thesis_corner()}, {"session", "a"}, {"variationsFrom", "thesis_corner"}, {"budgetMs", 0}});
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_TRUE(body_json(res)["estimate"]["varied"].get<bool>());
  EXPECT_EQ(body_json(res)["estimate"]["trials"], 1) << "a budget of 0 still runs one trial";
  res = post_json("/api/live", {{"text", thesis_corner()}, {"session", "a"}, {"budgetMs", 0}});
  EXPECT_FALSE(body_json(res)["estimate"]["varied"].get<bool>());
}

TEST_F(Live, ANewerRequestOfTheSessionStopsTheOlderOne) {
  // Two long runs of one session, the second sent while the first runs: whichever the
  // server saw first is stopped (409) as soon as the other arrives, the other runs on.
  // (Which one arrives first is the machine's business: a loaded one may swap them.)
  using Clock = std::chrono::steady_clock;
  const auto send = [&] {
    auto res = post_json("/api/live", {{"text", thesis_corner()}, {"session", "s"}, {"budgetMs", 1500}});
    const bool superseded = res && res->status == 409 && body_json(res)["superseded"] == true;
    return std::tuple{res ? res->status : 0, Clock::now(), superseded};
  };
  auto first = std::async(std::launch::async, send);
  std::this_thread::sleep_for(std::chrono::milliseconds(30));  // 2000 trials take longer
  auto second = std::async(std::launch::async, send);
  const auto [a_status, a_done, a_superseded] = first.get();
  const auto [b_status, b_done, b_superseded] = second.get();
  EXPECT_TRUE(a_superseded || b_superseded) << "the 409 says {\"superseded\": true}";
  EXPECT_EQ(std::min(a_status, b_status), 200);
  EXPECT_EQ(std::max(a_status, b_status), 409);
  const auto stopped = a_status == 409 ? a_done : b_done, finished = a_status == 409 ? b_done : a_done;
  EXPECT_LT(stopped, finished) << "the stopped run ended first";
  // Another session is not touched.
  EXPECT_EQ(post_json("/api/live", {{"text", thesis_corner()}, {"session", "t"}, {"budgetMs", 0}})->status, 200);
  auto res = post_json("/api/live", {{"text", thesis_corner()}, {"session", "u"}, {"budgetMs", 0}});
  EXPECT_EQ(body_json(res)["outcome"], "finished");
}

TEST_F(Live, BadRequestsSayWhatIsWrong) {
  auto res = post_json("/api/live", {{"text", thesis_corner()}});
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(body_json(res)["error"].get<std::string>().find("session"), std::string::npos);
  res = post_json("/api/live", {{"text", thesis_corner()}, {"session", "a"}, {"budgetMs", -1}});
  EXPECT_EQ(res->status, 400);
  res = post_json("/api/live", {{"text", "(setplay"}, {"session", "a"}});
  EXPECT_EQ(res->status, 422);
  res = post_json("/api/live", {{"text", thesis_corner()}, {"session", "a"}, {"variationsFrom", "missing"}});
  EXPECT_EQ(res->status, 404);
}

TEST_F(Live, TheNudgeCommandMovesAlongOneAxisAndTheVocabularyGivesItsSteps) {
  auto profiles = client()->Get("/api/profiles");
  ASSERT_TRUE(profiles);
  const json vocabulary = body_json(profiles);
  EXPECT_EQ(vocabulary["nudge"]["normal"], 0.5);
  EXPECT_EQ(vocabulary["nudge"]["coarse"], 5.0);
  bool clear_is_a_pass = false;
  for (const json& a : vocabulary["actions"])
    if (a["name"] == "clear") clear_is_a_pass = a["arrow"]["style"] == "pass" && a["arrow"]["to"] == "target";
  EXPECT_TRUE(clear_is_a_pass);
  auto res = post_json("/api/edit", {{"text", thesis_corner()},
                                     {"command", {{"type", "nudgeParticipant"}, {"setplay", 0}, {"step", 1}, {"participant", 2},
                                                  {"direction", "up"}, {"size", "fine"}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_TRUE(body_json(res)["changed"].get<bool>());
  res = post_json("/api/edit", {{"text", thesis_corner()},
                                {"command", {{"type", "nudgeParticipant"}, {"setplay", 0}, {"step", 1}, {"participant", 2},
                                             {"direction", "up"}, {"size", "huge"}}}});
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(body_json(res)["error"].get<std::string>().find("fine, normal, coarse"), std::string::npos) << res->body;
}

}  // namespace
}  // namespace setplay::server::testing
