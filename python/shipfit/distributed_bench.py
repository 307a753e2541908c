"""Scale figures of shipfit.distributed (docs/performance.md, "Distributed"): Monte-Carlo Mariner
turns and a fleet of fits on a local Dask cluster of 1 and of 2 worker processes (127.0.0.1), the
scheduler's overhead per task, and the overhead against the chunk size.

    PYTHONPATH=build/python /usr/bin/python3 -m shipfit.distributed_bench --turns 20000 --jobs 200

Keep the counts small on a shared machine; the figures extrapolate linearly (the work is
embarrassingly parallel, the overhead per task is constant).
"""

from __future__ import annotations

import argparse
import json
import logging
import os
import sys
import time
from typing import Any, Dict, List

import shipfit.distributed as sd


def _noop(i: int) -> int:
    return i


def _cluster(workers: int):
    from distributed import Client

    cluster = sd.local_cluster(workers, silence_logs=logging.ERROR)
    client = Client(cluster)
    client.wait_for_workers(workers, timeout=120)
    return cluster, client


def _fleet_jobs(source: str, count: int) -> List[Dict[str, Any]]:
    trials = [os.path.join(source, "trials", "mariner", f) for f in
              ("zigzag10.csv", "zigzag20.csv", "turn35.csv", "turn-35.csv")]
    ship = os.path.join(source, "coefficients", "mariner.xml")
    return [{"name": f"job{i}", "ship": ship, "trials": [trials[i % 4]], "free": "Nr,Nv,Nd", "shooting": "single"}
            for i in range(count)]


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m shipfit.distributed_bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--source", default=os.environ.get("SHIPFIT_SOURCE_DIR", "."), help="the repository root")
    parser.add_argument("--turns", type=int, default=20000, help="Monte-Carlo samples (Mariner turn:35)")
    parser.add_argument("--chunk", type=int, default=1000, help="samples per task")
    parser.add_argument("--jobs", type=int, default=200, help="fleet jobs (Mariner, 3 coefficients, one trial)")
    parser.add_argument("--jobs-per-task", type=int, default=4, help="fleet jobs per task of the batched run")
    parser.add_argument("--noop", type=int, default=500, help="empty tasks for the overhead per task")
    parser.add_argument("--scan", default="25,100,250,1000", help="chunk sizes for the overhead scan (2 workers)")
    parser.add_argument("--scan-turns", type=int, default=4000, help="samples per point of the scan")
    parser.add_argument("--workers", default="1,2")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args(argv)
    ship = os.path.join(args.source, "coefficients", "mariner.xml")
    mc = dict(manoeuvre="turn:35", sigma=0.05, seed=1)
    out: Dict[str, Any] = {"turns": args.turns, "chunk": args.chunk, "jobs": args.jobs, "runs": {}}

    def log(text: str) -> None:
        sys.stderr.write(text + "\n")
        sys.stderr.flush()

    # In-process references: the same tasks, serially.
    t = {}
    t0 = time.perf_counter()
    serial_mc = sd.uncertainty(ship, samples=args.turns, chunk_size=args.chunk, timing=t, **mc)
    out["serial_mc_s"] = time.perf_counter() - t0
    out["serial_mc_cpu_s"] = t["cpu_s"]
    log(f"serial MC: {args.turns} turns {out['serial_mc_s']:.2f} s ({1e6 * out['serial_mc_s'] / args.turns:.0f} us/turn, "
        f"CPU {out['serial_mc_cpu_s']:.2f} s)")
    jobs = _fleet_jobs(args.source, args.jobs)
    t0 = time.perf_counter()
    serial_fleet = sd.fit_many(jobs, timing=t)
    out["serial_fleet_s"] = time.perf_counter() - t0
    out["serial_fleet_cpu_s"] = t["cpu_s"]
    log(f"serial fleet: {args.jobs} fits {out['serial_fleet_s']:.2f} s ({1e3 * out['serial_fleet_s'] / args.jobs:.1f} ms/fit, "
        f"CPU {out['serial_fleet_cpu_s']:.2f} s)")

    for workers in [int(w) for w in args.workers.split(",")]:
        cluster, client = _cluster(workers)
        try:
            run: Dict[str, Any] = {}
            timing: Dict[str, Any] = {}
            sd._run("noop", _noop, [(i,) for i in range(args.noop)], client, 1, False, timing)
            run["noop_ms_per_task"] = 1e3 * timing["wall_s"] / args.noop
            t0 = time.perf_counter()
            result = sd.uncertainty(ship, samples=args.turns, chunk_size=args.chunk, client=client, timing=timing, **mc)
            run["mc_s"] = time.perf_counter() - t0
            run["mc_equal_serial"] = result == serial_mc
            run["mc_timing"] = {k: v for k, v in timing.items() if k != "per_task"}
            t0 = time.perf_counter()
            fleet = sd.fit_many(jobs, client=client, timing=timing)
            run["fleet_s"] = time.perf_counter() - t0
            run["fleet_ok"] = sum(r["ok"] for r in fleet)
            run["fleet_values_equal_serial"] = [[c["value"] for c in r["report"]["coefficients"]] for r in fleet] == \
                [[c["value"] for c in r["report"]["coefficients"]] for r in serial_fleet]
            run["fleet_timing"] = {k: v for k, v in timing.items() if k != "per_task"}
            if args.jobs_per_task > 1:
                t0 = time.perf_counter()
                fleet = sd.fit_many(jobs, client=client, timing=timing, jobs_per_task=args.jobs_per_task)
                run["fleet_batched_s"] = time.perf_counter() - t0
                run["fleet_batched_timing"] = {k: v for k, v in timing.items() if k != "per_task"}
                log(f"  fleet, {args.jobs_per_task} jobs per task: {run['fleet_batched_s']:.2f} s, efficiency "
                    f"{timing['efficiency']:.3f}, {timing['overhead_ms_per_task']:.1f} ms/task elsewhere")
            if workers == 2 and args.scan:
                run["scan"] = []
                for size in [int(s) for s in args.scan.split(",")]:
                    sd.uncertainty(ship, samples=args.scan_turns, chunk_size=size, client=client, timing=timing, **mc)
                    run["scan"].append({"chunk": size, "tasks": timing["tasks"], "wall_s": timing["wall_s"],
                                        "task_ms": timing["task_ms"]["mean"],
                                        "overhead_ms_per_task": timing["overhead_ms_per_task"],
                                        "efficiency": timing["efficiency"]})
                    log(f"  chunk {size}: {timing['tasks']} tasks, {timing['wall_s']:.2f} s, efficiency "
                        f"{timing['efficiency']:.3f}, {timing['overhead_ms_per_task']:.1f} ms/task elsewhere")
            out["runs"][workers] = run
            log(f"{workers} worker(s): noop {run['noop_ms_per_task']:.2f} ms/task; MC {run['mc_s']:.2f} s "
                f"(efficiency {run['mc_timing']['efficiency']:.3f}, CPU share {run['mc_timing']['cpu_share']:.2f}, "
                f"equal serial: {run['mc_equal_serial']}); fleet {run['fleet_s']:.2f} s (efficiency "
                f"{run['fleet_timing']['efficiency']:.3f}, CPU share {run['fleet_timing']['cpu_share']:.2f}, "
                f"{run['fleet_ok']} ok)")
        finally:
            client.close()
            cluster.close()
    runs = out["runs"]
    if 1 in runs and 2 in runs:
        out["mc_throughput_ratio"] = runs[1]["mc_s"] / runs[2]["mc_s"]
        out["fleet_throughput_ratio"] = runs[1]["fleet_s"] / runs[2]["fleet_s"]
        log(f"2 vs 1 worker: MC x{out['mc_throughput_ratio']:.2f}, fleet x{out['fleet_throughput_ratio']:.2f}")
        if "fleet_batched_s" in runs[1] and "fleet_batched_s" in runs[2]:
            out["fleet_batched_throughput_ratio"] = runs[1]["fleet_batched_s"] / runs[2]["fleet_batched_s"]
            log(f"  fleet batched: x{out['fleet_batched_throughput_ratio']:.2f}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    from shipfit.distributed_bench import main as _main

    sys.exit(_main())
