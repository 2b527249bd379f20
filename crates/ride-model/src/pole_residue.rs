//! The pole–residue (modal) form of one DOF's harmonic response, computed once per design.
//!
//! With the first-order form ṡ = A·s + B_u·u + B_v·u̇ ([`crate::first_order`]) and A = V·Λ·V⁻¹,
//! the response of state i to road input j at ω is
//!
//! ```text
//! H_ij(ω) = Σ_k V_ik · (V⁻¹·(B_u + jω·B_v))_kj / (jω − λ_k) = Σ_k (r_kj + jω·s_kj) / (jω − λ_k)
//! ```
//!
//! so a frequency costs O(states) instead of an O(n³) factorisation. It is only as good as V is
//! well conditioned: [`PoleResidue::new`] returns `None` (use the direct solve) when the
//! eigenvectors' condition number ‖V‖₁·‖V⁻¹‖₁ exceeds [`MAX_CONDITION`] or when V·Λ·V⁻¹ does not
//! reproduce A to [`MAX_RECONSTRUCTION`] relative.
//!
//! Accuracy: against the direct solve, relative to each DOF's largest response, 2.1e-14 on
//! Table 4 and at worst 3.1e-13 on 400 random vehicles (`crates/ride-model/tests/it/models.rs`).
//! That rests on [`ride_solver::diagonalize`] balancing the state matrix first: unbalanced, the
//! eigenvalues' rounding of about ε·‖A‖ (‖A‖ ≈ k_t/m_u) gave up to 1.6e-10 on the slow modes.

use crate::assembly::System;
use crate::channels::{Channel, Term};
use crate::modal::first_order;
use crate::{ModelError, Result};
use ride_solver::{C64, Dual, Matrix, PoleSum, PoleSums, Scalar, diagonalize, modulus};

/// The largest condition number of the eigenvectors accepted (‖V‖₁·‖V⁻¹‖₁).
pub const MAX_CONDITION: f64 = 1e8;

/// The largest relative error of V·Λ·V⁻¹ against A accepted.
pub const MAX_RECONSTRUCTION: f64 = 1e-11;

/// A channel's receptance to one road input, t₀ + t₁s + t₂s² + Σ_k ρ_k/(s − λ_k) on the poles of
/// its [`ModalReceptance`]; on [`Dual`] scalars ([`ModalTangent`]), with their derivatives.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelForm<T: Scalar = C64> {
    /// [t₀, t₁, t₂].
    pub poly: [T; 3],
    /// ρ_k, one per pole.
    pub residues: Vec<T>,
}

impl<T: Scalar> ChannelForm<T> {
    /// The receptance at `s` on `poles`.
    pub fn eval(&self, poles: &[T], s: C64) -> T {
        let s = T::from(s);
        let p = self.poly[0] + s * (self.poly[1] + s * self.poly[2]);
        p + poles.iter().zip(&self.residues).map(|(l, r)| *r / (s - *l)).sum::<T>()
    }
}

/// One DOF's response to every road input, in pole–residue form.
#[derive(Debug, Clone, PartialEq)]
pub struct PoleResidue {
    poles: Vec<C64>,
    /// `r[k * inputs + j]`: the residue of pole k for input j (the B_u part).
    r: Vec<C64>,
    /// `s[k * inputs + j]`: the jω-proportional part (the B_v part).
    s: Vec<C64>,
    inputs: usize,
    condition: f64,
    /// One SIMD pole sum per input, for evaluation.
    sums: Vec<PoleSum>,
}

/// A first-order form's checked decomposition A = V·Λ·W with W = V⁻¹, and W·B_u, W·B_v.
#[derive(Debug, Clone)]
struct Decomposition {
    /// The massed DOF of each position state.
    q: Vec<usize>,
    poles: Vec<C64>,
    v: Matrix<C64>,
    /// V⁻¹.
    w: Matrix<C64>,
    wb_u: Matrix<C64>,
    wb_v: Matrix<C64>,
    condition: f64,
}

impl Decomposition {
    /// The decomposition of `sys`'s first-order form, or `None` when it cannot be trusted.
    fn new(sys: &System) -> Result<Option<Self>> {
        let fo = first_order(sys)?;
        let Ok(d) = diagonalize(&fo.a) else { return Ok(None) };
        let condition = d.condition();
        // NaN fails both comparisons
        if !(condition <= MAX_CONDITION && d.reconstruction() <= MAX_RECONSTRUCTION) {
            return Ok(None);
        }
        let (Ok(wb_u), Ok(wb_v)) = (d.inverse_times(&fo.b_u), d.inverse_times(&fo.b_v)) else {
            return Ok(None);
        };
        let (poles, v, w) = d.into_parts();
        Ok(Some(Self { q: fo.q, poles, v, w, wb_u, wb_v, condition }))
    }

    /// The state of massed DOF `dof`.
    fn state(&self, dof: usize) -> Result<usize> {
        self.q.iter().position(|&d| d == dof).ok_or(ModelError::NotMassed { dof })
    }

    /// The eigen-sensitivities along a change `da` of A: λ_k′ = F_kk and Q with
    /// Q_lk = F_lk/(λ_k − λ_l) (Q_kk = 0), F = W·A′·V, both row-major; `None` when two poles lie
    /// within 1e-6 of the largest pole's modulus of each other ([`ModalReceptance::tangent`]).
    fn sensitivities(&self, da: &Matrix<f64>) -> Option<(Vec<C64>, Vec<C64>)> {
        let (n, lam) = (self.poles.len(), &self.poles);
        let scale = lam.iter().fold(0.0_f64, |m, l| m.max(modulus(*l)));
        let zero = C64::new(0.0, 0.0);
        // G = A′·V, then F = W·G, row-major
        let mut g = vec![zero; n * n];
        for i in 0..n {
            for m in 0..n {
                let a = da[(i, m)];
                if a != 0.0 {
                    for k in 0..n {
                        g[i * n + k] += self.v[(m, k)] * a;
                    }
                }
            }
        }
        let mut q = vec![zero; n * n];
        for k in 0..n {
            for i in 0..n {
                let w = self.w[(k, i)];
                for l in 0..n {
                    q[k * n + l] += w * g[i * n + l];
                }
            }
        }
        let dlam: Vec<C64> = (0..n).map(|k| q[k * n + k]).collect();
        for l in 0..n {
            for k in 0..n {
                let gap = lam[k] - lam[l];
                q[l * n + k] = if l == k {
                    zero
                } else if modulus(gap) > 1e-6 * scale {
                    q[l * n + k] / gap
                } else {
                    return None;
                };
            }
        }
        Some((dlam, q))
    }

    /// The residues of `state`: `(r, s)` with `r[k * inputs + j] = V_state,k·(W·B_u)_kj`.
    fn residues(&self, state: usize) -> (Vec<C64>, Vec<C64>) {
        let (n, inputs) = (self.poles.len(), self.wb_u.ncols());
        let mut r = Vec::with_capacity(n * inputs);
        let mut s = Vec::with_capacity(n * inputs);
        for k in 0..n {
            for j in 0..inputs {
                r.push(self.v[(state, k)] * self.wb_u[(k, j)]);
                s.push(self.v[(state, k)] * self.wb_v[(k, j)]);
            }
        }
        (r, s)
    }
}

impl PoleResidue {
    /// The pole–residue form of DOF `dof` (an index of `sys`, a massed DOF) of an
    /// explicit-form system, or `None` when the eigenvectors are too ill-conditioned to trust
    /// (the module docs), so that the caller uses the direct solve.
    ///
    /// # Errors
    /// As [`crate::modes`], and [`ModelError::NotMassed`] for a DOF that is not massed.
    pub fn new(sys: &System, dof: usize) -> Result<Option<Self>> {
        let Some(d) = Decomposition::new(sys)? else {
            // the DOF must still be a massed one, decomposition or not
            first_order(sys)?
                .q
                .iter()
                .position(|&q| q == dof)
                .ok_or(ModelError::NotMassed { dof })?;
            return Ok(None);
        };
        let (r, s) = d.residues(d.state(dof)?);
        Ok(Some(Self::from_parts(d.poles.clone(), r, s, d.wb_u.ncols(), d.condition)))
    }

    fn from_parts(
        poles: Vec<C64>,
        r: Vec<C64>,
        s: Vec<C64>,
        inputs: usize,
        condition: f64,
    ) -> Self {
        let column = |m: &[C64], j: usize| -> Vec<C64> {
            (0..poles.len()).map(|k| m[k * inputs + j]).collect()
        };
        let sums =
            (0..inputs).map(|j| PoleSum::new(&poles, &column(&r, j), &column(&s, j))).collect();
        Self { poles, r, s, inputs, condition, sums }
    }

    /// The form for one combined input: the inputs weighted by `weights` (one per input) and
    /// summed, so that a frequency costs one division per pole. `combine(w).response(ω, &[1])`
    /// equals `response(ω, w)`.
    pub fn combine(&self, weights: &[C64]) -> Self {
        let n = self.poles.len();
        let mix = |m: &[C64], k: usize| -> C64 {
            (0..self.inputs)
                .map(|j| m[k * self.inputs + j] * weights.get(j).copied().unwrap_or_default())
                .sum()
        };
        Self::from_parts(
            self.poles.clone(),
            (0..n).map(|k| mix(&self.r, k)).collect(),
            (0..n).map(|k| mix(&self.s, k)).collect(),
            1,
            self.condition,
        )
    }

    /// The eigenvectors' condition number ‖V‖₁·‖V⁻¹‖₁: the factor by which rounding errors may
    /// grow in this form.
    pub fn condition(&self) -> f64 {
        self.condition
    }

    /// The number of road inputs.
    pub fn inputs(&self) -> usize {
        self.inputs
    }

    /// The DOF's response at `omega` (rad/s) to the road inputs `u` (one complex amplitude per
    /// input): Σ_j H_j(ω)·u_j. No allocation.
    pub fn response(&self, omega: f64, u: &[C64]) -> C64 {
        if let ([sum], [u0]) = (self.sums.as_slice(), u) {
            return sum.eval(omega) * u0;
        }
        self.sums.iter().zip(u).map(|(sum, uj)| sum.eval(omega) * uj).sum()
    }
}

/// The receptance of several DOFs to every road input (DOFs × inputs) in pole–residue form, from
/// one decomposition: what the random-road integrals evaluate per frequency. The entries share
/// their poles' reciprocals ([`PoleSums`]); [`ModalReceptance::receptance`] writes into a reused
/// matrix, allocating nothing.
///
/// Its error is relative to each entry's largest response over frequency (the module docs), so
/// it suits integrals and peaks; an entry far below its peak (a rotation at 100 Hz) is only good
/// to that absolute error, and per-frequency outputs use the direct solve.
#[derive(Debug, Clone)]
pub struct ModalReceptance {
    /// `r[o]`, `s[o]`: the residues of output o = row·inputs + input ([`Decomposition::residues`]).
    r: Vec<Vec<C64>>,
    s: Vec<Vec<C64>>,
    /// What [`ModalReceptance::channel_form`] reads of each entry.
    entries: Entries<C64>,
    inputs: usize,
    /// The decomposition (its poles are every entry's) and the state of each row.
    decomposition: Decomposition,
    states: Vec<usize>,
    /// The SIMD sums of [`ModalReceptance::receptance`], built on its first call: the closed
    /// forms of [`ModalReceptance::channel_form`] never need them.
    sums: Option<PoleSums>,
    scratch: Vec<f64>,
    x: Matrix<C64>,
}

impl ModalReceptance {
    /// The form for DOFs `dofs` (indices of the explicit-form system `sys`, massed DOFs): row i
    /// of the receptance is `dofs[i]`. `None` when the decomposition cannot be trusted.
    ///
    /// # Errors
    /// As [`PoleResidue::new`].
    pub fn new(sys: &System, dofs: &[usize]) -> Result<Option<Self>> {
        let Some(d) = Decomposition::new(sys)? else { return Ok(None) };
        let inputs = d.wb_u.ncols();
        let (mut rs, mut ss) = (Vec::new(), Vec::new());
        let states = dofs.iter().map(|&dof| d.state(dof)).collect::<Result<Vec<_>>>()?;
        let n = d.poles.len();
        // the entries of Decomposition::residues, one vector per (state, input)
        for &state in &states {
            for j in 0..inputs {
                let col = |wb: &Matrix<C64>| -> Vec<C64> {
                    (0..n).map(|k| d.v[(state, k)] * wb[(k, j)]).collect()
                };
                rs.push(col(&d.wb_u));
                ss.push(col(&d.wb_v));
            }
        }
        let x = Matrix::zeros(dofs.len(), inputs);
        let entries = Entries::new(&d.poles, &rs, &ss);
        Ok(Some(Self {
            r: rs,
            s: ss,
            entries,
            inputs,
            decomposition: d,
            states,
            sums: None,
            scratch: vec![],
            x,
        }))
    }

    /// The poles λ_k shared by every entry, 1/s.
    pub fn poles(&self) -> &[C64] {
        &self.decomposition.poles
    }

    /// `channel`'s receptance to road input `input` in pole–residue form (its terms' rows are
    /// this form's rows). With each entry H(s) = D + Σ_k a_k/(s − λ_k), a_k = r_k + λ_k·s_k and
    /// D = Σ_k s_k, a term c(s)·H(s) splits as Σ_k a_k·c(λ_k)/(s − λ_k) plus the polynomial
    /// c(s)·D + Σ_k a_k·(c₁ + c₂·(s + λ_k)), since c(s) − c(λ) = (s − λ)(c₁ + c₂(s + λ)).
    /// `None` for an input or row out of range.
    pub fn channel_form(&self, channel: &Channel, input: usize) -> Option<ChannelForm> {
        let terms = channel.terms.iter().map(|(t, c)| (*t, c.map(|c| C64::new(c, 0.0))));
        form_of(&self.decomposition.poles, &self.entries, self.inputs, terms, input)
    }

    /// This form's derivative along a change of its first-order form ṡ = A·s + B_u·u + B_v·u̇
    /// ([`crate::first_order`]) whose derivatives are `da`, `db_u`, `db_v`: the poles' and
    /// residues' derivatives by the eigen-sensitivities of the decomposition A = V·Λ·W. With
    /// F = W·A′·V, λ_k′ = F_kk, V′ = V·Q with Q_lk = F_lk/(λ_k − λ_l) (l ≠ k, Q_kk = 0: the
    /// residues V_ik·(W·B)_kj do not depend on how each eigenvector is scaled) and
    /// (W·B)′ = −Q·W·B + W·B′. `None` for matrices of the wrong shape, or when two poles lie
    /// within 1e-6 of the largest pole's modulus of each other, where these derivatives are not
    /// defined or not accurate (the caller then differences the whole form instead).
    pub fn tangent(
        &self,
        da: &Matrix<f64>,
        db_u: &Matrix<f64>,
        db_v: &Matrix<f64>,
    ) -> Option<ModalTangent> {
        let d = &self.decomposition;
        let (n, inputs) = (self.decomposition.poles.len(), self.inputs);
        let shape = |m: &Matrix<f64>, c: usize| m.nrows() == n && m.ncols() == c;
        if !(shape(da, n) && shape(db_u, inputs) && shape(db_v, inputs)) {
            return None;
        }
        let lam = &self.decomposition.poles;
        let (dlam, q) = d.sensitivities(da)?;
        let zero = C64::new(0.0, 0.0);
        // (W·B)′ = −Q·(W·B) + W·B′
        let wb_tangent = |wb: &Matrix<C64>, db: &Matrix<f64>| {
            Matrix::from_fn(n, inputs, |k, j| {
                let mut t = zero;
                for l in 0..n {
                    t += d.w[(k, l)] * db[(l, j)] - q[k * n + l] * wb[(l, j)];
                }
                t
            })
        };
        let (dwb_u, dwb_v) = (wb_tangent(&d.wb_u, db_u), wb_tangent(&d.wb_v, db_v));
        let (mut r, mut s) = (Vec::new(), Vec::new());
        for &state in &self.states {
            let dv: Vec<C64> =
                (0..n).map(|k| (0..n).map(|l| d.v[(state, l)] * q[l * n + k]).sum()).collect();
            for j in 0..inputs {
                let res = |wb: &Matrix<C64>, dwb: &Matrix<C64>| -> Vec<Dual> {
                    (0..n)
                        .map(|k| {
                            let v = d.v[(state, k)];
                            Dual::new(v * wb[(k, j)], dv[k] * wb[(k, j)] + v * dwb[(k, j)])
                        })
                        .collect()
                };
                r.push(res(&d.wb_u, &dwb_u));
                s.push(res(&d.wb_v, &dwb_v));
            }
        }
        let poles: Vec<Dual> = lam.iter().zip(&dlam).map(|(l, dl)| Dual::new(*l, *dl)).collect();
        let entries = Entries::new(&poles, &r, &s);
        Some(ModalTangent { poles, entries, inputs })
    }

    /// The receptance at `omega` (rad/s): entry (i, j) is DOF `dofs[i]`'s response to a unit
    /// displacement of road input j. Not finite only if ω sits exactly on an undamped pole.
    pub fn receptance(&mut self, omega: f64) -> &Matrix<C64> {
        let sums = self
            .sums
            .get_or_insert_with(|| PoleSums::new(&self.decomposition.poles, &self.r, &self.s));
        self.scratch.resize(sums.scratch_len(), 0.0);
        sums.eval_into(omega, &mut self.scratch, self.x.data_mut());
        &self.x
    }
}

/// A [`ModalReceptance`] with the derivatives of its poles and residues along one parameter
/// ([`ModalReceptance::tangent`]).
#[derive(Debug, Clone)]
pub struct ModalTangent {
    poles: Vec<Dual>,
    entries: Entries<Dual>,
    inputs: usize,
}

impl ModalTangent {
    /// The poles with their derivatives.
    pub fn poles(&self) -> &[Dual] {
        &self.poles
    }

    /// As [`ModalReceptance::channel_form`], with derivatives: `slopes[t]` is the derivative of
    /// the coefficients of `channel`'s term t. `None` also when `slopes` has not one entry per
    /// term.
    pub fn channel_form(
        &self,
        channel: &Channel,
        slopes: &[[f64; 3]],
        input: usize,
    ) -> Option<ChannelForm<Dual>> {
        if slopes.len() != channel.terms.len() {
            return None;
        }
        let terms = channel.terms.iter().zip(slopes).map(|((t, c), dc)| {
            (*t, std::array::from_fn(|i| Dual::new(C64::new(c[i], 0.0), C64::new(dc[i], 0.0))))
        });
        form_of(&self.poles, &self.entries, self.inputs, terms, input)
    }
}

/// Each entry H(s) = D + Σ_k a_k/(s − λ_k) of a receptance with residues `r`, `s` (a_k = r_k +
/// λ_k·s_k, D = Σ_k s_k), and Σ_k a_k: what [`form_of`] reads of an entry, formed once per entry
/// rather than once per channel term.
#[derive(Debug, Clone)]
struct Entries<T> {
    a: Vec<Vec<T>>,
    d: Vec<T>,
    sum_a: Vec<T>,
}

impl<T: Scalar> Entries<T> {
    fn new(poles: &[T], r: &[Vec<T>], s: &[Vec<T>]) -> Self {
        let zero = T::from(C64::new(0.0, 0.0));
        let mut out = Self { a: vec![], d: vec![], sum_a: vec![] };
        for (r, s) in r.iter().zip(s) {
            let a: Vec<T> =
                poles.iter().zip(r).zip(s).map(|((lam, r), s)| *r + *lam * *s).collect();
            let mut sum_a = zero;
            for x in &a {
                sum_a += *x;
            }
            out.a.push(a);
            out.d.push(s.iter().copied().sum());
            out.sum_a.push(sum_a);
        }
        out
    }
}

/// [`ModalReceptance::channel_form`] on any scalar: the terms' coefficients given as `terms`.
fn form_of<T: Scalar>(
    poles: &[T],
    entries: &Entries<T>,
    inputs: usize,
    terms: impl Iterator<Item = (Term, [T; 3])>,
    input: usize,
) -> Option<ChannelForm<T>> {
    if input >= inputs {
        return None;
    }
    let zero = T::from(C64::new(0.0, 0.0));
    let mut poly = [zero; 3];
    let mut residues = vec![zero; poles.len()];
    for (term, c) in terms {
        match term {
            Term::Dof(i) => {
                let o = i.checked_mul(inputs)? + input;
                let (a, d, sum_a) = (entries.a.get(o)?, entries.d[o], entries.sum_a[o]);
                if c[1] == zero && c[2] == zero {
                    // a displacement term: c(λ) = c₀, and the polynomial gains a·0
                    for (res, a) in residues.iter_mut().zip(a) {
                        *res += *a * c[0];
                    }
                } else {
                    for ((res, lam), a) in residues.iter_mut().zip(poles).zip(a) {
                        *res += *a * (c[0] + *lam * (c[1] + *lam * c[2]));
                        poly[0] += *a * (c[1] + c[2] * *lam);
                    }
                }
                poly[0] += d * c[0];
                poly[1] += d * c[1] + sum_a * c[2];
                poly[2] += d * c[2];
            }
            Term::Road(w) if w == input => {
                for (p, ci) in poly.iter_mut().zip(c) {
                    *p += ci;
                }
            }
            Term::Road(_) => {}
        }
    }
    Some(ChannelForm { poly, residues })
}
