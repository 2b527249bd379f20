//! Vehicle-occupant models of `ride`: elements between points of rigid bodies, assembled into
//! mass, damping and stiffness matrices.
//!
//! The crate has three layers:
//!
//! 1. **Elements** ([`assembly`]). A degree of freedom (DOF) has a name and a unit. A *point* is a
//!    linear combination of DOFs and road inputs ([`Lin`]): on a rigid body with heave z, pitch θ
//!    and roll φ (ISO 8855: x forward, y left, z up) the point at (x, y) moves by
//!    `u = z − x·θ + y·φ`. Springs, viscous dampers and Maxwell elements (a damper in series with
//!    a spring, the top mount) join two points. [`ModelBuilder`] collects them and
//!    [`ModelBuilder::assemble`] validates them and stamps `k·g·gᵀ`, `c·g·gᵀ` into K and C. No
//!    matrix is typed in by hand.
//! 2. **Builders.** [`QuarterCarParams`] (3 DOF, Kelvin-Voigt or Maxwell corner, Tables 1–2 of
//!    the paper) and [`FullVehicleParams`] (10 DOF: body heave, pitch and roll, four wheel hops
//!    and a 3-DOF seat-occupant, Table 4). Parameters are plain serde structs; `check()` validates
//!    every field and returns the checked model, the only thing that can be assembled.
//! 3. **Analysis.** [`Harmonic`] solves (−ω²M + jωC + K + Σ Z_m(ω) g gᵀ) X = F(ω) per frequency
//!    without allocating; [`modes()`] computes natural frequencies from the first-order form, which
//!    handles the massless nodes of explicit Maxwell elements; [`calibrate()`] moves parameters until
//!    named modes hit target frequencies.
//!
//! A Maxwell element has two equivalent forms ([`MaxwellForm`]): *condensed*, a frequency-dependent
//! complex stiffness `Z(ω) = jωc·k_s/(k_s + jωc)` (eq. 5 of the paper), and *explicit*, a massless
//! node between damper and spring (the paper's appendix, x9…x12). Tests show that they agree.
//!
//! All quantities are SI: kg, kg·m², N/m, N·s/m, N·m/rad, N·m·s/rad, m, rad, Hz.
//!
//! # Example
//! ```
//! use ride_model::{QuarterCarParams, MaxwellForm, Harmonic};
//! let params = QuarterCarParams::table2(2000.0); // Table 2 with c = 2000 N·s/m
//! let system = params.check()?.assemble(MaxwellForm::Condensed)?;
//! let mut h = Harmonic::new(&system);
//! let x = h.receptance(2.0 * std::f64::consts::PI * 0.01)?; // 0.01 Hz: static limit
//! for dof in 0..3 {
//!     assert!((x[(dof, 0)].norm() - 1.0).abs() < 1e-3);
//! }
//! # Ok::<(), ride_model::ModelError>(())
//! ```
#![warn(rustdoc::broken_intra_doc_links)]

pub mod assembly;
pub mod calibrate;
pub mod channels;
pub mod contact;
mod corners;
mod element;
mod full_vehicle;
pub mod laws;
pub mod modal;
pub mod points;
pub mod pole_residue;
mod quarter_car;
mod system;
mod unit;

pub use assembly::{
    AssembledElement, Dof, ElementKind, Harmonic, Lin, MaxwellForm, ModelBuilder, RigidBody,
    System, Unit,
};
pub use calibrate::{CalibrationReport, calibrate};
pub use channels::{Channel, Quantity, Term};
pub use contact::{Envelope, TyreContact};
pub use full_vehicle::{
    Axle, AxleId, FullVehicle, FullVehicleParams, Geometry, RollBar, RollBarKind, RollBarLever,
    Seat, SprungBody,
};
pub use laws::{CornerLaws, DamperCurve, Law, LawKind, LawValue, Stop};
pub use modal::{FirstOrder, ModalAnalysis, Mode, RealRoot, first_order, modes};
pub use pole_residue::{ChannelForm, ModalReceptance, ModalTangent, PoleResidue};
pub use quarter_car::{Mass, QuarterCar, QuarterCarParams, Seat3, Suspension, Tyre};
pub use ride_solver::{C64, Matrix};
pub use unit::SiUnit;

/// What can go wrong when checking, assembling or solving a model.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ModelError {
    /// A parameter is out of its physical range.
    #[error("{key} = {}: expected {expected}", ride_solver::display_number(*.value))]
    InvalidParameter {
        /// Dotted key path, as in the vehicle file (`seat.mass`).
        key: String,
        /// The offending value.
        value: f64,
        /// What was expected, with the unit (`a finite value > 0 kg`).
        expected: String,
    },
    /// A name in the vehicle file that is malformed or used twice.
    #[error("{key} = `{name}`: expected {expected}")]
    InvalidName {
        /// Dotted key path, as in the vehicle file (`point[1].name`).
        key: String,
        /// The name given.
        name: String,
        /// What was expected.
        expected: String,
    },
    /// A required key is missing (where serde cannot say so: one of two alternatives).
    #[error("{key}: missing: expected {expected}")]
    MissingKey {
        /// Dotted key path, as in the vehicle file.
        key: String,
        /// What was expected.
        expected: String,
    },
    /// The harmonic system could not be solved at a frequency.
    #[error("at {freq_hz} Hz: {reason}")]
    Solve {
        /// The frequency, Hz.
        freq_hz: f64,
        /// The solver's reason (printed in the message, so not also a `source()`).
        reason: ride_solver::SolveError,
    },
    /// Two DOFs or two road inputs share a name, or one has none.
    #[error("assembly: {kind} name `{name}` is empty or used twice")]
    DuplicateName {
        /// `DOF` or `road input`.
        kind: &'static str,
        /// The name.
        name: String,
    },
    /// An element's point refers to a DOF or road input that was never declared.
    #[error("assembly: element `{element}`: {kind} index {index} out of range ({len} declared)")]
    IndexOutOfRange {
        /// The element.
        element: String,
        /// `DOF` or `road input`.
        kind: &'static str,
        /// The index given.
        index: usize,
        /// How many there are.
        len: usize,
    },
    /// A DOF's inertia or an element's coefficient is not of the form assembly needs.
    #[error("assembly: {item} `{name}`: {field} = {}: expected {expected}", ride_solver::display_number(*.value))]
    InvalidElement {
        /// `DOF` or `element`.
        item: &'static str,
        /// Its name.
        name: String,
        /// The offending field (`inertia`, `stiffness`, `damping`, `coefficient`, …).
        field: &'static str,
        /// Its value.
        value: f64,
        /// What was expected, with the unit.
        expected: &'static str,
    },
    /// A linear-algebra step of modal analysis, the first-order form or the static equilibrium
    /// failed (a singular mass matrix, a massless node without a damper, an eigen-solve).
    #[error("modal analysis: {stage}: {reason}")]
    Linear {
        /// The step that failed (`mass matrix`, `static equilibrium`, …).
        stage: &'static str,
        /// The solver's reason (printed in the message, so not also a `source()`).
        reason: ride_solver::SolveError,
    },
    /// Modal analysis found a root that a passive system cannot have: the numbers, not the car,
    /// are wrong.
    #[error(
        "modal analysis: a root λ = {re:.6e}{im:+.6e}i has a positive real part, impossible for a passive system: \
         the parameters span too many orders of magnitude for the eigen-solver"
    )]
    GrowingRoot {
        /// Real part of the root, 1/s.
        re: f64,
        /// Imaginary part of the root, rad/s.
        im: f64,
    },
    /// The first-order form was asked of a system that still holds condensed (frequency
    /// dependent) Maxwell terms.
    #[error(
        "modal analysis: condensed Maxwell terms are frequency dependent: assemble with MaxwellForm::Explicit"
    )]
    CondensedForm,
    /// A DOF index that is not a massed DOF of the first-order form.
    #[error("modal analysis: DOF {dof} is not a massed DOF of the first-order form")]
    NotMassed {
        /// The DOF's index in the system.
        dof: usize,
    },
    /// A calibration was given start values that are not finite and > 0.
    #[error("calibration failed: start values must be finite and > 0, got {start:?}")]
    CalibrationStart {
        /// The start values.
        start: Vec<f64>,
    },
    /// A calibration has fewer targets than free parameters, or its quantities do not match
    /// its targets in number.
    #[error("calibration failed: {targets} targets cannot determine {free} free parameters")]
    Underdetermined {
        /// The number of targets (or of quantities evaluated).
        targets: usize,
        /// The number of free parameters (or of targets).
        free: usize,
    },
    /// The calibrated quantities do not depend on the free parameters.
    #[error("calibration failed: the targets do not depend on the free parameters: {reason}")]
    Insensitive {
        /// The least-squares solver's reason.
        reason: ride_solver::SolveError,
    },
    /// A calibration stopped short of its targets.
    #[error("calibration failed: {0}")]
    NotReached(Box<Shortfall>),
    /// A calibration's evaluation refused the parameter values it was given.
    #[error("calibration failed: the values {values:?} are refused: {reason}")]
    Refused {
        /// The parameter values.
        values: Vec<f64>,
        /// The evaluation's reason.
        reason: String,
    },
}

/// How close a calibration came to its targets ([`ModelError::NotReached`]).
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error(
    "targets {targets:?} not reached: best values {best:?} give {achieved:?} (largest error {max_error:.4}); {diagnosis}"
)]
pub struct Shortfall {
    /// The targets, in the targets' units.
    pub targets: Vec<f64>,
    /// The best parameter values found.
    pub best: Vec<f64>,
    /// What they achieve.
    pub achieved: Vec<f64>,
    /// The largest |achieved − target|.
    pub max_error: f64,
    /// Why the search stopped: a turning point or a search that ran out, with the change of
    /// each quantity per +1 % of each parameter.
    pub diagnosis: String,
}

/// Standard gravity, m/s² (static wheel loads).
pub const GRAVITY: f64 = 9.81;

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, ModelError>;

/// The physical range of a parameter by its unit: the largest magnitude accepted. Beyond these a
/// value is a typing error (1e20 N/m is stiffer than any steel part of a car by eight orders),
/// and the eigen-solver can no longer resolve the model's other modes beside it.
pub const PHYSICAL_MAX: [(&str, f64); 9] = [
    ("N/m", 1e12),
    ("N·m/rad", 1e12),
    ("N·s/m", 1e9),
    ("N·m·s/rad", 1e9),
    ("kg·m²", 1e9),
    ("kg", 1e7),
    ("N", 1e8),
    ("m/s", 1e3),
    ("m", 1e3),
];

/// The largest magnitude accepted for a parameter in `unit` ([`PHYSICAL_MAX`]).
fn physical_max(unit: &str) -> f64 {
    let u = unit.split_whitespace().next().unwrap_or("");
    PHYSICAL_MAX.iter().find(|(name, _)| *name == u).map_or(f64::INFINITY, |(_, m)| *m)
}

/// `value` within the physical range of `unit`, or the error saying the range.
fn in_range(key: &str, value: f64, unit: &str) -> Result<f64> {
    let max = physical_max(unit);
    if value.abs() <= max {
        Ok(value)
    } else {
        let u = unit.split_whitespace().next().unwrap_or("");
        Err(ModelError::InvalidParameter {
            key: key.into(),
            value,
            expected: format!(
                "a magnitude of at most {max:e} {u} (the toolkit's physical range, docs/reliability.md)"
            ),
        })
    }
}

/// Checks that `value` is finite, strictly positive and in its physical range.
pub(crate) fn positive(key: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        in_range(key, value, unit)
    } else {
        Err(ModelError::InvalidParameter {
            key: key.into(),
            value,
            expected: format!("a finite value > 0 {unit}"),
        })
    }
}

/// Checks that `value` is finite, non-negative and in its physical range.
pub(crate) fn non_negative(key: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() && value >= 0.0 {
        in_range(key, value, unit)
    } else {
        Err(ModelError::InvalidParameter {
            key: key.into(),
            value,
            expected: format!("a finite value ≥ 0 {unit}"),
        })
    }
}

/// Checks that `value` is finite and in its physical range.
pub(crate) fn finite(key: &str, value: f64, unit: &str) -> Result<f64> {
    if value.is_finite() {
        in_range(key, value, unit)
    } else {
        Err(ModelError::InvalidParameter {
            key: key.into(),
            value,
            expected: format!("a finite value in {unit}"),
        })
    }
}
