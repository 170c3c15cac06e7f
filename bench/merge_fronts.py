#!/usr/bin/python3
"""A best-known front from several fronts of one task: the non-dominated union
of the fronts' designs, as a result file in SPEC's layout (-o X.json) or as a
CSV of the designs and their points without joint vectors (-o X.csv: modules,
dof, L1..LN, e_task, e_design, e_length), the form a large task's reference
takes. For tasks of hundreds of targets a design in SPEC's layout carries a
joint vector per target (35-125 KB each) and the union of long runs holds
thousands of designs; its CSV is a few hundred bytes a design. A problem file's
`reference_front:` may name either (rdopt then quotes a run's hypervolume as a
share of the file's).

Optionally thinned (--max-loss, --max-designs), greedily on the 2-D staircase: the design whose exclusive share of
the hypervolume is smallest goes first, its neighbours' shares are updated,
until dropping the next would take the loss past --max-loss (relative to the
union's HV) or the front fits --max-designs. The file's `hypervolume` is the
thinned front's (so `rdopt verify` checks it); the union's HV, the loss and the
file's size are printed, for bench/reference/README.md.

  /usr/bin/python3 bench/merge_fronts.py --problem problems/arm-grid.yaml \\
      -o bench/reference/arm-grid.csv.gz RUN [RUN ...]
"""
import argparse
import csv
import gzip
import heapq
import io
import json
import os
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from best_known import hypervolume, reference_point  # noqa: E402
from harness.paths import open_text  # noqa: E402


def load(run):
    """A front: a run folder, its front.json, or a CSV of points (this script's -o X.csv: no joint vectors)."""
    if run.endswith((".csv", ".csv.gz")):
        with open_text(run) as f:
            rows = list(csv.DictReader(f))
        designs = [{"modules": r["modules"], "dof": int(r["dof"]),
                    "lengths": [float(r[k]) for k in r if k.startswith("L") and k[1:].isdigit() and r[k] != ""],
                    "e_task": float(r["e_task"]), "e_design": float(r["e_design"]),
                    "e_length": float(r["e_length"])} for r in rows]
        return {"designs": designs, "csv": True}
    path = run if run.endswith((".json", ".json.gz")) else os.path.join(run, "front.json")
    with open_text(path) as f:
        return json.load(f)


def nondominated_designs(designs, ref_task, ref_design):
    """The designs no other weakly dominates (first of equal points kept), by E_design."""
    inside = [d for d in designs if d["e_design"] < ref_design and d["e_task"] < ref_task]
    inside.sort(key=lambda d: (d["e_design"], d["e_task"]))
    out, best_task = [], float("inf")
    for d in inside:
        if d["e_task"] < best_task:
            out.append(d)
            best_task = d["e_task"]
    return out


def thin(front, ref_task, ref_design, max_loss, max_designs):
    """Indices of `front` (non-dominated, by E_design) kept by the greedy thinning; the HV lost."""
    n = len(front)
    x = [d["e_design"] for d in front]
    y = [d["e_task"] for d in front]
    prev = list(range(-1, n - 1))
    nxt = list(range(1, n + 1))
    alive = [True] * n

    def share(i):  # the area only design i dominates
        right = x[nxt[i]] if nxt[i] < n else ref_design
        above = y[prev[i]] if prev[i] >= 0 else ref_task
        return (right - x[i]) * (above - y[i])

    heap = [(share(i), i) for i in range(n)]
    heapq.heapify(heap)
    lost, kept = 0.0, n
    while heap and kept > 1:
        s, i = heapq.heappop(heap)
        if not alive[i] or s != share(i):
            continue  # stale entry
        if kept <= max_designs and lost + s > max_loss:
            break
        alive[i] = False
        lost += s
        kept -= 1
        p, q = prev[i], nxt[i]
        if p >= 0:
            nxt[p] = q
            heapq.heappush(heap, (share(p), p))
        if q < n:
            prev[q] = p
            heapq.heappush(heap, (share(q), q))
    return [i for i in range(n) if alive[i]], lost


def write_csv(f, designs):
    n = max(len(d["lengths"]) for d in designs)
    w = csv.writer(f, lineterminator="\n")
    w.writerow(["modules", "dof"] + [f"L{i + 1}" for i in range(n)] + ["e_task", "e_design", "e_length"])
    for d in designs:
        w.writerow([d["modules"], d["dof"]] + [repr(x) for x in d["lengths"]] +
                   [repr(d["e_task"]), repr(d["e_design"]), repr(d["e_length"])])


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--problem", required=True)
    ap.add_argument("--max-loss", type=float, default=0.0, help="HV share thinning may drop (default 0: none)")
    ap.add_argument("--max-designs", type=int, default=1 << 30, help="thin further until at most this many remain")
    ap.add_argument("--method", default="best known", help="the file's method field")
    ap.add_argument("-o", "--out", required=True)
    ap.add_argument("runs", nargs="+", help="run folders, front files or front CSVs of the same task")
    a = ap.parse_args()
    is_csv = lambda name: name.endswith((".csv", ".csv.gz"))  # noqa: E731
    if not is_csv(a.out) and any(is_csv(r) for r in a.runs):
        sys.exit("merge_fronts.py: a CSV front has no joint vectors, so the union can only be a CSV (-o X.csv[.gz])")
    ref_task, ref_design = reference_point(a.problem)
    union, problems, wall, evaluations, total, head = [], set(), 0.0, 0, 0, None
    for run in a.runs:  # one front in memory at a time: a large task's is hundreds of MB
        f = load(run)
        if not f.get("csv"):
            problems.add(f["problem"])
        wall += f.get("wall_time_s", 0)
        evaluations += f.get("evaluations", 0)
        total += len(f["designs"])
        head = head or {k: v for k, v in f.items() if k in ("problem", "problem_file", "catalog")}
        union = nondominated_designs(union + [d for d in f["designs"] if d.get("pareto", True)], ref_task, ref_design)
    if len(problems) > 1:
        sys.exit(f"merge_fronts.py: the fronts are of different problems: {sorted(problems)}")
    hv_union = hypervolume([(d["e_design"], d["e_task"]) for d in union], ref_task, ref_design)
    keep, lost = thin(union, ref_task, ref_design, a.max_loss * hv_union, a.max_designs)
    designs = [dict(union[i], pareto=True) for i in keep]
    hv = hypervolume([(d["e_design"], d["e_task"]) for d in designs], ref_task, ref_design)
    out = dict(head)
    out.update(method=a.method, seed=0, wall_time_s=wall, evaluations=evaluations, hypervolume=hv,
               reference_point=[ref_task, ref_design], designs=designs)
    text = io.StringIO(newline="")
    if is_csv(a.out):
        write_csv(text, designs)
    else:
        json.dump(out, text, indent=None, separators=(",", ":"))
        text.write("\n")
    data = text.getvalue().encode()
    tmp = a.out + ".tmp"
    with open(tmp, "wb") as f:  # X.gz: gzip without a time in its header, the same bytes every time
        f.write(gzip.compress(data, 9, mtime=0) if a.out.endswith(".gz") else data)
    os.replace(tmp, a.out)
    print(f"{len(a.runs)} fronts, {total} designs; union {len(union)} "
          f"non-dominated, HV {hv_union:.6f}; kept {len(designs)}, HV {hv:.6f} "
          f"({100 * hv / hv_union:.5f} % of the union, lost {lost:.3g}); wrote {a.out} "
          f"({os.path.getsize(a.out) / 1e6:.1f} MB)")


if __name__ == "__main__":
    main()
