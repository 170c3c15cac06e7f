// Pareto tools for two minimised objectives (E_task, E_design).
#pragma once

#include <array>
#include <vector>

namespace rdopt::solver {

using Point2 = std::array<double, 2>;

/// True if a dominates b: no worse in both objectives and better in one.
inline bool dominates(const Point2& a, const Point2& b) {
  return a[0] <= b[0] && a[1] <= b[1] && (a[0] < b[0] || a[1] < b[1]);
}

/// Exact hypervolume of the region dominated by `points` inside the box
/// bounded by `reference` (minimisation). Points not strictly inside the box
/// contribute nothing.
double hypervolume(const std::vector<Point2>& points, const Point2& reference);

}  // namespace rdopt::solver
