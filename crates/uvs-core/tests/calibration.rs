//! Calibration tests against simulated truth (seeded): the camera pose, the marker and the arm's
//! motion are generated here, pixels come from `StereoRig::project` plus Gaussian noise, and a
//! kinematic TX90 (q follows the IK solution exactly) drives the exploration.
//!
//! Run with `--nocapture` to see the measured numbers.

use std::collections::VecDeque;

use nalgebra::{
    DMatrix, Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector2, Vector3,
};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal, StandardNormal};
use uvs_core::calibration::{
    Adoption, CalibrationError, CalibrationPair, CalibrationState, CalibratorConfig, Conditioning,
    Exploration, ExplorationConfig, ExplorationStatus, FitStatus, JointHistory, KeepOutBox,
    MarkerModel, MarkerObservation, Method, OffsetStatus, OnlineCalibrator, PairOutcome, PairSet,
    PairSetConfig, ReestimationJob, ReestimationOutcome, SolverConfig, WorkspaceBox,
    calibrate_extrinsics, calibrate_extrinsics_from_pairs,
};
use uvs_core::camera::{Distortion, PinholeCamera};
use uvs_core::ik::{IkSettings, IkSolver};
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::RobotModel;
use uvs_core::so3;
use uvs_core::stereo::{StereoPixels, StereoRig};

const SIGMA_PX: f64 = 0.3;
/// The recalibration promise (mm over the workspace; `uvs_sim::metrics::RECALIBRATION_TOLERANCE_MM`).
const PROMISE_MM: f64 = 2.0;
/// A start configuration away from every singularity, flange facing +x (towards the rig).
const Q0: [f64; 6] = [0.0, 0.1, 1.8, 0.0, -0.5, 0.0];
/// Direction from the working volume to the rig (base frame), before normalisation.
const RIG_DIRECTION: [f64; 3] = [1.0, 0.25, 0.35];
const RIG_DISTANCE_M: f64 = 1.75;

fn camera() -> PinholeCamera {
    PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("valid camera")
}

fn rig_of(cam: PinholeCamera) -> StereoRig {
    StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0)).expect("valid rig")
}

fn rig() -> StereoRig {
    rig_of(camera())
}

/// `base_T_cam` of a camera at `eye` looking at `target` (OpenCV axes: z forward, y down),
/// rolled by `roll_rad` about its optical axis.
fn look_at(eye: &Vector3<f64>, target: &Vector3<f64>, roll_rad: f64) -> Isometry3<f64> {
    let rotation = UnitQuaternion::face_towards(&(target - eye), &(-Vector3::z()))
        * UnitQuaternion::from_axis_angle(&Vector3::z_axis(), roll_rad);
    Isometry3::from_parts(Translation3::from(*eye), rotation)
}

/// The 60 mm ArUco square, 10 mm in front of the flange, facing along flange z.
fn marker_nominal() -> MarkerModel {
    MarkerModel::aruco_square(0.06, &Isometry3::translation(0.0, 0.0, 0.01)).expect("valid marker")
}

/// The marker where it really is: the nominal one shifted by `offset_flange` (m).
fn marker_shifted(offset_flange: Vector3<f64>) -> MarkerModel {
    let points: Vec<Vector3<f64>> = marker_nominal()
        .points_flange()
        .iter()
        .map(|p| p + offset_flange)
        .collect();
    MarkerModel::from_points_flange(&points).expect("valid marker")
}

fn rotation_error_deg(a: &Isometry3<f64>, b: &Isometry3<f64>) -> f64 {
    a.rotation.angle_to(&b.rotation).to_degrees()
}

/// RMS mapping error (m) of `estimate` against `truth` over a 5×5×5 grid filling the cube of
/// half-size `half_m` around `centre` (base frame): |estimate · truth⁻¹ · p − p|.
fn workspace_error_m(
    estimate: &Isometry3<f64>,
    truth: &Isometry3<f64>,
    centre: &Vector3<f64>,
    half_m: f64,
) -> f64 {
    let map = estimate * truth.inverse();
    let mut sum = 0.0;
    let mut n = 0.0;
    for i in 0..5 {
        for j in 0..5 {
            for k in 0..5 {
                let s = |x: i32| -1.0 + 0.5 * f64::from(x);
                let p = centre + Vector3::new(s(i), s(j), s(k)) * half_m;
                sum += ((map * Point3::from(p)).coords - p).norm_squared();
                n += 1.0;
            }
        }
    }
    (sum / n).sqrt()
}

/// The frame a stereo rig would deliver: all corners visible in both images and the marker
/// facing the cameras, pixels with N(0, σ²) noise; `None` otherwise.
fn simulate_observation(
    rig: &StereoRig,
    base_T_cam: &Isometry3<f64>,
    base_T_flange: &Isometry3<f64>,
    marker_true: &MarkerModel,
    t_s: f64,
    rng: &mut StdRng,
    sigma_px: f64,
) -> Option<MarkerObservation> {
    let cam_T_flange = base_T_cam.inverse() * base_T_flange;
    let normal_cam = cam_T_flange.rotation * Vector3::z();
    let centre_cam = cam_T_flange * Point3::from(marker_true.centre_flange());
    if normal_cam.dot(&centre_cam.coords) >= 0.0 {
        return None;
    }
    let noise = Normal::new(0.0, sigma_px).expect("valid sigma");
    let mut pixels = [None; 4];
    for (slot, p) in pixels.iter_mut().zip(marker_true.points_flange()) {
        let p_cam = (cam_T_flange * Point3::from(*p)).coords;
        let px = rig.project(&p_cam)?;
        if !(rig.left().contains(&px.left) && rig.right().contains(&px.right)) {
            return None;
        }
        let mut jitter = || Vector2::new(noise.sample(rng), noise.sample(rng));
        *slot = Some(StereoPixels {
            left: px.left + jitter(),
            right: px.right + jitter(),
        });
    }
    MarkerObservation::from_pixels(rig, t_s, &pixels, sigma_px).ok()
}

fn median(values: &mut [f64]) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn random_unit(rng: &mut StdRng) -> Vector3<f64> {
    loop {
        let v = Vector3::new(
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
            rng.random_range(-1.0..1.0),
        );
        if v.norm() > 0.1 && v.norm() <= 1.0 {
            return v.normalize();
        }
    }
}

/// The tangent `(v, ω)` with `truth = estimate · (exp(ω), v)` (the estimate's convention).
fn tangent_error(estimate: &Isometry3<f64>, truth: &Isometry3<f64>) -> nalgebra::Vector6<f64> {
    let rel = estimate.inverse() * truth;
    let w = so3::log(&rel.rotation);
    let v = rel.translation.vector;
    nalgebra::Vector6::new(v.x, v.y, v.z, w.x, w.y, w.z)
}

/// One Monte Carlo scene: a rig looking at the working volume from 1.75 m, and `n` pairs with
/// the marker spread over a cube of half-size `half_m` and tilted by up to `tilt_rad`.
struct Scene {
    base_T_cam: Isometry3<f64>,
    centre: Vector3<f64>,
    pairs: Vec<CalibrationPair>,
}

fn scene(
    rng: &mut StdRng,
    n: usize,
    half_m: f64,
    tilt_rad: f64,
    marker_true: &MarkerModel,
) -> Scene {
    let rig = rig();
    let centre = Vector3::new(0.6, 0.05, 0.78);
    let direction =
        (Vector3::from(RIG_DIRECTION).normalize() + random_unit(rng) * 0.15).normalize();
    let eye = centre + direction * RIG_DISTANCE_M;
    let aim = centre + random_unit(rng) * 0.05;
    let base_T_cam = look_at(&eye, &aim, rng.random_range(-0.2..0.2));
    let facing = UnitQuaternion::face_towards(&direction, &Vector3::z());
    let mut pairs = Vec::with_capacity(n);
    while pairs.len() < n {
        let p = centre
            + Vector3::new(
                rng.random_range(-half_m..half_m),
                rng.random_range(-half_m..half_m),
                rng.random_range(-half_m..half_m),
            );
        let tilt = so3::exp(&(random_unit(rng) * rng.random_range(0.0..=tilt_rad)));
        let pose = Isometry3::from_parts(Translation3::from(p), facing * tilt);
        let t_s = pairs.len() as f64;
        if let Some(obs) =
            simulate_observation(&rig, &base_T_cam, &pose, marker_true, t_s, rng, SIGMA_PX)
        {
            pairs.push(CalibrationPair::new(pose, obs).expect("finite pose"));
        }
    }
    Scene {
        base_T_cam,
        centre,
        pairs,
    }
}

fn no_offset() -> SolverConfig {
    SolverConfig {
        estimate_offset: false,
        ..SolverConfig::default()
    }
}

// ---------------------------------------------------------------------------------------------
// Joint history
// ---------------------------------------------------------------------------------------------

#[test]
fn history_interpolates_linearly_and_wraps_around() {
    let mut h = JointHistory::new(2, 5).expect("valid");
    // q(t) = (2t, 1 − t): linear, so interpolation is exact.
    for k in 0..8 {
        let t = 0.125 * f64::from(k);
        h.push(t, &[2.0 * t, 1.0 - t]).expect("increasing");
    }
    assert_eq!(h.len(), 5);
    let (oldest, newest) = h.span_s().expect("not empty");
    assert_eq!((oldest, newest), (0.375, 0.875));
    let mut q = [0.0; 2];
    for &t in &[0.375, 0.4, 0.45, 0.5, 0.86, 0.875] {
        h.sample(t, &mut q).expect("inside span");
        assert!((q[0] - 2.0 * t).abs() < 1e-12 && (q[1] - (1.0 - t)).abs() < 1e-12);
    }
}

#[test]
fn history_errors_name_the_offending_value() {
    let mut h = JointHistory::new(2, 4).expect("valid");
    let mut q = [0.0; 2];
    let empty = h.sample(1.0, &mut q).expect_err("empty");
    assert_eq!(empty, CalibrationError::EmptyHistory { t_s: 1.0 });
    h.push(1.0, &[0.0, 0.0]).expect("first");
    h.push(1.5, &[1.0, 1.0]).expect("second");
    let outside = h.sample(1.6, &mut q).expect_err("after the newest");
    assert!(outside.to_string().contains("[1, 1.5]"), "{outside}");
    assert!(matches!(
        h.push(1.5, &[0.0, 0.0]),
        Err(CalibrationError::NonIncreasingTime { .. })
    ));
    let nan = h.push(2.0, &[0.0, f64::NAN]).expect_err("NaN");
    assert!(nan.to_string().contains("q[1]"), "{nan}");
    assert!(matches!(
        h.push(2.0, &[0.0]),
        Err(CalibrationError::LengthMismatch {
            got: 1,
            expected: 2,
            ..
        })
    ));
    assert!(matches!(
        JointHistory::new(6, 1),
        Err(CalibrationError::InvalidSetting { .. })
    ));
    // Errors leave the history unchanged.
    assert_eq!(h.len(), 2);
}

// ---------------------------------------------------------------------------------------------
// Marker, pairs, conditioning
// ---------------------------------------------------------------------------------------------

#[test]
fn observation_triangulates_corners_and_rejects_bad_pixels() {
    let rig = rig();
    let mut rng = StdRng::seed_from_u64(3);
    let base_T_cam = look_at(
        &Vector3::new(2.0, 0.4, 1.3),
        &Vector3::new(0.6, 0.05, 0.78),
        0.0,
    );
    let facing = UnitQuaternion::face_towards(
        &(base_T_cam.translation.vector - Vector3::new(0.6, 0.05, 0.78)),
        &Vector3::z(),
    );
    let pose = Isometry3::from_parts(Translation3::new(0.6, 0.05, 0.78), facing);
    let marker = marker_nominal();
    let obs = simulate_observation(&rig, &base_T_cam, &pose, &marker, 0.0, &mut rng, 1e-9)
        .expect("visible");
    assert_eq!(obs.corner_count(), 4);
    for (corner, p) in obs.corners().iter().zip(marker.points_flange()) {
        let truth = (base_T_cam.inverse() * pose * Point3::from(*p)).coords;
        let c = corner.expect("seen");
        assert!(
            (c.p_cam - truth).norm() < 1e-6,
            "{:?} vs {truth:?}",
            c.p_cam
        );
    }
    let nan = StereoPixels {
        left: Vector2::new(f64::NAN, 1.0),
        right: Vector2::new(1.0, 1.0),
    };
    let err = MarkerObservation::from_pixels(&rig, 0.0, &[None, Some(nan)], 0.3).expect_err("NaN");
    assert!(err.to_string().contains("[1]"), "{err}");
    // Negative disparity: the point would be behind the rig. An outcome, not an error.
    let behind = StereoPixels {
        left: Vector2::new(300.0, 240.0),
        right: Vector2::new(340.0, 240.0),
    };
    let obs = MarkerObservation::from_pixels(&rig, 0.0, &[Some(behind)], 0.3).expect("finite");
    assert_eq!((obs.corner_count(), obs.rejected_corners()), (0, 1));
    // More corners than a marker model can have (five faces of four).
    assert!(
        MarkerObservation::from_pixels(
            &rig,
            0.0,
            &[None; uvs_core::calibration::MAX_MARKER_POINTS + 1],
            0.3
        )
        .is_err()
    );
    assert!(MarkerModel::from_points_flange(&[]).is_err());
}

#[test]
fn pair_set_rejects_near_duplicates_bounds_its_size_and_keeps_its_spread() {
    let rig = rig();
    let marker = marker_nominal();
    let mut rng = StdRng::seed_from_u64(4);
    let scene = scene(&mut rng, 1, 0.01, 0.0, &marker);
    let obs = *scene.pairs[0].observation();
    let rotation = *scene.pairs[0].base_T_flange();
    let config = PairSetConfig {
        capacity: 27,
        min_pairs: 10,
        // One orientation only: the spread of positions is all that counts here.
        min_rotation_spread_rad: 0.0,
        ..PairSetConfig::default()
    };
    let mut set = PairSet::new(config, &marker).expect("valid config");
    let at = |p: Vector3<f64>| {
        let pose = Isometry3::from_parts(Translation3::from(p), rotation.rotation);
        CalibrationPair::new(pose, obs).expect("finite")
    };
    // A 3×3×3 grid of spacing 0.1 m fills the set.
    for i in 0..27 {
        let p = scene.centre
            + Vector3::new(f64::from(i % 3), f64::from(i / 3 % 3), f64::from(i / 9)) * 0.1;
        assert_eq!(set.offer(at(p)), PairOutcome::Added);
    }
    let before = *set.conditioning();
    assert!(before.well_conditioned, "{before:?}");
    // Spread of a 3-level grid along each axis: sqrt(2/3)·0.1 m.
    let expected = (2.0_f64 / 3.0).sqrt() * 0.1;
    assert!(
        (before.spread_m - Vector3::repeat(expected)).amax() < 1e-12,
        "{before:?}"
    );
    // Near-duplicate of a kept pair.
    assert!(matches!(
        set.offer(at(scene.centre + Vector3::new(0.01, 0.0, 0.0))),
        PairOutcome::NearDuplicate { .. }
    ));
    // When full, a pair replaces the one whose loss costs least: the set stays well
    // conditioned and its volume never shrinks.
    let volume = |c: &Conditioning| c.spread_m.iter().map(|s| s * s).product::<f64>();
    for k in 0..20 {
        let p = scene.centre + Vector3::new(-0.05 - 0.031 * f64::from(k), -0.05, -0.05);
        let outcome = set.offer(at(p));
        assert!(
            outcome.entered() || outcome == PairOutcome::WouldLoseSpread,
            "{outcome:?}"
        );
    }
    assert_eq!(set.len(), 27);
    assert!(set.conditioning().well_conditioned);
    assert!(volume(set.conditioning()) >= volume(&before) * (1.0 - 1e-9));
    // Whatever is offered, a full set stays well conditioned, and a replacement never loses
    // information (the volume of the scatter, the product of the squared spreads) unless it
    // widens the thinnest axis.
    for _ in 0..200 {
        let p = scene.centre
            + Vector3::new(
                rng.random_range(-0.1..0.3),
                rng.random_range(-0.1..0.3),
                rng.random_range(-0.1..0.3),
            );
        let before = *set.conditioning();
        let outcome = set.offer(at(p));
        let after = *set.conditioning();
        assert!(after.well_conditioned, "{outcome:?}: {after:?}");
        assert!(
            volume(&after) >= volume(&before) * (1.0 - 1e-9)
                || after.spread_m.z > before.spread_m.z,
            "{outcome:?}: {before:?} -> {after:?}"
        );
        assert_eq!(set.len(), 27);
    }
    // Independent truth for the conditioning: SVD of the centred positions / √n.
    let centre_flange = marker.centre_flange();
    let n = set.len();
    let mut m = DMatrix::zeros(n, 3);
    for (i, pair) in set.pairs().iter().enumerate() {
        let p = (pair.base_T_flange() * Point3::from(centre_flange)).coords;
        m.row_mut(i).copy_from(&p.transpose());
    }
    let mean = m.row_mean();
    for mut row in m.row_iter_mut() {
        row -= &mean;
    }
    let mut sv: Vec<f64> = m
        .svd(false, false)
        .singular_values
        .iter()
        .map(|s| s / (n as f64).sqrt())
        .collect();
    sv.sort_by(|a, b| b.total_cmp(a));
    let c = set.conditioning().spread_m;
    assert!(
        (c - Vector3::new(sv[0], sv[1], sv[2])).amax() < 1e-9,
        "{c:?} vs {sv:?}"
    );
    let _ = rig;
}

/// A full set that filled up in a thin slab keeps taking pairs that widen it along another
/// axis (D-optimal replacement): the conditioning score alone (the thinnest spread) refused
/// them all, and a recalibration whose set filled early never finished.
#[test]
fn a_full_set_keeps_gaining_information_along_any_axis() {
    let marker = marker_nominal();
    let mut rng = StdRng::seed_from_u64(5);
    let scene = scene(&mut rng, 1, 0.01, 0.0, &marker);
    let obs = *scene.pairs[0].observation();
    let rotation = scene.pairs[0].base_T_flange().rotation;
    let config = PairSetConfig {
        capacity: 20,
        min_pairs: 10,
        min_spread_m: 0.005,
        min_rotation_spread_rad: 0.0,
        ..PairSetConfig::default()
    };
    let mut set = PairSet::new(config, &marker).expect("valid config");
    let at = |p: Vector3<f64>| {
        CalibrationPair::new(Isometry3::from_parts(Translation3::from(p), rotation), obs)
            .expect("finite")
    };
    // 20 pairs on a 5 × 4 grid, 4 cm apart, ±1 cm in z: 0.057 × 0.045 × 0.010 m.
    for i in 0..20 {
        let z = if i % 2 == 0 { 0.01 } else { -0.01 };
        let p = scene.centre + Vector3::new(0.04 * f64::from(i % 5), 0.04 * f64::from(i / 5), z);
        assert_eq!(set.offer(at(p)), PairOutcome::Added);
    }
    let before = *set.conditioning();
    assert!(before.well_conditioned, "{before:?}");
    // The motion now runs along x, beyond the slab, in its mid-plane.
    let mut entered = 0;
    for k in 0..10 {
        let p = scene.centre + Vector3::new(0.2 + 0.04 * f64::from(k), 0.06, 0.0);
        entered += usize::from(set.offer(at(p)).entered());
    }
    let after = *set.conditioning();
    assert!(entered >= 8, "{entered} of 10 entered: {after:?}");
    assert!(after.well_conditioned, "{after:?}");
    assert!(
        after.spread_m.x > 2.0 * before.spread_m.x,
        "{before:?} -> {after:?}"
    );
    let volume = |c: &Conditioning| c.spread_m.iter().map(|s| s * s).product::<f64>();
    assert!(
        volume(&after) > 2.0 * volume(&before),
        "{before:?} -> {after:?}"
    );
}

// ---------------------------------------------------------------------------------------------
// Batch entry points
// ---------------------------------------------------------------------------------------------

#[test]
fn batch_on_noise_free_points_recovers_the_truth_with_lens_distortion() {
    let distortion = Distortion {
        k1: -0.28,
        k2: 0.07,
        p1: 1e-3,
        p2: -5e-4,
        k3: -0.01,
    };
    let rig = rig_of(camera().with_distortion(distortion).expect("finite"));
    let truth = look_at(
        &Vector3::new(2.1, 0.5, 1.3),
        &Vector3::new(0.6, 0.0, 0.8),
        0.1,
    );
    let mut rng = StdRng::seed_from_u64(5);
    let (mut p_base, mut x_left, mut x_right) = (vec![], vec![], vec![]);
    while p_base.len() < 40 {
        let p = Vector3::new(0.6, 0.0, 0.8)
            + Vector3::new(
                rng.random_range(-0.3..0.3),
                rng.random_range(-0.3..0.3),
                rng.random_range(-0.3..0.3),
            );
        let p_cam = (truth.inverse() * Point3::from(p)).coords;
        if let Some(px) = rig.project(&p_cam) {
            if rig.left().contains(&px.left) && rig.right().contains(&px.right) {
                p_base.push(p);
                x_left.push(px.left);
                x_right.push(px.right);
            }
        }
    }
    for method in [Method::Svd, Method::MaximumLikelihood] {
        let report = calibrate_extrinsics(
            &rig,
            &p_base,
            &x_left,
            &x_right,
            method,
            &SolverConfig::default(),
        )
        .expect("valid input");
        let est = report.estimate.expect("estimate");
        assert!(report.conditioning.well_conditioned);
        let rot = rotation_error_deg(&est.base_T_cam, &truth);
        let pos = (est.base_T_cam.translation.vector - truth.translation.vector).norm();
        println!(
            "noise-free {method:?}: {:?}, {rot:.2e} deg, {pos:.2e} m",
            report.status
        );
        assert!(rot < 1e-6 && pos < 1e-8, "{method:?}: {rot} deg, {pos} m");
        assert_eq!(est.offset_status, OffsetStatus::NotEstimated);
        // The 4×4 the Python API returns.
        let h = est.base_T_cam.to_homogeneous();
        assert!((h[(3, 3)] - 1.0).abs() < 1e-15);
    }
}

#[test]
fn batch_reports_outcomes_as_statuses_and_bad_input_as_errors() {
    let rig = rig();
    let truth = look_at(
        &Vector3::new(2.1, 0.5, 1.3),
        &Vector3::new(0.6, 0.0, 0.8),
        0.0,
    );
    let project = |p: &Vector3<f64>| {
        rig.project(&(truth.inverse() * Point3::from(*p)).coords)
            .expect("in front")
    };
    let collinear: Vec<Vector3<f64>> = (0..10)
        .map(|i| Vector3::new(0.5 + 0.02 * f64::from(i), 0.0, 0.8))
        .collect();
    let (l, r): (Vec<_>, Vec<_>) = collinear
        .iter()
        .map(|p| (project(p).left, project(p).right))
        .unzip();
    let config = SolverConfig::default();
    let report = calibrate_extrinsics(&rig, &collinear, &l, &r, Method::MaximumLikelihood, &config)
        .expect("valid input");
    assert_eq!(report.status, FitStatus::Degenerate);
    assert!(report.estimate.is_none() && !report.conditioning.well_conditioned);
    let report = calibrate_extrinsics(
        &rig,
        &collinear[..2],
        &l[..2],
        &r[..2],
        Method::Svd,
        &config,
    )
    .expect("valid input");
    assert_eq!(report.status, FitStatus::TooFewPoints { usable: 2 });
    let err = calibrate_extrinsics(&rig, &collinear, &l[..3], &r, Method::Svd, &config)
        .expect_err("length mismatch");
    assert!(
        err.to_string()
            .contains("x_left has 3 entries, expected 10"),
        "{err}"
    );
    let mut bad = l.clone();
    bad[4].y = f64::INFINITY;
    let err = calibrate_extrinsics(&rig, &collinear, &bad, &r, Method::Svd, &config)
        .expect_err("non-finite");
    assert!(err.to_string().contains("x_left[4]"), "{err}");
    let err = calibrate_extrinsics(
        &rig,
        &collinear,
        &l,
        &r,
        Method::Svd,
        &SolverConfig {
            huber_threshold_px: -1.0,
            ..config
        },
    )
    .expect_err("bad config");
    assert!(err.to_string().contains("huber_threshold_px"), "{err}");
}

#[test]
fn batch_estimates_the_marker_offset_when_orientations_vary() {
    let offset_true = Vector3::new(0.003, -0.002, 0.004);
    let marker_true = marker_shifted(offset_true);
    let rig = rig();
    let mut rng = StdRng::seed_from_u64(6);
    let scene = scene(&mut rng, 40, 0.2, 0.35, &marker_true);
    let nominal = marker_nominal();
    let with = calibrate_extrinsics_from_pairs(
        &rig,
        &nominal,
        &scene.pairs,
        Method::MaximumLikelihood,
        &SolverConfig::default(),
    )
    .expect("valid");
    let without = calibrate_extrinsics_from_pairs(
        &rig,
        &nominal,
        &scene.pairs,
        Method::MaximumLikelihood,
        &no_offset(),
    )
    .expect("valid");
    let (with, without) = (
        with.estimate.expect("estimate"),
        without.estimate.expect("estimate"),
    );
    assert_eq!(with.offset_status, OffsetStatus::Estimated);
    let err_mm = (with.offset_flange - offset_true) * 1e3;
    println!(
        "offset: true {:?} mm, estimated {:?} mm ± {:?} mm",
        offset_true * 1e3,
        with.offset_flange * 1e3,
        with.offset_std_mm
    );
    for i in 0..3 {
        assert!(
            err_mm[i].abs() < 4.0 * with.offset_std_mm[i] + 0.05,
            "axis {i}: {err_mm:?}"
        );
    }
    let ws = |e: &Isometry3<f64>| workspace_error_m(e, &scene.base_T_cam, &scene.centre, 0.2) * 1e3;
    println!(
        "workspace error with offset estimated {:.3} mm (rms {:.3} px), without {:.3} mm (rms {:.3} px)",
        ws(&with.base_T_cam),
        with.rms_reprojection_px,
        ws(&without.base_T_cam),
        without.rms_reprojection_px
    );
    assert!(ws(&with.base_T_cam) < 1.0);
    // Ignoring the offset leaves a bias that the fit mostly absorbs (small rms increase) but
    // the mapping shows.
    assert!(ws(&without.base_T_cam) > 3.0 * ws(&with.base_T_cam));

    // Constant orientation: the offset is indistinguishable from a camera translation.
    let scene = scene_constant_orientation(&mut rng, &marker_true);
    let report = calibrate_extrinsics_from_pairs(
        &rig,
        &nominal,
        &scene,
        Method::MaximumLikelihood,
        &SolverConfig::default(),
    )
    .expect("valid");
    let est = report.estimate.expect("estimate");
    assert!(
        matches!(est.offset_status, OffsetStatus::Unobservable { .. }),
        "{:?}",
        est.offset_status
    );
    assert_eq!(est.offset_flange, Vector3::zeros());
}

fn scene_constant_orientation(rng: &mut StdRng, marker_true: &MarkerModel) -> Vec<CalibrationPair> {
    let s = scene(rng, 30, 0.2, 0.0, marker_true);
    s.pairs
}

#[test]
fn batch_refinement_is_robust_to_outlier_corners() {
    let rig = rig();
    let marker = marker_nominal();
    let mut rng = StdRng::seed_from_u64(7);
    let (mut huber_rot, mut ls_rot, mut huber_ws, mut ls_ws) = (vec![], vec![], vec![], vec![]);
    for _ in 0..20 {
        let mut s = scene(&mut rng, 30, 0.2, 0.3, &marker);
        // 5 % of the corners get a 15 px error in one image (a mis-detected corner).
        for pair in &mut s.pairs {
            let mut corners = *pair.observation().corners();
            for c in corners.iter_mut().flatten() {
                if rng.random_bool(0.05) {
                    c.pixels.left.x += 15.0;
                }
            }
            let obs = MarkerObservation::from_corners(pair.t_s(), corners).expect("finite");
            *pair = CalibrationPair::new(*pair.base_T_flange(), obs).expect("finite");
        }
        let huber = calibrate_extrinsics_from_pairs(
            &rig,
            &marker,
            &s.pairs,
            Method::MaximumLikelihood,
            &no_offset(),
        )
        .expect("valid")
        .estimate
        .expect("estimate");
        let least_squares = SolverConfig {
            huber_threshold_px: 1e6,
            ..no_offset()
        };
        let ls = calibrate_extrinsics_from_pairs(
            &rig,
            &marker,
            &s.pairs,
            Method::MaximumLikelihood,
            &least_squares,
        )
        .expect("valid")
        .estimate
        .expect("estimate");
        huber_rot.push(rotation_error_deg(&huber.base_T_cam, &s.base_T_cam));
        ls_rot.push(rotation_error_deg(&ls.base_T_cam, &s.base_T_cam));
        huber_ws.push(workspace_error_m(&huber.base_T_cam, &s.base_T_cam, &s.centre, 0.2) * 1e3);
        ls_ws.push(workspace_error_m(&ls.base_T_cam, &s.base_T_cam, &s.centre, 0.2) * 1e3);
    }
    let (hr, lr, hw, lw) = (
        median(&mut huber_rot),
        median(&mut ls_rot),
        median(&mut huber_ws),
        median(&mut ls_ws),
    );
    println!(
        "5 % outliers of 15 px, median of 20: Huber {hr:.3} deg / {hw:.3} mm, least squares {lr:.3} deg / {lw:.3} mm"
    );
    assert!(hr < 0.1 && hw < 1.0, "{hr} deg, {hw} mm");
    assert!(hw < 0.7 * lw, "Huber {hw} mm vs least squares {lw} mm");
}

/// The accuracy target: ≥ 200 trials, 30 pairs over 0.4 m at 1.5–2 m, σ = 0.3 px.
#[test]
fn monte_carlo_accuracy_svd_versus_maximum_likelihood() {
    let rig = rig();
    let marker = marker_nominal();
    let trials = 200;
    let (mut svd_rot, mut svd_ws, mut ml_rot, mut ml_ws) = (vec![], vec![], vec![], vec![]);
    let (mut off_rot, mut off_ws) = (vec![], vec![]);
    let (mut nees_ml, mut nees_svd, mut ratio) = (0.0, 0.0, vec![]);
    for trial in 0..trials {
        let mut rng = StdRng::seed_from_u64(1000 + trial);
        let s = scene(&mut rng, 30, 0.2, 0.3, &marker);
        let svd =
            calibrate_extrinsics_from_pairs(&rig, &marker, &s.pairs, Method::Svd, &no_offset())
                .expect("valid")
                .estimate
                .expect("estimate");
        let ml = calibrate_extrinsics_from_pairs(
            &rig,
            &marker,
            &s.pairs,
            Method::MaximumLikelihood,
            &no_offset(),
        )
        .expect("valid");
        assert_eq!(ml.status, FitStatus::Converged);
        let ml = ml.estimate.expect("estimate");
        let off = calibrate_extrinsics_from_pairs(
            &rig,
            &marker,
            &s.pairs,
            Method::MaximumLikelihood,
            &SolverConfig::default(),
        )
        .expect("valid")
        .estimate
        .expect("estimate");
        let ws = |e: &Isometry3<f64>| workspace_error_m(e, &s.base_T_cam, &s.centre, 0.2) * 1e3;
        svd_rot.push(rotation_error_deg(&svd.base_T_cam, &s.base_T_cam));
        svd_ws.push(ws(&svd.base_T_cam));
        ml_rot.push(rotation_error_deg(&ml.base_T_cam, &s.base_T_cam));
        ml_ws.push(ws(&ml.base_T_cam));
        off_rot.push(rotation_error_deg(&off.base_T_cam, &s.base_T_cam));
        off_ws.push(ws(&off.base_T_cam));
        // Normalised estimation error squared (χ²₆ if the covariance is right).
        let nees = |e: &uvs_core::calibration::CalibrationEstimate| {
            let d = tangent_error(&e.base_T_cam, &s.base_T_cam);
            let cov = e.pose_covariance();
            d.dot(&(cov.try_inverse().expect("positive definite") * d))
        };
        nees_ml += nees(&ml) / trials as f64;
        nees_svd += nees(&svd) / trials as f64;
        ratio.push(svd_ws.last().copied().unwrap_or(0.0) / ml_ws.last().copied().unwrap_or(1.0));
    }
    let (sr, sw) = (median(&mut svd_rot), median(&mut svd_ws));
    let (mr, mw) = (median(&mut ml_rot), median(&mut ml_ws));
    let (or, ow) = (median(&mut off_rot), median(&mut off_ws));
    println!(
        "Monte Carlo ({trials} trials, 30 pairs × 4 corners over 0.4 m, 1.55–1.95 m, σ = {SIGMA_PX} px):"
    );
    println!("  SVD (eqs. 9–12):        median rotation {sr:.4} deg, workspace {sw:.3} mm");
    println!("  maximum likelihood:     median rotation {mr:.4} deg, workspace {mw:.3} mm");
    println!("  ML with marker offset:  median rotation {or:.4} deg, workspace {ow:.3} mm");
    println!(
        "  improvement: rotation {:.1}×, workspace {:.1}×",
        sr / mr,
        sw / mw
    );
    println!("  mean NEES (6 dof, ideal 6): ML {nees_ml:.2}, SVD {nees_svd:.2}");
    assert!(mr <= 0.1, "refined rotation {mr} deg");
    assert!(mw <= 1.0, "refined workspace error {mw} mm");
    // Estimating a marker offset that is not there costs variance (three more unknowns, which
    // these pairs' orientations pin down only loosely): measured 1.05 mm against 0.37 mm. The
    // requirement is the 1.5 mm the online calibration is held to; the factor of 4 is a
    // regression guard. (With a real offset, not estimating it costs more: see
    // `batch_estimates_the_marker_offset_when_orientations_vary`.)
    assert!(or <= 0.1, "with the offset: rotation {or} deg");
    assert!(ow <= 1.5, "with the offset: workspace error {ow} mm");
    assert!(ow <= 4.0 * mw, "with the offset {ow} mm vs without {mw} mm");
    assert!(
        sr >= 3.0 * mr && sw >= 3.0 * mw,
        "SVD {sr} deg / {sw} mm vs ML {mr} deg / {mw} mm"
    );
    assert!(
        (4.0..9.0).contains(&nees_ml),
        "ML covariance miscalibrated: NEES {nees_ml}"
    );
    assert!(
        (4.0..9.0).contains(&nees_svd),
        "SVD covariance miscalibrated: NEES {nees_svd}"
    );
}

// ---------------------------------------------------------------------------------------------
// Exploration
// ---------------------------------------------------------------------------------------------

#[test]
fn exploration_spans_a_volume_respects_keep_out_and_stops_when_well_conditioned() {
    let start = Isometry3::from_parts(
        Translation3::new(0.6, 0.05, 0.78),
        UnitQuaternion::from_euler_angles(0.0, 1.4, 0.0),
    );
    let free = Exploration::new(&ExplorationConfig::default(), &start).expect("valid");
    assert_eq!(free.waypoints().len(), 9);
    let span: Vec<f64> = (0..3)
        .map(|i| {
            let v = free.waypoints().iter().map(|w| w.translation.vector[i]);
            v.clone().fold(f64::MIN, f64::max) - v.fold(f64::MAX, f64::min)
        })
        .collect();
    let side = 2.0 * ExplorationConfig::default().half_size_m;
    assert!(span.iter().all(|s| (s - side).abs() < 1e-12), "{span:?}");
    // The table top at z = 0.7 m: the lower vertices (z = 0.60 m) and the paths to them go.
    let table = KeepOutBox {
        min_base: Vector3::new(-1.0, -1.0, 0.0),
        max_base: Vector3::new(2.0, 1.0, 0.68),
    };
    let config = ExplorationConfig {
        keep_out: vec![table],
        ..ExplorationConfig::default()
    };
    let mut exploration = Exploration::new(&config, &start).expect("valid");
    assert!(exploration.skipped() >= 4);
    for w in exploration.waypoints() {
        assert!(
            !table.contains(&w.translation.vector, config.clearance_m),
            "{w:?}"
        );
    }
    let first = exploration.next(&start, true).expect("a waypoint");
    // Reaching a waypoint moves on to the next.
    let second = exploration.next(&first, true).expect("another waypoint");
    assert_ne!(first, second);
    assert_eq!(exploration.current_index(), 1);
    // Orientation varies between waypoints (for the offset).
    assert!(first.rotation.angle_to(&second.rotation) > 0.1);
    assert!(exploration.next(&second, false).is_none());
    assert_eq!(exploration.status(), ExplorationStatus::WellConditioned);
    // The calibrator needs pairs again (it dropped a fit that disagreed, or refused an
    // imprecise candidate): the exploration goes on where it paused instead of holding the arm.
    assert_eq!(exploration.next(&first, true), Some(second));
    assert_eq!(exploration.status(), ExplorationStatus::Exploring);
    let bad = ExplorationConfig {
        half_size_m: f64::NAN,
        ..ExplorationConfig::default()
    };
    let err = Exploration::new(&bad, &start).expect_err("NaN size");
    assert!(err.to_string().contains("half_size_m"), "{err}");
}

// ---------------------------------------------------------------------------------------------
// Online calibration in a simulated cell
// ---------------------------------------------------------------------------------------------

const TICK_S: f64 = 1.0 / 300.0;
const FRAME_TICKS: u64 = 10; // 30 Hz
const LATENCY_TICKS: u64 = 15; // 50 ms
const ARM_SPEED_M_S: f64 = 0.25;
const ARM_TURN_RAD_S: f64 = 0.5;

/// A kinematic TX90 (q follows the IK solution exactly), a tripod rig and a delayed camera.
struct Cell {
    model: RobotModel,
    kin: Kinematics,
    ik: IkSolver,
    q: Vec<f64>,
    q_out: Vec<f64>,
    history: JointHistory,
    rig: StereoRig,
    base_T_cam: Isometry3<f64>,
    marker_true: MarkerModel,
    rng: StdRng,
    tick: u64,
    in_flight: VecDeque<(u64, MarkerObservation)>,
}

impl Cell {
    fn new(seed: u64) -> Self {
        let model = RobotModel::tx90();
        let mut kin = Kinematics::new(&model);
        kin.forward(&model, &Q0).expect("valid q");
        let flange = kin.tip_pose().translation.vector;
        let eye = flange + Vector3::from(RIG_DIRECTION).normalize() * RIG_DISTANCE_M;
        let ik = IkSolver::new(&model, IkSettings::default()).expect("valid settings");
        let mut history = JointHistory::new(6, 300).expect("valid");
        history.push(0.0, &Q0).expect("first state");
        Self {
            model,
            kin,
            ik,
            q: Q0.to_vec(),
            q_out: Q0.to_vec(),
            history,
            rig: rig(),
            base_T_cam: look_at(&eye, &flange, 0.05),
            // The marker sits 2 mm off its drawing.
            marker_true: marker_shifted(Vector3::new(0.002, -0.001, 0.0015)),
            rng: StdRng::seed_from_u64(seed),
            tick: 0,
            in_flight: VecDeque::new(),
        }
    }

    fn t(&self) -> f64 {
        self.tick as f64 * TICK_S
    }

    fn flange(&mut self) -> Isometry3<f64> {
        self.kin.forward(&self.model, &self.q).expect("valid q");
        *self.kin.tip_pose()
    }

    /// One control tick towards `target`; returns the frames arriving now.
    fn step(&mut self, target: Option<&Isometry3<f64>>) -> Vec<MarkerObservation> {
        self.tick += 1;
        if let Some(target) = target {
            let pose = self.flange();
            let d = target.translation.vector - pose.translation.vector;
            let step = ARM_SPEED_M_S * TICK_S;
            let p = if d.norm() > step {
                pose.translation.vector + d * (step / d.norm())
            } else {
                target.translation.vector
            };
            let e = so3::rotation_error(&target.rotation, &pose.rotation);
            let turn = ARM_TURN_RAD_S * TICK_S;
            let r = if e.norm() > turn {
                so3::exp(&(e * (turn / e.norm()))) * pose.rotation
            } else {
                target.rotation
            };
            let next = Isometry3::from_parts(Translation3::from(p), r);
            self.ik
                .solve(&self.model, &next, &self.q, &mut self.q_out)
                .expect("valid input");
            self.q.copy_from_slice(&self.q_out);
        }
        let t = self.t();
        self.history.push(t, &self.q).expect("increasing time");
        if self.tick % FRAME_TICKS == 0 {
            let pose = self.flange();
            if let Some(obs) = simulate_observation(
                &self.rig,
                &self.base_T_cam,
                &pose,
                &self.marker_true,
                t,
                &mut self.rng,
                SIGMA_PX,
            ) {
                self.in_flight.push_back((self.tick + LATENCY_TICKS, obs));
            }
        }
        let mut arrived = vec![];
        while self
            .in_flight
            .front()
            .is_some_and(|(due, _)| *due <= self.tick)
        {
            if let Some((_, obs)) = self.in_flight.pop_front() {
                arrived.push(obs);
            }
        }
        arrived
    }
}

/// The supervisor's part: start an exploration when the calibrator asks for one, feed frames.
struct Supervisor {
    cal: OnlineCalibrator,
    exploration: Option<Exploration>,
    /// The pose explorations are centred on (the flange at the start: a safe, reachable pose).
    home: Isometry3<f64>,
    /// Flange position and time of the last progress towards a waypoint.
    progress: (Vector3<f64>, f64),
    /// (capture time, state after the frame) of every frame fed.
    frames: Vec<(f64, CalibrationState)>,
    /// Deferred re-estimation: each job runs on a thread of its own and is adopted this long
    /// after it was taken (s); `None`: inline.
    adopt_after_s: Option<f64>,
    in_flight: Option<(f64, std::thread::JoinHandle<Box<ReestimationJob>>)>,
    /// What every adoption did.
    adoptions: Vec<Adoption>,
}

impl Supervisor {
    fn new(cell: &mut Cell) -> Self {
        let cal = OnlineCalibrator::new(
            cell.rig,
            marker_nominal(),
            &cell.model,
            CalibratorConfig::default(),
        )
        .expect("valid config");
        let home = cell.flange();
        Self {
            cal,
            exploration: None,
            home,
            progress: (home.translation.vector, 0.0),
            frames: vec![],
            adopt_after_s: None,
            in_flight: None,
            adoptions: vec![],
        }
    }

    fn deferred(cell: &mut Cell, adopt_after_s: f64) -> Self {
        let mut sup = Self::new(cell);
        sup.cal.set_deferred(true);
        sup.adopt_after_s = Some(adopt_after_s);
        sup
    }

    /// Deferred mode: adopt the job in flight when due, then hand out the next one.
    fn jobs(&mut self, t: f64) {
        let Some(delay) = self.adopt_after_s else {
            return;
        };
        if self.in_flight.as_ref().is_some_and(|(due, _)| *due <= t)
            && let Some((_, handle)) = self.in_flight.take()
        {
            let job = handle.join().expect("the job does not panic");
            self.adoptions.push(self.cal.adopt(job));
        }
        if self.in_flight.is_none()
            && let Some(mut job) = self.cal.take_job()
        {
            let handle = std::thread::spawn(move || {
                job.run();
                job
            });
            self.in_flight = Some((t + delay, handle));
        }
    }

    /// Runs ticks until `done` or `max_s` of simulated time; `moving` may move the rig.
    fn run(
        &mut self,
        cell: &mut Cell,
        max_s: f64,
        mut moving: impl FnMut(f64) -> Option<Isometry3<f64>>,
        mut done: impl FnMut(&OnlineCalibrator) -> bool,
    ) -> bool {
        let end = cell.t() + max_s;
        while cell.t() < end {
            if let Some(pose) = moving(cell.t()) {
                cell.base_T_cam = pose;
            }
            let flange = cell.flange();
            if self.exploration.is_none() && self.cal.needs_exploration() {
                self.exploration = Some(
                    Exploration::new(&ExplorationConfig::default(), &self.home).expect("valid"),
                );
            }
            // A waypoint the arm makes no progress towards for 1 s is unreachable: skip it.
            if (flange.translation.vector - self.progress.0).norm() > 0.005 {
                self.progress = (flange.translation.vector, cell.t());
            } else if cell.t() - self.progress.1 > 1.0 {
                if let Some(e) = self.exploration.as_mut() {
                    e.skip_waypoint();
                }
                self.progress = (flange.translation.vector, cell.t());
            }
            let target = self
                .exploration
                .as_mut()
                .and_then(|e| e.next(&flange, self.cal.needs_exploration()));
            if target.is_none() {
                self.exploration = None;
            }
            self.jobs(cell.t());
            for obs in cell.step(target.as_ref()) {
                let update = self
                    .cal
                    .observe(&cell.model, &cell.history, &obs)
                    .expect("valid frame");
                if self.adopt_after_s.is_some() {
                    assert!(
                        update.reestimation.is_none(),
                        "a deferred re-estimation ran inline"
                    );
                }
                self.frames.push((obs.t_capture_s(), update.state));
            }
            self.jobs(cell.t());
            if done(&self.cal) {
                return true;
            }
        }
        false
    }
}

fn accuracy(cal: &OnlineCalibrator, cell: &mut Cell) -> (f64, f64) {
    let est = cal.estimate().expect("calibrated");
    let centre = cell.flange().translation.vector;
    (
        rotation_error_deg(&est.base_T_cam, &cell.base_T_cam),
        workspace_error_m(&est.base_T_cam, &cell.base_T_cam, &centre, 0.2) * 1e3,
    )
}

fn calibrated(cal: &OnlineCalibrator) -> bool {
    cal.state() == CalibrationState::Calibrated
}

fn report_estimate(label: &str, cal: &OnlineCalibrator, cell: &mut Cell) -> (f64, f64) {
    let (rot, ws) = accuracy(cal, cell);
    let est = cal.estimate().expect("calibrated");
    println!(
        "{label}: {rot:.4} deg, workspace {ws:.3} mm ({} pairs, spread {:.3} m, rms {:.3} px, \
         std {:.3} deg / {:.2} mm, offset {:?} {:?} ± {:?} mm)",
        est.pairs_used,
        est.conditioning.spread_m.z,
        est.rms_reprojection_px,
        est.rotation_std_deg.norm(),
        est.translation_std_mm.norm(),
        est.offset_status,
        (est.offset_flange * 1e3).map(|v| (v * 100.0).round() / 100.0),
        est.offset_std_mm.map(|v| (v * 100.0).round() / 100.0),
    );
    (rot, ws)
}

/// Calibrates from scratch, moves the rig by `rotation_deg` about a generic axis and
/// `translation_m`, and checks detection and recalibration (re-estimations inline, or deferred
/// and adopted `adopt_after_s` later). Returns the supervisor.
fn rig_moved_scenario(
    seed: u64,
    cam_T_moved: Isometry3<f64>,
    label: &str,
    adopt_after_s: Option<f64>,
) -> Supervisor {
    let mut cell = Cell::new(seed);
    let mut sup = match adopt_after_s {
        None => Supervisor::new(&mut cell),
        Some(delay) => Supervisor::deferred(&mut cell, delay),
    };
    assert!(
        sup.run(&mut cell, 40.0, |_| None, calibrated),
        "no initial calibration"
    );
    let t_first = cell.t();
    let (rot, ws) = report_estimate(
        &format!("{label}: initial calibration at {t_first:.1} s"),
        &sup.cal,
        &mut cell,
    );
    assert!(rot <= 0.1 && ws <= PROMISE_MM, "{rot} deg, {ws} mm");
    // Still rig for 2 s: nothing happens.
    assert!(!sup.run(&mut cell, 2.0, |_| None, |c| !calibrated(c)));
    let t_move = cell.t();
    let moved = cell.base_T_cam * cam_T_moved;
    cell.base_T_cam = moved;
    assert!(sup.run(
        &mut cell,
        2.0,
        |_| None,
        |c| c.state() == CalibrationState::Recalibrating
    ));
    let frames = sup
        .frames
        .iter()
        .filter(|(t, _)| *t > t_move)
        .position(|(_, s)| *s == CalibrationState::Recalibrating)
        .map(|i| i + 1);
    println!("{label}: detected after {frames:?} camera frames");
    assert!(frames.is_some_and(|n| n <= 3), "{frames:?}");
    assert!(
        sup.run(&mut cell, 60.0, |_| None, calibrated),
        "no recalibration"
    );
    let (rot, ws) = report_estimate(
        &format!(
            "{label}: recalibrated {:.1} s after the move",
            cell.t() - t_move
        ),
        &sup.cal,
        &mut cell,
    );
    assert!(
        rot <= 0.1 && ws <= PROMISE_MM,
        "recalibration {rot} deg, {ws} mm"
    );
    let states: Vec<String> = sup
        .cal
        .transitions()
        .map(|t| format!("{:.2} s {}→{}", t.t_s, t.from, t.to))
        .collect();
    println!("{label}: transitions {states:?}");
    sup
}

/// A rig knocked by 2° about a generic axis and 2 cm.
fn two_deg_two_cm() -> Isometry3<f64> {
    let axis = Vector3::new(0.3, -0.8, 0.5).normalize();
    Isometry3::from_parts(
        Translation3::from(Vector3::new(0.6, 0.3, -0.74).normalize() * 0.02),
        so3::exp(&(axis * 2f64.to_radians())),
    )
}

#[test]
fn rig_moved_by_2_deg_and_2_cm_is_detected_and_recalibrated() {
    let motion = two_deg_two_cm();
    rig_moved_scenario(21, motion, "2 deg / 2 cm", None);
}

/// The same cell with every re-estimation run on another thread and adopted 20 ms (20 ticks)
/// after the frame that asked for it: detected as fast (the residual watch stays in the frame),
/// recalibrated as accurately, and every job either applied or, when the calibrator moved on
/// meanwhile, discarded as stale — none lost.
#[test]
fn deferred_re_estimation_on_a_worker_thread_recalibrates_as_well() {
    let motion = two_deg_two_cm();
    let sup = rig_moved_scenario(21, motion, "2 deg / 2 cm, deferred 20 ms", Some(0.02));
    let applied = sup
        .adoptions
        .iter()
        .filter(|a| matches!(a, Adoption::Applied(_)))
        .count();
    let stale = sup
        .adoptions
        .iter()
        .filter(|a| **a == Adoption::Stale)
        .count();
    println!(
        "deferred: {} jobs adopted, {applied} applied, {stale} stale",
        sup.adoptions.len()
    );
    // One candidate per calibration at least (the exploration ends once the set is well
    // conditioned, so often exactly one).
    assert!(applied >= 2, "{:?}", sup.adoptions);
    assert_eq!(applied + stale, sup.adoptions.len(), "{:?}", sup.adoptions);
    assert!(sup.cal.is_deferred());
}

/// Adopted right after the frame that asked for it, a deferred re-estimation is the inline one:
/// the same states at every frame of a calibration from scratch and of the recalibration after
/// a move, and estimates equal to within a small fraction of their uncertainty (a candidate
/// that is confirmed in the frame that refreshed it is the refreshed one inline, the previous
/// one deferred).
#[test]
fn deferred_re_estimation_adopted_at_once_equals_inline() {
    let motion = two_deg_two_cm();
    let inline = rig_moved_scenario(22, motion, "inline", None);
    let deferred = rig_moved_scenario(22, motion, "deferred at once", Some(0.0));
    let states = |s: &Supervisor| s.frames.iter().map(|(_, st)| *st).collect::<Vec<_>>();
    let (a, b) = (states(&inline), states(&deferred));
    let differ = a.iter().zip(&b).filter(|(x, y)| x != y).count();
    assert!(
        differ <= 2 && a.len().abs_diff(b.len()) <= 2,
        "{differ} of {} frames in different states",
        a.len()
    );
    let (ea, eb) = (
        inline.cal.estimate().expect("calibrated"),
        deferred.cal.estimate().expect("calibrated"),
    );
    let d = tangent_error(&ea.base_T_cam, &eb.base_T_cam);
    let std_m = ea.translation_std_mm.norm() * 1e-3;
    println!(
        "inline vs deferred: {differ} frames differ; estimates {:.3} mm apart (σ {:.3} mm)",
        d.fixed_rows::<3>(0).norm() * 1e3,
        std_m * 1e3
    );
    assert!(d.fixed_rows::<3>(0).norm() <= 0.5 * std_m);
}

/// Jobs that no longer describe the calibrator's pairs are refused, as are jobs not run and
/// jobs of another calibrator; one job is out at a time.
#[test]
fn stale_unrun_and_foreign_jobs_are_not_applied() {
    let model = RobotModel::tx90();
    let config = CalibratorConfig {
        pairs: PairSetConfig {
            min_pairs: 6,
            ..PairSetConfig::default()
        },
        ..CalibratorConfig::default()
    };
    let mut rng = StdRng::seed_from_u64(31);
    let s = scene(&mut rng, 40, 0.25, 0.6, &marker_nominal());
    let feed = |cal: &mut OnlineCalibrator, from: usize, to: usize| {
        for p in &s.pairs[from..to] {
            cal.observe_pose(p.base_T_flange(), p.observation())
                .expect("valid frame");
        }
    };
    let new = || {
        let mut cal =
            OnlineCalibrator::new(rig(), marker_nominal(), &model, config).expect("valid");
        cal.set_deferred(true);
        cal
    };
    // Applied: a candidate from the pairs as they were.
    let mut cal = new();
    feed(&mut cal, 0, 20);
    let mut job = cal
        .take_job()
        .unwrap_or_else(|| panic!("no job: {:?}", cal.conditioning()));
    assert!(cal.take_job().is_none(), "one job out at a time");
    assert!(cal.job_out() && job.pairs() >= 6 && !job.is_done());
    assert!(cal.candidate().is_none(), "nothing estimated inline");
    job.run();
    assert_eq!(
        cal.adopt(job),
        Adoption::Applied(ReestimationOutcome::Candidate)
    );
    assert!(cal.candidate().is_some() && !cal.job_out());

    // Stale: the calibrator was reset while the job was out.
    let mut cal = new();
    feed(&mut cal, 0, 20);
    let mut job = cal.take_job().expect("a job");
    job.run();
    cal.reset(100.0);
    assert_eq!(cal.adopt(job), Adoption::Stale);
    assert!(cal.candidate().is_none());

    // Not run.
    let mut cal = new();
    feed(&mut cal, 0, 20);
    let job = cal.take_job().expect("a job");
    assert_eq!(cal.adopt(job), Adoption::NotRun);
    assert!(cal.candidate().is_none());

    // Foreign: handed to a calibrator that had none out.
    let mut cal = new();
    feed(&mut cal, 0, 20);
    let mut job = cal.take_job().expect("a job");
    job.run();
    let mut other = new();
    assert_eq!(other.adopt(job), Adoption::Foreign);

    // A request while the job is out is served at adoption, with the pairs of that moment.
    let mut cal = new();
    let mut fed = 0;
    let mut job = loop {
        feed(&mut cal, fed, fed + 1);
        fed += 1;
        if let Some(job) = cal.take_job() {
            break job;
        }
    };
    let first = job.pairs();
    feed(&mut cal, fed, fed + 10);
    assert!(cal.take_job().is_none());
    job.run();
    assert!(matches!(cal.adopt(job), Adoption::Applied(_)));
    let next = cal
        .take_job()
        .expect("the request made while the first was out");
    assert!(next.pairs() > first, "{} ≤ {first}", next.pairs());
}

#[test]
fn rig_moved_by_30_deg_and_half_a_metre_is_detected_and_recalibrated() {
    // Mostly a roll about the optical axis and a step towards the scene, so the working volume
    // stays in view (a rig that no longer sees the marker cannot be recalibrated).
    let axis = Vector3::new(0.15, 0.1, 1.0).normalize();
    let motion = Isometry3::from_parts(
        Translation3::from(Vector3::new(0.35, -0.1, 0.93).normalize() * 0.5),
        so3::exp(&(axis * 30f64.to_radians())),
    );
    rig_moved_scenario(22, motion, "30 deg / 0.5 m", None);
}

#[test]
fn a_rig_carried_for_seconds_never_locks_in_half_moved() {
    let mut cell = Cell::new(23);
    let mut sup = Supervisor::new(&mut cell);
    assert!(sup.run(&mut cell, 40.0, |_| None, calibrated));
    let start = cell.base_T_cam;
    let axis = Vector3::new(0.2, 0.3, 1.0).normalize();
    let end = start
        * Isometry3::from_parts(
            Translation3::new(0.25, 0.05, 0.1),
            so3::exp(&(axis * 15f64.to_radians())),
        );
    let (t0, carry_s) = (cell.t(), 4.0);
    // Smooth-step carry: slow at both ends, the hard case for a lock-in test.
    let pose_at = move |t: f64| {
        let s = ((t - t0) / carry_s).clamp(0.0, 1.0);
        let s = s * s * (3.0 - 2.0 * s);
        start.lerp_slerp(&end, s)
    };
    sup.run(&mut cell, carry_s, |t| Some(pose_at(t)), |_| false);
    let t_end = cell.t();
    assert_ne!(
        sup.cal.state(),
        CalibrationState::Calibrated,
        "locked in while carried"
    );
    assert!(
        sup.run(&mut cell, 60.0, |_| None, calibrated),
        "no recalibration"
    );
    let relocks: Vec<f64> = sup
        .cal
        .transitions()
        .filter(|t| t.to == CalibrationState::Calibrated && t.t_s > t0)
        .map(|t| t.t_s)
        .collect();
    println!(
        "carried {carry_s} s from {t0:.2} s: calibrated again at {relocks:?} s (carry ended {t_end:.2} s)"
    );
    assert!(
        relocks.iter().all(|&t| t >= t_end - 0.1),
        "locked in during the carry: {relocks:?}"
    );
    let (rot, ws) = report_estimate("after the carry", &sup.cal, &mut cell);
    assert!(rot <= 0.1 && ws <= PROMISE_MM, "{rot} deg, {ws} mm");
}

#[test]
fn a_still_rig_raises_no_alarm_over_ten_minutes() {
    let mut cell = Cell::new(24);
    let mut sup = Supervisor::new(&mut cell);
    assert!(sup.run(&mut cell, 40.0, |_| None, calibrated));
    let q_end = cell.q.clone();
    let t0 = cell.t();
    // Ten minutes of slow tracking-like motion, defined in joint space (no IK needed):
    // the joint history is filled at 300 Hz, frames come at 30 Hz with 50 ms latency.
    let amplitude = [0.15, 0.08, 0.1, 0.1, 0.1, 0.2];
    let period_s = [37.0, 29.0, 23.0, 41.0, 19.0, 31.0];
    let q_at = |t: f64| -> Vec<f64> {
        (0..6)
            .map(|i| {
                q_end[i] + amplitude[i] * (std::f64::consts::TAU * (t - t0) / period_s[i]).sin()
            })
            .collect()
    };
    let ticks = (600.0 / TICK_S) as u64;
    let (mut frames, mut suspects, mut recalibrations, mut max_ratio) = (0u64, 0, 0, 0.0_f64);
    let mut kin = Kinematics::new(&cell.model);
    let mut pending = VecDeque::new();
    for _ in 0..ticks {
        cell.tick += 1;
        let t = cell.t();
        let q = q_at(t);
        cell.history.push(t, &q).expect("increasing");
        if cell.tick % FRAME_TICKS == 0 {
            kin.forward(&cell.model, &q).expect("valid q");
            if let Some(obs) = simulate_observation(
                &cell.rig,
                &cell.base_T_cam,
                kin.tip_pose(),
                &cell.marker_true,
                t,
                &mut cell.rng,
                SIGMA_PX,
            ) {
                pending.push_back((cell.tick + LATENCY_TICKS, obs));
            }
        }
        while pending.front().is_some_and(|(due, _)| *due <= cell.tick) {
            let Some((_, obs)) = pending.pop_front() else {
                break;
            };
            let u = sup
                .cal
                .observe(&cell.model, &cell.history, &obs)
                .expect("valid frame");
            frames += 1;
            if let Some(test) = u.frame_test {
                max_ratio = max_ratio.max(test.statistic / test.threshold);
            }
            if let Some(tr) = u.transition {
                match tr.to {
                    CalibrationState::Suspect => suspects += 1,
                    CalibrationState::Recalibrating => recalibrations += 1,
                    _ => {}
                }
            }
        }
    }
    let est = sup.cal.estimate().expect("still calibrated");
    println!(
        "still rig, 10 min: {frames} frames, {suspects} suspect frames, {recalibrations} recalibrations, \
         largest χ²/threshold {max_ratio:.3}, final estimate from {} pairs",
        est.pairs_used
    );
    assert!(frames > 17_000);
    assert_eq!(recalibrations, 0);
    assert_eq!(suspects, 0);
}

/// Pairs taken while the arm moves at 0.5 m/s, camera latency 50 ms: pairing each frame with
/// the joint state at its capture time versus at its arrival time (the latest one).
#[test]
fn time_aligned_pairing_removes_the_latency_bias() {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let rig = rig();
    let marker = marker_nominal();
    kin.forward(&model, &Q0).expect("valid");
    let flange0 = kin.tip_pose().translation.vector;
    let eye = flange0 + Vector3::from(RIG_DIRECTION).normalize() * RIG_DISTANCE_M;
    let base_T_cam = look_at(&eye, &flange0, 0.05);
    // Joint-space sinusoids, scaled so that the flange moves at 0.5 m/s on average.
    let amplitude = [0.35, 0.2, 0.25, 0.3, 0.3, 0.4];
    let freq_hz = [0.17, 0.23, 0.28, 0.22, 0.31, 0.14];
    let q_at = |t: f64, scale: f64| -> Vec<f64> {
        (0..6)
            .map(|i| Q0[i] + scale * amplitude[i] * (std::f64::consts::TAU * freq_hz[i] * t).sin())
            .collect()
    };
    let (dt, duration_s, latency_s) = (1e-3, 8.0, 0.05);
    let mean_speed = |scale: f64, kin: &mut Kinematics| {
        let mut last: Option<Vector3<f64>> = None;
        let mut path = 0.0;
        for k in 0..=(duration_s / dt) as usize {
            kin.forward(&model, &q_at(k as f64 * dt, scale))
                .expect("valid");
            let p = kin.tip_pose().translation.vector;
            if let Some(l) = last {
                path += (p - l).norm();
            }
            last = Some(p);
        }
        path / duration_s
    };
    let mut scale = 1.0;
    for _ in 0..3 {
        scale *= 0.5 / mean_speed(scale, &mut kin);
    }
    let speed = mean_speed(scale, &mut kin);
    let mut history = JointHistory::new(6, 1000).expect("valid");
    let mut rng = StdRng::seed_from_u64(25);
    let (mut aligned, mut naive) = (vec![], vec![]);
    let mut q = vec![0.0; 6];
    let mut pending: VecDeque<MarkerObservation> = VecDeque::new();
    for k in 0..=(duration_s / dt) as usize {
        let t = k as f64 * dt;
        let qt = q_at(t, scale);
        history.push(t, &qt).expect("increasing");
        if k % 33 == 0 {
            kin.forward(&model, &qt).expect("valid");
            let pose = *kin.tip_pose();
            if let Some(obs) =
                simulate_observation(&rig, &base_T_cam, &pose, &marker, t, &mut rng, SIGMA_PX)
            {
                pending.push_back(obs);
            }
        }
        // Frames arrive 50 ms after capture.
        while pending
            .front()
            .is_some_and(|o| o.t_capture_s() + latency_s <= t + 1e-9)
        {
            let Some(obs) = pending.pop_front() else {
                break;
            };
            aligned.push(
                CalibrationPair::from_history(&model, &mut kin, &history, &mut q, obs)
                    .expect("covered"),
            );
            let latest = obs.with_capture_time(t).expect("finite");
            let naive_pair =
                CalibrationPair::from_history(&model, &mut kin, &history, &mut q, latest)
                    .expect("covered");
            // Keep the true capture time as the pair's time stamp for bookkeeping only.
            naive.push(naive_pair);
        }
    }
    let centre = flange0;
    let measure = |pairs: &[CalibrationPair]| {
        let r = calibrate_extrinsics_from_pairs(
            &rig,
            &marker,
            pairs,
            Method::MaximumLikelihood,
            &no_offset(),
        )
        .expect("valid");
        let e = r.estimate.expect("estimate");
        (
            rotation_error_deg(&e.base_T_cam, &base_T_cam),
            workspace_error_m(&e.base_T_cam, &base_T_cam, &centre, 0.2) * 1e3,
            e.rms_reprojection_px,
            r.conditioning.spread_m.z,
        )
    };
    let a = measure(&aligned);
    let n = measure(&naive);
    println!(
        "arm at {speed:.2} m/s, latency 50 ms, {} pairs (thinnest spread {:.3} m):",
        aligned.len(),
        a.3
    );
    println!(
        "  time-aligned pairing: {:.4} deg, workspace {:.3} mm, rms {:.3} px",
        a.0, a.1, a.2
    );
    println!(
        "  naive (latest q):     {:.4} deg, workspace {:.3} mm, rms {:.3} px",
        n.0, n.1, n.2
    );
    assert!((speed - 0.5).abs() < 0.02);
    assert!(a.0 <= 0.1 && a.1 <= 1.0, "aligned {a:?}");
    assert!(n.1 >= 5.0 * a.1, "naive {n:?} vs aligned {a:?}");

    // The online calibrator on both streams: the naive one's fit is inconsistent.
    let run = |pairs: &[CalibrationPair]| {
        let mut cal =
            OnlineCalibrator::new(rig, marker, &model, CalibratorConfig::default()).expect("valid");
        for p in pairs {
            cal.observe_pose(p.base_T_flange(), p.observation())
                .expect("valid");
        }
        (
            cal.state(),
            cal.estimate()
                .map(|e| workspace_error_m(&e.base_T_cam, &base_T_cam, &centre, 0.2) * 1e3),
        )
    };
    let (sa, ea) = run(&aligned);
    let (sn, en) = run(&naive);
    println!("  online, aligned: {sa} (workspace {ea:?} mm); naive: {sn} (workspace {en:?} mm)");
    assert_eq!(sa, CalibrationState::Calibrated);
    assert!(ea.is_some_and(|e| e <= 1.0), "aligned: {ea:?} mm");
    // The latency bias makes the naive pairs inconsistent with any rigid transform: the
    // calibrator's consistency check never accepts them (measured: still collecting).
    assert_ne!(
        sn,
        CalibrationState::Calibrated,
        "the naive pairs were accepted (workspace {en:?} mm)"
    );
}

#[test]
fn online_calibrator_refuses_bad_input_and_bad_config() {
    let model = RobotModel::tx90();
    let rig = rig();
    let err = OnlineCalibrator::new(
        rig,
        marker_nominal(),
        &model,
        CalibratorConfig {
            false_alarm_probability: 0.0,
            ..CalibratorConfig::default()
        },
    )
    .expect_err("bad probability");
    assert!(err.to_string().contains("false_alarm_probability"), "{err}");
    let err = OnlineCalibrator::new(
        rig,
        marker_nominal(),
        &model,
        CalibratorConfig {
            pairs: PairSetConfig {
                min_pairs: 500,
                ..PairSetConfig::default()
            },
            ..CalibratorConfig::default()
        },
    )
    .expect_err("min_pairs > capacity");
    assert!(err.to_string().contains("pairs.min_pairs"), "{err}");
    for (config, name) in [
        (
            CalibratorConfig {
                max_predicted_error_m: 0.0,
                ..CalibratorConfig::default()
            },
            "max_predicted_error_m",
        ),
        (
            CalibratorConfig {
                imprecise_patience_s: f64::NAN,
                ..CalibratorConfig::default()
            },
            "imprecise_patience_s",
        ),
        (
            CalibratorConfig {
                workspace: WorkspaceBox {
                    min_base: Vector3::new(0.0, 1.0, 0.0),
                    max_base: Vector3::new(1.0, 0.0, 1.0),
                },
                ..CalibratorConfig::default()
            },
            "workspace",
        ),
    ] {
        let err = OnlineCalibrator::new(rig, marker_nominal(), &model, config).expect_err(name);
        assert!(err.to_string().contains(name), "{err}");
    }

    // A one-point marker cannot hold an observation of four corners.
    let one = MarkerModel::from_points_flange(&[Vector3::zeros()]).expect("valid");
    let mut cal =
        OnlineCalibrator::new(rig, one, &model, CalibratorConfig::default()).expect("valid");
    let mut rng = StdRng::seed_from_u64(8);
    let s = scene(&mut rng, 1, 0.01, 0.0, &marker_nominal());
    let obs = *s.pairs[0].observation();
    let err = cal
        .observe_pose(s.pairs[0].base_T_flange(), &obs)
        .expect_err("corner 3");
    assert!(
        matches!(
            err,
            CalibrationError::CornerOutsideMarker { index: 3, count: 1 }
        ),
        "{err}"
    );
    // A frame captured outside the joint history.
    let mut cal = OnlineCalibrator::new(rig, marker_nominal(), &model, CalibratorConfig::default())
        .expect("valid");
    let mut history = JointHistory::new(6, 10).expect("valid");
    history.push(10.0, &Q0).expect("first");
    history.push(10.1, &Q0).expect("second");
    let err = cal
        .observe(&model, &history, &obs)
        .expect_err("t = 0 s not covered");
    assert!(err.to_string().contains("[10, 10.1]"), "{err}");
    assert_eq!(cal.state(), CalibrationState::Uncalibrated);
    assert!(cal.transitions().next().is_none());
}

/// Accuracy of the online calibration from scratch over 40 seeds (about a second): every seed
/// calibrates (none is skipped). The estimate is taken as soon as its predicted error over the
/// workspace box is within 2 mm (`CalibratorConfig::max_predicted_error_m`); the arm of this
/// harness stops there, so nothing refines it later. Measured: rotation median 0.038° / p90
/// 0.072°, workspace median 0.70 mm / p90 1.65 mm (max 2.24), calibrated after 7.2 s (median)
/// on 60 pairs (with the spread threshold of 0.08 m the precision check replaced: 0.63 / 1.17 mm
/// after 8.4 s). Asserted: every seed within 60 s; median ≤ 1 mm and p90 ≤ 2 mm, the
/// recalibration promise (`uvs_sim::metrics::RECALIBRATION_TOLERANCE_MM`).
#[test]
fn online_calibration_accuracy_over_seeds() {
    let (mut rot, mut ws, mut times, mut pairs) = (vec![], vec![], vec![], vec![]);
    let mut failed = Vec::new();
    for seed in 0..40 {
        let mut cell = Cell::new(100 + seed);
        let mut sup = Supervisor::new(&mut cell);
        if !sup.run(&mut cell, 60.0, |_| None, calibrated) {
            failed.push(seed);
            continue;
        }
        let (r, w) = accuracy(&sup.cal, &mut cell);
        rot.push(r);
        ws.push(w);
        times.push(cell.t());
        pairs.push(sup.cal.estimate().map_or(0.0, |e| e.pairs_used as f64));
    }
    assert!(
        failed.is_empty(),
        "seeds not calibrated within 60 s: {failed:?}"
    );
    let q90 = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[(v.len() * 9) / 10]
    };
    let (ws_median, ws_p90) = (median(&mut ws.clone()), q90(&mut ws));
    println!(
        "{} runs: rotation median {:.4} / p90 {:.4} deg; workspace median {ws_median:.3} / p90 \
         {ws_p90:.3} mm (max {:.3}); time median {:.1} s; pairs median {:.0}",
        rot.len(),
        median(&mut rot.clone()),
        q90(&mut rot),
        ws.last().copied().unwrap_or(f64::NAN),
        median(&mut times),
        median(&mut pairs)
    );
    assert!(ws_median <= 1.0, "workspace error median {ws_median} mm");
    assert!(ws_p90 <= PROMISE_MM, "workspace error p90 {ws_p90} mm");
}

/// `predicted_error_m` against two independent routes: the mean of `point_covariance_base`'s
/// trace over the box by Simpson's rule (exact for the quadratic it is), and Monte Carlo: pose
/// errors drawn from the covariance and applied in the estimate's own convention
/// (`R·exp(ω)`, `t + R·v`), the mapping error averaged over random points of the box.
#[test]
fn predicted_error_is_the_rms_mapping_error_over_the_box() {
    let mut rng = StdRng::seed_from_u64(21);
    let s = scene(&mut rng, 30, 0.1, 0.3, &marker_nominal());
    let e = calibrate_extrinsics_from_pairs(
        &rig(),
        &marker_nominal(),
        &s.pairs,
        Method::MaximumLikelihood,
        &SolverConfig::default(),
    )
    .expect("valid")
    .estimate
    .expect("an estimate");
    let region = WorkspaceBox::TX90_FRONT;
    let predicted = e.predicted_error_m(&region);
    let size = region.max_base - region.min_base;

    let weights = [1.0 / 6.0, 4.0 / 6.0, 1.0 / 6.0];
    let mut simpson = 0.0;
    for (i, wi) in weights.iter().enumerate() {
        for (j, wj) in weights.iter().enumerate() {
            for (k, wk) in weights.iter().enumerate() {
                let f = Vector3::new(i as f64, j as f64, k as f64) * 0.5;
                let p = Point3::from(region.min_base + size.component_mul(&f));
                let p_cam = e.base_T_cam.inverse_transform_point(&p);
                simpson += wi * wj * wk * e.point_covariance_base(&p_cam.coords).trace();
            }
        }
    }
    assert!(
        (predicted * predicted - simpson).abs() <= 1e-9 * simpson,
        "closed form {predicted} m, Simpson {} m",
        simpson.sqrt()
    );

    let chol = e.pose_covariance().cholesky().expect("positive definite");
    let (n, mut sum) = (20_000, 0.0);
    let r = e.base_T_cam.rotation;
    for _ in 0..n {
        let z = nalgebra::Vector6::from_fn(|_, _| StandardNormal.sample(&mut rng));
        let d = chol.l() * z;
        let v = Vector3::new(d[0], d[1], d[2]);
        let w = Vector3::new(d[3], d[4], d[5]);
        let perturbed = Isometry3::from_parts(
            Translation3::from(e.base_T_cam.translation.vector + r * v),
            r * so3::exp(&w),
        );
        let f = Vector3::from_fn(|_, _| rng.random_range(0.0..1.0));
        let p = Point3::from(region.min_base + size.component_mul(&f));
        let p_cam = e.base_T_cam.inverse_transform_point(&p);
        sum += (perturbed * p_cam - p).norm_squared();
    }
    let monte_carlo = (sum / f64::from(n)).sqrt();
    println!(
        "predicted {:.3} mm, Simpson {:.3} mm, Monte Carlo {:.3} mm",
        predicted * 1e3,
        simpson.sqrt() * 1e3,
        monte_carlo * 1e3
    );
    assert!(
        (monte_carlo / predicted - 1.0).abs() < 0.03,
        "Monte Carlo {monte_carlo} m against {predicted} m"
    );
    // A box twice the size around the same centre is mapped worse (the rotation's lever arm).
    let centre = (region.min_base + region.max_base) * 0.5;
    let wider = WorkspaceBox {
        min_base: centre - size,
        max_base: centre + size,
    };
    assert!(e.predicted_error_m(&wider) > 1.2 * predicted);
}

/// Feeds `pairs` one per 0.1 s to a calibrator with `config`; returns what every
/// re-estimation did (capture time, outcome, whether exploration was asked for after it) and
/// the calibrator.
fn feed(
    pairs: &[CalibrationPair],
    config: CalibratorConfig,
) -> (Vec<(f64, ReestimationOutcome, bool)>, OnlineCalibrator) {
    let model = RobotModel::tx90();
    let mut cal = OnlineCalibrator::new(rig(), marker_nominal(), &model, config).expect("valid");
    let mut log = vec![];
    for (k, pair) in pairs.iter().enumerate() {
        let t = 0.1 * k as f64;
        let obs = pair.observation().with_capture_time(t).expect("finite");
        let update = cal.observe_pose(pair.base_T_flange(), &obs).expect("valid");
        if let Some(r) = update.reestimation {
            log.push((t, r, cal.needs_exploration()));
        }
    }
    (log, cal)
}

/// The precision check (module docs, check 4). A consistent, stable candidate predicted to map
/// the workspace worse than the limit is refused, nothing is dropped, and the calibrator keeps
/// asking for exploration although its pairs are well conditioned; once the predicted error
/// has gone `imprecise_patience_s` without improving by 5 %, the latest is taken and
/// confirmed; with an infinite patience never; under the default limit the first candidate
/// below it is taken.
#[test]
fn an_imprecise_candidate_is_refused_until_exploring_stops_improving_it() {
    let mut rng = StdRng::seed_from_u64(31);
    let s = scene(&mut rng, 300, 0.15, 0.6, &marker_nominal());
    let strict = CalibratorConfig {
        max_predicted_error_m: 1e-6,
        imprecise_patience_s: 1.0,
        ..CalibratorConfig::default()
    };
    let (log, cal) = feed(&s.pairs, strict);
    let taken = log
        .iter()
        .position(|(_, r, _)| matches!(r, ReestimationOutcome::ImpreciseCandidate { .. }))
        .unwrap_or_else(|| panic!("never taken: {log:?}"));
    assert!(taken > 0, "{log:?}");
    let (mut best, mut best_t) = (f64::INFINITY, f64::NAN);
    for (t, r, explore) in &log[..taken] {
        let ReestimationOutcome::Imprecise { predicted_error_m } = *r else {
            panic!("{r:?} before the candidate was taken");
        };
        assert!(*explore, "exploration not asked for at {t} s");
        if predicted_error_m < 0.95 * best {
            (best, best_t) = (predicted_error_m, *t);
        }
        assert!(
            t - best_t < 1.0,
            "refused at {t} s, no gain since {best_t} s"
        );
    }
    let (t_taken, _, explore) = log[taken];
    assert!(t_taken - best_t >= 1.0 && !explore);
    println!(
        "refused {taken} imprecise candidates (best {:.3} mm), took one at {t_taken:.1} s",
        best * 1e3
    );
    assert_eq!(cal.state(), CalibrationState::Calibrated);
    assert_eq!(cal.imprecise_candidate_m(), None);

    let patient = CalibratorConfig {
        imprecise_patience_s: f64::INFINITY,
        ..strict
    };
    let (log, cal) = feed(&s.pairs, patient);
    assert!(
        log.iter()
            .all(|(_, r, _)| matches!(r, ReestimationOutcome::Imprecise { .. })),
        "{log:?}"
    );
    assert_eq!(cal.state(), CalibrationState::Collecting);
    assert!(cal.conditioning().well_conditioned && cal.needs_exploration());
    assert!(cal.imprecise_candidate_m().is_some_and(|e| e > 1e-6));

    let (log, cal) = feed(&s.pairs, CalibratorConfig::default());
    let limit = CalibratorConfig::default().max_predicted_error_m;
    for (_, r, _) in &log {
        if let ReestimationOutcome::Imprecise { predicted_error_m } = r {
            assert!(*predicted_error_m > limit);
        }
    }
    let e = cal.estimate().expect("calibrated under the default limit");
    assert!(e.predicted_error_m(&WorkspaceBox::TX90_FRONT) <= limit);
}

#[test]
fn transition_log_is_bounded_and_chronological() {
    let model = RobotModel::tx90();
    let config = CalibratorConfig {
        transition_log_capacity: 3,
        ..CalibratorConfig::default()
    };
    let mut cal = OnlineCalibrator::new(rig(), marker_nominal(), &model, config).expect("valid");
    let mut rng = StdRng::seed_from_u64(9);
    let s = scene(&mut rng, 1, 0.01, 0.0, &marker_nominal());
    for k in 0..4 {
        let t = f64::from(k);
        let obs = s.pairs[0]
            .observation()
            .with_capture_time(t)
            .expect("finite");
        let update = cal
            .observe_pose(s.pairs[0].base_T_flange(), &obs)
            .expect("valid");
        assert_eq!(update.state, CalibrationState::Collecting);
        assert_eq!(cal.state_since_s(), t);
        cal.reset(t + 0.5);
        assert_eq!(cal.state(), CalibrationState::Uncalibrated);
    }
    assert_eq!(cal.transitions_total(), 8);
    let logged: Vec<(f64, CalibrationState)> = cal.transitions().map(|t| (t.t_s, t.to)).collect();
    assert_eq!(
        logged,
        vec![
            (2.5, CalibrationState::Uncalibrated),
            (3.0, CalibrationState::Collecting),
            (3.5, CalibrationState::Uncalibrated),
        ]
    );
}
