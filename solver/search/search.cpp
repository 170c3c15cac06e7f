#include "rdopt/solver/search/search.hpp"

#include <algorithm>
#include <stdexcept>

#include "rdopt/solver/search/blackbox.hpp"
#include "rdopt/solver/search/hybrid.hpp"
#include "rdopt/solver/support/require.hpp"

namespace rdopt::solver {

void SearchOptions::validate() const {
  budget_or_default(method, budget).validate();
  run.validate();
  const Require require("SearchOptions");
  require(ik_starts >= 1, "ik_starts must be at least 1");
  require(batch >= 0, "batch must not be negative");
}

SearchResult run_search(const problems::Problem& problem, const SearchOptions& o) {
  o.validate();
  const Budget budget = budget_or_default(o.method, o.budget);
  if (o.method == Method::kBlackBox) {
    BlackBoxOptions b;
    b.budget = budget;
    b.run = o.run;
    b.ik.max_starts = o.ik_starts;
    b.ik.backend = o.ik_backend;
    return run_blackbox(problem, b);
  }
  HybridOptions h;
  h.budget = budget;
  h.run = o.run;
  h.ik.max_starts = std::min(o.ik_starts, h.ik.max_starts);
  h.ik.backend = o.ik_backend;
  h.nlp = o.nlp;
  h.batch = o.batch;
  return run_hybrid(problem, h);
}

}  // namespace rdopt::solver
