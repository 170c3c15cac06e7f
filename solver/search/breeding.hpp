// The genetic operators of the hybrid over structures (the N module types):
// random genomes, binary tournaments on a fitness, uniform crossover and
// mutation. Every draw comes from the breeder's own seeded stream.
#pragma once

#include <cstdint>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/search/known_structures.hpp"

namespace rdopt::solver {

/// A solved structure's fitness: its exclusive contribution to the global
/// front's hypervolume, then (off the front, where that is 0) its distance
/// to the front (additive epsilon, 0 on it).
struct Fitness {
  double contribution = 0;
  double distance = 0;
};
/// Whether a ranks above b.
bool better(const Fitness& a, const Fitness& b);

/// The solved structures' fitness (per id) and the parents: the best
/// `population` ids, best first.
struct Ranking {
  std::vector<Fitness> fitness;
  std::vector<std::size_t> parents;
};
/// Ranks the structures of `known` by their front's exclusive hypervolume
/// contribution (inside `reference`), then by their best point's distance.
Ranking rank(const KnownStructures& known, const Point2& reference, std::size_t population);

class Breeder {
 public:
  /// Genomes of `modules` modules of the space's types.
  Breeder(const StructureSpace& space, int modules, double crossover_prob, std::uint64_t seed);

  /// A random genome with its number of jointed modules uniform in 1..N, the
  /// rest the space's filler (uniform types would put most at about N DOF,
  /// where fronts rarely are).
  model::Structure random_genome();
  /// A child of the ranking's parents (structures of `known`): the winner of
  /// a binary tournament, crossed over with a second winner with the
  /// crossover probability, mutated once and with probability 0.3 once more.
  model::Structure child(const Ranking& ranking, const KnownStructures& known);

 private:
  std::size_t tournament(const Ranking& ranking);
  /// Changes a type, swaps neighbours, or turns a jointed module into the filler (or back).
  void mutate(model::Structure& g);

  model::Structure types_, jointed_;
  model::ModuleType filler_;
  int modules_;
  double crossover_prob_;
  Rng rng_;
};

}  // namespace rdopt::solver
