// The field pane: a profile's field to scale in braille dots (2 x 4 per cell) or, in
// ASCII, in 1 x 2 dots per cell, with the step's regions, arrows, players and ball.
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "setplay/render/svg.hpp"
#include "setplay/core/vocabulary.hpp"
#include "setplay/tui/grid.hpp"

namespace setplay::tui {

// Where the field sits in a pane: cell <-> metres.
struct FieldPlacement {
  Rect area;                 // the cells the field drawing may use
  int dots_per_cell_x = 2, dots_per_cell_y = 4;
  double metres_per_dot = 1;
  double left = 0, top = 0;  // field metres at the area's top-left dot
  Vec2 to_field(int cell_x, int cell_y) const;  // the centre of the cell
  std::optional<std::pair<int, int>> to_cell(Vec2 field) const;  // nullopt: outside the area
};

FieldPlacement place_field(const FieldProfile& profile, const Rect& area, bool ascii);

struct FieldMarker {
  std::string label;  // one or two cells
  Vec2 position;
  Style style = Style::our;
};

// What the pane shows besides the field lines.
struct FieldScene {
  std::vector<FieldMarker> players;  // ours and theirs, drawn over everything
  std::optional<Vec2> ball;
  std::vector<render::FigureRegion> regions;
  std::vector<render::FigureArrow> arrows;
};

void draw_field(Grid& grid, const FieldPlacement& placement, const FieldProfile& profile,
                const FieldScene& scene, bool ascii);

// Two cells naming a role: "cornerP" -> "CP", "receiver" -> "Re", "#7" -> "7".
std::string role_initials(const std::string& label);

}  // namespace setplay::tui
