//! Trade-off fronts between two metrics ([`pareto`]): the ε-constraint method, with the designs
//! then spread evenly along the front.

use super::{Constraint, Optimum, Outcome, Problem, optimize, optimize_from};
use rayon::prelude::*;
use ride_core::Error;
use ride_core::Result;
use ride_core::metrics::Metric;
use ride_core::vehicle::Override;
use serde::Serialize;
use std::sync::atomic::{AtomicUsize, Ordering};

/// One design of a trade-off front.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FrontPoint {
    /// The free keys' values.
    pub values: Vec<(String, f64)>,
    /// The two metrics.
    pub metrics: [f64; 2],
}

/// The trade-off front between metrics `a` and `b` over the problem's free keys (its objective
/// is ignored; its constraints hold throughout), with `points` designs, non-dominated, sorted by
/// `b`.
///
/// Over several conditions, `a` is aggregated as the problem's [`super::Aggregate`] says and `b`
/// is its worst over the conditions, as a constraint is: each design of the front holds `b` to
/// its value in every condition.
///
/// ## Method
/// The two ends minimise `a` and `b` alone, each then the best in the other metric among the
/// designs as good in its own (where a metric is flat, its minimum is a set of designs). A
/// first pass of the ε-constraint method minimises
/// `a` subject to `b` ≤ ε for ε spread evenly between the ends, each solve started from the
/// previous design. Where the front is steep, evenly spaced ε leave wide gaps in `a`, so a
/// second pass places ε at equal arc length along the first pass's front, in objectives
/// normalised by the ends' ranges, and solves those designs in parallel, each started from the
/// first-pass design nearest it. The second pass's designs are reported.
///
/// # Errors
/// As [`optimize`]; [`Error::InvalidSetting`] (`designs`) for fewer than 2 designs.
pub fn pareto(
    p: &Problem,
    a: Metric,
    b: Metric,
    points: usize,
) -> Outcome<(Vec<FrontPoint>, usize)> {
    pareto_with_progress(p, a, b, points, &|| {})
}

/// As [`pareto`], calling `tick` after each design (2 ends, then 2·(`points` − 2) interior
/// designs), from any thread.
///
/// # Errors
/// As [`pareto`].
pub fn pareto_with_progress(
    p: &Problem,
    a: Metric,
    b: Metric,
    points: usize,
    tick: &(dyn Fn() + Sync),
) -> Outcome<(Vec<FrontPoint>, usize)> {
    if points < 2 {
        return Err(Error::setting("designs", points, "at least 2 designs").into());
    }
    let f = Front { p, a, b };
    let (opt_a, opt_b) = (optimize(&f.with(None))?, optimize(&f.problem(b, None))?);
    tick();
    tick();
    let evaluations = AtomicUsize::new(opt_a.evaluations + opt_b.evaluations);
    // an end where its metric is flat may lie anywhere along the flat part: of those designs
    // the end is the best in the other metric (the lexicographic optimum), else it is dominated
    let least_b = f.point(&opt_b)?;
    let (end_b, n) = f.solve(least_b.metrics[1], &least_b)?;
    evaluations.fetch_add(n, Ordering::Relaxed);
    let end_a = f.point(&opt_a)?;
    let end_a = if p.conditions.is_empty() {
        let (pt, n) = f.solve_b(end_a.metrics[0], &end_a)?;
        evaluations.fetch_add(n, Ordering::Relaxed);
        pt
    } else {
        end_a
    };
    let (b_lo, b_hi) = (end_b.metrics[1], end_a.metrics[1]);
    let mut first = vec![end_b.clone()];
    for k in 1..points - 1 {
        let eps = b_lo + (b_hi - b_lo) * k as f64 / (points - 1) as f64;
        let (pt, n) = f.solve(eps, first.last().unwrap_or(&end_b))?;
        evaluations.fetch_add(n, Ordering::Relaxed);
        first.push(pt);
        tick();
    }
    first.push(end_a.clone());
    let first = non_dominated(first);
    let second: Vec<FrontPoint> = arc_length_targets(&first, points)
        .into_par_iter()
        .map(|(eps, near)| {
            let (pt, n) = f.solve(eps, &first[near])?;
            evaluations.fetch_add(n, Ordering::Relaxed);
            tick();
            Ok(pt)
        })
        .collect::<Outcome<_>>()?;
    let mut front = vec![end_b];
    front.extend(second);
    front.push(end_a);
    Ok((non_dominated(front), evaluations.load(Ordering::Relaxed)))
}

/// One front's problem.
struct Front<'a> {
    p: &'a Problem,
    a: Metric,
    b: Metric,
}

impl Front<'_> {
    /// The problem minimising `objective`, with b ≤ `eps` where given.
    fn problem(&self, objective: Metric, eps: Option<f64>) -> Problem {
        let mut q = self.p.clone();
        q.objective = objective;
        if objective == self.b && q.conditions.len() > 1 {
            // the b end minimises b's worst condition, the front's b axis
            q.aggregate = super::Aggregate::Worst;
        }
        if let Some(e) = eps {
            q.constraints.push(Constraint { metric: self.b, limit: e });
        }
        q
    }

    /// Minimising a, with b ≤ `eps` where given.
    fn with(&self, eps: Option<f64>) -> Problem {
        self.problem(self.a, eps)
    }

    /// The front's point of an optimum.
    fn point(&self, o: &Optimum) -> Result<FrontPoint> {
        let m = metrics_at(self.p, &o.values, &[self.a, self.b])?;
        Ok(FrontPoint { values: o.values.clone(), metrics: [m[0], m[1]] })
    }

    /// The design minimising a with b ≤ `eps`, started from `start` (or from a fresh sample if
    /// that fails), and the designs it evaluated.
    fn solve(&self, eps: f64, start: &FrontPoint) -> Outcome<(FrontPoint, usize)> {
        self.solve_from(&self.with(Some(eps)), start)
    }

    /// The design minimising b with a ≤ `limit` (one road), as [`Front::solve`].
    fn solve_b(&self, limit: f64, start: &FrontPoint) -> Outcome<(FrontPoint, usize)> {
        let mut q = self.problem(self.b, None);
        q.constraints.push(Constraint { metric: self.a, limit });
        self.solve_from(&q, start)
    }

    /// The optimum of `q` started from `start` (or from a fresh sample if that fails) as a
    /// point of the front, and the designs it evaluated.
    fn solve_from(&self, q: &Problem, start: &FrontPoint) -> Outcome<(FrontPoint, usize)> {
        let o = optimize_from(q, Some(to_box(self.p, &start.values)), &|| {})
            .or_else(|_| optimize(q))?;
        Ok((self.point(&o)?, o.evaluations))
    }
}

/// The ε of `points` − 2 interior designs at equal arc length along `front` (sorted by b) in
/// objectives normalised by its ranges, each with the index of the front's point nearest it.
fn arc_length_targets(front: &[FrontPoint], points: usize) -> Vec<(f64, usize)> {
    let range = |k: usize| {
        let (lo, hi) = front.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(l, h), p| {
            (l.min(p.metrics[k]), h.max(p.metrics[k]))
        });
        if hi > lo { hi - lo } else { 1.0 }
    };
    let (ra, rb) = (range(0), range(1));
    let mut cum = vec![0.0];
    for w in front.windows(2) {
        let da = (w[1].metrics[0] - w[0].metrics[0]) / ra;
        let db = (w[1].metrics[1] - w[0].metrics[1]) / rb;
        cum.push(cum.last().copied().unwrap_or(0.0) + da.hypot(db));
    }
    let total = cum.last().copied().unwrap_or(0.0);
    if front.len() < 2 || total <= 0.0 {
        return vec![];
    }
    (1..points - 1)
        .map(|k| {
            let t = total * k as f64 / (points - 1) as f64;
            let i = cum.partition_point(|c| *c <= t).clamp(1, front.len() - 1) - 1;
            let u = ((t - cum[i]) / (cum[i + 1] - cum[i]).max(f64::MIN_POSITIVE)).clamp(0.0, 1.0);
            let (b0, b1) = (front[i].metrics[1], front[i + 1].metrics[1]);
            (b0 + u * (b1 - b0), if u < 0.5 { i } else { i + 1 })
        })
        .collect()
}

/// The metrics `names` at the design `values`.
fn metrics_at(p: &Problem, values: &[(String, f64)], names: &[Metric]) -> Result<Vec<f64>> {
    let mut d = p.doc.clone();
    for (k, v) in values {
        d.set(&Override::number(k, *v))?;
    }
    p.metrics_of(&d.build()?, names)
}

/// The box coordinates of a design.
fn to_box(p: &Problem, values: &[(String, f64)]) -> Vec<f64> {
    p.free.iter().zip(values).map(|(f, (_, v))| (v - f.lo) / (f.hi - f.lo)).collect()
}

/// The points no other point beats in both metrics, sorted by the second.
pub fn non_dominated(mut pts: Vec<FrontPoint>) -> Vec<FrontPoint> {
    pts.sort_by(|x, y| {
        x.metrics[1].total_cmp(&y.metrics[1]).then(x.metrics[0].total_cmp(&y.metrics[0]))
    });
    let mut out: Vec<FrontPoint> = vec![];
    for p in pts {
        if out.last().is_none_or(|l| p.metrics[0] < l.metrics[0]) {
            out.push(p);
        }
    }
    out
}
