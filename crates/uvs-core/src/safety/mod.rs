//! The QP safety filter: hard joint limits and collision velocity dampers on the joint-velocity
//! command, every control tick.
//!
//! Potential fields on the virtual mass shape the desired motion but guarantee nothing: a strong
//! enough attraction overpowers any repulsion. This filter sits after the IK step and solves, at
//! the joint-velocity level,
//!
//! ```text
//! minimise   ½‖q̇ − q̇_des‖²                                  (q̇_des: the DLS step, rad/s)
//! subject to lo ≤ q̇ ≤ hi                                     (position, velocity, acceleration)
//!            ḋ_k ≥ −ξ·(d_k − d_s)/(d_i − d_s)                 (one velocity damper per close pair)
//!            sign(q_e)·q̇_e ≥ −ξ_q·(|q_e| − q_s)/(q_i − q_s)   (optional: elbow margin)
//!            ṙ ≥ −ξ·(r − r_s)/(r_i − r_s)                     (optional: tip off the base column)
//!            σ̇ ≥ −ξ_σ·(σ − σ_s)/(σ_i − σ_s)                  (optional: off every singularity)
//! ```
//!
//! with `ḋ_k = n_kᵀJ_p(p_robot)·q̇ − max(0, n_kᵀv_obstacle)` for an obstacle pair (an
//! obstacle coming closer asks the arm to give way; one moving away lets the arm approach no
//! faster than a still one would) and
//! `ḋ_k = n_kᵀ(J_p(p_robot) − J_p,other(p_other))·q̇` for a self pair, `n_k` the pair's unit normal
//! from the other shape towards the robot (see [`crate::distance`]), all in the base frame. The
//! damper lets a pair approach at most at `ξ` (m/s) at the influence distance `d_i`, and ever more
//! slowly towards the security distance `d_s`, which it then cannot cross (Faverjon and
//! Tournassoud's velocity damper, as used by Kanoun et al.). Inside `d_s` it demands a retreat.
//!
//! The same damper form keeps margins that are not distances between shapes, each in a row
//! of its own (config [`SafetyFilterConfig::elbow_margin`], [`SafetyFilterConfig::wrist_margin`],
//! [`SafetyFilterConfig::base_column`] and [`SafetyFilterConfig::singular_margin`], all off by
//! default here; the controller's settings turn on the first three for the TX90, the last two for
//! any other arm): `|q_j|` of a named joint (the TX90's elbow singularity is `q3 = 0`, its wrist
//! singularity `q5 = 0`; the row is exact and linear in q̇, `±e_j`, so the singular direction of
//! the Jacobian there does not weaken it), the
//! tip's distance `r` from the base z axis in the xy-plane minus the column radius, with
//! gradient `u_xyᵀ·J_p(tip)` (`u_xy` the unit radial direction of the tip), and the smallest
//! singular value σ of the tip Jacobian, with its exact gradient
//! ([`crate::kinematics::smallest_singular_value_gradient`]).
//!
//! The box `[lo, hi]` of joint `j` is the intersection of
//! - the velocity limit `|q̇_j| ≤ f·v_max,j` (`v_max,j` the URDF's, `f`
//!   [`SafetyFilterConfig::velocity_limit_fraction`]),
//! - the acceleration limit `|q̇_j − q̇_prev,j| ≤ a_max·dt` (config; the URDF has none),
//! - the braking envelope of the position limits: `q̇_j·dt + q̇_j²/(2·a_max) ≤ upper_j − q_j` and
//!   its mirror at `lower_j`, i.e. after this tick the joint can still stop before its limit at
//!   `a_max`. (A bare one-tick bound `(upper − q)/dt` would let a joint arrive at full speed,
//!   and then the acceleration bound could not stop it: the box would become empty.) If the last
//!   command obeyed the envelope, decelerating at `a_max` obeys the next one, so the box never
//!   empties in closed loop,
//! - optionally ([`SafetyFilterConfig::following_window_rad`]) the same envelope on the
//!   following error `q − q_meas` within `±w`, relative to the measured joint speed: the
//!   distances are evaluated at the command, which must not run away from an arm that cannot
//!   follow it. It yields to the bounds above rather than empty the box.
//!
//! Solver: the dual active-set method of [`crate::qp`] (Goldfarb–Idnani), exact and
//! allocation-free, sized once in [`SafetyFilter::new`]; on these problems a solve takes a few
//! µs. In the default scenario the controller tick's p99 is 108 µs with it against 1662 µs with
//! clarabel alone, the maximum 298 against 3752 µs (`cargo bench -p uvs-sim --bench episode`,
//! release, side by side in one run) ([`FilterReport::active_set`]). When it gives up
//! (degenerate cycling, never seen in the tests), clarabel solves the same problem as below
//! ([`QpSolver::Clarabel`] makes clarabel the first solver).
//!
//! clarabel, the backup, is built once in [`SafetyFilter::new`] with a fixed number of rows
//! (`2·dof + max_dampers`, plus one per enabled margin) and a fixed dense sparsity pattern
//! (explicit zeros in unused damper rows, `0·q̇ ≤ 1`), presolve and equilibration off (the
//! setup-time scaling would be stale for the next tick's data), so that each tick only calls
//! `update_q`, `update_A`, `update_b` and `solve`. An interior-point iteration costs with every
//! row, unused ones too, so the same problem is also built with 4 and 8 damper slots (where
//! that is fewer) and each tick solves the smallest that holds its rows.
//! The interior-point point is then polished: the constraints it found active are solved as
//! equalities, and the result replaces it when its multipliers are ≥ 0 and every constraint
//! holds, i.e. when it is the QP's exact solution ([`FilterReport::polished`]). Whatever comes
//! out is clamped into the box, so the joint limits hold exactly, not to a solver tolerance.
//!
//! Two exact shortcuts skip the solver: when `q̇_des` satisfies every constraint the QP's solution
//! is `q̇_des` itself (status [`FilterStatus::Passed`]); when `q̇_des` clamped into the box (the
//! minimiser over the box alone) meets every damper row, it is the QP's solution (always so
//! when no damper is active). In the simulated `default` scenario the second one spares
//! the solver on most ticks (the acceleration bound clips `q̇_des` far more often than a damper
//! binds).
//!
//! Allocation: nothing per tick, the active-set solves included. clarabel 0.11.1 allocates
//! when it runs: its internal timers re-create a hash-map entry in every `solve` (one
//! allocation per solve, two on a filter's first solve; [`FilterReport::clarabel_solves`]
//! counts them).
//!
//! Infeasible ticks (a person closing in faster than the arm can retreat within its
//! acceleration limits): solved once more with the acceleration bound widened by
//! [`EMERGENCY_ACCELERATION_FACTOR`]; if the dampers still cannot all be met, the command is
//! the solution of the least-violation problem `min ‖q̇ − q̇_des‖² + Σ_k w_k·s_k²` over the
//! same joint box, where damper row `k` is relaxed by a shortfall of its own, `s_k ≥ 0` (m/s),
//! weighted by what the row keeps apart: the table, static boxes and the arm itself 1e8, a
//! person 1e6 (per (m/s)², against 1 per (rad/s)² of departure from `q̇_des`). The margins stay
//! hard unless that leaves a damper short by more than 0.02 m/s (`MARGIN_YIELD_SHORTFALL`); then they
//! yield too, weighted 1e6. The worst shortfalls are reported
//! ([`FilterReport::damper_shortfall`], [`FilterReport::margin_shortfall`]): the arm backs off
//! as fast as its box allows. Braking to rest instead (an earlier behaviour) let a person who
//! kept coming walk into a frozen arm: 26 contacts in the simulated `default` scenario, none
//! with the fallback. One shortfall shared by every row (another earlier behaviour) let a row
//! no command could meet — a person closing in on a link the joints can hardly move — relax
//! the table's row by as much: the same scenario once went 2.7 cm into the table.
//!
//! Failure: when neither solver gives a point within the constraints' tolerance, or the
//! fallback cannot be solved either, the output is the safe stop: every joint
//! decelerated towards 0 at `a_max`, within the velocity limits and never past a position
//! limit. The unfiltered command is never passed on. The output is never NaN.

use crate::distance::{Obstacle, ObstacleKind, PairDistance, PairOther};
use crate::kinematics::{
    Kinematics, KinematicsError, smallest_singular_value, smallest_singular_value_gradient,
};
use crate::qp::{DenseQp, QpOutcome, QpProblem};
use crate::robot::RobotModel;
use clarabel::solver::{DefaultSolver, SolverStatus};
use nalgebra::{Matrix6xX, Point3, Vector3};
use std::str::FromStr;
use thiserror::Error;

mod filter;
mod polish;
mod tiers;

use tiers::Tier;

/// Damper rows whose gradient `‖nᵀJ‖` is below this (m/rad) are left out: the joints cannot
/// move the pair's distance (the base link, or a link whose motion is tangential to the normal).
pub const MIN_DAMPER_GRADIENT: f64 = 1e-6;

/// When the dampers cannot be met within the acceleration limit, the filter tries once more
/// with the limit multiplied by this (braking harder rather than into the obstacle) before it
/// falls back to the least-violation command; the tick reports `relaxed_acceleration`.
pub const EMERGENCY_ACCELERATION_FACTOR: f64 = 5.0;

/// Largest accepted `max_dampers` (keeps the QP small enough for a 1 kHz tick).
pub const MAX_DAMPER_ROWS: usize = 256;

/// Bad configuration or bad input to the safety filter. An outcome (filtered, safe stop) is a
/// status in [`FilterReport`], never an error.
#[derive(Debug, Error, Clone, PartialEq)]
pub enum SafetyError {
    /// A numeric setting is out of range; `key` is its name in the `[safety]` config table.
    #[error("safety setting `{key}` = {value} is invalid: expected {expected}")]
    BadSetting {
        /// Name of the setting (e.g. `human.security_m`).
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// `safety_filter` is neither `"qp"` nor `"none"`.
    #[error("safety setting `safety_filter` = {value:?} is invalid: expected \"qp\" or \"none\"")]
    UnknownFilterKind {
        /// The string given.
        value: String,
    },
    /// The filter was built for another number of joints.
    #[error("the filter was built for {filter} joints, the model has {model}")]
    ModelMismatch {
        /// Joints of the filter.
        filter: usize,
        /// Joints of the model passed.
        model: usize,
    },
    /// The kinematics workspace does not fit the model.
    #[error("the kinematics workspace has {got} link poses, the model has {expected} links")]
    KinematicsMismatch {
        /// Poses in the workspace.
        got: usize,
        /// Links of the model.
        expected: usize,
    },
    /// An input or output slice has the wrong length.
    #[error("`{what}` has {got} entries, expected {expected}")]
    WrongLength {
        /// Which argument.
        what: &'static str,
        /// Length given.
        got: usize,
        /// Length expected (the model's dof).
        expected: usize,
    },
    /// An input vector holds NaN or infinity.
    #[error("`{what}`[{index}] = {value} is not finite")]
    NonFinite {
        /// Which argument.
        what: &'static str,
        /// Offending entry.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The time step is not a positive finite number.
    #[error("dt = {0} s must be positive and finite")]
    BadTimeStep(f64),
    /// A pair holds NaN or infinity.
    #[error("pairs[{pair}].{field} is not finite")]
    NonFinitePair {
        /// Index of the pair.
        pair: usize,
        /// Offending field (`distance_m`, `p_robot`, `p_other`, `normal`, `obstacle_velocity`).
        field: &'static str,
    },
    /// A pair names a link or obstacle that does not exist.
    #[error("pairs[{pair}] refers to {what} {index}, but there are only {available}")]
    BadPairIndex {
        /// Index of the pair.
        pair: usize,
        /// `"link"` or `"obstacle"`.
        what: &'static str,
        /// The index it names.
        index: usize,
        /// How many exist.
        available: usize,
    },
    /// A Jacobian could not be evaluated (never for inputs that passed the checks above).
    #[error("kinematics: {0}")]
    Kinematics(#[from] KinematicsError),
    /// clarabel refused the problem at setup (never for a validated config).
    #[error("QP solver setup failed: {0}")]
    SolverSetup(String),
}

/// Which filter runs: the config key `safety_filter`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum SafetyFilterKind {
    /// `"qp"`: the QP with joint limits and collision dampers.
    #[default]
    Qp,
    /// `"none"`: the paper's behaviour, no collision constraint. The command is still clamped
    /// into the position, velocity and acceleration limits (those are not optional).
    None,
}

impl FromStr for SafetyFilterKind {
    type Err = SafetyError;

    /// Parse `"qp"` or `"none"` (case-insensitive); anything else names the key in its error.
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        if s.eq_ignore_ascii_case("qp") {
            Ok(Self::Qp)
        } else if s.eq_ignore_ascii_case("none") {
            Ok(Self::None)
        } else {
            Err(SafetyError::UnknownFilterKind {
                value: s.to_string(),
            })
        }
    }
}

/// Which solver the QP filter asks first.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum QpSolver {
    /// The exact dual active-set method of [`crate::qp`], with clarabel as its backup when it
    /// gives up (degenerate cycling): allocation-free, a few µs on these problems.
    #[default]
    ActiveSet,
    /// clarabel's interior-point method (with the active-set polish) on every solve: the
    /// filter's solver before the active-set method; kept for comparison
    /// (`cargo bench -p uvs-sim --bench episode`).
    Clarabel,
}

/// Security and influence distances of one kind of pair (m, between surfaces).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DamperDistances {
    /// Security distance `d_s` (m, ≥ 0): the damper keeps the distance at or above it.
    pub security_m: f64,
    /// Influence distance `d_i` (m, > `d_s`): pairs farther apart get no damper. The distance
    /// query's `influence_m` must be at least this, or the damper starts late.
    pub influence_m: f64,
}

/// A velocity damper on one joint coordinate's distance from zero: `|q_j|` approaches `security_rad`
/// at most at `gain_radps` at `influence_rad`, ever more slowly below, and never crosses it
/// (`sign(q_j)·q̇_j ≥ −ξ_q·(|q_j| − q_s)/(q_i − q_s)`; inside `q_s` it demands a retreat). A joint
/// that enters the influence margin faster than `ξ_q` is braked at the acceleration limit until
/// it meets the damper, within the braking envelope of `q_s` (so the row never empties the QP
/// in closed loop).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointMargin {
    /// Index of the joint coordinate (2: the TX90's elbow q3).
    pub joint: usize,
    /// Security margin `q_s` (rad, ≥ 0): `|q_j|` is kept at or above it.
    pub security_rad: f64,
    /// Influence margin `q_i` (rad, > `q_s`): no row above it.
    pub influence_rad: f64,
    /// Damper gain `ξ_q` (rad/s, > 0): the largest approach speed at `q_i`.
    pub gain_radps: f64,
}

/// The config keys of a joint margin's fields, for its errors: joint, security, influence, gain.
type MarginKeys = [&'static str; 4];
const ELBOW_KEYS: MarginKeys = [
    "elbow_margin.joint",
    "elbow_margin.security_rad",
    "elbow_margin.influence_rad",
    "elbow_margin.gain_radps",
];
const WRIST_KEYS: MarginKeys = [
    "wrist_margin.joint",
    "wrist_margin.security_rad",
    "wrist_margin.influence_rad",
    "wrist_margin.gain_radps",
];

impl JointMargin {
    fn validate(&self, keys: MarginKeys) -> Result<(), SafetyError> {
        if !(self.security_rad.is_finite() && self.security_rad >= 0.0) {
            return Err(SafetyError::BadSetting {
                key: keys[1],
                value: self.security_rad,
                expected: "a finite margin >= 0 rad",
            });
        }
        if !(self.influence_rad.is_finite() && self.influence_rad > self.security_rad) {
            return Err(SafetyError::BadSetting {
                key: keys[2],
                value: self.influence_rad,
                expected: "a finite margin greater than the security margin",
            });
        }
        if !(self.gain_radps.is_finite() && self.gain_radps > 0.0) {
            return Err(SafetyError::BadSetting {
                key: keys[3],
                value: self.gain_radps,
                expected: "a positive finite speed",
            });
        }
        Ok(())
    }
}

/// A velocity damper on the smallest singular value σ of the tip's 6 × n Jacobian
/// ([`crate::kinematics::smallest_singular_value`]; linear rows in m/rad, angular in rad/rad):
/// `∇σ·q̇ ≥ −ξ_σ·(σ − σ_s)/(σ_i − σ_s)` below `σ_i`, the row scaled to unit norm. It keeps an arm
/// out of every singularity its own Jacobian has, whatever joint causes it (a stretched elbow,
/// aligned wrist axes, the wrist centre over the first axis), without naming a joint: the way to
/// guard an arm whose singular configurations uvs was not told. A redundant arm is held only
/// where all its joints together lose a direction. Needs at least 6 joints.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SingularMargin {
    /// Security value `σ_s` (≥ 0): σ is kept at or above it.
    pub security: f64,
    /// Influence value `σ_i` (> `σ_s`): no row above it.
    pub influence: f64,
    /// Damper gain `ξ_σ` (per s, > 0): the fastest σ may fall at `σ_i`.
    pub gain_per_s: f64,
}

impl Default for SingularMargin {
    /// σ_s 0.04, σ_i 0.12, ξ_σ 0.3/s: a UR5 and a Panda working with the flange down at
    /// mid-reach sit at σ ≈ 0.22 (Pinocchio's SVD), and σ is 0 at the edge of the reach (the
    /// stretched elbow); the TX90 runs its scenarios down to σ = 0.035, held by its elbow
    /// margin instead.
    fn default() -> Self {
        Self {
            security: 0.04,
            influence: 0.12,
            gain_per_s: 0.3,
        }
    }
}

/// A velocity damper that keeps the tip (flange origin) outside a vertical cylinder about the
/// base z axis: the margin is the tip's distance from the axis in the xy-plane minus
/// `radius_m`, with the gain [`SafetyFilterConfig::damper_gain_mps`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColumnMargin {
    /// Radius of the base column (m, ≥ 0).
    pub radius_m: f64,
    /// Security and influence distances from the column's surface (m).
    pub distances: DamperDistances,
}

/// Settings of the safety filter; defaults in one place ([`SafetyFilterConfig::default`]).
///
/// The default distances are engineering judgements for the TX90 cell, not values from a
/// standard: 10 cm around a person (the skeleton's capsules are themselves approximate, and the
/// tracker lags by a frame at 30 Hz), 2 cm above the table and from itself (both exactly known
/// geometry), 5 cm from other fixed objects (known, but placed by hand).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SafetyFilterConfig {
    /// Which filter (`safety_filter = "qp" | "none"`).
    pub kind: SafetyFilterKind,
    /// Damper gain ξ (m/s, > 0): the largest approach speed allowed at the influence distance.
    /// Default 0.5 m/s.
    pub damper_gain_mps: f64,
    /// Pairs with a person. Default `d_s` 0.10 m, `d_i` 0.40 m.
    pub human: DamperDistances,
    /// Pairs with the table. Default `d_s` 0.02 m, `d_i` 0.15 m.
    pub table: DamperDistances,
    /// Pairs with other fixed obstacles (config key `static`). Default `d_s` 0.05 m, `d_i` 0.20 m.
    pub static_obstacle: DamperDistances,
    /// Link–link pairs (config key `self`). Default `d_s` 0.02 m, `d_i` 0.10 m.
    pub self_collision: DamperDistances,
    /// Joint acceleration limit a_max (rad/s², > 0, every joint), used for the bound
    /// `|q̇ − q̇_prev| ≤ a_max·dt`, the braking envelope and the safe stop. Default 10 rad/s²
    /// (a judgement: the URDF gives none; the TX90 reaches far more, the filter stays gentle).
    pub joint_acceleration_limit_radps2: f64,
    /// Damper rows of the QP (fixed at construction, 1..=256). When more pairs are inside
    /// their influence distance, the closest ones (relative to their `d_i − d_s`) get a row
    /// and the rest are counted in [`FilterReport::dropped_dampers`]. Default 16.
    pub max_dampers: usize,
    /// Iteration budget of the interior-point solver (≥ 1). Default 50 (it needs 8–15).
    pub max_iterations: u32,
    /// The solver asked first. Default [`QpSolver::ActiveSet`].
    pub solver: QpSolver,
    /// Keep one joint away from zero (an elbow singularity) with a row of its own. Default
    /// `None` (the filter knows no robot); the controller's default sets it for the TX90's q3.
    pub elbow_margin: Option<JointMargin>,
    /// Keep a second joint away from zero (a wrist singularity) the same way, in a row of its
    /// own. Default `None`; the controller's default sets it for the TX90's q5.
    pub wrist_margin: Option<JointMargin>,
    /// Keep the tip off the base column with a row of its own. Default `None`; the
    /// controller's default sets it.
    pub base_column: Option<ColumnMargin>,
    /// The commanded joint speeds stay within this fraction of the URDF's velocity limits (in
    /// (0, 1]). Default 0.95: a motor overshoots its command a little (the simulated Panda's
    /// joints by up to 1.3 % at their limits), and the limit is the arm's, not the command's.
    pub velocity_limit_fraction: f64,
    /// Keep the tip Jacobian's smallest singular value up with a row of its own. Default
    /// `None`; the controller's settings for an arm other than the TX90 set it
    /// ([`crate::controller::ControllerConfig::for_model`]).
    pub singular_margin: Option<SingularMargin>,
    /// Largest constraint violation accepted from the solver (rad/s for the box, m/s per unit
    /// gradient for a damper, > 0); a worse point triggers the safe stop. Default 1e-6.
    pub constraint_tolerance: f64,
    /// Keep the command within this much (rad or m, > 0) of the measured joints
    /// ([`FilterInput::measured`]): the following error `e = q − q_meas` and its rate
    /// `q̇ − q̇_meas` get the braking envelope of the position limits, with `w − e` and `w + e`
    /// as the room, so a command the arm cannot follow (a motor at its effort limit) waits
    /// for it. The distances are evaluated at the command, so they describe the arm only
    /// while it follows. The envelope yields to the other bounds of the box rather than empty
    /// it. Default `None` (off); the controller's default sets 0.05 rad.
    pub following_window_rad: Option<f64>,
}

impl Default for SafetyFilterConfig {
    fn default() -> Self {
        Self {
            kind: SafetyFilterKind::Qp,
            damper_gain_mps: 0.5,
            human: DamperDistances {
                security_m: 0.10,
                influence_m: 0.40,
            },
            table: DamperDistances {
                security_m: 0.02,
                influence_m: 0.15,
            },
            static_obstacle: DamperDistances {
                security_m: 0.05,
                influence_m: 0.20,
            },
            self_collision: DamperDistances {
                security_m: 0.02,
                influence_m: 0.10,
            },
            joint_acceleration_limit_radps2: 10.0,
            max_dampers: 16,
            max_iterations: 50,
            solver: QpSolver::ActiveSet,
            constraint_tolerance: 1e-6,
            elbow_margin: None,
            wrist_margin: None,
            base_column: None,
            singular_margin: None,
            velocity_limit_fraction: 0.95,
            following_window_rad: None,
        }
    }
}

impl SafetyFilterConfig {
    /// Check every setting; the error names the first bad one by its config key.
    pub fn validate(&self) -> Result<(), SafetyError> {
        let positive = [
            ("damper_gain_mps", self.damper_gain_mps),
            (
                "joint_acceleration_limit_radps2",
                self.joint_acceleration_limit_radps2,
            ),
            ("constraint_tolerance", self.constraint_tolerance),
        ];
        for (key, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(SafetyError::BadSetting {
                    key,
                    value,
                    expected: "a positive finite number",
                });
            }
        }
        let kinds = [
            ("human.security_m", "human.influence_m", self.human),
            ("table.security_m", "table.influence_m", self.table),
            (
                "static.security_m",
                "static.influence_m",
                self.static_obstacle,
            ),
            ("self.security_m", "self.influence_m", self.self_collision),
        ];
        for (ks, ki, d) in kinds {
            if !(d.security_m.is_finite() && d.security_m >= 0.0) {
                return Err(SafetyError::BadSetting {
                    key: ks,
                    value: d.security_m,
                    expected: "a finite distance >= 0 m",
                });
            }
            if !(d.influence_m.is_finite() && d.influence_m > d.security_m) {
                return Err(SafetyError::BadSetting {
                    key: ki,
                    value: d.influence_m,
                    expected: "a finite distance greater than the security distance",
                });
            }
        }
        if !(1..=MAX_DAMPER_ROWS).contains(&self.max_dampers) {
            return Err(SafetyError::BadSetting {
                key: "max_dampers",
                value: self.max_dampers as f64,
                expected: "an integer in 1..=256",
            });
        }
        if self.max_iterations == 0 {
            return Err(SafetyError::BadSetting {
                key: "max_iterations",
                value: 0.0,
                expected: "at least 1",
            });
        }
        for (m, keys) in [
            (self.elbow_margin, ELBOW_KEYS),
            (self.wrist_margin, WRIST_KEYS),
        ] {
            if let Some(m) = m {
                m.validate(keys)?;
            }
        }
        let f = self.velocity_limit_fraction;
        if !(f.is_finite() && f > 0.0 && f <= 1.0) {
            return Err(SafetyError::BadSetting {
                key: "velocity_limit_fraction",
                value: f,
                expected: "a fraction in (0, 1]",
            });
        }
        if let Some(m) = self.singular_margin {
            for (key, value, ok, expected) in [
                (
                    "singular_margin.security",
                    m.security,
                    m.security.is_finite() && m.security >= 0.0,
                    "a finite value >= 0",
                ),
                (
                    "singular_margin.influence",
                    m.influence,
                    m.influence.is_finite() && m.influence > m.security,
                    "a finite value greater than the security value",
                ),
                (
                    "singular_margin.gain_per_s",
                    m.gain_per_s,
                    m.gain_per_s.is_finite() && m.gain_per_s > 0.0,
                    "a positive finite rate",
                ),
            ] {
                if !ok {
                    return Err(SafetyError::BadSetting {
                        key,
                        value,
                        expected,
                    });
                }
            }
        }
        if let Some(w) = self.following_window_rad
            && !(w.is_finite() && w > 0.0)
        {
            return Err(SafetyError::BadSetting {
                key: "following_window_rad",
                value: w,
                expected: "a positive finite window",
            });
        }
        if let Some(c) = self.base_column {
            if !(c.radius_m.is_finite() && c.radius_m >= 0.0) {
                return Err(SafetyError::BadSetting {
                    key: "base_column.radius_m",
                    value: c.radius_m,
                    expected: "a finite radius >= 0 m",
                });
            }
            let d = c.distances;
            if !(d.security_m.is_finite() && d.security_m >= 0.0) {
                return Err(SafetyError::BadSetting {
                    key: "base_column.security_m",
                    value: d.security_m,
                    expected: "a finite distance >= 0 m",
                });
            }
            if !(d.influence_m.is_finite() && d.influence_m > d.security_m) {
                return Err(SafetyError::BadSetting {
                    key: "base_column.influence_m",
                    value: d.influence_m,
                    expected: "a finite distance greater than the security distance",
                });
            }
        }
        Ok(())
    }

    /// The largest influence distance of any kind (m): the distance query must report pairs at
    /// least this far apart (`DistanceSettings::influence_m`).
    pub fn max_influence_m(&self) -> f64 {
        self.human
            .influence_m
            .max(self.table.influence_m)
            .max(self.static_obstacle.influence_m)
            .max(self.self_collision.influence_m)
    }

    /// The distances that apply to an obstacle kind.
    pub fn distances_for(&self, kind: ObstacleKind) -> DamperDistances {
        match kind {
            ObstacleKind::Human => self.human,
            ObstacleKind::Table => self.table,
            ObstacleKind::Static => self.static_obstacle,
        }
    }
}

/// Why the filter fell back to the safe stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SafeStopReason {
    /// clarabel proved the constraints infeasible (e.g. already inside `d_s` with a person
    /// approaching faster than the arm can retreat within its acceleration limit) and the
    /// least-violation fallback did not solve either.
    Infeasible,
    /// clarabel stopped without a solution (iteration budget, numerical trouble); the clarabel
    /// status is in [`FilterReport::solver_status`].
    SolverFailed,
    /// The solver's point violated a constraint by more than `constraint_tolerance`.
    InaccurateSolution,
    /// The joint box is empty: `q̇_prev` is too fast for the velocity limit or for the braking
    /// envelope of a position limit (only possible when the caller's `q̇_prev` or `q` did not
    /// come from this filter, e.g. at start-up outside the limits).
    InconsistentLimits,
}

/// How a tick ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FilterStatus {
    /// `q̇_des` satisfied every constraint and was passed on unchanged (bit for bit).
    Passed,
    /// The command was changed: the solution of the QP, or `q̇_des` clamped into the box when
    /// no damper was active (the QP's exact solution then).
    Filtered,
    /// The safe stop was commanded instead (see the reason).
    SafeStop(SafeStopReason),
    /// Kind [`SafetyFilterKind::None`]: `q̇_des` clamped into the box, no damper.
    Unfiltered,
}

/// Outcome of one tick; the command itself is written to the caller's slice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterReport {
    /// How the tick ended.
    pub status: FilterStatus,
    /// Damper rows in this tick's QP (pairs inside their influence distance that the joints
    /// can move, at most `max_dampers`); they may or may not bind.
    pub active_dampers: usize,
    /// Pairs inside their influence distance left without a row for lack of rows.
    pub dropped_dampers: usize,
    /// Pairs inside their influence distance whose distance the joints cannot change
    /// (gradient below [`MIN_DAMPER_GRADIENT`]); they get no row.
    pub uncontrollable_pairs: usize,
    /// Smallest signed distance among all pairs passed (m); `+inf` when there are none.
    pub min_distance_m: f64,
    /// `‖q̇_out − q̇_des‖` (rad/s, Euclidean over the joints).
    pub correction_norm: f64,
    /// Steps of the active-set method, or clarabel's interior-point iterations when clarabel
    /// gave the command (0 when no solver ran).
    pub iterations: u32,
    /// Whether the command is the active-set method's solution (exact, see [`crate::qp`]).
    pub active_set: bool,
    /// clarabel's status when it ran, `None` otherwise.
    pub solver_status: Option<SolverStatus>,
    /// Whether clarabel's point was replaced by the active-set polish (the exact solution of
    /// the QP on the constraints the solver found active, checked against every constraint).
    pub polished: bool,
    /// Whether the dampers could only be met with the acceleration bound widened by
    /// [`EMERGENCY_ACCELERATION_FACTOR`] for this tick (rather than stopping into the obstacle).
    pub relaxed_acceleration: bool,
    /// Margin rows in this tick's QP (elbow margin, base column: those inside their influence);
    /// not counted in `active_dampers`.
    pub margin_rows: usize,
    /// When the dampers could not all be met even with the widened acceleration bound: how far
    /// (m/s) the least-violation command, which the tick then sent instead of the safe stop,
    /// falls short of the damper it meets worst. 0 otherwise.
    pub damper_shortfall: f64,
    /// In such a tick, how far the command falls short of a margin that yielded (rad/s for
    /// the elbow, m/s for the base column); 0 when the margins held.
    pub margin_shortfall: f64,
    /// QP solves this tick (0 to 4: the QP, the QP with the widened bound, the fallback with
    /// hard margins, and with yielding ones), by the active-set method or clarabel.
    pub solves: u32,
    /// Of those, the ones clarabel did (when the active-set method gave up: degenerate
    /// cycling). clarabel allocates once per solve; the active-set method never does.
    pub clarabel_solves: u32,
}

/// One tick's input. Every vector has one entry per joint, in coordinate order.
#[derive(Debug, Clone, Copy)]
pub struct FilterInput<'a> {
    /// Joint positions q (rad or m) at which the kinematics workspace was evaluated: the
    /// command of the previous tick, integrated.
    pub q: &'a [f64],
    /// What the encoders report, for [`SafetyFilterConfig::following_window_rad`]; `None`:
    /// no window.
    pub measured: Option<MeasuredJoints<'a>>,
    /// The command of the previous tick (rad/s), for the acceleration limit and the safe stop.
    pub qdot_prev: &'a [f64],
    /// The desired command q̇_des (rad/s), e.g. the DLS step towards the virtual mass.
    pub qdot_desired: &'a [f64],
    /// Pairs from [`crate::distance::DistanceQuery::compute`] at `q` (base frame).
    pub pairs: &'a [PairDistance],
    /// The obstacles the pairs index (the slice passed to the distance query), for their kinds.
    pub obstacles: &'a [Obstacle],
    /// Control period (s, > 0).
    pub dt: f64,
}

/// The arm's joints as measured (one entry per joint, coordinate order).
#[derive(Debug, Clone, Copy)]
pub struct MeasuredJoints<'a> {
    /// Positions (rad or m).
    pub q: &'a [f64],
    /// Velocities (rad/s or m/s), e.g. differences of successive encoder readings.
    pub qdot: &'a [f64],
}

/// The safety filter: a clarabel QP built once for one model, plus every work buffer.
pub struct SafetyFilter {
    config: SafetyFilterConfig,
    dof: usize,
    /// The QP in a few sizes (damper slots [`QP_TIER_SLOTS`] and all of them), smallest first:
    /// each tick solves the smallest that holds its rows. Empty for kind `None`.
    tiers: Vec<Tier>,
    /// Rows of the largest QP.
    rows: usize,
    /// Linear cost `−q̇_des`.
    q_lin: Vec<f64>,
    lo: Vec<f64>,
    hi: Vec<f64>,
    jac: Matrix6xX<f64>,
    row: Vec<f64>,
    /// Scratch for the singular margin's right singular vector.
    singular_v: Vec<f64>,
    /// The polished solution (see [`polish::Polish`]).
    polished: Vec<f64>,
    /// Damper rows `a_k` (row-major, `max_dampers × dof`, unit norm) of `a_k·q̇ ≥ b_k`.
    damper_a: Vec<f64>,
    damper_b: Vec<f64>,
    /// (urgency score, pair index) of the selected pairs, most urgent first.
    selected: Vec<(f64, usize)>,
    /// Damper slots of the largest QP and of the fallback: `max_dampers` plus one per enabled
    /// margin.
    slots: usize,
    /// Per slot: what the row keeps apart, and `‖g‖`, the norm of its gradient before it was
    /// scaled to a unit row (m/rad; 1 for the elbow), which turns a shortfall along the unit
    /// row back into m/s (rad/s).
    slot_class: Vec<RowClass>,
    slot_norm: Vec<f64>,
    /// The least-violation problem over `[q̇; t_1..t_slots]`: the same rows, row `k` relaxed
    /// by its own shortfall `t_k ≥ 0`, whose square costs its class's weight (see
    /// [`RowClass::weight`]).
    fallback: Option<DefaultSolver<f64>>,
    fallback_a: Vec<f64>,
    fallback_b: Vec<f64>,
    fallback_q: Vec<f64>,
    /// Diagonal of the fallback's cost: 1 per joint, then each shortfall's weight.
    fallback_p: Vec<f64>,
    /// The exact solver of both problems (clarabel above is its backup), and the dense data
    /// of the least-violation problem over `[q̇; t]` (weights, target, box, rows, solution).
    /// `lv_w[..dof]` stays 1: the main QP's weights too.
    active_set: DenseQp,
    lv_w: Vec<f64>,
    lv_c: Vec<f64>,
    lv_lo: Vec<f64>,
    lv_hi: Vec<f64>,
    lv_rows: Vec<f64>,
    lv_x: Vec<f64>,
}

/// What a damper row keeps apart: sets the weight of its shortfall in the least-violation
/// fallback, so that a row no command can meet (a person closing in on a link the joints can
/// hardly move) does not spend another row's margin.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum RowClass {
    /// Elbow margin or base column: hard unless the obstacles fall short by more than
    /// [`MARGIN_YIELD_SHORTFALL`].
    Margin,
    /// The table, a static box, or the arm itself: exactly known geometry, and a real
    /// collision when crossed.
    Fixed,
    /// A person.
    Human,
}

impl RowClass {
    /// Cost of a shortfall of 1 m/s (rad/s for the elbow) in the least-violation fallback,
    /// against 1 for 1 rad/s of departure from `q̇_des` on one joint. The fixed geometry
    /// outweighs the person by 100: pinned between a person and the table, the arm falls short
    /// of the table's damper by about 1 % of what it falls short of the person's.
    fn weight(self) -> f64 {
        match self {
            RowClass::Margin => 1e6,
            RowClass::Fixed => 1e8,
            RowClass::Human => 1e6,
        }
    }
}

impl std::fmt::Debug for SafetyFilter {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("SafetyFilter")
            .field("config", &self.config)
            .field("dof", &self.dof)
            .field("rows", &self.rows)
            .finish_non_exhaustive()
    }
}

/// Largest speed `v ≥ 0` (per s) with `v·dt + v²/(2·a_max) ≤ room`: after a tick at `v` the
/// joint can still stop within `room` at `a_max`. 0 when `room ≤ 0`, `inf` when unbounded.
fn braking_speed(room: f64, a_max: f64, dt: f64) -> f64 {
    if room.is_nan() || room <= 0.0 {
        0.0
    } else if room.is_infinite() {
        f64::INFINITY
    } else {
        // = a·(√(dt² + 2·room/a) − dt), written without the cancellation.
        2.0 * room / (dt + (dt * dt + 2.0 * room / a_max).sqrt())
    }
}

/// The safe stop for joint `j`: `v_prev` decelerated towards 0 by `a_max·dt`, then clamped into
/// the velocity limit and the one-tick position bounds (never past a limit). Non-finite inputs
/// give 0.
fn safe_stop_joint(model: &RobotModel, j: usize, q: f64, v_prev: f64, a_max: f64, dt: f64) -> f64 {
    if !(v_prev.is_finite() && dt.is_finite() && dt > 0.0) {
        return 0.0;
    }
    let dv = a_max * dt;
    let mut v = if v_prev > dv {
        v_prev - dv
    } else if v_prev < -dv {
        v_prev + dv
    } else {
        0.0
    };
    if let Some(&vmax) = model.velocity_limits().get(j) {
        v = v.clamp(-vmax, vmax);
    }
    if q.is_finite()
        && let (Some(&lower), Some(&upper)) =
            (model.lower_limits().get(j), model.upper_limits().get(j))
    {
        let hi = if q <= upper { (upper - q) / dt } else { 0.0 };
        let lo = if q >= lower { (lower - q) / dt } else { 0.0 };
        v = v.clamp(lo.min(hi), hi);
    }
    if v.is_finite() { v } else { 0.0 }
}

/// Damper slots of the smaller QPs a filter also builds (besides the one with every slot). An
/// interior-point iteration costs with every row, used or not: most ticks have a handful of
/// rows, and the smallest QP that holds them is solved.
const QP_TIER_SLOTS: [usize; 2] = [4, 8];

/// Worst shortfall of a pair's damper (m/s) above which the least-violation fallback lets the
/// margins yield as well: a person about to be hit matters more than the elbow margin. In the
/// simulated `singularity` scenario hard margins let a person reach the stretched arm (3
/// contacts); in `default` this keeps |q3| above the 0.2 rad margin and every contact away.
const MARGIN_YIELD_SHORTFALL: f64 = 0.02;
/// Obstacle velocity for a static scene: zero for every pair (base frame, m/s).
pub fn static_obstacles(_pair: &PairDistance) -> Vector3<f64> {
    Vector3::zeros()
}
