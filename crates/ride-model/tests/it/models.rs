//! Behaviour of the quarter-car and full-vehicle models: the two Maxwell forms, limits,
//! symmetry, reciprocity, modes and calibration.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use proptest::prelude::*;
use ride_model::*;
use std::f64::consts::PI;

fn log_grid(f0: f64, f1: f64, n: usize) -> Vec<f64> {
    (0..n).map(|i| f0 * (f1 / f0).powf(i as f64 / (n - 1) as f64)).collect()
}

/// Receptance of the physical DOFs to every road input, over `freqs`.
fn responses(sys: &System, freqs: &[f64]) -> Vec<Matrix<C64>> {
    let mut h = Harmonic::new(sys);
    let np = sys.physical_dofs();
    freqs
        .iter()
        .map(|f| {
            let x = h.receptance(2.0 * PI * f).unwrap();
            Matrix::from_fn(np, x.ncols(), |i, j| x[(i, j)])
        })
        .collect()
}

fn max_rel_diff(a: &[Matrix<C64>], b: &[Matrix<C64>]) -> f64 {
    let mut worst = 0.0_f64;
    for (x, y) in a.iter().zip(b) {
        let scale = y.data().iter().fold(0.0_f64, |m, v| m.max(v.norm()));
        for (p, q) in x.data().iter().zip(y.data()) {
            worst = worst.max((p - q).norm() / scale);
        }
    }
    worst
}

fn is_symmetric(m: &Matrix<f64>) -> bool {
    let s = m.max_abs().max(1.0);
    (0..m.nrows()).all(|i| (0..m.ncols()).all(|j| (m[(i, j)] - m[(j, i)]).abs() <= 1e-12 * s))
}

#[test]
fn quarter_car_maxwell_forms_agree_over_0_1_to_100_hz() {
    let freqs = log_grid(0.1, 100.0, 400);
    for c in [200.0, 2000.0, 6000.0] {
        let qc = QuarterCarParams::table2(c).check().unwrap();
        let a = responses(&qc.assemble(MaxwellForm::Condensed).unwrap(), &freqs);
        let b = responses(&qc.assemble(MaxwellForm::Explicit).unwrap(), &freqs);
        let d = max_rel_diff(&a, &b);
        assert!(d < 1e-9, "c = {c}: condensed vs explicit differ by {d:e}");
    }
}

#[test]
fn full_vehicle_maxwell_forms_agree_over_0_1_to_100_hz() {
    let freqs = log_grid(0.1, 100.0, 200);
    let fv = FullVehicleParams::table4(0.2, 0.17).check().unwrap();
    let a = responses(&fv.assemble(MaxwellForm::Condensed).unwrap(), &freqs);
    let b = responses(&fv.assemble(MaxwellForm::Explicit).unwrap(), &freqs);
    let d = max_rel_diff(&a, &b);
    assert!(d < 1e-9, "condensed vs explicit differ by {d:e}");
}

#[test]
fn condensed_quarter_car_matrices_are_eq_5() {
    // eq. (5): the effective C(ω) and K(ω) of the Maxwell quarter car in closed form
    let (c, kd, k1, kt, cs, ks) = (2000.0, 1.6e5, 4.8e4, 1.6e5, 200.0, 2.84e4);
    let sys =
        QuarterCarParams::table2(c).check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
    for f in [0.5, 3.0, 13.0, 40.0] {
        let w: f64 = 2.0 * PI * f;
        let den = c * c * w * w + kd * kd;
        let ce = [
            [c - c.powi(3) * w * w / den, -c * kd * kd / den, 0.0],
            [-c * kd * kd / den, cs + c * kd * kd / den, -cs],
            [0.0, -cs, cs],
        ];
        let ke = [
            [k1 + kt + c * c * w * w * kd / den, -k1 - c * c * w * w * kd / den, 0.0],
            [-k1 - c * c * w * w * kd / den, k1 + kd + ks - kd.powi(3) / den, -ks],
            [0.0, -ks, ks],
        ];
        let (cw, kw) = sys.effective_matrices(w);
        for i in 0..3 {
            for j in 0..3 {
                assert!((cw[(i, j)] - ce[i][j]).abs() <= 1e-9 * c, "C[{i}{j}] at {f} Hz");
                assert!((kw[(i, j)] - ke[i][j]).abs() <= 1e-9 * kt, "K[{i}{j}] at {f} Hz");
            }
        }
    }
}

#[test]
fn stiff_top_mount_converges_to_kelvin_voigt() {
    let freqs = log_grid(0.1, 30.0, 100);
    let kv = QuarterCarParams { wheel: Mass { mass: 45.0 }, ..QuarterCarParams::table1(2000.0) };
    let base = responses(&kv.check().unwrap().assemble(MaxwellForm::Condensed).unwrap(), &freqs);
    let mut last = f64::INFINITY;
    for kd in [1e7, 1e9, 1e11] {
        let mut p = QuarterCarParams::table2(2000.0);
        p.suspension.top_mount_stiffness = Some(kd);
        let d = max_rel_diff(
            &responses(&p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap(), &freqs),
            &base,
        );
        assert!(d < last, "difference must shrink as k_d grows");
        // the series spring changes the damper force by O(cω/k_d): first-order convergence
        let bound = 10.0 * 2000.0 * 2.0 * PI * 30.0 / kd;
        assert!(d < bound, "k_d = {kd:e} N/m: {d:e} > {bound:e}");
        last = d;
    }
}

#[test]
fn quarter_car_static_limit_is_unit_transmissibility() {
    for p in [QuarterCarParams::table1(2000.0), QuarterCarParams::table2(2000.0)] {
        let sys = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
        let x = responses(&sys, &[1e-4]);
        for i in 0..3 {
            assert!((x[0][(i, 0)] - C64::new(1.0, 0.0)).norm() < 1e-6, "DOF {i}");
        }
    }
}

#[test]
fn full_vehicle_static_limit_for_heave_input() {
    let sys = FullVehicleParams::table4(0.2, 0.17)
        .check()
        .unwrap()
        .assemble(MaxwellForm::Condensed)
        .unwrap();
    let x = &responses(&sys, &[1e-4])[0];
    for (i, d) in sys.dofs().iter().enumerate() {
        let heave: C64 = (0..4).map(|w| x[(i, w)]).sum();
        let expected = if d.unit == Unit::Metre { 1.0 } else { 0.0 };
        assert!((heave - expected).norm() < 1e-6, "{}: {heave}", d.name);
    }
}

#[test]
fn wheel_receptance_is_reciprocal() {
    // D⁻¹ is symmetric, so H_ij / k_t,j = H_ji / k_t,i between wheel DOFs and road inputs
    let mut p = FullVehicleParams::table4(0.2, 0.17);
    p.rear.tyre_stiffness = 1.4e5;
    let sys = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
    let kt = [1.6e5, 1.4e5, 1.4e5, 1.6e5];
    let wheels: Vec<usize> = ["wheel_fl", "wheel_rl", "wheel_rr", "wheel_fr"]
        .iter()
        .map(|n| sys.dof_index(n).unwrap())
        .collect();
    for x in responses(&sys, &log_grid(0.5, 30.0, 25)) {
        for i in 0..4 {
            for j in 0..4 {
                let a = x[(wheels[i], j)] / kt[j];
                let b = x[(wheels[j], i)] / kt[i];
                assert!((a - b).norm() <= 1e-10 * a.norm().max(b.norm()), "({i},{j})");
            }
        }
    }
}

#[test]
fn symmetric_vehicle_with_centred_seat_does_not_roll_in_heave() {
    for kind in [RollBarKind::HubToHub, RollBarKind::Body] {
        let mut p = FullVehicleParams::table4(0.2, 0.17);
        p.seat.y = 0.0;
        p.roll_bar.kind = kind;
        let sys = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
        for x in responses(&sys, &log_grid(0.5, 20.0, 30)) {
            for name in ["body_roll", "seat_roll"] {
                let i = sys.dof_index(name).unwrap();
                let heave: C64 = (0..4).map(|w| x[(i, w)]).sum();
                assert!(heave.norm() < 1e-12, "{name} = {heave}");
            }
        }
    }
}

#[test]
fn modes_match_table_3_where_the_paper_says() {
    let sys = FullVehicleParams::table4(0.2, 0.17)
        .check()
        .unwrap()
        .assemble(MaxwellForm::Explicit)
        .unwrap();
    let m = modes(&sys).unwrap();
    assert_eq!(m.modes.len(), 10, "ten oscillatory modes");
    assert_eq!(m.real_roots.len(), 4, "one real root per Maxwell node");
    let bounce = m.mode_of("seat_bounce").unwrap().natural_freq_hz;
    assert!((8.0..10.0).contains(&bounce), "seat bounce near Table 3's 9 Hz, got {bounce}");
    for w in ["wheel_fl", "wheel_rl", "wheel_rr", "wheel_fr"] {
        let f = m.mode_of(w).unwrap().natural_freq_hz;
        assert!((13.0..=15.5).contains(&f), "{w} hop at {f} Hz");
    }
}

#[test]
fn per_mount_reading_of_the_seat_values_is_the_one_near_9_hz() {
    // docs/model.md reading R7: per-mount 5e4 N/m gives ≈ 9 Hz, the total-of-four reading ≈ 4.5 Hz
    let mut p = FullVehicleParams::table4(0.2, 0.17);
    p.seat.mount_stiffness /= 4.0;
    p.seat.mount_damping /= 4.0;
    let m = modes(&p.check().unwrap().assemble(MaxwellForm::Explicit).unwrap()).unwrap();
    let f = m.mode_of("seat_bounce").unwrap().natural_freq_hz;
    assert!((4.0..5.0).contains(&f), "total reading gives {f} Hz");
}

#[test]
fn quarter_car_modes_are_undamped_limit_when_damping_vanishes() {
    // with all damping zero, the first-order eigenvalues are ±jω of the undamped problem
    let mut p = QuarterCarParams::table1(0.0);
    p.seat.damping = 0.0;
    let sys = p.check().unwrap().assemble(MaxwellForm::Explicit).unwrap();
    let m = modes(&sys).unwrap();
    // independent: det(K − ω²M) = 0 by bisection on the characteristic polynomial sign changes
    let (kt, k1, ks, mu, mv, mo) = (1.6e5, 4.8e4, 2.84e4, 32.0, 225.0, 20.0);
    let det = |w2: f64| {
        let a = [
            [kt + k1 - w2 * mu, -k1, 0.0],
            [-k1, k1 + ks - w2 * mv, -ks],
            [0.0, -ks, ks - w2 * mo],
        ];
        a[0][0] * (a[1][1] * a[2][2] - a[1][2] * a[2][1]) - a[0][1] * (a[1][0] * a[2][2]) + 0.0
    };
    let mut roots = vec![];
    let mut prev = det(0.0);
    let mut w2 = 0.0;
    while w2 < 4e4 {
        let next = det(w2 + 1.0);
        if prev.signum() != next.signum() {
            let (mut lo, mut hi) = (w2, w2 + 1.0);
            for _ in 0..60 {
                let mid = 0.5 * (lo + hi);
                if det(mid).signum() == det(lo).signum() { lo = mid } else { hi = mid }
            }
            roots.push(lo.sqrt() / (2.0 * PI));
        }
        prev = next;
        w2 += 1.0;
    }
    assert_eq!(roots.len(), 3);
    for (md, f) in m.modes.iter().zip(&roots) {
        assert!((md.natural_freq_hz - f).abs() < 1e-8 * f, "{} vs {f}", md.natural_freq_hz);
        assert!(md.damping_ratio.abs() < 1e-9);
    }
}

#[test]
fn calibration_hits_occupant_pitch_and_roll_targets() {
    let eval = |x: &[f64]| -> ride_model::Result<Vec<f64>> {
        let sys =
            FullVehicleParams::table4(x[0], x[1]).check()?.assemble(MaxwellForm::Explicit).unwrap();
        let m = modes(&sys)?;
        Ok(vec![
            m.mode_of("seat_pitch").unwrap().natural_freq_hz,
            m.mode_of("seat_roll").unwrap().natural_freq_hz,
        ])
    };
    let r = calibrate(eval, &[0.2, 0.2], &[6.5, 4.0], 1e-4).unwrap();
    assert!(r.max_error < 0.01);
    assert!((r.achieved[0] - 6.5).abs() < 0.01 && (r.achieved[1] - 4.0).abs() < 0.01);
    // an unreachable target (seat roll far above what any spacing gives) is an error
    let eval2 = |x: &[f64]| -> ride_model::Result<Vec<f64>> {
        let mut p = FullVehicleParams::table4(0.2, x[0].min(50.0));
        p.seat.mount_half_spacing_y = x[0].min(50.0);
        let m = modes(&p.check()?.assemble(MaxwellForm::Explicit).unwrap())?;
        Ok(vec![m.mode_of("seat_roll").unwrap().natural_freq_hz])
    };
    assert!(matches!(calibrate(eval2, &[0.2], &[500.0], 1e-3), Err(ModelError::NotReached(_))));
}

#[test]
fn check_rejects_out_of_range_values_by_key() {
    let mut p = QuarterCarParams::table1(2000.0);
    p.seat.mass = 0.0;
    assert_eq!(
        p.check().unwrap_err(),
        ModelError::InvalidParameter {
            key: "seat.mass".into(),
            value: 0.0,
            expected: "a finite value > 0 kg".into()
        }
    );
    let mut p = FullVehicleParams::table4(0.2, 0.2);
    p.front.damping = Some(f64::NAN);
    assert!(
        matches!(p.check(), Err(ModelError::InvalidParameter { key, .. }) if key == "front.damping")
    );
    // the seat's mounts must stand on the body, inside the wheels' footprint (Table 4: the rear
    // axle 1.57 m behind the CG, the front one 0.89 m ahead)
    let mut p = FullVehicleParams::table4(0.2, 0.2);
    p.seat.x = 0.8;
    let e = p.check().unwrap_err().to_string();
    assert!(e.contains("seat.x = 0.8") && e.contains("-1.57 m to 0.89 m"), "{e}");
    let mut p = FullVehicleParams::table4(0.2, 0.2);
    p.seat.mount_half_spacing_x = -0.1;
    assert!(
        matches!(p.check(), Err(ModelError::InvalidParameter { key, .. }) if key == "seat.mount_half_spacing_x")
    );
}

fn full_vehicle_params() -> impl Strategy<Value = FullVehicleParams> {
    (
        (500.0..2000.0f64, 300.0..3000.0f64, 200.0..1000.0f64),
        (0.5..2.0f64, 0.5..2.0f64, 0.5..1.2f64, 0.5..1.2f64),
        (1e4..5e4f64, 500.0..6000.0f64, 2e4..3e5f64, 20.0..60.0f64),
        (0.0..3e5f64, prop::bool::ANY, prop::bool::ANY),
        // the seat: where in the footprint its mounts fit (a fraction of the free length), and
        // its mount half-spacings
        (0.0..1.0f64, 0.0..1.0f64, 0.05..0.4f64, 0.05..0.4f64),
    )
        .prop_map(|(body, geo, corner, bar, seat)| {
            let mut p = FullVehicleParams::table4(seat.2, seat.3);
            p.body = SprungBody { mass: body.0, pitch_inertia: body.1, roll_inertia: body.2 };
            p.geometry = Geometry {
                cg_to_front_axle: geo.0,
                cg_to_rear_axle: geo.1,
                cg_to_left_wheels: geo.2,
                cg_to_right_wheels: geo.3,
            };
            p.front.spring_stiffness = corner.0;
            p.front.damping = Some(corner.1);
            p.rear.top_mount_stiffness = Some(corner.2);
            p.rear.hub_mass = corner.3;
            p.roll_bar.stiffness = bar.0;
            p.roll_bar.kind = if bar.1 { RollBarKind::Body } else { RollBarKind::HubToHub };
            p.roll_bar.axle = if bar.2 { AxleId::Front } else { AxleId::Rear };
            p.seat.x = -geo.1 + seat.2 + seat.0 * (geo.0 + geo.1 - 2.0 * seat.2);
            p.seat.y = -geo.3 + seat.3 + seat.1 * (geo.2 + geo.3 - 2.0 * seat.3);
            p
        })
        // a car that rests on every wheel: far-off centres of gravity with a stiff body roll
        // bar can lift one, which `check` rightly refuses
        .prop_filter("a static load on every wheel", |p| p.check().is_ok())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    #[test]
    fn assembled_matrices_are_symmetric(p in full_vehicle_params()) {
        let v = p.check().unwrap();
        for form in [MaxwellForm::Condensed, MaxwellForm::Explicit] {
            let s = v.assemble(form).unwrap();
            prop_assert!(is_symmetric(s.mass()) && is_symmetric(s.damping()) && is_symmetric(s.stiffness()));
            let (c, k) = s.effective_matrices(2.0 * PI * 7.0);
            prop_assert!(is_symmetric(&c) && is_symmetric(&k));
        }
    }

    #[test]
    fn maxwell_forms_agree_for_random_vehicles(p in full_vehicle_params(), f in 0.1..100.0f64) {
        let v = p.check().unwrap();
        let a = responses(&v.assemble(MaxwellForm::Condensed).unwrap(), &[f]);
        let b = responses(&v.assemble(MaxwellForm::Explicit).unwrap(), &[f]);
        let d = max_rel_diff(&a, &b);
        prop_assert!(d < 1e-9, "{d:e}");
    }

    #[test]
    fn receptance_is_reciprocal_for_random_vehicles(p in full_vehicle_params(), kt_rear in 1e5..3e5f64, f in 0.3..40.0f64) {
        let mut p = p;
        p.rear.tyre_stiffness = kt_rear;
        let sys = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
        let kt = [1.6e5, kt_rear, kt_rear, 1.6e5];
        let wheels: Vec<usize> = ["wheel_fl", "wheel_rl", "wheel_rr", "wheel_fr"].iter().map(|n| sys.dof_index(n).unwrap()).collect();
        let x = &responses(&sys, &[f])[0];
        for i in 0..4 {
            for j in 0..4 {
                let (a, b) = (x[(wheels[i], j)] / kt[j], x[(wheels[j], i)] / kt[i]);
                prop_assert!((a - b).norm() <= 1e-9 * a.norm().max(b.norm()), "({}, {})", i, j);
            }
        }
    }

    #[test]
    fn quarter_car_static_limit_for_random_parameters(
        kt in 5e4..5e5f64, mu in 10.0..80.0f64, mv in 100.0..600.0f64, k1 in 1e4..1e5f64, c in 0.0..8000.0f64,
        kd in prop::option::of(3e4..1e6f64), mo in 10.0..120.0f64, ks in 1e4..1e5f64, cs in 0.0..1000.0f64,
    ) {
        let p = QuarterCarParams {
            tyre: Tyre { stiffness: kt, ..QuarterCarParams::table1(2000.0).tyre },
            wheel: Mass { mass: mu },
            body: Mass { mass: mv },
            suspension: Suspension::linear(k1, c, kd),
            seat: Seat3 { mass: mo, stiffness: ks, damping: cs },
        };
        let x = &responses(&p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap(), &[1e-5])[0];
        for i in 0..3 {
            prop_assert!((x[(i, 0)] - C64::new(1.0, 0.0)).norm() < 1e-5, "DOF {}: {}", i, x[(i, 0)]);
        }
    }

    #[test]
    fn static_limit_for_random_vehicles(p in full_vehicle_params()) {
        let sys = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
        let x = &responses(&sys, &[1e-5])[0];
        for (i, d) in sys.dofs().iter().enumerate() {
            let heave: C64 = (0..4).map(|w| x[(i, w)]).sum();
            let expected = if d.unit == Unit::Metre { 1.0 } else { 0.0 };
            prop_assert!((heave - expected).norm() < 1e-5, "{}: {}", d.name, heave);
        }
    }
}

#[test]
fn tyre_damping_is_a_damper_from_hub_to_road_and_defaults_to_none() {
    // reading: the paper's tyres have stiffness only; a tyre damper c_t adds c_t to the wheel's
    // diagonal of C (hub to ground) and −c_t to its road input
    let mut p = QuarterCarParams::table1(2000.0);
    let base = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
    p.tyre.damping = 100.0;
    let sys = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
    assert!((sys.damping()[(0, 0)] - base.damping()[(0, 0)] - 100.0).abs() < 1e-9);
    let mut fv = FullVehicleParams::table4(0.2, 0.17);
    let base = fv.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
    fv.front.tyre_damping = 100.0;
    let sys = fv.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
    let fl = sys.dof_index("wheel_fl").unwrap();
    let rl = sys.dof_index("wheel_rl").unwrap();
    assert!((sys.damping()[(fl, fl)] - base.damping()[(fl, fl)] - 100.0).abs() < 1e-9);
    assert!((sys.damping()[(rl, rl)] - base.damping()[(rl, rl)]).abs() < 1e-12, "rear untouched");
    fv.front.tyre_damping = -1.0;
    assert!(fv.check().unwrap_err().to_string().contains("front.tyre_damping"));
}

#[test]
fn the_roll_bar_lever_is_the_track_or_the_wheelbase() {
    // k_roll/b² between the rear hubs: b = track (default) or wheelbase
    let mut p = FullVehicleParams::table4(0.2, 0.17);
    let (rl, rr) = {
        let s = p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap();
        (s.dof_index("wheel_rl").unwrap(), s.dof_index("wheel_rr").unwrap())
    };
    let coupling = |p: &FullVehicleParams| {
        p.check().unwrap().assemble(MaxwellForm::Condensed).unwrap().stiffness()[(rl, rr)]
    };
    let g = p.geometry.clone();
    let (track, wheelbase) =
        (g.cg_to_left_wheels + g.cg_to_right_wheels, g.cg_to_front_axle + g.cg_to_rear_axle);
    assert!((coupling(&p) + p.roll_bar.stiffness / (track * track)).abs() < 1e-6);
    p.roll_bar.lever = RollBarLever::Wheelbase;
    assert!((coupling(&p) + p.roll_bar.stiffness / (wheelbase * wheelbase)).abs() < 1e-6);
}

#[test]
fn an_infinite_top_mount_is_the_kelvin_voigt_corner() {
    // a study variant can switch the top mount off: k_d = inf is the same model as no k_d
    let mut rigid = QuarterCarParams::table2(2000.0);
    rigid.suspension.top_mount_stiffness = Some(f64::INFINITY);
    let mut kv = QuarterCarParams::table2(2000.0);
    kv.suspension.top_mount_stiffness = None;
    let freqs = [1.0, 5.0, 13.0];
    let (a, b) = (
        responses(&rigid.check().unwrap().assemble(MaxwellForm::Condensed).unwrap(), &freqs),
        responses(&kv.check().unwrap().assemble(MaxwellForm::Condensed).unwrap(), &freqs),
    );
    assert_eq!(a, b);
    let mut fv = FullVehicleParams::table4(0.2, 0.17);
    fv.front.top_mount_stiffness = Some(f64::INFINITY);
    assert!(fv.check().is_ok());
    fv.front.top_mount_stiffness = Some(f64::NEG_INFINITY);
    assert!(fv.check().is_err());
}

/// The pole–residue form against the direct condensed solve: every DOF, every wheel, relative to
/// the largest response of that DOF, on a grid over the band of interest; and the eigenvectors'
/// condition number.
fn pole_residue_agrees(p: &FullVehicleParams) -> (f64, f64) {
    let v = p.check().unwrap();
    let (cond, expl) =
        (v.assemble(MaxwellForm::Condensed).unwrap(), v.assemble(MaxwellForm::Explicit).unwrap());
    let freqs: Vec<f64> = (0..120).map(|k| 0.3 * 1.05f64.powi(k)).collect();
    let direct = responses(&cond, &freqs);
    let (mut worst, mut condition) = (0.0_f64, 0.0_f64);
    for dof in 0..cond.physical_dofs() {
        let name = &cond.dofs()[dof].name;
        let e = expl.dof_index(name).unwrap();
        let pr = PoleResidue::new(&expl, e).unwrap().expect("well-conditioned eigenvectors");
        condition = pr.condition();
        let scale =
            direct.iter().flat_map(|x| (0..4).map(move |j| x[(dof, j)].norm())).fold(0.0, f64::max);
        for (x, f) in direct.iter().zip(&freqs) {
            for j in 0..4 {
                let mut u = [C64::new(0.0, 0.0); 4];
                u[j] = C64::new(1.0, 0.0);
                let h = pr.response(2.0 * PI * f, &u);
                worst = worst.max((h - x[(dof, j)]).norm() / scale);
            }
        }
    }
    (worst, condition)
}

#[test]
fn pole_residue_form_matches_the_direct_solve_on_table_4() {
    let (worst, _) = pole_residue_agrees(&FullVehicleParams::table4(0.2025662, 0.1682618));
    // 2.1e-14 measured (balanced eigen-decomposition)
    eprintln!("pole–residue vs direct, Table 4: {worst:e}");
    assert!(worst < 1e-12, "{worst:e}");
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(32))]

    #[test]
    fn pole_residue_form_matches_the_direct_solve_for_random_vehicles(p in full_vehicle_params()) {
        // issue 11 asks for 1e-10. With the state matrix balanced before its eigen-decomposition
        // the worst seen in 400 random vehicles is 3.1e-13 (unbalanced it was 1.6e-10), so this
        // asserts 1e-11
        let (worst, cond) = pole_residue_agrees(&p);
        prop_assert!(cond < ride_model::pole_residue::MAX_CONDITION);
        prop_assert!(worst < 1e-11, "{worst:e}");
    }
}

#[test]
fn a_combined_pole_residue_form_equals_the_weighted_sum_of_its_inputs() {
    let sys = FullVehicleParams::table4(0.2025662, 0.1682618)
        .check()
        .unwrap()
        .assemble(MaxwellForm::Explicit)
        .unwrap();
    let pr = PoleResidue::new(&sys, sys.dof_index("seat_bounce").unwrap()).unwrap().unwrap();
    let w = [C64::new(1.0, 0.0), C64::new(-0.5, 0.2), C64::new(0.0, 1.0), C64::new(2.0, 0.0)];
    let c = pr.combine(&w);
    let freqs = [0.5, 2.0, 9.0, 13.3, 40.0];
    let pairs: Vec<(C64, C64)> = freqs
        .iter()
        .map(|f| 2.0 * PI * f)
        .map(|omega| (pr.response(omega, &w), c.response(omega, &[C64::new(1.0, 0.0)])))
        .collect();
    // relative to the largest response, as the other pole-residue tests: the two only differ in
    // the order of summation, so the difference is rounding on the terms' scale, not on a small
    // response's (at 40 Hz it is 1e-4 of the peak)
    let scale = pairs.iter().map(|(a, _)| a.norm()).fold(0.0, f64::max);
    for (f, (a, b)) in freqs.iter().zip(pairs) {
        assert!((a - b).norm() <= 1e-13 * scale, "{f} Hz: {a} vs {b}");
    }
}

#[test]
fn the_modal_receptance_is_the_direct_one_on_table_4() {
    // every physical DOF × every wheel, relative to each entry's largest value over the band
    let v = FullVehicleParams::table4(0.2025662, 0.1682618).check().unwrap();
    let (cond, expl) =
        (v.assemble(MaxwellForm::Condensed).unwrap(), v.assemble(MaxwellForm::Explicit).unwrap());
    let np = cond.physical_dofs();
    let rows: Vec<usize> = (0..np).map(|i| expl.dof_index(&cond.dofs()[i].name).unwrap()).collect();
    let mut modal = ride_model::ModalReceptance::new(&expl, &rows).unwrap().expect("trusted");
    let freqs: Vec<f64> = (0..120).map(|k| 0.3 * 1.05f64.powi(k)).collect();
    let direct = responses(&cond, &freqs);
    for i in 0..np {
        for j in 0..4 {
            let scale = direct.iter().map(|x| x[(i, j)].norm()).fold(0.0, f64::max);
            for (x, f) in direct.iter().zip(&freqs) {
                let m = modal.receptance(2.0 * PI * f)[(i, j)];
                assert!((m - x[(i, j)]).norm() <= 1e-12 * scale, "({i}, {j}) at {f} Hz");
            }
        }
    }
}

/// K and C rebuilt from `System::elements` alone: Σ k·g·gᵀ over the springs (and the explicit
/// Maxwell springs, on the node-to-b part), Σ c·g·gᵀ over the dampers (and the Maxwell dampers,
/// on the a-to-node part). Equal to the assembled matrices, the elements carry everything a force
/// law attached to one of them needs.
fn rebuilt(sys: &System) -> (Matrix<f64>, Matrix<f64>) {
    let n = sys.dofs().len();
    let (mut k, mut c) = (Matrix::zeros(n, n), Matrix::zeros(n, n));
    let add = |m: &mut Matrix<f64>, v: f64, g: &[f64]| {
        for i in 0..n {
            for j in 0..n {
                m[(i, j)] += v * g[i] * g[j];
            }
        }
    };
    for e in sys.elements() {
        let (mut node, mut damper) = (vec![0.0; n], e.g.clone());
        if let Some(r) = e.node {
            // damper: a − node; spring: node − b = node − a + (a − b)
            node = e.g.iter().zip(&e.a.0).map(|(g, a)| g - a).collect();
            node[r] += 1.0;
            damper = e.a.0.clone();
            damper[r] -= 1.0;
        }
        match e.kind {
            ElementKind::Spring(s) => add(&mut k, s, &e.g),
            ElementKind::Damper(d) => add(&mut c, d, &e.g),
            ElementKind::Maxwell { c: d, k: s } => {
                assert!(e.node.is_some(), "{}: an explicit Maxwell element has its node", e.name);
                add(&mut c, d, &damper);
                add(&mut k, s, &node);
            }
        }
    }
    (k, c)
}

#[test]
fn the_elements_survive_assembly_with_their_deflections() {
    let systems = [
        QuarterCarParams::table2(2000.0).check().unwrap().assemble(MaxwellForm::Explicit).unwrap(),
        FullVehicleParams::table4(0.2, 0.4)
            .check()
            .unwrap()
            .assemble(MaxwellForm::Explicit)
            .unwrap(),
    ];
    for sys in &systems {
        let (k, c) = rebuilt(sys);
        let scale = sys.stiffness().max_abs();
        for i in 0..k.nrows() {
            for j in 0..k.ncols() {
                assert!((k[(i, j)] - sys.stiffness()[(i, j)]).abs() <= 1e-12 * scale, "K[{i},{j}]");
                assert!((c[(i, j)] - sys.damping()[(i, j)]).abs() <= 1e-9, "C[{i},{j}]");
            }
        }
        // a deflection evaluated from the states: the top mount's series spring sees node − body
        let e = sys.elements().iter().find(|e| e.node.is_some()).unwrap();
        let x: Vec<f64> = (0..sys.dofs().len()).map(|i| 0.01 * (i as f64 + 1.0)).collect();
        let u = vec![0.0; sys.road_inputs().len()];
        // damper and series spring deflections add up to the element's
        let (d, sp) = (e.damper_deflection(&x, &u), e.spring_deflection(&x, &u));
        assert!((d + sp - e.deflection(&x, &u)).abs() < 1e-15, "{d} + {sp}");
        assert!(d.abs() > 1e-6 && sp.abs() > 1e-6, "both parts move: {d}, {sp}");
    }
}

/// Sets one parameter of a full vehicle.
type Setter = fn(&mut FullVehicleParams, f64);

/// The derivative of a Table 4 channel's receptance along `set`, by the eigen-sensitivities of
/// [`ModalReceptance::tangent`] (with A′, B′ and the channel's coefficients' derivatives by
/// central differences of the assembly), against a central difference of the whole pole–residue
/// form at 40 frequencies: the largest error relative to the derivative's largest value.
fn tangent_error(set: Setter, p0: f64, h: f64) -> f64 {
    let at = |p: f64| {
        let mut v = FullVehicleParams::table4(0.2025662, 0.1682618);
        set(&mut v, p);
        let v = v.check().unwrap();
        let expl = v.assemble(MaxwellForm::Explicit).unwrap();
        let fo = first_order(&expl).unwrap();
        let rows: Vec<usize> = (0..expl.physical_dofs()).collect();
        let modal = ModalReceptance::new(&expl, &rows).unwrap().expect("trusted");
        (fo, modal, v.channels().unwrap())
    };
    let ((fa, ma, ca), (fb, mb, cb), (_, m0, c0)) = (at(p0 + h), at(p0 - h), at(p0));
    let diff = |a: &Matrix<f64>, b: &Matrix<f64>| {
        Matrix::from_fn(a.nrows(), a.ncols(), |i, j| (a[(i, j)] - b[(i, j)]) / (2.0 * h))
    };
    let t = m0.tangent(&diff(&fa.a, &fb.a), &diff(&fa.b_u, &fb.b_u), &diff(&fa.b_v, &fb.b_v));
    let t = t.expect("distinct poles");
    let mut worst = 0.0_f64;
    // every channel (seat, body, travel and tyre force per corner) to the rear-left wheel
    for ((ch, a), b) in c0.iter().zip(&ca).zip(&cb) {
        let slopes: Vec<[f64; 3]> = a
            .terms
            .iter()
            .zip(&b.terms)
            .map(|((_, x), (_, y))| std::array::from_fn(|i| (x[i] - y[i]) / (2.0 * h)))
            .collect();
        let form = t.channel_form(ch, &slopes, 1).unwrap();
        let (fa, fb) = (ma.channel_form(a, 1).unwrap(), mb.channel_form(b, 1).unwrap());
        let pairs: Vec<(C64, C64)> = (0..40)
            .map(|k| C64::new(0.0, 2.0 * PI * 0.5 * 1.12f64.powi(k)))
            .map(|s| {
                let want = (fa.eval(ma.poles(), s) - fb.eval(mb.poles(), s)) / (2.0 * h);
                (form.eval(t.poles(), s).d, want)
            })
            .collect();
        let scale = pairs.iter().map(|(_, w)| w.norm()).fold(0.0, f64::max);
        for (got, want) in pairs {
            worst = worst.max((got - want).norm() / scale);
        }
    }
    worst
}

#[test]
fn the_eigen_sensitivities_equal_central_differences_on_table_4() {
    // a damper, a top mount (in series: its own Maxwell node), a mass and a tyre rate, which also
    // moves the tyre-force channels' coefficients; the steps are ~1e-5 of each value, so the
    // differences are good to ~1e-8 (measured: 2e-9 to 7e-8)
    let cases: [(Setter, f64, f64); 4] = [
        (|v, p| v.front.damping = Some(p), 1500.0, 0.015),
        (|v, p| v.rear.top_mount_stiffness = Some(p), 1e5, 1.0),
        (|v, p| v.front.hub_mass = p, 40.0, 4e-4),
        (|v, p| v.rear.tyre_stiffness = p, 2e5, 2.0),
    ];
    for (k, (set, p0, h)) in cases.into_iter().enumerate() {
        let e = tangent_error(set, p0, h);
        assert!(e < 1e-6, "case {k}: {e:e}");
    }
}
