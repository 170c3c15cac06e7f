#include "rdopt/solver/search/enumerate.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/parallel/job_runner.hpp"
#include "rdopt/solver/parallel/jobs.hpp"
#include "rdopt/solver/search/known_structures.hpp"
#include "rdopt/solver/search/planning.hpp"
#include "rdopt/solver/support/require.hpp"

namespace rdopt::solver {

StructureSolveOptions thorough_solve_options() {
  StructureSolveOptions o;
  o.sweep_points = 10;
  o.adaptive_points = 10;
  o.reweight_rounds = 2;
  o.random_candidates = 8;
  o.top_starts = 5;
  o.branch_rounds = 3;
  o.branch_alternatives = 4;
  o.ik.max_starts = 12;
  o.large_task_starts = o.ik.max_starts;  // thorough on every task
  return o;
}

StructureSolveOptions thorough_polish_options() {
  StructureSolveOptions o = thorough_solve_options();
  o.reweight_rounds = 6;
  return o;
}

void EnumerateOptions::validate() const {
  run.validate();
  const Require require("EnumerateOptions");
  require(batch >= 1, "batch must be at least 1");
  require(parts >= 1 && part >= 0 && part < parts, "part must be from 0 to parts - 1");
  require(fill_rounds >= 0, "fill_rounds must not be negative");
  require(fill_jobs >= 1, "fill_jobs must be at least 1");
  require(std::all_of(bound_front.begin(), bound_front.end(),
                      [](const Point2& p) { return std::isfinite(p[0]) && std::isfinite(p[1]); }),
          "bound_front's points must be finite");
  solve.validate();
  polish.validate();
}

namespace {

class Enumeration {
 public:
  Enumeration(const problems::Problem& problem, const EnumerateOptions& o)
      : problem_(problem),
        o_(o),
        all_(StructureSpace::of(problem).all_canonical_structures(problem.num_modules)),
        runner_(problem, o.run.workers, o.run.store, o.run.worker_silence_limit_s, o.run.pool),
        known_(problem.catalog, task_tolerance(problem, o.solve.ik.tolerance), problem.reference_point),
        relax_(o.relaxation_bound && !problem.workcell.empty()),
        relaxed_(relaxed(problem)) {
    known_.add_bound_points(o.bound_front);
    out_.total = all_.size();
    keep_part(all_, o);
    out_.in_part = all_.size();
  }

  EnumerationResult run() {
    bool stopped = false;
    while (next_ < all_.size() && !stopped) stopped = !solve_batch();
    for (int round = 0; round < o_.fill_rounds && !stopped; ++round) {
      const std::vector<StructureJob> jobs = plan_round(round);
      if (jobs.empty()) break;  // no gap left
      stopped = !fill(jobs);
    }
    out_.complete = !stopped;
    out_.search.stopped_early = stopped;
    sync();
    return std::move(out_);
  }

 private:
  // The next `batch` structures the front's bounds do not rule out, solved.
  bool solve_batch() {
    std::vector<const CanonicalStructure*> batch;
    while (next_ < all_.size() && batch.size() < static_cast<std::size_t>(o_.batch)) {
      std::vector<const CanonicalStructure*> more;
      while (next_ < all_.size() && batch.size() + more.size() < static_cast<std::size_t>(o_.batch)) {
        const CanonicalStructure& s = all_[next_++];
        if (known_.dominated_by_bound(s)) {
          ++out_.pruned;
        } else {
          more.push_back(&s);
        }
      }
      for (const CanonicalStructure* s : relax_ ? not_ruled_out_by_relaxation(more) : more) batch.push_back(s);
    }
    if (batch.empty()) return true;
    std::vector<std::string> jobs;
    for (const CanonicalStructure* s : batch) jobs.push_back(structure_job(*s));
    const long long stored_before = runner_.from_store();
    // Spares are the next batch's likely jobs; with the relaxation that batch
    // is known only once its relaxed fronts are in.
    const std::vector<std::string> replies =
        runner_.run(jobs, std::nullopt, relax_ ? std::vector<std::string>{} : likely_next_batch());
    const auto resumed = static_cast<std::size_t>(runner_.from_store() - stored_before);
    out_.resumed += resumed;
    out_.solved += batch.size() - resumed;
    for (std::size_t k = 0; k < batch.size(); ++k) {
      const std::string key = batch[k]->key();
      known_.add_structure(key, decode_front(replies[k], problem_, *batch[k]), batch_no_, elapsed(), out_.search);
    }
    return finish_batch();
  }

  std::string structure_job(const CanonicalStructure& s, bool without_workcell = false) const {
    StructureJob job{s.key(),
                     known_.warm_starts(s, false),
                     {},
                     o_.solve,
                     {.seed = mix_seed(o_.run.seed, stable_hash(s.key()))},
                     without_workcell};
    return encode(job);
  }

  // The structures whose front without the workcell (solved first, far
  // cheaper) leaves a point the held front could add: the others are pruned.
  std::vector<const CanonicalStructure*> not_ruled_out_by_relaxation(
      const std::vector<const CanonicalStructure*>& structures) {
    std::vector<std::string> jobs;
    for (const CanonicalStructure* s : structures) jobs.push_back(structure_job(*s, true));
    const std::vector<std::string> replies = runner_.run(jobs);
    std::vector<const CanonicalStructure*> kept;
    for (std::size_t k = 0; k < structures.size(); ++k) {
      if (known_.dominated_by_relaxation(*structures[k], decode_front(replies[k], relaxed_, *structures[k]))) {
        ++out_.pruned_by_relaxation;
      } else {
        kept.push_back(structures[k]);
      }
    }
    return kept;
  }

  // The next batch as the front before this one's results would make it: its
  // jobs differ only where this batch's results prune a structure or give it
  // a nearer relative to start from.
  std::vector<std::string> likely_next_batch() const {
    std::vector<std::string> jobs;
    for (std::size_t i = next_; o_.spares && i < all_.size() && jobs.size() < static_cast<std::size_t>(o_.batch); ++i) {
      if (!known_.dominated_by_bound(all_[i])) jobs.push_back(structure_job(all_[i]));
    }
    return jobs;
  }

  // Gap fills on the front's structures and the polish of every front
  // structure's unconstrained end not polished yet.
  std::vector<StructureJob> plan_round(int round) {
    const DensifyLimits limits{.fill_jobs = static_cast<std::size_t>(o_.fill_jobs), .polish_jobs = all_.size()};
    const DensifyRound r =
        plan_densify_round(known_, problem_, memory_, limits, o_.solve, o_.polish, o_.run.seed + round);
    out_.polished += r.polishes.size();
    return r.jobs();
  }

  bool fill(const std::vector<StructureJob>& fills) {
    ++out_.fill_rounds;
    std::vector<std::string> jobs;
    for (const StructureJob& j : fills) jobs.push_back(encode(j));
    const long long stored_before = runner_.from_store();
    const std::vector<std::string> replies = runner_.run(jobs);
    out_.fills_resumed += static_cast<std::size_t>(runner_.from_store() - stored_before);
    for (std::size_t k = 0; k < fills.size(); ++k) {
      const std::size_t id = *known_.find(fills[k].canonical);
      known_.add_points(id, decode_front(replies[k], problem_, known_[id].structure), batch_no_, elapsed(),
                        out_.search);
    }
    return finish_batch();
  }

  // History and progress after a batch; false: the caller stops the run.
  bool finish_batch() {
    SearchResult& s = out_.search;
    s.evaluations = static_cast<long long>(s.structures.size());
    s.history.push_back({elapsed(), static_cast<long long>(s.trials.size()), s.evaluations,
                         known_.archive().hypervolume(problem_.reference_point)});
    ++batch_no_;
    if (!o_.run.on_progress) return true;
    const SearchProgress p{elapsed(),
                           0.0,
                           static_cast<long long>(s.structures.size() + out_.pruned + out_.pruned_by_relaxation),
                           static_cast<long long>(all_.size()),
                           static_cast<long long>(s.structures.size()),
                           known_.archive().size(),
                           s.history.back().hypervolume,
                           runner_.from_store(),
                           [this]() -> const SearchResult& {
                             sync();
                             return out_.search;
                           }};
    return o_.run.on_progress(p);
  }

  void sync() {
    out_.search.archive = known_.front();
    out_.search.evaluations = static_cast<long long>(out_.search.structures.size());
    out_.search.from_store = runner_.from_store();
    out_.search.workers = runner_.workers();
    out_.search.worker_busy_s = runner_.usage().busy_s;
    out_.search.reply_wait_s = runner_.usage().wait_s;
    out_.spares_run = runner_.spares_run();
    out_.spares_used = runner_.spares_used();
    out_.search.wall_time_s = elapsed();
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }

  // Keeps the structures of part o.part of o.parts (all of them for one part).
  static void keep_part(std::vector<CanonicalStructure>& all, const EnumerateOptions& o) {
    if (o.parts == 1) return;
    std::vector<CanonicalStructure> mine;
    for (std::size_t i = static_cast<std::size_t>(o.part); i < all.size(); i += static_cast<std::size_t>(o.parts)) {
      mine.push_back(std::move(all[i]));
    }
    all = std::move(mine);
  }

  const problems::Problem& problem_;
  const EnumerateOptions o_;
  std::vector<CanonicalStructure> all_;  // this part's (set once, in the constructor)
  JobRunner runner_;
  KnownStructures known_;
  const bool relax_;                 // structures are first solved without the workcell
  const problems::Problem relaxed_;  // the problem without it
  FillMemory memory_;
  EnumerationResult out_;
  std::size_t next_ = 0;  // the next structure of all_ to solve
  int batch_no_ = 0;
  Clock::time_point start_ = Clock::now();
};

}  // namespace

EnumerationResult enumerate_structures(const problems::Problem& problem, const EnumerateOptions& options) {
  options.validate();
  return Enumeration(problem, options).run();
}

}  // namespace rdopt::solver
