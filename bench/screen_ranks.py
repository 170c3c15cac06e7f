#!/usr/bin/python3
"""Ranks a pre-screen (bench/screen_probe's CSV) against a reference front.

Each structure's screen score is its best screen point's additive epsilon to
the reference front (how far it must improve in both objectives to leave the
dominated region, as the hybrid ranks candidates); prints where the
reference front's own structures of the probed level rank among all.

  build/bench/screen_probe bench/suite/tasks/fk-stand5.yaml 4 > /tmp/screen.csv
  bench/screen_ranks.py bench/suite/reference/fk-stand5.csv.gz /tmp/screen.csv
"""
import argparse
import csv
import json


def load_front(path):
    """(e_task, e_design, modules, dof) of every design of a reference front."""
    if path.endswith(".json"):
        out = []
        for d in json.load(open(path))["designs"]:
            modules = d["modules"] if isinstance(d["modules"], str) else " ".join(d["modules"])
            out.append((d["e_task"], d["e_design"], modules, d["dof"]))
        return out
    return [(float(r["e_task"]), float(r["e_design"]), r["modules"], int(r["dof"]))
            for r in csv.DictReader(open(path))]


def epsilon(point, front):
    return max(min(point[0] - q[0], point[1] - q[1]) for q in front)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("reference", help="reference front (CSV or JSON)")
    ap.add_argument("screen", help="screen_probe's output")
    args = ap.parse_args()
    front = load_front(args.reference)
    points = [(e, d) for e, d, _, _ in front]
    scored = []
    for line in open(args.screen):
        key, *values = line.strip().split(",")
        v = [float(x) for x in values]
        scored.append((min(epsilon((v[i], v[i + 1]), points) for i in range(0, len(v), 2)), key))
    scored.sort()
    rank = {key: i + 1 for i, (_, key) in enumerate(scored)}
    on_front = sorted({m for _, _, m, _ in front if m in rank}, key=lambda m: rank[m])
    print(f"{len(scored)} structures screened; the reference front's {len(on_front)} of them rank:")
    for m in on_front:
        print(f"  {rank[m]:5d}  {m}  (epsilon {scored[rank[m] - 1][0]:.3f})")


if __name__ == "__main__":
    main()
