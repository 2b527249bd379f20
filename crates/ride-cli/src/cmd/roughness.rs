//! `ride roughness`: a road profile's International Roughness Index and ISO 8608 PSD, fit and
//! class, track by track (`ride::roughness`).

use crate::args::OutArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride::roughness::{Roughness, Track};
use ride::table::{Figure, Plot, Scale, Series, Table};
use serde::Serialize;
use std::path::PathBuf;

/// The flags of `ride roughness`.
#[derive(Debug, clap::Args)]
pub struct Args {
    /// The road profile (CSV: distance_m and left_m,right_m or elevation_m, as `ride simulate
    /// --profile` reads it), or an ASAM OpenCRG file (`.crg`) whose tracks --track-offset and
    /// --lateral-offsets place.
    profile: PathBuf,
    #[command(flatten)]
    crg: super::profile::CrgArgs,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "table")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

/// The result of `ride roughness`.
#[derive(Debug, Serialize)]
struct RoughnessReport {
    profile: PathBuf,
    #[serde(flatten)]
    roughness: Roughness,
    units: crate::output::Units,
}

impl RoughnessReport {
    fn tracks(&self) -> [(&'static str, &Track); 2] {
        [("left", &self.roughness.left), ("right", &self.roughness.right)]
    }
}

impl Report for RoughnessReport {
    fn rows(&self) -> Rows {
        let mut r = Rows::new(&[
            "track",
            "iri_m_per_km",
            "gd_n0_m3",
            "waviness",
            "gd_n0_w2_m3",
            "class",
            "fitted_from_cycles_per_m",
            "fitted_to_cycles_per_m",
        ]);
        for (name, t) in self.tracks() {
            let mut row = vec![Cell::Text(name.into()), Cell::Num(t.iri_m_per_km)];
            match &t.psd {
                Some(p) => row.extend([
                    Cell::Num(p.gd_n0),
                    Cell::Num(p.waviness),
                    Cell::Num(p.gd_n0_w2),
                    Cell::Text(p.class.clone()),
                    Cell::Num(p.fitted_band[0]),
                    Cell::Num(p.fitted_band[1]),
                ]),
                None => row.extend((0..6).map(|_| Cell::Text(String::new()))),
            }
            r.rows.push(row);
        }
        r
    }

    /// Both tracks' one-third-octave PSDs and their w = 2 fits, on log axes.
    fn figure(&self) -> Option<Figure> {
        let (l, r) = (self.roughness.left.psd.as_ref()?, self.roughness.right.psd.as_ref()?);
        let mut t = Table::new(&["n", "left", "right", "left_fit", "right_fit"]);
        let line = |gd0: f64, n: f64| gd0 * (n / ride_road::roughness::N0).powi(-2);
        for (k, n) in l.n.iter().enumerate() {
            t.push(vec![*n, l.gd[k], r.gd[k], line(l.gd_n0_w2, *n), line(r.gd_n0_w2, *n)]);
        }
        let mut fit_l = Series::line("left_fit", &format!("left, class {} (w = 2)", l.class));
        fit_l.colour = Some(0);
        let mut fit_r = Series::line("right_fit", &format!("right, class {} (w = 2)", r.class));
        fit_r.colour = Some(1);
        let mut left = Series::line("left", "left");
        left.markers = true;
        let mut right = Series::line("right", "right");
        right.markers = true;
        Some(Figure {
            id: "roughness".into(),
            title: format!(
                "{}: IRI {:.2} / {:.2} m/km (left / right)",
                self.profile.display(),
                self.roughness.left.iri_m_per_km,
                self.roughness.right.iri_m_per_km
            ),
            table: t,
            plot: Plot::lines(
                "n",
                vec![left, right, fit_l, fit_r],
                "Spatial frequency n (cycles/m)",
                "Displacement PSD G_d (m³)",
                Scale::Log,
                Scale::Log,
            ),
        })
    }
}

/// Runs `ride roughness`.
pub fn run(a: Args) -> Result<()> {
    a.out.check_plot_name()?;
    let p = super::profile::read_road(&a.profile, &a.crg, (0.75, 0.75), false)?;
    let roughness = ride::roughness::roughness(&p)
        .map_err(|e| anyhow::anyhow!("{}: {e}", a.profile.display()))?;
    if roughness.resampled {
        eprintln!(
            "note: {} steps unevenly; resampled every {} m",
            a.profile.display(),
            ride::table::format_number(roughness.dx_m)
        );
    }
    let units = crate::output::units(&[
        ("iri_m_per_km", "m/km (ASTM E1926, 80 km/h)"),
        ("gd_n0", "m³ (G_d at n0 = 0.1 cycles/m, ISO 8608)"),
        ("gd_n0_w2", "m³"),
        ("gd", "m³"),
        ("n", "cycles/m"),
        ("fitted_band", "cycles/m"),
        ("waviness", "1"),
        ("length_m", "m"),
        ("dx_m", "m"),
    ]);
    a.out.write(a.format, &RoughnessReport { profile: a.profile.clone(), roughness, units })
}
