//! The wheel map, its pseudo-inverse and residual; ISO 8608 spectra; generated profiles.
#![allow(clippy::needless_range_loop)] // matrix entries read best with indices
#![allow(clippy::unwrap_used, clippy::expect_used)] // tests: a panic is the failure report

use num_complex::Complex64 as C64;
use proptest::prelude::*;
use ride_road::RoadError;
use ride_road::profile::{generate, welch};
use ride_road::spectrum::*;
use ride_road::wheel_map::{WARP, WheelMap};

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol
}

#[test]
fn pseudo_inverse_equals_the_closed_form() {
    // orthogonal columns: A⁺ = diag(1/4, 1/b², 1/a²)·Aᵀ
    let (a, b) = (1.52, 2.71);
    let m = WheelMap::new(a, b).unwrap();
    let scale = [0.25, 1.0 / (b * b), 1.0 / (a * a)];
    for i in 0..3 {
        for j in 0..4 {
            let closed = scale[i] * m.matrix()[(j, i)];
            assert!(close(m.pseudo_inverse()[(i, j)], closed, 1e-14), "({i},{j})");
        }
    }
}

#[test]
fn pure_patterns_decompose_to_themselves_and_warp_is_all_residual() {
    let m = WheelMap::new(1.5, 2.6).unwrap();
    for (h, p, r) in [(0.02, 0.0, 0.0), (0.0, 0.01, 0.0), (0.0, 0.0, 0.03)] {
        let d = m.decompose(m.compose(h, p, r));
        assert!(close(d.heave, h, 1e-15) && close(d.pitch, p, 1e-15) && close(d.roll, r, 1e-15));
        assert!(d.residual_norm < 1e-15);
    }
    // eq. (10) signs: pitch lowers the front, roll raises the left
    let x = m.compose(0.0, 0.1, 0.0);
    assert!(x[0] < 0.0 && x[3] < 0.0 && x[1] > 0.0 && x[2] > 0.0);
    let x = m.compose(0.0, 0.0, 0.1);
    assert!(x[0] > 0.0 && x[1] > 0.0 && x[2] < 0.0 && x[3] < 0.0);
    let w = WARP.map(|v| 0.04 * v);
    let d = m.decompose(w);
    assert!(d.heave.abs() < 1e-16 && d.pitch.abs() < 1e-16 && d.roll.abs() < 1e-16);
    for (r, x) in d.residual.iter().zip(&w) {
        assert!(close(*r, *x, 1e-16));
    }
}

fn c(a: f64, b: f64) -> C64 {
    C64::new(a, b)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(128))]

    #[test]
    fn pinv_is_a_left_inverse(a in 0.5..3.0f64, b in 1.0..5.0f64) {
        let m = WheelMap::new(a, b).unwrap();
        let pa = m.pseudo_inverse().matmul(m.matrix());
        for i in 0..3 { for j in 0..3 {
            let expected = if i == j { 1.0 } else { 0.0 };
            prop_assert!(close(pa[(i, j)], expected, 1e-13), "A⁺A[{}][{}] = {}", i, j, pa[(i, j)]);
        }}
    }

    #[test]
    fn composition_inverts_decomposition_on_the_range(a in 0.5..3.0f64, b in 1.0..5.0f64, y in prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), 3)) {
        let m = WheelMap::new(a, b).unwrap();
        let x = m.compose_complex(c(y[0].0, y[0].1), c(y[1].0, y[1].1), c(y[2].0, y[2].1));
        let d = m.decompose_complex(x);
        prop_assert!((d.heave - c(y[0].0, y[0].1)).norm() < 1e-13);
        prop_assert!((d.pitch - c(y[1].0, y[1].1)).norm() < 1e-13);
        prop_assert!((d.roll - c(y[2].0, y[2].1)).norm() < 1e-13);
        prop_assert!(d.residual_norm < 1e-13);
    }

    #[test]
    fn residual_is_orthogonal_to_the_range_and_reconstructs(a in 0.5..3.0f64, b in 1.0..5.0f64, x in prop::collection::vec((-1.0..1.0f64, -1.0..1.0f64), 4)) {
        let m = WheelMap::new(a, b).unwrap();
        let xs = [c(x[0].0, x[0].1), c(x[1].0, x[1].1), c(x[2].0, x[2].1), c(x[3].0, x[3].1)];
        let d = m.decompose_complex(xs);
        for col in 0..3 {
            let dot: C64 = (0..4).map(|w| d.residual[w] * m.matrix()[(w, col)]).sum();
            prop_assert!(dot.norm() < 1e-13);
        }
        // the residual is the warp component: parallel to WARP
        let warp: C64 = (0..4).map(|w| xs[w] * WARP[w]).sum();
        for w in 0..4 { prop_assert!((d.residual[w] - warp * WARP[w]).norm() < 1e-13); }
        // nothing is lost: A·y + residual = x
        let back = m.compose_complex(d.heave, d.pitch, d.roll);
        for w in 0..4 { prop_assert!((back[w] + d.residual[w] - xs[w]).norm() < 1e-13); }
    }
}

#[test]
fn class_values_are_the_iso_8608_geometric_means() {
    // ISO 8608 table (fixtures/reference/iso8608-road-classes.md), 1e-6 m³
    let table = [16.0, 64.0, 256.0, 1024.0, 4096.0, 16384.0, 65536.0, 262144.0];
    for (name, v) in ["A", "B", "C", "D", "E", "F", "G", "H"].iter().zip(table) {
        assert!(close(RoadClass::parse(name).unwrap().gd_n0(), v * 1e-6, 1e-18));
    }
    assert!(matches!(RoadClass::parse("Z"), Err(RoadError::UnknownClass(_))));
}

#[test]
fn integrated_velocity_psd_matches_its_closed_form() {
    // w = 2: (2πf)²·G(f) = (2π n0)² Gd(n0) V is flat; its integral over [f1, f2] is that times (f2 − f1)
    let road = Iso8608::class(RoadClass::C);
    let v = 20.0;
    let (f1, f2) = (0.5, 50.0);
    let flat = (2.0 * std::f64::consts::PI * 0.1).powi(2) * 256e-6 * v;
    assert!(close(road.velocity_variance(v, f1, f2), flat * (f2 - f1), 1e-15));
    // and a numerical integration of the temporal PSD agrees
    let n = 200_000;
    let h = (f2 - f1) / n as f64;
    let num: f64 = (0..n)
        .map(|i| {
            let f = f1 + h * (i as f64 + 0.5);
            (2.0 * std::f64::consts::PI * f).powi(2) * road.temporal_psd(f, v) * h
        })
        .sum();
    assert!((num / (flat * (f2 - f1)) - 1.0).abs() < 1e-9);
    // displacement variance in closed form against a numerical integral (w = 2.5)
    let r = Iso8608::new(1e-4, 2.5, 0.02, 2.0).unwrap();
    let m = 400_000;
    let dn = (2.0 - 0.02) / m as f64;
    let var: f64 = (0..m).map(|i| r.spatial_psd(0.02 + dn * (i as f64 + 0.5)) * dn).sum();
    assert!((var / r.displacement_variance() - 1.0).abs() < 1e-6);
}

#[test]
fn generated_profile_matches_its_class_by_welch() {
    let road = Iso8608::class(RoadClass::C);
    let z = generate(&road, 2000.0, 0.05, 7).unwrap();
    let (n, psd) = welch(&z, 0.05, 4096).unwrap();
    // average the ratio estimate/target over octave bands inside the spatial band
    for (lo, hi) in [(0.05, 0.1), (0.1, 0.2), (0.2, 0.4), (0.4, 0.8), (0.8, 1.6)] {
        let (mut s, mut k) = (0.0, 0);
        for (f, p) in n.iter().zip(&psd) {
            if *f >= lo && *f < hi {
                s += p / road.spatial_psd(*f);
                k += 1;
            }
        }
        let ratio = s / k as f64;
        assert!((ratio - 1.0).abs() < 0.1, "band {lo}–{hi} cycles/m: ratio {ratio}");
    }
    // the elevation variance matches the band integral (closed form)
    let var = z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
    assert!((var / road.displacement_variance() - 1.0).abs() < 0.05, "{var}");
    // seeded: the same seed gives the same profile
    assert_eq!(z[..10], generate(&road, 2000.0, 0.05, 7).unwrap()[..10]);
}

#[test]
fn a_generated_profile_has_the_bands_variance_at_any_length() {
    // issue 45: with each harmonic at G_d(n_k)·Δn a 1000 m class C road had 4.7 % more variance
    // than the ISO integral (its lowest harmonic sat on the band's edge and stood for half a bin
    // below it). With each harmonic carrying its bin's power the amplitudes are fixed and the
    // phases random, so every realisation's variance is Σ P_k = ∫_band G_d dn (closed form),
    // whatever the seed: the spread over seeds printed here is rounding.
    let road = Iso8608::class(RoadClass::C);
    let want = road.displacement_variance();
    for (length, seeds) in [(100.0, 20), (300.0, 20), (1000.0, 20), (10_000.0, 4)] {
        let bias: Vec<f64> = (0..seeds)
            .map(|seed| {
                let z = generate(&road, length, 0.05, seed).unwrap();
                let var = z.iter().map(|v| v * v).sum::<f64>() / z.len() as f64;
                var / want - 1.0
            })
            .collect();
        let mean = bias.iter().sum::<f64>() / bias.len() as f64;
        let sd =
            (bias.iter().map(|b| (b - mean).powi(2)).sum::<f64>() / (bias.len() - 1) as f64).sqrt();
        let half = 1.96 * sd / (bias.len() as f64).sqrt();
        println!("{length} m, {seeds} seeds: variance bias {mean:+.2e} ± {half:.1e} (95 %)");
        // within 0.5 % asked; the bins make it exact to rounding
        assert!(bias.iter().all(|b| b.abs() < 1e-9), "{length} m: {bias:?}");
    }
}

#[test]
fn bad_road_input_is_an_error() {
    assert!(WheelMap::new(0.0, 2.6).is_err());
    assert!(WheelMap::new(1.5, f64::NAN).is_err());
    assert!(wheelbase_delay(2.6, 0.0).is_err());
    assert!(matches!(Iso8608::new(1e-4, 2.0, 2.0, 1.0), Err(RoadError::Band(_))));
    assert!(Iso8608::new(f64::NAN, 2.0, 0.01, 1.0).is_err());
    assert!(
        generate(&Iso8608::class(RoadClass::A), 10.0, 1.0, 0).is_err(),
        "dx too coarse for the band"
    );
}
