//! Times the per-frequency harmonic response of the assembled models: one `Harmonic::receptance`
//! call (assemble D(ω) and B(ω) into reused buffers, solve), for the quarter car and the full
//! vehicle, in the condensed and the explicit Maxwell forms; and the pole–residue form of one
//! DOF (its construction once per design, then one frequency).
#![allow(missing_docs)] // criterion_group! generates an undocumented `benches` fn
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench of fixed, valid inputs

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ride_model::{C64, FullVehicleParams, Harmonic, MaxwellForm, PoleResidue, QuarterCarParams};
use std::hint::black_box;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("receptance per frequency");
    let qc = QuarterCarParams::table2(2000.0).check().expect("Table 2 is valid");
    let fv = FullVehicleParams::table4(0.2026, 0.1683).check().expect("Table 4 is valid");
    for (name, form) in [("condensed", MaxwellForm::Condensed), ("explicit", MaxwellForm::Explicit)]
    {
        for (model, sys) in [
            ("quarter car", qc.assemble(form).unwrap()),
            ("full vehicle", fv.assemble(form).unwrap()),
        ] {
            let mut h = Harmonic::new(&sys);
            let mut w = 1.0;
            g.bench_function(BenchmarkId::new(format!("{model} {name}"), sys.dofs().len()), |b| {
                b.iter(|| {
                    w = if w > 600.0 { 1.0 } else { w + 0.37 };
                    black_box(h.receptance(black_box(w)).expect("regular").data()[0])
                })
            });
        }
    }
    g.finish();
    // what each design of a sweep pays before its first frequency
    let mut g = c.benchmark_group("assembly of the full vehicle");
    g.bench_function("check and assemble (condensed)", |b| {
        let p = FullVehicleParams::table4(0.2026, 0.1683);
        b.iter(|| black_box(&p).check().unwrap().assemble(MaxwellForm::Condensed).unwrap())
    });
    let sys = fv.assemble(MaxwellForm::Condensed).unwrap();
    let n = sys.dofs().len();
    let mut dm = ride_solver::Matrix::zeros(n, n);
    g.bench_function("D(ω) into a reused matrix", |b| {
        b.iter(|| {
            sys.dynamic_matrix_into(black_box(12.0), &mut dm);
            black_box(dm.data()[0])
        })
    });
    g.finish();
    let mut g = c.benchmark_group("pole-residue, seat bounce of the full vehicle");
    let sys = fv.assemble(MaxwellForm::Explicit).unwrap();
    let seat = sys.dof_index("seat_bounce").unwrap();
    g.bench_function("construction (eigen-decomposition, checks), once per design", |b| {
        b.iter(|| black_box(PoleResidue::new(black_box(&sys), seat).unwrap()))
    });
    let pr = PoleResidue::new(&sys, seat).unwrap().unwrap();
    let u = [C64::new(1.0, 0.0); 4];
    let mut w = 1.0;
    g.bench_function("one frequency, four road inputs", |b| {
        b.iter(|| {
            w = if w > 600.0 { 1.0 } else { w + 0.37 };
            black_box(pr.response(black_box(w), &u))
        })
    });
    // what `sweep --reduce peak` evaluates: the four wheels combined into one heave input
    let heave = pr.combine(&u);
    let one = [C64::new(1.0, 0.0)];
    g.bench_function("one frequency, heave (inputs combined)", |b| {
        b.iter(|| {
            w = if w > 600.0 { 1.0 } else { w + 0.37 };
            black_box(heave.response(black_box(w), &one))
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
