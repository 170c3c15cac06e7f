#include "rdopt/solver/inner/structure_front.hpp"

#include <algorithm>
#include <cstdio>
#include <limits>
#include <stdexcept>
#include <string>

#include "rdopt/solver/inner/structure_solver.hpp"
#include "rdopt/solver/support/require.hpp"

namespace rdopt::solver {

StructureFront StructureSolver::run(const std::vector<Solution>& warm) {
  if (chain_.num_joints() == 0) return run_rigid();
  const State best = top(warm);
  State end = best;
  if (best.e_task < reach_tol_) {
    if (auto r = exact_reach(best)) {
      end = *r;
      add(end);
    }
  }
  const double eps_hi = cost(end.L), eps_lo = lower_cost();
  const int K = o_.sweep_points;
  if (eps_hi > eps_lo + 1e-9 && !out_of_time()) {
    std::vector<State> starts;
    std::vector<double> eps;
    for (int k = 0; k < K; ++k) {
      eps.push_back(eps_lo + (eps_hi - eps_lo) * k / K);
      starts.push_back(shrunk(end, eps.back(), kSweepStart + k));
    }
    std::vector<State> first = solve_ls(std::move(starts), eps, kSweepRounds, o_.nlp_tolerance);
    for (const State& st : first) add(st);
    if (end.e_task < reach_tol_ && o_.reach_bisections > 0) end = bisect_reach_end(first, end);
    std::vector<State> points = first;
    points.push_back(end);
    if (o_.adaptive_points > 0 && !out_of_time()) add_adaptive_points(points);
  }
  return finish();
}

StructureFront StructureSolver::run_points(const std::vector<double>& length_sums, const std::vector<Solution>& warm) {
  std::vector<State> starts;
  std::vector<double> eps;
  for (std::size_t k = 0; k < length_sums.size() && k < warm.size(); ++k) {
    const Solution& w = warm[k];
    if (w.lengths.size() != s_.types.size() || w.q.size() != targets_.size()) continue;
    State from;
    from.L = reduce_lengths(s_, w.lengths);
    for (std::size_t m = 0; m < from.L.size(); ++m) {
      from.L[m] = std::clamp(from.L[m], s_.reduced_bounds[m].lower, s_.reduced_bounds[m].upper);
    }
    from.q = w.q;
    eps.push_back(std::max(length_sums[k], lower_cost()));
    starts.push_back(shrunk(from, eps.back(), kPointStart + k));
  }
  if (!starts.empty()) {
    for (const State& st : solve_ls(std::move(starts), eps, kPointRounds, o_.nlp_tolerance)) add(st);
  }
  return finish();
}

StructureFront StructureSolver::run_at(double length_sum, const std::vector<Solution>& warm) {
  if (!(length_sum >= lower_cost() - 1e-12)) {  // also NaN
    char what[160];
    std::snprintf(what, sizeof what, "length_sum %.4f is below the structure's least length cost %.4f", length_sum,
                  lower_cost());
    throw std::invalid_argument(what);
  }
  std::vector<State> init = initial(warm);
  init.resize(std::min<std::size_t>(init.size(), static_cast<std::size_t>(std::max(1, o_.top_starts))));
  // Levenberg-Marquardt stays in the basin of its start, and a cold start
  // scaled onto a tight budget puts every length near its lower bound, where
  // the first steps pick which lengths grow (an interior point's barrier
  // starts it inside): the sparse path also starts from the unconstrained
  // optimum shrunk to the budget, as the sweep does.
  if (sparse()) {
    const std::size_t before = all_.size();
    const State unconstrained = top(warm);
    all_.resize(before);  // longer than length_sum: not points of this solve
    out_.reaches_all = false;
    init.push_back(shrunk(unconstrained, length_sum, kPointStart));
  }
  const std::vector<double> eps(init.size(), length_sum);
  for (const State& st : solve_ls(std::move(init), eps, kAtLengthRounds, o_.nlp_tolerance)) add(st);
  return finish();
}

// The unconstrained solves (eps = infinity) of the best initial states, in
// one batch; every result is a point of the front. Returns the best, after
// branch switching if it misses targets.
StructureSolver::State StructureSolver::top(const std::vector<Solution>& warm) {
  std::vector<State> init = initial(warm);
  init.resize(std::min<std::size_t>(init.size(), static_cast<std::size_t>(std::max(1, o_.top_starts))));
  const std::vector<double> eps(init.size(), std::numeric_limits<double>::infinity());
  std::vector<State> tops = solve_ls(std::move(init), eps, kTopRounds, o_.top_tolerance, top_rounds());
  for (const State& t : tops) add(t);
  const State best = *std::min_element(tops.begin(), tops.end(), [this](const State& a, const State& b) {
    return a.e_task < b.e_task || (a.e_task == b.e_task && cost(a.L) < cost(b.L));
  });
  return switch_branches(best, std::numeric_limits<double>::infinity());
}

// The shortest exact reach between the sweep's points: the interval from
// the longest point that misses a target to the shortest that reaches all
// (the exact-reach end, or a sweep point below it), halved reach_bisections
// times by solves at its middle, each from the reaching end shrunk there.
// Returns the shortest state that reaches every target.
StructureSolver::State StructureSolver::bisect_reach_end(const std::vector<State>& points, State end) {
  double lo = lower_cost();
  for (const State& p : points) {
    if (p.e_task < reach_tol_ && cost(p.L) < cost(end.L)) end = p;
  }
  for (const State& p : points) {
    if (p.e_task >= reach_tol_ && cost(p.L) < cost(end.L)) lo = std::max(lo, cost(p.L));
  }
  for (int i = 0; i < o_.reach_bisections && !out_of_time(); ++i) {
    const double mid = 0.5 * (lo + cost(end.L));
    std::vector<State> st = solve_ls({shrunk(end, mid, kReachBisection + i)}, {mid}, kReachRounds, o_.nlp_tolerance);
    add(st.front());
    if (st.front().e_task < reach_tol_) {
      end = std::move(st.front());
    } else {
      lo = mid;
    }
  }
  return end;
}

// The adaptive batch: new budgets inside the intervals between sweep points
// where the staircase leaves the most hypervolume unclaimed,
// (E_task(left) - E_task(right)) * (eps_right - eps_left); an interval that
// gets k points is split evenly. Each starts from its interval's right end.
void StructureSolver::add_adaptive_points(std::vector<State> points) {
  std::sort(points.begin(), points.end(), [this](const State& a, const State& b) { return cost(a.L) < cost(b.L); });
  struct Gap {
    std::size_t right;
    double score;
    int points = 0;
  };
  std::vector<Gap> gaps;
  for (std::size_t i = 0; i + 1 < points.size(); ++i) {
    const double de = points[i].e_task - points[i + 1].e_task;
    const double dl = cost(points[i + 1].L) - cost(points[i].L);
    if (de > 0 && dl > 1e-6) gaps.push_back({i + 1, de * dl});
  }
  if (gaps.empty()) return;
  for (int k = 0; k < o_.adaptive_points; ++k) {
    // Greedy: the gap whose per-point share of its score is largest.
    auto best = std::max_element(gaps.begin(), gaps.end(), [](const Gap& a, const Gap& b) {
      return a.score / (a.points + 1) < b.score / (b.points + 1);
    });
    ++best->points;
  }
  std::vector<State> starts;
  std::vector<double> eps;
  for (const Gap& g : gaps) {
    const double lo = cost(points[g.right - 1].L), hi = cost(points[g.right].L);
    for (int k = 1; k <= g.points; ++k) {
      eps.push_back(lo + (hi - lo) * k / (g.points + 1));
      starts.push_back(shrunk(points[g.right], eps.back(), kAdaptiveStart + eps.size()));
    }
  }
  for (const State& st : solve_ls(std::move(starts), eps, kAdaptiveRounds, o_.nlp_tolerance)) add(st);
}

// No joints: a design is its lengths alone and E_task(sum L) follows by FK;
// the curve is sampled densely, no NLP needed (the lengths inside the one
// merged run only matter through their sum).
StructureFront StructureSolver::run_rigid() {
  double lo = 0, hi = 0;
  for (const auto& b : s_.reduced_bounds) lo += b.lower, hi += b.upper;
  const int n = std::max(2, o_.rigid_points);
  for (int k = 0; k < n; ++k) {
    const double total = lo + (hi - lo) * k / (n - 1);
    std::vector<double> L;
    double rest = total;
    for (const auto& b : s_.reduced_bounds) {  // fill module by module from the lower bounds
      L.push_back(b.lower);
      rest -= b.lower;
    }
    for (std::size_t m = 0; m < L.size() && rest > 0; ++m) {
      const double add = std::min(rest, s_.reduced_bounds[m].upper - L[m]);
      L[m] += add;
      rest -= add;
    }
    State st;
    st.L = L;
    st.q.assign(targets_.size(), Eigen::VectorXd(0));
    add(st);
  }
  return finish();
}

void StructureSolveOptions::validate() const {
  const Require require("StructureSolveOptions");
  require(sweep_points >= 1, "sweep_points must be at least 1");
  require(reach_bisections >= 0, "reach_bisections must not be negative");
  require(sparse_from_targets >= 1, "sparse_from_targets must be at least 1");
  require(large_task_targets >= 1, "large_task_targets must be at least 1");
  require(large_task_starts >= 1, "large_task_starts must be at least 1");
  require(threads >= 1 && threads <= 256, "threads must be from 1 to 256");
  require(adaptive_points >= 0, "adaptive_points must not be negative");
  require(reweight_rounds >= 0, "reweight_rounds must not be negative");
  require(top_reweight_rounds >= -1, "top_reweight_rounds must be -1 or more");
  require(reweight_stop >= 0 && reweight_stop < 1, "reweight_stop must be in [0, 1)");
  require(reweight_delta > 0, "reweight_delta must be > 0");
  require(random_candidates >= 0, "random_candidates must not be negative");
  require(top_starts >= 1, "top_starts must be at least 1");
  require(branch_rounds >= 0 && branch_targets >= 0 && branch_alternatives >= 0,
          "branch_rounds, branch_targets and branch_alternatives must not be negative");
  require(branch_threshold >= 0, "branch_threshold must not be negative");
  require(nlp_max_iterations >= 1, "nlp_max_iterations must be at least 1");
  require(nlp_tolerance > 0 && top_tolerance > 0, "nlp_tolerance and top_tolerance must be > 0");
  require(rigid_points >= 2, "rigid_points must be at least 2");
  ik.validate();
  JointNlpOptions{.print_level = ipopt_print_level, .ipopt_options = ipopt_options}.validate();
}

void SolveRun::validate() const {
  Require("SolveRun")(!time_budget || (time_budget->count() >= 0 && time_budget->count() < 1e9),
                      "time_budget must be from 0 to 1e9 s");
}

StructureFront solve_structure(const problems::Problem& problem, const CanonicalStructure& structure,
                               const StructureSolveOptions& options, const std::vector<Solution>& warm,
                               const SolveRun& run) {
  options.validate();
  run.validate();
  return StructureSolver(problem, structure, options, run).run(warm);
}

StructureFront solve_structure_at_length(const problems::Problem& problem, const CanonicalStructure& structure,
                                         double length_sum, const StructureSolveOptions& options,
                                         const std::vector<Solution>& warm, const SolveRun& run) {
  options.validate();
  run.validate();
  return StructureSolver(problem, structure, options, run).run_at(length_sum, warm);
}

StructureFront solve_structure_at_lengths(const problems::Problem& problem, const CanonicalStructure& structure,
                                          const std::vector<double>& length_sums,
                                          const std::vector<Solution>& warm_per_point,
                                          const StructureSolveOptions& options, const SolveRun& run) {
  options.validate();
  run.validate();
  return StructureSolver(problem, structure, options, run).run_points(length_sums, warm_per_point);
}

}  // namespace rdopt::solver
