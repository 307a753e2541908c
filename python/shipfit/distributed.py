"""shipfit.distributed: cross-validation, fleets, sweeps and Monte Carlo on a Dask cluster.

Every function takes ``client=``: a ``dask.distributed.Client`` (or a scheduler address
``"tcp://HOST:PORT"``), or ``None`` to run the same tasks in this process (serially, or on
``local_threads`` threads: the library releases the GIL). The result does not depend on where the
tasks ran: ``client=None`` *is* the serial reference, and a cluster returns the same dicts and
DataFrames to the last digit (the tests check it on a ``LocalCluster`` of 2 worker processes;
the exception is the library's own: a fit's covariance-derived numbers, std_error and
correlation, differ by about 1e-14 relative between any two runs, serial ones included)::

    from dask.distributed import Client
    import shipfit.distributed as sd

    client = Client("tcp://head:8786")                       # or None: in this process
    cv = sd.crossval("coefficients/mariner.xml", trials, free="Nr,Nv", folds="loo", client=client)
    fleet = sd.fit_many([{"name": "a", "ship": "a.xml", "trials": ["a1.csv"], "free": "linear"}],
                        client=client)
    frame = sd.sweep("coefficients/mariner.xml", {"Nr": [-2e-3, -1.66e-3], "Nd": [-1.2e-3, -1.0e-3]},
                     ["turn:35", "zigzag:10/10"], client=client)
    uq = sd.uncertainty("coefficients/mariner.xml", "turn:35", samples=1_000_000, sigma=0.05,
                        seed=7, client=client)

Tasks carry file *contents* (the database XML, trial CSV bytes compressed with zlib, or a trial's
columns as float64 arrays), never paths: workers need no shared file system, only an importable
``shipfit`` of the same version (docs/distributed.md). A worker that dies is replaced and its
tasks are re-run by the scheduler; every task is deterministic and each result is taken once, by
its index, so nothing is lost or duplicated.

Command line: ``python3 -m shipfit.distributed JOB.json [--scheduler tcp://HOST:PORT]``
(docs/distributed.md).
"""

from __future__ import annotations

import argparse
import itertools
import json
import math
import os
import socket
import sys
import tempfile
import time
import uuid
import zlib
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

import shipfit
from shipfit import Database, InputError, Run, Trial

__all__ = ["crossval", "fit_many", "sweep", "uncertainty", "local_cluster", "main"]

#: Progress: False (silent), True (a progress line and the timing summary on stderr), or a
#: callable ``progress(done, total)`` called on the client as results arrive.
Progress = Union[bool, Callable[[int, int], Any]]


# ---- payloads: what a task carries ------------------------------------------------------------
def _read_bytes(path: str, kind: str) -> bytes:
    try:
        with open(path, "rb") as f:
            return f.read()
    except OSError:
        # The library's message for a file that cannot be read (it names the file and the reason).
        if kind == "trial":
            Trial.read(path)
        else:
            Database.load(path)
        raise


def _ship_payload(ship: Any) -> Dict[str, str]:
    """The database as text: {"xml", "path" (named in messages), "ship" (id, "" = first)}.

    ship: "FILE[#ID]", a Database, (Database, id) or a dict {"xml": TEXT, "path": NAME, "ship": ID}.
    """
    if isinstance(ship, Mapping) and "xml" in ship:
        return {"xml": str(ship["xml"]), "path": str(ship.get("path", "<xml>")), "ship": str(ship.get("ship", ""))}
    if isinstance(ship, Database):
        return {"xml": ship.to_xml(), "path": ship.path or "<Database>", "ship": ""}
    if isinstance(ship, tuple) and len(ship) == 2 and isinstance(ship[0], Database):
        return {"xml": ship[0].to_xml(), "path": ship[0].path or "<Database>", "ship": str(ship[1])}
    if isinstance(ship, (str, os.PathLike)):
        file, _, ship_id = os.fspath(ship).partition("#")
        return {"xml": _read_bytes(file, "ship").decode("utf-8"), "path": file, "ship": ship_id}
    raise InputError(
        "ship: expected a database path 'FILE[#ID]', a shipfit.Database, (Database, ship_id) or "
        "{'xml': TEXT, 'path': NAME}, got " + type(ship).__name__
    )


def _load_ship(payload: Mapping[str, str]) -> Tuple[Database, str]:
    return Database.parse(payload["xml"], payload["path"]), payload["ship"]


def _trial_payloads(trials: Any) -> List[Dict[str, Any]]:
    """Trials as compact bytes, named as shipfit.fit names them (the path, or trialN)."""
    if isinstance(trials, (str, os.PathLike, Trial, Run, Mapping)):
        trials = [trials]
    out = []
    for i, item in enumerate(trials):
        if isinstance(item, Mapping) and "csv" in item:  # {"csv": TEXT, "name": NAME}: contents given
            text = item["csv"].encode("utf-8") if isinstance(item["csv"], str) else bytes(item["csv"])
            out.append({"kind": "csv", "name": str(item.get("name", f"trial{i + 1}")), "data": zlib.compress(text)})
        elif isinstance(item, (str, os.PathLike)):
            path = os.fspath(item)
            out.append({"kind": "csv", "name": path, "data": zlib.compress(_read_bytes(path, "trial"))})
        elif isinstance(item, (Trial, Run)):
            trial = item.to_trial() if isinstance(item, Run) else item
            name = trial.name if trial.name not in ("", "arrays") else f"trial{i + 1}"
            columns = {k: np.ascontiguousarray(v, dtype=np.float64) for k, v in trial._trajectory.columns().items()}
            out.append({"kind": "columns", "name": name, "columns": columns, "comments": trial.comments,
                        "execute_time": trial.execute_time})
        else:
            raise InputError(f"trials[{i}]: expected a path, a shipfit.Trial or Run, or {{'csv': TEXT}}, got "
                             f"{type(item).__name__}")
    return out


def _load_trial(payload: Mapping[str, Any]) -> Trial:
    """A Trial from its payload: CSV bytes through a worker-local temporary file, or columns."""
    name = payload["name"]
    if payload["kind"] == "columns":
        trajectory = shipfit._shipfit.trajectory_from_columns(dict(payload["columns"]), list(payload["comments"]),
                                                              payload["execute_time"])
        return Trial(trajectory, name)
    fd, tmp = tempfile.mkstemp(prefix="shipfit-", suffix=".csv")
    try:
        with os.fdopen(fd, "wb") as f:
            f.write(zlib.decompress(payload["data"]))
        try:
            trial = Trial.read(tmp)
        except InputError as e:  # the message names the file as given, not the temporary copy
            raise InputError(str(e).replace(tmp, name)) from None
    finally:
        os.unlink(tmp)
    trial.name = name
    return trial


# ---- running tasks: a Dask client or this process ----------------------------------------------
def _worker_id() -> str:
    return f"{socket.gethostname()}:{os.getpid()}"


def _timed(func: Callable[..., Any], *args: Any) -> Tuple[Any, float, str, float]:
    """Runs one task: (result, seconds, worker, CPU seconds of the task's thread)."""
    t0, c0 = time.perf_counter(), time.thread_time()
    result = func(*args)
    return result, time.perf_counter() - t0, _worker_id(), time.thread_time() - c0


class _ProgressLine:
    def __init__(self, name: str, total: int, progress: Progress) -> None:
        self.name, self.total, self.progress = name, total, progress
        self.t0 = time.perf_counter()
        self.tty = sys.stderr.isatty()
        self.last: Optional[float] = None

    def update(self, done: int) -> None:
        if callable(self.progress):
            self.progress(done, self.total)
            return
        if not self.progress:
            return
        now = time.perf_counter()
        if done < self.total and self.last is not None and now - self.last < (0.2 if self.tty else 2.0):
            return
        self.last = now
        elapsed = now - self.t0
        eta = elapsed / done * (self.total - done) if done else float("nan")
        line = f"{self.name}: {done}/{self.total} tasks, {elapsed:.1f} s" + (
            f", about {eta:.0f} s to go" if done < self.total and done else "")
        sys.stderr.write(("\r" + line + "\033[K") if self.tty else line + "\n")
        if self.tty and done == self.total:
            sys.stderr.write("\n")
        sys.stderr.flush()


def _timing_summary(name: str, records: Sequence[Tuple[float, str, float]], wall: float, slots: int) -> Dict[str, Any]:
    seconds = sorted(r[0] for r in records)
    busy = math.fsum(seconds)
    cpu = math.fsum(r[2] for r in records)
    n = len(seconds)
    summary = {
        "name": name,
        "tasks": n,
        "slots": slots,
        "workers_used": len({r[1] for r in records}),
        "wall_s": wall,
        "busy_s": busy,
        # CPU time of the tasks' threads: below busy_s when other processes share the cores.
        "cpu_s": cpu,
        "cpu_share": cpu / busy if busy > 0 else None,
        "task_ms": {
            "min": 1e3 * seconds[0] if n else None,
            "median": 1e3 * float(np.median(seconds)) if n else None,
            "mean": 1e3 * busy / n if n else None,
            "max": 1e3 * seconds[-1] if n else None,
        },
        # Worker time not spent in a task (scheduling, transfer, serialisation, idle at the end).
        "overhead_ms_per_task": 1e3 * (wall * slots - busy) / n if n else None,
        "efficiency": busy / (wall * slots) if n and wall > 0 else None,
        "per_task": [{"seconds": s, "worker": w, "cpu_s": c} for s, w, c in records],
    }
    return summary


def _format_timing(t: Mapping[str, Any]) -> str:
    if not t["tasks"]:
        return f"{t['name']}: no tasks"
    ms = t["task_ms"]
    return (f"{t['name']}: {t['tasks']} tasks on {t['workers_used']} of {t['slots']} worker slots in "
            f"{t['wall_s']:.2f} s; task {ms['mean']:.1f} ms mean (min {ms['min']:.1f}, median "
            f"{ms['median']:.1f}, max {ms['max']:.1f}); busy {100 * t['efficiency']:.1f} % of the worker time, "
            f"{t['overhead_ms_per_task']:.1f} ms per task elsewhere (scheduling, transfer, idle); the tasks got "
            f"{100 * (t['cpu_share'] or 0):.0f} % of a core")


#: glibc malloc settings for worker processes. Dask's nanny sets MALLOC_TRIM_THRESHOLD_=65536
#: before it spawns a worker (to hand freed memory back to the OS at once); an explicit threshold
#: also switches off glibc's dynamic mmap threshold, so every allocation above 128 KiB is a fresh
#: mmap. The library's fits, which allocate and free large Jacobians, then take about 1.3-1.5x
#: the CPU time they take in a plain process. These values (trim above 128 MiB of free heap, mmap
#: from 32 MiB, glibc's own ceiling) give them back; the variables already in the environment of
#: the process that starts the nanny win over Dask's default (docs/distributed.md).
WORKER_MALLOC_ENV = {"MALLOC_TRIM_THRESHOLD_": "134217728", "MALLOC_MMAP_THRESHOLD_": "33554432"}


def local_cluster(n_workers: int = 2, **kwargs: Any):
    """A ``distributed.LocalCluster`` of ``n_workers`` single-threaded worker processes on
    127.0.0.1 (dashboard on a free local port), the workers started with WORKER_MALLOC_ENV unless
    the environment sets those variables. Use as
    ``with local_cluster(2) as cluster, Client(cluster) as client: ...``."""
    from distributed import LocalCluster  # noqa: WPS433 - optional dependency

    for key, value in WORKER_MALLOC_ENV.items():
        os.environ.setdefault(key, value)
    options = dict(n_workers=n_workers, threads_per_worker=1, processes=True, host="127.0.0.1",
                   dashboard_address="127.0.0.1:0")
    options.update(kwargs)
    return LocalCluster(**options)


def _connect(client: Any):
    if isinstance(client, str):
        from distributed import Client  # noqa: WPS433 - optional dependency

        return Client(client), True
    return client, False


def _run(
    name: str,
    func: Callable[..., Any],
    args: Sequence[Tuple[Any, ...]],
    client: Any,
    local_threads: int,
    progress: Progress,
    timing: Optional[Dict[str, Any]],
    on_error: Optional[Callable[[int, BaseException], Any]] = None,
    retries: int = 0,
) -> List[Any]:
    """func(*args[i]) for every i, on the client's cluster or here; the results in index order.

    on_error(i, exc) gives the result of a task that raised (a fleet's failed job); without it the
    first error cancels the batch and is raised.
    """
    n = len(args)
    results: List[Any] = [None] * n
    have = [False] * n
    records: List[Tuple[float, str, float]] = [(0.0, "", 0.0)] * n
    line = _ProgressLine(name, n, progress)
    t0 = time.perf_counter()
    client, owned = _connect(client)
    done = 0

    def take(i: int, outcome: Any = None, exc: Optional[BaseException] = None) -> None:
        nonlocal done
        if have[i]:  # a result arrives once; a re-run task's second copy is ignored
            return
        if exc is not None:
            if on_error is None:
                raise exc
            results[i] = on_error(i, exc)
            records[i] = (0.0, "", 0.0)
        else:
            results[i], seconds, worker, cpu = outcome
            records[i] = (seconds, worker, cpu)
        have[i] = True
        done += 1
        line.update(done)

    try:
        if client is None:
            slots = max(1, int(local_threads))
            if slots == 1:
                for i, a in enumerate(args):
                    try:
                        outcome = _timed(func, *a)
                    except Exception as e:  # noqa: BLE001 - reported per task
                        take(i, exc=e)
                    else:
                        take(i, outcome)
            else:
                from concurrent.futures import ThreadPoolExecutor, as_completed

                with ThreadPoolExecutor(max_workers=slots) as pool:
                    futures = {pool.submit(_timed, func, *a): i for i, a in enumerate(args)}
                    try:
                        for f in as_completed(futures):
                            exc = f.exception()
                            take(futures[f], None if exc else f.result(), exc)
                    except BaseException:
                        for f in futures:
                            f.cancel()
                        raise
        else:
            from distributed import as_completed

            slots = max(1, sum(client.nthreads().values()))
            batch = uuid.uuid4().hex[:10]
            futures = [client.submit(_timed, func, *a, key=f"shipfit-{name}-{batch}-{i}", pure=False, retries=retries)
                       for i, a in enumerate(args)]
            index = {f.key: i for i, f in enumerate(futures)}
            try:
                for f in as_completed(futures):
                    i = index[f.key]
                    try:
                        outcome = f.result()
                    except Exception as e:  # noqa: BLE001 - the task's exception (or KilledWorker)
                        take(i, exc=e)
                    else:
                        take(i, outcome)
                    f.release()
            except BaseException:
                client.cancel(futures)
                raise
    finally:
        if owned:
            client.close()
    wall = time.perf_counter() - t0
    summary = _timing_summary(name, records, wall, slots)
    if timing is not None:
        timing.clear()
        timing.update(summary)
    if progress is True:
        sys.stderr.write(_format_timing(summary) + "\n")
        sys.stderr.flush()
    return results


# ---- numbers -------------------------------------------------------------------------------------
def _numeric_metrics(characteristics: Mapping[str, Any]) -> Dict[str, float]:
    """The library's NumericMetrics: numbers, and arrays of numbers as key_1, key_2, ..."""
    out: Dict[str, float] = {}
    for key, value in characteristics.items():
        if isinstance(value, bool) or value is None:
            continue
        if isinstance(value, (int, float)):
            out[key] = float(value)
        elif isinstance(value, list):
            for i, v in enumerate(value):
                if isinstance(v, (int, float)) and not isinstance(v, bool):
                    out[f"{key}_{i + 1}"] = float(v)
    return out


def _mean(values: Sequence[float]) -> Optional[float]:
    return math.fsum(values) / len(values) if values else None


def _std(values: Sequence[float]) -> Optional[float]:
    if len(values) < 2:
        return None
    m = math.fsum(values) / len(values)
    return math.sqrt(math.fsum((v - m) * (v - m) for v in values) / (len(values) - 1))


def _quantile(sorted_values: Sequence[float], q: float) -> float:
    """Hyndman-Fan type 7, as the library's Quantile."""
    h = (len(sorted_values) - 1) * min(max(q, 0.0), 1.0)
    lo = int(math.floor(h))
    hi = min(lo + 1, len(sorted_values) - 1)
    return sorted_values[lo] + (h - lo) * (sorted_values[hi] - sorted_values[lo])


# ---- crossval ------------------------------------------------------------------------------------
_PREDICT_SHARED = ("set", "rpm", "wind", "current", "initial_window", "reference_speed")


def _prediction_errors(pred: Mapping[str, Any]) -> Dict[str, Any]:
    keep = ("file", "position_rms_m", "position_rms_L", "heading_rms_deg", "diverged", "divergence_reason",
            "errors_percent")
    return {"trials": [{k: t.get(k) for k in keep} for t in pred["trials"]], "summary": pred["summary"]}


def _crossval_fold(fold: int, ship: Mapping[str, str], trials: Sequence[Mapping[str, Any]], held_out: Sequence[int],
                   free: Any, fit_options: Mapping[str, Any], predict_options: Mapping[str, Any]) -> Dict[str, Any]:
    db, ship_id = _load_ship(ship)
    loaded = [_load_trial(t) for t in trials]
    test = [loaded[i] for i in held_out]
    train = [t for i, t in enumerate(loaded) if i not in held_out]
    out: Dict[str, Any] = {"fold": fold, "held_out": [t.name for t in test], "trained_on": [t.name for t in train]}
    try:
        start = shipfit.predict((db, ship_id), test, **predict_options)
        result = shipfit.fit((db, ship_id), train, free, **fit_options)
        fitted = shipfit.predict((result.database, ship_id), test, **predict_options)
    except (InputError, TypeError) as e:
        out.update(ok=False, error=f"{type(e).__name__}: {e}" if not isinstance(e, InputError) else str(e))
        return out
    report = result.report
    out.update(
        ok=True, error=None, ship=start.get("ship"), set=start.get("set"), converged=result.converged,
        iterations=report.get("iterations"), initial_cost=report.get("initial_cost"),
        final_cost=report.get("final_cost"),
        coefficients=report["coefficients"],
        start=_prediction_errors(start), fitted=_prediction_errors(fitted),
    )
    return out


def _errors_summary(folds: Sequence[Mapping[str, Any]], which: str) -> Dict[str, Any]:
    trials = [t for f in folds for t in f[which]["trials"]]
    ok = [t for t in trials if not t["diverged"]]
    pos = [t["position_rms_m"] for t in ok if t["position_rms_m"] is not None]
    head = [t["heading_rms_deg"] for t in ok if t["heading_rms_deg"] is not None]
    return {
        "held_out_trials": len(trials),
        "diverged": len(trials) - len(ok),
        "mean_position_rms_m": _mean(pos),
        "median_position_rms_m": float(np.median(pos)) if pos else None,
        "max_position_rms_m": max(pos) if pos else None,
        "mean_heading_rms_deg": _mean(head),
        "median_heading_rms_deg": float(np.median(head)) if head else None,
    }


def crossval(
    ship: Any,
    trials: Any,
    free: Union[str, Iterable[str]],
    folds: Union[str, int] = "loo",
    *,
    predict_options: Optional[Mapping[str, Any]] = None,
    client: Any = None,
    local_threads: int = 1,
    progress: Progress = False,
    timing: Optional[Dict[str, Any]] = None,
    **fit_options: Any,
) -> Dict[str, Any]:
    """Cross-validation of a fit over trials, one task per fold.

    folds: "loo" (leave one trial out: fold k holds out trial k) or K >= 2 (trial i is held out in
    fold i mod K). For each fold: ``shipfit.fit(ship, other trials, free, **fit_options)``, then
    ``shipfit.predict`` of the held-out trials with the start model and with the fitted one.
    fit_options are those of :func:`shipfit.fit` (``threads`` defaults to 1 here: one core per
    task); set, rpm, wind, current, initial_window and reference_speed also go to predict, with
    ``predict_options`` (closed_loop, integrator, tolerance).

    Returns {"ship", "set", "scheme", "trials", "free", "folds": [per fold: held_out, trained_on,
    ok, error, converged, iterations, initial_cost, final_cost, coefficients (FIT.json's: name, start,
    value, std_error, relative_change, relative_std_error, at_bound), start and fitted: {"trials": [file, position_rms_m, position_rms_L,
    heading_rms_deg, diverged, divergence_reason, errors_percent], "summary": PRED.json's}],
    "summary": {folds, failed, converged, start, fitted (mean/median/max held-out position RMS,
    mean/median heading RMS, diverged), position_rms_change_percent, coefficients: {name: mean,
    std, min, max over the folds}}}. A fold whose fit fails has ok False and the library's message.
    """
    payload = _ship_payload(ship)
    trial_payloads = _trial_payloads(trials)
    n = len(trial_payloads)
    if n < 2:
        raise InputError(f"crossval: needs at least 2 trials, got {n}")
    if folds == "loo" or folds == n:
        groups = [[i] for i in range(n)]
        scheme = "leave-one-trial-out"
    else:
        try:
            k = int(folds)
        except (TypeError, ValueError):
            raise InputError(f"crossval: folds must be 'loo' or a number of folds, got {folds!r}") from None
        if not 2 <= k <= n:
            raise InputError(f"crossval: {k} folds over {n} trials: the number of folds must lie in [2, {n}]")
        groups = [[i for i in range(n) if i % k == f] for f in range(k)]
        scheme = f"{k}-fold (trial i in fold i mod {k})"
    fit_options = dict(fit_options)
    fit_options.setdefault("threads", 1)
    if "progress" in fit_options:
        raise InputError("crossval: a fit progress callback cannot run on the workers")
    predict_kw = {k: fit_options[k] for k in _PREDICT_SHARED if k in fit_options}
    predict_kw.update(predict_options or {})
    free_list = free if isinstance(free, str) else list(free)
    args = [(f + 1, payload, trial_payloads, g, free_list, fit_options, predict_kw) for f, g in enumerate(groups)]
    results = _run("crossval", _crossval_fold, args, client, local_threads, progress, timing)

    good = [r for r in results if r["ok"]]
    summary: Dict[str, Any] = {"folds": len(results), "failed": len(results) - len(good),
                               "converged": sum(1 for r in good if r["converged"])}
    if good:
        summary["start"] = _errors_summary(good, "start")
        summary["fitted"] = _errors_summary(good, "fitted")
        s, f = summary["start"]["mean_position_rms_m"], summary["fitted"]["mean_position_rms_m"]
        summary["position_rms_change_percent"] = 100.0 * (f / s - 1.0) if s and f is not None else None
        coefficients: Dict[str, Any] = {}
        for name in [c["name"] for c in good[0]["coefficients"]]:
            values = [c["value"] for r in good for c in r["coefficients"] if c["name"] == name]
            coefficients[name] = {"mean": _mean(values), "std": _std(values), "min": min(values), "max": max(values),
                                  "folds": len(values)}
        summary["coefficients"] = coefficients
    return {
        "ship": good[0]["ship"] if good else payload["ship"],
        "set": good[0]["set"] if good else fit_options.get("set"),
        "scheme": scheme,
        "trials": [t["name"] for t in trial_payloads],
        "free": free_list,
        "folds": results,
        "summary": summary,
    }


# ---- fit_many --------------------------------------------------------------------------------------
_JOB_KEYS = ("name", "ship", "trials", "free")


def _prepare_job(i: int, job: Any) -> Dict[str, Any]:
    if isinstance(job, (tuple, list)):
        ship, trials, options = (list(job) + [{}])[:3]
        job = dict(options or {}, ship=ship, trials=trials)
    job = dict(job)
    name = str(job.pop("name", f"job{i + 1}"))
    options = {k: v for k, v in job.items() if k not in ("ship", "trials")}
    options.setdefault("threads", 1)
    return {"name": name, "ship": job.get("ship"), "trials": job.get("trials"), "options": options}


def _fit_job(name: str, ship: Mapping[str, str], trials: Sequence[Mapping[str, Any]],
             options: Mapping[str, Any]) -> Dict[str, Any]:
    try:
        db, ship_id = _load_ship(ship)
        loaded = [_load_trial(t) for t in trials]
        options = dict(options)
        if "free" not in options:
            raise InputError("--free: give the coefficients to fit")
        free = options.pop("free")
        result = shipfit.fit((db, ship_id), loaded, free, **options)
    except Exception as e:  # noqa: BLE001 - a job fails alone, with its message
        return _failed_job(name, e)
    return {"name": name, "ok": True, "error": None, "report": result.report, "database": result.database.to_xml()}


def _fit_jobs(batch: Sequence[Tuple[str, Mapping[str, str], Sequence[Mapping[str, Any]], Mapping[str, Any]]]
              ) -> List[Dict[str, Any]]:
    """Several fleet jobs in one task (each fails alone)."""
    return [_fit_job(*job) for job in batch]


def _failed_job(name: str, e: BaseException) -> Dict[str, Any]:
    message = str(e) if isinstance(e, InputError) else f"{type(e).__name__}: {e}"
    return {"name": name, "ok": False, "error": f"shipfit fit: error: {message}", "report": None, "database": None}


def fit_many(
    jobs: Iterable[Any],
    *,
    client: Any = None,
    local_threads: int = 1,
    progress: Progress = False,
    timing: Optional[Dict[str, Any]] = None,
    jobs_per_task: int = 1,
    retries: int = 0,
) -> List[Dict[str, Any]]:
    """A fleet of fits, one task per job.

    jobs: dicts {"name", "ship" (path "FILE[#ID]", Database or {"xml", "path"}), "trials" (paths,
    Trial/Run objects or {"csv": TEXT, "name"}), "free", and any other :func:`shipfit.fit` option
    (shooting, sigma, priors, bounds, set, digits, ...; threads defaults to 1)}, or tuples (ship,
    trials, options). Returns, in job order, {"name", "ok", "error", "report" (the FIT.json dict),
    "database" (the tuned database's XML text)}. A job that fails (bad input, unreadable file, a
    worker lost three times) has ok False, report and database None and error the command line's
    line, ``shipfit fit: error: MESSAGE``; the other jobs are never affected.

    jobs_per_task: jobs sent together as one task (for short fits: the scheduler's overhead per
    task, a few ms, is then shared; a failing job still fails alone). retries: Dask retries of a
    task that raised (a job's own error never raises; a lost worker's tasks are re-run anyway).
    """
    prepared = []
    for i, job in enumerate(jobs):
        p = _prepare_job(i, job)
        try:
            p["ship"] = _ship_payload(p["ship"])
            p["trials"] = _trial_payloads(p["trials"] if p["trials"] is not None else [])
        except Exception as e:  # noqa: BLE001 - e.g. a missing file: this job fails, not the fleet
            p["failed"] = _failed_job(p["name"], e)
        prepared.append(p)
    todo = [p for p in prepared if "failed" not in p]
    per_task = max(1, int(jobs_per_task))
    batches = [todo[k:k + per_task] for k in range(0, len(todo), per_task)]
    args = [([(p["name"], p["ship"], p["trials"], p["options"]) for p in batch],) for batch in batches]
    results = _run("fleet", _fit_jobs, args, client, local_threads, progress, timing,
                   on_error=lambda i, e: [_failed_job(p["name"], e) for p in batches[i]], retries=retries)
    by_job = iter(r for batch in results for r in batch)
    return [p["failed"] if "failed" in p else next(by_job) for p in prepared]


# ---- sweep -----------------------------------------------------------------------------------------
def _sweep_points(ship: Database, ship_id: str, set_name: str, changes: Mapping[str, Any], design: str,
                  samples: Optional[int], seed: int,
                  relative: bool) -> Tuple[List[str], Tuple[List[List[float]], List[List[float]]], List[str]]:
    """(names, (values per point, design factors per point), kinds) of a sweep."""
    s = ship.find_ship(ship_id)
    cset = s.find_set(set_name)
    names = [str(k) for k in changes]
    if not names:
        raise InputError("sweep: no changes given")
    kinds, base = [], []
    for name in names:
        if name in cset:
            kinds.append("coefficient")
            base.append(cset[name].value)
        elif name in s.particulars:
            kinds.append("particular")
            base.append(s.particulars[name])
        else:
            raise InputError(f"sweep: '{name}' is neither a coefficient of set '{cset.name}' nor a particular of "
                             f"ship '{s.id}' (particulars: {', '.join(s.particulars)})")
    if design == "full":
        levels = []
        for name in names:
            v = changes[name]
            values = [float(x) for x in (v if isinstance(v, (list, tuple, np.ndarray)) else [v])]
            if not values:
                raise InputError(f"sweep: '{name}' has no levels")
            levels.append(values)
        factors = [list(p) for p in itertools.product(*levels)]
    elif design in ("lhs", "latin-hypercube"):
        if not samples or int(samples) < 1:
            raise InputError("sweep: a Latin-hypercube design needs samples >= 1")
        n = int(samples)
        ranges = []
        for name in names:
            v = changes[name]
            if not (isinstance(v, (list, tuple)) and len(v) == 2):
                raise InputError(f"sweep: '{name}': a Latin-hypercube design takes a range (lo, hi), got {v!r}")
            ranges.append((float(v[0]), float(v[1])))
        rng = np.random.Generator(np.random.PCG64(seed))
        columns = []
        for lo, hi in ranges:  # one stratum per sample in each dimension, a random offset in it
            strata = rng.permutation(n)
            offsets = rng.random(n)
            columns.append([lo + (hi - lo) * (int(k) + float(u)) / n for k, u in zip(strata, offsets)])
        factors = [[columns[d][j] for d in range(len(names))] for j in range(n)]
    else:
        raise InputError(f"sweep: design must be 'full' or 'lhs', got {design!r}")
    points = [[b * f for b, f in zip(base, p)] for p in factors] if relative else factors
    return names, (points, factors), kinds


def _sweep_chunk(ship: Mapping[str, str], set_name: str, names: Sequence[str], kinds: Sequence[str],
                 points: Sequence[Tuple[int, Sequence[float]]], manoeuvres: Sequence[str],
                 options: Mapping[str, Any]) -> List[Dict[str, Any]]:
    base, ship_id = _load_ship(ship)
    rows = []
    for index, values in points:
        db = base.copy()
        s = db.find_ship(ship_id)
        cset = s.find_set(set_name)
        for name, kind, value in zip(names, kinds, values):
            if kind == "coefficient":
                cset[name].value = value
            else:
                s.set_particular(name, value)
        for manoeuvre in manoeuvres:
            row: Dict[str, Any] = {"point": index, "manoeuvre": manoeuvre}
            try:
                run = shipfit.simulate((db, ship_id), manoeuvre, set=set_name or None, **options)
            except InputError as e:
                row.update(status="failed", error=str(e))
            else:
                row.update(status=run.characteristics.get("status"), error=None)
                row["metrics"] = _numeric_metrics(run.characteristics)
            rows.append(row)
    return rows


def sweep(
    ship: Any,
    changes: Mapping[str, Any],
    manoeuvres: Union[str, Sequence[str]] = "turn:35",
    *,
    design: str = "full",
    samples: Optional[int] = None,
    seed: int = 1,
    relative: bool = False,
    set: Optional[str] = None,  # noqa: A002 - the command's option name
    points_per_task: Optional[int] = None,
    client: Any = None,
    local_threads: int = 1,
    progress: Progress = False,
    timing: Optional[Dict[str, Any]] = None,
    **simulate_options: Any,
):
    """A sweep of coefficients or particulars: the characteristics of every point and manoeuvre.

    changes: {name: levels} for design="full" (the full factorial, the last name varying fastest),
    {name: (lo, hi)} for design="lhs" (a Latin hypercube of ``samples`` points drawn from
    ``seed``). A name is a coefficient of the set (stored convention) or a particular of the ship
    (``L``, ``U0``, ``rudder_max_deg``, ...). relative=True: the levels or ranges are factors of
    the database value. simulate_options go to :func:`shipfit.simulate` (speed, rpm, wind,
    tolerance, sample, ...).

    Returns a pandas DataFrame, one row per (point, manoeuvre) in that order: "point", the changed
    names (the values set), "NAME_factor" columns when relative, "manoeuvre", "status", "error" (the
    library's message when the simulation failed, else None), then every numeric characteristic
    (RUN.json keys, arrays as KEY_1, KEY_2, ...) in order of first appearance; NaN where a run has
    no such value.
    """
    import pandas as pd  # noqa: WPS433 - the result type

    payload = _ship_payload(ship)
    db, ship_id = _load_ship(payload)
    set_name = set or ""
    names, (points, factors), kinds = _sweep_points(db, ship_id, set_name, changes, design, samples, seed, relative)
    manoeuvre_list = [manoeuvres] if isinstance(manoeuvres, str) else [str(m) for m in manoeuvres]
    if not manoeuvre_list:
        raise InputError("sweep: no manoeuvres given")
    if "rudder" in simulate_options or any(callable(v) for v in simulate_options.values()):
        raise InputError("sweep: a Python rudder callable cannot be sent to the workers")
    per_task = int(points_per_task) if points_per_task else max(1, math.ceil(200 / len(manoeuvre_list)))
    indexed = list(enumerate(points))
    chunks = [indexed[k:k + per_task] for k in range(0, len(indexed), per_task)]
    args = [(payload, set_name, names, kinds, chunk, manoeuvre_list, dict(simulate_options)) for chunk in chunks]
    results = _run("sweep", _sweep_chunk, args, client, local_threads, progress, timing)

    rows = [row for chunk in results for row in chunk]
    metric_names: Dict[str, None] = {}
    for row in rows:
        for k in row.get("metrics", {}):
            metric_names.setdefault(k, None)
    data: Dict[str, List[Any]] = {"point": [r["point"] for r in rows]}
    for d, name in enumerate(names):
        data[name] = [points[r["point"]][d] for r in rows]
    if relative:
        for d, name in enumerate(names):
            data[f"{name}_factor"] = [factors[r["point"]][d] for r in rows]
    data["manoeuvre"] = [r["manoeuvre"] for r in rows]
    data["status"] = [r["status"] for r in rows]
    data["error"] = [r["error"] for r in rows]
    for m in metric_names:
        data[m] = [r.get("metrics", {}).get(m, math.nan) for r in rows]
    frame = pd.DataFrame(data)
    for m in metric_names:
        frame[m] = frame[m].astype("float64")
    return frame


# ---- uncertainty -------------------------------------------------------------------------------------
_TWO_TO_MINUS_53 = 1.0 / 9007199254740992.0


def _standard_normals(seed: int, first: int, count: int, n: int) -> np.ndarray:
    """count x n standard normals of samples first .. first+count-1.

    One PCG64(seed) stream for the whole run: sample s starts at draw s * 2 ceil(n/2) (PCG64.advance),
    each pair of 64-bit draws gives two normals by Box-Muller on 53-bit uniforms (math.log, cos, sin:
    no SIMD variants). The same (seed, sample) gives the same numbers whatever the chunking.
    """
    pairs = (n + 1) // 2
    bits = np.random.PCG64(seed)
    bits.advance(first * 2 * pairs)
    raw = bits.random_raw(count * 2 * pairs).reshape(count * pairs, 2)
    u1 = (((raw[:, 0] >> np.uint64(11)).astype(np.float64) + 1.0) * _TWO_TO_MINUS_53).tolist()  # (0, 1]
    u2 = ((raw[:, 1] >> np.uint64(11)).astype(np.float64) * _TWO_TO_MINUS_53).tolist()  # [0, 1)
    two_pi = 2.0 * math.pi
    radius = [math.sqrt(-2.0 * math.log(a)) for a in u1]
    angle = [two_pi * b for b in u2]
    z = np.empty((count * pairs, 2))
    z[:, 0] = [r * math.cos(a) for r, a in zip(radius, angle)]
    z[:, 1] = [r * math.sin(a) for r, a in zip(radius, angle)]
    return z.reshape(count, 2 * pairs)[:, :n]


def _draw(mean: np.ndarray, factor: np.ndarray, z: np.ndarray) -> np.ndarray:
    """mean + factor z per sample, summed column by column in a fixed order (elementwise IEEE
    operations only, so the same on every machine)."""
    acc = np.zeros((z.shape[0], mean.size))
    for j in range(mean.size):
        acc = acc + z[:, j:j + 1] * factor[None, :, j]
    return mean[None, :] + acc


def _simulate_metrics(db: Database, ship_id: str, manoeuvre: str, metrics: Sequence[str],
                      options: Mapping[str, Any]) -> Tuple[Optional[List[float]], str]:
    try:
        run = shipfit.simulate((db, ship_id), manoeuvre, **options)
    except InputError as e:
        return None, str(e)
    c = run.characteristics
    if c.get("status") != "complete":
        return None, f"the manoeuvre did not complete (status {c.get('status')})"
    all_metrics = _numeric_metrics(c)
    values = []
    for m in metrics:
        if m not in all_metrics:
            return None, f"{m} not reached"
        if not math.isfinite(all_metrics[m]):
            return None, f"{m} is not finite"
        values.append(all_metrics[m])
    return values, ""


def _mc_chunk(ship: Mapping[str, str], names: Sequence[str], mean: np.ndarray, factor: np.ndarray, seed: int,
              first: int, count: int, manoeuvre: str, metrics: Sequence[str],
              options: Mapping[str, Any]) -> Dict[str, Any]:
    db, ship_id = _load_ship(ship)
    cset = db.find_ship(ship_id).find_set(options.get("set") or "")
    coefficients = [cset[name] for name in names]
    parameters = _draw(mean, factor, _standard_normals(seed, first, count, len(names)))
    values = np.full((count, len(metrics)), np.nan)
    ok = np.zeros(count, dtype=bool)
    failures = []
    for k in range(count):
        for c, v in zip(coefficients, parameters[k].tolist()):
            c.value = v
        row, why = _simulate_metrics(db, ship_id, manoeuvre, metrics, options)
        if row is None:
            if len(failures) < 10:
                failures.append(f"sample {first + k + 1}: {why}")
            continue
        values[k] = row
        ok[k] = True
    return {"first": first, "values": values.tobytes(), "ok": ok.tobytes(), "failures": failures}


def _distribution(db: Database, ship_id: str, set_name: str, library: Mapping[str, Any], sigma: Optional[float],
                  fit: Optional[Mapping[str, Any]]) -> Tuple[List[str], np.ndarray, np.ndarray, np.ndarray, List[str]]:
    """(names, mean, std, factor, notes) in the set's stored convention, the coefficients (and
    their order) those the library's document varies."""
    names = [c["name"] for c in library["coefficients"]]
    notes = []
    if fit is None:
        cset = db.find_ship(ship_id).find_set(set_name)
        mean = np.array([cset[n].value for n in names])
        std = float(sigma) * np.abs(mean)
        return names, mean, std, np.diag(std), notes
    entries = {c["name"]: c for c in fit["coefficients"]}
    corr = fit["correlation"]
    position = {name: k for k, name in enumerate(corr["names"])}
    rho = np.array(corr["matrix"], dtype=float)
    mean = np.array([float(entries[n]["value"]) for n in names])
    se = np.array([float(entries[n]["std_error"]) for n in names])
    cov = np.empty((len(names), len(names)))
    for a, na in enumerate(names):
        for b, nb in enumerate(names):
            r = 1.0 if a == b else 0.5 * (rho[position[na], position[nb]] + rho[position[nb], position[na]])
            cov[a, b] = se[a] * se[b] * r
    try:
        factor = np.linalg.cholesky(cov)
        if not (np.all(np.isfinite(factor)) and np.all(np.diag(factor) > 0)):
            raise np.linalg.LinAlgError("not positive definite")
    except np.linalg.LinAlgError:
        lam, vec = np.linalg.eigh(cov)
        clipped = int(np.sum(lam < 0))
        notes.append(f"the covariance is not positive definite (smallest eigenvalue {lam[0]:.3g}, largest "
                     f"{lam[-1]:.3g}): {clipped} negative eigenvalue(s) clipped to zero; samples drawn from the "
                     "nearest positive semi-definite matrix")
        factor = vec * np.sqrt(np.maximum(lam, 0.0))[None, :]
    return names, mean, se, factor, notes


def uncertainty(
    ship: Any,
    manoeuvre: str = "turn:35",
    samples: int = 1_000_000,
    sigma: Optional[float] = None,
    from_fit: Any = None,
    coefficients: Union[None, str, Iterable[str]] = None,
    metrics: Union[None, str, Iterable[str]] = None,
    seed: int = 1,
    tolerance: float = 1e-6,
    set: Optional[str] = None,  # noqa: A002
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    drift_correction: bool = False,
    *,
    chunk_size: int = 1000,
    client: Any = None,
    local_threads: int = 1,
    progress: Progress = False,
    timing: Optional[Dict[str, Any]] = None,
) -> Dict[str, Any]:
    """Chunked Monte-Carlo propagation of coefficient uncertainty: a UQ.json-like dict.

    The options are those of :func:`shipfit.uncertainty` (sigma with coefficients, or from_fit:
    a FIT.json path, its dict or a FitResult); the library checks them first, with its messages,
    and chooses the varied coefficients and the metrics. The samples are drawn in chunks of
    ``chunk_size`` (one task each) from one PCG64 stream per seed, sample s at a fixed position of
    it, so the result depends on (seed, samples) alone: not on chunk_size, the number of workers,
    or whether a cluster was used. The statistics are computed on the client from every sample's
    values in sample order (exact sums, math.fsum), so the distributed run equals the serial one
    to the last digit.

    The stream differs from ``shipfit.uncertainty``'s (one std::mt19937_64): the statistics agree
    within their Monte-Carlo error, the nominal values exactly. Keys: ship, set, manoeuvre, source,
    sigma or from_fit, samples, failed, seed, chunk_size, chunks, rng, integrator, tolerance,
    duration, quantiles, convention, coefficients [{name, mean, std}], metrics {name: {nominal,
    mean, std, q025, q975, min, max}} (None without 2 successful samples), failures (the first
    10), notes.
    """
    payload = _ship_payload(ship)
    db, ship_id = _load_ship(payload)
    set_name = set or ""
    # The library's checks, messages, coefficient and metric choice: a 2-sample run of its own.
    library = shipfit.uncertainty(
        (db, ship_id), manoeuvre, samples=min(int(samples), 2), sigma=sigma, from_fit=from_fit,
        coefficients=coefficients, metrics=metrics, seed=seed, threads=1, tolerance=tolerance, set=set, rpm=rpm,
        wind=wind, current=current, drift_correction=drift_correction,
    )
    if isinstance(from_fit, shipfit.FitResult):
        fit_doc, from_fit_name = from_fit.report, "FitResult.report"
    elif isinstance(from_fit, (str, os.PathLike)):
        with open(os.fspath(from_fit), encoding="utf-8") as f:
            fit_doc = json.load(f)
        from_fit_name = os.fspath(from_fit)
    else:
        fit_doc, from_fit_name = from_fit, "from_fit"
    if not int(chunk_size) >= 1:
        raise InputError(f"uncertainty: chunk_size must be at least 1, got {chunk_size}")
    metric_names = list(library["metrics"])
    names, mean, std, factor, notes = _distribution(db, ship_id, set_name, library, sigma, fit_doc)
    options = {"tolerance": float(tolerance), "set": set, "rpm": rpm, "wind": wind, "current": current,
               "drift_correction": bool(drift_correction)}

    # The nominal run (coefficients at their mean), as the library's.
    nominal_db = db.copy()
    cset = nominal_db.find_ship(ship_id).find_set(set_name)
    for name, value in zip(names, mean.tolist()):
        cset[name].value = value
    nominal, why = _simulate_metrics(nominal_db, ship_id, manoeuvre, metric_names, options)
    if nominal is None:
        raise InputError(f"the nominal run of {manoeuvre} (coefficients at their mean) failed: {why}")

    n, m = int(samples), len(metric_names)
    size = int(chunk_size)
    starts = list(range(0, n, size))
    args = [(payload, names, mean, factor, int(seed), s, min(size, n - s), manoeuvre, metric_names, options)
            for s in starts]
    results = _run("uncertainty", _mc_chunk, args, client, local_threads, progress, timing)

    values = np.concatenate([np.frombuffer(r["values"], dtype=np.float64).reshape(-1, m) for r in results]) \
        if results else np.empty((0, m))
    ok = np.concatenate([np.frombuffer(r["ok"], dtype=bool) for r in results]) if results else np.empty(0, bool)
    failures = [f for r in results for f in r["failures"]][:10]
    good = values[ok]
    failed = n - int(ok.sum())
    stats: Dict[str, Any] = {}
    for j, name in enumerate(metric_names):
        x = good[:, j].tolist()
        entry = {"nominal": nominal[j]}
        if len(x) >= 2:
            xs = np.sort(good[:, j]).tolist()
            entry.update(mean=_mean(x), std=_std(x), q025=_quantile(xs, 0.025), q975=_quantile(xs, 0.975),
                         min=xs[0], max=xs[-1])
        else:
            entry.update(mean=None, std=None, q025=None, q975=None, min=None, max=None)
        stats[name] = entry
    lib_notes = [s for s in library.get("notes", []) if "samples failed" not in s and "fewer than 2 successful" not in
                 s and "not positive definite" not in s]
    notes = lib_notes + notes
    if failed:
        notes.append(f"{failed} of {n} samples failed (diverged, did not complete or missed a metric) and are "
                     "excluded; the statistics are conditional on success")
    if n - failed < 2:
        notes.append("fewer than 2 successful samples: no statistics")
    document: Dict[str, Any] = {
        "shipfit_version": shipfit.__version__,
        "ship": library["ship"],
        "set": library["set"],
        "manoeuvre": library["manoeuvre"],
        "source": library["source"],
    }
    if fit_doc is None:
        document["sigma"] = float(sigma)
    else:
        document["from_fit"] = library.get("from_fit", from_fit_name)
    document.update({
        "samples": n,
        "failed": failed,
        "seed": int(seed),
        "chunk_size": size,
        "chunks": len(starts),
        "rng": "one numpy PCG64(seed) stream, sample s from its draw 2 s ceil(n/2) on (PCG64.advance); Box-Muller "
               "on 53-bit uniforms; p = mean + A z with A A^T = C (Cholesky)",
        "integrator": library.get("integrator", "dopri"),
        "tolerance": float(tolerance),
        "duration": library.get("duration", "until the manoeuvre is complete"),
        "quantiles": library.get("quantiles"),
        "convention": "the set's stored convention",
        "coefficients": [{"name": name, "mean": float(mu), "std": float(sd)} for name, mu, sd in
                         zip(names, mean.tolist(), std.tolist())],
        "metrics": stats,
        "failures": failures,
        "notes": notes,
    })
    return document


# ---- command line --------------------------------------------------------------------------------
def _resolve_paths(value: Any, base: str) -> Any:
    """Relative paths of a job file are relative to its directory (strings ending in .xml or .csv,
    with an optional #ID after .xml)."""
    if isinstance(value, str):
        file, sep, rest = value.partition("#")
        if file.lower().endswith((".xml", ".csv", ".json")) and not os.path.isabs(file) and base:
            return os.path.join(base, file) + sep + rest
        return value
    if isinstance(value, list):
        return [_resolve_paths(v, base) for v in value]
    return value


def _run_job_file(spec: Mapping[str, Any], base: str, client: Any, local_threads: int, progress: Progress,
                  timing: Dict[str, Any]) -> Tuple[Any, bool]:
    kind = spec.get("kind")
    common = dict(client=client, local_threads=local_threads, progress=progress, timing=timing)
    if kind == "crossval":
        options = dict(spec.get("options", {}))
        result = crossval(_resolve_paths(spec["ship"], base), _resolve_paths(spec["trials"], base), spec["free"],
                          spec.get("folds", "loo"), predict_options=spec.get("predict_options"), **common, **options)
        return result, result["summary"]["failed"] == 0
    if kind == "fleet":
        jobs = []
        for job in spec["jobs"]:
            job = dict(job)
            for key in ("ship", "trials"):
                if key in job:
                    job[key] = _resolve_paths(job[key], base)
            jobs.append(job)
        result = fit_many(jobs, client=client, local_threads=local_threads, progress=progress, timing=timing,
                          jobs_per_task=int(spec.get("jobs_per_task", 1)))
        return result, all(r["ok"] for r in result)
    if kind == "sweep":
        frame = sweep(_resolve_paths(spec["ship"], base), spec["changes"], spec.get("manoeuvres", "turn:35"),
                      design=spec.get("design", "full"), samples=spec.get("samples"), seed=spec.get("seed", 1),
                      relative=bool(spec.get("relative", False)), set=spec.get("set"), **common,
                      **spec.get("options", {}))
        return frame, True
    if kind == "uncertainty":
        options = {k: v for k, v in spec.items() if k not in ("kind", "ship")}
        if "from_fit" in options:
            options["from_fit"] = _resolve_paths(options["from_fit"], base)
        return uncertainty(_resolve_paths(spec["ship"], base), **options, **common), True
    raise InputError(f"job file: 'kind' must be crossval, fleet, sweep or uncertainty, got {kind!r}")


def _nan_to_none(value: Any) -> Any:
    if isinstance(value, float) and not math.isfinite(value):
        return None
    if isinstance(value, dict):
        return {k: _nan_to_none(v) for k, v in value.items()}
    if isinstance(value, list):
        return [_nan_to_none(v) for v in value]
    return value


def main(argv: Optional[Sequence[str]] = None) -> int:
    """``python3 -m shipfit.distributed JOB.json``: runs a crossval, fleet, sweep or uncertainty job."""
    parser = argparse.ArgumentParser(
        prog="python3 -m shipfit.distributed",
        description="Runs a shipfit crossval, fleet, sweep or uncertainty job described in a JSON file on a Dask "
                    "cluster (docs/distributed.md).")
    parser.add_argument("job", help="the job file (JSON): {\"kind\": \"crossval\"|\"fleet\"|\"sweep\"|\"uncertainty\", ...}")
    where = parser.add_mutually_exclusive_group()
    where.add_argument("--scheduler", metavar="tcp://HOST:PORT", help="the Dask scheduler to use")
    where.add_argument("--local", type=int, metavar="N",
                       help="start a local cluster of N worker processes on 127.0.0.1 for this job")
    parser.add_argument("--threads", type=int, default=1,
                        help="without --scheduler/--local: threads in this process (default 1: serial)")
    parser.add_argument("--out", metavar="FILE", help="the result: JSON (a sweep: .csv or .json); default stdout")
    parser.add_argument("--tuned-dir", metavar="DIR",
                        help="fleet: write each job's tuned database DIR/NAME.xml and report DIR/NAME.fit.json")
    parser.add_argument("--timing", metavar="FILE", help="write the per-task timing summary (JSON)")
    parser.add_argument("--quiet", action="store_true", help="no progress line or timing summary")
    args = parser.parse_args(argv)
    try:
        with open(args.job, encoding="utf-8") as f:
            spec = json.load(f)
    except (OSError, ValueError) as e:
        sys.stderr.write(f"shipfit.distributed: error: {args.job}: {e}\n")
        return 2
    base = os.path.dirname(args.job)
    client, cluster = None, None
    try:
        if args.scheduler:
            from distributed import Client

            client = Client(args.scheduler)
        elif args.local:
            from distributed import Client

            cluster = local_cluster(args.local)
            client = Client(cluster)
        timing: Dict[str, Any] = {}
        result, ok = _run_job_file(spec, base, client, args.threads, not args.quiet, timing)
    except (InputError, KeyError, TypeError) as e:
        message = f"missing key {e}" if isinstance(e, KeyError) else str(e)
        sys.stderr.write(f"shipfit.distributed: error: {message}\n")
        return 1
    finally:
        if client is not None:
            client.close()
        if cluster is not None:
            cluster.close()
    if spec.get("kind") == "fleet" and args.tuned_dir:
        os.makedirs(args.tuned_dir, exist_ok=True)
        for r in result:
            if r["ok"]:
                stem = os.path.join(args.tuned_dir, r["name"])
                shipfit._shipfit.write_file_atomically(stem + ".xml", r["database"])
                shipfit._shipfit.write_file_atomically(stem + ".fit.json", json.dumps(r["report"], indent=2) + "\n")
    if spec.get("kind") == "fleet":
        for r in result:
            if not r["ok"]:
                sys.stderr.write(f"{r['name']}: {r['error']}\n")
    if spec.get("kind") == "sweep":
        text = result.to_csv(index=False) if args.out and args.out.endswith(".csv") else \
            json.dumps(_nan_to_none(result.to_dict(orient="records")), indent=1) + "\n"
    else:
        if spec.get("kind") == "fleet" and args.tuned_dir:
            result = [{k: v for k, v in r.items() if k != "database"} for r in result]
        text = json.dumps(_nan_to_none(result), indent=1) + "\n"
    if args.out:
        shipfit._shipfit.write_file_atomically(args.out, text)
    else:
        sys.stdout.write(text)
    if args.timing:
        shipfit._shipfit.write_file_atomically(args.timing, json.dumps(timing, indent=1) + "\n")
    return 0 if ok else 1


if __name__ == "__main__":
    # Run through the package module, so that the tasks' functions are shipfit.distributed's (which
    # the workers import), not __main__'s.
    from shipfit.distributed import main as _main

    sys.exit(_main())
