//! Typed request specifications: what a face asks of a vehicle, as data.
//!
//! The command line's flags, the explorer server's JSON and Python's keywords each build one of
//! these, and the computation reads only it: no face writes another face's syntax (a command
//! line, a `KEY=LO:HI` string) to reach the library. Each spec's `Default` owns the defaults
//! that the faces show (`ride frf`'s `--points` is [`GridSpec::FRF`]'s).
//!
//! | Spec | For |
//! |---|---|
//! | [`GridSpec`] | a frequency grid: limits, count and spacing, or a list |
//! | [`FrfSpec`] | the frequency response of every DOF and channel to an input pattern |
//! | [`PredictSpec`] | the seat acceleration and predicted DCI per frequency |
//! | [`SimSpec`] | a run in the time domain over a road profile |
//! | [`ProblemSpec`] | a design problem: free keys, objective, constraints, roads, method |
//! | [`crate::random_road::RoadSpec`] | an ISO 8608 road at a speed |

use crate::Result;
use crate::grid::{FrequencyGrid, Spacing};
use crate::metrics::Metric;
pub use crate::optimize::ConditionSpec;
use crate::optimize::{Aggregate, Condition, Constraint, FreeKey, Method};
use crate::pipeline::{Settings, Stimulus};
use crate::random_road::RoadSpec;
use crate::vehicle::{InputPattern, Vehicle};
use ride_psycho::stevens::Motion;

/// A frequency grid as asked: `points` frequencies from `f_min` to `f_max` (Hz) spaced as
/// `spacing`, or the list `freqs` (Hz) instead.
#[derive(Debug, Clone, PartialEq)]
pub struct GridSpec {
    /// Lowest frequency, Hz.
    pub f_min: f64,
    /// Highest frequency, Hz.
    pub f_max: f64,
    /// Number of frequencies.
    pub points: usize,
    /// Linear or logarithmic steps.
    pub spacing: Spacing,
    /// Explicit frequencies, Hz, instead of the limits.
    pub freqs: Option<Vec<f64>>,
}

impl GridSpec {
    /// `ride frf`'s grid: 300 linear steps over 0.1–30 Hz.
    pub const FRF: Self = Self::linear(0.1, 30.0, 300);
    /// `ride predict`'s grid: 281 linear steps over 1–15 Hz (0.05 Hz apart, the paper's band).
    pub const PREDICT: Self = Self::linear(1.0, 15.0, 281);

    /// `points` linear steps over `f_min`–`f_max` (Hz).
    pub const fn linear(f_min: f64, f_max: f64, points: usize) -> Self {
        Self { f_min, f_max, points, spacing: Spacing::Linear, freqs: None }
    }

    /// The grid.
    ///
    /// # Errors
    /// [`crate::Error::InvalidSetting`] naming `frequencies`, `f_min`, `f_max` or `points`.
    pub fn grid(&self) -> Result<FrequencyGrid> {
        match &self.freqs {
            Some(f) => FrequencyGrid::from_list(f.clone()),
            None => FrequencyGrid::new(self.f_min, self.f_max, self.points, self.spacing),
        }
    }

    /// The number of frequencies the grid has.
    pub fn len(&self) -> usize {
        self.freqs.as_ref().map_or(self.points, Vec::len)
    }

    /// Whether the grid has no frequency (always refused by [`GridSpec::grid`]).
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

/// The frequency response of every DOF (and of `channels`) to the input pattern `input`.
#[derive(Debug, Clone, PartialEq)]
pub struct FrfSpec {
    /// The input pattern: `heave` (quarter car); `heave`, `pitch`, `roll` or `wheel_fl` … (full
    /// vehicle).
    pub input: String,
    /// The frequencies.
    pub grid: GridSpec,
    /// Speed, m/s: the rear wheels lag the front by wheelbase/speed (`None`: all in phase).
    pub speed: Option<f64>,
    /// Output channels added to the DOFs (`seat_accel`, `tyre_force_fl`, …).
    pub channels: Vec<String>,
}

impl FrfSpec {
    /// The default input pattern.
    pub const DEFAULT_INPUT: &'static str = "heave";

    /// The input pattern `input` names on `vehicle`, its rear wheels delayed by
    /// wheelbase/`speed` where a speed is given.
    ///
    /// # Errors
    /// [`crate::Error::UnknownName`] (`input`) for a pattern `vehicle` does not have, listing
    /// its patterns; [`crate::Error::InvalidSetting`] (`speed`) for a speed that is not finite
    /// and > 0.
    pub fn pattern(&self, vehicle: &Vehicle) -> Result<InputPattern> {
        let input = vehicle.input(&self.input)?;
        match self.speed {
            Some(speed) => input.at_speed(vehicle, speed),
            None => Ok(input),
        }
    }
}

impl Default for FrfSpec {
    fn default() -> Self {
        Self {
            input: Self::DEFAULT_INPUT.into(),
            grid: GridSpec::FRF,
            speed: None,
            channels: vec![],
        }
    }
}

/// The seat acceleration and the predicted DCI per frequency (section 3.4 of the paper).
#[derive(Debug, Clone, PartialEq)]
pub struct PredictSpec {
    /// `heave`, `pitch`, `roll`, or `all` (a quarter car: heave).
    pub input: String,
    /// Velocity amplitude at each wheel, m/s.
    pub velocity: f64,
    /// The stimulus DOF (`None`: the occupant's vertical acceleration).
    pub stimulus: Option<String>,
    /// Predict outside the fitted frequencies (flagged) instead of failing.
    pub extrapolate: bool,
    /// Speed, m/s: the rear wheels' delay (`None`: all wheels in phase).
    pub speed: Option<f64>,
    /// The frequencies.
    pub grid: GridSpec,
}

impl PredictSpec {
    /// The default input: every pattern.
    pub const DEFAULT_INPUT: &'static str = "all";

    /// The input patterns `input` names: one, or with `all` every pattern of the full vehicle
    /// and heave alone for a quarter car's one wheel.
    ///
    /// # Errors
    /// [`crate::Error::UnknownName`] (`input`) for another name, listing the valid ones.
    pub fn motions(&self, vehicle: &Vehicle) -> Result<Vec<Motion>> {
        match self.input.as_str() {
            "all" if matches!(vehicle, Vehicle::QuarterCar(_)) => Ok(vec![Motion::Heave]),
            "all" => Ok(Motion::ALL.to_vec()),
            s => s.parse::<Motion>().map(|m| vec![m]).map_err(|_| {
                let known = Motion::ALL.iter().map(|m| m.name()).chain([Self::DEFAULT_INPUT]);
                crate::Error::unknown("input", s, known)
            }),
        }
    }

    /// The prediction's settings on `vehicle` over `grid` (the spec's [`GridSpec::grid`], which
    /// the caller builds once and names in its own terms): the velocity amplitude, the stimulus,
    /// extrapolation, and the rear wheels' delay at `speed`.
    ///
    /// # Errors
    /// [`crate::Error::InvalidSetting`] naming `velocity` for an amplitude that is not finite
    /// and > 0, or `speed`; [`crate::Error::Unsupported`] (`speed`) for a speed on a quarter car.
    pub fn settings(&self, vehicle: &Vehicle, grid: FrequencyGrid) -> Result<Settings> {
        if !(self.velocity.is_finite() && self.velocity > 0.0) {
            return Err(crate::Error::setting(
                "velocity",
                self.velocity,
                "a finite velocity amplitude > 0 m/s",
            ));
        }
        let rear_delay_s = match self.speed {
            Some(v) => {
                vehicle.as_full_vehicle("a speed (the rear wheels' delay)", "speed")?;
                vehicle.rear_delay(v)?
            }
            None => 0.0,
        };
        Ok(Settings {
            velocity: self.velocity,
            grid,
            stimulus: self.stimulus.clone().map_or(Stimulus::SeatVertical, Stimulus::Dof),
            extrapolate: self.extrapolate,
            rear_delay_s,
        })
    }
}

impl Default for PredictSpec {
    fn default() -> Self {
        Self {
            input: Self::DEFAULT_INPUT.into(),
            velocity: crate::pipeline::DEFAULT_VELOCITY,
            stimulus: None,
            extrapolate: false,
            speed: None,
            grid: GridSpec::PREDICT,
        }
    }
}

/// A run in the time domain, apart from its road.
#[derive(Debug, Clone, PartialEq)]
pub struct SimSpec {
    /// Speed, m/s (`None` with a speed profile).
    pub speed: Option<f64>,
    /// Time step, s.
    pub dt: f64,
    /// Duration, s (`None`: until the rear axle leaves the profile).
    pub duration: Option<f64>,
    /// Keep the linear, bilateral tyre, which pulls on the road where the wheel would lift.
    pub linear_tyre: bool,
}

impl SimSpec {
    /// The default time step, s ([`crate::simulate::SimSettings::DEFAULT_DT`]).
    pub const DEFAULT_DT: f64 = crate::simulate::SimSettings::DEFAULT_DT;

    /// The library's settings, with `speed_profile` instead of the speed where given.
    ///
    /// # Errors
    /// [`crate::Error::InvalidSetting`] naming `speed` where neither a speed nor a speed
    /// profile is given (the settings check every other value when a run starts).
    pub fn settings(
        &self,
        speed_profile: Option<std::sync::Arc<crate::simulate::SpeedProfile>>,
    ) -> Result<crate::simulate::SimSettings> {
        let speed = match (self.speed, &speed_profile) {
            (Some(v), _) => v,
            // the profile gives the speed at every step
            (None, Some(_)) => f64::NAN,
            (None, None) => {
                return Err(crate::Error::setting(
                    "speed",
                    "(none)",
                    "the speed, m/s, or a speed profile",
                ));
            }
        };
        Ok(crate::simulate::SimSettings {
            linear_tyre: self.linear_tyre,
            speed_profile,
            ..crate::simulate::SimSettings::new(speed, self.dt, self.duration)
        })
    }
}

impl Default for SimSpec {
    fn default() -> Self {
        Self { speed: None, dt: Self::DEFAULT_DT, duration: None, linear_tyre: false }
    }
}

/// A design problem as asked, before the vehicle and the perception model are joined to it.
#[derive(Debug, Clone, PartialEq)]
pub struct ProblemSpec {
    /// The free keys and their bounds.
    pub free: Vec<FreeKey>,
    /// The metric to minimise.
    pub objective: Metric,
    /// The constraints, each held in every condition.
    pub constraints: Vec<Constraint>,
    /// The base road (its speed NaN where none is given: then every condition must give one).
    pub road: RoadSpec,
    /// Road conditions evaluated together, each with its name (none: the base road alone).
    pub conditions: Vec<(String, ConditionSpec)>,
    /// How the objective combines the conditions: `weighted` or `worst`.
    pub aggregate: String,
    /// The conditions' weights, for `weighted` (none: equal).
    pub weights: Vec<f64>,
    /// The search.
    pub method: Method,
}

impl ProblemSpec {
    /// The default aggregate of the conditions.
    pub const DEFAULT_AGGREGATE: &'static str = "weighted";
    /// The default number of log-spaced frequencies where a road metric is a quadrature.
    pub const DEFAULT_POINTS: usize = 1000;

    /// A problem on `road` with every other field at its default.
    pub fn new(free: Vec<FreeKey>, objective: Metric, road: RoadSpec) -> Self {
        Self {
            free,
            objective,
            constraints: vec![],
            road,
            conditions: vec![],
            aggregate: Self::DEFAULT_AGGREGATE.into(),
            weights: vec![],
            method: Method::Auto,
        }
    }

    /// The checked conditions.
    ///
    /// # Errors
    /// As [`ConditionSpec::condition`].
    pub fn checked_conditions(&self) -> Result<Vec<Condition>> {
        self.conditions.iter().map(|(name, c)| c.condition(&self.road, name)).collect()
    }

    /// The problem on the vehicle file `doc`, with `stevens` for the metric `mean_dci`.
    ///
    /// # Errors
    /// [`crate::Error::InvalidSetting`] naming `speed` where the road has none and no condition
    /// gives one; the road's ([`RoadSpec::check`]), the conditions'
    /// ([`ConditionSpec::condition`]) and the aggregate's ([`Aggregate::named`]) errors.
    pub fn problem(
        &self,
        doc: crate::vehicle::VehicleDoc,
        stevens: Option<ride_psycho::stevens::StevensModel>,
    ) -> Result<crate::optimize::Problem> {
        let conditions = self.checked_conditions()?;
        if conditions.is_empty() && self.road.speed.is_nan() {
            return Err(crate::Error::setting(
                "speed",
                "(none)",
                "the road's speed, m/s (required unless every condition gives its own)",
            ));
        }
        let road = match conditions.first() {
            Some(first) if !self.road.speed.is_finite() => first.road.clone(),
            _ => self.road.check()?,
        };
        let evaluator = crate::optimize::Evaluator::new(road, stevens)?;
        let mut p = crate::optimize::Problem::new(
            doc,
            self.free.clone(),
            self.objective,
            self.constraints.clone(),
            evaluator,
        );
        p.aggregate = Aggregate::named(&self.aggregate, &self.weights, conditions.len())?;
        p.conditions = conditions;
        p.method = self.method;
        Ok(p)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_condition_is_named_by_its_fields_and_checked_over_its_base() {
        let c = ConditionSpec { class: Some("B".into()), speed: Some(35.0), ..Default::default() };
        assert_eq!(c.name(), "class=B,speed=35");
        let base = RoadSpec::new("C", f64::NAN);
        let checked = c.condition(&base, &c.name()).unwrap();
        assert!((checked.road.speed - 35.0).abs() < 1e-12);
        // ISO 8608 Table 1: class B's geometric mean G_d(n₀) = 64e-6 m³
        assert!((checked.road.road.gd_n0 - 64e-6).abs() < 1e-18);
        let no_speed = ConditionSpec { class: Some("B".into()), ..Default::default() };
        let e = no_speed.condition(&base, "class=B").unwrap_err();
        assert_eq!(e.setting_key(), Some("condition"));
    }

    #[test]
    fn the_grids_hold_what_the_commands_default_to() {
        assert_eq!(GridSpec::FRF.grid().unwrap().freqs().len(), 300);
        // 1–15 Hz in 0.05 Hz steps: (15 − 1)/0.05 + 1 = 281
        let p = GridSpec::PREDICT.grid().unwrap();
        assert!((p.freqs()[1] - p.freqs()[0] - 0.05).abs() < 1e-12);
        let list = GridSpec { freqs: Some(vec![2.0, 13.0]), ..GridSpec::FRF };
        assert_eq!(list.len(), 2);
        assert!(GridSpec { freqs: Some(vec![]), ..GridSpec::FRF }.grid().is_err());
    }
}
