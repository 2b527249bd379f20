//! The typed summary of the reproduction (`summary.json`): one optional entry per figure group,
//! so that a report row reads a field the compiler knows, never a string path.

use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;

/// The headline numbers of every computed figure group. A group that was not computed is
/// `None` (or an empty map) and is left out of the JSON.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Summary {
    /// Figures 4 and 5: χ statistics of the SYNTHETIC ratings.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub stevens: Option<StevensSummary>,
    /// Figures 6 and 7: the quarter cars.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quarter_car: Option<QuarterCarSummary>,
    /// Figures 8–10: interior local maxima `[freq_hz, magnitude]` per figure and column.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub local_maxima: BTreeMap<String, BTreeMap<String, Vec<[f64; 2]>>>,
    /// Table 3: modes and the seat geometry.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub table3: Option<Table3Summary>,
    /// Figures 11–13 and the ISO 2631-1 comparison.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub prediction: Option<PredictionSummary>,
    /// The class C road at 20 m/s (beyond the paper).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub random_road: Option<RoadSummary>,
    /// Readings of the paper beside the headline comparison.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub readings: Option<ReadingsSummary>,
}

impl Summary {
    /// Replaces each group of `self` with the one `newer` holds, keeping the groups `newer` did
    /// not compute (for `--only` runs, which recompute some groups).
    pub fn update(&mut self, newer: Summary) {
        fn take<T>(old: &mut Option<T>, new: Option<T>) {
            if new.is_some() {
                *old = new;
            }
        }
        take(&mut self.stevens, newer.stevens);
        take(&mut self.quarter_car, newer.quarter_car);
        self.local_maxima.extend(newer.local_maxima);
        take(&mut self.table3, newer.table3);
        take(&mut self.prediction, newer.prediction);
        take(&mut self.random_road, newer.random_road);
        take(&mut self.readings, newer.readings);
    }
}

/// χ statistics over frequency of one motion.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ChiStats {
    /// Mean χ over the fitted frequencies.
    pub chi_mean: f64,
    /// Sample standard deviation of χ over frequency.
    pub chi_sd: f64,
    /// Smallest χ.
    pub chi_min: f64,
    /// Largest χ.
    pub chi_max: f64,
    /// Number of fitted frequencies.
    pub frequencies: usize,
}

/// Figures 4 and 5.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct StevensSummary {
    /// Where the ratings come from (SYNTHETIC).
    pub data: String,
    /// Heave.
    pub heave: ChiStats,
    /// Pitch.
    pub pitch: ChiStats,
    /// Roll.
    pub roll: ChiStats,
}

/// The damping study of one quarter car (Figure 7), and its wheel-hop body transmissibility at
/// the file's damping (Figure 6).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DampingSummary {
    /// The damping that minimises the wheel-hop peak, N·s/m (to 0.1).
    pub optimal_damping_ns_per_m: f64,
    /// The wheel-hop peak at that damping, m/m.
    pub wheel_hop_peak_at_optimum: f64,
    /// The frequency of that peak, Hz.
    pub peak_freq_hz_at_optimum: f64,
    /// The wheel-hop peak at 1700 N·s/m, m/m.
    pub wheel_hop_peak_at_1700: f64,
    /// The wheel-hop peak at 2000 N·s/m, m/m.
    pub wheel_hop_peak_at_2000: f64,
    /// Body transmissibility at the wheel-hop peak, at the file's damping, m/m.
    pub wheel_hop_body_transmissibility: f64,
    /// The frequency of the wheel-hop peak at the file's damping, Hz.
    pub wheel_hop_freq_hz: f64,
}

/// Figures 6 and 7: both quarter cars.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuarterCarSummary {
    /// Kelvin-Voigt corner (Table 1).
    pub kelvin_voigt: DampingSummary,
    /// Maxwell corner (Table 2).
    pub maxwell: DampingSummary,
}

/// One mode of Table 3, paper against model.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table3Mode {
    /// The paper's name of the mode.
    pub mode: String,
    /// The paper's measured frequency, Hz.
    pub paper_hz: f64,
    /// The model's undamped natural frequency, Hz.
    pub model_natural_hz: f64,
}

/// The seat mount half-spacings: the fixture's and a fresh identification from 0.2 m.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SeatGeometry {
    /// The fixture's r_p, m.
    pub r_p_m: f64,
    /// The fixture's r_r, m.
    pub r_r_m: f64,
    /// r_p identified from 0.2 m, m.
    pub identified_r_p_m: f64,
    /// r_r identified from 0.2 m, m.
    pub identified_r_r_m: f64,
    /// The seat pitch mode reached, Hz.
    pub identified_pitch_hz: f64,
    /// The seat roll mode reached, Hz.
    pub identified_roll_hz: f64,
}

/// Table 3.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Table3Summary {
    /// The ten modes, in the paper's order.
    pub modes: Vec<Table3Mode>,
    /// The seat geometry.
    pub seat_geometry: SeatGeometry,
}

impl Table3Summary {
    /// The model frequency of the mode the paper calls `mode`.
    pub fn model_hz(&self, mode: &str) -> Option<f64> {
        self.modes.iter().find(|m| m.mode == mode).map(|m| m.model_natural_hz)
    }
}

/// A value per input pattern.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PerInput<T> {
    /// Heave input.
    pub heave: T,
    /// Pitch input.
    pub pitch: T,
    /// Roll input.
    pub roll: T,
}

/// The mean seat acceleration of each input over one band (Figure 11).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BandMeans {
    /// Lower band edge, Hz.
    pub lo_hz: f64,
    /// Upper band edge, Hz.
    pub hi_hz: f64,
    /// Mean seat vertical acceleration per input, m/s².
    pub mean_seat_accel_mps2: PerInput<f64>,
}

/// Peak and frequency-averaged raw DCI of one curve.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct DciStats {
    /// Largest raw DCI.
    pub peak_dci: f64,
    /// Frequency-averaged raw DCI.
    pub mean_dci: f64,
}

/// The seat acceleration at one car's wheel hop.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct AtWheelHop {
    /// The front wheel-hop natural frequency, Hz.
    pub wheel_hop_hz: f64,
    /// Seat vertical acceleration there, m/s².
    pub seat_accel_mps2: f64,
}

/// Seat acceleration at the wheel hop with and without top mounts, read both ways.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct WheelHopSummary {
    /// How the numbers are defined.
    pub definition: String,
    /// With top mounts (Table 4).
    pub with_top_mount: AtWheelHop,
    /// Without top mounts (Kelvin-Voigt corners, same hub masses), at its own wheel hop.
    pub without_top_mount: AtWheelHop,
    /// Without top mounts, at the wheel-hop frequency of the car with them, m/s².
    pub without_top_mount_at_the_same_frequency_mps2: f64,
    /// with / without, both at the top-mount car's wheel hop.
    pub ratio_at_the_same_frequency: f64,
    /// with / without, each at its own wheel hop.
    pub ratio_at_each_models_own_wheel_hop: f64,
}

/// The DCI statistics of one Figure 13 variant.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct VariantStats {
    /// Largest raw DCI.
    pub peak_dci: f64,
    /// Mean raw DCI, 1–15 Hz.
    pub mean_dci_1_15_hz: f64,
    /// Mean raw DCI, 4–6 Hz.
    pub mean_dci_4_6_hz: f64,
    /// Mean raw DCI, 6–12 Hz.
    pub mean_dci_6_12_hz: f64,
    /// Mean raw DCI, 12–15 Hz.
    pub mean_dci_12_15_hz: f64,
}

/// Figure 13's three seat variants.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fig13Summary {
    /// Table 4's seat.
    pub baseline: VariantStats,
    /// Seat vertical stiffness at 20 %.
    pub stiffness_20pct: VariantStats,
    /// Seat vertical stiffness at 20 % and damping at 175 %.
    pub stiffness_20pct_damping_175pct: VariantStats,
}

/// Figures 11–13.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PredictionSummary {
    /// Where the Stevens parameters come from (SYNTHETIC).
    pub stevens_data: String,
    /// Figure 11: mean seat acceleration per input, band by band.
    pub fig11_bands: Vec<BandMeans>,
    /// Figure 12: DCI statistics per input.
    pub fig12_dci: PerInput<DciStats>,
    /// Seat acceleration at the wheel hop with and without top mounts.
    pub wheel_hop_seat_accel: WheelHopSummary,
    /// Figure 13.
    pub fig13: Fig13Summary,
}

impl PredictionSummary {
    /// Figure 11's means over the band [lo, hi] Hz, if it was computed.
    pub fn band(&self, lo: f64, hi: f64) -> Option<&BandMeans> {
        self.fig11_bands.iter().find(|b| (b.lo_hz - lo).abs() < 1e-9 && (b.hi_hz - hi).abs() < 1e-9)
    }
}

/// Seat acceleration r.m.s. of one car on the road.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rms {
    /// Unweighted, m/s².
    pub seat_accel_rms: f64,
    /// ISO 2631-1 Wk-weighted, m/s².
    pub seat_accel_rms_wk: f64,
}

/// The class C road at 20 m/s.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RoadSummary {
    /// Track model.
    pub tracks: String,
    /// The effective band, Hz.
    pub band_hz: [f64; 2],
    /// With top mounts.
    pub with_top_mount: Rms,
    /// Without top mounts.
    pub without_top_mount: Rms,
}

/// Figure 9b relative to the body: seat pitch over body pitch, pitch input.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RelativePitch {
    /// The largest ratio.
    pub max_ratio: f64,
    /// Where it is, Hz.
    pub max_ratio_hz: f64,
    /// The first frequency above that where the seat pitches less than the body, Hz.
    pub below_one_above_hz: f64,
}

/// The readings of `readings.rs`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ReadingsSummary {
    /// Body heave, pitch and roll transmissibility peaks (heave, pitch, roll input), Hz: what a
    /// four-post rig measures.
    pub body_peak_hz: [f64; 3],
    /// Body heave, pitch and roll natural frequencies with the suspension dampers removed, Hz.
    pub body_modes_without_dampers_hz: [f64; 3],
    /// Figure 9b relative to the body.
    pub relative_pitch: RelativePitch,
    /// Optimal damping of the Maxwell quarter car with Table 1's 32 kg hub, N·s/m.
    pub optimal_damping_hub_32kg_ns_per_m: f64,
    /// Optimal damping of the Maxwell quarter car for the wheel-velocity peak, N·s/m.
    pub optimal_damping_wheel_velocity_ns_per_m: f64,
    /// The tyre damping of the next two readings, N·s/m per tyre.
    pub tyre_damping_ns_per_m: f64,
    /// Relative change of the seat acceleration at the front wheel hop with that tyre damping.
    pub seat_accel_change_at_wheel_hop_with_tyre_damping: f64,
    /// The wheel-hop ratio (with / without top mounts) with that tyre damping.
    pub wheel_hop_ratio_with_tyre_damping: f64,
    /// Body heave transmissibility of the full vehicle at its wheel-hop peak, m/m.
    pub full_vehicle_wheel_hop_body_transmissibility: f64,
    /// Where that peak is, Hz.
    pub full_vehicle_wheel_hop_hz: f64,
}
