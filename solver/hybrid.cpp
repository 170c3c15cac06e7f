#include "solver/hybrid.hpp"

#include <algorithm>
#include <limits>
#include <map>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "solver/pareto.hpp"
#include "solver/process_pool.hpp"
#include "solver/random.hpp"

namespace rdopt::solver {

using Clock = std::chrono::steady_clock;
using model::ModuleType;

namespace {

// ---- the job a worker runs: one structure's inner solve --------------------

struct StructureJob {
  std::string canonical;
  std::vector<WarmStart> warm;       // whole front: warm starts; points: one per length
  std::vector<double> length_sums;   // empty: the whole front; else these points only
  InnerOptions inner;
};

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
  w.f64(o.reweight_delta);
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
  w.f64(o.time_budget ? o.time_budget->count() : -1.0);
  w.i64(static_cast<long long>(o.seed));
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
  o.reweight_delta = r.f64();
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
  const double budget = r.f64();
  if (budget > 0) o.time_budget = std::chrono::duration<double>(budget);
  o.seed = static_cast<std::uint64_t>(r.i64());
  return j;
}

// The reply: every point's lengths and joint vectors, and the solve's figures.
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
  return w.bytes();
}

StructureFront decode_front(const std::string& bytes, const problems::Problem& problem,
                            const CanonicalStructure& s) {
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
  return f;
}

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
        start_(Clock::now()), tol_(task_tolerance(problem, o.inner.ik)),
        batch_(o.batch > 0 ? static_cast<std::size_t>(o.batch) : static_cast<std::size_t>(std::max(8, 4 * o.workers))) {}

  std::string work(const std::string& bytes) const {
    const StructureJob job = decode_job(bytes);
    const CanonicalStructure s = canonicalize(model::parse_structure(job.canonical));
    if (!job.length_sums.empty()) {
      return encode(solve_structure_at_lengths(problem_, s, job.length_sums, job.warm, job.inner));
    }
    return encode(solve_structure(problem_, s, job.inner, job.warm));
  }

  double elapsed() const { return std::chrono::duration<double>(Clock::now() - start_).count(); }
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
      if (memo_.count(key) != 0 || pruned_.count(key) != 0 || !taken.insert(key).second) continue;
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

  static WarmStart warm_of(const DesignResult& p) {
    WarmStart w;
    w.lengths = p.design.lengths;
    for (const TargetResult& t : p.targets) w.q.push_back(t.q);
    return w;
  }

  // Gap filling: the largest gaps between neighbours of the global front
  // (by the area (dE_task) x (dE_design) an intermediate point could claim),
  // each tried with the longer neighbour's structure a little shorter and the
  // shorter neighbour's structure a little longer, warm-started from them.
  std::vector<StructureJob> densify_jobs(std::size_t max_jobs) {
    std::vector<const typename decltype(archive_)::Entry*> front;
    for (const auto& e : archive_.entries()) {
      if (e.point[0] < problem_.reference_point[0] && e.point[1] < problem_.reference_point[1]) front.push_back(&e);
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
    auto propose = [&](const auto* from, double eps) {
      const std::size_t id = from->value.second;
      const Evaluated& e = evaluated_[id];
      double lo = 0, hi = 0;
      for (const auto& b : e.structure.reduced_bounds) lo += b.lower, hi += b.upper;
      if (eps < lo + 1e-6 || eps > hi) return;
      const long long key = std::llround(eps * 1e4);
      if (!tried_[id].insert(key).second) return;
      if (!jobs.count(id) && jobs.size() >= max_jobs) return;
      StructureJob& job = jobs[id];
      if (job.length_sums.size() >= 8) return;
      job.canonical = e.structure.key();
      job.length_sums.push_back(eps);
      job.warm.push_back(warm_of(from->value.first));
    };
    for (const Gap& g : gaps) {
      const auto* a = front[g.left];   // shorter, less accurate
      const auto* b = front[g.right];  // longer, more accurate
      const double dd = b->point[1] - a->point[1];
      const double La = model::total_length(a->value.first.design), Lb = model::total_length(b->value.first.design);
      propose(b, Lb - 0.5 * std::min(dd, Lb));
      propose(a, La + 0.5 * std::min(dd, 1.0));
      if (jobs.size() >= max_jobs && std::all_of(jobs.begin(), jobs.end(),
                                                 [](const auto& j) { return j.second.length_sums.size() >= 8; })) {
        break;
      }
    }
    std::vector<StructureJob> out;
    for (auto& [id, job] : jobs) {
      job.inner = o_.inner;
      job.inner.seed = mix_seed(o_.seed, std::hash<std::string>{}(job.canonical) + job.length_sums.size());
      out.push_back(std::move(job));
    }
    return out;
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
    while (!out_of_time() && !out_of_structures()) {
      std::size_t count = generation == 0 ? std::max<std::size_t>(batch_, o_.population) : batch_;
      if (o_.max_structures > 0) {
        count = std::min<std::size_t>(count, static_cast<std::size_t>(o_.max_structures) - evaluated_.size());
      }
      const auto t_breed = Clock::now();
      const auto children = breed(count);
      // Gap filling on the structures already found, alongside the new ones.
      std::vector<StructureJob> fills;
      if (generation > 0) fills = densify_jobs(std::max<std::size_t>(2, batch_ / 2));
      if (children.empty() && fills.empty()) break;  // every structure solved, no gap left
      std::vector<std::string> jobs;
      for (const auto& [genome, s] : children) {
        StructureJob job{s.key(), warm_starts(s), {}, o_.inner};
        job.inner.seed = mix_seed(o_.seed, std::hash<std::string>{}(s.key()));
        if (o_.time_budget) {
          // A structure never runs past the run's budget by much.
          const double left = std::max(0.05, o_.time_budget->count() - elapsed());
          const double cap = job.inner.time_budget ? job.inner.time_budget->count() : left;
          job.inner.time_budget = std::chrono::duration<double>(std::min(cap, left));
        }
        jobs.push_back(encode(job));
      }
      for (StructureJob& f : fills) {
        if (o_.time_budget) {
          const double left = std::max(0.05, o_.time_budget->count() - elapsed());
          const double cap = f.inner.time_budget ? f.inner.time_budget->count() : left;
          f.inner.time_budget = std::chrono::duration<double>(std::min(cap, left));
        }
        jobs.push_back(encode(f));
      }
      out.sampling_time_s += std::chrono::duration<double>(Clock::now() - t_breed).count();
      const auto t_eval = Clock::now();
      const std::vector<std::string> replies = pool_.run(jobs);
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
          TrialRecord t;
          t.number = static_cast<long long>(out.trials.size());
          t.generation = generation;
          t.design = p.design;
          t.e_task = p.e_task;
          t.e_design = p.e_design;
          t.elapsed_s = done_at;
          out.trials.push_back(std::move(t));
        }
        out.structures.push_back(rec);
        evaluated_.push_back({s, std::move(f.points), 0.0, 0.0});
      }
      for (std::size_t k = 0; k < fills.size(); ++k) {
        const std::size_t id = memo_.at(fills[k].canonical);
        StructureFront f = decode_front(replies[children.size() + k], problem_, evaluated_[id].structure);
        ++out.gap_fills;
        for (const DesignResult& p : f.points) {
          archive_.offer({p.e_task, p.e_design}, {p, id});
          TrialRecord t;
          t.number = static_cast<long long>(out.trials.size());
          t.generation = generation;
          t.design = p.design;
          t.e_task = p.e_task;
          t.e_design = p.e_design;
          t.elapsed_s = done_at;
          out.trials.push_back(std::move(t));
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
  std::map<std::size_t, std::set<long long>> tried_;  // gap-filling lengths tried per structure (1e-4 m)
  std::vector<std::size_t> population_;
  ParetoArchive<std::pair<DesignResult, std::size_t>> archive_{tol_};
};

}  // namespace

SearchResult run_hybrid(const problems::Problem& problem, const HybridOptions& options) {
  return HybridSearch(problem, options).run();
}

}  // namespace rdopt::solver
