#!/usr/bin/env bash
# Sets up rdopt (scripts/bootstrap.sh) and runs the main job: the Pareto front
# of Target-ARM by the gradient-hybrid solver (60 s on all cores), checked by
# rdopt verify, in runs/arm/ (a previous runs/arm is moved aside).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/bootstrap.sh
out=runs/arm
if [[ -e "$out" ]]; then
  old="$out.$(date +%Y%m%d-%H%M%S)"
  mv "$out" "$old"
  echo "main-job: moved the previous run to $old" >&2
fi
build/cli/rdopt solve --problem problems/arm.yaml --time "${RDOPT_TIME:-60}" --seed "${RDOPT_SEED:-1}" --out "$out"
build/cli/rdopt verify "$out/front.json" --problem problems/arm.yaml
