"""rdopt's benchmark harness, for the thin entry points in bench/:

- runs:   running a benchmark run (rdopt solve or the Optuna peer), finding a
          finished one, and keeping its history in bench/runs/ (committed);
- stats:  what a run's history says (HV by a time, time to an HV) and the
          bracketed medians over seeds;
- report: BENCHMARKS.md and its plots, written from bench/runs/ alone;
- design: one structure's front by `rdopt design`, read from its result file;
- fronts: the fronts of fixed work budgets, digested, to show that a change
          leaves them byte for byte as they were.
"""
