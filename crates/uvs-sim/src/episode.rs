//! The episode runner: a [`Scenario`] played against the controller at 1 kHz.
//!
//! Each tick, in this order: the script places the person (true skeleton → kinematic capsules
//! in the world) and the target at the tick's time; the sensors capture from the true world (the
//! stereo rig at its rate from the true rig pose, the skeleton tracker, the encoders every tick)
//! and deliver what is due; the controller steps on the delivered data; its command goes to the
//! world's joint motors and the world advances 1 ms. The ground truth of the tick (true
//! distances, poses, modes) goes to the [`Metrics`] and, with everything else, to a
//! [`Recorder`] — the CLI's MCAP logger, or `()` for none.
//!
//! The controller never sees the truth: it gets the rig model (intrinsics and stereo
//! extrinsics), its own configuration and the sensor data. The true rig pose, the true
//! end-effector marker (the nominal one moved by [`EpisodeOptions::marker_error_m`], the
//! simulator's secret) and the person's true skeleton stay here.
//!
//! A scenario, a seed and the same build give the same episode: every random stream is seeded
//! from the seed, and nothing depends on wall time except the timings reported.

use std::path::Path;
use std::time::Instant;

use nalgebra::{Isometry3, Matrix6xX, Point3, Unit, Vector3};
use thiserror::Error;
use uvs_core::calibration::CalibrationState;
use uvs_core::controller::{
    CalibrationStall, CameraFrame, Controller, ControllerConfig, ControllerError, Diagnostics,
    Halt, Mode, SkeletonFrame, TickInput,
};
use uvs_core::distance::{
    DistanceError, DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, ObstacleShape,
    PairOther,
};
use uvs_core::human::{HumanError, HumanModel, SkeletonLayout};
use uvs_core::kinematics::{Kinematics, smallest_singular_value};
use uvs_core::robot::{Capsule, RobotError, RobotModel};

use crate::metrics::{
    Metrics, MetricsConfig, NamedJoint, Sample, Source, Sources, Summary, tracking_goal,
};
use crate::reach::GoalReach;
use crate::rendered::{PrintedMarker, RenderedRig, Scene};
use crate::scenario::{Camera, CameraMode, KINECT_V2_JOINTS, Scenario, TargetSpec};
use crate::sensor::{
    CameraSensor, CameraSettings, CaptureReport, CornerFate, JointSensor, MarkerInView,
    SensorError, SkeletonReading, SkeletonSensor, SkeletonSettings,
};
use crate::worker::{Adopt, CalibrationWorker, WorkerStats};
use crate::world::{ContactEvent, TICK_S, World, WorldConfig, WorldError};

/// Why an episode could not start.
#[derive(Debug, Error)]
pub enum EpisodeError {
    /// The scenario's URDF could not be read.
    #[error("robot.urdf `{path}`: {reason}")]
    Urdf {
        /// The path.
        path: String,
        /// What went wrong.
        reason: String,
    },
    /// The scenario's cell for the seed (a randomized scenario's draw).
    #[error(transparent)]
    Scenario(#[from] crate::scenario::ScenarioError),
    /// The robot model.
    #[error(transparent)]
    Robot(#[from] RobotError),
    /// The world.
    #[error(transparent)]
    World(#[from] WorldError),
    /// The controller refused its configuration.
    #[error(transparent)]
    Controller(#[from] ControllerError),
    /// A sensor setting.
    #[error(transparent)]
    Sensor(#[from] SensorError),
    /// The ground-truth distance query.
    #[error(transparent)]
    Distance(#[from] DistanceError),
    /// The body model.
    #[error(transparent)]
    Human(#[from] HumanError),
    /// The inverse kinematics of the reachability truth ([`crate::reach`]).
    #[error("reachability truth: {0}")]
    Ik(#[from] uvs_core::ik::IkError),
    /// The rendered cameras (dictionary, ids, OpenCV).
    #[error("rendered cameras: {0}")]
    Vision(#[from] uvs_vision::VisionError),
    /// The calibration worker thread could not be started.
    #[error("calibration worker thread: {0}")]
    Thread(#[from] std::io::Error),
    /// An option out of range.
    #[error("episode option `{key}` = {value}: expected {expected}")]
    BadOption {
        /// The option.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// The scenario's start configuration does not fit the robot.
    #[error("robot.q0_deg: {given} value(s) for the robot's {dof} joints")]
    Q0Length {
        /// Values given.
        given: usize,
        /// The robot's joint coordinates.
        dof: usize,
    },
}

/// How to run a scenario beyond what its file says.
#[derive(Debug, Clone)]
pub struct EpisodeOptions {
    /// Seed of every random stream; `None`: the scenario's `seed_default`.
    pub seed: Option<u64>,
    /// Episode length (s); `None`: the scenario's `duration_s`.
    pub duration_s: Option<f64>,
    /// The controller configuration the scenario's overrides are applied to. Its defaults are
    /// the TX90's; with a scenario's own URDF arm its arm-specific parts are first derived from
    /// the model ([`ControllerConfig::for_model`]).
    pub controller: ControllerConfig,
    /// The world settings the scenario's cell (table, floor, initial joints) is applied to.
    /// Default: [`WorldConfig::default`] with one 1 ms rapier step per tick and one solver
    /// iteration ([`EPISODE_SUBSTEPS`], [`EPISODE_SOLVER_ITERATIONS`]).
    pub world: WorldConfig,
    /// Where the true end-effector marker sits relative to the nominal one the controller is
    /// told about, in the flange frame (m): a marker is never glued exactly where the drawing
    /// says. Default (4, −3, 5) mm; the calibrator estimates it.
    pub marker_error_m: Vector3<f64>,
    /// Largest angle between the target marker's face normal and a camera (rad). Default 80°.
    pub max_view_angle_rad: f64,
    /// How the cameras see; `None`: the scenario's `rig.camera`.
    pub camera: Option<CameraMode>,
    /// The controller gets camera frames (default true; false: none are delivered, as in a
    /// cell without cameras).
    pub cameras: bool,
    /// The controller gets skeleton frames (default true; false: a cell without a tracker).
    pub skeleton: bool,
    /// The calibration re-estimations run on the [`crate::worker`] thread, adopted a fixed
    /// number of ticks later (default true); false: inside the controller's tick, as a bare
    /// [`Controller`] does (for comparison: the results differ slightly, both deterministic).
    pub defer_calibration: bool,
}

/// The corner noise the controller is told in rendered mode (px): the detector's error on the
/// simulator's rendered frames, measured against the truth on the default scenario, is 0.36 px
/// RMS with a 95th percentile of 0.48 px (`cargo run --release -p uvs-sim --example run --
/// default 1 20 rendered`), and it is not independent from corner to corner (a slight pull
/// towards the marker's centre), which a σ a little above the RMS absorbs.
pub const RENDERED_CORNER_SIGMA_PX: f64 = 0.45;

/// How far the end-effector marker's block reaches beyond its printed squares (m): the
/// default block is 90 mm on a side with 80 mm markers.
pub const MARKER_BLOCK_MARGIN_M: f64 = 0.005;

/// Rapier steps per 1 ms tick in an episode. With [`EPISODE_SOLVER_ITERATIONS`], measured
/// against 16 steps × 4 iterations (`tests/world.rs`): a 0.3 rad, 0.8 Hz sinusoid on every
/// joint (1.5 rad/s, 7.6 rad/s², the controller's kind of command) is followed to within
/// 0.9 mrad, and the `default` scenario's 70 s of commands to within 1.3 mrad away from the
/// joint limits (the rapier limits sit one step of travel inside the URDF's: up to 13 mrad
/// at the wrist). The physics then costs about 18 µs per tick of the `default` scenario
/// instead of 75 µs at 2 × 4 (`cargo bench -p uvs-sim --bench episode`).
pub const EPISODE_SUBSTEPS: usize = 1;

/// Rapier solver iterations per step in an episode (see [`EPISODE_SUBSTEPS`]).
pub const EPISODE_SOLVER_ITERATIONS: usize = 1;

impl Default for EpisodeOptions {
    fn default() -> Self {
        Self {
            seed: None,
            duration_s: None,
            controller: ControllerConfig::default(),
            world: WorldConfig {
                substeps: EPISODE_SUBSTEPS,
                solver_iterations: EPISODE_SOLVER_ITERATIONS,
                ..WorldConfig::default()
            },
            marker_error_m: Vector3::new(0.004, -0.003, 0.005),
            max_view_angle_rad: CameraSettings::default().max_view_angle_rad,
            camera: None,
            cameras: true,
            skeleton: true,
            defer_calibration: true,
        }
    }
}

/// Something notable that happened in a tick.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Event {
    /// The controller changed mode.
    Mode {
        /// Previous mode.
        from: Mode,
        /// New mode.
        to: Mode,
    },
    /// The calibrator changed state.
    Calibration {
        /// Previous state.
        from: CalibrationState,
        /// New state.
        to: CalibrationState,
    },
    /// A scripted rig move started.
    RigMoveStarted {
        /// Index into the scenario's rig events.
        index: usize,
    },
    /// A scripted rig move ended (the rig is still again).
    RigMoveEnded {
        /// Index into the scenario's rig events.
        index: usize,
    },
    /// The arm came closer to the person than the protective distance (reported on the first
    /// tick inside).
    ProtectiveEntered {
        /// The body segment nearest the arm.
        part: &'static str,
        /// The separation (m).
        distance_m: f64,
        /// The arm's speed towards the person at its closest points inside (m/s, as
        /// [`TrueDistances::human_approach_mps`]).
        robot_approach_mps: f64,
    },
    /// A calibration still unfinished [`uvs_core::controller::STALL_AFTER_S`] after it began,
    /// and why (reported once per calibration).
    CalibrationStalled(CalibrationStall),
    /// The arm touched something (see [`ContactEvent`]); reported when it starts.
    Contact(ContactEvent),
}

/// The true distances of a tick (m; infinite when there is nothing of that kind).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrueDistances {
    /// Arm to person.
    pub human_m: f64,
    /// Arm to table (links the base stands on excluded).
    pub table_m: f64,
    /// Link to link (pairs that can collide).
    pub self_m: f64,
    /// Smallest singular value of the true tip Jacobian (NaN for fewer than 6 joints).
    pub sigma_min: f64,
    /// Speed and separation ([`crate::metrics`]): the largest speed towards the person, along
    /// the separation normal, of the closest point of any link closer to them than the
    /// controller's protective distance (m/s; NaN: no link is).
    pub human_approach_mps: f64,
    /// The largest speed of the closest point of any link within twice the protective
    /// distance of the person (m/s; NaN: no link is).
    pub near_person_speed_mps: f64,
    /// The body segment nearest the arm (`None` without a person).
    pub human_part: Option<&'static str>,
}

/// Everything about one tick, for a [`Recorder`].
#[derive(Debug)]
pub struct TickRecord<'a> {
    /// Tick index (0-based).
    pub index: usize,
    /// Simulated time (s).
    pub t_s: f64,
    /// Wall time since the start of the episode (s).
    pub wall_s: f64,
    /// True joint angles (rad) at the start of the tick.
    pub q: &'a [f64],
    /// True joint speeds (rad/s).
    pub qd: &'a [f64],
    /// What the encoders reported.
    pub q_measured: &'a [f64],
    /// The controller's joint command (`None`: the tick gave none, see
    /// [`uvs_core::controller::Tick::command`]).
    pub q_cmd: Option<&'a [f64]>,
    /// The controller's joint speed command.
    pub qdot_cmd: Option<&'a [f64]>,
    /// Everything else the controller did.
    pub diagnostics: &'a Diagnostics,
    /// True link poses in base.
    pub link_poses: &'a [Isometry3<f64>],
    /// True flange pose.
    pub flange: Isometry3<f64>,
    /// True target pose (`None` with live cameras: nobody knows it).
    pub target: Option<Isometry3<f64>>,
    /// Whether the controller's latest camera frame shows the target in both images.
    pub target_seen: bool,
    /// On a tick a camera frame reached the controller: whether it shows a corner of the
    /// end-effector marker in both images (what calibration needs); `None` on other ticks.
    pub marker_seen: Option<bool>,
    /// True pose of the left camera in base (`None` with live cameras).
    pub rig: Option<Isometry3<f64>>,
    /// The controller's estimate of it.
    pub rig_estimate: Option<Isometry3<f64>>,
    /// The person's true joints (Kinect v2 order, base); with a live skeleton, the joints the
    /// tracker last reported (NaN before its first frame).
    pub person: &'a [Vector3<f64>; KINECT_V2_JOINTS],
    /// The person's true capsules (with a live skeleton: of the joints it last reported).
    pub person_capsules: &'a [Capsule],
    /// The robot's true collision capsules (link index, capsule in base).
    pub robot_capsules: &'a [(usize, Capsule)],
    /// A camera frame captured this tick, with what each corner met.
    pub capture: Option<&'a CaptureReport>,
    /// Rendered mode, on a capture tick: the two images and what the detector found in them.
    pub rendered: Option<&'a RenderedRig>,
    /// The camera frame delivered to the controller this tick.
    pub camera: Option<&'a CameraFrame>,
    /// The skeleton frame delivered to the controller this tick.
    pub skeleton: Option<&'a SkeletonReading>,
    /// True distances.
    pub truth: TrueDistances,
    /// Whether the true tracking goal can be reached ([`crate::reach`]; judged on tracking
    /// ticks with the target seen, `true` on the others).
    pub goal_reachable: bool,
    /// On a stint's first tracking tick with the target seen: the bang-bang time floor of the
    /// move from the true joints to a configuration at the true goal
    /// ([`GoalReach::move_floor_s`]); `None` on every other tick.
    pub acquisition_floor_s: Option<f64>,
    /// Wall time of the controller's step (µs).
    pub controller_tick_us: f64,
    /// The calibrator's state after this tick (`Calibrated` when the scenario fixes the
    /// calibration), as the metrics see it.
    pub calibration: CalibrationState,
    /// Contacts that started this tick (all of them, even when `events` is full).
    pub contacts_started: usize,
    /// Events of this tick (at most 16; contacts beyond that are only counted).
    pub events: &'a [Event],
}

/// Receives every tick of an episode (the CLI logs them). An error stops the episode.
pub trait Recorder {
    /// The recorder's error.
    type Error;
    /// One tick.
    fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error>;
}

/// No recorder.
impl Recorder for () {
    type Error = std::convert::Infallible;
    fn record(&mut self, _: &TickRecord<'_>) -> Result<(), Self::Error> {
        Ok(())
    }
}

/// Wall time spent in each part of the episode (s).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Profile {
    /// The scripted person and target, and placing them in the world.
    pub script_s: f64,
    /// Camera, skeleton and encoder sensors (ray casts included).
    pub sensors_s: f64,
    /// `Controller::step`.
    pub controller_s: f64,
    /// The rapier world step.
    pub physics_s: f64,
    /// Ground-truth kinematics and distances, metrics.
    pub truth_s: f64,
    /// The recorder.
    pub recorder_s: f64,
}

/// An arm outside the simulator that an episode drives instead of its rapier world: a robot
/// controller behind a link (`uvs-robot`), paced to wall time. The scenario's script, the
/// sensors (synthesised from the joints the arm reports) and the metrics stay as in a
/// simulation; the truth of the arm is what it reports.
pub trait Arm {
    /// The tick at `t_s` (s since the episode started) is due: wait for its time, then write
    /// the arm's joints (rad) and velocities (rad/s) into `q` and `qd`, and say why the arm
    /// cannot be moved now, if it cannot (the tick is then [`Controller::step_halted`]).
    fn read(&mut self, t_s: f64, q: &mut [f64], qd: &mut [f64]) -> Option<Halt>;

    /// The tick's command: joint positions to stream, or `None` to stop (the arm is halted,
    /// or the controller has no command).
    fn command(&mut self, t_s: f64, q_cmd: Option<&[f64]>);
}

/// A sensor outside the simulator — a live camera pair, a skeleton tracker, a replay of one —
/// that an episode takes its readings from instead of synthesising them
/// ([`Episode::with_camera_feed`], [`Episode::with_skeleton_feed`]). The readings carry capture
/// times on the episode's clock (s since its first tick).
pub trait Feed<T> {
    /// The next reading that has arrived by `t_s` and was not handed out yet, oldest first;
    /// `None` when there is none. Called once per tick: it must not block.
    fn poll(&mut self, t_s: f64) -> Option<T>;
}

/// A scenario being played.
pub struct Episode {
    scenario: Scenario,
    seed: u64,
    duration_s: f64,
    ticks_total: usize,
    model: RobotModel,
    world: World,
    controller: Controller,
    camera: CameraSensor,
    /// The rendered cameras (rendered mode only).
    rendered: Option<RenderedRig>,
    /// The true end-effector marker's faces (flange frame, with the marker's error) and their
    /// sides, for rendering; and their ids.
    face_poses: Vec<(Isometry3<f64>, f64)>,
    printed_faces: Vec<PrintedMarker>,
    /// Rendered mode: detected corner errors against the truth (left image, px).
    corner_errors_px: Vec<f32>,
    /// FK scratch for the marker's pose at the ends of an exposure.
    kin_exposure: Kinematics,
    q_exposure: Vec<f64>,
    skeleton: SkeletonSensor,
    joints: JointSensor,
    human: HumanModel,
    holding_segments: Vec<bool>,
    truth_query: DistanceQuery,
    truth_obstacles: Vec<Obstacle>,
    table_ignored_links: usize,
    /// Whether the true tracking goal can be reached, for the metrics.
    reach: GoalReach,
    /// The next tracking tick with the target seen is a stint's first: its move floor is due.
    floor_pending: bool,
    kin: Kinematics,
    /// Scratch for the true speed of the arm's points nearest the person.
    point_jacobian: Matrix6xX<f64>,
    /// Whether the previous tick was inside the protective distance.
    inside_protective: bool,
    /// The true end-effector marker: its points (flange frame) and each face's normal.
    marker_points: Vec<Vector3<f64>>,
    marker_normals: Vec<Vector3<f64>>,
    /// Scratch of a capture: the markers' corners and normals in base.
    view_corners: Vec<Vector3<f64>>,
    view_normals: Vec<Vector3<f64>>,
    target_corners: [Vector3<f64>; 4],
    /// Side of the target marker's black square (m).
    target_side_m: f64,
    // Per-tick buffers, sized once.
    person_capsules: Vec<Capsule>,
    robot_capsules: Vec<(usize, Capsule)>,
    occluders_target: Vec<Capsule>,
    occluders_marker: Vec<Capsule>,
    qd: Vec<f64>,
    q_true: Vec<f64>,
    q_measured: Vec<f64>,
    q_cmd: Vec<f64>,
    qdot_cmd: Vec<f64>,
    events: Vec<Event>,
    // State.
    tick: usize,
    target_seen: bool,
    /// This tick's camera frame, if one arrived: whether it shows the end-effector marker.
    marker_seen: Option<bool>,
    /// The controller's calibration stall is reported (it was already last tick).
    stall_reported: bool,
    last_skeleton: Option<SkeletonReading>,
    previous_mode: Mode,
    previous_calibration: CalibrationState,
    metrics: Metrics,
    profile: Profile,
    started: Option<Instant>,
    /// The arm outside the simulator, if the episode drives one ([`Episode::with_arm`]).
    arm: Option<Box<dyn Arm + Send>>,
    /// Runs the calibration re-estimations off the tick.
    calibration_worker: CalibrationWorker,
    /// Whether frames of the cameras and the skeleton tracker reach the controller.
    deliver_cameras: bool,
    deliver_skeleton: bool,
    /// Live sensors, in place of the simulated ones.
    camera_feed: Option<Box<dyn Feed<CameraFrame> + Send>>,
    skeleton_feed: Option<Box<dyn Feed<SkeletonReading> + Send>>,
    /// With a live skeleton: the joints it last reported (the person the truth is graded
    /// against; NaN before the first frame).
    live_person: [Vector3<f64>; KINECT_V2_JOINTS],
}

impl std::fmt::Debug for Episode {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Episode")
            .field("scenario", &self.scenario.name)
            .field("seed", &self.seed)
            .field("tick", &self.tick)
            .field("ticks_total", &self.ticks_total)
            .finish_non_exhaustive()
    }
}

fn stream_seed(seed: u64, stream: u64) -> u64 {
    // Independent streams per sensor: adding one does not change the others' draws.
    seed.wrapping_mul(0x9E37_79B9_7F4A_7C15)
        .wrapping_add(stream.wrapping_mul(0xD1B5_4A32_D192_ED03))
}

fn seconds(since: Instant) -> f64 {
    since.elapsed().as_secs_f64()
}

/// The joints the controller's settings treat as singularity margins, by name: the elbow and
/// the wrist of the QP's joint margins (or of the impedance's elbow and wrist fields), with the
/// QP's security margin where it has one.
fn named_joints(config: &ControllerConfig, model: &RobotModel) -> Vec<NamedJoint> {
    let s = &config.safety;
    let i = &config.impedance;
    [
        ("elbow", s.elbow_margin, i.elbow_joint),
        ("wrist", s.wrist_margin, i.wrist_joint),
    ]
    .into_iter()
    .filter_map(|(name, margin, field)| {
        let joint = margin.map(|m| m.joint).or(field)?;
        Some(NamedJoint {
            name: name.to_string(),
            joint,
            joint_name: model.moving_joint(joint)?.name.clone(),
            margin_rad: margin.map(|m| m.security_rad),
        })
    })
    .collect()
}

/// The robot model a scenario names (its URDF, or the built-in TX90).
///
/// # Errors
/// [`EpisodeError::Urdf`] when the file cannot be read, [`EpisodeError::Robot`] when it does not
/// describe a usable chain.
pub fn scenario_robot(scenario: &Scenario) -> Result<RobotModel, EpisodeError> {
    match &scenario.urdf {
        None => Ok(RobotModel::tx90()),
        Some(path) => {
            let text = std::fs::read_to_string(path).map_err(|e| EpisodeError::Urdf {
                path: path.clone(),
                reason: e.to_string(),
            })?;
            let model = RobotModel::from_urdf_str_with_meshes(
                &text,
                path,
                scenario.robot_base.as_deref(),
                scenario.robot_tip.as_deref(),
                &mut crate::meshes::reader(Path::new(path), &scenario.package_dirs),
            )?;
            // Without collision geometry every distance is "nobody near": refuse, rather than
            // call the arm safe.
            if model.links().iter().all(|l| l.capsules.is_empty()) {
                let meshes: usize = model.links().iter().map(|l| l.skipped_meshes).sum();
                return Err(EpisodeError::Urdf {
                    path: path.clone(),
                    reason: format!(
                        "no usable collision geometry on any link of the chain ({meshes} \
                         collision mesh(es) skipped: uvs reads boxes, cylinders, spheres, \
                         capsules and STL meshes), so no distance to a person, the table or \
                         the arm itself could be computed"
                    ),
                });
            }
            Ok(model)
        }
    }
}

impl Episode {
    /// Prepare `scenario` with `options`: build the robot, the world, the sensors and the
    /// controller (uncalibrated unless the scenario fixes the calibration).
    ///
    /// # Errors
    /// Any part that refuses its settings, named.
    pub fn new(scenario: &Scenario, options: EpisodeOptions) -> Result<Self, EpisodeError> {
        let seed = options.seed.unwrap_or(scenario.seed_default);
        let duration_s = options.duration_s.unwrap_or(scenario.duration_s);
        if !(duration_s.is_finite() && duration_s > 0.0 && duration_s <= 86_400.0) {
            return Err(EpisodeError::BadOption {
                key: "duration_s",
                value: duration_s,
                expected: "a duration in (0, 86400] s",
            });
        }
        // A randomized scenario's cell of this seed; the marker error may be among its draws.
        let drawn = scenario.draw(seed)?;
        let scenario = &drawn.scenario;
        let marker_error_m = drawn.marker_error_m.unwrap_or(options.marker_error_m);
        if !marker_error_m.iter().all(|v| v.is_finite()) || marker_error_m.norm() > 0.05 {
            return Err(EpisodeError::BadOption {
                key: "marker_error_m",
                value: marker_error_m.norm(),
                expected: "a finite offset of at most 0.05 m",
            });
        }
        let model = scenario_robot(scenario)?;
        if scenario.q0_rad.len() != model.dof() {
            return Err(EpisodeError::Q0Length {
                given: scenario.q0_rad.len(),
                dof: model.dof(),
            });
        }
        // The controller's defaults are the TX90's; another arm gets its own margins.
        let base = match scenario.urdf {
            Some(_) => options.controller.clone().for_model(&model),
            None => options.controller.clone(),
        };
        let mut config = scenario.controller_config(base);
        let mode = options.camera.unwrap_or(scenario.rig.camera);
        if mode == CameraMode::Rendered {
            // The detector's corners are the noise now: tell the controller what it measures.
            let sigma = RENDERED_CORNER_SIGMA_PX;
            config.pixel_sigma_px = config.pixel_sigma_px.max(sigma);
            config.calibrator.solver.pixel_sigma_px =
                config.calibrator.solver.pixel_sigma_px.max(sigma);
            config.ekf.pixel_sigma_px = config.ekf.pixel_sigma_px.max(sigma);
        }
        // The end-effector marker's block is part of the arm: in the controller's distances, the
        // truth's and the world's colliders.
        let model =
            model.with_tip_capsules(&[config.ee_marker.body_capsule(MARKER_BLOCK_MARGIN_M)])?;
        let dt = config.dt_s;
        if (dt - TICK_S).abs() > 1e-12 {
            return Err(EpisodeError::BadOption {
                key: "controller.dt_s",
                value: dt,
                expected: "the world's tick, 0.001 s",
            });
        }
        // The script moves a Kinect v2 person with the controller's body radii.
        let human = HumanModel::new(SkeletonLayout::KinectV2, *config.human.radii())?;
        let segments = SkeletonLayout::KinectV2.segments();
        let hand_joints: &[usize] = match &scenario.target {
            TargetSpec::InHand { hand, .. } => crate::scenario::hand_joints(*hand),
            TargetSpec::Keyframes(_) => &[],
        };
        let holding_segments = segments
            .iter()
            .map(|s| hand_joints.contains(&s.from) || hand_joints.contains(&s.to))
            .collect();

        let world_config = WorldConfig {
            table_height_m: scenario.table_height_m,
            floor_height_m: scenario.floor_height_m,
            max_human_capsules: segments.len(),
            q0: scenario.q0_rad.clone(),
            ..options.world
        };
        let world = World::new(&model, world_config)?;

        let nominal = config.ee_marker.points_flange();
        let marker_points: Vec<Vector3<f64>> = nominal.iter().map(|p| p + marker_error_m).collect();
        // A model that is not whole squares (points alone) is seen from every side.
        let marker_normals: Vec<Vector3<f64>> = (0..config.ee_marker.faces())
            .filter_map(|k| config.ee_marker.face_normal_flange(k))
            .collect();
        let target_corners = config.target_corners;
        let table_ignored_links = config.table_ignored_links;

        let r = &scenario.rig;
        let camera = CameraSensor::new(
            r.rig,
            CameraSettings {
                rate_hz: r.rate_hz,
                latency_s: r.latency_s,
                pixel_noise_px: r.pixel_noise_px,
                detection_probability: r.detection_probability,
                max_view_angle_rad: options.max_view_angle_rad,
                ..CameraSettings::default()
            },
            stream_seed(seed, 1),
        )?;
        let s = &scenario.skeleton;
        let skeleton = SkeletonSensor::new(
            SkeletonSettings {
                rate_hz: s.rate_hz,
                latency_s: s.latency_s,
                noise_m: s.noise_m,
                dropout_probability: s.dropout_probability,
                untracked_probability: s.untracked_probability,
            },
            stream_seed(seed, 2),
        )?;
        let joints = JointSensor::new(model.dof(), scenario.joint_noise_rad, stream_seed(seed, 3))?;

        let mut truth_obstacles = vec![Obstacle {
            shape: ObstacleShape::HalfSpace {
                point: Vector3::new(0.0, 0.0, scenario.table_height_m),
                normal: Unit::new_unchecked(Vector3::z()),
            },
            kind: ObstacleKind::Table,
        }];
        for b in &scenario.boxes {
            truth_obstacles.push(Obstacle {
                shape: ObstacleShape::Cuboid {
                    base_T_box: b.base_T_box,
                    half_extents: b.half_extents_m,
                },
                kind: ObstacleKind::Static,
            });
        }
        let fixed = truth_obstacles.len();
        let truth_query = DistanceQuery::new(
            &model,
            fixed + segments.len(),
            DistanceSettings {
                influence_m: 1e3,
                self_collision: true,
                self_min_joint_gap: config.distance.self_min_joint_gap,
                // The marker block against people and the table, as the controller sees it.
                tool_self_collision: false,
            },
        )?;
        let robot_capsules: Vec<(usize, Capsule)> =
            truth_query.robot_capsules().map(|(l, c)| (l, *c)).collect();
        let reach = GoalReach::new(
            &model,
            config.ik,
            config.safety,
            table_ignored_links,
            fixed + segments.len(),
            config.distance.self_min_joint_gap,
        )?;
        let n_robot = robot_capsules.len();

        let (rig_move_times_s, rig_move_durations_s): (Vec<f64>, Vec<f64>) = scenario
            .rig_events
            .iter()
            .filter(|e| e.t_s < duration_s)
            .map(|e| (e.t_s, e.duration_s))
            .unzip();
        let ticks_total = (duration_s / dt).round() as usize;
        let metrics = Metrics::new(
            MetricsConfig {
                scenario: scenario.name.clone(),
                seed,
                dt_s: dt,
                lower: model.lower_limits().to_vec(),
                upper: model.upper_limits().to_vec(),
                velocity_limits: model.velocity_limits().to_vec(),
                rig_move_times_s,
                rig_move_durations_s,
                tracking_standoff_m: config.tracking_standoff_m,
                orientation_offset: config.impedance.orientation_offset,
                sources: Sources {
                    cameras: if options.cameras {
                        Source::Simulated
                    } else {
                        Source::None
                    },
                    skeleton: if options.skeleton {
                        Source::Simulated
                    } else {
                        Source::None
                    },
                },
                named_joints: named_joints(&config, &model),
                drawn: drawn.values.clone(),
                protective_distance_m: config.protective_distance_m,
            },
            ticks_total,
        );
        // The marker block's faces as printed squares (rendered mode), with the marker's error.
        let face_poses: Vec<(Isometry3<f64>, f64)> = (0..config.ee_marker.faces())
            .filter_map(|k| config.ee_marker.face_pose_flange(k))
            .map(|(pose, side)| {
                (
                    Isometry3::from_parts(
                        (pose.translation.vector + marker_error_m).into(),
                        pose.rotation,
                    ),
                    side,
                )
            })
            .collect();
        let rendered = match mode {
            CameraMode::Projected => None,
            CameraMode::Rendered => {
                if face_poses.len() != scenario.markers.ee_face_ids.len() {
                    return Err(EpisodeError::BadOption {
                        key: "markers.ee_face_ids",
                        value: scenario.markers.ee_face_ids.len() as f64,
                        expected: "one id per face of the controller's end-effector marker",
                    });
                }
                Some(RenderedRig::new(
                    &r.rig,
                    &scenario.markers,
                    &r.render,
                    stream_seed(seed, 4),
                )?)
            }
        };
        let target_side_m = (target_corners[1] - target_corners[0]).norm();
        let mut controller = Controller::new(model.clone(), r.rig, config)?;
        controller.defer_calibration(options.defer_calibration);
        let calibration_worker = CalibrationWorker::spawn(Adopt::AtTick)?;
        let dof = model.dof();
        let kin = Kinematics::new(&model);
        Ok(Self {
            scenario: scenario.clone(),
            seed,
            duration_s,
            ticks_total,
            world,
            controller,
            camera,
            rendered,
            printed_faces: Vec::with_capacity(face_poses.len()),
            corner_errors_px: Vec::new(),
            face_poses,
            target_side_m,
            kin_exposure: Kinematics::new(&model),
            q_exposure: vec![0.0; dof],
            skeleton,
            joints,
            human,
            holding_segments,
            truth_query,
            truth_obstacles,
            table_ignored_links,
            reach,
            floor_pending: true,
            kin,
            point_jacobian: Matrix6xX::zeros(dof),
            inside_protective: false,
            view_corners: Vec::with_capacity(marker_points.len()),
            view_normals: Vec::with_capacity(marker_normals.len()),
            marker_points,
            marker_normals,
            target_corners,
            person_capsules: vec![
                Capsule {
                    a: Vector3::zeros(),
                    b: Vector3::zeros(),
                    radius: 0.0,
                };
                segments.len()
            ],
            robot_capsules,
            occluders_target: Vec::with_capacity(n_robot + segments.len()),
            occluders_marker: Vec::with_capacity(n_robot + segments.len()),
            qd: vec![0.0; dof],
            q_true: vec![0.0; dof],
            q_measured: vec![0.0; dof],
            q_cmd: vec![0.0; dof],
            qdot_cmd: vec![0.0; dof],
            events: Vec::with_capacity(16),
            tick: 0,
            target_seen: false,
            marker_seen: None,
            stall_reported: false,
            last_skeleton: None,
            previous_mode: Mode::Uncalibrated,
            previous_calibration: CalibrationState::Uncalibrated,
            metrics,
            profile: Profile::default(),
            started: None,
            arm: None,
            calibration_worker,
            deliver_cameras: options.cameras,
            deliver_skeleton: options.skeleton,
            camera_feed: None,
            skeleton_feed: None,
            live_person: [Vector3::repeat(f64::NAN); KINECT_V2_JOINTS],
            model,
        })
    }

    /// Drive `arm` instead of the rapier world: each tick reads its joints (as the truth the
    /// sensors see and the metrics grade) and sends it the command; the world is not stepped
    /// (no contacts are reported). The calibration results are then adopted as soon as they
    /// are there ([`Adopt::WhenReady`]): a loop on the wall clock never waits for the worker.
    #[must_use]
    pub fn with_arm(mut self, arm: Box<dyn Arm + Send>) -> Self {
        self.arm = Some(arm);
        self.calibration_worker.set_adopt(Adopt::WhenReady);
        self
    }

    /// Take the controller's camera frames from `feed` (live cameras) instead of the
    /// simulated rig. Nothing is then known of the target or the rig: the metrics grade no
    /// tracking or calibration accuracy, and the script's rig moves are not expected. Call it
    /// before the first tick.
    #[must_use]
    pub fn with_camera_feed(mut self, feed: Box<dyn Feed<CameraFrame> + Send>) -> Self {
        self.camera_feed = Some(feed);
        self.deliver_cameras = true;
        self.set_sources(|s| s.cameras = Source::Live);
        self
    }

    /// Take the controller's skeleton frames from `feed` (a live tracker) instead of the
    /// simulated one. The person the distances are graded against is then the one the tracker
    /// last reported: there is no other truth of a real person. Call it before the first tick.
    #[must_use]
    pub fn with_skeleton_feed(mut self, feed: Box<dyn Feed<SkeletonReading> + Send>) -> Self {
        self.skeleton_feed = Some(feed);
        self.deliver_skeleton = true;
        self.set_sources(|s| s.skeleton = Source::Live);
        self
    }

    fn set_sources(&mut self, change: impl FnOnce(&mut Sources)) {
        let mut config = self.metrics.config().clone();
        change(&mut config.sources);
        if config.sources.cameras == Source::Live {
            // The script's rig moves are the simulated rig's, not the real one's.
            config.rig_move_times_s.clear();
            config.rig_move_durations_s.clear();
        }
        self.metrics = Metrics::new(config, self.ticks_total);
    }

    /// The calibration worker's counters.
    pub fn calibration_worker(&self) -> WorkerStats {
        self.calibration_worker.stats()
    }

    /// The scenario.
    pub fn scenario(&self) -> &Scenario {
        &self.scenario
    }

    /// The seed in use.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// The robot model.
    pub fn model(&self) -> &RobotModel {
        &self.model
    }

    /// The controller.
    pub fn controller(&self) -> &Controller {
        &self.controller
    }

    /// The world.
    pub fn world(&self) -> &World {
        &self.world
    }

    /// Episode length (s).
    pub fn duration_s(&self) -> f64 {
        self.duration_s
    }

    /// Ticks run so far.
    pub fn ticks_done(&self) -> usize {
        self.tick
    }

    /// Ticks in the episode.
    pub fn ticks_total(&self) -> usize {
        self.ticks_total
    }

    /// Whether every tick has run.
    pub fn finished(&self) -> bool {
        self.tick >= self.ticks_total
    }

    /// Simulated time of the next tick (s).
    pub fn time_s(&self) -> f64 {
        self.tick as f64 * TICK_S
    }

    /// Wall time per part so far.
    pub fn profile(&self) -> &Profile {
        &self.profile
    }

    /// The true end-effector marker corners in the flange frame (the simulator's secret).
    pub fn true_marker_points(&self) -> &[Vector3<f64>] {
        &self.marker_points
    }

    /// What the metrics know of the run (what a log needs to derive the summary again).
    pub fn metrics_config(&self) -> &MetricsConfig {
        self.metrics.config()
    }

    /// The summary of the ticks run so far.
    pub fn summary(&self) -> Summary {
        self.metrics.summary()
    }

    /// Run the remaining ticks, handing each to `recorder`, and return the summary.
    ///
    /// # Errors
    /// The recorder's first error (the episode stops there; [`Self::summary`] still covers the
    /// ticks run).
    pub fn run<R: Recorder>(&mut self, recorder: &mut R) -> Result<Summary, R::Error> {
        while !self.finished() {
            self.step(recorder)?;
        }
        Ok(self.summary())
    }

    /// Run one tick (nothing once finished).
    ///
    /// # Errors
    /// The recorder's error.
    pub fn step<R: Recorder>(&mut self, recorder: &mut R) -> Result<(), R::Error> {
        if self.finished() {
            return Ok(());
        }
        let started = *self.started.get_or_insert_with(Instant::now);
        let t = self.time_s();
        self.events.clear();

        // Script: the person and the target at t.
        let clock = Instant::now();
        // A live skeleton's frame: the person of this tick is the one it reported last.
        let live_skeleton = self.skeleton_feed.as_mut().and_then(|f| f.poll(t));
        if let Some(s) = &live_skeleton {
            self.live_person = s.joints;
        }
        let person = if self.skeleton_feed.is_some() {
            self.live_person
        } else {
            self.scenario.person_skeleton(t)
        };
        let n = if person[0].x.is_finite() {
            self.human
                .capsules(&person, &mut self.person_capsules)
                .unwrap_or(0)
        } else {
            0
        };
        self.world.set_human_capsules(&self.person_capsules[..n]);
        let target = self.scenario.target_pose(t);
        self.world.set_target_pose(Some(target));
        let rig = self.scenario.rig_pose(t);
        for (i, e) in self.scenario.rig_events.iter().enumerate() {
            let tick = |x: f64| (x / TICK_S).round() as usize;
            if tick(e.t_s) == self.tick {
                self.events.push(Event::RigMoveStarted { index: i });
            }
            if tick(e.t_s + e.duration_s) == self.tick {
                self.events.push(Event::RigMoveEnded { index: i });
            }
        }
        self.profile.script_s += seconds(clock);

        // Truth of the arm now.
        let clock = Instant::now();
        let halt = match self.arm.as_mut() {
            Some(arm) => arm.read(t, &mut self.q_true, &mut self.qd),
            None => {
                self.q_true.copy_from_slice(self.world.q());
                self.world.qd(&mut self.qd);
                None
            }
        };
        self.kin.forward_unchecked(&self.model, &self.q_true);
        let flange = *self.kin.tip_pose();
        // The true distances of this tick; the query also places the robot's capsules, which
        // the cameras' ray casts and the recorder use.
        let truth = self.true_distances(n);
        let inside = truth.human_m < self.controller.config().protective_distance_m;
        if inside && !self.inside_protective && self.events.len() < self.events.capacity() {
            self.events.push(Event::ProtectiveEntered {
                part: truth.human_part.unwrap_or("unknown"),
                distance_m: truth.human_m,
                robot_approach_mps: truth.human_approach_mps,
            });
        }
        self.inside_protective = inside;
        for (dst, (link, c)) in self
            .robot_capsules
            .iter_mut()
            .zip(self.truth_query.robot_capsules())
        {
            *dst = (link, *c);
        }
        self.profile.truth_s += seconds(clock);

        // Sensors.
        let clock = Instant::now();
        let mut capture = None;
        if self.camera_feed.is_none() && self.camera.capture_due(t) {
            let tip_link = self.model.links().len().saturating_sub(1);
            self.occluders_target.clear();
            self.occluders_marker.clear();
            for (link, c) in &self.robot_capsules {
                self.occluders_target.push(*c);
                if *link != tip_link {
                    self.occluders_marker.push(*c);
                }
            }
            for (c, holding) in self.person_capsules[..n].iter().zip(&self.holding_segments) {
                self.occluders_marker.push(*c);
                if !holding {
                    self.occluders_target.push(*c);
                }
            }
            // The target's one face, then the end-effector marker's faces, in base.
            self.view_corners.clear();
            self.view_normals.clear();
            self.view_corners.extend(
                self.target_corners
                    .iter()
                    .map(|c| (target * Point3::from(*c)).coords),
            );
            self.view_normals.push(target.rotation * Vector3::z());
            self.view_corners.extend(
                self.marker_points
                    .iter()
                    .map(|c| (flange * Point3::from(*c)).coords),
            );
            self.view_normals
                .extend(self.marker_normals.iter().map(|n| flange.rotation * n));
            let target_view = MarkerInView {
                corners: &self.view_corners[..4],
                normals: &self.view_normals[..1],
                occluders: &self.occluders_target,
            };
            let marker_view = MarkerInView {
                corners: &self.view_corners[4..],
                normals: &self.view_normals[1..],
                occluders: &self.occluders_marker,
            };
            let blind = [
                self.scenario.occluded(t, Camera::Left),
                self.scenario.occluded(t, Camera::Right),
            ];
            if self.rendered.is_some() {
                capture = Some(self.render_capture(t, &rig, &flange, blind));
            } else {
                capture =
                    Some(
                        *self
                            .camera
                            .capture(t, &rig, Some(&target_view), &marker_view, blind),
                    );
            }
        }
        // Captured either way (the random streams stay the same); delivered if the cell has
        // cameras.
        let frame = match self.camera_feed.as_mut() {
            Some(feed) => feed.poll(t),
            None => self.camera.deliver(t).filter(|_| self.deliver_cameras),
        };
        if let Some(f) = &frame {
            self.target_seen = f.target_left.iter().any(Option::is_some)
                && f.target_right.iter().any(Option::is_some);
        }
        self.marker_seen = frame.as_ref().map(|f| {
            f.marker_left
                .iter()
                .zip(&f.marker_right)
                .any(|(l, r)| l.is_some() && r.is_some())
        });
        let skeleton = if self.skeleton_feed.is_some() {
            live_skeleton
        } else {
            self.skeleton.sample(t, &person);
            self.skeleton.deliver(t).filter(|_| self.deliver_skeleton)
        };
        if skeleton.is_some() {
            self.last_skeleton = skeleton;
        }
        self.q_measured
            .copy_from_slice(self.joints.read(&self.q_true));
        self.profile.sensors_s += seconds(clock);

        // Controller.
        let clock = Instant::now();
        let people: [&[Vector3<f64>]; 1] = [skeleton.as_ref().map_or(&[][..], |s| &s.joints[..])];
        let input = TickInput {
            t_s: t,
            q: &self.q_measured,
            camera: frame.as_ref(),
            skeleton: skeleton.as_ref().map(|s| SkeletonFrame {
                t_capture_s: s.t_capture_s,
                people: &people,
            }),
        };
        // A due re-estimation result is adopted first; waiting for the worker, when it is late,
        // is the simulation's, not the tick's.
        let before_wait = seconds(clock);
        self.calibration_worker.collect(self.tick);
        let clock = Instant::now();
        self.calibration_worker.adopt(&mut self.controller);
        let tick = match halt {
            Some(h) => self.controller.step_halted(&input, h),
            None => self.controller.step(&input),
        };
        let controller_s = before_wait + seconds(clock);
        self.profile.controller_s += controller_s;
        let diagnostics = *tick.diagnostics;
        let commanded = match tick.command {
            Some(c) => {
                self.q_cmd.copy_from_slice(c.q_cmd);
                self.qdot_cmd.copy_from_slice(c.qdot_cmd);
                true
            }
            None => false,
        };
        self.calibration_worker
            .after_step(self.tick, &mut self.controller);
        // No command (before the controller's first valid joint reading): the motors hold
        // what they had. The world refuses a non-finite command and keeps the last one; the
        // controller never gives one (its own tests), and the motors never see one either way.
        match self.arm.as_mut() {
            // A halted arm is sent nothing but the stop.
            Some(arm) => arm.command(t, (commanded && halt.is_none()).then_some(&self.q_cmd[..])),
            None if commanded => {
                self.world.set_command(&self.q_cmd);
            }
            None => {}
        }

        // Truth: distances, events, metrics.
        let clock = Instant::now();
        if diagnostics.mode != self.previous_mode {
            self.events.push(Event::Mode {
                from: self.previous_mode,
                to: diagnostics.mode,
            });
            self.previous_mode = diagnostics.mode;
        }
        let calibration = self.controller.calibrator().state();
        let calibration = if self.controller.config().fixed_base_T_cam.is_some() {
            CalibrationState::Calibrated
        } else {
            calibration
        };
        if calibration != self.previous_calibration {
            self.events.push(Event::Calibration {
                from: self.previous_calibration,
                to: calibration,
            });
            self.previous_calibration = calibration;
        }
        if let Some(stall) = diagnostics.calibration_stall
            && !self.stall_reported
        {
            self.events.push(Event::CalibrationStalled(stall));
        }
        self.stall_reported = diagnostics.calibration_stall.is_some();
        let rig_estimate = self.controller.base_T_cam();
        let tracking = diagnostics.mode == Mode::Tracking;
        let mut acquisition_floor_s = None;
        let truth_of_target = self.camera_feed.is_none();
        let goal_reachable = if tracking && self.target_seen && truth_of_target {
            let config = self.controller.config();
            let goal = tracking_goal(
                &target,
                config.tracking_standoff_m,
                &config.impedance.orientation_offset,
            );
            let reachable =
                self.reach
                    .judge(&self.model, t, &goal, &self.q_true, &self.truth_obstacles);
            if self.floor_pending {
                self.floor_pending = false;
                let a = config.safety.joint_acceleration_limit_radps2;
                acquisition_floor_s = self.reach.move_floor_s(&self.model, &self.q_true, a);
            }
            reachable
        } else {
            if !tracking {
                self.reach.reset();
                self.floor_pending = true;
            }
            true
        };
        self.profile.truth_s += seconds(clock);

        // Physics: the command acts over the next millisecond.
        let clock = Instant::now();
        if self.arm.is_none() {
            self.world.step();
        }
        self.profile.physics_s += seconds(clock);
        let mut contacts_started = 0;
        for c in self.world.contacts() {
            if c.started {
                contacts_started += 1;
                if self.events.len() < self.events.capacity() {
                    self.events.push(Event::Contact(*c));
                }
            }
        }

        let wall_s = seconds(started);
        let controller_tick_us = controller_s * 1e6;
        let clock = Instant::now();
        self.metrics.observe(&Sample {
            t_s: t,
            wall_s,
            mode: diagnostics.mode,
            calibration,
            q: &self.q_true,
            qd: &self.qd,
            flange,
            target_seen: (self.target_seen && truth_of_target).then_some(target),
            marker_seen: self.marker_seen,
            rig_true: truth_of_target.then_some(rig),
            rig_estimate,
            min_human_m: truth.human_m,
            min_table_m: truth.table_m,
            min_self_m: truth.self_m,
            sigma_min: truth.sigma_min,
            controller_tick_us,
            contacts_started,
            goal_reachable,
            acquisition_floor_s,
            goal_estimate: diagnostics.tracking_goal(),
            normal_estimate: diagnostics.goal_normal,
            field_active: diagnostics.forces.field_active(),
            human_approach_mps: truth.human_approach_mps,
            near_person_speed_mps: truth.near_person_speed_mps,
            human_part: truth.human_part,
        });
        self.profile.truth_s += seconds(clock);

        let clock = Instant::now();
        let result = recorder.record(&TickRecord {
            index: self.tick,
            t_s: t,
            wall_s,
            q: &self.q_true,
            qd: &self.qd,
            q_measured: &self.q_measured,
            q_cmd: commanded.then_some(&self.q_cmd[..]),
            qdot_cmd: commanded.then_some(&self.qdot_cmd[..]),
            diagnostics: &diagnostics,
            link_poses: self.kin.link_poses(),
            flange,
            target: truth_of_target.then_some(target),
            target_seen: self.target_seen,
            marker_seen: self.marker_seen,
            rig: truth_of_target.then_some(rig),
            rig_estimate,
            person: &person,
            person_capsules: &self.person_capsules[..n],
            robot_capsules: &self.robot_capsules,
            capture: capture.as_ref(),
            rendered: if capture.is_some() {
                self.rendered.as_ref()
            } else {
                None
            },
            camera: frame.as_ref(),
            skeleton: skeleton.as_ref(),
            truth,
            goal_reachable,
            acquisition_floor_s,
            controller_tick_us,
            calibration,
            contacts_started,
            events: &self.events,
        });
        self.profile.recorder_s += seconds(clock);
        self.tick += 1;
        result
    }

    /// A rendered capture at `t`: both images drawn from the truth (the markers at the start
    /// and the end of the exposure), searched by the detector, queued like a projected frame.
    fn render_capture(
        &mut self,
        t: f64,
        base_T_cam: &Isometry3<f64>,
        flange: &Isometry3<f64>,
        blind: [bool; 2],
    ) -> CaptureReport {
        let Some(rendered) = self.rendered.as_mut() else {
            return CaptureReport::default();
        };
        let half = 0.5 * self.scenario.rig.render.exposure_s;
        let target = PrintedMarker {
            id: self.scenario.markers.target_id,
            side_m: self.target_side_m,
            start: self.scenario.target_pose(t - half),
            end: self.scenario.target_pose(t + half),
        };
        // The flange at the ends of the exposure, from the arm's velocity now.
        let mut flange_at = |dt: f64| -> Isometry3<f64> {
            for ((dst, q), qd) in self.q_exposure.iter_mut().zip(&self.q_true).zip(&self.qd) {
                *dst = q + qd * dt;
            }
            match self.kin_exposure.forward(&self.model, &self.q_exposure) {
                Ok(()) => *self.kin_exposure.tip_pose(),
                Err(_) => *flange,
            }
        };
        let (flange_start, flange_end) = (flange_at(-half), flange_at(half));
        self.printed_faces.clear();
        for ((pose, side), id) in self
            .face_poses
            .iter()
            .zip(&self.scenario.markers.ee_face_ids)
        {
            self.printed_faces.push(PrintedMarker {
                id: *id,
                side_m: *side,
                start: flange_start * pose,
                end: flange_end * pose,
            });
        }
        let n = self.person_capsules.len().min(self.holding_segments.len());
        let scene = Scene {
            base_T_cam: *base_T_cam,
            target: Some(target),
            ee_faces: &self.printed_faces,
            robot: &self.robot_capsules,
            tip_link: self.model.links().len().saturating_sub(1),
            person: &self.person_capsules[..n],
            holding: &self.holding_segments[..n],
            blind,
        };
        let frame = rendered.capture(t, &scene).unwrap_or(CameraFrame {
            t_capture_s: t,
            ..CameraFrame::default()
        });
        // The detector against the truth (for the record only: the controller never sees it):
        // each detected corner against the projection of the true corner at mid-exposure.
        let cam_T_base = base_T_cam.inverse();
        let rig = self.scenario.rig.rig;
        let mut record = |detected: &[Option<nalgebra::Vector2<f64>>], truth: &[Vector3<f64>]| {
            for (d, p) in detected.iter().zip(truth) {
                let (Some(d), Some(px)) = (d, rig.project(&(cam_T_base * Point3::from(*p)).coords))
                else {
                    continue;
                };
                let _ = &px;
                self.corner_errors_px.push((d - px.left).norm() as f32);
            }
        };
        let target_truth: Vec<Vector3<f64>> = self
            .target_corners
            .iter()
            .map(|c| (self.scenario.target_pose(t) * Point3::from(*c)).coords)
            .collect();
        record(&frame.target_left, &target_truth);
        let marker_truth: Vec<Vector3<f64>> = self
            .marker_points
            .iter()
            .map(|c| (flange * Point3::from(*c)).coords)
            .collect();
        record(&frame.marker_left, &marker_truth);
        let mut report = CaptureReport {
            t_capture_s: t,
            ..CaptureReport::default()
        };
        let fate = |seen: bool, cam: usize| {
            if blind[cam] {
                CornerFate::Blinded
            } else if seen {
                CornerFate::Seen
            } else {
                CornerFate::Missed
            }
        };
        for k in 0..4 {
            report.target[k] = [
                fate(frame.target_left[k].is_some(), 0),
                fate(frame.target_right[k].is_some(), 1),
            ];
        }
        for k in 0..self.marker_points.len().min(report.marker.len()) {
            report.marker[k] = [
                fate(frame.marker_left[k].is_some(), 0),
                fate(frame.marker_right[k].is_some(), 1),
            ];
        }
        *self.camera.queue(frame, report)
    }

    /// The rendered images and detections of the last capture (rendered mode).
    pub fn rendered(&self) -> Option<&RenderedRig> {
        self.rendered.as_ref()
    }

    /// Rendered mode: the error of every corner the detector delivered in the left image so
    /// far, against the projection of the true corner (px).
    pub fn rendered_corner_errors_px(&self) -> &[f32] {
        &self.corner_errors_px
    }

    fn true_distances(&mut self, n_person: usize) -> TrueDistances {
        let first_person = 1 + self.scenario.boxes.len();
        self.truth_obstacles.truncate(first_person);
        for c in &self.person_capsules[..n_person] {
            self.truth_obstacles.push(Obstacle {
                shape: ObstacleShape::Capsule(*c),
                kind: ObstacleKind::Human,
            });
        }
        let mut d = TrueDistances {
            human_m: f64::INFINITY,
            table_m: f64::INFINITY,
            self_m: f64::INFINITY,
            sigma_min: smallest_singular_value(self.kin.tip_jacobian(&self.model))
                .map_or(f64::NAN, |(sigma, _)| sigma),
            human_approach_mps: f64::NAN,
            near_person_speed_mps: f64::NAN,
            human_part: None,
        };
        let protective = self.controller.config().protective_distance_m;
        let Ok(pairs) = self
            .truth_query
            .compute(self.kin.link_poses(), &self.truth_obstacles)
        else {
            return d;
        };
        let segments = SkeletonLayout::KinectV2.segments();
        for p in pairs {
            match p.other {
                PairOther::Link(_) => d.self_m = d.self_m.min(p.distance_m),
                PairOther::Obstacle(i) => match self.truth_obstacles[i].kind {
                    ObstacleKind::Human => {
                        if p.distance_m < d.human_m {
                            d.human_m = p.distance_m;
                            d.human_part = i
                                .checked_sub(first_person)
                                .and_then(|k| segments.get(k))
                                .map(|s| s.name);
                        }
                        if p.distance_m < 2.0 * protective {
                            let v = point_velocity(
                                &self.kin,
                                &self.model,
                                p.link,
                                &p.p_robot,
                                &self.qd,
                                &mut self.point_jacobian,
                            );
                            d.near_person_speed_mps = d.near_person_speed_mps.max(v.norm());
                            if p.distance_m < protective {
                                // The normal points from the person to the arm.
                                d.human_approach_mps = d.human_approach_mps.max(-v.dot(&p.normal));
                            }
                        }
                    }
                    ObstacleKind::Table if p.link >= self.table_ignored_links => {
                        d.table_m = d.table_m.min(p.distance_m);
                    }
                    _ => {}
                },
            }
        }
        d
    }
}

/// The true velocity (m/s, base) of the point `p_base` of link `link` at joint speeds `qd`
/// (`kin` holds the true configuration). Allocation-free; zero for a link the model does not
/// have.
fn point_velocity(
    kin: &Kinematics,
    model: &RobotModel,
    link: usize,
    p_base: &Vector3<f64>,
    qd: &[f64],
    jacobian: &mut Matrix6xX<f64>,
) -> Vector3<f64> {
    let Some(pose) = kin.link_poses().get(link) else {
        return Vector3::zeros();
    };
    let p_link = pose.inverse_transform_point(&Point3::from(*p_base)).coords;
    if kin.point_jacobian(model, link, &p_link, jacobian).is_err() {
        return Vector3::zeros();
    }
    let mut v = Vector3::zeros();
    for (k, qd) in qd.iter().enumerate().take(jacobian.ncols()) {
        v += jacobian.fixed_view::<3, 1>(0, k) * *qd;
    }
    v
}
