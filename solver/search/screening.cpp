#include "rdopt/solver/search/screening.hpp"

#include <algorithm>
#include <limits>
#include <set>

#include "rdopt/solver/support/random.hpp"
#include "rdopt/solver/parallel/jobs.hpp"
#include "rdopt/solver/search/known_structures.hpp"

namespace rdopt::solver {

void Screening::screen(const std::vector<const CanonicalStructure*>& structures, const LengthsOf& lengths_of,
                       std::optional<Clock::time_point> deadline, std::optional<Clock::time_point> stop_at,
                       int generation, JobRunner& runner, const std::function<double()>& elapsed, SearchResult& out,
                       int max_starts) {
  std::vector<const CanonicalStructure*> todo;
  std::set<std::string> seen;
  for (const CanonicalStructure* s : structures) {
    if (!screened(s->key()) && seen.insert(s->key()).second) todo.push_back(s);
  }
  if (todo.empty()) return;
  const std::size_t chunks = std::min(todo.size(), static_cast<std::size_t>(2 * runner.workers()));
  std::vector<ScreenJob> sj(chunks);
  for (std::size_t k = 0; k < todo.size(); ++k) {
    ScreenJob& j = sj[k % chunks];
    j.canonical.push_back(todo[k]->key());
    j.lengths.push_back(lengths_of(*todo[k]));
  }
  std::vector<std::string> jobs;
  for (ScreenJob& j : sj) {
    j.ik = ik_;
    if (max_starts > 0) j.ik.max_starts = std::min(j.ik.max_starts, max_starts);
    j.ik.seed = mix_seed(seed_, streams::kScreening + static_cast<std::uint64_t>(generation));
    j.deadline = deadline;
    jobs.push_back(encode(j));
  }
  const JobRunner::Batch batch = runner.run_until(jobs, stop_at);  // stopped: the chunks that came back count
  take(sj, batch.replies, generation, elapsed, out);
  if (batch.stopped) throw PoolStopped("the run's time is up");
}

void Screening::take(const std::vector<ScreenJob>& sj, const std::vector<std::optional<std::string>>& replies,
                     int generation, const std::function<double()>& elapsed, SearchResult& out) {
  for (std::size_t c = 0; c < sj.size(); ++c) {
    if (!replies[c]) continue;
    const auto results = decode_screen(*replies[c], problem_, sj[c]);
    for (std::size_t i = 0; i < results.size(); ++i) {
      for (const DesignResult& r : results[i]) out.trials.push_back(make_trial(r, out.trials, generation, elapsed()));
      designs_[sj[c].canonical[i]] = results[i];
      ++out.screened;
    }
  }
}

double Screening::epsilon(const std::string& key, const std::vector<Point2>& sorted_front) const {
  return epsilon_to_front(designs_.at(key), sorted_front);
}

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

}  // namespace rdopt::solver
