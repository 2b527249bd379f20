//! The paper's appendix equations of motion, transcribed coefficient by coefficient as an
//! independent check of the element-based full-vehicle builder.
//!
//! The appendix is written in its own axes: θ positive lifts the front, φ (and the occupant's
//! α, β) positive lift the right side, the lateral coordinate is positive to the right, the seat
//! centre is at (l_s1, +l_s2) and corner 1 (front-left) at (+l1, −b2). The builder uses ISO 8855,
//! so the assembled matrices are compared after the change of sign T = diag(1, −1, −1, 1, −1, −1,
//! 1, …, 1) of the four angles: K_appendix = T·K·T.
//!
//! Typos corrected (see docs/model.md, "Appendix corrections"):
//! - docs/model.md reading R4: `x14`, `x15` in the hub 2 and 3 equations are the body displacement at those
//!   corners (the "⇒" lines show it).
//! - Occupant roll equation: the mount parts of the ẋ/x, θ̇/θ and φ̇/φ coefficients carry the wrong
//!   sign. As printed they break the symmetry with the body heave and body pitch equations (whose
//!   β terms are right) and give a restoring force when the occupant rolls rigidly with the body.
//! - Body roll equation: the mount part of the β coefficient has the same sign error as its
//!   partner above, and in the α coefficient `+ (c_fs3 − c_fs4)` must read `− (c_fs3 − c_fs4)`
//!   (invisible with four equal mounts).
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride_model::{Axle, FullVehicleParams, Matrix, MaxwellForm};

struct P {
    mo: f64,
    iop: f64,
    ior: f64,
    mv: f64,
    ip: f64,
    ir: f64,
    mu: [f64; 4],
    kt: [f64; 4],
    ks: [f64; 4],
    kd: [f64; 4],
    c: [f64; 4],
    kf: [f64; 4],
    cf: [f64; 4],
    l1: f64,
    l2: f64,
    b1: f64,
    b2: f64,
    ls1: f64,
    ls2: f64,
    rp: f64,
    rr: f64,
    kisp: f64,
    cisp: f64,
    ktsr: f64,
    ctsr: f64,
    kroll: f64,
}

/// Rows of the appendix, in its DOF order [z, α, β, x, θ, φ, x5, x6, x7, x8, x9, x10, x11, x12].
fn appendix(p: &P) -> (Matrix<f64>, Matrix<f64>, Matrix<f64>, Matrix<f64>) {
    let (z, al, be, x, th, ph) = (0, 1, 2, 3, 4, 5);
    let hub = |i: usize| 6 + i;
    let node = |i: usize| 10 + i;
    let mut m = Matrix::zeros(14, 14);
    for (i, v) in [p.mo, p.iop, p.ior, p.mv, p.ip, p.ir, p.mu[0], p.mu[1], p.mu[2], p.mu[3]]
        .into_iter()
        .enumerate()
    {
        m[(i, i)] = v;
    }
    let mut k = Matrix::zeros(14, 14);
    let mut c = Matrix::zeros(14, 14);
    let (ls1, ls2, rp, rr, l1, l2, b1, b2) = (p.ls1, p.ls2, p.rp, p.rr, p.l1, p.l2, p.b1, p.b2);
    // Seat-mount terms, the same pattern in K (with kf, kisp, ktsr) and C (with cf, cisp, ctsr).
    let seat = |mat: &mut Matrix<f64>, f: [f64; 4], isp: f64, tsr: f64| {
        let [f1, f2, f3, f4] = f;
        let s = f1 + f2 + f3 + f4;
        // occupant vertical
        mat[(z, z)] += s;
        mat[(z, al)] += (f1 - f2 - f3 + f4) * rp;
        mat[(z, be)] += (-f1 - f2 + f3 + f4) * rr;
        mat[(z, x)] += -s;
        mat[(z, th)] += -((f1 + f4) * (ls1 + rp) + (f2 + f3) * (ls1 - rp));
        mat[(z, ph)] += -((f1 + f2) * (ls2 - rr) + (f3 + f4) * (ls2 + rr));
        // occupant pitch
        mat[(al, z)] += (f1 - f2 - f3 + f4) * rp;
        mat[(al, al)] += (s + isp / (rp * rp)) * rp * rp;
        mat[(al, be)] += (-f1 + f2 - f3 + f4) * rp * rr;
        mat[(al, x)] += -(f1 - f2 - f3 + f4) * rp;
        mat[(al, th)] += -((f1 + f4) * (ls1 + rp) - (f2 + f3) * (ls1 - rp) + isp / rp) * rp;
        mat[(al, ph)] += -((f1 - f2) * (ls2 - rr) - (f3 - f4) * (ls2 + rr)) * rp;
        // occupant roll (corrected signs on x, θ, φ)
        mat[(be, z)] += (-f1 - f2 + f3 + f4) * rr;
        mat[(be, al)] += (-f1 + f2 - f3 + f4) * rp * rr;
        mat[(be, be)] += (s + tsr / (rr * rr)) * rr * rr;
        mat[(be, x)] += (f1 + f2 - f3 - f4) * rr;
        mat[(be, th)] +=
            (f1 * (ls1 + rp) + f2 * (ls1 - rp) - f3 * (ls1 - rp) - f4 * (ls1 + rp)) * rr;
        mat[(be, ph)] += ((f1 + f2) * (ls2 - rr) - (f3 + f4) * (ls2 + rr) - tsr / rr) * rr;
        // body heave, seat part
        mat[(x, x)] += s;
        mat[(x, th)] += (f1 + f4) * (ls1 + rp) + (f2 + f3) * (ls1 - rp);
        mat[(x, ph)] += (f1 + f2) * (ls2 - rr) + (f3 + f4) * (ls2 + rr);
        mat[(x, z)] += -s;
        mat[(x, al)] += (-f1 + f2 + f3 - f4) * rp;
        mat[(x, be)] += (f1 + f2 - f3 - f4) * rr;
        // body pitch, seat part
        mat[(th, x)] += s * ls1 + (f1 - f2 - f3 + f4) * rp;
        mat[(th, th)] += (f1 + f4) * (ls1 + rp).powi(2) + (f2 + f3) * (ls1 - rp).powi(2) + isp;
        mat[(th, ph)] += (f1 * (ls1 + rp) + f2 * (ls1 - rp)) * (ls2 - rr)
            + (f3 * (ls1 - rp) + f4 * (ls1 + rp)) * (ls2 + rr);
        mat[(th, z)] += -((f1 + f4) * (ls1 + rp) + (f2 + f3) * (ls1 - rp));
        mat[(th, al)] += (-(f1 + f4) * (ls1 + rp) + (f2 + f3) * (ls1 - rp) - isp / rp) * rp;
        mat[(th, be)] += ((f1 - f4) * (ls1 + rp) + (f2 - f3) * (ls1 - rp)) * rr;
        // body roll, seat part (corrected α and β)
        mat[(ph, x)] += (f1 + f2) * (ls2 - rr) + (f3 + f4) * (ls2 + rr);
        mat[(ph, th)] += (f1 * (ls1 + rp) + f2 * (ls1 - rp)) * (ls2 - rr)
            + (f3 * (ls1 - rp) + f4 * (ls1 + rp)) * (ls2 + rr);
        mat[(ph, ph)] += (f1 + f2) * (ls2 - rr).powi(2) + (f3 + f4) * (ls2 + rr).powi(2) + tsr;
        mat[(ph, z)] += -((f1 + f2) * (ls2 - rr) + (f3 + f4) * (ls2 + rr));
        mat[(ph, al)] += -((f1 - f2) * (ls2 - rr) - (f3 - f4) * (ls2 + rr)) * rp;
        mat[(ph, be)] += ((f1 + f2) * (ls2 - rr) - (f3 + f4) * (ls2 + rr) - tsr / rr) * rr;
    };
    seat(&mut k, p.kf, p.kisp, p.ktsr);
    seat(&mut c, p.cf, p.cisp, p.ctsr);
    // Suspension: k_sus between hub and body corner, k_d between node and body corner.
    let e = |i: usize| p.ks[i] + p.kd[i];
    k[(x, x)] += e(0) + e(1) + e(2) + e(3);
    k[(x, th)] += (e(0) + e(3)) * l1 - (e(1) + e(2)) * l2;
    k[(x, ph)] += (e(2) + e(3)) * b1 - (e(0) + e(1)) * b2;
    k[(th, x)] += (e(0) + e(3)) * l1 - (e(1) + e(2)) * l2;
    k[(th, th)] += (e(0) + e(3)) * l1 * l1 + (e(1) + e(2)) * l2 * l2;
    k[(th, ph)] += -e(0) * l1 * b2 + e(1) * l2 * b2 - e(2) * l2 * b1 + e(3) * l1 * b1;
    k[(ph, x)] += -(e(0) + e(1)) * b2 + (e(2) + e(3)) * b1;
    k[(ph, th)] += -e(0) * l1 * b2 + e(1) * l2 * b2 - e(2) * l2 * b1 + e(3) * l1 * b1;
    k[(ph, ph)] += (e(0) + e(1)) * b2 * b2 + (e(2) + e(3)) * b1 * b1;
    // body rows, hub and node columns
    let lever_th = [-l1, l2, l2, -l1]; // θ-row coefficient per unit k (from "−k_sus1 l1 x5 + k_sus2 l2 x6 …")
    let lever_ph = [b2, b2, -b1, -b1]; // φ-row coefficient per unit k
    for i in 0..4 {
        k[(x, hub(i))] += -p.ks[i];
        k[(x, node(i))] += -p.kd[i];
        k[(th, hub(i))] += lever_th[i] * p.ks[i];
        k[(th, node(i))] += lever_th[i] * p.kd[i];
        k[(ph, hub(i))] += lever_ph[i] * p.ks[i];
        k[(ph, node(i))] += lever_ph[i] * p.kd[i];
        // hub i: m_u ẍ + c ẋ_i + (k_t + k_sus) x_i − c ẋ_node − k_sus·(body corner) = k_t x_road
        k[(hub(i), hub(i))] += p.kt[i] + p.ks[i];
        k[(hub(i), x)] += -p.ks[i];
        k[(hub(i), th)] += lever_th[i] * p.ks[i];
        k[(hub(i), ph)] += lever_ph[i] * p.ks[i];
        c[(hub(i), hub(i))] += p.c[i];
        c[(hub(i), node(i))] += -p.c[i];
        // node i: −k_d·(body corner) − c ẋ_hub + c ẋ_node + k_d x_node = 0
        k[(node(i), x)] += -p.kd[i];
        k[(node(i), th)] += lever_th[i] * p.kd[i];
        k[(node(i), ph)] += lever_ph[i] * p.kd[i];
        k[(node(i), node(i))] += p.kd[i];
        c[(node(i), hub(i))] += -p.c[i];
        c[(node(i), node(i))] += p.c[i];
    }
    // roll bar k_roll/b² between hubs 2 and 3, b = b1 + b2
    let kb = p.kroll / (p.b1 + p.b2).powi(2);
    k[(hub(1), hub(1))] += kb;
    k[(hub(1), hub(2))] += -kb;
    k[(hub(2), hub(2))] += kb;
    k[(hub(2), hub(1))] += -kb;
    let mut f = Matrix::zeros(14, 4);
    for i in 0..4 {
        f[(hub(i), i)] = p.kt[i];
    }
    (m, c, k, f)
}

/// Deliberately asymmetric values: unequal sides and axles, unequal mounts.
fn params() -> (P, FullVehicleParams) {
    let p = P {
        mo: 80.0,
        iop: 8.0,
        ior: 10.0,
        mv: 940.0,
        ip: 1000.0,
        ir: 500.0,
        mu: [42.0, 35.0, 35.0, 42.0],
        kt: [1.6e5, 1.5e5, 1.5e5, 1.6e5],
        ks: [28000.0, 20000.0, 20000.0, 28000.0],
        kd: [1e5, 0.9e5, 0.9e5, 1e5],
        c: [4000.0, 2000.0, 2000.0, 4000.0],
        kf: [5e4; 4],
        cf: [300.0; 4],
        l1: 0.89,
        l2: 1.57,
        b1: 1.0,
        b2: 1.2,
        ls1: 0.4,
        ls2: 0.6,
        rp: 0.21,
        rr: 0.17,
        kisp: 5e3,
        cisp: 150.0,
        ktsr: 100.0,
        ctsr: 125.0,
        kroll: 1e5,
    };
    let mut v = FullVehicleParams::table4(p.rp, p.rr);
    v.geometry.cg_to_left_wheels = p.b2;
    v.geometry.cg_to_right_wheels = p.b1;
    v.seat.y = -p.ls2;
    v.rear = Axle { tyre_stiffness: 1.5e5, top_mount_stiffness: Some(0.9e5), ..v.rear };
    (p, v)
}

fn assert_close(name: &str, ours: &Matrix<f64>, theirs: &Matrix<f64>, t: &[f64]) {
    let scale = theirs.max_abs();
    for i in 0..theirs.nrows() {
        for j in 0..theirs.ncols() {
            let a = t[i] * ours[(i, j)] * if theirs.ncols() == theirs.nrows() { t[j] } else { 1.0 };
            let b = theirs[(i, j)];
            assert!(
                (a - b).abs() <= 1e-12 * scale,
                "{name}[{i},{j}]: assembled {a} vs appendix {b}"
            );
        }
    }
}

#[test]
fn assembled_matrices_equal_the_appendix_equations() {
    let (p, v) = params();
    let sys = v.check().unwrap().assemble(MaxwellForm::Explicit).unwrap();
    let names: Vec<&str> = sys.dofs().iter().map(|d| d.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "seat_bounce",
            "seat_pitch",
            "seat_roll",
            "body_heave",
            "body_pitch",
            "body_roll",
            "wheel_fl",
            "wheel_rl",
            "wheel_rr",
            "wheel_fr",
            "node_fl",
            "node_rl",
            "node_rr",
            "node_fr"
        ]
    );
    let (m, c, k, f) = appendix(&p);
    let t = [1.0, -1.0, -1.0, 1.0, -1.0, -1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0];
    assert_close("M", sys.mass(), &m, &t);
    assert_close("C", sys.damping(), &c, &t);
    assert_close("K", sys.stiffness(), &k, &t);
    // road input matrix at ω = 0 is K_r
    let mut b = ride_model::Matrix::zeros(14, 4);
    sys.input_matrix_into(0.0, &mut b);
    let br = Matrix::from_fn(14, 4, |i, j| b[(i, j)].re);
    assert_close("F", &br, &f, &t);
}

#[test]
fn the_printed_occupant_roll_row_is_not_symmetric() {
    // Documents the typo: as printed, K[β][x] = −(k1+k2−k3−k4)·r_r, while its partner K[x][β]
    // in the body heave equation is +(k1+k2−k3−k4)·r_r. With unequal mounts they differ.
    let (mut p, _) = params();
    p.kf = [5e4, 4e4, 3e4, 2e4];
    let printed_beta_x = -(p.kf[0] + p.kf[1] - p.kf[2] - p.kf[3]) * p.rr;
    let (_, _, k, _) = appendix(&p);
    assert!((k[(3, 2)] - (-printed_beta_x)).abs() < 1e-9);
    assert!((k[(2, 3)] - k[(3, 2)]).abs() < 1e-9, "corrected transcription is symmetric");
}
