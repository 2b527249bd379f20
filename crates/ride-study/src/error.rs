//! A study's failures: the core vocabulary ([`ride_core::Error`]) and, for a study with a
//! time-domain run, the time domain's own ([`ride_time::TimeError`]).

/// What can go wrong in a study.
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum StudyError {
    /// A file, a setting, a name or a lower layer's failure (the core vocabulary).
    #[error(transparent)]
    Core(#[from] ride_core::Error),
    /// A variant's or sample's time-domain run failed.
    #[error(transparent)]
    Time(#[from] ride_time::TimeError),
}

/// The result of a study's run.
pub type Outcome<T> = std::result::Result<T, StudyError>;

impl StudyError {
    /// The setting an error is about, as [`ride_core::Error::setting_key`].
    pub fn setting_key(&self) -> Option<&'static str> {
        match self {
            Self::Core(e) => e.setting_key(),
            Self::Time(e) => e.setting_key(),
        }
    }
}
