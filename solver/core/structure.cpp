#include "solver/core/structure.hpp"

#include <algorithm>
#include <climits>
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

std::vector<CanonicalStructure> canonical_structures(int modules, int max_dof) {
  if (modules < 1 || modules > 64) throw std::invalid_argument("canonical_structures: 1 to 64 modules");
  std::vector<CanonicalStructure> out;
  std::set<std::string> seen;
  model::Structure g(static_cast<std::size_t>(modules));
  // Genomes in the order of counting i = 0 .. 6^N - 1 with module m the m-th base-6 digit of i (module N - 1 the most
  // significant), skipping those with more than max_dof joint variables: each class keeps the `source` of its first
  // genome, the same one for any max_dof. A genome that is not redundant has its class's DOF.
  const auto visit = [&](const auto& self, int m, int dof) -> void {
    if (m < 0) {
      CanonicalStructure c = canonicalize(g);
      if (!c.redundant && seen.insert(c.key()).second) out.push_back(std::move(c));
      return;
    }
    for (ModuleType t : model::kAllModuleTypes) {
      if (dof + model::dof(t) > max_dof) continue;
      g[static_cast<std::size_t>(m)] = t;
      self(self, m - 1, dof + model::dof(t));
    }
  };
  visit(visit, modules - 1, 0);
  std::stable_sort(out.begin(), out.end(), [&](const CanonicalStructure& a, const CanonicalStructure& b) {
    const int da = a.dof(), db = b.dof();
    if (da != db) return da < db;
    const double la = a.min_total_length(), lb = b.min_total_length();
    if (la != lb) return la < lb;
    return a.key() < b.key();
  });
  return out;
}

long long canonical_structure_count(int modules, int max_dof) {
  if (modules < 1 || modules > 64) throw std::invalid_argument("canonical_structure_count: 1 to 64 modules");
  if (max_dof < 0) return 0;
  // count[state][dof] over the modules so far; state 0: no Y/S/F run open (or at the start), 1: the run has its S
  // (a Y or F may follow), 2: the run has its Y or an F (only F may follow).
  const auto d = static_cast<std::size_t>(std::min(max_dof, 2 * modules));
  // Saturating at LLONG_MAX: all the classes of N >= 27 modules overflow a long long.
  const auto add = [](long long& x, long long y) { x = x > LLONG_MAX - y ? LLONG_MAX : x + y; };
  std::vector<std::vector<long long>> count(3, std::vector<long long>(d + 1, 0)), next = count;
  count[0][0] = 1;
  for (int m = 0; m < modules; ++m) {
    for (auto& row : next) std::fill(row.begin(), row.end(), 0);
    for (int st = 0; st < 3; ++st) {
      for (std::size_t k = 0; k <= d; ++k) {
        const long long c = count[st][k];
        if (c == 0) continue;
        if (k + 1 <= d) add(next[0][k + 1], c), add(next[0][k + 1], c);  // R, P
        if (k + 2 <= d) add(next[0][k + 2], c);                          // O
        add(next[2][k], c);                                              // F
        if (st == 0 && k + 1 <= d) add(next[1][k + 1], c);               // S
        if (st < 2 && k + 1 <= d) add(next[2][k + 1], c);                // Y
      }
    }
    std::swap(count, next);
  }
  long long total = 0;
  for (const auto& row : count)
    for (long long c : row) add(total, c);
  return total;
}

std::vector<CanonicalStructure> all_canonical_structures(int modules) {
  if (modules < 1 || modules > 10) throw std::invalid_argument("all_canonical_structures: 1 to 10 modules");
  return canonical_structures(modules, 2 * modules);
}

double CanonicalStructure::min_total_length() const {
  double lo = 0;
  for (const auto& b : reduced_bounds) lo += b.lower;
  return lo;
}

double CanonicalStructure::max_total_length() const {
  double hi = 0;
  for (const auto& b : reduced_bounds) hi += b.upper;
  return hi;
}

std::vector<double> lengths_scaled_to(const std::vector<model::Interval>& bounds, double reach, double scale) {
  double lo = 0, span = 0;
  for (const auto& b : bounds) lo += b.lower, span += b.upper - b.lower;
  const double a = std::clamp((scale * reach - lo) / std::max(span, 1e-12), 0.0, 1.0);
  std::vector<double> L;
  for (const auto& b : bounds) L.push_back(b.lower + a * (b.upper - b.lower));
  return L;
}

std::vector<model::Interval> length_bounds_of(const model::Structure& types) {
  std::vector<model::Interval> out;
  for (ModuleType t : types) out.push_back(model::length_bounds(t));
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
