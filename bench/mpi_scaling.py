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
            # The next batch's first job sent after this batch's last reply: a
            # spare it takes over was sent before (the hybrid that plans ahead).
            last = max(r for _, _, r in jobs)
            serial += min((s for _, s, _ in batches[i + 1] if s >= last), default=last) - last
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


def dispatch(jobs, free, clock, message_s, latency_s, until=None):
    """Rank 0 hands `jobs` (durations) out one message at a time, each to the
    worker free first; with `until`, only while a worker frees by then (the
    spares: a worker takes one when no required job is left, up to the
    batch's last reply). Returns rank 0's clock, the jobs not started, the
    worker time they take, the last one's end and how many were sent."""
    left, work, last, sent = list(jobs), 0.0, clock, 0
    while left:
        w = min(range(len(free)), key=free.__getitem__)
        if until is not None and free[w] > until:
            break
        clock = max(clock, free[w]) + message_s
        d = left.pop(0)
        free[w] = clock + latency_s + d
        work, last, sent = work + d, max(last, free[w]), sent + 1
    return clock, left, work, last, sent


def simulate_ahead(k, durations, serial_per_structure, screen_per_structure, message_s, latency_s,
                   generations, rng):
    """The hybrid that plans a generation ahead (solver/search/hybrid.cpp): per
    generation g, rank 0's serial work (taking g - 1's replies, breeding),
    then the screening of g + 1 (its 2k chunks on the workers free first,
    rank 0 waiting for the last chunk), then g's solves not started yet, with
    g + 1's as spares: a worker free before g's last reply takes one, and so
    does every worker free at that reply; a spare started is not run again.
    Workers go on while rank 0 works; one that finishes then waits.
    Returns the wall time, structures, rank 0 busy time and worker time."""
    batch = max(8, 4 * k)
    structure_jobs = durations.get(1) or [0.0]
    chunk = screen_per_structure * batch / (2 * k)
    free, clock, busy, work, solved = [0.0] * k, 0.0, 0.0, 0.0, 0
    now = [rng.choice(structure_jobs) for _ in range(batch)]
    ahead_end = 0.0  # when the last of g's solves started ahead (as g - 1's spares) ends
    for _ in range(generations):
        serial = serial_per_structure * batch
        clock, busy = clock + serial, busy + serial
        clock, _, used, last, sent = dispatch([chunk] * (2 * k), free, clock, message_s, latency_s)
        clock, work, busy = max(clock, last), work + used, busy + sent * message_s
        clock, _, used, end, sent = dispatch(now, free, clock, message_s, latency_s)
        work, busy = work + used, busy + sent * message_s
        end = max(end, ahead_end)  # g's last reply
        nxt = [rng.choice(structure_jobs) for _ in range(batch)]
        clock, now, used, ahead_end, sent = dispatch(nxt, free, clock, message_s, latency_s, until=end)
        clock, work, busy = max(clock, end) + message_s, work + used, busy + sent * message_s
        solved += batch
    return max(clock, max(free)), solved, busy, work


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("trace")
    ap.add_argument("--message-us", type=float, default=30.0, help="rank 0's cost per job (send + receive)")
    ap.add_argument("--latency-us", type=float, default=200.0, help="a job's round trip through an idle pool")
    ap.add_argument("--generations", type=int, default=40)
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--serial-ms", type=float, help="rank 0's serial time per structure, instead of the trace's")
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
    if a.serial_ms is not None:
        serial = a.serial_ms * 1e-3
        print(f"rank 0 serial taken as {a.serial_ms:.2f} ms per structure (--serial-ms)")
    print()
    print("| workers | generational: jobs/s | efficiency | rank 0 busy | ahead: jobs/s | efficiency | rank 0 busy "
          "| workers busy |")
    print("|---:|---:|---:|---:|---:|---:|---:|---:|")
    base = {}
    bend = {}
    for k in (1, 2, 3, 4, 6, 8, 12, 16, 24, 32, 48, 64, 96, 128, 192, 256):
        cells = [str(k)]
        for name, model in (("generational", simulate), ("ahead", simulate_ahead)):
            wall, solved, busy, *work = model(k, durations, serial, screens, a.message_us * 1e-6, latency,
                                              a.generations, random.Random(a.seed))
            rate = solved / wall
            base.setdefault(name, rate)
            eff = rate / base[name] / k
            if eff < 0.5:
                bend.setdefault(name, k)
            cells += [f"{rate:.1f}", f"{100 * eff:.0f} %", f"{100 * busy / wall:.0f} %"]
            if work:
                cells.append(f"{100 * work[0] / (k * wall):.0f} %")
        print("| " + " | ".join(cells) + " |")
    print()
    for name in ("generational", "ahead"):
        print(f"{name}: efficiency falls below 50 % at {bend[name]} workers" if name in bend
              else f"{name}: efficiency stays above 50 % to 256 workers")


if __name__ == "__main__":
    main()
