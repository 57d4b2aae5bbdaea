// Who takes which role: cost-matrix assignment, for participant selection.
#pragma once

#include <cstddef>
#include <vector>

namespace setplay::exec {

// cost[r][p]: cost of giving role r to player p; rows <= columns. Returns, for each row,
// the chosen column, minimising the total (the Hungarian method, O(n^2 m)). Ties go
// to the first minimum the method meets with rows and columns in the given order, so
// equal inputs always give equal answers.
std::vector<std::size_t> assign_optimal(const std::vector<std::vector<double>>& cost);

// CAMBADA's priority assignment (seed 000, Fig. 4): rows in the given priority order,
// each takes the free column of least cost; ties to the lower column.
std::vector<std::size_t> assign_greedy(const std::vector<std::vector<double>>& cost);

double assignment_cost(const std::vector<std::vector<double>>& cost,
                       const std::vector<std::size_t>& assignment);

}  // namespace setplay::exec
