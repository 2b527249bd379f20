//! Readings of the paper that a careful reader would give beside the headline comparison, each
//! computed here: what the rig's Table 3 measures, Figure 9b's relative transmissibility, the
//! optimal damping under two other readings, the wheel-hop ratio with tyre damping, and Figure
//! 6a on the full vehicle. `docs/reproduction.md` discusses each.

use crate::prediction::without_top_mounts;
use crate::quarter_car::{hop_band, optimum};
use crate::summary::{ReadingsSummary, RelativePitch};
use crate::{Error, Fixtures, Result, dof_col, grid};
use ride::grid::FrequencyGrid;
use ride::modes::vehicle_modes;
use ride::response::{frf, golden_max, peak};
use ride::vehicle::{Override, Vehicle, VehicleDoc};
use std::f64::consts::PI;

/// Tyre damping of the tyre-damping reading, N·s/m per tyre.
pub const TYRE_DAMPING: f64 = 100.0;

/// Every reading.
///
/// # Errors
/// Any error reading or solving a fixture.
pub fn readings(fx: &Fixtures) -> Result<ReadingsSummary> {
    let fv = fx.vehicle("full-vehicle")?;
    let v = fv.build()?;
    let body_peak = |input: &str, dof: &str| -> Result<f64> {
        Ok(peak(&v, &v.input(input)?, dof, &grid(0.5, 5.0, 0.01)?)?.freq_hz)
    };
    let hop = peak(&v, &v.input("heave")?, "body_heave", &grid(10.0, 20.0, 0.01)?)?;
    let (ratio_100, fall) = tyre_damping(&fv)?;
    let mx = fx.vehicle("quarter-car-maxwell")?;
    let mut hub32 = mx.clone();
    hub32.set(&Override::number("wheel.mass", 32.0))?;
    let band = hop_band()?;
    let wheel_peak = |q: &Vehicle| Ok(peak(q, &q.input("heave")?, "wheel", &band)?.magnitude);
    Ok(ReadingsSummary {
        body_peak_hz: [
            body_peak("heave", "body_heave")?,
            body_peak("pitch", "body_pitch")?,
            body_peak("roll", "body_roll")?,
        ],
        body_modes_without_dampers_hz: without_dampers(&fv)?,
        relative_pitch: relative_pitch(&v)?,
        optimal_damping_hub_32kg_ns_per_m: optimum(&hub32, &wheel_peak)?.0,
        optimal_damping_wheel_velocity_ns_per_m: optimum(&mx, &|q| wheel_velocity_peak(q, &band))?
            .0,
        tyre_damping_ns_per_m: TYRE_DAMPING,
        seat_accel_change_at_wheel_hop_with_tyre_damping: fall,
        wheel_hop_ratio_with_tyre_damping: ratio_100,
        full_vehicle_wheel_hop_body_transmissibility: hop.magnitude,
        full_vehicle_wheel_hop_hz: hop.freq_hz,
    })
}

/// Body heave, pitch and roll natural frequencies with the suspension dampers removed (the
/// corners keep their springs only), Hz.
fn without_dampers(doc: &VehicleDoc) -> Result<[f64; 3]> {
    let mut d = without_top_mounts(doc);
    for axle in ["front", "rear"] {
        d.set(&Override::number(&format!("{axle}.damping"), 0.0))?;
    }
    let m = vehicle_modes(&d.build()?)?;
    let f = |dof: &str| {
        m.mode_of(dof)
            .map(|x| x.natural_freq_hz)
            .ok_or_else(|| Error::Fixture(format!("no mode is dominated by `{dof}`")))
    };
    Ok([f("body_heave")?, f("body_pitch")?, f("body_roll")?])
}

/// Figure 9b read relative to the body: seat pitch over body pitch for pitch input.
fn relative_pitch(v: &Vehicle) -> Result<RelativePitch> {
    let g = grid(0.5, 20.0, 0.025)?;
    let r = frf(v, &v.input("pitch")?, &g)?;
    let (seat, body) = (dof_col(&r, "seat_pitch")?, dof_col(&r, "body_pitch")?);
    let ratio: Vec<f64> = seat.iter().zip(&body).map(|(s, b)| s.norm() / b.norm()).collect();
    let k = (0..ratio.len()).max_by(|&a, &b| ratio[a].total_cmp(&ratio[b])).unwrap_or(0);
    let below = (k..ratio.len()).find(|&j| ratio[j] < 1.0).map(|j| g.freqs()[j]);
    Ok(RelativePitch {
        max_ratio: ratio[k],
        max_ratio_hz: g.freqs()[k],
        below_one_above_hz: below
            .ok_or_else(|| Error::Fixture("seat pitch never falls below body pitch".into()))?,
    })
}

/// The largest wheel velocity per unit road displacement, ω·|X_wheel|, in `band` (1/s),
/// refined by golden-section search around the largest grid value.
fn wheel_velocity_peak(q: &Vehicle, band: &FrequencyGrid) -> ride::Result<f64> {
    let heave = q.input("heave")?;
    let r = frf(q, &heave, band)?;
    let w = r.dof("wheel").unwrap_or_default();
    let vel: Vec<f64> = band.freqs().iter().zip(&w).map(|(f, z)| 2.0 * PI * f * z.norm()).collect();
    let k = (0..vel.len()).max_by(|&a, &b| vel[a].total_cmp(&vel[b])).unwrap_or(0);
    if k == 0 || k + 1 == vel.len() {
        return Ok(vel[k]);
    }
    let f = band.freqs();
    let mut at = |x: f64| -> ride::Result<f64> {
        let z =
            frf(q, &heave, &FrequencyGrid::from_list(vec![x])?)?.dof("wheel").unwrap_or_default();
        Ok(2.0 * PI * x * z.first().map_or(0.0, |z| z.norm()))
    };
    Ok(golden_max(&mut at, f[k - 1], f[k + 1], 1e-7)?.1.max(vel[k]))
}

/// With [`TYRE_DAMPING`] on every tyre: the wheel-hop ratio (with / without top mounts, at the
/// top-mount car's front wheel hop) and the relative change of the seat acceleration there.
fn tyre_damping(doc: &VehicleDoc) -> Result<(f64, f64)> {
    let damped = |d: &VehicleDoc| -> Result<Vehicle> {
        let mut d = d.clone();
        for axle in ["front", "rear"] {
            d.set(&Override::number(&format!("{axle}.tyre_damping"), TYRE_DAMPING))?;
        }
        Ok(d.build()?)
    };
    let v = doc.build()?;
    let f = vehicle_modes(&v)?
        .mode_of("wheel_fl")
        .map(|m| m.natural_freq_hz)
        .ok_or_else(|| Error::Fixture("no mode is dominated by `wheel_fl`".into()))?;
    let at = |x: &Vehicle| crate::prediction::seat_accel_at(x, f);
    let (plain, with_td) = (at(&v)?, at(&damped(doc)?)?);
    let without_tm = at(&damped(&without_top_mounts(doc))?)?;
    Ok((with_td / without_tm, with_td / plain - 1.0))
}
