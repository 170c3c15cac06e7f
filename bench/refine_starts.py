#!/usr/bin/python3
"""The per-pose refinement's starts on large tasks: one structure's front
(`rdopt design`) with up to 6 IK starts per pose against up to 3
(`--large-task-starts`), on the shipped large tasks (LEG-STEP, 200 poses;
ARM-GRID, 729) and several structures of their fronts. Every repetition runs
all settings back to back; prints a markdown table of median times and each
front's hypervolume (the task's reference point; higher is better).

  /usr/bin/python3 bench/refine_starts.py --reps 3
"""
import argparse
import os
import statistics
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from best_known import hypervolume, reference_point  # noqa: E402
from harness.design import design  # noqa: E402

TASKS = {
    "problems/leg-step.yaml": ["R R F P S P", "F P S F F P", "Y F F P P Y", "R P F P F P", "Y R P R F S"],
    "problems/arm-grid.yaml": ["Y P S F F P", "R F F F P Y", "P R F R P F", "Y R P R F S", "F F F P F F"],
}


def run(a, problem, modules, starts):
    """(total ms, refinement ms, [(E_design, E_task)]) of one structure's front."""
    d = design(problem, modules, "--threads", str(a.threads), "--large-task-starts", str(starts), rdopt=a.rdopt)
    solve = d["solve"]
    return 1e3 * solve["wall_time_s"], 1e3 * solve["ik_time_s"], [(p["e_design"], p["e_task"]) for p in d["designs"]]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rdopt", default="build/cli/rdopt")
    ap.add_argument("--starts", type=int, nargs="+", default=[6, 3])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--threads", type=int, default=2)
    a = ap.parse_args()
    cols = " | ".join(f"{s} starts: ms (refinement ms), HV" for s in a.starts)
    print(f"| task | structure | {cols} | time {a.starts[-1]} / {a.starts[0]} | HV {a.starts[-1]} vs {a.starts[0]} |")
    print("|---|---|" + "---|" * (len(a.starts) + 2))
    for problem, structures in TASKS.items():
        ref_task, ref_design = reference_point(problem)
        for modules in structures:
            times = {s: [] for s in a.starts}
            iks = {s: [] for s in a.starts}
            hv = {}
            for _ in range(a.reps):
                for s in a.starts:
                    total, ik, points = run(a, problem, modules, s)
                    times[s].append(total)
                    iks[s].append(ik)
                    hv[s] = hypervolume(points, ref_task, ref_design)  # the same every repetition
            first, last = a.starts[0], a.starts[-1]
            cells = " | ".join(f"{statistics.median(times[s]):.0f} ({statistics.median(iks[s]):.0f}), {hv[s]:.4f}"
                               for s in a.starts)
            ratio = statistics.median(times[last]) / statistics.median(times[first])
            rel = (hv[last] - hv[first]) / hv[first] if hv[first] > 0 else float("nan")
            print(f"| {os.path.basename(problem)[:-5]} | {modules} | {cells} | {ratio:.2f} | {rel:+.1e} |", flush=True)


if __name__ == "__main__":
    main()
