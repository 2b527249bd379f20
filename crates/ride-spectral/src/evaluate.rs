//! A [`Metric`]'s value on a road's response: the r.m.s. values of the channels
//! ([`RoadRms`]) reduced to each road metric, per corner or per response point where it has
//! them, and its derivative along a parameter.

use super::{ChannelRms, RandomRoad, RoadRms};
use ride_core::metrics::{Corner, Metric, Quantity, unknown};

use ride_core::Error;

use ride_core::Result;
use ride_road::Wheel;
use serde::Serialize;
use std::collections::BTreeMap;

/// A [`Metric`]'s value, and its derivative, on a road's response.
pub trait RoadMetric {
    /// The metric's value on a random-road response.
    ///
    /// # Errors
    /// [`Error::Unsupported`] for `mean_dci` (not a road metric); [`Error::UnknownName`] for a
    /// corner selector on the quarter car, or a per-corner metric of the full vehicle without
    /// one.
    fn of_road(&self, r: &RandomRoad) -> Result<f64>;

    /// The metric's value from a road's r.m.s. values ([`super::road_rms`]).
    ///
    /// # Errors
    /// As [`RoadMetric::of_road`].
    fn of_rms(&self, r: &RoadRms) -> Result<f64>;

    /// The metric's derivative along a parameter, from a road's r.m.s. values `r` and their
    /// derivatives `dr` ([`super::road_rms_tangents`]): by the quotient rule for the load ratio
    /// and the SEAT value, which are ratios, and as the value of `dr` for the others, which are
    /// r.m.s. values themselves.
    ///
    /// # Errors
    /// As [`RoadMetric::of_road`], and [`Error::Unsupported`] for `NAME.max`, which has no
    /// derivative where corners tie (the gradient search splits it into its corners).
    fn slope_of_rms(&self, r: &RoadRms, dr: &RoadRms) -> Result<f64>;
}

impl RoadMetric for Metric {
    fn of_road(&self, r: &RandomRoad) -> Result<f64> {
        self.of_rms(&r.rms())
    }

    fn of_rms(&self, r: &RoadRms) -> Result<f64> {
        select(self, value(self.quantity, r)?)
    }

    fn slope_of_rms(&self, r: &RoadRms, dr: &RoadRms) -> Result<f64> {
        if self.corner == Some(Corner::Max) {
            return Err(Error::Unsupported {
                what: format!("the derivative of `{self}`"),
                needs: "one corner",
                key: "metric",
            });
        }
        let quotient = |a: f64, da: f64, b: f64, db: f64| (da * b - a * db) / (b * b);
        match self.quantity {
            Quantity::TyreLoadRatio => {
                let force = Metric { quantity: Quantity::TyreForceRms, corner: self.corner };
                let name = match self.corner {
                    Some(Corner::Wheel(w)) => format!("tyre_force_{w}"),
                    _ => "tyre_force".into(),
                };
                let stat = |x: &RoadRms| x.channel(&name).and_then(|c| c.static_value);
                let (Some(s), Some(ds)) = (stat(r), stat(dr)) else {
                    return Err(unknown(&self.to_string()));
                };
                Ok(quotient(force.of_rms(r)?, force.of_rms(dr)?, s, ds))
            }
            Quantity::SeatTransmissibility => {
                let floor = Metric { quantity: Quantity::FloorAccelRmsWk, corner: None };
                let (f, df) = (floor.of_rms(r)?, floor.of_rms(dr)?);
                Ok(100.0 * quotient(r.seat_accel_rms_wk, dr.seat_accel_rms_wk, f, df))
            }
            _ => self.of_rms(dr),
        }
    }
}

/// The value at the corner this metric selects.
fn select(m: &Metric, value: MetricValue) -> Result<f64> {
    match (value, m.corner) {
        (MetricValue::Value(v), None) => Ok(v),
        (MetricValue::Corners(c), Some(Corner::Max)) => {
            Ok(c.values().copied().fold(f64::NEG_INFINITY, f64::max))
        }
        (MetricValue::Corners(c), Some(Corner::Wheel(w))) => {
            c.get(w.name()).copied().ok_or_else(|| unknown(&m.to_string()))
        }
        (MetricValue::Corners(c), Some(Corner::Point(p))) => c
            .get(p.as_str())
            .copied()
            .ok_or_else(|| Error::unknown("point", p.as_str(), c.keys().map(|k| k.as_str()))),
        _ => Err(unknown(&m.to_string())),
    }
}

/// A metric's value: one number, or one per corner of the full vehicle.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(untagged)]
pub enum MetricValue {
    /// One value.
    Value(f64),
    /// One value per corner (`fl`, `rl`, `rr`, `fr`).
    Corners(BTreeMap<String, f64>),
}

/// The value of a road quantity on `r`, per corner where the full vehicle has corners.
fn value(q: Quantity, r: &RoadRms) -> Result<MetricValue> {
    let rms = |c: &ChannelRms| c.rms;
    let ratio = |c: &ChannelRms| c.static_value.map_or(f64::NAN, |s| c.rms / s);
    let floor_wk = |c: &ChannelRms| c.rms_wk.unwrap_or(f64::NAN);
    let one = |n: &str, f: &dyn Fn(&ChannelRms) -> f64| -> Result<MetricValue> {
        r.channel(n)
            .map(|c| MetricValue::Value(f(c)))
            .ok_or_else(|| Error::unknown("channel", n, r.channels.iter().map(|c| &c.name)))
    };
    let corners = |stem: &str, f: &dyn Fn(&ChannelRms) -> f64| -> Result<MetricValue> {
        if r.channel(stem).is_some() {
            return one(stem, f);
        }
        Ok(MetricValue::Corners(
            Wheel::ALL
                .iter()
                .filter_map(|w| r.channel(&format!("{stem}_{w}")).map(|c| (w.to_string(), f(c))))
                .collect(),
        ))
    };
    match q {
        Quantity::SeatAccelRms => Ok(MetricValue::Value(r.seat_accel_rms)),
        Quantity::SeatAccelRmsWk => Ok(MetricValue::Value(r.seat_accel_rms_wk)),
        Quantity::BodyAccelRms => one("body_accel", &rms),
        Quantity::FloorAccelRmsWk => one("floor_accel", &floor_wk),
        Quantity::SeatTransmissibility => {
            let floor = r.channel("floor_accel").map(floor_wk).ok_or_else(|| {
                Error::unknown("channel", "floor_accel", r.channels.iter().map(|c| &c.name))
            })?;
            Ok(MetricValue::Value(100.0 * r.seat_accel_rms_wk / floor))
        }
        Quantity::PointAccelRmsWk => {
            let prefix = format!("{}.", ride_model::Quantity::PointAccel.name());
            Ok(MetricValue::Corners(
                r.channels
                    .iter()
                    .filter_map(|c| {
                        c.name.strip_prefix(&prefix).map(|p| (p.to_string(), floor_wk(c)))
                    })
                    .collect(),
            ))
        }
        Quantity::SuspensionTravelRms => corners("suspension_travel", &rms),
        Quantity::TyreForceRms => corners("tyre_force", &rms),
        Quantity::TyreLoadRatio => corners("tyre_force", &ratio),
        Quantity::MeanDci => Err(Error::Unsupported {
            what: "metric `mean_dci`".into(),
            needs: "Stevens parameters and a prediction, not a road response",
            key: "metric",
        }),
    }
}

/// Every road metric of `r`, by name: one value, or one per corner of the full vehicle (or per
/// response point, for a vehicle that has points).
///
/// # Errors
/// [`Error::UnknownName`] if `r` lacks a channel a metric needs.
pub fn metrics_of_road(r: &RandomRoad) -> Result<BTreeMap<&'static str, MetricValue>> {
    rms_metrics(&r.rms())
}

/// [`metrics_of_road`] from a road's r.m.s. values.
///
/// # Errors
/// As [`metrics_of_road`].
pub fn rms_metrics(r: &RoadRms) -> Result<BTreeMap<&'static str, MetricValue>> {
    let mut out = BTreeMap::new();
    for q in Quantity::ALL.iter().filter(|q| q.is_road()) {
        match value(*q, r)? {
            MetricValue::Corners(c) if c.is_empty() && q.per_point() => {}
            v => {
                out.insert(q.name(), v);
            }
        }
    }
    Ok(out)
}
