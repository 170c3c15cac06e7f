#!/bin/bash
# A Slurm job: rdopt solve (the hybrid) under MPI, resumed where an earlier
# job of the same folder stopped (a job killed at its time limit, or ended by
# a rank that died, keeps every reply received in the run's store). Rank 0
# searches and writes the run folder; every other task is a worker (one Ipopt
# solve per process). The repository and the run folder must be on a file
# system every node sees. Options after the folder go to a new run (a budget,
# --seed, --batch); a resumed run keeps its own.
#
#   sbatch --nodes=1 --ntasks=9 scripts/cluster/solve.sbatch problems/arm.yaml runs/arm-cluster --time 600
#
# The hybrid's rank 0 bounds it past ~8 workers (README, "MPI"): give a
# cluster's many cores to scripts/cluster/enumerate.sbatch.
#SBATCH --job-name=rdopt-solve
#SBATCH --time=01:00:00
#SBATCH --output=rdopt-solve-%j.log
set -euo pipefail
problem=${1:?usage: sbatch scripts/cluster/solve.sbatch PROBLEM.yaml RUN_FOLDER [OPTION...]}
out=${2:?usage: sbatch scripts/cluster/solve.sbatch PROBLEM.yaml RUN_FOLDER [OPTION...]}
shift 2
cd "${SLURM_SUBMIT_DIR:-.}"
# srun starts one rdopt per task; Debian's Open MPI speaks PMIx.
if [ -f "$out/run.sqlite" ]; then
  srun --mpi=pmix build/cli/rdopt solve --resume "$out" --mpi
else
  srun --mpi=pmix build/cli/rdopt solve --problem "$problem" --out "$out" --mpi "$@"
fi
