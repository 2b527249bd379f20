"""A time-domain tolerance study on a dask.distributed cluster, one task per shard.

The Table 4 car with damper curves and stops (fixtures/vehicles/full-vehicle-nonlinear.toml)
is driven over 200 m of a SYNTHETIC ISO 8608 class C road (ride.profile.iso8608, seed 8608) at
20 m/s. Production scatter: each damper's forces ±15 % (normal, sd 5 %, one factor on the whole
curve), the seat mounts' stiffness and damping ±20 % (uniform). Each sample reports the seat's
Wk a_w and VDV, the worst suspension travel, the worst tyre-force peak and the longest wheel
lift, besides the study grid's DCI.

    python examples/python/dask_tolerance.py                       # 10 000 samples, LocalCluster
    python examples/python/dask_tolerance.py --scheduler tcp://head:8786 --shards 64

With `--scheduler` it uses a running cluster instead of starting a LocalCluster; the workers
must see `--out` (a shared folder: the study, road and vehicle files are read there). Every
shard is a `ride.Study.run(shard=(k, n))`; their results merge (`ride.Study.merge`) into the
same summary and frame as one unsharded run, which `--check` (on for ≤ 2000 samples) computes
and compares. docs/scaling.md gives the throughput against the number of workers.
"""

# mypy: allow-untyped-calls
# (distributed ships no type hints for Client, LocalCluster, gather and close)
from __future__ import annotations

import argparse
import json
import os
import time
from pathlib import Path

import ride

STUDY = """# written by examples/python/dask_tolerance.py
[study]
vehicle = "{vehicle}"
stevens = "{stevens}"
f_min = 1.0
f_max = 15.0
points = 15

[study.simulate]
profile = "road.csv"          # SYNTHETIC: ISO 8608 class C, seed 8608
speed = 20.0                  # m/s
dt = 0.001                    # s
metrics = ["seat_accel.a_w", "seat_accel.vdv", "suspension_travel_max_abs.max",
           "tyre_force_max_abs.max", "wheel_lift.max.longest_s"]

[study.monte_carlo]
samples = {samples}
seed = 2631

[[study.tolerance]]
key = "front.damper.force"
distribution = "normal"
sd = 0.05

[[study.tolerance]]
key = "rear.damper.force"
distribution = "normal"
sd = 0.05

[[study.tolerance]]
key = "seat.mount_stiffness"
distribution = "uniform"
range = 0.2

[[study.tolerance]]
key = "seat.mount_damping"
distribution = "uniform"
range = 0.2
"""


def run_shard(path: str, k: int, n: int) -> ride.StudyResult:
    """One task: shard k of n (a worker's process runs it; ride releases the GIL)."""
    return ride.Study.load(path).run(shard=(k, n))


def write_study(out: Path, samples: int) -> Path:
    """The study file and its road, in `out`."""
    out.mkdir(parents=True, exist_ok=True)
    ride.profile.iso8608(200.0, road_class="C", seed=8608).to_csv(out / "road.csv")
    study = out / "tolerance.toml"
    study.write_text(
        STUDY.format(
            vehicle=ride.examples.path("full-vehicle-nonlinear.toml"),
            stevens=ride.examples.path("synthetic-params.csv"),
            samples=samples,
        )
    )
    return study


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--samples", type=int, default=10_000)
    ap.add_argument("--shards", type=int, default=0, help="default: 4 per worker")
    ap.add_argument("--workers", type=int, default=2, help="LocalCluster workers")
    ap.add_argument("--scheduler", help="a running cluster's scheduler address")
    ap.add_argument("--out", type=Path, default=Path("target/dask-tolerance"))
    ap.add_argument("--check", action=argparse.BooleanOptionalAction, default=None)
    a = ap.parse_args()

    import dask
    from distributed import Client, LocalCluster

    study = write_study(a.out, a.samples)
    ride.Study.load(study)  # a bad file fails here, before any task
    # one thread per worker process, and ride's own pool of one inside it: the shards are the
    # parallelism, with no oversubscription
    dask.config.set({"distributed.nanny.pre-spawn-environ.RAYON_NUM_THREADS": "1"})
    if a.scheduler:
        client = Client(a.scheduler)
    else:
        cluster = LocalCluster(n_workers=a.workers, threads_per_worker=1, processes=True, dashboard_address=None)
        client = Client(cluster)
    workers = len(client.scheduler_info()["workers"])
    shards = a.shards or 4 * workers
    t0 = time.perf_counter()
    futures = client.map(run_shard, [os.fspath(study)] * shards, range(1, shards + 1), [shards] * shards, pure=False)
    parts = client.gather(futures)
    elapsed = time.perf_counter() - t0
    merged = ride.Study.merge(parts)
    client.close()

    summary = merged.summary
    assert summary is not None
    (a.out / "summary.json").write_text(json.dumps(summary, indent=1) + "\n")
    merged.to_pandas().to_csv(a.out / "samples.csv")
    print(f"{a.samples} samples in {shards} shards on {workers} workers: {elapsed:.2f} s, "
          f"{a.samples / elapsed:.1f} samples/s")
    for m in ("seat_accel.a_w", "suspension_travel_max_abs.max"):
        s = summary["monte_carlo"]["statistics"][m]
        print(f"  {m}: mean {s['mean']:.4g}, p5 {s['p5']:.4g}, p95 {s['p95']:.4g}, R² {s['r2']:.3f}")
    if a.check if a.check is not None else a.samples <= 2000:
        whole = ride.Study.load(study).run()
        same = whole.summary == summary and whole.to_pandas().equals(merged.to_pandas())
        print(f"merged == unsharded: {same}")
        if not same:
            raise SystemExit("the merged shards differ from the unsharded run")


if __name__ == "__main__":
    main()
