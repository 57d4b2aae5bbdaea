// Step figures -> one SVG page: a header with the legend, then one field panel per step
// in a grid. Every coordinate goes through a FieldTransform, so metres stay metres.
#include <algorithm>
#include <cmath>

#include "setplay/render/svg.hpp"
#include "setplay/render/svg_writer.hpp"

namespace setplay::render {
namespace {

namespace palette {
constexpr const char* page = "#f4f5f0";
constexpr const char* card = "#ffffff";
constexpr const char* card_edge = "#d5dad3";
constexpr const char* grass = "#3d8b47";
constexpr const char* grass_stripe = "#449650";
constexpr const char* line = "#f7fbf5";
constexpr const char* ours = "#1f5aa6";
constexpr const char* theirs = "#c8322f";
constexpr const char* lead_ring = "#ffc62b";
constexpr const char* region_fill = "#ffe38a";
constexpr const char* region_edge = "#ffd23f";
constexpr const char* text = "#1f2a22";
constexpr const char* muted = "#5d6b61";
constexpr const char* label_halo = "#1c3b22";
constexpr const char* trace_ours = "#a8d1ff";
constexpr const char* trace_theirs = "#ffb1ab";
constexpr const char* trace_ball = "#15201a";
}  // namespace palette

constexpr const char* sans = "DejaVu Sans, Helvetica, Arial, sans-serif";
constexpr const char* mono = "DejaVu Sans Mono, Menlo, Consolas, monospace";
constexpr double player_radius_px = 10;
constexpr double caption_line_px = 17;
constexpr double title_px = 30;
constexpr double bench_px = 34;
constexpr double gap_px = 18;
constexpr double header_px = 78;

struct MoveStyle {
  const char* colour;
  double width;
  const char* dash;  // empty: solid
};

MoveStyle style_of(MoveKind kind) {
  switch (kind) {
    case MoveKind::pass: return {"#fff27a", 2.6, ""};
    case MoveKind::run: return {"#ffffff", 2.2, "7 5"};
    case MoveKind::dribble: return {"#ffa64d", 2.2, "2 3"};
    case MoveKind::shot: return {"#ff4f4f", 3.6, ""};
  }
  return {"#ffffff", 2, ""};
}

std::string num(double value) { return format_coordinate(value); }

// One path command, "M12,3.5" or " L4,5" (built by appending: GCC 12 warns falsely on
// `"literal" + std::string&&` chains).
std::string cmd(char command, double x, double y) {
  std::string out;
  if (command != 'M') out += ' ';
  out += command;
  out += num(x);
  out += ',';
  out += num(y);
  return out;
}

std::string points_attribute(const std::vector<Vec2>& points, const FieldTransform& transform) {
  std::string out;
  for (const auto& point : points) {
    const Vec2 p = transform.to_svg(point);
    if (!out.empty()) out += ' ';
    out += num(p.x) + "," + num(p.y);
  }
  return out;
}

std::string truncate(const std::string& text, double width_px, double char_px) {
  const auto limit = static_cast<std::size_t>(std::max(8.0, width_px / char_px));
  // Count code points, not bytes, so the arrows and dots in captions do not shorten them.
  std::size_t count = 0, cut = text.size();
  for (std::size_t i = 0; i < text.size(); ++i) {
    if ((static_cast<unsigned char>(text[i]) & 0xC0) == 0x80) continue;
    if (count == limit - 1) {
      cut = i;
      break;
    }
    ++count;
  }
  if (cut >= text.size()) return text;
  return text.substr(0, cut) + "\u2026";
}

struct PanelGeometry {
  double left = 0, top = 0, width = 0, height = 0;
  double margin = 0;  // grass around the view
  double view_width = 0, view_height = 0;  // pixels of field shown (all of it unzoomed)
  FieldTransform transform;
  bool has_bench = false;
};

double goal_depth_m(const FieldProfile& profile) {
  return std::max(0.5, profile.length * 0.02);
}

double panel_height(const StepFigure& figure, double view_height, double margin) {
  const bool bench = std::any_of(figure.players.begin(), figure.players.end(),
                                 [](const FigurePlayer& p) { return !p.known; });
  const double captions =
      (figure.condition.empty() ? 0 : 1) + static_cast<double>(figure.transitions.size());
  return title_px + view_height + 2 * margin + (bench ? bench_px : 0) +
         captions * caption_line_px + 10;
}

void draw_markers(SvgWriter& svg) {
  svg.open("defs");
  for (MoveKind kind : {MoveKind::pass, MoveKind::run, MoveKind::dribble, MoveKind::shot}) {
    const auto style = style_of(kind);
    svg.open("marker", {{"id", "head-" + std::string(move_kind_name(kind))},
                        {"viewBox", "0 0 10 10"}, {"refX", "8"}, {"refY", "5"},
                        {"markerUnits", "userSpaceOnUse"},
                        {"markerWidth", kind == MoveKind::shot ? "14" : "11"},
                        {"markerHeight", kind == MoveKind::shot ? "14" : "11"},
                        {"orient", "auto"}});
    svg.empty("path", {{"d", "M0,0 L10,5 L0,10 L2.5,5 z"}, {"fill", style.colour}});
    svg.close();
  }
  svg.close();
}

void draw_field(SvgWriter& svg, const FieldProfile& profile, const PanelGeometry& panel) {
  const auto& t = panel.transform;
  const double half_l = profile.length / 2, half_w = profile.width / 2;
  const double s = t.pixels_per_metre;
  svg.open("g", {{"class", "field"}});
  // Grass with the margin, then mowing stripes inside the lines.
  svg.empty("rect", {{"x", num(t.field_left - panel.margin)},
                     {"y", num(t.field_top - panel.margin)},
                     {"width", num(panel.view_width + 2 * panel.margin)},
                     {"height", num(panel.view_height + 2 * panel.margin)},
                     {"rx", "4"}, {"fill", palette::grass}});
  const int stripes = 12;
  for (int i = 1; i < stripes; i += 2) {
    const Vec2 a = t.to_svg({-half_l + profile.length * i / stripes, -half_w});
    svg.empty("rect", {{"x", num(a.x)}, {"y", num(a.y)},
                       {"width", num(profile.length * s / stripes)},
                       {"height", num(profile.width * s)}, {"fill", palette::grass_stripe}});
  }
  const Attributes stroke{{"fill", "none"}, {"stroke", palette::line}, {"stroke-width", "2"},
                          {"stroke-opacity", "0.9"}};
  auto rect_m = [&](double x0, double y0, double x1, double y1, const Attributes& extra) {
    const Vec2 a = t.to_svg({x0, y0}), b = t.to_svg({x1, y1});
    Attributes attributes{{"x", num(std::min(a.x, b.x))}, {"y", num(std::min(a.y, b.y))},
                          {"width", num(std::abs(b.x - a.x))}, {"height", num(std::abs(b.y - a.y))}};
    attributes.insert(attributes.end(), extra.begin(), extra.end());
    svg.empty("rect", attributes);
  };
  rect_m(-half_l, -half_w, half_l, half_w, stroke);
  const Vec2 top = t.to_svg({0, -half_w}), bottom = t.to_svg({0, half_w});
  Attributes halfway{{"x1", num(top.x)}, {"y1", num(top.y)}, {"x2", num(bottom.x)}, {"y2", num(bottom.y)}};
  halfway.insert(halfway.end(), stroke.begin(), stroke.end());
  svg.empty("line", halfway);
  const Vec2 centre = t.to_svg({0, 0});
  Attributes circle{{"cx", num(centre.x)}, {"cy", num(centre.y)},
                    {"r", num(profile.center_circle_radius * s)}};
  circle.insert(circle.end(), stroke.begin(), stroke.end());
  svg.empty("circle", circle);
  svg.empty("circle", {{"cx", num(centre.x)}, {"cy", num(centre.y)}, {"r", "2.5"},
                       {"fill", palette::line}});
  for (double side : {-1.0, 1.0}) {
    const double line_x = side * half_l;
    rect_m(line_x, -profile.penalty_area_width / 2, line_x - side * profile.penalty_area_length,
           profile.penalty_area_width / 2, stroke);
    rect_m(line_x, -profile.goal_area_width / 2, line_x - side * profile.goal_area_length,
           profile.goal_area_width / 2, stroke);
    Attributes goal{{"fill", "#e9eee7"}, {"fill-opacity", "0.35"}, {"stroke", palette::line},
                    {"stroke-width", "2.5"}};
    rect_m(line_x, -profile.goal_width / 2, line_x + side * goal_depth_m(profile),
           profile.goal_width / 2, goal);
  }
  svg.close();
}

void draw_region(SvgWriter& svg, const FigureRegion& region, const FieldTransform& t) {
  if (region.point) {
    const Vec2 p = t.to_svg(region.polygon.front());
    const std::string d = cmd('M', p.x - 5, p.y - 5) + cmd('L', p.x + 5, p.y + 5) + " " +
                          cmd('M', p.x - 5, p.y + 5) + cmd('L', p.x + 5, p.y - 5);
    svg.empty("path", {{"class", "region point"}, {"d", d}, {"stroke", palette::region_edge},
                       {"stroke-width", "2"}});
    return;
  }
  svg.empty("polygon", {{"class", "region"}, {"points", points_attribute(region.polygon, t)},
                        {"fill", palette::region_fill}, {"fill-opacity", "0.26"},
                        {"stroke", palette::region_edge}, {"stroke-width", "1.6"},
                        {"stroke-dasharray", "5 3"}});
  if (!region.label.empty()) {
    Vec2 lowest = region.polygon.front();
    for (const auto& v : region.polygon) {
      const Vec2 a = t.to_svg(v), b = t.to_svg(lowest);
      if (a.y > b.y || (a.y == b.y && a.x < b.x)) lowest = v;
    }
    Vec2 sum;
    for (const auto& v : region.polygon) sum = {sum.x + v.x, sum.y + v.y};
    const double n = static_cast<double>(region.polygon.size());
    const Vec2 c = t.to_svg({sum.x / n, sum.y / n});
    svg.text("text", {{"class", "region-label"}, {"x", num(c.x)}, {"y", num(c.y)},
                      {"text-anchor", "middle"}, {"font-family", sans}, {"font-size", "11"},
                      {"font-style", "italic"}, {"fill", "#fff8d8"}},
             region.label);
  }
}

// The path of a move, trimmed so that its head stops at the target's circle.
void draw_arrow(SvgWriter& svg, const FigureArrow& arrow, const FieldTransform& t,
                bool tag_transition) {
  Vec2 a = t.to_svg(arrow.from), b = t.to_svg(arrow.to);
  const double length = std::hypot(b.x - a.x, b.y - a.y);
  if (length < 1e-6) return;
  const double ux = (b.x - a.x) / length, uy = (b.y - a.y) / length;
  if (length > 4 * player_radius_px) {
    a = {a.x + ux * player_radius_px, a.y + uy * player_radius_px};
    if (arrow.kind != MoveKind::shot)
      b = {b.x - ux * (player_radius_px + 3), b.y - uy * (player_radius_px + 3)};
  }
  std::string d = cmd('M', a.x, a.y);
  if (arrow.kind == MoveKind::dribble) {
    // A zigzag says "with the ball at the feet".
    const double run = std::hypot(b.x - a.x, b.y - a.y);
    const int teeth = std::max(2, static_cast<int>(run / 9));
    for (int i = 1; i < teeth; ++i) {
      const double f = static_cast<double>(i) / teeth;
      const double side = (i % 2 ? 4.0 : -4.0);
      d += cmd('L', a.x + (b.x - a.x) * f - uy * side, a.y + (b.y - a.y) * f + ux * side);
    }
  }
  d += cmd('L', b.x, b.y);
  const auto style = style_of(arrow.kind);
  const std::string kind(move_kind_name(arrow.kind));
  Attributes attributes{{"class", "arrow " + kind}, {"d", d}, {"fill", "none"},
                        {"stroke", style.colour}, {"stroke-width", num(style.width)},
                        {"stroke-linecap", "round"}, {"stroke-linejoin", "round"},
                        {"marker-end", "url(#head-" + kind + ")"}};
  if (*style.dash) attributes.push_back({"stroke-dasharray", style.dash});
  svg.empty("path", attributes);
  if (tag_transition) {
    const Vec2 mid{(a.x + b.x) / 2 - uy * 10, (a.y + b.y) / 2 + ux * 10 + 4};
    const std::string letter(1, static_cast<char>('A' + std::min<std::size_t>(arrow.transition, 25)));
    svg.text("text", {{"class", "arrow-tag"}, {"x", num(mid.x)}, {"y", num(mid.y)},
                      {"text-anchor", "middle"}, {"font-family", sans}, {"font-size", "11"},
                      {"font-weight", "bold"}, {"fill", style.colour}},
             letter);
  }
}

void draw_player(SvgWriter& svg, const FigurePlayer& player, Vec2 at) {
  const bool ours = player.team == Team::our;
  svg.open("g", {{"class", ours ? "player" : "player opponent"}});
  if (player.lead)
    svg.empty("circle", {{"cx", num(at.x)}, {"cy", num(at.y)}, {"r", num(player_radius_px + 4)},
                         {"fill", "none"}, {"stroke", palette::lead_ring}, {"stroke-width", "3"}});
  Attributes body{{"cx", num(at.x)}, {"cy", num(at.y)}, {"r", num(player_radius_px)},
                  {"fill", ours ? palette::ours : palette::theirs}, {"stroke", "#ffffff"},
                  {"stroke-width", "2"}};
  if (!player.known) body.push_back({"stroke-dasharray", "3 2"});
  svg.empty("circle", body);
  svg.text("text", {{"class", "role"}, {"x", num(at.x)}, {"y", num(at.y + player_radius_px + 13)},
                    {"text-anchor", "middle"}, {"font-family", sans}, {"font-size", "12"},
                    {"font-weight", "600"}, {"fill", "#ffffff"}, {"stroke", palette::label_halo},
                    {"stroke-width", "3"}, {"stroke-opacity", "0.55"}, {"paint-order", "stroke"}},
           player.label);
  svg.close();
}

void draw_panel(SvgWriter& svg, const StepFigure& figure, const FieldProfile& profile,
                const PanelGeometry& panel) {
  const auto& t = panel.transform;
  svg.open("g", {{"class", "step"}, {"id", "step-" + std::to_string(figure.step_id)}});
  svg.empty("rect", {{"x", num(panel.left)}, {"y", num(panel.top)}, {"width", num(panel.width)},
                     {"height", num(panel.height)}, {"rx", "8"}, {"fill", palette::card},
                     {"stroke", palette::card_edge}});
  svg.text("text", {{"class", "step-title"}, {"x", num(panel.left + 14)}, {"y", num(panel.top + 21)},
                    {"font-family", sans}, {"font-size", "15"}, {"font-weight", "bold"},
                    {"fill", palette::text}},
           figure.title);
  // Everything on the pitch stays inside the grass (a zoomed view cuts the field).
  const std::string clip = "clip-step-" + std::to_string(figure.step_id);
  svg.open("clipPath", {{"id", clip}});
  svg.empty("rect", {{"x", num(t.field_left - panel.margin)}, {"y", num(t.field_top - panel.margin)},
                     {"width", num(panel.view_width + 2 * panel.margin)},
                     {"height", num(panel.view_height + 2 * panel.margin)}});
  svg.close();
  svg.open("g", {{"clip-path", "url(#" + clip + ")"}});
  draw_field(svg, profile, panel);

  svg.open("g", {{"class", "regions"}});
  for (const auto& region : figure.regions) draw_region(svg, region, t);
  svg.close();

  if (!figure.trace_paths.empty() || !figure.trace_ball_path.empty()) {
    svg.open("g", {{"class", "trace"}});
    for (const auto& path : figure.trace_paths)
      svg.empty("polyline", {{"class", "trace-path"}, {"points", points_attribute(path, t)},
                             {"fill", "none"}, {"stroke", palette::trace_ours},
                             {"stroke-width", "1.6"}, {"stroke-opacity", "0.9"}});
    if (figure.trace_ball_path.size() > 1)
      svg.empty("polyline", {{"class", "trace-ball"}, {"points", points_attribute(figure.trace_ball_path, t)},
                             {"fill", "none"}, {"stroke", palette::trace_ball},
                             {"stroke-width", "1.6"}, {"stroke-dasharray", "2 3"}});
    svg.close();
  }

  std::size_t transitions_with_arrows = 0;
  {
    std::vector<bool> seen(figure.transitions.size() + 1, false);
    for (const auto& arrow : figure.arrows)
      if (arrow.transition < seen.size() && !seen[arrow.transition]) {
        seen[arrow.transition] = true;
        ++transitions_with_arrows;
      }
  }
  svg.open("g", {{"class", "arrows"}});
  for (const auto& arrow : figure.arrows) draw_arrow(svg, arrow, t, transitions_with_arrows > 1);
  svg.close();

  svg.open("g", {{"class", "players"}});
  double bench_x = panel.left + 24;
  const double bench_y = t.field_top + panel.view_height + panel.margin + 14;
  for (const auto& player : figure.players) {
    Vec2 at;
    if (player.known) {
      at = t.to_svg(player.position);
    } else {
      at = {bench_x, bench_y};
      bench_x += std::max(70.0, 8.0 * static_cast<double>(player.label.size()) + 24);
    }
    draw_player(svg, player, at);
  }
  svg.close();
  // The ball on top: it usually sits at the lead player's feet.
  if (figure.ball) {
    const Vec2 ball = t.to_svg(*figure.ball);
    svg.empty("circle", {{"class", "ball"}, {"cx", num(ball.x)}, {"cy", num(ball.y)}, {"r", "5"},
                         {"fill", "#ffffff"}, {"stroke", "#111111"}, {"stroke-width", "1.5"}});
  }
  svg.close();  // the clipped pitch
  if (panel.has_bench)
    svg.text("text", {{"class", "bench-note"}, {"x", num(panel.left + panel.width - 14)},
                      {"y", num(bench_y + 4)}, {"text-anchor", "end"}, {"font-family", sans},
                      {"font-size", "11"}, {"fill", palette::muted}},
             "no position stated");

  double caption_y = t.field_top + panel.view_height + panel.margin +
                     (panel.has_bench ? bench_px : 0) + caption_line_px;
  const double caption_width = panel.width - 28;
  if (!figure.condition.empty()) {
    svg.text("text", {{"class", "condition"}, {"x", num(panel.left + 14)}, {"y", num(caption_y)},
                      {"font-family", mono}, {"font-size", "12"}, {"fill", palette::muted}},
             truncate("when " + figure.condition, caption_width, 7.3));
    caption_y += caption_line_px;
  }
  for (const auto& line : figure.transitions) {
    svg.text("text", {{"class", "transition"}, {"x", num(panel.left + 14)}, {"y", num(caption_y)},
                      {"font-family", mono}, {"font-size", "12"}, {"fill", palette::text}},
             truncate(line, caption_width, 7.3));
    caption_y += caption_line_px;
  }
  svg.close();
}

void draw_legend(SvgWriter& svg, double left, double top, bool with_trace) {
  struct Entry {
    std::string label;
    std::optional<MoveKind> kind;
    const char* extra;  // "region", "trace", "ball", "lead"
  };
  std::vector<Entry> entries{{"pass", MoveKind::pass, ""}, {"run", MoveKind::run, ""},
                             {"dribble", MoveKind::dribble, ""}, {"shot", MoveKind::shot, ""},
                             {"region", std::nullopt, "region"}, {"lead player", std::nullopt, "lead"}};
  if (with_trace) {
    entries.push_back({"path taken", std::nullopt, "trace"});
    entries.push_back({"ball path", std::nullopt, "ball"});
  }
  // Each entry: a 36 px sample, a gap, its label (about 7 px a character at 12 px), a gap.
  auto entry_px = [](const Entry& entry) { return 36 + 6 + 7.0 * static_cast<double>(entry.label.size()) + 22; };
  double total = 20;
  for (const auto& entry : entries) total += entry_px(entry);
  svg.open("g", {{"class", "legend"}});
  svg.empty("rect", {{"x", num(left)}, {"y", num(top)}, {"width", num(total)},
                     {"height", "26"}, {"rx", "5"}, {"fill", palette::grass}});
  double x = left + 10;
  const double y = top + 13;
  for (const auto& entry : entries) {
    if (entry.kind) {
      const auto style = style_of(*entry.kind);
      const std::string kind(move_kind_name(*entry.kind));
      std::string d = cmd('M', x, y);
      if (*entry.kind == MoveKind::dribble)
        d += cmd('L', x + 9, y - 4) + cmd('L', x + 18, y + 4) + cmd('L', x + 27, y - 4);
      d += cmd('L', x + 36, y);
      Attributes attributes{{"class", "legend-" + kind}, {"d", d}, {"fill", "none"},
                            {"stroke", style.colour}, {"stroke-width", num(style.width)},
                            {"marker-end", "url(#head-" + kind + ")"}};
      if (*style.dash) attributes.push_back({"stroke-dasharray", style.dash});
      svg.empty("path", attributes);
    } else if (std::string_view(entry.extra) == "region") {
      svg.empty("rect", {{"x", num(x + 4)}, {"y", num(y - 7)}, {"width", "28"}, {"height", "14"},
                         {"fill", palette::region_fill}, {"fill-opacity", "0.3"},
                         {"stroke", palette::region_edge}, {"stroke-dasharray", "5 3"}});
    } else if (std::string_view(entry.extra) == "lead") {
      svg.empty("circle", {{"cx", num(x + 18)}, {"cy", num(y)}, {"r", "9"}, {"fill", "none"},
                           {"stroke", palette::lead_ring}, {"stroke-width", "3"}});
      svg.empty("circle", {{"cx", num(x + 18)}, {"cy", num(y)}, {"r", "6"}, {"fill", palette::ours},
                           {"stroke", "#ffffff"}, {"stroke-width", "1.5"}});
    } else if (std::string_view(entry.extra) == "trace") {
      svg.empty("path", {{"d", cmd('M', x, y + 4) + cmd('Q', x + 18, y - 10) + " " + num(x + 36) + "," + num(y + 2)},
                         {"fill", "none"}, {"stroke", palette::trace_ours}, {"stroke-width", "1.6"}});
    } else {
      svg.empty("path", {{"d", cmd('M', x, y) + cmd('L', x + 36, y)},
                         {"stroke", "#ffffff"}, {"stroke-width", "1.6"}, {"stroke-dasharray", "2 3"}});
    }
    svg.text("text", {{"x", num(x + 42)}, {"y", num(y + 4)}, {"font-family", sans},
                      {"font-size", "12"}, {"fill", "#ffffff"}},
             entry.label);
    x += entry_px(entry);
  }
  svg.close();
}

// The part of the field a figure shows, in field metres (top-left corner and size).
struct View {
  double x = 0, y = 0, width = 0, height = 0;
};

// Fits everything the figures draw, with room around it, in the field's proportions.
View zoomed_view(const std::vector<StepFigure>& figures, const FieldProfile& profile) {
  double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;
  auto add = [&](Vec2 v) {
    x0 = std::min(x0, v.x), y0 = std::min(y0, v.y), x1 = std::max(x1, v.x), y1 = std::max(y1, v.y);
  };
  for (const auto& figure : figures) {
    for (const auto& player : figure.players)
      if (player.known) add(player.position);
    for (const auto& arrow : figure.arrows) add(arrow.from), add(arrow.to);
    for (const auto& region : figure.regions)
      for (const auto& v : region.polygon) add(v);
    for (const auto& path : figure.trace_paths)
      for (const auto& v : path) add(v);
    for (const auto& v : figure.trace_ball_path) add(v);
    if (figure.ball) add(*figure.ball);
  }
  const double aspect = profile.width / profile.length;
  const double outer_x = profile.length / 2 + goal_depth_m(profile) + 1;
  const double outer_y = profile.width / 2 + 1;
  if (x0 > x1) return {-outer_x, -outer_y, 2 * outer_x, 2 * outer_x * aspect};
  const double pad = profile.length * 0.06;
  View view;
  view.width = std::max({x1 - x0 + 2 * pad, (y1 - y0 + 2 * pad) / aspect, profile.length * 0.3});
  view.width = std::min(view.width, 2 * outer_x);
  view.height = view.width * aspect;
  // Centred on the content, slid back inside the pitch (and its surrounds) where it can be.
  auto place = [](double centre, double size, double outer) {
    if (size >= 2 * outer) return -size / 2;
    return std::clamp(centre - size / 2, -outer, outer - size);
  };
  view.x = place((x0 + x1) / 2, view.width, outer_x);
  view.y = place((y0 + y1) / 2, view.height, std::max(outer_y, view.height / 2));
  return view;
}

}  // namespace

// Every profile shares the rcss convention (docs/profiles.md): y grows to the right of a
// player attacking +x, so with +x drawn rightwards y must grow downwards for `left`
// (y < 0) to appear on the attacker's left.
bool draws_y_down(const FieldProfile&) { return true; }

FieldTransform make_field_transform(const FieldProfile& profile, double pixels_per_metre,
                                    double left, double top) {
  FieldTransform transform;
  transform.pixels_per_metre = pixels_per_metre;
  transform.field_left = left;
  transform.field_top = top;
  transform.length = profile.length;
  transform.width = profile.width;
  transform.y_down = draws_y_down(profile);
  transform.view_x = -profile.length / 2;
  transform.view_y = -profile.width / 2;
  return transform;
}

Vec2 FieldTransform::to_svg(Vec2 field) const {
  const double x = field_left + (field.x - view_x) * pixels_per_metre;
  const double down = (y_down ? field.y : -field.y) - view_y;
  return {x, field_top + down * pixels_per_metre};
}

Vec2 FieldTransform::to_field(Vec2 svg) const {
  const double x = (svg.x - field_left) / pixels_per_metre + view_x;
  const double down = (svg.y - field_top) / pixels_per_metre + view_y;
  return {x, y_down ? down : -down};
}

Result<Rendered> render_svg(const Setplay& setplay, const FieldProfile& profile,
                            const RenderOptions& options) {
  if (profile.length <= 0 || profile.width <= 0)
    return Failure{"profile `" + std::string(profile.name) + "` has no field size", {}};
  const auto figures = layout_setplay(setplay, profile, options);
  if (figures.empty())
    return Failure{options.step ? "setplay `" + setplay.name + "` has no step " + std::to_string(*options.step)
                                : "setplay `" + setplay.name + "` has no steps",
                   {}};
  Rendered result;

  const double field_px = std::clamp(options.field_pixels, 200.0, 4000.0);
  const View view = options.zoom ? zoomed_view(figures, profile) : View{-profile.length / 2, -profile.width / 2,
                                                                       profile.length, profile.width};
  const double scale = field_px / view.width;
  const double margin = options.zoom ? 14.0 : std::max(34.0, goal_depth_m(profile) * scale + 12);  // room for labels
  const double panel_width = field_px + 2 * margin;
  const double view_height_px = view.height * scale;
  const int columns = options.columns > 0 ? options.columns
                                          : (figures.size() == 1 ? 1 : (figures.size() >= 5 && field_px <= 520 ? 3 : 2));
  const auto rows = (figures.size() + columns - 1) / columns;

  std::vector<double> row_height(rows, 0);
  for (std::size_t i = 0; i < figures.size(); ++i)
    row_height[i / columns] = std::max(row_height[i / columns], panel_height(figures[i], view_height_px, margin));
  const double used_columns = static_cast<double>(std::min<std::size_t>(columns, figures.size()));
  const double page_width = std::max(gap_px * 2 + used_columns * panel_width + (used_columns - 1) * gap_px, 920.0);
  double page_height = header_px + gap_px;
  for (double h : row_height) page_height += h + gap_px;

  SvgWriter svg(page_width, page_height);
  svg.text("title", {}, "Setplay " + setplay.name);
  draw_markers(svg);
  svg.empty("rect", {{"width", "100%"}, {"height", "100%"}, {"fill", palette::page}});

  std::string heading = setplay.name;
  if (setplay.id) heading += "  (id " + std::to_string(*setplay.id) + ")";
  svg.text("text", {{"class", "setplay-title"}, {"x", num(gap_px)}, {"y", "30"}, {"font-family", sans},
                    {"font-size", "20"}, {"font-weight", "bold"}, {"fill", palette::text}},
           heading);
  std::string subtitle = std::string(profile.name) + " \u00b7 " + format_coordinate(profile.length) +
                         " \u00d7 " + format_coordinate(profile.width) + " m \u00b7 x \u2192 opponent goal, y " +
                         (draws_y_down(profile) ? "\u2193" : "\u2191");
  if (setplay.invertible) subtitle += " \u00b7 invertible";
  if (options.trace != nullptr && !options.trace->outcome.empty())
    subtitle += " \u00b7 preview: " + options.trace->outcome;
  if (setplay.comment) subtitle += " \u00b7 " + *setplay.comment;
  svg.text("text", {{"class", "setplay-subtitle"}, {"x", num(page_width - gap_px)}, {"y", "30"},
                    {"text-anchor", "end"}, {"font-family", sans}, {"font-size", "12"},
                    {"fill", palette::muted}},
           truncate(subtitle, page_width / 2, 6.6));
  draw_legend(svg, gap_px, 42, options.trace != nullptr);

  double top = header_px + gap_px;
  for (std::size_t i = 0; i < figures.size(); ++i) {
    const auto row = i / columns, column = i % columns;
    if (column == 0 && row > 0) top += row_height[row - 1] + gap_px;
    PanelGeometry panel;
    panel.left = gap_px + static_cast<double>(column) * (panel_width + gap_px);
    panel.top = top;
    panel.width = panel_width;
    panel.height = row_height[row];
    panel.margin = margin;
    panel.view_width = field_px;
    panel.view_height = view_height_px;
    panel.transform = make_field_transform(profile, scale, panel.left + margin, panel.top + title_px + margin);
    panel.transform.view_x = view.x;
    panel.transform.view_y = view.y;
    panel.has_bench = std::any_of(figures[i].players.begin(), figures[i].players.end(),
                                  [](const FigurePlayer& p) { return !p.known; });
    draw_panel(svg, figures[i], profile, panel);
    result.panels.push_back(panel.transform);
  }
  result.svg = svg.finish();
  return result;
}

}  // namespace setplay::render
