//! The time domain against the frequency domain (steady state of a sinusoidal profile), and
//! against itself (halving the step).
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride_core::grid::FrequencyGrid;
use ride_core::vehicle::{Vehicle, VehicleDoc};
use ride_time::{Profile, SimSettings, simulate};
use std::f64::consts::PI;
use std::path::Path;

fn vehicle(name: &str) -> Vehicle {
    let p =
        Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../fixtures/vehicles/{name}.toml"));
    VehicleDoc::read(&p).unwrap().build().unwrap()
}

fn profile(length: f64, dx: f64, z: impl Fn(f64) -> f64) -> Profile {
    let n = (length / dx).round() as usize + 1;
    let distance: Vec<f64> = (0..n).map(|i| i as f64 * dx).collect();
    let left: Vec<f64> = distance.iter().map(|x| z(*x)).collect();
    Profile { right: left.clone(), left, distance }
}

#[test]
fn a_sinusoidal_profile_reaches_the_frf_amplitude_and_phase() {
    // 2 Hz at 20 m/s: a 10 m wavelength, sampled every V·dt = 2 cm
    let (amp, wavelength, speed, dt) = (0.01, 10.0, 20.0, 1e-3);
    let f = speed / wavelength;
    let v = vehicle("quarter-car-maxwell");
    let p = profile(600.0, speed * dt, |x| amp * (2.0 * PI * x / wavelength).sin());
    let sim = simulate(&v, &p, &SimSettings::new(speed, dt, Some(25.0))).unwrap();
    let h = ride_core::response::frf(
        &v,
        &v.input("heave").unwrap(),
        &FrequencyGrid::from_list(vec![f]).unwrap(),
    )
    .unwrap();
    for (k, (name, x)) in sim.dofs.iter().enumerate() {
        // project the last 5 s (10 periods) on sin and cos of the input
        let start = sim.time.len() - 5000;
        let (mut s, mut c) = (0.0, 0.0);
        for (t, xi) in sim.time[start..].iter().zip(&x[start..]) {
            let w = 2.0 * PI * f * t;
            s += xi * w.sin();
            c += xi * w.cos();
        }
        let n = (sim.time.len() - start) as f64;
        let z = ride_model::C64::new(2.0 * s / n, 2.0 * c / n) / amp; // response / input phasor
        let expected = h.values[0][k];
        assert!(
            (z - expected).norm() < 1e-4 * expected.norm(),
            "{name}: {z} against the FRF's {expected}"
        );
    }
}

#[test]
fn halving_the_step_changes_nothing() {
    // a 50 mm half-sine bump, 1 m long, at 10 m/s, profile breakpoints every 2 ms
    let bump = |x: f64| if (5.0..6.0).contains(&x) { 0.05 * (PI * (x - 5.0)).sin() } else { 0.0 };
    let p = profile(20.0, 0.02, bump);
    // the linear model (the bilateral tyre: the wheels lift on this bump) is discretised
    // exactly
    let linear = |dt| SimSettings { linear_tyre: true, ..SimSettings::new(10.0, dt, None) };
    for name in ["quarter-car-maxwell", "full-vehicle"] {
        let v = vehicle(name);
        let a = simulate(&v, &p, &linear(1e-3)).unwrap();
        let b = simulate(&v, &p, &linear(5e-4)).unwrap();
        for ((name, x), (_, y)) in
            a.channels.iter().map(|c| (&c.0, &c.2)).zip(b.channels.iter().map(|c| (&c.0, &c.2)))
        {
            let scale = x.iter().fold(0.0_f64, |m, v| m.max(v.abs())).max(f64::MIN_POSITIVE);
            let worst = x.iter().enumerate().map(|(i, v)| (v - y[2 * i]).abs()).fold(0.0, f64::max);
            assert!(worst <= 1e-6 * scale, "{name}: {worst} of {scale}");
        }
    }
}

#[test]
fn bad_settings_are_errors() {
    let v = vehicle("quarter-car-maxwell");
    let p = profile(10.0, 0.05, |_| 0.0);
    for s in [
        SimSettings::new(0.0, 1e-3, None),
        SimSettings::new(10.0, 0.01, None),
        SimSettings::new(10.0, -1e-3, None),
        SimSettings::new(10.0, 1e-3, Some(f64::NAN)),
    ] {
        assert!(simulate(&v, &p, &s).is_err(), "{s:?}");
    }
}

#[test]
fn a_raised_road_moves_the_car_not_the_ride() {
    // issue 26: a profile 0.5 m above its datum once gave seat a_w 36.9 m/s² for 5.5. The run
    // starts at rest on the first elevations, so every channel is the level road's (1e-8
    // relative to each channel's largest value: a stop's onset passes the rounding of the
    // offset on, measured 2.1e-9) and the DOFs are shifted by the offset
    let bump =
        |x: f64| if (10.0..11.0).contains(&x) { 0.05 * (PI * (x - 10.0)).sin() } else { 0.0 };
    for name in ["quarter-car-maxwell", "full-vehicle", "full-vehicle-nonlinear"] {
        let v = vehicle(name);
        let s = SimSettings::new(10.0, 1e-3, Some(4.0));
        let level = simulate(&v, &profile(40.0, 0.01, bump), &s).unwrap();
        let raised = simulate(&v, &profile(40.0, 0.01, |x| 0.5 + bump(x)), &s).unwrap();
        for ((n, _, a, _), (_, _, b, _)) in level.channels.iter().zip(&raised.channels) {
            let top = a.iter().fold(1e-12_f64, |m, v| m.max(v.abs()));
            let worst = a.iter().zip(b).map(|(x, y)| (x - y).abs()).fold(0.0, f64::max);
            assert!(worst <= 1e-8 * top, "{name} {n}: {worst} of {top}");
        }
        let (heave, raised_heave) = (&level.dofs[0].1, &raised.dofs[0].1);
        assert!((raised_heave[0] - heave[0] - 0.5).abs() < 1e-9, "{name}");
    }
    // a cross-slope start (left 0.1 m above right) on an otherwise flat road: at rest on it,
    // nothing moves
    let v = vehicle("full-vehicle");
    let p = Profile { distance: vec![0.0, 50.0], left: vec![0.1, 0.1], right: vec![0.0, 0.0] };
    let sim = simulate(&v, &p, &SimSettings::new(10.0, 1e-3, Some(2.0))).unwrap();
    let seat = &sim.channels.iter().find(|c| c.0 == "seat_accel").unwrap().2;
    assert!(
        seat.iter().all(|a| a.abs() < 1e-9),
        "{:?}",
        seat.iter().fold(0.0_f64, |m, a| m.max(a.abs()))
    );
}

/// The sample of the largest jump of channel `name` between consecutive samples: a wheel
/// striking a 2 cm step.
fn largest_jump(sim: &ride_time::Simulation, name: &str) -> f64 {
    let c = &sim.channels.iter().find(|c| c.0 == name).unwrap().2;
    let k = (1..c.len())
        .max_by(|a, b| (c[*a] - c[*a - 1]).abs().total_cmp(&(c[*b] - c[*b - 1]).abs()))
        .unwrap();
    sim.time[k]
}

#[test]
fn along_a_speed_profile_the_rear_wheels_follow_by_the_wheelbase_in_distance() {
    use ride_time::SpeedProfile;
    use std::sync::Arc;
    let doc = VehicleDoc::read(
        &Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures/vehicles/full-vehicle.toml"),
    )
    .unwrap();
    let b = doc.number("geometry.cg_to_front_axle").unwrap()
        + doc.number("geometry.cg_to_rear_axle").unwrap();
    let v = doc.build().unwrap();
    // a 2 cm step at 10 m (over 1 cm), braking from 20 m/s at 0 m to 5 m/s at 15 m
    let p = profile(30.0, 0.005, |x| 0.02 * ((x - 10.0) / 0.01).clamp(0.0, 1.0));
    let braking = SpeedProfile::new(vec![0.0, 15.0], vec![20.0, 5.0]).unwrap();
    let dt = 2e-4;
    let s = SimSettings {
        speed_profile: Some(Arc::new(braking)),
        ..SimSettings::new(f64::NAN, dt, Some(2.5))
    };
    let sim = simulate(&v, &p, &s).unwrap();
    // v(x) = 20 − x, so dx/dt = 20 − x and t(x) = ln(20/(20 − x)), written here independently
    let t = |x: f64| (20.0 / (20.0 - x)).ln();
    let front = largest_jump(&sim, "tyre_force_fl");
    let rear = largest_jump(&sim, "tyre_force_rl");
    assert!((front - t(10.005)).abs() < 3.0 * dt, "front at {front} s, not {}", t(10.005));
    assert!((rear - t(10.005 + b)).abs() < 3.0 * dt, "rear at {rear} s, not {}", t(10.005 + b));
    // a delay in time (the wheelbase over the front axle's 10 m/s at the step) would be
    // 0.04 s, 200 samples, earlier
    assert!((rear - front) - b / 10.0 > 100.0 * dt, "{front} {rear}");
    // a constant speed profile is the constant speed, sample for sample
    let flat = SpeedProfile::new(vec![0.0, 30.0], vec![12.0, 12.0]).unwrap();
    let a = simulate(&v, &p, &SimSettings::new(12.0, 1e-3, None)).unwrap();
    let s =
        SimSettings { speed_profile: Some(Arc::new(flat)), ..SimSettings::new(0.0, 1e-3, None) };
    let c = simulate(&v, &p, &s).unwrap();
    assert_eq!(a, c);
}

/// The quarter car of Table 1 with a footprint tyre of length `l` (m), or point contact.
fn with_footprint(l: Option<f64>) -> Vehicle {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/vehicles/quarter-car-kelvin-voigt.toml");
    let mut d = VehicleDoc::read(&p).unwrap();
    if let Some(l) = l {
        let envelope = toml::Value::String("footprint".into());
        d.set(&ride_core::vehicle::Override { key: "tyre.envelope".into(), value: envelope })
            .unwrap();
        d.set(&ride_core::vehicle::Override::number("tyre.footprint_length", l)).unwrap();
    }
    d.build().unwrap()
}

#[test]
fn a_footprint_filters_a_sine_as_its_moving_average() {
    // a 0.3 m wavelength under a 0.15 m footprint: gain sin(π/2)/(π/2) = 2/π, in steady state
    // the wheel's amplitude is 2/π of the point-contact one (linear tyre: no lift-off)
    let (amp, lambda, speed, dt) = (0.002, 0.3, 3.0, 5e-4);
    let p = profile(60.0, 0.003, |x| amp * (2.0 * PI * x / lambda).sin());
    let s = SimSettings { linear_tyre: true, ..SimSettings::new(speed, dt, Some(15.0)) };
    let steady = |v: &Vehicle| {
        let sim = simulate(v, &p, &s).unwrap();
        let w = &sim.dofs.iter().find(|d| d.0 == "wheel").unwrap().1;
        let tail = &w[w.len() - 4000..];
        let mean = tail.iter().sum::<f64>() / tail.len() as f64;
        (2.0 * tail.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / tail.len() as f64).sqrt()
    };
    let (point, foot) = (steady(&with_footprint(None)), steady(&with_footprint(Some(0.15))));
    assert!((foot / point - 2.0 / PI).abs() < 0.01 * 2.0 / PI, "{foot} / {point}");
}

#[test]
fn over_a_pothole_a_footprint_tyre_stops_short_of_the_bottom() {
    // a 40 mm × 0.6 m half-sine pothole at walking pace: the point tyre's wheel goes to the
    // bottom and past it (the body's inertia presses it into the tyre); under a 0.15 m
    // footprint the road the tyre sees is h·(2w/(πl))·sin(πl/(2w)) = 38.97 mm deep, and the
    // wheel's lowest point rises by about the 1.03 mm the footprint shaves off
    let (h, w) = (0.04, 0.6);
    let p = profile(12.0, 0.002, |x| {
        if (5.0..=5.0 + w).contains(&x) { -h * (PI * (x - 5.0) / w).sin() } else { 0.0 }
    });
    let s = SimSettings::new(1.0, 1e-3, None);
    let lowest = |v: &Vehicle| {
        let sim = simulate(v, &p, &s).unwrap();
        let wheel = &sim.dofs.iter().find(|d| d.0 == "wheel").unwrap().1;
        wheel.iter().copied().fold(f64::INFINITY, f64::min)
    };
    let l = 0.15;
    let (point, foot) = (lowest(&with_footprint(None)), lowest(&with_footprint(Some(l))));
    let shaved = h - h * (2.0 * w / (PI * l)) * (PI * l / (2.0 * w)).sin();
    assert!(point < -h, "the point tyre's wheel reaches {point} m");
    assert!(foot - point > 0.9 * shaved, "{foot} against {point} m");
}
