#include "solver/inner/warm_start.hpp"

#include <algorithm>
#include <utility>

namespace rdopt::solver {

using model::ModuleType;

Solution map_solution(const model::Structure& from, const std::vector<double>& lengths,
                       const std::vector<Eigen::VectorXd>& q, const model::Structure& to) {
  Solution w;
  const std::size_t n = std::min(from.size(), to.size());
  for (std::size_t m = 0; m < to.size(); ++m) {
    const model::Interval b = model::length_bounds(to[m]);
    w.lengths.push_back(std::clamp(m < lengths.size() ? lengths[m] : b.lower, b.lower, b.upper));
  }
  // Joint offsets of each module in both structures.
  auto offsets = [](const model::Structure& s) {
    std::vector<int> off;
    int j = 0;
    for (ModuleType t : s) off.push_back(j), j += model::dof(t);
    return std::make_pair(off, j);
  };
  const auto [from_off, from_n] = offsets(from);
  const auto [to_off, to_n] = offsets(to);
  for (const Eigen::VectorXd& qf : q) {
    Eigen::VectorXd qt = Eigen::VectorXd::Zero(to_n);
    if (qf.size() == from_n) {
      for (std::size_t m = 0; m < n; ++m) {
        const ModuleType a = from[m], b = to[m];
        const double* src = qf.data() + from_off[m];
        double* dst = qt.data() + to_off[m];
        if (a == b) {
          for (int k = 0; k < model::dof(a); ++k) dst[k] = src[k];
        } else if (b == ModuleType::kTwoAxis && (a == ModuleType::kRoll || a == ModuleType::kPitch)) {
          dst[a == ModuleType::kRoll ? 0 : 1] = src[0];
        } else if (a == ModuleType::kTwoAxis && (b == ModuleType::kRoll || b == ModuleType::kPitch)) {
          dst[0] = src[b == ModuleType::kRoll ? 0 : 1];
        } else if (model::is_revolute(a) && model::is_revolute(b) && model::dof(a) == 1 && model::dof(b) == 1) {
          dst[0] = src[0];
        }
        // Clamp into the target type's limits.
        for (int k = 0; k < model::dof(b); ++k) {
          const model::Interval lim = model::joint_bounds(b, w.lengths[m]);
          dst[k] = std::clamp(dst[k], lim.lower, lim.upper);
        }
      }
    }
    w.q.push_back(std::move(qt));
  }
  return w;
}

}  // namespace rdopt::solver
