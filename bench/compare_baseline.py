#!/usr/bin/python3
"""Side by side: rdopt's black-box baseline vs the Optuna peer, same seeds.

  /usr/bin/python3 bench/compare_baseline.py [--seeds 1 2 3] [--tasks arm leg wide]
      [--ours-trials 70000] [--optuna-trials 20000] [--runs runs/compare-baseline]

Runs `rdopt solve --method blackbox` and bench/optuna_peer.py for every task and
seed (one after the other, so they do not share the cores), reads each run's
history.csv and prints a markdown table: task x method x trials -> hypervolume
(median, min, max over seeds) and wall time to that trial count (median).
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
        return [(float(r["elapsed_s"]), int(r["trials"]), float(r["hypervolume"])) for r in csv.DictReader(f)]


def at_trials(hist, n):
    """(elapsed, hv) of the first history row with at least n trials."""
    for e, t, hv in hist:
        if t >= n:
            return e, hv
    return None


def run(cmd):
    print("+", " ".join(cmd), file=sys.stderr, flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3])
    ap.add_argument("--tasks", nargs="+", default=["arm", "leg", "wide"])
    ap.add_argument("--ours-trials", type=int, default=70000)
    ap.add_argument("--optuna-trials", type=int, default=20000)
    ap.add_argument("--checkpoints", type=int, nargs="+", default=[5000, 20000, 70000])
    ap.add_argument("--runs", default=os.path.join(ROOT, "runs", "compare-baseline"))
    a = ap.parse_args()
    env = dict(os.environ, PYTHONPATH=os.path.join(ROOT, "build", "python"))
    rows = []
    for task in a.tasks:
        problem = os.path.join(ROOT, "problems", task + ".yaml")
        for method, trials in (("rdopt blackbox", a.ours_trials), ("optuna peer", a.optuna_trials)):
            results = {n: [] for n in a.checkpoints if n <= trials}
            for seed in a.seeds:
                out = os.path.join(a.runs, f"{task}-{method.split()[0]}-{seed}")
                if not os.path.exists(os.path.join(out, "history.csv")):
                    if method.startswith("rdopt"):
                        run([RDOPT, "solve", "--method", "blackbox", "--problem", problem, "--trials", str(trials),
                             "--seed", str(seed), "--workers", "2", "--out", out])
                    else:
                        print("+ optuna_peer", task, seed, file=sys.stderr, flush=True)
                        subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "bench", "optuna_peer.py"),
                                        "--problem", problem, "--trials", str(trials), "--seed", str(seed),
                                        "--out", out], check=True, env=env, stdout=subprocess.DEVNULL)
                h = history(out)
                for n in results:
                    r = at_trials(h, n)
                    if r:
                        results[n].append(r)
            for n, rs in results.items():
                if not rs:
                    continue
                hvs = [hv for _, hv in rs]
                rows.append((task, method, n, statistics.median(hvs), min(hvs), max(hvs),
                             statistics.median([e for e, _ in rs]), len(rs)))
    print("| task | method | trials | HV median | HV min | HV max | wall time (median) | seeds |")
    print("|---|---|---|---|---|---|---|---|")
    for task, method, n, med, lo, hi, wall, k in rows:
        print(f"| {task} | {method} | {n:,} | {med:.4f} | {lo:.4f} | {hi:.4f} | {wall:.1f} s | {k} |")


if __name__ == "__main__":
    main()
