"""Scale figures of shipfit.distributed (docs/performance.md, "Distributed"): Monte-Carlo Mariner
turns and a fleet of fits in this process (serial), on a local Dask cluster of 1 and of 2 worker
processes (127.0.0.1), run alternately for a few rounds (the best round of each counts: the
machine may be shared), plus the scheduler's overhead per task and the overhead against the chunk
size.

    PYTHONPATH=build/python /usr/bin/python3 -m shipfit.distributed_bench --turns 10000 --jobs 200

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
from typing import Any, Callable, Dict, List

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


def _measure(run: Callable[[Dict[str, Any]], Any]) -> Dict[str, Any]:
    timing: Dict[str, Any] = {}
    t0 = time.perf_counter()
    result = run(timing)
    return {"s": time.perf_counter() - t0, "result": result,
            "timing": {k: v for k, v in timing.items() if k != "per_task"}}


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(prog="python3 -m shipfit.distributed_bench", description=__doc__.split("\n\n")[0])
    parser.add_argument("--source", default=os.environ.get("SHIPFIT_SOURCE_DIR", "."), help="the repository root")
    parser.add_argument("--turns", type=int, default=10000, help="Monte-Carlo samples (Mariner turn:35, 5 %% on all)")
    parser.add_argument("--chunk", type=int, default=1000, help="samples per task")
    parser.add_argument("--jobs", type=int, default=200, help="fleet jobs (Mariner, 3 coefficients, one trial)")
    parser.add_argument("--jobs-per-task", type=int, default=4, help="fleet jobs per task of the batched runs")
    parser.add_argument("--rounds", type=int, default=3, help="alternating rounds; the best of each counts")
    parser.add_argument("--noop", type=int, default=500, help="empty tasks for the overhead per task")
    parser.add_argument("--scan", default="25,100,250,1000", help="chunk sizes for the overhead scan (2 workers)")
    parser.add_argument("--scan-turns", type=int, default=4000, help="samples per point of the scan")
    parser.add_argument("--cases", default="mc,fleet,fleet batched", help="which of mc, fleet, fleet batched")
    parser.add_argument("--targets", default="serial,1 worker,2 workers",
                        help="where the cases run: serial (this process), 1 worker, 2 workers")
    parser.add_argument("--json", help="write the figures here")
    args = parser.parse_args(argv)
    ship = os.path.join(args.source, "coefficients", "mariner.xml")
    mc = dict(manoeuvre="turn:35", sigma=0.05, seed=1, samples=args.turns, chunk_size=args.chunk)
    jobs = _fleet_jobs(args.source, args.jobs)

    def log(text: str) -> None:
        sys.stderr.write(text + "\n")
        sys.stderr.flush()

    clusters = {w: _cluster(w) for w in (1, 2)}
    targets = [t.strip() for t in args.targets.split(",")]
    where: Dict[str, Any] = {name: client for name, client in
                             (("serial", None), ("1 worker", clusters[1][1]), ("2 workers", clusters[2][1]))
                             if name in targets}
    best: Dict[str, Dict[str, Any]] = {}
    reference: Dict[str, Any] = {}
    equal = {"mc": True, "fleet": True}
    try:
        for r in range(args.rounds):
            for name, client in where.items():
                cases = {
                    "mc": lambda t, c=client: sd.uncertainty(ship, client=c, timing=t, **mc),
                    "fleet": lambda t, c=client: sd.fit_many(jobs, client=c, timing=t),
                    "fleet batched": lambda t, c=client: sd.fit_many(jobs, client=c, timing=t,
                                                                     jobs_per_task=args.jobs_per_task),
                }
                for case, run in cases.items():
                    if case not in args.cases.split(","):
                        continue
                    m = _measure(run)
                    load = os.getloadavg()[0]
                    if case == "mc":
                        equal["mc"] &= reference.setdefault("mc", m["result"]) == m["result"]
                    else:
                        values = [[c["value"] for c in j["report"]["coefficients"]] for j in m["result"]]
                        equal["fleet"] &= reference.setdefault("fleet", values) == values
                    key = f"{case} | {name}"
                    t = m["timing"]
                    log(f"round {r + 1} {key}: {m['s']:.2f} s, {t['tasks']} tasks, efficiency {t['efficiency']:.3f}, "
                        f"CPU share {t['cpu_share']:.2f}, {t['overhead_ms_per_task']:.1f} ms/task elsewhere, "
                        f"load {load:.2f}")
                    if key not in best or m["s"] < best[key]["s"]:
                        best[key] = {"s": m["s"], "timing": t, "load": load, "round": r + 1}
        client = clusters[2][1]
        noop: Dict[str, Any] = {}
        for w, (_, c) in clusters.items() if args.noop else ():
            timing: Dict[str, Any] = {}
            sd._run("noop", _noop, [(i,) for i in range(args.noop)], c, 1, False, timing)
            noop[w] = 1e3 * timing["wall_s"] / args.noop
            log(f"noop, {w} worker(s): {noop[w]:.2f} ms per task")
        scan = []
        for size in [int(s) for s in args.scan.split(",") if s]:
            timing = {}
            sd.uncertainty(ship, manoeuvre="turn:35", sigma=0.05, seed=1, samples=args.scan_turns, chunk_size=size,
                           client=client, timing=timing)
            scan.append({"chunk": size, "tasks": timing["tasks"], "wall_s": timing["wall_s"],
                         "task_ms": timing["task_ms"]["mean"], "overhead_ms_per_task": timing["overhead_ms_per_task"],
                         "efficiency": timing["efficiency"], "cpu_share": timing["cpu_share"]})
            log(f"scan chunk {size}: {timing['tasks']} tasks of {timing['task_ms']['mean']:.0f} ms, "
                f"{timing['wall_s']:.2f} s, efficiency {timing['efficiency']:.3f}, CPU share {timing['cpu_share']:.2f}")
    finally:
        for cluster, client in clusters.values():
            client.close()
            cluster.close()
    out: Dict[str, Any] = {"turns": args.turns, "chunk": args.chunk, "jobs": args.jobs,
                           "jobs_per_task": args.jobs_per_task, "rounds": args.rounds, "best": best,
                           "equal_serial": equal, "noop_ms_per_task": noop, "scan": scan}
    for case in args.cases.split(","):
        if any(f"{case} | {n}" not in best for n in ("serial", "1 worker", "2 workers")):
            one, two = (best[f"{case} | {n}"]["s"] for n in ("1 worker", "2 workers"))
            out[f"{case} ratio 2/1"] = one / two
            log(f"{case}: 1 worker {one:.2f} s, 2 workers {two:.2f} s: 2 vs 1 x{one / two:.2f}")
            continue
        s, one, two = (best[f"{case} | {n}"]["s"] for n in ("serial", "1 worker", "2 workers"))
        out[f"{case} ratio 2/1"] = one / two
        out[f"{case} ratio 2/serial"] = s / two
        log(f"{case}: serial {s:.2f} s, 1 worker {one:.2f} s, 2 workers {two:.2f} s: 2 vs 1 x{one / two:.2f}, "
            f"2 vs serial x{s / two:.2f}")
    log(f"equal to the serial results: {equal}")
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(out, f, indent=1)
    return 0


if __name__ == "__main__":
    from shipfit.distributed_bench import main as _main

    sys.exit(_main())
