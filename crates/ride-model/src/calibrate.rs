//! Calibration: move free parameters until named quantities (natural frequencies) hit targets.
//!
//! The problem is a small nonlinear system g(x) = t with x > 0. It is solved by Gauss-Newton in
//! u = ln x, which keeps every parameter positive, with a forward-difference Jacobian (relative
//! step 1e-6), a least-squares step through QR ([`ride_solver::least_squares`]), and step halving
//! until the residual decreases.

use crate::{ModelError, Result};
use ride_solver::{Matrix, least_squares};
use serde::Serialize;

/// The outcome of a successful calibration.
#[derive(Debug, Clone, PartialEq, Serialize)]
pub struct CalibrationReport {
    /// The identified parameter values, in the order given.
    pub values: Vec<f64>,
    /// The quantities achieved at those values.
    pub achieved: Vec<f64>,
    /// The largest |achieved − target|.
    pub max_error: f64,
    /// Gauss-Newton iterations used.
    pub iterations: usize,
}

fn to_x(u: &[f64]) -> Vec<f64> {
    u.iter().map(|v| v.exp()).collect()
}
fn resid(g: &[f64], targets: &[f64]) -> Vec<f64> {
    g.iter().zip(targets).map(|(a, t)| a - t).collect()
}
fn norm(r: &[f64]) -> f64 {
    r.iter().map(|v| v * v).sum::<f64>().sqrt()
}
fn maxabs(r: &[f64]) -> f64 {
    r.iter().fold(0.0_f64, |m, v| m.max(v.abs()))
}

/// Forward-difference Jacobian of `eval` in the log-parameters `u`, where it gives `g`.
fn jacobian(
    eval: &mut impl FnMut(&[f64]) -> Result<Vec<f64>>,
    u: &[f64],
    g: &[f64],
) -> Result<Matrix<f64>> {
    let h = 1e-6;
    let mut jac = Matrix::zeros(g.len(), u.len());
    for j in 0..u.len() {
        let mut up = u.to_vec();
        up[j] += h;
        let gp = eval(&to_x(&up))?;
        for i in 0..g.len() {
            jac[(i, j)] = (gp[i] - g[i]) / h;
        }
    }
    Ok(jac)
}

/// Backtracks along the Gauss-Newton `step` (each component at most ±2 in ln x) until the
/// residual norm drops: the new (u, g, residual), or `None` if no step improves.
fn line_search(
    eval: &mut impl FnMut(&[f64]) -> Result<Vec<f64>>,
    u: &[f64],
    step: &[f64],
    r: &[f64],
    targets: &[f64],
) -> Option<(Vec<f64>, Vec<f64>, Vec<f64>)> {
    let mut alpha = 1.0;
    while alpha > 1e-4 {
        let trial: Vec<f64> =
            u.iter().zip(step).map(|(a, s)| a + alpha * s.clamp(-2.0, 2.0)).collect();
        if let Ok(gt) = eval(&to_x(&trial)) {
            let rt = resid(&gt, targets);
            if norm(&rt) < norm(r) {
                return Some((trial, gt, rt));
            }
        }
        alpha *= 0.5;
    }
    None
}

/// Finds x > 0 with `eval(x) ≈ targets` to within `tolerance` (in the units of the targets).
///
/// # Errors
/// [`ModelError::CalibrationStart`] when the start is not positive and finite,
/// [`ModelError::Underdetermined`] for fewer targets than parameters, `eval`'s error at the start,
/// [`ModelError::Insensitive`] or [`ModelError::NotReached`] when the targets are not reached
/// within 100 iterations (with the best values and what they achieve). Errors of `eval` during the line search shorten the step.
pub fn calibrate(
    mut eval: impl FnMut(&[f64]) -> Result<Vec<f64>>,
    start: &[f64],
    targets: &[f64],
    tolerance: f64,
) -> Result<CalibrationReport> {
    if start.is_empty() || start.iter().any(|x| !(x.is_finite() && *x > 0.0)) {
        return Err(ModelError::CalibrationStart { start: start.to_vec() });
    }
    if targets.len() < start.len() {
        return Err(ModelError::Underdetermined { targets: targets.len(), free: start.len() });
    }
    let mut u: Vec<f64> = start.iter().map(|x| x.ln()).collect();
    let mut g = eval(&to_x(&u))?;
    if g.len() != targets.len() {
        return Err(ModelError::Underdetermined { targets: g.len(), free: targets.len() });
    }
    let mut r = resid(&g, targets);
    let mut iterations = 0;
    while iterations < 100 && maxabs(&r) > tolerance {
        let jac = jacobian(&mut eval, &u, &g)?;
        let neg: Vec<f64> = r.iter().map(|v| -v).collect();
        let step =
            least_squares(&jac, &neg).map_err(|reason| ModelError::Insensitive { reason })?.x;
        match line_search(&mut eval, &u, &step, &r, targets) {
            Some((ut, gt, rt)) => (u, g, r) = (ut, gt, rt),
            None => break,
        }
        iterations += 1;
    }
    if maxabs(&r) <= tolerance {
        return Ok(CalibrationReport {
            values: to_x(&u),
            achieved: g,
            max_error: maxabs(&r),
            iterations,
        });
    }
    Err(ModelError::NotReached(Box::new(crate::Shortfall {
        targets: targets.to_vec(),
        best: to_x(&u),
        max_error: maxabs(&r),
        diagnosis: diagnose(&mut eval, &u, &g, &r),
        achieved: g,
    })))
}

/// Why Gauss-Newton stopped short: a turning point (the residual's gradient Jᵀr all but vanishes,
/// so no small change of the parameters brings the quantities closer) or a search that ran out. Gives
/// each quantity's change per +1 % of each parameter.
fn diagnose(
    eval: &mut impl FnMut(&[f64]) -> Result<Vec<f64>>,
    u: &[f64],
    g: &[f64],
    r: &[f64],
) -> String {
    let Ok(jac) = jacobian(eval, u, g) else {
        return "the quantities cannot be evaluated around these values".into();
    };
    // d(quantity)/d(+1 % of parameter j) = J_ij · ln 1.01
    let per_percent: Vec<Vec<f64>> =
        (0..g.len()).map(|i| (0..u.len()).map(|j| jac[(i, j)] * 1.01f64.ln()).collect()).collect();
    let grad: Vec<f64> =
        (0..u.len()).map(|j| (0..g.len()).map(|i| jac[(i, j)] * r[i]).sum()).collect();
    let fmt = |v: &[Vec<f64>]| {
        let rows: Vec<String> = v
            .iter()
            .map(|row| {
                let c: Vec<String> = row.iter().map(|x| format!("{x:+.4}")).collect();
                format!("[{}]", c.join(", "))
            })
            .collect();
        rows.join(", ")
    };
    // the residual's slope along the best direction, per unit of ln x: if even a change by a
    // factor e would shrink the residual by under 1 % (linear estimate), nothing nearby helps
    if norm(&grad) < 0.01 * norm(r) * norm(r) {
        format!(
            "these values are a turning point: moving the free parameters either way takes the \
             quantities no closer (change per +1 % of each parameter: {}), so the targets lie \
             beyond what these parameters can reach; free other parameters, or move the targets",
            fmt(&per_percent)
        )
    } else {
        format!(
            "the search stopped while the quantities were still moving (change per +1 % of each \
             parameter: {}); try other start values",
            fmt(&per_percent)
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_target_beyond_a_turning_point_is_explained() {
        // g(x) = 1 + (ln x)² has its minimum 1 at x = 1: 0.5 cannot be reached, from either side
        let eval = |x: &[f64]| Ok(vec![1.0 + x[0].ln().powi(2)]);
        for start in [0.2, 5.0] {
            let e = calibrate(eval, &[start], &[0.5], 1e-6).unwrap_err().to_string();
            assert!(e.contains("turning point") && e.contains("give [1."), "{e}");
        }
        // 2.0 is reachable (x = e or 1/e)
        let ok = calibrate(eval, &[5.0], &[2.0], 1e-9).unwrap();
        assert!((ok.values[0] - 1f64.exp()).abs() < 1e-6, "{ok:?}");
    }
}
