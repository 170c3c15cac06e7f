// Structures (the N module types of a design) up to kinematic equivalence,
// derived from the catalog's geometry (docs/spec.md, "Canonical structures").
//
// A module is axial when every step acts about or along the link axis (translate
// steps, offsets along it, rotations and revolute joints about it, prismatic
// joints along it): such modules form a commutative group, so inside a maximal
// run of axial modules any order gives the same poses with the same lengths and
// joint values. The canonical form orders every run by role - slides (prismatic
// joints) first, then turns (revolute joints), then links (no joints) - and by
// catalog order within a role. A second turn of a type whose range spans a full
// turn is redundant (Rz(a) Rz(b) = Rz(a + b)), as is a second slide of one type
// (the paper's convention: the extension range becomes that of one slide): it is
// replaced by the catalog's plain link of the same length where one exists (a
// jointless module that is a translation along the link axis of the same
// fraction of L, whose bounds contain the module's and whose length cost is not
// higher) - the module at q = 0, so one DOF fewer and the same reach at no more
// cost. Consecutive plain links of one type are
// merged into one length variable of the structure solve with the bounds summed
// (k modules: [k lo, k hi]); reported designs split it equally back over them.
// With the paper's catalog: runs of Y, S, F ordered S, Y, F; Y Y and S S become
// Y F and S F; F runs merge.
#pragma once

#include <string>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/problems/problem.hpp"

namespace rdopt::solver {

struct CanonicalStructure {
  model::Structure types;   ///< N modules, canonical order; reported designs use these
  bool redundant = false;   ///< the genome had redundant joints (replaced by links)
  std::vector<int> source;  ///< genome module each canonical module came from
  /// The structure solve's chain: runs of plain links merged into one module each.
  model::Structure reduced;
  std::vector<model::Interval> reduced_bounds;  ///< length bounds per reduced module
  std::vector<double> reduced_length_costs;     ///< E_design per metre per reduced module
  std::vector<int> run_length;                  ///< original modules per reduced module
  std::string name;                             ///< the catalog's names, "P F O F O F"
  int joints = 0;                               ///< joint variables
  double joint_cost = 0;                        ///< their E_design cost (the paper's: joints)

  const std::string& key() const { return name; }
  int dof() const { return joints; }
  /// The least E_design of the structure: its joint cost plus the least length cost.
  double min_design_cost() const { return joint_cost + min_length_cost(); }
  /// The least and the greatest length part of E_design (sum of c_m L_m at
  /// the lower and the upper bounds; the paper's catalog: total lengths).
  double min_length_cost() const;
  double max_length_cost() const;
  /// The length part of E_design at reduced-chain lengths L.
  double length_cost(const std::vector<double>& L) const;
};

/// Which genomes a search takes for one structure.
enum class Equivalence {
  /// The same poses at the same lengths (docs/spec.md, "Canonical
  /// structures"): axial runs reorder, redundant joints become links, runs
  /// of plain links merge.
  kKinematic,
  /// Where masses and actuator limits count: only runs of plain links merge
  /// (their length shared evenly); reordering a run moves its masses and a
  /// redundant joint has its own mass and limit.
  kPhysical,
};

/// The structures a search explores: N modules of a problem's types, with the
/// equivalences its catalog's geometry proves.
class StructureSpace {
 public:
  /// `types`: the catalog's types a search may use (non-empty, catalog order).
  StructureSpace(model::CatalogPtr catalog, model::Structure types, Equivalence equivalence = Equivalence::kKinematic);
  /// A problem's: kPhysical when it has torque limits or a workcell (a
  /// link's volume is where it is), else kKinematic.
  static StructureSpace of(const problems::Problem& problem);

  const model::Catalog& catalog() const { return *catalog_; }
  Equivalence equivalence() const { return equivalence_; }
  const model::CatalogPtr& catalog_ptr() const { return catalog_; }
  /// The types a search may use, catalog order.
  const model::Structure& types() const { return types_; }
  /// Those of them with joints.
  const model::Structure& jointed_types() const { return jointed_; }
  /// The type bred where a structure has no joint: the first jointless type
  /// (else the type of fewest joints).
  model::ModuleType filler() const { return filler_; }

  /// The canonical form of a genome (any N module types of the catalog).
  CanonicalStructure canonicalize(const model::Structure& genome) const;
  /// canonicalize(catalog().parse(names)).
  CanonicalStructure parse(std::string_view names) const;

  /// Every canonical structure of N modules (each kinematic class once, no
  /// redundant ones), ordered by DOF, then least length cost, then key.
  /// (|types|^N genomes: N from 1 to 10 and at most 10^8 genomes.)
  std::vector<CanonicalStructure> all_canonical_structures(int modules) const;
  /// The structures of all_canonical_structures(modules) with at most max_dof
  /// joint variables, in the same order, each the same (its `source` included);
  /// for any N up to 64 (the count grows as N^max_dof).
  std::vector<CanonicalStructure> canonical_structures(int modules, int max_dof) const;
  /// canonical_structures(modules, max_dof).size(), counted without listing
  /// them; saturates at LLONG_MAX.
  long long canonical_structure_count(int modules, int max_dof) const;

  /// The length bounds of each module type.
  std::vector<model::Interval> length_bounds_of(const model::Structure& types) const;

 private:
  // What the catalog's geometry says of a type.
  struct Role {
    int run_order = -1;               ///< 0 slide, 1 turn, 2 link; -1 not axial
    bool limited = false;             ///< a second one in a run is redundant
    model::ModuleType replacement{};  ///< the plain link a redundant one becomes
    bool mergeable = false;           ///< a plain link: runs of it merge
  };
  const Role& role(model::ModuleType t) const { return roles_[static_cast<std::size_t>(model::index(t))]; }
  // Whether t may follow `last` inside an axial run of a canonical structure.
  bool may_follow(model::ModuleType last, model::ModuleType t) const;

  model::CatalogPtr catalog_;
  Equivalence equivalence_;
  model::Structure types_, jointed_;
  model::ModuleType filler_{};
  std::vector<Role> roles_;
};

/// Lengths within `bounds` whose total is `scale` times `reach` where the
/// bounds allow: every module at the same fraction of its range.
std::vector<double> lengths_scaled_to(const std::vector<model::Interval>& bounds, double reach, double scale);

/// Lengths of the N canonical modules from the reduced chain's lengths.
std::vector<double> expand_lengths(const CanonicalStructure& s, const std::vector<double>& reduced);
/// Reduced-chain lengths of a design with the canonical types (link runs summed).
std::vector<double> reduce_lengths(const CanonicalStructure& s, const std::vector<double>& lengths);

}  // namespace rdopt::solver
