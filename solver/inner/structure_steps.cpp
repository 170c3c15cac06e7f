#include "rdopt/solver/inner/structure_solver.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <set>
#include <stdexcept>

#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/inner/ik.hpp"
#include "rdopt/solver/inner/joint_sparse.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {

namespace {

// A chain of the reduced structure with valid lengths.
model::Chain reduced_chain(const problems::Problem& p, const CanonicalStructure& s) {
  model::Design d{s.reduced, {}};
  for (model::ModuleType t : s.reduced) d.lengths.push_back((*p.catalog)[t].length.lower);
  return model::Chain(p.catalog, d, p.X_WB, p.axis);
}

// The weight of a target's squared error in a reweighted round, from its
// error e in the last. Above the tolerance w / e, the sum of norms' IRLS
// weight (w / max(e, delta): near e = 0 the norm's kink is smoothed). Inside
// it the target counts nothing, and a reached target's w / delta would pull
// the lengths towards it hardest of all: it weighs w / (tol + sqrt(tol^2 -
// e^2)) instead, w / (2 tol) at e = 0 rising to meet w / e at the edge, so the
// length budget goes to the targets that count (docs/hybrid.md has the runs).
double irls_weight(const problems::Target& target, double e, double delta) {
  const double tol = target.tolerance;
  if (tol > 0 && e <= tol) return target.weight / (tol + std::sqrt(tol * tol - e * e));
  return target.weight / std::max(e, delta);
}

}  // namespace

StructureSolver::StructureSolver(const problems::Problem& problem, const CanonicalStructure& s,
                                 const StructureSolveOptions& o, const SolveRun& run)
    : problem_(problem),
      s_(s),
      o_(o),
      seed_(run.seed),
      chain_(reduced_chain(problem, s)),
      targets_(problem.target_poses()),
      rng_(mix_seed(run.seed, stable_hash(s.key()))),
      pool_(std::make_unique<ThreadPool>(o.threads)),
      start_(Clock::now()) {
  jp_.chain = &chain_;
  jp_.targets = targets_;
  jp_.length_bounds = s.reduced_bounds;
  jp_.length_costs = s.reduced_length_costs;
  limit_model_ = PoseConstraintModel::of(problem, s.types, s.run_length);
  if (limit_model_.size() > 0) jp_.limits = &limit_model_;
  if (run.time_budget) deadline_ = start_ + std::chrono::duration_cast<Clock::duration>(*run.time_budget);
  out_.structure = s;
  reach_tol_ = o.ik.tolerance * static_cast<double>(targets_.size());
}

std::uint64_t StructureSolver::rng_seed() const { return mix_seed(seed_, stable_hash(s_.key())); }

// Per-pose multi-start IK at lengths L, seeded with `seeds` (per target).
StructureSolver::State StructureSolver::refine(const std::vector<double>& L,
                                               const std::vector<std::vector<Eigen::VectorXd>>& seeds,
                                               std::uint64_t stream) {
  const auto t0 = Clock::now();
  State st = refine_impl(L, seeds, stream);
  out_.summary.ik_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
  return st;
}

StructureSolver::State StructureSolver::refine_impl(const std::vector<double>& L,
                                                    const std::vector<std::vector<Eigen::VectorXd>>& seeds,
                                                    std::uint64_t stream) {
  const model::Design d{s_.types, expand_lengths(s_, L)};
  const model::Chain chain = problem_.make_chain(d);
  IkOptions ik = o_.ik;
  if (o_.large_task(targets_.size())) ik.max_starts = std::min(ik.max_starts, o_.large_task_starts);
  ik.seed = mix_seed(rng_seed(), stream);
  ik.start_from_zero = false;
  State st;
  st.L = L;
  st.q.resize(targets_.size());
  st.errors.resize(targets_.size());
  // Fixed chunks of targets, solved in order within a chunk (each pose also
  // starts from the chunk's earlier solutions), the chunks on the pool's
  // threads: the result does not depend on the number of threads.
  const std::size_t chunks = (targets_.size() + kRefineChunk - 1) / kRefineChunk;
  const std::optional<PoseConstraints> limits =
      PoseConstraints::of(problem_, chain, {}, limit_model_.clearances.geometry);
  pool_->run(chunks, [&](std::size_t c, int) {
    IkSolver solver(chain, ik, limits);
    std::vector<Eigen::VectorXd> found;
    for (std::size_t t = c * kRefineChunk; t < std::min(targets_.size(), (c + 1) * kRefineChunk); ++t) {
      std::vector<Eigen::VectorXd> cand = seeds[t];
      cand.push_back(Eigen::VectorXd::Zero(chain.num_joints()));
      cand.insert(cand.end(), found.begin(), found.end());
      // Past the deadline, one local solve from the first candidate per pose:
      // the state stays complete, the overshoot at most one pose's solve.
      IkResult r;
      if (out_of_time()) {
        IkLocalResult one = solver.solve_local(targets_[t], cand.front());
        r.q = std::move(one.q);
        r.error = one.error;
      } else {
        r = solver.solve_pose(targets_[t], cand, t);
      }
      st.q[t] = r.q;
      st.errors[t] = r.error;
      found.push_back(std::move(r.q));
    }
  });
  st.e_task = 0;
  for (std::size_t t = 0; t < targets_.size(); ++t) st.e_task += problem_.targets[t].counted(st.errors[t]);
  return st;
}

std::vector<std::vector<Eigen::VectorXd>> StructureSolver::seeds_of(const std::vector<const State*>& states,
                                                                    std::size_t targets) {
  std::vector<std::vector<Eigen::VectorXd>> out(targets);
  for (const State* s : states) {
    if (s == nullptr || s->q.size() != targets) continue;
    for (std::size_t t = 0; t < targets; ++t) out[t].push_back(s->q[t]);
  }
  return out;
}

// Least squares at budgets eps[k] from states from[k], all in one batched
// NLP per round; every round is refined pose by pose, and the reweighted
// rounds (IRLS) move towards the sum of norms.
std::vector<StructureSolver::State> StructureSolver::solve_ls(std::vector<State> cur, const std::vector<double>& eps,
                                                              std::uint64_t stream, double tolerance, int rounds) {
  const std::size_t K = cur.size();
  if (rounds < 0) rounds = o_.reweight_rounds;
  std::vector<char> settled(K, 0);
  for (int round = 0; round <= rounds; ++round) {
    if (out_of_time()) break;
    std::vector<JointStart> starts;
    std::vector<std::size_t> open;
    for (std::size_t k = 0; k < K; ++k) {
      if (round > 0 && (cur[k].e_task < reach_tol_ || settled[k])) continue;  // nothing left to reweight
      // At the least length cost the lengths are fixed (L = L_min where every
      // cost is positive): the box has no interior for Ipopt, and the poses
      // are IK's alone.
      if (eps[k] <= lower_cost() + 1e-9) {
        if (cost(cur[k].L) > eps[k] + 1e-12) cur[k] = shrunk(cur[k], eps[k], stream * 4096 + k * 16 + 15);
        continue;
      }
      JointStart js{cur[k].L, cur[k].q, eps[k], {}};
      for (std::size_t t = 0; t < problem_.targets.size(); ++t) {
        js.weights.push_back(round == 0 ? problem_.targets[t].weight
                                        : irls_weight(problem_.targets[t], cur[k].errors[t], o_.reweight_delta));
      }
      starts.push_back(std::move(js));
      open.push_back(k);
    }
    if (open.empty()) break;
    JointNlpOptions no;
    no.objective = JointObjective::kLeastSquares;
    no.max_iterations = o_.nlp_max_iterations;
    no.deadline = deadline_;
    no.warm_start = true;
    no.objective_target = 1e-12 * static_cast<double>(targets_.size());
    no.tolerance = tolerance;
    no.print_level = o_.ipopt_print_level;
    no.ipopt_options = o_.ipopt_options;
    const std::vector<JointSolution> sol = solve_starts(starts, no);
    for (std::size_t i = 0; i < open.size(); ++i) {
      const std::size_t k = open[i];
      State js_state;
      js_state.L = sol[i].lengths;
      js_state.q = sol[i].q;
      // Ipopt meets sum c L <= eps to its constraint tolerance (~1e-8): scale
      // the lengths onto the budget so a point never exceeds it.
      State next = refine(within_budget(sol[i].lengths, eps[k]), seeds_of({&js_state, &cur[k]}, targets_.size()),
                          stream * 4096 + k * 16 + round);
      // Keep the better of the start (if it fits the budget) and the new point.
      const bool start_fits = cost(cur[k].L) <= eps[k] + 1e-12;
      if (round > 0 && !(next.e_task < (1.0 - o_.reweight_stop) * cur[k].e_task)) settled[k] = 1;
      if (!start_fits || next.e_task < cur[k].e_task ||
          (next.e_task == cur[k].e_task && cost(next.L) < cost(cur[k].L))) {
        cur[k] = std::move(next);
      }
    }
  }
  return cur;
}

// The starts' least-squares solves: by the sparse minimiser (bounds only) or
// by one batched Ipopt NLP (the torque limits too). With limits on the
// sparse path, the sparse optimum of a start that holds them at every pose
// is kept (a local optimum of the relaxed problem inside the limits is one of
// the constrained problem, its limits' multipliers zero); the starts whose
// optimum breaks one are solved again, from where they began, by Ipopt.
std::vector<JointSolution> StructureSolver::solve_starts(const std::vector<JointStart>& starts,
                                                         const JointNlpOptions& no) {
  std::vector<JointSolution> sol(starts.size());
  std::vector<std::size_t> by_nlp;
  if (sparse() || sparse_first()) {
    SparseJointOptions so;
    so.max_iterations = o_.nlp_max_iterations;
    so.deadline = deadline_;
    const auto t0 = Clock::now();
    pool_->run(starts.size(), [&](std::size_t i, int) { sol[i] = solve_joint_sparse(jp_, starts[i], so); });
    out_.summary.sparse_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
    out_.summary.sparse_solves += static_cast<int>(sol.size());
    for (const JointSolution& js : sol) out_.summary.sparse_iterations += js.iterations;
    for (std::size_t i = 0; i < sol.size() && sparse_first(); ++i) {
      if (!holds_limits(sol[i])) by_nlp.push_back(i);
    }
  } else {
    for (std::size_t i = 0; i < starts.size(); ++i) by_nlp.push_back(i);
  }
  if (by_nlp.empty()) return sol;
  std::vector<JointStart> again;
  std::vector<JointStart> hints;  // where the sparse minimiser took them
  for (std::size_t i : by_nlp) {
    again.push_back(starts[i]);
    if (sparse_first()) {
      JointStart at;
      at.lengths = sol[i].lengths;
      at.q = sol[i].q;
      hints.push_back(std::move(at));
    }
  }
  std::vector<JointSolution> nlp = solve_nlp(again, hints, no);
  for (std::size_t i = 0; i < by_nlp.size(); ++i) sol[by_nlp[i]] = std::move(nlp[i]);
  return sol;
}

// One batched Ipopt NLP of the starts. With a workcell its pairs are a
// working set: the NLP holds as rows the pairs within the margin at the
// starts (or where the sparse minimiser took them: hints); a start whose
// optimum breaks a pair left out is solved again with the pairs within the
// margin there added, at most kWorkingSetRounds times (what still breaks
// one is no pose of the design: recompute rejects it).
std::vector<JointSolution> StructureSolver::solve_nlp(const std::vector<JointStart>& starts,
                                                      const std::vector<JointStart>& hints, const JointNlpOptions& no) {
  const auto batch = [&](const JointProblem& jp, const std::vector<JointStart>& s) {
    const auto t0 = Clock::now();
    std::vector<JointSolution> out = solve_joint_nlp_batch(jp, s, no);
    out_.summary.nlp_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
    ++out_.summary.nlp_solves;  // one NLP for the batch
    out_.summary.nlp_iterations += out.empty() ? 0 : out.front().iterations;
    return out;
  };
  const ClearanceModel& all = limit_model_.clearances;
  if (problem_.workcell.empty()) return batch(jp_, starts);
  std::set<int> held;
  for (const auto* set : {&starts, &hints}) {
    for (const JointStart& s : *set) {
      for (int k : all.near_pairs(s.lengths, s.q)) held.insert(k);
    }
  }
  std::vector<JointSolution> sol(starts.size());
  std::vector<std::size_t> open(starts.size());
  std::iota(open.begin(), open.end(), std::size_t{0});
  for (int round = 0; round < kWorkingSetRounds && !open.empty(); ++round) {
    PoseConstraintModel model = limit_model_;
    model.clearances.pairs = std::vector<int>(held.begin(), held.end());
    JointProblem jp = jp_;
    jp.limits = &model;
    std::vector<JointStart> again;
    for (std::size_t i : open) again.push_back(starts[i]);
    std::vector<JointSolution> got = batch(jp, again);
    std::vector<std::size_t> broken;
    for (std::size_t k = 0; k < open.size(); ++k) {
      const std::vector<int> breaks = all.near_pairs(got[k].lengths, got[k].q, -kConstraintTolerance);
      bool new_pair = false;
      for (int p : breaks) new_pair |= !held.count(p);
      if (new_pair && round + 1 < kWorkingSetRounds) {
        for (int p : all.near_pairs(got[k].lengths, got[k].q)) held.insert(p);
        broken.push_back(open[k]);
      }
      sol[open[k]] = std::move(got[k]);
    }
    open = std::move(broken);
  }
  return sol;
}

// Whether every pose of a solution holds the structure's pose constraints.
bool StructureSolver::holds_limits(const JointSolution& sol) const {
  const std::optional<PoseConstraints> limits = limit_model_.at(sol.lengths);
  if (!limits) return true;
  for (const Eigen::VectorXd& q : sol.q) {
    if (limits->violation(q) > kConstraintTolerance) return false;
  }
  return true;
}

// L with its excess over the lower bounds scaled so that its length cost is
// at most eps.
std::vector<double> StructureSolver::within_budget(std::vector<double> L, double eps) const {
  scale_onto_budget(s_.reduced_bounds, s_.reduced_length_costs, eps, L);
  return L;
}

// The start of a sweep point: `from` shrunk to the budget, its joints
// re-solved by IK at the new lengths.
StructureSolver::State StructureSolver::shrunk(const State& from, double eps, std::uint64_t stream) {
  return refine(within_budget(from.L, eps), seeds_of({&from}, targets_.size()), stream);
}

// Least length cost at which every target is reached, from a state that reaches them.
std::optional<StructureSolver::State> StructureSolver::exact_reach(const State& from) {
  // With fewer joint variables than pose dimensions the equalities e_t = 0
  // outnumber the unknowns; the adaptive sweep finds that end instead.
  if (out_of_time() || chain_.num_joints() < 6) return std::nullopt;
  JointNlpOptions no;
  no.objective = JointObjective::kExactReach;
  no.max_iterations = 3 * o_.nlp_max_iterations;
  no.tolerance = 1e-10;
  no.deadline = deadline_;
  no.warm_start = true;
  no.print_level = o_.ipopt_print_level;
  no.ipopt_options = o_.ipopt_options;
  const auto t0 = Clock::now();
  const JointSolution js = solve_joint_nlp(jp_, from.L, from.q, no);
  out_.summary.nlp_time_s += std::chrono::duration<double>(Clock::now() - t0).count();
  ++out_.summary.nlp_solves;
  out_.summary.nlp_iterations += js.iterations;
  State js_state;
  js_state.L = js.lengths;
  js_state.q = js.q;
  State r = refine(js.lengths, seeds_of({&js_state, &from}, targets_.size()), kExactReach);
  if (r.e_task < reach_tol_ && cost(r.L) < cost(from.L)) return r;
  return std::nullopt;
}

// Initial states: a relative's solution (warm start), lengths scaled to the
// targets' distance at three scales, and seeded random ones; each with its
// joints by multi-start IK. Returned best first (by E_task).
std::vector<StructureSolver::State> StructureSolver::initial(const std::vector<Solution>& warm) {
  std::vector<std::vector<double>> candidates;
  std::vector<const Solution*> warm_of;
  for (const Solution& w : warm) {
    if (w.lengths.size() != s_.types.size()) continue;
    std::vector<double> L = reduce_lengths(s_, w.lengths);
    for (std::size_t m = 0; m < L.size(); ++m) {
      L[m] = std::clamp(L[m], s_.reduced_bounds[m].lower, s_.reduced_bounds[m].upper);
    }
    candidates.push_back(L);
    warm_of.push_back(&w);
  }
  for (double scale : {1.15, 0.8, 1.5}) {
    candidates.push_back(lengths_scaled_to(s_.reduced_bounds, problem_.reach(), scale));
    warm_of.push_back(nullptr);
  }
  for (int k = 0; k < o_.random_candidates; ++k) {
    // Half uniform (scaled), half skewed to the short end (u^3): good designs
    // often keep most modules at their shortest.
    std::vector<double> L;
    const double scale = rng_.uniform(0.3, 1.0);
    for (const auto& b : s_.reduced_bounds) {
      const double u = rng_.uniform();
      L.push_back(b.lower + (k % 2 == 0 ? scale * u : u * u * u) * (b.upper - b.lower));
    }
    candidates.push_back(L);
    warm_of.push_back(nullptr);
  }
  std::vector<State> states;
  for (std::size_t c = 0; c < candidates.size(); ++c) {
    std::vector<std::vector<Eigen::VectorXd>> seeds(targets_.size());
    if (warm_of[c] != nullptr && warm_of[c]->q.size() == targets_.size()) {
      for (std::size_t t = 0; t < targets_.size(); ++t) {
        if (warm_of[c]->q[t].size() == chain_.num_joints()) seeds[t].push_back(warm_of[c]->q[t]);
      }
    }
    states.push_back(refine(candidates[c], seeds, kInitial + c));
    if (out_of_time()) break;
  }
  std::stable_sort(states.begin(), states.end(), [](const State& a, const State& b) { return a.e_task < b.e_task; });
  return states;
}

// At a local minimum that misses targets, the worst targets' other IK
// branches (at the current lengths) are swapped in one at a time, all the
// alternatives re-solved in one batch; the best replaces the state while it
// improves.
StructureSolver::State StructureSolver::switch_branches(State cur, double eps) {
  const double threshold = o_.branch_threshold * static_cast<double>(targets_.size());
  for (int round = 0; round < o_.branch_rounds && cur.e_task >= reach_tol_ && cur.e_task < threshold && !out_of_time();
       ++round) {
    const model::Chain chain = problem_.make_chain(model::Design{s_.types, expand_lengths(s_, cur.L)});
    IkOptions ik = o_.ik;
    ik.seed = mix_seed(rng_seed(), kBranchIk + round);
    IkSolver solver(chain, ik, PoseConstraints::of(problem_, chain, {}, limit_model_.clearances.geometry));
    std::vector<std::size_t> order(targets_.size());
    for (std::size_t t = 0; t < order.size(); ++t) order[t] = t;
    std::stable_sort(order.begin(), order.end(),
                     [&](std::size_t a, std::size_t b) { return cur.errors[a] > cur.errors[b]; });
    std::vector<State> starts;
    const std::size_t tried = o_.branch_targets > 0 ? static_cast<std::size_t>(o_.branch_targets) : order.size();
    for (std::size_t i = 0; i < order.size() && i < tried; ++i) {
      const std::size_t t = order[i];
      if (cur.errors[t] < o_.ik.tolerance) break;
      int taken = 0;
      for (const IkLocalResult& alt : solver.local_optima(targets_[t], 4 * o_.ik.max_starts, t)) {
        if (taken >= o_.branch_alternatives) break;
        if ((alt.q - cur.q[t]).lpNorm<Eigen::Infinity>() < 0.1) continue;
        State s = cur;
        s.e_task += problem_.targets[t].counted(alt.error) - problem_.targets[t].counted(s.errors[t]);
        s.errors[t] = alt.error;
        s.q[t] = alt.q;
        starts.push_back(std::move(s));
        ++taken;
      }
    }
    if (starts.empty()) break;
    const std::vector<double> budgets(starts.size(), eps);
    std::vector<State> solved =
        solve_ls(std::move(starts), budgets, kBranchRounds + round, o_.top_tolerance, top_rounds());
    const auto best = std::min_element(solved.begin(), solved.end(),
                                       [](const State& a, const State& b) { return a.e_task < b.e_task; });
    for (const State& st : solved) add(st);
    if (!(best->e_task < cur.e_task - 1e-12)) break;
    cur = *best;
  }
  return cur;
}

void StructureSolver::add(const State& st) {
  const model::Design d{s_.types, expand_lengths(s_, st.L)};
  DesignResult r = recompute(problem_, d, st.q);
  all_.push_back(std::move(r));
  if (all_.back().e_task < reach_tol_) out_.reaches_all = true;
}

StructureFront StructureSolver::finish() {
  ParetoArchive<DesignResult> own({reach_tol_, 0.0});
  for (const DesignResult& r : all_) own.offer({r.e_task, r.e_design}, r);
  for (const auto& e : own.entries()) out_.points.push_back(e.value);
  std::sort(out_.points.begin(), out_.points.end(),
            [](const DesignResult& a, const DesignResult& b) { return a.e_design < b.e_design; });
  out_.summary.wall_time_s = std::chrono::duration<double>(Clock::now() - start_).count();
  out_.summary.timed_out = out_of_time();
  return std::move(out_);
}

}  // namespace rdopt::solver
