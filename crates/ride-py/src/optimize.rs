//! `Vehicle.optimize` and `Vehicle.pareto`: constrained design optimisation and trade-off fronts
//! (`ride::optimize`) from Python. A problem is built from the arguments as `ride optimize`
//! builds it from its flags, and the result crosses as JSON text: the library's `Optimum`, or a
//! front's points and its evaluation count.

use crate::{Vehicle, guard};
use pyo3::prelude::*;
use ride::optimize::{Aggregate, Condition, Constraint, Evaluator, FreeKey, Problem};
use ride::random_road::RoadSpec;
use serde::Serialize;

/// The arguments a problem is built from, as the Python layer passes them: a dict.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct Spec {
    free: Vec<(String, f64, f64)>,
    constraints: Vec<(String, f64)>,
    road_class: String,
    speed: f64,
    conditions: Vec<String>,
    aggregate: String,
    weights: Vec<f64>,
    method: String,
    points: i64,
}

/// The problem of `spec` on the vehicle file `v`, minimising `objective`.
fn problem(v: &Vehicle, spec: &Spec, objective: &str) -> Result<Problem, String> {
    let s = |e: ride::Error| e.to_string();
    let free = spec
        .free
        .iter()
        .map(|(k, lo, hi)| FreeKey::parse(&format!("{k}={lo}:{hi}")).map_err(s))
        .collect::<Result<Vec<_>, _>>()?;
    ride::optimize::check_free(&free).map_err(s)?;
    let constraints = spec
        .constraints
        .iter()
        .map(|(m, limit)| Constraint::parse(&format!("{m}<={limit}")).map_err(s))
        .collect::<Result<Vec<_>, _>>()?;
    let points = usize::try_from(spec.points)
        .map_err(|_| format!("points = {}: expected a number of frequencies ≥ 2", spec.points))?;
    let base = RoadSpec { points, ..RoadSpec::new(&spec.road_class, spec.speed) };
    let conditions = spec
        .conditions
        .iter()
        .map(|c| Condition::parse(c, &base).map_err(s))
        .collect::<Result<Vec<_>, _>>()?;
    let evaluator = Evaluator::new(base.check().map_err(s)?, None).map_err(s)?;
    let objective = objective.parse().map_err(s)?;
    let mut p = Problem::new(v.doc.clone(), free, objective, constraints, evaluator);
    p.aggregate = Aggregate::named(&spec.aggregate, &spec.weights, conditions.len()).map_err(s)?;
    p.conditions = conditions;
    p.method = spec.method.parse().map_err(s)?;
    Ok(p)
}

/// The optimum of `objective` under `spec` on `vehicle`, as the JSON of `ride::optimize::Optimum`.
#[pyfunction]
pub fn optimize(
    py: Python<'_>,
    vehicle: &Bound<'_, Vehicle>,
    spec: Spec,
    objective: String,
) -> PyResult<String> {
    let v = vehicle.get();
    py.allow_threads(|| {
        guard(|| {
            let p = problem(v, &spec, &objective)?;
            let o = ride::optimize::optimize(&p).map_err(|e| e.to_string())?;
            serde_json::to_string(&o).map_err(|e| e.to_string())
        })
    })
}

/// A front and the designs it evaluated.
#[derive(Serialize)]
struct Front {
    front: Vec<ride::optimize::FrontPoint>,
    evaluations: usize,
}

/// The front between metrics `a` and `b` with `designs` designs under `spec` on `vehicle`, as
/// JSON: `{"front": [{"values": [[key, value], …], "metrics": [a, b]}, …], "evaluations": n}`.
#[pyfunction]
pub fn pareto(
    py: Python<'_>,
    vehicle: &Bound<'_, Vehicle>,
    spec: Spec,
    a: String,
    b: String,
    designs: usize,
) -> PyResult<String> {
    let v = vehicle.get();
    py.allow_threads(|| {
        guard(|| {
            let p = problem(v, &spec, &a)?;
            let (ma, mb) = (a.parse().map_err(|e: ride::Error| e.to_string())?, b.parse());
            let mb = mb.map_err(|e: ride::Error| e.to_string())?;
            let (front, evaluations) =
                ride::optimize::pareto(&p, ma, mb, designs).map_err(|e| e.to_string())?;
            serde_json::to_string(&Front { front, evaluations }).map_err(|e| e.to_string())
        })
    })
}
