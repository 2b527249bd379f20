//! The data behind every figure of the paper, and the summary numbers of the reproduction report.
//!
//! [`figures`] reads the fixtures (vehicle files and the synthetic Stevens ratings) and returns
//! every figure as a [`Figure`] (a table and a plot description) plus a JSON summary. It touches
//! no output file: `ride figures` in `ride-cli` writes them.

use crate::grid::{FrequencyGrid, Spacing};
use crate::modes::{Target, calibrate_doc, vehicle_modes};
use crate::response::{frf, golden_max, peak};
use crate::table::{Figure, Plot, Scale, Series, Table};
use crate::vehicle::{Override, Vehicle, VehicleDoc};
use crate::{Error, Result};
use rayon::prelude::*;
use ride_psycho::stevens::{self, Motion, StevensFit, StevensModel};
use serde_json::{Map, Value, json};
use std::path::{Path, PathBuf};

/// The fixtures the figures are computed from.
#[derive(Debug, Clone)]
pub struct Fixtures {
    root: PathBuf,
}

impl Fixtures {
    /// Fixtures under `root` (the repository's `fixtures/`).
    pub fn new(root: &Path) -> Self {
        Self { root: root.into() }
    }
    /// Path of a fixture file relative to the root.
    pub fn path(&self, rel: &str) -> PathBuf {
        self.root.join(rel)
    }
    fn vehicle(&self, name: &str) -> Result<VehicleDoc> {
        VehicleDoc::read(&self.path(&format!("vehicles/{name}.toml")))
    }
}

/// Every figure, and the summary.
#[derive(Debug, Clone)]
pub struct FigureSet {
    /// The figures, in paper order.
    pub figures: Vec<Figure>,
    /// `summary.json`: headline numbers beside the paper's.
    pub summary: Map<String, Value>,
}

/// The figure groups, by the id users pass to `--only`.
pub const FIGURE_IDS: &[&str] = &[
    "fig04", "fig05", "fig06", "fig07", "fig08", "fig09", "fig10", "table3", "fig11", "fig12",
    "fig13", "iso2631", "roadC",
];

fn grid(f0: f64, f1: f64, step: f64) -> Result<FrequencyGrid> {
    let n = ((f1 - f0) / step).round() as usize + 1;
    FrequencyGrid::new(f0, f1, n, Spacing::Linear)
}

fn lines(x: &str, series: Vec<Series>, x_label: &str, y_label: &str, y_scale: Scale) -> Plot {
    Plot::lines(x, series, x_label, y_label, Scale::Linear, y_scale)
}

/// Computes the figures (all, or those whose id starts with `only`).
///
/// # Errors
/// Any error reading a fixture or computing a figure.
pub fn figures(fx: &Fixtures, only: Option<&str>) -> Result<FigureSet> {
    if let Some(o) = only
        && !FIGURE_IDS.iter().any(|id| id.starts_with(o) || o.starts_with(id))
    {
        return Err(Error::Settings(format!(
            "--only {o}: expected one of {}",
            FIGURE_IDS.join(", ")
        )));
    }
    let want = |id: &str| only.is_none_or(|o| id.starts_with(o) || o.starts_with(id));
    let mut out = FigureSet { figures: vec![], summary: Map::new() };
    if want("fig04") || want("fig05") {
        let (figs, summary) = stevens_figures(fx)?;
        out.figures.extend(figs.into_iter().filter(|f| want(&f.id)));
        out.summary.extend(summary);
    }
    if want("fig06") {
        out.figures.extend(fig06(fx)?);
    }
    if want("fig07") {
        let (figs, summary) = fig07(fx)?;
        out.figures.extend(figs);
        out.summary.extend(summary);
    }
    for (id, input) in [("fig08", "heave"), ("fig09", "pitch"), ("fig10", "roll")] {
        if want(id) {
            let figs = full_vehicle_transmissibility(fx, id, input)?;
            for f in &figs {
                out.summary.insert(format!("{}_local_maxima", f.id), local_maxima(&f.table));
            }
            out.figures.extend(figs);
        }
    }
    if want("table3") {
        let (fig, summary) = table3(fx)?;
        out.figures.push(fig);
        out.summary.extend(summary);
    }
    if want("fig11") || want("fig12") || want("fig13") || want("iso2631") {
        let (figs, summary) = prediction_figures(fx)?;
        out.figures.extend(figs.into_iter().filter(|f| want(&f.id)));
        out.summary.extend(summary);
    }
    if want("roadC") {
        let (fig, summary) = road_c(fx)?;
        out.figures.push(fig);
        out.summary.extend(summary);
    }
    for f in &out.figures {
        if let Some((r, c)) = f.table.first_non_finite() {
            return Err(Error::Settings(format!(
                "{}: non-finite value in row {r}, column {c}",
                f.id
            )));
        }
    }
    Ok(out)
}

/// The response of one DOF, or an error naming it (a fixture of the wrong kind).
fn dof_col(r: &crate::response::Frf, name: &str) -> Result<Vec<ride_model::C64>> {
    r.dof(name).ok_or_else(|| {
        Error::Settings(format!(
            "the fixture's model has no DOF `{name}` (DOFs: {})",
            r.dofs.join(", ")
        ))
    })
}

/// Reads a text fixture.
fn read_fixture(fx: &Fixtures, rel: &str) -> Result<String> {
    let path = fx.path(rel);
    std::fs::read_to_string(&path).map_err(|reason| Error::Io { path, reason })
}

/// The synthetic ratings fitted per motion and frequency.
pub fn synthetic_fits(fx: &Fixtures) -> Result<Vec<StevensFit>> {
    let rel = "stevens/synthetic-ratings.csv";
    let text = read_fixture(fx, rel)?;
    let err =
        |e: ride_psycho::PsychoError| Error::File { path: fx.path(rel), message: e.to_string() };
    stevens::fit(&stevens::parse_ratings(&text).map_err(err)?).map_err(err)
}

/// Figures 4 and 5: the Stevens exponent and constant per frequency, fitted to the synthetic
/// ratings, with 95 % intervals, and the smooth p(f).
fn stevens_figures(fx: &Fixtures) -> Result<(Vec<Figure>, Map<String, Value>)> {
    let fits = synthetic_fits(fx)?;
    let model = StevensModel::new(&fits).map_err(|e| Error::Settings(e.to_string()))?;
    let freqs: Vec<f64> = {
        let mut f: Vec<f64> = fits.iter().map(|f| f.freq_hz).collect();
        f.sort_by(f64::total_cmp);
        f.dedup();
        f
    };
    let get = |m: Motion, f: f64| {
        fits.iter().find(|x| x.motion == m && (x.freq_hz - f).abs() <= 1e-9 * f)
    };
    let mut chi =
        Table::new(&["freq_hz", "heave", "pitch", "roll", "heave_err", "pitch_err", "roll_err"]);
    let mut p = Table::new(&[
        "freq_hz",
        "heave",
        "pitch",
        "roll",
        "heave_smooth",
        "pitch_smooth",
        "roll_smooth",
        "heave_err",
        "pitch_err",
        "roll_err",
    ]);
    for &f in &freqs {
        let row: Vec<&StevensFit> = Motion::ALL.iter().filter_map(|m| get(*m, f)).collect();
        if row.len() != 3 {
            return Err(Error::Settings(format!(
                "synthetic ratings: not every motion was rated at {f} Hz"
            )));
        }
        chi.push(vec![
            f,
            row[0].chi,
            row[1].chi,
            row[2].chi,
            half(row[0].chi_ci95_lo, row[0].chi_ci95_hi),
            half(row[1].chi_ci95_lo, row[1].chi_ci95_hi),
            half(row[2].chi_ci95_lo, row[2].chi_ci95_hi),
        ]);
        let sm: Vec<f64> =
            Motion::ALL.iter().map(|m| model.p_smooth(*m, f).unwrap_or(f64::NAN)).collect();
        p.push(vec![
            f,
            row[0].p,
            row[1].p,
            row[2].p,
            sm[0],
            sm[1],
            sm[2],
            half(row[0].p_ci95_lo, row[0].p_ci95_hi),
            half(row[1].p_ci95_lo, row[1].p_ci95_hi),
            half(row[2].p_ci95_lo, row[2].p_ci95_hi),
        ]);
    }
    let err_series = |col: &str, label: &str| Series {
        column: col.into(),
        label: label.into(),
        error: Some(format!("{col}_err")),
        markers: true,
        colour: None,
    };
    let errs = || {
        vec![err_series("heave", "heave"), err_series("pitch", "pitch"), err_series("roll", "roll")]
    };
    let mut summary = Map::new();
    let stats: Map<String, Value> = stevens::summarize(&fits)
        .iter()
        .map(|s| (s.motion.to_string(), json!({"chi_mean": s.chi_mean, "chi_sd": s.chi_sd, "chi_min": s.chi_min, "chi_max": s.chi_max, "frequencies": s.frequencies})))
        .collect();
    let mut st = stats;
    st.insert("data".into(), json!("SYNTHETIC ratings (fixtures/stevens/synthetic-ratings.csv), not the paper's measurements"));
    summary.insert("stevens".into(), Value::Object(st));
    let figs = vec![
        Figure {
            id: "fig04".into(),
            title: "Figure 4: Stevens exponent χ (SYNTHETIC ratings), 95 % intervals".into(),
            table: chi,
            plot: lines("freq_hz", errs(), "Frequency (Hz)", "Exponent χ", Scale::Linear),
        },
        Figure {
            id: "fig05".into(),
            title: "Figure 5: Stevens constant p and its smooth approximation (SYNTHETIC ratings)"
                .into(),
            table: p,
            plot: lines(
                "freq_hz",
                [
                    errs(),
                    vec![
                        Series {
                            colour: Some(0),
                            ..Series::line("heave_smooth", "heave, smooth p(f)")
                        },
                        Series {
                            colour: Some(1),
                            ..Series::line("pitch_smooth", "pitch, smooth p(f)")
                        },
                        Series {
                            colour: Some(2),
                            ..Series::line("roll_smooth", "roll, smooth p(f)")
                        },
                    ],
                ]
                .concat(),
                "Frequency (Hz)",
                "Constant p",
                Scale::Linear,
            ),
        },
    ];
    Ok((figs, summary))
}

fn half(lo: f64, hi: f64) -> f64 {
    0.5 * (hi - lo)
}

/// Figure 6b, 6c: body and wheel transmissibility, Kelvin-Voigt (Table 1) against Maxwell
/// (Table 2), c = 2000 N·s/m, 0.1–30 Hz.
fn fig06(fx: &Fixtures) -> Result<Vec<Figure>> {
    let kv = fx.vehicle("quarter-car-kelvin-voigt")?.build()?;
    let mx = fx.vehicle("quarter-car-maxwell")?.build()?;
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
            plot: lines(
                "freq_hz",
                vec![
                    Series::line("kelvin_voigt", "Kelvin-Voigt (Table 1)"),
                    Series::line("maxwell", "Maxwell, top mount (Table 2)"),
                ],
                "Frequency (Hz)",
                &format!("{what} displacement / road displacement (m/m)"),
                Scale::Log,
            ),
        });
    }
    Ok(figs)
}

/// Damping values of Figure 7: 200–6000 N·s/m in steps of 50.
fn fig07_dampings() -> Vec<f64> {
    (0..=116).map(|i| 200.0 + 50.0 * i as f64).collect()
}

/// Wheel-hop peak (largest wheel magnitude above 5 Hz) at damping `c`.
fn wheel_hop_peak(doc: &VehicleDoc, c: f64, band: &FrequencyGrid) -> Result<f64> {
    let mut d = doc.clone();
    d.set(&Override::number("suspension.damping", c))?;
    let v = d.build()?;
    Ok(peak(&v, &v.input("heave")?, "wheel", band)?.magnitude)
}

/// The damping that minimises the wheel-hop peak, located by a scan at 50 N·s/m and
/// golden-section refinement to 0.1 N·s/m.
fn optimal_damping(doc: &VehicleDoc, scan: &[(f64, f64)]) -> Result<(f64, f64)> {
    let band = grid(5.0, 30.0, 0.05)?;
    let k = (0..scan.len()).min_by(|&a, &b| scan[a].1.total_cmp(&scan[b].1)).unwrap_or(0);
    if k == 0 || k == scan.len() - 1 {
        return Ok(scan[k]);
    }
    let mut neg = |c: f64| wheel_hop_peak(doc, c, &band).map(|m| -m);
    let (lo, hi) = (scan[k - 1].0, scan[k + 1].0);
    let (c, m) = golden_max(&mut neg, lo, hi, 0.05 / (lo + hi))?;
    Ok((c, -m))
}

/// Figure 7: wheel response magnitude over damping and frequency, both models, and the optimal
/// damping of each.
fn fig07(fx: &Fixtures) -> Result<(Vec<Figure>, Map<String, Value>)> {
    let g = grid(0.1, 30.0, 0.1)?;
    let band = grid(5.0, 30.0, 0.05)?;
    let cs = fig07_dampings();
    let mut figs = vec![];
    let mut summary = Map::new();
    for (id, name, key, label) in [
        ("fig07a", "quarter-car-kelvin-voigt", "kelvin_voigt", "ordinary (Kelvin-Voigt) model"),
        ("fig07b", "quarter-car-maxwell", "maxwell", "damper with a spring in series (Maxwell)"),
    ] {
        let doc = fx.vehicle(name)?;
        let per_c: Vec<(Vec<f64>, f64)> = cs
            .par_iter()
            .map(|&c| {
                let mut d = doc.clone();
                d.set(&Override::number("suspension.damping", c))?;
                let v: Vehicle = d.build()?;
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
        let (c_opt, m_opt) = optimal_damping(&doc, &scan)?;
        summary.insert(format!("optimal_damping_{key}_ns_per_m"), json!(round_to(c_opt, 0.1)));
        summary.insert(format!("optimal_damping_{key}_wheel_hop_peak"), json!(m_opt));
        let mut at_opt = doc.clone();
        at_opt.set(&Override::number("suspension.damping", c_opt))?;
        let v_opt = at_opt.build()?;
        let p_opt = peak(&v_opt, &v_opt.input("heave")?, "wheel", &band)?;
        summary.insert(format!("optimal_damping_{key}_peak_freq_hz"), json!(p_opt.freq_hz));
        for c in [1700.0, 2000.0] {
            summary.insert(
                format!("wheel_hop_peak_at_{c}_{key}"),
                json!(wheel_hop_peak(&doc, c, &band)?),
            );
        }
        figs.push(Figure {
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
        });
    }
    // the paper's Figure 6a statement: body transmissibility about 0.4 at the wheel-hop mode,
    // read here at the frequency of the wheel's peak above 5 Hz (c = 2000 N·s/m)
    for (name, key) in
        [("quarter-car-kelvin-voigt", "kelvin_voigt"), ("quarter-car-maxwell", "maxwell")]
    {
        let v = fx.vehicle(name)?.build()?;
        let heave = v.input("heave")?;
        let hop = peak(&v, &heave, "wheel", &band)?;
        let body = frf(&v, &heave, &FrequencyGrid::from_list(vec![hop.freq_hz])?)?
            .dof("body")
            .unwrap_or_default();
        summary.insert(
            format!("wheel_hop_body_transmissibility_{key}"),
            json!({"magnitude": body.first().map(|z| z.norm()), "wheel_hop_freq_hz": hop.freq_hz}),
        );
    }
    Ok((figs, summary))
}

/// The interior local maxima `[freq_hz, magnitude]` of every column after the first, for the
/// report ("the seat bounce peak near 9 Hz").
fn local_maxima(t: &Table) -> Value {
    let x = &t.columns[0];
    let xs = t.column(x).unwrap_or_default();
    let mut m = Map::new();
    for c in &t.columns[1..] {
        let y = t.column(c).unwrap_or_default();
        let peaks: Vec<Value> = (1..y.len().saturating_sub(1))
            .filter(|&k| y[k] > y[k - 1] && y[k] >= y[k + 1])
            .map(|k| json!([xs[k], y[k]]))
            .collect();
        m.insert(c.clone(), Value::Array(peaks));
    }
    Value::Object(m)
}

fn round_to(v: f64, q: f64) -> f64 {
    (v / q).round() * q
}

/// Figures 8–10: body and seat-occupant transmissibilities of the full vehicle for heave, pitch
/// and roll input, 0.5–20 Hz.
fn full_vehicle_transmissibility(fx: &Fixtures, id: &str, input: &str) -> Result<Vec<Figure>> {
    let v = fx.vehicle("full-vehicle")?.build()?;
    let g = grid(0.5, 20.0, 0.025)?;
    let r = frf(&v, &v.input(input)?, &g)?;
    let n = &id[3..];
    let mut figs = vec![];
    for (suffix, part, dofs) in [
        ("a", "vehicle body", ["body_heave", "body_pitch", "body_roll"]),
        ("b", "seat-occupant", ["seat_bounce", "seat_pitch", "seat_roll"]),
    ] {
        let mut t = Table::new(&["freq_hz", "bounce", "pitch", "roll"]);
        let cols: Vec<Vec<f64>> = dofs
            .iter()
            .map(|d| Ok(dof_col(&r, d)?.iter().map(|z| z.norm()).collect()))
            .collect::<Result<_>>()?;
        for (k, f) in g.freqs().iter().enumerate() {
            t.push(vec![*f, cols[0][k], cols[1][k], cols[2][k]]);
        }
        figs.push(Figure {
            id: format!("{id}{suffix}"),
            title: format!("Figure {}{suffix}: {part} response to {input} input (unit displacement at every wheel)", n.trim_start_matches('0')),
            table: t,
            plot: lines(
                "freq_hz",
                vec![Series::line("bounce", "bounce (m/m)"), Series::line("pitch", "pitch (rad/m)"), Series::line("roll", "roll (rad/m)")],
                "Frequency (Hz)",
                "Transmissibility (m/m, rad/m)",
                Scale::Log,
            ),
        });
    }
    Ok(figs)
}

/// Table 3 of the paper: natural frequencies, measured (paper) against the model, and the
/// identification of the seat mount spacing.
fn table3(fx: &Fixtures) -> Result<(Figure, Map<String, Value>)> {
    let doc = fx.vehicle("full-vehicle")?;
    let v = doc.build()?;
    let m = vehicle_modes(&v)?;
    let rows: [(&str, f64, &str); 10] = [
        ("body heave", 1.75, "body_heave"),
        ("body pitch", 2.0, "body_pitch"),
        ("body roll", 2.5, "body_roll"),
        ("wheel hop front left", 13.0, "wheel_fl"),
        ("wheel hop front right", 13.0, "wheel_fr"),
        ("wheel hop rear left", 14.0, "wheel_rl"),
        ("wheel hop rear right", 14.0, "wheel_rr"),
        ("occupant bounce", 9.0, "seat_bounce"),
        ("occupant pitch", 6.5, "seat_pitch"),
        ("occupant roll", 4.0, "seat_roll"),
    ];
    let mut t = Table::new(&["paper_hz", "model_natural_hz", "model_damped_hz", "damping_ratio"]);
    let mut labels = vec![];
    for (name, paper, dof) in rows {
        let md =
            m.mode_of(dof).ok_or_else(|| Error::Settings(format!("no mode dominated by {dof}")))?;
        labels.push(name.to_string());
        t.push(vec![paper, md.natural_freq_hz, md.damped_freq_hz, md.damping_ratio]);
    }
    t.labels = Some(("mode".into(), labels));
    // seat geometry: the fixture's identified values, and a fresh identification from 0.2 m
    let keys = ["seat.mount_half_spacing_x".to_string(), "seat.mount_half_spacing_y".to_string()];
    let targets = [
        Target { dof: "seat_pitch".into(), freq_hz: 6.5 },
        Target { dof: "seat_roll".into(), freq_hz: 4.0 },
    ];
    let mut fresh = doc.clone();
    for k in &keys {
        fresh.set(&Override::number(k, 0.2))?;
    }
    let cal = calibrate_doc(&fresh, &keys, &targets, 1e-6)?;
    let mut summary = Map::new();
    summary.insert(
        "seat_geometry".into(),
        json!({
            "r_p_m": doc.number(&keys[0]),
            "r_r_m": doc.number(&keys[1]),
            "identified_from_0_2_m": {"r_p_m": cal.values[0], "r_r_m": cal.values[1], "pitch_hz": cal.achieved[0], "roll_hz": cal.achieved[1]},
        }),
    );
    let fig = Figure {
        id: "table3".into(),
        title: "Table 3: natural frequencies, paper against model".into(),
        table: t,
        plot: Plot::lines(
            "paper_hz",
            vec![Series {
                markers: true,
                ..Series::line("model_natural_hz", "model natural frequency")
            }],
            "Paper (Table 3) frequency (Hz)",
            "Model natural frequency (Hz)",
            Scale::Linear,
            Scale::Linear,
        ),
    };
    Ok((fig, summary))
}

/// Beyond the paper: seat vertical acceleration PSD on an ISO 8608 class C road at 20 m/s
/// (independent tracks), Table 4 vehicle with and without top mounts.
fn road_c(fx: &Fixtures) -> Result<(Figure, Map<String, Value>)> {
    use crate::random_road::{DEFAULT_POINTS, seat_response};
    use ride_road::spectrum::{Iso8608, RoadClass, Tracks};
    let doc = fx.vehicle("full-vehicle")?;
    let with = doc.build()?;
    let mut no_tm = doc.clone();
    for axle in ["front", "rear"] {
        no_tm.remove(&format!("{axle}.top_mount_stiffness"));
    }
    let without = no_tm.build()?;
    let road = Iso8608::class(RoadClass::C);
    let a = seat_response(&with, &road, 20.0, Tracks::Independent, 0.5, 80.0, DEFAULT_POINTS)?;
    let b = seat_response(&without, &road, 20.0, Tracks::Independent, 0.5, 80.0, DEFAULT_POINTS)?;
    let mut t = Table::new(&["freq_hz", "road_psd", "with_top_mount", "without_top_mount"]);
    for k in 0..a.freq_hz.len() {
        t.push(vec![a.freq_hz[k], a.road_psd[k], a.seat_accel_psd[k], b.seat_accel_psd[k]]);
    }
    let mut summary = Map::new();
    summary.insert(
        "random_road_class_c_20mps".into(),
        json!({
            "tracks": "independent",
            "band_hz": [a.band_hz.0, a.band_hz.1],
            "with_top_mount": {"seat_accel_rms": a.seat_accel_rms, "seat_accel_rms_wk": a.seat_accel_rms_wk},
            "without_top_mount": {"seat_accel_rms": b.seat_accel_rms, "seat_accel_rms_wk": b.seat_accel_rms_wk},
        }),
    );
    let fig = Figure {
        id: "roadC".into(),
        title:
            "Seat vertical acceleration PSD, ISO 8608 class C road at 20 m/s (independent tracks)"
                .into(),
        table: t,
        plot: Plot::lines(
            "freq_hz",
            vec![
                Series::line("with_top_mount", "with top mounts (Maxwell)"),
                Series::line("without_top_mount", "without top mounts (Kelvin-Voigt)"),
            ],
            "Frequency (Hz)",
            "Seat acceleration PSD ((m/s²)²/Hz)",
            Scale::Log,
            Scale::Log,
        ),
    };
    Ok((fig, summary))
}

/// Figures 11–13 (section 3.4): seat vertical acceleration and predicted DCI at v = 0.05 m/s,
/// 1–15 Hz, for heave, pitch and roll input, and the seat variants of Figure 13.
fn prediction_figures(fx: &Fixtures) -> Result<(Vec<Figure>, Map<String, Value>)> {
    use crate::pipeline::{Settings, predict_patterns};
    let fits = synthetic_fits(fx)?;
    let model = StevensModel::new(&fits).map_err(|e| Error::Settings(e.to_string()))?;
    let doc = fx.vehicle("full-vehicle")?;
    let v = doc.build()?;
    let s = Settings::new(grid(1.0, 15.0, 0.05)?);
    let curves = predict_patterns(&v, &Motion::ALL, &model, &s)?;
    let freqs = s.grid.freqs();
    let mut f11 = Table::new(&["freq_hz", "heave", "pitch", "roll"]);
    let mut f12 =
        Table::new(&["freq_hz", "heave", "pitch", "roll", "heave_raw", "pitch_raw", "roll_raw"]);
    for (k, f) in freqs.iter().enumerate() {
        let p = |m: usize| &curves[m].points[k];
        f11.push(vec![*f, p(0).accel, p(1).accel, p(2).accel]);
        f12.push(vec![
            *f,
            p(0).dci.rounded,
            p(1).dci.rounded,
            p(2).dci.rounded,
            p(0).dci.raw,
            p(1).dci.raw,
            p(2).dci.raw,
        ]);
    }
    let mut summary = Map::new();
    // Figure 11: the order of the inputs, band by band
    let mean_in = |c: usize, lo: f64, hi: f64| {
        let pts: Vec<f64> = curves[c]
            .points
            .iter()
            .filter(|p| p.freq_hz >= lo && p.freq_hz <= hi)
            .map(|p| p.accel)
            .collect();
        pts.iter().sum::<f64>() / pts.len() as f64
    };
    let mut order = Map::new();
    for (lo, hi) in [(1.0, 4.0), (4.0, 8.0), (8.0, 12.0), (12.0, 15.0), (1.0, 15.0)] {
        order.insert(format!("{lo}-{hi}_hz"), json!({"heave": mean_in(0, lo, hi), "pitch": mean_in(1, lo, hi), "roll": mean_in(2, lo, hi)}));
    }
    summary.insert("fig11_mean_seat_accel_mps2".into(), Value::Object(order));
    let mut dci = Map::new();
    for c in &curves {
        dci.insert(
            c.input.to_string(),
            json!({"peak_dci": c.peak_dci(), "mean_dci": c.mean_dci()}),
        );
    }
    summary.insert("fig12_dci".into(), Value::Object(dci));
    summary.insert("fig11_12_stevens".into(), json!("SYNTHETIC ratings (fixtures/stevens/synthetic-ratings.csv) fitted per motion and frequency"));

    // Wheel-hop amplification: seat acceleration near the wheel hop, with and without top mounts
    let mut no_tm = doc.clone();
    for axle in ["front", "rear"] {
        no_tm.remove(&format!("{axle}.top_mount_stiffness"));
    }
    let kv = no_tm.build()?;
    // each model's front wheel-hop frequency from its modes (the Kelvin-Voigt response has no
    // wheel-hop peak of its own at the seat, so a peak search would find the band edge)
    let f_with =
        vehicle_modes(&v)?.mode_of("wheel_fl").map(|m| m.natural_freq_hz).unwrap_or(f64::NAN);
    let f_without =
        vehicle_modes(&kv)?.mode_of("wheel_fl").map(|m| m.natural_freq_hz).unwrap_or(f64::NAN);
    let at = |x: &Vehicle, f: f64| -> Result<f64> {
        Ok(seat_accel(x, &FrequencyGrid::from_list(vec![f])?)?[0])
    };
    let (aw, ak, ak_same) = (at(&v, f_with)?, at(&kv, f_without)?, at(&kv, f_with)?);
    // the headline ratio is taken at the wheel-hop frequency of the car with top mounts, where
    // the paper's Figure 11 shows the wheel-hop peak; both readings are reported
    summary.insert("wheel_hop_seat_accel_ratio".into(), json!(aw / ak_same));
    summary.insert(
        "wheel_hop_seat_accel".into(),
        json!({
            "with_top_mount": {"wheel_hop_hz": f_with, "seat_accel_mps2": aw},
            "without_top_mount": {"wheel_hop_hz": f_without, "seat_accel_mps2": ak},
            "without_top_mount_at_the_same_frequency_mps2": ak_same,
            "ratio_at_the_same_frequency": aw / ak_same,
            "ratio_at_each_models_own_wheel_hop": aw / ak,
            "definition": "seat vertical acceleration, heave input at 0.05 m/s, at the front wheel-hop natural frequency of the vehicle with top mounts, divided by that of the vehicle without (Kelvin-Voigt corners, same hub masses) at the same frequency",
        }),
    );

    // Figure 13: seat vertical stiffness at 20 %, then also seat vertical damping at 175 %
    let ks = doc
        .number("seat.mount_stiffness")
        .ok_or_else(|| Error::Settings("seat.mount_stiffness missing".into()))?;
    let cs = doc
        .number("seat.mount_damping")
        .ok_or_else(|| Error::Settings("seat.mount_damping missing".into()))?;
    let mut soft = doc.clone();
    soft.set(&Override::number("seat.mount_stiffness", 0.2 * ks))?;
    let mut soft_damped = soft.clone();
    soft_damped.set(&Override::number("seat.mount_damping", 1.75 * cs))?;
    let variants = [v.clone(), soft.build()?, soft_damped.build()?];
    let vc: Vec<crate::pipeline::Curve> = variants
        .par_iter()
        .map(|x| Ok(predict_patterns(x, &[Motion::Heave], &model, &s)?.remove(0)))
        .collect::<Result<_>>()?;
    let cols = ["freq_hz", "baseline", "stiffness_20pct", "stiffness_20pct_damping_175pct"];
    let mut f13 = Table::new(&cols);
    let mut f13a = Table::new(&cols);
    for (k, f) in freqs.iter().enumerate() {
        f13.push(vec![
            *f,
            vc[0].points[k].dci.raw,
            vc[1].points[k].dci.raw,
            vc[2].points[k].dci.raw,
        ]);
        f13a.push(vec![*f, vc[0].points[k].accel, vc[1].points[k].accel, vc[2].points[k].accel]);
    }
    let band_mean = |c: &crate::pipeline::Curve, lo: f64, hi: f64| {
        let p: Vec<f64> = c
            .points
            .iter()
            .filter(|p| p.freq_hz >= lo && p.freq_hz <= hi)
            .map(|p| p.dci.raw)
            .collect();
        p.iter().sum::<f64>() / p.len() as f64
    };
    let mut m13 = Map::new();
    for (c, name) in vc.iter().zip(&cols[1..]) {
        m13.insert(
            (*name).into(),
            json!({
                "peak_dci": c.peak_dci(), "mean_dci_1_15_hz": c.mean_dci(),
                "mean_dci_4_6_hz": band_mean(c, 4.0, 6.0), "mean_dci_6_12_hz": band_mean(c, 6.0, 12.0), "mean_dci_12_15_hz": band_mean(c, 12.0, 15.0),
            }),
        );
    }
    summary.insert("fig13".into(), Value::Object(m13));

    let three = |y: &str| {
        lines(
            "freq_hz",
            vec![
                Series::line("heave", "heave input"),
                Series::line("pitch", "pitch input"),
                Series::line("roll", "roll input"),
            ],
            "Frequency (Hz)",
            y,
            Scale::Linear,
        )
    };
    let var_series = vec![
        Series::line("baseline", "baseline (Table 4)"),
        Series::line("stiffness_20pct", "seat stiffness 20 %"),
        Series::line("stiffness_20pct_damping_175pct", "seat stiffness 20 %, damping 175 %"),
    ];
    let figs = vec![
        Figure { id: "fig11".into(), title: "Figure 11: seat vertical acceleration, 0.05 m/s at every wheel".into(), table: f11, plot: three("Seat vertical acceleration (m/s²)") },
        Figure {
            id: "fig12".into(),
            title: "Figure 12: predicted DCI, rounded (SYNTHETIC Stevens parameters)".into(),
            table: f12,
            plot: lines(
                "freq_hz",
                vec![
                    Series::line("heave", "heave, rounded"),
                    Series::line("pitch", "pitch, rounded"),
                    Series::line("roll", "roll, rounded"),
                    Series { colour: Some(0), ..Series::line("heave_raw", "heave, raw") },
                    Series { colour: Some(1), ..Series::line("pitch_raw", "pitch, raw") },
                    Series { colour: Some(2), ..Series::line("roll_raw", "roll, raw") },
                ],
                "Frequency (Hz)",
                "DCI (Table 5 scale)",
                Scale::Linear,
            ),
        },
        Figure {
            id: "fig13".into(),
            title: "Figure 13: seat variants, heave input: predicted DCI (raw, SYNTHETIC Stevens parameters)".into(),
            table: f13,
            plot: lines("freq_hz", var_series.clone(), "Frequency (Hz)", "DCI (raw)", Scale::Linear),
        },
        Figure {
            id: "fig13_accel".into(),
            title: "Figure 13: seat variants, heave input: seat vertical acceleration".into(),
            table: f13a,
            plot: lines("freq_hz", var_series, "Frequency (Hz)", "Seat vertical acceleration (m/s²)", Scale::Linear),
        },
        iso_against_stevens(&curves[0]),
    ];
    Ok((figs, summary))
}

/// Beyond the paper: the industry baseline beside the in-situ model for heave input. Each curve
/// is divided by its own maximum over 1–15 Hz, since DCI and m/s² have no common scale: what
/// matters is where each puts the worst frequencies.
fn iso_against_stevens(heave: &crate::pipeline::Curve) -> Figure {
    let pts = &heave.points;
    let max = |f: &dyn Fn(&crate::pipeline::Point) -> f64| {
        pts.iter().map(f).fold(f64::MIN_POSITIVE, f64::max)
    };
    let (m_dci, m_wk, m_a) = (max(&|p| p.dci.raw), max(&|p| p.accel_wk), max(&|p| p.accel));
    let mut t = Table::new(&["freq_hz", "stevens_dci", "iso_wk_accel", "unweighted_accel"]);
    for p in pts {
        t.push(vec![p.freq_hz, p.dci.raw / m_dci, p.accel_wk / m_wk, p.accel / m_a]);
    }
    Figure {
        id: "iso2631".into(),
        title: "Heave input: Stevens DCI against ISO 2631-1 Wk (each / its maximum)".into(),
        table: t,
        plot: lines(
            "freq_hz",
            vec![
                Series::line("stevens_dci", "Stevens DCI (synthetic)"),
                Series::line("iso_wk_accel", "ISO 2631-1 Wk-weighted"),
                Series::line("unweighted_accel", "unweighted acceleration"),
            ],
            "Frequency (Hz)",
            "Relative to its maximum over 1-15 Hz",
            Scale::Linear,
        ),
    }
}

/// Seat vertical acceleration for heave input at 0.05 m/s, per frequency.
fn seat_accel(v: &Vehicle, g: &FrequencyGrid) -> Result<Vec<f64>> {
    let r = frf(v, &v.input("heave")?, g)?;
    let seat = dof_col(&r, "seat_bounce")?;
    Ok(g.freqs()
        .iter()
        .zip(seat)
        .map(|(f, z)| 2.0 * std::f64::consts::PI * f * crate::pipeline::DEFAULT_VELOCITY * z.norm())
        .collect())
}

/// One line of the paper-against-toolkit report.
struct ReportRow {
    what: String,
    source: &'static str,
    paper: String,
    ours: String,
}

fn get<'a>(v: &'a Value, path: &[&str]) -> Option<&'a Value> {
    path.iter().try_fold(v, |v, k| v.get(*k))
}

fn num(v: &Value, path: &[&str]) -> Option<f64> {
    get(v, path).and_then(Value::as_f64)
}

/// The paper's numbers beside the toolkit's, as Markdown, from the figures computed in `set`
/// (rows whose figures were not computed are left out). `docs/reproduction.md` explains each.
pub fn report(set: &FigureSet) -> String {
    let s = Value::Object(set.summary.clone());
    let mut rows: Vec<ReportRow> = vec![];
    fn row(
        rows: &mut Vec<ReportRow>,
        what: &str,
        source: &'static str,
        paper: &str,
        ours: Option<String>,
    ) {
        if let Some(ours) = ours {
            rows.push(ReportRow { what: what.into(), source, paper: paper.into(), ours });
        }
    }
    let f = |path: &[&str], digits: usize| num(&s, path).map(|x| format!("{x:.digits$}"));
    for m in ["heave", "pitch", "roll"] {
        let (pm, psd) = match m {
            "heave" => ("0.51", "0.05"),
            "pitch" => ("0.47", "0.02"),
            _ => ("0.57", "0.03"),
        };
        row(
            &mut rows,
            &format!("Stevens χ mean, {m} (SYNTHETIC ratings)"),
            "§3.1, Fig. 4",
            pm,
            f(&["stevens", m, "chi_mean"], 3),
        );
        row(
            &mut rows,
            &format!("Stevens χ sd over frequency, {m} (SYNTHETIC ratings)"),
            "§3.1, Fig. 4",
            psd,
            f(&["stevens", m, "chi_sd"], 3),
        );
    }
    row(
        &mut rows,
        "wheel-hop body transmissibility, Maxwell quarter car",
        "§3.2, Fig. 6a (measured car)",
        "≈ 0.4",
        f(&["wheel_hop_body_transmissibility_maxwell", "magnitude"], 3),
    );
    row(
        &mut rows,
        "optimal damping for the wheel-hop peak, Maxwell (N·s/m)",
        "§3.2, Fig. 7b",
        "≈ 1700",
        f(&["optimal_damping_maxwell_ns_per_m"], 1),
    );
    row(
        &mut rows,
        "wheel-hop peak at 1700 / at the optimum, Maxwell",
        "§3.2, Fig. 7b",
        "minimum near 1700",
        num(&s, &["wheel_hop_peak_at_1700_maxwell"])
            .zip(num(&s, &["optimal_damping_maxwell_wheel_hop_peak"]))
            .map(|(a, b)| format!("{a:.3} / {b:.3}")),
    );
    if let Some(t) = set.figures.iter().find(|x| x.id == "table3")
        && let Some((_, labels)) = &t.table.labels
    {
        for (l, r) in labels.iter().zip(&t.table.rows) {
            rows.push(ReportRow {
                what: format!("Table 3 {l} (Hz, model: undamped natural)"),
                source: "Table 3",
                paper: format!("{}", r[0]),
                ours: format!("{:.2}", r[1]),
            });
        }
    }
    if let Some(t) = set.figures.iter().find(|x| x.id == "table3") {
        // §2.2.2 after eq. (9): wheel-hop acceleration amplified ~7× over body bounce, as the
        // ratio of the two natural frequencies
        let hz = |label: &str| {
            t.table
                .labels
                .as_ref()
                .and_then(|(_, l)| l.iter().position(|x| x == label))
                .map(|k| t.table.rows[k][1])
        };
        row(
            &mut rows,
            "front wheel-hop / body heave natural frequency",
            "§2.2.2, after eq. (9)",
            "≈ 7",
            hz("wheel hop front left").zip(hz("body heave")).map(|(a, b)| format!("{:.2}", a / b)),
        );
    }
    row(
        &mut rows,
        "seat mount half-spacing r_p, r_r (m), identified",
        "not given; NOTES.md note 8",
        "–",
        num(&s, &["seat_geometry", "r_p_m"])
            .zip(num(&s, &["seat_geometry", "r_r_m"]))
            .map(|(a, b)| format!("{a:.4}, {b:.4}")),
    );
    row(
        &mut rows,
        "seat acceleration at the wheel hop, with / without top mount",
        "abstract, §3.4",
        "≈ 3",
        f(&["wheel_hop_seat_accel_ratio"], 2),
    );
    row(
        &mut rows,
        "mean seat acceleration 1–15 Hz, heave / pitch / roll (m/s²)",
        "§3.4, Fig. 11: pitch lowest, roll broad",
        "pitch lowest",
        ["heave", "pitch", "roll"]
            .iter()
            .map(|m| num(&s, &["fig11_mean_seat_accel_mps2", "1-15_hz", m]))
            .collect::<Option<Vec<f64>>>()
            .map(|v| format!("{:.2} / {:.2} / {:.2}", v[0], v[1], v[2])),
    );
    // the mean DCI of one Figure 13 band, from one variant to another
    let shift = |from: &str, to: &str, band: &str| {
        num(&s, &["fig13", from, band])
            .zip(num(&s, &["fig13", to, band]))
            .map(|(a, c)| format!("{a:.2} → {c:.2}"))
    };
    row(
        &mut rows,
        "Fig. 13, mean DCI 4–6 Hz: soft seat → soft + damped",
        "§3.4: slight improvement",
        "decreases",
        shift("stiffness_20pct", "stiffness_20pct_damping_175pct", "mean_dci_4_6_hz"),
    );
    row(
        &mut rows,
        "Fig. 13, mean DCI 12–15 Hz: soft seat → soft + damped",
        "§3.4: poorer beyond ~12 Hz",
        "increases",
        shift("stiffness_20pct", "stiffness_20pct_damping_175pct", "mean_dci_12_15_hz"),
    );
    row(
        &mut rows,
        "Fig. 13, mean DCI 6–12 Hz: baseline → soft seat",
        "§3.4: comfort improves after ~6 Hz",
        "decreases",
        shift("baseline", "stiffness_20pct", "mean_dci_6_12_hz"),
    );
    row(
        &mut rows,
        "class C road at 20 m/s, seat r.m.s. with / without top mounts (m/s²)",
        "beyond the paper",
        "–",
        num(&s, &["random_road_class_c_20mps", "with_top_mount", "seat_accel_rms"])
            .zip(num(&s, &["random_road_class_c_20mps", "without_top_mount", "seat_accel_rms"]))
            .map(|(a, c)| format!("{a:.3} / {c:.3}")),
    );
    let mut out = String::from(
        "# The paper's numbers beside ours\n\nComputed by `ride figures`; docs/reproduction.md says, for each, whether it agrees and why not.\nStevens results rest on SYNTHETIC ratings (fixtures/stevens/README.md).\n\n| quantity | source | paper | toolkit |\n|---|---|---|---|\n",
    );
    for r in rows {
        out.push_str(&format!("| {} | {} | {} | {} |\n", r.what, r.source, r.paper, r.ours));
    }
    out
}
