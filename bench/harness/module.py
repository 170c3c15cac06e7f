"""rdopt's Python module: bench computes hypervolumes and reads problem files
with the library's own code, not with copies of it. The one on PYTHONPATH if
there is one, else this checkout's build (build/python; RDOPT_BUILD names
another build folder)."""
import os
import sys

CHECKOUT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def rdopt():
    """The module, imported on first use."""
    try:
        import rdopt as module
        return module
    except ImportError:
        pass
    where = os.path.join(os.environ.get("RDOPT_BUILD", os.path.join(CHECKOUT, "build")), "python")
    sys.path.insert(0, where)
    try:
        import rdopt as module
    except ImportError as e:
        sys.exit(f"bench: rdopt's Python module is neither on PYTHONPATH nor in {where} ({e}); "
                 "build it (scripts/bootstrap.sh)")
    return module
