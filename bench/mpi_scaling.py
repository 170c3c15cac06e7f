#!/usr/bin/python3
"""How far the MPI pool scales: a model of K = 1..256 workers fed by a real
run's job trace.

A run under mpirun with RDOPT_MPI_TRACE=FILE writes one line per job (batch,
job, kind, rank, sent and replied times, bytes). From it this script takes

  * every job's duration on its worker (replied - sent, less the measured
    per-job messaging cost), by kind (1 structure solve, 3 screen, 4 trials);
  * rank 0's serial time per batch: the gap between a batch's last reply and
    the next batch's first job (breeding, ranking, the archive, the store);
  * the messaging cost per job on rank 0 and the latency per job (a job's
    round trip through an idle pool, bench/mpi_pool_bench).

and simulates a hybrid run's generations for K workers: a generation holds
4K structure solves (the hybrid's batch, HybridOptions::batch) and its
screens, whose work grows with the structures screened (6 per solve); rank 0
hands the jobs out one message at a time (each costs it `--message-us`), a
worker takes the next job when it is free, and the generation ends with its
last reply; then rank 0's serial work for the generation, which grows with
the structures it takes (its measured time per structure). Job durations
are drawn from the trace's (seeded, with replacement).

It prints structure jobs (solves, fills, polishes) per second, the speed-up over one worker, the
efficiency and rank 0's busy share for each K, and where the curve bends
(efficiency below 50 %).

  /usr/bin/python3 bench/mpi_scaling.py TRACE.csv [--message-us 30] [--latency-us 200]
"""
import argparse
import csv
import random
import statistics
import sys
from collections import defaultdict


def read_trace(path):
    batches = defaultdict(list)
    with open(path) as f:
        for row in csv.DictReader(f):
            batches[int(row["batch"])].append(
                (int(row["kind"]), float(row["sent_s"]), float(row["replied_s"])))
    return [batches[b] for b in sorted(batches)]


def measure(batches, latency_s):
    """Durations by kind, rank 0's serial time per structure, screens per structure."""
    durations = defaultdict(list)
    serial, structures, screen_work = 0.0, 0, 0.0
    for i, jobs in enumerate(batches):
        for kind, sent, replied in jobs:
            durations[kind].append(max(replied - sent - latency_s, 0.0))
            structures += kind == 1
            if kind == 3:
                screen_work += max(replied - sent - latency_s, 0.0)
        if i + 1 < len(batches):
            gap = min(s for _, s, _ in batches[i + 1]) - max(r for _, _, r in jobs)
            serial += max(gap, 0.0)
    return durations, serial / max(structures, 1), screen_work / max(structures, 1), structures


def simulate(k, durations, serial_per_structure, screen_per_structure, message_s, latency_s,
             generations, rng):
    """Wall time, structures, rank 0 busy time of `generations` generations on k workers."""
    wall, busy, solved = 0.0, 0.0, 0
    structure_jobs = durations.get(1) or [0.0]
    for _ in range(generations):
        batch = max(8, 4 * k)
        # The screens first (2k chunks sharing the generation's screening work), then the solves.
        chunk = screen_per_structure * batch / (2 * k)
        for jobs in ([chunk] * (2 * k), [rng.choice(structure_jobs) for _ in range(batch)]):
            free = [wall] * k  # when each worker is next free
            clock = wall       # rank 0's own clock: it sends one message at a time
            for d in jobs:
                w = min(range(k), key=free.__getitem__)
                clock = max(clock, free[w]) + message_s
                free[w] = clock + latency_s + d
                busy += message_s
            wall = max(free) + message_s  # the last reply, taken
        serial = serial_per_structure * batch
        wall += serial
        busy += serial
        solved += batch
    return wall, solved, busy


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("--message-us", type=float, default=30.0, help="rank 0's cost per job (send + receive)")
    ap.add_argument("--latency-us", type=float, default=200.0, help="a job's round trip through an idle pool")
    ap.add_argument("--generations", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    batches = read_trace(a.trace)
    if not batches:
        sys.exit(f"{a.trace}: no jobs")
    latency = a.latency_us * 1e-6
    durations, serial, screens, structures = measure(batches, latency)
    print(f"trace {a.trace}: {len(batches)} batches, {structures} structure solves "
          f"(median {1e3 * statistics.median(durations[1]):.1f} ms, mean {1e3 * statistics.mean(durations[1]):.1f} ms)"
          if durations.get(1) else f"trace {a.trace}: {len(batches)} batches")
    print(f"rank 0 serial {1e3 * serial:.2f} ms per structure solved; screening {1e3 * screens:.2f} ms of "
          f"worker time per structure solved; {a.message_us:.0f} us per message, {a.latency_us:.0f} us latency")
    print()
    print("| workers | structure jobs/s | speed-up | efficiency | rank 0 busy |")
    print("|---:|---:|---:|---:|---:|")
    base = None
    bend = None
    for k in (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256):
        wall, solved, busy = simulate(k, durations, serial, screens, a.message_us * 1e-6, latency,
                                      a.generations, random.Random(a.seed))
        rate = solved / wall
        base = base or rate
        eff = rate / base / k
        if bend is None and eff < 0.5:
            bend = k
        print(f"| {k} | {rate:.1f} | {rate / base:.2f} | {100 * eff:.0f} % | {100 * busy / wall:.0f} % |")
    print()
    print(f"efficiency falls below 50 % at {bend} workers" if bend else "efficiency stays above 50 % to 256 workers")


if __name__ == "__main__":
    main()
