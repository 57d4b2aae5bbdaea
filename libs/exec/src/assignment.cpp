#include "setplay/exec/assignment.hpp"

#include <limits>

namespace setplay::exec {

std::vector<std::size_t> assign_optimal(const std::vector<std::vector<double>>& cost) {
  const std::size_t rows = cost.size();
  if (rows == 0) return {};
  const std::size_t cols = cost[0].size();
  const double inf = std::numeric_limits<double>::infinity();
  // Potentials u (rows) and v (columns), 1-based with a virtual column 0; match[c] is the
  // row holding column c. Each row is added by a shortest augmenting path.
  std::vector<double> u(rows + 1, 0), v(cols + 1, 0);
  std::vector<std::size_t> match(cols + 1, 0), way(cols + 1, 0);
  for (std::size_t row = 1; row <= rows; ++row) {
    match[0] = row;
    std::size_t col0 = 0;
    std::vector<double> min_slack(cols + 1, inf);
    std::vector<bool> used(cols + 1, false);
    do {
      used[col0] = true;
      const std::size_t row0 = match[col0];
      double delta = inf;
      std::size_t col1 = 0;
      for (std::size_t c = 1; c <= cols; ++c) {
        if (used[c]) continue;
        const double slack = cost[row0 - 1][c - 1] - u[row0] - v[c];
        if (slack < min_slack[c]) {
          min_slack[c] = slack;
          way[c] = col0;
        }
        if (min_slack[c] < delta) {
          delta = min_slack[c];
          col1 = c;
        }
      }
      for (std::size_t c = 0; c <= cols; ++c) {
        if (used[c]) {
          u[match[c]] += delta;
          v[c] -= delta;
        } else {
          min_slack[c] -= delta;
        }
      }
      col0 = col1;
    } while (match[col0] != 0);
    do {
      const std::size_t col1 = way[col0];
      match[col0] = match[col1];
      col0 = col1;
    } while (col0 != 0);
  }
  std::vector<std::size_t> result(rows, 0);
  for (std::size_t c = 1; c <= cols; ++c)
    if (match[c] != 0) result[match[c] - 1] = c - 1;
  return result;
}

std::vector<std::size_t> assign_greedy(const std::vector<std::vector<double>>& cost) {
  std::vector<std::size_t> result;
  if (cost.empty()) return result;
  std::vector<bool> taken(cost[0].size(), false);
  for (const auto& row : cost) {
    std::size_t best = row.size();
    for (std::size_t c = 0; c < row.size(); ++c)
      if (!taken[c] && (best == row.size() || row[c] < row[best])) best = c;
    taken[best] = true;
    result.push_back(best);
  }
  return result;
}

double assignment_cost(const std::vector<std::vector<double>>& cost,
                       const std::vector<std::size_t>& assignment) {
  double total = 0;
  for (std::size_t r = 0; r < assignment.size(); ++r) total += cost[r][assignment[r]];
  return total;
}

}  // namespace setplay::exec
