//! The nonlinear time domain (damper curves, bump and rebound stops, a tyre that leaves the
//! road) against references written here: the quarter car's equations of motion integrated
//! by classical Runge–Kutta at a step 100× finer, and the linear path it must reproduce.
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use ride::simulate::{Profile, SimSettings, Simulation, simulate};
use ride::vehicle::{Vehicle, VehicleDoc};
use std::f64::consts::PI;
use std::path::Path;

fn fixture(name: &str) -> std::path::PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(format!("../../fixtures/vehicles/{name}.toml"))
}

fn vehicle(name: &str) -> Vehicle {
    VehicleDoc::read(&fixture(name)).unwrap().build().unwrap()
}

/// A (1 − cos) bump of `height` (m) and `length` (m) starting 2 m in, on both tracks,
/// sampled every `dx` m over `total` m.
fn bump(height: f64, length: f64, dx: f64, total: f64) -> Profile {
    let n = (total / dx).round() as usize + 1;
    let distance: Vec<f64> = (0..n).map(|i| i as f64 * dx).collect();
    let z = |x: f64| {
        if (2.0..2.0 + length).contains(&x) {
            0.5 * height * (1.0 - (2.0 * PI * (x - 2.0) / length).cos())
        } else {
            0.0
        }
    };
    let left: Vec<f64> = distance.iter().map(|x| z(*x)).collect();
    Profile { right: left.clone(), left, distance }
}

/// Linear interpolation of a table, linear beyond the ends (the law the vehicle file states).
fn table(x: &[f64], y: &[f64], v: f64) -> f64 {
    let n = x.len();
    let i = (1..n - 1).find(|&i| v < x[i]).unwrap_or(n - 1);
    y[i - 1] + (y[i] - y[i - 1]) * (v - x[i - 1]) / (x[i] - x[i - 1])
}

/// The quarter car of `fixtures/vehicles/quarter-car-nonlinear.toml`, written out by hand: its
/// equations of motion about static equilibrium, z up, state [z_w, z_b, z_s, ż_w, ż_b, ż_s].
struct QuarterCar {
    road: Profile,
    speed: f64,
}

impl QuarterCar {
    const MW: f64 = 32.0;
    const MB: f64 = 225.0;
    const MS: f64 = 20.0;
    const KT: f64 = 1.6e5;
    const K1: f64 = 4.8e4;
    const KS: f64 = 2.84e4;
    const CS: f64 = 200.0;
    const DV: [f64; 5] = [-1.0, -0.3, 0.0, 0.3, 1.0];
    const DF: [f64; 5] = [-900.0, -450.0, 0.0, 750.0, 1600.0];
    const BUMP: (f64, [f64; 4], [f64; 4]) =
        (0.04, [0.0, 0.01, 0.02, 0.03], [0.0, 1500.0, 6000.0, 20000.0]);
    const REBOUND: (f64, [f64; 2], [f64; 2]) = (0.06, [0.0, 0.01], [0.0, 5000.0]);

    fn road(&self, t: f64) -> f64 {
        let x = t * self.speed;
        let d = &self.road.distance;
        if x <= d[0] {
            return self.road.left[0];
        }
        let i = d.partition_point(|p| *p <= x).min(d.len() - 1);
        let (x0, x1) = (d[i - 1], d[i]);
        let (z0, z1) = (self.road.left[i - 1], self.road.left[i]);
        z0 + (z1 - z0) * (x - x0) / (x1 - x0)
    }

    /// The dynamic tyre force (compression +), the travel, the damper and stop forces.
    fn forces(&self, t: f64, s: &[f64; 6]) -> [f64; 5] {
        let load = (Self::MW + Self::MB + Self::MS) * 9.81;
        let tyre = (Self::KT * (self.road(t) - s[0])).max(-load);
        let travel = s[1] - s[0];
        let damper = table(&Self::DV, &Self::DF, s[4] - s[3]);
        let (bc, bd, bf) = Self::BUMP;
        let bump = if -travel > bc { table(&bd, &bf, -travel - bc) } else { 0.0 };
        let (rc, rd, rf) = Self::REBOUND;
        let rebound = if travel > rc { table(&rd, &rf, travel - rc) } else { 0.0 };
        [tyre, travel, damper, bump, rebound]
    }

    fn rate(&self, t: f64, s: &[f64; 6]) -> [f64; 6] {
        let [tyre, travel, damper, bump, rebound] = self.forces(t, s);
        // suspension tension (spring, damper, rebound stop) less the bump stop's push
        let tension = Self::K1 * travel + damper + rebound - bump;
        let seat = Self::KS * (s[2] - s[1]) + Self::CS * (s[5] - s[4]);
        [
            s[3],
            s[4],
            s[5],
            (tyre + tension) / Self::MW,
            (-tension + seat) / Self::MB,
            -seat / Self::MS,
        ]
    }

    /// Classical RK4 with step `h` (s) for `duration` s, sampled every `every` steps: time,
    /// seat acceleration, travel, tyre force, damper force.
    fn solve(&self, h: f64, duration: f64, every: usize) -> Vec<[f64; 5]> {
        let mut s = [0.0; 6];
        let n = (duration / h).round() as usize;
        let mut out = vec![];
        for k in 0..=n {
            let t = k as f64 * h;
            if k % every == 0 {
                let f = self.forces(t, &s);
                out.push([t, self.rate(t, &s)[5], f[1], f[0], f[2]]);
            }
            let add = |a: &[f64; 6], b: &[f64; 6], c: f64| std::array::from_fn(|i| a[i] + c * b[i]);
            let k1 = self.rate(t, &s);
            let k2 = self.rate(t + h / 2.0, &add(&s, &k1, h / 2.0));
            let k3 = self.rate(t + h / 2.0, &add(&s, &k2, h / 2.0));
            let k4 = self.rate(t + h, &add(&s, &k3, h));
            s = std::array::from_fn(|i| {
                s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i])
            });
        }
        out
    }
}

fn channel<'a>(sim: &'a Simulation, name: &str) -> &'a [f64] {
    &sim.channels.iter().find(|c| c.0 == name).unwrap_or_else(|| panic!("no channel {name}")).2
}

/// The largest error of each channel (seat acceleration, travel, tyre force, damper force)
/// against the reference at the simulation's samples, over the reference's peak.
fn errors(sim: &Simulation, reference: &[[f64; 5]], every: usize) -> [f64; 4] {
    let names = ["seat_accel", "suspension_travel", "tyre_force", "damper_force"];
    std::array::from_fn(|c| {
        let ours = channel(sim, names[c]);
        let peak = reference.iter().map(|r| r[c + 1].abs()).fold(0.0, f64::max);
        let worst = ours
            .iter()
            .enumerate()
            .map(|(k, v)| (v - reference[k * every][c + 1]).abs())
            .fold(0.0, f64::max);
        worst / peak
    })
}

#[test]
fn the_quarter_car_through_a_bump_matches_a_fine_runge_kutta_solution() {
    // a 60 mm × 0.5 m bump at 8 m/s: the tyre leaves the road and the bump stop is struck
    let (speed, duration) = (8.0, 1.5);
    let road = bump(0.06, 0.5, 0.002, 14.0);
    let v = vehicle("quarter-car-nonlinear");
    let rk = QuarterCar { road: road.clone(), speed };
    // the reference at 10 µs, checked against itself at 20 µs
    let reference = rk.solve(1e-5, duration, 1);
    let coarse = rk.solve(2e-5, duration, 1);
    for c in 1..5 {
        let peak = reference.iter().map(|r| r[c].abs()).fold(0.0, f64::max);
        let gap = coarse.iter().zip(reference.iter().step_by(2)).map(|(a, b)| (a[c] - b[c]).abs());
        assert!(gap.fold(0.0, f64::max) < 1e-5 * peak, "the reference has not converged");
    }
    let mut last = [f64::INFINITY; 4];
    for dt in [2e-3, 1e-3, 5e-4] {
        let sim = simulate(&v, &road, &SimSettings::new(speed, dt, Some(duration))).unwrap();
        let every = (dt / 1e-5).round() as usize;
        let err = errors(&sim, &reference, every);
        eprintln!("dt = {dt}: errors over peak (seat, travel, tyre, damper) {err:?}");
        for (c, e) in err.iter().enumerate() {
            assert!(*e < last[c], "dt = {dt}: channel {c} error {e} not below {}", last[c]);
        }
        last = err;
        if dt <= 1e-3 {
            assert!(err.iter().all(|e| *e < 5e-3), "dt = {dt}: errors {err:?} over 0.5 % of peak");
        }
        // the run exercises every law: lift-off and the bump stop
        assert!(channel(&sim, "contact").contains(&0.0), "the wheel never lifts");
        assert!(channel(&sim, "bump_stop_force").iter().any(|f| *f > 0.0), "no bump-stop contact");
    }
}

/// The full vehicle of `fixtures/vehicles/full-vehicle-nonlinear.toml` about static
/// equilibrium, integrated by RK4: the linear elements from the assembled explicit-form
/// matrices (M, C, K, K_r over the 10 DOFs and 4 Maxwell nodes; `ride_model`'s assembly is
/// tested on its own, and its dampers carry the curves' secants c_eq), the laws written out
/// here corner by corner from the geometry as corrections to that linear model, and each
/// Maxwell node's rate found by inverting its damper curve: F(ṅ − ż_hub) = k_d·(z_top − z_node).
struct FullVehicle {
    sys: ride_model::System,
    fv: ride_model::FullVehicle,
    loads: [f64; 4],
    minv: ride_model::Matrix<f64>,
    road: Profile,
    speed: f64,
}

/// The inverse of a strictly rising table: the x at which it reaches `y`.
fn inverse(x: &[f64], y: &[f64], target: f64) -> f64 {
    table(y, x, target)
}

impl FullVehicle {
    fn new(v: &Vehicle, road: Profile, speed: f64) -> Self {
        let fv = v.as_full_vehicle("test", "model").unwrap().clone();
        let sys = fv.assemble(ride_model::MaxwellForm::Explicit).unwrap();
        let mass = ride_model::Matrix::from_fn(10, 10, |i, j| sys.mass()[(i, j)]);
        let minv = ride_solver::inverse(&mass).unwrap();
        let loads = fv.static_tyre_loads().unwrap();
        Self { sys, fv, loads, minv, road, speed }
    }

    /// Corner w's (name, x, y, axle params) in input order FL, RL, RR, FR.
    fn corner(&self, w: usize) -> (f64, f64, &ride_model::Axle) {
        let p = self.fv.params();
        let g = &p.geometry;
        let (xf, xr, yl, yr) =
            (g.cg_to_front_axle, -g.cg_to_rear_axle, g.cg_to_left_wheels, -g.cg_to_right_wheels);
        [(xf, yl, &p.front), (xr, yl, &p.rear), (xr, yr, &p.rear), (xf, yr, &p.front)][w]
    }

    fn road(&self, t: f64, w: usize) -> f64 {
        let lag = if w == 1 || w == 2 { self.fv.params().geometry.wheelbase() } else { 0.0 };
        let x = t * self.speed - lag;
        let d = &self.road.distance;
        if x <= d[0] {
            return self.road.left[0];
        }
        let i = d.partition_point(|p| *p <= x).min(d.len() - 1);
        let z = &self.road.left;
        z[i - 1] + (z[i] - z[i - 1]) * (x - d[i - 1]) / (d[i] - d[i - 1])
    }

    /// State: 10 positions, 10 velocities, 4 node positions. Returns the rate, and per corner
    /// (travel, dynamic tyre force), and the seat acceleration.
    fn rate(&self, t: f64, s: &[f64; 24]) -> ([f64; 24], [(f64, f64); 4]) {
        let (q, v, n) = (&s[..10], &s[10..20], &s[20..]);
        let mut force = [0.0; 10];
        let mut node_rate = [0.0; 4];
        let mut out = [(0.0, 0.0); 4];
        let (k, c, kr) = (self.sys.stiffness(), self.sys.damping(), self.sys.road_stiffness());
        let u: [f64; 4] = std::array::from_fn(|w| self.road(t, w));
        for w in 0..4 {
            let (x, y, axle) = self.corner(w);
            let hub = 6 + w;
            let top = q[3] - x * q[4] + y * q[5];
            let travel = top - q[hub];
            let curve = axle.damper.as_ref().unwrap();
            let kd = axle.top_mount_stiffness.unwrap();
            let c_eq = self.fv.damping(if w == 0 || w == 3 { 0 } else { 1 });
            // the node: the damper carries what the top mount carries
            let mount = kd * (top - n[w]);
            let vd = inverse(&curve.velocity, &curve.force, mount);
            node_rate[w] = v[hub] + vd;
            // the damper's tension pulls the hub up: F(v_d), of which the matrices carry c_eq·v_d
            let mut on_hub = mount - c_eq * vd;
            let mut on_top = 0.0;
            let bump = axle.bump_stop.as_ref().unwrap();
            if -travel > bump.clearance {
                let b = table(&bump.deflection, &bump.force, -travel - bump.clearance);
                on_hub -= b;
                on_top += b;
            }
            let rebound = axle.rebound_stop.as_ref().unwrap();
            if travel > rebound.clearance {
                let r = table(&rebound.deflection, &rebound.force, travel - rebound.clearance);
                on_hub += r;
                on_top -= r;
            }
            // the tyre never pulls: the matrices carry k_t·(u − z_hub)
            let linear = axle.tyre_stiffness * (u[w] - q[hub]);
            let tyre = linear.max(-self.loads[w]);
            on_hub += tyre - linear;
            force[hub] += on_hub;
            force[3] += on_top;
            force[4] -= x * on_top;
            force[5] += y * on_top;
            out[w] = (travel, tyre);
        }
        // the linear model over the DOFs and the nodes
        for i in 0..10 {
            for j in 0..14 {
                let (pos, vel) = if j < 10 { (q[j], v[j]) } else { (n[j - 10], node_rate[j - 10]) };
                force[i] -= k[(i, j)] * pos + c[(i, j)] * vel;
            }
            for w in 0..4 {
                force[i] += kr[(i, w)] * u[w];
            }
        }
        let mut rate = [0.0; 24];
        rate[..10].copy_from_slice(v);
        for i in 0..10 {
            rate[10 + i] = (0..10).map(|j| self.minv[(i, j)] * force[j]).sum();
        }
        rate[20..].copy_from_slice(&node_rate);
        (rate, out)
    }
}

/// RK4 over a [`FullVehicle`] with step `h` for `duration` s: per step, the time, the seat
/// acceleration, and per corner (travel, dynamic tyre force).
/// One sample of the full-vehicle reference: time (s), seat acceleration (m/s²), and per
/// corner (travel m, dynamic tyre force N).
type FullSample = (f64, f64, [(f64, f64); 4]);

fn solve_full(m: &FullVehicle, h: f64, duration: f64) -> Vec<FullSample> {
    let mut s = [0.0; 24];
    let n = (duration / h).round() as usize;
    let mut out = Vec::with_capacity(n + 1);
    let add = |a: &[f64; 24], b: &[f64; 24], c: f64| std::array::from_fn(|i| a[i] + c * b[i]);
    for k in 0..=n {
        let t = k as f64 * h;
        let (k1, corners) = m.rate(t, &s);
        out.push((t, k1[10], corners));
        let k2 = m.rate(t + h / 2.0, &add(&s, &k1, h / 2.0)).0;
        let k3 = m.rate(t + h / 2.0, &add(&s, &k2, h / 2.0)).0;
        let k4 = m.rate(t + h, &add(&s, &k3, h)).0;
        s = std::array::from_fn(|i| s[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]));
    }
    out
}

#[test]
fn the_full_vehicle_through_a_bump_matches_a_fine_runge_kutta_solution() {
    // a 60 mm × 0.5 m bump on both tracks at 8 m/s: every corner strikes its bump stop and
    // every wheel leaves the road
    // the reference at 20 µs differs from itself at 10 µs by 5e-8 (seat acceleration) and
    // 1.1e-7 (tyre force) of the peak (measured once; the quarter car's test checks its own)
    let (speed, duration, h) = (8.0, 1.2, 2e-5);
    let road = bump(0.06, 0.5, 0.002, 14.0);
    let v = vehicle("full-vehicle-nonlinear");
    let reference = solve_full(&FullVehicle::new(&v, road.clone(), speed), h, duration);
    let names = |w: usize| ["fl", "rl", "rr", "fr"][w];
    let mut last = f64::INFINITY;
    for dt in [2e-3, 1e-3, 5e-4] {
        let sim = simulate(&v, &road, &SimSettings::new(speed, dt, Some(duration))).unwrap();
        let every = (dt / h).round() as usize;
        let mut worst = 0.0_f64;
        let mut check = |ours: &[f64], theirs: &dyn Fn(usize) -> f64, what: &str| {
            let peak = (0..reference.len()).map(|k| theirs(k).abs()).fold(0.0, f64::max);
            let err = ours
                .iter()
                .enumerate()
                .map(|(k, v)| (v - theirs(k * every)).abs())
                .fold(0.0, f64::max)
                / peak;
            if dt <= 1e-3 {
                assert!(err < 5e-3, "dt = {dt}: {what} off by {err} of its peak");
            }
            worst = worst.max(err);
        };
        check(channel(&sim, "seat_accel"), &|k| reference[k].1, "seat_accel");
        for w in 0..4 {
            let travel = format!("suspension_travel_{}", names(w));
            let tyre = format!("tyre_force_{}", names(w));
            check(channel(&sim, &travel), &|k| reference[k].2[w].0, &travel);
            check(channel(&sim, &tyre), &|k| reference[k].2[w].1, &tyre);
            assert!(channel(&sim, &format!("contact_{}", names(w))).contains(&0.0));
            let stop = channel(&sim, &format!("bump_stop_force_{}", names(w)));
            assert!(stop.iter().any(|f| *f > 0.0), "no bump-stop contact at {}", names(w));
        }
        eprintln!("dt = {dt}: worst error over peak {worst}");
        assert!(worst < last, "dt = {dt}: {worst} not below {last}");
        last = worst;
    }
}

#[test]
fn linear_laws_give_the_linear_model() {
    // a damper "curve" that is the linear damper, stops out of reach and a tyre that never
    // lifts (a 5 mm, 4 m sine at 15 m/s) give the linear model with its bilateral tyre, to
    // 1e-9 of each channel's peak
    let road = {
        let n = 3001;
        let distance: Vec<f64> = (0..n).map(|i| i as f64 * 0.01).collect();
        let left: Vec<f64> = distance.iter().map(|x| 0.005 * (2.0 * PI * x / 4.0).sin()).collect();
        Profile { right: left.iter().map(|z| -z).collect(), left, distance }
    };
    let far = "clearance = 1.0\ndeflection = [0.0, 0.01]\nforce = [0.0, 1000.0]\n";
    for (name, tables) in [
        ("quarter-car-maxwell", vec![("suspension", 2000.0)]),
        ("full-vehicle", vec![("front", 4000.0), ("rear", 2000.0)]),
    ] {
        let text = std::fs::read_to_string(fixture(name)).unwrap();
        // the corners' `damping` lines go; the seat's (200, 300 N·s/m) stay
        let mut curved: String = text
            .lines()
            .filter(|l| !(l.starts_with("damping = 2000.0") || l.starts_with("damping = 4000.0")))
            .map(|l| format!("{l}\n"))
            .collect();
        for (t, c) in &tables {
            curved.push_str(&format!(
                "\n[{t}.damper]\nvelocity = [-1.0, 0.0, 2.0]\nforce = [{}, 0.0, {}]\n\
                 [{t}.bump_stop]\n{far}[{t}.rebound_stop]\n{far}",
                -c,
                2.0 * c
            ));
        }
        let nonlinear =
            VehicleDoc::parse(&curved, Path::new("curved.toml")).unwrap().build().unwrap();
        assert!(nonlinear.is_nonlinear(), "{name}: the curves were not read");
        let linear = vehicle(name);
        let s = SimSettings::new(15.0, 1e-3, Some(4.0));
        let a = simulate(&nonlinear, &road, &s).unwrap();
        let b = simulate(&linear, &road, &SimSettings { linear_tyre: true, ..s }).unwrap();
        for (name, _, x, _) in &b.channels {
            let y = channel(&a, name);
            let peak = x.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let worst = x.iter().zip(y).map(|(p, q)| (p - q).abs()).fold(0.0, f64::max);
            assert!(worst <= 1e-9 * peak, "{name}: {worst} of {peak}");
        }
        assert!(
            channel(&a, &a.channels.last().unwrap().0).iter().all(|c| *c > 0.5),
            "a wheel lifted"
        );
    }
}

#[test]
fn statistical_linearisation_matches_a_long_simulation_on_a_class_c_road() {
    // the digressive quarter car without its stops, on a class C road at 20 m/s (seed 7,
    // 2 km: a 99 s record), the tyre kept bilateral: only the damper curve is nonlinear
    use ride::random_road::{RoadSettings, linearise};
    use ride_road::spectrum::{Iso8608, RoadClass};
    let mut doc = VehicleDoc::read(&fixture("quarter-car-nonlinear")).unwrap();
    assert!(doc.remove("suspension.bump_stop") && doc.remove("suspension.rebound_stop"));
    let v = doc.build().unwrap();
    let road = Iso8608::class(RoadClass::C);
    let left = ride_road::profile::generate(&road, 2000.0, 0.05, 7).unwrap();
    let distance = (0..left.len()).map(|i| i as f64 * 0.05).collect();
    let p = Profile { distance, right: left.clone(), left };
    let s = SimSettings { linear_tyre: true, ..SimSettings::new(20.0, 1e-3, Some(99.0)) };
    let sim = simulate(&v, &p, &s).unwrap();
    let a_w = sim.summary(None).unwrap().seat_accel.unwrap().a_w;
    let travel = channel(&sim, "suspension_travel");
    let travel_rms = (travel.iter().map(|x| x * x).sum::<f64>() / travel.len() as f64).sqrt();
    // the rebound-stiff damper jacks the body down (−1.7 mm): a mean the zero-mean Gaussian
    // linearisation does not have; its fluctuation is the standard deviation
    let mean = travel.iter().sum::<f64>() / travel.len() as f64;
    let travel_sd = (travel_rms * travel_rms - mean * mean).sqrt();
    let rs = RoadSettings::new(road, 20.0);
    let (r, lin) = linearise::statistical(&v, &rs).unwrap().unwrap();
    let rr = r.channel("suspension_travel").unwrap().rms;
    let (e_aw, e_travel) = (r.seat_accel_rms_wk / a_w - 1.0, rr / travel_rms - 1.0);
    let e_sd = rr / travel_sd - 1.0;
    // the secant at 0.1 m/s, for comparison
    let secant = ride::random_road::road_response(&v, &rs).unwrap();
    let e_secant = secant.seat_accel_rms_wk / a_w - 1.0;
    eprintln!(
        "a_w {a_w} travel {travel_rms} (mean {mean}): statistical {e_aw:+.4} {e_travel:+.4} \
         (sd {e_sd:+.4}; {} iterations, c_eq {:?}), secant {e_secant:+.4}",
        lin.iterations, lin.c_eq
    );
    assert!(e_aw.abs() < 0.03 && e_travel.abs() < 0.03, "{e_aw} {e_travel}");
    assert!(e_sd.abs() < 0.01 && e_secant.abs() > 2.0 * e_aw.abs(), "{e_sd} {e_secant}");
    assert!(
        lin.iterations > 1 && (lin.c_eq["suspension"] - lin.c_secant["suspension"]).abs() > 1.0
    );
}

/// Passivity, on the nonlinear step itself (`ride::simulate::nonlinear`).
mod energy {
    use ride::simulate::NonlinearHold;
    use ride::simulate::nonlinear::Workspace;
    use ride::vehicle::{Override, VehicleDoc};
    use ride_model::{LawKind, MaxwellForm};

    /// ∫ of a stop's force from contact to `travel` (m): trapezoids on 2000 sub-intervals,
    /// exact on each piece of the piecewise-linear law.
    fn stop_energy(s: &ride_model::laws::CheckedStop, travel: f64) -> f64 {
        let n = 2000;
        let d = travel - s.clearance;
        if d <= 0.0 {
            return 0.0;
        }
        (0..n)
            .map(|i| {
                let (a, b) = (d * i as f64 / n as f64, d * (i + 1) as f64 / n as f64);
                0.5 * (s.eval(s.clearance + a).0 + s.eval(s.clearance + b).0) * (b - a)
            })
            .sum()
    }

    #[test]
    fn with_the_road_flat_the_energy_never_rises() {
        // the nonlinear quarter car, Kelvin-Voigt and Maxwell, released with the body 9 cm
        // above static equilibrium: the rebound stop is struck, the wheel leaves the road and
        // comes down on the bump stop; the road stays flat
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/vehicles/quarter-car-nonlinear.toml");
        for top_mount in [None, Some(1.6e5)] {
            let mut doc = VehicleDoc::read(&path).unwrap();
            if let Some(k) = top_mount {
                doc.set(&Override::number("suspension.top_mount_stiffness", k)).unwrap();
            }
            let v = doc.build().unwrap();
            let sys = v.system(MaxwellForm::Explicit).unwrap();
            let fo = ride_model::first_order(&sys).unwrap();
            let laws = v.laws(&sys, false).unwrap();
            let hold = NonlinearHold::new(&fo, &sys, laws, 1e-3).unwrap();
            let (ns, nq) = (hold.first_order_states(), fo.q.len());
            let mut x = vec![0.0; hold.state_len()];
            x[1] = 0.09; // body
            let u = [0.0];
            let mut ws = Workspace::default();
            hold.start(&mut ws, 0.0, &mut x, &u, &u).unwrap();
            let energy = |x: &[f64]| {
                // positions of every DOF (the nodes last), velocities of the massed ones
                let mut pos = vec![0.0; sys.dofs().len()];
                for (j, &d) in fo.q.iter().enumerate() {
                    pos[d] = x[j];
                }
                for (j, &d) in fo.r.iter().enumerate() {
                    pos[d] = x[2 * nq + j];
                }
                let (m, k) = (sys.mass(), sys.stiffness());
                let n = pos.len();
                let mut e = 0.0;
                for i in 0..n {
                    for j in 0..n {
                        e += 0.5 * k[(i, j)] * pos[i] * pos[j];
                    }
                }
                for (i, &di) in fo.q.iter().enumerate() {
                    for (j, &dj) in fo.q.iter().enumerate() {
                        e += 0.5 * m[(di, dj)] * x[nq + i] * x[nq + j];
                    }
                }
                for law in hold.laws() {
                    let ext: f64 = law.h.iter().zip(&pos).map(|(h, p)| h * p).sum();
                    e += match &law.kind {
                        LawKind::BumpStop(s) => stop_energy(s, -ext),
                        LawKind::ReboundStop(s) => stop_energy(s, ext),
                        // past lift-off the tyre's tension stays at its static load W: its
                        // energy W·e − W²/2k, of which K holds ½k·e²
                        LawKind::Tyre { load, k, .. } if ext > load / k => {
                            -0.5 * k * (ext - load / k).powi(2)
                        }
                        _ => 0.0,
                    };
                }
                e
            };
            let e0 = energy(&x);
            let mut next = x.clone();
            let mut last = e0;
            let mut worst_rise = 0.0_f64;
            let (mut lifted, mut bumped) = (false, false);
            for k in 0..3000 {
                hold.step_at(&mut ws, k as f64 * 1e-3, &x, &u, &u, &mut next).unwrap();
                std::mem::swap(&mut x, &mut next);
                let e = energy(&x);
                worst_rise = worst_rise.max(e - last);
                last = e;
                for (i, law) in hold.laws().iter().enumerate() {
                    let f = x[ns + i];
                    lifted |= matches!(law.kind, LawKind::Tyre { .. }) && f < 0.0;
                    bumped |= matches!(law.kind, LawKind::BumpStop(_)) && f < 0.0;
                }
            }
            assert!(lifted && bumped, "the run must lift the wheel and strike the bump stop");
            assert!(last < 1e-3 * e0, "{top_mount:?}: {last} J left of {e0} J");
            assert!(worst_rise <= 1e-9 * e0, "{top_mount:?}: the energy rose by {worst_rise} J");
        }
    }
}
