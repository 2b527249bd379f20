//! The metric vocabulary: every number a design is reduced to, by `random-road`, `sweep
//! --reduce`, `optimize`, `pareto`, studies, the CLI's renderer and Python. A [`Metric`] owns its
//! name, its parsing (an unknown name lists the valid ones), its unit and its corner selector;
//! its evaluation on a road's response is beside the random road
//! (`ride::random_road::MetricValue`, `ride::random_road::RoadMetric`).
//!
//! | name | unit | what |
//! |---|---|---|
//! | `seat_accel_rms` | m/s² | seat vertical acceleration r.m.s. on the road |
//! | `seat_accel_rms_wk` | m/s² | the same, ISO 2631-1 Wk-weighted |
//! | `body_accel_rms` | m/s² | body vertical acceleration r.m.s. at the CG |
//! | `floor_accel_rms_wk` | m/s² | the body's vertical acceleration at the seat base, Wk-weighted r.m.s. |
//! | `seat_effective_amplitude_transmissibility` | % | SEAT (ISO 10326-1): a_w(seat)/a_w(floor)·100, Wk on both |
//! | `point_accel_rms_wk` | m/s² | the body's vertical acceleration at each `[[point]]` of the vehicle file, Wk-weighted r.m.s. |
//! | `suspension_travel_rms` | m | suspension travel r.m.s., per corner |
//! | `tyre_force_rms` | N | dynamic tyre force r.m.s., per corner |
//! | `tyre_load_ratio` | 1 | dynamic tyre force r.m.s. over the static wheel load, per corner |
//! | `mean_dci` | Table 5 scale | predicted DCI of heave input averaged over 1–15 Hz (Stevens parameters) |
//!
//! A per-corner metric of the full vehicle is read as `NAME.fl` (`.rl`, `.rr`, `.fr`) or
//! `NAME.max`, the worst corner; the quarter car's one corner is `NAME`. A per-point metric is
//! read as `NAME.POINT` (`point_accel_rms_wk.rear_bench`) or `NAME.max`, the worst point.

use crate::{Error, Result};
use ride_model::SiUnit;
use ride_road::Wheel;
use serde::Serialize;
use std::fmt;
use std::str::FromStr;

/// What a metric measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Quantity {
    /// Seat vertical acceleration r.m.s., m/s².
    SeatAccelRms,
    /// Seat vertical acceleration r.m.s., Wk-weighted, m/s².
    SeatAccelRmsWk,
    /// Body vertical acceleration r.m.s., m/s².
    BodyAccelRms,
    /// The floor's (seat base's) vertical acceleration r.m.s., Wk-weighted, m/s².
    FloorAccelRmsWk,
    /// SEAT: the seat's Wk-weighted r.m.s. over the floor's, %.
    SeatTransmissibility,
    /// The body's vertical acceleration r.m.s. at each response point, Wk-weighted, m/s².
    PointAccelRmsWk,
    /// Suspension travel r.m.s. per corner, m.
    SuspensionTravelRms,
    /// Dynamic tyre force r.m.s. per corner, N.
    TyreForceRms,
    /// Dynamic tyre force r.m.s. over the static load, per corner.
    TyreLoadRatio,
    /// The mean predicted DCI of heave input over 1–15 Hz.
    MeanDci,
}

impl Quantity {
    /// Every quantity, road metrics first.
    pub const ALL: [Quantity; 10] = [
        Quantity::SeatAccelRms,
        Quantity::SeatAccelRmsWk,
        Quantity::BodyAccelRms,
        Quantity::FloorAccelRmsWk,
        Quantity::SeatTransmissibility,
        Quantity::PointAccelRmsWk,
        Quantity::SuspensionTravelRms,
        Quantity::TyreForceRms,
        Quantity::TyreLoadRatio,
        Quantity::MeanDci,
    ];

    /// The name, as in the table of the module docs.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::SeatAccelRms => "seat_accel_rms",
            Quantity::SeatAccelRmsWk => "seat_accel_rms_wk",
            Quantity::BodyAccelRms => "body_accel_rms",
            Quantity::FloorAccelRmsWk => "floor_accel_rms_wk",
            Quantity::SeatTransmissibility => "seat_effective_amplitude_transmissibility",
            Quantity::PointAccelRmsWk => "point_accel_rms_wk",
            Quantity::SuspensionTravelRms => "suspension_travel_rms",
            Quantity::TyreForceRms => "tyre_force_rms",
            Quantity::TyreLoadRatio => "tyre_load_ratio",
            Quantity::MeanDci => "mean_dci",
        }
    }

    /// The SI unit (`1` for a ratio), or the DCI's scale.
    pub fn unit(self) -> &'static str {
        match self {
            Quantity::SeatAccelRms
            | Quantity::SeatAccelRmsWk
            | Quantity::BodyAccelRms
            | Quantity::FloorAccelRmsWk
            | Quantity::PointAccelRmsWk => SiUnit::MetrePerSecondSquared.symbol(),
            Quantity::SeatTransmissibility => "% (ISO 10326-1 SEAT, Wk)",
            Quantity::SuspensionTravelRms => SiUnit::Metre.symbol(),
            Quantity::TyreForceRms => SiUnit::Newton.symbol(),
            Quantity::TyreLoadRatio => SiUnit::One.symbol(),
            Quantity::MeanDci => DCI_SCALE,
        }
    }

    /// Whether the full vehicle has one value per corner.
    pub fn per_corner(self) -> bool {
        matches!(
            self,
            Quantity::SuspensionTravelRms | Quantity::TyreForceRms | Quantity::TyreLoadRatio
        )
    }

    /// Whether it has one value per response point of the vehicle file.
    pub fn per_point(self) -> bool {
        self == Quantity::PointAccelRmsWk
    }

    /// Whether it is computed from a random-road response (all but `mean_dci`).
    pub fn is_road(self) -> bool {
        self != Quantity::MeanDci
    }

    /// The stems of the output channels it is computed from (`ride::random_road::road_rms_of`).
    pub fn channels(self) -> &'static [&'static str] {
        match self {
            Quantity::SeatAccelRms | Quantity::SeatAccelRmsWk => &["seat_accel"],
            Quantity::BodyAccelRms => &["body_accel"],
            Quantity::FloorAccelRmsWk => &["floor_accel"],
            Quantity::SeatTransmissibility => &["seat_accel", "floor_accel"],
            Quantity::PointAccelRmsWk => &["point_accel"],
            Quantity::SuspensionTravelRms => &["suspension_travel"],
            Quantity::TyreForceRms | Quantity::TyreLoadRatio => &["tyre_force"],
            Quantity::MeanDci => &[],
        }
    }
}

/// The channel stems `metrics` are computed from, each once.
pub fn channel_stems(metrics: &[Metric]) -> Vec<&'static str> {
    let mut out: Vec<&'static str> = vec![];
    for s in metrics.iter().flat_map(|m| m.quantity.channels()) {
        if !out.contains(s) {
            out.push(s);
        }
    }
    out
}

/// The unit of a discomfort index.
pub const DCI_SCALE: &str = "1 (the paper's Table 5 rating scale)";

/// Which corner of a per-corner metric, or which point of a per-point one.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Corner {
    /// One wheel.
    Wheel(Wheel),
    /// One response point.
    Point(PointName),
    /// The worst corner or point.
    Max,
}

/// A response point's name in a metric (`point_accel_rms_wk.rear_bench`), held inline so that
/// a metric stays `Copy` (`ride_model::points::MAX_NAME` characters at most).
#[derive(Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct PointName {
    len: u8,
    bytes: [u8; ride_model::points::MAX_NAME],
}

impl PointName {
    /// The name, if it is a valid point name (`ride_model::points::valid_name`).
    pub fn new(name: &str) -> Option<Self> {
        if !ride_model::points::valid_name(name) {
            return None;
        }
        let mut bytes = [0; ride_model::points::MAX_NAME];
        bytes[..name.len()].copy_from_slice(name.as_bytes());
        Some(Self { len: name.len() as u8, bytes })
    }

    /// The name as text.
    pub fn as_str(&self) -> &str {
        // valid_name admits ASCII only
        std::str::from_utf8(&self.bytes[..usize::from(self.len)]).unwrap_or("")
    }
}

impl fmt::Debug for PointName {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "{:?}", self.as_str())
    }
}

/// A metric: a quantity, and for a per-corner one of the full vehicle the corner (module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub struct Metric {
    /// What it measures.
    pub quantity: Quantity,
    /// The corner selector, for a per-corner quantity of the full vehicle.
    pub corner: Option<Corner>,
}

/// The error for a name that is no metric: every valid form.
pub fn unknown(name: &str) -> Error {
    let mut known: Vec<String> = Quantity::ALL.iter().map(|q| q.name().to_string()).collect();
    known.push("NAME.fl, .rl, .rr, .fr or .max for a corner metric of the full vehicle".into());
    known.push("point_accel_rms_wk.POINT or .max for a [[point]] of the vehicle file".into());
    Error::UnknownName { kind: "metric", name: name.into(), known }
}

impl FromStr for Metric {
    type Err = Error;
    /// `NAME` or `NAME.CORNER` (module docs); the error lists the valid names.
    fn from_str(name: &str) -> Result<Self> {
        let (base, corner) = name.split_once('.').map_or((name, None), |(b, c)| (b, Some(c)));
        let quantity =
            Quantity::ALL.into_iter().find(|q| q.name() == base).ok_or_else(|| unknown(name))?;
        let corner = match corner {
            None if quantity.per_point() => return Err(unknown(name)),
            None => None,
            Some("max") if quantity.per_corner() || quantity.per_point() => Some(Corner::Max),
            Some(p) if quantity.per_point() => {
                Some(Corner::Point(PointName::new(p).ok_or_else(|| unknown(name))?))
            }
            Some(_) if !quantity.per_corner() => return Err(unknown(name)),
            Some(c) => Some(Corner::Wheel(c.parse::<Wheel>().map_err(|_| unknown(name))?)),
        };
        Ok(Self { quantity, corner })
    }
}

impl fmt::Display for Metric {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.quantity.name())?;
        match self.corner {
            Some(Corner::Wheel(w)) => write!(f, ".{w}"),
            Some(Corner::Point(p)) => write!(f, ".{}", p.as_str()),
            Some(Corner::Max) => f.write_str(".max"),
            None => Ok(()),
        }
    }
}

impl Serialize for Metric {
    fn serialize<S: serde::Serializer>(&self, s: S) -> std::result::Result<S::Ok, S::Error> {
        s.collect_str(self)
    }
}

impl Metric {
    /// The unit of the metric's value.
    pub fn unit(&self) -> &'static str {
        self.quantity.unit()
    }
}

/// The unit of a metric or of another reported quantity by name (`peak_dci` and `mean_dci` are
/// on the DCI scale), for labelling outputs.
pub fn unit_of(name: &str) -> Option<&'static str> {
    match name {
        "peak_dci" => Some(DCI_SCALE),
        _ => name.parse::<Metric>().ok().map(|m| m.unit()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_carry_units() {
        for q in Quantity::ALL.into_iter().filter(|q| !q.per_point()) {
            let m: Metric = q.name().parse().unwrap();
            assert_eq!(m.to_string(), q.name());
            assert!(!m.unit().is_empty());
            if q.per_corner() {
                for c in ["fl", "rl", "rr", "fr", "max"] {
                    let name = format!("{}.{c}", q.name());
                    assert_eq!(name.parse::<Metric>().unwrap().to_string(), name);
                }
            }
        }
        assert_eq!(unit_of("suspension_travel_rms.max"), Some("m"));
        assert_eq!(unit_of("tyre_force_rms.fl"), Some("N"));
        assert_eq!(unit_of("nope"), None);
        for name in ["point_accel_rms_wk.rear_bench", "point_accel_rms_wk.max"] {
            assert_eq!(name.parse::<Metric>().unwrap().to_string(), name);
            assert_eq!(unit_of(name), Some("m/s²"));
        }
        // a per-point metric needs its point, and a point name is checked as the file's are
        for bad in ["point_accel_rms_wk", "point_accel_rms_wk.Rear", "seat_accel_rms_wk.p1"] {
            assert!(bad.parse::<Metric>().is_err(), "{bad}");
        }
    }

    #[test]
    fn an_unknown_name_lists_the_valid_ones() {
        for bad in ["nope", "seat_accel_rms.fl", "tyre_force_rms.xx", "dci_mean"] {
            let e = bad.parse::<Metric>().unwrap_err();
            let Error::UnknownName { kind, known, .. } = &e else { panic!("{e:?}") };
            assert_eq!(*kind, "metric");
            assert!(known.iter().any(|k| k == "tyre_load_ratio"), "{e}");
            assert!(e.to_string().contains(bad), "{e}");
        }
    }
}
