//! The server time of one slider move in `ride serve`'s explorer (docs/explorer.md), at the
//! library calls its requests make: the full vehicle with one key set, its 500-frequency FRF
//! with the seat acceleration channel, the predicted DCI (heave, 1–15 Hz, the SYNTHETIC Stevens
//! fit) and the class C random-road metrics at 20 m/s. Issue 27 asks for ≤ 30 ms in all.
#![allow(missing_docs)] // criterion_group! generates an undocumented `benches` fn
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench of fixed, valid inputs

use criterion::{Criterion, criterion_group, criterion_main};
use ride::grid::{FrequencyGrid, Spacing};
use ride::pipeline::{Settings, predict_patterns};
use ride::random_road::{RoadSettings, road_response};
use ride::vehicle::{Override, Vehicle, VehicleDoc};
use ride_psycho::stevens::Motion;
use ride_road::spectrum::{Iso8608, RoadClass};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    let doc = VehicleDoc::read(&root.join("fixtures/vehicles/full-vehicle.toml")).unwrap();
    let model =
        ride::perception::read_model(&root.join("fixtures/stevens/synthetic-params.csv")).unwrap();
    let frf_grid = FrequencyGrid::new(0.5, 30.0, 500, Spacing::Log).unwrap();
    let dci = Settings::new(FrequencyGrid::new(1.0, 15.0, 141, Spacing::Linear).unwrap());
    let road = RoadSettings::new(Iso8608::class(RoadClass::C), 20.0);
    let channels = ["seat_accel".to_string()];
    let moved = |value: f64| -> Vehicle {
        let mut d = doc.clone();
        d.set(&Override::number("front.damping", value)).unwrap();
        d.build().unwrap()
    };
    let v = moved(3000.0);
    let input = v.input("heave").unwrap();
    let mut g = c.benchmark_group("explorer slider move, full vehicle");
    g.bench_function("FRF, 500 frequencies, every DOF and seat_accel", |b| {
        b.iter(|| {
            let r = ride::response::frf(black_box(&v), &input, &frf_grid).unwrap();
            let ch = ride::response::channel_frf(&v, &input, &frf_grid, &channels).unwrap();
            (r, ch)
        })
    });
    g.bench_function("DCI, heave, 141 frequencies", |b| {
        b.iter(|| predict_patterns(black_box(&v), &[Motion::Heave], &model, &dci).unwrap())
    });
    g.bench_function("random-road metrics, class C, 20 m/s", |b| {
        b.iter(|| road_response(black_box(&v), &road).unwrap().metrics().unwrap())
    });
    g.bench_function("the whole move: set, build, FRF, DCI, random road", |b| {
        b.iter(|| {
            let v = moved(black_box(3000.0));
            let input = v.input("heave").unwrap();
            let r = ride::response::frf(&v, &input, &frf_grid).unwrap();
            let ch = ride::response::channel_frf(&v, &input, &frf_grid, &channels).unwrap();
            let d = predict_patterns(&v, &[Motion::Heave], &model, &dci).unwrap();
            let m = road_response(&v, &road).unwrap().metrics().unwrap();
            (r, ch, d, m)
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
