//! What `ride simulate` accumulates sample by sample, and its summary.

use anyhow::Result;
use ride::simulate::Run;
use ride::table::Table;
use ride_psycho::iso2631::{Integration, StreamingEvaluation, Weighting};
use serde::Serialize;
use std::collections::BTreeMap;

/// ISO 2631-1 values of one acceleration channel.
#[derive(Debug, Serialize)]
pub(super) struct Accel {
    pub(super) rms: f64,
    pub(super) peak: f64,
    pub(super) a_w: f64,
    pub(super) crest_factor: f64,
    pub(super) mtvv: f64,
    pub(super) vdv: f64,
}

/// Where the total tyre force would first go negative.
#[derive(Debug, Serialize)]
pub(super) struct Lift {
    pub(super) corner: String,
    pub(super) time_s: f64,
    pub(super) note: &'static str,
}

/// The summary of a run.
#[derive(Debug, Serialize)]
pub(super) struct SimReport {
    pub(super) duration_s: f64,
    pub(super) dt_s: f64,
    pub(super) seat_accel: Option<Accel>,
    pub(super) body_accel: Option<Accel>,
    pub(super) suspension_travel_max_abs: BTreeMap<String, f64>,
    pub(super) tyre_force_max_abs: BTreeMap<String, f64>,
    pub(super) wheel_lift: Option<Lift>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub(super) dci_third_octave_heave: Option<Vec<ride::random_road::BandRating>>,
    pub(super) units: BTreeMap<&'static str, &'static str>,
}

impl crate::output::Report for SimReport {
    fn rows(&self) -> crate::output::Rows {
        crate::output::Rows::default()
    }
}

/// What the run accumulates, sample by sample.
pub(super) struct Summary {
    pub(super) names: Vec<String>,
    pub(super) statics: Vec<Option<f64>>,
    pub(super) max_abs: Vec<f64>,
    pub(super) seat: Option<(usize, StreamingEvaluation, f64, f64)>,
    pub(super) body: Option<(usize, StreamingEvaluation, f64, f64)>,
    pub(super) lift: Option<(usize, f64)>,
    pub(super) seat_record: Option<Vec<f64>>,
    pub(super) plot: Table,
    pub(super) every: usize,
    pub(super) samples: usize,
    pub(super) last_t: f64,
}

impl Summary {
    pub(super) fn new(run: &Run<'_>, fs: f64, keep_seat: bool) -> Result<Self> {
        let chans = run.channels();
        let names: Vec<String> = chans.iter().map(|c| c.name.clone()).collect();
        let eval = |name: &str| -> Result<Option<(usize, StreamingEvaluation, f64, f64)>> {
            Ok(match names.iter().position(|n| n == name) {
                Some(i) => Some((
                    i,
                    StreamingEvaluation::new(Weighting::Wk, fs, 1.0, Integration::Linear)?,
                    0.0,
                    0.0,
                )),
                None => None,
            })
        };
        Ok(Self {
            statics: chans.iter().map(|c| c.static_value).collect(),
            max_abs: vec![0.0; names.len()],
            seat: eval("seat_accel")?,
            body: eval("body_accel")?,
            lift: None,
            seat_record: keep_seat.then(Vec::new),
            plot: Table::new(&["time_s", "seat_accel", "body_accel"]),
            every: run.steps().div_ceil(10_000).max(1),
            samples: 0,
            last_t: 0.0,
            names,
        })
    }

    pub(super) fn push(&mut self, t: f64, c: &[f64]) {
        for (m, v) in self.max_abs.iter_mut().zip(c) {
            *m = m.max(v.abs());
        }
        for acc in [&mut self.seat, &mut self.body].into_iter().flatten() {
            let v = c[acc.0];
            acc.1.push(v);
            acc.2 += v * v;
            acc.3 = acc.3.max(v.abs());
        }
        if self.lift.is_none()
            && let Some(k) = (0..c.len()).find(|&k| {
                self.names[k].starts_with("tyre_force")
                    && self.statics[k].is_some_and(|s| s + c[k] < 0.0)
            })
        {
            self.lift = Some((k, t));
        }
        if let (Some(rec), Some(seat)) = (self.seat_record.as_mut(), &self.seat) {
            rec.push(c[seat.0]);
        }
        if self.samples.is_multiple_of(self.every) {
            let at = |a: &Option<(usize, StreamingEvaluation, f64, f64)>| {
                a.as_ref().map_or(0.0, |a| c[a.0])
            };
            self.plot.push(vec![t, at(&self.seat), at(&self.body)]);
        }
        self.samples += 1;
        self.last_t = t;
    }

    pub(super) fn accel(
        a: Option<(usize, StreamingEvaluation, f64, f64)>,
        n: usize,
        name: &str,
    ) -> Result<Option<Accel>> {
        let Some((_, e, sum, peak)) = a else { return Ok(None) };
        let e = e.finish().map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
        Ok(Some(Accel {
            rms: (sum / n as f64).sqrt(),
            peak,
            a_w: e.a_w,
            crest_factor: e.crest_factor,
            mtvv: e.mtvv,
            vdv: e.vdv,
        }))
    }

    pub(super) fn by_corner(&self, prefix: &str) -> BTreeMap<String, f64> {
        self.names
            .iter()
            .zip(&self.max_abs)
            .filter(|(n, _)| n.starts_with(prefix))
            .map(|(n, m)| {
                let corner = n.trim_start_matches(prefix).trim_start_matches('_');
                (if corner.is_empty() { "max".to_string() } else { corner.to_string() }, *m)
            })
            .collect()
    }
}

/// The one-third-octave DCI of the seat acceleration (Welch PSD, segments of up to 16 s).
pub(super) fn band_dci(
    seat: &[f64],
    dt: f64,
    stevens: &std::path::Path,
) -> Result<Vec<ride::random_road::BandRating>> {
    let model = ride::perception::read_model(stevens)?;
    let fs = 1.0 / dt;
    let mut segment = 8usize;
    while segment * 2 <= seat.len() && (segment * 2) as f64 <= 16.0 * fs {
        segment *= 2;
    }
    let (f, psd) = ride_road::profile::welch(seat, dt, segment)
        .map_err(|e| anyhow::anyhow!("seat acceleration PSD: {e}"))?;
    let band = (f.get(1).copied().unwrap_or(f64::INFINITY), f.last().copied().unwrap_or(0.0));
    let bands = ride::random_road::third_octave_bands(&f, &psd, band, 1.0, 15.0);
    Ok(ride::random_road::rate_bands(bands, &model, ride_psycho::stevens::Motion::Heave))
}
