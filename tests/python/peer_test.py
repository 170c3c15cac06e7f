#!/usr/bin/python3
"""The Python module against the C++ CLI, and a short Optuna peer run whose
front `rdopt verify` accepts. Run by ctest with PYTHONPATH at the module."""
import json
import os
import subprocess
import sys
import tempfile
import time

import rdopt

ROOT, RDOPT = sys.argv[1], sys.argv[2]
ARM = os.path.join(ROOT, "problems", "arm.yaml")


def check(cond, what):
    if not cond:
        print("FAIL:", what)
        sys.exit(1)


p = rdopt.load_problem(ARM)
check(p.name == "arm" and p.num_targets == 7 and p.num_modules == 6, "problem fields")
lengths = [0.1, 0.05, 0.2, 0.1, 0.15, 0.045]
r = rdopt.evaluate(p, "P F O F O F", lengths, seed=0, starts=12)
with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "e.json")
    subprocess.run([RDOPT, "eval", "--problem", ARM, "--modules", "P F O F O F", "--lengths",
                    ",".join(map(str, lengths)), "--seed", "0", "--starts", "12", "--json", out],
                   check=True, stdout=subprocess.DEVNULL)
    cli = json.load(open(out))["designs"][0]
check(cli["e_task"] == r.e_task, f"module E_task {r.e_task} == CLI {cli['e_task']}")
check(abs(r.e_design - 5.645) < 1e-12, "E_design")
check(len(r.targets) == 7 and len(r.targets[0].q) == 5, "joint vectors")
check(rdopt.length_bounds("Y") == (0.01, 0.5), "length bounds")
check(repr(p) == "<rdopt.Problem 'arm': 7 targets, 6 modules>", repr(p))
check(repr(r) == f"<rdopt.DesignResult P F O F O F: E_task {r.e_task!r}, E_design {r.e_design!r}>", repr(r))
try:
    rdopt.load_problem(os.path.join(ROOT, "problems", "README.md"))
    check(False, "a bad problem file raises")
except rdopt.ProblemError as e:
    check("README.md:" in str(e), "ProblemError names the file")
try:
    rdopt.evaluate(p, "P F X F O F", lengths)
    check(False, "a bad design raises")
except ValueError:
    pass

# Bad arguments raise ValueError with the value, as the CLI refuses them.
check(rdopt.hypervolume([(0.5, 5.0)], (6.0, 8.0)) == 5.5 * 3.0, "one point's hypervolume is its rectangle")
for what, call in [("a NaN point", lambda: rdopt.hypervolume([(float("nan"), 1.0)], (6.0, 8.0))),
                   ("0 IK starts", lambda: rdopt.evaluate(p, "P F O F O F", lengths, starts=0)),
                   ("-1 workers", lambda: rdopt.solve(p, method="blackbox", budget=10, workers=-1)),
                   ("257 workers", lambda: rdopt.solve(p, method="blackbox", budget=10, workers=257))]:
    try:
        call()
        check(False, f"{what} raises")
    except ValueError:
        pass

# The single design instance and the solver, against the CLI on the same seed and budget.
pts = rdopt.design(p, "F P S F F P", length_sum=0.441)
with tempfile.TemporaryDirectory() as d:
    out = os.path.join(d, "d.json")
    subprocess.run([RDOPT, "design", "--problem", ARM, "--modules", "F P S F F P", "--length-sum", "0.441",
                    "--json", out], check=True, stdout=subprocess.DEVNULL)
    cli = json.load(open(out))["designs"]
check(len(pts) == 1 and len(cli) == 1 and pts[0].e_task == cli[0]["e_task"],
      f"design at one length: module {[q.e_task for q in pts]} == CLI {[c['e_task'] for c in cli]}")
check(sum(pts[0].lengths) <= 0.441 + 1e-12, "design respects the length budget")
for bad in (0.3, -1.0, float("nan")):  # F P S F F P is at least 0.33 m long
    try:
        rdopt.design(p, "F P S F F P", length_sum=bad)
        check(False, f"design at length_sum {bad} raises")
    except ValueError as e:
        check("least length cost 0.3300" in str(e), f"design at length_sum {bad}: {e}")
whole = rdopt.design(p, "F P S F F P")
check(len(whole) >= 5 and all(a.e_design <= b.e_design for a, b in zip(whole, whole[1:])), "a front by length")
front = rdopt.solve(p, method="hybrid", budget=12, seed=3, workers=1)
with tempfile.TemporaryDirectory() as d:
    run = os.path.join(d, "h")
    subprocess.run([RDOPT, "solve", "--problem", ARM, "--structures", "12", "--seed", "3", "--workers", "2",
                    "--out", run], check=True, stdout=subprocess.DEVNULL)
    cli = json.load(open(os.path.join(run, "front.json")))
hv = rdopt.hypervolume([(d.e_task, d.e_design) for d in front], p.reference_point)
check(abs(hv - cli["hypervolume"]) < 1e-12 and len(front) == len(cli["designs"]),
      f"solve: module HV {hv} ({len(front)} designs) == CLI {cli['hypervolume']} ({len(cli['designs'])})")
try:
    rdopt.solve(p, method="annealing", time=1)
    check(False, "an unknown method raises")
except ValueError:
    pass

try:
    import optuna  # noqa: F401
except ImportError:
    print("SKIP: python3-optuna is not installed; the peer run is not checked")
    sys.exit(0)
with tempfile.TemporaryDirectory() as d:
    run = os.path.join(d, "peer")
    subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "bench", "optuna_peer.py"), "--problem", ARM,
                    "--trials", "150", "--seed", "1", "--out", run], check=True, stdout=subprocess.DEVNULL,
                   env=dict(os.environ))
    v = subprocess.run([RDOPT, "verify", os.path.join(run, "front.json"), "--problem", ARM], capture_output=True, text=True)
    check(v.returncode == 0, "rdopt verify accepts the peer's front: " + v.stdout + v.stderr)
    rows = open(os.path.join(run, "trials.csv")).read().splitlines()
    check(len(rows) == 151, "one trials.csv row per trial")
    hist = open(os.path.join(run, "history.csv")).read().splitlines()
    check(len(hist) == 4, "history every 50 trials")  # header + 3

# Bad input: one line, exit code 2, no run folder.
with tempfile.TemporaryDirectory() as d:
    for problem, trials, says in [(os.path.join(ROOT, "problems", "README.md"), "10", "README.md:"),
                                  (ARM, "-1", "must not be negative")]:
        r = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "bench", "optuna_peer.py"), "--problem", problem,
                            "--trials", trials, "--out", os.path.join(d, "bad")], capture_output=True, text=True)
        check(r.returncode == 2 and says in r.stderr and len(r.stderr.strip().splitlines()) == 1,
              f"bad input refused in one line: {r.returncode} {r.stderr!r}")
        check(not os.path.exists(os.path.join(d, "bad")), "nothing written for bad input")

# A peer run killed after a checkpoint resumes to what an uninterrupted run reaches.
with tempfile.TemporaryDirectory() as d:
    def peer(out, every, seed=2):
        return ["/usr/bin/python3", os.path.join(ROOT, "bench", "optuna_peer.py"), "--problem", ARM, "--trials",
                "200", "--seed", str(seed), "--out", os.path.join(d, out), "--checkpoint-every", str(every)]

    def kill_after_checkpoint(out):
        p = subprocess.Popen(peer(out, 50), stdout=subprocess.DEVNULL)
        while not os.path.exists(os.path.join(d, out, "checkpoint.pkl")) and p.poll() is None:
            time.sleep(0.02)
        p.kill()
        p.wait()
        check(not os.path.exists(os.path.join(d, out, "front.json")), "the run was killed before its end")
    subprocess.run(peer("straight", 0), check=True, stdout=subprocess.DEVNULL)
    kill_after_checkpoint("resumed")
    r = subprocess.run(peer("resumed", 50), capture_output=True, text=True)
    check(r.returncode == 0 and "resuming" in r.stderr, "the same command resumes: " + r.stderr)
    check(not os.path.exists(os.path.join(d, "resumed", "checkpoint.pkl")), "a finished run leaves no checkpoint")

    def cols(out, name, drop):  # a run file without its elapsed_s column
        rows = open(os.path.join(d, out, name)).read().splitlines()
        return [",".join(c for i, c in enumerate(row.split(",")) if i != drop(row)) for row in rows]
    last = lambda row: len(row.split(",")) - 1  # noqa: E731
    check(cols("straight", "trials.csv", last) == cols("resumed", "trials.csv", last), "same trials after resuming")
    check(cols("straight", "history.csv", lambda row: 0) == cols("resumed", "history.csv", lambda row: 0),
          "same hypervolume history after resuming")
    a, b = (json.load(open(os.path.join(d, x, "front.json"))) for x in ("straight", "resumed"))
    check(a["designs"] == b["designs"] and a["hypervolume"] == b["hypervolume"], "same front after resuming")
    # A checkpoint of another run is refused, not resumed.
    kill_after_checkpoint("other")
    r = subprocess.run(peer("other", 50, seed=3), capture_output=True, text=True)
    check(r.returncode == 2 and "checkpoint of another run" in r.stderr, "a foreign checkpoint: " + r.stderr)
print("OK")
