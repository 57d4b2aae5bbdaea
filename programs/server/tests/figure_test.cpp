// POST /api/render: the playbook figure of `setplay render`, for the browser's downloads.
#include "server_fixture.hpp"

namespace setplay::server::testing {
namespace {

class FigureRoutes : public ServerTest {};

TEST_F(FigureRoutes, DrawsTheSetplayOrOneStepAsSvg) {
  auto all = post_json("/api/render", {{"text", thesis_corner()}});
  ASSERT_TRUE(all);
  ASSERT_EQ(all->status, 200) << all->body;
  const json body = body_json(all);
  const std::string svg = body["svg"];
  EXPECT_EQ(svg.rfind("<svg", 0) == 0 || svg.rfind("<?xml", 0) == 0, true) << svg.substr(0, 80);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  EXPECT_EQ(body["setplay"], "simpleCorner");
  EXPECT_EQ(body["profile"], "rcss2d");

  auto one = post_json("/api/render", {{"text", thesis_corner()}, {"step", 1}, {"profile", "msl"}, {"zoom", true}});
  ASSERT_TRUE(one);
  ASSERT_EQ(one->status, 200) << one->body;
  const std::string step_svg = body_json(one)["svg"];
  EXPECT_LT(step_svg.size(), svg.size()) << "one step draws less than all of them";
  EXPECT_EQ(body_json(one)["profile"], "msl");
}

TEST_F(FigureRoutes, ProblemsAreNamed) {
  auto missing_step = post_json("/api/render", {{"text", thesis_corner()}, {"step", 9}});
  ASSERT_TRUE(missing_step);
  EXPECT_EQ(missing_step->status, 422);
  EXPECT_NE(body_json(missing_step)["error"].get<std::string>().find("9"), std::string::npos) << missing_step->body;

  auto broken = post_json("/api/render", {{"text", "(setplay :name x"}});
  ASSERT_TRUE(broken);
  EXPECT_EQ(broken->status, 422);
  EXPECT_TRUE(body_json(broken)["diagnostics"].is_array());

  auto no_setplay = post_json("/api/render", {{"text", thesis_corner()}, {"setplay", 3}});
  ASSERT_TRUE(no_setplay);
  EXPECT_EQ(no_setplay->status, 422);

  for (const json& bad : {json{{"text", thesis_corner()}, {"step", -1}}, json{{"text", thesis_corner()}, {"step", "one"}},
                          json{{"text", thesis_corner()}, {"profile", "hockey"}}, json{{"step", 1}}}) {
    auto res = post_json("/api/render", bad);
    ASSERT_TRUE(res);
    EXPECT_EQ(res->status, 400) << bad.dump() << " " << res->body;
  }
}

}  // namespace
}  // namespace setplay::server::testing
