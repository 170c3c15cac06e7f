#include "solver/search/enumerate.hpp"

#include <algorithm>
#include <chrono>
#include <limits>
#include <set>

#include "model/design.hpp"
#include "solver/parallel/process_pool.hpp"
#include "solver/core/random.hpp"
#include "solver/parallel/jobs.hpp"
#include "solver/search/planning.hpp"

namespace rdopt::solver {

using Clock = std::chrono::steady_clock;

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
  o.time_budget = std::chrono::duration<double>(30.0);
  return o;
}

StructureSolveOptions thorough_polish_options() {
  StructureSolveOptions o = thorough_solve_options();
  o.reweight_rounds = 6;
  return o;
}

namespace {

double shortest(const CanonicalStructure& s) {
  double lo = 0;
  for (const auto& b : s.reduced_bounds) lo += b.lower;
  return lo;
}

int hamming(const model::Structure& a, const model::Structure& b) {
  int d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += a[i] != b[i];
  return d;
}

}  // namespace

std::string fill_key(const std::string& canonical, int round, std::size_t job) {
  return canonical + "#round" + std::to_string(round) + "." + std::to_string(job);
}

EnumerationResult enumerate_structures(const problems::Problem& problem, const EnumerateOptions& o) {
  const auto start = Clock::now();
  auto elapsed = [&] { return std::chrono::duration<double>(Clock::now() - start).count(); };
  ProcessPool pool(o.workers, [&problem](const std::string& job) { return run_structure_job(problem, job); });

  const std::vector<CanonicalStructure> all = all_canonical_structures(problem.num_modules);
  std::map<std::string, std::size_t> id_of;
  for (std::size_t i = 0; i < all.size(); ++i) id_of[all[i].key()] = i;
  const Point2 tol = task_tolerance(problem, o.solve.ik.tolerance);
  StructureArchive archive(tol);
  EnumerationResult out;
  out.total = all.size();
  out.search.archive = ParetoArchive<DesignResult>(tol);
  std::vector<std::vector<DesignResult>> points(all.size());
  std::vector<bool> solved(all.size(), false);

  auto take = [&](std::size_t id, const StructureFront& f, int batch, bool fill) {
    for (const DesignResult& p : f.points) {
      archive.offer({p.e_task, p.e_design}, {p, id});
      out.search.trials.push_back(make_trial(p, out.search.trials, batch, elapsed()));
      points[id].push_back(p);
    }
    if (fill) return;
    solved[id] = true;
    StructureRecord r;
    r.number = static_cast<long long>(id);
    r.generation = batch;
    r.genome = r.canonical = all[id].key();
    r.dof = model::joint_count(all[id].types);
    r.points = f.points.size();
    r.best_e_task = std::numeric_limits<double>::infinity();
    r.min_e_design = std::numeric_limits<double>::infinity();
    for (const DesignResult& p : f.points) {
      r.best_e_task = std::min(r.best_e_task, p.e_task);
      r.min_e_design = std::min(r.min_e_design, p.e_design);
    }
    r.nlp_solves = f.nlp_solves;
    r.solve_s = f.wall_time_s;
    r.elapsed_s = elapsed();
    r.timed_out = f.timed_out;
    out.search.structures.push_back(r);
  };

  // A resumed run: the whole fronts solved before (gap fills are taken in
  // their rounds, below). Stores written before fill_key() named fills
  // "key#fillN": those are taken here, and their rounds run again.
  for (const auto& [key, front] : o.done) {
    const std::size_t hash = key.find('#');
    const auto it = id_of.find(key.substr(0, hash));
    if (it == id_of.end()) continue;
    if (hash == std::string::npos) {
      take(it->second, front, -1, false);
      ++out.resumed;
    } else if (key.compare(hash, 5, "#fill") == 0) {
      take(it->second, front, -1, true);
    }
  }

  auto dominated_by_bound = [&](const CanonicalStructure& s) {
    const Point2 bound = {0.0, model::joint_count(s.types) + shortest(s)};
    for (const auto& e : archive.entries()) {
      if (dominates(e.point, bound, tol) || ties(e.point, bound, tol)) return true;
    }
    return false;
  };
  auto warm_for = [&](const CanonicalStructure& s) {
    std::vector<WarmStart> w;
    int best = std::numeric_limits<int>::max();
    std::size_t rel = all.size();
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (!solved[i] || points[i].empty()) continue;
      const int d = hamming(all[i].types, s.types);
      if (d < best) best = d, rel = i;
    }
    if (rel == all.size()) return w;
    const auto p = std::min_element(points[rel].begin(), points[rel].end(),
                                    [](const DesignResult& a, const DesignResult& b) { return a.e_task < b.e_task; });
    std::vector<Eigen::VectorXd> q;
    for (const auto& t : p->targets) q.push_back(t.q);
    w.push_back(map_solution(all[rel].types, p->design.lengths, q, s.types));
    return w;
  };
  auto record_history = [&] {
    out.search.evaluations = static_cast<long long>(out.search.structures.size());
    out.search.history.push_back({elapsed(), static_cast<long long>(out.search.trials.size()),
                                  out.search.evaluations, archive.hypervolume(problem.reference_point)});
  };
  auto stopped = [&] { return o.stop && o.stop(); };
  auto progress = [&] {
    if (!o.on_progress) return true;
    out.search.wall_time_s = elapsed();
    out.search.archive = ParetoArchive<DesignResult>(tol);
    for (const auto& e : archive.entries()) out.search.archive.offer(e.point, e.value.first);
    SearchProgress p{elapsed(), 0.0, static_cast<long long>(out.search.structures.size() + out.pruned),
                     static_cast<long long>(all.size()), out.search.evaluations, archive.size(),
                     archive.hypervolume(problem.reference_point), &out.search};
    return o.on_progress(p);
  };

  int batch_no = 0;
  std::size_t next = 0;
  bool interrupted = false;
  while (next < all.size() && !interrupted) {
    std::vector<std::size_t> ids;
    std::vector<std::string> jobs;
    while (next < all.size() && ids.size() < static_cast<std::size_t>(o.batch)) {
      const std::size_t id = next++;
      if (solved[id]) continue;
      if (dominated_by_bound(all[id])) {
        ++out.pruned;
        continue;
      }
      StructureJob job{all[id].key(), warm_for(all[id]), {}, o.solve};
      job.options.seed = mix_seed(o.seed, std::hash<std::string>{}(job.canonical));
      ids.push_back(id);
      jobs.push_back(encode(job));
    }
    if (ids.empty()) continue;
    const std::vector<std::string> replies = pool.run(jobs);
    std::vector<StructureFront> fronts;
    std::vector<std::string> keys;
    for (std::size_t k = 0; k < ids.size(); ++k) {
      fronts.push_back(decode_front(replies[k], problem, all[ids[k]]));
      keys.push_back(all[ids[k]].key());
      take(ids[k], fronts.back(), batch_no, false);
      ++out.solved;
    }
    if (o.on_batch) o.on_batch(fronts, keys);
    record_history();
    ++batch_no;
    interrupted = stopped() || !progress();
  }
  bool filled = true;
  if (!interrupted) {
    std::map<std::size_t, std::set<long long>> tried;
    std::set<std::size_t> polished;
    for (int round = 0; round < o.fill_rounds; ++round) {
      // The hybrid's gap filling (bisecting towards each structure's own next
      // point) and its polishing of every front structure's unconstrained end.
      std::vector<std::vector<double>> own(all.size());
      for (std::size_t i = 0; i < all.size(); ++i) {
        for (const DesignResult& p : points[i]) own[i].push_back(model::total_length(p.design));
        std::sort(own[i].begin(), own[i].end());
      }
      std::vector<StructureJob> fills = plan_gap_fills(archive, problem, all, tried,
                                                       static_cast<std::size_t>(o.fill_jobs), o.solve, o.seed + round, own);
      std::vector<StructureJob> polish = plan_polish(archive, problem, all, polished, all.size(), tol[0],
                                                     o.polish, o.seed + round);
      out.polished += polish.size();
      for (StructureJob& j : polish) fills.push_back(std::move(j));
      if (fills.empty()) break;
      ++out.fill_rounds;
      // Jobs a resumed run finds in the store are taken, the others solved;
      // all in the plan's order (the archive's state after the round does
      // not depend on which were stored).
      std::vector<std::string> jobs, keys;
      for (std::size_t k = 0; k < fills.size(); ++k) {
        keys.push_back(fill_key(fills[k].canonical, round, k));
        if (!o.done.count(keys.back())) jobs.push_back(encode(fills[k]));
      }
      const std::vector<std::string> replies = jobs.empty() ? std::vector<std::string>{} : pool.run(jobs);
      std::vector<StructureFront> fronts;
      std::vector<std::string> new_keys;
      for (std::size_t k = 0, r = 0; k < fills.size(); ++k) {
        const std::size_t id = id_of.at(fills[k].canonical);
        if (const auto stored = o.done.find(keys[k]); stored != o.done.end()) {
          take(id, stored->second, batch_no, true);
          ++out.fills_resumed;
        } else {
          fronts.push_back(decode_front(replies[r++], problem, all[id]));
          new_keys.push_back(keys[k]);
          take(id, fronts.back(), batch_no, true);
        }
      }
      if (o.on_batch && !fronts.empty()) o.on_batch(fronts, new_keys);
      record_history();
      ++batch_no;
      if (stopped() || !progress()) {
        filled = false;
        break;
      }
    }
  }
  out.complete = !interrupted && filled;
  out.search.archive = ParetoArchive<DesignResult>(tol);
  for (const auto& e : archive.entries()) out.search.archive.offer(e.point, e.value.first);
  out.search.evaluations = static_cast<long long>(out.search.structures.size());
  out.search.wall_time_s = elapsed();
  out.search.stopped_early = interrupted || !filled;
  return out;
}

}  // namespace rdopt::solver
