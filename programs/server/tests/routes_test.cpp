// The language routes (parse, validate, format, profiles), the error envelope, 404/405/413,
// malformed bodies and the static files.
#include <arpa/inet.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include "server_fixture.hpp"
#include "setplay/team/strategy_edit.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay::server::testing {
namespace {

class Routes : public ServerTest {};

TEST_F(Routes, ParseReturnsTheDocumentWithSpansAndNoDiagnosticsForTheThesisCorner) {
  const std::string text = thesis_corner();
  auto res = post_json("/api/parse", {{"text", text}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(res->get_header_value("Content-Type"), "application/json");
  json body = body_json(res);
  ASSERT_EQ(body["document"]["setplays"].size(), 1u);
  const json& setplay = body["document"]["setplays"][0];
  EXPECT_EQ(setplay["name"], "simpleCorner");
  EXPECT_EQ(setplay["steps"].size(), 3u);
  EXPECT_EQ(setplay["steps"][1]["id"], 1);
  EXPECT_EQ(setplay["steps"][1]["leadPlayer"]["role"], "receiver");
  // Spans are byte offsets into the text sent: step 1 starts with "(step :id 1".
  const auto span = setplay["steps"][1]["span"];
  ASSERT_TRUE(span.is_array());
  EXPECT_EQ(text.substr(span[0].get<std::size_t>(), 11), "(step :id 1");
  EXPECT_EQ(text[span[1].get<std::size_t>() - 1], ')');
  EXPECT_EQ(body["errors"], 0) << body["diagnostics"].dump();
  EXPECT_TRUE(body["diagnostics"].is_array());
}

TEST_F(Routes, ParseReportsSyntaxAndValidationDiagnosticsWithLineAndColumn) {
  // Line 3 refers to an undeclared role; the validator finds it after a clean parse.
  const std::string text =
      "(setplay :name s :players (list (playerRole :roleName a))\n"
      " :steps (seq (step :id 0 :participants (list a) :leadPlayer a\n"
      "  :transitions (list (finish :directives (list (do :players zz :actions (hold))))))))\n";
  auto res = post_json("/api/parse", {{"text", text}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  json body = body_json(res);
  ASSERT_GE(body["errors"].get<int>(), 1) << body.dump();
  bool found = false;
  for (const auto& d : body["diagnostics"]) {
    if (d["line"] == 3 && d["column"] == 61) found = true;
    EXPECT_TRUE(d.contains("code"));
    EXPECT_TRUE(d.contains("endColumn"));
  }
  EXPECT_TRUE(found) << body["diagnostics"].dump();

  auto broken = post_json("/api/parse", {{"text", "(setplay :name s\n  :steps (seq (step :id"}});
  ASSERT_TRUE(broken);
  ASSERT_EQ(broken->status, 200);
  json broken_body = body_json(broken);
  ASSERT_GE(broken_body["errors"].get<int>(), 1);
  EXPECT_EQ(broken_body["diagnostics"][0]["severity"], "error");
  EXPECT_EQ(broken_body["diagnostics"][0]["line"], 2);
}

TEST_F(Routes, ValidateReturnsTheSameDiagnosticsWithoutTheDocument) {
  auto parsed = body_json(post_json("/api/parse", {{"text", "(setplay :name x)"}}));
  auto res = post_json("/api/validate", {{"text", "(setplay :name x)"}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  json body = body_json(res);
  EXPECT_FALSE(body.contains("document"));
  EXPECT_EQ(body["diagnostics"], parsed["diagnostics"]);
  EXPECT_EQ(body["errors"], parsed["errors"]);
}

TEST_F(Routes, UnknownProfileIs400) {
  auto res = post_json("/api/parse", {{"text", "(setplay :name x)"}, {"profile", "hockey"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_NE(body_json(res)["error"].get<std::string>().find("hockey"), std::string::npos);
  auto msl = post_json("/api/validate", {{"text", "(setplay :name x)"}, {"profile", "msl"}});
  ASSERT_TRUE(msl);
  EXPECT_EQ(msl->status, 200);
}

TEST_F(Routes, FormatPrintsDocumentsTextsAndSingleNodes) {
  json document = body_json(post_json("/api/parse", {{"text", thesis_corner()}}))["document"];
  auto from_document = post_json("/api/format", {{"document", document}});
  ASSERT_TRUE(from_document);
  ASSERT_EQ(from_document->status, 200) << from_document->body;
  const std::string canonical = body_json(from_document)["text"];
  EXPECT_NE(canonical.find("(setplay :name simpleCorner"), std::string::npos);

  auto from_text = post_json("/api/format", {{"text", thesis_corner()}});
  ASSERT_TRUE(from_text);
  ASSERT_EQ(from_text->status, 200);
  EXPECT_EQ(body_json(from_text)["text"], canonical);

  // Canonical text is a fixed point.
  auto again = post_json("/api/format", {{"text", canonical}});
  EXPECT_EQ(body_json(again)["text"], canonical);

  const json step = document["setplays"][0]["steps"][2];
  auto fragment = post_json("/api/format", {{"node", step}, {"kind", "step"}});
  ASSERT_TRUE(fragment);
  ASSERT_EQ(fragment->status, 200) << fragment->body;
  const std::string step_text = body_json(fragment)["text"];
  EXPECT_EQ(step_text.rfind("(step :id 2", 0), 0u) << step_text;
  EXPECT_NE(canonical.find(step_text.substr(0, step_text.find('\n'))), std::string::npos);

  const json player = step["leadPlayer"];
  auto player_text = post_json("/api/format", {{"node", player}, {"kind", "player"}});
  ASSERT_TRUE(player_text);
  EXPECT_EQ(player_text->status, 200);
  EXPECT_NE(body_json(player_text)["text"].get<std::string>().find("shooter"), std::string::npos);

  auto point = post_json("/api/format", {{"node", {{"point", "xy"}, {"x", 52}, {"y", -29.5}}}, {"kind", "point"}});
  ASSERT_TRUE(point);
  ASSERT_EQ(point->status, 200) << point->body;
  EXPECT_EQ(body_json(point)["text"], "(pt :x 52 :y -29.5)");
}

TEST_F(Routes, FormatRefusesBadNodesTextsAndKinds) {
  struct Case {
    json request;
    int status;
  };
  const std::vector<Case> cases = {
      {{{"node", {{"point", "xy"}, {"x", "far"}, {"y", 0}}}, {"kind", "point"}}, 400},
      {{{"node", {{"id", 0}}}, {"kind", "goalpost"}}, 400},
      {{{"node", {{"id", 0}}}}, 400},
      {{{"document", {{"setplays", 3}}}}, 400},
      {{{"text", "(setplay :name"}}, 422},
      {{{"unrelated", true}}, 400},
  };
  for (const auto& c : cases) {
    auto res = post_json("/api/format", c.request);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, c.status) << c.request.dump() << " -> " << res->body;
    EXPECT_TRUE(body_json(res).contains("error")) << res->body;
  }
  auto unparsable = body_json(post_json("/api/format", {{"text", "(setplay :name"}}));
  EXPECT_FALSE(unparsable["diagnostics"].empty());
  auto bad_node = body_json(post_json("/api/format", {{"node", {{"point", "xy"}, {"x", "far"}, {"y", 0}}}, {"kind", "point"}}));
  EXPECT_NE(bad_node["path"].get<std::string>().find("x"), std::string::npos) << bad_node.dump();
}

// Issue 12, D8 and D9: /api/format hands out only text that reads back, and takes the
// document /api/parse gives for any name the parser accepts.
TEST_F(Routes, FormatOnlyHandsOutTextThatReadsBack) {
  const std::string odd = "(setplay :name a :players (list 3x) :steps (seq (step :id 0 :participants "
                          "(list 3x) :leadPlayer 3x :transitions (list (finish)))))";
  json parsed = body_json(post_json("/api/parse", {{"text", odd}}))["document"];
  auto formatted = post_json("/api/format", {{"document", parsed}});
  ASSERT_TRUE(formatted);
  EXPECT_EQ(formatted->status, 200) << formatted->body;

  // 251 nested `not`s decode (256 objects) but print 257 parentheses deep.
  json condition = {{"cond", "true"}};
  for (int i = 0; i < 251; ++i) condition = {{"cond", "not"}, {"operands", json::array({condition})}};
  const json document = {{"setplays", json::array({{{"name", "a"}, {"steps", json::array({{
      {"id", 0}, {"transitions", json::array({{{"kind", "finish"}, {"condition", condition}}})}}})}}})}};
  auto too_deep = post_json("/api/format", {{"document", document}});
  ASSERT_TRUE(too_deep);
  EXPECT_EQ(too_deep->status, 422) << too_deep->body.substr(0, 200);
  EXPECT_NE(body_json(too_deep)["error"].get<std::string>().find("reads back"), std::string::npos);
}

// The formation editors' grid: the browser snaps its drags to what this exports, the
// terminal to team's function itself; both must be the one rule.
TEST_F(Routes, ProfilesExportTheFormationGridTheTerminalUses) {
  json body = body_json(client()->Get("/api/profiles"));
  ASSERT_EQ(body["profiles"].size(), field_profiles().size());
  for (const FieldProfile& profile : field_profiles()) {
    const json* exported = nullptr;
    for (const auto& p : body["profiles"])
      if (p["name"] == profile.name) exported = &p;
    ASSERT_NE(exported, nullptr) << profile.name;
    const team::FormationGrid grid = team::formation_grid(profile.length);
    EXPECT_DOUBLE_EQ(grid.metres, profile.length < 50 ? 0.1 : 0.5) << profile.name;
    EXPECT_EQ((*exported)["formationGrid"], json({{"metres", grid.metres}, {"attraction", grid.attraction}})) << profile.name;
  }
}

TEST_F(Routes, ProfilesCarryCoreVocabulary) {
  auto res = client()->Get("/api/profiles");
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200);
  json body = body_json(res);
  EXPECT_EQ(body["defaultProfile"], "rcss2d");
  ASSERT_FALSE(body["profiles"].empty());
  const json* rcss = nullptr;
  for (const auto& p : body["profiles"]) {
    if (p["name"] == "rcss2d") rcss = &p;
  }
  ASSERT_NE(rcss, nullptr);
  EXPECT_DOUBLE_EQ((*rcss)["length"].get<double>(), 105.0);
  EXPECT_DOUBLE_EQ((*rcss)["width"].get<double>(), 68.0);
  bool has_penalty_box = false;
  for (const auto& region : (*rcss)["namedRegions"]) {
    if (region["name"] == "their_penalty_box") has_penalty_box = region["polygon"].size() >= 3;
  }
  EXPECT_TRUE(has_penalty_box);
  EXPECT_FALSE((*rcss)["aliases"].empty());
  EXPECT_NE(std::find(body["playModes"].begin(), body["playModes"].end(), "ck_our"), body["playModes"].end());
  bool bto_ok = false;
  for (const auto& action : body["actions"]) {
    if (action["name"] == "bto")
      bto_ok = action["summary"] == ":region R | :players L [:type T]" && action["takesType"] == true;
  }
  EXPECT_TRUE(bto_ok) << body["actions"].dump();
  // Every action and condition row is core's shape table: the JSON fields the browser's
  // forms fill.
  const auto expect_core_rows = [](const json& rows, auto shapes, auto find, auto summary, auto info_of) {
    ASSERT_EQ(rows.size(), shapes.size());
    for (const auto& row : rows) {
      const auto* shape = find(row["name"].template get<std::string>());
      ASSERT_NE(shape, nullptr) << row.dump();
      EXPECT_EQ(row["summary"], summary(*shape));
      ASSERT_EQ(row["arguments"].size(), shape->arguments().size()) << row.dump();
      for (std::size_t i = 0; i < shape->arguments().size(); ++i) {
        const auto& p = shape->arguments()[i];
        EXPECT_EQ(row["arguments"][i]["json"], info_of(p.argument).json_key);
        EXPECT_EQ(row["arguments"][i]["keyword"], info_of(p.argument).keyword);
        EXPECT_EQ(row["arguments"][i]["required"], p.required);
        EXPECT_EQ(row["arguments"][i]["either"], p.either);
      }
    }
  };
  expect_core_rows(body["actions"], action_shapes(), find_action, action_summary, action_argument);
  bool has_compare = false;
  for (const auto& condition : body["conditions"]) has_compare |= condition["name"] == "compare";
  EXPECT_TRUE(has_compare);
  expect_core_rows(body["conditions"], condition_shapes(), find_condition_json, condition_summary, condition_argument);
  bool from_to = false;
  for (const auto& condition : body["conditions"])
    if (condition["name"] == "canPassReg")
      from_to = condition["arguments"] == json::parse(R"([
          {"name":"from","keyword":"from","json":"players","value":"players","required":true,"either":false},
          {"name":"toRegion","keyword":"to","json":"region","value":"region","required":true,"either":false}])");
  EXPECT_TRUE(from_to);
  EXPECT_EQ(body["conditionExtension"]["summary"], "[:players L | :region R] [:type T]");
  EXPECT_EQ(body["compareOps"], json({"<", "<=", "==", "!=", ">=", ">"}));
  EXPECT_EQ(body["passTypes"], json({"normal", "fast", "slow"}));
  EXPECT_EQ(body["paramTypes"], json({"integer", "decimal", "region", "point"}));
  EXPECT_EQ(body["compareSubjects"], json({"time", "our_goals", "opp_goals", "goal_diff"}));
}

TEST_F(Routes, MalformedBodiesAre400WithTheReason) {
  struct Case {
    std::string path, body;
    std::string reason;
  };
  const std::vector<Case> cases = {
      {"/api/parse", "{\"text\": ", "not JSON"},
      {"/api/parse", "", "not JSON"},
      {"/api/parse", "[1, 2]", "JSON object"},
      {"/api/parse", "{\"text\": 7}", "\"text\""},
      {"/api/parse", "{}", "missing field \"text\""},
      {"/api/validate", "\xff\xfe", "not JSON"},
      {"/api/format", "nul\0l", "not JSON"},
      {"/api/preview", "{\"text\": [", "not JSON"},
      {"/api/library", "{\"name\": 1, \"text\": \"x\"}", "\"name\""},
  };
  for (const auto& c : cases) {
    auto res = client()->Post(c.path, c.body, "application/json");
    ASSERT_TRUE(res) << c.path;
    EXPECT_EQ(res->status, 400) << c.path << " " << c.body;
    json body = body_json(res);
    ASSERT_TRUE(body.contains("error")) << res->body;
    EXPECT_NE(body["error"].get<std::string>().find(c.reason), std::string::npos) << body.dump();
  }
}

TEST_F(Routes, BodiesOver8MiBAre413) {
  std::string big = "{\"text\": \"" + std::string((8u << 20) + 16, 'x') + "\"}";
  auto res = client()->Post("/api/parse", big, "application/json");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 413);
  EXPECT_TRUE(body_json(res).contains("error")) << res->body.substr(0, 200);
  // The server is still there.
  auto after = client()->Get("/api/profiles");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

TEST_F(Routes, UnknownRoutesAre404JsonAndWrongMethods405) {
  auto unknown = client()->Get("/api/nothing");
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 404);
  EXPECT_TRUE(body_json(unknown).contains("error"));
  auto unknown_post = client()->Post("/api/nothing", "{}", "application/json");
  ASSERT_TRUE(unknown_post);
  EXPECT_EQ(unknown_post->status, 404);

  auto wrong = client()->Get("/api/parse");
  ASSERT_TRUE(wrong);
  EXPECT_EQ(wrong->status, 405);
  EXPECT_EQ(wrong->get_header_value("Allow"), "POST");
  EXPECT_TRUE(body_json(wrong).contains("error"));
  auto wrong_put = client()->Put("/api/profiles", "x", "text/plain");
  ASSERT_TRUE(wrong_put);
  EXPECT_EQ(wrong_put->status, 405);
  auto patch = client()->Patch("/api/library/corner", "x", "text/plain");
  ASSERT_TRUE(patch);
  EXPECT_EQ(patch->status, 405);
  EXPECT_EQ(patch->get_header_value("Allow"), "GET, HEAD, PUT, DELETE");
}

TEST_F(Routes, StaticFilesComeGzippedFromTheBundlersCopyAndFollowTheDisk) {
  // The bundler's copy (programs/web/build.mjs writes app.js.gz); its bytes are sent as they are.
  write_file(web_ / "src" / "app.js.gz", "GZIP-BYTES");
  auto c = client();
  c->set_decompress(false);  // the bytes as sent
  auto gz = c->Get("/src/app.js", {{"Accept-Encoding", "br, gzip;q=0.8"}});
  ASSERT_TRUE(gz);
  EXPECT_EQ(gz->status, 200);
  EXPECT_EQ(gz->body, "GZIP-BYTES");
  EXPECT_EQ(gz->get_header_value("Content-Encoding"), "gzip");
  EXPECT_EQ(gz->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  EXPECT_EQ(gz->get_header_value("Vary"), "Accept-Encoding");
  const std::string gz_etag = gz->get_header_value("ETag");
  EXPECT_NE(gz_etag.find("-gzip\""), std::string::npos) << gz_etag;
  auto gz_cached = c->Get("/src/app.js", {{"Accept-Encoding", "gzip"}, {"If-None-Match", gz_etag}});
  ASSERT_TRUE(gz_cached);
  EXPECT_EQ(gz_cached->status, 304);
  // With a brotli copy too, a browser that takes both gets the smaller one.
  write_file(web_ / "src" / "app.js.br", "BROTLI-BYTES");
  auto br = c->Get("/src/app.js", {{"Accept-Encoding", "gzip, deflate, br"}});
  ASSERT_TRUE(br);
  EXPECT_EQ(br->body, "BROTLI-BYTES");
  EXPECT_EQ(br->get_header_value("Content-Encoding"), "br");
  EXPECT_NE(br->get_header_value("ETag"), gz_etag);

  // Not for a client that refuses gzip, nor for a range (it counts the plain file's bytes).
  for (const httplib::Headers& headers : {httplib::Headers{}, httplib::Headers{{"Accept-Encoding", "gzip;q=0, identity"}},
                                          httplib::Headers{{"Accept-Encoding", "gzip"}, {"Range", "bytes=0-3"}}}) {
    auto plain = c->Get("/src/app.js", headers);
    ASSERT_TRUE(plain);
    EXPECT_TRUE(plain->get_header_value("Content-Encoding").empty());
    EXPECT_NE(plain->body, "GZIP-BYTES");
    EXPECT_NE(plain->body, "BROTLI-BYTES");
    EXPECT_NE(plain->get_header_value("ETag"), gz_etag);
  }

  // A copy older than its file is stale; a file changed on disk is read again.
  const auto gz_time = std::filesystem::last_write_time(web_ / "src" / "app.js.gz");
  write_file(web_ / "src" / "app.js", "export const changed = 1;");
  std::filesystem::last_write_time(web_ / "src" / "app.js", gz_time + std::chrono::seconds(5));
  auto fresh = c->Get("/src/app.js", {{"Accept-Encoding", "gzip, br"}});
  ASSERT_TRUE(fresh);
  EXPECT_EQ(fresh->body, "export const changed = 1;");
  EXPECT_TRUE(fresh->get_header_value("Content-Encoding").empty());
}

TEST_F(Routes, StaticFilesHaveTypesNoCacheAndEtags) {
  auto index = client()->Get("/");
  ASSERT_TRUE(index);
  EXPECT_EQ(index->status, 200);
  EXPECT_EQ(index->body, "<!doctype html><title>Setplay</title>");
  EXPECT_EQ(index->get_header_value("Content-Type"), "text/html; charset=utf-8");
  EXPECT_EQ(index->get_header_value("Cache-Control"), "no-cache");

  auto script = client()->Get("/src/app.js");
  ASSERT_TRUE(script);
  EXPECT_EQ(script->status, 200);
  EXPECT_EQ(script->get_header_value("Content-Type"), "text/javascript; charset=utf-8");
  const std::string etag = script->get_header_value("ETag");
  ASSERT_FALSE(etag.empty());
  auto cached = client()->Get("/src/app.js", {{"If-None-Match", etag}});
  ASSERT_TRUE(cached);
  EXPECT_EQ(cached->status, 304);

  auto missing = client()->Get("/nope.js");
  ASSERT_TRUE(missing);
  EXPECT_EQ(missing->status, 404);

  write_file(web_.parent_path() / "setplay-secret.txt", "secret");
  auto c = client();
  c->set_url_encode(false);
  for (const std::string path : {"/../setplay-secret.txt", "/src/../../setplay-secret.txt",
                                 "/%2e%2e/setplay-secret.txt", "/src%2f..%2f..%2fsetplay-secret.txt"}) {
    auto res = c->Get(path);
    ASSERT_TRUE(res) << path;
    EXPECT_EQ(res->status, 404) << path;
    EXPECT_EQ(res->body.find("secret\""), std::string::npos);
    EXPECT_NE(res->body, "secret");
  }
  std::filesystem::remove(web_.parent_path() / "setplay-secret.txt");
}

// Hostile but well-formed requests: each gets an answer (any status below 500), and the
// server goes on serving.
TEST_F(Routes, NastyInputsGetAnswers) {
  const std::string deep_text = std::string(100000, '(') + std::string(100000, ')');
  const std::string deep_json = std::string(100000, '[') + std::string(100000, ']');
  const std::vector<std::pair<std::string, std::string>> requests = {
      {"/api/parse", json{{"text", deep_text}}.dump()},
      {"/api/parse", json{{"text", std::string("(setplay :name a\0b)", 20)}}.dump()},
      {"/api/parse", json{{"text", "(setplay :name x :steps (seq (step :id 99999999999999999999)))"}}.dump()},
      {"/api/parse", R"({"text": "\ud800"})"},
      {"/api/parse", deep_json},
      {"/api/format", json{{"kind", "condition"}, {"node", json::parse("{\"cond\":\"not\",\"operands\":[" +
                                                                          std::string("{\"cond\":\"not\",\"operands\":[") +
                                                                          "{\"cond\":\"true\"}]}]}")}}.dump()},
      {"/api/format", json{{"document", deep_json}}.dump()},
      {"/api/preview", json{{"text", deep_text}}.dump()},
      {"/api/validate", json{{"text", std::string(1u << 20, ';')}}.dump()},
  };
  for (const auto& [path, body] : requests) {
    auto res = client()->Post(path, body, "application/json");
    ASSERT_TRUE(res) << path << " " << body.substr(0, 60);
    EXPECT_LT(res->status, 500) << path << " " << body.substr(0, 60) << " -> " << res->body.substr(0, 200);
    EXPECT_TRUE(json::accept(res->body)) << res->body.substr(0, 200);
  }
  auto after = client()->Get("/api/profiles");
  ASSERT_TRUE(after);
  EXPECT_EQ(after->status, 200);
}

// Raw bytes on a socket: garbage request lines and truncated requests must not hurt.
TEST_F(Routes, GarbageOnTheSocketNeverBreaksTheServer) {
  const std::vector<std::string> inputs = {
      "\x00\x01\x02\r\n\r\n",
      "GET\r\n\r\n",
      "GET /api/profiles HTTP/9.9\r\n\r\n",
      "POST /api/parse HTTP/1.1\r\nContent-Length: 99999999999999999999\r\n\r\n{}",
      "POST /api/parse HTTP/1.1\r\nContent-Length: 20\r\n\r\n{\"te",  // truncated body
      "POST /api/parse HTTP/1.1\r\nTransfer-Encoding: chunked\r\n\r\nzz\r\n",
      std::string(70000, 'A') + "\r\n\r\n",
  };
  for (const auto& input : inputs) {
    int fd = ::socket(AF_INET, SOCK_STREAM, 0);
    ASSERT_GE(fd, 0);
    sockaddr_in address{};
    address.sin_family = AF_INET;
    address.sin_port = htons(static_cast<uint16_t>(server_->port()));
    address.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ASSERT_EQ(::connect(fd, reinterpret_cast<sockaddr*>(&address), sizeof address), 0);
    ::send(fd, input.data(), input.size(), MSG_NOSIGNAL);
    ::shutdown(fd, SHUT_WR);
    char buffer[4096];
    timeval timeout{5, 0};
    ::setsockopt(fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
    while (::recv(fd, buffer, sizeof buffer, 0) > 0) {
    }
    ::close(fd);
  }
  auto res = client()->Get("/api/profiles");
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200);
}

}  // namespace
}  // namespace setplay::server::testing
