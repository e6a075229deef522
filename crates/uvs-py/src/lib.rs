//! Python bindings of uvs: the native module `uvs._uvs`, re-exported by the `uvs` package.
//!
//! Arrays go in as anything numpy can turn into float64 and come out as float64 numpy arrays.
//! Every shape is checked on entry and a wrong one is a `ValueError` that names the argument, the
//! expected shape and the one given. Long computations release the GIL.

use nalgebra::{
    Isometry3, Matrix2, Matrix3, Matrix3x4, Rotation3, Translation3, UnitQuaternion, Vector2,
    Vector3,
};
use numpy::ndarray::{Array1, Array2, Array3, ArrayViewD};
use numpy::{AllowTypeChange, IntoPyArray, PyArray1, PyArray2, PyArray3, PyArrayLikeDyn};
use pyo3::exceptions::{PyFileNotFoundError, PyValueError};
use pyo3::prelude::*;
use uvs_core::calibration::{Method, SolverConfig};
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_core::ik::{IkSettings, IkSolver, IkStatus};
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::RobotModel as CoreModel;
use uvs_core::{registration, triangulation};

mod controller;
mod distance;
mod online;
mod simulate;
mod vision;

type ArrayIn<'py> = PyArrayLikeDyn<'py, f64, AllowTypeChange>;
/// `(R, t)` as numpy arrays.
type RotationTranslation<'py> = (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray1<f64>>);

/// A Python integer as a count in `[0, usize::MAX]`: one out of that range is a `ValueError`
/// naming `name` (pyo3 alone would raise an `OverflowError`), anything but an integer a
/// `TypeError` naming it.
fn count(name: &str, v: Option<&Bound<'_, PyAny>>) -> PyResult<Option<usize>> {
    v.map(|v| {
        if !v.is_instance_of::<pyo3::types::PyInt>() {
            return Err(pyo3::exceptions::PyTypeError::new_err(format!(
                "{name}: expected an integer, got {v}"
            )));
        }
        v.extract::<usize>().map_err(|_| {
            PyValueError::new_err(format!(
                "{name}: expected an integer in [0, {}], got {v}",
                usize::MAX
            ))
        })
    })
    .transpose()
}

/// A checked view of an input array: `expected` gives each dimension (`None` = any size).
fn shaped<'a>(
    a: &'a ArrayIn<'_>,
    name: &str,
    expected: &[Option<usize>],
) -> PyResult<ArrayViewD<'a, f64>> {
    let view = a.as_array();
    let ok = view.ndim() == expected.len()
        && view
            .shape()
            .iter()
            .zip(expected)
            .all(|(got, want)| want.is_none_or(|w| *got == w));
    if !ok {
        let want: Vec<String> = expected
            .iter()
            .map(|d| d.map_or("N".to_string(), |v| v.to_string()))
            .collect();
        return Err(PyValueError::new_err(format!(
            "{name}: expected shape ({}), got {:?}",
            want.join(", "),
            view.shape()
        )));
    }
    if let Some(bad) = view.iter().find(|v| !v.is_finite()) {
        return Err(PyValueError::new_err(format!(
            "{name}: contains a non-finite value ({bad})"
        )));
    }
    Ok(view)
}

fn err(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

fn pose_to_array(t: &Isometry3<f64>) -> Array2<f64> {
    let m = t.to_homogeneous();
    Array2::from_shape_fn((4, 4), |(i, j)| m[(i, j)])
}

/// A 4×4 homogeneous transform from numpy, with a rotation block that must be orthonormal.
fn array_to_pose(a: &ArrayIn<'_>, name: &str) -> PyResult<Isometry3<f64>> {
    let v = shaped(a, name, &[Some(4), Some(4)])?;
    let r = Matrix3::from_fn(|i, j| v[[i, j]]);
    let orthonormal = (r.transpose() * r - Matrix3::identity()).abs().max() < 1e-6;
    let bottom = [v[[3, 0]], v[[3, 1]], v[[3, 2]], v[[3, 3]]];
    if !orthonormal || r.determinant() < 0.0 || bottom != [0.0, 0.0, 0.0, 1.0] {
        return Err(PyValueError::new_err(format!(
            "{name}: not a rigid transform (the rotation block must be orthonormal with det +1 \
             and the last row [0, 0, 0, 1])"
        )));
    }
    let rot = UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(r));
    Ok(Isometry3::from_parts(
        Translation3::new(v[[0, 3]], v[[1, 3]], v[[2, 3]]),
        rot,
    ))
}

/// The result of `RobotModel.ik`.
#[pyclass(module = "uvs._uvs", frozen, get_all)]
pub struct IkResult {
    /// Joint configuration found (always within the limits), shape (dof,).
    q: Py<PyArray1<f64>>,
    /// "converged", "max_iterations" or "unreachable".
    status: &'static str,
    /// Iterations used.
    iterations: usize,
    /// Tip position error at `q` (m).
    position_error: f64,
    /// Tip rotation error at `q` (rad).
    rotation_error: f64,
}

#[pymethods]
impl IkResult {
    fn __repr__(&self) -> String {
        format!(
            "IkResult(status='{}', iterations={}, position_error={:.3e}, rotation_error={:.3e})",
            self.status, self.iterations, self.position_error, self.rotation_error
        )
    }
}

/// An immutable serial-chain robot model (from URDF) with forward and inverse kinematics.
#[pyclass(module = "uvs._uvs", frozen)]
pub struct RobotModel {
    model: CoreModel,
}

impl RobotModel {
    fn q_vec(&self, q: &ArrayIn<'_>, name: &str) -> PyResult<Vec<f64>> {
        let v = shaped(q, name, &[Some(self.model.dof())])?;
        Ok(v.iter().copied().collect())
    }

    fn forward(&self, q: &[f64]) -> PyResult<Kinematics> {
        let mut kin = Kinematics::new(&self.model);
        kin.forward(&self.model, q).map_err(err)?;
        Ok(kin)
    }
}

#[pymethods]
impl RobotModel {
    /// Load the chain from `base` to `tip` of a URDF file. `base` defaults to the root above the
    /// tip, `tip` to the end of the chain when the tree does not branch.
    #[staticmethod]
    #[pyo3(signature = (path, base=None, tip=None))]
    fn from_urdf(
        path: std::path::PathBuf,
        base: Option<&str>,
        tip: Option<&str>,
    ) -> PyResult<Self> {
        let text = std::fs::read_to_string(&path).map_err(|e| {
            let msg = format!("{}: {e}", path.display());
            if e.kind() == std::io::ErrorKind::NotFound {
                PyFileNotFoundError::new_err(msg)
            } else {
                PyValueError::new_err(msg)
            }
        })?;
        let model =
            CoreModel::from_urdf_str(&text, &path.display().to_string(), base, tip).map_err(err)?;
        Ok(Self { model })
    }

    /// The Stäubli TX90 shipped with uvs (base `base_link`, tip `flange`).
    #[staticmethod]
    fn tx90() -> Self {
        Self {
            model: CoreModel::tx90(),
        }
    }

    /// Number of joint coordinates.
    #[getter]
    fn dof(&self) -> usize {
        self.model.dof()
    }

    /// Names of the moving joints, in coordinate order.
    #[getter]
    fn joint_names(&self) -> Vec<String> {
        self.model.joint_names().map(str::to_string).collect()
    }

    /// Names of the links of the chain, base first, tip last (the rows of `link_poses`).
    #[getter]
    fn link_names(&self) -> Vec<String> {
        self.model.links().iter().map(|l| l.name.clone()).collect()
    }

    /// Position limits, shape (dof, 2): [lower, upper] (rad or m; ±inf for continuous joints).
    #[getter]
    fn limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray2<f64>> {
        let (lo, hi) = (self.model.lower_limits(), self.model.upper_limits());
        Array2::from_shape_fn(
            (self.model.dof(), 2),
            |(i, j)| if j == 0 { lo[i] } else { hi[i] },
        )
        .into_pyarray(py)
    }

    /// Velocity limits, shape (dof,) (rad/s or m/s).
    #[getter]
    fn velocity_limits<'py>(&self, py: Python<'py>) -> Bound<'py, PyArray1<f64>> {
        Array1::from(self.model.velocity_limits().to_vec()).into_pyarray(py)
    }

    /// Tip pose in the base frame, (4, 4), at configuration `q` (dof,).
    fn fk<'py>(&self, py: Python<'py>, q: ArrayIn<'py>) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.q_vec(&q, "q")?;
        let kin = self.forward(&q)?;
        Ok(pose_to_array(kin.tip_pose()).into_pyarray(py))
    }

    /// Pose in the base frame of every link of the chain, (L, 4, 4), in `link_names` order.
    fn link_poses<'py>(
        &self,
        py: Python<'py>,
        q: ArrayIn<'py>,
    ) -> PyResult<Bound<'py, PyArray3<f64>>> {
        let q = self.q_vec(&q, "q")?;
        let kin = self.forward(&q)?;
        let poses = kin.link_poses();
        let mut out = Array3::zeros((poses.len(), 4, 4));
        for (k, p) in poses.iter().enumerate() {
            let m = p.to_homogeneous();
            for i in 0..4 {
                for j in 0..4 {
                    out[[k, i, j]] = m[(i, j)];
                }
            }
        }
        Ok(out.into_pyarray(py))
    }

    /// Geometric Jacobian of the tip origin, (6, dof): rows 0–2 linear velocity, rows 3–5
    /// angular velocity, both in the base frame (Pinocchio's LOCAL_WORLD_ALIGNED).
    fn jacobian<'py>(
        &self,
        py: Python<'py>,
        q: ArrayIn<'py>,
    ) -> PyResult<Bound<'py, PyArray2<f64>>> {
        let q = self.q_vec(&q, "q")?;
        let mut kin = self.forward(&q)?;
        let j = kin.tip_jacobian(&self.model);
        Ok(Array2::from_shape_fn((6, self.model.dof()), |(r, c)| j[(r, c)]).into_pyarray(py))
    }

    /// Damped-least-squares IK: `q` with the tip at the (4, 4) pose `T` (base frame), from the
    /// seed `q0`. Keyword settings as in the Rust `IkSettings` (tolerances in m and rad,
    /// weights of the squared errors).
    #[pyo3(signature = (
        T, q0, *, max_iterations=None, position_tolerance=None, rotation_tolerance=None,
        position_weight=None, rotation_weight=None
    ))]
    #[allow(clippy::too_many_arguments)]
    fn ik<'py>(
        &self,
        py: Python<'py>,
        T: ArrayIn<'py>,
        q0: ArrayIn<'py>,
        max_iterations: Option<&Bound<'py, PyAny>>,
        position_tolerance: Option<f64>,
        rotation_tolerance: Option<f64>,
        position_weight: Option<f64>,
        rotation_weight: Option<f64>,
    ) -> PyResult<IkResult> {
        let target = array_to_pose(&T, "T")?;
        let seed = self.q_vec(&q0, "q0")?;
        let d = IkSettings::default();
        let settings = IkSettings {
            max_iterations: count("max_iterations", max_iterations)?.unwrap_or(d.max_iterations),
            position_tolerance_m: position_tolerance.unwrap_or(d.position_tolerance_m),
            rotation_tolerance_rad: rotation_tolerance.unwrap_or(d.rotation_tolerance_rad),
            position_weight: position_weight.unwrap_or(d.position_weight),
            rotation_weight: rotation_weight.unwrap_or(d.rotation_weight),
            ..d
        };
        let mut solver = IkSolver::new(&self.model, settings).map_err(err)?;
        let mut q = vec![0.0; self.model.dof()];
        let model = &self.model;
        let report = py
            .detach(|| solver.solve(model, &target, &seed, &mut q))
            .map_err(err)?;
        Ok(IkResult {
            q: Array1::from(q).into_pyarray(py).unbind(),
            status: match report.status {
                IkStatus::Converged => "converged",
                IkStatus::MaxIterations => "max_iterations",
                IkStatus::Unreachable => "unreachable",
            },
            iterations: report.iterations,
            position_error: report.position_error_m,
            rotation_error: report.rotation_error_rad,
        })
    }

    /// The collision capsules of the chain in the base frame at `q`: a list of
    /// `(link_name, a (3,), b (3,), radius)` (axis end points in m).
    #[allow(clippy::type_complexity)]
    fn capsules<'py>(
        &self,
        py: Python<'py>,
        q: ArrayIn<'py>,
    ) -> PyResult<
        Vec<(
            String,
            Bound<'py, PyArray1<f64>>,
            Bound<'py, PyArray1<f64>>,
            f64,
        )>,
    > {
        let q = self.q_vec(&q, "q")?;
        let kin = self.forward(&q)?;
        let v = |p: &Vector3<f64>| Array1::from(vec![p.x, p.y, p.z]).into_pyarray(py);
        Ok(distance::robot_capsules(&self.model, kin.link_poses())
            .iter()
            .map(|(i, c)| {
                (
                    self.model.links()[*i].name.clone(),
                    v(&c.a),
                    v(&c.b),
                    c.radius,
                )
            })
            .collect())
    }

    /// uvs-core's distance query at `q`: every pair of a robot capsule and an obstacle (and,
    /// with `self_collision`, of two links at least 3 joints apart) closer than `influence`
    /// (m). Obstacles: `capsules`, a list of `(a (3,), b (3,), radius)`; `boxes`, a list of
    /// `(base_T_box (4, 4), half_extents (3,))`; `table_height`, the top of a table (the
    /// solid below z = table_height). Returns a list of dicts: `link` (name), `other`
    /// (`("capsule", i)`, `("box", i)`, `("table", 0)` or `("link", name)`), `distance` (m,
    /// negative = penetration), `p_robot`, `p_other` (3,), `normal` (3,, from the other
    /// towards the robot).
    #[pyo3(signature = (q, *, capsules=None, boxes=None, table_height=None, influence=0.3, self_collision=true))]
    #[allow(clippy::type_complexity, clippy::too_many_arguments)]
    fn distances<'py>(
        &self,
        py: Python<'py>,
        q: ArrayIn<'py>,
        capsules: Option<Vec<(ArrayIn<'py>, ArrayIn<'py>, f64)>>,
        boxes: Option<Vec<(ArrayIn<'py>, ArrayIn<'py>)>>,
        table_height: Option<f64>,
        influence: f64,
        self_collision: bool,
    ) -> PyResult<Vec<Bound<'py, pyo3::types::PyDict>>> {
        use pyo3::types::PyDictMethods;
        use uvs_core::distance::{
            DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, ObstacleShape, PairOther,
        };
        let q = self.q_vec(&q, "q")?;
        let mut obstacles = Vec::new();
        // (kind name, index within its kind) of every obstacle.
        let mut names: Vec<(&'static str, usize)> = Vec::new();
        if let Some(h) = table_height {
            if !h.is_finite() {
                return Err(PyValueError::new_err(format!(
                    "table_height: expected a finite height, got {h}"
                )));
            }
            obstacles.push(Obstacle {
                shape: ObstacleShape::HalfSpace {
                    point: Vector3::new(0.0, 0.0, h),
                    normal: Vector3::z_axis(),
                },
                kind: ObstacleKind::Table,
            });
            names.push(("table", 0));
        }
        for (i, (a, b, r)) in capsules.unwrap_or_default().iter().enumerate() {
            let p = |x: &ArrayIn<'_>, n: &str| -> PyResult<Vector3<f64>> {
                let v = shaped(x, &format!("capsules[{i}].{n}"), &[Some(3)])?;
                Ok(Vector3::new(v[0], v[1], v[2]))
            };
            if !(r.is_finite() && *r >= 0.0) {
                return Err(PyValueError::new_err(format!(
                    "capsules[{i}].radius: expected a finite radius >= 0, got {r}"
                )));
            }
            obstacles.push(Obstacle {
                shape: ObstacleShape::Capsule(uvs_core::robot::Capsule {
                    a: p(a, "a")?,
                    b: p(b, "b")?,
                    radius: *r,
                }),
                kind: ObstacleKind::Static,
            });
            names.push(("capsule", i));
        }
        for (i, (pose, half)) in boxes.unwrap_or_default().iter().enumerate() {
            let base_T_box = array_to_pose(pose, &format!("boxes[{i}].base_T_box"))?;
            let h = shaped(half, &format!("boxes[{i}].half_extents"), &[Some(3)])?;
            obstacles.push(Obstacle {
                shape: ObstacleShape::Cuboid {
                    base_T_box,
                    half_extents: Vector3::new(h[0], h[1], h[2]),
                },
                kind: ObstacleKind::Static,
            });
            names.push(("box", i));
        }
        let settings = DistanceSettings {
            influence_m: influence,
            self_collision,
            ..DistanceSettings::default()
        };
        let mut query = DistanceQuery::new(&self.model, obstacles.len(), settings).map_err(err)?;
        let kin = self.forward(&q)?;
        let pairs = py
            .detach(|| {
                query
                    .compute(kin.link_poses(), &obstacles)
                    .map(<[_]>::to_vec)
            })
            .map_err(err)?;
        let links = self.model.links();
        let v = |p: &Vector3<f64>| Array1::from(vec![p.x, p.y, p.z]).into_pyarray(py);
        pairs
            .iter()
            .map(|p| {
                let d = pyo3::types::PyDict::new(py);
                d.set_item("link", &links[p.link].name)?;
                match p.other {
                    PairOther::Obstacle(k) => d.set_item("other", names[k])?,
                    PairOther::Link(l) => d.set_item("other", ("link", &links[l].name))?,
                }
                d.set_item("distance", p.distance_m)?;
                d.set_item("p_robot", v(&p.p_robot))?;
                d.set_item("p_other", v(&p.p_other))?;
                d.set_item("normal", v(&p.normal))?;
                Ok(d)
            })
            .collect()
    }

    fn __repr__(&self) -> String {
        format!(
            "RobotModel(name='{}', dof={}, base='{}', tip='{}')",
            self.model.name(),
            self.model.dof(),
            self.model.links()[0].name,
            self.model.links()[self.model.tip_index()].name
        )
    }
}

/// Linear least-squares triangulation (the paper's eqs. 1–6) of N points seen in two views.
///
/// `P_left`, `P_right`: (3, 4) projection matrices; `x_left`, `x_right`: (N, 2) pixels
/// (undistorted). Returns (N, 3) points in the frame of the projection matrices.
#[pyfunction]
#[allow(non_snake_case)]
fn triangulate<'py>(
    py: Python<'py>,
    P_left: ArrayIn<'py>,
    P_right: ArrayIn<'py>,
    x_left: ArrayIn<'py>,
    x_right: ArrayIn<'py>,
) -> PyResult<Bound<'py, PyArray2<f64>>> {
    let pl = shaped(&P_left, "P_left", &[Some(3), Some(4)])?;
    let pr = shaped(&P_right, "P_right", &[Some(3), Some(4)])?;
    let xl = shaped(&x_left, "x_left", &[None, Some(2)])?;
    let n = xl.shape()[0];
    let xr = shaped(&x_right, "x_right", &[Some(n), Some(2)])?;
    let pl = Matrix3x4::from_fn(|i, j| pl[[i, j]]);
    let pr = Matrix3x4::from_fn(|i, j| pr[[i, j]]);
    let pixels: Vec<(Vector2<f64>, Vector2<f64>)> = (0..n)
        .map(|i| {
            (
                Vector2::new(xl[[i, 0]], xl[[i, 1]]),
                Vector2::new(xr[[i, 0]], xr[[i, 1]]),
            )
        })
        .collect();
    let points = py.detach(|| {
        pixels
            .iter()
            .enumerate()
            .map(|(i, (l, r))| {
                let views = [
                    triangulation::View {
                        p: pl,
                        pixel: *l,
                        cov: Matrix2::identity(),
                    },
                    triangulation::View {
                        p: pr,
                        pixel: *r,
                        cov: Matrix2::identity(),
                    },
                ];
                triangulation::triangulate_linear(&views)
                    .map(|t| t.p)
                    .map_err(|e| format!("point {i}: {e}"))
            })
            .collect::<Result<Vec<Vector3<f64>>, String>>()
    });
    let points = points.map_err(PyValueError::new_err)?;
    Ok(Array2::from_shape_fn((n, 3), |(i, j)| points[i][j]).into_pyarray(py))
}

/// Rigid registration (the paper's eqs. 9–12, with (11) corrected to map A onto B):
/// `(R, t)` minimising Σ‖B_i − (R·A_i + t)‖² for (N, 3) arrays A and B.
#[pyfunction]
#[allow(non_snake_case)]
fn rigid_transform<'py>(
    py: Python<'py>,
    A: ArrayIn<'py>,
    B: ArrayIn<'py>,
) -> PyResult<RotationTranslation<'py>> {
    let a = shaped(&A, "A", &[None, Some(3)])?;
    let n = a.shape()[0];
    let b = shaped(&B, "B", &[Some(n), Some(3)])?;
    let a: Vec<Vector3<f64>> = (0..n)
        .map(|i| Vector3::new(a[[i, 0]], a[[i, 1]], a[[i, 2]]))
        .collect();
    let b: Vec<Vector3<f64>> = (0..n)
        .map(|i| Vector3::new(b[[i, 0]], b[[i, 1]], b[[i, 2]]))
        .collect();
    let fit = registration::rigid_transform(&a, &b).map_err(err)?;
    let r = fit.b_T_a.rotation.to_rotation_matrix();
    let t = fit.b_T_a.translation.vector;
    Ok((
        Array2::from_shape_fn((3, 3), |(i, j)| r[(i, j)]).into_pyarray(py),
        Array1::from(vec![t.x, t.y, t.z]).into_pyarray(py),
    ))
}

/// A calibrated stereo pair: intrinsics of both cameras and eq. 7's extrinsics (a point X in the
/// left-camera frame is `R_lr·X + t_lr` in the right camera).
#[pyclass(module = "uvs._uvs", frozen)]
pub struct StereoRig {
    rig: uvs_core::stereo::StereoRig,
}

fn camera(
    k: &ArrayIn<'_>,
    name: &str,
    size: (u32, u32),
    distortion: Option<&ArrayIn<'_>>,
) -> PyResult<PinholeCamera> {
    let k = shaped(k, name, &[Some(3), Some(3)])?;
    if k[[0, 1]] != 0.0
        || k[[1, 0]] != 0.0
        || k[[2, 0]] != 0.0
        || k[[2, 1]] != 0.0
        || k[[2, 2]] != 1.0
    {
        return Err(PyValueError::new_err(format!(
            "{name}: expected [[fx, 0, cx], [0, fy, cy], [0, 0, 1]] (no skew)"
        )));
    }
    let cam = PinholeCamera::new(k[[0, 0]], k[[1, 1]], k[[0, 2]], k[[1, 2]], size.0, size.1)
        .map_err(|e| PyValueError::new_err(format!("{name}: {e}")))?;
    match distortion {
        None => Ok(cam),
        Some(d) => {
            let d = shaped(d, "distortion", &[Some(5)])?;
            cam.with_distortion(Distortion {
                k1: d[0],
                k2: d[1],
                p1: d[2],
                p2: d[3],
                k3: d[4],
            })
            .map_err(err)
        }
    }
}

#[pymethods]
impl StereoRig {
    /// `K_left`, `K_right`: (3, 3) camera matrices; `R_lr` (3, 3), `t_lr` (3,) in m; `size`:
    /// (width, height) in px; `distortion`: OpenCV's (k1, k2, p1, p2, k3), the same for both
    /// cameras, or None.
    #[new]
    #[pyo3(signature = (K_left, K_right, R_lr, t_lr, size, distortion=None))]
    fn new(
        K_left: ArrayIn<'_>,
        K_right: ArrayIn<'_>,
        R_lr: ArrayIn<'_>,
        t_lr: ArrayIn<'_>,
        size: (u32, u32),
        distortion: Option<ArrayIn<'_>>,
    ) -> PyResult<Self> {
        let left = camera(&K_left, "K_left", size, distortion.as_ref())?;
        let right = camera(&K_right, "K_right", size, distortion.as_ref())?;
        let r = shaped(&R_lr, "R_lr", &[Some(3), Some(3)])?;
        let t = shaped(&t_lr, "t_lr", &[Some(3)])?;
        let rig = uvs_core::stereo::StereoRig::new(
            left,
            right,
            Matrix3::from_fn(|i, j| r[[i, j]]),
            Vector3::new(t[0], t[1], t[2]),
        )
        .map_err(err)?;
        Ok(Self { rig })
    }

    /// Pixels (raw, distorted) of (N, 3) left-camera points in both images: (x_left, x_right),
    /// each (N, 2); NaN rows for points behind a camera.
    #[allow(clippy::type_complexity)]
    fn project<'py>(
        &self,
        py: Python<'py>,
        p_cam: ArrayIn<'py>,
    ) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>)> {
        let p = shaped(&p_cam, "p_cam", &[None, Some(3)])?;
        let n = p.shape()[0];
        let mut l = Array2::from_elem((n, 2), f64::NAN);
        let mut r = Array2::from_elem((n, 2), f64::NAN);
        for i in 0..n {
            if let Some(px) = self
                .rig
                .project(&Vector3::new(p[[i, 0]], p[[i, 1]], p[[i, 2]]))
            {
                l[[i, 0]] = px.left.x;
                l[[i, 1]] = px.left.y;
                r[[i, 0]] = px.right.x;
                r[[i, 1]] = px.right.y;
            }
        }
        Ok((l.into_pyarray(py), r.into_pyarray(py)))
    }

    /// The rig of a `RIG.toml` file (what `uvs-cli calibrate-rig` writes): both cameras'
    /// intrinsics and distortion, and the stereo extrinsics. `path`: str or path-like. Raises
    /// `OSError` when it cannot be read, `ValueError` naming the key of a bad file.
    #[staticmethod]
    fn from_file(path: std::path::PathBuf) -> PyResult<Self> {
        Ok(Self {
            rig: vision::rig_from_file(path)?,
        })
    }

    /// Distance between the camera centres (m).
    #[getter]
    fn baseline(&self) -> f64 {
        self.rig.baseline_m()
    }

    /// Projection matrices of undistorted pixels, (P_left, P_right), each (3, 4).
    #[allow(clippy::type_complexity)]
    fn projection_matrices<'py>(
        &self,
        py: Python<'py>,
    ) -> (Bound<'py, PyArray2<f64>>, Bound<'py, PyArray2<f64>>) {
        let (pl, pr) = self.rig.projection_matrices();
        (
            Array2::from_shape_fn((3, 4), |(i, j)| pl[(i, j)]).into_pyarray(py),
            Array2::from_shape_fn((3, 4), |(i, j)| pr[(i, j)]).into_pyarray(py),
        )
    }
}

/// Batch camera-to-base calibration from recorded data (like OpenCV's hand-eye functions):
/// `p_base` (N, 3) marker points from FK, `x_left`, `x_right` (N, 2) their raw pixels.
/// `method="ml"` (SVD, then maximum likelihood in pixels) or `"svd"` (eqs. 9–12 only).
/// Returns `(base_T_cam (4, 4), report)`, the report a dict with `status`,
/// `rotation_std_deg` (3,), `translation_std_mm` (3,), `rms_reprojection_px`, `points_used`,
/// `spread_m` (3,) and `svd_base_T_cam` (4, 4). Raises `ValueError` when no estimate exists
/// (too few or degenerate points), naming why.
#[pyfunction]
#[pyo3(signature = (rig, p_base, x_left, x_right, method="ml", pixel_sigma=0.3))]
fn calibrate_extrinsics<'py>(
    py: Python<'py>,
    rig: &StereoRig,
    p_base: ArrayIn<'py>,
    x_left: ArrayIn<'py>,
    x_right: ArrayIn<'py>,
    method: &str,
    pixel_sigma: f64,
) -> PyResult<(Bound<'py, PyArray2<f64>>, Bound<'py, pyo3::types::PyDict>)> {
    use pyo3::types::PyDictMethods;
    let method = match method {
        "ml" => Method::MaximumLikelihood,
        "svd" => Method::Svd,
        other => {
            return Err(PyValueError::new_err(format!(
                "method: expected \"ml\" or \"svd\", got {other:?}"
            )));
        }
    };
    let p = shaped(&p_base, "p_base", &[None, Some(3)])?;
    let n = p.shape()[0];
    let l = shaped(&x_left, "x_left", &[Some(n), Some(2)])?;
    let r = shaped(&x_right, "x_right", &[Some(n), Some(2)])?;
    let points: Vec<Vector3<f64>> = (0..n)
        .map(|i| Vector3::new(p[[i, 0]], p[[i, 1]], p[[i, 2]]))
        .collect();
    let left: Vec<Vector2<f64>> = (0..n).map(|i| Vector2::new(l[[i, 0]], l[[i, 1]])).collect();
    let right: Vec<Vector2<f64>> = (0..n).map(|i| Vector2::new(r[[i, 0]], r[[i, 1]])).collect();
    let config = SolverConfig {
        pixel_sigma_px: pixel_sigma,
        ..SolverConfig::default()
    };
    let core_rig = rig.rig;
    let report = py
        .detach(|| {
            uvs_core::calibration::calibrate_extrinsics(
                &core_rig, &points, &left, &right, method, &config,
            )
        })
        .map_err(err)?;
    let Some(estimate) = report.estimate else {
        return Err(PyValueError::new_err(format!(
            "no estimate: {:?} (spread of the points {:?} m)",
            report.status, report.conditioning.spread_m
        )));
    };
    let dict = pyo3::types::PyDict::new(py);
    let v3 = |v: Vector3<f64>| vec![v.x, v.y, v.z];
    dict.set_item("status", format!("{:?}", report.status).to_lowercase())?;
    dict.set_item(
        "rotation_std_deg",
        Array1::from(v3(estimate.rotation_std_deg)).into_pyarray(py),
    )?;
    dict.set_item(
        "translation_std_mm",
        Array1::from(v3(estimate.translation_std_mm)).into_pyarray(py),
    )?;
    dict.set_item("rms_reprojection_px", estimate.rms_reprojection_px)?;
    dict.set_item("points_used", estimate.corners_used)?;
    dict.set_item(
        "spread_m",
        Array1::from(v3(report.conditioning.spread_m)).into_pyarray(py),
    )?;
    dict.set_item(
        "svd_base_T_cam",
        pose_to_array(&estimate.svd_base_T_cam).into_pyarray(py),
    )?;
    Ok((pose_to_array(&estimate.base_T_cam).into_pyarray(py), dict))
}

/// snake_case name of a Debug-printed enum variant (`NeedsStereo` → `needs_stereo`).
fn snake(debug: &str) -> String {
    let mut out = String::new();
    for (i, c) in debug.chars().enumerate() {
        if c.is_ascii_uppercase() {
            if i > 0 {
                out.push('_');
            }
            out.push(c.to_ascii_lowercase());
        } else {
            out.push(c);
        }
    }
    out
}

/// The target filter (EKF) in the left-camera frame: predict to a time, update with the
/// stereo pixels of the target's centre at their capture time.
#[pyclass(module = "uvs._uvs")]
pub struct TargetEkf {
    ekf: uvs_core::ekf::TargetEkf,
}

#[pymethods]
impl TargetEkf {
    /// `rig`: the stereo rig; keywords override the defaults of the Rust `TargetEkfConfig`
    /// (`pixel_sigma` px, `acceleration_psd` m²/s³, `gate_probability`, `lost_after` s,
    /// `constant_acceleration` to use the (p, v, a) model).
    #[new]
    #[pyo3(signature = (rig, *, pixel_sigma=None, acceleration_psd=None, gate_probability=None, lost_after=None, constant_acceleration=false))]
    fn new(
        rig: &StereoRig,
        pixel_sigma: Option<f64>,
        acceleration_psd: Option<f64>,
        gate_probability: Option<f64>,
        lost_after: Option<f64>,
        constant_acceleration: bool,
    ) -> PyResult<Self> {
        let d = uvs_core::ekf::TargetEkfConfig::default();
        let config = uvs_core::ekf::TargetEkfConfig {
            pixel_sigma_px: pixel_sigma.unwrap_or(d.pixel_sigma_px),
            acceleration_psd_m2_s3: acceleration_psd.unwrap_or(d.acceleration_psd_m2_s3),
            gate_probability: gate_probability.unwrap_or(d.gate_probability),
            lost_after_s: lost_after.unwrap_or(d.lost_after_s),
            motion_model: if constant_acceleration {
                uvs_core::ekf::MotionModel::ConstantAcceleration
            } else {
                uvs_core::ekf::MotionModel::ConstantVelocity
            },
            ..d
        };
        let ekf = uvs_core::ekf::TargetEkf::new(rig.rig, config).map_err(err)?;
        Ok(Self { ekf })
    }

    /// Advance the filter's clock to `t` (s); returns the track status.
    fn predict_to(&mut self, t: f64) -> PyResult<String> {
        let status = self.ekf.predict_to(t).map_err(err)?;
        Ok(snake(&format!("{status:?}")))
    }

    /// Update with the pixels (raw, (2,) each; None = not seen) captured at `t_capture` (s);
    /// returns the outcome: "initialised", "accepted", "gated", "non_finite", "too_old", …
    #[pyo3(signature = (t_capture, left=None, right=None))]
    fn update(
        &mut self,
        t_capture: f64,
        left: Option<ArrayIn<'_>>,
        right: Option<ArrayIn<'_>>,
    ) -> PyResult<String> {
        let pixel = |a: Option<ArrayIn<'_>>, name: &str| -> PyResult<Option<Vector2<f64>>> {
            match a {
                None => Ok(None),
                Some(a) => {
                    // Non-finite pixels are the filter's to reject and count, not an error.
                    let v = a.as_array();
                    if v.shape() != [2] {
                        return Err(PyValueError::new_err(format!(
                            "{name}: expected shape (2), got {:?}",
                            v.shape()
                        )));
                    }
                    Ok(Some(Vector2::new(v[[0]], v[[1]])))
                }
            }
        };
        let measurement = uvs_core::ekf::TargetMeasurement {
            t_capture_s: t_capture,
            left: pixel(left, "left")?,
            right: pixel(right, "right")?,
        };
        Ok(snake(&format!(
            "{:?}",
            self.ekf.update(&measurement).status
        )))
    }

    /// The estimate at the filter's clock as a dict (`t`, `p_cam` (3,), `v_cam` (3,),
    /// `cov_p_cam` (3, 3), `status`, `since_update`), or None before the first update.
    fn estimate<'py>(&self, py: Python<'py>) -> PyResult<Option<Bound<'py, pyo3::types::PyDict>>> {
        use pyo3::types::PyDictMethods;
        let Some(e) = self.ekf.estimate() else {
            return Ok(None);
        };
        let dict = pyo3::types::PyDict::new(py);
        let v3 = |v: Vector3<f64>| Array1::from(vec![v.x, v.y, v.z]);
        dict.set_item("t", e.t_s)?;
        dict.set_item("p_cam", v3(e.p_cam).into_pyarray(py))?;
        dict.set_item("v_cam", v3(e.v_cam).into_pyarray(py))?;
        dict.set_item(
            "cov_p_cam",
            Array2::from_shape_fn((3, 3), |(i, j)| e.cov_p_cam[(i, j)]).into_pyarray(py),
        )?;
        dict.set_item("status", snake(&format!("{:?}", e.status)))?;
        dict.set_item("since_update", e.since_update_s)?;
        Ok(Some(dict))
    }

    /// Counts of every update outcome so far, as a dict.
    fn counters<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, pyo3::types::PyDict>> {
        use pyo3::types::PyDictMethods;
        let c = self.ekf.counters();
        let dict = pyo3::types::PyDict::new(py);
        for (k, v) in [
            ("initialised", c.initialised),
            ("accepted", c.accepted),
            ("gated", c.gated),
            ("non_finite", c.non_finite),
            ("no_view", c.no_view),
            ("out_of_order", c.out_of_order),
            ("too_old", c.too_old),
            ("in_future", c.in_future),
        ] {
            dict.set_item(k, v)?;
        }
        Ok(dict)
    }
}

/// The native module; the `uvs` package re-exports it.
#[pymodule]
mod _uvs {
    #[pymodule_export]
    use super::controller::Controller;
    #[pymodule_export]
    use super::distance::capsule_distance;
    #[pymodule_export]
    use super::online::OnlineCalibrator;
    #[pymodule_export]
    use super::simulate::{_sweep_check, _sweep_json, SimulationResult, simulate};
    #[pymodule_export]
    use super::vision::detect_markers;
    #[pymodule_export]
    use super::{
        IkResult, RobotModel, StereoRig, TargetEkf, calibrate_extrinsics, rigid_transform,
        triangulate,
    };
}
