// The screen as a value: a grid of cells (a glyph and a style), filled by pure functions
// and compared cell by cell, so that tests read it without a terminal and the curses
// backend redraws only what changed.
#pragma once

#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

namespace setplay::tui {

// What a cell means, not how it looks: the backend maps styles to colours/attributes,
// and drops the colours under NO_COLOR.
enum class Style : std::uint8_t {
  normal, dim, title, frame, focus_frame, field_line, our, our_lead, our_selected, opponent,
  ball, region, arrow, error, warning, selected, status, flash, key, count
};

struct Cell {
  char32_t glyph = U' ';
  Style style = Style::normal;
  bool operator==(const Cell&) const = default;
};

struct Rect {
  int x = 0, y = 0, width = 0, height = 0;
  bool contains(int px, int py) const { return px >= x && py >= y && px < x + width && py < y + height; }
};

class Grid {
 public:
  Grid() = default;
  Grid(int width, int height) { resize(width, height); }
  void resize(int width, int height);
  int width() const { return width_; }
  int height() const { return height_; }

  void clear();
  void put(int x, int y, char32_t glyph, Style style);
  const Cell& at(int x, int y) const { return cells_[static_cast<std::size_t>(y * width_ + x)]; }
  // Writes UTF-8 `text` from (x, y), clipped at `max_width` cells (and at the grid's
  // edge); returns the number of cells written.
  int text(int x, int y, std::string_view text, Style style, int max_width = 1 << 20);
  void fill(const Rect& rect, char32_t glyph, Style style);
  void restyle(const Rect& rect, Style style);
  // A frame around `rect` with `title` in its top edge; `ascii` draws + - |.
  void frame(const Rect& rect, std::string_view title, Style style, bool ascii);

  // Row `y` as UTF-8, trailing blanks removed (for tests and documentation).
  std::string row(int y) const;
  std::string dump() const;  // every row, one per line

 private:
  int width_ = 0, height_ = 0;
  std::vector<Cell> cells_;
};

// One stretch of changed cells on one row: what the backend rewrites.
struct GridChange {
  int x = 0, y = 0, length = 0;
};
// The runs of cells in which `next` differs from `previous` (everything when the sizes differ).
std::vector<GridChange> diff(const Grid& previous, const Grid& next);

// Decodes one UTF-8 code point at `pos`, advancing it; invalid bytes give U+FFFD.
char32_t decode_utf8(std::string_view text, std::size_t& pos);
void append_utf8(std::string& out, char32_t glyph);
// Columns a code point takes: 0 for combining marks, 2 for wide East Asian forms, else 1.
int glyph_width(char32_t glyph);

}  // namespace setplay::tui
