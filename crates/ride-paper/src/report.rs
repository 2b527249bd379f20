//! The paper's numbers beside ours: each report row is data (the quantity, where the paper says
//! it, the paper's value, and an accessor on the typed [`Summary`]), and [`markdown`] renders
//! the rows whose figure groups were computed. `docs/reproduction.md` says, for each, whether it
//! agrees and why not.

use crate::Summary;
use crate::full_vehicle::TABLE3;

/// Reads the toolkit's numbers for a row from the summary: `None` when the row's figure group
/// was not computed.
pub type Accessor = Box<dyn Fn(&Summary) -> Option<Vec<f64>> + Send + Sync>;

/// One row of the report.
pub struct ReportRow {
    /// What is compared, with its unit.
    pub quantity: String,
    /// Where the paper gives it.
    pub source: &'static str,
    /// The paper's value, as the paper states it.
    pub paper: String,
    /// The toolkit's value or values.
    pub value: Accessor,
    /// Decimals to print.
    pub digits: usize,
    /// Between several values.
    pub separator: &'static str,
}

impl std::fmt::Debug for ReportRow {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ReportRow").field("quantity", &self.quantity).finish_non_exhaustive()
    }
}

impl ReportRow {
    fn new(
        quantity: impl Into<String>,
        source: &'static str,
        paper: impl Into<String>,
        digits: usize,
        value: impl Fn(&Summary) -> Option<Vec<f64>> + Send + Sync + 'static,
    ) -> Self {
        Self {
            quantity: quantity.into(),
            source,
            paper: paper.into(),
            value: Box::new(value),
            digits,
            separator: " / ",
        }
    }

    fn separated(self, separator: &'static str) -> Self {
        Self { separator, ..self }
    }

    /// The toolkit's value as printed, if its figure group was computed.
    pub fn ours(&self, s: &Summary) -> Option<String> {
        let v = (self.value)(s)?;
        let d = self.digits;
        Some(v.iter().map(|x| format!("{x:.d$}")).collect::<Vec<_>>().join(self.separator))
    }
}

/// The rows of the Stevens fit (Figures 4, 5): the χ mean and sd per motion.
fn stevens_rows() -> Vec<ReportRow> {
    let mut rows = vec![];
    for (m, mean, sd) in
        [("heave", "0.51", "0.05"), ("pitch", "0.47", "0.02"), ("roll", "0.57", "0.03")]
    {
        let stats = move |s: &Summary| {
            let st = s.stevens.as_ref()?;
            Some(match m {
                "heave" => st.heave,
                "pitch" => st.pitch,
                _ => st.roll,
            })
        };
        rows.push(ReportRow::new(
            format!("Stevens χ mean, {m} (SYNTHETIC ratings)"),
            "§3.1, Fig. 4",
            mean,
            3,
            move |s| Some(vec![stats(s)?.chi_mean]),
        ));
        rows.push(ReportRow::new(
            format!("Stevens χ sd over frequency, {m} (SYNTHETIC ratings)"),
            "§3.1, Fig. 4",
            sd,
            3,
            move |s| Some(vec![stats(s)?.chi_sd]),
        ));
    }
    rows
}

/// The quarter-car rows (Figures 6, 7).
fn quarter_car_rows() -> Vec<ReportRow> {
    let mx = |s: &Summary| s.quarter_car.map(|q| q.maxwell);
    vec![
        ReportRow::new(
            "wheel-hop body transmissibility, Maxwell quarter car",
            "§3.2, Fig. 6a (measured car)",
            "≈ 0.4",
            3,
            move |s| Some(vec![mx(s)?.wheel_hop_body_transmissibility]),
        ),
        ReportRow::new(
            "optimal damping for the wheel-hop peak, Maxwell (N·s/m)",
            "§3.2, Fig. 7b",
            "≈ 1700",
            1,
            move |s| Some(vec![mx(s)?.optimal_damping_ns_per_m]),
        ),
        ReportRow::new(
            "wheel-hop peak at 1700 / at the optimum, Maxwell",
            "§3.2, Fig. 7b",
            "minimum near 1700",
            3,
            move |s| mx(s).map(|m| vec![m.wheel_hop_peak_at_1700, m.wheel_hop_peak_at_optimum]),
        ),
    ]
}

/// Table 3's rows, the wheel-hop ratio of §2.2.2 and the identified seat geometry.
fn table3_rows() -> Vec<ReportRow> {
    let mut rows: Vec<ReportRow> = TABLE3
        .iter()
        .map(|&(mode, paper, _)| {
            ReportRow::new(
                format!("Table 3 {mode} (Hz, model: undamped natural)"),
                "Table 3",
                format!("{paper}"),
                2,
                move |s| Some(vec![s.table3.as_ref()?.model_hz(mode)?]),
            )
        })
        .collect();
    // §2.2.2 after eq. (9): wheel-hop acceleration amplified ~7× over body bounce, read as the
    // ratio of the two natural frequencies
    rows.push(ReportRow::new(
        "front wheel-hop / body heave natural frequency",
        "§2.2.2, after eq. (9)",
        "≈ 7",
        2,
        |s| {
            let t = s.table3.as_ref()?;
            Some(vec![t.model_hz("wheel hop front left")? / t.model_hz("body heave")?])
        },
    ));
    rows.push(
        ReportRow::new(
            "seat mount half-spacing r_p, r_r (m), identified",
            "not given; docs/model.md \"Seat geometry\"",
            "–",
            4,
            |s| s.table3.as_ref().map(|t| vec![t.seat_geometry.r_p_m, t.seat_geometry.r_r_m]),
        )
        .separated(", "),
    );
    rows
}

/// The prediction rows (Figures 11–13) and the class C road.
fn prediction_rows() -> Vec<ReportRow> {
    use crate::summary::{Fig13Summary, VariantStats};
    let shift = |what: &str,
                 source: &'static str,
                 paper: &str,
                 pick: fn(&Fig13Summary) -> (VariantStats, VariantStats),
                 band: fn(&VariantStats) -> f64| {
        ReportRow::new(what, source, paper, 2, move |s: &Summary| {
            let (a, b) = pick(&s.prediction.as_ref()?.fig13);
            Some(vec![band(&a), band(&b)])
        })
        .separated(" → ")
    };
    vec![
        ReportRow::new(
            "seat acceleration at the wheel hop, with / without top mount",
            "abstract, §3.4",
            "≈ 3",
            2,
            |s| Some(vec![s.prediction.as_ref()?.wheel_hop_seat_accel.ratio_at_the_same_frequency]),
        ),
        ReportRow::new(
            "mean seat acceleration 1–15 Hz, heave / pitch / roll (m/s²)",
            "§3.4, Fig. 11: pitch lowest, roll broad",
            "pitch lowest",
            2,
            |s| {
                let b = s.prediction.as_ref()?.band(1.0, 15.0)?.mean_seat_accel_mps2;
                Some(vec![b.heave, b.pitch, b.roll])
            },
        ),
        shift(
            "Fig. 13, mean DCI 4–6 Hz: soft seat → soft + damped",
            "§3.4: slight improvement",
            "decreases",
            |f| (f.stiffness_20pct, f.stiffness_20pct_damping_175pct),
            |v| v.mean_dci_4_6_hz,
        ),
        shift(
            "Fig. 13, mean DCI 12–15 Hz: soft seat → soft + damped",
            "§3.4: poorer beyond ~12 Hz",
            "increases",
            |f| (f.stiffness_20pct, f.stiffness_20pct_damping_175pct),
            |v| v.mean_dci_12_15_hz,
        ),
        shift(
            "Fig. 13, mean DCI 6–12 Hz: baseline → soft seat",
            "§3.4: comfort improves after ~6 Hz",
            "decreases",
            |f| (f.baseline, f.stiffness_20pct),
            |v| v.mean_dci_6_12_hz,
        ),
        ReportRow::new(
            "class C road at 20 m/s, seat r.m.s. with / without top mounts (m/s²)",
            "beyond the paper",
            "–",
            3,
            |s| {
                let r = s.random_road.as_ref()?;
                Some(vec![r.with_top_mount.seat_accel_rms, r.without_top_mount.seat_accel_rms])
            },
        ),
    ]
}

/// The readings a careful reader would give beside the headline rows (`docs/reproduction.md`).
/// An accessor of the readings group.
fn r(
    f: fn(&crate::summary::ReadingsSummary) -> Vec<f64>,
) -> impl Fn(&Summary) -> Option<Vec<f64>> + Send + Sync + 'static {
    move |s: &Summary| s.readings.as_ref().map(f)
}

/// The readings of the paper's text (`docs/model.md`, R1–R16): the rig, pitch isolation and the
/// optimal damping, then the wheel hop.
fn readings_rows() -> Vec<ReportRow> {
    [rig_and_damping_readings(), wheel_hop_readings()].into_iter().flatten().collect()
}

/// Table 3's rig peaks and damper-free modes, Fig. 9b's pitch isolation, Fig. 7b's optimum.
fn rig_and_damping_readings() -> Vec<ReportRow> {
    vec![
        ReportRow::new(
            "Table 3 body heave / pitch / roll, model transmissibility peaks (Hz), what the rig measures",
            "Table 3 (four-post rig)",
            "1.75 / 2 / 2.5",
            2,
            r(|x| x.body_peak_hz.to_vec()),
        ),
        ReportRow::new(
            "body heave / pitch / roll natural frequency with the suspension dampers removed (Hz)",
            "Table 3: the series damper stiffens the corners",
            "–",
            2,
            r(|x| x.body_modes_without_dampers_hz.to_vec()),
        ),
        ReportRow::new(
            "Fig. 9b: seat / body pitch, largest ratio, at (Hz), below 1 above (Hz)",
            "§3.3: transmissibility rises at ≈ 6 Hz, isolation later",
            "≈ 6 Hz, then < 1",
            2,
            r(|x| {
                let p = x.relative_pitch;
                vec![p.max_ratio, p.max_ratio_hz, p.below_one_above_hz]
            }),
        ),
        ReportRow::new(
            "optimal damping, Maxwell quarter car with Table 1's 32 kg hub (N·s/m)",
            "§3.2, Fig. 7b",
            "≈ 1700",
            0,
            r(|x| vec![x.optimal_damping_hub_32kg_ns_per_m]),
        ),
        ReportRow::new(
            "optimal damping, Maxwell quarter car, wheel-velocity peak (N·s/m)",
            "§3.2, Fig. 7b",
            "≈ 1700",
            0,
            r(|x| vec![x.optimal_damping_wheel_velocity_ns_per_m]),
        ),
    ]
}

/// The wheel-hop readings: the seat acceleration ratio and the body transmissibility.
fn wheel_hop_readings() -> Vec<ReportRow> {
    vec![
        ReportRow::new(
            "seat acceleration at the wheel hop, with / without top mount, each car at its own wheel hop",
            "abstract, §3.4",
            "≈ 3",
            2,
            |s| {
                Some(vec![
                    s.prediction.as_ref()?.wheel_hop_seat_accel.ratio_at_each_models_own_wheel_hop,
                ])
            },
        ),
        ReportRow::new(
            "seat acceleration at the wheel hop, with / without top mount, 100 N·s/m tyre damping",
            "abstract, §3.4 (tyre damping not given)",
            "≈ 3",
            2,
            r(|x| vec![x.wheel_hop_ratio_with_tyre_damping]),
        ),
        ReportRow::new(
            "change of the seat acceleration at the 13.26 Hz wheel hop with 100 N·s/m tyre damping (%)",
            "not given; docs/model.md \"Tyre damping\"",
            "–",
            1,
            r(|x| vec![100.0 * x.seat_accel_change_at_wheel_hop_with_tyre_damping]),
        ),
        ReportRow::new(
            "wheel-hop body transmissibility, full vehicle: magnitude, at (Hz)",
            "§3.2, Fig. 6a (measured car)",
            "≈ 0.4",
            2,
            r(|x| {
                vec![x.full_vehicle_wheel_hop_body_transmissibility, x.full_vehicle_wheel_hop_hz]
            }),
        ),
    ]
}

/// Every row of the report, in order.
pub fn rows() -> Vec<ReportRow> {
    [stevens_rows(), quarter_car_rows(), table3_rows(), prediction_rows(), readings_rows()]
        .into_iter()
        .flatten()
        .collect()
}

/// The report as Markdown: the rows whose figure groups `summary` holds.
pub fn markdown(summary: &Summary) -> String {
    let mut out = String::from(
        "# The paper's numbers beside ours\n\nComputed by `ride figures`; docs/reproduction.md says, for each, whether it agrees and why not.\nStevens results rest on SYNTHETIC ratings (fixtures/stevens/README.md).\n\n| quantity | source | paper | toolkit |\n|---|---|---|---|\n",
    );
    for r in rows() {
        if let Some(ours) = r.ours(summary) {
            out.push_str(&format!("| {} | {} | {} | {ours} |\n", r.quantity, r.source, r.paper));
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_row_reads_the_committed_summary() {
        // the committed summary.json parses into the typed Summary (a renamed field fails here),
        // and every report row finds its value in it
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../docs/figures/summary.json");
        let text = std::fs::read_to_string(path).unwrap();
        let s: Summary = serde_json::from_str(&text).unwrap();
        for r in rows() {
            assert!(r.ours(&s).is_some(), "{} has no value in {path}", r.quantity);
        }
        assert_eq!(markdown(&s).lines().filter(|l| l.starts_with("| ")).count(), rows().len() + 1);
    }

    #[test]
    fn rows_of_groups_not_computed_are_left_out() {
        let empty = Summary::default();
        assert!(rows().iter().all(|r| r.ours(&empty).is_none()));
        assert!(!markdown(&empty).contains("Table 3 body heave"));
    }
}
