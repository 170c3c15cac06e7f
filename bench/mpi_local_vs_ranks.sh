#!/bin/bash
# ARM, --structures 300, seed 1: local --workers 1/2 vs mpirun -np 2/3,
# interleaved, 3 rounds; per run: command and search wall time [s], the MPI
# messages/s and rank-0 busy % (run.sqlite's mpi_* meta rows), the workers'
# busy % (worker_busy_percent), the digest of front.json without its wall
# time (bench/notebook/experiments.md, "MPI"). BUILDS="NAME=BINARY ..." runs
# several builds, interleaved as well (default: build/cli/rdopt).
cd "$(dirname "$0")/.."
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
BUILDS=${BUILDS:-"build=build/cli/rdopt"}
A="solve --problem problems/arm.yaml --structures 300 --seed 1"
for round in 1 2 3; do
  for build in $BUILDS; do
    name=${build%%=*}
    R=${build#*=}
    for cfg in w1 np2 w2 np3; do
      d=/tmp/mb-$name-$cfg-$round; rm -rf $d
      t0=$(date +%s.%N)
      case $cfg in
        w1) $R $A --workers 1 --out $d > $d.log 2>/dev/null ;;
        w2) $R $A --workers 2 --out $d > $d.log 2>/dev/null ;;
        np2) mpirun -np 2 --oversubscribe $R $A --out $d --mpi > $d.log 2>/dev/null ;;
        np3) mpirun -np 3 --oversubscribe $R $A --out $d --mpi > $d.log 2>/dev/null ;;
      esac
      t1=$(date +%s.%N)
      wall=$(python3 -c "import json;print(json.load(open('$d/front.json'))['wall_time_s'])")
      usage=$(/usr/bin/python3 - "$d/run.sqlite" <<'PY'
import sqlite3, sys
meta = dict(sqlite3.connect(f"file:{sys.argv[1]}?mode=ro", uri=True).execute("SELECT key, value FROM meta"))
mpi = f"{round(int(meta['mpi_messages']) / float(meta['mpi_wall_s']))}/s rank0 {meta['mpi_rank0_busy_percent']}" \
    if "mpi_messages" in meta else "-"
print(mpi, "workers", meta.get("worker_busy_percent", "-"))
PY
)
      echo "$name $cfg $round command $(python3 -c "print(round($t1-$t0,2))") search $wall $usage $(grep -v wall_time_s $d/front.json | md5sum | cut -c1-8)"
    done
  done
done
