#!/usr/bin/python3
"""Two hybrid builds side by side on the suite's tasks (issue 49: the
generational hybrid against the one that plans a generation ahead): each
task's runs alternate between the builds, seed by seed, so the machine's load
falls on both alike. Per task and build: the median over the seeds of the
hypervolume at 2 s and 10 s as a share of the task's reference front, the
time to 99 % and 99.9 % of it, and the workers' and the search process's
busy shares (run.sqlite's worker_busy_percent, search_busy_percent).

  /usr/bin/python3 bench/barrier_ab.py --builds A=/tmp/rdopt-a B=/tmp/rdopt-b \\
      --tasks arm fk-hang6-rot --seeds 1 2 3 4 5 --horizon 10 --runs runs/ab

Runs already in RUNS/NAME are reused (delete them to measure again).
"""
import argparse
import os
import sqlite3
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import paths, runs, stats, suite  # noqa: E402


def usage(run_dir):
    """(worker busy %, search busy %) from a run's store; None where the build wrote none."""
    with sqlite3.connect(f"file:{os.path.join(run_dir, 'run.sqlite')}?mode=ro", uri=True) as db:
        rows = dict(db.execute("SELECT key, value FROM meta WHERE key IN "
                               "('worker_busy_percent', 'search_busy_percent')"))
    return tuple(float(rows[k]) if k in rows else None for k in ("worker_busy_percent", "search_busy_percent"))


def median(values):
    values = [v for v in values if v is not None]
    return statistics.median(values) if values else None


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--builds", nargs="+", required=True, help="NAME=BINARY, two or more")
    ap.add_argument("--tasks", nargs="+", required=True)
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--horizon", type=float, default=10)
    ap.add_argument("--runs", default="runs/ab", help="run folders, relative to the repository")
    a = ap.parse_args()
    builds = [b.split("=", 1) for b in a.builds]
    found = {}  # (task, build) -> [(seed, run folder)]
    for task in a.tasks:
        for seed in a.seeds:
            for name, binary in builds:
                paths.RDOPT = os.path.abspath(binary)
                d = runs.run("hybrid", task, seed, budget_s=a.horizon, runs=os.path.join(a.runs, name))
                found.setdefault((task, name), []).append((seed, d))
    times = [2, 10] + ([a.horizon] if a.horizon > 10 else [])
    print(f"Median of seeds {' '.join(map(str, a.seeds))}, {a.horizon:g}-s runs, --workers 2, the builds "
          f"alternating run by run: % of the reference front's hypervolume at {', '.join(f'{t:g}' for t in times)} "
          "s, the time to 99 % and 99.9 % of it, and the busy shares of the two workers and of the search process.\n")
    print("| task | build | " + " | ".join(f"{t:g} s" for t in times) + " | to 99 % | to 99.9 % | workers busy "
          "| search busy |")
    print("|---|---|" + "---|" * len(times) + "---|---|---|---|")
    for task in a.tasks:
        ref = runs.reference_hv(task)
        for name, _ in builds:
            got = found[(task, name)]
            hs = [(seed, runs.history(d)) for seed, d in got]
            busy = [usage(d) for _, d in got]
            cells = [task, name]
            if ref:
                cells += [suite.fmt_share(suite.median_share(hs, t, ref)) for t in times]
                cells += [suite.fmt_time(suite.median_time(hs, s, ref, a.horizon), a.horizon) for s in (0.99, 0.999)]
            else:
                cells += [f"HV {median([stats.hv_by(h, t) for _, h in hs]):.4f}" for t in times] + ["-", "-"]
            for k in range(2):
                v = median([b[k] for b in busy])
                cells.append("-" if v is None else f"{v:.1f} %")
            print("| " + " | ".join(cells) + " |")


if __name__ == "__main__":
    main()
