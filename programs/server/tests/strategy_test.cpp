// The formation editor's routes: strategy files in the library, POST /api/strategy/edit
// (one patch, the rest of the text byte for byte, refusals at the field) and
// POST /api/strategy/targets (libs/team/'s targets and priority assignment).
#include <algorithm>

#include "library_store.hpp"
#include "server_fixture.hpp"
#include "setplay/team/strategy.hpp"

namespace setplay::server::testing {
namespace {

std::string applied(const std::string& text, const json& patch) {
  std::string out = text;
  out.replace(patch["from"].get<std::size_t>(), patch["to"].get<std::size_t>() - patch["from"].get<std::size_t>(),
              patch["text"].get<std::string>());
  return out;
}

std::string cambada() { return read_file(SETPLAY_SOURCE_DIR "/setplays/cambada_2008.strategy.json"); }

class Strategy : public ServerTest {};

TEST(StrategyName, IsALibraryNameWithTheStrategySuffix) {
  EXPECT_EQ(library_name("cambada.strategy"), "cambada.strategy");
  EXPECT_EQ(library_name("cambada.strategy.json"), "cambada.strategy");
  EXPECT_TRUE(is_strategy_name("cambada.strategy"));
  EXPECT_FALSE(is_strategy_name("cambada"));
  for (const std::string bad : {".strategy", ".strategy.json", "a.strategy.strategy", "a.strategy.setplay", "../a.strategy",
                                "a.json", "a b.strategy"})
    EXPECT_EQ(library_name(bad), std::nullopt) << bad;
}

TEST_F(Strategy, TheLibraryListsStrategyFilesBesideSetplaysAndSavesThemWithIfMatch) {
  write_file(library_ / "corner.setplay", "(c)");
  write_file(library_ / "cambada.strategy.json", cambada());
  write_file(library_ / "broken.strategy.json", "{\"profile\": 1}");
  json files = body_json(client()->Get("/api/library"))["files"];
  ASSERT_EQ(files.size(), 3u) << files.dump();
  EXPECT_EQ(files[0]["name"], "broken.strategy");
  EXPECT_EQ(files[0]["kind"], "strategy");
  EXPECT_TRUE(files[0]["error"].get<std::string>().starts_with("/profile")) << files[0].dump();
  EXPECT_EQ(files[1]["name"], "cambada.strategy");
  EXPECT_EQ(files[1]["profile"], json({{"name", "msl"}, {"source", "strategy"}}));
  EXPECT_EQ(files[1]["formations"], json({"cambada_2008"}));
  EXPECT_EQ(files[2]["name"], "corner");
  EXPECT_EQ(files[2]["kind"], "setplay");

  auto read = client()->Get("/api/library/cambada.strategy");
  ASSERT_TRUE(read);
  ASSERT_EQ(read->status, 200);
  EXPECT_EQ(read->body, cambada());
  const std::string etag = read->get_header_value("ETag");
  // A stale ETag is 409 and nothing is written; the current one saves.
  auto stale = client()->Put("/api/library/cambada.strategy", {{"If-Match", content_etag("other")}},
                             json({{"text", "{}"}}).dump(), "application/json");
  ASSERT_TRUE(stale);
  EXPECT_EQ(stale->status, 409);
  EXPECT_EQ(read_file(library_ / "cambada.strategy.json"), cambada());
  auto saved = client()->Put("/api/library/cambada.strategy", {{"If-Match", etag}},
                             json({{"text", cambada() + "\n"}}).dump(), "application/json");
  ASSERT_TRUE(saved);
  EXPECT_EQ(saved->status, 200) << saved->body;
  EXPECT_EQ(read_file(library_ / "cambada.strategy.json"), cambada() + "\n");
  auto created = post_json("/api/library", {{"name", "copy.strategy"}, {"text", cambada()}});
  ASSERT_TRUE(created);
  EXPECT_EQ(created->status, 201);
  EXPECT_EQ(read_file(library_ / "copy.strategy.json"), cambada());
}

TEST_F(Strategy, EditChangesOnlyTheDraggedValue) {
  const std::string text = cambada();
  auto res = post_json("/api/strategy/edit", {{"text", text},
                                              {"command", {{"type", "setHome"}, {"formation", "cambada_2008"},
                                                           {"positioning", 1}, {"x", -5.5}, {"y", 0.25}}}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  json body = body_json(res);
  EXPECT_TRUE(body["changed"]);
  const std::string after = body["text"];
  EXPECT_EQ(applied(text, body["patch"]), after);
  EXPECT_EQ(applied(after, body["undo"]), text);
  const std::size_t from = body["patch"]["from"];
  EXPECT_EQ(text.substr(0, from), after.substr(0, from));
  const std::size_t tail = text.size() - body["patch"]["to"].get<std::size_t>();
  EXPECT_EQ(text.substr(text.size() - tail), after.substr(after.size() - tail));
  const auto decoded = team::decode_strategy(after);
  ASSERT_TRUE(decoded.ok());
  EXPECT_EQ(decoded->formations[0].positionings[1].home, (team::Vec{-5.5, 0.25}));

  res = post_json("/api/strategy/edit", {{"text", text},
                                         {"command", {{"type", "movePriority"}, {"formation", "cambada_2008"}, {"from", 0}, {"to", 2}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  const auto moved = team::decode_strategy(body_json(res)["text"].get<std::string>());
  ASSERT_TRUE(moved.ok());
  EXPECT_EQ(moved->formations[0].priority[2], 0);
  res = post_json("/api/strategy/edit", {{"text", text},
                                         {"command", {{"type", "setRegionCorner"}, {"formation", "cambada_2008"}, {"positioning", 0},
                                                      {"corner", {"max", "max"}}, {"x", 8}, {"y", 5}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  res = post_json("/api/strategy/edit", {{"text", text},
                                         {"command", {{"type", "setAttraction"}, {"formation", "cambada_2008"}, {"positioning", 0}, {"x", 0.5}, {"y", 0.6}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(body_json(res)["patch"]["text"], "0.5");
}

TEST_F(Strategy, EditErrorsAreLocated) {
  const std::string text = cambada();
  auto command = [](json fields) {
    json c = {{"type", "setHome"}, {"formation", "cambada_2008"}, {"positioning", 0}, {"x", 1}, {"y", 1}};
    if (fields.is_object()) c.update(fields);
    return c;
  };
  struct Case {
    json request;
    int status;
    std::string path;
  };
  const std::vector<Case> cases = {
      {{{"text", text}, {"command", command({{"x", "left"}})}}, 400, "/command/x"},
      {{{"text", text}, {"command", command({{"positioning", -1}})}}, 400, "/command/positioning"},
      {{{"text", text}, {"command", command({{"type", "moveBall"}})}}, 400, "/command/type"},
      {{{"text", text}, {"command", command({{"extra", 1}})}}, 400, "/command/extra"},
      {{{"text", text}, {"command", {{"type", "setRegionCorner"}, {"formation", "cambada_2008"}, {"positioning", 0},
                                     {"corner", {"min", "middle"}}, {"x", 0}, {"y", 0}}}}, 400, "/command/corner/1"},
      {{{"text", text}}, 400, "/command"},
      {{{"command", command({})}}, 400, "/text"},
      {{{"text", text}, {"command", command({{"formation", "nope"}})}}, 422, "/formations/nope"},
      {{{"text", text}, {"command", command({{"positioning", 9}})}}, 422, "/formations/cambada_2008/positionings/9"},
      {{{"text", text}, {"command", command({{"type", "setAttraction"}, {"x", 2}})}}, 422,
       "/formations/cambada_2008/positionings/0/attraction/0"},
      {{{"text", "{\"profile\": \"hockey\"}"}, {"command", command({})}}, 422, "/profile"},
  };
  for (const Case& c : cases) {
    auto res = post_json("/api/strategy/edit", c.request);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, c.status) << c.request.dump() << " " << res->body;
    json body = body_json(res);
    EXPECT_TRUE(body["error"].is_string()) << res->body;
    if (!c.path.empty()) {
      EXPECT_EQ(body["path"], c.path) << res->body;
    }
  }
}

// The error's text: the command, the pointer once, why (docs/api.md).
TEST_F(Strategy, EditErrorsNameTheCommandAndTheFieldOnce) {
  const std::string text = cambada();
  auto error_of = [&](const std::string& body_text, json command) {
    auto res = post_json("/api/strategy/edit", {{"text", body_text}, {"command", std::move(command)}});
    return res ? body_json(res)["error"].get<std::string>() : std::string("no answer");
  };
  EXPECT_EQ(error_of(text, {{"type", "setAttraction"}, {"formation", "cambada_2008"}, {"positioning", 0}, {"x", 2}, {"y", 0}}),
            "setAttraction: /formations/cambada_2008/positionings/0/attraction/0: must be in [0, 1]");
  EXPECT_EQ(error_of(text, {{"type", "movePriority"}, {"formation", "cambada_2008"}, {"from", 0}, {"to", 9}}),
            "movePriority: /formations/cambada_2008/priority: priority index 9 does not exist (the list has 5)");
  const json home = {{"type", "setHome"}, {"formation", "cambada_2008"}, {"positioning", 0}, {"x", 1}, {"y", 1}};
  EXPECT_EQ(error_of("{\"profile\": \"hockey\"}", home).rfind("strategy /profile: unknown profile `hockey`", 0), 0u);
  EXPECT_EQ(error_of("[]", home), "strategy: expected an object");
  EXPECT_EQ(error_of("{", home).rfind("strategy: not JSON: ", 0), 0u);
}

TEST_F(Strategy, TargetsAreTeamsForTheBallAndMoveWithIt) {
  const std::string text = cambada();
  const auto strategy = team::decode_strategy(text);
  ASSERT_TRUE(strategy.ok());
  const team::Formation& f = strategy->formations[0];
  for (const team::Vec ball : {team::Vec{0, 0}, team::Vec{6, -3}}) {
    auto res = post_json("/api/strategy/targets", {{"text", text}, {"ball", {ball.x, ball.y}}});
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200) << res->body;
    json body = body_json(res);
    EXPECT_EQ(body["formation"], "cambada_2008");
    ASSERT_EQ(body["targets"].size(), f.positionings.size());
    for (std::size_t i = 0; i < f.positionings.size(); ++i) {
      const team::Vec t = team::target_of(f.positionings[i], ball);
      EXPECT_EQ(body["targets"][i]["name"], f.positionings[i].name);
      EXPECT_DOUBLE_EQ(body["targets"][i]["x"].get<double>(), t.x);
      EXPECT_DOUBLE_EQ(body["targets"][i]["y"].get<double>(), t.y);
    }
    EXPECT_EQ(body["priority"][0], f.positionings[static_cast<std::size_t>(f.priority[0])].name);
  }
  // The striker (home 1, 0; attraction 0.6) at ball (6, -3): 1 + 3.6, -1.8, inside its region.
  json body = body_json(post_json("/api/strategy/targets", {{"text", text}, {"ball", {6, -3}}}));
  EXPECT_DOUBLE_EQ(body["targets"][0]["x"].get<double>(), 4.6);
  EXPECT_DOUBLE_EQ(body["targets"][0]["y"].get<double>(), -1.8);

  // Two robots for five positionings: the two highest priorities are covered.
  body = body_json(post_json("/api/strategy/targets",
                             {{"text", text}, {"ball", {0, 0}},
                              {"robots", {{{"number", 2}, {"x", -6}, {"y", 0}}, {{"number", 3}, {"x", 1}, {"y", 0}}}}}));
  ASSERT_EQ(body["robots"].size(), 2u) << body.dump();
  std::vector<int> taken = {body["robots"][0]["positioning"], body["robots"][1]["positioning"]};
  std::sort(taken.begin(), taken.end());
  std::vector<int> wanted = {f.priority[0], f.priority[1]};
  std::sort(wanted.begin(), wanted.end());
  EXPECT_EQ(taken, wanted);
}

TEST_F(Strategy, TargetsRefuseBadInputAtItsField) {
  const std::string text = cambada();
  const std::vector<std::pair<json, std::string>> cases = {
      {{{"text", text}}, "/ball"},
      {{{"text", text}, {"ball", {1}}}, "/ball"},
      {{{"text", text}, {"ball", {0, 0}}, {"side", "left"}}, "/side"},
      {{{"text", text}, {"ball", {0, 0}}, {"robots", {{{"number", 2}, {"x", 0}}}}}, "/robots/0/y"},
      {{{"text", text}, {"ball", {0, 0}}, {"colour", 1}}, "/colour"},
  };
  for (const auto& [request, path] : cases) {
    auto res = post_json("/api/strategy/targets", request);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << request.dump() << " " << res->body;
    EXPECT_EQ(body_json(res)["path"], path) << res->body;
  }
  auto res = post_json("/api/strategy/targets", {{"text", "{\"profile\": \"msl\"}"}, {"ball", {0, 0}}});
  EXPECT_EQ(res->status, 422);
  res = post_json("/api/strategy/targets", {{"text", text}, {"ball", {0, 0}}, {"formation", "none"}});
  EXPECT_EQ(res->status, 404);
  EXPECT_EQ(body_json(res)["path"], "/formation");
}

}  // namespace
}  // namespace setplay::server::testing
