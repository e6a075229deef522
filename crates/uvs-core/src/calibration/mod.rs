//! Camera-to-base calibration: `base_T_cam` of an uncalibrated stereo rig from pairs of
//! (end-effector marker seen by the cameras, flange pose from forward kinematics), online while the
//! robot works and in batch for recorded data.
//!
//! # Pipeline
//!
//! ```text
//!  joint states (control tick) ──► JointHistory ──sample(t_capture)──► FK ──► base_T_flange ─┐
//!  marker corners (px, both cameras) ──► MarkerObservation (triangulated, covariance) ────────┤
//!                                                                                             ▼
//!                                         CalibrationPair ──► PairSet (bounded, spread kept)
//!                                                                    │ well conditioned
//!                                                                    ▼
//!        SVD registration (eqs. 9–12) ──► maximum likelihood in pixels (LM on SE(3), Huber)
//!                                                                    │
//!                                                  CalibrationEstimate (base_T_cam, offset, σ)
//!                                                                    │
//!                          OnlineCalibrator: residual watch, states, re-estimation, exploration
//! ```
//!
//! - [`history::JointHistory`] pairs each image with the joint state *at its capture time*
//!   (linear interpolation in a ring buffer), because the camera latency is tens of ms while the
//!   arm moves; pairing with the latest joint state instead biases the estimate (see the tests).
//! - [`marker::MarkerModel`] holds the marker's points in the flange frame (the four corners of
//!   an ArUco square at its nominal place); [`marker::MarkerObservation`] one frame's corners with
//!   their pixels in both cameras and their triangulated points (left-camera frame) and covariances.
//! - [`pairs::PairSet`] keeps a bounded, well-spread set of pairs and reports its
//!   [`pairs::Conditioning`] (RMS spreads of the centred marker positions along their principal
//!   axes, m).
//! - [`solver`] implements the estimation: the paper's SVD method (eqs. 9–12, through
//!   [`crate::registration::rigid_transform`]) registers the triangulated points (cam) on the
//!   FK-predicted points (base); maximum likelihood then minimises the reprojection error of the
//!   FK-predicted points in both images over `base_T_cam` (and, optionally, the marker's offset in
//!   the flange frame), with Huber weights, and reports the uncertainty.
//! - [`batch`] is the entry point for recorded data: marker points in base with their pixels (the
//!   shape of OpenCV's hand-eye functions and of the Python `uvs.calibrate_extrinsics`), or flange
//!   poses with the marker model for the joint offset estimate.
//! - [`online::OnlineCalibrator`] runs the whole loop per camera frame without allocating:
//!   collecting, estimating, watching the residuals, and recalibrating when the rig was moved,
//!   with its [`online::CalibrationState`] and transition times observable from outside.
//! - [`explore::Exploration`] generates a small exploratory motion around the flange that stops
//!   as soon as the calibration needs no more pairs (well conditioned, and the candidate precise
//!   enough).
//!
//! # Frames and units
//!
//! `base` (robot base), `cam` (left camera = stereo frame), `flange` (the model's tip link),
//! `marker`. `base_T_cam` maps a point of the camera frame into the base frame,
//! `p_base = base_T_cam * p_cam`. SI units inside; reports give standard deviations in degrees
//! and millimetres as well (named `_deg`, `_mm`).
//!
//! # Errors and outcomes
//!
//! [`CalibrationError`] is for bad configuration or input (each message names the offending
//! value). Outcomes — not enough spread, not converged, offset not observable, the rig moved —
//! are statuses inside the reports.

pub mod batch;
pub mod explore;
pub mod history;
pub mod marker;
pub mod online;
pub mod pairs;
pub mod solver;
pub mod stats;

pub use batch::{CalibrationReport, calibrate_extrinsics, calibrate_extrinsics_from_pairs};
pub use explore::{Exploration, ExplorationConfig, ExplorationStatus, KeepOutBox};
pub use history::JointHistory;
pub use marker::{
    CornerObservation, MAX_MARKER_FACES, MAX_MARKER_POINTS, MarkerModel, MarkerObservation,
};
pub use online::{
    Adoption, CalibrationState, CalibrationUpdate, CalibratorConfig, FrameTest, OnlineCalibrator,
    ReestimationJob, ReestimationOutcome, Transition,
};
pub use pairs::{CalibrationPair, Conditioning, PairOutcome, PairSet, PairSetConfig};
pub use solver::{
    CalibrationEstimate, Covariance9, FitStatus, Method, OffsetStatus, SolverConfig, WorkspaceBox,
};

use crate::kinematics::KinematicsError;
use crate::stereo::StereoError;
use thiserror::Error;

/// Bad configuration or input to calibration. Every message names the offending value.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum CalibrationError {
    /// A configuration value is out of range.
    #[error("calibration setting `{name}` = {value} is invalid: must be {requirement}")]
    InvalidSetting {
        /// Name of the field.
        name: &'static str,
        /// Its value (counts converted to f64).
        value: f64,
        /// What the field must satisfy.
        requirement: &'static str,
    },
    /// The joint history holds no joint state yet.
    #[error("joint history is empty: no joint state to sample at t = {t_s} s")]
    EmptyHistory {
        /// Requested time (s).
        t_s: f64,
    },
    /// The requested time lies outside the stored span of the joint history.
    #[error("t = {t_s} s is outside the joint history's span [{oldest_s}, {newest_s}] s")]
    OutsideHistory {
        /// Requested time (s).
        t_s: f64,
        /// Time of the oldest stored joint state (s).
        oldest_s: f64,
        /// Time of the newest stored joint state (s).
        newest_s: f64,
    },
    /// A joint state was pushed with a time not after the newest one.
    #[error("joint state at t = {t_s} s is not after the newest stored one at {newest_s} s")]
    NonIncreasingTime {
        /// Time given (s).
        t_s: f64,
        /// Time of the newest stored joint state (s).
        newest_s: f64,
    },
    /// A time stamp is NaN or infinite.
    #[error("time stamp {t_s} s is not finite")]
    NonFiniteTime {
        /// The time given (s).
        t_s: f64,
    },
    /// A slice has the wrong length.
    #[error("{what} has {got} entries, expected {expected}")]
    LengthMismatch {
        /// What the slice holds.
        what: &'static str,
        /// Its length.
        got: usize,
        /// The length required.
        expected: usize,
    },
    /// A number of the input is NaN or infinite.
    #[error("{what}[{index}] = {value} is not finite")]
    NonFinite {
        /// What the number belongs to.
        what: &'static str,
        /// Index of the offending entry (point, corner or coordinate).
        index: usize,
        /// Its value.
        value: f64,
    },
    /// A pose has a NaN or infinite entry.
    #[error("{what} is not a finite pose (translation {translation:?} m)")]
    NonFinitePose {
        /// Which pose.
        what: &'static str,
        /// Its translation (m).
        translation: [f64; 3],
    },
    /// A marker model needs 1 to [`MAX_MARKER_POINTS`] points.
    #[error("a marker model needs 1 to {MAX_MARKER_POINTS} points, got {got}")]
    MarkerPointCount {
        /// Number of points given.
        got: usize,
    },
    /// An observation holds a corner the marker model does not have.
    #[error("observation has corner {index}, but the marker model has only {count} points")]
    CornerOutsideMarker {
        /// Index of the corner.
        index: usize,
        /// Number of points of the marker model.
        count: usize,
    },
    /// A keep-out box is not a finite box with `min ≤ max`.
    #[error("keep-out box {index} is invalid: min {min_base:?} m, max {max_base:?} m")]
    InvalidKeepOutBox {
        /// Index of the box in the configuration.
        index: usize,
        /// Its lower corner (m, base).
        min_base: [f64; 3],
        /// Its upper corner (m, base).
        max_base: [f64; 3],
    },
    /// The joint state or the model is unusable for forward kinematics.
    #[error("kinematics: {0}")]
    Kinematics(#[from] KinematicsError),
    /// The stereo model refused an input (e.g. an invalid pixel standard deviation).
    #[error("stereo: {0}")]
    Stereo(#[from] StereoError),
}

/// Whether `min`–`max` (m, base) is an axis-aligned box: finite corners, `min ≤ max` on every
/// axis (the keep-out boxes' and the workspace box's check).
pub(crate) fn is_box(min: &nalgebra::Vector3<f64>, max: &nalgebra::Vector3<f64>) -> bool {
    min.iter().chain(max.iter()).all(|v| v.is_finite()) && (0..3).all(|i| min[i] <= max[i])
}

/// Checks that `value` is positive and finite, naming the field otherwise.
pub(crate) fn check_positive(name: &'static str, value: f64) -> Result<(), CalibrationError> {
    if value.is_finite() && value > 0.0 {
        Ok(())
    } else {
        Err(CalibrationError::InvalidSetting {
            name,
            value,
            requirement: "positive and finite",
        })
    }
}

/// Checks that a count is at least `min`, naming the field otherwise.
pub(crate) fn check_count(
    name: &'static str,
    value: usize,
    min: usize,
    requirement: &'static str,
) -> Result<(), CalibrationError> {
    if value >= min {
        Ok(())
    } else {
        Err(CalibrationError::InvalidSetting {
            name,
            value: value as f64,
            requirement,
        })
    }
}

/// Checks that a pose is finite.
pub(crate) fn check_pose(
    what: &'static str,
    pose: &nalgebra::Isometry3<f64>,
) -> Result<(), CalibrationError> {
    let t = &pose.translation.vector;
    let finite =
        t.iter().all(|v| v.is_finite()) && pose.rotation.coords.iter().all(|v| v.is_finite());
    if finite {
        Ok(())
    } else {
        Err(CalibrationError::NonFinitePose {
            what,
            translation: [t.x, t.y, t.z],
        })
    }
}
