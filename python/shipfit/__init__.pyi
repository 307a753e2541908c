# Type stubs of the package shipfit (docs/python.md). Units: those of the run/trial CSV files.
import os
from typing import Any, Callable, Dict, Iterable, List, Mapping, Optional, Sequence, Tuple, Union, overload

import numpy as np
import numpy.typing as npt

__version__: str
CHANNELS: Dict[str, str]

_Path = Union[str, os.PathLike[str]]
_ShipRef = Union[_Path, "Database", Tuple["Database", str]]
_Pair = Tuple[float, float]

class InputError(ValueError):
    """Bad input (file, line, name, value): the message the command line prints."""

class Coefficient:
    @property
    def name(self) -> str: ...
    value: float
    """Value in the set's own convention; setting it writes the shortest round-trip text."""
    text: str
    """The value as written in the file."""
    provenance: str
    """'published' | 'estimated' | 'fitted'."""
    std_error: Optional[float]
    source: str
    date: str
    @property
    def line(self) -> int: ...

class CoefficientSet:
    @property
    def name(self) -> str: ...
    @property
    def model(self) -> str:
        """'linear' | 'nonlinear' | 'mmg'."""
    @property
    def normalisation(self) -> str: ...
    @property
    def rudder_sign(self) -> str: ...
    @property
    def citation(self) -> str: ...
    @property
    def coefficients(self) -> List[Coefficient]: ...
    def names(self) -> List[str]: ...
    def __getitem__(self, name: str) -> Coefficient: ...
    def __contains__(self, name: str) -> bool: ...
    def __len__(self) -> int: ...

class Ship:
    @property
    def id(self) -> str: ...
    @property
    def name(self) -> str: ...
    @property
    def source(self) -> str: ...
    @property
    def sets(self) -> List[CoefficientSet]: ...
    @property
    def particulars(self) -> Dict[str, float]: ...
    def set_particular(self, name: str, value: float) -> None: ...
    def find_set(self, name: str = "") -> CoefficientSet: ...

class Database:
    def __init__(self) -> None: ...
    @staticmethod
    def load(path: str) -> Database: ...
    @staticmethod
    def parse(xml: str, path: str = "<string>") -> Database: ...
    def save(self, path: str, keep_backup: bool = False) -> None: ...
    def to_xml(self) -> str: ...
    @property
    def path(self) -> str: ...
    @property
    def ships(self) -> List[Ship]: ...
    def find_ship(self, id: str = "") -> Ship: ...
    def copy(self) -> Database: ...

class Trajectory:
    comments: List[str]
    execute_time: Optional[float]
    def copy(self) -> Trajectory: ...
    def columns(self) -> Dict[str, npt.NDArray[np.float64]]: ...
    def comment(self, key: str) -> str: ...
    def to_csv(self) -> str: ...
    def __len__(self) -> int: ...

class _Samples:
    name: str
    @property
    def t(self) -> npt.NDArray[np.float64]: ...
    @property
    def x(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def y(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def psi(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def u(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def v(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def r(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def delta(self) -> Optional[npt.NDArray[np.float64]]: ...
    @property
    def columns(self) -> List[str]: ...
    @property
    def comments(self) -> List[str]: ...
    def comment(self, key: str) -> str: ...
    def __getitem__(self, name: str) -> npt.NDArray[np.float64]: ...
    def __contains__(self, name: str) -> bool: ...
    def __len__(self) -> int: ...
    def to_csv(self, path: Optional[_Path] = None) -> str: ...
    def to_pandas(self) -> Any: ...
    def to_dict(self) -> Dict[str, npt.NDArray[np.float64]]: ...

class Run(_Samples):
    characteristics: Dict[str, Any]
    report: str
    notes: List[str]
    def to_trial(self) -> Trial: ...

class Trial(_Samples):
    @classmethod
    def read(cls, path: _Path) -> Trial: ...
    @classmethod
    def from_arrays(
        cls,
        t: npt.ArrayLike,
        x: Optional[npt.ArrayLike] = None,
        y: Optional[npt.ArrayLike] = None,
        psi: Optional[npt.ArrayLike] = None,
        u: Optional[npt.ArrayLike] = None,
        v: Optional[npt.ArrayLike] = None,
        r: Optional[npt.ArrayLike] = None,
        delta: Optional[npt.ArrayLike] = None,
        *,
        weight: Optional[npt.ArrayLike] = None,
        execute_time: Optional[float] = None,
        comments: Sequence[str] = ...,
        name: str = "arrays",
        **extra: npt.ArrayLike,
    ) -> Trial: ...
    @classmethod
    def from_pandas(cls, frame: Any, name: str = "DataFrame", execute_time: Optional[float] = None) -> Trial: ...
    @property
    def execute_time(self) -> Optional[float]: ...
    def characteristics(
        self,
        manoeuvre: Optional[str] = None,
        length: Optional[float] = None,
        speed: Optional[float] = None,
        execute_time: Optional[float] = None,
    ) -> Dict[str, Any]: ...

RudderCallable = Callable[[float, Dict[str, float]], float]
"""delta_c(t [s], state {u, v [m/s], r [deg/s], x, y [m], psi, delta [deg]}) -> commanded rudder [deg]."""

class FitResult:
    database: Database
    coefficients: List[Dict[str, Any]]
    converged: bool
    usable: bool
    summary: str
    start: str
    report: Dict[str, Any]
    """The FIT.json dict of `shipfit fit --report`."""
    resimulated: List[Trial]
    @property
    def values(self) -> Dict[str, float]: ...
    def save(self, path: _Path, keep_backup: bool = False) -> None: ...
    def save_report(self, path: _Path) -> None: ...

class FillResult:
    report: Dict[str, Any]
    text: str
    database: Database
    def save(self, path: _Path, keep_backup: bool = False) -> None: ...

_Trials = Union[_Path, Trial, Run, Iterable[Union[_Path, Trial, Run]]]
_Names = Union[None, str, Iterable[str]]

def simulate(
    ship_or_path: _ShipRef,
    manoeuvre: Union[str, RudderCallable] = "turn:35",
    speed: Optional[float] = None,
    rpm: Union[None, float, str] = None,
    wind: Optional[_Pair] = None,
    current: Optional[_Pair] = None,
    integrator: str = "dopri",
    tolerance: float = 1e-6,
    step: float = 0.05,
    sample: float = 1.0,
    duration: Optional[float] = None,
    set: Optional[str] = None,
    drift_correction: bool = False,
    neutral_rudder: bool = False,
    rudder: Optional[RudderCallable] = None,
    noise: Union[None, str, Mapping[str, float]] = None,
    seed: int = 1,
) -> Run: ...
def fit(
    ship_or_path: _ShipRef,
    trials: _Trials,
    free: Union[str, Iterable[str]],
    shooting: str = "auto",
    sigma: Union[None, str, Mapping[str, float]] = None,
    priors: Optional[Mapping[str, float]] = None,
    bounds: Optional[Mapping[str, _Pair]] = None,
    set: Optional[str] = None,
    rpm: Union[None, float, str] = None,
    wind: Optional[_Pair] = None,
    current: Optional[_Pair] = None,
    initial_state: str = "estimated",
    max_iterations: int = 100,
    step: float = 1.0,
    threads: int = 0,
    verbose: bool = False,
    *,
    fixed: _Names = None,
    prior_sigma: float = 0.0,
    loss: str = "none",
    start: str = "database",
    initial_window: float = 1.0,
    reference_speed: float = 0.0,
    digits: int = 0,
    progress: Optional[Callable[[int, float], Any]] = None,
) -> FitResult: ...
def validate(
    ship_or_path: Any,
    trial: Any,
    manoeuvre: str,
    uncertainty: Union[None, str, os.PathLike, Mapping[str, Any]] = ...,
    data_uncertainty_percent: float = ...,
    metrics: _Names = ...,
    tolerance: float = ...,
    set: Optional[str] = ...,
    rpm: Union[None, float, str] = ...,
    wind: Optional[Tuple[float, float]] = ...,
    current: Optional[Tuple[float, float]] = ...,
    drift_correction: bool = ...,
) -> Dict[str, Any]: ...
def predict(
    ship_or_path: _ShipRef,
    trials: _Trials,
    set: Optional[str] = None,
    rpm: Union[None, float, str] = None,
    wind: Optional[_Pair] = None,
    current: Optional[_Pair] = None,
    closed_loop: str = "auto",
    initial_window: float = 1.0,
    integrator: str = "dopri",
    tolerance: float = 1e-6,
    reference_speed: float = 0.0,
) -> Dict[str, Any]: ...
def sensitivity(
    ship_or_path: _ShipRef,
    manoeuvre: str = "turn:35",
    coefficients: _Names = None,
    metrics: _Names = None,
    relative_step: float = 1e-3,
    tolerance: float = 1e-9,
    set: Optional[str] = None,
    rpm: Union[None, float, str] = None,
    wind: Optional[_Pair] = None,
    current: Optional[_Pair] = None,
    threads: int = 0,
    drift_correction: bool = False,
) -> Dict[str, Any]: ...
def uncertainty(
    ship_or_path: _ShipRef,
    manoeuvre: str = "turn:35",
    samples: int = 1000,
    sigma: Optional[float] = None,
    from_fit: Union[None, _Path, Mapping[str, Any], FitResult] = None,
    coefficients: _Names = None,
    metrics: _Names = None,
    seed: int = 1,
    threads: int = 0,
    tolerance: float = 1e-6,
    set: Optional[str] = None,
    rpm: Union[None, float, str] = None,
    wind: Optional[_Pair] = None,
    current: Optional[_Pair] = None,
    drift_correction: bool = False,
) -> Dict[str, Any]: ...
def verify(
    ship_or_path: _ShipRef,
    manoeuvre: str = "turn:35",
    steps: Union[str, Sequence[float]] = "0.4,0.8,1.6",
    metrics: _Names = None,
    speed: float = 0.0,
    sample: float = 1.0,
    set: Optional[str] = None,
    rpm: Union[None, float, str] = None,
    wind: Optional[_Pair] = None,
    current: Optional[_Pair] = None,
    drift_correction: bool = False,
) -> Dict[str, Any]: ...
def gci(
    fine: float, medium: float, coarse: float, r21: float, r32: float, fs: float = 1.25, formal_order: float = 4.0
) -> Dict[str, Any]: ...
def fill(
    ship_or_path: _ShipRef,
    method: str = "",
    only: _Names = None,
    set: Optional[str] = None,
    lift_slope: str = "helmbold",
    mmg_nonlinear: str = "kijima1990",
) -> FillResult: ...
