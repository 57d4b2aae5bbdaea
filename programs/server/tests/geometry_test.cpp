// The field's geometry in the parse and edit replies (docs/api.md, "The field's
// geometry") is core's resolution: checked on every step of every library file.
#include <filesystem>
#include <fstream>
#include <sstream>

#include "server_fixture.hpp"
#include "setplay/core/resolve.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay::server::testing {
namespace {

namespace fs = std::filesystem;

class Geometry : public ServerTest {};

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream out;
  out << in.rdbuf();
  return out.str();
}

// The region at a step's JSON path ("transitions/0/directives/1/actions/0/region").
const Region* region_at(const Step& step, const std::string& path) {
  std::vector<std::string> parts;
  std::stringstream in(path);
  for (std::string part; std::getline(in, part, '/');) parts.push_back(part);
  auto index = [&](std::size_t i) { return static_cast<std::size_t>(std::stoul(parts.at(i))); };
  std::size_t i = 0;
  const Condition* condition = nullptr;
  const Action* action = nullptr;
  if (parts.at(0) == "participants") {
    const auto& at = step.participants.at(index(1)).at;
    return parts.size() == 3 && parts[2] == "at" && at ? &*at : nullptr;
  }
  if (parts[0] == "condition") {
    condition = &*step.condition;
    i = 1;
  } else if (parts[0] == "transitions") {
    const Transition& transition = step.transitions.at(index(1));
    if (parts.at(2) == "condition") {
      condition = &*transition.condition;
      i = 3;
    } else if (parts[2] == "directives" && parts.at(4) == "actions") {
      action = &transition.directives.at(index(3)).actions.at(index(5));
      i = 6;
    }
  }
  for (; i < parts.size(); i += 2) {
    if (parts[i] == "region") {
      if (condition && condition->region) return &**condition->region;
      if (action && action->region) return &**action->region;
      return nullptr;
    }
    if (condition && parts[i] == "operands") condition = &condition->operands.at(index(i + 1));
    else if (action && parts[i] == "actions") action = &action->actions.at(index(i + 1));
    else return nullptr;
  }
  return nullptr;
}

// The places the reply gives a step's participants, as core's context.
class ReplyPlaces final : public PlaceContext {
 public:
  ReplyPlaces(const FieldProfile& field, const Step& step, const json& places, std::optional<Vec2> ball)
      : field_(field), ball_(ball) {
    for (std::size_t i = 0; i < step.participants.size(); ++i)
      if (!places[i].is_null()) known_.emplace_back(step.participants[i].player, Vec2{places[i]["x"], places[i]["y"]});
  }
  const FieldProfile& field() const override { return field_; }
  Vec2 ball_position() const override { return ball_.value_or(Vec2{}); }
  bool knows_ball() const override { return ball_.has_value(); }
  std::optional<Vec2> player_position(const PlayerRef& player) const override {
    for (const auto& [who, at] : known_)
      if (who == player) return at;
    return std::nullopt;
  }
  const ParameterValue* parameter(std::string_view) const override { return nullptr; }

 private:
  const FieldProfile& field_;
  std::optional<Vec2> ball_;
  std::vector<std::pair<PlayerRef, Vec2>> known_;
};

json xy(const std::optional<Vec2>& p) { return p ? json{{"x", p->x}, {"y", p->y}} : json(nullptr); }

// What the reply must say of a region, from core's resolve_region_strict.
void expect_region(const json& got, const Region& region, const PlaceContext& places, const std::string& where) {
  const auto shape = resolve_region_strict(region, places);
  if (!shape) {
    EXPECT_EQ(got["shape"], "unknown") << where;
    return;
  }
  EXPECT_EQ(got["center"], xy(shape_centre(*shape))) << where;
  switch (shape->kind) {
    case Shape::Kind::point:
      EXPECT_EQ(got["shape"], "point") << where;
      EXPECT_EQ(got["x"], shape->point.x) << where;
      EXPECT_EQ(got["y"], shape->point.y) << where;
      break;
    case Shape::Kind::polygon: {
      EXPECT_EQ(got["shape"], "polygon") << where;
      ASSERT_EQ(got["points"].size(), shape->polygon.size()) << where;
      for (std::size_t i = 0; i < shape->polygon.size(); ++i) EXPECT_EQ(got["points"][i], xy(shape->polygon[i])) << where;
      break;
    }
    case Shape::Kind::arc:
      EXPECT_EQ(got["shape"], "arc") << where;
      EXPECT_EQ(got["cx"], shape->point.x) << where;
      EXPECT_EQ(got["r1"], shape->radius_large) << where;
      EXPECT_EQ(got["span"], shape->angle_span) << where;
      break;
    case Shape::Kind::outside: EXPECT_EQ(got["shape"], "outside") << where; break;
    case Shape::Kind::nothing: ADD_FAILURE() << where; break;
  }
  const auto corners = resolve_region_points(region, places);
  if (corners.empty()) {
    EXPECT_FALSE(got.contains("corners")) << where;
  } else {
    ASSERT_EQ(got["corners"].size(), corners.size()) << where;
    for (std::size_t i = 0; i < corners.size(); ++i) EXPECT_EQ(got["corners"][i], xy(corners[i])) << where;
  }
}

TEST_F(Geometry, ParseRepliesResolveEveryLibraryStepAsCoreDoes) {
  std::size_t files = 0, regions = 0, placed = 0;
  for (const auto& entry : fs::directory_iterator(fs::path(SETPLAY_SOURCE_DIR) / "setplays")) {
    if (entry.path().extension() != ".setplay") continue;
    ++files;
    const std::string text = read_text(entry.path());
    const ParseResult parsed = parse(text);
    const std::string name = std::string(infer_profile(parsed.document).name);
    const FieldProfile& field = *find_profile(name);
    for (const std::optional<Vec2> ball : {std::optional<Vec2>(), std::optional<Vec2>(Vec2{1.5, -2})}) {
      json request = {{"text", text}, {"profile", name}};
      if (ball) request["ball"] = {{"x", ball->x}, {"y", ball->y}};
      auto res = post_json("/api/parse", request);
      ASSERT_TRUE(res);
      ASSERT_EQ(res->status, 200) << res->body;
      const json geometry = body_json(res)["geometry"];
      ASSERT_EQ(geometry["setplays"].size(), parsed.document.setplays.size()) << entry.path();
      for (std::size_t s = 0; s < parsed.document.setplays.size(); ++s) {
        const Setplay& setplay = parsed.document.setplays[s];
        const json& steps = geometry["setplays"][s]["steps"];
        ASSERT_EQ(steps.size(), setplay.steps.size());
        for (std::size_t k = 0; k < setplay.steps.size(); ++k) {
          const Step& step = setplay.steps[k];
          const json& places = steps[k]["participants"];
          ASSERT_EQ(places.size(), step.participants.size());
          const std::string where = entry.path().filename().string() + " step " + std::to_string(step.id);
          const ReplyPlaces context(field, step, places, ball);
          // A participant with a place stands at its region's centre; one without keeps
          // the place it had in the step before.
          for (std::size_t p = 0; p < step.participants.size(); ++p) {
            const Participant& participant = step.participants[p];
            if (participant.at) {
              const auto shape = resolve_region_strict(*participant.at, context);
              if (const auto centre = shape ? shape_centre(*shape) : std::nullopt) {
                EXPECT_EQ(places[p], xy(centre)) << where << " participant " << p;
                ++placed;
              }
            } else if (k > 0) {
              const auto& before = setplay.steps[k - 1].participants;
              for (std::size_t q = 0; q < before.size(); ++q) {
                if (before[q].player == participant.player) {
                  EXPECT_EQ(places[p], steps[k - 1]["participants"][q]) << where << " participant " << p;
                }
              }
            }
          }
          // Every region the step writes is in the reply, resolved as core resolves it.
          std::size_t written = 0;
          for (const auto& [path, got] : steps[k]["regions"].items()) {
            const Region* region = region_at(step, path);
            ASSERT_NE(region, nullptr) << where << " " << path;
            expect_region(got, *region, context, where + " " + path);
            ++regions;
            ++written;
          }
          EXPECT_EQ(written, editor_step_geometry(setplay, field, ball)[k].regions.size()) << where;
        }
      }
    }
  }
  EXPECT_GE(files, 10u);
  EXPECT_GT(regions, 50u);
  EXPECT_GT(placed, 50u);
}

TEST_F(Geometry, UnknownStaysUnknownAndABadBallIs400) {
  const std::string text = R"((setplay :name g :invertible false
    :players (list (playerRole :roleName a) (playerRole :roleName b))
    :steps (seq (step :id 0 :waitTime 0 :abortTime 0
      :participants (list (at a (pt ball)) (at b (pt :x Far :y 0)))
      :leadPlayer a)))";
  auto res = post_json("/api/parse", {{"text", text}});
  ASSERT_TRUE(res);
  const json step = body_json(res)["geometry"]["setplays"][0]["steps"][0];
  EXPECT_EQ(step["participants"], json::parse("[null, null]"));
  EXPECT_EQ(step["regions"]["participants/0/at"]["shape"], "unknown");
  res = post_json("/api/parse", {{"text", text}, {"ball", {{"x", 3}, {"y", 4}}}});
  EXPECT_EQ(body_json(res)["geometry"]["setplays"][0]["steps"][0]["participants"][0], json::parse(R"({"x":3.0,"y":4.0})"));
  res = post_json("/api/parse", {{"text", text}, {"ball", {{"x", "3"}}}});
  ASSERT_TRUE(res);
  EXPECT_EQ(res->status, 400);
  EXPECT_EQ(body_json(res)["path"], "/ball/x");
}

TEST_F(Geometry, EditRepliesCarryTheGeometryOfTheNewText) {
  const std::string text = thesis_corner();
  const json command = {{"type", "moveParticipant"}, {"setplay", 0}, {"step", 0}, {"participant", 1}, {"x", 30}, {"y", 20}};
  for (const char* reply : {"full", "patch"}) {
    auto res = post_json("/api/edit", {{"text", text}, {"command", command}, {"reply", reply}});
    ASSERT_TRUE(res);
    ASSERT_EQ(res->status, 200) << res->body;
    const json step = body_json(res)["geometry"]["setplays"][0]["steps"][0];
    EXPECT_EQ(step["participants"][1], json::parse(R"({"x":30.0,"y":20.0})")) << reply;
    EXPECT_EQ(step["regions"]["participants/1/at"]["center"], json::parse(R"({"x":30.0,"y":20.0})")) << reply;
  }
}

}  // namespace
}  // namespace setplay::server::testing
