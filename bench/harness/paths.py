"""Where things are. Module attributes, read at call time (tests point them
elsewhere)."""
import gzip
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RDOPT = os.path.join(ROOT, "build", "cli", "rdopt")
PEER = os.path.join(ROOT, "bench", "optuna_peer.py")
ARCHIVE = os.path.join(ROOT, "bench", "runs")
PYTHON = "/usr/bin/python3"  # Debian's: it sees python3-optuna
METHODS = ["hybrid", "blackbox", "optuna"]


def problem_file(task):
    """problems/<task>.yaml, or the benchmark suite's bench/suite/tasks/<task>.yaml."""
    shipped = os.path.join(ROOT, "problems", task + ".yaml")
    suite = os.path.join(ROOT, "bench", "suite", "tasks", task + ".yaml")
    return suite if not os.path.exists(shipped) and os.path.exists(suite) else shipped


def paper_catalog(task):
    """Whether the task's problem file uses the paper's six module types (no
    `catalog:` of its own): the Optuna peer samples those only. A task without
    a problem file here (the harness's tests) counts as the paper's."""
    if not os.path.exists(problem_file(task)):
        return True
    with open(problem_file(task)) as f:
        return not any(line.startswith("catalog:") for line in f)


def reference_file(task):
    """The task's reference front: a result file (bench/reference/<task>.json.gz), or
    a CSV of its points (<task>.csv.gz there or in bench/suite/reference/,
    bench/merge_fronts.py); uncompressed forms are read as well."""
    base = os.path.join(ROOT, "bench", "reference", task)
    suite = os.path.join(ROOT, "bench", "suite", "reference", task)
    for path in (base + ".json.gz", base + ".json", base + ".csv.gz", base + ".csv", suite + ".csv.gz", suite + ".csv"):
        if os.path.exists(path):
            return path
    return base + ".json.gz"


def open_text(path):
    """A text file for reading, gunzipped if its name ends in .gz."""
    return gzip.open(path, "rt", newline="") if path.endswith(".gz") else open(path, newline="")


# Shipped tasks of problems/ in the suite besides the paper's: the two with
# payloads and actuator limits (their references are bench/reference/'s).
LOAD_TASKS = ["servo-pick-load", "shelf-load"]
# The workcell tasks (obstacles and self-collision; wall-bin with loads too).
# A task without a reference front yet is listed under the table, not in it.
WORKCELL_TASKS = ["bookshelf", "wall-bin", "machine-tend"]


def suite_tasks():
    """The benchmark suite: the paper's three tasks, the load and workcell tasks, then bench/suite/tasks/ by name."""
    folder = os.path.join(ROOT, "bench", "suite", "tasks")
    names = sorted(f[:-5] for f in os.listdir(folder) if f.endswith(".yaml")) if os.path.isdir(folder) else []
    return ["arm", "leg", "wide"] + LOAD_TASKS + WORKCELL_TASKS + names
