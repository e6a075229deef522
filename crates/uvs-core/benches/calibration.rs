//! Benchmarks of the calibration: the online calibrator's update per camera frame, and a full
//! re-estimation (SVD, eqs. 9–12, and maximum likelihood) with 30 and 100 pairs.
//! Run with `cargo bench -p uvs-core --bench calibration`.
//!
//! For comparison (same machine, from the issue): OpenCV `calibrateHandEye` with 20 poses takes
//! 1.3–3.9 ms from Python, a numpy SVD registration of 10 pairs 26 µs.

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector2, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use rand_distr::{Distribution, Normal};
use std::hint::black_box;
use uvs_core::calibration::{
    CalibrationPair, CalibrationState, CalibratorConfig, JointHistory, MarkerModel,
    MarkerObservation, Method, OnlineCalibrator, SolverConfig, calibrate_extrinsics,
    calibrate_extrinsics_from_pairs,
};
use uvs_core::camera::PinholeCamera;
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::RobotModel;
use uvs_core::so3;
use uvs_core::stereo::{StereoPixels, StereoRig};

const SIGMA_PX: f64 = 0.3;
const Q0: [f64; 6] = [0.0, 0.1, 1.8, 0.0, -0.5, 0.0];

fn rig() -> StereoRig {
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("valid camera");
    StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0)).expect("valid rig")
}

fn marker() -> MarkerModel {
    MarkerModel::aruco_square(0.06, &Isometry3::translation(0.0, 0.0, 0.01)).expect("valid marker")
}

/// The flange pose at `Q0` and a rig 1.75 m away looking at it.
fn cell() -> (Isometry3<f64>, Isometry3<f64>) {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    kin.forward(&model, &Q0).expect("valid q");
    let flange = *kin.tip_pose();
    let centre = flange.translation.vector;
    let eye = centre + Vector3::new(1.0, 0.25, 0.35).normalize() * 1.75;
    let rotation = UnitQuaternion::face_towards(&(centre - eye), &(-Vector3::z()));
    (
        flange,
        Isometry3::from_parts(Translation3::from(eye), rotation),
    )
}

fn observe(
    rig: &StereoRig,
    base_T_cam: &Isometry3<f64>,
    base_T_flange: &Isometry3<f64>,
    t_s: f64,
    rng: &mut StdRng,
) -> Option<MarkerObservation> {
    let noise = Normal::new(0.0, SIGMA_PX).expect("valid sigma");
    let cam_T_flange = base_T_cam.inverse() * base_T_flange;
    let mut pixels = [None; 4];
    for (slot, p) in pixels.iter_mut().zip(marker().points_flange()) {
        let px = rig.project(&(cam_T_flange * Point3::from(*p)).coords)?;
        if !(rig.left().contains(&px.left) && rig.right().contains(&px.right)) {
            return None;
        }
        let mut jitter = || Vector2::new(noise.sample(rng), noise.sample(rng));
        *slot = Some(StereoPixels {
            left: px.left + jitter(),
            right: px.right + jitter(),
        });
    }
    MarkerObservation::from_pixels(rig, t_s, &pixels, SIGMA_PX).ok()
}

/// `n` pairs with the marker over a 0.4 m cube around `centre`, tilted by up to 0.4 rad.
fn pairs(n: usize, seed: u64) -> Vec<CalibrationPair> {
    let rig = rig();
    let (flange, base_T_cam) = cell();
    let mut rng = StdRng::seed_from_u64(seed);
    let mut out = Vec::with_capacity(n);
    while out.len() < n {
        let p = flange.translation.vector
            + Vector3::new(
                rng.random_range(-0.2..0.2),
                rng.random_range(-0.2..0.2),
                rng.random_range(-0.2..0.2),
            );
        let axis = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        let tilt = so3::exp(&(axis.normalize() * rng.random_range(0.0..0.4)));
        let pose = Isometry3::from_parts(Translation3::from(p), flange.rotation * tilt);
        let t_s = out.len() as f64 / 30.0;
        if let Some(obs) = observe(&rig, &base_T_cam, &pose, t_s, &mut rng) {
            out.push(CalibrationPair::new(pose, obs).expect("finite pose"));
        }
    }
    out
}

fn reestimation(c: &mut Criterion) {
    let rig = rig();
    let marker = marker();
    let mut group = c.benchmark_group("calibration_reestimate");
    for n in [30, 100] {
        let data = pairs(n, 7);
        let no_offset = SolverConfig {
            estimate_offset: false,
            ..SolverConfig::default()
        };
        let cases = [
            ("svd", Method::Svd, no_offset),
            ("ml", Method::MaximumLikelihood, no_offset),
            (
                "ml_offset",
                Method::MaximumLikelihood,
                SolverConfig::default(),
            ),
        ];
        for (name, method, config) in cases {
            group.bench_with_input(BenchmarkId::new(name, n), &data, |b, data| {
                b.iter(|| {
                    let report = calibrate_extrinsics_from_pairs(
                        &rig,
                        &marker,
                        black_box(data),
                        method,
                        &config,
                    )
                    .expect("valid input");
                    black_box(report.estimate.map(|e| e.base_T_cam.translation.x))
                })
            });
        }
    }
    // The points-in-base entry point (the Python API's shape), 30 points, ML.
    let data = pairs(30, 8);
    let (mut p_base, mut x_left, mut x_right) = (vec![], vec![], vec![]);
    for pair in &data {
        if let Some(c) = pair.observation().corners()[0] {
            p_base.push((pair.base_T_flange() * Point3::from(marker.points_flange()[0])).coords);
            x_left.push(c.pixels.left);
            x_right.push(c.pixels.right);
        }
    }
    group.bench_function("points_ml/30", |b| {
        b.iter(|| {
            let report = calibrate_extrinsics(
                &rig,
                black_box(&p_base),
                &x_left,
                &x_right,
                Method::MaximumLikelihood,
                &SolverConfig::default(),
            )
            .expect("valid input");
            black_box(report.estimate.map(|e| e.base_T_cam.translation.x))
        })
    });
    group.finish();
}

fn per_frame(c: &mut Criterion) {
    let rig = rig();
    let marker = marker();
    let model = RobotModel::tx90();
    let (flange, base_T_cam) = cell();
    let mut cal =
        OnlineCalibrator::new(rig, marker, &model, CalibratorConfig::default()).expect("valid");
    // Calibrate and fill the pair set (capacity 100) with frames spread over the volume.
    let data = pairs(400, 9);
    for pair in &data {
        cal.observe_pose(pair.base_T_flange(), pair.observation())
            .expect("valid frame");
    }
    assert_eq!(cal.state(), CalibrationState::Calibrated, "bench setup");
    assert_eq!(cal.pairs().len(), 100, "bench setup");

    // Steady state: a still arm, so every frame is tested and found to be a near-duplicate.
    let mut rng = StdRng::seed_from_u64(10);
    let t0 = data.len() as f64 / 30.0;
    let frames: Vec<MarkerObservation> = (0..64)
        .filter_map(|k| {
            observe(
                &rig,
                &base_T_cam,
                &flange,
                t0 + f64::from(k) / 30.0,
                &mut rng,
            )
        })
        .collect();
    let mut i = 0;
    c.bench_function("calibrator_observe_pose_calibrated", |b| {
        b.iter(|| {
            i = (i + 1) % frames.len();
            let update = cal
                .observe_pose(black_box(&flange), &frames[i])
                .expect("valid frame");
            black_box(update.frame_test.map(|t| t.statistic))
        })
    });
    assert_eq!(
        cal.state(),
        CalibrationState::Calibrated,
        "no false alarm in the bench"
    );

    // The same with the joint state interpolated from a 1 kHz history and FK.
    let mut history = JointHistory::new(6, 1000).expect("valid");
    for k in 0..1000 {
        history
            .push(t0 - 0.5 + f64::from(k) * 1e-3, &Q0)
            .expect("increasing");
    }
    let at_history: Vec<MarkerObservation> = frames
        .iter()
        .enumerate()
        .filter_map(|(k, f)| f.with_capture_time(t0 - 0.4 + k as f64 * 1e-3).ok())
        .collect();
    c.bench_function("calibrator_observe_history_fk_calibrated", |b| {
        b.iter(|| {
            i = (i + 1) % at_history.len();
            let update = cal
                .observe(&model, &history, black_box(&at_history[i]))
                .expect("valid frame");
            black_box(update.frame_test.map(|t| t.statistic))
        })
    });

    // A frame that enters the set and triggers a refinement of 100 pairs (every 10th pair).
    let moving = pairs(64, 11);
    let mut j = 0;
    c.bench_function("calibrator_observe_pose_moving_arm", |b| {
        b.iter(|| {
            j = (j + 1) % moving.len();
            let p = &moving[j];
            let update = cal
                .observe_pose(p.base_T_flange(), p.observation())
                .expect("valid frame");
            black_box(update.frame_test.map(|t| t.statistic))
        })
    });
}

criterion_group!(benches, reestimation, per_frame);
criterion_main!(benches);
