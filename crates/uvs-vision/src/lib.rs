//! # uvs-vision
//!
//! Everything of uvs that touches pixels, on OpenCV (Debian's 4.6 through the `opencv` crate,
//! modules core, imgproc, aruco, calib3d, imgcodecs, videoio): ArUco marker detection
//! ([`MarkerDetector`]), detections to the controller's camera frame ([`frame`]), rendered
//! camera images for the simulator ([`render`]), ChArUco boards ([`board`]), stereo rig
//! calibration from board views ([`rig_calibration`]) and its file ([`rig_file`]), and frames
//! from cameras, video files and image sequences, paired across two cameras ([`capture`]).
//!
//! `uvs-core` stays free of OpenCV and of I/O: this crate turns images into the corner pixels
//! the controller's camera frame takes ([`uvs_core::controller::CameraFrame`]), and a rig file
//! into the [`uvs_core::stereo::StereoRig`] the controller is built with.

pub mod board;
pub mod capture;
pub mod detect;
pub mod dictionary;
pub mod frame;
pub mod render;
pub mod rig_calibration;
pub mod rig_file;

pub use detect::{Detection, DetectorSettings, MarkerDetector, TrackingDetector};
pub use dictionary::{Dictionary, dictionary_names};
pub use frame::{MarkerIds, camera_frame};
/// The OpenCV bindings this crate is built on (the crates above use its `Mat`).
pub use opencv;

use thiserror::Error;

/// What went wrong in the vision layer. Every variant names the input or setting at fault.
#[derive(Debug, Error)]
pub enum VisionError {
    /// An ArUco dictionary name OpenCV does not have.
    #[error("unknown ArUco dictionary `{name}`: expected one of {known}")]
    UnknownDictionary {
        /// The name given.
        name: String,
        /// The names there are.
        known: String,
    },
    /// A setting out of range.
    #[error("`{key}` = {value}: expected {expected}")]
    BadSetting {
        /// The setting.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// An image of the wrong type or size.
    #[error("image: {reason}")]
    BadImage {
        /// What is wrong.
        reason: String,
    },
    /// A file (board, rig) with a bad value, named by its key.
    #[error("{source_name}: {}{reason}", if key.is_empty() { String::new() } else { format!("`{key}`: ") })]
    BadFile {
        /// The file.
        source_name: String,
        /// The key (empty when the file does not parse at all).
        key: String,
        /// What is wrong.
        reason: String,
    },
    /// A file or device could not be read or opened.
    #[error("{path}: {reason}")]
    Io {
        /// The path or device.
        path: String,
        /// Why.
        reason: String,
    },
    /// A calibration the data cannot support.
    #[error("{reason}")]
    Calibration {
        /// Why.
        reason: String,
    },
    /// OpenCV refused or failed.
    #[error("OpenCV: {0}")]
    OpenCv(#[from] opencv::Error),
}
