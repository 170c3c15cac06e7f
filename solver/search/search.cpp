#include "rdopt/solver/search/search.hpp"

#include <algorithm>
#include <stdexcept>

#include "rdopt/solver/search/blackbox.hpp"
#include "rdopt/solver/search/hybrid.hpp"

namespace rdopt::solver {

void SearchOptions::validate() const {
  budget_or_default(method, budget).validate();
  if (workers < 1 || workers > 256) throw std::invalid_argument("workers must be from 1 to 256");
  if (ik_starts < 1) throw std::invalid_argument("ik_starts must be at least 1");
  if (elapsed_offset_s < 0) throw std::invalid_argument("elapsed_offset_s must not be negative");
}

SearchResult run_search(const problems::Problem& problem, const SearchOptions& o) {
  o.validate();
  const Budget budget = budget_or_default(o.method, o.budget);
  if (o.method == Method::kBlackBox) {
    BlackBoxOptions b;
    b.budget = budget;
    b.workers = o.workers;
    b.seed = o.seed;
    b.ik.max_starts = o.ik_starts;
    b.ik.backend = o.ik_backend;
    b.on_progress = o.on_progress;
    b.store = o.store;
    b.pool = o.pool;
    b.elapsed_offset_s = o.elapsed_offset_s;
    return run_blackbox(problem, b);
  }
  HybridOptions h;
  h.budget = budget;
  h.workers = o.workers;
  h.seed = o.seed;
  h.ik.max_starts = std::min(o.ik_starts, h.ik.max_starts);
  h.ik.backend = o.ik_backend;
  for (StructureSolveOptions* s : {&h.solve, &h.polish, &h.fill}) s->nlp = o.nlp;
  h.on_progress = o.on_progress;
  h.store = o.store;
  h.pool = o.pool;
  h.elapsed_offset_s = o.elapsed_offset_s;
  return run_hybrid(problem, h);
}

}  // namespace rdopt::solver
