//! Property tests of the dense solver: residuals, agreement with an independent elimination,
//! singular detection, pseudo-inverse identities and least squares.
#![allow(clippy::needless_range_loop)] // the reference elimination reads best with indices
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use proptest::prelude::*;
use ride_solver::{
    Backend, C64, Matrix, SMALL_MAX, SolveError, SweepSolver, least_squares, pseudo_inverse, solve,
};

/// Independent reference: Gaussian elimination with partial pivoting written here, in plain
/// complex arithmetic, sharing no code with faer.
fn gauss(d: &Matrix<C64>, f: &Matrix<C64>) -> Matrix<C64> {
    let n = d.nrows();
    let m = f.ncols();
    let mut a: Vec<Vec<C64>> = (0..n)
        .map(|i| (0..n).map(|j| d[(i, j)]).chain((0..m).map(|j| f[(i, j)])).collect())
        .collect();
    for k in 0..n {
        let p = (k..n).max_by(|&x, &y| a[x][k].norm().total_cmp(&a[y][k].norm())).unwrap();
        a.swap(k, p);
        for i in k + 1..n {
            let l = a[i][k] / a[k][k];
            for j in k..n + m {
                let t = a[k][j];
                a[i][j] -= l * t;
            }
        }
    }
    let mut x = Matrix::zeros(n, m);
    for c in 0..m {
        for i in (0..n).rev() {
            let mut s = a[i][n + c];
            for j in i + 1..n {
                s -= a[i][j] * x[(j, c)];
            }
            x[(i, c)] = s / a[i][i];
        }
    }
    x
}

fn frob(m: &Matrix<C64>) -> f64 {
    m.data().iter().map(|z| z.norm_sqr()).sum::<f64>().sqrt()
}

/// A random complex matrix made diagonally dominant, so that it is well conditioned.
fn well_conditioned(n: usize) -> impl Strategy<Value = Matrix<C64>> {
    prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), n * n).prop_map(move |v| {
        let mut m = Matrix::from_rows(n, n, v.into_iter().map(|(a, b)| C64::new(a, b)).collect());
        for i in 0..n {
            m[(i, i)] += C64::new(2.0 * n as f64, 0.0);
        }
        m
    })
}

fn rhs(n: usize, k: usize) -> impl Strategy<Value = Matrix<C64>> {
    prop::collection::vec((-10.0..10.0f64, -10.0..10.0f64), n * k).prop_map(move |v| {
        Matrix::from_rows(n, k, v.into_iter().map(|(a, b)| C64::new(a, b)).collect())
    })
}

fn system() -> impl Strategy<Value = (Matrix<C64>, Matrix<C64>)> {
    (1usize..=12, 1usize..=3).prop_flat_map(|(n, k)| (well_conditioned(n), rhs(n, k)))
}

/// A well-conditioned system whose rows are shifted cyclically by `shift`, so that elimination
/// must pivot at every step when `shift` > 0 (the dominant entry of a row is off the diagonal).
fn pivoting_system() -> impl Strategy<Value = (Matrix<C64>, Matrix<C64>)> {
    (1usize..=SMALL_MAX, 1usize..=4, 0usize..SMALL_MAX).prop_flat_map(|(n, k, shift)| {
        (well_conditioned(n), rhs(n, k))
            .prop_map(move |(d, f)| (Matrix::from_fn(n, n, |i, j| d[((i + shift) % n, j)]), f))
    })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    #[test]
    fn the_small_system_path_agrees_with_faer((d, f) in pivoting_system()) {
        // issue 11: the fast path and faer to 1e-10 relative, on systems that need pivoting
        let (n, k) = (d.nrows(), f.ncols());
        let solve_on = |backend| {
            let mut x = Matrix::zeros(n, k);
            SweepSolver::with_backend(n, k, backend).solve_into(&d, &f, &mut x).map(|()| x)
        };
        let (x, y) = (solve_on(Backend::Auto).unwrap(), solve_on(Backend::Faer).unwrap());
        let diff: f64 = x.data().iter().zip(y.data()).map(|(a, b)| (a - b).norm_sqr()).sum::<f64>().sqrt();
        prop_assert!(diff <= 1e-10 * frob(&y), "diff {diff}");
    }

    #[test]
    fn residual_is_small_relative_to_norms((d, f) in system()) {
        let x = solve(&d, &f).unwrap();
        let n = d.nrows();
        let mut r = f.clone();
        for i in 0..n { for c in 0..f.ncols() {
            let dx: C64 = (0..n).map(|j| d[(i, j)] * x[(j, c)]).sum();
            r[(i, c)] = dx - f[(i, c)];
        }}
        // backward-stable LU: ‖DX − F‖ ≤ c·n·ε·‖D‖‖X‖; c = 64 is generous
        let bound = 64.0 * n as f64 * f64::EPSILON * frob(&d) * frob(&x);
        prop_assert!(frob(&r) <= bound, "residual {} > {}", frob(&r), bound);
    }

    #[test]
    fn agrees_with_independent_elimination((d, f) in system()) {
        let x = solve(&d, &f).unwrap();
        let y = gauss(&d, &f);
        let diff: f64 = x.data().iter().zip(y.data()).map(|(a, b)| (a - b).norm_sqr()).sum::<f64>().sqrt();
        // both are backward stable on a matrix with condition number < 10
        prop_assert!(diff <= 1e-12 * (1.0 + frob(&y)), "diff {diff}");
    }

    #[test]
    fn sweep_solver_reuse_matches_one_shot((d, f) in system(), shift in 0.0..5.0f64) {
        let n = d.nrows();
        let mut s = SweepSolver::new(n, f.ncols());
        let mut x = Matrix::zeros(n, f.ncols());
        // a first solve with a different matrix must leave no trace in the second
        let mut d2 = d.clone();
        for i in 0..n { d2[(i, i)] += C64::new(shift, 1.0); }
        s.solve_into(&d2, &f, &mut x).unwrap();
        s.solve_into(&d, &f, &mut x).unwrap();
        let y = gauss(&d, &f);
        let diff: f64 = x.data().iter().zip(y.data()).map(|(a, b)| (a - b).norm_sqr()).sum::<f64>().sqrt();
        prop_assert!(diff <= 1e-12 * (1.0 + frob(&y)));
    }

    #[test]
    fn rank_deficient_matrix_is_singular(n in 2usize..=10, seed in prop::collection::vec(-1.0..1.0f64, 200), perm in 0usize..10) {
        // D = U·V with U = [I; uᵀ] (n × n−1) and V = [I | v] (n−1 × n): rank n − 1 exactly, and
        // otherwise well conditioned (the leading block is I), so rounding leaves a last pivot of
        // a few ε. A cyclic row shift hides the zero pivot from the elimination order.
        let m = n - 1;
        let u = Matrix::from_fn(n, m, |i, j| if i < m { C64::new(if i == j { 1.0 } else { 0.0 }, 0.0) } else { C64::new(seed[j], seed[j + 20]) });
        let v = Matrix::from_fn(m, n, |i, j| if j < m { C64::new(if i == j { 1.0 } else { 0.0 }, 0.0) } else { C64::new(seed[i + 40], seed[i + 60]) });
        let d0 = Matrix::from_fn(n, n, |i, j| (0..m).map(|k| u[(i, k)] * v[(k, j)]).sum());
        let d = Matrix::from_fn(n, n, |i, j| d0[((i + perm) % n, j)]);
        let f = Matrix::from_fn(n, 1, |_, _| C64::new(1.0, 0.0));
        let singular = matches!(solve(&d, &f), Err(SolveError::Singular { .. }));
        prop_assert!(singular, "rank-deficient matrix was not flagged");
    }

    #[test]
    fn pseudo_inverse_penrose_identities(m in 1usize..=6, n in 1usize..=6, v in prop::collection::vec(-3.0..3.0f64, 36)) {
        let a = Matrix::from_fn(m, n, |i, j| v[i * 6 + j]);
        let p = pseudo_inverse(&a).unwrap();
        let apa = a.matmul(&p).matmul(&a);
        let pap = p.matmul(&a).matmul(&p);
        let tol = 1e-9 * (1.0 + a.max_abs()) * (1.0 + p.max_abs()).powi(2);
        for (x, y) in apa.data().iter().zip(a.data()) { prop_assert!((x - y).abs() <= tol); }
        for (x, y) in pap.data().iter().zip(p.data()) { prop_assert!((x - y).abs() <= tol); }
        let ap = a.matmul(&p);
        let pa = p.matmul(&a);
        for i in 0..m { for j in 0..m { prop_assert!((ap[(i, j)] - ap[(j, i)]).abs() <= tol); } }
        for i in 0..n { for j in 0..n { prop_assert!((pa[(i, j)] - pa[(j, i)]).abs() <= tol); } }
    }

    #[test]
    fn least_squares_recovers_exact_line(a0 in -5.0..5.0f64, a1 in -3.0..3.0f64, xs in prop::collection::btree_set(-100i32..100, 3..20)) {
        let xs: Vec<f64> = xs.into_iter().map(|x| x as f64 / 10.0).collect();
        let a = Matrix::from_fn(xs.len(), 2, |i, j| if j == 0 { 1.0 } else { xs[i] });
        let b: Vec<f64> = xs.iter().map(|x| a0 + a1 * x).collect();
        let ls = least_squares(&a, &b).unwrap();
        prop_assert!((ls.x[0] - a0).abs() <= 1e-12 * (1.0 + a0.abs()) * 10.0);
        prop_assert!((ls.x[1] - a1).abs() <= 1e-12 * (1.0 + a1.abs()) * 10.0);
    }
}

#[test]
fn non_finite_input_is_an_error_not_nan() {
    let mut d = Matrix::from_fn(3, 3, |i, j| C64::new(if i == j { 4.0 } else { 1.0 }, 0.0));
    let f = Matrix::from_fn(3, 1, |_, _| C64::new(1.0, 0.0));
    d[(1, 2)] = C64::new(f64::NAN, 0.0);
    assert_eq!(solve(&d, &f), Err(SolveError::NonFinite { what: "matrix", row: 1, col: 2 }));
}

#[test]
fn exactly_singular_matrix_is_an_error() {
    let d = Matrix::from_rows(
        2,
        2,
        vec![C64::new(1.0, 0.0), C64::new(2.0, 0.0), C64::new(2.0, 0.0), C64::new(4.0, 0.0)],
    );
    let f = Matrix::from_fn(2, 1, |_, _| C64::new(1.0, 0.0));
    assert!(matches!(solve(&d, &f), Err(SolveError::Singular { n: 2, .. })));
}

#[test]
fn pseudo_inverse_of_full_column_rank_is_left_inverse() {
    // closed form: for orthogonal columns A⁺ = diag(1/‖a_j‖²) Aᵀ
    let a = Matrix::from_rows(4, 2, vec![1.0, 1.0, 1.0, -1.0, 1.0, 1.0, 1.0, -1.0]);
    let p = pseudo_inverse(&a).unwrap();
    for j in 0..4 {
        assert!((p[(0, j)] - 0.25).abs() < 1e-15);
        assert!((p[(1, j)] - a[(j, 1)] / 4.0).abs() < 1e-15);
    }
}

#[test]
fn least_squares_rank_deficient_is_error() {
    let a = Matrix::from_rows(3, 2, vec![1.0, 2.0, 1.0, 2.0, 1.0, 2.0]);
    assert!(matches!(
        least_squares(&a, &[1.0, 2.0, 3.0]),
        Err(SolveError::RankDeficient { index: 1, .. })
    ));
}

#[test]
fn eigenvalues_of_companion_matrix() {
    // x² + 2ζω x + ω² with ω = 3, ζ = 0.1: λ = −ζω ± jω√(1−ζ²) (closed form)
    let (w, z) = (3.0, 0.1);
    let a = Matrix::from_rows(2, 2, vec![0.0, 1.0, -w * w, -2.0 * z * w]);
    let e = ride_solver::eigen(&a).unwrap();
    let mut v = e.values().to_vec();
    v.sort_by(|a, b| a.im.total_cmp(&b.im));
    let wd = w * (1.0 - z * z).sqrt();
    assert!((v[1] - C64::new(-z * w, wd)).norm() < 1e-12);
    assert!((v[0] - C64::new(-z * w, -wd)).norm() < 1e-12);
}

/// Wilkinson's matrix (1 on the diagonal, −1 below it, 1 in the last column) makes partial
/// pivoting grow by exactly 2^(n−1) (Wilkinson, 1961): at n = 22 that is 2.1e6, over
/// `GROWTH_MAX`, so the solve is refused; at n = 10 (growth 512) it is solved to 1e-12.
#[test]
fn pivot_growth_beyond_the_bound_is_refused() {
    let wilkinson = |n: usize| {
        Matrix::from_fn(n, n, |i, j| {
            let v = if i == j || j == n - 1 {
                1.0
            } else if i > j {
                -1.0
            } else {
                0.0
            };
            C64::new(v, 0.0)
        })
    };
    for (n, refused) in [(10, false), (22, true)] {
        let d = wilkinson(n);
        let f = Matrix::from_fn(n, 1, |i, _| C64::new(1.0 + i as f64, 0.0));
        let mut x = Matrix::zeros(n, 1);
        let r = SweepSolver::new(n, 1).solve_into(&d, &f, &mut x);
        match (r, refused) {
            (Err(SolveError::Inaccurate { residual, .. }), true) => {
                assert!((residual - 2f64.powi(n as i32 - 1)).abs() < 1e-6 * residual);
            }
            (Ok(()), false) => {
                for i in 0..n {
                    let di: C64 = (0..n).map(|j| d[(i, j)] * x[(j, 0)]).sum();
                    assert!((di - f[(i, 0)]).norm() < 1e-12 * (1.0 + i as f64));
                }
            }
            (other, _) => panic!("n = {n}: {other:?}"),
        }
    }
}

#[test]
fn eigenvalues_of_a_badly_scaled_matrix_are_accurate() {
    // A = D⁻¹·T·D with T = tridiag(1, [1, 2, 3], 1) and D = diag(1, 2⁻²⁰, 2⁻⁴⁰): entries from
    // 1e-12 to 1e12, eigenvalues those of T, 2 − √3, 2 and 2 + √3 (closed form: T's characteristic
    // polynomial is −(λ − 2)(λ² − 4λ + 1)). Unbalanced, the QR iteration's rounding is about
    // ε·‖A‖ ≈ 2e-4 absolute; `eigen` balances first and so sees T itself.
    let d = [1.0, 2f64.powi(-20), 2f64.powi(-40)];
    let t = [[1.0, 1.0, 0.0], [1.0, 2.0, 1.0], [0.0, 1.0, 3.0]];
    let a = Matrix::from_fn(3, 3, |i, j| t[i][j] * d[j] / d[i]);
    let e = ride_solver::eigen(&a).unwrap();
    let mut v = e.values().to_vec();
    v.sort_by(|a, b| a.re.total_cmp(&b.re));
    let r3 = 3f64.sqrt();
    for (got, want) in v.iter().zip([2.0 - r3, 2.0, 2.0 + r3]) {
        assert!((got - C64::new(want, 0.0)).norm() < 1e-14, "{got} vs {want}");
    }
}

#[test]
fn a_diagonal_inverse_is_exact_and_a_zero_on_it_is_singular() {
    // 1/4, 1/8 and 1/2 are exact in binary: the diagonal path must return them exactly
    let d = Matrix::from_fn(3, 3, |i, j| if i == j { [4.0, 8.0, 2.0][i] } else { 0.0 });
    let inv = ride_solver::inverse(&d).unwrap();
    assert_eq!(inv.data(), &[0.25, 0.0, 0.0, 0.0, 0.125, 0.0, 0.0, 0.0, 0.5]);
    // the same pivot tolerance as the LU: a diagonal entry of 1e-20 beside 1 is singular
    let s = Matrix::from_fn(2, 2, |i, j| if i == j { [1.0, 1e-20][i] } else { 0.0 });
    assert!(matches!(ride_solver::inverse(&s), Err(SolveError::Singular { .. })));
    let nan = Matrix::from_fn(2, 2, |i, j| if i == j { f64::NAN } else { 0.0 });
    assert!(matches!(ride_solver::inverse(&nan), Err(SolveError::NonFinite { .. })));
}
