"""`ride.Vehicle`: the Python face of the native vehicle. It converts arguments (paths, tables,
profiles) and wraps results in typed objects; every computation is the native module's."""

from __future__ import annotations

import csv
import io
import json
import math
import os
from collections.abc import Mapping, Sequence
from typing import Any, Optional, Union, overload

import numpy as np

from . import _ride
from .profile import Profile
from .results import FrequencyResponse, RoadResult, SimulationChunks, _Columns

PathLike = Union[str, "os.PathLike[str]"]


def _type_name(obj: object) -> str:
    return type(obj).__module__.split(".")[0] + "." + type(obj).__qualname__


def _path(name: str, obj: object) -> PathLike:
    if isinstance(obj, (str, os.PathLike)):
        return obj
    raise TypeError(f"{name}: expected a path (str or os.PathLike), got {_type_name(obj)}")


def _columns(obj: Any) -> dict[str, Any]:
    """The columns of a DataFrame or a mapping of column name to values."""
    if hasattr(obj, "columns") and hasattr(obj, "__getitem__"):
        return {str(c): obj[c].to_numpy() for c in obj.columns}
    return dict(obj)


def _cell(v: Any) -> str:
    if isinstance(v, (float, np.floating)):
        return "" if math.isnan(v) else repr(float(v))
    return str(v)


def _stevens(obj: Any) -> tuple[Optional[PathLike], Optional[str]]:
    """Stevens parameters as (path, None) or (None, CSV text): a path, the result of
    `fit_stevens`, or a table (DataFrame or mapping) with at least motion, freq_hz, p and chi."""
    if obj is None:
        return None, None
    if isinstance(obj, (str, os.PathLike)):
        return obj, None
    if not (isinstance(obj, Mapping) or hasattr(obj, "columns")):
        raise TypeError(
            "stevens: expected a path, the result of ride.fit_stevens, or a DataFrame or "
            f"mapping with columns motion, freq_hz, p, chi; got {_type_name(obj)}"
        )
    cols = _columns(obj)
    names = list(cols)
    lengths = {len(np.atleast_1d(np.asarray(cols[n], dtype=object))) for n in names}
    if len(lengths) > 1:
        raise _ride.RideError(f"stevens: columns of different lengths {sorted(lengths)}")
    rows = zip(*(np.atleast_1d(np.asarray(cols[n], dtype=object)) for n in names))
    out = io.StringIO()
    w = csv.writer(out, lineterminator="\n")
    w.writerow(names)
    for row in rows:
        w.writerow([_cell(v) for v in row])
    return None, out.getvalue()


def _profile(obj: Any) -> dict[str, Any]:
    """The `simulate` arguments for a profile: a path, a `Profile`, or a DataFrame or mapping
    with distance_m and left_m, right_m or elevation_m (m)."""
    if isinstance(obj, (str, os.PathLike)):
        return {"profile": obj}
    if isinstance(obj, Profile):
        return {"columns": (obj.distance_m, obj.left_m, obj.right_m)}
    if isinstance(obj, Mapping) or hasattr(obj, "columns"):
        cols = _columns(obj)
        if "distance_m" not in cols:
            raise _ride.RideError(
                f"profile: no column distance_m (it has: {', '.join(cols)}); expected "
                "distance_m and left_m, right_m or elevation_m (m)"
            )
        if "left_m" in cols and "right_m" in cols:
            left, right = cols["left_m"], cols["right_m"]
        elif "elevation_m" in cols:
            left = right = cols["elevation_m"]
        else:
            raise _ride.RideError("profile: expected columns left_m, right_m or elevation_m (m)")
        return {"columns": (cols["distance_m"], left, right)}
    raise TypeError(
        "profile: expected a path, a ride.profile.Profile, or a DataFrame or mapping with "
        f"distance_m and left_m, right_m or elevation_m; got {_type_name(obj)}"
    )


def _speed_profile(obj: Any) -> Optional[tuple[Any, Any]]:
    """The (distance_m, speed_mps) columns of a speed profile: a CSV path, a DataFrame or a
    mapping."""
    if obj is None:
        return None
    if isinstance(obj, (str, os.PathLike)):
        with open(obj, encoding="utf-8") as f:
            rows = list(csv.DictReader(f))
        if not rows or "distance_m" not in rows[0] or "speed_mps" not in rows[0]:
            raise _ride.RideError(f"{os.fspath(obj)}: expected the columns distance_m,speed_mps")
        try:
            return ([float(r["distance_m"]) for r in rows], [float(r["speed_mps"]) for r in rows])
        except ValueError as e:
            raise _ride.RideError(f"{os.fspath(obj)}: {e}") from None
    if isinstance(obj, Mapping) or hasattr(obj, "columns"):
        cols = _columns(obj)
        missing = [c for c in ("distance_m", "speed_mps") if c not in cols]
        if missing:
            raise _ride.RideError(f"speed_profile: no column {', '.join(missing)} (it has: {', '.join(cols)})")
        return (cols["distance_m"], cols["speed_mps"])
    raise TypeError(f"speed_profile: expected a path, a DataFrame or a mapping, got {_type_name(obj)}")


def roughness(profile: Any) -> dict[str, Any]:
    """A road profile's roughness per track, as `ride roughness --format json` gives it: the
    IRI in m/km (the Golden Car at 80 km/h, ASTM E1926) and the ISO 8608 displacement PSD in
    one-third-octave bands with its fits (G_d(n0) in m³ and the waviness, and with w = 2) and
    class. `profile` is a CSV path, a `ride.profile.Profile`, or a DataFrame or mapping with
    distance_m and left_m, right_m or elevation_m (m)."""
    out: dict[str, Any] = json.loads(_ride.roughness(**_profile(profile)))
    return out


_CONDITION_KEYS = ("class", "speed", "gd_n0", "tracks")


def _problem(
    free: Mapping[str, tuple[float, float]],
    constraints: Optional[Mapping[str, float]],
    road_class: str,
    speed: Optional[float],
    conditions: Optional[Sequence[Union[str, Mapping[str, Any]]]],
    aggregate: str,
    weights: Optional[Sequence[float]],
    method: str,
    points: int,
) -> dict[str, Any]:
    """The native problem of `Vehicle.optimize`'s arguments (the library checks the values)."""
    if not isinstance(free, Mapping):
        raise TypeError(f"free: expected a mapping of key to (lo, hi), got {_type_name(free)}")
    bounds = []
    for k, v in free.items():
        try:
            lo, hi = v
        except (TypeError, ValueError):
            raise TypeError(f"free[{k!r}]: expected (lo, hi), got {v!r}") from None
        bounds.append((str(k), float(lo), float(hi)))
    each: list[Any] = []
    for c in conditions or []:
        if isinstance(c, str):
            each.append(c)
            continue
        if not isinstance(c, Mapping):
            raise TypeError(f"conditions: expected a string or a mapping, got {_type_name(c)}")
        unknown = [k for k in c if k not in _CONDITION_KEYS]
        if unknown:
            raise _ride.RideError(
                f"condition {dict(c)!r}: unknown key `{unknown[0]}`: KEY one of class, speed, gd_n0, tracks"
            )
        field = {k: c.get(k) for k in _CONDITION_KEYS}
        each.append((
            None if field["class"] is None else str(field["class"]),
            None if field["speed"] is None else float(field["speed"]),
            None if field["gd_n0"] is None else float(field["gd_n0"]),
            None if field["tracks"] is None else str(field["tracks"]),
        ))
    return {
        "free": bounds,
        "constraints": [(str(m), float(x)) for m, x in (constraints or {}).items()],
        "road_class": str(road_class),
        "speed": None if speed is None else float(speed),
        "conditions": each,
        "aggregate": str(aggregate),
        "weights": [float(w) for w in (weights or [])],
        "method": str(method),
        "points": int(points),
    }


class Vehicle:
    """A vehicle: a TOML vehicle file with its overrides, checked and built
    (docs/model.md gives every key and its SI unit)."""

    __slots__ = ("_native",)

    def __init__(self, native: Any) -> None:
        self._native = native

    @staticmethod
    def load(path: PathLike) -> Vehicle:
        """Loads and checks a TOML vehicle file; `ride.examples.path(...)` names the examples."""
        return Vehicle(_ride.Vehicle.load(_path("path", path)))

    @property
    def kind(self) -> str:
        """`"quarter_car"` or `"full_vehicle"`."""
        return str(self._native.kind)

    @property
    def dofs(self) -> list[str]:
        """The DOF names, in model order."""
        return list(self._native.dofs)

    @property
    def params(self) -> dict[str, float]:
        """Every numeric parameter by dotted key (SI units)."""
        return dict(self._native.params)

    def with_params(self, params: Mapping[str, Union[float, Sequence[float]]]) -> Vehicle:
        """A new vehicle with these dotted keys set (a number, or a list of numbers for a table
        such as `front.damper.force`); this one is unchanged."""
        if not isinstance(params, Mapping):
            raise TypeError(f"params: expected a mapping of key to value, got {_type_name(params)}")
        return Vehicle(self._native.with_params(dict(params)))

    def frf(
        self, freqs: Any, input: str = "heave", channels: Optional[Sequence[str]] = None
    ) -> FrequencyResponse:
        """Complex responses per unit road displacement at `freqs` (Hz; any real array-like or
        a scalar) for the input pattern `input`, with the output `channels` beside every DOF.
        One call runs on one core with the GIL released: call from several threads to use
        more."""
        cols = self._native.frf(freqs, input, None if channels is None else list(channels))
        freq_hz = np.atleast_1d(np.asarray(freqs, dtype=np.float64))
        return FrequencyResponse(
            freq_hz=freq_hz,
            values=_Columns((name, v) for name, _, v in cols),
            units={name: unit for name, unit, _ in cols},
        )

    def modes(self) -> list[dict[str, Any]]:
        """The modes: dicts with natural_freq_hz, damped_freq_hz, damping_ratio, dominant_dof,
        dofs and shape (complex, largest component 1)."""
        return list(self._native.modes())

    def predict(
        self,
        stevens: Any,
        input: str = "all",
        freqs: Any = None,
        velocity: float = 0.05,
        extrapolate: bool = False,
    ) -> dict[str, Any]:
        """Seat acceleration and predicted DCI per frequency for heave, pitch, roll or all
        inputs at velocity amplitude `velocity` (m/s): the columns of `ride predict`.
        `stevens` is a parameters file, the result of `fit_stevens`, or a DataFrame of
        parameters. Outside the fitted frequencies a prediction is an error unless
        `extrapolate` (then it is flagged)."""
        path, text = _stevens(stevens)
        if path is None and text is None:
            raise TypeError("stevens: expected a path, a fit or a table, got None")
        return dict(
            self._native.predict(
                path, input, freqs, velocity, extrapolate=extrapolate, stevens_csv=text
            )
        )

    def random_road(
        self,
        road_class: str = "C",
        *,
        speed: float,
        tracks: str = "independent",
        f_min: float = 0.5,
        f_max: float = 80.0,
        points: int = 4000,
    ) -> RoadResult:
        """Comfort, travel and road holding on an ISO 8608 road at `speed` (m/s, required, as
        `--speed` is), as `ride random-road` computes them; damper curves are linearised
        statistically."""
        d = self._native.random_road(road_class, speed, tracks, f_min, f_max, points)
        return RoadResult._from_native(dict(d), self.kind)

    def optimize(
        self,
        free: Mapping[str, tuple[float, float]],
        objective: str,
        constraints: Optional[Mapping[str, float]] = None,
        road_class: str = "C",
        speed: Optional[float] = None,
        conditions: Optional[Sequence[Union[str, Mapping[str, Any]]]] = None,
        aggregate: str = "weighted",
        weights: Optional[Sequence[float]] = None,
        method: str = "auto",
        points: int = 1000,
    ) -> dict[str, Any]:
        """The design minimising `objective` with each `constraints` metric at most its limit,
        over the `free` keys' bounds (lo, hi), as `ride optimize` finds it: on one ISO 8608 road
        (`road_class`, `speed` m/s, required unless every condition gives its own) or over
        `conditions` ("class=C,speed=25" or
        {"class": "C", "speed": 25}), combined by `aggregate` ("weighted" by `weights`, equal
        without, or "worst") with every constraint held in each. `method` is "auto" (SQP where
        the problem is smooth), "gradient" or "nelder-mead"; `points` sets the road quadrature
        where no closed form applies. The keys of `ride optimize`'s JSON: `values` (a dict),
        `objective`, `constraints`, `method`, `evaluations`, `skipped`, and over several
        conditions `aggregate` and each condition's values in `conditions`."""
        spec = _problem(free, constraints, road_class, speed, conditions, aggregate, weights,
                        method, points)
        out: dict[str, Any] = json.loads(_ride.optimize(self._native, spec, str(objective)))
        out["values"] = dict(out["values"])
        return out

    def pareto(
        self,
        free: Mapping[str, tuple[float, float]],
        objectives: tuple[str, str],
        designs: int = 15,
        constraints: Optional[Mapping[str, float]] = None,
        road_class: str = "C",
        speed: Optional[float] = None,
        conditions: Optional[Sequence[Union[str, Mapping[str, Any]]]] = None,
        aggregate: str = "weighted",
        weights: Optional[Sequence[float]] = None,
        method: str = "auto",
        points: int = 1000,
    ) -> dict[str, Any]:
        """The trade-off front between the two `objectives` (A, B) over the `free` keys, as
        `ride pareto` traces it (the other arguments as for `optimize`; over several conditions
        A is combined and B held at its worst): `front`, a list of {"values": {key: value},
        "metrics": [A, B]} sorted by B, and `evaluations`."""
        a, b = objectives
        spec = _problem(free, constraints, road_class, speed, conditions, aggregate, weights,
                        method, points)
        out: dict[str, Any] = json.loads(
            _ride.pareto(self._native, spec, str(a), str(b), int(designs))
        )
        for pt in out["front"]:
            pt["values"] = dict(pt["values"])
        return out

    @overload
    def simulate(
        self,
        profile: Any,
        speed: float,
        dt: float = ...,
        duration: Optional[float] = ...,
        stevens: Any = ...,
        linear_tyre: bool = ...,
        chunk: None = ...,
        speed_profile: Any = ...,
    ) -> dict[str, Any]: ...

    @overload
    def simulate(
        self,
        profile: Any,
        speed: float,
        dt: float = ...,
        duration: Optional[float] = ...,
        stevens: Any = ...,
        linear_tyre: bool = ...,
        *,
        chunk: int,
        speed_profile: Any = ...,
    ) -> SimulationChunks: ...

    def simulate(
        self,
        profile: Any,
        speed: float,
        dt: float = 0.001,
        duration: Optional[float] = None,
        stevens: Any = None,
        linear_tyre: bool = False,
        chunk: Optional[int] = None,
        speed_profile: Any = None,
    ) -> Union[dict[str, Any], SimulationChunks]:
        """The time domain: the vehicle driven at `speed` (m/s) over `profile` (a CSV path, a
        `ride.profile.Profile`, or a DataFrame or mapping with distance_m and left_m, right_m
        or elevation_m), every `dt` s for `duration` s (default: until the rear axle leaves
        the profile). A dict of arrays (time_s, every DOF and channel) and the run's `summary`,
        the keys and values of `ride simulate --format json`, with the band DCI when `stevens`
        is given. The tyre leaves the road unless `linear_tyre`.

        `speed_profile` (a CSV path, or a DataFrame or mapping with distance_m and speed_mps)
        gives a speed that changes along the road instead of `speed`: linear between its points,
        held beyond them; the step stays `dt` and the rear wheels follow by the wheelbase in
        distance.

        With `chunk=N` it returns an iterator of dicts of at most N samples each instead, in
        constant memory whatever the run's length; its `summary` is there once the last chunk
        has been read."""
        path, text = _stevens(stevens)
        kwargs = dict(
            speed=speed,
            dt=dt,
            duration=duration,
            stevens=path,
            linear_tyre=linear_tyre,
            stevens_csv=text,
            speed_profile=_speed_profile(speed_profile),
            **_profile(profile),
        )
        if chunk is not None:
            if isinstance(chunk, bool) or not isinstance(chunk, int):
                raise TypeError(f"chunk: expected an int (samples per chunk), got {_type_name(chunk)}")
            return SimulationChunks(self._native.simulate_chunks(chunk, **kwargs))
        return dict(self._native.simulate(**kwargs))

    def __repr__(self) -> str:
        return repr(self._native)
