// What a search tells its caller after every generation (or batch), and how
// the caller stops it.
#pragma once

#include <cstddef>
#include <functional>

#include "rdopt/solver/types/search_result.hpp"

namespace rdopt::solver {

struct SearchProgress {
  double elapsed_s = 0;
  double budget_s = 0;  ///< 0 without a time budget
  long long trials = 0;
  long long max_trials = 0;  ///< 0 without a trial budget
  long long evaluations = 0;
  std::size_t front_size = 0;
  double hypervolume = 0;
  const SearchResult* state = nullptr;  ///< everything so far (valid during the call)
};

/// Called after every generation; return false to stop the search there.
using ProgressCallback = std::function<bool(const SearchProgress&)>;

}  // namespace rdopt::solver
