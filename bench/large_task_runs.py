#!/usr/bin/python3
"""The large tasks (problems/leg-step.yaml, 200 poses; problems/arm-grid.yaml,
729): the hybrid and the black box at the same wall-clock budgets, one run
after another (`rdopt solve --method M --time B --seed S --workers 2`), into
runs/large/<task>-<method>-<B>s-<S> with its output beside it (.log). Prints a
markdown table: per task, method and budget, the median hypervolume over the
seeds (and the range), its share of the task's reference front (the problem
file's `reference_front:`), and for the median run its work, its front and
the sizes of its files. Finished runs are read, not run again; --no-run
reads only.

  /usr/bin/python3 bench/large_task_runs.py --rdopt build/cli/rdopt --plan 60:1,2,3 600:1
"""
import argparse
import os
import re
import shutil
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
TASKS = ["leg-step", "arm-grid"]
METHODS = ["hybrid", "blackbox"]
HV = re.compile(r"^front +(?P<designs>\d+) designs.*hypervolume (?P<hv>[0-9.]+)", re.M)
SHARE = re.compile(r"% of the reference front's (?P<ref>[0-9.]+)")
WORK = re.compile(r"^(?:structures +(?P<structures>\d+) solved, (?P<screened>\d+) screened|trials +(?P<trials>\d+) )", re.M)


def plan(text):
    """"60:1,2,3" -> (60, [1, 2, 3])."""
    budget, seeds = text.split(":")
    return int(budget), [int(s) for s in seeds.split(",")]


def folder_mb(path):
    return sum(os.path.getsize(os.path.join(d, f)) for d, _, fs in os.walk(path) for f in fs) / 1e6


def folder(task, method, budget, seed):
    return os.path.join(ROOT, "runs", "large", f"{task}-{method}-{budget}s-{seed}")


def log_text(out):
    """The run's output if the run finished (it names the files it wrote), else None."""
    if not os.path.exists(os.path.join(out, "front.json")) or not os.path.exists(out + ".log"):
        return None
    with open(out + ".log") as f:
        text = f.read()
    return text if "\nwrote " in text else None


def make(rdopt, task, method, budget, seed):
    """Runs the run unless it has finished (an unfinished folder is started again)."""
    out = folder(task, method, budget, seed)
    if log_text(out) is not None:
        return
    shutil.rmtree(out, ignore_errors=True)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    print(f"+ {task} {method} {budget} s seed {seed}", file=sys.stderr, flush=True)
    with open(out + ".log", "w") as log:
        subprocess.run([rdopt, "solve", "--method", method, "--problem", f"problems/{task}.yaml", "--time",
                        str(budget), "--seed", str(seed), "--workers", "2", "--out", out],
                       cwd=ROOT, stdout=log, stderr=subprocess.STDOUT, check=True)


def summary(task, method, budget, seed):
    """A finished run's figures from its output and its files (None if it has not finished)."""
    out = folder(task, method, budget, seed)
    text = log_text(out)
    if text is None:
        return None
    front, share, work = HV.search(text), SHARE.search(text), WORK.search(text)
    sizes = [os.path.getsize(os.path.join(out, f)) / 1e6 for f in ["run.sqlite", "front.json", "report.html"]]
    return {"hv": float(front["hv"]), "designs": int(front["designs"]), "ref": float(share["ref"]), "seed": seed,
            "sizes": sizes, "folder": folder_mb(out),
            "work": (f"{int(work['structures']):,} structures solved, {int(work['screened']):,} screened"
                     if work["structures"] else f"{int(work['trials']):,} trials")}


def row(task, method, budget, runs):
    hvs = sorted(r["hv"] for r in runs)
    median = statistics.median_low(hvs)
    m = next(r for r in runs if r["hv"] == median)
    ref = m["ref"]
    seeds = ", ".join(str(r["seed"]) for r in runs)
    spread = f" ({100 * hvs[0] / ref:.3f}-{100 * hvs[-1] / ref:.3f})" if len(runs) > 1 else ""
    sizes = ", ".join(f"{s:.1f}" for s in m["sizes"])
    return (f"| {task} | {method}, {budget} s | {seeds} | {m['work']} (seed {m['seed']}) | {m['designs']:,} designs | "
            f"{median:.4f} | {100 * median / ref:.3f} %{spread} | {sizes} MB; {m['folder']:.0f} MB |")


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--rdopt", default=os.path.join(ROOT, "build", "cli", "rdopt"), help="the binary to run")
    ap.add_argument("--plan", nargs="+", type=plan, default=[(60, [1, 2, 3]), (600, [1])],
                    help="BUDGET:SEED,SEED,... (default: 60:1,2,3 600:1)")
    ap.add_argument("--no-run", action="store_true", help="read the finished runs only")
    a = ap.parse_args()
    if not a.no_run:  # every run of a budget before the next budget's
        for budget, seeds in a.plan:
            for seed in seeds:
                for task in TASKS:
                    for method in METHODS:
                        make(os.path.abspath(a.rdopt), task, method, budget, seed)
    print("| task | method, time | seeds | work (the median run) | front | HV (median) | % of the reference (range) "
          "| run.sqlite, front.json, report.html; folder |")
    print("|---|---|---|---|---|---|---|---|")
    for task in TASKS:
        for budget, seeds in a.plan:
            for method in METHODS:
                runs = [r for r in (summary(task, method, budget, s) for s in seeds) if r]
                if runs:
                    print(row(task, method, budget, runs))


if __name__ == "__main__":
    main()
