#include "rdopt/solver/structure/structure_space.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <optional>
#include <set>
#include <stdexcept>

namespace rdopt::solver {

using model::ModuleType;
using model::Step;

namespace {

constexpr double kTwoPi = 2.0 * 3.14159265358979323846;

bool along_link_axis(const Eigen::Vector3d& v) { return v.x() == 0 && v.y() == 0; }

// Every step about or along the link axis.
bool is_axial(const model::ModuleSpec& m) {
  for (const Step& s : m.steps) {
    switch (s.kind) {
      case Step::Kind::kTranslate:
        break;
      case Step::Kind::kOffset:
      case Step::Kind::kRevolute:
      case Step::Kind::kPrismatic:
        if (!along_link_axis(s.vector)) return false;
        break;
      case Step::Kind::kRotate:
        // About the link axis: it maps z onto itself (to rounding: Rz(a) from an axis-angle).
        if (std::abs(s.rotation(0, 2)) > 1e-12 || std::abs(s.rotation(1, 2)) > 1e-12 || s.rotation(2, 2) < 0)
          return false;
        break;
    }
  }
  return true;
}

// The fraction of L a module moves along its link axis at q = 0, if at q = 0 it
// is nothing but that translation (translate steps and joints whose range
// holds 0).
std::optional<double> plain_fraction(const model::ModuleSpec& m) {
  double f = 0;
  for (const Step& s : m.steps) {
    if (s.kind == Step::Kind::kTranslate) {
      f += s.fraction;
    } else if (!s.is_joint() || !s.range.contains(0.0)) {
      return std::nullopt;
    }
  }
  return f;
}

}  // namespace

StructureSpace::StructureSpace(model::CatalogPtr catalog, model::Structure types, Equivalence equivalence)
    : catalog_(std::move(catalog)), equivalence_(equivalence), types_(std::move(types)) {
  if (!catalog_) throw std::invalid_argument("StructureSpace: no catalog");
  if (types_.empty()) throw std::invalid_argument("StructureSpace: no module types");
  for (std::size_t i = 0; i < types_.size(); ++i) {
    if (model::index(types_[i]) >= catalog_->size() ||
        (i > 0 && model::index(types_[i]) <= model::index(types_[i - 1]))) {
      throw std::invalid_argument("StructureSpace: types must be the catalog's, in catalog order, each once");
    }
  }
  std::optional<ModuleType> jointless;
  ModuleType fewest = types_.front();
  for (ModuleType t : types_) {
    if (catalog_->dof(t) > 0) jointed_.push_back(t);
    if (catalog_->dof(t) == 0 && !jointless) jointless = t;
    if (catalog_->dof(t) < catalog_->dof(fewest)) fewest = t;
  }
  filler_ = jointless.value_or(fewest);
  roles_.resize(static_cast<std::size_t>(catalog_->size()));
  for (ModuleType t : catalog_->types()) {
    const model::ModuleSpec& m = (*catalog_)[t];
    Role& r = roles_[static_cast<std::size_t>(model::index(t))];
    if (!is_axial(m)) continue;
    bool revolute = false, prismatic = false;
    for (int k = 0; k < m.dof(); ++k) (m.is_revolute(k) ? revolute : prismatic) = true;
    const auto f = plain_fraction(m);
    r.mergeable = m.dof() == 0 && f && std::all_of(m.steps.begin(), m.steps.end(), [](const Step& s) {
                    return s.kind == Step::Kind::kTranslate;
                  });
    if (equivalence == Equivalence::kPhysical) continue;  // masses do not commute: no run reorders
    r.run_order = prismatic && !revolute ? 0 : revolute ? 1 : 2;
    // Redundant when a second one is: one joint, a full turn (Rz(a) Rz(b) =
    // Rz(a + b)) or (the paper's convention) a slide proportional to L; a
    // slide of a fixed stroke is not (two strokes reach twice as far).
    const Step* joint = m.dof() == 1 ? &m.steps[m.joint_steps()[0]] : nullptr;
    const bool full_turn = joint && revolute && joint->range.upper - joint->range.lower >= kTwoPi;
    const bool slide = joint && prismatic && joint->proportional;
    if (!(full_turn || slide) || !f) continue;
    for (ModuleType l : types_) {
      const model::ModuleSpec& link = (*catalog_)[l];
      const auto lf = plain_fraction(link);
      // The link must cost no more than the module at any of its lengths:
      // c_link L <= joint_cost + c L up to the module's upper bound.
      const bool cheaper = link.length_cost * m.length.upper <= m.joint_cost + m.length_cost * m.length.upper;
      if (link.dof() == 0 && lf && *lf == *f && link.length.lower <= m.length.lower &&
          link.length.upper >= m.length.upper && cheaper && is_axial(link)) {
        r.limited = true;
        r.replacement = l;
        break;
      }
    }
  }
}

CanonicalStructure StructureSpace::canonicalize(const model::Structure& genome) const {
  CanonicalStructure c;
  c.types = genome;
  auto& t = c.types;
  for (std::size_t i = 0; i < t.size(); ++i) c.source.push_back(static_cast<int>(i));
  const auto order = [this](ModuleType a, ModuleType b) {
    return role(a).run_order != role(b).run_order ? role(a).run_order < role(b).run_order
                                                  : model::index(a) < model::index(b);
  };
  for (std::size_t i = 0; i < t.size();) {
    if (role(t[i]).run_order < 0) {
      ++i;
      continue;
    }
    std::size_t j = i;
    while (j < t.size() && role(t[j]).run_order >= 0) ++j;
    // Within the run [i, j): one of each limited type, then ordered by role and type.
    std::vector<bool> seen(static_cast<std::size_t>(catalog_->size()), false);
    for (std::size_t k = i; k < j; ++k) {
      const Role& r = role(t[k]);
      if (!r.limited) continue;
      if (seen[static_cast<std::size_t>(model::index(t[k]))]) {
        t[k] = r.replacement, c.redundant = true;
      } else {
        seen[static_cast<std::size_t>(model::index(t[k]))] = true;
      }
    }
    std::vector<std::pair<ModuleType, int>> run;
    for (std::size_t k = i; k < j; ++k) run.emplace_back(t[k], c.source[k]);
    std::stable_sort(run.begin(), run.end(), [&](const auto& a, const auto& b) { return order(a.first, b.first); });
    for (std::size_t k = i; k < j; ++k) t[k] = run[k - i].first, c.source[k] = run[k - i].second;
    i = j;
  }
  for (std::size_t i = 0; i < t.size(); ++i) {
    const model::Interval b = (*catalog_)[t[i]].length;
    if (role(t[i]).mergeable && i > 0 && t[i - 1] == t[i]) {
      c.run_length.back() += 1;
      c.reduced_bounds.back().lower += b.lower;
      c.reduced_bounds.back().upper += b.upper;
      continue;
    }
    c.reduced.push_back(t[i]);
    c.reduced_bounds.push_back(b);
    c.reduced_length_costs.push_back((*catalog_)[t[i]].length_cost);
    c.run_length.push_back(1);
  }
  c.name = catalog_->format(t);
  c.joints = catalog_->joint_count(t);
  c.joint_cost = catalog_->joint_cost(t);
  return c;
}

StructureSpace StructureSpace::of(const problems::Problem& problem) {
  return StructureSpace(
      problem.catalog, problem.types,
      problem.has_torque_limits() || !problem.workcell.empty() ? Equivalence::kPhysical : Equivalence::kKinematic);
}

CanonicalStructure StructureSpace::parse(std::string_view names) const { return canonicalize(catalog_->parse(names)); }

std::vector<CanonicalStructure> StructureSpace::canonical_structures(int modules, int max_dof) const {
  if (modules < 1 || modules > 64) throw std::invalid_argument("canonical_structures: 1 to 64 modules");
  std::vector<CanonicalStructure> out;
  std::set<std::string> seen;
  model::Structure g(static_cast<std::size_t>(modules));
  // Genomes in the order of counting i = 0 .. |types|^N - 1 with module m the m-th digit of i (module N - 1 the most
  // significant), skipping those with more than max_dof joint variables: each class keeps the `source` of its first
  // genome, the same one for any max_dof. A genome that is not redundant has its class's DOF.
  const auto visit = [&](const auto& self, int m, int dof) -> void {
    if (m < 0) {
      CanonicalStructure c = canonicalize(g);
      if (!c.redundant && seen.insert(c.key()).second) out.push_back(std::move(c));
      return;
    }
    for (ModuleType t : types_) {
      if (dof + catalog_->dof(t) > max_dof) continue;
      g[static_cast<std::size_t>(m)] = t;
      self(self, m - 1, dof + catalog_->dof(t));
    }
  };
  visit(visit, modules - 1, 0);
  std::stable_sort(out.begin(), out.end(), [&](const CanonicalStructure& a, const CanonicalStructure& b) {
    const int da = a.dof(), db = b.dof();
    if (da != db) return da < db;
    const double la = a.min_length_cost(), lb = b.min_length_cost();
    if (la != lb) return la < lb;
    return a.key() < b.key();
  });
  return out;
}

bool StructureSpace::may_follow(ModuleType last, ModuleType t) const {
  const Role &a = role(last), &b = role(t);
  if (a.run_order != b.run_order) return a.run_order < b.run_order;
  if (last != t) return model::index(last) < model::index(t);
  return !b.limited;
}

long long StructureSpace::canonical_structure_count(int modules, int max_dof) const {
  if (modules < 1 || modules > 64) throw std::invalid_argument("canonical_structure_count: 1 to 64 modules");
  if (max_dof < 0) return 0;
  // A structure is canonical iff every axial run is ordered (may_follow) without a limited type twice:
  // count[state][dof] over the modules so far, state = the type ending an open axial run, or `none` (no run open, or at
  // the start).
  int most = 0;
  for (ModuleType t : types_) most = std::max(most, catalog_->dof(t));
  const auto d = static_cast<std::size_t>(std::min(max_dof, most * modules));
  const std::size_t none = static_cast<std::size_t>(catalog_->size());
  // Saturating at LLONG_MAX: all the classes of many modules overflow a long long.
  const auto add = [](long long& x, long long y) { x = x > LLONG_MAX - y ? LLONG_MAX : x + y; };
  std::vector<std::vector<long long>> count(none + 1, std::vector<long long>(d + 1, 0)), next = count;
  count[none][0] = 1;
  for (int m = 0; m < modules; ++m) {
    for (auto& row : next) std::fill(row.begin(), row.end(), 0);
    for (std::size_t st = 0; st <= none; ++st) {
      for (std::size_t k = 0; k <= d; ++k) {
        const long long c = count[st][k];
        if (c == 0) continue;
        for (ModuleType t : types_) {
          const auto kt = k + static_cast<std::size_t>(catalog_->dof(t));
          if (kt > d) continue;
          if (role(t).run_order < 0) {
            add(next[none][kt], c);
          } else if (st == none || may_follow(static_cast<ModuleType>(st), t)) {
            add(next[static_cast<std::size_t>(model::index(t))][kt], c);
          }
        }
      }
    }
    std::swap(count, next);
  }
  long long total = 0;
  for (const auto& row : count)
    for (long long c : row) add(total, c);
  return total;
}

std::vector<CanonicalStructure> StructureSpace::all_canonical_structures(int modules) const {
  double genomes = 1;
  for (int m = 0; m < modules; ++m) genomes *= static_cast<double>(types_.size());
  if (modules < 1 || modules > 10 || genomes > 1e8) {
    throw std::invalid_argument("all_canonical_structures: 1 to 10 modules and at most 1e8 genomes");
  }
  int most = 0;
  for (ModuleType t : types_) most = std::max(most, catalog_->dof(t));
  return canonical_structures(modules, most * modules);
}

std::vector<model::Interval> StructureSpace::length_bounds_of(const model::Structure& types) const {
  std::vector<model::Interval> out;
  for (ModuleType t : types) out.push_back((*catalog_)[t].length);
  return out;
}

double CanonicalStructure::min_length_cost() const {
  double lo = 0;
  for (std::size_t r = 0; r < reduced_bounds.size(); ++r) lo += reduced_length_costs[r] * reduced_bounds[r].lower;
  return lo;
}

double CanonicalStructure::max_length_cost() const {
  double hi = 0;
  for (std::size_t r = 0; r < reduced_bounds.size(); ++r) hi += reduced_length_costs[r] * reduced_bounds[r].upper;
  return hi;
}

double CanonicalStructure::length_cost(const std::vector<double>& L) const {
  double cost = 0;
  for (std::size_t r = 0; r < L.size(); ++r) cost += reduced_length_costs[r] * L[r];
  return cost;
}

std::vector<double> lengths_scaled_to(const std::vector<model::Interval>& bounds, double reach, double scale) {
  double lo = 0, span = 0;
  for (const auto& b : bounds) lo += b.lower, span += b.upper - b.lower;
  const double a = std::clamp((scale * reach - lo) / std::max(span, 1e-12), 0.0, 1.0);
  std::vector<double> L;
  for (const auto& b : bounds) L.push_back(b.lower + a * (b.upper - b.lower));
  return L;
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
