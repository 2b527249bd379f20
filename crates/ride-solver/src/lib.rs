//! Dense linear algebra for `ride`, and the only crate of the workspace that names `faer`.
//!
//! Everything the models, the road decomposition and the perception fits need from linear algebra
//! goes through this crate, on plain row-major [`Matrix`] values, so that no faer type leaks into
//! the rest of the toolkit:
//!
//! | Task | Function | Method |
//! |---|---|---|
//! | D X = F, dense complex, one or several right-hand sides | [`solve`] | LU with partial pivoting |
//! | the same, for many frequencies, without allocation | [`SweepSolver`] | in-place LU, reused scratch |
//! | eigenvalues and eigenvectors of a real matrix | [`eigen`] | balanced; Hessenberg and Francis QR in-crate up to 32 states, faer's dense EVD beyond |
//! | A = V·Λ·V⁻¹ with V⁻¹, and V⁻¹·B for real B | [`diagonalize`] | [`eigen`]'s pairs in real form, a real LU |
//! | Σ_k (r_k + jω·s_k)/(jω − λ_k) at many ω, without allocation | [`PoleSum`] | SIMD chosen at run time (pulp) |
//! | ∫ Re[A·B̄·e^(jωθ)] dω over a band, A and B rational (an exact r.m.s.) | [`BandIntegrals`] | pole–residue closed form, E₁ |
//! | the same with exact derivatives along a parameter | [`Dual`] on [`Scalar`] | forward mode |
//! | Moore-Penrose pseudo-inverse of a real matrix | [`pseudo_inverse`] | thin SVD |
//! | least squares A x ≈ b | [`least_squares`] | Householder QR |
//! | e^A, and the first-order-hold integrals Φ, Γ₀, Γ₁ of any A (defective too) | [`expm`], [`hold_integrals`] | scaling and squaring, Padé 13; Van Loan's block exponential |
//!
//! faer's LU never fails: a singular matrix silently yields NaN. Every solve here checks the
//! input for non-finite values, the pivots of the factor against a size-scaled tolerance, and the
//! solution for finiteness, and returns [`SolveError`] instead.
//!
//! # Example
//! ```
//! use ride_solver::{C64, Matrix, solve};
//! // (k − ω²m + jωc) x = f for one degree of freedom
//! let (k, m, c, w) = (1.0e4, 1.0, 20.0, 50.0);
//! let d = Matrix::from_rows(1, 1, vec![C64::new(k - w * w * m, w * c)]);
//! let f = Matrix::from_rows(1, 1, vec![C64::new(k, 0.0)]);
//! let x = solve(&d, &f)?;
//! let expected = C64::new(k, 0.0) / C64::new(k - w * w * m, w * c);
//! assert!((x[(0, 0)] - expected).norm() < 1e-12);
//! # Ok::<(), ride_solver::SolveError>(())
//! ```
#![warn(rustdoc::broken_intra_doc_links)]

mod band;
mod diagonal;
mod dual;
mod e1;
mod expm;
mod matrix;
mod pole_sum;
mod small_eigen;
mod sweep;

pub use band::{BandIntegrals, PoleForm, PoleSet};
pub use diagonal::{Diagonal, diagonalize};
pub use dual::{Dual, Scalar};
pub use e1::exp_e1;
pub use expm::{HoldIntegrals, expm, hold_integrals};
pub use matrix::Matrix;
pub use pole_sum::{PoleSum, PoleSums};
pub use sweep::{Backend, SMALL_MAX, SweepSolver};

use faer::linalg::solvers::SolveLstsq;
use faer::{Mat, MatRef};

/// Complex double, the scalar of every frequency-domain quantity (`num_complex::Complex64`,
/// which is also `faer::c64`).
pub type C64 = num_complex::Complex64;

/// |z|, as `z.norm()`, without the cost of `hypot` where it is not needed: √(re² + im²) when
/// re² + im² is a normal number, and `hypot` (which cannot overflow or underflow) otherwise.
/// The two agree to within an ulp or two.
#[inline]
pub fn modulus(z: C64) -> f64 {
    let s = z.norm_sqr();
    if s.is_normal() { s.sqrt() } else { z.norm() }
}

/// What can go wrong in a dense solve or decomposition.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum SolveError {
    /// The matrix or the right-hand side holds NaN or an infinity.
    #[error("the {what} contains a non-finite value at ({row}, {col})")]
    NonFinite {
        /// `"matrix"` or `"right-hand side"`.
        what: &'static str,
        /// Row of the first offending entry.
        row: usize,
        /// Column of the first offending entry.
        col: usize,
    },
    /// The matrix is singular to working precision.
    #[error(
        "the {n}×{n} system is singular to working precision \
         (smallest pivot {min_pivot:.3e} against a tolerance of {tolerance:.3e})"
    )]
    Singular {
        /// Order of the system.
        n: usize,
        /// Smallest |U_ii| of the LU factor.
        min_pivot: f64,
        /// The tolerance it was compared against, 1024·n·ε·max|D_ij|.
        tolerance: f64,
    },
    /// A decomposition does not reproduce its matrix to the stated tolerance.
    #[error(
        "the {what} is inaccurate (relative residual {residual:.3e}, tolerance {tolerance:.0e})"
    )]
    Inaccurate {
        /// Which decomposition.
        what: &'static str,
        /// Its largest relative residual.
        residual: f64,
        /// The tolerance.
        tolerance: f64,
    },
    /// The matrix has no columns of full rank for a least-squares problem.
    #[error("the least-squares matrix is rank-deficient (|R_{index}{index}| = {value:.3e})")]
    RankDeficient {
        /// Index of the first negligible diagonal entry of R.
        index: usize,
        /// Its magnitude.
        value: f64,
    },
    /// An iterative decomposition (eigenvalues, SVD) did not converge.
    #[error("the {what} did not converge")]
    NoConvergence {
        /// Which decomposition.
        what: &'static str,
    },
    /// Dimensions of the operands do not agree.
    #[error("dimension mismatch: {0}")]
    Shape(String),
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, SolveError>;

/// Relative pivot tolerance factor: a pivot below `PIVOT_FACTOR·n·ε·max|D_ij|` (≈ 2e-12·max|D_ij| at n = 10) is singular: a
/// rank-deficient matrix rounded to floating point keeps pivots of a few hundred ε, while the
/// vehicle systems stay above 1e-6 of their largest entry even at resonance.
const PIVOT_FACTOR: f64 = 1024.0;

/// The largest pivot growth max|U_ij|/max|D_ij| a sweep solve accepts. LU with partial pivoting
/// has a backward error of about n·ε·growth·‖D‖, so this bounds every solve's relative residual
/// near 1e-9 at n = 14; the models' matrices grow by under 10.
pub const GROWTH_MAX: f64 = 1e6;

pub(crate) fn check_finite_c(what: &'static str, m: &Matrix<C64>) -> Result<()> {
    match m.data().iter().position(|z| !(z.re.is_finite() && z.im.is_finite())) {
        None => Ok(()),
        Some(p) => Err(SolveError::NonFinite { what, row: p / m.ncols(), col: p % m.ncols() }),
    }
}

/// The order of `a`, or [`SolveError::Shape`] naming `what` needs a square matrix.
pub(crate) fn square<T>(what: &str, a: &Matrix<T>) -> Result<usize> {
    if a.nrows() == a.ncols() {
        Ok(a.nrows())
    } else {
        Err(SolveError::Shape(format!(
            "{what} needs a square matrix, got {}×{}",
            a.nrows(),
            a.ncols()
        )))
    }
}

fn check_finite_r(what: &'static str, m: &Matrix<f64>) -> Result<()> {
    match m.data().iter().position(|z| !z.is_finite()) {
        None => Ok(()),
        Some(p) => Err(SolveError::NonFinite { what, row: p / m.ncols(), col: p % m.ncols() }),
    }
}

/// A number as a user types it, for messages and tables: the shortest round-trip form in
/// 1e-5 ≤ |v| < 1e15 (and 0), scientific beyond (`1e308`, not 309 digits).
pub fn display_number(v: f64) -> String {
    if v == 0.0 {
        // −0 (a stop out of contact, a product with a zero) is printed as the zero it is
        return "0".into();
    }
    if !v.is_finite() || (1e-5..1e15).contains(&v.abs()) {
        format!("{v}")
    } else {
        format!("{v:e}")
    }
}

/// Solves D X = F for a dense complex square D and one or several right-hand sides (the columns
/// of F).
///
/// This allocates; for a frequency sweep use [`SweepSolver`].
///
/// # Errors
/// [`SolveError::NonFinite`] for NaN or infinite input, [`SolveError::Singular`] when D is
/// singular to working precision, [`SolveError::Shape`] when the shapes disagree.
#[must_use = "the solution is returned, not written into the arguments"]
pub fn solve(d: &Matrix<C64>, f: &Matrix<C64>) -> Result<Matrix<C64>> {
    let mut s = SweepSolver::new(d.nrows(), f.ncols());
    let mut x = Matrix::zeros(d.nrows(), f.ncols());
    s.solve_into(d, f, &mut x)?;
    Ok(x)
}

/// Parlett–Reinsch balancing (LAPACK's `gebal` without permutations, radix 2): B = D⁻¹·A·D
/// with D = diag(d) such that each row of B and its column have comparable 1-norms off the
/// diagonal. Scaling by powers of two is exact, and B has A's eigenvalues.
fn balance(a: &Matrix<f64>) -> (Matrix<f64>, Vec<f64>) {
    let n = a.nrows();
    let mut b = a.clone();
    let mut d = vec![1.0_f64; n];
    // at most a few sweeps are ever needed; the bound only guards against cycling
    for _ in 0..64 {
        let mut done = true;
        let m = b.data_mut();
        for i in 0..n {
            // off-diagonal column and row 1-norms, summed in j order
            let (mut c, mut r) = (0.0_f64, 0.0_f64);
            for (j, row) in m.chunks_exact(n).enumerate() {
                if j != i {
                    c += row[i].abs();
                }
            }
            for (j, x) in m[i * n..(i + 1) * n].iter().enumerate() {
                if j != i {
                    r += x.abs();
                }
            }
            if c == 0.0 || r == 0.0 {
                continue;
            }
            let (mut f, mut cs, s) = (1.0_f64, c, c + r);
            // 2^±500 bounds the scale, as LAPACK bounds it by the safe minimum
            while cs < r / 2.0 && f < 1e150 {
                f *= 2.0;
                cs *= 4.0;
            }
            while cs > r * 2.0 && f > 1e-150 {
                f /= 2.0;
                cs /= 4.0;
            }
            if (cs + r) / f < 0.95 * s {
                done = false;
                d[i] *= f;
                for j in 0..n {
                    m[i * n + j] /= f;
                    m[j * n + i] *= f;
                }
            }
        }
        if done {
            break;
        }
    }
    (b, d)
}

fn to_faer(m: &Matrix<f64>) -> Mat<f64> {
    Mat::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

fn from_faer_r(m: MatRef<'_, f64>) -> Matrix<f64> {
    Matrix::from_fn(m.nrows(), m.ncols(), |i, j| m[(i, j)])
}

/// Eigenvalues and right eigenvectors of a real square matrix.
#[derive(Debug, Clone)]
pub struct Eigen {
    values: Vec<C64>,
    vectors: Matrix<C64>,
}

impl Eigen {
    /// The eigenvalues, in no particular order.
    pub fn values(&self) -> &[C64] {
        &self.values
    }
    /// The right eigenvectors: column `k` belongs to `values()[k]`.
    pub fn vectors(&self) -> &Matrix<C64> {
        &self.vectors
    }
}

/// The eigenpairs of the square, finite `a`, unchecked: balanced first, so that rows and columns
/// of very different scale (k/m next to 1 in a first-order form) do not set the rounding of the
/// small eigenvalues (B = D⁻¹·A·D with D a diagonal of powers of two, exact; A's eigenvectors are
/// D times B's), then by the in-crate QR (small_eigen.rs) up to its size, faer beyond or where it
/// does not converge.
fn eigenpairs(a: &Matrix<f64>) -> Result<(Vec<C64>, Matrix<C64>)> {
    let n = a.nrows();
    let (b, d) = balance(a);
    let small =
        (n <= small_eigen::SMALL_EIGEN_MAX).then(|| small_eigen::eigen(b.data(), n)).flatten();
    Ok(match small {
        Some((values, u)) => (values, Matrix::from_fn(n, n, |i, j| u[i * n + j] * d[i])),
        None => {
            let evd = to_faer(&b)
                .eigen()
                .map_err(|_| SolveError::NoConvergence { what: "eigen-decomposition" })?;
            let (u, s) = (evd.U(), evd.S());
            ((0..n).map(|k| s[k]).collect(), Matrix::from_fn(n, n, |i, j| u[(i, j)] * d[i]))
        }
    })
}

/// Eigen-decomposition A v = λ v of a general real square matrix.
///
/// # Errors
/// [`SolveError::NonFinite`] for NaN or infinite input, [`SolveError::NoConvergence`] when the
/// QR iteration fails.
pub fn eigen(a: &Matrix<f64>) -> Result<Eigen> {
    square("eigen", a)?;
    check_finite_r("matrix", a)?;
    let n = a.nrows();
    let (values, vectors) = eigenpairs(a)?;
    // every pair must satisfy A·v = λ·v to near working precision relative to ‖A‖·‖v‖
    let norm_a =
        (0..n).map(|i| (0..n).map(|j| a[(i, j)].abs()).sum::<f64>()).fold(0.0_f64, f64::max);
    let mut vnorm = vec![0.0_f64; n];
    for row in vectors.data().chunks_exact(n) {
        for (m, x) in vnorm.iter_mut().zip(row) {
            *m = m.max(modulus(*x));
        }
    }
    // residual[k] = max_i |(A·V)_ik − λ_k·V_ik|, A·V formed row by row over contiguous rows of V
    let mut residual = vec![0.0_f64; n];
    let mut av = vec![C64::new(0.0, 0.0); n];
    for (i, v_row) in vectors.data().chunks_exact(n).enumerate() {
        av.fill(C64::new(0.0, 0.0));
        for (j, v_j) in vectors.data().chunks_exact(n).enumerate() {
            let aij = a[(i, j)];
            for (acc, x) in av.iter_mut().zip(v_j) {
                *acc += x * aij;
            }
        }
        for k in 0..n {
            residual[k] = residual[k].max(modulus(av[k] - values[k] * v_row[k]));
        }
    }
    let worst = (0..n)
        .map(|k| residual[k] / (norm_a * vnorm[k]).max(f64::MIN_POSITIVE))
        .fold(0.0_f64, |w, r| if r.is_nan() { f64::NAN } else { w.max(r) });
    if worst.is_nan() || worst > EIGEN_RESIDUAL_TOL {
        return Err(SolveError::Inaccurate {
            what: "eigen-decomposition",
            residual: worst,
            tolerance: EIGEN_RESIDUAL_TOL,
        });
    }
    Ok(Eigen { values, vectors })
}

/// The largest relative residual ‖A·v − λ·v‖/(‖A‖·‖v‖) an eigenpair may have: far above the
/// 1e-15 a well-scaled 30-state model gives, far below what a result would need to be wrong.
pub const EIGEN_RESIDUAL_TOL: f64 = 1e-9;

/// Moore-Penrose pseudo-inverse of a real matrix, by thin SVD.
///
/// Singular values below `max(m, n)·ε·σ_max` are treated as zero, as in LAPACK's and numpy's
/// `pinv`.
///
/// # Errors
/// [`SolveError::NonFinite`] for NaN or infinite input, [`SolveError::NoConvergence`] if the SVD
/// fails.
pub fn pseudo_inverse(a: &Matrix<f64>) -> Result<Matrix<f64>> {
    check_finite_r("matrix", a)?;
    let (m, n) = (a.nrows(), a.ncols());
    let svd = to_faer(a).thin_svd().map_err(|_| SolveError::NoConvergence { what: "SVD" })?;
    let (u, s, v) = (svd.U(), svd.S(), svd.V());
    let k = m.min(n);
    let smax = (0..k).map(|i| s[i]).fold(0.0_f64, f64::max);
    let tol = (m.max(n) as f64) * f64::EPSILON * smax;
    // A⁺ = V Σ⁺ Uᵀ
    let mut out = Matrix::zeros(n, m);
    for r in 0..k {
        let sr = s[r];
        if sr <= tol {
            continue;
        }
        for i in 0..n {
            for j in 0..m {
                out[(i, j)] += v[(i, r)] * u[(j, r)] / sr;
            }
        }
    }
    Ok(out)
}

/// The solution of a full-rank least-squares problem and the pieces needed for its statistics.
#[derive(Debug, Clone)]
pub struct LeastSquares {
    /// The minimiser x of ‖A x − b‖₂.
    pub x: Vec<f64>,
    /// The upper-triangular factor R (n × n) of A = Q R; (AᵀA)⁻¹ = R⁻¹R⁻ᵀ without forming AᵀA.
    pub r: Matrix<f64>,
    /// The residual sum of squares ‖A x − b‖₂².
    pub rss: f64,
}

impl LeastSquares {
    /// (AᵀA)⁻¹, the unscaled covariance of x, computed from R by triangular inversion.
    pub fn unscaled_covariance(&self) -> Matrix<f64> {
        let n = self.r.nrows();
        // R⁻¹ by back substitution, column by column.
        let mut rinv = Matrix::zeros(n, n);
        for col in 0..n {
            for i in (0..n).rev() {
                let rhs = if i == col { 1.0 } else { 0.0 };
                let mut s = rhs;
                for k in i + 1..n {
                    s -= self.r[(i, k)] * rinv[(k, col)];
                }
                rinv[(i, col)] = s / self.r[(i, i)];
            }
        }
        Matrix::from_fn(n, n, |i, j| (0..n).map(|k| rinv[(i, k)] * rinv[(j, k)]).sum())
    }
}

/// Solves min ‖A x − b‖₂ for a real m × n matrix A with m ≥ n and full column rank, by
/// Householder QR (never by forming AᵀA).
///
/// # Errors
/// [`SolveError::Shape`] when m < n or b has the wrong length, [`SolveError::NonFinite`],
/// [`SolveError::RankDeficient`] when a diagonal entry of R is negligible against the largest
/// (relative tolerance m·ε·16).
pub fn least_squares(a: &Matrix<f64>, b: &[f64]) -> Result<LeastSquares> {
    let (m, n) = (a.nrows(), a.ncols());
    if m < n || b.len() != m {
        return Err(SolveError::Shape(format!(
            "least squares needs m ≥ n and b of length m, got A {m}×{n} and b of length {}",
            b.len()
        )));
    }
    check_finite_r("matrix", a)?;
    if let Some(p) = b.iter().position(|v| !v.is_finite()) {
        return Err(SolveError::NonFinite { what: "right-hand side", row: p, col: 0 });
    }
    let fa = to_faer(a);
    let qr = fa.qr();
    let r_full = qr.thin_R();
    let r = from_faer_r(r_full);
    let rmax = (0..n).map(|i| r[(i, i)].abs()).fold(0.0_f64, f64::max);
    let tol = PIVOT_FACTOR * (m as f64) * f64::EPSILON * rmax;
    for i in 0..n {
        if r[(i, i)].abs() <= tol || !r[(i, i)].is_finite() {
            return Err(SolveError::RankDeficient { index: i, value: r[(i, i)].abs() });
        }
    }
    let rhs = Mat::from_fn(m, 1, |i, _| b[i]);
    let sol = qr.solve_lstsq(&rhs);
    let x: Vec<f64> = (0..n).map(|i| sol[(i, 0)]).collect();
    let rss = (0..m)
        .map(|i| {
            let e = (0..n).map(|j| a[(i, j)] * x[j]).sum::<f64>() - b[i];
            e * e
        })
        .sum();
    Ok(LeastSquares { x, r, rss })
}

/// Inverse of a real square matrix, through the checked complex LU; a diagonal matrix (a lumped
/// mass matrix) is inverted entry by entry, with the LU's pivot check on its diagonal.
///
/// # Errors
/// As [`solve`]: non-finite input or a singular matrix.
pub fn inverse(a: &Matrix<f64>) -> Result<Matrix<f64>> {
    let n = square("inverse", a)?;
    if (0..n).all(|i| (0..n).all(|j| i == j || a[(i, j)] == 0.0)) {
        check_finite_r("matrix", a)?;
        // the LU of a diagonal matrix pivots on its diagonal: the same tolerance as `solve`
        let dmax = (0..n).map(|i| a[(i, i)].abs()).fold(0.0_f64, f64::max);
        let tolerance = PIVOT_FACTOR * (n as f64) * f64::EPSILON * dmax;
        let min_pivot = (0..n).map(|i| a[(i, i)].abs()).fold(f64::INFINITY, f64::min);
        if n > 0 && min_pivot <= tolerance {
            return Err(SolveError::Singular { n, min_pivot, tolerance });
        }
        return Ok(Matrix::from_fn(n, n, |i, j| if i == j { 1.0 / a[(i, i)] } else { 0.0 }));
    }
    let d = Matrix::from_fn(n, n, |i, j| C64::new(a[(i, j)], 0.0));
    let eye = Matrix::from_fn(n, n, |i, j| C64::new(if i == j { 1.0 } else { 0.0 }, 0.0));
    let x = solve(&d, &eye)?;
    Ok(Matrix::from_fn(n, n, |i, j| x[(i, j)].re))
}
