#include "solver/structure_job.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/process_pool.hpp"
#include "solver/random.hpp"

namespace rdopt::solver {

namespace {
// A job's optional deadline: the last field, present only when set.
void write_deadline(ByteWriter& w, const std::optional<std::chrono::steady_clock::time_point>& d) {
  if (d) w.i64(static_cast<long long>(d->time_since_epoch().count()));
}
std::optional<std::chrono::steady_clock::time_point> read_deadline(ByteReader& r) {
  if (r.at_end()) return std::nullopt;
  return std::chrono::steady_clock::time_point(std::chrono::steady_clock::duration(r.i64()));
}
}  // namespace

std::string encode(const ScreenJob& j) {
  ByteWriter w;
  w.str("screen");
  w.i64(static_cast<long long>(j.canonical.size()));
  for (std::size_t i = 0; i < j.canonical.size(); ++i) {
    w.str(j.canonical[i]);
    w.i64(static_cast<long long>(j.lengths[i].size()));
    for (const auto& L : j.lengths[i]) w.f64s(L.data(), L.size());
  }
  w.i64(j.ik.max_starts);
  w.f64(j.ik.tolerance);
  w.i64(static_cast<long long>(j.ik.seed));
  w.i64(static_cast<long long>(j.ik.backend));
  write_deadline(w, j.deadline);
  return w.bytes();
}

namespace {

// The fields after encode's "screen" tag.
ScreenJob decode_screen_job(ByteReader& r) {
  ScreenJob j;
  const long long n = r.i64();
  for (long long i = 0; i < n; ++i) {
    j.canonical.push_back(r.str());
    j.lengths.emplace_back();
    const long long k = r.i64();
    for (long long c = 0; c < k; ++c) j.lengths.back().push_back(r.f64s());
  }
  j.ik.max_starts = static_cast<int>(r.i64());
  j.ik.tolerance = r.f64();
  j.ik.seed = static_cast<std::uint64_t>(r.i64());
  j.ik.backend = static_cast<IkBackend>(r.i64());
  j.deadline = read_deadline(r);
  return j;
}

std::string run_screen(const problems::Problem& problem, ByteReader& r) {
  const ScreenJob job = decode_screen_job(r);
  ByteWriter w;
  const auto targets = problem.target_poses();
  for (std::size_t i = 0; i < job.canonical.size(); ++i) {
    if (job.deadline && std::chrono::steady_clock::now() >= *job.deadline) break;
    const model::Structure types = canonicalize(model::parse_structure(job.canonical[i])).types;
    for (const auto& L : job.lengths[i]) {
      const TaskSolution sol = solve_task(problem.make_chain({types, L}), targets, job.ik);
      w.i64(static_cast<long long>(sol.q.size()));
      for (const auto& q : sol.q) w.f64s(q.data(), static_cast<std::size_t>(q.size()));
    }
  }
  return w.bytes();
}

}  // namespace

std::vector<std::vector<DesignResult>> decode_screen(const std::string& bytes, const problems::Problem& problem,
                                                     const ScreenJob& job) {
  ByteReader r(bytes);
  std::vector<std::vector<DesignResult>> out;
  for (std::size_t i = 0; i < job.canonical.size() && !r.at_end(); ++i) {
    out.emplace_back();
    const model::Structure types = canonicalize(model::parse_structure(job.canonical[i])).types;
    for (const auto& L : job.lengths[i]) {
      std::vector<Eigen::VectorXd> q;
      const long long nt = r.i64();
      for (long long t = 0; t < nt; ++t) {
        const std::vector<double> v = r.f64s();
        q.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
      }
      out[i].push_back(recompute(problem, {types, L}, q));
    }
  }
  return out;
}

std::string encode(const StructureJob& j) {
  ByteWriter w;
  w.str(j.canonical);
  w.f64s(j.length_sums.data(), j.length_sums.size());
  w.i64(static_cast<long long>(j.warm.size()));
  for (const WarmStart& ws : j.warm) {
    w.f64s(ws.lengths.data(), ws.lengths.size());
    w.i64(static_cast<long long>(ws.q.size()));
    for (const auto& q : ws.q) w.f64s(q.data(), static_cast<std::size_t>(q.size()));
  }
  const InnerOptions& o = j.inner;
  w.i64(o.sweep_points);
  w.i64(o.refine_points);
  w.i64(o.reweight_rounds);
  w.i64(o.top_reweight_rounds);
  w.f64(o.reweight_delta);
  w.f64(o.reweight_stop);
  w.i64(o.random_candidates);
  w.i64(o.nlp_max_iterations);
  w.f64(o.nlp_tolerance);
  w.f64(o.top_tolerance);
  w.i64(o.top_starts);
  w.i64(o.branch_rounds);
  w.i64(o.branch_targets);
  w.i64(o.branch_alternatives);
  w.f64(o.branch_threshold);
  w.i64(o.ik.max_starts);
  w.f64(o.ik.tolerance);
  w.i64(static_cast<long long>(o.ik.backend));
  w.f64(o.time_budget ? o.time_budget->count() : -1.0);
  w.i64(static_cast<long long>(o.seed));
  write_deadline(w, j.deadline);
  return w.bytes();
}

StructureJob decode_job(const std::string& bytes) {
  ByteReader r(bytes);
  StructureJob j;
  j.canonical = r.str();
  j.length_sums = r.f64s();
  const long long nw = r.i64();
  for (long long k = 0; k < nw; ++k) {
    WarmStart ws;
    ws.lengths = r.f64s();
    const long long nt = r.i64();
    for (long long t = 0; t < nt; ++t) {
      const std::vector<double> q = r.f64s();
      ws.q.push_back(Eigen::Map<const Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(q.size())));
    }
    j.warm.push_back(std::move(ws));
  }
  InnerOptions& o = j.inner;
  o.sweep_points = static_cast<int>(r.i64());
  o.refine_points = static_cast<int>(r.i64());
  o.reweight_rounds = static_cast<int>(r.i64());
  o.top_reweight_rounds = static_cast<int>(r.i64());
  o.reweight_delta = r.f64();
  o.reweight_stop = r.f64();
  o.random_candidates = static_cast<int>(r.i64());
  o.nlp_max_iterations = static_cast<int>(r.i64());
  o.nlp_tolerance = r.f64();
  o.top_tolerance = r.f64();
  o.top_starts = static_cast<int>(r.i64());
  o.branch_rounds = static_cast<int>(r.i64());
  o.branch_targets = static_cast<int>(r.i64());
  o.branch_alternatives = static_cast<int>(r.i64());
  o.branch_threshold = r.f64();
  o.ik.max_starts = static_cast<int>(r.i64());
  o.ik.tolerance = r.f64();
  o.ik.backend = static_cast<IkBackend>(r.i64());
  const double budget = r.f64();
  o.time_budget = budget > 0 ? std::optional(std::chrono::duration<double>(budget)) : std::nullopt;
  o.seed = static_cast<std::uint64_t>(r.i64());
  j.deadline = read_deadline(r);
  return j;
}

std::string encode(const StructureFront& f) {
  ByteWriter w;
  w.i64(static_cast<long long>(f.points.size()));
  for (const DesignResult& p : f.points) {
    w.f64s(p.design.lengths.data(), p.design.lengths.size());
    w.i64(static_cast<long long>(p.targets.size()));
    for (const TargetResult& t : p.targets) w.f64s(t.q.data(), static_cast<std::size_t>(t.q.size()));
  }
  w.i64(f.nlp_solves);
  w.i64(f.nlp_iterations);
  w.f64(f.nlp_time_s);
  w.f64(f.ik_time_s);
  w.f64(f.wall_time_s);
  w.i64(f.timed_out ? 1 : 0);
  w.i64(f.reaches_all ? 1 : 0);
  return w.bytes();
}

StructureFront decode_front(const std::string& bytes, const problems::Problem& problem, const CanonicalStructure& s) {
  ByteReader r(bytes);
  StructureFront f;
  f.structure = s;
  const long long n = r.i64();
  for (long long k = 0; k < n; ++k) {
    model::Design d{s.types, r.f64s()};
    std::vector<Eigen::VectorXd> q;
    const long long nt = r.i64();
    for (long long t = 0; t < nt; ++t) {
      const std::vector<double> v = r.f64s();
      q.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
    }
    f.points.push_back(recompute(problem, d, q));
  }
  f.nlp_solves = static_cast<int>(r.i64());
  f.nlp_iterations = static_cast<int>(r.i64());
  f.nlp_time_s = r.f64();
  f.ik_time_s = r.f64();
  f.wall_time_s = r.f64();
  f.timed_out = r.i64() != 0;
  f.reaches_all = r.i64() != 0;
  return f;
}

std::string job_key(const std::string& bytes) {
  {
    ByteReader r(bytes);
    if (r.str() == "screen") {  // without its deadline
      ScreenJob j = decode_screen_job(r);
      j.deadline = std::nullopt;
      return encode(j);
    }
  }
  StructureJob job = decode_job(bytes);
  job.inner.time_budget = std::nullopt;
  job.deadline = std::nullopt;
  return encode(job);
}

std::string run_structure_job(const problems::Problem& problem, const std::string& bytes) {
  {
    ByteReader r(bytes);
    if (r.str() == "screen") return run_screen(problem, r);
  }
  StructureJob job = decode_job(bytes);
  if (job.deadline) {
    const std::chrono::duration<double> left =
        std::max(*job.deadline - std::chrono::steady_clock::now(), std::chrono::steady_clock::duration::zero());
    job.inner.time_budget = std::min(job.inner.time_budget.value_or(left), left);
  }
  const CanonicalStructure s = canonicalize(model::parse_structure(job.canonical));
  if (!job.length_sums.empty()) {
    return encode(solve_structure_at_lengths(problem, s, job.length_sums, job.warm, job.inner));
  }
  return encode(solve_structure(problem, s, job.inner, job.warm));
}

namespace {
WarmStart warm_of(const DesignResult& p) {
  WarmStart w;
  w.lengths = p.design.lengths;
  for (const TargetResult& t : p.targets) w.q.push_back(t.q);
  return w;
}
}  // namespace

std::vector<StructureJob> plan_gap_fills(const StructureArchive& archive, const problems::Problem& problem,
                                         const std::vector<CanonicalStructure>& structure_of_id,
                                         std::map<std::size_t, std::set<long long>>& tried, std::size_t max_jobs,
                                         const InnerOptions& inner, std::uint64_t seed,
                                         const std::vector<std::vector<double>>& own_lengths) {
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
  // From a front point, a total length `step` away in direction `dir` (-1:
  // shorter, +1: longer), clamped into the structure's range; where that
  // length was tried already (its point was dominated, or is on the front),
  // half the step, and so on: repeated over generations this bisects towards
  // the point, so a curve that is steep next to it (most of its drop within a
  // few millimetres of the unconstrained end) is still sampled there.
  auto propose = [&](const StructureArchive::Entry* from, int dir, double step) {
    const std::size_t id = from->value.second;
    const CanonicalStructure& s = structure_of_id.at(id);
    double lo = 0, hi = 0;
    for (const auto& b : s.reduced_bounds) lo += b.lower, hi += b.upper;
    const double L = model::total_length(from->value.first.design);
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
    if (const std::size_t id = b->value.second; id < own_lengths.size()) {
      const double Lb = model::total_length(b->value.first.design);
      const std::vector<double>& own = own_lengths[id];  // ascending
      const auto it = std::lower_bound(own.begin(), own.end(), Lb - 1e-4);
      if (it != own.begin()) reach_back = std::max(reach_back, Lb - *(it - 1));
    }
    propose(b, -1, 0.5 * reach_back);
    propose(a, +1, 0.5 * std::min(dd, 1.0));
    const bool full = jobs.size() >= max_jobs &&
                      std::all_of(jobs.begin(), jobs.end(), [](const auto& j) { return j.second.length_sums.size() >= 16; });
    if (full) break;
  }
  std::vector<StructureJob> out;
  for (auto& [id, job] : jobs) {
    if (job.length_sums.empty()) continue;
    job.inner = inner;
    job.inner.seed = mix_seed(seed, std::hash<std::string>{}(job.canonical) + job.length_sums.size());
    out.push_back(std::move(job));
  }
  return out;
}

std::vector<StructureJob> plan_polish(const StructureArchive& archive, const problems::Problem& problem,
                                      const std::vector<CanonicalStructure>& structure_of_id,
                                      std::set<std::size_t>& polished, std::size_t max_jobs, double task_tol,
                                      const InnerOptions& inner, std::uint64_t seed) {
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
    job.inner = inner;
    job.inner.seed = mix_seed(seed, std::hash<std::string>{}(job.canonical) + 0x504f4c);  // "POL"
    out.push_back(std::move(job));
  }
  return out;
}

}  // namespace rdopt::solver
