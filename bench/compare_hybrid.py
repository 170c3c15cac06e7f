#!/usr/bin/python3
"""Hybrid vs black-box baseline, side by side on the same machine.

  /usr/bin/python3 bench/compare_hybrid.py [--seeds 1 2 3] [--tasks arm leg wide]
      [--hybrid-time 60] [--baseline-time 600] [--runs runs/compare-hybrid]

For every task and seed, runs `rdopt solve --method hybrid --time H` and
`rdopt solve --method blackbox --time B` (2 workers each, one after the other)
and reads their history.csv: hypervolume reached by 10 s and by H s, and the
wall time the baseline needed to reach the hybrid's H-second hypervolume.
Prints a markdown table (medians over seeds, min-max in brackets).
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
RDOPT = os.path.join(ROOT, "build", "cli", "rdopt")


def history(run_dir):
    with open(os.path.join(run_dir, "history.csv")) as f:
        return [(float(r["elapsed_s"]), float(r["hypervolume"])) for r in csv.DictReader(f)]


def hv_by(hist, t):
    """Hypervolume reached by wall time t (0 before the first row)."""
    best = 0.0
    for e, hv in hist:
        if e <= t:
            best = max(best, hv)
    return best


def time_to(hist, target):
    for e, hv in hist:
        if hv >= target:
            return e
    return None


def fmt(values, digits=4):
    vals = [v for v in values if v is not None]
    if not vals:
        return "-"
    return f"{statistics.median(vals):.{digits}f} [{min(vals):.{digits}f}-{max(vals):.{digits}f}]"


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--tasks", nargs="+", default=["arm", "leg", "wide"])
    ap.add_argument("--hybrid-time", type=float, default=60)
    ap.add_argument("--baseline-time", type=float, default=600)
    ap.add_argument("--runs", default=os.path.join(ROOT, "runs", "compare-hybrid"))
    a = ap.parse_args()
    rows = []
    for task in a.tasks:
        problem = os.path.join(ROOT, "problems", task + ".yaml")
        res = {"hyb10": [], "hybH": [], "bb10": [], "bbH": [], "ratio": [], "reach": []}
        for seed in a.seeds:
            dirs = {}
            for method, budget in (("hybrid", a.hybrid_time), ("blackbox", a.baseline_time)):
                out = os.path.join(a.runs, f"{task}-{method}-{seed}")
                dirs[method] = out
                if not os.path.exists(os.path.join(out, "history.csv")):
                    cmd = [RDOPT, "solve", "--method", method, "--problem", problem, "--time", str(budget),
                           "--seed", str(seed), "--workers", "2", "--out", out]
                    print("+", " ".join(cmd), file=sys.stderr, flush=True)
                    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
                    if method == "blackbox":  # millions of rows; the history is what is compared
                        os.remove(os.path.join(out, "trials.csv"))
            h, b = history(dirs["hybrid"]), history(dirs["blackbox"])
            target = hv_by(h, a.hybrid_time)
            res["hyb10"].append(hv_by(h, 10))
            res["hybH"].append(target)
            res["bb10"].append(hv_by(b, 10))
            res["bbH"].append(hv_by(b, a.hybrid_time))
            t = time_to(b, target)
            res["reach"].append(t)
            res["ratio"].append(t / a.hybrid_time if t is not None else None)
        reached = [t for t in res["reach"] if t is not None]
        not_reached = len(res["reach"]) - len(reached)
        reach_txt = fmt(reached, 1) + " s" if reached else "-"
        if not_reached:
            reach_txt += f"; not reached in {a.baseline_time:.0f} s by {not_reached} of {len(res['reach'])}"
        rows.append((task, fmt(res["hyb10"]), fmt(res["bb10"]), fmt(res["hybH"]), fmt(res["bbH"]), reach_txt))
    H = f"{a.hybrid_time:.0f} s"
    print(f"| task | hybrid HV @10 s | baseline HV @10 s | hybrid HV @{H} | baseline HV @{H} | baseline time to the hybrid's {H} HV |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        print("| " + " | ".join(r) + " |")


if __name__ == "__main__":
    main()
