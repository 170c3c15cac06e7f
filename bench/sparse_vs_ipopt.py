#!/usr/bin/python3
"""One structure's front on large target sets, the two least-squares paths side
by side: `rdopt design --nlp ipopt` (all sweep points of a batch as one
block-diagonal NLP, MUMPS) against `--nlp sparse` (Ceres's Levenberg-Marquardt
per point, every target's joints eliminated onto the lengths), on the grids of
bench/large_targets.py (ARM's pose on n x n x n points over ARM's box). Every
repetition runs both paths back to back; prints a markdown table of medians.

The two fronts' points sit at different budgets (each sweep places its points
from its own unconstrained end, and where E_task is flat along some lengths
the two ends differ), so the paths are compared at equal budgets: at every
E_length of either front, `rdopt design --length-sum X` on both paths, and
the largest relative E_task difference (sparse minus Ipopt, over Ipopt; the
signed extremes). The hypervolumes of the two fronts (from 1.1 x the worst
of both) are given as well.

  /usr/bin/python3 bench/sparse_vs_ipopt.py --grid 3 5 7 9 10 --reps 3
  /usr/bin/python3 bench/sparse_vs_ipopt.py --grid --problem problems/leg-step.yaml --modules "R P F P F P"
"""
import argparse
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from large_targets import grid_problem  # noqa: E402
from harness.design import design  # noqa: E402
from harness.module import rdopt  # noqa: E402


def solve(a, problem, path, *options):
    """bench/harness/design.py's result of one path."""
    return design(problem, a.modules, "--nlp", path, "--threads", str(a.threads), *options, *a.extra, rdopt=a.rdopt)


def at_budget(a, problem, path, x):
    """The best E_task within length budget x (two points may tie in E_design to rounding)."""
    return min(d["e_task"] for d in solve(a, problem, path, "--length-sum", repr(x))["designs"]
               if d["e_length"] <= x + 1e-9)


def at_equal_budgets(a, problem, fronts):
    """(lowest, highest) of (E_task sparse - E_task Ipopt) / E_task Ipopt over the budgets of both fronts."""
    budgets = sorted({x for f in fronts.values() for x, _ in f})
    diffs = []
    for x in budgets:
        ipopt, sparse = at_budget(a, problem, "ipopt", x), at_budget(a, problem, "sparse", x)
        diffs.append((sparse - ipopt) / max(abs(ipopt), 1e-300))
    return min(diffs), max(diffs)


def hypervolume(front, ref):
    """Area dominated by `front` (minimising both) inside the box up to ref (rdopt's)."""
    return rdopt().hypervolume(front, ref)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rdopt", default="build/cli/rdopt")
    ap.add_argument("--modules", default="Y P S F F P")
    ap.add_argument("--grid", type=int, nargs="*", default=[3, 5, 7, 9, 10])
    ap.add_argument("--problem", nargs="*", default=[], help="problem files besides the grids")
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    ap.add_argument("--extra", nargs="*", default=[], help="further `rdopt design` arguments for both paths")
    a = ap.parse_args()
    print("| targets | path | points | Ipopt iterations (ms) | sparse solves, LM iterations (ms) | "
          "IK refinement ms | total ms (median) | Ipopt / sparse | HV, sparse vs Ipopt | E_task at equal budgets, sparse vs Ipopt |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        tasks = []
        for n in a.grid:
            tasks.append((str(n ** 3), os.path.join(tmp, f"grid{n ** 3}.yaml")))
            grid_problem(n, tasks[-1][1])
        for p in a.problem:
            tasks.append((os.path.splitext(os.path.basename(p))[0], p))
        for label, problem in tasks:
            runs = {"ipopt": [], "sparse": []}
            fronts = {}
            for _ in range(a.reps):
                for path in runs:
                    d = solve(a, problem, path)
                    runs[path].append(d["solve"])
                    fronts[path] = sorted((p["e_length"], p["e_task"]) for p in d["designs"])
            med = lambda r, key: statistics.median(1e3 * m[key] for m in r)  # noqa: E731
            total = {p: med(r, "wall_time_s") for p, r in runs.items()}
            both = fronts["ipopt"] + fronts["sparse"]
            ref = (1.1 * max(x for x, _ in both), 1.1 * max(y for _, y in both))
            gain = hypervolume(fronts["sparse"], ref) / hypervolume(fronts["ipopt"], ref) - 1
            lo, hi = at_equal_budgets(a, problem, fronts)
            diff = f"{gain:+.1e} | {lo:+.1e} to {hi:+.1e}"
            for p, r in runs.items():
                m = r[0]
                sparse = (f"{m['sparse_solves']}, {m['sparse_iterations']} ({med(r, 'sparse_time_s'):.0f})"
                          if m["sparse_solves"] else "")
                ratio = f"{total['ipopt'] / total['sparse']:.1f}x" if p == "sparse" else ""
                ipopt = f"{m['nlp_iterations']} ({med(r, 'nlp_time_s'):.0f})" if m["nlp_solves"] else ""
                print(f"| {label} | {p} | {m['points']} | {ipopt} | "
                      f"{sparse} | {med(r, 'ik_time_s'):.0f} | {total[p]:.0f} | {ratio} | "
                      f"{diff if p == 'sparse' else ' | '} |", flush=True)


if __name__ == "__main__":
    main()
