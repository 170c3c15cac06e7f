#include "rdopt/solver/pareto/pareto.hpp"

#include <algorithm>
#include <limits>
#include <numeric>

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

DominanceGraph dominance_graph(const std::vector<Point2>& points) {
  const std::size_t n = points.size();
  DominanceGraph g{std::vector<std::vector<std::size_t>>(n), std::vector<int>(n, 0)};
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = i + 1; j < n; ++j) {
      if (dominates(points[i], points[j])) {
        g.dominates[i].push_back(j);
        ++g.dominated_count[j];
      } else if (dominates(points[j], points[i])) {
        g.dominates[j].push_back(i);
        ++g.dominated_count[i];
      }
    }
  }
  return g;
}

std::vector<std::vector<std::size_t>> non_dominated_sort(const std::vector<Point2>& points) {
  const std::size_t n = points.size();
  auto [dominates_list, dominated_by] = dominance_graph(points);
  std::vector<std::vector<std::size_t>> fronts;
  std::vector<std::size_t> current;
  for (std::size_t i = 0; i < n; ++i) {
    if (dominated_by[i] == 0) current.push_back(i);
  }
  while (!current.empty()) {
    std::vector<std::size_t> next;
    for (std::size_t i : current) {
      for (std::size_t j : dominates_list[i]) {
        if (--dominated_by[j] == 0) next.push_back(j);
      }
    }
    std::sort(next.begin(), next.end());
    fronts.push_back(std::move(current));
    current = std::move(next);
  }
  return fronts;
}

double additive_epsilon(const Point2& p, const std::vector<Point2>& front) {
  double eps = -std::numeric_limits<double>::infinity();
  const auto it =
      std::partition_point(front.begin(), front.end(), [&](const Point2& f) { return p[0] - f[0] < p[1] - f[1]; });
  if (it != front.end()) eps = std::max(eps, std::min(p[0] - (*it)[0], p[1] - (*it)[1]));
  if (it != front.begin()) eps = std::max(eps, std::min(p[0] - (*(it - 1))[0], p[1] - (*(it - 1))[1]));
  return eps;
}

std::vector<double> crowding_distance(const std::vector<Point2>& points, const std::vector<std::size_t>& front) {
  const std::size_t n = front.size();
  std::vector<double> distance(n, 0.0);
  if (n == 0) return distance;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  std::vector<std::size_t> order(n);
  for (int k = 0; k < 2; ++k) {
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return points[front[a]][k] < points[front[b]][k]; });
    const double lo = points[front[order.front()]][k];
    const double hi = points[front[order.back()]][k];
    if (lo == hi) continue;
    const double width = hi - lo;
    auto value = [&](std::ptrdiff_t r) {
      if (r < 0) return -kInf;
      if (r >= static_cast<std::ptrdiff_t>(n)) return kInf;
      return points[front[order[r]]][k];
    };
    for (std::size_t r = 0; r < n; ++r) {
      const double below = value(static_cast<std::ptrdiff_t>(r) - 1);
      const double above = value(static_cast<std::ptrdiff_t>(r) + 1);
      distance[order[r]] += (below == above ? 0.0 : above - below) / width;
    }
  }
  return distance;
}

}  // namespace rdopt::solver
