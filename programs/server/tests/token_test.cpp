// Another process or user of the machine (issue 23, item 3): every API request and event
// stream needs the server's token, shown as "Authorization: Bearer T", ?token=T or the
// cookie the page gets; the page itself and its files need none.
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <regex>
#include <thread>

#include "request_guard.hpp"
#include "server_fixture.hpp"
#include "sse_reader.hpp"

namespace setplay::server::testing {
namespace {

class Token : public ServerTest {
 protected:
  // A client of this machine that does not know the token.
  std::unique_ptr<httplib::Client> stranger() const {
    auto c = std::make_unique<httplib::Client>("127.0.0.1", server_->port());
    c->set_read_timeout(10, 0);
    return c;
  }
  void expect_refused(const httplib::Result& res, const std::string& what) const {
    ASSERT_TRUE(res) << what;
    EXPECT_EQ(res->status, 401) << what << ": " << res->body;
    const json body = body_json(res);
    ASSERT_TRUE(body.is_object() && body.contains("error")) << what << ": " << res->body;
    EXPECT_NE(body["error"].get<std::string>().find("token"), std::string::npos) << what;
    EXPECT_EQ(res->get_header_value("WWW-Authenticate"), "Bearer") << what;
  }
};

TEST_F(Token, EveryRouteFamilyRefusesAClientWithoutTheTokenWith401) {
  write_file(library_ / "corner.setplay", thesis_corner());
  const std::string parse_body = json{{"text", thesis_corner()}}.dump();
  struct Case {
    std::string method, path, body;
  };
  const std::vector<Case> cases = {
      {"GET", "/api/profiles", ""},
      {"GET", "/api/library", ""},
      {"GET", "/api/library/corner", ""},
      {"POST", "/api/library", R"j({"name":"made","text":"(setplay :name a)"})j"},
      {"PUT", "/api/library/corner", R"j({"text":"(setplay :name a)"})j"},
      {"DELETE", "/api/library/corner", ""},
      {"POST", "/api/parse", parse_body},
      {"POST", "/api/validate", parse_body},
      {"POST", "/api/format", parse_body},
      {"POST", "/api/edit", parse_body},
      {"POST", "/api/export", parse_body},
      {"POST", "/api/render", parse_body},
      {"POST", "/api/template", R"j({"name":"x"})j"},
      {"POST", "/api/scenario/edit", R"j({"command":{}})j"},
      {"POST", "/api/strategy/edit", R"j({"text":"{}","command":{}})j"},
      {"POST", "/api/strategy/targets", R"j({"text":"{}","ball":[0,0]})j"},
      {"POST", "/api/preview", parse_body},
      {"POST", "/api/eval", parse_body},
      {"GET", "/api/eval/e1", ""},
      {"DELETE", "/api/eval/e1", ""},
      {"GET", "/api/nowhere", ""},
  };
  auto c = stranger();
  for (const auto& test : cases) {
    const std::string what = test.method + " " + test.path;
    httplib::Headers headers = {{"If-Match", "*"}};
    if (test.method == "GET") expect_refused(c->Get(test.path, headers), what);
    else if (test.method == "POST") expect_refused(c->Post(test.path, headers, test.body, "application/json"), what);
    else if (test.method == "PUT") expect_refused(c->Put(test.path, headers, test.body, "application/json"), what);
    else expect_refused(c->Delete(test.path, headers), what);
  }
  // Nothing was written or deleted.
  EXPECT_EQ(read_file(library_ / "corner.setplay"), thesis_corner());
  EXPECT_FALSE(std::filesystem::exists(library_ / "made.setplay"));

  // The event streams: the library's, and a real preview's and evaluation's (made with
  // the token) opened without it.
  auto preview = post_json("/api/preview", {{"text", thesis_corner()}});
  ASSERT_EQ(preview->status, 200) << preview->body;
  auto eval = post_json("/api/eval", {{"text", thesis_corner()}, {"trials", 2}});
  ASSERT_TRUE(eval);
  ASSERT_EQ(eval->status, 202) << eval->body;
  for (const std::string& stream : {std::string("/api/library/events"), body_json(preview)["events"].get<std::string>(),
                                   body_json(eval)["events"].get<std::string>()}) {
    SseReader reader(server_->port(), stream, {{"Authorization", "Bearer wrong"}});
    ASSERT_TRUE(reader.wait_finished(std::chrono::seconds(10))) << stream << " was opened";
    EXPECT_EQ(reader.status(), 401) << stream;
    EXPECT_EQ(reader.text().find("retry:"), std::string::npos) << stream;
  }
}

TEST_F(Token, AWrongOrPartialTokenIsRefusedToo) {
  auto c = stranger();
  const std::string token = test_token;
  for (const std::string& shown : {std::string("Bearer wrong"), "Bearer " + token.substr(0, token.size() - 1),
                                   "Bearer " + token + "x", "Basic " + token, token, std::string("Bearer ")}) {
    expect_refused(c->Get("/api/library", {{"Authorization", shown}}), shown);
  }
  expect_refused(c->Get("/api/library?token=" + token.substr(1)), "a query token one short");
  expect_refused(c->Get("/api/library", {{"Cookie", "setplay-token-1=" + token}}), "another port's cookie");
}

TEST_F(Token, TheTokenIsTakenAsABearerHeaderAQueryParameterOrTheCookie) {
  auto c = stranger();
  const std::string token = test_token;
  const std::string cookie = "setplay-token-" + std::to_string(server_->port());
  auto expect_accepted = [](const httplib::Result& res, const char* what) {
    ASSERT_TRUE(res) << what;
    EXPECT_EQ(res->status, 200) << what << ": " << res->body;
  };
  expect_accepted(c->Get("/api/profiles", {{"Authorization", "Bearer " + token}}), "bearer");
  expect_accepted(c->Get("/api/profiles", {{"Authorization", "bearer " + token}}), "bearer, lower case");
  expect_accepted(c->Get("/api/profiles?token=" + token), "query");
  expect_accepted(c->Get("/api/profiles", {{"Cookie", "other=1; " + cookie + "=" + token + "; more=2"}}), "cookie");
  SseReader events(server_->port(), "/api/library/events?token=" + token, {{"X-None", "1"}});
  EXPECT_TRUE(events.wait_for(": connected"));
}

TEST_F(Token, ThePageNeedsNoTokenAndSwapsTheOneInItsAddressForAStrictHttpOnlyCookie) {
  auto c = stranger();
  auto plain = c->Get("/");
  ASSERT_TRUE(plain);
  EXPECT_EQ(plain->status, 200);
  EXPECT_FALSE(plain->has_header("Set-Cookie")) << "no token shown, no cookie";
  auto wrong = c->Get("/?token=wrong");
  ASSERT_TRUE(wrong);
  EXPECT_FALSE(wrong->has_header("Set-Cookie"));
  auto page = c->Get(std::string("/?token=") + test_token + "&file=corner");
  ASSERT_TRUE(page);
  EXPECT_EQ(page->status, 200);
  const std::string set_cookie = page->get_header_value("Set-Cookie");
  EXPECT_EQ(set_cookie, "setplay-token-" + std::to_string(server_->port()) + "=" + test_token +
                            "; Path=/; HttpOnly; SameSite=Strict");
  // The token in the address is never passed on to another site.
  EXPECT_EQ(page->get_header_value("Referrer-Policy"), "no-referrer");
  auto with_cookie = c->Get("/api/library", {{"Cookie", set_cookie.substr(0, set_cookie.find(';'))}});
  ASSERT_TRUE(with_cookie);
  EXPECT_EQ(with_cookie->status, 200);
}

class NoToken : public ServerTest {
  void customize(ServerOptions& options) override { options.token.clear(); }
};

TEST_F(NoToken, WithoutATokenTheApiIsOpenOnLoopback) {
  httplib::Client c("127.0.0.1", server_->port());
  auto res = c.Get("/api/library");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
}

TEST(TokenRules, ANonLoopbackHostDoesNotStartWithoutAToken) {
  auto library = make_temp_dir("setplay-token-");
  for (const char* host : {"0.0.0.0", "::", "192.168.1.20", "editor.lan"}) {
    ServerOptions options;
    options.host = host;
    options.port = 0;
    options.library_dir = library;
    EditorServer server(options);
    const Result<void> bound = server.bind();
    ASSERT_FALSE(bound) << host << " was bound without a token";
    EXPECT_NE(bound.error().message.find("token"), std::string::npos) << bound.error().message;
  }
  std::filesystem::remove_all(library);
}

TEST(TokenRules, LoopbackHostsAreTheLoopbackAddressesAndLocalhost) {
  for (const char* host : {"127.0.0.1", "127.1.2.3", "localhost", "LOCALHOST", "::1", "[::1]"})
    EXPECT_TRUE(is_loopback_host(host)) << host;
  for (const char* host : {"0.0.0.0", "::", "", "128.0.0.1", "127.0.0.1.example", "localhost.example", "10.0.0.1"})
    EXPECT_FALSE(is_loopback_host(host)) << host;
}

TEST(TokenRules, RandomTokensAre48HexDigitsAndDiffer) {
  const std::string a = random_token(), b = random_token();
  EXPECT_TRUE(std::regex_match(a, std::regex("[0-9a-f]{48}"))) << a;
  EXPECT_NE(a, b);
}

// ------------------------------------------------------------- the real process

struct Started {
  pid_t pid = -1;
  std::string first_line, errors;
  int status = -1;  // when it exited on its own
};

// Runs `setplay serve ARGS` with `env` added, until its first line on stdout (or its
// exit); the caller stops it.
Started start_serve(const std::vector<std::string>& args, const std::vector<std::string>& env = {}) {
  int out[2], err[2];
  Started started;
  if (::pipe(out) != 0 || ::pipe(err) != 0) return started;
  started.pid = ::fork();
  if (started.pid == 0) {
    ::dup2(out[1], 1);
    ::dup2(err[1], 2);
    ::close(out[0]);
    ::close(err[0]);
    for (const auto& e : env) ::putenv(const_cast<char*>(e.c_str()));
    std::vector<const char*> argv = {SETPLAY_BIN, "serve"};
    for (const auto& a : args) argv.push_back(a.c_str());
    argv.push_back(nullptr);
    ::execv(SETPLAY_BIN, const_cast<char* const*>(argv.data()));
    ::_exit(127);
  }
  ::close(out[1]);
  ::close(err[1]);
  char c;
  while (::read(out[0], &c, 1) == 1 && c != '\n') started.first_line += c;
  ::close(out[0]);
  if (started.first_line.empty()) {
    int status = 0;
    ::waitpid(started.pid, &status, 0);
    started.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    started.pid = -1;
  }
  // What it said on stderr before its address (the warning) or before it exited.
  ::fcntl(err[0], F_SETFL, O_NONBLOCK);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  char buffer[4096];
  for (ssize_t n; (n = ::read(err[0], buffer, sizeof buffer)) > 0;) started.errors.append(buffer, static_cast<std::size_t>(n));
  ::close(err[0]);
  return started;
}

void stop(Started& started) {
  if (started.pid <= 0) return;
  ::kill(started.pid, SIGTERM);
  int status = 0;
  ::waitpid(started.pid, &status, 0);
}

class ServeToken : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!std::filesystem::exists(SETPLAY_BIN)) GTEST_SKIP() << "build the setplay target first";
    library_ = make_temp_dir("setplay-serve-token-");
    write_file(library_ / "corner.setplay", thesis_corner());
  }
  void TearDown() override { std::filesystem::remove_all(library_); }
  std::vector<std::string> args(std::vector<std::string> more) const {
    std::vector<std::string> all = {"--port", "0", "--library", library_.string(), "--web", library_.string()};
    all.insert(all.end(), more.begin(), more.end());
    return all;
  }
  std::filesystem::path library_;
};

TEST_F(ServeToken, TokenSetsTheTokenAndTheAddressCarriesIt) {
  Started serve = start_serve(args({"--token", "my-own-token"}));
  std::smatch match;
  ASSERT_TRUE(std::regex_match(serve.first_line, match,
                               std::regex(R"(Setplay editor: http://127\.0\.0\.1:(\d+)/\?token=my-own-token)")))
      << serve.first_line << serve.errors;
  httplib::Client c("127.0.0.1", std::stoi(match[1]));
  auto res = c.Get("/api/library", {{"Authorization", "Bearer my-own-token"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  auto refused = c.Get("/api/library");
  ASSERT_TRUE(refused);
  EXPECT_EQ(refused->status, 401);
  stop(serve);
}

TEST_F(ServeToken, TheTokenCanComeFromTheEnvironmentAndNeverShowsInTheArguments) {
  Started serve = start_serve(args({}), {"SETPLAY_TOKEN=from-the-environment"});
  ASSERT_NE(serve.first_line.find("?token=from-the-environment"), std::string::npos) << serve.first_line;
  // Another user may read /proc/PID/cmdline (ps), not /proc/PID/environ.
  const std::string cmdline = read_file("/proc/" + std::to_string(serve.pid) + "/cmdline");
  EXPECT_NE(cmdline.find("setplay serve"), std::string::npos) << "not the server process";
  EXPECT_EQ(cmdline.find("from-the-environment"), std::string::npos);
  stop(serve);
  Started made = start_serve(args({}));
  ASSERT_TRUE(std::regex_search(made.first_line, std::regex(R"(\?token=[0-9a-f]{48}$)"))) << made.first_line;
  const std::string token = made.first_line.substr(made.first_line.size() - 48);
  EXPECT_EQ(read_file("/proc/" + std::to_string(made.pid) + "/cmdline").find(token), std::string::npos);
  stop(made);
}

TEST_F(ServeToken, NoTokenTurnsTheCheckOffWithAWarning) {
  Started serve = start_serve(args({"--no-token"}));
  std::smatch match;
  ASSERT_TRUE(std::regex_match(serve.first_line, match, std::regex(R"(Setplay editor: http://127\.0\.0\.1:(\d+)/)")))
      << serve.first_line;
  EXPECT_NE(serve.errors.find("warning: --no-token"), std::string::npos) << serve.errors;
  httplib::Client c("127.0.0.1", std::stoi(match[1]));
  auto res = c.Get("/api/library");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  stop(serve);
}

TEST_F(ServeToken, ANonLoopbackHostWithNoTokenRefusesToStart) {
  Started serve = start_serve(args({"--host", "0.0.0.0", "--no-token"}));
  EXPECT_EQ(serve.pid, -1) << "it started: " << serve.first_line;
  EXPECT_EQ(serve.status, 1);
  EXPECT_NE(serve.errors.find("not a loopback address"), std::string::npos) << serve.errors;
}

}  // namespace
}  // namespace setplay::server::testing
