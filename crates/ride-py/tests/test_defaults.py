"""Python's defaults are the CLI's: every keyword argument with a matching flag has the default
that `ride <command> --help` prints for it (`[default: …]`), and an argument the CLI requires
(`--speed`) has no default here either. One owner per default: the library's constants, which
both clap and the extension read."""

import inspect
import os
import re
import subprocess
from pathlib import Path
from typing import Any, Callable

import pytest

import ride
import ride.iso2631
import ride.profile

ROOT = Path(__file__).resolve().parents[3]

# (Python function, `ride` command, {Python keyword: flag}); a flag of None is a keyword the
# CLI requires, which must have no default in Python
PAIRS: list[tuple[Callable[..., Any], str, dict[str, Any]]] = [
    (ride.Vehicle.frf, "frf", {"input": "input"}),
    (ride.Vehicle.predict, "predict", {"input": "input", "velocity": "velocity"}),
    (
        ride.Vehicle.random_road,
        "random-road",
        {"road_class": "class", "speed": None, "tracks": "tracks", "f_min": "f-min",
         "f_max": "f-max", "points": "points"},
    ),
    (ride.Vehicle.simulate, "simulate", {"speed": None, "dt": "dt"}),
    (
        ride.Vehicle.optimize,
        "optimize",
        {"road_class": "class", "aggregate": "aggregate", "method": "method", "points": "points"},
    ),
    (
        ride.Vehicle.pareto,
        "pareto",
        {"road_class": "class", "designs": "designs", "aggregate": "aggregate",
         "method": "method", "points": "points"},
    ),
    (ride.profile.iso8608, "profile", {"road_class": "class", "seed": "seed", "tracks": "tracks",
                                        "dx": "dx"}),
    (ride.profile.bump, "profile", {"height": "height", "width": "width", "at": "at", "dx": "dx",
                                     "track": "track"}),
    (ride.profile.sine, "profile", {"amplitude": "amplitude", "wavelength": "wavelength",
                                     "dx": "dx", "track": "track"}),
    (ride.iso2631.evaluate, "iso2631 evaluate", {"curve": "curve", "tau": "tau"}),
]


def _cli() -> str:
    given = os.environ.get("RIDE_CLI")
    if given:
        return given
    for p in (ROOT / "target" / "debug" / "ride", ROOT / "target" / "release" / "ride"):
        if p.exists():
            return str(p)
    pytest.skip("the ride CLI is not built: cargo build -p ride-cli, or set RIDE_CLI")


def _flag_defaults(command: str) -> dict[str, str]:
    """Each flag of `ride COMMAND --help` with its printed default, or "" where it has none."""
    out = subprocess.run(
        [_cli(), *command.split(), "--help"], capture_output=True, text=True, check=True
    ).stdout
    flags: dict[str, str] = {}
    for m in re.finditer(r"^\s+(?:-\w, )?--([a-z0-9-]+)(.*?)(?=^\s+-|\Z)", out, re.S | re.M):
        d = re.search(r"\[default: ([^\]]*)\]", m.group(2))
        flags[m.group(1)] = d.group(1) if d else ""
    return flags


def test_the_help_parser_reads_a_default_and_its_absence() -> None:
    flags = _flag_defaults("simulate")
    assert flags["dt"] == "0.001" and flags["speed"] == ""


@pytest.mark.parametrize("fn,command,keywords", PAIRS, ids=lambda x: getattr(x, "__qualname__", ""))
def test_each_default_equals_the_clis(
    fn: Callable[..., Any], command: str, keywords: dict[str, Any]
) -> None:
    flags = _flag_defaults(command)
    params = inspect.signature(fn).parameters
    for kw, flag in keywords.items():
        default = params[kw].default
        if flag is None:
            assert default is inspect.Parameter.empty, f"{fn.__qualname__}({kw}) has a default"
            continue
        cli = flags[flag]
        assert cli != "", f"`ride {command} --{flag}` has no default, {fn.__qualname__} {default!r}"
        if isinstance(default, bool) or isinstance(default, str):
            assert str(default) == cli, f"{fn.__qualname__}({kw}={default!r}) vs --{flag} {cli}"
        else:
            assert float(default) == float(cli), (
                f"{fn.__qualname__}({kw}={default!r}) vs `ride {command} --{flag}` {cli}"
            )
