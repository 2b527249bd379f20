//! Element-based assembly: DOFs, points of rigid bodies, springs, dampers and Maxwell elements,
//! and the harmonic response of the assembled system.

pub use crate::element::{AssembledElement, Dof, ElementKind, Lin, RigidBody, Unit};
pub use crate::system::{Harmonic, MaxwellTerm, System};
use crate::{ModelError, Result};
use ride_solver::Matrix;

use ElementKind as Kind;

/// An element as the builder holds it: its name, kind and ends.
#[derive(Debug, Clone)]
struct Element {
    name: String,
    kind: Kind,
    a: Lin,
    b: Lin,
}

/// How Maxwell elements enter the assembled system.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum MaxwellForm {
    /// Frequency-dependent complex stiffness `Z(ω) = jωc·k/(k + jωc)`, eq. (5) of the paper.
    Condensed,
    /// A massless node between damper and spring, as in the paper's appendix (x9…x12).
    Explicit,
}

/// Collects DOFs, inertias, road inputs and elements, and assembles them into a [`System`].
#[derive(Debug, Clone, Default)]
pub struct ModelBuilder {
    dofs: Vec<Dof>,
    road: Vec<String>,
    elements: Vec<Element>,
}

impl ModelBuilder {
    /// An empty model.
    pub fn new() -> Self {
        Self::default()
    }

    /// The names of the DOFs declared so far, in index order.
    pub fn dof_names(&self) -> impl Iterator<Item = &str> {
        self.dofs.iter().map(|d| d.name.as_str())
    }

    /// Adds a DOF with its inertia (kg for `Metre`, kg·m² for `Radian`) and returns its index.
    pub fn dof(&mut self, name: &str, unit: Unit, inertia: f64) -> usize {
        self.dofs.push(Dof { name: name.into(), unit, inertia });
        self.dofs.len() - 1
    }

    /// Adds a rigid body with heave and optional pitch and roll DOFs named `heave`, `pitch`,
    /// `roll` (pass `None` to omit a rotation).
    pub fn rigid_body(
        &mut self,
        heave: (&str, f64),
        pitch: Option<(&str, f64)>,
        roll: Option<(&str, f64)>,
        origin: (f64, f64),
    ) -> RigidBody {
        let h = self.dof(heave.0, Unit::Metre, heave.1);
        let p = pitch.map(|(n, i)| self.dof(n, Unit::Radian, i));
        let r = roll.map(|(n, i)| self.dof(n, Unit::Radian, i));
        RigidBody { heave: h, pitch: p, roll: r, origin }
    }

    /// Adds a road input (a prescribed displacement, m) and returns it as a point.
    pub fn road_input(&mut self, name: &str) -> Lin {
        self.road.push(name.into());
        Lin::road(self.road.len() - 1)
    }

    /// A spring of stiffness `k` (N/m, or N·m/rad between rotations) on the deflection `a − b`.
    pub fn spring(&mut self, name: &str, k: f64, a: Lin, b: Lin) {
        self.elements.push(Element { name: name.into(), kind: Kind::Spring(k), a, b });
    }

    /// A viscous damper `c` (N·s/m, or N·m·s/rad) on the deflection rate of `a − b`.
    pub fn damper(&mut self, name: &str, c: f64, a: Lin, b: Lin) {
        self.elements.push(Element { name: name.into(), kind: Kind::Damper(c), a, b });
    }

    /// A suspension corner's damper between `top` (the body point) and `hub`, and the one rule
    /// for where it sits: with a finite `top_mount` stiffness (N/m) a Maxwell element `name`
    /// (the damper at the hub, the top mount at the body; left out when `c` is 0, as it then
    /// carries no force), otherwise a Kelvin-Voigt damper `kv_name` straight on the body.
    pub fn corner_damper(
        &mut self,
        name: &str,
        kv_name: &str,
        c: f64,
        top_mount: Option<f64>,
        top: Lin,
        hub: Lin,
    ) {
        match top_mount {
            Some(_) if c == 0.0 => {}
            Some(kd) if kd.is_finite() => self.maxwell(name, c, kd, hub, top),
            _ => self.damper(kv_name, c, top, hub),
        }
    }

    /// A Maxwell element: damper `c` (N·s/m) attached at `a`, in series with spring `k` (N/m)
    /// attached at `b`. In [`MaxwellForm::Explicit`] the node between them is a massless DOF
    /// named `node_<name>`.
    pub fn maxwell(&mut self, name: &str, c: f64, k: f64, a: Lin, b: Lin) {
        self.elements.push(Element { name: name.into(), kind: Kind::Maxwell { c, k }, a, b });
    }

    /// Checks the element list: unique, non-empty DOF and road-input names; finite, non-negative
    /// inertias; every element's points on declared DOFs and road inputs with finite
    /// coefficients; finite, non-negative spring and damper values, and Maxwell elements with
    /// c > 0 and k > 0 (a zero would leave their node without a path).
    ///
    /// # Errors
    /// [`ModelError::DuplicateName`], [`ModelError::IndexOutOfRange`] or
    /// [`ModelError::InvalidElement`] naming the first offending DOF, input or element.
    pub fn validate(&self) -> Result<()> {
        let dup = |kind, name: &str| Err(ModelError::DuplicateName { kind, name: name.into() });
        let mut names = std::collections::BTreeSet::new();
        for d in &self.dofs {
            if d.name.is_empty() || !names.insert(d.name.as_str()) {
                return dup("DOF", &d.name);
            }
            if !(d.inertia.is_finite() && d.inertia >= 0.0) {
                return Err(ModelError::InvalidElement {
                    item: "DOF",
                    name: d.name.clone(),
                    field: "inertia",
                    value: d.inertia,
                    expected: "a finite value ≥ 0 (kg or kg·m²)",
                });
            }
        }
        let mut inputs = std::collections::BTreeSet::new();
        for r in &self.road {
            if r.is_empty() || !inputs.insert(r.as_str()) {
                return dup("road input", r);
            }
        }
        for e in &self.elements {
            self.validate_element(e)?;
        }
        Ok(())
    }

    fn validate_element(&self, e: &Element) -> Result<()> {
        let bad = |field, value, expected| {
            Err(ModelError::InvalidElement {
                item: "element",
                name: e.name.clone(),
                field,
                value,
                expected,
            })
        };
        let range = |kind, index, len| {
            Err(ModelError::IndexOutOfRange { element: e.name.clone(), kind, index, len })
        };
        let (n, nr) = (self.dofs.len(), self.road.len());
        for l in [&e.a, &e.b] {
            if let Some((i, _)) = l.dofs.iter().find(|(i, _)| *i >= n) {
                return range("DOF", *i, n);
            }
            if let Some((w, _)) = l.road.iter().find(|(w, _)| *w >= nr) {
                return range("road input", *w, nr);
            }
            if let Some((_, v)) = l.dofs.iter().chain(&l.road).find(|(_, v)| !v.is_finite()) {
                return bad("coefficient", *v, "a finite point coefficient");
            }
        }
        let ok = |v: f64| v.is_finite() && v >= 0.0;
        match e.kind {
            Kind::Spring(k) if !ok(k) => bad("stiffness", k, "a finite value ≥ 0"),
            Kind::Damper(c) if !ok(c) => bad("damping", c, "a finite value ≥ 0"),
            Kind::Maxwell { c, .. } if !(ok(c) && c > 0.0) => {
                bad("damping", c, "a finite value > 0 (a Maxwell element's damper)")
            }
            Kind::Maxwell { k, .. } if !(ok(k) && k > 0.0) => {
                bad("stiffness", k, "a finite value > 0 (a Maxwell element's spring)")
            }
            _ => Ok(()),
        }
    }

    /// Validates the element list ([`ModelBuilder::validate`]) and stamps every element into
    /// M, C, K and the road-input matrices.
    ///
    /// # Errors
    /// As [`ModelBuilder::validate`].
    pub fn assemble(&self, form: MaxwellForm) -> Result<System> {
        self.validate()?;
        let mut dofs = self.dofs.clone();
        if form == MaxwellForm::Explicit {
            for e in &self.elements {
                if matches!(e.kind, Kind::Maxwell { .. }) {
                    dofs.push(Dof {
                        name: format!("node_{}", e.name),
                        unit: Unit::Metre,
                        inertia: 0.0,
                    });
                }
            }
        }
        let n = dofs.len();
        let nr = self.road.len();
        let mut s = System {
            m: Matrix::from_fn(n, n, |i, j| if i == j { dofs[i].inertia } else { 0.0 }),
            c: Matrix::zeros(n, n),
            k: Matrix::zeros(n, n),
            kr: Matrix::zeros(n, nr),
            cr: Matrix::zeros(n, nr),
            maxwell: vec![],
            elements: Vec::with_capacity(self.elements.len()),
            physical: self.dofs.len(),
            dofs,
            road: self.road.clone(),
        };
        let mut node = self.dofs.len();
        for e in &self.elements {
            let a = e.a.dense(n, nr);
            // the deflection a − b, summed as `Lin`'s a + (−b) would be
            let (mut g, mut gr) = a.clone();
            e.b.add_dense(-1.0, &mut g, &mut gr);
            let mut at_node = None;
            match e.kind {
                Kind::Spring(k) => stamp(&mut s.k, &mut s.kr, k, &g, &gr),
                Kind::Damper(c) => stamp(&mut s.c, &mut s.cr, c, &g, &gr),
                Kind::Maxwell { c, k } => match form {
                    MaxwellForm::Condensed => {
                        s.maxwell.push(MaxwellTerm { c, k, g: g.clone(), gr: gr.clone() });
                    }
                    MaxwellForm::Explicit => {
                        at_node = Some(node);
                        // the damper a − node, then the series spring node − b
                        let (mut ga, gra) = a.clone();
                        ga[node] -= 1.0;
                        stamp(&mut s.c, &mut s.cr, c, &ga, &gra);
                        let (mut gb, mut grb) = (vec![0.0; n], vec![0.0; nr]);
                        gb[node] = 1.0;
                        e.b.add_dense(-1.0, &mut gb, &mut grb);
                        stamp(&mut s.k, &mut s.kr, k, &gb, &grb);
                        node += 1;
                    }
                },
            }
            s.elements.push(AssembledElement {
                name: e.name.clone(),
                kind: e.kind,
                g,
                gr,
                a,
                node: at_node,
            });
        }
        Ok(s)
    }
}

/// Adds v·g·gᵀ to `sq` and −v·g·grᵀ to `road` for an element of coefficient v and deflection
/// coefficients `g` (DOFs) and `gr` (road inputs).
fn stamp(sq: &mut Matrix<f64>, road: &mut Matrix<f64>, v: f64, g: &[f64], gr: &[f64]) {
    for (i, gi) in g.iter().enumerate() {
        if *gi == 0.0 {
            continue;
        }
        for (j, gj) in g.iter().enumerate() {
            sq[(i, j)] += v * gi * gj;
        }
        for (w, gw) in gr.iter().enumerate() {
            road[(i, w)] -= v * gi * gw;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ride_solver::C64;

    #[test]
    fn rigid_body_points_follow_iso_8855() {
        // positive pitch lowers the nose, positive roll lifts the left side
        let b = RigidBody { heave: 0, pitch: Some(1), roll: Some(2), origin: (0.0, 0.0) };
        let front_left = b.point(1.0, 0.5);
        assert_eq!(front_left.dofs, vec![(0, 1.0), (1, -1.0), (2, 0.5)]);
        let seat = RigidBody { heave: 3, pitch: Some(4), roll: Some(5), origin: (0.4, -0.6) };
        assert_eq!(seat.point(0.4, -0.6).dofs, vec![(3, 1.0), (4, -0.0), (5, 0.0)]);
    }

    #[test]
    fn a_spring_to_the_road_stamps_k_and_the_input() {
        // one mass on a spring k to the road: K = [k], B = [k]
        let mut b = ModelBuilder::new();
        let x = Lin::dof(b.dof("x", Unit::Metre, 2.0));
        let r = b.road_input("road");
        b.spring("k", 50.0, x, r);
        let s = b.assemble(MaxwellForm::Condensed).unwrap();
        assert_eq!(s.stiffness().data(), &[50.0]);
        let mut f = Matrix::zeros(1, 1);
        s.input_matrix_into(3.0, &mut f);
        assert_eq!(f.data(), &[C64::new(50.0, 0.0)]);
    }

    #[test]
    fn an_invalid_element_list_is_an_error_not_a_panic() {
        // architecture invariant: only a valid element list can be assembled
        let mut b = ModelBuilder::new();
        let x = Lin::dof(b.dof("x", Unit::Metre, 2.0));
        b.spring("to_nowhere", 50.0, x.clone(), Lin::dof(7));
        let e = b.assemble(MaxwellForm::Condensed).unwrap_err();
        assert!(e.to_string().contains("to_nowhere") && e.to_string().contains("index 7"), "{e}");

        let mut b = ModelBuilder::new();
        let x = Lin::dof(b.dof("x", Unit::Metre, 2.0));
        let r = b.road_input("road");
        b.maxwell("m", 0.0, 1e5, x.clone(), r.clone());
        assert!(b.assemble(MaxwellForm::Explicit).is_err(), "c = 0 leaves the node floating");

        let mut b = ModelBuilder::new();
        b.dof("x", Unit::Metre, 2.0);
        b.dof("x", Unit::Metre, 1.0);
        assert!(b.assemble(MaxwellForm::Condensed).is_err(), "duplicate DOF name");

        let mut b = ModelBuilder::new();
        let x = Lin::dof(b.dof("x", Unit::Metre, 2.0));
        b.damper("d", f64::NAN, x, Lin::ground());
        assert!(b.assemble(MaxwellForm::Condensed).is_err(), "NaN damping");
    }

    #[test]
    fn maxwell_impedance_limits() {
        // Z → jωc for ω → 0 (the damper dominates), → k for ω → ∞ (the spring dominates)
        let t = MaxwellTerm { c: 1000.0, k: 1e5, g: vec![], gr: vec![] };
        let lo = t.impedance(1e-3);
        // Z − jωc ≈ (ωc)²/k = 1e-5 here (first term of the expansion in ωc/k)
        assert!((lo - C64::new(0.0, 1.0)).norm() < 2e-5);
        let hi = t.impedance(1e9);
        assert!((hi - C64::new(1e5, 0.0)).norm() < 1e-3 * 1e5);
    }
}
