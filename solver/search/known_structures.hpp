// The structures a search has solved and the global front their points make:
// the bookkeeping the hybrid and the enumeration share. A structure's id is
// its place in the order of solving.
#pragma once

#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <unordered_map>
#include <utility>
#include <vector>

#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/types/result.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/inner/structure_front.hpp"

namespace rdopt::solver {

/// A front whose entries remember the structure (by id) that produced them.
using StructureArchive = ParetoArchive<std::pair<DesignResult, std::size_t>>;

struct SolvedStructure {
  CanonicalStructure structure;
  std::vector<DesignResult> points;  ///< every point of its solves, on the front or not
};

/// The additive epsilon of the best of `points` to a front sorted by E_design
/// ascending (additive_epsilon): how much that point must improve in both
/// objectives to leave the dominated region (< 0: it is not dominated).
double epsilon_to_front(const std::vector<DesignResult>& points, const std::vector<Point2>& sorted_front);
/// The archive's points sorted by E_design ascending (for epsilon_to_front).
std::vector<Point2> sorted_front(const StructureArchive& archive);

class KnownStructures {
 public:
  /// Structures of `catalog`'s types; `tolerance` the front's (task_tolerance);
  /// `reference` the hypervolume's reference point (E_task, E_design).
  KnownStructures(model::CatalogPtr catalog, Point2 tolerance, Point2 reference = {kInf, kInf})
      : catalog_(std::move(catalog)), archive_(tolerance), reference_(reference) {}

  /// Takes a new structure's front: its points are offered to the archive
  /// and recorded as trials of `out`, the structure as a record. Returns its id.
  std::size_t add_structure(const std::string& genome, StructureFront front, int generation, double elapsed_s,
                            SearchResult& out);
  /// Takes the points of a further solve (gap fill, polish) of structure `id`.
  void add_points(std::size_t id, const StructureFront& front, int generation, double elapsed_s, SearchResult& out);

  std::size_t size() const { return solved_.size(); }
  const SolvedStructure& operator[](std::size_t id) const { return solved_[id]; }
  std::optional<std::size_t> find(const std::string& key) const;
  bool contains(const std::string& key) const { return find(key).has_value(); }
  const StructureArchive& archive() const { return archive_; }

  /// Whether the front dominates (or ties) the best point structure s could
  /// have, (0, DOF + its shortest total length), or that point lies beyond
  /// the reference point's E_design: solving it cannot add to the front's
  /// hypervolume.
  bool dominated_by_bound(const CanonicalStructure& s) const;
  /// Whether the front dominates (or ties) every point the held structure
  /// front of s could have, given `relaxed`, its front without the workcell
  /// (a relaxed StructureJob's): the held front is no better at any length
  /// (each held design is a relaxed one), and either front's E_task falls as
  /// E_design grows, so every held point is dominated by one of the relaxed
  /// staircase's lower corners, (s's least E_design, t_0) and (d_i, t_i+1)
  /// over the points (d_i, t_i) by E_design. False for a front of no points.
  bool dominated_by_relaxation(const CanonicalStructure& s, const StructureFront& relaxed) const;
  /// Points (E_task, E_design) of designs found elsewhere (another part of
  /// an enumeration, say) that bound as the front does: both tests above
  /// prune by them too. They are not on the front.
  void add_bound_points(const std::vector<Point2>& points) {
    bound_points_.insert(bound_points_.end(), points.begin(), points.end());
  }
  /// The solutions of s's nearest solved relative (fewest differing modules,
  /// the first solved on ties) mapped onto s: its most accurate point and,
  /// with `with_middle`, its middle one. Empty while nothing is solved.
  std::vector<Solution> warm_starts(const CanonicalStructure& s, bool with_middle) const;
  /// The canonical structure of every id.
  std::vector<CanonicalStructure> structures() const;
  /// Per id, the length costs (E_design's length part) of all the structure's
  /// points, ascending.
  std::vector<std::vector<double>> own_length_costs() const;
  /// The front without the structure ids.
  ParetoArchive<DesignResult> front() const;

 private:
  std::vector<SolvedStructure> solved_;
  std::unordered_map<std::string, std::size_t> id_of_;
  model::CatalogPtr catalog_;
  StructureArchive archive_;
  Point2 reference_;
  std::vector<Point2> bound_points_;
  // Whether an archive point dominates or ties p.
  bool covered(const Point2& p) const;
  static constexpr double kInf = std::numeric_limits<double>::infinity();
};

}  // namespace rdopt::solver
