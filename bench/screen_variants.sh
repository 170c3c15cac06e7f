#!/bin/bash
# The pre-screen's two length choices on every task with a reference front,
# DOF levels 4 and 5: the three uniform scales (the hybrid's) against the
# joint modules at their shortest and the fixed ones taking the rest
# (screen_probe --lean), and the union of both screens (a structure's best
# point of the six). Per task and level: the ranks of the reference front's
# structures (first 8) among all of the level, by bench/screen_ranks.py's
# epsilon. 2 IK starts per pose (the pre-screen's), 1 on leg-step (large
# tasks'). Some minutes on one core.
#
#   bash bench/screen_variants.sh [build/bench/screen_probe] > ranks.txt
set -euo pipefail
cd "$(dirname "$0")/.."
probe=${1:-build/bench/screen_probe}
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
reference() { case $1 in arm|leg|wide) echo bench/reference/$1.json;; leg-step) echo bench/reference/leg-step.csv.gz;; *) echo bench/suite/reference/$1.csv;; esac; }
problem() { case $1 in arm|leg|wide|leg-step) echo problems/$1.yaml;; *) echo bench/suite/tasks/$1.yaml;; esac; }
for task in arm leg wide fk-stand5 fk-mixed5 fk-hang6-rot fk-stand6-rot box-rotated fk-hang5 leg-step; do
  starts=2; [ "$task" = leg-step ] && starts=1
  for dof in 4 5; do
    "$probe" "$(problem $task)" $dof --starts $starts > "$tmp/uniform.csv" 2>/dev/null
    "$probe" "$(problem $task)" $dof --starts $starts --lean > "$tmp/lean.csv" 2>/dev/null
    paste -d, "$tmp/uniform.csv" <(cut -d, -f2- "$tmp/lean.csv") > "$tmp/both.csv"  # the same structure order
    line="| $task | $dof | $(wc -l < "$tmp/uniform.csv")"
    for v in uniform lean both; do
      ranks=$(/usr/bin/python3 bench/screen_ranks.py "$(reference $task)" "$tmp/$v.csv" | tail -n +2 | head -8 | awk '{print $1}' | paste -sd' ')
      line+=" | ${ranks:-none}"
    done
    echo "$line |"
  done
done
