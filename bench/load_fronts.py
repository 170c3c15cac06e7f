#!/usr/bin/python3
"""What the actuator limits change on a front (docs/spec.md, "Loads"): for each
load task, the hybrid's front with the limits and the front of its
unconstrained twin (the same task without its payload and efforts,
bench/torque_limits.py's), both at the same structure budget and seed. Every
design of the twin's front is then loaded as the real task loads it: the
static torques at its own joint vectors with the payload
(rdopt.static_torques), over the catalog's efforts. Writes a markdown table
(designs, how many break a limit, the worst load, hypervolumes) and one plot
per task of both fronts, the breaking designs marked.

  PYTHONPATH=build/python /usr/bin/python3 bench/load_fronts.py \\
      --out bench/results/load-fronts.md --plots docs/plots
"""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile

import yaml

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness import paths  # noqa: E402
from torque_limits import unconstrained_twin  # noqa: E402

import rdopt  # noqa: E402  (PYTHONPATH=build/python)


def efforts_by_module(problem_file):
    """Per module name of the task's catalog, its joints' efforts (None: unlimited)."""
    text = open(problem_file).read()
    catalog = re.search(r"^catalog: (\S+)$", text, re.M).group(1)
    spec = yaml.safe_load(open(os.path.join(os.path.dirname(problem_file), catalog)))
    out = {}
    for m in spec["modules"]:
        joints = []
        for step in m.get("steps", []):
            for kind in ("revolute", "prismatic"):
                if isinstance(step, dict) and kind in step:
                    joints.append(step[kind].get("effort"))
        out[m["name"]] = joints
    return out


def largest_load(problem, efforts, design):
    """max over targets and limited joints of |tau| / effort, at the design's own joint vectors."""
    modules = design["modules"]
    limits = [e for name in modules.split() for e in efforts[name]]
    worst = 0.0
    for t in design["targets"]:
        tau = rdopt.static_torques(problem, modules, design["lengths"], t["q"])
        worst = max([worst] + [abs(x) / e for x, e in zip(tau, limits) if e is not None])
    return worst


def solve(rdopt_bin, problem_file, out, structures, seed):
    if not os.path.exists(os.path.join(out, "front.json")):
        subprocess.run([rdopt_bin, "solve", "--problem", problem_file, "--structures", str(structures), "--seed",
                        str(seed), "--workers", "2", "--urdf", "none", "--out", out],
                       check=True, stdout=subprocess.DEVNULL)
    return json.load(open(os.path.join(out, "front.json")))


def plot(task, limited, twin, loads, path):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(6.4, 4.2))
    ax.step([d["e_task"] for d in limited], [d["e_design"] for d in limited], where="post", color="#1f77b4",
            label="with the limits")
    holds = [(d["e_task"], d["e_design"]) for d, l in zip(twin, loads) if l <= 1 + 1e-6]
    breaks = [(d["e_task"], d["e_design"]) for d, l in zip(twin, loads) if l > 1 + 1e-6]
    if holds:
        ax.scatter(*zip(*holds), s=9, color="#7f7f7f", label="without: holds the limits")
    if breaks:
        ax.scatter(*zip(*breaks), s=14, marker="x", color="#d62728", label="without: breaks a limit")
    ax.set_xscale("symlog", linthresh=1e-3)
    ax.set_xlabel("E_task")
    ax.set_ylabel("E_design")
    ax.set_title(f"{task}: the front with and without the actuator limits")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, metadata={"Date": None})  # the same file from the same runs
    plt.close(fig)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--tasks", nargs="+", default=paths.LOAD_TASKS)
    ap.add_argument("--structures", type=int, default=150)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--rdopt", default=paths.RDOPT)
    ap.add_argument("--runs", default=os.path.join(paths.ROOT, "runs", "load-fronts"))
    ap.add_argument("--out", help="write the table here as well")
    ap.add_argument("--plots", help="folder for <task>-load-fronts.svg")
    a = ap.parse_args()
    lines = [f"| task | designs with limits | designs without | of those, breaking a limit | worst load | "
             f"HV with | HV without |", "|---|---|---|---|---|---|---|"]
    for task in a.tasks:
        problem_file = paths.problem_file(task)
        with tempfile.TemporaryDirectory() as tmp:
            twin_file = unconstrained_twin(problem_file, tmp)
            text = re.sub(r"^reference_front: .*\n", "", open(twin_file).read(), flags=re.M)
            open(twin_file, "w").write(text)
            tag = f"{task}-s{a.structures}-seed{a.seed}"
            twin = solve(a.rdopt, twin_file, os.path.join(a.runs, tag + "-without"), a.structures, a.seed)
        limited = solve(a.rdopt, problem_file, os.path.join(a.runs, tag + "-with"), a.structures, a.seed)
        problem, efforts = rdopt.load_problem(problem_file), efforts_by_module(problem_file)
        twin["designs"] = [d for d in twin["designs"] if d.get("pareto", True)]
        limited["designs"] = [d for d in limited["designs"] if d.get("pareto", True)]
        loads = [largest_load(problem, efforts, d) for d in twin["designs"]]
        breaking = sum(l > 1 + 1e-6 for l in loads)
        lines.append(f"| {task} | {len(limited['designs'])} | {len(twin['designs'])} | {breaking} | "
                     f"{max(loads):.2f} | {limited['hypervolume']:.4f} | {twin['hypervolume']:.4f} |")
        if a.plots:
            plot(task, limited["designs"], twin["designs"], loads, os.path.join(a.plots, f"{task}-load-fronts.svg"))
    table = "\n".join(lines) + "\n"
    print(table, end="")
    if a.out:
        with open(a.out, "w") as f:
            f.write(f"# The fronts with and without the actuator limits\n\n`{' '.join(sys.argv)}`: the hybrid at "
                    f"`--structures {a.structures}`, seed {a.seed}, 2 workers, on each load task and on its "
                    "unconstrained twin (no payload, no efforts); every design of the twin's front loaded as the "
                    "real task loads it (its static torques at its own joint vectors over the catalog's "
                    "efforts).\n\n" + table)
            for task in a.tasks if a.plots else []:
                plot_file = os.path.relpath(os.path.join(a.plots, f"{task}-load-fronts.svg"), os.path.dirname(a.out))
                f.write(f"\n![{task}: the fronts with and without the limits]({plot_file})\n")


if __name__ == "__main__":
    main()
