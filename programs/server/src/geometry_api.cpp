#include "geometry_api.hpp"

#include <cmath>

#include "api_error.hpp"
#include "setplay/core/resolve.hpp"

namespace setplay::server {

using nlohmann::json;

namespace {

json xy(Vec2 p) { return {{"x", p.x}, {"y", p.y}}; }
json xy(const std::optional<Vec2>& p) { return p ? xy(*p) : json(nullptr); }

json shape_json(const PlacedRegion& region) {
  json out;
  if (!region.shape) {
    out["shape"] = "unknown";
  } else {
    const Shape& shape = *region.shape;
    switch (shape.kind) {
      case Shape::Kind::point:
        out = {{"shape", "point"}, {"x", shape.point.x}, {"y", shape.point.y}};
        break;
      case Shape::Kind::polygon: {
        json points = json::array();
        for (Vec2 p : shape.polygon) points.push_back(xy(p));
        out = {{"shape", "polygon"}, {"points", std::move(points)}};
        break;
      }
      case Shape::Kind::arc:
        out = {{"shape", "arc"},          {"cx", shape.point.x},         {"cy", shape.point.y},
               {"r0", shape.radius_small}, {"r1", shape.radius_large},   {"a0", shape.angle_begin},
               {"span", shape.angle_span}};
        break;
      case Shape::Kind::outside: out["shape"] = "outside"; break;
      case Shape::Kind::nothing: out["shape"] = "unknown"; break;
    }
    out["center"] = xy(shape_centre(shape));
  }
  if (!region.points.empty()) {
    json corners = json::array();
    for (const auto& p : region.points) corners.push_back(xy(p));
    out["corners"] = std::move(corners);
  }
  return out;
}

}  // namespace

std::optional<Vec2> checked_ball(const json& request) {
  const auto it = request.find("ball");
  if (it == request.end() || it->is_null()) return std::nullopt;
  auto coordinate = [&](const char* field) {
    const auto value = it->is_object() ? it->find(field) : it->end();
    if (!it->is_object() || value == it->end() || !value->is_number() || !std::isfinite(value->get<double>()))
      throw ApiError(400, "field \"ball\" must be null or {\"x\": X, \"y\": Y} with finite numbers",
                     {{"path", std::string("/ball/") + field}});
    return value->get<double>();
  };
  return Vec2{coordinate("x"), coordinate("y")};
}

json geometry_json(const Document& document, const std::string& profile, std::optional<Vec2> ball) {
  const FieldProfile* field = find_profile(profile);
  if (!field) field = &default_profile();
  json setplays = json::array();
  for (const Setplay& setplay : document.setplays) {
    json steps = json::array();
    for (const StepGeometry& step : editor_step_geometry(setplay, *field, ball)) {
      json participants = json::array();
      for (const auto& p : step.participants) participants.push_back(xy(p));
      json regions = json::object();
      for (const PlacedRegion& region : step.regions) regions[region.path] = shape_json(region);
      steps.push_back({{"participants", std::move(participants)}, {"regions", std::move(regions)}});
    }
    setplays.push_back({{"steps", std::move(steps)}});
  }
  return {{"setplays", std::move(setplays)}};
}

}  // namespace setplay::server
