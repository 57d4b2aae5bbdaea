// docs/json.md's example must stay true: its text, parsed and converted, gives its JSON
// (spans aside, which the document abbreviates to S).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <regex>
#include <string>

#include "repository_files.hpp"
#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

using nlohmann::json;

// The code blocks after a heading, in order.
std::vector<std::string> code_blocks_after(const std::string& doc, const std::string& heading) {
  std::vector<std::string> blocks;
  std::size_t at = doc.find(heading);
  while (at != std::string::npos) {
    const std::size_t open = doc.find("```", at);
    if (open == std::string::npos) break;
    const std::size_t body = doc.find('\n', open) + 1;
    const std::size_t close = doc.find("```", body);
    if (close == std::string::npos) break;
    blocks.push_back(doc.substr(body, close - body));
    at = close + 3;
  }
  return blocks;
}

void drop_spans(json& j) {
  if (j.is_object()) {
    j.erase("span");
    for (auto& [key, value] : j.items()) drop_spans(value);
  } else if (j.is_array()) {
    for (json& item : j) drop_spans(item);
  }
}

TEST(JsonDocsExample, TextConvertsToTheDocumentedJson) {
  const std::string doc = test_support::read_repository_file("docs/json.md");
  const auto blocks = code_blocks_after(doc, "## Example");
  ASSERT_EQ(blocks.size(), 2u);
  const ParseResult parsed = parse(blocks[0]);
  ASSERT_FALSE(has_errors(parsed.diagnostics));
  json actual = to_json(parsed.document);
  drop_spans(actual);
  json expected = json::parse(std::regex_replace(blocks[1], std::regex(R"(\bS\b)"), "[0, 0]"));
  drop_spans(expected);
  EXPECT_EQ(actual, expected) << json::diff(expected, actual).dump(1);
}

}  // namespace
}  // namespace setplay
