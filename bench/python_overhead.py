#!/usr/bin/env python3
"""Overhead of the Python package: a Mariner turn from Python against the C++ benchmarks.

The C++ benchmarks (bench/shipfit_bench.cc) run the 700 s Mariner turning circle with
Dormand-Prince rtol 1e-6: BM_MarinerTurn35 without output, BM_MarinerTurn35Run as `shipfit
simulate` and shipfit.simulate() run it (RunManoeuvre: samples, the run file's comments, the
characteristics, RUN.json). The overhead of Python is `python` against `cpp_run`: the same work.
This script times, alternately with the benchmark binary (the machine may be loaded: medians of
several rounds are reported):

  cpp      BM_MarinerTurn35 of shipfit_bench (Google Benchmark, real time per iteration)
  cpp_run  BM_MarinerTurn35Run of shipfit_bench
  binding  the same library call through the extension (shipfit._shipfit._time_simulate: store
           off, no characteristics): the cost of one Python -> C++ call with the GIL released
  run      the same call storing the samples and computing the characteristics, in C++
  python   shipfit.simulate(db, manoeuvre="turn:35", duration=700): what a user calls (workflow,
           run file comments, RUN.json dict, numpy arrays)

Usage (docs/performance.md, "Python"):
  PYTHONPATH=build/python /usr/bin/python3 bench/python_overhead.py --bench build/bench/shipfit_bench
"""
import argparse
import json
import statistics
import subprocess
import sys
import time

import shipfit


def cpp_us(bench, name="BM_MarinerTurn35"):
    out = subprocess.run(
        [bench, f"--benchmark_filter=^{name}$", "--benchmark_format=json", "--benchmark_min_time=0.5"],
        check=True, capture_output=True, text=True,
    ).stdout
    (b,) = [b for b in json.loads(out)["benchmarks"] if b["name"] == name]
    scale = {"ns": 1e-3, "us": 1.0, "ms": 1e3}[b["time_unit"]]
    return b["real_time"] * scale


def python_us(db, n):
    best = []
    for _ in range(3):
        t0 = time.perf_counter()
        for _ in range(n):
            shipfit.simulate(db, manoeuvre="turn:35", duration=700.0)
        best.append((time.perf_counter() - t0) / n * 1e6)
    return min(best)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--bench", required=True, help="the shipfit_bench binary")
    parser.add_argument("--ship", default="coefficients/mariner.xml")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--n", type=int, default=300, help="simulations per Python timing")
    args = parser.parse_args()
    db = shipfit.Database.load(args.ship)
    shipfit.simulate(db, manoeuvre="turn:35", duration=700.0)  # warm-up
    rows = {"cpp": [], "cpp_run": [], "binding": [], "run": [], "python": []}
    for k in range(args.rounds):
        rows["cpp"].append(cpp_us(args.bench))
        rows["cpp_run"].append(cpp_us(args.bench, "BM_MarinerTurn35Run"))
        rows["binding"].append(min(shipfit._shipfit._time_simulate(db, "turn:35", 700.0, args.n, False, False)
                                   for _ in range(3)) * 1e6)
        rows["run"].append(min(shipfit._shipfit._time_simulate(db, "turn:35", 700.0, args.n, True, True)
                               for _ in range(3)) * 1e6)
        rows["python"].append(python_us(db, args.n))
        print(f"round {k + 1}: " + ", ".join(f"{name} {v[-1]:.1f} us" for name, v in rows.items()), flush=True)
    med = {name: statistics.median(v) for name, v in rows.items()}
    print(f"\nmedians of {args.rounds} rounds (Mariner turn:35, 700 s, dopri 1e-6):")
    for name, value in med.items():
        print(f"  {name:8s} {value:8.1f} us  ({(value / med['cpp'] - 1) * 100:+.1f} % vs BM_MarinerTurn35, "
              f"{(value / med['cpp_run'] - 1) * 100:+.1f} % vs BM_MarinerTurn35Run)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
