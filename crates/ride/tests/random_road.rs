//! Seat response to ISO 8608 random roads: grid convergence, the track bounds and an
//! independent composition of the single-wheel responses.

use ride::random_road::{DEFAULT_POINTS, seat_response, third_octave_rms};
use ride::vehicle::{Vehicle, VehicleDoc};
use ride_model::{C64, Harmonic, MaxwellForm};
use ride_road::spectrum::{Iso8608, RoadClass, Tracks};
use std::f64::consts::PI;
use std::path::Path;

fn table4() -> Vehicle {
    VehicleDoc::read(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles/full-vehicle.toml"),
    )
    .unwrap()
    .build()
    .unwrap()
}

#[test]
fn rms_converges_when_the_grid_is_doubled() {
    let v = table4();
    let road = Iso8608::class(RoadClass::C);
    let a = seat_response(&v, &road, 20.0, Tracks::Independent, 0.5, 80.0, DEFAULT_POINTS).unwrap();
    let b =
        seat_response(&v, &road, 20.0, Tracks::Independent, 0.5, 80.0, 2 * DEFAULT_POINTS).unwrap();
    for (x, y) in [(a.seat_accel_rms, b.seat_accel_rms), (a.seat_accel_rms_wk, b.seat_accel_rms_wk)]
    {
        assert!((x / y - 1.0).abs() < 1e-3, "{x} vs {y}");
    }
    // the band is the intersection with the road's temporal band: 0.011·20 … 2.83·20 Hz
    assert!((a.band_hz.0 - 0.5).abs() < 1e-12 && (a.band_hz.1 - 56.6).abs() < 1e-9);
}

#[test]
fn psd_is_the_composition_of_single_wheel_responses() {
    // independent computation at a few frequencies, straight from the model's receptance
    let v = table4();
    let road = Iso8608::class(RoadClass::B);
    let speed = 15.0;
    let tau = (0.89 + 1.57) / speed;
    let r = seat_response(&v, &road, speed, Tracks::Identical, 1.0, 30.0, 50).unwrap();
    let q = seat_response(&v, &road, speed, Tracks::Independent, 1.0, 30.0, 50).unwrap();
    let sys = v.system(MaxwellForm::Explicit).unwrap();
    let mut h = Harmonic::new(&sys);
    for k in [0, 17, 49] {
        let f = r.freq_hz[k];
        let w = 2.0 * PI * f;
        let x = h.receptance(w).unwrap();
        let s = sys.dof_index("seat_bounce").unwrap();
        let e = C64::from_polar(1.0, -w * tau);
        let g = road.temporal_psd(f, speed) * w.powi(4);
        let ident = g * (x[(s, 0)] + x[(s, 3)] + (x[(s, 1)] + x[(s, 2)]) * e).norm_sqr();
        let indep =
            g * ((x[(s, 0)] + x[(s, 1)] * e).norm_sqr() + (x[(s, 3)] + x[(s, 2)] * e).norm_sqr());
        assert!((r.seat_accel_psd[k] / ident - 1.0).abs() < 1e-9);
        assert!((q.seat_accel_psd[k] / indep - 1.0).abs() < 1e-9);
    }
}

#[test]
fn third_octave_bands_add_up_to_the_total() {
    let v = table4();
    let r = seat_response(
        &v,
        &Iso8608::class(RoadClass::C),
        20.0,
        Tracks::Independent,
        0.89,
        56.0,
        DEFAULT_POINTS,
    )
    .unwrap();
    let bands = third_octave_rms(&r, 1.0, 50.0);
    let total: f64 = bands.iter().map(|b| b.1 * b.1).sum::<f64>().sqrt();
    // bands 1–50 Hz cover 0.891–56.2 Hz, nearly the whole band
    assert!((total / r.seat_accel_rms - 1.0).abs() < 0.01, "{total} vs {}", r.seat_accel_rms);
}

#[test]
fn bad_random_road_input_is_an_error() {
    let v = table4();
    let road = Iso8608::class(RoadClass::C);
    assert!(seat_response(&v, &road, 0.0, Tracks::Independent, 0.5, 80.0, 100).is_err());
    assert!(seat_response(&v, &road, 20.0, Tracks::Independent, 80.0, 0.5, 100).is_err());
    assert!(
        seat_response(&v, &road, 20.0, Tracks::Independent, 70.0, 80.0, 100).is_err(),
        "band misses 0.22–56.6 Hz"
    );
    assert!(seat_response(&v, &road, f64::NAN, Tracks::Independent, 0.5, 80.0, 100).is_err());
}
