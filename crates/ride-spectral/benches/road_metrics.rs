//! The cost of one design's road metrics, the inner step of `optimize`, `pareto` and studies:
//! the closed form ([`ride_spectral::road_rms`]) against the 1000-point quadrature it
//! replaces, on a built vehicle, and the whole design step from the vehicle file's overrides;
//! and one gradient along four keys, semi-analytic against central differences.
#![allow(missing_docs)] // criterion_group! generates an undocumented `benches` fn
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench of fixed, valid inputs

use criterion::{Criterion, criterion_group, criterion_main};
use ride_core::vehicle::{Override, VehicleDoc};
use ride_road::spectrum::{Iso8608, RoadClass};
use ride_spectral::{RoadSettings, Step, road_metrics, road_rms, road_rms_of, road_rms_tangents};
use std::hint::black_box;
use std::path::Path;

fn bench(c: &mut Criterion) {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles");
    let road =
        RoadSettings { points: 1000, ..RoadSettings::new(Iso8608::class(RoadClass::C), 20.0) };
    let mut g = c.benchmark_group("road metrics");
    for (name, file, key) in [
        ("quarter car", "quarter-car-maxwell.toml", "suspension.damping"),
        ("full vehicle", "full-vehicle.toml", "front.damping"),
    ] {
        let doc = VehicleDoc::read(&dir.join(file)).unwrap();
        let v = doc.build().unwrap();
        g.bench_function(format!("{name}, exact, every channel"), |b| {
            b.iter(|| road_rms(black_box(&v), &road).unwrap())
        });
        g.bench_function(format!("{name}, 1000-point quadrature"), |b| {
            b.iter(|| road_metrics(black_box(&v), &road).unwrap())
        });
        // what `optimize` evaluates for seat acceleration under a travel constraint
        let stems = ["seat_accel", "suspension_travel"];
        g.bench_function(format!("{name}, one design from the file, seat and travel"), |b| {
            b.iter(|| {
                let mut d = doc.clone();
                d.set(&Override::number(key, black_box(1500.0))).unwrap();
                road_rms_of(&d.build().unwrap(), &road, Some(&stems)).unwrap()
            })
        });
    }
    g.finish();
    // one gradient of seat acceleration and travel along the four keys of docs/design.md's
    // four-key optimum: semi-analytic, against central differences of whole designs
    let doc = VehicleDoc::read(&dir.join("full-vehicle.toml")).unwrap();
    let keys = [
        ("front.damping", 4000.0),
        ("rear.damping", 2000.0),
        ("front.spring_stiffness", 28000.0),
        ("rear.spring_stiffness", 20000.0),
    ];
    let at = |key: &str, value: f64| {
        let mut d = doc.clone();
        d.set(&Override::number(key, value)).unwrap();
        d.build().unwrap()
    };
    let stems = ["seat_accel", "suspension_travel"];
    let mut g = c.benchmark_group("road metrics gradient, full vehicle, 4 keys");
    g.bench_function("semi-analytic (road_rms_tangents), builds included", |b| {
        b.iter(|| {
            let v = doc.build().unwrap();
            let built: Vec<_> = keys
                .iter()
                .map(|(k, x)| (at(k, x * (1.0 + 1e-6)), at(k, x * (1.0 - 1e-6))))
                .collect();
            let steps: Vec<Step<'_>> = built
                .iter()
                .zip(&keys)
                .map(|((plus, minus), (_, x))| Step { plus, minus, h: x * 1e-6 })
                .collect();
            road_rms_tangents(&v, &steps, std::slice::from_ref(&road), Some(&stems))
                .unwrap()
                .unwrap()
        })
    });
    g.bench_function("central differences, 8 designs", |b| {
        b.iter(|| {
            keys.iter()
                .flat_map(|(k, x)| [1.0 + 1e-5, 1.0 - 1e-5].map(|f| (k, x * f)))
                .map(|(k, x)| road_rms_of(&at(k, x), &road, Some(&stems)).unwrap())
                .collect::<Vec<_>>()
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
