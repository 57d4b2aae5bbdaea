// The library routes: listing, reading with ETags, If-Match writes, creation, deletion,
// atomic saves and names that must never leave the library folder.
#include <thread>

#include "library_store.hpp"
#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

struct NameCase {
  std::string requested;
  std::optional<std::string> expected;
};

TEST(LibraryName, AcceptsPlainNamesOnly) {
  const std::vector<NameCase> cases = {
      {"corner", "corner"},
      {"corner.setplay", "corner"},
      {"Kick-Off_2", "Kick-Off_2"},
      {"", std::nullopt},
      {".setplay", std::nullopt},
      {"..", std::nullopt},
      {"../corner", std::nullopt},
      {"a/b", std::nullopt},
      {"/etc/passwd", std::nullopt},
      {"a\\b", std::nullopt},
      {std::string("a\0b", 3), std::nullopt},
      {"corner.txt", std::nullopt},
      {"corner.setplay.setplay", std::nullopt},
      {"with space", std::nullopt},
      {"caf\xc3\xa9", std::nullopt},
      {std::string(100, 'a'), std::string(100, 'a')},
      {std::string(101, 'a'), std::nullopt},
  };
  for (const auto& c : cases) {
    EXPECT_EQ(library_name(c.requested), c.expected) << "name: " << c.requested;
  }
}

TEST(ScenarioName, IsALibraryNameWithAnOptionalVariant) {
  EXPECT_EQ(scenario_name("corner"), "corner");
  EXPECT_EQ(scenario_name("corner.blocked"), "corner.blocked");
  for (const std::string bad : {"", ".", "corner.", ".blocked", "a.b.c", "../x", "a/b.c", "corner.setplay.x"}) {
    EXPECT_EQ(scenario_name(bad), std::nullopt) << bad;
  }
}

TEST(ContentEtag, IsStrongStableAndContentOnly) {
  const std::string etag = content_etag("(setplay)");
  EXPECT_EQ(etag.front(), '"');
  EXPECT_EQ(etag.back(), '"');
  EXPECT_EQ(etag.rfind("\"h-", 0), 0u);
  EXPECT_EQ(etag, content_etag("(setplay)"));
  EXPECT_NE(etag, content_etag("(setplay) "));
  EXPECT_NE(content_etag("ab"), content_etag("ba"));
  EXPECT_EQ(content_etag(""), "\"h-cbf29ce484222325-0\"");  // FNV-1a offset basis
}

class LibraryRoutes : public ServerTest {};

TEST_F(LibraryRoutes, ListsOnlySetplayFilesSortedByName) {
  write_file(library_ / "b.setplay", "(b)");
  write_file(library_ / "a.setplay", "(aa)");
  write_file(library_ / "notes.txt", "ignored");
  write_file(library_ / "bad name.setplay", "ignored");
  std::filesystem::create_directory(library_ / "sub.setplay");
  auto res = client()->Get("/api/library");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  json files = body_json(res)["files"];
  ASSERT_EQ(files.size(), 2u);
  EXPECT_EQ(files[0]["name"], "a");
  EXPECT_EQ(files[0]["size"], 4);
  EXPECT_EQ(files[0]["etag"], content_etag("(aa)"));
  EXPECT_GT(files[0]["mtime"].get<std::int64_t>(), 1'600'000'000'000);
  EXPECT_EQ(files[1]["name"], "b");
  EXPECT_EQ(files[1]["scenarios"], json::array());
}

TEST_F(LibraryRoutes, ListsTheScenariosBesideEachFile) {
  write_file(library_ / "corner.setplay", "(c)");
  write_file(library_ / "corner.scenario.json", "{}");
  write_file(library_ / "corner.blocked.scenario.json", "{}");
  write_file(library_ / "cornerx.scenario.json", "{}");
  write_file(library_ / "corner.a.b.scenario.json", "{}");
  json files = body_json(client()->Get("/api/library"))["files"];
  ASSERT_EQ(files.size(), 1u);
  EXPECT_EQ(files[0]["scenarios"], json({"corner", "corner.blocked"}));
}

TEST_F(LibraryRoutes, ReadGivesTextAndStrongEtagAnd304) {
  write_file(library_ / "corner.setplay", thesis_corner());
  auto res = client()->Get("/api/library/corner");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
  EXPECT_EQ(res->body, thesis_corner());
  EXPECT_EQ(res->get_header_value("ETag"), content_etag(thesis_corner()));
  EXPECT_EQ(res->get_header_value("Cache-Control"), "no-cache");
  EXPECT_EQ(res->get_header_value("Content-Type").rfind("text/plain", 0), 0u);

  auto same = client()->Get("/api/library/corner.setplay", {{"If-None-Match", content_etag(thesis_corner())}});
  ASSERT_TRUE(same);
  EXPECT_EQ(same->status, 304);
  EXPECT_TRUE(same->body.empty());

  auto missing = client()->Get("/api/library/nothing");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);
  EXPECT_TRUE(body_json(missing).contains("error"));
}

TEST_F(LibraryRoutes, PutNeedsIfMatch) {
  write_file(library_ / "corner.setplay", "old");
  auto res = client()->Put("/api/library/corner", "new", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 428);
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "old");
}

TEST_F(LibraryRoutes, PutWithCurrentEtagWritesRawOrJsonBody) {
  write_file(library_ / "corner.setplay", "old");
  auto raw = client()->Put("/api/library/corner", {{"If-Match", content_etag("old")}}, "raw text", "text/plain");
  ASSERT_TRUE(raw);
  EXPECT_EQ(raw->status, 200) << raw->body;
  EXPECT_EQ(body_json(raw)["etag"], content_etag("raw text"));
  EXPECT_EQ(raw->get_header_value("ETag"), content_etag("raw text"));
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "raw text");

  auto as_json = client()->Put("/api/library/corner.setplay", {{"If-Match", content_etag("raw text")}},
                               json{{"text", "json text"}}.dump(), "application/json");
  ASSERT_TRUE(as_json);
  EXPECT_EQ(as_json->status, 200) << as_json->body;
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "json text");

  auto any = client()->Put("/api/library/corner", {{"If-Match", "*"}}, "star", "text/plain");
  ASSERT_TRUE(any);
  EXPECT_EQ(any->status, 200);
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "star");
}

TEST_F(LibraryRoutes, TwoWritersOneStaleGets409AndTheFirstWriteStays) {
  write_file(library_ / "corner.setplay", "original");
  const std::string read_etag = client()->Get("/api/library/corner")->get_header_value("ETag");

  auto first = client()->Put("/api/library/corner", {{"If-Match", read_etag}}, "first writer", "text/plain");
  ASSERT_TRUE(first);
  EXPECT_EQ(first->status, 200);
  auto second = client()->Put("/api/library/corner", {{"If-Match", read_etag}}, "second writer", "text/plain");
  ASSERT_TRUE(second);
  EXPECT_EQ(second->status, 409);
  EXPECT_EQ(body_json(second)["etag"], content_etag("first writer"));
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "first writer");
}

TEST_F(LibraryRoutes, ConcurrentWritersWithTheSameEtagExactlyOneWins) {
  write_file(library_ / "race.setplay", "start");
  const std::string etag = content_etag("start");
  constexpr int writers = 16;
  std::vector<int> statuses(writers, 0);
  std::vector<std::thread> threads;
  for (int i = 0; i < writers; ++i) {
    threads.emplace_back([&, i] {
      auto res = client()->Put("/api/library/race", {{"If-Match", etag}}, "writer " + std::to_string(i), "text/plain");
      statuses[i] = res ? res->status : -static_cast<int>(res.error());
    });
  }
  for (auto& t : threads) t.join();
  int won = 0, conflicts = 0, winner = -1;
  for (int i = 0; i < writers; ++i) {
    if (statuses[i] == 200) {
      ++won;
      winner = i;
    }
    conflicts += statuses[i] == 409;
  }
  EXPECT_EQ(won, 1);
  EXPECT_EQ(conflicts, writers - 1) << ::testing::PrintToString(statuses);
  EXPECT_EQ(read_file(library_ / "race.setplay"), "writer " + std::to_string(winner));
}

TEST_F(LibraryRoutes, SavesAreAtomicAndLeaveNoTemporaryFiles) {
  write_file(library_ / "big.setplay", "small");
  std::string big(3u << 20, 'x');  // several MiB: a torn write would show
  for (std::size_t i = 0; i < big.size(); i += 97) big[i] = '\n';
  auto res = client()->Put("/api/library/big", {{"If-Match", content_etag("small")}}, big, "text/plain");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  EXPECT_EQ(read_file(library_ / "big.setplay"), big);
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(library_)) names.push_back(entry.path().filename());
  EXPECT_EQ(names, std::vector<std::string>{"big.setplay"});
}

TEST_F(LibraryRoutes, ReadersDuringWritesSeeOldOrNewNeverAMix) {
  const std::string a(200000, 'a'), b(300000, 'b');
  write_file(library_ / "flip.setplay", a);
  std::atomic<bool> done{false};
  std::atomic<int> torn{0}, reads{0};
  std::thread reader([&] {
    auto c = client();
    while (!done) {
      auto res = c->Get("/api/library/flip");
      if (!res || res->status != 200) continue;
      ++reads;
      if (res->body != a && res->body != b) ++torn;
    }
  });
  auto writer = client();
  std::string current = a;
  for (int i = 0; i < 20; ++i) {
    const std::string& next = current == a ? b : a;
    auto res = writer->Put("/api/library/flip", {{"If-Match", content_etag(current)}}, next, "text/plain");
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200);
    current = next;
  }
  done = true;
  reader.join();
  EXPECT_GT(reads.load(), 0);
  EXPECT_EQ(torn.load(), 0);
}

TEST_F(LibraryRoutes, PostCreatesAndRefusesAnExistingName) {
  auto created = post_json("/api/library", {{"name", "fresh.setplay"}, {"text", "(setplay :name fresh)"}});
  ASSERT_TRUE(created);
  EXPECT_EQ(created->status, 201) << created->body;
  EXPECT_EQ(created->get_header_value("Location"), "/api/library/fresh");
  EXPECT_EQ(body_json(created)["name"], "fresh");
  EXPECT_EQ(read_file(library_ / "fresh.setplay"), "(setplay :name fresh)");

  auto again = post_json("/api/library", {{"name", "fresh"}, {"text", "other"}});
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 409);
  EXPECT_EQ(body_json(again)["etag"], content_etag("(setplay :name fresh)"));
  EXPECT_EQ(read_file(library_ / "fresh.setplay"), "(setplay :name fresh)");

  auto no_text = post_json("/api/library", {{"name", "x"}});
  ASSERT_TRUE(no_text);
  EXPECT_EQ(no_text->status, 400);
}

TEST_F(LibraryRoutes, PutOnAMissingFileIs404AndCreatesNothing) {
  auto res = client()->Put("/api/library/ghost", {{"If-Match", "*"}}, "text", "text/plain");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 404);
  EXPECT_FALSE(std::filesystem::exists(library_ / "ghost.setplay"));
}

TEST_F(LibraryRoutes, DeleteWithOptionalIfMatch) {
  write_file(library_ / "gone.setplay", "bye");
  auto stale = client()->Delete("/api/library/gone", {{"If-Match", content_etag("other")}});
  ASSERT_TRUE(stale);
  EXPECT_EQ(stale->status, 412);
  EXPECT_TRUE(std::filesystem::exists(library_ / "gone.setplay"));

  auto ok = client()->Delete("/api/library/gone", {{"If-Match", content_etag("bye")}});
  ASSERT_TRUE(ok);
  EXPECT_EQ(ok->status, 200);
  EXPECT_EQ(body_json(ok)["deleted"], true);
  EXPECT_FALSE(std::filesystem::exists(library_ / "gone.setplay"));

  write_file(library_ / "plain.setplay", "x");
  auto unconditional = client()->Delete("/api/library/plain");
  ASSERT_TRUE(unconditional);
  EXPECT_EQ(unconditional->status, 200);
  auto again = client()->Delete("/api/library/plain");
  ASSERT_TRUE(again);
  EXPECT_EQ(again->status, 404);
}

// Paths sent byte for byte (no client-side encoding): each must be refused, and no file
// outside the library may be read or written.
TEST_F(LibraryRoutes, PathTraversalIsRefused) {
  const auto outside = library_.parent_path() / (library_.filename().string() + "-outside.setplay");
  write_file(outside, "secret");
  const std::string up = "../" + outside.filename().string();
  const std::vector<std::string> paths = {
      "/api/library/..",
      "/api/library/" + up,
      "/api/library/%2e%2e",
      "/api/library/%2e%2e%2f" + outside.filename().string(),
      "/api/library/%2E%2E%2F" + outside.filename().string(),
      "/api/library/..%2f" + outside.filename().string(),
      "/api/library/%2fetc%2fpasswd",
      "/api/library//etc/passwd",
      "/api/library/a%2fb",
      "/api/library/a%5cb",
      "/api/library/corner%00.setplay",
      "/api/library/%00",
      "/api/library/corner.txt",
      "/api/library/%20",
  };
  auto c = client();
  c->set_url_encode(false);
  for (const auto& path : paths) {
    auto get = c->Get(path);
    ASSERT_TRUE(get) << path;
    EXPECT_EQ(get->status, 400) << path << " " << get->body;
    EXPECT_EQ(get->body.find("secret"), std::string::npos) << path;
    auto put = c->Put(path, {{"If-Match", "*"}}, "overwritten", "text/plain");
    ASSERT_TRUE(put) << path;
    EXPECT_EQ(put->status, 400) << path;
    auto del = c->Delete(path);
    ASSERT_TRUE(del) << path;
    EXPECT_EQ(del->status, 400) << path;
  }
  for (const std::string& name : std::vector<std::string>{"../x", "/tmp/x", "a/b", std::string("a\0b", 3), ""}) {
    auto res = post_json("/api/library", {{"name", name}, {"text", "overwritten"}});
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << name;
  }
  EXPECT_EQ(read_file(outside), "secret");
  std::filesystem::remove(outside);
  EXPECT_TRUE(std::filesystem::is_empty(library_));
}

// Issue 23, item 9: a NUL byte could be saved back through the API while invalid UTF-8
// could not. One rule for both and for every form of save: UTF-8 text without NUL.
TEST_F(LibraryRoutes, ASaveWithANulByteOrInvalidUtf8IsRefusedWith422SayingWhere) {
  write_file(library_ / "corner.setplay", "(setplay :name a)");
  const std::string etag = content_etag("(setplay :name a)");
  struct Case {
    std::string what, text;
    int line, column;
    std::string code;
  };
  const std::vector<Case> cases = {
      {"NUL", std::string("(setplay\n :name \0a)", 19), 2, 8, "E102"},
      {"a lone continuation byte", "(setplay :name a) ; caf\x80", 1, 24, "E103"},
      {"an overlong sequence", "; \xc0\xaf\n(setplay :name a)", 1, 3, "E103"},
      {"a surrogate", "; \xed\xa0\x80", 1, 3, "E103"},
  };
  for (const auto& c : cases) {
    auto raw = client()->Put("/api/library/corner", {{"If-Match", etag}}, c.text, "text/plain");
    ASSERT_TRUE(raw) << c.what;
    EXPECT_EQ(raw->status, 422) << c.what << ": " << raw->body;
    const json reply = body_json(raw);
    EXPECT_EQ(reply["line"], c.line) << c.what;
    EXPECT_EQ(reply["column"], c.column) << c.what;
    const std::string message = reply["error"].get<std::string>();
    EXPECT_NE(message.find("text:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ":"), std::string::npos)
        << message;
    EXPECT_NE(message.find("[" + c.code + "]"), std::string::npos) << message;
  }
  // JSON carries a NUL as \u0000: the same rule, on PUT and on POST.
  const std::string with_nul("(setplay :name \0a)", 18);
  auto as_json = client()->Put("/api/library/corner", {{"If-Match", etag}}, json{{"text", with_nul}}.dump(),
                               "application/json");
  ASSERT_TRUE(as_json);
  EXPECT_EQ(as_json->status, 422) << as_json->body;
  auto created = post_json("/api/library", {{"name", "fresh"}, {"text", with_nul}});
  ASSERT_TRUE(created);
  EXPECT_EQ(created->status, 422) << created->body;
  EXPECT_EQ(read_file(library_ / "corner.setplay"), "(setplay :name a)");
  EXPECT_FALSE(std::filesystem::exists(library_ / "fresh.setplay"));
  // UTF-8 beyond ASCII is text like any other.
  auto accented = client()->Put("/api/library/corner", {{"If-Match", etag}}, "; caf\xc3\xa9 \xf0\x9f\x8f\x86\n(setplay :name a)",
                                "text/plain");
  ASSERT_TRUE(accented);
  EXPECT_EQ(accented->status, 200) << accented->body;
}

// Issue 23, item 9: a 60 MB file could be opened but never saved (the body limit).
TEST_F(LibraryRoutes, AFileLargerThanTheSaveLimitSaysSoWhenItIsOpened) {
  write_file(library_ / "huge.setplay", std::string((8u << 20) + 1, ' '));
  write_file(library_ / "small.setplay", "(setplay :name a)");
  auto huge = client()->Get("/api/library/huge");
  ASSERT_TRUE(huge);
  EXPECT_EQ(huge->status, 200);
  EXPECT_EQ(huge->body.size(), (8u << 20) + 1);
  const std::string refused = huge->get_header_value("X-Save-Refused");
  EXPECT_NE(refused.find("8388609 bytes"), std::string::npos) << refused;
  EXPECT_NE(refused.find("not saved"), std::string::npos) << refused;
  auto small = client()->Get("/api/library/small");
  ASSERT_TRUE(small);
  EXPECT_FALSE(small->has_header("X-Save-Refused"));
}

}  // namespace
}  // namespace setplay::server::testing
