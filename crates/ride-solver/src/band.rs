//! Exact band integrals of rational spectra: the closed form of an r.m.s. over a frequency band.
//!
//! A response to white noise through a rational transfer function has a rational PSD, so its
//! mean square over a band [ω_a, ω_b] is an integral of a rational function, and a response fed by
//! two inputs τ apart (the rear wheels of a vehicle) adds integrals of a rational function times
//! e^(jωτ). Both have closed forms in the pole–residue form
//!
//! ```text
//! A(s) = d_A + Σ_k α_k / (s − p_k),   B(s) = d_B + Σ_k β_k / (s − p_k)   (Re p_k < 0)
//! ```
//!
//! on the poles they share. With u = jω, A(u)·conj(B(u)) splits into the poles p_k with residues
//! α_k·conj(B(−p̄_k)) and the mirrored poles with the conjugate residues, so that
//!
//! ```text
//! ∫ Re[A·B̄·e^(jωθ)] dω = Re Σ_k [α_k·conj(B(−p̄_k))·J₊(p_k) + β_k·conj(A(−p̄_k))·J₋(p_k)]
//!                         + Re[d_A·d̄_B·∫ e^(jωθ) dω]
//! ```
//!
//! with J±(p) = ∫ e^(±jωθ)/(jω − p) dω over the band ([`BandIntegrals`]). At θ = 0 both are
//! −j·[Log(jω_b − p) − Log(jω_a − p)], whose argument stays in the right half-plane. For θ > 0 they
//! are differences of g(ζ) = e^ζ·E₁(ζ) (the exponential integral), J₋ in the right half-plane and
//! J₊ in the left one, where E₁ is continued across its cut so that it stays continuous along the
//! band ([`exp_e1`]). Nothing is sampled: the cost is O(N²) per form and O(N) per pair of forms,
//! whatever the band.

use crate::C64;
use crate::dual::Scalar;
use crate::e1::exp_e1;

/// Strictly stable poles shared by the functions of one design, with their mirrors'
/// 1/(−p̄_k − p_l): what every [`PoleForm`] of the design is built on, whatever the band.
///
/// Generic over its [`Scalar`]: on [`crate::Dual`] poles every form and integral built on the set
/// carries its derivative along the poles' own.
#[derive(Debug, Clone)]
pub struct PoleSet<T: Scalar = C64> {
    poles: Vec<T>,
    /// 1/(−p̄_k − p_l), row-major N × N.
    cauchy: Vec<T>,
    /// The index of each pole's conjugate, when every pole is real or has a conjugate in the set
    /// (in value, exactly): what [`PoleSet::real_form`] uses to compute half its mirrors.
    partner: Option<Vec<usize>>,
    /// 1/p_k.
    reciprocals: Vec<T>,
}

/// The band integrals of a [`PoleSet`] over [ω_a, ω_b] with delay θ (module docs).
#[derive(Debug, Clone)]
pub struct BandIntegrals<T: Scalar = C64> {
    /// ω_a, ω_b, rad/s.
    band: (f64, f64),
    theta: f64,
    /// ∫ dω/(jω − p_k).
    j0: Vec<T>,
    /// ∫ e^(jωθ)/(jω − p_k) dω.
    jp: Vec<T>,
    /// ∫ e^(−jωθ)/(jω − p_k) dω.
    jm: Vec<T>,
    /// [∫ dω/(jω), ∫ e^(jωθ)/(jω) dω, ∫ e^(−jωθ)/(jω) dω, ∫ e^(jωθ)/ω² dω]: the pole at 0.
    zero: [C64; 4],
}

/// A function F(s) = d + z/s + Σ_k r_k/(s − p_k) on the poles of a [`PoleSet`], with the
/// mirror conj(F′(−p̄_k)) of its stable part F′ = F − z/s at each pole and F′(0), ready for
/// [`BandIntegrals::cross`].
#[derive(Debug, Clone, PartialEq)]
pub struct PoleForm<T: Scalar = C64> {
    constant: T,
    zero: T,
    residues: Vec<T>,
    mirror: Vec<T>,
    /// F′(0).
    stable_at_zero: T,
    /// r_k/p_k.
    over_pole: Vec<T>,
    /// One past the last nonzero residue: the terms of [`BandIntegrals::cross`] past both
    /// forms' supports are zero.
    support: usize,
    /// The leading poles whose mirrors are computed (all, unless [`PoleSet::real_form_within`]
    /// was told fewer): [`BandIntegrals::cross`] needs each form's mirrors over the other's
    /// support.
    mirrors: usize,
}

impl<T: Scalar> PoleSet<T> {
    /// The set of `poles`, or `None` when a pole is not strictly stable (Re p ≥ 0) or two
    /// poles' mirrors meet (p_k + p̄_l = 0).
    pub fn new(poles: &[T]) -> Option<Self> {
        if poles.iter().any(|p| !(p.value().re < 0.0 && p.value().im.is_finite())) {
            return None;
        }
        let n = poles.len();
        let partner = conjugates(poles);
        let zero = T::from(C64::new(0.0, 0.0));
        let mut cauchy = vec![zero; n * n];
        let one = T::from(C64::new(1.0, 0.0));
        for (k, pk) in poles.iter().enumerate() {
            // with p_k' = p̄_k and p_l' = p̄_l, 1/(−p̄_k' − p_l') = conj(1/(−p̄_k − p_l))
            if let Some(c) = partner.as_ref().filter(|c| c[k] < k) {
                for l in 0..n {
                    cauchy[k * n + l] = cauchy[c[k] * n + c[l]].conj();
                }
                continue;
            }
            for (l, pl) in poles.iter().enumerate() {
                let den = -pk.conj() - *pl;
                if den.value().norm_sqr() == 0.0 {
                    return None;
                }
                cauchy[k * n + l] = one / den;
            }
        }
        let reciprocals = poles.iter().map(|p| one / *p).collect();
        Some(Self { poles: poles.to_vec(), cauchy, partner, reciprocals })
    }

    /// 1/p_k for each pole: what dividing a form by s multiplies its residues by.
    pub fn reciprocals(&self) -> &[T] {
        &self.reciprocals
    }

    /// The poles.
    pub fn poles(&self) -> &[T] {
        &self.poles
    }

    /// The integrals of the poles over [`lo`, `hi`] rad/s with delay `theta` s, or `None` when
    /// the band is not 0 < lo < hi, θ < 0, or a value is not finite.
    pub fn band(&self, lo: f64, hi: f64, theta: f64) -> Option<BandIntegrals<T>> {
        if !(lo > 0.0 && hi > lo && hi.is_finite() && theta >= 0.0 && theta.is_finite()) {
            return None;
        }
        let poles = &self.poles;
        let j = T::from(C64::new(0.0, 1.0));
        let at = |w: f64| T::from(C64::new(0.0, w));
        let j0 = poles.iter().map(|p| -j * ((at(hi) - *p).ln() - (at(lo) - *p).ln())).collect();
        let (jp, jm) = if theta > 0.0 {
            let e = |w: f64| T::from(C64::from_polar(1.0, w * theta));
            let (e_hi, e_lo) = (e(hi), e(lo));
            let plus = |p: &T| {
                let zeta = |w: f64| -(at(w) - *p) * theta;
                j * (e_hi * zeta(hi).exp_e1_left() - e_lo * zeta(lo).exp_e1_left())
            };
            let minus = |p: &T| {
                let eta = |w: f64| (at(w) - *p) * theta;
                j * (e_hi.conj() * eta(hi).exp_e1() - e_lo.conj() * eta(lo).exp_e1())
            };
            (poles.iter().map(plus).collect(), poles.iter().map(minus).collect())
        } else {
            (Vec::new(), Vec::new())
        };
        let zero = zero_integrals(lo, hi, theta);
        let finite = |z: &C64| z.re.is_finite() && z.im.is_finite();
        let all_finite = |v: &[T]| v.iter().all(|z| finite(&z.value()));
        let out = BandIntegrals { band: (lo, hi), theta, j0, jp, jm, zero };
        let finite_j = [&out.j0, &out.jp, &out.jm].iter().all(|v| all_finite(v));
        (finite_j && out.zero.iter().all(finite)).then_some(out)
    }

    /// The function `constant` + `zero`/s + Σ_k `residues[k]`/(s − p_k) (missing residues are
    /// zero).
    pub fn form(&self, constant: T, zero: T, residues: &[T]) -> PoleForm<T> {
        let n = self.poles.len();
        let mut res = residues.to_vec();
        res.resize(n, T::from(C64::new(0.0, 0.0)));
        let mirror = self
            .cauchy
            .chunks_exact(n.max(1))
            .take(n)
            .map(|row| (constant + row.iter().zip(&res).map(|(k, r)| *k * *r).sum::<T>()).conj())
            .collect();
        self.finish(constant, zero, res, mirror, n)
    }

    /// The form of `constant`, `zero` and the residues `res` (one per pole) with its mirrors:
    /// what [`PoleSet::form`] and [`PoleSet::real_form`] share.
    fn finish(
        &self,
        constant: T,
        zero: T,
        res: Vec<T>,
        mirror: Vec<T>,
        mirrors: usize,
    ) -> PoleForm<T> {
        let over_pole: Vec<T> = res.iter().zip(&self.reciprocals).map(|(r, q)| *r * *q).collect();
        let stable_at_zero = constant - over_pole.iter().copied().sum::<T>();
        let nil = T::from(C64::new(0.0, 0.0));
        let support = res.iter().rposition(|r| *r != nil).map_or(0, |k| k + 1);
        PoleForm {
            constant,
            zero,
            residues: res,
            mirror,
            stable_at_zero,
            over_pole,
            support,
            mirrors,
        }
    }

    /// As [`PoleSet::form`], for a function real on the real axis (F(s̄) = conj F(s)), as every
    /// transfer function of a real system is: the constant and the residue at 0 are taken real,
    /// and the residue of each pole's conjugate is taken as the conjugate of the pole's (the
    /// one of the pair that comes first in the set), so that the form is exactly real. Then
    /// conj F(−p_k) = F(−p̄_k), and each pair's second mirror is the conjugate of its first:
    /// half the O(N²) work of [`PoleSet::form`], and residues known to be zero past the last
    /// given one are skipped. On a set whose poles are not all real or paired it is
    /// [`PoleSet::form`] of the real constant and residue at 0.
    ///
    /// The residues are taken by value (a `Vec` is used in place, a slice copied).
    pub fn real_form(&self, constant: T, zero: T, residues: impl Into<Vec<T>>) -> PoleForm<T> {
        self.real_form_within(constant, zero, residues, self.poles.len())
    }

    /// As [`PoleSet::real_form`], with mirrors at the first `rows` poles only (and their
    /// conjugates): what a form needs when it is only ever crossed with forms whose residues
    /// vanish past `rows`, as a channel's plain forms vanish at the weighting's poles. A cross
    /// with a form that has residues past `rows` is NaN ([`BandIntegrals::cross`]).
    pub fn real_form_within(
        &self,
        constant: T,
        zero: T,
        residues: impl Into<Vec<T>>,
        rows: usize,
    ) -> PoleForm<T> {
        let (constant, zero) = (constant.real_part(), zero.real_part());
        let mut res = residues.into();
        let Some(partner) = &self.partner else { return self.form(constant, zero, &res) };
        let n = self.poles.len();
        let rows = rows.min(n);
        let nil = T::from(C64::new(0.0, 0.0));
        res.resize(n, nil);
        for (k, &c) in partner.iter().enumerate() {
            if c > k {
                res[c] = res[k].conj();
            }
        }
        // the columns past the last nonzero residue add nothing
        let support = res.iter().rposition(|r| *r != nil).map_or(0, |k| k + 1);
        // a pair that `rows` splits is taken whole
        let rows = (0..rows).fold(rows, |m, k| m.max(partner[k] + 1));
        let mut mirror = vec![nil; n];
        for (k, &c) in partner.iter().enumerate().take(rows) {
            mirror[k] = if c < k {
                mirror[c].conj()
            } else {
                let row = &self.cauchy[k * n..k * n + support];
                (constant + row.iter().zip(&res).map(|(k, r)| *k * *r).sum::<T>()).conj()
            };
        }
        self.finish(constant, zero, res, mirror, rows)
    }
}

/// The index of each pole's conjugate (its own for a real pole), matched exactly in value, or
/// `None` when a complex pole has no conjugate in the set.
fn conjugates<T: Scalar>(poles: &[T]) -> Option<Vec<usize>> {
    let mut partner = vec![usize::MAX; poles.len()];
    for k in 0..poles.len() {
        if partner[k] != usize::MAX {
            continue;
        }
        let p = poles[k].value();
        if p.im == 0.0 {
            partner[k] = k;
            continue;
        }
        let l = (k + 1..poles.len())
            .find(|&l| partner[l] == usize::MAX && poles[l].value() == p.conj())?;
        (partner[k], partner[l]) = (l, k);
    }
    Some(partner)
}

impl<T: Scalar> BandIntegrals<T> {
    /// The band (ω_a, ω_b), rad/s.
    pub fn band(&self) -> (f64, f64) {
        self.band
    }

    /// ∫_{ω_a}^{ω_b} Re[A(jω)·conj(B(jω))·e^(jωθ)] dω, with θ the delay of [`PoleSet::band`]
    /// when `delayed` and 0 otherwise. ∫ |A|² dω is `cross(a, a, false)`. The integral is real;
    /// it is returned as a scalar with zero imaginary part, so that a [`crate::Dual`] carries
    /// its derivative.
    pub fn cross(&self, a: &PoleForm<T>, b: &PoleForm<T>, delayed: bool) -> T {
        let c = T::from;
        let delayed = delayed && self.theta > 0.0;
        let (jp, jm) = if delayed { (&self.jp, &self.jm) } else { (&self.j0, &self.j0) };
        let [z0, zp, zm, z2] = self.zero;
        let (zp, zm) = if delayed { (zp, zm) } else { (z0, z0) };
        // each form's mirrors are needed over the other's support
        if a.support > b.mirrors || b.support > a.mirrors {
            return c(C64::new(f64::NAN, 0.0));
        }
        // the stable parts A′·B̄′ (past both supports every term is zero)
        let mut s = c(C64::new(0.0, 0.0));
        let end = a.support.max(b.support).min(self.j0.len());
        if std::ptr::eq(a, b) && !delayed {
            // ∫ |A|²: the two products are one, and x + x is 2x exactly
            for ((r, m), j) in a.residues[..end].iter().zip(&a.mirror).zip(jp.iter()) {
                let t = *r * *m * *j;
                s += t + t;
            }
        } else {
            for k in 0..end {
                s += a.residues[k] * b.mirror[k] * jp[k] + b.residues[k] * a.mirror[k] * jm[k];
            }
        }
        let (lo, hi) = self.band;
        let dd = a.constant * b.constant.conj();
        s += if delayed {
            let t = self.theta;
            let e =
                (C64::from_polar(1.0, hi * t) - C64::from_polar(1.0, lo * t)) / C64::new(0.0, t);
            dd * c(e)
        } else {
            dd * (hi - lo)
        };
        // the poles at 0: conj(B) = conj(B′) − z̄_B/(jω), A′(u)/u = A′(0)/u + Σ (r_k/p_k)/(u − p_k)
        let dot = |w: &[T], j: &[T]| w.iter().zip(j).map(|(x, y)| *x * *y).sum::<T>();
        let nil = c(C64::new(0.0, 0.0));
        if b.zero != nil {
            s -= b.zero.conj() * (a.stable_at_zero * c(zp) + dot(&a.over_pole, jp));
        }
        if a.zero != nil {
            s -= a.zero.conj() * (b.stable_at_zero * c(zm) + dot(&b.over_pole, jm));
            let k = if delayed { z2 } else { C64::new(1.0 / lo - 1.0 / hi, 0.0) };
            s += a.zero * b.zero.conj() * c(k);
        }
        s.real_part()
    }
}

/// The integrals of the pole at 0 over [lo, hi] (the `zero` field of [`BandIntegrals`]): with
/// ∫ e^(jωθ)/ω dω = E₁(−jθa) − E₁(−jθb), ∫ e^(jωθ)/ω² dω = e^(jaθ)/a − e^(jbθ)/b + jθ·∫ e^(jωθ)/ω dω.
fn zero_integrals(lo: f64, hi: f64, theta: f64) -> [C64; 4] {
    let j = C64::new(0.0, 1.0);
    let j0 = -j * (hi / lo).ln();
    if theta == 0.0 {
        return [j0, j0, j0, C64::new(1.0 / lo - 1.0 / hi, 0.0)];
    }
    // e^(±jωθ)·g(∓jθω) = E₁(∓jθω)
    let e1 =
        |w: f64, sign: f64| C64::from_polar(1.0, sign * w * theta) * exp_e1(-sign * j * theta * w);
    let over_w_plus = e1(lo, 1.0) - e1(hi, 1.0);
    let over_w_minus = e1(lo, -1.0) - e1(hi, -1.0);
    let over_w2 = C64::from_polar(1.0 / lo, lo * theta) - C64::from_polar(1.0 / hi, hi * theta)
        + j * theta * over_w_plus;
    [j0, -j * over_w_plus, -j * over_w_minus, over_w2]
}

impl<T: Scalar> PoleForm<T> {
    /// The function's value at `s`.
    pub fn eval(&self, poles: &[T], s: C64) -> T {
        let s = T::from(s);
        let stable: T = poles.iter().zip(&self.residues).map(|(p, r)| *r / (s - *p)).sum();
        self.constant + self.zero / s + stable
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::Dual;

    /// Composite Simpson's rule of `f` over [a, b] on `n` (even) intervals.
    pub(crate) fn simpson(f: impl Fn(f64) -> f64, a: f64, b: f64, n: usize) -> f64 {
        let h = (b - a) / n as f64;
        let mut s = f(a) + f(b);
        for i in 1..n {
            s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    }

    #[test]
    fn the_band_integrals_equal_quadrature() {
        // J±(p) and J0(p) for poles near and far from the band, against Simpson on 4e5 intervals
        let poles = [
            C64::new(-2.0, 7.5),
            C64::new(-2.0, -7.5),
            C64::new(-40.0, 60.0),
            C64::new(-0.3, 150.0),
            C64::new(-90.0, 0.0),
        ];
        let (lo, hi, theta) = (3.0, 350.0, 0.125);
        let set = PoleSet::new(&poles).unwrap();
        let b = set.band(lo, hi, theta).unwrap();
        for (k, p) in poles.iter().enumerate() {
            let integrand =
                |sign: f64, w: f64| C64::from_polar(1.0, sign * w * theta) / (C64::new(0.0, w) - p);
            for (sign, got) in [(1.0, b.jp[k]), (-1.0, b.jm[k]), (0.0, b.j0[k])] {
                let re = simpson(|w| integrand(sign, w).re, lo, hi, 400_000);
                let im = simpson(|w| integrand(sign, w).im, lo, hi, 400_000);
                let want = C64::new(re, im);
                assert!((got - want).norm() < 1e-9 * want.norm().max(1e-3), "{p} {sign}: {got}");
            }
        }
    }

    #[test]
    fn cross_integrals_equal_quadrature() {
        let poles = [
            C64::new(-2.0, 7.5),
            C64::new(-2.0, -7.5),
            C64::new(-15.0, 60.0),
            C64::new(-15.0, -60.0),
            C64::new(-120.0, 0.0),
        ];
        let (lo, hi, theta) = (2.0, 300.0, 0.2);
        let set = PoleSet::new(&poles).unwrap();
        let b = set.band(lo, hi, theta).unwrap();
        let ra =
            [C64::new(3.0, 1.0), C64::new(3.0, -1.0), C64::new(-1.0, 8.0), C64::new(-1.0, -8.0)];
        let rb = [C64::new(0.5, -2.0), C64::new(0.5, 2.0), C64::new(4.0, 0.5), C64::new(4.0, -0.5)];
        let fa = set.form(C64::new(0.02, 0.0), C64::new(0.3, -0.1), &ra);
        let fb = set.form(
            C64::new(-0.01, 0.0),
            C64::new(-0.2, 0.0),
            &[rb[0], rb[1], rb[2], rb[3], C64::new(7.0, 0.0)],
        );
        for delayed in [false, true] {
            let t = if delayed { theta } else { 0.0 };
            let f = |w: f64| {
                let s = C64::new(0.0, w);
                (fa.eval(&poles, s) * fb.eval(&poles, s).conj() * C64::from_polar(1.0, w * t)).re
            };
            let want = simpson(f, lo, hi, 600_000);
            let got = b.cross(&fa, &fb, delayed).re;
            assert!((got - want).abs() < 1e-10 * want.abs().max(1.0), "{delayed}: {got} {want}");
        }
    }

    #[test]
    fn dual_forms_carry_the_derivative_of_the_cross_integral() {
        // poles and residues moving along p; d/dp of ∫ Re[A·B̄·e^(jωθ)] dω against a central
        // difference of the plain closed form
        let at = |p: f64| {
            let poles = [
                C64::new(-2.0 - p, 7.5 + 3.0 * p),
                C64::new(-2.0 - p, -7.5 - 3.0 * p),
                C64::new(-40.0, 60.0 * (1.0 + p)),
            ];
            let res = [C64::new(3.0, p), C64::new(3.0, -p), C64::new(-1.0 + p * p, 8.0)];
            (poles, res)
        };
        let lift = |v: &[C64], d: &[C64]| -> Vec<Dual> {
            v.iter().zip(d).map(|(v, d)| Dual::new(*v, *d)).collect()
        };
        let (p0, h) = (0.3, 1e-6);
        let plain = |p: f64, delayed: bool| {
            let (poles, res) = at(p);
            let set = PoleSet::new(&poles).unwrap();
            let f = set.form(C64::new(0.02, 0.0), C64::new(0.3 * p, -0.1), &res);
            set.band(3.0, 300.0, 0.17).unwrap().cross(&f, &f, delayed).re
        };
        let ((pa, ra), (pb, rb)) = (at(p0 + h), at(p0 - h));
        let (poles, res) = at(p0);
        let tangent = |a: &[C64], b: &[C64]| -> Vec<C64> {
            a.iter().zip(b).map(|(a, b)| (a - b) / (2.0 * h)).collect()
        };
        let set = PoleSet::new(&lift(&poles, &tangent(&pa, &pb))).unwrap();
        let f = set.form(
            Dual::from(C64::new(0.02, 0.0)),
            Dual::new(C64::new(0.3 * p0, -0.1), C64::new(0.3, 0.0)),
            &lift(&res, &tangent(&ra, &rb)),
        );
        let bands = set.band(3.0, 300.0, 0.17).unwrap();
        for delayed in [false, true] {
            let got = bands.cross(&f, &f, delayed);
            assert!((got.v.re - plain(p0, delayed)).abs() < 1e-12 * got.v.re.abs());
            let want = (plain(p0 + h, delayed) - plain(p0 - h, delayed)) / (2.0 * h);
            assert!((got.d.re - want).abs() < 1e-6 * want.abs(), "{delayed}: {} {want}", got.d.re);
        }
    }

    #[test]
    fn mirrors_at_the_leading_poles_give_the_same_crosses_and_refuse_a_wider_partner() {
        // a vehicle's poles (a pair and a real one) before a filter's (a pair and a real one);
        // forms with residues on the first three only need their mirrors there
        let poles = [
            C64::new(-2.0, 7.5),
            C64::new(-2.0, -7.5),
            C64::new(-30.0, 0.0),
            C64::new(-15.0, 60.0),
            C64::new(-15.0, -60.0),
            C64::new(-3.0, 0.0),
        ];
        let set = PoleSet::new(&poles).unwrap();
        let ra = vec![C64::new(3.0, 1.0), C64::new(3.0, -1.0), C64::new(7.0, 0.0)];
        let rb = vec![C64::new(-1.0, 2.0), C64::new(-1.0, -2.0), C64::new(0.5, 0.0)];
        let (k, z) = (C64::new(0.02, 0.0), C64::new(0.3, 0.0));
        let (fa, fb) = (set.real_form(k, z, ra.clone()), set.real_form(k, z, rb.clone()));
        let (wa, wb) =
            (set.real_form_within(k, z, ra.clone(), 3), set.real_form_within(k, z, rb, 3));
        let b = set.band(2.0, 300.0, 0.2).unwrap();
        for delayed in [false, true] {
            // the same products in the same order: equal bit for bit
            assert_eq!(b.cross(&wa, &wb, delayed), b.cross(&fa, &fb, delayed));
            assert_eq!(b.cross(&wa, &wa, delayed), b.cross(&fa, &fa, delayed));
        }
        // rows = 1 splits the first pair, which is then taken whole
        let split = set.real_form_within(k, z, ra.clone(), 1);
        assert_eq!(split.mirrors, 2, "the pair that rows = 1 splits is taken whole");
        assert_eq!(&split.mirror[..2], &fa.mirror[..2]);
        // a form with a residue at the filter's real pole needs mirrors the limited one lacks
        let mut rc = vec![C64::new(0.0, 0.0); 6];
        rc[5] = C64::new(2.0, 0.0);
        let fc = set.real_form(k, z, rc);
        let limited = set.real_form_within(k, z, ra, 3);
        assert!(b.cross(&limited, &fc, false).re.is_nan());
        assert!(b.cross(&fc, &limited, true).re.is_nan());
        assert!(b.cross(&fa, &fc, false).re.is_finite());
    }

    #[test]
    fn a_real_form_equals_the_general_form_of_the_same_function() {
        // a real function: conjugate poles (in no particular order) carry conjugate residues;
        // the real form is given only the first of each pair's residues right, the others
        // wrong, and a residue short: it must rebuild them from the first and agree with the
        // general form of the true function, mirrors and cross integrals
        let poles = [
            C64::new(-2.0, 7.5),
            C64::new(-15.0, 60.0),
            C64::new(-120.0, 0.0),
            C64::new(-2.0, -7.5),
            C64::new(-15.0, -60.0),
            C64::new(-3.0, 0.0),
        ];
        let truth = [
            C64::new(3.0, 1.0),
            C64::new(-1.0, 8.0),
            C64::new(7.0, 0.0),
            C64::new(3.0, -1.0),
            C64::new(-1.0, -8.0),
            C64::new(0.0, 0.0),
        ];
        let mut given = truth[..5].to_vec();
        given[3] = C64::new(99.0, 0.0);
        let set = PoleSet::new(&poles).unwrap();
        assert_eq!(set.partner.as_deref(), Some(&[3, 4, 2, 0, 1, 5][..]));
        let general = set.form(C64::new(0.02, 0.0), C64::new(0.3, 0.0), &truth);
        let real = set.real_form(C64::new(0.02, 0.0), C64::new(0.3, 0.0), given);
        assert_eq!(real.residues, general.residues);
        for (a, b) in real.mirror.iter().zip(&general.mirror) {
            assert!((a - b).norm() < 1e-14 * b.norm(), "{a} {b}");
        }
        let b = set.band(2.0, 300.0, 0.2).unwrap();
        for delayed in [false, true] {
            let (x, y) =
                (b.cross(&real, &real, delayed).re, b.cross(&general, &general, delayed).re);
            assert!((x - y).abs() < 1e-13 * y.abs(), "{delayed}: {x} {y}");
        }
        // a set with an unpaired complex pole has no partners, and the real form is the
        // general form of the real constant
        let lone = PoleSet::new(&poles[..2]).unwrap();
        assert!(lone.partner.is_none());
        let f = lone.real_form(C64::new(0.02, 0.5), C64::new(0.3, 0.0), &truth[..2]);
        assert_eq!(f, lone.form(C64::new(0.02, 0.0), C64::new(0.3, 0.0), &truth[..2]));
    }

    #[test]
    fn unstable_poles_and_bad_bands_have_no_integrals() {
        assert!(PoleSet::new(&[C64::new(0.0, 3.0)]).is_none());
        let set = PoleSet::new(&[C64::new(-1.0, 3.0)]).unwrap();
        assert!(set.band(2.0, 1.0, 0.0).is_none());
        assert!(set.band(1.0, 2.0, -1.0).is_none());
    }
}
