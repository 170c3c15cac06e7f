#include "cli/mpi.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "cli/common.hpp"
#include "rdopt/model/format.hpp"
#include "cli/load_front.hpp"
#include "rdopt/solver/run/run_folder.hpp"
#include "rdopt/solver/run/run_inputs.hpp"
#include "rdopt/solver/parallel/jobs.hpp"

namespace rdopt::cli {

namespace {

solver::mpi::Session* g_session = nullptr;

// A worker rank's work: the problem rank 0 names ("path\nhash\nrun folder":
// a resumed run's own copy, if the folder is given), loaded here.
solver::ProcessPool::Work prepare_worker(const std::string& setup) {
  std::istringstream in(setup);
  std::string path, hash, run_dir;
  std::getline(in, path);
  std::getline(in, hash);
  std::getline(in, run_dir);
  std::optional<problems::Problem> kept = run_dir.empty() ? std::nullopt : solver::load_kept_problem(run_dir);
  auto problem = std::make_shared<const problems::Problem>(kept ? std::move(*kept) : load_problem_or_fail(path));
  if (problem->content_hash != hash) {
    throw UserError(path +
                    " differs on this rank's machine from rank 0's (its content hash); the ranks need the "
                    "same files (a shared file system)");
  }
  return [problem](const std::string& job) { return solver::run_job(*problem, job); };
}

// Whether this process was started by an MPI launcher (mpirun, mpiexec,
// srun): its environment names its rank. (MPI_Init without one would start a
// one-rank job, or fail, depending on the MPI.)
bool launched() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK", "MPI_LOCALNRANKS"}) {
    if (std::getenv(v) != nullptr) return true;
  }
  return false;
}

}  // namespace

bool wants_mpi(int argc, char** argv) {
  for (int i = 2; i < argc; ++i) {
    if (std::string(argv[i]) == "--mpi") return true;
  }
  return false;
}

bool start_mpi(int& argc, char**& argv, std::unique_ptr<solver::mpi::Session>& session) {
  if (!launched()) {
    throw UserError(
        "--mpi: this process was not started by an MPI launcher; run 'mpirun -np K rdopt ... --mpi' "
        "(K >= 2: rank 0 searches, ranks 1..K-1 are its workers), or drop --mpi for local workers");
  }
  session = std::make_unique<solver::mpi::Session>(&argc, &argv);
  if (session->size() < 2) {
    throw UserError("--mpi: the MPI job has 1 rank, so no workers; start it with mpirun -np 2 or more");
  }
  if (session->rank() > 0) {
    solver::mpi::serve(prepare_worker);
    return true;
  }
  g_session = session.get();
  return false;
}

solver::mpi::Session* mpi_session() { return g_session; }

std::unique_ptr<solver::mpi::MpiPool> make_mpi_pool(const problems::Problem& problem, const std::string& run_dir,
                                                    double silence_limit_s) {
  auto pool = std::make_unique<solver::mpi::MpiPool>(*g_session, silence_limit_s);
  const std::string path = std::filesystem::absolute(problem.source).string();
  const std::string kept = run_dir.empty() ? "" : std::filesystem::absolute(run_dir).string();
  try {
    pool->start(path + "\n" + problem.content_hash + "\n" + kept);
  } catch (const std::runtime_error& e) {
    throw UserError(std::string("--mpi: a worker rank cannot run this problem: ") + e.what());
  }
  // RDOPT_MPI_TRACE=FILE: a line per job, for bench/mpi_scaling.py.
  if (const char* trace = std::getenv("RDOPT_MPI_TRACE")) {
    static std::FILE* file = std::fopen(trace, "w");
    if (file == nullptr) throw UserError(std::string("RDOPT_MPI_TRACE: cannot write ") + trace);
    std::fprintf(file, "batch,job,kind,rank,sent_s,replied_s,job_bytes,reply_bytes\n");
    pool->trace_to(file);
  }
  return pool;
}

namespace {

// Rank 0's busy share of wall_s: the time it did not wait for a reply.
double rank0_busy_percent(const solver::mpi::MpiPool& pool, double wall_s) {
  return wall_s > 0 ? 100.0 * std::max(0.0, 1.0 - pool.usage().wait_s / wall_s) : 0.0;
}

}  // namespace

std::map<std::string, std::string> mpi_stats_meta(const solver::mpi::MpiPool& pool, double wall_s) {
  const auto& s = pool.stats();
  return {{"mpi_ranks", std::to_string(pool.size() + 1)},
          {"mpi_messages", std::to_string(s.messages)},
          {"mpi_bytes", std::to_string(s.bytes)},
          {"mpi_rank0_busy_percent", model::fixed(rank0_busy_percent(pool, wall_s), 1)},
          {"mpi_wall_s", model::fixed(wall_s, 3)}};
}

void print_mpi_stats(const solver::mpi::MpiPool& pool, double wall_s) {
  const auto& s = pool.stats();
  const double busy = rank0_busy_percent(pool, wall_s);
  std::printf(
      "mpi          %d ranks (rank 0 + %d workers): %lld messages (%.0f/s), %.1f MB; rank 0 busy %.1f %% of %.1f s\n",
      pool.size() + 1, pool.size(), s.messages, wall_s > 0 ? static_cast<double>(s.messages) / wall_s : 0.0,
      static_cast<double>(s.bytes) / 1e6, busy, wall_s);
}

}  // namespace rdopt::cli
