//! The hot paths users run: frequency sweeps of the full vehicle (parallel over frequencies), the
//! prediction pipeline, and parameter sweeps (parallel over values), including a tenth of issue
//! 11's full-vehicle sweep (56 of its 551 dampings, the same 2000 frequencies).
#![allow(missing_docs)] // criterion_group! generates an undocumented `benches` fn
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench of fixed, valid inputs

use criterion::{Criterion, criterion_group, criterion_main};
use ride_core::grid::{FrequencyGrid, Spacing};
use ride_core::pipeline::{Settings, predict_patterns};
use ride_core::vehicle::VehicleDoc;
use ride_psycho::stevens::{Motion, StevensModel, parse_params};
use ride_study::sweep::{ParamRange, sweep_peak};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let fx = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let doc = VehicleDoc::read(&fx.join("vehicles/full-vehicle.toml")).expect("fixture");
    let v = doc.build().expect("valid");
    let qc = VehicleDoc::read(&fx.join("vehicles/quarter-car-maxwell.toml")).expect("fixture");
    let stevens = StevensModel::new(
        &parse_params(
            &std::fs::read_to_string(fx.join("stevens/synthetic-params.csv")).expect("fixture"),
        )
        .expect("valid"),
    )
    .expect("valid");
    let g1000 = FrequencyGrid::new(0.5, 20.0, 1000, Spacing::Linear).expect("grid");
    let heave = v.input("heave").expect("heave");
    let mut g = c.benchmark_group("sweeps");
    g.sample_size(20);
    g.bench_function("full vehicle frf, 1000 frequencies", |b| {
        b.iter(|| ride_core::response::frf(black_box(&v), &heave, &g1000).expect("solve"))
    });
    let s = Settings::new(FrequencyGrid::new(1.0, 15.0, 281, Spacing::Linear).expect("grid"));
    g.bench_function("predict heave+pitch+roll, 281 frequencies", |b| {
        b.iter(|| predict_patterns(black_box(&v), &Motion::ALL, &stevens, &s).expect("predict"))
    });
    let range = ParamRange::parse("suspension.damping=200:6000:50").expect("range");
    let band = FrequencyGrid::new(5.0, 30.0, 501, Spacing::Linear).expect("grid");
    g.bench_function("quarter car peak sweep, 117 dampings x 501 frequencies", |b| {
        b.iter(|| sweep_peak(black_box(&qc), &range, "heave", "wheel", &band).expect("sweep"))
    });
    let fv = VehicleDoc::read(&fx.join("vehicles/full-vehicle.toml")).expect("fixture");
    let range = ParamRange::parse("front.damping=500:6000:100").expect("range");
    let band = FrequencyGrid::new(0.5, 30.0, 2000, Spacing::Linear).expect("grid");
    g.bench_function("full vehicle peak sweep, 56 dampings x 2000 frequencies", |b| {
        b.iter(|| sweep_peak(black_box(&fv), &range, "heave", "seat_bounce", &band).expect("sweep"))
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
