//! Figures 4 and 5: the Stevens exponent χ and constant p per frequency, fitted to the SYNTHETIC
//! ratings of `fixtures/stevens/`, with 95 % intervals, and the smooth p(f).

use crate::summary::{ChiStats, StevensSummary};
use crate::{Error, Fixtures, Result, lines};
use ride::table::{Figure, Scale, Series, Table};
use ride_psycho::stevens::{self, Motion, StevensFit, StevensModel, by_frequency};

/// Where the ratings come from, for the summary and every title.
const DATA: &str =
    "SYNTHETIC ratings (fixtures/stevens/synthetic-ratings.csv), not the paper's measurements";

/// Figures 4 and 5, and the χ statistics.
///
/// # Errors
/// Any error reading or fitting the ratings; [`Error::Fixture`] if a motion was not rated at
/// some frequency.
pub fn figures(fx: &Fixtures) -> Result<(Vec<Figure>, StevensSummary)> {
    let fits = fx.synthetic_fits()?;
    let model = StevensModel::new(&fits)?;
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
    for (f, row) in by_frequency(&fits).rows {
        let [Some(h), Some(pi), Some(r)] = row else {
            return Err(Error::Fixture(format!(
                "synthetic ratings: not every motion was rated at {f} Hz"
            )));
        };
        let row = [h, pi, r];
        let chi_err = row.map(|x| half(x.chi_ci95_lo, x.chi_ci95_hi));
        chi.push([vec![f], row.map(|x| x.chi).to_vec(), chi_err.to_vec()].concat());
        let smooth = Motion::ALL.map(|m| model.p_smooth(m, f).unwrap_or(f64::NAN));
        let p_err = row.map(|x| half(x.p_ci95_lo, x.p_ci95_hi));
        p.push([vec![f], row.map(|x| x.p).to_vec(), smooth.to_vec(), p_err.to_vec()].concat());
    }
    let figs = vec![
        Figure {
            id: "fig04".into(),
            title: "Figure 4: Stevens exponent χ (SYNTHETIC ratings), 95 % intervals".into(),
            table: chi,
            plot: lines("freq_hz", with_errors(), "Frequency (Hz)", "Exponent χ", Scale::Linear),
        },
        Figure {
            id: "fig05".into(),
            title: "Figure 5: Stevens constant p and its smooth approximation (SYNTHETIC ratings)"
                .into(),
            table: p,
            plot: lines("freq_hz", p_series(), "Frequency (Hz)", "Constant p", Scale::Linear),
        },
    ];
    Ok((figs, summary(&fits)?))
}

/// One marker series with error bars per motion.
fn with_errors() -> Vec<Series> {
    Motion::ALL
        .iter()
        .map(|m| Series {
            error: Some(format!("{m}_err")),
            markers: true,
            ..Series::line(m.name(), m.name())
        })
        .collect()
}

/// Figure 5's series: the fitted p with error bars, and the smooth p(f) in the same colours.
fn p_series() -> Vec<Series> {
    let smooth = Motion::ALL.iter().enumerate().map(|(k, m)| Series {
        colour: Some(k),
        ..Series::line(&format!("{m}_smooth"), &format!("{m}, smooth p(f)"))
    });
    with_errors().into_iter().chain(smooth).collect()
}

fn half(lo: f64, hi: f64) -> f64 {
    0.5 * (hi - lo)
}

/// The χ statistics of each motion.
fn summary(fits: &[StevensFit]) -> Result<StevensSummary> {
    let stats = stevens::summarize(fits);
    let of = |m: Motion| {
        stats
            .iter()
            .find(|s| s.motion == m)
            .map(|s| ChiStats {
                chi_mean: s.chi_mean,
                chi_sd: s.chi_sd,
                chi_min: s.chi_min,
                chi_max: s.chi_max,
                frequencies: s.frequencies,
            })
            .ok_or_else(|| Error::Fixture(format!("synthetic ratings: no {m} ratings")))
    };
    Ok(StevensSummary {
        data: DATA.into(),
        heave: of(Motion::Heave)?,
        pitch: of(Motion::Pitch)?,
        roll: of(Motion::Roll)?,
    })
}
