//! The vocabulary of assembly: degrees of freedom and their units, linear combinations of
//! them (a point of a rigid body, a deflection), and the elements as they were stamped.

use std::ops::{Add, Mul, Neg, Sub};

/// Unit of a degree of freedom.
#[derive(Debug, Clone, Copy, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Unit {
    /// Translation, m.
    Metre,
    /// Rotation, rad.
    Radian,
}

impl Unit {
    /// The SI symbol, `m` or `rad`.
    pub fn symbol(self) -> &'static str {
        match self {
            Unit::Metre => "m",
            Unit::Radian => "rad",
        }
    }
}

/// A degree of freedom of an assembled system.
#[derive(Debug, Clone, PartialEq)]
pub struct Dof {
    /// Name, for example `body_heave` or `wheel_fl`.
    pub name: String,
    /// Unit of the coordinate.
    pub unit: Unit,
    /// Mass (kg) or moment of inertia (kg·m²) on the diagonal of M; zero for a massless node.
    pub inertia: f64,
}

impl Dof {
    /// Whether the DOF carries no inertia (the node of an explicit Maxwell element).
    pub fn is_massless(&self) -> bool {
        self.inertia == 0.0
    }
}

/// A linear combination of DOFs and road inputs: the displacement of a point, or the deflection
/// of an element.
///
/// `Lin::ground()` is the fixed ground, `Lin::road(w)` the road displacement under wheel `w`.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Lin {
    /// `(dof index, coefficient)` pairs.
    pub dofs: Vec<(usize, f64)>,
    /// `(road input index, coefficient)` pairs.
    pub road: Vec<(usize, f64)>,
}

impl Lin {
    /// The fixed ground (zero displacement).
    pub fn ground() -> Self {
        Self::default()
    }
    /// DOF `i` itself.
    pub fn dof(i: usize) -> Self {
        Self { dofs: vec![(i, 1.0)], road: vec![] }
    }
    /// Road input `w` itself.
    pub fn road(w: usize) -> Self {
        Self { dofs: vec![], road: vec![(w, 1.0)] }
    }
    pub(crate) fn dense(&self, n: usize, nr: usize) -> (Vec<f64>, Vec<f64>) {
        let (mut g, mut gr) = (vec![0.0; n], vec![0.0; nr]);
        self.add_dense(1.0, &mut g, &mut gr);
        (g, gr)
    }

    /// Adds `scale` times this combination to the dense coefficients `g` (DOFs) and `gr` (road
    /// inputs), each coefficient multiplied as `Lin * scale` multiplies it.
    pub(crate) fn add_dense(&self, scale: f64, g: &mut [f64], gr: &mut [f64]) {
        for &(i, v) in &self.dofs {
            g[i] += v * scale;
        }
        for &(w, v) in &self.road {
            gr[w] += v * scale;
        }
    }
}

impl Add for Lin {
    type Output = Lin;
    fn add(mut self, rhs: Lin) -> Lin {
        self.dofs.extend(rhs.dofs);
        self.road.extend(rhs.road);
        self
    }
}

impl Mul<f64> for Lin {
    type Output = Lin;
    fn mul(mut self, s: f64) -> Lin {
        self.dofs.iter_mut().for_each(|p| p.1 *= s);
        self.road.iter_mut().for_each(|p| p.1 *= s);
        self
    }
}

impl Neg for Lin {
    type Output = Lin;
    fn neg(self) -> Lin {
        self * -1.0
    }
}

impl Sub for Lin {
    type Output = Lin;
    fn sub(self, rhs: Lin) -> Lin {
        self + (-rhs)
    }
}

/// A rigid body with heave and, optionally, pitch and roll DOFs about a reference point.
///
/// In ISO 8855 axes (x forward, y left, z up; positive pitch lowers the nose, positive roll
/// lifts the left side), the point at vehicle coordinates (x, y) moves vertically by
/// `u = z − (x − x0)·θ + (y − y0)·φ`, where (x0, y0) is the reference point.
#[derive(Debug, Clone, Copy)]
pub struct RigidBody {
    /// Index of the heave DOF.
    pub heave: usize,
    /// Index of the pitch DOF, if the body pitches.
    pub pitch: Option<usize>,
    /// Index of the roll DOF, if the body rolls.
    pub roll: Option<usize>,
    /// Reference point (x0, y0), m.
    pub origin: (f64, f64),
}

impl RigidBody {
    /// Vertical displacement of the point at vehicle coordinates (x, y), m.
    pub fn point(&self, x: f64, y: f64) -> Lin {
        let mut l = Lin::dof(self.heave);
        if let Some(p) = self.pitch {
            l.dofs.push((p, -(x - self.origin.0)));
        }
        if let Some(r) = self.roll {
            l.dofs.push((r, y - self.origin.1));
        }
        l
    }
}

/// What an element is, with its linear coefficients.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ElementKind {
    /// A spring, N/m (or N·m/rad).
    Spring(f64),
    /// A viscous damper, N·s/m (or N·m·s/rad).
    Damper(f64),
    /// Damper `c` (N·s/m, at end a) in series with spring `k` (N/m, at end b).
    Maxwell {
        /// Damping, N·s/m.
        c: f64,
        /// Series stiffness, N/m.
        k: f64,
    },
}

/// An element as it was stamped into a [`crate::System`]: its name, its kind and coefficients, and its
/// deflection `a − b` as dense coefficients over the system's DOFs and road inputs, so that a
/// force law (a damper curve, a stop) can be evaluated on one element after assembly.
#[derive(Debug, Clone, PartialEq)]
pub struct AssembledElement {
    /// The element's name (`damper_fl`, `tyre`, …).
    pub name: String,
    /// What it is, with its linear coefficients.
    pub kind: ElementKind,
    /// Deflection coefficients over the system's DOFs (m per unit DOF).
    pub g: Vec<f64>,
    /// Deflection coefficients over the road inputs (m per m).
    pub gr: Vec<f64>,
    /// The displacement of end `a` alone over the DOFs and the road inputs (where a Maxwell
    /// element's damper is attached).
    pub a: (Vec<f64>, Vec<f64>),
    /// The massless node between damper and spring of a Maxwell element in
    /// [`crate::MaxwellForm::Explicit`] (its DOF index); `None` otherwise.
    pub node: Option<usize>,
}

impl AssembledElement {
    /// The deflection `a − b` of the element for DOF displacements `x` and road inputs `u`, m.
    pub fn deflection(&self, x: &[f64], u: &[f64]) -> f64 {
        dot(&self.g, x) + dot(&self.gr, u)
    }

    /// The deflection of the damper part, `a − node`, of an explicit Maxwell element (the
    /// whole deflection for any other element), m.
    pub fn damper_deflection(&self, x: &[f64], u: &[f64]) -> f64 {
        match self.node {
            Some(r) => dot(&self.a.0, x) + dot(&self.a.1, u) - x[r],
            None => self.deflection(x, u),
        }
    }

    /// The deflection of the series spring, `node − b`, of an explicit Maxwell element (the
    /// whole deflection for any other element), m.
    pub fn spring_deflection(&self, x: &[f64], u: &[f64]) -> f64 {
        match self.node {
            // node − b = node − a + (a − b)
            Some(r) => x[r] - (dot(&self.a.0, x) + dot(&self.a.1, u)) + self.deflection(x, u),
            None => self.deflection(x, u),
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(a, b)| a * b).sum()
}
