#include "rdopt/solver/inner/clearances.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "rdopt/solver/inner/solid_distances.hpp"
#include "rdopt/solver/inner/torque_limits.hpp"

namespace rdopt::solver {

namespace {

using Shape = model::Obstacle::Shape;

// The bodies' poses at q with, per body, its frame origin's derivative in
// the chain's module lengths (3 x modules).
struct BodyState {
  std::vector<Eigen::Isometry3d> X;
  std::vector<Eigen::Matrix3Xd> dO_dL;
};

BodyState body_state(const model::RobotModel& robot, const Eigen::VectorXd& q, int modules, bool lengths) {
  BodyState s;
  s.X = robot.body_poses(q);
  if (!lengths) return s;
  s.dO_dL.assign(robot.bodies.size(), Eigen::Matrix3Xd::Zero(3, modules));
  for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
    const model::RobotBody& body = robot.bodies[b];
    if (body.parent < 0) continue;
    s.dO_dL[b] = s.dO_dL[body.parent];
    if (body.origin_module >= 0) s.dO_dL[b].col(body.origin_module) += s.X[body.parent].linear() * body.d_origin;
  }
  return s;
}

// d p / d q of a point p moving with body b (3 x num_joints).
Eigen::Matrix3Xd point_jacobian(const model::RobotModel& robot, const BodyState& s, int b, const Eigen::Vector3d& p,
                                int num_joints) {
  Eigen::Matrix3Xd J = Eigen::Matrix3Xd::Zero(3, num_joints);
  for (int k = b; k >= 0; k = robot.bodies[k].parent) {
    const model::RobotBody& body = robot.bodies[k];
    if (body.joint == model::RobotBody::Joint::kFixed) continue;
    const Eigen::Vector3d axis = s.X[k].linear() * body.axis;
    J.col(body.q_index) =
        body.joint == model::RobotBody::Joint::kRevolute ? Eigen::Vector3d(axis.cross(p - s.X[k].translation())) : axis;
  }
  return J;
}

// A link's segment at its body's pose X: all of it, or the part obstacles
// must clear.
WorldSegment segment_of(const model::LinkCapsule& c, const Eigen::Isometry3d& X, bool whole) {
  return {X.translation(), X * ((whole ? 1.0 : c.obstacle_part) * c.end), c.radius};
}

}  // namespace

std::shared_ptr<const ObstacleGeometry> obstacle_geometry(const model::Workcell& workcell) {
  auto g = std::make_shared<ObstacleGeometry>();
  for (const model::Obstacle& o : workcell.obstacles) {
    for (ObstacleShape& part : shapes_of(o)) g->shapes.push_back(std::move(part));
  }
  return g;
}

std::vector<std::string> obstacles_at(const model::Workcell& workcell, const Eigen::Vector3d& p) {
  std::vector<std::string> out;
  for (const model::Obstacle& o : workcell.obstacles) {
    const std::vector<ObstacleShape> parts = shapes_of(o);
    if (std::any_of(parts.begin(), parts.end(), [&](const ObstacleShape& s) { return holds_point(s, p); }))
      out.push_back(o.name);
  }
  return out;
}

std::optional<Clearances> Clearances::of(const problems::Problem& problem, const model::Chain& chain,
                                         std::vector<int> run_length, std::shared_ptr<const ObstacleGeometry> geometry,
                                         const std::optional<std::vector<int>>& pairs) {
  const model::Workcell& cell = problem.workcell;
  if (cell.empty()) return std::nullopt;
  Clearances c;
  c.robot_ = model::robot_model(chain, problem.robot_options());
  c.geometry_ = geometry ? std::move(geometry) : obstacle_geometry(cell);
  c.clearance_ = cell.clearance;
  c.run_length_ =
      run_length.empty() ? std::vector<int>(static_cast<std::size_t>(chain.num_modules()), 1) : std::move(run_length);
  c.capsules_ = model::link_capsules(c.robot_, cell.tool_contact);
  const int n = static_cast<int>(c.capsules_.size());
  for (int i = 0; i < n; ++i) {
    for (int o = 0; o < static_cast<int>(c.geometry_->shapes.size()); ++o) c.pairs_.push_back({i, o, false});
  }
  if (cell.self_collision) {
    for (int i = 0; i < n; ++i) {
      for (int j = i + 1; j < n; ++j) {
        if (!model::neighbour_links(c.robot_, c.capsules_, i, j)) c.pairs_.push_back({i, j, true});
      }
    }
  }
  if (pairs) {
    std::vector<Pair> kept;
    for (int k : *pairs) kept.push_back(c.pairs_[static_cast<std::size_t>(k)]);
    c.pairs_ = std::move(kept);
  }
  return c;
}

void Clearances::evaluate(const Eigen::VectorXd& q, Eigen::VectorXd& g, Eigen::MatrixXd* d_q,
                          Eigen::MatrixXd* d_L) const {
  const int modules = std::accumulate(run_length_.begin(), run_length_.end(), 0);
  const BodyState s = body_state(robot_, q, modules, d_L != nullptr);
  std::vector<WorldSegment> whole, cleared;  // for links, for obstacles
  for (const model::LinkCapsule& c : capsules_) {
    whole.push_back(segment_of(c, s.X[c.body], true));
    cleared.push_back(segment_of(c, s.X[c.body], false));
  }
  const double cap = kClearanceMargin;
  g = Eigen::VectorXd::Constant(size(), cap / kClearanceUnit);
  if (d_q != nullptr) d_q->setZero(size(), q.size());
  Eigen::MatrixXd dL_modules;
  if (d_L != nullptr) dL_modules.setZero(size(), modules);

  // The row k of the derivatives from those of the distance in the ends of
  // a capsule's segment w. Its far end moves with its module's length as the
  // whole segment's does (a cut is a fixed length from E).
  const auto add_end_terms = [&](int k, int capsule, const WorldSegment& w, const Eigen::Vector3d& gA,
                                 const Eigen::Vector3d& gB) {
    const model::LinkCapsule& c = capsules_[static_cast<std::size_t>(capsule)];
    if (d_q != nullptr) {
      d_q->row(k) += (gA.transpose() * point_jacobian(robot_, s, c.body, w.A, static_cast<int>(q.size())) +
                      gB.transpose() * point_jacobian(robot_, s, c.body, w.B, static_cast<int>(q.size()))) /
                     kClearanceUnit;
    }
    if (d_L != nullptr) {  // both ends move with the body's origin; the far end also with its own module's length
      const model::RobotBody& body = robot_.bodies[c.body];
      Eigen::RowVectorXd row = (gA + gB).transpose() * s.dO_dL[c.body];
      if (body.module >= 0 && body.shape == model::RobotBody::Shape::kCylinder)
        row[body.module] += gB.dot(s.X[c.body].linear() * body.d_segment);
      dL_modules.row(k) += row / kClearanceUnit;
    }
  };

  for (int k = 0; k < size(); ++k) {
    const Pair& p = pairs_[static_cast<std::size_t>(k)];
    const std::size_t i = static_cast<std::size_t>(p.link);
    if (!p.self) {
      if (capsules_[i].obstacle_part <= 0) continue;
      const WorldSegment& a = cleared[i];
      const ObstacleShape& o = geometry_->shapes[static_cast<std::size_t>(p.other)];
      if (distance_bound(a, o) >= clearance_ + cap) continue;
      Eigen::Vector3d gA, gB;
      const double d = obstacle_distance(a, o, gA, gB);
      if (d - clearance_ >= cap) continue;
      g[k] = (d - clearance_) / kClearanceUnit;
      add_end_terms(k, p.link, a, gA, gB);
    } else {
      const WorldSegment &a = whole[i], &b = whole[static_cast<std::size_t>(p.other)];
      if ((a.centre() - b.centre()).norm() - a.bound() - b.bound() >= clearance_ + cap) continue;
      Eigen::Vector3d e[4];
      const double d = link_distance(a, b, e);
      if (d - clearance_ >= cap) continue;
      g[k] = (d - clearance_) / kClearanceUnit;
      add_end_terms(k, p.link, a, e[0], e[1]);
      add_end_terms(k, p.other, b, e[2], e[3]);
    }
  }
  if (d_L == nullptr) return;
  // A run's length moves each of its modules by 1 / run_length.
  d_L->setZero(size(), static_cast<Eigen::Index>(run_length_.size()));
  int m = 0;
  for (std::size_t r = 0; r < run_length_.size(); ++r) {
    for (int k = 0; k < run_length_[r]; ++k, ++m)
      d_L->col(static_cast<Eigen::Index>(r)) += dL_modules.col(m) / run_length_[r];
  }
}

Eigen::VectorXd Clearances::gaps(const Eigen::VectorXd& q) const {
  Eigen::VectorXd g;
  evaluate(q, g, nullptr, nullptr);
  return g;
}

double Clearances::violation(const Eigen::VectorXd& q) const {
  const Eigen::VectorXd g = gaps(q);
  return size() == 0 ? 0.0 : std::max(0.0, -g.minCoeff());
}

ClosestPair Clearances::closest(const Eigen::VectorXd& q) const {
  const std::vector<Eigen::Isometry3d> X = robot_.body_poses(q);
  ClosestPair best{std::numeric_limits<double>::infinity(), "", ""};
  for (const Pair& p : pairs_) {
    const model::LinkCapsule& c = capsules_[static_cast<std::size_t>(p.link)];
    if (!p.self && c.obstacle_part <= 0) continue;
    const WorldSegment a = segment_of(c, X[c.body], p.self);
    Eigen::Vector3d gA, gB, e[4];
    double d;
    std::string other;
    if (p.self) {
      const model::LinkCapsule& c2 = capsules_[static_cast<std::size_t>(p.other)];
      d = link_distance(a, segment_of(c2, X[c2.body], true), e);
      other = robot_.bodies[c2.body].name;
    } else {
      const ObstacleShape& o = geometry_->shapes[static_cast<std::size_t>(p.other)];
      d = obstacle_distance(a, o, gA, gB);
      other = o.name;
    }
    if (d < best.distance) best = {d, robot_.bodies[c.body].name, other};
  }
  return best;
}

std::optional<Clearances> ClearanceModel::at(const std::vector<double>& L) const {
  if (problem == nullptr || problem->workcell.empty()) return std::nullopt;
  return Clearances::of(*problem, problem->make_chain(design_at(*problem, types, run_length, L)), run_length, geometry,
                        pairs);
}

std::vector<int> ClearanceModel::near_pairs(const std::vector<double>& L, const std::vector<Eigen::VectorXd>& q,
                                            double below) const {
  ClearanceModel all = *this;
  all.pairs.reset();
  const std::optional<Clearances> c = all.at(L);
  if (!c) return {};
  std::vector<char> near(static_cast<std::size_t>(c->size()), 0);
  for (const Eigen::VectorXd& qt : q) {
    const Eigen::VectorXd g = c->gaps(qt);
    for (int k = 0; k < g.size(); ++k) near[static_cast<std::size_t>(k)] |= g[k] < below;
  }
  std::vector<int> out;
  for (std::size_t k = 0; k < near.size(); ++k) {
    if (near[k]) out.push_back(static_cast<int>(k));
  }
  return out;
}

int ClearanceModel::size() const {
  if (problem == nullptr || problem->workcell.empty()) return 0;
  std::vector<double> L;
  for (std::size_t r = 0; r < run_length.size(); ++r) {
    const model::Interval b =
        (*problem->catalog)[types[std::accumulate(run_length.begin(), run_length.begin() + r, 0)]].length;
    L.push_back(run_length[r] * b.lower);
  }
  return at(L)->size();
}

}  // namespace rdopt::solver
