"""BENCHMARKS.md: per task, each method's hypervolume at wall budgets and at
its trial budget, the times to 95 % / 99 % of the reference front, and the
ratios the issues ask for, all computed from the kept runs of bench/runs/
(runs that are missing are made first, unless --no-run); where and by which
build every run ran comes from its kept.json, not from prose."""
import datetime
import json
import os
import statistics
import sys
from dataclasses import dataclass, field

from . import paths, runs, stats, suite


@dataclass
class Settings:
    tasks: list
    methods: list
    seeds: list
    peer_seeds: list
    bb_seeds: list
    budgets: list
    trials: int = 70000
    peer_trials: int = 70000
    quick: bool = False
    no_run: bool = False
    horizon_for: dict = field(default_factory=dict)
    trial_seeds_for: dict = field(default_factory=dict)
    runs_dir: str = "runs/compare"
    archive: str = None  # None: runs_dir only (quick runs are for checking, not kept)
    out: str = ""
    note: str = ""
    cmdline: str = "bench/compare"
    suite: bool = False  # append the benchmark suite's table, from its kept runs (bench/suite/runs)

    def seeds_of(self, method):
        return {"optuna": self.peer_seeds, "blackbox": self.bb_seeds}.get(method, self.seeds)

    def trials_of(self, method):
        return self.peer_trials if method == "optuna" else self.trials


@dataclass
class MethodRuns:
    """One method's runs on a task: wall-budget runs (history, run length) per seed
    and trial-budget runs."""
    method: str
    trials: int = 0                                # the trial budget of `trial`
    wall: list = field(default_factory=list)       # [(seed, history, seconds, dir)]
    trial: list = field(default_factory=list)      # [(seed, history, dir)]
    missing: list = field(default_factory=list)    # "method 60 s seed 1", ...


def collect(s, method, task):
    m = MethodRuns(method, s.trials_of(method))
    horizon = s.horizon_for.get(method, s.budgets[-1])
    for seed in s.seeds_of(method):
        longer = runs.longest_run(method, task, seed, horizon, s.runs_dir, s.archive)
        d, secs = longer if longer else (runs.run(method, task, seed, budget_s=horizon, runs=s.runs_dir,
                                                  archive=s.archive, start=not s.no_run), horizon)
        if d is None:
            m.missing.append(f"{method} {horizon:g} s seed {seed}")
        else:
            m.wall.append((seed, runs.history(d), secs, d))
    if method in ("blackbox", "optuna") and not s.quick:
        n = s.trials_of(method)
        for seed in stats.trial_seeds(s.trial_seeds_for, method, task, s.seeds_of(method)):
            d = runs.run(method, task, seed, trials=n, runs=s.runs_dir, archive=s.archive, start=not s.no_run)
            if d is None:
                m.missing.append(f"{method} {n:,} trials seed {seed}")
            else:
                m.trial.append((seed, runs.history(d), d))
    return m


def row(s, m, ref):
    """The table row of one method."""
    if m.wall:
        longest = max(secs for _, _, secs, _ in m.wall)
        cells = [stats.fmt([stats.hv_by(h, b) for _, h, secs, _ in m.wall if secs >= b], ref, of=len(m.wall))
                 if b <= longest else "-" for b in s.budgets]
    else:  # --no-run and none of its wall-budget runs at hand
        cells = ["no finished runs"] + ["-"] * (len(s.budgets) - 1)
    if not s.quick:
        if m.trial:
            hs = [h for _, h, _ in m.trial]
            cells.append(f"{m.trials:,} trials: " + stats.fmt([h[-1][1] for h in hs], ref) +
                         f", {statistics.median(h[-1][0] for h in hs):.1f} s")
        else:
            cells.append("-")
    if ref and m.wall:
        longest = max(secs for _, _, secs, _ in m.wall)
        lengths = [secs for _, _, secs, _ in m.wall]
        for share in (0.95, 0.99):
            cells.append(stats.fmt_time([stats.time_to(h, share * ref) for _, h, _, _ in m.wall], longest, lengths))
    elif ref:
        cells += ["-", "-"]
    return f"| {m.method} | " + " | ".join(cells) + " |"


def seeds_line(all_runs):
    parts = []
    for m in all_runs:
        if not (m.wall or m.trial):
            continue
        text = m.method
        if m.wall:
            lengths = [(seed, secs) for seed, _, secs, _ in m.wall]
            text += f" seeds {' '.join(str(seed) for seed, _ in lengths)}, " + stats.run_lengths(lengths)
            text += stats.early_ends([(seed, secs, h) for seed, h, secs, _ in m.wall])
        if m.trial:
            seeds = [seed for seed, _, _ in m.trial]
            text += f", {m.trials:,}-trial runs of seed{'s' if len(seeds) > 1 else ''} " + " ".join(map(str, seeds))
        parts.append(text)
    return "Seeds and run lengths: " + "; ".join(parts) + "."


def scale_lines(by, ref):
    """The hybrid against the black box's trial-budget front and against the paper."""
    bb, hy = by.get("blackbox"), by.get("hybrid")
    lines = []
    if bb and bb.trial and hy and hy.wall:
        n = bb.trials
        bb_hv = statistics.median(h[-1][1] for _, h, _ in bb.trial)
        bb_t = statistics.median(h[-1][0] for _, h, _ in bb.trial)
        reach = [stats.time_to(h, bb_hv) for _, h, _, _ in hy.wall]
        text, t_hybrid = stats.hybrid_reach(reach, [secs for _, _, secs, _ in hy.wall], bb_t)
        lines.append(f"Scale: the paper ran ~70,000 trials in ~5 hours (18,000 s) per task. Our black box: {n:,} trials "
                     f"in {bb_t:.1f} s (median), HV {bb_hv:.4f}" +
                     (f" = {100 * bb_hv / ref:.2f} % of the reference" if ref else "") +
                     ". The hybrid reaches that HV in " + text + "\n")
        if t_hybrid and bb_t / t_hybrid < 100:
            first = statistics.median(h[0][0] for _, h, _, _ in hy.wall if h)
            lines.append(f"Not reached: 'the hybrid >= 100x faster than the black box to this HV' would need it in "
                         f"{bb_t / 100:.2f} s; its first generation alone (every structure of at most one joint plus "
                         f"the first random structures, each a whole front) ends at {first:.1f} s (median). The black "
                         "box is fast here (70,000 trials in seconds, not hours), so the ratio to the paper's 5 hours "
                         "is the one that holds.\n")
    if bb and bb.wall and hy and hy.wall:
        # How long the black box needs for the hybrid's median HV at 60 s (or its
        # shortest run); >= 10x is the bar.
        hb = min(min(secs for _, _, secs, _ in hy.wall), 60.0)
        target = statistics.median(stats.hv_by(h, hb) for _, h, _, _ in hy.wall)
        reach = [stats.time_to(h, target) for _, h, _, _ in bb.wall]
        per_seed, verdict, met = stats.ten_x_verdict(reach, [secs for _, _, secs, _ in bb.wall], hb)
        lines.append(f"Black box's time to the hybrid's median {hb:g}-s HV ({target:.4f}" +
                     (f" = {100 * target / ref:.2f} %" if ref else "") + f"): {per_seed}; {verdict}: "
                     f"the >= 10x bar is {met}.\n")
    return lines


def provenance_line(all_runs):
    """Where, when and by which build the runs of a task ran, from their kept.json."""
    by_key = {}
    for m in all_runs:
        for d in [d for _, _, _, d in m.wall] + [d for _, _, d in m.trial]:
            info_file = os.path.join(d, "kept.json")
            if not os.path.exists(info_file):
                continue
            with open(info_file) as f:
                info = json.load(f)
            prov = info.get("provenance", {})
            key = (m.method, prov.get("source", "build not recorded"), prov.get("machine", info.get("kept_on", "?")))
            by_key.setdefault(key, []).append((info.get("finished") or "?")[:10])
    parts = [f"{method}: {len(dates)} run{'s' if len(dates) > 1 else ''} of {source} on {where}, finished "
             f"{min(dates)}" + (f" to {max(dates)}" if max(dates) != min(dates) else "")
             for (method, source, where), dates in sorted(by_key.items())]
    return "Runs: " + "; ".join(parts) + "." if parts else ""


def plot(task, curves, ref, path):
    try:
        import matplotlib
        matplotlib.use("Agg")
        matplotlib.rcParams["svg.hashsalt"] = "rdopt"  # the same plot gives the same file
        import matplotlib.pyplot as plt
    except ImportError:
        return False
    fig, ax = plt.subplots(figsize=(7.5, 4.5))
    colours = {"hybrid": "#d62728", "blackbox": "#1f77b4", "optuna": "#2ca02c"}
    for method, hs in curves.items():
        for k, h in enumerate(hs):
            xs = [max(e, 0.05) for e, _, _ in h]
            ys = [100 * hv / ref if ref else hv for _, hv, _ in h]
            ax.step(xs, ys, where="post", color=colours[method], alpha=0.8, label=method if k == 0 else None)
    ax.set_xscale("log")
    ax.set_xlabel("wall time [s] (log)")
    ax.set_ylabel("% of the reference hypervolume" if ref else "hypervolume")
    ax.set_title(f"Target-{task.upper()}: hypervolume vs wall time")
    ax.grid(True, which="both", alpha=0.3)
    ax.legend()
    values = [100 * hv / ref if ref else hv for hs in curves.values() for h in hs for _, hv, _ in h]
    lo, top = min(values, default=0), max(values, default=1)
    ax.set_ylim(max(lo, top - (8 if ref else 3)), top + (0.5 if ref else 0.05))
    fig.tight_layout()
    fig.savefig(path, metadata={"Date": None})
    plt.close(fig)
    return True


def task_section(s, task):
    ref = runs.reference_hv(task)
    paper = paths.paper_catalog(task)
    lines = [f"\n## Target-{task.upper()}\n" if paper else f"\n## {task}\n",
             f"Reference HV: {ref:.4f} ({os.path.relpath(paths.reference_file(task), paths.ROOT)})\n" if ref else
             f"No reference front yet ({os.path.relpath(paths.reference_file(task), paths.ROOT)}): absolute HV quoted.\n"]
    header = "| method | " + " | ".join(f"{b:g} s" for b in s.budgets) + (" | trial budget" if not s.quick else "") + \
             (" | time to 95 % | time to 99 % |" if ref else " |")
    lines += [header, "|" + "---|" * (header.count("|") - 1)]
    all_runs = [collect(s, method, task) for method in s.methods if paper or method != "optuna"]
    lines += [row(s, m, ref) for m in all_runs]
    lines.append("\n" + seeds_line(all_runs) + "\n")
    if not paper and "optuna" in s.methods:
        lines.append("No Optuna peer here: it samples the paper's six module types (bench/optuna_peer.py), and "
                     "this task has a catalog of its own.\n")
    missing = [x for m in all_runs for x in m.missing]
    if missing:
        lines.append("Not run (--no-run), so not in this table: " + ", ".join(missing) + ".\n")
    by = {m.method: m for m in all_runs}
    lines += scale_lines(by, ref)
    if (prov := provenance_line(all_runs)):
        lines.append(prov + "\n")
    # BENCHMARKS.md's plots live in bench/plots/; any other report gets its own beside it.
    if os.path.abspath(s.out) == os.path.join(paths.ROOT, "BENCHMARKS.md"):
        svg = os.path.join(paths.ROOT, "bench", "plots", f"{task}-hv.svg")
    else:
        svg = os.path.splitext(os.path.abspath(s.out))[0] + f"-{task}-hv.svg"
    os.makedirs(os.path.dirname(svg), exist_ok=True)
    curves = {m.method: [h for _, h, _, _ in m.wall] for m in all_runs if m.wall}
    if plot(task, curves, ref, svg):
        lines.append(f"\n![HV vs time, {task}]({os.path.relpath(svg, os.path.dirname(os.path.abspath(s.out)))})\n")
    return lines


def header_lines(s):
    lines = ["# Benchmarks: hybrid vs black-box baseline vs Optuna peer\n",
             f"Generated by `{s.cmdline}` on {datetime.date.today().isoformat()}, {runs.machine()}, from the runs "
             "kept in bench/runs/ (each with its kept.json: machine, finish time, the build that ran it). rdopt "
             "runs use 2 workers; the Optuna peer is sequential (its sampler is the bottleneck). HV = hypervolume "
             "against the problem's reference point (6, 8); '% of reference' is against the reference front from "
             "`rdopt enumerate` (bench/reference/). Median over seeds, min-max in brackets.\n",
             "Each method runs once per seed with the largest wall budget (or its --horizon-for); the HV at a "
             "smaller budget is the HV its history reached by then, and a budget column counts only the seeds "
             "whose run lasted that long (the count is given where it is not all of them). Commands (per task T, "
             "seed S):\n"]
    if s.note:
        lines.append("NOTE: " + s.note + "\n")
    lines.append("```\nbuild/cli/rdopt solve --method hybrid   --problem problems/T.yaml --time B --seed S --workers 2 --out DIR\n"
                 "build/cli/rdopt solve --method blackbox --problem problems/T.yaml --time B --seed S --workers 2 --out DIR\n"
                 "PYTHONPATH=build/python /usr/bin/python3 bench/optuna_peer.py --problem problems/T.yaml --time B --seed S --out DIR\n"
                 f"(and --trials {s.trials} instead of --time B for the black box and the peer)\n```\n")
    return lines


def suite_section():
    """The benchmark suite's table with its defaults (bench/suite/run --no-run --archive bench/suite/runs)."""
    archive = os.path.join(paths.ROOT, "bench", "suite", "runs")
    rows, unreferenced = suite.tabulate(paths.suite_tasks(), ["hybrid", "blackbox"], suite.SEEDS, suite.HORIZON,
                                        "runs/suite", False, archive)
    return ["\n## The benchmark suite (bench/suite/)\n",
            "Every task of the suite (bench/suite/README.md: the paper's three and 13 generated ones), from the runs "
            "kept in bench/suite/runs/ (`bench/suite/run --no-run --archive bench/suite/runs`; earlier tables and "
            "the builds that made them: bench/suite/RESULTS.md).\n",
            suite.text(rows, unreferenced, suite.SEEDS, suite.HORIZON)]


def write(s):
    """Writes the report (atomically) and returns its path."""
    os.makedirs(os.path.dirname(os.path.abspath(s.out)), exist_ok=True)
    lock = runs.lock_runs(os.path.join(paths.ROOT, s.runs_dir))  # noqa: F841 (held until written)
    lines = header_lines(s)
    for task in s.tasks:
        lines += task_section(s, task)
    if s.suite:
        lines += suite_section()
    with open(s.out + ".tmp", "w") as f:
        f.write("\n".join(lines) + "\n")
    os.replace(s.out + ".tmp", s.out)
    lock.close()
    return s.out


def main(argv=None):
    """bench/compare's command line."""
    import argparse
    ap = argparse.ArgumentParser(prog="bench/compare", description=__doc__.split("\n\n")[0])
    ap.add_argument("--quick", action="store_true", help="seed 1, budgets 5 and 30 s, no trial-budget runs (~5 min)")
    ap.add_argument("--tasks", nargs="+", default=["arm", "leg", "wide"])
    ap.add_argument("--seeds", type=int, nargs="+")
    ap.add_argument("--budgets", type=float, nargs="+")
    ap.add_argument("--trials", type=int, default=70000)
    ap.add_argument("--methods", nargs="+", default=paths.METHODS)
    ap.add_argument("--peer-seeds", type=int, nargs="+", help="seeds of the Optuna peer (default: --seeds)")
    ap.add_argument("--bb-seeds", type=int, nargs="+", help="seeds of the black box (default: --seeds)")
    ap.add_argument("--horizon-for", nargs="+", default=[], metavar="METHOD=SECONDS",
                    help="run METHOD only this long (default: the largest budget); longer budgets show '-'")
    ap.add_argument("--peer-trials", type=int, help="trial budget of the Optuna peer (default: --trials)")
    ap.add_argument("--trial-seeds-for", nargs="+", default=[], metavar="METHOD[:TASK]=S,S",
                    help="seeds of METHOD's trial-budget runs (default: its wall-budget seeds)")
    ap.add_argument("--out", help="default: BENCHMARKS.md (--quick: runs/compare-quick/BENCHMARKS.md)")
    ap.add_argument("--suite", action="store_true",
                    help="append the benchmark suite's table, from the runs kept in bench/suite/runs (runs nothing)")
    ap.add_argument("--note", default="", help="a paragraph for the header")
    ap.add_argument("--no-run", action="store_true", help="report the kept runs only; missing ones are listed")
    ap.add_argument("--archive", action="store_true",
                    help="only keep the finished runs of runs/compare/ in bench/runs/ (runs nothing, writes no report)")
    a = ap.parse_args(argv)
    if a.archive:
        lock = runs.lock_runs(os.path.join(paths.ROOT, "runs", "compare"))  # noqa: F841
        names = runs.keep_all(os.path.join(paths.ROOT, "runs", "compare"), paths.ARCHIVE)
        print(f"kept {len(names)} finished run{'' if len(names) == 1 else 's'} of runs/compare/ in bench/runs/"
              + (": " + " ".join(names) if names else ""))
        return 0
    seeds = a.seeds or ([1] if a.quick else [1, 2, 3, 4, 5])
    argv_shown = list(sys.argv[1:] if argv is None else argv)
    if "--note" in argv_shown and argv_shown.index("--note") + 1 < len(argv_shown):
        argv_shown[argv_shown.index("--note") + 1] = "NOTE"  # quoted in full below
    s = Settings(tasks=a.tasks, methods=a.methods, seeds=seeds, peer_seeds=a.peer_seeds or seeds,
                 bb_seeds=a.bb_seeds or seeds, budgets=sorted(a.budgets or ([5, 30] if a.quick else [10, 60, 600])),
                 trials=a.trials, peer_trials=a.peer_trials or a.trials, quick=a.quick, no_run=a.no_run,
                 horizon_for={k: float(v) for k, v in (x.split("=", 1) for x in a.horizon_for)},
                 trial_seeds_for=stats.parse_trial_seeds(a.trial_seeds_for),
                 runs_dir="runs/compare-quick" if a.quick else "runs/compare",
                 archive=None if a.quick else paths.ARCHIVE,
                 out=a.out or (os.path.join(paths.ROOT, "runs", "compare-quick", "BENCHMARKS.md") if a.quick
                               else os.path.join(paths.ROOT, "BENCHMARKS.md")),
                 note=a.note, suite=a.suite, cmdline=("bench/compare " + " ".join(argv_shown)).strip())
    print("wrote", write(s))
    return 0
