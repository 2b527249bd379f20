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
/// nothing and dispatches once per call, through [`pulp::Arch`], to AVX2 where the processor has
/// it (pulp is built with its x86-v3 level only) and to plain Rust elsewhere; both give the same
/// bits.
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
        reduce(acc_re, acc_im)
    }
}

/// Several sums over the same poles, Σ_k (r_ok + jω·s_ok)/(jω − λ_k) for outputs o: a whole
/// receptance matrix in pole–residue form. The reciprocals 1/(jω − λ_k) are formed once per
/// frequency and shared by every output, so an output costs a multiply-add per pole.
#[derive(Debug, Clone, PartialEq)]
pub struct PoleSums {
    /// The poles' lanes: `a` = −Re λ, `b` = −Im λ (the `rr`… fields unused).
    poles: Vec<Block>,
    /// `res[o * poles.len() + i]`: output o's residues in block i.
    res: Vec<Block>,
    outputs: usize,
}

impl PoleSums {
    /// The sums over `poles` with residues `r[o]` and `s[o]` for each output o (one entry per
    /// pole, missing entries count as zero).
    pub fn new(poles: &[C64], r: &[Vec<C64>], s: &[Vec<C64>]) -> Self {
        let none: Vec<C64> = vec![];
        let outputs = r.len().max(s.len());
        let blocks = |o: usize| {
            PoleSum::new(poles, r.get(o).unwrap_or(&none), s.get(o).unwrap_or(&none)).blocks
        };
        let shape = PoleSum::new(poles, &[], &[]).blocks;
        Self { poles: shape, res: (0..outputs).flat_map(blocks).collect(), outputs }
    }

    /// The number of outputs.
    pub fn outputs(&self) -> usize {
        self.outputs
    }

    /// The scratch length [`PoleSums::eval_into`] needs.
    pub fn scratch_len(&self) -> usize {
        2 * LANES * self.poles.len()
    }

    /// Every output's sum at `omega` (rad/s) into `out` (one per output), using `scratch`
    /// ([`PoleSums::scratch_len`] values) for the shared reciprocals. Allocates nothing.
    ///
    /// # Panics
    /// If `out` or `scratch` is shorter than asked.
    pub fn eval_into(&self, omega: f64, scratch: &mut [f64], out: &mut [C64]) {
        pulp::Arch::new().dispatch(EvalMany { sums: self, omega, scratch, out });
    }
}

struct EvalMany<'a> {
    sums: &'a PoleSums,
    omega: f64,
    scratch: &'a mut [f64],
    out: &'a mut [C64],
}

impl pulp::WithSimd for EvalMany<'_> {
    type Output = ();

    #[inline(always)]
    fn with_simd<S: pulp::Simd>(self, simd: S) {
        let nb = self.sums.poles.len();
        let w = simd.splat_f64s(self.omega);
        let one = simd.splat_f64s(1.0);
        let (pq, _) = S::as_mut_simd_f64s(&mut self.scratch[..2 * LANES * nb]);
        let per = LANES / S::F64_LANES.max(1);
        // 1/(x + j·y) = p − j·q with p = x/(x² + y²), q = y/(x² + y²), once per pole
        for (i, blk) in self.sums.poles.iter().enumerate() {
            let (a, _) = S::as_simd_f64s(&blk.a);
            let (b, _) = S::as_simd_f64s(&blk.b);
            for l in 0..per {
                let (x, y) = (a[l], simd.add_f64s(w, b[l]));
                let den = simd.add_f64s(simd.mul_f64s(x, x), simd.mul_f64s(y, y));
                let inv = simd.div_f64s(one, den);
                pq[(2 * i) * per + l] = simd.mul_f64s(x, inv);
                pq[(2 * i + 1) * per + l] = simd.mul_f64s(y, inv);
            }
        }
        for (o, out) in self.out.iter_mut().enumerate().take(self.sums.outputs) {
            let mut acc_re = [0.0_f64; LANES];
            let mut acc_im = [0.0_f64; LANES];
            {
                let (are, _) = S::as_mut_simd_f64s(&mut acc_re);
                let (aim, _) = S::as_mut_simd_f64s(&mut acc_im);
                for (i, blk) in self.sums.res[o * nb..(o + 1) * nb].iter().enumerate() {
                    let (rr, _) = S::as_simd_f64s(&blk.rr);
                    let (ri, _) = S::as_simd_f64s(&blk.ri);
                    let (sr, _) = S::as_simd_f64s(&blk.sr);
                    let (si, _) = S::as_simd_f64s(&blk.si);
                    for l in 0..per {
                        let (p, q) = (pq[(2 * i) * per + l], pq[(2 * i + 1) * per + l]);
                        let nr = simd.sub_f64s(rr[l], simd.mul_f64s(w, si[l]));
                        let ni = simd.add_f64s(ri[l], simd.mul_f64s(w, sr[l]));
                        let re = simd.add_f64s(simd.mul_f64s(nr, p), simd.mul_f64s(ni, q));
                        let im = simd.sub_f64s(simd.mul_f64s(ni, p), simd.mul_f64s(nr, q));
                        are[l] = simd.add_f64s(are[l], re);
                        aim[l] = simd.add_f64s(aim[l], im);
                    }
                }
            }
            *out = reduce(acc_re, acc_im);
        }
    }
}

/// A fixed pairwise reduction of the lanes.
#[inline(always)]
fn reduce(mut acc_re: [f64; LANES], mut acc_im: [f64; LANES]) -> C64 {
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
    fn shared_reciprocals_give_each_output_its_own_sum() {
        let poles: Vec<C64> =
            (0..19).map(|k| C64::new(-0.2 - 0.03 * k as f64, 1.7 * k as f64 - 12.0)).collect();
        let r: Vec<Vec<C64>> = (0..5)
            .map(|o| (0..19).map(|k| C64::new((k * o) as f64 * 0.1, 1.0 - o as f64)).collect())
            .collect();
        let s: Vec<Vec<C64>> = (0..5)
            .map(|o| (0..19).map(|k| C64::new(1e-3 * (k + o) as f64, 0.0)).collect())
            .collect();
        let many = PoleSums::new(&poles, &r, &s);
        assert_eq!(many.outputs(), 5);
        let mut scratch = vec![0.0; many.scratch_len()];
        let mut out = vec![C64::new(0.0, 0.0); 5];
        for w in [0.0, 1.3, 8.0, 250.0] {
            many.eval_into(w, &mut scratch, &mut out);
            for o in 0..5 {
                // reference: the same sum in num-complex arithmetic
                let want = direct(&poles, &r[o], &s[o], w);
                let scale = want.norm().max(1.0);
                assert!((out[o] - want).norm() <= 1e-13 * scale, "ω = {w}, output {o}");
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
