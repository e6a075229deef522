//! Small rotation helpers on SO(3), in unit quaternions.
//!
//! The rotation error used by IK and calibration is the rotation vector (axis · angle) of
//! `target · current⁻¹`, expressed in the frame both rotations map into (the base frame for
//! flange poses). It is the angular velocity that would carry `current` onto `target` in unit
//! time, which is why it pairs with the angular rows of a base-frame geometric Jacobian.

use nalgebra::{UnitQuaternion, Vector3};

/// Rotation vector (axis · angle, angle in [0, π]) of a unit quaternion.
///
/// Robust at every angle: the quaternion's sign is chosen so that its scalar part is
/// non-negative, and the angle comes from `atan2`, so neither the small-angle nor the
/// near-π case loses precision.
pub fn log(q: &UnitQuaternion<f64>) -> Vector3<f64> {
    let (w, v) = if q.w < 0.0 {
        (-q.w, -q.imag())
    } else {
        (q.w, q.imag())
    };
    let s = v.norm();
    if s < 1e-12 {
        // angle ≈ 2·s; first-order expansion of 2·atan2(s, w)·v/s.
        return v * (2.0 / w.max(f64::MIN_POSITIVE));
    }
    let angle = 2.0 * s.atan2(w);
    v * (angle / s)
}

/// Unit quaternion of a rotation vector (axis · angle).
pub fn exp(w: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::from_scaled_axis(*w)
}

/// Rotation error `log(target · current⁻¹)`: the rotation vector, in the common outer frame,
/// that carries `current` onto `target`. Its norm is the geodesic angle between them (rad).
pub fn rotation_error(target: &UnitQuaternion<f64>, current: &UnitQuaternion<f64>) -> Vector3<f64> {
    log(&(target * current.inverse()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_inverts_exp_across_all_angles() {
        let axis = Vector3::new(0.3, -0.5, 0.8).normalize();
        for &angle in &[0.0, 1e-9, 1e-4, 0.5, 2.0, 3.0, std::f64::consts::PI - 1e-9] {
            let w = axis * angle;
            let back = log(&exp(&w));
            assert!(
                (back - w).norm() < 1e-12,
                "angle {angle}: {back:?} vs {w:?}"
            );
        }
    }

    #[test]
    fn rotation_error_is_the_geodesic_angle() {
        let a = UnitQuaternion::from_euler_angles(0.1, -0.4, 1.2);
        let b = UnitQuaternion::from_euler_angles(-0.3, 0.2, 0.9);
        let e = rotation_error(&a, &b);
        assert!((e.norm() - a.angle_to(&b)).abs() < 1e-12);
        // Applying the error to `b` from the outer side gives `a`.
        assert!((exp(&e) * b).angle_to(&a) < 1e-12);
    }
}
