"""Where things are. Module attributes, read at call time (tests point them
elsewhere)."""
import os

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RDOPT = os.path.join(ROOT, "build", "cli", "rdopt")
PEER = os.path.join(ROOT, "bench", "optuna_peer.py")
ARCHIVE = os.path.join(ROOT, "bench", "runs")
PYTHON = "/usr/bin/python3"  # Debian's: it sees python3-optuna
METHODS = ["hybrid", "blackbox", "optuna"]


def problem_file(task):
    return os.path.join(ROOT, "problems", task + ".yaml")


def paper_catalog(task):
    """Whether the task's problem file uses the paper's six module types (no
    `catalog:` of its own): the Optuna peer samples those only. A task without
    a problem file here (the harness's tests) counts as the paper's."""
    if not os.path.exists(problem_file(task)):
        return True
    with open(problem_file(task)) as f:
        return not any(line.startswith("catalog:") for line in f)


def reference_file(task):
    """The task's reference front: a result file (<task>.json), or for a large
    task a CSV of its points (<task>.csv, bench/merge_fronts.py)."""
    base = os.path.join(ROOT, "bench", "reference", task)
    return base + ".csv" if os.path.exists(base + ".csv") and not os.path.exists(base + ".json") else base + ".json"
