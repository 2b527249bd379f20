//! Time integrators: one step h of the first-order system ṡ = A·s + B_u·u + B_v·u̇
//! (`ride_model::first_order`), from the state at t to the state at t + h, with the road input
//! known at both ends of the step and held linear between them (first-order hold).
//!
//! [`Integrator`] is the small interface a run steps through. [`ExactHold`] is the exact
//! discretisation of the linear system: with the input linear over the step,
//! s_{k+1} = Φ·s_k + Γ₀B_u·u_k + (Γ₁B_u + Γ₀B_v/h)·(u_{k+1} − u_k), where Φ = e^{Ah},
//! Γ₀ = ∫₀ʰ e^{Aτ}dτ and Γ₁ = ∫₀ʰ e^{A(h−τ)}τ/h dτ come from one exponential of a block
//! matrix (`ride_solver::hold_integrals`, Van Loan's method), which holds for any A, a
//! defective one included. A profile sampled at a multiple of V·h is reproduced exactly, so
//! halving h changes nothing but rounding.
//!
//! The nonlinear integrator ([`super::nonlinear`]) keeps this one as its linear part and adds
//! the laws' forces through [`ExactHold::forced`].

use crate::Result;
use ride_model::{FirstOrder, Matrix};

/// One step of a time integrator (module docs).
pub trait Integrator: Send + Sync {
    /// The step h, s.
    fn dt(&self) -> f64;

    /// Writes into `next` the state at t + h from the state `x` at t and the road inputs `u` at
    /// t and `un` at t + h (m).
    ///
    /// # Errors
    /// An integrator that iterates (a nonlinear one) returns the reason it did not converge.
    fn step(&self, x: &[f64], u: &[f64], un: &[f64], next: &mut [f64]) -> Result<()>;
}

/// The exact discretisation of a linear first-order system under a first-order hold of the
/// road input (module docs): Φ, P = Γ₀B_u and Q = Γ₁B_u + Γ₀B_v/h.
#[derive(Debug, Clone)]
pub struct ExactHold {
    phi: Matrix<f64>,
    p: Matrix<f64>,
    q: Matrix<f64>,
    g0: Matrix<f64>,
    g1: Matrix<f64>,
    dt: f64,
}

impl ExactHold {
    /// Discretises `fo` with step `h` (s): Φ, Γ₀ and Γ₁ from one block exponential
    /// ([`ride_solver::hold_integrals`], Van Loan), which needs no eigen-decomposition and so
    /// holds for a defective A as for any other.
    ///
    /// # Errors
    /// [`ride_core::Error::Solve`] when the state matrix is not finite or the exponential fails.
    pub fn new(fo: &FirstOrder, h: f64) -> Result<Self> {
        let (b_u, b_v) = (&fo.b_u, &fo.b_v);
        let n = fo.a.nrows();
        let hold = ride_solver::hold_integrals(&fo.a, h)?;
        let (phi, g0, g1) = (hold.phi, hold.gamma0, hold.gamma1);
        let (g0bu, g1bu, g0bv) = (g0.matmul(b_u), g1.matmul(b_u), g0.matmul(b_v));
        let q = Matrix::from_fn(n, b_u.ncols(), |i, j| g1bu[(i, j)] + g0bv[(i, j)] / h);
        Ok(Self { phi, p: g0bu, q, g0, g1, dt: h })
    }

    /// For forces entering as ṡ = … + B·f with f held linear over the step: (Γ₀B, Γ₁B), so
    /// that the step adds Γ₀B·f_k + Γ₁B·(f_{k+1} − f_k).
    pub fn forced(&self, b: &Matrix<f64>) -> (Matrix<f64>, Matrix<f64>) {
        (self.g0.matmul(b), self.g1.matmul(b))
    }
}

impl Integrator for ExactHold {
    fn dt(&self) -> f64 {
        self.dt
    }

    fn step(&self, x: &[f64], u: &[f64], un: &[f64], next: &mut [f64]) -> Result<()> {
        // row by row over the row-major data: the same sums in the same order as indexing
        // (i, j), without a bounds check per entry
        let (ns, nu) = (x.len(), u.len());
        let rows = self.phi.data().chunks_exact(ns).zip(self.p.data().chunks_exact(nu));
        for ((n, (phi, p)), q) in next.iter_mut().zip(rows).zip(self.q.data().chunks_exact(nu)) {
            *n = dot(phi, x)
                + p.iter()
                    .zip(q)
                    .zip(u.iter().zip(un))
                    .map(|((p, q), (u, un))| p * u + q * (un - u))
                    .sum::<f64>();
        }
        Ok(())
    }
}

/// Σ a_j·b_j in index order.
pub(crate) fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_state_matches_the_closed_form() {
        // ṡ = −a·s + b·u with u linear over the step: s(h) = e^{−ah}s₀ + b∫₀ʰe^{−a(h−τ)}u(τ)dτ
        let (a, b, h) = (3.0, 2.0, 0.01);
        let fo = FirstOrder {
            a: Matrix::from_fn(1, 1, |_, _| -a),
            b_u: Matrix::from_fn(1, 1, |_, _| b),
            b_v: Matrix::zeros(1, 1),
            q: vec![],
            r: vec![],
        };
        let int = ExactHold::new(&fo, h).unwrap();
        let (s0, u0, u1) = (0.4, 0.1, 0.3);
        let mut next = [0.0];
        int.step(&[s0], &[u0], &[u1], &mut next).unwrap();
        // closed form of the convolution with u(τ) = u0 + (u1 − u0)τ/h
        let e = (-a * h).exp();
        let forced = b * (u0 * (1.0 - e) / a + (u1 - u0) / h * (h / a - (1.0 - e) / (a * a)));
        let exact = e * s0 + forced;
        assert!((next[0] - exact).abs() < 1e-14 * exact.abs(), "{} vs {exact}", next[0]);
        assert!((int.dt() - h).abs() < 1e-18);
    }

    #[test]
    fn the_block_exponential_agrees_with_the_eigen_decomposition_on_the_full_vehicle() {
        // an independent formulation: Φ, Γ₀, Γ₁ as V·f(Λ)·V⁻¹ with f(λ) = e^{λh},
        // (e^{λh} − 1)/λ and (e^{λh} − 1 − λh)/(λ²h), on Table 4's 10-DOF car (diagonalisable)
        use ride_model::{C64, FullVehicleParams, MaxwellForm};
        let car = FullVehicleParams::table4(0.2, 0.15).check().unwrap();
        let fo = ride_model::first_order(&car.assemble(MaxwellForm::Explicit).unwrap()).unwrap();
        let h = 1e-3;
        let int = ExactHold::new(&fo, h).unwrap();
        let evd = ride_solver::eigen(&fo.a).unwrap();
        let (lam, v) = (evd.values(), evd.vectors());
        let n = fo.a.nrows();
        let eye = Matrix::from_fn(n, n, |i, j| C64::new(if i == j { 1.0 } else { 0.0 }, 0.0));
        let vinv = ride_solver::solve(v, &eye).unwrap();
        let f = |g: &dyn Fn(C64) -> C64| -> Matrix<f64> {
            Matrix::from_fn(n, n, |i, j| {
                (0..n).map(|k| v[(i, k)] * g(lam[k]) * vinv[(k, j)]).sum::<C64>().re
            })
        };
        let phi = f(&|l| (l * h).exp());
        let g0 = f(&|l| ((l * h).exp() - 1.0) / l);
        let g1 = f(&|l| ((l * h).exp() - 1.0 - l * h) / (l * l * h));
        for (name, got, want) in [("Φ", &int.phi, &phi), ("Γ₀", &int.g0, &g0), ("Γ₁", &int.g1, &g1)]
        {
            let scale = want.max_abs();
            let worst = (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|(i, j)| (got[(i, j)] - want[(i, j)]).abs())
                .fold(0.0, f64::max);
            assert!(worst <= 1e-10 * scale, "{name}: {worst:e} of {scale:e}");
        }
    }
}
