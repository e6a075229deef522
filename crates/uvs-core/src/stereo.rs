//! A calibrated stereo pair: two [`PinholeCamera`]s and the rigid transform between them
//! (the paper's eq. 7), with stereo projection and triangulation.
//!
//! The stereo frame is the left-camera frame `cam` (m); `right` is the right-camera frame.
//! A point `X` in the left-camera frame is `X_R = R_LR·X + t_LR` in the right camera (eq. 7),
//! i.e. `p_right = right_T_left * p_cam`.

use nalgebra::{
    Isometry3, Matrix2, Matrix3, Matrix3x4, Matrix4x3, Rotation3, Translation3, UnitQuaternion,
    Vector2, Vector3,
};
use thiserror::Error;

use crate::camera::{CameraError, PinholeCamera};
use crate::triangulation::{TriangulatedPoint, TriangulationError, View, triangulate_linear};

/// Tolerance on `R_LR` in [`StereoRig::new`]: largest entry of `RᵀR − I` and `|det R − 1|`.
pub const ROTATION_TOLERANCE: f64 = 1e-6;

/// Smallest baseline (distance between the camera centres, m) [`StereoRig::new`] accepts.
pub const MIN_BASELINE_M: f64 = 1e-6;

/// Which camera of the rig an error is about.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    /// The left camera (the stereo frame).
    Left,
    /// The right camera.
    Right,
}

impl std::fmt::Display for Side {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Side::Left => "left",
            Side::Right => "right",
        })
    }
}

/// Errors of the stereo model. Each message names the offending value.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum StereoError {
    /// `R_LR` or `t_LR` has a non-finite entry.
    #[error("extrinsics R_LR / t_LR must be finite (t_LR = {t_lr:?} m)")]
    NonFiniteExtrinsics {
        /// The translation given (m).
        t_lr: [f64; 3],
    },
    /// `R_LR` is not a rotation within [`ROTATION_TOLERANCE`].
    #[error(
        "R_LR is not a rotation: max |RᵀR − I| = {orthonormality_error:e}, det = {det} \
         (tolerance {ROTATION_TOLERANCE:e})"
    )]
    NotARotation {
        /// Largest entry of `|RᵀR − I|`.
        orthonormality_error: f64,
        /// Determinant of the matrix given.
        det: f64,
    },
    /// The camera centres coincide (baseline below [`MIN_BASELINE_M`]).
    #[error("stereo baseline must be at least {MIN_BASELINE_M:e} m, got {baseline_m:e} m")]
    ZeroBaseline {
        /// Distance between the camera centres (m).
        baseline_m: f64,
    },
    /// The pixel standard deviation is not positive and finite.
    #[error("pixel standard deviation must be positive and finite, got {sigma_px} px")]
    InvalidPixelSigma {
        /// The rejected standard deviation (px).
        sigma_px: f64,
    },
    /// A pixel could not be undistorted.
    #[error("{side} camera: {source}")]
    Undistortion {
        /// The camera whose pixel failed.
        side: Side,
        /// Why.
        source: CameraError,
    },
    /// Triangulation failed (view 0 is the left camera, view 1 the right).
    #[error("stereo triangulation: {0}")]
    Triangulation(#[from] TriangulationError),
}

/// A pixel in each camera of the rig (px; measured, i.e. distorted if the camera has
/// distortion).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StereoPixels {
    /// Pixel in the left image (px).
    pub left: Vector2<f64>,
    /// Pixel in the right image (px).
    pub right: Vector2<f64>,
}

/// An immutable, calibrated stereo rig: left and right cameras and `right_T_left` (eq. 7).
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)] // `right_T_left`: the project's frame-naming convention, `a_T_b`
pub struct StereoRig {
    left: PinholeCamera,
    right: PinholeCamera,
    right_T_left: Isometry3<f64>,
}

impl StereoRig {
    /// A rig from its cameras and eq. 7, `X_R = R_LR·X + t_LR` (m), mapping a point of the
    /// left-camera frame into the right camera. `r_lr` is re-orthonormalised (nearest rotation,
    /// by SVD) after the check.
    ///
    /// # Errors
    /// [`StereoError::NonFiniteExtrinsics`], [`StereoError::NotARotation`] unless `r_lr` is
    /// orthonormal with determinant +1 within [`ROTATION_TOLERANCE`],
    /// [`StereoError::ZeroBaseline`] if the camera centres are closer than [`MIN_BASELINE_M`].
    pub fn new(
        left: PinholeCamera,
        right: PinholeCamera,
        r_lr: Matrix3<f64>,
        t_lr: Vector3<f64>,
    ) -> Result<Self, StereoError> {
        if !(r_lr.iter().all(|e| e.is_finite()) && t_lr.iter().all(|e| e.is_finite())) {
            return Err(StereoError::NonFiniteExtrinsics {
                t_lr: [t_lr.x, t_lr.y, t_lr.z],
            });
        }
        let orthonormality_error = (r_lr.transpose() * r_lr - Matrix3::identity()).amax();
        let det = r_lr.determinant();
        let not_a_rotation = StereoError::NotARotation {
            orthonormality_error,
            det,
        };
        if !(orthonormality_error <= ROTATION_TOLERANCE && (det - 1.0).abs() <= ROTATION_TOLERANCE)
        {
            return Err(not_a_rotation);
        }
        let svd = r_lr.svd(true, true);
        let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
            return Err(not_a_rotation);
        };
        let rotation = Rotation3::from_matrix_unchecked(u * v_t);
        // The left camera's centre seen from the right camera is t_LR, so |t_LR| is the baseline.
        let baseline_m = t_lr.norm();
        if baseline_m < MIN_BASELINE_M {
            return Err(StereoError::ZeroBaseline { baseline_m });
        }
        Ok(Self {
            left,
            right,
            right_T_left: Isometry3::from_parts(
                Translation3::from(t_lr),
                UnitQuaternion::from_rotation_matrix(&rotation),
            ),
        })
    }

    /// The left camera (its frame is the stereo frame).
    pub fn left(&self) -> &PinholeCamera {
        &self.left
    }

    /// The right camera.
    pub fn right(&self) -> &PinholeCamera {
        &self.right
    }

    /// `right_T_left`: maps a point of the left-camera frame to the right-camera frame (eq. 7).
    #[allow(non_snake_case)] // the project's frame-naming convention, `a_T_b`
    pub fn right_T_left(&self) -> &Isometry3<f64> {
        &self.right_T_left
    }

    /// Distance between the two camera centres (m).
    pub fn baseline_m(&self) -> f64 {
        self.right_T_left.translation.vector.norm()
    }

    /// Projection matrices of ideal (undistorted) pixels, in the left-camera frame:
    /// `P_L = K_L[I|0]` and `P_R = K_R[R_LR|t_LR]` (px).
    pub fn projection_matrices(&self) -> (Matrix3x4<f64>, Matrix3x4<f64>) {
        let mut extrinsics_left = Matrix3x4::zeros();
        extrinsics_left
            .fixed_view_mut::<3, 3>(0, 0)
            .fill_with_identity();
        let mut extrinsics_right = Matrix3x4::zeros();
        extrinsics_right
            .fixed_view_mut::<3, 3>(0, 0)
            .copy_from(&self.right_T_left.rotation.to_rotation_matrix().into_inner());
        extrinsics_right
            .fixed_view_mut::<3, 1>(0, 3)
            .copy_from(&self.right_T_left.translation.vector);
        (
            self.left.k() * extrinsics_left,
            self.right.k() * extrinsics_right,
        )
    }

    /// The measured pixels of `p_cam` (m, left-camera frame) in both cameras; `None` if the
    /// point is not in front of either camera (see [`PinholeCamera::project`]).
    pub fn project(&self, p_cam: &Vector3<f64>) -> Option<StereoPixels> {
        let left = self.left.project(p_cam)?;
        let right = self
            .right
            .project(&self.right_T_left.transform_point(&(*p_cam).into()).coords)?;
        Some(StereoPixels { left, right })
    }

    /// [`Self::project`] and the 4×3 Jacobian d (u_L, v_L, u_R, v_R) / d `p_cam` (px/m),
    /// including distortion.
    pub fn project_with_jacobian(
        &self,
        p_cam: &Vector3<f64>,
    ) -> Option<(StereoPixels, Matrix4x3<f64>)> {
        let (left, jac_left) = self.left.project_with_jacobian(p_cam)?;
        let p_right = self.right_T_left.transform_point(&(*p_cam).into()).coords;
        let (right, jac_right) = self.right.project_with_jacobian(&p_right)?;
        // d p_right / d p_cam = R_LR.
        let jac_right = jac_right * self.right_T_left.rotation.to_rotation_matrix().into_inner();
        let mut jac = Matrix4x3::zeros();
        jac.fixed_view_mut::<2, 3>(0, 0).copy_from(&jac_left);
        jac.fixed_view_mut::<2, 3>(2, 0).copy_from(&jac_right);
        Some((StereoPixels { left, right }, jac))
    }

    /// Triangulates a point (m, left-camera frame) from its measured pixels `x_left`, `x_right`
    /// (px), each with independent isotropic noise of standard deviation `pixel_sigma_px`:
    /// see [`Self::triangulate_with_covariances`].
    ///
    /// # Errors
    /// [`StereoError::InvalidPixelSigma`] unless `pixel_sigma_px` is positive and finite; as
    /// [`Self::triangulate_with_covariances`].
    pub fn triangulate(
        &self,
        x_left: &Vector2<f64>,
        x_right: &Vector2<f64>,
        pixel_sigma_px: f64,
    ) -> Result<TriangulatedPoint, StereoError> {
        if !(pixel_sigma_px.is_finite() && pixel_sigma_px > 0.0) {
            return Err(StereoError::InvalidPixelSigma {
                sigma_px: pixel_sigma_px,
            });
        }
        let cov = Matrix2::identity() * (pixel_sigma_px * pixel_sigma_px);
        self.triangulate_with_covariances(x_left, &cov, x_right, &cov)
    }

    /// Triangulates a point (m, left-camera frame) from its measured pixels (px) and their 2×2
    /// covariances (px²): undistorts both pixels, pushes each covariance through its
    /// undistortion Jacobian (`Σ_ideal = J Σ Jᵀ`), and runs [`triangulate_linear`] with
    /// [`Self::projection_matrices`] (view 0 = left, view 1 = right).
    ///
    /// # Errors
    /// [`StereoError::Undistortion`] naming the camera whose pixel is non-finite or cannot be
    /// undistorted; [`StereoError::Triangulation`] otherwise (bad covariance, parallel rays,
    /// point behind a camera).
    pub fn triangulate_with_covariances(
        &self,
        x_left: &Vector2<f64>,
        cov_left: &Matrix2<f64>,
        x_right: &Vector2<f64>,
        cov_right: &Matrix2<f64>,
    ) -> Result<TriangulatedPoint, StereoError> {
        let (p_left, p_right) = self.projection_matrices();
        let view = |side, camera: &PinholeCamera, p, px, cov: &Matrix2<f64>| {
            let (pixel, jac) = camera
                .undistort_pixel_with_jacobian(px)
                .map_err(|source| StereoError::Undistortion { side, source })?;
            Ok::<_, StereoError>(View {
                p,
                pixel,
                cov: jac * cov * jac.transpose(),
            })
        };
        let views = [
            view(Side::Left, &self.left, p_left, x_left, cov_left)?,
            view(Side::Right, &self.right, p_right, x_right, cov_right)?,
        ];
        Ok(triangulate_linear(&views)?)
    }
}
