// infer_profile: the field a file's coordinates belong to, checked on the library's
// own plays against the profile their scenarios name.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

std::string slurp(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(InferProfile, EveryLibraryPlayFitsTheFieldItsScenarioNames) {
  int checked = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SETPLAY_SOURCE_DIR) + "/setplays")) {
    if (entry.path().extension() != ".setplay") continue;
    std::filesystem::path scenario = entry.path();
    scenario.replace_extension(".scenario.json");
    std::smatch named;
    const std::string text = slurp(scenario);
    ASSERT_TRUE(std::regex_search(text, named, std::regex(R"re("profile"\s*:\s*"([a-z0-9]+)")re")))
        << scenario;
    EXPECT_EQ(infer_profile(parse(slurp(entry.path())).document).name, named[1].str()) << entry.path();
    ++checked;
  }
  EXPECT_GE(checked, 10);
}

TEST(InferProfile, CoordinatesBeyondTheSmallFieldMeanThe2dPitch) {
  const auto profile_of = [](const std::string& at) {
    return infer_profile(parse("(setplay :name s :id 0 :players (list k) :steps (step :id 0 :leadPlayer k "
                               ":participants (list (at k " + at + "))))").document).name;
  };
  EXPECT_EQ(profile_of("(pt :x 3 :y -2)"), "msl");
  EXPECT_EQ(profile_of("(pt :x 10.5 :y 7)"), "msl") << "within the margin past the lines";
  EXPECT_EQ(profile_of("(pt :x 52 :y 34)"), "rcss2d");
  EXPECT_EQ(profile_of("(rec :points (list (pt :x 0 :y 0) (pt :x 20 :y 1)))"), "rcss2d");
  EXPECT_EQ(profile_of("(regNamed :name field)"), default_profile().name) << "no coordinates";
  EXPECT_EQ(infer_profile(Document{}).name, default_profile().name);
}

}  // namespace
}  // namespace setplay
