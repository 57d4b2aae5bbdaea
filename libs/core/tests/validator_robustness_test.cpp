// The validator over whatever the parser recovers from damaged text: every finding is
// well formed and located inside the text, whatever the damage.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <optional>
#include <regex>
#include <string>
#include <utility>

#include "hostile_text.hpp"
#include "setplay/core/setplay.hpp"

namespace setplay {
namespace {

constexpr std::string_view kCorner = R"((setplay :name simpleCorner :id 0
 :parameters (list (decimal :name Depth) (regVar :name Zone) (ptVar :name Spot))
 :players (list (playerRole :roleName cornerP)
  (playerRole :roleName receiver) (playerRole :roleName shooter))
 :abortCond (or (time > 600) (bowner :players (player :team opp :number 0)))
 :steps (seq
  (step :id 0 :waitTime 15 :abortTime 70
   :participants (list (at cornerP (pt :x 52 :y 34))
    (at receiver (pt :x Depth :y 25)) (at shooter Zone))
   :condition (playm ck_our) :leadPlayer cornerP
   :transitions (list (nextStep :id 1
    :condition (canPassPl :from cornerP :to receiver)
    :directives (list (do :players cornerP :actions (bto :players receiver :type fast))
     (do :players receiver :actions (seq (intercept) (attentionTo :object (ball))))))))
  (step :id 1 :waitTime 5 :abortTime 70
   :participants (list (at cornerP (rec :points (list (pt :x 40 :y 20) (pt :x 50 :y 30))))
    (at receiver (arc :center (pt ball) :radius_small 1 :radius_large 3 :angle_begin 0 :angle_span 90))
    (at shooter (triang :points (list (pt :x 30 :y 0) (pt :x 36 :y 5) (ptRel :x 1 :y 1 :pt Spot)))))
   :condition (and (bowner :players receiver) (not (playm play_on)))
   :leadPlayer receiver
   :transitions (list (finish
    :condition (canShoot :players shooter)
    :directives (list (do :players shooter :actions (shoot))))
    (abort :condition (ppos :players (list receiver) :min 1 :max 1 :region (regNamed :name outside)))))))
)";

// splitmix64, so that every run damages the text the same way.
struct Random {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  std::size_t below(std::size_t n) { return static_cast<std::size_t>(next() % n); }
};

std::string damage(std::string text, Random& random) {
  static constexpr std::string_view kPieces[] = {"(", ")", " ", "x", ":id", "9", "-", ":region",
                                                 "(list", "receiver", "(pt :x 1 :y 2)", "\n"};
  const std::size_t edits = 1 + random.below(4);
  for (std::size_t i = 0; i < edits && !text.empty(); ++i) {
    const std::size_t at = random.below(text.size());
    switch (random.below(3)) {
      case 0: text.erase(at, 1 + random.below(12)); break;
      case 1: text.insert(at, kPieces[random.below(std::size(kPieces))]); break;
      default: text[at] = "()x :9"[random.below(6)]; break;
    }
  }
  return text;
}

TEST(ValidateRobustness, TheUndamagedTextIsClean) {
  const ParseResult parsed = parse(kCorner);
  ASSERT_TRUE(parsed.diagnostics.empty());
  const Diagnostics diagnostics = validate(parsed.document);
  // The point parameter is ours to use; the FC Portugal library cannot (W301).
  ASSERT_EQ(diagnostics.size(), 1u) << diagnostics.front().code << " " << diagnostics.front().message;
  EXPECT_EQ(diagnostics.front().code, "W301");
}

TEST(ValidateRobustness, DamagedTextGivesWellFormedLocatedFindings) {
  const std::regex code(R"([EW][23][0-9][0-9])");
  Random random{20261213};
  std::size_t with_findings = 0;
  for (int round = 0; round < 1500; ++round) {
    const std::string text = damage(std::string(kCorner), random);
    const ParseResult parsed = parse(text);
    for (const char* profile : {"rcss2d", "msl"}) {
      const Diagnostics diagnostics = validate(parsed.document, {profile});
      with_findings += !diagnostics.empty();
      for (const Diagnostic& d : diagnostics) {
        ASSERT_TRUE(std::regex_match(d.code, code)) << d.code << "\n" << text;
        ASSERT_FALSE(d.message.empty()) << d.code;
        ASSERT_LE(d.span.begin, d.span.end) << d.code;
        ASSERT_LE(d.span.end, text.size()) << d.code << "\n" << text;
      }
    }
  }
  EXPECT_GT(with_findings, 100u);  // the damage does reach the validator
}

using hostile::missing_next_steps;

std::size_t longest_finding(const Diagnostics& diagnostics) {
  std::size_t longest = 0;
  for (const Diagnostic& d : diagnostics) longest = std::max(longest, d.message.size() + d.hint.size());
  return longest;
}

// The first E214 among `diagnostics`, and how many there are.
std::pair<const Diagnostic*, std::size_t> missing_step_findings(const Diagnostics& diagnostics) {
  const Diagnostic* first = nullptr;
  std::size_t count = 0;
  for (const Diagnostic& d : diagnostics) {
    if (d.code != "E214") continue;
    if (first == nullptr) first = &d;
    ++count;
  }
  return {first, count};
}

TEST(ValidateRobustness, AMissingStepsNoteListsTenIdsAndHowManyMore) {
  const ParseResult few = parse(missing_next_steps(3));
  ASSERT_TRUE(few.diagnostics.empty());
  const Diagnostics of_few = validate(few.document);
  const auto [first_of_few, few_count] = missing_step_findings(of_few);
  ASSERT_NE(first_of_few, nullptr);
  EXPECT_EQ(few_count, 3u);
  EXPECT_EQ(first_of_few->hint, "the steps are 0, 1, 2");
  EXPECT_EQ(first_of_few->message, "step 0 goes to step 3, which does not exist");

  const Diagnostics of_many = validate(parse(missing_next_steps(2000)).document);
  const auto [first_of_many, many_count] = missing_step_findings(of_many);
  ASSERT_NE(first_of_many, nullptr);
  EXPECT_EQ(many_count, 2000u);
  EXPECT_EQ(first_of_many->hint, "the steps are 0, 1, 2, 3, 4, 5, 6, 7, 8, 9 and 1990 more");
}

TEST(ValidateRobustness, NoFindingGrowsWithTheFile) {
  // Today's largest finding of a small file bounds that of files 100 times larger,
  // with names of 100 KB.
  const std::string long_name(100000, 'r');
  const std::size_t small = longest_finding(validate(parse(missing_next_steps(20)).document));
  const std::size_t large = longest_finding(validate(parse(missing_next_steps(2000)).document));
  EXPECT_LE(large, small + 8);  // the count of steps has more digits
  const Diagnostics named = validate(parse(missing_next_steps(20, long_name)).document);
  ASSERT_TRUE(std::any_of(named.begin(), named.end(), [](const Diagnostic& d) { return d.code == "E201"; }));
  EXPECT_LE(longest_finding(named), small + 200);
}

TEST(FindingCap, ShowsTheFirstOnesAndCountsTheRestBySeverity) {
  FindingCap cap;
  const Diagnostic warning{Severity::warning, "W216", "w", {}, {}};
  const Diagnostic error{Severity::error, "E214", "e", {}, {}};
  for (std::size_t i = 0; i < kMaxFindingsShown; ++i) EXPECT_TRUE(cap.admit(warning));
  EXPECT_FALSE(cap.summary(7));  // none left out yet
  EXPECT_FALSE(cap.admit(warning));
  const std::optional<Diagnostic> only_warnings = cap.summary(7);
  ASSERT_TRUE(only_warnings);
  EXPECT_EQ(only_warnings->code, "W198");
  EXPECT_EQ(only_warnings->severity, Severity::warning);
  EXPECT_FALSE(cap.admit(error));
  EXPECT_FALSE(cap.admit(warning));
  const std::optional<Diagnostic> summary = cap.summary(7);
  ASSERT_TRUE(summary);
  EXPECT_EQ(summary->code, "E198");
  EXPECT_EQ(summary->severity, Severity::error);
  EXPECT_EQ(summary->message, "3 more findings not shown; only the first 10000 are");
  EXPECT_EQ(summary->span.begin, 7u);
  EXPECT_EQ(cap.errors(), 1u);
  EXPECT_EQ(cap.warnings(), kMaxFindingsShown + 2);
  EXPECT_EQ(cap.dropped(), 3u);
}

}  // namespace
}  // namespace setplay
