#!/usr/bin/python3
"""The benchmark harness (bench/harness/) on hand-made histories and run folders:
which run serves which budget, the HV a budget reached, the time to a target,
the black box's >= 10x verdict with seeds that never got there, and a report
written from the kept runs alone."""
import contextlib
import io
import json
import os
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import unittest

ROOT = sys.argv.pop(1) if len(sys.argv) > 1 else os.path.dirname(os.path.dirname(os.path.dirname(__file__)))
RDOPT = sys.argv.pop(1) if len(sys.argv) > 1 else None  # the binary the design harness runs
sys.path.insert(0, os.path.join(ROOT, "bench"))
from harness import paths, report, runs as harness_runs, stats  # noqa: E402
from harness.design import design  # noqa: E402


@contextlib.contextmanager
def scratch_root():
    """A temporary repository root (paths.ROOT) with problems/ and bench/reference/, restored after."""
    with tempfile.TemporaryDirectory() as root:
        saved = paths.ROOT
        paths.ROOT = root
        try:
            os.makedirs(os.path.join(root, "problems"))
            os.makedirs(os.path.join(root, "bench", "reference"))
            yield root
        finally:
            paths.ROOT = saved


def one_target_task(root, name):
    """A task of one target whose reference front has hypervolume 100."""
    with open(os.path.join(root, "problems", name + ".yaml"), "w") as f:
        f.write("name: x\ntargets:\n  - {position: [0, 0, 0]}\n")
    with open(os.path.join(root, "bench", "reference", name + ".json"), "w") as f:
        json.dump({"hypervolume": 100.0}, f)


def make_run(runs, name, rows):
    d = os.path.join(runs, name)
    os.makedirs(d)
    with open(os.path.join(d, "history.csv"), "w") as f:
        f.write("elapsed_s,trials,evaluations,hypervolume\n")
        for e, hv in rows:
            f.write(f"{e},0,0,{hv}\n")
    with open(os.path.join(d, "front.json"), "w") as f:
        f.write("{}")
    return d


class Harness(unittest.TestCase):
    def test_hv_by_and_time_to_read_the_history(self):
        h = [(0.5, 10.0, 0), (2.0, 30.0, 0), (7.0, 35.0, 0)]
        self.assertEqual(stats.hv_by(h, 0.1), 0.0)
        self.assertEqual(stats.hv_by(h, 2.0), 30.0)
        self.assertEqual(stats.hv_by(h, 100), 35.0)
        self.assertEqual(stats.time_to(h, 30.0), 2.0)
        self.assertIsNone(stats.time_to(h, 36.0))

    def test_the_longest_finished_run_serves_shorter_budgets(self):
        with tempfile.TemporaryDirectory() as runs:
            make_run(runs, "arm-hybrid-60s-1", [(1, 1)])
            long = make_run(runs, "arm-hybrid-600s-1", [(1, 1)])
            make_run(runs, "arm-hybrid-900s-11", [(1, 1)])  # seed 11, not 1
            os.makedirs(os.path.join(runs, "arm-hybrid-1200s-1"))  # unfinished: no files
            make_run(runs, "arm-blackbox-70000t-1", [(1, 1)])  # a trial budget, not a wall budget
            self.assertEqual(harness_runs.longest_run("hybrid", "arm", 1, 60, runs), (long, 600.0))
            self.assertEqual(harness_runs.longest_run("hybrid", "arm", 1, 600, runs), (long, 600.0))
            self.assertIsNone(harness_runs.longest_run("hybrid", "arm", 1, 601, runs))
            self.assertIsNone(harness_runs.longest_run("hybrid", "leg", 1, 10, runs))
            self.assertIsNone(harness_runs.longest_run("blackbox", "arm", 1, 10, runs))

    def test_ten_x_verdict(self):
        # All seeds got there: the median decides (20, 700, 900 s -> 700 s = 11.7x of 60 s).
        _, v, met = stats.ten_x_verdict([20.0, 700.0, 900.0], [600, 900, 900], 60)
        self.assertEqual(met, "met")
        self.assertIn("median 700 s", v)
        _, _, met = stats.ten_x_verdict([20.0, 30.0, None], [600, 600, 600], 60)
        self.assertEqual(met, "not met")
        # Unreached seeds count as their run length, a lower bound.
        per_seed, v, met = stats.ten_x_verdict([None, None, 50.0], [600, 600, 60], 60)
        self.assertEqual(met, "met")  # median >= 600 s = 10x
        self.assertEqual(per_seed, "not in 600 s, not in 600 s, 50 s")
        _, _, met = stats.ten_x_verdict([None, None, 50.0], [600, 60, 60], 60)
        self.assertEqual(met, "not decided by these runs (too short)")  # median >= 60 s says nothing
        # A seed that got there in 400 s is not the median when two unreached seeds only ran
        # 60 s: their true times may lie anywhere beyond 60 s, so the median is 400 s or more.
        _, v, met = stats.ten_x_verdict([None, None, 400.0, None, None], [600, 600, 600, 60, 60], 60)
        self.assertEqual(met, "not decided by these runs (too short)")
        self.assertIn("median beyond 400 s", v)
        # Bracketed on both sides: 20, 30, >= 60, 700, 900 -> median between 60 and 700 s.
        _, v, met = stats.ten_x_verdict([20.0, 30.0, None, 700.0, 900.0], [600, 600, 60, 900, 900], 60)
        self.assertIn("median between 60 and 700 s", v)
        self.assertEqual(met, "not decided by these runs (too short)")
        # ... and decided when the bracket lies below the bar: 20, 30, 40, >= 60, >= 60 -> 40 s.
        _, v, met = stats.ten_x_verdict([20.0, 30.0, 40.0, None, None], [600, 600, 600, 60, 60], 60)
        self.assertIn("median 40 s", v)
        self.assertEqual(met, "not met")
        # Even count: the two middle seeds.
        _, v, met = stats.ten_x_verdict([100.0, 500.0, 700.0, None], [600, 600, 900, 900], 60)
        self.assertIn("median 600 s", v)
        self.assertEqual(met, "met")

    def test_time_to_a_target_is_a_median_over_all_seeds(self):
        self.assertEqual(stats.fmt_time([3.0, 1.0, 2.0], 60), "2.0 s")
        self.assertEqual(stats.fmt_time([3.0, None, 1.0], 60), "3.0 s (1 of 3 not reached in 60 s)")
        self.assertEqual(stats.fmt_time([None, None, 26.3], 60),
                         "median not reached in 60 s (1 of 3 seeds: 26.3 s)")
        self.assertEqual(stats.fmt_time([None, None], 60), "not reached in 60 s")
        # Runs of different lengths: an unreached 60-s run may still get there before 600 s.
        lengths = [600, 600, 60, 60, 60]
        self.assertEqual(stats.fmt_time([28.0, None, None, None, 26.0], 600, lengths),
                         "median beyond 60.0 s, not reached in runs of 60-600 s (2 of 5 seeds: 26.0 s, 28.0 s)")
        self.assertEqual(stats.fmt_time([28.0, 300.0, None, 2.0, 100.0], 600, lengths),
                         "median between 60.0 and 100.0 s (1 of 5 not reached in runs of 60-600 s)")
        self.assertEqual(stats.fmt_time([28.0, 300.0, None, 2.0, 3.0], 600, lengths),
                         "28.0 s (1 of 5 not reached in runs of 60-600 s)")
        self.assertEqual(stats.fmt_time([None, None, 5.0, 6.0, None], 600, [600, 600, 60, 60, 600]),
                         "median not reached in 600 s (2 of 5 seeds: 5.0 s, 6.0 s)")  # the unreached ran 600 s

    def test_the_hybrids_time_to_the_black_boxs_hv_is_bracketed_like_the_others(self):
        text, t = stats.hybrid_reach([3.0, 2.0, 9.0], [60, 60, 60], 20.0)
        self.assertEqual(t, 3.0)
        self.assertEqual(text, "3.00 s (median; 3 of 3 seeds within 60 s): 6.7x less than the black box, "
                               "6000x less than the paper.")
        text, _ = stats.hybrid_reach([13.0], [600], 15.5)
        self.assertIn("1.2x less than the black box", text)
        text, _ = stats.hybrid_reach([0.1], [600], 15.5)
        self.assertIn("155x less than the black box", text)
        # An unreached seed counts beyond its run, not dropped: 1, 3, 9, >= 600, >= 600 -> 9 s.
        _, t = stats.hybrid_reach([3.0, None, 9.0, 1.0, None], [600, 600, 600, 600, 600], 20.0)
        self.assertEqual(t, 9.0)
        # One that ran only 5 s lies anywhere beyond 5 s: the median is 5-30 s, 30 s quoted.
        text, t = stats.hybrid_reach([1.0, 3.0, None, 30.0, 40.0], [600, 600, 5, 600, 600], 20.0)
        self.assertEqual(t, 30.0)
        self.assertTrue(text.startswith("30.00 s (median at most; at least 5.00 s; 4 of 5 seeds within 600 s): "
                                        "the black box gets there sooner"), text)
        # A 2-s run whose first generation ended at 3.1 s got there, but not within 2 s.
        text, _ = stats.hybrid_reach([3.13], [2], 1.0)
        self.assertIn("(median; 1 of 1 seeds in runs of 2 s)", text)
        text, t = stats.hybrid_reach([None, None, 2.0], [600, 600, 600], 20.0)
        self.assertIsNone(t)
        self.assertIn("median beyond 600.00 s", text)

    def test_formatting_names_the_seeds_a_cell_covers(self):
        self.assertEqual(stats.fmt([50.0], 100.0), "50.00 % (1 seed)")
        self.assertEqual(stats.fmt([50.0, 40.0, 60.0], 100.0, of=5), "50.00 % (40.00-60.00) (3 seeds)")
        self.assertEqual(stats.fmt([50.0, 40.0], 100.0, of=2), "45.00 % (40.00-50.00)")
        self.assertEqual(stats.run_lengths([(1, 600.0), (2, 60.0), (3, 60.0)]),
                         "runs of 600 s (seed 1), 60 s (seeds 2 3)")
        self.assertEqual(stats.run_lengths([(1, 60.0), (2, 60.0)]), "runs of 60 s")

    def test_runs_that_ended_before_their_budget_are_named(self):
        full = [(1.0, 5.0, 0), (599.9, 6.0, 0)]
        self.assertEqual(stats.early_ends([(1, 600.0, full), (2, 60.0, [(59.5, 4.0, 0)])]), "")
        self.assertEqual(stats.early_ends([(1, 600.0, full), (2, 600.0, [(3.0, 5.0, 0), (107.4, 6.0, 0)]),
                                             (3, 60.0, [(50.2, 4.0, 0)])]),
                         " (ended on their own: seed 2 after 107 s, seed 3 after 50 s)")
        self.assertEqual(stats.early_ends([(1, 600.0, [])]), "")

    def test_an_unfinished_solve_is_not_a_finished_run(self):
        # rdopt solve snapshots front.json while it runs: its run.sqlite decides.
        with tempfile.TemporaryDirectory() as runs:
            d = make_run(runs, "arm-hybrid-600s-1", [(1.0, 30.0)])
            self.assertTrue(harness_runs.complete(d))  # no store: the Optuna peer's layout
            con = sqlite3.connect(os.path.join(d, "run.sqlite"))
            con.execute("CREATE TABLE meta(key TEXT PRIMARY KEY, value TEXT NOT NULL)")
            con.execute("INSERT INTO meta VALUES ('complete', '0')")
            con.commit()
            self.assertFalse(harness_runs.complete(d))
            self.assertIsNone(harness_runs.longest_run("hybrid", "arm", 1, 60, runs))
            con.execute("UPDATE meta SET value = '1' WHERE key = 'complete'")
            con.commit()
            con.close()
            self.assertTrue(harness_runs.complete(d))
            self.assertEqual(harness_runs.longest_run("hybrid", "arm", 1, 60, runs), (d, 600.0))
            os.remove(os.path.join(d, "front.json"))
            self.assertFalse(harness_runs.complete(d))
            # Set aside, not resumed: the next run starts clean; an older copy is replaced.
            with contextlib.redirect_stderr(io.StringIO()):
                aside = harness_runs.set_aside(d)
            self.assertFalse(os.path.exists(d))
            self.assertTrue(os.path.exists(os.path.join(aside, "history.csv")))
            make_run(runs, "arm-hybrid-600s-1", [(2.0, 31.0)])
            with contextlib.redirect_stderr(io.StringIO()):
                self.assertEqual(harness_runs.set_aside(d), aside)
            self.assertEqual(open(os.path.join(aside, "history.csv")).read().splitlines()[1], "2.0,0,0,31.0")
            self.assertIsNone(harness_runs.set_aside(d))

    def test_a_kept_history_reads_the_same_as_the_whole(self):
        rows = [[f"{0.5 * i}", str(50 * i), str(50 * i), f"{hv}"] for i, hv in
                enumerate([1.0, 1.0, 2.0, 2.0, 1.5, 3.0, 3.0, 3.0])]
        kept = harness_runs.thin(rows, 3)
        self.assertEqual([r[0] for r in kept], ["0.0", "1.0", "2.5", "3.5"])  # first, rises, last
        with tempfile.TemporaryDirectory() as tmp:
            runs, archive = os.path.join(tmp, "runs"), os.path.join(tmp, "kept")
            d = make_run(runs, "arm-optuna-70000t-4", [(0.5 * i, hv) for i, hv in
                                                        enumerate([1.0, 1.0, 2.0, 2.0, 1.5, 3.0, 3.0, 3.0])])
            whole = harness_runs.history(d)
            k = harness_runs.keep(d, archive)
            self.assertEqual(k, os.path.join(archive, "arm-optuna-70000t-4"))
            part = harness_runs.history(k)
            self.assertEqual(len(part), 4)
            for t in [0, 0.4, 0.5, 1.0, 1.2, 2.5, 3.4, 3.5, 99]:
                self.assertEqual(stats.hv_by(part, t), stats.hv_by(whole, t), t)
            for target in [0.5, 1.0, 1.9, 2.0, 3.0, 3.1]:
                self.assertEqual(stats.time_to(part, target), stats.time_to(whole, target), target)
            self.assertEqual((part[0], part[-1]), (whole[0], whole[-1]))
            self.assertTrue(harness_runs.complete(k))
            with open(os.path.join(k, "kept.json")) as f:
                info = json.load(f)
            self.assertEqual((info["history_rows"], info["rows_kept"]), (8, 4))
            self.assertEqual(float(info["final"]["hypervolume"]), 3.0)

    def test_kept_runs_serve_when_runs_is_gone(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs, archive = os.path.join(tmp, "runs"), os.path.join(tmp, "kept")
            make_run(runs, "arm-hybrid-600s-1", [(1, 30.0)])
            make_run(runs, "arm-optuna-70000t-2", [(3000, 37.0)])
            make_run(runs, "arm-optuna-70000t-3", [(3000, 37.0)])
            os.remove(os.path.join(runs, "arm-optuna-70000t-3", "front.json"))  # still running
            self.assertEqual(harness_runs.keep_all(runs, archive), ["arm-hybrid-600s-1", "arm-optuna-70000t-2"])
            import shutil
            shutil.rmtree(runs)  # a new machine: runs/ is gone, the kept histories are not
            self.assertEqual(harness_runs.longest_run("hybrid", "arm", 1, 60, runs, archive),
                             (os.path.join(archive, "arm-hybrid-600s-1"), 600.0))
            self.assertIsNone(harness_runs.longest_run("hybrid", "arm", 1, 60, runs))  # not asked to look there
            # A kept run is not run again (there is no rdopt here to run it).
            paths.RDOPT = os.path.join(tmp, "no-rdopt")
            self.assertEqual(harness_runs.run("optuna", "arm", 2, trials=70000, runs=runs, archive=archive),
                             os.path.join(archive, "arm-optuna-70000t-2"))
            with self.assertRaises(OSError), contextlib.redirect_stderr(io.StringIO()):
                harness_runs.run("blackbox", "arm", 3, trials=70000, runs=runs, archive=archive)

    def test_no_run_reports_the_kept_runs_and_lists_the_rest(self):
        with tempfile.TemporaryDirectory() as root:
            saved = paths.ROOT, paths.ARCHIVE
            paths.ROOT, paths.ARCHIVE = root, os.path.join(root, "bench", "runs")
            try:
                runs = os.path.join(root, "runs", "compare")
                make_run(runs, "arm-hybrid-60s-1", [(1.0, 30.0), (50.0, 34.0)])
                make_run(runs, "arm-hybrid-60s-2", [(2.0, 32.0)])
                make_run(runs, "arm-optuna-70000t-4", [(10.0, 20.0), (3000.0, 33.0)])
                harness_runs.keep_all(runs, paths.ARCHIVE)
                import shutil
                shutil.rmtree(runs)
                out = os.path.join(root, "B.md")
                argv = ["--no-run", "--tasks", "arm", "--seeds", "1", "2", "--peer-seeds", "4",
                        "--budgets", "10", "60", "--methods", "hybrid", "blackbox", "optuna", "--out", out]
                with contextlib.redirect_stdout(io.StringIO()), contextlib.redirect_stderr(io.StringIO()):
                    report.main(argv)
                with open(out) as f:
                    text = f.read()
            finally:
                paths.ROOT, paths.ARCHIVE = saved
        self.assertIn("| hybrid | 31.0000 (30.0000-32.0000) | 33.0000 (32.0000-34.0000) | - |", text)
        self.assertIn("| blackbox | no finished runs | - | - |", text)
        # The peer's 60-s run is missing, its 70,000-trial run is kept.
        self.assertIn("| optuna | no finished runs | - | 70,000 trials: 33.0000 (1 seed), 3000.0 s |", text)
        self.assertIn("Seeds and run lengths: hybrid seeds 1 2, runs of 60 s (ended on their own: seed 1 after 50 s, "
                      "seed 2 after 2 s); optuna, 70,000-trial runs of seed 4.", text)
        self.assertIn("Not run (--no-run), so not in this table: blackbox 60 s seed 1, blackbox 60 s seed 2, "
                      "blackbox 70,000 trials seed 1, blackbox 70,000 trials seed 2, optuna 60 s seed 4.", text)

    def test_a_csv_reference_front_counts_by_the_hypervolume_of_its_points(self):
        with scratch_root() as root:
            with open(os.path.join(root, "problems", "big.yaml"), "w") as f:
                f.write("name: big\nchain_axis: +z\nmodules: 2\nreference_point: [10.0, 8.0]\n"
                        "targets:\n  - {position: [0.1, 0, 0.2], rpy: [0, 0, 0]}\n")
            with open(os.path.join(root, "bench", "reference", "big.csv"), "w") as f:
                # (E_task 4, E_design 2) adds (10 - 4) (8 - 2) = 36, (1, 5) adds (4 - 1) (8 - 5) = 9;
                # (6, 6) is dominated.
                f.write("modules,dof,L1,e_task,e_design,e_length\nR,1,0.5,4.0,2.0,0.5\n"
                        "R R,2,0.5,1.0,5.0,1.0\nR R,2,0.9,6.0,6.0,1.5\n")
            ref = harness_runs.reference_hv("big")
            missing = harness_runs.reference_hv("none")
        self.assertAlmostEqual(ref, 45.0, places=12)
        self.assertIsNone(missing)

    def test_the_suite_table_puts_the_worst_task_first_with_medians_of_seeds(self):
        from harness import suite
        with scratch_root() as root:
            for task in ("easy", "hard"):
                with open(os.path.join(root, "problems", task + ".yaml"), "w") as f:
                    f.write("name: x\ntargets:\n  - {position: [0, 0, 0]}\n  - {position: [1, 0, 0]}\n")
                with open(os.path.join(root, "bench", "reference", task + ".json"), "w") as f:
                    json.dump({"hypervolume": 100.0}, f)
            runs = os.path.join(root, "runs", "suite")
            # easy: seeds reach 99.95 % at 1.5 / 3 / 0.5 s; hard: 90 % by 10 s, one seed 99.9 % at 50 s (median 90).
            make_run(runs, "easy-hybrid-60s-1", [(0.5, 90.0), (1.5, 99.95)])
            make_run(runs, "easy-hybrid-60s-2", [(3.0, 99.95)])
            make_run(runs, "easy-hybrid-60s-3", [(0.5, 99.95)])
            make_run(runs, "hard-hybrid-60s-1", [(9.0, 90.0), (50.0, 99.9)])
            make_run(runs, "hard-hybrid-60s-2", [(9.0, 90.0)])
            make_run(runs, "hard-hybrid-60s-3", [(9.0, 90.0)])
            with contextlib.redirect_stdout(io.StringIO()) as out, contextlib.redirect_stderr(io.StringIO()):
                suite.main(["--tasks", "easy", "hard", "--methods", "hybrid", "--seeds", "1", "2", "3",
                            "--runs", "runs/suite", "--no-run"])
        rows = [line for line in out.getvalue().splitlines() if line.startswith("| ")]
        self.assertEqual(rows[1], "| hard | 2 | hybrid | 0.000 | 0.000 | 0.000 | 90.000 | 90.000 | > 60 | > 60 |")
        # 1 s: seeds at 90, 0 and 99.95 % -> 90; 2 s: 99.95, 0, 99.95 -> 99.95; to 99 %: 1.5, 3, 0.5 -> 1.5.
        self.assertEqual(rows[2], "| easy | 2 | hybrid | 90.000 | 99.950 | 99.950 | 99.950 | 99.950 | 1.5 | 1.5 |")
        self.assertEqual(rows[4], "| **worst of 2 tasks** | | hybrid | 0.000 | 0.000 | 0.000 | 90.000 | 90.000 | > 60 | > 60 |")

    def test_the_suite_table_of_longer_runs_has_their_horizon_as_a_column(self):
        from harness import suite
        self.assertEqual(suite.budgets(60), [1, 2, 5, 10, 60])
        self.assertEqual(suite.budgets(600), [1, 2, 5, 10, 60, 600])
        with scratch_root() as root:
            one_target_task(root, "t")
            runs = os.path.join(root, "runs", "suite")
            make_run(runs, "t-hybrid-600s-1", [(5.0, 90.0), (300.0, 99.5)])
            with contextlib.redirect_stdout(io.StringIO()) as out, contextlib.redirect_stderr(io.StringIO()):
                suite.main(["--tasks", "t", "--methods", "hybrid", "--seeds", "1", "--horizon", "600",
                            "--runs", "runs/suite", "--no-run"])
        rows = [line for line in out.getvalue().splitlines() if line.startswith("| ")]
        self.assertEqual(rows[0], "| task | targets | method | 1 s | 2 s | 5 s | 10 s | 60 s | 600 s | to 99 % | to 99.9 % |")
        self.assertEqual(rows[1], "| t | 1 | hybrid | 0.000 | 0.000 | 90.000 | 90.000 | 90.000 | 99.500 | 300.0 | > 600 |")

    def test_the_suite_table_comes_back_from_its_archive_once_the_runs_are_gone(self):
        from harness import suite
        with scratch_root() as root:
            one_target_task(root, "t")
            runs = os.path.join(root, "runs", "suite")
            make_run(runs, "t-hybrid-60s-1", [(0.5, 10.0), (0.7, 5.0), (1.5, 99.5), (30.0, 99.95)])
            args = ["--tasks", "t", "--methods", "hybrid", "--seeds", "1", "--runs", "runs/suite", "--no-run",
                    "--archive", "bench/suite/runs"]
            tables = []
            for _ in range(2):
                with contextlib.redirect_stdout(io.StringIO()) as out, contextlib.redirect_stderr(io.StringIO()):
                    suite.main(args)
                tables.append([line for line in out.getvalue().splitlines() if line.startswith("| t ")])
                shutil.rmtree(runs, ignore_errors=True)  # the second table has only the archive
            kept = os.path.exists(os.path.join(root, "bench", "suite", "runs", "t-hybrid-60s-1", "kept.json"))
        self.assertTrue(kept)
        self.assertEqual(tables[0], ["| t | 1 | hybrid | 10.000 | 99.500 | 99.500 | 99.500 | 99.950 | 1.5 | 30.0 |"])
        self.assertEqual(tables[1], tables[0])

    def test_the_suite_names_each_goal_a_task_misses_and_by_how_much(self):
        from harness import suite
        rows = {"a": {"hybrid": {10: 0.9995, 60: 1.0, 0.99: 1.5}},
                "b": {"hybrid": {10: 0.99894, 60: 0.99995, 0.99: float("inf")}, "blackbox": {10: 0.5}},
                "c": {"hybrid": {10: 0.95, 60: 0.9999, 0.99: 2.25}}}
        self.assertEqual(suite.goal_lines(rows), [
            "- hybrid, >= 99.9 % at 10 s: met on 1 of 3 tasks; missed on c 95.0000 % (4.9000 points short), "
            "b 99.8940 % (0.0060 points short).",
            "- hybrid, >= 99.99 % at 60 s: met on 3 of 3 tasks.",
            "- hybrid, time to 99 % <= 2 s: met on 1 of 3 tasks; missed on b not reached, c 2.25 s."])

    def test_one_harness_at_a_time_on_a_runs_folder(self):
        with tempfile.TemporaryDirectory() as runs:
            held = harness_runs.lock_runs(runs)
            with self.assertRaises(SystemExit) as e, contextlib.redirect_stderr(io.StringIO()) as err:
                harness_runs.lock_runs(runs)
            self.assertIn("another bench/compare is running", err.getvalue())
            self.assertEqual(e.exception.code, 2)
            held.close()
            harness_runs.lock_runs(runs).close()

    def test_trial_budget_seeds_per_method_and_per_task(self):
        t = stats.parse_trial_seeds(["optuna=1", "optuna:leg=1,2,3"])
        self.assertEqual(stats.trial_seeds(t, "optuna", "leg", [1, 2, 3, 4, 5]), [1, 2, 3])
        self.assertEqual(stats.trial_seeds(t, "optuna", "arm", [1, 2, 3, 4, 5]), [1])
        self.assertEqual(stats.trial_seeds(t, "blackbox", "arm", [1, 2, 3, 4, 5]), [1, 2, 3, 4, 5])
        for bad in ["optuna", "optuna=", "optuna=1,x", "peer=1", "optuna:leg=0"]:
            with self.assertRaises(SystemExit) as e, contextlib.redirect_stderr(io.StringIO()) as err:
                stats.parse_trial_seeds([bad])
            self.assertIn("--trial-seeds-for", err.getvalue())
            self.assertEqual(e.exception.code, 2, bad)


class Provenance(unittest.TestCase):
    def test_a_kept_runs_build_and_machine_reach_the_report(self):
        with tempfile.TemporaryDirectory() as tmp:
            runs_dir, archive = os.path.join(tmp, "runs"), os.path.join(tmp, "kept")
            d = make_run(runs_dir, "arm-hybrid-60s-1", [(1.0, 30.0)])
            with open(os.path.join(d, "provenance.json"), "w") as f:
                json.dump({"source": "abc1234", "machine": "box (2 cores, x86_64)"}, f)
            make_run(runs_dir, "arm-hybrid-60s-2", [(1.0, 31.0)])  # made by hand: no provenance
            kept = [harness_runs.keep(os.path.join(runs_dir, n), archive) for n in ["arm-hybrid-60s-1", "arm-hybrid-60s-2"]]
            m = report.MethodRuns("hybrid", wall=[(i + 1, harness_runs.history(k), 60.0, k) for i, k in enumerate(kept)])
            line = report.provenance_line([m])
            self.assertIn("hybrid: 1 run of abc1234 on box (2 cores, x86_64), finished ", line)
            self.assertIn("hybrid: 1 run of build not recorded on ", line)

    def test_a_runs_build_is_the_binarys_own_commit(self):
        with tempfile.TemporaryDirectory() as tmp:
            def binary(name, version):
                path = os.path.join(tmp, name)
                with open(path, "w") as f:
                    f.write(f"#!/bin/sh\necho '{version}'\n")
                os.chmod(path, 0o755)
                return path
            self.assertEqual(harness_runs.build_commit(binary("new", "rdopt 0.1.0 (commit abc1234+changes)")),
                             "abc1234+changes")
            # A binary whose --version names no commit: the source tree's.
            self.assertEqual(harness_runs.build_commit(binary("old", "rdopt 0.1.0")), harness_runs.source_commit())


class Fronts(unittest.TestCase):
    def test_a_digest_leaves_out_the_wall_time_only(self):
        from harness import fronts
        with tempfile.TemporaryDirectory() as tmp:
            def front(wall, e_task):
                d = os.path.join(tmp, f"{wall}-{e_task}")
                os.makedirs(d)
                with open(os.path.join(d, "front.json"), "w") as f:
                    f.write(json.dumps({"designs": [{"e_task": e_task}], "hypervolume": 1.5, "wall_time_s": wall},
                                       indent=1))
                return fronts.digest(d)
            a, b, c = front(1.0, 0.5), front(2.0, 0.5), front(1.0, 0.25)
            self.assertEqual(a, b)
            self.assertNotEqual(a[2], c[2])
            self.assertEqual(a[:2], (1, "1.5000000"))
            path = os.path.join(tmp, "table.md")
            with open(path, "w") as f:
                f.write(fronts.table({"arm-hybrid-1": a, "leg-blackbox-2": c}, "a test"))
            self.assertEqual(fronts.read_table(path), {"arm-hybrid-1": a, "leg-blackbox-2": c})


@unittest.skipUnless(RDOPT, "needs the rdopt binary (its path after the source root)")
class Design(unittest.TestCase):
    def test_design_reads_the_points_and_the_solves_figures_from_the_result_file(self):
        problem = os.path.join(ROOT, "problems", "arm.yaml")
        d = design(problem, "P F F F P F", "--nlp", "ipopt", rdopt=RDOPT)
        s = d["solve"]
        self.assertEqual(s["points"], len(d["designs"]))
        self.assertGreater(s["points"], 1)
        self.assertGreater(s["nlp_solves"], 0)
        self.assertEqual(s["sparse_solves"], 0)  # --nlp ipopt
        self.assertGreaterEqual(s["wall_time_s"], s["nlp_time_s"] + s["ik_time_s"])
        self.assertFalse(s["timed_out"])
        self.assertTrue(all(p["modules"] == "P F F F P F" for p in d["designs"]))
        at = design(problem, "P F F F P F", "--length-sum", "0.3", rdopt=RDOPT)
        self.assertEqual(at["solve"]["points"], 1)
        self.assertGreater(at["solve"]["sparse_solves"], 0)  # the default path
        self.assertLessEqual(at["designs"][0]["e_length"], 0.3 + 1e-9)
        with self.assertRaises(subprocess.CalledProcessError):
            design(problem, "P F F", rdopt=RDOPT)  # three modules of six


if __name__ == "__main__":
    unittest.main()
