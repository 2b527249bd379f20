//! The random road's own failure, beside the core vocabulary it shares ([`ride_core::Error`]): a
//! statistical linearisation that finds no fixed point.

/// What can go wrong in the frequency-domain random-road layer.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SpectralError {
    /// A file, a setting, a name or a lower layer's failure (the core vocabulary).
    #[error(transparent)]
    Core(#[from] ride_core::Error),
    /// The statistical linearisation of the damper curves found no fixed point.
    #[error(
        "the statistical linearisation of the damper curves found no fixed point in {iterations} \
         iterations (the equivalent damping still moved by {change:.2e} relative, tolerance \
         {tolerance:.0e})"
    )]
    NotSettled {
        /// The iterations run.
        iterations: usize,
        /// The last relative change of an equivalent damping.
        change: f64,
        /// The relative change below which it counts as settled.
        tolerance: f64,
    },
}

impl SpectralError {
    /// The setting an error is about, as [`ride_core::Error::setting_key`]; `None` for a
    /// linearisation that does not settle, which no single input caused.
    pub fn setting_key(&self) -> Option<&'static str> {
        match self {
            Self::Core(e) => e.setting_key(),
            Self::NotSettled { .. } => None,
        }
    }
}
