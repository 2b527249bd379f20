//! Forward-mode differentiation of complex closed forms: [`Dual`], a complex value with its
//! derivative along one real direction, and [`Scalar`], what the band integrals
//! ([`crate::BandIntegrals`]) and the pole–residue forms are generic over, so that one code path
//! gives a value (`C64`) or a value and its exact derivative (`Dual`).
//!
//! A quantity z(p) of a real parameter p is carried as (z, dz/dp). Since p is real,
//! conj(z)′ = conj(z′) and Re(z)′ = Re(z′), so every operation the closed forms use has its
//! rule: sums and products by Leibniz, (Log z)′ = z′/z and, for g(ζ) = e^ζ·E₁(ζ),
//! g′(ζ) = g(ζ) − 1/ζ (from E₁′(ζ) = −e^(−ζ)/ζ), on either branch of [`crate::exp_e1`]. Branch
//! choices follow the value, as they do without derivatives.

use crate::C64;
use std::fmt::Debug;
use std::iter::Sum;
use std::ops::{Add, AddAssign, Div, Mul, MulAssign, Neg, Sub, SubAssign};

/// The scalar of a closed form: `C64`, or [`Dual`] for the value with its derivative.
pub trait Scalar:
    Copy
    + Debug
    + PartialEq
    + Send
    + Sync
    + From<C64>
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
    + Mul<f64, Output = Self>
    + AddAssign
    + SubAssign
    + MulAssign
    + Sum
{
    /// The value, without its derivative.
    fn value(self) -> C64;
    /// The complex conjugate.
    fn conj(self) -> Self;
    /// The principal logarithm.
    fn ln(self) -> Self;
    /// g(ζ) = e^ζ·E₁(ζ), principal branch ([`crate::exp_e1`]).
    fn exp_e1(self) -> Self;
    /// g continued across the negative real axis from above (band.rs).
    fn exp_e1_left(self) -> Self;
    /// The real part, as a scalar with zero imaginary part.
    fn real_part(self) -> Self;
}

impl Scalar for C64 {
    #[inline]
    fn value(self) -> C64 {
        self
    }
    #[inline]
    fn conj(self) -> Self {
        num_complex::Complex::conj(&self)
    }
    #[inline]
    fn ln(self) -> Self {
        num_complex::Complex::ln(self)
    }
    #[inline]
    fn exp_e1(self) -> Self {
        crate::e1::exp_e1(self)
    }
    #[inline]
    fn exp_e1_left(self) -> Self {
        crate::e1::exp_e1_left(self)
    }
    #[inline]
    fn real_part(self) -> Self {
        C64::new(self.re, 0.0)
    }
}

/// A complex value `v` and its derivative `d` with respect to one real parameter.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Dual {
    /// The value.
    pub v: C64,
    /// Its derivative with respect to the parameter.
    pub d: C64,
}

impl Dual {
    /// The value `v` with derivative `d`.
    pub fn new(v: C64, d: C64) -> Self {
        Self { v, d }
    }

    /// The chain rule for an analytic function with value `f` and derivative `df` at `v`.
    #[inline]
    fn chain(self, f: C64, df: C64) -> Self {
        Self { v: f, d: df * self.d }
    }
}

impl From<C64> for Dual {
    /// A constant: zero derivative.
    #[inline]
    fn from(v: C64) -> Self {
        Self { v, d: C64::new(0.0, 0.0) }
    }
}

impl Add for Dual {
    type Output = Self;
    #[inline]
    fn add(self, o: Self) -> Self {
        Self { v: self.v + o.v, d: self.d + o.d }
    }
}

impl Sub for Dual {
    type Output = Self;
    #[inline]
    fn sub(self, o: Self) -> Self {
        Self { v: self.v - o.v, d: self.d - o.d }
    }
}

impl Mul for Dual {
    type Output = Self;
    #[inline]
    fn mul(self, o: Self) -> Self {
        Self { v: self.v * o.v, d: self.v * o.d + self.d * o.v }
    }
}

impl Div for Dual {
    type Output = Self;
    #[inline]
    fn div(self, o: Self) -> Self {
        let v = self.v / o.v;
        Self { v, d: (self.d - v * o.d) / o.v }
    }
}

impl Neg for Dual {
    type Output = Self;
    #[inline]
    fn neg(self) -> Self {
        Self { v: -self.v, d: -self.d }
    }
}

impl Mul<f64> for Dual {
    type Output = Self;
    #[inline]
    fn mul(self, k: f64) -> Self {
        Self { v: self.v * k, d: self.d * k }
    }
}

impl AddAssign for Dual {
    #[inline]
    fn add_assign(&mut self, o: Self) {
        *self = *self + o;
    }
}

impl SubAssign for Dual {
    #[inline]
    fn sub_assign(&mut self, o: Self) {
        *self = *self - o;
    }
}

impl MulAssign for Dual {
    #[inline]
    fn mul_assign(&mut self, o: Self) {
        *self = *self * o;
    }
}

impl Sum for Dual {
    #[inline]
    fn sum<I: Iterator<Item = Self>>(iter: I) -> Self {
        iter.fold(Self::default(), |a, b| a + b)
    }
}

impl Scalar for Dual {
    #[inline]
    fn value(self) -> C64 {
        self.v
    }
    #[inline]
    fn conj(self) -> Self {
        Self { v: self.v.conj(), d: self.d.conj() }
    }
    #[inline]
    fn ln(self) -> Self {
        self.chain(self.v.ln(), 1.0 / self.v)
    }
    #[inline]
    fn exp_e1(self) -> Self {
        let g = crate::e1::exp_e1(self.v);
        self.chain(g, g - 1.0 / self.v)
    }
    #[inline]
    fn exp_e1_left(self) -> Self {
        let g = crate::e1::exp_e1_left(self.v);
        self.chain(g, g - 1.0 / self.v)
    }
    #[inline]
    fn real_part(self) -> Self {
        Self { v: C64::new(self.v.re, 0.0), d: C64::new(self.d.re, 0.0) }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The derivative of `f` at z along direction `dz` by a central difference of step h.
    fn central(f: impl Fn(C64) -> C64, z: C64, dz: C64, h: f64) -> C64 {
        (f(z + dz * h) - f(z - dz * h)) / (2.0 * h)
    }

    #[test]
    fn every_rule_equals_a_central_difference() {
        // a composite of every operation, at points in each regime of g
        let f = |x: Dual| {
            let y = x * x.conj() + x / (x + Dual::from(C64::new(3.0, 1.0)));
            (y.ln() + x.exp_e1() * 2.0 - x.exp_e1_left()).real_part() + x.exp_e1()
        };
        let plain = |z: C64| f(Dual::from(z)).v;
        for z in
            [C64::new(0.7, 0.3), C64::new(-3.0, -9.0), C64::new(12.0, 30.0), C64::new(45.0, 5.0)]
        {
            for dz in [C64::new(1.0, 0.0), C64::new(0.3, -0.8)] {
                let got = f(Dual::new(z, dz)).d;
                let want = central(plain, z, dz, 1e-5);
                assert!(
                    (got - want).norm() < 1e-7 * want.norm().max(1.0),
                    "{z} {dz}: {got} {want}"
                );
            }
        }
    }
}
