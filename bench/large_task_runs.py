#!/usr/bin/python3
"""The large tasks (problems/leg-step.yaml, 200 poses; problems/arm-grid.yaml,
729): the hybrid and the black box at the same wall-clock budgets, one run
after another (`rdopt solve --method M --time B --seed S --workers 2`, by
bench/harness/runs.py), into runs/large/<task>-<method>-<B>s-<S>. Prints a
markdown table: per task, method and budget, the median hypervolume over the
seeds (and the range), its share of the task's reference front, and for the
median run its work, its front and the sizes of its files, all read from the
run's files. Finished runs are read, not run again; --no-run reads only.

  /usr/bin/python3 bench/large_task_runs.py --rdopt build/cli/rdopt --plan 60:1,2,3 600:1
"""
import argparse
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import paths, runs  # noqa: E402

TASKS = ["leg-step", "arm-grid"]
METHODS = ["hybrid", "blackbox"]
RUNS = os.path.join("runs", "large")


def plan(text):
    """"60:1,2,3" -> (60, [1, 2, 3])."""
    budget, seeds = text.split(":")
    return int(budget), [int(s) for s in seeds.split(",")]


def folder_mb(path):
    return sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(path) for f in fs) / 1e6


def summary(task, method, budget, seed, start):
    """A finished run's figures from its files (None if it has not run and start is False)."""
    out = runs.run(method, task, seed, budget_s=budget, runs=RUNS, start=start)
    if out is None:
        return None
    with open(os.path.join(out, "front.json")) as f:
        front = json.load(f)
    sizes = [os.path.getsize(os.path.join(out, f)) / 1e6 for f in ["run.sqlite", "front.json", "report.html"]]
    work = front["evaluations"]
    return {"hv": front["hypervolume"], "designs": len(front["designs"]), "ref": runs.reference_hv(task),
            "seed": seed, "sizes": sizes, "folder": folder_mb(out),
            "work": f"{work:,} structures solved" if method == "hybrid" else f"{work:,} designs evaluated"}


def row(task, method, budget, found):
    hvs = sorted(r["hv"] for r in found)
    median = statistics.median_low(hvs)
    m = next(r for r in found if r["hv"] == median)
    ref = m["ref"]
    seeds = ", ".join(str(r["seed"]) for r in found)
    spread = f" ({100 * hvs[0] / ref:.3f}-{100 * hvs[-1] / ref:.3f})" if len(found) > 1 else ""
    sizes = ", ".join(f"{s:.1f}" for s in m["sizes"])
    return (f"| {task} | {method}, {budget} s | {seeds} | {m['work']} (seed {m['seed']}) | {m['designs']:,} designs | "
            f"{median:.4f} | {100 * median / ref:.3f} %{spread} | {sizes} MB; {m['folder']:.0f} MB |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rdopt", default=paths.RDOPT, help="the binary to run")
    ap.add_argument("--plan", nargs="+", type=plan, default=[(60, [1, 2, 3]), (600, [1])],
                    help="BUDGET:SEED,SEED,... (default: 60:1,2,3 600:1)")
    ap.add_argument("--no-run", action="store_true", help="read the finished runs only")
    a = ap.parse_args()
    paths.RDOPT = os.path.abspath(a.rdopt)
    if not a.no_run:  # every run of a budget before the next budget's
        for budget, seeds in a.plan:
            for seed in seeds:
                for task in TASKS:
                    for method in METHODS:
                        runs.run(method, task, seed, budget_s=budget, runs=RUNS)
    print("| task | method, time | seeds | work (the median run) | front | HV (median) | % of the reference (range) "
          "| run.sqlite, front.json, report.html; folder |")
    print("|---|---|---|---|---|---|---|---|")
    for task in TASKS:
        for budget, seeds in a.plan:
            for method in METHODS:
                found = [r for r in (summary(task, method, budget, s, False) for s in seeds) if r]
                if found:
                    print(row(task, method, budget, found))


if __name__ == "__main__":
    main()
