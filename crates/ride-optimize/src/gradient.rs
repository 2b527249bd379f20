//! The gradient search of [`super::optimize`] for smooth problems: sequential quadratic
//! programming on the unit box of the free keys.
//!
//! ## Method
//! A problem is smooth when its objective is a road r.m.s. of one channel or corner, aggregated
//! by weights over the conditions (not `mean_dci`, not `NAME.max`, not the worst of several
//! conditions), and its constraints are road r.m.s. values (not `mean_dci`, whose prediction
//! may be clipped). They are made smooth by splitting them: `NAME.max ≤ L` becomes one
//! constraint per corner (a response point's `.max` is not split: the problem is not taken as
//! smooth), and a constraint over several conditions one per condition, which is the same
//! feasible set.
//!
//! Each iteration takes the objective's and every constraint's gradient by the semi-analytic
//! sensitivities of [`ride_spectral::tangent`]: the model's matrices differenced over
//! ±1e-6 of the box on two cheap builds per key, the eigen-decomposition's derivatives and
//! everything after them exact, in forward mode, on the design's one decomposition. They agree
//! with central differences of the closed form to 5e-8 and cost about half a design per key.
//! Where they do not apply (a key that moves an axle or the track, a road the closed form does
//! not cover, nearly coincident poles) the gradients are second-order finite differences of
//! whole designs in box coordinates (step 1e-5; one-sided three-point stencils at a bound),
//! evaluated in parallel; the exact road metrics carry about 1e-14 relative error, so those
//! differences are good to about 1e-9. A quadratic model
//! with a damped BFGS Hessian of the Lagrangian (Powell) and the linearised constraints gives the
//! step. Its elastic form (a linearisation that cannot be met costs 1e4 per unit of violation)
//! always has a solution, found through its dual: a convex quadratic in the multipliers over a
//! box, solved by a projected Newton method. A backtracking line search on the ℓ₁ merit
//! function f + ν·Σ max(0, g) takes the step. The search ends when the step is below 1e-9 of
//! the box, or the merit stops falling, or after [`MAX_ITERS`] iterations.

use super::Search;
use rayon::prelude::*;
use ride_core::Result;
use ride_core::metrics::{Corner, Metric};
use ride_core::vehicle::Vehicle;
use ride_road::Wheel;
use ride_solver::{Matrix, inverse};
use ride_spectral::Step;
use std::sync::atomic::Ordering;

/// The most SQP iterations of one start.
pub(super) const MAX_ITERS: usize = 60;

/// The most designs one line search evaluates.
pub(super) const LINE_SEARCH: usize = 20;

/// The finite-difference step, in box coordinates.
const STEP: f64 = 1e-5;

/// The step over which the semi-analytic gradients difference the model's matrices, in box
/// coordinates: the matrices are linear in a spring rate and rational in a mass or a Maxwell
/// damper, so that the error is rounding (about 1e-16/1e-6 of an entry) plus a curvature of
/// order (1e-6 · the box over the value)², each ~1e-10.
const MODEL_STEP: f64 = 1e-6;

/// The cost of a unit of violation of a linearised constraint in the elastic step.
const ELASTIC: f64 = 1e4;

/// A smooth problem: the objective, then the constraints split into smooth parts.
pub(super) struct Smooth<'s, 'a> {
    search: &'s Search<'a>,
    /// The objective, then each smooth part of the constraints.
    names: Vec<Metric>,
    /// For each name after the first: the constraint it is part of.
    owner: Vec<usize>,
    /// The objective's scale (its value on the first design).
    scale: f64,
}

/// A design with its scaled objective, its constraints g ≤ 0 (one per smooth part and
/// condition, each relative to its limit) and their gradients.
#[derive(Clone)]
struct Point {
    t: Vec<f64>,
    f: f64,
    g: Vec<f64>,
    df: Vec<f64>,
    dg: Vec<Vec<f64>>,
}

impl<'s, 'a> Smooth<'s, 'a> {
    /// The smooth form of the search's problem, if it has one (module docs).
    pub(super) fn new(search: &'s Search<'a>, scale: f64) -> Option<Self> {
        let p = search.p;
        let o = p.objective;
        let worst = p.conditions.len() > 1 && p.aggregate == super::Aggregate::Worst;
        // mean_dci is not taken as smooth anywhere: its prediction may be clipped
        let dci = p.constraints.iter().any(|c| !c.metric.quantity.is_road());
        if !o.quantity.is_road() || o.corner == Some(Corner::Max) || worst || dci {
            return None;
        }
        let mut names = vec![o];
        let mut owner = vec![];
        for (i, c) in p.constraints.iter().enumerate() {
            let m = c.metric;
            let parts: Vec<Metric> = match m.corner {
                Some(Corner::Max) if m.quantity.per_corner() => Wheel::ALL
                    .iter()
                    .map(|w| Metric { quantity: m.quantity, corner: Some(Corner::Wheel(*w)) })
                    .collect(),
                Some(Corner::Max) => return None,
                _ => vec![m],
            };
            owner.extend(std::iter::repeat_n(i, parts.len()));
            names.extend(parts);
        }
        let s = Self { search, names, owner, scale };
        // every part must evaluate on the file's own design
        s.rows(&p.doc.build().ok()?).ok()?;
        Some(s)
    }

    /// The objective (unscaled), the constraint rows (relative to their limits, each condition
    /// in turn) and the original metrics (objective, each constraint at its worst) of `v`.
    fn rows(&self, v: &Vehicle) -> Result<(Vec<f64>, Vec<f64>)> {
        let p = self.search.p;
        let each = p.each(v, &self.names)?;
        let objective = p.aggregate.combine(&each).first().copied().unwrap_or(f64::NAN);
        let mut original = vec![objective];
        original.extend(std::iter::repeat_n(f64::NEG_INFINITY, p.constraints.len()));
        let mut g = vec![];
        for m in &each {
            for (j, c) in self.owner.iter().enumerate() {
                let value = m[j + 1];
                g.push(value / p.constraints[*c].limit - 1.0);
                original[c + 1] = original[c + 1].max(value);
            }
        }
        Ok((original, g))
    }

    /// The scaled objective and the constraint rows at box point `t`, recorded in the search.
    fn eval(&self, t: &[f64]) -> Option<(f64, Vec<f64>)> {
        self.search.design(t, |v| {
            let (original, g) = self.rows(v)?;
            let f = original[0] / self.scale;
            Ok((original, (f, g)))
        })
    }

    /// The gradients at box point `t` of the scaled objective and of the constraint rows of
    /// [`Smooth::rows`], by the semi-analytic sensitivities of
    /// [`ride_spectral::road_rms_tangents`] (the model's matrices differenced over
    /// ±[`MODEL_STEP`] of the box, everything after the eigen-decomposition in forward mode);
    /// `None` where they do not apply, and the caller differences whole designs.
    fn slopes(&self, t: &[f64]) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
        let search = self.search;
        let p = search.p;
        let x = search.values(t);
        let v = search.vehicle(&x).ok()?;
        let built: Vec<(Vehicle, Vehicle)> = (0..x.len())
            .map(|k| {
                let h = MODEL_STEP * (p.free[k].hi - p.free[k].lo);
                let at = |s: f64| {
                    let mut y = x.clone();
                    y[k] += s * h;
                    search.vehicle(&y).ok()
                };
                Some((at(1.0)?, at(-1.0)?))
            })
            .collect::<Option<_>>()?;
        let steps: Vec<Step<'_>> =
            built.iter().map(|(plus, minus)| Step { plus, minus, h: MODEL_STEP }).collect();
        let (_, slopes) = p.evaluator.slopes_on(&v, &steps, &self.names, &p.roads()).ok()??;
        search.evaluations.fetch_add(1, Ordering::Relaxed);
        let mut df = Vec::with_capacity(x.len());
        let mut dg: Vec<Vec<f64>> = vec![];
        for per_road in &slopes {
            df.push(p.aggregate.combine(per_road).first().copied()? / self.scale);
            let column = per_road.iter().flat_map(|m| {
                self.owner.iter().enumerate().map(|(j, c)| m[j + 1] / p.constraints[*c].limit)
            });
            for (r, d) in column.enumerate() {
                if dg.len() <= r {
                    dg.push(vec![]);
                }
                dg[r].push(d);
            }
        }
        let finite = df.iter().chain(dg.iter().flatten()).all(|v| v.is_finite());
        finite.then_some((df, dg))
    }

    /// The point at `t` with its gradients, or `None` where a design fails.
    fn point(&self, t: Vec<f64>, f: f64, g: Vec<f64>) -> Option<Point> {
        let (df, dg) = match self.slopes(&t) {
            Some((df, dg)) if dg.len() == g.len() => (df, dg),
            _ => self.differences(&t, f, &g)?,
        };
        Some(Point { t, f, g, df, dg })
    }

    /// The gradients at `t` by second-order differences of whole designs (module docs), given
    /// the values `f`, `g` there.
    fn differences(&self, t: &[f64], f: f64, g: &[f64]) -> Option<(Vec<f64>, Vec<Vec<f64>>)> {
        let n = t.len();
        // each key's step h (negative at the upper bound) and whether its stencil is central:
        // designs at ±h, or one-sided at h and 2h; both second order
        let stencils: Vec<(f64, bool)> = t
            .iter()
            .map(|t| {
                if t + STEP > 1.0 {
                    (-STEP, false)
                } else if t - STEP < 0.0 {
                    (STEP, false)
                } else {
                    (STEP, true)
                }
            })
            .collect();
        let offsets: Vec<(usize, f64)> = stencils
            .iter()
            .enumerate()
            .flat_map(|(k, &(h, central))| [(k, h), (k, if central { -h } else { 2.0 * h })])
            .collect();
        let values: Vec<(f64, Vec<f64>)> = offsets
            .par_iter()
            .map(|(k, h)| {
                let mut u = t.to_vec();
                u[*k] += h;
                self.eval(&u)
            })
            .collect::<Option<_>>()?;
        let rows = g.len();
        let mut df = vec![0.0; n];
        let mut dg = vec![vec![0.0; n]; rows];
        for (k, &(h, central)) in stencils.iter().enumerate() {
            let ((fa, ga), (fb, gb)) = (&values[2 * k], &values[2 * k + 1]);
            let d = |x0: f64, xa: f64, xb: f64| {
                if central {
                    (xa - xb) / (2.0 * h)
                } else {
                    (-3.0 * x0 + 4.0 * xa - xb) / (2.0 * h)
                }
            };
            df[k] = d(f, *fa, *fb);
            for r in 0..rows {
                dg[r][k] = d(g[r], ga[r], gb[r]);
            }
        }
        Some((df, dg))
    }

    /// One SQP run from box point `start`, calling `tick` three times; every design it
    /// evaluates is recorded in the search, which picks the best. False when a design it needed
    /// (a finite-difference or line-search design) could not be built or solved, so that the
    /// caller can search from the same start another way.
    pub(super) fn sqp(&self, start: &[f64], tick: &(dyn Fn() + Sync)) -> bool {
        let mut ticks = 0;
        let mut tick_to = |k: usize| {
            while ticks < k {
                tick();
                ticks += 1;
            }
        };
        let ran = self.run(start, &mut |iter| match iter {
            3 => tick_to(1),
            10 => tick_to(2),
            _ => {}
        });
        tick_to(3);
        ran.is_some()
    }

    /// The iterations of [`Smooth::sqp`], calling `at` with each iteration's number; `None`
    /// when a design it needed could not be built or solved.
    fn run(&self, start: &[f64], at: &mut dyn FnMut(usize)) -> Option<()> {
        let n = start.len();
        let t0: Vec<f64> = start.iter().map(|v| v.clamp(0.0, 1.0)).collect();
        let (f0, g0) = self.eval(&t0)?;
        let mut x = self.point(t0, f0, g0)?;
        let mut b = identity(n);
        let mut nu = 1.0_f64;
        for iter in 0..MAX_ITERS {
            at(iter);
            // a Hessian the checked inverse refuses ends the search where it is
            let Some((d, mu)) = step(&b, &x) else { break };
            if d.iter().all(|v| v.abs() < 1e-9) {
                break;
            }
            nu = nu.max(1.5 * mu.iter().fold(0.0_f64, |m, v| m.max(*v)) + 1e-6);
            let merit = |f: f64, g: &[f64]| f + nu * g.iter().map(|v| v.max(0.0)).sum::<f64>();
            let linear: f64 =
                x.g.iter().zip(&x.dg).map(|(g, dg)| (g + dot(dg, &d)).max(0.0) - g.max(0.0)).sum();
            let slope = dot(&x.df, &d) + nu * linear;
            if slope >= 0.0 {
                break;
            }
            let m0 = merit(x.f, &x.g);
            let mut alpha = 1.0;
            let mut next = None;
            for _ in 0..LINE_SEARCH {
                let t: Vec<f64> =
                    x.t.iter().zip(&d).map(|(t, d)| (t + alpha * d).clamp(0.0, 1.0)).collect();
                let (f, g) = self.eval(&t)?;
                if merit(f, &g) <= m0 + 1e-4 * alpha * slope {
                    next = Some((t, f, g));
                    break;
                }
                alpha *= 0.5;
            }
            // no step lowers the merit: the end, within the differences' accuracy
            let Some((t, f, g)) = next else { break };
            let fell = m0 - merit(f, &g);
            let y_new = self.point(t, f, g)?;
            bfgs(&mut b, &x, &y_new, &mu);
            let moved = y_new.t.iter().zip(&x.t).fold(0.0_f64, |m, (a, b)| m.max((a - b).abs()));
            x = y_new;
            if moved < 1e-9 || fell.abs() <= 1e-14 * (1.0 + m0.abs()) {
                break;
            }
        }
        Some(())
    }
}

/// The n × n identity.
fn identity(n: usize) -> Vec<Vec<f64>> {
    (0..n).map(|i| (0..n).map(|j| f64::from(u8::from(i == j))).collect()).collect()
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}

fn mat_vec(m: &[Vec<f64>], v: &[f64]) -> Vec<f64> {
    m.iter().map(|r| dot(r, v)).collect()
}

/// The damped BFGS update of the Lagrangian's Hessian `b` from `x` to `y` with the constraint
/// multipliers `mu` (Powell's damping keeps it positive definite).
fn bfgs(b: &mut [Vec<f64>], x: &Point, y: &Point, mu: &[f64]) {
    let grad = |p: &Point| -> Vec<f64> {
        let mut l = p.df.clone();
        for (m, dg) in mu.iter().zip(&p.dg) {
            for (l, d) in l.iter_mut().zip(dg) {
                *l += m * d;
            }
        }
        l
    };
    let s: Vec<f64> = y.t.iter().zip(&x.t).map(|(a, b)| a - b).collect();
    let mut r: Vec<f64> = grad(y).iter().zip(grad(x)).map(|(a, b)| a - b).collect();
    let bs = mat_vec(b, &s);
    let sbs = dot(&s, &bs);
    if sbs <= 1e-300 {
        return;
    }
    let sr = dot(&s, &r);
    if sr < 0.2 * sbs {
        let theta = 0.8 * sbs / (sbs - sr);
        r = r.iter().zip(&bs).map(|(r, bs)| theta * r + (1.0 - theta) * bs).collect();
    }
    let sr = dot(&s, &r);
    if sr <= 1e-300 {
        return;
    }
    for i in 0..s.len() {
        for j in 0..s.len() {
            b[i][j] += r[i] * r[j] / sr - bs[i] * bs[j] / sbs;
        }
    }
}

/// The step d of the elastic quadratic model at `x` with Hessian `b`, and the multipliers of the
/// constraint rows: min ½dᵀBd + ∇fᵀd subject to g + ∇g·d ≤ 0 (elastic) and 0 ≤ t + d ≤ 1.
///
/// With the rows A·d ≤ r (constraints, then upper and lower bounds), the dual is
/// min ½μᵀ(A B⁻¹ Aᵀ)μ + (r + A B⁻¹ ∇f)ᵀμ over 0 ≤ μ ≤ u (u = [`ELASTIC`] for a constraint, ∞
/// for a bound), and d = −B⁻¹(∇f + Aᵀμ).
fn step(b: &[Vec<f64>], x: &Point) -> Option<(Vec<f64>, Vec<f64>)> {
    let n = x.t.len();
    let bm = Matrix::from_fn(n, n, |i, j| b[i][j]);
    let b_inv = inverse(&bm).ok()?;
    let bi: Vec<Vec<f64>> = (0..n).map(|i| (0..n).map(|j| b_inv[(i, j)]).collect()).collect();
    let mut a: Vec<Vec<f64>> = x.dg.clone();
    let mut r: Vec<f64> = x.g.iter().map(|g| -g).collect();
    let mut upper = vec![ELASTIC; x.g.len()];
    for k in 0..n {
        let mut e = vec![0.0; n];
        e[k] = 1.0;
        a.push(e.clone());
        r.push(1.0 - x.t[k]);
        e[k] = -1.0;
        a.push(e);
        r.push(x.t[k]);
        upper.extend([f64::INFINITY, f64::INFINITY]);
    }
    let bia: Vec<Vec<f64>> = a.iter().map(|row| mat_vec(&bi, row)).collect();
    let h: Vec<Vec<f64>> = a.iter().map(|ai| bia.iter().map(|bj| dot(ai, bj)).collect()).collect();
    let bif = mat_vec(&bi, &x.df);
    let q: Vec<f64> = a.iter().zip(&r).map(|(ai, ri)| ri + dot(ai, &bif)).collect();
    let mu = box_qp(&h, &q, &upper);
    let mut rhs = x.df.clone();
    for (m, ai) in mu.iter().zip(&a) {
        for (v, aij) in rhs.iter_mut().zip(ai) {
            *v += m * aij;
        }
    }
    let d = mat_vec(&bi, &rhs).iter().map(|v| -v).collect();
    Some((d, mu[..x.g.len()].to_vec()))
}

/// min ½μᵀHμ + qᵀμ over 0 ≤ μ ≤ `upper`, H positive semi-definite, by an active-set method
/// (as Lawson–Hanson's for non-negative least squares): from μ = 0 with every variable held at
/// its bound, the variable that most violates its optimality condition is freed, the free
/// variables move towards their minimum with the others held (a tiny ridge keeps that solve
/// regular), stopping at the first bound they meet, which holds that variable again, until no
/// held variable would lower the value by moving.
fn box_qp(h: &[Vec<f64>], q: &[f64], upper: &[f64]) -> Vec<f64> {
    let p = q.len();
    let tol = 1e-13 * (1.0 + q.iter().fold(0.0_f64, |m, v| m.max(v.abs())));
    let ridge = 1e-12 * (1.0 + (0..p).fold(0.0_f64, |m, i| m.max(h[i][i])));
    let mut mu = vec![0.0; p];
    let mut free = vec![false; p];
    for _ in 0..4 * p + 20 {
        subspace_minimum(h, q, upper, ridge, &mut mu, &mut free);
        let grad: Vec<f64> = mat_vec(h, &mu).iter().zip(q).map(|(a, b)| a + b).collect();
        // a held variable that would lower the value by moving off its bound
        let violation = |i: usize| if mu[i] <= 0.0 { -grad[i] } else { grad[i] };
        let worst = (0..p)
            .filter(|&i| !free[i])
            .map(|i| (i, violation(i)))
            .max_by(|a, b| a.1.total_cmp(&b.1));
        match worst {
            Some((i, v)) if v > tol => free[i] = true,
            _ => break,
        }
    }
    mu
}

/// Moves the free variables of `mu` towards their minimum with the held ones fixed, holding
/// each variable whose bound stops the move, until a move is not stopped.
fn subspace_minimum(
    h: &[Vec<f64>],
    q: &[f64],
    upper: &[f64],
    ridge: f64,
    mu: &mut [f64],
    free: &mut [bool],
) {
    for _ in 0..=q.len() {
        let idx: Vec<usize> = (0..q.len()).filter(|&i| free[i]).collect();
        if idx.is_empty() {
            return;
        }
        let hff = Matrix::from_fn(idx.len(), idx.len(), |a, b| {
            h[idx[a]][idx[b]] + if a == b { ridge } else { 0.0 }
        });
        let Ok(inv) = inverse(&hff) else { return };
        let rhs: Vec<f64> = idx
            .iter()
            .map(|&i| {
                -(q[i] + (0..q.len()).filter(|&j| !free[j]).map(|j| h[i][j] * mu[j]).sum::<f64>())
            })
            .collect();
        let target: Vec<f64> =
            (0..idx.len()).map(|a| (0..idx.len()).map(|b| inv[(a, b)] * rhs[b]).sum()).collect();
        let mut alpha = 1.0;
        let mut stop = None;
        for (a, &i) in idx.iter().enumerate() {
            let d = target[a] - mu[i];
            let bound = if d < 0.0 { 0.0 } else { upper[i] };
            if d != 0.0 && (bound - mu[i]) / d < alpha {
                alpha = ((bound - mu[i]) / d).max(0.0);
                stop = Some((i, bound));
            }
        }
        for (a, &i) in idx.iter().enumerate() {
            mu[i] = (mu[i] + alpha * (target[a] - mu[i])).clamp(0.0, upper[i]);
        }
        match stop {
            Some((i, bound)) => {
                mu[i] = bound;
                free[i] = false;
            }
            None => return,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::{Smooth, box_qp};
    use crate::{Constraint, Evaluator, FreeKey, Problem, Search};
    use ride_core::vehicle::VehicleDoc;
    use ride_road::spectrum::{Iso8608, RoadClass};
    use ride_spectral::RoadSettings;

    /// A step along one key, and the scaled objective and constraint rows there.
    type Sample = (f64, f64, Vec<f64>);

    #[test]
    fn the_gradients_equal_the_slope_of_a_polynomial_fit() {
        // the Table 4 car's seat acceleration and worst travel against both dampers; the
        // independent slope: a degree-8 least-squares polynomial through 17 designs over ±2 % of
        // the box along each key (Richardson-free, and no finite-difference stencil), whose
        // truncation error is about (0.02)^8 of the metric's scale. Both the semi-analytic gradients and
        // the whole-design differences are checked; measured 2e-10 to 8e-9 for the differences
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("../../fixtures/vehicles/full-vehicle.toml");
        let road = RoadSettings::new(Iso8608::class(RoadClass::C), 20.0);
        let p = Problem::new(
            VehicleDoc::read(&path).expect("fixture"),
            vec![
                FreeKey { key: "front.damping".into(), lo: 500.0, hi: 8000.0 },
                FreeKey { key: "rear.damping".into(), lo: 500.0, hi: 8000.0 },
            ],
            "seat_accel_rms".parse().expect("metric"),
            vec![Constraint::parse("suspension_travel_rms.max<=0.01").expect("constraint")],
            Evaluator::new(road, None).expect("evaluator"),
        );
        let search = Search::new(&p);
        let smooth = Smooth::new(&search, 1.0).expect("a smooth problem");
        let t = vec![0.3, 0.6];
        let (f, g) = smooth.eval(&t).expect("design");
        let analytic = smooth.slopes(&t).expect("semi-analytic gradients");
        let differences = smooth.differences(&t, f, &g).expect("differences");
        for (k, (df_k, dg_k)) in [analytic, differences]
            .iter()
            .flat_map(|(df, dg)| (0..2).map(move |k| (k, (df[k], dg.iter().map(move |r| r[k])))))
        {
            let samples: Vec<Sample> = (0..17)
                .map(|i| {
                    let h = 0.02 * (f64::from(i) - 8.0) / 8.0;
                    let mut u = t.clone();
                    u[k] += h;
                    let (f, g) = smooth.eval(&u).expect("design");
                    (h, f, g)
                })
                .collect();
            let slope = |y: &dyn Fn(&Sample) -> f64| {
                // in s = h/0.02 ∈ [−1, 1], where the powers are well conditioned
                let a = ride_solver::Matrix::from_fn(17, 9, |i, j| {
                    (samples[i].0 / 0.02).powi(j as i32)
                });
                let b: Vec<f64> = samples.iter().map(y).collect();
                ride_solver::least_squares(&a, &b).expect("fit").x[1] / 0.02
            };
            let df = slope(&|s| s.1);
            assert!((df_k - df).abs() <= 1e-7 * df.abs(), "key {k}: {df_k} against {df}");
            for (r, dg) in dg_k.enumerate() {
                let fit = slope(&|s| s.2[r]);
                assert!(
                    (dg - fit).abs() <= 1e-7 * fit.abs().max(1e-3),
                    "row {r}: {dg} against {fit}"
                );
            }
        }
    }

    proptest::proptest! {
        #![proptest_config(proptest::test_runner::Config::with_cases(200))]
        #[test]
        fn the_box_qp_meets_its_optimality_conditions(
            l in proptest::collection::vec(-2.0f64..2.0, 36),
            q in proptest::collection::vec(-3.0f64..3.0, 6),
            u in proptest::collection::vec(0.1f64..4.0, 6),
            unbounded in proptest::collection::vec(proptest::bool::ANY, 6),
            rank in 1usize..=6,
        ) {
            // H = L·Lᵀ of rank `rank` (semi-definite, as the dual's is with dependent rows), q
            // and bounds at random; some variables have no upper bound
            let n = 6;
            let h: Vec<Vec<f64>> = (0..n)
                .map(|i| (0..n).map(|j| (0..rank).map(|k| l[i * n + k] * l[j * n + k]).sum()).collect())
                .collect();
            let upper: Vec<f64> =
                u.iter().zip(&unbounded).map(|(u, free)| if *free { f64::INFINITY } else { *u }).collect();
            // a minimum exists if H is definite, or if no unbounded variable lowers the value by
            // growing (q ≥ 0 on them: every ray of the box then has qᵀd ≥ 0)
            let bounded = (0..n).all(|i| upper[i].is_finite() || q[i] >= 0.0);
            proptest::prop_assume!(bounded || rank == n);
            let mu = box_qp(&h, &q, &upper);
            let grad: Vec<f64> = (0..n).map(|i| super::dot(&h[i], &mu) + q[i]).collect();
            let tol = 1e-8 * (1.0 + h.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs())) * 4.0);
            for i in 0..n {
                proptest::prop_assert!(mu[i] >= 0.0 && mu[i] <= upper[i], "μ{i} = {} outside [0, {}]", mu[i], upper[i]);
                // KKT: zero gradient inside, pointing out of the box at a bound
                if mu[i] > 0.0 && mu[i] < upper[i] {
                    proptest::prop_assert!(grad[i].abs() <= tol, "free μ{i} = {}: gradient {}", mu[i], grad[i]);
                } else if mu[i] == 0.0 {
                    proptest::prop_assert!(grad[i] >= -tol, "μ{i} at 0: gradient {}", grad[i]);
                } else {
                    proptest::prop_assert!(grad[i] <= tol, "μ{i} at its bound: gradient {}", grad[i]);
                }
            }
        }
    }

    #[test]
    fn the_box_qp_finds_a_known_minimum() {
        // min ½(μ₁² + μ₂²) + μ₁·(−2) + μ₂·(1) over 0 ≤ μ ≤ (1, ∞): μ = (1, 0), the first held at
        // its upper bound (unconstrained minimum 2), the second at its lower (−1)
        let h = vec![vec![1.0, 0.0], vec![0.0, 1.0]];
        let mu = box_qp(&h, &[-2.0, 1.0], &[1.0, f64::INFINITY]);
        assert!((mu[0] - 1.0).abs() < 1e-12 && mu[1].abs() < 1e-12, "{mu:?}");
        // a coupled interior minimum: H μ = −q for H = [[2, 1], [1, 2]], q = (−3, −3): μ = (1, 1)
        let h = vec![vec![2.0, 1.0], vec![1.0, 2.0]];
        let mu = box_qp(&h, &[-3.0, -3.0], &[f64::INFINITY, f64::INFINITY]);
        assert!((mu[0] - 1.0).abs() < 1e-10 && (mu[1] - 1.0).abs() < 1e-10, "{mu:?}");
    }
}
