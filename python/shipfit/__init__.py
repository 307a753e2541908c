"""shipfit: ship manoeuvring models from Python (docs/python.md).

The same library as the ``shipfit`` command line and the GUI, with numpy arrays::

    import shipfit
    db = shipfit.Database.load("coefficients/mariner.xml")
    run = shipfit.simulate(db, manoeuvre="turn:35")
    run.characteristics["tactical_diameter_m"]
    trial = shipfit.Trial.from_arrays(t=run.t, x=run.x, y=run.y, psi=run.psi, u=run.u, v=run.v,
                                      r=run.r, delta=run.delta)
    result = shipfit.fit(db, [trial], free=["Yv", "Nr"])
    result.database.save("tuned.xml")

Units are those of the run/trial CSV files (docs/file_formats.md): t [s], x, y [m], psi [deg],
u, v [m/s], r [deg/s], delta [deg], positive rudder = starboard. Errors in the input raise
:class:`InputError` (a ``ValueError``) with the command line's message.

Simulation, characteristics, fitting, prediction and the analyses release the GIL: simulations
from several Python threads run in parallel. Python callbacks (a rudder callable, a fit's
progress) are called with the GIL acquired.
"""

from __future__ import annotations

import json
import os
import warnings
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np

from . import _shipfit
from ._shipfit import Coefficient, CoefficientSet, Database, InputError, Ship, Trajectory

__version__ = _shipfit.__version__
InputError.__module__ = "shipfit"

__all__ = [
    "Coefficient",
    "CoefficientSet",
    "Database",
    "FillResult",
    "FitResult",
    "InputError",
    "Run",
    "Ship",
    "Trial",
    "fill",
    "fit",
    "gci",
    "predict",
    "sensitivity",
    "simulate",
    "uncertainty",
    "validate",
    "verify",
]

#: The run/trial CSV channels: short name -> CSV column.
CHANNELS = {
    "t": "t_s",
    "x": "x_m",
    "y": "y_m",
    "psi": "psi_deg",
    "u": "u_mps",
    "v": "v_mps",
    "r": "r_degps",
    "delta": "delta_deg",
}


# ---- the ship reference -------------------------------------------------------------------------
def _resolve(ship_or_path: Any) -> Tuple[Database, str]:
    """(database, ship id) of a path "FILE[#ID]", a Database (its first ship) or (Database, id)."""
    if isinstance(ship_or_path, Database):
        return ship_or_path, ""
    if isinstance(ship_or_path, tuple) and len(ship_or_path) == 2 and isinstance(ship_or_path[0], Database):
        return ship_or_path[0], str(ship_or_path[1])
    if isinstance(ship_or_path, (str, os.PathLike)):
        text = os.fspath(ship_or_path)
        file, _, ship_id = text.partition("#")
        return Database.load(file), ship_id
    raise InputError(
        "ship: expected a database path 'FILE[#ID]', a shipfit.Database or (Database, ship_id), got "
        + type(ship_or_path).__name__
    )


def _command(name: str, **kwargs: Any) -> str:
    """The 'command:' comment of a run file written from Python."""
    given = ", ".join(f"{k}={v!r}" for k, v in kwargs.items() if v is not None)
    return f"python shipfit.{name}({given})"


def _columns_to_arrays(columns: Mapping[str, np.ndarray]) -> Dict[str, np.ndarray]:
    return {name: np.asarray(values) for name, values in columns.items()}


# ---- trajectories -------------------------------------------------------------------------------
class _Samples:
    """Common part of Run and Trial: columns by CSV name in file units."""

    def __init__(self, trajectory: Trajectory, name: str = "") -> None:
        self._trajectory = trajectory
        self._columns = _columns_to_arrays(trajectory.columns())
        self.name = name

    # The channels as attributes (None when the record has no such channel).
    def _channel(self, short: str) -> Optional[np.ndarray]:
        return self._columns.get(CHANNELS[short])

    @property
    def t(self) -> np.ndarray:
        """Time [s]."""
        return self._columns["t_s"]

    @property
    def x(self) -> Optional[np.ndarray]:
        """North position of midship [m]."""
        return self._channel("x")

    @property
    def y(self) -> Optional[np.ndarray]:
        """East position of midship [m]."""
        return self._channel("y")

    @property
    def psi(self) -> Optional[np.ndarray]:
        """Heading [deg], unwrapped."""
        return self._channel("psi")

    @property
    def u(self) -> Optional[np.ndarray]:
        """Surge speed over ground [m/s]."""
        return self._channel("u")

    @property
    def v(self) -> Optional[np.ndarray]:
        """Sway speed over ground [m/s]."""
        return self._channel("v")

    @property
    def r(self) -> Optional[np.ndarray]:
        """Yaw rate [deg/s]."""
        return self._channel("r")

    @property
    def delta(self) -> Optional[np.ndarray]:
        """Actual rudder angle [deg], positive = starboard."""
        return self._channel("delta")

    @property
    def columns(self) -> List[str]:
        """The CSV column names, in file order."""
        return list(self._columns)

    @property
    def comments(self) -> List[str]:
        """The '#' comment lines (without '# ')."""
        return list(self._trajectory.comments)

    def comment(self, key: str) -> str:
        """The value of a '# key: value' comment, or ''."""
        return self._trajectory.comment(key)

    def __getitem__(self, name: str) -> np.ndarray:
        """A column by CSV name ('delta_c_deg', 'psi_deg') or short channel name ('psi')."""
        if name in self._columns:
            return self._columns[name]
        if name in CHANNELS and CHANNELS[name] in self._columns:
            return self._columns[CHANNELS[name]]
        raise KeyError(f"no column '{name}' (columns: {', '.join(self._columns)})")

    def __contains__(self, name: str) -> bool:
        return name in self._columns or (name in CHANNELS and CHANNELS[name] in self._columns)

    def __len__(self) -> int:
        return len(self._trajectory)

    def to_csv(self, path: Optional[Union[str, os.PathLike]] = None) -> str:
        """The CSV text (the library's writer); written atomically to `path` when given."""
        text = self._trajectory.to_csv()
        if path is not None:
            _shipfit.write_file_atomically(os.fspath(path), text)
        return text

    def to_pandas(self):
        """A pandas DataFrame of the columns (CSV names), indexed by nothing (t_s is a column)."""
        try:
            import pandas as pd  # noqa: WPS433
        except ImportError as e:  # pragma: no cover - depends on the installation
            raise ImportError("to_pandas() needs pandas (apt-get install python3-pandas)") from e
        return pd.DataFrame({name: values for name, values in self._columns.items()})

    def to_dict(self) -> Dict[str, np.ndarray]:
        """The columns by CSV name (copies)."""
        return {k: v.copy() for k, v in self._columns.items()}


class Run(_Samples):
    """A simulated run: the columns of `shipfit simulate --out` and the RUN.json keys.

    Attributes: ``t, x, y, psi, u, v, r, delta`` (numpy arrays in the CSV's units), extra
    columns by name (``run["delta_c_deg"]``, ``run["U_mps"]``), ``characteristics`` (dict, the
    keys of RUN.json), ``report`` (the text the command prints), ``notes``.
    """

    def __init__(self, trajectory: Trajectory, characteristics: Dict[str, Any], report: str, notes: List[str]):
        super().__init__(trajectory, "run")
        self.characteristics: Dict[str, Any] = characteristics
        self.report: str = report
        self.notes: List[str] = list(notes)

    def to_trial(self) -> "Trial":
        """This run as a trial (for fit and predict)."""
        return Trial(self._trajectory, "simulated run")

    def __repr__(self) -> str:
        c = self.characteristics
        return f"<Run {c.get('ship')} {c.get('manoeuvre')}: {len(self)} samples, {c.get('status')}>"


class Trial(_Samples):
    """A measured (or synthetic) trial: read from a CSV file or built from arrays."""

    @classmethod
    def read(cls, path: Union[str, os.PathLike]) -> "Trial":
        """Reads a trial CSV (docs/file_formats.md). Raises InputError naming file and line."""
        path = os.fspath(path)
        return cls(_shipfit.read_trajectory_csv(path), path)

    @classmethod
    def from_arrays(
        cls,
        t: Sequence[float],
        x: Optional[Sequence[float]] = None,
        y: Optional[Sequence[float]] = None,
        psi: Optional[Sequence[float]] = None,
        u: Optional[Sequence[float]] = None,
        v: Optional[Sequence[float]] = None,
        r: Optional[Sequence[float]] = None,
        delta: Optional[Sequence[float]] = None,
        *,
        weight: Optional[Sequence[float]] = None,
        execute_time: Optional[float] = None,
        comments: Sequence[str] = (),
        name: str = "arrays",
        **extra: Sequence[float],
    ) -> "Trial":
        """A trial from arrays in file units (s, m, deg, m/s, deg/s). NaN = missing value.

        Extra keyword arguments are extra columns in the units of their name, e.g.
        ``delta_c_deg=...``, ``n_rps=...``, ``wind_true_mps=...``.
        """
        columns: Dict[str, Any] = {"t_s": t}
        for short, values in (("x", x), ("y", y), ("psi", psi), ("u", u), ("v", v), ("r", r), ("delta", delta)):
            if values is not None:
                columns[CHANNELS[short]] = values
        if weight is not None:
            columns["weight"] = weight
        columns.update(extra)
        return cls(_shipfit.trajectory_from_columns(columns, list(comments), execute_time), name)

    @classmethod
    def from_pandas(cls, frame, name: str = "DataFrame", execute_time: Optional[float] = None) -> "Trial":
        """A trial from a DataFrame whose columns are the CSV names (t_s, x_m, ..., extras)."""
        columns = {str(c): np.asarray(frame[c], dtype=float) for c in frame.columns}
        return cls(_shipfit.trajectory_from_columns(columns, [], execute_time), name)

    @property
    def execute_time(self) -> Optional[float]:
        """The execute time [s] (file's '# execute_time_s:'), or None."""
        return self._trajectory.execute_time

    def characteristics(
        self,
        manoeuvre: Optional[str] = None,
        length: Optional[float] = None,
        speed: Optional[float] = None,
        execute_time: Optional[float] = None,
    ) -> Dict[str, Any]:
        """The manoeuvre characteristics (`shipfit characteristics`, docs/characteristics.md keys).

        manoeuvre: "turn:35", "zigzag:10/10", ... (default: the file's '# manoeuvre:' comment);
        length [m] and speed [m/s]: ship length and approach speed (default: the '# L_m:' and
        '# U0_mps:' comments, else the first u sample); execute_time [s]: overrides the file's.
        Returns the dict of `shipfit characteristics --summary` (with "trial", "manoeuvre", "U0_mps",
        "L_m"); without L the quantities relative to L and the IMO criteria are left out. A zigzag
        whose rudder never reverses raises InputError; a rudder step far from the default execute
        warns (warnings.warn), as the command does.
        """
        manoeuvre = manoeuvre or self.comment("manoeuvre")
        if not manoeuvre:
            raise InputError(f"{self.name}: give manoeuvre= (the trial has no '# manoeuvre:' comment)")

        # As `shipfit characteristics` (workflows/trial_analysis.h): L and U0 given, else the '# L_m:'
        # and '# U0_mps:' comments, else (U0) the first u sample or the speed over ground; without L
        # the quantities relative to L and the IMO criteria are left out, as the command does.
        _length, speed_mps = _shipfit.trial_scale(self._trajectory, float(length or 0.0), float(speed or 0.0))
        if not speed_mps > 0:
            raise InputError(f"{self.name}: give speed= (the trial has no '# U0_mps:' comment and no u or positions)")
        traj = self._trajectory
        if execute_time is not None:
            # A copy with the execute time set: the trial itself is unchanged.
            traj = traj.copy()
            traj.execute_time = float(execute_time)
        result, _text, warning = _shipfit.characteristics(
            traj, manoeuvre, float(length or 0.0), float(speed or 0.0), self.name
        )
        if warning:
            warnings.warn(warning, stacklevel=2)
        return result

    def __repr__(self) -> str:
        return f"<Trial {self.name}: {len(self)} samples, columns {', '.join(self.columns)}>"


def _trials(trials: Any) -> List[Tuple[str, Trajectory]]:
    if isinstance(trials, (str, os.PathLike, _Samples)):
        trials = [trials]
    out = []
    for i, item in enumerate(trials):
        if isinstance(item, (str, os.PathLike)):
            trial = Trial.read(item)
        elif isinstance(item, Run):
            trial = item.to_trial()
        elif isinstance(item, Trial):
            trial = item
        else:
            raise InputError(f"trials[{i}]: expected a path or a shipfit.Trial, got {type(item).__name__}")
        name = trial.name if trial.name not in ("", "arrays") else f"trial{i + 1}"
        out.append((name, trial._trajectory))
    return out


# ---- simulate -----------------------------------------------------------------------------------
#: A rudder callable: delta_c(t, state) -> commanded rudder angle [deg], state a dict of u, v [m/s],
#: r [deg/s], x, y [m], psi, delta [deg] (the run file's units).
RudderCallable = Callable[[float, Dict[str, float]], float]


def simulate(
    ship_or_path: Any,
    manoeuvre: Union[str, RudderCallable] = "turn:35",
    speed: Optional[float] = None,
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    integrator: str = "dopri",
    tolerance: float = 1e-6,
    step: float = 0.05,
    sample: float = 1.0,
    duration: Optional[float] = None,
    set: Optional[str] = None,  # noqa: A002 - the command's option name
    drift_correction: bool = False,
    neutral_rudder: bool = False,
    rudder: Optional[RudderCallable] = None,
    noise: Union[None, str, Mapping[str, float]] = None,
    seed: int = 1,
) -> Run:
    """Simulates a manoeuvre, as ``shipfit simulate`` (the same library workflow, same settings).

    ship_or_path: "FILE[#ID]", a Database (its first ship) or (Database, ship_id).
    manoeuvre: turn:35 | turn:-35 | zigzag:10/10 | pullout:35 | spiral | rudder:FILE.csv, or a
    Python callable (see ``rudder``; then ``duration`` is required). speed: approach speed [m/s]
    (default: the ship's U0). rpm: revolutions [1/s] or "self-propelled" (MMG sets need them).
    wind: (speed m/s, from deg); current: (speed m/s, towards deg). integrator: rk4 | cashkarp |
    dopri, tolerance (adaptive), step [s] (rk4), sample [s] output interval, duration [s]
    (default: until the manoeuvre is complete), set: the coefficient set (default: the ship's
    first).

    rudder: a callable ``delta_c(t, state) -> deg`` (an autopilot) that replaces the manoeuvre's
    rudder orders: t [s], state a dict u, v [m/s], r [deg/s], x, y [m], psi, delta [deg]. The
    servo acts on its value as on any order (rudder limit, rate limit, lag). The manoeuvre still
    ends the run (a turn at 540 deg) unless ``duration`` is given. It is called at every
    right-hand-side evaluation with the GIL held: the slow path (docs/python.md).

    noise: a synthetic trial, as ``--noise`` ("x=1,y=1,psi=0.1,..." or a dict, file units) with
    ``seed``: noise added after the characteristics, extra columns dropped.

    Returns a :class:`Run`. Raises InputError (bad input, diverged simulation) with the CLI's
    message. The GIL is released while the simulation runs (but for the rudder callable's calls).
    """
    if callable(manoeuvre):
        if rudder is not None:
            raise InputError("give the rudder callable as manoeuvre= or as rudder=, not both")
        if not duration:
            raise InputError("manoeuvre=callable: give duration= (an autopilot's run has no natural end)")
        manoeuvre, rudder = "", manoeuvre
    db, ship_id = _resolve(ship_or_path)
    command = _command("simulate", manoeuvre=manoeuvre or None, speed=speed, rpm=rpm, wind=wind, current=current,
                       duration=duration, rudder=getattr(rudder, "__name__", None) if rudder else None)
    trajectory, characteristics, report, notes = _shipfit.simulate(
        db, ship_id, set or "", manoeuvre, float(speed or 0.0), rpm, wind, current, integrator,
        float(tolerance), float(step), float(sample), float(duration or 0.0), bool(drift_correction),
        bool(neutral_rudder), command, rudder, _sigma_text(noise), int(seed),
    )
    return Run(trajectory, characteristics, report, notes)


# ---- fit ------------------------------------------------------------------------------------------
class FitResult:
    """The result of :func:`fit`.

    report: the FIT.json dict of ``shipfit fit --report`` (the same library document: costs,
    coefficients with correlation and priors, per-trial RMS and prediction). coefficients: list
    of dicts name, start, value, std_error (None when not available), at_bound, in the set's
    stored convention; converged, usable; summary (the solver's brief report); resimulated: the
    trials re-simulated with the fitted values; database: a tuned copy of the database (fitted
    values, provenance "fitted"), written only by :meth:`save`.
    """

    def __init__(self, raw: Dict[str, Any]) -> None:
        self.database: Database = raw["database"]
        self.coefficients: List[Dict[str, Any]] = raw["coefficients"]
        self.converged: bool = raw["converged"]
        self.usable: bool = raw["usable"]
        self.summary: str = raw["summary"]
        self.start: str = raw["start"]
        self.resimulated: List[Trial] = [Trial(t, name) for name, t in raw["resimulated"]]
        self.report: Dict[str, Any] = raw["report"]

    @property
    def values(self) -> Dict[str, float]:
        """Fitted values by name (stored convention)."""
        return {c["name"]: c["value"] for c in self.coefficients}

    def save(self, path: Union[str, os.PathLike], keep_backup: bool = False) -> None:
        """Writes the tuned database atomically."""
        self.database.save(os.fspath(path), keep_backup)

    def save_report(self, path: Union[str, os.PathLike]) -> None:
        """Writes the FIT.json report (for ``shipfit uncertainty --from-fit``), atomically."""
        _shipfit.write_file_atomically(os.fspath(path), json.dumps(self.report, indent=2) + "\n")

    def __repr__(self) -> str:
        names = ", ".join(c["name"] for c in self.coefficients)
        return f"<FitResult {'converged' if self.converged else 'NOT converged'}: {names}>"


def _sigma_text(sigma: Union[None, str, Mapping[str, float]]) -> str:
    if sigma is None:
        return ""
    if isinstance(sigma, str):
        return sigma
    return ",".join(f"{k}={float(v)!r}" for k, v in sigma.items())


def _names(names: Union[None, str, Iterable[str]]) -> List[str]:
    """A list of names from a list or "A,B,C" ("all" or None: [] = every one)."""
    if names is None:
        return []
    if isinstance(names, str):
        return [] if names.strip() == "all" else [n.strip() for n in names.split(",") if n.strip()]
    return [str(n) for n in names]


def fit(
    ship_or_path: Any,
    trials: Any,
    free: Union[str, Iterable[str]],
    shooting: str = "auto",
    sigma: Union[None, str, Mapping[str, float]] = None,
    priors: Optional[Mapping[str, float]] = None,
    bounds: Optional[Mapping[str, Tuple[float, float]]] = None,
    set: Optional[str] = None,  # noqa: A002
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    initial_state: str = "estimated",
    max_iterations: int = 100,
    step: float = 1.0,
    threads: int = 0,
    verbose: bool = False,
    *,
    fixed: Union[None, str, Iterable[str]] = None,
    prior_sigma: float = 0.0,
    loss: str = "none",
    start: str = "database",
    initial_window: float = 1.0,
    reference_speed: float = 0.0,
    digits: int = 0,
    progress: Optional[Callable[[int, float], Any]] = None,
) -> FitResult:
    """Output-error identification of coefficients from trials, as ``shipfit fit`` (the same
    library workflow: setup, solve, FIT.json, write-back).

    trials: paths, :class:`Trial` or :class:`Run` objects (or one of them). free: coefficient
    names (a list or "A,B") or a preset linear | nonlinear | missing; fixed: names removed from
    it. shooting: single | multiple:SEGMENT_S | auto. sigma: measurement sigmas, a dict or
    "x=1,y=1,psi=0.1,u=0.02,v=0.02,r=0.01" (file units). priors: {name: sigma}, a Gaussian prior
    around the start value; prior_sigma: REL on every free coefficient. bounds: {name: (lo, hi)}
    in the set's stored convention. loss: none | huber:S | cauchy:S. start: database |
    regression. initial_state: estimated | measured | prior. step: largest RK4 step [s].
    threads: Jacobian threads (0 = all cores, as ``shipfit fit``; 1 gives bit-for-bit the same
    result on every machine).
    digits: significant digits of the values written into result.database (0: the shortest text
    that reads back to the same double; ``shipfit fit`` writes 7).

    progress: ``progress(iteration, cost)`` after every solver iteration, called with the GIL
    acquired (an exception in it stops the fit and is raised). The GIL is released while the fit
    runs. Raises InputError with the command line's message for a configuration that cannot be
    fitted (unknown coefficient, bad bound, ...).
    """
    db, ship_id = _resolve(ship_or_path)
    setup = _shipfit.FitSetupOptions()
    setup.free = ",".join(_names(free)) if not isinstance(free, str) else free
    setup.fixed = ",".join(_names(fixed))
    setup.bounds = [f"{k}={float(lo)!r}:{float(hi)!r}" for k, (lo, hi) in (bounds or {}).items()]
    setup.priors = [f"{k}={float(v)!r}" for k, v in (priors or {}).items()]
    setup.prior_sigma = float(prior_sigma)
    setup.loss = loss
    setup.shooting = shooting
    setup.sigma = _sigma_text(sigma)
    setup.start = start
    command = _command("fit", free=setup.free, shooting=shooting, sigma=setup.sigma or None)
    raw = _shipfit.fit(
        db, ship_id, set or "", _trials(trials), setup, rpm, wind, current, initial_state, float(initial_window),
        int(max_iterations), float(step), float(reference_speed), int(threads), bool(verbose), int(digits),
        command, progress,
    )
    return FitResult(raw)


# ---- predict --------------------------------------------------------------------------------------
def predict(
    ship_or_path: Any,
    trials: Any,
    set: Optional[str] = None,  # noqa: A002
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    closed_loop: str = "auto",
    initial_window: float = 1.0,
    integrator: str = "dopri",
    tolerance: float = 1e-6,
    reference_speed: float = 0.0,
) -> Dict[str, Any]:
    """Held-out prediction of trials, as ``shipfit predict``: the PRED.json dict.

    {"trials": [...], "summary": {...}, "ship", "set", ...} (docs/prediction.md). The GIL is
    released.
    """
    db, ship_id = _resolve(ship_or_path)
    return _shipfit.predict(
        db, ship_id, set or "", _trials(trials), rpm, wind, current, closed_loop, float(initial_window),
        integrator, float(tolerance), float(reference_speed), _command("predict", closed_loop=closed_loop),
    )


def validate(
    ship_or_path: Any,
    trial: Any,
    manoeuvre: str,
    uncertainty: Union[None, str, os.PathLike, Mapping[str, Any]] = None,
    data_uncertainty_percent: float = 0.0,
    metrics: Union[None, str, Iterable[str]] = None,
    tolerance: float = 1e-8,
    set: Optional[str] = None,  # noqa: A002
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    drift_correction: bool = False,
) -> Dict[str, Any]:
    """Predicted against measured characteristics of a trial, as ``shipfit validate``: the
    VALIDATE.json dict (``--summary``; rows of S, D, error %, E = D - S, and U_SN, U_D, U_V and
    "validated" where the uncertainty is known; docs/verification.md).

    trial: a path or a :class:`Trial`; uncertainty: a UQ.json path or the dict
    :func:`uncertainty` returns (U_SN = 2 std); data_uncertainty_percent: U_D in % of |D|. The
    GIL is released.
    """
    db, ship_id = _resolve(ship_or_path)
    ((name, trajectory),) = _trials([trial])
    uncertainty_file, uncertainty_std = "", None
    if isinstance(uncertainty, (str, os.PathLike)):
        uncertainty_file = os.fspath(uncertainty)
    elif uncertainty is not None:
        uncertainty_std = {k: float(v["std"]) for k, v in uncertainty["metrics"].items() if v.get("std") is not None}
    return _shipfit.validate(
        db, ship_id, set or "", trajectory, name, manoeuvre, uncertainty_file, uncertainty_std,
        float(data_uncertainty_percent), _names(metrics), float(tolerance), rpm, wind, current, bool(drift_correction),
    )


# ---- analyses -------------------------------------------------------------------------------------
def sensitivity(
    ship_or_path: Any,
    manoeuvre: str = "turn:35",
    coefficients: Union[None, str, Iterable[str]] = None,
    metrics: Union[None, str, Iterable[str]] = None,
    relative_step: float = 1e-3,
    tolerance: float = 1e-9,
    set: Optional[str] = None,  # noqa: A002
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    threads: int = 0,
    drift_correction: bool = False,
) -> Dict[str, Any]:
    """Elasticities of the characteristics to the coefficients, as ``shipfit sensitivity``: the
    SENS.json dict (docs/sensitivity_uncertainty.md). coefficients, metrics: lists or "A,B"
    (default: all). threads: simulation workers (0 = all cores; results do not depend on it).
    The GIL is released.
    """
    db, ship_id = _resolve(ship_or_path)
    return _shipfit.sensitivity(
        db, ship_id, set or "", manoeuvre, _names(coefficients), _names(metrics), float(relative_step),
        float(tolerance), rpm, wind, current, int(threads), bool(drift_correction),
        _command("sensitivity", manoeuvre=manoeuvre),
    )


def uncertainty(
    ship_or_path: Any,
    manoeuvre: str = "turn:35",
    samples: int = 1000,
    sigma: Optional[float] = None,
    from_fit: Union[None, str, os.PathLike, Mapping[str, Any], "FitResult"] = None,
    coefficients: Union[None, str, Iterable[str]] = None,
    metrics: Union[None, str, Iterable[str]] = None,
    seed: int = 1,
    threads: int = 0,
    tolerance: float = 1e-6,
    set: Optional[str] = None,  # noqa: A002
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    drift_correction: bool = False,
) -> Dict[str, Any]:
    """Monte-Carlo propagation of coefficient uncertainty, as ``shipfit uncertainty``: the UQ.json
    dict. Give ``sigma`` (independent relative sigma REL, on ``coefficients``, default all) or
    ``from_fit`` (a FIT.json path, its dict, or a :class:`FitResult`). The GIL is released while
    the samples run (threads: 0 = all cores; the results depend on the seed alone).
    """
    db, ship_id = _resolve(ship_or_path)
    name = ""
    if isinstance(from_fit, FitResult):
        from_fit, name = from_fit.report, "FitResult.report"
    elif isinstance(from_fit, (str, os.PathLike)):
        from_fit = name = os.fspath(from_fit)
    elif from_fit is not None:
        name = "from_fit"
    return _shipfit.uncertainty(
        db, ship_id, set or "", manoeuvre, int(samples), None if sigma is None else float(sigma), from_fit, name,
        _names(coefficients), _names(metrics), int(seed), int(threads), float(tolerance), rpm, wind, current,
        bool(drift_correction), _command("uncertainty", manoeuvre=manoeuvre, samples=samples, sigma=sigma),
    )


# ---- verification ---------------------------------------------------------------------------------
def verify(
    ship_or_path: Any,
    manoeuvre: str = "turn:35",
    steps: Union[str, Sequence[float]] = "0.4,0.8,1.6",
    metrics: Union[None, str, Iterable[str]] = None,
    speed: float = 0.0,
    sample: float = 1.0,
    set: Optional[str] = None,  # noqa: A002
    rpm: Union[None, float, str] = None,
    wind: Optional[Tuple[float, float]] = None,
    current: Optional[Tuple[float, float]] = None,
    drift_correction: bool = False,
) -> Dict[str, Any]:
    """Time-step convergence of the characteristics (RK4 at three steps, fine to coarse), as
    ``shipfit verify``: the VERIFY.json dict (docs/verification.md). The GIL is released.
    """
    db, ship_id = _resolve(ship_or_path)
    if not isinstance(steps, str):
        steps = ",".join(repr(float(h)) for h in steps)
    document, _report = _shipfit.verify(
        db, ship_id, set or "", manoeuvre, steps, _names(metrics), float(speed), float(sample), rpm, wind, current,
        bool(drift_correction),
    )
    return document


def gci(
    fine: float, medium: float, coarse: float, r21: float, r32: float, fs: float = 1.25, formal_order: float = 4.0
) -> Dict[str, Any]:
    """Grid convergence index of three solutions S1 (fine), S2, S3 with refinement ratios r21 = h2/h1
    and r32 = h3/h2, as ``shipfit gci``: the GCI.json dict (docs/verification.md)."""
    document, _report = _shipfit.gci(
        float(fine), float(medium), float(coarse), float(r21), float(r32), float(fs), float(formal_order)
    )
    return document


class FillResult:
    """The result of :func:`fill`: ``report`` (dict: method, filled, kept, still_missing,
    warnings, ...), ``text`` (what ``shipfit fill`` prints) and ``database`` (the filled copy,
    written only by :meth:`save`)."""

    def __init__(self, report: Dict[str, Any], text: str, database: Database) -> None:
        self.report, self.text, self.database = report, text, database

    def save(self, path: Union[str, os.PathLike], keep_backup: bool = False) -> None:
        """Writes the filled database atomically (validated first)."""
        self.database.save(os.fspath(path), keep_backup)

    def __repr__(self) -> str:
        return f"<FillResult {self.report.get('method')}: {len(self.report.get('filled', []))} filled>"


def fill(
    ship_or_path: Any,
    method: str = "",
    only: Union[None, str, Iterable[str]] = None,
    set: Optional[str] = None,  # noqa: A002
    lift_slope: str = "helmbold",
    mmg_nonlinear: str = "kijima1990",
) -> FillResult:
    """Fills a derivative set from the particulars, as ``shipfit fill`` (docs/filling.md).

    method: clarke1983 | mmg ("" = the set's family chooses); only: names (default everything the
    method fills); set: the set to fill ("" = the first, or a new one). Nothing is written until
    ``result.save(path)``.
    """
    db, ship_id = _resolve(ship_or_path)
    options = _shipfit.FillTextOptions()
    options.method = method
    options.only = ",".join(_names(only)) if not isinstance(only, str) else only
    options.set = set or ""
    options.lift_slope = lift_slope
    options.mmg_nonlinear = mmg_nonlinear
    report, text, database = _shipfit.fill(db, ship_id, options)
    return FillResult(report, text, database)
