#include "solver/parallel/jobs.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "solver/parallel/byte_codec.hpp"
#include "solver/core/random.hpp"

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
  const StructureSolveOptions& o = j.options;
  w.i64(o.sweep_points);
  w.i64(o.adaptive_points);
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
  StructureSolveOptions& o = j.options;
  o.sweep_points = static_cast<int>(r.i64());
  o.adaptive_points = static_cast<int>(r.i64());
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
  job.options.time_budget = std::nullopt;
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
    job.options.time_budget = std::min(job.options.time_budget.value_or(left), left);
  }
  const CanonicalStructure s = canonicalize(model::parse_structure(job.canonical));
  if (!job.length_sums.empty()) {
    return encode(solve_structure_at_lengths(problem, s, job.length_sums, job.warm, job.options));
  }
  return encode(solve_structure(problem, s, job.options, job.warm));
}

}  // namespace rdopt::solver
