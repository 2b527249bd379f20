//! Frequency responses of a vehicle to an input pattern, in parallel over frequencies, and
//! resonance peaks refined beyond the grid.

use crate::grid::FrequencyGrid;
use crate::parallel::par_map_freqs;
use crate::vehicle::{InputPattern, Vehicle};
use crate::{Error, Result};
use ride_model::{C64, Harmonic, MaxwellForm, System};
use std::f64::consts::PI;

/// Complex responses of every physical DOF to one input pattern, per frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct Frf {
    /// DOF names, model order.
    pub dofs: Vec<String>,
    /// DOF units (`m` or `rad`).
    pub units: Vec<&'static str>,
    /// Frequencies, Hz.
    pub freqs: Vec<f64>,
    /// `values[k][i]`: response of DOF i at frequency k per unit input displacement, m/m or
    /// rad/m.
    pub values: Vec<Vec<C64>>,
}

impl Frf {
    /// Column of DOF `name`.
    pub fn dof(&self, name: &str) -> Option<Vec<C64>> {
        let i = self.dofs.iter().position(|d| d == name)?;
        Some(self.values.iter().map(|row| row[i]).collect())
    }
}

/// The combined response `H(ω)·p` of the physical DOFs to a pattern, into `out`.
pub(crate) fn pattern_response(
    h: &mut Harmonic<'_>,
    omega: f64,
    p: &InputPattern,
    out: &mut [C64],
) -> Result<()> {
    let np = h.system().physical_dofs();
    let mut u = [C64::new(0.0, 0.0); 4];
    let n = p.weights.len().min(4);
    p.at(omega, &mut u[..n]);
    let x = h.receptance(omega)?;
    for (i, o) in out.iter_mut().enumerate().take(np) {
        *o = (0..n).map(|w| x[(i, w)] * u[w]).sum();
    }
    Ok(())
}

/// The index of physical DOF `name`, or an error listing the DOFs.
pub(crate) fn physical_dof(sys: &System, name: &str) -> Result<usize> {
    sys.dof_index(name).filter(|&i| i < sys.physical_dofs()).ok_or_else(|| {
        let names: Vec<&str> =
            sys.dofs()[..sys.physical_dofs()].iter().map(|d| d.name.as_str()).collect();
        Error::unknown("DOF", name, names)
    })
}

/// Frequency response of every physical DOF to `input`, over `grid`.
///
/// # Errors
/// [`Error::Model`] if the system is singular at a frequency.
pub fn frf(vehicle: &Vehicle, input: &InputPattern, grid: &FrequencyGrid) -> Result<Frf> {
    let sys = vehicle.system(MaxwellForm::Condensed)?;
    let np = sys.physical_dofs();
    let values = par_map_freqs(&sys, grid.freqs(), |h, f| {
        let mut out = vec![C64::new(0.0, 0.0); np];
        pattern_response(h, 2.0 * PI * f, input, &mut out)?;
        Ok(out)
    })?;
    Ok(Frf {
        dofs: sys.dofs()[..np].iter().map(|d| d.name.clone()).collect(),
        units: sys.dofs()[..np].iter().map(|d| d.unit.symbol()).collect(),
        freqs: grid.freqs().to_vec(),
        values,
    })
}

/// The complex response of one output channel to an input pattern, per frequency.
#[derive(Debug, Clone, PartialEq)]
pub struct ChannelFrf {
    /// The channel (`seat_accel`, `tyre_force_fl`, …; `ride_model::channels`).
    pub name: String,
    /// The channel's unit; the response is per metre of road input.
    pub unit: ride_model::SiUnit,
    /// One value per frequency of the grid.
    pub values: Vec<C64>,
}

/// The responses of the named output channels to `input` over `grid`, per unit road
/// displacement: m/s² per m for accelerations, m/m for travel, N/m for tyre forces.
///
/// # Errors
/// [`Error::UnknownName`] for a channel the model does not have, listing its channels;
/// [`Error::Model`] for a singular system.
pub fn channel_frf(
    vehicle: &Vehicle,
    input: &InputPattern,
    grid: &FrequencyGrid,
    names: &[String],
) -> Result<Vec<ChannelFrf>> {
    let all = vehicle.channels()?;
    let chosen: Vec<&ride_model::Channel> = names
        .iter()
        .map(|n| {
            all.iter().find(|c| &c.name == n).ok_or_else(|| {
                let known: Vec<&str> = all.iter().map(|c| c.name.as_str()).collect();
                Error::unknown("channel", n, known)
            })
        })
        .collect::<Result<_>>()?;
    let sys = vehicle.system(MaxwellForm::Condensed)?;
    let rows = par_map_freqs(&sys, grid.freqs(), |h, f| {
        let w = 2.0 * PI * f;
        let mut u = vec![C64::new(0.0, 0.0); input.weights.len()];
        input.at(w, &mut u);
        let x = h.receptance(w)?;
        Ok(chosen.iter().map(|c| c.response(w, x, &u)).collect::<Vec<C64>>())
    })?;
    Ok(chosen
        .iter()
        .enumerate()
        .map(|(k, c)| ChannelFrf {
            name: c.name.clone(),
            unit: c.unit,
            values: rows.iter().map(|r| r[k]).collect(),
        })
        .collect())
}

/// A resonance peak of one DOF's magnitude.
#[derive(Debug, Clone, Copy, PartialEq, serde::Serialize)]
pub struct Peak {
    /// Peak magnitude, m/m or rad/m.
    pub magnitude: f64,
    /// Frequency of the peak, Hz, refined by golden-section search to 1e-7 relative.
    pub freq_hz: f64,
    /// True when the maximum lies on an end of the band (no interior peak).
    pub at_band_edge: bool,
}

/// The largest magnitude of DOF `dof` for `input` within the band of `grid`, located on the grid
/// and refined by golden-section search between the neighbouring grid points.
///
/// # Errors
/// [`Error::InvalidSetting`] for an unknown DOF, [`Error::Model`] for a singular system.
pub fn peak(
    vehicle: &Vehicle,
    input: &InputPattern,
    dof: &str,
    grid: &FrequencyGrid,
) -> Result<Peak> {
    // the design's pole–residue form, O(states) a frequency (issue 11); the direct solve where
    // its eigenvectors are too ill-conditioned to trust
    // the inputs are combined per pole: the front wheels' part, and the rear wheels' part that
    // lags them by the rear delay, each one division per pole and frequency
    let explicit = vehicle.system(MaxwellForm::Explicit).ok();
    let modal =
        explicit.as_ref().and_then(|sys| pole_residue(sys, dof)).map(|pr| combined(&pr, input));
    // the condensed system for the direct solve, assembled only without a modal form; the
    // physical DOFs come first in both forms, in the same order, so `i` indexes either
    let condensed = match (&modal, &explicit) {
        (Some(_), Some(_)) => None,
        _ => Some(vehicle.system(MaxwellForm::Condensed)?),
    };
    let i = match (&condensed, &explicit) {
        (Some(sys), _) | (None, Some(sys)) => physical_dof(sys, dof)?,
        (None, None) => return Err(Error::unknown("DOF", dof, Vec::<String>::new())),
    };
    let mut direct = condensed
        .as_ref()
        .map(|sys| (Harmonic::new(sys), vec![C64::default(); sys.physical_dofs()]));
    let one = [C64::new(1.0, 0.0)];
    let mut mag = |f: f64| -> Result<f64> {
        let w = 2.0 * PI * f;
        if let Some((front, rear)) = &modal {
            let mut x = front.response(w, &one);
            if let Some(rear) = rear {
                x += C64::from_polar(1.0, -w * input.rear_delay_s) * rear.response(w, &one);
            }
            if x.re.is_finite() && x.im.is_finite() {
                return Ok(ride_solver::modulus(x));
            }
        }
        if let Some((h, out)) = direct.as_mut() {
            pattern_response(h, w, input, out)?;
            return Ok(ride_solver::modulus(out[i]));
        }
        // the modal form hit a pole exactly (ω on an undamped root): this one frequency directly
        let sys = vehicle.system(MaxwellForm::Condensed)?;
        let mut out = vec![C64::default(); sys.physical_dofs()];
        pattern_response(&mut Harmonic::new(&sys), w, input, &mut out)?;
        Ok(ride_solver::modulus(out[i]))
    };
    let freqs = grid.freqs();
    let mut best = (0, f64::NEG_INFINITY);
    for (k, &f) in freqs.iter().enumerate() {
        let m = mag(f)?;
        if m > best.1 {
            best = (k, m);
        }
    }
    let k = best.0;
    if k == 0 || k == freqs.len() - 1 {
        return Ok(Peak { magnitude: best.1, freq_hz: freqs[k], at_band_edge: true });
    }
    let (f, m) = golden_max(&mut mag, freqs[k - 1], freqs[k + 1], 1e-7)?;
    Ok(if m >= best.1 {
        Peak { magnitude: m, freq_hz: f, at_band_edge: false }
    } else {
        Peak { magnitude: best.1, freq_hz: freqs[k], at_band_edge: false }
    })
}

/// `pr` with the pattern's road inputs combined per pole: every wheel in one form when they move
/// in phase (or there is one wheel), else the front wheels' form and the rear wheels' form, which
/// the caller delays by the pattern's rear delay.
fn combined(
    pr: &ride_model::PoleResidue,
    input: &InputPattern,
) -> (ride_model::PoleResidue, Option<ride_model::PoleResidue>) {
    let n = input.weights.len();
    let part = |rear: bool| -> Vec<C64> {
        (0..n)
            .map(|j| {
                let is_rear = n == 4 && (j == 1 || j == 2);
                C64::new(if is_rear == rear { input.weights[j] } else { 0.0 }, 0.0)
            })
            .collect()
    };
    if input.rear_delay_s == 0.0 || n != 4 {
        // in phase (or one wheel): every input in one combined form
        let all: Vec<C64> = input.weights.iter().map(|w| C64::new(*w, 0.0)).collect();
        (pr.combine(&all), None)
    } else {
        (pr.combine(&part(false)), Some(pr.combine(&part(true))))
    }
}

/// The pole–residue form of DOF `dof`'s response, or `None` when it cannot be trusted (or the
/// model has no first-order form): the caller then solves directly.
fn pole_residue(sys: &System, dof: &str) -> Option<ride_model::PoleResidue> {
    ride_model::PoleResidue::new(sys, sys.dof_index(dof)?).ok().flatten()
}

/// Golden-section search for the maximum of a unimodal `g` on [a, b], to `rtol` relative in x:
/// the (x, g(x)) of the best point evaluated.
///
/// # Errors
/// The first error of `g`.
pub fn golden_max(
    g: &mut impl FnMut(f64) -> Result<f64>,
    mut a: f64,
    mut b: f64,
    rtol: f64,
) -> Result<(f64, f64)> {
    let r = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - r * (b - a);
    let mut d = a + r * (b - a);
    let (mut gc, mut gd) = (g(c)?, g(d)?);
    while (b - a) > rtol * (a.abs() + b.abs()) {
        if gc > gd {
            b = d;
            d = c;
            gd = gc;
            c = b - r * (b - a);
            gc = g(c)?;
        } else {
            a = c;
            c = d;
            gc = gd;
            d = a + r * (b - a);
            gd = g(d)?;
        }
    }
    Ok(if gc > gd { (c, gc) } else { (d, gd) })
}
