//! The assembled system M ẍ + C ẋ + K x (+ condensed Maxwell terms) = K_r u + C_r u̇, and its
//! harmonic response frequency after frequency.

use crate::element::{AssembledElement, Dof};
use crate::{ModelError, Result};
use ride_solver::{C64, Matrix, SweepSolver};

/// A condensed Maxwell element: `Z(ω)·g·gᵀ` enters D(ω) and `−Z(ω)·g·grᵀ` the input matrix.
#[derive(Debug, Clone, PartialEq)]
pub struct MaxwellTerm {
    /// Damping, N·s/m.
    pub c: f64,
    /// Series stiffness, N/m.
    pub k: f64,
    /// Deflection coefficients over the DOFs.
    pub g: Vec<f64>,
    /// Deflection coefficients over the road inputs.
    pub gr: Vec<f64>,
}

impl MaxwellTerm {
    /// The complex stiffness `Z(ω) = jωc·k/(k + jωc)`, N/m.
    pub fn impedance(&self, omega: f64) -> C64 {
        let jwc = C64::new(0.0, omega * self.c);
        jwc * self.k / (jwc + self.k)
    }
}

/// An assembled linear system M ẍ + C ẋ + K x (+ condensed Maxwell terms) = K_r u + C_r u̇ driven
/// by the road displacements u.
#[derive(Debug, Clone)]
pub struct System {
    pub(crate) dofs: Vec<Dof>,
    pub(crate) road: Vec<String>,
    pub(crate) physical: usize,
    pub(crate) m: Matrix<f64>,
    pub(crate) c: Matrix<f64>,
    pub(crate) k: Matrix<f64>,
    pub(crate) kr: Matrix<f64>,
    pub(crate) cr: Matrix<f64>,
    pub(crate) maxwell: Vec<MaxwellTerm>,
    pub(crate) elements: Vec<AssembledElement>,
}

impl System {
    /// Every element as it was stamped, in the builder's order, with its deflection over this
    /// system's DOFs ([`AssembledElement`]).
    pub fn elements(&self) -> &[AssembledElement] {
        &self.elements
    }
    /// The element called `name`.
    pub fn element(&self, name: &str) -> Option<&AssembledElement> {
        self.elements.iter().find(|e| e.name == name)
    }
    /// All DOFs, the physical ones first, then the massless Maxwell nodes (explicit form only).
    pub fn dofs(&self) -> &[Dof] {
        &self.dofs
    }
    /// Number of DOFs the builder declared (without explicit Maxwell nodes).
    pub fn physical_dofs(&self) -> usize {
        self.physical
    }
    /// Index of the DOF called `name`.
    pub fn dof_index(&self, name: &str) -> Option<usize> {
        self.dofs.iter().position(|d| d.name == name)
    }
    /// Names of the road inputs.
    pub fn road_inputs(&self) -> &[String] {
        &self.road
    }
    /// Mass matrix, kg and kg·m².
    pub fn mass(&self) -> &Matrix<f64> {
        &self.m
    }
    /// Frequency-independent damping matrix.
    pub fn damping(&self) -> &Matrix<f64> {
        &self.c
    }
    /// Frequency-independent stiffness matrix.
    pub fn stiffness(&self) -> &Matrix<f64> {
        &self.k
    }
    /// Road-input stiffness matrix K_r (DOFs × road inputs): the force K_r·u of road displacements.
    pub fn road_stiffness(&self) -> &Matrix<f64> {
        &self.kr
    }
    /// Road-input damping matrix C_r: the force C_r·u̇ of road velocities.
    pub fn road_damping(&self) -> &Matrix<f64> {
        &self.cr
    }
    /// Condensed Maxwell elements (empty in the explicit form).
    pub fn maxwell_terms(&self) -> &[MaxwellTerm] {
        &self.maxwell
    }

    /// The static displacement of every DOF under gravity ([`crate::GRAVITY`] on every
    /// translational inertia, down): K·x = −g·m. Maxwell elements carry no static load
    /// (Z(0) = 0, a damper in series), so the condensed form's K is the static stiffness.
    ///
    /// # Errors
    /// [`ModelError::Linear`] if K is singular (a model not held up by its springs).
    pub fn static_displacement(&self) -> Result<Vec<f64>> {
        let n = self.dofs.len();
        let f: Vec<f64> = self
            .dofs
            .iter()
            .map(|d| if d.unit == crate::Unit::Metre { -crate::GRAVITY * d.inertia } else { 0.0 })
            .collect();
        let kinv = ride_solver::inverse(&self.k)
            .map_err(|reason| ModelError::Linear { stage: "static equilibrium", reason })?;
        Ok((0..n).map(|i| (0..n).map(|j| kinv[(i, j)] * f[j]).sum()).collect())
    }

    /// Effective damping C(ω) and stiffness K(ω) with the condensed Maxwell terms included:
    /// `C(ω) = C + Σ Im Z/ω · g gᵀ`, `K(ω) = K + Σ Re Z · g gᵀ` (eq. 5 of the paper).
    pub fn effective_matrices(&self, omega: f64) -> (Matrix<f64>, Matrix<f64>) {
        let mut c = self.c.clone();
        let mut k = self.k.clone();
        for t in &self.maxwell {
            let z = t.impedance(omega);
            let n = self.dofs.len();
            for i in 0..n {
                for j in 0..n {
                    let gg = t.g[i] * t.g[j];
                    k[(i, j)] += z.re * gg;
                    if omega > 0.0 {
                        c[(i, j)] += z.im / omega * gg;
                    } else {
                        c[(i, j)] += t.c * gg;
                    }
                }
            }
        }
        (c, k)
    }

    /// Writes D(ω) = K − ω²M + jωC + Σ Z_m(ω) g gᵀ into `d` (n × n), without allocating.
    pub fn dynamic_matrix_into(&self, omega: f64, d: &mut Matrix<C64>) {
        let n = self.dofs.len();
        let w2 = omega * omega;
        let (k, m, c) = (self.k.data(), self.m.data(), self.c.data());
        for (idx, out) in d.data_mut().iter_mut().enumerate() {
            *out = C64::new(k[idx] - w2 * m[idx], omega * c[idx]);
        }
        let dd = d.data_mut();
        for t in &self.maxwell {
            let z = t.impedance(omega);
            for (i, gi) in t.g.iter().enumerate() {
                if *gi == 0.0 {
                    continue;
                }
                for (j, gj) in t.g.iter().enumerate() {
                    dd[i * n + j] += z * (gi * gj);
                }
            }
        }
    }

    /// Writes the input matrix B(ω) (n × road inputs) with D(ω) X = B(ω) u into `f`.
    pub fn input_matrix_into(&self, omega: f64, f: &mut Matrix<C64>) {
        let (n, nr) = (self.dofs.len(), self.road.len());
        for i in 0..n {
            for w in 0..nr {
                f[(i, w)] = C64::new(self.kr[(i, w)], omega * self.cr[(i, w)]);
            }
        }
        for t in &self.maxwell {
            let z = t.impedance(omega);
            for i in 0..n {
                for w in 0..nr {
                    f[(i, w)] -= z * (t.g[i] * t.gr[w]);
                }
            }
        }
    }
}

/// Harmonic response of a [`System`], frequency after frequency, with every buffer reused.
#[derive(Debug)]
pub struct Harmonic<'a> {
    system: &'a System,
    solver: SweepSolver,
    d: Matrix<C64>,
    f: Matrix<C64>,
    x: Matrix<C64>,
}

impl<'a> Harmonic<'a> {
    /// Allocates the buffers for `system`.
    pub fn new(system: &'a System) -> Self {
        let (n, nr) = (system.dofs.len(), system.road.len());
        Self {
            system,
            solver: SweepSolver::new(n, nr),
            d: Matrix::zeros(n, n),
            f: Matrix::zeros(n, nr),
            x: Matrix::zeros(n, nr),
        }
    }

    /// The system this response belongs to.
    pub fn system(&self) -> &'a System {
        self.system
    }

    /// The receptance H(ω) (DOFs × road inputs): column w is the complex response of every DOF
    /// to a unit road displacement (1 m) at input w, in m/m or rad/m. `omega` is in rad/s.
    ///
    /// # Errors
    /// [`ModelError::Solve`] when D(ω) is singular or not finite.
    pub fn receptance(&mut self, omega: f64) -> Result<&Matrix<C64>> {
        self.system.dynamic_matrix_into(omega, &mut self.d);
        self.system.input_matrix_into(omega, &mut self.f);
        self.solver.solve_into(&self.d, &self.f, &mut self.x).map_err(|source| {
            ModelError::Solve { freq_hz: omega / (2.0 * std::f64::consts::PI), reason: source }
        })?;
        Ok(&self.x)
    }
}
