//! `ride_core::modes::calibrate_doc` with the targets ride engineers set: per-axle ride frequencies
//! (as `ride static` defines them) and modal damping ratios, checked against an independent
//! evaluation of the calibrated file.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride_core::modes::{Target, calibrate_doc, vehicle_modes};
use ride_core::vehicle::{Override, VehicleDoc};
use std::path::Path;

fn doc() -> VehicleDoc {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles/full-vehicle.toml");
    VehicleDoc::read(&p).unwrap()
}

fn calibrated(free: &[&str], targets: &[&str]) -> VehicleDoc {
    let free: Vec<String> = free.iter().map(|s| s.to_string()).collect();
    let targets: Vec<Target> = targets.iter().map(|t| Target::parse(t).unwrap()).collect();
    let r = calibrate_doc(&doc(), &free, &targets, 1e-6).unwrap();
    let mut d = doc();
    for (k, v) in free.iter().zip(&r.values) {
        d.set(&Override::number(k, *v)).unwrap();
    }
    d
}

#[test]
fn axle_ride_frequencies_are_what_ride_static_reports() {
    let d = calibrated(
        &["front.spring_stiffness", "rear.spring_stiffness"],
        &["front_ride=1.2", "rear_ride=1.4"],
    );
    let s = ride_core::statics::statics(&d.build().unwrap()).unwrap();
    let axle = |a: &str, b: &str| {
        let f: Vec<f64> = s
            .corners
            .iter()
            .filter(|c| c.corner == a || c.corner == b)
            .map(|c| c.ride_frequency_hz)
            .collect();
        f.iter().sum::<f64>() / 2.0
    };
    assert!((axle("fl", "fr") - 1.2).abs() < 1e-6, "{}", axle("fl", "fr"));
    assert!((axle("rl", "rr") - 1.4).abs() < 1e-6, "{}", axle("rl", "rr"));
}

#[test]
fn a_damping_ratio_target_sets_the_modes_damping() {
    let d = calibrated(
        &["front.damping", "rear.damping"],
        &["body_heave.zeta=0.3", "body_pitch.zeta=0.25"],
    );
    let m = vehicle_modes(&d.build().unwrap()).unwrap();
    let z = |dof: &str| m.mode_of(dof).unwrap().damping_ratio;
    assert!((z("body_heave") - 0.3).abs() < 1e-6 && (z("body_pitch") - 0.25).abs() < 1e-6);
}

#[test]
fn an_over_determined_set_is_explained_with_what_each_key_moves() {
    let free = vec!["front.spring_stiffness".to_string()];
    let targets =
        vec![Target::parse("front_ride=1.2").unwrap(), Target::parse("rear_ride=1.4").unwrap()];
    let e = calibrate_doc(&doc(), &free, &targets, 1e-6).unwrap_err().to_string();
    assert!(e.contains("Over-determined: 2 targets for 1 free key"), "{e}");
    assert!(e.contains("doubling front.spring_stiffness moves front_ride by +"), "{e}");
    // a quarter-car target on the full vehicle, and a ratio of 1 or more, are refused
    let q = calibrate_doc(&doc(), &free, &[Target::parse("ride=1.2").unwrap()], 1e-6);
    assert!(q.unwrap_err().to_string().contains("does not have"));
    assert!(Target::parse("body_heave.zeta=1.2").is_err());
}
