//! Stevens power law `DCI = p·a^χ`: fitting, summary statistics, the smooth p(f), prediction,
//! and the ratings and parameters CSV formats.
//!
//! ## Stimulus convention
//! The acceleration `a` of eq. (1) is an r.m.s. value or an amplitude, as the ratings were
//! collected: the files declare it ([`StimulusMeasure`], column `stimulus`, `rms` where absent,
//! the way ISO 2631-1 expresses vibration). A prediction rates the stimulus in the declared
//! measure; for a harmonic the amplitude is √2 times the r.m.s.
//!
//! The files also declare what kind of acceleration was rated ([`StimulusUnit`], column `unit`:
//! `m/s2`, translational, where absent; or `rad/s2`, rotational). A law fitted on one kind rates
//! only that kind: the pipeline refuses a rotational stimulus with translational parameters, and
//! weights each kind with its own ISO 2631-1 curve (Wk for vertical, We for rotational motion).
//!
//! ## Fitting (eqs. 2–4)
//! For each (motion, frequency) group the log-linear model `ln DCI = ln p + χ ln a` is fitted
//! ([`IntervalMethod`]):
//!
//! - **pooled (`ols`)**, without a `subject` column: Householder QR of A = [1, ln a]
//!   ([`ride_solver::least_squares`]); standard errors from σ̂²·(AᵀA)⁻¹ with σ̂² = RSS/(n − 2);
//!   Student's t with n − 2 degrees of freedom.
//! - **random subject intercept (`subject_random_intercept`)**, when every rating names its
//!   subject and there are at least two: `ln DCI = ln p + u_s + χ ln a + e`, with a subject's
//!   scale factor u_s shared by all their ratings. χ is the within-subject estimator (each
//!   subject's ratings centred on the subject's means), with t on N − G − 1 degrees of freedom
//!   for N ratings of G subjects; ln p is the mean over subjects of ȳ_s − χ̂·x̄_s, with variance
//!   s_d²/G + x̄²·var(χ̂) and t on G − 1 degrees of freedom. Pooling such ratings as independent
//!   understates the uncertainty of p (a test shows the coverage of both intervals).
//!
//! The interval of p is exp of the interval of ln p. R² is that of the log-linear fit.
//!
//! ## Smooth p(f) (Figure 5)
//! `ln p` is fitted, per motion, by a least-squares polynomial of degree 5 (fewer when there are
//! fewer than seven frequencies) in `ln f`: smooth, positive by construction, and following the
//! human-body resonances without wiggling between the fitted points.
//!
//! ## Prediction
//! χ(f) is interpolated linearly between fitted frequencies; p(f) is the smooth curve. Outside
//! the fitted frequencies (only with extrapolation asked for) both are held at the nearest end's
//! value: the quintic is never run beyond its data.
//! `DCI = p(f)·a^χ(f)` is returned raw, rounded to the nearest integer of Table 5's scale, and with
//! flags: below 1, above 5, acceleration outside the fitted range, frequency outside the fitted
//! range. A frequency outside the fitted range is an error unless extrapolation is asked for.

mod fit;
mod params;
mod predict;
mod ratings;
mod vocabulary;

pub use fit::*;
pub use params::*;
pub use predict::*;
pub use ratings::*;
pub use vocabulary::*;

use crate::stats::t_quantile;
use crate::{PsychoError, Result};
use ride_solver::{Matrix, least_squares};
use serde::{Deserialize, Serialize};
use std::collections::BTreeMap;
use std::fmt;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poly_fit_recovers_a_cubic() {
        let x: Vec<f64> = (0..10).map(|i| 0.2 * i as f64).collect();
        let y: Vec<f64> = x.iter().map(|v| 1.0 - 2.0 * v + 0.5 * v * v + 0.1 * v * v * v).collect();
        let c = poly_fit(&x, &y, 3).unwrap();
        for (a, b) in c.iter().zip([1.0, -2.0, 0.5, 0.1]) {
            assert!((a - b).abs() < 1e-10, "{c:?}");
        }
    }

    /// Issue 14, class 7 (garbage accepted): values no fit can give are refused with the range.
    #[test]
    fn parameter_files_with_impossible_values_are_refused() {
        let head = "motion,freq_hz,p,chi,n,accel_min,accel_max\n";
        for (row, needle) in [
            ("heave,2,1.5,-50,10,0.1,1", "chi = -50: expected 0 < chi ≤ 5"),
            ("heave,2,1.5,0,10,0.1,1", "chi = 0"),
            ("heave,2,1.5,0.5,-7,0.1,1", "n = -7: expected a whole number"),
            ("heave,2,1.5,0.5,2.5,0.1,1", "n = 2.5"),
            ("heave,2,1.5,0.5,10,2,1", "accel_min = 2, accel_max = 1"),
            ("heave,2,1.5,0.5,10,-1,1", "accel_min = -1"),
        ] {
            let e = parse_params(&format!("{head}{row}\n")).unwrap_err().to_string();
            assert!(e.contains(needle) && e.contains("row 2"), "{row}: {e}");
        }
        assert!(parse_params(&format!("{head}heave,2,1.5,0.5,10,0.1,1\n")).is_ok());
    }

    #[test]
    fn the_unit_column_is_one_per_file_and_round_trips() {
        let fits = parse_params(
            "motion,freq_hz,p,chi,unit\npitch,2,1.5,0.5,rad/s²\npitch,4,1.5,0.5,rad/s2\n",
        )
        .unwrap();
        assert!(fits.iter().all(|f| f.unit == StimulusUnit::Rotational));
        // written and read back: the same file (R² of hand-written parameters is unknown: NaN,
        // an empty cell, which no `==` on the structs can compare)
        let text = params_to_csv(&fits);
        assert_eq!(params_to_csv(&parse_params(&text).unwrap()), text);
        assert!(text.contains(",rad/s2,"), "{text}");
        assert_eq!(StevensModel::new(&fits).unwrap().unit(), StimulusUnit::Rotational);
        let e = parse_params(
            "motion,freq_hz,p,chi,unit\npitch,2,1.5,0.5,rad/s2\npitch,4,1.5,0.5,m/s2\n",
        )
        .unwrap_err()
        .to_string();
        assert!(e.contains("unit = m/s2, but earlier rows say rad/s2"), "{e}");
        let e = parse_params("motion,freq_hz,p,chi,unit\npitch,2,1.5,0.5,deg/s2\n")
            .unwrap_err()
            .to_string();
        assert!(e.contains("unit = `deg/s2`: expected m/s2"), "{e}");
        let r = parse_ratings("motion,freq_hz,accel,dci,unit\nroll,2,0.5,2,rad/s2\n").unwrap();
        assert_eq!(r[0].unit, StimulusUnit::Rotational);
    }

    #[test]
    fn interp_is_linear_inside_and_constant_outside() {
        let (x, y) = ([1.0, 2.0, 4.0], [0.0, 1.0, 3.0]);
        assert!((interp(&x, &y, 3.0) - 2.0).abs() < 1e-15);
        assert!((interp(&x, &y, 0.5) - 0.0).abs() < 1e-15);
        assert!((interp(&x, &y, 9.0) - 3.0).abs() < 1e-15);
    }
}
