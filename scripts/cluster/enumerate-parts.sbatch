#!/bin/bash
# A Slurm array job: an enumeration in N independent parts (`rdopt enumerate
# --part K/N`), array task K running part K on one node's cores as local
# workers, resumed where an earlier job of the same part stopped (a part
# already complete is left alone, so the same array can be resubmitted). No MPI:
# the parts share nothing until their fronts are merged, so they start and
# finish whenever the scheduler finds nodes. The union of the parts' fronts
# is the reference:
#
#   sbatch --array=1-16 scripts/cluster/enumerate-parts.sbatch problems/arm7.yaml runs/arm7 16
#   /usr/bin/python3 bench/merge_fronts.py --problem problems/arm7.yaml -o arm7-reference.csv runs/arm7-part-*-of-16
#
#SBATCH --job-name=rdopt-enumerate-part
#SBATCH --nodes=1
#SBATCH --exclusive
#SBATCH --time=04:00:00
#SBATCH --output=rdopt-enumerate-part-%A-%a.log
set -euo pipefail
problem=${1:?usage: sbatch --array=1-N scripts/cluster/enumerate-parts.sbatch PROBLEM.yaml RUN_PREFIX N}
prefix=${2:?usage: sbatch --array=1-N scripts/cluster/enumerate-parts.sbatch PROBLEM.yaml RUN_PREFIX N}
n=${3:?usage: sbatch --array=1-N scripts/cluster/enumerate-parts.sbatch PROBLEM.yaml RUN_PREFIX N}
k=${SLURM_ARRAY_TASK_ID:?run as an array job: sbatch --array=1-$n ...}
cd "${SLURM_SUBMIT_DIR:-.}"
out=$prefix-part-$k-of-$n
resume=()
if [ -f "$out/run.sqlite" ]; then
  # A part finished by an earlier job is left as it is (a resubmitted array reruns only the others).
  if build/cli/rdopt show "$out" 2>/dev/null | grep -q "the run is complete"; then
    echo "rdopt enumerate part $k/$n: $out is complete"
    exit 0
  fi
  resume=(--resume)
fi
build/cli/rdopt enumerate --problem "$problem" --part "$k/$n" --out "$out" --workers "${SLURM_CPUS_ON_NODE:-0}" "${resume[@]}"
