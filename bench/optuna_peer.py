#!/usr/bin/python3
"""The Optuna peer: the paper's search driven by Debian's python3-optuna (3.1)
NSGAIISampler with default settings, evaluating every trial through rdopt's own
evaluator (the `rdopt` Python module, bench/python/rdopt_module.cpp).

It writes the same run files as `rdopt solve --method blackbox` (front.json in
SPEC's layout, trials.csv, history.csv), so one script compares the two:

  PYTHONPATH=build/python /usr/bin/python3 bench/optuna_peer.py \
      --problem problems/arm.yaml --trials 5000 --seed 1 --out runs/arm-optuna-1

Parameters as the paper's encoding (SPEC.md): J1..JN categorical over
R P Y O S F, C1..CN uniform in [0, 1], L_i = L_min + (L_max - L_min) C_i.
Trials run one at a time (Optuna's sampler is the bottleneck, not evaluation).
"""
import argparse
import csv
import os
import sys
import time

import optuna

import rdopt

LETTERS = ["R", "P", "Y", "O", "S", "F"]


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--problem", required=True)
    ap.add_argument("--out", required=True)
    ap.add_argument("--trials", type=int, default=0)
    ap.add_argument("--time", type=float, default=0.0, help="wall-clock budget, seconds")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--starts", type=int, default=12, help="most IK starts per target")
    a = ap.parse_args()
    if a.trials <= 0 and a.time <= 0:
        a.trials = 70000
    if a.trials < 0 or a.time < 0:
        sys.exit("optuna_peer: budgets must be positive")
    os.makedirs(a.out, exist_ok=True)
    if os.path.exists(os.path.join(a.out, "front.json")):
        sys.exit(f"optuna_peer: {a.out} already holds a run")

    problem = rdopt.load_problem(a.problem)
    n = problem.num_modules
    bounds = {c: rdopt.length_bounds(c) for c in LETTERS}
    ik_seed = rdopt.ik_seed(a.seed)  # the IK seed rdopt's own baseline uses
    archive = rdopt.FrontArchive(problem)
    trials, history = [], []
    eval_time = [0.0]
    start = time.monotonic()

    def objective(trial):
        types = [trial.suggest_categorical(f"J{i + 1}", LETTERS) for i in range(n)]
        cs = [trial.suggest_float(f"C{i + 1}", 0.0, 1.0) for i in range(n)]
        lengths = [bounds[t][0] + (bounds[t][1] - bounds[t][0]) * c for t, c in zip(types, cs)]
        t0 = time.monotonic()
        r = rdopt.evaluate(problem, " ".join(types), lengths, seed=ik_seed, starts=a.starts)
        eval_time[0] += time.monotonic() - t0
        archive.offer(r)
        elapsed = time.monotonic() - start
        trials.append([trial.number, trial.number // 50, " ".join(types), *lengths, r.e_task, r.e_design, elapsed])
        if len(trials) % 50 == 0:
            history.append([elapsed, len(trials), len(trials), archive.hypervolume()])
        if len(trials) % 5000 == 0:  # progress: 70,000 trials take the better part of an hour
            print(f"optuna peer: {len(trials)} trials, {elapsed:.0f} s, hypervolume {history[-1][3]:.4f}",
                  file=sys.stderr, flush=True)
        return r.e_task, r.e_design

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    sampler = optuna.samplers.NSGAIISampler(seed=a.seed)  # population 50, crossover 0.9, swap 0.5, mutation 1/12
    study = optuna.create_study(directions=["minimize", "minimize"], sampler=sampler)
    study.optimize(objective, n_trials=a.trials if a.trials > 0 else None, timeout=a.time if a.time > 0 else None)
    wall = time.monotonic() - start
    if not history or history[-1][1] != len(trials):
        history.append([wall, len(trials), len(trials), archive.hypervolume()])

    def write(name, text):
        tmp = os.path.join(a.out, name + ".tmp")
        with open(tmp, "w") as f:
            f.write(text)
        os.replace(tmp, os.path.join(a.out, name))

    def csv_text(header, rows):
        import io
        s = io.StringIO()
        w = csv.writer(s, lineterminator="\n")
        w.writerow(header)
        w.writerows(rows)
        return s.getvalue()

    write("trials.csv", csv_text(["trial", "generation", "modules"] + [f"L{i + 1}" for i in range(n)]
                                 + ["e_task", "e_design", "elapsed_s"], trials))
    write("history.csv", csv_text(["elapsed_s", "trials", "evaluations", "hypervolume"], history))
    write("front.json", archive.to_json("optuna", a.seed, wall, len(trials)))
    print(f"optuna peer: {problem.name}, seed {a.seed}: {len(trials)} trials in {wall:.1f} s "
          f"({len(trials) / wall:.0f} trials/s; evaluation {eval_time[0]:.1f} s, "
          f"sampler and bookkeeping {wall - eval_time[0]:.1f} s), front {len(archive)} designs, "
          f"hypervolume {archive.hypervolume():.4f}")


if __name__ == "__main__":
    main()
