// POST /api/edit and POST /api/template: commands as JSON, the patch and the new model in
// one reply, and the errors a client can make.
#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

class Edit : public ServerTest {};

std::string applied(const std::string& text, const json& patch) {
  std::string out = text;
  out.replace(patch["from"].get<std::size_t>(),
              patch["to"].get<std::size_t>() - patch["from"].get<std::size_t>(),
              patch["text"].get<std::string>());
  return out;
}

TEST_F(Edit, MoveParticipantReturnsThePatchTheUndoAndTheNewModel) {
  const std::string text = thesis_corner();
  auto res = post_json("/api/edit", {{"text", text},
                                     {"command", {{"type", "moveParticipant"}, {"setplay", 0}, {"step", 1},
                                                  {"participant", 2}, {"x", 30.5}, {"y", -4}}}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  const json body = body_json(res);
  EXPECT_TRUE(body["changed"].get<bool>());
  EXPECT_EQ(body["patch"]["text"], "(pt :x 30.5 :y -4)");
  const std::string after = applied(text, body["patch"]);
  EXPECT_EQ(applied(after, body["undo"]), text);
  const json& shooter = body["document"]["setplays"][0]["steps"][1]["participants"][2];
  EXPECT_EQ(shooter["at"]["point"]["x"], 30.5);
  // The spans in the reply are those of the new text.
  const auto span = shooter["at"]["span"];
  EXPECT_EQ(after.substr(span[0].get<std::size_t>(), span[1].get<std::size_t>() - span[0].get<std::size_t>()),
            "(pt :x 30.5 :y -4)");
  EXPECT_EQ(body["errors"], 0) << body["diagnostics"].dump();
  EXPECT_TRUE(body["diagnostics"].is_array());
}

TEST_F(Edit, APatchReplyCarriesOnlyTheChangedNodeAndItsPath) {
  const std::string text = thesis_corner();
  auto res = post_json("/api/edit", {{"text", text}, {"reply", "patch"},
                                     {"command", {{"type", "moveParticipant"}, {"setplay", 0}, {"step", 1},
                                                  {"participant", 2}, {"x", 30.5}, {"y", -4}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  const json body = body_json(res);
  EXPECT_FALSE(body.contains("document"));
  EXPECT_EQ(body["node"]["path"], json::parse(R"(["setplays",0,"steps",1,"participants",2,"at","point"])"));
  EXPECT_EQ(body["node"]["value"]["x"], 30.5);
  // The same node as a full reply's document holds there.
  auto full = body_json(post_json("/api/edit", {{"text", text},
                                                {"command", {{"type", "moveParticipant"}, {"setplay", 0}, {"step", 1},
                                                             {"participant", 2}, {"x", 30.5}, {"y", -4}}}}));
  EXPECT_EQ(full["document"]["setplays"][0]["steps"][1]["participants"][2]["at"]["point"], body["node"]["value"]);
  // A cut: the node around it.
  auto cut = body_json(post_json("/api/edit", {{"text", text}, {"reply", "patch"},
                                               {"command", {{"type", "removeParticipant"}, {"setplay", 0}, {"step", 0},
                                                            {"participant", 1}}}}));
  EXPECT_EQ(cut["node"]["path"], json::parse(R"(["setplays",0,"steps",0])")) << cut.dump();
  EXPECT_EQ(cut["node"]["value"]["participants"].size(), 2u);
}

TEST_F(Edit, ConditionFromTextAndAStructuredNode) {
  const std::string text = thesis_corner();
  auto res = post_json("/api/edit", {{"text", text},
                                     {"command", {{"type", "setCondition"}, {"place", "transition"}, {"setplay", 0},
                                                  {"step", 0}, {"transition", 0}, {"condition", "(playm play_on)"}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(body_json(res)["patch"]["text"], "(playm play_on)");
  auto structured = post_json("/api/edit", {{"text", text},
                                            {"command", {{"type", "setCondition"}, {"place", "step"}, {"setplay", 0},
                                                         {"step", 2}, {"condition", {{"cond", "true"}}}}}});
  ASSERT_EQ(structured->status, 200) << structured->body;
  EXPECT_EQ(body_json(structured)["patch"]["text"], "(true)");
}

TEST_F(Edit, ReplaceNodeWritesOnlyWhatDiffers) {
  const std::string text = thesis_corner();
  auto parsed = body_json(post_json("/api/parse", {{"text", text}}));
  json step = parsed["document"]["setplays"][0]["steps"][2];
  step["participants"][0]["at"]["point"]["x"] = 50;
  auto res = post_json("/api/edit", {{"text", text},
                                     {"command", {{"type", "replaceNode"}, {"setplay", 0}, {"kind", "step"},
                                                  {"at", step["span"][0]}, {"node", step}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  EXPECT_EQ(body_json(res)["patch"]["text"], "(pt :x 50 :y 34)");
}

TEST_F(Edit, ErrorsNameTheCommandOrTheField) {
  const std::string text = thesis_corner();
  auto missing = post_json("/api/edit", {{"text", text},
                                         {"command", {{"type", "removeStep"}, {"setplay", 0}, {"step", 9}}}});
  ASSERT_EQ(missing->status, 422) << missing->body;
  EXPECT_EQ(body_json(missing)["error"], "step 9 does not exist in setplay `simpleCorner` (it has 3 steps)");

  auto unknown = post_json("/api/edit", {{"text", text}, {"command", {{"type", "teleport"}}}});
  ASSERT_EQ(unknown->status, 400);
  EXPECT_NE(body_json(unknown)["error"].get<std::string>().find("unknown command type \"teleport\""), std::string::npos);

  auto typo = post_json("/api/edit", {{"text", text},
                                      {"command", {{"type", "renumberSteps"}, {"setplay", 0}, {"stpe", 1}}}});
  ASSERT_EQ(typo->status, 400);
  EXPECT_EQ(body_json(typo)["path"], "/command/stpe");

  auto bad_number = post_json("/api/edit", {{"text", text},
                                            {"command", {{"type", "moveParticipant"}, {"setplay", 0}, {"step", 0},
                                                         {"participant", 0}, {"x", "far"}, {"y", 0}}}});
  ASSERT_EQ(bad_number->status, 400);
  EXPECT_EQ(body_json(bad_number)["error"], "command.x must be a finite number");

  auto broken = post_json("/api/edit", {{"text", "(setplay :name"}, {"command", {{"type", "renumberSteps"}, {"setplay", 0}}}});
  ASSERT_EQ(broken->status, 422);
  EXPECT_NE(body_json(broken)["error"].get<std::string>().find("does not parse"), std::string::npos);
}

TEST_F(Edit, AddActionTakesThePlayerAsJsonAndTheActionAsTextOrJson) {
  const std::string text = thesis_corner();
  auto res = post_json("/api/edit", {{"text", text},
                                     {"command", {{"type", "addAction"}, {"setplay", 0}, {"step", 2}, {"transition", 0},
                                                  {"player", {{"role", "shooter"}}}, {"action", "(hold)"}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  const json body = body_json(res);
  const json& directives = body["document"]["setplays"][0]["steps"][2]["transitions"][0]["directives"];
  const json& last = directives.back();
  EXPECT_EQ(last["players"][0]["role"], "shooter") << directives.dump();
  EXPECT_EQ(last["actions"].back()["action"], "hold") << directives.dump();
  auto structured = post_json("/api/edit", {{"text", text},
                                            {"command", {{"type", "addAction"}, {"setplay", 0}, {"step", 2}, {"transition", 0},
                                                         {"player", {{"role", "shooter"}}}, {"action", {{"action", "shoot"}}}}}});
  ASSERT_EQ(structured->status, 200) << structured->body;
  auto bad = post_json("/api/edit", {{"text", text},
                                     {"command", {{"type", "addAction"}, {"setplay", 0}, {"step", 2}, {"transition", 0},
                                                  {"player", {{"role", "shooter"}}}, {"action", "(shoot"}}}});
  ASSERT_EQ(bad->status, 422) << bad->body;
  EXPECT_EQ(body_json(bad)["command"], "addAction");
}

TEST_F(Edit, ADragChainOfPatchRepliesGivesWhatFullRepliesGive) {
  // The server remembers the parse of a drag reply's text; the next move must answer
  // exactly as if it parsed again.
  std::string text = thesis_corner();
  std::string full_text = text;
  for (int i = 0; i < 4; ++i) {
    const json command = {{"type", "moveParticipant"}, {"setplay", 0}, {"step", 1},
                          {"participant", 2}, {"x", 10 + i}, {"y", -i}};
    auto light = post_json("/api/edit", {{"text", text}, {"command", command}, {"reply", "patch"}});
    auto full = post_json("/api/edit", {{"text", full_text}, {"command", command}});
    ASSERT_TRUE(light && full);
    ASSERT_EQ(light->status, 200) << light->body;
    EXPECT_EQ(body_json(light)["patch"], body_json(full)["patch"]);
    text = applied(text, body_json(light)["patch"]);
    full_text = applied(full_text, body_json(full)["patch"]);
  }
  EXPECT_EQ(text, full_text);
}

class ScenarioEdit : public ServerTest {};

TEST_F(ScenarioEdit, TheBallAndOpponentsAreNumberPatchesOfTheScenarioText) {
  auto res = post_json("/api/scenario/edit", {{"profile", "msl"}, {"command", {{"type", "moveBall"}, {"x", 1.5}, {"y", -2}}}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  json body = body_json(res);
  EXPECT_EQ(body["base"], "{\n  \"profile\": \"msl\"\n}\n");
  std::string text = body["text"];
  EXPECT_EQ(applied(body["base"], body["patch"]), text);
  EXPECT_EQ(applied(text, body["undo"]), body["base"]);
  EXPECT_EQ(body["scenario"]["ball"]["x"], 1.5);

  res = post_json("/api/scenario/edit", {{"scenario", text}, {"command", {{"type", "addOpponent"}, {"x", 3}, {"y", 1}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  text = body_json(res)["text"];
  res = post_json("/api/scenario/edit", {{"scenario", text}, {"command", {{"type", "moveOpponent"}, {"index", 0}, {"x", 4}, {"y", 1}}}});
  ASSERT_EQ(res->status, 200) << res->body;
  body = body_json(res);
  EXPECT_EQ(body["patch"]["text"], "4");
  EXPECT_EQ(body["scenario"]["opponents"][0]["x"], 4);
  EXPECT_EQ(body["scenario"]["opponents"][0]["behaviour"], "mark_nearest");
}

TEST_F(ScenarioEdit, ThePreviewTakesTheEditorsBallAndOpponentsOnTheDefaultScenario) {
  auto res = post_json("/api/scenario/edit", {{"command", {{"type", "addOpponent"}, {"x", 30}, {"y", 5}}}});
  ASSERT_TRUE(res);
  const std::string editor = body_json(res)["text"];
  res = post_json("/api/preview", {{"text", thesis_corner()}, {"editorScenario", editor}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 200) << res->body;
  res = post_json("/api/preview", {{"text", thesis_corner()}, {"editorScenario", editor}, {"scenario", json::object()}});
  EXPECT_EQ(res->status, 400);
  res = post_json("/api/preview", {{"text", thesis_corner()}, {"editorScenario", "{\"ball\": 1}"}});
  EXPECT_EQ(res->status, 400);
}

TEST_F(ScenarioEdit, ErrorsNameTheFieldOrTheCommand) {
  auto res = post_json("/api/scenario/edit", {{"command", {{"type", "moveBall"}, {"x", "left"}, {"y", 0}}}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_EQ(body_json(res)["path"], "/command/x");
  res = post_json("/api/scenario/edit", {{"command", {{"type", "moveParticipant"}}}});
  EXPECT_EQ(res->status, 400);
  res = post_json("/api/scenario/edit", {{"command", {{"type", "moveOpponent"}, {"index", 3}, {"x", 0}, {"y", 0}}}});
  EXPECT_EQ(res->status, 422);
  EXPECT_EQ(body_json(res)["command"], "moveOpponent");
  res = post_json("/api/scenario/edit", {{"scenario", "{\"ball\": "}, {"command", {{"type", "moveBall"}, {"x", 0}, {"y", 0}}}});
  EXPECT_EQ(res->status, 422);
}

TEST_F(Edit, TemplateIsCanonicalTextThatParsesClean) {
  auto res = post_json("/api/template", {{"name", "corner 2"}});
  ASSERT_EQ(res->status, 200) << res->body;
  const std::string text = body_json(res)["text"];
  EXPECT_NE(text.find("(setplay :name corner_2 :id 0 :invertible false"), std::string::npos) << text;
  auto parsed = body_json(post_json("/api/parse", {{"text", text}}));
  EXPECT_EQ(parsed["errors"], 0) << parsed["diagnostics"].dump();
  auto formatted = body_json(post_json("/api/format", {{"text", text}}));
  EXPECT_EQ(formatted["text"], text);
}

}  // namespace
}  // namespace setplay::server::testing
