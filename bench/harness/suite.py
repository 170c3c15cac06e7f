"""The benchmark suite's table (bench/suite/): for every task, the hybrid's and
the black box's hypervolume at 1, 2, 5, 10 and 60 s as a share of the task's
reference front, and the time to 99 % and 99.9 % of it; medians over seeds,
the worst task first. Runs are made where missing (60-s wall budgets, 2
workers, into runs/suite/) and reused when present: a run's history up to
any time is what a shorter run would have reached (runs.longest_run).
With --archive DIR every run used is kept there as well (its thinned history,
runs.keep), so a table can be made over sessions whose runs/ is lost."""
import os
import statistics
import sys

from . import paths, runs, stats

BUDGETS = [1, 2, 5, 10, 60]
TARGETS = [0.99, 0.999]
SEEDS = [1, 2, 3, 4, 5]
HORIZON = 60  # the runs' wall budget, s


def budgets(horizon):
    """The table's times: BUDGETS, and the horizon where it lies beyond them (a 600-s run's 600 s)."""
    return BUDGETS + ([horizon] if horizon > BUDGETS[-1] else [])


def targets_of(task):
    with open(paths.problem_file(task)) as f:
        text = f.read()
    if "targets_csv:" in text:
        return None
    count, in_targets = 0, False
    for line in text.splitlines():
        if line and not line[0].isspace() and not line.startswith("#"):
            in_targets = line.startswith("targets:")  # a top-level key: the targets' list or another (obstacles)
        elif in_targets and line.lstrip().startswith("- "):
            count += 1
    return count


def measure(task, method, seeds, horizon, runs_dir, start, archive=None):
    """[(seed, history)] of a method's finished runs on a task (made first where missing, if start),
    from runs_dir or the archive (None: runs_dir only), each kept in the archive."""
    out = []
    for seed in seeds:
        longer = runs.longest_run(method, task, seed, horizon, runs_dir, archive)
        d = longer[0] if longer else runs.run(method, task, seed, budget_s=horizon, runs=runs_dir, archive=archive,
                                               start=start)
        if d:
            out.append((seed, runs.history(d)))
    return out


def median_share(histories, t, ref):
    vals = [stats.hv_by(h, t) / ref for _, h in histories]
    return statistics.median(vals) if vals else None


def median_time(histories, share, ref, horizon):
    """Median time to `share` of the reference; seeds that never got there count as beyond the horizon."""
    ts = [stats.time_to(h, share * ref) for _, h in histories]
    ts = [t if t is not None else float("inf") for t in ts]
    if not ts:
        return None
    return statistics.median(ts)


def fmt_share(v):
    return "-" if v is None else f"{100 * v:.3f}"


def fmt_time(t, horizon):
    if t is None:
        return "-"
    return f"> {horizon:g}" if t == float("inf") else f"{t:.1f}"


def table(rows, horizon):
    times = budgets(horizon)
    head = ("| task | targets | method | " + " | ".join(f"{b:g} s" for b in times) + " | " +
            " | ".join(f"to {100 * s:g} %" for s in TARGETS) + " |")
    lines = [head, "|" + "---|" * (3 + len(times) + len(TARGETS))]
    # Worst task first: by the hybrid's median share at 10 s (or the horizon, if shorter).
    key = max(b for b in BUDGETS if b <= max(min(horizon, 10), BUDGETS[0]))
    order = sorted(rows, key=lambda task: rows[task].get("hybrid", {}).get(key) or 0.0)
    for task in order:
        for method, r in rows[task].items():
            cells = [fmt_share(r.get(b)) for b in times] + [fmt_time(r.get(s), horizon) for s in TARGETS]
            lines.append(f"| {task} | {r['targets'] if r['targets'] is not None else '-'} | {method} | " +
                         " | ".join(cells) + " |")
    methods = sorted({m for r in rows.values() for m in r})
    for method in methods:
        for agg, name in ((statistics.median, "median"), (min, "worst")):
            cells = []
            for b in times:
                vals = [rows[t][method][b] for t in rows if method in rows[t] and rows[t][method].get(b) is not None]
                cells.append(fmt_share(agg(vals)) if vals else "-")
            for s in TARGETS:
                vals = [rows[t][method][s] for t in rows if method in rows[t] and rows[t][method].get(s) is not None]
                pick = statistics.median if agg is statistics.median else max
                cells.append(fmt_time(pick(vals), horizon) if vals else "-")
            lines.append(f"| **{name} of {len(rows)} tasks** | | {method} | " + " | ".join(cells) + " |")
    return "\n".join(lines) + "\n"


# The goals for the hybrid (bench/suite/README.md): a share of the
# reference by a time, and the time to 99 %.
SHARE_GOALS = [(10, 0.999), (60, 0.9999)]
TIME_GOAL = (0.99, 2.0)


def goal_lines(rows, method="hybrid"):
    """Per goal, the tasks whose median misses it and by how much, worst first."""
    lines = []
    have = {t: r[method] for t, r in rows.items() if method in r}
    for b, share in SHARE_GOALS:
        vals = {t: r[b] for t, r in have.items() if r.get(b) is not None}
        if not vals:
            continue
        miss = sorted((v, t) for t, v in vals.items() if v < share)
        text = ", ".join(f"{t} {100 * v:.4f} % ({100 * (share - v):.4f} points short)" for v, t in miss)
        lines.append(f"- {method}, >= {100 * share:g} % at {b:g} s: met on {len(vals) - len(miss)} of {len(vals)} "
                     f"tasks" + (f"; missed on {text}" if miss else "") + ".")
    share, limit = TIME_GOAL
    vals = {t: r[share] for t, r in have.items() if r.get(share) is not None}
    if vals:
        miss = sorted(((v, t) for t, v in vals.items() if v > limit), reverse=True)
        text = ", ".join(f"{t} {v:.2f} s" if v != float("inf") else f"{t} not reached" for v, t in miss)
        lines.append(f"- {method}, time to {100 * share:g} % <= {limit:g} s: met on {len(vals) - len(miss)} of "
                     f"{len(vals)} tasks" + (f"; missed on {text}" if miss else "") + ".")
    return lines


def tabulate(tasks, methods, seeds, horizon, runs_dir, start, archive):
    """({task: {method: {time or share: median}}}, tasks without a reference front)."""
    rows, unreferenced = {}, []
    for task in tasks:
        ref = runs.reference_hv(task)
        if not ref:
            unreferenced.append(task)
            continue
        rows[task] = {}
        for method in methods:
            hs = measure(task, method, seeds, horizon, runs_dir, start, archive)
            if not hs:
                continue
            r = {"targets": targets_of(task)}
            for b in budgets(horizon):
                r[b] = median_share(hs, b, ref) if b <= horizon else None
            for s in TARGETS:
                r[s] = median_time(hs, s, ref, horizon)
            rows[task][method] = r
        print(task, rows[task], file=sys.stderr, flush=True)
    return rows, unreferenced


def text(rows, unreferenced, seeds, horizon):
    """The table with its caption and, for the hybrid, which goals it misses where."""
    out = (f"Median of seeds {' '.join(map(str, seeds))} ({horizon:g}-s runs, --workers 2), % of each task's "
           f"reference hypervolume at each time; the time (s) to 99 % and 99.9 % of it ('> {horizon:g}': the median "
           "seed never got there). Worst task (by the hybrid at 10 s) first.\n\n" + table(rows, horizon))
    goals = goal_lines(rows)
    if goals:
        out += "\nThe goals (bench/suite/README.md), on the medians above:\n\n" + "\n".join(goals) + "\n"
    if unreferenced:
        out += f"\nNo reference front yet (not in the table): {', '.join(unreferenced)}.\n"
    return out


def main(argv=None):
    import argparse
    ap = argparse.ArgumentParser(prog="bench/suite/run", description=__doc__.split("\n\n")[0])
    ap.add_argument("--tasks", nargs="+", help="default: the whole suite (paths.suite_tasks())")
    ap.add_argument("--methods", nargs="+", default=["hybrid", "blackbox"])
    ap.add_argument("--seeds", type=int, nargs="+", default=SEEDS)
    ap.add_argument("--horizon", type=float, default=HORIZON, help=f"the runs' wall budget, s (default {HORIZON})")
    ap.add_argument("--rdopt", default=paths.RDOPT, help="the binary (default: build/cli/rdopt)")
    ap.add_argument("--runs", default="runs/suite", help="run folders, relative to the repository (default runs/suite)")
    ap.add_argument("--no-run", action="store_true", help="tabulate the finished runs only")
    ap.add_argument("--archive", help="keep every run used here too, and use the runs kept here (e.g. bench/suite/runs)")
    ap.add_argument("--out", help="write the table here as well (e.g. bench/suite/RESULTS.md)")
    a = ap.parse_args(argv)
    paths.RDOPT = a.rdopt
    archive = os.path.join(paths.ROOT, a.archive) if a.archive else None
    rows, unreferenced = tabulate(a.tasks or paths.suite_tasks(), a.methods, a.seeds, a.horizon, a.runs,
                                  not a.no_run, archive)
    out = text(rows, unreferenced, a.seeds, a.horizon)
    print(out)
    if a.out:
        with open(a.out, "w") as f:
            f.write(out)
    return 0
