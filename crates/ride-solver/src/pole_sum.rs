//! The rational sum Σ_k (r_k + jω·s_k)/(jω − λ_k), the kernel of a pole–residue (modal) response,
//! evaluated in structure-of-arrays form with SIMD chosen at run time.

use crate::C64;

/// Lanes of partial sums. The terms are summed lane by lane in a fixed order, so the result has
/// the same bits whatever SIMD width the machine has (AVX-512, AVX2, SSE2 or none): the width
/// only changes how many lanes one instruction covers.
const LANES: usize = 8;

/// Σ_k (r_k + jω·s_k)/(jω − λ_k) for fixed poles λ_k and residues r_k, s_k, at any ω.
///
/// The poles and residues are stored as blocks of separate real and imaginary parts, padded to a
/// multiple of the lane count with terms that contribute exactly zero. Evaluation allocates
/// nothing and dispatches once per call to the widest SIMD instruction set the processor has
/// ([`pulp::Arch`]); the plain-Rust fallback gives the same bits.
#[derive(Debug, Clone, PartialEq)]
pub struct PoleSum {
    blocks: Vec<Block>,
    terms: usize,
}

/// `LANES` terms side by side: −Re λ, −Im λ, and the real and imaginary parts of r and s.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Block {
    a: [f64; LANES],
    b: [f64; LANES],
    rr: [f64; LANES],
    ri: [f64; LANES],
    sr: [f64; LANES],
    si: [f64; LANES],
}

impl PoleSum {
    /// The sum over `poles` with residues `r` (constant part) and `s` (the part proportional to
    /// jω); `r` and `s` have one entry per pole, missing entries count as zero.
    pub fn new(poles: &[C64], r: &[C64], s: &[C64]) -> Self {
        let zero = C64::new(0.0, 0.0);
        let blocks = (0..poles.len().div_ceil(LANES))
            .map(|i| {
                let mut blk = Block {
                    // a padding term is 0/(jω + 1): exactly zero, never a division by zero
                    a: [1.0; LANES],
                    b: [0.0; LANES],
                    rr: [0.0; LANES],
                    ri: [0.0; LANES],
                    sr: [0.0; LANES],
                    si: [0.0; LANES],
                };
                for l in 0..LANES {
                    let k = i * LANES + l;
                    let Some(p) = poles.get(k) else { break };
                    let (rk, sk) =
                        (r.get(k).copied().unwrap_or(zero), s.get(k).copied().unwrap_or(zero));
                    (blk.a[l], blk.b[l]) = (-p.re, -p.im);
                    (blk.rr[l], blk.ri[l], blk.sr[l], blk.si[l]) = (rk.re, rk.im, sk.re, sk.im);
                }
                blk
            })
            .collect();
        Self { blocks, terms: poles.len() }
    }

    /// The number of poles.
    pub fn len(&self) -> usize {
        self.terms
    }

    /// True when there are no poles (the sum is zero).
    pub fn is_empty(&self) -> bool {
        self.terms == 0
    }

    /// The sum at angular frequency `omega`, rad/s. Not finite when ω hits a pole exactly.
    pub fn eval(&self, omega: f64) -> C64 {
        pulp::Arch::new().dispatch(Eval { sum: self, omega })
    }
}

struct Eval<'a> {
    sum: &'a PoleSum,
    omega: f64,
}

impl pulp::WithSimd for Eval<'_> {
    type Output = C64;

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) -> C64 {
        let w = simd.splat_f64s(self.omega);
        let one = simd.splat_f64s(1.0);
        let mut acc_re = [0.0_f64; LANES];
        let mut acc_im = [0.0_f64; LANES];
        {
            // logical lane l lives in the same place whatever the register width, so every lane
            // sums its terms in block order on every machine; no fused multiply-add either
            let (are, _) = S::as_mut_simd_f64s(&mut acc_re);
            let (aim, _) = S::as_mut_simd_f64s(&mut acc_im);
            for blk in &self.sum.blocks {
                let (a, _) = S::as_simd_f64s(&blk.a);
                let (b, _) = S::as_simd_f64s(&blk.b);
                let (rr, _) = S::as_simd_f64s(&blk.rr);
                let (ri, _) = S::as_simd_f64s(&blk.ri);
                let (sr, _) = S::as_simd_f64s(&blk.sr);
                let (si, _) = S::as_simd_f64s(&blk.si);
                for p in 0..are.len() {
                    // (jω − λ) = x + j·y; numerator (r + jω·s) = nr + j·ni
                    let x = a[p];
                    let y = simd.add_f64s(w, b[p]);
                    let nr = simd.sub_f64s(rr[p], simd.mul_f64s(w, si[p]));
                    let ni = simd.add_f64s(ri[p], simd.mul_f64s(w, sr[p]));
                    let den = simd.add_f64s(simd.mul_f64s(x, x), simd.mul_f64s(y, y));
                    let inv = simd.div_f64s(one, den);
                    let re = simd.add_f64s(simd.mul_f64s(nr, x), simd.mul_f64s(ni, y));
                    let im = simd.sub_f64s(simd.mul_f64s(ni, x), simd.mul_f64s(nr, y));
                    are[p] = simd.add_f64s(are[p], simd.mul_f64s(re, inv));
                    aim[p] = simd.add_f64s(aim[p], simd.mul_f64s(im, inv));
                }
            }
        }
        // a fixed pairwise reduction of the lanes
        let mut width = LANES / 2;
        while width > 0 {
            for l in 0..width {
                acc_re[l] += acc_re[l + width];
                acc_im[l] += acc_im[l + width];
            }
            width /= 2;
        }
        C64::new(acc_re[0], acc_im[0])
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn direct(poles: &[C64], r: &[C64], s: &[C64], w: f64) -> C64 {
        let jw = C64::new(0.0, w);
        poles.iter().zip(r).zip(s).map(|((l, r), s)| (r + jw * s) / (jw - l)).sum()
    }

    #[test]
    fn matches_the_complex_arithmetic_sum() {
        // 13 poles: one full chunk of 8 plus a padded one
        let poles: Vec<C64> =
            (0..13).map(|k| C64::new(-0.3 - 0.1 * k as f64, 2.0 * k as f64 - 7.0)).collect();
        let r: Vec<C64> = (0..13).map(|k| C64::new(1.0 + k as f64, -0.5 * k as f64)).collect();
        let s: Vec<C64> = (0..13).map(|k| C64::new(0.01 * k as f64, 0.2)).collect();
        let sum = PoleSum::new(&poles, &r, &s);
        assert_eq!(sum.len(), 13);
        for w in [0.0, 0.7, 3.0, 11.0, 1e3] {
            let (got, want) = (sum.eval(w), direct(&poles, &r, &s, w));
            // reference: the same sum in num-complex arithmetic, summed in another order
            assert!((got - want).norm() <= 1e-13 * want.norm().max(1.0), "ω = {w}: {got} {want}");
        }
    }

    #[test]
    fn every_simd_width_gives_the_same_bits() {
        use pulp::Simd;
        let poles: Vec<C64> =
            (0..21).map(|k| C64::new(-0.05 * (k + 1) as f64, 3.0 * k as f64 - 30.0)).collect();
        let r: Vec<C64> = (0..21).map(|k| C64::new((k as f64).sin(), (k as f64).cos())).collect();
        let s: Vec<C64> = (0..21).map(|k| C64::new(1e-3 * k as f64, -2e-3)).collect();
        let sum = PoleSum::new(&poles, &r, &s);
        for w in [0.1, 2.9, 17.0, 333.3] {
            let eval = || Eval { sum: &sum, omega: w };
            let dispatched = sum.eval(w);
            // the widths of pulp's portable fallbacks: 1, 2, 4 and 8 doubles a register
            for other in [
                pulp::Scalar.vectorize(eval()),
                pulp::Scalar128b.vectorize(eval()),
                pulp::Scalar256b.vectorize(eval()),
                pulp::Scalar512b.vectorize(eval()),
            ] {
                assert_eq!(other.re.to_bits(), dispatched.re.to_bits());
                assert_eq!(other.im.to_bits(), dispatched.im.to_bits());
            }
        }
    }

    #[test]
    fn padding_contributes_nothing_and_no_poles_sum_to_zero() {
        assert!(PoleSum::new(&[], &[], &[]).is_empty());
        assert_eq!(PoleSum::new(&[], &[], &[]).eval(3.0), C64::new(0.0, 0.0));
        let one = PoleSum::new(&[C64::new(-2.0, 0.0)], &[C64::new(4.0, 0.0)], &[]);
        // 4/(jω + 2) at ω = 0 is exactly 2
        assert_eq!(one.eval(0.0), C64::new(2.0, 0.0));
    }

    #[test]
    fn a_pole_on_the_axis_is_not_finite_at_its_frequency() {
        let sum = PoleSum::new(&[C64::new(0.0, 5.0)], &[C64::new(1.0, 0.0)], &[]);
        let x = sum.eval(5.0);
        assert!(!(x.re.is_finite() && x.im.is_finite()));
    }
}
