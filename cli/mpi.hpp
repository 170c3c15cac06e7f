// `--mpi`: rdopt solve and enumerate as an MPI job. main starts MPI before the
// command line is parsed; the worker ranks never parse it: they wait for rank
// 0's setup (the problem file, which each loads itself and checks by its
// content hash), serve its jobs and exit when it is done.
#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>

#include "rdopt/problems/problem.hpp"
#include "rdopt/solver/parallel/mpi_pool.hpp"

namespace rdopt::cli {

/// Whether the arguments ask for MPI (--mpi after the subcommand).
bool wants_mpi(int argc, char** argv);

/// MPI for a command with --mpi: throws UserError when the process was not
/// started by an MPI launcher or the job has one rank. On a worker rank it
/// serves rank 0 until told to quit and returns true (main then exits 0).
bool start_mpi(int& argc, char**& argv, std::unique_ptr<solver::mpi::Session>& session);

/// Rank 0's session, once start_mpi made it (nullptr without --mpi).
solver::mpi::Session* mpi_session();

/// Rank 0: the other ranks as a pool that runs jobs on `problem`: each rank
/// loads its file (`run_dir` given: that run folder's own copy) and checks its
/// content hash.
std::unique_ptr<solver::mpi::MpiPool> make_mpi_pool(const problems::Problem& problem, const std::string& run_dir,
                                                    double silence_limit_s);

/// One line: ranks, messages per second, bytes, rank 0's busy share of `wall_s`.
void print_mpi_stats(const solver::mpi::MpiPool& pool, double wall_s);
/// The same figures as run.sqlite meta rows, for scripts: mpi_ranks,
/// mpi_messages, mpi_bytes, mpi_rank0_busy_percent, mpi_wall_s.
std::map<std::string, std::string> mpi_stats_meta(const solver::mpi::MpiPool& pool, double wall_s);

}  // namespace rdopt::cli
