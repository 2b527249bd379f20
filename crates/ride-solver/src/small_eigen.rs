//! Eigenvalues and right eigenvectors of a small real matrix without faer's set-up cost: the
//! textbook path (Golub & Van Loan, *Matrix Computations*, 4th ed., §7.4–7.5 and §7.6.1).
//!
//! 1. Householder reduction to upper Hessenberg form H = Qᵀ·A·Q, accumulating Q.
//! 2. Francis double-shift QR steps on H until it is quasi-triangular (real Schur form
//!    T = Zᵀ·A·Z), deflating where a subdiagonal entry falls below ε times its neighbours, with
//!    an exceptional shift every tenth iteration of one window.
//! 3. For each eigenvalue λ of a 1 × 1 or 2 × 2 diagonal block of T, back substitution for
//!    (T − λI)·y = 0 over the blocks above it (a complex 2 × 2 solve per 2 × 2 block), and
//!    v = Z·y, scaled to unit 2-norm. The conjugate of a complex pair takes the conjugate vector.
//!
//! [`crate::eigen`] uses it up to [`SMALL_EIGEN_MAX`] states, where it is faster than faer's
//! general EVD, whose workspace and robust norms cost more than the arithmetic on a 7 × 7
//! matrix, and checks its result exactly as faer's: a residual ‖A·v − λ·v‖ above
//! [`crate::EIGEN_RESIDUAL_TOL`] is an error, and a QR iteration that does not converge returns
//! `None`, so that the caller uses faer.

use crate::C64;

/// The largest order this path takes.
pub(crate) const SMALL_EIGEN_MAX: usize = 32;

/// The most QR iterations of one active window.
const MAX_ITERS: usize = 200;

/// The eigenvalues and unit eigenvectors (column k for value k, row-major n × n) of the
/// row-major n × n matrix `a`, or `None` when the QR iteration does not converge or n exceeds
/// [`SMALL_EIGEN_MAX`].
pub(crate) fn eigen(a: &[f64], n: usize) -> Option<(Vec<C64>, Vec<C64>)> {
    if n > SMALL_EIGEN_MAX {
        return None;
    }
    let mut h = a.to_vec();
    let mut zt = vec![0.0; n * n];
    for i in 0..n {
        zt[i * n + i] = 1.0;
    }
    hessenberg(&mut h, &mut zt, n);
    schur(&mut h, &mut zt, n)?;
    Some(vectors(&h, &zt, n))
}

/// A Householder vector v (v₀ = 1 implied by scaling) and β with (I − β·v·vᵀ)·x = ±‖x‖·e₁;
/// β = 0 when x is already a multiple of e₁.
fn householder(x: &[f64], v: &mut [f64]) -> f64 {
    let sigma: f64 = x[1..].iter().map(|t| t * t).sum();
    v.copy_from_slice(x);
    if sigma == 0.0 {
        return 0.0;
    }
    let mu = (x[0] * x[0] + sigma).sqrt();
    // v₀ = x₀ − (sign) μ chosen to avoid cancellation
    v[0] = if x[0] <= 0.0 { x[0] - mu } else { -sigma / (x[0] + mu) };
    let v0 = v[0];
    for t in v.iter_mut() {
        *t /= v0;
    }
    2.0 * v0 * v0 / (sigma + v0 * v0)
}

/// Applies P = I − β·v·vᵀ on rows `r0..r0 + v.len()` of `m` (columns `c0..c1`) from the left.
/// `v` has v₀ = 1 ([`householder`]); a 3-entry reflector, the Francis step's, is applied as
/// LAPACK's `dlahqr` applies it, with β·v precomputed.
fn left(m: &mut [f64], n: usize, v: &[f64], beta: f64, r0: usize, (c0, c1): (usize, usize)) {
    if let &[_, v1, v2] = v {
        let (t1, t2, t3) = (beta, beta * v1, beta * v2);
        for j in c0..c1 {
            let (a, b, c) = (m[r0 * n + j], m[(r0 + 1) * n + j], m[(r0 + 2) * n + j]);
            let s = a + v1 * b + v2 * c;
            m[r0 * n + j] = a - s * t1;
            m[(r0 + 1) * n + j] = b - s * t2;
            m[(r0 + 2) * n + j] = c - s * t3;
        }
        return;
    }
    // a long reflector (the Hessenberg reduction's): s = β·vᵀ·M row by row, along contiguous
    // memory, then M −= v·sᵀ
    let mut buf = [0.0; SMALL_EIGEN_MAX];
    let s = &mut buf[..c1 - c0];
    for (i, vi) in v.iter().enumerate() {
        let row = &m[(r0 + i) * n + c0..(r0 + i) * n + c1];
        for (sj, x) in s.iter_mut().zip(row) {
            *sj += vi * x;
        }
    }
    for sj in s.iter_mut() {
        *sj *= beta;
    }
    for (i, vi) in v.iter().enumerate() {
        let row = &mut m[(r0 + i) * n + c0..(r0 + i) * n + c1];
        for (x, sj) in row.iter_mut().zip(s.iter()) {
            *x -= *sj * vi;
        }
    }
}

/// Applies P on columns `c0..c0 + v.len()` of `m` (rows `r0..r1`) from the right, a 3-entry
/// reflector as in [`left`].
fn right(m: &mut [f64], n: usize, v: &[f64], beta: f64, c0: usize, (r0, r1): (usize, usize)) {
    if let &[_, v1, v2] = v {
        let (t1, t2, t3) = (beta, beta * v1, beta * v2);
        for row in m[r0 * n..r1 * n].chunks_exact_mut(n) {
            let x = &mut row[c0..c0 + 3];
            let s = x[0] + v1 * x[1] + v2 * x[2];
            x[0] -= s * t1;
            x[1] -= s * t2;
            x[2] -= s * t3;
        }
        return;
    }
    for i in r0..r1 {
        let row = &mut m[i * n + c0..i * n + c0 + v.len()];
        let s: f64 = v.iter().zip(row.iter()).map(|(a, b)| a * b).sum::<f64>() * beta;
        for (x, vi) in row.iter_mut().zip(v) {
            *x -= s * vi;
        }
    }
}

/// H = Qᵀ·A·Q in place, Zᵀ ← Qᵀ·Zᵀ (`zt` holds Zᵀ row-major, so that its update runs along
/// contiguous rows).
fn hessenberg(h: &mut [f64], zt: &mut [f64], n: usize) {
    let mut x = vec![0.0; n];
    let mut v = vec![0.0; n];
    for k in 0..n.saturating_sub(2) {
        let len = n - k - 1;
        for i in 0..len {
            x[i] = h[(k + 1 + i) * n + k];
        }
        let beta = householder(&x[..len], &mut v[..len]);
        if beta == 0.0 {
            continue;
        }
        left(h, n, &v[..len], beta, k + 1, (k, n));
        right(h, n, &v[..len], beta, k + 1, (0, n));
        left(zt, n, &v[..len], beta, k + 1, (0, n));
        for i in k + 2..n {
            h[i * n + k] = 0.0;
        }
    }
}

/// Francis double-shift QR on the Hessenberg `h` until it is quasi-triangular, Zᵀ ← (the
/// steps)ᵀ·Zᵀ; `None` if a window takes more than [`MAX_ITERS`] steps.
fn schur(h: &mut [f64], zt: &mut [f64], n: usize) -> Option<()> {
    let mut hi = n as isize - 1;
    let mut iters = 0;
    let mut v = [0.0; 3];
    while hi >= 1 {
        let u = hi as usize;
        // the start of the unreduced window ending at u
        let mut l = u;
        while l > 0 {
            let s = h[(l - 1) * n + l - 1].abs() + h[l * n + l].abs();
            if h[l * n + l - 1].abs() <= f64::EPSILON * s.max(f64::MIN_POSITIVE) {
                h[l * n + l - 1] = 0.0;
                break;
            }
            l -= 1;
        }
        if l == u {
            hi -= 1;
            iters = 0;
            continue;
        }
        if l + 1 == u {
            hi -= 2;
            iters = 0;
            continue;
        }
        iters += 1;
        if iters > MAX_ITERS {
            return None;
        }
        let at = |h: &[f64], i: usize, j: usize| h[i * n + j];
        let m = u - 1;
        let (s, t) = if iters % 10 == 0 {
            // exceptional shift (EISPACK's): breaks a cycle of the standard one
            let e = at(h, u, m).abs() + at(h, m, m - 1).abs();
            (1.5 * e, e * e)
        } else {
            let s = at(h, m, m) + at(h, u, u);
            (s, at(h, m, m) * at(h, u, u) - at(h, m, u) * at(h, u, m))
        };
        // the first column of (H − σ₁I)(H − σ₂I) = H² − sH + tI
        let mut x =
            at(h, l, l) * at(h, l, l) + at(h, l, l + 1) * at(h, l + 1, l) - s * at(h, l, l) + t;
        let mut y = at(h, l + 1, l) * (at(h, l, l) + at(h, l + 1, l + 1) - s);
        let mut w = at(h, l + 1, l) * at(h, l + 2, l + 1);
        for k in l..u - 1 {
            let beta = householder(&[x, y, w], &mut v);
            if beta != 0.0 {
                let c0 = if k > l { k - 1 } else { l };
                left(h, n, &v, beta, k, (c0, n));
                let r1 = (k + 4).min(u + 1);
                right(h, n, &v, beta, k, (0, r1));
                left(zt, n, &v, beta, k, (0, n));
            }
            x = at(h, k + 1, k);
            y = at(h, k + 2, k);
            if k + 3 <= u {
                w = at(h, k + 3, k);
            }
        }
        // the last 2-vector
        let mut v2 = [0.0; 2];
        let beta = householder(&[x, y], &mut v2);
        if beta != 0.0 {
            left(h, n, &v2, beta, u - 1, (u - 2, n));
            right(h, n, &v2, beta, u - 1, (0, u + 1));
            left(zt, n, &v2, beta, u - 1, (0, n));
        }
        // the bulge is chased out: below the subdiagonal is zero to rounding
        for i in l + 2..=u {
            for j in l..i - 1 {
                h[i * n + j] = 0.0;
            }
        }
    }
    Some(())
}

/// The eigenvalues of the 2 × 2 block [[a, b], [c, d]].
fn block_values(a: f64, b: f64, c: f64, d: f64) -> [C64; 2] {
    let p = 0.5 * (a - d);
    let disc = p * p + b * c;
    let mid = 0.5 * (a + d);
    if disc >= 0.0 {
        let r = disc.sqrt();
        // the larger root without cancellation, the other from the determinant
        let big = mid + if mid >= 0.0 { r } else { -r };
        let det = a * d - b * c;
        let small = if big != 0.0 { det / big } else { mid - r };
        [C64::new(big, 0.0), C64::new(small, 0.0)]
    } else {
        let r = (-disc).sqrt();
        [C64::new(mid, r), C64::new(mid, -r)]
    }
}

/// The diagonal blocks (start, size 1 or 2) of the quasi-triangular `t`.
fn diagonal_blocks(t: &[f64], n: usize) -> Vec<(usize, usize)> {
    let mut blocks = vec![];
    let mut i = 0;
    while i < n {
        let size = if i + 1 < n && t[(i + 1) * n + i] != 0.0 { 2 } else { 1 };
        blocks.push((i, size));
        i += size;
    }
    blocks
}

/// Solves (T − λI)·y = 0 upward through `above` (the blocks above λ's, in order), given y on
/// λ's block and zero below `end`; a pivot below `tiny` is raised to it, as EISPACK does.
fn back_substitute(
    t: &[f64],
    n: usize,
    above: &[(usize, usize)],
    lam: C64,
    end: usize,
    tiny: f64,
    y: &mut [C64],
) {
    let at = |i: usize, j: usize| t[i * n + j];
    for &(r0, rs) in above.iter().rev() {
        let rhs =
            |r: usize, y: &[C64]| -> C64 { -(r0 + rs..end).map(|m| y[m] * at(r, m)).sum::<C64>() };
        if rs == 1 {
            let mut den = at(r0, r0) - lam;
            if den.norm() < tiny {
                den = C64::new(tiny, 0.0);
            }
            y[r0] = rhs(r0, y) / den;
        } else {
            let (f0, f1) = (rhs(r0, y), rhs(r0 + 1, y));
            let (a, b) = (at(r0, r0) - lam, C64::new(at(r0, r0 + 1), 0.0));
            let (c, d) = (C64::new(at(r0 + 1, r0), 0.0), at(r0 + 1, r0 + 1) - lam);
            let mut det = a * d - b * c;
            if det.norm() < tiny * tiny {
                det = C64::new(tiny * tiny, 0.0);
            }
            y[r0] = (f0 * d - b * f1) / det;
            y[r0 + 1] = (a * f1 - c * f0) / det;
        }
    }
}

/// The eigenpairs of the quasi-triangular `t` = Zᵀ·A·Z (`zt` holding Zᵀ): values, and vectors
/// Z·y (module docs).
fn vectors(t: &[f64], zt: &[f64], n: usize) -> (Vec<C64>, Vec<C64>) {
    let at = |i: usize, j: usize| t[i * n + j];
    let blocks = diagonal_blocks(t, n);
    let norm = t.iter().fold(0.0_f64, |m, x| m.max(x.abs())).max(f64::MIN_POSITIVE);
    let tiny = f64::EPSILON * norm;
    let mut values = vec![C64::new(0.0, 0.0); n];
    let mut vecs = vec![C64::new(0.0, 0.0); n * n];
    let mut y = vec![C64::new(0.0, 0.0); n];
    let zero = C64::new(0.0, 0.0);
    for (bi, &(s, size)) in blocks.iter().enumerate() {
        let lams = if size == 1 {
            vec![C64::new(at(s, s), 0.0)]
        } else {
            block_values(at(s, s), at(s, s + 1), at(s + 1, s), at(s + 1, s + 1)).to_vec()
        };
        let conjugate = size == 2 && lams[0].im != 0.0;
        for (q, lam) in lams.iter().enumerate() {
            let col = s + q;
            values[col] = *lam;
            if conjugate && q == 1 {
                for r in 0..n {
                    vecs[r * n + col] = vecs[r * n + s].conj();
                }
                continue;
            }
            y.fill(zero);
            if size == 1 {
                y[s] = C64::new(1.0, 0.0);
            } else {
                let (a, b, c, d) =
                    (at(s, s) - lam, at(s, s + 1), at(s + 1, s), at(s + 1, s + 1) - lam);
                if b.abs() + a.norm() >= c.abs() + d.norm() {
                    (y[s], y[s + 1]) = (C64::new(b, 0.0), -a);
                } else {
                    (y[s], y[s + 1]) = (-d, C64::new(c, 0.0));
                }
            }
            let end = s + size;
            back_substitute(t, n, &blocks[..bi], *lam, end, tiny, &mut y);
            // v = Z·y over the nonzero part of y, then unit 2-norm
            let mut len = 0.0;
            for r in 0..n {
                let x: C64 = (0..end).map(|m| y[m] * zt[m * n + r]).sum();
                vecs[r * n + col] = x;
                len += x.norm_sqr();
            }
            let len = len.sqrt();
            if len > 0.0 {
                for r in 0..n {
                    vecs[r * n + col] /= len;
                }
            }
        }
    }
    (values, vecs)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    /// max_k ‖A·v_k − λ_k·v_k‖ / (‖A‖·‖v_k‖).
    fn residual(a: &[f64], n: usize, values: &[C64], vecs: &[C64]) -> f64 {
        let norm = a.iter().fold(0.0_f64, |m, x| m.max(x.abs())) * n as f64;
        (0..n)
            .map(|k| {
                let r: f64 = (0..n)
                    .map(|i| {
                        let av: C64 = (0..n).map(|j| vecs[j * n + k] * a[i * n + j]).sum();
                        (av - values[k] * vecs[i * n + k]).norm_sqr()
                    })
                    .sum::<f64>()
                    .sqrt();
                r / norm
            })
            .fold(0.0, f64::max)
    }

    #[test]
    fn a_rotation_a_jordan_block_and_a_triangle() {
        // eigenvalues ±i, a double root, and a diagonal read off as it is
        let cases: [(&[f64], &[C64]); 3] = [
            (&[0.0, -1.0, 1.0, 0.0], &[C64::new(0.0, 1.0), C64::new(0.0, -1.0)]),
            (&[2.0, 1.0, 0.0, 2.0], &[C64::new(2.0, 0.0), C64::new(2.0, 0.0)]),
            (
                &[1.0, 2.0, 3.0, 0.0, 4.0, 5.0, 0.0, 0.0, 6.0],
                &[C64::new(1.0, 0.0), C64::new(4.0, 0.0), C64::new(6.0, 0.0)],
            ),
        ];
        for (a, want) in cases {
            let n = want.len();
            let (values, vecs) = eigen(a, n).unwrap();
            for w in want {
                assert!(values.iter().any(|v| (v - w).norm() < 1e-12), "{w} in {values:?}");
            }
            assert!(residual(a, n, &values, &vecs) < 1e-14);
        }
    }

    proptest! {
        #![proptest_config(ProptestConfig { cases: 200, ..ProptestConfig::default() })]

        /// Random matrices of every order up to 12: each eigenpair's residual is at rounding,
        /// and the eigenvalues are faer's (matched to nearest, 1e-9 of the matrix's scale).
        #[test]
        fn eigenpairs_have_rounding_residuals_and_faers_values(
            n in 1usize..13,
            seed in proptest::collection::vec(-1.0f64..1.0, 144),
        ) {
            let a: Vec<f64> = seed[..n * n].to_vec();
            let (values, vecs) = eigen(&a, n).expect("converges");
            prop_assert!(residual(&a, n, &values, &vecs) < 1e-13);
            let m = faer::Mat::from_fn(n, n, |i, j| a[i * n + j]);
            let theirs = m.eigenvalues().expect("faer");
            for t in theirs {
                let near = values.iter().map(|v| (v - t).norm()).fold(f64::INFINITY, f64::min);
                prop_assert!(near < 1e-9, "{t}: {near:e}");
            }
        }
    }
}
