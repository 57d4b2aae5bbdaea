// The FC Portugal target over HTTP: `target` in /api/parse, POST /api/export, the
// library listing's `exports` field and the rules in /api/profiles.
#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

class ExportRoutes : public ServerTest {};

const json* find_code(const json& diagnostics, const std::string& code) {
  for (const json& d : diagnostics)
    if (d["code"] == code) return &d;
  return nullptr;
}

std::string with_step0_role(std::string text) {
  const std::string from = ":condition (playm ck_our)";
  text.replace(text.find(from), from.size(), ":condition (bowner :players (list cornerP))");
  return text;
}

TEST_F(ExportRoutes, ParseWithTheTargetMakesErrorsOfWhatTheLibraryRefuses) {
  const std::string text = "; note\n" + thesis_corner();
  json plain = body_json(post_json("/api/parse", {{"text", text}}));
  EXPECT_EQ(find_code(plain["diagnostics"], "W305"), nullptr) << "comments are ours without a target";
  const json* no_id = find_code(plain["diagnostics"], "W304");
  ASSERT_NE(no_id, nullptr) << plain.dump();
  EXPECT_EQ((*no_id)["severity"], "warning");

  json target = body_json(post_json("/api/parse", {{"text", text}, {"target", "fcportugal"}}));
  const json* comment = find_code(target["diagnostics"], "W305");
  ASSERT_NE(comment, nullptr) << target.dump();
  EXPECT_EQ((*comment)["severity"], "error");
  EXPECT_EQ((*comment)["line"], 1);
  EXPECT_EQ((*find_code(target["diagnostics"], "W304"))["severity"], "error");
  EXPECT_GE(target["errors"].get<int>(), 2);

  auto unknown = post_json("/api/validate", {{"text", text}, {"target", "splanner"}});
  ASSERT_TRUE(unknown);
  EXPECT_EQ(unknown->status, 400);
  EXPECT_NE(body_json(unknown)["error"].get<std::string>().find("splanner"), std::string::npos);
}

TEST_F(ExportRoutes, ExportGivesTheLoadableTextAndItsRewrites) {
  auto res = post_json("/api/export", {{"text", "; note\n" + thesis_corner()}});
  ASSERT_TRUE(res);
  ASSERT_EQ(res->status, 200) << res->body;
  json body = body_json(res);
  const std::string exported = body["text"];
  EXPECT_EQ(exported.find(';'), std::string::npos);
  EXPECT_NE(exported.find(":name simpleCorner :id 0 "), std::string::npos) << exported;
  EXPECT_EQ(body["target"], "fcportugal");
  ASSERT_NE(find_code(body["diagnostics"], "W304"), nullptr) << body.dump();
}

TEST_F(ExportRoutes, ARefusedExportIs422WithLocatedDiagnostics) {
  auto res = post_json("/api/export", {{"text", with_step0_role(thesis_corner())}, {"target", "fcportugal"}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 422) << res->body;
  json body = body_json(res);
  EXPECT_NE(body["error"].get<std::string>().find("step 0"), std::string::npos) << body.dump();
  const json* refusal = find_code(body["diagnostics"], "W306");
  ASSERT_NE(refusal, nullptr) << body.dump();
  EXPECT_EQ((*refusal)["severity"], "error");
  EXPECT_GT((*refusal)["line"].get<int>(), 1);
  EXPECT_FALSE((*refusal)["hint"].get<std::string>().empty());

  EXPECT_EQ(post_json("/api/export", {{"text", "(setplay"}})->status, 422) << "parse errors first";
  EXPECT_EQ(post_json("/api/export", {{"text", thesis_corner()}, {"target", "none"}})->status, 400);
}

TEST_F(ExportRoutes, TheLibraryListingSaysWhichFilesExport) {
  write_file(library_ / "good.setplay", thesis_corner());
  write_file(library_ / "bad.setplay", with_step0_role(thesis_corner()));
  write_file(library_ / "broken.setplay", "(setplay");
  json files = body_json(client()->Get("/api/library"))["files"];
  ASSERT_EQ(files.size(), 3u);
  std::map<std::string, bool> exports;
  for (const json& f : files) exports[f["name"]] = f["exports"]["fcportugal"];
  EXPECT_TRUE(exports["good"]);
  EXPECT_FALSE(exports["bad"]);
  EXPECT_FALSE(exports["broken"]);
  // A change on disk changes the answer (the cache is keyed by content).
  write_file(library_ / "bad.setplay", thesis_corner() + " ");
  files = body_json(client()->Get("/api/library"))["files"];
  for (const json& f : files)
    if (f["name"] == "bad") {
      EXPECT_TRUE(f["exports"]["fcportugal"].get<bool>());
    }
}

TEST_F(ExportRoutes, TheListingNamesEachFilesProfileAndWhereItComesFrom) {
  write_file(library_ / "corner.setplay", thesis_corner());
  write_file(library_ / "small.setplay", "(setplay :name s :id 0 :players (list k) :steps (step :id 0 "
                                         ":leadPlayer k :participants (list (at k (pt :x 3 :y -2)))))");
  write_file(library_ / "named.setplay", thesis_corner());
  write_file(library_ / "named.scenario.json", R"({"profile": "msl"})");
  std::map<std::string, json> profiles;
  const json files = body_json(client()->Get("/api/library"))["files"];
  for (const json& f : files) profiles[f["name"].get<std::string>()] = f["profile"];
  EXPECT_EQ(profiles["corner"], json({{"name", "rcss2d"}, {"source", "coordinates"}}));
  EXPECT_EQ(profiles["small"], json({{"name", "msl"}, {"source", "coordinates"}}));
  EXPECT_EQ(profiles["named"], json({{"name", "msl"}, {"source", "scenario"}}));
  EXPECT_EQ(body_json(post_json("/api/parse", {{"text", thesis_corner()}}))["inferredProfile"], "rcss2d");
}

TEST_F(ExportRoutes, ProfilesListTheTargetAndItsRules) {
  json profiles = body_json(client()->Get("/api/profiles"));
  ASSERT_EQ(profiles["targets"].size(), 1u);
  const json& target = profiles["targets"][0];
  EXPECT_EQ(target["name"], "fcportugal");
  std::vector<std::string> letters;
  for (const json& rule : target["rules"]) {
    const std::string letter = rule["construct"];
    if (letter != "-") letters.push_back(letter);
    if (rule["code"] == "W305") {
      EXPECT_TRUE(rule["exportRewrites"].get<bool>());
      EXPECT_EQ(rule["export"], "rewrites");
    }
    if (rule["code"] == "W306") {
      EXPECT_FALSE(rule["exportRewrites"].get<bool>());
      EXPECT_EQ(rule["export"], "refuses");
      EXPECT_EQ(rule["severity"], "error");
      EXPECT_TRUE(rule["withoutTarget"].get<bool>());
    }
    if (rule["code"] == "W309") {  // the agent's L: written, with the warning, only under the target
      EXPECT_EQ(rule["export"], "warns");
      EXPECT_EQ(rule["severity"], "warning");
      EXPECT_FALSE(rule["withoutTarget"].get<bool>());
    }
  }
  EXPECT_EQ(letters, (std::vector<std::string>{"A", "B", "C", "D", "E", "F", "G", "H", "I", "J", "K", "K′", "L",
                                               "M", "N", "O", "P", "Q"}));
}

}  // namespace
}  // namespace setplay::server::testing
