#include "rdopt/solver/search/blackbox.hpp"

#include <algorithm>
#include <concepts>
#include <cstring>
#include <type_traits>
#include <stdexcept>
#include <unordered_map>

#include "rdopt/solver/support/thread_pool.hpp"
#include "rdopt/solver/parallel/byte_codec.hpp"
#include "rdopt/solver/parallel/jobs.hpp"
#include "rdopt/solver/inner/evaluate.hpp"

namespace rdopt::solver {

model::Design decode_genome(const problems::Problem& problem, const Genome& genome) {
  model::Design d;
  for (std::size_t i = 0; i < genome.categorical.size(); ++i) {
    const model::ModuleType t = problem.types.at(static_cast<std::size_t>(genome.categorical[i]));
    const model::Interval b = (*problem.catalog)[t].length;
    d.types.push_back(t);
    d.lengths.push_back(b.lower + (b.upper - b.lower) * genome.real.at(i));
  }
  return d;
}

Genome encode_design(const problems::Problem& problem, const model::Design& design) {
  Genome g;
  for (std::size_t i = 0; i < design.types.size(); ++i) {
    const auto it = std::find(problem.types.begin(), problem.types.end(), design.types[i]);
    if (it == problem.types.end()) throw std::invalid_argument("encode_design: a module type the problem does not use");
    g.categorical.push_back(static_cast<int>(it - problem.types.begin()));
    const model::Interval b = (*problem.catalog)[design.types[i]].length;
    g.real.push_back(b.upper > b.lower ? (design.lengths[i] - b.lower) / (b.upper - b.lower) : 0.0);
  }
  return g;
}

namespace {

// A stored evaluation. Only the designs that entered the archive keep their
// joint vectors (errors recomputed by FK when read back): a resumed run replays
// the same offers to the same archive, so the rest are only ever read for their
// objectives, 24 bytes where the joint vectors take ~10x that.
struct StoredEvaluation {
  std::vector<Eigen::VectorXd> q;  ///< empty: the archive refused the design
  double e_task = 0;
  double e_design = 0;
};
template <class V, class T>
requires std::same_as<std::remove_const_t<T>, StoredEvaluation>
void fields(V& v, T& e) { v(e.q, e.e_task, e.e_design); }

std::string encode_design_result(const DesignResult& r, bool with_joints) {
  StoredEvaluation e{{}, r.e_task, r.e_design};
  if (with_joints) {
    for (const TargetResult& t : r.targets) e.q.push_back(t.q);
  }
  return encode_record(e);
}

// A record without joint vectors decodes to a result without targets.
DesignResult decode_design_result(const std::string& bytes, const problems::Problem& problem,
                                  const model::Design& design) {
  const StoredEvaluation e = decode_record<StoredEvaluation>(bytes);
  if (!e.q.empty()) return recompute(problem, design, e.q);
  DesignResult d;
  d.design = design;
  d.e_task = e.e_task;
  d.e_design = e.e_design;
  return d;
}

std::string genome_key(const Genome& g) {
  std::string key(g.categorical.size() * sizeof(int) + g.real.size() * sizeof(double), '\0');
  std::memcpy(key.data(), g.categorical.data(), g.categorical.size() * sizeof(int));
  std::memcpy(key.data() + g.categorical.size() * sizeof(int), g.real.data(), g.real.size() * sizeof(double));
  return key;
}

/// One generation's trials: the genomes asked, their cache keys, and which
/// are evaluated (the first of each genome not seen before).
struct Generation {
  std::vector<Genome> genomes;
  std::vector<std::string> keys;
  std::vector<std::size_t> fresh;     ///< indices into genomes
  std::vector<DesignResult> results;  ///< per fresh genome
  std::vector<double> done_at;        ///< per fresh genome: when its result was known
  std::vector<std::size_t> computed;  ///< indices into fresh: evaluated now (not from the store)
  std::vector<Point2> objectives;     ///< per genome
};

class BlackBoxSearch {
 public:
  BlackBoxSearch(const problems::Problem& problem, const BlackBoxOptions& o)
      : problem_(problem),
        o_(with_normalized_budget(o)),
        ik_(seeded(o.ik, mix_seed(o.run.seed, streams::kBlackBoxIk))),
        sampler_(std::vector<int>(problem.num_modules, static_cast<int>(problem.types.size())), problem.num_modules,
                 seeded(o.nsga2, mix_seed(o.run.seed, streams::kBlackBoxSampler))),
        pool_(o.run.pool ? 1 : o.run.workers) {
    out_.archive = ParetoArchive<DesignResult>(task_tolerance(problem, ik_.tolerance));
  }

  SearchResult run() {
    while (!out_of_budget()) {
      const auto t_ask = Clock::now();
      Generation g = ask();
      out_.sampling_time_s += seconds_since(t_ask);
      const auto t_eval = Clock::now();
      evaluate(g);
      out_.evaluation_time_s += seconds_since(t_eval);
      const auto t_book = Clock::now();
      book(g);
      sampler_.tell(g.objectives);
      trials_ += static_cast<long long>(g.genomes.size());
      out_.evaluations += static_cast<long long>(g.fresh.size());
      out_.history.push_back(
          {elapsed(), trials_, out_.evaluations, out_.archive.hypervolume(problem_.reference_point)});
      out_.sampling_time_s += seconds_since(t_book);
      if (!report_progress()) {
        out_.stopped_early = true;
        break;
      }
    }
    out_.wall_time_s = elapsed();
    return std::move(out_);
  }

 private:
  static BlackBoxOptions with_normalized_budget(BlackBoxOptions o) {
    o.budget = o.budget.normalized();
    return o;
  }
  template <typename Options>
  static Options seeded(Options o, std::uint64_t seed) {
    o.seed = seed;
    return o;
  }
  static double seconds_since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }
  double elapsed() const { return clock_.elapsed(); }

  // When the time budget ends, by the steady clock (none without one).
  std::optional<Clock::time_point> budget_end() const {
    if (!o_.budget.seconds) return std::nullopt;
    return Clock::now() +
           std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(*o_.budget.seconds - elapsed()));
  }

  bool out_of_budget() const {
    if (o_.budget.count > 0 && trials_ >= o_.budget.count) return true;
    return o_.budget.seconds && elapsed() >= *o_.budget.seconds;
  }

  // The sampler's next genomes, cut to the trial budget; distinct genomes not
  // seen before are evaluated, the rest come from the cache.
  Generation ask() {
    Generation g;
    g.genomes = sampler_.ask();
    if (o_.budget.count > 0 && trials_ + static_cast<long long>(g.genomes.size()) > o_.budget.count) {
      g.genomes.resize(static_cast<std::size_t>(o_.budget.count - trials_));
    }
    std::unordered_map<std::string, std::size_t> first_in_batch;
    for (std::size_t i = 0; i < g.genomes.size(); ++i) {
      g.keys.push_back(genome_key(g.genomes[i]));
      if (cache_.count(g.keys[i]) == 0 && first_in_batch.emplace(g.keys[i], i).second) g.fresh.push_back(i);
    }
    return g;
  }

  // Stored evaluations of a resumed run are taken, the others computed on
  // the thread pool.
  void evaluate(Generation& g) {
    g.results.resize(g.fresh.size());
    g.done_at.resize(g.fresh.size());
    for (std::size_t k = 0; k < g.fresh.size(); ++k) {
      const std::size_t i = g.fresh[k];
      const std::optional<std::string> stored = o_.run.store ? o_.run.store->find(g.keys[i]) : std::nullopt;
      if (!stored) {
        g.computed.push_back(k);
        continue;
      }
      g.results[k] = decode_design_result(*stored, problem_, decode_genome(problem_, g.genomes[i]));
      clock_.replayed();
      g.done_at[k] = elapsed();
      ++out_.from_store;
    }
    if (!g.computed.empty()) clock_.computing();
    // Under a time budget no trial starts past its end (a generation of a
    // large target set takes seconds); the generation is then cut short.
    std::vector<char> done(g.computed.size(), 0);
    if (o_.run.pool) {
      evaluate_on_pool(g, done);
    } else {
      const std::optional<Clock::time_point> end = budget_end();
      pool_.run(g.computed.size(), [&](std::size_t c, int) {
        if (end && Clock::now() >= *end) return;
        const std::size_t k = g.computed[c];
        std::optional<DesignResult> r =
            evaluate_design_until(problem_, decode_genome(problem_, g.genomes[g.fresh[k]]), ik_, end);
        if (!r) return;  // the budget ended inside it
        g.results[k] = std::move(*r);
        g.done_at[k] = elapsed();
        done[c] = 1;
      });
    }
    if (std::find(done.begin(), done.end(), 0) != done.end()) cut_at_first_missing(g, done);
  }

  // The computed trials as jobs of a few designs each (about four per
  // worker, so that rank 0 sends few messages), each job's designs starting
  // no later than the budget's end.
  void evaluate_on_pool(Generation& g, std::vector<char>& done) {
    const std::size_t n = g.computed.size(), workers = static_cast<std::size_t>(o_.run.pool->size());
    const std::size_t per_job = std::max<std::size_t>(1, (n + 4 * workers - 1) / (4 * workers));
    const std::optional<Clock::time_point> deadline = budget_end();
    std::vector<TrialsJob> jobs;
    std::vector<std::string> bytes;
    for (std::size_t c0 = 0; c0 < n; c0 += per_job) {
      TrialsJob job{{}, {}, ik_, deadline};
      for (std::size_t c = c0; c < std::min(n, c0 + per_job); ++c) {
        const model::Design d = decode_genome(problem_, g.genomes[g.fresh[g.computed[c]]]);
        job.types.push_back(d.types);
        job.lengths.push_back(d.lengths);
      }
      bytes.push_back(encode(job));
      jobs.push_back(std::move(job));
    }
    // Each reply is stored at once, joint vectors and all (book() replaces
    // the records of designs the archive refuses with their objectives): a
    // rank that dies mid-generation loses none of it.
    o_.run.pool->run(bytes, std::nullopt, [&](std::size_t j, const std::string& reply) {
      const std::vector<DesignResult> results = decode_trials(reply, problem_, jobs[j]);
      std::vector<std::pair<std::string, std::string>> records;
      for (std::size_t i = 0; i < results.size(); ++i) {
        const std::size_t c = j * per_job + i;
        g.results[g.computed[c]] = results[i];
        g.done_at[g.computed[c]] = elapsed();
        done[c] = 1;
        records.emplace_back(g.keys[g.fresh[g.computed[c]]], encode_design_result(results[i], true));
      }
      if (o_.run.store && !records.empty()) o_.run.store->store(records);
    });
  }

  // Keeps the generation's trials before its first fresh genome left
  // unevaluated (a later trial may repeat an earlier one of the generation,
  // never one after it, so the prefix is whole).
  static void cut_at_first_missing(Generation& g, const std::vector<char>& done) {
    std::size_t cut = g.genomes.size();
    for (std::size_t c = 0; c < done.size(); ++c) {
      if (!done[c]) cut = std::min(cut, g.fresh[g.computed[c]]);
    }
    g.genomes.resize(cut);
    g.keys.resize(cut);
    std::size_t kept = 0;
    while (kept < g.fresh.size() && g.fresh[kept] < cut) ++kept;
    g.fresh.resize(kept);
    g.results.resize(kept);
    g.done_at.resize(kept);
    std::erase_if(g.computed, [&](std::size_t k) { return k >= kept; });
  }

  // Every trial recorded; the fresh ones offered to the archive, cached and
  // stored (in one transaction).
  void book(Generation& g) {
    g.objectives.resize(g.genomes.size());
    std::vector<char> entered(g.fresh.size(), 0);
    std::unordered_map<std::size_t, std::size_t> fresh_slot;
    for (std::size_t k = 0; k < g.fresh.size(); ++k) fresh_slot[g.fresh[k]] = k;
    const double batch_done = elapsed();
    for (std::size_t i = 0; i < g.genomes.size(); ++i) {
      TrialRecord rec;
      rec.number = trials_ + static_cast<long long>(i);
      rec.generation = sampler_.generation();
      rec.design = decode_genome(problem_, g.genomes[i]);
      if (const auto it = fresh_slot.find(i); it != fresh_slot.end()) {
        entered[it->second] = take(g.results[it->second], g.keys[i], g.objectives[i]);
        rec.elapsed_s = g.done_at[it->second];
      } else {
        g.objectives[i] = cache_.at(g.keys[i]);
        rec.cached = true;
        rec.elapsed_s = batch_done;
      }
      rec.e_task = g.objectives[i][0];
      rec.e_design = g.objectives[i][1];
      out_.trials.push_back(std::move(rec));
    }
    if (o_.run.store && !g.computed.empty()) {
      std::vector<std::pair<std::string, std::string>> batch;
      for (std::size_t k : g.computed) {
        batch.emplace_back(g.keys[g.fresh[k]], encode_design_result(g.results[k], entered[k]));
      }
      o_.run.store->store(batch);
    }
  }

  // A fresh result into the cache and the archive; whether it entered.
  bool take(DesignResult& r, const std::string& key, Point2& objectives) {
    objectives = {r.e_task, r.e_design};
    cache_.emplace(key, objectives);
    // A stored record without joint vectors is one the archive refused when it
    // was computed, so it refuses it again; if not (a store of another build),
    // the design is evaluated again rather than archived without its joints.
    if (r.targets.empty() && out_.archive.accepts(objectives)) {
      r = evaluate_design(problem_, r.design, ik_);
      objectives = {r.e_task, r.e_design};
      cache_[key] = objectives;
    }
    return out_.archive.offer(objectives, r);
  }

  bool report_progress() {
    if (!o_.run.on_progress) return true;
    out_.wall_time_s = elapsed();
    const SearchProgress p{out_.wall_time_s,
                           o_.budget.seconds.value_or(0.0),
                           trials_,
                           o_.budget.count,
                           out_.evaluations,
                           out_.archive.size(),
                           out_.history.back().hypervolume,
                           out_.from_store,
                           [this]() -> const SearchResult& { return out_; }};
    return o_.run.on_progress(p);
  }

  const problems::Problem& problem_;
  const BlackBoxOptions o_;
  const IkOptions ik_;
  Nsga2 sampler_;
  ThreadPool pool_;
  std::unordered_map<std::string, Point2> cache_;  // objectives per genome seen
  SearchResult out_;
  long long trials_ = 0;
  SessionClock clock_{o_.run.elapsed_offset_s};
};

}  // namespace

void BlackBoxOptions::validate() const {
  budget.validate();
  run.validate();
  nsga2.validate();
  ik.validate();
}

SearchResult run_blackbox(const problems::Problem& problem, const BlackBoxOptions& options) {
  options.validate();
  return BlackBoxSearch(problem, options).run();
}

}  // namespace rdopt::solver
