#!/usr/bin/python3
"""Writes the target CSVs of the shipped large tasks (problems/arm-grid.yaml,
problems/leg-step.yaml):

  arm-grid.csv  ARM's box (x 0.3-0.6, y -0.2-0.2, z -0.3-0) as a 9 x 9 x 9 grid,
                every pose with ARM's orientation rpy (0, -pi/2, 0): 729 poses.
  leg-step.csv  a walking foot's path, LEG's frame (hip at the origin, -z):
                stance from x = +0.2 to -0.2 at z = -0.75 (100 poses), swing
                back on a half ellipse rising to z = -0.60 (100 poses), y =
                0.05, the foot flat (identity orientation): 200 poses.

  /usr/bin/python3 scripts/large_tasks.py problems
"""
import math
import os
import sys


def arm_grid(n=9):
    rows = []
    for i in range(n):
        for j in range(n):
            for k in range(n):
                x, y, z = 0.3 + 0.3 * i / (n - 1), -0.2 + 0.4 * j / (n - 1), -0.3 * k / (n - 1) + 0.0
                rows.append((f"g{i}{j}{k}", x, y, z, 0.0, -math.pi / 2, 0.0))
    return rows


def leg_step(stance=100, swing=100):
    rows = []
    for s in range(stance):
        x = 0.2 - 0.4 * s / (stance - 1)
        rows.append((f"stance{s:03d}", x, 0.05, -0.75, 0.0, 0.0, 0.0))
    for s in range(swing):
        phi = math.pi * (s + 0.5) / swing  # strictly between the stance's ends
        rows.append((f"swing{s:03d}", -0.2 * math.cos(phi), 0.05, -0.75 + 0.15 * math.sin(phi), 0.0, 0.0, 0.0))
    return rows


def write(path, rows, comment):
    with open(path, "w") as f:
        f.write(f"# {comment}\n# written by scripts/large_tasks.py\n")
        f.write("name,x,y,z,roll,pitch,yaw\n")
        for name, x, y, z, r, p, yw in rows:
            f.write(f"{name},{x:.6f},{y:.6f},{z:.6f},{r:.9f},{p:.9f},{yw:.9f}\n")


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "problems"
    write(os.path.join(out, "arm-grid.csv"), arm_grid(), "ARM's box as a 9 x 9 x 9 grid, ARM's orientation (729 poses)")
    write(os.path.join(out, "leg-step.csv"), leg_step(), "a walking foot's stance and swing, the foot flat (200 poses)")


if __name__ == "__main__":
    main()
