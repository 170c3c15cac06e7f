"""What a run's history says, and medians over seeds that are honest about
the seeds that never got there (their time lies beyond their run's length:
the median is then bracketed)."""
import statistics
import sys

from . import paths


def hv_by(h, t):
    best = 0.0
    for e, hv, _ in h:
        if e <= t:
            best = max(best, hv)
    return best


def time_to(h, target):
    for e, hv, _ in h:
        if hv >= target:
            return e
    return None


def fmt(vals, ref, digits=2, of=None):
    """Median (min-max); 'of' = how many seeds the row has, when vals covers fewer."""
    vals = [v for v in vals if v is not None]
    if not vals:
        return "-"
    if ref:
        vals = [100 * v / ref for v in vals]
        unit, d = " %", digits
    else:
        unit, d = "", 4
    med = f"{statistics.median(vals):.{d}f}{unit}"
    s = f"{med} (1 seed)" if len(vals) == 1 else f"{med} ({min(vals):.{d}f}-{max(vals):.{d}f})"
    if of and len(vals) < of and len(vals) > 1:
        s += f" ({len(vals)} seeds)"
    return s


def run_lengths(secs_by_seed):
    """'runs of 60 s' or 'runs of 600 s (seed 1), 60 s (seeds 2 3 4 5)'."""
    by = {}
    for seed, secs in secs_by_seed:
        by.setdefault(secs, []).append(seed)
    if len(by) == 1:
        return f"runs of {next(iter(by)):g} s"
    return "runs of " + ", ".join(f"{secs:g} s (seed{'s' if len(ss) > 1 else ''} {' '.join(map(str, ss))})"
                                  for secs, ss in sorted(by.items(), reverse=True))


def parse_trial_seeds(specs):
    """--trial-seeds-for: ['optuna=1', 'optuna:leg=1,2,3'] -> {('optuna', None): [1],
    ('optuna', 'leg'): [1, 2, 3]}; a malformed one is an error (exit 2)."""
    out = {}
    for spec in specs:
        key, sep, vals = spec.partition("=")
        method, _, task = key.partition(":")
        try:
            seeds = [int(x) for x in vals.split(",")]
        except ValueError:
            seeds = []
        if not sep or method not in paths.METHODS or not seeds or any(x < 1 for x in seeds):
            print(f"bench/compare: error: --trial-seeds-for {spec!r}: expected METHOD[:TASK]=S,S with METHOD one of "
                  f"{', '.join(paths.METHODS)} and seeds >= 1", file=sys.stderr)
            sys.exit(2)
        out[(method, task or None)] = seeds
    return out


def trial_seeds(table, method, task, default):
    """The seeds of a method's trial-budget runs on a task: per task, else per method, else default."""
    return table.get((method, task), table.get((method, None), default))


def early_ends(runs, slack=0.95):
    """Which runs stopped on their own well before their wall budget (the hybrid does
    when breeding finds no unsolved structure left): runs = [(seed, budget_s, history)];
    '' or ' (ended on their own: seed 1 after 518 s, seed 3 after 107 s)'. Their HV at a later budget
    is what they ended with: nothing would have changed by then."""
    ends = [(seed, h[-1][0]) for seed, secs, h in runs if h and h[-1][0] < slack * secs]
    if not ends:
        return ""
    return " (ended on their own: " + ", ".join(f"seed {seed} after {e:.0f} s" for seed, e in ends) + ")"


def bracketed_median(reach, lengths):
    """(lo, hi) of the median over seeds of a time to a target, None = the seed's run
    (lengths[i] s) never got there: lo counts it at its run length, hi at infinity."""
    def median(vals):
        vals = sorted(vals)
        mid = vals[(len(vals) - 1) // 2: len(vals) // 2 + 1]
        return float("inf") if float("inf") in mid else statistics.mean(mid)
    return (median(t if t is not None else x for t, x in zip(reach, lengths)),
            median(t if t is not None else float("inf") for t in reach))


def fmt_time(ts, horizon, lengths=None):
    """Median time to a target over seeds; a seed that never got there lies beyond its
    run's length (lengths, default: all runs of horizon s)."""
    n = len(ts)
    lengths = lengths or [horizon] * n
    reached = [t for t in ts if t is not None]
    short = min(x for t, x in zip(ts, lengths) if t is None) if len(reached) < n else None
    within = f"{horizon:g} s" if short is None or short == horizon else f"runs of {short:g}-{horizon:g} s"
    if not reached:
        return f"not reached in {within}"
    lo, hi = bracketed_median(ts, lengths)
    listed = f"{len(reached)} of {n} seeds: " + ", ".join(f"{t:.1f} s" for t in sorted(reached))
    if hi == float("inf"):
        if lo >= horizon:
            return f"median not reached in {within} ({listed})"
        return f"median beyond {lo:.1f} s, not reached in {within} ({listed})"
    s = f"{lo:.1f} s" if lo == hi else f"median between {lo:.1f} and {hi:.1f} s"
    if len(reached) < n:
        s += f" ({n - len(reached)} of {n} not reached in {within})"
    return s


def times(r):
    """A ratio as 'N x', one decimal below 10 (1.2x, not 1x)."""
    return f"{r:.1f}x" if r < 10 else f"{r:.0f}x"


def hybrid_reach(reach, lengths, bb_t):
    """How the hybrid's time to the black box's trial-budget HV compares: (text, median
    time or None). reach: per seed the time, None if its run (lengths[i] s) never got
    there; the median is bracketed (bracketed_median) and its upper end is quoted."""
    n, got = len(reach), [t for t in reach if t is not None]
    horizon = max(lengths)
    # A run may end after its budget (its first generation outlasts a tiny one).
    within = "within" if all(t <= x for t, x in zip(reach, lengths) if t is not None) else "in runs of"
    if not got:
        return f"none of {n} seeds within {horizon:g} s.", None
    lo, t = bracketed_median(reach, lengths)
    if t == float("inf"):
        return f"a median beyond {lo:.2f} s ({len(got)} of {n} seeds got there {within} {horizon:g} s).", None
    ratio = (f"{times(bb_t / t)} less than the black box" if t <= bb_t else
             f"the black box gets there sooner ({t / bb_t:.1f}x the black box's time)")
    median = "median" if lo == t else f"median at most; at least {lo:.2f} s"
    return (f"{t:.2f} s ({median}; {len(got)} of {n} seeds {within} {horizon:g} s): {ratio}, "
            f"{18000 / t:.0f}x less than the paper."), t


def ten_x_verdict(reach, run_lengths_s, hybrid_s):
    """The black box's time to the hybrid's HV against the >= 10x bar.

    reach: per seed the time the black box got there, None if its run (of
    run_lengths_s) never did - then the true time is somewhere beyond the run
    length, and the median over seeds is only bracketed (bracketed_median).
    Returns (per-seed text, verdict text, "met" / "not met" / "not decided ...")."""
    per_seed = ", ".join(f"{t:.0f} s" if t is not None else f"not in {x:g} s" for t, x in zip(reach, run_lengths_s))
    lo, hi = bracketed_median(reach, run_lengths_s)
    bar = 10 * hybrid_s
    if lo == hi:
        verdict = f"median {lo:.0f} s = {lo / hybrid_s:.1f}x the hybrid's {hybrid_s:g} s"
    elif hi == float("inf"):
        verdict = f"median beyond {lo:g} s (> {lo / hybrid_s:.0f}x the hybrid's {hybrid_s:g} s)"
    else:
        verdict = (f"median between {lo:.0f} and {hi:.0f} s ({lo / hybrid_s:.1f}-{hi / hybrid_s:.1f}x "
                   f"the hybrid's {hybrid_s:g} s)")
    met = "met" if lo >= bar else "not met" if hi < bar else "not decided by these runs (too short)"
    return per_seed, verdict, met
