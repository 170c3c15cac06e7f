#include "rdopt/model/module.hpp"

#include <Eigen/LU>
#include <cmath>
#include <stdexcept>

namespace rdopt::model {

int Step::aligned_axis() const {
  for (int k = 0; k < 3; ++k) {
    if (vector == Eigen::Vector3d::Unit(k)) return k;
  }
  return -1;
}

Interval ModuleSpec::joint_range(int k, double L) const {
  const Step& s = steps[joint_steps_[k]];
  if (!s.proportional) return s.range;
  return {s.range.lower * L, s.range.upper * L};
}

namespace {

bool is_name_char(char c) {
  return c != ' ' && c != ',' && c != '\t' && static_cast<unsigned char>(c) > 0x20 && c != 0x7f;
}

}  // namespace

void ModuleSpec::validate() {
  const std::string who = "module '" + name + "'";
  auto fail = [&](const std::string& what) { throw std::invalid_argument(who + ": " + what); };
  if (name.empty()) throw std::invalid_argument("a module needs a name");
  for (char c : name) {
    if (!is_name_char(c)) fail("a name must not hold blanks, commas or control characters");
  }
  if (!std::isfinite(length.lower) || !std::isfinite(length.upper)) fail("length bounds must be finite");
  if (length.lower <= 0) fail("the length's lower bound must be positive");
  if (length.lower > length.upper) fail("the length's lower bound is above its upper bound");
  if (!(joint_cost >= 0) || !std::isfinite(joint_cost)) fail("joint_cost must be finite and not negative");
  if (!(length_cost >= 0) || !std::isfinite(length_cost)) fail("length_cost must be finite and not negative");
  if (!(mass >= 0) || !std::isfinite(mass) || !(mass_per_metre >= 0) || !std::isfinite(mass_per_metre)) {
    fail("masses must be finite and not negative");
  }
  for (double f : link_com) {
    if (!(f >= 0 && f <= 1)) fail("link_com fractions must lie in [0, 1]");
  }
  if (steps.empty()) fail("a module needs at least one step");
  joint_steps_.clear();
  for (std::size_t i = 0; i < steps.size(); ++i) {
    Step& s = steps[i];
    const std::string step = "step " + std::to_string(i + 1) + ": ";
    if (s.effort && !s.is_joint()) fail(step + "only a joint step (revolute or prismatic) has an effort");
    switch (s.kind) {
      case Step::Kind::kTranslate:
        if (!std::isfinite(s.fraction)) fail(step + "the fraction of L must be finite");
        break;
      case Step::Kind::kOffset:
        if (!s.vector.allFinite()) fail(step + "the offset must be finite");
        break;
      case Step::Kind::kRotate:
        if (!s.rotation.allFinite() ||
            (s.rotation.transpose() * s.rotation - Eigen::Matrix3d::Identity()).norm() > 1e-9 ||
            s.rotation.determinant() < 0) {
          fail(step + "the rotation must be a proper rotation");
        }
        break;
      case Step::Kind::kRevolute:
      case Step::Kind::kPrismatic: {
        const double norm = s.vector.norm();
        if (!s.vector.allFinite() || norm < 1e-9) fail(step + "a joint axis must be a non-zero vector");
        if (std::abs(norm - 1.0) > 1e-12) s.vector /= norm;
        if (!std::isfinite(s.range.lower) || !std::isfinite(s.range.upper)) fail(step + "the range must be finite");
        if (s.range.lower > s.range.upper) fail(step + "the range's lower end is above its upper end");
        if (s.proportional && s.kind != Step::Kind::kPrismatic)
          fail(step + "only a prismatic range can be proportional to L");
        const bool moves = s.range.upper > s.range.lower && (!s.proportional || length.upper > 0);
        if (!moves) fail(step + "the joint's range is a single value: it makes no motion");
        if (s.effort && !(std::isfinite(*s.effort) && *s.effort > 0))
          fail(step + "the effort must be positive and finite");
        joint_steps_.push_back(static_cast<int>(i));
        break;
      }
    }
  }
  dof_ = static_cast<int>(joint_steps_.size());
  if (!link_com.empty() && static_cast<int>(link_com.size()) != dof_ + 1) {
    fail("link_com needs one fraction per link: " + std::to_string(dof_ + 1) + " (its joints + 1)");
  }
}

}  // namespace rdopt::model
