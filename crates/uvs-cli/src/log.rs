//! The MCAP log of a run: what is written per tick, and the JSON schemas of the channels.
//!
//! Channels (all JSON messages with a JSON schema, log time = simulated time):
//!
//! | topic | schema | when |
//! |---|---|---|
//! | `/uvs/run` | `uvs.Run` | once, first: the facts `report` needs to rebuild the metrics |
//! | `/uvs/tick` | `uvs.Tick` | every control tick |
//! | `/uvs/camera` | `uvs.Camera` | every tick a frame is captured or delivered |
//! | `/uvs/events` | `uvs.Event` | mode and calibration changes, calibration stalls, rig moves, contacts, protective-distance entries |
//! | `/uvs/summary` | `uvs.Summary` | once, last |
//! | `/tf` | `foxglove.FrameTransforms` | 30 Hz |
//! | `/scene` | `foxglove.SceneUpdate` | 30 Hz |
//!
//! Non-finite numbers have no JSON form: a distance that is infinite (nobody near) is logged as
//! `null`, and every reader maps `null` back to +∞.

use std::collections::BTreeMap;
use std::collections::VecDeque;
use std::fs::File;
use std::io::{BufWriter, Write};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::mpsc::{Receiver, SyncSender, TrySendError, sync_channel};
use std::thread::JoinHandle;

use nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use serde::{Deserialize, Serialize};
use serde_json::{Value, json};
use uvs_core::calibration::{CalibrationState, MAX_MARKER_POINTS};
use uvs_core::controller::{CalibrationStall, Diagnostics};
use uvs_core::robot::Capsule;
use uvs_sim::episode::{Episode, Event, Recorder, TickRecord};
use uvs_sim::metrics::{MetricsConfig, NamedJoint, Sources, Summary};
use uvs_sim::world::ContactOther;

use crate::live::LiveTap;

/// Rate of `/tf` and `/scene` (Hz).
pub const SCENE_HZ: f64 = 30.0;

/// Why a recorder stopped the episode.
#[derive(Debug, thiserror::Error)]
pub enum RecordError {
    /// Ctrl-C.
    #[error("interrupted")]
    Interrupted,
    /// Writing the log failed.
    #[error("writing the log: {0}")]
    Mcap(#[from] mcap::McapError),
    /// Encoding a message failed.
    #[error("encoding a message: {0}")]
    Json(#[from] serde_json::Error),
    /// The writer thread stopped (its error is reported by `finish`).
    #[error("the log writer stopped")]
    WriterStopped,
    /// A camera image could not be encoded.
    #[error("encoding a camera image: {0}")]
    Image(String),
    /// The live server refused a channel.
    #[error("serving live: {0}")]
    Live(String),
}

/// A pose as Foxglove writes it.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct Pose {
    /// Position (m).
    pub position: Xyz,
    /// Orientation.
    pub orientation: Quat,
}

/// A 3-vector.
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct Xyz {
    /// x.
    #[serde(deserialize_with = "nan_if_null")]
    pub x: f64,
    /// y.
    #[serde(deserialize_with = "nan_if_null")]
    pub y: f64,
    /// z.
    #[serde(deserialize_with = "nan_if_null")]
    pub z: f64,
}

/// A quaternion (x, y, z, w).
#[derive(Debug, Clone, Copy, Serialize, Deserialize, PartialEq)]
pub struct Quat {
    /// x.
    #[serde(deserialize_with = "nan_if_null")]
    pub x: f64,
    /// y.
    #[serde(deserialize_with = "nan_if_null")]
    pub y: f64,
    /// z.
    #[serde(deserialize_with = "nan_if_null")]
    pub z: f64,
    /// w.
    #[serde(deserialize_with = "nan_if_null")]
    pub w: f64,
}

impl From<&Isometry3<f64>> for Pose {
    fn from(p: &Isometry3<f64>) -> Self {
        Self {
            position: Xyz::from(&p.translation.vector),
            orientation: Quat::from(&p.rotation),
        }
    }
}

impl From<&Vector3<f64>> for Xyz {
    fn from(v: &Vector3<f64>) -> Self {
        Self {
            x: v.x,
            y: v.y,
            z: v.z,
        }
    }
}

impl From<&UnitQuaternion<f64>> for Quat {
    fn from(q: &UnitQuaternion<f64>) -> Self {
        Self {
            x: q.i,
            y: q.j,
            z: q.k,
            w: q.w,
        }
    }
}

impl Quat {
    /// The unit quaternion, bit for bit (no renormalisation).
    pub fn unit(&self) -> UnitQuaternion<f64> {
        UnitQuaternion::new_unchecked(Quaternion::new(self.w, self.x, self.y, self.z))
    }
}

impl Pose {
    /// The isometry, bit for bit.
    pub fn iso(&self) -> Isometry3<f64> {
        Isometry3::from_parts(
            Translation3::new(self.position.x, self.position.y, self.position.z),
            self.orientation.unit(),
        )
    }
}

/// `None` for a non-finite value (JSON has none).
pub fn fin(x: f64) -> Option<f64> {
    x.is_finite().then_some(x)
}

/// The once-per-run facts (`/uvs/run`): the metrics configuration and what the plots need.
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct RunInfo {
    /// Scenario name.
    pub scenario: String,
    /// Its description.
    pub description: String,
    /// Seed.
    pub seed: u64,
    /// Control period (s).
    pub dt_s: f64,
    /// Episode length (s).
    pub duration_s: f64,
    /// Ticks planned.
    pub ticks_total: usize,
    /// Names of the joint coordinates, in `q` order (fixed joints left out).
    pub joint_names: Vec<String>,
    /// Link names (the `/tf` frames of the links).
    pub link_names: Vec<String>,
    /// Joint lower limits (rad).
    pub lower: Vec<f64>,
    /// Joint upper limits (rad).
    pub upper: Vec<f64>,
    /// Joint speed limits (rad/s); `null`: unlimited.
    pub velocity_limits: Vec<Option<f64>>,
    /// Start times of the rig moves inside the episode (s).
    pub rig_move_times_s: Vec<f64>,
    /// Their lengths (s).
    pub rig_move_durations_s: Vec<f64>,
    /// Controller tracking standoff (m).
    pub tracking_standoff_m: f64,
    /// Controller orientation offset.
    pub orientation_offset: Quat,
    /// Controller protective distance to people (m).
    pub protective_distance_m: f64,
    /// Table top height (m).
    pub table_height_m: f64,
    /// Potential-field thresholds (m): human, table, self-collision.
    pub field_thresholds_m: FieldThresholds,
    /// Where the sensor data came from (older logs: simulated).
    #[serde(default)]
    pub sources: Sources,
    /// The joints the summary reports by name (older logs: none).
    #[serde(default)]
    pub named_joints: Vec<NamedJoint>,
    /// A randomized scenario's draws for this seed (absent: a single cell).
    #[serde(default, skip_serializing_if = "std::collections::BTreeMap::is_empty")]
    pub drawn: std::collections::BTreeMap<String, f64>,
}

/// Potential-field thresholds (m).
#[derive(Debug, Clone, Serialize, Deserialize, PartialEq)]
pub struct FieldThresholds {
    /// People.
    pub human: f64,
    /// Table.
    pub table: f64,
    /// Link–link.
    pub self_collision: f64,
}

impl RunInfo {
    /// The facts of `episode` before its first tick.
    pub fn of(episode: &Episode) -> Self {
        let s = episode.scenario();
        let model = episode.model();
        let config = episode.controller().config();
        let metrics = episode.metrics_config();
        let duration_s = episode.duration_s();
        Self {
            scenario: s.name.clone(),
            description: s.description.clone(),
            seed: episode.seed(),
            dt_s: metrics.dt_s,
            duration_s,
            ticks_total: episode.ticks_total(),
            joint_names: model.joint_names().map(str::to_string).collect(),
            link_names: model.links().iter().map(|l| l.name.clone()).collect(),
            lower: model.lower_limits().to_vec(),
            upper: model.upper_limits().to_vec(),
            velocity_limits: model.velocity_limits().iter().map(|v| fin(*v)).collect(),
            rig_move_times_s: metrics.rig_move_times_s.clone(),
            rig_move_durations_s: metrics.rig_move_durations_s.clone(),
            tracking_standoff_m: metrics.tracking_standoff_m,
            orientation_offset: Quat::from(&metrics.orientation_offset),
            sources: metrics.sources,
            named_joints: metrics.named_joints.clone(),
            drawn: metrics.drawn.clone(),
            protective_distance_m: config.protective_distance_m,
            table_height_m: s.table_height_m,
            field_thresholds_m: FieldThresholds {
                human: config.impedance.human.threshold,
                table: config.impedance.table.threshold,
                self_collision: config.impedance.self_collision.threshold,
            },
        }
    }

    /// The metrics configuration it stands for.
    pub fn metrics_config(&self) -> MetricsConfig {
        MetricsConfig {
            scenario: self.scenario.clone(),
            seed: self.seed,
            dt_s: self.dt_s,
            lower: self.lower.clone(),
            upper: self.upper.clone(),
            velocity_limits: self
                .velocity_limits
                .iter()
                .map(|v| v.unwrap_or(f64::INFINITY))
                .collect(),
            rig_move_times_s: self.rig_move_times_s.clone(),
            rig_move_durations_s: self.rig_move_durations_s.clone(),
            tracking_standoff_m: self.tracking_standoff_m,
            orientation_offset: self.orientation_offset.unit(),
            sources: self.sources,
            named_joints: self.named_joints.clone(),
            drawn: self.drawn.clone(),
            protective_distance_m: self.protective_distance_m,
        }
    }
}

/// One `/uvs/tick` message as written (see [`TickIn`] for reading).
#[derive(Serialize)]
struct TickOut {
    index: usize,
    t_s: f64,
    wall_s: f64,
    controller_tick_us: f64,
    mode: &'static str,
    /// The calibrator state the metrics use (calibrated when the scenario fixes it).
    calibration: String,
    q: Vec<f64>,
    qd: Vec<f64>,
    q_measured: Vec<f64>,
    q_cmd: Option<Vec<f64>>,
    qdot_cmd: Option<Vec<f64>>,
    flange: Pose,
    /// The true target and rig (null with live cameras: nobody knows them).
    target: Option<Pose>,
    target_seen: bool,
    /// On a tick a camera frame arrived: whether it showed the end-effector marker in both
    /// images.
    #[serde(skip_serializing_if = "Option::is_none")]
    marker_seen: Option<bool>,
    rig_true: Option<Pose>,
    rig_estimate: Option<Pose>,
    /// True distances (m; null: nobody/nothing).
    min_human_m: Option<f64>,
    min_table_m: Option<f64>,
    min_self_m: Option<f64>,
    /// Smallest singular value of the true tip Jacobian (null: fewer than 6 joints).
    sigma_min: Option<f64>,
    contacts_started: usize,
    /// Whether the true tracking goal could be reached (judged on tracking ticks).
    goal_reachable: bool,
    /// On a stint's first tracking tick: the bang-bang floor of the move to the goal (s).
    #[serde(skip_serializing_if = "Option::is_none")]
    acquisition_floor_s: Option<f64>,
    /// The controller's tracking goal and the target normal it stands off along (base), in
    /// `tracking`.
    goal: Option<[f64; 3]>,
    goal_normal: Option<[f64; 3]>,
    /// Whether a repulsive field acted on the virtual mass.
    field_active: bool,
    /// Speed and separation (m/s; absent: no link that close to the person): the arm's
    /// largest speed towards the person inside the protective distance, and its largest
    /// speed within twice it; and the body segment nearest the arm while inside.
    #[serde(skip_serializing_if = "Option::is_none")]
    human_approach_mps: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    near_person_speed_mps: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    human_part: Option<&'static str>,
    person_head: [Option<f32>; 3],
    person_hand_left: [Option<f32>; 3],
    person_hand_right: [Option<f32>; 3],
    controller: ControllerOut,
}

/// Diagnostics are logged at f32 precision (9 significant digits; smaller and faster to write);
/// the fields the metrics read are full f64.
fn f(x: f64) -> Option<f32> {
    x.is_finite().then_some(x as f32)
}

fn v3f(v: &Vector3<f64>) -> [Option<f32>; 3] {
    [f(v.x), f(v.y), f(v.z)]
}

fn m3f(m: &nalgebra::Matrix3<f64>) -> [Option<f32>; 9] {
    // Row-major.
    std::array::from_fn(|i| f(m[(i / 3, i % 3)]))
}

#[derive(Serialize)]
struct ForcesOut {
    attraction: [Option<f32>; 3],
    elbow: [Option<f32>; 3],
    wrist: [Option<f32>; 3],
    table: [Option<f32>; 3],
    base_column: [Option<f32>; 3],
    self_collision: [Option<f32>; 3],
    human: [Option<f32>; 3],
    obstacle: [Option<f32>; 3],
    fields: [Option<f32>; 3],
    total: [Option<f32>; 3],
}

#[derive(Serialize)]
struct TargetCamOut {
    t_s: Option<f64>,
    p_cam: [Option<f32>; 3],
    v_cam: [Option<f32>; 3],
    cov_p_cam: [Option<f32>; 9],
    cov_v_cam: [Option<f32>; 9],
    cov_pv_cam: [Option<f32>; 9],
    status: String,
    since_update_s: Option<f32>,
    since_stereo_update_s: Option<f32>,
}

#[derive(Serialize)]
struct TargetBaseOut {
    p: [Option<f32>; 3],
    v: [Option<f32>; 3],
}

#[derive(Serialize)]
struct IkOut {
    sigma_min: Option<f32>,
    damping: Option<f32>,
    velocity_scale: Option<f32>,
    position_limited: bool,
}

#[derive(Serialize)]
struct FilterOut {
    status: String,
    active_dampers: usize,
    dropped_dampers: usize,
    uncontrollable_pairs: usize,
    min_distance_m: Option<f32>,
    correction_norm: Option<f32>,
    iterations: u32,
    relaxed_acceleration: bool,
    margin_rows: usize,
    damper_shortfall_mps: Option<f32>,
    margin_shortfall: Option<f32>,
    solves: u32,
    /// Solves by clarabel (the active-set method's backup); `active_set`: the command is that
    /// method's exact solution.
    clarabel_solves: u32,
    active_set: bool,
}

#[derive(Serialize)]
struct ControllerOut {
    calibration: String,
    base_T_cam: Option<Pose>,
    /// The estimate's 1-σ uncertainty: camera position (mm) and rotation (deg) about the base
    /// axes (null: no estimate, or a fixed transform).
    base_T_cam_std_mm: Option<[Option<f32>; 3]>,
    base_T_cam_std_deg: Option<[Option<f32>; 3]>,
    mass_goal: [Option<f32>; 3],
    mass_x: [Option<f32>; 3],
    mass_v: [Option<f32>; 3],
    mass_orientation: [Option<f32>; 4],
    forces: ForcesOut,
    elbow_margin_rad: Option<f32>,
    wrist_margin_rad: Option<f32>,
    base_column_distance_m: Option<f32>,
    min_human_distance_m: Option<f32>,
    /// How far the closest person is inside the protective separation (m; negative:
    /// outside; null: nobody near).
    separation_shortfall_m: Option<f32>,
    min_table_distance_m: Option<f32>,
    min_self_distance_m: Option<f32>,
    tracking_error_rad: Option<f32>,
    pairs: usize,
    untracked_joints: usize,
    unplaced_people: usize,
    fault: Option<String>,
    /// Why the robot could not be moved (`uvs-cli run`: e_stopped, link_down, ...).
    #[serde(skip_serializing_if = "Option::is_none")]
    halt: Option<&'static str>,
    /// Why the calibration in progress has not finished after 20 s (marker_rarely_seen, ...).
    #[serde(skip_serializing_if = "Option::is_none")]
    calibration_stall: Option<&'static str>,
    target_cam: Option<TargetCamOut>,
    target_base: Option<TargetBaseOut>,
    target_update: Option<String>,
    calibration_update: Option<String>,
    /// A re-estimation adopted from the calibration worker since the previous tick.
    #[serde(skip_serializing_if = "Option::is_none")]
    calibration_adopted: Option<String>,
    ik: IkOut,
    filter: FilterOut,
}

fn controller_out(d: &Diagnostics) -> ControllerOut {
    let fo = &d.forces;
    let o = &d.mass.orientation;
    ControllerOut {
        calibration: d.calibration.to_string(),
        base_T_cam: d.base_T_cam.as_ref().map(Pose::from),
        base_T_cam_std_mm: d.base_T_cam_std.map(|(t, _)| v3f(&t)),
        base_T_cam_std_deg: d.base_T_cam_std.map(|(_, r)| v3f(&r)),
        mass_goal: v3f(&d.mass_goal),
        mass_x: v3f(&d.mass.x),
        mass_v: v3f(&d.mass.v),
        mass_orientation: [f(o.i), f(o.j), f(o.k), f(o.w)],
        forces: ForcesOut {
            attraction: v3f(&fo.attraction),
            elbow: v3f(&fo.elbow),
            wrist: v3f(&fo.wrist),
            table: v3f(&fo.table),
            base_column: v3f(&fo.base_column),
            self_collision: v3f(&fo.self_collision),
            human: v3f(&fo.human),
            obstacle: v3f(&fo.obstacle),
            fields: v3f(&fo.fields),
            total: v3f(&fo.total),
        },
        elbow_margin_rad: f(fo.elbow_margin_rad),
        wrist_margin_rad: f(fo.wrist_margin_rad),
        base_column_distance_m: f(fo.base_column_distance_m),
        min_human_distance_m: f(d.min_human_distance_m),
        separation_shortfall_m: f(d.separation_shortfall_m),
        min_table_distance_m: f(d.min_table_distance_m),
        min_self_distance_m: f(d.min_self_distance_m),
        tracking_error_rad: f(d.tracking_error_rad),
        pairs: d.pairs,
        untracked_joints: d.untracked_joints,
        unplaced_people: d.unplaced_people,
        fault: d.fault.map(|x| format!("{x:?}")),
        halt: d.halt.map(uvs_core::controller::Halt::name),
        calibration_stall: d.calibration_stall.as_ref().map(CalibrationStall::name),
        target_cam: d.target_cam.map(|t| TargetCamOut {
            t_s: fin(t.t_s),
            p_cam: v3f(&t.p_cam),
            v_cam: v3f(&t.v_cam),
            cov_p_cam: m3f(&t.cov_p_cam),
            cov_v_cam: m3f(&t.cov_v_cam),
            cov_pv_cam: m3f(&t.cov_pv_cam),
            status: format!("{:?}", t.status),
            since_update_s: f(t.since_update_s),
            since_stereo_update_s: f(t.since_stereo_update_s),
        }),
        target_base: d.target_base.map(|(p, v)| TargetBaseOut {
            p: v3f(&p),
            v: v3f(&v),
        }),
        target_update: d.target_update.map(|u| format!("{u:?}")),
        calibration_update: d.calibration_update.map(|u| format!("{u:?}")),
        calibration_adopted: d.calibration_adopted.map(|a| format!("{a:?}")),
        ik: IkOut {
            sigma_min: f(d.ik.sigma_min),
            damping: f(d.ik.damping),
            velocity_scale: f(d.ik.velocity_scale),
            position_limited: d.ik.position_limited,
        },
        filter: FilterOut {
            status: format!("{:?}", d.filter.status),
            active_dampers: d.filter.active_dampers,
            dropped_dampers: d.filter.dropped_dampers,
            uncontrollable_pairs: d.filter.uncontrollable_pairs,
            min_distance_m: f(d.filter.min_distance_m),
            correction_norm: f(d.filter.correction_norm),
            iterations: d.filter.iterations,
            relaxed_acceleration: d.filter.relaxed_acceleration,
            margin_rows: d.filter.margin_rows,
            damper_shortfall_mps: f(d.filter.damper_shortfall),
            margin_shortfall: f(d.filter.margin_shortfall),
            solves: d.filter.solves,
            clarabel_solves: d.filter.clarabel_solves,
            active_set: d.filter.active_set,
        },
    }
}

/// The names of the forces in `/uvs/tick`'s `controller.forces`, in plot order.
pub const FORCE_NAMES: [&str; 10] = [
    "attraction",
    "elbow",
    "wrist",
    "table",
    "base_column",
    "self_collision",
    "human",
    "obstacle",
    "fields",
    "total",
];

/// A number the writer could only write as `null` (serde_json's NaN and ±∞) reads back as NaN:
/// a run whose arm blew up still has a log `report` can read, and NaN fails every bound.
fn nan_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<f64, D::Error> {
    Ok(Option::<f64>::deserialize(d)?.unwrap_or(f64::NAN))
}

/// [`nan_if_null`] for every element.
fn nans_if_null<'de, D: serde::Deserializer<'de>>(d: D) -> Result<Vec<f64>, D::Error> {
    Ok(Vec::<Option<f64>>::deserialize(d)?
        .into_iter()
        .map(|v| v.unwrap_or(f64::NAN))
        .collect())
}

/// What `report` reads back from a `/uvs/tick` message (unknown fields ignored).
#[derive(Debug, Clone, Deserialize)]
pub struct TickIn {
    /// Simulated time (s).
    pub t_s: f64,
    /// Wall time (s).
    pub wall_s: f64,
    /// Controller step (µs).
    #[serde(deserialize_with = "nan_if_null")]
    pub controller_tick_us: f64,
    /// Mode name.
    pub mode: String,
    /// Calibration state name.
    pub calibration: String,
    /// True joints (rad; a value that was not finite reads as NaN).
    #[serde(deserialize_with = "nans_if_null")]
    pub q: Vec<f64>,
    /// True joint speeds (rad/s; likewise).
    #[serde(deserialize_with = "nans_if_null")]
    pub qd: Vec<f64>,
    /// Flange.
    pub flange: Pose,
    /// True target (null with live cameras).
    pub target: Option<Pose>,
    /// Target seen in both images.
    pub target_seen: bool,
    /// On a tick a camera frame arrived: whether it showed the end-effector marker in both
    /// images (null: no frame this tick, or a log from before it was recorded).
    #[serde(default)]
    pub marker_seen: Option<bool>,
    /// True rig (null with live cameras).
    pub rig_true: Option<Pose>,
    /// Estimated rig.
    pub rig_estimate: Option<Pose>,
    /// True distances (null = +∞).
    pub min_human_m: Option<f64>,
    /// Table.
    pub min_table_m: Option<f64>,
    /// Self.
    pub min_self_m: Option<f64>,
    /// Smallest singular value of the true tip Jacobian (older logs and arms of fewer than 6
    /// joints: null).
    #[serde(default)]
    pub sigma_min: Option<f64>,
    /// Contacts started.
    pub contacts_started: usize,
    /// Whether the true tracking goal could be reached (logs before it: always).
    #[serde(default = "yes")]
    pub goal_reachable: bool,
    /// On a stint's first tracking tick: the bang-bang floor of the move to the goal (s).
    #[serde(default)]
    pub acquisition_floor_s: Option<f64>,
    /// The controller's tracking goal (base, m).
    #[serde(default)]
    pub goal: Option<[f64; 3]>,
    /// The target normal it stands off along.
    #[serde(default)]
    pub goal_normal: Option<[f64; 3]>,
    /// Whether a repulsive field acted on the virtual mass.
    #[serde(default)]
    pub field_active: bool,
    /// The arm's largest speed towards the person inside the protective distance (m/s;
    /// null: no link inside; older logs: never recorded, so every tick inside counts as
    /// robot-caused).
    #[serde(default)]
    pub human_approach_mps: Option<f64>,
    /// Its largest speed within twice the protective distance (m/s).
    #[serde(default)]
    pub near_person_speed_mps: Option<f64>,
    /// The body segment nearest the arm while inside.
    #[serde(default)]
    pub human_part: Option<String>,
    /// Person's head (m).
    #[serde(default)]
    pub person_head: Option<[Option<f64>; 3]>,
    /// Left hand.
    #[serde(default)]
    pub person_hand_left: Option<[Option<f64>; 3]>,
    /// Right hand.
    #[serde(default)]
    pub person_hand_right: Option<[Option<f64>; 3]>,
    /// Controller side (for the plots).
    #[serde(default)]
    pub controller: Option<ControllerIn>,
}

fn yes() -> bool {
    true
}

/// The part of the controller's diagnostics the plots use.
#[derive(Debug, Clone, Deserialize)]
pub struct ControllerIn {
    /// Forces by name (N).
    #[serde(default)]
    pub forces: BTreeMap<String, [Option<f64>; 3]>,
}

/// Parse a mode name.
pub fn parse_calibration(name: &str) -> Option<CalibrationState> {
    [
        CalibrationState::Uncalibrated,
        CalibrationState::Collecting,
        CalibrationState::Calibrated,
        CalibrationState::Suspect,
        CalibrationState::Recalibrating,
    ]
    .into_iter()
    .find(|c| c.to_string() == name)
}

/// Foxglove time.
#[derive(Serialize, Clone, Copy)]
pub(crate) struct Stamp {
    sec: u64,
    nsec: u64,
}

pub(crate) fn stamp(t_s: f64) -> Stamp {
    let ns = (t_s.max(0.0) * 1e9).round() as u64;
    Stamp {
        sec: ns / 1_000_000_000,
        nsec: ns % 1_000_000_000,
    }
}

/// Foxglove colour.
#[derive(Serialize, Clone, Copy)]
struct Color {
    r: f32,
    g: f32,
    b: f32,
    a: f32,
}

const fn color(r: f32, g: f32, b: f32, a: f32) -> Color {
    Color { r, g, b, a }
}

#[derive(Serialize)]
struct FrameTransform {
    timestamp: Stamp,
    parent_frame_id: &'static str,
    child_frame_id: String,
    translation: Xyz,
    rotation: Quat,
}

fn frame(timestamp: Stamp, child: &str, p: &Isometry3<f64>) -> FrameTransform {
    FrameTransform {
        timestamp,
        parent_frame_id: "base",
        child_frame_id: child.to_string(),
        translation: Xyz::from(&p.translation.vector),
        rotation: Quat::from(&p.rotation),
    }
}

#[derive(Serialize)]
struct FrameTransforms {
    transforms: Vec<FrameTransform>,
}

/// A message on its way to the writer thread.
#[derive(Serialize)]
#[serde(untagged)]
enum Payload {
    Tick(Box<TickOut>),
    Tf(FrameTransforms),
    Scene(Box<SceneUpdate>),
    Value(Value),
    Summary(Box<Summary>),
    /// A grey camera image, encoded (JPEG, base64) by the writer thread.
    #[serde(skip)]
    Image(Box<RawImage>),
}

/// A camera image as the episode hands it over: 8-bit grey pixels, row by row.
struct RawImage {
    t_capture_s: f64,
    frame_id: &'static str,
    width: i32,
    height: i32,
    pixels: Vec<u8>,
}

/// JPEG quality of the logged camera images (OpenCV's 0–100).
const JPEG_QUALITY: i32 = 85;

/// `foxglove.CompressedImage` of a raw image.
fn compressed_image(image: &RawImage) -> Result<Value, RecordError> {
    use uvs_vision::opencv::core;
    let mat = core::Mat::new_rows_cols_with_data(image.height, image.width, &image.pixels)
        .map_err(|e| RecordError::Image(e.to_string()))?;
    compressed_image_of(&mat, image.t_capture_s, image.frame_id)
}

/// `foxglove.CompressedImage` (JPEG) of an 8-bit image captured at `t_s`, in `frame_id`.
///
/// # Errors
/// The image cannot be encoded.
pub fn compressed_image_of(
    image: &impl uvs_vision::opencv::core::ToInputArray,
    t_s: f64,
    frame_id: &str,
) -> Result<Value, RecordError> {
    use base64::Engine;
    use uvs_vision::opencv::{core, imgcodecs};
    let mut jpeg = core::Vector::<u8>::new();
    let params = core::Vector::<i32>::from_slice(&[imgcodecs::IMWRITE_JPEG_QUALITY, JPEG_QUALITY]);
    imgcodecs::imencode(".jpg", image, &mut jpeg, &params)
        .map_err(|e| RecordError::Image(e.to_string()))?;
    Ok(json!({
        "timestamp": stamp(t_s),
        "frame_id": frame_id,
        "data": base64::engine::general_purpose::STANDARD.encode(jpeg.as_slice()),
        "format": "jpeg",
    }))
}

/// `foxglove.ImageAnnotations` of detections at `t_s`: each marker's outline (the target's
/// orange, the others green) and its id.
pub fn image_annotations(t_s: f64, detections: &[uvs_vision::Detection], target_id: i32) -> Value {
    let points: Vec<Value> = detections
        .iter()
        .map(|d| {
            let colour = if d.id == target_id {
                color(1.0, 0.55, 0.1, 1.0)
            } else {
                color(0.2, 0.8, 0.3, 1.0)
            };
            json!({
                "timestamp": stamp(t_s),
                "type": 2,
                "points": d.corners.iter().map(|c| json!({"x": c.x, "y": c.y})).collect::<Vec<_>>(),
                "outline_color": colour,
                "outline_colors": [],
                "fill_color": color(0.0, 0.0, 0.0, 0.0),
                "thickness": 2.0,
            })
        })
        .collect();
    let texts: Vec<Value> = detections
        .iter()
        .map(|d| {
            json!({
                "timestamp": stamp(t_s),
                "position": {"x": d.corners[0].x, "y": d.corners[0].y - 4.0},
                "text": d.id.to_string(),
                "font_size": 14.0,
                "text_color": color(1.0, 1.0, 0.2, 1.0),
                "background_color": color(0.0, 0.0, 0.0, 0.5),
            })
        })
        .collect();
    json!({"circles": [], "points": points, "texts": texts})
}

type Queued = (u16, f64, Payload);

pub(crate) fn write_message(
    w: &mut mcap::Writer<BufWriter<File>>,
    sequence: &mut u32,
    channel: u16,
    t_s: f64,
    data: &[u8],
) -> Result<(), RecordError> {
    let ns = (t_s.max(0.0) * 1e9).round() as u64;
    *sequence = sequence.wrapping_add(1);
    w.write_to_known_channel(
        &mcap::records::MessageHeader {
            channel_id: channel,
            sequence: *sequence,
            log_time: ns,
            publish_time: ns,
        },
        data,
    )?;
    Ok(())
}

pub(crate) fn close(mut w: mcap::Writer<BufWriter<File>>) -> Result<(), RecordError> {
    w.finish()?;
    w.into_inner().flush().map_err(mcap::McapError::Io)?;
    Ok(())
}

/// The writer thread: encodes and writes what the episode's thread queues, and finishes the
/// file when the queue closes or a write fails (then the queue refuses further messages).
fn writer_thread(
    mut w: mcap::Writer<BufWriter<File>>,
    queue: Receiver<Queued>,
    mut sequence: u32,
    mut live: Option<LiveTap>,
) -> Result<(), RecordError> {
    let mut buffer = Vec::with_capacity(16 * 1024);
    let mut result = Ok(());
    for (channel, t_s, payload) in queue {
        buffer.clear();
        let encoded = match &payload {
            Payload::Image(image) => compressed_image(image)
                .and_then(|v| serde_json::to_writer(&mut buffer, &v).map_err(RecordError::from)),
            other => serde_json::to_writer(&mut buffer, other).map_err(RecordError::from),
        };
        result = encoded.and_then(|()| write_message(&mut w, &mut sequence, channel, t_s, &buffer));
        if result.is_err() {
            break;
        }
        if let Some(live) = live.as_mut() {
            live.forward(channel, t_s, &buffer);
        }
    }
    result.and(close(w))
}

/// Sphere and cube primitives (same fields).
#[derive(Serialize)]
struct Solid {
    pose: Pose,
    size: Xyz,
    color: Color,
}

#[derive(Serialize)]
struct Cylinder {
    pose: Pose,
    size: Xyz,
    bottom_scale: f64,
    top_scale: f64,
    color: Color,
}

#[derive(Serialize)]
struct Arrow {
    pose: Pose,
    shaft_length: f64,
    shaft_diameter: f64,
    head_length: f64,
    head_diameter: f64,
    color: Color,
}

#[derive(Serialize)]
struct Entity {
    timestamp: Stamp,
    frame_id: &'static str,
    id: &'static str,
    lifetime: Stamp,
    frame_locked: bool,
    metadata: [u8; 0],
    arrows: Vec<Arrow>,
    cubes: Vec<Solid>,
    spheres: Vec<Solid>,
    cylinders: Vec<Cylinder>,
    lines: [u8; 0],
    triangles: [u8; 0],
    texts: [u8; 0],
    models: [u8; 0],
}

impl Entity {
    fn new(t_s: f64, id: &'static str) -> Self {
        Self {
            timestamp: stamp(t_s),
            frame_id: "base",
            id,
            lifetime: Stamp { sec: 0, nsec: 0 },
            frame_locked: false,
            metadata: [],
            arrows: Vec::new(),
            cubes: Vec::new(),
            spheres: Vec::new(),
            cylinders: Vec::new(),
            lines: [],
            triangles: [],
            texts: [],
            models: [],
        }
    }
}

#[derive(Serialize)]
struct SceneUpdate {
    deletions: [u8; 0],
    entities: [Entity; 5],
}

fn at(p: &Vector3<f64>, rotation: UnitQuaternion<f64>) -> Pose {
    Pose::from(&Isometry3::from_parts(Translation3::from(*p), rotation))
}

fn cube(d: f64) -> Xyz {
    Xyz { x: d, y: d, z: d }
}

/// Cylinder + two spheres for a capsule (Foxglove has no capsule primitive).
fn capsule_shapes(c: &Capsule, col: Color, e: &mut Entity) {
    let axis = c.b - c.a;
    let len = axis.norm();
    let d = 2.0 * c.radius;
    if len > 1e-9 {
        let rot = UnitQuaternion::rotation_between(&Vector3::z(), &axis).unwrap_or_else(|| {
            UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
        });
        e.cylinders.push(Cylinder {
            pose: at(&((c.a + c.b) * 0.5), rot),
            size: Xyz { x: d, y: d, z: len },
            bottom_scale: 1.0,
            top_scale: 1.0,
            color: col,
        });
    }
    for p in [c.a, c.b] {
        e.spheres.push(Solid {
            pose: at(&p, UnitQuaternion::identity()),
            size: cube(d),
            color: col,
        });
    }
}

/// The static parts of the scene (table, boxes) as SceneEntity JSON.
struct Cell {
    table_height_m: f64,
    boxes: Vec<(Isometry3<f64>, Vector3<f64>)>,
    right_T_left: Isometry3<f64>,
}

/// Channel ids.
struct Channels {
    tick: u16,
    camera: u16,
    events: u16,
    summary: u16,
    tf: u16,
    scene: u16,
    /// Rendered mode: `[left, right]` images and their detections.
    images: Option<[(u16, u16); 2]>,
}

/// How the writer's queue behaved (`run` reports it in `summary.json`'s `timing`).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct QueueStats {
    /// Most messages held back at once because the writer's queue was full.
    pub backlog_max: usize,
    /// Sends that had to wait for the writer (the backlog was at [`MAX_BACKLOG`]).
    pub waits: usize,
}

/// Messages a recorder that must not block holds back before it waits for the writer after
/// all (about 10 s of ticks: a disk that slow for that long is a fault, not a hiccup).
pub const MAX_BACKLOG: usize = 100_000;

/// Messages the writer thread's queue holds (about a second of ticks).
const WRITER_QUEUE: usize = 1024;

/// The MCAP recorder: one message per tick on `/uvs/tick`, the rest as described in the module.
pub struct McapRecorder {
    queue: Option<SyncSender<Queued>>,
    /// With [`Self::never_waiting`]: what the full queue could not take yet, oldest first.
    backlog: VecDeque<Queued>,
    never_wait: bool,
    queue_stats: QueueStats,
    thread: Option<JoinHandle<Result<(), RecordError>>>,
    channels: Channels,
    calibration: CalibrationState,
    next_scene_s: f64,
    link_names: Vec<String>,
    cell: Cell,
    interrupt: Arc<AtomicBool>,
    /// Points of the end-effector marker model (the slots of a camera frame that are used).
    marker_points: usize,
    /// Rendered mode: camera images logged per second (0: none), and the next one's time.
    image_rate_hz: f64,
    next_image_s: f64,
}

/// The JSON schema uvs writes for a message type.
pub fn schema_of(name: &str) -> Value {
    match name {
        "foxglove.FrameTransforms" => frame_transforms_schema(),
        "foxglove.SceneUpdate" => scene_update_schema(),
        other => json!({"title": other, "type": "object"}),
    }
}

/// Camera images logged per second by default (rendered mode).
pub const DEFAULT_IMAGE_RATE_HZ: f64 = 5.0;

impl McapRecorder {
    /// Log `rate_hz` camera images a second in rendered mode (0: none; default
    /// [`DEFAULT_IMAGE_RATE_HZ`]): at 30 Hz the JPEGs would make the log about 10 times larger.
    pub fn with_image_rate(mut self, rate_hz: f64) -> Self {
        self.image_rate_hz = rate_hz.max(0.0);
        self
    }

    /// The rendered images of a capture tick, and what the detector found in them, when one
    /// is due.
    fn images(&mut self, tick: &TickRecord<'_>) -> Result<(), RecordError> {
        let (Some(rendered), Some(channels)) = (tick.rendered, self.channels.images) else {
            return Ok(());
        };
        if self.image_rate_hz <= 0.0 || tick.t_s + 1e-9 < self.next_image_s {
            return Ok(());
        }
        self.next_image_s = tick.t_s + 1.0 / self.image_rate_hz;
        use uvs_vision::opencv::prelude::*;
        let frames = ["camera_left", "camera_right"];
        for (k, ((image, detections), (image_channel, annotation_channel))) in rendered
            .images()
            .into_iter()
            .zip(rendered.detections())
            .zip(channels)
            .enumerate()
        {
            if image.empty() {
                continue; // a blinded camera
            }
            let pixels = image
                .data_bytes()
                .map_err(|e| RecordError::Image(e.to_string()))?
                .to_vec();
            self.send(
                image_channel,
                tick.t_s,
                Payload::Image(Box::new(RawImage {
                    t_capture_s: tick.t_s,
                    frame_id: frames[k],
                    width: image.cols(),
                    height: image.rows(),
                    pixels,
                })),
            )?;
            self.write_value(
                annotation_channel,
                tick.t_s,
                image_annotations(tick.t_s, detections, rendered.ids().target),
            )?;
        }
        Ok(())
    }

    /// Open `path` (which must be creatable) and write `/uvs/run`.
    ///
    /// # Errors
    /// The file cannot be created or written.
    pub fn create(
        path: &std::path::Path,
        episode: &Episode,
        info: &RunInfo,
        interrupt: Arc<AtomicBool>,
    ) -> Result<Self, RecordError> {
        Self::create_with_queue(path, episode, info, interrupt, WRITER_QUEUE, None)
    }

    /// [`Self::create`], every message also handed to the live server's `tap` as it is written
    /// (see [`crate::live`]).
    ///
    /// # Errors
    /// The file cannot be created or written, or the live server refused a channel.
    pub fn create_live(
        path: &std::path::Path,
        episode: &Episode,
        info: &RunInfo,
        interrupt: Arc<AtomicBool>,
        tap: LiveTap,
    ) -> Result<Self, RecordError> {
        Self::create_with_queue(path, episode, info, interrupt, WRITER_QUEUE, Some(tap))
    }

    fn create_with_queue(
        path: &std::path::Path,
        episode: &Episode,
        info: &RunInfo,
        interrupt: Arc<AtomicBool>,
        queue_len: usize,
        mut live: Option<LiveTap>,
    ) -> Result<Self, RecordError> {
        let file = File::create(path).map_err(mcap::McapError::Io)?;
        let mut writer = mcap::WriteOptions::new()
            .compression(Some(mcap::Compression::Zstd))
            // Level 1 (zstd's fast strategy): the log costs the simulation less on a loaded
            // machine, for a few percent of size.
            .compression_level(1)
            .create(BufWriter::new(file))?;
        let mut add = |topic: &str, schema: &str| -> Result<u16, RecordError> {
            let text = serde_json::to_vec(&schema_of(schema))?;
            let sid = writer.add_schema(schema, "jsonschema", &text)?;
            let id = writer.add_channel(sid, topic, "json", &BTreeMap::new())?;
            if let Some(live) = live.as_mut() {
                live.add(id, topic, schema, &text)
                    .map_err(RecordError::Live)?;
            }
            Ok(id)
        };
        let run = add("/uvs/run", "uvs.Run")?;
        let channels = Channels {
            tick: add("/uvs/tick", "uvs.Tick")?,
            camera: add("/uvs/camera", "uvs.Camera")?,
            events: add("/uvs/events", "uvs.Event")?,
            summary: add("/uvs/summary", "uvs.Summary")?,
            tf: add("/tf", "foxglove.FrameTransforms")?,
            scene: add("/scene", "foxglove.SceneUpdate")?,
            images: if episode.rendered().is_some() {
                Some([
                    (
                        add("/camera/left/image", "foxglove.CompressedImage")?,
                        add("/camera/left/annotations", "foxglove.ImageAnnotations")?,
                    ),
                    (
                        add("/camera/right/image", "foxglove.CompressedImage")?,
                        add("/camera/right/annotations", "foxglove.ImageAnnotations")?,
                    ),
                ])
            } else {
                None
            },
        };
        let mut sequence = 0;
        write_message(
            &mut writer,
            &mut sequence,
            run,
            0.0,
            &serde_json::to_vec(info)?,
        )?;
        // Encoding, writing and compressing run in their own thread, off the control loop; the
        // bounded queue holds about a second of ticks and then makes the episode wait (or, for
        // `run`, holds messages back: `never_waiting`).
        let (queue, receiver) = sync_channel::<Queued>(queue_len);
        let thread = std::thread::Builder::new()
            .name("mcap-writer".into())
            .spawn(move || writer_thread(writer, receiver, sequence, live))
            .map_err(mcap::McapError::Io)?;
        let s = episode.scenario();
        let mut me = Self {
            queue: Some(queue),
            backlog: VecDeque::new(),
            never_wait: false,
            queue_stats: QueueStats::default(),
            thread: Some(thread),
            channels,
            calibration: CalibrationState::Uncalibrated,
            next_scene_s: 0.0,
            link_names: info.link_names.clone(),
            cell: Cell {
                table_height_m: s.table_height_m,
                boxes: s
                    .boxes
                    .iter()
                    .map(|b| (b.base_T_box, b.half_extents_m))
                    .collect(),
                right_T_left: *s.rig.rig.right_T_left(),
            },
            interrupt,
            marker_points: episode.true_marker_points().len().min(MAX_MARKER_POINTS),
            image_rate_hz: DEFAULT_IMAGE_RATE_HZ,
            next_image_s: 0.0,
        };
        if episode.controller().config().fixed_base_T_cam.is_some() {
            me.calibration = CalibrationState::Calibrated;
        }
        Ok(me)
    }

    /// Never make the episode wait for the writer (`run`: the loop is on the wall clock): a
    /// message the full queue cannot take is held back, in order, and handed on at the next
    /// send or at [`Self::finish`]; nothing is dropped. Past [`MAX_BACKLOG`] held back, a send
    /// waits after all (counted in [`QueueStats::waits`]).
    #[must_use]
    pub fn never_waiting(mut self) -> Self {
        self.never_wait = true;
        self
    }

    /// How the writer's queue behaved so far.
    pub fn queue_stats(&self) -> QueueStats {
        self.queue_stats
    }

    fn send(&mut self, channel: u16, t_s: f64, payload: Payload) -> Result<(), RecordError> {
        let Some(q) = &self.queue else {
            return Err(RecordError::WriterStopped);
        };
        if !self.never_wait {
            return q
                .send((channel, t_s, payload))
                .map_err(|_| RecordError::WriterStopped);
        }
        // The held-back messages first, so that the order is kept.
        while let Some(m) = self.backlog.pop_front() {
            match q.try_send(m) {
                Ok(()) => {}
                Err(TrySendError::Full(m)) => {
                    self.backlog.push_front(m);
                    break;
                }
                Err(TrySendError::Disconnected(_)) => return Err(RecordError::WriterStopped),
            }
        }
        let message = (channel, t_s, payload);
        if !self.backlog.is_empty() {
            self.backlog.push_back(message);
        } else {
            match q.try_send(message) {
                Ok(()) => {}
                Err(TrySendError::Full(m)) => self.backlog.push_back(m),
                Err(TrySendError::Disconnected(_)) => return Err(RecordError::WriterStopped),
            }
        }
        self.queue_stats.backlog_max = self.queue_stats.backlog_max.max(self.backlog.len());
        if self.backlog.len() > MAX_BACKLOG {
            self.queue_stats.waits += 1;
            if let Some(m) = self.backlog.pop_front() {
                q.send(m).map_err(|_| RecordError::WriterStopped)?;
            }
        }
        Ok(())
    }

    /// Hand the writer every held-back message, waiting for it.
    fn flush_backlog(&mut self) -> Result<(), RecordError> {
        let Some(q) = &self.queue else {
            return Err(RecordError::WriterStopped);
        };
        while let Some(m) = self.backlog.pop_front() {
            q.send(m).map_err(|_| RecordError::WriterStopped)?;
        }
        Ok(())
    }

    fn write_value(&mut self, channel: u16, t_s: f64, value: Value) -> Result<(), RecordError> {
        self.send(channel, t_s, Payload::Value(value))
    }

    /// Write `/uvs/summary` and finish the file (summary section, index); the writer thread's
    /// error if it stopped early. Idempotent.
    ///
    /// # Errors
    /// Writing failed.
    pub fn finish(&mut self, summary: Option<&Summary>, t_s: f64) -> Result<(), RecordError> {
        if self.queue.is_some() {
            // A refusal means the thread stopped on an error, which the join reports.
            let _ = self.flush_backlog();
        }
        // From here on every send waits: nothing may stay behind in the backlog.
        self.never_wait = false;
        if let Some(s) = summary
            && self.queue.is_some()
        {
            // A refusal means the thread stopped on an error, which the join reports.
            let _ = self.send(
                self.channels.summary,
                t_s,
                Payload::Summary(Box::new(s.clone())),
            );
        }
        self.queue = None;
        match self.thread.take() {
            Some(t) => t.join().unwrap_or(Err(RecordError::WriterStopped)),
            None => Ok(()),
        }
    }

    fn events(&mut self, tick: &TickRecord<'_>) -> Result<usize, RecordError> {
        self.calibration = tick.calibration;
        for e in tick.events {
            let v = match e {
                Event::Mode { from, to } => {
                    json!({"t_s": tick.t_s, "kind": "mode", "from": from.name(), "to": to.name()})
                }
                Event::Calibration { from, to } => {
                    json!({"t_s": tick.t_s, "kind": "calibration", "from": from.to_string(), "to": to.to_string()})
                }
                Event::RigMoveStarted { index } => {
                    json!({"t_s": tick.t_s, "kind": "rig_move_started", "index": index})
                }
                Event::RigMoveEnded { index } => {
                    json!({"t_s": tick.t_s, "kind": "rig_move_ended", "index": index})
                }
                Event::ProtectiveEntered {
                    part,
                    distance_m,
                    robot_approach_mps,
                } => {
                    json!({"t_s": tick.t_s, "kind": "protective_entered", "part": part,
                           "distance_m": fin(*distance_m),
                           "robot_approach_mps": fin(*robot_approach_mps)})
                }
                Event::CalibrationStalled(stall) => {
                    let mut v = json!({"t_s": tick.t_s, "kind": "calibration_stalled",
                                       "reason": stall.name()});
                    match stall {
                        CalibrationStall::MarkerRarelySeen { seen_fraction } => {
                            v["marker_seen_fraction"] = json!(fin(*seen_fraction));
                        }
                        CalibrationStall::PairsNotSpread {
                            spread_m,
                            rotation_spread_rad,
                        } => {
                            v["spread_m"] = json!(fin(*spread_m));
                            v["rotation_spread_rad"] = json!(fin(*rotation_spread_rad));
                        }
                        CalibrationStall::EstimateImprecise {
                            predicted_error_m,
                            limit_m,
                        } => {
                            v["predicted_error_m"] = json!(fin(*predicted_error_m));
                            v["limit_m"] = json!(fin(*limit_m));
                        }
                        CalibrationStall::EstimateNotAccepted => {}
                    }
                    v
                }
                Event::Contact(c) => {
                    let other = match c.other {
                        ContactOther::Table => "table".to_string(),
                        ContactOther::Human(i) => format!("human capsule {i}"),
                        ContactOther::Link(i) => format!("link {i}"),
                    };
                    json!({"t_s": tick.t_s, "kind": "contact", "link": c.link, "other": other,
                           "depth_m": fin(c.depth_m), "started": c.started})
                }
            };
            self.write_value(self.channels.events, tick.t_s, v)?;
        }
        Ok(tick.contacts_started)
    }

    fn camera(&mut self, tick: &TickRecord<'_>) -> Result<(), RecordError> {
        if tick.capture.is_none() && tick.camera.is_none() {
            return Ok(());
        }
        let points = self.marker_points;
        let px = |c: &[Option<nalgebra::Vector2<f64>>]| -> Vec<Option<[f64; 2]>> {
            c.iter().map(|p| p.map(|p| [p.x, p.y])).collect()
        };
        let delivered = tick.camera.map(|f| {
            json!({
                "t_capture_s": f.t_capture_s,
                "target_left": px(&f.target_left),
                "target_right": px(&f.target_right),
                "marker_left": px(&f.marker_left[..points]),
                "marker_right": px(&f.marker_right[..points]),
            })
        });
        let captured = tick.capture.map(|c| {
            let fates = |x: &[[uvs_sim::sensor::CornerFate; 2]]| -> Vec<[String; 2]> {
                x.iter()
                    .map(|p| [format!("{:?}", p[0]), format!("{:?}", p[1])])
                    .collect()
            };
            json!({"t_capture_s": c.t_capture_s, "target": fates(&c.target), "marker": fates(&c.marker[..points])})
        });
        let v = json!({"t_s": tick.t_s, "delivered": delivered, "captured": captured});
        self.write_value(self.channels.camera, tick.t_s, v)
    }

    fn tf(&mut self, tick: &TickRecord<'_>) -> Result<(), RecordError> {
        let timestamp = stamp(tick.t_s);
        let left_T_right = self.cell.right_T_left.inverse();
        let mass = Isometry3::from_parts(
            Translation3::from(tick.diagnostics.mass.x),
            tick.diagnostics.mass.orientation,
        );
        let estimates = tick.rig_estimate.map(|e| {
            [
                ("camera_left_estimate", e),
                ("camera_right_estimate", e * left_T_right),
            ]
        });
        // The true rig and target where there is a truth (not with live cameras).
        let truth = tick.rig.zip(tick.target).map(|(rig, target)| {
            [
                ("camera_left", rig),
                ("camera_right", rig * left_T_right),
                ("target", target),
            ]
        });
        let fixed = [("flange", tick.flange), ("virtual_mass", mass)];
        let mut transforms: Vec<FrameTransform> = self
            .link_names
            .iter()
            .zip(tick.link_poses)
            .map(|(name, pose)| frame(timestamp, name, pose))
            .collect();
        for (name, pose) in fixed
            .iter()
            .chain(truth.iter().flatten())
            .chain(estimates.iter().flatten())
        {
            transforms.push(frame(timestamp, name, pose));
        }
        self.send(
            self.channels.tf,
            tick.t_s,
            Payload::Tf(FrameTransforms { transforms }),
        )
    }

    fn scene(&mut self, tick: &TickRecord<'_>) -> Result<(), RecordError> {
        let t = tick.t_s;
        let mut robot = Entity::new(t, "robot");
        for (_, c) in tick.robot_capsules {
            capsule_shapes(c, color(0.95, 0.55, 0.1, 0.6), &mut robot);
        }
        let mut human = Entity::new(t, "human");
        for c in tick.person_capsules {
            capsule_shapes(c, color(0.2, 0.5, 0.9, 0.7), &mut human);
        }
        let mut cell = Entity::new(t, "cell");
        let h = self.cell.table_height_m;
        cell.cubes.push(Solid {
            pose: Pose::from(&Isometry3::translation(0.6, 0.0, h - 0.02)),
            size: Xyz {
                x: 1.6,
                y: 2.0,
                z: 0.04,
            },
            color: color(0.55, 0.45, 0.35, 0.5),
        });
        for (pose, half) in &self.cell.boxes {
            cell.cubes.push(Solid {
                pose: Pose::from(pose),
                size: Xyz::from(&(half * 2.0)),
                color: color(0.5, 0.5, 0.5, 0.6),
            });
        }
        let d = tick.diagnostics;
        let mut markers = Entity::new(t, "markers");
        let dot = |p: &Vector3<f64>, c: Color, size: f64| Solid {
            pose: at(p, UnitQuaternion::identity()),
            size: cube(size),
            color: c,
        };
        if let Some(target) = &tick.target {
            markers.spheres.push(dot(
                &target.translation.vector,
                color(0.1, 0.8, 0.1, 1.0),
                0.04,
            ));
        }
        markers
            .spheres
            .push(dot(&d.mass_goal, color(0.9, 0.9, 0.1, 1.0), 0.03));
        markers
            .spheres
            .push(dot(&d.mass.x, color(0.9, 0.1, 0.9, 1.0), 0.03));
        if let Some((p, _)) = d.target_base {
            markers
                .spheres
                .push(dot(&p, color(0.1, 0.9, 0.9, 0.8), 0.035));
        }
        // Force arrows from the virtual mass, 1 m per 100 N (at most 1 m).
        let mut forces = Entity::new(t, "forces");
        let fo = &d.forces;
        for (force, c) in [
            (fo.attraction, color(0.1, 0.8, 0.1, 1.0)),
            (fo.human, color(0.2, 0.4, 1.0, 1.0)),
            (fo.table, color(0.6, 0.4, 0.2, 1.0)),
            (fo.elbow, color(0.9, 0.2, 0.2, 1.0)),
            (fo.wrist, color(0.9, 0.5, 0.5, 1.0)),
            (fo.base_column, color(0.5, 0.5, 0.5, 1.0)),
            (fo.self_collision, color(0.9, 0.6, 0.1, 1.0)),
            (fo.obstacle, color(0.4, 0.4, 0.4, 1.0)),
        ] {
            let n = force.norm();
            if !(n.is_finite() && n > 1e-6) {
                continue;
            }
            let len = (n / 100.0).min(1.0);
            let rot =
                UnitQuaternion::rotation_between(&Vector3::x(), &force).unwrap_or_else(|| {
                    UnitQuaternion::from_axis_angle(&Vector3::z_axis(), std::f64::consts::PI)
                });
            forces.arrows.push(Arrow {
                pose: at(&d.mass.x, rot),
                shaft_length: len * 0.8,
                shaft_diameter: 0.01,
                head_length: len * 0.2,
                head_diameter: 0.025,
                color: c,
            });
        }
        let update = SceneUpdate {
            deletions: [],
            entities: [robot, human, cell, markers, forces],
        };
        self.send(self.channels.scene, t, Payload::Scene(Box::new(update)))
    }
}

impl Drop for McapRecorder {
    fn drop(&mut self) {
        // Also on a panic in the episode: close the queue and let the thread finish the file.
        let _ = self.finish(None, 0.0);
    }
}

impl Recorder for McapRecorder {
    type Error = RecordError;

    fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), RecordError> {
        let contacts_started = self.events(tick)?;
        self.camera(tick)?;
        self.images(tick)?;
        let point = |i: usize| v3f(&tick.person[i]);
        let msg = TickOut {
            index: tick.index,
            t_s: tick.t_s,
            wall_s: tick.wall_s,
            controller_tick_us: tick.controller_tick_us,
            mode: tick.diagnostics.mode.name(),
            calibration: self.calibration.to_string(),
            q: tick.q.to_vec(),
            qd: tick.qd.to_vec(),
            q_measured: tick.q_measured.to_vec(),
            q_cmd: tick.q_cmd.map(<[f64]>::to_vec),
            qdot_cmd: tick.qdot_cmd.map(<[f64]>::to_vec),
            flange: Pose::from(&tick.flange),
            target: tick.target.as_ref().map(Pose::from),
            target_seen: tick.target_seen,
            marker_seen: tick.marker_seen,
            rig_true: tick.rig.as_ref().map(Pose::from),
            rig_estimate: tick.rig_estimate.as_ref().map(Pose::from),
            min_human_m: fin(tick.truth.human_m),
            min_table_m: fin(tick.truth.table_m),
            min_self_m: fin(tick.truth.self_m),
            sigma_min: fin(tick.truth.sigma_min),
            contacts_started,
            goal_reachable: tick.goal_reachable,
            acquisition_floor_s: tick.acquisition_floor_s,
            goal: tick.diagnostics.tracking_goal().map(Into::into),
            goal_normal: tick.diagnostics.goal_normal.map(Into::into),
            field_active: tick.diagnostics.forces.field_active(),
            human_approach_mps: fin(tick.truth.human_approach_mps),
            near_person_speed_mps: fin(tick.truth.near_person_speed_mps),
            human_part: tick
                .truth
                .human_part
                .filter(|_| tick.truth.human_approach_mps.is_finite()),
            person_head: point(3),
            person_hand_left: point(7),
            person_hand_right: point(11),
            controller: controller_out(tick.diagnostics),
        };
        self.send(self.channels.tick, tick.t_s, Payload::Tick(Box::new(msg)))?;
        if tick.t_s + 1e-9 >= self.next_scene_s {
            self.next_scene_s += 1.0 / SCENE_HZ;
            self.tf(tick)?;
            self.scene(tick)?;
        }
        // After the tick is logged: the episode has counted it in its metrics too, so the log
        // and the summary of an interrupted run cover the same ticks.
        if self.interrupt.load(Ordering::Relaxed) {
            return Err(RecordError::Interrupted);
        }
        Ok(())
    }
}

/// No log: only the Ctrl-C check.
pub struct NoLog {
    /// Set by the Ctrl-C handler.
    pub interrupt: Arc<AtomicBool>,
}

impl Recorder for NoLog {
    type Error = RecordError;
    fn record(&mut self, _: &TickRecord<'_>) -> Result<(), RecordError> {
        if self.interrupt.load(Ordering::Relaxed) {
            return Err(RecordError::Interrupted);
        }
        Ok(())
    }
}

// ---------------------------------------------------------------------------------------------
// Foxglove JSON schemas, written from the documented message fields.
// ---------------------------------------------------------------------------------------------

fn num() -> Value {
    json!({"type": "number"})
}

fn vector3() -> Value {
    json!({"title": "foxglove.Vector3", "type": "object",
           "properties": {"x": num(), "y": num(), "z": num()}, "required": ["x", "y", "z"]})
}

fn quaternion() -> Value {
    json!({"title": "foxglove.Quaternion", "type": "object",
           "properties": {"x": num(), "y": num(), "z": num(), "w": num()},
           "required": ["x", "y", "z", "w"]})
}

fn time() -> Value {
    json!({"type": "object", "title": "time",
           "properties": {"sec": {"type": "integer", "minimum": 0},
                          "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}})
}

fn pose_schema() -> Value {
    json!({"title": "foxglove.Pose", "type": "object",
           "properties": {"position": vector3(), "orientation": quaternion()},
           "required": ["position", "orientation"]})
}

fn color_schema() -> Value {
    json!({"title": "foxglove.Color", "type": "object",
           "properties": {"r": num(), "g": num(), "b": num(), "a": num()},
           "required": ["r", "g", "b", "a"]})
}

/// `foxglove.FrameTransforms`.
pub fn frame_transforms_schema() -> Value {
    json!({
        "title": "foxglove.FrameTransforms",
        "description": "An array of FrameTransform messages",
        "type": "object",
        "properties": {"transforms": {"type": "array", "items": {
            "title": "foxglove.FrameTransform",
            "description": "A transform between two reference frames in 3D space",
            "type": "object",
            "properties": {
                "timestamp": time(),
                "parent_frame_id": {"type": "string"},
                "child_frame_id": {"type": "string"},
                "translation": vector3(),
                "rotation": quaternion(),
            },
            "required": ["timestamp", "parent_frame_id", "child_frame_id", "translation", "rotation"],
        }}},
        "required": ["transforms"],
    })
}

/// `foxglove.SceneUpdate` (the primitives uvs uses are fully described; the others as arrays).
pub fn scene_update_schema() -> Value {
    let prim = |title: &str, extra: Value| {
        let mut props = json!({"pose": pose_schema(), "color": color_schema()});
        if let (Some(p), Some(e)) = (props.as_object_mut(), extra.as_object()) {
            for (k, v) in e {
                p.insert(k.clone(), v.clone());
            }
        }
        json!({"type": "array", "items": {"title": title, "type": "object", "properties": props}})
    };
    let entity = json!({
        "title": "foxglove.SceneEntity",
        "type": "object",
        "properties": {
            "timestamp": time(),
            "frame_id": {"type": "string"},
            "id": {"type": "string"},
            "lifetime": {"type": "object", "title": "duration",
                         "properties": {"sec": {"type": "integer"}, "nsec": {"type": "integer", "minimum": 0, "maximum": 999_999_999}}},
            "frame_locked": {"type": "boolean"},
            "metadata": {"type": "array", "items": {"title": "foxglove.KeyValuePair", "type": "object",
                "properties": {"key": {"type": "string"}, "value": {"type": "string"}}}},
            "arrows": prim("foxglove.ArrowPrimitive", json!({"shaft_length": num(), "shaft_diameter": num(), "head_length": num(), "head_diameter": num()})),
            "cubes": prim("foxglove.CubePrimitive", json!({"size": vector3()})),
            "spheres": prim("foxglove.SpherePrimitive", json!({"size": vector3()})),
            "cylinders": prim("foxglove.CylinderPrimitive", json!({"size": vector3(), "bottom_scale": num(), "top_scale": num()})),
            "lines": {"type": "array", "items": {"title": "foxglove.LinePrimitive", "type": "object"}},
            "triangles": {"type": "array", "items": {"title": "foxglove.TriangleListPrimitive", "type": "object"}},
            "texts": {"type": "array", "items": {"title": "foxglove.TextPrimitive", "type": "object"}},
            "models": {"type": "array", "items": {"title": "foxglove.ModelPrimitive", "type": "object"}},
        },
    });
    json!({
        "title": "foxglove.SceneUpdate",
        "description": "An update to the entities displayed in a 3D scene",
        "type": "object",
        "properties": {
            "deletions": {"type": "array", "items": {"title": "foxglove.SceneEntityDeletion", "type": "object",
                "properties": {"timestamp": time(), "type": {"type": "integer"}, "id": {"type": "string"}}}},
            "entities": {"type": "array", "items": entity},
        },
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn poses_round_trip_bit_for_bit_through_json() {
        let p = Isometry3::from_parts(
            Translation3::new(0.1, -2.0 / 3.0, 1e-17),
            UnitQuaternion::from_euler_angles(0.3, -1.1, 2.9),
        );
        let text = serde_json::to_string(&Pose::from(&p)).expect("serialises");
        let back: Pose = serde_json::from_str(&text).expect("parses");
        let q = back.iso();
        assert_eq!(q.translation.vector, p.translation.vector);
        assert_eq!(q.rotation.coords, p.rotation.coords);
    }

    #[test]
    fn non_finite_values_are_null() {
        assert_eq!(fin(f64::INFINITY), None);
        assert_eq!(fin(f64::NAN), None);
        assert_eq!(fin(1.5), Some(1.5));
    }

    #[test]
    fn a_tick_with_numbers_json_cannot_hold_reads_back_as_nan() {
        // serde_json writes NaN and ±∞ as null: an arm that blew up writes them.
        let p = Pose::from(&Isometry3::translation(f64::INFINITY, 0.5, f64::NAN));
        let text = serde_json::to_string(&p).expect("serialises");
        assert!(text.contains("null"), "{text}");
        let back: Pose = serde_json::from_str(&text).expect("parses");
        assert!(back.position.x.is_nan() && back.position.z.is_nan());
        assert_eq!(back.position.y, 0.5);
        let v = serde_json::json!({
            "t_s": 0.1, "wall_s": 0.1, "controller_tick_us": null, "mode": "tracking",
            "calibration": "calibrated", "q": [0.1, null], "qd": [null, 2.0],
            "flange": p, "target_seen": false, "rig_estimate": null, "min_human_m": null,
            "min_table_m": 0.2, "min_self_m": 0.3, "contacts_started": 0,
        });
        let tick: TickIn = serde_json::from_value(v).expect("a tick with nulls parses");
        assert!(tick.q[1].is_nan() && tick.qd[0].is_nan() && tick.controller_tick_us.is_nan());
        assert_eq!((tick.q[0], tick.qd[1]), (0.1, 2.0));
    }

    #[test]
    fn calibration_names_parse_back() {
        for c in [
            CalibrationState::Uncalibrated,
            CalibrationState::Collecting,
            CalibrationState::Calibrated,
            CalibrationState::Suspect,
            CalibrationState::Recalibrating,
        ] {
            assert_eq!(parse_calibration(&c.to_string()), Some(c));
        }
    }

    /// A recorder that must not wait, on a queue of one message: the episode never waits for
    /// the writer, messages are held back, and the log still has every tick, in order, and
    /// the same summary as a recorder that waits.
    #[test]
    fn a_recorder_that_never_waits_loses_nothing() {
        use uvs_sim::episode::{Episode, EpisodeOptions};
        let dir = std::env::temp_dir().join(format!("uvs-log-backlog-{}", std::process::id()));
        std::fs::create_dir_all(&dir).expect("dir");
        let scenario = uvs_sim::scenario::Scenario::builtin("default").expect("built in");
        let mut logs = Vec::new();
        for (name, never_wait) in [("waits.mcap", false), ("never.mcap", true)] {
            let mut episode = Episode::new(
                &scenario,
                EpisodeOptions {
                    duration_s: Some(0.5),
                    ..EpisodeOptions::default()
                },
            )
            .expect("episode");
            let info = RunInfo::of(&episode);
            let path = dir.join(name);
            let mut r = McapRecorder::create_with_queue(
                &path,
                &episode,
                &info,
                Arc::new(AtomicBool::new(false)),
                1,
                None,
            )
            .expect("log");
            if never_wait {
                r = r.never_waiting();
            }
            let summary = episode.run(&mut r).expect("recorded");
            let stats = r.queue_stats();
            r.finish(Some(&summary), episode.time_s())
                .expect("finished");
            let log = crate::report::read(&path).expect("reads");
            logs.push((log, stats, summary));
        }
        let (waits, never) = (&logs[0], &logs[1]);
        assert_eq!(
            waits.1,
            QueueStats::default(),
            "a waiting recorder holds nothing back"
        );
        assert!(
            never.1.backlog_max > 0 && never.1.waits == 0,
            "{:?}",
            never.1
        );
        assert_eq!(never.0.ticks, 500);
        assert_eq!(never.0.damage, None);
        assert_eq!(
            never.0.summary, never.2,
            "the log re-derives the run's summary"
        );
        assert_eq!(never.0.logged_summary.as_ref(), Some(&never.2));
        // The same episode either way (deterministic) but for its wall time.
        let mut same = waits.0.summary.clone();
        same.timing = never.0.summary.timing.clone();
        assert_eq!(same, never.0.summary);
        let _ = std::fs::remove_dir_all(&dir);
    }

    #[test]
    fn schemas_name_the_foxglove_types() {
        assert_eq!(
            frame_transforms_schema()["title"],
            "foxglove.FrameTransforms"
        );
        assert_eq!(scene_update_schema()["title"], "foxglove.SceneUpdate");
    }
}
