#!/usr/bin/python3
"""Every design the paper published (docs/spec.md's table) against rdopt's fronts:
does the front hold a point at least as good in both objectives (with 0.01
slack in each, for the reconstruction)? Prints a markdown table.

  /usr/bin/python3 bench/published_check.py arm=runs/a/front.json leg=runs/l/front.json wide=runs/w/front.json
"""
import json
import sys

PUBLISHED = [
    ("arm", "A", "P F O F O F", 0.000, 5.645), ("arm", "B", "O S P F Y F", 0.064, 5.448),
    ("arm", "C", "P F R O F F", 0.136, 4.638), ("arm", "D", "R F P F Y F", 0.556, 3.594),
    ("arm", "E", "F P S F F P", 0.829, 3.441), ("leg", "A", "O F F O F O", 0.000, 6.820),
    ("leg", "B", "O F R P F P", 0.048, 5.904), ("leg", "C", "O S F F O F", 0.135, 5.531),
    ("leg", "D", "O F F P F P", 0.231, 4.819), ("leg", "E", "P F F P F P", 0.280, 3.820),
    ("leg", "F", "P S F P F F", 0.394, 3.531), ("wide", "A", "Y P F P P S", 0.000, 5.452),
    ("wide", "B", "Y P S P F P", 0.050, 5.448), ("wide", "C", "Y P F F P S", 0.142, 4.440),
    ("wide", "D", "Y P S P F F", 0.215, 4.391), ("wide", "E", "Y P F F S F", 0.376, 3.358),
]
SLACK = 0.01


def main():
    fronts = {}
    for arg in sys.argv[1:]:
        task, path = arg.split("=", 1)
        fronts[task] = json.load(open(path))["designs"]
    print("| task | label | published | E_task | E_design | best rdopt point at least as good (+0.01) | E_task | E_design | ok |")
    print("|---|---|---|---|---|---|---|---|---|")
    ok_all = True
    for task, label, modules, et, ed in PUBLISHED:
        if task not in fronts:
            continue
        good = [d for d in fronts[task] if d["e_task"] <= et + SLACK and d["e_design"] <= ed + SLACK]
        if good:
            best = min(good, key=lambda d: (d["e_design"], d["e_task"]))
            row = (best["modules"], f"{best['e_task']:.3f}", f"{best['e_design']:.3f}", "yes")
        else:
            ok_all = False
            near = min(fronts[task], key=lambda d: max(d["e_task"] - et, d["e_design"] - ed))
            row = (f"none; nearest {near['modules']}", f"{near['e_task']:.3f}", f"{near['e_design']:.3f}", "**no**")
        print(f"| {task} | {label} | {modules} | {et:.3f} | {ed:.3f} | {row[0]} | {row[1]} | {row[2]} | {row[3]} |")
    sys.exit(0 if ok_all else 1)


if __name__ == "__main__":
    main()
