//! Nonlinear force laws of a corner, for the time domain: a damper curve, bump and rebound
//! stops, and the tyre that leaves the road.
//!
//! Each law acts along one element of the assembled system ([`crate::System::element`]): its
//! *extension* e = h·x + h_r·u is a linear combination of the DOFs (with the massless Maxwell
//! nodes of [`crate::MaxwellForm::Explicit`]) and the road inputs, and it adds a *residual
//! tension* f(e, ė) to the linear model: the generalised force −h·f. The linear model keeps
//! its linear part (the damper's equivalent damping, the tyre spring), so a law that is linear
//! has f ≡ 0.
//!
//! | law | extension e | residual tension f |
//! |---|---|---|
//! | damper curve F(v) | rate of extension v = ė of the damper (rebound +) | F(v) − c_eq·v |
//! | bump stop B(d) | suspension travel (body point above the hub minus the hub) | −B(−e − clearance) in contact |
//! | rebound stop R(d) | the same | R(e − clearance) in contact |
//! | tyre, unilateral | hub minus road | min(0, W − k_t·e − c_t·ė): the tyre never pulls |
//!
//! W is the static wheel load (N). Clearances are measured from static equilibrium, where every
//! law carries no force (a damper at rest, stops from (0, 0) with clearance ≥ 0, a tyre with
//! W > 0): the static equilibrium of the nonlinear model is the linear one.

mod gaussian;
mod tables;

pub use tables::{CheckedCurve, CheckedStop, DamperCurve, Stop, Table};

use crate::{ModelError, Result};
use tables::invalid;

/// What a law is.
#[derive(Debug, Clone, PartialEq)]
pub enum LawKind {
    /// A damper curve, with the equivalent damping `c_eq` (N·s/m) the linear model carries.
    Damper {
        /// The curve.
        curve: CheckedCurve,
        /// The damping of the linear model's damper at this corner, N·s/m.
        c_eq: f64,
    },
    /// A bump stop on the suspension travel.
    BumpStop(CheckedStop),
    /// A rebound stop on the suspension travel.
    ReboundStop(CheckedStop),
    /// The unilateral tyre: it carries its static load `load` (N) plus the linear dynamic
    /// force k·(road − hub) + c·(road − hub)˙, and never pulls.
    Tyre {
        /// Static wheel load W, N (> 0).
        load: f64,
        /// Tyre stiffness, N/m.
        k: f64,
        /// Tyre damping, N·s/m.
        c: f64,
    },
}

/// A nonlinear force law along an element of the assembled system (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Law {
    /// The law's name: `damper_fl`, `bump_stop_fl`, `rebound_stop_fl`, `tyre_fl` (no corner
    /// suffix on the quarter car).
    pub name: String,
    /// The corner (`fl` …), `None` on the quarter car.
    pub corner: Option<&'static str>,
    /// What it is.
    pub kind: LawKind,
    /// Extension coefficients over the DOFs of the explicit form (m per unit DOF).
    pub h: Vec<f64>,
    /// Extension coefficients over the road inputs (m per m).
    pub hr: Vec<f64>,
}

/// A law's value at one extension and rate: the residual tension and its derivatives.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct LawValue {
    /// Residual tension f, N.
    pub f: f64,
    /// ∂f/∂e, N/m.
    pub df_de: f64,
    /// ∂f/∂ė, N·s/m.
    pub df_dv: f64,
    /// The piece of the law in force: a table segment, 0 out of contact (a stop) or in contact
    /// (the tyre). A change of piece within a step is a kink.
    pub piece: usize,
}

impl Law {
    /// The piece of the law in force at extension `e` (m) and rate `v` (m/s)
    /// ([`LawValue::piece`]).
    pub fn piece(&self, e: f64, v: f64) -> usize {
        match &self.kind {
            LawKind::Damper { curve, .. } => curve.0.segment(v),
            LawKind::BumpStop(s) => s.piece(-e),
            LawKind::ReboundStop(s) => s.piece(e),
            LawKind::Tyre { load, k, c } => usize::from(k * e + c * v - load > 0.0),
        }
    }

    /// The residual tension on piece `p` as a line f = α + β·e + γ·ė: (α N, β N/m, γ N·s/m).
    pub fn line(&self, p: usize) -> (f64, f64, f64) {
        match &self.kind {
            LawKind::Damper { curve, c_eq } => {
                let (a, k) = curve.0.line(p);
                (a, 0.0, k - c_eq)
            }
            LawKind::BumpStop(s) => {
                // compression is −e; the force pushes the ends apart: tension −B(−e)
                let (a, k) = s.line(p);
                (-a, k, 0.0)
            }
            LawKind::ReboundStop(s) => {
                let (a, k) = s.line(p);
                (a, k, 0.0)
            }
            LawKind::Tyre { load, k, c } => {
                if p == 1 {
                    (*load, -k, -c)
                } else {
                    (0.0, 0.0, 0.0)
                }
            }
        }
    }

    /// The residual tension at extension `e` (m) and rate `v` (m/s).
    pub fn eval(&self, e: f64, v: f64) -> LawValue {
        match &self.kind {
            LawKind::Damper { curve, c_eq } => {
                let (f, k, piece) = curve.eval(v);
                LawValue { f: f - c_eq * v, df_de: 0.0, df_dv: k - c_eq, piece }
            }
            LawKind::BumpStop(s) => {
                // compression is −e; the force pushes the ends apart: tension −B
                let (f, k, piece) = s.eval(-e);
                LawValue { f: -f, df_de: k, df_dv: 0.0, piece }
            }
            LawKind::ReboundStop(s) => {
                let (f, k, piece) = s.eval(e);
                LawValue { f, df_de: k, df_dv: 0.0, piece }
            }
            LawKind::Tyre { load, k, c } => {
                let pull = k * e + c * v - load;
                if pull > 0.0 {
                    LawValue { f: -pull, df_de: -k, df_dv: -c, piece: 1 }
                } else {
                    LawValue { f: 0.0, df_de: 0.0, df_dv: 0.0, piece: 0 }
                }
            }
        }
    }

    /// What the law reports as a channel: the damper's whole tension F(v), a stop's force
    /// (compressive for a bump stop, tensile for a rebound stop, both ≥ 0), or the tyre's
    /// contact (1 in contact, 0 lifted), from the residual `f` and rate `v`.
    pub fn reported(&self, f: f64, v: f64) -> f64 {
        match &self.kind {
            LawKind::Damper { c_eq, .. } => f + c_eq * v,
            LawKind::BumpStop(_) => -f,
            LawKind::ReboundStop(_) => f,
            LawKind::Tyre { .. } => {
                if f < 0.0 {
                    0.0
                } else {
                    1.0
                }
            }
        }
    }

    /// The time-domain channel [`Law::reported`] fills: `damper_force`, `bump_stop_force`,
    /// `rebound_stop_force` (N) or `contact` (1 in contact, 0 lifted), at the law's corner.
    pub fn channel(&self) -> crate::Channel {
        use crate::Quantity;
        let quantity = match &self.kind {
            LawKind::Damper { .. } => Quantity::DamperForce,
            LawKind::BumpStop(_) => Quantity::BumpStopForce,
            LawKind::ReboundStop(_) => Quantity::ReboundStopForce,
            LawKind::Tyre { .. } => Quantity::Contact,
        };
        crate::Channel {
            name: crate::channels::name(quantity, self.corner),
            quantity,
            corner: self.corner,
            unit: quantity.unit(),
            terms: vec![],
            static_value: None,
        }
    }
}

/// A corner's optional nonlinear keys, checked.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct CornerLaws {
    /// The damper curve.
    pub damper: Option<CheckedCurve>,
    /// The bump stop.
    pub bump_stop: Option<CheckedStop>,
    /// The rebound stop.
    pub rebound_stop: Option<CheckedStop>,
    /// An equivalent damping (N·s/m) set for the damper curve in place of its secant (a
    /// statistical linearisation); `None`: the secant.
    pub equivalent: Option<f64>,
}

/// Checks a corner's damping keys: exactly one of `damping` (N·s/m) and a `damper` curve;
/// returns the checked laws. `prefix` is the corner's table (`front`, `suspension`).
///
/// # Errors
/// [`ModelError::InvalidParameter`] for both or neither damper, and as the checks of
/// [`DamperCurve::check`] and [`Stop::check`].
pub(crate) fn check_corner(
    prefix: &str,
    damping: Option<f64>,
    damper: Option<&DamperCurve>,
    stops: (Option<&Stop>, Option<&Stop>),
) -> Result<CornerLaws> {
    match (damping, damper) {
        (Some(c), Some(_)) => {
            return Err(invalid(
                format!("{prefix}.damping"),
                c,
                format!("no `damping` beside [{prefix}.damper] (one damper per corner)"),
            ));
        }
        (None, None) => {
            return Err(ModelError::MissingKey {
                key: format!("{prefix}.damping"),
                expected: format!("a damping in N·s/m, or a [{prefix}.damper] curve"),
            });
        }
        (Some(c), None) => {
            crate::non_negative(&format!("{prefix}.damping"), c, "N·s/m")?;
        }
        (None, Some(_)) => {}
    }
    Ok(CornerLaws {
        equivalent: None,
        damper: damper.map(|d| d.check(&format!("{prefix}.damper"))).transpose()?,
        bump_stop: stops.0.map(|s| s.check(&format!("{prefix}.bump_stop"))).transpose()?,
        rebound_stop: stops.1.map(|s| s.check(&format!("{prefix}.rebound_stop"))).transpose()?,
    })
}

impl CornerLaws {
    /// The linear model's damping, N·s/m: `damping` as given, or the damper curve's secant
    /// (F(v) − F(−v))/2v at the linearisation velocity `v` (m/s).
    pub fn damping(&self, damping: Option<f64>, v: f64) -> f64 {
        match (&self.damper, self.equivalent) {
            (Some(_), Some(c)) => c,
            (Some(curve), None) => curve.secant(v),
            (None, _) => damping.unwrap_or(0.0),
        }
    }
}

/// The default velocity at which a damper curve is linearised for the frequency domain, m/s.
pub const LINEARISE_VELOCITY: f64 = 0.1;

/// Checks a linearisation velocity: finite, > 0 and at most 10 m/s (no car damper works
/// faster).
pub(crate) fn check_linearise_velocity(v: f64) -> Result<f64> {
    if v.is_finite() && v > 0.0 && v <= 10.0 {
        Ok(v)
    } else {
        Err(invalid("linearise_velocity".into(), v, "0 < v ≤ 10 m/s"))
    }
}

/// The names of a corner's elements in the assembled system.
pub(crate) struct ElementNames<'a> {
    /// The corner (`fl` …), `None` on the quarter car.
    pub corner: Option<&'static str>,
    /// The Maxwell element of a Maxwell corner.
    pub maxwell: &'a str,
    /// The Kelvin-Voigt damper of a Kelvin-Voigt corner.
    pub damper: &'a str,
    /// The suspension spring (body point minus hub: the travel).
    pub spring: &'a str,
    /// The tyre spring (hub minus road).
    pub tyre: &'a str,
}

/// The laws of one corner over `sys` (explicit form): its damper curve with the linear
/// model's damping `c_eq` (N·s/m), its stops, and the unilateral tyre `(load N, k N/m, c N·s/m)`
/// if given.
pub(crate) fn corner(
    sys: &crate::System,
    names: &ElementNames<'_>,
    laws: &CornerLaws,
    c_eq: f64,
    tyre: Option<(f64, f64, f64)>,
) -> Result<Vec<Law>> {
    let find = |name: &str, spring: bool| {
        sys.elements()
            .iter()
            .find(|e| e.name == name && matches!(e.kind, crate::ElementKind::Spring(_)) == spring)
            .ok_or_else(|| ModelError::InvalidElement {
                item: "element",
                name: name.into(),
                field: "law",
                value: 0.0,
                expected: "an element of the assembled system for the law to act along",
            })
    };
    let named = |stem: &str| match names.corner {
        Some(c) => format!("{stem}_{c}"),
        None => stem.to_string(),
    };
    let mut out = vec![];
    if let Some(curve) = &laws.damper {
        // a Maxwell element (damper at the hub end a, node between) or a Kelvin-Voigt damper
        // from the body point (a) to the hub (b)
        let (h, hr) = match find(names.maxwell, false).ok().filter(|e| e.node.is_some()) {
            Some(e) => {
                // extension of the damper: node − hub = node − a
                let mut h: Vec<f64> = e.a.0.iter().map(|v| -v).collect();
                h[e.node.unwrap_or_default()] += 1.0;
                (h, e.a.1.iter().map(|v| -v).collect())
            }
            None => {
                let e = find(names.damper, false)?;
                (e.g.clone(), e.gr.clone())
            }
        };
        let kind = LawKind::Damper { curve: curve.clone(), c_eq };
        out.push(Law { name: named("damper"), corner: names.corner, kind, h, hr });
    }
    let travel = find(names.spring, true)?;
    for (stem, stop, bump) in
        [("bump_stop", &laws.bump_stop, true), ("rebound_stop", &laws.rebound_stop, false)]
    {
        if let Some(s) = stop {
            let kind =
                if bump { LawKind::BumpStop(s.clone()) } else { LawKind::ReboundStop(s.clone()) };
            let (h, hr) = (travel.g.clone(), travel.gr.clone());
            out.push(Law { name: named(stem), corner: names.corner, kind, h, hr });
        }
    }
    if let Some((load, k, c)) = tyre {
        let e = find(names.tyre, true)?;
        let kind = LawKind::Tyre { load, k, c };
        out.push(Law {
            name: named("tyre"),
            corner: names.corner,
            kind,
            h: e.g.clone(),
            hr: e.gr.clone(),
        });
    }
    Ok(out)
}

#[cfg(test)]
#[allow(clippy::float_cmp)] // the zero of a law out of contact is exact
mod tests {
    use super::tables::tests::digressive;
    use super::*;

    #[test]
    fn each_piece_is_the_line_the_law_evaluates_to() {
        let stop = |c| {
            Stop {
                clearance: c,
                deflection: vec![0.0, 0.01, 0.02, 0.03],
                force: vec![0.0, 1500.0, 6000.0, 20000.0],
            }
            .check("s")
            .unwrap()
        };
        let curve = digressive().check("d").unwrap();
        let law = |kind| Law { name: "x".into(), corner: None, kind, h: vec![], hr: vec![] };
        let laws = [
            law(LawKind::Damper { curve, c_eq: 4000.0 }),
            law(LawKind::BumpStop(stop(0.04))),
            law(LawKind::ReboundStop(stop(0.06))),
            law(LawKind::Tyre { load: 3000.0, k: 2e5, c: 500.0 }),
        ];
        for l in &laws {
            for i in -40..=40 {
                let (e, v) = (0.0031 * i as f64, 0.047 * i as f64);
                let val = l.eval(e, v);
                let (a, b, c) = l.line(l.piece(e, v));
                assert_eq!(val.piece, l.piece(e, v));
                assert!((a + b * e + c * v - val.f).abs() < 1e-9 * (1.0 + val.f.abs()), "{l:?}");
                assert!((b - val.df_de).abs() < 1e-9 && (c - val.df_dv).abs() < 1e-9);
            }
        }
    }

    #[test]
    fn the_laws_carry_no_force_at_static_equilibrium_and_the_tyre_never_pulls() {
        let stop = Stop { clearance: 0.04, deflection: vec![0.0, 0.01], force: vec![0.0, 5000.0] }
            .check("s")
            .unwrap();
        let law = |kind| Law { name: "x".into(), corner: None, kind, h: vec![], hr: vec![] };
        let bump = law(LawKind::BumpStop(stop.clone()));
        let rebound = law(LawKind::ReboundStop(stop));
        let tyre = law(LawKind::Tyre { load: 3000.0, k: 2e5, c: 0.0 });
        for l in [&bump, &rebound, &tyre] {
            assert_eq!(l.eval(0.0, 0.0).f, 0.0, "{:?}", l.kind);
        }
        // 5 mm into the bump stop: 2500 N of compression, a tension of −2500 N
        assert!((bump.eval(-0.045, 0.0).f + 2500.0).abs() < 1e-9);
        assert_eq!(bump.eval(0.045, 0.0).f, 0.0);
        assert!((rebound.eval(0.045, 0.0).f - 2500.0).abs() < 1e-9);
        // the hub 2 cm above the road: the spring would pull 4000 − 3000 N; the law cancels it
        let v = tyre.eval(0.02, 0.0);
        assert!((v.f + 1000.0).abs() < 1e-9 && v.piece == 1);
        assert_eq!(tyre.reported(v.f, 0.0), 0.0);
    }
}
