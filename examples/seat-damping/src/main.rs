//! Library example: what does doubling the seat damping do to discomfort?
//!
//! Loads the Table 4 vehicle, predicts the DCI for heave input at 0.05 m/s with the (synthetic)
//! fitted Stevens parameters, doubles the seat mount damping, predicts again, and prints the
//! change at 5 Hz (near the seat resonance) and 13 Hz (wheel hop). Run it with
//!
//! ```sh
//! cargo run -p example-seat-damping [-- FACTOR]
//! ```

use ride::grid::FrequencyGrid;
use ride::pipeline::{Settings, predict_patterns};
use ride::vehicle::{Override, VehicleDoc};
use ride_psycho::stevens::Motion;
use std::path::Path;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let factor: f64 = match std::env::args().nth(1) {
        Some(s) => s.parse().map_err(|_| format!("FACTOR `{s}` is not a number"))?,
        None => 2.0,
    };
    let fixtures = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures");
    let doc = VehicleDoc::read(&fixtures.join("vehicles/full-vehicle.toml"))?;
    let stevens = ride::perception::read_model(&fixtures.join("stevens/synthetic-params.csv"))?;
    let settings = Settings::new(FrequencyGrid::from_list(vec![5.0, 13.0])?);

    let damping =
        doc.number("seat.mount_damping").ok_or("the vehicle file has no seat.mount_damping")?;
    let mut changed = doc.clone();
    changed.set(&Override::number("seat.mount_damping", factor * damping))?;

    let before = predict_patterns(&doc.build()?, &[Motion::Heave], &stevens, &settings)?.remove(0);
    let after =
        predict_patterns(&changed.build()?, &[Motion::Heave], &stevens, &settings)?.remove(0);
    println!(
        "seat mount damping {damping} -> {} N·s/m, heave input at 0.05 m/s (SYNTHETIC Stevens parameters)",
        factor * damping
    );
    println!(
        "{:>8}  {:>12}  {:>12}  {:>10}  {:>10}  {:>8}",
        "freq_hz", "accel_before", "accel_after", "dci_before", "dci_after", "change"
    );
    for (b, a) in before.points.iter().zip(&after.points) {
        println!(
            "{:>8.1}  {:>12.4}  {:>12.4}  {:>10.3}  {:>10.3}  {:>+8.3}",
            b.freq_hz,
            b.accel,
            a.accel,
            b.dci.raw,
            a.dci.raw,
            a.dci.raw - b.dci.raw
        );
    }
    Ok(())
}
