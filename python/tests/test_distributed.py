"""shipfit.distributed on a real Dask LocalCluster of 2 worker processes on 127.0.0.1
(docs/distributed.md): every function equals its serial result (client=None) exactly, a worker
killed mid-batch loses and duplicates nothing, a bad job fails alone with the command's message."""
import json
import logging
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

distributed = pytest.importorskip("distributed")
pd = pytest.importorskip("pandas")

import shipfit  # noqa: E402
import shipfit.distributed as sd  # noqa: E402
from conftest import MARINER, SOURCE_DIR  # noqa: E402

TRIALS = [str(SOURCE_DIR / "trials" / "mariner" / name) for name in
          ("zigzag10.csv", "zigzag20.csv", "turn35.csv", "turn-35.csv")]
FIT = {"shooting": "single"}
# The directory that holds the package shipfit: the workers import it from there.
PACKAGE_PARENT = str(pathlib.Path(shipfit.__file__).resolve().parents[1])


def _worker_env():
    path = os.environ.get("PYTHONPATH", "")
    return {"PYTHONPATH": PACKAGE_PARENT + (os.pathsep + path if path else ""), "OMP_NUM_THREADS": "1"}


@pytest.fixture(scope="module")
def client():
    # A distributed.LocalCluster of 2 single-threaded worker processes on 127.0.0.1.
    cluster = sd.local_cluster(2, silence_logs=logging.ERROR, env=_worker_env())
    assert isinstance(cluster, distributed.LocalCluster)
    c = distributed.Client(cluster)
    c.wait_for_workers(2, timeout=60)
    yield c
    c.close()
    cluster.close()


def _same(a, b, where=""):
    if isinstance(b, dict):
        assert isinstance(a, dict) and list(a) == list(b), f"{where}: keys {list(a)} vs {list(b)}"
        for k in b:
            if k != "time_s":  # FIT.json's time_s: the fit's own wall time
                _same(a[k], b[k], f"{where}.{k}")
    elif isinstance(b, (list, tuple)):
        assert isinstance(a, (list, tuple)) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _same(x, y, f"{where}[{i}]")
    else:
        assert type(a) is type(b) and a == b, f"{where}: {a!r} vs {b!r}"


def _kill_a_busy_worker(client, killed):
    """Kills (SIGKILL, by its pid) a worker that is running a task of the batch."""
    pids = client.run(os.getpid)
    for _ in range(200):
        busy = [address for address, keys in client.processing().items() if keys and address in pids]
        if busy:
            break
        time.sleep(0.01)
    address = busy[0] if busy else next(iter(pids))
    os.kill(pids[address], signal.SIGKILL)
    killed.append((address, pids[address], bool(busy)))


# ---- crossval ---------------------------------------------------------------------------------
def test_crossval_on_two_workers_equals_serial(client):
    serial = sd.crossval(MARINER, TRIALS, "Nr,Nv", folds="loo", **FIT)
    _same(sd.crossval(MARINER, TRIALS, "Nr,Nv", folds="loo", client=client, **FIT), serial)
    assert serial["scheme"] == "leave-one-trial-out" and len(serial["folds"]) == 4
    assert serial["summary"]["failed"] == 0 and serial["summary"]["converged"] == 4
    # Each fold is shipfit.fit on the other trials and shipfit.predict of the held-out one.
    fold = serial["folds"][2]
    assert fold["held_out"] == [TRIALS[2]] and fold["trained_on"] == [TRIALS[0], TRIALS[1], TRIALS[3]]
    direct = shipfit.fit(MARINER, fold["trained_on"], "Nr,Nv", threads=1, **FIT)
    _same(fold["coefficients"], direct.report["coefficients"])
    held_out = shipfit.predict(direct.database, [TRIALS[2]])["trials"][0]
    assert fold["fitted"]["trials"][0]["position_rms_m"] == held_out["position_rms_m"]
    start = shipfit.predict(MARINER, [TRIALS[2]])["trials"][0]
    assert fold["start"]["trials"][0]["position_rms_m"] == start["position_rms_m"]
    s = serial["summary"]
    assert s["fitted"]["mean_position_rms_m"] < s["start"]["mean_position_rms_m"]
    assert set(s["coefficients"]) == {"Nr", "Nv"} and s["coefficients"]["Nr"]["folds"] == 4
    json.dumps(serial)  # plain JSON types


def test_crossval_k_folds_of_trials_in_memory(client):
    truth = shipfit.Database.load(MARINER)
    truth.ships[0].sets[0]["Nr"].value *= 1.1
    runs = []
    for m in ("zigzag:10/10", "zigzag:20/20", "turn:20"):
        trial = shipfit.simulate(truth, m, duration=300.0).to_trial()
        trial.name = m
        runs.append(trial)
    serial = sd.crossval(MARINER, runs, ["Nr"], folds=2, **FIT)
    _same(sd.crossval(MARINER, runs, ["Nr"], folds=2, client=client, **FIT), serial)
    _same(sd.crossval(MARINER, runs, ["Nr"], folds=2, local_threads=2, **FIT), serial)
    assert [f["held_out"] for f in serial["folds"]] == [["zigzag:10/10", "turn:20"], ["zigzag:20/20"]]
    for fold in serial["folds"]:  # noise-free trials of the truth: Nr recovered
        assert fold["coefficients"][0]["value"] == pytest.approx(truth.ships[0].sets[0]["Nr"].value, rel=1e-3)
    with pytest.raises(shipfit.InputError, match="number of folds"):
        sd.crossval(MARINER, runs, ["Nr"], folds=5)


# ---- fit_many ---------------------------------------------------------------------------------
def _fleet():
    zz = shipfit.simulate(MARINER, "zigzag:20/20", duration=200.0)
    jobs = [{"name": f"fit{i}", "ship": MARINER, "trials": [t], "free": "Nr,Nv", **FIT} for i, t in enumerate(TRIALS)]
    jobs += [
        {"name": "arrays", "ship": MARINER, "trials": [zz.to_trial()], "free": ["Nr"], "digits": 7, **FIT},
        {"name": "bad-free", "ship": MARINER, "trials": [TRIALS[0]], "free": "Nxyz"},
        {"name": "missing-trial", "ship": MARINER, "trials": ["nope.csv"], "free": "Nr"},
        {"name": "broken-xml", "ship": {"xml": "<shipfit>\n<ship id='x'>\n</shipfit>\n", "path": "broken.xml"},
         "trials": [TRIALS[0]], "free": "Nr"},
        {"name": "bad-bound", "ship": MARINER, "trials": [TRIALS[1]], "free": "Nr", "bounds": {"Nr": (1.0, -1.0)}},
        ("%s#mariner" % MARINER, [TRIALS[3]], {"free": "Nd", **FIT}),
    ]
    return jobs


def test_fit_many_on_two_workers_equals_serial_and_bad_jobs_fail_alone(client):
    jobs = _fleet()
    serial = sd.fit_many(jobs)
    dist = sd.fit_many(jobs, client=client)
    _same(dist, serial)
    by_name = {r["name"]: r for r in serial}
    assert [r["name"] for r in serial] == [f"fit{i}" for i in range(4)] + [
        "arrays", "bad-free", "missing-trial", "broken-xml", "bad-bound", "job10"]
    for name in ("bad-free", "missing-trial", "broken-xml", "bad-bound"):
        assert not by_name[name]["ok"] and by_name[name]["report"] is None and by_name[name]["database"] is None
    assert by_name["bad-free"]["error"].startswith("shipfit fit: error: --free: coefficient 'Nxyz' is not in set "
                                                   f"'chislett1965-nonlinear' of ship 'mariner' ({MARINER})")
    assert by_name["missing-trial"]["error"].startswith("shipfit fit: error: nope.csv: cannot open file")
    assert by_name["broken-xml"]["error"].startswith("shipfit fit: error: broken.xml:")
    assert "--bound" in by_name["bad-bound"]["error"]
    # A good job is shipfit.fit on the files: its FIT.json and its tuned database text.
    for i, trial in enumerate(TRIALS):
        r = by_name[f"fit{i}"]
        direct = shipfit.fit(MARINER, [trial], "Nr,Nv", threads=1, **FIT)
        assert r["ok"] and r["error"] is None
        _same(r["report"], direct.report)
        assert r["database"] == direct.database.to_xml()
    assert by_name["job10"]["ok"] and by_name["job10"]["report"]["coefficients"][0]["name"] == "Nd"
    tuned = shipfit.Database.parse(by_name["arrays"]["database"])
    assert tuned.ships[0].sets[0]["Nr"].provenance == "fitted"


def test_fleet_errors_are_the_command_line_messages(tool, tmp_path):
    broken = tmp_path / "broken.xml"
    broken.write_text("<shipfit>\n<ship id='x'>\n</shipfit>\n")
    cases = [
        (MARINER, TRIALS[0], "Nxyz"),
        (MARINER, str(tmp_path / "nope.csv"), "Nr"),
        (str(broken), TRIALS[0], "Nr"),
    ]
    results = sd.fit_many([{"ship": s, "trials": [t], "free": f} for s, t, f in cases])
    for (ship, trial, free), result in zip(cases, results):
        cli = subprocess.run([tool, "fit", "--ship", ship, "--trial", trial, "--free", free, "--quiet", "--out",
                              str(tmp_path / "tuned.xml")], capture_output=True, text=True)
        assert cli.returncode == 1
        assert result["error"] == cli.stderr.strip()


def test_fleet_with_a_worker_killed_mid_batch(client):
    jobs = [{"name": f"job{i}", "ship": MARINER, "trials": [TRIALS[i % 4]], "free": "Nr,Nv,Nd", **FIT}
            for i in range(12)]
    serial = sd.fit_many(jobs)
    killed = []

    def progress(done, total):
        if done == 3 and not killed:
            _kill_a_busy_worker(client, killed)

    timing = {}
    dist = sd.fit_many(jobs, client=client, progress=progress, timing=timing)
    assert killed and killed[0][2], "no worker was running a task of the batch"
    assert all(r["ok"] for r in dist), [r["error"] for r in dist if not r["ok"]]
    assert [r["name"] for r in dist] == [j["name"] for j in jobs]  # each once, in job order
    _same(dist, serial)
    assert timing["tasks"] == 12
    client.wait_for_workers(2, timeout=60)  # the nanny has restarted the killed worker


# ---- sweep -------------------------------------------------------------------------------------
def test_sweep_full_factorial_on_two_workers_equals_serial(client):
    changes = {"Nr": [-2.0e-3, -1.66e-3, -1.3e-3], "L": [150.0, 160.93]}
    manoeuvres = ["turn:35", "zigzag:10/10"]
    serial = sd.sweep(MARINER, changes, manoeuvres, points_per_task=2)
    dist = sd.sweep(MARINER, changes, manoeuvres, points_per_task=2, client=client)
    pd.testing.assert_frame_equal(dist, serial, check_exact=True)
    assert len(serial) == 12 and list(serial.columns[:6]) == ["point", "Nr", "L", "manoeuvre", "status", "error"]
    assert (serial["status"] == "complete").all() and serial["error"].isna().all()
    assert list(serial["Nr"][::2]) == [-2.0e-3] * 2 + [-1.66e-3] * 2 + [-1.3e-3] * 2
    assert list(serial["L"][::2]) == [150.0, 160.93] * 3
    # A row is shipfit.simulate of the changed database.
    db = shipfit.Database.load(MARINER)
    db.ships[0].sets[0]["Nr"].value = -1.3e-3
    db.ships[0].set_particular("L", 150.0)
    run = shipfit.simulate(db, "turn:35")
    row = serial[(serial["point"] == 4) & (serial["manoeuvre"] == "turn:35")].iloc[0]
    assert row["tactical_diameter_m"] == run.characteristics["tactical_diameter_m"]
    assert np.isnan(row["overshoots_deg_1"])  # a turn has no overshoot
    zz = serial[serial["manoeuvre"] == "zigzag:10/10"]
    assert zz["overshoots_deg_1"].notna().all()
    with pytest.raises(shipfit.InputError, match="neither a coefficient"):
        sd.sweep(MARINER, {"Nxyz": [1.0]}, "turn:35")


def test_sweep_latin_hypercube_relative(client):
    changes = {"Nr": (0.8, 1.2), "Nd": (0.8, 1.2), "rudder_rate_max_degps": (0.5, 1.5)}
    serial = sd.sweep(MARINER, changes, "turn:35", design="lhs", samples=8, seed=3, relative=True,
                      points_per_task=3)
    dist = sd.sweep(MARINER, changes, "turn:35", design="lhs", samples=8, seed=3, relative=True,
                    points_per_task=3, client=client)
    pd.testing.assert_frame_equal(dist, serial, check_exact=True)
    assert len(serial) == 8
    base = shipfit.Database.load(MARINER).ships[0].sets[0]["Nr"].value
    for name, (lo, hi) in changes.items():
        f = serial[f"{name}_factor"].to_numpy()
        strata = np.floor((f - lo) / (hi - lo) * 8).astype(int)
        assert sorted(strata) == list(range(8)), name  # one point per stratum
    assert np.array_equal(serial["Nr"].to_numpy(), base * serial["Nr_factor"].to_numpy())


# ---- uncertainty ---------------------------------------------------------------------------------
def test_uncertainty_chunked_on_two_workers_equals_serial(client):
    kw = dict(manoeuvre="turn:35", samples=600, sigma=0.05, coefficients="Nr,Nv,Nd", seed=7)
    serial = sd.uncertainty(MARINER, chunk_size=100, **kw)
    dist = sd.uncertainty(MARINER, chunk_size=100, client=client, **kw)
    assert dist == serial
    assert serial["chunks"] == 6 and serial["samples"] == 600 and serial["failed"] == 0
    # The chunking does not change the result (one stream, each sample at a fixed place in it).
    other = sd.uncertainty(MARINER, chunk_size=250, local_threads=2, **kw)
    assert {**other, "chunk_size": 100, "chunks": 6} == serial
    # Against the library's Monte Carlo (another random stream): the same nominal run, the same
    # distribution, statistics within their sampling error.
    library = shipfit.uncertainty(MARINER, threads=1, **kw)
    assert list(serial["metrics"]) == list(library["metrics"])
    for name, m in serial["metrics"].items():
        lib = library["metrics"][name]
        assert m["nominal"] == lib["nominal"], name
        if lib["std"]:
            assert abs(m["mean"] - lib["mean"]) < 4 * lib["std"] * (2 / 600) ** 0.5, name
            assert m["std"] == pytest.approx(lib["std"], rel=0.15), name
    assert [(c["name"], c["mean"]) for c in serial["coefficients"]] == \
        [(c["name"], c["mean"]) for c in library["coefficients"]]
    assert [c["std"] for c in serial["coefficients"]] == pytest.approx([c["std"] for c in library["coefficients"]])
    with pytest.raises(shipfit.InputError, match="relative sigma"):
        sd.uncertainty(MARINER, sigma=2.0, samples=10)


def test_uncertainty_from_fit_on_two_workers_equals_serial(client):
    result = shipfit.fit(MARINER, TRIALS[:2], "Nr,Nv,Nd", threads=1, **FIT)
    kw = dict(manoeuvre="zigzag:10/10", samples=120, from_fit=result, seed=3, chunk_size=40)
    serial = sd.uncertainty(MARINER, **kw)
    assert sd.uncertainty(MARINER, client=client, **kw) == serial
    assert serial["source"] == "fit" and [c["name"] for c in serial["coefficients"]] == ["Nv", "Nr", "Nd"]
    assert serial["metrics"]["overshoots_deg_1"]["std"] > 0


def test_uncertainty_with_a_worker_killed_mid_batch(client):
    kw = dict(manoeuvre="turn:35", samples=3200, sigma=0.05, seed=11, chunk_size=200)
    serial = sd.uncertainty(MARINER, **kw)
    killed = []

    def progress(done, total):
        if done == 2 and not killed:
            _kill_a_busy_worker(client, killed)

    timing = {}
    dist = sd.uncertainty(MARINER, client=client, progress=progress, timing=timing, **kw)
    assert killed and killed[0][2], "no worker was running a task of the batch"
    assert dist == serial
    assert dist["samples"] == 3200 and dist["failed"] == 0 and timing["tasks"] == 16
    client.wait_for_workers(2, timeout=60)
    assert killed[0][1] not in client.run(os.getpid).values()  # a new worker process


# ---- progress, timing, command line ---------------------------------------------------------------
def test_progress_line_and_timing_summary(capsys):
    timing = {}
    sd.sweep(MARINER, {"Nr": [-2.0e-3, -1.66e-3]}, "turn:35", points_per_task=1, progress=True, timing=timing)
    err = capsys.readouterr().err
    assert "sweep: 2/2 tasks" in err
    assert "sweep: 2 tasks on 1 of 1 worker slots" in err and "ms per task elsewhere" in err
    assert timing["tasks"] == 2 and len(timing["per_task"]) == 2 and timing["task_ms"]["max"] > 0
    seen = []
    sd.sweep(MARINER, {"Nr": [-2.0e-3, -1.66e-3]}, "turn:35", points_per_task=1, progress=lambda d, n: seen.append(d))
    assert seen == [1, 2]


def _cli(args, cwd):
    env = dict(os.environ, PYTHONPATH=_worker_env()["PYTHONPATH"])
    return subprocess.run([sys.executable, "-m", "shipfit.distributed"] + args, capture_output=True, text=True,
                          env=env, cwd=cwd, timeout=300)


def test_command_line_fleet_and_sweep_on_the_scheduler(client, tmp_path, monkeypatch):
    monkeypatch.chdir(tmp_path)
    (tmp_path / "zz10.csv").write_bytes(pathlib.Path(TRIALS[0]).read_bytes())
    fleet = {"kind": "fleet", "jobs": [
        {"name": "zz10", "ship": MARINER, "trials": ["zz10.csv"], "free": "Nr,Nv", "shooting": "single"},
        {"name": "bad", "ship": MARINER, "trials": ["zz10.csv"], "free": "Nxyz"},
    ]}
    (tmp_path / "fleet.json").write_text(json.dumps(fleet))
    address = client.scheduler.address
    run = _cli(["fleet.json", "--scheduler", address, "--out", "fleet-out.json", "--tuned-dir", "tuned"], tmp_path)
    assert run.returncode == 1, run.stderr  # a job failed: reported, the others written
    assert "bad: shipfit fit: error: --free: coefficient 'Nxyz'" in run.stderr
    assert "fleet: 2/2 tasks" in run.stderr and "fleet: 2 tasks on" in run.stderr
    out = json.loads((tmp_path / "fleet-out.json").read_text())
    assert [r["ok"] for r in out] == [True, False]
    serial = sd.fit_many([fleet["jobs"][0]])[0]
    assert (tmp_path / "tuned" / "zz10.xml").read_text() == serial["database"]
    report = json.loads((tmp_path / "tuned" / "zz10.fit.json").read_text())
    assert report["coefficients"][0]["value"] == serial["report"]["coefficients"][0]["value"]

    sweep = {"kind": "sweep", "ship": MARINER, "changes": {"Nr": [-2.0e-3, -1.66e-3]},
             "manoeuvres": ["turn:35", "zigzag:10/10"], "options": {"points_per_task": 1}}
    (tmp_path / "sweep.json").write_text(json.dumps(sweep))
    run = _cli(["sweep.json", "--scheduler", address, "--out", "sweep.csv", "--quiet"], tmp_path)
    assert run.returncode == 0, run.stderr
    assert run.stderr == ""
    frame = sd.sweep(MARINER, sweep["changes"], sweep["manoeuvres"], points_per_task=1)
    assert (tmp_path / "sweep.csv").read_text() == frame.to_csv(index=False)


def test_command_line_crossval_in_process(tmp_path):
    job = {"kind": "crossval", "ship": MARINER, "trials": TRIALS[:3], "free": "Nr", "folds": "loo",
           "options": {"shooting": "single"}}
    (tmp_path / "cv.json").write_text(json.dumps(job))
    run = _cli(["cv.json", "--threads", "2", "--out", "cv-out.json", "--timing", "timing.json"], tmp_path)
    assert run.returncode == 0, run.stderr
    serial = sd.crossval(MARINER, TRIALS[:3], "Nr", folds="loo", shooting="single")
    _same(json.loads((tmp_path / "cv-out.json").read_text()), json.loads(json.dumps(serial)))
    timing = json.loads((tmp_path / "timing.json").read_text())
    assert timing["tasks"] == 3 and timing["slots"] == 2
    bad = _cli(["missing.json"], tmp_path)
    assert bad.returncode == 2 and "missing.json" in bad.stderr
