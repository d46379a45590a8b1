# Type stubs of the Rust extension (python/src/*.rs); the docstrings are in the extension.
import os
from pathlib import Path
from typing import Any, Dict, List, Literal, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
PRESETS: Dict[str, Dict[str, Any]]
TERMINATIONS: List[str]
CLASS_COLOURS: Dict[str, str]
FIELDS: Dict[str, str]
FIELD_UNITS: Dict[str, str]

class InputError(ValueError):
    field: str
    value: str
    allowed: str

class SpecError(ValueError):
    file: str
    message: str

class SweepError(RuntimeError): ...

class Sweep:
    @property
    def cells(self) -> List[Dict[str, Any]]: ...
    @property
    def boundaries(self) -> Optional[List[Dict[str, Any]]]: ...
    @property
    def counts(self) -> Dict[str, int]: ...
    @property
    def x(self) -> npt.NDArray[np.float64]: ...
    @property
    def y(self) -> npt.NDArray[np.float64]: ...
    @property
    def shape(self) -> Tuple[int, int]: ...
    @property
    def axis_titles(self) -> List[str]: ...
    @property
    def axis_units(self) -> List[str]: ...
    @property
    def classes(self) -> List[List[str]]: ...
    @property
    def files(self) -> List[Path]: ...
    axes: List[str]
    name: str
    spec: Dict[str, Any]
    modes: int
    solves: Dict[str, int]
    def field(self, name: str, converged_only: bool = False) -> npt.NDArray[np.float64]: ...
    @staticmethod
    def from_json(text: str, file: str = "<text>") -> "Sweep": ...
    def to_json(self) -> str: ...
    def to_csv(self) -> str: ...
    def to_pandas(self) -> Any: ...
    def to_xarray(self) -> Any: ...
    def __len__(self) -> int: ...
    def __getattr__(self, name: str) -> Any: ...

SpecLike = Union[Mapping[str, Any], str, "os.PathLike[str]"]

def sweep(
    spec: SpecLike,
    threads: Optional[int] = None,
    refine: bool = False,
    *,
    out_dir: Union[str, "os.PathLike[str]", None] = None,
    resume: bool = False,
    fresh: bool = False,
) -> Sweep: ...
def sweep_shard(
    spec: SpecLike,
    shard: str,
    out_dir: Union[str, "os.PathLike[str]"],
    *,
    threads: Optional[int] = None,
    resume: bool = False,
    fresh: bool = False,
) -> Path: ...
def merge(
    shards: Sequence[Union[str, "os.PathLike[str]"]],
    *,
    out_dir: Union[str, "os.PathLike[str]", None] = None,
    refine: bool = False,
    threads: Optional[int] = None,
) -> Sweep: ...

class Comparison:
    equal: bool
    status: int  # the CLI's exit status: 0 equal, 1 some cell changes class
    cells: int
    labels: tuple[str, str]
    differences: list[dict[str, Any]]
    pairs: dict[tuple[str, str], int]
    summary: list[str]
    def to_svg(self, labels: bool = False) -> str: ...

def compare(a: Sweep, b: Sweep) -> Comparison: ...

class Run:
    # The JSON's series (read-only, one entry per recorded step).
    t: npt.NDArray[np.float64]
    t_s: npt.NDArray[np.float64]
    c: npt.NDArray[np.float64]
    c_dot: npt.NDArray[np.float64]
    force_kn_per_m: npt.NDArray[np.float64]
    a: npt.NDArray[np.float64]
    # Some of the JSON's fields; every other field is an attribute too (see __getattr__).
    termination: str
    # None, or the failure as data: {"kind", "stage" (an evaluation's), "t", "c", "message"}.
    failure: Optional[Dict[str, Any]]
    t_end: float
    t_end_s: float
    peak_force_kn_per_m: float
    t_peak: float
    min_pressure_kpa: float
    max_bending_stress_mpa: float
    peak_force_converged: bool
    min_pressure_converged: bool
    impulse_kn_s_per_m: float
    steps: int
    rejected_steps: int
    dt: Optional[float]
    case: Dict[str, Any]
    numerics: Dict[str, Any]
    @property
    def series_names(self) -> List[str]: ...
    @property
    def summary(self) -> Dict[str, Any]: ...
    @property
    def snapshots(self) -> List[Dict[str, Any]]: ...
    def pressure(self, t: float) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def shape(self, t: float) -> Tuple[npt.NDArray[np.float64], npt.NDArray[np.float64]]: ...
    def to_json(self) -> str: ...
    def to_csv(self) -> str: ...
    def to_pandas(self) -> Any: ...
    def __getattr__(self, name: str) -> Any: ...

def run(
    *,
    alpha_deg: float = 8.6,
    v_m_s: float = 6.0,
    plate: Union[Literal["paper-steel"], str, Mapping[str, float]] = "paper-steel",
    modes: Union[int, Literal["auto"]] = 7,
    u_m_s: float = 24.0,
    length_m: Optional[float] = None,
    thickness_m: Optional[float] = None,
    density_kg_m3: Optional[float] = None,
    rigidity_n_m: Optional[float] = None,
    material: Optional[Literal["steel", "aluminium"]] = None,
    youngs_modulus_pa: Optional[float] = None,
    poisson_ratio: Optional[float] = None,
    yield_stress_pa: Optional[float] = None,
    ambient_pressure_kpa: float = 101.325,
    vapour_pressure_kpa: float = 2.34,
    water_density_kg_m3: float = 1000.0,
    gravity_m_s2: float = 9.81,
    tolerance: float = 2e-06,
    dt: Optional[float] = None,
    t_max: float = 3.0,
    quadrature: int = 128,
    sine_terms: Optional[int] = None,
    snapshots: Optional[Sequence[float]] = None,
    separation: Optional[Literal["trailing_edge", "brillouin_villat"]] = None,
    damping_ratio: float = 0.0,
) -> Run: ...
