// check_each (a setplay at a time, what `setplay check` runs) against the whole-model
// check it replaced: parse(), infer_profile(), validate() and the merge by position. The
// same findings in the same order, byte for byte once formatted, for every file of the
// repository, the fuzz seeds, files joined in pairs (a Middle-Size file before a 2D one
// leaves the profile open for a while), and generated files, whole and damaged.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "setplay/core/setplay.hpp"
#include "setplay_generator.hpp"
#include "test_random.hpp"

namespace setplay {
namespace {

std::string line(const Diagnostic& d, const SourceMap& map) { return format_diagnostic(d, "in", map) + "\n"; }

// The check as it was: the whole model, then the validator's batches merged with the
// parser's findings (sorted by position), the parser's first at one place.
std::string whole_model_check(const std::string& text, const FieldProfile* profile) {
  const SourceMap map(text);
  const ParseResult parsed = parse(text);
  const std::string name(profile != nullptr ? profile->name : infer_profile(parsed.document).name);
  std::string out;
  std::size_t next = 0;
  const Diagnostics& syntax = parsed.diagnostics;
  validate(parsed.document, {.profile = name}, [&](Diagnostics& batch) {
    for (const Diagnostic& d : batch) {
      while (next < syntax.size() && syntax[next].span.begin <= d.span.begin) out += line(syntax[next++], map);
      out += line(d, map);
    }
  });
  while (next < syntax.size()) out += line(syntax[next++], map);
  return out;
}

std::string streamed_check(const std::string& text, const FieldProfile* profile) {
  const SourceMap map(text);
  std::string out;
  check_each(text, profile, [&](const Diagnostic& d) { out += line(d, map); });
  return out;
}

// Under the inferred profile and under each profile given.
void expect_same(const std::string& text, const std::string& what) {
  EXPECT_EQ(streamed_check(text, nullptr), whole_model_check(text, nullptr)) << what;
  for (const FieldProfile& profile : field_profiles())
    EXPECT_EQ(streamed_check(text, &profile), whole_model_check(text, &profile)) << what << " --profile " << profile.name;
}

std::string read(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

std::vector<std::filesystem::path> repository_files() {
  std::vector<std::filesystem::path> files;
  for (const char* folder : {"setplays", "tests/fixtures", "programs/cli/tests/fixtures", "tests/fuzz/corpus/text"}) {
    const std::filesystem::path root = std::filesystem::path(SETPLAY_SOURCE_DIR) / folder;
    for (const auto& entry : std::filesystem::recursive_directory_iterator(root))
      if (entry.is_regular_file() && (entry.path().extension() == ".setplay" || std::string(folder).find("corpus") != std::string::npos))
        files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

TEST(CheckStream, EveryRepositoryFileAndFuzzSeed) {
  const auto files = repository_files();
  ASSERT_GT(files.size(), 30u);
  for (const auto& path : files) expect_same(read(path), path.string());
}

TEST(CheckStream, RepositoryFilesJoinedInPairs) {
  const auto files = repository_files();
  testgen::Random random(13);
  for (std::size_t i = 0; i < files.size(); ++i) {
    const auto& other = files[random.below(files.size())];
    expect_same(read(files[i]) + "\n" + read(other), files[i].string() + " + " + other.string());
  }
}

// A generated file, then the same damaged: a slice cut out, a parenthesis or a stray
// word put in, the end cut off. The parser recovers at setplay boundaries, so its
// findings fall between and inside the validator's.
TEST(CheckStream, GeneratedFilesWholeAndDamaged) {
  const auto files = repository_files();
  const std::vector<std::string> inserts = {"(", ")", " junk ", "(setplay ", ":name", "\"", ";", "(step"};
  for (std::uint64_t seed = 1; seed <= 400; ++seed) {
    testgen::GeneratorOptions options;
    options.max_setplays = 5;
    std::string text = print(testgen::generate_document(seed, options));
    testgen::Random random(seed);
    // Now and then a repository file first: its profile, or none, holds for a while.
    if (random.percent(30)) text = read(files[random.below(files.size())]) + "\n" + text;
    const std::string what = "seed " + std::to_string(seed);
    expect_same(text, what);
    std::string cut = text;
    const std::size_t at = random.below(cut.size());
    cut.erase(at, random.below(200));
    expect_same(cut, what + " cut at " + std::to_string(at));
    std::string inserted = text;
    for (int k = 0; k < 3; ++k)
      inserted.insert(random.below(inserted.size() + 1), random.pick(inserts));
    expect_same(inserted, what + " with inserts");
    expect_same(text.substr(0, random.below(text.size())), what + " cut short");
  }
}

// A setplay whose findings depend on the profile (player 7 exists in 2D, not in
// Middle-Size) and has no coordinates, then setplays that decide the profile late: its
// findings must wait for the decision and then be the decided profile's.
TEST(CheckStream, FindingsWaitForTheProfile) {
  const std::string open =
      "(setplay :name open :id 1 :players (list (player :team our :number 7)) :steps (seq (step :id 0)))\n";
  const auto with_point = [](const char* name, int id, const char* x) {
    return "(setplay :name " + std::string(name) + " :id " + std::to_string(id) +
           " :players (list (playerRole :roleName a)) :steps (seq (step :id 0 :participants (list (at a (pt :x " +
           x + " :y 1))))))\n";
  };
  const std::string middle_size = open + with_point("near", 2, "3") + with_point("near2", 3, "4");
  const std::string two_d = open + with_point("near", 2, "3") + with_point("far", 3, "40");
  const std::string none = open + open;
  for (const std::string& text : {middle_size, two_d, none}) expect_same(text, text);
  // The decisions differ, and so do the open setplay's findings.
  EXPECT_NE(streamed_check(middle_size, nullptr).find("player number 7 does not exist"), std::string::npos);
  EXPECT_EQ(streamed_check(two_d, nullptr).find("player number 7"), std::string::npos);
  EXPECT_EQ(streamed_check(none, nullptr).find("player number 7"), std::string::npos);
}

TEST(CheckStream, EmptyAndJunkTexts) {
  for (const std::string text : {"", " ", "(a) (a) (a)", ")", "(setplay", "; only a comment\n",
                                 "(setplay :name a :id 1 :steps (seq (step :id 0)))(setplay :name a :id 1 :steps (seq (step :id 0)))"})
    expect_same(text, "`" + text + "`");
}

}  // namespace
}  // namespace setplay
