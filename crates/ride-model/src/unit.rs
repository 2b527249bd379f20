//! The units the toolkit reports values in: one type, so that code asks which unit a value has
//! instead of comparing hand-written symbols, and every output writes the same symbol.

use serde::Serialize;

/// The unit of a channel, a metric or a summary value (SI, or the standard's own for ISO 2631
/// dose values). It serialises and displays as its symbol.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SiUnit {
    /// A length or a displacement, m.
    Metre,
    /// An angle, rad.
    Radian,
    /// A velocity, m/s.
    MetrePerSecond,
    /// A translational acceleration, m/s².
    MetrePerSecondSquared,
    /// An angular acceleration, rad/s².
    RadianPerSecondSquared,
    /// A force, N.
    Newton,
    /// A time, s.
    Second,
    /// A frequency, Hz.
    Hertz,
    /// A ratio or a count, 1.
    One,
    /// A percentage, %.
    Percent,
    /// A motion sickness dose value (ISO 2631-1 §9.2), m/s^1.5.
    MetrePerSecondToOnePointFive,
    /// A vibration dose value (ISO 2631-1 §6.3.2), m/s^1.75.
    MetrePerSecondToOnePointSevenFive,
    /// A stress (ISO 2631-5's spinal dose), MPa.
    Megapascal,
}

impl SiUnit {
    /// The symbol every output writes: `m/s²`, `N`, `m/s^1.75`, …
    pub const fn symbol(self) -> &'static str {
        match self {
            SiUnit::Metre => "m",
            SiUnit::Radian => "rad",
            SiUnit::MetrePerSecond => "m/s",
            SiUnit::MetrePerSecondSquared => "m/s²",
            SiUnit::RadianPerSecondSquared => "rad/s²",
            SiUnit::Newton => "N",
            SiUnit::Second => "s",
            SiUnit::Hertz => "Hz",
            SiUnit::One => "1",
            SiUnit::Percent => "%",
            SiUnit::MetrePerSecondToOnePointFive => "m/s^1.5",
            SiUnit::MetrePerSecondToOnePointSevenFive => "m/s^1.75",
            SiUnit::Megapascal => "MPa",
        }
    }

    /// Whether it is a translational acceleration, the stimulus ISO 2631-1's Wk weighting
    /// takes.
    pub const fn is_translational_acceleration(self) -> bool {
        matches!(self, SiUnit::MetrePerSecondSquared)
    }
}

impl std::fmt::Display for SiUnit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.symbol())
    }
}

impl Serialize for SiUnit {
    fn serialize<S: serde::Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        s.serialize_str(self.symbol())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_unit_serialises_and_displays_as_its_symbol() {
        // the symbols the committed outputs carry (docs/outputs.md, crates/ride-cli/tests)
        for (u, s) in [
            (SiUnit::MetrePerSecondSquared, "m/s²"),
            (SiUnit::Newton, "N"),
            (SiUnit::Metre, "m"),
            (SiUnit::MetrePerSecondToOnePointSevenFive, "m/s^1.75"),
        ] {
            assert_eq!(u.to_string(), s);
            assert_eq!(toml::Value::try_from(u).ok(), Some(toml::Value::String(s.into())));
        }
    }
}
