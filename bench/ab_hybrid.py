#!/usr/bin/python3
"""Two builds of the hybrid side by side: same tasks, seeds and wall budget, runs
interleaved (A, B, A, B, ...) one at a time on 2 workers, so machine noise falls
on both alike. Prints, per task, the hypervolume at 10 s and at the budget (% of
the reference front) and the time each needs to reach the black box's
70,000-trial hypervolume (median of its runs under runs/compare/, made if missing),
and, with --bands, where in E_design each run's front falls short of the reference.

  git worktree add /tmp/base HEAD~1 && cmake -S /tmp/base -B /tmp/base/build -DCMAKE_BUILD_TYPE=Release \\
      && cmake --build /tmp/base/build -j2 --target rdopt
  bench/ab_hybrid.py --a /tmp/base/build/cli/rdopt --b build/cli/rdopt --tasks leg --seeds 1 2 3

Runs go to runs/ab/<label>-<task>-<seed>/ and are not repeated (delete them to
re-measure a rebuilt binary).
"""
import argparse
import gzip
import json
import os
import statistics
import subprocess
import sys

from harness import runs  # bench/ is this script's folder
from harness.paths import ROOT
from harness.runs import history
from harness.stats import hv_by, time_to


def solve_hybrid(binary, task, seed, budget_s, out):
    if os.path.exists(os.path.join(out, "front.json")):
        return out
    cmd = [binary, "solve", "--method", "hybrid", "--problem", os.path.join(ROOT, "problems", task + ".yaml"),
           "--seed", str(seed), "--workers", "2", "--time", f"{budget_s:g}", "--out", out]
    print("+", " ".join(cmd), file=sys.stderr, flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return out


def staircase(front, xs, cap):
    """min E_task over designs with E_design <= x, for each x in xs (sorted)."""
    pts = sorted((d["e_design"], d["e_task"]) for d in front["designs"])
    out, best, j = [], cap, 0
    for x in xs:
        while j < len(pts) and pts[j][0] <= x:
            best = min(best, pts[j][1])
            j += 1
        out.append(best)
    return out


def bands(ref_front, runs, width=0.5):
    """HV each run lacks against the reference, per E_design band (negative: it is ahead)."""
    cap, top = ref_front["reference_point"]
    n = 20000
    xs = [top * (k + 0.5) / n for k in range(n)]
    dx = top / n
    ref = staircase(ref_front, xs, cap)
    rows = []
    lo = 0.0
    stairs = [staircase(json.load(open(os.path.join(r, "front.json"))), xs, cap) for r in runs]
    while lo < top:
        idx = [k for k, x in enumerate(xs) if lo <= x < lo + width]
        vals = [sum(s[k] - ref[k] for k in idx) * dx for s in stairs]
        if any(abs(v) > 1e-4 for v in vals):
            rows.append((lo, vals))
        lo += width
    return rows


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--a", required=True, help="the base rdopt binary")
    ap.add_argument("--b", required=True, help="the changed rdopt binary")
    ap.add_argument("--labels", nargs=2, default=["a", "b"])
    ap.add_argument("--tasks", nargs="+", default=["arm", "leg", "wide"])
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--time", type=float, default=60.0, help="wall budget of each hybrid run, seconds")
    ap.add_argument("--bb-seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--bands", action="store_true", help="also print the HV deficit per E_design band")
    a = ap.parse_args()
    for task in a.tasks:
        with gzip.open(os.path.join(ROOT, "bench", "reference", task + ".json.gz"), "rt") as f:
            ref_front = json.load(f)
        ref = ref_front["hypervolume"]
        bb = [history(runs.run("blackbox", task, s, trials=70000)) for s in a.bb_seeds]
        bb_hv = statistics.median(h[-1][1] for h in bb)
        bb_t = statistics.median(h[-1][0] for h in bb)
        made = {label: [] for label in a.labels}
        for s in a.seeds:
            for label, binary in zip(a.labels, (a.a, a.b)):
                made[label].append(solve_hybrid(binary, task, s, a.time,
                                                os.path.join(ROOT, "runs", "ab", f"{label}-{task}-{s}")))
        print(f"\n{task.upper()}: black box 70,000 trials ({len(bb)} seeds): HV {bb_hv:.4f} = "
              f"{100 * bb_hv / ref:.2f} % of the reference, {bb_t:.1f} s (median)")
        print(f"| build | 10 s | {a.time:g} s | time to the black box's 70,000-trial HV |")
        print("|---|---|---|---|")
        for label in a.labels:
            hs = [history(r) for r in made[label]]
            cells = []
            for t in (10.0, a.time):
                v = [100 * hv_by(h, t) / ref for h in hs]
                cells.append(f"{statistics.median(v):.2f} % (" + " / ".join(f"{x:.2f}" for x in v) + ")")
            tt = [time_to(h, bb_hv) for h in hs]
            got = [x for x in tt if x is not None]
            reach = " / ".join("-" if x is None else f"{x:.1f}" for x in tt)
            if got:
                m = statistics.median(got)
                reach = f"{m:.2f} s median ({reach}): {bb_t / m:.1f}x less than the black box, {18000 / m:.0f}x less than the paper"
            print(f"| {label} | " + " | ".join(cells) + f" | {reach} |")
        if a.bands:
            order = [(label, r) for label in a.labels for r in made[label]]
            print("\nHV short of the reference per E_design band: " + ", ".join(
                f"{label} seed {a.seeds[k % len(a.seeds)]}" for k, (label, _) in enumerate(order)))
            for lo, vals in bands(ref_front, [r for _, r in order]):
                print(f"  {lo:4.1f}-{lo + 0.5:4.1f} " + " ".join(f"{v:8.4f}" for v in vals))


if __name__ == "__main__":
    main()
