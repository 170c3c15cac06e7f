#!/usr/bin/env bash
# The workcell tasks' fronts with and without their obstacles (README,
# "Obstacles and self-collision"): each task solved on the same targets
# without its workcell, then with it and --against the free front, so the
# report's plot draws the free designs beside the held ones (crosses where
# they break the clearance); the plots go to docs/plots/TASK-against.png.
#   bash bench/workcell_fronts.sh [OUT_DIR]   # from the repository root, after a build
set -euo pipefail
rdopt=build/cli/rdopt
out=${1:-runs/workcell}
mkdir -p "$out"
for spec in bookshelf:40 wall-bin:40 machine-tend:32; do
  task=${spec%%:*} structures=${spec##*:}
  # The task without its workcell: its lines dropped, its catalog and meshes named from problems/.
  sed -e '/^clearance:/d' -e '/^self_collision:/d' -e '/^obstacles:/d' -e '/shape:/d' \
      -e "s|^name: $task|name: $task-open|" -e "s|^catalog: |catalog: $PWD/problems/|" \
      "problems/$task.yaml" > "$out/$task-open.yaml"
  rm -rf "$out/$task-open" "$out/$task"
  "$rdopt" solve --problem "$out/$task-open.yaml" --structures "$structures" --seed 1 --urdf none \
      --out "$out/$task-open" > "$out/$task-open.log" 2>&1
  "$rdopt" solve --problem "problems/$task.yaml" --structures "$structures" --seed 1 --urdf none \
      --against "$out/$task-open" --out "$out/$task" > "$out/$task.log" 2>&1
  rsvg-convert "$out/$task/front.svg" -o "docs/plots/$task-against.png"
  echo "$task ($structures structures):"
  grep -E '^(structures|front|against) ' "$out/$task.log" "$out/$task-open.log" | sed 's/^/  /'
done
