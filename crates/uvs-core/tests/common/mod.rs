//! Test support shared by the integration tests and the benchmarks: the simulated cell of the
//! closed-loop tests (the stereo rig and its true pose) and a standing Kinect v2 person.

#![allow(dead_code)] // each test binary uses a different part

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use uvs_core::camera::PinholeCamera;
use uvs_core::stereo::StereoRig;

pub fn rig() -> StereoRig {
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("camera");
    StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0)).expect("rig")
}

/// The rig 2 m in front of the robot, looking back at the working volume.
pub fn base_T_cam() -> Isometry3<f64> {
    let eye = Vector3::new(2.1, -0.1, 1.0);
    let look = (Vector3::new(0.55, 0.0, 0.6) - eye).normalize();
    Isometry3::from_parts(
        Translation3::from(eye),
        UnitQuaternion::face_towards(&look, &Vector3::z()),
    )
}

/// A Kinect v2 skeleton of a person standing at `(x, y)` facing −x (towards the robot), right
/// arm raised forwards by `reach` (0 = hanging, 1 = horizontal towards the robot).
pub fn person(x: f64, y: f64, reach: f64) -> Vec<Vector3<f64>> {
    let p = |dx: f64, dy: f64, z: f64| Vector3::new(x + dx, y + dy, z);
    let shoulder = p(0.0, -0.2, 1.45);
    let angle = reach * std::f64::consts::FRAC_PI_2;
    let dir = Vector3::new(-angle.sin(), 0.0, -angle.cos());
    let elbow = shoulder + dir * 0.3;
    let wrist = elbow + dir * 0.27;
    let hand = wrist + dir * 0.08;
    let mut j = vec![Vector3::zeros(); 25];
    j[0] = p(0.0, 0.0, 1.0); // SpineBase
    j[1] = p(0.0, 0.0, 1.25); // SpineMid
    j[2] = p(0.0, 0.0, 1.55); // Neck
    j[3] = p(0.0, 0.0, 1.7); // Head
    j[4] = p(0.0, 0.2, 1.45); // ShoulderLeft
    j[5] = p(0.0, 0.22, 1.17);
    j[6] = p(0.0, 0.23, 0.92);
    j[7] = p(0.0, 0.23, 0.84);
    j[8] = shoulder; // ShoulderRight
    j[9] = elbow;
    j[10] = wrist;
    j[11] = hand;
    j[12] = p(0.0, 0.1, 0.95); // HipLeft
    j[13] = p(0.0, 0.1, 0.5);
    j[14] = p(0.0, 0.1, 0.08);
    j[15] = p(-0.1, 0.1, 0.02);
    j[16] = p(0.0, -0.1, 0.95); // HipRight
    j[17] = p(0.0, -0.1, 0.5);
    j[18] = p(0.0, -0.1, 0.08);
    j[19] = p(-0.1, -0.1, 0.02);
    j[20] = p(0.0, 0.0, 1.45); // SpineShoulder
    j[21] = p(0.0, 0.23, 0.78);
    j[22] = p(-0.03, 0.23, 0.86);
    j[23] = hand + dir * 0.05;
    j[24] = wrist + Vector3::new(-0.03, 0.03, 0.0);
    j
}
