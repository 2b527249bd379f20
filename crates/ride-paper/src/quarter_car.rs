//! Figures 6 and 7: the quarter car with a Kelvin-Voigt corner (Table 1) against the Maxwell
//! corner with a top mount (Table 2), and the damping that minimises the wheel-hop peak.

use crate::summary::{DampingSummary, QuarterCarSummary};
use crate::{Fixtures, Result, dof_col, freq_lines, grid};
use rayon::prelude::*;
use ride::grid::FrequencyGrid;
use ride::response::{frf, golden_max, peak};
use ride::table::{Figure, Plot, Scale, Table};
use ride::vehicle::{Override, Vehicle, VehicleDoc};

/// The two quarter cars: fixture stem, summary key, Figure 7's panel and label.
const CARS: [(&str, &str, &str); 2] = [
    ("quarter-car-kelvin-voigt", "fig07a", "ordinary (Kelvin-Voigt) model"),
    ("quarter-car-maxwell", "fig07b", "damper with a spring in series (Maxwell)"),
];

/// Figure 6b, 6c: body and wheel transmissibility, Kelvin-Voigt against Maxwell,
/// c = 2000 N·s/m, 0.1–30 Hz.
///
/// # Errors
/// Any error reading or solving a fixture.
pub fn fig06(fx: &Fixtures) -> Result<Vec<Figure>> {
    let kv = fx.vehicle(CARS[0].0)?.build()?;
    let mx = fx.vehicle(CARS[1].0)?.build()?;
    let g = grid(0.1, 30.0, 0.05)?;
    let r_kv = frf(&kv, &kv.input("heave")?, &g)?;
    let r_mx = frf(&mx, &mx.input("heave")?, &g)?;
    let mut figs = vec![];
    for (id, dof, what) in [("fig06b", "body", "Vehicle body"), ("fig06c", "wheel", "Wheel")] {
        let mut t = Table::new(&["freq_hz", "kelvin_voigt", "maxwell"]);
        let (a, b) = (dof_col(&r_kv, dof)?, dof_col(&r_mx, dof)?);
        for (k, f) in g.freqs().iter().enumerate() {
            t.push(vec![*f, a[k].norm(), b[k].norm()]);
        }
        figs.push(Figure {
            id: id.into(),
            title: format!("Figure 6{}: {what} transmissibility, c = 2000 N·s/m", &id[5..]),
            table: t,
            plot: freq_lines(
                &[
                    ("kelvin_voigt", "Kelvin-Voigt (Table 1)"),
                    ("maxwell", "Maxwell, top mount (Table 2)"),
                ],
                &format!("{what} displacement / road displacement (m/m)"),
                Scale::Log,
            ),
        });
    }
    Ok(figs)
}

/// Damping values of Figure 7: 200–6000 N·s/m in steps of 50.
fn dampings() -> Vec<f64> {
    (0..=116).map(|i| 200.0 + 50.0 * i as f64).collect()
}

/// The band in which the wheel-hop peak is sought: 5–30 Hz.
pub(crate) fn hop_band() -> Result<FrequencyGrid> {
    grid(5.0, 30.0, 0.05)
}

/// The quarter car of `doc` with suspension damping `c`.
fn with_damping(doc: &VehicleDoc, c: f64) -> ride::Result<Vehicle> {
    let mut d = doc.clone();
    d.set(&Override::number("suspension.damping", c))?;
    d.build()
}

/// Wheel-hop peak (largest wheel magnitude in [`hop_band`]) at damping `c`: (magnitude, Hz).
fn wheel_hop_peak(doc: &VehicleDoc, c: f64, band: &FrequencyGrid) -> Result<(f64, f64)> {
    let v = with_damping(doc, c)?;
    let p = peak(&v, &v.input("heave")?, "wheel", band)?;
    Ok((p.magnitude, p.freq_hz))
}

/// The damping that minimises the wheel-hop peak, located on the scan and refined by
/// golden-section search to 0.1 N·s/m: (damping, peak).
fn optimal_damping(doc: &VehicleDoc, scan: &[(f64, f64)]) -> Result<(f64, f64)> {
    let band = hop_band()?;
    refine_optimum(doc, scan, &|v| Ok(peak(v, &v.input("heave")?, "wheel", &band)?.magnitude))
}

/// A criterion to minimise over the damping: a number per quarter car.
pub(crate) type Criterion<'a> = dyn Fn(&Vehicle) -> ride::Result<f64> + Sync + 'a;

/// Refines the smallest value of a damping scan by golden-section search between its
/// neighbours, to 0.1 N·s/m: (damping, value). A minimum at an end of the scan is returned as
/// it is.
fn refine_optimum(
    doc: &VehicleDoc,
    scan: &[(f64, f64)],
    criterion: &Criterion<'_>,
) -> Result<(f64, f64)> {
    let k = (0..scan.len()).min_by(|&a, &b| scan[a].1.total_cmp(&scan[b].1)).unwrap_or(0);
    if k == 0 || k == scan.len() - 1 {
        return Ok(scan[k]);
    }
    let mut neg = |c: f64| -> ride::Result<f64> { Ok(-criterion(&with_damping(doc, c)?)?) };
    let (lo, hi) = (scan[k - 1].0, scan[k + 1].0);
    let (c, m) = golden_max(&mut neg, lo, hi, 0.05 / (lo + hi))?;
    Ok((c, -m))
}

/// The damping of `doc` that minimises `criterion` over Figure 7's dampings (scanned in
/// parallel), refined: (damping, value).
pub(crate) fn optimum(doc: &VehicleDoc, criterion: &Criterion<'_>) -> Result<(f64, f64)> {
    let scan: Vec<(f64, f64)> = dampings()
        .par_iter()
        .map(|&c| Ok((c, criterion(&with_damping(doc, c)?)?)))
        .collect::<Result<_>>()?;
    refine_optimum(doc, &scan, criterion)
}

/// One panel of Figure 7 (wheel magnitude over damping and frequency) and its damping summary.
fn fig07_panel(
    fx: &Fixtures,
    name: &str,
    id: &str,
    label: &str,
) -> Result<(Figure, DampingSummary)> {
    let g = grid(0.1, 30.0, 0.1)?;
    let band = hop_band()?;
    let cs = dampings();
    let doc = fx.vehicle(name)?;
    let per_c: Vec<(Vec<f64>, f64)> = cs
        .par_iter()
        .map(|&c| {
            let v = with_damping(&doc, c)?;
            let r = frf(&v, &v.input("heave")?, &g)?;
            let mags = dof_col(&r, "wheel")?.iter().map(|z| z.norm()).collect();
            Ok((mags, peak(&v, &v.input("heave")?, "wheel", &band)?.magnitude))
        })
        .collect::<Result<_>>()?;
    let mut t = Table::new(&["damping_ns_per_m", "freq_hz", "wheel_mag"]);
    for (c, (mags, _)) in cs.iter().zip(&per_c) {
        for (f, m) in g.freqs().iter().zip(mags) {
            t.push(vec![*c, *f, *m]);
        }
    }
    let scan: Vec<(f64, f64)> = cs.iter().zip(&per_c).map(|(c, p)| (*c, p.1)).collect();
    let summary = damping_summary(&doc, &scan, &band)?;
    let fig = Figure {
        id: id.into(),
        title: format!("Figure 7{}: wheel response magnitude, {label}", &id[5..]),
        table: t,
        plot: Plot::Heatmap {
            x: "freq_hz".into(),
            y: "damping_ns_per_m".into(),
            z: "wheel_mag".into(),
            x_label: "Frequency (Hz)".into(),
            y_label: "Suspension damping (N·s/m)".into(),
            z_label: "Wheel displacement / road displacement (m/m)".into(),
            z_scale: Scale::Log,
        },
    };
    Ok((fig, summary))
}

/// The optimum of the scan, the peaks at 1700 and 2000 N·s/m, and the body transmissibility at
/// the wheel-hop peak at the file's own damping (the paper's Figure 6a statement, ≈ 0.4).
fn damping_summary(
    doc: &VehicleDoc,
    scan: &[(f64, f64)],
    band: &FrequencyGrid,
) -> Result<DampingSummary> {
    let (c_opt, m_opt) = optimal_damping(doc, scan)?;
    let (_, f_opt) = wheel_hop_peak(doc, c_opt, band)?;
    let v = doc.build()?;
    let heave = v.input("heave")?;
    let hop = peak(&v, &heave, "wheel", band)?;
    let body = frf(&v, &heave, &FrequencyGrid::from_list(vec![hop.freq_hz])?)?;
    Ok(DampingSummary {
        optimal_damping_ns_per_m: (c_opt / 0.1).round() * 0.1,
        wheel_hop_peak_at_optimum: m_opt,
        peak_freq_hz_at_optimum: f_opt,
        wheel_hop_peak_at_1700: wheel_hop_peak(doc, 1700.0, band)?.0,
        wheel_hop_peak_at_2000: wheel_hop_peak(doc, 2000.0, band)?.0,
        wheel_hop_body_transmissibility: dof_col(&body, "body")?[0].norm(),
        wheel_hop_freq_hz: hop.freq_hz,
    })
}

/// Figure 7: wheel response magnitude over damping and frequency, both models, and the optimal
/// damping of each.
///
/// # Errors
/// Any error reading or solving a fixture.
pub fn fig07(fx: &Fixtures) -> Result<(Vec<Figure>, QuarterCarSummary)> {
    let (fa, kelvin_voigt) = fig07_panel(fx, CARS[0].0, CARS[0].1, CARS[0].2)?;
    let (fb, maxwell) = fig07_panel(fx, CARS[1].0, CARS[1].1, CARS[1].2)?;
    Ok((vec![fa, fb], QuarterCarSummary { kelvin_voigt, maxwell }))
}
