//! Output channels beyond the DOFs: the quantities a ride engineer trades against each other,
//! comfort (accelerations), road holding (dynamic tyre force) and working space (suspension
//! travel), each a linear combination of DOF and road-input responses.
//!
//! A channel's value at angular frequency ω is Σ c(jω)·X_i + Σ c(jω)·u_w with, for each term, a
//! polynomial c(s) = c₀ + c₁·s + c₂·s² in s = jω: an acceleration is s²·X, a suspension travel
//! the body point minus the hub, a tyre force k_t(u − z_w) + c_t·s·(u − z_w).
//!
//! | channel | unit | sign |
//! |---|---|---|
//! | `seat_accel` | m/s² | the occupant's vertical acceleration, up positive |
//! | `body_accel` | m/s² | the body's vertical acceleration (at the centre of gravity), up positive |
//! | `floor_accel` | m/s² | the body's vertical acceleration at the seat base (the seat-mount centre), up positive: ISO 10326-1's floor signal |
//! | `point_accel.NAME` | m/s² | the body's vertical acceleration at the vehicle file's `[[point]]` NAME ([`crate::points`]), up positive |
//! | `suspension_travel[_xx]` | m | body point above the hub minus the hub: extension positive |
//! | `tyre_force[_xx]` | N | the dynamic tyre force k_t(z_r − z_w) (+ c_t ż), compression positive |
//!
//! | `damper_force[_xx]`, `bump_stop_force[_xx]`, `rebound_stop_force[_xx]`, `contact[_xx]` | N, N, N, 1 | time domain only: the laws of [`crate::laws`] ([`crate::Law::channel`]) |
//!
//! `_xx` is the corner of the full vehicle: `fl`, `rl`, `rr`, `fr`.

use crate::{C64, Matrix, SiUnit};

/// What a term of a channel acts on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Term {
    /// The DOF of this index.
    Dof(usize),
    /// The road input of this index.
    Road(usize),
}

/// What a channel measures.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Quantity {
    /// The occupant's vertical acceleration, m/s².
    SeatAccel,
    /// The body's vertical acceleration at the centre of gravity, m/s².
    BodyAccel,
    /// The body's vertical acceleration at the seat base (the seat-mount centre), m/s²: the
    /// floor signal of ISO 10326-1.
    FloorAccel,
    /// The body's vertical acceleration at a response point of the vehicle file
    /// ([`crate::points`]), m/s².
    PointAccel,
    /// Suspension travel of a corner, m.
    SuspensionTravel,
    /// Dynamic tyre force of a corner, N.
    TyreForce,
    /// A damper curve's tension (rebound +), N: time domain only ([`crate::laws`]).
    DamperForce,
    /// A bump stop's compressive force, N: time domain only.
    BumpStopForce,
    /// A rebound stop's force, N: time domain only.
    ReboundStopForce,
    /// The tyre's contact with the road, 1 in contact and 0 lifted: time domain only.
    Contact,
}

impl Quantity {
    /// Its unit: m/s² for the accelerations, m for travel, N for the forces, 1 for contact.
    pub const fn unit(self) -> SiUnit {
        match self {
            Quantity::SeatAccel
            | Quantity::BodyAccel
            | Quantity::FloorAccel
            | Quantity::PointAccel => SiUnit::MetrePerSecondSquared,
            Quantity::SuspensionTravel => SiUnit::Metre,
            Quantity::TyreForce
            | Quantity::DamperForce
            | Quantity::BumpStopForce
            | Quantity::ReboundStopForce => SiUnit::Newton,
            Quantity::Contact => SiUnit::One,
        }
    }

    /// The channel name's stem: `seat_accel`, `body_accel`, `suspension_travel`, `tyre_force`.
    pub fn name(self) -> &'static str {
        match self {
            Quantity::SeatAccel => "seat_accel",
            Quantity::BodyAccel => "body_accel",
            Quantity::FloorAccel => "floor_accel",
            Quantity::PointAccel => "point_accel",
            Quantity::SuspensionTravel => "suspension_travel",
            Quantity::TyreForce => "tyre_force",
            Quantity::DamperForce => "damper_force",
            Quantity::BumpStopForce => "bump_stop_force",
            Quantity::ReboundStopForce => "rebound_stop_force",
            Quantity::Contact => "contact",
        }
    }
}

/// An output channel (module docs).
#[derive(Debug, Clone, PartialEq)]
pub struct Channel {
    /// Its name, for example `tyre_force_fl`: the quantity's stem and `_` and the corner.
    pub name: String,
    /// What it measures.
    pub quantity: Quantity,
    /// The corner (`fl`, `rl`, `rr`, `fr`) of a per-corner channel of the full vehicle; `None`
    /// for the seat and body, and for the quarter car's one corner.
    pub corner: Option<&'static str>,
    /// Its unit, its quantity's ([`Quantity::unit`]).
    pub unit: SiUnit,
    /// The terms: what each acts on and its polynomial [c₀, c₁, c₂] in jω.
    pub terms: Vec<(Term, [f64; 3])>,
    /// The static value the dynamic one is compared with, where there is one: the static tyre
    /// load (N) of a tyre force.
    pub static_value: Option<f64>,
}

impl Channel {
    /// The channel's response at `omega` (rad/s) to the road inputs `u`, given the receptance
    /// `x` (DOFs × road inputs) of the system at that frequency.
    pub fn response(&self, omega: f64, x: &Matrix<C64>, u: &[C64]) -> C64 {
        let s = C64::new(0.0, omega);
        self.terms
            .iter()
            .map(|(t, c)| {
                let coeff = c[0] + s * c[1] + s * s * c[2];
                coeff
                    * match *t {
                        Term::Dof(i) => (0..u.len()).map(|w| x[(i, w)] * u[w]).sum::<C64>(),
                        Term::Road(w) => u[w],
                    }
            })
            .sum()
    }

    /// The channel's receptance to each road input alone (a unit displacement there), into `out`
    /// (one per input, at most `x.ncols()`), each term's polynomial evaluated once. Allocates
    /// nothing: it is evaluated per frequency and channel.
    pub fn per_inputs(&self, omega: f64, x: &Matrix<C64>, out: &mut [C64]) {
        let s = C64::new(0.0, omega);
        out.fill(C64::new(0.0, 0.0));
        for (t, c) in &self.terms {
            let coeff = c[0] + s * c[1] + s * s * c[2];
            match *t {
                Term::Dof(i) => {
                    for (w, o) in out.iter_mut().enumerate().take(x.ncols()) {
                        *o += coeff * x[(i, w)];
                    }
                }
                Term::Road(r) => {
                    if let Some(o) = out.get_mut(r) {
                        *o += coeff;
                    }
                }
            }
        }
    }
}

/// The name of `quantity` at `corner`.
pub(crate) fn name(quantity: Quantity, corner: Option<&str>) -> String {
    match corner {
        Some(c) => format!("{}_{c}", quantity.name()),
        None => quantity.name().into(),
    }
}

/// An acceleration channel of one DOF.
pub(crate) fn accel(quantity: Quantity, dof: usize) -> Channel {
    Channel {
        name: quantity.name().into(),
        quantity,
        corner: None,
        unit: quantity.unit(),
        terms: vec![(Term::Dof(dof), [0.0, 0.0, 1.0])],
        static_value: None,
    }
}

/// The vertical acceleration of a body point, `point` its coefficients over the DOFs.
pub(crate) fn point_accel(quantity: Quantity, point: &[(usize, f64)]) -> Channel {
    Channel {
        name: quantity.name().into(),
        quantity,
        corner: None,
        unit: quantity.unit(),
        terms: point.iter().map(|&(i, c)| (Term::Dof(i), [0.0, 0.0, c])).collect(),
        static_value: None,
    }
}

/// A travel channel: `top` (point coefficients over DOFs) minus the hub DOF.
pub(crate) fn travel(corner: Option<&'static str>, top: &[(usize, f64)], hub: usize) -> Channel {
    let mut terms: Vec<(Term, [f64; 3])> =
        top.iter().map(|&(i, c)| (Term::Dof(i), [c, 0.0, 0.0])).collect();
    terms.push((Term::Dof(hub), [-1.0, 0.0, 0.0]));
    let quantity = Quantity::SuspensionTravel;
    Channel {
        name: name(quantity, corner),
        quantity,
        corner,
        unit: quantity.unit(),
        terms,
        static_value: None,
    }
}

/// A dynamic tyre force channel, k_t(u − z_w) + c_t·s·(u − z_w), compression positive.
pub(crate) fn tyre_force(
    corner: Option<&'static str>,
    hub: usize,
    road: usize,
    k: f64,
    c: f64,
    load: f64,
) -> Channel {
    Channel {
        name: name(Quantity::TyreForce, corner),
        quantity: Quantity::TyreForce,
        corner,
        unit: Quantity::TyreForce.unit(),
        terms: vec![(Term::Road(road), [k, c, 0.0]), (Term::Dof(hub), [-k, -c, 0.0])],
        static_value: Some(load),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn per_inputs_is_the_response_to_each_unit_input() {
        // a tyre force (DOF and road terms, all three polynomial orders) and a travel channel
        let mut force = tyre_force(Some("fl"), 1, 0, 1.6e5, 300.0, 4000.0);
        assert_eq!(force.name, "tyre_force_fl");
        force.terms.push((Term::Dof(0), [0.0, 0.0, 2.0]));
        let chans = [force, travel(None, &[(0, 1.0), (2, -0.4)], 1)];
        let x = Matrix::from_fn(3, 4, |i, j| C64::new(1.0 + i as f64, 0.5 * j as f64 - 0.2));
        for c in &chans {
            for w in [0.0, 3.0, 70.0] {
                let mut all = [C64::new(9.0, 9.0); 4];
                c.per_inputs(w, &x, &mut all);
                for (k, v) in all.iter().enumerate() {
                    // reference: the general response to a unit displacement of input k alone
                    let mut u = [C64::new(0.0, 0.0); 4];
                    u[k] = C64::new(1.0, 0.0);
                    assert_eq!(*v, c.response(w, &x, &u), "{} input {k} at ω = {w}", c.name);
                }
            }
        }
    }
}
