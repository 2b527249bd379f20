//! The typed requests of `ride serve`'s API (docs/explorer.md, "Requests"). Each endpoint's
//! body is deserialised into its type, unknown keys refused (`deny_unknown_fields`), and every
//! field has a type and a bound; each request then becomes the library's own spec
//! (`ride::spec`), the one the command line's flags build. No field names a file, an output or
//! a format: the server reads only the files on its command line and writes none.

use ride::grid::Spacing;
use ride::random_road::RoadSpec;
use ride::spec::{FrfSpec, GridSpec, PredictSpec, SimSpec};
use serde::Deserialize;

pub(super) use super::serve_bounds::{
    Count, List, MAX_FREQS, MAX_ITEMS, MAX_ROAD_M, Name, Set, VehicleRef,
};

/// A request type: the vehicle fields every endpoint takes (with `+ road`, the road fields of
/// `ride::random_road::RoadSpec` too), then its own; unknown keys are refused.
macro_rules! request {
    ($(#[$m:meta])* $name:ident + road { $($body:tt)* }) => {
        request! {
            $(#[$m])*
            $name {
                /// ISO 8608 class A–H.
                class: Option<Name>,
                /// G_d(n₀) instead of the class's, m³.
                gd_n0: Option<f64>,
                /// Waviness w.
                waviness: Option<f64>,
                /// Spatial band, lower end, cycles/m.
                n_min: Option<f64>,
                /// Spatial band, upper end, cycles/m.
                n_max: Option<f64>,
                /// The left and right tracks (as `--tracks`).
                tracks: Option<Name>,
                /// Lowest frequency, Hz.
                f_min: Option<f64>,
                /// Highest frequency, Hz.
                f_max: Option<f64>,
                /// Number of log-spaced frequencies where a metric is a quadrature.
                points: Option<Count<MAX_FREQS>>,
                $($body)*
            }
        }

        impl $name {
            /// The road at `speed` (m/s; NaN where conditions give it), on `points` frequencies
            /// unless the request says.
            pub(super) fn road(&self, speed: f64, points: usize) -> RoadSpec {
                let d = RoadSpec::new(DEFAULT_CLASS, speed);
                let name = |n: &Option<Name>, d: String| n.as_ref().map_or(d, |n| n.0.clone());
                RoadSpec {
                    class: name(&self.class, d.class),
                    gd_n0: self.gd_n0,
                    waviness: self.waviness.unwrap_or(d.waviness),
                    n_min: self.n_min.unwrap_or(d.n_min),
                    n_max: self.n_max.unwrap_or(d.n_max),
                    tracks: name(&self.tracks, d.tracks),
                    f_min: self.f_min.unwrap_or(d.f_min),
                    f_max: self.f_max.unwrap_or(d.f_max),
                    points: self.points.map_or(points, |p| p.0),
                    speed,
                }
            }
        }
    };
    ($(#[$m:meta])* $name:ident { $($(#[$fm:meta])* $field:ident: $ty:ty,)* }) => {
        $(#[$m])*
        #[derive(Debug, Deserialize)]
        #[serde(deny_unknown_fields)]
        pub(super) struct $name {
            /// A served file by its file name, or the text of a vehicle TOML file.
            pub vehicle: String,
            /// Overrides, dotted key path → value, as `--set KEY=VALUE`.
            #[serde(default)]
            pub set: Set,
            /// The damper curves' secant velocity for the frequency domain, m/s.
            pub linearise_velocity: Option<f64>,
            $($(#[$fm])* pub $field: $ty,)*
        }

        impl $name {
            /// The request's vehicle and its edits.
            pub(super) fn model(&self) -> VehicleRef<'_> {
                VehicleRef {
                    vehicle: &self.vehicle,
                    set: &self.set,
                    linearise_velocity: self.linearise_velocity,
                }
            }
        }
    };
}

/// The class of a road request that names none, as `--class`'s default.
pub(super) const DEFAULT_CLASS: &str = "C";

/// Frequencies as limits (Hz), a count and a spacing, or a list (Hz), over the defaults `d`.
fn grid(
    d: GridSpec,
    f_min: Option<f64>,
    f_max: Option<f64>,
    points: Option<Count<MAX_FREQS>>,
    spacing: Option<Spacing>,
    freqs: Option<List<f64, MAX_FREQS>>,
) -> GridSpec {
    GridSpec {
        f_min: f_min.unwrap_or(d.f_min),
        f_max: f_max.unwrap_or(d.f_max),
        points: points.map_or(d.points, |p| p.0),
        spacing: spacing.unwrap_or(d.spacing),
        freqs: freqs.map(|f| f.0),
    }
}

request! {
    /// `POST /api/frf`: as `ride frf`.
    FrfRequest {
        input: Option<Name>,
        f_min: Option<f64>,
        f_max: Option<f64>,
        points: Option<Count<MAX_FREQS>>,
        spacing: Option<Spacing>,
        freqs: Option<List<f64, MAX_FREQS>>,
        speed: Option<f64>,
        #[serde(default)]
        channels: List<Name, MAX_ITEMS>,
    }
}

impl FrfRequest {
    /// The library's spec, with its defaults where the request gives none.
    pub(super) fn spec(self) -> FrfSpec {
        let d = FrfSpec::default();
        FrfSpec {
            input: self.input.map_or(d.input, |n| n.0),
            grid: grid(d.grid, self.f_min, self.f_max, self.points, self.spacing, self.freqs),
            speed: self.speed,
            channels: self.channels.0.into_iter().map(|n| n.0).collect(),
        }
    }
}

request! {
    /// `POST /api/modes`: as `ride modes`.
    ModesRequest {
        #[serde(default)]
        shapes: bool,
    }
}

request! {
    /// `POST /api/predict`: as `ride predict`, with the server's `--stevens`.
    PredictRequest {
        input: Option<Name>,
        velocity: Option<f64>,
        stimulus: Option<Name>,
        #[serde(default)]
        extrapolate: bool,
        speed: Option<f64>,
        f_min: Option<f64>,
        f_max: Option<f64>,
        points: Option<Count<MAX_FREQS>>,
        freqs: Option<List<f64, MAX_FREQS>>,
    }
}

impl PredictRequest {
    /// The library's spec, with its defaults where the request gives none.
    pub(super) fn spec(self) -> PredictSpec {
        let d = PredictSpec::default();
        PredictSpec {
            input: self.input.map_or(d.input, |n| n.0),
            velocity: self.velocity.unwrap_or(d.velocity),
            stimulus: self.stimulus.map(|n| n.0),
            extrapolate: self.extrapolate,
            speed: self.speed,
            grid: grid(d.grid, self.f_min, self.f_max, self.points, None, self.freqs),
        }
    }
}

request! {
    /// `POST /api/random-road`: as `ride random-road`.
    RandomRoadRequest + road {
        speed: f64,
    }
}

/// A bump for `simulate`, as `ride profile --kind bump`: a half-sine `height` m high and
/// `width` m long starting `at` m along a road `length` m long, sampled every `dx` m.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Bump {
    pub height: Option<f64>,
    pub width: Option<f64>,
    pub at: Option<f64>,
    pub length: f64,
    pub dx: Option<f64>,
}

request! {
    /// `POST /api/simulate`: as `ride simulate` over a generated bump.
    SimulateRequest {
        bump: Bump,
        speed: f64,
        dt: Option<f64>,
        duration: Option<f64>,
        #[serde(default)]
        linear_tyre: bool,
    }
}

impl SimulateRequest {
    /// The library's spec of the run, with its defaults where the request gives none.
    pub(super) fn spec(&self) -> SimSpec {
        let d = SimSpec::default();
        SimSpec {
            speed: Some(self.speed),
            dt: self.dt.unwrap_or(d.dt),
            duration: self.duration,
            linear_tyre: self.linear_tyre,
        }
    }
}

/// A free key and its bounds, in the key's unit.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Free {
    pub key: Name,
    pub lo: f64,
    pub hi: f64,
}

/// A constraint: `metric` at most `limit`, in the metric's unit.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Limit {
    pub metric: Name,
    pub limit: f64,
}

/// A road condition: each field given replaces the base road's.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct Condition {
    pub class: Option<Name>,
    pub speed: Option<f64>,
    pub gd_n0: Option<f64>,
    pub tracks: Option<Name>,
}

/// How the objective combines the conditions.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(rename_all = "lowercase")]
pub(super) enum Aggregate {
    Weighted,
    Worst,
}

request! {
    /// `POST /api/optimize`: as `ride optimize`.
    OptimizeRequest + road {
        free: List<Free, { ride::optimize::MAX_FREE_KEYS }>,
        objective: Name,
        #[serde(default)]
        constraints: List<Limit, MAX_ITEMS>,
        speed: Option<f64>,
        #[serde(default)]
        conditions: List<Condition, MAX_ITEMS>,
        aggregate: Option<Aggregate>,
        #[serde(default)]
        weights: List<f64, MAX_ITEMS>,
        method: Option<ride::optimize::Method>,
    }
}

impl Condition {
    /// The library's condition spec.
    pub(super) fn spec(&self) -> ride::spec::ConditionSpec {
        ride::spec::ConditionSpec {
            class: self.class.as_ref().map(|n| n.0.clone()),
            speed: self.speed,
            gd_n0: self.gd_n0,
            tracks: self.tracks.as_ref().map(|n| n.0.clone()),
        }
    }
}

impl Aggregate {
    /// Its name, as the library takes it.
    pub(super) fn name(self) -> &'static str {
        match self {
            Self::Weighted => "weighted",
            Self::Worst => "worst",
        }
    }
}
