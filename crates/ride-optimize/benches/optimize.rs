//! Whole optimisations of docs/design.md, by the gradient search and by Nelder–Mead: the quarter
//! car's damping and the Table 4 car's two dampers, each with its travel constraint, on a class C
//! road at 20 m/s (the exact road metrics).
#![allow(missing_docs)] // criterion_group! generates an undocumented `benches` fn
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench of fixed, valid inputs

use criterion::{Criterion, criterion_group, criterion_main};
use ride_core::vehicle::VehicleDoc;
use ride_optimize::{Constraint, Evaluator, FreeKey, Method, Problem, optimize};
use ride_road::spectrum::{Iso8608, RoadClass};
use ride_spectral::RoadSettings;
use std::path::Path;

fn problem(file: &str, free: &[(&str, f64, f64)], constraint: &str) -> Problem {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles");
    let road = RoadSettings::new(Iso8608::class(RoadClass::C), 20.0);
    Problem::new(
        VehicleDoc::read(&dir.join(file)).unwrap(),
        free.iter().map(|(k, lo, hi)| FreeKey { key: (*k).into(), lo: *lo, hi: *hi }).collect(),
        "seat_accel_rms".parse().unwrap(),
        vec![Constraint::parse(constraint).unwrap()],
        Evaluator::new(road, None).unwrap(),
    )
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("optimize");
    g.sample_size(10);
    let qc = problem(
        "quarter-car-maxwell.toml",
        &[("suspension.damping", 300.0, 6000.0)],
        "suspension_travel_rms<=0.01",
    );
    let fv = problem(
        "full-vehicle.toml",
        &[("front.damping", 500.0, 8000.0), ("rear.damping", 500.0, 8000.0)],
        "suspension_travel_rms.max<=0.01",
    );
    for (name, p) in [("quarter car", qc), ("Table 4, two dampers", fv)] {
        for (m, method) in [("gradient", Method::Gradient), ("Nelder-Mead", Method::NelderMead)] {
            let q = Problem { method, ..p.clone() };
            g.bench_function(format!("{name}, {m}"), |b| b.iter(|| optimize(&q).unwrap()));
        }
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
