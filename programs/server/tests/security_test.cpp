// The server against a hostile page and a hostile network (issue 12): cross-origin writes
// and DNS rebinding (D3), chunked bodies past the limit (D4), range amplification (D5),
// deep JSON (D1), numbers that do not fit (D11), slow and greedy clients and preview
// memory (D7), a killed writer's temporary files (D15) and the inotify watcher.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <mutex>
#include <thread>

#include "library_store.hpp"
#include "preview_registry.hpp"
#include "raw_socket.hpp"
#include "request_guard.hpp"
#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

using Clock = std::chrono::steady_clock;

// True when the server closed (or reset) the connection within `timeout`.
bool closed_by_peer(int fd, std::chrono::milliseconds timeout) {
  timeval tv{0, 100'000};
  ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
  const auto until = Clock::now() + timeout;
  char buffer[4096];
  while (Clock::now() < until) {
    ssize_t n = ::recv(fd, buffer, sizeof buffer, 0);
    if (n == 0) return true;
    if (n < 0 && errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return true;
  }
  return false;
}

class Security : public ServerTest {
 protected:
  // A GET that gives up as soon as it sees an event stream (which would never end).
  httplib::Result get_unless_stream(const std::string& path, const httplib::Headers& headers) const {
    auto body = std::make_shared<std::string>();
    auto res = client()->Get(path, headers, [body](const char* data, std::size_t size) {
      body->append(data, size);
      return body->find("retry:") == std::string::npos;
    });
    if (res) res->body = *body;
    return res;
  }

  std::string authority() const { return "127.0.0.1:" + std::to_string(server_->port()); }
  std::string own_origin() const { return "http://" + authority(); }

  httplib::Result post(const std::string& path, const std::string& body, const std::string& type,
                       const httplib::Headers& headers = {}) const {
    return client()->Post(path, headers, body, type);
  }
};

// ------------------------------------------------------------------ D3: origin and host

TEST_F(Security, TheIssuesCrossOriginTextPlainPostCreatesNothing) {
  auto res = post("/api/library", R"j({"name":"pwned","text":"x"})j", "text/plain",
                  {{"Origin", "http://evil.example"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 403) << res->body;
  EXPECT_TRUE(body_json(res).contains("error"));
  EXPECT_FALSE(std::filesystem::exists(library_ / "pwned.setplay"));
}

TEST_F(Security, AForeignOriginIsRefusedOnEveryWriteEvenAsJson) {
  write_file(library_ / "corner.setplay", "old");
  const httplib::Headers evil = {{"Origin", "http://evil.example"}};
  auto create = post("/api/library", R"j({"name":"pwned","text":"x"})j", "application/json", evil);
  ASSERT_TRUE(create);
  EXPECT_EQ(create->status, 403);
  auto other_port = post("/api/parse", R"j({"text":"(setplay :name a)"})j", "application/json",
                         {{"Origin", "http://127.0.0.1:1"}});
  ASSERT_TRUE(other_port);
  EXPECT_EQ(other_port->status, 403) << "another port of this machine is another origin";
  auto null_origin = post("/api/parse", R"j({"text":"x"})j", "application/json", {{"Origin", "null"}});
  ASSERT_TRUE(null_origin);
  EXPECT_EQ(null_origin->status, 403);
  httplib::Headers put_headers = evil;
  put_headers.emplace("If-Match", "*");
  auto put = client()->Put("/api/library/corner", put_headers, "new", "text/plain");
  ASSERT_TRUE(put);
  EXPECT_EQ(put->status, 403);
  auto del = client()->Delete("/api/library/corner", evil);
  ASSERT_TRUE(del);
  EXPECT_EQ(del->status, 403);
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "old");
  EXPECT_FALSE(std::filesystem::exists(library_ / "pwned.setplay"));
}

TEST_F(Security, SecFetchSiteOtherThanSameOriginIsRefused) {
  for (const char* site : {"cross-site", "same-site"}) {
    auto res = post("/api/library", R"j({"name":"pwned","text":"x"})j", "application/json",
                    {{"Sec-Fetch-Site", site}});
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 403) << site;
    EXPECT_NE(body_json(res)["error"].get<std::string>().find("Sec-Fetch-Site"), std::string::npos);
  }
  EXPECT_FALSE(std::filesystem::exists(library_ / "pwned.setplay"));
}

// What the web editor sends (programs/web/src/api.js: fetch with Content-Type: application/json).
TEST_F(Security, TheEditorsOwnRequestsStillPass) {
  const httplib::Headers browser = {{"Origin", own_origin()}, {"Sec-Fetch-Site", "same-origin"}};
  auto created = post("/api/library", R"j({"name":"mine","text":"(setplay :name a)"})j", "application/json", browser);
  ASSERT_TRUE(created);
  EXPECT_EQ(created->status, 201) << created->body;
  httplib::Headers put_headers = browser;
  put_headers.emplace("If-Match", created->get_header_value("ETag"));
  auto saved = client()->Put("/api/library/mine", put_headers, R"j({"text":"(setplay :name b)"})j", "application/json");
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->status, 200) << saved->body;
  auto parsed = post("/api/parse", R"j({"text":"(setplay :name b)"})j", "application/json; charset=utf-8",
                     {{"Origin", "http://localhost:" + std::to_string(server_->port())}, {"Sec-Fetch-Site", "same-origin"}});
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->status, 200) << parsed->body;
  auto removed = client()->Delete("/api/library/mine", browser);
  ASSERT_TRUE(removed);
  EXPECT_EQ(removed->status, 200);
}

TEST_F(Security, ANonBrowserClientWithoutOriginIsAllowed) {
  auto res = post("/api/library", R"j({"name":"fromcurl","text":"x"})j", "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 201) << res->body;
}

TEST_F(Security, JsonRoutesRefuseOtherContentTypesWith415) {
  for (const std::string path : {"/api/parse", "/api/validate", "/api/format", "/api/preview", "/api/library"}) {
    for (const std::string type : {"text/plain", "application/x-www-form-urlencoded", "multipart/form-data"}) {
      auto res = post(path, R"j({"name":"form","text":"(setplay :name a)"})j", type);
      ASSERT_TRUE(res) << path;
      EXPECT_EQ(res->status, 415) << path << " " << type;
      EXPECT_NE(body_json(res)["error"].get<std::string>().find("application/json"), std::string::npos);
    }
  }
  auto none = client()->Post("/api/parse", httplib::Headers{}, std::string(R"j({"text":"x"})j"), "");
  ASSERT_TRUE(none);
  EXPECT_EQ(none->status, 415);
  EXPECT_FALSE(std::filesystem::exists(library_ / "form.setplay"));
}

TEST_F(Security, CompressedBodiesAre415) {
  auto res = post("/api/parse", "\x1f\x8b", "application/json", {{"Content-Encoding", "gzip"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 415);
}

TEST_F(Security, AForeignHostIs421OnEveryMethodIncludingReads) {
  write_file(library_ / "corner.setplay", "old");
  const httplib::Headers rebound = {{"Host", "attacker.example:" + std::to_string(server_->port())}};
  for (const std::string path : {"/api/library", "/api/library/corner", "/", "/api/profiles", "/api/library/events"}) {
    auto res = get_unless_stream(path, rebound);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 421) << path;
    EXPECT_NE(body_json(res)["error"].get<std::string>().find("attacker.example"), std::string::npos);
  }
  httplib::Headers put_headers = rebound;
  put_headers.emplace("If-Match", "*");
  auto put = client()->Put("/api/library/corner", put_headers, "new", "text/plain");
  ASSERT_TRUE(put);
  EXPECT_EQ(put->status, 421);
  auto del = client()->Delete("/api/library/corner", rebound);
  ASSERT_TRUE(del);
  EXPECT_EQ(del->status, 421);
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "old");
}

TEST_F(Security, LoopbackNamesWithOurPortAreAllowedAndOtherPortsAreNot) {
  const std::string port = std::to_string(server_->port());
  for (const std::string& host : {"127.0.0.1:" + port, "localhost:" + port, "LocalHost:" + port, "[::1]:" + port}) {
    auto res = client()->Get("/api/library", {{"Host", host}});
    ASSERT_TRUE(res) << host;
    EXPECT_EQ(res->status, 200) << host;
  }
  for (const std::string& host : {std::string("127.0.0.1:1"), std::string("localhost"), "127.0.0.1:" + port + "x",
                                  "evil.localhost.example:" + port}) {
    auto res = client()->Get("/api/library", {{"Host", host}});
    ASSERT_TRUE(res) << host;
    EXPECT_EQ(res->status, 421) << host;
  }
}

TEST_F(Security, EventStreamsAreNotStartedForOtherSites) {
  auto library = get_unless_stream("/api/library/events", {{"Sec-Fetch-Site", "cross-site"}});
  ASSERT_TRUE(library);
  EXPECT_EQ(library->status, 403);
  auto created = post_json("/api/preview", {{"text", thesis_corner()}});
  ASSERT_EQ(created->status, 200) << created->body;
  auto preview = get_unless_stream(body_json(created)["events"].get<std::string>(), {{"Origin", "http://evil.example"}});
  ASSERT_TRUE(preview);
  EXPECT_EQ(preview->status, 403);
}

TEST_F(Security, NoPermissiveCorsHeaders) {
  auto get = client()->Get("/api/library", {{"Origin", "http://evil.example"}});
  ASSERT_TRUE(get);
  EXPECT_FALSE(get->has_header("Access-Control-Allow-Origin"));
  auto options = client()->Options("/api/library", {{"Origin", "http://evil.example"},
                                                    {"Access-Control-Request-Method", "POST"}});
  ASSERT_TRUE(options);
  EXPECT_FALSE(options->has_header("Access-Control-Allow-Origin"));
  EXPECT_FALSE(options->has_header("Access-Control-Allow-Methods"));
}

// Issue 23, item 8: a page of another origin could frame the whole editor.
TEST_F(Security, EveryResponseForbidsFramingAndForeignScripts) {
  auto created = post_json("/api/preview", {{"text", thesis_corner()}});
  ASSERT_EQ(created->status, 200);
  auto stranger = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
  std::vector<std::pair<std::string, httplib::Result>> replies;
  replies.emplace_back("the page", client()->Get("/"));
  replies.emplace_back("a script", client()->Get("/src/app.js"));
  replies.emplace_back("a missing file", client()->Get("/nowhere.html"));
  replies.emplace_back("JSON", client()->Get("/api/profiles"));
  replies.emplace_back("an API error", client()->Get("/api/library/missing"));
  replies.emplace_back("a refusal before routing", stranger->Get("/api/profiles"));
  for (const auto& [what, res] : replies) {
    ASSERT_TRUE(res) << what;
    EXPECT_EQ(res->get_header_value("X-Frame-Options"), "DENY") << what;
    const std::string policy = res->get_header_value("Content-Security-Policy");
    EXPECT_NE(policy.find("frame-ancestors 'none'"), std::string::npos) << what << ": " << policy;
    EXPECT_NE(policy.find("script-src 'self';"), std::string::npos) << what << ": " << policy;
    EXPECT_EQ(policy.find("unsafe-eval"), std::string::npos) << what;
    EXPECT_EQ(res->get_header_value("X-Content-Type-Options"), "nosniff") << what;
  }
  // An event stream's head, read off the socket (the stream itself never ends).
  int fd = connect_raw(server_->port());
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(send_all(fd, "GET " + body_json(created)["events"].get<std::string>() + "?rate=1 HTTP/1.1\r\n" +
                               auth_line() + "Host: " + authority() + "\r\n\r\n"));
  const std::string head = read_response_head(fd, std::chrono::seconds(5));
  ::close(fd);
  EXPECT_EQ(head.rfind("HTTP/1.1 200", 0), 0u) << head;
  EXPECT_NE(head.find("X-Frame-Options: DENY"), std::string::npos) << head;
  EXPECT_NE(head.find("frame-ancestors 'none'"), std::string::npos) << head;
}

TEST(RequestGuardRules, HostWithARealNameAllowsThatNameAndLoopback) {
  RequestGuard guard("Editor.LAN", 8080, 1 << 20);
  EXPECT_TRUE(guard.authority_allowed("editor.lan:8080"));
  EXPECT_TRUE(guard.authority_allowed("localhost:8080"));
  EXPECT_FALSE(guard.authority_allowed("editor.lan:8081"));
  EXPECT_FALSE(guard.authority_allowed("other.lan:8080"));
  EXPECT_TRUE(guard.origin_allowed("http://editor.lan:8080"));
  EXPECT_FALSE(guard.origin_allowed("https://editor.lan:8080"));
  EXPECT_FALSE(guard.origin_allowed("http://editor.lan:8080.evil.example"));

  RequestGuard any("0.0.0.0", 80, 1 << 20);
  EXPECT_TRUE(any.authority_allowed("192.168.1.20"));  // port 80 may be left out
  EXPECT_TRUE(any.authority_allowed("[fe80::1]:80"));
  EXPECT_FALSE(any.authority_allowed("rebind.example"));

  RequestGuard v6("::1", 9000, 1 << 20);
  EXPECT_TRUE(v6.authority_allowed("[::1]:9000"));
}

TEST(RequestGuardRules, OnlyStreamGetsCountAsStartingWork) {
  EXPECT_TRUE(changes_state_or_starts_work("POST", "/api/parse"));
  EXPECT_TRUE(changes_state_or_starts_work("DELETE", "/api/library/x"));
  EXPECT_TRUE(changes_state_or_starts_work("GET", "/api/library/events"));
  EXPECT_TRUE(changes_state_or_starts_work("GET", "/api/preview/p123/events"));
  EXPECT_FALSE(changes_state_or_starts_work("GET", "/api/library/corner"));
  EXPECT_FALSE(changes_state_or_starts_work("GET", "/api/preview/a/b/events"));
  EXPECT_FALSE(changes_state_or_starts_work("HEAD", "/"));
}

// ------------------------------------------------------------------ D4: chunked bodies

TEST_F(Security, AChunkedBodyOverTheLimitIs413WithoutReadingItAll) {
  int fd = connect_raw(server_->port());
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(send_all(fd, "POST /api/parse HTTP/1.1\r\n" + auth_line() + "Host: " + authority() +
                               "\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n"));
  // 64 MiB in 1 MiB chunks, sent while the answer is awaited; the server stops reading at 8 MiB.
  std::atomic<std::size_t> sent{0};
  std::thread sender([&] {
    const std::string chunk = "100000\r\n" + std::string(1u << 20, ' ') + "\r\n";
    if (!send_all(fd, "100000\r\n{\"text\":\"" + std::string((1u << 20) - 9, ' ') + "\r\n")) return;
    for (int i = 1; i < 64; ++i) {
      if (!send_all(fd, chunk)) return;
      sent += 1u << 20;
    }
    send_all(fd, "0\r\n\r\n");
    sent += 1;
  });
  const std::string head = read_response_head(fd, std::chrono::seconds(20));
  ::shutdown(fd, SHUT_RDWR);  // unblocks the sender
  sender.join();
  ::close(fd);
  EXPECT_EQ(head.rfind("HTTP/1.1 413", 0), 0u) << head.substr(0, 200);
  EXPECT_LT(sent.load(), 63u << 20) << "the whole body was read";
  auto after = client()->Get("/api/profiles");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

// httplib read and dropped a declared body of any size before answering 413.
TEST_F(Security, AHugeDeclaredBodyIsRefusedBeforeAnyOfItIsRead) {
  int fd = connect_raw(server_->port());
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(send_all(fd, "POST /api/parse HTTP/1.1\r\n" + auth_line() + "Host: " + authority() +
                               "\r\nContent-Type: application/json\r\nContent-Length: 1073741824\r\n\r\n{"));
  const std::string head = read_response_head(fd, std::chrono::seconds(2));
  EXPECT_EQ(head.rfind("HTTP/1.1 413", 0), 0u) << head;
  EXPECT_TRUE(closed_by_peer(fd, std::chrono::seconds(2)));
  ::close(fd);
}

TEST_F(Security, ASmallChunkedBodyIsStillRead) {
  int fd = connect_raw(server_->port());
  ASSERT_GE(fd, 0);
  const std::string body = R"j({"text":"(setplay :name a)"})j";
  char size[16];
  std::snprintf(size, sizeof size, "%zx", body.size());
  ASSERT_TRUE(send_all(fd, "POST /api/validate HTTP/1.1\r\n" + auth_line() + "Host: " + authority() +
                               "\r\nContent-Type: application/json\r\nTransfer-Encoding: chunked\r\n\r\n" +
                               size + "\r\n" + body + "\r\n0\r\n\r\n"));
  const std::string head = read_response_head(fd, std::chrono::seconds(10));
  ::close(fd);
  EXPECT_EQ(head.rfind("HTTP/1.1 200", 0), 0u) << head;
}

// ------------------------------------------------------------------------ D5: ranges

TEST_F(Security, ThousandsOfRangesGetTheWholeFileOnce) {
  std::string ranges = "bytes=0-";
  for (int i = 1; i < 2000; ++i) ranges += ",0-";
  const std::string file = read_file(web_ / "src" / "app.js");
  auto res = client()->Get("/src/app.js", {{"Range", ranges}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->body, file);
  auto api = client()->Get("/api/profiles", {{"Range", ranges}});
  ASSERT_TRUE(api);
  EXPECT_EQ(api->status, 200);
  EXPECT_TRUE(json::accept(api->body));
  auto two = client()->Get("/src/app.js", {{"Range", "bytes=0-1,3-4"}});
  ASSERT_TRUE(two);
  EXPECT_EQ(two->status, 200);
  EXPECT_EQ(two->body, file);
}

TEST_F(Security, OneRangeOfAStaticFileIs206AndApiResponsesIgnoreRanges) {
  const std::string file = read_file(web_ / "src" / "app.js");
  auto part = client()->Get("/src/app.js", {{"Range", "bytes=7-11"}});
  ASSERT_TRUE(part);
  EXPECT_EQ(part->status, 206);
  EXPECT_EQ(part->body, file.substr(7, 5));
  EXPECT_EQ(part->get_header_value("Content-Range"), "bytes 7-11/" + std::to_string(file.size()));
  auto tail = client()->Get("/src/app.js", {{"Range", "bytes=-3"}});
  ASSERT_TRUE(tail);
  EXPECT_EQ(tail->status, 206);
  EXPECT_EQ(tail->body, file.substr(file.size() - 3));
  auto beyond = client()->Get("/src/app.js", {{"Range", "bytes=100000-"}});
  ASSERT_TRUE(beyond);
  EXPECT_EQ(beyond->status, 416);
  EXPECT_EQ(beyond->get_header_value("Content-Range"), "bytes */" + std::to_string(file.size()));
  auto api = client()->Get("/api/profiles", {{"Range", "bytes=0-10"}});
  ASSERT_TRUE(api);
  EXPECT_EQ(api->status, 200);
  EXPECT_FALSE(api->has_header("Content-Range"));
  EXPECT_TRUE(json::accept(api->body));
}

TEST(SingleByteRange, ParsesOneRangeAndGivesUpOnTheRest) {
  EXPECT_FALSE(single_byte_range("bytes=0-1,2-3", 10));
  EXPECT_FALSE(single_byte_range("items=0-1", 10));
  EXPECT_FALSE(single_byte_range("bytes=5-2", 10));
  EXPECT_FALSE(single_byte_range("bytes=x-", 10));
  auto whole = single_byte_range("bytes=0-", 10);
  ASSERT_TRUE(whole);
  EXPECT_EQ(whole->offset, 0u);
  EXPECT_EQ(whole->length, 10u);
  auto clipped = single_byte_range("bytes=8-100", 10);
  ASSERT_TRUE(clipped);
  EXPECT_EQ(clipped->length, 2u);
  EXPECT_TRUE(single_byte_range("bytes=10-", 10)->unsatisfiable);
}

// --------------------------------------------------------------- D1, D11: JSON bodies

std::string nested_condition_request(int depth) {
  std::string node;
  for (int i = 0; i < depth; ++i) node += R"j({"cond":"not","operands":[)j";
  node += R"j({"cond":"true"})j";
  for (int i = 0; i < depth; ++i) node += "]}";
  return R"j({"kind":"condition","node":)j" + node + "}";
}

TEST_F(Security, DeeplyNestedJsonIs400NamingTheLimitAndTheServerLives) {
  for (int depth : {11000, 70000}) {
    const std::string body = nested_condition_request(depth);
    for (const std::string path : {"/api/format", "/api/preview", "/api/parse"}) {
      auto res = post(path, body, "application/json");
      ASSERT_TRUE(res) << path << " depth " << depth << ": the server died";
      EXPECT_EQ(res->status, 400) << path << " " << res->body.substr(0, 200);
      EXPECT_NE(body_json(res)["error"].get<std::string>().find(std::to_string(max_json_depth)), std::string::npos)
          << res->body.substr(0, 200);
    }
    // A scenario is dumped again for the engine: nesting there was the second crash.
    const std::string scenario = std::string(static_cast<std::size_t>(depth), '[') +
                                 std::string(static_cast<std::size_t>(depth), ']');
    auto res = post("/api/preview", R"j({"text":")j" + std::string("(setplay :name a)") + R"j(","scenario":{"x":)j" +
                                        scenario + "}}",
                    "application/json");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400);
  }
  // Depth within the limit still works.
  auto ok = post("/api/format", nested_condition_request(20), "application/json");
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200) << ok->body.substr(0, 300);
  auto alive = client()->Get("/api/profiles");
  ASSERT_TRUE(alive);
  EXPECT_EQ(alive->status, 200);
}

TEST_F(Security, ANumberThatDoesNotFitIs400Not500) {
  for (const std::string body : {R"j({"text":1e999})j", R"j({"text":"x","profile":-1e400})j",
                                 R"j({"text":"(setplay :name a)","seed":1e999})j"}) {
    auto res = post("/api/parse", body, "application/json");
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << body << " -> " << res->body;
  }
}

TEST(JsonNesting, CountsBracketsOutsideStringsOnly) {
  EXPECT_FALSE(json_nesting_exceeds(R"j({"a":[[1]]})j", 3));
  EXPECT_TRUE(json_nesting_exceeds(R"j({"a":[[[1]]]})j", 3));
  EXPECT_FALSE(json_nesting_exceeds(R"j({"a":"[[[[[[\"[[[["})j", 1));
  EXPECT_FALSE(json_nesting_exceeds(R"j([1],[2],[3])j", 1));
}

// ------------------------------------------------------------ D7: previews and clients

TEST(PreviewMemory, KeptRequestsAreBoundedInBytesAndTheOldestGo) {
  const std::string text = thesis_corner();
  const std::size_t one = json{{"text", text}}.dump().size();
  PreviewRegistry registry(std::chrono::minutes(1), 256, one * 3 + one / 2);
  std::vector<std::string> ids;
  for (int i = 0; i < 6; ++i) {
    ids.push_back(registry.create({{"text", text}}));
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  EXPECT_LE(registry.kept_bytes(), one * 3 + one / 2);
  EXPECT_EQ(registry.find(ids[0]), nullptr);
  EXPECT_EQ(registry.find(ids[2]), nullptr);
  EXPECT_NE(registry.find(ids[5]), nullptr);
  EXPECT_NE(registry.find(ids[3]), nullptr);
}

TEST(PreviewMemory, ARequestLargerThanTheWholeBudgetIsRefused) {
  PreviewRegistry registry(std::chrono::minutes(1), 256, 100);
  EXPECT_THROW(registry.create({{"text", thesis_corner()}}), std::exception);
  EXPECT_EQ(registry.kept_bytes(), 0u);
}

// Many clients that never finish their headers, plus preview streams holding workers:
// an ordinary request is still answered within a second.
TEST_F(Security, TwoHundredSlowHeaderClientsAndOpenStreamsDoNotStopService) {
  auto created = post_json("/api/preview", {{"text", thesis_corner()}});
  ASSERT_EQ(created->status, 200) << created->body;
  const std::string events = body_json(created)["events"].get<std::string>() + "?rate=1";
  std::vector<int> streams;
  for (int i = 0; i < 20; ++i) {
    int fd = connect_raw(server_->port());
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(send_all(fd, "GET " + events + " HTTP/1.1\r\n" + auth_line() + "Host: " + authority() + "\r\n\r\n"));
    streams.push_back(fd);
  }
  std::vector<int> slow;
  for (int i = 0; i < 200; ++i) {
    int fd = connect_raw(server_->port());
    ASSERT_GE(fd, 0) << "connection " << i;
    ASSERT_TRUE(send_all(fd, "GET /api/profiles HTTP/1.1\r\n" + auth_line() + "Host: " + authority() + "\r\nX-Slow: "));
    slow.push_back(fd);
  }
  for (int fd : streams) EXPECT_NE(read_response_head(fd, std::chrono::seconds(5)).find("200"), std::string::npos);
  for (int round = 0; round < 3; ++round) {
    const auto begin = Clock::now();
    auto c = client();
    c->set_read_timeout(1, 0);
    auto res = c->Get("/api/profiles");
    const auto took = Clock::now() - begin;
    ASSERT_TRUE(res) << "no answer within 1 s";
    EXPECT_EQ(res->status, 200);
    EXPECT_LT(took, std::chrono::seconds(1));
  }
  for (int fd : slow) ::close(fd);
  for (int fd : streams) ::close(fd);
}

// Workers waiting for a slow client's headers used to keep stop() waiting for their
// read timeout (5 s), and Ctrl-C with them.
TEST_F(Security, StopDoesNotWaitForSlowClients) {
  std::vector<int> slow;
  for (int i = 0; i < 50; ++i) {
    int fd = connect_raw(server_->port());
    ASSERT_GE(fd, 0);
    ASSERT_TRUE(send_all(fd, "GET /api/profiles HTTP/1.1\r\n" + auth_line() + "Host: " + authority() + "\r\nX-Slow: "));
    slow.push_back(fd);
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(300));  // each has a worker reading
  const auto begin = Clock::now();
  server_->stop();
  EXPECT_LT(Clock::now() - begin, std::chrono::seconds(2));
  for (int fd : slow) ::close(fd);
}

class ShortTimeouts : public ServerTest {
  void customize(ServerOptions& options) override {
    options.header_timeout = std::chrono::milliseconds(600);
    options.body_timeout = std::chrono::milliseconds(600);
  }
};

TEST_F(ShortTimeouts, ASlowHeaderSenderIsCutOff) {
  int fd = connect_raw(server_->port());
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(send_all(fd, "GET /api/profiles HTTP/1.1\r\n"));
  // One header line every 150 ms: each read is quick, the request never completes.
  bool cut = false;
  const auto begin = Clock::now();
  for (int i = 0; i < 40 && !cut; ++i) {
    if (!send_all(fd, "X-Drip: " + std::to_string(i) + "\r\n")) cut = true;
    else cut = closed_by_peer(fd, std::chrono::milliseconds(150));
  }
  ::close(fd);
  EXPECT_TRUE(cut) << "still connected after " << std::chrono::duration<double>(Clock::now() - begin).count() << " s";
  auto res = client()->Get("/api/profiles");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
}

TEST_F(ShortTimeouts, ASlowBodySenderGets408) {
  int fd = connect_raw(server_->port());
  ASSERT_GE(fd, 0);
  ASSERT_TRUE(send_all(fd, "POST /api/parse HTTP/1.1\r\n" + auth_line() + "Host: 127.0.0.1:" + std::to_string(server_->port()) +
                               "\r\nContent-Type: application/json\r\nContent-Length: 1000\r\n\r\n{"));
  std::string head;
  for (int i = 0; i < 40 && head.empty(); ++i) {
    if (!send_all(fd, " ")) break;
    head = read_response_head(fd, std::chrono::milliseconds(100));
  }
  ::close(fd);
  EXPECT_EQ(head.rfind("HTTP/1.1 408", 0), 0u) << head;
}

class FewConnections : public ServerTest {
  void customize(ServerOptions& options) override { options.max_connections = 20; }
};

TEST_F(FewConnections, IdleConnectionsBeyondTheCapAreCutOldestFirst) {
  auto open_idle = [&](int count) {
    std::vector<int> fds;
    for (int i = 0; i < count; ++i) {
      int fd = connect_raw(server_->port());
      EXPECT_GE(fd, 0);
      fds.push_back(fd);
    }
    return fds;
  };
  std::vector<int> older = open_idle(20);
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // seen by the watchdog: at the cap
  std::vector<int> newer = open_idle(20);
  std::this_thread::sleep_for(std::chrono::milliseconds(800));
  int older_closed = 0, newer_closed = 0;
  for (int fd : older) older_closed += closed_by_peer(fd, std::chrono::milliseconds(10));
  for (int fd : newer) newer_closed += closed_by_peer(fd, std::chrono::milliseconds(10));
  EXPECT_EQ(older_closed, 20);
  EXPECT_EQ(newer_closed, 0);
  for (int fd : older) ::close(fd);
  for (int fd : newer) ::close(fd);
  auto res = client()->Get("/api/profiles");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
}

// ----------------------------------------------------- D15: a killed writer's leftovers

TEST(StaleTemporaries, AreRemovedOnStartAndNeverListed) {
  auto library = make_temp_dir("setplay-stale-");
  write_file(library / "corner.setplay", "x");
  // A PID that cannot exist (above pid_max), one of a live process (ours: an earlier owner
  // of this PID, so stale as well), and one of a live other process, fresh: kept.
  write_file(library / ".corner.setplay.tmp-999999999-abc123", "partial");
  write_file(library / (".corner.setplay.tmp-" + std::to_string(::getpid()) + "-abc127"), "partial");
  write_file(library / ".corner.setplay.tmp-1-abc103", "a live writer (pid 1)");
  write_file(library / ".notes.txt", "not ours");
  LibraryStore store(library);
  ASSERT_EQ(store.list().size(), 1u);
  EXPECT_EQ(store.remove_stale_temporaries(), 2u);
  EXPECT_FALSE(std::filesystem::exists(library / ".corner.setplay.tmp-999999999-abc123"));
  EXPECT_TRUE(std::filesystem::exists(library / ".corner.setplay.tmp-1-abc103"));
  EXPECT_TRUE(std::filesystem::exists(library / ".notes.txt"));
  // Old enough, a live writer's file goes too.
  std::filesystem::last_write_time(library / ".corner.setplay.tmp-1-abc103",
                                   std::filesystem::file_time_type::clock::now() - std::chrono::hours(2));
  EXPECT_EQ(store.remove_stale_temporaries(), 1u);
  std::filesystem::remove_all(library);
}

TEST_F(Security, TheServerCleansStaleTemporariesWhenItStarts) {
  server_->stop();
  write_file(library_ / ".corner.setplay.tmp-999999999-abc123", "partial");
  ServerOptions options;
  options.port = 0;
  options.library_dir = library_;
  EditorServer again(options);
  const Result<void> bound = again.bind();
  ASSERT_TRUE(bound) << bound.error().message;
  EXPECT_FALSE(std::filesystem::exists(library_ / ".corner.setplay.tmp-999999999-abc123"));
}

// --------------------------------------------------------------- the inotify watcher

class NoPolling : public ServerTest {
  // A poll an hour apart: only inotify can report the change in time.
  void customize(ServerOptions& options) override { options.library_poll_interval = std::chrono::hours(1); }
};

TEST_F(NoPolling, AnExternalWriteIsAnnouncedThroughInotify) {
  LibraryStore store(library_);
  LibraryWatcher watcher(store, std::chrono::hours(1));
  watcher.start();
  ASSERT_TRUE(watcher.uses_inotify());
  const auto before = watcher.latest_sequence();
  // An editor's save: a temporary file renamed over the name.
  write_file(library_ / ".edit.tmp", "(setplay :name a)");
  std::filesystem::rename(library_ / ".edit.tmp", library_ / "edited.setplay");
  auto events = watcher.wait_for_events(before, std::chrono::milliseconds(3000));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "created");
  EXPECT_EQ(events[0].info.name, "edited");
  write_file(library_ / "edited.setplay", "(setplay :name b)");
  events = watcher.wait_for_events(events[0].sequence, std::chrono::milliseconds(3000));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "changed");
  std::filesystem::remove(library_ / "edited.setplay");
  events = watcher.wait_for_events(events[0].sequence, std::chrono::milliseconds(3000));
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].kind, "deleted");
  watcher.stop();

  // The server's own watcher, through the event stream.
  httplib::Client c("127.0.0.1", server_->port());
  c.set_default_headers({{"Authorization", bearer()}});
  std::mutex mutex;
  std::string received;
  std::thread reader([&] {
    c.set_read_timeout(10, 0);
    const auto until = Clock::now() + std::chrono::seconds(5);
    c.Get("/api/library/events", [&](const char* data, std::size_t size) {
      std::lock_guard lock(mutex);
      received.append(data, size);
      return received.find("\"name\":\"outside\"") == std::string::npos && Clock::now() < until;
    });
  });
  // Written once the stream is listening: changes before that are not announced.
  for (int i = 0; i < 100; ++i) {
    {
      std::lock_guard lock(mutex);
      if (received.find(": connected") != std::string::npos) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  write_file(library_ / "outside.setplay", "x");
  reader.join();
  EXPECT_NE(received.find("event: created"), std::string::npos) << received;
}

}  // namespace
}  // namespace setplay::server::testing
