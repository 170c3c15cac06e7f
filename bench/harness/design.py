"""One structure's front by `rdopt design`, read from the result file it
writes (--json; docs/spec.md, "Result files"): its points and its solve's
figures, never its printed summary."""
import json
import os
import subprocess
import tempfile

from . import paths


def design(problem, modules, *options, rdopt=None):
    """`rdopt design --problem PROBLEM --modules MODULES OPTIONS...` as
    {"designs": [result-file designs], "solve": {points, nlp_solves,
    nlp_iterations, nlp_time_s, sparse_solves, sparse_iterations,
    sparse_time_s, ik_time_s, wall_time_s, timed_out}}. Raises
    subprocess.CalledProcessError (with rdopt's output) if it fails."""
    with tempfile.TemporaryDirectory() as tmp:
        out = os.path.join(tmp, "design.json")
        subprocess.run([rdopt or paths.RDOPT, "design", "--problem", problem, "--modules", modules, *options,
                        "--json", out], capture_output=True, text=True, check=True)
        with open(out) as f:
            result = json.load(f)
    return {"designs": result["designs"], "solve": result["solve"]}
