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

/// Distances computed independently of uvs-core's `DistanceQuery` (and of parry): the grading
/// oracle of the closed-loop tests.
pub mod oracle {
    use nalgebra::{Point3, Vector3};
    use uvs_core::kinematics::Kinematics;
    use uvs_core::robot::{Capsule, RobotModel};

    /// Minimise a convex function of one variable on [0, 1] by golden-section search.
    fn argmin(f: impl Fn(f64) -> f64) -> f64 {
        let g = 0.5 * (5f64.sqrt() - 1.0);
        let (mut lo, mut hi) = (0.0, 1.0);
        for _ in 0..60 {
            let a = hi - g * (hi - lo);
            let b = lo + g * (hi - lo);
            if f(a) <= f(b) {
                hi = b;
            } else {
                lo = a;
            }
        }
        0.5 * (lo + hi)
    }

    /// Distance between the segments a0–a1 and b0–b1. The distance from a point to a segment
    /// is the distance to its clamped projection; along segment A that distance is a convex
    /// function of the parameter (the distance to a convex set, of an affine point), so a
    /// golden-section search finds its minimum to ~1e-12 m.
    pub fn segment_distance(
        a0: &Vector3<f64>,
        a1: &Vector3<f64>,
        b0: &Vector3<f64>,
        b1: &Vector3<f64>,
    ) -> f64 {
        let to_b = |p: Vector3<f64>| {
            let d = b1 - b0;
            let t = if d.norm_squared() > 0.0 {
                ((p - b0).dot(&d) / d.norm_squared()).clamp(0.0, 1.0)
            } else {
                0.0
            };
            (p - (b0 + d * t)).norm()
        };
        let along_a = |s: f64| to_b(a0 + (a1 - a0) * s);
        along_a(argmin(along_a)).min(along_a(0.0)).min(along_a(1.0))
    }

    /// Signed distance between two capsules (negative: overlap).
    pub fn capsule_distance(a: &Capsule, b: &Capsule) -> f64 {
        segment_distance(&a.a, &a.b, &b.a, &b.b) - a.radius - b.radius
    }

    /// The smaller of `best` and the distance between the capsules, skipping the search when
    /// their bounding spheres cannot come closer than `best`.
    fn closer(best: f64, a: &Capsule, b: &Capsule) -> f64 {
        let bound = |c: &Capsule| 0.5 * (c.b - c.a).norm() + c.radius;
        let centres = (0.5 * (a.a + a.b) - 0.5 * (b.a + b.b)).norm();
        if centres - bound(a) - bound(b) >= best {
            best
        } else {
            best.min(capsule_distance(a, b))
        }
    }

    /// The robot's capsules in base at `q`, with their link index.
    pub fn robot_capsules(model: &RobotModel, q: &[f64]) -> Vec<(usize, Capsule)> {
        let mut kin = Kinematics::new(model);
        kin.forward(model, q).expect("valid q");
        let mut out = Vec::new();
        for (l, link) in model.links().iter().enumerate() {
            let pose = &kin.link_poses()[l];
            for c in &link.capsules {
                out.push((
                    l,
                    Capsule {
                        a: (pose * Point3::from(c.a)).coords,
                        b: (pose * Point3::from(c.b)).coords,
                        radius: c.radius,
                    },
                ));
            }
        }
        out
    }

    /// True distances of the arm at `q`: to the table top at `table_m` (closed form, links from
    /// `table_ignored_links` on), to the `people` capsules, and between links at least
    /// `self_gap` apart in the chain.
    pub struct Truth {
        /// Smallest link–table clearance (m).
        pub table_m: f64,
        /// Smallest link–person distance (m).
        pub human_m: f64,
        /// Smallest link–link distance (m).
        pub self_m: f64,
    }

    pub fn truth(
        model: &RobotModel,
        q: &[f64],
        table_m: Option<f64>,
        table_ignored_links: usize,
        self_gap: usize,
        people: &[Capsule],
    ) -> Truth {
        let robot = robot_capsules(model, q);
        let mut t = Truth {
            table_m: f64::INFINITY,
            human_m: f64::INFINITY,
            self_m: f64::INFINITY,
        };
        for (i, (l, c)) in robot.iter().enumerate() {
            if let Some(h) = table_m
                && *l >= table_ignored_links
            {
                t.table_m = t.table_m.min(c.a.z.min(c.b.z) - c.radius - h);
            }
            for p in people {
                t.human_m = closer(t.human_m, c, p);
            }
            for (m, d) in &robot[i + 1..] {
                if m.abs_diff(*l) >= self_gap {
                    t.self_m = closer(t.self_m, c, d);
                }
            }
        }
        t
    }
}
