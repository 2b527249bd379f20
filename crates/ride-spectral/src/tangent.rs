//! Derivatives of the exact road r.m.s. ([`super::exact`]) with respect to design parameters:
//! what the gradient search (`ride_optimize`) needs, at the cost of about one design per
//! parameter instead of two.
//!
//! ## Method: semi-analytic sensitivities
//! Everything after the eigen-decomposition is differentiated exactly, in forward mode: the
//! poles' and residues' derivatives come from the eigen-sensitivities of the design's one
//! decomposition ([`ride_model::ModalReceptance::tangent`]), and the channel forms, the
//! weighting, the band integrals and the mean squares carry them as [`ride_solver::Dual`]
//! numbers through the same code that computes the values. What comes before it, the model's
//! first-order matrices A, B_u, B_v, the channels' coefficients and the static loads, is
//! differentiated by central differences of the assembly on the two vehicles the caller builds a
//! small step either side: no eigen-decomposition, no band integral. Those matrices are linear in
//! a spring rate or a damping coefficient, whose differences are then exact to rounding, and
//! smooth rational functions of a mass; this is the semi-analytic method of structural
//! optimisation.
//!
//! A parameter that moves the axles (the wheelbase, hence the rear wheels' delay, or the track,
//! hence the tracks' coherence) or changes the model's structure has no tangent here, nor a design whose closed form does not apply or whose
//! poles nearly coincide: [`road_rms_tangents`] returns `None` and the caller differences whole
//! designs instead.

use super::exact::{MeanSquares, Prepared, covered};
use super::{RoadSettings, modal_receptance};
use crate::{ChannelRms, RmsMethod, RoadRms};
use rayon::prelude::*;
use ride_core::Result;
use ride_core::vehicle::Vehicle;
use ride_model::{Channel, FirstOrder, Matrix, MaxwellForm, first_order};
use ride_solver::Dual;
use std::f64::consts::PI;

/// The values per road, and per parameter their derivatives per road ([`road_rms_tangents`]).
pub type Tangents = (Vec<RoadRms>, Vec<Vec<RoadRms>>);

/// One parameter's step: the vehicles built at p + h and p − h, and h.
pub struct Step<'a> {
    /// The vehicle at p + h.
    pub plus: &'a Vehicle,
    /// The vehicle at p − h.
    pub minus: &'a Vehicle,
    /// h, in the parameter's unit.
    pub h: f64,
}

/// The values of [`super::road_rms_each`] on `roads` for the channels of `stems`, and for each
/// parameter of `steps` their derivatives: one [`RoadRms`] per road whose `rms`, `rms_wk`,
/// `static_value` and seat fields are d(value)/dp (in the value's unit per the parameter's).
/// `None` where the module docs say the method does not apply.
///
/// # Errors
/// As [`super::road_response`], for the design itself.
pub fn road_rms_tangents(
    vehicle: &Vehicle,
    steps: &[Step<'_>],
    roads: &[RoadSettings],
    stems: Option<&[&str]>,
) -> Result<Option<Tangents>> {
    if !roads.iter().all(|s| covered(vehicle, s)) {
        return Ok(None);
    }
    let chans = vehicle.channels()?;
    let Some(modal) = modal_receptance(vehicle) else { return Ok(None) };
    let wheels = vehicle.wheels().len();
    let Some(prepared) = Prepared::of(&modal, &chans, wheels, stems) else { return Ok(None) };
    let mut values = Vec::with_capacity(roads.len());
    for s in roads {
        let Some(r) = prepared.rms(vehicle, s)? else { return Ok(None) };
        values.push(r);
    }
    let selected: Vec<String> = prepared.channels().map(|(n, ..)| n.to_string()).collect();
    let tangents: Option<Vec<Vec<RoadRms>>> = steps
        .par_iter()
        .map(|step| {
            let fo = model_tangent(vehicle, step)?;
            let t = modal.tangent(&fo.a, &fo.b_u, &fo.b_v)?;
            let (plus, minus) = (step.plus.channels().ok()?, step.minus.channels().ok()?);
            let mut forms = vec![];
            let mut statics = vec![];
            for name in &selected {
                let [c, a, b] =
                    [&chans, &plus, &minus].map(|cs| cs.iter().find(|c| &c.name == name));
                let (c, a, b) = (c?, a?, b?);
                let slopes = coefficient_slopes(a, b, step.h)?;
                let per_wheel: Option<Vec<_>> =
                    (0..wheels).map(|w| t.channel_form(c, &slopes, w)).collect();
                forms.push((c, per_wheel?));
                statics.push(match (a.static_value, b.static_value) {
                    (Some(x), Some(y)) => Some((x - y) / (2.0 * step.h)),
                    _ => None,
                });
            }
            let dual = Prepared::<Dual>::from_forms(t.poles(), forms.into_iter())?;
            roads
                .iter()
                .zip(&values)
                .map(|(s, value)| {
                    let ms = dual.mean_squares(vehicle, s).ok()??;
                    derivative(value, &ms, &statics)
                })
                .collect()
        })
        .collect();
    Ok(tangents.map(|t| (values, t)))
}

/// A′, B_u′, B_v′ by central differences over the step, or `None` when the two vehicles'
/// wheelbase or track differ from the design's or their first-order forms have another shape.
fn model_tangent(vehicle: &Vehicle, step: &Step<'_>) -> Option<FirstOrder> {
    // the rear delay and the tracks' coherence follow the wheelbase and the track
    // (bit for bit: a key that does not touch them leaves them exactly as they were)
    let same = |v: &Vehicle| {
        v.wheelbase().to_bits() == vehicle.wheelbase().to_bits()
            && v.track().to_bits() == vehicle.track().to_bits()
    };
    if !(same(step.plus) && same(step.minus) && step.h > 0.0) {
        return None;
    }
    let form = |v: &Vehicle| first_order(&v.system(MaxwellForm::Explicit).ok()?).ok();
    let (a, b) = (form(step.plus)?, form(step.minus)?);
    if a.q != b.q || a.r != b.r || a.a.nrows() != b.a.nrows() || a.b_u.ncols() != b.b_u.ncols() {
        return None;
    }
    let diff = |x: &Matrix<f64>, y: &Matrix<f64>| {
        Matrix::from_fn(x.nrows(), x.ncols(), |i, j| (x[(i, j)] - y[(i, j)]) / (2.0 * step.h))
    };
    Some(FirstOrder {
        a: diff(&a.a, &b.a),
        b_u: diff(&a.b_u, &b.b_u),
        b_v: diff(&a.b_v, &b.b_v),
        q: a.q,
        r: a.r,
    })
}

/// The derivatives of a channel's terms' coefficients, from the channel at p ± h; `None` when
/// the terms differ in what they act on.
fn coefficient_slopes(a: &Channel, b: &Channel, h: f64) -> Option<Vec<[f64; 3]>> {
    if a.terms.len() != b.terms.len() || a.terms.iter().zip(&b.terms).any(|(x, y)| x.0 != y.0) {
        return None;
    }
    Some(
        a.terms
            .iter()
            .zip(&b.terms)
            .map(|((_, x), (_, y))| std::array::from_fn(|i| (x[i] - y[i]) / (2.0 * h)))
            .collect(),
    )
}

/// The derivative of `value` from the mean squares' derivatives: rms = √(2πc·ms), so
/// rms′ = πc·ms′/rms. `None` for a channel at zero r.m.s., where it has no derivative.
fn derivative(value: &RoadRms, ms: &MeanSquares<Dual>, statics: &[Option<f64>]) -> Option<RoadRms> {
    let slope = |rms: f64, m: &Dual| (rms > 0.0).then(|| PI * ms.c * m.d.re / rms);
    let mut channels = Vec::with_capacity(value.channels.len());
    for ((c, (m, wk)), st) in value.channels.iter().zip(&ms.values).zip(statics) {
        let rms_wk = match (c.rms_wk, wk) {
            (Some(r), Some(m)) => Some(slope(r, m)?),
            _ => None,
        };
        channels.push(ChannelRms {
            name: c.name.clone(),
            unit: c.unit,
            rms: slope(c.rms, m)?,
            rms_wk,
            static_value: *st,
        });
    }
    let seat = channels.iter().find(|c| c.name == "seat_accel")?;
    let (seat_accel_rms, seat_accel_rms_wk) = (seat.rms, seat.rms_wk?);
    Some(RoadRms {
        band_hz: value.band_hz,
        channels,
        seat_accel_rms,
        seat_accel_rms_wk,
        method: RmsMethod::Exact,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{RoadMetric, road_rms_of};
    use ride_core::metrics::Metric;
    use ride_core::vehicle::{Override, VehicleDoc};
    use ride_road::spectrum::{Iso8608, RoadClass};

    /// The model's step, relative to the parameter's value.
    const MATRIX_STEP: f64 = 1e-6;

    fn doc(file: &str) -> VehicleDoc {
        let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles");
        VehicleDoc::read(&dir.join(file)).expect("fixture")
    }

    fn at(doc: &VehicleDoc, key: &str, value: f64) -> Vehicle {
        let mut d = doc.clone();
        d.set(&Override::number(key, value)).expect("key");
        d.build().expect("design")
    }

    /// The largest error of the tangents of every channel's r.m.s., Wk r.m.s. and static value,
    /// and of the metrics `metrics`, against central differences of the closed form over ±1e-5
    /// of `key`'s value, relative to each quantity's derivative, or for a derivative of
    /// elasticity (p/x)·dx/dp below 0.01 relative to 0.01·x/p.
    fn worst(file: &str, key: &str, value: f64, roads: &[RoadSettings], metrics: &[&str]) -> f64 {
        let d = doc(file);
        let (v, plus, minus) = (
            at(&d, key, value),
            at(&d, key, value * (1.0 + MATRIX_STEP)),
            at(&d, key, value * (1.0 - MATRIX_STEP)),
        );
        let step = Step { plus: &plus, minus: &minus, h: value * MATRIX_STEP };
        let (values, tangents) =
            road_rms_tangents(&v, &[step], roads, None).expect("runs").expect("applies");
        let h = value * 1e-5;
        let mut worst = 0.0_f64;
        for ((s, r), dr) in roads.iter().zip(&values).zip(&tangents[0]) {
            let (a, b) = (at(&d, key, value + h), at(&d, key, value - h));
            let (ra, rb) =
                (road_rms_of(&a, s, None).expect("a"), road_rms_of(&b, s, None).expect("b"));
            let mut check = |got: f64, xa: f64, xb: f64, x: f64| {
                let want = (xa - xb) / (2.0 * h);
                worst = worst.max((got - want).abs() / want.abs().max(1e-2 * x.abs() / value));
            };
            for (((c, ca), cb), dc) in
                r.channels.iter().zip(&ra.channels).zip(&rb.channels).zip(&dr.channels)
            {
                check(dc.rms, ca.rms, cb.rms, c.rms);
                if let (Some(x), Some(xa), Some(xb), Some(g)) =
                    (c.rms_wk, ca.rms_wk, cb.rms_wk, dc.rms_wk)
                {
                    check(g, xa, xb, x);
                }
                if let (Some(x), Some(xa), Some(xb), Some(g)) =
                    (c.static_value, ca.static_value, cb.static_value, dc.static_value)
                {
                    check(g, xa, xb, x);
                }
            }
            for name in metrics {
                let m: Metric = name.parse().expect("metric");
                let of = |x: &RoadRms| m.of_rms(x).expect("value");
                check(m.slope_of_rms(r, dr).expect("slope"), of(&ra), of(&rb), of(r));
            }
        }
        worst
    }

    #[test]
    fn the_tangents_equal_central_differences_of_the_closed_form() {
        // the matrices' step is 1e-6 of the value: their differences carry ~1e-10 of rounding
        // and of a Maxwell damper's or a mass's curvature, the reference's 1e-5 step ~1e-10 of
        // truncation; measured 2e-9 to 5e-8
        let c = |speed| RoadSettings::new(Iso8608::class(RoadClass::C), speed);
        let two = [c(15.0), RoadSettings::new(Iso8608::class(RoadClass::B), 35.0)];
        let qc = ["seat_accel_rms_wk", "tyre_load_ratio", "suspension_travel_rms"];
        let fv = ["tyre_load_ratio.rl", "seat_effective_amplitude_transmissibility"];
        // (file, key, value, roads, metrics)
        type Case<'a> = (&'a str, &'a str, f64, &'a [RoadSettings], &'a [&'a str]);
        let cases: [Case<'_>; 7] = [
            ("quarter-car-maxwell.toml", "suspension.damping", 2000.0, &two, &qc),
            ("quarter-car-maxwell.toml", "suspension.top_mount_stiffness", 1.6e5, &two, &qc),
            ("quarter-car-maxwell.toml", "body.mass", 225.0, &two[..1], &qc),
            ("full-vehicle.toml", "front.damping", 4000.0, &two, &fv),
            ("full-vehicle.toml", "rear.tyre_stiffness", 1.6e5, &two[1..], &fv),
            ("full-vehicle.toml", "seat.mass", 80.0, &two[..1], &fv),
            ("full-vehicle.toml", "seat.x", 0.4, &two[..1], &fv),
        ];
        for (file, key, value, roads, metrics) in cases {
            let e = worst(file, key, value, roads, metrics);
            assert!(e < 1e-6, "{file} {key}: {e:e}");
        }
    }

    #[test]
    fn keys_that_move_an_axle_have_no_tangent() {
        let d = doc("full-vehicle.toml");
        let (v, plus, minus) = (
            at(&d, "geometry.cg_to_front_axle", 0.89),
            at(&d, "geometry.cg_to_front_axle", 0.8901),
            at(&d, "geometry.cg_to_front_axle", 0.8899),
        );
        let road = RoadSettings::new(Iso8608::class(RoadClass::C), 20.0);
        let step = Step { plus: &plus, minus: &minus, h: 1e-4 };
        assert!(road_rms_tangents(&v, &[step], &[road], None).expect("runs").is_none());
    }
}
