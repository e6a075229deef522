//! Linear least-squares triangulation from two or more views, with first-order covariance
//! propagation (the paper's eqs. 1–6).
//!
//! Each view is a 3×4 projection matrix `P` (rows `p1`, `p2`, `p3`) mapping a point `[X; 1]` of
//! some frame `F` to homogeneous ideal (undistorted) pixels, `s·[u; v; 1] = P·[X; 1]`. The
//! result is expressed in `F`: for a stereo rig with `P_L = K_L[I|0]`, the left-camera frame.
//!
//! `P` must be scaled so that `w = p3·[X; 1] > 0` for points in front of its camera (true for
//! `P = K[R|t]` with `K[2][2] = 1`, where `w` is the depth in metres).
//!
//! Nothing here allocates: the normal equations are accumulated directly into fixed-size
//! matrices, whatever the number of views.

use nalgebra::{Matrix2, Matrix3, Matrix3x2, Matrix3x4, RowVector3, Vector2, Vector3};
use thiserror::Error;

/// Largest condition number of the normal matrix `AᵀA` accepted by [`triangulate_linear`].
/// `AᵀA` squares the condition of `A`; at 1e10 about six significant digits are left in `X`.
pub const MAX_CONDITION: f64 = 1e10;

/// Errors of [`triangulate_linear`]. Each message names the offending view (0-based index
/// into the slice) or value.
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum TriangulationError {
    /// Fewer than two views were given.
    #[error("triangulation needs at least 2 views, got {count}")]
    TooFewViews {
        /// Number of views given.
        count: usize,
    },
    /// A view's projection matrix has a non-finite entry.
    #[error("view {view}: projection matrix has a non-finite entry")]
    NonFiniteProjection {
        /// Index of the view.
        view: usize,
    },
    /// A view's pixel is not finite.
    #[error("view {view}: pixel ({u}, {v}) px is not finite")]
    NonFinitePixel {
        /// Index of the view.
        view: usize,
        /// Horizontal coordinate (px).
        u: f64,
        /// Vertical coordinate (px).
        v: f64,
    },
    /// A view's pixel covariance is not a finite, symmetric, positive-definite matrix.
    #[error(
        "view {view}: pixel covariance [[{c00}, {c01}], [{c10}, {c11}]] px² is not finite, \
         symmetric and positive definite"
    )]
    InvalidCovariance {
        /// Index of the view.
        view: usize,
        /// Entry (0, 0) (px²).
        c00: f64,
        /// Entry (0, 1) (px²).
        c01: f64,
        /// Entry (1, 0) (px²).
        c10: f64,
        /// Entry (1, 1) (px²).
        c11: f64,
    },
    /// The normal matrix `AᵀA` is (nearly) singular: the rays are parallel, or the camera
    /// centres coincide.
    #[error(
        "normal matrix AᵀA is ill-conditioned (condition estimate {condition:e} > {MAX_CONDITION:e}): \
         rays are (nearly) parallel or camera centres coincide"
    )]
    IllConditioned {
        /// Ratio of the largest to the smallest eigenvalue of `AᵀA` (estimated in the 1-norm,
        /// see `condition_estimate`); infinite if it is singular.
        condition: f64,
    },
    /// The point is not in front of a camera: `w = p3·[X; 1] ≤ 0` for that view.
    #[error("triangulated point is behind camera of view {view} (w = {w})")]
    BehindCamera {
        /// Index of the view.
        view: usize,
        /// Its projective depth `w`.
        w: f64,
    },
    /// The solution or its covariance overflowed.
    #[error("triangulation produced a non-finite result")]
    NonFiniteResult,
}

/// One view of a point: the camera's projection matrix and the (ideal, undistorted) pixel.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct View {
    /// 3×4 projection matrix `P = K[R|t]` mapping homogeneous points of the common frame to
    /// homogeneous pixels.
    pub p: Matrix3x4<f64>,
    /// Measured pixel `(u, v)` (px), distortion already removed.
    pub pixel: Vector2<f64>,
    /// Covariance of the pixel (px²), symmetric positive definite.
    pub cov: Matrix2<f64>,
}

/// A triangulated point with its first-order covariance.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TriangulatedPoint {
    /// The point (m), in the frame of the views' projection matrices (the left-camera frame for
    /// a [`crate::stereo::StereoRig`]).
    pub p: Vector3<f64>,
    /// Covariance of `p` (m²), same frame, propagated to first order from the pixel covariances.
    pub cov: Matrix3<f64>,
    /// Root mean square of the algebraic residuals `r = (u·p3 − p1)·[X; 1]` over all rows
    /// (px·m for `P = K[R|t]`). Dividing a row's residual by its view's `w` gives that view's
    /// reprojection error in px.
    pub algebraic_residual_rms: f64,
}

/// Linear least-squares triangulation of one point from two or more views (the paper's
/// eqs. 1–6), with its covariance propagated to first order from the pixel covariances.
///
/// Each view contributes two rows, `(u·p3 − p1)·[X; 1] = 0` and `(v·p3 − p2)·[X; 1] = 0`,
/// stacked as `A·X = B` and solved as `X = (AᵀA)⁻¹AᵀB`; `AᵀA` and `AᵀB` are accumulated
/// directly.
///
/// Covariance: with `r = A·X − B`, a row depends on its pixel coordinate `c` through both
/// `a_row` (`∂a_row/∂c = p3[0..3]`) and `r_row` (`∂r_row/∂c = w = p3·[X; 1]`). Differentiating
/// the normal equations `Aᵀr = 0` gives
/// `dX = −(AᵀA)⁻¹ Σ_rows (a_row·w + p3[0..3]·r_row) dc_row`, so each view has a 3×2 block `G_v`
/// and `Σ_X = Σ_v G_v Σ_v G_vᵀ`.
///
/// # Errors
/// [`TriangulationError::TooFewViews`], [`TriangulationError::NonFiniteProjection`],
/// [`TriangulationError::NonFinitePixel`], [`TriangulationError::InvalidCovariance`] on bad
/// input; [`TriangulationError::IllConditioned`] if `AᵀA` has a condition estimate above
/// [`MAX_CONDITION`]; [`TriangulationError::BehindCamera`] if `w ≤ 0` for a view;
/// [`TriangulationError::NonFiniteResult`] on overflow.
pub fn triangulate_linear(views: &[View]) -> Result<TriangulatedPoint, TriangulationError> {
    if views.len() < 2 {
        return Err(TriangulationError::TooFewViews { count: views.len() });
    }

    // Normal equations of eqs. 1–6: AᵀA·X = AᵀB.
    let mut ata = Matrix3::<f64>::zeros();
    let mut atb = Vector3::<f64>::zeros();
    for (index, view) in views.iter().enumerate() {
        validate(index, view)?;
        for (a_row, b_row) in rows(view) {
            ata += a_row.transpose() * a_row;
            atb += a_row.transpose() * b_row;
        }
    }
    if !(ata.iter().all(|e| e.is_finite()) && atb.iter().all(|e| e.is_finite())) {
        return Err(TriangulationError::NonFiniteResult);
    }

    let ata_inv =
        ata.cholesky()
            .map(|c| c.inverse())
            .ok_or(TriangulationError::IllConditioned {
                condition: f64::INFINITY,
            })?;
    let condition = condition_estimate(&ata, &ata_inv);
    if condition.is_nan() || condition > MAX_CONDITION {
        return Err(TriangulationError::IllConditioned { condition });
    }
    let p = ata_inv * atb;
    if !p.iter().all(|e| e.is_finite()) {
        return Err(TriangulationError::NonFiniteResult);
    }
    let p_h = p.push(1.0);

    // First-order propagation: Σ_X = (AᵀA)⁻¹ (Σ_v H_v Σ_v H_vᵀ) (AᵀA)⁻¹ with G_v = −(AᵀA)⁻¹ H_v.
    let mut middle = Matrix3::<f64>::zeros();
    let mut residual_sq_sum = 0.0;
    for (index, view) in views.iter().enumerate() {
        let w = view.p.row(2).dot(&p_h.transpose());
        if w.is_nan() || w <= 0.0 {
            return Err(TriangulationError::BehindCamera { view: index, w });
        }
        let p3 = view.p.fixed_view::<1, 3>(2, 0).into_owned();
        let mut h = Matrix3x2::<f64>::zeros();
        for (column, (a_row, b_row)) in rows(view).into_iter().enumerate() {
            let r = a_row.dot(&p.transpose()) - b_row;
            residual_sq_sum += r * r;
            h.set_column(column, &(a_row * w + p3 * r).transpose());
        }
        middle += h * view.cov * h.transpose();
    }
    let cov = ata_inv * middle * ata_inv;
    let cov = 0.5 * (cov + cov.transpose());
    let algebraic_residual_rms = (residual_sq_sum / (2.0 * views.len() as f64)).sqrt();
    if !(cov.iter().all(|e| e.is_finite()) && algebraic_residual_rms.is_finite()) {
        return Err(TriangulationError::NonFiniteResult);
    }
    Ok(TriangulatedPoint {
        p,
        cov,
        algebraic_residual_rms,
    })
}

/// The two rows `(a_row, b_row)` of a view, `a_row·X = b_row`, from
/// `(c·p3 − p_k)·[X; 1] = 0` for `(c, k) = (u, 1), (v, 2)`.
fn rows(view: &View) -> [(RowVector3<f64>, f64); 2] {
    let p3 = view.p.row(2);
    let row = |c: f64, k: usize| {
        let full = p3 * c - view.p.row(k);
        (full.fixed_columns::<3>(0).into_owned(), -full[3])
    };
    [row(view.pixel.x, 0), row(view.pixel.y, 1)]
}

fn validate(index: usize, view: &View) -> Result<(), TriangulationError> {
    if !view.p.iter().all(|e| e.is_finite()) {
        return Err(TriangulationError::NonFiniteProjection { view: index });
    }
    let (u, v) = (view.pixel.x, view.pixel.y);
    if !(u.is_finite() && v.is_finite()) {
        return Err(TriangulationError::NonFinitePixel { view: index, u, v });
    }
    let c = &view.cov;
    let (c00, c01, c10, c11) = (c[(0, 0)], c[(0, 1)], c[(1, 0)], c[(1, 1)]);
    let finite = c.iter().all(|e| e.is_finite());
    let symmetric = (c01 - c10).abs() <= 1e-9 * (c00.abs() + c11.abs());
    let positive_definite = c00 > 0.0 && c00 * c11 - c01 * c10 > 0.0;
    if !(finite && symmetric && positive_definite) {
        return Err(TriangulationError::InvalidCovariance {
            view: index,
            c00,
            c01,
            c10,
            c11,
        });
    }
    Ok(())
}

/// Condition number of `m` in the 1-norm, `‖m‖₁·‖m⁻¹‖₁`. For a 3×3 matrix it is within a
/// factor of 3 of the 2-norm condition (for the symmetric positive definite `m`, the ratio of its
/// extreme eigenvalues), and it costs nothing once the inverse is known.
fn condition_estimate(m: &Matrix3<f64>, inverse: &Matrix3<f64>) -> f64 {
    let norm1 = |a: &Matrix3<f64>| {
        a.column_iter()
            .map(|c| c.iter().map(|v| v.abs()).sum::<f64>())
            .fold(0.0, f64::max)
    };
    norm1(m) * norm1(inverse)
}
