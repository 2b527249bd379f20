//! Each law's extension and rate as rows over the state, the inputs and the laws' forces.

use ride_model::{FirstOrder, Law, Matrix};

/// Each law's extension and rate as rows (laws × states, laws × inputs, laws × laws), dense.
pub(super) struct LawRows {
    /// The extension over the state.
    pub(super) pe: Vec<f64>,
    /// The rate over the state: the DOFs' velocities and the nodes' rates (rows of A).
    pub(super) pv: Vec<f64>,
    /// The extension over the road inputs.
    pub(super) ue: Vec<f64>,
    /// The rate over the road inputs and their rates (the nodes' input rows).
    pub(super) uv: Vec<f64>,
    pub(super) dv: Vec<f64>,
    /// The rate's direct part in the laws' forces, H_n·B_f.
    pub(super) wn: Vec<f64>,
}

impl LawRows {
    pub(super) fn new(fo: &FirstOrder, laws: &[Law], bf: &Matrix<f64>) -> Self {
        let (ns, nu, nf, nq) = (fo.a.nrows(), fo.b_u.ncols(), laws.len(), fo.q.len());
        let (mut pe, mut pv) = (vec![0.0; nf * ns], vec![0.0; nf * ns]);
        let (mut uv, mut dv, mut wn) = (vec![0.0; nf * nu], vec![0.0; nf * nu], vec![0.0; nf * nf]);
        let mut ue = vec![0.0; nf * nu];
        for (i, law) in laws.iter().enumerate() {
            for (j, &d) in fo.q.iter().enumerate() {
                pe[i * ns + j] += law.h[d];
                pv[i * ns + nq + j] += law.h[d];
            }
            for (j, &d) in fo.r.iter().enumerate() {
                let (c, row) = (law.h[d], 2 * nq + j);
                pe[i * ns + row] += c;
                // a node's rate is a row of the first-order form
                for k in 0..ns {
                    pv[i * ns + k] += c * fo.a[(row, k)];
                }
                for w in 0..nu {
                    uv[i * nu + w] += c * fo.b_u[(row, w)];
                    dv[i * nu + w] += c * fo.b_v[(row, w)];
                }
                for m in 0..nf {
                    wn[i * nf + m] += c * bf[(row, m)];
                }
            }
            for w in 0..nu {
                ue[i * nu + w] = law.hr[w];
                dv[i * nu + w] += law.hr[w];
            }
        }
        Self { pe, pv, ue, uv, dv, wn }
    }
}

/// A row with few non-zeros: a law's extension touches a corner's DOFs only.
#[derive(Debug, Clone)]
pub(super) struct Sparse(Vec<(usize, f64)>);

impl Sparse {
    pub(super) fn new(row: &[f64]) -> Self {
        Self(row.iter().enumerate().filter(|(_, v)| **v != 0.0).map(|(k, v)| (k, *v)).collect())
    }

    pub(super) fn dot(&self, x: &[f64]) -> f64 {
        self.0.iter().map(|&(k, v)| v * x[k]).sum()
    }
}

/// y += Σ_j f_j·(column j of `cols`), skipping the laws that carry nothing (most stops, most
/// of the time).
pub(super) fn add_columns(y: &mut [f64], cols: &[f64], f: &[f64], nf: usize) {
    let n = y.len();
    for (j, fj) in f.iter().enumerate().take(nf) {
        if *fj != 0.0 {
            for (y, c) in y.iter_mut().zip(&cols[j * n..(j + 1) * n]) {
                *y += fj * c;
            }
        }
    }
}

/// Whether a law reads its extension and its rate.
pub(super) fn reads(l: &Law) -> (bool, bool) {
    use ride_model::LawKind;
    match &l.kind {
        LawKind::Damper { .. } => (false, true),
        LawKind::BumpStop(_) | LawKind::ReboundStop(_) => (true, false),
        LawKind::Tyre { c, .. } => (true, *c != 0.0),
    }
}

/// A law's force scale, N: the largest force of its table, or the static load of a tyre.
pub(super) fn law_scale(l: &Law) -> f64 {
    use ride_model::LawKind;
    let s = match &l.kind {
        LawKind::Damper { curve, .. } => curve.eval(1.0).0.abs().max(curve.eval(-1.0).0.abs()),
        LawKind::BumpStop(s) | LawKind::ReboundStop(s) => s.eval(s.clearance + 0.01).0,
        LawKind::Tyre { load, .. } => *load,
    };
    s.max(1.0)
}
