//! The online calibrator: collects pairs frame by frame, estimates `base_T_cam` as soon as the
//! pairs are well conditioned, watches every later frame for consistency with the estimate, and
//! recalibrates when the rig was moved.
//!
//! # States
//!
//! ```text
//!  Uncalibrated ──first pair──► Collecting ──stable estimate──► Calibrated ◄──consistent──┐
//!                                                                  │ inconsistent frame   │
//!                                                                  ▼                      │
//!                                    Recalibrating ◄──k failures── Suspect ───────────────┘
//!                                         │ stable estimate
//!                                         └──────────────────────► Calibrated
//! ```
//!
//! # Residual watch
//!
//! Each frame's corners are predicted from the flange pose (FK at the capture time) and the
//! estimate, and the normalised residual `χ² = rᵀ C⁻¹ r` is formed over the 4·n pixel residuals
//! of its n corners, with `C = σ²I + J Σ Jᵀ`: the pixel noise plus the estimate's own
//! uncertainty (`Σ`, propagated by the prediction Jacobian `J`; without it a good estimate's
//! small, systematic error would look like a moved rig). `σ` is the estimate's
//! [`CalibrationEstimate::sigma_used_px`]. The frame is consistent when `χ²` is below the
//! chi-square quantile of `4n` degrees of freedom at [`CalibratorConfig::false_alarm_probability`]
//! (default 1e-7: over 10 minutes at 30 Hz, noise alone crosses it once in ~500 runs, and
//! `consecutive_failures` crossings in a row essentially never). The first inconsistent frame
//! makes the state `Suspect`; a consistent one brings it back to `Calibrated`;
//! `consecutive_failures` in a row (default 3, so a moved rig is detected within 3 frames) make
//! it `Recalibrating`: the pairs are dropped and collection restarts with the current frame.
//!
//! # When is an estimate good enough to declare Calibrated?
//!
//! A person may carry the rig for seconds, so a fit must not lock onto a half-moved rig. A
//! candidate estimate, computed whenever a pair enters a well-conditioned set, must pass:
//! 1. **Consistent fit**: the robust noise estimate of the fit is at most
//!    [`CalibratorConfig::max_fit_sigma_ratio`] × the configured pixel σ. A rig that moved while
//!    the pairs were taken leaves residuals of many pixels. Otherwise the older half of the
//!    pairs (by capture time) is dropped: the rig may have come to rest during the collection,
//!    and the newer pairs may already be good (dropping every pair instead made a rig carried
//!    for 4 s take twice as long to recalibrate in the tests).
//! 2. **Stability**: the pairs are split at their median capture time and the two halves
//!    estimated separately; their difference must be plausible under the sum of their
//!    covariances (χ²₆ at [`CalibratorConfig::stability_probability`]). This stands for the
//!    suggested "two successive re-estimates agree": successive estimates share most of their
//!    pairs, so their agreement says little and needs new pairs (motion) to be tested at all,
//!    whereas the two halves are independent (the summed covariance is exact) and test directly
//!    whether the rig moved during the collection. Otherwise the older half is dropped.
//! 3. **Precision**: the error with which the candidate's covariance predicts it maps the
//!    workspace box ([`CalibrationEstimate::predicted_error_m`] over
//!    [`CalibratorConfig::workspace`]) is at most [`CalibratorConfig::max_predicted_error_m`]
//!    (2 mm, the recalibration promise). Otherwise nothing is dropped, and the calibrator asks
//!    for exploration ([`OnlineCalibrator::needs_exploration`]) although its pairs are well
//!    conditioned. Where the rig sees the arm so badly that no motion gets there, the refused
//!    candidates stop improving: once [`CalibratorConfig::imprecise_patience_s`] (3 s) went by
//!    without lowering the prediction by [`PRECISION_GAIN`] (5 %), the latest is taken
//!    ([`ReestimationOutcome::ImpreciseCandidate`]). Measured on 81 randomized cells that held
//!    every miss of a 1,000-cell study: with the thinnest spread of 0.08 m as the only
//!    criterion, 11 did not recalibrate to 2 mm within 20 s; with this check and a 0.05 m
//!    floor, 1; with a 1.5 mm limit, 4 (the longer exploration made others late).
//! 4. **Confirmation**: the next [`CalibratorConfig::confirm_frames`] frames (which need not
//!    become pairs, so a still arm confirms too) are consistent with the candidate under the
//!    residual test above. A frame failing it `consecutive_failures` times in a row drops every
//!    pair (the rig is moving now).
//!
//! Once Calibrated, consistent frames keep entering the pair set (when full, replacing the
//! pair whose loss costs least conditioning, see [`PairSet`]) and the estimate is refined every
//! [`CalibratorConfig::refine_every_pairs`] new pairs.
//!
//! Every per-frame call is allocation-free: the pair set, scratch buffers and the transition log
//! are sized at construction; the normal equations and the residual test use fixed-size
//! matrices. Most frames cost tens of microseconds (the residual test and the pair-set update);
//! a frame that triggers a re-estimation costs a full one (see the `calibration` benchmark,
//! about a millisecond for 100 pairs: the estimate and, for a candidate, its two halves).
//!
//! # Re-estimation off the tick
//!
//! A 1 kHz loop cannot afford that millisecond inside its tick. After
//! [`OnlineCalibrator::set_deferred`], a frame that calls for a re-estimation does not run it:
//! the calibrator copies its pairs into a [`ReestimationJob`] (a buffer it allocated once),
//! which the caller takes with [`OnlineCalibrator::take_job`], runs anywhere
//! ([`ReestimationJob::run`], e.g. on a worker thread: the job is `Send` and owns everything it
//! reads) and hands back with [`OnlineCalibrator::adopt`]. Adoption applies the result exactly as
//! the inline path would have at the frame that asked for it (the same candidate, the same
//! pairs dropped), unless the calibrator has since dropped pairs or changed state: then the
//! result no longer describes its pairs and is discarded. One job is out at a time; a frame
//! that calls for another meanwhile is remembered, and the job is re-issued with the pairs of
//! the moment of adoption. When the results are adopted is the caller's choice, and fixes the
//! outcome: a simulation that adopts each job a fixed number of ticks after it was taken is as
//! deterministic as one that runs inline (though not identical to it).

use nalgebra::{Isometry3, SMatrix, SVector};

use super::CalibrationError;
use super::history::JointHistory;
use super::marker::{MAX_MARKER_POINTS, MarkerModel, MarkerObservation};
use super::pairs::{CalibrationPair, Conditioning, PairOutcome, PairSet, PairSetConfig};
use super::solver::{
    self, CalibrationEstimate, Corner, FitStatus, Method, PairCorners, Scratch, SolverConfig,
    TimeWindow, WorkspaceBox,
};
use super::stats::chi2_upper_quantile;
use crate::kinematics::Kinematics;
use crate::robot::RobotModel;
use crate::stereo::StereoRig;

/// Most corners of a frame the residual test uses (the first ones seen): two faces of a marker
/// cube. More add little power to a test of a 6-dof pose and cost a larger factorisation.
const FRAME_TEST_CORNERS: usize = 8;

/// Settings of the [`OnlineCalibrator`]; defaults in [`Default`], checked by
/// [`CalibratorConfig::validate`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibratorConfig {
    /// The estimation settings (pixel σ, Huber threshold, offset).
    pub solver: SolverConfig,
    /// The pair set (capacity, spacing, conditioning thresholds).
    pub pairs: PairSetConfig,
    /// Probability that a consistent frame fails the residual test (per frame). Default 1e-7.
    pub false_alarm_probability: f64,
    /// Inconsistent frames in a row that mean the rig moved. Default 3.
    pub consecutive_failures: usize,
    /// Consistent frames after a candidate estimate before it is declared calibrated.
    /// Default 3.
    pub confirm_frames: usize,
    /// Largest ratio of a fit's robust noise estimate to the configured pixel σ for the fit to
    /// count as consistent. Default 1.5.
    pub max_fit_sigma_ratio: f64,
    /// Probability that the split-half stability test rejects a still rig. Default 1e-3.
    pub stability_probability: f64,
    /// Once calibrated, refine the estimate every this many new pairs. Default 10.
    pub refine_every_pairs: usize,
    /// Transitions kept in the log (the oldest are overwritten). Default 64.
    pub transition_log_capacity: usize,
    /// The region (base frame) over which an estimate must be accurate. Default
    /// [`WorkspaceBox::TX90_FRONT`].
    pub workspace: WorkspaceBox,
    /// Largest [`CalibrationEstimate::predicted_error_m`] over `workspace` (m) for a candidate
    /// to be accepted; a candidate above it is refused as [`ReestimationOutcome::Imprecise`] and
    /// the arm explores on. Default 2 mm; infinity turns the check off.
    pub max_predicted_error_m: f64,
    /// How long (s) the refused candidates may go without lowering their predicted error by
    /// [`PRECISION_GAIN`] before the latest is taken anyway
    /// ([`ReestimationOutcome::ImpreciseCandidate`]): where the rig sees the arm badly, no
    /// motion reaches the limit, and the arm must not explore forever. Default 3 s.
    pub imprecise_patience_s: f64,
}

/// The relative improvement of the predicted error (5 %) that counts as exploration still
/// making a refused candidate better ([`CalibratorConfig::imprecise_patience_s`]).
pub const PRECISION_GAIN: f64 = 0.05;

/// The refused candidates of a collection.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Imprecision {
    /// Predicted error of the latest (m).
    last_m: f64,
    /// The lowest, and the capture time of the frame that asked for it (s).
    best_m: f64,
    best_s: f64,
}

impl Default for CalibratorConfig {
    fn default() -> Self {
        Self {
            solver: SolverConfig::default(),
            pairs: PairSetConfig::default(),
            false_alarm_probability: 1e-7,
            consecutive_failures: 3,
            confirm_frames: 3,
            max_fit_sigma_ratio: 1.5,
            stability_probability: 1e-3,
            refine_every_pairs: 10,
            transition_log_capacity: 64,
            workspace: WorkspaceBox::TX90_FRONT,
            max_predicted_error_m: 2e-3,
            imprecise_patience_s: 3.0,
        }
    }
}

impl CalibratorConfig {
    /// Checks every field; the error names the first bad one.
    ///
    /// # Errors
    /// [`CalibrationError::InvalidSetting`].
    pub fn validate(&self) -> Result<(), CalibrationError> {
        self.solver.validate()?;
        self.pairs.validate()?;
        for (name, value) in [
            ("false_alarm_probability", self.false_alarm_probability),
            ("stability_probability", self.stability_probability),
        ] {
            if !(1e-15..=0.5).contains(&value) {
                return Err(CalibrationError::InvalidSetting {
                    name,
                    value,
                    requirement: "in [1e-15, 0.5]",
                });
            }
        }
        self.workspace.validate("workspace")?;
        let e = self.max_predicted_error_m;
        if e.is_nan() || e <= 0.0 {
            return Err(CalibrationError::InvalidSetting {
                name: "max_predicted_error_m",
                value: e,
                requirement: "positive (infinity: no check)",
            });
        }
        let p = self.imprecise_patience_s;
        if p.is_nan() || p < 0.0 {
            return Err(CalibrationError::InvalidSetting {
                name: "imprecise_patience_s",
                value: p,
                requirement: ">= 0 (infinity: wait for the precision)",
            });
        }
        let r = self.max_fit_sigma_ratio;
        if !(r.is_finite() && r >= 1.0) {
            return Err(CalibrationError::InvalidSetting {
                name: "max_fit_sigma_ratio",
                value: r,
                requirement: "finite and >= 1",
            });
        }
        super::check_count(
            "consecutive_failures",
            self.consecutive_failures,
            1,
            "at least 1",
        )?;
        super::check_count("confirm_frames", self.confirm_frames, 1, "at least 1")?;
        super::check_count(
            "refine_every_pairs",
            self.refine_every_pairs,
            1,
            "at least 1",
        )?;
        super::check_count(
            "transition_log_capacity",
            self.transition_log_capacity,
            1,
            "at least 1",
        )
    }
}

/// The calibrator's state.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum CalibrationState {
    /// No pair yet.
    Uncalibrated,
    /// Collecting pairs for the first estimate.
    Collecting,
    /// An estimate is valid and the frames agree with it.
    Calibrated,
    /// The last frame(s) disagreed with the estimate; still used, under watch.
    Suspect,
    /// The rig moved: old pairs dropped, collecting anew.
    Recalibrating,
}

impl std::fmt::Display for CalibrationState {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            Self::Uncalibrated => "uncalibrated",
            Self::Collecting => "collecting",
            Self::Calibrated => "calibrated",
            Self::Suspect => "suspect",
            Self::Recalibrating => "recalibrating",
        })
    }
}

/// A state change, at the capture time of the frame that caused it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Transition {
    /// Capture time of the frame (s), or the time given to [`OnlineCalibrator::reset`].
    pub t_s: f64,
    /// State before.
    pub from: CalibrationState,
    /// State after.
    pub to: CalibrationState,
}

/// The residual test of one frame (see the module docs).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameTest {
    /// `χ² = rᵀ C⁻¹ r` (dimensionless); infinite if an observed corner is predicted behind a
    /// camera.
    pub statistic: f64,
    /// Degrees of freedom, 4 per corner.
    pub dof: usize,
    /// The chi-square quantile it was compared with.
    pub threshold: f64,
    /// `statistic ≤ threshold`.
    pub consistent: bool,
}

/// What a re-estimation did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ReestimationOutcome {
    /// Collecting: a consistent, stable candidate now awaits its confirmation frames.
    Candidate,
    /// Calibrated: the estimate was replaced by the refined one.
    Refined,
    /// The fit's robust noise estimate (px) was too large. Collecting: the older half of the
    /// pairs dropped; calibrated: the refined estimate discarded, the old one kept.
    FitInconsistent {
        /// Robust noise estimate of the fit (px).
        robust_sigma_px: f64,
    },
    /// The two halves of the pairs (split by capture time) disagree: the older half dropped.
    Unstable {
        /// Squared Mahalanobis distance between the halves' estimates (χ²₆ under stability).
        mahalanobis_sq: f64,
    },
    /// Collecting: the candidate is consistent and stable but would map the workspace less
    /// accurately than [`CalibratorConfig::max_predicted_error_m`]: refused, nothing dropped,
    /// and the calibrator asks for exploration until a candidate is precise enough.
    Imprecise {
        /// Its [`CalibrationEstimate::predicted_error_m`] (m).
        predicted_error_m: f64,
    },
    /// Collecting: as [`Self::Imprecise`], but exploring has not lowered the predicted error
    /// by [`PRECISION_GAIN`] for [`CalibratorConfig::imprecise_patience_s`]: the best estimate
    /// this rig and motion give, now a candidate awaiting its confirmation frames.
    ImpreciseCandidate {
        /// Its [`CalibrationEstimate::predicted_error_m`] (m).
        predicted_error_m: f64,
    },
    /// No estimate could be computed (status given); nothing dropped.
    Failed(FitStatus),
}

/// What one call to [`OnlineCalibrator::observe`] did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct CalibrationUpdate {
    /// State after the frame.
    pub state: CalibrationState,
    /// The (last) transition this frame caused, if any.
    pub transition: Option<Transition>,
    /// The residual test against the estimate (or the candidate), if there was one.
    pub frame_test: Option<FrameTest>,
    /// What happened to the frame as a pair.
    pub pair: PairOutcome,
    /// Whether and how a re-estimation ran.
    pub reestimation: Option<ReestimationOutcome>,
    /// Conditioning of the pair set after the frame.
    pub conditioning: Conditioning,
}

/// The heavy half of the calibrator: what a re-estimation reads besides the pairs, and its
/// scratch buffers. The calibrator runs it inline, or a [`ReestimationJob`] carries a copy.
#[derive(Debug, Clone)]
struct Estimator {
    rig: StereoRig,
    marker: MarkerModel,
    config: CalibratorConfig,
    stability_threshold: f64,
    scratch: Scratch,
}

/// What a re-estimation found, before it is applied to the calibrator.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Verdict {
    Candidate(CalibrationEstimate),
    /// Collecting: the fit was inconsistent or unstable; the pairs up to `t_split` go.
    DropOlder {
        outcome: ReestimationOutcome,
        t_split: f64,
    },
    Refined(CalibrationEstimate),
    /// Collecting: consistent and stable, but above the precision limit.
    Imprecise {
        estimate: CalibrationEstimate,
        predicted_error_m: f64,
    },
    /// Nothing changes (a failed fit, a rejected refinement).
    Keep(ReestimationOutcome),
}

/// Which re-estimation a job runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum JobKind {
    /// Collecting: a candidate with the consistency and stability checks.
    Candidate,
    /// Calibrated: a refinement of the estimate.
    Refine,
}

impl Estimator {
    /// With scratch buffers for a full pair set (built, not cloned: a cloned `Vec` keeps its
    /// length, not its capacity, and would allocate in the first re-estimation).
    fn new(
        rig: StereoRig,
        marker: MarkerModel,
        config: CalibratorConfig,
        stability_threshold: f64,
    ) -> Self {
        Self {
            rig,
            marker,
            config,
            stability_threshold,
            scratch: Scratch::with_capacity(config.pairs.capacity * MAX_MARKER_POINTS),
        }
    }

    fn run(
        &mut self,
        kind: JobKind,
        pairs: &[CalibrationPair],
        conditioning: &Conditioning,
    ) -> Verdict {
        match kind {
            JobKind::Candidate => self.candidate(pairs, conditioning),
            JobKind::Refine => self.refine(pairs, conditioning),
        }
    }

    /// Estimates from all pairs and runs the consistency and stability checks.
    fn candidate(&mut self, pairs: &[CalibrationPair], conditioning: &Conditioning) -> Verdict {
        let estimate = match self.estimate_window(pairs, conditioning, TimeWindow::All) {
            Ok(e) => e,
            Err(status) => return Verdict::Keep(ReestimationOutcome::Failed(status)),
        };
        let Some(t_split) = self.scratch.median(pairs.iter().map(CalibrationPair::t_s)) else {
            return Verdict::Keep(ReestimationOutcome::Failed(FitStatus::TooFewPoints {
                usable: 0,
            }));
        };
        let limit = self.config.max_fit_sigma_ratio * self.config.solver.pixel_sigma_px;
        // NaN-safe: a NaN noise estimate is inconsistent too.
        if estimate.robust_sigma_px.is_nan() || estimate.robust_sigma_px > limit {
            return Verdict::DropOlder {
                outcome: ReestimationOutcome::FitInconsistent {
                    robust_sigma_px: estimate.robust_sigma_px,
                },
                t_split,
            };
        }
        let mahalanobis_sq = self.split_half_distance(pairs, &estimate, t_split);
        if mahalanobis_sq.is_nan() || mahalanobis_sq > self.stability_threshold {
            return Verdict::DropOlder {
                outcome: ReestimationOutcome::Unstable { mahalanobis_sq },
                t_split,
            };
        }
        let predicted_error_m = estimate.predicted_error_m(&self.config.workspace);
        // NaN-safe: an estimate whose precision cannot be told is not precise.
        if predicted_error_m.is_nan() || predicted_error_m > self.config.max_predicted_error_m {
            return Verdict::Imprecise {
                estimate,
                predicted_error_m,
            };
        }
        Verdict::Candidate(estimate)
    }

    /// Calibrated: refine from all pairs; the old estimate stays unless the new fit is
    /// consistent.
    fn refine(&mut self, pairs: &[CalibrationPair], conditioning: &Conditioning) -> Verdict {
        match self.estimate_window(pairs, conditioning, TimeWindow::All) {
            Err(status) => Verdict::Keep(ReestimationOutcome::Failed(status)),
            Ok(e) => {
                let limit = self.config.max_fit_sigma_ratio * self.config.solver.pixel_sigma_px;
                if e.robust_sigma_px <= limit {
                    Verdict::Refined(e)
                } else {
                    Verdict::Keep(ReestimationOutcome::FitInconsistent {
                        robust_sigma_px: e.robust_sigma_px,
                    })
                }
            }
        }
    }

    fn estimate_window(
        &mut self,
        pairs: &[CalibrationPair],
        conditioning: &Conditioning,
        window: TimeWindow,
    ) -> Result<CalibrationEstimate, FitStatus> {
        let src = PairCorners {
            pairs,
            marker: &self.marker,
            window,
        };
        solver::estimate(
            &self.rig,
            &src,
            Method::MaximumLikelihood,
            &self.config.solver,
            conditioning,
            &mut self.scratch,
        )
    }

    /// Squared Mahalanobis distance between the pose estimates of the pairs captured up to
    /// `t_split` and after it (offset held at the full estimate's), infinite if a half cannot be
    /// estimated.
    fn split_half_distance(
        &mut self,
        pairs: &[CalibrationPair],
        full: &CalibrationEstimate,
        t_split: f64,
    ) -> f64 {
        let mut halves = [None, None];
        for (half, window) in halves
            .iter_mut()
            .zip([TimeWindow::UpTo(t_split), TimeWindow::After(t_split)])
        {
            let src = PairCorners {
                pairs,
                marker: &self.marker,
                window,
            };
            *half = solver::refine(
                &self.rig,
                &src,
                &full.base_T_cam,
                &full.offset_flange,
                false,
                &self.config.solver,
                &mut self.scratch,
            );
        }
        let [Some(a), Some(b)] = halves else {
            return f64::INFINITY;
        };
        let d = solver::pose_difference(&a.base_T_cam, &b.base_T_cam);
        let cov = a.covariance.fixed_view::<6, 6>(0, 0) + b.covariance.fixed_view::<6, 6>(0, 0);
        match cov.cholesky() {
            Some(chol) => d.dot(&chol.solve(&d)),
            None => f64::INFINITY,
        }
    }
}

/// A re-estimation handed out by a deferring calibrator (see the module docs): a copy of the
/// pairs and of everything the estimation reads, so that it can run on another thread while
/// the calibrator goes on. Run it once with [`Self::run`], then give it back with
/// [`OnlineCalibrator::adopt`]; the calibrator reuses its buffers for the next one.
#[derive(Debug, Clone)]
pub struct ReestimationJob {
    kind: JobKind,
    /// The calibrator's generation when the job was filled: a result of an older one is stale.
    generation: u64,
    /// Capture time of the frame that asked for it (s).
    t_s: f64,
    estimator: Estimator,
    pairs: Vec<CalibrationPair>,
    conditioning: Conditioning,
    verdict: Option<Verdict>,
}

impl ReestimationJob {
    /// Runs the re-estimation (about a millisecond at 100 pairs; allocation-free). A second
    /// call does nothing.
    pub fn run(&mut self) {
        if self.verdict.is_none() {
            self.verdict = Some(
                self.estimator
                    .run(self.kind, &self.pairs, &self.conditioning),
            );
        }
    }

    /// Whether [`Self::run`] has run.
    pub fn is_done(&self) -> bool {
        self.verdict.is_some()
    }

    /// Capture time of the frame that asked for the re-estimation (s).
    pub fn t_s(&self) -> f64 {
        self.t_s
    }

    /// Pairs it estimates from.
    pub fn pairs(&self) -> usize {
        self.pairs.len()
    }
}

/// What [`OnlineCalibrator::adopt`] did with a job.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Adoption {
    /// Its result was applied, as the inline path would have applied it.
    Applied(ReestimationOutcome),
    /// The calibrator dropped pairs or changed state since the job was filled: discarded.
    Stale,
    /// The job had not been run: discarded (run it before handing it back).
    NotRun,
    /// Not this calibrator's job (a different pair capacity or none was out): kept neither.
    Foreign,
}

/// Online calibration of `base_T_cam`; see the module docs.
#[derive(Debug, Clone)]
pub struct OnlineCalibrator {
    estimator: Estimator,
    kinematics: Kinematics,
    q: Vec<f64>,
    pairs: PairSet,
    state: CalibrationState,
    state_since_s: f64,
    estimate: Option<CalibrationEstimate>,
    candidate: Option<CalibrationEstimate>,
    confirmations: usize,
    failures: usize,
    pairs_since_estimate: usize,
    /// Collecting: the candidates refused as imprecise, until one is accepted or the pairs are
    /// dropped.
    imprecise: Option<Imprecision>,
    /// Frame-test thresholds by number of corners (index 0 unused).
    frame_thresholds: [f64; FRAME_TEST_CORNERS + 1],
    log: Vec<Transition>,
    log_head: usize,
    transitions_total: usize,
    /// Re-estimations are handed out as jobs instead of run in `observe`.
    deferred: bool,
    /// The job buffer while it is here (`None` while it is out).
    job: Option<Box<ReestimationJob>>,
    /// The buffer holds a filled job awaiting `take_job`.
    job_ready: bool,
    /// A re-estimation asked for while the job was out, and the capture time of the frame.
    job_pending: Option<(JobKind, f64)>,
    /// Counts every pair drop and state change: a job filled before one is stale.
    generation: u64,
}

impl OnlineCalibrator {
    /// A calibrator for `rig` and `marker` on the robot `model` (whose tip link is the flange),
    /// in state `Uncalibrated`. Allocates every buffer it will use.
    ///
    /// # Errors
    /// As [`CalibratorConfig::validate`].
    pub fn new(
        rig: StereoRig,
        marker: MarkerModel,
        model: &RobotModel,
        config: CalibratorConfig,
    ) -> Result<Self, CalibrationError> {
        config.validate()?;
        let quantile = |p: f64, dof: usize| {
            chi2_upper_quantile(p, dof).ok_or(CalibrationError::InvalidSetting {
                name: "false_alarm_probability",
                value: p,
                requirement: "a probability with a finite chi-square quantile",
            })
        };
        let mut frame_thresholds = [f64::INFINITY; FRAME_TEST_CORNERS + 1];
        for (n, t) in frame_thresholds.iter_mut().enumerate().skip(1) {
            *t = quantile(config.false_alarm_probability, 4 * n)?;
        }
        let stability_threshold = quantile(config.stability_probability, 6)?;
        let estimator = Estimator::new(rig, marker, config, stability_threshold);
        let pairs = PairSet::new(config.pairs, &marker)?;
        let job = Box::new(ReestimationJob {
            kind: JobKind::Candidate,
            generation: 0,
            t_s: f64::NAN,
            estimator: Estimator::new(rig, marker, config, stability_threshold),
            pairs: Vec::with_capacity(config.pairs.capacity),
            conditioning: *pairs.conditioning(),
            verdict: None,
        });
        Ok(Self {
            estimator,
            kinematics: Kinematics::new(model),
            q: vec![0.0; model.dof()],
            pairs,
            state: CalibrationState::Uncalibrated,
            state_since_s: f64::NEG_INFINITY,
            estimate: None,
            candidate: None,
            confirmations: 0,
            failures: 0,
            pairs_since_estimate: 0,
            imprecise: None,
            frame_thresholds,
            log: Vec::with_capacity(config.transition_log_capacity),
            log_head: 0,
            transitions_total: 0,
            deferred: false,
            job: Some(job),
            job_ready: false,
            job_pending: None,
            generation: 0,
        })
    }

    /// The settings.
    pub fn config(&self) -> &CalibratorConfig {
        &self.estimator.config
    }

    /// Hand re-estimations out as [`ReestimationJob`]s (`true`) or run them inside
    /// [`Self::observe`] (`false`, the default). See the module docs.
    pub fn set_deferred(&mut self, deferred: bool) {
        self.deferred = deferred;
    }

    /// Whether re-estimations are handed out as jobs.
    pub fn is_deferred(&self) -> bool {
        self.deferred
    }

    /// The re-estimation a frame asked for, if one awaits: run it and give it back with
    /// [`Self::adopt`]. Until then no other is handed out (a lost job ends re-estimation until
    /// [`Self::set_deferred`]`(false)`).
    pub fn take_job(&mut self) -> Option<Box<ReestimationJob>> {
        if !self.job_ready {
            return None;
        }
        self.job_ready = false;
        self.job.take()
    }

    /// Whether a job is out (taken and not yet adopted).
    pub fn job_out(&self) -> bool {
        self.job.is_none()
    }

    /// Applies a job's result (see the module docs) and keeps its buffers for the next one; if
    /// a frame asked for another re-estimation meanwhile, it is filled now (take it with
    /// [`Self::take_job`]). Allocation-free.
    pub fn adopt(&mut self, job: Box<ReestimationJob>) -> Adoption {
        if self.job.is_some() || job.pairs.capacity() != self.estimator.config.pairs.capacity {
            return Adoption::Foreign;
        }
        let (verdict, t_s) = (job.verdict, job.t_s);
        let current = job.generation == self.generation;
        self.job = Some(job);
        let adoption = match verdict {
            None => Adoption::NotRun,
            Some(_) if !current => Adoption::Stale,
            Some(v) => Adoption::Applied(self.apply(v, t_s)),
        };
        if let Some((kind, t_s)) = self.job_pending.take()
            && self.wants(kind)
        {
            self.issue(kind, t_s);
        }
        adoption
    }

    /// The current state.
    pub fn state(&self) -> CalibrationState {
        self.state
    }

    /// Time (s) of the transition into the current state (−∞ before the first one).
    pub fn state_since_s(&self) -> f64 {
        self.state_since_s
    }

    /// The logged transitions, oldest first (at most `transition_log_capacity`).
    pub fn transitions(&self) -> impl Iterator<Item = &Transition> {
        let (newer, older) = self.log.split_at(self.log_head.min(self.log.len()));
        older.iter().chain(newer)
    }

    /// Number of transitions since construction (including those overwritten in the log).
    pub fn transitions_total(&self) -> usize {
        self.transitions_total
    }

    /// The valid estimate: `Some` in `Calibrated` and `Suspect`, `None` otherwise.
    pub fn estimate(&self) -> Option<&CalibrationEstimate> {
        self.estimate.as_ref()
    }

    /// The candidate awaiting confirmation while collecting, if any.
    pub fn candidate(&self) -> Option<&CalibrationEstimate> {
        self.candidate.as_ref()
    }

    /// The pair set.
    pub fn pairs(&self) -> &PairSet {
        &self.pairs
    }

    /// Conditioning of the pair set.
    pub fn conditioning(&self) -> &Conditioning {
        self.pairs.conditioning()
    }

    /// Whether the arm should make an exploratory motion: the calibrator is collecting and its
    /// pairs are not yet well conditioned, or the last candidate was refused as imprecise.
    pub fn needs_exploration(&self) -> bool {
        matches!(
            self.state,
            CalibrationState::Uncalibrated
                | CalibrationState::Collecting
                | CalibrationState::Recalibrating
        ) && (!self.pairs.conditioning().well_conditioned || self.imprecise.is_some())
    }

    /// Collecting: the predicted workspace error (m) of the last candidate refused as
    /// [`ReestimationOutcome::Imprecise`], until a candidate is accepted or the pairs are
    /// dropped.
    pub fn imprecise_candidate_m(&self) -> Option<f64> {
        self.imprecise.map(|i| i.last_m)
    }

    /// Forgets everything and returns to `Uncalibrated` (logged at `t_s`).
    pub fn reset(&mut self, t_s: f64) {
        self.restart();
        if self.state != CalibrationState::Uncalibrated {
            self.set_state(t_s, CalibrationState::Uncalibrated);
        }
    }

    /// Processes one camera frame: the flange pose is the forward kinematics of `model` (the one
    /// given to [`Self::new`]) at the joint state interpolated from `history` at the frame's
    /// capture time. Allocation-free.
    ///
    /// # Errors
    /// [`CalibrationError::LengthMismatch`] if `model` is not the calibrator's; as
    /// [`JointHistory::sample`] (e.g. the capture time is not covered by the history); as
    /// [`Self::observe_pose`].
    pub fn observe(
        &mut self,
        model: &RobotModel,
        history: &JointHistory,
        observation: &MarkerObservation,
    ) -> Result<CalibrationUpdate, CalibrationError> {
        if model.dof() != self.q.len() || model.links().len() != self.kinematics.link_poses().len()
        {
            return Err(CalibrationError::LengthMismatch {
                what: "robot model coordinates",
                got: model.dof(),
                expected: self.q.len(),
            });
        }
        history.sample(observation.t_capture_s(), &mut self.q)?;
        self.kinematics.forward(model, &self.q)?;
        let base_T_flange = *self.kinematics.tip_pose();
        self.observe_pose(&base_T_flange, observation)
    }

    /// Processes one camera frame with the flange pose at its capture time given directly.
    /// Allocation-free.
    ///
    /// # Errors
    /// [`CalibrationError::NonFinitePose`], [`CalibrationError::CornerOutsideMarker`].
    pub fn observe_pose(
        &mut self,
        base_T_flange: &Isometry3<f64>,
        observation: &MarkerObservation,
    ) -> Result<CalibrationUpdate, CalibrationError> {
        let pair = CalibrationPair::new(*base_T_flange, *observation)?;
        let end = observation.highest_corner_end();
        let count = self.estimator.marker.len();
        if end > count {
            return Err(CalibrationError::CornerOutsideMarker {
                index: end - 1,
                count,
            });
        }
        let mut update = CalibrationUpdate {
            state: self.state,
            transition: None,
            frame_test: None,
            pair: PairOutcome::NotOffered,
            reestimation: None,
            conditioning: *self.pairs.conditioning(),
        };
        if observation.corner_count() == 0 {
            update.pair = PairOutcome::NoCorners;
            return Ok(update);
        }
        match self.state {
            CalibrationState::Calibrated | CalibrationState::Suspect => {
                self.watch(&pair, &mut update);
            }
            _ => self.collect(&pair, &mut update),
        }
        update.state = self.state;
        update.conditioning = *self.pairs.conditioning();
        Ok(update)
    }

    /// Calibrated or Suspect: test the frame, refine, or detect a moved rig.
    fn watch(&mut self, pair: &CalibrationPair, update: &mut CalibrationUpdate) {
        let t_s = pair.t_s();
        let Some(estimate) = self.estimate else {
            // Unreachable by construction (these states always hold an estimate); recover.
            self.restart();
            self.transition(t_s, CalibrationState::Recalibrating, update);
            return;
        };
        let test = self.frame_test(&estimate, pair);
        update.frame_test = Some(test);
        if test.consistent {
            self.failures = 0;
            if self.state == CalibrationState::Suspect {
                self.transition(t_s, CalibrationState::Calibrated, update);
            }
            update.pair = self.pairs.offer(*pair);
            if update.pair.entered() {
                self.pairs_since_estimate += 1;
                if self.pairs_since_estimate >= self.estimator.config.refine_every_pairs {
                    self.pairs_since_estimate = 0;
                    update.reestimation = self.reestimate(JobKind::Refine, t_s);
                }
            }
            return;
        }
        self.failures += 1;
        if self.state == CalibrationState::Calibrated {
            self.transition(t_s, CalibrationState::Suspect, update);
        }
        if self.failures >= self.estimator.config.consecutive_failures {
            self.transition(t_s, CalibrationState::Recalibrating, update);
            self.restart();
            // This frame already shows the rig where it is now: collection starts with it.
            update.pair = self.pairs.offer(*pair);
        }
    }

    /// Uncalibrated, Collecting or Recalibrating: confirm the candidate, add the pair,
    /// re-estimate.
    fn collect(&mut self, pair: &CalibrationPair, update: &mut CalibrationUpdate) {
        let t_s = pair.t_s();
        if let Some(candidate) = self.candidate {
            let test = self.frame_test(&candidate, pair);
            update.frame_test = Some(test);
            if test.consistent {
                self.confirmations += 1;
                self.failures = 0;
            } else {
                self.confirmations = 0;
                self.failures += 1;
                if self.failures < self.estimator.config.consecutive_failures {
                    // Not evidence enough to drop the pairs, nor a frame to add to them.
                    return;
                }
                // The rig moved since the pairs were taken, or is moving: start over.
                self.pairs.clear();
                self.generation += 1;
                self.candidate = None;
                self.imprecise = None;
                self.failures = 0;
            }
        }
        update.pair = self.pairs.offer(*pair);
        if update.pair.entered() && self.state == CalibrationState::Uncalibrated {
            self.transition(t_s, CalibrationState::Collecting, update);
        }
        if update.pair.entered() && self.pairs.conditioning().well_conditioned {
            update.reestimation = self.reestimate(JobKind::Candidate, t_s);
        }
        if self.candidate.is_some() && self.confirmations >= self.estimator.config.confirm_frames {
            self.estimate = self.candidate.take();
            self.confirmations = 0;
            self.failures = 0;
            self.pairs_since_estimate = 0;
            self.imprecise = None;
            self.transition(t_s, CalibrationState::Calibrated, update);
        }
    }

    /// A re-estimation the frame at `t_s` asks for: run now (inline), or filled into the job
    /// buffer (deferred; `None`, the result comes with [`Self::adopt`]).
    fn reestimate(&mut self, kind: JobKind, t_s: f64) -> Option<ReestimationOutcome> {
        if self.deferred {
            self.issue(kind, t_s);
            return None;
        }
        let verdict = self
            .estimator
            .run(kind, self.pairs.pairs(), self.pairs.conditioning());
        Some(self.apply(verdict, t_s))
    }

    /// Whether a re-estimation of `kind` still makes sense now.
    fn wants(&self, kind: JobKind) -> bool {
        match kind {
            JobKind::Candidate => {
                matches!(
                    self.state,
                    CalibrationState::Uncalibrated
                        | CalibrationState::Collecting
                        | CalibrationState::Recalibrating
                ) && self.pairs.conditioning().well_conditioned
            }
            JobKind::Refine => matches!(
                self.state,
                CalibrationState::Calibrated | CalibrationState::Suspect
            ),
        }
    }

    /// Fills the job buffer with the pairs as they are now (or remembers the request while the
    /// job is out).
    fn issue(&mut self, kind: JobKind, t_s: f64) {
        let Some(job) = self.job.as_mut() else {
            self.job_pending = Some((kind, t_s));
            return;
        };
        job.kind = kind;
        job.generation = self.generation;
        job.t_s = t_s;
        job.pairs.clear();
        job.pairs.extend_from_slice(self.pairs.pairs());
        job.conditioning = *self.pairs.conditioning();
        job.verdict = None;
        self.job_ready = true;
    }

    /// Applies the verdict of the re-estimation the frame at `t_s` asked for.
    fn apply(&mut self, verdict: Verdict, t_s: f64) -> ReestimationOutcome {
        match verdict {
            Verdict::Candidate(estimate) => {
                self.hold_candidate(estimate);
                ReestimationOutcome::Candidate
            }
            // A candidate awaiting its confirmation stays: a later fit on a few more pairs
            // that lands above the limit says nothing against it.
            Verdict::Imprecise {
                predicted_error_m, ..
            } if self.candidate.is_some() => ReestimationOutcome::Imprecise { predicted_error_m },
            Verdict::Imprecise {
                estimate,
                predicted_error_m,
            } => {
                let i = self.imprecise.get_or_insert(Imprecision {
                    last_m: predicted_error_m,
                    best_m: predicted_error_m,
                    best_s: t_s,
                });
                i.last_m = predicted_error_m;
                if predicted_error_m < (1.0 - PRECISION_GAIN) * i.best_m {
                    i.best_m = predicted_error_m;
                    i.best_s = t_s;
                }
                if t_s - i.best_s < self.estimator.config.imprecise_patience_s {
                    return ReestimationOutcome::Imprecise { predicted_error_m };
                }
                // Exploring no longer improves it: the best this rig and pattern give.
                self.hold_candidate(estimate);
                ReestimationOutcome::ImpreciseCandidate { predicted_error_m }
            }
            Verdict::DropOlder { outcome, t_split } => {
                self.drop_candidate();
                self.pairs.retain_after(t_split);
                self.generation += 1;
                outcome
            }
            Verdict::Refined(estimate) => {
                self.estimate = Some(estimate);
                ReestimationOutcome::Refined
            }
            Verdict::Keep(outcome) => outcome,
        }
    }

    /// The residual test of a frame against an estimate (see the module docs).
    fn frame_test(&self, estimate: &CalibrationEstimate, pair: &CalibrationPair) -> FrameTest {
        const N: usize = 4 * FRAME_TEST_CORNERS;
        let mut r = SVector::<f64, N>::zeros();
        let mut jac = SMatrix::<f64, N, 9>::zeros();
        let mut n = 0usize;
        let mut behind = false;
        let corners = pair.observation().corners();
        let (rig, marker) = (&self.estimator.rig, &self.estimator.marker);
        for (obs, p_flange) in corners.iter().zip(marker.points_flange()) {
            let Some(obs) = obs else { continue };
            let corner = Corner {
                base_T_flange: pair.base_T_flange(),
                p_flange: *p_flange,
                offset_applies: true,
                obs,
            };
            match solver::predict(rig, &estimate.base_T_cam, &estimate.offset_flange, &corner) {
                Some((rk, jk)) => {
                    r.fixed_rows_mut::<4>(4 * n).copy_from(&rk);
                    jac.fixed_view_mut::<4, 9>(4 * n, 0).copy_from(&jk);
                    n += 1;
                    if n == FRAME_TEST_CORNERS {
                        break;
                    }
                }
                None => behind = true,
            }
        }
        let threshold = self
            .frame_thresholds
            .get(n)
            .copied()
            .unwrap_or(f64::INFINITY);
        let sigma2 = estimate.sigma_used_px * estimate.sigma_used_px;
        let c =
            SMatrix::<f64, N, N>::identity() * sigma2 + jac * estimate.covariance * jac.transpose();
        let statistic = if behind || n == 0 {
            f64::INFINITY
        } else {
            match c.cholesky() {
                Some(chol) => r.dot(&chol.solve(&r)),
                None => f64::INFINITY,
            }
        };
        FrameTest {
            statistic,
            dof: 4 * n,
            threshold,
            consistent: statistic <= threshold,
        }
    }

    /// `estimate` becomes the candidate awaiting its confirmation frames (a new one starts the
    /// count; a newer fit of a waiting one keeps it).
    fn hold_candidate(&mut self, estimate: CalibrationEstimate) {
        if self.candidate.is_none() {
            self.confirmations = 0;
        }
        self.candidate = Some(estimate);
        self.imprecise = None;
    }

    fn drop_candidate(&mut self) {
        self.candidate = None;
        self.confirmations = 0;
    }

    /// Drops pairs, estimate and candidate (not the state or the log).
    fn restart(&mut self) {
        self.pairs.clear();
        self.generation += 1;
        self.job_pending = None;
        self.job_ready = false;
        self.estimate = None;
        self.candidate = None;
        self.confirmations = 0;
        self.failures = 0;
        self.pairs_since_estimate = 0;
        self.imprecise = None;
    }

    fn transition(&mut self, t_s: f64, to: CalibrationState, update: &mut CalibrationUpdate) {
        if let Some(t) = self.set_state(t_s, to) {
            update.transition = Some(t);
        }
    }

    fn set_state(&mut self, t_s: f64, to: CalibrationState) -> Option<Transition> {
        if to == self.state {
            return None;
        }
        let t = Transition {
            t_s,
            from: self.state,
            to,
        };
        // Between Calibrated and Suspect the pairs and the estimate stay: a refinement still
        // describes them. Every other change makes a job in flight stale.
        let watching = |s| matches!(s, CalibrationState::Calibrated | CalibrationState::Suspect);
        if !(watching(self.state) && watching(to)) {
            self.generation += 1;
        }
        self.state = to;
        self.state_since_s = t_s;
        let capacity = self.estimator.config.transition_log_capacity;
        if self.log.len() < capacity {
            self.log.push(t);
        } else if let Some(slot) = self.log.get_mut(self.log_head) {
            *slot = t;
            self.log_head = (self.log_head + 1) % capacity;
        }
        self.transitions_total += 1;
        Some(t)
    }
}
