#include "rdopt/solver/search/run_context.hpp"

#include "rdopt/solver/support/require.hpp"

namespace rdopt::solver {

void RunContext::validate() const {
  const Require require("RunContext");
  require(workers >= 1 && workers <= 256, "workers must be from 1 to 256");
  require(pool == nullptr || pool->size() == workers, "workers must be the pool's size");
  require(elapsed_offset_s >= 0, "elapsed_offset_s must not be negative");
  require(worker_silence_limit_s > 0, "worker_silence_limit_s must be > 0");
}

}  // namespace rdopt::solver
