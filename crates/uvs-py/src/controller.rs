//! `uvs.Controller`: the Rust `Controller` (one tick per `step`).

use nalgebra::{Vector2, Vector3};
use numpy::IntoPyArray;
use numpy::ndarray::Array1;
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyDictMethods};
use uvs_core::controller::{
    CalibrationStall, CameraFrame, Controller as CoreController, ControllerConfig, Diagnostics,
    SkeletonFrame, TickInput,
};
use uvs_core::safety::{FilterStatus, SafetyFilterKind};

use crate::online::{corner_pixels, square_marker, state_name, update_dict, v3};
use crate::{ArrayIn, RobotModel, StereoRig, array_to_pose, err, pose_to_array, snake};
use uvs_core::calibration::MAX_MARKER_POINTS;

/// The keys `Controller(config=...)` accepts.
const CONFIG_KEYS: &str = "dt, fixed_base_T_cam, protective_distance, resume_hysteresis, \
     safety_filter, table_height, max_flange_speed, pixel_sigma, marker_side, flange_T_marker, \
     target_side, max_people, tracking_standoff, verify_timeout";

fn config_from_dict(d: Option<&Bound<'_, PyDict>>) -> PyResult<ControllerConfig> {
    let mut c = ControllerConfig::default();
    let Some(d) = d else { return Ok(c) };
    let mut marker_side = 0.06;
    let mut flange_T_marker: Option<nalgebra::Isometry3<f64>> = None;
    let mut marker_given = false;
    for (k, v) in d.iter() {
        let key: String = k
            .extract()
            .map_err(|_| PyTypeError::new_err("config: keys must be strings"))?;
        let float = |v: &Bound<'_, PyAny>| -> PyResult<f64> {
            v.extract::<f64>()
                .map_err(|_| PyTypeError::new_err(format!("config[{key:?}]: expected a number")))
        };
        match key.as_str() {
            "dt" => c.dt_s = float(&v)?,
            "protective_distance" => c.protective_distance_m = float(&v)?,
            "resume_hysteresis" => c.resume_hysteresis_m = float(&v)?,
            "reaction_time" => c.reaction_time_s = float(&v)?,
            "stopping_deceleration" => c.stopping_deceleration_mps2 = float(&v)?,
            "tracking_standoff" => c.tracking_standoff_m = float(&v)?,
            "verify_timeout" => c.verify_timeout_s = float(&v)?,
            "max_flange_speed" => c.max_flange_speed_m_s = float(&v)?,
            "pixel_sigma" => c.pixel_sigma_px = float(&v)?,
            "table_height" => c.table_height_m = if v.is_none() { None } else { Some(float(&v)?) },
            "target_side" => {
                let s = float(&v)?;
                if !(s.is_finite() && s > 0.0) {
                    return Err(PyValueError::new_err(format!(
                        "config[\"target_side\"]: expected a positive side (m), got {s}"
                    )));
                }
                let h = 0.5 * s;
                c.target_corners = [
                    Vector3::new(-h, h, 0.0),
                    Vector3::new(h, h, 0.0),
                    Vector3::new(h, -h, 0.0),
                    Vector3::new(-h, -h, 0.0),
                ];
            }
            "max_people" => {
                c.max_people = v.extract().map_err(|_| {
                    PyTypeError::new_err("config[\"max_people\"]: expected a non-negative int")
                })?
            }
            "safety_filter" => {
                let s: String = v.extract().map_err(|_| {
                    PyTypeError::new_err("config[\"safety_filter\"]: expected \"qp\" or \"none\"")
                })?;
                c.safety.kind = match s.as_str() {
                    "qp" => SafetyFilterKind::Qp,
                    "none" => SafetyFilterKind::None,
                    other => {
                        return Err(PyValueError::new_err(format!(
                            "config[\"safety_filter\"]: expected \"qp\" or \"none\", got {other:?}"
                        )));
                    }
                };
            }
            "fixed_base_T_cam" => {
                c.fixed_base_T_cam = if v.is_none() {
                    None
                } else {
                    let a: ArrayIn<'_> = v.extract().map_err(|_| {
                        PyTypeError::new_err(
                            "config[\"fixed_base_T_cam\"]: expected a (4, 4) array",
                        )
                    })?;
                    Some(array_to_pose(&a, "fixed_base_T_cam")?)
                }
            }
            "marker_side" => {
                marker_side = float(&v)?;
                marker_given = true;
            }
            "flange_T_marker" => {
                let a: ArrayIn<'_> = v.extract().map_err(|_| {
                    PyTypeError::new_err("config[\"flange_T_marker\"]: expected a (4, 4) array")
                })?;
                flange_T_marker = Some(array_to_pose(&a, "flange_T_marker")?);
                marker_given = true;
            }
            other => {
                return Err(PyValueError::new_err(format!(
                    "config: unknown key {other:?} (known: {CONFIG_KEYS})"
                )));
            }
        }
    }
    if marker_given {
        // The controller's default marker sits 30 mm in front of the flange.
        let pose =
            flange_T_marker.unwrap_or_else(|| nalgebra::Isometry3::translation(0.0, 0.0, 0.03));
        c.ee_marker = square_marker(marker_side, &pose)?;
    }
    Ok(c)
}

/// A camera frame from a dict: `t_capture` and optional corner arrays, (4, 2) for the target
/// and (`marker_points`, 2) for the end-effector marker.
fn camera_frame(d: &Bound<'_, PyDict>, marker_points: usize) -> PyResult<CameraFrame> {
    let mut frame = CameraFrame::default();
    let mut t = None;
    for (k, v) in d.iter() {
        let key: String = k
            .extract()
            .map_err(|_| PyTypeError::new_err("camera: keys must be strings"))?;
        let corners = |v: &Bound<'_, PyAny>,
                       count: usize|
         -> PyResult<[Option<Vector2<f64>>; MAX_MARKER_POINTS]> {
            if v.is_none() {
                return Ok([None; MAX_MARKER_POINTS]);
            }
            let a: ArrayIn<'_> = v.extract().map_err(|_| {
                PyTypeError::new_err(format!("camera[{key:?}]: expected a ({count}, 2) array"))
            })?;
            corner_pixels(Some(&a), &format!("camera[{key:?}]"), count)
        };
        let four = |v: &Bound<'_, PyAny>| -> PyResult<[Option<Vector2<f64>>; 4]> {
            let all = corners(v, 4)?;
            Ok([all[0], all[1], all[2], all[3]])
        };
        match key.as_str() {
            "t_capture" => {
                t = Some(v.extract::<f64>().map_err(|_| {
                    PyTypeError::new_err("camera[\"t_capture\"]: expected a number")
                })?)
            }
            "target_left" => frame.target_left = four(&v)?,
            "target_right" => frame.target_right = four(&v)?,
            "marker_left" => frame.marker_left = corners(&v, marker_points)?,
            "marker_right" => frame.marker_right = corners(&v, marker_points)?,
            other => {
                return Err(PyValueError::new_err(format!(
                    "camera: unknown key {other:?} (known: t_capture, target_left, \
                     target_right, marker_left, marker_right)"
                )));
            }
        }
    }
    frame.t_capture_s =
        t.ok_or_else(|| PyValueError::new_err("camera: missing key \"t_capture\""))?;
    Ok(frame)
}

fn filter_status_name(s: FilterStatus) -> &'static str {
    match s {
        FilterStatus::Passed => "passed",
        FilterStatus::Filtered => "filtered",
        FilterStatus::SafeStop(_) => "safe_stop",
        FilterStatus::Unfiltered => "unfiltered",
    }
}

fn tick_dict<'py>(
    py: Python<'py>,
    q_cmd: Option<Vec<f64>>,
    qdot_cmd: Option<Vec<f64>>,
    d: &Diagnostics,
) -> PyResult<Bound<'py, PyDict>> {
    let out = PyDict::new(py);
    out.set_item("q_cmd", q_cmd.map(|q| Array1::from(q).into_pyarray(py)))?;
    out.set_item(
        "qdot_cmd",
        qdot_cmd.map(|q| Array1::from(q).into_pyarray(py)),
    )?;
    out.set_item("t", d.t_s)?;
    out.set_item("mode", d.mode.name())?;
    out.set_item("calibration", state_name(d.calibration))?;
    out.set_item("fault", d.fault.map(|f| snake(&format!("{f:?}"))))?;
    out.set_item("flange", pose_to_array(&d.flange).into_pyarray(py))?;
    out.set_item(
        "base_T_cam",
        d.base_T_cam.map(|b| pose_to_array(&b).into_pyarray(py)),
    )?;
    out.set_item("target_base", d.target_base.map(|(p, _)| v3(py, &p)))?;
    out.set_item(
        "target_velocity_base",
        d.target_base.map(|(_, v)| v3(py, &v)),
    )?;
    out.set_item("target_cam", d.target_cam.map(|e| v3(py, &e.p_cam)))?;
    out.set_item(
        "target_status",
        d.target_cam.map(|e| snake(&format!("{:?}", e.status))),
    )?;
    out.set_item("mass_goal", v3(py, &d.mass_goal))?;
    out.set_item("goal_normal", d.goal_normal.map(|n| v3(py, &n)))?;
    out.set_item("mass_position", v3(py, &d.mass.x))?;
    out.set_item("min_human_distance", d.min_human_distance_m)?;
    out.set_item("min_table_distance", d.min_table_distance_m)?;
    out.set_item("min_self_distance", d.min_self_distance_m)?;
    out.set_item("untracked_joints", d.untracked_joints)?;
    out.set_item("unplaced_people", d.unplaced_people)?;
    out.set_item("separation_shortfall", d.separation_shortfall_m)?;
    out.set_item(
        "calibration_stall",
        d.calibration_stall.as_ref().map(CalibrationStall::name),
    )?;
    out.set_item("tracking_error", d.tracking_error_rad)?;
    out.set_item("pairs", d.pairs)?;
    out.set_item("filter_status", filter_status_name(d.filter.status))?;
    out.set_item(
        "calibration_update",
        d.calibration_update
            .as_ref()
            .map(|u| update_dict(py, u))
            .transpose()?,
    )?;
    Ok(out)
}

/// The controller (the Rust `Controller`): calibration, target filter, virtual mass, IK and the
/// QP safety filter under the supervisor modes, one tick per `step`.
#[pyclass(module = "uvs._uvs")]
pub struct Controller {
    ctrl: CoreController,
    dof: usize,
    joints_per_person: usize,
    max_people: usize,
}

#[pymethods]
impl Controller {
    /// `model`: the robot (tip = flange); `rig`: the stereo rig. `config`: a dict of overrides
    /// of the Rust `ControllerConfig` defaults: `dt` (s, 0.001), `fixed_base_T_cam` (4, 4: no
    /// online calibration; None: calibrate online), `protective_distance` (m, 0.10),
    /// `resume_hysteresis` (m, 0.10), `safety_filter` ("qp" or "none"), `table_height` (m in
    /// base, 0.0; None: no table), `max_flange_speed` (m/s, 1.0), `pixel_sigma` (px, 0.3),
    /// `marker_side` (m) and `flange_T_marker` (4, 4; default 30 mm along flange z): an
    /// end-effector marker of one square instead of the default marker cube (a 90 mm block
    /// 5 mm off the flange with 80 mm markers on its front and four sides), `target_side` (m, 0.08) of the target marker, `max_people` (2),
    /// `tracking_standoff` (m, 0.45: how far in front of the marker, along its normal, the
    /// flange tracks it), `verify_timeout` (s, 10; `inf`: never: an online calibration that no
    /// marker frame confirmed for this long stops the chase, mode `suspect`, and the arm goes
    /// back to the configuration the first calibration started from, to look).
    /// Unknown keys are a `ValueError`.
    #[new]
    #[pyo3(signature = (model, rig, config=None))]
    fn new(
        model: &RobotModel,
        rig: &StereoRig,
        config: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Self> {
        let config = config_from_dict(config)?;
        let joints_per_person = config.human.layout().joint_count();
        let max_people = config.max_people;
        let ctrl = CoreController::new(model.model.clone(), rig.rig, config).map_err(err)?;
        Ok(Self {
            dof: model.model.dof(),
            ctrl,
            joints_per_person,
            max_people,
        })
    }

    /// One control tick at time `t` (s) with the measured joints `q` (dof,).
    ///
    /// `camera`: a frame that arrived since the last tick, as a dict with `t_capture` (s) and
    /// any of `target_left`, `target_right` ((4, 2)), `marker_left`, `marker_right` ((K, 2),
    /// K the end-effector marker's corners: 20 for the default marker cube, face `k`'s at rows
    /// `4k..4k + 4`; 4 for a single square set by `marker_side`): raw corner pixels in OpenCV's
    /// order, a NaN row for a corner not detected (a missing key: none detected). `skeleton`: `(t_capture, people)` with `people` a list of (25, 3) Kinect v2
    /// joint arrays (m, base frame), at most `max_people`.
    ///
    /// Wrong shapes and types raise; non-finite joint values or skeleton joints are the
    /// controller's to handle (a safe stop with `fault` set), as on the robot. Returns a dict:
    /// `q_cmd`, `qdot_cmd` (dof,; None before the first valid joint reading, when there is
    /// nothing to command from and `fault` says why), `mode`, `calibration`, `fault` (None or
    /// a name), `untracked_joints`, `unplaced_people` (of the latest skeleton frame),
    /// `calibration_stall` (None, or why a calibration is unfinished 20 s after it began:
    /// `marker_rarely_seen`, `pairs_not_spread`, `estimate_imprecise`, `estimate_not_accepted`),
    /// `separation_shortfall` (m: how far the closest person is inside the protective
    /// separation their and the arm's speeds call for; negative: outside; -inf: nobody near),
    /// `flange`
    /// (4, 4) at the command, `base_T_cam` (4, 4 or None), `target_base`,
    /// `target_velocity_base`, `target_cam` ((3,) or None), `target_status`, `mass_goal`,
    /// `goal_normal` ((3,): the target normal the goal stands off along, in tracking; else
    /// None), `mass_position` (3,), `min_human_distance`, `min_table_distance`,
    /// `min_self_distance` (m, inf when nothing is near), `tracking_error` (rad), `pairs`,
    /// `filter_status`, `calibration_update` (as `OnlineCalibrator.observe`, or None).
    #[pyo3(signature = (t, q, camera=None, skeleton=None))]
    fn step<'py>(
        &mut self,
        py: Python<'py>,
        t: f64,
        q: ArrayIn<'py>,
        camera: Option<&Bound<'py, PyDict>>,
        skeleton: Option<(f64, Vec<ArrayIn<'py>>)>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let qv = q.as_array();
        if qv.shape() != [self.dof] {
            return Err(PyValueError::new_err(format!(
                "q: expected shape ({}), got {:?}",
                self.dof,
                qv.shape()
            )));
        }
        let q: Vec<f64> = qv.iter().copied().collect();
        let points = self.ctrl.config().ee_marker.len();
        let frame = camera.map(|c| camera_frame(c, points)).transpose()?;
        let people: Option<(f64, Vec<Vec<Vector3<f64>>>)> = match skeleton {
            None => None,
            Some((t_capture, people)) => {
                if people.len() > self.max_people {
                    return Err(PyValueError::new_err(format!(
                        "skeleton: {} people, the controller tracks at most {} (config \
                         \"max_people\")",
                        people.len(),
                        self.max_people
                    )));
                }
                let n = self.joints_per_person;
                let mut out = Vec::with_capacity(people.len());
                for (i, p) in people.iter().enumerate() {
                    let v = p.as_array();
                    if v.shape() != [n, 3] {
                        return Err(PyValueError::new_err(format!(
                            "skeleton person {i}: expected shape ({n}, 3), got {:?}",
                            v.shape()
                        )));
                    }
                    out.push(
                        (0..n)
                            .map(|j| Vector3::new(v[[j, 0]], v[[j, 1]], v[[j, 2]]))
                            .collect(),
                    );
                }
                Some((t_capture, out))
            }
        };
        let ctrl = &mut self.ctrl;
        let (q_cmd, qdot_cmd, diagnostics) = py.detach(|| {
            let slices: Vec<&[Vector3<f64>]> = people
                .as_ref()
                .map(|(_, p)| p.iter().map(Vec::as_slice).collect())
                .unwrap_or_default();
            let input = TickInput {
                t_s: t,
                q: &q,
                camera: frame.as_ref(),
                skeleton: people.as_ref().map(|(t_capture, _)| SkeletonFrame {
                    t_capture_s: *t_capture,
                    people: &slices,
                }),
            };
            let tick = ctrl.step(&input);
            (
                tick.command.map(|c| c.q_cmd.to_vec()),
                tick.command.map(|c| c.qdot_cmd.to_vec()),
                *tick.diagnostics,
            )
        });
        tick_dict(py, q_cmd, qdot_cmd, &diagnostics)
    }

    /// The current mode: "uncalibrated", "calibrating", "tracking", "suspect",
    /// "recalibrating", "holding" or "stopped".
    #[getter]
    fn mode(&self) -> &'static str {
        self.ctrl.mode().name()
    }

    /// `base_T_cam` in use (4, 4): the fixed one or the calibrator's estimate; None if neither.
    #[getter]
    fn base_T_cam<'py>(&self, py: Python<'py>) -> Option<Bound<'py, numpy::PyArray2<f64>>> {
        self.ctrl
            .base_T_cam()
            .map(|b| pose_to_array(&b).into_pyarray(py))
    }

    /// The calibrator's state (as `OnlineCalibrator.state`).
    #[getter]
    fn calibration_state(&self) -> &'static str {
        state_name(self.ctrl.calibrator().state())
    }

    /// Control period (s).
    #[getter]
    fn dt(&self) -> f64 {
        self.ctrl.config().dt_s
    }

    fn __repr__(&self) -> String {
        format!(
            "Controller(mode='{}', dof={})",
            self.ctrl.mode().name(),
            self.dof
        )
    }
}
