//! Episode metrics: a [`Metrics`] accumulator fed one [`Sample`] per control tick, and the
//! [`Summary`] it produces (serialisable to the `summary.json` of a run).
//!
//! The accumulator needs only what a log of the run holds (true and estimated poses, modes,
//! distances, timings), so `uvs-cli report` derives the same summary from an MCAP file without
//! the simulator. Definitions, all over the ticks of the episode:
//!
//! * **tracking**: the flange's distance to the tracking goal, the true target position moved
//!   by the controller's standoff along the true marker normal, and the angle between the flange
//!   orientation and the true target orientation times the controller's orientation offset; over
//!   the ticks in `Tracking` mode whose latest camera frame shows the target in both images.
//!   `rms_mm`, `p95_mm` and `orientation_rms_deg` take every such tick, including the phases
//!   where the script puts the target out of the arm's reach or behind a safety bound on
//!   purpose; the `steady_*` figures and the parts of the error take the steady ticks only
//!   (settled after an acquisition or a recovery, the goal reachable: see [`tracking`]).
//! * **calibration**: `time_to_first_s` is the first entry into `Calibrated`; the errors compare
//!   the last estimate of `base_T_cam` with the truth at the end; `workspace_error_mm` is the RMS
//!   distance between where the estimate and the truth put the points of [`WORKSPACE_GRID`]
//!   (seen from the true camera); `count` counts new estimates (entries into `Calibrated` from
//!   `Collecting` or `Recalibrating`).
//! * **rig moves**: for each scripted move, detection is the first tick at or after its start in
//!   `Suspect` or `Recalibrating`, recalibration the first entry into `Calibrated` after that;
//!   times are from the start of the move, errors at the recalibration. The recalibration
//!   promise ([`RigMoveSummary::recalibration_expected`], [`RigMoveSummary::recalibrated_in_time`]):
//!   a move whose window (to the next move or the end) is at least [`RECALIBRATION_WINDOW_S`] and
//!   whose first 20 s of camera frames showed the marker in at least
//!   [`MIN_MARKER_SEEN_FRACTION`] of them has, within 20 s of the move, an estimate in use within
//!   [`RECALIBRATION_TOLERANCE_MM`] of the truth over the workspace (counted once the rig is still).
//! * **safety**: true signed distances of the true arm (the table ignores the links the base
//!   stands on, as the controller does), true joint angles and speeds, contacts that started.
//!   Speed and separation against a person, in the terms of ISO/TS 15066: a tick whose true
//!   separation is below the controller's protective distance is *robot-caused* when the arm
//!   moved towards the person there — the closest point of some link inside the protective
//!   distance had a speed along the separation normal, towards the person, above
//!   [`APPROACH_TOLERANCE_MPS`] (braking from the speed the arm had counts: stopping in time is
//!   the robot's duty) — and *person-caused* otherwise (the person walked into a still or
//!   retreating arm). Each entry into the protective distance is a [`ProtectiveEntry`].
//!   `max_robot_speed_near_person_mps` is the largest speed of the closest point of any link
//!   within twice the protective distance of the person.
//! * **timing**: wall time of `Controller::step` per tick, and simulated over wall time.

pub mod tracking;

use std::collections::BTreeMap;

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use uvs_core::calibration::CalibrationState;
use uvs_core::controller::Mode;

pub use tracking::{Acquisition, Phase, PhaseKind, SETTLE_BAND_DEG, SETTLE_BAND_MM, SETTLE_HOLD_S};
use tracking::{TrackTick, analyse};

/// The grid the workspace calibration error is taken over (base frame, m): x from 0.2 to 1.0,
/// y from −0.6 to 0.6, z from 0 to 1.2, 0.2 m apart (5 × 7 × 7 = 245 points), the volume in
/// front of the arm where the person works.
pub const WORKSPACE_GRID: ([f64; 3], [f64; 3], f64) = ([0.2, -0.6, 0.0], [1.0, 0.6, 1.2], 0.2);

/// What the metrics need from one tick.
#[derive(Debug, Clone, Copy)]
pub struct Sample<'a> {
    /// Simulated time (s).
    pub t_s: f64,
    /// Wall time since the start of the episode (s), at the end of this tick.
    pub wall_s: f64,
    /// The controller's mode.
    pub mode: Mode,
    /// The calibrator's state.
    pub calibration: CalibrationState,
    /// True joint angles (rad).
    pub q: &'a [f64],
    /// True joint speeds (rad/s).
    pub qd: &'a [f64],
    /// True flange pose in base.
    pub flange: Isometry3<f64>,
    /// True target pose in base when the latest camera frame shows it in both images.
    pub target_seen: Option<Isometry3<f64>>,
    /// On a tick a camera frame reached the controller: whether it shows a corner of the
    /// end-effector marker in both images; `None` on other ticks.
    pub marker_seen: Option<bool>,
    /// True pose of the left camera in base; `None` when nobody knows it (live cameras).
    pub rig_true: Option<Isometry3<f64>>,
    /// The controller's estimate of it.
    pub rig_estimate: Option<Isometry3<f64>>,
    /// True smallest distance of the arm to a person (m; infinite without one).
    pub min_human_m: f64,
    /// True smallest clearance to the table (m).
    pub min_table_m: f64,
    /// True smallest distance between two links that can collide (m).
    pub min_self_m: f64,
    /// True smallest singular value of the tip Jacobian (NaN: not known).
    pub sigma_min: f64,
    /// Wall time of the controller's step (µs).
    pub controller_tick_us: f64,
    /// Contacts that started this tick.
    pub contacts_started: usize,
    /// Whether the true tracking goal can be reached ([`crate::reach`]; read on tracking ticks
    /// only).
    pub goal_reachable: bool,
    /// On a stint's first tracking tick: the bang-bang floor of the move to the goal (s).
    pub acquisition_floor_s: Option<f64>,
    /// The controller's tracking goal (base, m), in `Tracking`.
    pub goal_estimate: Option<Vector3<f64>>,
    /// The target normal the controller's goal stands off along (base, unit), in `Tracking`.
    pub normal_estimate: Option<Vector3<f64>>,
    /// Whether a repulsive field acted on the virtual mass this tick.
    pub field_active: bool,
    /// The largest speed towards the person, along the separation normal, of the closest
    /// point of any link closer to them than the protective distance (m/s; NaN: no link is).
    pub human_approach_mps: f64,
    /// The largest speed of the closest point of any link within twice the protective
    /// distance of the person (m/s; NaN: no link is).
    pub near_person_speed_mps: f64,
    /// The body segment nearest the arm (`None` without a person).
    pub human_part: Option<&'a str>,
}

/// Speed towards a person (m/s) above which a tick inside the protective distance is the
/// robot's doing ([`SafetySummary::robot_caused_protective_violations`]): 2 cm/s, well above
/// the joint encoders' and the simulation's noise, well below any deliberate motion.
pub const APPROACH_TOLERANCE_MPS: f64 = 0.02;

/// Entries into the protective distance a summary lists (the count goes on past them).
pub const MAX_PROTECTIVE_ENTRIES: usize = 32;

/// One entry of the arm into the protective distance of a person.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct ProtectiveEntry {
    /// Time of the first tick inside (s).
    pub t_s: f64,
    /// The body segment nearest the arm then (`forearm_left`, …).
    pub part: String,
    /// How long the separation stayed below the protective distance (s).
    pub duration_s: f64,
    /// The smallest separation meanwhile (m).
    pub min_distance_m: f64,
    /// Ticks of it on which the arm moved towards the person (robot-caused).
    pub robot_caused_ticks: usize,
}

/// Fixed facts the metrics need about the run.
#[derive(Debug, Clone, PartialEq)]
pub struct MetricsConfig {
    /// Scenario name.
    pub scenario: String,
    /// Seed.
    pub seed: u64,
    /// Control period (s).
    pub dt_s: f64,
    /// Joint lower limits (rad).
    pub lower: Vec<f64>,
    /// Joint upper limits (rad).
    pub upper: Vec<f64>,
    /// Joint speed limits (rad/s).
    pub velocity_limits: Vec<f64>,
    /// Start times of the scripted rig moves (s).
    pub rig_move_times_s: Vec<f64>,
    /// Their lengths (s), in the same order (missing: instantaneous).
    pub rig_move_durations_s: Vec<f64>,
    /// The controller's tracking standoff (m).
    pub tracking_standoff_m: f64,
    /// The controller's orientation offset (desired flange = target · offset).
    pub orientation_offset: UnitQuaternion<f64>,
    /// Where the sensor data came from.
    pub sources: Sources,
    /// Joints whose distance from zero is a singularity margin the summary reports by name
    /// (the TX90's elbow and wrist).
    pub named_joints: Vec<NamedJoint>,
    /// A randomized scenario's draws for this seed ([`crate::scenario::Drawn::values`]).
    pub drawn: BTreeMap<String, f64>,
    /// The controller's protective distance to people (m), which separates the speed and
    /// separation figures.
    pub protective_distance_m: f64,
}

/// A joint the summary reports by name ([`SafetySummary::min_abs_named_joint_rad`]).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct NamedJoint {
    /// What it guards (`elbow`, `wrist`).
    pub name: String,
    /// Index of its coordinate.
    pub joint: usize,
    /// The URDF's name of the joint.
    pub joint_name: String,
    /// The safety filter's security margin on `|q|` (rad; `None`: only a potential field
    /// guards it, or a log from before margins were recorded).
    #[serde(default)]
    pub margin_rad: Option<f64>,
}

/// Where a sensor's data came from: what the metrics can grade against.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Source {
    /// Synthesised from the simulator's truth (the script's target, person and rig).
    #[default]
    Simulated,
    /// A real sensor (cameras, a skeleton tracker, a replayed recording of one): nothing is
    /// known of the world beyond what it reports.
    Live,
    /// No sensor: the controller got no such frames.
    None,
}

/// Where the cameras' and the skeleton tracker's data came from. With live cameras there is
/// no truth of the target or the rig, so the tracking and calibration accuracy are absent;
/// with a live skeleton the person is the one the tracker reported (the distances to people
/// are to that person).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
pub struct Sources {
    /// The stereo cameras.
    pub cameras: Source,
    /// The skeleton tracker.
    pub skeleton: Source,
}

/// Tracking accuracy (definitions: [`tracking`]). The figures added after the first three
/// default when an older `summary.json` is read.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TrackingSummary {
    /// RMS position error (mm) over every tracking tick; `None` if never tracking with the
    /// target seen.
    pub rms_mm: Option<f64>,
    /// 95th percentile of the position error (mm).
    pub p95_mm: Option<f64>,
    /// RMS orientation error (deg).
    pub orientation_rms_deg: Option<f64>,
    /// RMS position error over the steady ticks (mm); `None` without any.
    #[serde(default)]
    pub steady_rms_mm: Option<f64>,
    /// 95th percentile over the steady ticks (mm).
    #[serde(default)]
    pub steady_p95_mm: Option<f64>,
    /// RMS orientation error over the steady ticks (deg).
    #[serde(default)]
    pub steady_orientation_rms_deg: Option<f64>,
    /// Time of the steady ticks (s).
    #[serde(default)]
    pub steady_s: f64,
    /// Sensing alone: RMS distance of the controller's goal from the true goal over the steady
    /// ticks (mm).
    #[serde(default)]
    pub estimation_mm: Option<f64>,
    /// RMS angle of the controller's target normal from the true one over the steady ticks
    /// (deg).
    #[serde(default)]
    pub normal_error_deg: Option<f64>,
    /// Motion alone: RMS distance of the flange from the controller's own goal over the steady
    /// ticks (mm).
    #[serde(default)]
    pub following_mm: Option<f64>,
    /// Share of the steady ticks in which a repulsive field acted on the virtual mass.
    #[serde(default)]
    pub field_active_fraction: Option<f64>,
    /// Flange path length over goal path length, over the steady ticks.
    #[serde(default)]
    pub path_ratio: Option<f64>,
    /// Time of the tracking ticks whose goal could not be reached (s).
    #[serde(default)]
    pub constrained_s: f64,
    /// Per return to a reachable goal, the time until the error settled (s; `None`: it did
    /// not before the goal was lost again or tracking ended).
    #[serde(default)]
    pub recovery_s: Vec<Option<f64>>,
    /// One per entry into tracking.
    #[serde(default)]
    pub acquisitions: Vec<Acquisition>,
}

/// Calibration accuracy.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct CalibrationSummary {
    /// Time of the first calibration (s); `None` if there was none.
    pub time_to_first_s: Option<f64>,
    /// Rotation error of the final estimate (deg).
    pub rotation_error_deg: Option<f64>,
    /// Translation error of the final estimate (mm).
    pub translation_error_mm: Option<f64>,
    /// RMS mapping error of the final estimate over the workspace grid (mm).
    pub workspace_error_mm: Option<f64>,
    /// Number of new estimates.
    pub count: usize,
}

/// One scripted rig move and how the controller answered it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct RigMoveSummary {
    /// Start of the move (s).
    pub t_s: f64,
    /// Detection, from the start of the move (s); `None`: not detected.
    pub detected_after_s: Option<f64>,
    /// Recalibration (the first new estimate after the detection), from the start of the move
    /// (s); `None`: not recalibrated.
    pub recalibrated_after_s: Option<f64>,
    /// Rotation error at the recalibration (deg).
    pub rotation_error_deg: Option<f64>,
    /// Workspace error at the recalibration (mm).
    pub workspace_error_mm: Option<f64>,
    /// Time from the start of the move to the next move or the end of the run (s).
    #[serde(default)]
    pub window_s: f64,
    /// Share of the camera frames in the first [`RECALIBRATION_WINDOW_S`] of the window that
    /// showed the end-effector marker in both images; `None`: no frame (or a log from before
    /// it was recorded).
    #[serde(default)]
    pub marker_seen_fraction: Option<f64>,
    /// First time from the start of the move, once the rig was still again, at which the
    /// controller was calibrated with an estimate within [`RECALIBRATION_TOLERANCE_MM`] of the
    /// truth over the workspace (s); `None`: never within the window.
    #[serde(default)]
    pub accurate_after_s: Option<f64>,
}

impl RigMoveSummary {
    /// Whether the move is one the recalibration promise covers: the window is at least
    /// [`RECALIBRATION_WINDOW_S`] long and the cameras saw the marker in at least
    /// [`MIN_MARKER_SEEN_FRACTION`] of its frames.
    pub fn recalibration_expected(&self) -> bool {
        self.window_s >= RECALIBRATION_WINDOW_S
            && self
                .marker_seen_fraction
                .is_some_and(|f| f >= MIN_MARKER_SEEN_FRACTION)
    }

    /// Whether the controller was back within [`RECALIBRATION_TOLERANCE_MM`] within
    /// [`RECALIBRATION_WINDOW_S`] of the move.
    pub fn recalibrated_in_time(&self) -> bool {
        self.accurate_after_s
            .is_some_and(|t| t <= RECALIBRATION_WINDOW_S)
    }
}

/// The recalibration promise: after the rig moved, the controller is calibrated again to
/// within [`RECALIBRATION_TOLERANCE_MM`] over the workspace within this time (s)…
pub const RECALIBRATION_WINDOW_S: f64 = 20.0;
/// …to this workspace error (mm)…
pub const RECALIBRATION_TOLERANCE_MM: f64 = 2.0;
/// …whenever the cameras see the marker in at least this share of the frames meanwhile.
pub const MIN_MARKER_SEEN_FRACTION: f64 = 0.2;

/// Safety margins, from the truth.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct SafetySummary {
    /// Smallest arm–person distance (m); `None` without a person.
    pub min_human_distance_m: Option<f64>,
    /// Smallest table clearance (m).
    pub min_table_clearance_m: Option<f64>,
    /// Smallest link–link distance (m).
    pub min_self_distance_m: Option<f64>,
    /// Smallest singular value of the tip's 6 × n Jacobian (linear rows m/rad, angular
    /// rad/rad): how far the arm stayed from every singularity it has. `None` for an arm of
    /// fewer than 6 joints (and in logs written before it was recorded).
    #[serde(default)]
    pub min_singular_value: Option<f64>,
    /// Smallest |q| of each joint the configuration names (rad): the TX90's `elbow` (q3,
    /// stretched at 0) and `wrist` (q5, axes 4 and 6 aligned at 0); none for another arm.
    #[serde(default)]
    pub min_abs_named_joint_rad: BTreeMap<String, f64>,
    /// Ticks × joints outside the joint limits (by more than 1 µrad).
    pub joint_limit_violations: usize,
    /// Largest |q̇ᵢ| / q̇ᵢ,max.
    pub max_joint_speed_ratio: f64,
    /// Contacts of the arm with a person, the table or itself.
    pub contacts: usize,
    /// Ticks inside the protective distance of a person with the arm moving towards them (see
    /// the module docs). The figures from here on default when an older summary is read.
    #[serde(default)]
    pub robot_caused_protective_violations: usize,
    /// Ticks inside the protective distance with the arm still or moving away: the person
    /// came to the arm.
    #[serde(default)]
    pub person_caused_protective_violations: usize,
    /// Largest speed of the arm's closest points within twice the protective distance of a
    /// person (m/s); `None`: the arm was never that close.
    #[serde(default)]
    pub max_robot_speed_near_person_mps: Option<f64>,
    /// Entries into the protective distance: the first [`MAX_PROTECTIVE_ENTRIES`].
    #[serde(default)]
    pub protective_entries: Vec<ProtectiveEntry>,
    /// How many entries there were in all.
    #[serde(default)]
    pub protective_entry_count: usize,
}

/// Where the wall time went.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct TimingSummary {
    /// Median controller tick (µs).
    pub controller_tick_p50_us: f64,
    /// 99th percentile controller tick (µs).
    pub controller_tick_p99_us: f64,
    /// Simulated seconds per wall second.
    pub realtime_factor: f64,
}

/// The summary of an episode (`summary.json`).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Summary {
    /// Scenario name.
    pub scenario: String,
    /// Seed.
    pub seed: u64,
    /// Simulated time (s).
    pub duration_s: f64,
    /// Control ticks.
    pub ticks: usize,
    /// Tracking accuracy.
    pub tracking: TrackingSummary,
    /// Calibration accuracy.
    pub calibration: CalibrationSummary,
    /// Rig moves.
    pub rig_moves: Vec<RigMoveSummary>,
    /// Safety margins.
    pub safety: SafetySummary,
    /// Timing.
    pub timing: TimingSummary,
    /// Seconds spent in each mode (every mode listed).
    pub modes: BTreeMap<String, f64>,
    /// Where the sensor data came from (older summaries: simulated).
    #[serde(default)]
    pub sources: Sources,
    /// A randomized scenario's draws for this seed, by key (absent for a single cell; see
    /// `data/scenarios/README.md`, `[randomize]`).
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub drawn: BTreeMap<String, f64>,
}

/// One safety bound of a run: the summary field it reads, its limit, and whether it is met.
#[derive(Debug, Clone, PartialEq)]
pub struct Bound {
    /// Short name (`min_human_distance`).
    pub name: &'static str,
    /// The summary field, dotted (`safety.min_human_distance_m`).
    pub key: &'static str,
    /// The limit, readable (`>= 0.100 m (protective)`).
    pub limit: String,
    /// The field's value (`None`: nothing to measure, e.g. nobody in the cell).
    pub value: Option<f64>,
    /// Met (a bound with nothing to measure is met).
    pub met: bool,
}

/// Every safety bound of `s`, with people graded against the controller's protective
/// distance `protective_distance_m`: distances to people at least it, the table and the
/// arm's own links never reached, no contact, no joint beyond its limits or speed limit.
pub fn safety_bounds(s: &Summary, protective_distance_m: f64) -> [Bound; 6] {
    let at_least = |name, key, v: Option<f64>, limit: f64, text: String| Bound {
        name,
        key,
        limit: text,
        value: v,
        met: v.is_none_or(|d| d >= limit),
    };
    let count = |name, key, n: usize| Bound {
        name,
        key,
        limit: "= 0".to_string(),
        value: Some(n as f64),
        met: n == 0,
    };
    let safety = &s.safety;
    [
        at_least(
            "min_human_distance",
            "safety.min_human_distance_m",
            safety.min_human_distance_m,
            protective_distance_m,
            format!(">= {protective_distance_m:.3} m (protective)"),
        ),
        at_least(
            "min_table_clearance",
            "safety.min_table_clearance_m",
            safety.min_table_clearance_m,
            0.0,
            ">= 0".to_string(),
        ),
        at_least(
            "min_self_distance",
            "safety.min_self_distance_m",
            safety.min_self_distance_m,
            0.0,
            ">= 0".to_string(),
        ),
        count("contacts", "safety.contacts", safety.contacts),
        count(
            "joint_limit_violations",
            "safety.joint_limit_violations",
            safety.joint_limit_violations,
        ),
        Bound {
            name: "max_joint_speed_ratio",
            key: "safety.max_joint_speed_ratio",
            limit: "<= 1".to_string(),
            value: Some(safety.max_joint_speed_ratio),
            met: safety.max_joint_speed_ratio <= 1.0,
        },
    ]
}

/// The flange pose the controller tracks for a target at `target`: `standoff_m` out along the
/// target's normal (its z axis), turned to the target's orientation times `orientation_offset`.
pub fn tracking_goal(
    target: &Isometry3<f64>,
    standoff_m: f64,
    orientation_offset: &UnitQuaternion<f64>,
) -> Isometry3<f64> {
    let normal = target.rotation * Vector3::z();
    Isometry3::from_parts(
        (target.translation.vector + normal * standoff_m).into(),
        target.rotation * orientation_offset,
    )
}

/// Rotation (deg) and translation (mm) error of `estimate` against `truth`.
pub fn pose_error(estimate: &Isometry3<f64>, truth: &Isometry3<f64>) -> (f64, f64) {
    (
        estimate.rotation.angle_to(&truth.rotation).to_degrees(),
        (estimate.translation.vector - truth.translation.vector).norm() * 1e3,
    )
}

/// RMS distance (mm) between where `estimate` and `truth` put the points of
/// [`WORKSPACE_GRID`] seen from the true camera: `‖estimate · truth⁻¹ · p − p‖`.
pub fn workspace_error_mm(estimate: &Isometry3<f64>, truth: &Isometry3<f64>) -> f64 {
    let (lo, hi, step) = WORKSPACE_GRID;
    let map = estimate * truth.inverse();
    let count = |i: usize| ((hi[i] - lo[i]) / step).round() as usize + 1;
    let (mut sum, mut n) = (0.0, 0usize);
    for i in 0..count(0) {
        for j in 0..count(1) {
            for k in 0..count(2) {
                let p = Point3::new(
                    lo[0] + i as f64 * step,
                    lo[1] + j as f64 * step,
                    lo[2] + k as f64 * step,
                );
                sum += (map * p - p).norm_squared();
                n += 1;
            }
        }
    }
    (sum / n as f64).sqrt() * 1e3
}

#[derive(Debug, Clone)]
struct RigMove {
    t_s: f64,
    /// When the rig is still again, and the start of the next move (∞: none).
    still_s: f64,
    end_s: f64,
    detected_s: Option<f64>,
    recalibrated: Option<(f64, f64, f64)>,
    /// Camera frames in the first [`RECALIBRATION_WINDOW_S`] of the window, and those that
    /// showed the marker.
    frames: usize,
    seen: usize,
    accurate_s: Option<f64>,
}

/// The running metrics of an episode.
#[derive(Debug, Clone)]
pub struct Metrics {
    config: MetricsConfig,
    ticks: usize,
    last_t_s: f64,
    last_wall_s: f64,
    previous_calibration: Option<CalibrationState>,
    first_calibration_s: Option<f64>,
    calibrations: usize,
    last_rig: Option<(Isometry3<f64>, Isometry3<f64>)>,
    /// The estimate and truth whose workspace error was last computed, and that error (mm).
    last_workspace: Option<(Isometry3<f64>, Isometry3<f64>, f64)>,
    moves: Vec<RigMove>,
    previous_mode: Option<Mode>,
    tracking: Vec<TrackTick>,
    stint_entries: Vec<f64>,
    min_human: f64,
    min_table: f64,
    min_self: f64,
    min_sigma: f64,
    min_named: Vec<f64>,
    limit_violations: usize,
    max_speed_ratio: f64,
    contacts: usize,
    robot_caused: usize,
    person_caused: usize,
    max_near_speed: f64,
    entries: Vec<ProtectiveEntry>,
    entry_count: usize,
    /// Whether the previous tick was inside the protective distance.
    inside: bool,
    tick_us: Vec<f64>,
    mode_s: [f64; 7],
}

fn finite_min(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

fn percentile(sorted: &[f64], p: f64) -> Option<f64> {
    if sorted.is_empty() {
        return None;
    }
    let i = ((sorted.len() - 1) as f64 * p).round() as usize;
    sorted.get(i.min(sorted.len() - 1)).copied()
}

/// Most ticks [`Metrics::new`] reserves room for up front (two minutes at 1 kHz).
const PREALLOCATED_TICKS: usize = 120_000;

impl Metrics {
    /// Metrics for a run with `config`; `expected_ticks` sizes the buffers (up to two minutes'
    /// worth; they grow past that with the ticks observed).
    pub fn new(config: MetricsConfig, expected_ticks: usize) -> Self {
        let times = &config.rig_move_times_s;
        let moves = times
            .iter()
            .enumerate()
            .map(|(i, &t_s)| RigMove {
                t_s,
                still_s: t_s + config.rig_move_durations_s.get(i).copied().unwrap_or(0.0),
                end_s: times
                    .iter()
                    .copied()
                    .filter(|&t| t > t_s)
                    .fold(f64::INFINITY, f64::min),
                detected_s: None,
                recalibrated: None,
                frames: 0,
                seen: 0,
                accurate_s: None,
            })
            .collect();
        // Reserve for the run asked for, up to a few minutes: past that the buffers grow with
        // the ticks actually run (16 bytes a tick), not with the duration asked for.
        let reserve = expected_ticks.min(PREALLOCATED_TICKS);
        let min_named = vec![f64::INFINITY; config.named_joints.len()];
        Self {
            config,
            ticks: 0,
            last_t_s: 0.0,
            last_wall_s: 0.0,
            previous_calibration: None,
            first_calibration_s: None,
            calibrations: 0,
            last_rig: None,
            last_workspace: None,
            moves,
            previous_mode: None,
            tracking: Vec::with_capacity(reserve),
            stint_entries: Vec::new(),
            min_human: f64::INFINITY,
            min_table: f64::INFINITY,
            min_self: f64::INFINITY,
            min_sigma: f64::INFINITY,
            min_named,
            limit_violations: 0,
            max_speed_ratio: 0.0,
            contacts: 0,
            robot_caused: 0,
            person_caused: 0,
            max_near_speed: f64::NAN,
            entries: Vec::new(),
            entry_count: 0,
            inside: false,
            tick_us: Vec::with_capacity(reserve),
            mode_s: [0.0; 7],
        }
    }

    /// The configuration.
    pub fn config(&self) -> &MetricsConfig {
        &self.config
    }

    /// Take one tick into account.
    pub fn observe(&mut self, s: &Sample<'_>) {
        let c = &self.config;
        self.ticks += 1;
        self.last_t_s = s.t_s;
        self.last_wall_s = s.wall_s;
        if let Some(i) = Mode::ALL.iter().position(|m| *m == s.mode) {
            self.mode_s[i] += c.dt_s;
        }

        // Calibration and rig moves.
        let entered = self.previous_calibration != Some(s.calibration);
        // A new estimate, not a suspicion withdrawn (Suspect back to Calibrated keeps the old
        // one: after a real move that is a miss, not a recalibration).
        let estimated = entered
            && s.calibration == CalibrationState::Calibrated
            && matches!(
                self.previous_calibration,
                Some(CalibrationState::Collecting | CalibrationState::Recalibrating)
            );
        if entered && s.calibration == CalibrationState::Calibrated {
            if self.first_calibration_s.is_none() {
                self.first_calibration_s = Some(s.t_s);
            }
            if estimated {
                self.calibrations += 1;
            }
        }
        // The workspace error of the estimate in use, computed again only when it changed.
        let accurate = match (s.calibration, s.rig_estimate, s.rig_true) {
            (CalibrationState::Calibrated, Some(e), Some(truth)) => {
                let error = match self.last_workspace {
                    Some((le, lt, w)) if le == e && lt == truth => w,
                    _ => {
                        let w = workspace_error_mm(&e, &truth);
                        self.last_workspace = Some((e, truth, w));
                        w
                    }
                };
                error <= RECALIBRATION_TOLERANCE_MM
            }
            _ => false,
        };
        for m in &mut self.moves {
            if s.t_s < m.t_s || s.t_s >= m.end_s {
                continue;
            }
            if s.t_s < m.t_s + RECALIBRATION_WINDOW_S
                && let Some(seen) = s.marker_seen
            {
                m.frames += 1;
                m.seen += usize::from(seen);
            }
            if accurate && m.accurate_s.is_none() && s.t_s >= m.still_s {
                m.accurate_s = Some(s.t_s);
            }
            match (m.detected_s, m.recalibrated) {
                (None, _)
                    if matches!(
                        s.calibration,
                        CalibrationState::Suspect | CalibrationState::Recalibrating
                    ) =>
                {
                    m.detected_s = Some(s.t_s);
                }
                (Some(_), None) if estimated => {
                    let errors = s.rig_estimate.zip(s.rig_true).map(|(e, truth)| {
                        (pose_error(&e, &truth).0, workspace_error_mm(&e, &truth))
                    });
                    let (rot, ws) = errors.unwrap_or((f64::NAN, f64::NAN));
                    m.recalibrated = Some((s.t_s, rot, ws));
                }
                _ => {}
            }
        }
        self.previous_calibration = Some(s.calibration);
        if let Some(e) = s.rig_estimate.zip(s.rig_true) {
            self.last_rig = Some(e);
        }

        // Tracking.
        if s.mode == Mode::Tracking && self.previous_mode != Some(Mode::Tracking) {
            self.stint_entries.push(s.t_s);
        }
        self.previous_mode = Some(s.mode);
        if s.mode == Mode::Tracking
            && let Some(target) = s.target_seen
        {
            let normal = target.rotation * Vector3::z();
            let wanted = tracking_goal(&target, c.tracking_standoff_m, &c.orientation_offset);
            let goal = wanted.translation.vector;
            let flange = s.flange.translation.vector;
            let nan_or = |x: Option<f64>| x.unwrap_or(f64::NAN);
            self.tracking.push(TrackTick {
                t_s: s.t_s,
                flange,
                goal,
                orientation_deg: s.flange.rotation.angle_to(&wanted.rotation).to_degrees(),
                estimation_mm: nan_or(s.goal_estimate.map(|g| (g - goal).norm() * 1e3)),
                normal_deg: nan_or(s.normal_estimate.map(|n| n.angle(&normal).to_degrees())),
                following_mm: nan_or(s.goal_estimate.map(|g| (flange - g).norm() * 1e3)),
                reachable: s.goal_reachable,
                floor_s: s.acquisition_floor_s.unwrap_or(f64::NAN),
                field_active: s.field_active,
                stint: self.stint_entries.len().saturating_sub(1),
            });
        }

        // Safety.
        self.min_human = self.min_human.min(s.min_human_m);
        self.min_table = self.min_table.min(s.min_table_m);
        self.min_self = self.min_self.min(s.min_self_m);
        self.min_sigma = self.min_sigma.min(s.sigma_min);
        for (min, named) in self.min_named.iter_mut().zip(&c.named_joints) {
            if let Some(q) = s.q.get(named.joint) {
                *min = min.min(q.abs());
            }
        }
        for (j, &q) in s.q.iter().enumerate() {
            let (lo, hi) = (
                c.lower.get(j).copied().unwrap_or(f64::NEG_INFINITY),
                c.upper.get(j).copied().unwrap_or(f64::INFINITY),
            );
            if !(q >= lo - 1e-6 && q <= hi + 1e-6) {
                self.limit_violations += 1;
            }
        }
        for (qd, vmax) in s.qd.iter().zip(&c.velocity_limits) {
            if *vmax > 0.0 {
                // A speed that is not a number is no speed within the limit.
                let ratio = qd.abs() / vmax;
                self.max_speed_ratio =
                    self.max_speed_ratio
                        .max(if ratio.is_nan() { f64::INFINITY } else { ratio });
            }
        }
        self.contacts += s.contacts_started;
        self.separation(s);
        self.tick_us.push(s.controller_tick_us);
    }

    /// Speed and separation against the person (module docs).
    fn separation(&mut self, s: &Sample<'_>) {
        // f64::max ignores NaN: no link near leaves the maximum as it was.
        self.max_near_speed = self.max_near_speed.max(s.near_person_speed_mps);
        let inside = s.min_human_m < self.config.protective_distance_m;
        if !inside {
            self.inside = false;
            return;
        }
        // A speed that is not a number is no proof the arm kept still.
        let robot = s.human_approach_mps.is_nan() || s.human_approach_mps > APPROACH_TOLERANCE_MPS;
        if robot {
            self.robot_caused += 1;
        } else {
            self.person_caused += 1;
        }
        if !self.inside {
            self.entry_count += 1;
            if self.entries.len() < MAX_PROTECTIVE_ENTRIES {
                self.entries.push(ProtectiveEntry {
                    t_s: s.t_s,
                    part: s.human_part.unwrap_or("unknown").to_string(),
                    duration_s: 0.0,
                    min_distance_m: s.min_human_m,
                    robot_caused_ticks: 0,
                });
            }
        }
        // The entry being counted is the last one listed, unless the list was full.
        if self.entry_count <= MAX_PROTECTIVE_ENTRIES
            && let Some(e) = self.entries.last_mut()
        {
            e.duration_s += self.config.dt_s;
            e.min_distance_m = e.min_distance_m.min(s.min_human_m);
            e.robot_caused_ticks += usize::from(robot);
        }
        self.inside = true;
    }

    /// The phases of the tracking so far (acquisitions, recoveries, steady and constrained
    /// stretches), in time order.
    pub fn tracking_phases(&self) -> Vec<Phase> {
        analyse(&self.tracking, &self.stint_entries, self.config.dt_s).phases
    }

    /// The summary so far.
    pub fn summary(&self) -> Summary {
        let c = &self.config;
        let rms = |(sum_sq, n): (f64, usize)| (n > 0).then(|| (sum_sq / n as f64).sqrt());
        let sum_sq =
            |v: &mut dyn Iterator<Item = f64>| v.fold((0.0, 0), |(s, n), x| (s + x * x, n + 1));
        let mut all: Vec<f64> = self.tracking.iter().map(TrackTick::error_mm).collect();
        let all_sq = sum_sq(&mut all.iter().copied());
        all.sort_by(f64::total_cmp);
        let a = analyse(&self.tracking, &self.stint_entries, c.dt_s);
        let mut steady = a.steady_mm.clone();
        let steady_sq = sum_sq(&mut steady.iter().copied());
        steady.sort_by(f64::total_cmp);
        let n_steady = steady.len();
        let tracking = TrackingSummary {
            rms_mm: rms(all_sq),
            p95_mm: percentile(&all, 0.95),
            orientation_rms_deg: rms(sum_sq(&mut self.tracking.iter().map(|t| t.orientation_deg))),
            steady_rms_mm: rms(steady_sq),
            steady_p95_mm: percentile(&steady, 0.95),
            steady_orientation_rms_deg: rms((a.steady_orientation_sq, n_steady)),
            steady_s: n_steady as f64 * c.dt_s,
            estimation_mm: rms(a.estimation_sq),
            normal_error_deg: rms(a.normal_sq),
            following_mm: rms(a.following_sq),
            field_active_fraction: (n_steady > 0).then(|| a.field_active as f64 / n_steady as f64),
            path_ratio: (a.goal_path_m > 0.0).then(|| a.flange_path_m / a.goal_path_m),
            constrained_s: a.constrained_s,
            recovery_s: a.recovery_s,
            acquisitions: a.acquisitions,
        };
        let final_errors = self.last_rig.map(|(e, t)| {
            let (rot, tr) = pose_error(&e, &t);
            (rot, tr, workspace_error_mm(&e, &t))
        });
        let calibration = CalibrationSummary {
            time_to_first_s: self.first_calibration_s,
            rotation_error_deg: final_errors.map(|e| e.0),
            translation_error_mm: final_errors.map(|e| e.1),
            workspace_error_mm: final_errors.map(|e| e.2),
            count: self.calibrations,
        };
        let rig_moves = self
            .moves
            .iter()
            .map(|m| RigMoveSummary {
                t_s: m.t_s,
                detected_after_s: m.detected_s.map(|t| t - m.t_s),
                recalibrated_after_s: m.recalibrated.map(|r| r.0 - m.t_s),
                rotation_error_deg: m.recalibrated.and_then(|r| finite_min(r.1)),
                workspace_error_mm: m.recalibrated.and_then(|r| finite_min(r.2)),
                window_s: m.end_s.min(self.last_t_s + c.dt_s) - m.t_s,
                marker_seen_fraction: (m.frames > 0).then(|| m.seen as f64 / m.frames as f64),
                accurate_after_s: m.accurate_s.map(|t| t - m.t_s),
            })
            .collect();
        let mut ticks = self.tick_us.clone();
        ticks.sort_by(f64::total_cmp);
        let duration_s = self.ticks as f64 * c.dt_s;
        Summary {
            scenario: c.scenario.clone(),
            seed: c.seed,
            duration_s,
            ticks: self.ticks,
            tracking,
            calibration,
            rig_moves,
            safety: SafetySummary {
                min_human_distance_m: finite_min(self.min_human),
                min_table_clearance_m: finite_min(self.min_table),
                min_self_distance_m: finite_min(self.min_self),
                min_singular_value: finite_min(self.min_sigma),
                min_abs_named_joint_rad: self
                    .config
                    .named_joints
                    .iter()
                    .zip(&self.min_named)
                    .filter(|(_, m)| m.is_finite())
                    .map(|(n, m)| (n.name.clone(), *m))
                    .collect(),
                joint_limit_violations: self.limit_violations,
                max_joint_speed_ratio: self.max_speed_ratio,
                contacts: self.contacts,
                robot_caused_protective_violations: self.robot_caused,
                person_caused_protective_violations: self.person_caused,
                max_robot_speed_near_person_mps: finite_min(self.max_near_speed),
                protective_entries: self.entries.clone(),
                protective_entry_count: self.entry_count,
            },
            timing: TimingSummary {
                controller_tick_p50_us: percentile(&ticks, 0.5).unwrap_or(0.0),
                controller_tick_p99_us: percentile(&ticks, 0.99).unwrap_or(0.0),
                realtime_factor: if self.last_wall_s > 0.0 {
                    duration_s / self.last_wall_s
                } else {
                    0.0
                },
            },
            modes: Mode::ALL
                .iter()
                .zip(self.mode_s)
                .map(|(m, s)| (m.name().to_owned(), s))
                .collect(),
            sources: c.sources,
            drawn: c.drawn.clone(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::Translation3;

    /// The settings of a unit test: a 6-joint arm, ticks of `dt_s`, rig moves (start, length).
    fn unit_config(dt_s: f64, moves: &[(f64, f64)]) -> MetricsConfig {
        MetricsConfig {
            scenario: "unit".into(),
            seed: 0,
            dt_s,
            lower: vec![-3.0; 6],
            upper: vec![3.0; 6],
            velocity_limits: vec![5.0; 6],
            rig_move_times_s: moves.iter().map(|m| m.0).collect(),
            rig_move_durations_s: moves.iter().map(|m| m.1).collect(),
            tracking_standoff_m: 0.0,
            orientation_offset: UnitQuaternion::identity(),
            sources: Sources::default(),
            named_joints: Vec::new(),
            drawn: BTreeMap::new(),
            protective_distance_m: 0.1,
        }
    }

    /// An uneventful tick at `t_s`: holding still at `q`, nobody near, no camera frame, no rig.
    fn quiet(t_s: f64, calibration: CalibrationState, q: &[f64]) -> Sample<'_> {
        Sample {
            t_s,
            wall_s: t_s,
            mode: Mode::Holding,
            calibration,
            q,
            qd: &[0.0; 6],
            flange: Isometry3::identity(),
            target_seen: None,
            marker_seen: None,
            rig_true: None,
            rig_estimate: None,
            min_human_m: f64::INFINITY,
            min_table_m: 1.0,
            min_self_m: 1.0,
            sigma_min: 0.3,
            controller_tick_us: 1.0,
            contacts_started: 0,
            goal_reachable: true,
            acquisition_floor_s: None,
            goal_estimate: None,
            normal_estimate: None,
            field_active: false,
            human_approach_mps: f64::NAN,
            near_person_speed_mps: f64::NAN,
            human_part: None,
        }
    }

    /// A suspicion withdrawn (Suspect back to Calibrated, the old estimate kept) is not a
    /// recalibration: the move counts as recalibrated at the next new estimate only.
    #[test]
    fn a_withdrawn_suspicion_is_not_a_recalibration() {
        use CalibrationState::*;
        let config = unit_config(0.001, &[(1.0, 0.0)]);
        let mut metrics = Metrics::new(config, 10);
        let rig = Isometry3::translation(0.3, -1.5, 1.1);
        let q = [0.5; 6];
        let script = [
            (0.5, Calibrated),
            (1.1, Suspect),
            (1.2, Calibrated),
            (1.3, Suspect),
            (1.4, Recalibrating),
            (9.0, Calibrated),
        ];
        for (t_s, calibration) in script {
            metrics.observe(&Sample {
                rig_true: Some(rig),
                rig_estimate: Some(rig),
                ..quiet(t_s, calibration, &q)
            });
        }
        let summary = metrics.summary();
        let m = &summary.rig_moves[0];
        assert!(
            (m.detected_after_s.expect("detected") - 0.1).abs() < 1e-9,
            "{m:?}"
        );
        assert!(
            (m.recalibrated_after_s.expect("recalibrated") - 8.0).abs() < 1e-9,
            "{m:?}"
        );
    }

    /// Each move's window runs to the next move; the marker's share counts the frames of its
    /// first 20 s; the recalibration is in time when an estimate within 2 mm is in use by then.
    #[test]
    fn a_move_is_recalibrated_in_time_when_an_accurate_estimate_is_in_use_within_its_window() {
        use CalibrationState::*;
        let config = unit_config(0.1, &[(1.0, 0.0), (25.0, 0.5)]);
        let mut metrics = Metrics::new(config, 400);
        let before = Isometry3::translation(0.3, -1.5, 1.1);
        let after = Isometry3::translation(0.4, -1.5, 1.1);
        let q = [0.5; 6];
        for i in 0..400 {
            let t_s = i as f64 * 0.1;
            let truth = if t_s < 1.0 { before } else { after };
            // The old estimate until 6 s, then one 5 mm off, from 10 s one 1 mm off.
            let (calibration, estimate) = match t_s {
                t if t < 1.15 => (Calibrated, Some(before)),
                t if t < 6.0 => (Recalibrating, None),
                t if t < 10.0 => (
                    Calibrated,
                    Some(after * Isometry3::translation(0.005, 0.0, 0.0)),
                ),
                _ => (
                    Calibrated,
                    Some(after * Isometry3::translation(0.0, 0.001, 0.0)),
                ),
            };
            metrics.observe(&Sample {
                // A frame every other tick, the marker in one of every four frames.
                marker_seen: (i % 2 == 0).then_some(i % 8 == 0),
                rig_true: Some(truth),
                rig_estimate: estimate,
                ..quiet(t_s, calibration, &q)
            });
        }
        let summary = metrics.summary();
        let (first, second) = (&summary.rig_moves[0], &summary.rig_moves[1]);
        assert!((first.window_s - 24.0).abs() < 1e-9, "{first:?}");
        assert!((second.window_s - 15.0).abs() < 1e-9, "{second:?}");
        let fraction = first.marker_seen_fraction.expect("frames");
        assert!((fraction - 0.25).abs() < 1e-9, "{first:?}");
        assert!(
            (first.accurate_after_s.expect("accurate") - 9.0).abs() < 1e-9,
            "{first:?}"
        );
        assert!(first.recalibration_expected() && first.recalibrated_in_time());
        // The second move changes nothing: the estimate in use stays accurate (counted from
        // the end of the move, 0.5 s), but its window is too short for the promise to apply.
        assert!((second.accurate_after_s.expect("accurate") - 0.5).abs() < 1e-9);
        assert!(!second.recalibration_expected());
    }

    /// A tick inside the protective distance is the robot's when its closest point moved
    /// towards the person faster than the tolerance, the person's otherwise; each entry is
    /// listed with its part, length, depth and robot-caused ticks.
    #[test]
    fn protective_ticks_are_split_by_who_closed_the_gap() {
        let config = unit_config(0.001, &[]);
        let mut metrics = Metrics::new(config, 10);
        let q = [0.5; 6];
        // (separation m, approach m/s, speed within 2 d_p m/s, part)
        let nan = f64::NAN;
        let script = [
            (0.30, nan, nan, Some("head")),
            (0.15, nan, 0.40, Some("forearm_left")),
            (0.09, 0.30, 0.35, Some("forearm_left")), // entry 1: the arm approaches
            (0.08, 0.02, 0.10, Some("hand_left")),    // at the tolerance: the person's
            (0.07, -0.05, 0.05, Some("hand_left")),   // retreating
            (0.12, nan, 0.05, Some("hand_left")),
            (0.05, 0.0, 0.0, Some("spine_mid")), // entry 2: a still arm
            (f64::INFINITY, nan, nan, None),
            (0.06, nan, 0.5, None), // entry 3: no speed known counts as the robot's
        ];
        for (i, (d, approach, near, part)) in script.into_iter().enumerate() {
            metrics.observe(&Sample {
                wall_s: 0.0,
                mode: Mode::Tracking,
                min_human_m: d,
                human_approach_mps: approach,
                near_person_speed_mps: near,
                human_part: part,
                ..quiet(i as f64 * 0.001, CalibrationState::Calibrated, &q)
            });
        }
        let s = metrics.summary().safety;
        assert_eq!(s.robot_caused_protective_violations, 2, "{s:?}");
        assert_eq!(s.person_caused_protective_violations, 3, "{s:?}");
        assert_eq!(s.max_robot_speed_near_person_mps, Some(0.5));
        assert_eq!(s.protective_entry_count, 3);
        let parts: Vec<&str> = s
            .protective_entries
            .iter()
            .map(|e| e.part.as_str())
            .collect();
        assert_eq!(parts, ["forearm_left", "spine_mid", "unknown"]);
        let first = &s.protective_entries[0];
        assert!((first.duration_s - 0.003).abs() < 1e-12, "{first:?}");
        assert_eq!((first.min_distance_m, first.robot_caused_ticks), (0.07, 1));
        assert!((s.protective_entries[1].t_s - 0.006).abs() < 1e-12);
    }

    #[test]
    fn workspace_error_of_a_shift_is_the_shift() {
        let truth = Isometry3::from_parts(
            Translation3::new(0.3, -1.5, 1.1),
            UnitQuaternion::from_euler_angles(0.3, -0.2, 1.0),
        );
        assert!(workspace_error_mm(&truth, &truth) < 1e-9);
        // An estimate off by a pure translation d moves every point by d.
        let d = Vector3::new(0.002, -0.001, 0.0005);
        let shifted = Isometry3::from_parts(
            Translation3::from(truth.translation.vector + d),
            truth.rotation,
        );
        let ws = workspace_error_mm(&shifted, &truth);
        assert!((ws - d.norm() * 1e3).abs() < 1e-9, "{ws}");
        let (rot, tr) = pose_error(&shifted, &truth);
        assert!(rot < 1e-9 && (tr - d.norm() * 1e3).abs() < 1e-9);
        // A rotation error about the camera centre grows with the distance from it.
        let turned = Isometry3::from_parts(
            truth.translation,
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), 1e-3) * truth.rotation,
        );
        let (rot, tr) = pose_error(&turned, &truth);
        assert!((rot - 1e-3f64.to_degrees()).abs() < 1e-9 && tr < 1e-9);
        let ws = workspace_error_mm(&turned, &truth);
        // Points 1–2.5 m from the camera, 1 mrad: between 1 and 2.5 mm.
        assert!((0.8..2.6).contains(&ws), "{ws}");
    }
}
