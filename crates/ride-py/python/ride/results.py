"""Typed results of `ride`: small objects with attributes, `.to_pandas()`, and mapping access
(`result["seat_bounce"]`) kept for code written against the earlier dicts."""

from __future__ import annotations

from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
import json
from typing import Any, Optional

import numpy as np
import numpy.typing as npt

__all__ = ["FrequencyResponse", "RoadResult", "SimulationChunks", "to_frame"]


class _Columns(dict):  # type: ignore[type-arg]
    """The arrays by name; calling it, as `response.values()`, gives the arrays as a dict's
    `values()` would, so that code written against the earlier dict keeps working."""

    def __call__(self) -> Any:
        return dict.values(self)


@dataclass(frozen=True)
class FrequencyResponse:
    """Complex responses per unit road displacement, one array per DOF or channel.

    `freq_hz` (Hz) are the frequencies asked for, `values[name]` the complex response of `name`
    at each of them, and `units[name]` its unit per metre of road input (`m/m`, `rad/m`,
    `m/s²/m`, `N/m`). Read like the earlier dict: `response["seat_bounce"]` is
    `response.values["seat_bounce"]`, and `list(response)`, `keys()` and `items()` go over the
    names in model order (`response.values()` gives the arrays, as the dict's method did)."""

    freq_hz: npt.NDArray[np.float64]
    values: dict[str, npt.NDArray[np.complex128]]
    units: dict[str, str]

    def __getitem__(self, name: str) -> npt.NDArray[np.complex128]:
        return self.values[name]

    def __iter__(self) -> Iterator[str]:
        return iter(self.values)

    def __len__(self) -> int:
        return len(self.values)

    def __contains__(self, name: object) -> bool:
        return name in self.values

    def keys(self) -> Any:
        """The DOF and channel names, in model order."""
        return self.values.keys()

    def items(self) -> Any:
        """(name, complex array) pairs, in model order."""
        return self.values.items()

    def magnitude(self, name: str) -> npt.NDArray[np.float64]:
        """|H| of `name`, in `units[name]`."""
        return np.abs(self.values[name])

    def to_pandas(self) -> Any:
        """A DataFrame indexed by `freq_hz`, one complex column per DOF or channel (pandas
        needed)."""
        import pandas as pd

        return pd.DataFrame(self.values, index=pd.Index(self.freq_hz, name="freq_hz"))


def _corners(value: Any, kind: str) -> Any:
    """A corner metric as a mapping: the quarter car's one value under its one corner."""
    if isinstance(value, Mapping) or kind != "quarter_car":
        return value
    return {"wheel": value}


@dataclass(frozen=True)
class RoadResult(Mapping[str, Any]):
    """Comfort, travel and road holding on an ISO 8608 road (`Vehicle.random_road`).

    `metrics` holds the keys of `ride random-road --format json`; a corner metric
    (`tyre_load_ratio`, `suspension_travel_rms`, …) is always a mapping of corner to value, `wheel`
    for the quarter car and `fl`, `rl`, `rr`, `fr` for the full vehicle. `freq_hz` (Hz) and `psd`
    (channel to one-sided PSD) are the spectra; `linearisation` is set for damper curves
    (statistical linearisation). `result["seat_accel_rms_wk"]` reads `metrics`."""

    metrics: dict[str, Any]
    freq_hz: npt.NDArray[np.float64]
    psd: dict[str, npt.NDArray[np.float64]]
    band_hz: tuple[float, float]
    linearisation: dict[str, Any] | None = None
    _all: dict[str, Any] = field(default_factory=dict, repr=False)

    @staticmethod
    def _from_native(d: dict[str, Any], kind: str) -> RoadResult:
        special = {"freq_hz", "psd", "band_hz", "linearisation", "points"}
        metrics = {k: _corners(v, kind) for k, v in d.items() if k not in special}
        everything = dict(metrics)
        everything.update({k: d[k] for k in special if k in d})
        return RoadResult(
            metrics=metrics,
            freq_hz=d["freq_hz"],
            psd=d["psd"],
            band_hz=(float(d["band_hz"][0]), float(d["band_hz"][1])),
            linearisation=d.get("linearisation"),
            _all=everything,
        )

    def __getitem__(self, key: str) -> Any:
        return self._all[key]

    def __iter__(self) -> Iterator[str]:
        return iter(self._all)

    def __len__(self) -> int:
        return len(self._all)

    def to_pandas(self) -> Any:
        """The PSDs as a DataFrame indexed by `freq_hz` (pandas needed)."""
        import pandas as pd

        return pd.DataFrame(self.psd, index=pd.Index(self.freq_hz, name="freq_hz"))


class SimulationChunks(Iterator[dict[str, "npt.NDArray[np.float64]"]]):
    """A streamed simulation (`Vehicle.simulate(..., chunk=N)`): each item is a dict of arrays
    (time_s, every DOF and channel) of at most N samples, computed one chunk ahead by a worker
    thread; `summary` is the run's summary once the last chunk has been read (`None` before).
    `to_pandas()` on a chunk's dict is `ride.to_frame(chunk)`."""

    def __init__(self, native: Any) -> None:
        self._native = native

    def __iter__(self) -> SimulationChunks:
        return self

    def __next__(self) -> dict[str, npt.NDArray[np.float64]]:
        return dict(next(self._native))

    @property
    def names(self) -> list[str]:
        """The arrays of every chunk: time_s, every DOF, every channel."""
        n: list[str] = self._native.names
        return n

    @property
    def summary(self) -> Optional[dict[str, Any]]:
        """The run's summary (the keys of `ride simulate --format json`), after the last
        chunk."""
        text = self._native.summary
        if text is None:
            return None
        out: dict[str, Any] = json.loads(text)
        return out


def to_frame(result: Any) -> Any:
    """Any result of `ride` as a pandas DataFrame (pandas needed): a `FrequencyResponse`,
    `RoadResult`, `Profile` or `StudyResult` (their `to_pandas()`), the dict of
    `Vehicle.simulate` or one of its chunks (the arrays, indexed by time_s; the summary left
    out), or the list of dicts of `Vehicle.modes()`."""
    import pandas as pd

    if hasattr(result, "to_pandas"):
        return result.to_pandas()
    if isinstance(result, Mapping) and "time_s" in result:
        cols = {k: v for k, v in result.items() if k not in ("time_s", "summary")}
        return pd.DataFrame(cols, index=pd.Index(result["time_s"], name="time_s"))
    if isinstance(result, list) and all(isinstance(r, Mapping) for r in result):
        return pd.DataFrame(
            [{k: v for k, v in r.items() if not isinstance(v, (list, dict, np.ndarray))} for r in result]
        )
    raise TypeError(
        "result: expected a result of ride (FrequencyResponse, RoadResult, Profile, StudyResult, "
        f"a simulate dict or chunk, or Vehicle.modes()), got {type(result).__name__}"
    )
