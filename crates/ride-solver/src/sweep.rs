//! Allocation-free repeated solves for frequency sweeps.

use crate::{C64, Matrix, PIVOT_FACTOR, Result, SolveError, check_finite_c};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::{factor, solve};
use faer::{Conj, Mat, Par};

/// Solves D X = F repeatedly for one size, reusing every buffer.
///
/// All memory (the LU factor, the permutation, faer's scratch) is allocated once in
/// [`SweepSolver::new`]; [`SweepSolver::solve_into`] allocates nothing, so a frequency loop can
/// call it at every point. Parallelise over frequencies with one solver per thread: the solve
/// itself runs sequentially (`Par::Seq`), since threading inside a 10 × 10 solve only costs.
///
/// # Example
/// ```
/// use ride_solver::{C64, Matrix, SweepSolver};
/// let mut solver = SweepSolver::new(2, 1);
/// let mut d = Matrix::zeros(2, 2);
/// let f = Matrix::from_rows(2, 1, vec![C64::new(1.0, 0.0), C64::new(0.0, 0.0)]);
/// let mut x = Matrix::zeros(2, 1);
/// for w in [1.0, 2.0, 3.0] {
///     d[(0, 0)] = C64::new(2.0, w);
///     d[(1, 1)] = C64::new(3.0, 0.0);
///     d[(0, 1)] = C64::new(-1.0, 0.0);
///     d[(1, 0)] = C64::new(-1.0, 0.0);
///     solver.solve_into(&d, &f, &mut x)?;
/// }
/// # Ok::<(), ride_solver::SolveError>(())
/// ```
pub struct SweepSolver {
    n: usize,
    nrhs: usize,
    backend: Backend,
    /// Row-major copies of D (then its LU factor) and of F (then X), for the small-system path.
    small: Vec<C64>,
    small_rhs: Vec<C64>,
    lu: Mat<C64>,
    rhs: Mat<C64>,
    perm: Vec<usize>,
    perm_inv: Vec<usize>,
    mem: MemBuffer,
}

impl std::fmt::Debug for SweepSolver {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SweepSolver").field("n", &self.n).field("nrhs", &self.nrhs).finish()
    }
}

/// Which elimination a [`SweepSolver`] runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Backend {
    /// The in-crate elimination for n ≤ [`SMALL_MAX`], faer above: the default.
    Auto,
    /// faer's LU at every size: the reference the small-system path is tested against.
    Faer,
}

/// The largest system the small-system path solves. Measured (`cargo bench -p ride-solver`, one
/// right-hand side): 124 against 209 ns at n = 3, 667 against 769 ns at n = 8, a tie at n = 10
/// and 2.22 against 1.89 µs at n = 14, so faer keeps everything above 8.
pub const SMALL_MAX: usize = 8;

impl SweepSolver {
    /// A solver for `n × n` systems with `nrhs` right-hand sides ([`Backend::Auto`]).
    pub fn new(n: usize, nrhs: usize) -> Self {
        Self::with_backend(n, nrhs, Backend::Auto)
    }

    /// A solver for `n × n` systems with `nrhs` right-hand sides on the given backend.
    pub fn with_backend(n: usize, nrhs: usize, backend: Backend) -> Self {
        let backend = if n <= SMALL_MAX { backend } else { Backend::Faer };
        let req = factor::lu_in_place_scratch::<usize, C64>(n, n, Par::Seq, Default::default())
            .or(solve::solve_in_place_scratch::<usize, C64>(n, nrhs.max(1), Par::Seq));
        let small_len = if backend == Backend::Auto { n } else { 0 };
        Self {
            n,
            nrhs,
            backend,
            small: vec![C64::default(); small_len * small_len],
            small_rhs: vec![C64::default(); small_len * nrhs],
            lu: Mat::zeros(n, n),
            rhs: Mat::zeros(n, nrhs),
            perm: vec![0; n],
            perm_inv: vec![0; n],
            mem: MemBuffer::new(req),
        }
    }

    /// Solves D X = F into `x`, without allocating.
    ///
    /// # Errors
    /// [`SolveError::Shape`] when `d`, `f` or `x` do not have the sizes given to
    /// [`SweepSolver::new`], [`SolveError::NonFinite`] for NaN or infinite input and
    /// [`SolveError::Singular`] when the smallest pivot of the LU factor is below
    /// `1024·n·ε·max|D_ij|`, [`SolveError::Inaccurate`] when the LU factor's growth exceeds
    /// [`crate::GROWTH_MAX`] (its backward error would exceed ≈ 1e-9). `x` is unspecified after
    /// an error.
    pub fn solve_into(
        &mut self,
        d: &Matrix<C64>,
        f: &Matrix<C64>,
        x: &mut Matrix<C64>,
    ) -> Result<()> {
        let (n, nrhs) = (self.n, self.nrhs);
        if d.nrows() != n
            || d.ncols() != n
            || f.nrows() != n
            || f.ncols() != nrhs
            || x.nrows() != n
            || x.ncols() != nrhs
        {
            return Err(SolveError::Shape(format!(
                "solver built for {n}×{n} with {nrhs} right-hand sides, got D {}×{}, F {}×{}, X {}×{}",
                d.nrows(),
                d.ncols(),
                f.nrows(),
                f.ncols(),
                x.nrows(),
                x.ncols()
            )));
        }
        check_finite_c("matrix", d)?;
        check_finite_c("right-hand side", f)?;
        match self.backend {
            Backend::Auto => self.solve_small(d, f, x),
            Backend::Faer => self.solve_faer(d, f, x),
        }
    }

    /// faer's LU in place on column-major copies, then its triangular solves.
    fn solve_faer(&mut self, d: &Matrix<C64>, f: &Matrix<C64>, x: &mut Matrix<C64>) -> Result<()> {
        let (n, nrhs) = (self.n, self.nrhs);
        // copy into faer's column-major storage through column slices (no per-entry bounds checks)
        let dd = d.data();
        let mut dmax = 0.0_f64;
        for j in 0..n {
            let col = self.lu.col_as_slice_mut(j);
            for (i, c) in col.iter_mut().enumerate() {
                let v = dd[i * n + j];
                dmax = dmax.max(v.re.abs().max(v.im.abs()));
                *c = v;
            }
        }
        let fd = f.data();
        for j in 0..nrhs {
            for (i, c) in self.rhs.col_as_slice_mut(j).iter_mut().enumerate() {
                *c = fd[i * nrhs + j];
            }
        }
        let tolerance = PIVOT_FACTOR * (n as f64) * f64::EPSILON * dmax;
        let stack = MemStack::new(&mut self.mem);
        let (_info, p) = factor::lu_in_place(
            self.lu.as_mut(),
            &mut self.perm,
            &mut self.perm_inv,
            Par::Seq,
            stack,
            Default::default(),
        );
        let min_pivot =
            (0..n).map(|i| crate::modulus(self.lu[(i, i)])).fold(f64::INFINITY, f64::min);
        // NaN pivots fail the comparison and count as singular too
        if n > 0 && (min_pivot.is_nan() || min_pivot <= tolerance) {
            return Err(SolveError::Singular { n, min_pivot, tolerance });
        }
        check_growth(&self.lu, n, dmax)?;
        let stack = MemStack::new(&mut self.mem);
        solve::solve_in_place_with_conj(
            self.lu.as_ref(),
            self.lu.as_ref(),
            p,
            Conj::No,
            self.rhs.as_mut(),
            Par::Seq,
            stack,
        );
        let xd = x.data_mut();
        for j in 0..nrhs {
            for (i, v) in self.rhs.col_as_slice(j).iter().enumerate() {
                if !(v.re.is_finite() && v.im.is_finite()) {
                    return Err(SolveError::Singular { n, min_pivot, tolerance });
                }
                xd[i * nrhs + j] = *v;
            }
        }
        Ok(())
    }
}

impl SweepSolver {
    /// Gaussian elimination with partial pivoting (by modulus) on row-major copies, the right-hand
    /// sides eliminated alongside, then back substitution: no call overhead and no column-major
    /// copies, which dominate faer's LU at these sizes. The same checks as the faer path.
    fn solve_small(&mut self, d: &Matrix<C64>, f: &Matrix<C64>, x: &mut Matrix<C64>) -> Result<()> {
        let (n, m) = (self.n, self.nrhs);
        let (a, b) = (&mut self.small, &mut self.small_rhs);
        a.copy_from_slice(d.data());
        b.copy_from_slice(f.data());
        let dmax = a.iter().fold(0.0_f64, |acc, v| acc.max(v.re.abs().max(v.im.abs())));
        let tolerance = PIVOT_FACTOR * (n as f64) * f64::EPSILON * dmax;
        let mut min_pivot = f64::INFINITY;
        for k in 0..n {
            let p = (k..n)
                .max_by(|&i, &j| a[i * n + k].norm_sqr().total_cmp(&a[j * n + k].norm_sqr()))
                .unwrap_or(k);
            if p != k {
                for j in 0..n {
                    a.swap(k * n + j, p * n + j);
                }
                for j in 0..m {
                    b.swap(k * m + j, p * m + j);
                }
            }
            let pivot = a[k * n + k];
            min_pivot = min_pivot.min(crate::modulus(pivot));
            // NaN pivots fail the comparison and count as singular too
            if min_pivot.is_nan() || min_pivot <= tolerance {
                return Err(SolveError::Singular { n, min_pivot, tolerance });
            }
            // one division per column, as LAPACK's getf2 scales by 1/pivot
            let inv = C64::new(1.0, 0.0) / pivot;
            let (top, rest) = a.split_at_mut((k + 1) * n);
            let row_k = &top[k * n + k + 1..k * n + n];
            let (btop, brest) = b.split_at_mut((k + 1) * m);
            let rhs_k = &btop[k * m..k * m + m];
            for (i, row_i) in rest.chunks_exact_mut(n).enumerate() {
                let rhs_i = &mut brest[i * m..i * m + m];
                let l = row_i[k] * inv;
                row_i[k] = l;
                if l == C64::new(0.0, 0.0) {
                    continue;
                }
                for (x, u) in row_i[k + 1..].iter_mut().zip(row_k) {
                    *x -= l * u;
                }
                for (x, u) in rhs_i.iter_mut().zip(rhs_k) {
                    *x -= l * u;
                }
            }
        }
        // growth max|U|/max|D|, as check_growth does for faer's factor
        let mut umax = 0.0_f64;
        for i in 0..n {
            for v in &a[i * n + i..i * n + n] {
                umax = umax.max(v.re.abs().max(v.im.abs()));
            }
        }
        growth_ok(umax, dmax)?;
        for k in (0..n).rev() {
            let (head, tail) = b.split_at_mut((k + 1) * m);
            let xk = &mut head[k * m..];
            for (j, u) in a[k * n + k + 1..k * n + n].iter().enumerate() {
                for (x, y) in xk.iter_mut().zip(&tail[j * m..j * m + m]) {
                    *x -= u * y;
                }
            }
            let inv = C64::new(1.0, 0.0) / a[k * n + k];
            for v in xk.iter_mut() {
                *v *= inv;
            }
        }
        if b.iter().any(|v| !(v.re.is_finite() && v.im.is_finite())) {
            return Err(SolveError::Singular { n, min_pivot, tolerance });
        }
        x.data_mut().copy_from_slice(b);
        Ok(())
    }
}

/// The backward error of LU with partial pivoting is bounded by ≈ n·ε·ρ·‖D‖, with ρ the growth
/// max|U_ij|/max|D_ij|: bounding ρ by [`crate::GROWTH_MAX`] bounds every solve's relative
/// residual. Reads the factor only (n²/2 entries).
fn check_growth(lu: &Mat<C64>, n: usize, dmax: f64) -> Result<()> {
    let mut umax = 0.0_f64;
    for j in 0..n {
        for v in &lu.col_as_slice(j)[..=j] {
            umax = umax.max(v.re.abs().max(v.im.abs()));
        }
    }
    growth_ok(umax, dmax)
}

/// Refuses a growth max|U|/max|D| beyond [`crate::GROWTH_MAX`].
fn growth_ok(umax: f64, dmax: f64) -> Result<()> {
    let growth = umax / dmax.max(f64::MIN_POSITIVE);
    if growth.is_nan() || growth > crate::GROWTH_MAX {
        return Err(SolveError::Inaccurate {
            what: "LU factorisation (pivot growth max|U|/max|D|)",
            residual: growth,
            tolerance: crate::GROWTH_MAX,
        });
    }
    Ok(())
}
