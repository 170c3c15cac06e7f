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


def reference_file(task):
    return os.path.join(ROOT, "bench", "reference", task + ".json")
