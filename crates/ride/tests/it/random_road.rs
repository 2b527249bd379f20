//! Seat response to ISO 8608 random roads: grid convergence, the track bounds and an
//! independent composition of the single-wheel responses.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride::random_road::{
    DEFAULT_POINTS, RoadSettings, road_metrics, road_response, third_octave_rms,
};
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
    let a = road_response(&v, &RoadSettings::new(road, 20.0)).unwrap();
    let b = road_response(
        &v,
        &RoadSettings {
            road,
            speed: 20.0,
            tracks: Tracks::Independent,
            f_min: 0.5,
            f_max: 80.0,
            points: 2 * DEFAULT_POINTS,
        },
    )
    .unwrap();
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
    let r = road_response(
        &v,
        &RoadSettings {
            road,
            speed,
            tracks: Tracks::Identical,
            f_min: 1.0,
            f_max: 30.0,
            points: 50,
        },
    )
    .unwrap();
    let q = road_response(
        &v,
        &RoadSettings {
            road,
            speed,
            tracks: Tracks::Independent,
            f_min: 1.0,
            f_max: 30.0,
            points: 50,
        },
    )
    .unwrap();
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
    let s = RoadSettings {
        f_min: 0.89,
        f_max: 56.0,
        ..RoadSettings::new(Iso8608::class(RoadClass::C), 20.0)
    };
    let r = road_response(&v, &s).unwrap();
    let bands = third_octave_rms(&r, 1.0, 50.0);
    let total: f64 = bands.iter().map(|b| b.1 * b.1).sum::<f64>().sqrt();
    // bands 1–50 Hz cover 0.891–56.2 Hz, nearly the whole band
    assert!((total / r.seat_accel_rms - 1.0).abs() < 0.01, "{total} vs {}", r.seat_accel_rms);
}

#[test]
fn bad_random_road_input_is_an_error() {
    let v = table4();
    let road = Iso8608::class(RoadClass::C);
    assert!(
        road_response(&v, &RoadSettings { points: 100, ..RoadSettings::new(road, 0.0) }).is_err()
    );
    assert!(
        road_response(
            &v,
            &RoadSettings { f_min: 80.0, f_max: 0.5, points: 100, ..RoadSettings::new(road, 20.0) }
        )
        .is_err()
    );
    assert!(
        road_response(
            &v,
            &RoadSettings { f_min: 70.0, points: 100, ..RoadSettings::new(road, 20.0) }
        )
        .is_err(),
        "band misses 0.22–56.6 Hz"
    );
    assert!(
        road_response(&v, &RoadSettings { points: 100, ..RoadSettings::new(road, f64::NAN) })
            .is_err()
    );
}

/// The exact r.m.s. of the Maxwell quarter car (Table 2) on a road whose velocity is white
/// (waviness 2), from the Lyapunov equation of an independent, hand-written state-space model:
/// [seat_accel, body_accel, suspension_travel, tyre_force].
fn lyapunov_rms(p: &ride_model::QuarterCarParams, gv: f64) -> [f64; 4] {
    use ride_model::{C64, Matrix};
    let (mw, mb, ms) = (p.wheel.mass, p.body.mass, p.seat.mass);
    let (kt, k1, c) = (p.tyre.stiffness, p.suspension.stiffness, p.suspension.damping.unwrap());
    let kd = p.suspension.top_mount_stiffness.unwrap();
    let (ks, cs) = (p.seat.stiffness, p.seat.damping);
    // state [e_w, e_b, e_s, e_n, v_w, v_b, v_s]: displacements relative to the road (e_n the
    // node between damper and top mount), absolute velocities; input w = road velocity
    let n = 7;
    let mut a = vec![vec![0.0; n]; n];
    for (i, v) in [(0, 4), (1, 5), (2, 6), (3, 4)] {
        a[i][v] = 1.0;
    }
    // node: c(ṙ − ż_w) = k_d(z_b − r)
    a[3][1] += kd / c;
    a[3][3] -= kd / c;
    // wheel: −k_t e_w + k1(e_b − e_w) + k_d(e_b − e_n)
    a[4][0] = (-kt - k1) / mw;
    a[4][1] = (k1 + kd) / mw;
    a[4][3] = -kd / mw;
    // body: −k1(e_b − e_w) − k_d(e_b − e_n) + k_s(e_s − e_b) + c_s(v_s − v_b)
    a[5][0] = k1 / mb;
    a[5][1] = (-k1 - kd - ks) / mb;
    a[5][2] = ks / mb;
    a[5][3] = kd / mb;
    a[5][5] = -cs / mb;
    a[5][6] = cs / mb;
    // seat: −k_s(e_s − e_b) − c_s(v_s − v_b)
    a[6][1] = ks / ms;
    a[6][2] = -ks / ms;
    a[6][5] = cs / ms;
    a[6][6] = -cs / ms;
    let b = [-1.0, -1.0, -1.0, -1.0, 0.0, 0.0, 0.0];
    // A P + P Aᵀ = −B q Bᵀ with q = G_v / 2 (one-sided white PSD G_v), as (I⊗A + A⊗I) vec P
    let q = gv / 2.0;
    let l = Matrix::from_fn(n * n, n * n, |r, col| {
        let (i, j, k, m) = (r / n, r % n, col / n, col % n);
        let mut v = 0.0;
        if j == m {
            v += a[i][k];
        }
        if i == k {
            v += a[j][m];
        }
        C64::new(v, 0.0)
    });
    let rhs = Matrix::from_fn(n * n, 1, |r, _| C64::new(-q * b[r / n] * b[r % n], 0.0));
    let pv = ride_solver::solve(&l, &rhs).unwrap();
    let pm = |i: usize, j: usize| pv[(i * n + j, 0)].re;
    let var = |c: &[f64]| -> f64 {
        (0..n).map(|i| (0..n).map(|j| c[i] * pm(i, j) * c[j]).sum::<f64>()).sum()
    };
    [
        var(&a[6]),
        var(&a[5]),
        var(&[-1.0, 1.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
        var(&[-kt, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0]),
    ]
    .map(f64::sqrt)
}

#[test]
fn quarter_car_rms_agrees_with_the_lyapunov_solution_on_a_white_road_velocity() {
    // waviness 2: G(f) = G_d(n0)·n0²·V/f², so the road velocity PSD (2πf)²·G is white
    let p = ride_model::QuarterCarParams::table2(2000.0);
    let v = ride::vehicle::Vehicle::QuarterCar(p.check().unwrap());
    let (gd, n0, speed) = (256e-6, 0.1, 20.0);
    let road = Iso8608::new(gd, 2.0, 1e-4, 100.0).unwrap();
    let s = RoadSettings {
        f_min: 2e-3,
        f_max: 2000.0,
        points: 20_000,
        ..RoadSettings::new(road, speed)
    };
    let r = road_response(&v, &s).unwrap();
    let exact = lyapunov_rms(&p, (2.0 * std::f64::consts::PI).powi(2) * gd * n0 * n0 * speed);
    for (name, e) in
        ["seat_accel", "body_accel", "suspension_travel", "tyre_force"].iter().zip(exact)
    {
        let got = r.channel(name).unwrap().rms;
        assert!((got / e - 1.0).abs() < 0.005, "{name}: {got} against the exact {e}");
    }
}

/// The largest relative difference of any channel's r.m.s. (and the Wk-weighted seat r.m.s.)
/// between the pole–residue and the direct evaluation.
fn metrics_vs_direct(v: &Vehicle, s: &RoadSettings) -> f64 {
    let (direct, modal) = (road_response(v, s).unwrap(), road_metrics(v, s).unwrap());
    let pairs = direct.channels.iter().zip(&modal.channels).map(|(a, b)| (a.rms, b.rms));
    pairs
        .chain([(direct.seat_accel_rms_wk, modal.seat_accel_rms_wk)])
        .map(|(a, b)| (a / b - 1.0).abs())
        .fold(0.0, f64::max)
}

#[test]
fn road_metrics_in_pole_residue_form_agree_with_the_direct_solve() {
    // every channel of both models (seat and body acceleration, travel, tyre forces), over the
    // road's whole band, on classes A and E, identical and independent tracks
    let qc = VehicleDoc::read(
        &Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/vehicles/quarter-car-maxwell.toml"),
    )
    .unwrap()
    .build()
    .unwrap();
    for v in [table4(), qc] {
        for (class, tracks) in
            [(RoadClass::A, Tracks::Identical), (RoadClass::E, Tracks::Independent)]
        {
            let s = RoadSettings {
                tracks,
                f_max: 80.0,
                points: 600,
                ..RoadSettings::new(Iso8608::class(class), 25.0)
            };
            let worst = metrics_vs_direct(&v, &s);
            eprintln!("{class:?} {tracks:?}: {worst:e}");
            assert!(worst < 1e-10, "{class:?} {tracks:?}: {worst:e}");
        }
    }
}

#[test]
fn a_footprint_tyre_sees_the_road_psd_times_the_squared_moving_average_gain() {
    let p = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../../fixtures/vehicles/quarter-car-kelvin-voigt.toml");
    let doc = ride::vehicle::VehicleDoc::read(&p).unwrap();
    let point = doc.build().unwrap();
    let mut d = doc.clone();
    let footprint = toml::Value::String("footprint".into());
    d.set(&ride::vehicle::Override { key: "tyre.envelope".into(), value: footprint }).unwrap();
    d.set(&ride::vehicle::Override::number("tyre.footprint_length", 0.2)).unwrap();
    let foot = d.build().unwrap();
    let s = RoadSettings { points: 400, ..RoadSettings::new(Iso8608::class(RoadClass::C), 20.0) };
    let (a, b) = (road_response(&point, &s).unwrap(), road_response(&foot, &s).unwrap());
    for (k, f) in a.freq_hz.iter().enumerate() {
        // sin(πnl)/(πnl) at n = f/V, written here
        let x = std::f64::consts::PI * f / 20.0 * 0.2;
        let gain2 = (x.sin() / x).powi(2);
        let (pa, pb) = (a.seat_accel_psd[k], b.seat_accel_psd[k]);
        assert!((pb - pa * gain2).abs() <= 1e-12 * pa, "{f} Hz: {pb} against {}", pa * gain2);
    }
    assert!(b.seat_accel_rms < a.seat_accel_rms);
}

#[test]
fn coherent_tracks_in_the_frequency_domain_match_a_long_simulation() {
    // the Table 4 car on 4 km of class C at 20 m/s (a 200 s record) with isotropically coherent
    // tracks its own track apart, generated by the same model; the tyre kept bilateral
    use ride::simulate::generate::{EventTrack, ProfileSpec, Shape};
    use ride::simulate::{SimSettings, simulate};
    let v = table4();
    let tracks = Tracks::Coherent { width: Some(v.track()) };
    let shape = Shape::Iso8608 { class: RoadClass::C, tracks, seed: 3 };
    let p = ProfileSpec { shape, length: 4000.0, dx: 0.05, track: EventTrack::Both }
        .generate()
        .unwrap();
    let s = SimSettings { linear_tyre: true, ..SimSettings::new(20.0, 2e-3, Some(199.0)) };
    let sim = simulate(&v, &p, &s).unwrap();
    let rms = |name: &str| {
        let c = &sim.channels.iter().find(|c| c.0 == name).unwrap().2;
        (c.iter().map(|x| x * x).sum::<f64>() / c.len() as f64).sqrt()
    };
    let road = |t: Tracks| {
        let rs =
            RoadSettings { tracks: t, ..RoadSettings::new(Iso8608::class(RoadClass::C), 20.0) };
        road_response(&v, &rs).unwrap()
    };
    let (coherent, independent) =
        (road(Tracks::Coherent { width: None }), road(Tracks::Independent));
    for name in ["seat_accel", "suspension_travel_fl", "tyre_force_rr"] {
        let want = rms(name);
        let got = coherent.channel(name).unwrap().rms;
        let other = independent.channel(name).unwrap().rms;
        // within 1 % (measured 0.01–0.44 %), where independent tracks are 1.4–5.1 % off
        assert!((got / want - 1.0).abs() < 0.01, "{name}: {got} against {want}");
        assert!((other / want - 1.0).abs() > 0.01, "{name}: independent {other}");
    }
}
