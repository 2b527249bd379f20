"""`Vehicle.optimize` and `Vehicle.pareto` against `ride optimize` and `ride pareto` (the same
library code, so the same numbers), their conditions and their errors."""

import csv
import io
import json

import pytest

import ride
from test_ride import FV, QC, run


def test_the_optimum_is_the_clis():
    got = ride.Vehicle.load(QC).optimize(
        {"suspension.damping": (300, 6000)},
        "seat_accel_rms",
        constraints={"suspension_travel_rms": 0.01},
        road_class="C",
        speed=20,
    )
    cli = json.loads(run("optimize", QC, "--free", "suspension.damping=300:6000",
                         "--objective", "seat_accel_rms",
                         "--constraint", "suspension_travel_rms<=0.01",
                         "--class", "C", "--speed", "20"))
    assert got["values"] == cli["values"]
    assert got["objective"] == cli["objective"]
    assert got["constraints"] == cli["constraints"]
    assert (got["method"], got["evaluations"]) == (cli["method"], cli["evaluations"]) == (
        "gradient", cli["evaluations"])
    assert got["constraints"][0]["satisfied"]


def test_several_conditions_are_the_clis_in_either_spelling():
    v = ride.Vehicle.load(QC)
    kw = dict(constraints={"suspension_travel_rms": 0.01}, weights=[0.3, 0.7])
    a = v.optimize({"suspension.damping": (300, 6000)}, "seat_accel_rms",
                   conditions=["class=C,speed=15", "class=B,speed=35"], **kw)
    b = v.optimize({"suspension.damping": (300, 6000)}, "seat_accel_rms",
                   conditions=[{"class": "C", "speed": 15}, {"class": "B", "speed": 35}], **kw)
    assert a == b
    cli = json.loads(run("optimize", QC, "--free", "suspension.damping=300:6000",
                         "--objective", "seat_accel_rms",
                         "--constraint", "suspension_travel_rms<=0.01",
                         "--condition", "class=C,speed=15", "--condition", "class=B,speed=35",
                         "--weights", "0.3,0.7"))
    assert a["values"] == cli["values"] and a["conditions"] == cli["conditions"]
    assert [k["name"] for k in a["conditions"]] == ["class=C,speed=15", "class=B,speed=35"]
    assert all(k["constraints"][0]["satisfied"] for k in a["conditions"])


def test_the_front_is_the_clis():
    got = ride.Vehicle.load(QC).pareto(
        {"suspension.damping": (300, 6000)}, ("seat_accel_rms", "tyre_load_ratio"), designs=6,
        speed=20,
    )
    rows = list(csv.DictReader(io.StringIO(run(
        "pareto", QC, "--free", "suspension.damping=300:6000",
        "--objectives", "seat_accel_rms,tyre_load_ratio", "--designs", "6",
        "--class", "C", "--speed", "20"))))
    assert len(got["front"]) == len(rows) >= 5
    for pt, row in zip(got["front"], rows):
        # the CSV's numbers round-trip: equal, not close
        assert pt["values"]["suspension.damping"] == float(row["suspension.damping"])
        assert pt["metrics"] == [float(row["seat_accel_rms"]), float(row["tyre_load_ratio"])]
    # sorted by the second metric, the best road holding first
    loads = [pt["metrics"][1] for pt in got["front"]]
    assert loads == sorted(loads)


def test_bad_problems_raise_ride_errors_naming_what_is_wrong():
    v = ride.Vehicle.load(FV)
    with pytest.raises(ride.RideError, match="front.dampng"):
        v.optimize({"front.dampng": (500, 8000)}, "seat_accel_rms", speed=20)
    with pytest.raises(ride.RideError, match="LO < HI"):
        v.optimize({"front.damping": (8000, 500)}, "seat_accel_rms", speed=20)
    with pytest.raises(ride.RideError, match="metric `comfort`"):
        v.optimize({"front.damping": (500, 8000)}, "comfort")
    with pytest.raises(ride.RideError, match="gradient method"):
        v.optimize({"front.damping": (500, 8000)}, "suspension_travel_rms.max",
                   method="gradient", speed=20)
    with pytest.raises(ride.RideError, match="several conditions"):
        v.optimize({"front.damping": (500, 8000)}, "seat_accel_rms", aggregate="worst",
                   speed=20)
    # as `ride optimize` requires --speed unless every condition gives its own
    with pytest.raises(ride.RideError, match="speed = \\(none\\): expected the road's speed"):
        v.optimize({"front.damping": (500, 8000)}, "seat_accel_rms")
    with pytest.raises(ride.RideError, match="one weight per condition"):
        v.optimize({"front.damping": (500, 8000)}, "seat_accel_rms",
                   conditions=["class=C,speed=20"], weights=[1, 2])
    with pytest.raises(TypeError, match=r"free\['front.damping'\]: expected \(lo, hi\)"):
        v.optimize({"front.damping": 500}, "seat_accel_rms")
    with pytest.raises(TypeError, match="free: expected a mapping"):
        v.optimize([("front.damping", 500, 8000)], "seat_accel_rms")  # type: ignore[arg-type]
