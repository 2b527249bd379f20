//! The exponential integral in the form the band integrals need: g(ζ) = e^ζ·E₁(ζ) on the
//! principal branch ([`exp_e1`]) and continued across the negative real axis
//! ([`exp_e1_left`]), for the delayed integrals of [`crate::BandIntegrals`].

use crate::C64;
use std::f64::consts::PI;

/// Euler–Mascheroni constant γ.
const EULER_GAMMA: f64 = 0.577_215_664_901_532_9;

/// g(ζ) = e^ζ·E₁(ζ) on the principal branch (|arg ζ| < π; on the negative real axis, the limit
/// from above), for ζ ≠ 0.
///
/// Three regimes, each accurate to about 1e-13 relative (tests compare them where they
/// overlap, and against quadrature): the power series of E₁ for |ζ| < 2 and near the negative
/// real axis (|ζ| + Re ζ < 10, where its terms do not cancel), the asymptotic series
/// Σ (−1)^k k!/ζ^(k+1) for |ζ| ≥ 40, and the continued fraction
/// 1/(ζ + 1 − 1²/(ζ + 3 − 2²/(ζ + 5 − …))) elsewhere.
pub fn exp_e1(z: C64) -> C64 {
    let r = crate::modulus(z);
    if r >= 40.0 {
        asymptotic(z)
    } else if r < 2.0 || (z.re < 0.0 && r + z.re < 10.0) {
        z.exp() * e1_series(z)
    } else {
        continued_fraction(z)
    }
}

/// E₁(ζ) = −γ − Log ζ − Σ_{k≥1} (−ζ)^k/(k·k!), principal Log (arg in (−π, π]).
fn e1_series(z: C64) -> C64 {
    let mut term = C64::new(1.0, 0.0);
    let mut sum = C64::new(0.0, 0.0);
    for k in 1..400 {
        let inv = 1.0 / k as f64;
        term *= -z * inv;
        let add = term * inv;
        sum += add;
        if add.norm_sqr() <= 1e-34 * sum.norm_sqr() {
            break;
        }
    }
    let log = if z.im == 0.0 && z.re < 0.0 { C64::new((-z.re).ln(), PI) } else { z.ln() };
    -EULER_GAMMA - log - sum
}

/// Σ (−1)^k k!/ζ^(k+1), summed while its terms fall.
fn asymptotic(z: C64) -> C64 {
    let inv = 1.0 / z;
    let mut term = inv;
    let mut sum = term;
    for k in 1..200 {
        let next = -term * (k as f64) * inv;
        let n2 = next.norm_sqr();
        if n2 >= term.norm_sqr() || n2 <= 1e-34 * sum.norm_sqr() {
            break;
        }
        term = next;
        sum += term;
    }
    sum
}

/// e^ζ·E₁(ζ) by the even continued fraction 1/T, T = b₁ + a₂/(b₂ + a₃/(b₃ + …)) with
/// b_n = ζ + 2n − 1 and a_n = −(n − 1)², T's convergents A_n/B_n by the fundamental (Wallis)
/// recurrence A_n = b_n·A_{n−1} + a_n·A_{n−2} (and B_n alike), which needs no division per
/// step, rescaled before it overflows. The convergents are those of the modified Lentz method;
/// they are compared every second step and stop once they move by less than 1e-15 relative.
fn continued_fraction(z: C64) -> C64 {
    let (mut a_prev, mut a_cur) = (C64::new(1.0, 0.0), z + 1.0);
    let (mut b_prev, mut b_cur) = (C64::new(0.0, 0.0), C64::new(1.0, 0.0));
    let mut last = b_cur / a_cur;
    let mut n = 2;
    while n < 2000 {
        for _ in 0..2 {
            let nf = n as f64;
            let (a, b) = (-(nf - 1.0) * (nf - 1.0), z + (2.0 * nf - 1.0));
            (a_prev, a_cur) = (a_cur, b * a_cur + a_prev * a);
            (b_prev, b_cur) = (b_cur, b * b_cur + b_prev * a);
            n += 1;
        }
        let scale = a_cur.norm_sqr();
        if scale > 1e200 {
            let k = 1.0 / scale.sqrt();
            (a_prev, a_cur, b_prev, b_cur) = (a_prev * k, a_cur * k, b_prev * k, b_cur * k);
        }
        let f = b_cur / a_cur;
        if (f - last).norm_sqr() <= 1e-30 * f.norm_sqr() {
            return f;
        }
        last = f;
    }
    last
}

/// g on the branch continued across the negative real axis from above: for Re ζ < 0 and
/// Im ζ < 0 it is the principal value minus 2πi·e^ζ, so that it is continuous on every vertical
/// line of the left half-plane.
pub(crate) fn exp_e1_left(z: C64) -> C64 {
    let g = exp_e1(z);
    if z.re < 0.0 && z.im < 0.0 { g - C64::new(0.0, 2.0 * PI) * z.exp() } else { g }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::band::tests::simpson;

    #[test]
    fn the_three_regimes_of_g_agree_where_they_meet() {
        // each pair evaluated by two regimes at the same point
        let pts = [
            C64::new(3.0, 4.0),
            C64::new(-3.0, 9.0),
            C64::new(-6.0, -12.0),
            C64::new(-1.0, -1.5),
            C64::new(-30.0, 25.0),
            C64::new(2.5, 0.0),
        ];
        for z in pts {
            let cf = continued_fraction(z);
            let series = z.exp() * e1_series(z);
            assert!((cf - series).norm() < 1e-11 * cf.norm(), "{z}: {cf} vs {series}");
        }
        for z in [C64::new(-25.0, 32.0), C64::new(30.0, 27.0), C64::new(0.0, 40.5)] {
            let (cf, asy) = (continued_fraction(z), asymptotic(z));
            assert!((cf - asy).norm() < 1e-13 * cf.norm(), "{z}: {cf} vs {asy}");
        }
    }

    #[test]
    fn g_is_the_exponential_integral() {
        // E₁(x) = ∫_1^∞ e^(−x t)/t dt for Re x > 0; g = e^x E₁(x) = ∫_0^∞ e^(−u)/(u + x) du,
        // computed here in u = v/(1 − v)
        for z in [C64::new(0.7, 0.3), C64::new(5.0, -8.0), C64::new(0.2, 15.0)] {
            let f = |v: f64, part: fn(C64) -> f64| {
                if v >= 1.0 {
                    return 0.0;
                }
                let u = v / (1.0 - v);
                part((-u).exp() / (u + z) / ((1.0 - v) * (1.0 - v)))
            };
            let re = simpson(|v| f(v, |c| c.re), 0.0, 1.0, 200_000);
            let im = simpson(|v| f(v, |c| c.im), 0.0, 1.0, 200_000);
            let g = exp_e1(z);
            assert!((g - C64::new(re, im)).norm() < 1e-9 * g.norm(), "{z}: {g} vs {re}+{im}i");
        }
    }
}
