#!/usr/bin/python3
"""One structure's front on large target sets: how Ipopt's time grows with the
number of targets, per MUMPS ordering. The targets are ARM's pose (rpy 0,
-pi/2, 0) on an n x n x n grid over ARM's box (x 0.3-0.6, y -0.2-0.2,
z -0.3-0), n = 3, 5, 7, ...; each run is `rdopt design --problem GRID
--modules "Y P S F F P" --nlp ipopt --ipopt-option mumps_pivot_order=K`
(bench/harness/design.py).
Prints a markdown table of medians over --reps runs.

  /usr/bin/python3 bench/large_targets.py --grid 3 5 7 --orders 7 2 6 0 --reps 3
"""
import argparse
import os
import statistics
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from harness.design import design  # noqa: E402

ORDERS = {0: "AMD", 2: "AMF", 4: "PORD", 5: "METIS", 6: "QAMD", 7: "automatic"}


def grid_problem(n, path):
    lines = [f"name: grid{n ** 3}", f"description: {n ** 3} poses on a {n}x{n}x{n} grid over ARM's box",
             "root:", "  position: [0, 0, 0]", "  rpy: [0, 0, 0]", "chain_axis: -z", "modules: 6",
             f"reference_point: [{n ** 3}, 8.0]", "targets:"]
    for i in range(n):
        for j in range(n):
            for k in range(n):
                x, y, z = 0.3 + 0.3 * i / (n - 1), -0.2 + 0.4 * j / (n - 1), -0.3 * k / (n - 1)
                lines.append(f"  - {{position: [{x:.4f}, {y:.4f}, {z:.4f}], rpy: [0, -pi/2, 0]}}")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rdopt", default="build/cli/rdopt")
    ap.add_argument("--modules", default="Y P S F F P")
    ap.add_argument("--grid", type=int, nargs="+", default=[3, 5, 7])
    ap.add_argument("--orders", type=int, nargs="+", default=[7, 2])
    ap.add_argument("--reps", type=int, default=3)
    ap.add_argument("--skip", default="", help="order:n pairs not to run, e.g. 7:9 (automatic at 729 targets)")
    a = ap.parse_args()
    skip = {tuple(int(v) for v in p.split(":")) for p in a.skip.split(",") if p}
    print("| targets | ordering | points | NLP solves | Ipopt iterations | Ipopt ms (median) | ms/iteration | "
          "IK refinement ms | front vs the first ordering: points, largest E_task difference |")
    print("|---|---|---|---|---|---|---|---|---|")
    with tempfile.TemporaryDirectory() as tmp:
        for n in a.grid:
            path = os.path.join(tmp, f"grid{n ** 3}.yaml")
            grid_problem(n, path)
            first = None
            for order in a.orders:
                if (order, n) in skip:
                    continue
                runs, fronts = [], []
                for _ in range(a.reps):
                    d = design(path, a.modules, "--nlp", "ipopt", "--ipopt-option", f"mumps_pivot_order={order}",
                               rdopt=a.rdopt)
                    runs.append(d["solve"])
                    fronts.append([p["e_task"] for p in d["designs"]])
                ms = statistics.median(1e3 * r["nlp_time_s"] for r in runs)
                it = runs[0]["nlp_iterations"]
                if first is None:
                    first = fronts[0]
                if len(fronts[0]) == len(first):
                    diff = max(abs(float(x) - float(y)) for x, y in zip(fronts[0], first))
                    same = f"same, {diff:.6f}"
                else:
                    same = f"{len(fronts[0])} vs {len(first)}"
                ik_ms = statistics.median(1e3 * r["ik_time_s"] for r in runs)
                print(f"| {n ** 3} | {order} {ORDERS.get(order, '?')} | {runs[0]['points']} | {runs[0]['nlp_solves']} | "
                      f"{it} | {ms:.0f} | {ms / max(it, 1):.1f} | {ik_ms:.0f} | {same} |", flush=True)


if __name__ == "__main__":
    main()
