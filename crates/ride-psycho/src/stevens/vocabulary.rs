//! The vocabulary of ratings and parameters: motions, the stimulus measure and unit, the
//! interval method.

use super::*;

/// The input pattern a rating belongs to (docs/model.md reading R11).
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord, Hash, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Motion {
    /// All wheels in phase.
    Heave,
    /// Front and rear out of phase.
    Pitch,
    /// Left and right out of phase.
    Roll,
}

impl Motion {
    /// All three, in order.
    pub const ALL: [Motion; 3] = [Motion::Heave, Motion::Pitch, Motion::Roll];

    /// `heave`, `pitch` or `roll`.
    pub fn name(self) -> &'static str {
        match self {
            Motion::Heave => "heave",
            Motion::Pitch => "pitch",
            Motion::Roll => "roll",
        }
    }
}

impl std::str::FromStr for Motion {
    type Err = PsychoError;
    /// Parses `heave`, `pitch` or `roll`; the error lists them.
    fn from_str(s: &str) -> Result<Self> {
        Self::ALL.into_iter().find(|m| m.name() == s).ok_or_else(|| PsychoError::UnknownName {
            kind: "motion",
            name: s.into(),
            known: Self::ALL.iter().map(|m| m.name().to_string()).collect(),
        })
    }
}

impl fmt::Display for Motion {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// Whether the acceleration of the ratings is an r.m.s. value or an amplitude.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "lowercase")]
pub enum StimulusMeasure {
    /// Root mean square, m/s² (the default, as ISO 2631-1 expresses vibration).
    #[default]
    Rms,
    /// Amplitude (peak of a harmonic), m/s².
    Amplitude,
}

impl StimulusMeasure {
    /// `rms` or `amplitude`.
    pub fn name(self) -> &'static str {
        match self {
            StimulusMeasure::Rms => "rms",
            StimulusMeasure::Amplitude => "amplitude",
        }
    }
    /// The measure called `s`.
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "rms" => Some(Self::Rms),
            "amplitude" => Some(Self::Amplitude),
            _ => None,
        }
    }
    /// The stimulus in this measure of a harmonic of amplitude `amplitude`.
    pub fn of_harmonic(self, amplitude: f64) -> f64 {
        match self {
            StimulusMeasure::Rms => amplitude / std::f64::consts::SQRT_2,
            StimulusMeasure::Amplitude => amplitude,
        }
    }
    /// The stimulus in this measure of a narrow-band signal of r.m.s. `rms` (its amplitude is
    /// √2·rms).
    pub fn of_rms(self, rms: f64) -> f64 {
        match self {
            StimulusMeasure::Rms => rms,
            StimulusMeasure::Amplitude => rms * std::f64::consts::SQRT_2,
        }
    }
}

impl fmt::Display for StimulusMeasure {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// What kind of acceleration the ratings were given for: translational (m/s²) or rotational
/// (rad/s²).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
pub enum StimulusUnit {
    /// Translational acceleration, m/s² (the default; the paper's seat vertical acceleration).
    #[default]
    #[serde(rename = "m/s2")]
    Translational,
    /// Rotational acceleration, rad/s² (for example seat pitch or roll).
    #[serde(rename = "rad/s2")]
    Rotational,
}

impl StimulusUnit {
    /// `m/s2` or `rad/s2`, as the files write it.
    pub fn name(self) -> &'static str {
        match self {
            StimulusUnit::Translational => "m/s2",
            StimulusUnit::Rotational => "rad/s2",
        }
    }
    /// The unit called `s` (`m/s2`, `m/s^2` or `m/s²`; `rad/s2`, `rad/s^2` or `rad/s²`).
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "m/s2" | "m/s^2" | "m/s²" => Some(Self::Translational),
            "rad/s2" | "rad/s^2" | "rad/s²" => Some(Self::Rotational),
            _ => None,
        }
    }
}

impl fmt::Display for StimulusUnit {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

/// How the 95 % intervals of a fit were computed (module docs, "Fitting").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum IntervalMethod {
    /// Pooled least squares: the ratings are treated as independent.
    #[default]
    Ols,
    /// A random intercept per subject: within-subject χ, subject-level ln p.
    SubjectRandomIntercept,
}

impl IntervalMethod {
    /// `ols` or `subject_random_intercept`.
    pub fn name(self) -> &'static str {
        match self {
            IntervalMethod::Ols => "ols",
            IntervalMethod::SubjectRandomIntercept => "subject_random_intercept",
        }
    }
    /// The method called `s`.
    pub fn parse(s: &str) -> Option<Self> {
        [Self::Ols, Self::SubjectRandomIntercept].into_iter().find(|m| m.name() == s)
    }
}
