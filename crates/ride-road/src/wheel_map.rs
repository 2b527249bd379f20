//! The wheel map of eq. (10) and its pseudo-inverse.
//!
//! ```text
//!        ⎡ 1  −b/2   a/2 ⎤   front-left
//!    A = ⎢ 1   b/2   a/2 ⎥   rear-left          x = A·y,  y = [heave w, pitch ψ, roll γ]ᵀ
//!        ⎢ 1   b/2  −a/2 ⎥   rear-right
//!        ⎣ 1  −b/2  −a/2 ⎦   front-right
//! ```
//!
//! a is the track and b the wheelbase, both m. The columns of A are orthogonal, so
//! A⁺ = (AᵀA)⁻¹Aᵀ = diag(1/4, 1/b², 1/a²)·Aᵀ exactly; the toolkit computes A⁺ by SVD (a general
//! method) and the tests compare it with this closed form. The fourth pattern of four wheels,
//! warp (x₁ − x₂ + x₃ − x₄), is orthogonal to the range of A: it is what the decomposition leaves
//! over, returned as the residual x − A·y and never dropped.

use crate::pattern::Pattern;
use crate::{Result, positive};
use num_complex::Complex64 as C64;
use ride_solver::{Matrix, pseudo_inverse};

/// Eq. (10)'s map for one vehicle, with its pseudo-inverse.
#[derive(Debug, Clone, PartialEq)]
pub struct WheelMap {
    track: f64,
    wheelbase: f64,
    a: Matrix<f64>,
    pinv: Matrix<f64>,
}

/// Heave, pitch and roll of a set of four real wheel inputs, and what is left over.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Decomposition {
    /// Heave w, m.
    pub heave: f64,
    /// Pitch ψ, rad (positive lowers the front wheels).
    pub pitch: f64,
    /// Roll γ, rad (positive raises the left wheels).
    pub roll: f64,
    /// x − A·y, m: the warp part, per wheel.
    pub residual: [f64; 4],
    /// ‖x − A·y‖₂, m.
    pub residual_norm: f64,
}

/// Heave, pitch and roll of four complex wheel spectra at one frequency, and what is left over.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ComplexDecomposition {
    /// Heave, m.
    pub heave: C64,
    /// Pitch, rad.
    pub pitch: C64,
    /// Roll, rad.
    pub roll: C64,
    /// x − A·y, m, per wheel.
    pub residual: [C64; 4],
    /// ‖x − A·y‖₂, m.
    pub residual_norm: f64,
}

/// The largest track or wheelbase accepted, m.
pub const MAX_LENGTH: f64 = 1000.0;

impl WheelMap {
    /// The map for track `track` (a) and wheelbase `wheelbase` (b), both in m.
    ///
    /// # Errors
    /// [`crate::RoadError::Invalid`] unless both are finite and > 0.
    pub fn new(track: f64, wheelbase: f64) -> Result<Self> {
        for (name, v) in [("track", track), ("wheelbase", wheelbase)] {
            positive(name, v, "m")?;
            // a car's track and wheelbase are metres; 1e300 would leave the SVD nothing to resolve
            if v > MAX_LENGTH {
                return Err(crate::RoadError::Invalid {
                    name: name.into(),
                    value: v,
                    expected: format!("at most {MAX_LENGTH} m (a vehicle's dimension)"),
                });
            }
        }
        // column j is the sign pattern of motion j scaled by its lever arm: 1, b/2, a/2
        let arms = [1.0, wheelbase / 2.0, track / 2.0];
        let a = Matrix::from_fn(4, 3, |i, j| Pattern::MOTIONS[j].wheels()[i] * arms[j]);
        let pinv = pseudo_inverse(&a)?;
        Ok(Self { track, wheelbase, a, pinv })
    }

    /// Track a, m.
    pub fn track(&self) -> f64 {
        self.track
    }
    /// Wheelbase b, m.
    pub fn wheelbase(&self) -> f64 {
        self.wheelbase
    }
    /// A (4 × 3).
    pub fn matrix(&self) -> &Matrix<f64> {
        &self.a
    }
    /// A⁺ (3 × 4), computed by SVD.
    pub fn pseudo_inverse(&self) -> &Matrix<f64> {
        &self.pinv
    }

    /// Decomposes four real wheel displacements (m), wheel order FL, RL, RR, FR.
    pub fn decompose(&self, x: [f64; 4]) -> Decomposition {
        let y: Vec<f64> = (0..3).map(|i| (0..4).map(|j| self.pinv[(i, j)] * x[j]).sum()).collect();
        let back = self.compose(y[0], y[1], y[2]);
        let residual = [x[0] - back[0], x[1] - back[1], x[2] - back[2], x[3] - back[3]];
        let residual_norm = residual.iter().map(|r| r * r).sum::<f64>().sqrt();
        Decomposition { heave: y[0], pitch: y[1], roll: y[2], residual, residual_norm }
    }

    /// Decomposes four complex wheel spectra at one frequency.
    pub fn decompose_complex(&self, x: [C64; 4]) -> ComplexDecomposition {
        let y: Vec<C64> = (0..3).map(|i| (0..4).map(|j| x[j] * self.pinv[(i, j)]).sum()).collect();
        let back = self.compose_complex(y[0], y[1], y[2]);
        let residual = [x[0] - back[0], x[1] - back[1], x[2] - back[2], x[3] - back[3]];
        let residual_norm = residual.iter().map(|r| r.norm_sqr()).sum::<f64>().sqrt();
        ComplexDecomposition { heave: y[0], pitch: y[1], roll: y[2], residual, residual_norm }
    }

    /// The wheel displacements A·y of heave (m), pitch and roll (rad).
    pub fn compose(&self, heave: f64, pitch: f64, roll: f64) -> [f64; 4] {
        let y = [heave, pitch, roll];
        std::array::from_fn(|i| (0..3).map(|j| self.a[(i, j)] * y[j]).sum())
    }

    /// The complex wheel spectra A·y.
    pub fn compose_complex(&self, heave: C64, pitch: C64, roll: C64) -> [C64; 4] {
        let y = [heave, pitch, roll];
        std::array::from_fn(|i| (0..3).map(|j| y[j] * self.a[(i, j)]).sum())
    }
}

/// The unit warp pattern (x₁ − x₂ + x₃ − x₄)/2, orthogonal to the range of every wheel map.
pub const WARP: [f64; 4] = [0.5, -0.5, 0.5, -0.5];
