//! The hot paths allocate nothing: FK, Jacobians, IK (pose solve and differential step),
//! triangulation, registration, the target EKF and the online calibrator run under a counting global allocator that must see zero
//! allocations once the workspaces exist; so does a controller tick (camera frames, skeletons,
//! online calibration, IK, distances, the virtual mass, the safety filter's QP by the active-set
//! method), except for clarabel's one allocation per solve where it stands in for that method.
//!
//! One test in its own binary, so no other test thread allocates while it counts.

#![allow(unsafe_code)]

use nalgebra::{
    Isometry3, Matrix2, Matrix3, Matrix6xX, Point3, Translation3, UnitQuaternion, Vector2, Vector3,
    Vector6,
};
use rand::{SeedableRng, rngs::StdRng};
use rand_distr::{Distribution, Normal};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use uvs_core::calibration::{
    Adoption, CalibrationState, CalibratorConfig, MarkerModel, MarkerObservation, OnlineCalibrator,
};
use uvs_core::camera::PinholeCamera;
use uvs_core::controller::{
    CameraFrame, Controller, ControllerConfig, Mode, SkeletonFrame, TickInput,
};
use uvs_core::ekf::{TargetEkf, TargetEkfConfig, TargetMeasurement};
use uvs_core::ik::{IkSettings, IkSolver};
use uvs_core::kinematics::Kinematics;
use uvs_core::registration::rigid_transform;
use uvs_core::robot::RobotModel;
use uvs_core::safety::SafetyFilterKind;
use uvs_core::stereo::StereoRig;
use uvs_core::triangulation::{View, triangulate_linear};

mod common;
use common::{base_T_cam, person, rig};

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

    // The same frames deferred: filling, running and adopting the jobs allocates nothing either
    // (the job moves as a box, built once with the calibrator).
    let mut deferred =
        OnlineCalibrator::new(rig, marker, &model, CalibratorConfig::default()).expect("valid");
    deferred.set_deferred(true);
    let mut adoptions = 0;
    let mut deferred_states = Vec::with_capacity(frames.len());
    let n = allocations_in(|| {
        for (flange, obs) in &frames {
            let update = deferred.observe_pose(flange, obs).expect("valid frame");
            deferred_states.push(update.state);
            if let Some(mut job) = deferred.take_job() {
                job.run();
                adoptions += usize::from(matches!(deferred.adopt(job), Adoption::Applied(_)));
            }
        }
    });
    assert!(adoptions > 0 && deferred_states.contains(&CalibrationState::Calibrated));
    assert_eq!(n, 0, "the deferred calibrator allocated {n} times");

    controller_ticks();

    // The counter works: a Vec allocates.
    let n = allocations_in(|| {
        let v: Vec<u64> = Vec::with_capacity(std::hint::black_box(16));
        std::hint::black_box(v);
    });
    assert_eq!(n, 1);
}

const DT: f64 = 0.001;
const FRAME_TICKS: usize = 33;

/// Every tick's input of a closed-loop run, recorded so that a second controller can be fed
/// the same run without building anything while it is counted.
struct Recording {
    /// Measured joints per tick (the kinematic robot: last tick's `q_cmd`), plus the final one.
    q: Vec<Vec<f64>>,
    camera: Vec<Option<CameraFrame>>,
    /// The people of each tick's skeleton frame (every `FRAME_TICKS` ticks; empty otherwise).
    people: Vec<Vec<Vec<Vector3<f64>>>>,
}

/// Run `config` in closed loop for `ticks` on the kinematic TX90, seen by the rig at
/// `base_T_cam()` (30 Hz, one frame of latency, 0.3 px noise): the target marker at
/// `target` and the EE marker, and `people(t)` every `FRAME_TICKS` ticks.
fn record(
    config: &ControllerConfig,
    ticks: usize,
    target: Vector3<f64>,
    people: impl Fn(f64) -> Vec<Vec<Vector3<f64>>>,
) -> Recording {
    let model = RobotModel::tx90();
    let rig = rig();
    let truth = base_T_cam();
    let mut ctrl = Controller::new(model.clone(), rig, config.clone()).expect("valid config");
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(7);
    let noise = Normal::new(0.0, 0.3).expect("valid");
    let mut pixels = |p_base: &Vector3<f64>| {
        let p_cam = (truth.inverse() * Point3::from(*p_base)).coords;
        let Some(px) = rig.project(&p_cam) else {
            return (None, None);
        };
        let mut n = || Vector2::new(noise.sample(&mut rng), noise.sample(&mut rng));
        let (l, r) = (px.left + n(), px.right + n());
        (
            rig.left().contains(&l).then_some(l),
            rig.right().contains(&r).then_some(r),
        )
    };
    let corners = config.target_corners;
    let marker = config.ee_marker.points_flange().to_vec();
    let facing = UnitQuaternion::face_towards(&(truth.translation.vector - target), &Vector3::z());
    let mut rec = Recording {
        q: vec![vec![0.0, 0.2, 1.5, 0.0, 1.2, 0.0]],
        camera: Vec::with_capacity(ticks),
        people: Vec::with_capacity(ticks),
    };
    for k in 0..ticks {
        let t = k as f64 * DT;
        let camera = (k % FRAME_TICKS == 0 && k >= FRAME_TICKS).then(|| {
            let mut frame = CameraFrame {
                t_capture_s: t - FRAME_TICKS as f64 * DT,
                ..CameraFrame::default()
            };
            for (i, c) in corners.iter().enumerate() {
                (frame.target_left[i], frame.target_right[i]) = pixels(&(target + facing * c));
            }
            kin.forward(&model, &rec.q[k - FRAME_TICKS]).expect("valid");
            let flange = *kin.tip_pose();
            for (i, m) in marker.iter().enumerate() {
                (frame.marker_left[i], frame.marker_right[i]) =
                    pixels(&(flange * Point3::from(*m)).coords);
            }
            frame
        });
        let skeletons = if k % FRAME_TICKS == 0 {
            people(t)
        } else {
            Vec::new()
        };
        let refs: Vec<&[Vector3<f64>]> = skeletons.iter().map(Vec::as_slice).collect();
        let tick = ctrl.step(&TickInput {
            t_s: t,
            q: &rec.q[k],
            camera: camera.as_ref(),
            skeleton: (k % FRAME_TICKS == 0).then_some(SkeletonFrame {
                t_capture_s: t,
                people: &refs,
            }),
        });
        assert!(tick.diagnostics.fault.is_none(), "fault at {t}");
        rec.q.push(tick.command.expect("a command").q_cmd.to_vec());
        rec.camera.push(camera);
        rec.people.push(skeletons);
    }
    rec
}

/// What a replay saw, in counters only (nothing allocates while they are kept).
#[derive(Debug, Default)]
struct Replay {
    /// Allocations in the counted ticks.
    allocations: usize,
    counted_ticks: usize,
    /// Counted ticks in which a QP solver ran (`filter.iterations > 0`).
    solver_ticks: usize,
    /// Counted ticks in which the filter had to relax the acceleration bound (up to two solves).
    relaxed_ticks: usize,
    /// Ticks that also solved the least-violation fallback.
    fallback_ticks: usize,
    /// QP solves, and those clarabel did (the active-set method's backup), as the filter
    /// reports them.
    solves: usize,
    clarabel_solves: usize,
    /// Counted ticks with a human pair reported (inside the influence distance).
    human_pair_ticks: usize,
    min_human_m: f64,
    stopped_ticks: usize,
    /// Counted camera frames with all EE marker corners in both images.
    marker_frames: usize,
    calibration_updates: usize,
    reestimations: usize,
    calibrated_ticks: usize,
    /// Ticks whose `q_cmd` differed from the recording (the replay must be the same run).
    diverged: usize,
}

/// Feed `rec` to a fresh controller built from `config`: the first `warmup` ticks uncounted,
/// the rest under the counting allocator.
fn replay(config: &ControllerConfig, rec: &Recording, warmup: usize) -> Replay {
    let mut ctrl = Controller::new(RobotModel::tx90(), rig(), config.clone()).expect("valid");
    let refs: Vec<Vec<&[Vector3<f64>]>> = rec
        .people
        .iter()
        .map(|p| p.iter().map(Vec::as_slice).collect())
        .collect();
    let mut out = Replay {
        min_human_m: f64::INFINITY,
        ..Replay::default()
    };
    let run = |ctrl: &mut Controller, ticks: std::ops::Range<usize>, out: &mut Replay| {
        for k in ticks {
            let t = k as f64 * DT;
            let camera = rec.camera[k].as_ref();
            let tick = ctrl.step(&TickInput {
                t_s: t,
                q: &rec.q[k],
                camera,
                skeleton: (k % FRAME_TICKS == 0).then_some(SkeletonFrame {
                    t_capture_s: t,
                    people: &refs[k],
                }),
            });
            out.diverged +=
                usize::from(tick.command.map(|c| c.q_cmd) != Some(rec.q[k + 1].as_slice()));
            let d = tick.diagnostics;
            out.counted_ticks += 1;
            out.solver_ticks += usize::from(d.filter.iterations > 0);
            out.relaxed_ticks += usize::from(d.filter.relaxed_acceleration);
            out.fallback_ticks += usize::from(d.filter.damper_shortfall > 0.0);
            out.solves += d.filter.solves as usize;
            out.clarabel_solves += d.filter.clarabel_solves as usize;
            out.human_pair_ticks += usize::from(d.min_human_distance_m.is_finite());
            out.min_human_m = out.min_human_m.min(d.min_human_distance_m);
            out.stopped_ticks += usize::from(d.mode == Mode::Stopped);
            out.calibration_updates += usize::from(d.calibration_update.is_some());
            out.reestimations += usize::from(
                d.calibration_update
                    .is_some_and(|u| u.reestimation.is_some()),
            );
            out.calibrated_ticks += usize::from(d.calibration == CalibrationState::Calibrated);
            out.marker_frames += usize::from(camera.is_some_and(|f| {
                f.marker_left
                    .iter()
                    .chain(&f.marker_right)
                    .all(Option::is_some)
            }));
        }
    };
    let mut warm = Replay::default();
    run(&mut ctrl, 0..warmup, &mut warm);
    assert_eq!(
        warm.diverged, 0,
        "the replay's warm-up differs from the recording"
    );
    let ticks = rec.camera.len();
    out.allocations = allocations_in(|| run(&mut ctrl, warmup..ticks, &mut out));
    assert_eq!(out.diverged, 0, "the replay differs from the recording");
    out
}

/// A person 1.05 m in front of the robot raises the right arm towards it while walking
/// sideways at 0.3 m/s (the sweep of `tests/controller.rs`).
fn sweeping_person(t: f64) -> Vec<Vec<Vector3<f64>>> {
    vec![person(1.05, -0.8 + 0.3 * t, (t / 2.0).min(1.0))]
}

/// `Controller::step` allocates nothing per tick in uvs code: with the filter off (fixed and
/// online calibration) not at all; with the QP only where clarabel stood in for the active-set
/// method.
fn controller_ticks() {
    let hold = Vector3::new(0.65, 0.0, 0.9);
    // 4 s of 1 kHz ticks, the last 3 s counted (a warm-up second).
    let ticks = 4000;
    let warmup = 1000;

    let mut none = ControllerConfig {
        fixed_base_T_cam: Some(base_T_cam()),
        ..ControllerConfig::default()
    };
    none.safety.kind = SafetyFilterKind::None;
    let rec = record(&none, ticks, hold, sweeping_person);
    let r = replay(&none, &rec, warmup);
    eprintln!("controller, filter off, fixed base_T_cam: {r:?}");
    assert!(
        r.human_pair_ticks > 0,
        "the person never came within the influence distance"
    );
    assert_eq!(
        r.allocations, 0,
        "a tick without the QP allocated {} times",
        r.allocations
    );

    let qp = ControllerConfig {
        fixed_base_T_cam: Some(base_T_cam()),
        ..ControllerConfig::default()
    };
    let rec = record(&qp, ticks, hold, sweeping_person);
    let r = replay(&qp, &rec, warmup);
    // The active-set method allocates nothing. clarabel, its backup, allocates once per solve
    // (twice on a problem's first): only where clarabel ran may a tick allocate.
    eprintln!(
        "controller, QP filter: {} allocations in {} ticks; the QP ran in {} ticks \
         ({} of them solved twice, relaxing the acceleration bound), {} solves, {} by clarabel \
         ({r:?})",
        r.allocations,
        r.counted_ticks,
        r.solver_ticks,
        r.relaxed_ticks,
        r.solves,
        r.clarabel_solves
    );
    assert!(
        r.human_pair_ticks > 0,
        "the person never came within the influence distance"
    );
    assert!(r.solver_ticks > 0, "the QP never ran");
    assert!(
        r.allocations <= 2 * r.clarabel_solves,
        "{} allocations for {} clarabel solves in {} ticks",
        r.allocations,
        r.clarabel_solves,
        r.solver_ticks
    );

    // From the uncalibrated start through collecting, re-estimation (SVD + maximum likelihood)
    // and watching, every tick counted (30 s: the calibration takes about 13 s here).
    let mut online = ControllerConfig::default();
    online.safety.kind = SafetyFilterKind::None;
    let rec = record(&online, 30_000, hold, sweeping_person);
    let r = replay(&online, &rec, 0);
    eprintln!("controller, filter off, online calibration: {r:?}");
    assert!(r.marker_frames > 0, "the EE marker was never seen");
    assert!(r.calibration_updates > 0, "the calibrator never ran");
    assert!(
        r.reestimations > 0 && r.calibrated_ticks > 0,
        "never re-estimated and calibrated"
    );
    assert_eq!(
        r.allocations, 0,
        "a tick with online calibration allocated {} times",
        r.allocations
    );
}
