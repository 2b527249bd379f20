//! The r.m.s. values a design is reduced to ([`RoadRms`]), exact on the ISO 8608 roads.
//!
//! On a road of waviness 2 the road velocity is white: G(f) = c/f² with c = G_d(n₀)·n₀²·V inside
//! the road's band. A channel's mean square is then 2πc·∫ gain dω over the band (ω in rad/s),
//! with each wheel's receptance taken as F_w(s) = T_w(s)/s (and T_w(s)·W_k(s)/s for the
//! Wk-weighted value), which is rational: the channel's pole–residue form
//! ([`ride_model::ModalReceptance::channel_form`]) times the weighting's
//! ([`ride_psycho::iso2631::Weighting::pole_residue`]). The track gain |F_L|² + |F_R|² +
//! 2ρ·Re(F_L·F̄_R), with F_L = F_fl + F_rl·e^(−jωτ), expands into the wheel pairs' integrals
//! ∫ Re[F_i·F̄_j·e^(jωθ)] dω, θ ∈ {0, τ}, which [`ride_solver::BandIntegrals`] evaluates in
//! closed form. Nothing is sampled, so the result does not depend on a frequency grid; a test
//! checks it against a 10⁵-point Simpson quadrature to 1e-9 relative on both models.
//!
//! F keeps its pole at s = 0, whose residue is the static receptance T(0): a full vehicle's
//! suspension travel and tyre force follow one wheel's rise through the warp of the four
//! corners. One part of F is dropped: a term in s, which only a channel growing as s² at high
//! frequency would have. When it would add more than 1e-20 of a channel's mean square, or when the
//! road is not of waviness 2, the tyre envelopes the road, the tracks' coherence varies with
//! frequency, or the design has no trusted pole–residue form, the values come from the
//! quadrature of [`super::road_metrics`] instead, and [`RoadRms::method`] says so.

use super::{RandomRoad, RoadSettings, band_limits, modal_receptance, road_metrics};
use ride_core::Result;
use ride_core::vehicle::Vehicle;
use ride_model::{C64, ChannelForm, ModalReceptance};
use ride_psycho::iso2631::{Weighting, weighted_rms_from_psd};
use ride_road::spectrum::Tracks;
use ride_solver::{BandIntegrals, PoleForm, PoleSet, Scalar};
use serde::Serialize;
use std::f64::consts::PI;

/// How the values of a [`RoadRms`] were computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize)]
#[serde(rename_all = "snake_case")]
pub enum RmsMethod {
    /// In closed form (module docs).
    Exact,
    /// By the trapezoidal rule on the settings' log-spaced grid.
    Quadrature,
}

/// One channel's r.m.s. on a road.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct ChannelRms {
    /// The channel's name.
    pub name: String,
    /// Its unit.
    pub unit: ride_model::SiUnit,
    /// R.m.s. over the band, unit.
    pub rms: f64,
    /// The ISO 2631-1 Wk-weighted r.m.s. of an acceleration channel (m/s²).
    pub rms_wk: Option<f64>,
    /// The channel's static value (a tyre's static load, N), where it has one.
    pub static_value: Option<f64>,
}

/// Every channel's r.m.s. on a road: what sweeps, studies and optimisers reduce a design to.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct RoadRms {
    /// The effective band, Hz.
    pub band_hz: (f64, f64),
    /// Every output channel.
    pub channels: Vec<ChannelRms>,
    /// Unweighted seat acceleration r.m.s., m/s².
    pub seat_accel_rms: f64,
    /// Wk-weighted seat acceleration r.m.s., m/s².
    pub seat_accel_rms_wk: f64,
    /// How the values were computed.
    pub method: RmsMethod,
}

impl RoadRms {
    /// The channel called `name`.
    pub fn channel(&self, name: &str) -> Option<&ChannelRms> {
        self.channels.iter().find(|c| c.name == name)
    }
}

impl RandomRoad {
    /// The r.m.s. values of this response, the Wk-weighted ones of its acceleration channels
    /// by the trapezoidal rule on its grid.
    pub fn rms(&self) -> RoadRms {
        let channels = self
            .channels
            .iter()
            .map(|c| ChannelRms {
                name: c.name.clone(),
                unit: c.unit,
                rms: c.rms,
                rms_wk: c.unit.is_translational_acceleration().then(|| {
                    weighted_rms_from_psd(Some(Weighting::Wk), &self.freq_hz, &c.psd)
                        .unwrap_or(f64::NAN)
                }),
                static_value: c.static_value,
            })
            .collect();
        RoadRms {
            band_hz: self.band_hz,
            channels,
            seat_accel_rms: self.seat_accel_rms,
            seat_accel_rms_wk: self.seat_accel_rms_wk,
            method: RmsMethod::Quadrature,
        }
    }
}

/// Every channel's r.m.s. on the road of `s`: exact where the module docs allow, else by the
/// quadrature of [`road_metrics`] on the settings' grid.
///
/// # Errors
/// As [`super::road_response`].
pub fn road_rms(vehicle: &Vehicle, s: &RoadSettings) -> Result<RoadRms> {
    road_rms_of(vehicle, s, None)
}

/// As [`road_rms`], for the seat and the channels of the stems `stems` only (`seat_accel`,
/// `suspension_travel` for every corner's, `point_accel` for every point's; see
/// [`ride_core::metrics::Quantity::channels`]), or every channel for `None`. The closed form costs
/// in proportion to the channels; the quadrature fallback returns every channel.
///
/// # Errors
/// As [`super::road_response`].
pub fn road_rms_of(vehicle: &Vehicle, s: &RoadSettings, stems: Option<&[&str]>) -> Result<RoadRms> {
    let mut r = road_rms_each(vehicle, std::slice::from_ref(s), stems)?;
    r.pop().ok_or_else(|| ride_core::Error::NotFinite { what: "a road's r.m.s.".into() })
}

/// As [`road_rms_of`] on each of `roads`: the design's decomposition and its channels' forms
/// are computed once, and each road adds only its band integrals.
///
/// # Errors
/// As [`super::road_response`], for the first road that fails.
pub fn road_rms_each(
    vehicle: &Vehicle,
    roads: &[RoadSettings],
    stems: Option<&[&str]>,
) -> Result<Vec<RoadRms>> {
    let prepared = if roads.iter().any(|s| covered(vehicle, s)) {
        Prepared::new(vehicle, stems)?
    } else {
        None
    };
    roads
        .iter()
        .map(|s| {
            if let Some(p) = prepared.as_ref().filter(|_| covered(vehicle, s))
                && let Some(r) = p.rms(vehicle, s)?
            {
                return Ok(r);
            }
            Ok(road_metrics(vehicle, s)?.rms())
        })
        .collect()
}

/// Whether channel `name` is the seat's or has one of `stems` (exactly, or before `_` or `.`).
fn is_selected(name: &str, stems: Option<&[&str]>) -> bool {
    let has = |stem: &str| {
        name.strip_prefix(stem).is_some_and(|r| r.is_empty() || r.starts_with(['_', '.']))
    };
    name == "seat_accel" || stems.is_none_or(|st| st.iter().any(|s| has(s)))
}

/// Whether the closed form covers road `s` for `vehicle` (module docs).
pub(super) fn covered(vehicle: &Vehicle, s: &RoadSettings) -> bool {
    // within 1e-12 of 2, f^(−w) is f^(−2) to 1e-11 over any band of ratio 1e4
    (s.road.waviness - 2.0).abs() <= 1e-12
        && vehicle.footprint_length().is_none()
        && !matches!(s.tracks.with_width(vehicle.track()), Tracks::Coherent { .. })
}

/// A form F and its dropped s coefficient (its value: the check that it is negligible).
type Form<T> = (PoleForm<T>, C64);

/// One channel's forms, one per wheel, unweighted and (for an acceleration) Wk-weighted.
struct ChannelForms<T: Scalar> {
    name: String,
    unit: ride_model::SiUnit,
    static_value: Option<f64>,
    plain: Vec<Form<T>>,
    weighted: Option<Vec<Form<T>>>,
}

/// What the closed form needs of a design, whatever the road: the poles and every selected
/// channel's forms on them; on [`ride_solver::Dual`] scalars, with their derivatives along one
/// parameter ([`super::tangent`]).
pub(super) struct Prepared<T: Scalar = C64> {
    set: PoleSet<T>,
    channels: Vec<ChannelForms<T>>,
}

/// One road's mean squares ∫ gain dω of each channel of a [`Prepared`], unweighted and
/// Wk-weighted, with the band (Hz) and the road's c (module docs).
pub(super) struct MeanSquares<T> {
    pub band_hz: (f64, f64),
    pub c: f64,
    pub values: Vec<(T, Option<T>)>,
}

impl<T: Scalar> Prepared<T> {
    /// The forms of `channels`, each given with its per-wheel receptance forms on the vehicle's
    /// poles `lam`; `None` when the poles with the weighting's are not a [`PoleSet`].
    pub(super) fn from_forms<'c>(
        lam: &[T],
        channels: impl Iterator<Item = (&'c ride_model::Channel, Vec<ChannelForm<T>>)>,
    ) -> Option<Self> {
        let weighting = WeightingOn::new(lam);
        let mut poles = lam.to_vec();
        poles.extend(weighting.mu.iter().copied());
        let set = PoleSet::new(&poles)?;
        let channels = channels
            .map(|(ch, forms)| {
                let weighted = ch.unit.is_translational_acceleration().then(|| {
                    forms
                        .iter()
                        .map(|t| {
                            let g = weighting.times(t);
                            over_s(&set, &g.poly, g.residues, poles.len())
                        })
                        .collect()
                });
                // T on the shared poles: its residues past the vehicle's poles are zero, and it
                // is crossed only with the channel's other plain forms, so it needs its
                // mirrors at the vehicle's poles alone
                let plain = forms.into_iter().map(|t| over_s(&set, &t.poly, t.residues, lam.len()));
                ChannelForms {
                    name: ch.name.clone(),
                    unit: ch.unit,
                    static_value: ch.static_value,
                    plain: plain.collect(),
                    weighted,
                }
            })
            .collect();
        Some(Self { set, channels })
    }

    /// Each channel's mean squares on road `s`, or `None` when a dropped part is not
    /// negligible.
    pub(super) fn mean_squares(
        &self,
        vehicle: &Vehicle,
        s: &RoadSettings,
    ) -> Result<Option<MeanSquares<T>>> {
        let tau = vehicle.rear_delay(s.speed)?;
        let (fa, fb) = band_limits(s)?;
        let Some(bands) = self.set.band(2.0 * PI * fa, 2.0 * PI * fb, tau) else {
            return Ok(None);
        };
        // G(f)·f² is c inside the band for waviness 2
        let fm = (fa * fb).sqrt();
        let c = s.road.temporal_psd(fm, s.speed) * fm * fm;
        let rho = s.tracks.with_width(vehicle.track()).rho();
        let pair = Pair { bands: &bands, wheels: vehicle.wheels(), rho };
        let mut values = Vec::with_capacity(self.channels.len());
        for ch in &self.channels {
            let Some(ms) = pair.mean_square(&ch.plain) else { return Ok(None) };
            let wk = match &ch.weighted {
                Some(w) => match pair.mean_square(w) {
                    Some(ms) => Some(ms),
                    None => return Ok(None),
                },
                None => None,
            };
            values.push((ms, wk));
        }
        Ok(Some(MeanSquares { band_hz: (fa, fb), c, values }))
    }

    /// The channels' names, units and static values, in the order of [`MeanSquares::values`].
    pub(super) fn channels(&self) -> impl Iterator<Item = (&str, ride_model::SiUnit, Option<f64>)> {
        self.channels.iter().map(|c| (c.name.as_str(), c.unit, c.static_value))
    }
}

impl Prepared {
    /// The design's forms, or `None` without a trusted pole–residue form or stable poles.
    fn new(vehicle: &Vehicle, stems: Option<&[&str]>) -> Result<Option<Self>> {
        let chans = vehicle.channels()?;
        let Some(modal) = modal_receptance(vehicle) else { return Ok(None) };
        Ok(Self::of(&modal, &chans, vehicle.wheels().len(), stems))
    }

    /// The forms of the channels of `chans` that `stems` selects, on `modal`.
    pub(super) fn of(
        modal: &ModalReceptance,
        chans: &[ride_model::Channel],
        wheels: usize,
        stems: Option<&[&str]>,
    ) -> Option<Self> {
        let mut selected = vec![];
        for ch in chans.iter().filter(|c| is_selected(&c.name, stems)) {
            let forms: Option<Vec<ChannelForm>> =
                (0..wheels).map(|w| modal.channel_form(ch, w)).collect();
            selected.push((ch, forms?));
        }
        Self::from_forms(modal.poles(), selected.into_iter())
    }

    /// The r.m.s. on road `s`, or `None` when a dropped part is not negligible.
    pub(super) fn rms(&self, vehicle: &Vehicle, s: &RoadSettings) -> Result<Option<RoadRms>> {
        let Some(ms) = self.mean_squares(vehicle, s)? else { return Ok(None) };
        let rms = |m: C64| (2.0 * PI * ms.c * m.re).max(0.0).sqrt();
        let out: Vec<ChannelRms> = self
            .channels()
            .zip(&ms.values)
            .map(|((name, unit, static_value), (m, wk))| ChannelRms {
                name: name.to_string(),
                unit,
                rms: rms(*m),
                rms_wk: wk.map(rms),
                static_value,
            })
            .collect();
        let Some(seat) = out.iter().find(|c| c.name == "seat_accel") else { return Ok(None) };
        let (seat_accel_rms, seat_accel_rms_wk) = (seat.rms, seat.rms_wk.unwrap_or(f64::NAN));
        Ok(Some(RoadRms {
            band_hz: ms.band_hz,
            channels: out,
            seat_accel_rms,
            seat_accel_rms_wk,
            method: RmsMethod::Exact,
        }))
    }
}

/// A rational function g₀ + g₁s + Σ_i r_i/(s − π_i) on the shared poles (the vehicle's, then the
/// weighting's), with the s² coefficient a channel may carry, g₂.
struct Rational<T> {
    poly: [T; 3],
    residues: Vec<T>,
}

/// The Wk weighting W = Σ_m σ_m/(s − μ_m) (strictly proper) against one design's poles λ_k:
/// W(λ_k) and 1/(μ_m − λ_k), which every channel's weighted form shares.
struct WeightingOn<T> {
    mu: Vec<T>,
    sigma: Vec<T>,
    /// W(λ_k).
    at_poles: Vec<T>,
    /// 1/(μ_m − λ_k), row m.
    gaps: Vec<Vec<T>>,
    /// Σ_m σ_m.
    sum_sigma: T,
}

impl<T: Scalar> WeightingOn<T> {
    fn new(lam: &[T]) -> Self {
        let (mu, sigma) = Weighting::Wk.pole_residue();
        let (mu, sigma): (Vec<T>, Vec<T>) =
            mu.iter().zip(&sigma).map(|(m, r)| (T::from(*m), T::from(*r))).unzip();
        let at_poles =
            lam.iter().map(|l| mu.iter().zip(&sigma).map(|(m, r)| *r / (*l - *m)).sum()).collect();
        let one = T::from(C64::new(1.0, 0.0));
        let gaps = mu.iter().map(|m| lam.iter().map(|l| one / (*m - *l)).collect()).collect();
        let sum_sigma = sigma.iter().copied().sum();
        Self { mu, sigma, at_poles, gaps, sum_sigma }
    }

    /// T·W: residue ρ_k·W(λ_k) at λ_k and σ_m·T(μ_m) at μ_m, and the polynomial
    /// Σ_m σ_m·(t₁ + t₂(s + μ_m)) that T's polynomial part leaves.
    fn times(&self, t: &ChannelForm<T>) -> Rational<T> {
        let [t0, t1, t2] = t.poly;
        let mut residues = Vec::with_capacity(t.residues.len() + self.mu.len());
        residues.extend(t.residues.iter().zip(&self.at_poles).map(|(r, w)| *r * *w));
        residues.extend(self.mu.iter().zip(&self.sigma).zip(&self.gaps).map(|((m, r), gaps)| {
            let stable: T = t.residues.iter().zip(gaps).map(|(rho, g)| *rho * *g).sum();
            *r * (t0 + *m * (t1 + *m * t2) + stable)
        }));
        let g0: T = self.mu.iter().zip(&self.sigma).map(|(m, r)| *r * (t1 + t2 * *m)).sum();
        let zero = T::from(C64::new(0.0, 0.0));
        Rational { poly: [g0, t2 * self.sum_sigma, zero], residues }
    }
}

/// G(s)/s = g₁ + g₂s + G(0)/s + Σ_i (r_i/π_i)/(s − π_i) for G = `poly` + Σ_i `residues[i]`/(s −
/// π_i) on the shared poles π_i (residues past the given ones zero), as a form without its s
/// term (with its mirrors at the first `rows` poles, [`PoleSet::real_form_within`]), and that
/// term's coefficient g₂ (module docs).
fn over_s<T: Scalar>(
    set: &PoleSet<T>,
    poly: &[T; 3],
    mut residues: Vec<T>,
    rows: usize,
) -> Form<T> {
    for (r, q) in residues.iter_mut().zip(set.reciprocals()) {
        *r *= *q;
    }
    let at_zero = poly[0] - residues.iter().copied().sum::<T>();
    (set.real_form_within(poly[1], at_zero, residues, rows), poly[2].value())
}

/// The wheels' pairs of one channel.
struct Pair<'a, T: Scalar> {
    bands: &'a BandIntegrals<T>,
    wheels: &'static [ride_road::Wheel],
    rho: f64,
}

impl<T: Scalar> Pair<'_, T> {
    /// ∫ gain dω (module docs) over the wheels' forms, or `None` when what the forms dropped
    /// exceeds 1e-20 of it.
    fn mean_square(&self, forms: &[Form<T>]) -> Option<T> {
        let mut total = T::from(C64::new(0.0, 0.0));
        for (i, (fi, _)) in forms.iter().enumerate() {
            for (j, (fj, _)) in forms.iter().enumerate().skip(i) {
                let (wi, wj) = (self.wheels[i], self.wheels[j]);
                let weight = if wi.side() == wj.side() { 1.0 } else { self.rho };
                if weight == 0.0 {
                    continue;
                }
                let value = match (i == j, wi.is_rear(), wj.is_rear()) {
                    (true, ..) => self.bands.cross(fi, fi, false),
                    (false, false, false) | (false, true, true) => {
                        self.bands.cross(fi, fj, false) * 2.0
                    }
                    // F_i·F̄_j·e^(−jω(d_i − d_j)): the front one leads by τ
                    (false, false, true) => self.bands.cross(fi, fj, true) * 2.0,
                    (false, true, false) => self.bands.cross(fj, fi, true) * 2.0,
                };
                total += value * weight;
            }
        }
        // what the s terms would add: ∫ |g₂ω|² dω over the band, per wheel
        let (lo, hi) = self.bands.band();
        let dropped: f64 =
            forms.iter().map(|f| f.1.norm_sqr()).sum::<f64>() * (hi.powi(3) - lo.powi(3)) / 3.0
                * forms.len() as f64;
        let t = total.value().re;
        (dropped <= 1e-20 * t.abs() && t.is_finite()).then_some(total)
    }
}
