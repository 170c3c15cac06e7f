#!/usr/bin/env bash
# Sets up rdopt (scripts/bootstrap.sh) and runs the main job on Target-ARM:
# evaluates the paper's design ARM (A) and writes its URDF, into runs/arm/.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
out=runs/arm
mkdir -p "$out"
build/cli/rdopt eval --problem problems/arm.yaml --modules "P F O F O F" \
  --lengths 0.1,0.05,0.2,0.1,0.15,0.045 --json "$out/arm-a.json"
build/cli/rdopt urdf --problem problems/arm.yaml --modules "P F O F O F" \
  --lengths 0.1,0.05,0.2,0.1,0.15,0.045 -o "$out/arm-a.urdf"
