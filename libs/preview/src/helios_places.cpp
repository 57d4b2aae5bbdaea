#include "helios_places.hpp"

#include <algorithm>
#include <array>
#include <vector>

#include <nlohmann/json.hpp>

#include "setplay/core/geometry.hpp"

namespace setplay::preview {

std::string_view helios_places_text();  // helios_places_data.cpp (generated)

namespace {

using Places = std::array<std::optional<Vec2>, 11>;

struct Table {
  std::vector<double> x, y;
  std::vector<Places> set_piece, play_on;  // [i * y.size() + j]
};

std::vector<Places> read_places(const nlohmann::json& rows, std::size_t nx, std::size_t ny) {
  std::vector<Places> out(nx * ny);
  for (std::size_t i = 0; i < nx && i < rows.size(); ++i)
    for (std::size_t j = 0; j < ny && j < rows[i].size(); ++j)
      for (std::size_t n = 0; n < 11 && n < rows[i][j].size(); ++n)
        if (const auto& p = rows[i][j][n]; p.is_array() && p.size() == 2)
          out[i * ny + j][n] = Vec2{p[0].get<double>(), p[1].get<double>()};
  return out;
}

// Read once; the text is compiled in and checked by the tests (helios_places_test.cpp).
const Table& table() {
  static const Table measured = [] {
    Table t;
    const auto j = nlohmann::json::parse(helios_places_text(), nullptr, false);
    if (!j.is_object() || !j.contains("grid")) return t;
    t.x = j["grid"].value("x", std::vector<double>{});
    t.y = j["grid"].value("y", std::vector<double>{});
    t.set_piece = read_places(j.value("setPiece", nlohmann::json::array()), t.x.size(), t.y.size());
    t.play_on = read_places(j.value("playOn", nlohmann::json::array()), t.x.size(), t.y.size());
    return t;
  }();
  return measured;
}

// The cell of `v` in `axis` and how far along it (0..1), clamped to the grid.
std::pair<std::size_t, double> cell(const std::vector<double>& axis, double v) {
  if (v <= axis.front()) return {0, 0.0};
  if (v >= axis.back()) return {axis.size() - 2, 1.0};
  const auto k = static_cast<std::size_t>(std::upper_bound(axis.begin(), axis.end(), v) - axis.begin()) - 1;
  return {k, (v - axis[k]) / (axis[k + 1] - axis[k])};
}

}  // namespace

std::optional<Vec2> helios_place(HeliosSituation situation, std::uint32_t number, Vec2 ball) {
  const Table& t = table();
  if (number < 1 || number > 11 || t.x.size() < 2 || t.y.size() < 2) return std::nullopt;
  const auto& places = situation == HeliosSituation::set_piece ? t.set_piece : t.play_on;
  const auto [i, fx] = cell(t.x, ball.x);
  const auto [j, fy] = cell(t.y, ball.y);
  // Bilinear between the cell's four corners; a corner where it stood at the ball is left
  // out and the others weigh the more.
  Vec2 sum{0, 0};
  double weight = 0;
  for (int di = 0; di < 2; ++di)
    for (int dj = 0; dj < 2; ++dj) {
      const auto& p = places[(i + di) * t.y.size() + j + dj][number - 1];
      const double w = (di ? fx : 1 - fx) * (dj ? fy : 1 - fy);
      if (!p || w <= 0) continue;
      sum = sum + *p * w;
      weight += w;
    }
  if (weight < 1e-9) return std::nullopt;
  return sum * (1.0 / weight);
}

}  // namespace setplay::preview
