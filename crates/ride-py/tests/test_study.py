"""ride.Study, ride.to_frame and streamed simulations, against the CLI and against themselves."""

import json
import subprocess
import sys
from pathlib import Path

import numpy as np
import pandas as pd
import pytest

import ride

from test_ride import PARAMS, QC, ROOT, FV_NL, run, same

TOLERANCE = ROOT / "fixtures/studies/damper-seat-tolerance.toml"
VARIANTS = ROOT / "fixtures/studies/seat-variants.toml"


def small_tolerance_study(tmp_path, samples=40):
    text = (
        f'[study]\nvehicle = "{ROOT / "fixtures/vehicles/quarter-car-kelvin-voigt.toml"}"\n'
        f'stevens = "{PARAMS}"\nf_min = 2.0\nf_max = 6.0\npoints = 5\n'
        'metrics = ["seat_accel_rms_wk"]\n[study.road]\nclass = "C"\nspeed = 20.0\n'
        f"[study.monte_carlo]\nsamples = {samples}\nseed = 3\n"
        '[[study.tolerance]]\nkey = "suspension.damping"\ndistribution = "normal"\nsd = 0.1\n'
        '[[study.tolerance]]\nkey = "seat.damping"\ndistribution = "uniform"\nrange = 0.2\n'
    )
    p = tmp_path / "tol.toml"
    p.write_text(text)
    return p


def test_a_tolerance_study_returns_the_clis_summary_and_frame(tmp_path):
    study = small_tolerance_study(tmp_path)
    summary, frame = ride.Study.load(study).run()
    cli_summary = tmp_path / "s.json"
    cli_csv = tmp_path / "r.csv"
    run("study", str(study), "--summary", str(cli_summary), "--out", str(cli_csv))
    # the module is a release build and the CLI under test a debug one: faer's Householder QR
    # behind the sensitivities rounds differently between the two (measured: the last 1-3
    # bits of src and r2), so the floats agree to the faces' contract of 1e-12, the rest exactly
    same(summary, json.loads(cli_summary.read_text()), "summary")
    cli = pd.read_csv(cli_csv, index_col="sample")
    assert list(frame.columns) == list(cli.columns)
    # the CSV prints each value so that it reads back to the same float
    assert np.array_equal(frame.to_numpy(), cli.to_numpy())
    stats = summary["monte_carlo"]["statistics"]["seat_accel_rms_wk"]
    assert stats["p5"] == pytest.approx(np.percentile(frame["seat_accel_rms_wk"], 5), rel=1e-12)
    assert stats["mean"] == pytest.approx(frame["seat_accel_rms_wk"].mean(), rel=1e-12)


def test_shards_from_python_and_the_cli_merge_into_the_whole_run(tmp_path):
    study = small_tolerance_study(tmp_path)
    s = ride.Study.load(study)
    whole = s.run()
    assert s.is_tolerance and s.evaluations == 41
    py_shard = s.run(shard=(1, 3))
    assert py_shard.summary is None and py_shard.shard == (1, 3)
    cli_shards = []
    for k in (2, 3):
        f = tmp_path / f"shard{k}.json"
        run("study", str(study), "--shard", f"{k}/3", "--out", str(f))
        cli_shards.append(f)
    merged = ride.Study.merge([cli_shards[1], py_shard, cli_shards[0]])
    assert merged.summary == whole.summary
    assert merged.to_pandas().equals(whole.to_pandas())
    # a Python shard saved is a shard file the CLI merges
    py_shard.save(tmp_path / "shard1.json")
    out = tmp_path / "merged.csv"
    run("study", "merge", str(out), str(tmp_path / "shard1.json"), *map(str, cli_shards))
    assert pd.read_csv(out, index_col="sample").equals(whole.to_pandas())
    with pytest.raises(ride.RideError, match="shards missing: 2/3"):
        ride.Study.merge([py_shard, cli_shards[1]])
    with pytest.raises(ride.RideError, match="expected K/N"):
        s.run(shard=(4, 3))
    with pytest.raises(TypeError, match="shard"):
        s.run(shard=[1, 3])  # type: ignore[arg-type]


def test_a_variant_study_frame_has_one_row_per_variant():
    res = ride.Study.load(VARIANTS).run()
    frame = res.to_pandas()
    assert list(frame.index) == ["baseline", "stiffness_20pct", "stiffness_20pct_damping_175pct"]
    assert frame.loc["baseline", "overrides"] == ""
    assert ride.to_frame(res).equals(frame)
    assert res.summary["variants"][1]["peak_dci"] == frame.loc["stiffness_20pct", "peak_dci"]


def test_bad_study_files_raise_ride_errors(tmp_path):
    p = tmp_path / "bad.toml"
    p.write_text(small_tolerance_study(tmp_path).read_text().replace('"normal"', '"gauss"'))
    with pytest.raises(ride.RideError, match="bad.toml.*expected normal, uniform or lognormal"):
        ride.Study.load(p)
    with pytest.raises(TypeError, match="path"):
        ride.Study.load(3)  # type: ignore[arg-type]


def test_chunks_equal_the_kept_run_and_stop_early(tmp_path):
    car = ride.Vehicle.load(FV_NL)
    road = ride.profile.iso8608(120.0, road_class="D", seed=4)
    full = car.simulate(road, speed=15.0)
    it = car.simulate(road, speed=15.0, chunk=997)
    assert it.summary is None
    chunks = list(it)
    assert all(len(c["time_s"]) == 997 for c in chunks[:-1]) and 0 < len(chunks[-1]["time_s"]) <= 997
    assert it.names == [k for k in full if k != "summary"]
    for name in it.names:
        assert np.array_equal(np.concatenate([c[name] for c in chunks]), full[name]), name
    assert it.summary == full["summary"]
    # a reader that stops early leaves the worker to stop at its next chunk
    first = next(iter(car.simulate(road, speed=15.0, chunk=100)))
    assert len(first["time_s"]) == 100
    frame = ride.to_frame(chunks[0])
    assert frame.index.name == "time_s" and "seat_accel" in frame.columns
    with pytest.raises(ride.RideError, match="chunk = 0"):
        car.simulate(road, speed=15.0, chunk=0)
    with pytest.raises(ride.RideError, match="dt"):
        car.simulate(road, speed=15.0, dt=0.05, chunk=10)
    with pytest.raises(TypeError, match="chunk"):
        car.simulate(road, speed=15.0, chunk=1.5)  # type: ignore[call-overload]


def test_to_frame_takes_every_result():
    car = ride.Vehicle.load(QC)
    assert ride.to_frame(car.frf([1.0, 2.0])).shape[0] == 2
    modes = ride.to_frame(car.modes())
    assert len(modes) == len(car.modes()) and "natural_freq_hz" in modes.columns
    with pytest.raises(TypeError, match="expected a result of ride"):
        ride.to_frame(3)


def test_the_dask_example_merges_its_shards_into_the_unsharded_run(tmp_path):
    pytest.importorskip("distributed")
    script = ROOT / "examples/python/dask_tolerance.py"
    out = subprocess.run(
        [sys.executable, str(script), "--samples", "24", "--shards", "4", "--workers", "2", "--out", str(tmp_path)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert out.returncode == 0, out.stderr
    assert "merged == unsharded: True" in out.stdout, out.stdout
    assert (tmp_path / "summary.json").exists()


def test_roughness_is_the_clis(tmp_path):
    road = ride.profile.iso8608(800.0, road_class="C", seed=11)
    path = tmp_path / "c.csv"
    road.to_csv(path)
    cli = json.loads(run("roughness", str(path), "--format", "json"))
    for got in (ride.roughness(road), ride.roughness(path), ride.roughness(road.to_pandas())):
        for side in ("left", "right"):
            assert got[side]["iri_m_per_km"] == pytest.approx(cli[side]["iri_m_per_km"], rel=1e-12)
            assert got[side]["psd"]["class"] == cli[side]["psd"]["class"] == "C"
    with pytest.raises(ride.RideError, match="11 m"):
        ride.roughness(ride.profile.bump(5.0, at=1.0))


def test_a_speed_profile_is_the_clis(tmp_path):
    bump = tmp_path / "bump.csv"
    ride.profile.bump(40.0, height=0.04, width=0.5, at=20.0).to_csv(bump)
    sp = tmp_path / "speed.csv"
    sp.write_text("distance_m,speed_mps\n0,15\n25,5\n")
    car = ride.Vehicle.load(FV_NL)
    cli = json.loads(run("simulate", FV_NL, "--profile", str(bump), "--speed-profile", str(sp)))
    for given in (sp, {"distance_m": [0.0, 25.0], "speed_mps": [15.0, 5.0]}):
        got = car.simulate(bump, speed=99.0, speed_profile=given)["summary"]
        assert got["duration_s"] == cli["duration_s"]
        assert got["seat_accel"]["a_w"] == pytest.approx(cli["seat_accel"]["a_w"], rel=1e-12)
    with pytest.raises(ride.RideError, match="speed_mps 0"):
        car.simulate(bump, speed=10.0, speed_profile={"distance_m": [0.0, 1.0], "speed_mps": [1.0, 0.0]})


def test_read_crg_is_the_clis_profile_and_simulates():
    crg = ROOT / "fixtures/roads/asam/handmade_curved.crg"
    p = ride.read_crg(crg, track_offset=0.2, lateral_offsets=(0.6, 0.9))
    cli = np.loadtxt(
        run("profile", "--from", str(crg), "--track-offset", "0.2", "--lateral-offsets", "0.6,0.9").splitlines()[1:],
        delimiter=",",
    )
    assert np.array_equal(np.column_stack([p.distance_m, p.left_m, p.right_m]), cli)
    run_ = ride.Vehicle.load(QC).simulate(p, speed=5.0)
    assert run_["summary"]["seat_accel"]["a_w"] > 0
    with pytest.raises(ride.RideError, match="not an OpenCRG file"):
        ride.read_crg(QC)
