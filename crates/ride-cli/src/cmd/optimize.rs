//! `ride optimize`: constrained design optimisation on one or several random roads
//! (`ride::optimize`), and the flags it shares with `ride pareto`.

use super::road_args::RoadArgs;
use crate::args::OutArgs;
use crate::errors::usage;
use crate::model_args::ModelArgs;
use crate::output::{ALL_FORMATS, Format, formats};
use crate::output::{Cell, Report, Rows};
use anyhow::Result;
use ride::metrics::Metric;
use ride::optimize::{Constraint, FreeKey, Optimum, Problem};
use ride::spec::{ConditionSpec, ProblemSpec};
use serde::Serialize;
use std::collections::BTreeMap;
use std::path::PathBuf;

/// The flags both commands share.
#[derive(Debug, clap::Args)]
pub struct Common {
    #[command(flatten)]
    model: ModelArgs,
    /// A free key and its bounds, KEY=LO:HI (repeatable), e.g. suspension.damping=500:5000.
    #[arg(long, required = true, value_name = "KEY=LO:HI")]
    free: Vec<String>,
    /// A constraint METRIC<=VALUE (repeatable), e.g. suspension_travel_rms<=0.01.
    #[arg(long, value_name = "METRIC<=VALUE")]
    constraint: Vec<String>,
    #[command(flatten)]
    road: RoadArgs,
    /// A road condition evaluated with the others (repeatable): KEY=VALUE pairs over the road
    /// flags, KEY one of class, speed, gd_n0, tracks; e.g. --condition class=C,speed=15
    /// --condition class=B,speed=35. Constraints hold in every condition.
    #[arg(long, value_name = "KEY=VALUE,…")]
    condition: Vec<String>,
    /// How the objective combines the conditions: weighted (by --weights, equal without) or
    /// worst.
    #[arg(long, default_value = "weighted", value_parser = ["weighted", "worst"])]
    aggregate: String,
    /// The conditions' weights, in their order, for --aggregate weighted.
    #[arg(long, value_delimiter = ',', allow_negative_numbers = true)]
    weights: Vec<f64>,
    /// Fitted Stevens parameters, for the metric mean_dci (heave input, 1–15 Hz, 0.25 Hz steps).
    #[arg(long)]
    stevens: Option<PathBuf>,
    /// The search: gradient (SQP, for road r.m.s. objectives), nelder-mead (any metric), or auto
    /// (gradient where the problem is smooth).
    #[arg(long, default_value = "auto", value_parser = ["auto", "gradient", "nelder-mead"])]
    method: String,
}

/// The flags of `ride optimize`.
#[derive(Debug, clap::Args)]
pub struct Args {
    #[command(flatten)]
    common: Common,
    /// The metric to minimise: a random-road metric (seat_accel_rms, seat_accel_rms_wk,
    /// body_accel_rms, suspension_travel_rms, tyre_force_rms, tyre_load_ratio; NAME.fl … or
    /// NAME.max for a full-vehicle corner) or mean_dci.
    #[arg(long)]
    objective: String,
    /// Number of log-spaced frequencies of the road integration, where it is one: on ISO 8608
    /// roads of waviness 2 the metrics are exact and need no frequencies (docs/design.md).
    #[arg(long, default_value_t = ride::spec::ProblemSpec::DEFAULT_POINTS)]
    points: usize,
    /// Output format.
    #[arg(long, value_parser = formats(ALL_FORMATS), default_value = "json")]
    format: Format,
    #[command(flatten)]
    out: OutArgs,
}

impl Common {
    /// The flags as the library's spec, for `objective` on roads integrated over `road_points`
    /// frequencies where a metric is a quadrature.
    fn spec(&self, objective: Metric, road_points: usize) -> Result<ProblemSpec> {
        let free = self
            .free
            .iter()
            .map(|f| FreeKey::parse(f).map_err(|e| usage("--free", e)))
            .collect::<Result<_>>()?;
        let constraints = self
            .constraint
            .iter()
            .map(|s| Constraint::parse(s).map_err(|e| usage("--constraint", e)))
            .collect::<Result<_>>()?;
        let road = self.road.spec(road_points);
        // each condition checked as written, so that its error quotes it
        let conditions = self
            .condition
            .iter()
            .map(|s| {
                let c = ConditionSpec::parse(s).map_err(|e| usage("--condition", e))?;
                c.condition(&road, s.trim()).map_err(|e| usage("--condition", e))?;
                Ok((s.trim().to_string(), c))
            })
            .collect::<Result<Vec<_>>>()?;
        Ok(ProblemSpec {
            constraints,
            conditions,
            aggregate: self.aggregate.clone(),
            weights: self.weights.clone(),
            method: self.method.parse().map_err(|e| usage("--method", e))?,
            ..ProblemSpec::new(free, objective, road)
        })
    }
}

/// The problem of the flags (the objective is filled in by each command).
pub(super) fn problem(c: &Common, objective: Metric, road_points: usize) -> Result<Problem> {
    let spec = c.spec(objective, road_points)?;
    let stevens = c.stevens.as_deref().map(ride::perception::read_model).transpose()?;
    Ok(spec.problem(c.model.linear_doc()?, stevens)?)
}

/// The result of `ride optimize`.
#[derive(Debug, Serialize)]
pub(crate) struct OptimizeReport {
    values: BTreeMap<String, f64>,
    objective: ride::optimize::ObjectiveValue,
    constraints: Vec<ride::optimize::ConstraintValue>,
    method: &'static str,
    evaluations: usize,
    skipped: Vec<String>,
    #[serde(skip_serializing_if = "Option::is_none")]
    aggregate: Option<String>,
    #[serde(skip_serializing_if = "Vec::is_empty")]
    conditions: Vec<ride::optimize::ConditionValues>,
    units: crate::output::Units,
}

impl Report for OptimizeReport {
    fn rows(&self) -> Rows {
        let mut r = Rows::new(&["name", "value", "limit", "satisfied"]);
        for (k, v) in &self.values {
            r.rows.push(vec![
                Cell::Text(k.clone()),
                Cell::Num(*v),
                Cell::Text(String::new()),
                Cell::Text(String::new()),
            ]);
        }
        r.rows.push(vec![
            Cell::Text(self.objective.name.clone()),
            Cell::Num(self.objective.value),
            Cell::Text(String::new()),
            Cell::Text(String::new()),
        ]);
        let each = self.conditions.iter().flat_map(|k| {
            let objective = (format!("{} [{}]", self.objective.name, k.name), k.objective, None);
            std::iter::once(objective).chain(
                k.constraints
                    .iter()
                    .map(|c| (format!("{} [{}]", c.name, k.name), c.value, Some(c))),
            )
        });
        let all = self.constraints.iter().map(|c| (c.name.clone(), c.value, Some(c))).chain(each);
        for (name, value, c) in all {
            r.rows.push(vec![
                Cell::Text(name),
                Cell::Num(value),
                c.map_or(Cell::Text(String::new()), |c| Cell::Num(c.limit)),
                Cell::Text(c.map(|c| c.satisfied.to_string()).unwrap_or_default()),
            ]);
        }
        r
    }
}

/// Runs `ride optimize`.
pub fn run(a: Args) -> Result<()> {
    a.out.refuse_plot("`ride optimize` has nothing to plot: its result is one design (`ride pareto` plots a front)")?;
    let objective: Metric = a.objective.parse()?;
    let p = problem(&a.common, objective, a.points)?;
    a.out.write(a.format, &answer(&p, a.points)?)
}

/// The optimum of `p`, its road metrics integrated over `points` frequencies where they are a
/// quadrature.
pub(crate) fn answer(p: &Problem, points: usize) -> Result<OptimizeReport> {
    ride::optimize::check_free(&p.free)?;
    let designs = ride::optimize::max_evaluations(p.free.len());
    crate::args::check_work("optimize (designs at most)", designs, points)?;
    let bar = crate::progress::Progress::new("optimize", ride::optimize::OPTIMIZE_STEPS, "steps");
    let o: Optimum = ride::optimize::optimize_with_progress(p, &|| bar.tick())?;
    bar.finish();
    for s in o.skipped.iter().take(5) {
        eprintln!("warning: skipped the design {s}");
    }
    let mut units: crate::output::Units =
        o.values.iter().map(|(k, _)| (k.clone(), crate::output::KEY_UNIT.into())).collect();
    for m in std::iter::once(p.objective).chain(p.constraints.iter().map(|c| c.metric)) {
        units.insert(m.to_string(), m.unit().into());
    }
    let report = OptimizeReport {
        units,
        values: o.values.into_iter().collect(),
        objective: o.objective,
        constraints: o.constraints,
        method: o.method,
        evaluations: o.evaluations,
        skipped: o.skipped,
        aggregate: o.aggregate,
        conditions: o.conditions,
    };
    Ok(report)
}
