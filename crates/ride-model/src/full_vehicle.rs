//! The 10-DOF full vehicle with a 3-DOF seat-occupant (section 2.2.2 and appendix of the paper,
//! Table 4).
//!
//! Coordinates are ISO 8855: x forward, y left, z up, origin at the body's centre of gravity.
//! Positive body pitch θ lowers the nose, positive roll φ lifts the left side; the same holds for
//! the occupant's pitch α and roll β. The paper's appendix uses the opposite sign for both angles
//! and a right-positive lateral axis; `docs/model.md` gives the conversion.

use crate::assembly::{Lin, MaxwellForm, ModelBuilder, RigidBody, System, Unit};
use crate::corners::CORNERS;
use crate::laws::{CornerLaws, DamperCurve, Law, Stop};
use crate::{ModelError, Result, finite, non_negative, positive};
use serde::{Deserialize, Serialize};

/// The sprung body (`[body]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SprungBody {
    /// Body mass m_v, kg.
    pub mass: f64,
    /// Pitch moment of inertia about the CG, I_p, kg·m².
    pub pitch_inertia: f64,
    /// Roll moment of inertia about the CG, I_r, kg·m².
    pub roll_inertia: f64,
}

/// Wheel positions relative to the centre of gravity (`[geometry]`), all m and > 0.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Geometry {
    /// Longitudinal distance from the CG forward to the front axle, l₁, m.
    pub cg_to_front_axle: f64,
    /// Longitudinal distance from the CG back to the rear axle, l₂, m.
    pub cg_to_rear_axle: f64,
    /// Lateral distance from the CG to the left wheels, b₂ in the appendix, m.
    pub cg_to_left_wheels: f64,
    /// Lateral distance from the CG to the right wheels, b₁ in the appendix, m.
    pub cg_to_right_wheels: f64,
}

impl Geometry {
    /// The wheelbase l₁ + l₂, m.
    pub fn wheelbase(&self) -> f64 {
        self.cg_to_front_axle + self.cg_to_rear_axle
    }

    /// The track b₁ + b₂, m.
    pub fn track(&self) -> f64 {
        self.cg_to_left_wheels + self.cg_to_right_wheels
    }

    /// The left and right wheels' distances from the centre of gravity, (b₂, b₁), m.
    pub fn track_offsets(&self) -> (f64, f64) {
        (self.cg_to_left_wheels, self.cg_to_right_wheels)
    }
}

/// One axle's corners (`[front]`, `[rear]`); both wheels of an axle are alike.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axle {
    /// Tyre vertical stiffness k_t, N/m.
    pub tyre_stiffness: f64,
    /// Wheel hub (unsprung) mass m_u, kg.
    pub hub_mass: f64,
    /// Suspension spring stiffness k_sus, N/m.
    pub spring_stiffness: f64,
    /// Damper coefficient c, N·s/m; absent when a `damper` curve is given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damping: Option<f64>,
    /// Top-mount stiffness k_d in series with the damper, N/m; absent or `inf`: a Kelvin-Voigt
    /// corner (so that the paper's comparison can be a study variant).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub top_mount_stiffness: Option<f64>,
    /// Tyre vertical damping c_t in parallel with the tyre stiffness, N·s/m. The paper has none:
    /// the default is 0.
    #[serde(default)]
    pub tyre_damping: f64,
    /// A nonlinear damper curve (`[front.damper]`) in place of `damping`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub damper: Option<DamperCurve>,
    /// A bump stop (`[front.bump_stop]`), time domain only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub bump_stop: Option<Stop>,
    /// A rebound stop (`[front.rebound_stop]`), time domain only.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rebound_stop: Option<Stop>,
}

/// How the roll bar reacts.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RollBarKind {
    /// The paper's appendix: a spring `k_roll/t²` between the two hubs of the axle
    /// (t = track). The default.
    #[default]
    HubToHub,
    /// The usual anti-roll bar, reacting on the body: its torque follows the difference of the
    /// left and right suspension deflections, spring `k_roll/t²` on
    /// `(body_L − hub_L) − (body_R − hub_R)`.
    Body,
}

/// Which axle carries the roll bar.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum AxleId {
    /// Front axle.
    Front,
    /// Rear axle (the paper's appendix: wheels 2 and 3).
    #[default]
    Rear,
}

/// Which length b the appendix's roll-bar spring k_roll/b² divides by (`docs/model.md`, reading
/// R6): the paper does not say.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum RollBarLever {
    /// The track b₁ + b₂ (the default): k_roll/b² turns a roll stiffness into the spring between
    /// two hubs one track apart.
    #[default]
    Track,
    /// The wheelbase l₁ + l₂, the other reading of the appendix's b.
    Wheelbase,
}

/// The roll bar (`[roll_bar]`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct RollBar {
    /// Roll stiffness k_roll, N·m/rad (0 for none).
    pub stiffness: f64,
    /// `hub_to_hub` (default, the paper's) or `body`.
    #[serde(default)]
    pub kind: RollBarKind,
    /// `rear` (default, the paper's) or `front`.
    #[serde(default)]
    pub axle: AxleId,
    /// `track` (default) or `wheelbase`: the b of k_roll/b².
    #[serde(default)]
    pub lever: RollBarLever,
}

/// The seat-occupant (`[seat]`): a rigid body with bounce z, pitch α and roll β on four mounts
/// at (x ± r_p, y ± r_r), plus rotational pitch and roll elements to the body.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Seat {
    /// Occupant and seat mass m_o, kg.
    pub mass: f64,
    /// Occupant and seat pitch inertia I_op, kg·m².
    pub pitch_inertia: f64,
    /// Occupant and seat roll inertia I_or, kg·m².
    pub roll_inertia: f64,
    /// Longitudinal position of the seat centre from the CG, l_s1 (forward positive), m.
    pub x: f64,
    /// Lateral position of the seat centre from the CG (left positive, ISO 8855), m. The paper's
    /// l_s2 = 0.6 m on the right-hand side is `y = -0.6`.
    pub y: f64,
    /// Half the longitudinal spacing of the mounts, r_p, m.
    pub mount_half_spacing_x: f64,
    /// Half the lateral spacing of the mounts, r_r, m.
    pub mount_half_spacing_y: f64,
    /// Vertical stiffness of each of the four mounts, k_fs, N/m.
    pub mount_stiffness: f64,
    /// Vertical damping of each of the four mounts, c_fs, N·s/m.
    pub mount_damping: f64,
    /// Rotational pitch stiffness between occupant and body, k_isp, N·m/rad.
    pub pitch_stiffness: f64,
    /// Rotational pitch damping, c_isp, N·m·s/rad.
    pub pitch_damping: f64,
    /// Rotational roll stiffness, k_tsr, N·m/rad.
    pub roll_stiffness: f64,
    /// Rotational roll damping, c_tsr, N·m·s/rad.
    pub roll_damping: f64,
}

/// Unchecked parameters of the full vehicle with seat-occupant. Keys and units are documented
/// on each field and in `docs/model.md`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct FullVehicleParams {
    /// The sprung body.
    pub body: SprungBody,
    /// Wheel positions.
    pub geometry: Geometry,
    /// Front corners.
    pub front: Axle,
    /// Rear corners.
    pub rear: Axle,
    /// The roll bar.
    pub roll_bar: RollBar,
    /// The seat-occupant.
    pub seat: Seat,
    /// Response points (`[[point]]`): where else the body's vertical acceleration is reported.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub point: Vec<crate::points::ResponsePoint>,
    /// How all four tyres meet the road (`[tyre]`).
    #[serde(default)]
    pub tyre: crate::TyreContact,
}

impl FullVehicleParams {
    /// Table 4 of the paper, with the seat mount half-spacings `r_p`, `r_r` (m), which the paper
    /// does not give. Seat values are per mount (docs/model.md reading R7); the seat sits on the right.
    pub fn table4(r_p: f64, r_r: f64) -> Self {
        let axle = |k_s: f64, c: f64, m: f64| Axle {
            tyre_stiffness: 1.6e5,
            hub_mass: m,
            spring_stiffness: k_s,
            damping: Some(c),
            top_mount_stiffness: Some(1e5),
            tyre_damping: 0.0,
            damper: None,
            bump_stop: None,
            rebound_stop: None,
        };
        Self {
            body: SprungBody { mass: 940.0, pitch_inertia: 1000.0, roll_inertia: 500.0 },
            geometry: Geometry {
                cg_to_front_axle: 0.89,
                cg_to_rear_axle: 1.57,
                cg_to_left_wheels: 1.1,
                cg_to_right_wheels: 1.1,
            },
            front: axle(28000.0, 4000.0, 42.0),
            rear: axle(20000.0, 2000.0, 35.0),
            roll_bar: RollBar {
                stiffness: 1e5,
                kind: RollBarKind::HubToHub,
                axle: AxleId::Rear,
                lever: RollBarLever::Track,
            },
            seat: Seat {
                mass: 80.0,
                pitch_inertia: 8.0,
                roll_inertia: 10.0,
                x: 0.4,
                y: -0.6,
                mount_half_spacing_x: r_p,
                mount_half_spacing_y: r_r,
                mount_stiffness: 5e4,
                mount_damping: 300.0,
                pitch_stiffness: 5e3,
                pitch_damping: 150.0,
                roll_stiffness: 0.1e3,
                roll_damping: 125.0,
            },
            point: vec![],
            tyre: crate::TyreContact::default(),
        }
    }

    /// Validates every field.
    ///
    /// # Errors
    /// [`crate::ModelError::InvalidParameter`] naming the first key out of range.
    pub fn check(&self) -> Result<FullVehicle> {
        let b = &self.body;
        positive("body.mass", b.mass, "kg")?;
        positive("body.pitch_inertia", b.pitch_inertia, "kg·m²")?;
        positive("body.roll_inertia", b.roll_inertia, "kg·m²")?;
        let g = &self.geometry;
        positive("geometry.cg_to_front_axle", g.cg_to_front_axle, "m")?;
        positive("geometry.cg_to_rear_axle", g.cg_to_rear_axle, "m")?;
        positive("geometry.cg_to_left_wheels", g.cg_to_left_wheels, "m")?;
        positive("geometry.cg_to_right_wheels", g.cg_to_right_wheels, "m")?;
        crate::contact::footprint("tyre", self.tyre.envelope, self.tyre.footprint_length)?;
        let mut laws = [CornerLaws::default(), CornerLaws::default()];
        for ((name, a), l) in
            [("front", &self.front), ("rear", &self.rear)].into_iter().zip(&mut laws)
        {
            positive(&format!("{name}.tyre_stiffness"), a.tyre_stiffness, "N/m")?;
            positive(&format!("{name}.hub_mass"), a.hub_mass, "kg")?;
            positive(&format!("{name}.spring_stiffness"), a.spring_stiffness, "N/m")?;
            let stops = (a.bump_stop.as_ref(), a.rebound_stop.as_ref());
            *l = crate::laws::check_corner(name, a.damping, a.damper.as_ref(), stops)?;
            non_negative(&format!("{name}.tyre_damping"), a.tyre_damping, "N·s/m")?;
            if let Some(kd) = a.top_mount_stiffness.filter(|k| *k != f64::INFINITY) {
                // +inf is a rigid top mount: the Kelvin-Voigt corner
                positive(
                    &format!("{name}.top_mount_stiffness"),
                    kd,
                    "N/m (or inf for a rigid top mount)",
                )?;
            }
        }
        non_negative("roll_bar.stiffness", self.roll_bar.stiffness, "N·m/rad")?;
        self.check_seat()?;
        crate::points::check(&self.point)?;
        let mut car = FullVehicle {
            params: self.clone(),
            laws,
            linearise_velocity: crate::laws::LINEARISE_VELOCITY,
            static_loads: [0.0; 4],
        };
        car.static_loads = car.solve_static_loads()?;
        check_static_loads(&car, &self.geometry)?;
        Ok(car)
    }

    /// The seat's fields, and its mounts inside the body's footprint.
    fn check_seat(&self) -> Result<()> {
        let s = &self.seat;
        positive("seat.mass", s.mass, "kg")?;
        positive("seat.pitch_inertia", s.pitch_inertia, "kg·m²")?;
        positive("seat.roll_inertia", s.roll_inertia, "kg·m²")?;
        finite("seat.x", s.x, "m")?;
        finite("seat.y", s.y, "m")?;
        positive("seat.mount_half_spacing_x", s.mount_half_spacing_x, "m")?;
        positive("seat.mount_half_spacing_y", s.mount_half_spacing_y, "m")?;
        // the seat's mounts stand on the body: inside the wheels' footprint (ISO 8855: x
        // forward, y left; the front axle at +l_1, the rear at −l_2, the left wheels at +b_2)
        let g = &self.geometry;
        let (x_lo, x_hi) = (-g.cg_to_rear_axle, g.cg_to_front_axle);
        let (y_lo, y_hi) = (-g.cg_to_right_wheels, g.cg_to_left_wheels);
        for (key, centre, half, lo, hi) in [
            ("seat.x", s.x, s.mount_half_spacing_x, x_lo, x_hi),
            ("seat.y", s.y, s.mount_half_spacing_y, y_lo, y_hi),
        ] {
            if centre - half < lo || centre + half > hi {
                return Err(ModelError::InvalidParameter {
                    key: key.into(),
                    value: centre,
                    expected: format!(
                        "the seat's mounts ({key} ± {half} m) inside the body's footprint between \
                         the wheels, {lo} m to {hi} m"
                    ),
                });
            }
        }
        positive("seat.mount_stiffness", s.mount_stiffness, "N/m")?;
        non_negative("seat.mount_damping", s.mount_damping, "N·s/m")?;
        non_negative("seat.pitch_stiffness", s.pitch_stiffness, "N·m/rad")?;
        non_negative("seat.pitch_damping", s.pitch_damping, "N·m·s/rad")?;
        non_negative("seat.roll_stiffness", s.roll_stiffness, "N·m/rad")?;
        non_negative("seat.roll_damping", s.roll_damping, "N·m·s/rad")?;
        Ok(())
    }
}

/// A checked full vehicle. DOFs in model order: `seat_bounce`, `seat_pitch`, `seat_roll`,
/// `body_heave`, `body_pitch`, `body_roll`, `wheel_fl`, `wheel_rl`, `wheel_rr`, `wheel_fr` (as
/// [`FullVehicle::builder`] declares them; [`System::dofs`] names them); road inputs `road_fl`,
/// `road_rl`, `road_rr`, `road_fr` (eq. 10's wheel order: 1 front-left, 2 rear-left,
/// 3 rear-right, 4 front-right).
#[derive(Debug, Clone, PartialEq)]
pub struct FullVehicle {
    params: FullVehicleParams,
    /// Front, rear.
    laws: [CornerLaws; 2],
    linearise_velocity: f64,
    /// The static tyre loads, N, solved once when checked: they depend on the masses, the
    /// stiffnesses and the geometry, which a checked model never changes, and not on the
    /// damping, which [`FullVehicle::linearised_at`] may.
    static_loads: [f64; 4],
}

/// A car rests on every wheel: the static load at each is finite and > 0 N.
fn check_static_loads(car: &FullVehicle, g: &Geometry) -> Result<()> {
    // a car rests on every wheel: a corner with no weight gives negative load ratios and
    // a tyre that can never touch the road
    for ((name, ..), load) in corners(g).iter().zip(car.static_tyre_loads()?) {
        if !(load.is_finite() && load > 0.0) {
            return Err(ModelError::InvalidParameter {
                key: format!("the static wheel load at {name}"),
                value: load,
                expected: "> 0 N: the car must rest on every wheel (the geometry, masses, \
                   springs and roll bar put no weight on this one)"
                    .into(),
            });
        }
    }
    Ok(())
}

/// The corners in input order: name, longitudinal and lateral position (m, ISO 8855) and
/// axle (0 front, 1 rear).
fn corners(g: &Geometry) -> [(&'static str, f64, f64, usize); 4] {
    let (a, b) = (g.cg_to_front_axle, g.cg_to_rear_axle);
    crate::corners::positions(a, b, g.cg_to_left_wheels, g.cg_to_right_wheels)
}

impl FullVehicle {
    /// The parameters it was checked from.
    pub fn params(&self) -> &FullVehicleParams {
        &self.params
    }

    /// The checked nonlinear keys of the front and rear corners.
    pub fn corner_laws(&self) -> &[CornerLaws; 2] {
        &self.laws
    }

    /// The model with its damper curves (if any) linearised at `v` (m/s) for the linear model
    /// ([`CornerLaws::damping`]).
    ///
    /// # Errors
    /// [`crate::ModelError::InvalidParameter`] (`linearise_velocity`) unless 0 < v ≤ 10 m/s.
    pub fn linearised_at(mut self, v: f64) -> Result<Self> {
        self.linearise_velocity = crate::laws::check_linearise_velocity(v)?;
        Ok(self)
    }

    /// The model with axle `axle`'s (0 front, 1 rear) damper curve's equivalent damping set to
    /// `c` (N·s/m) in place of its secant, for a statistical linearisation; no effect without a
    /// curve.
    pub fn with_equivalent_damping(mut self, axle: usize, c: f64) -> Self {
        self.laws[axle].equivalent = Some(c);
        self
    }

    /// The velocity its damper curves are linearised at, m/s.
    pub fn linearise_velocity(&self) -> f64 {
        self.linearise_velocity
    }

    /// The linear model's damping of axle 0 (front) or 1 (rear), N·s/m: `damping`, or the
    /// curve's secant at the linearisation velocity.
    pub fn damping(&self, axle: usize) -> f64 {
        let a = if axle == 0 { &self.params.front } else { &self.params.rear };
        self.laws[axle].damping(a.damping, self.linearise_velocity)
    }

    /// The nonlinear laws of the time domain over `sys` (this model in
    /// [`MaxwellForm::Explicit`]), corner by corner in input order: damper curves, stops and,
    /// unless `linear_tyre`, the unilateral tyres with their static loads.
    ///
    /// # Errors
    /// As [`FullVehicle::static_tyre_loads`]; [`crate::ModelError::InvalidElement`] if `sys`
    /// lacks an element the laws act along.
    pub fn laws(&self, sys: &System, linear_tyre: bool) -> Result<Vec<Law>> {
        let loads = self.static_tyre_loads()?;
        let mut out = vec![];
        for (w, (name, _, _, axle)) in corners(&self.params.geometry).into_iter().enumerate() {
            let a = if axle == 0 { &self.params.front } else { &self.params.rear };
            let names = crate::laws::ElementNames {
                corner: Some(name),
                maxwell: name,
                damper: &format!("damper_{name}"),
                spring: &format!("spring_{name}"),
                tyre: &format!("tyre_{name}"),
            };
            let tyre = (!linear_tyre).then_some((loads[w], a.tyre_stiffness, a.tyre_damping));
            out.extend(crate::laws::corner(
                sys,
                &names,
                &self.laws[axle],
                self.damping(axle),
                tyre,
            )?);
        }
        Ok(out)
    }

    /// The element list of the model.
    pub fn builder(&self) -> ModelBuilder {
        let p = &self.params;
        let s = &p.seat;
        let g = &p.geometry;
        let mut b = ModelBuilder::new();
        let seat = b.rigid_body(
            ("seat_bounce", s.mass),
            Some(("seat_pitch", s.pitch_inertia)),
            Some(("seat_roll", s.roll_inertia)),
            (s.x, s.y),
        );
        let body = b.rigid_body(
            ("body_heave", p.body.mass),
            Some(("body_pitch", p.body.pitch_inertia)),
            Some(("body_roll", p.body.roll_inertia)),
            (0.0, 0.0),
        );
        let axles = [&p.front, &p.rear];
        let mut hubs = Vec::new();
        for (name, x, y, axle) in corners(g) {
            let hub = Lin::dof(b.dof(&format!("wheel_{name}"), Unit::Metre, axles[axle].hub_mass));
            hubs.push((hub, body.point(x, y)));
        }
        for (i, (name, x, y, ax)) in corners(g).into_iter().enumerate() {
            let axle = axles[ax];
            let road = b.road_input(&format!("road_{name}"));
            let (hub, top) = (hubs[i].0.clone(), body.point(x, y));
            b.spring(&format!("tyre_{name}"), axle.tyre_stiffness, hub.clone(), road.clone());
            if axle.tyre_damping > 0.0 {
                b.damper(&format!("tyre_{name}"), axle.tyre_damping, hub.clone(), road);
            }
            b.spring(&format!("spring_{name}"), axle.spring_stiffness, top.clone(), hub.clone());
            let kv = format!("damper_{name}");
            b.corner_damper(name, &kv, self.damping(ax), axle.top_mount_stiffness, top, hub);
        }
        // roll bar on the chosen axle: left corner index, right corner index
        let (left, right) = match p.roll_bar.axle {
            crate::full_vehicle::AxleId::Front => (0, 3),
            crate::full_vehicle::AxleId::Rear => (1, 2),
        };
        let lever = match p.roll_bar.lever {
            RollBarLever::Track => g.track(),
            RollBarLever::Wheelbase => g.wheelbase(),
        };
        let k_bar = p.roll_bar.stiffness / (lever * lever);
        let (hl, tl) = hubs[left].clone();
        let (hr, tr) = hubs[right].clone();
        match p.roll_bar.kind {
            RollBarKind::HubToHub => b.spring("roll_bar", k_bar, hr, hl),
            RollBarKind::Body => b.spring("roll_bar", k_bar, (tl - hl) - (tr - hr), Lin::ground()),
        }
        seat_mounts(&mut b, &seat, &body, s);
        b
    }

    /// The static tyre loads (N, compression positive) at FL, RL, RR, FR under gravity
    /// ([`crate::GRAVITY`] on every mass), from the static equilibrium K·x = f of the whole
    /// model: the roll bar and the seat's position share the weight out as they would on scales.
    /// Maxwell corners carry no static load (a damper in series), their springs do. They are
    /// solved once, by [`FullVehicleParams::check`].
    ///
    /// # Errors
    /// None: a singular static stiffness is refused by [`FullVehicleParams::check`]
    /// ([`crate::ModelError::Linear`]), so a checked model always has its loads.
    pub fn static_tyre_loads(&self) -> Result<[f64; 4]> {
        Ok(self.static_loads)
    }

    /// [`FullVehicle::static_tyre_loads`] from the static equilibrium.
    fn solve_static_loads(&self) -> Result<[f64; 4]> {
        let x = self.assemble(MaxwellForm::Condensed)?.static_displacement()?;
        let p = &self.params;
        let kt = [
            p.front.tyre_stiffness,
            p.rear.tyre_stiffness,
            p.rear.tyre_stiffness,
            p.front.tyre_stiffness,
        ];
        // DOF order of `builder`: wheels 6..10 in FL, RL, RR, FR
        Ok(std::array::from_fn(|w| -kt[w] * x[6 + w]))
    }

    /// The output channels (`crate::channels`): `seat_accel` (the occupant's vertical
    /// acceleration), `body_accel` (body heave at the centre of gravity), `floor_accel` (the
    /// body's vertical acceleration at the seat-mount centre (x, y)), `point_accel.NAME` for each
    /// response point ([`crate::points`]), and per corner
    /// `suspension_travel_xx` (the body point above the hub minus the hub) and `tyre_force_xx`
    /// (with its static load), for xx in fl, rl, rr, fr.
    ///
    /// # Errors
    /// As [`FullVehicle::static_tyre_loads`].
    pub fn channels(&self) -> Result<Vec<crate::Channel>> {
        use crate::channels::{Quantity, accel, point_accel, travel, tyre_force};
        let p = &self.params;
        let g = &p.geometry;
        let loads = self.static_tyre_loads()?;
        // DOF order of `builder`: seat 0–2, body heave 3, pitch 4, roll 5, wheels 6–9
        let axles = [&p.front, &p.rear];
        let corners = corners(g).map(|(name, x, y, axle)| (name, x, y, axles[axle]));
        // ISO 8855: the body point at (x, y) moves by heave − x·pitch + y·roll
        let (sx, sy) = (p.seat.x, p.seat.y);
        let floor = point_accel(Quantity::FloorAccel, &[(3, 1.0), (4, -sx), (5, sy)]);
        let mut out = vec![accel(Quantity::SeatAccel, 0), accel(Quantity::BodyAccel, 3), floor];
        out.extend(crate::points::channels(&p.point, 3));
        for (w, (name, x, y, _)) in corners.iter().enumerate() {
            out.push(travel(Some(name), &[(3, 1.0), (4, -x), (5, *y)], 6 + w));
        }
        for (w, (name, _, _, axle)) in corners.iter().enumerate() {
            out.push(tyre_force(
                Some(name),
                6 + w,
                w,
                axle.tyre_stiffness,
                axle.tyre_damping,
                loads[w],
            ));
        }
        Ok(out)
    }

    /// Assembles M, C, K (and the Maxwell terms) in the given form.
    ///
    /// # Errors
    /// None for a checked vehicle; [`ModelBuilder::assemble`]'s validation is kept as a guard.
    pub fn assemble(&self, form: MaxwellForm) -> Result<System> {
        self.builder().assemble(form)
    }
}

/// Four vertical mounts at (x ± r_p, y ± r_r) plus the rotational pitch and roll elements.
fn seat_mounts(b: &mut ModelBuilder, seat: &RigidBody, body: &RigidBody, s: &Seat) {
    let (rp, rr) = (s.mount_half_spacing_x, s.mount_half_spacing_y);
    for (name, front, left) in CORNERS {
        let (dx, dy) = (if front { rp } else { -rp }, if left { rr } else { -rr });
        let (x, y) = (s.x + dx, s.y + dy);
        b.spring(
            &format!("seat_mount_{name}"),
            s.mount_stiffness,
            seat.point(x, y),
            body.point(x, y),
        );
        b.damper(
            &format!("seat_mount_{name}"),
            s.mount_damping,
            seat.point(x, y),
            body.point(x, y),
        );
    }
    // the rotational elements act on the relative angles; both bodies pitch and roll
    if let (Some(sp), Some(bp)) = (seat.pitch, body.pitch) {
        b.spring("seat_pitch", s.pitch_stiffness, Lin::dof(sp), Lin::dof(bp));
        b.damper("seat_pitch", s.pitch_damping, Lin::dof(sp), Lin::dof(bp));
    }
    if let (Some(sr), Some(br)) = (seat.roll, body.roll) {
        b.spring("seat_roll", s.roll_stiffness, Lin::dof(sr), Lin::dof(br));
        b.damper("seat_roll", s.roll_damping, Lin::dof(sr), Lin::dof(br));
    }
}
