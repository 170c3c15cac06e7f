// The hybrid's pre-screen: from a given generation on, every canonical
// structure of the small DOF levels is screened (screening.hpp), not only the
// bred children, so that the structures that hold a front's low bands are
// ranked even where breeding would not find them. A level's structures are
// screened at lengths scaled to 0.8, 1.15 and 1.5 times the farthest target's
// distance (the small levels also at their nearest solved relative's), each
// level with the IK starts its size affords; the best of each level are then
// screened again with the policy's starts. Those not solved yet wait as
// pending and compete with the bred children (choose_screened).
#pragma once

#include <array>
#include <functional>
#include <map>
#include <set>
#include <string>
#include <vector>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/search/known_structures.hpp"
#include "rdopt/solver/search/screening.hpp"
#include "rdopt/solver/structure/structure_space.hpp"

namespace rdopt::solver {

/// HybridOptions' prescreen_* settings and the IK policy's starts.
struct PrescreenPolicy {
  int max_dof = 4;                       ///< levels 2..max_dof (0 or 1: no pre-screen)
  long long max_structures = 30000;      ///< fewer levels where a level has more structures than this
  int generation = 1;                    ///< the first generation that pre-screens
  bool by_level = true;                  ///< one level per generation, else every level at once
  int starts = 2;                        ///< IK starts per pose (0: ik_max_starts)
  long long level_pose_solves = 150000;  ///< a large level's budget for more starts (0: none)
  int rescreen = 16;                     ///< best of each level screened again with ik_max_starts
  int relative_max_dof = 3;              ///< levels also screened at the relative's lengths
  int ik_max_starts = 6;
};

class Prescreen {
 public:
  static constexpr std::array<double, 3> kScales = {0.8, 1.15, 1.5};
  /// Screens the structures at the lengths given, at most `max_starts` IK
  /// starts per pose (0: the policy's).
  using ScreenFn =
      std::function<void(const std::vector<const CanonicalStructure*>&, const Screening::LengthsOf&, int max_starts)>;

  Prescreen(const problems::Problem& problem, const StructureSpace& space, const PrescreenPolicy& policy)
      : problem_(problem), space_(space), policy_(policy) {}

  /// The levels `generation` pre-screens (none before the policy's
  /// generation), screened through `screen`; the structures `known` holds,
  /// `ruled_out` or whose best conceivable point the front dominates are left out.
  void run(int generation, const KnownStructures& known, const std::set<std::string>& ruled_out, Screening& screening,
           const ScreenFn& screen);

  /// Pre-screened structures, each level with its own IK starts.
  void screen_levels(const std::vector<const CanonicalStructure*>& structures, const KnownStructures& known,
                     const ScreenFn& screen) const;

  /// The pre-screened structures not solved yet (the caller drops the solved).
  std::vector<CanonicalStructure>& pending() { return pending_; }

  /// The IK starts per pose of a DOF level: the policy's starts on the levels
  /// that also take the relative's lengths; above them as many as
  /// level_pose_solves pays for (three scales at every target of every
  /// structure of the level), at most ik_max_starts: a small level can afford
  /// the starts that rank it right.
  int level_starts(int dof) const;

 private:
  void levels(int lo, int hi, const KnownStructures& known, const std::set<std::string>& ruled_out,
              Screening& screening, const ScreenFn& screen);
  void rescreen_best(int lo, int hi, const KnownStructures& known, Screening& screening, const ScreenFn& screen);
  std::vector<std::vector<double>> lengths(const CanonicalStructure& s, const KnownStructures& known) const;

  const problems::Problem& problem_;
  const StructureSpace& space_;
  PrescreenPolicy policy_;
  std::vector<CanonicalStructure> pending_;  // pre-screened, not solved yet
  std::map<int, std::size_t> level_size_;    // pre-screened structures of each DOF level
};

}  // namespace rdopt::solver
