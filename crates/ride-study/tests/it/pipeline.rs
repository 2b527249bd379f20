//! The prediction pipeline: exact power law, decomposition against a hand composition, studies.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride_core::grid::FrequencyGrid;
use ride_core::pipeline::{Settings, pattern, predict_patterns, predict_spectrum};
use ride_core::vehicle::{Vehicle, VehicleDoc};
use ride_model::{C64, Harmonic, MaxwellForm};
use ride_psycho::stevens::{Motion, StevensModel, parse_params};
use ride_road::wheel_map::WheelMap;
use ride_study::Study;
use std::f64::consts::PI;
use std::path::{Path, PathBuf};

fn fixtures() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../fixtures")
}

fn table4() -> Vehicle {
    VehicleDoc::read(&fixtures().join("vehicles/full-vehicle.toml")).unwrap().build().unwrap()
}

/// p = 2 and χ = 0.5 at every frequency, for every motion, with no `unit` column (so m/s²) or
/// the one given.
fn constant_law(unit: Option<&str>) -> StevensModel {
    let mut s = String::from("motion,freq_hz,p,chi");
    s.push_str(if unit.is_some() { ",unit\n" } else { "\n" });
    for m in ["heave", "pitch", "roll"] {
        for f in [1.0, 4.0, 9.0, 15.0] {
            s.push_str(&format!("{m},{f},2,0.5"));
            s.push_str(&unit.map_or("\n".to_string(), |u| format!(",{u}\n")));
        }
    }
    StevensModel::new(&parse_params(&s).unwrap()).unwrap()
}

/// p = 2 and χ = 0.5 at every frequency, for every motion (m/s², the default unit).
fn constant_model() -> StevensModel {
    constant_law(None)
}

#[test]
fn constant_power_law_gives_two_root_a() {
    let v = table4();
    let s =
        Settings::new(FrequencyGrid::new(1.0, 15.0, 57, ride_core::grid::Spacing::Linear).unwrap());
    let curves = predict_patterns(&v, &Motion::ALL, &constant_model(), &s).unwrap();
    for c in &curves {
        for p in &c.points {
            // the parameters declare no measure, so the r.m.s. a/√2 is rated (docs/model.md,
            // "Stimulus convention")
            assert!((p.accel_rms - p.accel / 2f64.sqrt()).abs() <= 1e-15 * p.accel);
            assert!(
                (p.dci.raw - 2.0 * p.accel_rms.sqrt()).abs() <= 1e-12 * p.dci.raw,
                "{} at {} Hz",
                c.input,
                p.freq_hz
            );
            assert!((p.dci.rounded - p.dci.raw.round()).abs() < 1e-15);
            assert_eq!(p.dci.flags.below_scale, p.dci.raw < 1.0);
            assert_eq!(p.dci.flags.above_scale, p.dci.raw > 5.0);
        }
    }
    // eq. (9): |z̈| = ω·v·T, with T the seat transmissibility of the pattern
    let sys = v.system(MaxwellForm::Condensed).unwrap();
    let mut h = Harmonic::new(&sys);
    let seat = sys.dof_index("seat_bounce").unwrap();
    for p in &curves[0].points {
        let w = 2.0 * PI * p.freq_hz;
        let x = h.receptance(w).unwrap();
        let t: C64 = (0..4).map(|k| x[(seat, k)]).sum();
        assert!((p.accel - w * 0.05 * t.norm()).abs() <= 1e-12 * p.accel);
    }
}

#[test]
fn decomposed_input_equals_hand_composition() {
    let v = table4();
    let model = StevensModel::new(
        &parse_params(
            &std::fs::read_to_string(fixtures().join("stevens/synthetic-params.csv")).unwrap(),
        )
        .unwrap(),
    )
    .unwrap();
    let grid = FrequencyGrid::from_list(vec![2.0, 5.5, 13.0]).unwrap();
    let s = Settings::new(grid.clone());
    // an arbitrary input: different complex amplitudes at each wheel, with some warp
    let wheels: Vec<[C64; 4]> = grid
        .freqs()
        .iter()
        .map(|f| {
            [
                C64::new(0.004, 0.001),
                C64::new(-0.002, 0.003),
                C64::new(0.001, -0.002),
                C64::new(0.003, 0.0),
            ]
            .map(|z| z / *f)
        })
        .collect();
    let out = predict_spectrum(&v, &wheels, &model, &s).unwrap();
    // by hand: pseudo-inverse, pattern responses, Stevens
    let map = WheelMap::new(2.2, 2.46).unwrap();
    let sys = v.system(MaxwellForm::Explicit).unwrap();
    let mut h = Harmonic::new(&sys);
    let seat = sys.dof_index("seat_bounce").unwrap();
    for (k, f) in grid.freqs().iter().enumerate() {
        let w = 2.0 * PI * f;
        let x = h.receptance(w).unwrap();
        let resp = |u: [f64; 4]| -> C64 { (0..4).map(|j| x[(seat, j)] * u[j]).sum() };
        let d = map.decompose_complex(wheels[k]);
        // a unit pattern is ±1 at each wheel, i.e. heave 1 m, pitch 2/b rad, roll 2/a rad
        let parts = [d.heave, d.pitch * (2.46 / 2.0), d.roll * (2.2 / 2.0)];
        for (i, m) in Motion::ALL.iter().enumerate() {
            let accel = w * w * (resp(pattern(*m).wheels()) * parts[i]).norm();
            let got = &out.parts[i].points[k];
            assert!(
                (got.accel - accel).abs() <= 1e-10 * accel,
                "{m} at {f} Hz: {} vs {accel}",
                got.accel
            );
            let dci = model.predict(*m, *f, accel / 2f64.sqrt(), false).unwrap().raw;
            assert!((got.dci.raw - dci).abs() <= 1e-10 * dci);
        }
        assert!((out.warp_norm[k] - d.residual_norm).abs() < 1e-15);
        assert!(out.warp_norm[k] > 0.0, "this input has a warp part, and it is reported");
    }
    // a pure heave spectrum v/ω at every wheel is the heave pattern prediction
    let heave: Vec<[C64; 4]> =
        grid.freqs().iter().map(|f| [C64::new(0.05 / (2.0 * PI * f), 0.0); 4]).collect();
    let a = predict_spectrum(&v, &heave, &model, &s).unwrap();
    let b = predict_patterns(&v, &[Motion::Heave], &model, &s).unwrap();
    for (p, q) in a.parts[0].points.iter().zip(&b[0].points) {
        assert!((p.accel - q.accel).abs() <= 1e-12 * q.accel);
    }
    assert!(a.parts[1].points.iter().all(|p| p.accel < 1e-12 * b[0].points[0].accel));
}

#[test]
fn frequency_outside_the_fit_needs_extrapolate() {
    let v = table4();
    let mut s = Settings::new(FrequencyGrid::from_list(vec![0.5, 2.0]).unwrap());
    let e = predict_patterns(&v, &[Motion::Heave], &constant_model(), &s).unwrap_err().to_string();
    assert!(e.contains("0.5 Hz is outside"), "{e}");
    s.extrapolate = true;
    let c = predict_patterns(&v, &[Motion::Heave], &constant_model(), &s).unwrap();
    assert!(
        c[0].points[0].dci.flags.freq_outside_fit && !c[0].points[1].dci.flags.freq_outside_fit
    );
}

#[test]
fn study_runs_variants_and_rejects_unknown_keys() {
    let st = Study::read(&fixtures().join("studies/seat-variants.toml")).unwrap();
    let r = st.run(ride_study::Shard::WHOLE, &|| {}).unwrap().variants;
    assert_eq!(r.len(), 3);
    assert!(r[0].better_than_baseline_hz.is_empty(), "the baseline never beats itself");
    // softening the seat lowers the DCI above the seat resonance (paper: after ~6 Hz)
    assert!(r[1].better_than_baseline_hz.iter().any(|b| b[0] <= 6.0 && b[1] >= 12.0));
    let dir = std::env::temp_dir().join(format!("ride-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let base = std::fs::read_to_string(fixtures().join("studies/seat-variants.toml"))
        .unwrap()
        .replace("../", &format!("{}/", fixtures().display()));
    for (name, text, needle) in [
        (
            "unknown.toml",
            base.replace("points = 281", "points = 281\ncolour = 1"),
            "unknown field `colour`",
        ),
        (
            "badpath.toml",
            base.replace("seat.mount_stiffness\" = 0.2 }", "seat.mount_stifness\" = 0.2 }"),
            "seat.mount_stifness",
        ),
        (
            "badset.toml",
            format!("{base}\n[[variant]]\nname = \"x\"\nset = {{ \"seat.mass\" = -1.0 }}\n"),
            "seat.mass = -1",
        ),
        ("dup.toml", format!("{base}\n[[variant]]\nname = \"baseline\"\n"), "used twice"),
    ] {
        let p = dir.join(name);
        std::fs::write(&p, text).unwrap();
        let e = Study::read(&p).unwrap_err().to_string();
        assert!(e.contains(needle) && e.contains(name), "{name}: {e}");
    }
    // full factorial: 2 × 3 combinations on top of the baseline
    let p = dir.join("grid.toml");
    let text = base.split("[[variant]]").next().unwrap().to_string()
        + "[[factor]]\nkey = \"front.damping\"\nvalues = [3000.0, 4000.0]\n[[factor]]\nkey = \"seat.mount_damping\"\nvalues = [200.0, 300.0, 400.0]\n";
    std::fs::write(&p, text).unwrap();
    let st = Study::read(&p).unwrap();
    assert_eq!(st.variants.len(), 1 + 6);
}

#[test]
fn the_rear_wheels_lag_by_wheelbase_over_speed() {
    // on a road at speed V the rear wheels see the front wheels' input b/V later: at f = V/b the
    // lag is a whole period and the response equals the in-phase one; at f = V/(2b) it is half a
    // period, and heave input acts like pitch input
    let v = table4();
    let ride_core::vehicle::Vehicle::FullVehicle(fv) = &v else { panic!("a full vehicle") };
    let g = &fv.params().geometry;
    let (b, speed) = (g.cg_to_front_axle + g.cg_to_rear_axle, 20.0);
    let grid = FrequencyGrid::from_list(vec![speed / (2.0 * b), speed / b]).unwrap();
    let heave = v.input("heave").unwrap();
    let lagged = heave.clone().at_speed(&v, speed).unwrap();
    assert!((lagged.rear_delay_s - b / speed).abs() < 1e-15);
    let a = ride_core::response::frf(&v, &heave, &grid).unwrap();
    let l = ride_core::response::frf(&v, &lagged, &grid).unwrap();
    let p = ride_core::response::frf(&v, &v.input("pitch").unwrap(), &grid).unwrap();
    for i in 0..a.dofs.len() {
        assert!(
            (l.values[1][i] - a.values[1][i]).norm() <= 1e-9 * a.values[1][i].norm().max(1e-12),
            "{}",
            a.dofs[i]
        );
        // half a period: rear = −front, which is −(pitch pattern)
        assert!(
            (l.values[0][i] + p.values[0][i]).norm() <= 1e-9 * p.values[0][i].norm().max(1e-12),
            "{}",
            a.dofs[i]
        );
    }
    assert!(heave.at_speed(&v, 0.0).is_err());
}

/// `constant_model`'s p = 2, χ = 0.5, declared as fitted on rotational ratings (rad/s²).
fn rotational_model() -> StevensModel {
    constant_law(Some("rad/s2"))
}

#[test]
fn a_rotational_stimulus_is_rated_with_rotational_parameters_and_we() {
    let v = table4();
    let grid = FrequencyGrid::new(1.0, 15.0, 29, ride_core::grid::Spacing::Linear).unwrap();
    let s = Settings {
        stimulus: ride_core::pipeline::Stimulus::Dof("seat_pitch".into()),
        ..Settings::new(grid)
    };
    // rad/s² with m/s² parameters, and m/s² with rad/s² parameters, are both refused
    let e = predict_patterns(&v, &[Motion::Pitch], &constant_model(), &s).unwrap_err();
    assert!(e.to_string().contains("rotational acceleration (rad/s2)"), "{e}");
    let vertical = Settings::new(s.grid.clone());
    let e = predict_patterns(&v, &[Motion::Pitch], &rotational_model(), &vertical).unwrap_err();
    assert!(e.to_string().contains("seat_pitch, seat_roll, body_pitch, body_roll"), "{e}");
    // accepted with rotational parameters: ω·v·|X_seat_pitch| for the pitch pattern, weighted
    // with We (ISO 2631-1 rotational), rated 2·√(a_rms)
    let c = &predict_patterns(&v, &[Motion::Pitch], &rotational_model(), &s).unwrap()[0];
    let sys = v.system(MaxwellForm::Condensed).unwrap();
    let mut h = Harmonic::new(&sys);
    let i = sys.dof_index("seat_pitch").unwrap();
    let wheels = pattern(Motion::Pitch).wheels();
    for p in &c.points {
        let w = 2.0 * PI * p.freq_hz;
        let x = h.receptance(w).unwrap();
        let t: C64 = (0..4).map(|k| x[(i, k)] * wheels[k]).sum();
        let a = w * ride_core::pipeline::DEFAULT_VELOCITY * t.norm();
        assert!((p.accel - a).abs() <= 1e-12 * a, "{} Hz", p.freq_hz);
        let we = ride_psycho::iso2631::Weighting::We.magnitude(p.freq_hz);
        assert!((p.accel_w - we * p.accel_rms).abs() <= 1e-15 * p.accel_rms);
        assert!((p.dci.raw - 2.0 * p.accel_rms.sqrt()).abs() <= 1e-12 * p.dci.raw);
    }
}

#[test]
fn a_quarter_car_takes_heave_input_with_the_seat_as_stimulus() {
    let path = fixtures().join("vehicles/quarter-car-maxwell.toml");
    let v = VehicleDoc::read(&path).unwrap().build().unwrap();
    let s =
        Settings::new(FrequencyGrid::new(1.0, 15.0, 15, ride_core::grid::Spacing::Linear).unwrap());
    let c = &predict_patterns(&v, &[Motion::Heave], &constant_model(), &s).unwrap()[0];
    // the seat transmissibility of the one wheel, by an independent solve
    let sys = v.system(MaxwellForm::Condensed).unwrap();
    let mut h = Harmonic::new(&sys);
    let seat = sys.dof_index("seat").unwrap();
    for p in &c.points {
        let w = 2.0 * PI * p.freq_hz;
        let a =
            w * ride_core::pipeline::DEFAULT_VELOCITY * h.receptance(w).unwrap()[(seat, 0)].norm();
        assert!((p.accel - a).abs() <= 1e-12 * a, "{} Hz", p.freq_hz);
    }
    let e = predict_patterns(&v, &[Motion::Roll], &constant_model(), &s).unwrap_err();
    assert!(e.to_string().contains("heave input only"), "{e}");
}
