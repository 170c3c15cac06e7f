// Screening: designs of a structure evaluated by per-pose IK only (no NLP) at
// a few length vectors - cheap, to rank candidate structures by how close
// they come to the front before structure solves are spent on them. Results are
// cached per structure: each is screened once.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "rdopt/solver/support/clock.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/structure/structure_space.hpp"
#include "rdopt/solver/types/search_result.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/parallel/job_runner.hpp"
#include "rdopt/solver/parallel/jobs.hpp"

namespace rdopt::solver {

class Screening {
 public:
  using LengthsOf = std::function<std::vector<std::vector<double>>(const CanonicalStructure&)>;

  /// `ik`: the per-pose IK policy; its seed is derived from `seed` and the generation.
  Screening(const problems::Problem& problem, const IkOptions& ik, std::uint64_t seed)
      : problem_(problem), ik_(ik), seed_(seed) {}

  /// Screens those of `structures` not screened yet, each at the length
  /// vectors `lengths_of` gives it, in jobs on `runner` (two per worker).
  /// Past `deadline` the workers screen no more: the rest stay unscreened;
  /// at the run's `stop_at` the runner stops (PoolStopped, after the chunks
  /// that came back were taken). Every screened
  /// design becomes a trial of `out` (at `elapsed()`). `max_starts` > 0
  /// caps the IK's starts per pose below the policy's.
  void screen(const std::vector<const CanonicalStructure*>& structures, const LengthsOf& lengths_of,
              std::optional<Clock::time_point> deadline, std::optional<Clock::time_point> stop_at, int generation,
              JobRunner& runner, const std::function<double()>& elapsed, SearchResult& out, int max_starts = 0);

  bool screened(const std::string& key) const { return designs_.count(key) != 0; }
  /// Drops a structure's screen, so the next screen() screens it anew.
  void forget(const std::string& key) { designs_.erase(key); }
  /// The additive epsilon of a screened structure's best design to a front
  /// sorted by E_design (epsilon_to_front).
  double epsilon(const std::string& key, const std::vector<Point2>& sorted_front) const;

 private:
  // The designs of the chunks that came back (replies[c] for chunk sj[c]).
  void take(const std::vector<ScreenJob>& sj, const std::vector<std::optional<std::string>>& replies, int generation,
            const std::function<double()>& elapsed, SearchResult& out);

  const problems::Problem& problem_;
  IkOptions ik_;
  std::uint64_t seed_;
  std::map<std::string, std::vector<DesignResult>> designs_;
};

/// Which screened candidates a generation solves (indices into eps and dof,
/// in epsilon order): `count` of them, or all if fewer. Candidates
/// [0, bred_count) are bred children, the rest pre-screened structures;
/// eps[i] is candidate i's additive epsilon to the current front, dof[i] its
/// joint variables. Half the count (at least one) goes to pre-screened
/// structures, taken round the DOF levels - the best of each level, then the
/// second best of each, ... - because a 2-DOF structure's screen points sit
/// far from its short-length optimum and lose on epsilon to the 3- and 4-DOF
/// ones even where its curve holds a whole band (docs/hybrid.md). The bred
/// children, the search's way to 5 and 6 DOF, get the other half by epsilon;
/// either side's unused share goes to the other.
std::vector<std::size_t> choose_screened(const std::vector<double>& eps, const std::vector<int>& dof,
                                         std::size_t bred_count, std::size_t count);

}  // namespace rdopt::solver
