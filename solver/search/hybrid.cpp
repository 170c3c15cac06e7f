#include "solver/search/hybrid.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "solver/front/pareto.hpp"
#include "solver/parallel/process_pool.hpp"
#include "solver/parallel/jobs.hpp"
#include "solver/search/planning.hpp"
#include "solver/core/random.hpp"

namespace rdopt::solver {

using Clock = std::chrono::steady_clock;
using model::ModuleType;

namespace {

// ---- the genetic search ----------------------------------------------------

struct Evaluated {
  CanonicalStructure structure;
  std::vector<DesignResult> points;
  double contribution = 0;
  double distance = 0;  // additive epsilon to the front (0 on it)
};

int hamming(const model::Structure& a, const model::Structure& b) {
  int d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += a[i] != b[i];
  return d;
}

class HybridSearch {
 public:
  HybridSearch(const problems::Problem& problem, const HybridOptions& o)
      : problem_(problem), o_(o), rng_(mix_seed(o.seed, 0x485942)),  // "HYB"
        pool_(o.workers, [this](const std::string& job) { return work(job); }),
        start_(Clock::now()), tol_(task_tolerance(problem, o.solve.ik.tolerance)),
        batch_(o.batch > 0 ? static_cast<std::size_t>(o.batch) : static_cast<std::size_t>(std::max(8, 4 * o.workers))) {}

  std::string work(const std::string& bytes) const { return run_structure_job(problem_, bytes); }

  double elapsed() const {
    return o_.elapsed_offset_s + std::chrono::duration<double>(Clock::now() - start_).count();
  }

  // Runs jobs on the pool, taking the replies a resumed run has stored; new
  // replies are stored in one transaction. Keys leave out the time budget (it
  // depends on how much time was left, which a replay does not repeat).
  std::vector<std::string> run_jobs(const std::vector<std::string>& jobs) {
    if (o_.store == nullptr) return pool_.run(jobs);
    std::vector<std::string> replies(jobs.size()), keys(jobs.size()), todo;
    std::vector<std::size_t> where;
    for (std::size_t i = 0; i < jobs.size(); ++i) {
      keys[i] = job_key(jobs[i]);
      if (auto r = o_.store->find(keys[i])) {
        replies[i] = std::move(*r);
        ++from_store_;
      } else {
        todo.push_back(jobs[i]);
        where.push_back(i);
      }
    }
    const std::vector<std::string> computed = pool_.run(todo);
    std::vector<std::pair<std::string, std::string>> batch;
    for (std::size_t k = 0; k < where.size(); ++k) {
      replies[where[k]] = computed[k];
      batch.emplace_back(keys[where[k]], computed[k]);
    }
    if (!batch.empty()) o_.store->store(batch);
    return replies;
  }
  bool out_of_time() const { return o_.time_budget && elapsed() >= o_.time_budget->count(); }
  bool out_of_structures() const {
    return o_.max_structures > 0 && static_cast<long long>(evaluated_.size()) >= o_.max_structures;
  }

  // A random genome with its number of joint modules uniform in 1..N (uniform
  // types would put most at about N DOF, where fronts rarely are).
  model::Structure random_genome() {
    const int n = problem_.num_modules;
    model::Structure g(n, ModuleType::kFixed);
    const int joints = 1 + static_cast<int>(rng_.below(static_cast<std::uint64_t>(n)));
    std::vector<int> slots(n);
    for (int m = 0; m < n; ++m) slots[m] = m;
    for (int k = 0; k < joints; ++k) {
      const std::size_t pick = k + rng_.below(static_cast<std::uint64_t>(n - k));
      std::swap(slots[k], slots[pick]);
      g[slots[k]] = model::kAllModuleTypes[rng_.below(5)];  // R P Y O S
    }
    return g;
  }

  // The best point a structure could have, (0, DOF + sum of its shortest
  // lengths); if the front dominates it, solving the structure cannot help.
  bool dominated_by_bound(const CanonicalStructure& s) const {
    double lo = 0;
    for (const auto& b : s.reduced_bounds) lo += b.lower;
    const Point2 bound = {0.0, model::joint_count(s.types) + lo};
    for (const auto& e : archive_.entries()) {
      if (dominates(e.point, bound, tol_) || ties(e.point, bound, tol_)) return true;
    }
    return false;
  }

  const Evaluated& tournament() {
    const std::size_t a = population_[rng_.below(population_.size())];
    const std::size_t b = population_[rng_.below(population_.size())];
    return better(a, b) ? evaluated_[a] : evaluated_[b];
  }

  bool better(std::size_t a, std::size_t b) const {
    const Evaluated& x = evaluated_[a];
    const Evaluated& y = evaluated_[b];
    if (x.contribution != y.contribution) return x.contribution > y.contribution;
    return x.distance < y.distance;
  }

  void mutate(model::Structure& g) {
    const std::size_t n = g.size();
    switch (rng_.below(3)) {
      case 0:  // change a type
        g[rng_.below(n)] = model::kAllModuleTypes[rng_.below(6)];
        break;
      case 1:  // swap neighbours
        if (n > 1) {
          const std::size_t i = rng_.below(n - 1);
          std::swap(g[i], g[i + 1]);
        }
        break;
      default: {  // a joint into F, or an F into a joint
        const std::size_t i = rng_.below(n);
        g[i] = g[i] == ModuleType::kFixed ? model::kAllModuleTypes[rng_.below(5)] : ModuleType::kFixed;
        break;
      }
    }
  }

  // The next generation's structures (canonical, not yet solved), with the
  // genomes they were bred as.
  std::vector<std::pair<model::Structure, CanonicalStructure>> breed(std::size_t count) {
    std::vector<std::pair<model::Structure, CanonicalStructure>> out;
    std::set<std::string> taken;
    for (int attempt = 0; out.size() < count && attempt < 200 * static_cast<int>(count); ++attempt) {
      model::Structure g;
      if (population_.empty() || attempt > 100 * static_cast<int>(count)) {
        g = random_genome();
      } else {
        g = tournament().structure.types;
        if (rng_.uniform() < o_.crossover_prob) {
          const model::Structure& other = tournament().structure.types;
          for (std::size_t i = 0; i < g.size(); ++i) {
            if (rng_.uniform() < 0.5) g[i] = other[i];
          }
        }
        mutate(g);
        if (rng_.uniform() < 0.3) mutate(g);
      }
      CanonicalStructure c = canonicalize(g);
      const std::string key = c.key();
      if (memo_.count(key) != 0 || pruned_.count(key) != 0 || memo_seeded_.count(key) != 0 ||
          !taken.insert(key).second) {
        continue;
      }
      if (dominated_by_bound(c)) {
        pruned_.insert(key);
        continue;
      }
      out.emplace_back(std::move(g), std::move(c));
    }
    return out;
  }

  // The nearest evaluated relative's solutions, mapped onto `s`.
  std::vector<WarmStart> warm_starts(const CanonicalStructure& s) const {
    const Evaluated* best = nullptr;
    int best_d = std::numeric_limits<int>::max();
    for (const Evaluated& e : evaluated_) {
      const int d = hamming(e.structure.types, s.types);
      if (d < best_d && !e.points.empty()) best_d = d, best = &e;
    }
    std::vector<WarmStart> out;
    if (best == nullptr) return out;
    // Its most accurate point and its middle one.
    const auto most_accurate = std::min_element(best->points.begin(), best->points.end(),
        [](const DesignResult& a, const DesignResult& b) { return a.e_task < b.e_task; });
    std::vector<const DesignResult*> picks = {&*most_accurate, &best->points[best->points.size() / 2]};
    if (picks[0] == picks[1]) picks.pop_back();
    for (const DesignResult* p : picks) {
      std::vector<Eigen::VectorXd> q;
      for (const TargetResult& t : p->targets) q.push_back(t.q);
      out.push_back(map_solution(best->structure.types, p->design.lengths, q, s.types));
    }
    return out;
  }

  // Screening (per-pose IK, its cost proportional to the targets) takes at
  // most half the run's time left: 125 targets made the pre-screen of
  // generation 1 (2,400 structures) take 150 s of a 60-s run.
  std::optional<Clock::time_point> screen_deadline() const {
    if (!o_.time_budget) return std::nullopt;
    const double left = std::max(0.0, o_.time_budget->count() - elapsed());
    return Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(0.5 * left));
  }

  // Screens the structures not screened yet (per-pose IK at the length
  // vectors `lengths_of` gives), in parallel; results cached per structure.
  // Past the deadline the workers screen no more structures: those stay
  // unscreened.
  template <typename LengthsOf>
  void screen_structures(const std::vector<const CanonicalStructure*>& structures, LengthsOf lengths_of,
                         std::optional<Clock::time_point> deadline, int generation, SearchResult& out) {
    std::vector<const CanonicalStructure*> todo;
    std::set<std::string> seen;
    for (const CanonicalStructure* s : structures) {
      if (!screened_.count(s->key()) && seen.insert(s->key()).second) todo.push_back(s);
    }
    if (!todo.empty()) {
      const std::size_t chunks = std::min(todo.size(), static_cast<std::size_t>(2 * pool_.size()));
      std::vector<ScreenJob> sj(chunks);
      for (std::size_t k = 0; k < todo.size(); ++k) {
        ScreenJob& j = sj[k % chunks];
        j.canonical.push_back(todo[k]->key());
        j.lengths.push_back(lengths_of(*todo[k]));
      }
      std::vector<std::string> jobs;
      for (ScreenJob& j : sj) {
        j.ik = o_.solve.ik;
        j.ik.seed = mix_seed(o_.seed, 0x5343 + static_cast<std::uint64_t>(generation));
        j.deadline = deadline;
        jobs.push_back(encode(j));
      }
      const std::vector<std::string> replies = run_jobs(jobs);
      for (std::size_t c = 0; c < chunks; ++c) {
        const auto results = decode_screen(replies[c], problem_, sj[c]);
        for (std::size_t i = 0; i < results.size(); ++i) {
          for (const DesignResult& r : results[i]) out.trials.push_back(make_trial(r, out.trials, generation, elapsed()));
          screened_[sj[c].canonical[i]] = results[i];
          ++out.screened;
        }
      }
    }
  }

  // Every canonical structure with 2..prescreen_max_dof joint variables,
  // screened at lengths scaled to 0.8, 1.15 and 1.5 times the farthest
  // target's distance; the unsolved ones wait in prescreened_ (and those the
  // deadline left unscreened are screened by the next generations' screen).
  std::vector<std::vector<double>> prescreen_lengths(const CanonicalStructure& s) const {
    std::vector<std::vector<double>> L;
    for (double scale : {0.8, 1.15, 1.5}) L.push_back(scaled_lengths(s, scale));
    return L;
  }
  void prescreen(std::optional<Clock::time_point> deadline, int generation, SearchResult& out) {
    if (o_.prescreen_max_dof < 2) return;
    std::vector<const CanonicalStructure*> list;
    int max_dof = o_.prescreen_max_dof;
    while (max_dof > 1 && canonical_structure_count(problem_.num_modules, max_dof) > o_.prescreen_max_structures) --max_dof;
    for (const CanonicalStructure& c : canonical_structures(problem_.num_modules, max_dof)) {
      if (model::joint_count(c.types) < 2) continue;
      if (memo_.count(c.key()) || pruned_.count(c.key()) || dominated_by_bound(c)) continue;
      prescreened_.push_back(c);
    }
    for (const CanonicalStructure& c : prescreened_) list.push_back(&c);
    screen_structures(list, [this](const CanonicalStructure& s) { return prescreen_lengths(s); }, deadline,
                      generation, out);
  }

  // Screens the candidates (cached per structure) and, with the pre-screened
  // structures not solved yet, returns the `count` that choose_screened picks
  // by their additive epsilon to the front.
  std::vector<std::pair<model::Structure, CanonicalStructure>> screen(
      std::vector<std::pair<model::Structure, CanonicalStructure>> candidates, std::size_t count,
      std::optional<Clock::time_point> deadline, int generation, SearchResult& out) {
    const std::size_t bred_count = candidates.size();
    std::set<std::string> bred;
    for (const auto& c : candidates) bred.insert(c.second.key());
    std::erase_if(prescreened_, [&](const CanonicalStructure& c) { return memo_.count(c.key()) != 0; });
    for (const CanonicalStructure& c : prescreened_) {
      if (!bred.count(c.key())) candidates.emplace_back(c.types, c);
    }
    if (candidates.size() <= count) return candidates;
    std::vector<const CanonicalStructure*> list;
    for (std::size_t i = 0; i < bred_count; ++i) list.push_back(&candidates[i].second);
    screen_structures(list, [this](const CanonicalStructure& s) {
      std::vector<std::vector<double>> L;
      for (const WarmStart& w : warm_starts(s)) L.push_back(w.lengths);
      L.push_back(scaled_lengths(s));
      return L;
    }, deadline, generation, out);
    std::vector<const CanonicalStructure*> pending;  // pre-screened, left unscreened by a deadline
    for (std::size_t i = bred_count; i < candidates.size(); ++i) pending.push_back(&candidates[i].second);
    screen_structures(pending, [this](const CanonicalStructure& s) { return prescreen_lengths(s); }, deadline,
                      generation, out);
    // Only screened candidates can be ranked.
    std::erase_if(candidates, [&](const auto& c) { return !screened_.count(c.second.key()); });
    std::size_t ranked_bred = 0;
    for (const auto& c : candidates) ranked_bred += bred.count(c.second.key());
    std::vector<Point2> front = archive_.points();
    std::sort(front.begin(), front.end(), [](const Point2& a, const Point2& b) { return a[1] < b[1] || (a[1] == b[1] && a[0] < b[0]); });
    std::vector<double> eps(candidates.size(), std::numeric_limits<double>::infinity());
    std::vector<int> dof(candidates.size());
    for (std::size_t i = 0; i < candidates.size(); ++i) {
      for (const DesignResult& r : screened_.at(candidates[i].second.key())) {
        eps[i] = std::min(eps[i], additive_epsilon({r.e_task, r.e_design}, front));
      }
      dof[i] = model::joint_count(candidates[i].second.types);
    }
    std::vector<std::pair<model::Structure, CanonicalStructure>> chosen;
    for (std::size_t i : choose_screened(eps, dof, ranked_bred, count)) chosen.push_back(std::move(candidates[i]));
    return chosen;
  }

  // Lengths scaled so the total is about `scale` times the farthest target's distance.
  std::vector<double> scaled_lengths(const CanonicalStructure& s, double scale = 1.15) const {
    double reach = 0;
    for (const auto& t : problem_.targets) reach = std::max(reach, (t.X_WT.translation() - problem_.X_WB.translation()).norm());
    double lo = 0, span = 0;
    for (ModuleType t : s.types) lo += model::length_bounds(t).lower, span += model::length_bounds(t).upper - model::length_bounds(t).lower;
    const double a = std::clamp((scale * reach - lo) / std::max(span, 1e-12), 0.0, 1.0);
    std::vector<double> L;
    for (ModuleType t : s.types) L.push_back(model::length_bounds(t).lower + a * (model::length_bounds(t).upper - model::length_bounds(t).lower));
    return L;
  }

  void update_fitness() {
    const std::vector<Point2> all = archive_.points();
    const double hv = archive_.hypervolume(problem_.reference_point);
    std::map<std::size_t, std::vector<std::size_t>> entries_of;
    for (std::size_t i = 0; i < archive_.entries().size(); ++i) {
      entries_of[archive_.entries()[i].value.second].push_back(i);
    }
    for (std::size_t s = 0; s < evaluated_.size(); ++s) {
      Evaluated& e = evaluated_[s];
      e.contribution = 0;
      e.distance = std::numeric_limits<double>::infinity();
      if (auto it = entries_of.find(s); it != entries_of.end()) {
        std::vector<Point2> rest;
        std::size_t k = 0;
        for (std::size_t i = 0; i < all.size(); ++i) {
          if (k < it->second.size() && it->second[k] == i) {
            ++k;
            continue;
          }
          rest.push_back(all[i]);
        }
        e.contribution = hv - hypervolume(rest, problem_.reference_point);
        e.distance = 0;
        continue;
      }
      for (const DesignResult& p : e.points) {
        double eps = 0;  // how much p must improve in both objectives to leave the dominated region
        for (const Point2& f : all) eps = std::max(eps, std::min(p.e_task - f[0], p.e_design - f[1]));
        e.distance = std::min(e.distance, eps);
      }
    }
    std::vector<std::size_t> order(evaluated_.size());
    for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return better(a, b); });
    order.resize(std::min<std::size_t>(order.size(), static_cast<std::size_t>(o_.population)));
    population_ = order;
  }

  SearchResult run() {
    if (o_.max_structures <= 0 && !o_.time_budget) {
      throw std::invalid_argument("hybrid search needs a structure or a time budget");
    }
    SearchResult out;
    int generation = 0;
    int final_rounds = 0;
    while (!out_of_time()) {
      // Past the structure budget (or with every structure solved), only gap filling.
      const bool fill_only = out_of_structures() || exhausted_;
      if (fill_only && final_rounds++ >= o_.final_fill_rounds) break;
      std::size_t count = generation == 0 ? std::max<std::size_t>(batch_, o_.population) : batch_;
      if (o_.max_structures > 0) {
        count = std::min<std::size_t>(count, static_cast<std::size_t>(o_.max_structures) - std::min<std::size_t>(evaluated_.size(), static_cast<std::size_t>(o_.max_structures)));
      }
      if (fill_only) count = 0;
      const auto t_breed = Clock::now();
      std::vector<std::pair<model::Structure, CanonicalStructure>> children;
      if (generation == 0) {
        // First every structure with at most one joint variable (15 for six
        // modules): cheap, and their curves hold the low bands of every front.
        for (const CanonicalStructure& c : canonical_structures(problem_.num_modules, 1)) {
          if (children.size() >= count) break;
          memo_seeded_.insert(c.key());
          children.emplace_back(c.types, c);
        }
        for (auto& ch : breed(count - children.size())) children.push_back(std::move(ch));
      } else if (count > 0) {
        const std::optional<Clock::time_point> deadline = screen_deadline();
        if (generation == o_.prescreen_generation) prescreen(deadline, generation, out);
        children = screen(breed(count * static_cast<std::size_t>(std::max(1, o_.screen_factor))), count, deadline,
                          generation, out);
      }
      if (count > 0 && children.empty()) exhausted_ = true;
      // Gap filling on the structures already found, alongside the new ones.
      std::vector<StructureJob> fills;  // gap fills, then polishes
      std::size_t polish_jobs = 0;
      if (generation > 0) {
        std::vector<CanonicalStructure> ids;
        for (const Evaluated& e : evaluated_) ids.push_back(e.structure);
        std::vector<std::vector<double>> own(evaluated_.size());
        for (std::size_t i = 0; i < evaluated_.size(); ++i) {
          for (const DesignResult& p : evaluated_[i].points) own[i].push_back(model::total_length(p.design));
          std::sort(own[i].begin(), own[i].end());
        }
        fills = plan_gap_fills(archive_, problem_, ids, tried_, std::max<std::size_t>(2, batch_ / 2), o_.fill,
                               o_.seed, own);
        std::vector<StructureJob> polish = plan_polish(archive_, problem_, ids, polished_,
                                                       std::max<std::size_t>(2, batch_ / 2), tol_[0], o_.polish, o_.seed);
        polish_jobs = polish.size();
        for (StructureJob& j : polish) fills.push_back(std::move(j));
      }
      if (children.empty() && fills.empty()) {
        if (fill_only || exhausted_) break;  // every structure solved, no gap left
        continue;
      }
      std::vector<std::string> jobs;
      // A structure never runs past the run's budget by much, also when it
      // waits in the pool's queue (the deadline).
      const auto budget_job = [&](StructureJob& job) {
        if (!o_.time_budget) return;
        const double left = std::max(0.05, o_.time_budget->count() - elapsed());
        const double cap = job.options.time_budget ? job.options.time_budget->count() : left;
        job.options.time_budget = std::chrono::duration<double>(std::min(cap, left));
        job.deadline = Clock::now() + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(left));
      };
      for (const auto& [genome, s] : children) {
        StructureJob job{s.key(), warm_starts(s), {}, o_.solve};
        job.options.seed = mix_seed(o_.seed, std::hash<std::string>{}(s.key()));
        budget_job(job);
        jobs.push_back(encode(job));
      }
      for (StructureJob& f : fills) {
        budget_job(f);
        jobs.push_back(encode(f));
      }
      out.sampling_time_s += std::chrono::duration<double>(Clock::now() - t_breed).count();
      const auto t_eval = Clock::now();
      const std::vector<std::string> replies = run_jobs(jobs);
      out.evaluation_time_s += std::chrono::duration<double>(Clock::now() - t_eval).count();
      const double done_at = elapsed();

      const auto t_book = Clock::now();
      for (std::size_t k = 0; k < children.size(); ++k) {
        const CanonicalStructure& s = children[k].second;
        StructureFront f = decode_front(replies[k], problem_, s);
        const std::size_t id = evaluated_.size();
        memo_[s.key()] = id;
        StructureRecord rec;
        rec.number = static_cast<long long>(id);
        rec.generation = generation;
        rec.genome = model::format_structure(children[k].first);
        rec.canonical = s.key();
        rec.dof = model::joint_count(s.types);
        rec.points = f.points.size();
        rec.best_e_task = std::numeric_limits<double>::infinity();
        rec.min_e_design = std::numeric_limits<double>::infinity();
        rec.nlp_solves = f.nlp_solves;
        rec.solve_s = f.wall_time_s;
        rec.elapsed_s = done_at;
        rec.timed_out = f.timed_out;
        for (const DesignResult& p : f.points) {
          rec.best_e_task = std::min(rec.best_e_task, p.e_task);
          rec.min_e_design = std::min(rec.min_e_design, p.e_design);
          archive_.offer({p.e_task, p.e_design}, {p, id});
          out.trials.push_back(make_trial(p, out.trials, generation, done_at));
        }
        out.structures.push_back(rec);
        evaluated_.push_back({s, std::move(f.points), 0.0, 0.0});
      }
      for (std::size_t k = 0; k < fills.size(); ++k) {
        const std::size_t id = memo_.at(fills[k].canonical);
        StructureFront f = decode_front(replies[children.size() + k], problem_, evaluated_[id].structure);
        if (k + polish_jobs < fills.size()) {
          ++out.gap_fills;
        } else {
          ++out.polished;
        }
        for (const DesignResult& p : f.points) {
          archive_.offer({p.e_task, p.e_design}, {p, id});
          out.trials.push_back(make_trial(p, out.trials, generation, done_at));
          evaluated_[id].points.push_back(p);
        }
        out.structures[id].points = evaluated_[id].points.size();
      }
      update_fitness();
      out.evaluations = static_cast<long long>(evaluated_.size());
      out.history.push_back({elapsed(), static_cast<long long>(out.trials.size()), out.evaluations,
                             archive_.hypervolume(problem_.reference_point)});
      out.sampling_time_s += std::chrono::duration<double>(Clock::now() - t_book).count();
      ++generation;
      if (o_.on_generation) {
        sync(out);
        out.wall_time_s = elapsed();
        const SearchProgress p{out.wall_time_s, o_.time_budget ? o_.time_budget->count() : 0.0,
                               out.evaluations, o_.max_structures, out.evaluations, archive_.size(),
                               out.history.back().hypervolume, &out};
        if (!o_.on_generation(p)) {
          out.stopped_early = true;
          break;
        }
      }
    }
    sync(out);
    out.wall_time_s = elapsed();
    return out;
  }

  // The archive and the structures' final contributions into the result.
  void sync(SearchResult& out) const {
    out.from_store = from_store_;
    out.archive = ParetoArchive<DesignResult>(tol_);
    for (const auto& e : archive_.entries()) out.archive.offer(e.point, e.value.first);
    for (std::size_t s = 0; s < out.structures.size(); ++s) out.structures[s].contribution = evaluated_[s].contribution;
  }

 private:
  const problems::Problem& problem_;
  HybridOptions o_;
  Rng rng_;
  ProcessPool pool_;
  Clock::time_point start_;
  Point2 tol_;
  std::size_t batch_;
  std::vector<Evaluated> evaluated_;
  std::unordered_map<std::string, std::size_t> memo_;
  std::set<std::string> pruned_;  // structures whose best conceivable point is dominated
  bool exhausted_ = false;        // breeding finds no unsolved structure any more
  std::set<std::string> memo_seeded_;  // generation 0's seeded structures (not bred again)
  long long from_store_ = 0;      // job replies taken from the store
  std::map<std::string, std::vector<DesignResult>> screened_;  // IK-only designs of screened structures
  std::vector<CanonicalStructure> prescreened_;  // pre-screened structures not solved yet
  std::map<std::size_t, std::set<long long>> tried_;  // gap-filling lengths tried per structure (1e-4 m)
  std::set<std::size_t> polished_;  // structures whose unconstrained end was polished (plan_polish)
  std::vector<std::size_t> population_;
  StructureArchive archive_{tol_};
};

}  // namespace

std::vector<std::size_t> choose_screened(const std::vector<double>& eps, const std::vector<int>& dof,
                                         std::size_t bred_count, std::size_t count) {
  const std::size_t n = eps.size();
  std::vector<std::size_t> order(n);
  for (std::size_t i = 0; i < n; ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return eps[a] < eps[b]; });
  std::vector<char> take(n, 0);
  std::size_t taken = 0;
  // The pre-screened share, round the DOF levels in epsilon order within each.
  std::map<int, std::vector<std::size_t>> pool_by_dof;
  for (std::size_t i : order) {
    if (i >= bred_count) pool_by_dof[dof[i]].push_back(i);
  }
  const std::size_t pool_share = std::min(count, std::max<std::size_t>(1, count / 2));
  for (std::size_t rank = 0; taken < pool_share; ++rank) {
    bool any = false;
    for (const auto& [d, list] : pool_by_dof) {
      if (rank < list.size() && taken < pool_share) take[list[rank]] = 1, ++taken, any = true;
    }
    if (!any) break;
  }
  // The bred children's share, then whatever either side left.
  for (int pass = 0; pass < 2; ++pass) {
    for (std::size_t i : order) {
      if (taken == count) break;
      if (!take[i] && (pass == 1 || i < bred_count)) take[i] = 1, ++taken;
    }
  }
  std::vector<std::size_t> out;
  for (std::size_t i : order) {
    if (take[i]) out.push_back(i);
  }
  return out;
}

SearchResult run_hybrid(const problems::Problem& problem, const HybridOptions& options) {
  return HybridSearch(problem, options).run();
}

}  // namespace rdopt::solver
