#!/bin/bash
# A Slurm job: rdopt enumerate under MPI, resumed where an earlier job of
# the same folder stopped (a job that hits its time limit is killed, and
# every reply it received is in the run's store). Rank 0 enumerates and
# writes the run folder; every other task is a worker (one Ipopt solve per
# process). The repository (problem files) and the run folder must be on a
# file system every node sees: each worker loads the problem itself and
# checks it by its content hash.
#
#   sbatch --nodes=4 --ntasks-per-node=32 scripts/cluster/enumerate.sbatch problems/arm7.yaml runs/arm7-reference
#
#SBATCH --job-name=rdopt-enumerate
#SBATCH --time=04:00:00
#SBATCH --output=rdopt-enumerate-%j.log
set -euo pipefail
problem=${1:?usage: sbatch scripts/cluster/enumerate.sbatch PROBLEM.yaml RUN_FOLDER}
out=${2:?usage: sbatch scripts/cluster/enumerate.sbatch PROBLEM.yaml RUN_FOLDER}
cd "${SLURM_SUBMIT_DIR:-.}"
resume=()
[ -f "$out/run.sqlite" ] && resume=(--resume)
# srun starts one rdopt per task; Debian's Open MPI speaks PMIx.
# Four structures per worker per batch: with the default 32, more than 32
# workers would idle (bench/notebook/experiments.md, "MPI").
batch=$(( 4 * (${SLURM_NTASKS:-9} - 1) ))
(( batch < 32 )) && batch=32
srun --mpi=pmix build/cli/rdopt enumerate --problem "$problem" --out "$out" --batch "$batch" --mpi "${resume[@]}"
