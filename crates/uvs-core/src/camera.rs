//! Pinhole camera with OpenCV's radial-tangential ("plumb bob") lens distortion.
//!
//! Frames and units:
//! - `p_cam` is a point in the camera frame, in metres: x right, y down, z forward along the
//!   optical axis (OpenCV's convention).
//! - Normalised coordinates are `x = X/Z`, `y = Y/Z` (dimensionless); the distortion model maps
//!   ideal normalised coordinates to distorted ones.
//! - Pixels are `(u, v)` in px, `u` to the right and `v` down; the image covers `[0, W) × [0, H)`,
//!   so its geometric centre is `(W/2, H/2)`.
//!
//! Everything here works on fixed-size nalgebra types and allocates nothing.

use nalgebra::{Matrix2, Matrix2x3, Matrix3, Vector2, Vector3};
use thiserror::Error;

/// Smallest depth (m, along the optical axis) a point must have to be projected.
pub const MIN_DEPTH_M: f64 = 1e-9;

/// Convergence tolerance of [`PinholeCamera::undistort_pixel`]: the residual of the distortion
/// equation, in normalised (dimensionless) coordinates, scaled by `max(1, |x_d|)`.
pub const UNDISTORT_TOLERANCE: f64 = 1e-12;

/// Newton iterations allowed in [`PinholeCamera::undistort_pixel`] before it reports failure.
pub const UNDISTORT_MAX_ITERATIONS: usize = 50;

/// Errors of the camera model. Each message names the offending value.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum CameraError {
    /// A focal length is not positive and finite.
    #[error("focal lengths must be positive and finite, got fx = {fx} px, fy = {fy} px")]
    InvalidFocalLength {
        /// Horizontal focal length (px).
        fx: f64,
        /// Vertical focal length (px).
        fy: f64,
    },
    /// The principal point is not finite.
    #[error("principal point must be finite, got cx = {cx} px, cy = {cy} px")]
    InvalidPrincipalPoint {
        /// Horizontal principal point (px).
        cx: f64,
        /// Vertical principal point (px).
        cy: f64,
    },
    /// The image has a zero dimension.
    #[error("image size must be nonzero, got {width} × {height} px")]
    InvalidImageSize {
        /// Image width (px).
        width: u32,
        /// Image height (px).
        height: u32,
    },
    /// The horizontal field of view is not in (0, π).
    #[error("horizontal field of view must be in (0, π) rad, got {hfov_rad} rad")]
    InvalidFieldOfView {
        /// The rejected field of view (rad).
        hfov_rad: f64,
    },
    /// A distortion coefficient is not finite.
    #[error("distortion coefficient {name} must be finite, got {value}")]
    InvalidDistortion {
        /// The coefficient's name (`k1`, `k2`, `p1`, `p2` or `k3`).
        name: &'static str,
        /// Its rejected value.
        value: f64,
    },
    /// A pixel to undistort is not finite.
    #[error("pixel must be finite, got ({u}, {v}) px")]
    NonFinitePixel {
        /// Horizontal coordinate (px).
        u: f64,
        /// Vertical coordinate (px).
        v: f64,
    },
    /// Newton iteration on the distortion model did not converge (the pixel lies where the
    /// distortion polynomial folds over, or far outside the calibrated image).
    #[error(
        "undistortion of pixel ({u}, {v}) px did not converge: residual {residual:e} (normalised) \
         after {iterations} iterations"
    )]
    UndistortionNotConverged {
        /// Horizontal coordinate of the measured pixel (px).
        u: f64,
        /// Vertical coordinate of the measured pixel (px).
        v: f64,
        /// Iterations performed.
        iterations: usize,
        /// Residual of the distortion equation when it stopped (normalised coordinates).
        residual: f64,
    },
}

/// OpenCV's radial-tangential ("plumb bob") distortion, in OpenCV's coefficient order
/// `(k1, k2, p1, p2, k3)`, applied to ideal normalised coordinates `(x, y) = (X/Z, Y/Z)`:
///
/// ```text
/// r² = x² + y²,  radial = 1 + k1 r² + k2 r⁴ + k3 r⁶
/// x_d = x·radial + 2 p1 x y + p2 (r² + 2x²)
/// y_d = y·radial + p1 (r² + 2y²) + 2 p2 x y
/// ```
///
/// All coefficients are dimensionless. Validated by [`PinholeCamera::with_distortion`].
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Distortion {
    /// Radial coefficient of r².
    pub k1: f64,
    /// Radial coefficient of r⁴.
    pub k2: f64,
    /// First tangential coefficient.
    pub p1: f64,
    /// Second tangential coefficient.
    pub p2: f64,
    /// Radial coefficient of r⁶.
    pub k3: f64,
}

impl Distortion {
    /// Distorted normalised coordinates of the ideal normalised coordinates `xy_n`.
    pub fn apply(&self, xy_n: &Vector2<f64>) -> Vector2<f64> {
        self.apply_with_jacobian(xy_n).0
    }

    /// Distorted normalised coordinates of `xy_n` and the 2×2 Jacobian d distorted / d ideal.
    pub fn apply_with_jacobian(&self, xy_n: &Vector2<f64>) -> (Vector2<f64>, Matrix2<f64>) {
        let (x, y) = (xy_n.x, xy_n.y);
        let (k1, k2, k3, p1, p2) = (self.k1, self.k2, self.k3, self.p1, self.p2);
        let r2 = x * x + y * y;
        let radial = 1.0 + r2 * (k1 + r2 * (k2 + r2 * k3));
        // d radial / d r², so that d radial / dx = 2x·d_radial.
        let d_radial = k1 + r2 * (2.0 * k2 + 3.0 * k3 * r2);
        let xd = x * radial + 2.0 * p1 * x * y + p2 * (r2 + 2.0 * x * x);
        let yd = y * radial + p1 * (r2 + 2.0 * y * y) + 2.0 * p2 * x * y;
        let off_diagonal = 2.0 * x * y * d_radial + 2.0 * p1 * x + 2.0 * p2 * y;
        let jac = Matrix2::new(
            radial + 2.0 * x * x * d_radial + 2.0 * p1 * y + 6.0 * p2 * x,
            off_diagonal,
            off_diagonal,
            radial + 2.0 * y * y * d_radial + 6.0 * p1 * y + 2.0 * p2 * x,
        );
        (Vector2::new(xd, yd), jac)
    }

    fn validate(&self) -> Result<(), CameraError> {
        let coefficients = [
            ("k1", self.k1),
            ("k2", self.k2),
            ("p1", self.p1),
            ("p2", self.p2),
            ("k3", self.k3),
        ];
        for (name, value) in coefficients {
            if !value.is_finite() {
                return Err(CameraError::InvalidDistortion { name, value });
            }
        }
        Ok(())
    }
}

/// A pinhole camera: intrinsics `K` (no skew), image size and optional lens distortion.
///
/// Immutable once built; every constructor validates its input.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PinholeCamera {
    fx: f64,
    fy: f64,
    cx: f64,
    cy: f64,
    width: u32,
    height: u32,
    distortion: Option<Distortion>,
}

impl PinholeCamera {
    /// A distortion-free camera with focal lengths `fx`, `fy` (px), principal point `cx`, `cy`
    /// (px) and an image of `width` × `height` px.
    ///
    /// # Errors
    /// [`CameraError::InvalidFocalLength`] unless both focal lengths are positive and finite,
    /// [`CameraError::InvalidPrincipalPoint`] unless the principal point is finite,
    /// [`CameraError::InvalidImageSize`] if a dimension is zero.
    pub fn new(
        fx: f64,
        fy: f64,
        cx: f64,
        cy: f64,
        width: u32,
        height: u32,
    ) -> Result<Self, CameraError> {
        if !(fx.is_finite() && fy.is_finite() && fx > 0.0 && fy > 0.0) {
            return Err(CameraError::InvalidFocalLength { fx, fy });
        }
        if !(cx.is_finite() && cy.is_finite()) {
            return Err(CameraError::InvalidPrincipalPoint { cx, cy });
        }
        if width == 0 || height == 0 {
            return Err(CameraError::InvalidImageSize { width, height });
        }
        Ok(Self {
            fx,
            fy,
            cx,
            cy,
            width,
            height,
            distortion: None,
        })
    }

    /// A distortion-free camera with square pixels from its horizontal field of view:
    /// `fx = fy = (W/2) / tan(HFOV/2)` and the principal point at the image centre `(W/2, H/2)`.
    /// 640 px at 60° gives 554.26 px.
    ///
    /// # Errors
    /// [`CameraError::InvalidFieldOfView`] unless `0 < hfov_rad < π`,
    /// [`CameraError::InvalidImageSize`] if a dimension is zero.
    pub fn from_hfov(width: u32, height: u32, hfov_rad: f64) -> Result<Self, CameraError> {
        if !(hfov_rad > 0.0 && hfov_rad < std::f64::consts::PI) {
            return Err(CameraError::InvalidFieldOfView { hfov_rad });
        }
        let half_width_px = 0.5 * f64::from(width);
        let f_px = half_width_px / (0.5 * hfov_rad).tan();
        Self::new(
            f_px,
            f_px,
            half_width_px,
            0.5 * f64::from(height),
            width,
            height,
        )
    }

    /// The same camera with lens distortion `distortion`.
    ///
    /// # Errors
    /// [`CameraError::InvalidDistortion`] naming the first non-finite coefficient.
    pub fn with_distortion(self, distortion: Distortion) -> Result<Self, CameraError> {
        distortion.validate()?;
        Ok(Self {
            distortion: Some(distortion),
            ..self
        })
    }

    /// The same camera without lens distortion (the ideal camera of undistorted pixels).
    pub fn without_distortion(self) -> Self {
        Self {
            distortion: None,
            ..self
        }
    }

    /// Horizontal focal length (px).
    pub fn fx(&self) -> f64 {
        self.fx
    }

    /// Vertical focal length (px).
    pub fn fy(&self) -> f64 {
        self.fy
    }

    /// Horizontal principal point (px).
    pub fn cx(&self) -> f64 {
        self.cx
    }

    /// Vertical principal point (px).
    pub fn cy(&self) -> f64 {
        self.cy
    }

    /// Image width (px).
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Image height (px).
    pub fn height(&self) -> u32 {
        self.height
    }

    /// The lens distortion, if any.
    pub fn distortion(&self) -> Option<&Distortion> {
        self.distortion.as_ref()
    }

    /// The intrinsic matrix `K = [fx 0 cx; 0 fy cy; 0 0 1]` (px), mapping ideal normalised
    /// coordinates to ideal pixels.
    pub fn k(&self) -> Matrix3<f64> {
        Matrix3::new(
            self.fx, 0.0, self.cx, //
            0.0, self.fy, self.cy, //
            0.0, 0.0, 1.0,
        )
    }

    /// The measured (distorted, if the camera has distortion) pixel of `p_cam` (m, camera frame).
    ///
    /// `None` if the point is not in front of the camera (`z ≤ MIN_DEPTH_M`) or a coordinate or
    /// the result is not finite. The pixel may lie outside the image; see [`Self::contains`].
    pub fn project(&self, p_cam: &Vector3<f64>) -> Option<Vector2<f64>> {
        let xy_n = normalise(p_cam)?;
        let xy_d = match &self.distortion {
            Some(d) => d.apply(&xy_n),
            None => xy_n,
        };
        finite2(self.normalised_to_pixel(&xy_d))
    }

    /// The pixel of [`Self::project`] and its 2×3 Jacobian d pixel / d `p_cam` (px/m), including
    /// the distortion.
    pub fn project_with_jacobian(
        &self,
        p_cam: &Vector3<f64>,
    ) -> Option<(Vector2<f64>, Matrix2x3<f64>)> {
        let xy_n = normalise(p_cam)?;
        let inv_z = 1.0 / p_cam.z;
        // d (x, y) / d p_cam for x = X/Z, y = Y/Z.
        let d_normalised = Matrix2x3::new(inv_z, 0.0, -xy_n.x * inv_z, 0.0, inv_z, -xy_n.y * inv_z);
        let (xy_d, d_distorted) = match &self.distortion {
            Some(d) => {
                let (xy_d, jac) = d.apply_with_jacobian(&xy_n);
                (xy_d, jac * d_normalised)
            }
            None => (xy_n, d_normalised),
        };
        let px = finite2(self.normalised_to_pixel(&xy_d))?;
        let jac = Matrix2::new(self.fx, 0.0, 0.0, self.fy) * d_distorted;
        jac.iter().all(|e| e.is_finite()).then_some((px, jac))
    }

    /// Whether `px` lies inside the image, `[0, W) × [0, H)` (false for NaN).
    pub fn contains(&self, px: &Vector2<f64>) -> bool {
        (0.0..f64::from(self.width)).contains(&px.x)
            && (0.0..f64::from(self.height)).contains(&px.y)
    }

    /// The ideal (distortion-free) pixel, with the same `K`, of the measured pixel `px`.
    /// The identity without distortion.
    ///
    /// Inverts the distortion by Newton iteration on the normalised coordinates using the
    /// distortion Jacobian (with step halving when a step does not reduce the residual), to
    /// [`UNDISTORT_TOLERANCE`].
    ///
    /// # Errors
    /// [`CameraError::NonFinitePixel`] for a non-finite pixel,
    /// [`CameraError::UndistortionNotConverged`] if the iteration does not converge.
    pub fn undistort_pixel(&self, px: &Vector2<f64>) -> Result<Vector2<f64>, CameraError> {
        self.undistort_pixel_with_jacobian(px)
            .map(|(ideal, _)| ideal)
    }

    /// [`Self::undistort_pixel`] together with the 2×2 Jacobian d ideal pixel / d measured pixel
    /// (the inverse of the distortion Jacobian, in pixel units), to push a pixel covariance
    /// through the undistortion: `Σ_ideal = J Σ_measured Jᵀ`. The identity without distortion.
    ///
    /// # Errors
    /// As [`Self::undistort_pixel`].
    pub fn undistort_pixel_with_jacobian(
        &self,
        px: &Vector2<f64>,
    ) -> Result<(Vector2<f64>, Matrix2<f64>), CameraError> {
        let (u, v) = (px.x, px.y);
        if !(u.is_finite() && v.is_finite()) {
            return Err(CameraError::NonFinitePixel { u, v });
        }
        let Some(distortion) = &self.distortion else {
            return Ok((*px, Matrix2::identity()));
        };
        let target = Vector2::new((u - self.cx) / self.fx, (v - self.cy) / self.fy);
        let tolerance = UNDISTORT_TOLERANCE * target.norm().max(1.0);
        let not_converged = |iterations, residual| CameraError::UndistortionNotConverged {
            u,
            v,
            iterations,
            residual,
        };

        let mut xy_n = target;
        let mut iteration = 0;
        loop {
            let (xy_d, jac) = distortion.apply_with_jacobian(&xy_n);
            let residual = xy_d - target;
            let residual_norm = residual.norm();
            let fail = || not_converged(iteration, residual_norm);
            if !residual_norm.is_finite() {
                return Err(fail());
            }
            let jac_inv = jac.try_inverse().ok_or_else(fail)?;
            if residual_norm <= tolerance {
                let ideal = finite2(self.normalised_to_pixel(&xy_n)).ok_or_else(fail)?;
                // d ideal px / d measured px = F · J_d⁻¹ · F⁻¹ with F = diag(fx, fy).
                let f = Matrix2::new(self.fx, 0.0, 0.0, self.fy);
                let f_inv = Matrix2::new(1.0 / self.fx, 0.0, 0.0, 1.0 / self.fy);
                return Ok((ideal, f * jac_inv * f_inv));
            }
            if iteration == UNDISTORT_MAX_ITERATIONS {
                return Err(fail());
            }
            // Newton step, halved (at most 30 times) until the residual decreases.
            let step = jac_inv * residual;
            xy_n = (0..30)
                .map(|halvings| xy_n - step * 0.5_f64.powi(halvings))
                .find(|candidate| (distortion.apply(candidate) - target).norm() < residual_norm)
                .ok_or_else(fail)?;
            iteration += 1;
        }
    }

    fn normalised_to_pixel(&self, xy: &Vector2<f64>) -> Vector2<f64> {
        Vector2::new(self.fx * xy.x + self.cx, self.fy * xy.y + self.cy)
    }
}

/// Normalised coordinates `(X/Z, Y/Z)` of a finite point in front of the camera.
fn normalise(p_cam: &Vector3<f64>) -> Option<Vector2<f64>> {
    if !(p_cam.iter().all(|c| c.is_finite()) && p_cam.z > MIN_DEPTH_M) {
        return None;
    }
    finite2(Vector2::new(p_cam.x / p_cam.z, p_cam.y / p_cam.z))
}

fn finite2(v: Vector2<f64>) -> Option<Vector2<f64>> {
    (v.x.is_finite() && v.y.is_finite()).then_some(v)
}
