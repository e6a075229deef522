//! The file schema (serde): what a scenario file may hold, before validation. Every struct
//! refuses unknown keys.

use serde::Deserialize;

use super::REFERENCE_HEIGHT_M;

/// The top level of a scenario file.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct ScenarioFile {
    /// Short name (the file stem by convention).
    pub(super) name: String,
    /// One-line description.
    pub(super) description: String,
    /// Length of the episode (s, > 0).
    pub(super) duration_s: f64,
    /// Seed used when the caller gives none. Default 0.
    #[serde(default)]
    pub(super) seed_default: u64,
    /// The robot.
    #[serde(default)]
    pub(super) robot: RobotFile,
    /// Table and static obstacles.
    #[serde(default)]
    pub(super) cell: CellFile,
    /// The stereo rig.
    pub(super) rig: RigFile,
    /// Moves of the rig (someone picks up the tripod), in time order.
    #[serde(default)]
    pub(super) rig_events: Vec<RigEventFile>,
    /// The skeleton sensor (Kinect).
    #[serde(default)]
    pub(super) skeleton: SkeletonFile,
    /// The person's script.
    pub(super) person: PersonFile,
    /// The target marker.
    pub(super) target: TargetFile,
    /// Marker dictionary and ids.
    #[serde(default)]
    pub(super) markers: MarkersFile,
    /// Windows in which a camera sees nothing.
    #[serde(default)]
    pub(super) occlusions: Vec<OcclusionFile>,
    /// Controller overrides.
    #[serde(default)]
    pub(super) controller: ControllerFile,
    /// Quantities drawn per seed ([`randomize`]); checked key by key in validation.
    #[serde(default)]
    pub(super) randomize: Option<toml::Table>,
}

/// `[robot]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RobotFile {
    /// URDF path, relative to the scenario file's directory; absent: the built-in TX90.
    #[serde(default)]
    pub(super) urdf: Option<String>,
    /// The URDF's base and tip links (default: its root, and the end of its only branch).
    #[serde(default)]
    pub(super) base: Option<String>,
    #[serde(default)]
    pub(super) tip: Option<String>,
    /// Directories searched, in order, for `package://NAME/…` mesh paths as `DIR/NAME/…`
    /// (relative to the scenario file), before `ROS_PACKAGE_PATH`.
    #[serde(default)]
    pub(super) package_dirs: Vec<String>,
    /// Initial joint positions (deg), one per joint. Default for the TX90 `[0, 15, 85, 0, 80,
    /// 0]`; required with `urdf` (another arm's start is not the TX90's).
    #[serde(default)]
    pub(super) q0_deg: Option<Vec<f64>>,
    /// Standard deviation of the joint encoder noise (deg, ≥ 0). Default 0.
    #[serde(default)]
    pub(super) joint_noise_deg: f64,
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

pub(super) fn default_q0_deg() -> Vec<f64> {
    vec![0.0, 15.0, 85.0, 0.0, 80.0, 0.0]
}

/// `[cell]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct CellFile {
    /// Height of the table top in base (m); the robot stands on it. Default 0.
    #[serde(default)]
    pub(super) table_height_m: f64,
    /// Height of the floor the person stands on, in base (m, below the table top).
    /// Default -0.75.
    #[serde(default = "default_floor")]
    pub(super) floor_height_m: f64,
    /// Static boxes (`[[cell.boxes]]`).
    #[serde(default)]
    pub(super) boxes: Vec<BoxFile>,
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

pub(super) fn default_floor() -> f64 {
    -0.75
}

/// `[[cell.boxes]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct BoxFile {
    /// Centre in base (m).
    pub(super) center_m: [f64; 3],
    /// Half extents (m, > 0).
    pub(super) half_extents_m: [f64; 3],
    /// Orientation as roll, pitch, yaw about the base axes (deg). Default 0.
    #[serde(default)]
    pub(super) rpy_deg: [f64; 3],
}

/// `[rig]`: two webcams on a tripod: identical ideal ones (`width_px`, `height_px`,
/// `hfov_deg`, `baseline_m`) or a calibrated pair from a rig file (`file`).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RigFile {
    /// True position of the left camera in base (m).
    pub(super) position_m: [f64; 3],
    /// A point in base the left camera looks at (m); the image's y axis points down.
    pub(super) look_at_m: [f64; 3],
    /// A `RIG.toml` (`uvs-cli calibrate-rig`), relative to the scenario's directory: the
    /// cameras' intrinsics, distortion and stereo extrinsics, instead of the four keys below.
    #[serde(default)]
    pub(super) file: Option<String>,
    /// Image width (px, > 0). Default 640.
    #[serde(default)]
    pub(super) width_px: Option<u32>,
    /// Image height (px, > 0). Default 480.
    #[serde(default)]
    pub(super) height_px: Option<u32>,
    /// Horizontal field of view (deg, in (0, 180)). Default 60.
    #[serde(default)]
    pub(super) hfov_deg: Option<f64>,
    /// Distance between the camera centres (m, > 0); the right camera is to the left camera's
    /// +x. Default 0.2.
    #[serde(default)]
    pub(super) baseline_m: Option<f64>,
    /// How the cameras see: `"projected"` (the markers' true corners projected, with Gaussian
    /// pixel noise; the default) or `"rendered"` (images drawn and searched by the real ArUco
    /// detector).
    #[serde(default)]
    pub(super) camera: Option<String>,
    /// Rendered mode: blur of the optics, σ (px, ≥ 0). Default 0.7.
    #[serde(default)]
    pub(super) blur_px: Option<f64>,
    /// Rendered mode: sensor noise, σ (grey levels, ≥ 0). Default 2.
    #[serde(default)]
    pub(super) image_noise: Option<f64>,
    /// Rendered mode: exposure time (s, ≥ 0; motion blur). Default 0.008.
    #[serde(default)]
    pub(super) exposure_s: Option<f64>,
    /// Frame rate (Hz, > 0). Default 30.
    #[serde(default = "default_rate")]
    pub(super) rate_hz: f64,
    /// Time from capture to delivery (s, ≥ 0). Default one frame (`1 / rate_hz`).
    #[serde(default)]
    pub(super) latency_s: Option<f64>,
    /// Standard deviation of a detected corner (px, ≥ 0). Default 0.3.
    #[serde(default = "default_pixel_noise")]
    pub(super) pixel_noise_px: f64,
    /// Probability that a marker visible in an image is detected (in [0, 1]). Default 1.
    #[serde(default = "one")]
    pub(super) detection_probability: f64,
}

/// `[markers]`: the ArUco markers of the cell (rendered cameras and real ones).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct MarkersFile {
    /// ArUco dictionary by OpenCV name. Default `DICT_4X4_50`.
    #[serde(default = "default_dictionary")]
    pub(super) dictionary: String,
    /// The target marker's id. Default 0.
    #[serde(default)]
    pub(super) target_id: i32,
    /// The ids of the end-effector marker cube's faces: front, +x, −x, +y, −y. Default 1–5.
    #[serde(default = "default_face_ids")]
    pub(super) ee_face_ids: Vec<i32>,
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

pub(super) fn default_dictionary() -> String {
    "DICT_4X4_50".to_string()
}
pub(super) fn default_face_ids() -> Vec<i32> {
    vec![1, 2, 3, 4, 5]
}
pub(super) fn default_rate() -> f64 {
    30.0
}
pub(super) fn default_pixel_noise() -> f64 {
    0.3
}
pub(super) fn one() -> f64 {
    1.0
}

/// `[[rig_events]]`: at `t_s` the rig moves by a rigid transform about its own centre.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct RigEventFile {
    /// Start of the move (s, in [0, duration_s]).
    pub(super) t_s: f64,
    /// Length of the move (s, ≥ 0): 0 is instant (knocked), > 0 carried with a smooth
    /// (zero-velocity at both ends) interpolation. Default 0.
    #[serde(default)]
    pub(super) duration_s: f64,
    /// Displacement of the left camera's centre, in base axes (m). Default 0.
    #[serde(default)]
    pub(super) translation_m: [f64; 3],
    /// Rotation about the camera's centre as roll, pitch, yaw about the base axes (deg).
    /// Default 0.
    #[serde(default)]
    pub(super) rpy_deg: [f64; 3],
}

/// `[skeleton]`: the skeleton tracker (Kinect v2).
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct SkeletonFile {
    /// Frame rate (Hz, > 0). Default 30.
    #[serde(default = "default_rate")]
    pub(super) rate_hz: f64,
    /// Time from capture to delivery (s, ≥ 0). Default one frame (`1 / rate_hz`).
    #[serde(default)]
    pub(super) latency_s: Option<f64>,
    /// Standard deviation of each joint coordinate (m, ≥ 0). Default 0.03.
    #[serde(default = "default_joint_noise")]
    pub(super) noise_m: f64,
    /// Probability that a frame is dropped (in [0, 1]). Default 0.
    #[serde(default)]
    pub(super) dropout_probability: f64,
    /// Probability that a joint of a frame is reported untracked (NaN), each joint on its own
    /// (in [0, 1]). Default 0.
    #[serde(default)]
    pub(super) untracked_probability: f64,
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

pub(super) fn default_joint_noise() -> f64 {
    0.03
}

/// `[person]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PersonFile {
    /// Body height (m, in [1.2, 2.2]); scales the skeleton. Default 1.75.
    #[serde(default = "default_person_height")]
    pub(super) height_m: f64,
    /// Script (`[[person.keyframes]]`), strictly increasing in time, at least one.
    pub(super) keyframes: Vec<PersonKeyframeFile>,
}

pub(super) fn default_person_height() -> f64 {
    REFERENCE_HEIGHT_M
}

/// `[[person.keyframes]]`: the body and arms at one time; linear interpolation in between.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct PersonKeyframeFile {
    /// Time (s).
    pub(super) t_s: f64,
    /// Floor point under the pelvis, in base (m, x and y).
    pub(super) position_m: [f64; 2],
    /// Direction the person faces, about base z from +x (deg). Interpolated without
    /// wrap-around: write 190 rather than -170 to turn the short way from 170.
    pub(super) heading_deg: f64,
    /// Left hand (HandLeft joint) in the body frame (m: forward, left, up from the floor).
    /// Default: hanging relaxed.
    #[serde(default)]
    pub(super) left_hand_m: Option<[f64; 3]>,
    /// Right hand (HandRight joint) in the body frame (m). Default: hanging relaxed.
    #[serde(default)]
    pub(super) right_hand_m: Option<[f64; 3]>,
    /// How far the pelvis and everything above it is lowered (m, in [0, 0.5]; the knees bend
    /// forward). Hand positions stay measured from the floor. Default 0.
    #[serde(default)]
    pub(super) crouch_m: f64,
}

/// `[target]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct TargetFile {
    /// `"in_hand"`: the person carries it; `"keyframes"`: it moves on its own keyframes.
    pub(super) mode: TargetMode,
    /// `in_hand`: which hand. Default `"right"`.
    #[serde(default)]
    pub(super) hand: Hand,
    /// `in_hand`: marker centre relative to the hand joint, in the body frame (m).
    /// Default `[0.05, 0, 0]`.
    #[serde(default = "default_hand_offset")]
    pub(super) offset_m: [f64; 3],
    /// `in_hand`: marker orientation relative to the body frame, roll-pitch-yaw (deg); the
    /// marker's z axis is its face normal, its y axis up the printed square (OpenCV's marker
    /// frame). Default `[90, 0, 120]`: upright, the face looking forward turned 30° to the
    /// person's left (towards the built-in scenarios' rig, at the robot's right); a printed
    /// marker is not detected edge-on.
    #[serde(default = "default_hand_rpy")]
    pub(super) rpy_deg: [f64; 3],
    /// `keyframes`: the script (`[[target.keyframes]]`), strictly increasing in time.
    #[serde(default)]
    pub(super) keyframes: Vec<TargetKeyframeFile>,
}

pub(super) fn default_hand_offset() -> [f64; 3] {
    [0.05, 0.0, 0.0]
}
pub(super) fn default_hand_rpy() -> [f64; 3] {
    [90.0, 0.0, 120.0]
}
pub(super) fn default_keyframe_rpy() -> [f64; 3] {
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
pub(super) struct TargetKeyframeFile {
    /// Time (s).
    pub(super) t_s: f64,
    /// Marker centre in base (m).
    pub(super) p_base_m: [f64; 3],
    /// Orientation, roll-pitch-yaw about the base axes (deg); the marker's z axis is its face
    /// normal, its y axis up the printed square. Default `[90, 0, -60]`: upright, the face
    /// looking along base -x (towards the robot from a target on its +x side) turned 30°
    /// towards base -y (where the built-in scenarios' rig stands).
    #[serde(default = "default_keyframe_rpy")]
    pub(super) rpy_deg: [f64; 3],
}

/// `[[occlusions]]`.
#[derive(Debug, Clone, PartialEq, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct OcclusionFile {
    /// Start (s).
    pub(super) t_s: f64,
    /// Length (s, > 0).
    pub(super) duration_s: f64,
    /// `"left"`, `"right"` or `"both"`.
    pub(super) camera: OccludedCamera,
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
pub(super) struct ControllerFile {
    /// `"qp"` or `"none"` (the paper's behaviour). Default `"qp"`.
    #[serde(default)]
    pub(super) safety_filter: SafetyFilterChoice,
    /// Person-to-robot distance that stops the arm (m, > 0). Default: the controller's (0.10).
    #[serde(default)]
    pub(super) protective_distance_m: Option<f64>,
    /// Largest flange speed (m/s, > 0). Default: the controller's (1.0).
    #[serde(default)]
    pub(super) max_flange_speed_m_s: Option<f64>,
    /// Give the controller the true initial rig pose instead of calibrating online.
    /// Default false.
    #[serde(default)]
    pub(super) fixed_calibration: bool,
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
