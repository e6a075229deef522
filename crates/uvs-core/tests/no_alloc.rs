//! The hot paths allocate nothing: FK, Jacobians, IK (pose solve and differential step),
//! triangulation, registration, the target EKF and the online calibrator run under a counting global allocator that must see zero
//! allocations once the workspaces exist.
//!
//! One test in its own binary, so no other test thread allocates while it counts.

#![allow(unsafe_code)]

use nalgebra::{
    Isometry3, Matrix2, Matrix3, Matrix6xX, Point3, Translation3, UnitQuaternion, Vector3, Vector6,
};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use uvs_core::calibration::{
    CalibrationState, CalibratorConfig, MarkerModel, MarkerObservation, OnlineCalibrator,
};
use uvs_core::camera::PinholeCamera;
use uvs_core::ekf::{TargetEkf, TargetEkfConfig, TargetMeasurement};
use uvs_core::ik::{IkSettings, IkSolver};
use uvs_core::kinematics::Kinematics;
use uvs_core::registration::rigid_transform;
use uvs_core::robot::RobotModel;
use uvs_core::stereo::StereoRig;
use uvs_core::triangulation::{View, triangulate_linear};

struct Counting;
static COUNTING: AtomicBool = AtomicBool::new(false);
static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

// SAFETY: forwards every call to the system allocator unchanged; only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        if COUNTING.load(Ordering::Relaxed) {
            ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        }
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

fn allocations_in(f: impl FnOnce()) -> usize {
    ALLOCATIONS.store(0, Ordering::SeqCst);
    COUNTING.store(true, Ordering::SeqCst);
    f();
    COUNTING.store(false, Ordering::SeqCst);
    ALLOCATIONS.load(Ordering::SeqCst)
}

#[test]
fn hot_paths_do_not_allocate() {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut jac = Matrix6xX::zeros(model.dof());
    let q = [0.3, -0.4, 1.2, 0.5, 0.9, -0.2];
    kin.forward(&model, &[0.4, -0.3, 1.1, 0.6, 0.8, -0.1])
        .expect("valid");
    let target = *kin.tip_pose();
    let mut q_out = [0.0; 6];
    let mut qdot = [0.0; 6];
    let twist = Vector6::new(0.1, 0.0, -0.05, 0.0, 0.2, 0.0);

    let n = allocations_in(|| {
        for _ in 0..10 {
            kin.forward(&model, &q).expect("valid");
            let _ = kin.tip_jacobian(&model);
            kin.point_jacobian(&model, 3, &Vector3::new(0.0, 0.1, 0.2), &mut jac)
                .expect("valid");
        }
    });
    assert_eq!(n, 0, "FK and Jacobians allocated {n} times");

    let n = allocations_in(|| {
        let report = ik.solve(&model, &target, &q, &mut q_out).expect("valid");
        assert!(report.iterations > 0);
        ik.velocity_step(&model, &q, &twist, 1e-3, &mut qdot)
            .expect("valid");
    });
    assert_eq!(n, 0, "IK allocated {n} times");

    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("camera");
    let rig =
        StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0)).expect("rig");
    let p = Vector3::new(0.1, -0.05, 1.7);
    let obs = rig.project(&p).expect("in view");
    let (pl, pr) = rig.projection_matrices();
    let a: Vec<Vector3<f64>> = (0..30)
        .map(|i| {
            Vector3::new(
                (i % 3) as f64,
                (i / 3 % 3) as f64 * 0.5,
                (i / 9) as f64 * 0.3,
            )
        })
        .collect();
    let rot = UnitQuaternion::from_euler_angles(0.2, 0.1, -0.3);
    let b: Vec<Vector3<f64>> = a
        .iter()
        .map(|x| rot * x + Vector3::new(0.5, 0.0, 1.0))
        .collect();
    let n = allocations_in(|| {
        rig.triangulate(&obs.left, &obs.right, 0.3)
            .expect("triangulates");
        let views = [
            View {
                p: pl,
                pixel: obs.left,
                cov: Matrix2::identity(),
            },
            View {
                p: pr,
                pixel: obs.right,
                cov: Matrix2::identity(),
            },
        ];
        triangulate_linear(&views).expect("triangulates");
        rigid_transform(&a, &b).expect("registers");
    });
    assert_eq!(n, 0, "triangulation/registration allocated {n} times");

    // The target filter: initialisation, 1 kHz predictions, stereo, mono and late updates.
    let mut ekf = TargetEkf::new(rig, TargetEkfConfig::default()).expect("default config");
    let n = allocations_in(|| {
        for k in 0..100 {
            let t = k as f64 * 1e-3;
            ekf.predict_to(t).expect("forward in time");
            if k % 33 == 0 {
                let capture = (t - 0.02).max(0.0);
                let seen = rig.project(&p).expect("in view");
                let right = (k % 66 != 0).then_some(seen.right);
                ekf.update(&TargetMeasurement {
                    t_capture_s: capture,
                    left: Some(seen.left),
                    right,
                });
            }
        }
    });
    assert_eq!(n, 0, "the EKF allocated {n} times");
    assert!(ekf.estimate().is_some());

    // The online calibrator: collecting, re-estimating (SVD + maximum likelihood), watching.
    let marker = MarkerModel::aruco_square(0.06, &Isometry3::translation(0.0, 0.0, 0.03))
        .expect("valid marker");
    let mut calibrator =
        OnlineCalibrator::new(rig, marker, &model, CalibratorConfig::default()).expect("valid");
    let base_T_cam = Isometry3::from_parts(
        Translation3::new(2.0, 0.0, 0.9),
        UnitQuaternion::face_towards(&Vector3::new(-1.0, 0.0, -0.2), &Vector3::z()),
    );
    // Flange poses spread over a 0.3 m cube with tilts, and the marker's noise-free pixels.
    let frames: Vec<(Isometry3<f64>, MarkerObservation)> = (0..400)
        .map(|i| {
            let f = |k: usize, m: usize| ((i * k) % m) as f64 / (m - 1) as f64 - 0.5;
            let flange = Isometry3::from_parts(
                Translation3::new(0.6 + 0.3 * f(7, 11), 0.3 * f(5, 13), 0.7 + 0.3 * f(3, 17)),
                UnitQuaternion::from_euler_angles(
                    std::f64::consts::PI + 0.4 * f(11, 7),
                    0.4 * f(13, 5),
                    0.6 * f(2, 9),
                ),
            );
            let pixels: Vec<_> = marker
                .points_flange()
                .iter()
                .map(|c| rig.project(&(base_T_cam.inverse() * (flange * Point3::from(*c))).coords))
                .collect();
            let obs = MarkerObservation::from_pixels(&rig, i as f64 / 30.0, &pixels, 0.3)
                .expect("valid observation");
            (flange, obs)
        })
        .collect();
    let mut states = Vec::with_capacity(frames.len());
    let n = allocations_in(|| {
        for (flange, obs) in &frames {
            let update = calibrator.observe_pose(flange, obs).expect("valid frame");
            states.push(update.state);
        }
    });
    assert!(
        states.contains(&CalibrationState::Calibrated),
        "never calibrated: {:?}",
        states.last()
    );
    assert_eq!(
        n,
        0,
        "the calibrator allocated {n} times over {} frames",
        frames.len()
    );

    // The counter works: a Vec allocates.
    let n = allocations_in(|| {
        let v: Vec<u64> = Vec::with_capacity(std::hint::black_box(16));
        std::hint::black_box(v);
    });
    assert_eq!(n, 1);
}
