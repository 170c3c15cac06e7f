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
  long long from_store = 0;  ///< evaluations (or jobs) a resumed run took from its store so far
  /// Everything so far, made when called (during the callback only): the
  /// hybrid and the enumeration copy their whole archive for it, which
  /// grows with the run (55 % of a 40-s ARM run's own time, every
  /// generation), so call it only when it is used (a snapshot).
  std::function<const SearchResult&()> state;
};

/// Called after every generation; return false to stop the search there.
using ProgressCallback = std::function<bool(const SearchProgress&)>;

}  // namespace rdopt::solver
