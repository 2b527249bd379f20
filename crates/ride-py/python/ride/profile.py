"""Road profiles as arrays: the ISO 8608 random roads and events of `ride profile`.

>>> import ride
>>> road = ride.profile.iso8608(200.0, road_class="C", seed=7)
>>> bump = ride.profile.bump(30.0, height=0.06, width=0.5, at=10.0)
>>> car = ride.Vehicle.load(ride.examples.path("full-vehicle.toml"))
>>> run = car.simulate(bump, speed=8.0)  # doctest: +SKIP

Each function returns a `Profile` of distances and left and right elevations (m), which
`Vehicle.simulate` takes as it is; a DataFrame or a mapping with columns `distance_m` and
`left_m`, `right_m` (or `elevation_m`) is taken too."""

from __future__ import annotations

import os
from collections.abc import Iterator, Mapping
from dataclasses import dataclass
from typing import Any, Union

import numpy as np
import numpy.typing as npt

from ._ride import generate_profile as _generate
from ._ride import read_crg as _read_crg

__all__ = ["Profile", "iso8608", "bump", "pothole", "step", "ramp", "sine", "read_crg"]


@dataclass(frozen=True)
class Profile(Mapping[str, "npt.NDArray[np.float64]"]):
    """Elevations (m) of the left and right tracks at increasing distances (m)."""

    distance_m: npt.NDArray[np.float64]
    left_m: npt.NDArray[np.float64]
    right_m: npt.NDArray[np.float64]

    def __getitem__(self, name: str) -> npt.NDArray[np.float64]:
        if name not in ("distance_m", "left_m", "right_m"):
            raise KeyError(name)
        return getattr(self, name)  # type: ignore[no-any-return]

    def __iter__(self) -> Iterator[str]:
        return iter(("distance_m", "left_m", "right_m"))

    def __len__(self) -> int:
        return 3

    def to_pandas(self) -> Any:
        """A DataFrame with columns distance_m, left_m, right_m (pandas needed)."""
        import pandas as pd

        return pd.DataFrame(dict(self))

    def to_csv(self, path: Union[str, "os.PathLike[str]"]) -> None:
        """Writes the profile as `ride profile` does (CSV distance_m,left_m,right_m, full
        precision), so that `ride simulate --profile` reads it."""
        rows = np.column_stack([self.distance_m, self.left_m, self.right_m])
        with open(path, "w", encoding="utf-8") as f:
            f.write("distance_m,left_m,right_m\n")
            for d, left, right in rows:
                f.write(f"{float(d)!r},{float(left)!r},{float(right)!r}\n")

    @staticmethod
    def _of(d: dict[str, npt.NDArray[np.float64]]) -> Profile:
        return Profile(d["distance_m"], d["left_m"], d["right_m"])


def iso8608(
    length: float,
    road_class: str = "C",
    seed: int = 7,
    tracks: str = "independent",
    dx: float = 0.05,
) -> Profile:
    """An ISO 8608 random road of class `road_class` (A–H), `length` m every `dx` m, from the
    random phases of `seed`. `tracks`: independent, identical, correlated=RHO or
    coherent=isotropic:WIDTH (tracks WIDTH m apart, the isotropic coherence)."""
    return Profile._of(
        _generate("iso8608", length, dx, road_class=road_class, seed=seed, tracks=tracks)
    )


def bump(
    length: float,
    height: float = 0.05,
    width: float = 1.0,
    at: float = 10.0,
    dx: float = 0.05,
    track: str = "both",
) -> Profile:
    """A half-sine bump `height` m high and `width` m long from `at` m, on the `track` (left,
    right or both)."""
    return Profile._of(_generate("bump", length, dx, height=height, width=width, at=at, track=track))


def pothole(
    length: float,
    height: float = 0.05,
    width: float = 1.0,
    at: float = 10.0,
    dx: float = 0.05,
    track: str = "both",
) -> Profile:
    """A half-sine pothole `height` m deep and `width` m long from `at` m."""
    return Profile._of(
        _generate("pothole", length, dx, height=height, width=width, at=at, track=track)
    )


def step(
    length: float, height: float = 0.05, at: float = 10.0, dx: float = 0.05, track: str = "both"
) -> Profile:
    """A step up by `height` m at `at` m."""
    return Profile._of(_generate("step", length, dx, height=height, at=at, track=track))


def ramp(
    length: float,
    height: float = 0.05,
    width: float = 1.0,
    at: float = 10.0,
    dx: float = 0.05,
    track: str = "both",
) -> Profile:
    """A ramp rising `height` m over `width` m from `at` m, then level."""
    return Profile._of(_generate("ramp", length, dx, height=height, width=width, at=at, track=track))


def sine(
    length: float,
    amplitude: float = 0.01,
    wavelength: float = 10.0,
    dx: float = 0.05,
    track: str = "both",
) -> Profile:
    """A sine of `amplitude` m and `wavelength` m (at least 2·dx) over the whole length."""
    return Profile._of(
        _generate("sine", length, dx, amplitude=amplitude, wavelength=wavelength, track=track)
    )


def read_crg(
    path: Union[str, "os.PathLike[str]"],
    track_offset: float = 0.0,
    lateral_offsets: tuple[float, float] = (0.75, 0.75),
) -> Profile:
    """The wheel tracks of an ASAM OpenCRG road file (text LRFI/LDFI or binary KRBI/KDBI), as
    `ride profile --from` reads them: the vehicle's centre `track_offset` m left of the
    reference line, its left and right tracks `lateral_offsets` m to either side; the distance
    is the centre's along the reference line. Missing values take their cross-section's nearest
    present one."""
    left, right = lateral_offsets
    d = _read_crg(os.fspath(path), float(track_offset), float(left), float(right))
    return Profile._of(d)
