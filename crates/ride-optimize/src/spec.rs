//! What a problem is stated in: its free keys and their bounds (`KEY=LO:HI`), its constraints
//! (`METRIC<=LIMIT`) and the search method, each parsed and checked.

use ride_core::Error;
use ride_core::Result;
use ride_core::metrics::Metric;
use serde::{Deserialize, Serialize};

/// A free key and its bounds, `KEY=LO:HI`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct FreeKey {
    /// Dotted key path, for example `front.damping`.
    pub key: String,
    /// Lower bound, in the key's unit.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

impl FreeKey {
    /// Parses `KEY=LO:HI`.
    ///
    /// # Errors
    /// [`Error::Override`] unless LO and HI are finite numbers with LO < HI.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = |m: &str| Error::Override { spec: spec.into(), message: m.into() };
        let (key, range) = spec.split_once('=').ok_or_else(|| bad("expected KEY=LO:HI"))?;
        let (lo, hi) = range.split_once(':').ok_or_else(|| bad("expected KEY=LO:HI"))?;
        let num = |s: &str| s.trim().parse::<f64>().unwrap_or(f64::NAN);
        Self::new(key.trim(), num(lo), num(hi)).map_err(|e| match e {
            Error::Override { message, .. } => bad(&message),
            other => other,
        })
    }

    /// The key `key` free between `lo` and `hi`.
    ///
    /// # Errors
    /// [`Error::Override`] unless LO and HI are finite numbers with LO < HI.
    pub fn new(key: &str, lo: f64, hi: f64) -> Result<Self> {
        let bad = |m: &str| Error::Override { spec: format!("{key}={lo}:{hi}"), message: m.into() };
        if !(lo.is_finite() && hi.is_finite()) {
            return Err(bad("LO and HI must be finite numbers"));
        }
        if lo >= hi {
            return Err(bad("expected LO < HI"));
        }
        Ok(Self { key: key.into(), lo, hi })
    }
}

/// A constraint `METRIC<=LIMIT`.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct Constraint {
    /// The metric.
    pub metric: Metric,
    /// Its upper limit, in the metric's unit.
    pub limit: f64,
}

impl Constraint {
    /// Parses `METRIC<=LIMIT`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`constraint`) unless the form is right and LIMIT is a finite
    /// number > 0; [`Error::UnknownName`] for a METRIC that is no metric.
    pub fn parse(spec: &str) -> Result<Self> {
        let bad = || {
            Error::setting(
                "constraint",
                spec,
                "METRIC<=LIMIT with a finite LIMIT > 0, for example suspension_travel_rms<=0.01",
            )
        };
        let (m, l) = spec.split_once("<=").ok_or_else(bad)?;
        let limit: f64 = l.trim().parse().map_err(|_| bad())?;
        if !(limit.is_finite() && limit > 0.0) || m.trim().is_empty() {
            return Err(bad());
        }
        Ok(Self { metric: m.trim().parse()?, limit })
    }

    /// `metric` at most `limit`.
    ///
    /// # Errors
    /// [`Error::InvalidSetting`] (`constraint`) unless `limit` is a finite number > 0.
    pub fn new(metric: Metric, limit: f64) -> Result<Self> {
        if !(limit.is_finite() && limit > 0.0) {
            return Err(Error::setting(
                "constraint",
                format!("{metric}<={limit}"),
                "a finite LIMIT > 0, for example suspension_travel_rms<=0.01",
            ));
        }
        Ok(Self { metric, limit })
    }
}

/// How [`super::optimize`] searches (its module docs, "Method").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum Method {
    /// The gradient search where the problem is smooth, else Nelder–Mead.
    #[default]
    Auto,
    /// Sequential quadratic programming with finite-difference gradients; refused for a problem
    /// that is not smooth (`mean_dci`, `NAME.max` or the worst of several conditions as the
    /// objective; a `mean_dci` or `point_accel_rms_wk.max` constraint).
    Gradient,
    /// Bounded Nelder–Mead with an exterior penalty, for any metric.
    NelderMead,
}

impl std::str::FromStr for Method {
    type Err = Error;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "auto" => Ok(Self::Auto),
            "gradient" => Ok(Self::Gradient),
            "nelder-mead" => Ok(Self::NelderMead),
            _ => Err(Error::setting("method", s, "auto, gradient or nelder-mead")),
        }
    }
}

/// The most free keys of a problem: its first sample has 2^n designs above three keys, 4096 at
/// twelve.
pub const MAX_FREE_KEYS: usize = 12;

/// Checks a problem's free keys: at least one, at most [`MAX_FREE_KEYS`], each key once.
///
/// # Errors
/// [`Error::InvalidSetting`] (`free`) naming the count or the repeated key.
pub fn check_free(free: &[FreeKey]) -> Result<()> {
    if free.is_empty() {
        return Err(Error::setting("free", "none", "at least one KEY=LO:HI"));
    }
    if free.len() > MAX_FREE_KEYS {
        return Err(Error::setting(
            "free",
            format!("{} keys", free.len()),
            format!(
                "at most {MAX_FREE_KEYS} free keys: the first sample of the box has 2^n designs"
            ),
        ));
    }
    if let Some((i, f)) =
        free.iter().enumerate().find(|(i, f)| free[..*i].iter().any(|g| g.key == f.key))
    {
        return Err(Error::setting(
            "free",
            &f.key,
            format!("each key once (it is given again as free key {})", i + 1),
        ));
    }
    Ok(())
}
