#include "rdopt/solver/search/prescreen.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include "rdopt/solver/parallel/jobs.hpp"

namespace rdopt::solver {

void Prescreen::run(int generation, const KnownStructures& known, const std::set<std::string>& ruled_out,
                    Screening& screening, const ScreenFn& screen) {
  if (generation < policy_.generation) return;
  const int step = generation - policy_.generation;  // generations since the pre-screen began
  if (policy_.by_level) {
    levels(2 + step, 2 + step, known, ruled_out, screening, screen);
  } else if (step == 0) {
    levels(2, policy_.max_dof, known, ruled_out, screening, screen);
  }
}

// Every canonical structure with lo..hi joint variables (at most max_dof,
// fewer on long chains); the unsolved ones wait in pending_ (and those a
// deadline left unscreened are screened by the next generations).
void Prescreen::levels(int lo, int hi, const KnownStructures& known, const std::set<std::string>& ruled_out,
                       Screening& screening, const ScreenFn& screen) {
  if (policy_.max_dof < 2) return;
  int max_dof = policy_.max_dof;
  while (max_dof > 1 && space_.canonical_structure_count(problem_.num_modules, max_dof) > policy_.max_structures) {
    --max_dof;
  }
  hi = std::min(hi, max_dof);
  if (lo > hi) return;
  std::vector<const CanonicalStructure*> list;
  const std::size_t before = pending_.size();
  for (const CanonicalStructure& c : space_.canonical_structures(problem_.num_modules, hi)) {
    if (c.dof() < lo || known.contains(c.key()) || ruled_out.count(c.key()) || known.dominated_by_bound(c)) continue;
    pending_.push_back(c);
  }
  for (std::size_t i = before; i < pending_.size(); ++i) {
    list.push_back(&pending_[i]);
    ++level_size_[pending_[i].dof()];
  }
  screen_levels(list, known, screen);
  rescreen_best(lo, hi, known, screening, screen);
}

void Prescreen::screen_levels(const std::vector<const CanonicalStructure*>& structures, const KnownStructures& known,
                              const ScreenFn& screen) const {
  std::map<int, std::vector<const CanonicalStructure*>> by_dof;
  for (const CanonicalStructure* c : structures) by_dof[c->dof()].push_back(c);
  for (const auto& [dof, level] : by_dof) {
    screen(
        level, [this, &known](const CanonicalStructure& s) { return lengths(s, known); }, level_starts(dof));
  }
}

int Prescreen::level_starts(int dof) const {
  const int least = policy_.starts == 0 ? policy_.ik_max_starts : std::min(policy_.starts, policy_.ik_max_starts);
  const auto it = level_size_.find(dof);
  if (policy_.level_pose_solves == 0 || dof <= policy_.relative_max_dof || it == level_size_.end()) return least;
  const double per_start = static_cast<double>(kScales.size() * it->second * problem_.targets.size());
  const double affordable = std::floor(static_cast<double>(policy_.level_pose_solves) / per_start);
  return static_cast<int>(
      std::clamp(affordable, static_cast<double>(least), static_cast<double>(policy_.ik_max_starts)));
}

// The `rescreen` best pre-screened structures of each DOF level (by epsilon
// to the front) screened again with the IK policy's starts: few starts rank
// most structures well enough, but can miss the one IK branch that makes a
// structure the best of its level.
void Prescreen::rescreen_best(int lo, int hi, const KnownStructures& known, Screening& screening,
                              const ScreenFn& screen) {
  if (policy_.rescreen <= 0) return;
  const std::vector<Point2> front = sorted_front(known.archive());
  std::map<int, std::vector<std::pair<double, const CanonicalStructure*>>> by_dof;
  for (const CanonicalStructure& c : pending_) {
    if (c.dof() < lo || c.dof() > hi || level_starts(c.dof()) >= policy_.ik_max_starts) continue;
    if (screening.screened(c.key())) by_dof[c.dof()].push_back({screening.epsilon(c.key(), front), &c});
  }
  std::vector<const CanonicalStructure*> best;
  for (auto& [dof, list] : by_dof) {
    std::stable_sort(list.begin(), list.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    for (std::size_t i = 0; i < list.size() && i < static_cast<std::size_t>(policy_.rescreen); ++i) {
      screening.forget(list[i].second->key());
      best.push_back(list[i].second);
    }
  }
  screen(
      best, [this, &known](const CanonicalStructure& s) { return lengths(s, known); }, 0);
}

// Three scales, and on the small levels the relative's lengths first.
std::vector<std::vector<double>> Prescreen::lengths(const CanonicalStructure& s, const KnownStructures& known) const {
  std::vector<std::vector<double>> L;
  if (s.dof() <= policy_.relative_max_dof) {
    for (const Solution& w : known.warm_starts(s, false)) L.push_back(w.lengths);
  }
  for (double scale : kScales)
    L.push_back(lengths_scaled_to(space_.length_bounds_of(s.types), problem_.reach(), scale));
  return L;
}

}  // namespace rdopt::solver
