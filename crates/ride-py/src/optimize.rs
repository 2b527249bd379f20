//! `Vehicle.optimize` and `Vehicle.pareto`: constrained design optimisation and trade-off fronts
//! (`ride::optimize`) from Python. A problem is built from the arguments as `ride optimize`
//! builds it from its flags (both build `ride::spec::ProblemSpec`, never `KEY=LO:HI` text), and
//! the result crosses as JSON text: the library's `Optimum`, or a
//! front's points and its evaluation count.

use crate::{Vehicle, guard};
use pyo3::prelude::*;
use ride::optimize::{Constraint, FreeKey, Problem};
use ride::random_road::RoadSpec;
use ride::spec::{ConditionSpec, ProblemSpec};
use serde::Serialize;

/// A road condition as the Python layer passes it: the text `class=C,speed=25`, or the fields
/// (class, speed, gd_n0, tracks) of a mapping.
#[derive(FromPyObject)]
pub enum ConditionArg {
    Text(String),
    Fields((Option<String>, Option<f64>, Option<f64>, Option<String>)),
}

/// The arguments a problem is built from, as the Python layer passes them: a dict.
#[derive(FromPyObject)]
#[pyo3(from_item_all)]
pub struct Spec {
    free: Vec<(String, f64, f64)>,
    constraints: Vec<(String, f64)>,
    road_class: String,
    /// None: every condition gives its own.
    speed: Option<f64>,
    conditions: Vec<ConditionArg>,
    aggregate: String,
    weights: Vec<f64>,
    method: String,
    points: i64,
}

/// The library's problem spec of the arguments, minimising `objective`: the one `ride optimize`
/// builds from its flags and `ride serve` from its JSON.
fn problem_spec(spec: &Spec, objective: &str) -> ride::Result<ProblemSpec> {
    let free = spec
        .free
        .iter()
        .map(|(k, lo, hi)| FreeKey::new(k, *lo, *hi))
        .collect::<ride::Result<Vec<_>>>()?;
    ride::optimize::check_free(&free)?;
    let constraints = spec
        .constraints
        .iter()
        .map(|(m, limit)| Constraint::new(m.parse()?, *limit))
        .collect::<ride::Result<Vec<_>>>()?;
    let points = usize::try_from(spec.points)
        .map_err(|_| ride::Error::setting("points", spec.points, "a number of frequencies ≥ 2"))?;
    let road =
        RoadSpec { points, ..RoadSpec::new(&spec.road_class, spec.speed.unwrap_or(f64::NAN)) };
    let conditions = spec
        .conditions
        .iter()
        .map(|c| {
            Ok(match c {
                ConditionArg::Text(t) => (t.trim().to_string(), ConditionSpec::parse(t)?),
                ConditionArg::Fields((class, speed, gd_n0, tracks)) => {
                    let c = ConditionSpec {
                        class: class.clone(),
                        speed: *speed,
                        gd_n0: *gd_n0,
                        tracks: tracks.clone(),
                    };
                    (c.name(), c)
                }
            })
        })
        .collect::<ride::Result<Vec<_>>>()?;
    Ok(ProblemSpec {
        constraints,
        conditions,
        aggregate: spec.aggregate.clone(),
        weights: spec.weights.clone(),
        method: spec.method.parse()?,
        ..ProblemSpec::new(free, objective.parse()?, road)
    })
}

/// The problem of `spec` on the vehicle file `v`, minimising `objective`.
fn problem(v: &Vehicle, spec: &Spec, objective: &str) -> Result<Problem, String> {
    let s = |e: ride::Error| e.to_string();
    problem_spec(spec, objective).and_then(|p| p.problem(v.doc.clone(), None)).map_err(s)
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
