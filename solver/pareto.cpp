#include "solver/pareto.hpp"

#include <algorithm>

namespace rdopt::solver {

double hypervolume(const std::vector<Point2>& points, const Point2& reference) {
  std::vector<Point2> inside;
  inside.reserve(points.size());
  for (const Point2& p : points) {
    if (p[0] < reference[0] && p[1] < reference[1]) inside.push_back(p);
  }
  // Sweep along the first objective; each point adds the slab between its
  // second objective and the best one seen so far.
  std::sort(inside.begin(), inside.end());
  double volume = 0;
  double best_y = reference[1];
  for (const Point2& p : inside) {
    if (p[1] < best_y) {
      volume += (reference[0] - p[0]) * (best_y - p[1]);
      best_y = p[1];
    }
  }
  return volume;
}

}  // namespace rdopt::solver
