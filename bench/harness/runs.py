"""Benchmark runs: one folder per (task, method, budget, seed), named
TASK-METHOD-BUDGET-SEED with BUDGET like 600s or 70000t. A run is made in
runs/compare/ (large, not committed) and its history kept, thinned, in
bench/runs/ (committed: runs/ does not outlive its machine) with kept.json,
which says where, when and by which build it ran. A kept run is never run
again; reports read bench/runs/ alone."""
import csv
import datetime
import fcntl
import hashlib
import json
import os
import platform
import re
import shutil
import sqlite3
import subprocess
import sys

from . import paths


def history(run):
    """[(elapsed_s, hypervolume, trials)] of a run's history.csv."""
    with open(os.path.join(run, "history.csv")) as f:
        return [(float(r["elapsed_s"]), float(r["hypervolume"]), int(r["trials"])) for r in csv.DictReader(f)]


def complete(out):
    """A finished run, or a kept one. A running or interrupted `rdopt solve` already
    has a front.json snapshot (rewritten every 10 s): its run.sqlite says whether it
    finished. The Optuna peer writes front.json last, once."""
    if os.path.exists(os.path.join(out, "kept.json")) and os.path.exists(os.path.join(out, "history.csv")):
        return True
    if not (os.path.exists(os.path.join(out, "history.csv")) and os.path.exists(os.path.join(out, "front.json"))):
        return False
    db = os.path.join(out, "run.sqlite")
    if not os.path.exists(db):
        return True
    try:
        con = sqlite3.connect(f"file:{db}?mode=ro", uri=True)
        try:
            row = con.execute("SELECT value FROM meta WHERE key = 'complete'").fetchone()
        finally:
            con.close()
    except sqlite3.Error:
        return False
    return row is not None and row[0] == "1"


def set_aside(out):
    """An unfinished run folder (killed harness, Ctrl-C) is moved to OUT.interrupted
    (replacing an older one) so the run starts again from scratch: a resumed run's
    times would not be a clean run's."""
    if not os.path.exists(out):
        return None
    aside = out + ".interrupted"
    shutil.rmtree(aside, ignore_errors=True)
    os.replace(out, aside)
    print(f"bench: {os.path.relpath(out, paths.ROOT)} is an unfinished run; moved to "
          f"{os.path.relpath(aside, paths.ROOT)}, running it again", file=sys.stderr, flush=True)
    return aside


def thin(rows, col):
    """A history's rows the harness can tell apart: the first, each that raises the
    hypervolume (rows[i][col]), the last. hv_by, time_to, the first and the last elapsed
    time (all the harness reads) and the step plot are the same as on all rows."""
    kept, best = [], None
    for i, r in enumerate(rows):
        hv = float(r[col])
        if i == 0 or i == len(rows) - 1 or hv > best:
            kept.append(r)
        best = hv if best is None else max(best, hv)
    return kept


def machine():
    return f"{platform.node()} ({os.cpu_count()} cores, {platform.processor() or platform.machine()})"


def source_commit():
    """The commit of the source tree; with uncommitted changes, '+changes-' and
    the first 8 hex digits of their diff's SHA-256 (runs of one tree are reused,
    so two different sets of changes must not share a name)."""
    try:
        rev = subprocess.run(["git", "-C", paths.ROOT, "rev-parse", "--short", "HEAD"], capture_output=True,
                             text=True, check=True).stdout.strip()
        diff = subprocess.run(["git", "-C", paths.ROOT, "diff", "HEAD"], capture_output=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        return "unknown"
    return rev + ("+changes-" + hashlib.sha256(diff).hexdigest()[:8] if diff else "")


def build_commit(binary):
    """The commit an rdopt binary was built from (its --version says), else the
    source tree's (a binary built before --version named it)."""
    try:
        version = subprocess.run([binary, "--version"], capture_output=True, text=True, check=True).stdout
    except (OSError, subprocess.CalledProcessError):
        version = ""
    found = re.search(r"\(commit ([^)]+)\)", version)
    return found.group(1) if found else source_commit()


def keep(out, archive):
    """Keeps a finished run's history (thinned) in archive/<run>/ with kept.json (where,
    when and by which build it ran: the run's provenance.json), unless it is kept
    already. Returns the kept folder."""
    name = os.path.basename(os.path.normpath(out))
    dest = os.path.join(archive, name)
    if os.path.exists(os.path.join(dest, "kept.json")):
        return dest
    with open(os.path.join(out, "history.csv")) as f:
        rows = list(csv.reader(f))
    header, rows = rows[0], rows[1:]
    kept = thin(rows, header.index("hypervolume"))
    front = os.path.join(out, "front.json")
    info = {"run": name, "history_rows": len(rows), "rows_kept": len(kept),
            "final": dict(zip(header, kept[-1])) if kept else None,
            "finished": datetime.datetime.fromtimestamp(os.path.getmtime(front)).isoformat(timespec="seconds")
            if os.path.exists(front) else None,
            "kept_on": machine(), "kept_by": "bench/compare"}
    provenance = os.path.join(out, "provenance.json")
    if os.path.exists(provenance):
        with open(provenance) as f:
            info["provenance"] = json.load(f)
    tmp = dest + ".tmp"
    shutil.rmtree(tmp, ignore_errors=True)
    os.makedirs(tmp)
    with open(os.path.join(tmp, "history.csv"), "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(header)
        w.writerows(kept)
    with open(os.path.join(tmp, "kept.json"), "w") as f:
        json.dump(info, f, indent=1)
        f.write("\n")
    shutil.rmtree(dest, ignore_errors=True)
    os.replace(tmp, dest)
    return dest


def keep_all(runs_dir, archive):
    """Keeps every finished run of runs_dir; returns their names."""
    names = []
    for name in sorted(os.listdir(runs_dir)) if os.path.isdir(runs_dir) else []:
        d = os.path.join(runs_dir, name)
        if os.path.isdir(d) and not name.endswith(".interrupted") and complete(d):
            keep(d, archive)
            names.append(name)
    return names


def lock_runs(runs_dir):
    """One harness at a time on a runs folder: two would time their runs against each
    other and could start the same run twice. Returns the held lock file."""
    os.makedirs(runs_dir, exist_ok=True)
    f = open(os.path.join(runs_dir, ".lock"), "w")
    try:
        fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
    except BlockingIOError:
        f.close()
        rel = os.path.relpath(runs_dir, paths.ROOT)
        print(f"bench/compare: error: another bench/compare is running on {rel} (it holds {rel}/.lock)",
              file=sys.stderr)
        sys.exit(2)
    return f


def longest_run(method, task, seed, budget_s, runs, archive=None):
    """The longest finished wall-budget run of at least budget_s, as (dir, seconds), or None;
    in runs (kept as it is used) or else kept in archive (None: runs only).

    A run's history up to any time is what a shorter run would have reached (no
    method schedules by its budget: the hybrid only caps the last structure's
    solve at the deadline), so a 600-s run serves the 10-s and 60-s columns."""
    best = None
    prefix = f"{task}-{method}-"
    for d in [os.path.join(paths.ROOT, runs)] + ([archive] if archive else []):
        for name in sorted(os.listdir(d)) if os.path.isdir(d) else []:
            if not (name.startswith(prefix) and name.endswith(f"s-{seed}")):
                continue
            try:
                secs = float(name[len(prefix):-len(f"s-{seed}")])
            except ValueError:
                continue
            if secs >= budget_s and complete(os.path.join(d, name)) and (best is None or secs > best[1]):
                best = (os.path.join(d, name), secs)
    if best and archive and os.path.dirname(best[0]) != os.path.normpath(archive):
        best = (keep(best[0], archive), best[1])
    return best


def command(method, task, seed, out, budget_s=None, trials=None):
    """The command of a run, and the environment it needs (None: this one's)."""
    budget = ["--time", str(budget_s)] if budget_s else ["--trials", str(trials)]
    if method == "optuna":
        return ([paths.PYTHON, paths.PEER, "--problem", paths.problem_file(task), "--seed", str(seed), "--out", out]
                + budget, dict(os.environ, PYTHONPATH=os.path.join(paths.ROOT, "build", "python")))
    return ([paths.RDOPT, "solve", "--method", method, "--problem", paths.problem_file(task), "--seed", str(seed),
             "--workers", "2", "--out", out] + budget, None)


def run(method, task, seed, budget_s=None, trials=None, runs="runs/compare", archive=None, start=True):
    """A finished run's folder: kept in archive (keeping it from runs first if it
    finished there), else run now into runs (and kept); start=False: None instead
    of running it. Without an archive, the folder in runs."""
    tag = f"{budget_s:g}s" if budget_s else f"{trials}t"
    name = f"{task}-{method}-{tag}-{seed}"
    out = os.path.join(paths.ROOT, runs, name)
    if archive and complete(os.path.join(archive, name)):
        return os.path.join(archive, name)
    if complete(out):
        return keep(out, archive) if archive else out
    if not start:
        return None
    set_aside(out)
    cmd, env = command(method, task, seed, out, budget_s, trials)
    print("+", " ".join(cmd), file=sys.stderr, flush=True)
    source = source_commit() if method == "optuna" else build_commit(cmd[0])
    provenance = {"command": cmd, "source": source, "machine": machine(),
                  "started": datetime.datetime.now().isoformat(timespec="seconds")}
    subprocess.run(cmd, check=True, stdout=subprocess.DEVNULL, env=env)
    with open(os.path.join(out, "provenance.json"), "w") as f:
        json.dump(provenance, f, indent=1)
    big = os.path.join(out, "trials.csv")
    if method != "hybrid" and os.path.exists(big) and os.path.getsize(big) > 50e6:
        os.remove(big)  # millions of rows; history.csv is what is compared
    return keep(out, archive) if archive else out


def reference_hv(task):
    path = paths.reference_file(task)
    if not os.path.exists(path):
        return None
    if path.endswith((".csv", ".csv.gz")):
        sys.path.insert(0, os.path.join(paths.ROOT, "bench"))
        from best_known import csv_front_hypervolume
        return csv_front_hypervolume(path, paths.problem_file(task))
    with paths.open_text(path) as f:
        return json.load(f)["hypervolume"]
