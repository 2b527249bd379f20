//! Response points (`[[point]]` in the vehicle file): the body's vertical acceleration at a
//! place of the user's choosing, in every face that takes channels and as a metric.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride_core::metrics::Metric;
use ride_core::vehicle::{Vehicle, VehicleDoc};
use ride_road::spectrum::{Iso8608, RoadClass};
use ride_spectral::RoadMetric;
use ride_spectral::{RoadSettings, road_response};
use std::path::Path;

const FIXTURE: &str =
    concat!(env!("CARGO_MANIFEST_DIR"), "/../../fixtures/vehicles/full-vehicle.toml");

/// The fixture with `points` appended as `[[point]]` tables.
fn with_points(points: &str) -> ride_core::Result<Vehicle> {
    let text = std::fs::read_to_string(FIXTURE).unwrap() + points;
    VehicleDoc::parse(&text, Path::new("points.toml"))?.build()
}

#[test]
fn a_point_is_a_rigid_point_of_the_body() {
    // independent references: a point at the seat-mount centre is the floor (x = 0.4,
    // y = -0.6 in the fixture), a point at the CG is the body's heave; both to 1e-12 on
    // each road input and frequency
    let v = with_points(
        "\n[[point]]\nname = \"seat_base\"\nx = 0.4\ny = -0.6\n\n[[point]]\nname = \"cg\"\nx = 0.0\ny = 0.0\n",
    )
    .unwrap();
    let chans = v.channels().unwrap();
    let by = |n: &str| chans.iter().find(|c| c.name == n).unwrap();
    let sys = v.system(ride_model::MaxwellForm::Condensed).unwrap();
    let mut harmonic = ride_model::Harmonic::new(&sys);
    for f in [0.7, 1.3, 4.0, 11.0, 25.0] {
        let w = 2.0 * std::f64::consts::PI * f;
        let x = harmonic.receptance(w).unwrap();
        let (mut a, mut b) = ([ride_model::C64::ZERO; 4], [ride_model::C64::ZERO; 4]);
        for (point, reference) in
            [("point_accel.seat_base", "floor_accel"), ("point_accel.cg", "body_accel")]
        {
            by(point).per_inputs(w, x, &mut a);
            by(reference).per_inputs(w, x, &mut b);
            for (p, q) in a.iter().zip(&b) {
                assert!((p - q).norm() <= 1e-12 * q.norm(), "{point} at {f} Hz: {p} against {q}");
            }
        }
    }
}

#[test]
fn points_are_metrics_of_a_random_road() {
    let v = with_points("\n[[point]]\nname = \"seat_base\"\nx = 0.4\ny = -0.6\n").unwrap();
    let r = road_response(&v, &RoadSettings::new(Iso8608::class(RoadClass::C), 20.0)).unwrap();
    let m = |n: &str| n.parse::<Metric>().unwrap().of_road(&r).unwrap();
    let floor = m("floor_accel_rms_wk");
    assert!((m("point_accel_rms_wk.seat_base") - floor).abs() <= 1e-12 * floor);
    assert!((m("point_accel_rms_wk.max") - floor).abs() <= 1e-12 * floor);
    let e = "point_accel_rms_wk.rear".parse::<Metric>().unwrap().of_road(&r).unwrap_err();
    assert!(e.to_string().contains("point `rear`: expected one of seat_base"), "{e}");
    // a vehicle without points reports no per-point metric, so its outputs are as before
    let plain = VehicleDoc::read(Path::new(FIXTURE)).unwrap().build().unwrap();
    let r = road_response(&plain, &RoadSettings::new(Iso8608::class(RoadClass::C), 20.0)).unwrap();
    assert!(!ride_spectral::metrics_of_road(&r).unwrap().contains_key("point_accel_rms_wk"));
}

#[test]
fn bad_points_are_refused_by_key() {
    let e = |p: &str| with_points(p).unwrap_err().to_string();
    let dup = e(
        "\n[[point]]\nname = \"a\"\nx = 0.0\ny = 0.0\n\n[[point]]\nname = \"a\"\nx = 1.0\ny = 0.0\n",
    );
    assert!(dup.contains("point[1].name = `a`"), "{dup}");
    assert!(e("\n[[point]]\nname = \"a\"\nx = 0.0\n").contains("y"));
    assert!(e("\n[[point]]\nname = \"a\"\nx = 0.0\ny = 0.0\nz = 1.0\n").contains("z"));
}
