// Field profiles: dimensions, physics, and the geometry of every named region.
#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <string>
#include <vector>

#include "setplay/core/geometry.hpp"
#include "setplay/core/vocabulary.hpp"

namespace setplay {
namespace {

double signed_twice_area(const std::vector<Vec2>& polygon) {
  double sum = 0;
  for (std::size_t i = 0; i < polygon.size(); ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % polygon.size()];
    sum += a.x * b.y - b.x * a.y;
  }
  return sum;
}

bool is_convex_ccw(const std::vector<Vec2>& polygon) {
  const std::size_t n = polygon.size();
  if (n < 3) return false;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    const Vec2& c = polygon[(i + 2) % n];
    const double cross = (b.x - a.x) * (c.y - b.y) - (b.y - a.y) * (c.x - b.x);
    if (cross <= 0) return false;
  }
  return true;
}

// Strictly inside (points are sampled off the band boundaries).
bool contains(const std::vector<Vec2>& polygon, Vec2 p) {
  const std::size_t n = polygon.size();
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2& a = polygon[i];
    const Vec2& b = polygon[(i + 1) % n];
    if ((b.x - a.x) * (p.y - a.y) - (b.y - a.y) * (p.x - a.x) <= 0) return false;
  }
  return true;
}

const std::vector<Vec2>& polygon_of(const FieldProfile& profile, std::string_view name) {
  const NamedRegionGeometry* region = find_named_region(profile, name);
  if (region == nullptr) {
    ADD_FAILURE() << "no region " << name << " in " << profile.name;
    static const std::vector<Vec2> none;
    return none;
  }
  return region->polygon;
}

// Grid samples strictly inside the field, off every band boundary (the offset 0.37
// keeps them off sixths, thirds, halves and the penalty-area lanes of both profiles).
std::vector<Vec2> field_samples(const FieldProfile& profile) {
  std::vector<Vec2> samples;
  for (int i = 0; i < 40; ++i)
    for (int j = 0; j < 40; ++j)
      samples.push_back({-profile.length / 2 + profile.length * (i + 0.37) / 40,
                         -profile.width / 2 + profile.width * (j + 0.37) / 40});
  return samples;
}

void expect_partition(const FieldProfile& profile, const std::vector<std::string_view>& names) {
  for (const Vec2& p : field_samples(profile)) {
    int count = 0;
    for (std::string_view name : names) count += contains(polygon_of(profile, name), p);
    EXPECT_EQ(count, 1) << profile.name << " at (" << p.x << ", " << p.y << ") starting "
                        << names.front();
  }
}

class Profiles : public ::testing::TestWithParam<std::string_view> {
 protected:
  const FieldProfile& profile() const {
    const FieldProfile* p = find_profile(GetParam());
    EXPECT_NE(p, nullptr);
    return p != nullptr ? *p : default_profile();
  }
};

TEST_P(Profiles, EveryRegionIsAConvexCounterClockwisePolygonWithAUniqueName) {
  std::set<std::string_view> names;
  for (const NamedRegionGeometry& region : profile().named_regions) {
    EXPECT_TRUE(names.insert(region.name).second) << "duplicate " << region.name;
    EXPECT_TRUE(is_convex_ccw(region.polygon)) << region.name;
    EXPECT_GT(signed_twice_area(region.polygon), 0) << region.name;
  }
}

TEST_P(Profiles, EveryRegionOverlapsTheFieldAndStaysNearIt) {
  const FieldProfile& p = profile();
  const double tolerance = 1.0 + 1e-9;  // outer bands reach 1 m outside
  for (const NamedRegionGeometry& region : p.named_regions) {
    double cx = 0, cy = 0;
    for (const Vec2& v : region.polygon) {
      EXPECT_LE(std::abs(v.x), p.length / 2 + tolerance) << region.name;
      EXPECT_LE(std::abs(v.y), p.width / 2 + tolerance) << region.name;
      cx += v.x / static_cast<double>(region.polygon.size());
      cy += v.y / static_cast<double>(region.polygon.size());
    }
    EXPECT_LT(std::abs(cx), p.length / 2) << region.name;  // centroid on the field
    EXPECT_LT(std::abs(cy), p.width / 2) << region.name;
  }
}

TEST_P(Profiles, EveryNameOfBothVocabulariesIsDefined) {
  const char* names[] = {
      // the library's agent2d set
      "field", "our_middle_field", "their_middle_field", "our_penalty_box", "their_penalty_box",
      "left", "right", "far_left", "mid_left", "centre_left", "centre_right", "mid_right",
      "far_right", "our_back", "our_middle", "our_front", "their_front", "their_middle",
      "their_back", "sl_1", "sl_5", "sl_9", "sr_9", "sr_5", "sr_1",
      // the thesis BNF
      "outside", "our_leftwing", "our_rightwing", "our_leftwing_back", "our_leftwing_middle",
      "our_leftwing_front", "our_rightwing_back", "our_rightwing_middle", "our_rightwing_front",
      "our_middle_back", "our_middle_front", "our_middle_back_right", "our_middle_back_left",
      "our_middle_front_right", "our_middle_front_left", "our_left_box", "our_center_box",
      "our_goalie_area", "our_right_box", "our_goal_left", "our_goal_center", "our_goal_right",
      "defensive_third", "middle_third", "attacking_third", "their_leftwing", "their_rightwing",
      "their_leftwing_back", "their_leftwing_middle", "their_leftwing_front",
      "their_rightwing_back", "their_rightwing_middle", "their_rightwing_front",
      "their_middle_back", "their_middle_front", "their_middle_back_right",
      "their_middle_back_left", "their_middle_front_right", "their_middle_front_left",
      "their_left_box", "their_center_box", "their_goalie_area", "their_right_box",
      "their_goal_left", "their_goal_center", "their_goal_right"};
  for (const char* name : names) EXPECT_NE(find_named_region(profile(), name), nullptr) << name;
  EXPECT_EQ(find_named_region(profile(), "middle_box"), nullptr);
}

TEST_P(Profiles, AliasesResolveToTheirCanonicalRegion) {
  for (const RegionAlias& alias : profile().aliases) {
    const NamedRegionGeometry* canonical = find_named_region(profile(), alias.canonical);
    ASSERT_NE(canonical, nullptr) << alias.canonical;
    EXPECT_EQ(find_named_region(profile(), alias.alias), canonical) << alias.alias;
    // An alias is never also a region name of its own.
    bool shadowed = false;
    for (const NamedRegionGeometry& region : profile().named_regions)
      shadowed |= region.name == alias.alias;
    EXPECT_FALSE(shadowed) << alias.alias;
  }
  EXPECT_EQ(find_named_region(profile(), "opp_penalty_box")->name, "their_penalty_box");
  EXPECT_EQ(find_named_region(profile(), "our_goal_box")->name, "our_goalie_area");
  EXPECT_EQ(find_named_region(profile(), "opp_goal_box")->name, "their_goalie_area");
}

TEST_P(Profiles, BandsHalvesAndThirdsPartitionTheField) {
  const FieldProfile& p = profile();
  expect_partition(p, {"our_back", "our_middle", "our_front", "their_front", "their_middle",
                       "their_back"});
  expect_partition(p, {"far_left", "mid_left", "centre_left", "centre_right", "mid_right",
                       "far_right"});
  expect_partition(p, {"our_middle_field", "their_middle_field"});
  expect_partition(p, {"left", "right"});
  expect_partition(p, {"defensive_third", "middle_third", "attacking_third"});
  // The thesis lanes and depth bands tile the field too.
  std::vector<std::string_view> thesis_cells;
  for (const char* side : {"our_", "their_"}) {
    for (const char* wing : {"leftwing", "rightwing"})
      for (const char* depth : {"_back", "_middle", "_front"})
        thesis_cells.push_back(find_named_region(p, std::string(side) + wing + depth)->name);
    for (const char* cell : {"middle_back_left", "middle_back_right", "middle_front_left",
                             "middle_front_right"})
      thesis_cells.push_back(find_named_region(p, std::string(side) + cell)->name);
  }
  // ... except the middle lane's middle band, which the BNF leaves unnamed: sample it out.
  for (const Vec2& sample : field_samples(p)) {
    const double depth = std::abs(sample.x);
    const bool unnamed_middle = std::abs(sample.y) < p.penalty_area_width / 2 &&
                                depth > p.length / 6 && depth < p.length / 3;
    int count = 0;
    for (std::string_view name : thesis_cells) count += contains(polygon_of(p, name), sample);
    EXPECT_EQ(count, unnamed_middle ? 0 : 1) << sample.x << ", " << sample.y;
  }
}

TEST_P(Profiles, SlicesFanOutFromTheirGoalAndDoNotOverlap) {
  const FieldProfile& p = profile();
  std::vector<std::string> slices;
  for (int k = 1; k <= 9; ++k) slices.push_back("sl_" + std::to_string(k));
  for (int k = 9; k >= 1; --k) slices.push_back("sr_" + std::to_string(k));
  ASSERT_EQ(slices.size(), 18u);
  for (const std::string& name : slices) {
    const auto& polygon = polygon_of(p, name);
    ASSERT_EQ(polygon.size(), 3u) << name;
    bool has_apex = false;
    for (const Vec2& v : polygon) has_apex |= std::abs(v.x - p.length / 2) < 1e-9 && std::abs(v.y) < 1e-9;
    EXPECT_TRUE(has_apex) << name;
  }
  // Left slices are at y < 0, right ones at y > 0.
  EXPECT_LT(polygon_of(p, "sl_3")[1].y + polygon_of(p, "sl_3")[2].y, 0);
  EXPECT_GT(polygon_of(p, "sr_3")[1].y + polygon_of(p, "sr_3")[2].y, 0);
  // Points near their goal, away from the slice edges, fall in exactly one slice.
  for (int a = 0; a < 180; ++a) {
    const double degrees = 90.0 + a + 0.5;  // from the right goal line round to the left one
    const double r = p.length / 6;
    const Vec2 sample{p.length / 2 + r * std::cos(degrees * M_PI / 180),
                      r * std::sin(degrees * M_PI / 180)};
    int count = 0;
    for (const std::string& name : slices) count += contains(polygon_of(p, name), sample);
    EXPECT_EQ(count, 1) << degrees;
  }
}

TEST_P(Profiles, BoxesAndGoalAreasSitOnTheirGoalLines) {
  const FieldProfile& p = profile();
  const auto x_extent = [&](std::string_view name) {
    double lo = 1e9, hi = -1e9;
    for (const Vec2& v : polygon_of(p, name)) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
    return std::pair{lo, hi};
  };
  EXPECT_DOUBLE_EQ(x_extent("their_penalty_box").second, p.length / 2);
  EXPECT_DOUBLE_EQ(x_extent("their_penalty_box").first, p.length / 2 - p.penalty_area_length);
  EXPECT_DOUBLE_EQ(x_extent("our_penalty_box").first, -p.length / 2);
  EXPECT_DOUBLE_EQ(x_extent("our_goalie_area").second, -p.length / 2 + p.goal_area_length);
  // The box's three columns tile the penalty box.
  for (const char* side : {"our_", "their_"}) {
    const std::string box = std::string(side) + "penalty_box";
    for (int i = 0; i < 40; ++i) {
      const double y = -p.penalty_area_width / 2 + p.penalty_area_width * (i + 0.5) / 40;
      const double x = (side[0] == 'o' ? -1 : 1) * (p.length / 2 - p.penalty_area_length / 3);
      if (std::abs(std::abs(y) - p.goal_area_width / 2) < 1e-3) continue;
      int count = 0;
      for (const char* column : {"left_box", "center_box", "right_box"})
        count += contains(polygon_of(p, std::string(side) + column), {x, y});
      EXPECT_EQ(count, 1) << box << " y " << y;
      EXPECT_TRUE(contains(polygon_of(p, box), {x, y}));
    }
  }
  // Goal strips lie across the goal mouth, left (y < 0) to right.
  EXPECT_LT(polygon_of(p, "their_goal_left")[0].y, polygon_of(p, "their_goal_center")[0].y);
  EXPECT_LT(polygon_of(p, "their_goal_center")[0].y, polygon_of(p, "their_goal_right")[0].y);
}

// The preview's and the checks' penalty area (geometry.hpp) is the named region the text,
// the figures and the browser draw: the same bounds, worked out from the same sizes.
TEST_P(Profiles, TheirPenaltyAreaIsTheNamedRegion) {
  const FieldProfile& p = profile();
  const PenaltyArea area = their_penalty_area(p);
  double lo_x = 1e9, hi_x = -1e9, hi_y = -1e9;
  for (const Vec2& v : polygon_of(p, "their_penalty_box")) {
    lo_x = std::min(lo_x, v.x), hi_x = std::max(hi_x, v.x), hi_y = std::max(hi_y, std::abs(v.y));
    EXPECT_TRUE(area.holds(v)) << v.x << ", " << v.y;
  }
  EXPECT_DOUBLE_EQ(area.min_x, lo_x);
  EXPECT_DOUBLE_EQ(area.goal_line, hi_x);
  EXPECT_DOUBLE_EQ(area.half_width, hi_y);
}

TEST_P(Profiles, OutsideIsTheComplementOfTheField) {
  const NamedRegionGeometry* outside = find_named_region(profile(), "outside");
  ASSERT_NE(outside, nullptr);
  EXPECT_TRUE(outside->outside);
  EXPECT_EQ(outside->polygon, find_named_region(profile(), "field")->polygon);
  int flagged = 0;
  for (const NamedRegionGeometry& region : profile().named_regions) flagged += region.outside;
  EXPECT_EQ(flagged, 1);
}

TEST_P(Profiles, PhysicsIsPositiveAndPlausible) {
  const FieldProfile& p = profile();
  EXPECT_GT(p.cycle_seconds, 0);
  EXPECT_GT(p.player_speed_max, 0);
  EXPECT_GT(p.ball_speed_max, p.player_speed_max);
  EXPECT_GT(p.ball_decay, 0);
  EXPECT_LT(p.ball_decay, 1);
  EXPECT_GT(p.kickable_distance, p.player_radius + p.ball_radius);
  EXPECT_GT(p.max_pass_distance, 0);
  EXPECT_LT(p.max_pass_distance, p.length);
  EXPECT_LT(p.goal_width, p.goal_area_width);
  EXPECT_LT(p.goal_area_width, p.penalty_area_width);
  EXPECT_LT(p.penalty_area_width, p.width);
  EXPECT_GT(p.players_per_team, 0);
}

INSTANTIATE_TEST_SUITE_P(All, Profiles, ::testing::Values("rcss2d", "msl"));

TEST(ProfileTable, DefaultIsRcss2dAndNumbersMatchTheLeagues) {
  EXPECT_EQ(default_profile().name, "rcss2d");
  EXPECT_EQ(find_profile("spl"), nullptr);
  const FieldProfile& rcss = *find_profile("rcss2d");
  EXPECT_DOUBLE_EQ(rcss.length, 105);
  EXPECT_DOUBLE_EQ(rcss.width, 68);
  EXPECT_DOUBLE_EQ(rcss.goal_width, 14.02);
  EXPECT_DOUBLE_EQ(rcss.cycle_seconds, 0.1);
  EXPECT_DOUBLE_EQ(rcss.ball_decay, 0.94);
  EXPECT_DOUBLE_EQ(rcss.player_speed_max * rcss.cycle_seconds, 1.05);
  EXPECT_DOUBLE_EQ(rcss.ball_speed_max * rcss.cycle_seconds, 3.0);
  EXPECT_DOUBLE_EQ(rcss.max_pass_distance, 35);
  EXPECT_EQ(rcss.players_per_team, 11);
  const FieldProfile& msl = *find_profile("msl");
  EXPECT_DOUBLE_EQ(msl.length, 18);
  EXPECT_DOUBLE_EQ(msl.width, 12);
  EXPECT_DOUBLE_EQ(msl.cycle_seconds, 0.04);
  EXPECT_DOUBLE_EQ(msl.player_radius * 2, 0.485);
  EXPECT_DOUBLE_EQ(msl.player_speed_max, 2.0);
  // Same names in every profile, so a setplay moves between leagues unchanged.
  ASSERT_EQ(rcss.named_regions.size(), msl.named_regions.size());
  for (std::size_t i = 0; i < rcss.named_regions.size(); ++i)
    EXPECT_EQ(rcss.named_regions[i].name, msl.named_regions[i].name);
}

TEST(ProfileTable, RegionsScaleWithTheirProfile) {
  const auto& rcss = find_named_region(*find_profile("rcss2d"), "their_back")->polygon;
  const auto& msl = find_named_region(*find_profile("msl"), "their_back")->polygon;
  EXPECT_DOUBLE_EQ(rcss[0].x, 105.0 / 3);
  EXPECT_DOUBLE_EQ(msl[0].x, 18.0 / 3);
}

}  // namespace
}  // namespace setplay

namespace setplay {
namespace {

// The one list of profile names every message and option uses: the table's, in order.
TEST(ProfileNames, AreTheTablesInOrderAndJoinForMessages) {
  const auto names = profile_names();
  ASSERT_EQ(names.size(), field_profiles().size());
  std::string joined;
  for (std::size_t i = 0; i < names.size(); ++i) {
    EXPECT_EQ(names[i], field_profiles()[i].name);
    EXPECT_EQ(find_profile(names[i]), &field_profiles()[i]);
    joined += (i == 0 ? "" : ", ") + std::string(names[i]);
  }
  EXPECT_EQ(profile_names_text(), joined);
  EXPECT_NE(profile_names_text().find("rcss2d"), std::string::npos);
}

}  // namespace
}  // namespace setplay
