#include "solver/structure.hpp"

#include <algorithm>
#include <set>
#include <stdexcept>

namespace rdopt::solver {

using model::ModuleType;

namespace {
bool along_axis(ModuleType t) {
  return t == ModuleType::kYaw || t == ModuleType::kSlide || t == ModuleType::kFixed;
}
int run_order(ModuleType t) { return t == ModuleType::kSlide ? 0 : t == ModuleType::kYaw ? 1 : 2; }
}  // namespace

CanonicalStructure canonicalize(const model::Structure& genome) {
  CanonicalStructure c;
  c.types = genome;
  auto& t = c.types;
  for (std::size_t i = 0; i < t.size(); ++i) c.source.push_back(static_cast<int>(i));
  for (std::size_t i = 0; i < t.size();) {
    if (!along_axis(t[i])) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < t.size() && along_axis(t[j])) ++j;
    // Within the run [i, j): at most one S and one Y, then order S, Y, F.
    int yaws = 0, slides = 0;
    for (std::size_t k = i; k < j; ++k) {
      if (t[k] == ModuleType::kYaw && ++yaws > 1) t[k] = ModuleType::kFixed, c.redundant = true;
      if (t[k] == ModuleType::kSlide && ++slides > 1) t[k] = ModuleType::kFixed, c.redundant = true;
    }
    std::vector<std::pair<ModuleType, int>> run;
    for (std::size_t k = i; k < j; ++k) run.emplace_back(t[k], c.source[k]);
    std::stable_sort(run.begin(), run.end(),
                     [](const auto& a, const auto& b) { return run_order(a.first) < run_order(b.first); });
    for (std::size_t k = i; k < j; ++k) t[k] = run[k - i].first, c.source[k] = run[k - i].second;
    i = j;
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    if (t[i] == ModuleType::kFixed && i > 0 && t[i - 1] == ModuleType::kFixed) {
      c.run_length.back() += 1;
      c.reduced_bounds.back().lower += model::length_bounds(ModuleType::kFixed).lower;
      c.reduced_bounds.back().upper += model::length_bounds(ModuleType::kFixed).upper;
      continue;
    }
    c.reduced.push_back(t[i]);
    c.reduced_bounds.push_back(model::length_bounds(t[i]));
    c.run_length.push_back(1);
  }
  return c;
}

std::vector<CanonicalStructure> all_canonical_structures(int modules) {
  if (modules < 1 || modules > 10) throw std::invalid_argument("all_canonical_structures: 1 to 10 modules");
  std::vector<CanonicalStructure> out;
  std::set<std::string> seen;
  model::Structure g(static_cast<std::size_t>(modules));
  long long total = 1;
  for (int m = 0; m < modules; ++m) total *= 6;
  for (long long i = 0; i < total; ++i) {
    long long x = i;
    for (int m = 0; m < modules; ++m, x /= 6) g[static_cast<std::size_t>(m)] = model::kAllModuleTypes[x % 6];
    CanonicalStructure c = canonicalize(g);
    if (c.redundant || !seen.insert(c.key()).second) continue;
    out.push_back(std::move(c));
  }
  auto lower = [](const CanonicalStructure& c) {
    double lo = 0;
    for (const auto& b : c.reduced_bounds) lo += b.lower;
    return lo;
  };
  std::stable_sort(out.begin(), out.end(), [&](const CanonicalStructure& a, const CanonicalStructure& b) {
    const int da = model::joint_count(a.types), db = model::joint_count(b.types);
    if (da != db) return da < db;
    const double la = lower(a), lb = lower(b);
    if (la != lb) return la < lb;
    return a.key() < b.key();
  });
  return out;
}

std::vector<double> expand_lengths(const CanonicalStructure& s, const std::vector<double>& reduced) {
  if (reduced.size() != s.reduced.size()) throw std::invalid_argument("expand_lengths: wrong size");
  std::vector<double> out;
  for (std::size_t r = 0; r < reduced.size(); ++r) {
    for (int k = 0; k < s.run_length[r]; ++k) out.push_back(reduced[r] / s.run_length[r]);
  }
  return out;
}

std::vector<double> reduce_lengths(const CanonicalStructure& s, const std::vector<double>& lengths) {
  if (lengths.size() != s.types.size()) throw std::invalid_argument("reduce_lengths: wrong size");
  std::vector<double> out;
  std::size_t m = 0;
  for (std::size_t r = 0; r < s.reduced.size(); ++r) {
    double sum = 0;
    for (int k = 0; k < s.run_length[r]; ++k) sum += lengths[m++];
    out.push_back(sum);
  }
  return out;
}

}  // namespace rdopt::solver
