//! `uvs.capsule_distance`: the capsule–capsule distance of uvs-core's `DistanceQuery`.
//!
//! uvs-core computes every capsule–capsule pair (robot links against people and against its own
//! links) from parry3d-f64's segment–segment closest points, then subtracts the radii; its
//! routine is private to `uvs_core::distance`, so this module makes the same parry call with the
//! same conventions (signed distance, normal from the second capsule towards the first, the
//! fallback normal when the axes cross).

use nalgebra::Vector3;
use numpy::IntoPyArray;
use numpy::ndarray::Array1;
use parry3d_f64::math::Vector as PVector;
use parry3d_f64::query::details::closest_points_segment_segment_with_locations_nD;
use parry3d_f64::shape::SegmentPointLocation;
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

use crate::{ArrayIn, shaped};

/// (signed distance, closest point on A's surface, on B's surface, unit normal from B to A).
pub(crate) type CapsuleClosest = (f64, Vector3<f64>, Vector3<f64>, Vector3<f64>);

fn to_p(v: &Vector3<f64>) -> PVector {
    PVector::new(v.x, v.y, v.z)
}

/// Capsule A (axis `a0`–`a1`, radius `ra`) against capsule B, as uvs-core computes it.
pub(crate) fn capsule_capsule(
    a0: &Vector3<f64>,
    a1: &Vector3<f64>,
    ra: f64,
    b0: &Vector3<f64>,
    b1: &Vector3<f64>,
    rb: f64,
) -> CapsuleClosest {
    let (pa0, pa1, pb0, pb1) = (to_p(a0), to_p(a1), to_p(b0), to_p(b1));
    let (la, lb) = closest_points_segment_segment_with_locations_nD((&pa0, &pa1), (&pb0, &pb1));
    let at = |loc: SegmentPointLocation, p: &Vector3<f64>, q: &Vector3<f64>| match loc {
        SegmentPointLocation::OnVertex(0) => *p,
        SegmentPointLocation::OnVertex(_) => *q,
        SegmentPointLocation::OnEdge(w) => p * w[0] + q * w[1],
    };
    let ca = at(la, a0, a1);
    let cb = at(lb, b0, b1);
    let gap = ca - cb;
    let d = gap.norm();
    let normal = if d > 1e-12 {
        gap / d
    } else {
        let cross = (a1 - a0).cross(&(b1 - b0));
        if cross.norm() > 1e-12 {
            cross.normalize()
        } else {
            Vector3::z()
        }
    };
    (d - ra - rb, ca - normal * ra, cb + normal * rb, normal)
}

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
/// capsule B (`b0`, `b1`, `rb`), as uvs-core's distance query computes it (parry3d-f64's
/// segment–segment closest points minus the radii). Returns `(distance, p_a, p_b, normal)`:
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
    let (d, pa, pb, n) = capsule_capsule(&a0, &a1, ra, &b0, &b1, rb);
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
