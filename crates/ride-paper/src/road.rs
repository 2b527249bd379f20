//! Beyond the paper: seat vertical acceleration on an ISO 8608 class C road at 20 m/s
//! (independent tracks), the Table 4 vehicle with and without top mounts.

use crate::summary::{Rms, RoadSummary};
use crate::{Fixtures, Result};
use ride::random_road::{RoadSettings, road_response};
use ride::table::{Figure, Plot, Scale, Series, Table};
use ride_road::spectrum::{Iso8608, RoadClass};

/// The `roadC` figure: the seat acceleration PSD of both cars, and their r.m.s.
///
/// # Errors
/// Any error reading or solving the full-vehicle fixture.
pub fn road_c(fx: &Fixtures) -> Result<(Figure, RoadSummary)> {
    let doc = fx.vehicle("full-vehicle")?;
    let with = doc.build()?;
    let without = crate::prediction::without_top_mounts(&doc).build()?;
    let road = Iso8608::class(RoadClass::C);
    // independent tracks, 0.5–80 Hz, ride::random_road::DEFAULT_POINTS frequencies
    let settings = RoadSettings::new(road, 20.0);
    let a = road_response(&with, &settings)?;
    let b = road_response(&without, &settings)?;
    let mut t = Table::new(&["freq_hz", "road_psd", "with_top_mount", "without_top_mount"]);
    for k in 0..a.freq_hz.len() {
        t.push(vec![a.freq_hz[k], a.road_psd[k], a.seat_accel_psd[k], b.seat_accel_psd[k]]);
    }
    let summary = RoadSummary {
        tracks: "independent".into(),
        band_hz: [a.band_hz.0, a.band_hz.1],
        with_top_mount: Rms {
            seat_accel_rms: a.seat_accel_rms,
            seat_accel_rms_wk: a.seat_accel_rms_wk,
        },
        without_top_mount: Rms {
            seat_accel_rms: b.seat_accel_rms,
            seat_accel_rms_wk: b.seat_accel_rms_wk,
        },
    };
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
