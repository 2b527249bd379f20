"""The Python bindings against the Rust library (through the `ride` CLI), their dtype and shape
contracts, their errors and the GIL release."""

import csv
import json
import os
import subprocess
import threading
import time
from pathlib import Path

import numpy as np
import pytest

import ride

ROOT = Path(__file__).resolve().parents[3]
FV = str(ROOT / "fixtures/vehicles/full-vehicle.toml")
QC = str(ROOT / "fixtures/vehicles/quarter-car-maxwell.toml")
PARAMS = str(ROOT / "fixtures/stevens/synthetic-params.csv")
QC_NL = str(ROOT / "fixtures/vehicles/quarter-car-nonlinear.toml")
FV_NL = str(ROOT / "fixtures/vehicles/full-vehicle-nonlinear.toml")


def cli():
    """The `ride` binary to compare with: RIDE_CLI if set (CI's test build), else the one built
    under CARGO_TARGET_DIR or target (release, else debug). A stale release binary beside a
    fresh debug one would otherwise be the one compared."""
    given = os.environ.get("RIDE_CLI")
    if given:
        return given
    target = Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    for kind in ("release", "debug"):
        p = target / kind / "ride"
        if p.exists():
            return str(p)
    raise AssertionError("build the CLI first: cargo build --release -p ride-cli")


def run(*args):
    return subprocess.run([cli(), *args], cwd=ROOT, check=True, capture_output=True, text=True).stdout


def same(a, b, where):
    """Holds two JSON values equal: floats to 1e-12 relative (the faces' contract), the rest
    exactly, naming the first path that differs."""
    if isinstance(a, dict):
        assert a.keys() == b.keys(), where
        for k in a:
            same(a[k], b[k], f"{where}.{k}")
    elif isinstance(a, list):
        assert len(a) == len(b), where
        for i, (x, y) in enumerate(zip(a, b)):
            same(x, y, f"{where}[{i}]")
    elif isinstance(a, float):
        assert a == pytest.approx(b, rel=1e-12, abs=1e-300), where
    else:
        assert a == b, where


def test_frf_agrees_with_the_cli_to_1e_12():
    freqs = np.array([0.7, 2.0, 8.4, 13.26])
    h = ride.Vehicle.load(FV).frf(freqs, input="pitch")
    j = json.loads(run("frf", FV, "--input", "pitch", "--freqs", ",".join(repr(float(x)) for x in freqs), "--format", "json"))
    assert [d["name"] for d in j["dofs"]] == list(h)
    for d in j["dofs"]:
        z = h[d["name"]]
        assert np.allclose(np.abs(z), d["magnitude"], rtol=1e-12, atol=0)
        assert np.allclose(np.degrees(np.angle(z)), d["phase_deg"], rtol=1e-12, atol=1e-12)


def test_frf_dtype_shape_and_channels():
    car = ride.Vehicle.load(QC)
    assert car.kind == "quarter_car" and car.dofs == ["wheel", "body", "seat"]
    f = np.linspace(0.5, 20.0, 37)
    h = car.frf(f, channels=["tyre_force", "suspension_travel"])
    assert list(h) == ["wheel", "body", "seat", "tyre_force", "suspension_travel"]
    for v in h.values():
        assert v.dtype == np.complex128 and v.shape == f.shape
    # a list and a pandas-like column work too
    assert np.allclose(car.frf([1.0, 2.0])["body"], car.frf(np.array([1.0, 2.0]))["body"], rtol=0, atol=0)


def test_with_params_returns_a_new_vehicle():
    car = ride.Vehicle.load(QC)
    soft = car.with_params({"suspension.damping": 1000.0})
    assert car.params["suspension.damping"] == 2000.0 and soft.params["suspension.damping"] == 1000.0
    assert not np.allclose(car.frf([13.0])["wheel"], soft.frf([13.0])["wheel"])


def test_modes_have_shapes():
    m = ride.Vehicle.load(FV).modes()
    assert len(m) == 10
    for mode in m:
        assert mode["shape"].dtype == np.complex128 and len(mode["shape"]) == 10
        assert abs(np.abs(mode["shape"]).max() - 1.0) < 1e-12
    assert sorted(mode["natural_freq_hz"] for mode in m) == [mode["natural_freq_hz"] for mode in m]


def test_predict_agrees_with_the_cli():
    car = ride.Vehicle.load(FV)
    p = car.predict(PARAMS, input="all", freqs=np.array([2.0, 5.0, 13.0]))
    rows = list(csv.DictReader(run("predict", FV, "--stevens", PARAMS, "--freqs", "2,5,13").splitlines()))
    assert p["input"] == [r["input"] for r in rows]
    for col in ("freq_hz", "accel", "accel_rms", "dci", "dci_rounded", "accel_w"):
        # the CSV holds 10 significant digits
        assert np.allclose(p[col], [float(r[col]) for r in rows], rtol=1e-9, atol=0), col
    assert p["flags"] == [r["flags"] for r in rows]


def test_random_road_has_the_cli_keys():
    r = ride.Vehicle.load(FV).random_road(road_class="C", speed=20.0, points=400)
    j = json.loads(run("random-road", FV, "--class", "C", "--speed", "20", "--points", "400"))
    for key in ("seat_accel_rms", "seat_accel_rms_wk", "body_accel_rms"):
        assert r[key] == pytest.approx(j[key], rel=1e-12)
    for key in ("suspension_travel_rms", "tyre_force_rms", "tyre_load_ratio"):
        assert set(r[key]) == {"fl", "rl", "rr", "fr"}
        assert r[key]["fl"] == pytest.approx(j[key]["fl"], rel=1e-12)
    assert r["psd"]["seat_accel"].shape == r["freq_hz"].shape


def test_fit_stevens_reproduces_the_fixture():
    with open(ROOT / "fixtures/stevens/synthetic-ratings.csv") as f:
        rows = list(csv.DictReader(f))
    fits = ride.fit_stevens(
        [r["motion"] for r in rows],
        np.array([float(r["freq_hz"]) for r in rows]),
        np.array([float(r["accel"]) for r in rows]),
        np.array([float(r["dci"]) for r in rows]),
        subject=[r["subject"] for r in rows],
    )
    with open(PARAMS) as f:
        committed = list(csv.DictReader(f))
    assert len(fits["p"]) == len(committed) == 87
    assert np.allclose(fits["p"], [float(r["p"]) for r in committed], rtol=1e-9, atol=0)
    assert set(fits["ci_method"]) == {"subject_random_intercept"}


def test_pandas_round_trip():
    pd = pytest.importorskip("pandas")
    df = pd.read_csv(ROOT / "fixtures/stevens/synthetic-ratings.csv")
    fits = pd.DataFrame(ride.fit_stevens(df.motion, df.freq_hz, df.accel, df.dci, subject=df.subject))
    assert len(fits) == 87 and (fits.p > 0).all()


def test_weighting_and_decompose():
    w = ride.iso2631.weighting("Wk", np.array([1.0, 8.0]))
    # ISO 8041-1 Annex B: |Wk(1 Hz)| = 0.4825
    assert w.dtype == np.complex128 and abs(abs(w[0]) - 0.4825) < 1e-3 * 0.4825
    d = ride.decompose(1.5, 2.6, np.array([0.02, 0.02, 0.02, 0.02]))
    assert d["heave"] == pytest.approx(0.02, abs=1e-15) and d["residual_norm"] < 1e-15


def test_simulate_agrees_with_the_cli(tmp_path):
    bump = tmp_path / "bump.csv"
    run("profile", "--kind", "bump", "--height", "0.05", "--width", "1", "--at", "5", "--length", "20", "--dx", "0.01", "--out", str(bump))
    sim = ride.Vehicle.load(QC).simulate(bump, speed=10.0)
    rows = list(csv.DictReader(run("simulate", QC, "--profile", str(bump), "--speed", "10", "--format", "csv").splitlines()))
    assert len(rows) == len(sim["time_s"])
    for col in ("body", "seat_accel", "tyre_force"):
        assert np.allclose(sim[col], [float(r[col]) for r in rows], rtol=1e-9, atol=1e-9 * np.abs(sim[col]).max()), col
    with pytest.raises(ride.RideError, match="dt"):
        ride.Vehicle.load(QC).simulate(bump, speed=10.0, dt=0.01)


@pytest.mark.parametrize("model", [QC, FV, QC_NL, FV_NL])
def test_simulate_summary_is_the_clis(tmp_path, model):
    # the same library accumulator behind both faces: the same keys, the same values
    bump = tmp_path / "bump.csv"
    run("profile", "--kind", "bump", "--height", "0.05", "--width", "1", "--at", "5", "--length", "20", "--dx", "0.01", "--out", str(bump))
    stevens = PARAMS
    sim = ride.Vehicle.load(model).simulate(bump, speed=10.0, stevens=stevens)
    cli = json.loads(run("simulate", model, "--profile", str(bump), "--speed", "10", "--stevens", stevens))
    py = sim["summary"]
    assert py.keys() == cli.keys()
    same(py, cli, "summary")
    assert py["seat_accel"]["a_w"] > 0 and py["dci_third_octave_heave"]


def test_simulate_nonlinear_laws_and_the_linear_tyre(tmp_path):
    # a 60 mm bump at 8 m/s: the damper curve, the bump stop and lift-off all act
    bump = tmp_path / "bump.csv"
    run("profile", "--kind", "bump", "--height", "0.06", "--width", "0.5", "--at", "5", "--length", "20", "--dx", "0.01", "--out", str(bump))
    v = ride.Vehicle.load(QC_NL)
    sim = v.simulate(bump, speed=8.0)
    assert sim["contact"].min() == 0.0 and sim["bump_stop_force"].max() > 0.0
    assert sim["summary"]["wheel_lift"]["wheel"]["events"] >= 1
    assert sim["summary"]["stop_contact"]["bump_stop"]["events"] >= 1
    # the tyre never pulls: the dynamic force stays at or above minus the static load
    load = (32.0 + 225.0 + 20.0) * 9.81
    assert sim["tyre_force"].min() >= -load * (1 + 1e-12)
    linear = v.simulate(bump, speed=8.0, linear_tyre=True)
    assert "contact" not in linear and linear["tyre_force"].min() < -load
    assert "note" in linear["summary"]["wheel_lift"]["wheel"]


def test_evaluate_agrees_with_the_cli(tmp_path):
    t = np.arange(20000) / 1000.0
    a = 1.5 * np.sin(2 * np.pi * 4 * t)
    e = ride.iso2631.evaluate(t, a, curve="Wk")
    path = tmp_path / "acc.csv"
    path.write_text("time_s,az\n" + "".join(f"{float(x)!r},{float(y)!r}\n" for x, y in zip(t, a)))
    j = json.loads(run("iso2631", "evaluate", str(path), "--column", "az"))
    for k in ("a_w", "peak", "crest_factor", "mtvv", "vdv"):
        assert e[k] == pytest.approx(j[k], rel=1e-12), k
    assert e["flags"] == []
    with pytest.raises(ride.RideError, match="uniformly"):
        ride.iso2631.evaluate(np.array([0.0, 0.001, 0.003]), np.zeros(3))
    # sizes are checked before anything is allocated: a window of 1e14 samples is an error, not
    # an aborted interpreter; so are times in another unit than seconds
    t = np.arange(2000) / 1000.0
    with pytest.raises(ride.RideError, match="at most 1e8"):
        ride.iso2631.evaluate(t, np.sin(t), tau=1e11)
    with pytest.raises(ride.RideError, match="at most 1e6 Hz"):
        ride.iso2631.evaluate(t * 1e-11, np.sin(t))


@pytest.mark.parametrize(
    "call, needle",
    [
        (lambda: ride.Vehicle.load("nowhere.toml"), "nowhere.toml"),
        (lambda: ride.Vehicle.load(QC).frf(np.array([[1.0, 2.0]])), "1-D"),
        (lambda: ride.Vehicle.load(QC).frf(np.array([1j, 2j])), "dtype complex128"),
        (lambda: ride.Vehicle.load(QC).frf(np.array([1.0, np.nan])), "NaN"),
        (lambda: ride.Vehicle.load(QC).frf(np.array([-1.0])), "-1"),
        (lambda: ride.Vehicle.load(QC).frf(np.array([1.0]), input="pitch"), "input `pitch`"),
        (lambda: ride.Vehicle.load(QC).frf(np.array([1.0]), channels=["grip"]), "channel `grip`"),
        (lambda: ride.Vehicle.load(QC).with_params({"suspension.dampng": 1.0}), "dampng"),
        (lambda: ride.Vehicle.load(QC).with_params({"seat.mass": -1.0}), "seat.mass = -1"),
        (lambda: ride.Vehicle.load(FV).random_road(road_class="Q", speed=20.0), "class `Q`: expected one of A, B"),
        (lambda: ride.Vehicle.load(FV).predict("nowhere.csv"), "nowhere.csv"),
        (lambda: ride.iso2631.weighting("Wz", np.array([1.0])), "curve `Wz`"),
        (lambda: ride.decompose(0.0, 2.6, np.zeros(4)), "track = 0"),
        (lambda: ride.decompose(1.5, 2.6, np.zeros(3)), "4 values"),
        (lambda: ride.fit_stevens(["heave"], [1.0, 2.0], [1.0], [1.0]), "one length"),
    ],
)
def test_bad_input_raises_ride_error(call, needle):
    with pytest.raises(ride.RideError, match=None) as e:
        call()
    assert needle in str(e.value)
    assert isinstance(e.value, ValueError)


def test_a_call_releases_the_gil():
    # While one thread is inside a long `frf` call, another thread must run Python code. This
    # is not a speed test: with the GIL held through the call the other thread could not run
    # at all in the middle half of it, however fast or loaded the machine is.
    car = ride.Vehicle.load(FV)
    f = np.linspace(0.5, 30.0, 200_000)
    span = {}
    stamps = []
    done = threading.Event()

    def call():
        span["start"] = time.perf_counter()
        car.frf(f)
        span["end"] = time.perf_counter()
        done.set()

    def tick():
        while not done.is_set():
            stamps.append(time.perf_counter())
            time.sleep(0.001)

    ticker = threading.Thread(target=tick)
    ticker.start()
    worker = threading.Thread(target=call)
    worker.start()
    worker.join()
    ticker.join()
    d = span["end"] - span["start"]
    lo, hi = span["start"] + 0.25 * d, span["end"] - 0.25 * d
    inside = [s for s in stamps if lo < s < hi]
    assert inside, f"no other thread ran during the middle half of a {d:.2f} s call"


def test_curves_from_python_and_the_linearised_random_road():
    v = ride.Vehicle.load(FV_NL)
    r = v.random_road("C", speed=25.0)
    lin = r["linearisation"]
    assert lin["method"] == "statistical" and lin["c_eq"]["front"] < lin["c_secant"]["front"]
    cli = json.loads(run("random-road", FV_NL, "--class", "C", "--speed", "25", "--format", "json"))
    assert r["seat_accel_rms_wk"] == pytest.approx(cli["seat_accel_rms_wk"], rel=1e-12)
    # a stiffer rebound table, set from Python as a list: more equivalent damping
    stiffer = v.with_params({"front.damper.force": [-1800.0, -900.0, 0.0, 2500.0, 5000.0]})
    assert stiffer.random_road("C", speed=25.0)["linearisation"]["c_eq"]["front"] > lin["c_eq"]["front"]
    with pytest.raises(ride.RideError, match=r"front.damper.force\[4\]"):
        v.with_params({"front.damper.force": [-1800.0, -900.0, 0.0, 2500.0, 2000.0]})


def test_shock_health_and_seat_of_a_simulated_bump(tmp_path):
    # the ISO 2631 functions on a simulation's own channels agree with its summary: SEAT is
    # the same Wk filter (to 1e-9), ISO 2631-5's whole-record transform and the summary's
    # streamed exact hold differ only by their interpolation (3e-4 on D_z at 1 kHz)
    bump = tmp_path / "bump.csv"
    run("profile", "--kind", "bump", "--height", "0.06", "--width", "0.5", "--at", "5", "--length", "20", "--dx", "0.01", "--out", str(bump))
    sim = ride.Vehicle.load(FV_NL).simulate(bump, speed=8.0)
    s = sim["summary"]
    t = sim["time_s"]
    seat = ride.iso2631.seat(t, sim["seat_accel"], sim["floor_accel"])
    assert seat == pytest.approx(s["seat_effective_amplitude_transmissibility"], rel=1e-9)
    shock = ride.iso2631.shock(t, sim["seat_accel"])
    assert shock["d_z"] == pytest.approx(s["iso2631_5"]["d_z"], rel=1e-3)
    assert shock["peaks"] == s["iso2631_5"]["peaks"] and shock["exposure"]["sex"] == "male"
    female = ride.iso2631.shock(t, sim["seat_accel"], sex="female", daily_exposure_s=3600.0)
    assert female["d_zd"] == pytest.approx(female["d_z"] * (3600.0 / female["measured_s"]) ** (1 / 6))
    h = ride.iso2631.health(t, {"z": sim["seat_accel"]}, exposure_hours=2.0)
    assert h["dominant_axis"] == "z"
    assert h["exposure"]["caution_zone"]["rms"] in ("below", "within", "above")
    with pytest.raises(ride.RideError, match="sex"):
        ride.iso2631.shock(t, sim["seat_accel"], sex="woman")
    with pytest.raises(ride.RideError, match="days a year = 400"):
        ride.iso2631.shock(t, sim["seat_accel"], days_per_year=400.0)
    with pytest.raises(ride.RideError, match="axes: `w`"):
        ride.iso2631.health(t, {"w": sim["seat_accel"]})


def test_counts_and_caps_raise_ride_error():
    # issue 26: a negative count was an OverflowError, and frf took more frequencies than the
    # documented 10⁶ held in memory
    car = ride.Vehicle.load(QC)
    with pytest.raises(ride.RideError, match="points = -1"):
        car.random_road("C", speed=20.0, points=-1)
    with pytest.raises(ride.RideError, match="at most 1000000"):
        car.frf(np.linspace(0.5, 30.0, 1_000_001))
    t = np.arange(1000) / 500.0
    with pytest.raises(ride.RideError, match="years = -2"):
        ride.iso2631.shock(t, np.zeros(1000), years=-2)
