//! What the steps of one run reuse ([`Workspace`]): the pieces in force and their factorisation.

use super::{MAX_LAWS, NonlinearHold};
use ride_model::{C64, Matrix};
use ride_solver::SweepSolver;

/// What the steps of one run reuse: the last configuration of pieces, each law's line on its
/// piece, which laws have a slope there (active), a constant force (fixed) or none (idle), and
/// the inverse of (I − βE − γW) over the active ones, by `ride_solver`'s checked,
/// allocation-free small-system solve (one kept per size, made the first time it is needed).
pub struct Workspace {
    pieces: [f64; MAX_LAWS],
    pub(super) valid: bool,
    pub(super) line: [(f64, f64, f64); MAX_LAWS],
    pub(super) active: [usize; MAX_LAWS],
    pub(super) na: usize,
    pub(super) fixed: [usize; MAX_LAWS],
    pub(super) nx: usize,
    pub(super) idle: [usize; MAX_LAWS],
    pub(super) ni: usize,
    pub(super) inverse: [f64; MAX_LAWS * MAX_LAWS],
    /// Each law's extension and rate at the last solution.
    pub(super) ev: [(f64, f64); MAX_LAWS],
    solvers: Vec<Option<Sized>>,
}

/// A solver of one size with its matrices: J, the identity and the inverse.
struct Sized {
    solver: SweepSolver,
    jac: Matrix<C64>,
    eye: Matrix<C64>,
    inv: Matrix<C64>,
}

impl Sized {
    fn new(n: usize) -> Self {
        let eye = Matrix::from_fn(n, n, |i, j| C64::new(if i == j { 1.0 } else { 0.0 }, 0.0));
        Self {
            solver: SweepSolver::new(n, n),
            jac: Matrix::zeros(n, n),
            eye,
            inv: Matrix::zeros(n, n),
        }
    }
}

impl std::fmt::Debug for Workspace {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Workspace")
            .field("valid", &self.valid)
            .field("na", &self.na)
            .finish_non_exhaustive()
    }
}

impl Default for Workspace {
    fn default() -> Self {
        Self {
            pieces: [f64::NAN; MAX_LAWS],
            valid: false,
            line: [(0.0, 0.0, 0.0); MAX_LAWS],
            active: [0; MAX_LAWS],
            na: 0,
            fixed: [0; MAX_LAWS],
            nx: 0,
            idle: [0; MAX_LAWS],
            ni: 0,
            inverse: [0.0; MAX_LAWS * MAX_LAWS],
            ev: [(0.0, 0.0); MAX_LAWS],
            solvers: (0..=MAX_LAWS).map(|_| None).collect(),
        }
    }
}

impl Workspace {
    /// Whether the workspace holds the factorisation of these pieces.
    pub(super) fn holds(&self, pieces: &[f64]) -> bool {
        self.valid && self.pieces[..pieces.len()] == *pieces
    }

    /// Factorises (I − βE − γW) on `pieces`; false if it is singular.
    pub(super) fn factor(
        &mut self,
        hold: &NonlinearHold,
        pieces: &[f64],
        ef: &[f64],
        wf: &[f64],
    ) -> bool {
        let nf = pieces.len();
        (self.na, self.nx, self.ni) = (0, 0, 0);
        for (i, p) in pieces.iter().enumerate() {
            let (alpha, beta, gamma) = hold.laws[i].line(*p as usize);
            self.line[i] = (alpha, beta, gamma);
            if beta != 0.0 || gamma != 0.0 {
                self.active[self.na] = i;
                self.na += 1;
            } else if alpha != 0.0 {
                self.fixed[self.nx] = i;
                self.nx += 1;
            } else {
                self.idle[self.ni] = i;
                self.ni += 1;
            }
        }
        let na = self.na;
        let Some(slot) = self.solvers.get_mut(na) else { return false };
        let sized = slot.get_or_insert_with(|| Sized::new(na));
        for a in 0..na {
            let i = self.active[a];
            let (_, beta, gamma) = self.line[i];
            for c in 0..na {
                let m = self.active[c];
                let d = if a == c { 1.0 } else { 0.0 };
                sized.jac[(a, c)] =
                    C64::new(d - beta * ef[i * nf + m] - gamma * wf[i * nf + m], 0.0);
            }
        }
        // the project's checked solve: a singular Jacobian is a failed step, never a NaN
        if sized.solver.solve_into(&sized.jac, &sized.eye, &mut sized.inv).is_err() {
            self.valid = false;
            return false;
        }
        for (o, z) in self.inverse.iter_mut().zip(sized.inv.data()) {
            *o = z.re;
        }
        self.pieces[..nf].copy_from_slice(pieces);
        self.valid = true;
        true
    }
}
