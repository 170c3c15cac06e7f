#include "rdopt/model/robot_model.hpp"

#include <cmath>
#include <iterator>
#include <stdexcept>

namespace rdopt::model {

void RobotOptions::validate() const {
  const auto positive = [](double x, const char* what) {
    if (!(std::isfinite(x) && x > 0)) throw std::invalid_argument(std::string(what) + " must be positive");
  };
  positive(link_radius, "link radius");
  positive(density, "density");
  positive(joint_effort, "joint effort");
  positive(joint_velocity, "joint velocity");
  if (payload && !(std::isfinite(payload->mass) && payload->mass >= 0 && payload->offset.allFinite()))
    throw std::invalid_argument("a payload's mass must be finite and non-negative, its offset finite");
}

Eigen::Matrix3d RobotBody::principal_axes() const {
  if (shape != Shape::kCylinder || (segment.x() == 0 && segment.y() == 0)) return Eigen::Matrix3d::Identity();
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), segment).toRotationMatrix();
}

Eigen::Vector3d RobotBody::principal_inertia() const {
  const double r2 = radius * radius;
  switch (shape) {
    case Shape::kCylinder: {
      const double h = segment.norm();
      const double side = mass * (3 * r2 + h * h) / 12.0;
      return {side, side, mass * r2 / 2.0};
    }
    case Shape::kSphere:
      return Eigen::Vector3d::Constant(0.4 * mass * r2);
    case Shape::kNone:
      break;
  }
  return Eigen::Vector3d::Zero();
}

int RobotModel::find(const std::string& name) const {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    if (bodies[b].name == name) return static_cast<int>(b);
  }
  return -1;
}

std::vector<Eigen::Isometry3d> RobotModel::body_poses(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> X(bodies.size(), Eigen::Isometry3d::Identity());
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    const RobotBody& body = bodies[b];
    Eigen::Isometry3d X_WB = body.parent < 0 ? Eigen::Isometry3d::Identity() : X[body.parent] * body.X_PB;
    if (body.joint == RobotBody::Joint::kRevolute) X_WB = X_WB * Eigen::AngleAxisd(q[body.q_index], body.axis);
    if (body.joint == RobotBody::Joint::kPrismatic) X_WB = X_WB * Eigen::Translation3d(q[body.q_index] * body.axis);
    X[b] = X_WB;
  }
  return X;
}

namespace {

class Builder {
 public:
  Builder(const Chain& chain, const RobotOptions& o) : chain_(chain), o_(o), s_(chain.sign()) {}

  RobotModel build() {
    add_body("base_link", "", RobotBody::Joint::kFixed, Eigen::Isometry3d::Identity(), -1);
    Segment origin{chain_.X_WB().linear(), chain_.X_WB().translation()};
    int origin_module = -1;
    std::string joint_name = "root_joint";
    for (int m = 0; m < chain_.num_modules(); ++m) {
      const std::string i = "m" + std::to_string(m + 1);
      origin = module_bodies(m, i, origin, origin_module, joint_name);
      origin_module = m;
      joint_name = i + "_to_m" + std::to_string(m + 2);
    }
    moved_by(add_body("ee_link", "ee_joint", RobotBody::Joint::kFixed, origin.isometry(), -1), origin, origin_module);
    if (o_.payload) {
      Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
      at.translation() = o_.payload->offset;
      RobotBody& b = add_body("payload", "payload_joint", RobotBody::Joint::kFixed, at, -1);
      b.shape = RobotBody::Shape::kSphere;
      b.radius = 0.5 * o_.link_radius;
      b.mass = o_.payload->mass;
      b.material = static_cast<int>(model_.materials.size());
      model_.materials.push_back({"rdopt_payload", "#404040"});
    }
    return std::move(model_);
  }

 private:
  // A link's extent while walking a module's steps: the fixed transform from
  // its frame to the next joint (or the module's distal end), and dp, the
  // derivative of its translation in the module's length.
  struct Segment {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d p = Eigen::Vector3d::Zero();
    Eigen::Vector3d dp = Eigen::Vector3d::Zero();
    Eigen::Isometry3d isometry() const {
      Eigen::Isometry3d X = Eigen::Isometry3d::Identity();
      X.linear() = R;
      X.translation() = p;
      return X;
    }
  };

  // b's origin is `at`, which module `module`'s length moves.
  static void moved_by(RobotBody& b, const Segment& at, int module) {
    b.origin_module = module;
    if (module >= 0) b.d_origin = at.dp;
  }

  RobotBody& add_body(const std::string& name, const std::string& joint_name, RobotBody::Joint joint,
                      const Eigen::Isometry3d& X_PB, int module) {
    RobotBody b;
    b.name = name;
    b.parent = static_cast<int>(model_.bodies.size()) - 1;  // a serial chain: the previous body
    b.joint_name = joint_name;
    b.joint = joint;
    b.X_PB = X_PB;
    b.module = module;
    model_.bodies.push_back(std::move(b));
    return model_.bodies.back();
  }

  // Module m's bodies, the first attached to the previous body by the fixed
  // joint (joint_name, origin; module origin_module's length moves it).
  // Returns the segment from the module's last body to its tip.
  Segment module_bodies(int m, const std::string& i, const Segment& origin, int origin_module,
                        const std::string& joint_name) {
    const ModuleSpec& spec = chain_.module(m);
    const double l = chain_.lengths()[m];
    const int dof = spec.dof();
    const auto joint_of = [&](int k) { return dof == 1 ? i + "_joint" : i + "_joint" + std::to_string(k + 1); };
    const auto link_before = [&](int k) {  // the link before joint k
      if (k == 0) return spec.is_revolute(0) ? i + "_proximal" : i + "_base";
      return dof == 2 ? i + "_cross" : i + "_cross" + std::to_string(k);
    };
    const std::string last = dof == 0 ? i + "_link" : spec.is_revolute(dof - 1) ? i + "_distal" : i + "_slider";
    const std::size_t first_body = model_.bodies.size();
    const int material = material_of(chain_.types()[m]);
    moved_by(add_body(dof == 0 ? last : link_before(0), joint_name, RobotBody::Joint::kFixed, origin.isometry(), m),
             origin, origin_module);
    Segment g;
    int k = 0;
    for (const Step& st : spec.steps) {
      switch (st.kind) {
        case Step::Kind::kTranslate:
          g.p += g.R * Eigen::Vector3d(0, 0, s_ * st.fraction * l);
          g.dp += g.R * Eigen::Vector3d(0, 0, s_ * st.fraction);
          break;
        case Step::Kind::kOffset:
          g.p += g.R * Eigen::Vector3d(st.vector.x(), st.vector.y(), s_ * st.vector.z());
          break;
        case Step::Kind::kRotate:
          g.R = g.R * st.rotation;
          break;
        case Step::Kind::kRevolute:
        case Step::Kind::kPrismatic: {
          shape_link(model_.bodies.back(), g, spec, k, l);
          const bool revolute = st.kind == Step::Kind::kRevolute;
          RobotBody& b =
              add_body(k + 1 == dof ? last : link_before(k + 1), joint_of(k),
                       revolute ? RobotBody::Joint::kRevolute : RobotBody::Joint::kPrismatic, g.isometry(), m);
          moved_by(b, g, m);
          b.axis = revolute ? st.vector : Eigen::Vector3d(st.vector.x(), st.vector.y(), s_ * st.vector.z());
          b.limits = spec.joint_range(k, l);
          b.effort = st.effort.value_or(o_.joint_effort);
          b.q_index = chain_.first_joint(m) + k;
          g = Segment{};
          ++k;
          break;
        }
      }
    }
    shape_link(model_.bodies.back(), g, spec, dof, l);
    spread_mass(spec, l, first_body);
    for (std::size_t k = 0; k < spec.link_com.size(); ++k)
      model_.bodies[first_body + k].com_fraction = spec.link_com[k];
    for (std::size_t b = first_body; b < model_.bodies.size(); ++b) model_.bodies[b].material = material;
    return g;
  }

  // The index of a module type's material, added at its first use.
  int material_of(ModuleType type) {
    const std::string name = "rdopt_" + chain_.catalog()[type].name;
    for (std::size_t i = 0; i < model_.materials.size(); ++i) {
      if (model_.materials[i].name == name) return static_cast<int>(i);
    }
    model_.materials.push_back({name, module_colour(chain_.catalog(), type)});
    return static_cast<int>(model_.materials.size()) - 1;
  }

  // The shape of a link ending at `to` (its frame), with `joints_before` of its
  // module's joints before it: a cylinder to `to`; with no extent, after a
  // prismatic joint the sliding rod (reaching back by the joint's range, hidden
  // at q = 0), after a revolute joint a housing sphere, else none.
  void shape_link(RobotBody& b, const Segment& to, const ModuleSpec& spec, int joints_before, double l) const {
    b.radius = spec.radius.value_or(o_.link_radius);
    if (to.p.norm() > 0) {
      b.shape = RobotBody::Shape::kCylinder;
      b.segment = to.p;
      b.d_segment = to.dp;
    } else if (joints_before > 0 && !spec.is_revolute(joints_before - 1)) {
      const Step& joint = spec.steps[spec.joint_steps()[joints_before - 1]];
      const Eigen::Vector3d a(joint.vector.x(), joint.vector.y(), s_ * joint.vector.z());
      b.shape = RobotBody::Shape::kCylinder;
      b.segment = -spec.joint_range(joints_before - 1, l).upper * a;
      if (joint.proportional) b.d_segment = -joint.range.upper * a;
      b.radius = 0.7 * spec.radius.value_or(o_.link_radius);
    } else if (joints_before > 0) {
      b.shape = RobotBody::Shape::kSphere;
    }
  }

  // The module's mass over its bodies [first, end) in proportion to their
  // length (a housing counts as its diameter), and its derivative in l.
  void spread_mass(const ModuleSpec& spec, double l, std::size_t first) {
    const auto length_of = [](const RobotBody& b) {
      return b.shape == RobotBody::Shape::kCylinder ? b.segment.norm()
             : b.shape == RobotBody::Shape::kSphere ? 2 * b.radius
                                                    : 0.0;
    };
    const auto d_length_of = [](const RobotBody& b) {
      return b.shape == RobotBody::Shape::kCylinder ? b.segment.dot(b.d_segment) / b.segment.norm() : 0.0;
    };
    double total = 0, d_total = 0;
    for (std::size_t b = first; b < model_.bodies.size(); ++b) {
      total += length_of(model_.bodies[b]);
      d_total += d_length_of(model_.bodies[b]);
    }
    const double mass = spec.mass + spec.mass_per_metre * l;
    const bool spread = mass > 0 && total > 0;
    const double density = spread ? mass / total : o_.density;
    for (std::size_t b = first; b < model_.bodies.size(); ++b) {
      RobotBody& body = model_.bodies[b];
      body.mass = density * length_of(body);
      body.d_mass = spread ? (spec.mass_per_metre * length_of(body) + mass * d_length_of(body)) / total -
                                 mass * length_of(body) * d_total / (total * total)
                           : density * d_length_of(body);
    }
  }

  const Chain& chain_;
  const RobotOptions& o_;
  double s_;
  RobotModel model_;
};

}  // namespace

RobotModel robot_model(const Chain& chain, const RobotOptions& options) {
  options.validate();
  return Builder(chain, options).build();
}

std::vector<LinkCapsule> link_capsules(const RobotModel& robot, double tool_contact) {
  std::vector<LinkCapsule> links;
  for (std::size_t b = 0; b < robot.bodies.size(); ++b) {
    const RobotBody& body = robot.bodies[b];
    if (body.shape == RobotBody::Shape::kNone) continue;
    links.push_back({static_cast<int>(b),
                     body.shape == RobotBody::Shape::kCylinder ? body.segment : Eigen::Vector3d::Zero(), body.radius,
                     1.0});
  }
  double exempt = tool_contact;  // from E back along the segments
  for (auto it = links.rbegin(); it != links.rend() && exempt > 0; ++it) {
    const double length = it->end.norm();
    it->obstacle_part = length <= exempt ? 0.0 : (length - exempt) / length;
    exempt -= length;
  }
  return links;
}

bool neighbour_links(const RobotModel& robot, const std::vector<LinkCapsule>& links, std::size_t i, std::size_t j) {
  if (j == i + 2 && robot.bodies[links[i + 1].body].shape == RobotBody::Shape::kSphere) return true;
  int joints = 0;  // between the two along the chain
  for (int b = links[j].body; b > links[i].body; b = robot.bodies[b].parent)
    joints += robot.bodies[b].joint != RobotBody::Joint::kFixed;
  return joints <= 1;
}

std::string module_colour(const Catalog& catalog, ModuleType type) {
  const ModuleSpec& m = catalog[type];
  if (!m.colour.empty()) return m.colour;
  if (m.dof() == 0) return "#888888";
  static const char* const kPalette[] = {"#1f4fd8", "#2ca02c", "#ff7f0e", "#8e44ad", "#b01919",
                                         "#17becf", "#bcbd22", "#e377c2", "#8c564b", "#7f7f7f"};
  return kPalette[static_cast<std::size_t>(index(type)) % std::size(kPalette)];
}

}  // namespace rdopt::model
