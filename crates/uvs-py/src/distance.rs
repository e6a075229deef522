//! `uvs.capsule_distance`: uvs-core's own capsule–capsule routine
//! ([`uvs_core::distance::capsule_distance`], the one its `DistanceQuery` runs on every
//! robot–person and link–link pair).

use nalgebra::Vector3;
use numpy::IntoPyArray;
use numpy::ndarray::Array1;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;
use uvs_core::robot::Capsule;

use crate::{ArrayIn, shaped};

fn point(a: &ArrayIn<'_>, name: &str) -> PyResult<Vector3<f64>> {
    let v = shaped(a, name, &[Some(3)])?;
    Ok(Vector3::new(v[0], v[1], v[2]))
}

fn radius(r: f64, name: &str) -> PyResult<f64> {
    if r.is_finite() && r >= 0.0 {
        Ok(r)
    } else {
        Err(PyValueError::new_err(format!(
            "{name}: expected a finite radius >= 0, got {r}"
        )))
    }
}

/// The result of `capsule_distance`: `(distance, p_a, p_b, normal)`.
type Closest<'py> = (
    f64,
    Bound<'py, numpy::PyArray1<f64>>,
    Bound<'py, numpy::PyArray1<f64>>,
    Bound<'py, numpy::PyArray1<f64>>,
);

/// Signed distance between capsule A (axis from `a0` to `a1`, each (3,), radius `ra`) and
/// capsule B (`b0`, `b1`, `rb`), by uvs-core's own routine (the one its distance query runs:
/// parry3d-f64's segment–segment closest points minus the radii). Returns `(distance, p_a, p_b, normal)`:
/// the distance (m, negative = penetration depth along the axes' closest points), the closest
/// points on A's and B's surfaces (3,), and the unit normal (3,) from B towards A.
#[pyfunction]
pub(crate) fn capsule_distance<'py>(
    py: Python<'py>,
    a0: ArrayIn<'py>,
    a1: ArrayIn<'py>,
    ra: f64,
    b0: ArrayIn<'py>,
    b1: ArrayIn<'py>,
    rb: f64,
) -> PyResult<Closest<'py>> {
    let (a0, a1) = (point(&a0, "a0")?, point(&a1, "a1")?);
    let (b0, b1) = (point(&b0, "b0")?, point(&b1, "b1")?);
    let (ra, rb) = (radius(ra, "ra")?, radius(rb, "rb")?);
    let c = uvs_core::distance::capsule_distance(
        &Capsule {
            a: a0,
            b: a1,
            radius: ra,
        },
        &Capsule {
            a: b0,
            b: b1,
            radius: rb,
        },
    );
    let (d, pa, pb, n) = (c.distance_m, c.point_a, c.point_b, c.normal);
    let arr = |v: Vector3<f64>| Array1::from(vec![v.x, v.y, v.z]).into_pyarray(py);
    Ok((d, arr(pa), arr(pb), arr(n)))
}

/// The robot's collision capsules in the base frame at `q`, as (link index, capsule).
pub(crate) fn robot_capsules(
    model: &uvs_core::robot::RobotModel,
    link_poses: &[nalgebra::Isometry3<f64>],
) -> Vec<(usize, uvs_core::robot::Capsule)> {
    model
        .links()
        .iter()
        .zip(link_poses)
        .enumerate()
        .flat_map(|(i, (l, pose))| {
            l.capsules.iter().map(move |c| {
                (
                    i,
                    uvs_core::robot::Capsule {
                        a: (pose * nalgebra::Point3::from(c.a)).coords,
                        b: (pose * nalgebra::Point3::from(c.b)).coords,
                        radius: c.radius,
                    },
                )
            })
        })
        .collect()
}
