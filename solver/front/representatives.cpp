#include "rdopt/solver/front/representatives.hpp"

#include <algorithm>
#include <map>
#include <utility>

namespace rdopt::solver {

std::vector<std::size_t> representatives(const RunResult& run) {
  std::map<std::pair<int, bool>, std::size_t> best;
  for (std::size_t i = 0; i < run.designs.size(); ++i) {
    const DesignResult& d = run.designs[i];
    if (!(d.e_task < run.reference_point[0] && d.e_design < run.reference_point[1])) continue;
    bool prismatic = false;
    for (model::ModuleType t : d.design.types) {
      const model::ModuleSpec& m = (*run.catalog)[t];
      for (int k = 0; k < m.dof(); ++k) prismatic = prismatic || !m.is_revolute(k);
    }
    const std::pair<int, bool> family{run.catalog->joint_count(d.design.types), prismatic};
    auto it = best.find(family);
    if (it == best.end() || d.e_task < run.designs[it->second].e_task ||
        (d.e_task == run.designs[it->second].e_task && d.e_design < run.designs[it->second].e_design)) {
      best[family] = i;
    }
  }
  std::vector<std::size_t> out;
  for (const auto& [family, i] : best) out.push_back(i);
  std::sort(out.begin(), out.end(),
            [&](std::size_t a, std::size_t b) { return run.designs[a].e_design > run.designs[b].e_design; });
  return out;
}

std::string representative_label(std::size_t k) {
  std::string s;
  ++k;
  while (k > 0) {
    s.insert(s.begin(), static_cast<char>('A' + (k - 1) % 26));
    k = (k - 1) / 26;
  }
  return s;
}

}  // namespace rdopt::solver
