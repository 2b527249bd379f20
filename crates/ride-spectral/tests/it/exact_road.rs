//! The closed-form road r.m.s. ([`ride_spectral::road_rms`]) against an independent
//! quadrature: Simpson's rule in ln f on 10⁵ + 1 points of the pole–residue PSD, for both models,
//! every channel, unweighted and Wk-weighted, on the three track models it covers.
#![allow(clippy::unwrap_used, clippy::expect_used, clippy::float_cmp)] // tests: a panic is the failure report; the fallback is bit for bit

use proptest::prelude::*;
use ride_core::vehicle::{Override, Vehicle, VehicleDoc};
use ride_psycho::iso2631::Weighting;
use ride_road::spectrum::{Iso8608, RoadClass, Tracks};
use ride_spectral::{
    RmsMethod, RoadSettings, Step, road_metrics, road_rms, road_rms_of, road_rms_tangents,
};
use std::path::Path;

fn vehicle(name: &str) -> Vehicle {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles").join(name);
    VehicleDoc::read(&p).unwrap().build().unwrap()
}

/// √∫ S(f)·|W(f)|² df by Simpson's rule in x = ln f on the (uniform in x) log grid `f`.
fn simpson_rms(f: &[f64], psd: &[f64], w: Option<Weighting>) -> f64 {
    let n = f.len() - 1;
    assert!(n.is_multiple_of(2));
    let h = (f[n] / f[0]).ln() / n as f64;
    let g = |i: usize| psd[i] * f[i] * w.map_or(1.0, |w| w.magnitude(f[i]).powi(2));
    let mut s = g(0) + g(n);
    for i in 1..n {
        s += g(i) * if i % 2 == 1 { 4.0 } else { 2.0 };
    }
    (s * h / 3.0).sqrt()
}

/// The largest relative difference between the closed form and the quadrature, over every
/// channel's r.m.s. and every acceleration's Wk r.m.s.
fn worst(v: &Vehicle, s: &RoadSettings) -> f64 {
    worst_on(v, s, 100_001)
}

/// [`worst`] with a quadrature on `points` (odd) frequencies.
fn worst_on(v: &Vehicle, s: &RoadSettings, points: usize) -> f64 {
    let exact = road_rms(v, s).unwrap();
    assert_eq!(exact.method, RmsMethod::Exact);
    let q = road_metrics(v, &RoadSettings { points, ..s.clone() }).unwrap();
    let mut worst = 0.0_f64;
    for c in &q.channels {
        let e = exact.channel(&c.name).unwrap();
        let rel = |a: f64, b: f64| (a / b - 1.0).abs();
        worst = worst.max(rel(e.rms, simpson_rms(&q.freq_hz, &c.psd, None)));
        if let Some(wk) = e.rms_wk {
            worst = worst.max(rel(wk, simpson_rms(&q.freq_hz, &c.psd, Some(Weighting::Wk))));
        }
    }
    worst
}

#[test]
fn the_closed_form_equals_a_fine_quadrature_on_both_models() {
    for (file, speed) in [("quarter-car-maxwell.toml", 20.0), ("full-vehicle.toml", 20.0)] {
        let v = vehicle(file);
        for tracks in [Tracks::Independent, Tracks::Identical, Tracks::Correlated(0.4)] {
            let s =
                RoadSettings { tracks, ..RoadSettings::new(Iso8608::class(RoadClass::C), speed) };
            let w = worst(&v, &s);
            eprintln!("{file} {tracks:?}: {w:e}");
            assert!(w < 1e-9, "{file} {tracks:?}: {w:e}");
        }
    }
}

#[test]
fn random_roads_printed_rms_is_its_grids_quadrature_and_converges_to_the_closed_form() {
    // issue 45's "+1.17e-7 on every channel" is the step of random-road's printed r.m.s.: the
    // trapezoidal rule on its 4000 log-spaced points (the PSD it prints), which sits above the
    // closed form (the optimiser's and the sweep's, held to 1e-9 of Simpson above) by a
    // second-order error, 1.2e-5 at 400 points, 1.2e-7 at 4000 and 1.2e-9 at 40 000
    let v = vehicle("quarter-car-maxwell.toml");
    let s = RoadSettings::new(Iso8608::class(RoadClass::C), 20.0);
    let exact = road_rms(&v, &s).unwrap();
    let err = |points: usize| {
        let q = road_metrics(&v, &RoadSettings { points, ..s.clone() }).unwrap();
        let c = q.channels.iter().find(|c| c.name == "seat_accel").unwrap();
        c.rms / exact.channel("seat_accel").unwrap().rms - 1.0
    };
    let (e4, e40) = (err(4000), err(40_000));
    assert_eq!(s.points, 4000, "random-road's default grid");
    assert!(e4 > 0.5e-7 && e4 < 2e-7, "{e4:e}");
    // second order: ten times the points, a hundredth of the error
    assert!((e4 / e40 / 100.0 - 1.0).abs() < 0.2, "{e4:e} {e40:e}");
}

#[test]
fn slow_and_fast_roads_and_narrow_bands_too() {
    // τ from 0.5 s (5 m/s) to 0.07 s (35 m/s), and a band cut inside the road's
    let v = vehicle("full-vehicle.toml");
    for (speed, f_min, f_max) in [(5.0, 0.5, 80.0), (35.0, 0.5, 80.0), (20.0, 1.0, 20.0)] {
        let s =
            RoadSettings { f_min, f_max, ..RoadSettings::new(Iso8608::class(RoadClass::B), speed) };
        let w = worst(&v, &s);
        eprintln!("{speed} m/s {f_min}–{f_max} Hz: {w:e}");
        assert!(w < 1e-9, "{speed} m/s: {w:e}");
    }
}

#[test]
fn roads_the_closed_form_does_not_cover_fall_back_to_the_quadrature() {
    let v = vehicle("full-vehicle.toml");
    let wavy = Iso8608::new(256e-6, 2.5, 0.011, 2.83).unwrap();
    let coherent = Tracks::Coherent { width: None };
    for s in [
        RoadSettings::new(wavy, 20.0),
        RoadSettings { tracks: coherent, ..RoadSettings::new(Iso8608::class(RoadClass::C), 20.0) },
    ] {
        let r = road_rms(&v, &s).unwrap();
        assert_eq!(r.method, RmsMethod::Quadrature);
        let q = road_metrics(&v, &s).unwrap();
        assert_eq!(r.seat_accel_rms, q.seat_accel_rms);
    }
}

/// The keys the random vehicles scale.
const SCALED: [&str; 10] = [
    "front.damping",
    "rear.damping",
    "front.spring_stiffness",
    "rear.spring_stiffness",
    "front.top_mount_stiffness",
    "rear.tyre_stiffness",
    "front.hub_mass",
    "seat.mount_stiffness",
    "seat.mount_damping",
    "body.pitch_inertia",
];

/// Table 4 with the keys of [`SCALED`] multiplied by `scale`.
fn scaled(scale: &[f64]) -> VehicleDoc {
    let p = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles/full-vehicle.toml");
    let mut doc = VehicleDoc::read(&p).unwrap();
    for (k, f) in SCALED.iter().zip(scale) {
        let v = doc.number(k).unwrap();
        doc.set(&Override::number(k, v * f)).unwrap();
    }
    doc
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Random full vehicles (Table 4 with every suspension, tyre, seat and mass key scaled by
    /// 0.5–2) at random speeds and track correlations: the closed form equals Simpson's rule on
    /// 4·10⁴ + 1 frequencies to 1e-9 relative, every channel.
    #[test]
    fn the_closed_form_equals_quadrature_on_random_vehicles(
        scale in proptest::collection::vec(0.5f64..2.0, 10),
        speed in 5.0f64..40.0,
        rho in 0.0f64..1.0,
    ) {
        let v = scaled(&scale).build().unwrap();
        let s = RoadSettings {
            tracks: Tracks::Correlated(rho),
            ..RoadSettings::new(Iso8608::class(RoadClass::D), speed)
        };
        let w = worst_on(&v, &s, 40_001);
        prop_assert!(w < 1e-9, "{w:e}");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 12, ..ProptestConfig::default() })]

    /// Random full vehicles as above, one random key of them: the semi-analytic derivative of
    /// every channel's r.m.s. and Wk r.m.s. ([`ride_spectral::road_rms_tangents`], the
    /// model differenced over 1e-6 of the key) equals a central difference of the closed form
    /// over 1e-5 of it, to 1e-6 of the derivative, or of 0.01·value/key where the elasticity is
    /// below 0.01 (a derivative that small is rounding on either side).
    #[test]
    fn the_derivatives_equal_central_differences_on_random_vehicles(
        scale in proptest::collection::vec(0.5f64..2.0, 10),
        key in 0usize..10,
        speed in 5.0f64..40.0,
        rho in 0.0f64..1.0,
    ) {
        let (keys, doc) = (SCALED, scaled(&scale));
        let x = doc.number(keys[key]).unwrap();
        let at = |f: f64| {
            let mut d = doc.clone();
            d.set(&Override::number(keys[key], x * f)).unwrap();
            d.build().unwrap()
        };
        let s = RoadSettings {
            tracks: Tracks::Correlated(rho),
            ..RoadSettings::new(Iso8608::class(RoadClass::D), speed)
        };
        let (v, plus, minus) = (at(1.0), at(1.0 + 1e-6), at(1.0 - 1e-6));
        let step = Step { plus: &plus, minus: &minus, h: x * 1e-6 };
        let (values, tangents) = road_rms_tangents(&v, &[step], std::slice::from_ref(&s), None)
            .unwrap()
            .expect("the method applies");
        let (a, b) = (road_rms_of(&at(1.0 + 1e-5), &s, None).unwrap(), road_rms_of(&at(1.0 - 1e-5), &s, None).unwrap());
        let h = x * 1e-5;
        let mut worst = 0.0_f64;
        for (((c, ca), cb), dc) in values[0].channels.iter().zip(&a.channels).zip(&b.channels).zip(&tangents[0][0].channels) {
            let pairs = [(Some(c.rms), Some(ca.rms), Some(cb.rms), Some(dc.rms)), (c.rms_wk, ca.rms_wk, cb.rms_wk, dc.rms_wk)];
            for (value, va, vb, got) in pairs {
                if let (Some(value), Some(va), Some(vb), Some(got)) = (value, va, vb, got) {
                    let want = (va - vb) / (2.0 * h);
                    worst = worst.max((got - want).abs() / want.abs().max(1e-2 * value / x));
                }
            }
        }
        prop_assert!(worst < 1e-6, "{}: {worst:e}", keys[key]);
    }
}
