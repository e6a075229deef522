//! The virtual mass–spring–damper that turns the target into a safe flange trajectory
//! (the paper's eqs. 13–21), and its potential fields.
//!
//! The flange position follows a virtual point mass `x` (base frame):
//!
//! `m·ẍ = F − B·ẋ − K·(x − x₀)` (eq. 13), `F = F_m + F_r + F_t + F_c + F_h`
//!
//! - `F_m = −K_m(x − x_t) − B_m(ẋ − ẋ_t)` (eqs. 16–17) attracts the mass to the target `x_t`. The
//!   paper damps the absolute velocity, `−B_m·ẋ`, which makes the mass lag a target moving at `v`
//!   by `v·B_m/K_m`; damping the velocity *relative to the target* (feed-forward of `ẋ_t`) removes
//!   that lag and is on by default (`target_feedforward`).
//! - `F_r` (eq. 18) pushes away from the elbow singularity (q3 = 0 on the TX90) and, added here,
//!   the wrist singularity (q5 = 0).
//! - `F_t` (eq. 19) lifts the arm off the table, `F_c` (eq. 20) keeps it off its own base column
//!   and its own links, `F_h` (eq. 21) away from people and static obstacles.
//! - Eq. 13's own spring `−K·(x − x₀)` pulls towards the base origin `x₀`. With eq. 16 already a
//!   spring towards the target, a second spring only biases the mass towards the base, so
//!   `K = 0` by default.
//!
//! **The repulsive potentials.** Each field has a margin `δ` (a distance, or |q3|, |q5|), a
//! threshold `δ₀`, a gain `k` (N) and a steepness `α` (1/unit of δ), and its magnitude is
//!
//! `|F| = k·(e^{α(δ₀ − δ)} − 1)` for `δ < δ₀`, 0 otherwise.
//!
//! The paper prints the singularity potential as `P_r = e^{α_r·Δq} − 1`, which grows *away* from
//! the singularity, the wrong way, and is inconsistent with its eqs. 19–21. The form above is zero
//! at and beyond the threshold, continuous there, and grows without bound as the margin shrinks,
//! which is what eqs. 19–21 do; it is used for every field, and [`barrier`] is its one
//! implementation.
//!
//! **Directions** (unit vectors in the base frame, each the direction in which moving the mass
//! increases the margin): the table normal; radially outwards from the base axis in the xy-plane;
//! the obstacle's surface normal at the closest pair (from [`crate::distance`]); for the elbow,
//! from the flange towards the shoulder (a bent elbow is a shorter arm: pulling the flange in is
//! what the IK answers with more |q3|); for the wrist, the flange motion that joint 5 alone makes
//! when |q5| grows (`sign(q5)·J_v[:, 4]`).
//!
//! Integration is semi-implicit: the linear spring and dampers are integrated implicitly (stable
//! for any gains and tick), the potential-field forces explicitly; every force is saturated at
//! `max_force_n` (each field and their sum) so that a penetration cannot produce an unbounded
//! step, and the attraction at the smaller `max_attraction_n`, so that a field near its threshold
//! always overpowers the pull of a target however far away it is.

use crate::distance::{ObstacleKind, PairDistance, PairOther};
use crate::so3;
use nalgebra::{UnitQuaternion, Vector3};
use thiserror::Error;

/// A gain, threshold or mass out of range.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ImpedanceError {
    /// A configuration value is invalid; the key is the config path.
    #[error("impedance config `{key}` = {value} is invalid: expected {expected}")]
    BadConfig {
        /// Config key, e.g. `table.gain_n`.
        key: &'static str,
        /// The value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// A state or input holds NaN or infinity.
    #[error("impedance input `{0}` is not finite")]
    NonFinite(&'static str),
    /// The time step is not positive and finite.
    #[error("dt = {0} s must be positive and finite")]
    BadTimeStep(f64),
}

/// One exponential potential field: `|F| = gain·(e^{α(threshold − margin)} − 1)` inside the
/// threshold (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Barrier {
    /// Margin below which the field acts (m or rad, as the margin).
    pub threshold: f64,
    /// Gain k (N).
    pub gain_n: f64,
    /// Steepness α (1 per unit of the margin).
    pub alpha: f64,
}

impl Barrier {
    /// The force magnitude at `margin` (N): 0 at and beyond the threshold.
    pub fn magnitude(&self, margin: f64) -> f64 {
        barrier(margin, self.threshold, self.gain_n, self.alpha)
    }

    fn validate(
        &self,
        threshold: &'static str,
        gain: &'static str,
        alpha: &'static str,
    ) -> Result<(), ImpedanceError> {
        check(
            threshold,
            self.threshold,
            |v| v > 0.0,
            "a positive finite threshold",
        )?;
        check(gain, self.gain_n, |v| v >= 0.0, "a finite gain >= 0")?;
        check(
            alpha,
            self.alpha,
            |v| v > 0.0,
            "a positive finite steepness",
        )
    }
}

/// The exponential barrier `gain·(e^{α(threshold − margin)} − 1)` for `margin < threshold`, else 0.
pub fn barrier(margin: f64, threshold: f64, gain: f64, alpha: f64) -> f64 {
    if margin < threshold {
        gain * (alpha * (threshold - margin)).exp_m1()
    } else {
        0.0
    }
}

fn check(
    key: &'static str,
    value: f64,
    ok: impl Fn(f64) -> bool,
    expected: &'static str,
) -> Result<(), ImpedanceError> {
    if value.is_finite() && ok(value) {
        Ok(())
    } else {
        Err(ImpedanceError::BadConfig {
            key,
            value,
            expected,
        })
    }
}

/// Gains and thresholds of the virtual mass and its fields. Defaults in [`Default`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ImpedanceConfig {
    /// Virtual mass m (kg, > 0).
    pub mass_kg: f64,
    /// Damping B of eq. 13 on the absolute velocity (N·s/m, ≥ 0).
    pub damping_ns_per_m: f64,
    /// Spring K of eq. 13 towards `origin` (N/m, ≥ 0; default 0, see the module docs).
    pub stiffness_n_per_m: f64,
    /// Rest point x₀ of eq. 13's spring (base frame, m).
    pub origin: Vector3<f64>,
    /// Attraction stiffness K_m (eq. 16, N/m, ≥ 0).
    pub attraction_n_per_m: f64,
    /// Attraction damping B_m (eq. 17, N·s/m, ≥ 0).
    pub attraction_damping_ns_per_m: f64,
    /// Damp the velocity relative to the target (feed-forward), not the absolute one.
    pub target_feedforward: bool,
    /// Elbow singularity field on |q3| (rad).
    pub elbow: Barrier,
    /// Index of the elbow joint's coordinate (`Some(2)` for the TX90's q3); `None`: no elbow
    /// field (an arm whose elbow singularity is not one joint at zero).
    pub elbow_joint: Option<usize>,
    /// Wrist singularity field on |q5| (rad).
    pub wrist: Barrier,
    /// Index of the wrist joint's coordinate (`Some(4)` for the TX90's q5); `None`: no wrist
    /// field.
    pub wrist_joint: Option<usize>,
    /// Index of the link whose origin is the shoulder (the elbow field pulls towards it).
    pub shoulder_link: usize,
    /// Table field on the smallest robot–table distance (m).
    pub table: Barrier,
    /// Base-column field on the mass's distance from the base z axis in the xy-plane minus
    /// `base_radius_m` (m).
    pub base_column: Barrier,
    /// Radius of the base column (m).
    pub base_radius_m: f64,
    /// Self-collision field on the smallest link–link distance (m).
    pub self_collision: Barrier,
    /// Human field on the smallest robot–person distance (m).
    pub human: Barrier,
    /// Field of the static obstacles on the smallest robot–obstacle distance (m).
    pub obstacle: Barrier,
    /// The attraction is saturated at this magnitude (N), below `max_force_n`, so that near its
    /// threshold every field can overpower any pull of the target.
    pub max_attraction_n: f64,
    /// Each repulsive field and their sum are saturated at this magnitude (N).
    pub max_force_n: f64,
    /// Desired flange orientation = target orientation · this offset.
    pub orientation_offset: UnitQuaternion<f64>,
    /// Largest angular speed of the desired orientation (rad/s).
    pub max_orientation_rate_rad_s: f64,
    /// Farthest the mass may lead the flange (m). The fields are computed from the arm, not
    /// the mass: when the arm cannot follow (held by the safety filter, at a limit), a field
    /// larger than the capped attraction would otherwise push the mass away for ever. The mass
    /// is kept on this leash and loses its outward speed at it. Default 0.1.
    pub max_lead_m: f64,
}

impl Default for ImpedanceConfig {
    fn default() -> Self {
        Self {
            mass_kg: 1.0,
            damping_ns_per_m: 0.0,
            stiffness_n_per_m: 0.0,
            origin: Vector3::zeros(),
            attraction_n_per_m: 100.0,
            attraction_damping_ns_per_m: 20.0,
            target_feedforward: true,
            // A soft field: the hard margin |q3| ≥ 0.2 rad is the QP filter's (see
            // `ControllerConfig::safety`). The field closes a loop q3 → force → mass → IK → q3
            // whose gain is |F|'(q3)·L/(K_m·a·b·sin q3) (L the shoulder–wrist length, a, b the
            // arm and forearm): above about 1 it beats against the mass's and the IK's lag and
            // the acceleration bound (the flange oscillated by up to 0.4 m about a static target
            // with the former 0.8 rad / 10 N, a loop gain of ≈ 7 at q3 = 0.6). With 0.5 rad /
            // 2 N the gain is ≈ 1.3 at 0.4 rad, and the field leaves the working postures alone.
            elbow: Barrier {
                threshold: 0.5,
                gain_n: 2.0,
                alpha: 4.0,
            },
            elbow_joint: Some(2),
            wrist: Barrier {
                threshold: 0.15,
                gain_n: 2.0,
                alpha: 10.0,
            },
            wrist_joint: Some(4),
            shoulder_link: 2,
            table: Barrier {
                threshold: 0.10,
                gain_n: 20.0,
                alpha: 30.0,
            },
            base_column: Barrier {
                threshold: 0.15,
                gain_n: 20.0,
                alpha: 20.0,
            },
            base_radius_m: 0.15,
            self_collision: Barrier {
                threshold: 0.08,
                gain_n: 20.0,
                alpha: 30.0,
            },
            // Starts at 0.15 m, well inside the working distance: the flange tracks 0.45 m in
            // front of the marker, which puts the arm about 0.17–0.25 m from the hand holding
            // it. The former 0.25 m sat on that distance, the person's capsules carry a few
            // centimetres of noise, and the field flickered on and off 13 times a second
            // (active on 37 % of the steady ticks of `track`, 30 mm of its error). Steep enough
            // to balance the capped attraction (60 N) at 0.12 m, above the protective distance
            // (0.10 m), so a target held close to the body never pulls the arm into a stop;
            // the QP filter keeps the hard 0.10 m. Tracking study, seeds 1–5: the smallest
            // person distance 0.143–0.177 m in `track`, `default`, `human-avoid` (0.181–0.219
            // m before), field active on ≤ 2 % of the steady ticks.
            human: Barrier {
                threshold: 0.15,
                gain_n: 40.0,
                alpha: 30.0,
            },
            obstacle: Barrier {
                threshold: 0.15,
                gain_n: 20.0,
                alpha: 20.0,
            },
            max_attraction_n: 60.0,
            max_force_n: 400.0,
            // The flange points down (−z of base) when the target marker faces the cameras
            // (marker z towards the rig, y up, OpenCV's marker frame): flange z = −marker y.
            // Aiming the flange along the marker normal instead would point it along a
            // horizontal forearm, which is the wrist singularity q5 = 0.
            orientation_offset: UnitQuaternion::from_axis_angle(
                &Vector3::x_axis(),
                std::f64::consts::FRAC_PI_2,
            ),
            max_orientation_rate_rad_s: 1.0,
            max_lead_m: 0.1,
        }
    }
}

impl ImpedanceConfig {
    /// Check every value; the error names the first bad key.
    pub fn validate(&self) -> Result<(), ImpedanceError> {
        check(
            "mass_kg",
            self.mass_kg,
            |v| v > 0.0,
            "a positive finite mass",
        )?;
        for (key, v) in [
            ("damping_ns_per_m", self.damping_ns_per_m),
            ("stiffness_n_per_m", self.stiffness_n_per_m),
            ("attraction_n_per_m", self.attraction_n_per_m),
            (
                "attraction_damping_ns_per_m",
                self.attraction_damping_ns_per_m,
            ),
            ("base_radius_m", self.base_radius_m),
        ] {
            check(key, v, |x| x >= 0.0, "a finite number >= 0")?;
        }
        if !self.origin.iter().all(|v| v.is_finite()) {
            return Err(ImpedanceError::BadConfig {
                key: "origin",
                value: f64::NAN,
                expected: "finite coordinates",
            });
        }
        self.elbow
            .validate("elbow.threshold", "elbow.gain_n", "elbow.alpha")?;
        self.wrist
            .validate("wrist.threshold", "wrist.gain_n", "wrist.alpha")?;
        self.table
            .validate("table.threshold", "table.gain_n", "table.alpha")?;
        self.base_column.validate(
            "base_column.threshold",
            "base_column.gain_n",
            "base_column.alpha",
        )?;
        self.self_collision.validate(
            "self_collision.threshold",
            "self_collision.gain_n",
            "self_collision.alpha",
        )?;
        self.human
            .validate("human.threshold", "human.gain_n", "human.alpha")?;
        self.obstacle
            .validate("obstacle.threshold", "obstacle.gain_n", "obstacle.alpha")?;
        check(
            "max_force_n",
            self.max_force_n,
            |v| v > 0.0,
            "a positive finite force",
        )?;
        check(
            "max_orientation_rate_rad_s",
            self.max_orientation_rate_rad_s,
            |v| v > 0.0,
            "a positive finite rate",
        )?;
        check(
            "max_lead_m",
            self.max_lead_m,
            |v| v > 0.0,
            "a positive finite distance",
        )?;
        if !self.orientation_offset.coords.iter().all(|v| v.is_finite()) {
            return Err(ImpedanceError::BadConfig {
                key: "orientation_offset",
                value: f64::NAN,
                expected: "a finite unit quaternion",
            });
        }
        Ok(())
    }
}

/// What the fields need to know about the robot this tick (base frame).
#[derive(Debug, Clone, Copy)]
pub struct RobotState<'a> {
    /// Joint coordinates (rad).
    pub q: &'a [f64],
    /// Flange position (m).
    pub p_flange: Vector3<f64>,
    /// Shoulder position (origin of the shoulder link, m).
    pub p_shoulder: Vector3<f64>,
    /// Linear velocity of the flange per unit speed of the wrist joint (column `wrist_joint`
    /// of the tip Jacobian's rows 0–2, m/rad).
    pub wrist_column: Vector3<f64>,
    /// Distance pairs within the influence distance (from [`crate::distance::DistanceQuery`]).
    pub pairs: &'a [PairDistance],
    /// Kind of each obstacle the pairs refer to (`PairOther::Obstacle(i)` ↦ `kinds[i]`).
    pub kinds: &'a [ObstacleKind],
}

/// Every force of one tick (N, base frame) and the margins that produced them.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Forces {
    /// F_m, attraction to the target (eqs. 16–17).
    pub attraction: Vector3<f64>,
    /// F_r, elbow part (eq. 18, corrected).
    pub elbow: Vector3<f64>,
    /// F_r, wrist part (added).
    pub wrist: Vector3<f64>,
    /// F_t, table (eq. 19).
    pub table: Vector3<f64>,
    /// F_c, base column (eq. 20).
    pub base_column: Vector3<f64>,
    /// F_c, link–link (eq. 20, capsules).
    pub self_collision: Vector3<f64>,
    /// F_h, people (eq. 21).
    pub human: Vector3<f64>,
    /// Static obstacles (eq. 21's form).
    pub obstacle: Vector3<f64>,
    /// Sum of the repulsive fields (everything but the attraction), saturated at `max_force_n`.
    pub fields: Vector3<f64>,
    /// `attraction + fields`.
    pub total: Vector3<f64>,
    /// |q3| (rad).
    pub elbow_margin_rad: f64,
    /// |q5| (rad).
    pub wrist_margin_rad: f64,
    /// Smallest robot–table distance (m; +inf if none within influence).
    pub table_distance_m: f64,
    /// Mass distance from the base column surface in the xy-plane (m).
    pub base_column_distance_m: f64,
    /// Smallest link–link distance (m; +inf if none).
    pub self_distance_m: f64,
    /// Smallest robot–person distance (m; +inf if none).
    pub human_distance_m: f64,
    /// Smallest robot–obstacle distance (m; +inf if none).
    pub obstacle_distance_m: f64,
}

impl Forces {
    /// Whether any repulsive field acted (`fields` is not zero).
    pub fn field_active(&self) -> bool {
        self.fields != Vector3::zeros()
    }
}

/// The virtual mass: position and velocity in the base frame, and the desired orientation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct VirtualMass {
    /// Position x (m).
    pub x: Vector3<f64>,
    /// Velocity ẋ (m/s).
    pub v: Vector3<f64>,
    /// Desired flange orientation, rate-limited towards the target's.
    pub orientation: UnitQuaternion<f64>,
}

fn saturate(f: Vector3<f64>, max: f64) -> Vector3<f64> {
    let n = f.norm();
    if n > max { f * (max / n) } else { f }
}

fn unit_or_zero(v: Vector3<f64>) -> Vector3<f64> {
    let n = v.norm();
    if n > 1e-12 { v / n } else { Vector3::zeros() }
}

/// The smallest distance among the pairs that `select` picks, and its normal.
fn nearest(
    pairs: &[PairDistance],
    mut select: impl FnMut(&PairDistance) -> bool,
) -> (f64, Vector3<f64>) {
    pairs
        .iter()
        .filter(|p| select(p))
        .fold((f64::INFINITY, Vector3::zeros()), |best, p| {
            if p.distance_m < best.0 {
                (p.distance_m, p.normal)
            } else {
                best
            }
        })
}

impl VirtualMass {
    /// A mass at rest at `x` with orientation `orientation`.
    pub fn at_rest(x: Vector3<f64>, orientation: UnitQuaternion<f64>) -> Self {
        Self {
            x,
            v: Vector3::zeros(),
            orientation,
        }
    }

    /// Every force on the mass for target position `x_t` and velocity `v_t` (base frame).
    pub fn forces(
        &self,
        config: &ImpedanceConfig,
        x_t: &Vector3<f64>,
        v_t: &Vector3<f64>,
        robot: &RobotState<'_>,
    ) -> Forces {
        let c = config;
        let mut f = Forces {
            attraction: saturate(
                -(self.x - x_t) * c.attraction_n_per_m
                    - (self.v
                        - if c.target_feedforward {
                            *v_t
                        } else {
                            Vector3::zeros()
                        })
                        * c.attraction_damping_ns_per_m,
                c.max_attraction_n,
            ),
            ..Forces::default()
        };
        // A joint that is not named or not there is infinitely far from its singularity.
        let q_at = |k: Option<usize>| {
            k.and_then(|k| robot.q.get(k))
                .copied()
                .unwrap_or(f64::INFINITY)
        };

        f.elbow_margin_rad = q_at(c.elbow_joint).abs();
        f.elbow = unit_or_zero(robot.p_shoulder - robot.p_flange)
            * c.elbow.magnitude(f.elbow_margin_rad).min(c.max_force_n);

        let q5 = q_at(c.wrist_joint);
        f.wrist_margin_rad = q5.abs();
        let sign = if q5 < 0.0 { -1.0 } else { 1.0 };
        f.wrist = unit_or_zero(robot.wrist_column * sign)
            * c.wrist.magnitude(f.wrist_margin_rad).min(c.max_force_n);

        let kind_of = |p: &PairDistance| match p.other {
            PairOther::Obstacle(i) => robot.kinds.get(i).copied(),
            PairOther::Link(_) => None,
        };
        let (d, n) = nearest(robot.pairs, |p| kind_of(p) == Some(ObstacleKind::Table));
        f.table_distance_m = d;
        f.table = n * c.table.magnitude(d).min(c.max_force_n);

        let radial = Vector3::new(self.x.x, self.x.y, 0.0);
        f.base_column_distance_m = radial.norm() - c.base_radius_m;
        let outwards = if radial.norm() > 1e-9 {
            radial / radial.norm()
        } else {
            Vector3::x()
        };
        f.base_column = outwards
            * c.base_column
                .magnitude(f.base_column_distance_m)
                .min(c.max_force_n);

        let (d, n) = nearest(robot.pairs, |p| matches!(p.other, PairOther::Link(_)));
        f.self_distance_m = d;
        f.self_collision = n * c.self_collision.magnitude(d).min(c.max_force_n);

        let (d, n) = nearest(robot.pairs, |p| kind_of(p) == Some(ObstacleKind::Human));
        f.human_distance_m = d;
        f.human = n * c.human.magnitude(d).min(c.max_force_n);

        let (d, n) = nearest(robot.pairs, |p| kind_of(p) == Some(ObstacleKind::Static));
        f.obstacle_distance_m = d;
        f.obstacle = n * c.obstacle.magnitude(d).min(c.max_force_n);

        f.fields = saturate(
            f.elbow + f.wrist + f.table + f.base_column + f.self_collision + f.human + f.obstacle,
            c.max_force_n,
        );
        f.total = f.attraction + f.fields;
        f
    }

    /// Advance the mass by `dt` (s) towards the target (`x_t`, `v_t`, orientation `r_t`),
    /// returning the forces that acted. The attraction spring, both dampers and eq. 13's spring
    /// are integrated implicitly; the field forces explicitly.
    pub fn step(
        &mut self,
        config: &ImpedanceConfig,
        x_t: &Vector3<f64>,
        v_t: &Vector3<f64>,
        r_t: &UnitQuaternion<f64>,
        robot: &RobotState<'_>,
        dt: f64,
    ) -> Result<Forces, ImpedanceError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(ImpedanceError::BadTimeStep(dt));
        }
        for (name, ok) in [
            ("target position", x_t.iter().all(|v| v.is_finite())),
            ("target velocity", v_t.iter().all(|v| v.is_finite())),
            (
                "target orientation",
                r_t.coords.iter().all(|v| v.is_finite()),
            ),
            (
                "mass state",
                self.x.iter().chain(self.v.iter()).all(|v| v.is_finite()),
            ),
            ("joint coordinates", robot.q.iter().all(|v| v.is_finite())),
        ] {
            if !ok {
                return Err(ImpedanceError::NonFinite(name));
            }
        }
        let c = config;
        let forces = self.forces(c, x_t, v_t, robot);
        let fields = forces.fields;
        // Implicit Euler on the linear part: with K_s = K_m + K and B_s = B_m + B,
        // (m + dt·B_s + dt²·K_s)·v' = m·v + dt·(F_fields + K_m·x_t + K·x₀ − K_s·x + B_m·v_ff).
        let v_ff = if c.target_feedforward {
            *v_t
        } else {
            Vector3::zeros()
        };
        // The attraction's saturation scales its spring and damper for this tick, which keeps
        // the step implicit (stable) and the pull bounded by `max_attraction_n`.
        let unsaturated =
            (x_t - self.x) * c.attraction_n_per_m + (v_ff - self.v) * c.attraction_damping_ns_per_m;
        let scale = if unsaturated.norm() > c.max_attraction_n {
            c.max_attraction_n / unsaturated.norm()
        } else {
            1.0
        };
        let km = c.attraction_n_per_m * scale;
        let bm = c.attraction_damping_ns_per_m * scale;
        let ks = km + c.stiffness_n_per_m;
        let bs = bm + c.damping_ns_per_m;
        let rhs = self.v * c.mass_kg
            + (fields + x_t * km + c.origin * c.stiffness_n_per_m - self.x * ks + v_ff * bm) * dt;
        self.v = rhs / (c.mass_kg + dt * bs + dt * dt * ks);
        self.x += self.v * dt;
        let lead = self.x - robot.p_flange;
        let n = lead.norm();
        if n > c.max_lead_m {
            let out = lead / n;
            self.x = robot.p_flange + out * c.max_lead_m;
            let outward = self.v.dot(&out);
            if outward > 0.0 {
                self.v -= out * outward;
            }
        }

        let goal = r_t * c.orientation_offset;
        let error = so3::rotation_error(&goal, &self.orientation);
        let max_step = c.max_orientation_rate_rad_s * dt;
        let angle = error.norm();
        let step = if angle > max_step {
            error * (max_step / angle)
        } else {
            error
        };
        self.orientation = so3::exp(&step) * self.orientation;
        Ok(forces)
    }
}
