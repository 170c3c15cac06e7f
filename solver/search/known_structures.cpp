#include "rdopt/solver/search/known_structures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "rdopt/model/design.hpp"

namespace rdopt::solver {

namespace {

int hamming(const model::Structure& a, const model::Structure& b) {
  int d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d += a[i] != b[i];
  return d;
}

Solution mapped(const model::Catalog& catalog, const SolvedStructure& from, const DesignResult& p,
                const CanonicalStructure& to) {
  std::vector<Eigen::VectorXd> q;
  for (const TargetResult& t : p.targets) q.push_back(t.q);
  return map_solution(catalog, from.structure.types, p.design.lengths, q, to.types);
}

}  // namespace

double epsilon_to_front(const std::vector<DesignResult>& points, const std::vector<Point2>& sorted_front) {
  double eps = std::numeric_limits<double>::infinity();
  for (const DesignResult& r : points) eps = std::min(eps, additive_epsilon({r.e_task, r.e_design}, sorted_front));
  return eps;
}

std::vector<Point2> sorted_front(const StructureArchive& archive) {
  std::vector<Point2> front = archive.points();
  std::sort(front.begin(), front.end(),
            [](const Point2& a, const Point2& b) { return a[1] < b[1] || (a[1] == b[1] && a[0] < b[0]); });
  return front;
}

std::size_t KnownStructures::add_structure(const std::string& genome, StructureFront front, int generation,
                                           double elapsed_s, SearchResult& out) {
  const std::size_t id = solved_.size();
  StructureRecord rec;
  rec.number = static_cast<long long>(id);
  rec.generation = generation;
  rec.genome = genome;
  rec.canonical = front.structure.key();
  rec.dof = front.structure.dof();
  rec.points = front.points.size();
  rec.best_e_task = std::numeric_limits<double>::infinity();
  rec.min_e_design = std::numeric_limits<double>::infinity();
  rec.nlp_solves = front.summary.nlp_solves;
  rec.solve_s = front.summary.wall_time_s;
  rec.elapsed_s = elapsed_s;
  rec.timed_out = front.summary.timed_out;
  for (const DesignResult& p : front.points) {
    rec.best_e_task = std::min(rec.best_e_task, p.e_task);
    rec.min_e_design = std::min(rec.min_e_design, p.e_design);
    archive_.offer({p.e_task, p.e_design}, {p, id});
    out.trials.push_back(make_trial(p, out.trials, generation, elapsed_s));
  }
  out.structures.push_back(rec);
  id_of_[rec.canonical] = id;
  solved_.push_back({std::move(front.structure), std::move(front.points)});
  return id;
}

void KnownStructures::add_points(std::size_t id, const StructureFront& front, int generation, double elapsed_s,
                                 SearchResult& out) {
  for (const DesignResult& p : front.points) {
    archive_.offer({p.e_task, p.e_design}, {p, id});
    out.trials.push_back(make_trial(p, out.trials, generation, elapsed_s));
    solved_[id].points.push_back(p);
  }
  out.structures[id].points = solved_[id].points.size();
}

std::optional<std::size_t> KnownStructures::find(const std::string& key) const {
  const auto it = id_of_.find(key);
  if (it == id_of_.end()) return std::nullopt;
  return it->second;
}

bool KnownStructures::dominated_by_bound(const CanonicalStructure& s) const {
  const Point2 bound = {0.0, s.min_design_cost()};
  if (!(bound[1] < reference_[1])) return true;
  return covered(bound);
}

bool KnownStructures::dominated_by_relaxation(const CanonicalStructure& s, const StructureFront& relaxed) const {
  std::vector<Point2> points;  // (E_task, E_design)
  for (const DesignResult& r : relaxed.points) {
    if (std::isfinite(r.e_task) && std::isfinite(r.e_design)) points.push_back({r.e_task, r.e_design});
  }
  if (points.empty()) return false;
  std::sort(points.begin(), points.end(), [](const Point2& a, const Point2& b) { return a[1] < b[1]; });
  double d = s.min_design_cost(), t = std::numeric_limits<double>::infinity();
  for (const Point2& p : points) {
    if (p[0] >= t) continue;  // not on the staircase
    t = p[0];
    const Point2 corner = {t, std::min(d, p[1])};
    if (corner[0] < reference_[0] && corner[1] < reference_[1] && !covered(corner)) return false;
    d = p[1];
  }
  return true;
}

bool KnownStructures::covered(const Point2& p) const {
  const auto covers = [&](const Point2& q) {
    return dominates(q, p, archive_.tolerance()) || ties(q, p, archive_.tolerance());
  };
  for (const auto& e : archive_.entries()) {
    if (covers(e.point)) return true;
  }
  return std::any_of(bound_points_.begin(), bound_points_.end(), covers);
}

std::vector<Solution> KnownStructures::warm_starts(const CanonicalStructure& s, bool with_middle) const {
  const SolvedStructure* nearest = nullptr;
  int best_d = std::numeric_limits<int>::max();
  for (const SolvedStructure& e : solved_) {
    const int d = hamming(e.structure.types, s.types);
    if (d < best_d && !e.points.empty()) best_d = d, nearest = &e;
  }
  if (nearest == nullptr) return {};
  const auto most_accurate =
      std::min_element(nearest->points.begin(), nearest->points.end(),
                       [](const DesignResult& a, const DesignResult& b) { return a.e_task < b.e_task; });
  std::vector<Solution> out = {mapped(*catalog_, *nearest, *most_accurate, s)};
  const DesignResult& middle = nearest->points[nearest->points.size() / 2];
  if (with_middle && &middle != &*most_accurate) out.push_back(mapped(*catalog_, *nearest, middle, s));
  return out;
}

std::vector<CanonicalStructure> KnownStructures::structures() const {
  std::vector<CanonicalStructure> out;
  for (const SolvedStructure& e : solved_) out.push_back(e.structure);
  return out;
}

std::vector<std::vector<double>> KnownStructures::own_length_costs() const {
  std::vector<std::vector<double>> own(solved_.size());
  for (std::size_t i = 0; i < solved_.size(); ++i) {
    for (const DesignResult& p : solved_[i].points) own[i].push_back(model::length_cost(*catalog_, p.design));
    std::sort(own[i].begin(), own[i].end());
  }
  return own;
}

ParetoArchive<DesignResult> KnownStructures::front() const {
  ParetoArchive<DesignResult> out(archive_.tolerance());
  for (const auto& e : archive_.entries()) out.offer(e.point, e.value.first);
  return out;
}

}  // namespace rdopt::solver
