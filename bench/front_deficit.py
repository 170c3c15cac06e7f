#!/usr/bin/python3
"""Where a run's front falls short of a reference: the area between the two
staircases (the reference's E_task below the run's, integrated over E_design
in steps of 0.0005 up to the reference box), attributed to the reference
structure that holds the staircase there.

  /usr/bin/python3 bench/front_deficit.py REFERENCE.csv RUN/front.json [--top 6]
"""
import bisect
import collections
import csv
import json
import sys
ref = [(float(r['e_design']), float(r['e_task']), r['modules'], r['dof']) for r in csv.DictReader(open(sys.argv[1]))]
run = [(d['e_design'], d['e_task']) for d in json.load(open(sys.argv[2]))['designs']]
ref.sort(); run.sort()
def stair(pts):
    xs, ys, best, who = [], [], 6.0, []
    for p in pts:
        if p[1] < best:
            best = p[1]; xs.append(p[0]); ys.append(best); who.append(p[2:] if len(p) > 2 else None)
    return xs, ys, who
rx, ry, rw = stair(ref); ux, uy, _ = stair(run)
def f(xs, ys, x):
    i = bisect.bisect_right(xs, x) - 1
    return ys[i] if i >= 0 else 6.0
lost = collections.Counter(); step = 0.0005; x = 0.0
while x < 8.0:
    i = bisect.bisect_right(rx, x) - 1
    if i >= 0:
        gap = min(f(ux, uy, x), 6.0) - ry[i]
        if gap > 0: lost[rw[i]] += gap * step
    x += step
total = sum(lost.values())
print(f"area lost {total:.4f}")
top = int(sys.argv[sys.argv.index("--top") + 1]) if "--top" in sys.argv else 6
for k, a in lost.most_common(top):
    print(k, f"{a:.4f}")
