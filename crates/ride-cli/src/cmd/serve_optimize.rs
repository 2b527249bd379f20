//! `POST /api/optimize` of `ride serve`: the typed request as the library's problem spec
//! (`ride::spec::ProblemSpec`), built from its fields and never from `KEY=LO:HI` text.

use super::serve_requests::OptimizeRequest;
use crate::errors::usage;
use crate::model_args::Model;
use anyhow::Result;
use ride::optimize::{Constraint, FreeKey, Method};
use ride::spec::ProblemSpec;

/// The problem spec of the request.
fn spec(r: OptimizeRequest) -> Result<ProblemSpec> {
    let free = r
        .free
        .0
        .iter()
        .map(|f| FreeKey::new(&f.key.0, f.lo, f.hi).map_err(|e| usage("free", e)))
        .collect::<Result<_>>()?;
    let objective = r.objective.0.parse()?;
    let constraints = r
        .constraints
        .0
        .iter()
        .map(|c| Ok(Constraint::new(c.metric.0.parse()?, c.limit)?))
        .collect::<Result<_>>()?;
    let road = r.road(r.speed.unwrap_or(f64::NAN), ProblemSpec::DEFAULT_POINTS);
    let conditions: Vec<_> = r.conditions.0.iter().map(|c| (c.spec().name(), c.spec())).collect();
    if conditions.is_empty() && r.speed.is_none() {
        return Err(usage("speed", "the road's speed is required, m/s"));
    }
    Ok(ProblemSpec {
        constraints,
        conditions,
        aggregate: r.aggregate.map_or(ProblemSpec::DEFAULT_AGGREGATE, |a| a.name()).into(),
        weights: r.weights.0,
        method: r.method.unwrap_or(Method::Auto),
        ..ProblemSpec::new(free, objective, road)
    })
}

/// The optimum, as `ride optimize --format json` writes it.
pub(super) fn answer(m: &Model, r: OptimizeRequest) -> Result<String> {
    let spec = spec(r)?;
    let points = spec.road.points;
    let problem = spec.problem(m.linear_doc(), None)?;
    super::serve_api::json(&super::optimize::answer(&problem, points)?)
}
