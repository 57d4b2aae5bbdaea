// The FC Portugal library target, one row per construct A-Q of docs/language.md: the
// finding (code, place, severity with and without the target, hint) and what the export
// does with it (rewrites it into text the library loads, refuses with a located error,
// or writes it with the warning).
#include <gtest/gtest.h>

#include <algorithm>
#include <string>

#include "fcportugal_scan.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

using test_support::fcportugal_violations;

// Loads in the library as it is. Each row edits it.
constexpr std::string_view kBase = R"((setplay :name t :id 1 :invertible false
 :players (list (playerRole :roleName kicker) (playerRole :roleName mate))
 :steps (seq
  (step :id 0 :waitTime 0 :abortTime 50
   :participants (list (at kicker (pt :x 0 :y 0))
    (at mate (rec :points (list (pt :x 1 :y 1) (pt :x 3 :y 4)))))
   :condition (playm fk_our)
   :leadPlayer kicker
   :transitions (list (finish :condition (bowner :players (list mate))
    :directives (list (do :players (list kicker) :actions (list (bto :players (list mate))))))))))
)";

enum class Export { rewritten, refused, kept };

struct Edit {
  std::string_view replace, with;  // `replace` empty: append `with`
};

struct Row {
  std::string_view construct;
  Edit edit;
  std::string_view code;
  std::string_view marker;  // the diagnostic starts where `marker` first occurs, plus `shift`
  int shift;
  Severity under_target;
  bool warns_without_target;
  Export export_outcome;
  Edit second_edit = {};  // a row that needs two edits of kBase
};

void apply(std::string& text, const Edit& edit) {
  if (edit.replace.empty()) {
    text += std::string(edit.with);
    return;
  }
  const std::size_t at = text.find(edit.replace);
  ASSERT_NE(at, std::string::npos) << edit.replace;
  text.replace(at, edit.replace.size(), edit.with);
}

std::string edited(const Row& row) {
  std::string text(kBase);
  apply(text, row.edit);
  if (!row.second_edit.with.empty() || !row.second_edit.replace.empty()) apply(text, row.second_edit);
  return text;
}

constexpr Severity E = Severity::error, W = Severity::warning;
constexpr std::string_view kFarMate = "(at mate (pt :x 30 :y 0))";
constexpr std::string_view kMatePlace = "(at mate (rec :points (list (pt :x 1 :y 1) (pt :x 3 :y 4))))";
constexpr std::string_view kFinishOnMate = "(finish :condition (bowner :players (list mate))";

const Row kRows[] = {
    {"A", {":invertible false", ":invertible false :parameters (list (decimal :name d) (ptVar :name p))"},
     "W301", "(ptVar", 0, E, true, Export::refused},
    {"B", {"(pt :x 3 :y 4)))", "(pt :x 3 :y 4) ))"}, "W106", "(pt :x 3 :y 4) ))", 14, E, true,
     Export::rewritten},
    {"C", {"(bto :players (list mate))", "(bto :players (list mate)) (attentionTo :object (list (ball) mate))"},
     "W302", "(attentionTo", 0, E, true, Export::refused},
    {"D", {kFinishOnMate, "(finish :condition (and (true) (bowner :players (list mate)))"}, "W303", "(true)", 0,
     E, true, Export::refused},
    {"E", {"(bto :players (list mate))", "(clear :region (regNamed :name field))"}, "W271", "(clear", 0, E,
     true, Export::refused},
    {"F", {":invertible false", ":invertable false"}, "W104", ":invertable", 0, E, true, Export::rewritten},
    {"G", {" :id 1 ", " "}, "W304", "(setplay", 0, E, true, Export::rewritten},
    {"H", {"", "; a coach's note\n"}, "W305", "; a coach", 0, E, false, Export::rewritten},
    {"I", {"", "(setplay :name u :id 1 :players (list k) :steps (step :id 0 :leadPlayer k "
               ":participants (list k) :transitions (list (finish))))\n"},
     "W262", "(setplay :name u", 0, E, true, Export::rewritten},
    {"J", {":condition (playm fk_our)", ":condition (bowner :players (list kicker))"}, "W306",
     "(list kicker))", 6, E, true, Export::refused},
    // The agent in a match (rcssserver 19, the FC Portugal team).
    {"K", {"(bto :players (list mate))", "(dribble :region (pt :player mate))"}, "W307", "(pt :player mate)",
     0, E, true, Export::refused},
    {"Kprime", {kMatePlace, kFarMate}, "W308", "(list mate) :region", 6, W, true, Export::kept,
     {kFinishOnMate, "(finish :condition (ppos :players (list mate) :region (regNamed :name their_penalty_box))"}},
    {"L", {kMatePlace, "(at mate (pt :x 1.5 :y 0))"}, "W309", "(at mate", 0, W, false, Export::kept},
    {"M", {kFinishOnMate, "(finish :condition (canShoot :players (list mate))"}, "W310", "(list mate))", 6, W,
     false, Export::kept},
    {"N", {":condition (playm fk_our)", ""}, "W311", "(step :id 0", 0, W, false, Export::kept},
    {"O", {":invertible false", ":invertible true"}, "W312", "(setplay", 0, W, false, Export::kept,
     {"(playm fk_our)", "(playm ck_our)"}},
    {"P", {"", "(setplay :name u :id 2 :players (list k) :steps (step :id 0 :leadPlayer k :participants "
               "(list (at k (pt :x 40 :y 20))) :condition (playm fk_our) :transitions (list (finish))))\n"},
     "W313", "(setplay :name u", 0, E, false, Export::refused},
    {"Q", {"(playm fk_our)", "(playm fk_opp)"}, "W314", "(playm fk_opp)", 0, W, false, Export::kept},
};

const Diagnostic* find_code(const Diagnostics& diagnostics, std::string_view code) {
  const auto it = std::find_if(diagnostics.begin(), diagnostics.end(),
                               [&](const Diagnostic& d) { return d.code == code; });
  return it == diagnostics.end() ? nullptr : &*it;
}

Diagnostics check(const std::string& text, Target target) {
  ParseResult parsed = parse(text);
  Diagnostics all = parsed.diagnostics;
  apply_target(all, target);
  const Diagnostics found = validate(parsed.document, {.target = target});
  all.insert(all.end(), found.begin(), found.end());
  return all;
}

std::string listing(const Diagnostics& diagnostics, const std::string& text) {
  const SourceMap map(text);
  std::string out;
  for (const Diagnostic& d : diagnostics) out += format_diagnostic(d, "t", map) + "\n";
  return out;
}

class TargetConstruct : public ::testing::TestWithParam<Row> {};

TEST_P(TargetConstruct, HasItsSeverityUnderTheTargetAtItsPlace) {
  const Row& row = GetParam();
  const std::string text = edited(row);
  const Diagnostics found = check(text, Target::fcportugal);
  const Diagnostic* d = find_code(found, row.code);
  ASSERT_NE(d, nullptr) << row.construct << "\n" << listing(found, text);
  EXPECT_EQ(d->severity, row.under_target);
  EXPECT_FALSE(d->hint.empty()) << "the finding names the rewrite";
  const SourceMap map(text);
  const std::size_t expected = text.find(row.marker) + static_cast<std::size_t>(row.shift);
  const LineColumn want = map.locate(static_cast<std::uint32_t>(expected));
  const LineColumn got = map.locate(d->span.begin);
  EXPECT_EQ(got.line, want.line) << row.construct;
  EXPECT_EQ(got.column, want.column) << row.construct;
}

TEST_P(TargetConstruct, IsAWarningWithoutTheTargetWhenItCrashesOrDropsASetplay) {
  const Row& row = GetParam();
  const std::string text = edited(row);
  const Diagnostics found = check(text, Target::none);
  const Diagnostic* d = find_code(found, row.code);
  if (!row.warns_without_target) {
    EXPECT_EQ(d, nullptr) << listing(found, text);
    return;
  }
  ASSERT_NE(d, nullptr) << listing(found, text);
  EXPECT_EQ(d->severity, Severity::warning);
  EXPECT_FALSE(has_errors(found)) << listing(found, text);
}

TEST_P(TargetConstruct, ExportRewritesItOrRefusesWithALocatedError) {
  const Row& row = GetParam();
  const std::string text = edited(row);
  const ParseResult parsed = parse(text);
  ASSERT_FALSE(has_errors(parsed.diagnostics)) << listing(parsed.diagnostics, text);
  const ExportResult exported = export_document(parsed.document, Target::fcportugal);
  if (row.export_outcome == Export::refused) {
    EXPECT_FALSE(exported.ok());
    EXPECT_TRUE(exported.text.empty()) << "nothing is written";
    const Diagnostic* d = find_code(exported.diagnostics, row.code);
    ASSERT_NE(d, nullptr) << listing(exported.diagnostics, text);
    EXPECT_EQ(d->severity, Severity::error);
    EXPECT_FALSE(d->span.empty()) << "located";
    EXPECT_FALSE(d->hint.empty()) << "names the rewrite that would load";
    return;
  }
  ASSERT_TRUE(exported.ok()) << listing(exported.diagnostics, text);
  EXPECT_EQ(find_code(exported.diagnostics, "E399"), nullptr) << "the export reads its output back";
  if (row.export_outcome == Export::kept) {
    const Diagnostic* d = find_code(exported.diagnostics, row.code);
    ASSERT_NE(d, nullptr) << "the export warns: " << listing(exported.diagnostics, text);
    EXPECT_EQ(d->severity, Severity::warning);
    EXPECT_EQ(find_code(check(exported.text, Target::fcportugal), row.code) != nullptr, true)
        << "written as it is: " << exported.text;
  }
  EXPECT_EQ(fcportugal_violations(exported.text), std::vector<std::string>{}) << exported.text;
  const ParseResult reread = parse(exported.text);
  EXPECT_TRUE(reread.diagnostics.empty()) << listing(reread.diagnostics, exported.text);
  const Diagnostics again = validate(reread.document, {.target = Target::fcportugal});
  EXPECT_FALSE(has_errors(again)) << listing(again, exported.text);
}

TEST_P(TargetConstruct, IsTheTablesRow) {
  const Row& row = GetParam();
  const auto rules = target_rules(Target::fcportugal);
  const auto rule = std::find_if(rules.begin(), rules.end(), [&](const TargetRule& r) { return r.code == row.code; });
  ASSERT_NE(rule, rules.end()) << row.code;
  EXPECT_EQ(rule->construct, row.construct == "Kprime" ? "K′" : row.construct);
  EXPECT_EQ(rule->under_target, row.under_target);
  EXPECT_EQ(rule->without_target, row.warns_without_target);
  const TargetExport expected = row.export_outcome == Export::rewritten ? TargetExport::rewrites
                                : row.export_outcome == Export::refused ? TargetExport::refuses
                                                                        : TargetExport::warns;
  EXPECT_EQ(rule->export_does, expected);
}

INSTANTIATE_TEST_SUITE_P(FcPortugal, TargetConstruct, ::testing::ValuesIn(kRows),
                         [](const auto& test_info) { return std::string(test_info.param.construct); });

TEST(TargetFcPortugal, TheBaseSetplayLoadsAsItIs) {
  const std::string text(kBase);
  const Diagnostics found = check(text, Target::fcportugal);
  EXPECT_TRUE(found.empty()) << listing(found, text);
  EXPECT_EQ(fcportugal_violations(text), std::vector<std::string>{});
}

TEST(TargetFcPortugal, MissingIdsGetFreeIdsAndTheFirstClaimKeepsItsId) {
  const std::string text =
      "(setplay :name a :players (list k) :steps (step :id 0 :leadPlayer k :participants k))\n"
      "(setplay :name b :id 0 :players (list k) :steps (step :id 0 :leadPlayer k :participants k))\n"
      "(setplay :name c :id 0 :players (list k) :steps (step :id 0 :leadPlayer k :participants k))\n"
      "(setplay :name d :id 2 :players (list k) :steps (step :id 0 :leadPlayer k :participants k))\n";
  const ExportResult exported = export_document(parse(text).document, Target::fcportugal);
  ASSERT_TRUE(exported.ok()) << listing(exported.diagnostics, text);
  const Document out = parse(exported.text).document;
  ASSERT_EQ(out.setplays.size(), 4u);
  EXPECT_EQ(out.setplays[0].id, 1u) << "0 and 2 are named by setplays of the file";
  EXPECT_EQ(out.setplays[1].id, 0u) << "the first claim to 0 keeps it";
  EXPECT_EQ(out.setplays[2].id, 3u);
  EXPECT_EQ(out.setplays[3].id, 2u);
  // Each rewrite is told, located at its setplay (beside the agent's W311: no play mode).
  EXPECT_EQ(std::count_if(exported.diagnostics.begin(), exported.diagnostics.end(),
                          [](const Diagnostic& d) { return d.code == "W304" || d.code == "W262"; }),
            2);
}

TEST(TargetFcPortugal, RecAndTriangPointListsCloseWithoutASpace) {
  Setplay s;
  s.name = "r";
  s.id = 0;
  Step step;
  Participant p;
  p.player.role = "k";
  Rectangle rec;
  rec.points = {Point{PointXY{{1, {}}, {2, {}}}, {}}, Point{PointXY{{3, {}}, {4, {}}}, {}}};
  p.at = Region{rec, {}};
  step.participants.push_back(p);
  s.players.push_back(p.player);
  step.lead_player = p.player;
  s.steps.push_back(step);
  const std::string text = print(s);
  EXPECT_NE(text.find("(rec :points (list (pt :x 1 :y 2) (pt :x 3 :y 4)))"), std::string::npos) << text;
}

TEST(TargetFcPortugal, TargetNamesRoundTrip) {
  EXPECT_EQ(find_target("fcportugal"), Target::fcportugal);
  EXPECT_EQ(find_target("none"), Target::none);
  EXPECT_EQ(find_target("splanner"), std::nullopt);
  EXPECT_EQ(target_name(Target::fcportugal), "fcportugal");
}

}  // namespace
}  // namespace setplay
