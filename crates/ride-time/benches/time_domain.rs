//! The time domain: the full vehicle over synthetic ISO 8608 profiles (seeded, `ride_road`'s
//! generator) for 10 s at dt = 1 ms, with the run summary accumulated as `ride simulate` does:
//! the linear model (bilateral tyre) on class C, and the nonlinear one
//! (`full-vehicle-nonlinear.toml`: damper curves, stops, the tyre that lifts) on class D at
//! 20 m/s, where every wheel lifts and every bump stop is struck (45–59 lifts at the rear).
//! Real time is 10 s: a run of t seconds is 10/t times faster than real time.
#![allow(missing_docs)] // criterion_group! generates an undocumented `benches` fn
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench of fixed, valid inputs

use criterion::{Criterion, criterion_group, criterion_main};
use ride_core::vehicle::VehicleDoc;
use ride_road::spectrum::{Iso8608, RoadClass};
use ride_time::{Profile, SimSettings, Summary, prepare, stream};
use std::hint::black_box;
use std::path::Path;

/// Synthetic: an ISO 8608 road of `class`, 220 m at 5 cm, seeds 7 and 8 for the two tracks.
fn road(class: RoadClass) -> Profile {
    let road = Iso8608::class(class);
    let left = ride_road::profile::generate(&road, 220.0, 0.05, 7).expect("profile");
    let right = ride_road::profile::generate_track(&road, 220.0, 0.05, 7, 1).expect("profile");
    let distance = (0..left.len()).map(|i| i as f64 * 0.05).collect();
    Profile { distance, left, right }
}

fn bench(c: &mut Criterion) {
    let fx = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles");
    let vehicle =
        |name: &str| VehicleDoc::read(&fx.join(name)).expect("fixture").build().expect("valid");
    let s = SimSettings::new(20.0, SimSettings::DEFAULT_DT, Some(10.0));
    let cases = [
        (
            "full vehicle, linear, class C, 10 s at 1 kHz, with the summary",
            vehicle("full-vehicle.toml"),
            road(RoadClass::C),
            SimSettings { linear_tyre: true, ..s.clone() },
        ),
        (
            "full vehicle, curves, stops and lift-off, class D, 10 s at 1 kHz, with the summary",
            vehicle("full-vehicle-nonlinear.toml"),
            road(RoadClass::D),
            s,
        ),
    ];
    let mut g = c.benchmark_group("time domain");
    g.sample_size(10);
    for (name, v, profile, s) in &cases {
        g.bench_function(*name, |b| {
            b.iter(|| {
                let run = prepare(black_box(v), profile, s).expect("prepare");
                let mut sum = Summary::new(run.channels(), run.dt(), false).expect("summary");
                stream(&run, &mut |t, _, c| {
                    sum.push(t, c);
                    Ok(())
                })
                .expect("run");
                sum.finish(None).expect("finish")
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
