#!/usr/bin/python3
"""Writes a task of N random position targets in ARM's hanging workspace (x
0.25-0.55, y -0.3-0.3, z -0.05 to -0.35; seed 5), as the large-target-set
figures of README.md and docs/reliability.md were measured on:

  /usr/bin/python3 scripts/random_targets.py 100000 /tmp/big100000   # /tmp/big100000.{yaml,csv}
  rdopt solve --problem /tmp/big100000.yaml --time 20 --out /tmp/hy100k
"""
import os
import random
import sys


def main():
    n, stem = int(sys.argv[1]), sys.argv[2]
    rng = random.Random(5)
    with open(stem + ".csv", "w") as f:
        f.write("x,y,z,kind\n")
        for _ in range(n):
            f.write(f"{0.25 + 0.3 * rng.random():.6f},{-0.3 + 0.6 * rng.random():.6f},"
                    f"{-0.05 - 0.3 * rng.random():.6f},position\n")
    with open(stem + ".yaml", "w") as f:
        f.write(f"name: {os.path.basename(stem)}\nchain_axis: -z\nmodules: 6\nreference_point: [{n}, 8]\n"
                f"targets_csv: {os.path.basename(stem)}.csv\n")
    print(f"wrote {stem}.yaml and {stem}.csv: {n} position targets")


if __name__ == "__main__":
    main()
