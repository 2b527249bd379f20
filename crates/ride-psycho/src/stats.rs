//! Student's t quantile, for confidence intervals of fitted parameters, from `statrs`.

use crate::{PsychoError, Result};
use statrs::distribution::{ContinuousCDF, StudentsT};

/// The quantile t with P(T ≤ t) = `p` for Student's t with `nu` degrees of freedom.
///
/// # Errors
/// [`PsychoError::Invalid`] unless `nu` > 0 and 0 < `p` < 1.
pub fn t_quantile(p: f64, nu: f64) -> Result<f64> {
    if !(p > 0.0 && p < 1.0) {
        return Err(PsychoError::Invalid(format!("t quantile at p = {p}: expected 0 < p < 1")));
    }
    let t = StudentsT::new(0.0, 1.0, nu).map_err(|e| {
        PsychoError::Invalid(format!("t distribution with {nu} degrees of freedom: {e}"))
    })?;
    Ok(t.inverse_cdf(p))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn t_quantiles_match_tables() {
        // two-sided 95 % critical values, standard t tables
        for (nu, t) in [
            (1.0, 12.706),
            (2.0, 4.303),
            (5.0, 2.571),
            (10.0, 2.228),
            (30.0, 2.042),
            (120.0, 1.980),
        ] {
            assert!((t_quantile(0.975, nu).unwrap() - t).abs() < 1e-3, "nu = {nu}");
        }
        assert!(t_quantile(0.975, 0.0).is_err() && t_quantile(1.0, 5.0).is_err());
    }
}
