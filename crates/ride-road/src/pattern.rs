//! The named input patterns over the four wheels: the one place that knows their signs.
//!
//! Wheel order is eq. (10)'s, FL, RL, RR, FR, and the signs are ISO 8855's: positive pitch lowers
//! the front wheels and raises the rear ones, positive roll raises the left wheels and lowers the
//! right ones. Each motion pattern is the sign pattern of one column of eq. (10)'s map A, so
//! [`crate::wheel_map::WheelMap`] builds A from these patterns, and a pattern decomposes into
//! itself.

use crate::RoadError;
use std::fmt;
use std::str::FromStr;

/// A wheel, in eq. (10)'s order FL, RL, RR, FR (ISO 8855: x forward, y left).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Wheel {
    /// Front left.
    Fl,
    /// Rear left.
    Rl,
    /// Rear right.
    Rr,
    /// Front right.
    Fr,
}

/// The side of the car a wheel is on, and so the road track it runs in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Side {
    /// The left track (y > 0).
    Left,
    /// The right track (y < 0).
    Right,
}

impl Wheel {
    /// The four wheels in eq. (10)'s order, the order of every four-wheel array of the toolkit.
    pub const ALL: [Wheel; 4] = [Wheel::Fl, Wheel::Rl, Wheel::Rr, Wheel::Fr];

    /// `fl`, `rl`, `rr` or `fr`: the suffix of the per-corner channels and metrics.
    pub fn name(self) -> &'static str {
        match self {
            Wheel::Fl => "fl",
            Wheel::Rl => "rl",
            Wheel::Rr => "rr",
            Wheel::Fr => "fr",
        }
    }

    /// Whether the wheel is on the rear axle (it follows the front one by the wheelbase).
    pub fn is_rear(self) -> bool {
        matches!(self, Wheel::Rl | Wheel::Rr)
    }

    /// The track the wheel runs in.
    pub fn side(self) -> Side {
        match self {
            Wheel::Fl | Wheel::Rl => Side::Left,
            Wheel::Rr | Wheel::Fr => Side::Right,
        }
    }

    /// The wheel's position in [`Wheel::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Wheel {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Wheel {
    type Err = RoadError;
    fn from_str(s: &str) -> Result<Self, RoadError> {
        Self::ALL.into_iter().find(|w| w.name() == s).ok_or_else(|| RoadError::UnknownName {
            kind: "wheel",
            name: s.into(),
            known: Self::ALL.iter().map(|w| w.name().to_string()).collect(),
        })
    }
}

/// A named input pattern: a rigid-body motion of the road plane under the four wheels, or one
/// wheel alone.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Pattern {
    /// Every wheel up together (eq. 10's w).
    Heave,
    /// Front wheels down, rear wheels up (eq. 10's ψ).
    Pitch,
    /// Left wheels up, right wheels down (eq. 10's γ).
    Roll,
    /// The front-left wheel alone.
    WheelFl,
    /// The rear-left wheel alone.
    WheelRl,
    /// The rear-right wheel alone.
    WheelRr,
    /// The front-right wheel alone.
    WheelFr,
}

impl Pattern {
    /// The three rigid-body motions of eq. (10), in its column order.
    pub const MOTIONS: [Pattern; 3] = [Pattern::Heave, Pattern::Pitch, Pattern::Roll];

    /// Every pattern, motions first, then the single wheels in wheel order.
    pub const ALL: [Pattern; 7] = [
        Pattern::Heave,
        Pattern::Pitch,
        Pattern::Roll,
        Pattern::WheelFl,
        Pattern::WheelRl,
        Pattern::WheelRr,
        Pattern::WheelFr,
    ];

    /// The pattern's name: `heave`, `pitch`, `roll`, `wheel_fl`, `wheel_rl`, `wheel_rr`,
    /// `wheel_fr`.
    pub fn name(self) -> &'static str {
        match self {
            Pattern::Heave => "heave",
            Pattern::Pitch => "pitch",
            Pattern::Roll => "roll",
            Pattern::WheelFl => "wheel_fl",
            Pattern::WheelRl => "wheel_rl",
            Pattern::WheelRr => "wheel_rr",
            Pattern::WheelFr => "wheel_fr",
        }
    }

    /// Unit displacement (m) at each wheel, FL, RL, RR, FR: ±1 at every wheel a motion moves,
    /// 1 at the one wheel of a single-wheel pattern.
    pub fn wheels(self) -> [f64; 4] {
        match self {
            Pattern::Heave => [1.0, 1.0, 1.0, 1.0],
            Pattern::Pitch => [-1.0, 1.0, 1.0, -1.0],
            Pattern::Roll => [1.0, 1.0, -1.0, -1.0],
            Pattern::WheelFl => [1.0, 0.0, 0.0, 0.0],
            Pattern::WheelRl => [0.0, 1.0, 0.0, 0.0],
            Pattern::WheelRr => [0.0, 0.0, 1.0, 0.0],
            Pattern::WheelFr => [0.0, 0.0, 0.0, 1.0],
        }
    }

    /// Whether the pattern is one of eq. (10)'s three rigid-body motions.
    pub fn is_motion(self) -> bool {
        Self::MOTIONS.contains(&self)
    }
}

impl FromStr for Pattern {
    type Err = RoadError;
    /// The pattern called `s`; the error lists every pattern.
    fn from_str(s: &str) -> Result<Self, RoadError> {
        Self::ALL.into_iter().find(|p| p.name() == s).ok_or_else(|| RoadError::UnknownName {
            kind: "input",
            name: s.into(),
            known: Self::ALL.iter().map(|p| p.name().to_string()).collect(),
        })
    }
}

impl fmt::Display for Pattern {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip() {
        for p in Pattern::ALL {
            assert_eq!(p.name().parse::<Pattern>(), Ok(p));
        }
        let e = "warp".parse::<Pattern>().unwrap_err().to_string();
        assert!(e.contains("warp") && e.contains("wheel_fr"), "{e}");
        for w in Wheel::ALL {
            assert_eq!(w.name().parse::<Wheel>(), Ok(w));
            assert_eq!(Wheel::ALL[w.index()], w);
        }
        assert!("xx".parse::<Wheel>().unwrap_err().to_string().contains("fl, rl, rr, fr"));
    }

    #[test]
    fn the_single_wheel_patterns_follow_the_wheel_order_and_sides() {
        // the one-wheel patterns put their unit at the wheel's own index
        for (w, p) in Wheel::ALL.iter().zip(&Pattern::ALL[3..]) {
            assert!((p.wheels()[w.index()] - 1.0).abs() < 1e-15);
            assert_eq!(p.name(), format!("wheel_{w}"));
        }
        // roll raises the left wheels (ISO 8855 y left)
        for w in Wheel::ALL {
            let up = Pattern::Roll.wheels()[w.index()] > 0.0;
            assert_eq!(up, w.side() == Side::Left, "{w}");
            let rear = Pattern::Pitch.wheels()[w.index()] > 0.0;
            assert_eq!(rear, w.is_rear(), "{w}");
        }
    }

    #[test]
    fn motions_are_orthogonal_and_single_wheels_are_unit_vectors() {
        // the columns of eq. (10)'s A are orthogonal, so are their sign patterns
        for (i, a) in Pattern::MOTIONS.iter().enumerate() {
            for b in &Pattern::MOTIONS[i + 1..] {
                let dot: f64 = a.wheels().iter().zip(b.wheels()).map(|(x, y)| x * y).sum();
                assert!(dot.abs() < 1e-15, "{a} · {b} = {dot}");
            }
        }
        let sum: [f64; 4] =
            std::array::from_fn(|k| Pattern::ALL[3..].iter().map(|p| p.wheels()[k]).sum::<f64>());
        assert!(sum.iter().all(|s| (s - 1.0).abs() < 1e-15), "{sum:?}");
    }
}
