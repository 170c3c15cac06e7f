#include "rdopt/solver/parallel/jobs.hpp"

#include <algorithm>
#include <optional>
#include <stdexcept>

#include "rdopt/solver/parallel/byte_codec.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {

namespace {

template <class Job>
std::string encode_job(JobKind kind, const Job& job) {
  Encoder e;
  e(kind, job);
  return std::move(e.bytes());
}

template <class Job>
Job decode_job(JobKind kind, const std::string& bytes) {
  Decoder d(bytes);
  JobKind stored{};
  Job job{};
  d(stored);
  if (stored != kind) throw std::runtime_error("decode: a job of another kind");
  d(job);
  if (!d.at_end()) throw std::runtime_error("decode: trailing bytes after the job");
  return job;
}

std::string run_screen(const problems::Problem& problem, const ScreenJob& job) {
  ScreenReply reply;
  for (std::size_t i = 0; i < job.canonical.size(); ++i) {
    if (job.deadline && Clock::now() >= *job.deadline) break;
    const model::Structure types = StructureSpace::of(problem).parse(job.canonical[i]).types;
    reply.emplace_back();
    for (const auto& L : job.lengths[i]) {
      const model::Design d{types, L};
      const TaskSolution s = solve_task(problem, d, job.ik, job.deadline);
      if (!s.complete) break;
      reply.back().push_back(recompute(problem, d, s.q).e_task);
    }
    if (reply.back().size() < job.lengths[i].size()) {  // the deadline came mid-structure: not screened
      reply.pop_back();
      break;
    }
  }
  return encode_record(reply);
}

// Per design evaluated: its joint vector at every target.
using TrialsReply = std::vector<std::vector<Eigen::VectorXd>>;

std::string run_trials(const problems::Problem& problem, const TrialsJob& job) {
  TrialsReply reply;
  for (std::size_t i = 0; i < job.types.size(); ++i) {
    if (job.deadline && Clock::now() >= *job.deadline) break;
    TaskSolution s = solve_task(problem, {job.types[i], job.lengths.at(i)}, job.ik, job.deadline);
    if (!s.complete) break;  // past the deadline: this design and the rest are not in the reply
    reply.push_back(std::move(s.q));
  }
  return encode_record(reply);
}

std::string run_structure(const problems::Problem& problem, StructureJob job) {
  if (job.deadline) {
    const std::chrono::duration<double> left = std::max(*job.deadline - Clock::now(), Clock::duration::zero());
    job.run.time_budget = std::min(job.run.time_budget.value_or(left), left);
  }
  const CanonicalStructure s = StructureSpace::of(problem).parse(job.canonical);  // the held problem's structure
  const std::optional<problems::Problem> relaxed_copy =
      job.relaxed ? std::optional<problems::Problem>(relaxed(problem)) : std::nullopt;  // no copy otherwise
  const problems::Problem& solved = relaxed_copy ? *relaxed_copy : problem;
  if (!job.length_sums.empty()) {
    return encode(solve_structure_at_lengths(solved, s, job.length_sums, job.warm, job.options, job.run));
  }
  return encode(solve_structure(solved, s, job.options, job.warm, job.run));
}

}  // namespace

std::string encode(const StructureJob& job) { return encode_job(JobKind::kStructure, job); }
std::string encode(const ScreenJob& job) { return encode_job(JobKind::kScreen, job); }
std::string encode(const TrialsJob& job) { return encode_job(JobKind::kTrials, job); }

JobKind job_kind(const std::string& bytes) {
  Decoder d(bytes);
  JobKind kind{};
  d(kind);
  if (kind != JobKind::kStructure && kind != JobKind::kScreen && kind != JobKind::kTrials)
    throw std::runtime_error("decode: not a job");
  return kind;
}

StructureJob decode_structure_job(const std::string& bytes) {
  return decode_job<StructureJob>(JobKind::kStructure, bytes);
}
ScreenJob decode_screen_job(const std::string& bytes) { return decode_job<ScreenJob>(JobKind::kScreen, bytes); }
TrialsJob decode_trials_job(const std::string& bytes) { return decode_job<TrialsJob>(JobKind::kTrials, bytes); }

std::string encode(const StructureFront& front) {
  FrontReply reply{{}, front.reaches_all, front.summary};
  for (const DesignResult& p : front.points) {
    Solution s{p.design.lengths, {}};
    for (const TargetResult& t : p.targets) s.q.push_back(t.q);
    reply.points.push_back(std::move(s));
  }
  return encode_record(reply);
}

problems::Problem relaxed(const problems::Problem& problem) {
  problems::Problem p = problem;
  p.workcell = {};
  return p;
}

StructureFront decode_front(const std::string& bytes, const problems::Problem& problem, const CanonicalStructure& s) {
  const FrontReply reply = decode_record<FrontReply>(bytes);
  StructureFront f;
  f.structure = s;
  for (const Solution& p : reply.points) f.points.push_back(recompute(problem, {s.types, p.lengths}, p.q));
  f.reaches_all = reply.reaches_all;
  f.summary = reply.summary;
  return f;
}

std::vector<std::vector<DesignResult>> decode_screen(const std::string& bytes, const problems::Problem& problem,
                                                     const ScreenJob& job) {
  const ScreenReply reply = decode_record<ScreenReply>(bytes);
  if (reply.size() > job.canonical.size()) throw std::runtime_error("decode_screen: more structures than asked");
  std::vector<std::vector<DesignResult>> out;
  for (std::size_t i = 0; i < reply.size(); ++i) {
    if (reply[i].size() != job.lengths[i].size()) throw std::runtime_error("decode_screen: a structure's designs");
    const model::Structure types = StructureSpace::of(problem).parse(job.canonical[i]).types;
    out.emplace_back();
    for (std::size_t k = 0; k < reply[i].size(); ++k) {
      DesignResult r;
      r.design = {types, job.lengths[i][k]};
      r.e_task = reply[i][k];
      r.e_design = model::e_design(*problem.catalog, r.design);
      out[i].push_back(std::move(r));
    }
  }
  return out;
}

std::vector<DesignResult> decode_trials(const std::string& bytes, const problems::Problem& problem,
                                        const TrialsJob& job) {
  const TrialsReply reply = decode_record<TrialsReply>(bytes);
  if (reply.size() > job.types.size()) throw std::runtime_error("decode_trials: more designs than asked");
  std::vector<DesignResult> out;
  for (std::size_t i = 0; i < reply.size(); ++i)
    out.push_back(recompute(problem, {job.types[i], job.lengths[i]}, reply[i]));
  return out;
}

std::string job_key(const std::string& bytes) {
  if (job_kind(bytes) == JobKind::kTrials) {
    TrialsJob job = decode_trials_job(bytes);
    job.deadline = std::nullopt;
    return encode(job);
  }
  if (job_kind(bytes) == JobKind::kScreen) {
    ScreenJob job = decode_screen_job(bytes);
    job.deadline = std::nullopt;
    return encode(job);
  }
  StructureJob job = decode_structure_job(bytes);
  job.run.time_budget = std::nullopt;
  job.deadline = std::nullopt;
  return encode(job);
}

std::string run_job(const problems::Problem& problem, const std::string& bytes) {
  if (job_kind(bytes) == JobKind::kTrials) return run_trials(problem, decode_trials_job(bytes));
  if (job_kind(bytes) == JobKind::kScreen) return run_screen(problem, decode_screen_job(bytes));
  return run_structure(problem, decode_structure_job(bytes));
}

}  // namespace rdopt::solver
