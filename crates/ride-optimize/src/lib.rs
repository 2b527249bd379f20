//! Constrained design optimisation and trade-off fronts on any numeric vehicle keys.
//!
//! A design is a value for each free key within its bounds. Its metrics come from a
//! [`Evaluator`]: any [`Metric`] of [`ride_core::metrics`], the random-road metrics (full-vehicle
//! corners as `NAME.fl` … or `NAME.max`) and `mean_dci`, the frequency-averaged predicted DCI of
//! heave input (with Stevens parameters).
//!
//! ## Method
//! The free keys are mapped to the unit box. A coarse sample of the box (64 designs; 64 per key
//! for one key) picks the three best starts, and from each of them, in parallel, one of two
//! searches runs ([`Method`]):
//!
//! - **Gradient** (the default where the problem is smooth: every road r.m.s. objective of one
//!   channel or corner): sequential quadratic programming with finite-difference gradients of
//!   the exact road metrics, a BFGS Hessian and an ℓ₁ merit line search, constraints split into
//!   smooth parts (`NAME.max` per corner, several conditions each on its own); details in
//!   `gradient.rs`'s "Method". It converges superlinearly, in tens of iterations.
//! - **Nelder–Mead** (for `mean_dci`, `NAME.max` or the worst condition as the objective, or a
//!   `mean_dci` or `point_accel_rms_wk.max` constraint): a
//!   bounded Nelder–Mead (argmin's, on the box coordinates clamped to it) minimises the
//!   objective plus an exterior penalty μ·Σ max(0, g/limit − 1)² for the constraints, with μ
//!   raised 1e2 → 1e4 → 1e6 so that the result sits on an active constraint to about 1e-6
//!   relative.
//!
//! The best feasible design any search evaluated wins: multistart keeps a shallow local
//! minimum from trapping it, and clamping lets it end on a bound. A design whose model cannot
//! be built or solved is skipped and reported, never printed as NaN; a gradient search that
//! needs one (a finite difference over the edge of the valid designs) hands its start to
//! Nelder–Mead, and [`Optimum::method`] says so.
//!
//! [`pareto`] traces the front between two metrics by the ε-constraint method, with its designs
//! spread evenly along the front ([`pareto`]'s "Method").

use argmin::core::{CostFunction, Executor, State};
use argmin::solver::neldermead::NelderMead;
use rayon::prelude::*;
use ride_core::Error;
use ride_core::Result;

/// The result of a search: a design, or why there is none ([`OptimizeError`]).
pub type Outcome<T> = std::result::Result<T, OptimizeError>;
use ride_core::metrics::Metric;
use ride_core::vehicle::{Override, Vehicle, VehicleDoc};
use ride_spectral::RoadSettings;
use serde::Serialize;
use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

mod conditions;
mod error;
mod front;
mod gradient;
mod spec;
pub use conditions::{Aggregate, Condition, ConditionSpec, ConditionValues};
pub use error::OptimizeError;
pub use front::{FrontPoint, non_dominated, pareto, pareto_with_progress};
pub use ride_spectral::{Evaluator, MEAN_DCI_GRID};
pub use spec::{Constraint, FreeKey, MAX_FREE_KEYS, Method, check_free};

/// A design optimisation problem.
#[derive(Debug, Clone)]
pub struct Problem {
    /// The base vehicle file.
    pub doc: VehicleDoc,
    /// The free keys.
    pub free: Vec<FreeKey>,
    /// The metric to minimise.
    pub objective: Metric,
    /// The constraints.
    pub constraints: Vec<Constraint>,
    /// How metrics are computed.
    pub evaluator: Evaluator,
    /// Road conditions evaluated together instead of the evaluator's one road (none: that road
    /// alone): the objective is aggregated over them and every constraint holds in each.
    pub conditions: Vec<Condition>,
    /// How the objective is aggregated over `conditions`.
    pub aggregate: Aggregate,
    /// The search method.
    pub method: Method,
}

impl Problem {
    /// The problem on the evaluator's one road.
    pub fn new(
        doc: VehicleDoc,
        free: Vec<FreeKey>,
        objective: Metric,
        constraints: Vec<Constraint>,
        evaluator: Evaluator,
    ) -> Self {
        let aggregate = Aggregate::Weighted(vec![]);
        let method = Method::Auto;
        Self { doc, free, objective, constraints, evaluator, conditions: vec![], aggregate, method }
    }

    /// The metrics `names` of `v`: on the one road, or aggregated over the conditions
    /// ([`Aggregate::combine`]: the first combined, every other at its worst).
    ///
    /// # Errors
    /// As [`Evaluator::evaluate`].
    pub fn metrics_of(&self, v: &Vehicle, names: &[Metric]) -> Result<Vec<f64>> {
        if self.conditions.is_empty() {
            return self.evaluator.evaluate(v, names);
        }
        Ok(self.aggregate.combine(&self.each(v, names)?))
    }

    /// The roads of the conditions, or the evaluator's one road without conditions.
    fn roads(&self) -> Vec<RoadSettings> {
        if self.conditions.is_empty() {
            return vec![self.evaluator.road.clone()];
        }
        self.conditions.iter().map(|c| c.road.clone()).collect()
    }

    /// The metrics `names` of `v` in each condition, or on the evaluator's one road (one row)
    /// without conditions.
    fn each(&self, v: &Vehicle, names: &[Metric]) -> Result<Vec<Vec<f64>>> {
        self.evaluator.evaluate_on(v, names, &self.roads())
    }
}

/// One constraint at the optimum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConstraintValue {
    /// The metric.
    pub name: String,
    /// Its value at the optimum.
    pub value: f64,
    /// Its limit.
    pub limit: f64,
    /// Whether the value is within the limit: value ≤ limit·(1 + `rel_tolerance`).
    pub satisfied: bool,
    /// The relative tolerance `satisfied` allows on the limit (the search's own, 1e-6), so that
    /// a value a hair over the limit is reported as what it is.
    pub rel_tolerance: f64,
}

/// The named objective value.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ObjectiveValue {
    /// The metric.
    pub name: String,
    /// Its value at the optimum.
    pub value: f64,
}

/// The result of [`optimize`].
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Optimum {
    /// The free keys' values, in the order given.
    pub values: Vec<(String, f64)>,
    /// The objective at the optimum.
    pub objective: ObjectiveValue,
    /// Each constraint at the optimum.
    pub constraints: Vec<ConstraintValue>,
    /// The search that ran: `gradient` (SQP) or `nelder-mead`, or both where the gradient
    /// search met a design that could not be built or solved and Nelder–Mead searched from the
    /// same start.
    pub method: &'static str,
    /// Designs evaluated: each design whose metrics were computed, and with the gradient search
    /// each semi-analytic gradient (one more decomposition of its design; its keys' two builds
    /// each are not solved) and each finite-difference design.
    pub evaluations: usize,
    /// Designs skipped because their model could not be built or solved, with the reason.
    pub skipped: Vec<String>,
    /// How the objective was aggregated over several conditions, where there are any.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub aggregate: Option<String>,
    /// Each condition's objective and constraints at the optimum, where there are several.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub conditions: Vec<ConditionValues>,
}

/// Relative tolerance on a constraint's limit.
pub(crate) const FEASIBLE_RTOL: f64 = 1e-6;

/// Everything evaluated, shared by the sampling and the Nelder–Mead runs.
struct Search<'a> {
    p: &'a Problem,
    names: Vec<Metric>,
    evaluations: AtomicUsize,
    skipped: Mutex<Vec<String>>,
    /// (box point, metrics) of every design that evaluated.
    seen: Mutex<Vec<(Vec<f64>, Vec<f64>)>>,
}

impl<'a> Search<'a> {
    fn new(p: &'a Problem) -> Self {
        let mut names = vec![p.objective];
        names.extend(p.constraints.iter().map(|c| c.metric));
        Self {
            p,
            names,
            evaluations: AtomicUsize::new(0),
            skipped: Mutex::new(vec![]),
            seen: Mutex::new(vec![]),
        }
    }

    /// The design at box point `t` (clamped to the box).
    fn values(&self, t: &[f64]) -> Vec<f64> {
        self.p.free.iter().zip(t).map(|(f, t)| f.lo + t.clamp(0.0, 1.0) * (f.hi - f.lo)).collect()
    }

    /// The vehicle with the free keys at `x` (their values, not box points; not clamped).
    fn vehicle(&self, x: &[f64]) -> Result<Vehicle> {
        let mut d = self.p.doc.clone();
        for (f, v) in self.p.free.iter().zip(x) {
            d.set(&Override::number(&f.key, *v))?;
        }
        d.build()
    }

    /// The metrics at box point `t`, or `None` for a design that cannot be built or solved.
    fn metrics(&self, t: &[f64]) -> Option<Vec<f64>> {
        self.design(t, |v| {
            let m = self.p.metrics_of(v, &self.names)?;
            Ok((m.clone(), m))
        })
    }

    /// Evaluates the design at box point `t` (clamped to the box) with `f`, which returns the
    /// problem's metrics (objective, then each constraint), recorded as seen, and its own
    /// result; or `None` for a design that cannot be built or solved, recorded as skipped.
    fn design<R>(&self, t: &[f64], f: impl FnOnce(&Vehicle) -> Result<(Vec<f64>, R)>) -> Option<R> {
        self.evaluations.fetch_add(1, Ordering::Relaxed);
        let x = self.values(t);
        let run = || -> Result<(Vec<f64>, R)> {
            let (m, r) = f(&self.vehicle(&x)?)?;
            if m.iter().all(|v| v.is_finite()) {
                Ok((m, r))
            } else {
                Err(Error::NotFinite { what: "a metric".into() })
            }
        };
        match run() {
            Ok((m, r)) => {
                if let Ok(mut s) = self.seen.lock() {
                    s.push((t.iter().map(|v| v.clamp(0.0, 1.0)).collect(), m));
                }
                Some(r)
            }
            Err(e) => {
                if let Ok(mut s) = self.skipped.lock() {
                    let at: Vec<String> =
                        self.p.free.iter().zip(&x).map(|(f, v)| format!("{}={v}", f.key)).collect();
                    s.push(format!("{}: {e}", at.join(", ")));
                }
                None
            }
        }
    }

    /// The sum of squared relative constraint violations.
    fn violation(&self, m: &[f64]) -> f64 {
        self.p
            .constraints
            .iter()
            .zip(&m[1..])
            .map(|(c, v)| (v / c.limit - 1.0).max(0.0).powi(2))
            .sum()
    }

    fn feasible(&self, m: &[f64]) -> bool {
        self.p.constraints.iter().zip(&m[1..]).all(|(c, v)| *v <= c.limit * (1.0 + FEASIBLE_RTOL))
    }
}

/// The penalised cost of one Nelder–Mead stage.
struct Stage<'a, 'b> {
    search: &'b Search<'a>,
    mu: f64,
    scale: f64,
}

impl CostFunction for Stage<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;
    fn cost(&self, t: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        // outside the box: the clamped design plus a pull back inside
        let outside: f64 = t.iter().map(|v| (v - v.clamp(0.0, 1.0)).powi(2)).sum();
        Ok(match self.search.metrics(t) {
            Some(m) => m[0] / self.scale + self.mu * self.search.violation(&m) + 1e3 * outside,
            None => f64::MAX / 4.0,
        })
    }
}

/// A bound on the designs one [`optimize`] evaluates with `n_free` keys: the first sample, then
/// three starts of either search: three penalty stages × 150 Nelder–Mead iterations of up to
/// n + 2 evaluations each, or the gradient search's iterations of 2n finite-difference designs
/// and a line search each. A front of [`pareto`] runs one optimisation per design. For the work
/// cap: designs × frequencies.
pub fn max_evaluations(n_free: usize) -> usize {
    let nelder_mead = 3 * 150 * (n_free + 2);
    let sqp = (gradient::MAX_ITERS + 1) * (2 * n_free + 1 + gradient::LINE_SEARCH);
    sample_size(n_free) + 3 * nelder_mead.max(sqp)
}

/// Points per key of [`sample`]`(n)`: 64 for one key, 8 × 8 for two, 4³ for three, 2ⁿ above.
fn per_key(n: usize) -> usize {
    match n {
        1 => 64,
        2 => 8,
        3 => 4,
        _ => 2,
    }
}

/// The size of [`sample`]`(n)`, per_key(n)ⁿ (saturating).
fn sample_size(n: usize) -> usize {
    u32::try_from(n).ok().and_then(|e| per_key(n).checked_pow(e)).unwrap_or(usize::MAX)
}

/// A coarse sample of the unit box: 64 points for one key, 8 × 8 for two, 4³ for three, 2ⁿ above.
fn sample(n: usize) -> Vec<Vec<f64>> {
    let per = per_key(n);
    let mut pts: Vec<Vec<f64>> = vec![vec![]];
    for _ in 0..n {
        pts = pts
            .into_iter()
            .flat_map(|p| {
                (0..per).map(move |i| {
                    let mut q = p.clone();
                    q.push(i as f64 / (per - 1) as f64);
                    q
                })
            })
            .collect();
    }
    pts
}

/// One bounded Nelder–Mead run from `start` at penalty `mu`: the best box point.
fn nelder_mead(search: &Search<'_>, start: &[f64], mu: f64, scale: f64, size: f64) -> Vec<f64> {
    let n = start.len();
    let mut simplex = vec![start.to_vec()];
    for k in 0..n {
        let mut v = start.to_vec();
        // step inwards from a bound
        v[k] += if v[k] + size <= 1.0 { size } else { -size };
        simplex.push(v);
    }
    let run = || -> std::result::Result<Vec<f64>, argmin::core::Error> {
        let solver = NelderMead::new(simplex).with_sd_tolerance(1e-12)?;
        let res = Executor::new(Stage { search, mu, scale }, solver)
            .configure(|s| s.max_iters(150))
            .run()?;
        Ok(res.state().get_best_param().cloned().unwrap_or_else(|| start.to_vec()))
    };
    run().unwrap_or_else(|_| start.to_vec()).iter().map(|v| v.clamp(0.0, 1.0)).collect()
}

/// Minimises the objective subject to the constraints (module docs, "Method").
///
/// # Errors
/// An error of [`Evaluator::evaluate`] or [`Error::Override`] for a free key (checked on the
/// base design); [`OptimizeError::NoDesign`] when no design could be evaluated, or when no design
/// satisfies the constraints, naming the smallest value each violated constraint reached.
pub fn optimize(p: &Problem) -> Outcome<Optimum> {
    optimize_from(p, None, &|| {})
}

/// As [`optimize`], calling `tick` after the first sample and after each of the three penalty
/// stages of each of the three starts ([`OPTIMIZE_STEPS`] in all), from any thread.
///
/// # Errors
/// As [`optimize`].
pub fn optimize_with_progress(p: &Problem, tick: &(dyn Fn() + Sync)) -> Outcome<Optimum> {
    optimize_from(p, None, tick)
}

/// The steps [`optimize_with_progress`] reports: the sample, then 3 starts × 3 stages.
pub const OPTIMIZE_STEPS: usize = 10;

/// As [`optimize`], started from `start` (box coordinates) instead of a sample of the box.
pub(crate) fn optimize_from(
    p: &Problem,
    start: Option<Vec<f64>>,
    tick: &(dyn Fn() + Sync),
) -> Outcome<Optimum> {
    check(p)?;
    let search = Search::new(p);
    // the sample is evaluated in parallel but read in its own order, and the objective's scale
    // is that of the first design that evaluates: the same result whatever the thread count
    let (starts, scale) = match start {
        Some(s) => {
            let scale = search.metrics(&s).map(|m| m[0].abs());
            (vec![s], scale)
        }
        None => {
            let evaluated: Vec<(Vec<f64>, Option<Vec<f64>>)> = sample(p.free.len())
                .into_par_iter()
                .map(|t| {
                    let m = search.metrics(&t);
                    (t, m)
                })
                .collect();
            let scale = evaluated.iter().find_map(|(_, m)| m.as_ref().map(|m| m[0].abs()));
            let s = scale.filter(|v| *v > 0.0).unwrap_or(1.0);
            let mut scored: Vec<(f64, Vec<f64>)> = evaluated
                .into_iter()
                .filter_map(|(t, m)| m.map(|m| (m[0] / s + 1e3 * search.violation(&m), t)))
                .collect();
            scored.sort_by(|a, b| a.0.total_cmp(&b.0));
            (scored.into_iter().take(3).map(|x| x.1).collect(), scale)
        }
    };
    let scale = scale.filter(|v| *v > 0.0).unwrap_or(1.0);
    tick();
    let smooth = match p.method {
        Method::NelderMead => None,
        _ => gradient::Smooth::new(&search, scale),
    };
    if p.method == Method::Gradient && smooth.is_none() {
        return Err(Error::Unsupported {
            what: format!("the gradient method on the objective `{}`", p.objective),
            needs: "a smooth problem: a road r.m.s. objective of one channel or corner (not \
                    mean_dci, NAME.max or the worst of several conditions) and no mean_dci or \
                    point_accel_rms_wk.max constraint (the Nelder–Mead method takes any)",
            key: "method",
        }
        .into());
    }
    let size = if starts.len() == 1 { 0.02 } else { 0.1 };
    let fell_back = std::sync::atomic::AtomicBool::new(false);
    starts.par_iter().for_each(|s| {
        // a start whose gradient search met a design that fails is searched by Nelder–Mead too
        let sqp = smooth.as_ref().map(|sm| sm.sqp(s, tick));
        if sqp == Some(false) {
            fell_back.store(true, Ordering::Relaxed);
        }
        if sqp != Some(true) {
            let mut t = s.clone();
            for mu in [1e2, 1e4, 1e6] {
                t = nelder_mead(&search, &t, mu, scale, size);
                if sqp.is_none() {
                    tick();
                }
            }
        }
    });
    let method = match (smooth.is_some(), fell_back.load(Ordering::Relaxed)) {
        (true, false) => "gradient",
        (true, true) => "gradient, and nelder-mead from a start where a design failed",
        _ => "nelder-mead",
    };
    best(&search, method)
}

/// Checks the free keys, and the metrics on the file's own design (a design inside the bounds
/// may be one the model refuses: those are skipped during the search, not errors).
fn check(p: &Problem) -> Result<()> {
    check_free(&p.free)?;
    for f in &p.free {
        if p.doc.number(&f.key).is_none() {
            return Err(Error::Override {
                spec: format!("{}={}:{}", f.key, f.lo, f.hi),
                message: format!("{} has no numeric key `{}`", p.doc.path().display(), f.key),
            });
        }
    }
    let mut names = vec![p.objective];
    names.extend(p.constraints.iter().map(|c| c.metric));
    p.aggregate.check(p.conditions.len())?;
    p.metrics_of(&p.doc.build()?, &names).map(|_| ())
}

/// The best feasible design seen, or the error that says how close the search came.
fn best(search: &Search<'_>, method: &'static str) -> Outcome<Optimum> {
    let p = search.p;
    let seen = search.seen.lock().map(|s| s.clone()).unwrap_or_default();
    let skipped = search.skipped.lock().map(|s| s.clone()).unwrap_or_default();
    if seen.is_empty() {
        return Err(OptimizeError::NoDesign {
            problem: "no design could be evaluated",
            detail: skipped.first().cloned().unwrap_or_default(),
        });
    }
    let Some((t, m)) =
        seen.iter().filter(|(_, m)| search.feasible(m)).min_by(|a, b| a.1[0].total_cmp(&b.1[0]))
    else {
        let reached: Vec<String> = p
            .constraints
            .iter()
            .enumerate()
            .map(|(k, c)| {
                let lo = seen.iter().map(|s| s.1[k + 1]).fold(f64::INFINITY, f64::min);
                format!("{} reached {lo} at best (limit {})", c.metric, c.limit)
            })
            .collect();
        return Err(OptimizeError::NoDesign {
            problem: "the constraints cannot be met within the bounds",
            detail: reached.join("; "),
        });
    };
    let x = search.values(t);
    let conditions = if p.conditions.is_empty() {
        vec![]
    } else {
        let mut d = p.doc.clone();
        for (f, v) in p.free.iter().zip(&x) {
            d.set(&Override::number(&f.key, *v))?;
        }
        conditions::per_condition(p, &p.each(&d.build()?, &search.names)?)
    };
    Ok(Optimum {
        values: p.free.iter().map(|f| f.key.clone()).zip(x).collect(),
        objective: ObjectiveValue { name: p.objective.to_string(), value: m[0] },
        constraints: p
            .constraints
            .iter()
            .zip(&m[1..])
            .map(|(c, v)| ConstraintValue {
                name: c.metric.to_string(),
                value: *v,
                limit: c.limit,
                satisfied: *v <= c.limit * (1.0 + FEASIBLE_RTOL),
                rel_tolerance: FEASIBLE_RTOL,
            })
            .collect(),
        method,
        evaluations: search.evaluations.load(Ordering::Relaxed),
        skipped,
        aggregate: (!p.conditions.is_empty()).then(|| p.aggregate.describe()),
        conditions,
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn the_sample_size_is_the_samples() {
        for n in 1..=6 {
            assert_eq!(super::sample_size(n), super::sample(n).len(), "{n} keys");
        }
    }
}
