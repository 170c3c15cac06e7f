// Forward kinematics, Jacobians and the pose error of a Chain.
//
// Algorithms are free functions of (chain, inputs, workspace), as in Pinocchio's
// Model/Data split: a KinematicsData is sized for one chain and reused, so the
// hot path does not allocate. Functions taking `lengths` evaluate the chain's
// structure at other lengths (the joint NLP varies them); the others use the
// chain's own lengths. Lengths passed explicitly are not range-checked.
//
// Jacobian conventions (all in world coordinates):
//   J_WE   6 x nq, rows [v; w]: linear velocity of the point E and angular
//          velocity of frame E per unit joint rate.
//   dp_WE_dL 3 x N: derivative of p_WE with respect to each module length
//          (rotations do not depend on lengths).
// Pose error of a target T (docs/spec.md): e = [p_WT - p_WE; log(R_WT R_WE^T)], and
//   de/dq = [-J_v; -Jr^-1(r) J_w], de/dL = [-dp_WE_dL; 0]
// with Jr^-1 the inverse right Jacobian of SO(3) at r = log(R_WT R_WE^T) (exact,
// not the small-angle approximation). Position and axis targets: model/target.hpp;
// for an axis target de_rot/dq = w (g I + g'(x)/x c c^T) [a_E]x J_w.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <span>
#include <vector>

#include "rdopt/model/chain.hpp"
#include "rdopt/model/target.hpp"

namespace rdopt::model {

using Vector6d = Eigen::Matrix<double, 6, 1>;
using Matrix6Xd = Eigen::Matrix<double, 6, Eigen::Dynamic>;

/// Workspace of the kinematics functions, sized for one chain.
struct KinematicsData {
  explicit KinematicsData(const Chain& chain);

  Eigen::Matrix3d R_WE;
  Eigen::Vector3d p_WE;
  Matrix6Xd J_WE;             ///< 6 x nq
  Eigen::Matrix3Xd dp_WE_dL;  ///< 3 x N
  Eigen::Matrix3Xd axis_W;    ///< unit joint axes in world (3 x nq)
  Eigen::Matrix3Xd point_W;   ///< a point on each joint axis, world (3 x nq)
  Vector6d e;                 ///< pose error of the last target
  Matrix6Xd de_dq;            ///< 6 x nq
  Matrix6Xd de_dL;            ///< 6 x N
};

/// R_WE and p_WE only.
void forward_kinematics(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data);
void forward_kinematics(const Chain& chain, std::span<const double> lengths, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsData& data);

/// Forward kinematics plus J_WE and dp_WE_dL (and axis_W, point_W).
void compute_jacobians(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data);
void compute_jacobians(const Chain& chain, std::span<const double> lengths, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData& data);

/// Forward kinematics plus data.e, the error of the target (model/target.hpp:
/// a pose, or a target of any kind).
void compute_pose_error(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, const Target& target,
                        KinematicsData& data);
void compute_pose_error(const Chain& chain, std::span<const double> lengths, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Target& target, KinematicsData& data);

/// Everything: FK, Jacobians, data.e, data.de_dq, data.de_dL.
void compute_pose_error_derivatives(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Target& target, KinematicsData& data);
void compute_pose_error_derivatives(const Chain& chain, std::span<const double> lengths,
                                    const Eigen::Ref<const Eigen::VectorXd>& q, const Target& target,
                                    KinematicsData& data);

/// X_WE (convenience; allocates a workspace).
Eigen::Isometry3d end_effector_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

/// e = [p_WT - p_WE; log(R_WT R_WE^T)].
Vector6d pose_error(const Eigen::Isometry3d& X_WT, const Eigen::Matrix3d& R_WE, const Eigen::Vector3d& p_WE);

/// Position and angle parts of a target's error: ||dp|| (m), theta (rad; 0 for
/// a position target), and the total ||e|| = sqrt(||dp||^2 + (w theta)^2).
struct PoseErrorNorms {
  double position;
  double angle;
  double total;
};
PoseErrorNorms norms(const Vector6d& e, double angle_weight = 1.0);

/// Rotation vector of R (angle in [0, pi]).
Eigen::Vector3d log_so3(const Eigen::Matrix3d& R);
/// Inverse of the right Jacobian of SO(3): log(exp(r) exp(d)) = r + Jr^-1(r) d + O(d^2).
Eigen::Matrix3d so3_right_jacobian_inverse(const Eigen::Vector3d& r);

/// World poses along the chain at q, one entry per module:
///   proximal: the module's base frame (the previous module's distal frame);
///   joint:    R, P, Y, O: the joint centre, oriented after the joint rotation(s);
///             S: the end of the fixed part (length L), before the slide;
///             F: the midpoint of the link;
///   distal:   the module's distal frame (the last one is X_WE).
struct ModuleFrames {
  Eigen::Isometry3d proximal;
  Eigen::Isometry3d joint;
  Eigen::Isometry3d distal;
};
std::vector<ModuleFrames> module_frames(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q);

}  // namespace rdopt::model
