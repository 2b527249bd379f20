//! An axis of a plot: its range from the data, linear or logarithmic, and its ticks.

use ride::table::Scale;

/// One axis: its range and scale.
pub(super) struct Axis {
    pub(super) lo: f64,
    pub(super) hi: f64,
    pub(super) scale: Scale,
}

impl Axis {
    /// An x axis: a log one runs from the smallest to the largest value, so that data over
    /// 0.5–30 Hz fills the plot instead of a 0.1–100 Hz frame; a linear one is padded as [`Axis::new`].
    pub(super) fn x(values: impl Iterator<Item = f64>, scale: Scale) -> Self {
        let v: Vec<f64> = values.collect();
        if scale == Scale::Log {
            let (lo, hi) = v
                .iter()
                .filter(|v| v.is_finite() && **v > 0.0)
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
            if lo.is_finite() && hi > lo {
                return Self { lo, hi, scale };
            }
        }
        Self::new(v.into_iter(), scale)
    }

    pub(super) fn new(values: impl Iterator<Item = f64>, scale: Scale) -> Self {
        let v: Vec<f64> =
            values.filter(|v| v.is_finite() && (scale == Scale::Linear || *v > 0.0)).collect();
        let (mut lo, mut hi) =
            v.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| (a.min(*x), b.max(*x)));
        if !lo.is_finite() {
            (lo, hi) = if scale == Scale::Log { (1.0, 10.0) } else { (0.0, 1.0) };
        }
        match scale {
            Scale::Log => {
                lo = 10f64.powf(lo.log10().floor());
                hi = 10f64.powf(hi.log10().ceil());
                if hi <= lo {
                    hi = lo * 10.0;
                }
                // keep at most 8 decades so that small values do not squash the plot
                if hi / lo > 1e8 {
                    lo = hi / 1e8;
                }
            }
            Scale::Linear => {
                if hi <= lo {
                    // one value (a single calibration target, a constant): centre it
                    let half = if lo == 0.0 { 1.0 } else { 0.1 * lo.abs() };
                    (lo, hi) = (lo - half, hi + half);
                }
                let pad = 0.04 * (hi - lo);
                lo -= pad;
                hi += pad;
            }
        }
        Self { lo, hi, scale }
    }

    pub(super) fn frac(&self, v: f64) -> f64 {
        match self.scale {
            Scale::Linear => (v - self.lo) / (self.hi - self.lo),
            Scale::Log => {
                (v.max(self.lo * 1e-3).log10() - self.lo.log10())
                    / (self.hi.log10() - self.lo.log10())
            }
        }
    }

    pub(super) fn ticks(&self) -> Vec<f64> {
        match self.scale {
            Scale::Log => {
                // every decade in the range; over three decades or fewer also 2 and 5 times it
                let (a, b) = (self.lo.log10().floor() as i32, self.hi.log10().ceil() as i32);
                let steps: &[f64] =
                    if self.hi / self.lo <= 1.001e3 { &[1.0, 2.0, 5.0] } else { &[1.0] };
                let inside = |v: &f64| *v >= self.lo * (1.0 - 1e-9) && *v <= self.hi * (1.0 + 1e-9);
                (a..=b)
                    .flat_map(|e| steps.iter().map(move |m| m * 10f64.powi(e)))
                    .filter(inside)
                    .collect()
            }
            Scale::Linear => {
                let span = self.hi - self.lo;
                let mag = 10f64.powf((span / 6.0).log10().floor());
                let step = [1.0, 2.0, 2.5, 5.0, 10.0]
                    .iter()
                    .map(|m| m * mag)
                    .find(|s| span / s <= 8.0)
                    .unwrap_or(mag * 10.0);
                let start = (self.lo / step).ceil() as i64;
                let end = (self.hi / step).floor() as i64;
                (start..=end).map(|i| i as f64 * step).collect()
            }
        }
    }
}
