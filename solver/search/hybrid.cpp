#include "rdopt/solver/search/hybrid.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <string>

#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/pareto/pareto.hpp"
#include "rdopt/solver/parallel/job_runner.hpp"
#include "rdopt/solver/parallel/jobs.hpp"
#include "rdopt/solver/search/breeding.hpp"
#include "rdopt/solver/search/known_structures.hpp"
#include "rdopt/solver/search/planning.hpp"
#include "rdopt/solver/search/prescreen.hpp"
#include "rdopt/solver/search/screening.hpp"
#include "rdopt/solver/support/require.hpp"

namespace rdopt::solver {

namespace {

double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

Clock::time_point in_seconds(double s) {
  return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s));
}

/// A structure a generation solves: the genome it was bred as, its canonical form.
struct Candidate {
  model::Structure genome;
  CanonicalStructure structure;
};

/// What one generation solves, its jobs run (and replied to) in this order:
/// the new structures' solves, then the densifying round's fills and polishes.
struct GenerationPlan {
  std::vector<Candidate> children;
  DensifyRound densify;
  std::vector<std::string> jobs;  // encoded once: a spare and the job it runs ahead for are the same bytes
  bool empty() const { return children.empty() && densify.fills.empty() && densify.polishes.empty(); }
};

/// The run's budget: wall time (with what earlier sessions of a resumed run
/// spent) and structures solved.
class RunBudget {
 public:
  RunBudget(const Budget& budget, double offset_s) : budget_(budget), clock_(offset_s) {}

  double elapsed() const { return clock_.elapsed(); }
  SessionClock& clock() { return clock_; }
  bool timed() const { return budget_.seconds.has_value(); }
  double seconds() const { return budget_.seconds.value_or(0.0); }
  long long structures() const { return budget_.count; }
  bool out_of_time() const { return timed() && elapsed() >= *budget_.seconds; }
  bool out_of_structures(std::size_t solved) const {
    return budget_.count > 0 && static_cast<long long>(solved) >= budget_.count;
  }
  /// `wanted`, or fewer where the structure budget ends first.
  std::size_t structures_left(std::size_t solved, std::size_t wanted) const {
    if (budget_.count <= 0) return wanted;
    const auto max = static_cast<std::size_t>(budget_.count);
    return std::min(wanted, max - std::min(solved, max));
  }
  /// Screening (per-pose IK, its cost proportional to the targets) takes at
  /// most half the run's time left.
  std::optional<Clock::time_point> screen_deadline() const {
    if (!timed()) return std::nullopt;
    return in_seconds(0.5 * std::max(0.0, *budget_.seconds - elapsed()));
  }
  /// When the jobs still running are stopped: half a second past the run's end.
  std::optional<Clock::time_point> stop_at() const {
    if (!timed()) return std::nullopt;
    return in_seconds(std::max(0.0, *budget_.seconds - elapsed()) + 0.5);
  }
  /// A job never runs past the run's end by much, also when it waits in the
  /// pool's queue (its deadline).
  void cap(StructureJob& job, double job_limit_s) const {
    if (!timed()) return;
    const double left = std::max(0.05, *budget_.seconds - elapsed());
    job.run.time_budget = std::chrono::duration<double>(std::min(job_limit_s, left));
    job.deadline = in_seconds(left);
  }

 private:
  Budget budget_;
  SessionClock clock_;
};

class HybridSearch {
 public:
  HybridSearch(const problems::Problem& problem, const HybridOptions& o)
      : problem_(problem),
        o_(normalized(o)),
        space_(StructureSpace::of(problem)),
        budget_(o_.budget, o.run.elapsed_offset_s),
        runner_(problem, o.run.workers, o.run.store, o.run.worker_silence_limit_s, o.run.pool),
        known_(problem.catalog, task_tolerance(problem, o.ik.tolerance), problem.reference_point),
        breeder_(space_, problem.num_modules, o.crossover_prob, mix_seed(o.run.seed, streams::kHybridBreeding)),
        screening_(problem, screening_ik(problem, o_), o.run.seed),
        prescreen_(problem, space_, prescreen_policy(o_)),
        batch_(static_cast<std::size_t>(o.batch_in_force())) {
    runner_.set_clock(&budget_.clock());
  }
  HybridSearch(const HybridSearch&) = delete;  // the runner holds its budget's clock
  HybridSearch& operator=(const HybridSearch&) = delete;

  // From generation plan_ahead_from on, generation g + 1 is planned while g
  // runs, from the replies of generations 0..g-1 only (taken whole, in job
  // order), so no worker waits for g's last job or for the bookkeeping
  // between generations: g + 1's jobs are g's spares (JobRunner), run by
  // workers g leaves free and left running while g's replies are taken.
  // What a plan sees never depends on when a reply arrived: the same seed,
  // work budget and batch give the same front on any number of workers.
  SearchResult run() {
    SearchResult out;
    try {
      std::optional<GenerationPlan> now = plan_next(0, out);
      for (int generation = 0; now && !budget_.out_of_time(); ++generation) {
        const bool ahead = generation >= o_.plan_ahead_from;
        std::optional<GenerationPlan> next = ahead ? plan_next(generation + 1, out) : std::nullopt;
        run_generation(*now, next ? next->jobs : std::vector<std::string>{}, generation, out);
        if (!report_progress(out)) {
          out.stopped_early = true;
          break;
        }
        now = ahead ? std::move(next) : plan_next(generation + 1, out);
      }
    } catch (const PoolStopped&) {
      // The time is up (in a generation or a screening): the replies received were taken, the jobs running abandoned.
    }
    sync(out);
    return out;
  }

 private:
  // The plan of `generation` from what is known now, beside the structures
  // still in flight; nullopt once there is nothing left to do (past the
  // structure budget or with every structure solved only gap filling, for
  // final_fill_rounds generations).
  std::optional<GenerationPlan> plan_next(int generation, SearchResult& out) {
    const auto t_plan = Clock::now();
    const bool fill_only = budget_.out_of_structures(known_.size() + in_flight_.size()) || exhausted_;
    if (fill_only && final_rounds_++ >= o_.final_fill_rounds) return std::nullopt;
    GenerationPlan plan = plan_generation(generation, fill_only, out);
    if (plan.empty()) return std::nullopt;
    for (const Candidate& c : plan.children) in_flight_.insert(c.structure.key());
    plan.jobs = encode_jobs(plan);
    out.sampling_time_s += seconds_since(t_plan);
    return plan;
  }

  // Runs a generation's jobs (`spares`: the next one's) and takes their replies.
  void run_generation(const GenerationPlan& plan, const std::vector<std::string>& spares, int generation,
                      SearchResult& out) {
    const auto t_eval = Clock::now();
    const JobRunner::Batch batch = runner_.run_until(plan.jobs, budget_.stop_at(), spares);  // stopped: what came back
    out.evaluation_time_s += seconds_since(t_eval);
    const auto t_take = Clock::now();
    take(plan, batch.replies, generation, budget_.elapsed(), out);
    ranking_ = rank(known_, problem_.reference_point, static_cast<std::size_t>(o_.population));
    record_history(out);
    out.sampling_time_s += seconds_since(t_take);
    if (batch.stopped) throw PoolStopped("the run's time is up");
  }

  static PrescreenPolicy prescreen_policy(const HybridOptions& o) {
    return {.max_dof = o.prescreen_max_dof,
            .max_structures = o.prescreen_max_structures,
            .generation = o.prescreen_generation,
            .by_level = o.prescreen_by_level,
            .starts = o.prescreen_starts,
            .level_pose_solves = o.prescreen_level_pose_solves,
            .rescreen = o.prescreen_rescreen,
            .relative_max_dof = o.prescreen_relative_max_dof,
            .ik_max_starts = o.ik.max_starts};
  }

  // The screening's per-pose IK: o.ik, with fewer starts on large tasks.
  static IkOptions screening_ik(const problems::Problem& problem, const HybridOptions& o) {
    IkOptions ik = o.ik;
    if (o.solve.large_task(problem.targets.size())) ik.max_starts = std::min(ik.max_starts, o.large_task_screen_starts);
    return ik;
  }

  // Every solve's per-pose IK is o.ik, its NLP path o.nlp. A run without a time budget has no
  // wall-clock limit anywhere (RunBudget::cap sets none): its solves end by
  // their iteration and start limits, so its front is the same on any machine.
  static HybridOptions normalized(HybridOptions o) {
    o.budget = o.budget.normalized();
    o.solve.ik = o.polish.ik = o.fill.ik = o.ik;
    o.solve.nlp = o.polish.nlp = o.fill.nlp = o.nlp;
    return o;
  }

  // ---- planning a generation -------------------------------------------------

  GenerationPlan plan_generation(int generation, bool fill_only, SearchResult& out) {
    GenerationPlan plan;
    const std::size_t wanted = generation == 0 ? std::max<std::size_t>(batch_, o_.population) : batch_;
    const std::size_t count = fill_only ? 0 : budget_.structures_left(known_.size() + in_flight_.size(), wanted);
    if (generation == 0) {
      plan.children = first_generation(count);
    } else if (count > 0) {
      plan.children = screened_children(count, generation, out);
    }
    if (count > 0 && plan.children.empty()) exhausted_ = true;
    if (generation > 0) plan_fills(plan);
    return plan;
  }

  // Every structure with at most one joint variable (cheap, and their curves
  // hold the low bands of every front), then random and bred ones. In the
  // physical space (loads or a workcell) that level holds every joint type
  // at every position, as many as a generation: only its cheapest half is
  // taken, or a task that needs several joints starts with none of them.
  std::vector<Candidate> first_generation(std::size_t count) {
    std::vector<Candidate> children;
    std::set<std::string> taken;
    const std::size_t low = space_.equivalence() == Equivalence::kPhysical ? count / 2 : count;
    for (const CanonicalStructure& c : space_.canonical_structures(problem_.num_modules, 1)) {
      if (children.size() >= low) break;
      taken.insert(c.key());
      children.push_back({c.types, c});
    }
    for (Candidate& c : breed(count - children.size(), std::move(taken))) children.push_back(std::move(c));
    return children;
  }

  // Structures not solved, in flight, ruled out or `taken` yet; ruled out when
  // the front dominates their best conceivable point.
  std::vector<Candidate> breed(std::size_t count, std::set<std::string> taken = {}) {
    std::vector<Candidate> out;
    for (std::size_t attempt = 0; out.size() < count && attempt < 200 * count; ++attempt) {
      const bool random = ranking_.parents.empty() || attempt > 100 * count;
      model::Structure g = random ? breeder_.random_genome() : breeder_.child(ranking_, known_);
      CanonicalStructure c = space_.canonicalize(g);
      const std::string key = c.key();
      if (known_.contains(key) || in_flight_.count(key) != 0 || ruled_out_.count(key) != 0 || !taken.insert(key).second)
        continue;
      if (known_.dominated_by_bound(c)) {
        ruled_out_.insert(key);
        continue;
      }
      out.push_back({std::move(g), std::move(c)});
    }
    return out;
  }

  // screen_factor times more children than solved are bred and screened; the
  // pre-screened structures not solved yet compete with them (choose_screened).
  std::vector<Candidate> screened_children(std::size_t count, int generation, SearchResult& out) {
    const std::optional<Clock::time_point> deadline = budget_.screen_deadline();
    prescreen_.run(generation, known_, ruled_out_, screening_, screen_fn(deadline, generation, out));
    std::vector<Candidate> bred = breed(count * static_cast<std::size_t>(std::max(1, o_.screen_factor)));
    return choose(std::move(bred), count, deadline, generation, out);
  }

  // The bred candidates and the pre-screened structures not solved yet,
  // screened (each once), and the `count` that choose_screened picks by their
  // additive epsilon to the front; all of them if there are no more.
  std::vector<Candidate> choose(std::vector<Candidate> candidates, std::size_t count,
                                std::optional<Clock::time_point> deadline, int generation, SearchResult& out) {
    const std::size_t bred_count = candidates.size();
    std::set<std::string> bred;
    for (const Candidate& c : candidates) bred.insert(c.structure.key());
    std::vector<CanonicalStructure>& prescreened = prescreen_.pending();
    std::erase_if(prescreened,
                  [&](const CanonicalStructure& c) { return known_.contains(c.key()) || in_flight_.count(c.key()); });
    for (const CanonicalStructure& c : prescreened) {
      if (!bred.count(c.key())) candidates.push_back({c.types, c});
    }
    if (candidates.size() <= count) return candidates;
    std::vector<const CanonicalStructure*> bred_list, pending;  // pending: pre-screened, left unscreened by a deadline
    for (std::size_t i = 0; i < candidates.size(); ++i)
      (i < bred_count ? bred_list : pending).push_back(&candidates[i].structure);
    screen(
        bred_list, [this](const CanonicalStructure& s) { return bred_lengths(s); }, deadline, generation, out);
    prescreen_.screen_levels(pending, known_, screen_fn(deadline, generation, out));
    // Only screened candidates can be ranked.
    std::erase_if(candidates, [&](const Candidate& c) { return !screening_.screened(c.structure.key()); });
    std::size_t ranked_bred = 0;
    for (const Candidate& c : candidates) ranked_bred += bred.count(c.structure.key());
    const std::vector<Point2> front = sorted_front(known_.archive());
    std::vector<double> eps;
    std::vector<int> dof;
    for (const Candidate& c : candidates) {
      eps.push_back(screening_.epsilon(c.structure.key(), front));
      dof.push_back(c.structure.dof());
    }
    std::vector<Candidate> chosen;
    for (std::size_t i : choose_screened(eps, dof, ranked_bred, count)) chosen.push_back(std::move(candidates[i]));
    return chosen;
  }

  void screen(const std::vector<const CanonicalStructure*>& structures, const Screening::LengthsOf& lengths_of,
              std::optional<Clock::time_point> deadline, int generation, SearchResult& out, int max_starts = 0) {
    screening_.screen(
        structures, lengths_of, deadline, budget_.stop_at(), generation, runner_, [this] { return budget_.elapsed(); },
        out, max_starts);
  }
  Prescreen::ScreenFn screen_fn(std::optional<Clock::time_point> deadline, int generation, SearchResult& out) {
    return [this, deadline, generation, &out](const std::vector<const CanonicalStructure*>& structures,
                                              const Screening::LengthsOf& lengths_of, int max_starts) {
      screen(structures, lengths_of, deadline, generation, out, max_starts);
    };
  }

  // A bred child is screened at its relative's lengths and at lengths scaled
  // to the targets (a pre-screened structure: Prescreen's lengths).
  std::vector<std::vector<double>> bred_lengths(const CanonicalStructure& s) const {
    std::vector<std::vector<double>> L;
    for (const Solution& w : known_.warm_starts(s, true)) L.push_back(w.lengths);
    L.push_back(lengths_scaled_to(space_.length_bounds_of(s.types), problem_.reach(), 1.15));
    return L;
  }

  // Gap fills on the structures already found, and polishes of the front
  // structures' unconstrained ends, alongside the new structures.
  void plan_fills(GenerationPlan& plan) {
    const std::size_t max_jobs = std::max<std::size_t>(2, batch_ / 2);
    const DensifyLimits limits{.fill_jobs = max_jobs,
                               .probe_jobs = static_cast<std::size_t>(o_.probe_jobs),
                               .probe_min_width = o_.probe_min_width,
                               .polish_jobs = max_jobs};
    plan.densify = plan_densify_round(known_, problem_, fills_, limits, o_.fill, o_.polish, o_.run.seed);
  }

  std::vector<std::string> encode_jobs(GenerationPlan& plan) const {
    std::vector<std::string> jobs;
    for (const Candidate& c : plan.children) {
      StructureJob job{c.structure.key(),
                       known_.warm_starts(c.structure, true),
                       {},
                       o_.solve,
                       {.seed = mix_seed(o_.run.seed, stable_hash(c.structure.key()))}};
      budget_.cap(job, o_.job_time_limit_s);
      jobs.push_back(encode(job));
    }
    for (std::vector<StructureJob>* part : {&plan.densify.fills, &plan.densify.polishes}) {
      for (StructureJob& f : *part) {
        budget_.cap(f, o_.job_time_limit_s);
        jobs.push_back(encode(f));
      }
    }
    return jobs;
  }

  // ---- taking the replies ----------------------------------------------------

  // The replies of a generation's jobs (a stopped one's: those that came back).
  void take(const GenerationPlan& plan, const std::vector<std::optional<std::string>>& replies, int generation,
            double done_at, SearchResult& out) {
    for (std::size_t k = 0; k < plan.children.size(); ++k) {
      in_flight_.erase(plan.children[k].structure.key());
      if (!replies[k]) continue;
      const Candidate& c = plan.children[k];
      known_.add_structure(problem_.format(c.genome), decode_front(*replies[k], problem_, c.structure), generation,
                           done_at, out);
    }
    std::size_t k = plan.children.size();  // the reply of the next densifying job
    for (const auto& [part, count] :
         {std::pair{&plan.densify.fills, &out.gap_fills}, std::pair{&plan.densify.polishes, &out.polished}}) {
      for (const StructureJob& job : *part) {
        const std::optional<std::string>& reply = replies[k++];
        if (!reply) continue;
        const std::size_t id = *known_.find(job.canonical);
        *count += 1;
        known_.add_points(id, decode_front(*reply, problem_, known_[id].structure), generation, done_at, out);
      }
    }
    out.evaluations = static_cast<long long>(known_.size());
  }

  void record_history(SearchResult& out) const {
    out.history.push_back({budget_.elapsed(), static_cast<long long>(out.trials.size()), out.evaluations,
                           known_.archive().hypervolume(problem_.reference_point)});
  }

  bool report_progress(SearchResult& out) const {
    if (!o_.run.on_progress) return true;
    out.wall_time_s = budget_.elapsed();
    const SearchProgress p{out.wall_time_s,
                           budget_.seconds(),
                           out.evaluations,
                           budget_.structures(),
                           out.evaluations,
                           known_.archive().size(),
                           out.history.back().hypervolume,
                           runner_.from_store(),
                           [this, &out]() -> const SearchResult& {
                             sync(out);
                             return out;
                           }};
    return o_.run.on_progress(p);
  }

  // The front, the structures' contributions and the clock into the result.
  void sync(SearchResult& out) const {
    out.from_store = runner_.from_store();
    out.workers = runner_.workers();
    out.worker_busy_s = runner_.usage().busy_s;
    out.reply_wait_s = runner_.usage().wait_s;
    out.workers = runner_.workers();
    out.worker_busy_s = runner_.usage().busy_s;
    out.reply_wait_s = runner_.usage().wait_s;
    out.archive = known_.front();
    for (std::size_t s = 0; s < out.structures.size(); ++s)
      out.structures[s].contribution = ranking_.fitness[s].contribution;
    out.wall_time_s = budget_.elapsed();
  }

  const problems::Problem& problem_;
  const HybridOptions o_;
  const StructureSpace space_;
  RunBudget budget_;
  JobRunner runner_;
  KnownStructures known_;
  Ranking ranking_;  // of the structures solved, after each generation
  Breeder breeder_;
  std::set<std::string> ruled_out_;  // structures whose best conceivable point the front dominates
  Screening screening_;
  Prescreen prescreen_;
  FillMemory fills_;
  std::size_t batch_;
  std::set<std::string> in_flight_;  // structures of a generation planned whose replies are not taken yet
  int final_rounds_ = 0;             // generations planned past the structure budget
  bool exhausted_ = false;           // breeding finds no unsolved structure any more
};

}  // namespace

void HybridOptions::validate() const {
  budget.validate();
  run.validate();
  const Require require("HybridOptions");
  require(population >= 1, "population must be at least 1");
  require(batch >= 0, "batch must not be negative");
  require(crossover_prob >= 0 && crossover_prob <= 1, "crossover_prob must be in [0, 1]");
  require(screen_factor >= 1, "screen_factor must be at least 1");
  require(large_task_screen_starts >= 1, "large_task_screen_starts must be at least 1");
  require(prescreen_max_dof >= 0, "prescreen_max_dof must not be negative");
  require(prescreen_generation >= 1, "prescreen_generation must be at least 1");
  require(plan_ahead_from >= 1, "plan_ahead_from must be at least 1");
  require(prescreen_starts >= 0, "prescreen_starts must not be negative");
  require(prescreen_rescreen >= 0, "prescreen_rescreen must not be negative");
  require(prescreen_level_pose_solves >= 0, "prescreen_level_pose_solves must not be negative");
  require(prescreen_relative_max_dof >= 0, "prescreen_relative_max_dof must not be negative");
  require(final_fill_rounds >= 0, "final_fill_rounds must not be negative");
  require(probe_jobs >= 0, "probe_jobs must not be negative");
  require(probe_min_width > 0, "probe_min_width must be > 0");
  require(job_time_limit_s > 0, "job_time_limit_s must be > 0");
  ik.validate();
  solve.validate();
  polish.validate();
  fill.validate();
}

SearchResult run_hybrid(const problems::Problem& problem, const HybridOptions& options) {
  options.validate();
  return HybridSearch(problem, options).run();
}

}  // namespace rdopt::solver
