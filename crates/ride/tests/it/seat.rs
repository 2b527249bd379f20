//! SEAT (ISO 10326-1): the seat's Wk-weighted r.m.s. over the floor's, against an independent
//! frequency-domain calculation and against the time domain.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride::grid::{FrequencyGrid, Spacing};
use ride::metrics::Metric;
use ride::random_road::RoadMetric;
use ride::random_road::{RoadSettings, road_response};
use ride::simulate::{Profile, SimSettings, simulate};
use ride::vehicle::{Vehicle, VehicleDoc};
use ride_psycho::iso2631::Weighting;
use ride_road::spectrum::{Iso8608, RoadClass, Tracks};
use std::f64::consts::PI;
use std::path::Path;

fn vehicle(name: &str) -> Vehicle {
    let p =
        Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../fixtures/vehicles/{name}.toml"));
    VehicleDoc::read(&p).unwrap().build().unwrap()
}

fn seat_of(v: &Vehicle, s: &RoadSettings) -> f64 {
    let r = road_response(v, s).unwrap();
    let m: Metric = "seat_effective_amplitude_transmissibility".parse().unwrap();
    m.of_road(&r).unwrap()
}

#[test]
fn seat_matches_an_independent_frequency_domain_calculation() {
    // the seat and floor responses from the DOF receptances (heave input in phase on every
    // wheel, the rear ones a wheelbase later: identical tracks), the floor point written out
    // here (ISO 8855: heave − x·pitch + y·roll at the seat centre), the road PSD and Wk, each
    // integrated by the trapezoidal rule on the same log grid
    let road = Iso8608::class(RoadClass::C);
    let speed = 20.0;
    for (name, seat_x, seat_y) in [("quarter-car-maxwell", 0.0, 0.0), ("full-vehicle", 0.4, -0.6)] {
        let v = vehicle(name);
        let s = RoadSettings { tracks: Tracks::Identical, ..RoadSettings::new(road, speed) };
        let (lo, hi) = road.temporal_band(speed);
        let grid =
            FrequencyGrid::new(lo.max(s.f_min), hi.min(s.f_max), s.points, Spacing::Log).unwrap();
        let pattern = v.input("heave").unwrap().at_speed(&v, speed).unwrap();
        let h = ride::response::frf(&v, &pattern, &grid).unwrap();
        let at = |n: &str| h.dofs.iter().position(|d| d == n).unwrap();
        let (seat, floor): (Vec<f64>, Vec<f64>) = grid
            .freqs()
            .iter()
            .zip(&h.values)
            .map(|(f, x)| {
                let w2 = (2.0 * PI * f).powi(2);
                let g = road.temporal_psd(*f, speed) * Weighting::Wk.magnitude(*f).powi(2);
                let (s, fl) = if name == "full-vehicle" {
                    let body = x[at("body_heave")] - seat_x * x[at("body_pitch")]
                        + seat_y * x[at("body_roll")];
                    (x[at("seat_bounce")], body)
                } else {
                    (x[at("seat")], x[at("body")])
                };
                (g * w2 * w2 * s.norm_sqr(), g * w2 * w2 * fl.norm_sqr())
            })
            .unzip();
        let trapz = |y: &[f64]| {
            let f = grid.freqs();
            (1..f.len()).map(|i| 0.5 * (y[i] + y[i - 1]) * (f[i] - f[i - 1])).sum::<f64>()
        };
        let want = 100.0 * (trapz(&seat) / trapz(&floor)).sqrt();
        let got = seat_of(&v, &s);
        assert!((got / want - 1.0).abs() < 1e-9, "{name}: SEAT {got} % against {want} %");
        assert!(got > 50.0 && got < 150.0, "{name}: SEAT {got} %");
    }
}

#[test]
fn the_time_domain_seat_agrees_with_the_frequency_domain_on_a_class_c_road() {
    // the Table 2 quarter car on a class C record (seed 7, 2 km at 20 m/s: 99 s)
    let v = vehicle("quarter-car-maxwell");
    let road = Iso8608::class(RoadClass::C);
    let left = ride_road::profile::generate(&road, 2000.0, 0.05, 7).unwrap();
    let distance = (0..left.len()).map(|i| i as f64 * 0.05).collect();
    let p = Profile { distance, right: left.clone(), left };
    let s = SimSettings { linear_tyre: true, ..SimSettings::new(20.0, 1e-3, Some(99.0)) };
    let sum = simulate(&v, &p, &s).unwrap().summary(None).unwrap();
    let time = sum.seat_effective_amplitude_transmissibility.unwrap();
    let freq = seat_of(&v, &RoadSettings::new(road, 20.0));
    eprintln!("SEAT: time domain {time:.3} %, frequency domain {freq:.3} %");
    assert!((time / freq - 1.0).abs() < 0.01, "{time} against {freq}");
}
