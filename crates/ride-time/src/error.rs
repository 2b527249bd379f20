//! The time domain's own failures, beside the core vocabulary it shares ([`ride_core::Error`]):
//! an integration that leaves the finite numbers, a nonlinear step that does not converge, and
//! a run its consumer stopped.

/// What can go wrong in a time-domain run.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum TimeError {
    /// A file, a setting, a name or a lower layer's failure (the core vocabulary).
    #[error(transparent)]
    Core(#[from] ride_core::Error),
    /// The time integration produced a non-finite value.
    #[error("time integration produced {value} at {time_s} s")]
    Integration {
        /// When, s.
        time_s: f64,
        /// The value.
        value: f64,
    },
    /// Newton's method on the nonlinear laws did not converge within a time step.
    #[error(
        "the nonlinear laws ({laws}) did not converge within the step at {time_s} s: try a \
         smaller time step dt"
    )]
    NoConvergence {
        /// When, s.
        time_s: f64,
        /// The laws of the model.
        laws: String,
    },
    /// A streamed run was stopped by its consumer (a sample sink that could not take a sample:
    /// the consumer holds its own reason).
    #[error("the run was stopped by its consumer")]
    Interrupted,
}

/// Result type of this crate.
pub type Result<T> = std::result::Result<T, TimeError>;

impl TimeError {
    /// The setting an error is about, as [`ride_core::Error::setting_key`]; `None` for the time
    /// domain's own failures, which no single input caused.
    pub fn setting_key(&self) -> Option<&'static str> {
        match self {
            Self::Core(e) => e.setting_key(),
            _ => None,
        }
    }
}

macro_rules! through_core {
    ($($t:ty),*) => {$(
        impl From<$t> for TimeError {
            fn from(e: $t) -> Self {
                Self::Core(e.into())
            }
        }
    )*};
}
through_core!(
    ride_solver::SolveError,
    ride_model::ModelError,
    ride_psycho::PsychoError,
    ride_road::RoadError
);
