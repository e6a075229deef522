//! `uvs-cli demo`: the core end to end on a synthetic cell. The TX90 moves its flange marker
//! through a set of positions, a stereo rig whose pose nobody told it observes the marker, and
//! the camera-to-base transform is recovered by triangulation and SVD registration, then refined
//! by maximum likelihood in pixels; then the arm follows a target moving on a circle, seen by the
//! same rig and filtered by the target EKF, through IK.

use anyhow::{Context, Result, bail};
use nalgebra::{Isometry3, Matrix3, Point3, Translation3, UnitQuaternion, Vector3};
use std::time::Instant;
use uvs_core::calibration::{Method, SolverConfig, calibrate_extrinsics};
use uvs_core::camera::PinholeCamera;
use uvs_core::ekf::{TargetEkf, TargetEkfConfig, TargetMeasurement};
use uvs_core::ik::{IkSettings, IkSolver, IkStatus};
use uvs_core::kinematics::Kinematics;
use uvs_core::registration::rigid_transform;
use uvs_core::robot::RobotModel;
use uvs_core::stereo::StereoRig;
use uvs_sim::sensor::StereoSensor;

/// Most calibration positions `--pairs` may ask for.
pub const MAX_PAIRS: usize = 10_000;
/// Longest tracking phase `--duration` may ask for (s).
pub const MAX_DURATION_S: f64 = 3600.0;

/// `uvs-cli demo` flags.
#[derive(clap::Args)]
pub struct DemoArgs {
    /// Seed of the pixel noise.
    #[arg(long, default_value_t = 0)]
    pub seed: u64,
    /// Number of calibration positions of the flange marker, 3 to 10000.
    #[arg(long, default_value_t = 30)]
    pub pairs: usize,
    /// Pixel noise standard deviation (px).
    #[arg(long, default_value_t = 0.3)]
    pub noise_px: f64,
    /// Duration of the tracking phase (s), up to 3600.
    #[arg(long, default_value_t = 10.0)]
    pub duration: f64,
}

fn percentile(values: &mut [f64], p: f64) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    values[((values.len() - 1) as f64 * p).round() as usize]
}

/// Run the demo and print its report.
///
/// # Errors
/// A flag out of range (named), or a failure of the core on the synthetic cell.
pub fn demo(args: &DemoArgs) -> Result<()> {
    if !(3..=MAX_PAIRS).contains(&args.pairs) {
        bail!("--pairs must be 3 to {MAX_PAIRS} (got {})", args.pairs);
    }
    if !(args.noise_px.is_finite() && args.noise_px >= 0.0) {
        bail!(
            "--noise-px must be a finite number >= 0 (got {})",
            args.noise_px
        );
    }
    if !(args.duration.is_finite() && args.duration > 0.0 && args.duration <= MAX_DURATION_S) {
        bail!(
            "--duration must be a positive number of seconds up to {MAX_DURATION_S} (got {})",
            args.duration
        );
    }
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut ik = IkSolver::new(&model, IkSettings::default())?;

    // The cell: two 640×480 webcams (60° HFOV, f = 554 px) 0.2 m apart on a tripod 1.8 m in
    // front of the robot, looking back at it. Only the simulator knows where the tripod is.
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians())?;
    let rig = StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0))?;
    let look = Vector3::new(-1.0, 0.05, -0.25).normalize();
    let base_T_cam_true = Isometry3::from_parts(
        Translation3::new(2.0, -0.1, 1.1),
        UnitQuaternion::face_towards(&look, &Vector3::z()),
    );
    let mut sensor =
        StereoSensor::new(rig, base_T_cam_true, args.noise_px, args.seed).context("pixel noise")?;
    let sigma = args.noise_px.max(1e-3);

    // Phase 1: collect (marker in camera, marker in base) pairs over a 0.4 m cube.
    let flange_down = UnitQuaternion::from_euler_angles(std::f64::consts::PI, 0.0, 0.0);
    let marker_flange = Vector3::new(0.0, 0.0, 0.05);
    let centre = Vector3::new(0.65, 0.0, 0.75);
    let mut q = vec![0.0, 0.3, 1.6, 0.0, 1.2, 0.0];
    let (mut p_cam, mut p_base) = (Vec::new(), Vec::new());
    let (mut x_left, mut x_right) = (Vec::new(), Vec::new());
    let side = (args.pairs as f64).cbrt().ceil() as usize;
    let mut q_next = q.clone();
    'grid: for i in 0..side {
        for j in 0..side {
            for k in 0..side {
                if p_cam.len() == args.pairs {
                    break 'grid;
                }
                let f = |n: usize| {
                    if side > 1 {
                        n as f64 / (side - 1) as f64 - 0.5
                    } else {
                        0.0
                    }
                };
                let target = Isometry3::from_parts(
                    Translation3::from(centre + 0.4 * Vector3::new(f(i), f(j), f(k))),
                    flange_down,
                );
                let report = ik.solve(&model, &target, &q, &mut q_next)?;
                if report.status != IkStatus::Converged {
                    continue;
                }
                q.clone_from(&q_next);
                kin.forward(&model, &q)?;
                let marker_base = (kin.tip_pose() * Point3::from(marker_flange)).coords;
                if let Some(obs) = sensor.observe(&marker_base) {
                    let tri = rig.triangulate(&obs.left, &obs.right, sigma)?;
                    p_cam.push(tri.p);
                    p_base.push(marker_base);
                    x_left.push(obs.left);
                    x_right.push(obs.right);
                }
            }
        }
    }
    let fit = rigid_transform(&p_cam, &p_base).context("registration of the calibration pairs")?;
    let solver = SolverConfig {
        pixel_sigma_px: sigma,
        ..SolverConfig::default()
    };
    let ml = calibrate_extrinsics(
        &rig,
        &p_base,
        &x_left,
        &x_right,
        Method::MaximumLikelihood,
        &solver,
    )?;
    let ml_estimate = ml
        .estimate
        .context("maximum-likelihood calibration found no estimate")?;
    // Errors of an estimate: rotation (deg), translation (mm) and the RMS mapping error over a
    // grid of points filling the working volume (mm).
    let errors = |estimate: &Isometry3<f64>| {
        let mut sq = 0.0;
        let mut count = 0;
        for x in [0.3, 0.5, 0.7, 0.9] {
            for y in [-0.4, -0.2, 0.0, 0.2, 0.4] {
                for z in [0.3, 0.6, 0.9, 1.2] {
                    let p = Point3::new(x, y, z);
                    let via_estimate = estimate * (base_T_cam_true.inverse() * p);
                    sq += (via_estimate - p).norm_squared();
                    count += 1;
                }
            }
        }
        (
            estimate
                .rotation
                .angle_to(&base_T_cam_true.rotation)
                .to_degrees(),
            (estimate.translation.vector - base_T_cam_true.translation.vector).norm() * 1e3,
            (sq / count as f64).sqrt() * 1e3,
        )
    };
    let svd_errors = errors(&fit.b_T_a);
    let ml_errors = errors(&ml_estimate.base_T_cam);
    let base_T_cam = ml_estimate.base_T_cam;

    // Phase 2: track a target on a 0.15 m circle at 0.25 m/s, seen at 30 Hz.
    let (radius, speed, frame_dt) = (0.15, 0.25, 1.0 / 30.0);
    let omega = speed / radius;
    let circle_centre = Vector3::new(0.7, 0.0, 0.7);
    let frames = (args.duration / frame_dt).round() as usize;
    let (mut errors_mm, mut solve_us, mut iterations) = (Vec::new(), Vec::new(), Vec::new());
    let (mut raw_mm, mut filtered_mm) = (Vec::new(), Vec::new());
    let mut ekf = TargetEkf::new(
        rig,
        TargetEkfConfig {
            pixel_sigma_px: sigma,
            ..TargetEkfConfig::default()
        },
    )?;
    let mut lost = 0;
    for n in 0..frames {
        let t = n as f64 * frame_dt;
        let target_true =
            circle_centre + radius * Vector3::new(0.0, (omega * t).cos(), (omega * t).sin());
        ekf.predict_to(t)?;
        let Some(obs) = sensor.observe(&target_true) else {
            lost += 1;
            continue;
        };
        let tri = rig.triangulate(&obs.left, &obs.right, sigma)?;
        raw_mm.push(((base_T_cam * Point3::from(tri.p)).coords - target_true).norm() * 1e3);
        ekf.update(&TargetMeasurement {
            t_capture_s: t,
            left: Some(obs.left),
            right: Some(obs.right),
        });
        let Some(estimate) = ekf.estimate() else {
            continue;
        };
        let target_base = (base_T_cam * Point3::from(estimate.p_cam)).coords;
        filtered_mm.push((target_base - target_true).norm() * 1e3);
        let goal = Isometry3::from_parts(Translation3::from(target_base), flange_down);
        let start = Instant::now();
        let report = ik.solve(&model, &goal, &q, &mut q_next)?;
        solve_us.push(start.elapsed().as_secs_f64() * 1e6);
        iterations.push(report.iterations as f64);
        q.clone_from(&q_next);
        kin.forward(&model, &q)?;
        errors_mm.push((kin.tip_pose().translation.vector - target_true).norm() * 1e3);
    }
    let rms_mm =
        (errors_mm.iter().map(|e| e * e).sum::<f64>() / errors_mm.len().max(1) as f64).sqrt();

    out!(
        "uvs demo — TX90, stereo rig 640x480 f=554 px b=0.2 m, noise {} px, seed {}",
        args.noise_px,
        args.seed
    );
    out!();
    out!("calibration from the arm's own motion (eqs. 1-12, then maximum likelihood in pixels)");
    out!("  pairs used                  {:>10}", p_cam.len());
    out!(
        "  spread of the pairs (m)     {:>10.3} {:.3} {:.3}",
        fit.singular_values_a.x,
        fit.singular_values_a.y,
        fit.singular_values_a.z
    );
    out!("                                     SVD         ML");
    out!(
        "  rotation error (deg)        {:>10.3} {:>10.3}",
        svd_errors.0,
        ml_errors.0
    );
    out!(
        "  translation error (mm)      {:>10.2} {:>10.2}",
        svd_errors.1,
        ml_errors.1
    );
    out!(
        "  workspace RMS error (mm)    {:>10.2} {:>10.2}",
        svd_errors.2,
        ml_errors.2
    );
    out!(
        "  ML 1-sigma, largest axis (deg / mm)    {:.3} / {:.2}",
        ml_estimate.rotation_std_deg.max(),
        ml_estimate.translation_std_mm.max()
    );
    out!();
    out!("tracking a target on a {radius} m circle at {speed} m/s, {frames} camera frames");
    out!("  frames without the target   {lost:>10}");
    let rms = |v: &[f64]| (v.iter().map(|e| e * e).sum::<f64>() / v.len().max(1) as f64).sqrt();
    out!(
        "  target error rms (mm): raw triangulation {:.2}, EKF {:.2}",
        rms(&raw_mm),
        rms(&filtered_mm)
    );
    out!("  flange-target error rms (mm){rms_mm:>10.2}");
    out!(
        "  flange-target error p95 (mm){:>10.2}",
        percentile(&mut errors_mm, 0.95)
    );
    out!(
        "  IK iterations p50 / max     {:>10} / {}",
        percentile(&mut iterations, 0.5),
        percentile(&mut iterations, 1.0)
    );
    out!(
        "  IK solve time p50 / p99 (us){:>10.1} / {:.1}",
        percentile(&mut solve_us, 0.5),
        percentile(&mut solve_us, 0.99)
    );
    Ok(())
}
