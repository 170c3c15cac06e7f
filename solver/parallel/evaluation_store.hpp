// Where a search keeps what it has evaluated, so that an interrupted run can
// be resumed: the search is deterministic for its seed, so a resumed run
// replays it from the start and takes every stored evaluation instead of
// computing it again. The library only calls this interface; the command line
// implements it over SQLite (cli/run_store.hpp).
#pragma once

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace rdopt::solver {

class EvaluationStore {
 public:
  virtual ~EvaluationStore() = default;
  /// The stored reply for `key` (binary), if any.
  virtual std::optional<std::string> find(const std::string& key) = 0;
  /// Stores a batch of (key, reply), all or nothing (one transaction).
  virtual void store(const std::vector<std::pair<std::string, std::string>>& batch) = 0;
};

}  // namespace rdopt::solver
