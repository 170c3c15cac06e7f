"""The fronts of fixed work budgets - the hybrid at --structures 150, the black
box at --trials 20000, --workers 2 - on the paper's tasks, digested: designs,
hypervolume and a hash of front.json without its wall time. A work budget
gives the same front on any machine, so a change that must not alter fronts
is checked by comparing digests with the committed ones (bench/results/)."""
import hashlib
import json
import os
import subprocess
import sys

from . import paths, runs

BUDGETS = {"hybrid": ["--structures", "150"], "blackbox": ["--trials", "20000"]}


def name_of(task, method, seed):
    return f"{task}-{method}-{seed}"


def solve(binary, task, method, seed, out):
    """Runs one front unless `out` has it already; returns out."""
    if os.path.exists(os.path.join(out, "front.json")):
        return out
    cmd = [binary, "solve", "--method", method, "--problem", paths.problem_file(task), "--seed", str(seed),
           "--workers", "2", "--out", out] + BUDGETS[method]
    print("+", " ".join(cmd), file=sys.stderr, flush=True)
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL)
    return out


def digest(run):
    """(designs, hypervolume, hash) of a run's front.json; the hash leaves out what
    is not part of the front: the wall time, the problem file's name as it was
    given, its content hash and the program that wrote it."""
    with open(os.path.join(run, "front.json")) as f:
        text = f.read()
    front = json.loads(text)
    meta = ('"wall_time_s"', '"problem_file"', '"problem_hash"', '"made_by"')
    kept = "".join(line for line in text.splitlines(keepends=True) if not any(m in line for m in meta))
    return len(front["designs"]), f"{front['hypervolume']:.7f}", hashlib.sha256(kept.encode()).hexdigest()[:16]


def table(rows, source):
    lines = ["# Fronts of fixed work budgets\n",
             f"Written by `bench/fronts` for {source}: the hybrid at --structures 150, the black box at --trials "
             "20000, --workers 2. `hash` is SHA-256 of front.json without its wall_time_s, problem_file, problem_hash and made_by lines "
             "(first 16 hex digits). `bench/fronts --check` reruns them and compares.\n",
             "| run | designs | hypervolume | hash |", "|---|---|---|---|"]
    lines += [f"| {name} | {n} | {hv} | {h} |" for name, (n, hv, h) in sorted(rows.items())]
    return "\n".join(lines) + "\n"


def read_table(path):
    rows = {}
    with open(path) as f:
        for line in f:
            cells = [c.strip() for c in line.strip().strip("|").split("|")]
            if len(cells) == 4 and cells[0] not in ("run", "---"):
                rows[cells[0]] = (int(cells[1]), cells[2], cells[3])
    return rows


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(prog="bench/fronts", description=__doc__.split("\n\n")[0])
    ap.add_argument("--rdopt", default=paths.RDOPT, help="the binary (default: build/cli/rdopt)")
    ap.add_argument("--tasks", nargs="+", default=["arm", "leg", "wide"])
    ap.add_argument("--suite", action="store_true", help="the benchmark suite's tasks (bench/suite/) instead of --tasks")
    ap.add_argument("--methods", nargs="+", default=list(BUDGETS))
    ap.add_argument("--seeds", type=int, nargs="+", default=[1, 2, 3, 4, 5])
    ap.add_argument("--out", help="run folders (default: runs/fronts/<commit>); existing fronts are not rerun")
    ap.add_argument("--write", help="write the digest table here (e.g. bench/results/fixed-budget-fronts.md)")
    ap.add_argument("--check", help="compare with this digest table; exit 1 on any difference")
    ap.add_argument("--label", help="what made the fronts, for --write (default: the source tree's commit)")
    a = ap.parse_args(argv)
    source = runs.source_commit()
    out = a.out or os.path.join(paths.ROOT, "runs", "fronts", source)
    rows = {}
    tasks = paths.suite_tasks() if a.suite else a.tasks
    for seed in a.seeds:
        for task in tasks:
            for method in a.methods:
                name = name_of(task, method, seed)
                rows[name] = digest(solve(a.rdopt, task, method, seed, os.path.join(out, name)))
                print(name, *rows[name], flush=True)
    if a.write:
        with open(a.write, "w") as f:
            f.write(table(rows, a.label or f"commit {source}"))
        print("wrote", a.write)
    if a.check:
        want = read_table(a.check)
        differ = [n for n in rows if n in want and want[n] != rows[n]]
        unknown = [n for n in rows if n not in want]
        for n in differ:
            print(f"DIFFERENT {n}: {want[n]} -> {rows[n]}")
        print(f"{len(rows) - len(differ) - len(unknown)} fronts as in {a.check}, {len(differ)} different"
              + (f", {len(unknown)} not in it" if unknown else ""))
        return 1 if differ else 0
    return 0
