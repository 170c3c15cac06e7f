#include "rdopt/solver/search/planning.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rdopt/solver/support/random.hpp"

namespace rdopt::solver {

namespace {
Solution warm_of(const DesignResult& p) {
  Solution w;
  w.lengths = p.design.lengths;
  for (const TargetResult& t : p.targets) w.q.push_back(t.q);
  return w;
}
}  // namespace

std::vector<StructureJob> plan_gap_fills(const StructureArchive& archive, const problems::Problem& problem,
                                         const std::vector<CanonicalStructure>& structure_of_id,
                                         std::map<std::size_t, std::set<long long>>& tried, std::size_t max_jobs,
                                         const StructureSolveOptions& options, std::uint64_t seed,
                                         const std::vector<std::vector<double>>& own_length_costs) {
  std::vector<const StructureArchive::Entry*> front;
  for (const auto& e : archive.entries()) {
    if (e.point[0] < problem.reference_point[0] && e.point[1] < problem.reference_point[1]) front.push_back(&e);
  }
  std::sort(front.begin(), front.end(), [](auto* a, auto* b) { return a->point[1] < b->point[1]; });
  struct Gap {
    double score;
    std::size_t left, right;
  };
  std::vector<Gap> gaps;
  for (std::size_t i = 0; i + 1 < front.size(); ++i) {
    const double de = front[i]->point[0] - front[i + 1]->point[0];
    const double dd = front[i + 1]->point[1] - front[i]->point[1];
    if (de > 0 && dd > 1e-4) gaps.push_back({de * std::min(dd, 1.0), i, i + 1});
  }
  std::stable_sort(gaps.begin(), gaps.end(), [](const Gap& a, const Gap& b) { return a.score > b.score; });
  std::map<std::size_t, StructureJob> jobs;  // by structure id
  // From a front point, a length cost `step` away in direction `dir` (-1:
  // shorter, +1: longer), clamped into the structure's range; where that
  // cost was tried already (its point was dominated, or is on the front),
  // half the step, and so on: repeated over generations this bisects towards
  // the point, so a curve that is steep next to it (most of its drop within a
  // few millimetres of the unconstrained end) is still sampled there.
  auto propose = [&](const StructureArchive::Entry* from, int dir, double step) {
    const std::size_t id = from->value.second;
    const CanonicalStructure& s = structure_of_id.at(id);
    const double lo = s.min_length_cost(), hi = s.max_length_cost();
    const double L = model::length_cost(*problem.catalog, from->value.first.design);
    step = std::min(step, dir < 0 ? L - lo - 1e-6 : hi - L);
    if (!(step > 1e-4)) return;
    if (!jobs.count(id) && jobs.size() >= max_jobs) return;
    StructureJob& job = jobs[id];
    if (job.length_sums.size() >= 16) return;
    for (int k = 0; k < 8 && step / (1 << k) > 1e-4; ++k) {
      const double eps = L + dir * step / (1 << k);
      if (!tried[id].insert(std::llround(eps * 1e4)).second) continue;
      job.canonical = s.key();
      job.length_sums.push_back(eps);
      job.warm.push_back(warm_of(from->value.first));
      return;
    }
    if (job.length_sums.empty()) jobs.erase(id);
  };
  for (const Gap& g : gaps) {
    const auto* a = front[g.left];   // shorter, less accurate
    const auto* b = front[g.right];  // longer, more accurate
    const double dd = b->point[1] - a->point[1];
    double reach_back = dd;  // how far back b's own curve is unsampled
    if (const std::size_t id = b->value.second; id < own_length_costs.size()) {
      const double Lb = model::length_cost(*problem.catalog, b->value.first.design);
      const std::vector<double>& own = own_length_costs[id];  // ascending
      const auto it = std::lower_bound(own.begin(), own.end(), Lb - 1e-4);
      if (it != own.begin()) reach_back = std::max(reach_back, Lb - *(it - 1));
    }
    propose(b, -1, 0.5 * reach_back);
    propose(a, +1, 0.5 * std::min(dd, 1.0));
    const bool full = jobs.size() >= max_jobs && std::all_of(jobs.begin(), jobs.end(), [](const auto& j) {
                        return j.second.length_sums.size() >= 16;
                      });
    if (full) break;
  }
  std::vector<StructureJob> out;
  for (auto& [id, job] : jobs) {
    if (job.length_sums.empty()) continue;
    job.options = options;
    job.run.seed = mix_seed(seed, stable_hash(job.canonical) + job.length_sums.size());
    out.push_back(std::move(job));
  }
  return out;
}

std::vector<StructureJob> plan_segment_probes(const StructureArchive& archive, const problems::Problem& problem,
                                              const KnownStructures& known,
                                              std::map<std::size_t, std::set<long long>>& tried, std::size_t max_jobs,
                                              double min_width, const StructureSolveOptions& options,
                                              std::uint64_t seed) {
  const std::vector<Point2> front = sorted_front(archive);
  const Point2 ref = problem.reference_point;
  // The area the point c = (E_task, E_design) alone adds to the front's
  // (0 where the front dominates it): the front is a staircase by E_design
  // ascending, E_task descending.
  auto gain = [&](const Point2& c) {
    if (!(c[0] < ref[0] && c[1] < ref[1]) || additive_epsilon(c, front) >= 0 || !archive.accepts(c)) return 0.0;
    auto it = std::upper_bound(front.begin(), front.end(), c[1], [](double d, const Point2& f) { return d < f[1]; });
    double level = it == front.begin() ? ref[0] : std::min(ref[0], (it - 1)->at(0));  // E_task ceiling at c
    double x = c[1], area = 0;
    for (; it != front.end() && level > c[0]; ++it) {
      const double next = std::min((*it)[1], ref[1]);
      area += (next - x) * (level - c[0]);
      x = next;
      level = std::min(level, (*it)[0]);
    }
    if (level > c[0]) area += (ref[1] - x) * (level - c[0]);
    return area;
  };
  struct Probe {
    double gain;
    std::size_t id;
    const DesignResult* longer;
    double length_cost;
  };
  std::set<std::size_t> on_front;  // their stretches are gap filling's
  for (const auto& e : archive.entries()) on_front.insert(e.value.second);
  std::vector<Probe> probes;
  for (std::size_t id = 0; id < known.size(); ++id) {
    if (on_front.count(id)) continue;
    std::vector<const DesignResult*> own;  // the structure's staircase, by E_design
    for (const DesignResult& p : known[id].points) own.push_back(&p);
    std::sort(own.begin(), own.end(), [](auto* a, auto* b) {
      return a->e_design != b->e_design ? a->e_design < b->e_design : a->e_task < b->e_task;
    });
    std::vector<const DesignResult*> stairs;
    for (const DesignResult* p : own) {
      if (stairs.empty() || p->e_task < stairs.back()->e_task) stairs.push_back(p);
    }
    Probe best{0.0, id, nullptr, 0.0};
    for (std::size_t k = 0; k + 1 < stairs.size(); ++k) {
      const DesignResult &a = *stairs[k], &b = *stairs[k + 1];
      if (b.e_design - a.e_design < min_width) continue;
      const double g = gain({b.e_task, a.e_design});
      if (!(g > best.gain)) continue;
      const double mid =
          0.5 * (model::length_cost(*problem.catalog, a.design) + model::length_cost(*problem.catalog, b.design));
      if (tried.count(id) && tried.at(id).count(std::llround(mid * 1e4))) continue;
      best = {g, id, &b, mid};
    }
    if (best.longer != nullptr) probes.push_back(best);
  }
  std::stable_sort(probes.begin(), probes.end(), [](const Probe& a, const Probe& b) { return a.gain > b.gain; });
  if (probes.size() > max_jobs) probes.resize(max_jobs);
  std::vector<StructureJob> out;
  for (const Probe& p : probes) {
    tried[p.id].insert(std::llround(p.length_cost * 1e4));
    StructureJob job;
    job.canonical = known[p.id].structure.key();
    job.length_sums = {p.length_cost};
    job.warm = {warm_of(*p.longer)};
    job.options = options;
    job.run.seed = mix_seed(seed, stable_hash(job.canonical) + streams::kProbe);
    out.push_back(std::move(job));
  }
  return out;
}

std::vector<StructureJob> plan_polish(const StructureArchive& archive, const problems::Problem& problem,
                                      const std::vector<CanonicalStructure>& structure_of_id,
                                      std::set<std::size_t>& polished, std::size_t max_jobs, double task_tol,
                                      const StructureSolveOptions& options, std::uint64_t seed) {
  std::map<std::size_t, const StructureArchive::Entry*> best;  // most accurate front point per structure
  for (const auto& e : archive.entries()) {
    if (!(e.point[0] < problem.reference_point[0] && e.point[1] < problem.reference_point[1])) continue;
    const std::size_t id = e.value.second;
    if (polished.count(id)) continue;
    auto [it, fresh] = best.emplace(id, &e);
    if (!fresh && e.point[0] < it->second->point[0]) it->second = &e;
  }
  std::vector<const StructureArchive::Entry*> order;
  for (const auto& [id, e] : best) order.push_back(e);
  std::sort(order.begin(), order.end(), [](auto* a, auto* b) { return a->point[1] < b->point[1]; });
  std::vector<StructureJob> out;
  for (const auto* e : order) {
    if (out.size() >= max_jobs) break;
    const std::size_t id = e->value.second;
    polished.insert(id);
    if (e->point[0] <= task_tol) continue;  // reaches every target: nothing to reweight
    StructureJob job;
    job.canonical = structure_of_id.at(id).key();
    job.length_sums = {std::numeric_limits<double>::infinity()};
    job.warm = {warm_of(e->value.first)};
    job.options = options;
    job.run.seed = mix_seed(seed, stable_hash(job.canonical) + streams::kPolish);
    out.push_back(std::move(job));
  }
  return out;
}

DensifyRound plan_densify_round(const KnownStructures& known, const problems::Problem& problem, FillMemory& memory,
                                const DensifyLimits& limits, const StructureSolveOptions& fill,
                                const StructureSolveOptions& polish, std::uint64_t seed) {
  const std::vector<CanonicalStructure> ids = known.structures();
  DensifyRound round;
  round.fills = plan_gap_fills(known.archive(), problem, ids, memory.tried, limits.fill_jobs, fill, seed,
                               known.own_length_costs());
  if (limits.probe_jobs > 0) {
    for (StructureJob& j : plan_segment_probes(known.archive(), problem, known, memory.tried, limits.probe_jobs,
                                               limits.probe_min_width, fill, seed)) {
      round.fills.push_back(std::move(j));
    }
  }
  round.polishes = plan_polish(known.archive(), problem, ids, memory.polished, limits.polish_jobs,
                               known.archive().tolerance()[0], polish, seed);
  return round;
}

std::vector<StructureJob> DensifyRound::jobs() const {
  std::vector<StructureJob> all = fills;
  all.insert(all.end(), polishes.begin(), polishes.end());
  return all;
}

}  // namespace rdopt::solver
