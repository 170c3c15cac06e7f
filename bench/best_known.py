#!/usr/bin/python3
"""The best-known front of a task from run folders: the non-dominated union of
their fronts, its hypervolume (the problem's reference point) and each run's
HV as a share of it. For tasks without a reference front (the large tasks,
whose exhaustive enumeration takes hours or days): a share of the union says
how close a run came to everything found so far, not to the optimum.

  /usr/bin/python3 bench/best_known.py --problem problems/leg-step.yaml RUN [RUN ...]

Prints a markdown table (run, designs, HV, % of the union) and the union's
size and HV.
"""
import argparse
import csv
import json
import os

from harness.module import rdopt
from harness.paths import open_text


def reference_point(problem):
    """(E_task, E_design) of a problem file's reference_point, as rdopt reads it."""
    return tuple(rdopt().load_problem(problem).reference_point)


def points_of(run):
    """(E_design, E_task) of a run folder's front, a result file, or a CSV front (bench/merge_fronts.py)."""
    if run.endswith((".csv", ".csv.gz")):
        with open_text(run) as f:
            return [(float(r["e_design"]), float(r["e_task"])) for r in csv.DictReader(f)]
    path = run if run.endswith((".json", ".json.gz")) else os.path.join(run, "front.json")
    with open_text(path) as f:
        return [(d["e_design"], d["e_task"]) for d in json.load(f)["designs"]]


def csv_front_hypervolume(path, problem):
    """The hypervolume of a CSV front from the problem file's reference point."""
    return hypervolume(points_of(path), *reference_point(problem))


def nondominated(points):
    """(E_design, E_task) points no other point weakly dominates, by E_design."""
    out, best_task = [], float("inf")
    for design, task in sorted(set(points)):
        if task < best_task:
            out.append((design, task))
            best_task = task
    return out


def hypervolume(points, ref_task, ref_design):
    """Area the (E_design, E_task) points dominate inside the reference box (rdopt's hypervolume)."""
    return rdopt().hypervolume([(task, design) for design, task in points], (ref_task, ref_design))


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--problem", required=True)
    ap.add_argument("runs", nargs="+", help="run folders (or front.json files)")
    a = ap.parse_args()
    ref_task, ref_design = reference_point(a.problem)
    fronts = {run: points_of(run) for run in a.runs}
    union = nondominated(p for pts in fronts.values() for p in pts)
    union_hv = hypervolume(union, ref_task, ref_design)
    print("| run | designs | HV | % of the best known |")
    print("|---|---|---|---|")
    for run, pts in fronts.items():
        hv = hypervolume(pts, ref_task, ref_design)
        print(f"| {run.rstrip('/')} | {len(pts)} | {hv:.4f} | {100 * hv / union_hv:.3f} % |")
    print(f"\nbest known: {len(union)} points, HV {union_hv:.4f} (reference point {ref_task:g}, {ref_design:g})")


if __name__ == "__main__":
    main()
