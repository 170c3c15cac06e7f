#include "rdopt/model/urdf.hpp"

#include <cstdint>
#include <cstring>
#include <sstream>

#include "rdopt/model/format.hpp"
#include "rdopt/model/rotation.hpp"

namespace rdopt::model {

namespace {

std::string num(double x) { return format_number(x); }

std::string origin(const Eigen::Vector3d& p, const Eigen::Matrix3d& R) {
  const Eigen::Vector3d rpy = R == Eigen::Matrix3d::Identity() ? Eigen::Vector3d::Zero() : rpy_from_rotation(R);
  return "<origin xyz=\"" + format_vector(p) + "\" rpy=\"" + format_vector(rpy) + "\"/>";
}

// capsules: a cylinder's collision is its capsule (docs/spec.md,
// "Obstacles"), the cylinder and a sphere at either end.
void write_link(std::ostream& os, const RobotModel& robot, const RobotBody& b, bool capsules) {
  if (b.shape == RobotBody::Shape::kNone) {
    os << "  <link name=\"" << b.name << "\"/>\n";
    return;
  }
  // The shape about its middle, the inertia about the centre of mass (where
  // the module's link_com puts it along the link).
  const std::string at = origin(b.com(), b.principal_axes());
  const std::string middle =
      origin(b.shape == RobotBody::Shape::kCylinder ? Eigen::Vector3d(0.5 * b.segment) : Eigen::Vector3d::Zero(),
             b.principal_axes());
  const std::string geometry =
      b.shape == RobotBody::Shape::kCylinder
          ? "<cylinder radius=\"" + num(b.radius) + "\" length=\"" + num(b.segment.norm()) + "\"/>"
          : "<sphere radius=\"" + num(b.radius) + "\"/>";
  const Eigen::Vector3d I = b.principal_inertia();
  os << "  <link name=\"" << b.name << "\">\n"
     << "    <visual>\n      " << middle << "\n      <geometry>" << geometry << "</geometry>\n"
     << "      <material name=\"" << xml_escape(robot.materials[b.material].name) << "\"/>\n    </visual>\n"
     << "    <collision>\n      " << middle << "\n      <geometry>" << geometry << "</geometry>\n    </collision>\n";
  if (capsules && b.shape == RobotBody::Shape::kCylinder) {
    for (const Eigen::Vector3d& end : {Eigen::Vector3d(Eigen::Vector3d::Zero()), b.segment}) {
      os << "    <collision>\n      " << origin(end, Eigen::Matrix3d::Identity())
         << "\n      <geometry><sphere radius=\"" << num(b.radius) << "\"/></geometry>\n    </collision>\n";
    }
  }
  os << "    <inertial>\n      " << at << "\n      <mass value=\"" << num(b.mass) << "\"/>\n"
     << "      <inertia ixx=\"" << num(I.x()) << "\" ixy=\"0\" ixz=\"0\" iyy=\"" << num(I.y()) << "\" iyz=\"0\" izz=\""
     << num(I.z()) << "\"/>\n    </inertial>\n"
     << "  </link>\n";
}

void write_joint(std::ostream& os, const RobotBody& parent, const RobotBody& b, const RobotOptions& o) {
  const char* type = b.joint == RobotBody::Joint::kFixed      ? "fixed"
                     : b.joint == RobotBody::Joint::kRevolute ? "revolute"
                                                              : "prismatic";
  os << "  <joint name=\"" << b.joint_name << "\" type=\"" << type << "\">\n"
     << "    <parent link=\"" << parent.name << "\"/>\n    <child link=\"" << b.name << "\"/>\n"
     << "    " << origin(b.X_PB.translation(), b.X_PB.linear()) << "\n";
  if (b.joint != RobotBody::Joint::kFixed) {
    os << "    <axis xyz=\"" << format_vector(b.axis) << "\"/>\n"
       << "    <limit lower=\"" << num(b.limits.lower) << "\" upper=\"" << num(b.limits.upper) << "\" effort=\""
       << num(b.effort) << "\" velocity=\"" << num(o.joint_velocity) << "\"/>\n";
  }
  os << "  </joint>\n";
}

// An obstacle's geometry elements (origin and shape) in its link's frame.
std::vector<std::string> obstacle_shapes(const Obstacle& o, const std::string& mesh_file) {
  const auto shape = [](const Eigen::Vector3d& p, const std::string& geometry) {
    return origin(p, Eigen::Matrix3d::Identity()) + "\n      <geometry>" + geometry + "</geometry>";
  };
  const Eigen::Vector3d zero = Eigen::Vector3d::Zero(), half_z(0, 0, 0.5 * o.length);
  switch (o.shape) {
    case Obstacle::Shape::kBox:
      return {shape(zero, "<box size=\"" + format_vector(o.size) + "\"/>")};
    case Obstacle::Shape::kCylinder:
      return {shape(zero, "<cylinder radius=\"" + num(o.radius) + "\" length=\"" + num(o.length) + "\"/>")};
    case Obstacle::Shape::kSphere:
      return {shape(zero, "<sphere radius=\"" + num(o.radius) + "\"/>")};
    case Obstacle::Shape::kCapsule: {
      const std::string ball = "<sphere radius=\"" + num(o.radius) + "\"/>";
      return {shape(zero, "<cylinder radius=\"" + num(o.radius) + "\" length=\"" + num(o.length) + "\"/>"),
              shape(-half_z, ball), shape(half_z, ball)};
    }
    case Obstacle::Shape::kPlane:
      return {shape(Eigen::Vector3d(0, 0, -0.5), "<box size=\"10 10 1\"/>")};
    case Obstacle::Shape::kMesh:
      return {shape(zero, "<mesh filename=\"" + xml_escape(mesh_file) + "\"/>")};
  }
  return {};
}

}  // namespace

std::string to_workcell_urdf(const Workcell& workcell, const std::string& name,
                             const std::vector<std::string>& mesh_files) {
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n<!-- Generated by rdopt: the workcell's obstacles, clearance "
     << num(workcell.clearance) << " m -->\n<robot name=\"" << xml_escape(name) << "\">\n"
     << "  <mujoco><compiler fusestatic=\"false\"/></mujoco>\n"  // MuJoCo keeps each obstacle's body
     << "  <material name=\"rdopt_obstacle\"><color rgba=\"0.55 0.55 0.58 0.6\"/></material>\n"
     << "  <link name=\"world\"/>\n";
  for (std::size_t i = 0; i < workcell.obstacles.size(); ++i) {
    const Obstacle& o = workcell.obstacles[i];
    const std::string link = xml_escape(o.name);
    os << "  <link name=\"" << link << "\">\n";
    for (const std::string& s : obstacle_shapes(o, i < mesh_files.size() ? mesh_files[i] : "")) {
      os << "    <visual>\n      " << s << "\n      <material name=\"rdopt_obstacle\"/>\n    </visual>\n"
         << "    <collision>\n      " << s << "\n    </collision>\n";
    }
    os << "  </link>\n";
    // A plane's frame: on it, nearest the origin, its z along the normal.
    const Eigen::Isometry3d X =
        o.shape == Obstacle::Shape::kPlane
            ? Eigen::Isometry3d(Eigen::Translation3d(o.offset * o.normal) *
                                Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), o.normal))
            : o.X_WO;
    os << "  <joint name=\"world_to_" << link << "\" type=\"fixed\">\n    <parent link=\"world\"/>\n    <child link=\""
       << link << "\"/>\n    " << origin(X.translation(), X.linear()) << "\n  </joint>\n";
  }
  os << "</robot>\n";
  return os.str();
}

std::string to_stl(const Obstacle& mesh) {
  std::string out(80, ' ');  // the header (not "solid": readers take that for ASCII)
  out.replace(0, 28, "rdopt workcell mesh (binary)");
  const auto put_u32 = [&](std::uint32_t v) {
    for (int k = 0; k < 4; ++k) out += static_cast<char>((v >> (8 * k)) & 0xff);
  };
  const auto put_vector = [&](const Eigen::Vector3d& v) {  // three little-endian float32
    for (int k = 0; k < 3; ++k) {
      const float f = static_cast<float>(v[k]);
      std::uint32_t bits;
      std::memcpy(&bits, &f, 4);
      put_u32(bits);
    }
  };
  put_u32(static_cast<std::uint32_t>(mesh.triangles.size()));
  for (const auto& t : mesh.triangles) {
    const Eigen::Vector3d &a = mesh.vertices[t[0]], &b = mesh.vertices[t[1]], &c = mesh.vertices[t[2]];
    const Eigen::Vector3d n = (b - a).cross(c - a);
    put_vector(n.norm() > 0 ? Eigen::Vector3d(n.normalized()) : n);
    for (const Eigen::Vector3d* v : {&a, &b, &c}) put_vector(*v);
    out += std::string(2, '\0');  // attribute byte count
  }
  return out;
}

std::string to_urdf(const Chain& chain, const ExportOptions& options) {
  const RobotModel robot = robot_model(chain, options.robot);
  std::ostringstream os;
  os << "<?xml version=\"1.0\"?>\n";
  os << "<!-- Generated by rdopt: " << xml_comment_text(chain.catalog().format(chain.types())) << ", lengths";
  for (double l : chain.lengths()) os << ' ' << num(l);
  os << ", chain axis " << to_string(chain.axis()) << " -->\n";
  os << "<robot name=\"" << xml_escape(options.robot_name) << "\">\n";
  // MuJoCo's URDF import fuses fixed links into their parents unless told not
  // to, and ee_link (the tool frame) would vanish; URDF readers ignore it.
  os << "  <mujoco><compiler fusestatic=\"false\"/></mujoco>\n";
  for (const RobotMaterial& m : robot.materials) {
    os << "  <material name=\"" << xml_escape(m.name) << "\"><color rgba=\"" << rgba_text(m.colour)
       << "\"/></material>\n";
  }
  for (const RobotBody& b : robot.bodies) {
    write_link(os, robot, b, !options.workcell.empty());
    if (b.parent >= 0) write_joint(os, robot.bodies[b.parent], b, options.robot);
  }
  os << "</robot>\n";
  return os.str();
}

}  // namespace rdopt::model
