// Server-Sent Events (library changes, previews), many streams at once, clean shutdown,
// and the real `setplay serve` process.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <condition_variable>
#include <mutex>
#include <regex>
#include <thread>

#include "library_store.hpp"
#include "preview_registry.hpp"
#include "server_fixture.hpp"
#include "sse_reader.hpp"

namespace setplay::server::testing {
namespace {


struct SseEvent {
  std::string event, id, data;
};

std::vector<SseEvent> parse_events(const std::string& text) {
  std::vector<SseEvent> events;
  SseEvent current;
  std::stringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    if (line.empty()) {
      if (!current.event.empty() || !current.data.empty()) events.push_back(current);
      current = {};
    } else if (line.rfind("event: ", 0) == 0) {
      current.event = line.substr(7);
    } else if (line.rfind("id: ", 0) == 0) {
      current.id = line.substr(4);
    } else if (line.rfind("data: ", 0) == 0) {
      current.data += line.substr(6);
    }
  }
  return events;
}

class Streams : public ServerTest {};

// The folder is polled; the tests write only after the stream is open, and wait for each
// event before the next change, so that no two changes fall into one poll.
TEST_F(Streams, LibraryEventsFollowChangesMadeOnDisk) {
  SseReader reader(server_->port(), "/api/library/events");
  ASSERT_TRUE(reader.wait_for(": connected"));
  write_file(library_ / "kept.setplay", "one");
  ASSERT_TRUE(reader.wait_for("\"name\":\"kept\"")) << reader.text();
  write_file(library_ / "doomed.setplay", "bye");
  ASSERT_TRUE(reader.wait_for("\"name\":\"doomed\"")) << reader.text();

  write_file(library_ / "kept.setplay", "two, edited in a terminal");
  ASSERT_TRUE(reader.wait_for("event: changed")) << reader.text();
  std::filesystem::remove(library_ / "doomed.setplay");
  ASSERT_TRUE(reader.wait_for("event: deleted")) << reader.text();
  ASSERT_TRUE(reader.wait_for(": keep-alive")) << reader.text();
  reader.close();

  auto events = parse_events(reader.text());
  ASSERT_EQ(events.size(), 4u) << reader.text();
  EXPECT_EQ(events[0].event, "created");
  EXPECT_EQ(json::parse(events[0].data)["etag"], content_etag("one"));
  EXPECT_EQ(events[1].event, "created");
  EXPECT_EQ(json::parse(events[1].data)["name"], "doomed");
  json changed = json::parse(events[2].data);
  EXPECT_EQ(events[2].event, "changed");
  EXPECT_EQ(changed["name"], "kept");
  EXPECT_EQ(changed["etag"], content_etag("two, edited in a terminal"));
  EXPECT_EQ(changed["size"], 25);
  EXPECT_EQ(events[3].event, "deleted");
  EXPECT_EQ(json::parse(events[3].data), json({{"name", "doomed"}}));
  for (std::size_t i = 1; i < events.size(); ++i) EXPECT_LT(std::stoi(events[i - 1].id), std::stoi(events[i].id));
}

TEST_F(Streams, SavesThroughTheApiAreAnnouncedWithTheirEtag) {
  SseReader reader(server_->port(), "/api/library/events");
  ASSERT_TRUE(reader.wait_for(": connected"));
  write_file(library_ / "corner.setplay", "v1");
  ASSERT_TRUE(reader.wait_for("event: created"));
  auto res = client()->Put("/api/library/corner", {{"If-Match", content_etag("v1")}}, "v2", "text/plain");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  ASSERT_TRUE(reader.wait_for("event: changed"));
  reader.close();
  auto events = parse_events(reader.text());
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(json::parse(events[1].data)["etag"], body_json(res)["etag"]);
}

TEST_F(Streams, FiftyStreamsAndOrdinaryRequestsAtOnce) {
  constexpr int streams = 50;
  std::vector<std::unique_ptr<SseReader>> readers;
  for (int i = 0; i < streams; ++i) {
    readers.push_back(std::make_unique<SseReader>(server_->port(), "/api/library/events"));
  }
  for (auto& reader : readers) ASSERT_TRUE(reader->wait_for(": connected"));

  // With every stream open, ordinary requests are still served, several at a time.
  std::vector<std::thread> clients;
  std::atomic<int> ok{0};
  for (int i = 0; i < 8; ++i) {
    clients.emplace_back([&] {
      auto c = client();
      for (int j = 0; j < 5; ++j) {
        auto profiles = c->Get("/api/profiles");
        auto parsed = c->Post("/api/parse", json{{"text", thesis_corner()}}.dump(), "application/json");
        if (profiles && profiles->status == 200 && parsed && parsed->status == 200) ++ok;
      }
    });
  }
  for (auto& t : clients) t.join();
  EXPECT_EQ(ok.load(), 40);

  write_file(library_ / "shared.setplay", "everyone sees this");
  for (auto& reader : readers) EXPECT_TRUE(reader->wait_for("\"name\":\"shared\""));
  for (auto& reader : readers) reader->request_close();
  for (auto& reader : readers) reader->close();
}

TEST_F(Streams, StopEndsOpenStreamsPromptly) {
  SseReader reader(server_->port(), "/api/library/events");
  ASSERT_TRUE(reader.wait_for(": connected"));
  server_->stop();  // must not wait for the client to go away
  EXPECT_TRUE(reader.wait_finished(std::chrono::seconds(10)));
}

// ------------------------------------------------------------------------- previews

TEST_F(Streams, PreviewRequestsAreChecked) {
  struct Case {
    json request;
    int status;
  };
  const std::vector<Case> cases = {
      {{{"text", "(setplay :name"}}, 422},
      {{{"text", ""}}, 422},
      {{{"text", thesis_corner()}, {"setplay", "nonexistent"}}, 400},
      {{{"text", thesis_corner()}, {"scenario", 5}}, 400},
      {{{"text", thesis_corner()}, {"seed", -3}}, 400},
      {{{"text", thesis_corner()}, {"profile", "hockey"}}, 400},
      {{{"document", {{"setplays", "x"}}}}, 400},
      {{{"nothing", 1}}, 400},
      {{{"text", thesis_corner()}, {"engine", "box2d"}}, 400},
      {{{"text", thesis_corner()}, {"engine", "rcssserver"}}, 400},  // a real run is a trial's
      {{{"text", thesis_corner()}, {"engine", "rcssserver"}, {"trial", 0}, {"profile", "msl"}}, 400},
  };
  for (const auto& c : cases) {
    auto res = post_json("/api/preview", c.request);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, c.status) << c.request.dump().substr(0, 80) << " -> " << res->body;
    EXPECT_TRUE(body_json(res).contains("error"));
  }
  auto unknown = client()->Get("/api/preview/p0000/events");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_TRUE(body_json(unknown).contains("error"));
}

TEST_F(Streams, PreviewStreamsTheTraceWithConsecutiveIdsEndingInSummary) {
  auto created = post_json("/api/preview", {{"text", thesis_corner()}, {"seed", 7}});
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 200) << created->body;
  const std::string events_url = body_json(created)["events"];
  EXPECT_EQ(events_url, "/api/preview/" + body_json(created)["id"].get<std::string>() + "/events");

  auto res = client()->Get(events_url + "?rate=0");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  EXPECT_EQ(res->get_header_value("Content-Type"), "text/event-stream");
  auto events = parse_events(res->body);
  ASSERT_GE(events.size(), 2u) << res->body.substr(0, 500);
  EXPECT_EQ(events.front().event, "header") << res->body.substr(0, 500);
  EXPECT_EQ(events.back().event, "summary") << res->body.substr(res->body.size() > 500 ? res->body.size() - 500 : 0);
  int frames = 0;
  for (std::size_t i = 0; i < events.size(); ++i) {
    EXPECT_EQ(events[i].id, std::to_string(i));
    EXPECT_TRUE(json::accept(events[i].data)) << events[i].data;
    frames += events[i].event == "frame";
  }
  EXPECT_GT(frames, 0);

  // The engine is deterministic: a reconnect with Last-Event-ID resumes after that line.
  auto resumed = client()->Get(events_url + "?rate=0", {{"Last-Event-ID", "1"}});
  ASSERT_TRUE(resumed);
  auto rest = parse_events(resumed->body);
  ASSERT_EQ(rest.size(), events.size() - 2);
  EXPECT_EQ(rest.front().id, "2");
  EXPECT_EQ(rest.front().data, events[2].data);
  EXPECT_EQ(rest.back().data, events.back().data);

  auto bad_rate = client()->Get(events_url + "?rate=fast");
  ASSERT_TRUE(bad_rate);
  EXPECT_EQ(bad_rate->status, 400);
}

// A server without our helios-base player says so: in GET /api/profiles, and as the
// stream's error when a real trial is asked for (docs/rcss.md; make test-rcss runs one).
TEST_F(Streams, AServerWithoutTheRealStackSaysWhyAndRunsNoRealTrial) {
  const json profiles = body_json(client()->Get("/api/profiles"));
  ASSERT_TRUE(profiles.contains("engines"));
  EXPECT_EQ(profiles["engines"][0], json({{"name", "preview"}, {"available", true}}));
  EXPECT_EQ(profiles["engines"][1]["name"], "rcssserver");
  EXPECT_EQ(profiles["engines"][1]["available"], false);
  EXPECT_NE(profiles["engines"][1]["why"].get<std::string>().find("runs no real trials"), std::string::npos);
  auto created = post_json("/api/preview", {{"text", thesis_corner()}, {"engine", "rcssserver"}, {"trial", 3}});
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 200) << created->body;
  auto res = client()->Get(body_json(created)["events"].get<std::string>() + "?rate=0");
  ASSERT_TRUE(res);
  auto events = parse_events(res->body);
  ASSERT_FALSE(events.empty()) << res->body;
  EXPECT_EQ(events.back().event, "error");
  EXPECT_NE(events.back().data.find("runs no real trials"), std::string::npos) << events.back().data;
}

// Without a scenario the preview runs the default scenario, with the profile's default
// strategy: the frames carry the formation (teamRole, positioning) and go on after the
// setplay's outcome to the time limit; the editor's scenario keeps it.
TEST_F(Streams, PreviewWithoutAScenarioPlaysTheDefaultStrategy) {
  for (const json& extra : {json::object(), json{{"editorScenario", R"({"profile": "rcss2d", "ball": [52, 34]})"}}}) {
    json request = {{"text", thesis_corner()}};
    request.update(extra);
    auto created = post_json("/api/preview", request);
    ASSERT_TRUE(created);
    ASSERT_EQ(created->status, 200) << created->body;
    auto res = client()->Get(body_json(created)["events"].get<std::string>() + "?rate=0");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200);
    const auto events = parse_events(res->body);
    ASSERT_FALSE(events.empty());
    ASSERT_EQ(events.back().event, "summary");
    const json summary = json::parse(events.back().data);
    EXPECT_EQ(summary["outcome"], "finished") << extra.dump();
    const std::uint32_t outcome_cycle = summary["cycles"];
    std::uint32_t last_frame = 0;
    int with_role = 0, positioned_after = 0;
    for (const auto& event : events) {
      if (event.event != "frame") continue;
      const json frame = json::parse(event.data);
      last_frame = frame["cycle"];
      for (const json& player : frame["players"]) {
        with_role += player.contains("teamRole");
        positioned_after += frame["cycle"].get<std::uint32_t>() > outcome_cycle && player.contains("positioning");
      }
    }
    EXPECT_EQ(last_frame, 600u) << extra.dump();  // the default timeLimit
    EXPECT_GT(outcome_cycle, 0u);
    EXPECT_LT(outcome_cycle, last_frame);
    EXPECT_GT(with_role, 0) << extra.dump();
    EXPECT_GT(positioned_after, 0) << extra.dump();
  }
}

TEST_F(Streams, PreviewCanUseALibraryScenario) {
  write_file(library_ / "corner.blocked.scenario.json",
             read_file(SETPLAY_SOURCE_DIR "/setplays/thesis_corner.blocked.scenario.json"));
  write_file(library_ / "broken.scenario.json", "{ nope");
  auto created = post_json("/api/preview", {{"text", thesis_corner()}, {"libraryScenario", "corner.blocked"}});
  ASSERT_TRUE(created);
  ASSERT_EQ(created->status, 200) << created->body;
  auto res = client()->Get(body_json(created)["events"].get<std::string>() + "?rate=0");
  ASSERT_TRUE(res);
  auto events = parse_events(res->body);
  ASSERT_FALSE(events.empty());
  EXPECT_EQ(events.back().event, "summary");

  struct Case {
    json scenario;
    int status;
  };
  for (const auto& c : std::vector<Case>{{"nothing", 404}, {"../etc", 400}, {"broken", 422}, {7, 400}}) {
    auto refused = post_json("/api/preview", {{"text", thesis_corner()}, {"libraryScenario", c.scenario}});
    ASSERT_TRUE(refused);
    EXPECT_EQ(refused->status, c.status) << c.scenario << " " << refused->body;
  }
  auto both = post_json("/api/preview", {{"text", thesis_corner()}, {"libraryScenario", "corner.blocked"},
                                         {"scenario", json::object()}});
  EXPECT_EQ(both->status, 400);
}

TEST_F(Streams, PreviewFramesArePacedAndAClosedStreamStopsTheRun) {
  auto created = post_json("/api/preview", {{"text", thesis_corner()}});
  ASSERT_EQ(created->status, 200) << created->body;
  const std::string events_url = body_json(created)["events"];
  // At 2 frames a second the run would take minutes; the reader leaves after one frame.
  SseReader reader(server_->port(), events_url + "?rate=2");
  ASSERT_TRUE(reader.wait_for("event: frame")) << reader.text();
  reader.close();
  EXPECT_EQ(reader.text().find("event: summary"), std::string::npos);
}

// With only 4 workers, abandoned slow streams must give their workers back: if a run went
// on after its client left, the fifth stream and the last request would never be served.
class FewWorkers : public ServerTest {
  void customize(ServerOptions& options) override { options.worker_threads = 4; }
};

TEST_F(FewWorkers, AbandonedPreviewStreamsFreeTheirWorkers) {
  auto created = post_json("/api/preview", {{"text", thesis_corner()}});
  ASSERT_EQ(created->status, 200) << created->body;
  // At 1 frame a second a run lasts 45 s, longer than a reader waits.
  const std::string events_url = body_json(created)["events"].get<std::string>() + "?rate=1";
  for (int i = 0; i < 6; ++i) {
    SseReader reader(server_->port(), events_url);
    ASSERT_TRUE(reader.wait_for("event: frame")) << "stream " << i << " was never served";
    reader.close();
  }
  auto res = client()->Get("/api/profiles");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
}

TEST(PreviewRegistryRun, AnEmitterReturningFalseStopsTheEngine) {
  PreviewRegistry registry(std::chrono::minutes(1));
  const std::string id = registry.create({{"text", thesis_corner()}});
  auto preview = registry.find(id);
  ASSERT_NE(preview, nullptr);
  int lines = 0;
  PreviewRunResult result = PreviewRegistry::run(*preview, [&](std::string_view, const std::string&) {
    return ++lines < 3;
  });
  EXPECT_TRUE(result.stopped);
  EXPECT_FALSE(result.summary_sent);
  EXPECT_EQ(lines, 3);
  EXPECT_EQ(registry.find("p-unknown"), nullptr);
}

TEST(PreviewRegistryExpiry, ExpiredPreviewsAreGone) {
  PreviewRegistry registry(std::chrono::milliseconds(1));
  const std::string id = registry.create({{"text", thesis_corner()}});
  std::this_thread::sleep_for(std::chrono::milliseconds(20));
  EXPECT_EQ(registry.find(id), nullptr);
}


// ------------------------------------------------------------- the real process

TEST(ServeProcess, PrintsItsUrlServesAndStopsCleanlyOnSigterm) {
  ASSERT_TRUE(std::filesystem::exists(SETPLAY_BIN)) << "the setplay program is part of the build";
  auto library = make_temp_dir("setplay-serve-");
  write_file(library / "corner.setplay", thesis_corner());
  int out[2];
  ASSERT_EQ(::pipe(out), 0);
  pid_t pid = ::fork();
  ASSERT_GE(pid, 0);
  if (pid == 0) {
    ::dup2(out[1], 1);
    ::close(out[0]);
    ::close(out[1]);
    const std::string library_arg = library.string();
    ::execl(SETPLAY_BIN, SETPLAY_BIN, "serve", "--port", "0", "--library", library_arg.c_str(), "--web",
            library_arg.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  ::close(out[1]);
  std::string line;
  char c;
  while (::read(out[0], &c, 1) == 1 && c != '\n') line += c;
  ::close(out[0]);
  std::smatch match;
  // The address carries a fresh random token (48 hex digits), which the API needs.
  ASSERT_TRUE(std::regex_match(line, match, std::regex(R"(Setplay editor: http://127\.0\.0\.1:(\d+)/\?token=([0-9a-f]{48}))")))
      << line;
  const int port = std::stoi(match[1]);
  const std::string token = match[2];
  EXPECT_GT(port, 0);

  httplib::Client client("127.0.0.1", port);
  auto refused = client.Get("/api/library");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 401);
  auto listed = client.Get("/api/library?token=" + token);
  ASSERT_TRUE(listed);
  EXPECT_EQ(listed->status, 200);
  EXPECT_EQ(body_json(listed)["files"][0]["name"], "corner");
  SseReader events(port, "/api/library/events", {{"Authorization", "Bearer " + token}});
  ASSERT_TRUE(events.wait_for(": connected"));

  ::kill(pid, SIGTERM);
  int status = 0;
  pid_t waited = 0;
  for (int i = 0; i < 300 && waited == 0; ++i) {  // 15 s, then it counts as hung
    waited = ::waitpid(pid, &status, WNOHANG);
    if (waited == 0) std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  if (waited == 0) {
    ::kill(pid, SIGKILL);
    ::waitpid(pid, &status, 0);
    FAIL() << "setplay serve did not stop on SIGTERM";
  }
  ASSERT_EQ(waited, pid);
  EXPECT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 0);
  EXPECT_TRUE(events.wait_finished(std::chrono::seconds(10)));
  std::filesystem::remove_all(library);
}

}  // namespace
}  // namespace setplay::server::testing
