//! The matrix exponential e^A of a real square matrix by scaling and squaring with the degree-13
//! Padé approximant (N. J. Higham, "The scaling and squaring method for the matrix exponential
//! revisited", SIAM J. Matrix Anal. Appl. 26(4), 2005, Algorithm 2.3 with m = 13 alone), and
//! the exact first-order-hold integrals of a linear system through one exponential of a block
//! matrix (C. F. Van Loan, "Computing integrals involving the matrix exponential", IEEE Trans.
//! Autom. Control 23(3), 1978). Neither needs A to be diagonalisable: a defective A (a Jordan
//! block) is as good as any.

use crate::{Matrix, Result, SolveError, check_finite_r, inverse};

/// b₀ … b₁₃ of the [13/13] Padé approximant of eˣ (Higham 2005, eq. 2.2 with m = 13).
const PADE13: [f64; 14] = [
    64_764_752_532_480_000.0,
    32_382_376_266_240_000.0,
    7_771_770_303_897_600.0,
    1_187_353_796_428_800.0,
    129_060_195_264_000.0,
    10_559_470_521_600.0,
    670_442_572_800.0,
    33_522_128_640.0,
    1_323_241_920.0,
    40_840_800.0,
    960_960.0,
    16_380.0,
    182.0,
    1.0,
];

/// θ₁₃: the largest ‖A‖₁ for which the [13/13] approximant is accurate to the unit roundoff
/// (Higham 2005, Table 2.3).
const THETA13: f64 = 5.371_920_351_148_152;

fn eye(n: usize) -> Matrix<f64> {
    Matrix::from_fn(n, n, |i, j| if i == j { 1.0 } else { 0.0 })
}

/// Σ cᵢ·Mᵢ of equally sized matrices.
fn combine(terms: &[(f64, &Matrix<f64>)]) -> Matrix<f64> {
    let (n, m) = (terms[0].1.nrows(), terms[0].1.ncols());
    Matrix::from_fn(n, m, |i, j| terms.iter().map(|(c, a)| c * a[(i, j)]).sum())
}

/// The 1-norm (largest column sum of |aᵢⱼ|).
fn norm1(a: &Matrix<f64>) -> f64 {
    (0..a.ncols()).map(|j| (0..a.nrows()).map(|i| a[(i, j)].abs()).sum()).fold(0.0, f64::max)
}

/// e^A of a real square matrix.
///
/// # Errors
/// [`SolveError::Shape`] for a matrix that is not square, [`SolveError::NonFinite`] for a
/// non-finite entry, and [`inverse`]'s errors if the Padé denominator is singular (it is not for
/// a finite A after scaling, so this is a guard).
pub fn expm(a: &Matrix<f64>) -> Result<Matrix<f64>> {
    let n = crate::square("expm", a)?;
    check_finite_r("matrix", a)?;
    if n == 0 {
        return Ok(Matrix::zeros(0, 0));
    }
    let norm = norm1(a);
    // s squarings bring ‖A/2^s‖₁ to at most θ₁₃
    let s = if norm > THETA13 { (norm / THETA13).log2().ceil() as i32 } else { 0 };
    let scale = 0.5_f64.powi(s);
    let a = Matrix::from_fn(n, n, |i, j| a[(i, j)] * scale);
    let b = PADE13;
    let id = eye(n);
    let a2 = a.matmul(&a);
    let a4 = a2.matmul(&a2);
    let a6 = a4.matmul(&a2);
    let u_inner = a6.matmul(&combine(&[(b[13], &a6), (b[11], &a4), (b[9], &a2)]));
    let u_inner = combine(&[(1.0, &u_inner), (b[7], &a6), (b[5], &a4), (b[3], &a2), (b[1], &id)]);
    let u = a.matmul(&u_inner);
    let v = a6.matmul(&combine(&[(b[12], &a6), (b[10], &a4), (b[8], &a2)]));
    let v = combine(&[(1.0, &v), (b[6], &a6), (b[4], &a4), (b[2], &a2), (b[0], &id)]);
    // r₁₃(A) = (V − U)⁻¹ (V + U)
    let mut r =
        inverse(&combine(&[(1.0, &v), (-1.0, &u)]))?.matmul(&combine(&[(1.0, &v), (1.0, &u)]));
    for _ in 0..s {
        r = r.matmul(&r);
    }
    Ok(r)
}

/// The exact discretisation of ẋ = A·x + u(t) over a step h with u linear in the step:
/// Φ = e^{Ah}, Γ₀ = ∫₀ʰ e^{Aσ} dσ and Γ₁ = (1/h)·∫₀ʰ e^{Aσ}(h − σ) dσ, so that
/// x(h) = Φ·x(0) + Γ₀·u(0) + Γ₁·(u(h) − u(0)).
#[derive(Debug, Clone)]
pub struct HoldIntegrals {
    /// Φ = e^{Ah}.
    pub phi: Matrix<f64>,
    /// Γ₀ = ∫₀ʰ e^{Aσ} dσ.
    pub gamma0: Matrix<f64>,
    /// Γ₁ = (1/h)·∫₀ʰ e^{Aσ}(h − σ) dσ.
    pub gamma1: Matrix<f64>,
}

/// Φ, Γ₀ and Γ₁ of `a` over the step `h` (s) from one exponential of the 3n × 3n block matrix
/// [[A, I, 0], [0, 0, I], [0, 0, 0]]·h, whose first block row is [Φ, Γ₀, h·Γ₁] (Van Loan 1978).
///
/// # Errors
/// [`SolveError::Shape`] for a non-square A or a step that is not finite and positive, and
/// [`expm`]'s errors.
pub fn hold_integrals(a: &Matrix<f64>, h: f64) -> Result<HoldIntegrals> {
    let n = a.nrows();
    if n != a.ncols() || !(h.is_finite() && h > 0.0) {
        return Err(SolveError::Shape(format!(
            "hold integrals need a square matrix and a step h > 0, got {n}×{} and h = {h}",
            a.ncols()
        )));
    }
    let m = Matrix::from_fn(3 * n, 3 * n, |i, j| {
        let (bi, bj, ii, jj) = (i / n, j / n, i % n, j % n);
        match (bi, bj) {
            (0, 0) => a[(ii, jj)] * h,
            (0, 1) | (1, 2) if ii == jj => h,
            _ => 0.0,
        }
    });
    let e = expm(&m)?;
    let block = |bj: usize, f: f64| Matrix::from_fn(n, n, |i, j| e[(i, bj * n + j)] * f);
    Ok(HoldIntegrals { phi: block(0, 1.0), gamma0: block(1, 1.0), gamma1: block(2, 1.0 / h) })
}

#[cfg(test)]
mod tests {
    #![allow(clippy::unwrap_used)]
    use super::*;

    fn close(a: &Matrix<f64>, b: &Matrix<f64>, tol: f64) -> bool {
        let scale = b.max_abs().max(1.0);
        (0..a.nrows()).all(|i| (0..a.ncols()).all(|j| (a[(i, j)] - b[(i, j)]).abs() <= tol * scale))
    }

    #[test]
    fn a_rotation_generator_gives_cos_and_sin() {
        // e^{[[0, w], [−w, 0]]·t} = [[cos wt, sin wt], [−sin wt, cos wt]], here with ‖A‖₁ = 40,
        // so that three squarings are taken
        let w = 40.0_f64;
        let a = Matrix::from_fn(2, 2, |i, j| match (i, j) {
            (0, 1) => w,
            (1, 0) => -w,
            _ => 0.0,
        });
        let (c, s) = (w.cos(), w.sin());
        let want = Matrix::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) | (1, 1) => c,
            (0, 1) => s,
            _ => -s,
        });
        assert!(close(&expm(&a).unwrap(), &want, 1e-12));
    }

    #[test]
    fn a_jordan_block_has_its_closed_form() {
        // defective A = [[λ, 1], [0, λ]]: e^{Ah} = e^{λh}·[[1, h], [0, 1]], and the hold
        // integrals by hand: Γ₀ = [[g, (e^{λh}(λh − 1) + 1)/λ²], [0, g]], g = (e^{λh} − 1)/λ
        let (l, h) = (-3.0_f64, 0.2_f64);
        let a = Matrix::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) | (1, 1) => l,
            (0, 1) => 1.0,
            _ => 0.0,
        });
        let e = (l * h).exp();
        let hi = hold_integrals(&a, h).unwrap();
        let phi = Matrix::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) | (1, 1) => e,
            (0, 1) => h * e,
            _ => 0.0,
        });
        assert!(close(&hi.phi, &phi, 1e-14));
        let g = (e - 1.0) / l;
        let g01 = (e * (l * h - 1.0) + 1.0) / (l * l);
        let g0 = Matrix::from_fn(2, 2, |i, j| match (i, j) {
            (0, 0) | (1, 1) => g,
            (0, 1) => g01,
            _ => 0.0,
        });
        assert!(close(&hi.gamma0, &g0, 1e-14));
        // the scalar Γ₁ on the diagonal: (e^{λh} − 1 − λh)/(λ²h)
        let g1 = (e - 1.0 - l * h) / (l * l * h);
        assert!((hi.gamma1[(0, 0)] - g1).abs() <= 1e-14 && hi.gamma1[(1, 0)] == 0.0);
    }

    #[test]
    fn the_exponential_of_a_sum_of_commuting_matrices_is_the_product() {
        // A and 2A commute: e^{3A} = e^{A}·e^{2A}, on a full 4 × 4 matrix
        let a = Matrix::from_fn(4, 4, |i, j| ((i * 4 + j) as f64 * 0.7).sin());
        let two = Matrix::from_fn(4, 4, |i, j| 2.0 * a[(i, j)]);
        let three = Matrix::from_fn(4, 4, |i, j| 3.0 * a[(i, j)]);
        let product = expm(&a).unwrap().matmul(&expm(&two).unwrap());
        assert!(close(&expm(&three).unwrap(), &product, 1e-12));
    }

    #[test]
    fn bad_input_is_an_error() {
        assert!(expm(&Matrix::zeros(2, 3)).is_err());
        let nan = Matrix::from_fn(2, 2, |i, j| if i == j { f64::NAN } else { 0.0 });
        assert!(expm(&nan).is_err());
        assert!(hold_integrals(&Matrix::zeros(2, 2), 0.0).is_err());
        assert_eq!(expm(&Matrix::zeros(0, 0)).unwrap().nrows(), 0);
    }
}
