//! Scenario files (`data/scenarios/*.toml`): one typed schema, validated once, and the scripted
//! motion of the world they describe.
//!
//! A scenario says where the robot, the table and the stereo rig are, how the sensors behave
//! (rates, latency, noise, occlusions), when the rig is picked up and moved, how a person walks
//! and poses their arms, where the target marker is (in the person's hand or on its own
//! keyframes), and a few controller overrides. Parsing ([`Scenario::from_toml_str`]) refuses
//! unknown keys and wrong types (with the TOML line and column); validation then checks every
//! range and names the source, the key path (`rig_events[1].duration_s`) and the reason.
//!
//! The script is deterministic: [`Scenario::person_skeleton`], [`Scenario::target_pose`],
//! [`Scenario::rig_pose`] and [`Scenario::occluded`] are pure functions of time. Noise is the
//! sensors' business (seeded from [`Scenario::seed_default`] or the caller's seed).
//!
//! Units: SI inside; the file says `deg` in the key name where it takes degrees.
//! Frames: everything is in the robot `base` frame (z up) unless the key says otherwise; a
//! person's body frame has x forward, y to their left, z up, its origin on the floor under the
//! pelvis.
//!
//! See `data/scenarios/README.md` for every key with its unit and default.

use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};
use serde::Deserialize;
use std::fmt::Write as _;
use std::path::Path;
use thiserror::Error;
use uvs_core::camera::PinholeCamera;
use uvs_core::controller::ControllerConfig;
use uvs_core::safety::SafetyFilterKind;
use uvs_core::stereo::StereoRig;

mod randomize;
pub use randomize::Drawn;

/// Number of joints of the Kinect v2 skeleton the person is scripted in.
pub const KINECT_V2_JOINTS: usize = 25;

// Kinect v2 joint indices (uvs_core::human::SkeletonLayout::KinectV2 order).
const SPINE_BASE: usize = 0;
const SPINE_MID: usize = 1;
const NECK: usize = 2;
const HEAD: usize = 3;
const SHOULDER_LEFT: usize = 4;
const ELBOW_LEFT: usize = 5;
const WRIST_LEFT: usize = 6;
const HAND_LEFT: usize = 7;
const SHOULDER_RIGHT: usize = 8;
const ELBOW_RIGHT: usize = 9;
const WRIST_RIGHT: usize = 10;
const HAND_RIGHT: usize = 11;
const HIP_LEFT: usize = 12;
const KNEE_LEFT: usize = 13;
const ANKLE_LEFT: usize = 14;
const FOOT_LEFT: usize = 15;
const HIP_RIGHT: usize = 16;
const KNEE_RIGHT: usize = 17;
const ANKLE_RIGHT: usize = 18;
const FOOT_RIGHT: usize = 19;
const SPINE_SHOULDER: usize = 20;
const HAND_TIP_LEFT: usize = 21;
const THUMB_LEFT: usize = 22;
const HAND_TIP_RIGHT: usize = 23;
const THUMB_RIGHT: usize = 24;

/// The Kinect v2 joints of a hand (wrist, hand, hand tip, thumb): what holds an in-hand target.
pub fn hand_joints(hand: Hand) -> &'static [usize] {
    match hand {
        Hand::Left => &[WRIST_LEFT, HAND_LEFT, HAND_TIP_LEFT, THUMB_LEFT],
        Hand::Right => &[WRIST_RIGHT, HAND_RIGHT, HAND_TIP_RIGHT, THUMB_RIGHT],
    }
}

/// Body proportions of a 1.75 m person (m), scaled by `person.height_m / 1.75`.
const REFERENCE_HEIGHT_M: f64 = 1.75;
const UPPER_ARM_M: f64 = 0.30;
const FOREARM_M: f64 = 0.26;
const HAND_M: f64 = 0.08;
const SHOULDER_HALF_WIDTH_M: f64 = 0.18;
const SHOULDER_HEIGHT_M: f64 = 1.42;
/// Stride length (m) and foot swing amplitude (m) of the walking gait.
const STRIDE_M: f64 = 1.2;
const FOOT_SWING_M: f64 = 0.12;
/// Relaxed hand positions in the body frame (m): hanging by the thighs.
const REST_LEFT_HAND: [f64; 3] = [0.05, 0.22, 0.80];
const REST_RIGHT_HAND: [f64; 3] = [0.05, -0.22, 0.80];

// ---------------------------------------------------------------------------------------------
// Errors
// ---------------------------------------------------------------------------------------------

/// A scenario that could not be read, parsed or validated.
#[derive(Debug, Error)]
pub enum ScenarioError {
    /// The file could not be read.
    #[error("{source_name}: cannot read: {error}")]
    Io {
        /// The path.
        source_name: String,
        /// The I/O error.
        error: std::io::Error,
    },
    /// The text is not valid TOML or does not match the schema (unknown key, wrong type,
    /// missing key). The message keeps TOML's line and column.
    #[error("{source_name}: {}{message}", key.as_ref().map(|k| format!("key `{k}`: ")).unwrap_or_default())]
    Parse {
        /// Where the text came from (file name or `builtin:<name>`).
        source_name: String,
        /// The key path the error is at, when it can be told from the position.
        key: Option<String>,
        /// The TOML parser's message (with line and column).
        message: String,
    },
    /// A value is out of range or inconsistent with another.
    #[error("{source_name}: `{key}`: {reason}")]
    Invalid {
        /// Where the text came from.
        source_name: String,
        /// Key path, e.g. `rig_events[1].duration_s`.
        key: String,
        /// What is wrong.
        reason: String,
    },
    /// No built-in scenario of that name.
    #[error("no built-in scenario `{name}` (built-ins: {known})")]
    UnknownBuiltin {
        /// The name asked for.
        name: String,
        /// The names there are.
        known: String,
    },
}

// ---------------------------------------------------------------------------------------------
// The file schema (serde). Every struct refuses unknown keys.
// ---------------------------------------------------------------------------------------------

/// The top level of a scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScenarioFile {
    /// Short name (the file stem by convention).
    name: String,
    /// One-line description.
    description: String,
    /// Length of the episode (s, > 0).
    duration_s: f64,
    /// Seed used when the caller gives none. Default 0.
    #[serde(default)]
    seed_default: u64,
    /// The robot.
    #[serde(default)]
    robot: RobotFile,
    /// Table and static obstacles.
    #[serde(default)]
    cell: CellFile,
    /// The stereo rig.
    rig: RigFile,
    /// Moves of the rig (someone picks up the tripod), in time order.
    #[serde(default)]
    rig_events: Vec<RigEventFile>,
    /// The skeleton sensor (Kinect).
    #[serde(default)]
    skeleton: SkeletonFile,
    /// The person's script.
    person: PersonFile,
    /// The target marker.
    target: TargetFile,
    /// Marker dictionary and ids.
    #[serde(default)]
    markers: MarkersFile,
    /// Windows in which a camera sees nothing.
    #[serde(default)]
    occlusions: Vec<OcclusionFile>,
    /// Controller overrides.
    #[serde(default)]
    controller: ControllerFile,
    /// Quantities drawn per seed ([`randomize`]); checked key by key in validation.
    #[serde(default)]
    randomize: Option<toml::Table>,
}

/// `[robot]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotFile {
    /// URDF path, relative to the scenario file's directory; absent: the built-in TX90.
    #[serde(default)]
    urdf: Option<String>,
    /// The URDF's base and tip links (default: its root, and the end of its only branch).
    #[serde(default)]
    base: Option<String>,
    #[serde(default)]
    tip: Option<String>,
    /// Directories searched, in order, for `package://NAME/…` mesh paths as `DIR/NAME/…`
    /// (relative to the scenario file), before `ROS_PACKAGE_PATH`.
    #[serde(default)]
    package_dirs: Vec<String>,
    /// Initial joint positions (deg), one per joint. Default for the TX90 `[0, 15, 85, 0, 80,
    /// 0]`; required with `urdf` (another arm's start is not the TX90's).
    #[serde(default)]
    q0_deg: Option<Vec<f64>>,
    /// Standard deviation of the joint encoder noise (deg, ≥ 0). Default 0.
    #[serde(default)]
    joint_noise_deg: f64,
}

impl Default for RobotFile {
    fn default() -> Self {
        Self {
            urdf: None,
            base: None,
            tip: None,
            package_dirs: Vec::new(),
            q0_deg: None,
            joint_noise_deg: 0.0,
        }
    }
}

fn default_q0_deg() -> Vec<f64> {
    vec![0.0, 15.0, 85.0, 0.0, 80.0, 0.0]
}

/// `[cell]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct CellFile {
    /// Height of the table top in base (m); the robot stands on it. Default 0.
    #[serde(default)]
    table_height_m: f64,
    /// Height of the floor the person stands on, in base (m, below the table top).
    /// Default -0.75.
    #[serde(default = "default_floor")]
    floor_height_m: f64,
    /// Static boxes (`[[cell.boxes]]`).
    #[serde(default)]
    boxes: Vec<BoxFile>,
}

impl Default for CellFile {
    fn default() -> Self {
        Self {
            table_height_m: 0.0,
            floor_height_m: default_floor(),
            boxes: Vec::new(),
        }
    }
}

fn default_floor() -> f64 {
    -0.75
}

/// `[[cell.boxes]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct BoxFile {
    /// Centre in base (m).
    center_m: [f64; 3],
    /// Half extents (m, > 0).
    half_extents_m: [f64; 3],
    /// Orientation as roll, pitch, yaw about the base axes (deg). Default 0.
    #[serde(default)]
    rpy_deg: [f64; 3],
}

/// `[rig]`: two webcams on a tripod: identical ideal ones (`width_px`, `height_px`,
/// `hfov_deg`, `baseline_m`) or a calibrated pair from a rig file (`file`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct RigFile {
    /// True position of the left camera in base (m).
    position_m: [f64; 3],
    /// A point in base the left camera looks at (m); the image's y axis points down.
    look_at_m: [f64; 3],
    /// A `RIG.toml` (`uvs-cli calibrate-rig`), relative to the scenario's directory: the
    /// cameras' intrinsics, distortion and stereo extrinsics, instead of the four keys below.
    #[serde(default)]
    file: Option<String>,
    /// Image width (px, > 0). Default 640.
    #[serde(default)]
    width_px: Option<u32>,
    /// Image height (px, > 0). Default 480.
    #[serde(default)]
    height_px: Option<u32>,
    /// Horizontal field of view (deg, in (0, 180)). Default 60.
    #[serde(default)]
    hfov_deg: Option<f64>,
    /// Distance between the camera centres (m, > 0); the right camera is to the left camera's
    /// +x. Default 0.2.
    #[serde(default)]
    baseline_m: Option<f64>,
    /// How the cameras see: `"projected"` (the markers' true corners projected, with Gaussian
    /// pixel noise; the default) or `"rendered"` (images drawn and searched by the real ArUco
    /// detector).
    #[serde(default)]
    camera: Option<String>,
    /// Rendered mode: blur of the optics, σ (px, ≥ 0). Default 0.7.
    #[serde(default)]
    blur_px: Option<f64>,
    /// Rendered mode: sensor noise, σ (grey levels, ≥ 0). Default 2.
    #[serde(default)]
    image_noise: Option<f64>,
    /// Rendered mode: exposure time (s, ≥ 0; motion blur). Default 0.008.
    #[serde(default)]
    exposure_s: Option<f64>,
    /// Frame rate (Hz, > 0). Default 30.
    #[serde(default = "default_rate")]
    rate_hz: f64,
    /// Time from capture to delivery (s, ≥ 0). Default one frame (`1 / rate_hz`).
    #[serde(default)]
    latency_s: Option<f64>,
    /// Standard deviation of a detected corner (px, ≥ 0). Default 0.3.
    #[serde(default = "default_pixel_noise")]
    pixel_noise_px: f64,
    /// Probability that a marker visible in an image is detected (in [0, 1]). Default 1.
    #[serde(default = "one")]
    detection_probability: f64,
}

/// `[markers]`: the ArUco markers of the cell (rendered cameras and real ones).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct MarkersFile {
    /// ArUco dictionary by OpenCV name. Default `DICT_4X4_50`.
    #[serde(default = "default_dictionary")]
    dictionary: String,
    /// The target marker's id. Default 0.
    #[serde(default)]
    target_id: i32,
    /// The ids of the end-effector marker cube's faces: front, +x, −x, +y, −y. Default 1–5.
    #[serde(default = "default_face_ids")]
    ee_face_ids: Vec<i32>,
}

impl Default for MarkersFile {
    fn default() -> Self {
        Self {
            dictionary: default_dictionary(),
            target_id: 0,
            ee_face_ids: default_face_ids(),
        }
    }
}

fn default_dictionary() -> String {
    "DICT_4X4_50".to_string()
}
fn default_face_ids() -> Vec<i32> {
    vec![1, 2, 3, 4, 5]
}
fn default_rate() -> f64 {
    30.0
}
fn default_pixel_noise() -> f64 {
    0.3
}
fn one() -> f64 {
    1.0
}

/// `[[rig_events]]`: at `t_s` the rig moves by a rigid transform about its own centre.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct RigEventFile {
    /// Start of the move (s, in [0, duration_s]).
    t_s: f64,
    /// Length of the move (s, ≥ 0): 0 is instant (knocked), > 0 carried with a smooth
    /// (zero-velocity at both ends) interpolation. Default 0.
    #[serde(default)]
    duration_s: f64,
    /// Displacement of the left camera's centre, in base axes (m). Default 0.
    #[serde(default)]
    translation_m: [f64; 3],
    /// Rotation about the camera's centre as roll, pitch, yaw about the base axes (deg).
    /// Default 0.
    #[serde(default)]
    rpy_deg: [f64; 3],
}

/// `[skeleton]`: the skeleton tracker (Kinect v2).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct SkeletonFile {
    /// Frame rate (Hz, > 0). Default 30.
    #[serde(default = "default_rate")]
    rate_hz: f64,
    /// Time from capture to delivery (s, ≥ 0). Default one frame (`1 / rate_hz`).
    #[serde(default)]
    latency_s: Option<f64>,
    /// Standard deviation of each joint coordinate (m, ≥ 0). Default 0.03.
    #[serde(default = "default_joint_noise")]
    noise_m: f64,
    /// Probability that a frame is dropped (in [0, 1]). Default 0.
    #[serde(default)]
    dropout_probability: f64,
    /// Probability that a joint of a frame is reported untracked (NaN), each joint on its own
    /// (in [0, 1]). Default 0.
    #[serde(default)]
    untracked_probability: f64,
}

impl Default for SkeletonFile {
    fn default() -> Self {
        Self {
            rate_hz: default_rate(),
            latency_s: None,
            noise_m: default_joint_noise(),
            dropout_probability: 0.0,
            untracked_probability: 0.0,
        }
    }
}

fn default_joint_noise() -> f64 {
    0.03
}

/// `[person]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct PersonFile {
    /// Body height (m, in [1.2, 2.2]); scales the skeleton. Default 1.75.
    #[serde(default = "default_person_height")]
    height_m: f64,
    /// Script (`[[person.keyframes]]`), strictly increasing in time, at least one.
    keyframes: Vec<PersonKeyframeFile>,
}

fn default_person_height() -> f64 {
    REFERENCE_HEIGHT_M
}

/// `[[person.keyframes]]`: the body and arms at one time; linear interpolation in between.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct PersonKeyframeFile {
    /// Time (s).
    t_s: f64,
    /// Floor point under the pelvis, in base (m, x and y).
    position_m: [f64; 2],
    /// Direction the person faces, about base z from +x (deg). Interpolated without
    /// wrap-around: write 190 rather than -170 to turn the short way from 170.
    heading_deg: f64,
    /// Left hand (HandLeft joint) in the body frame (m: forward, left, up from the floor).
    /// Default: hanging relaxed.
    #[serde(default)]
    left_hand_m: Option<[f64; 3]>,
    /// Right hand (HandRight joint) in the body frame (m). Default: hanging relaxed.
    #[serde(default)]
    right_hand_m: Option<[f64; 3]>,
    /// How far the pelvis and everything above it is lowered (m, in [0, 0.5]; the knees bend
    /// forward). Hand positions stay measured from the floor. Default 0.
    #[serde(default)]
    crouch_m: f64,
}

/// `[target]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct TargetFile {
    /// `"in_hand"`: the person carries it; `"keyframes"`: it moves on its own keyframes.
    mode: TargetMode,
    /// `in_hand`: which hand. Default `"right"`.
    #[serde(default)]
    hand: Hand,
    /// `in_hand`: marker centre relative to the hand joint, in the body frame (m).
    /// Default `[0.05, 0, 0]`.
    #[serde(default = "default_hand_offset")]
    offset_m: [f64; 3],
    /// `in_hand`: marker orientation relative to the body frame, roll-pitch-yaw (deg); the
    /// marker's z axis is its face normal, its y axis up the printed square (OpenCV's marker
    /// frame). Default `[90, 0, 120]`: upright, the face looking forward turned 30° to the
    /// person's left (towards the built-in scenarios' rig, at the robot's right); a printed
    /// marker is not detected edge-on.
    #[serde(default = "default_hand_rpy")]
    rpy_deg: [f64; 3],
    /// `keyframes`: the script (`[[target.keyframes]]`), strictly increasing in time.
    #[serde(default)]
    keyframes: Vec<TargetKeyframeFile>,
}

fn default_hand_offset() -> [f64; 3] {
    [0.05, 0.0, 0.0]
}
fn default_hand_rpy() -> [f64; 3] {
    [90.0, 0.0, 120.0]
}
fn default_keyframe_rpy() -> [f64; 3] {
    [90.0, 0.0, -60.0]
}

/// How the target moves.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum TargetMode {
    /// Carried in the person's hand.
    InHand,
    /// On its own keyframes.
    Keyframes,
}

/// Left or right hand.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Hand {
    /// The left hand.
    Left,
    /// The right hand.
    #[default]
    Right,
}

/// `[[target.keyframes]]`: linear interpolation of the position, slerp of the orientation.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct TargetKeyframeFile {
    /// Time (s).
    t_s: f64,
    /// Marker centre in base (m).
    p_base_m: [f64; 3],
    /// Orientation, roll-pitch-yaw about the base axes (deg); the marker's z axis is its face
    /// normal, its y axis up the printed square. Default `[90, 0, -60]`: upright, the face
    /// looking along base -x (towards the robot from a target on its +x side) turned 30°
    /// towards base -y (where the built-in scenarios' rig stands).
    #[serde(default = "default_keyframe_rpy")]
    rpy_deg: [f64; 3],
}

/// `[[occlusions]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
struct OcclusionFile {
    /// Start (s).
    t_s: f64,
    /// Length (s, > 0).
    duration_s: f64,
    /// `"left"`, `"right"` or `"both"`.
    camera: OccludedCamera,
}

/// Which camera an occlusion blinds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum OccludedCamera {
    /// The left camera.
    Left,
    /// The right camera.
    Right,
    /// Both cameras.
    Both,
}

/// One of the two cameras.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Camera {
    /// The left camera (the stereo frame).
    Left,
    /// The right camera.
    Right,
}

/// `[controller]`: overrides of the controller's defaults.
#[derive(Debug, Clone, PartialEq, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct ControllerFile {
    /// `"qp"` or `"none"` (the paper's behaviour). Default `"qp"`.
    #[serde(default)]
    safety_filter: SafetyFilterChoice,
    /// Person-to-robot distance that stops the arm (m, > 0). Default: the controller's (0.10).
    #[serde(default)]
    protective_distance_m: Option<f64>,
    /// Largest flange speed (m/s, > 0). Default: the controller's (1.0).
    #[serde(default)]
    max_flange_speed_m_s: Option<f64>,
    /// Give the controller the true initial rig pose instead of calibrating online.
    /// Default false.
    #[serde(default)]
    fixed_calibration: bool,
}

/// The safety filter, as the file names it.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SafetyFilterChoice {
    /// The QP safety filter.
    #[default]
    Qp,
    /// No collision constraints (limits still clamped).
    None,
}

// ---------------------------------------------------------------------------------------------
// The validated scenario
// ---------------------------------------------------------------------------------------------

/// A static box in the cell.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CellBox {
    /// Pose of the centre in base.
    pub base_T_box: Isometry3<f64>,
    /// Half extents (m).
    pub half_extents_m: Vector3<f64>,
}

/// The stereo rig and its camera timing and noise, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct RigSpec {
    /// The rig model (the controller's: intrinsics, distortion, stereo extrinsics).
    pub rig: StereoRig,
    /// How the cameras see.
    pub camera: CameraMode,
    /// Rendered mode: how the images look.
    pub render: RenderSpec,
    /// True initial pose of the left camera in base.
    pub base_T_cam: Isometry3<f64>,
    /// Frame rate (Hz).
    pub rate_hz: f64,
    /// Capture-to-delivery latency (s).
    pub latency_s: f64,
    /// Pixel noise (px).
    pub pixel_noise_px: f64,
    /// Detection probability of a visible marker.
    pub detection_probability: f64,
}

/// How the simulated cameras see the markers.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum CameraMode {
    /// The true corners projected through the camera model, with Gaussian pixel noise.
    #[default]
    Projected,
    /// Images rendered from the true scene and searched by the real ArUco detector.
    Rendered,
}

impl CameraMode {
    /// The mode of a name (`projected`, `rendered`).
    pub fn from_name(name: &str) -> Option<Self> {
        match name {
            "projected" => Some(Self::Projected),
            "rendered" => Some(Self::Rendered),
            _ => None,
        }
    }

    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            Self::Projected => "projected",
            Self::Rendered => "rendered",
        }
    }
}

/// Rendered mode: the look of the images.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RenderSpec {
    /// Blur of the optics, σ (px).
    pub blur_px: f64,
    /// Sensor noise, σ (grey levels).
    pub image_noise: f64,
    /// Exposure (s).
    pub exposure_s: f64,
}

/// The cell's ArUco markers, validated.
#[derive(Debug, Clone, PartialEq)]
pub struct MarkerSpec {
    /// Dictionary (OpenCV name, known to OpenCV).
    pub dictionary: String,
    /// The target's id.
    pub target_id: i32,
    /// The end-effector marker's face ids, in its model's face order.
    pub ee_face_ids: Vec<i32>,
}

/// A move of the rig, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RigEvent {
    /// Start (s).
    pub t_s: f64,
    /// Length (s); 0: instant.
    pub duration_s: f64,
    /// Displacement of the camera centre in base axes (m).
    pub translation_m: Vector3<f64>,
    /// Rotation about the camera centre, in base axes.
    pub rotation: UnitQuaternion<f64>,
}

impl RigEvent {
    /// Apply the fraction `s` ∈ [0, 1] of this move to `pose`.
    fn apply(&self, pose: &Isometry3<f64>, s: f64) -> Isometry3<f64> {
        let rot = UnitQuaternion::identity().slerp(&self.rotation, s);
        Isometry3::from_parts(
            Translation3::from(pose.translation.vector + self.translation_m * s),
            rot * pose.rotation,
        )
    }
}

/// The skeleton sensor, validated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkeletonSpec {
    /// Frame rate (Hz).
    pub rate_hz: f64,
    /// Latency (s).
    pub latency_s: f64,
    /// Joint noise (m).
    pub noise_m: f64,
    /// Probability a frame is dropped.
    pub dropout_probability: f64,
    /// Probability a joint of a frame is untracked.
    pub untracked_probability: f64,
}

/// A person keyframe, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PersonKeyframe {
    /// Time (s).
    pub t_s: f64,
    /// Floor point under the pelvis (m, base x and y).
    pub position_m: Vector2<f64>,
    /// Heading about base z (rad).
    pub heading_rad: f64,
    /// Left hand in the body frame (m).
    pub left_hand_m: Vector3<f64>,
    /// Right hand in the body frame (m).
    pub right_hand_m: Vector3<f64>,
    /// Crouch depth (m).
    pub crouch_m: f64,
}

/// A target keyframe, in SI.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetKeyframe {
    /// Time (s).
    pub t_s: f64,
    /// Pose in base.
    pub base_T_target: Isometry3<f64>,
}

/// How the target moves, validated.
#[derive(Debug, Clone, PartialEq)]
pub enum TargetSpec {
    /// In the person's hand.
    InHand {
        /// Which hand.
        hand: Hand,
        /// Pose of the marker relative to the hand joint, in body axes.
        hand_T_target: Isometry3<f64>,
    },
    /// On its own keyframes.
    Keyframes(Vec<TargetKeyframe>),
}

/// An occlusion window.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Occlusion {
    /// Start (s).
    pub t_s: f64,
    /// Length (s).
    pub duration_s: f64,
    /// Which camera.
    pub camera: OccludedCamera,
}

/// Controller overrides, validated.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ControllerOverrides {
    /// Safety filter kind.
    pub safety_filter: SafetyFilterChoice,
    /// Protective distance (m), if overridden.
    pub protective_distance_m: Option<f64>,
    /// Largest flange speed (m/s), if overridden.
    pub max_flange_speed_m_s: Option<f64>,
    /// Hand the controller the true initial rig pose.
    pub fixed_calibration: bool,
}

/// A validated scenario: typed SI values and the scripted world.
#[derive(Debug, Clone, PartialEq)]
pub struct Scenario {
    /// Name.
    pub name: String,
    /// One-line description.
    pub description: String,
    /// Episode length (s).
    pub duration_s: f64,
    /// Seed when the caller gives none.
    pub seed_default: u64,
    /// URDF path (as written; [`Scenario::load`] resolves a relative one against the file's
    /// directory); `None`: the built-in TX90 (`data/robots/tx90.urdf`).
    pub urdf: Option<String>,
    /// The URDF chain's base link (`None`: its root).
    pub robot_base: Option<String>,
    /// The URDF chain's tip link (`None`: the end of its only branch).
    pub robot_tip: Option<String>,
    /// Where `package://` meshes are looked for, in order ([`Scenario::load`] resolves
    /// relative ones against the file's directory); then `ROS_PACKAGE_PATH`.
    pub package_dirs: Vec<String>,
    /// Initial joint positions (rad).
    pub q0_rad: Vec<f64>,
    /// Joint encoder noise (rad).
    pub joint_noise_rad: f64,
    /// Table top height in base (m).
    pub table_height_m: f64,
    /// Floor height in base (m).
    pub floor_height_m: f64,
    /// Static boxes.
    pub boxes: Vec<CellBox>,
    /// Stereo rig.
    pub rig: RigSpec,
    /// The ArUco markers.
    pub markers: MarkerSpec,
    /// Rig moves, in time order, not overlapping.
    pub rig_events: Vec<RigEvent>,
    /// Skeleton sensor.
    pub skeleton: SkeletonSpec,
    /// Person height (m).
    pub person_height_m: f64,
    /// Person script.
    pub person_keyframes: Vec<PersonKeyframe>,
    /// Target.
    pub target: TargetSpec,
    /// Occlusion windows.
    pub occlusions: Vec<Occlusion>,
    /// Controller overrides.
    pub controller: ControllerOverrides,
    /// `[randomize]`: what [`Scenario::draw`] draws per seed (`None`: a single cell).
    randomize: Option<randomize::Randomize>,
}

// ---------------------------------------------------------------------------------------------
// Built-ins
// ---------------------------------------------------------------------------------------------

const BUILTINS: [(&str, &str, &str); 10] = [
    (
        "default",
        "The paper's experiment in 70 s: calibrate, track a walking person's target, other arm across the path, below the table, out of reach, close to the base, rig moved, recalibrate, resume.",
        include_str!("../../../../data/scenarios/default.toml"),
    ),
    (
        "track",
        "Calibrate, then track the target a person carries while walking slowly along the table.",
        include_str!("../../../../data/scenarios/track.toml"),
    ),
    (
        "rig-move",
        "Track a still target; the rig is knocked (instant) and later carried to a new place; detect and recalibrate each time.",
        include_str!("../../../../data/scenarios/rig-move.toml"),
    ),
    (
        "human-avoid",
        "The person's free arm sweeps through the robot's workspace while the other hand holds the target.",
        include_str!("../../../../data/scenarios/human-avoid.toml"),
    ),
    (
        "table",
        "The target is lowered below the table top and raised again; the arm must stay above the table.",
        include_str!("../../../../data/scenarios/table.toml"),
    ),
    (
        "singularity",
        "The target is pulled out of reach (elbow must stay bent) and then brought over the robot base (wrist over J1).",
        include_str!("../../../../data/scenarios/singularity.toml"),
    ),
    (
        "self-collision",
        "The target moves close to the robot's own base column and shoulder, where the arm would fold onto itself.",
        include_str!("../../../../data/scenarios/self-collision.toml"),
    ),
    (
        "occlusion",
        "Track while the left, the right and then both cameras are blinded for a while.",
        include_str!("../../../../data/scenarios/occlusion.toml"),
    ),
    (
        "stress",
        "Everything at once: faster person, arm sweeps, table dips, out of reach, occlusions, two rig moves, more noise.",
        include_str!("../../../../data/scenarios/stress.toml"),
    ),
    (
        "stress-random",
        "The stress scenario with the cell drawn per seed: the person's speed, height and hand path, the rig's place and aim, noise, latency, the rig moves, the marker, the start.",
        include_str!("../../../../data/scenarios/stress-random.toml"),
    ),
];

/// The TOML text of a built-in scenario (`data/scenarios/<name>.toml`, compiled in).
pub fn builtin(name: &str) -> Option<&'static str> {
    BUILTINS
        .iter()
        .find(|(n, _, _)| *n == name)
        .map(|(_, _, text)| *text)
}

/// Names of the built-in scenarios with a one-line description each.
pub fn builtin_names() -> impl ExactSizeIterator<Item = (&'static str, &'static str)> {
    BUILTINS.iter().map(|(n, d, _)| (*n, *d))
}

// ---------------------------------------------------------------------------------------------
// Parsing and validation
// ---------------------------------------------------------------------------------------------

/// Key path of the span of a TOML error: the key on that line, prefixed by the table header
/// above it (`[[rig_events]]` counts its entries). Best effort; `None` when unclear.
fn key_at(text: &str, offset: usize) -> Option<String> {
    // Byte offsets: every one used to slice lies on a character boundary (any UTF-8 is safe).
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let line_start = text[..offset].rfind('\n').map_or(0, |i| i + 1);
    let line_end = text[offset..].find('\n').map_or(text.len(), |i| offset + i);
    let line = text.get(line_start..line_end)?.trim();
    let is_key_char = |c: char| c.is_ascii_alphanumeric() || c == '_' || c == '-' || c == '.';
    // An unknown key: the span is the key itself (an identifier followed by `=`).
    let rest = &text[offset..line_end];
    let end = rest.find(|c: char| !is_key_char(c)).unwrap_or(rest.len());
    let key = if end > 0 && rest[end..].trim_start().starts_with('=') {
        Some(rest[..end].to_string())
    } else {
        // A bad value: the key is the identifier before the last `=` ahead of it on the line
        // (inline tables have several).
        let before = &text[line_start..offset];
        before.rfind('=').map(|eq| {
            let head = before[..eq].trim_end();
            let start = head
                .char_indices()
                .rev()
                .find(|(_, c)| !is_key_char(*c))
                .map_or(0, |(i, c)| i + c.len_utf8());
            head[start..].to_string()
        })
    }
    .filter(|k| !k.is_empty());
    // Find the table header in force, and an open multi-line array of inline tables.
    let mut header: Option<String> = None;
    let mut counts: std::collections::HashMap<String, usize> = std::collections::HashMap::new();
    let mut array: Option<(String, usize)> = None;
    for l in text[..line_start].lines() {
        let l = l.trim();
        if let Some(name) = l.strip_prefix("[[").and_then(|r| r.split_once("]]")) {
            let name = name.0.trim().to_string();
            let n = counts.entry(name.clone()).or_insert(0);
            header = Some(format!("{name}[{n}]"));
            *n += 1;
            array = None;
        } else if let Some(name) = l.strip_prefix('[').and_then(|r| r.split_once(']')) {
            header = Some(name.0.trim().to_string());
            array = None;
        } else if l.starts_with('#') {
            continue;
        } else if l.starts_with('{') {
            if let Some((_, n)) = array.as_mut() {
                *n += 1;
            }
        } else if let Some((name, value)) = l.split_once('=') {
            if value.trim() == "[" {
                array = Some((name.trim().to_string(), 0));
            }
        } else if l.starts_with(']') {
            array = None;
        }
    }
    let mut path: Vec<String> = header.into_iter().collect();
    if let Some((name, n)) = array.filter(|_| line.starts_with('{')) {
        path.push(format!("{name}[{n}]"));
    }
    path.extend(key);
    (!path.is_empty()).then(|| path.join("."))
}

struct Validator<'a> {
    source: &'a str,
    /// The scenario file's directory (relative paths in it start there).
    dir: Option<&'a Path>,
}

impl Validator<'_> {
    fn err(&self, key: impl Into<String>, reason: impl Into<String>) -> ScenarioError {
        ScenarioError::Invalid {
            source_name: self.source.to_string(),
            key: key.into(),
            reason: reason.into(),
        }
    }

    fn finite(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} is not a finite number")))
        }
    }

    fn positive(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v > 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be positive and finite")))
        }
    }

    /// A sensor rate: at most one frame per 1 kHz tick.
    fn rate(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v > 0.0 && v <= crate::sensor::MAX_RATE_HZ {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be a rate in (0, 1000] Hz")))
        }
    }

    /// A sensor latency, in [0, 10] s.
    fn latency(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if (0.0..=crate::sensor::MAX_LATENCY_S).contains(&v) {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be a latency in [0, 10] s")))
        }
    }

    fn non_negative(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if v.is_finite() && v >= 0.0 {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} must be non-negative and finite")))
        }
    }

    fn probability(&self, key: &str, v: f64) -> Result<f64, ScenarioError> {
        if (0.0..=1.0).contains(&v) {
            Ok(v)
        } else {
            Err(self.err(key, format!("{v} is not a probability in [0, 1]")))
        }
    }

    fn vec3(&self, key: &str, v: [f64; 3]) -> Result<Vector3<f64>, ScenarioError> {
        for (i, x) in v.iter().enumerate() {
            self.finite(&format!("{key}[{i}]"), *x)?;
        }
        Ok(Vector3::from(v))
    }

    fn rpy(&self, key: &str, v: [f64; 3]) -> Result<UnitQuaternion<f64>, ScenarioError> {
        let r = self.vec3(key, v)?;
        Ok(UnitQuaternion::from_euler_angles(
            r.x.to_radians(),
            r.y.to_radians(),
            r.z.to_radians(),
        ))
    }

    /// Time `t` at `key` within [0, duration].
    fn time(&self, key: &str, t: f64, duration: f64) -> Result<f64, ScenarioError> {
        if t.is_finite() && (0.0..=duration).contains(&t) {
            Ok(t)
        } else {
            Err(self.err(
                key,
                format!("{t} s is outside the episode [0, {duration}] s"),
            ))
        }
    }

    /// Keyframe times strictly increasing.
    fn increasing(&self, list: &str, times: &[f64]) -> Result<(), ScenarioError> {
        for (i, w) in times.windows(2).enumerate() {
            if w[1] <= w[0] {
                return Err(self.err(
                    format!("{list}[{}].t_s", i + 1),
                    format!(
                        "{} s is not after the previous keyframe's {} s (keyframes must be in strictly increasing time)",
                        w[1], w[0]
                    ),
                ));
            }
        }
        Ok(())
    }
}

impl Scenario {
    /// Parse and validate a scenario from TOML `text`; `source` (a file name, or
    /// `builtin:<name>`) is named in every error.
    pub fn from_toml_str(text: &str, source: &str) -> Result<Self, ScenarioError> {
        Self::parse(text, source, None)
    }

    fn parse(text: &str, source: &str, dir: Option<&Path>) -> Result<Self, ScenarioError> {
        let syntax = |e: toml::de::Error| ScenarioError::Parse {
            source_name: source.to_string(),
            key: e.span().and_then(|s| key_at(text, s.start)),
            message: e.to_string().trim_end().to_string(),
        };
        let de = toml::Deserializer::parse(text).map_err(syntax)?;
        // The key path from the deserializer itself (`person.keyframes[3].heading_deg`); a
        // missing key is named by the message (`missing field `person``) at the table that
        // lacks it.
        let file: ScenarioFile = serde_path_to_error::deserialize(de).map_err(|e| {
            let path = e.path().to_string();
            let inner = e.into_inner();
            let line = inner
                .span()
                .map(|s| text[..s.start.min(text.len())].matches('\n').count() + 1);
            let message = inner.message().trim().replace('\n', " ");
            let (key, message) = match (path.as_str(), message.starts_with("missing field")) {
                (".", _) => (None, message),
                (_, true) => (Some(path), message),
                (_, false) => (
                    Some(path),
                    line.map_or(message.clone(), |l| format!("line {l}: {message}")),
                ),
            };
            ScenarioError::Parse {
                source_name: source.to_string(),
                key,
                message,
            }
        })?;
        Self::validate(file, &Validator { source, dir })
    }

    /// Read, parse and validate the scenario file at `path`; a relative `robot.urdf`,
    /// `robot.package_dirs` entry or `rig.file` is resolved against the file's directory.
    pub fn load(path: impl AsRef<Path>) -> Result<Self, ScenarioError> {
        let path = path.as_ref();
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| ScenarioError::Io {
            source_name: source.clone(),
            error,
        })?;
        let dir = path.parent().filter(|d| !d.as_os_str().is_empty());
        Self::parse(&text, &source, dir)
    }

    /// A built-in scenario, parsed and validated.
    pub fn builtin(name: &str) -> Result<Self, ScenarioError> {
        let text = builtin(name).ok_or_else(|| ScenarioError::UnknownBuiltin {
            name: name.to_string(),
            known: builtin_names()
                .map(|(n, _)| n)
                .collect::<Vec<_>>()
                .join(", "),
        })?;
        Self::from_toml_str(text, &format!("builtin:{name}"))
    }

    fn validate(mut f: ScenarioFile, v: &Validator<'_>) -> Result<Self, ScenarioError> {
        // A randomized scenario keeps its file: each seed's cell is drawn from it.
        let randomize_table = f.randomize.take();
        let randomize_file = randomize_table.as_ref().map(|_| f.clone());
        if f.name.trim().is_empty() {
            return Err(v.err("name", "must not be empty"));
        }
        let duration_s = v.positive("duration_s", f.duration_s)?;

        // Robot.
        let q0_deg = match (&f.robot.q0_deg, &f.robot.urdf) {
            (Some(q), _) => q.clone(),
            (None, None) => default_q0_deg(),
            (None, Some(_)) => {
                return Err(v.err(
                    "robot.q0_deg",
                    "required with robot.urdf: the arm's start, one value (deg) per joint",
                ));
            }
        };
        if q0_deg.is_empty() {
            return Err(v.err("robot.q0_deg", "needs one value per joint"));
        }
        for (key, given) in [
            ("robot.base", f.robot.base.is_some()),
            ("robot.tip", f.robot.tip.is_some()),
            ("robot.package_dirs", !f.robot.package_dirs.is_empty()),
        ] {
            if given && f.robot.urdf.is_none() {
                return Err(v.err(key, "only with robot.urdf (the TX90's chain is fixed)"));
            }
        }
        let q0_rad = q0_deg
            .iter()
            .enumerate()
            .map(|(i, q)| {
                v.finite(&format!("robot.q0_deg[{i}]"), *q)
                    .map(f64::to_radians)
            })
            .collect::<Result<Vec<_>, _>>()?;
        let joint_noise_rad = v
            .non_negative("robot.joint_noise_deg", f.robot.joint_noise_deg)?
            .to_radians();
        if let Some(u) = &f.robot.urdf {
            if u.trim().is_empty() {
                return Err(v.err(
                    "robot.urdf",
                    "must not be empty (leave it out for the TX90)",
                ));
            }
        }

        // Cell.
        let table_height_m = v.finite("cell.table_height_m", f.cell.table_height_m)?;
        let floor_height_m = v.finite("cell.floor_height_m", f.cell.floor_height_m)?;
        if floor_height_m >= table_height_m {
            return Err(v.err(
                "cell.floor_height_m",
                format!("{floor_height_m} m must be below the table top ({table_height_m} m)"),
            ));
        }
        let mut boxes = Vec::with_capacity(f.cell.boxes.len());
        for (i, b) in f.cell.boxes.iter().enumerate() {
            let k = format!("cell.boxes[{i}]");
            let center = v.vec3(&format!("{k}.center_m"), b.center_m)?;
            let half = v.vec3(&format!("{k}.half_extents_m"), b.half_extents_m)?;
            for j in 0..3 {
                v.positive(&format!("{k}.half_extents_m[{j}]"), half[j])?;
            }
            let rot = v.rpy(&format!("{k}.rpy_deg"), b.rpy_deg)?;
            boxes.push(CellBox {
                base_T_box: Isometry3::from_parts(center.into(), rot),
                half_extents_m: half,
            });
        }

        // Rig.
        let r = &f.rig;
        let position = v.vec3("rig.position_m", r.position_m)?;
        let look_at = v.vec3("rig.look_at_m", r.look_at_m)?;
        let dir = look_at - position;
        if dir.norm() < 1e-3 {
            return Err(v.err("rig.look_at_m", "must differ from rig.position_m"));
        }
        if dir.normalize().z.abs() > 0.999 {
            return Err(v.err(
                "rig.look_at_m",
                "the rig may not look straight up or down (its image y axis would be undefined)",
            ));
        }
        let stereo = match &r.file {
            Some(file) => {
                for (key, given) in [
                    ("rig.width_px", r.width_px.is_some()),
                    ("rig.height_px", r.height_px.is_some()),
                    ("rig.hfov_deg", r.hfov_deg.is_some()),
                    ("rig.baseline_m", r.baseline_m.is_some()),
                ] {
                    if given {
                        return Err(v.err(key, "the rig file gives the cameras; drop this key"));
                    }
                }
                let path = match v.dir {
                    Some(dir) if Path::new(file).is_relative() => dir.join(file),
                    _ => Path::new(file).to_path_buf(),
                };
                let rig_file = uvs_vision::rig_file::RigFile::load(&path)
                    .map_err(|e| v.err("rig.file", e.to_string()))?;
                rig_file
                    .rig(&path.display().to_string())
                    .map_err(|e| v.err("rig.file", e.to_string()))?
            }
            None => {
                let (width, height) = (r.width_px.unwrap_or(640), r.height_px.unwrap_or(480));
                if width == 0 {
                    return Err(v.err("rig.width_px", "must be positive"));
                }
                if height == 0 {
                    return Err(v.err("rig.height_px", "must be positive"));
                }
                let hfov = v.finite("rig.hfov_deg", r.hfov_deg.unwrap_or(60.0))?;
                if !(hfov > 0.0 && hfov < 180.0) {
                    return Err(v.err("rig.hfov_deg", format!("{hfov} deg must be in (0, 180)")));
                }
                let baseline = v.positive("rig.baseline_m", r.baseline_m.unwrap_or(0.2))?;
                let cam = PinholeCamera::from_hfov(width, height, hfov.to_radians())
                    .map_err(|e| v.err("rig.hfov_deg", e.to_string()))?;
                // Right camera at +x of the left: p_right = p_left - (b, 0, 0).
                StereoRig::new(
                    cam,
                    cam,
                    Matrix3::identity(),
                    Vector3::new(-baseline, 0.0, 0.0),
                )
                .map_err(|e| v.err("rig.baseline_m", e.to_string()))?
            }
        };
        let camera = match r.camera.as_deref() {
            None => CameraMode::Projected,
            Some(name) => CameraMode::from_name(name).ok_or_else(|| {
                v.err(
                    "rig.camera",
                    format!("{name:?}: expected \"projected\" or \"rendered\""),
                )
            })?,
        };
        let defaults = uvs_vision::render::RenderSettings::default();
        let render = RenderSpec {
            blur_px: v.non_negative("rig.blur_px", r.blur_px.unwrap_or(defaults.blur_sigma_px))?,
            image_noise: v.non_negative(
                "rig.image_noise",
                r.image_noise.unwrap_or(defaults.noise_sigma),
            )?,
            exposure_s: v.non_negative(
                "rig.exposure_s",
                r.exposure_s.unwrap_or(defaults.exposure_s),
            )?,
        };
        let rate = v.rate("rig.rate_hz", r.rate_hz)?;
        let latency = match r.latency_s {
            Some(l) => v.latency("rig.latency_s", l)?,
            None => 1.0 / rate,
        };
        let pixel_noise = v.non_negative("rig.pixel_noise_px", r.pixel_noise_px)?;
        let detection = v.probability("rig.detection_probability", r.detection_probability)?;
        let base_T_cam = Isometry3::from_parts(
            position.into(),
            UnitQuaternion::face_towards(&dir, &-Vector3::z()),
        );
        let rig = RigSpec {
            rig: stereo,
            camera,
            render,
            base_T_cam,
            rate_hz: rate,
            latency_s: latency,
            pixel_noise_px: pixel_noise,
            detection_probability: detection,
        };

        // Markers.
        let m = &f.markers;
        let dictionary = uvs_vision::Dictionary::by_name(&m.dictionary)
            .map_err(|e| v.err("markers.dictionary", e.to_string()))?;
        uvs_vision::MarkerIds::new(m.target_id, &m.ee_face_ids)
            .map_err(|e| v.err("markers", e.to_string()))?;
        for (key, id) in std::iter::once(("markers.target_id", &m.target_id))
            .chain(m.ee_face_ids.iter().map(|id| ("markers.ee_face_ids", id)))
        {
            if !dictionary.contains(*id) {
                return Err(v.err(
                    key,
                    format!(
                        "id {id} is not in {} (ids 0 to {})",
                        dictionary.name(),
                        dictionary.len().saturating_sub(1)
                    ),
                ));
            }
        }
        let markers = MarkerSpec {
            dictionary: m.dictionary.clone(),
            target_id: m.target_id,
            ee_face_ids: m.ee_face_ids.clone(),
        };

        // Rig events.
        let mut rig_events = Vec::with_capacity(f.rig_events.len());
        for (i, e) in f.rig_events.iter().enumerate() {
            let k = format!("rig_events[{i}]");
            let t = v.time(&format!("{k}.t_s"), e.t_s, duration_s)?;
            let d = v.non_negative(&format!("{k}.duration_s"), e.duration_s)?;
            if t + d > duration_s {
                return Err(v.err(
                    format!("{k}.duration_s"),
                    format!(
                        "the move ends at {} s, after the episode ({duration_s} s)",
                        t + d
                    ),
                ));
            }
            if let Some(prev) = rig_events.last().map(|p: &RigEvent| p.t_s + p.duration_s) {
                if t < prev {
                    return Err(v.err(
                        format!("{k}.t_s"),
                        format!(
                            "{t} s starts before the previous rig event ends ({prev} s); events must be in time order and not overlap"
                        ),
                    ));
                }
            }
            rig_events.push(RigEvent {
                t_s: t,
                duration_s: d,
                translation_m: v.vec3(&format!("{k}.translation_m"), e.translation_m)?,
                rotation: v.rpy(&format!("{k}.rpy_deg"), e.rpy_deg)?,
            });
        }

        // Skeleton sensor.
        let s = &f.skeleton;
        let s_rate = v.rate("skeleton.rate_hz", s.rate_hz)?;
        let skeleton = SkeletonSpec {
            rate_hz: s_rate,
            latency_s: match s.latency_s {
                Some(l) => v.latency("skeleton.latency_s", l)?,
                None => 1.0 / s_rate,
            },
            noise_m: v.non_negative("skeleton.noise_m", s.noise_m)?,
            dropout_probability: v
                .probability("skeleton.dropout_probability", s.dropout_probability)?,
            untracked_probability: v
                .probability("skeleton.untracked_probability", s.untracked_probability)?,
        };

        // Person.
        let h = v.finite("person.height_m", f.person.height_m)?;
        if !(1.2..=2.2).contains(&h) {
            return Err(v.err("person.height_m", format!("{h} m is not in [1.2, 2.2]")));
        }
        if f.person.keyframes.is_empty() {
            return Err(v.err("person.keyframes", "needs at least one keyframe"));
        }
        let scale = h / REFERENCE_HEIGHT_M;
        let mut person_keyframes = Vec::with_capacity(f.person.keyframes.len());
        for (i, kf) in f.person.keyframes.iter().enumerate() {
            let k = format!("person.keyframes[{i}]");
            let t = v.time(&format!("{k}.t_s"), kf.t_s, duration_s)?;
            let px = v.finite(&format!("{k}.position_m[0]"), kf.position_m[0])?;
            let py = v.finite(&format!("{k}.position_m[1]"), kf.position_m[1])?;
            let heading = v.finite(&format!("{k}.heading_deg"), kf.heading_deg)?;
            let crouch = v.finite(&format!("{k}.crouch_m"), kf.crouch_m)?;
            if !(0.0..=0.5).contains(&crouch) {
                return Err(v.err(
                    format!("{k}.crouch_m"),
                    format!("{crouch} m is not in [0, 0.5]"),
                ));
            }
            let hand = |name: &str, given: Option<[f64; 3]>, rest: [f64; 3]| match given {
                Some(p) => v.vec3(&format!("{k}.{name}"), p),
                None => Ok(Vector3::from(rest) * scale),
            };
            person_keyframes.push(PersonKeyframe {
                t_s: t,
                position_m: Vector2::new(px, py),
                heading_rad: heading.to_radians(),
                left_hand_m: hand("left_hand_m", kf.left_hand_m, REST_LEFT_HAND)?,
                right_hand_m: hand("right_hand_m", kf.right_hand_m, REST_RIGHT_HAND)?,
                crouch_m: crouch,
            });
        }
        let times: Vec<f64> = person_keyframes.iter().map(|k| k.t_s).collect();
        v.increasing("person.keyframes", &times)?;

        // Target.
        let tf = &f.target;
        let target = match tf.mode {
            TargetMode::InHand => {
                if !tf.keyframes.is_empty() {
                    return Err(v.err(
                        "target.keyframes",
                        "given, but target.mode is \"in_hand\" (use mode = \"keyframes\")",
                    ));
                }
                let offset = v.vec3("target.offset_m", tf.offset_m)?;
                if offset.norm() > 0.3 {
                    return Err(v.err(
                        "target.offset_m",
                        format!(
                            "{:.3} m from the hand is not in the hand (≤ 0.3 m)",
                            offset.norm()
                        ),
                    ));
                }
                TargetSpec::InHand {
                    hand: tf.hand,
                    hand_T_target: Isometry3::from_parts(
                        offset.into(),
                        v.rpy("target.rpy_deg", tf.rpy_deg)?,
                    ),
                }
            }
            TargetMode::Keyframes => {
                if tf.keyframes.is_empty() {
                    return Err(v.err(
                        "target.keyframes",
                        "needs at least one keyframe when target.mode is \"keyframes\"",
                    ));
                }
                let mut kfs = Vec::with_capacity(tf.keyframes.len());
                for (i, kf) in tf.keyframes.iter().enumerate() {
                    let k = format!("target.keyframes[{i}]");
                    kfs.push(TargetKeyframe {
                        t_s: v.time(&format!("{k}.t_s"), kf.t_s, duration_s)?,
                        base_T_target: Isometry3::from_parts(
                            v.vec3(&format!("{k}.p_base_m"), kf.p_base_m)?.into(),
                            v.rpy(&format!("{k}.rpy_deg"), kf.rpy_deg)?,
                        ),
                    });
                }
                let times: Vec<f64> = kfs.iter().map(|k| k.t_s).collect();
                v.increasing("target.keyframes", &times)?;
                TargetSpec::Keyframes(kfs)
            }
        };

        // Occlusions.
        let mut occlusions = Vec::with_capacity(f.occlusions.len());
        for (i, o) in f.occlusions.iter().enumerate() {
            let k = format!("occlusions[{i}]");
            let t = v.time(&format!("{k}.t_s"), o.t_s, duration_s)?;
            let d = v.positive(&format!("{k}.duration_s"), o.duration_s)?;
            occlusions.push(Occlusion {
                t_s: t,
                duration_s: d,
                camera: o.camera,
            });
        }

        // Controller.
        let c = &f.controller;
        let controller = ControllerOverrides {
            safety_filter: c.safety_filter,
            protective_distance_m: c
                .protective_distance_m
                .map(|d| v.positive("controller.protective_distance_m", d))
                .transpose()?,
            max_flange_speed_m_s: c
                .max_flange_speed_m_s
                .map(|d| v.positive("controller.max_flange_speed_m_s", d))
                .transpose()?,
            fixed_calibration: c.fixed_calibration,
        };

        // Paths in the file are relative to its directory.
        let resolve = |p: String| match v.dir {
            Some(dir) if Path::new(&p).is_relative() => dir.join(&p).display().to_string(),
            _ => p,
        };
        let mut scenario = Self {
            name: f.name,
            description: f.description,
            duration_s,
            seed_default: f.seed_default,
            urdf: f.robot.urdf.map(resolve),
            robot_base: f.robot.base,
            robot_tip: f.robot.tip,
            package_dirs: f.robot.package_dirs.into_iter().map(resolve).collect(),
            q0_rad,
            joint_noise_rad,
            table_height_m,
            floor_height_m,
            boxes,
            rig,
            markers,
            rig_events,
            skeleton,
            person_height_m: h,
            person_keyframes,
            target,
            occlusions,
            controller,
            randomize: None,
        };
        if let (Some(table), Some(file)) = (randomize_table, randomize_file) {
            scenario.randomize = Some(randomize::validate(&table, file, &scenario, v)?);
        }
        Ok(scenario)
    }

    /// Whether the scenario has a `[randomize]` table (each seed draws its own cell).
    pub fn is_randomized(&self) -> bool {
        self.randomize.is_some()
    }

    /// The `[randomize]` keys with their distributions, one line each (empty without the table).
    pub fn randomized_keys(&self) -> Vec<String> {
        self.randomize
            .as_ref()
            .map(randomize::Randomize::describe)
            .unwrap_or_default()
    }

    /// The cell of `seed`: for a randomized scenario every `[randomize]` key drawn and applied,
    /// validated as a file is (see [`randomize`]); otherwise the scenario itself, nothing drawn.
    ///
    /// # Errors
    /// A drawn cell that fails validation (named with the seed), e.g. a rig aimed straight down.
    pub fn draw(&self, seed: u64) -> Result<Drawn, ScenarioError> {
        match &self.randomize {
            Some(r) => r.draw(seed),
            None => Ok(Drawn {
                scenario: self.clone(),
                values: std::collections::BTreeMap::new(),
                marker_error_m: None,
            }),
        }
    }

    /// `base` with this scenario's overrides and cell applied: safety filter kind, protective
    /// distance, flange speed, table height, static boxes, pixel noise (the triangulation's;
    /// at least that for the calibrator and the target filter), and (with
    /// `fixed_calibration`) the true initial rig pose.
    pub fn controller_config(&self, base: ControllerConfig) -> ControllerConfig {
        let mut c = base;
        c.safety.kind = match self.controller.safety_filter {
            SafetyFilterChoice::Qp => SafetyFilterKind::Qp,
            SafetyFilterChoice::None => SafetyFilterKind::None,
        };
        if let Some(d) = self.controller.protective_distance_m {
            c.protective_distance_m = d;
        }
        if let Some(s) = self.controller.max_flange_speed_m_s {
            c.max_flange_speed_m_s = s;
        }
        c.table_height_m = Some(self.table_height_m);
        c.static_boxes = self
            .boxes
            .iter()
            .map(|b| (b.base_T_box, b.half_extents_m))
            .collect();
        // The detector's corner noise is a known property of the cameras, like their
        // intrinsics: the triangulation weighs pixels by it, and the calibrator and the target
        // filter never assume less (the calibrator's consistency check compares its fit against
        // it: left at its 0.3 px default it refused every fit of the 0.8 px `stress` rig). The
        // filter's own default (0.5 px) is kept when larger: it is inflated on purpose.
        let sigma = self.rig.pixel_noise_px.max(1e-3);
        c.pixel_sigma_px = sigma;
        c.calibrator.solver.pixel_sigma_px = c.calibrator.solver.pixel_sigma_px.max(sigma);
        c.ekf.pixel_sigma_px = c.ekf.pixel_sigma_px.max(sigma);
        c.fixed_base_T_cam = self
            .controller
            .fixed_calibration
            .then_some(self.rig.base_T_cam);
        c
    }

    // -----------------------------------------------------------------------------------------
    // The script
    // -----------------------------------------------------------------------------------------

    /// The person's keyframe interpolated at `t` (held before the first and after the last),
    /// with the distance walked so far (m, for the gait).
    fn person_state(&self, t: f64) -> (PersonKeyframe, f64) {
        let kfs = &self.person_keyframes;
        let mut walked = 0.0;
        // Validation guarantees a keyframe; a hand-built scenario without one stands still at
        // the origin rather than panicking.
        let (Some(&first), Some(&last)) = (kfs.first(), kfs.last()) else {
            let s = self.person_height_m / REFERENCE_HEIGHT_M;
            let rest = PersonKeyframe {
                t_s: 0.0,
                position_m: Vector2::zeros(),
                heading_rad: 0.0,
                left_hand_m: Vector3::from(REST_LEFT_HAND) * s,
                right_hand_m: Vector3::from(REST_RIGHT_HAND) * s,
                crouch_m: 0.0,
            };
            return (rest, 0.0);
        };
        if t <= first.t_s || kfs.len() == 1 {
            return (first, 0.0);
        }
        for w in kfs.windows(2) {
            let (a, b) = (w[0], w[1]);
            let seg = (b.position_m - a.position_m).norm();
            if t < b.t_s {
                let u = (t - a.t_s) / (b.t_s - a.t_s);
                let lerp = |x: f64, y: f64| x + (y - x) * u;
                let k = PersonKeyframe {
                    t_s: t,
                    position_m: a.position_m.lerp(&b.position_m, u),
                    heading_rad: lerp(a.heading_rad, b.heading_rad),
                    left_hand_m: a.left_hand_m.lerp(&b.left_hand_m, u),
                    right_hand_m: a.right_hand_m.lerp(&b.right_hand_m, u),
                    crouch_m: lerp(a.crouch_m, b.crouch_m),
                };
                return (k, walked + seg * u);
            }
            walked += seg;
        }
        (last, walked)
    }

    /// The rotation from the body frame at `t` to base, and the body origin in base.
    fn body_frame(&self, k: &PersonKeyframe) -> Isometry3<f64> {
        Isometry3::from_parts(
            Vector3::new(k.position_m.x, k.position_m.y, self.floor_height_m).into(),
            UnitQuaternion::from_axis_angle(&Vector3::z_axis(), k.heading_rad),
        )
    }

    /// The person's 25 Kinect v2 joints in base at time `t` (the true skeleton; the sensor adds
    /// noise). The body walks along the keyframes (linear interpolation, a gait that swings the
    /// feet with the distance walked); each arm reaches for its scripted hand position with a
    /// two-link solution (elbow down and out), clamped to the arm's reach.
    pub fn person_skeleton(&self, t: f64) -> [Vector3<f64>; KINECT_V2_JOINTS] {
        let (k, walked) = self.person_state(t);
        let s = self.person_height_m / REFERENCE_HEIGHT_M;
        let body = self.body_frame(&k);
        let mut j = [Vector3::zeros(); KINECT_V2_JOINTS];
        let p = |x: f64, y: f64, z: f64| Vector3::new(x, y, z) * s;
        j[SPINE_BASE] = p(0.0, 0.0, 0.95);
        j[SPINE_MID] = p(0.0, 0.0, 1.20);
        j[SPINE_SHOULDER] = p(0.0, 0.0, SHOULDER_HEIGHT_M);
        j[NECK] = p(0.0, 0.0, 1.50);
        j[HEAD] = p(0.0, 0.0, 1.62);
        j[SHOULDER_LEFT] = p(0.0, SHOULDER_HALF_WIDTH_M, SHOULDER_HEIGHT_M - 0.02);
        j[SHOULDER_RIGHT] = p(0.0, -SHOULDER_HALF_WIDTH_M, SHOULDER_HEIGHT_M - 0.02);
        // Crouch: lower the upper body (hands are goals measured from the floor).
        for i in [
            SPINE_BASE,
            SPINE_MID,
            SPINE_SHOULDER,
            NECK,
            HEAD,
            SHOULDER_LEFT,
            SHOULDER_RIGHT,
        ] {
            j[i].z -= k.crouch_m;
        }
        // Legs: the feet swing in antiphase with the distance walked.
        let phase = std::f64::consts::TAU * walked / STRIDE_M;
        for (side, hip, knee, ankle, foot, sign) in [
            (1.0, HIP_LEFT, KNEE_LEFT, ANKLE_LEFT, FOOT_LEFT, 1.0),
            (-1.0, HIP_RIGHT, KNEE_RIGHT, ANKLE_RIGHT, FOOT_RIGHT, -1.0),
        ] {
            let swing = sign * FOOT_SWING_M * phase.sin();
            j[hip] = p(0.0, side * 0.09, 0.92) - Vector3::z() * k.crouch_m;
            j[knee] = p(0.5 * swing, side * 0.10, 0.50)
                + Vector3::new(0.6 * k.crouch_m, 0.0, -0.3 * k.crouch_m);
            j[ankle] = p(swing, side * 0.10, 0.08);
            j[foot] = p(swing + 0.12, side * 0.10, 0.02);
        }
        // Arms.
        for (side, shoulder, elbow, wrist, hand, tip, thumb, goal) in [
            (
                1.0,
                SHOULDER_LEFT,
                ELBOW_LEFT,
                WRIST_LEFT,
                HAND_LEFT,
                HAND_TIP_LEFT,
                THUMB_LEFT,
                k.left_hand_m,
            ),
            (
                -1.0,
                SHOULDER_RIGHT,
                ELBOW_RIGHT,
                WRIST_RIGHT,
                HAND_RIGHT,
                HAND_TIP_RIGHT,
                THUMB_RIGHT,
                k.right_hand_m,
            ),
        ] {
            let arm = solve_arm(&j[shoulder], &goal, side, s);
            j[elbow] = arm.elbow;
            j[wrist] = arm.wrist;
            j[hand] = arm.hand;
            j[tip] = arm.hand + arm.dir * 0.07 * s;
            j[thumb] = arm.hand + arm.dir * 0.02 * s + arm.side * 0.04 * s;
        }
        for q in &mut j {
            *q = (body * Point3::from(*q)).coords;
        }
        j
    }

    /// The true pose of the target marker in base at `t` (`base_T_target`; the marker's z axis
    /// is its face normal).
    pub fn target_pose(&self, t: f64) -> Isometry3<f64> {
        match &self.target {
            TargetSpec::InHand {
                hand,
                hand_T_target,
            } => {
                let (k, _) = self.person_state(t);
                let joints = self.person_skeleton(t);
                let h = joints[match hand {
                    Hand::Left => HAND_LEFT,
                    Hand::Right => HAND_RIGHT,
                }];
                let body = self.body_frame(&k);
                Isometry3::from_parts(
                    (h + body.rotation * hand_T_target.translation.vector).into(),
                    body.rotation * hand_T_target.rotation,
                )
            }
            TargetSpec::Keyframes(kfs) => {
                let (Some(first), Some(last)) = (kfs.first(), kfs.last()) else {
                    return Isometry3::identity();
                };
                if t <= first.t_s {
                    return first.base_T_target;
                }
                for w in kfs.windows(2) {
                    if t < w[1].t_s {
                        let u = (t - w[0].t_s) / (w[1].t_s - w[0].t_s);
                        return w[0].base_T_target.lerp_slerp(&w[1].base_T_target, u);
                    }
                }
                last.base_T_target
            }
        }
    }

    /// The true pose of the left camera in base at `t` (`base_T_cam`), with every rig event
    /// up to `t` applied: an instant move from its `t_s` on, a carried move smoothly
    /// (smoothstep, zero velocity at both ends) over its duration.
    pub fn rig_pose(&self, t: f64) -> Isometry3<f64> {
        let mut pose = self.rig.base_T_cam;
        for e in &self.rig_events {
            if t < e.t_s {
                break;
            }
            let s = if e.duration_s > 0.0 {
                let u = ((t - e.t_s) / e.duration_s).clamp(0.0, 1.0);
                u * u * (3.0 - 2.0 * u)
            } else {
                1.0
            };
            pose = e.apply(&pose, s);
        }
        pose
    }

    /// Whether `camera` is blinded at `t` (inside `[t_s, t_s + duration_s)` of an occlusion of
    /// that camera or of both).
    pub fn occluded(&self, t: f64, camera: Camera) -> bool {
        self.occlusions.iter().any(|o| {
            let hits = matches!(
                (o.camera, camera),
                (OccludedCamera::Both, _)
                    | (OccludedCamera::Left, Camera::Left)
                    | (OccludedCamera::Right, Camera::Right)
            );
            hits && t >= o.t_s && t < o.t_s + o.duration_s
        })
    }

    /// A summary of the script for reports: one line per keyframe and event.
    pub fn summary(&self) -> String {
        let mut out = format!(
            "{} ({} s): {}\n",
            self.name, self.duration_s, self.description
        );
        for e in &self.rig_events {
            let _ = writeln!(
                out,
                "  rig moves at {} s over {} s by {:.3} m",
                e.t_s,
                e.duration_s,
                e.translation_m.norm()
            );
        }
        for o in &self.occlusions {
            let _ = writeln!(
                out,
                "  {:?} camera occluded at {} s for {} s",
                o.camera, o.t_s, o.duration_s
            );
        }
        out
    }
}

/// Joints of one arm, in the body frame.
struct ArmPose {
    elbow: Vector3<f64>,
    wrist: Vector3<f64>,
    hand: Vector3<f64>,
    /// Unit direction of the forearm and hand.
    dir: Vector3<f64>,
    /// Unit sideways direction of the hand (for the thumb).
    side: Vector3<f64>,
}

/// Two-link arm from `shoulder` to the hand `goal` (body frame), elbow towards a pole down,
/// outwards (`side` +1 left, -1 right) and back. The forearm and hand are one straight link;
/// a goal beyond reach is pulled in to 99.9 % of it (continuous).
fn solve_arm(shoulder: &Vector3<f64>, goal: &Vector3<f64>, side: f64, scale: f64) -> ArmPose {
    let a = UPPER_ARM_M * scale;
    let b = (FOREARM_M + HAND_M) * scale;
    let mut d = goal - shoulder;
    let reach = (a + b) * 0.999;
    let min_reach = (a - b).abs() + 0.01 * scale;
    let mut n = d.norm();
    if n < 1e-9 {
        d = Vector3::new(0.0, 0.0, -min_reach);
        n = min_reach;
    }
    let u = d / n;
    let n = n.clamp(min_reach, reach);
    let hand = shoulder + u * n;
    // Law of cosines: angle at the shoulder between the shoulder-hand line and the upper arm.
    let cos_alpha = ((a * a + n * n - b * b) / (2.0 * a * n)).clamp(-1.0, 1.0);
    let sin_alpha = (1.0 - cos_alpha * cos_alpha).sqrt();
    let mut w = Vector3::zeros();
    for pole in [
        Vector3::new(-0.3, 0.5 * side, -1.0),
        Vector3::new(0.0, side, 0.0),
    ] {
        let perp = pole - u * pole.dot(&u);
        if perp.norm() > 1e-6 {
            w = perp.normalize();
            break;
        }
    }
    let elbow = shoulder + a * (cos_alpha * u + sin_alpha * w);
    let dir = (hand - elbow).normalize();
    let wrist = hand - dir * HAND_M * scale;
    let lateral = dir.cross(&Vector3::z());
    let side_dir = if lateral.norm() > 1e-6 {
        lateral.normalize() * -side
    } else {
        Vector3::new(0.0, side, 0.0)
    };
    ArmPose {
        elbow,
        wrist,
        hand,
        dir,
        side: side_dir,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn key_at_finds_the_table_and_array_index() {
        let text = "a = 1\n[rig]\nx = 2\n[[ev]]\nt = 1\n[[ev]]\nt = \"x\"\n";
        let off = text.rfind("\"x\"").expect("there");
        assert_eq!(key_at(text, off).as_deref(), Some("ev[1].t"));
        assert_eq!(key_at(text, 0).as_deref(), Some("a"));
        let off = text.find("x = 2").expect("there");
        assert_eq!(key_at(text, off).as_deref(), Some("rig.x"));
        let text = "[p]\nk = [\n  { t = 1, u = 2 },\n  { t = 2, v = 3, u = \"a\" },\n]\n";
        let off = text.find("v = 3").expect("there");
        assert_eq!(key_at(text, off).as_deref(), Some("p.k[1].v"));
        let off = text.find("\"a\"").expect("there");
        assert_eq!(key_at(text, off).as_deref(), Some("p.k[1].u"));
    }

    #[test]
    fn the_arm_reaches_a_reachable_goal_with_its_link_lengths() {
        let sh = Vector3::new(0.0, -0.18, 1.40);
        let goal = Vector3::new(0.4, -0.2, 1.1);
        let arm = solve_arm(&sh, &goal, -1.0, 1.0);
        assert!((arm.hand - goal).norm() < 1e-9);
        assert!(((arm.elbow - sh).norm() - UPPER_ARM_M).abs() < 1e-9);
        assert!(((arm.wrist - arm.elbow).norm() - FOREARM_M).abs() < 1e-9);
        assert!(arm.elbow.z < sh.z, "elbow down");
        // Out of reach: clamped, the arm nearly straight, the hand towards the goal.
        let far = solve_arm(&sh, &Vector3::new(3.0, -0.18, 1.40), -1.0, 1.0);
        assert!(far.hand.x > 0.6 && far.hand.x < 0.65);
    }
}
