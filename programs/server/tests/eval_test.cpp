// POST /api/eval, its event stream, cancelling, the queue's bounds, and the preview of
// one eval trial; results compared with the `setplay eval` / `setplay preview --trial`
// processes on the same inputs.
#include <stdio.h>
#include <sys/wait.h>

#include <condition_variable>
#include <mutex>
#include <thread>

#include "server_fixture.hpp"
#include "sse_reader.hpp"

namespace setplay::server::testing {
namespace {

namespace fs = std::filesystem;

struct Event {
  std::string name, data;
};

std::vector<Event> events_of(const std::string& text) {
  std::vector<Event> events;
  Event current;
  std::stringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) {
      if (!current.name.empty()) events.push_back(current);
      current = {};
    } else if (line.rfind("event: ", 0) == 0) {
      current.name = line.substr(7);
    } else if (line.rfind("data: ", 0) == 0) {
      current.data += line.substr(6);
    }
  }
  return events;
}

// The standard output of `setplay ARGS...` run in `dir`.
std::string run_setplay(const fs::path& dir, const std::string& args) {
  const std::string command = "cd '" + dir.string() + "' && '" SETPLAY_BIN "' " + args + " 2>/dev/null";
  FILE* pipe = ::popen(command.c_str(), "r");
  if (!pipe) return "";
  std::string out;
  char buffer[65536];
  for (std::size_t n; (n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0;) out.append(buffer, n);
  ::pclose(pipe);
  return out;
}

class Evaluations : public ServerTest {
 protected:
  void copy_from_library(const std::string& name) {
    const fs::path source = fs::path(SETPLAY_SOURCE_DIR) / "setplays";
    for (const auto& entry : fs::directory_iterator(source)) {
      const std::string file = entry.path().filename().string();
      if (file == name + ".setplay" || (file.rfind(name + ".", 0) == 0 && file.find(".scenario.json") != std::string::npos))
        fs::copy_file(entry.path(), library_ / file);
    }
  }
  // POST /api/eval; the id (or "" with the response in `failed`).
  // POST /api/eval; the id, or "" with the status and body of the refusal in `failed`.
  std::string start(const json& request, std::pair<int, json>* failed = nullptr) {
    auto res = post_json("/api/eval", request);
    if (!res || res->status != 202) {
      if (failed) *failed = {res ? res->status : -1, body_json(res)};
      return "";
    }
    return body_json(res)["id"];
  }
  std::string state_of(const std::string& id) {
    auto res = client()->Get(("/api/eval/" + id).c_str());
    return res && res->status == 200 ? body_json(res)["state"].get<std::string>() : "";
  }
  // POST /api/preview, then its whole stream: the trace's lines, as the CLI prints them.
  std::string preview_trace(const json& request) {
    auto res = post_json("/api/preview", request);
    EXPECT_TRUE(res && res->status == 200) << (res ? res->body : "no response");
    if (!res || res->status != 200) return "";
    SseReader reader(server_->port(), body_json(res)["events"].get<std::string>() + "?rate=0");
    EXPECT_TRUE(reader.wait_finished()) << reader.text();
    std::string streamed;
    for (const Event& e : events_of(reader.text())) streamed += e.data + "\n";
    return streamed;
  }
  bool wait_state(const std::string& id, const std::string& state) {
    for (int k = 0; k < 200; ++k) {
      if (state_of(id) == state) return true;
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
    }
    return false;
  }
};

TEST_F(Evaluations, TrialsOutsideTheBoundsAreRefusedNamingTheField) {
  const std::string text = thesis_corner();
  for (const json& trials : {json(0), json(100'001), json(-5), json("ten"), json(2.5)}) {
    auto res = post_json("/api/eval", {{"text", text}, {"trials", trials}});
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << trials;
    EXPECT_EQ(body_json(res)["error"], "field \"trials\" must be an integer from 1 to 100000") << trials;
  }
  auto missing = post_json("/api/eval", {{"text", text}});
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 400);
  EXPECT_EQ(body_json(missing)["error"], "missing field \"trials\"");
  auto jobs = post_json("/api/eval", {{"text", text}, {"trials", 10}, {"jobs", 0}});
  ASSERT_TRUE(jobs);
  EXPECT_EQ(jobs->status, 400);
  EXPECT_EQ(body_json(jobs)["error"], "field \"jobs\" must be an integer from 1 to 256");
  auto both = post_json("/api/eval", {{"text", text}, {"file", "x"}, {"trials", 10}});
  ASSERT_TRUE(both);
  EXPECT_EQ(both->status, 400);
  auto unknown = post_json("/api/eval", {{"file", "nowhere"}, {"trials", 10}});
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  auto broken = post_json("/api/eval", {{"text", "(setplay :name"}, {"trials", 10}});
  ASSERT_TRUE(broken);
  EXPECT_EQ(broken->status, 422);
  EXPECT_TRUE(body_json(broken)["diagnostics"].is_array());
  auto bad_scenario = post_json("/api/eval", {{"text", text}, {"trials", 10},
                                              {"scenario", {{"variations", {{"ourJitter", 50}}}}}});
  ASSERT_TRUE(bad_scenario);
  EXPECT_EQ(bad_scenario->status, 400);
  EXPECT_NE(body_json(bad_scenario)["error"].get<std::string>().find("/variations/ourJitter"), std::string::npos)
      << bad_scenario->body;
}

TEST_F(Evaluations, TheResultEqualsSetplayEvalOnTheSameInputs) {
  copy_from_library("cambada_receivers_2009");
  const std::string id = start({{"file", "cambada_receivers_2009"}, {"trials", 300}, {"jobs", 2}});
  ASSERT_FALSE(id.empty());
  SseReader reader(server_->port(), "/api/eval/" + id + "/events");
  ASSERT_TRUE(reader.wait_finished()) << reader.text();
  auto events = events_of(reader.text());
  ASSERT_GE(events.size(), 2u) << reader.text();
  EXPECT_EQ(events.back().name, "result");
  const Event& last_progress = events[events.size() - 2];
  EXPECT_EQ(last_progress.name, "progress");
  EXPECT_EQ(json::parse(last_progress.data)["done"], 300);
  EXPECT_EQ(json::parse(last_progress.data)["total"], 300);

  const json expected = json::parse(
      run_setplay(library_, "eval cambada_receivers_2009.setplay --trials 300 --format json"), nullptr, false);
  ASSERT_FALSE(expected.is_discarded());
  EXPECT_EQ(json::parse(events.back().data), expected);
  // The play fails sometimes: there is something to show.
  EXPECT_FALSE(expected["plays"][0]["failures"].empty());

  // The text form with the library's scenario and a seed gives what the CLI gives.
  copy_from_library("fivedpo_free_kick");
  const std::string text = read_file(library_ / "fivedpo_free_kick.setplay");
  const std::string again = start({{"text", text}, {"name", "fivedpo_free_kick.setplay"},
                                   {"libraryScenario", "fivedpo_free_kick.blocked"}, {"trials", 50}, {"seed", 9}});
  ASSERT_FALSE(again.empty());
  ASSERT_TRUE(wait_state(again, "done"));
  auto status = client()->Get(("/api/eval/" + again).c_str());
  const json blocked = json::parse(run_setplay(
      library_, "eval fivedpo_free_kick.setplay --scenario fivedpo_free_kick.blocked.scenario.json --trials 50 "
                "--seed 9 --format json"), nullptr, false);
  EXPECT_EQ(body_json(status)["result"], blocked);
}

TEST_F(Evaluations, DeleteCancelsARunningEvaluationAndTheStreamSaysSo) {
  const std::string id = start({{"text", thesis_corner()}, {"trials", 100'000}});
  ASSERT_FALSE(id.empty());
  SseReader reader(server_->port(), "/api/eval/" + id + "/events");
  ASSERT_TRUE(reader.wait_for("event: progress")) << reader.text();
  auto res = client()->Delete(("/api/eval/" + id).c_str());
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(body_json(res)["state"], "cancelled");
  ASSERT_TRUE(reader.wait_finished()) << reader.text();
  auto events = events_of(reader.text());
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().name, "cancelled");
  EXPECT_LT(json::parse(events.back().data)["done"].get<int>(), 100'000);
  EXPECT_EQ(reader.text().find("event: result"), std::string::npos);
  auto unknown = client()->Delete("/api/eval/e0000000000000000");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
}

TEST_F(Evaluations, ClosingTheStreamCancels) {
  const std::string id = start({{"text", thesis_corner()}, {"trials", 100'000}});
  ASSERT_FALSE(id.empty());
  {
    SseReader reader(server_->port(), "/api/eval/" + id + "/events");
    ASSERT_TRUE(reader.wait_for("event: progress")) << reader.text();
    reader.close();
  }
  EXPECT_TRUE(wait_state(id, "cancelled")) << state_of(id);
}

TEST_F(Evaluations, AFullQueueAnswers429AndTheNextWaitsItsTurn) {
  const json long_run = {{"text", thesis_corner()}, {"trials", 100'000}};
  const std::string running = start(long_run);
  ASSERT_FALSE(running.empty());
  ASSERT_TRUE(wait_state(running, "running"));
  std::vector<std::string> waiting;
  for (int k = 0; k < 4; ++k) waiting.push_back(start(long_run));
  for (const auto& id : waiting) ASSERT_FALSE(id.empty());
  EXPECT_EQ(state_of(waiting[0]), "queued");

  auto status = client()->Get(("/api/eval/" + waiting[3]).c_str());
  EXPECT_EQ(body_json(status)["queuePosition"], 3);
  std::pair<int, json> refused;
  EXPECT_TRUE(start(long_run, &refused).empty());
  EXPECT_EQ(refused.first, 429);
  EXPECT_TRUE(refused.second["error"].is_string());
  // A parse is answered at once meanwhile: the evaluation has its own thread.
  auto parse = post_json("/api/parse", {{"text", thesis_corner()}});
  ASSERT_TRUE(parse);
  EXPECT_EQ(parse->status, 200);
  {
    // A stream on a waiting evaluation says where it is in the queue at once.
    SseReader watcher(server_->port(), "/api/eval/" + waiting[1] + "/events");
    EXPECT_TRUE(watcher.wait_for("event: queued\nid: 0\ndata: {\"position\":1}", std::chrono::seconds(5)))
        << watcher.text();
    watcher.close();
  }
  // Closing that stream cancelled it.
  EXPECT_TRUE(wait_state(waiting[1], "cancelled"));
  // Cancelling the running one starts the next.
  ASSERT_TRUE(client()->Delete(("/api/eval/" + running).c_str()));
  EXPECT_TRUE(wait_state(waiting[0], "running"));
  for (const auto& id : waiting) client()->Delete(("/api/eval/" + id).c_str());
  for (const auto& id : waiting) EXPECT_EQ(state_of(id), "cancelled");
}

TEST_F(Evaluations, TheStreamChecksTheOriginLikeThePreviewStream) {
  const std::string id = start({{"text", thesis_corner()}, {"trials", 10}});
  ASSERT_FALSE(id.empty());
  auto res = client()->Get(("/api/eval/" + id + "/events").c_str(), {{"Origin", "http://evil.example"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 403);
  auto typed = client()->Post("/api/eval", json({{"text", thesis_corner()}, {"trials", 10}}).dump(), "text/plain");
  ASSERT_TRUE(typed);
  EXPECT_EQ(typed->status, 415);
}

// Trial i of an evaluation in the preview player: the same trace as `setplay preview --trial i`.
TEST_F(Evaluations, ThePreviewRunsOneTrialAsTheCliDoes) {
  copy_from_library("fivedpo_free_kick");
  const std::string text = read_file(library_ / "fivedpo_free_kick.setplay");
  const std::string streamed =
      preview_trace({{"text", text}, {"libraryScenario", "fivedpo_free_kick"}, {"trial", 4}});
  const std::string expected = run_setplay(
      library_, "preview fivedpo_free_kick.setplay --scenario fivedpo_free_kick.scenario.json --trial 4");
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(streamed, expected);
  // ... and not the scenario as written (trial 4 is a lost ball, docs/eval.md).
  EXPECT_NE(streamed, run_setplay(library_, "preview fivedpo_free_kick.setplay --scenario fivedpo_free_kick.scenario.json"));

  auto bad = post_json("/api/preview", {{"text", text}, {"trial", -1}});
  ASSERT_TRUE(bad);
  EXPECT_EQ(bad->status, 400);
  EXPECT_EQ(body_json(bad)["error"], "field \"trial\" must be an unsigned integer");
}

// "semantics" (docs/api.md) is `--semantics`: the preview's trace and the evaluation's
// result are the CLI's, and a name that is no row of exec's table is refused.
TEST_F(Evaluations, TheAgentsSemanticsGivesWhatTheCliGivesWithIt) {
  copy_from_library("fivedpo_free_kick");
  const std::string text = read_file(library_ / "fivedpo_free_kick.setplay");
  const std::string streamed =
      preview_trace({{"text", text}, {"libraryScenario", "fivedpo_free_kick"}, {"semantics", "fcportugal"}});
  EXPECT_EQ(streamed, run_setplay(library_, "preview fivedpo_free_kick.setplay --scenario "
                                            "fivedpo_free_kick.scenario.json --semantics fcportugal"));
  EXPECT_NE(streamed.find("\"semantics\":\"fcportugal\""), std::string::npos);

  const std::string id = start({{"file", "fivedpo_free_kick"}, {"trials", 20}, {"semantics", "fcportugal"}});
  ASSERT_FALSE(id.empty());
  ASSERT_TRUE(wait_state(id, "done"));
  auto status = client()->Get(("/api/eval/" + id).c_str());
  const json expected = json::parse(
      run_setplay(library_, "eval fivedpo_free_kick.setplay --trials 20 --semantics fcportugal --format json"), nullptr,
      false);
  ASSERT_FALSE(expected.is_discarded());
  EXPECT_EQ(expected["semantics"], "fcportugal");
  EXPECT_EQ(body_json(status)["result"], expected);

  for (const char* route : {"/api/preview", "/api/eval"}) {
    auto bad = post_json(route, {{"text", text}, {"trials", 5}, {"semantics", "cambada"}});
    ASSERT_TRUE(bad);
    EXPECT_EQ(bad->status, 400) << route;
    EXPECT_EQ(body_json(bad)["error"], "unknown semantics \"cambada\" (known: thesis, fcportugal)") << route;
  }
}

// A scenario's "strategy" (docs/formations.md) names a strategy file of the library: the
// preview and the evaluation read it there, as the CLI reads it beside the scenario, and
// a name that leaves the library or a file that is not there is refused at the field.
TEST_F(Evaluations, AScenarioStrategyIsReadFromTheLibraryAsTheCliReadsIt) {
  copy_from_library("cambada_free_kick");
  fs::copy_file(fs::path(SETPLAY_SOURCE_DIR) / "setplays/cambada_2008.strategy.json", library_ / "cambada_2008.strategy.json");
  json scenario = json::parse(read_file(library_ / "cambada_free_kick.scenario.json"));
  scenario["strategy"] = "cambada_2008.strategy.json";
  scenario["timeLimit"] = 200;
  write_file(library_ / "cambada_free_kick.scenario.json", scenario.dump(2));
  const std::string text = read_file(library_ / "cambada_free_kick.setplay");

  auto res = post_json("/api/preview", {{"text", text}, {"libraryScenario", "cambada_free_kick"}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  SseReader reader(server_->port(), body_json(res)["events"].get<std::string>() + "?rate=0");
  ASSERT_TRUE(reader.wait_finished()) << reader.text();
  std::string streamed;
  for (const Event& e : events_of(reader.text())) streamed += e.data + "\n";
  const std::string expected =
      run_setplay(library_, "preview cambada_free_kick.setplay --scenario cambada_free_kick.scenario.json");
  ASSERT_FALSE(expected.empty());
  EXPECT_EQ(streamed, expected);
  EXPECT_NE(streamed.find("\"teamRole\""), std::string::npos) << "no formation roles in the trace";

  std::pair<int, json> refusal;
  const std::string id = start({{"file", "cambada_free_kick"}, {"trials", 20}}, &refusal);
  ASSERT_FALSE(id.empty()) << refusal.first << " " << refusal.second.dump();
  SseReader eval_reader(server_->port(), "/api/eval/" + id + "/events");
  ASSERT_TRUE(eval_reader.wait_finished()) << eval_reader.text();
  const json cli = json::parse(run_setplay(library_, "eval cambada_free_kick.setplay --trials 20 --format json"), nullptr, false);
  ASSERT_FALSE(cli.is_discarded());
  EXPECT_EQ(json::parse(events_of(eval_reader.text()).back().data), cli);

  for (const auto& [file, status] : std::vector<std::pair<std::string, int>>{
           {"../cambada_2008.strategy.json", 400}, {"/etc/passwd", 400}, {"cambada_2008.json", 400},
           {"missing.strategy.json", 404}}) {
    json named = scenario;
    named["strategy"] = file;
    auto refused = post_json("/api/preview", {{"text", text}, {"scenario", named}});
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, status) << file << ": " << refused->body;
    EXPECT_EQ(body_json(refused)["path"], "/strategy") << refused->body;
    std::pair<int, json> failed;
    EXPECT_EQ(start({{"text", text}, {"trials", 5}, {"scenario", named}}, &failed), "");
    EXPECT_EQ(failed.first, status) << file;
  }
}

// POST /api/eval and nothing more (a client gone before it opened the stream): cancelled
// after eval_follow_timeout, and its place in the queue is free again. A stream or GETs
// of the state keep an evaluation going.
class UnfollowedEvaluations : public Evaluations {
 protected:
  void customize(ServerOptions& options) override { options.eval_follow_timeout = std::chrono::milliseconds(1000); }
};

TEST_F(UnfollowedEvaluations, AnEvaluationWhoseStreamIsNeverOpenedIsCancelledAndFreesTheQueue) {
  const json long_run = {{"text", thesis_corner()}, {"trials", 100'000}};
  std::vector<std::string> ids;
  for (int k = 0; k < 5; ++k) ids.push_back(start(long_run));  // one running, four waiting: the queue is full
  for (const auto& id : ids) ASSERT_FALSE(id.empty());
  std::this_thread::sleep_for(std::chrono::milliseconds(2500));  // no stream, no GET
  // The first GET finds all five past the timeout: the waiting ones are cancelled at once,
  // the running one ends within its trial (GETs from now on do not save it).
  for (const auto& id : ids) EXPECT_TRUE(wait_state(id, "cancelled")) << id << ": " << state_of(id);
  // A stream opened late gets the end at once.
  SseReader late(server_->port(), "/api/eval/" + ids[2] + "/events");
  ASSERT_TRUE(late.wait_finished()) << late.text();
  EXPECT_NE(late.text().find("event: cancelled"), std::string::npos) << late.text();
  // The queue has room for five again, once the running one has finished its trial: a
  // cancelled evaluation keeps its place until its worker stops (under load, a while).
  std::vector<std::string> again;
  for (int k = 0; k < 5; ++k) {
    std::string id = start(long_run);
    for (int wait = 0; id.empty() && wait < 200; ++wait) {
      std::this_thread::sleep_for(std::chrono::milliseconds(50));
      id = start(long_run);
    }
    again.push_back(id);
  }
  for (const auto& id : again) EXPECT_FALSE(id.empty());
  for (const auto& id : again) client()->Delete(("/api/eval/" + id).c_str());
}

TEST_F(UnfollowedEvaluations, AStreamOrGetsOfTheStateKeepItGoing) {
  const json long_run = {{"text", thesis_corner()}, {"trials", 100'000}};
  const std::string streamed = start(long_run);
  ASSERT_FALSE(streamed.empty());
  SseReader reader(server_->port(), "/api/eval/" + streamed + "/events");
  const std::string polled = start(long_run);  // waits behind the streamed one
  ASSERT_FALSE(polled.empty());
  for (int k = 0; k < 25; ++k) {  // 2.5 s: more than twice the timeout
    EXPECT_EQ(state_of(polled), "queued");
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  auto status = client()->Get(("/api/eval/" + streamed).c_str());
  EXPECT_EQ(body_json(status)["state"], "running");
  EXPECT_EQ(reader.text().find("event: cancelled"), std::string::npos) << reader.text();
  client()->Delete(("/api/eval/" + streamed).c_str());
  client()->Delete(("/api/eval/" + polled).c_str());
}

}  // namespace
}  // namespace setplay::server::testing
