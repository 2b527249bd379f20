//! Several road conditions at once: one design evaluated on each road and speed, its objective
//! aggregated over them and each constraint held in every one.

use super::{ConstraintValue, FEASIBLE_RTOL, Problem};
use ride_core::Error;
use ride_core::Result;
use ride_spectral::{RoadSettings, RoadSpec};
use serde::Serialize;

/// One road condition: a name (the spec as written) and its road.
#[derive(Debug, Clone, PartialEq)]
pub struct Condition {
    /// The condition as the user wrote it, for example `class=C,speed=25`.
    pub name: String,
    /// Its checked road.
    pub road: RoadSettings,
}

impl Condition {
    /// Parses `KEY=VALUE[,KEY=VALUE…]` over `base`: `class` (A–H), `speed` (m/s), `gd_n0` (m³)
    /// and `tracks` (as `--tracks`) replace the base road's.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`condition`) for a malformed pair or an unknown key; the road's
    /// own errors ([`RoadSpec::check`]) for its values.
    pub fn parse(spec: &str, base: &RoadSpec) -> Result<Self> {
        ConditionSpec::parse(spec)?.condition(base, spec.trim())
    }
}

/// One road condition of a problem over its base road: each given field replaces the base's.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ConditionSpec {
    /// ISO 8608 class A–H.
    pub class: Option<String>,
    /// Speed, m/s.
    pub speed: Option<f64>,
    /// G_d(n₀), m³.
    pub gd_n0: Option<f64>,
    /// `independent`, `identical`, `correlated=RHO` or `coherent=isotropic[:WIDTH]`.
    pub tracks: Option<String>,
}

/// The error of a condition `spec` that is not right, and `why`.
fn condition_error(spec: &str, why: &str) -> Error {
    Error::setting(
        "condition",
        spec,
        format!(
            "{why}: KEY=VALUE pairs separated by commas, KEY one of class, speed, gd_n0, tracks \
             (for example class=C,speed=25)"
        ),
    )
}

impl ConditionSpec {
    /// Parses `KEY=VALUE[,KEY=VALUE…]`, KEY one of `class` (A–H), `speed` (m/s), `gd_n0` (m³)
    /// and `tracks` (as a road's).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`condition`) for a malformed pair or an unknown key.
    pub fn parse(spec: &str) -> Result<Self> {
        let mut c = Self::default();
        for pair in spec.split(',').map(str::trim).filter(|p| !p.is_empty()) {
            let (k, v) =
                pair.split_once('=').ok_or_else(|| condition_error(spec, "a pair without `=`"))?;
            let num = || {
                v.trim()
                    .parse::<f64>()
                    .map_err(|_| condition_error(spec, &format!("`{k}` is not a number")))
            };
            match k.trim() {
                "class" => c.class = Some(v.trim().into()),
                "speed" => c.speed = Some(num()?),
                "gd_n0" => c.gd_n0 = Some(num()?),
                "tracks" => c.tracks = Some(v.trim().into()),
                other => return Err(condition_error(spec, &format!("unknown key `{other}`"))),
            }
        }
        Ok(c)
    }

    /// Its name, the fields given in the order class, speed, gd_n0, tracks: `class=C,speed=25`.
    pub fn name(&self) -> String {
        let mut parts = vec![];
        if let Some(c) = &self.class {
            parts.push(format!("class={c}"));
        }
        if let Some(s) = self.speed {
            parts.push(format!("speed={s}"));
        }
        if let Some(g) = self.gd_n0 {
            parts.push(format!("gd_n0={g}"));
        }
        if let Some(t) = &self.tracks {
            parts.push(format!("tracks={t}"));
        }
        parts.join(",")
    }

    /// The checked condition over `base`, named `name`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`condition`) without a speed here or in `base`; the road's
    /// own errors ([`RoadSpec::check`]).
    pub fn condition(&self, base: &RoadSpec, name: &str) -> Result<Condition> {
        let mut road = base.clone();
        if let Some(c) = &self.class {
            road.class.clone_from(c);
        }
        if let Some(s) = self.speed {
            road.speed = s;
        }
        if self.gd_n0.is_some() {
            road.gd_n0 = self.gd_n0;
        }
        if let Some(t) = &self.tracks {
            road.tracks.clone_from(t);
        }
        if !road.speed.is_finite() {
            return Err(condition_error(name, "no speed: give speed= here or a base speed"));
        }
        Ok(Condition { name: name.into(), road: road.check()? })
    }
}

/// How the objective is combined over the conditions; the constraints always hold in each.
#[derive(Debug, Clone, PartialEq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum Aggregate {
    /// Σ w_k·f_k / Σ w_k (equal weights when none are given).
    Weighted(Vec<f64>),
    /// max_k f_k.
    Worst,
}

impl Aggregate {
    /// The aggregate called `name` (`weighted`, with `weights` or equal weights without, or
    /// `worst`) over `n` conditions, checked ([`Aggregate::check`]).
    ///
    /// # Errors
    /// [`Error::InvalidSetting`]: `aggregate` for another name, or for an aggregate or weights
    /// given without conditions to combine; `weights` for weights with `worst`, or as
    /// [`Aggregate::check`].
    pub fn named(name: &str, weights: &[f64], n: usize) -> Result<Self> {
        let shown = || weights.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
        let a = match name {
            "weighted" => Aggregate::Weighted(weights.to_vec()),
            "worst" if weights.is_empty() => Aggregate::Worst,
            "worst" => {
                return Err(Error::setting("weights", shown(), "weights for weighted, not worst"));
            }
            other => return Err(Error::setting("aggregate", other, "weighted or worst")),
        };
        if n == 0 && (!weights.is_empty() || a == Aggregate::Worst) {
            return Err(Error::setting(
                "aggregate",
                name,
                "several conditions to combine: an aggregate and its weights combine the objective over several conditions",
            ));
        }
        a.check(n)?;
        Ok(a)
    }

    /// Checks the weights against `n` conditions: one each, finite, ≥ 0, summing to more than 0.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`weights`).
    pub fn check(&self, n: usize) -> Result<()> {
        let Aggregate::Weighted(w) = self else { return Ok(()) };
        let shown = || w.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",");
        if !w.is_empty() && w.len() != n {
            return Err(Error::setting(
                "weights",
                shown(),
                format!("one weight per condition ({n})"),
            ));
        }
        if w.iter().any(|x| !(x.is_finite() && *x >= 0.0))
            || (!w.is_empty() && w.iter().sum::<f64>() <= 0.0)
        {
            return Err(Error::setting("weights", shown(), "finite weights ≥ 0 with a sum > 0"));
        }
        Ok(())
    }

    /// The aggregate of one design's metrics over the conditions (`each[k]` is condition k's):
    /// the objective (index 0) combined, every other metric (a constraint) at its worst.
    pub fn combine(&self, each: &[Vec<f64>]) -> Vec<f64> {
        let n = each.first().map_or(0, Vec::len);
        (0..n)
            .map(|i| {
                let worst = each.iter().map(|m| m[i]).fold(f64::NEG_INFINITY, f64::max);
                match self {
                    Aggregate::Weighted(w) if i == 0 => {
                        let w = |k: usize| if w.is_empty() { 1.0 } else { w[k] };
                        let total: f64 = (0..each.len()).map(w).sum();
                        each.iter().enumerate().map(|(k, m)| w(k) * m[i]).sum::<f64>() / total
                    }
                    _ => worst,
                }
            })
            .collect()
    }

    /// `weighted w1,w2,…` (`equal` without weights) or `worst`.
    pub fn describe(&self) -> String {
        match self {
            Aggregate::Weighted(w) if w.is_empty() => "weighted, equal weights".into(),
            Aggregate::Weighted(w) => format!(
                "weighted {}",
                w.iter().map(|x| x.to_string()).collect::<Vec<_>>().join(",")
            ),
            Aggregate::Worst => "worst".into(),
        }
    }
}

/// One condition's metrics at the optimum.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ConditionValues {
    /// The condition, as written.
    pub name: String,
    /// The objective in this condition.
    pub objective: f64,
    /// Each constraint in this condition.
    pub constraints: Vec<ConstraintValue>,
}

/// Each condition's objective and constraints at the design `m_each` was evaluated for.
pub(super) fn per_condition(p: &Problem, m_each: &[Vec<f64>]) -> Vec<ConditionValues> {
    p.conditions
        .iter()
        .zip(m_each)
        .map(|(c, m)| ConditionValues {
            name: c.name.clone(),
            objective: m[0],
            constraints: p
                .constraints
                .iter()
                .zip(&m[1..])
                .map(|(k, v)| ConstraintValue {
                    name: k.metric.to_string(),
                    value: *v,
                    limit: k.limit,
                    satisfied: *v <= k.limit * (1.0 + FEASIBLE_RTOL),
                    rel_tolerance: FEASIBLE_RTOL,
                })
                .collect(),
        })
        .collect()
}
