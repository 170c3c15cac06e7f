#include "rdopt/model/statics.hpp"

#include <cmath>
#include <vector>

namespace rdopt::model {

namespace {

// One thread's storage for a walk: the bodies' world frames (R_b, p_b) and
// per joint at q its world axis a, whether it turns, and what it carries:
// the distal mass M and r = sum m_b (c_b - p) over the bodies distal of it
// (its own body included; p its frame's origin, on its axis), walking from
// the tip.
struct Walk {
  std::vector<Eigen::Matrix3d> R;
  std::vector<Eigen::Vector3d> p, dX;
  std::vector<Eigen::Vector3d> a, r;
  std::vector<double> M;
  std::vector<char> revolute;
};

Walk& walk_storage(std::size_t bodies, std::size_t joints) {
  thread_local Walk w;
  w.R.resize(bodies);
  w.p.resize(bodies);
  w.dX.resize(bodies);
  w.a.resize(joints);
  w.r.resize(joints);
  w.M.resize(joints);
  w.revolute.resize(joints);
  return w;
}

// R <- R * Rot(a, angle), a a unit vector: about a frame axis (+-x, y, z,
// as the catalog's joints mostly are) two columns turn; else Rodrigues.
void turn(Eigen::Matrix3d& R, const Eigen::Vector3d& a, double angle) {
  const double c = std::cos(angle), s = std::sin(angle);
  for (int k = 0; k < 3; ++k) {
    if (std::abs(a[k]) != 1.0) continue;
    const int u = (k + 1) % 3, v = (k + 2) % 3;  // Rot about +-e_k turns e_u towards +-e_v
    const double sk = a[k] * s;
    const Eigen::Vector3d cu = R.col(u), cv = R.col(v);
    R.col(u) = c * cu + sk * cv;
    R.col(v) = c * cv - sk * cu;
    return;
  }
  Eigen::Matrix3d K;
  K << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
  R = (R * (c * Eigen::Matrix3d::Identity() + s * K + (1 - c) * a * a.transpose())).eval();
}

bool is_identity(const Eigen::Ref<const Eigen::Matrix3d>& M) {
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c)
      if (M(r, c) != (r == c ? 1.0 : 0.0)) return false;
  return true;
}

// The bodies' world frames at q (RobotModel::body_poses), into w.R and w.p.
void frames(const RobotModel& robot, const Eigen::VectorXd& q, Walk& w) {
  for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
    const RobotBody& body = robot.bodies[b];
    if (body.parent < 0) {
      w.R[b] = body.X_PB.linear();
      w.p[b] = body.X_PB.translation();
    } else {
      const auto k = static_cast<std::size_t>(body.parent);
      // Most bodies sit on their parent unturned (links along a module).
      const bool unturned = is_identity(body.X_PB.linear());
      w.R[b] = unturned ? w.R[k] : Eigen::Matrix3d(w.R[k] * body.X_PB.linear());
      w.p[b] = w.p[k] + w.R[k] * body.X_PB.translation();
    }
    if (body.joint == RobotBody::Joint::kRevolute) turn(w.R[b], body.axis, q[body.q_index]);
    if (body.joint == RobotBody::Joint::kPrismatic) w.p[b] += w.R[b] * (q[body.q_index] * body.axis);
  }
}

Eigen::Vector3d centre(const RobotBody& body, const Walk& w, std::size_t b) { return w.p[b] + w.R[b] * body.com(); }

// The joints' statics from the tip (w.a, w.r, w.M, w.revolute).
void joint_statics(const RobotModel& robot, Walk& w) {
  double mass = 0.0;
  Eigen::Vector3d moment = Eigen::Vector3d::Zero();  // sum of m_b c_b
  for (std::size_t b = robot.bodies.size(); b-- > 0;) {
    const RobotBody& body = robot.bodies[b];
    mass += body.mass;
    moment += body.mass * centre(body, w, b);
    if (body.joint == RobotBody::Joint::kFixed) continue;
    const auto j = static_cast<std::size_t>(body.q_index);
    w.a[j] = w.R[b] * body.axis;
    w.r[j] = moment - mass * w.p[b];
    w.M[j] = mass;
    w.revolute[j] = body.joint == RobotBody::Joint::kRevolute;
  }
}

// d tau_j / d q_k. Joint k at or before j turns (revolute) everything distal
// of it rigidly about a_k: a_j' = a_k x a_j and r_j' = a_k x r_j (a slide
// moves it without turning: no change). Joint k after j moves only what it
// carries: r_j' = a_k x r_k (revolute) or M_k a_k (prismatic), a_j fixed.
void q_derivatives(const Walk& w, const Eigen::Vector3d& g, Eigen::MatrixXd& J) {
  const std::size_t n = w.a.size();
  J.resize(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(n));
  for (std::size_t j = 0; j < n; ++j) {
    for (std::size_t k = 0; k < n; ++k) {
      Eigen::Vector3d da = Eigen::Vector3d::Zero(), dr = Eigen::Vector3d::Zero();
      if (k <= j && w.revolute[k]) {
        da = w.a[k].cross(w.a[j]);
        dr = w.a[k].cross(w.r[j]);
      } else if (k > j) {
        dr = w.revolute[k] ? Eigen::Vector3d(w.a[k].cross(w.r[k])) : Eigen::Vector3d(w.M[k] * w.a[k]);
      }
      J(static_cast<Eigen::Index>(j), static_cast<Eigen::Index>(k)) =
          w.revolute[j] ? -(da.dot(w.r[j].cross(g)) + w.a[j].dot(dr.cross(g))) : -da.dot(w.M[j] * g);
    }
  }
}

// d tau_j / d L_m. Lengths only translate: a body's frame moves by
// dX_b = dX_parent + R_parent d_origin (its origin's module m), its centre of
// mass by dX_b + R_b f d_segment (f its com_fraction) and its mass by d_mass (its own module m);
// axes do not turn. Then d r_j = sum (dm c + m dc) - dM p_j - M dp_j.
void length_derivatives(const RobotModel& robot, int num_modules, const Eigen::Vector3d& g, Walk& w,
                        Eigen::MatrixXd& J) {
  const std::size_t nb = robot.bodies.size();
  J.setZero(static_cast<Eigen::Index>(w.a.size()), num_modules);
  for (int m = 0; m < num_modules; ++m) {
    for (std::size_t b = 0; b < nb; ++b) {
      const RobotBody& body = robot.bodies[b];
      w.dX[b] = body.parent < 0 ? Eigen::Vector3d::Zero() : w.dX[body.parent];
      if (body.origin_module == m) w.dX[b] += w.R[body.parent] * body.d_origin;
    }
    double mass = 0.0, d_mass = 0.0;
    Eigen::Vector3d d_moment = Eigen::Vector3d::Zero();
    for (std::size_t b = nb; b-- > 0;) {
      const RobotBody& body = robot.bodies[b];
      const bool own = body.module == m;
      Eigen::Vector3d dc = w.dX[b];
      if (own && body.shape == RobotBody::Shape::kCylinder) dc += w.R[b] * (body.com_fraction * body.d_segment);
      mass += body.mass;
      d_mass += own ? body.d_mass : 0.0;
      d_moment += (own ? body.d_mass : 0.0) * centre(body, w, b) + body.mass * dc;
      if (body.joint == RobotBody::Joint::kFixed) continue;
      const Eigen::Vector3d a = w.R[b] * body.axis;
      const Eigen::Vector3d dr = d_moment - d_mass * w.p[b] - mass * w.dX[b];
      J(body.q_index, m) = body.joint == RobotBody::Joint::kRevolute ? -a.dot(dr.cross(g)) : -a.dot(d_mass * g);
    }
  }
}

}  // namespace

void static_torques_into(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity,
                         StaticParts parts, StaticTorques& out) {
  Walk& w = walk_storage(robot.bodies.size(), static_cast<std::size_t>(q.size()));
  frames(robot, q, w);
  joint_statics(robot, w);
  out.tau.resize(q.size());
  for (std::size_t j = 0; j < w.a.size(); ++j) {
    out.tau[static_cast<Eigen::Index>(j)] =
        w.revolute[j] ? -w.a[j].dot(w.r[j].cross(gravity)) : -w.a[j].dot(w.M[j] * gravity);
  }
  if (parts.d_q) q_derivatives(w, gravity, out.d_q);
  if (parts.d_L_modules > 0) length_derivatives(robot, parts.d_L_modules, gravity, w, out.d_L);
}

Eigen::VectorXd static_torques(const RobotModel& robot, const Eigen::VectorXd& q, const Eigen::Vector3d& gravity) {
  StaticTorques s;
  static_torques_into(robot, q, gravity, {}, s);
  return s.tau;
}

Eigen::MatrixXd static_torque_jacobian(const RobotModel& robot, const Eigen::VectorXd& q,
                                       const Eigen::Vector3d& gravity) {
  StaticTorques s;
  static_torques_into(robot, q, gravity, {.d_q = true}, s);
  return s.d_q;
}

Eigen::MatrixXd static_torque_length_jacobian(const RobotModel& robot, int num_modules, const Eigen::VectorXd& q,
                                              const Eigen::Vector3d& gravity) {
  StaticTorques s;
  static_torques_into(robot, q, gravity, {.d_L_modules = num_modules}, s);
  if (num_modules == 0) s.d_L.resize(q.size(), 0);
  return s.d_L;
}

}  // namespace rdopt::model
