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
use std::fmt::Write as _;
use std::path::Path;
use thiserror::Error;
use uvs_core::camera::PinholeCamera;
use uvs_core::controller::ControllerConfig;
use uvs_core::safety::SafetyFilterKind;
use uvs_core::stereo::StereoRig;

mod file;
mod parse;
mod randomize;
mod script;

use file::*;
pub use file::{Camera, Hand, OccludedCamera, SafetyFilterChoice, TargetMode};
use parse::*;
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

impl Scenario {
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
}

#[cfg(test)]
mod tests {
    use super::script::solve_arm;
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
