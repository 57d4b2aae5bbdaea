#include "setplay/tui/grid.hpp"

#include <algorithm>

namespace setplay::tui {

void Grid::resize(int width, int height) {
  width_ = std::max(0, width);
  height_ = std::max(0, height);
  cells_.assign(static_cast<std::size_t>(width_ * height_), Cell{});
}

void Grid::clear() { std::fill(cells_.begin(), cells_.end(), Cell{}); }

void Grid::put(int x, int y, char32_t glyph, Style style) {
  if (x < 0 || y < 0 || x >= width_ || y >= height_) return;
  cells_[static_cast<std::size_t>(y * width_ + x)] = Cell{glyph, style};
}

int Grid::text(int x, int y, std::string_view text, Style style, int max_width) {
  int written = 0;
  std::size_t pos = 0;
  while (pos < text.size() && written < max_width && x + written < width_) {
    char32_t glyph = decode_utf8(text, pos);
    if (glyph == U'\t') glyph = U' ';
    if (glyph < 0x20 || glyph == 0x7f) glyph = U'?';  // control bytes never reach the terminal
    const int columns = glyph_width(glyph);
    if (columns == 0) continue;
    if (columns == 2) glyph = U'?';  // one cell per glyph keeps the grid's columns true
    put(x + written, y, glyph, style);
    ++written;
  }
  return written;
}

void Grid::fill(const Rect& rect, char32_t glyph, Style style) {
  for (int y = rect.y; y < rect.y + rect.height; ++y)
    for (int x = rect.x; x < rect.x + rect.width; ++x) put(x, y, glyph, style);
}

void Grid::restyle(const Rect& rect, Style style) {
  for (int y = std::max(0, rect.y); y < std::min(height_, rect.y + rect.height); ++y)
    for (int x = std::max(0, rect.x); x < std::min(width_, rect.x + rect.width); ++x)
      cells_[static_cast<std::size_t>(y * width_ + x)].style = style;
}

void Grid::frame(const Rect& rect, std::string_view title, Style style, bool ascii) {
  if (rect.width < 2 || rect.height < 2) return;
  const int right = rect.x + rect.width - 1, bottom = rect.y + rect.height - 1;
  const char32_t horizontal = ascii ? U'-' : U'─', vertical = ascii ? U'|' : U'│';
  for (int x = rect.x + 1; x < right; ++x) {
    put(x, rect.y, horizontal, style);
    put(x, bottom, horizontal, style);
  }
  for (int y = rect.y + 1; y < bottom; ++y) {
    put(rect.x, y, vertical, style);
    put(right, y, vertical, style);
  }
  put(rect.x, rect.y, ascii ? U'+' : U'┌', style);
  put(right, rect.y, ascii ? U'+' : U'┐', style);
  put(rect.x, bottom, ascii ? U'+' : U'└', style);
  put(right, bottom, ascii ? U'+' : U'┘', style);
  if (!title.empty() && rect.width > 4) {
    put(rect.x + 1, rect.y, U' ', style);
    const int written = text(rect.x + 2, rect.y, title, style, rect.width - 4);
    put(rect.x + 2 + written, rect.y, U' ', style);
  }
}

std::string Grid::row(int y) const {
  std::string out;
  for (int x = 0; x < width_; ++x) append_utf8(out, at(x, y).glyph);
  while (!out.empty() && out.back() == ' ') out.pop_back();
  return out;
}

std::string Grid::dump() const {
  std::string out;
  for (int y = 0; y < height_; ++y) {
    out += row(y);
    out += '\n';
  }
  return out;
}

std::vector<GridChange> diff(const Grid& previous, const Grid& next) {
  std::vector<GridChange> changes;
  const bool same_size = previous.width() == next.width() && previous.height() == next.height();
  for (int y = 0; y < next.height(); ++y) {
    int x = 0;
    while (x < next.width()) {
      if (same_size && previous.at(x, y) == next.at(x, y)) {
        ++x;
        continue;
      }
      const int start = x;
      while (x < next.width() && !(same_size && previous.at(x, y) == next.at(x, y))) ++x;
      changes.push_back({start, y, x - start});
    }
  }
  return changes;
}

char32_t decode_utf8(std::string_view text, std::size_t& pos) {
  const auto byte = [&](std::size_t i) { return static_cast<unsigned char>(text[i]); };
  const unsigned char lead = byte(pos);
  if (lead < 0x80) {
    ++pos;
    return lead;
  }
  int length = 0;
  char32_t value = 0;
  if ((lead & 0xE0) == 0xC0) length = 2, value = lead & 0x1F;
  else if ((lead & 0xF0) == 0xE0) length = 3, value = lead & 0x0F;
  else if ((lead & 0xF8) == 0xF0) length = 4, value = lead & 0x07;
  else {
    ++pos;
    return U'\uFFFD';
  }
  if (pos + static_cast<std::size_t>(length) > text.size()) {
    ++pos;
    return U'\uFFFD';
  }
  for (int i = 1; i < length; ++i) {
    const unsigned char next = byte(pos + static_cast<std::size_t>(i));
    if ((next & 0xC0) != 0x80) {
      ++pos;
      return U'\uFFFD';
    }
    value = (value << 6) | (next & 0x3F);
  }
  pos += static_cast<std::size_t>(length);
  return value;
}

void append_utf8(std::string& out, char32_t glyph) {
  if (glyph < 0x80) {
    out += static_cast<char>(glyph);
  } else if (glyph < 0x800) {
    out += static_cast<char>(0xC0 | (glyph >> 6));
    out += static_cast<char>(0x80 | (glyph & 0x3F));
  } else if (glyph < 0x10000) {
    out += static_cast<char>(0xE0 | (glyph >> 12));
    out += static_cast<char>(0x80 | ((glyph >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (glyph & 0x3F));
  } else {
    out += static_cast<char>(0xF0 | (glyph >> 18));
    out += static_cast<char>(0x80 | ((glyph >> 12) & 0x3F));
    out += static_cast<char>(0x80 | ((glyph >> 6) & 0x3F));
    out += static_cast<char>(0x80 | (glyph & 0x3F));
  }
}

int glyph_width(char32_t glyph) {
  if ((glyph >= 0x0300 && glyph <= 0x036F) || (glyph >= 0x200B && glyph <= 0x200F)) return 0;
  if ((glyph >= 0x1100 && glyph <= 0x115F) || (glyph >= 0x2E80 && glyph <= 0xA4CF) ||
      (glyph >= 0xAC00 && glyph <= 0xD7A3) || (glyph >= 0xF900 && glyph <= 0xFAFF) ||
      (glyph >= 0xFF00 && glyph <= 0xFF60) || (glyph >= 0x1F300 && glyph <= 0x1FAFF))
    return 2;
  return 1;
}

}  // namespace setplay::tui
