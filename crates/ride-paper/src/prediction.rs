//! Figures 11–13 (section 3.4): seat vertical acceleration and predicted DCI at v = 0.05 m/s,
//! 1–15 Hz, for heave, pitch and roll input; the seat variants of Figure 13; the seat
//! acceleration at the wheel hop with and without top mounts; and, beyond the paper, the Stevens
//! DCI beside the ISO 2631-1 Wk-weighted acceleration.

use crate::summary::{
    AtWheelHop, BandMeans, DciStats, Fig13Summary, PerInput, PredictionSummary, VariantStats,
    WheelHopSummary,
};
use crate::{Fixtures, Result, band_mean, dof_col, freq_lines, grid, lines};
use rayon::prelude::*;
use ride::grid::FrequencyGrid;
use ride::modes::vehicle_modes;
use ride::pipeline::{Curve, DEFAULT_VELOCITY, Point, Settings, predict_patterns};
use ride::response::frf;
use ride::table::{Figure, Scale, Series, Table};
use ride::vehicle::{Override, Vehicle, VehicleDoc};
use ride_psycho::stevens::{Motion, StevensModel};
use ride_road::spectrum::constant_velocity_displacement;

/// The Figure 11 bands, Hz.
const BANDS: [(f64, f64); 5] = [(1.0, 4.0), (4.0, 8.0), (8.0, 12.0), (12.0, 15.0), (1.0, 15.0)];

/// Figure 13's variants: column name and legend label.
const VARIANTS: [(&str, &str); 3] = [
    ("baseline", "baseline (Table 4)"),
    ("stiffness_20pct", "seat stiffness 20 %"),
    ("stiffness_20pct_damping_175pct", "seat stiffness 20 %, damping 175 %"),
];

/// Figures 11, 12, 13 (DCI and acceleration) and `iso2631`, with their summary.
///
/// # Errors
/// Any error reading the fixtures or predicting.
pub fn figures(fx: &Fixtures) -> Result<(Vec<Figure>, PredictionSummary)> {
    let model = StevensModel::new(&fx.synthetic_fits()?)?;
    let doc = fx.vehicle("full-vehicle")?;
    let v = doc.build()?;
    let s = Settings::new(grid(1.0, 15.0, 0.05)?);
    let curves = predict_patterns(&v, &Motion::ALL, &model, &s)?;
    let (f13, f13a, fig13) = fig13(&doc, &model, &s)?;
    let summary = PredictionSummary {
        stevens_data:
            "SYNTHETIC ratings (fixtures/stevens/synthetic-ratings.csv) fitted per motion and frequency"
                .into(),
        fig11_bands: fig11_bands(&curves),
        fig12_dci: per_input(&curves, |c| DciStats { peak_dci: c.peak_dci(), mean_dci: c.mean_dci() }),
        wheel_hop_seat_accel: wheel_hop(&doc)?,
        fig13,
    };
    let figs = vec![fig11(&curves), fig12(&curves), f13, f13a, iso_against_stevens(&curves[0])];
    Ok((figs, summary))
}

/// A value per input from the heave, pitch and roll curves (in [`Motion::ALL`] order).
fn per_input<T>(curves: &[Curve], f: impl Fn(&Curve) -> T) -> PerInput<T> {
    PerInput { heave: f(&curves[0]), pitch: f(&curves[1]), roll: f(&curves[2]) }
}

/// Figure 11: the seat vertical acceleration per input.
fn fig11(curves: &[Curve]) -> Figure {
    let mut t = Table::new(&["freq_hz", "heave", "pitch", "roll"]);
    for k in 0..curves[0].points.len() {
        let p = |m: usize| &curves[m].points[k];
        t.push(vec![p(0).freq_hz, p(0).accel, p(1).accel, p(2).accel]);
    }
    Figure {
        id: "fig11".into(),
        title: "Figure 11: seat vertical acceleration, 0.05 m/s at every wheel".into(),
        table: t,
        plot: three_inputs("Seat vertical acceleration (m/s²)"),
    }
}

fn three_inputs(y_label: &str) -> ride::table::Plot {
    let series =
        Motion::ALL.iter().map(|m| Series::line(m.name(), &format!("{m} input"))).collect();
    lines("freq_hz", series, "Frequency (Hz)", y_label, Scale::Linear)
}

/// Figure 12: the predicted DCI per input, rounded (the paper's plot) and raw.
fn fig12(curves: &[Curve]) -> Figure {
    let mut t =
        Table::new(&["freq_hz", "heave", "pitch", "roll", "heave_raw", "pitch_raw", "roll_raw"]);
    for k in 0..curves[0].points.len() {
        let p = |m: usize| &curves[m].points[k];
        t.push(vec![
            p(0).freq_hz,
            p(0).dci.rounded,
            p(1).dci.rounded,
            p(2).dci.rounded,
            p(0).dci.raw,
            p(1).dci.raw,
            p(2).dci.raw,
        ]);
    }
    let rounded = Motion::ALL.iter().map(|m| Series::line(m.name(), &format!("{m}, rounded")));
    let raw = Motion::ALL.iter().enumerate().map(|(k, m)| Series {
        colour: Some(k),
        ..Series::line(&format!("{m}_raw"), &format!("{m}, raw"))
    });
    Figure {
        id: "fig12".into(),
        title: "Figure 12: predicted DCI, rounded (SYNTHETIC Stevens parameters)".into(),
        table: t,
        plot: lines(
            "freq_hz",
            rounded.chain(raw).collect(),
            "Frequency (Hz)",
            "DCI (Table 5 scale)",
            Scale::Linear,
        ),
    }
}

/// Figure 11's means over each band, per input.
fn fig11_bands(curves: &[Curve]) -> Vec<BandMeans> {
    BANDS
        .iter()
        .map(|&(lo, hi)| BandMeans {
            lo_hz: lo,
            hi_hz: hi,
            mean_seat_accel_mps2: per_input(curves, |c| {
                band_mean(&c.points, |p| p.freq_hz, |p| p.accel, lo, hi)
            }),
        })
        .collect()
}

/// Seat vertical acceleration for heave input at 0.05 m/s, at each frequency of `g`.
fn seat_accel(v: &Vehicle, g: &FrequencyGrid) -> Result<Vec<f64>> {
    let r = frf(v, &v.input("heave")?, g)?;
    let seat = dof_col(&r, "seat_bounce")?;
    Ok(g.freqs()
        .iter()
        .zip(seat)
        .map(|(f, z)| {
            let w = 2.0 * std::f64::consts::PI * f;
            w * w * constant_velocity_displacement(DEFAULT_VELOCITY, *f) * z.norm()
        })
        .collect())
}

/// Seat vertical acceleration for heave input at 0.05 m/s at one frequency, m/s².
pub(crate) fn seat_accel_at(v: &Vehicle, f: f64) -> Result<f64> {
    Ok(seat_accel(v, &FrequencyGrid::from_list(vec![f])?)?[0])
}

/// The Table 4 vehicle without top mounts: Kelvin-Voigt corners, same hub masses.
pub fn without_top_mounts(doc: &VehicleDoc) -> VehicleDoc {
    let mut no_tm = doc.clone();
    for axle in ["front", "rear"] {
        no_tm.remove(&format!("{axle}.top_mount_stiffness"));
    }
    no_tm
}

/// Seat acceleration at the front wheel hop with and without top mounts, read at the top-mount
/// car's wheel-hop frequency (where the paper's Figure 11 shows the peak) and at each car's own.
fn wheel_hop(doc: &VehicleDoc) -> Result<WheelHopSummary> {
    let v = doc.build()?;
    let kv = without_top_mounts(doc).build()?;
    // each model's front wheel-hop natural frequency from its modes (the Kelvin-Voigt response
    // has no wheel-hop peak of its own at the seat, so a peak search would find the band edge)
    let hop = |x: &Vehicle| -> Result<f64> {
        let m = vehicle_modes(x)?;
        m.mode_of("wheel_fl")
            .map(|m| m.natural_freq_hz)
            .ok_or_else(|| crate::Error::Fixture("no mode is dominated by `wheel_fl`".into()))
    };
    let (f_with, f_without) = (hop(&v)?, hop(&kv)?);
    let at = seat_accel_at;
    let (aw, ak, ak_same) = (at(&v, f_with)?, at(&kv, f_without)?, at(&kv, f_with)?);
    Ok(WheelHopSummary {
        definition: "seat vertical acceleration, heave input at 0.05 m/s, at the front wheel-hop natural frequency of the vehicle with top mounts, divided by that of the vehicle without (Kelvin-Voigt corners, same hub masses) at the same frequency".into(),
        with_top_mount: AtWheelHop { wheel_hop_hz: f_with, seat_accel_mps2: aw },
        without_top_mount: AtWheelHop { wheel_hop_hz: f_without, seat_accel_mps2: ak },
        without_top_mount_at_the_same_frequency_mps2: ak_same,
        ratio_at_the_same_frequency: aw / ak_same,
        ratio_at_each_models_own_wheel_hop: aw / ak,
    })
}

/// The DCI statistics of one Figure 13 variant.
fn variant_stats(c: &Curve) -> VariantStats {
    let mean = |lo, hi| band_mean(&c.points, |p: &Point| p.freq_hz, |p| p.dci.raw, lo, hi);
    VariantStats {
        peak_dci: c.peak_dci(),
        mean_dci_1_15_hz: c.mean_dci(),
        mean_dci_4_6_hz: mean(4.0, 6.0),
        mean_dci_6_12_hz: mean(6.0, 12.0),
        mean_dci_12_15_hz: mean(12.0, 15.0),
    }
}

/// Figure 13: seat vertical stiffness at 20 %, then also seat vertical damping at 175 %, heave
/// input: the DCI and acceleration figures and the summary.
fn fig13(
    doc: &VehicleDoc,
    model: &StevensModel,
    s: &Settings,
) -> Result<(Figure, Figure, Fig13Summary)> {
    let number = |k: &str| {
        doc.number(k).ok_or_else(|| crate::Error::Fixture(format!("the full vehicle has no `{k}`")))
    };
    let (ks, cs) = (number("seat.mount_stiffness")?, number("seat.mount_damping")?);
    let mut soft = doc.clone();
    soft.set(&Override::number("seat.mount_stiffness", 0.2 * ks))?;
    let mut soft_damped = soft.clone();
    soft_damped.set(&Override::number("seat.mount_damping", 1.75 * cs))?;
    let variants = [doc.build()?, soft.build()?, soft_damped.build()?];
    let vc: Vec<Curve> = variants
        .par_iter()
        .map(|x| Ok(predict_patterns(x, &[Motion::Heave], model, s)?.remove(0)))
        .collect::<Result<_>>()?;
    let cols = ["freq_hz", VARIANTS[0].0, VARIANTS[1].0, VARIANTS[2].0];
    let (mut dci, mut accel) = (Table::new(&cols), Table::new(&cols));
    for (k, f) in s.grid.freqs().iter().enumerate() {
        dci.push(vec![
            *f,
            vc[0].points[k].dci.raw,
            vc[1].points[k].dci.raw,
            vc[2].points[k].dci.raw,
        ]);
        accel.push(vec![*f, vc[0].points[k].accel, vc[1].points[k].accel, vc[2].points[k].accel]);
    }
    let series: Vec<Series> = VARIANTS.iter().map(|(c, l)| Series::line(c, l)).collect();
    let figure = |id: &str, what: &str, table: Table, y: &str| Figure {
        id: id.into(),
        title: format!("Figure 13: seat variants, heave input: {what}"),
        table,
        plot: lines("freq_hz", series.clone(), "Frequency (Hz)", y, Scale::Linear),
    };
    let summary = Fig13Summary {
        baseline: variant_stats(&vc[0]),
        stiffness_20pct: variant_stats(&vc[1]),
        stiffness_20pct_damping_175pct: variant_stats(&vc[2]),
    };
    Ok((
        figure("fig13", "predicted DCI (raw, SYNTHETIC Stevens parameters)", dci, "DCI (raw)"),
        figure(
            "fig13_accel",
            "seat vertical acceleration",
            accel,
            "Seat vertical acceleration (m/s²)",
        ),
        summary,
    ))
}

/// Beyond the paper: the industry baseline beside the in-situ model for heave input. Each curve
/// is divided by its own maximum over 1–15 Hz, since DCI and m/s² have no common scale: what
/// matters is where each puts the worst frequencies.
fn iso_against_stevens(heave: &Curve) -> Figure {
    let pts = &heave.points;
    let max = |f: &dyn Fn(&Point) -> f64| pts.iter().map(f).fold(f64::MIN_POSITIVE, f64::max);
    let (m_dci, m_wk, m_a) = (max(&|p| p.dci.raw), max(&|p| p.accel_w), max(&|p| p.accel));
    let mut t = Table::new(&["freq_hz", "stevens_dci", "iso_wk_accel", "unweighted_accel"]);
    for p in pts {
        t.push(vec![p.freq_hz, p.dci.raw / m_dci, p.accel_w / m_wk, p.accel / m_a]);
    }
    Figure {
        id: "iso2631".into(),
        title: "Heave input: Stevens DCI against ISO 2631-1 Wk (each / its maximum)".into(),
        table: t,
        plot: freq_lines(
            &[
                ("stevens_dci", "Stevens DCI (synthetic)"),
                ("iso_wk_accel", "ISO 2631-1 Wk-weighted"),
                ("unweighted_accel", "unweighted acceleration"),
            ],
            "Relative to its maximum over 1-15 Hz",
            Scale::Linear,
        ),
    }
}
