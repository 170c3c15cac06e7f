// NSGA-II (Deb, Pratap, Agarwal, Meyarivan, IEEE TEC 6(2), 2002) exactly as
// Optuna 3.1's NSGAIISampler runs it with default settings, in ask/tell form:
//
//  - generation 0: population_size genomes sampled uniformly;
//  - every later child: with probability crossover_prob, two parents chosen by
//    binary tournament on Pareto dominance from the parent population (the
//    second from the population without the first; a tournament draws two
//    candidates with replacement and keeps the first only if it dominates the
//    second), then uniform crossover of every parameter (take the second
//    parent's value with probability swapping_prob) - categorical and real
//    alike; otherwise a copy of a uniformly chosen parent;
//  - then each parameter is resampled uniformly with probability
//    mutation_prob (default 1 / number of parameters);
//  - survival (mu + lambda): the generation just evaluated plus the parent
//    population, filled front by front of a non-dominated sort, the last front
//    cut by descending crowding distance - in Optuna's order, ties included
//    (optuna_elite below).
// The random streams are rdopt's own (not numpy's), so runs match Optuna's in
// distribution, not draw for draw.
#pragma once

#include <cstdint>
#include <optional>
#include <vector>

#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/support/random.hpp"

namespace rdopt::solver {

struct Nsga2Options {
  int population_size = 50;
  double crossover_prob = 0.9;
  double swapping_prob = 0.5;
  /// Per-parameter resampling probability; nullopt: 1 / number of parameters.
  std::optional<double> mutation_prob = std::nullopt;
  std::uint64_t seed = 0;

  /// Throws std::invalid_argument naming the first bad field.
  void validate() const;
};

/// Categorical parameters (an index per parameter) and real ones in [0, 1].
struct Genome {
  std::vector<int> categorical;
  std::vector<double> real;
  bool operator==(const Genome&) const = default;
};

struct Individual {
  Genome genome;
  Point2 objectives;
};

/// Survival as Optuna 3.1's NSGAIISampler._select_elite_population does it:
/// the indices of `size` survivors of `points` (children first, then parents),
/// in Optuna's order. The same set and order as Optuna's, ties included: the
/// ranks are collected in its order (_fast_non_dominated_sort swaps the last
/// element into a taken one's place), and the cut rank is sorted in place by
/// each objective before it is sorted by crowding distance, so duplicates and
/// equal distances are broken as Optuna breaks them (tested against Optuna).
std::vector<std::size_t> optuna_elite(const std::vector<Point2>& points, std::size_t size);

class Nsga2 {
 public:
  /// choices[i] = number of values of categorical parameter i; num_real reals in [0, 1].
  Nsga2(std::vector<int> choices, int num_real, Nsga2Options options = {});

  /// The genomes of the next generation, population_size of them.
  std::vector<Genome> ask();
  /// The objectives of the genomes of the last ask(), in the same order
  /// (fewer is allowed when a budget cuts the generation short).
  void tell(const std::vector<Point2>& objectives);

  /// Generation of the genomes the next ask() returns (0 = random).
  int generation() const { return generation_; }
  const std::vector<Individual>& parents() const { return parents_; }
  const Nsga2Options& options() const { return options_; }

 private:
  Genome random_genome();
  Genome make_child();
  std::size_t tournament(std::optional<std::size_t> excluded);
  void select_survivors(std::vector<Individual> pool);

  std::vector<int> choices_;
  int num_real_;
  Nsga2Options options_;
  Rng rng_;
  int generation_ = 0;
  std::vector<Individual> parents_;
  std::vector<Genome> asked_;
};

}  // namespace rdopt::solver
