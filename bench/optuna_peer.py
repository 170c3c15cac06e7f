#!/usr/bin/python3
"""The Optuna peer: the paper's search driven by Debian's python3-optuna (3.1)
NSGAIISampler with default settings, evaluating every trial through rdopt's own
evaluator (the `rdopt` Python module, python/rdopt_module.cpp).

It writes the same run files as `rdopt solve --method blackbox` (front.json in
SPEC's layout, trials.csv, history.csv), so one script compares the two:

  PYTHONPATH=build/python /usr/bin/python3 bench/optuna_peer.py \
      --problem problems/arm.yaml --trials 5000 --seed 1 --out runs/arm-optuna-1

Parameters as the paper's encoding (docs/spec.md): J1..JN categorical over
R P Y O S F, C1..CN uniform in [0, 1], L_i = L_min + (L_max - L_min) C_i.
Trials run one at a time (Optuna's sampler is the bottleneck, not evaluation).

Every --checkpoint-every trials (between trials) the study, its sampler's random
state and the run's records are pickled to OUT/checkpoint.pkl; the same command
on the same OUT resumes from there (the archive is rebuilt by re-evaluating the
trials, which is deterministic) and reaches the trials and the front of an
uninterrupted run. elapsed_s counts the search only: not the time the run was
stopped, not checkpointing, not the rebuild.
"""
import argparse
import csv
import os
import pickle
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
    ap.add_argument("--checkpoint-every", type=int, default=5000, metavar="N",
                    help="trials between checkpoints (0: none); a stopped run resumes from the last")
    a = ap.parse_args()

    def refuse(what):  # bad input: one line, exit code 2, nothing written
        print(f"optuna_peer: {what}", file=sys.stderr)
        sys.exit(2)

    if a.trials < 0 or a.time < 0 or a.checkpoint_every < 0:
        refuse("--trials, --time and --checkpoint-every must not be negative")
    if a.trials == 0 and a.time == 0:
        a.trials = 70000
    if os.path.exists(os.path.join(a.out, "front.json")):
        refuse(f"{a.out} already holds a run")
    try:
        problem = rdopt.load_problem(a.problem)
    except rdopt.ProblemError as e:
        refuse(str(e))
    os.makedirs(a.out, exist_ok=True)
    n = problem.num_modules
    bounds = {c: rdopt.length_bounds(c) for c in LETTERS}
    ik_seed = rdopt.ik_seed(a.seed)  # the IK seed rdopt's own baseline uses
    archive = rdopt.FrontArchive(problem)
    trials, history = [], []
    eval_time = [0.0]
    checkpoint = os.path.join(a.out, "checkpoint.pkl")
    # What a checkpoint must agree on to be resumed (the problem by content).
    run_key = {"problem": open(a.problem).read(), "trials": a.trials, "time": a.time, "seed": a.seed,
               "starts": a.starts}
    study, done_s = None, 0.0
    if os.path.exists(checkpoint):
        with open(checkpoint, "rb") as f:
            saved = pickle.load(f)
        if saved["run_key"] != run_key:
            refuse(f"{checkpoint}: a checkpoint of another run (problem, budget, seed or starts differ); "
                   "remove it or use another --out")
        study, trials, history = saved["study"], saved["trials"], saved["history"]
        eval_time[0], done_s = saved["eval_time"], saved["elapsed"]
        t0 = time.monotonic()
        for row in trials:  # the archive, rebuilt: evaluation is deterministic
            archive.offer(rdopt.evaluate(problem, row[2], row[3:3 + n], seed=ik_seed, starts=a.starts))
        print(f"optuna peer: resuming {a.out} at trial {len(trials)} ({done_s:.0f} s of search; archive rebuilt in "
              f"{time.monotonic() - t0:.0f} s)", file=sys.stderr, flush=True)
    start = time.monotonic()
    paused = [0.0]  # checkpointing, not search

    def clock():
        return done_s + time.monotonic() - start - paused[0]

    def objective(trial):
        types = [trial.suggest_categorical(f"J{i + 1}", LETTERS) for i in range(n)]
        cs = [trial.suggest_float(f"C{i + 1}", 0.0, 1.0) for i in range(n)]
        lengths = [bounds[t][0] + (bounds[t][1] - bounds[t][0]) * c for t, c in zip(types, cs)]
        t0 = time.monotonic()
        r = rdopt.evaluate(problem, " ".join(types), lengths, seed=ik_seed, starts=a.starts)
        eval_time[0] += time.monotonic() - t0
        archive.offer(r)
        elapsed = clock()
        trials.append([trial.number, trial.number // 50, " ".join(types), *lengths, r.e_task, r.e_design, elapsed])
        if len(trials) % 50 == 0:
            history.append([elapsed, len(trials), len(trials), archive.hypervolume()])
        if len(trials) % 5000 == 0:  # progress: 70,000 trials take the better part of an hour
            print(f"optuna peer: {len(trials)} trials, {elapsed:.0f} s, hypervolume {history[-1][3]:.4f}",
                  file=sys.stderr, flush=True)
        return r.e_task, r.e_design

    def save(study, _trial):
        # After a trial is told: the study holds no running trial, the sampler's state is its next.
        if not a.checkpoint_every or len(trials) % a.checkpoint_every:
            return
        t0 = time.monotonic()
        tmp = checkpoint + ".tmp"
        with open(tmp, "wb") as f:
            pickle.dump({"run_key": run_key, "study": study, "trials": trials, "history": history,
                         "eval_time": eval_time[0], "elapsed": clock()}, f, protocol=pickle.HIGHEST_PROTOCOL)
        os.replace(tmp, checkpoint)
        paused[0] += time.monotonic() - t0

    optuna.logging.set_verbosity(optuna.logging.WARNING)
    if study is None:
        sampler = optuna.samplers.NSGAIISampler(seed=a.seed)  # population 50, crossover 0.9, swap 0.5, mutation 1/12
        study = optuna.create_study(directions=["minimize", "minimize"], sampler=sampler)
    left = a.trials - len(trials) if a.trials > 0 else None
    timeout = a.time - done_s if a.time > 0 else None
    try:
        if (left is None or left > 0) and (timeout is None or timeout > 0):
            study.optimize(objective, n_trials=left, timeout=timeout, callbacks=[save])
    except KeyboardInterrupt:
        print(f"optuna peer: interrupted; the same command resumes from trial "
              f"{len(trials) // a.checkpoint_every * a.checkpoint_every if a.checkpoint_every else 0}",
              file=sys.stderr)
        sys.exit(130)
    wall = clock()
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
    if os.path.exists(checkpoint):
        os.remove(checkpoint)  # front.json marks the run done
    print(f"optuna peer: {problem.name}, seed {a.seed}: {len(trials)} trials in {wall:.1f} s "
          f"({len(trials) / wall:.0f} trials/s; evaluation {eval_time[0]:.1f} s, "
          f"sampler and bookkeeping {wall - eval_time[0]:.1f} s), front {len(archive)} designs, "
          f"hypervolume {archive.hypervolume():.4f}")


if __name__ == "__main__":
    main()
