"""The Python package against the library and the command line (docs/python.md)."""
import json
import math
import pathlib
import subprocess
import threading
import time

import numpy as np
import pytest

import shipfit
from conftest import KVLCC2, MARINER, SOURCE_DIR


def _data_lines(csv_text):
    return [line for line in csv_text.splitlines() if not line.startswith("#")]


def _same_json(a, b, where=""):
    """Equal to json.load() of the command's file: the same numbers (12 significant digits, as
    Json::Dump writes them) of the same type (an integral value is an int, as json.load reads it)."""
    if isinstance(b, dict):
        assert isinstance(a, dict), where
        for k in b:
            assert k in a, f"{where}.{k} missing"
            _same_json(a[k], b[k], f"{where}.{k}")
    elif isinstance(b, list):
        assert isinstance(a, list) and len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            _same_json(x, y, f"{where}[{i}]")
    elif isinstance(b, bool) or b is None or isinstance(b, str):
        assert a == b, f"{where}: {a!r} vs {b!r}"
    else:
        assert type(a) is type(b) and a == b, f"{where}: {a!r} vs {b!r}"


# ---- simulate ---------------------------------------------------------------------------------
def test_mariner_turn_equals_cli_run_file(tool, tmp_path):
    out, summary = tmp_path / "turn.csv", tmp_path / "turn.json"
    subprocess.run(
        [tool, "simulate", "--ship", MARINER, "--manoeuvre", "turn:35", "--out", str(out), "--summary", str(summary)],
        check=True, capture_output=True,
    )
    run = shipfit.simulate(MARINER, manoeuvre="turn:35")
    cli_text = out.read_text()
    # The CSV the library writes for the Python run: every data line identical to the CLI's.
    assert _data_lines(run.to_csv()) == _data_lines(cli_text)
    # The comments too, but for the command line that produced them.
    cli_comments = [c for c in cli_text.splitlines() if c.startswith("#") and not c.startswith("# command:")]
    py_comments = [c for c in run.to_csv().splitlines() if c.startswith("#") and not c.startswith("# command:")]
    assert py_comments == cli_comments
    # The numpy arrays against the CSV read back, to the last printed digit.
    lines = _data_lines(cli_text)
    header = lines[0].split(",")
    rows = [[float(x) if x else math.nan for x in line.split(",")] for line in lines[1:]]
    table = {name: np.array([row[i] for row in rows]) for i, name in enumerate(header)}
    assert len(run.t) == len(rows)
    for column in header:
        fmt = "%.6f" if column == "t_s" else "%.10g"
        ours = np.array([float(fmt % v) if math.isfinite(v) else math.nan for v in run[column]])
        assert np.array_equal(ours, table[column], equal_nan=True), column
    for short, column in shipfit.CHANNELS.items():
        assert getattr(run, short) is run[column]
    assert "delta_c_deg" in run
    # The characteristics dict against RUN.json, key by key.
    cli_summary = json.loads(summary.read_text())
    assert set(cli_summary) <= set(run.characteristics)
    _same_json(run.characteristics, cli_summary)
    assert run.characteristics["status"] == "complete"
    assert run.characteristics["tactical_diameter_m"] > 0


def test_kvlcc2_mmg_self_propelled_turn():
    run = shipfit.simulate(KVLCC2, manoeuvre="turn:35", rpm="self-propelled")
    assert run.characteristics["model_family"] == "mmg"
    assert run.characteristics["rpm_rps"] > 0
    assert len(run.t) > 10 and run.psi[-1] > 300


def test_kvlcc2_without_rpm_is_an_input_error():
    with pytest.raises(shipfit.InputError, match="revolutions|rpm"):
        shipfit.simulate(KVLCC2, manoeuvre="turn:35")


def test_run_to_pandas_and_csv(tmp_path):
    run = shipfit.simulate(MARINER, manoeuvre="zigzag:10/10", sample=2.0)
    path = tmp_path / "zz.csv"
    run.to_csv(path)
    back = shipfit.Trial.read(path)
    assert np.allclose(back.t, run.t, rtol=0, atol=1e-6)  # t_s is printed with 6 decimals
    assert back.comment("manoeuvre") == "zigzag:10/10"
    pd = pytest.importorskip("pandas")
    frame = run.to_pandas()
    assert list(frame.columns) == run.columns
    assert len(frame) == len(run)


# ---- database ---------------------------------------------------------------------------------
def test_database_edit_save_round_trips_untouched_text(tmp_path):
    db = shipfit.Database.load(MARINER)
    ship = db.ships[0]
    assert ship.id == "mariner"
    cset = ship.sets[0]
    assert cset.model == "nonlinear"
    before = {(s.name, c.name): c.text for s in ship.sets for c in s.coefficients}
    c = cset["Nr"]
    assert c.provenance == "published" and c.source
    c.value = c.value * 1.1
    assert float(c.text) == c.value
    edited = c.text
    path = tmp_path / "edited.xml"
    db.save(str(path))
    back = shipfit.Database.load(str(path))
    for s in back.ships[0].sets:
        for k in s.coefficients:
            if (s.name, k.name) == (cset.name, "Nr"):
                assert k.text == edited
            else:
                assert k.text == before[(s.name, k.name)], k.name


def test_missing_file_raises_input_error():
    with pytest.raises(shipfit.InputError) as e:
        shipfit.Database.load("/nonexistent/ship.xml")
    assert "/nonexistent/ship.xml" in str(e.value)
    assert isinstance(e.value, ValueError)
    with pytest.raises(shipfit.InputError, match="nonexistent"):
        shipfit.simulate("/nonexistent/ship.xml#x")


def test_bad_manoeuvre_raises_input_error():
    with pytest.raises(shipfit.InputError, match="turn:90"):
        shipfit.simulate(MARINER, manoeuvre="turn:90")


# ---- fit --------------------------------------------------------------------------------------
def test_fit_from_numpy_arrays_recovers_perturbation():
    truth = shipfit.Database.load(MARINER)
    nr = truth.ships[0].sets[0]["Nr"]
    start_value = nr.value
    nr.value = start_value * 1.15
    run = shipfit.simulate(truth, manoeuvre="zigzag:20/20", duration=300.0)
    trial = shipfit.Trial.from_arrays(t=run.t, x=run.x, y=run.y, psi=run.psi, u=run.u, v=run.v, r=run.r,
                                      delta=run.delta, name="zz20.csv")
    result = shipfit.fit(MARINER, [trial], free=["Nr"], shooting="single")
    assert result.converged
    (c,) = result.coefficients
    assert c["name"] == "Nr"
    assert c["start"] == pytest.approx(start_value, rel=1e-12)
    assert c["value"] == pytest.approx(start_value * 1.15, rel=2e-3)
    tuned = result.database.ships[0].sets[0]["Nr"]
    assert tuned.value == c["value"] and tuned.provenance == "fitted"
    assert "zz20.csv" in tuned.source
    assert "Nr" in result.summary or result.summary
    # The original database is untouched.
    assert shipfit.Database.load(MARINER).ships[0].sets[0]["Nr"].value == start_value


def test_fit_unknown_free_coefficient_raises_with_message():
    run = shipfit.simulate(MARINER, manoeuvre="turn:35", duration=60.0)
    with pytest.raises(shipfit.InputError, match="'Nxyz' is not in set"):
        shipfit.fit(MARINER, [run.to_trial()], free=["Nxyz"])


def test_trial_characteristics_from_arrays():
    run = shipfit.simulate(MARINER, manoeuvre="turn:35")
    trial = shipfit.Trial.from_arrays(t=run.t, x=run.x, y=run.y, psi=run.psi, u=run.u, v=run.v, r=run.r,
                                      delta=run.delta, delta_c_deg=run["delta_c_deg"])
    c = trial.characteristics(manoeuvre="turn:35", length=float(run.comment("L_m")),
                              speed=run.characteristics["U0_mps"], execute_time=0.0)
    assert c["tactical_diameter_m"] == pytest.approx(run.characteristics["tactical_diameter_m"], rel=1e-3)


def test_predict_returns_pred_json_dict():
    run = shipfit.simulate(MARINER, manoeuvre="zigzag:10/10")
    pred = shipfit.predict(MARINER, [run.to_trial()])
    assert set(pred) >= {"trials", "summary"}
    assert pred["trials"][0]["position_rms_m"] < 5.0


# ---- threads --------------------------------------------------------------------------------
def test_simulations_from_two_threads():
    db = shipfit.Database.load(MARINER)
    n = 200
    reference = shipfit.simulate(db, manoeuvre="turn:35").characteristics["tactical_diameter_m"]

    def work(count, results):
        for _ in range(count):
            results.append(shipfit.simulate(db, manoeuvre="turn:35").characteristics["tactical_diameter_m"])

    serial = []
    t0 = time.perf_counter()
    work(n, serial)
    t_serial = time.perf_counter() - t0
    parallel = [[], []]
    threads = [threading.Thread(target=work, args=(n // 2, parallel[i])) for i in range(2)]
    t0 = time.perf_counter()
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    t_parallel = time.perf_counter() - t0
    print(f"\n{n} Mariner turns: serial {t_serial:.3f} s, 2 threads {t_parallel:.3f} s, "
          f"speed-up {t_serial / t_parallel:.2f}")
    assert len(parallel[0]) + len(parallel[1]) == n
    assert all(d == reference for d in serial + parallel[0] + parallel[1])


def test_fit_equals_cli_fit(tool, tmp_path):
    truth = shipfit.Database.load(MARINER)
    truth.ships[0].sets[0]["Nr"].value *= 1.1
    trial_path = tmp_path / "zz20.csv"
    shipfit.simulate(truth, manoeuvre="zigzag:20/20", duration=300.0).to_csv(trial_path)
    report, tuned = tmp_path / "fit.json", tmp_path / "tuned.xml"
    subprocess.run(
        [tool, "fit", "--ship", MARINER, "--trial", str(trial_path), "--free", "Nr,Nv", "--shooting", "single",
         "--threads", "1", "--out", str(tuned), "--report", str(report), "--quiet"],
        check=True, capture_output=True,
    )
    result = shipfit.fit(MARINER, [str(trial_path)], free=["Nr", "Nv"], shooting="single")
    cli = json.loads(report.read_text())
    assert cli["converged"] == result.converged
    assert [c["name"] for c in cli["coefficients"]] == [c["name"] for c in result.coefficients]
    for ours, theirs in zip(result.coefficients, cli["coefficients"]):
        for key in ("start", "value", "std_error"):
            assert float("%.12g" % ours[key]) == theirs[key], (ours["name"], key)
    cli_set = shipfit.Database.load(str(tuned)).ships[0].sets[0]
    for c in result.coefficients:
        assert cli_set[c["name"]].value == float("%.7g" % c["value"])  # the command writes 7 digits
        assert cli_set[c["name"]].provenance == result.database.ships[0].sets[0][c["name"]].provenance == "fitted"


# ---- JSON documents against the command line's files -------------------------------------------
# Keys that differ between two runs of the same computation: the command line, the clock.
_VOLATILE = {"command", "time_s", "seconds"}


def _same_document(ours, cli, where=""):
    """FIT/SENS/UQ/VERIFY/GCI JSON equality as Json::Dump writes numbers, but for volatile keys."""
    if isinstance(cli, dict):
        assert isinstance(ours, dict), where
        assert set(ours) == set(cli), f"{where}: keys {sorted(set(ours) ^ set(cli))}"
        for k in cli:
            if k not in _VOLATILE:
                _same_document(ours[k], cli[k], f"{where}.{k}")
    elif isinstance(cli, list):
        assert isinstance(ours, list) and len(ours) == len(cli), where
        for i, (a, b) in enumerate(zip(ours, cli)):
            _same_document(a, b, f"{where}[{i}]")
    else:
        _same_json(ours, cli, where)


def _cli_json(tool, args, path):
    subprocess.run([tool] + args, check=True, capture_output=True)
    return json.loads(path.read_text())


# ---- rudder callable --------------------------------------------------------------------------
def test_constant_rudder_callable_equals_turn35():
    turn = shipfit.simulate(MARINER, manoeuvre="turn:35")
    calls = []

    def hard_over(t, state):
        calls.append(t)
        assert set(state) == {"u", "v", "r", "x", "y", "psi", "delta"}
        return 35.0

    run = shipfit.simulate(MARINER, manoeuvre="turn:35", rudder=hard_over)
    assert len(calls) > 100
    assert run.to_csv().splitlines()[-5:] == turn.to_csv().splitlines()[-5:]
    for column in turn.columns:
        assert np.array_equal(run[column], turn[column]), column
    assert run.characteristics["tactical_diameter_m"] == turn.characteristics["tactical_diameter_m"]


def test_python_autopilot_holds_a_heading():
    target = 30.0

    def autopilot(t, state):  # P on the heading error, D on the yaw rate [deg]
        return -3.0 * (state["psi"] - target) - 20.0 * state["r"]

    run = shipfit.simulate(MARINER, manoeuvre=autopilot, duration=600.0)
    assert run.characteristics["status"] == "end_time"
    assert abs(run.psi[-1] - target) < 1.0
    assert abs(run.r[-1]) < 1e-4
    # Steady: the command -3 (psi - target) is the Mariner's neutral rudder angle (about -1.1 deg).
    assert run.psi[-1] - target == pytest.approx(-run.delta[-1] / 3.0, abs=1e-5)
    assert run.comment("manoeuvre") == "python:autopilot" and run.characteristics["manoeuvre"] == "python:autopilot"
    assert np.max(np.abs(run["delta_c_deg"])) <= 40.0  # the rudder limit clips the command
    with pytest.raises(shipfit.InputError, match="duration"):
        shipfit.simulate(MARINER, manoeuvre=autopilot)


def test_rudder_callable_errors_propagate():
    def broken(t, state):
        if t > 5:
            raise ZeroDivisionError("autopilot fault")
        return 0.0

    with pytest.raises(ZeroDivisionError, match="autopilot fault"):
        shipfit.simulate(MARINER, manoeuvre="turn:35", rudder=broken)
    with pytest.raises(shipfit.InputError, match="not a number"):
        shipfit.simulate(MARINER, manoeuvre="turn:35", rudder=lambda t, s: "hard over")


def test_simulations_from_two_threads_equal_the_serial_ones():
    db = shipfit.Database.load(MARINER)
    manoeuvres = [f"zigzag:{d}/{d}" for d in (5, 10, 15, 20)] + [f"turn:{d}" for d in (10, 20, 30, 35)]
    serial = {m: shipfit.simulate(db, manoeuvre=m).to_csv() for m in manoeuvres}
    results = {}

    def work(names):
        for m in names:
            results[m] = shipfit.simulate(db, manoeuvre=m).to_csv()

    threads = [threading.Thread(target=work, args=(manoeuvres[i::2],)) for i in range(2)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    assert results == serial


# ---- fit: the workflow's FIT.json --------------------------------------------------------------
def test_fit_report_equals_cli_fit_json_and_progress(tool, tmp_path):
    truth = shipfit.Database.load(MARINER)
    truth.ships[0].sets[0]["Nr"].value *= 1.1
    trial_path = tmp_path / "zz20.csv"
    shipfit.simulate(truth, manoeuvre="zigzag:20/20", duration=300.0).to_csv(trial_path)
    report = tmp_path / "fit.json"
    cli = _cli_json(tool, ["fit", "--ship", MARINER, "--trial", str(trial_path), "--free", "Nr,Nv", "--shooting",
                           "single", "--threads", "1", "--out", str(tmp_path / "tuned.xml"), "--report", str(report),
                           "--quiet"], report)
    seen = []
    result = shipfit.fit(MARINER, [str(trial_path)], free="Nr,Nv", shooting="single", digits=7,
                         progress=lambda i, cost: seen.append((i, cost)))
    _same_document(result.report, cli)
    assert seen and all(c >= 0 for _, c in seen)
    assert min(c for _, c in seen) == pytest.approx(cli["final_cost"], rel=1e-6)
    # digits=7: the tuned database is the command's, text for text (values, errors, provenance).
    cli_set = shipfit.Database.load(str(tmp_path / "tuned.xml")).ships[0].sets[0]
    ours_set = result.database.ships[0].sets[0]
    for c in cli_set.coefficients:
        k = ours_set[c.name]
        assert (k.text, k.provenance, k.source, k.std_error) == (c.text, c.provenance, c.source, c.std_error), c.name


def test_fit_progress_exception_stops_the_fit():
    run = shipfit.simulate(MARINER, manoeuvre="zigzag:10/10", duration=200.0)

    def stop(iteration, cost):
        raise KeyboardInterrupt("enough")

    with pytest.raises(KeyboardInterrupt, match="enough"):
        shipfit.fit(MARINER, [run.to_trial()], free=["Nr"], shooting="single", progress=stop)


def test_fit_bad_bound_raises_the_cli_message():
    run = shipfit.simulate(MARINER, manoeuvre="turn:35", duration=60.0)
    with pytest.raises(shipfit.InputError, match="--bound"):
        shipfit.fit(MARINER, [run.to_trial()], free=["Nr"], bounds={"Nr": (1.0, -1.0)})


# ---- sensitivity, uncertainty --------------------------------------------------------------------
def test_sensitivity_equals_cli_sens_json(tool, tmp_path):
    path = tmp_path / "sens.json"
    cli = _cli_json(tool, ["sensitivity", "--ship", MARINER, "--manoeuvre", "turn:35", "--coefficients", "Nr,Nd",
                           "--metrics", "advance_m,tactical_diameter_m", "--threads", "1", "--summary", str(path)],
                    path)
    ours = shipfit.sensitivity(MARINER, manoeuvre="turn:35", coefficients=["Nr", "Nd"],
                               metrics="advance_m,tactical_diameter_m", threads=1)
    _same_document(ours, cli)
    assert len(ours["elasticities"]) == 4
    with pytest.raises(shipfit.InputError, match="'Nxyz' is not in set"):
        shipfit.sensitivity(MARINER, coefficients=["Nxyz"])


def test_uncertainty_equals_cli_uq_json(tool, tmp_path):
    path = tmp_path / "uq.json"
    cli = _cli_json(tool, ["uncertainty", "--ship", MARINER, "--manoeuvre", "turn:35", "--sigma", "0.05",
                           "--coefficients", "Nr,Nv", "--samples", "20", "--seed", "7", "--threads", "2",
                           "--summary", str(path)], path)
    ours = shipfit.uncertainty(MARINER, manoeuvre="turn:35", sigma=0.05, coefficients="Nr,Nv", samples=20, seed=7,
                               threads=2)
    _same_document(ours, cli)
    assert ours["metrics"]["tactical_diameter_m"]["std"] > 0
    with pytest.raises(shipfit.InputError, match="not both"):
        shipfit.uncertainty(MARINER, sigma=0.05, from_fit="fit.json", samples=10)
    with pytest.raises(shipfit.InputError, match="relative sigma"):
        shipfit.uncertainty(MARINER, sigma=2.0, samples=10)


# ---- verification ---------------------------------------------------------------------------------
def test_verify_equals_cli_verify_json(tool, tmp_path):
    path = tmp_path / "verify.json"
    cli = _cli_json(tool, ["verify", "--ship", MARINER, "--manoeuvre", "turn:35", "--steps", "0.4,0.8,1.6",
                           "--metrics", "advance_m,tactical_diameter_m", "--summary", str(path)], path)
    ours = shipfit.verify(MARINER, manoeuvre="turn:35", steps=[0.4, 0.8, 1.6], metrics=["advance_m",
                                                                                        "tactical_diameter_m"])
    _same_document(ours, cli)
    with pytest.raises(shipfit.InputError, match="--steps"):
        shipfit.verify(MARINER, steps="1.6,0.8,0.4")


def test_gci_equals_cli_gci_json(tool, tmp_path):
    path = tmp_path / "gci.json"
    cli = _cli_json(tool, ["gci", "--fine", "0.9705", "--medium", "0.96854", "--coarse", "0.96178", "--r21", "2",
                           "--r32", "2", "--summary", str(path)], path)
    ours = shipfit.gci(0.9705, 0.96854, 0.96178, 2, 2)
    _same_document(ours, cli)
    with pytest.raises(shipfit.InputError):
        shipfit.gci(1.0, 0.9, 0.8, 1.0, 2.0)


def test_fill_equals_cli_fill(tool, tmp_path):
    out = tmp_path / "filled.xml"
    example = str(pathlib.Path(MARINER).parent / "kvlcc2-bare.xml")
    subprocess.run([tool, "fill", "--ship", example, "--out", str(out)], check=True, capture_output=True)
    result = shipfit.fill(example)
    assert result.report["filled"]
    cli = shipfit.Database.load(str(out))
    for s_ours, s_cli in zip(result.database.ships[0].sets, cli.ships[0].sets):
        assert [(c.name, c.text) for c in s_ours.coefficients] == [(c.name, c.text) for c in s_cli.coefficients]
    result.save(tmp_path / "py.xml")
    with pytest.raises(shipfit.InputError, match="--method"):
        shipfit.fill(example, method="nonsense")


def test_predict_equals_cli_pred_json(tool, tmp_path):
    trial = tmp_path / "zz.csv"
    shipfit.simulate(MARINER, manoeuvre="zigzag:10/10").to_csv(trial)
    path = tmp_path / "pred.json"
    cli = _cli_json(tool, ["predict", "--ship", MARINER, "--trial", str(trial), "--report", str(path)], path)
    ours = shipfit.predict(MARINER, [str(trial)])
    _same_document(ours, cli)


# ---- trial characteristics --------------------------------------------------------------------
def test_trial_characteristics_equal_cli_summary(tool, tmp_path):
    trial_path = str(SOURCE_DIR / "trials" / "mariner" / "turn35.csv")
    summary = tmp_path / "c.json"
    cli = _cli_json(tool, ["characteristics", "--trial", trial_path, "--manoeuvre", "turn:35", "--length", "160.93",
                           "--summary", str(summary)], summary)
    ours = shipfit.Trial.read(trial_path).characteristics(manoeuvre="turn:35", length=160.93)
    ours["trial"] = cli["trial"]  # the command names the file as given, Python by the trial's name
    _same_document(ours, cli)


def test_turn_analysed_as_zigzag_raises_the_cli_message():
    trial = shipfit.Trial.read(str(SOURCE_DIR / "trials" / "mariner" / "turn35.csv"))
    with pytest.raises(shipfit.InputError, match="the rudder never reverses"):
        trial.characteristics(manoeuvre="zigzag:10/10")


# ---- validate ------------------------------------------------------------------------------------
def test_validate_equals_cli_validate_json(tool, tmp_path):
    trial = str(SOURCE_DIR / "trials" / "mariner" / "turn35.csv")
    uq_path = tmp_path / "uq.json"
    _cli_json(tool, ["uncertainty", "--ship", MARINER, "--manoeuvre", "turn:35", "--sigma", "0.05", "--samples", "60",
                     "--summary", str(uq_path)], uq_path)
    summary = tmp_path / "validate.json"
    cli = _cli_json(tool, ["validate", "--ship", MARINER, "--trial", trial, "--manoeuvre", "turn:35", "--uncertainty",
                           str(uq_path), "--data-uncertainty-percent", "2", "--summary", str(summary)], summary)
    ours = shipfit.validate(MARINER, trial, "turn:35", uncertainty=str(uq_path), data_uncertainty_percent=2.0)
    _same_document(ours, cli)
    assert [r["metric"] for r in ours["rows"]][0] == "advance_m"
    assert all(r["U_V"] is not None for r in ours["rows"])
    # The uncertainty as the dict shipfit.uncertainty returns gives the same U_V.
    from_dict = shipfit.validate(MARINER, trial, "turn:35", uncertainty=json.loads(uq_path.read_text()),
                                 data_uncertainty_percent=2.0)
    assert [r["U_V"] for r in from_dict["rows"]] == [r["U_V"] for r in ours["rows"]]


def test_validate_a_turn_as_a_zigzag_raises_the_cli_message():
    trial = str(SOURCE_DIR / "trials" / "mariner" / "turn35.csv")
    with pytest.raises(shipfit.InputError, match="the rudder never reverses"):
        shipfit.validate(MARINER, trial, "zigzag:10/10")


# ---- ranges: the library's IsValid() message, named by the keyword -------------------------------
def test_ranges_carry_the_library_message_named_by_the_keyword():
    cases = [
        (lambda: shipfit.simulate(MARINER, tolerance=1.0), "tolerance: tolerance must be in [1e-14, 0.1]"),
        (lambda: shipfit.simulate(MARINER, integrator="rk4", step=1e-9), "step: step must be in [0.0001, 10] s"),
        (lambda: shipfit.simulate(MARINER, speed=1000.0), "speed: approach_speed must be in [0, 100] m/s"),
        (lambda: shipfit.simulate(MARINER, sample=100.0), "sample: sample must be in [0.001, 60] s"),
        (lambda: shipfit.simulate(MARINER, duration=1e5, sample=0.001), "duration: duration 100000 s with sample"),
        (lambda: shipfit.sensitivity(MARINER, relative_step=0.5), "relative_step: relative_step must be in (0, 0.05]"),
        (lambda: shipfit.sensitivity(MARINER, threads=1000), "threads: threads must be in [0, 256]"),
        (lambda: shipfit.uncertainty(MARINER, sigma=0.05, samples=1), "samples: samples must be at least 2 and at most 1000000"),
        (lambda: shipfit.uncertainty(MARINER, sigma=0.05, samples=4, tolerance=1e-20),
         "tolerance: tolerance must be in [1e-14, 0.1]"),
        (lambda: shipfit.fit(MARINER, trials=[str(SOURCE_DIR / "trials/mariner/zigzag20.csv")], free="Yd", step=100.0),
         "step: max_step must be in (0, 60] s"),
        (lambda: shipfit.fit(MARINER, trials=[str(SOURCE_DIR / "trials/mariner/zigzag20.csv")], free="Yd",
                             max_iterations=0), "max_iterations: max_iterations must be in [1, 10000]"),
        (lambda: shipfit.fit(MARINER, trials=[str(SOURCE_DIR / "trials/mariner/zigzag20.csv")], free="Yd",
                             reference_speed=-1.0), "reference_speed: reference_speed must be in [0, 100] m/s"),
        (lambda: shipfit.predict(MARINER, trials=[str(SOURCE_DIR / "trials/mariner/zigzag20.csv")], tolerance=0.5),
         "tolerance: tolerance must be in [1e-14, 0.1]"),
    ]
    for call, message in cases:
        with pytest.raises(shipfit.InputError) as e:
            call()
        assert message in str(e.value), (message, str(e.value))
