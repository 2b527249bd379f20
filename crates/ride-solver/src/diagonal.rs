//! A = V·Λ·V⁻¹ of a real matrix with the inverse of its eigenvectors, in real arithmetic: what
//! the pole–residue forms of the models need, V⁻¹ and V⁻¹·B for a real B.
//!
//! A real matrix's complex eigenvalues come in conjugate pairs λ, λ̄ with conjugate eigenvectors
//! v = a + jb and v̄. With V_r the real matrix whose columns are a and b for each pair (and v for
//! a real eigenvalue), V = V_r·T with T block-diagonal, [[1, 1], [j, −j]] on each pair, so
//!
//! ```text
//! V⁻¹ = T⁻¹·V_r⁻¹,   T⁻¹ = ½·[[1, −j], [1, j]] on each pair,
//! ```
//!
//! which costs one real LU instead of a complex one, gives V⁻¹·B = T⁻¹·(V_r⁻¹·B) in real
//! arithmetic, and makes a pair's eigenvectors and rows of V⁻¹ exact conjugates, as the
//! residues built on them then are. The decomposition is checked as a whole: by how well
//! V_r·Λ_r·V_r⁻¹ reproduces A (Λ_r has the block [[σ, ω], [−ω, σ]] for σ ± jω, since
//! A·[a b] = [a b]·[[σ, ω], [−ω, σ]]), and by the eigenvectors' condition number.

use crate::{
    C64, EIGEN_RESIDUAL_TOL, Matrix, Result, SolveError, check_finite_r, eigenpairs, modulus,
    to_faer,
};
use faer::prelude::*;

/// How far apart, relative to |λ|, two eigenvalues may be and still be taken as a conjugate
/// pair: faer's decomposition (beyond the in-crate QR's size) gives pairs conjugate only to
/// rounding, the in-crate one exactly.
const PAIR_TOL: f64 = 1e-8;

/// A real matrix's eigenvalues Λ, eigenvectors V and V⁻¹ ([`diagonalize`]).
#[derive(Debug, Clone)]
pub struct Diagonal {
    values: Vec<C64>,
    vectors: Matrix<C64>,
    inverse: Matrix<C64>,
    /// V_r⁻¹ (module docs).
    real_inverse: Matrix<f64>,
    /// The column of each eigenvalue's conjugate: its own for a real eigenvalue.
    partner: Vec<usize>,
    reconstruction: f64,
    condition: f64,
}

impl Diagonal {
    /// The eigenvalues, each complex one next to or after its conjugate, 1/unit of A.
    pub fn values(&self) -> &[C64] {
        &self.values
    }

    /// V: column k belongs to `values()[k]`; a conjugate pair's columns are exact conjugates.
    pub fn vectors(&self) -> &Matrix<C64> {
        &self.vectors
    }

    /// V⁻¹.
    pub fn inverse(&self) -> &Matrix<C64> {
        &self.inverse
    }

    /// V⁻¹·B for a real B with A's number of rows, in real arithmetic (module docs).
    ///
    /// # Errors
    /// [`SolveError::Shape`] when B has not A's number of rows.
    pub fn inverse_times(&self, b: &Matrix<f64>) -> Result<Matrix<C64>> {
        let n = self.values.len();
        if b.nrows() != n {
            return Err(SolveError::Shape(format!(
                "V⁻¹·B needs B with {n} rows, got {}×{}",
                b.nrows(),
                b.ncols()
            )));
        }
        let x = self.real_inverse.matmul(b);
        let m = b.ncols();
        let mut out = Matrix::zeros(n, m);
        for (k, &l) in self.partner.iter().enumerate() {
            for j in 0..m {
                out[(k, j)] = row_of_pair(k, l, x[(k, j)], x[(l, j)]);
            }
        }
        Ok(out)
    }

    /// The eigenvalues, V and V⁻¹, moved out.
    pub fn into_parts(self) -> (Vec<C64>, Matrix<C64>, Matrix<C64>) {
        (self.values, self.vectors, self.inverse)
    }

    /// max_ij |(V·Λ·V⁻¹ − A)_ij| / ‖A‖₁: how well the decomposition reproduces A, at most
    /// [`EIGEN_RESIDUAL_TOL`].
    pub fn reconstruction(&self) -> f64 {
        self.reconstruction
    }

    /// The eigenvectors' condition number ‖V‖₁·‖V⁻¹‖₁ (the columns of V have unit 2-norm
    /// before A's balancing is undone), NaN or infinite when V is singular.
    pub fn condition(&self) -> f64 {
        self.condition
    }
}

/// The eigen-decomposition of the real square `a` with the inverse of its eigenvectors (module
/// docs), which reproduces A to [`EIGEN_RESIDUAL_TOL`]; the caller judges
/// [`Diagonal::reconstruction`] and [`Diagonal::condition`] against what its use needs.
///
/// # Errors
/// [`SolveError::Shape`] for a matrix that is not square, [`SolveError::NonFinite`] for NaN or
/// infinite entries, [`SolveError::NoConvergence`] when the QR iteration fails, and
/// [`SolveError::Inaccurate`] when a complex eigenvalue has no conjugate among the others or
/// V·Λ·V⁻¹ does not reproduce A to [`EIGEN_RESIDUAL_TOL`] relative (a defective A, whose
/// eigenvectors are singular).
pub fn diagonalize(a: &Matrix<f64>) -> Result<Diagonal> {
    let n = crate::square("diagonalize", a)?;
    check_finite_r("matrix", a)?;
    let (mut values, v) = eigenpairs(a)?;
    let (partner, vr) = real_vectors(&mut values, &v)?;
    let real_inverse = {
        let inv = to_faer(&vr).partial_piv_lu().solve(Mat::<f64>::identity(n, n));
        Matrix::from_fn(n, n, |i, j| inv[(i, j)])
    };
    let w = &real_inverse;
    let mut vectors = Matrix::zeros(n, n);
    let mut inverse = Matrix::zeros(n, n);
    for (k, &l) in partner.iter().enumerate() {
        for i in 0..n {
            vectors[(i, k)] = column_of_pair(k, l, vr[(i, k)], vr[(i, l)]);
            inverse[(k, i)] = row_of_pair(k, l, w[(k, i)], w[(l, i)]);
        }
    }
    let reconstruction = reconstruction(a, &values, &partner, &vr, w);
    // as `eigen` bounds its residual; the caller may ask for less
    if reconstruction.is_nan() || reconstruction > EIGEN_RESIDUAL_TOL {
        return Err(SolveError::Inaccurate {
            what: "eigen-decomposition (V·Λ·V⁻¹)",
            residual: reconstruction,
            tolerance: EIGEN_RESIDUAL_TOL,
        });
    }
    let condition = norm1(&vectors) * norm1(&inverse);
    Ok(Diagonal { values, vectors, inverse, real_inverse, partner, reconstruction, condition })
}

/// Entry k of V = V_r·T from entries k and l (its partner) of a row of V_r: v_k for a real
/// eigenvalue, a + jb for a pair's first column (a in column k, b in l), a − jb for its second.
fn column_of_pair(k: usize, l: usize, vk: f64, vl: f64) -> C64 {
    match l.cmp(&k) {
        std::cmp::Ordering::Equal => C64::new(vk, 0.0),
        std::cmp::Ordering::Greater => C64::new(vk, vl),
        std::cmp::Ordering::Less => C64::new(vl, -vk),
    }
}

/// Row k of T⁻¹·X from rows k and l (its partner) of a real X: X_k for a real eigenvalue,
/// ½(X_k − j·X_l) for a pair's first row and ½(X_l + j·X_k) for its second (module docs).
fn row_of_pair(k: usize, l: usize, xk: f64, xl: f64) -> C64 {
    match l.cmp(&k) {
        std::cmp::Ordering::Equal => C64::new(xk, 0.0),
        std::cmp::Ordering::Greater => 0.5 * C64::new(xk, -xl),
        std::cmp::Ordering::Less => 0.5 * C64::new(xl, xk),
    }
}

/// Pairs each complex eigenvalue with its conjugate (making the pair exact: the second's value
/// and vector are set to the first's conjugates) and returns the partners and V_r: a pair's
/// first column holds Re v, its second Im v; a real eigenvalue's column, its vector turned real.
fn real_vectors(values: &mut [C64], v: &Matrix<C64>) -> Result<(Vec<usize>, Matrix<f64>)> {
    let n = values.len();
    let mut partner = vec![usize::MAX; n];
    let mut vr = Matrix::zeros(n, n);
    for k in 0..n {
        if partner[k] != usize::MAX {
            continue;
        }
        let lam = values[k];
        if lam.im == 0.0 {
            // a real eigenvalue's vector is real up to a phase: the one of its largest entry
            let big = (0..n)
                .map(|i| v[(i, k)])
                .fold(C64::new(0.0, 0.0), |m, x| if modulus(x) > modulus(m) { x } else { m });
            let phase = if big.im == 0.0 {
                C64::new(big.re.signum(), 0.0)
            } else {
                big.conj() / modulus(big)
            };
            for i in 0..n {
                vr[(i, k)] = (v[(i, k)] * phase).re;
            }
            partner[k] = k;
            continue;
        }
        let (l, gap) = (k + 1..n)
            .filter(|&l| partner[l] == usize::MAX)
            .map(|l| (l, modulus(values[l] - lam.conj())))
            .fold((usize::MAX, f64::INFINITY), |b, c| if c.1 < b.1 { c } else { b });
        if l == usize::MAX || gap.is_nan() || gap > PAIR_TOL * modulus(lam) {
            return Err(SolveError::Inaccurate {
                what: "pairing of complex eigenvalues",
                residual: gap / modulus(lam),
                tolerance: PAIR_TOL,
            });
        }
        values[l] = lam.conj();
        for i in 0..n {
            (vr[(i, k)], vr[(i, l)]) = (v[(i, k)].re, v[(i, k)].im);
        }
        (partner[k], partner[l]) = (l, k);
    }
    Ok((partner, vr))
}

/// max_ij |(V_r·Λ_r·V_r⁻¹ − A)_ij| / ‖A‖₁ (module docs), NaN if any entry is not finite.
fn reconstruction(
    a: &Matrix<f64>,
    values: &[C64],
    partner: &[usize],
    vr: &Matrix<f64>,
    w: &Matrix<f64>,
) -> f64 {
    let n = values.len();
    // R = V_r·Λ_r, column by column
    let mut r = Matrix::zeros(n, n);
    for (k, &l) in partner.iter().enumerate() {
        let (sigma, omega) = (values[k].re, values[k].im);
        for i in 0..n {
            r[(i, k)] = match l.cmp(&k) {
                std::cmp::Ordering::Equal => sigma * vr[(i, k)],
                std::cmp::Ordering::Greater => sigma * vr[(i, k)] - omega * vr[(i, l)],
                // the pair's second column: ω·a + σ·b with σ + jω the first's value
                std::cmp::Ordering::Less => {
                    let (s, o) = (values[l].re, values[l].im);
                    o * vr[(i, l)] + s * vr[(i, k)]
                }
            };
        }
    }
    let rw = r.matmul(w);
    let norm_a = (0..n).map(|j| (0..n).map(|i| a[(i, j)].abs()).sum::<f64>()).fold(0.0, f64::max);
    let mut worst = 0.0_f64;
    for (x, y) in rw.data().iter().zip(a.data()) {
        let e = (x - y).abs();
        worst = if e.is_nan() { f64::NAN } else { worst.max(e) };
    }
    worst / norm_a.max(f64::MIN_POSITIVE)
}

fn norm1(m: &Matrix<C64>) -> f64 {
    (0..m.ncols())
        .map(|j| (0..m.nrows()).map(|i| modulus(m[(i, j)])).sum::<f64>())
        .fold(0.0, |w, c| if c.is_nan() { f64::NAN } else { w.max(c) })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A damped two-mass chain in first-order form, a real eigenvalue added by a first-order
    /// state: two conjugate pairs and a real pole.
    fn chain() -> Matrix<f64> {
        let rows = [
            [0.0, 0.0, 1.0, 0.0, 0.0],
            [0.0, 0.0, 0.0, 1.0, 0.0],
            [-2.0e4, 1.0e4, -30.0, 10.0, 5.0],
            [1.0e3, -3.0e3, 1.0, -4.0, 0.0],
            [0.0, 0.0, 40.0, 0.0, -150.0],
        ];
        Matrix::from_fn(5, 5, |i, j| rows[i][j])
    }

    #[test]
    fn v_times_its_inverse_is_the_identity_and_reproduces_the_matrix() {
        let a = chain();
        let d = diagonalize(&a).unwrap();
        let (v, w) = (d.vectors(), d.inverse());
        for i in 0..5 {
            for j in 0..5 {
                let vw: C64 = (0..5).map(|k| v[(i, k)] * w[(k, j)]).sum();
                let want = if i == j { 1.0 } else { 0.0 };
                assert!((vw - want).norm() < 1e-12, "({i}, {j}): {vw}");
            }
            // A·v = λ·v, column by column
            let lam = d.values()[i];
            for r in 0..5 {
                let av: C64 = (0..5).map(|m| v[(m, i)] * a[(r, m)]).sum();
                assert!((av - lam * v[(r, i)]).norm() < 1e-10 * lam.norm(), "{lam}");
            }
        }
        assert!(d.reconstruction() < 1e-14, "{}", d.reconstruction());
        assert!(d.condition().is_finite() && d.condition() >= 1.0);
        // pairs are exact conjugates, values and vectors and inverse rows
        for (k, &l) in d.partner.iter().enumerate() {
            assert_eq!(d.values()[l], d.values()[k].conj());
            for i in 0..5 {
                assert_eq!(v[(i, l)], v[(i, k)].conj());
                assert_eq!(w[(l, i)], w[(k, i)].conj());
            }
        }
        assert_eq!(d.partner.iter().filter(|&&l| l != usize::MAX).count(), 5);
    }

    #[test]
    fn the_real_product_equals_the_complex_one() {
        let a = chain();
        let d = diagonalize(&a).unwrap();
        let b = Matrix::from_fn(5, 2, |i, j| (i as f64 + 1.0) * if j == 0 { 1.0 } else { -0.5 });
        let got = d.inverse_times(&b).unwrap();
        for k in 0..5 {
            for j in 0..2 {
                let want: C64 = (0..5).map(|m| d.inverse()[(k, m)] * b[(m, j)]).sum();
                assert!((got[(k, j)] - want).norm() < 1e-13 * want.norm().max(1.0));
            }
        }
        assert!(matches!(d.inverse_times(&Matrix::zeros(4, 1)), Err(SolveError::Shape(_))));
    }

    #[test]
    fn a_defective_matrix_is_refused_or_flagged_by_its_condition() {
        // a Jordan block: its two eigenvectors are (nearly) parallel
        let a = Matrix::from_rows(2, 2, vec![-2.0, 1.0, 0.0, -2.0]);
        match diagonalize(&a) {
            Err(SolveError::Inaccurate { .. }) => {}
            Ok(d) => assert!(d.condition() >= 1e8, "{}", d.condition()),
            Err(e) => panic!("{e}"),
        }
        let bad = Matrix::from_rows(1, 2, vec![1.0, 2.0]);
        assert!(matches!(diagonalize(&bad), Err(SolveError::Shape(_))));
    }
}
