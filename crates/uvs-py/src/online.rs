//! `uvs.OnlineCalibrator`: the Rust `OnlineCalibrator` with its own joint history.

use nalgebra::{Isometry3, Vector2, Vector3};
use numpy::IntoPyArray;
use numpy::ndarray::{Array1, Array2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use uvs_core::calibration::{
    CalibrationEstimate, CalibrationState, CalibrationUpdate, CalibratorConfig, Conditioning,
    FitStatus, JointHistory, MAX_MARKER_POINTS, MarkerModel, MarkerObservation, OffsetStatus,
    OnlineCalibrator as CoreCalibrator, PairOutcome, ReestimationOutcome, Transition, WorkspaceBox,
};
use uvs_core::robot::RobotModel as CoreModel;
use uvs_core::stereo::StereoPixels;

use crate::{ArrayIn, RobotModel, StereoRig, array_to_pose, count, err, pose_to_array, shaped};

/// Corner pixels of one image: `(K, 2)` with `K` = `count`, a NaN row (either coordinate NaN)
/// for a corner not seen. ±inf is an error: it is no pixel and no "not seen" either.
pub(crate) fn corner_pixels(
    a: Option<&ArrayIn<'_>>,
    name: &str,
    count: usize,
) -> PyResult<[Option<Vector2<f64>>; MAX_MARKER_POINTS]> {
    let mut out = [None; MAX_MARKER_POINTS];
    let Some(a) = a else { return Ok(out) };
    let v = a.as_array();
    if v.shape() != [count, 2] {
        return Err(PyValueError::new_err(format!(
            "{name}: expected shape ({count}, 2) with NaN rows for corners not seen, got {:?}",
            v.shape()
        )));
    }
    for (k, slot) in out.iter_mut().enumerate().take(count) {
        let (x, y) = (v[[k, 0]], v[[k, 1]]);
        if x.is_infinite() || y.is_infinite() {
            return Err(PyValueError::new_err(format!(
                "{name}[{k}]: infinite pixel ({x}, {y}); use NaN for a corner not seen"
            )));
        }
        if x.is_finite() && y.is_finite() {
            *slot = Some(Vector2::new(x, y));
        }
    }
    Ok(out)
}

pub(crate) fn v3<'py>(py: Python<'py>, v: &Vector3<f64>) -> Bound<'py, numpy::PyArray1<f64>> {
    Array1::from(vec![v.x, v.y, v.z]).into_pyarray(py)
}

pub(crate) fn state_name(s: CalibrationState) -> &'static str {
    match s {
        CalibrationState::Uncalibrated => "uncalibrated",
        CalibrationState::Collecting => "collecting",
        CalibrationState::Calibrated => "calibrated",
        CalibrationState::Suspect => "suspect",
        CalibrationState::Recalibrating => "recalibrating",
    }
}

fn fit_status_name(s: FitStatus) -> &'static str {
    match s {
        FitStatus::Converged => "converged",
        FitStatus::MaxIterations => "max_iterations",
        FitStatus::ClosedForm => "closed_form",
        FitStatus::TooFewPoints { .. } => "too_few_points",
        FitStatus::Degenerate => "degenerate",
        FitStatus::NumericalFailure => "numerical_failure",
    }
}

fn pair_outcome_name(p: PairOutcome) -> &'static str {
    match p {
        PairOutcome::Added => "added",
        PairOutcome::Replaced { .. } => "replaced",
        PairOutcome::NearDuplicate { .. } => "near_duplicate",
        PairOutcome::WouldLoseSpread => "would_lose_spread",
        PairOutcome::NoCorners => "no_corners",
        PairOutcome::NotOffered => "not_offered",
    }
}

/// A (2, 3) array of a box's lower and upper corners (m, base).
fn workspace_box(a: &ArrayIn<'_>) -> PyResult<WorkspaceBox> {
    let w = shaped(a, "workspace", &[Some(2), Some(3)])?;
    let corner = |i: usize| Vector3::new(w[[i, 0]], w[[i, 1]], w[[i, 2]]);
    let region = WorkspaceBox {
        min_base: corner(0),
        max_base: corner(1),
    };
    region.validate("workspace").map_err(err)?;
    Ok(region)
}

fn reestimation_name(r: ReestimationOutcome) -> String {
    match r {
        ReestimationOutcome::Candidate => "candidate".into(),
        ReestimationOutcome::Refined => "refined".into(),
        ReestimationOutcome::FitInconsistent { .. } => "fit_inconsistent".into(),
        ReestimationOutcome::Unstable { .. } => "unstable".into(),
        ReestimationOutcome::Imprecise { .. } => "imprecise".into(),
        ReestimationOutcome::ImpreciseCandidate { .. } => "imprecise_candidate".into(),
        ReestimationOutcome::Failed(s) => format!("failed:{}", fit_status_name(s)),
    }
}

fn transition_tuple(t: &Transition) -> (f64, &'static str, &'static str) {
    (t.t_s, state_name(t.from), state_name(t.to))
}

pub(crate) fn conditioning_dict<'py>(
    py: Python<'py>,
    c: &Conditioning,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("pairs", c.pairs)?;
    d.set_item("spread_m", v3(py, &c.spread_m))?;
    d.set_item("rotation_spread_rad", c.rotation_spread_rad)?;
    d.set_item("well_conditioned", c.well_conditioned)?;
    Ok(d)
}

pub(crate) fn update_dict<'py>(
    py: Python<'py>,
    u: &CalibrationUpdate,
) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("state", state_name(u.state))?;
    d.set_item("transition", u.transition.as_ref().map(transition_tuple))?;
    match u.frame_test {
        None => d.set_item("frame_test", py.None())?,
        Some(t) => {
            let f = PyDict::new(py);
            f.set_item("statistic", t.statistic)?;
            f.set_item("dof", t.dof)?;
            f.set_item("threshold", t.threshold)?;
            f.set_item("consistent", t.consistent)?;
            d.set_item("frame_test", f)?;
        }
    }
    d.set_item("pair", pair_outcome_name(u.pair))?;
    d.set_item("reestimation", u.reestimation.map(reestimation_name))?;
    d.set_item("conditioning", conditioning_dict(py, &u.conditioning)?)?;
    Ok(d)
}

fn estimate_dict<'py>(py: Python<'py>, e: &CalibrationEstimate) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    d.set_item("base_T_cam", pose_to_array(&e.base_T_cam).into_pyarray(py))?;
    d.set_item("status", fit_status_name(e.status))?;
    d.set_item("rotation_std_deg", v3(py, &e.rotation_std_deg))?;
    d.set_item("translation_std_mm", v3(py, &e.translation_std_mm))?;
    d.set_item("offset_flange", v3(py, &e.offset_flange))?;
    d.set_item("offset_std_mm", v3(py, &e.offset_std_mm))?;
    d.set_item(
        "offset_status",
        match e.offset_status {
            OffsetStatus::NotEstimated => "not_estimated",
            OffsetStatus::Estimated => "estimated",
            OffsetStatus::Unobservable { .. } => "unobservable",
        },
    )?;
    let c = &e.covariance;
    d.set_item(
        "covariance",
        Array2::from_shape_fn((9, 9), |(i, j)| c[(i, j)]).into_pyarray(py),
    )?;
    d.set_item("rms_reprojection_px", e.rms_reprojection_px)?;
    d.set_item("robust_sigma_px", e.robust_sigma_px)?;
    d.set_item("sigma_used_px", e.sigma_used_px)?;
    d.set_item("pairs_used", e.pairs_used)?;
    d.set_item("corners_used", e.corners_used)?;
    Ok(d)
}

/// The marker model of a square ArUco marker of side `side` (m) at `flange_T_marker`.
pub(crate) fn square_marker(side: f64, flange_T_marker: &Isometry3<f64>) -> PyResult<MarkerModel> {
    MarkerModel::aruco_square(side, flange_T_marker).map_err(err)
}

/// Online camera-to-base calibration (the Rust `OnlineCalibrator`), fed per camera frame.
#[pyclass(module = "uvs._uvs")]
pub struct OnlineCalibrator {
    cal: CoreCalibrator,
    model: CoreModel,
    rig: uvs_core::stereo::StereoRig,
    history: JointHistory,
    pixel_sigma: f64,
    corners: usize,
}

impl OnlineCalibrator {
    fn observation(
        &self,
        t_capture: f64,
        left: Option<&ArrayIn<'_>>,
        right: Option<&ArrayIn<'_>>,
    ) -> PyResult<MarkerObservation> {
        let l = corner_pixels(left, "left", self.corners)?;
        let r = corner_pixels(right, "right", self.corners)?;
        let mut pixels = [None; MAX_MARKER_POINTS];
        for (k, slot) in pixels.iter_mut().enumerate() {
            if let (Some(left), Some(right)) = (l[k], r[k]) {
                *slot = Some(StereoPixels { left, right });
            }
        }
        MarkerObservation::from_pixels(
            &self.rig,
            t_capture,
            &pixels[..self.corners],
            self.pixel_sigma,
        )
        .map_err(err)
    }
}

#[pymethods]
impl OnlineCalibrator {
    /// `rig`: the stereo rig; `model`: the robot (its tip is the flange). The marker is a
    /// square ArUco marker of side `marker_side` (m) at `flange_T_marker` (4, 4; None = at the
    /// flange frame), corners in OpenCV's order. Keywords override the Rust defaults:
    /// `pixel_sigma` (px), `estimate_offset` (the marker's offset on the flange),
    /// `capacity` and `min_pairs` (pair set), `min_spread` (m, thinnest axis),
    /// `min_rotation_spread` (rad), `false_alarm_probability`, `consecutive_failures`,
    /// `confirm_frames`, `max_predicted_error` (m, over `workspace`: the (2, 3) lower and upper
    /// corners of a box in base; `inf`: no check) and `imprecise_patience` (s);
    /// `history_len` is the number of joint samples kept (it must cover the camera latency).
    #[new]
    #[pyo3(signature = (
        rig, model, *, marker_side=0.06, flange_T_marker=None, pixel_sigma=None,
        estimate_offset=None, capacity=None, min_pairs=None, min_spread=None,
        min_rotation_spread=None, false_alarm_probability=None, consecutive_failures=None,
        confirm_frames=None, max_predicted_error=None, workspace=None, imprecise_patience=None,
        history_len=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn new(
        rig: &StereoRig,
        model: &RobotModel,
        marker_side: f64,
        flange_T_marker: Option<ArrayIn<'_>>,
        pixel_sigma: Option<f64>,
        estimate_offset: Option<bool>,
        capacity: Option<&Bound<'_, PyAny>>,
        min_pairs: Option<&Bound<'_, PyAny>>,
        min_spread: Option<f64>,
        min_rotation_spread: Option<f64>,
        false_alarm_probability: Option<f64>,
        consecutive_failures: Option<&Bound<'_, PyAny>>,
        confirm_frames: Option<&Bound<'_, PyAny>>,
        max_predicted_error: Option<f64>,
        workspace: Option<ArrayIn<'_>>,
        imprecise_patience: Option<f64>,
        history_len: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<Self> {
        let pose = match &flange_T_marker {
            None => Isometry3::identity(),
            Some(a) => array_to_pose(a, "flange_T_marker")?,
        };
        let marker = square_marker(marker_side, &pose)?;
        let mut c = CalibratorConfig::default();
        if let Some(v) = pixel_sigma {
            c.solver.pixel_sigma_px = v;
        }
        if let Some(v) = estimate_offset {
            c.solver.estimate_offset = v;
        }
        if let Some(v) = count("capacity", capacity)? {
            c.pairs.capacity = v;
        }
        if let Some(v) = count("min_pairs", min_pairs)? {
            c.pairs.min_pairs = v;
        }
        if let Some(v) = min_spread {
            c.pairs.min_spread_m = v;
        }
        if let Some(v) = min_rotation_spread {
            c.pairs.min_rotation_spread_rad = v;
        }
        if let Some(v) = false_alarm_probability {
            c.false_alarm_probability = v;
        }
        if let Some(v) = count("consecutive_failures", consecutive_failures)? {
            c.consecutive_failures = v;
        }
        if let Some(v) = count("confirm_frames", confirm_frames)? {
            c.confirm_frames = v;
        }
        if let Some(v) = max_predicted_error {
            c.max_predicted_error_m = v;
        }
        if let Some(a) = &workspace {
            c.workspace = workspace_box(a)?;
        }
        if let Some(v) = imprecise_patience {
            c.imprecise_patience_s = v;
        }
        let core_model = model.model.clone();
        let cal = CoreCalibrator::new(rig.rig, marker, &core_model, c).map_err(err)?;
        let history_len = count("history_len", history_len)?.unwrap_or(1000);
        let history = JointHistory::new(core_model.dof(), history_len).map_err(err)?;
        Ok(Self {
            cal,
            history,
            rig: rig.rig,
            pixel_sigma: c.solver.pixel_sigma_px,
            corners: marker.len(),
            model: core_model,
        })
    }

    /// Record the measured joint state `q` (dof,) at time `t` (s); times must increase.
    fn push_joints(&mut self, t: f64, q: ArrayIn<'_>) -> PyResult<()> {
        let q = shaped(&q, "q", &[Some(self.model.dof())])?;
        let q: Vec<f64> = q.iter().copied().collect();
        self.history.push(t, &q).map_err(err)
    }

    /// Process one camera frame captured at `t_capture` (s): `left`, `right` are the marker's
    /// (4, 2) raw corner pixels, NaN rows for corners not seen (None: none seen). The flange
    /// pose is FK of the joint state interpolated from `push_joints` at `t_capture`, which must
    /// lie within the recorded span. Returns the update as a dict: `state`, `transition`
    /// (`(t, from, to)` or None), `frame_test` (dict or None), `pair`, `reestimation`,
    /// `conditioning`.
    #[pyo3(signature = (t_capture, left=None, right=None))]
    fn observe<'py>(
        &mut self,
        py: Python<'py>,
        t_capture: f64,
        left: Option<ArrayIn<'py>>,
        right: Option<ArrayIn<'py>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let obs = self.observation(t_capture, left.as_ref(), right.as_ref())?;
        let (cal, model, history) = (&mut self.cal, &self.model, &self.history);
        let update = py
            .detach(|| cal.observe(model, history, &obs))
            .map_err(err)?;
        update_dict(py, &update)
    }

    /// As `observe`, with the flange pose at the capture time given directly as a (4, 4)
    /// `base_T_flange` (no joint history needed).
    #[pyo3(signature = (base_T_flange, t_capture, left=None, right=None))]
    fn observe_pose<'py>(
        &mut self,
        py: Python<'py>,
        base_T_flange: ArrayIn<'py>,
        t_capture: f64,
        left: Option<ArrayIn<'py>>,
        right: Option<ArrayIn<'py>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let pose = array_to_pose(&base_T_flange, "base_T_flange")?;
        let obs = self.observation(t_capture, left.as_ref(), right.as_ref())?;
        let cal = &mut self.cal;
        let update = py.detach(|| cal.observe_pose(&pose, &obs)).map_err(err)?;
        update_dict(py, &update)
    }

    /// Forget every pair and the estimate; back to "uncalibrated" (logged at `t`). The joint
    /// history is kept.
    fn reset(&mut self, t: f64) {
        self.cal.reset(t);
    }

    /// "uncalibrated", "collecting", "calibrated", "suspect" or "recalibrating".
    #[getter]
    fn state(&self) -> &'static str {
        state_name(self.cal.state())
    }

    /// Time (s) of the transition into the current state (-inf before the first).
    #[getter]
    fn state_since(&self) -> f64 {
        self.cal.state_since_s()
    }

    /// The valid estimate's (4, 4) `base_T_cam` ("calibrated" and "suspect"), else None.
    #[getter]
    fn base_T_cam<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray2<f64>>> {
        self.cal
            .estimate()
            .map(|e| pose_to_array(&e.base_T_cam).into_pyarray(py))
    }

    /// The valid estimate with its uncertainty as a dict (`base_T_cam`, `status`,
    /// `rotation_std_deg` (3,), `translation_std_mm` (3,), `offset_flange` (3,) m,
    /// `offset_std_mm` (3,), `offset_status`, `covariance` (9, 9) of the tangent
    /// (v [m], w [rad], offset [m]), `rms_reprojection_px`, `robust_sigma_px`,
    /// `sigma_used_px`, `pairs_used`, `corners_used`), or None.
    fn estimate<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, PyDict>>> {
        self.cal
            .estimate()
            .map(|e| estimate_dict(py, e))
            .transpose()
    }

    /// Number of pairs in the pair set.
    #[getter]
    fn pair_count(&self) -> usize {
        self.cal.pairs().len()
    }

    /// Conditioning of the pair set: `pairs`, `spread_m` (3,), `rotation_spread_rad`,
    /// `well_conditioned`.
    fn conditioning<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        conditioning_dict(py, self.cal.conditioning())
    }

    /// Whether the arm should make an exploratory motion (collecting, and the pairs not yet
    /// well conditioned or the last candidate refused as imprecise).
    #[getter]
    fn needs_exploration(&self) -> bool {
        self.cal.needs_exploration()
    }

    /// Collecting: the predicted workspace error (m) of the last candidate refused as
    /// imprecise, or None.
    #[getter]
    fn imprecise_candidate(&self) -> Option<f64> {
        self.cal.imprecise_candidate_m()
    }

    /// The predicted RMS error (m) with which the valid estimate maps the calibrator's
    /// workspace box (or `workspace`, (2, 3) lower and upper corners in base), or None.
    #[pyo3(signature = (workspace=None))]
    fn predicted_error(&self, workspace: Option<ArrayIn<'_>>) -> PyResult<Option<f64>> {
        let region = match &workspace {
            None => self.cal.config().workspace,
            Some(a) => workspace_box(a)?,
        };
        Ok(self.cal.estimate().map(|e| e.predicted_error_m(&region)))
    }

    /// The logged transitions, oldest first, as `(t, from, to)` tuples.
    #[getter]
    fn transitions(&self) -> Vec<(f64, &'static str, &'static str)> {
        self.cal.transitions().map(transition_tuple).collect()
    }

    /// Number of transitions since construction (including those dropped from the log).
    #[getter]
    fn transitions_total(&self) -> usize {
        self.cal.transitions_total()
    }

    fn __repr__(&self) -> String {
        format!(
            "OnlineCalibrator(state='{}', pairs={})",
            state_name(self.cal.state()),
            self.cal.pairs().len()
        )
    }
}
