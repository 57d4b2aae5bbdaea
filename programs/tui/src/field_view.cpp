#include "setplay/tui/field_view.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>

namespace setplay::tui {
namespace {

// Dots per cell, each cell keeping a bit mask and the style of its latest dot.
class DotCanvas {
 public:
  DotCanvas(const FieldPlacement& placement, bool ascii)
      : placement_(placement), ascii_(ascii),
        masks_(static_cast<std::size_t>(placement.area.width * placement.area.height), 0),
        styles_(masks_.size(), Style::field_line) {}

  void dot(Vec2 field, Style style) {
    const double dx = (field.x - placement_.left) / placement_.metres_per_dot;
    const double dy = (field.y - placement_.top) / placement_.metres_per_dot;
    if (dx < 0 || dy < 0) return;
    const int px = static_cast<int>(dx), py = static_cast<int>(dy);
    const int cx = px / placement_.dots_per_cell_x, cy = py / placement_.dots_per_cell_y;
    if (cx >= placement_.area.width || cy >= placement_.area.height) return;
    const std::size_t cell = static_cast<std::size_t>(cy * placement_.area.width + cx);
    masks_[cell] |= bit(px % placement_.dots_per_cell_x, py % placement_.dots_per_cell_y);
    styles_[cell] = style;
  }

  void line(Vec2 a, Vec2 b, Style style) {
    const double length = std::hypot(b.x - a.x, b.y - a.y);
    const int steps = std::max(1, static_cast<int>(std::ceil(length / (placement_.metres_per_dot * 0.5))));
    for (int i = 0; i <= steps; ++i) {
      const double t = static_cast<double>(i) / steps;
      dot({a.x + (b.x - a.x) * t, a.y + (b.y - a.y) * t}, style);
    }
  }

  void polygon(const std::vector<Vec2>& points, Style style) {
    for (std::size_t i = 0; i < points.size(); ++i) line(points[i], points[(i + 1) % points.size()], style);
  }

  void circle(Vec2 centre, double radius, Style style) {
    const int steps = std::max(16, static_cast<int>(radius * 2 * std::numbers::pi / (placement_.metres_per_dot * 0.5)));
    for (int i = 0; i < steps; ++i) {
      const double angle = 2 * std::numbers::pi * i / steps;
      dot({centre.x + radius * std::cos(angle), centre.y + radius * std::sin(angle)}, style);
    }
  }

  void blit(Grid& grid) const {
    for (int y = 0; y < placement_.area.height; ++y)
      for (int x = 0; x < placement_.area.width; ++x) {
        const std::size_t cell = static_cast<std::size_t>(y * placement_.area.width + x);
        if (masks_[cell] == 0) continue;
        grid.put(placement_.area.x + x, placement_.area.y + y, glyph(masks_[cell]), styles_[cell]);
      }
  }

 private:
  // Braille: dots 1-3 and 7 down the left column, 4-6 and 8 down the right (U+2800 + bits).
  unsigned bit(int column, int row) const {
    if (ascii_) return row == 0 ? 1u : 2u;
    static constexpr unsigned left[4] = {0x01, 0x02, 0x04, 0x40};
    static constexpr unsigned right[4] = {0x08, 0x10, 0x20, 0x80};
    return column == 0 ? left[row] : right[row];
  }
  char32_t glyph(unsigned mask) const {
    if (ascii_) return mask == 1 ? U'\'' : mask == 2 ? U'.' : U':';
    return static_cast<char32_t>(0x2800 + mask);
  }

  const FieldPlacement& placement_;
  bool ascii_;
  std::vector<unsigned> masks_;
  std::vector<Style> styles_;
};

char32_t arrow_head(Vec2 from, Vec2 to, bool ascii) {
  const double dx = to.x - from.x, dy = to.y - from.y;
  if (std::abs(dx) >= std::abs(dy)) return dx >= 0 ? (ascii ? U'>' : U'▶') : (ascii ? U'<' : U'◀');
  return dy >= 0 ? (ascii ? U'v' : U'▼') : (ascii ? U'^' : U'▲');
}

}  // namespace

Vec2 FieldPlacement::to_field(int cell_x, int cell_y) const {
  return {left + (cell_x - area.x + 0.5) * dots_per_cell_x * metres_per_dot,
          top + (cell_y - area.y + 0.5) * dots_per_cell_y * metres_per_dot};
}

std::optional<std::pair<int, int>> FieldPlacement::to_cell(Vec2 field) const {
  const double cx = (field.x - left) / (metres_per_dot * dots_per_cell_x);
  const double cy = (field.y - top) / (metres_per_dot * dots_per_cell_y);
  if (cx < 0 || cy < 0 || cx >= area.width || cy >= area.height) return std::nullopt;
  return std::pair{area.x + static_cast<int>(cx), area.y + static_cast<int>(cy)};
}

FieldPlacement place_field(const FieldProfile& profile, const Rect& area, bool ascii) {
  FieldPlacement placement;
  placement.area = area;
  placement.dots_per_cell_x = ascii ? 1 : 2;
  placement.dots_per_cell_y = ascii ? 2 : 4;
  // A margin for the goals and the players standing on the lines.
  const double margin = std::max(1.0, profile.length / 50);
  const double length = profile.length + 2 * margin, width = profile.width + 2 * margin;
  const double dots_x = std::max(1, area.width * placement.dots_per_cell_x);
  const double dots_y = std::max(1, area.height * placement.dots_per_cell_y);
  placement.metres_per_dot = std::max(length / dots_x, width / dots_y);
  // Centre the field in the area.
  placement.left = -length / 2 - (dots_x * placement.metres_per_dot - length) / 2 - 0.0;
  placement.top = -width / 2 - (dots_y * placement.metres_per_dot - width) / 2;
  return placement;
}

std::string role_initials(const std::string& label) {
  if (label.empty()) return "?";
  if (label[0] == '#') return label.substr(1, 2);
  std::string out(1, static_cast<char>(std::toupper(static_cast<unsigned char>(label[0]))));
  for (std::size_t i = 1; i < label.size(); ++i)
    if (std::isupper(static_cast<unsigned char>(label[i])) || std::isdigit(static_cast<unsigned char>(label[i]))) {
      out += label[i];
      return out;
    }
  if (label.size() > 1) out += label[1];
  return out;
}

void draw_field(Grid& grid, const FieldPlacement& placement, const FieldProfile& profile,
                const FieldScene& scene, bool ascii) {
  DotCanvas canvas(placement, ascii);
  const double hl = profile.length / 2, hw = profile.width / 2;
  const Style line = Style::field_line;
  canvas.polygon({{-hl, -hw}, {hl, -hw}, {hl, hw}, {-hl, hw}}, line);
  canvas.line({0, -hw}, {0, hw}, line);
  canvas.circle({0, 0}, profile.center_circle_radius, line);
  for (const double side : {-1.0, 1.0}) {
    const double goal_line = side * hl;
    const double pa = goal_line - side * profile.penalty_area_length;
    const double ga = goal_line - side * profile.goal_area_length;
    canvas.polygon({{goal_line, -profile.penalty_area_width / 2}, {pa, -profile.penalty_area_width / 2},
                    {pa, profile.penalty_area_width / 2}, {goal_line, profile.penalty_area_width / 2}},
                   line);
    canvas.polygon({{goal_line, -profile.goal_area_width / 2}, {ga, -profile.goal_area_width / 2},
                    {ga, profile.goal_area_width / 2}, {goal_line, profile.goal_area_width / 2}},
                   line);
    const double depth = goal_line + side * std::max(0.5, profile.length / 70);
    canvas.polygon({{goal_line, -profile.goal_width / 2}, {depth, -profile.goal_width / 2},
                    {depth, profile.goal_width / 2}, {goal_line, profile.goal_width / 2}},
                   Style::frame);
  }
  for (const auto& region : scene.regions) {
    if (region.point || region.polygon.size() == 1) continue;  // a position: the player shows it
    canvas.polygon(region.polygon, Style::region);
  }
  for (const auto& arrow : scene.arrows) canvas.line(arrow.from, arrow.to, Style::arrow);
  canvas.blit(grid);

  for (const auto& arrow : scene.arrows)
    if (auto cell = placement.to_cell(arrow.to)) grid.put(cell->first, cell->second, arrow_head(arrow.from, arrow.to, ascii), Style::arrow);
  if (scene.ball)
    if (auto cell = placement.to_cell(*scene.ball)) grid.put(cell->first, cell->second, ascii ? U'o' : U'●', Style::ball);
  for (const auto& player : scene.players) {
    auto cell = placement.to_cell(player.position);
    if (!cell) continue;
    // The label starts at the player's cell, or ends there when it would leave the area.
    const int length = static_cast<int>(player.label.size());
    int x = cell->first;
    if (x + length > placement.area.x + placement.area.width) x = placement.area.x + placement.area.width - length;
    grid.text(x, cell->second, player.label, player.style, length);
  }
}

}  // namespace setplay::tui
