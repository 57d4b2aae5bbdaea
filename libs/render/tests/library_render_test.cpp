// Every setplay of the library (setplays/*.setplay) draws as well-formed SVG with a
// panel per step, every role labelled, and one arrow per move its directives ask for.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "setplay/render/svg.hpp"
#include "setplay/core/setplay.hpp"
#include "xml_check.hpp"

namespace setplay::render {
namespace {

namespace fs = std::filesystem;

std::string read_text(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<fs::path> library_files() {
  std::vector<fs::path> files;
  for (const auto& entry : fs::directory_iterator(fs::path(SETPLAY_SOURCE_DIR) / "setplays"))
    if (entry.path().extension() == ".setplay") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

// The profile a library file plays on is its scenario's.
std::string profile_of(const fs::path& setplay_file) {
  fs::path scenario = setplay_file;
  scenario.replace_extension(".scenario.json");
  const auto json = nlohmann::json::parse(read_text(scenario), nullptr, false);
  if (json.is_object() && json.contains("profile") && json["profile"].is_string())
    return json["profile"].get<std::string>();
  return "rcss2d";
}

std::size_t count(const std::string& text, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

TEST(LibraryRender, EveryLibrarySetplayDraws) {
  const auto files = library_files();
  ASSERT_FALSE(files.empty());
  for (const auto& file : files) {
    SCOPED_TRACE(file.filename().string());
    const auto parsed = parse(read_text(file));
    ASSERT_FALSE(has_errors(parsed.diagnostics));
    const FieldProfile* profile = find_profile(profile_of(file));
    ASSERT_NE(profile, nullptr);
    for (const auto& setplay : parsed.document.setplays) {
      const auto result = render_svg(setplay, *profile);
      ASSERT_TRUE(result.ok()) << result.error().message;
      const auto check = testing::check_xml(result->svg);
      EXPECT_TRUE(check.ok) << check.problem;
      EXPECT_EQ(count(result->svg, "class=\"step\""), setplay.steps.size());
      EXPECT_EQ(result->panels.size(), setplay.steps.size());
      for (const auto& player : setplay.players) {
        if (!player.is_role()) continue;
        EXPECT_GE(count(result->svg, ">" + player.role + "<"), setplay.steps.size()) << player.role;
      }
      std::size_t arrows = 0;
      for (const auto& figure : layout_setplay(setplay, *profile)) {
        arrows += figure.arrows.size();
        for (const auto& player : figure.players) EXPECT_TRUE(player.known) << player.label;
      }
      EXPECT_EQ(count(result->svg, "class=\"arrow "), arrows);
      // Counted from the directives themselves: one shot arrow per (shoot) and one pass
      // arrow per player a (bto :players ...) names.
      std::size_t shots = 0, passes = 0;
      for (const auto& step : setplay.steps)
        for (const auto& transition : step.transitions)
          for (const auto& directive : transition.directives)
            for (const auto& action : directive.actions) {
              if (directive.forbid) continue;
              if (action.kind == ActionKind::shoot) shots += directive.players.size();
              if (action.kind == ActionKind::bto) passes += directive.players.size() * action.players.size();
            }
      EXPECT_EQ(count(result->svg, "class=\"arrow shot\""), shots);
      EXPECT_EQ(count(result->svg, "class=\"arrow pass\""), passes);
    }
  }
}

}  // namespace
}  // namespace setplay::render
