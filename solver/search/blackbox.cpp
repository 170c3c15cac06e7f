#include "solver/search/blackbox.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <unordered_map>

#include "solver/parallel/thread_pool.hpp"
#include "solver/parallel/byte_codec.hpp"

namespace rdopt::solver {

using Clock = std::chrono::steady_clock;

model::Design decode_genome(const Genome& genome) {
  model::Design d;
  for (std::size_t i = 0; i < genome.categorical.size(); ++i) {
    const model::ModuleType t = model::kAllModuleTypes.at(genome.categorical[i]);
    const model::Interval b = model::length_bounds(t);
    d.types.push_back(t);
    d.lengths.push_back(b.lower + (b.upper - b.lower) * genome.real.at(i));
  }
  return d;
}

Genome encode_design(const model::Design& design) {
  Genome g;
  for (std::size_t i = 0; i < design.types.size(); ++i) {
    const auto it = std::find(model::kAllModuleTypes.begin(), model::kAllModuleTypes.end(), design.types[i]);
    g.categorical.push_back(static_cast<int>(it - model::kAllModuleTypes.begin()));
    const model::Interval b = model::length_bounds(design.types[i]);
    g.real.push_back((design.lengths[i] - b.lower) / (b.upper - b.lower));
  }
  return g;
}

namespace {

// A stored evaluation. Only the designs that entered the archive keep their
// joint vectors (errors recomputed by FK when read back): a resumed run replays
// the same offers to the same archive, so the rest are only ever read for their
// objectives, 16 bytes where the joint vectors take ~10x that. Both start with
// a 4-byte tag; a record without one is a joint-vector record of an older store
// (its first 8 bytes are a target count, never these tags).
constexpr char kWithJoints[4] = {'R', 'D', '2', 'q'};
constexpr char kObjectivesOnly[4] = {'R', 'D', '2', 'o'};

std::string encode_design_result(const DesignResult& r, bool with_joints) {
  ByteWriter w;
  w.bytes().append(with_joints ? kWithJoints : kObjectivesOnly, 4);
  if (with_joints) {
    w.i64(static_cast<long long>(r.targets.size()));
    for (const TargetResult& t : r.targets) w.f64s(t.q.data(), static_cast<std::size_t>(t.q.size()));
  } else {
    w.f64(r.e_task);
    w.f64(r.e_design);
  }
  return w.bytes();
}

// An objectives-only record decodes to a result without targets.
DesignResult decode_design_result(const std::string& bytes, const problems::Problem& problem,
                                  const model::Design& design) {
  const bool tagged = bytes.size() >= 4 && (bytes.compare(0, 4, kWithJoints, 4) == 0 ||
                                            bytes.compare(0, 4, kObjectivesOnly, 4) == 0);
  const std::string body = tagged ? bytes.substr(4) : bytes;
  ByteReader r(body);
  if (tagged && bytes[3] == kObjectivesOnly[3]) {
    DesignResult d;
    d.design = design;
    d.e_task = r.f64();
    d.e_design = r.f64();
    return d;
  }
  std::vector<Eigen::VectorXd> q;
  const long long n = r.i64();
  for (long long t = 0; t < n; ++t) {
    const std::vector<double> v = r.f64s();
    q.push_back(Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())));
  }
  return recompute(problem, design, q);
}

std::string genome_key(const Genome& g) {
  std::string key(g.categorical.size() * sizeof(int) + g.real.size() * sizeof(double), '\0');
  std::memcpy(key.data(), g.categorical.data(), g.categorical.size() * sizeof(int));
  std::memcpy(key.data() + g.categorical.size() * sizeof(int), g.real.data(), g.real.size() * sizeof(double));
  return key;
}

}  // namespace

SearchResult run_blackbox(const problems::Problem& problem, const BlackBoxOptions& options) {
  if (options.max_trials <= 0 && !options.time_budget) {
    throw std::invalid_argument("black-box search needs a trial or a time budget");
  }
  const auto start = Clock::now();
  auto elapsed = [&] {
    return options.elapsed_offset_s + std::chrono::duration<double>(Clock::now() - start).count();
  };

  Nsga2Options nsga = options.nsga2;
  nsga.seed = mix_seed(options.seed, 0x4e534741);  // "NSGA"
  IkOptions ik = options.ik;
  ik.seed = mix_seed(options.seed, 0x494b);  // "IK"
  Nsga2 sampler(std::vector<int>(problem.num_modules, static_cast<int>(model::kAllModuleTypes.size())),
                problem.num_modules, nsga);
  const auto targets = problem.target_poses();
  ThreadPool pool(options.workers);

  SearchResult out;
  out.archive = ParetoArchive<DesignResult>(task_tolerance(problem, ik.tolerance));
  std::unordered_map<std::string, Point2> cache;
  const double budget_s = options.time_budget ? options.time_budget->count() : 0.0;
  long long trials = 0;
  while (true) {
    if (options.max_trials > 0 && trials >= options.max_trials) break;
    if (options.time_budget && elapsed() >= budget_s) break;

    const auto t_sample = Clock::now();
    std::vector<Genome> genomes = sampler.ask();
    if (options.max_trials > 0 && trials + static_cast<long long>(genomes.size()) > options.max_trials) {
      genomes.resize(static_cast<std::size_t>(options.max_trials - trials));
    }
    // Distinct genomes not seen before are evaluated; the rest come from the cache.
    std::vector<std::size_t> fresh;
    std::unordered_map<std::string, std::size_t> first_in_batch;
    std::vector<std::string> keys;
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      keys.push_back(genome_key(genomes[i]));
      if (cache.count(keys[i]) == 0 && first_in_batch.emplace(keys[i], i).second) fresh.push_back(i);
    }
    out.sampling_time_s += std::chrono::duration<double>(Clock::now() - t_sample).count();

    const auto t_eval = Clock::now();
    std::vector<DesignResult> results(fresh.size());
    std::vector<double> done_at(fresh.size());
    // Stored evaluations of a resumed run are taken, not computed again.
    std::vector<std::size_t> compute;
    for (std::size_t k = 0; k < fresh.size(); ++k) {
      const std::optional<std::string> stored = options.store ? options.store->find(keys[fresh[k]]) : std::nullopt;
      if (stored) {
        results[k] = decode_design_result(*stored, problem, decode_genome(genomes[fresh[k]]));
        done_at[k] = elapsed();
        ++out.from_store;
      } else {
        compute.push_back(k);
      }
    }
    pool.run(compute.size(), [&](std::size_t c, int) {
      const std::size_t k = compute[c];
      results[k] = evaluate_design(problem, decode_genome(genomes[fresh[k]]), ik);
      done_at[k] = elapsed();
    });
    out.evaluation_time_s += std::chrono::duration<double>(Clock::now() - t_eval).count();

    const auto t_book = Clock::now();
    std::vector<Point2> objectives(genomes.size());
    std::vector<char> entered(fresh.size(), 0);
    std::unordered_map<std::size_t, std::size_t> fresh_slot;
    for (std::size_t k = 0; k < fresh.size(); ++k) fresh_slot[fresh[k]] = k;
    const double batch_done = elapsed();
    for (std::size_t i = 0; i < genomes.size(); ++i) {
      TrialRecord rec;
      rec.number = trials + static_cast<long long>(i);
      rec.generation = sampler.generation();
      rec.design = decode_genome(genomes[i]);
      if (auto it = fresh_slot.find(i); it != fresh_slot.end()) {
        DesignResult& r = results[it->second];
        objectives[i] = {r.e_task, r.e_design};
        cache.emplace(keys[i], objectives[i]);
        // A stored record without joint vectors is one the archive refused when it
        // was computed, so it refuses it again; if not (a store of another build),
        // the design is evaluated again rather than archived without its joints.
        if (r.targets.empty() && out.archive.accepts(objectives[i])) {
          r = evaluate_design(problem, r.design, ik);
          objectives[i] = {r.e_task, r.e_design};
          cache[keys[i]] = objectives[i];
        }
        entered[it->second] = out.archive.offer(objectives[i], r);
        rec.elapsed_s = done_at[it->second];
      } else {
        objectives[i] = cache.at(keys[i]);
        rec.cached = true;
        rec.elapsed_s = batch_done;
      }
      rec.e_task = objectives[i][0];
      rec.e_design = objectives[i][1];
      out.trials.push_back(std::move(rec));
    }
    if (options.store && !compute.empty()) {
      std::vector<std::pair<std::string, std::string>> batch;
      for (std::size_t k : compute) batch.emplace_back(keys[fresh[k]], encode_design_result(results[k], entered[k]));
      options.store->store(batch);
    }
    sampler.tell(objectives);
    trials += static_cast<long long>(genomes.size());
    out.evaluations += static_cast<long long>(fresh.size());
    const double hv = out.archive.hypervolume(problem.reference_point);
    out.history.push_back({elapsed(), trials, out.evaluations, hv});
    out.sampling_time_s += std::chrono::duration<double>(Clock::now() - t_book).count();

    if (options.on_generation) {
      out.wall_time_s = elapsed();
      const SearchProgress p{out.wall_time_s, budget_s, trials, options.max_trials, out.evaluations,
                             out.archive.size(), hv, &out};
      if (!options.on_generation(p)) {
        out.stopped_early = true;
        break;
      }
    }
  }
  out.wall_time_s = elapsed();
  return out;
}

}  // namespace rdopt::solver
