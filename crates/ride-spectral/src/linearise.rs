//! Statistical (equivalent) linearisation of damper curves on a random road.
//!
//! On a Gaussian road the response of the linearised model is Gaussian, and the linear damper
//! that best replaces a curve F in the mean-square sense has c_eq = E\[v·F(v)\]/E\[v²\], v the
//! damper's rate of extension (Roberts and Spanos, *Random Vibration and Statistical
//! Linearization*, 1990, ch. 5). E\[v²\] comes from the linearised model itself, so c_eq is a
//! fixed point: start from the curves' secants, compute the road response, set each axle's
//! c_eq, and repeat until it stands (relative change below 1e-8).
//!
//! The damper's rate is the suspension travel's rate, through the top mount k_d in a Maxwell
//! corner: v = jω·k_d/(k_d + jω·c)·travel, so its PSD is |jω·k_d/(k_d + jω·c)|² times the
//! travel's. Both corners of an axle share its damping: c_eq = Σ E\[v·F(v)\] / Σ E\[v²\] over
//! them. Stops and lift-off are left to the time domain.

use super::{RandomRoad, RoadSettings, SpectralError, road_response};
use ride_core::Error;
use ride_core::Result;
use ride_core::vehicle::Vehicle;
use ride_psycho::iso2631::weighted_rms_from_psd;
use serde::Serialize;
use std::collections::BTreeMap;
use std::f64::consts::PI;

/// The most fixed-point iterations.
pub const MAX_ITERATIONS: usize = 100;
/// The relative change of every c_eq at which the iteration stops.
const TOLERANCE: f64 = 1e-8;

/// What a linearisation did.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Linearisation {
    /// How: `statistical`, c_eq = E\[v·F(v)\]/E\[v²\] for a Gaussian damper rate v.
    pub method: &'static str,
    /// Fixed-point iterations (road responses computed).
    pub iterations: usize,
    /// The equivalent damping per axle with a curve (`suspension`, `front`, `rear`), N·s/m.
    pub c_eq: BTreeMap<String, f64>,
    /// The curves' secants at the linearisation velocity, where the iteration started, N·s/m.
    pub c_secant: BTreeMap<String, f64>,
    /// Each corner's damper rate r.m.s. at the fixed point, m/s.
    pub damper_velocity_rms: BTreeMap<String, f64>,
}

/// One corner with a damper curve: its travel channel, axle and top mount.
struct Corner {
    travel: String,
    name: String,
    axle: usize,
    top_mount: Option<f64>,
}

/// The road response of `vehicle` with its damper curves statistically linearised (module
/// docs), and what the linearisation did; `None` for a vehicle without curves.
///
/// # Errors
/// As [`road_response`]; [`SpectralError::NotSettled`] if the iteration does not settle within
/// [`MAX_ITERATIONS`].
pub fn statistical(
    vehicle: &Vehicle,
    s: &RoadSettings,
) -> std::result::Result<Option<(RandomRoad, Linearisation)>, SpectralError> {
    let corners = curve_corners(vehicle);
    if corners.is_empty() {
        return Ok(None);
    }
    let axles: Vec<(&'static str, f64)> = vehicle.equivalent_damping();
    let mut c: Vec<f64> = axles.iter().map(|a| a.1).collect();
    let mut change = f64::INFINITY;
    for it in 1..=MAX_ITERATIONS {
        let v = with_damping(vehicle, &c);
        let r = road_response(&v, s)?;
        let (mut power, mut square) = (vec![0.0; c.len()], vec![0.0; c.len()]);
        let mut rms = BTreeMap::new();
        for k in &corners {
            let sigma = damper_rate_rms(&r, k, c[k.axle])?;
            let curve = vehicle.damper_curve(k.axle).ok_or_else(|| Error::NotFinite {
                what: format!("the damper curve of {}", k.name),
            })?;
            power[k.axle] += curve.gaussian_power(sigma);
            square[k.axle] += sigma * sigma;
            rms.insert(k.name.clone(), sigma);
        }
        change = 0.0_f64;
        for (a, ca) in c.iter_mut().enumerate() {
            if square[a] > 0.0 {
                let new = power[a] / square[a];
                change = change.max(((new - *ca) / *ca).abs());
                *ca = new;
            }
        }
        if change < TOLERANCE {
            let named = |cs: &[f64]| -> BTreeMap<String, f64> {
                corners.iter().map(|k| (axles[k.axle].0.to_string(), cs[k.axle])).collect()
            };
            let secants: Vec<f64> = axles.iter().map(|a| a.1).collect();
            let lin = Linearisation {
                method: "statistical",
                iterations: it,
                c_eq: named(&c),
                c_secant: named(&secants),
                damper_velocity_rms: rms,
            };
            // the response at the fixed point itself
            return Ok(Some((road_response(&with_damping(vehicle, &c), s)?, lin)));
        }
    }
    Err(SpectralError::NotSettled { iterations: MAX_ITERATIONS, change, tolerance: TOLERANCE })
}

/// The damper rate's r.m.s. at a corner, m/s, from its travel's PSD.
fn damper_rate_rms(r: &RandomRoad, k: &Corner, c: f64) -> Result<f64> {
    let travel = r
        .channel(&k.travel)
        .ok_or_else(|| Error::unknown("channel", &k.travel, r.channels.iter().map(|c| &c.name)))?;
    let psd: Vec<f64> = r
        .freq_hz
        .iter()
        .zip(&travel.psd)
        .map(|(f, p)| {
            let w = 2.0 * PI * f;
            let gain = match k.top_mount {
                // |jω·k_d/(k_d + jω·c)|²
                Some(kd) => (w * kd).powi(2) / (kd * kd + (w * c).powi(2)),
                None => w * w,
            };
            gain * p
        })
        .collect();
    Ok(weighted_rms_from_psd(None, &r.freq_hz, &psd)?)
}

/// `vehicle` with each axle's curve linearised at `c` (N·s/m, per axle).
fn with_damping(vehicle: &Vehicle, c: &[f64]) -> Vehicle {
    match vehicle {
        Vehicle::QuarterCar(q) => Vehicle::QuarterCar(q.clone().with_equivalent_damping(c[0])),
        Vehicle::FullVehicle(f) => Vehicle::FullVehicle(
            f.clone().with_equivalent_damping(0, c[0]).with_equivalent_damping(1, c[1]),
        ),
    }
}

/// The corners whose axle has a damper curve.
fn curve_corners(vehicle: &Vehicle) -> Vec<Corner> {
    match vehicle {
        Vehicle::QuarterCar(q) if q.corner_laws().damper.is_some() => vec![Corner {
            travel: "suspension_travel".into(),
            name: "wheel".into(),
            axle: 0,
            top_mount: q.params().suspension.top_mount_stiffness.filter(|k| k.is_finite()),
        }],
        Vehicle::QuarterCar(_) => vec![],
        Vehicle::FullVehicle(f) => vehicle
            .wheels()
            .iter()
            .filter_map(|w| {
                let axle = usize::from(w.is_rear());
                f.corner_laws()[axle].damper.as_ref()?;
                let a = if axle == 0 { &f.params().front } else { &f.params().rear };
                Some(Corner {
                    travel: format!("suspension_travel_{}", w.name()),
                    name: w.name().into(),
                    axle,
                    top_mount: a.top_mount_stiffness.filter(|k| k.is_finite()),
                })
            })
            .collect(),
    }
}
