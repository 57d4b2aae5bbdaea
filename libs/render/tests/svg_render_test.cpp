#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <regex>
#include <string>

#include "setplay/core/arrows.hpp"
#include "setplay/render/svg.hpp"
#include "setplay/render/svg_writer.hpp"
#include "setplay/core/setplay.hpp"
#include "xml_check.hpp"

namespace setplay::render {
namespace {

using testing::check_xml;

// The thesis corner (seed 001, Fig. 4.7), with the directives of step 2 in a list.
constexpr std::string_view thesis_corner = R"(
(setplay :name simpleCorner :id 0 :invertible false
  :players (list (playerRole :roleName cornerP) (playerRole :roleName receiver) (playerRole :roleName shooter))
  :steps (seq
    (step :id 0 :waitTime 15 :abortTime 70
      :participants (list (at cornerP (pt :x 52 :y 34)) (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
      :condition (playm ck_our)
      :leadPlayer cornerP
      :transitions (list
        (nextStep :id 1 :condition (canPassPl :from cornerP :to receiver)
          :directives (list
            (do :players cornerP :actions (bto :players receiver))
            (do :players receiver :actions (intercept))))))
    (step :id 1 :waitTime 5 :abortTime 70
      :participants (list (at cornerP (pt :x 52 :y 34)) (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
      :condition (and (bowner :players receiver) (playm play_on))
      :leadPlayer receiver
      :transitions (list
        (nextStep :id 2 :condition (canPassPl :from receiver :to shooter)
          :directives (list
            (do :players receiver :actions (bto :players shooter))
            (do :players shooter :actions (intercept))))))
    (step :id 2 :abortTime 70
      :participants (list (at cornerP (pt :x 52 :y 34)) (at receiver (pt :x 40 :y 25)) (at shooter (pt :x 36 :y 2)))
      :condition (and (bowner :players shooter) (playm play_on))
      :leadPlayer shooter
      :transitions (list
        (finish :condition (canShoot :players shooter)
          :directives (list (do :players shooter :actions (shoot))))))))
)";

// One step with every kind of move and region: a run to a rectangle, a dribble into an
// arc, a pass to a named region, a pass to a player, a shot, and two transitions.
constexpr std::string_view every_move = R"(
(setplay :name everyMove :id 9 :invertible false
  :players (list (playerRole :roleName taker) (playerRole :roleName runner) (playerRole :roleName dribbler))
  :steps (seq
    (step :id 0 :waitTime 0 :abortTime 50
      :participants (list (at taker (pt :x 0 :y 0)) (at runner (pt :x -10 :y 10)) (at dribbler (pt :x 10 :y -10)))
      :condition (bpos :region (regNamed :name their_penalty_box))
      :leadPlayer taker
      :transitions (list
        (nextStep :id 1 :condition (canPassPl :from taker :to runner)
          :directives (list
            (do :players runner :actions (pos :region (rec :points (list (pt :x 20 :y 20) (pt :x 30 :y 30) ))))
            (do :players taker :actions (bto :players runner))))
        (nextStep :id 1
          :directives (list
            (do :players dribbler :actions (dribble :region (arc :center (pt :x 30 :y -10) :radius_small 0 :radius_large 4 :angle_begin 0 :angle_span 360)))
            (do :players taker :actions (bto :region (regNamed :name their_penalty_box)))
            (do :players dribbler :actions (shoot))))))
    (step :id 1 :waitTime 0 :abortTime 0 :leadPlayer runner)))
)";

Setplay parse_one(std::string_view text) {
  auto result = parse(text);
  EXPECT_FALSE(has_errors(result.diagnostics));
  EXPECT_EQ(result.document.setplays.size(), 1u);
  if (result.document.setplays.empty()) return {};
  return result.document.setplays.front();
}

const FieldProfile& profile(std::string_view name) {
  const FieldProfile* found = find_profile(name);
  EXPECT_NE(found, nullptr) << name;
  return found != nullptr ? *found : default_profile();
}

std::size_t count(const std::string& text, std::string_view needle) {
  std::size_t n = 0;
  for (std::size_t at = text.find(needle); at != std::string::npos; at = text.find(needle, at + 1)) ++n;
  return n;
}

// ------------------------------------------------------------------ the XML checker
TEST(XmlCheck, AcceptsBalancedDocuments) {
  const auto check = check_xml("<?xml version=\"1.0\"?>\n<svg a=\"1\"><g><path d=\"M0,0\"/></g><!-- ok --></svg>\n");
  EXPECT_TRUE(check.ok) << check.problem;
  EXPECT_EQ(check.elements, 3u);
}

TEST(XmlCheck, RejectsWhatAWriterCanGetWrong) {
  struct Case {
    const char* text;
    const char* problem;
  };
  const Case cases[] = {
      {"<svg><g></svg>", "</svg> closes <g>"},
      {"<svg><g>", "<g> is never closed"},
      {"<svg></svg><svg></svg>", "a second root element"},
      {"<svg a=1></svg>", "unquoted attribute"},
      {"<svg a=\"x<y\"></svg>", "`<` in an attribute value"},
      {"<svg>a & b</svg>", "bare `&`"},
      {"<svg><!-- a -- b --></svg>", "`--` inside a comment"},
      {"</svg>", "closes nothing"},
  };
  for (const auto& c : cases) {
    const auto check = check_xml(c.text);
    EXPECT_FALSE(check.ok) << c.text;
    EXPECT_NE(check.problem.find(c.problem), std::string::npos) << c.text << " -> " << check.problem;
  }
}

// ------------------------------------------------------------------------ the writer
TEST(SvgWriter, EscapesTextAndAttributes) {
  EXPECT_EQ(escape_xml("a<b & \"c\" 'd' >"), "a&lt;b &amp; &quot;c&quot; &apos;d&apos; &gt;");
  EXPECT_EQ(escape_xml(std::string("x\x01y\tz")), "xy\tz");
  SvgWriter svg(10, 10);
  svg.text("text", {{"data-note", "1 < 2 & \"q\""}}, "<script>&</script>");
  svg.raw_comment("a -- b -");
  const std::string out = svg.finish();
  const auto check = check_xml(out);
  EXPECT_TRUE(check.ok) << check.problem << "\n" << out;
  EXPECT_NE(out.find("&lt;script&gt;&amp;&lt;/script&gt;"), std::string::npos);
  EXPECT_NE(out.find("data-note=\"1 &lt; 2 &amp; &quot;q&quot;\""), std::string::npos);
}

TEST(SvgWriter, FormatsCoordinatesShort) {
  const std::pair<double, const char*> cases[] = {
      {12.5, "12.5"}, {-3, "-3"}, {0.333333, "0.33"}, {-0.001, "0"}, {100, "100"}, {2.005, "2.01"}};
  for (const auto& [value, text] : cases) EXPECT_EQ(format_coordinate(value), text) << value;
}

// ------------------------------------------------------------------- the transform
TEST(FieldTransform, MapsCornersCentreAndBack) {
  const auto& rcss = profile("rcss2d");
  const auto t = make_field_transform(rcss, 8, 100, 50);
  struct Case {
    Vec2 field, svg;
  };
  const Case cases[] = {
      {{-52.5, -34}, {100, 50}},            // our goal line, left touch line: top left
      {{52.5, 34}, {100 + 840, 50 + 544}},  // their goal line, right touch line: bottom right
      {{0, 0}, {100 + 420, 50 + 272}},      // centre spot
      {{52, 34}, {100 + 836, 50 + 544}},    // the thesis corner
      {{36, -2}, {100 + 708, 50 + 256}},    // y < 0 (left) is drawn above the centre line
  };
  for (const auto& c : cases) {
    const Vec2 svg = t.to_svg(c.field);
    EXPECT_NEAR(svg.x, c.svg.x, 1e-9) << c.field.x << "," << c.field.y;
    EXPECT_NEAR(svg.y, c.svg.y, 1e-9) << c.field.x << "," << c.field.y;
    const Vec2 back = t.to_field(svg);
    EXPECT_NEAR(back.x, c.field.x, 1e-9);
    EXPECT_NEAR(back.y, c.field.y, 1e-9);
  }
  const auto& msl = profile("msl");
  const auto m = make_field_transform(msl, 40, 0, 0);
  EXPECT_NEAR(m.to_svg({9, 6}).x, 720, 1e-9);
  EXPECT_NEAR(m.to_svg({9, 6}).y, 480, 1e-9);
}

// ---------------------------------------------------------------------- the layout
TEST(Layout, ThesisCornerPositionsAndMoves) {
  const auto setplay = parse_one(thesis_corner);
  const auto figures = layout_setplay(setplay, profile("rcss2d"));
  ASSERT_EQ(figures.size(), 3u);
  // One move a step: the corner pass, the second pass, the shot; interceptors stand at
  // the pass's end already and get no run.
  const MoveKind expected[] = {MoveKind::pass, MoveKind::pass, MoveKind::shot};
  for (std::size_t i = 0; i < 3; ++i) {
    ASSERT_EQ(figures[i].arrows.size(), 1u) << "step " << i;
    EXPECT_EQ(figures[i].arrows[0].kind, expected[i]);
  }
  EXPECT_EQ(figures[0].arrows[0].from, (Vec2{52, 34}));
  EXPECT_EQ(figures[0].arrows[0].to, (Vec2{40, 25}));
  EXPECT_EQ(figures[2].arrows[0].to, (Vec2{52.5, 0}));  // their goal
  EXPECT_EQ(figures[0].ball, (Vec2{52, 34}));            // at the lead player
  EXPECT_EQ(figures[1].ball, (Vec2{40, 25}));            // where the pass went
  ASSERT_EQ(figures[0].players.size(), 3u);
  EXPECT_TRUE(figures[0].players[0].lead);
  EXPECT_EQ(figures[0].players[0].label, "cornerP");
  EXPECT_EQ(figures[0].title, "Step 0 \u00b7 lead cornerP \u00b7 wait 15 \u00b7 abort 70");
  ASSERT_EQ(figures[0].transitions.size(), 1u);
  EXPECT_NE(figures[0].transitions[0].find("step 1"), std::string::npos);
  EXPECT_NE(figures[0].transitions[0].find("canPassPl"), std::string::npos);
}

TEST(Layout, EveryMoveKindAndRegion) {
  const auto setplay = parse_one(every_move);
  const auto& rcss = profile("rcss2d");
  const auto figures = layout_setplay(setplay, rcss, {.step = 0u});
  ASSERT_EQ(figures.size(), 1u);
  const auto& arrows = figures[0].arrows;
  ASSERT_EQ(arrows.size(), 5u);
  auto kinds = [&](MoveKind kind) {
    return std::count_if(arrows.begin(), arrows.end(), [&](const FigureArrow& a) { return a.kind == kind; });
  };
  EXPECT_EQ(kinds(MoveKind::run), 1);
  EXPECT_EQ(kinds(MoveKind::pass), 2);
  EXPECT_EQ(kinds(MoveKind::dribble), 1);
  EXPECT_EQ(kinds(MoveKind::shot), 1);
  // The run goes to the rectangle's centre; the pass of transition A follows the runner's
  // start (a pass to a player aims at where that player stands in the step).
  EXPECT_EQ(arrows[0].kind, MoveKind::run);
  EXPECT_EQ(arrows[0].to, (Vec2{25, 25}));
  EXPECT_EQ(arrows[0].transition, 0u);
  // The shot starts where the dribble ended.
  const auto shot = std::find_if(arrows.begin(), arrows.end(), [](const FigureArrow& a) { return a.kind == MoveKind::shot; });
  EXPECT_EQ(shot->from, (Vec2{30, -10}));
  EXPECT_EQ(shot->transition, 1u);
  // The named region's polygon is the profile's.
  const auto* box = find_named_region(rcss, "their_penalty_box");
  ASSERT_NE(box, nullptr);
  const auto named = std::find_if(figures[0].regions.begin(), figures[0].regions.end(),
                                  [](const FigureRegion& r) { return r.label == "their_penalty_box"; });
  ASSERT_NE(named, figures[0].regions.end());
  EXPECT_EQ(named->polygon, box->polygon);
  // The rectangle has four corners, the full disc is sampled around its centre.
  const auto rect = std::find_if(figures[0].regions.begin(), figures[0].regions.end(),
                                 [](const FigureRegion& r) { return r.polygon.size() == 4 && r.label.empty(); });
  ASSERT_NE(rect, figures[0].regions.end());
  for (const auto& region : figures[0].regions) {
    if (region.polygon.size() <= 4) continue;
    for (const auto& v : region.polygon) EXPECT_NEAR(std::hypot(v.x - 30, v.y + 10), 4, 1e-9);
  }
}

// Issue 26: the browser and the figures drew these five differently; both now read core's
// arrow table (setplay/core/arrows.hpp, GET /api/profiles `actions[].arrow`).
TEST(Layout, ClearOlineInterceptAndReceiveBallAreDrawnFromCoresArrowTable) {
  const auto setplay = parse_one(R"(
(setplay :name arrows :id 3 :invertible false
  :players (list (playerRole :roleName taker) (playerRole :roleName wide) (playerRole :roleName catcher) (playerRole :roleName liner))
  :steps (seq
    (step :id 0 :waitTime 0 :abortTime 50
      :participants (list (at taker (pt :x 0 :y 0)) (at wide (pt :x -10 :y 10)) (at catcher (pt :x 10 :y -10)) (at liner (pt :x -20 :y 0)))
      :condition (playm fk_our)
      :leadPlayer taker
      :transitions (list
        (finish
          :directives (list
            (do :players taker :actions (clear :region (pt :x 30 :y 20)))
            (do :players catcher :actions (receiveBall))
            (do :players wide :actions (intercept))
            (do :players liner :actions (oline :region (pt :x -20 :y 15)))
            (do :players liner :actions (moveToOffSideLine :y 3))))))))
)");
  const auto figures = layout_setplay(setplay, profile("rcss2d"), {.step = 0u});
  ASSERT_EQ(figures.size(), 1u);
  const auto& arrows = figures[0].arrows;
  const auto kind_of = [&](ActionKind k) { return action_arrow(k); };
  EXPECT_EQ(kind_of(ActionKind::clear).style, ArrowStyle::pass);
  EXPECT_EQ(kind_of(ActionKind::moveToOffSideLine).style, ArrowStyle::none);
  ASSERT_EQ(arrows.size(), 4u);
  // clear: a pass to its region; receiveBall and intercept: runs to where it goes; oline: a run.
  EXPECT_EQ(arrows[0].kind, MoveKind::pass);
  EXPECT_EQ(arrows[0].to, (Vec2{30, 20}));
  EXPECT_EQ(arrows[1].kind, MoveKind::run);
  EXPECT_EQ(arrows[1].to, (Vec2{30, 20}));
  EXPECT_EQ(arrows[2].kind, MoveKind::run);
  EXPECT_EQ(arrows[2].to, (Vec2{30, 20}));
  EXPECT_EQ(arrows[3].kind, MoveKind::run);
  EXPECT_EQ(arrows[3].to, (Vec2{-20, 15}));
}

TEST(Layout, UnknownPositionsGoToTheBench) {
  const auto setplay = parse_one(every_move);
  const auto figures = layout_setplay(setplay, profile("rcss2d"), {.step = 1u});
  ASSERT_EQ(figures.size(), 1u);
  // Step 1 states no position: everyone keeps the place step 0's transition gave them.
  for (const auto& player : figures[0].players) EXPECT_TRUE(player.known) << player.label;
  const auto lone = parse_one(R"((setplay :name lone :invertible false
    :players (list (playerRole :roleName nobody))
    :steps (seq (step :id 0 :waitTime 0 :abortTime 0 :leadPlayer nobody))))");
  const auto bench = layout_setplay(lone, profile("rcss2d"));
  ASSERT_EQ(bench.size(), 1u);
  ASSERT_EQ(bench[0].players.size(), 1u);
  EXPECT_FALSE(bench[0].players[0].known);
}

TEST(Layout, PlacesOfTheNextStepAreRuns) {
  // The free-challenge pattern: the passer kicks, then walks to where step 1 puts it.
  const auto setplay = parse_one(R"((setplay :name giveAndGo :id 3 :invertible false
    :players (list (playerRole :roleName passer) (playerRole :roleName taker))
    :steps (seq
      (step :id 0 :waitTime 0 :abortTime 0
        :participants (list (at passer (pt :x -6 :y -2)) (at taker (pt :x -3 :y 2)))
        :leadPlayer passer
        :transitions (list (nextStep :id 1 :directives (list
          (do :players (list passer) :actions (list (bto :players (list taker))))))))
      (step :id 1 :waitTime 0 :abortTime 0
        :participants (list (at passer (pt :x -1 :y -2)) taker)
        :leadPlayer taker))))");
  const auto figures = layout_setplay(setplay, profile("msl"));
  ASSERT_EQ(figures.size(), 2u);
  ASSERT_EQ(figures[0].arrows.size(), 2u);
  EXPECT_EQ(figures[0].arrows[0].kind, MoveKind::pass);
  EXPECT_EQ(figures[0].arrows[1].kind, MoveKind::run);
  EXPECT_EQ(figures[0].arrows[1].from, (Vec2{-6, -2}));
  EXPECT_EQ(figures[0].arrows[1].to, (Vec2{-1, -2}));
  EXPECT_TRUE(figures[1].arrows.empty());
  // A lead that only watches does not stand at the ball: without a trace it is unknown.
  const auto watcher = parse_one(R"((setplay :name watch :id 4 :invertible false
    :players (list (playerRole :roleName guard))
    :steps (seq (step :id 0 :waitTime 0 :abortTime 0
      :participants (list (at guard (pt :x -4 :y 1)))
      :leadPlayer guard
      :transitions (list (finish :directives (list
        (do :players (list guard) :actions (list (attentionTo :object (ball)))))))))))");
  const auto watched = layout_setplay(watcher, profile("msl"));
  ASSERT_EQ(watched.size(), 1u);
  EXPECT_FALSE(watched[0].ball.has_value());
  EXPECT_EQ(render_svg(watcher, profile("msl"))->svg.find("class=\"ball\""), std::string::npos);
  EXPECT_EQ(figures[1].ball, (Vec2{-3, 2}));  // the pass went to the taker
}

// ------------------------------------------------------------------------ the SVG
TEST(RenderSvg, ThesisCornerIsWellFormedWithRolesAndArrows) {
  const auto setplay = parse_one(thesis_corner);
  const auto result = render_svg(setplay, profile("rcss2d"));
  ASSERT_TRUE(result.ok()) << result.error().message;
  const auto check = check_xml(result->svg);
  EXPECT_TRUE(check.ok) << check.problem;
  for (const char* role : {"cornerP", "receiver", "shooter"})
    EXPECT_EQ(count(result->svg, std::string(">") + role + "<"), 3u) << role;  // one label a step
  EXPECT_EQ(count(result->svg, "class=\"arrow "), 3u);
  EXPECT_EQ(count(result->svg, "class=\"arrow pass\""), 2u);
  EXPECT_EQ(count(result->svg, "class=\"arrow shot\""), 1u);
  EXPECT_EQ(count(result->svg, "class=\"step\""), 3u);
  EXPECT_EQ(count(result->svg, "class=\"legend-"), 4u);  // pass, run, dribble, shot
  EXPECT_NE(result->svg.find("Step 2 \u00b7 lead shooter"), std::string::npos);
}

TEST(RenderSvg, PlayersAreDrawnWhereTheTransformPutsThem) {
  const auto setplay = parse_one(thesis_corner);
  const auto result = render_svg(setplay, profile("rcss2d"), {.step = 0u});
  ASSERT_TRUE(result.ok()) << result.error().message;
  ASSERT_EQ(result->panels.size(), 1u);
  const auto& t = result->panels[0];
  EXPECT_NEAR(t.pixels_per_metre, 720.0 / 105.0, 1e-12);
  for (const Vec2 position : {Vec2{52, 34}, Vec2{40, 25}, Vec2{36, 2}}) {
    const Vec2 svg = t.to_svg(position);
    const std::string circle = "cx=\"" + format_coordinate(svg.x) + "\" cy=\"" + format_coordinate(svg.y) +
                               "\" r=\"10\"";
    EXPECT_NE(result->svg.find(circle), std::string::npos) << circle;
  }
  // The field's outer line is the rectangle from (-52.5, -34) to (52.5, 34).
  const Vec2 top_left = t.to_svg({-52.5, -34});
  const std::string line = "x=\"" + format_coordinate(top_left.x) + "\" y=\"" + format_coordinate(top_left.y) +
                           "\" width=\"720\" height=\"" + format_coordinate(68 * 720.0 / 105.0) + "\"";
  EXPECT_NE(result->svg.find(line), std::string::npos) << line;
}

TEST(RenderSvg, ArrowCountFollowsTheDirectives) {
  const auto setplay = parse_one(every_move);
  const auto result = render_svg(setplay, profile("rcss2d"), {.step = 0u});
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(check_xml(result->svg).ok);
  EXPECT_EQ(count(result->svg, "class=\"arrow "), 5u);
  EXPECT_EQ(count(result->svg, "class=\"arrow run\""), 1u);
  EXPECT_EQ(count(result->svg, "class=\"arrow dribble\""), 1u);
  EXPECT_EQ(count(result->svg, "class=\"arrow-tag\""), 5u);  // two alternatives: each arrow says which
  EXPECT_NE(result->svg.find("stroke-dasharray=\"7 5\""), std::string::npos);  // runs are dashed
  EXPECT_GE(count(result->svg, "class=\"region\""), 3u);
}

TEST(RenderSvg, MslFieldUsesItsOwnGeometry) {
  const auto setplay = parse_one(R"((setplay :name kick :id 1 :invertible false
    :players (list (playerRole :roleName toucher) (playerRole :roleName replacer))
    :steps (seq (step :id 0 :waitTime 0 :abortTime 100
      :participants (list (at toucher (pt :x -0.5 :y 0)) (at replacer (pt :x -2 :y 1.5)))
      :leadPlayer toucher
      :transitions (list (finish :directives (list (do :players (list toucher) :actions (list (bto :players (list replacer))))))))))
  )");
  const auto& msl = profile("msl");
  const auto result = render_svg(setplay, msl);
  ASSERT_TRUE(result.ok()) << result.error().message;
  EXPECT_TRUE(check_xml(result->svg).ok);
  ASSERT_EQ(result->panels.size(), 1u);
  const auto& t = result->panels[0];
  EXPECT_NEAR(t.pixels_per_metre, 40, 1e-12);  // 720 px for 18 m
  const Vec2 centre = t.to_svg({0, 0});
  const std::string circle = "cx=\"" + format_coordinate(centre.x) + "\" cy=\"" + format_coordinate(centre.y) +
                             "\" r=\"80\"";  // the 2 m centre circle
  EXPECT_NE(result->svg.find(circle), std::string::npos);
  EXPECT_NE(result->svg.find("18 \u00d7 12 m"), std::string::npos);
}

TEST(RenderSvg, ZoomShowsThePartOfTheFieldInUse) {
  const auto setplay = parse_one(thesis_corner);
  const auto& rcss = profile("rcss2d");
  const auto full = render_svg(setplay, rcss);
  RenderOptions options;
  options.zoom = true;
  const auto zoomed = render_svg(setplay, rcss, options);
  ASSERT_TRUE(zoomed.ok()) << zoomed.error().message;
  const auto check = check_xml(zoomed->svg);
  EXPECT_TRUE(check.ok) << check.problem;
  ASSERT_EQ(zoomed->panels.size(), 3u);
  const auto& t = zoomed->panels[0];
  EXPECT_GT(t.pixels_per_metre, 1.3 * full->panels[0].pixels_per_metre);
  // Every player still lands inside the drawn view, and the transform inverts.
  for (const Vec2 position : {Vec2{52, 34}, Vec2{40, 25}, Vec2{36, 2}}) {
    const Vec2 svg = t.to_svg(position);
    EXPECT_GE(svg.x, t.field_left);
    EXPECT_LE(svg.x, t.field_left + 720);
    EXPECT_GE(svg.y, t.field_top);
    const Vec2 back = t.to_field(svg);
    EXPECT_NEAR(back.x, position.x, 1e-9);
    EXPECT_NEAR(back.y, position.y, 1e-9);
    const std::string circle = "cx=\"" + format_coordinate(svg.x) + "\" cy=\"" + format_coordinate(svg.y) + "\"";
    EXPECT_NE(zoomed->svg.find(circle), std::string::npos) << circle;
  }
  EXPECT_EQ(count(zoomed->svg, "<clipPath"), 3u);
  EXPECT_EQ(count(zoomed->svg, "class=\"arrow "), 3u);
}

TEST(RenderSvg, MissingStepIsAnError) {
  const auto setplay = parse_one(thesis_corner);
  const auto result = render_svg(setplay, profile("rcss2d"), {.step = 7u});
  EXPECT_FALSE(result.ok());
  EXPECT_EQ(result.error().message, "setplay `simpleCorner` has no step 7");
}

TEST(RenderSvg, TextIsEscaped) {
  auto setplay = parse_one(thesis_corner);
  setplay.comment = "corner <left> & \"right\"";
  const auto result = render_svg(setplay, profile("rcss2d"));
  ASSERT_TRUE(result.ok());
  const auto check = check_xml(result->svg);
  EXPECT_TRUE(check.ok) << check.problem;
  EXPECT_NE(result->svg.find("corner &lt;left&gt; &amp; &quot;right&quot;"), std::string::npos);
}

// ------------------------------------------------------------------------ traces
constexpr std::string_view sample_trace =
    R"({"type":"header","setplay":"simpleCorner","profile":"rcss2d"}
{"type":"frame","cycle":0,"ball":{"x":52,"y":34,"vx":0,"vy":0},"players":[{"team":"our","number":10,"role":"cornerP","x":52.4,"y":34.2,"heading":0},{"team":"our","number":7,"role":"receiver","x":41,"y":25,"heading":0},{"team":"opp","number":1,"role":"","x":50,"y":0,"heading":180}],"step":0,"lead":10}
{"type":"frame","cycle":1,"ball":{"x":51,"y":33,"vx":-1,"vy":-1},"players":[{"team":"our","number":10,"role":"cornerP","x":52.3,"y":34.1,"heading":0},{"team":"our","number":7,"role":"receiver","x":40.5,"y":25,"heading":0},{"team":"opp","number":1,"role":"","x":50,"y":0.5,"heading":180}],"step":0,"lead":10}
{"type":"event","cycle":1,"event":"kick"}

{"type":"frame","cycle":2,"ball":{"x":41,"y":26,"vx":0,"vy":0},"players":[{"team":"our","number":10,"role":"cornerP","x":52.3,"y":34.1,"heading":0},{"team":"our","number":7,"role":"receiver","x":40.2,"y":25,"heading":0}],"step":1,"lead":7}
{"type":"summary","outcome":"finished","reason":"step 2 finished","cycles":3,"steps_visited":[0,1]}
)";

TEST(Trace, ReadsFramesAndSummary) {
  const Result<Trace> parsed = parse_trace(sample_trace);
  ASSERT_TRUE(parsed) << parsed.error().message;
  const Trace& trace = *parsed;
  ASSERT_EQ(trace.frames.size(), 3u);
  EXPECT_EQ(trace.outcome, "finished");
  EXPECT_EQ(trace.frames[1].cycle, 1u);
  EXPECT_EQ(trace.frames[1].ball, (Vec2{51, 33}));
  ASSERT_EQ(trace.frames[1].players.size(), 3u);
  EXPECT_EQ(trace.frames[1].players[2].team, Team::opp);
  EXPECT_EQ(trace.frames[0].players[0].role, "cornerP");
  EXPECT_EQ(trace.frames[2].step, 1u);
}

TEST(Trace, BadLinesAreLocated) {
  const std::pair<std::string_view, std::string_view> cases[] = {
      {"{\"type\":\"frame\",\"cycle\":0,\"ball\":{\"x\":1,\"y\":2},\"players\":[]}\nnot json\n", "line 2: not a JSON object"},
      {"{\"type\":\"frame\",\"cycle\":0,\"ball\":{\"x\":1},\"players\":[]}\n", "line 1: ball: expected an object {x, y}"},
      {"\n{\"type\":\"frame\",\"cycle\":0,\"ball\":{\"x\":1,\"y\":1}}\n", "line 2: players: expected an array"},
      {"{\"type\":\"frame\",\"cycle\":\"a\",\"ball\":{\"x\":1,\"y\":1},\"players\":[]}", "line 1: cycle: expected a whole number"},
      {"{\"cycle\":0,\"ball\":{\"x\":1,\"y\":1},\"players\":[]}", "line 1: type: expected a string"},
  };
  for (const auto& [text, message] : cases) {
    const Result<Trace> parsed = parse_trace(text);
    ASSERT_FALSE(parsed) << text;
    EXPECT_EQ(parsed.error().message, message);
  }
}

TEST(RenderSvg, TracePathsAreDrawnPerStep) {
  const auto setplay = parse_one(thesis_corner);
  const Result<Trace> parsed = parse_trace(sample_trace);
  ASSERT_TRUE(parsed) << parsed.error().message;
  const Trace& trace = *parsed;
  const auto figures = layout_setplay(setplay, profile("rcss2d"), {.step = std::nullopt, .trace = &trace});
  ASSERT_EQ(figures.size(), 3u);
  EXPECT_EQ(figures[0].trace_paths.size(), 3u);  // two of ours and the opponent, two frames each
  EXPECT_EQ(figures[0].trace_ball_path.size(), 2u);
  EXPECT_TRUE(figures[1].trace_paths.empty());  // one frame is not a path
  EXPECT_EQ(figures[1].ball, (Vec2{41, 26}));     // the traced ball, not the planned one
  const auto opponents = std::count_if(figures[0].players.begin(), figures[0].players.end(),
                                       [](const FigurePlayer& p) { return p.team == Team::opp; });
  EXPECT_EQ(opponents, 1);

  const auto result = render_svg(setplay, profile("rcss2d"), {.step = std::nullopt, .trace = &trace});
  ASSERT_TRUE(result.ok());
  EXPECT_TRUE(check_xml(result->svg).ok);
  EXPECT_EQ(count(result->svg, "class=\"trace-path\""), 3u);
  EXPECT_EQ(count(result->svg, "class=\"trace-ball\""), 1u);
  EXPECT_NE(result->svg.find("preview: finished"), std::string::npos);
}

}  // namespace
}  // namespace setplay::render
