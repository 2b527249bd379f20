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

impl SweepSolver {
    /// A solver for `n × n` systems with `nrhs` right-hand sides.
    pub fn new(n: usize, nrhs: usize) -> Self {
        let req = factor::lu_in_place_scratch::<usize, C64>(n, n, Par::Seq, Default::default())
            .or(solve::solve_in_place_scratch::<usize, C64>(n, nrhs.max(1), Par::Seq));
        Self {
            n,
            nrhs,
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
