// Static torques of a robot model (docs/spec.md, "Loads"): the force (N m
// about a hinge, N along a slide) each joint's actuator supplies to hold every
// body distal of it, the payload included, still under gravity (world frame):
// MuJoCo's qfrc_bias of the exported MJCF at rest. With their derivatives in
// the joint values and in the chain's lengths, all from one walk of the
// bodies (the solvers' constraints evaluate them at every iterate).
#pragma once

#include <Eigen/Core>

#include "rdopt/model/robot_model.hpp"

namespace rdopt::model {

/// What static_torques_into computes at one q: tau always, d_q and d_L when
/// asked (otherwise left as they are).
struct StaticTorques {
  Eigen::VectorXd tau;  ///< num_joints
  Eigen::MatrixXd d_q;  ///< (j, k): d tau_j / d q_k
  Eigen::MatrixXd d_L;  ///< (j, m): d tau_j / d L_m over the chain's modules
};

/// Which derivatives static_torques_into computes besides tau.
struct StaticParts {
  bool d_q = false;
  int d_L_modules = 0;  ///< the chain's number of modules for d_L; 0: no d_L
};

/// tau at q, and the parts asked for, into out (its storage reused: no
/// allocation once sized). q: num_joints.
void static_torques_into(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity,
                         StaticParts parts, StaticTorques& out);

/// The static torque of every joint at q.
Eigen::VectorXd static_torques(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity);
/// Their derivatives in q: entry (j, k) is d tau_j / d q_k (analytic).
Eigen::MatrixXd static_torque_jacobian(const RobotModel& robot, const Eigen::VectorXd& q,
                                       const Eigen::Vector3d& gravity);
/// Their derivatives in the chain's lengths: entry (j, m) is d tau_j / d L_m
/// (analytic: the bodies' frames, shapes and masses as the lengths move
/// them, the robot rebuilt at each L). num_modules: the chain's.
Eigen::MatrixXd static_torque_length_jacobian(const RobotModel& robot, int num_modules, const Eigen::VectorXd& q,
                                              const Eigen::Vector3d& gravity);

}  // namespace rdopt::model
