//! The nonlinear time step: the exact linear hold ([`ExactHold`]) with the laws' residual
//! forces ([`ride_model::laws`]) as further inputs, held linear over the step and solved for
//! at its end by Newton's method.
//!
//! With the laws' residual tensions f entering as ṡ = A·s + B_u·u + B_v·u̇ + B_f·f, a step of
//! the first-order hold is
//!
//! s_{k+1} = Φ·s_k + Γ₀B_u·u_k + (Γ₁B_u + Γ₀B_v/h)·Δu + Γ₀B_f·f_k + Γ₁B_f·(f_{k+1} − f_k),
//!
//! exact for f linear over the step. f_{k+1} is the laws' value at the end of the step, whose
//! extensions and rates are affine in f_{k+1}: e = e₀ + E·f, ė = v₀ + W·f, with E = H·Γ₁B_f and
//! W = H_v·Γ₁B_f + H_n·B_f (a massless Maxwell node's rate responds to a force at once). The
//! laws are piecewise linear, so Newton's method on f = φ(e₀ + E·f, v₀ + W·f) is exact once
//! every law stays on its piece: on the pieces in force, φᵢ = αᵢ + βᵢ·eᵢ + γᵢ·ėᵢ, and
//! (I − diag(β)·E − diag(γ)·W)·f = α + β·e₀ + γ·v₀ is solved over the laws whose piece has a
//! slope (the dampers, a stop in contact, a lifted tyre); the others keep their piece's
//! constant (zero). The pieces are then re-evaluated at the new f, until they stand. A step
//! costs a few state-sized products more than the linear one. `docs/model.md` derives the
//! error.

mod rows;
mod workspace;

pub use workspace::Workspace;

use super::integrator::{ExactHold, Integrator, dot};
use crate::{Result, TimeError};
use ride_core::Error;
use ride_model::{FirstOrder, Law, Matrix, System};
use rows::{LawRows, Sparse, add_columns, law_scale, reads};

/// The most laws a model may carry (four per corner of a full vehicle).
pub const MAX_LAWS: usize = 16;
/// The most road inputs the nonlinear step takes (stack buffers).
pub const MAX_INPUTS: usize = 8;
/// Newton iterations before a step is given up.
const MAX_ITERATIONS: usize = 50;

/// The nonlinear step (module docs). Its state is the first-order state s followed by the
/// laws' residual tensions f (N) and their pieces ([`NonlinearHold::state_len`]).
#[derive(Debug, Clone)]
pub struct NonlinearHold {
    lin: ExactHold,
    laws: Vec<Law>,
    ns: usize,
    nu: usize,
    a: Matrix<f64>,
    b_u: Matrix<f64>,
    b_v: Matrix<f64>,
    /// B_f, Γ₀B_f − Γ₁B_f and Γ₁B_f by columns: law j's column at j·states.
    bf: Vec<f64>,
    p_minus_q: Vec<f64>,
    qf: Vec<f64>,
    /// Per law, whether it reads its extension and its rate.
    reads: Vec<(bool, bool)>,
    /// Per law, over the state: its extension and its rate; over the inputs: the extension,
    /// the rate's part in u and in u̇; over the laws: the rate's direct part H_n·B_f.
    pe: Vec<Sparse>,
    pv: Vec<Sparse>,
    ue: Vec<f64>,
    uv: Vec<f64>,
    dv: Vec<f64>,
    wn: Vec<f64>,
    /// E and W (laws × laws).
    ef: Vec<f64>,
    wf: Vec<f64>,
    /// Per law, the force below which a residual counts as converged, N.
    tol: Vec<f64>,
}

impl NonlinearHold {
    /// The step `h` (s) of `fo` (the first-order form of `sys`, explicit Maxwell form) with
    /// `laws` over `sys`'s DOFs.
    ///
    /// # Errors
    /// As [`ExactHold::new`]; [`Error::InvalidSetting`] for more than [`MAX_LAWS`] laws or
    /// [`MAX_INPUTS`] road inputs.
    pub fn new(fo: &FirstOrder, sys: &System, laws: Vec<Law>, h: f64) -> Result<Self> {
        let lin = ExactHold::new(fo, h)?;
        let (ns, nu, nf) = (fo.a.nrows(), fo.b_u.ncols(), laws.len());
        if nf > MAX_LAWS || nu > MAX_INPUTS {
            return Err(Error::setting(
                "laws",
                format!("{nf} laws, {nu} road inputs"),
                format!("at most {MAX_LAWS} laws and {MAX_INPUTS} road inputs"),
            )
            .into());
        }
        let n = sys.dofs().len();
        // tension f_i acts on the DOFs as the generalised force −h_i·f_i
        let forces = Matrix::from_fn(n, nf, |d, i| -laws[i].h[d]);
        let bf = fo.force_input(sys, &forces)?;
        let (g0, g1) = lin.forced(&bf);
        let cols = |m: &Matrix<f64>| -> Vec<f64> {
            (0..nf).flat_map(|j| (0..ns).map(move |k| m[(k, j)])).collect()
        };
        let p_minus_q: Vec<f64> = cols(&g0).iter().zip(cols(&g1)).map(|(a, b)| a - b).collect();
        let LawRows { pe, pv, ue, uv, dv, wn } = LawRows::new(fo, &laws, &bf);
        let qf = cols(&g1);
        let (mut ef, mut wf) = (vec![0.0; nf * nf], wn.clone());
        for i in 0..nf {
            for m in 0..nf {
                for k in 0..ns {
                    ef[i * nf + m] += pe[i * ns + k] * qf[m * ns + k];
                    wf[i * nf + m] += pv[i * ns + k] * qf[m * ns + k];
                }
            }
        }
        let reads = laws.iter().map(reads).collect();
        let tol = laws.iter().map(|l| 1e-10 * law_scale(l)).collect();
        let sparse = |rows: &[f64]| rows.chunks_exact(ns).map(Sparse::new).collect();
        let (pe, pv) = (sparse(&pe), sparse(&pv));
        Ok(Self {
            lin,
            ns,
            nu,
            a: fo.a.clone(),
            b_u: fo.b_u.clone(),
            b_v: fo.b_v.clone(),
            bf: cols(&bf),
            reads,
            p_minus_q,
            qf,
            pe,
            pv,
            ue,
            uv,
            dv,
            wn,
            ef,
            wf,
            tol,
            laws,
        })
    }

    /// The laws, in the order of their forces in the state.
    pub fn laws(&self) -> &[Law] {
        &self.laws
    }

    /// The first-order state's length.
    pub fn first_order_states(&self) -> usize {
        self.ns
    }

    /// The whole state's length: the first-order state, then each law's residual tension
    /// (N), then each law's piece in force (its index, as a number).
    pub fn state_len(&self) -> usize {
        self.ns + 2 * self.laws.len()
    }

    /// Sets the laws' forces of the state `x` at rest on its first-order part, with road
    /// inputs `u` and rates `du` (m, m/s), at time `t` (s, for errors).
    ///
    /// # Errors
    /// [`TimeError::NoConvergence`] if Newton's method does not converge.
    pub fn start(
        &self,
        ws: &mut Workspace,
        t: f64,
        x: &mut [f64],
        u: &[f64],
        du: &[f64],
    ) -> Result<()> {
        let nf = self.laws.len();
        let (s, rest) = x.split_at_mut(self.ns);
        let (f, pieces) = rest.split_at_mut(nf);
        let (mut e0, mut v0) = ([0.0; MAX_LAWS], [0.0; MAX_LAWS]);
        self.affine(s, u, du, &mut e0[..nf], &mut v0[..nf]);
        f.fill(0.0);
        for (i, p) in pieces.iter_mut().enumerate() {
            *p = self.laws[i].piece(e0[i], v0[i]) as f64;
        }
        let zero = [0.0; MAX_LAWS * MAX_LAWS];
        let affine = (&e0[..nf], &v0[..nf]);
        let solved = self.solve(ws, t, affine, (&zero[..nf * nf], &self.wn), f, pieces);
        // the start's matrices are not the steps': its factorisation is not theirs
        ws.valid = false;
        solved
    }

    /// e₀ and v₀ of the laws at first-order state `s`, inputs `u` and rates `du`.
    fn affine(&self, s: &[f64], u: &[f64], du: &[f64], e0: &mut [f64], v0: &mut [f64]) {
        let nu = self.nu;
        for (i, (e, v)) in e0.iter_mut().zip(v0.iter_mut()).enumerate() {
            let (pe, pv) = (&self.pe[i], &self.pv[i]);
            let (ue, uv, dv) = (
                &self.ue[i * nu..(i + 1) * nu],
                &self.uv[i * nu..(i + 1) * nu],
                &self.dv[i * nu..(i + 1) * nu],
            );
            let (reads_e, reads_v) = self.reads[i];
            *e = if reads_e { pe.dot(s) + dot(ue, u) } else { 0.0 };
            *v = if reads_v { pv.dot(s) + dot(uv, u) + dot(dv, du) } else { 0.0 };
        }
    }

    /// Newton's method on f = φ(e₀ + E·f, v₀ + W·f) piece by piece (module docs), from the
    /// pieces `pieces` (as stored in the state) in force at the last step: solve on them,
    /// find the pieces at the solution, until they stand. `ws` keeps the last pieces'
    /// factorisation, which most steps reuse.
    #[allow(clippy::too_many_arguments)] // the affine map's four parts, the results, the cache
    fn solve(
        &self,
        ws: &mut Workspace,
        t: f64,
        (e0, v0): (&[f64], &[f64]),
        (ef, wf): (&[f64], &[f64]),
        f: &mut [f64],
        pieces: &mut [f64],
    ) -> Result<()> {
        for _ in 0..MAX_ITERATIONS {
            if !ws.holds(pieces) && !ws.factor(self, pieces, ef, wf) {
                break;
            }
            if !self.solve_on_pieces(ws, (e0, v0), (ef, wf), f) {
                break;
            }
            if self.settle(ws, (e0, v0), (ef, wf), f, pieces) {
                return Ok(());
            }
        }
        Err(TimeError::NoConvergence {
            time_s: t,
            laws: self.laws.iter().map(|l| l.name.clone()).collect::<Vec<_>>().join(", "),
        })
    }

    /// f on the pieces `ws` holds: the laws without slope keep their piece's value, and
    /// (I − βE − γW)·f = α + β·e₀ + γ·v₀ over the others, by the factorisation. False if f is
    /// not finite.
    fn solve_on_pieces(
        &self,
        ws: &Workspace,
        (e0, v0): (&[f64], &[f64]),
        (ef, wf): (&[f64], &[f64]),
        f: &mut [f64],
    ) -> bool {
        let (nf, na) = (self.laws.len(), ws.na);
        for &i in &ws.fixed[..ws.nx] {
            f[i] = ws.line[i].0;
        }
        for &i in &ws.idle[..ws.ni] {
            f[i] = 0.0;
        }
        let mut rhs = [0.0; MAX_LAWS];
        for (a, r) in rhs.iter_mut().enumerate().take(na) {
            let i = ws.active[a];
            let (alpha, beta, gamma) = ws.line[i];
            *r = alpha + beta * e0[i] + gamma * v0[i];
            for &m in &ws.fixed[..ws.nx] {
                *r += (beta * ef[i * nf + m] + gamma * wf[i * nf + m]) * f[m];
            }
        }
        for a in 0..na {
            let row = &ws.inverse[a * na..(a + 1) * na];
            f[ws.active[a]] = dot(row, &rhs[..na]);
        }
        f.iter().all(|v| v.is_finite())
    }

    /// Sets `pieces` to those in force at the solution `f` (and keeps each law's extension and
    /// rate in `ws`); true if they stood, or if at a kink the solution sits on, where the
    /// pieces may flip, the residual is already rounding.
    fn settle(
        &self,
        ws: &mut Workspace,
        (e0, v0): (&[f64], &[f64]),
        (ef, wf): (&[f64], &[f64]),
        f: &[f64],
        pieces: &mut [f64],
    ) -> bool {
        let nf = self.laws.len();
        // over the laws that carry a force
        let mut carrying = [0usize; MAX_LAWS];
        let mut nc = 0;
        for (j, fj) in f.iter().enumerate() {
            if *fj != 0.0 {
                carrying[nc] = j;
                nc += 1;
            }
        }
        let at = |m: &[f64], i: usize| {
            let row = &m[i * nf..(i + 1) * nf];
            carrying[..nc].iter().map(|&j| row[j] * f[j]).sum::<f64>()
        };
        let ext = |i: usize| {
            let (reads_e, reads_v) = self.reads[i];
            let e = if reads_e { e0[i] + at(ef, i) } else { 0.0 };
            let v = if reads_v { v0[i] + at(wf, i) } else { 0.0 };
            (e, v)
        };
        let mut stood = true;
        for (i, p) in pieces.iter_mut().enumerate() {
            let (e, v) = ext(i);
            ws.ev[i] = (e, v);
            // a piece is a small integer, held exactly in the state's f64
            let new = self.laws[i].piece(e, v);
            stood &= new == *p as usize;
            *p = new as f64;
        }
        stood
            || (0..nf).all(|i| {
                let (e, v) = ext(i);
                (f[i] - self.laws[i].eval(e, v).f).abs() <= self.tol[i]
            })
    }

    /// ṡ of the first-order part of state `x` (with its laws' forces), inputs `u`, rates `du`.
    pub fn rate(&self, x: &[f64], u: &[f64], du: &[f64], xdot: &mut [f64]) {
        let (ns, nu, nf) = (self.ns, self.nu, self.laws.len());
        let (s, f) = (&x[..ns], &x[ns..ns + nf]);
        let rows = self.a.data().chunks_exact(ns);
        let inputs = self.b_u.data().chunks_exact(nu).zip(self.b_v.data().chunks_exact(nu));
        for (xd, (a, (bu, bv))) in xdot.iter_mut().zip(rows.zip(inputs)) {
            *xd = dot(a, s) + dot(bu, u) + dot(bv, du);
        }
        add_columns(xdot, &self.bf, f, nf);
    }

    /// The rows `rows` of ṡ ([`NonlinearHold::rate`]), into the same rows of `xdot`; the
    /// others are left as they are.
    pub fn rate_rows(&self, rows: &[usize], x: &[f64], u: &[f64], du: &[f64], xdot: &mut [f64]) {
        let (ns, nu, nf) = (self.ns, self.nu, self.laws.len());
        let (s, f) = (&x[..ns], &x[ns..ns + nf]);
        let (a, bu, bv) = (self.a.data(), self.b_u.data(), self.b_v.data());
        for &k in rows {
            let mut v = dot(&a[k * ns..(k + 1) * ns], s)
                + dot(&bu[k * nu..(k + 1) * nu], u)
                + dot(&bv[k * nu..(k + 1) * nu], du);
            for (j, fj) in f.iter().enumerate().take(nf) {
                if *fj != 0.0 {
                    v += fj * self.bf[j * ns + k];
                }
            }
            xdot[k] = v;
        }
    }

    /// Each law's reported value ([`Law::reported`]) at state `x`, the state the last
    /// [`NonlinearHold::start`] or [`NonlinearHold::step_at`] with `ws` gave: its forces from
    /// the state, its rates from `ws` (as the step found them).
    pub fn reported(&self, ws: &Workspace, x: &[f64], out: &mut [f64]) {
        let (ns, nf) = (self.ns, self.laws.len());
        let f = &x[ns..ns + nf];
        for (i, o) in out.iter_mut().enumerate().take(nf) {
            *o = self.laws[i].reported(f[i], ws.ev[i].1);
        }
    }

    /// One step at time `t` (s): [`Integrator::step`] with the time for errors.
    ///
    /// # Errors
    /// [`TimeError::NoConvergence`] if Newton's method does not converge.
    pub fn step_at(
        &self,
        ws: &mut Workspace,
        t: f64,
        x: &[f64],
        u: &[f64],
        un: &[f64],
        next: &mut [f64],
    ) -> Result<()> {
        let (ns, nu, nf) = (self.ns, self.nu, self.laws.len());
        let (s, f) = (&x[..ns], &x[ns..ns + nf]);
        let (ns_next, rest) = next.split_at_mut(ns);
        let (f_next, p_next) = rest.split_at_mut(nf);
        self.lin.step(s, u, un, ns_next)?;
        if nf == 0 {
            return Ok(());
        }
        add_columns(ns_next, &self.p_minus_q, f, nf);
        let h = self.lin.dt();
        let mut du = [0.0; MAX_INPUTS];
        for ((d, a), b) in du.iter_mut().zip(un).zip(u) {
            *d = (a - b) / h;
        }
        let (mut e0, mut v0) = ([0.0; MAX_LAWS], [0.0; MAX_LAWS]);
        self.affine(ns_next, un, &du[..nu], &mut e0[..nf], &mut v0[..nf]);
        f_next.copy_from_slice(f);
        p_next.copy_from_slice(&x[ns + nf..]);
        let affine = (&e0[..nf], &v0[..nf]);
        self.solve(ws, t + h, affine, (&self.ef, &self.wf), f_next, p_next)?;
        add_columns(ns_next, &self.qf, f_next, nf);
        Ok(())
    }
}

impl Integrator for NonlinearHold {
    fn dt(&self) -> f64 {
        self.lin.dt()
    }

    fn step(&self, x: &[f64], u: &[f64], un: &[f64], next: &mut [f64]) -> Result<()> {
        self.step_at(&mut Workspace::default(), 0.0, x, u, un, next)
    }
}
