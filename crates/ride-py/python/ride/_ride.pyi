"""The native module of `ride` (Rust, built by maturin). Import from `ride`, not from here."""

from typing import Any, Optional

import numpy as np
import numpy.typing as npt

__version__: str

class RideError(ValueError):
    """An input `ride` cannot use, or a computation that failed; the message names the file,
    key or value."""

class Vehicle:
    @staticmethod
    def load(path: Any) -> "Vehicle": ...
    kind: str
    dofs: list[str]
    params: dict[str, float]
    def with_params(self, params: dict[str, Any]) -> "Vehicle": ...
    def frf(
        self, freqs: Any, input: str = "heave", channels: Optional[list[str]] = None
    ) -> list[tuple[str, str, npt.NDArray[np.complex128]]]: ...
    def modes(self) -> list[dict[str, Any]]: ...
    def predict(
        self,
        stevens: Any = None,
        input: str = "all",
        freqs: Any = None,
        velocity: float = 0.05,
        extrapolate: bool = False,
        stevens_csv: Optional[str] = None,
    ) -> dict[str, Any]: ...
    def random_road(
        self,
        road_class: str,
        speed: float,
        tracks: str = "independent",
        f_min: float = 0.5,
        f_max: float = 80.0,
        points: int = 4000,
    ) -> dict[str, Any]: ...
    def simulate(
        self,
        profile: Any = None,
        speed: Optional[float] = None,
        dt: float = 0.001,
        duration: Optional[float] = None,
        stevens: Any = None,
        linear_tyre: bool = False,
        columns: Optional[tuple[Any, Any, Any]] = None,
        stevens_csv: Optional[str] = None,
        speed_profile: Optional[tuple[Any, Any]] = None,
    ) -> dict[str, Any]: ...
    def simulate_chunks(
        self,
        chunk: int,
        profile: Any = None,
        speed: Optional[float] = None,
        dt: float = 0.001,
        duration: Optional[float] = None,
        stevens: Any = None,
        linear_tyre: bool = False,
        columns: Optional[tuple[Any, Any, Any]] = None,
        stevens_csv: Optional[str] = None,
        speed_profile: Optional[tuple[Any, Any]] = None,
    ) -> SimChunks: ...

class SimChunks:
    def __iter__(self) -> SimChunks: ...
    def __next__(self) -> dict[str, Any]: ...
    @property
    def summary(self) -> Optional[str]: ...
    @property
    def names(self) -> list[str]: ...

class NativeStudy:
    @staticmethod
    def load(path: str) -> NativeStudy: ...
    def evaluations(self) -> int: ...
    def is_tolerance(self) -> bool: ...
    def run(self, shard: Optional[str] = None) -> str: ...

def read_crg(path: Any, track_offset: float = 0.0, left: float = 0.75, right: float = 0.75) -> dict[str, Any]: ...
def roughness(profile: Any = None, columns: Optional[tuple[Any, Any, Any]] = None) -> str: ...
def study_merge(parts: list[tuple[str, str]]) -> str: ...
def optimize(vehicle: Vehicle, spec: dict[str, Any], objective: str) -> str: ...
def pareto(vehicle: Vehicle, spec: dict[str, Any], a: str, b: str, designs: int) -> str: ...
def study_summary(output: str) -> str: ...

def fit_stevens(
    motion: Any, freq_hz: Any, accel: Any, dci: Any, subject: Any = None
) -> dict[str, Any]:
    """Stevens power-law fits DCI = p·a^χ per motion and frequency of the ratings given as
    columns (motion: heave, pitch or roll; freq_hz in Hz; accel in m/s² or rad/s²; dci; an
    optional subject per rating): the columns of `ride fit-stevens`, which `Vehicle.predict`
    takes as `stevens`."""

def decompose(track: float, wheelbase: float, wheels: Any) -> dict[str, Any]:
    """Heave, pitch and roll of four wheel inputs (FL, RL, RR, FR, m) and the warp residual
    (eq. 10), for `track` and `wheelbase` in m."""

def generate_profile(kind: str, length: float, dx: float = 0.05, **settings: Any) -> dict[str, Any]: ...
def iso2631_weighting(curve: str, freqs: Any) -> Any: ...
def iso2631_evaluate(t: Any, a: Any, curve: str, tau: float) -> Any: ...
def iso2631_health(t: Any, axes: dict[str, Any], exposure_hours: Optional[float]) -> Any: ...
def iso2631_seat(t: Any, seat_accel: Any, floor_accel: Any) -> Any: ...
def iso2631_shock(
    t: Any,
    a: Any,
    sex: str,
    age_start: float,
    years: int,
    days_per_year: float,
    daily_exposure_s: Optional[float],
) -> Any: ...
