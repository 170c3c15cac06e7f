#!/usr/bin/python3
"""The black box's NSGA-II survival against Optuna 3.1's own code: for populations
with and without duplicate objective values, rdopt.nsga2_elite (solver/nsga2.cpp)
must return the same survivors in the same order as
NSGAIISampler._select_elite_population, ties included.

usage: PYTHONPATH=build/python /usr/bin/python3 tests/python/nsga2_optuna_test.py
"""
import datetime
import random
import sys

import rdopt

try:
    import optuna
    from optuna.samplers.nsgaii import _sampler as nsga2_sampler
except ImportError:
    print("SKIP: python3-optuna is not installed; the survival is not compared with Optuna's")
    sys.exit(0)

optuna.logging.set_verbosity(optuna.logging.WARNING)
STUDY = optuna.create_study(directions=["minimize", "minimize"])
failures = []


def optuna_elite(points, size):
    now = datetime.datetime.now()
    population = [optuna.trial.FrozenTrial(number=i, trial_id=i, state=optuna.trial.TrialState.COMPLETE,
                                           value=None, values=list(p), datetime_start=now, datetime_complete=now,
                                           params={}, distributions={}, user_attrs={}, system_attrs={},
                                           intermediate_values={}) for i, p in enumerate(points)]
    sampler = optuna.samplers.NSGAIISampler(population_size=size)
    return [t.number for t in sampler._select_elite_population(STUDY, population)]


def index_order_elite(points, size):
    """What rdopt did before: ranks in index order, crowding ties broken by reversed
    index order. Only here to show that the cases below tell the two apart."""
    def dom(a, b):
        return a[0] <= b[0] and a[1] <= b[1] and a != b
    rest, elite = list(range(len(points))), []
    while rest and len(elite) < size:
        front = [i for i in rest if not any(dom(points[j], points[i]) for j in rest)]
        rest = [i for i in rest if i not in front]
        if len(elite) + len(front) < size:
            elite += front
            continue
        d = {i: 0.0 for i in front}
        for k in range(2):
            order = sorted(front, key=lambda i: points[i][k])
            lo, hi = points[order[0]][k], points[order[-1]][k]
            if lo == hi:
                continue
            vs = [-float("inf")] + [points[i][k] for i in order] + [float("inf")]
            for j, i in enumerate(order):
                d[i] += (0.0 if vs[j] == vs[j + 2] else vs[j + 2] - vs[j]) / (hi - lo)
        cut = sorted(front, key=lambda i: d[i])[::-1]
        elite += cut[:size - len(elite)]
    return elite


def case(name, points, size):
    want = optuna_elite(points, size)
    got = list(rdopt.nsga2_elite(points, size))
    if got != want:
        failures.append(f"{name}: rdopt {got[:12]}... != Optuna {want[:12]}...")
    return got != index_order_elite(points, size)


rng = random.Random(11)
told_apart = 0
for trial in range(40):
    # Children then parents, as the sampler pools them: 50 + 50 -> 50.
    n_distinct = rng.choice([5, 12, 30, 100])
    pool = [(rng.randint(0, 9) / 4, rng.randint(0, 9) / 4) for _ in range(n_distinct)]
    points = [rng.choice(pool) for _ in range(100)]
    told_apart += case(f"duplicates {trial} ({n_distinct} distinct)", points, 50)
for trial in range(20):
    points = [(rng.random(), rng.random()) for _ in range(100)]
    case(f"continuous {trial}", points, 50)
# A front larger than the population, with its extremes repeated (infinite-distance ties).
points = [(x / 10, 1 - x / 10) for x in range(11)] * 3 + [(2.0, 2.0)] * 5
told_apart += case("repeated front", points, 20)
case("one point", [(1.0, 1.0)] * 8, 4)
case("all kept", [(0.0, 1.0), (1.0, 0.0), (2.0, 2.0)], 3)

if told_apart == 0:
    failures.append("no case tells Optuna's tie order from an index-order one: the test cannot fail")
for f in failures:
    print("FAIL", f)
print(f"{'FAILED' if failures else 'OK'}: {63 - len(failures)} of 63 populations as Optuna selects them "
      f"({told_apart} where an index-order tie break would differ)")
sys.exit(1 if failures else 0)
