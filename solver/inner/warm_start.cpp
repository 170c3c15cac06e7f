#include "rdopt/solver/inner/warm_start.hpp"

#include <algorithm>
#include <utility>

namespace rdopt::solver {

using model::ModuleType;

namespace {

// Copies module a's joint values (src) into module b's (dst): each joint of b
// takes the value of a's first unused joint of the same kind about (along) the
// same axis (R, P into O and back); failing every one, one revolute joint to
// another (angles between R, P, Y).
void carry_joints(const model::ModuleSpec& a, const model::ModuleSpec& b, const double* src, double* dst) {
  std::vector<bool> used(static_cast<std::size_t>(a.dof()), false);
  bool any = false;
  for (int k = 0; k < b.dof(); ++k) {
    const model::Step& sb = b.steps[b.joint_steps()[k]];
    for (int i = 0; i < a.dof(); ++i) {
      const model::Step& sa = a.steps[a.joint_steps()[i]];
      if (!used[i] && sa.kind == sb.kind && sa.vector == sb.vector) {
        dst[k] = src[i], used[i] = true, any = true;
        break;
      }
    }
  }
  if (!any && a.dof() == 1 && b.dof() == 1 && a.is_revolute(0) && b.is_revolute(0)) dst[0] = src[0];
}

}  // namespace

Solution map_solution(const model::Catalog& catalog, const model::Structure& from, const std::vector<double>& lengths,
                      const std::vector<Eigen::VectorXd>& q, const model::Structure& to) {
  Solution w;
  const std::size_t n = std::min(from.size(), to.size());
  for (std::size_t m = 0; m < to.size(); ++m) {
    const model::Interval b = catalog[to[m]].length;
    w.lengths.push_back(std::clamp(m < lengths.size() ? lengths[m] : b.lower, b.lower, b.upper));
  }
  // Joint offsets of each module in both structures.
  auto offsets = [&](const model::Structure& s) {
    std::vector<int> off;
    int j = 0;
    for (ModuleType t : s) off.push_back(j), j += catalog.dof(t);
    return std::make_pair(off, j);
  };
  const auto [from_off, from_n] = offsets(from);
  const auto [to_off, to_n] = offsets(to);
  for (const Eigen::VectorXd& qf : q) {
    Eigen::VectorXd qt = Eigen::VectorXd::Zero(to_n);
    if (qf.size() == from_n) {
      for (std::size_t m = 0; m < n; ++m) {
        const model::ModuleSpec &a = catalog[from[m]], &b = catalog[to[m]];
        const double* src = qf.data() + from_off[m];
        double* dst = qt.data() + to_off[m];
        if (from[m] == to[m]) {
          for (int k = 0; k < a.dof(); ++k) dst[k] = src[k];
        } else {
          carry_joints(a, b, src, dst);
        }
        // Clamp into the target type's limits.
        for (int k = 0; k < b.dof(); ++k) {
          const model::Interval lim = b.joint_range(k, w.lengths[m]);
          dst[k] = std::clamp(dst[k], lim.lower, lim.upper);
        }
      }
    }
    w.q.push_back(std::move(qt));
  }
  return w;
}

}  // namespace rdopt::solver
