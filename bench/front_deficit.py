#!/usr/bin/python3
"""Where a run's front falls short of a reference: the area between the two
staircases (the reference's E_task below the run's, integrated over E_design
in steps of 0.0005 inside the run's reference box, front.json's
reference_point), attributed to the reference structure that holds the
staircase there.

  /usr/bin/python3 bench/front_deficit.py REFERENCE.csv RUN/front.json [--top 6]
"""
import bisect
import collections
import csv
import json
import sys
def stair(pts, cap):
    """The staircase of points (e_design, e_task, ...) below E_task cap: its corners and who holds each."""
    xs, ys, best, who = [], [], cap, []
    for p in pts:
        if p[1] < best:
            best = p[1]; xs.append(p[0]); ys.append(best); who.append(p[2:] if len(p) > 2 else None)
    return xs, ys, who


def height(xs, ys, x, cap):
    i = bisect.bisect_right(xs, x) - 1
    return ys[i] if i >= 0 else cap


def main():
    front = json.load(open(sys.argv[2]))
    cap, width = front["reference_point"]  # E_task, E_design of the box's far corner
    ref = sorted((float(r["e_design"]), float(r["e_task"]), r["modules"], r["dof"]) for r in csv.DictReader(open(sys.argv[1])))
    run = sorted((d["e_design"], d["e_task"]) for d in front["designs"])
    rx, ry, rw = stair(ref, cap)
    ux, uy, _ = stair(run, cap)
    lost = collections.Counter()
    step = 0.0005
    for k in range(int(width / step)):
        x = k * step
        i = bisect.bisect_right(rx, x) - 1
        if i >= 0:
            gap = height(ux, uy, x, cap) - ry[i]
            if gap > 0:
                lost[rw[i]] += gap * step
    print(f"area lost {sum(lost.values()):.4f}")
    top = int(sys.argv[sys.argv.index("--top") + 1]) if "--top" in sys.argv else 6
    for k, a in lost.most_common(top):
        print(k, f"{a:.4f}")


if __name__ == "__main__":
    main()
