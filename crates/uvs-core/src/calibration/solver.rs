//! Estimation of `base_T_cam`: the paper's SVD registration (eqs. 9–12) as the starting point,
//! then maximum likelihood in pixel space, with its uncertainty.
//!
//! # SVD step (eqs. 9–12)
//!
//! The triangulated corners `a_i = p_cam` are registered on the FK-predicted corners
//! `b_i = base_T_flange · p_flange` by [`crate::registration::rigid_transform`]:
//! `b_i ≈ R·a_i + t` (eq. 9), cross-covariance (eq. 10), rotation from its SVD (eq. 11, in the
//! corrected convention documented there), `t = b̄ − R·ā` (eq. 12). This is closed-form and needs
//! no initial guess, but it weighs every triangulated point equally although stereo depth is
//! several times noisier than the lateral coordinates (σZ ≈ Z²σd/(f·b)), so it is not efficient.
//! Its covariance is the first-order "sandwich" `A⁻¹ B A⁻¹` with `A = Σ GᵢᵀGᵢ`,
//! `B = Σ Gᵢᵀ Σᵢ Gᵢ`, `Gᵢ = [I, −[aᵢ]ₓ]`, `Σᵢ` the triangulation covariance: the honest
//! covariance of an unweighted least-squares fit to heteroscedastic points.
//!
//! # Maximum-likelihood step
//!
//! Pixel noise is what is actually Gaussian and independent, so the likelihood is maximised
//! in pixels: minimise over `base_T_cam` (and optionally the marker offset `δ` in the flange
//! frame) `Σ ρ(‖zᵢ − π(base_T_cam⁻¹ · base_T_flange · (pᵢ + δ))‖)`, with `π` the stereo
//! projection into both images ([`StereoRig::project_with_jacobian`], distortion included), `zᵢ`
//! the measured pixels (4 per corner), and `ρ` Huber's loss on each corner's 4-vector residual
//! (threshold in px), minimised by iteratively reweighted Levenberg–Marquardt. The paper has no
//! equation for this step; it is the standard bundle-adjustment formulation.
//!
//! Parametrisation: `base_T_cam ← base_T_cam · (exp(ω), v)`, i.e. `R ← R·exp([ω]ₓ)`,
//! `t ← t + R·v`, with `(v, ω)` in the camera frame; the tangent vector of the covariance is
//! `(v [m], ω [rad], δ [m])` in that order (9 entries; the offset block is zero when the offset
//! is not estimated). Then `p_cam = exp(−ω)(p_cam − v)`, so `∂p_cam/∂v = −I`,
//! `∂p_cam/∂ω = [p_cam]ₓ` and `∂p_cam/∂δ = Rᵀ·R_flange`.
//!
//! Uncertainty: `Σ = σ² (JᵀWJ)⁻¹` at the optimum (W the final Huber weights), with
//! `σ = max(pixel_sigma_px, robust σ̂)` so that noise larger than configured widens, never
//! narrows, the reported uncertainty. `σ̂` is the median of the corners' squared residual norms
//! divided by the median of χ²₄ (robust to outliers).
//!
//! Nothing here allocates: data are visited through borrowed slices, the normal equations are
//! accumulated into fixed-size 9×9 matrices, and the scratch buffers are sized by the caller.

use nalgebra::{
    Isometry3, Matrix3, Matrix3x6, Matrix6, SMatrix, SVector, Translation3, UnitQuaternion,
    Vector3, Vector4,
};

use super::CalibrationError;
use super::marker::{CornerObservation, MarkerModel};
use super::pairs::{CalibrationPair, Conditioning};
use crate::registration::{RegistrationError, rigid_transform};
use crate::so3;
use crate::stereo::StereoRig;

/// 9×9 covariance of the tangent `(v [m], ω [rad], δ [m])`; see the module docs.
pub type Covariance9 = SMatrix<f64, 9, 9>;
type Vector9 = SVector<f64, 9>;
type Matrix4x9 = SMatrix<f64, 4, 9>;

/// Median of the χ² distribution with 4 degrees of freedom (`e^{−x/2}(1 + x/2) = 1/2`).
const CHI2_4_MEDIAN: f64 = 3.356_694_4;

/// Settings of the estimation; defaults in [`Default`], checked by [`SolverConfig::validate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SolverConfig {
    /// Standard deviation of a measured pixel coordinate (px), both cameras. Default 0.3 px
    /// (ArUco corners with sub-pixel refinement).
    pub pixel_sigma_px: f64,
    /// Huber threshold on a corner's 4-vector reprojection residual (px): residuals below it
    /// count quadratically, above it linearly. Default 1.0 px (≈ the 99 % point of an inlier's
    /// residual at 0.3 px).
    pub huber_threshold_px: f64,
    /// Most Levenberg–Marquardt iterations. Default 30.
    pub max_iterations: usize,
    /// Whether to estimate the marker's translation offset in the flange frame jointly. Default
    /// true. It is only estimated when the flange orientations vary enough
    /// ([`Self::min_offset_rotation_spread_rad`]); otherwise it is unobservable and held at zero.
    pub estimate_offset: bool,
    /// Smallest [`Conditioning::rotation_spread_rad`] for the offset to be estimated.
    /// Default 0.05 rad (≈ 3°).
    pub min_offset_rotation_spread_rad: f64,
}

impl Default for SolverConfig {
    fn default() -> Self {
        Self {
            pixel_sigma_px: 0.3,
            huber_threshold_px: 1.0,
            max_iterations: 30,
            estimate_offset: true,
            min_offset_rotation_spread_rad: 0.05,
        }
    }
}

impl SolverConfig {
    /// Checks every field; the error names the first bad one.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`].
    pub fn validate(&self) -> Result<(), CalibrationError> {
        super::check_positive("solver.pixel_sigma_px", self.pixel_sigma_px)?;
        super::check_positive("solver.huber_threshold_px", self.huber_threshold_px)?;
        super::check_count(
            "solver.max_iterations",
            self.max_iterations,
            1,
            "at least 1",
        )?;
        super::check_positive(
            "solver.min_offset_rotation_spread_rad",
            self.min_offset_rotation_spread_rad,
        )
    }
}

/// Which estimator produced an estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Method {
    /// The paper's SVD registration of triangulated points (eqs. 9–12) only.
    Svd,
    /// SVD, then maximum likelihood in pixel space (the default).
    MaximumLikelihood,
}

/// How an estimation ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FitStatus {
    /// Maximum likelihood converged (step below 1e-10, or no further decrease possible).
    Converged,
    /// The iteration limit was reached first; the estimate is the last iterate.
    MaxIterations,
    /// Closed-form SVD estimate ([`Method::Svd`]).
    ClosedForm,
    /// Fewer than three usable points: no estimate.
    TooFewPoints {
        /// Number of usable points.
        usable: usize,
    },
    /// The points are collinear or coincident (or the pairs do not correspond): no estimate.
    Degenerate,
    /// A numerical failure (e.g. every point projected behind a camera): no estimate.
    NumericalFailure,
}

/// Whether and how the marker offset was estimated.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum OffsetStatus {
    /// Not requested, or not applicable (points given in base).
    NotEstimated,
    /// Estimated jointly with `base_T_cam`.
    Estimated,
    /// Requested, but the flange orientations do not vary enough: held at zero.
    Unobservable {
        /// The orientation spread of the pairs (rad), see [`Conditioning::rotation_spread_rad`].
        rotation_spread_rad: f64,
    },
}

/// An estimate of `base_T_cam` with its uncertainty and fit statistics.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationEstimate {
    /// Maps a point of the left-camera frame to the base frame: `p_base = base_T_cam * p_cam`.
    pub base_T_cam: Isometry3<f64>,
    /// The estimator.
    pub method: Method,
    /// How the fit ended ([`FitStatus::Converged`], [`FitStatus::MaxIterations`] or
    /// [`FitStatus::ClosedForm`]).
    pub status: FitStatus,
    /// Estimated translation offset of the marker points (m, flange frame): the marker is at
    /// `points_flange + offset_flange`. Zero unless [`OffsetStatus::Estimated`].
    pub offset_flange: Vector3<f64>,
    /// Whether the offset was estimated.
    pub offset_status: OffsetStatus,
    /// 1-σ rotation uncertainty (deg) about the base axes.
    pub rotation_std_deg: Vector3<f64>,
    /// 1-σ uncertainty (mm) of the camera position (`base_T_cam`'s translation) along the base
    /// axes. Points in the working volume are usually mapped better than this, since the
    /// rotation and translation errors are correlated; see [`Self::point_covariance_base`].
    pub translation_std_mm: Vector3<f64>,
    /// 1-σ uncertainty (mm) of the offset along the flange axes (zero when not estimated).
    pub offset_std_mm: Vector3<f64>,
    /// Covariance of the tangent `(v [m], ω [rad], δ [m])` (see the module docs).
    pub covariance: Covariance9,
    /// RMS reprojection residual per pixel coordinate (px), over all corners in both images
    /// (comparable with the pixel σ; OpenCV's per-point figure is √2 times it).
    pub rms_reprojection_px: f64,
    /// Robust estimate of the pixel noise (px) from the median residual (see the module docs).
    pub robust_sigma_px: f64,
    /// Fraction of corners whose residual is below the Huber threshold.
    pub inlier_fraction: f64,
    /// The σ (px) the covariance was scaled with: `max(pixel_sigma_px, robust_sigma_px)`.
    pub sigma_used_px: f64,
    /// Number of pairs (or points) the estimate used.
    pub pairs_used: usize,
    /// Number of corners (points) the estimate used.
    pub corners_used: usize,
    /// Levenberg–Marquardt iterations (0 for [`Method::Svd`]).
    pub iterations: usize,
    /// Conditioning of the pairs used.
    pub conditioning: Conditioning,
    /// The SVD estimate the refinement started from (equal to `base_T_cam` for
    /// [`Method::Svd`]).
    pub svd_base_T_cam: Isometry3<f64>,
}

impl CalibrationEstimate {
    /// Covariance (m², base frame) of `base_T_cam * p_cam` for a point `p_cam` known exactly in
    /// the camera frame: `J Σ Jᵀ` with `J = R·[I, −[p_cam]ₓ]`.
    pub fn point_covariance_base(&self, p_cam: &Vector3<f64>) -> Matrix3<f64> {
        let r = self.base_T_cam.rotation.to_rotation_matrix().into_inner();
        let mut g = Matrix3x6::zeros();
        g.fixed_view_mut::<3, 3>(0, 0).copy_from(&r);
        g.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-(r * p_cam.cross_matrix())));
        let pose_cov = self.covariance.fixed_view::<6, 6>(0, 0).into_owned();
        g * pose_cov * g.transpose()
    }

    /// The pose covariance block (tangent `(v, ω)`, see the module docs).
    pub fn pose_covariance(&self) -> Matrix6<f64> {
        self.covariance.fixed_view::<6, 6>(0, 0).into_owned()
    }

    /// Predicted RMS error (m) with which the estimate maps the points of `region` seen by the
    /// cameras: `√E‖δp‖²` over the estimate's uncertainty and over points uniformly distributed
    /// in the box. What the first-order covariance says the workspace error is, so an estimate
    /// can be judged before it is used; it leaves out errors the model does not have (the
    /// kinematics', the camera model's).
    ///
    /// Closed form: a point `c + d` (`c` the box centre) moves by `δp(c) + Ω × d`, with
    /// `Ω = R·ω` the rotation error in base, so
    /// `E‖δp‖² = tr Σₚ(c) + tr((tr Σ_Ω · I − Σ_Ω) · S)`, `Σₚ(c)` from
    /// [`Self::point_covariance_base`] and `S = diag(size²/12)` the box's spread.
    pub fn predicted_error_m(&self, region: &WorkspaceBox) -> f64 {
        let centre = (region.min_base + region.max_base) * 0.5;
        let size = region.max_base - region.min_base;
        let p_cam = self.base_T_cam.inverse_transform_point(&centre.into());
        let at_centre = self.point_covariance_base(&p_cam.coords).trace();
        let r = self.base_T_cam.rotation.to_rotation_matrix().into_inner();
        let omega = r * self.covariance.fixed_view::<3, 3>(3, 3) * r.transpose();
        let spread = Matrix3::from_diagonal(&size.map(|s| s * s / 12.0));
        let rotational = ((Matrix3::identity() * omega.trace() - omega) * spread).trace();
        (at_centre + rotational).max(0.0).sqrt()
    }
}

/// An axis-aligned box in the base frame: the region an estimate must map accurately
/// ([`CalibrationEstimate::predicted_error_m`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct WorkspaceBox {
    /// Lower corner (m, base).
    pub min_base: Vector3<f64>,
    /// Upper corner (m, base).
    pub max_base: Vector3<f64>,
}

impl WorkspaceBox {
    /// The box in front of a TX90-sized arm where it works with a person's target: x in
    /// [0.2, 1.0], y in [−0.6, 0.6], z in [0, 1.2] m (the simulator measures the workspace
    /// error over the same box).
    pub const TX90_FRONT: Self = Self {
        min_base: Vector3::new(0.2, -0.6, 0.0),
        max_base: Vector3::new(1.0, 0.6, 1.2),
    };

    /// The box scaled about the base origin by `factor` (for an arm of another reach).
    pub fn scaled(&self, factor: f64) -> Self {
        Self {
            min_base: self.min_base * factor,
            max_base: self.max_base * factor,
        }
    }

    /// Checks that the corners are finite and ordered.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`] naming `name`.
    pub fn validate(&self, name: &'static str) -> Result<(), CalibrationError> {
        if super::is_box(&self.min_base, &self.max_base) {
            return Ok(());
        }
        Err(CalibrationError::InvalidSetting {
            name,
            // The smallest extent: negative for corners out of order.
            value: (self.max_base - self.min_base).min(),
            requirement: "finite corners with min_base <= max_base on every axis",
        })
    }
}

/// One corner as the solver sees it.
pub(crate) struct Corner<'a> {
    pub base_T_flange: &'a Isometry3<f64>,
    /// Nominal point (m, flange frame; base frame for points given in base).
    pub p_flange: Vector3<f64>,
    /// Whether the marker offset moves this point (false for points given in base).
    pub offset_applies: bool,
    pub obs: &'a CornerObservation,
}

/// A set of corners, visited without allocation.
pub(crate) trait CornerSource {
    /// Calls `f` on every corner.
    fn visit<F: FnMut(&Corner<'_>)>(&self, f: F);
    /// Number of pairs (points, for points given in base) and of corners.
    fn counts(&self) -> (usize, usize) {
        let mut corners = 0;
        self.visit(|_| corners += 1);
        (corners, corners)
    }
}

/// Which pairs of a set take part, by capture time.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) enum TimeWindow {
    All,
    /// Pairs captured at or before the time (s).
    UpTo(f64),
    /// Pairs captured after the time (s).
    After(f64),
}

impl TimeWindow {
    fn contains(&self, t_s: f64) -> bool {
        match *self {
            Self::All => true,
            Self::UpTo(t) => t_s <= t,
            Self::After(t) => t_s > t,
        }
    }
}

/// The corners of calibration pairs with a marker model.
pub(crate) struct PairCorners<'a> {
    pub pairs: &'a [CalibrationPair],
    pub marker: &'a MarkerModel,
    pub window: TimeWindow,
}

impl CornerSource for PairCorners<'_> {
    fn visit<F: FnMut(&Corner<'_>)>(&self, mut f: F) {
        let points = self.marker.points_flange();
        for pair in self.pairs.iter().filter(|p| self.window.contains(p.t_s())) {
            for (obs, p_flange) in pair.observation().corners().iter().zip(points) {
                if let Some(obs) = obs {
                    f(&Corner {
                        base_T_flange: pair.base_T_flange(),
                        p_flange: *p_flange,
                        offset_applies: true,
                        obs,
                    });
                }
            }
        }
    }

    fn counts(&self) -> (usize, usize) {
        let mut pairs = 0;
        let mut corners = 0;
        for pair in self.pairs.iter().filter(|p| self.window.contains(p.t_s())) {
            pairs += 1;
            corners += pair.observation().corner_count();
        }
        (pairs, corners)
    }
}

/// Points given in the base frame, with their observations (batch entry point).
pub(crate) struct PointCorners<'a> {
    pub identity: Isometry3<f64>,
    pub p_base: &'a [Vector3<f64>],
    pub obs: &'a [Option<CornerObservation>],
}

impl CornerSource for PointCorners<'_> {
    fn visit<F: FnMut(&Corner<'_>)>(&self, mut f: F) {
        for (p, obs) in self.p_base.iter().zip(self.obs) {
            if let Some(obs) = obs {
                f(&Corner {
                    base_T_flange: &self.identity,
                    p_flange: *p,
                    offset_applies: false,
                    obs,
                });
            }
        }
    }
}

/// Scratch buffers of the estimation, sized once for the most corners it will see.
#[derive(Debug, Clone)]
pub(crate) struct Scratch {
    p_cam: Vec<Vector3<f64>>,
    p_base: Vec<Vector3<f64>>,
    residuals: Vec<f64>,
}

impl Scratch {
    pub fn with_capacity(corners: usize) -> Self {
        Self {
            p_cam: Vec::with_capacity(corners),
            p_base: Vec::with_capacity(corners),
            residuals: Vec::with_capacity(corners),
        }
    }

    /// Median of `values`, computed in the residual buffer (allocation-free while the values
    /// fit its capacity).
    pub fn median(&mut self, values: impl Iterator<Item = f64>) -> Option<f64> {
        self.residuals.clear();
        self.residuals.extend(values);
        median_in_place(&mut self.residuals)
    }
}

fn median_in_place(values: &mut [f64]) -> Option<f64> {
    if values.is_empty() {
        return None;
    }
    let mid = values.len() / 2;
    let (_, m, _) = values.select_nth_unstable_by(mid, f64::total_cmp);
    Some(*m)
}

/// The prediction of one corner: residual `z − h(θ)` (px: left u, v, right u, v) and the
/// Jacobian `∂h/∂θ` (4×9, tangent `(v, ω, δ)`), at `base_T_cam` with the marker offset
/// `offset_flange`. `None` if the point is not in front of both cameras.
pub(crate) fn predict(
    rig: &StereoRig,
    base_T_cam: &Isometry3<f64>,
    offset_flange: &Vector3<f64>,
    c: &Corner<'_>,
) -> Option<(Vector4<f64>, Matrix4x9)> {
    let p_flange = if c.offset_applies {
        c.p_flange + offset_flange
    } else {
        c.p_flange
    };
    let p_base = c.base_T_flange.transform_point(&p_flange.into());
    let p_cam = base_T_cam.inverse_transform_point(&p_base).coords;
    let (px, jp) = rig.project_with_jacobian(&p_cam)?;
    let z = &c.obs.pixels;
    let r = Vector4::new(
        z.left.x - px.left.x,
        z.left.y - px.left.y,
        z.right.x - px.right.x,
        z.right.y - px.right.y,
    );
    let mut jac = Matrix4x9::zeros();
    jac.fixed_view_mut::<4, 3>(0, 0).copy_from(&(-jp));
    jac.fixed_view_mut::<4, 3>(0, 3)
        .copy_from(&(jp * p_cam.cross_matrix()));
    if c.offset_applies {
        let cam_R_flange = (base_T_cam.rotation.inverse() * c.base_T_flange.rotation)
            .to_rotation_matrix()
            .into_inner();
        jac.fixed_view_mut::<4, 3>(0, 6)
            .copy_from(&(jp * cam_R_flange));
    }
    Some((r, jac))
}

/// `base_T_cam · (exp(ω), v)` and `offset + δ` for the tangent step `delta = (v, ω, δ)`.
pub(crate) fn retract(
    base_T_cam: &Isometry3<f64>,
    offset_flange: &Vector3<f64>,
    delta: &Vector9,
) -> (Isometry3<f64>, Vector3<f64>) {
    let v = delta.fixed_rows::<3>(0).into_owned();
    let w = delta.fixed_rows::<3>(3).into_owned();
    let d = delta.fixed_rows::<3>(6).into_owned();
    let step = Isometry3::from_parts(Translation3::from(v), so3::exp(&w));
    let mut pose = base_T_cam * step;
    pose.rotation = UnitQuaternion::new_normalize(pose.rotation.into_inner());
    (pose, offset_flange + d)
}

/// The tangent `(v, ω)` that carries `from` onto `to`: `to = from · (exp(ω), v)`.
pub(crate) fn pose_difference(from: &Isometry3<f64>, to: &Isometry3<f64>) -> SVector<f64, 6> {
    let rel = from.inverse() * to;
    let w = so3::log(&rel.rotation);
    let v = rel.translation.vector;
    SVector::<f64, 6>::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// Robust cost and normal equations at one parameter value.
struct Evaluation {
    cost: f64,
    h: Covariance9,
    g: Vector9,
    corners: usize,
}

/// Cost added for a corner that projects behind a camera (it has no gradient), as if its
/// residual were 10⁴ Huber thresholds.
const BEHIND_PENALTY: f64 = 1e4;

fn evaluate<S: CornerSource>(
    rig: &StereoRig,
    src: &S,
    base_T_cam: &Isometry3<f64>,
    offset: &Vector3<f64>,
    k_px: f64,
) -> Evaluation {
    let mut e = Evaluation {
        cost: 0.0,
        h: Covariance9::zeros(),
        g: Vector9::zeros(),
        corners: 0,
    };
    src.visit(|c| match predict(rig, base_T_cam, offset, c) {
        Some((r, jac)) => {
            let n = r.norm();
            let (w, rho) = if n <= k_px {
                (1.0, 0.5 * n * n)
            } else {
                (k_px / n, k_px * n - 0.5 * k_px * k_px)
            };
            e.h.gemm_tr(w, &jac, &jac, 1.0);
            e.g.gemv_tr(w, &jac, &r, 1.0);
            e.cost += rho;
            e.corners += 1;
        }
        None => e.cost += BEHIND_PENALTY * k_px * k_px,
    });
    e
}

/// Outcome of [`refine`].
pub(crate) struct Refinement {
    pub base_T_cam: Isometry3<f64>,
    pub offset_flange: Vector3<f64>,
    /// Pose (and offset) covariance, tangent `(v, ω, δ)`.
    pub covariance: Covariance9,
    pub iterations: usize,
    pub converged: bool,
    pub rms_px: f64,
    pub robust_sigma_px: f64,
    pub inlier_fraction: f64,
    pub sigma_used_px: f64,
    pub corners_used: usize,
}

/// Iteratively reweighted Levenberg–Marquardt from `init` (see the module docs). With
/// `use_offset` false the offset stays at `offset0`. `None` when no corner projects or the
/// normal equations cannot be factorised.
pub(crate) fn refine<S: CornerSource>(
    rig: &StereoRig,
    src: &S,
    init: &Isometry3<f64>,
    offset0: &Vector3<f64>,
    use_offset: bool,
    config: &SolverConfig,
    scratch: &mut Scratch,
) -> Option<Refinement> {
    const STEP_TOLERANCE: f64 = 1e-10;
    let k = config.huber_threshold_px;
    let mut pose = *init;
    let mut offset = *offset0;
    let mut current = evaluate(rig, src, &pose, &offset, k);
    if current.corners < 3 {
        return None;
    }
    let mut lambda = 1e-4;
    let mut converged = false;
    let mut iterations = 0;
    while iterations < config.max_iterations && !converged {
        iterations += 1;
        let mut accepted = false;
        for _ in 0..16 {
            let (a, g) = damped_system(&current, lambda, use_offset);
            let Some(chol) = a.cholesky() else {
                lambda *= 10.0;
                continue;
            };
            let delta = chol.solve(&g);
            if !delta.iter().all(|v| v.is_finite()) {
                lambda *= 10.0;
                continue;
            }
            if delta.norm() < STEP_TOLERANCE {
                converged = true;
                accepted = true;
                break;
            }
            let (pose_try, offset_try) = retract(&pose, &offset, &delta);
            let trial = evaluate(rig, src, &pose_try, &offset_try, k);
            if trial.cost <= current.cost {
                let decrease = current.cost - trial.cost;
                pose = pose_try;
                offset = offset_try;
                current = trial;
                lambda = (lambda * 0.1).max(1e-12);
                accepted = true;
                if decrease <= 1e-14 * current.cost.max(f64::MIN_POSITIVE) {
                    converged = true;
                }
                break;
            }
            lambda *= 10.0;
        }
        if !accepted {
            // No damped step decreases the cost: the iterate is a minimum to rounding.
            converged = true;
        }
    }

    // Residual statistics at the optimum.
    scratch.residuals.clear();
    let mut sum_sq = 0.0;
    let mut inliers = 0usize;
    let residuals = &mut scratch.residuals;
    src.visit(|c| {
        if let Some((r, _)) = predict(rig, &pose, &offset, c) {
            let n2 = r.norm_squared();
            sum_sq += n2;
            if n2 <= k * k {
                inliers += 1;
            }
            residuals.push(n2);
        }
    });
    let corners_used = scratch.residuals.len();
    if corners_used < 3 {
        return None;
    }
    let rms_px = (sum_sq / (4.0 * corners_used as f64)).sqrt();
    let robust_sigma_px =
        (median_in_place(&mut scratch.residuals).unwrap_or(0.0) / CHI2_4_MEDIAN).sqrt();
    let sigma_used_px = config.pixel_sigma_px.max(robust_sigma_px);

    let information = if use_offset {
        current.h
    } else {
        pose_only(&current.h)
    };
    let mut covariance = information.cholesky()?.inverse() * (sigma_used_px * sigma_used_px);
    if !use_offset {
        covariance.fixed_view_mut::<3, 9>(6, 0).fill(0.0);
        covariance.fixed_view_mut::<9, 3>(0, 6).fill(0.0);
    }
    covariance = (covariance + covariance.transpose()) * 0.5;
    if !covariance.iter().all(|v| v.is_finite()) {
        return None;
    }
    Some(Refinement {
        base_T_cam: pose,
        offset_flange: offset,
        covariance,
        iterations,
        converged,
        rms_px,
        robust_sigma_px,
        inlier_fraction: inliers as f64 / corners_used as f64,
        sigma_used_px,
        corners_used,
    })
}

/// `H` with the offset rows and columns replaced by the identity (offset held fixed).
fn pose_only(h: &Covariance9) -> Covariance9 {
    let mut a = *h;
    a.fixed_view_mut::<3, 9>(6, 0).fill(0.0);
    a.fixed_view_mut::<9, 3>(0, 6).fill(0.0);
    a.fixed_view_mut::<3, 3>(6, 6).fill_with_identity();
    a
}

/// `(H + λ·diag(H), g)`, with the offset block removed when it is not estimated.
fn damped_system(e: &Evaluation, lambda: f64, use_offset: bool) -> (Covariance9, Vector9) {
    let mut a = if use_offset { e.h } else { pose_only(&e.h) };
    let mut g = e.g;
    if !use_offset {
        g.fixed_rows_mut::<3>(6).fill(0.0);
    }
    let max_diag = (0..9).map(|i| a[(i, i)]).fold(0.0_f64, f64::max);
    for i in 0..9 {
        let d = a[(i, i)].max(1e-12 * max_diag);
        a[(i, i)] += lambda * d;
    }
    (a, g)
}

/// The SVD estimate (eqs. 9–12) of the corners of `src` with the marker at `offset`, and its
/// sandwich covariance (see the module docs).
pub(crate) fn svd_estimate<S: CornerSource>(
    src: &S,
    offset: &Vector3<f64>,
    scratch: &mut Scratch,
) -> Result<(Isometry3<f64>, Matrix6<f64>), FitStatus> {
    scratch.p_cam.clear();
    scratch.p_base.clear();
    let (p_cam, p_base) = (&mut scratch.p_cam, &mut scratch.p_base);
    src.visit(|c| {
        let p_flange = if c.offset_applies {
            c.p_flange + offset
        } else {
            c.p_flange
        };
        p_cam.push(c.obs.p_cam);
        p_base.push(c.base_T_flange.transform_point(&p_flange.into()).coords);
    });
    let usable = scratch.p_cam.len();
    if usable < 3 {
        return Err(FitStatus::TooFewPoints { usable });
    }
    let fit = rigid_transform(&scratch.p_cam, &scratch.p_base).map_err(|e| match e {
        RegistrationError::Degenerate { .. } | RegistrationError::RotationUndetermined { .. } => {
            FitStatus::Degenerate
        }
        RegistrationError::TooFewPoints { got } => FitStatus::TooFewPoints { usable: got },
        _ => FitStatus::NumericalFailure,
    })?;
    let mut a = Matrix6::zeros();
    let mut b = Matrix6::zeros();
    src.visit(|c| {
        let mut g = Matrix3x6::zeros();
        g.fixed_view_mut::<3, 3>(0, 0).fill_with_identity();
        g.fixed_view_mut::<3, 3>(0, 3)
            .copy_from(&(-c.obs.p_cam.cross_matrix()));
        a += g.transpose() * g;
        b += g.transpose() * c.obs.cov_cam * g;
    });
    let a_inv = a.cholesky().ok_or(FitStatus::Degenerate)?.inverse();
    let cov = a_inv * b * a_inv;
    let cov = (cov + cov.transpose()) * 0.5;
    if !cov.iter().all(|v| v.is_finite()) {
        return Err(FitStatus::NumericalFailure);
    }
    Ok((fit.b_T_a, cov))
}

/// The full estimation on `src`: SVD, then (for [`Method::MaximumLikelihood`]) maximum
/// likelihood with the offset if requested and observable. `Err` carries the status of a failed
/// estimation (too few points, degenerate, numerical failure).
pub(crate) fn estimate<S: CornerSource>(
    rig: &StereoRig,
    src: &S,
    method: Method,
    config: &SolverConfig,
    conditioning: &Conditioning,
    scratch: &mut Scratch,
) -> Result<CalibrationEstimate, FitStatus> {
    let zero = Vector3::zeros();
    let (svd_pose, svd_cov) = svd_estimate(src, &zero, scratch)?;
    let (pairs_used, _) = src.counts();
    let any_offset = {
        let mut any = false;
        src.visit(|c| any |= c.offset_applies);
        any
    };
    match method {
        Method::Svd => {
            let mut covariance = Covariance9::zeros();
            covariance.fixed_view_mut::<6, 6>(0, 0).copy_from(&svd_cov);
            // Reprojection statistics of the SVD pose, for the report.
            let mut sum_sq = 0.0;
            let mut inliers = 0usize;
            let k2 = config.huber_threshold_px * config.huber_threshold_px;
            scratch.residuals.clear();
            let residuals = &mut scratch.residuals;
            src.visit(|c| {
                if let Some((r, _)) = predict(rig, &svd_pose, &zero, c) {
                    sum_sq += r.norm_squared();
                    inliers += usize::from(r.norm_squared() <= k2);
                    residuals.push(r.norm_squared());
                }
            });
            let corners_used = scratch.residuals.len();
            let robust_sigma_px =
                (median_in_place(&mut scratch.residuals).unwrap_or(0.0) / CHI2_4_MEDIAN).sqrt();
            Ok(make_estimate(
                svd_pose,
                svd_pose,
                Method::Svd,
                FitStatus::ClosedForm,
                zero,
                OffsetStatus::NotEstimated,
                covariance,
                Stats {
                    rms_px: (sum_sq / (4.0 * corners_used.max(1) as f64)).sqrt(),
                    robust_sigma_px,
                    inlier_fraction: inliers as f64 / corners_used.max(1) as f64,
                    sigma_used_px: config.pixel_sigma_px.max(robust_sigma_px),
                    pairs_used,
                    corners_used,
                    iterations: 0,
                },
                *conditioning,
            ))
        }
        Method::MaximumLikelihood => {
            let offset_status = if !(config.estimate_offset && any_offset) {
                OffsetStatus::NotEstimated
            } else if conditioning.rotation_spread_rad >= config.min_offset_rotation_spread_rad {
                OffsetStatus::Estimated
            } else {
                OffsetStatus::Unobservable {
                    rotation_spread_rad: conditioning.rotation_spread_rad,
                }
            };
            let use_offset = offset_status == OffsetStatus::Estimated;
            let r = refine(rig, src, &svd_pose, &zero, use_offset, config, scratch)
                .ok_or(FitStatus::NumericalFailure)?;
            Ok(make_estimate(
                r.base_T_cam,
                svd_pose,
                Method::MaximumLikelihood,
                if r.converged {
                    FitStatus::Converged
                } else {
                    FitStatus::MaxIterations
                },
                r.offset_flange,
                offset_status,
                r.covariance,
                Stats {
                    rms_px: r.rms_px,
                    robust_sigma_px: r.robust_sigma_px,
                    inlier_fraction: r.inlier_fraction,
                    sigma_used_px: r.sigma_used_px,
                    pairs_used,
                    corners_used: r.corners_used,
                    iterations: r.iterations,
                },
                *conditioning,
            ))
        }
    }
}

/// Fit statistics carried into an estimate.
pub(crate) struct Stats {
    pub rms_px: f64,
    pub robust_sigma_px: f64,
    pub inlier_fraction: f64,
    pub sigma_used_px: f64,
    pub pairs_used: usize,
    pub corners_used: usize,
    pub iterations: usize,
}

/// Assembles an estimate and its human-facing standard deviations.
#[allow(clippy::too_many_arguments)]
pub(crate) fn make_estimate(
    base_T_cam: Isometry3<f64>,
    svd_base_T_cam: Isometry3<f64>,
    method: Method,
    status: FitStatus,
    offset_flange: Vector3<f64>,
    offset_status: OffsetStatus,
    covariance: Covariance9,
    stats: Stats,
    conditioning: Conditioning,
) -> CalibrationEstimate {
    let r = base_T_cam.rotation.to_rotation_matrix().into_inner();
    // Right perturbation in the camera frame → base frame: ω_base = R ω, δt_base = R v.
    let std_base = |block: usize| {
        let c = covariance.fixed_view::<3, 3>(block, block).into_owned();
        (r * c * r.transpose())
            .diagonal()
            .map(|v| v.max(0.0).sqrt())
    };
    let offset_std = covariance
        .fixed_view::<3, 3>(6, 6)
        .diagonal()
        .map(|v| v.max(0.0).sqrt());
    CalibrationEstimate {
        base_T_cam,
        method,
        status,
        offset_flange,
        offset_status,
        rotation_std_deg: std_base(3).map(f64::to_degrees),
        translation_std_mm: std_base(0) * 1e3,
        offset_std_mm: offset_std * 1e3,
        covariance,
        rms_reprojection_px: stats.rms_px,
        robust_sigma_px: stats.robust_sigma_px,
        inlier_fraction: stats.inlier_fraction,
        sigma_used_px: stats.sigma_used_px,
        pairs_used: stats.pairs_used,
        corners_used: stats.corners_used,
        iterations: stats.iterations,
        conditioning,
        svd_base_T_cam,
    }
}
