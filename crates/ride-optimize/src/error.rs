//! The optimiser's own failure, beside the core vocabulary it shares ([`ride_core::Error`]): a
//! search that finds no design to return.

/// What can go wrong in an optimisation or a Pareto front.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum OptimizeError {
    /// A file, a setting, a name or a lower layer's failure (the core vocabulary).
    #[error(transparent)]
    Core(#[from] ride_core::Error),
    /// An optimisation found no design that could be evaluated, or none that meets the
    /// constraints.
    #[error("{problem}: {detail}")]
    NoDesign {
        /// `no design could be evaluated` or `the constraints cannot be met within the bounds`.
        problem: &'static str,
        /// The first failure, or how close each constraint came.
        detail: String,
    },
}

impl OptimizeError {
    /// The setting an error is about, as [`ride_core::Error::setting_key`]; `None` for a search
    /// that found no design, which no single input caused.
    pub fn setting_key(&self) -> Option<&'static str> {
        match self {
            Self::Core(e) => e.setting_key(),
            Self::NoDesign { .. } => None,
        }
    }
}
