//! Figures 8–10 (the full vehicle's body and seat-occupant transmissibilities for heave, pitch
//! and roll input) and Table 3 (natural frequencies, with the identification of the seat mount
//! spacing).

use crate::summary::{SeatGeometry, Table3Mode, Table3Summary};
use crate::{Error, Fixtures, Result, dof_col, freq_lines, grid};
use ride::modes::{Target, calibrate_doc, vehicle_modes};
use ride::response::frf;
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride::vehicle::Override;
use std::collections::BTreeMap;

/// Table 3 of the paper: the mode's name, the measured frequency (Hz) and the DOF that dominates
/// the mode in the model.
pub const TABLE3: [(&str, f64, &str); 10] = [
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

/// Figures 8–10 (`id` is fig08, fig09 or fig10): body (a) and seat-occupant (b) response to
/// `input` at unit displacement at every wheel, 0.5–20 Hz.
///
/// # Errors
/// Any error reading or solving the full-vehicle fixture.
pub fn transmissibility(fx: &Fixtures, id: &str, input: &str) -> Result<Vec<Figure>> {
    let v = fx.vehicle("full-vehicle")?.build()?;
    let g = grid(0.5, 20.0, 0.025)?;
    let r = frf(&v, &v.input(input)?, &g)?;
    let n = id.trim_start_matches("fig").trim_start_matches('0');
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
            title: format!(
                "Figure {n}{suffix}: {part} response to {input} input (unit displacement at every wheel)"
            ),
            table: t,
            plot: freq_lines(
                &[("bounce", "bounce (m/m)"), ("pitch", "pitch (rad/m)"), ("roll", "roll (rad/m)")],
                "Transmissibility (m/m, rad/m)",
                Scale::Log,
            ),
        });
    }
    Ok(figs)
}

/// The interior local maxima `[freq_hz, magnitude]` of every column after the first ("the seat
/// bounce peak near 9 Hz").
pub fn local_maxima(fig: &Figure) -> BTreeMap<String, Vec<[f64; 2]>> {
    let t = &fig.table;
    let xs = t.column(&t.columns[0]).unwrap_or_default();
    let mut m = BTreeMap::new();
    for c in &t.columns[1..] {
        let y = t.column(c).unwrap_or_default();
        let peaks = (1..y.len().saturating_sub(1))
            .filter(|&k| y[k] > y[k - 1] && y[k] >= y[k + 1])
            .map(|k| [xs[k], y[k]])
            .collect();
        m.insert(c.clone(), peaks);
    }
    m
}

/// Table 3: natural frequencies, measured (paper) against the model, and the identification of
/// the seat mount spacing.
///
/// # Errors
/// Any error reading the fixture or computing its modes; [`Error::Fixture`] when a mode of
/// Table 3 has no dominant DOF in the model.
pub fn table3(fx: &Fixtures) -> Result<(Figure, Table3Summary)> {
    let doc = fx.vehicle("full-vehicle")?;
    let m = vehicle_modes(&doc.build()?)?;
    let mut t = Table::new(&["paper_hz", "model_natural_hz", "model_damped_hz", "damping_ratio"]);
    let mut modes = vec![];
    for (name, paper, dof) in TABLE3 {
        let md = m
            .mode_of(dof)
            .ok_or_else(|| Error::Fixture(format!("no mode is dominated by `{dof}`")))?;
        t.push(vec![paper, md.natural_freq_hz, md.damped_freq_hz, md.damping_ratio]);
        modes.push(Table3Mode {
            mode: name.into(),
            paper_hz: paper,
            model_natural_hz: md.natural_freq_hz,
        });
    }
    t.labels = Some(("mode".into(), TABLE3.iter().map(|r| r.0.to_string()).collect()));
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
    Ok((fig, Table3Summary { modes, seat_geometry: seat_geometry(fx)? }))
}

/// The fixture's seat mount half-spacings, and a fresh identification from 0.2 m that puts the
/// seat pitch and roll modes at Table 3's 6.5 and 4 Hz (`docs/model.md`, "Seat geometry").
fn seat_geometry(fx: &Fixtures) -> Result<SeatGeometry> {
    let doc = fx.vehicle("full-vehicle")?;
    let keys = ["seat.mount_half_spacing_x".to_string(), "seat.mount_half_spacing_y".to_string()];
    let number = |k: &str| {
        doc.number(k).ok_or_else(|| Error::Fixture(format!("the full vehicle has no `{k}`")))
    };
    let targets = [Target::mode("seat_pitch", 6.5), Target::mode("seat_roll", 4.0)];
    let mut fresh = doc.clone();
    for k in &keys {
        fresh.set(&Override::number(k, 0.2))?;
    }
    let cal = calibrate_doc(&fresh, &keys, &targets, 1e-6)?;
    Ok(SeatGeometry {
        r_p_m: number(&keys[0])?,
        r_r_m: number(&keys[1])?,
        identified_r_p_m: cal.values[0],
        identified_r_r_m: cal.values[1],
        identified_pitch_hz: cal.achieved[0],
        identified_roll_hz: cal.achieved[1],
    })
}
