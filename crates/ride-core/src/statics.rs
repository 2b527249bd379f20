//! The static state of a vehicle under gravity, corner by corner (`ride static`): wheel load,
//! sag, wheel rate, ride frequency and the clearance to each stop, with warnings for values no
//! car has (a typing slip in units: kN/m for N/m, mm for m).
//!
//! The static equilibrium is the linear model's K·x = −g·m ([`ride_model::System::static_displacement`],
//! g = 9.81 m/s²): the nonlinear laws carry no force at rest (`ride_model::laws`), so it is also
//! the nonlinear model's. Per corner:
//!
//! - the wheel load W is the tyre's static compression force;
//! - the sag is the suspension spring's static compression (the body point above the hub minus
//!   the hub, negated), the tyre deflection W/k_t;
//! - the wheel rate k_w is the suspension spring's stiffness at the wheel (the model has no
//!   motion ratio; a top mount in series with the damper carries no static load);
//! - the ride frequency is √(k_w·k_t/(k_w + k_t)/m_s)/2π with the corner's sprung mass
//!   m_s = W/g − m_hub (SAE J670's ride rate over the sprung mass on that corner).

use crate::vehicle::Vehicle;
use crate::{Error, Result};
use ride_model::{MaxwellForm, Quantity, Term};
use serde::Serialize;

/// One corner's static state (module docs).
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CornerStatics {
    /// The corner: `fl`, `rl`, `rr`, `fr`, or `wheel` for the quarter car.
    pub corner: String,
    /// Static wheel load W, N.
    pub wheel_load_n: f64,
    /// The sprung mass on the corner, W/g − m_hub, kg.
    pub sprung_mass_kg: f64,
    /// Static compression of the suspension spring, m.
    pub sag_m: f64,
    /// Static tyre deflection W/k_t, m.
    pub tyre_deflection_m: f64,
    /// Wheel rate k_w, N/m.
    pub wheel_rate_n_per_m: f64,
    /// Tyre rate k_t, N/m.
    pub tyre_rate_n_per_m: f64,
    /// Ride frequency √(k_w·k_t/(k_w + k_t)/m_s)/2π, Hz.
    pub ride_frequency_hz: f64,
    /// Compression left before the bump stop, m (its clearance: stops are placed from static
    /// equilibrium); `None` without one.
    pub bump_stop_clearance_m: Option<f64>,
    /// Extension left before the rebound stop, m; `None` without one.
    pub rebound_stop_clearance_m: Option<f64>,
}

/// A vehicle's static state.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Statics {
    /// Per corner, in input order.
    pub corners: Vec<CornerStatics>,
    /// What no car has: a load ≤ 0, a ride frequency outside 0.5–3 Hz, a sag over 0.3 m.
    pub warnings: Vec<String>,
}

/// The ride frequencies a car has, Hz: outside them a unit is likely wrong.
pub const PLAUSIBLE_RIDE_FREQUENCY_HZ: (f64, f64) = (0.5, 3.0);
/// The largest sag a car has, m.
pub const PLAUSIBLE_SAG_M: f64 = 0.3;

/// The static state of `v` (module docs).
///
/// # Errors
/// [`Error::Model`] if the static stiffness is singular.
pub fn statics(v: &Vehicle) -> Result<Statics> {
    let x = v.system(MaxwellForm::Condensed)?.static_displacement()?;
    let channels = v.channels()?;
    let at_rest = |q: Quantity, corner: Option<&str>| -> f64 {
        channels
            .iter()
            .filter(|c| c.quantity == q && c.corner == corner)
            .flat_map(|c| &c.terms)
            .map(|(t, k)| match t {
                Term::Dof(i) => k[0] * x[*i],
                Term::Road(_) => 0.0,
            })
            .sum()
    };
    let mut corners = vec![];
    for (corner, axle) in corner_params(v) {
        let load = channels
            .iter()
            .find(|c| c.quantity == Quantity::TyreForce && c.corner == corner)
            .and_then(|c| c.static_value)
            .ok_or_else(|| Error::NotFinite { what: "a static wheel load".into() })?;
        let (kw, kt) = (axle.wheel_rate, axle.tyre_rate);
        let sprung = load / ride_model::GRAVITY - axle.hub_mass;
        let ride_rate = kw * kt / (kw + kt);
        corners.push(CornerStatics {
            corner: corner.unwrap_or("wheel").into(),
            wheel_load_n: load,
            sprung_mass_kg: sprung,
            sag_m: -at_rest(Quantity::SuspensionTravel, corner),
            tyre_deflection_m: load / kt,
            wheel_rate_n_per_m: kw,
            tyre_rate_n_per_m: kt,
            ride_frequency_hz: (ride_rate / sprung).sqrt() / (2.0 * std::f64::consts::PI),
            bump_stop_clearance_m: axle.laws.bump_stop.as_ref().map(|s| s.clearance),
            rebound_stop_clearance_m: axle.laws.rebound_stop.as_ref().map(|s| s.clearance),
        });
    }
    let warnings = corners.iter().flat_map(warnings).collect();
    Ok(Statics { corners, warnings })
}

/// What is implausible about one corner.
fn warnings(c: &CornerStatics) -> Vec<String> {
    let mut w = vec![];
    let (lo, hi) = PLAUSIBLE_RIDE_FREQUENCY_HZ;
    if c.wheel_load_n.is_nan() || c.wheel_load_n <= 0.0 || c.sprung_mass_kg <= 0.0 {
        w.push(format!(
            "{}: static wheel load {:.1} N with {:.1} kg sprung: the corner carries no weight \
             (masses or geometry)",
            c.corner, c.wheel_load_n, c.sprung_mass_kg
        ));
    } else if !(lo..=hi).contains(&c.ride_frequency_hz) {
        w.push(format!(
            "{}: ride frequency {:.2} Hz, outside the {lo}–{hi} Hz of cars (a stiffness in kN/m \
             for N/m, or a mass in tonnes?)",
            c.corner, c.ride_frequency_hz
        ));
    }
    if c.sag_m > PLAUSIBLE_SAG_M {
        w.push(format!(
            "{}: static sag {:.3} m, more than the {PLAUSIBLE_SAG_M} m of cars (a spring rate \
             too soft by a unit?)",
            c.corner, c.sag_m
        ));
    }
    w
}

/// One corner's parameters.
struct CornerParams<'a> {
    wheel_rate: f64,
    tyre_rate: f64,
    hub_mass: f64,
    laws: &'a ride_model::CornerLaws,
}

/// Each corner's name (`None` on the quarter car) and parameters, in input order.
fn corner_params(v: &Vehicle) -> Vec<(Option<&'static str>, CornerParams<'_>)> {
    match v {
        Vehicle::QuarterCar(q) => {
            let p = q.params();
            let c = CornerParams {
                wheel_rate: p.suspension.stiffness,
                tyre_rate: p.tyre.stiffness,
                hub_mass: p.wheel.mass,
                laws: q.corner_laws(),
            };
            vec![(None, c)]
        }
        Vehicle::FullVehicle(f) => {
            let p = f.params();
            let laws = f.corner_laws();
            v.wheels()
                .iter()
                .map(|w| {
                    let (a, l) =
                        if w.is_rear() { (&p.rear, &laws[1]) } else { (&p.front, &laws[0]) };
                    let c = CornerParams {
                        wheel_rate: a.spring_stiffness,
                        tyre_rate: a.tyre_stiffness,
                        hub_mass: a.hub_mass,
                        laws: l,
                    };
                    (Some(w.name()), c)
                })
                .collect()
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::vehicle::VehicleDoc;

    fn vehicle(name: &str) -> Vehicle {
        let p = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join(format!("../../fixtures/vehicles/{name}.toml"));
        VehicleDoc::read(&p).unwrap().build().unwrap()
    }

    #[test]
    fn the_quarter_car_corner_matches_its_closed_form() {
        // Table 1: the whole weight on the one tyre; the spring carries body and seat
        let s = statics(&vehicle("quarter-car-nonlinear")).unwrap();
        let c = &s.corners[0];
        let g = 9.81;
        let (mw, mb, mo, k1, kt) = (32.0, 225.0, 20.0, 4.8e4, 1.6e5);
        assert!((c.wheel_load_n - (mw + mb + mo) * g).abs() < 1e-9);
        assert!((c.sag_m - (mb + mo) * g / k1).abs() < 1e-9, "{}", c.sag_m);
        assert!((c.tyre_deflection_m - (mw + mb + mo) * g / kt).abs() < 1e-12);
        let f = ((k1 * kt / (k1 + kt)) / (mb + mo)).sqrt() / (2.0 * std::f64::consts::PI);
        assert!((c.ride_frequency_hz - f).abs() < 1e-12, "{} vs {f}", c.ride_frequency_hz);
        assert_eq!(c.bump_stop_clearance_m, Some(0.04));
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
    }

    #[test]
    fn the_full_vehicle_loads_sum_to_its_weight_and_units_slips_warn() {
        let v = vehicle("full-vehicle");
        let s = statics(&v).unwrap();
        // Table 4: body 940, seat 80, hubs 2·42 + 2·35 kg
        let weight = (940.0 + 80.0 + 2.0 * 42.0 + 2.0 * 35.0) * 9.81;
        let total: f64 = s.corners.iter().map(|c| c.wheel_load_n).sum();
        assert!((total - weight).abs() < 1e-6 * weight, "{total} vs {weight}");
        assert!(s.warnings.is_empty(), "{:?}", s.warnings);
        // a front spring typed in kN/m (28 for 28 000): 28 N/m sags metres
        let mut doc = VehicleDoc::read(
            &std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
                .join("../../fixtures/vehicles/full-vehicle.toml"),
        )
        .unwrap();
        doc.set(&crate::vehicle::Override::number("front.spring_stiffness", 28.0)).unwrap();
        let s = statics(&doc.build().unwrap()).unwrap();
        assert!(s.warnings.iter().any(|w| w.starts_with("fl: ride frequency")), "{:?}", s.warnings);
        assert!(s.warnings.iter().any(|w| w.starts_with("fl: static sag")), "{:?}", s.warnings);
    }
}
