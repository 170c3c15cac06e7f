#include "rdopt/model/kinematics.hpp"

#include <cmath>
#include <stdexcept>

namespace rdopt::model {

namespace {

// R <- R * Rx(q), R * Ry(q), R * Rz(q), given c = cos q and s = sin q. Only the
// two columns that change are touched.
inline void rotate_x(Eigen::Matrix3d& R, double c, double s) {
  const Eigen::Vector3d c1 = R.col(1), c2 = R.col(2);
  R.col(1) = c * c1 + s * c2;
  R.col(2) = c * c2 - s * c1;
}
inline void rotate_y(Eigen::Matrix3d& R, double c, double s) {
  const Eigen::Vector3d c0 = R.col(0), c2 = R.col(2);
  R.col(0) = c * c0 - s * c2;
  R.col(2) = s * c0 + c * c2;
}
inline void rotate_z(Eigen::Matrix3d& R, double c, double s) {
  const Eigen::Vector3d c0 = R.col(0), c1 = R.col(1);
  R.col(0) = c * c0 + s * c1;
  R.col(1) = c * c1 - s * c0;
}

// A vector of a module's steps (offset, prismatic axis) in frame R: x and y
// along the frame's, z along the link axis s*z.
inline Eigen::Vector3d link_vector(const Eigen::Matrix3d& R, const Eigen::Vector3d& v, double sgn) {
  return R * Eigen::Vector3d(v.x(), v.y(), sgn * v.z());
}

// A prismatic joint along the link axis (+z), which a translate step right
// before it joins: S is T(L + q).
inline bool slides_along_link(const Step& s) { return s.kind == Step::Kind::kPrismatic && s.aligned_axis() == 2; }

// R <- R * Rot(axis of the step, q); k the step's aligned axis (-1: any axis).
inline void turn(Eigen::Matrix3d& R, const Step& step, int k, double q) {
  const double c = std::cos(q), s = std::sin(q);
  if (k == 0) {
    rotate_x(R, c, s);
  } else if (k == 1) {
    rotate_y(R, c, s);
  } else if (k == 2) {
    rotate_z(R, c, s);
  } else {
    R = R * Eigen::AngleAxisd(q, step.vector).toRotationMatrix();
  }
}

// Revolute joint about the step's axis at the current frame.
template <bool kJacobian>
inline void revolute(Eigen::Matrix3d& R, const Eigen::Vector3d& p, const Step& step, double q, int j,
                     KinematicsData& d) {
  const int k = step.aligned_axis();
  if constexpr (kJacobian) {
    d.axis_W.col(j) = k >= 0 ? Eigen::Vector3d(R.col(k)) : Eigen::Vector3d(R * step.vector);
    d.point_W.col(j) = p;
  }
  turn(R, step, k, q);
}

// World frame of (R, p).
Eigen::Isometry3d frame_of(const Eigen::Matrix3d& R, const Eigen::Vector3d& p) {
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

// One module's steps from frame (R, p); j is its first joint variable.
// dp/dL of the module is the sum of f * (link axis) over its translate steps.
// `joint`, if given, gets module_frames' joint frame (its last joint's).
template <bool kJacobian>
void module_kinematics(const ModuleSpec& spec, double sgn, double l, const double* q, int j, int m, Eigen::Matrix3d& R,
                       Eigen::Vector3d& p, KinematicsData& d, Eigen::Isometry3d* joint = nullptr) {
  bool moved_by_L = false;
  const auto add_dL = [&](const Eigen::Vector3d& v) {
    if constexpr (kJacobian) {
      if (moved_by_L) {
        d.dp_WE_dL.col(m) += v;
      } else {
        d.dp_WE_dL.col(m) = v;
      }
    }
    moved_by_L = true;
  };
  const auto& steps = spec.steps;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    const Step& s = steps[i];
    switch (s.kind) {
      case Step::Kind::kTranslate: {
        const Eigen::Vector3d z = sgn * R.col(2);
        if (i + 1 < steps.size() && slides_along_link(steps[i + 1])) {
          if constexpr (kJacobian) {
            d.axis_W.col(j) = z;
            d.point_W.col(j) = p + (s.fraction * l) * z;
          }
          add_dL(s.fraction * z);
          if (joint) *joint = frame_of(R, p + (s.fraction * l) * z);
          p += (s.fraction * l + q[j]) * z;
          ++j, ++i;
          break;
        }
        p += (s.fraction * l) * z;
        add_dL(s.fraction * z);
        break;
      }
      case Step::Kind::kOffset:
        p += link_vector(R, s.vector, sgn);
        break;
      case Step::Kind::kRotate:
        R = R * s.rotation;
        break;
      case Step::Kind::kRevolute:
        revolute<kJacobian>(R, p, s, q[j], j, d);
        if (joint) *joint = frame_of(R, p);
        ++j;
        break;
      case Step::Kind::kPrismatic: {
        const Eigen::Vector3d a = link_vector(R, s.vector, sgn);
        if constexpr (kJacobian) {
          d.axis_W.col(j) = a;
          d.point_W.col(j) = p;
        }
        if (joint) *joint = frame_of(R, p);
        p += q[j] * a;
        ++j;
        break;
      }
    }
  }
  if constexpr (kJacobian) {
    if (!moved_by_L) d.dp_WE_dL.col(m).setZero();
  }
}

template <bool kJacobian>
void chain_kinematics(const Chain& chain, const double* L, const double* q, KinematicsData& d) {
  const double sgn = chain.sign();
  Eigen::Matrix3d R = chain.X_WB().linear();
  Eigen::Vector3d p = chain.X_WB().translation();
  const int n = chain.num_modules();
  int j = 0;
  for (int m = 0; m < n; ++m) {
    const ModuleSpec& spec = chain.module(m);
    module_kinematics<kJacobian>(spec, sgn, L[m], q, j, m, R, p, d);
    j += spec.dof();
  }
  d.R_WE = R;
  d.p_WE = p;
  if constexpr (kJacobian) {
    for (int k = 0; k < chain.num_joints(); ++k) {
      const Eigen::Vector3d a = d.axis_W.col(k);
      if (chain.is_prismatic(k)) {
        d.J_WE.col(k).head<3>() = a;
        d.J_WE.col(k).tail<3>().setZero();
      } else {
        d.J_WE.col(k).head<3>() = a.cross(p - d.point_W.col(k));
        d.J_WE.col(k).tail<3>() = a;
      }
    }
  }
}

void check_sizes(const Chain& chain, std::span<const double> lengths, const Eigen::Ref<const Eigen::VectorXd>& q,
                 const KinematicsData& d) {
  if (static_cast<int>(lengths.size()) != chain.num_modules() || q.size() != chain.num_joints() ||
      d.J_WE.cols() != chain.num_joints() || d.dp_WE_dL.cols() != chain.num_modules()) {
    throw std::invalid_argument("kinematics: sizes of lengths, q or workspace do not match the chain");
  }
}

// g(x) = asin(x/2) / (x/2) and g'(x) / x, for the chord x = |a_T - a_E| in [0, 2]
// (a series below x = 2e-4; g' grows without bound at x = 2, antipodal axes).
void axis_scale(double x, double& g, double& dg_over_x) {
  const double u = std::min(0.5 * x, 1.0);
  if (u < 1e-4) {
    g = 1.0 + u * u / 6.0;
    dg_over_x = 1.0 / 12.0 + 3.0 * u * u / 80.0;
    return;
  }
  const double as = std::asin(u);
  g = as / u;
  dg_over_x = 0.5 * (u / std::sqrt(std::max(1.0 - u * u, 1e-24)) - as) / (u * u) / x;
}

// The error of the target at the FK in d (derivatives: rotation part of de_dq
// from J_WE, de_dL from dp_WE_dL).
template <bool kDerivatives>
void target_error_into(const Target& target, double sgn, KinematicsData& d) {
  const double w = target.angle_weight;
  d.e.head<3>() = target.X_WT.translation() - d.p_WE;
  if constexpr (kDerivatives) {
    d.de_dq.topRows<3>() = -d.J_WE.topRows<3>();
    d.de_dL.topRows<3>() = -d.dp_WE_dL;
    d.de_dL.bottomRows<3>().setZero();
  }
  switch (target.kind) {
    case TargetKind::kPose: {
      // de_rot/dq = -Jr^-1(r) J_w with Jr^-1 = (1 - c th^2) I + 1/2 [r]x + c r r^T.
      const Eigen::Vector3d r = log_so3(target.X_WT.linear() * d.R_WE.transpose());
      d.e.tail<3>() = w == 1.0 ? r : Eigen::Vector3d(w * r);
      if constexpr (kDerivatives) {
        const Eigen::Matrix3d Jr_inv =
            w == 1.0 ? so3_right_jacobian_inverse(r) : Eigen::Matrix3d(w * so3_right_jacobian_inverse(r));
        d.de_dq.bottomRows<3>().noalias() = -Jr_inv * d.J_WE.bottomRows<3>();
      }
      break;
    }
    case TargetKind::kPosition:
      d.e.tail<3>().setZero();
      if constexpr (kDerivatives) d.de_dq.bottomRows<3>().setZero();
      break;
    case TargetKind::kAxis: {
      const Eigen::Vector3d a = sgn * d.R_WE.col(2);
      const Eigen::Vector3d c = target.axis - a;
      double g, dg_over_x;
      axis_scale(c.norm(), g, dg_over_x);
      d.e.tail<3>() = (w * g) * c;
      if constexpr (kDerivatives) {
        // dc/dq = -da/dq = -(w_j x a) = [a]x J_w.
        Eigen::Matrix3d ax;
        ax << 0, -a.z(), a.y(), a.z(), 0, -a.x(), -a.y(), a.x(), 0;
        const Eigen::Matrix3d de_dc = w * (g * Eigen::Matrix3d::Identity() + dg_over_x * c * c.transpose());
        d.de_dq.bottomRows<3>().noalias() = (de_dc * ax) * d.J_WE.bottomRows<3>();
      }
      break;
    }
  }
}

}  // namespace

KinematicsData::KinematicsData(const Chain& chain)
    : R_WE(Eigen::Matrix3d::Identity()),
      p_WE(Eigen::Vector3d::Zero()),
      J_WE(Matrix6Xd::Zero(6, chain.num_joints())),
      dp_WE_dL(Eigen::Matrix3Xd::Zero(3, chain.num_modules())),
      axis_W(Eigen::Matrix3Xd::Zero(3, chain.num_joints())),
      point_W(Eigen::Matrix3Xd::Zero(3, chain.num_joints())),
      e(Vector6d::Zero()),
      de_dq(Matrix6Xd::Zero(6, chain.num_joints())),
      de_dL(Matrix6Xd::Zero(6, chain.num_modules())) {}

void forward_kinematics(const Chain& chain, std::span<const double> lengths, const Eigen::Ref<const Eigen::VectorXd>& q,
                        KinematicsData& data) {
  check_sizes(chain, lengths, q, data);
  chain_kinematics<false>(chain, lengths.data(), q.data(), data);
}
void forward_kinematics(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data) {
  forward_kinematics(chain, chain.lengths(), q, data);
}

void compute_jacobians(const Chain& chain, std::span<const double> lengths, const Eigen::Ref<const Eigen::VectorXd>& q,
                       KinematicsData& data) {
  check_sizes(chain, lengths, q, data);
  chain_kinematics<true>(chain, lengths.data(), q.data(), data);
}
void compute_jacobians(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, KinematicsData& data) {
  compute_jacobians(chain, chain.lengths(), q, data);
}

void compute_pose_error(const Chain& chain, std::span<const double> lengths, const Eigen::Ref<const Eigen::VectorXd>& q,
                        const Target& target, KinematicsData& data) {
  forward_kinematics(chain, lengths, q, data);
  target_error_into<false>(target, chain.sign(), data);
}
void compute_pose_error(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q, const Target& target,
                        KinematicsData& data) {
  compute_pose_error(chain, chain.lengths(), q, target, data);
}

void compute_pose_error_derivatives(const Chain& chain, std::span<const double> lengths,
                                    const Eigen::Ref<const Eigen::VectorXd>& q, const Target& target,
                                    KinematicsData& data) {
  compute_jacobians(chain, lengths, q, data);
  target_error_into<true>(target, chain.sign(), data);
}
void compute_pose_error_derivatives(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q,
                                    const Target& target, KinematicsData& data) {
  compute_pose_error_derivatives(chain, chain.lengths(), q, target, data);
}

Eigen::Isometry3d end_effector_pose(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  KinematicsData d(chain);
  forward_kinematics(chain, q, d);
  Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
  X.linear() = d.R_WE;
  X.translation() = d.p_WE;
  return X;
}

Vector6d pose_error(const Eigen::Isometry3d& X_WT, const Eigen::Matrix3d& R_WE, const Eigen::Vector3d& p_WE) {
  Vector6d e;
  e.head<3>() = X_WT.translation() - p_WE;
  e.tail<3>() = log_so3(X_WT.linear() * R_WE.transpose());
  return e;
}

PoseErrorNorms norms(const Vector6d& e, double angle_weight) {
  const double angle = e.tail<3>().norm();
  return {e.head<3>().norm(), angle_weight == 1.0 ? angle : angle / angle_weight, e.norm()};
}

Eigen::Vector3d log_so3(const Eigen::Matrix3d& R) {
  // Through the unit quaternion (Eigen uses Shepperd's method, stable at every
  // angle): theta = 2 atan2(|v|, |w|), axis v/|v| with the sign of w.
  const Eigen::Quaterniond quat(R);
  double w = quat.w();
  Eigen::Vector3d v = quat.vec();
  if (w < 0) {
    w = -w;
    v = -v;
  }
  const double sin_half = v.norm();
  if (sin_half < 1e-12) return 2.0 * v / w;  // theta/sin(theta/2) -> 2 as theta -> 0
  const double theta = 2.0 * std::atan2(sin_half, w);
  return (theta / sin_half) * v;
}

Eigen::Matrix3d so3_right_jacobian_inverse(const Eigen::Vector3d& r) {
  // Jr^-1 = I + 1/2 [r]x + c [r]x^2 with c = (1 - (th/2) cot(th/2)) / th^2;
  // [r]x^2 = r r^T - th^2 I. cot(th/2) stays finite up to th = pi.
  const double th2 = r.squaredNorm();
  double c;
  if (th2 < 1e-8) {
    c = 1.0 / 12.0 + th2 / 720.0;
  } else {
    const double th = std::sqrt(th2);
    const double half = 0.5 * th;
    c = (1.0 - half * std::cos(half) / std::sin(half)) / th2;
  }
  Eigen::Matrix3d K;
  K << 0, -r.z(), r.y(), r.z(), 0, -r.x(), -r.y(), r.x(), 0;
  Eigen::Matrix3d J = (1.0 - c * th2) * Eigen::Matrix3d::Identity() + 0.5 * K;
  J.noalias() += c * r * r.transpose();
  return J;
}

std::vector<ModuleFrames> module_frames(const Chain& chain, const Eigen::Ref<const Eigen::VectorXd>& q) {
  if (q.size() != chain.num_joints()) {
    throw std::invalid_argument("module_frames: q has " + std::to_string(q.size()) + " entries, the chain has " +
                                std::to_string(chain.num_joints()) + " joints");
  }
  // The forward kinematics' own walk, module by module, keeping its frames.
  KinematicsData unused(chain);
  Eigen::Matrix3d R = chain.X_WB().linear();
  Eigen::Vector3d p = chain.X_WB().translation();
  std::vector<ModuleFrames> out;
  out.reserve(chain.num_modules());
  for (int m = 0, j = 0; m < chain.num_modules(); j += chain.module(m).dof(), ++m) {
    ModuleFrames f;
    f.proximal = frame_of(R, p);
    module_kinematics<false>(chain.module(m), chain.sign(), chain.lengths()[m], q.data(), j, m, R, p, unused, &f.joint);
    f.distal = frame_of(R, p);
    if (chain.module(m).dof() == 0) f.joint = frame_of(R, 0.5 * (f.proximal.translation() + p));
    out.push_back(f);
  }
  return out;
}

}  // namespace rdopt::model
