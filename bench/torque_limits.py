#!/usr/bin/python3
"""The cost of the torque limits (docs/spec.md, "Loads") on one structure's
front: `rdopt design` of each structure on a task with efforts and a payload
against the same task without them (its catalog's efforts and the payload
removed, written to a temporary folder), the unconstrained one on its default
path (the sparse minimiser) and on Ipopt's (--nlp ipopt), and the constrained
one on Ipopt's alone beside its default (the sparse minimiser first, Ipopt
where a limit breaks), every repetition all four back to back. Prints a
markdown table of median wall times, their ratios, the constrained fronts'
hypervolumes on both paths and the constrained front's largest load.

  /usr/bin/python3 bench/torque_limits.py --reps 5
"""
import argparse
import os
import re
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness.design import design  # noqa: E402
from harness import paths  # noqa: E402

STRUCTURES = ["TwL HyL K Hy Hx", "TwL Hy K K HyL", "TwL HyL HyL K Hy", "K Hy K Hy K"]


def unconstrained_twin(problem, folder):
    """The problem file without its payload, its catalog without efforts, in `folder`."""
    text = open(problem).read()
    catalog = re.search(r"^catalog: (\S+)$", text, re.M).group(1)
    source = os.path.join(os.path.dirname(problem), catalog)
    os.makedirs(os.path.join(folder, os.path.dirname(catalog)), exist_ok=True)
    with open(os.path.join(folder, catalog), "w") as f:
        f.write(re.sub(r", effort: [0-9.]+", "", open(source).read()))
    path = os.path.join(folder, os.path.basename(problem))
    with open(path, "w") as f:
        f.write(re.sub(r"^payload: .*\n", "", text, flags=re.M))
    return path


def front_hv(designs, ref):
    """The hypervolume of a structure front's (E_task, E_design) points from ref."""
    pts = sorted((d["e_task"], d["e_design"]) for d in designs if d["e_task"] < ref[0] and d["e_design"] < ref[1])
    hv, best = 0.0, ref[1]
    for i, (t, e) in enumerate(pts):
        best = min(best, e)
        nxt = pts[i + 1][0] if i + 1 < len(pts) else ref[0]
        hv += (nxt - t) * (ref[1] - best)
    return hv


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--problem", default=os.path.join(paths.ROOT, "problems", "servo-pick-load.yaml"))
    ap.add_argument("--structures", nargs="+", default=STRUCTURES)
    ap.add_argument("--reps", type=int, default=5)
    ap.add_argument("--rdopt", default=None)
    a = ap.parse_args()
    exe = a.rdopt or paths.RDOPT
    with tempfile.TemporaryDirectory() as tmp:
        free = unconstrained_twin(a.problem, tmp)
        ref = [float(x) for x in re.search(r"^reference_point: \[(.*)\]$", open(a.problem).read(), re.M)
               .group(1).split(",")]
        print(f"| structure | limits (s) | limits, Ipopt alone (s) | none, sparse (s) | none, Ipopt (s) "
              f"| ratio to sparse | ratio to Ipopt | Ipopt iterations (limits / none) | front HV (limits / Ipopt alone) "
              f"| largest load |")
        print("|---|---|---|---|---|---|---|---|---|---|")
        for s in a.structures:
            held, held_ipopt, sparse, ipopt = [], [], [], []
            for _ in range(a.reps):
                held.append(design(a.problem, s, rdopt=exe))
                held_ipopt.append(design(a.problem, s, "--nlp", "ipopt", rdopt=exe))
                sparse.append(design(free, s, rdopt=exe))
                ipopt.append(design(free, s, "--nlp", "ipopt", rdopt=exe))
            t = [statistics.median(r["solve"]["wall_time_s"] for r in runs)
                 for runs in (held, held_ipopt, sparse, ipopt)]
            its = [statistics.median(r["solve"]["nlp_iterations"] for r in runs) for runs in (held, ipopt)]
            hv = [front_hv(runs[0]["designs"], ref) for runs in (held, held_ipopt)]
            load = max((d.get("max_load") or 0.0) for d in held[0]["designs"])
            print(f"| {s} | {t[0]:.3f} | {t[1]:.3f} | {t[2]:.3f} | {t[3]:.3f} | {t[0] / t[2]:.1f} | {t[0] / t[3]:.1f} "
                  f"| {its[0]:.0f} / {its[1]:.0f} | {hv[0]:.4f} / {hv[1]:.4f} | {load:.3f} |")


if __name__ == "__main__":
    main()
