#include "rdopt/solver/search/breeding.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace rdopt::solver {

using model::ModuleType;

bool better(const Fitness& a, const Fitness& b) {
  if (a.contribution != b.contribution) return a.contribution > b.contribution;
  return a.distance < b.distance;
}

Ranking rank(const KnownStructures& known, const Point2& reference, std::size_t population) {
  const StructureArchive& archive = known.archive();
  const std::vector<Point2> all = archive.points();
  const std::vector<Point2> front = sorted_front(archive);
  const double hv = archive.hypervolume(reference);
  std::map<std::size_t, std::vector<std::size_t>> entries_of;  // archive entries per structure
  for (std::size_t i = 0; i < archive.entries().size(); ++i) entries_of[archive.entries()[i].value.second].push_back(i);
  Ranking r;
  for (std::size_t s = 0; s < known.size(); ++s) {
    const auto it = entries_of.find(s);
    if (it == entries_of.end()) {
      r.fitness.push_back({0.0, std::max(0.0, epsilon_to_front(known[s].points, front))});
      continue;
    }
    std::vector<Point2> rest;  // the front without this structure's points
    for (std::size_t i = 0, k = 0; i < all.size(); ++i) {
      if (k < it->second.size() && it->second[k] == i) {
        ++k;
      } else {
        rest.push_back(all[i]);
      }
    }
    r.fitness.push_back({hv - hypervolume(rest, reference), 0.0});
  }
  std::vector<std::size_t> order(known.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t a, std::size_t b) { return better(r.fitness[a], r.fitness[b]); });
  order.resize(std::min(order.size(), population));
  r.parents = std::move(order);
  return r;
}

Breeder::Breeder(const StructureSpace& space, int modules, double crossover_prob, std::uint64_t seed)
    : types_(space.types()),
      jointed_(space.jointed_types().empty() ? space.types() : space.jointed_types()),
      filler_(space.filler()),
      modules_(modules),
      crossover_prob_(crossover_prob),
      rng_(seed) {}

model::Structure Breeder::random_genome() {
  const int n = modules_;
  model::Structure g(n, filler_);
  const int joints = 1 + static_cast<int>(rng_.below(static_cast<std::uint64_t>(n)));
  std::vector<int> slots(n);
  for (int m = 0; m < n; ++m) slots[m] = m;
  for (int k = 0; k < joints; ++k) {
    const std::size_t pick = k + rng_.below(static_cast<std::uint64_t>(n - k));
    std::swap(slots[k], slots[pick]);
    g[slots[k]] = jointed_[rng_.below(jointed_.size())];
  }
  return g;
}

model::Structure Breeder::child(const Ranking& ranking, const KnownStructures& known) {
  model::Structure g = known[tournament(ranking)].structure.types;
  if (rng_.uniform() < crossover_prob_) {
    const model::Structure& other = known[tournament(ranking)].structure.types;
    for (std::size_t i = 0; i < g.size(); ++i) {
      if (rng_.uniform() < 0.5) g[i] = other[i];
    }
  }
  mutate(g);
  if (rng_.uniform() < 0.3) mutate(g);
  return g;
}

std::size_t Breeder::tournament(const Ranking& ranking) {
  const std::vector<std::size_t>& parents = ranking.parents;
  const std::size_t a = parents[rng_.below(parents.size())];
  const std::size_t b = parents[rng_.below(parents.size())];
  return better(ranking.fitness[a], ranking.fitness[b]) ? a : b;
}

void Breeder::mutate(model::Structure& g) {
  const std::size_t n = g.size();
  switch (rng_.below(3)) {
    case 0:  // change a type
      g[rng_.below(n)] = types_[rng_.below(types_.size())];
      break;
    case 1:  // swap neighbours
      if (n > 1) {
        const std::size_t i = rng_.below(n - 1);
        std::swap(g[i], g[i + 1]);
      }
      break;
    default: {  // a joint into the filler (F), or the filler into a joint
      const std::size_t i = rng_.below(n);
      g[i] = g[i] == filler_ ? jointed_[rng_.below(jointed_.size())] : filler_;
      break;
    }
  }
}

}  // namespace rdopt::solver
