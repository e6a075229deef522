//! The filter's insides: the Gaussian state and its prediction, one track per motion model with
//! its (iterated) update, the projections, and the orientation track.

use super::*;

/// A Gaussian state at a time: mean `x` and covariance `p` in the layout `(p, v[, a])`, three
/// components each (cam frame).
#[derive(Debug, Clone, Copy)]
pub(super) struct Gaussian<const N: usize> {
    pub(super) t_s: f64,
    pub(super) x: SVector<f64, N>,
    pub(super) p: SMatrix<f64, N, N>,
}

impl<const N: usize> Gaussian<N> {
    /// The prediction to `t_s ≥ self.t_s` in one step (exact for the model, see module docs).
    pub(super) fn predicted(&self, t_s: f64, psd: f64) -> Self {
        let dt = t_s - self.t_s;
        if dt <= 0.0 {
            return *self;
        }
        let (f, q) = transition::<N>(dt, psd);
        Self {
            t_s,
            x: f * self.x,
            p: symmetrised(f * self.p * f.transpose() + q),
        }
    }

    pub(super) fn is_finite(&self) -> bool {
        self.x.iter().chain(self.p.iter()).all(|e| e.is_finite())
    }
}

/// `F = Φ(dt) ⊗ I₃` and `Q` (module docs) for a state of `N/3` derivatives per axis.
pub(super) fn transition<const N: usize>(
    dt: f64,
    psd: f64,
) -> (SMatrix<f64, N, N>, SMatrix<f64, N, N>) {
    let orders = N / 3;
    let mut f = SMatrix::<f64, N, N>::identity();
    let mut q = SMatrix::<f64, N, N>::zeros();
    for i in 0..orders {
        for j in 0..orders {
            let phi = if j > i {
                dt.powi((j - i) as i32) / factorial(j - i)
            } else {
                0.0
            };
            // Orders below the driven (last) derivative.
            let (a, b) = (orders - 1 - i, orders - 1 - j);
            let e = a + b + 1;
            let q_ij = psd * dt.powi(e as i32) / (factorial(a) * factorial(b) * e as f64);
            for axis in 0..3 {
                let (r, c) = (3 * i + axis, 3 * j + axis);
                if j > i {
                    f[(r, c)] = phi;
                }
                q[(r, c)] = q_ij;
            }
        }
    }
    (f, q)
}

pub(super) fn factorial(n: usize) -> f64 {
    (1..=n).map(|k| k as f64).product()
}

pub(super) fn symmetrised<const D: usize>(m: SMatrix<f64, D, D>) -> SMatrix<f64, D, D> {
    (m + m.transpose()) * 0.5
}

/// Parameters of one position update, borrowed from the filter.
pub(super) struct UpdateContext<'a> {
    pub(super) rig: &'a StereoRig,
    pub(super) psd: f64,
    pub(super) pixel_var_px2: f64,
    pub(super) gate_mono: f64,
    pub(super) gate_stereo: f64,
    pub(super) clock_s: f64,
}

/// The position track: the posterior at the last accepted capture time (`lag`) and the state
/// predicted to the clock (`now`).
#[derive(Debug, Clone, Copy)]
pub(super) struct Track<const N: usize> {
    pub(super) lag: Gaussian<N>,
    pub(super) now: Gaussian<N>,
    /// The unobservable direction of the current single-camera spell, if any.
    pub(super) unobservable: Option<Unobservable<N>>,
}

/// During a spell of single-camera updates, the direction of state space the camera cannot see:
/// scaling the whole trajectory about the camera centre `c`, `(p − c, v[, a]) → s·(p − c, v[, a])`,
/// leaves every future pixel unchanged. It is anchored at the first single-camera update of the
/// spell and propagated with the motion model (`F` is linear, so it stays the null direction of
/// the linearised system at every later time).
#[derive(Debug, Clone, Copy)]
pub(super) struct Unobservable<const N: usize> {
    pub(super) side: Side,
    pub(super) t_s: f64,
    pub(super) direction: SVector<f64, N>,
}

impl<const N: usize> Unobservable<N> {
    /// Unit position part of the direction at `t_s`, `None` if it vanished.
    pub(super) fn position_direction(&self, t_s: f64) -> Option<Vector3<f64>> {
        let (f, _) = transition::<N>(t_s - self.t_s, 0.0);
        let direction = f * self.direction;
        direction
            .fixed_rows::<3>(0)
            .into_owned()
            .try_normalize(f64::EPSILON)
    }
}

/// The position and velocity blocks of a track's current state.
pub(super) struct Parts {
    pub(super) p_cam: Vector3<f64>,
    pub(super) v_cam: Vector3<f64>,
    pub(super) a_cam: Option<Vector3<f64>>,
    pub(super) cov_p_cam: Matrix3<f64>,
    pub(super) cov_v_cam: Matrix3<f64>,
    pub(super) cov_pv_cam: Matrix3<f64>,
}

/// Result of one Kalman correction.
pub(super) enum Correction<const N: usize> {
    Accepted(Gaussian<N>, f64),
    Gated(f64),
    BehindCamera,
    Numerical,
}

impl<const N: usize> Track<N> {
    pub(super) fn initialise(
        point: &TriangulatedPoint,
        t_m: f64,
        clock_s: f64,
        config: &TargetEkfConfig,
        psd: f64,
    ) -> Self {
        let mut x = SVector::<f64, N>::zeros();
        x.fixed_rows_mut::<3>(0).copy_from(&point.p);
        let mut p = SMatrix::<f64, N, N>::zeros();
        p.fixed_view_mut::<3, 3>(0, 0).copy_from(&point.cov);
        let var_v = config.initial_velocity_std_m_s.powi(2);
        let var_a = config.initial_acceleration_std_m_s2.powi(2);
        for i in 3..N {
            p[(i, i)] = if i < 6 { var_v } else { var_a };
        }
        let lag = Gaussian { t_s: t_m, x, p };
        Self {
            lag,
            now: lag.predicted(clock_s, psd),
            unobservable: None,
        }
    }

    pub(super) fn is_finite(&self) -> bool {
        self.lag.is_finite() && self.now.is_finite()
    }

    pub(super) fn update(
        &mut self,
        ctx: &UpdateContext<'_>,
        t_m: f64,
        left: Option<Vector2<f64>>,
        right: Option<Vector2<f64>>,
    ) -> UpdateReport {
        let prior = self.lag.predicted(t_m, ctx.psd);
        let (dof, gate) = match (left, right) {
            (Some(_), Some(_)) => (STEREO_DOF, ctx.gate_stereo),
            _ => (MONO_DOF, ctx.gate_mono),
        };
        let base = UpdateReport {
            dof,
            gate: Some(gate),
            ..UpdateReport::rejected(UpdateStatus::BehindCamera)
        };
        let correction = match (left, right) {
            (Some(l), Some(r)) => {
                let z = Vector4::new(l.x, l.y, r.x, r.y);
                let model = |p: &Vector3<f64>| {
                    let (px, jac) = ctx.rig.project_with_jacobian(p)?;
                    let h = Vector4::new(px.left.x, px.left.y, px.right.x, px.right.y);
                    Some((h, jac))
                };
                correct::<N, 4>(&prior, &z, model, None, ctx.pixel_var_px2, gate)
            }
            (Some(px), None) | (None, Some(px)) => {
                let side = if left.is_some() {
                    Side::Left
                } else {
                    Side::Right
                };
                // Observability constraint (Huang, Mourikis and Roumeliotis 2010): a Jacobian
                // evaluated at each new estimate annihilates that estimate's ray, not the ray
                // the earlier updates could not see, so a plain EKF gains spurious depth
                // information from a single camera and drifts in depth (metres in a second of
                // a person walking). Removing the propagated unobservable direction from every
                // Jacobian of the spell keeps the depth a pure, honest prediction.
                let anchor = match self.unobservable {
                    Some(anchor) if anchor.side == side => anchor,
                    _ => {
                        let mut direction = prior.x;
                        let centre = camera_centre(ctx.rig, side);
                        let mut position = direction.fixed_rows_mut::<3>(0);
                        position -= centre;
                        Unobservable {
                            side,
                            t_s: t_m,
                            direction,
                        }
                    }
                };
                self.unobservable = Some(anchor);
                let null_direction = anchor.position_direction(t_m);
                let model = |p: &Vector3<f64>| project_one(ctx.rig, side, p);
                correct::<N, 2>(
                    &prior,
                    &px,
                    model,
                    null_direction.as_ref(),
                    ctx.pixel_var_px2,
                    gate,
                )
            }
            (None, None) => return UpdateReport::rejected(UpdateStatus::NoView),
        };
        match correction {
            Correction::Accepted(posterior, nis) => {
                let now = posterior.predicted(ctx.clock_s, ctx.psd);
                let report = UpdateReport {
                    nis: Some(nis),
                    ..base
                };
                if !(posterior.is_finite() && now.is_finite()) {
                    return UpdateReport {
                        status: UpdateStatus::NumericalFailure,
                        ..report
                    };
                }
                self.lag = posterior;
                self.now = now;
                if dof == STEREO_DOF {
                    self.unobservable = None;
                }
                UpdateReport {
                    status: UpdateStatus::Accepted,
                    ..report
                }
            }
            Correction::Gated(nis) => UpdateReport {
                status: UpdateStatus::Gated,
                nis: Some(nis),
                ..base
            },
            Correction::BehindCamera => base,
            Correction::Numerical => UpdateReport {
                status: UpdateStatus::NumericalFailure,
                ..base
            },
        }
    }

    /// Predicts `now` from the lag state to `t_s`; `false` if the result is not finite.
    pub(super) fn predict_to(&mut self, t_s: f64, psd: f64) -> bool {
        self.now = self.lag.predicted(t_s, psd);
        self.now.is_finite()
    }

    pub(super) fn parts(&self) -> Parts {
        let x = &self.now.x;
        let p = &self.now.p;
        Parts {
            p_cam: x.fixed_rows::<3>(0).into_owned(),
            v_cam: x.fixed_rows::<3>(3).into_owned(),
            a_cam: (N >= 9).then(|| x.fixed_rows::<3>(6).into_owned()),
            cov_p_cam: p.fixed_view::<3, 3>(0, 0).into_owned(),
            cov_v_cam: p.fixed_view::<3, 3>(3, 3).into_owned(),
            cov_pv_cam: p.fixed_view::<3, 3>(0, 3).into_owned(),
        }
    }
}

/// Gauss–Newton passes of the iterated update at most.
pub(super) const MAX_IEKF_ITERATIONS: usize = 8;

/// The iterated update stops relinearising once the linearisation at the current point predicts
/// the pixels at the new estimate to this fraction of the pixel σ (dimensionless).
pub(super) const IEKF_TOLERANCE_SIGMA: f64 = 0.01;

/// The iterated-EKF correction (Bell and Cathey 1993: Gauss–Newton on the MAP cost) of `prior`
/// with the measured pixels `z` (px), `model(p_cam)` giving the predicted pixels and their
/// Jacobian d pixel / d `p_cam` (px/m), noise `R = pixel_var·I` (px²), gated at `gate`.
///
/// Each pass linearises `h` at the current iterate `p_i` and solves the linear problem exactly:
/// `ỹ = z − h(p_i) − H_i(p̄ − p_i)`, `S = H_i P H_iᵀ + R`, `x = x̄ + P H_iᵀ S⁻¹ ỹ`. It stops when
/// `h` is linear over the step to [`IEKF_TOLERANCE_SIGMA`]; for an ordinary update (innovation
/// of a few σ, prior of millimetres) that is the first pass, i.e. the classic EKF plus one
/// projection to check. The NIS `ỹᵀS⁻¹ỹ` of the last pass is the minimum of the linearised MAP
/// cost `|z − h(x)|²_R⁻¹ + |x − x̄|²_P⁻¹`, so gating on it is the classic NIS test when `h` is
/// linear over the step, and stays honest when it is not (re-acquiring depth after a
/// single-camera spell, where the disparity's `1/Z` curvature fools the one-step EKF into an
/// overshoot with a collapsed covariance). The covariance is the Joseph form with the last
/// linearisation.
///
/// `null_direction` (unit, cam frame), if given, is made exactly unobservable: the model is
/// evaluated as `h*(p) = h(p − n nᵀ(p − p̄))`, whose Jacobian is `H(I − n nᵀ)` (see
/// [`Track::update`]). Constraining the model, not only its Jacobian, keeps the iterations
/// consistent: they may move along `n` through the prior's correlations, and `h*` then agrees with
/// its Jacobian that nothing was seen.
pub(super) fn correct<const N: usize, const M: usize>(
    prior: &Gaussian<N>,
    z: &SVector<f64, M>,
    model: impl Fn(&Vector3<f64>) -> Option<(SVector<f64, M>, SMatrix<f64, M, 3>)>,
    null_direction: Option<&Vector3<f64>>,
    pixel_var_px2: f64,
    gate: f64,
) -> Correction<N> {
    let p_prior = prior.x.fixed_rows::<3>(0).into_owned();
    let model = |p: &Vector3<f64>| match null_direction {
        None => model(p),
        Some(n) => {
            let (h, jac) = model(&(p - n * n.dot(&(p - p_prior))))?;
            Some((h, jac - (jac * n) * n.transpose()))
        }
    };
    // P Hᵀ only involves P's position columns, since H is zero beyond them.
    let p_position_columns = prior.p.fixed_columns::<3>(0);
    let Some((mut h, mut jac)) = model(&p_prior) else {
        return Correction::BehindCamera;
    };
    let mut p_lin = p_prior;
    let tolerance_px = IEKF_TOLERANCE_SIGMA * pixel_var_px2.sqrt();
    for pass in 1..=MAX_IEKF_ITERATIONS {
        let y = z - h - jac * (p_prior - p_lin);
        let p_ht: SMatrix<f64, N, M> = p_position_columns * jac.transpose();
        let s = jac * p_ht.fixed_rows::<3>(0) + SMatrix::<f64, M, M>::identity() * pixel_var_px2;
        let Some(chol) = symmetrised(s).cholesky() else {
            return Correction::Numerical;
        };
        let s_inv_y = chol.solve(&y);
        let nis = y.dot(&s_inv_y);
        if !nis.is_finite() {
            return Correction::Numerical;
        }
        let x = prior.x + p_ht * s_inv_y;
        let p_next = x.fixed_rows::<3>(0).into_owned();
        let Some((h_next, jac_next)) = model(&p_next) else {
            return Correction::BehindCamera;
        };
        let linearisation_error_px = (h_next - h - jac * (p_next - p_lin)).amax();
        if linearisation_error_px <= tolerance_px || pass == MAX_IEKF_ITERATIONS {
            if nis > gate {
                return Correction::Gated(nis);
            }
            // K = P Hᵀ S⁻¹, i.e. Kᵀ = S⁻¹ (P Hᵀ)ᵀ with S symmetric.
            let gain: SMatrix<f64, N, M> = chol.solve(&p_ht.transpose()).transpose();
            let mut i_kh = SMatrix::<f64, N, N>::identity();
            let mut position_columns = i_kh.fixed_columns_mut::<3>(0);
            position_columns -= gain * jac;
            let p = i_kh * prior.p * i_kh.transpose() + gain * gain.transpose() * pixel_var_px2;
            return Correction::Accepted(
                Gaussian {
                    t_s: prior.t_s,
                    x,
                    p: symmetrised(p),
                },
                nis,
            );
        }
        (p_lin, h, jac) = (p_next, h_next, jac_next);
    }
    Correction::Numerical
}

/// Pixel of `p_cam` (m, left-camera frame) in one camera and its 2×3 Jacobian d pixel / d `p_cam`
/// (px/m), including distortion; `None` if the point is not in front of that camera.
pub(super) fn project_one(
    rig: &StereoRig,
    side: Side,
    p_cam: &Vector3<f64>,
) -> Option<(Vector2<f64>, Matrix2x3<f64>)> {
    match side {
        Side::Left => rig.left().project_with_jacobian(p_cam),
        Side::Right => {
            let right_T_left = rig.right_T_left();
            let p_right = right_T_left.transform_point(&Point3::from(*p_cam)).coords;
            let (px, jac) = rig.right().project_with_jacobian(&p_right)?;
            // d p_right / d p_cam = R_LR.
            Some((
                px,
                jac * right_T_left.rotation.to_rotation_matrix().into_inner(),
            ))
        }
    }
}

/// Centre of a camera of the rig (m, left-camera frame).
pub(super) fn camera_centre(rig: &StereoRig, side: Side) -> Vector3<f64> {
    match side {
        Side::Left => Vector3::zeros(),
        Side::Right => rig.right_T_left().inverse().translation.vector,
    }
}

/// The filtered orientation: estimate and error covariance at the capture time `t_s` of the
/// last accepted orientation measurement.
#[derive(Debug, Clone, Copy)]
#[allow(non_snake_case)] // `cam_R_target`: the project's frame naming.
pub(super) struct OrientationTrack {
    pub(super) t_s: f64,
    pub(super) cam_R_target: UnitQuaternion<f64>,
    pub(super) cov_rad2: Matrix3<f64>,
}

/// Covariance (rad², cam-frame rotation vector) of the registered rotation `cam_R_target`, to
/// first order in the corner noise (see [`TargetEkf::update_orientation`]). `None` if a corner
/// is not in front of both cameras or the geometry is degenerate.
#[allow(non_snake_case)] // `cam_R_target`: the project's frame naming.
pub(super) fn registration_rotation_covariance(
    rig: &StereoRig,
    corners_cam: &[Vector3<f64>; 4],
    marker_corners_target: &[Vector3<f64>; 4],
    cam_R_target: &UnitQuaternion<f64>,
    corner_var_px2: f64,
) -> Option<Matrix3<f64>> {
    let centroid = marker_corners_target.iter().sum::<Vector3<f64>>() / 4.0;
    let mut normal = Matrix3::zeros();
    let mut middle = Matrix3::zeros();
    for (corner_cam, corner_target) in corners_cam.iter().zip(marker_corners_target) {
        let q = cam_R_target * (corner_target - centroid);
        let skew = q.cross_matrix();
        let (_, jac) = rig.project_with_jacobian(corner_cam)?;
        let jac: Matrix4x3<f64> = jac;
        let corner_cov = (jac.transpose() * jac).cholesky()?.inverse() * corner_var_px2;
        normal += skew.transpose() * skew;
        middle += skew * corner_cov * skew.transpose();
    }
    let normal_inv = normal.cholesky()?.inverse();
    Some(symmetrised(normal_inv * middle * normal_inv))
}

/// The position track of the configured motion model, `None` until initialised.
#[derive(Debug, Clone, Copy)]
// Boxing the larger variant would put the hot-path state behind a heap allocation; the enum is
// stored once, inline in the filter.
#[allow(clippy::large_enum_variant)]
pub(super) enum MotionState {
    ConstantVelocity(Option<Track<6>>),
    ConstantAcceleration(Option<Track<9>>),
}

impl MotionState {
    pub(super) fn is_active(&self) -> bool {
        match self {
            MotionState::ConstantVelocity(track) => track.is_some(),
            MotionState::ConstantAcceleration(track) => track.is_some(),
        }
    }

    /// Predicts the current state to `t_s`; drops the track if the prediction overflows.
    pub(super) fn predict_to(&mut self, t_s: f64, psd: f64) {
        match self {
            MotionState::ConstantVelocity(slot) => {
                if slot
                    .as_mut()
                    .is_some_and(|track| !track.predict_to(t_s, psd))
                {
                    *slot = None;
                }
            }
            MotionState::ConstantAcceleration(slot) => {
                if slot
                    .as_mut()
                    .is_some_and(|track| !track.predict_to(t_s, psd))
                {
                    *slot = None;
                }
            }
        }
    }
}
