// Structures (the N module types of a design) up to kinematic equivalence.
//
// Y (a turn about the link), S (a slide along it) and F (a fixed link) all act
// along the local z axis, so inside a maximal run of Y, S and F modules they
// commute: any order gives the same reachable poses with the same lengths. The
// canonical form orders every such run S, then Y, then F. Two Y (or two S) in
// one run are redundant: Rz(a) Rz(b) = Rz(a + b), so one of them is replaced by
// an F of the same length (one DOF fewer, the same reach; for S S the extension
// range becomes that of one S, as in the paper's convention). Consecutive F are
// merged into one length variable of the structure solve with bounds [0.01 k, 0.5 k]
// (k = run length); reported designs split it equally back over the k modules.
#pragma once

#include <string>
#include <vector>

#include "model/chain.hpp"

namespace rdopt::solver {

struct CanonicalStructure {
  model::Structure types;   ///< N modules, canonical order; reported designs use these
  bool redundant = false;   ///< the genome had redundant joints (replaced by F)
  std::vector<int> source;  ///< genome module each canonical module came from
  /// The structure solve's chain: F runs merged into one module each.
  model::Structure reduced;
  std::vector<model::Interval> reduced_bounds;  ///< length bounds per reduced module
  std::vector<int> run_length;                  ///< original modules per reduced module
  std::string key() const { return model::format_structure(types); }
  int dof() const { return model::joint_count(types); }
  /// The shortest and the longest total length (sums of the bounds).
  double min_total_length() const;
  double max_total_length() const;
};

/// The canonical form of a genome (any N module types).
CanonicalStructure canonicalize(const model::Structure& genome);

/// Every canonical structure of N modules (each kinematic class once, no
/// redundant ones), ordered by DOF, then shortest total length, then key.
/// (6^N genomes: 1 to 10 modules.)
std::vector<CanonicalStructure> all_canonical_structures(int modules);
/// The structures of all_canonical_structures(modules) with at most max_dof
/// joint variables, in the same order, each the same (its `source` included);
/// for any N up to 64 (the count grows as N^max_dof).
std::vector<CanonicalStructure> canonical_structures(int modules, int max_dof);
/// canonical_structures(modules, max_dof).size(), counted without listing them
/// (every Y/S/F run of a canonical structure reads S?, Y?, F*); saturates at
/// LLONG_MAX (all the classes of 27 or more modules).
long long canonical_structure_count(int modules, int max_dof);

/// Lengths within `bounds` whose total is `scale` times `reach` where the
/// bounds allow: every module at the same fraction of its range.
std::vector<double> lengths_scaled_to(const std::vector<model::Interval>& bounds, double reach, double scale);
/// The length bounds of each module type.
std::vector<model::Interval> length_bounds_of(const model::Structure& types);

/// Lengths of the N canonical modules from the reduced chain's lengths.
std::vector<double> expand_lengths(const CanonicalStructure& s, const std::vector<double>& reduced);
/// Reduced-chain lengths of a design with the canonical types (F runs summed).
std::vector<double> reduce_lengths(const CanonicalStructure& s, const std::vector<double>& lengths);

}  // namespace rdopt::solver
