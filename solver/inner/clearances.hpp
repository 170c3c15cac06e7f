// The workcell of a design as constraints (docs/spec.md, "Obstacles"): at a
// joint vector q, every link capsule keeps `clearance` from every obstacle
// and, with self_collision, from every link that is not its neighbour. The
// solvers take them as one gap per pair, in kClearanceUnit,
//   g_k = min(d_k - clearance, kClearanceMargin) / kClearanceUnit >= 0,
// d_k the signed distance of the two solids (FCL's, a plane's exact). A pair
// beyond the margin has a constant gap and zero derivatives, and FCL is not
// asked (bounding spheres show it), so only the pairs near contact move a
// solve. Derivatives in q and in the lengths (the chain's, or a structure
// solve's reduced ones) from the witness points and the chain's Jacobians.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/model/robot_model.hpp"
#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/types/result.hpp"

namespace rdopt::solver {

/// A gap of 1 is this many metres.
inline constexpr double kClearanceUnit = 0.01;
/// Pairs farther apart than clearance + this have the gap of this.
inline constexpr double kClearanceMargin = 0.05;

/// The workcell's solids as FCL builds them (a mesh's bounding-volume tree
/// once per problem), shared by every design's Clearances.
class ObstacleGeometry;
std::shared_ptr<const ObstacleGeometry> obstacle_geometry(const model::Workcell& workcell);

/// The names of the workcell's obstacles that hold point p (world frame):
/// inside a solid, below a plane, inside a closed mesh.
std::vector<std::string> obstacles_at(const model::Workcell& workcell, const Eigen::Vector3d& p);

class Clearances {
 public:
  /// The constraints of `chain` (a design of `problem`, at its lengths), or
  /// nullopt if its workcell is empty. run_length as for TorqueLimits::of.
  /// geometry: the problem's obstacles (built here if null).
  /// pairs: the rows kept, indices into the whole list (nullopt: all).
  static std::optional<Clearances> of(const problems::Problem& problem, const model::Chain& chain,
                                      std::vector<int> run_length = {},
                                      std::shared_ptr<const ObstacleGeometry> geometry = nullptr,
                                      const std::optional<std::vector<int>>& pairs = std::nullopt);

  /// Number of pairs (link-obstacle, then link-link).
  int size() const { return static_cast<int>(pairs_.size()); }
  /// g at q: size() gaps.
  Eigen::VectorXd gaps(const Eigen::VectorXd& q) const;
  /// How far q is outside the constraints: max(0, -min_k g_k), in kClearanceUnit.
  double violation(const Eigen::VectorXd& q) const;
  /// g, and d g / d q (size() x num_joints) and d g / d L (size() x the
  /// lengths run_length gives) where given (non-null).
  void evaluate(const Eigen::VectorXd& q, Eigen::VectorXd& g, Eigen::MatrixXd* d_q, Eigen::MatrixXd* d_L) const;
  /// The pair of least signed distance at q (every pair, none capped).
  ClosestPair closest(const Eigen::VectorXd& q) const;

 private:
  struct Pair {
    int link;   // index into capsules_
    int other;  // an obstacle's index, or a capsule's (self)
    bool self;
  };
  Clearances() = default;

  model::RobotModel robot_;
  std::shared_ptr<const ObstacleGeometry> geometry_;
  double clearance_ = 0;
  std::vector<model::LinkCapsule> capsules_;
  std::vector<Pair> pairs_;
  std::vector<int> run_length_;
};

/// The constraints of one structure's designs as its lengths move (the
/// joint NLP's view), as TorqueLimitModel is for the torque limits.
struct ClearanceModel {
  const problems::Problem* problem = nullptr;
  model::Structure types;
  std::vector<int> run_length;
  std::shared_ptr<const ObstacleGeometry> geometry;
  /// A working set: the pairs the NLP holds as rows (indices into the
  /// whole list); nullopt: all of them.
  std::optional<std::vector<int>> pairs;

  /// The constraints at reduced lengths L (design_at, torque_limits.hpp);
  /// nullopt if the workcell is empty.
  std::optional<Clearances> at(const std::vector<double>& L) const;
  /// The number of rows of the structure (the same at every L).
  int size() const;
  /// Of the whole list, the pairs whose gap is below `below` at any of the
  /// poses q at lengths L (the default: within the margin).
  std::vector<int> near_pairs(const std::vector<double>& L, const std::vector<Eigen::VectorXd>& q,
                              double below = kClearanceMargin / kClearanceUnit) const;
};

}  // namespace rdopt::solver
