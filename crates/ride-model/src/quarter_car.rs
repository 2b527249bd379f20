//! The 3-DOF quarter car with occupant (section 2.2.1 of the paper, Tables 1 and 2).

use crate::assembly::{Lin, MaxwellForm, ModelBuilder, System, Unit};
use crate::laws::{CornerLaws, DamperCurve, Law, Stop};
use crate::{Result, non_negative, positive};
use serde::{Deserialize, Serialize};

/// The tyre (`[tyre]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Tyre {
    /// Vertical stiffness k_t, N/m.
    pub stiffness: f64,
    /// Vertical damping c_t, N·s/m, in parallel with the stiffness. The paper has none: the
    /// default is 0.
    #[serde(default)]
    pub damping: f64,
    /// Where the tyre meets the road: `point` (default) or `footprint` ([`crate::contact`]).
    #[serde(default)]
    pub envelope: crate::Envelope,
    /// The footprint's length along the road, m, for `envelope = "footprint"`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub footprint_length: Option<f64>,
}

/// A mass table (`[wheel]`, `[body]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Mass {
    /// Mass, kg.
    pub mass: f64,
}

/// The suspension of a corner (`[suspension]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Suspension {
    /// Suspension spring stiffness k₁, N/m.
    pub stiffness: f64,
    /// Damper coefficient c, N·s/m; absent when a `damper` curve is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<f64>,
    /// Top-mount stiffness k_d in series with the damper, N/m. Absent: a Kelvin-Voigt corner
    /// (damper straight to the body).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub top_mount_stiffness: Option<f64>,
    /// A nonlinear damper curve (`[suspension.damper]`) in place of `damping`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damper: Option<DamperCurve>,
    /// A bump stop (`[suspension.bump_stop]`), time domain only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bump_stop: Option<Stop>,
    /// A rebound stop (`[suspension.rebound_stop]`), time domain only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_stop: Option<Stop>,
}

impl Suspension {
    /// A linear corner: stiffness k₁ (N/m), damping c (N·s/m), top mount k_d (N/m) if any.
    pub fn linear(stiffness: f64, damping: f64, top_mount_stiffness: Option<f64>) -> Self {
        Self {
            stiffness,
            damping: Some(damping),
            top_mount_stiffness,
            damper: None,
            bump_stop: None,
            rebound_stop: None,
        }
    }
}

/// The seat-occupant of the quarter car (`[seat]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Seat3 {
    /// Occupant and seat mass m_o, kg.
    pub mass: f64,
    /// Seat bounce stiffness k_s, N/m.
    pub stiffness: f64,
    /// Seat damping c_s, N·s/m.
    pub damping: f64,
}

/// Unchecked parameters of the quarter car with occupant, as read from a vehicle file.
///
/// | Key | Symbol | Unit | Range |
/// |---|---|---|---|
/// | `tyre.stiffness` | k_t | N/m | > 0 |
/// | `tyre.damping` | c_t | N·s/m | ≥ 0, default 0 (the paper's) |
/// | `wheel.mass` | m_u | kg | > 0 |
/// | `body.mass` | m_v | kg | > 0 |
/// | `suspension.stiffness` | k₁ | N/m | > 0 |
/// | `suspension.damping` | c | N·s/m | ≥ 0; or a `[suspension.damper]` curve |
/// | `[suspension.damper]` | F(v) | m/s, N | `velocity`, `force` ([`DamperCurve`]) |
/// | `[suspension.bump_stop]`, `[suspension.rebound_stop]` | | m, N | [`Stop`] |
/// | `suspension.top_mount_stiffness` | k_d | N/m | > 0; absent or `inf` for Kelvin-Voigt |
/// | `seat.mass` | m_o | kg | > 0 |
/// | `seat.stiffness` | k_s | N/m | > 0 |
/// | `seat.damping` | c_s | N·s/m | ≥ 0 |
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct QuarterCarParams {
    /// The tyre.
    pub tyre: Tyre,
    /// The wheel hub (unsprung mass).
    pub wheel: Mass,
    /// The vehicle body (sprung mass of the corner).
    pub body: Mass,
    /// The suspension.
    pub suspension: Suspension,
    /// The seat-occupant.
    pub seat: Seat3,
}

impl QuarterCarParams {
    /// Table 1 of the paper (Kelvin-Voigt corner, hub 32 kg) with damping `c`, N·s/m.
    pub fn table1(c: f64) -> Self {
        Self {
            tyre: Tyre {
                stiffness: 1.6e5,
                damping: 0.0,
                envelope: crate::Envelope::Point,
                footprint_length: None,
            },
            wheel: Mass { mass: 32.0 },
            body: Mass { mass: 225.0 },
            suspension: Suspension::linear(4.8e4, c, None),
            seat: Seat3 { mass: 20.0, stiffness: 2.84e4, damping: 200.0 },
        }
    }

    /// Table 2 of the paper (Maxwell corner, hub 45 kg, top mount 1.6e5 N/m) with damping `c`.
    pub fn table2(c: f64) -> Self {
        let mut p = Self::table1(c);
        p.wheel.mass = 45.0;
        p.suspension.top_mount_stiffness = Some(1.6e5);
        p
    }

    /// Validates every field.
    ///
    /// # Errors
    /// [`crate::ModelError::InvalidParameter`] naming the first key out of range.
    pub fn check(&self) -> Result<QuarterCar> {
        positive("tyre.stiffness", self.tyre.stiffness, "N/m")?;
        non_negative("tyre.damping", self.tyre.damping, "N·s/m")?;
        crate::contact::footprint("tyre", self.tyre.envelope, self.tyre.footprint_length)?;
        positive("wheel.mass", self.wheel.mass, "kg")?;
        positive("body.mass", self.body.mass, "kg")?;
        positive("suspension.stiffness", self.suspension.stiffness, "N/m")?;
        let s = &self.suspension;
        let laws = crate::laws::check_corner(
            "suspension",
            s.damping,
            s.damper.as_ref(),
            (s.bump_stop.as_ref(), s.rebound_stop.as_ref()),
        )?;
        if let Some(kd) = self.suspension.top_mount_stiffness.filter(|k| *k != f64::INFINITY) {
            // +inf is a rigid top mount: the Kelvin-Voigt corner
            positive("suspension.top_mount_stiffness", kd, "N/m (or inf for a rigid top mount)")?;
            // a Maxwell element with c = 0 carries no force at all: legal, nothing to check
        }
        positive("seat.mass", self.seat.mass, "kg")?;
        positive("seat.stiffness", self.seat.stiffness, "N/m")?;
        non_negative("seat.damping", self.seat.damping, "N·s/m")?;
        Ok(QuarterCar {
            params: self.clone(),
            laws,
            linearise_velocity: crate::laws::LINEARISE_VELOCITY,
        })
    }
}

/// A checked quarter car: every parameter is in range. DOFs in order: `wheel`, `body`, `seat`;
/// one road input, `road`.
#[derive(Debug, Clone, PartialEq)]
pub struct QuarterCar {
    params: QuarterCarParams,
    laws: CornerLaws,
    linearise_velocity: f64,
}

impl QuarterCar {
    /// The parameters it was checked from.
    pub fn params(&self) -> &QuarterCarParams {
        &self.params
    }

    /// The corner's checked nonlinear keys.
    pub fn corner_laws(&self) -> &CornerLaws {
        &self.laws
    }

    /// The model with its damper curve (if any) linearised at `v` (m/s) for the linear model
    /// ([`CornerLaws::damping`]).
    ///
    /// # Errors
    /// [`crate::ModelError::InvalidParameter`] (`linearise_velocity`) unless 0 < v ≤ 10 m/s.
    pub fn linearised_at(mut self, v: f64) -> Result<Self> {
        self.linearise_velocity = crate::laws::check_linearise_velocity(v)?;
        Ok(self)
    }

    /// The model with the damper curve's equivalent damping set to `c` (N·s/m) in place of its
    /// secant, for a statistical linearisation; no effect without a curve.
    pub fn with_equivalent_damping(mut self, c: f64) -> Self {
        self.laws.equivalent = Some(c);
        self
    }

    /// The velocity its damper curve is linearised at, m/s.
    pub fn linearise_velocity(&self) -> f64 {
        self.linearise_velocity
    }

    /// The linear model's damping c, N·s/m: `suspension.damping`, or the curve's secant at
    /// the linearisation velocity.
    pub fn damping(&self) -> f64 {
        self.laws.damping(self.params.suspension.damping, self.linearise_velocity)
    }

    /// The nonlinear laws of the time domain over `sys` (this model in
    /// [`MaxwellForm::Explicit`]): the damper curve, the stops and, unless `linear_tyre`, the
    /// unilateral tyre, whose static load is the corner's weight.
    ///
    /// # Errors
    /// [`crate::ModelError::InvalidElement`] if `sys` lacks an element the laws act along.
    pub fn laws(&self, sys: &System, linear_tyre: bool) -> Result<Vec<Law>> {
        let p = &self.params;
        let load = (p.wheel.mass + p.body.mass + p.seat.mass) * crate::GRAVITY;
        let tyre = (!linear_tyre).then_some((load, p.tyre.stiffness, p.tyre.damping));
        let names = crate::laws::ElementNames {
            corner: None,
            maxwell: "damper",
            damper: "damper",
            spring: "suspension",
            tyre: "tyre",
        };
        crate::laws::corner(sys, &names, &self.laws, self.damping(), tyre)
    }

    /// The element list of the model.
    pub fn builder(&self) -> ModelBuilder {
        let p = &self.params;
        let mut b = ModelBuilder::new();
        let wheel = Lin::dof(b.dof("wheel", Unit::Metre, p.wheel.mass));
        let body = Lin::dof(b.dof("body", Unit::Metre, p.body.mass));
        let seat = Lin::dof(b.dof("seat", Unit::Metre, p.seat.mass));
        let road = b.road_input("road");
        b.spring("tyre", p.tyre.stiffness, wheel.clone(), road.clone());
        if p.tyre.damping > 0.0 {
            b.damper("tyre", p.tyre.damping, wheel.clone(), road);
        }
        b.spring("suspension", p.suspension.stiffness, body.clone(), wheel.clone());
        let (c, kd) = (self.damping(), p.suspension.top_mount_stiffness);
        b.corner_damper("damper", "damper", c, kd, body.clone(), wheel);
        b.spring("seat", p.seat.stiffness, seat.clone(), body.clone());
        b.damper("seat", p.seat.damping, seat, body);
        b
    }

    /// The output channels (`crate::channels`): `seat_accel`, `body_accel`, `floor_accel` (the
    /// body's, at the seat base), `suspension_travel` (body minus wheel) and `tyre_force`, whose static value is the whole
    /// corner's weight (m_w + m_b + m_s)·g.
    pub fn channels(&self) -> Vec<crate::Channel> {
        use crate::channels::{Quantity, accel, point_accel, travel, tyre_force};
        let p = &self.params;
        // DOF order of `builder`: wheel 0, body 1, seat 2; one road input
        let load = (p.wheel.mass + p.body.mass + p.seat.mass) * crate::GRAVITY;
        vec![
            accel(Quantity::SeatAccel, 2),
            accel(Quantity::BodyAccel, 1),
            // the seat stands on the one body: its base moves with it
            point_accel(Quantity::FloorAccel, &[(1, 1.0)]),
            travel(None, &[(1, 1.0)], 0),
            tyre_force(None, 0, 0, p.tyre.stiffness, p.tyre.damping, load),
        ]
    }

    /// Assembles M, C, K (and the Maxwell terms) in the given form.
    ///
    /// # Errors
    /// None for a checked quarter car; [`ModelBuilder::assemble`]'s validation is kept as a guard.
    pub fn assemble(&self, form: MaxwellForm) -> Result<System> {
        self.builder().assemble(form)
    }
}
