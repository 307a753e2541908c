#!/usr/bin/env python3
"""1 000 Mariner turns from 1 and from 2 Python threads: wall time and CPU utilisation.

shipfit.simulate() releases the GIL while the library simulates, so simulations from several
Python threads run on several cores. CPU utilisation = (user + system CPU time of the process) /
wall time: 1.0 is one busy core, 2.0 two.

Usage (docs/performance.md, "Python"):
  PYTHONPATH=build/python /usr/bin/python3 bench/python_threads.py [--n 1000] [--rounds 3]
"""
import argparse
import os
import statistics
import sys
import threading
import time

import shipfit


def run(db, n, threads, manoeuvre):
    per = [n // threads + (1 if i < n % threads else 0) for i in range(threads)]
    results = [[] for _ in range(threads)]

    def work(i):
        for _ in range(per[i]):
            results[i].append(shipfit.simulate(db, manoeuvre=manoeuvre).characteristics["tactical_diameter_m"])

    workers = [threading.Thread(target=work, args=(i,)) for i in range(threads)]
    c0, t0 = os.times(), time.perf_counter()
    for w in workers:
        w.start()
    for w in workers:
        w.join()
    wall = time.perf_counter() - t0
    c1 = os.times()
    cpu = (c1.user - c0.user) + (c1.system - c0.system)
    return wall, cpu / wall, [d for r in results for d in r]


def gil_check(db, manoeuvre, seconds=2.0):
    """Pure-Python counting in one thread while another simulates, against counting alone.

    If simulate() held the GIL, the counter would stop for each whole simulation (about 1 ms, far
    beyond the interpreter's 5 ms switch interval only at the boundaries): its rate would drop to
    the share of time the simulating thread spends in Python. Released, the counter keeps the rate
    the operating system gives it. A second Python thread doing pure-Python work is the control
    (the two then take turns at the GIL: about half the rate).
    """
    def rate(background):
        stop = threading.Event()
        count = [0]

        def counter():
            n = 0
            while not stop.is_set():
                n += 1
            count[0] = n

        worker = threading.Thread(target=background, args=(stop,)) if background else None
        c = threading.Thread(target=counter)
        if worker:
            worker.start()
        c.start()
        time.sleep(seconds)
        stop.set()
        c.join()
        if worker:
            worker.join()
        return count[0] / seconds

    def simulating(stop):
        while not stop.is_set():
            shipfit.simulate(db, manoeuvre=manoeuvre)

    def python_loop(stop):
        x = 0
        while not stop.is_set():
            x += 1

    alone = rate(None)
    return rate(simulating) / alone, rate(python_loop) / alone


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--ship", default="coefficients/mariner.xml")
    parser.add_argument("--manoeuvre", default="turn:35")
    parser.add_argument("--n", type=int, default=1000)
    parser.add_argument("--rounds", type=int, default=3)
    args = parser.parse_args()
    db = shipfit.Database.load(args.ship)
    reference = shipfit.simulate(db, manoeuvre=args.manoeuvre).characteristics["tactical_diameter_m"]
    walls = {1: [], 2: []}
    utils = {1: [], 2: []}
    for k in range(args.rounds):
        for threads in (1, 2):
            wall, util, values = run(db, args.n, threads, args.manoeuvre)
            assert len(values) == args.n and all(v == reference for v in values)
            walls[threads].append(wall)
            utils[threads].append(util)
            print(f"round {k + 1}, {threads} thread(s): {wall:.3f} s wall, CPU utilisation {util:.2f}", flush=True)
    w1, w2 = statistics.median(walls[1]), statistics.median(walls[2])
    print(f"\n{args.n} x {args.manoeuvre}, medians of {args.rounds} rounds on {os.cpu_count()} cores:")
    print(f"  1 thread : {w1:.3f} s wall ({w1 / args.n * 1e6:.0f} us each), CPU utilisation "
          f"{statistics.median(utils[1]):.2f}")
    print(f"  2 threads: {w2:.3f} s wall, CPU utilisation {statistics.median(utils[2]):.2f}, speed-up {w1 / w2:.2f}")
    with_sim, with_python = gil_check(db, args.manoeuvre)
    print(f"  GIL: a pure-Python counter keeps {with_sim:.2f} of its rate while another thread simulates "
          f"(control, another pure-Python thread: {with_python:.2f})")
    return 0


if __name__ == "__main__":
    sys.exit(main())
