#include "solver/nsga2.hpp"

#include <algorithm>
#include <numeric>
#include <stdexcept>

namespace rdopt::solver {

Nsga2::Nsga2(std::vector<int> choices, int num_real, Nsga2Options options)
    : choices_(std::move(choices)), num_real_(num_real), options_(options), rng_(options.seed) {
  if (options_.population_size < 2) throw std::invalid_argument("NSGA-II: population_size must be >= 2");
  for (int c : choices_) {
    if (c < 1) throw std::invalid_argument("NSGA-II: every categorical parameter needs a choice");
  }
}

Genome Nsga2::random_genome() {
  Genome g;
  for (int c : choices_) g.categorical.push_back(static_cast<int>(rng_.below(c)));
  for (int i = 0; i < num_real_; ++i) g.real.push_back(rng_.uniform());
  return g;
}

std::size_t Nsga2::tournament(std::optional<std::size_t> excluded) {
  // Optuna draws from the population with the first parent removed.
  const std::size_t n = parents_.size() - (excluded ? 1 : 0);
  auto draw = [&] {
    std::size_t i = rng_.below(n);
    if (excluded && i >= *excluded) ++i;
    return i;
  };
  const std::size_t a = draw();
  const std::size_t b = draw();
  return dominates(parents_[a].objectives, parents_[b].objectives) ? a : b;
}

Genome Nsga2::make_child() {
  Genome child;
  if (rng_.uniform() < options_.crossover_prob) {
    const std::size_t p0 = tournament(std::nullopt);
    const std::size_t p1 = tournament(p0);
    const Genome& a = parents_[p0].genome;
    const Genome& b = parents_[p1].genome;
    child = a;
    for (std::size_t i = 0; i < child.categorical.size(); ++i) {
      if (rng_.uniform() >= options_.swapping_prob) child.categorical[i] = b.categorical[i];
    }
    for (std::size_t i = 0; i < child.real.size(); ++i) {
      if (rng_.uniform() >= options_.swapping_prob) child.real[i] = b.real[i];
    }
  } else {
    child = parents_[rng_.below(parents_.size())].genome;
  }
  const double n_params = static_cast<double>(choices_.size()) + num_real_;
  const double p_mut = options_.mutation_prob.value_or(1.0 / std::max(1.0, n_params));
  for (std::size_t i = 0; i < child.categorical.size(); ++i) {
    if (rng_.uniform() < p_mut) child.categorical[i] = static_cast<int>(rng_.below(choices_[i]));
  }
  for (std::size_t i = 0; i < child.real.size(); ++i) {
    if (rng_.uniform() < p_mut) child.real[i] = rng_.uniform();
  }
  return child;
}

std::vector<Genome> Nsga2::ask() {
  asked_.clear();
  for (int i = 0; i < options_.population_size; ++i) {
    asked_.push_back(generation_ == 0 ? random_genome() : make_child());
  }
  return asked_;
}

void Nsga2::tell(const std::vector<Point2>& objectives) {
  if (objectives.size() > asked_.size()) throw std::invalid_argument("NSGA-II: more results than asked");
  std::vector<Individual> pool;
  for (std::size_t i = 0; i < objectives.size(); ++i) pool.push_back({asked_[i], objectives[i]});
  asked_.clear();
  // Optuna starts breeding only once a whole generation is complete.
  if (static_cast<int>(pool.size()) < options_.population_size) return;
  pool.insert(pool.end(), parents_.begin(), parents_.end());
  select_survivors(std::move(pool));
  ++generation_;
}

void Nsga2::select_survivors(std::vector<Individual> pool) {
  std::vector<Point2> points;
  for (const Individual& ind : pool) points.push_back(ind.objectives);
  const std::size_t size = static_cast<std::size_t>(options_.population_size);
  std::vector<Individual> elite;
  for (const std::vector<std::size_t>& front : non_dominated_sort(points)) {
    if (elite.size() + front.size() < size) {
      for (std::size_t i : front) elite.push_back(pool[i]);
      continue;
    }
    // Optuna: stable sort by crowding distance ascending, then reverse.
    const std::vector<double> d = crowding_distance(points, front);
    std::vector<std::size_t> order(front.size());
    std::iota(order.begin(), order.end(), 0);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return d[a] < d[b]; });
    std::reverse(order.begin(), order.end());
    for (std::size_t k = 0; elite.size() < size; ++k) elite.push_back(pool[front[order[k]]]);
    break;
  }
  parents_ = std::move(elite);
}

}  // namespace rdopt::solver
