// The printer over the real set plays of the library (setplays/) and the dialect
// fixtures (tests/fixtures/): formatting keeps the meaning, is a fixed point, and the
// strict form obeys the old library's line rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> setplay_files() {
  std::vector<fs::path> files;
  for (const char* dir : {"setplays", "tests/fixtures"}) {
    const fs::path root = fs::path(SETPLAY_SOURCE_DIR) / dir;
    if (!fs::exists(root)) continue;
    for (const auto& entry : fs::directory_iterator(root))
      if (entry.path().extension() == ".setplay") files.push_back(entry.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::string read_file(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

TEST(PrinterLibrary, EveryFileFormatsToAFixedPointWithTheSameMeaning) {
  const auto files = setplay_files();
  ASSERT_FALSE(files.empty());
  int formatted = 0;
  for (const fs::path& file : files) {
    const ParseResult original = parse(read_file(file));
    if (has_errors(original.diagnostics)) continue;  // fixtures of broken input
    ++formatted;
    for (const bool keep_comments : {true, false}) {
      const std::string once = print(original.document, {.keep_comments = keep_comments});
      const ParseResult again = parse(once);
      ASSERT_FALSE(has_errors(again.diagnostics)) << file << "\n" << once;
      const Document expected = keep_comments ? original.document : without_comments(original.document);
      EXPECT_TRUE(again.document == expected) << file << " keep_comments=" << keep_comments;
      EXPECT_EQ(print(again.document, {.keep_comments = keep_comments}), once) << file;
      if (!keep_comments) {
        std::istringstream lines(once);
        std::string line;
        while (std::getline(lines, line)) {
          if (line.empty()) continue;
          EXPECT_TRUE(line.back() == ' ' || line.back() == '(' || line.back() == ')')
              << file << ": [" << line << "]";
          if (line.find(":comment (") == std::string::npos) {  // free text may hold a `;`
            EXPECT_EQ(line.find(';'), std::string::npos) << file << ": [" << line << "]";
          }
        }
      }
    }
  }
  EXPECT_GT(formatted, 3);
}

}  // namespace
}  // namespace setplay
