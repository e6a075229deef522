//! The target filter: an extended Kalman filter on the target marker's position and velocity
//! (optionally acceleration) in the left-camera frame `cam`, updated with the raw stereo pixels
//! themselves, and an error-state filter of the target's orientation on SO(3).
//!
//! # Motion model
//! Per axis, a kinematic chain driven by white noise in its last derivative (Bar-Shalom, Li and
//! Kirubarajan, *Estimation with Applications to Tracking and Navigation*, 2001, §6.2–6.3):
//! - [`MotionModel::ConstantVelocity`]: state `(p, v)` (6), white acceleration of spectral density
//!   `q` (m²/s³), discrete noise `Q = q [dt³/3, dt²/2; dt²/2, dt]` per axis;
//! - [`MotionModel::ConstantAcceleration`]: state `(p, v, a)` (9), white jerk of spectral density
//!   `q` (m²/s⁵), `Q = q [dt⁵/20, dt⁴/8, dt³/6; dt⁴/8, dt³/3, dt²/2; dt³/6, dt²/2, dt]` per axis.
//!
//! In general `Q_ij = q·dt^(a+b+1) / (a!·b!·(a+b+1))` with `a`, `b` the orders below the driven
//! derivative; `F = Φ(dt) ⊗ I₃` with `Φ_ij = dt^(j−i)/(j−i)!`. Both are the *exact*
//! discretisation of the continuous model.
//!
//! # Measurement (why it is *extended*)
//! `z = (u_L, v_L, u_R, v_R)` are the measured (distorted) pixels of the marker centre, and
//! `h(x)` is [`StereoRig`]'s projection with distortion; `H = [∂h/∂p, 0]` comes from the camera's
//! analytic Jacobian, relinearised at every update. When only one camera sees the target, its two
//! rows alone are used. The pixel noise is isotropic, `R = σ²I`.
//!
//! The update is an *iterated* EKF (Gauss–Newton on the MAP cost, Bell and Cathey 1993): it
//! relinearises until `h` is linear over the step, which for an ordinary frame is after the
//! first pass (one extra projection to check). It matters when the prior is far off along a
//! camera ray, as after a spell with one camera: the disparity's `1/Z` curvature makes a single
//! EKF step overshoot the depth with a collapsed covariance, and the following frames are then
//! gated.
//!
//! A single camera cannot see depth: scaling the trajectory about its centre leaves every pixel
//! unchanged. A plain EKF does not know that, because each Jacobian, evaluated at a new estimate,
//! annihilates a slightly different ray; it gains spurious depth information and, on a walking
//! target, drifts by up to a metre in a second. During a single-camera spell the Jacobians are
//! therefore *observability-constrained* (Huang, Mourikis and Roumeliotis 2010): the unobservable
//! direction is anchored at the spell's first update, propagated with the motion model, and made
//! exactly unobservable in the measurement model, so the depth stays an honest prediction. (It is
//! not re-anchored during a spell: every re-anchoring lets spurious information back in.) After
//! [`TargetEkfConfig::mono_lost_after_s`] without a stereo update the track counts as lost.
//!
//! # Latency without a ring buffer
//! Every measurement carries its capture time `t_m`, earlier than the filter's clock by the
//! camera latency. The filter keeps the posterior at the capture time of the last accepted
//! measurement (the *lag* state) beside the current one. Because the motion model is linear and
//! time-invariant with exactly discretised noise, predicting over `[t_a, t_c]` in one step equals
//! predicting over `[t_a, t_b]` then `[t_b, t_c]` (`Φ(a+b) = Φ(b)Φ(a)`,
//! `Q(a+b) = Φ(b)Q(a)Φ(b)ᵀ + Q(b)`), so every state after the lag is one prediction away. A
//! latent update predicts the lag state to `t_m` exactly, updates there, stores the posterior as
//! the new lag state and predicts it forward to the clock: the "update at the measurement time and
//! re-predict" scheme, with O(1) memory and two predictions whatever the latency, instead of a
//! ring buffer of `(t, x, P)` at every 1 ms tick (and its stale entries after an update). Each tick,
//! [`TargetEkf::predict_to`] likewise predicts the lag state to the clock in one step, so no
//! rounding accumulates over ticks. Measurements must arrive in capture order; one older than the
//! last evaluated one is rejected as [`UpdateStatus::OutOfOrder`], one older than
//! [`TargetEkfConfig::max_latency_s`] behind the clock as [`UpdateStatus::TooOld`].
//!
//! # Gating and bad input
//! An update is applied only if its normalised innovation squared `NIS = yᵀS⁻¹y` (of the iterated
//! update's last linearisation; the classic NIS for an ordinary frame) is within the chi-square
//! quantile of [`TargetEkfConfig::gate_probability`] for its dimension (4 stereo,
//! 2 mono, 3 orientation); see [`chi_square_quantile`]. The covariance update is the Joseph form
//! `P = (I − KH)P(I − KH)ᵀ + KRKᵀ`, symmetrised (Bar-Shalom §5.2.3). NaN or infinite input is
//! rejected before it touches the state, and every outcome is counted ([`UpdateCounters`]). A
//! track with no accepted update for [`TargetEkfConfig::lost_after_s`] is [`TrackStatus::Lost`]
//! and restarts from the next stereo measurement by triangulation (the old state's linearisation
//! point would be meaningless). A gated stereo measurement is not retried camera by camera: a
//! reflection seen by one camera only is rejected as a whole.
//!
//! # Orientation
//! [`TargetEkf::update_orientation`] registers the marker model's corners onto the triangulated
//! ones ([`rigid_transform`], the paper's eqs. 9–12), giving a measured `cam_R_target`. The filter
//! is a multiplicative error-state filter (Markley 2003; Solà 2017, §7): the estimate `R̂` is kept
//! on SO(3) and the error `δ` with `R = exp(δ)·R̂` (a rotation vector in `cam`) has a 3×3
//! covariance. The model is a random walk: prediction adds `q_ω·dt·I`, and needs no work per
//! tick. The innovation is `y = log(R_meas·R̂⁻¹)` ([`so3::rotation_error`]), `H = I`, and the
//! measurement covariance is propagated from the corner noise through the registration (see
//! [`TargetEkf::update_orientation`]).
//!
//! # Cost
//! Everything is fixed-size nalgebra on the stack: [`TargetEkf::predict_to`],
//! [`TargetEkf::update`] and [`TargetEkf::update_orientation`] allocate nothing. The chi-square
//! gates are computed once, in [`TargetEkf::new`].

use nalgebra::{
    Matrix2x3, Matrix3, Matrix4x3, Point3, SMatrix, SVector, UnitQuaternion, Vector2, Vector3,
    Vector4,
};
use thiserror::Error;

use crate::registration::rigid_transform;
use crate::so3;
use crate::stereo::{Side, StereoError, StereoRig};
use crate::triangulation::{TriangulatedPoint, TriangulationError};

mod chi_square;
mod track;

pub use chi_square::chi_square_quantile;
use track::*;

/// Dimension of a stereo pixel measurement `(u_L, v_L, u_R, v_R)`.
pub const STEREO_DOF: usize = 4;

/// Dimension of a one-camera pixel measurement `(u, v)`.
pub const MONO_DOF: usize = 2;

/// Dimension of an orientation measurement (a rotation vector).
pub const ORIENTATION_DOF: usize = 3;

/// Largest number of degrees of freedom [`chi_square_quantile`] accepts.
pub const MAX_CHI_SQUARE_DOF: u32 = 10_000;

/// Errors of the target filter: bad configuration or a bad call. Sensor problems are never
/// errors; they are statuses in an [`UpdateReport`].
#[derive(Debug, Clone, Copy, PartialEq, Error)]
pub enum EkfError {
    /// A configuration value is out of range.
    #[error("target filter setting {key} = {value} is invalid: must be {requirement}")]
    InvalidConfig {
        /// Name of the [`TargetEkfConfig`] field.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What the field must satisfy.
        requirement: &'static str,
    },
    /// A time given to [`TargetEkf::predict_to`] is NaN or infinite.
    #[error("time must be finite, got {t_s} s")]
    NonFiniteTime {
        /// The rejected time (s).
        t_s: f64,
    },
    /// [`TargetEkf::predict_to`] was asked to go back in time.
    #[error("cannot predict back in time: asked for t = {t_s} s, the filter is at {clock_s} s")]
    TimeWentBackwards {
        /// The requested time (s).
        t_s: f64,
        /// The filter's clock (s).
        clock_s: f64,
    },
    /// A chi-square probability is not in (0, 1).
    #[error("chi-square probability must be in (0, 1), got {probability}")]
    InvalidProbability {
        /// The rejected probability.
        probability: f64,
    },
    /// A chi-square number of degrees of freedom is 0 or above [`MAX_CHI_SQUARE_DOF`].
    #[error("chi-square degrees of freedom must be in 1..={MAX_CHI_SQUARE_DOF}, got {dof}")]
    InvalidDegreesOfFreedom {
        /// The rejected number of degrees of freedom.
        dof: u32,
    },
}

/// Kinematic model of the target's motion (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum MotionModel {
    /// State `(p, v)`, white-noise acceleration of density
    /// [`TargetEkfConfig::acceleration_psd_m2_s3`].
    #[default]
    ConstantVelocity,
    /// State `(p, v, a)`, white-noise jerk of density [`TargetEkfConfig::jerk_psd_m2_s5`].
    ConstantAcceleration,
}

/// Tuning of the target filter. Defaults live in [`Default`]; check with
/// [`TargetEkfConfig::validate`] (also done by [`TargetEkf::new`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetEkfConfig {
    /// Motion model. Default [`MotionModel::ConstantVelocity`].
    pub motion_model: MotionModel,
    /// Spectral density of the white acceleration of the constant-velocity model, per axis
    /// (m²/s³); `√(q·T)` is the velocity change the model expects over `T`. Default 0.5
    /// (judgement: a hand-carried target, accelerations of about 1 m/s² changing over ~0.5 s).
    pub acceleration_psd_m2_s3: f64,
    /// Spectral density of the white jerk of the constant-acceleration model, per axis
    /// (m²/s⁵). Default 5.0 (judgement, same motion as above).
    pub jerk_psd_m2_s5: f64,
    /// Standard deviation of each coordinate of the measured marker-centre pixel (px).
    /// Default 0.5.
    pub pixel_sigma_px: f64,
    /// Standard deviation of each coordinate of a measured marker-corner pixel (px), used to
    /// propagate the orientation measurement's covariance. Default 0.5.
    pub corner_sigma_px: f64,
    /// Probability mass inside the innovation gate (dimensionless, in (0, 1)): a measurement
    /// whose NIS exceeds the chi-square quantile of this probability is gated. Default 0.999.
    pub gate_probability: f64,
    /// Time without an accepted update, counted from its capture time (so including the camera
    /// latency), after which the status is [`TrackStatus::Coasting`] (s). Default 0.2.
    pub coast_after_s: f64,
    /// Time without an accepted update after which the status is [`TrackStatus::Lost`] and the
    /// next stereo measurement restarts the track (s). Must exceed `coast_after_s`. Default 1.0.
    pub lost_after_s: f64,
    /// Time without an accepted *stereo* update after which the status is [`TrackStatus::Lost`]
    /// even while single-camera updates keep coming (s): one camera pins the target across its
    /// ray but not along it, so the depth has been a pure prediction for that long (its standard
    /// deviation grows like `√(q·t³/3)`, about 0.45 m after 1 s at the default `q`, and a Gaussian
    /// in Cartesian coordinates stops describing it once that is a fair fraction of the depth).
    /// Must exceed `coast_after_s`. Default 1.5.
    pub mono_lost_after_s: f64,
    /// Prior standard deviation of each velocity component at initialisation (m/s). Default 1.0.
    pub initial_velocity_std_m_s: f64,
    /// Prior standard deviation of each acceleration component at initialisation, constant-
    /// acceleration model only (m/s²). Default 2.0.
    pub initial_acceleration_std_m_s2: f64,
    /// Oldest capture time accepted, as a delay behind the filter's clock (s); older
    /// measurements are [`UpdateStatus::TooOld`]. Default 0.25.
    pub max_latency_s: f64,
    /// Angular random-walk density of the orientation model (rad²/s): the orientation error
    /// variance grows by this much per second per axis. Default 0.005 (~0.07 rad in a second:
    /// a hand that carries a target turns it slowly). The 80 mm target's normal measured from
    /// its triangulated corners is several degrees off per frame at 1.5 m, and the former 0.05
    /// passed most of that into the tracking goal (0.45 m in front of the marker); below
    /// ~0.002 the estimate lags a turning hand by more than it gains. Tracking study, seeds 1–5
    /// of `track`, mean normal error / steady RMS: 0.05 → 3.3° / 28.1 mm, 0.005 → 2.6° /
    /// 26.9 mm, 0.002 → 2.7° / 28.6 mm, 0.001 → 3.0° / 30.2 mm. (An angular-rate state on top
    /// of the walk, tried, did worse: 3.4–4.9°.)
    pub orientation_random_walk_rad2_s: f64,
    /// Standard deviation added in quadrature to each axis of the propagated orientation
    /// measurement noise (rad), for what the corner model leaves out (marker flatness, corner
    /// detection bias). Default 0.005.
    pub orientation_sigma_floor_rad: f64,
}

impl Default for TargetEkfConfig {
    fn default() -> Self {
        Self {
            motion_model: MotionModel::ConstantVelocity,
            acceleration_psd_m2_s3: 0.5,
            jerk_psd_m2_s5: 5.0,
            pixel_sigma_px: 0.5,
            corner_sigma_px: 0.5,
            gate_probability: 0.999,
            coast_after_s: 0.2,
            lost_after_s: 1.0,
            mono_lost_after_s: 1.5,
            initial_velocity_std_m_s: 1.0,
            initial_acceleration_std_m_s2: 2.0,
            max_latency_s: 0.25,
            orientation_random_walk_rad2_s: 0.005,
            orientation_sigma_floor_rad: 0.005,
        }
    }
}

impl TargetEkfConfig {
    /// Checks every field; [`EkfError::InvalidConfig`] names the first bad one.
    pub fn validate(&self) -> Result<(), EkfError> {
        let invalid = |key, value, requirement| {
            Err(EkfError::InvalidConfig {
                key,
                value,
                requirement,
            })
        };
        let positive = [
            ("acceleration_psd_m2_s3", self.acceleration_psd_m2_s3),
            ("jerk_psd_m2_s5", self.jerk_psd_m2_s5),
            ("pixel_sigma_px", self.pixel_sigma_px),
            ("corner_sigma_px", self.corner_sigma_px),
            ("initial_velocity_std_m_s", self.initial_velocity_std_m_s),
            (
                "initial_acceleration_std_m_s2",
                self.initial_acceleration_std_m_s2,
            ),
            (
                "orientation_random_walk_rad2_s",
                self.orientation_random_walk_rad2_s,
            ),
        ];
        for (key, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return invalid(key, value, "positive and finite");
            }
        }
        let non_negative = [
            ("coast_after_s", self.coast_after_s),
            ("max_latency_s", self.max_latency_s),
            (
                "orientation_sigma_floor_rad",
                self.orientation_sigma_floor_rad,
            ),
        ];
        for (key, value) in non_negative {
            if !(value.is_finite() && value >= 0.0) {
                return invalid(key, value, "finite and >= 0");
            }
        }
        let p = self.gate_probability;
        if !(p > 0.0 && p < 1.0) {
            return invalid("gate_probability", p, "in (0, 1)");
        }
        let lost = [
            ("lost_after_s", self.lost_after_s),
            ("mono_lost_after_s", self.mono_lost_after_s),
        ];
        for (key, value) in lost {
            if !(value.is_finite() && value > self.coast_after_s) {
                return invalid(key, value, "finite and > coast_after_s");
            }
        }
        Ok(())
    }

    /// The process-noise density of the selected motion model (m²/s³ or m²/s⁵).
    fn psd(&self) -> f64 {
        match self.motion_model {
            MotionModel::ConstantVelocity => self.acceleration_psd_m2_s3,
            MotionModel::ConstantAcceleration => self.jerk_psd_m2_s5,
        }
    }
}

/// One camera frame's observation of the target marker's centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetMeasurement {
    /// When the images were captured (s, the filter's clock), not when they arrived.
    pub t_capture_s: f64,
    /// Measured (distorted) pixel in the left image (px), `None` if the left camera does not
    /// see the marker.
    pub left: Option<Vector2<f64>>,
    /// Measured (distorted) pixel in the right image (px), `None` if the right camera does not
    /// see the marker.
    pub right: Option<Vector2<f64>>,
}

/// State of the track.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TrackStatus {
    /// No stereo measurement has started a track yet.
    Uninitialised,
    /// The last accepted update is at most [`TargetEkfConfig::coast_after_s`] old.
    Tracking,
    /// No accepted update for more than `coast_after_s` but at most `lost_after_s`: the
    /// estimate is a prediction with growing covariance.
    Coasting,
    /// No accepted update for more than [`TargetEkfConfig::lost_after_s`], or no accepted stereo
    /// update for more than [`TargetEkfConfig::mono_lost_after_s`]. The estimate is still
    /// reported (with its large covariance) but should not be chased; the next stereo
    /// measurement restarts the track, and single-camera measurements are refused
    /// ([`UpdateStatus::NeedsStereo`]) until then.
    Lost,
}

/// Outcome of one measurement.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum UpdateStatus {
    /// The measurement started (or restarted) the track.
    Initialised,
    /// The measurement was applied.
    Accepted,
    /// Rejected: its NIS exceeded the gate (an outlier: wrong marker, reflection).
    Gated,
    /// Rejected: a pixel, a corner or the capture time is NaN or infinite.
    NonFinite,
    /// Nothing to do: neither camera sees the target.
    NoView,
    /// Rejected: a single-camera measurement cannot start a track.
    NeedsStereo,
    /// Rejected: captured before the last evaluated measurement.
    OutOfOrder,
    /// Rejected: captured more than [`TargetEkfConfig::max_latency_s`] before the clock.
    TooOld,
    /// Rejected: captured after the filter's clock (call [`TargetEkf::predict_to`] first).
    InFuture,
    /// Rejected: the predicted (or triangulated) point is not in front of a camera.
    BehindCamera,
    /// Rejected: the initialising triangulation failed (parallel rays, undistortion failure).
    TriangulationFailed,
    /// Rejected: the marker registration failed (degenerate corners).
    RegistrationFailed,
    /// Rejected: the innovation covariance was not positive definite or the result was not
    /// finite; the state is unchanged.
    NumericalFailure,
}

/// What one call of [`TargetEkf::update`] or [`TargetEkf::update_orientation`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UpdateReport {
    /// The outcome.
    pub status: UpdateStatus,
    /// Dimension of the innovation that was evaluated: [`STEREO_DOF`], [`MONO_DOF`],
    /// [`ORIENTATION_DOF`], or 0 if it was rejected before.
    pub dof: usize,
    /// Normalised innovation squared `yᵀS⁻¹y` (dimensionless), if it was computed.
    pub nis: Option<f64>,
    /// The gate it was compared with (the chi-square quantile for `dof`), if any.
    pub gate: Option<f64>,
    /// Clock minus capture time (s), if the measurement passed the time checks.
    pub latency_s: Option<f64>,
}

impl UpdateReport {
    fn rejected(status: UpdateStatus) -> Self {
        Self {
            status,
            dof: 0,
            nis: None,
            gate: None,
            latency_s: None,
        }
    }
}

/// How many measurements ended in each [`UpdateStatus`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct UpdateCounters {
    /// [`UpdateStatus::Initialised`].
    pub initialised: u64,
    /// [`UpdateStatus::Accepted`].
    pub accepted: u64,
    /// [`UpdateStatus::Gated`].
    pub gated: u64,
    /// [`UpdateStatus::NonFinite`].
    pub non_finite: u64,
    /// [`UpdateStatus::NoView`].
    pub no_view: u64,
    /// [`UpdateStatus::NeedsStereo`].
    pub needs_stereo: u64,
    /// [`UpdateStatus::OutOfOrder`].
    pub out_of_order: u64,
    /// [`UpdateStatus::TooOld`].
    pub too_old: u64,
    /// [`UpdateStatus::InFuture`].
    pub in_future: u64,
    /// [`UpdateStatus::BehindCamera`].
    pub behind_camera: u64,
    /// [`UpdateStatus::TriangulationFailed`].
    pub triangulation_failed: u64,
    /// [`UpdateStatus::RegistrationFailed`].
    pub registration_failed: u64,
    /// [`UpdateStatus::NumericalFailure`].
    pub numerical_failure: u64,
}

impl UpdateCounters {
    fn count(&mut self, status: UpdateStatus) {
        let counter = match status {
            UpdateStatus::Initialised => &mut self.initialised,
            UpdateStatus::Accepted => &mut self.accepted,
            UpdateStatus::Gated => &mut self.gated,
            UpdateStatus::NonFinite => &mut self.non_finite,
            UpdateStatus::NoView => &mut self.no_view,
            UpdateStatus::NeedsStereo => &mut self.needs_stereo,
            UpdateStatus::OutOfOrder => &mut self.out_of_order,
            UpdateStatus::TooOld => &mut self.too_old,
            UpdateStatus::InFuture => &mut self.in_future,
            UpdateStatus::BehindCamera => &mut self.behind_camera,
            UpdateStatus::TriangulationFailed => &mut self.triangulation_failed,
            UpdateStatus::RegistrationFailed => &mut self.registration_failed,
            UpdateStatus::NumericalFailure => &mut self.numerical_failure,
        };
        *counter = counter.saturating_add(1);
    }
}

/// The filtered orientation of the target.
#[derive(Debug, Clone, Copy, PartialEq)]
#[allow(non_snake_case)] // `cam_R_target`: the project's frame naming (the README's Conventions).
pub struct OrientationEstimate {
    /// Rotation mapping target-frame directions into the left-camera frame.
    pub cam_R_target: UnitQuaternion<f64>,
    /// Covariance (rad²) of the error `δ` with `cam_R_target_true = exp(δ)·cam_R_target`, `δ` a
    /// rotation vector in the left-camera frame, at the filter's clock.
    pub cov_rad2: Matrix3<f64>,
    /// [`TrackStatus`] of the orientation by the same thresholds as the position (never
    /// `Uninitialised` here).
    pub status: TrackStatus,
    /// Clock minus the capture time of the last accepted orientation update (s).
    pub since_update_s: f64,
}

/// The filtered target at the filter's clock, in the left-camera frame `cam` (the controller maps
/// it to the base frame with the calibration).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TargetEstimate {
    /// Time of the estimate: the filter's clock (s).
    pub t_s: f64,
    /// Position of the marker centre (m, `cam`).
    pub p_cam: Vector3<f64>,
    /// Velocity (m/s, `cam`).
    pub v_cam: Vector3<f64>,
    /// Acceleration (m/s², `cam`), constant-acceleration model only.
    pub a_cam: Option<Vector3<f64>>,
    /// Covariance of `p_cam` (m²).
    pub cov_p_cam: Matrix3<f64>,
    /// Covariance of `v_cam` (m²/s²).
    pub cov_v_cam: Matrix3<f64>,
    /// Cross-covariance `E[δp δvᵀ]` (m²/s).
    pub cov_pv_cam: Matrix3<f64>,
    /// Track status (never `Uninitialised` here).
    pub status: TrackStatus,
    /// Clock minus the capture time of the last accepted update (s); includes the latency.
    pub since_update_s: f64,
    /// Clock minus the capture time of the last accepted stereo update (or initialisation) (s):
    /// how long the depth has been a prediction.
    pub since_stereo_update_s: f64,
    /// The filtered orientation, once an orientation measurement has been accepted.
    pub orientation: Option<OrientationEstimate>,
}

/// The target filter: model (rig, configuration, gates) and state. See the module docs.
#[derive(Debug, Clone)]
pub struct TargetEkf {
    rig: StereoRig,
    config: TargetEkfConfig,
    gate_mono: f64,
    gate_stereo: f64,
    gate_orientation: f64,
    /// The filter's clock (s); −∞ until the first call that gives it a time.
    clock_s: f64,
    motion: MotionState,
    ever_initialised: bool,
    /// Capture time of the last measurement that passed the time checks (s).
    last_evaluated_s: f64,
    /// Capture time of the last accepted (or initialising) measurement (s).
    last_accepted_s: f64,
    /// Capture time of the last accepted (or initialising) stereo measurement (s).
    last_stereo_s: f64,
    counters: UpdateCounters,
    orientation: Option<OrientationTrack>,
    orientation_last_evaluated_s: f64,
    orientation_counters: UpdateCounters,
}

impl TargetEkf {
    /// A filter for targets seen by `rig`, uninitialised, with its clock unset.
    ///
    /// # Errors
    /// [`EkfError::InvalidConfig`] naming the first invalid field of `config`.
    pub fn new(rig: StereoRig, config: TargetEkfConfig) -> Result<Self, EkfError> {
        config.validate()?;
        let gate = |dof: usize| {
            let dof = u32::try_from(dof).unwrap_or(u32::MAX);
            chi_square_quantile(config.gate_probability, dof)
        };
        let motion = match config.motion_model {
            MotionModel::ConstantVelocity => MotionState::ConstantVelocity(None),
            MotionModel::ConstantAcceleration => MotionState::ConstantAcceleration(None),
        };
        Ok(Self {
            rig,
            config,
            gate_mono: gate(MONO_DOF)?,
            gate_stereo: gate(STEREO_DOF)?,
            gate_orientation: gate(ORIENTATION_DOF)?,
            clock_s: f64::NEG_INFINITY,
            motion,
            ever_initialised: false,
            last_evaluated_s: f64::NEG_INFINITY,
            last_accepted_s: f64::NEG_INFINITY,
            last_stereo_s: f64::NEG_INFINITY,
            counters: UpdateCounters::default(),
            orientation: None,
            orientation_last_evaluated_s: f64::NEG_INFINITY,
            orientation_counters: UpdateCounters::default(),
        })
    }

    /// The rig the filter projects into.
    pub fn rig(&self) -> &StereoRig {
        &self.rig
    }

    /// The validated configuration.
    pub fn config(&self) -> &TargetEkfConfig {
        &self.config
    }

    /// The filter's clock (s), `None` before the first time was given.
    pub fn clock_s(&self) -> Option<f64> {
        self.clock_s.is_finite().then_some(self.clock_s)
    }

    /// The NIS gate (chi-square quantile of [`TargetEkfConfig::gate_probability`]) for a
    /// measurement of dimension `dof` (2, 3 or 4); `None` for another dimension.
    pub fn gate(&self, dof: usize) -> Option<f64> {
        match dof {
            MONO_DOF => Some(self.gate_mono),
            ORIENTATION_DOF => Some(self.gate_orientation),
            STEREO_DOF => Some(self.gate_stereo),
            _ => None,
        }
    }

    /// Outcome counts of the position measurements ([`Self::update`]).
    pub fn counters(&self) -> &UpdateCounters {
        &self.counters
    }

    /// Outcome counts of the orientation measurements ([`Self::update_orientation`]).
    pub fn orientation_counters(&self) -> &UpdateCounters {
        &self.orientation_counters
    }

    /// The track status at the clock.
    pub fn status(&self) -> TrackStatus {
        if !self.motion.is_active() {
            return if self.ever_initialised {
                TrackStatus::Lost
            } else {
                TrackStatus::Uninitialised
            };
        }
        if self.clock_s - self.last_stereo_s > self.config.mono_lost_after_s {
            return TrackStatus::Lost;
        }
        self.status_since(self.clock_s - self.last_accepted_s)
    }

    fn status_since(&self, since_update_s: f64) -> TrackStatus {
        if since_update_s > self.config.lost_after_s {
            TrackStatus::Lost
        } else if since_update_s > self.config.coast_after_s {
            TrackStatus::Coasting
        } else {
            TrackStatus::Tracking
        }
    }

    /// Advances the clock to `t_s` and predicts the state to it (called every control tick).
    /// `t_s` equal to the clock is a no-op. Returns the status at the new clock.
    ///
    /// # Errors
    /// [`EkfError::NonFiniteTime`] for a NaN or infinite `t_s`;
    /// [`EkfError::TimeWentBackwards`] if `t_s` is before the clock. The filter is unchanged.
    pub fn predict_to(&mut self, t_s: f64) -> Result<TrackStatus, EkfError> {
        if !t_s.is_finite() {
            return Err(EkfError::NonFiniteTime { t_s });
        }
        if t_s < self.clock_s {
            return Err(EkfError::TimeWentBackwards {
                t_s,
                clock_s: self.clock_s,
            });
        }
        if t_s > self.clock_s {
            self.clock_s = t_s;
            let psd = self.config.psd();
            // A prediction can only overflow after an absurd coasting time; the track is then
            // dropped (status Lost) rather than carrying non-finite numbers.
            self.motion.predict_to(t_s, psd);
        }
        Ok(self.status())
    }

    /// Applies one stereo (or single-camera) measurement of the marker centre, at its capture
    /// time, and re-predicts to the clock. Call [`Self::predict_to`] for the current time first.
    ///
    /// Order of checks: non-finite input ([`UpdateStatus::NonFinite`]), no pixel
    /// ([`UpdateStatus::NoView`]), capture time before the last evaluated one
    /// ([`UpdateStatus::OutOfOrder`]), older than [`TargetEkfConfig::max_latency_s`]
    /// ([`UpdateStatus::TooOld`]), after the clock ([`UpdateStatus::InFuture`]; if the clock is
    /// still unset it is set to the capture time instead). Then an uninitialised or lost track
    /// is started by triangulation (stereo only, else [`UpdateStatus::NeedsStereo`]), and a
    /// live one is updated with NIS gating. Never fails; the outcome is counted.
    pub fn update(&mut self, measurement: &TargetMeasurement) -> UpdateReport {
        let report = self.update_position(measurement);
        self.counters.count(report.status);
        report
    }

    fn update_position(&mut self, measurement: &TargetMeasurement) -> UpdateReport {
        let t_m = measurement.t_capture_s;
        let finite_px =
            |px: &Option<Vector2<f64>>| px.is_none_or(|p| p.iter().all(|e| e.is_finite()));
        if !(t_m.is_finite() && finite_px(&measurement.left) && finite_px(&measurement.right)) {
            return UpdateReport::rejected(UpdateStatus::NonFinite);
        }
        if measurement.left.is_none() && measurement.right.is_none() {
            return UpdateReport::rejected(UpdateStatus::NoView);
        }
        if let Err(status) = self.check_time(t_m, self.last_evaluated_s) {
            return UpdateReport::rejected(status);
        }
        self.last_evaluated_s = t_m;
        let latency_s = Some(self.clock_s - t_m);

        let restart = !self.motion.is_active() || self.status() == TrackStatus::Lost;
        let report = if restart {
            self.initialise(t_m, measurement)
        } else {
            let ctx = UpdateContext {
                rig: &self.rig,
                psd: self.config.psd(),
                pixel_var_px2: self.config.pixel_sigma_px * self.config.pixel_sigma_px,
                gate_mono: self.gate_mono,
                gate_stereo: self.gate_stereo,
                clock_s: self.clock_s,
            };
            let (left, right) = (measurement.left, measurement.right);
            match &mut self.motion {
                MotionState::ConstantVelocity(Some(track)) => track.update(&ctx, t_m, left, right),
                MotionState::ConstantAcceleration(Some(track)) => {
                    track.update(&ctx, t_m, left, right)
                }
                _ => UpdateReport::rejected(UpdateStatus::NeedsStereo),
            }
        };
        if matches!(
            report.status,
            UpdateStatus::Accepted | UpdateStatus::Initialised
        ) {
            self.last_accepted_s = t_m;
            if report.dof == STEREO_DOF {
                self.last_stereo_s = t_m;
            }
        }
        UpdateReport {
            latency_s,
            ..report
        }
    }

    /// Common time checks of a measurement captured at `t_m`; sets an unset clock.
    fn check_time(&mut self, t_m: f64, last_evaluated_s: f64) -> Result<(), UpdateStatus> {
        if t_m < last_evaluated_s {
            return Err(UpdateStatus::OutOfOrder);
        }
        if t_m < self.clock_s - self.config.max_latency_s {
            return Err(UpdateStatus::TooOld);
        }
        if self.clock_s == f64::NEG_INFINITY {
            self.clock_s = t_m;
        } else if t_m > self.clock_s {
            return Err(UpdateStatus::InFuture);
        }
        Ok(())
    }

    /// Starts the track from a stereo measurement: triangulated position and its covariance,
    /// zero velocity (and acceleration) with the configured prior standard deviations.
    fn initialise(&mut self, t_m: f64, measurement: &TargetMeasurement) -> UpdateReport {
        let (Some(left), Some(right)) = (measurement.left, measurement.right) else {
            return UpdateReport::rejected(UpdateStatus::NeedsStereo);
        };
        let point = match self
            .rig
            .triangulate(&left, &right, self.config.pixel_sigma_px)
        {
            Ok(point) => point,
            Err(StereoError::Triangulation(TriangulationError::BehindCamera { .. })) => {
                return UpdateReport::rejected(UpdateStatus::BehindCamera);
            }
            Err(_) => return UpdateReport::rejected(UpdateStatus::TriangulationFailed),
        };
        let psd = self.config.psd();
        let ok = match self.config.motion_model {
            MotionModel::ConstantVelocity => {
                let track = Track::<6>::initialise(&point, t_m, self.clock_s, &self.config, psd);
                let ok = track.is_finite();
                self.motion = MotionState::ConstantVelocity(ok.then_some(track));
                ok
            }
            MotionModel::ConstantAcceleration => {
                let track = Track::<9>::initialise(&point, t_m, self.clock_s, &self.config, psd);
                let ok = track.is_finite();
                self.motion = MotionState::ConstantAcceleration(ok.then_some(track));
                ok
            }
        };
        if !ok {
            return UpdateReport::rejected(UpdateStatus::NumericalFailure);
        }
        self.ever_initialised = true;
        UpdateReport {
            dof: STEREO_DOF,
            ..UpdateReport::rejected(UpdateStatus::Initialised)
        }
    }

    /// Applies a measurement of the target's orientation from its four marker corners,
    /// triangulated in the left-camera frame (m) and captured at `t_capture_s`, given the
    /// marker model's corners in the target frame (m, same order). Time checks as in
    /// [`Self::update`], with their own ordering.
    ///
    /// The measured `cam_R_target` is the rotation of
    /// `rigid_transform(marker_corners_target, corners_cam)`. Its covariance is propagated to
    /// first order from the corner noise: each corner's triangulation covariance is
    /// `Cᵢ = σ²(JᵢᵀJᵢ)⁻¹` (`Jᵢ` the 4×3 stereo projection Jacobian at the corner, σ =
    /// [`TargetEkfConfig::corner_sigma_px`]); linearising the registration's least squares in a
    /// rotation error `δ` (cam frame) with centred model corners `qᵢ = R(aᵢ − ā)` gives
    /// `δ = M⁻¹ Σ [qᵢ]× nᵢ`, `M = Σ [qᵢ]×ᵀ[qᵢ]×` (the translation decouples because `Σ qᵢ = 0`),
    /// so `Σ_meas = M⁻¹ (Σ [qᵢ]× Cᵢ [qᵢ]×ᵀ) M⁻¹ + σ_floor²·I`. The update gates the NIS against
    /// the 3-dof quantile: a marker whose corners were matched in the wrong order (flipped) is
    /// rejected as [`UpdateStatus::Gated`]. The first accepted measurement, or the first after
    /// [`TargetEkfConfig::lost_after_s`] without one, initialises the orientation.
    pub fn update_orientation(
        &mut self,
        t_capture_s: f64,
        corners_cam: &[Vector3<f64>; 4],
        marker_corners_target: &[Vector3<f64>; 4],
    ) -> UpdateReport {
        let report = self.update_orientation_inner(t_capture_s, corners_cam, marker_corners_target);
        self.orientation_counters.count(report.status);
        report
    }

    #[allow(non_snake_case)] // `cam_R_target`: the project's frame naming.
    fn update_orientation_inner(
        &mut self,
        t_m: f64,
        corners_cam: &[Vector3<f64>; 4],
        marker_corners_target: &[Vector3<f64>; 4],
    ) -> UpdateReport {
        let finite =
            |points: &[Vector3<f64>; 4]| points.iter().all(|p| p.iter().all(|e| e.is_finite()));
        if !(t_m.is_finite() && finite(corners_cam) && finite(marker_corners_target)) {
            return UpdateReport::rejected(UpdateStatus::NonFinite);
        }
        if let Err(status) = self.check_time(t_m, self.orientation_last_evaluated_s) {
            return UpdateReport::rejected(status);
        }
        self.orientation_last_evaluated_s = t_m;
        let latency_s = Some(self.clock_s - t_m);
        let with_latency = |report: UpdateReport| UpdateReport {
            latency_s,
            ..report
        };

        let Ok(fit) = rigid_transform(&marker_corners_target[..], &corners_cam[..]) else {
            return with_latency(UpdateReport::rejected(UpdateStatus::RegistrationFailed));
        };
        let meas_R = fit.b_T_a.rotation;
        let corner_var_px2 = self.config.corner_sigma_px * self.config.corner_sigma_px;
        let Some(cov_geometry) = registration_rotation_covariance(
            &self.rig,
            corners_cam,
            marker_corners_target,
            &meas_R,
            corner_var_px2,
        ) else {
            return with_latency(UpdateReport::rejected(UpdateStatus::BehindCamera));
        };
        let floor = self.config.orientation_sigma_floor_rad;
        let cov_meas = cov_geometry + Matrix3::identity() * (floor * floor);
        if !cov_meas.iter().all(|e| e.is_finite()) {
            return with_latency(UpdateReport::rejected(UpdateStatus::NumericalFailure));
        }

        let restart = self
            .orientation
            .is_none_or(|track| t_m - track.t_s > self.config.lost_after_s);
        let Some(track) = self.orientation.filter(|_| !restart) else {
            self.orientation = Some(OrientationTrack {
                t_s: t_m,
                cam_R_target: meas_R,
                cov_rad2: cov_meas,
            });
            return with_latency(UpdateReport {
                dof: ORIENTATION_DOF,
                ..UpdateReport::rejected(UpdateStatus::Initialised)
            });
        };

        // Random-walk prediction to the capture time (t_m ≥ track.t_s by the ordering check).
        let q = self.config.orientation_random_walk_rad2_s;
        let prior_cov = track.cov_rad2 + Matrix3::identity() * (q * (t_m - track.t_s));
        let innovation = so3::rotation_error(&meas_R, &track.cam_R_target);
        let gate = self.gate_orientation;
        let base = UpdateReport {
            dof: ORIENTATION_DOF,
            gate: Some(gate),
            ..UpdateReport::rejected(UpdateStatus::NumericalFailure)
        };
        let Some(chol) = symmetrised(prior_cov + cov_meas).cholesky() else {
            return with_latency(base);
        };
        let nis = innovation.dot(&chol.solve(&innovation));
        if !nis.is_finite() {
            return with_latency(base);
        }
        let base = UpdateReport {
            nis: Some(nis),
            ..base
        };
        if nis > gate {
            return with_latency(UpdateReport {
                status: UpdateStatus::Gated,
                ..base
            });
        }
        // K = P S⁻¹ (S symmetric, so K = (S⁻¹ P)ᵀ); δ = K y applied on the left (cam frame).
        let gain = chol.solve(&prior_cov).transpose();
        let delta = gain * innovation;
        let i_k = Matrix3::identity() - gain;
        let cov =
            symmetrised(i_k * prior_cov * i_k.transpose() + gain * cov_meas * gain.transpose());
        let cam_R_target = so3::exp(&delta) * track.cam_R_target;
        if !(cov.iter().all(|e| e.is_finite()) && cam_R_target.coords.iter().all(|e| e.is_finite()))
        {
            return with_latency(base);
        }
        self.orientation = Some(OrientationTrack {
            t_s: t_m,
            cam_R_target,
            cov_rad2: cov,
        });
        with_latency(UpdateReport {
            status: UpdateStatus::Accepted,
            ..base
        })
    }

    /// The filtered target at the clock, `None` until a track has started (and after a track
    /// was dropped because its prediction overflowed).
    pub fn estimate(&self) -> Option<TargetEstimate> {
        let parts = match &self.motion {
            MotionState::ConstantVelocity(Some(track)) => track.parts(),
            MotionState::ConstantAcceleration(Some(track)) => track.parts(),
            _ => return None,
        };
        Some(TargetEstimate {
            t_s: self.clock_s,
            p_cam: parts.p_cam,
            v_cam: parts.v_cam,
            a_cam: parts.a_cam,
            cov_p_cam: parts.cov_p_cam,
            cov_v_cam: parts.cov_v_cam,
            cov_pv_cam: parts.cov_pv_cam,
            status: self.status(),
            since_update_s: self.clock_s - self.last_accepted_s,
            since_stereo_update_s: self.clock_s - self.last_stereo_s,
            orientation: self.orientation_estimate(),
        })
    }

    /// The filtered orientation at the clock (random-walk covariance grown to it), `None` until
    /// an orientation measurement was accepted.
    pub fn orientation_estimate(&self) -> Option<OrientationEstimate> {
        let track = self.orientation?;
        let since_update_s = (self.clock_s - track.t_s).max(0.0);
        let q = self.config.orientation_random_walk_rad2_s;
        Some(OrientationEstimate {
            cam_R_target: track.cam_R_target,
            cov_rad2: track.cov_rad2 + Matrix3::identity() * (q * since_update_s),
            status: self.status_since(since_update_s),
            since_update_s,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::chi_square::ln_gamma_half_integer;
    use super::*;

    /// The one-step prediction equals the composition of two (the basis of the latency scheme).
    #[test]
    fn prediction_composes_exactly() {
        for psd in [0.5, 3.0] {
            let mut p = SMatrix::<f64, 9, 9>::identity() * 1e-3;
            p[(0, 3)] = 2e-4;
            p[(3, 0)] = 2e-4;
            let g = Gaussian::<9> {
                t_s: 1.0,
                x: SVector::<f64, 9>::from_fn(|i, _| 0.1 * i as f64 - 0.3),
                p,
            };
            let one = g.predicted(1.05, psd);
            let two = g.predicted(1.02, psd).predicted(1.05, psd);
            assert!((one.x - two.x).amax() < 1e-14);
            assert!((one.p - two.p).amax() < 1e-14, "{}", (one.p - two.p).amax());
        }
    }

    #[test]
    fn ln_gamma_of_half_integers() {
        let cases = [
            (0.5, std::f64::consts::PI.sqrt()),
            (1.0, 1.0),
            (2.5, 1.329_340_388_179_137),
            (5.0, 24.0),
        ];
        for (a, gamma) in cases {
            assert!(
                (ln_gamma_half_integer(a) - f64::ln(gamma)).abs() < 1e-14,
                "a = {a}"
            );
        }
    }
}
