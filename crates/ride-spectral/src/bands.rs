//! One-third-octave bands of a random road's seat acceleration and their Stevens ratings
//! (`ride_psycho::bands`).

use super::RandomRoad;
use ride_core::Result;
pub use ride_psycho::bands::{BandRating, check_rates_seat, rate_bands, third_octave_bands};
use ride_psycho::stevens::{Motion, StevensModel};

/// The r.m.s. of the PSD in each one-third-octave band whose centre 10^(k/10) Hz lies in
/// [lo, hi] and whose edges lie inside the computed band: (centre Hz, r.m.s. m/s²).
pub fn third_octave_rms(r: &RandomRoad, lo: f64, hi: f64) -> Vec<(f64, f64)> {
    third_octave_bands(&r.freq_hz, &r.seat_accel_psd, r.band_hz, lo, hi)
}

/// Rates each one-third-octave band of `r` between `lo` and `hi` Hz ([`third_octave_rms`]) with
/// the Stevens parameters of `motion`, in the stimulus measure they declare (a band's amplitude
/// is √2 times its r.m.s.), never extrapolating: a band the model does not cover carries the
/// reason instead of a number.
///
/// # Errors
/// As [`check_rates_seat`]: `stevens` for parameters of unit rad/s².
pub fn third_octave_dci(
    r: &RandomRoad,
    model: &StevensModel,
    motion: Motion,
    lo: f64,
    hi: f64,
) -> Result<Vec<BandRating>> {
    Ok(rate_bands(third_octave_rms(r, lo, hi), model, motion)?)
}
