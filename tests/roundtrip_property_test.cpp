// The printer's two promises over many random setplays: the parser reads back exactly
// the model that was printed (parse(print(x)) == x, node for node), and printing is a
// fixed point (print(parse(print(x))) == print(x)). A failure shows the seed and the text.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstdint>
#include <sstream>
#include <string>
#include <vector>

#include "setplay/core/json.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay_generator.hpp"

namespace setplay {
namespace {

constexpr std::uint64_t kSetplays = 10000;

std::string describe_diagnostics(const Diagnostics& diagnostics, const std::string& text) {
  std::ostringstream out;
  SourceMap map(text);
  for (const Diagnostic& d : diagnostics) out << format_diagnostic(d, "generated", map) << '\n';
  return out.str();
}

// Where two models first differ, through their JSON forms (readable, and spans are
// already known to differ, so they are cut out first).
std::string first_difference(const Document& expected, const Document& actual) {
  auto strip = [](nlohmann::json j) {
    nlohmann::json flat = j.flatten();
    for (auto it = flat.begin(); it != flat.end();) {
      const std::string& key = it.key();
      if (key.find("/span/") != std::string::npos || key.ends_with("/span"))
        it = flat.erase(it);
      else
        ++it;
    }
    return flat;
  };
  const nlohmann::json diff = nlohmann::json::diff(strip(to_json(expected)), strip(to_json(actual)));
  return diff.dump(1).substr(0, 2000);
}

void check_round_trip(std::uint64_t seed, const Document& model, const PrintOptions& options) {
  const std::string text = print(model, options);
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics))
      << "seed " << seed << ": the parser rejects the printed text\n"
      << describe_diagnostics(parsed.diagnostics, text) << "--- text ---\n"
      << text;
  ASSERT_TRUE(parsed.document == model)
      << "seed " << seed << ": parse(print(x)) != x\n"
      << first_difference(model, parsed.document) << "\n--- text ---\n"
      << text;
  ASSERT_EQ(print(parsed.document, options), text)
      << "seed " << seed << ": print(parse(print(x))) != print(x)";
}

TEST(RoundTripProperty, ParseOfPrintIsIdentityForTenThousandSetplays) {
  testgen::GeneratorOptions options;
  for (std::uint64_t seed = 1; seed <= kSetplays; ++seed) {
    Document document;
    document.setplays.push_back(testgen::generate_setplay(seed, options));
    check_round_trip(seed, document, {});
    if (testing::Test::HasFatalFailure()) return;
  }
}

TEST(RoundTripProperty, WholeDocumentsWithDocumentComments) {
  testgen::GeneratorOptions options;
  options.min_setplays = 1;  // the parser reports a file without setplays (E111)
  options.max_setplays = 4;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    check_round_trip(seed, testgen::generate_document(seed, options), {});
    if (testing::Test::HasFatalFailure()) return;
  }
}

// --strict drops the comments; the rest must still read back unchanged.
TEST(RoundTripProperty, StrictPrintReadsBackAsTheModelWithoutComments) {
  testgen::GeneratorOptions options;
  options.with_comments = false;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    Document document = testgen::generate_document(seed, options);
    check_round_trip(seed, document, {.keep_comments = false});
    if (testing::Test::HasFatalFailure()) return;
  }
}

// Deeper nesting than the default, fewer samples.
TEST(RoundTripProperty, DeepNesting) {
  testgen::GeneratorOptions options;
  options.max_depth = 7;
  options.max_steps = 2;
  for (std::uint64_t seed = 1; seed <= 500; ++seed) {
    Document document;
    document.setplays.push_back(testgen::generate_setplay(seed ^ 0xDEE9ull, options));
    check_round_trip(seed ^ 0xDEE9ull, document, {});
    if (testing::Test::HasFatalFailure()) return;
  }
}

// The JSON form of every parsed document survives decoding and re-encoding, spans too.
TEST(RoundTripProperty, JsonOfParsedDocumentsIsTheIdentity) {
  testgen::GeneratorOptions options;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const std::string text = print(testgen::generate_document(seed, options));
    const ParseResult parsed = parse(text);
    const nlohmann::json j = to_json(parsed.document);
    const Result<Document> decoded = from_json<Document>(j);
    ASSERT_TRUE(decoded) << "seed " << seed << ": " << describe(decoded.error());
    const Document& back = *decoded;
    ASSERT_TRUE(back == parsed.document) << "seed " << seed;
    ASSERT_EQ(to_json(back), j) << "seed " << seed;
  }
}

// Whatever the strict decoder accepts, the printer writes as text that the parser reads
// back unchanged: the server turns browser JSON into text this way. Each sample removes
// one field of a generated document's JSON, or empties one of its lists.
void collect_objects(nlohmann::json& j, std::vector<nlohmann::json*>& out) {
  if (j.is_object()) {
    out.push_back(&j);
    for (auto& [key, value] : j.items()) collect_objects(value, out);
  } else if (j.is_array()) {
    for (nlohmann::json& item : j) collect_objects(item, out);
  }
}

TEST(RoundTripProperty, EveryDecodableJsonPrintsAsTextThatReadsBack) {
  testgen::GeneratorOptions options;
  int accepted = 0;
  for (std::uint64_t seed = 1; seed <= 3000; ++seed) {
    nlohmann::json j = to_json(testgen::generate_document(seed, options));
    std::vector<nlohmann::json*> objects;
    collect_objects(j, objects);
    std::uint64_t mix = seed * 0x9E3779B97F4A7C15ull;
    nlohmann::json& victim = *objects[(mix >> 7) % objects.size()];
    std::vector<std::string> keys;
    for (auto& [key, value] : victim.items()) keys.push_back(key);
    if (keys.empty()) continue;
    const std::string key = keys[(mix >> 29) % keys.size()];
    if (victim[key].is_array() && (mix & 1))
      victim[key] = nlohmann::json::array();
    else
      victim.erase(key);
    const Result<Document> decoded = from_json<Document>(j);
    if (!decoded) continue;
    const Document& model = *decoded;
    if (model.setplays.empty()) continue;  // the parser reports a file without setplays (E111)
    ++accepted;
    check_round_trip(seed, model, {});
    if (testing::Test::HasFatalFailure()) return;
  }
  EXPECT_GT(accepted, 300);  // the test must exercise the accepting side too
}

// Every line end may be LF, CRLF or a lone CR (old Mac files): the same document either
// way. A lone CR inside a `;` comment was kept in its text and printed as a space.
TEST(RoundTripProperty, AnyLineEndReadsAsTheSameDocument) {
  testgen::GeneratorOptions options;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const Document model = testgen::generate_document(seed, options);
    const std::string text = print(model);
    for (const char* line_end : {"\r", "\r\n"}) {
      std::string variant;
      for (char c : text) variant += c == '\n' ? std::string(line_end) : std::string(1, c);
      const ParseResult parsed = parse(variant);
      ASSERT_FALSE(has_errors(parsed.diagnostics))
          << "seed " << seed << "\n" << describe_diagnostics(parsed.diagnostics, variant);
      ASSERT_TRUE(parsed.document == model)
          << "seed " << seed << ": line ends " << (line_end[1] ? "CRLF" : "CR") << "\n"
          << first_difference(model, parsed.document);
      ASSERT_EQ(print(parsed.document), text) << "seed " << seed;
    }
  }
}

// Layout: a comment sits at the indentation of the line it precedes (a setplay's
// trailing comments at its header's, above the lone `)` that closes it), and every
// other line ends so that the old library's line joining glues no tokens.
TEST(RoundTripProperty, CommentsAreIndentedLikeWhatTheyPrecede) {
  testgen::GeneratorOptions options;
  for (std::uint64_t seed = 1; seed <= 1000; ++seed) {
    const std::string text = print(testgen::generate_document(seed, options));
    std::vector<std::string> lines;
    std::istringstream in(text);
    for (std::string line; std::getline(in, line);) lines.push_back(line);
    const auto indent = [](const std::string& l) { return l.find_first_not_of(' '); };
    for (std::size_t i = 0; i < lines.size(); ++i) {
      const std::string& line = lines[i];
      if (line.empty()) continue;
      if (line[indent(line)] != ';') {
        ASSERT_TRUE(line.back() == ' ' || line.back() == '(' || line.back() == ')')
            << "seed " << seed << " line " << i + 1 << ": [" << line << "]";
        continue;
      }
      std::size_t next = i + 1;
      while (next < lines.size() && !lines[next].empty() && lines[next][indent(lines[next])] == ';')
        ++next;
      if (next == lines.size()) {  // the document's trailing comments
        ASSERT_EQ(indent(line), 0u) << "seed " << seed << " line " << i + 1;
      } else if (lines[next] == ")") {
        ASSERT_EQ(indent(line), 2u) << "seed " << seed << " line " << i + 1;
      } else {
        ASSERT_EQ(indent(line), indent(lines[next])) << "seed " << seed << " line " << i + 1
                                                     << ":\n" << line << "\n" << lines[next];
      }
    }
  }
}

// The generator itself: the same seed, the same setplay; different seeds, different ones.
TEST(Generator, IsDeterministic) {
  EXPECT_EQ(print(testgen::generate_setplay(42)), print(testgen::generate_setplay(42)));
  EXPECT_NE(print(testgen::generate_setplay(42)), print(testgen::generate_setplay(43)));
  EXPECT_EQ(testgen::generate_setplay_file(7, 50000), testgen::generate_setplay_file(7, 50000));
}

TEST(Generator, FileHasRoughlyTheAskedSize) {
  const std::string file = testgen::generate_setplay_file(3, 200000);
  EXPECT_GE(file.size(), 200000u);
  EXPECT_LT(file.size(), 260000u);
  const ParseResult parsed = parse(file);
  EXPECT_FALSE(has_errors(parsed.diagnostics));
  EXPECT_GT(parsed.document.setplays.size(), 10u);
}

}  // namespace
}  // namespace setplay
