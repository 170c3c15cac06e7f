// The MPI pool's cost per job: rank 0 hands out N jobs of a given size whose
// work is nothing (the reply is one byte), through the same MpiPool the
// searches use, and reports jobs per second and microseconds per job - the
// per-message cost the scaling model (bench/mpi_scaling.py) assumes.
//
//   mpirun -np 3 --oversubscribe build/bench/mpi_pool_bench [JOBS] [JOB_BYTES] [BATCH]
// (as root: OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1)
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "rdopt/solver/parallel/mpi_pool.hpp"

int main(int argc, char** argv) {
  using namespace rdopt::solver;
  mpi::Session session(&argc, &argv);
  if (session.size() < 2) {
    std::fprintf(stderr, "mpi_pool_bench: start it with mpirun -np 2 or more\n");
    return 2;
  }
  if (session.rank() > 0) {
    mpi::serve([](const std::string&) { return [](const std::string&) { return std::string(1, 'x'); }; });
    return 0;
  }
  const long jobs = argc > 1 ? std::atol(argv[1]) : 20000;
  const long bytes = argc > 2 ? std::atol(argv[2]) : 200;
  const long batch = argc > 3 ? std::atol(argv[3]) : 64;  // jobs per run() call, as a search's batch
  mpi::MpiPool pool(session);
  pool.start("");
  const std::vector<std::string> one_batch(static_cast<std::size_t>(batch),
                                           std::string(static_cast<std::size_t>(bytes), 'j'));
  const auto t0 = std::chrono::steady_clock::now();
  long done = 0;
  while (done < jobs) {
    pool.run(one_batch);
    done += batch;
  }
  const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf(
      "ranks %d, jobs %ld of %ld bytes in batches of %ld: %.3f s, %.0f jobs/s, %.1f us per job, rank 0 waited %.1f "
      "%%\n",
      session.size(), done, bytes, batch, s, done / s, 1e6 * s / done, 100.0 * pool.usage().wait_s / s);
  return 0;
}
