//! Damped-least-squares inverse kinematics: a full pose solve and a single differential step.
//!
//! Both share one linear core. With the task error `e = [p* − p; log(R*·Rᵀ)]` (base frame, the
//! rotation part a rotation vector, see [`crate::so3`]) and the base-frame Jacobian `J`, the
//! weighted DLS step minimises `‖S(J·Δq − e)‖² + λ²‖Δq‖²`, with `S = diag(√w_p·I₃, √w_r·I₃)`:
//!
//! `Δq = J_wᵀ (J_w J_wᵀ + λ² I)⁻¹ e_w`, with `J_w = S·J`, `e_w = S·e`
//! (or `(J_wᵀJ_w + λ²I)⁻¹ J_wᵀ e_w` for chains with fewer than 6 joints).
//!
//! The damping grows as the smallest singular value σ_min of `J_w` falls below a threshold ε
//! (Chiaverini's rule): `λ² = λ_max² (1 − (σ_min/ε)²)` for σ_min < ε, else 0. So far from
//! singularities the step is the exact Gauss–Newton step (fast convergence), and near them it is
//! bounded. σ_min is estimated every step by a few warm-started inverse iterations on
//! `J_w J_wᵀ` (its Rayleigh quotient is never below the true σ_min²).
//!
//! Joint limits are respected by projection: every iterate is clamped into the limits, so no `q`
//! that leaves a solver is ever outside them.

use crate::kinematics::{KinematicsError, check_q};
use crate::{kinematics::Kinematics, robot::RobotModel, so3};
use nalgebra::{Isometry3, Matrix6, Matrix6xX, Vector3, Vector6};
use thiserror::Error;

/// Bad input to an IK function (an outcome such as "not converged" is a status, not an error).
#[derive(Debug, Error, Clone, PartialEq)]
pub enum IkError {
    /// The seed or current configuration is unusable.
    #[error("configuration: {0}")]
    Configuration(#[from] KinematicsError),
    /// The target pose holds NaN or infinity.
    #[error("target pose is not finite")]
    NonFiniteTarget,
    /// The desired twist holds NaN or infinity.
    #[error("twist[{index}] = {value} is not finite")]
    NonFiniteTwist {
        /// Offending component.
        index: usize,
        /// Its value.
        value: f64,
    },
    /// The time step is not a positive finite number.
    #[error("dt = {0} s must be positive and finite")]
    BadTimeStep(f64),
    /// A setting is out of range.
    #[error("ik setting `{key}` = {value} is invalid: expected {expected}")]
    BadSetting {
        /// Name of the setting.
        key: &'static str,
        /// Its value.
        value: f64,
        /// What it must be.
        expected: &'static str,
    },
    /// The solver was built for another model, or an output slice has the wrong length.
    #[error("size mismatch: solver built for {solver} coordinates, got {got}")]
    SizeMismatch {
        /// The solver's dof.
        solver: usize,
        /// The length given.
        got: usize,
    },
}

/// Settings of the IK solver; defaults in [`IkSettings::default`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkSettings {
    /// Most iterations of a pose solve.
    pub max_iterations: usize,
    /// Converged when the tip position error is at most this (m)…
    pub position_tolerance_m: f64,
    /// …and the rotation error at most this (rad).
    pub rotation_tolerance_rad: f64,
    /// Weight w_p of the squared position error (1/m²). Only the ratio to `rotation_weight`
    /// matters for the solution; both scale the singular values seen by the damping rule.
    pub position_weight: f64,
    /// Weight w_r of the squared rotation error (1/rad²).
    pub rotation_weight: f64,
    /// Largest damping λ_max, reached at σ_min = 0 (same unit as the weighted Jacobian's
    /// singular values).
    pub damping_max: f64,
    /// σ_min below which damping starts (ε).
    pub singular_threshold: f64,
    /// Largest change of any coordinate in one pose-solve iteration (rad or m).
    pub max_step: f64,
    /// Pose solve only: the singularity damping is scaled by `min(1, ‖e_w‖ / this)`, so that it
    /// fades as the weighted error `e_w` vanishes and the last iterations are undamped
    /// Gauss–Newton steps even next to a singularity (a small error needs only a small step).
    pub damping_error_scale: f64,
}

impl Default for IkSettings {
    fn default() -> Self {
        Self {
            max_iterations: 200,
            position_tolerance_m: 1e-6,
            rotation_tolerance_rad: 1e-6,
            position_weight: 1.0,
            rotation_weight: 0.1,
            damping_max: 0.05,
            singular_threshold: 0.04,
            max_step: 0.5,
            damping_error_scale: 0.01,
        }
    }
}

impl IkSettings {
    /// Check every setting; the error names the first bad one.
    pub fn validate(&self) -> Result<(), IkError> {
        let positive = [
            ("position_tolerance_m", self.position_tolerance_m),
            ("rotation_tolerance_rad", self.rotation_tolerance_rad),
            ("position_weight", self.position_weight),
            ("rotation_weight", self.rotation_weight),
            ("singular_threshold", self.singular_threshold),
            ("max_step", self.max_step),
            ("damping_error_scale", self.damping_error_scale),
        ];
        for (key, value) in positive {
            if !(value.is_finite() && value > 0.0) {
                return Err(IkError::BadSetting {
                    key,
                    value,
                    expected: "a positive finite number",
                });
            }
        }
        if !(self.damping_max.is_finite() && self.damping_max >= 0.0) {
            return Err(IkError::BadSetting {
                key: "damping_max",
                value: self.damping_max,
                expected: "a finite number >= 0",
            });
        }
        if self.max_iterations == 0 {
            return Err(IkError::BadSetting {
                key: "max_iterations",
                value: 0.0,
                expected: "at least 1",
            });
        }
        Ok(())
    }

    /// The row scaling `S = diag(√w_p·I₃, √w_r·I₃)` of the task error and the Jacobian.
    pub fn row_scale(&self) -> Vector6<f64> {
        let (p, r) = (self.position_weight.sqrt(), self.rotation_weight.sqrt());
        Vector6::new(p, p, p, r, r, r)
    }

    /// The damping λ for a smallest singular value σ_min (see the module docs).
    pub fn damping(&self, sigma_min: f64) -> f64 {
        if sigma_min >= self.singular_threshold {
            0.0
        } else {
            let r = (sigma_min / self.singular_threshold).max(0.0);
            self.damping_max * (1.0 - r * r).sqrt()
        }
    }
}

/// How a pose solve ended.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum IkStatus {
    /// Both tolerances met.
    Converged,
    /// The iteration budget ran out while the error was still falling.
    MaxIterations,
    /// The error stopped falling above the tolerance: the pose is out of reach, or out of reach
    /// from this seed without leaving the joint limits (a local minimum, typically the other
    /// elbow branch behind a limit). The returned `q` is the closest configuration found.
    Unreachable,
}

/// Outcome of a pose solve; the configuration itself is written to the caller's slice.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IkReport {
    /// How it ended.
    pub status: IkStatus,
    /// Iterations used.
    pub iterations: usize,
    /// Tip position error at the returned `q` (m).
    pub position_error_m: f64,
    /// Tip rotation error at the returned `q` (rad).
    pub rotation_error_rad: f64,
    /// σ_min of the weighted Jacobian at the last step.
    pub sigma_min: f64,
}

/// Outcome of one differential step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// σ_min of the weighted Jacobian at `q`.
    pub sigma_min: f64,
    /// Damping λ used.
    pub damping: f64,
    /// Factor (≤ 1) applied to the whole step so that no joint exceeds its velocity limit.
    pub velocity_scale: f64,
    /// Whether some joint's velocity was cut to stay inside its position limits.
    pub position_limited: bool,
}

/// DLS solver with preallocated work space for one model.
#[derive(Debug, Clone)]
pub struct IkSolver {
    settings: IkSettings,
    kin: Kinematics,
    jw: Matrix6xX<f64>,
    q: Vec<f64>,
    q_try: Vec<f64>,
    dq: Vec<f64>,
    /// Warm start of the inverse iteration that estimates σ_min.
    power: Vector6<f64>,
    /// Joints the differential step holds at a limit (its active set).
    held: Vec<bool>,
}

/// Result of the shared linear core.
struct DlsStep {
    sigma_min: f64,
    damping: f64,
}

impl IkSolver {
    /// A solver for `model` with `settings` (validated).
    pub fn new(model: &RobotModel, settings: IkSettings) -> Result<Self, IkError> {
        settings.validate()?;
        let n = model.dof();
        Ok(Self {
            settings,
            kin: Kinematics::new(model),
            jw: Matrix6xX::zeros(n),
            q: vec![0.0; n],
            q_try: vec![0.0; n],
            dq: vec![0.0; n],
            power: Vector6::repeat(1.0 / 6f64.sqrt()),
            held: vec![false; n],
        })
    }

    /// The settings in use.
    pub fn settings(&self) -> &IkSettings {
        &self.settings
    }

    /// Replace the settings (validated).
    pub fn set_settings(&mut self, settings: IkSettings) -> Result<(), IkError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
    }

    /// The kinematics workspace at the last evaluated configuration.
    pub fn kinematics(&self) -> &Kinematics {
        &self.kin
    }

    fn check_sizes(&self, model: &RobotModel, len: usize) -> Result<(), IkError> {
        if model.dof() != self.q.len() || len != self.q.len() {
            return Err(IkError::SizeMismatch {
                solver: self.q.len(),
                got: if model.dof() != self.q.len() {
                    model.dof()
                } else {
                    len
                },
            });
        }
        Ok(())
    }

    /// Task error at the configuration last passed to `forward`: (position, rotation), base frame.
    fn task_error(&self, target: &Isometry3<f64>) -> (Vector3<f64>, Vector3<f64>) {
        let tip = self.kin.tip_pose();
        (
            target.translation.vector - tip.translation.vector,
            so3::rotation_error(&target.rotation, &tip.rotation),
        )
    }

    fn cost(&self, e: &(Vector3<f64>, Vector3<f64>)) -> f64 {
        self.settings.position_weight * e.0.norm_squared()
            + self.settings.rotation_weight * e.1.norm_squared()
    }

    /// Solve for `q` with the tip at `base_T_target`, starting from `q_seed` (clamped into the
    /// limits first), writing the result into `q_out`. Allocation-free.
    ///
    /// Each iteration takes the DLS step, capped at `max_step`, clamps it into the limits, and
    /// halves it until the weighted error falls (at most 6 halvings). When no halving helps,
    /// the error is at a local minimum above tolerance and the status is `Unreachable`.
    pub fn solve(
        &mut self,
        model: &RobotModel,
        base_T_target: &Isometry3<f64>,
        q_seed: &[f64],
        q_out: &mut [f64],
    ) -> Result<IkReport, IkError> {
        check_q(model, q_seed)?;
        self.check_sizes(model, q_out.len())?;
        let t = &base_T_target.translation.vector;
        let r = base_T_target.rotation.as_ref();
        if !(t.iter().all(|v| v.is_finite()) && r.coords.iter().all(|v| v.is_finite())) {
            return Err(IkError::NonFiniteTarget);
        }
        let s = self.settings;
        let w = s.row_scale();

        self.q.copy_from_slice(q_seed);
        model.clamp_to_limits(&mut self.q);
        self.kin.forward_unchecked(model, &self.q);
        let mut err = self.task_error(base_T_target);
        let mut cost = self.cost(&err);
        let mut status = IkStatus::MaxIterations;
        let mut iterations = 0;
        let mut sigma_min = f64::NAN;
        while iterations < s.max_iterations {
            if err.0.norm() <= s.position_tolerance_m && err.1.norm() <= s.rotation_tolerance_rad {
                status = IkStatus::Converged;
                break;
            }
            iterations += 1;
            let e = Vector6::new(err.0.x, err.0.y, err.0.z, err.1.x, err.1.y, err.1.z);
            let ew = e.component_mul(&w);
            let fade = (ew.norm() / s.damping_error_scale).min(1.0);
            let jac = self.kin.tip_jacobian(model);
            for (mut dst, src) in self.jw.column_iter_mut().zip(jac.column_iter()) {
                dst.copy_from(&src.component_mul(&w));
            }
            let mut step = dls(&self.jw, &ew, &s, fade, &mut self.power, &mut self.dq);
            if let Some(first) = &step {
                sigma_min = first.sigma_min;
            }
            // Active set: a joint at a limit whose step points out of it is frozen (its column
            // removed) and the step recomputed for the others, so the limit does not stall them.
            for _ in 0..self.q.len() {
                let mut frozen = false;
                for k in 0..self.q.len() {
                    let at_lower = self.q[k] <= model.lower_limits()[k] && self.dq[k] < 0.0;
                    let at_upper = self.q[k] >= model.upper_limits()[k] && self.dq[k] > 0.0;
                    if (at_lower || at_upper) && self.jw.column(k).iter().any(|v| *v != 0.0) {
                        self.jw.column_mut(k).fill(0.0);
                        frozen = true;
                    }
                }
                if !frozen || step.is_none() {
                    break;
                }
                step = dls(&self.jw, &ew, &s, fade, &mut self.power, &mut self.dq);
            }
            if step.is_none() {
                status = IkStatus::Unreachable;
                break;
            }
            let largest = self.dq.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
            let mut alpha = if largest > s.max_step {
                s.max_step / largest
            } else {
                1.0
            };
            let mut accepted = false;
            for _ in 0..7 {
                for ((qt, q), dq) in self.q_try.iter_mut().zip(&self.q).zip(&self.dq) {
                    *qt = q + alpha * dq;
                }
                model.clamp_to_limits(&mut self.q_try);
                self.kin.forward_unchecked(model, &self.q_try);
                let err_try = self.task_error(base_T_target);
                let cost_try = self.cost(&err_try);
                if cost_try < cost {
                    std::mem::swap(&mut self.q, &mut self.q_try);
                    err = err_try;
                    cost = cost_try;
                    accepted = true;
                    break;
                }
                alpha *= 0.5;
            }
            if !accepted {
                // Restore the workspace to the returned configuration.
                self.kin.forward_unchecked(model, &self.q);
                status = IkStatus::Unreachable;
                break;
            }
        }
        if status != IkStatus::Converged
            && err.0.norm() <= s.position_tolerance_m
            && err.1.norm() <= s.rotation_tolerance_rad
        {
            status = IkStatus::Converged;
        }
        if status == IkStatus::MaxIterations && self.out_of_reach(model, base_T_target) {
            status = IkStatus::Unreachable;
        }
        q_out.copy_from_slice(&self.q);
        Ok(IkReport {
            status,
            iterations,
            position_error_m: err.0.norm(),
            rotation_error_rad: err.1.norm(),
            sigma_min,
        })
    }

    /// Whether the target position lies beyond the chain's reach bound from its first joint.
    fn out_of_reach(&self, model: &RobotModel, target: &Isometry3<f64>) -> bool {
        let first_link = model
            .joints()
            .iter()
            .position(|j| j.q_index.is_some())
            .map_or(0, |i| i + 1);
        let origin = self.kin.link_poses()[first_link].translation.vector;
        (target.translation.vector - origin).norm() > model.reach_bound()
    }

    /// One differential step for the control loop: the joint velocity `q̇` (written to
    /// `qdot_out`) that best produces the tip twist `[v; ω]` (base frame, m/s and rad/s) at `q`,
    /// with the same weights and damping as the pose solve. The step is scaled down as a whole
    /// so that no joint exceeds its velocity limit, then each joint is cut so that `q + q̇·dt`
    /// stays inside its position limits. Allocation-free.
    pub fn velocity_step(
        &mut self,
        model: &RobotModel,
        q: &[f64],
        twist_base: &Vector6<f64>,
        dt: f64,
        qdot_out: &mut [f64],
    ) -> Result<StepReport, IkError> {
        check_q(model, q)?;
        self.check_sizes(model, qdot_out.len())?;
        if let Some(index) = twist_base.iter().position(|v| !v.is_finite()) {
            return Err(IkError::NonFiniteTwist {
                index,
                value: twist_base[index],
            });
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(IkError::BadTimeStep(dt));
        }
        let s = self.settings;
        let w = s.row_scale();
        self.kin.forward_unchecked(model, q);
        let jac = self.kin.tip_jacobian(model);
        for (mut dst, src) in self.jw.column_iter_mut().zip(jac.column_iter()) {
            dst.copy_from(&src.component_mul(&w));
        }
        let step = dls(
            &self.jw,
            &twist_base.component_mul(&w),
            &s,
            1.0,
            &mut self.power,
            qdot_out,
        );
        let Some(step) = step else {
            qdot_out.fill(0.0);
            return Ok(StepReport {
                sigma_min: 0.0,
                damping: s.damping_max,
                velocity_scale: 0.0,
                position_limited: false,
            });
        };
        let vmax = model.velocity_limits();
        let (lower, upper) = (model.lower_limits(), model.upper_limits());
        let n = qdot_out.len();
        // Bounds of each joint's speed this step: its velocity limit, and what keeps `q + q̇·dt`
        // inside the position limits (heading back in, if it is outside already).
        let bounds = |i: usize| {
            let lo = (-vmax[i]).max((lower[i] - q[i]) / dt);
            let hi = vmax[i].min((upper[i] - q[i]) / dt);
            if lo <= hi {
                (lo, hi)
            } else if q[i] < lower[i] {
                let v = vmax[i].min((lower[i] - q[i]) / dt);
                (v, v)
            } else {
                let v = (-vmax[i]).max((upper[i] - q[i]) / dt);
                (v, v)
            }
        };
        // Active set: a joint the step would drive past a position limit is held at its bound
        // and the twist is solved again with the other joints (what the held joint still does
        // is taken off the twist). Clamping it alone would leave the rest of the step solving
        // for a motion that no longer happens: the flange drifted away from its goal while the
        // elbow sat in its limit.
        let held = &mut self.held;
        let value = &mut self.q_try;
        held.fill(false);
        let mut position_limited = false;
        let mut step = step;
        for _ in 0..n {
            let mut newly = false;
            for i in 0..n {
                if held[i] {
                    continue;
                }
                let (lo, hi) = bounds(i);
                let (plo, phi) = ((lower[i] - q[i]) / dt, (upper[i] - q[i]) / dt);
                let v = qdot_out[i];
                if v < plo || v > phi {
                    held[i] = true;
                    value[i] = v.clamp(lo, hi);
                    newly = true;
                }
            }
            if !newly {
                break;
            }
            position_limited = true;
            let mut rest = *twist_base;
            for i in 0..n {
                let col = jac.column(i);
                if held[i] {
                    for r in 0..6 {
                        rest[r] -= col[r] * value[i];
                        self.jw[(r, i)] = 0.0;
                    }
                } else {
                    for r in 0..6 {
                        self.jw[(r, i)] = col[r] * w[r];
                    }
                }
            }
            if let Some(again) = dls(
                &self.jw,
                &rest.component_mul(&w),
                &s,
                1.0,
                &mut self.power,
                qdot_out,
            ) {
                step = again;
            }
            for i in 0..n {
                if held[i] {
                    qdot_out[i] = value[i];
                }
            }
        }
        // Velocity limits: the free joints' step is scaled down as a whole.
        let mut scale: f64 = 1.0;
        for i in 0..n {
            if !held[i] && qdot_out[i].abs() > vmax[i] {
                scale = scale.min(vmax[i] / qdot_out[i].abs());
            }
        }
        for i in 0..n {
            let v = if !held[i] {
                qdot_out[i] * scale
            } else {
                qdot_out[i]
            };
            let (lo, hi) = bounds(i);
            let limited = v.clamp(lo, hi);
            position_limited |= limited != v;
            qdot_out[i] = limited;
        }
        Ok(StepReport {
            sigma_min: step.sigma_min,
            damping: step.damping,
            velocity_scale: scale,
            position_limited,
        })
    }
}

/// The shared linear core: weighted DLS step for the weighted Jacobian `jw` (6 × n) and weighted
/// error `ew`, written to `out` (length n), with the damping rule's λ multiplied by
/// `damping_factor` (≤ 1). `None` only if the damped system could not be
/// factorised (non-finite Jacobian), which no finite input produces.
fn dls(
    jw: &Matrix6xX<f64>,
    ew: &Vector6<f64>,
    s: &IkSettings,
    damping_factor: f64,
    power: &mut Vector6<f64>,
    out: &mut [f64],
) -> Option<DlsStep> {
    let n = jw.ncols();
    let wide = n >= 6;
    // Normal matrix: 6×6 `J Jᵀ` for n ≥ 6, else `JᵀJ` (n×n) padded with a large multiple of the
    // identity so that its padding never looks like the smallest eigenvalue.
    let mut a = Matrix6::zeros();
    if wide {
        for col in jw.column_iter() {
            let c: Vector6<f64> = col.into_owned();
            a += c * c.transpose();
        }
    } else {
        for i in 0..n {
            for j in i..n {
                let v = jw.column(i).dot(&jw.column(j));
                a[(i, j)] = v;
                a[(j, i)] = v;
            }
        }
        let pad = a.trace() + 1.0;
        for i in n..6 {
            a[(i, i)] = pad;
        }
    }
    if !a.iter().all(|v| v.is_finite()) {
        return None;
    }
    // σ_min² by warm-started inverse iteration on a slightly regularised copy.
    let reg = 1e-12 * (a.trace() / 6.0) + 1e-300;
    let chol = (a + Matrix6::identity() * reg).cholesky()?;
    let mut x = *power;
    for _ in 0..3 {
        x = chol.solve(&x);
        let norm = x.norm();
        if !(norm.is_finite() && norm > 0.0) {
            x = Vector6::repeat(1.0 / 6f64.sqrt());
            break;
        }
        x /= norm;
    }
    *power = x;
    let sigma_min = x.dot(&(a * x)).max(0.0).sqrt();
    let damping = s.damping(sigma_min) * damping_factor;
    let chol = (a + Matrix6::identity() * (damping * damping + reg)).cholesky()?;
    if wide {
        let y = chol.solve(ew);
        for (o, col) in out.iter_mut().zip(jw.column_iter()) {
            *o = col.dot(&y);
        }
    } else {
        let mut rhs = Vector6::zeros();
        for (i, col) in jw.column_iter().enumerate() {
            rhs[i] = col.dot(ew);
        }
        let y = chol.solve(&rhs);
        for (o, v) in out.iter_mut().zip(y.iter()) {
            *o = *v;
        }
    }
    Some(DlsStep { sigma_min, damping })
}
