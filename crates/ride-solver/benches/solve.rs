//! Times one dense complex solve at the sizes of the quarter car (n = 3), the full vehicle (n = 10,
//! condensed Maxwell form) and the full vehicle with its four top-mount nodes explicit (n = 14),
//! through the allocation-free sweep path and through faer's convenience API; and the SIMD pole
//! sum of the full vehicle's size (24 poles) at one frequency.
#![allow(missing_docs)] // criterion_group! generates an undocumented `benches` fn
#![allow(clippy::unwrap_used, clippy::expect_used)] // a bench of fixed, valid inputs

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use ride_solver::{Backend, C64, Matrix, SweepSolver};
use std::hint::black_box;

/// faer's one-shot convenience LU, allocating per call and unchecked: the reference the checked,
/// allocation-free path is timed against. It lives here, not in the library, so that no unchecked
/// solve is public API.
fn faer_convenience(d: &Matrix<C64>, f: &Matrix<C64>) -> faer::Mat<C64> {
    use faer::linalg::solvers::Solve;
    let fd = faer::Mat::from_fn(d.nrows(), d.ncols(), |i, j| d[(i, j)]);
    let ff = faer::Mat::from_fn(f.nrows(), f.ncols(), |i, j| f[(i, j)]);
    fd.partial_piv_lu().solve(&ff)
}

/// Deterministic, well-conditioned test matrix (no RNG needed: a fixed LCG).
fn system(n: usize) -> (Matrix<C64>, Matrix<C64>) {
    let mut s: u64 = 0x5EED;
    let mut next = || {
        s = s.wrapping_mul(6364136223846793005).wrapping_add(1442695040888963407);
        ((s >> 11) as f64 / (1u64 << 53) as f64) - 0.5
    };
    let mut d = Matrix::from_fn(n, n, |_, _| C64::new(next(), next()));
    for i in 0..n {
        d[(i, i)] += C64::new(n as f64, 0.0);
    }
    let f = Matrix::from_fn(n, 1, |_, _| C64::new(next(), next()));
    (d, f)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("dense complex solve");
    for n in [3usize, 4, 6, 8, 10, 14] {
        let (d, f) = system(n);
        let mut x = Matrix::zeros(n, 1);
        for (name, backend) in
            [("sweep solver", Backend::Auto), ("sweep solver, faer", Backend::Faer)]
        {
            let mut solver = SweepSolver::with_backend(n, 1, backend);
            g.bench_with_input(BenchmarkId::new(name, n), &n, |b, _| {
                b.iter(|| solver.solve_into(black_box(&d), black_box(&f), &mut x).unwrap())
            });
        }
        g.bench_with_input(BenchmarkId::new("faer convenience", n), &n, |b, _| {
            b.iter(|| faer_convenience(black_box(&d), black_box(&f)))
        });
    }
    g.finish();
    let poles: Vec<C64> = (0..24).map(|k| C64::new(-1.0 - k as f64, 3.0 * k as f64)).collect();
    let sum = ride_solver::PoleSum::new(&poles, &poles, &poles);
    let mut w = 1.0;
    c.bench_function("pole sum, 24 poles, one frequency", |b| {
        b.iter(|| {
            w = if w > 600.0 { 1.0 } else { w + 0.37 };
            sum.eval(black_box(w))
        })
    });
}

criterion_group!(benches, bench);
criterion_main!(benches);
