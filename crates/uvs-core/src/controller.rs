//! The controller: one tick composes calibration, the target filter, the virtual mass, IK and
//! the QP safety filter under its supervisor modes ([`Mode`]).
//!
//! ```text
//! camera frame ─► EE marker ─► OnlineCalibrator ─► base_T_cam
//!              └► target corners ─► TargetEkf (cam) ─► target in base
//! skeleton ─► HumanModel capsules ─┐
//! q_cmd ─► FK ─► DistanceQuery ◄───┴── table, boxes
//! mode ─► mass target (target / exploration waypoint / hold) ─► VirtualMass (eqs. 13–21)
//!      ─► DLS velocity step towards the mass pose ─► SafetyFilter (QP) ─► q̇, q_cmd
//! ```
//!
//! Pure: no clock (time comes in the input), no I/O, and no allocation per tick in uvs code
//! (clarabel allocates once per QP solve, see [`crate::safety`]; a camera frame that triggers a
//! calibration re-estimation costs up to about a millisecond, see [`crate::calibration`]).
//!
//! **Which configuration.** The command integrator `q_cmd` is the reference: FK, distances, IK
//! and the safety filter run at `q_cmd`, so the command is smooth. Its distances describe the
//! arm only while the arm follows, so the filter brakes `q_cmd` before it runs more than a
//! following window ahead of the measured `q` ([`FOLLOWING_WINDOW_RAD`]). The measured `q` also feeds the joint history
//! that pairs camera frames for calibration (what the camera saw is where the arm *was*),
//! initialises `q_cmd` on the first tick, and its distance to `q_cmd` is reported as the
//! tracking error.
//!
//! **Modes.** `Uncalibrated`/`Calibrating`: the mass follows the exploration waypoints around
//! the flange's first pose (recalibrations return there first); `Tracking`: the target (mapped to
//! base with the calibration); `Suspect`: hold
//! (never chase a target whose base position is in doubt); `Recalibrating`: a new exploration;
//! `Holding`: the target is lost, decelerate and hold; `Stopped`: a person is inside the
//! protective distance: the target is ignored and the mass only answers the repulsive fields,
//! so the arm comes to rest or gives way to a person who keeps coming (a frozen arm would be
//! walked into), until the person is back beyond the protective distance plus a hysteresis.
//!
//! **Never NaN.** Every input is checked; a tick with bad input (or any internal failure) is a
//! fault: the command decelerates to rest within the limits and the fault is reported. Before
//! the first valid joint reading there is no command at all ([`Tick::command`] is `None`): a
//! command integrated from anything but the arm's own pose would send it elsewhere.
//!
//! **People are never forgotten.** A skeleton with untracked joints still gives capsules for
//! the whole body (bridged from the last frame or bounded by tracked neighbours, see
//! [`crate::human`]); a person who cannot be placed at all stops the arm, as one inside the
//! protective distance does.

use crate::calibration::{Adoption, ReestimationJob};
use crate::calibration::{
    CalibrationError, CalibrationState, CalibrationUpdate, CalibratorConfig, Exploration,
    ExplorationConfig, ExplorationStatus, JointHistory, MAX_MARKER_POINTS, MarkerModel,
    MarkerObservation, OnlineCalibrator, WorkspaceBox,
};
use crate::distance::{
    DistanceError, DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, ObstacleShape,
    PairDistance, PairOther,
};
use crate::ekf::{
    EkfError, TargetEkf, TargetEkfConfig, TargetEstimate, TargetMeasurement, TrackStatus,
    UpdateReport,
};
use crate::human::{HumanError, HumanModel, MAX_SEGMENTS, PersonTrack};
use crate::ik::{IkError, IkSettings, IkSolver, IkStatus, StepReport};
use crate::impedance::{Forces, ImpedanceConfig, ImpedanceError, RobotState, VirtualMass};
use crate::kinematics::Kinematics;
use crate::robot::{Capsule, RobotModel};
use crate::safety::{
    ColumnMargin, DamperDistances, FilterInput, FilterReport, JointMargin, MeasuredJoints,
    SafetyError, SafetyFilter, SafetyFilterConfig, SingularMargin,
};
use crate::so3;
use crate::stereo::{StereoPixels, StereoRig};
use nalgebra::{Isometry3, Matrix6xX, Point3, Unit, UnitQuaternion, Vector2, Vector3, Vector6};
use thiserror::Error;

/// Bad configuration of the controller (a tick never fails: see [`Fault`]).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum ControllerError {
    /// A controller setting is out of range.
    #[error("controller config `{key}` = {value} is invalid: expected {expected}")]
    BadConfig {
        /// Config key.
        key: &'static str,
        /// Value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// The impedance config is invalid.
    #[error(transparent)]
    Impedance(#[from] ImpedanceError),
    /// The IK config is invalid.
    #[error(transparent)]
    Ik(#[from] IkError),
    /// The distance config is invalid.
    #[error(transparent)]
    Distance(#[from] DistanceError),
    /// The safety filter config is invalid.
    #[error(transparent)]
    Safety(#[from] SafetyError),
    /// The target filter config is invalid.
    #[error(transparent)]
    Ekf(#[from] EkfError),
    /// The calibration config is invalid.
    #[error(transparent)]
    Calibration(#[from] CalibrationError),
    /// The human model is invalid.
    #[error(transparent)]
    Human(#[from] HumanError),
}

/// The controller's default following window (rad): a joint's command is braked before it runs
/// more than this far ahead of the measured joint (a joint that stalls at once overshoots by
/// its braking distance at the acceleration limit, 0.11 rad from 1.5 rad/s). The distances and margins are evaluated at
/// the command. Without a window the simulated TX90's shoulder (166 N·m) could not follow the
/// commanded motion and fell 0.29 rad behind (`default` scenario), and where the filter saw
/// 11 cm of table clearance the arm had 2 mm (`stress`). With the simulated motors' lag of
/// about 0.02 s per rad/s it leaves steady commands up to 2.5 rad/s alone.
pub const FOLLOWING_WINDOW_RAD: f64 = 0.05;

/// Time constant of the low-pass on the encoder velocities the following window uses (s).
const ENCODER_VELOCITY_TIME_CONSTANT_S: f64 = 0.005;

/// Everything the controller is tuned by. Defaults in [`Default`].
#[derive(Debug, Clone)]
pub struct ControllerConfig {
    /// Control period (s). Default 0.001.
    pub dt_s: f64,
    /// Virtual mass and potential fields.
    pub impedance: ImpedanceConfig,
    /// Damping and weights of the differential IK step.
    pub ik: IkSettings,
    /// Gain of the IK step on the flange-to-mass position error (1/s). Default 10.
    pub position_gain_per_s: f64,
    /// Gain of the IK step on the flange-to-mass rotation error (1/s). Default 10.
    pub orientation_gain_per_s: f64,
    /// Largest flange speed the IK step asks for (m/s). Default 1.0: faster than a person
    /// walks, slow enough for the safety filter's dampers to brake within the acceleration
    /// limit.
    pub max_flange_speed_m_s: f64,
    /// Largest flange angular speed the IK step asks for (rad/s). Default 2.0.
    pub max_flange_rate_rad_s: f64,
    /// Which pairs the distance query reports (its influence must cover the fields' and the
    /// filter's thresholds; it is raised to them if smaller).
    pub distance: DistanceSettings,
    /// The QP safety filter (`kind = None` is the paper's behaviour). The default (the TX90's;
    /// [`Self::for_model`] adapts it to another arm) adds, to
    /// [`SafetyFilterConfig::default`], the elbow margin on the TX90's q3 (`|q3| ≥ 0.2 rad`,
    /// damper from 0.6 rad at 0.5 rad/s) and the base-column margin on the flange (radius
    /// `impedance.base_radius_m`, `d_s` 0.02 m, `d_i` 0.15 m): the potential fields act on the
    /// virtual mass, which the flange may not reach, and these rows hold for the flange itself;
    /// and the following window ([`FOLLOWING_WINDOW_RAD`]).
    pub safety: SafetyFilterConfig,
    /// Height of the table top in the base frame (m); `None`: no table.
    pub table_height_m: Option<f64>,
    /// Links below this index stand on the table by construction and are left out of the
    /// table field and the table clearance: the base, and the shoulder housing that turns about
    /// the vertical J1 axis (its height never changes). Default 2 (TX90; another arm's from
    /// [`RobotModel::height_fixed_links`], [`Self::for_model`]). The safety filter
    /// leaves them out by itself (their distance has no joint gradient).
    pub table_ignored_links: usize,
    /// Static boxes in the cell: (pose of the centre in base, half extents in m).
    pub static_boxes: Vec<(Isometry3<f64>, Vector3<f64>)>,
    /// Skeleton layout and body radii.
    pub human: HumanModel,
    /// Most people tracked at once. Default 2 (a Kinect tracks two skeletons fully). A frame
    /// with more people than this cannot be watched whole: the arm stops (mode `Stopped`) while
    /// it lasts.
    pub max_people: usize,
    /// A person closer than this to any robot link stops the arm (m). Default 0.10.
    pub protective_distance_m: f64,
    /// The arm resumes once every person is beyond their protective separation plus this (m).
    /// Default 0.10.
    pub resume_hysteresis_m: f64,
    /// Speed and separation: the protective separation of each close pair of a robot link and
    /// a person is `protective_distance_m + (v_h + v_r)·reaction_time_s + v_r²/(2·a)`, with
    /// `v_h` the person's speed towards the link, `v_r` the link point's speed towards the
    /// person (both along the pair's normal, never below 0) and `a` the
    /// `stopping_deceleration_mps2` (ISO/TS 15066's `S_h + S_r + S_s + C`, the intrusion
    /// distance `C` being the protective distance). Closer than that, the arm stops tracking
    /// (mode `Stopped`) before the person is inside the protective distance. Default 0.1 s: a
    /// skeleton frame at 30 Hz and the tracker's filter lag.
    pub reaction_time_s: f64,
    /// Deceleration (m/s²) with which a robot point is assumed to stop in the protective
    /// separation. Default 2.0 m/s², below what the filter's 10 rad/s² joint bound gives at
    /// the TX90's reach.
    pub stopping_deceleration_mps2: f64,
    /// Distance (m, ≥ 0) the flange keeps in front of the target, along the marker's face
    /// normal (its z axis, which faces the robot when a person shows it). The target is usually
    /// in a person's hand: a goal *at* the marker would put the arm inside the hand's
    /// protective distance and stop it. Without an orientation estimate the offset points from
    /// the target towards the flange. Default 0.45 (the arm then sits outside the human field of the hand that holds it).
    pub tracking_standoff_m: f64,
    /// Target filter.
    pub ekf: TargetEkfConfig,
    /// The target marker's corners in its own frame (m), for its orientation; OpenCV's order.
    pub target_corners: [Vector3<f64>; 4],
    /// Online calibration.
    pub calibrator: CalibratorConfig,
    /// The end-effector marker on the flange: its corners in the flange frame. Default: a marker
    /// cube ([`default_ee_marker`]).
    pub ee_marker: MarkerModel,
    /// Exploratory motion while (re)calibrating.
    pub exploration: ExplorationConfig,
    /// A waypoint not reached within this time is skipped (s). Default 3.
    pub waypoint_timeout_s: f64,
    /// An online calibration that no end-effector marker frame has confirmed (frame test
    /// consistent) for this long (s, > 0; infinity: never) is in doubt: a rig moved while the
    /// arm hid the marker would go unnoticed, and the arm would follow the target to the
    /// wrong place. The controller then stops chasing the target (mode `Suspect`) and takes
    /// the arm back to the configuration the first calibration started from, where the rig
    /// saw the marker, until a frame confirms the calibration or the calibrator finds that the
    /// rig moved.
    /// Default 10 s. (In the simulated `default` scenario with 1 ms physics steps the arm hid
    /// the marker from 26 s on, and the rig carried away at 52 s went unnoticed: 0.43 m off.)
    pub verify_timeout_s: f64,
    /// Standard deviation of a detected corner (px), for triangulating the EE marker.
    /// Default 0.3.
    pub pixel_sigma_px: f64,
    /// Length of the joint history (ticks); must cover the camera latency. Default 1000.
    pub joint_history_len: usize,
    /// A fixed, known `base_T_cam`: no online calibration (for cells calibrated beforehand and
    /// for tests of the motion layer). `None` (default): calibrate online.
    pub fixed_base_T_cam: Option<Isometry3<f64>>,
}

fn square_corners(side_m: f64) -> [Vector3<f64>; 4] {
    let h = 0.5 * side_m;
    [
        Vector3::new(-h, h, 0.0),
        Vector3::new(h, h, 0.0),
        Vector3::new(h, -h, 0.0),
        Vector3::new(-h, -h, 0.0),
    ]
}

/// The default end-effector marker: a 90 mm block on the flange, its centre 50 mm along the
/// flange z axis (5 mm clear of the flange), with 80 mm ArUco markers on its five free faces
/// (front, ±x, ±y; see [`MarkerModel::cube`]). Some face is in view of a rig from any direction
/// but from behind the flange. (60 mm markers on a 70 mm block, 1.5–2 m from the rig, were
/// too small for the detector at 640 × 480 in the simulator's rendered mode: seen in too few
/// poses for the pairs to spread, no calibration in 20 s.)
pub fn default_ee_marker() -> MarkerModel {
    #[allow(clippy::expect_used)]
    MarkerModel::cube(0.09, 0.08, &Isometry3::translation(0.0, 0.0, 0.05))
        .expect("a 60 mm marker on a 70 mm block at a finite pose is a valid marker")
}

/// The TX90's wrist margin (rad): the QP keeps `|q5|` at or above it
/// ([`SafetyFilterConfig::wrist_margin`]).
pub const WRIST_SECURITY_RAD: f64 = 0.05;

impl Default for ControllerConfig {
    fn default() -> Self {
        Self {
            dt_s: 0.001,
            impedance: ImpedanceConfig::default(),
            ik: IkSettings::default(),
            // The flange's pull towards the mass, on top of the mass's own velocity. At 30/s a
            // 10 mm lag asked for 0.3 m/s at once, far beyond the 10 rad/s² the safety filter
            // allows, so the filter clipped nearly every tick and the clipping became lag and
            // overshoot (the flange travelled 2.2× the goal's path in `track`). At 10/s the
            // demand stays within the bound: steady RMS over seeds 1–5 of `track` 51 → 27 mm
            // together with the person's field and the orientation filter below (the tracking
            // study, `cargo run --release -p uvs-sim --example tracking`).
            position_gain_per_s: 10.0,
            orientation_gain_per_s: 10.0,
            max_flange_speed_m_s: 1.0,
            max_flange_rate_rad_s: 2.0,
            distance: DistanceSettings::default(),
            safety: SafetyFilterConfig {
                elbow_margin: Some(JointMargin {
                    joint: 2,
                    security_rad: 0.2,
                    influence_rad: 0.6,
                    gain_radps: 0.5,
                }),
                // The wrist singularity q5 = 0, where q4 and q6 align: a hard margin as for
                // the elbow (the impedance's wrist field alone let q5 pass 0 in
                // `self-collision`, `stress` and `human-avoid`). Narrower than the elbow's: near
                // it the flange's orientation is what is given up, not its reach.
                wrist_margin: Some(JointMargin {
                    joint: 4,
                    security_rad: WRIST_SECURITY_RAD,
                    influence_rad: 0.2,
                    gain_radps: 0.5,
                }),
                base_column: Some(ColumnMargin {
                    radius_m: ImpedanceConfig::default().base_radius_m,
                    distances: DamperDistances {
                        security_m: 0.02,
                        influence_m: 0.15,
                    },
                }),
                following_window_rad: Some(FOLLOWING_WINDOW_RAD),
                ..SafetyFilterConfig::default()
            },
            table_height_m: Some(0.0),
            table_ignored_links: 2,
            static_boxes: Vec::new(),
            human: HumanModel::default(),
            max_people: 2,
            protective_distance_m: 0.10,
            resume_hysteresis_m: 0.10,
            reaction_time_s: 0.1,
            stopping_deceleration_mps2: 2.0,
            tracking_standoff_m: 0.45,
            ekf: TargetEkfConfig::default(),
            target_corners: square_corners(0.08),
            calibrator: CalibratorConfig::default(),
            ee_marker: default_ee_marker(),
            exploration: ExplorationConfig::default(),
            waypoint_timeout_s: 3.0,
            verify_timeout_s: 10.0,
            pixel_sigma_px: 0.3,
            joint_history_len: 1000,
            fixed_base_T_cam: None,
        }
    }
}

impl ControllerConfig {
    /// These settings with their arm-specific parts derived from `model`, for an arm other
    /// than the TX90 the defaults are written for: no named elbow or wrist joint (neither the
    /// QP's elbow margin nor the impedance's elbow and wrist fields: another arm's q3 and q5
    /// are not its singularities, and a Panda at its home posture has both at 0) but the
    /// singular-value margin on the tip Jacobian (the one set, else
    /// [`SingularMargin::default`]; arms of 6 joints or more); the base column as wide as the
    /// capsules of the links that stand on the table (about the base z axis, at the zero
    /// configuration); those links ([`RobotModel::height_fixed_links`]) left out of the table
    /// field.
    pub fn for_model(mut self, model: &RobotModel) -> Self {
        self.safety.elbow_margin = None;
        self.safety.wrist_margin = None;
        self.impedance.elbow_joint = None;
        self.impedance.wrist_joint = None;
        if model.dof() < 6 {
            self.safety.singular_margin = None;
        } else if self.safety.singular_margin.is_none() {
            self.safety.singular_margin = Some(SingularMargin::default());
        }
        self.table_ignored_links = model.height_fixed_links();
        let mut kin = Kinematics::new(model);
        kin.forward_unchecked(model, &vec![0.0; model.dof()]);
        let radius = model
            .links()
            .iter()
            .zip(kin.link_poses())
            .take(self.table_ignored_links)
            .flat_map(|(link, pose)| {
                link.capsules.iter().flat_map(move |c| {
                    [c.a, c.b].map(|p| {
                        let p = pose * Point3::from(p);
                        p.x.hypot(p.y) + c.radius
                    })
                })
            })
            .fold(0.0, f64::max);
        self.impedance.base_radius_m = radius;
        if let Some(c) = &mut self.safety.base_column {
            c.radius_m = radius;
        }
        // The box a calibration must map accurately, scaled with the arm's reach.
        let reach = RobotModel::tx90().reach_bound();
        if reach > 0.0 {
            self.calibrator.workspace =
                WorkspaceBox::TX90_FRONT.scaled(model.reach_bound() / reach);
        }
        self
    }

    /// Check the controller's own settings (the parts check theirs when built).
    pub fn validate(&self) -> Result<(), ControllerError> {
        let positive = [
            ("dt_s", self.dt_s),
            ("position_gain_per_s", self.position_gain_per_s),
            ("orientation_gain_per_s", self.orientation_gain_per_s),
            ("max_flange_speed_m_s", self.max_flange_speed_m_s),
            ("max_flange_rate_rad_s", self.max_flange_rate_rad_s),
            ("waypoint_timeout_s", self.waypoint_timeout_s),
            ("pixel_sigma_px", self.pixel_sigma_px),
            (
                "stopping_deceleration_mps2",
                self.stopping_deceleration_mps2,
            ),
        ];
        for (key, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(ControllerError::BadConfig {
                    key,
                    value,
                    expected: "a positive finite number",
                });
            }
        }
        if self.verify_timeout_s.is_nan() || self.verify_timeout_s <= 0.0 {
            return Err(ControllerError::BadConfig {
                key: "verify_timeout_s",
                value: self.verify_timeout_s,
                expected: "a positive time (s; infinity: never)",
            });
        }
        for (key, value) in [
            ("protective_distance_m", self.protective_distance_m),
            ("resume_hysteresis_m", self.resume_hysteresis_m),
            ("tracking_standoff_m", self.tracking_standoff_m),
            ("reaction_time_s", self.reaction_time_s),
        ] {
            if !(value.is_finite() && value >= 0.0) {
                return Err(ControllerError::BadConfig {
                    key,
                    value,
                    expected: "a finite distance >= 0",
                });
            }
        }
        if let Some(h) = self.table_height_m
            && !h.is_finite()
        {
            return Err(ControllerError::BadConfig {
                key: "table_height_m",
                value: h,
                expected: "a finite height",
            });
        }
        if self.joint_history_len < 2 {
            return Err(ControllerError::BadConfig {
                key: "joint_history_len",
                value: self.joint_history_len as f64,
                expected: "at least 2 ticks",
            });
        }
        if self
            .target_corners
            .iter()
            .any(|c| !c.iter().all(|v| v.is_finite()))
        {
            return Err(ControllerError::BadConfig {
                key: "target_corners",
                value: f64::NAN,
                expected: "finite corner coordinates",
            });
        }
        Ok(())
    }
}

/// Gains of the α-β filter on the people's capsule centres (per skeleton frame): velocity noise
/// about 0.18·σ/Δt (0.1 m/s for the Kinect's 3 cm at 30 Hz), velocity settling in about
/// 1/β ≈ 7 frames (0.2 s).
const PEOPLE_ALPHA: f64 = 0.5;
const PEOPLE_BETA: f64 = 0.15;

/// A recalibration's return to the home configuration ends within this joint distance (rad).
const HOME_TOLERANCE_RAD: f64 = 0.02;
/// Gain (1/s) and speed (fraction of each joint's limit) of that return.
const HOME_GAIN_PER_S: f64 = 2.0;
const HOME_SPEED_FRACTION: f64 = 0.3;

/// An exploration holding for the frames that accept its estimate, with the marker unseen for
/// this long (s), sends the arm back to the joint configuration at which the cameras last saw
/// it (and, not seeing it there either, starts the exploration over from home). Longer than a
/// frame's dropout, shorter than a waypoint's timeout. Without it an arm
/// that a person had pushed out of view held where no frame could come, and never
/// recalibrated (seeds 76 and 162 of `stress-random`; in 16 of its first 1,000 cells the first
/// rig move was never recalibrated).
const SEARCH_AFTER_S: f64 = 1.0;
/// A pattern that ended without a calibration is followed by one this much wider per round…
const PATTERN_GROWTH: f64 = 0.25;
/// …up to this many times the configured size…
const MAX_PATTERN_SCALE: f64 = 1.75;
/// …centred where the cameras saw the marker, once they saw it in this many frames.
const MIN_SIGHTINGS_FOR_CENTRE: usize = 10;
/// A (re)calibration still exploring after this long (s) reports why
/// ([`Diagnostics::calibration_stall`]): the 20 s the recalibration promises.
pub const STALL_AFTER_S: f64 = 20.0;

/// Why a calibration has not finished [`STALL_AFTER_S`] after it began; reported in
/// [`Diagnostics::calibration_stall`] until it finishes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum CalibrationStall {
    /// The cameras saw the end-effector marker in under a fifth of the frames (the share
    /// given): where the arm explores, the rig cannot see the marker. Aim the rig at the arm.
    MarkerRarelySeen {
        /// Share of the frames since the calibration began that showed the marker.
        seen_fraction: f64,
    },
    /// The marker was seen, but the pairs do not yet span enough space or orientations.
    PairsNotSpread {
        /// The pairs' spread along their thinnest axis (m).
        spread_m: f64,
        /// Their orientation spread (rad).
        rotation_spread_rad: f64,
    },
    /// The pairs are well spread and the estimate consistent, but it would map the workspace
    /// less accurately than the calibrator requires: the arm explores on, in wider patterns.
    EstimateImprecise {
        /// The last candidate's predicted workspace error (m).
        predicted_error_m: f64,
        /// The calibrator's limit (m).
        limit_m: f64,
    },
    /// The pairs are well spread, but no estimate has passed its checks (consistent fit,
    /// stable halves, confirming frames): the rig may still be moving, or the marker model
    /// does not match the marker.
    EstimateNotAccepted,
}

impl CalibrationStall {
    /// A short name (`marker_rarely_seen`, `pairs_not_spread`, `estimate_imprecise`,
    /// `estimate_not_accepted`).
    pub fn name(&self) -> &'static str {
        match self {
            Self::MarkerRarelySeen { .. } => "marker_rarely_seen",
            Self::PairsNotSpread { .. } => "pairs_not_spread",
            Self::EstimateImprecise { .. } => "estimate_imprecise",
            Self::EstimateNotAccepted => "estimate_not_accepted",
        }
    }
}

impl std::fmt::Display for CalibrationStall {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Self::MarkerRarelySeen { seen_fraction } => write!(
                f,
                "the cameras saw the end-effector marker in {:.0} % of the frames: aim the rig at the arm",
                100.0 * seen_fraction
            ),
            Self::PairsNotSpread {
                spread_m,
                rotation_spread_rad,
            } => write!(
                f,
                "the pairs span {:.0} mm along their thinnest axis and {:.2} rad of orientation, \
                 not yet enough",
                1e3 * spread_m,
                rotation_spread_rad
            ),
            Self::EstimateImprecise {
                predicted_error_m,
                limit_m,
            } => write!(
                f,
                "the estimate would map the workspace to {:.1} mm, more than the {:.1} mm \
                 required: exploring wider",
                1e3 * predicted_error_m,
                1e3 * limit_m
            ),
            Self::EstimateNotAccepted => write!(
                f,
                "the pairs are well spread but no estimate passed its checks (is the rig still \
                 moving, or the marker not the one configured?)"
            ),
        }
    }
}

/// The supervisor's mode.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Mode {
    /// No calibration pair yet; exploring.
    Uncalibrated,
    /// Collecting calibration pairs with a small exploratory motion.
    Calibrating,
    /// Following the target.
    Tracking,
    /// The calibration is in doubt: its residuals jumped (holding), or no marker frame has
    /// confirmed it for [`ControllerConfig::verify_timeout_s`] (back to the calibration's
    /// configuration to look). Not chasing the target.
    Suspect,
    /// The rig moved: exploring again for a new calibration.
    Recalibrating,
    /// The target is lost: decelerated, holding.
    Holding,
    /// A person is inside the protective distance: stopped.
    Stopped,
}

impl Mode {
    /// Every mode, in the order of the supervisor's diagram.
    pub const ALL: [Mode; 7] = [
        Self::Uncalibrated,
        Self::Calibrating,
        Self::Tracking,
        Self::Suspect,
        Self::Recalibrating,
        Self::Holding,
        Self::Stopped,
    ];

    /// The mode with this [`Self::name`].
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|m| m.name() == name)
    }

    /// Lower-case name, for logs.
    pub fn name(self) -> &'static str {
        match self {
            Self::Uncalibrated => "uncalibrated",
            Self::Calibrating => "calibrating",
            Self::Tracking => "tracking",
            Self::Suspect => "suspect",
            Self::Recalibrating => "recalibrating",
            Self::Holding => "holding",
            Self::Stopped => "stopped",
        }
    }
}

/// Why a tick fell back to the safe stop.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fault {
    /// The measured joint state has the wrong length or a non-finite value.
    BadJointState,
    /// The tick time is not finite or went backwards.
    BadTime,
    /// A skeleton had the wrong joint count for the layout: that person cannot be placed (the
    /// arm stops for them, see [`Diagnostics::unplaced_people`]). Untracked (non-finite) joints
    /// are not a fault.
    BadSkeleton,
    /// The distance query failed.
    Distances,
    /// The IK step or the virtual mass failed.
    Motion,
    /// The safety filter reported an error (its safe stop was used).
    SafetyFilter,
    /// The robot cannot be moved now ([`Controller::step_halted`]; the reason is in
    /// [`Diagnostics::halt`]): the command holds the reported joints.
    RobotHalted,
}

/// Why the robot cannot be moved (the link to a real controller says so, see
/// [`Controller::step_halted`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Halt {
    /// The robot controller's emergency stop is engaged.
    EStopped,
    /// The robot controller reports an error.
    RobotError,
    /// The robot controller says motion is not possible (drives off, manual mode, ...).
    MotionNotPossible,
    /// No fresh joint state from the robot (its timeout ran out).
    StaleState,
    /// The link to the robot controller is down.
    LinkDown,
    /// The joint state from the robot was invalid (not finite, out of range, time backwards).
    BadFeedback,
    /// The control loop overran its period several times in a row.
    Overruns,
}

impl Halt {
    /// Lower-case name, for logs.
    pub fn name(self) -> &'static str {
        match self {
            Self::EStopped => "e_stopped",
            Self::RobotError => "robot_error",
            Self::MotionNotPossible => "motion_not_possible",
            Self::StaleState => "stale_state",
            Self::LinkDown => "link_down",
            Self::BadFeedback => "bad_feedback",
            Self::Overruns => "overruns",
        }
    }
}

/// One camera frame: pixels of the target marker's and the end-effector marker's corners in
/// each image (`None`: not detected there), raw (distorted), with the capture time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CameraFrame {
    /// Capture time (s), on the controller's clock.
    pub t_capture_s: f64,
    /// Target marker corners in the left image (OpenCV order).
    pub target_left: [Option<Vector2<f64>>; 4],
    /// Target marker corners in the right image.
    pub target_right: [Option<Vector2<f64>>; 4],
    /// End-effector marker corners in the left image, in the order of `ee_marker`'s points
    /// (for a marker cube: face `k`'s corners at `4k..4k + 4`); slots past the model's points
    /// are ignored.
    pub marker_left: [Option<Vector2<f64>>; MAX_MARKER_POINTS],
    /// End-effector marker corners in the right image.
    pub marker_right: [Option<Vector2<f64>>; MAX_MARKER_POINTS],
}

impl Default for CameraFrame {
    fn default() -> Self {
        Self {
            t_capture_s: 0.0,
            target_left: [None; 4],
            target_right: [None; 4],
            marker_left: [None; MAX_MARKER_POINTS],
            marker_right: [None; MAX_MARKER_POINTS],
        }
    }
}

/// One skeleton frame: the joints (base frame, m) of every tracked person.
#[derive(Debug, Clone, Copy)]
pub struct SkeletonFrame<'a> {
    /// Capture time (s).
    pub t_capture_s: f64,
    /// One joint slice per person, in the layout of `ControllerConfig::human`.
    pub people: &'a [&'a [Vector3<f64>]],
}

/// One tick's input.
#[derive(Debug, Clone, Copy)]
pub struct TickInput<'a> {
    /// Time of this tick (s).
    pub t_s: f64,
    /// Measured joint positions (rad).
    pub q: &'a [f64],
    /// A camera frame that arrived since the last tick.
    pub camera: Option<&'a CameraFrame>,
    /// A skeleton frame that arrived since the last tick (the last one stays in force until
    /// the next).
    pub skeleton: Option<SkeletonFrame<'a>>,
}

/// Everything the controller did in one tick (for the log).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diagnostics {
    /// Tick time (s).
    pub t_s: f64,
    /// Supervisor mode.
    pub mode: Mode,
    /// Calibrator state.
    pub calibration: CalibrationState,
    /// Current `base_T_cam` (estimate or fixed).
    pub base_T_cam: Option<Isometry3<f64>>,
    /// The estimate's 1-σ uncertainty: the camera position (mm) and the rotation (deg) about the
    /// base axes (`None`: no estimate, or a fixed `base_T_cam`).
    pub base_T_cam_std: Option<(Vector3<f64>, Vector3<f64>)>,
    /// The calibration outcome of this tick's camera frame.
    pub calibration_update: Option<CalibrationUpdate>,
    /// A deferred re-estimation adopted since the previous tick
    /// ([`Controller::adopt_calibration_job`]).
    pub calibration_adopted: Option<Adoption>,
    /// The target filter's outcome of this tick's camera frame.
    pub target_update: Option<UpdateReport>,
    /// The filtered target (left-camera frame).
    pub target_cam: Option<TargetEstimate>,
    /// The target in base (m, m/s), when calibrated.
    pub target_base: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Where the mass was sent this tick (target, waypoint or hold point, base frame).
    pub mass_goal: Vector3<f64>,
    /// In `Tracking`, the target's estimated face normal (base frame, unit) that the goal
    /// stands off along; `None` in other modes and while the filter has no orientation.
    pub goal_normal: Option<Vector3<f64>>,
    /// The virtual mass after the tick.
    pub mass: VirtualMass,
    /// Every force.
    pub forces: Forces,
    /// The IK step.
    pub ik: StepReport,
    /// The safety filter.
    pub filter: FilterReport,
    /// Flange pose at `q_cmd` before the step.
    pub flange: Isometry3<f64>,
    /// Smallest robot–person distance (m; +inf if nobody is near).
    pub min_human_distance_m: f64,
    /// Smallest robot–table distance (m; +inf if none near).
    pub min_table_distance_m: f64,
    /// Smallest link–link distance (m; +inf if none near).
    pub min_self_distance_m: f64,
    /// Largest |q_measured − q_cmd| over the joints (rad).
    pub tracking_error_rad: f64,
    /// Distance pairs reported this tick.
    pub pairs: usize,
    /// Joints the latest skeleton frame did not track, over every person in it (their capsules
    /// are bridged or bounded, see [`crate::human`]).
    pub untracked_joints: usize,
    /// People of the latest skeleton frame who could not be placed at all (every joint lost
    /// for too long, a skeleton of the wrong layout, more people than `max_people`): the arm
    /// stops while there are any.
    pub unplaced_people: usize,
    /// A fault, if the tick fell back to the safe stop (or, before the first valid joint
    /// reading, gave no command).
    pub fault: Option<Fault>,
    /// Why the robot could not be moved this tick ([`Controller::step_halted`]).
    pub halt: Option<Halt>,
    /// Why the calibration in progress has not finished [`STALL_AFTER_S`] after it began
    /// (`None`: calibrated, or not yet that long).
    pub calibration_stall: Option<CalibrationStall>,
    /// How far the closest person is inside the protective separation that their and the
    /// arm's speeds call for (m; negative: outside it; −∞: nobody near). Positive stops the
    /// arm ([`ControllerConfig::reaction_time_s`]).
    pub separation_shortfall_m: f64,
}

impl Diagnostics {
    /// The tracking goal the mass was sent to, in `Tracking` (`mass_goal`); `None` in the other
    /// modes, where `mass_goal` is a waypoint or a hold point.
    pub fn tracking_goal(&self) -> Option<Vector3<f64>> {
        (self.mode == Mode::Tracking).then_some(self.mass_goal)
    }
}

/// The controller. Build with [`Controller::new`], then call [`Controller::step`] every tick.
pub struct Controller {
    config: ControllerConfig,
    model: RobotModel,
    rig: StereoRig,
    kin: Kinematics,
    ik: IkSolver,
    distances: DistanceQuery,
    filter: SafetyFilter,
    ekf: TargetEkf,
    calibrator: OnlineCalibrator,
    history: JointHistory,
    /// The previous encoder reading and its time, and the velocity they give.
    q_measured_prev: Vec<f64>,
    q_measured_t_s: Option<f64>,
    qdot_measured: Vec<f64>,
    exploration: Option<Exploration>,
    /// Where the first exploration started; every later one starts there too.
    exploration_home: Option<Isometry3<f64>>,
    /// A recalibration or a verification is taking the arm back to `q_home` (joint space), or
    /// a search to `q_seen`.
    homing: bool,
    /// The return is a search: to `q_seen`, where the cameras last saw the marker.
    searching: bool,
    /// The commanded joints when a frame last showed the marker, and that frame's time (s).
    q_seen: Vec<f64>,
    seen_s: f64,
    /// A search was made since the marker was last seen (one per loss; a second loss starts
    /// the exploration over from home), and when it arrived (s).
    searched: bool,
    search_ended_s: f64,
    /// The calibration in progress (calibrator not `Calibrated` or `Suspect`): when it began,
    /// its frames and those that showed the marker, the sum of the flange positions at them,
    /// and the patterns explored since.
    calibrating: bool,
    session_s: f64,
    session_frames: usize,
    session_seen: usize,
    seen_sum: Vector3<f64>,
    pattern_round: u32,
    stall: Option<CalibrationStall>,
    /// What the last [`Self::adopt_calibration_job`] did, for the next tick's diagnostics.
    adopted: Option<Adoption>,
    /// Capture time of the last marker frame that confirmed the calibration (s).
    verified_s: f64,
    /// The calibration is in doubt for want of confirmation ([`ControllerConfig::verify_timeout_s`]).
    verifying: bool,
    /// The joint configuration the first exploration started from.
    q_home: Vec<f64>,
    /// The exploration waypoint last checked for reachability, and the IK scratch for it.
    probed_waypoint: Option<usize>,
    q_probe: Vec<f64>,
    /// Point Jacobian scratch of the protective separation.
    separation_jacobian: Matrix6xX<f64>,
    waypoint_index: usize,
    waypoint_since_s: f64,
    mass: Option<VirtualMass>,
    obstacles: Vec<Obstacle>,
    /// How many of `obstacles` are fixed (table, boxes); the people follow them.
    static_obstacles: usize,
    /// The pairs the potential fields see (without the links standing on the table).
    field_pairs: Vec<PairDistance>,
    /// Obstacle kinds, parallel to `obstacles`.
    kinds: Vec<ObstacleKind>,
    /// Human capsules of the last skeleton frame, and their endpoint velocities.
    people: Vec<Capsule>,
    /// Each tracked person's last tracked joints (by their index in the frame).
    people_tracks: Vec<PersonTrack>,
    people_previous: Vec<Capsule>,
    people_velocity: Vec<Vector3<f64>>,
    people_t_s: f64,
    /// Filtered centre of each person capsule (the α-β filter's position).
    people_centre: Vec<Vector3<f64>>,
    capsule_scratch: [Capsule; MAX_SEGMENTS],
    q_cmd: Vec<f64>,
    qdot_cmd: Vec<f64>,
    qdot_prev: Vec<f64>,
    qdot_ik: Vec<f64>,
    last_t_s: Option<f64>,
    /// `q_cmd` holds a command: set from the first valid joint reading.
    has_command: bool,
    stopped: bool,
    mode: Mode,
    diagnostics: Diagnostics,
}

/// The output of a tick: borrowed from the controller until the next one.
#[derive(Debug, Clone, Copy)]
pub struct Tick<'a> {
    /// The joint command. `None` until the controller has had a valid joint reading: before
    /// that there is nothing to command from (the arm's pose is unknown), and no link or
    /// simulator may act on the tick; `diagnostics.fault` says why.
    pub command: Option<JointCommand<'a>>,
    /// What happened.
    pub diagnostics: &'a Diagnostics,
}

/// A joint command, within the limits and never NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct JointCommand<'a> {
    /// Joint position command (rad), within the position limits.
    pub q_cmd: &'a [f64],
    /// Joint velocity command (rad/s), within the velocity limits.
    pub qdot_cmd: &'a [f64],
}

fn empty_filter_report() -> FilterReport {
    FilterReport {
        status: crate::safety::FilterStatus::Passed,
        active_dampers: 0,
        dropped_dampers: 0,
        uncontrollable_pairs: 0,
        min_distance_m: f64::INFINITY,
        correction_norm: 0.0,
        iterations: 0,
        active_set: false,
        solver_status: None,
        polished: false,
        relaxed_acceleration: false,
        margin_rows: 0,
        damper_shortfall: 0.0,
        margin_shortfall: 0.0,
        solves: 0,
        clarabel_solves: 0,
    }
}

/// The image of a square's centre: the intersection of the imaged diagonals (projective maps
/// keep incidence, so this is exact for a planar square, unlike the mean of the corners).
fn diagonal_centre(c: &[Option<Vector2<f64>>; 4]) -> Option<Vector2<f64>> {
    let [Some(a), Some(b), Some(c), Some(d)] = *c else {
        return None;
    };
    // a + s·(c − a) = b + t·(d − b)
    let (r, s) = (c - a, d - b);
    let det = r.x * (-s.y) - r.y * (-s.x);
    if det.abs() < 1e-12 {
        return None;
    }
    let w = b - a;
    let u = (w.x * (-s.y) - w.y * (-s.x)) / det;
    Some(a + r * u)
}

impl Controller {
    /// A controller for `model` (tip = flange) and the stereo rig `rig` (intrinsics and stereo
    /// extrinsics known; its pose in base is what calibration finds).
    pub fn new(
        model: RobotModel,
        rig: StereoRig,
        mut config: ControllerConfig,
    ) -> Result<Self, ControllerError> {
        config.validate()?;
        config.impedance.validate()?;
        // The distance query must see every pair the fields and the filter act on.
        let needed = [
            config.safety.max_influence_m(),
            config.impedance.table.threshold,
            config.impedance.human.threshold,
            config.impedance.obstacle.threshold,
            config.impedance.self_collision.threshold,
            config.protective_distance_m + config.resume_hysteresis_m,
        ]
        .into_iter()
        .fold(config.distance.influence_m, f64::max);
        config.distance.influence_m = needed;
        let n = model.dof();
        let max_obstacles = 1 + config.static_boxes.len() + config.max_people * MAX_SEGMENTS;
        let people_cap = config.max_people * MAX_SEGMENTS;
        let kin = Kinematics::new(&model);
        let placeholder = Capsule {
            a: Vector3::zeros(),
            b: Vector3::zeros(),
            radius: 0.0,
        };
        let diagnostics = Diagnostics {
            t_s: 0.0,
            mode: Mode::Uncalibrated,
            calibration: CalibrationState::Uncalibrated,
            base_T_cam: config.fixed_base_T_cam,
            base_T_cam_std: None,
            calibration_update: None,
            calibration_adopted: None,
            target_update: None,
            target_cam: None,
            target_base: None,
            mass_goal: Vector3::zeros(),
            goal_normal: None,
            mass: VirtualMass::at_rest(Vector3::zeros(), UnitQuaternion::identity()),
            forces: Forces::default(),
            ik: StepReport {
                sigma_min: 0.0,
                damping: 0.0,
                velocity_scale: 1.0,
                position_limited: false,
            },
            filter: empty_filter_report(),
            flange: Isometry3::identity(),
            min_human_distance_m: f64::INFINITY,
            min_table_distance_m: f64::INFINITY,
            min_self_distance_m: f64::INFINITY,
            tracking_error_rad: 0.0,
            pairs: 0,
            untracked_joints: 0,
            unplaced_people: 0,
            halt: None,
            calibration_stall: None,
            separation_shortfall_m: f64::NEG_INFINITY,
            fault: None,
        };
        let mut obstacles = Vec::with_capacity(max_obstacles);
        obstacles.extend(fixed_obstacles(&config));
        let static_obstacles = obstacles.len();
        let mut kinds = Vec::with_capacity(max_obstacles);
        kinds.extend(obstacles.iter().map(|o| o.kind));
        Ok(Self {
            ik: IkSolver::new(&model, config.ik)?,
            distances: DistanceQuery::new(&model, max_obstacles, config.distance)?,
            filter: SafetyFilter::new(&model, config.safety)?,
            ekf: TargetEkf::new(rig, config.ekf)?,
            calibrator: OnlineCalibrator::new(rig, config.ee_marker, &model, config.calibrator)?,
            history: JointHistory::new(n, config.joint_history_len)?,
            q_measured_prev: vec![0.0; n],
            q_measured_t_s: None,
            qdot_measured: vec![0.0; n],
            exploration: None,
            exploration_home: None,
            homing: false,
            searching: false,
            q_seen: vec![0.0; n],
            seen_s: f64::NEG_INFINITY,
            searched: false,
            search_ended_s: f64::NEG_INFINITY,
            calibrating: false,
            session_s: 0.0,
            session_frames: 0,
            session_seen: 0,
            seen_sum: Vector3::zeros(),
            pattern_round: 0,
            stall: None,
            adopted: None,
            verified_s: f64::NEG_INFINITY,
            verifying: false,
            q_home: vec![0.0; n],
            probed_waypoint: None,
            q_probe: vec![0.0; n],
            separation_jacobian: Matrix6xX::zeros(n),
            waypoint_index: 0,
            waypoint_since_s: 0.0,
            mass: None,
            obstacles,
            static_obstacles,
            field_pairs: Vec::with_capacity(
                model.links().len() * (max_obstacles + model.links().len()),
            ),
            kinds,
            people: Vec::with_capacity(people_cap),
            people_tracks: vec![PersonTrack::default(); config.max_people],
            people_previous: Vec::with_capacity(people_cap),
            people_velocity: vec![Vector3::zeros(); people_cap],
            people_centre: vec![Vector3::zeros(); people_cap],
            people_t_s: f64::NEG_INFINITY,
            capsule_scratch: [placeholder; MAX_SEGMENTS],
            q_cmd: vec![0.0; n],
            qdot_cmd: vec![0.0; n],
            qdot_prev: vec![0.0; n],
            qdot_ik: vec![0.0; n],
            last_t_s: None,
            has_command: false,
            stopped: false,
            mode: Mode::Uncalibrated,
            diagnostics,
            kin,
            rig,
            model,
            config,
        })
    }

    /// The robot model.
    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The configuration (with the distance influence raised as described in [`Self::new`]).
    pub fn config(&self) -> &ControllerConfig {
        &self.config
    }

    /// The online calibrator (state, transitions, estimate).
    pub fn calibrator(&self) -> &OnlineCalibrator {
        &self.calibrator
    }

    /// Hand the calibrator's re-estimations out as jobs instead of running them inside the
    /// tick (about a millisecond each at 100 pairs; see
    /// [`crate::calibration::online`]). The caller then takes each with
    /// [`Self::take_calibration_job`] after a step, runs it (on a worker thread) and gives it
    /// back with [`Self::adopt_calibration_job`] between steps.
    pub fn defer_calibration(&mut self, deferred: bool) {
        self.calibrator.set_deferred(deferred);
    }

    /// The re-estimation the last step asked for, if any (deferred mode).
    pub fn take_calibration_job(&mut self) -> Option<Box<ReestimationJob>> {
        self.calibrator.take_job()
    }

    /// Gives a run job back; what it did shows in the next tick's
    /// [`Diagnostics::calibration_adopted`]. A job a frame asked for meanwhile is ready at
    /// once ([`Self::take_calibration_job`]).
    pub fn adopt_calibration_job(&mut self, job: Box<ReestimationJob>) -> Adoption {
        let adoption = self.calibrator.adopt(job);
        self.adopted = Some(adoption);
        adoption
    }

    /// The target filter.
    pub fn target_filter(&self) -> &TargetEkf {
        &self.ekf
    }

    /// The distance pairs of the last tick.
    pub fn pairs(&self) -> &[PairDistance] {
        self.distances.pairs()
    }

    /// The obstacles of the last tick (table, boxes, human capsules) and their kinds.
    pub fn obstacles(&self) -> (&[Obstacle], &[ObstacleKind]) {
        (&self.obstacles, &self.kinds)
    }

    /// The robot's capsules in the base frame at the last tick's `q_cmd`.
    pub fn robot_capsules(&self) -> impl Iterator<Item = (usize, &Capsule)> {
        self.distances.robot_capsules()
    }

    /// The current mode.
    pub fn mode(&self) -> Mode {
        self.mode
    }

    /// Why the calibration in progress has not finished [`STALL_AFTER_S`] after it began
    /// (as [`Diagnostics::calibration_stall`] of the last tick).
    pub fn calibration_stall(&self) -> Option<CalibrationStall> {
        self.stall
    }

    /// `base_T_cam` in use: the fixed one, or the calibrator's estimate.
    pub fn base_T_cam(&self) -> Option<Isometry3<f64>> {
        self.config
            .fixed_base_T_cam
            .or_else(|| self.calibrator.estimate().map(|e| e.base_T_cam))
    }

    /// Decelerate every joint to rest at the acceleration limit, within the position limits.
    fn safe_stop(&mut self, dt: f64) {
        let a = self.config.safety.joint_acceleration_limit_radps2;
        let (lo, hi) = (self.model.lower_limits(), self.model.upper_limits());
        for j in 0..self.q_cmd.len() {
            let v = self.qdot_prev[j];
            let v = if v.is_finite() { v } else { 0.0 };
            let slowed = v.signum() * (v.abs() - a * dt).max(0.0);
            let room_hi = (hi[j] - self.q_cmd[j]) / dt;
            let room_lo = (lo[j] - self.q_cmd[j]) / dt;
            self.qdot_cmd[j] = slowed.clamp(room_lo.min(0.0), room_hi.max(0.0));
        }
    }

    /// Advance the command integrator by `qdot_cmd`, clamp into the limits, remember q̇.
    fn integrate(&mut self, dt: f64) {
        let (lo, hi) = (self.model.lower_limits(), self.model.upper_limits());
        for j in 0..self.q_cmd.len() {
            if !self.qdot_cmd[j].is_finite() {
                self.qdot_cmd[j] = 0.0;
            }
            self.q_cmd[j] = (self.q_cmd[j] + self.qdot_cmd[j] * dt).clamp(lo[j], hi[j]);
            self.qdot_prev[j] = self.qdot_cmd[j];
        }
    }

    fn tick_output(&self) -> Tick<'_> {
        Tick {
            command: self.has_command.then_some(JointCommand {
                q_cmd: &self.q_cmd,
                qdot_cmd: &self.qdot_cmd,
            }),
            diagnostics: &self.diagnostics,
        }
    }

    /// The command becomes the reported joints, at rest; the mass restarts at the flange.
    fn hold_reported(&mut self, q: &[f64]) -> Tick<'_> {
        self.q_cmd.copy_from_slice(q);
        self.model.clamp_to_limits(&mut self.q_cmd);
        self.qdot_cmd.fill(0.0);
        self.qdot_prev.fill(0.0);
        self.mass = None;
        self.mode = Mode::Stopped;
        self.diagnostics.mode = Mode::Stopped;
        self.diagnostics.fault = Some(Fault::RobotHalted);
        self.tick_output()
    }

    /// The safe stop: decelerate from the last command. Before the first valid reading there
    /// is no command to decelerate from, and the tick gives none.
    fn fault(&mut self, fault: Fault, dt: f64) -> Tick<'_> {
        if self.has_command {
            self.safe_stop(dt);
            self.integrate(dt);
        }
        self.diagnostics.fault = Some(fault);
        self.tick_output()
    }

    /// One control tick. Never fails and never returns NaN: bad input gives a safe stop with
    /// the fault in the diagnostics.
    pub fn step(&mut self, input: &TickInput<'_>) -> Tick<'_> {
        self.step_inner(input, None)
    }

    /// A tick while the robot cannot be moved (e-stopped, in error, its link down or its state
    /// stale, see [`Halt`]): the sensors, the calibration, the target filter and the distances
    /// run as in [`Self::step`], the mode is `Stopped` with `fault` [`Fault::RobotHalted`] and
    /// the reason in `halt`, and the command is the reported joints at rest (the robot's own
    /// position: when it can move again, the arm starts from where it is, not towards an old
    /// command). `input.q` is the last reported joints.
    pub fn step_halted(&mut self, input: &TickInput<'_>, halt: Halt) -> Tick<'_> {
        self.step_inner(input, Some(halt))
    }

    /// One tick as a sequence of stages, each a method below with its inputs and outputs:
    /// read the joints → sense (camera, skeleton, target filter) → distances at the command →
    /// supervise (protective separation, calibration, mode) → move the virtual mass towards
    /// its goal → joint velocities (IK, or homing) → safety filter → integrate. A stage that
    /// fails ends the tick in a safe stop with its fault.
    fn step_inner(&mut self, input: &TickInput<'_>, halt: Option<Halt>) -> Tick<'_> {
        let dt = self.config.dt_s;
        self.begin_tick(input.t_s, halt);
        if let Err(fault) = self.read_joints(input) {
            return self.fault(fault, dt);
        }
        self.sense(input);
        let flange = match self.distances_at_command() {
            Ok(flange) => flange,
            Err(fault) => return self.fault(fault, dt),
        };
        self.supervise(input.t_s);
        if halt.is_some() {
            return self.hold_reported(input.q);
        }
        let mass = match self.move_mass(&flange, input.t_s) {
            Ok(mass) => mass,
            Err(fault) => return self.fault(fault, dt),
        };
        if let Err(fault) = self.joint_velocities(&mass, &flange) {
            return self.fault(fault, dt);
        }
        self.filter_command(input.q);
        self.integrate(dt);
        self.tick_output()
    }

    /// Clear what the previous tick reported and only it set.
    fn begin_tick(&mut self, t_s: f64, halt: Option<Halt>) {
        self.diagnostics.halt = halt;
        self.diagnostics.fault = None;
        self.diagnostics.calibration_update = None;
        self.diagnostics.calibration_adopted = self.adopted.take();
        self.diagnostics.target_update = None;
        self.diagnostics.goal_normal = None;
        self.diagnostics.t_s = t_s;
    }

    /// The measured joints: checked (finite, as many as the model's, time not going back),
    /// recorded in the joint history, differenced into the encoder velocities; the first valid
    /// reading is where the command starts.
    fn read_joints(&mut self, input: &TickInput<'_>) -> Result<(), Fault> {
        let dt = self.config.dt_s;
        let q_ok = input.q.len() == self.q_cmd.len() && input.q.iter().all(|v| v.is_finite());
        if !q_ok {
            return Err(Fault::BadJointState);
        }
        if !input.t_s.is_finite() || self.last_t_s.is_some_and(|t| input.t_s < t) {
            return Err(Fault::BadTime);
        }
        if !self.has_command {
            // The first valid reading: the command starts where the arm is.
            self.q_cmd.copy_from_slice(input.q);
            self.model.clamp_to_limits(&mut self.q_cmd);
            self.has_command = true;
        }
        self.last_t_s = Some(input.t_s);
        let _ = self.history.push(input.t_s, input.q);
        // Encoder velocities for the filter's following window: differences of successive
        // readings, low-passed (a difference turns 0.01° of encoder noise into 0.25 rad/s).
        // Readings less than half a tick apart are not differenced (the velocity is kept).
        let since = self.q_measured_t_s.map_or(0.0, |t| input.t_s - t);
        if self.q_measured_t_s.is_none() || since >= 0.5 * dt {
            let gain = dt / (ENCODER_VELOCITY_TIME_CONSTANT_S + dt);
            for ((v, prev), &q) in self
                .qdot_measured
                .iter_mut()
                .zip(self.q_measured_prev.iter_mut())
                .zip(input.q)
            {
                if since > 0.0 {
                    *v += gain * ((q - *prev) / since - *v);
                }
                *prev = q;
            }
            self.q_measured_t_s = Some(input.t_s);
        }
        self.diagnostics.tracking_error_rad = input
            .q
            .iter()
            .zip(&self.q_cmd)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        Ok(())
    }

    /// The sensors of this tick: the target filter predicted to now, the camera frame (target,
    /// calibration pairs) and the skeleton (people as capsules) if one arrived.
    fn sense(&mut self, input: &TickInput<'_>) {
        let _ = self.ekf.predict_to(input.t_s);
        if let Some(frame) = input.camera {
            self.camera(frame);
        }
        if let Some(skeleton) = input.skeleton
            && self.skeleton(&skeleton).is_err()
        {
            self.diagnostics.fault = Some(Fault::BadSkeleton);
        }
    }

    /// Forward kinematics and every distance (people, table, boxes, the arm itself) at the
    /// command, the pairs the fields act on, and the smallest distance of each kind. Returns
    /// the commanded flange pose.
    fn distances_at_command(&mut self) -> Result<Isometry3<f64>, Fault> {
        self.kin.forward_unchecked(&self.model, &self.q_cmd);
        let flange = *self.kin.tip_pose();
        self.diagnostics.flange = flange;
        self.update_people_obstacles();
        if self
            .distances
            .compute(self.kin.link_poses(), &self.obstacles)
            .is_err()
        {
            return Err(Fault::Distances);
        }
        self.field_pairs.clear();
        let ignored = self.config.table_ignored_links;
        for p in self.distances.pairs() {
            let on_table = matches!(p.other, PairOther::Obstacle(i)
                if self.kinds[i] == ObstacleKind::Table && p.link < ignored);
            if !on_table && self.field_pairs.len() < self.field_pairs.capacity() {
                self.field_pairs.push(*p);
            }
        }
        let pairs = &self.field_pairs;
        let kind_min = |kind: Option<ObstacleKind>| {
            pairs
                .iter()
                .filter(|p| match p.other {
                    PairOther::Obstacle(i) => Some(self.kinds[i]) == kind,
                    PairOther::Link(_) => kind.is_none(),
                })
                .map(|p| p.distance_m)
                .fold(f64::INFINITY, f64::min)
        };
        self.diagnostics.min_human_distance_m = kind_min(Some(ObstacleKind::Human));
        self.diagnostics.min_table_distance_m = kind_min(Some(ObstacleKind::Table));
        self.diagnostics.min_self_distance_m = kind_min(None);
        self.diagnostics.pairs = pairs.len();
        Ok(flange)
    }

    /// The supervisor: stop for a person inside the protective distance or separation, the
    /// calibration's state and whether it is still confirmed, the target in base, and the mode
    /// they make.
    fn supervise(&mut self, t_s: f64) {
        let human_d = self.diagnostics.min_human_distance_m;
        // A person who cannot be placed may be anywhere, inside the protective distance too.
        let shortfall = self.separation_shortfall();
        self.diagnostics.separation_shortfall_m = shortfall;
        if human_d < self.config.protective_distance_m
            || shortfall > 0.0
            || self.diagnostics.unplaced_people > 0
        {
            self.stopped = true;
        } else if human_d > self.config.protective_distance_m + self.config.resume_hysteresis_m
            && shortfall < -self.config.resume_hysteresis_m
        {
            self.stopped = false;
        }
        let base_T_cam = self.base_T_cam();
        self.diagnostics.base_T_cam = base_T_cam;
        self.diagnostics.base_T_cam_std = match self.config.fixed_base_T_cam {
            Some(_) => None,
            None => self
                .calibrator
                .estimate()
                .map(|e| (e.translation_std_mm, e.rotation_std_deg)),
        };
        let calibration = if self.config.fixed_base_T_cam.is_some() {
            CalibrationState::Calibrated
        } else {
            self.calibrator.state()
        };
        self.diagnostics.calibration = calibration;
        let unverified = self.config.fixed_base_T_cam.is_none()
            && calibration == CalibrationState::Calibrated
            && t_s - self.verified_s > self.config.verify_timeout_s;
        if unverified && !self.verifying {
            // The trip home to look for the marker starts now (its timeout counts from here).
            self.waypoint_since_s = t_s;
        } else if !unverified && self.verifying {
            self.homing = false;
        }
        if self.stopped && self.homing {
            // Homing waits while a person is inside the protective distance (see below); its
            // timeout must not run out meanwhile.
            self.waypoint_since_s = t_s;
        }
        self.verifying = unverified;
        let target = self.ekf.estimate();
        self.diagnostics.target_cam = target;
        self.diagnostics.target_base = match (target, base_T_cam) {
            (Some(t), Some(b))
                if matches!(t.status, TrackStatus::Tracking | TrackStatus::Coasting) =>
            {
                Some(((b * Point3::from(t.p_cam)).coords, b.rotation * t.v_cam))
            }
            _ => None,
        };
        self.mode = if self.stopped {
            Mode::Stopped
        } else {
            match calibration {
                CalibrationState::Uncalibrated => Mode::Uncalibrated,
                CalibrationState::Collecting => Mode::Calibrating,
                CalibrationState::Recalibrating => Mode::Recalibrating,
                CalibrationState::Suspect => Mode::Suspect,
                CalibrationState::Calibrated if self.verifying => Mode::Suspect,
                CalibrationState::Calibrated => {
                    if self.diagnostics.target_base.is_some() {
                        Mode::Tracking
                    } else {
                        Mode::Holding
                    }
                }
            }
        };
        self.diagnostics.mode = self.mode;
        self.watch_calibration(calibration, t_s);
    }

    /// The virtual mass one tick on: its goal for the mode (the target's standoff, an
    /// exploration waypoint, a hold), the attraction and every repulsive field. Returns it.
    ///
    /// `Stopped` runs the same path with the mass held where it is: no pull towards the
    /// target, only the fields, so the arm gives way to a person who keeps coming (a frozen arm
    /// is simply walked into), and the filter's dampers bound every approach.
    fn move_mass(&mut self, flange: &Isometry3<f64>, t_s: f64) -> Result<VirtualMass, Fault> {
        let dt = self.config.dt_s;
        let mut mass = self
            .mass
            .unwrap_or_else(|| VirtualMass::at_rest(flange.translation.vector, flange.rotation));
        let (goal, goal_v, flange_r) = self.mass_goal(&mass, flange, t_s);
        self.diagnostics.mass_goal = goal;
        // The mass turns towards `target · orientation_offset`; every goal here is already a
        // flange orientation (the target's is offset in `mass_goal`), so undo the offset. Passing
        // a flange orientation as the "target" turned a hold into an endless 90° rotation and
        // put every exploration waypoint 90° off, where it was never reached.
        let goal_r = flange_r * self.config.impedance.orientation_offset.inverse();
        let jac = self.kin.tip_jacobian(&self.model);
        let wrist_column = match self.config.impedance.wrist_joint {
            Some(w) if w < jac.ncols() => Vector3::new(jac[(0, w)], jac[(1, w)], jac[(2, w)]),
            _ => Vector3::zeros(),
        };
        let shoulder = self
            .kin
            .link_poses()
            .get(self.config.impedance.shoulder_link)
            .map_or(Vector3::zeros(), |p| p.translation.vector);
        let robot = RobotState {
            q: &self.q_cmd,
            p_flange: flange.translation.vector,
            p_shoulder: shoulder,
            wrist_column,
            pairs: &self.field_pairs,
            kinds: &self.kinds,
        };
        let forces = match mass.step(&self.config.impedance, &goal, &goal_v, &goal_r, &robot, dt) {
            Ok(f) => f,
            Err(_) => return Err(Fault::Motion),
        };
        self.mass = Some(mass);
        self.diagnostics.mass = mass;
        self.diagnostics.forces = forces;
        Ok(mass)
    }

    /// The joint velocities the arm is asked for: the differential IK towards the mass pose
    /// (the flange pulled onto the mass, on top of the mass's own velocity), or, homing, back
    /// joint by joint to the home (or the last-seen) configuration.
    fn joint_velocities(
        &mut self,
        mass: &VirtualMass,
        flange: &Isometry3<f64>,
    ) -> Result<(), Fault> {
        let dt = self.config.dt_s;
        let e_p = mass.x - flange.translation.vector;
        let e_r = so3::rotation_error(&mass.orientation, &flange.rotation);
        let cap = |v: Vector3<f64>, max: f64| {
            let n = v.norm();
            if n > max { v * (max / n) } else { v }
        };
        let v = cap(
            mass.v + e_p * self.config.position_gain_per_s,
            self.config.max_flange_speed_m_s,
        );
        let w = cap(
            e_r * self.config.orientation_gain_per_s,
            self.config.max_flange_rate_rad_s,
        );
        let twist = Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z);
        if self.homing && self.mode != Mode::Stopped {
            // Back to the home configuration joint by joint (the safety filter still acts);
            // the mass rides along with the flange. Not while a person is inside the
            // protective distance: then the arm only gives way (below), and homes after.
            let vmax = self.model.velocity_limits();
            let target = if self.searching {
                &self.q_seen
            } else {
                &self.q_home
            };
            for (((out, home), q), vmax) in self
                .qdot_ik
                .iter_mut()
                .zip(target)
                .zip(&self.q_cmd)
                .zip(vmax)
            {
                let m = HOME_SPEED_FRACTION * vmax;
                *out = (HOME_GAIN_PER_S * (home - q)).clamp(-m, m);
            }
            self.mass = Some(VirtualMass::at_rest(
                flange.translation.vector,
                flange.rotation,
            ));
        } else {
            match self
                .ik
                .velocity_step(&self.model, &self.q_cmd, &twist, dt, &mut self.qdot_ik)
            {
                Ok(report) => self.diagnostics.ik = report,
                Err(_) => return Err(Fault::Motion),
            }
        }
        Ok(())
    }

    /// The safety filter: the IK's joint velocities made to keep every bound (joint limits,
    /// dampers on people, the table, boxes and the arm itself, the joint margins) against the
    /// measured joints `q_measured`. On failure the filter has written its safe stop.
    fn filter_command(&mut self, q_measured: &[f64]) {
        let dt = self.config.dt_s;
        let velocities = &self.people_velocity;
        let kinds = &self.kinds;
        let people_start = self.static_obstacles;
        let obstacle_velocity = |p: &PairDistance| match p.other {
            PairOther::Obstacle(i) if kinds[i] == ObstacleKind::Human && i >= people_start => {
                velocities[i - people_start]
            }
            _ => Vector3::zeros(),
        };
        let filter_input = FilterInput {
            q: &self.q_cmd,
            measured: Some(MeasuredJoints {
                q: q_measured,
                qdot: &self.qdot_measured,
            }),
            qdot_prev: &self.qdot_prev,
            qdot_desired: &self.qdot_ik,
            pairs: self.distances.pairs(),
            obstacles: &self.obstacles,
            dt,
        };
        match self.filter.filter(
            &self.model,
            &self.kin,
            &filter_input,
            obstacle_velocity,
            &mut self.qdot_cmd,
        ) {
            Ok(report) => self.diagnostics.filter = report,
            Err(_) => {
                // The filter already wrote its safe stop into qdot_cmd.
                self.diagnostics.fault = Some(Fault::SafetyFilter);
            }
        }
    }

    /// Where the mass goes this tick: (position, velocity, desired flange orientation) in base.
    fn mass_goal(
        &mut self,
        mass: &VirtualMass,
        flange: &Isometry3<f64>,
        t_s: f64,
    ) -> (Vector3<f64>, Vector3<f64>, UnitQuaternion<f64>) {
        let hold = (mass.x, Vector3::zeros(), mass.orientation);
        match self.mode {
            Mode::Tracking => {
                let Some((p, v)) = self.diagnostics.target_base else {
                    return hold;
                };
                let estimate = match (self.ekf.orientation_estimate(), self.base_T_cam()) {
                    (Some(o), Some(b)) if o.status != TrackStatus::Lost => {
                        Some(b.rotation * o.cam_R_target)
                    }
                    _ => None,
                };
                let offset = self.config.impedance.orientation_offset;
                let r = estimate.map_or(mass.orientation, |r| r * offset);
                self.diagnostics.goal_normal = estimate.map(|r| r * Vector3::z());
                let away = match estimate {
                    Some(r) => r * Vector3::z(),
                    None => (flange.translation.vector - p)
                        .try_normalize(1e-9)
                        .unwrap_or_else(Vector3::zeros),
                };
                self.exploration = None;
                (p + away * self.config.tracking_standoff_m, v, r)
            }
            Mode::Uncalibrated | Mode::Calibrating | Mode::Recalibrating => {
                let restart = match &self.exploration {
                    None => true,
                    Some(e) => e.status() == ExplorationStatus::Exhausted,
                };
                if restart {
                    // Recalibrations explore where the first calibration did, and first take
                    // the arm back to the joint configuration it started from: where tracking
                    // left the flange is usually next to the person who holds the target, where
                    // half the pattern is blocked, and the same pose reached with the wrist
                    // turned over folded the TX90's elbow into its limit on the first corner.
                    if self.exploration_home.is_none() {
                        self.exploration_home = Some(*flange);
                        self.q_home.copy_from_slice(&self.q_cmd);
                    }
                    let home = self.exploration_home.unwrap_or(*flange);
                    // A pattern that ended short is followed by a wider one, centred where the
                    // cameras saw the marker (the moved rig may see only part of the first).
                    let ended_short = self.exploration.is_some();
                    if ended_short {
                        self.pattern_round += 1;
                    }
                    let centre = if ended_short && self.session_seen >= MIN_SIGHTINGS_FOR_CENTRE {
                        let c = self.seen_sum / self.session_seen as f64;
                        Isometry3::from_parts(c.into(), home.rotation)
                    } else {
                        home
                    };
                    let scale = (1.0 + PATTERN_GROWTH * f64::from(self.pattern_round))
                        .min(MAX_PATTERN_SCALE);
                    self.exploration =
                        Exploration::scaled(&self.config.exploration, &centre, scale).ok();
                    self.waypoint_index = 0;
                    self.waypoint_since_s = t_s;
                    self.homing = self.home_distance_rad() > HOME_TOLERANCE_RAD;
                    self.probed_waypoint = None;
                }
                // Holding (the pairs are well conditioned, the estimate awaits the frames that
                // accept it) with the marker out of sight: back to where the cameras last saw
                // it, once per loss of sight. (While the pattern runs, the waypoint timeout and
                // the next pattern see to a marker out of view.)
                let holding = self
                    .exploration
                    .as_ref()
                    .is_some_and(|e| e.status() == ExplorationStatus::WellConditioned);
                let unseen = t_s - self.seen_s.max(self.search_ended_s) > SEARCH_AFTER_S;
                if holding && !self.homing && unseen {
                    if self.searched {
                        // Not there either (the marker was last seen as the arm was pushed
                        // away): start over from home, where the first calibration saw it.
                        self.searched = false;
                        self.exploration = None;
                        return hold;
                    }
                    self.searched = true;
                    self.searching = true;
                    self.homing = self.home_distance_rad() > HOME_TOLERANCE_RAD;
                    self.waypoint_since_s = t_s;
                }
                if self.homing {
                    if self.still_homing(t_s) {
                        return (flange.translation.vector, Vector3::zeros(), flange.rotation);
                    }
                    self.homing = false;
                    self.waypoint_since_s = t_s;
                    if self.searching {
                        self.search_ended_s = t_s;
                    }
                }
                self.searching = false;
                let needs_pairs = self.calibrator.needs_exploration();
                let Some(exploration) = self.exploration.as_mut() else {
                    return hold;
                };
                if exploration.current_index() != self.waypoint_index {
                    self.waypoint_index = exploration.current_index();
                    self.waypoint_since_s = t_s;
                } else if t_s - self.waypoint_since_s > self.config.waypoint_timeout_s {
                    exploration.skip_waypoint();
                    self.waypoint_since_s = t_s;
                }
                // A waypoint the arm cannot take (a joint limit in the way) is skipped before
                // the mass is pulled towards it: pulling at an unreachable pose drove the arm
                // into the limit and held it there until the timeout.
                while exploration.status() == ExplorationStatus::Exploring {
                    let index = exploration.current_index();
                    if self.probed_waypoint == Some(index) {
                        break;
                    }
                    self.probed_waypoint = Some(index);
                    let Some(w) = exploration.waypoints().get(index).copied() else {
                        break;
                    };
                    let reachable = self
                        .ik
                        .solve(&self.model, &w, &self.q_cmd, &mut self.q_probe)
                        .is_ok_and(|r| r.status == IkStatus::Converged);
                    if reachable {
                        break;
                    }
                    exploration.skip_waypoint();
                    self.waypoint_index = exploration.current_index();
                    self.waypoint_since_s = t_s;
                }
                match exploration.next(flange, needs_pairs) {
                    Some(w) => (w.translation.vector, Vector3::zeros(), w.rotation),
                    None => hold,
                }
            }
            Mode::Suspect if self.verifying => {
                // Back to where the rig saw the marker at calibration, then hold and look.
                self.homing = self.still_homing(t_s);
                if self.homing {
                    (flange.translation.vector, Vector3::zeros(), flange.rotation)
                } else {
                    hold
                }
            }
            Mode::Suspect | Mode::Holding | Mode::Stopped => hold,
        }
    }

    /// Whether the arm still has to go home: farther than the tolerance from the home (or,
    /// searching, the last-seen) configuration, and within twice the waypoint timeout since the
    /// trip started (`waypoint_since_s`).
    fn still_homing(&self, t_s: f64) -> bool {
        let late = t_s - self.waypoint_since_s > 2.0 * self.config.waypoint_timeout_s;
        self.home_distance_rad() > HOME_TOLERANCE_RAD && !late
    }

    /// How far the closest person pair is inside its protective separation (m; negative:
    /// outside it by that much; −∞ with nobody near): see
    /// [`ControllerConfig::reaction_time_s`]. The link point's speed is that of the previous
    /// command; the person's, the capsule's filtered velocity. Allocation-free.
    fn separation_shortfall(&mut self) -> f64 {
        let c = &self.config;
        let poses = self.kin.link_poses();
        let mut worst = f64::NEG_INFINITY;
        for pair in self.distances.pairs() {
            let PairOther::Obstacle(i) = pair.other else {
                continue;
            };
            if self.kinds.get(i) != Some(&ObstacleKind::Human) || i < self.static_obstacles {
                continue;
            }
            let v_h = self
                .people_velocity
                .get(i - self.static_obstacles)
                .map_or(0.0, |v| pair.normal.dot(v).max(0.0));
            let Some(pose) = poses.get(pair.link) else {
                continue;
            };
            let p_link = pose
                .inverse_transform_point(&Point3::from(pair.p_robot))
                .coords;
            let v_r = if self
                .kin
                .point_jacobian(
                    &self.model,
                    pair.link,
                    &p_link,
                    &mut self.separation_jacobian,
                )
                .is_ok()
            {
                let mut v = Vector3::zeros();
                for (col, qd) in self.separation_jacobian.column_iter().zip(&self.qdot_prev) {
                    v += col.fixed_rows::<3>(0) * *qd;
                }
                (-pair.normal.dot(&v)).max(0.0)
            } else {
                0.0
            };
            let separation = c.protective_distance_m
                + (v_h + v_r) * c.reaction_time_s
                + v_r * v_r / (2.0 * c.stopping_deceleration_mps2);
            let shortfall = separation - pair.distance_m;
            if shortfall.is_finite() {
                worst = worst.max(shortfall);
            }
        }
        worst
    }

    /// Where a return goes: `q_seen` for a search, `q_home` otherwise.
    fn return_target(&self) -> &[f64] {
        if self.searching {
            &self.q_seen
        } else {
            &self.q_home
        }
    }

    /// Bookkeeping of the calibration in progress (the calibrator neither `Calibrated` nor
    /// `Suspect`): a new one starts its counts and patterns afresh; one still exploring
    /// [`STALL_AFTER_S`] after it began says why.
    fn watch_calibration(&mut self, calibration: CalibrationState, t_s: f64) {
        let calibrating = self.config.fixed_base_T_cam.is_none()
            && matches!(
                calibration,
                CalibrationState::Uncalibrated
                    | CalibrationState::Collecting
                    | CalibrationState::Recalibrating
            );
        if calibrating && !self.calibrating {
            self.session_s = t_s;
            self.session_frames = 0;
            self.session_seen = 0;
            self.seen_sum = Vector3::zeros();
            self.pattern_round = 0;
            self.stall = None;
        }
        if !calibrating {
            self.stall = None;
            if self.searching {
                self.searching = false;
                self.homing = false;
            }
        } else if self.stall.is_none() && t_s - self.session_s >= STALL_AFTER_S {
            let c = self.calibrator.conditioning();
            let seen_fraction = if self.session_frames > 0 {
                self.session_seen as f64 / self.session_frames as f64
            } else {
                0.0
            };
            self.stall = Some(if seen_fraction < 0.2 {
                CalibrationStall::MarkerRarelySeen { seen_fraction }
            } else if !c.well_conditioned {
                CalibrationStall::PairsNotSpread {
                    spread_m: c.spread_m.z,
                    rotation_spread_rad: c.rotation_spread_rad,
                }
            } else if let Some(predicted_error_m) = self.calibrator.imprecise_candidate_m() {
                CalibrationStall::EstimateImprecise {
                    predicted_error_m,
                    limit_m: self.calibrator.config().max_predicted_error_m,
                }
            } else {
                CalibrationStall::EstimateNotAccepted
            });
        }
        self.calibrating = calibrating;
        self.diagnostics.calibration_stall = self.stall;
    }

    /// Largest joint distance (rad) from where a return goes ([`Self::return_target`]).
    fn home_distance_rad(&self) -> f64 {
        self.return_target()
            .iter()
            .zip(&self.q_cmd)
            .map(|(h, q)| (h - q).abs())
            .fold(0.0, f64::max)
    }

    /// Feed a camera frame to the calibrator and the target filter.
    fn camera(&mut self, frame: &CameraFrame) {
        // End-effector marker → calibration (only corners seen in both images).
        if self.config.fixed_base_T_cam.is_none() {
            let mut pixels = [None; MAX_MARKER_POINTS];
            let points = self.config.ee_marker.len();
            for (k, slot) in pixels.iter_mut().enumerate().take(points) {
                if let (Some(left), Some(right)) = (frame.marker_left[k], frame.marker_right[k]) {
                    *slot = Some(StereoPixels { left, right });
                }
            }
            let count = pixels.iter().filter(|p| p.is_some()).count();
            if self.calibrating {
                self.session_frames += 1;
            }
            if count > 0 {
                // Where the cameras see the marker: a search returns here, and a wider pattern
                // is centred on these flange positions.
                self.seen_s = frame.t_capture_s;
                self.q_seen.copy_from_slice(&self.q_cmd);
                self.searched = false;
                if self.searching {
                    self.searching = false;
                    self.homing = false;
                }
                if self.calibrating {
                    self.session_seen += 1;
                    self.seen_sum += self.kin.tip_pose().translation.vector;
                }
            }
            if count > 0
                && let Ok(observation) = MarkerObservation::from_pixels(
                    &self.rig,
                    frame.t_capture_s,
                    &pixels[..points],
                    self.config.pixel_sigma_px,
                )
            {
                self.diagnostics.calibration_update = self
                    .calibrator
                    .observe(&self.model, &self.history, &observation)
                    .ok();
                if let Some(u) = &self.diagnostics.calibration_update
                    && u.state == CalibrationState::Calibrated
                    && (u.transition.is_some() || u.frame_test.is_some_and(|f| f.consistent))
                {
                    self.verified_s = self.verified_s.max(frame.t_capture_s);
                }
            }
        }
        // Target marker → EKF (centre pixels) and orientation (triangulated corners).
        let measurement = TargetMeasurement {
            t_capture_s: frame.t_capture_s,
            left: diagonal_centre(&frame.target_left),
            right: diagonal_centre(&frame.target_right),
        };
        if measurement.left.is_some() || measurement.right.is_some() {
            self.diagnostics.target_update = Some(self.ekf.update(&measurement));
        }
        let mut corners = [Vector3::zeros(); 4];
        let mut all = true;
        for (k, c) in corners.iter_mut().enumerate() {
            match (frame.target_left[k], frame.target_right[k]) {
                (Some(l), Some(r)) => {
                    match self.rig.triangulate(&l, &r, self.config.pixel_sigma_px) {
                        Ok(t) => *c = t.p,
                        Err(_) => all = false,
                    }
                }
                _ => all = false,
            }
        }
        if all {
            let _ = self.ekf.update_orientation(
                frame.t_capture_s,
                &corners,
                &self.config.target_corners,
            );
        }
    }

    /// Replace the people's capsules with a new skeleton frame (velocities of the capsule
    /// centres by an α-β filter over the frames). Untracked joints are bridged or bounded
    /// ([`HumanModel::place`]); a person who cannot be placed is counted in
    /// `unplaced_people` (the supervisor stops for them), never dropped silently.
    fn skeleton(&mut self, frame: &SkeletonFrame<'_>) -> Result<(), HumanError> {
        std::mem::swap(&mut self.people, &mut self.people_previous);
        self.people.clear();
        let mut result = Ok(());
        let (mut untracked, mut unplaced) = (0, 0);
        for (k, joints) in frame.people.iter().enumerate() {
            let Some(track) = self.people_tracks.get_mut(k) else {
                // More people than the controller watches.
                unplaced += 1;
                continue;
            };
            match self.config.human.place(
                joints,
                frame.t_capture_s,
                track,
                &mut self.capsule_scratch,
            ) {
                Ok(p) => {
                    self.people
                        .extend_from_slice(&self.capsule_scratch[..p.capsules]);
                    untracked += p.untracked;
                    unplaced += usize::from(!p.placed);
                }
                Err(e) => {
                    track.reset();
                    unplaced += 1;
                    result = Err(e);
                }
            }
        }
        // The tracker's people beyond this frame's count are gone; whoever takes their index
        // next is someone else.
        for track in self.people_tracks.iter_mut().skip(frame.people.len()) {
            track.reset();
        }
        self.diagnostics.untracked_joints = untracked;
        self.diagnostics.unplaced_people = unplaced;
        // Velocities by an α-β filter on each capsule's centre: a plain difference of two
        // frames turns 3 cm of skeleton noise into about 0.9 m/s at 30 Hz, which the filter's
        // dampers read as a person lunging at the arm and held it 0.3 m back (tracking RMS
        // 353 mm in the simulated `track` scenario, 168 mm with a noise-free skeleton).
        let dt = frame.t_capture_s - self.people_t_s;
        let same_layout = self.people.len() == self.people_previous.len();
        for (k, (v, p)) in self
            .people_velocity
            .iter_mut()
            .zip(self.people_centre.iter_mut())
            .enumerate()
        {
            let Some(now) = self.people.get(k) else {
                *v = Vector3::zeros();
                continue;
            };
            let z = (now.a + now.b) * 0.5;
            if same_layout && dt > 1e-6 && dt.is_finite() && self.people_previous.get(k).is_some() {
                let predicted = *p + *v * dt;
                let residual = z - predicted;
                *p = predicted + residual * PEOPLE_ALPHA;
                *v += residual * (PEOPLE_BETA / dt);
            } else {
                *p = z;
                *v = Vector3::zeros();
            }
        }
        self.people_t_s = frame.t_capture_s;
        result
    }

    /// Replace the people's capsules at the end of the obstacle list; the table and the boxes
    /// at its start were placed once by [`Self::new`].
    fn update_people_obstacles(&mut self) {
        self.obstacles.truncate(self.static_obstacles);
        self.kinds.truncate(self.static_obstacles);
        for c in &self.people {
            self.obstacles.push(Obstacle {
                shape: ObstacleShape::Capsule(*c),
                kind: ObstacleKind::Human,
            });
            self.kinds.push(ObstacleKind::Human);
        }
    }
}

/// The cell's fixed obstacles: the table top (if any) and the static boxes, in that order.
fn fixed_obstacles(config: &ControllerConfig) -> impl Iterator<Item = Obstacle> + '_ {
    let table = config.table_height_m.map(|h| Obstacle {
        shape: ObstacleShape::HalfSpace {
            point: Vector3::new(0.0, 0.0, h),
            normal: Unit::new_unchecked(Vector3::z()),
        },
        kind: ObstacleKind::Table,
    });
    let boxes = config.static_boxes.iter().map(|(pose, half)| Obstacle {
        shape: ObstacleShape::Cuboid {
            base_T_box: *pose,
            half_extents: *half,
        },
        kind: ObstacleKind::Static,
    });
    table.into_iter().chain(boxes)
}
