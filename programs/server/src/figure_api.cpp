#include "figure_api.hpp"

#include "api_error.hpp"
#include "language_api.hpp"
#include "setplay/render/svg.hpp"

namespace setplay::server {

using nlohmann::json;

namespace {

// An optional non-negative integer field, at most `limit`.
std::optional<std::uint32_t> optional_index(const json& request, const char* field, std::uint32_t limit) {
  if (!request.contains(field) || request.at(field).is_null()) return std::nullopt;
  const json& value = request.at(field);
  if (!value.is_number_integer() || value.get<std::int64_t>() < 0 || value.get<std::int64_t>() > limit) {
    throw ApiError(400, std::string("\"") + field + "\" must be an integer from 0 to " + std::to_string(limit));
  }
  return static_cast<std::uint32_t>(value.get<std::int64_t>());
}

}  // namespace

json render_route(const json& request) {
  const std::string& text = required_string(request, "text");
  const FieldProfile& profile = *find_profile(checked_profile(request));
  const ParseResult parsed = parse_cleanly(text);
  const auto& setplays = parsed.document.setplays;
  const std::uint32_t index = optional_index(request, "setplay", 1u << 20).value_or(0);
  if (index >= setplays.size()) {
    throw ApiError(422, setplays.empty() ? std::string("the text has no setplay to draw")
                                         : "setplay " + std::to_string(index) + " does not exist (the text has " +
                                               std::to_string(setplays.size()) + ")");
  }
  render::RenderOptions options;
  options.step = optional_index(request, "step", 65535);
  options.zoom = request.contains("zoom") && request.at("zoom").is_boolean() && request.at("zoom").get<bool>();
  if (auto width = optional_index(request, "width", 4000)) options.field_pixels = std::max<std::uint32_t>(*width, 200);
  const auto rendered = render::render_svg(setplays[index], profile, options);
  if (!rendered.ok()) throw ApiError(422, rendered.error().message);
  return {{"svg", rendered->svg}, {"setplay", setplays[index].name}, {"profile", profile.name}};
}

}  // namespace setplay::server
