"""Studies from Python: variant and tolerance (Monte Carlo) study files, run whole or one shard
at a time, merged, and turned into DataFrames.

>>> import ride
>>> study = ride.Study.load("fixtures/studies/damper-seat-tolerance.toml")  # doctest: +SKIP
>>> summary, frame = study.run()  # doctest: +SKIP
>>> summary["monte_carlo"]["statistics"]["seat_accel_rms_wk"]["p95"]  # doctest: +SKIP

A shard's result is what `ride study FILE --shard K/N --out FILE.json` writes (`save`,
`StudyResult.load`), so shards computed from Python, by the command line or on other machines
merge together (`Study.merge`), byte for byte the output of one whole run.
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterator, Sequence
from typing import Any, Optional, Union

import numpy as np

from ._ride import NativeStudy, study_merge, study_summary

__all__ = ["Study", "StudyResult"]

PathLike = Union[str, "os.PathLike[str]"]
ShardSpec = Union[str, tuple[int, int], None]


def _shard_text(shard: ShardSpec) -> Optional[str]:
    if shard is None:
        return None
    if isinstance(shard, str):
        return shard
    if isinstance(shard, tuple) and len(shard) == 2 and all(isinstance(x, int) for x in shard):
        return f"{shard[0]}/{shard[1]}"
    raise TypeError(f"shard: expected None, 'K/N' or a (K, N) tuple of ints, got {shard!r}")


class StudyResult:
    """The output of a study run or of one shard of it.

    `variants` holds each variant's summary (a tolerance study's baseline), `samples` a
    tolerance study's samples as columns (`sample`, each toleranced key, each metric), and
    `summary` the `ride study --summary` JSON of a complete result (`None` for a shard: merge
    the shards first). `summary, frame = result` unpacks the two."""

    def __init__(self, text: str, name: str = "result") -> None:
        self._text = text
        self._name = name
        self._output: dict[str, Any] = json.loads(text)

    @property
    def shard(self) -> tuple[int, int]:
        """(K, N): the K-th of N slices; (1, 1) for a whole run or a merge."""
        s = self._output["shard"]
        return (int(s["index"]), int(s["count"]))

    @property
    def complete(self) -> bool:
        """Whether this is the whole study (a whole run or a merge)."""
        return self.shard == (1, 1)

    @property
    def summary(self) -> Optional[dict[str, Any]]:
        """The summary `ride study --summary` writes, for a complete result."""
        if not self.complete:
            return None
        out: dict[str, Any] = json.loads(study_summary(self._text))
        return out

    @property
    def variants(self) -> list[dict[str, Any]]:
        """Each variant's name, overrides, peak and mean DCI and metrics (no curves)."""
        keep = ("name", "overrides", "peak_dci", "mean_dci", "better_than_baseline_hz", "metrics")
        return [{k: v[k] for k in keep} for v in self._output["variants"]]

    @property
    def samples(self) -> dict[str, np.ndarray[Any, Any]]:
        """A tolerance study's samples as columns: `sample` (index), each key's value, each
        metric (empty for a variant study)."""
        plan = self._output["info"]["monte_carlo"]
        rows = self._output["samples"]
        if plan is None:
            return {}
        cols: dict[str, np.ndarray[Any, Any]] = {
            "sample": np.array([s["index"] for s in rows], dtype=np.int64)
        }
        for j, t in enumerate(plan["tolerances"]):
            cols[t["key"]] = np.array([s["values"][j] for s in rows], dtype=np.float64)
        names = sorted(rows[0]["metrics"]) if rows else []
        for m in names:
            cols[m] = np.array([s["metrics"][m] for s in rows], dtype=np.float64)
        return cols

    def columns(self) -> dict[str, Any]:
        """The per-sample columns of a tolerance study, or the per-variant columns (name,
        overrides joined by ", ", peak_dci, mean_dci, each metric) of a variant study."""
        if self._output["info"]["monte_carlo"] is not None:
            return dict(self.samples)
        v = self.variants
        cols: dict[str, Any] = {
            "variant": [x["name"] for x in v],
            "overrides": [", ".join(x["overrides"]) for x in v],
            "peak_dci": np.array([x["peak_dci"] for x in v], dtype=np.float64),
            "mean_dci": np.array([x["mean_dci"] for x in v], dtype=np.float64),
        }
        for m in sorted(v[0]["metrics"]) if v else []:
            cols[m] = np.array([x["metrics"][m] for x in v], dtype=np.float64)
        return cols

    def to_pandas(self) -> Any:
        """The per-sample (tolerance study) or per-variant frame as a DataFrame (pandas
        needed)."""
        import pandas as pd

        cols = self.columns()
        index = "sample" if "sample" in cols else "variant"
        return pd.DataFrame(cols).set_index(index)

    def frame(self) -> Any:
        """`to_pandas()` when pandas is installed, else the columns as a dict of arrays."""
        try:
            return self.to_pandas()
        except ImportError:
            return self.columns()

    def __iter__(self) -> Iterator[Any]:
        yield self.summary
        yield self.frame()

    def save(self, path: PathLike) -> None:
        """Writes the result as `ride study --shard K/N --out FILE` does, for `ride study
        merge` or `Study.merge`."""
        with open(path, "w", encoding="utf-8") as f:
            f.write(self._text)

    @staticmethod
    def load(path: PathLike) -> StudyResult:
        """Reads a shard file of `ride study --shard` (or of `save`)."""
        with open(path, encoding="utf-8") as f:
            return StudyResult(f.read(), os.fspath(path))

    def __getstate__(self) -> dict[str, str]:
        return {"text": self._text, "name": self._name}

    def __setstate__(self, state: dict[str, str]) -> None:
        self.__init__(state["text"], state["name"])  # type: ignore[misc]

    def __repr__(self) -> str:
        k, n = self.shard
        what = f"{len(self._output['samples'])} samples" if self._output["samples"] else (
            f"{len(self._output['variants'])} variants"
        )
        return f"<StudyResult {self._output['info']['study']} shard {k}/{n}: {what}>"


class Study:
    """A checked study file (docs/model.md, "Study files")."""

    def __init__(self, native: Any, path: PathLike) -> None:
        self._native = native
        self.path = os.fspath(path)

    @staticmethod
    def load(path: PathLike) -> Study:
        """Reads and checks a study file: every key, every variant, every tolerance."""
        if not isinstance(path, (str, os.PathLike)):
            raise TypeError(f"path: expected a str or os.PathLike, got {type(path).__name__}")
        return Study(NativeStudy.load(os.fspath(path)), path)

    @property
    def evaluations(self) -> int:
        """How many evaluations the whole study makes (variants and samples)."""
        n: int = self._native.evaluations()
        return n

    @property
    def is_tolerance(self) -> bool:
        """Whether it is a tolerance (Monte Carlo) study."""
        t: bool = self._native.is_tolerance()
        return t

    def run(self, shard: ShardSpec = None) -> StudyResult:
        """Runs the study, or its shard `shard` ('K/N' or (K, N)): in parallel over variants
        or samples, without holding the GIL."""
        spec = _shard_text(shard)
        text = self._native.run(spec)
        return StudyResult(text, self.path if spec is None else f"{self.path} (shard {spec})")

    @staticmethod
    def merge(parts: Sequence[Union[StudyResult, PathLike]]) -> StudyResult:
        """Merges every shard of one study (results or shard files, in any order) into the
        result of one whole run."""
        loaded = [p if isinstance(p, StudyResult) else StudyResult.load(p) for p in parts]
        text = study_merge([(r._name, r._text) for r in loaded])
        return StudyResult(text, "merged")

    def __repr__(self) -> str:
        kind = "tolerance study" if self.is_tolerance else "study"
        return f"Study.load({self.path!r})  # {kind}, {self.evaluations} evaluations"
