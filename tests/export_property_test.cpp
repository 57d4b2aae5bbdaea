// The FC Portugal export over every file of the repository and 10,000 generated setplays:
// it either writes text that obeys every rule the library imposes (scanned on the text),
// or refuses with located errors, each naming a construct the library cannot express or
// an error that `check` reports anyway. What it writes reads back as the input, up to
// the documented rewrites (no comments, every setplay a unique :id).
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>

#include "../libs/core/tests/fcportugal_scan.hpp"
#include "setplay/core/setplay.hpp"
#include "setplay_generator.hpp"
#include "valid_setplay.hpp"

namespace setplay {
namespace {

// The refusals of docs/language.md, from the target's table: A, C, D, E, J, K, P and the
// older W211 and W270. The rows the export writes with a warning (K'-O, Q) never refuse.
std::set<std::string> rows_where(TargetExport what) {
  std::set<std::string> codes;
  for (const TargetRule& rule : target_rules(Target::fcportugal))
    if (rule.export_does == what) codes.insert(std::string(rule.code));
  return codes;
}
const std::set<std::string> kRefusals = rows_where(TargetExport::refuses);
const std::set<std::string> kWarnings = rows_where(TargetExport::warns);

TEST(ExportProperty, TheRefusalsAreTheDocumentedRows) {
  EXPECT_EQ(kRefusals, (std::set<std::string>{"W301", "W302", "W303", "W271", "W306", "W307", "W313", "W211", "W270"}));
  EXPECT_EQ(kWarnings, (std::set<std::string>{"W308", "W309", "W310", "W311", "W312", "W314"}));
}

struct Tally {
  int exported = 0;
  int refused = 0;
  std::map<std::string, int> by_code;
};

std::string listing(const Diagnostics& diagnostics, const std::string& text) {
  const SourceMap map(text);
  std::string out;
  for (const Diagnostic& d : diagnostics) out += format_diagnostic(d, "input", map) + "\n";
  return out;
}

// One input through the export, with every property checked.
void check_export(const std::string& text, const std::string& what, Tally& tally) {
  const ParseResult parsed = parse(text);
  if (has_errors(parsed.diagnostics)) return;  // the caller reports parse errors first
  const ExportResult exported = export_document(parsed.document, Target::fcportugal);
  const Diagnostics plain = validate(parsed.document);
  if (!exported.ok()) {
    ++tally.refused;
    EXPECT_TRUE(exported.text.empty()) << what;
    for (const Diagnostic& d : exported.diagnostics) {
      if (d.severity != Severity::error) continue;
      ++tally.by_code[d.code];
      EXPECT_FALSE(d.span.empty()) << what << ": unlocated " << d.code << " " << d.message;
      const bool plain_error = std::any_of(plain.begin(), plain.end(), [&](const Diagnostic& p) {
        return p.code == d.code && p.severity == Severity::error;
      });
      EXPECT_TRUE(kRefusals.count(d.code) != 0 || plain_error)
          << what << ": refused for " << d.code << " " << d.message;
    }
    return;
  }
  ++tally.exported;
  // What the agent plays otherwise than meant is told, located, and written as it is.
  for (const Diagnostic& d : exported.diagnostics)
    if (kWarnings.count(d.code) != 0) {
      ++tally.by_code[d.code];
      EXPECT_EQ(d.severity, Severity::warning) << what << ": " << d.code;
      EXPECT_FALSE(d.span.empty()) << what << ": unlocated " << d.code;
    }
  EXPECT_EQ(test_support::fcportugal_violations(exported.text), std::vector<std::string>{})
      << what << "\n" << exported.text;
  ParseResult reread = parse(exported.text);
  apply_target(reread.diagnostics, Target::fcportugal);  // W104, W105, W106 would be errors now
  ASSERT_FALSE(has_errors(reread.diagnostics)) << what << "\n" << listing(reread.diagnostics, exported.text);
  EXPECT_FALSE(has_errors(validate(reread.document, {.target = Target::fcportugal}))) << what;

  // Up to the rewrites: comments gone, ids assigned. The first claim to an id keeps it.
  Document expected = without_comments(parsed.document);
  ASSERT_EQ(reread.document.setplays.size(), expected.setplays.size()) << what;
  std::set<std::uint32_t> ids, claimed;
  for (std::size_t i = 0; i < expected.setplays.size(); ++i) {
    const auto& id = reread.document.setplays[i].id;
    ASSERT_TRUE(id.has_value()) << what;
    EXPECT_TRUE(ids.insert(*id).second) << what << ": id " << *id << " twice";
    const auto& original = expected.setplays[i].id;
    if (original && claimed.insert(*original).second) {
      EXPECT_EQ(*id, *original) << what;
    }
    expected.setplays[i].id = id;
  }
  EXPECT_TRUE(reread.document == expected) << what << "\n" << exported.text;
}

std::string read_file(const std::filesystem::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

std::vector<std::filesystem::path> setplay_files(const std::string& folder) {
  std::vector<std::filesystem::path> files;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(SETPLAY_SOURCE_DIR) + "/" + folder))
    if (entry.path().extension() == ".setplay") files.push_back(entry.path());
  std::sort(files.begin(), files.end());
  return files;
}

TEST(ExportProperty, EveryLibraryPlayExports) {
  const auto files = setplay_files("setplays");
  ASSERT_GE(files.size(), 10u);
  for (const auto& path : files) {
    const ParseResult parsed = parse(read_file(path));
    const ExportResult exported = export_document(parsed.document, Target::fcportugal);
    EXPECT_TRUE(exported.ok()) << path << "\n" << listing(exported.diagnostics, read_file(path));
  }
}

TEST(ExportProperty, RepositoryFilesExportOrAreRefusedForANamedConstruct) {
  Tally tally;
  for (const std::string folder : {"setplays", "tests/fixtures", "programs/cli/tests/fixtures"})
    for (const auto& path : setplay_files(folder)) check_export(read_file(path), path.string(), tally);
  EXPECT_GT(tally.exported, 10);
  // The fixtures hold what the library refuses: library_freekick (A, C) and the
  // SPlanner 1.0 kick-in (D, E).
  EXPECT_GE(tally.refused, 2);
  for (const char* code : {"W301", "W302", "W303", "W271"}) EXPECT_GT(tally.by_code[code], 0) << code;
}

// The generator aims at every construct, not at valid plays; make_valid() removes the
// validation errors so that most of them reach the export's own rules.
TEST(ExportProperty, TenThousandGeneratedSetplaysExportOrAreRefused) {
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 10000; ++seed) {
    Setplay generated = testgen::generate_setplay(seed);
    testgen::make_valid(generated);
    Document document;
    document.setplays.push_back(generated);
    check_export(print(document), "seed " + std::to_string(seed), tally);
    if (::testing::Test::HasFailure()) break;  // one seed's report is enough to debug
  }
  std::string codes;
  for (const auto& [code, n] : tally.by_code) codes += " " + code + "=" + std::to_string(n);
  std::cout << "exported " << tally.exported << ", refused " << tally.refused << ":" << codes << "\n";
  EXPECT_GT(tally.exported, 500) << "the rewrite path must be exercised";
  EXPECT_GT(tally.refused, 1000) << "the refusal path must be exercised";
}

TEST(ExportProperty, GeneratedDocumentsOfSeveralSetplaysGetUniqueIds) {
  Tally tally;
  for (std::uint64_t seed = 1; seed <= 2000; ++seed) {
    Document document = testgen::generate_document(seed);
    for (Setplay& s : document.setplays) testgen::make_valid(s);
    check_export(print(document), "document seed " + std::to_string(seed), tally);
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(tally.exported, 30);
}

}  // namespace
}  // namespace setplay
