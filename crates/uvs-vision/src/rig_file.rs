//! `RIG.toml`: a calibrated stereo rig (what `uvs-cli calibrate-rig` writes, and what
//! scenarios, `uvs-cli run` and Python's `uvs.StereoRig.from_file` read back).
//!
//! ```toml
//! width_px = 640
//! height_px = 480
//!
//! [left]
//! K = [[554.3, 0.0, 320.0], [0.0, 554.3, 240.0], [0.0, 0.0, 1.0]]
//! distortion = [-0.1, 0.02, 0.0, 0.0, 0.0]   # OpenCV's k1, k2, p1, p2, k3
//!
//! [right]
//! K = [[...], [...], [...]]
//! distortion = [...]
//!
//! [stereo]
//! R_lr = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]   # p_right = R_lr · p_left + t_lr
//! t_lr_m = [-0.2, 0.0, 0.0]
//!
//! [quality]                # written by calibrate-rig; optional when read
//! left_rms_px = 0.21
//! right_rms_px = 0.22
//! stereo_rms_px = 0.25
//! views = 24
//! ```
//!
//! One typed schema: unknown keys are refused, every error names the file and the key.

use nalgebra::{Matrix3, Rotation3, Vector3};
use serde::{Deserialize, Serialize};
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_core::stereo::StereoRig;

/// Why a rig file could not be read or written.
#[derive(Debug, thiserror::Error)]
pub enum RigFileError {
    /// The file could not be read or written.
    #[error("{path}: {error}")]
    Io {
        /// The path.
        path: String,
        /// The I/O error.
        error: std::io::Error,
    },
    /// Not TOML, or not this schema (unknown key, wrong type, missing key).
    #[error("{source_name}: {message}")]
    Parse {
        /// Where the text came from.
        source_name: String,
        /// TOML's message, with line and column.
        message: String,
    },
    /// A value out of range.
    #[error("{source_name}: `{key}`: {reason}")]
    Invalid {
        /// Where the text came from.
        source_name: String,
        /// The key.
        key: String,
        /// What is wrong.
        reason: String,
    },
}

/// One camera of the file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct CameraSection {
    /// Intrinsic matrix, rows (px): `[[fx, 0, cx], [0, fy, cy], [0, 0, 1]]`.
    #[serde(rename = "K")]
    pub k: [[f64; 3]; 3],
    /// OpenCV's distortion coefficients `[k1, k2, p1, p2, k3]`.
    #[serde(default)]
    pub distortion: [f64; 5],
}

/// The stereo extrinsics.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct StereoSection {
    /// Rotation, rows: `p_right = R_lr · p_left + t_lr`.
    #[serde(rename = "R_lr")]
    pub r_lr: [[f64; 3]; 3],
    /// Translation (m).
    pub t_lr_m: [f64; 3],
}

/// How good the calibration was (informative).
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct QualitySection {
    /// Reprojection RMS of the left camera's own calibration (px).
    pub left_rms_px: f64,
    /// Of the right camera's (px).
    pub right_rms_px: f64,
    /// Of the stereo calibration (px).
    pub stereo_rms_px: f64,
    /// Views with the board seen in both images.
    pub views: usize,
}

/// The whole file.
#[derive(Debug, Clone, PartialEq, Deserialize, Serialize)]
#[serde(deny_unknown_fields)]
pub struct RigFile {
    /// Image width (px).
    pub width_px: u32,
    /// Image height (px).
    pub height_px: u32,
    /// The left camera (the stereo frame).
    pub left: CameraSection,
    /// The right camera.
    pub right: CameraSection,
    /// The extrinsics.
    pub stereo: StereoSection,
    /// The calibration's figures.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub quality: Option<QualitySection>,
}

fn invalid(source: &str, key: &str, reason: impl Into<String>) -> RigFileError {
    RigFileError::Invalid {
        source_name: source.to_string(),
        key: key.to_string(),
        reason: reason.into(),
    }
}

impl RigFile {
    /// Parse and check `text` (`source_name` names it in errors).
    ///
    /// # Errors
    /// [`RigFileError::Parse`] or [`RigFileError::Invalid`] naming the key.
    pub fn from_toml_str(text: &str, source_name: &str) -> Result<Self, RigFileError> {
        let file: Self = toml::from_str(text).map_err(|e| RigFileError::Parse {
            source_name: source_name.to_string(),
            message: e.to_string().trim_end().replace('\n', " "),
        })?;
        file.rig(source_name)?;
        Ok(file)
    }

    /// Read and check the file at `path`.
    ///
    /// # Errors
    /// As [`Self::from_toml_str`], or the file cannot be read.
    pub fn load(path: &std::path::Path) -> Result<Self, RigFileError> {
        let source = path.display().to_string();
        let text = std::fs::read_to_string(path).map_err(|error| RigFileError::Io {
            path: source.clone(),
            error,
        })?;
        Self::from_toml_str(&text, &source)
    }

    /// Write the file to `path` (whole or not at all: a temporary file renamed over it).
    ///
    /// # Errors
    /// The file cannot be written.
    pub fn save(&self, path: &std::path::Path) -> Result<(), RigFileError> {
        let io = |error| RigFileError::Io {
            path: path.display().to_string(),
            error,
        };
        let text = toml::to_string(self).map_err(|e| {
            io(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                e.to_string(),
            ))
        })?;
        let tmp = path.with_extension("toml.partial");
        std::fs::write(&tmp, text).map_err(io)?;
        std::fs::rename(&tmp, path).map_err(io)
    }

    /// The file of a rig (and, if given, its calibration figures).
    pub fn of(rig: &StereoRig, quality: Option<QualitySection>) -> Self {
        let section = |c: &PinholeCamera| CameraSection {
            k: [
                [c.fx(), 0.0, c.cx()],
                [0.0, c.fy(), c.cy()],
                [0.0, 0.0, 1.0],
            ],
            distortion: c
                .distortion()
                .map_or([0.0; 5], |d| [d.k1, d.k2, d.p1, d.p2, d.k3]),
        };
        let t = rig.right_T_left();
        let r = t.rotation.to_rotation_matrix();
        let m = r.matrix();
        Self {
            width_px: rig.left().width(),
            height_px: rig.left().height(),
            left: section(rig.left()),
            right: section(rig.right()),
            stereo: StereoSection {
                r_lr: [
                    [m[(0, 0)], m[(0, 1)], m[(0, 2)]],
                    [m[(1, 0)], m[(1, 1)], m[(1, 2)]],
                    [m[(2, 0)], m[(2, 1)], m[(2, 2)]],
                ],
                t_lr_m: [
                    t.translation.vector.x,
                    t.translation.vector.y,
                    t.translation.vector.z,
                ],
            },
            quality,
        }
    }

    /// The rig the file describes.
    ///
    /// # Errors
    /// [`RigFileError::Invalid`] naming the key: a size of zero, a `K` with skew, a non-zero or
    /// non-finite focal length or principal point, a last row that is not `[0, 0, 1]`, a
    /// non-finite distortion, a `R_lr` that is not a rotation, a non-finite `t_lr_m` or a zero
    /// baseline.
    pub fn rig(&self, source: &str) -> Result<StereoRig, RigFileError> {
        if self.width_px == 0 || self.height_px == 0 {
            return Err(invalid(
                source,
                "width_px",
                format!(
                    "{} × {} px: expected a positive size",
                    self.width_px, self.height_px
                ),
            ));
        }
        let camera = |c: &CameraSection, name: &str| -> Result<PinholeCamera, RigFileError> {
            let k = &c.k;
            let key = format!("{name}.K");
            if k.iter().flatten().any(|v| !v.is_finite()) {
                return Err(invalid(source, &key, "every entry must be finite"));
            }
            if k[2] != [0.0, 0.0, 1.0] || k[1][0] != 0.0 {
                return Err(invalid(
                    source,
                    &key,
                    format!("{k:?}: expected [[fx, 0, cx], [0, fy, cy], [0, 0, 1]]"),
                ));
            }
            if k[0][1] != 0.0 {
                return Err(invalid(
                    source,
                    &key,
                    format!("skew {} is not supported (expected 0)", k[0][1]),
                ));
            }
            if !(k[0][0] > 0.0 && k[1][1] > 0.0) {
                return Err(invalid(
                    source,
                    &key,
                    format!(
                        "focal lengths {} and {} px: K is not invertible (expected > 0)",
                        k[0][0], k[1][1]
                    ),
                ));
            }
            let camera = PinholeCamera::new(
                k[0][0],
                k[1][1],
                k[0][2],
                k[1][2],
                self.width_px,
                self.height_px,
            )
            .map_err(|e| invalid(source, &key, e.to_string()))?;
            let d = c.distortion;
            if d.iter().any(|v| !v.is_finite()) {
                return Err(invalid(
                    source,
                    &format!("{name}.distortion"),
                    format!("{d:?}: every coefficient must be finite"),
                ));
            }
            if d == [0.0; 5] {
                return Ok(camera);
            }
            camera
                .with_distortion(Distortion {
                    k1: d[0],
                    k2: d[1],
                    p1: d[2],
                    p2: d[3],
                    k3: d[4],
                })
                .map_err(|e| invalid(source, &format!("{name}.distortion"), e.to_string()))
        };
        let left = camera(&self.left, "left")?;
        let right = camera(&self.right, "right")?;
        let r = Matrix3::from_row_slice(&self.stereo.r_lr.concat());
        let orthogonal = (r.transpose() * r - Matrix3::identity()).norm() < 1e-6;
        if !(r.iter().all(|v| v.is_finite()) && orthogonal && r.determinant() > 0.0) {
            return Err(invalid(
                source,
                "stereo.R_lr",
                "not a rotation (orthonormal rows, determinant +1)",
            ));
        }
        let t = Vector3::from(self.stereo.t_lr_m);
        if !t.iter().all(|v| v.is_finite()) || t.norm() < 1e-6 {
            return Err(invalid(
                source,
                "stereo.t_lr_m",
                format!(
                    "{:?}: expected a finite, non-zero baseline",
                    self.stereo.t_lr_m
                ),
            ));
        }
        let rotation = Rotation3::from_matrix_unchecked(r);
        StereoRig::new(left, right, *rotation.matrix(), t)
            .map_err(|e| invalid(source, "stereo", e.to_string()))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sample() -> String {
        r#"
width_px = 640
height_px = 480

[left]
K = [[554.0, 0.0, 321.5], [0.0, 553.0, 239.0], [0.0, 0.0, 1.0]]
distortion = [-0.1, 0.02, 0.001, -0.002, 0.0]

[right]
K = [[556.0, 0.0, 318.0], [0.0, 555.0, 241.0], [0.0, 0.0, 1.0]]

[stereo]
R_lr = [[1.0, 0.0, 0.0], [0.0, 1.0, 0.0], [0.0, 0.0, 1.0]]
t_lr_m = [-0.2, 0.001, 0.0]
"#
        .to_string()
    }

    #[test]
    fn a_rig_file_round_trips_and_builds_the_rig() {
        let file = RigFile::from_toml_str(&sample(), "rig.toml").expect("valid");
        let rig = file.rig("rig.toml").expect("rig");
        assert_eq!(rig.left().fx(), 554.0);
        assert_eq!(rig.right().cx(), 318.0);
        assert!(rig.left().distortion().is_some() && rig.right().distortion().is_none());
        assert!((rig.baseline_m() - (0.2f64.hypot(0.001))).abs() < 1e-12);
        let again = RigFile::of(&rig, None);
        assert_eq!(again, file);
        let text = toml::to_string(&again).expect("serialise");
        assert_eq!(RigFile::from_toml_str(&text, "again").expect("valid"), file);
    }

    #[test]
    fn bad_files_name_the_key() {
        for (edit, key) in [
            (("width_px = 640", "width_px = 640\nfocal = 3"), "focal"),
            (("width_px = 640", "width_px = \"wide\""), "width_px"),
            (("[[554.0, 0.0, 321.5]", "[[0.0, 0.0, 321.5]"), "left.K"),
            (
                (
                    "[0.0, 553.0, 239.0], [0.0, 0.0, 1.0]]",
                    "[0.0, 553.0, 239.0], [0.0, 0.0, 2.0]]",
                ),
                "left.K",
            ),
            (("[[554.0, 0.0, 321.5]", "[[554.0, 0.3, 321.5]"), "skew"),
            (
                (
                    "[-0.1, 0.02, 0.001, -0.002, 0.0]",
                    "[nan, 0.02, 0.001, -0.002, 0.0]",
                ),
                "left.distortion",
            ),
            (
                ("R_lr = [[1.0, 0.0, 0.0]", "R_lr = [[2.0, 0.0, 0.0]"),
                "stereo.R_lr",
            ),
            (
                ("t_lr_m = [-0.2, 0.001, 0.0]", "t_lr_m = [0.0, 0.0, 0.0]"),
                "stereo.t_lr_m",
            ),
            (("[stereo]", "[stereo]\nbaseline = 1"), "baseline"),
        ] {
            let text = sample().replacen(edit.0, edit.1, 1);
            let e = RigFile::from_toml_str(&text, "rig.toml").expect_err(key);
            assert!(e.to_string().contains(key), "{key}: {e}");
            assert!(e.to_string().starts_with("rig.toml"), "{e}");
        }
    }
}
