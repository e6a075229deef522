//! Camera, stereo and triangulation tests, each against an independent truth: finite
//! differences, the forward model, Monte Carlo sampling or the analytic disparity formula.

use nalgebra::{Matrix2, Matrix3, Matrix3x4, Rotation3, SymmetricEigen, Vector2, Vector3, Vector4};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal};
use uvs_core::camera::{CameraError, Distortion, PinholeCamera};
use uvs_core::stereo::{Side, StereoError, StereoRig};
use uvs_core::triangulation::{TriangulatedPoint, TriangulationError, View, triangulate_linear};

const F_PX: f64 = 554.0;
const BASELINE_M: f64 = 0.2;

/// A typical webcam lens (barrel distortion), monotone over the whole 640×480 image.
const WEBCAM_DISTORTION: Distortion = Distortion {
    k1: -0.28,
    k2: 0.07,
    p1: 1e-3,
    p2: -5e-4,
    k3: -0.01,
};

fn camera() -> PinholeCamera {
    PinholeCamera::new(F_PX, F_PX, 320.0, 240.0, 640, 480).expect("valid intrinsics")
}

fn distorted_camera() -> PinholeCamera {
    camera()
        .with_distortion(WEBCAM_DISTORTION)
        .expect("finite coefficients")
}

/// Right camera shifted 0.2 m along +x of the left one, same orientation.
fn rectified_rig(cam: PinholeCamera) -> StereoRig {
    StereoRig::new(
        cam,
        cam,
        Matrix3::identity(),
        Vector3::new(-BASELINE_M, 0.0, 0.0),
    )
    .expect("valid rig")
}

/// `(R_LR, t_LR)` of a camera with centre `centre` (m, left frame) and orientation
/// `left_R_cam`: `X_cam = R_LR·X + t_LR`.
fn extrinsics(centre: Vector3<f64>, left_r_cam: Rotation3<f64>) -> (Matrix3<f64>, Vector3<f64>) {
    let r = left_r_cam.inverse().into_inner();
    (r, -r * centre)
}

/// Right camera 0.2 m along +x, toed in by 4° (towards the left camera) and rolled by 1°.
fn verged_rig(left: PinholeCamera, right: PinholeCamera) -> StereoRig {
    let (r, t) = extrinsics(
        Vector3::new(BASELINE_M, 0.0, 0.0),
        Rotation3::from_euler_angles(1f64.to_radians(), -4f64.to_radians(), 0.0),
    );
    StereoRig::new(left, right, r, t).expect("valid rig")
}

/// A random point 1–3 m in front of the left camera that both cameras of `rig` see.
fn random_visible_point(rng: &mut StdRng, rig: &StereoRig) -> Vector3<f64> {
    let k_inv = camera().k().try_inverse().expect("invertible K");
    loop {
        let px = Vector3::new(
            rng.random_range(20.0..620.0),
            rng.random_range(20.0..460.0),
            1.0,
        );
        let p_cam = k_inv * px * rng.random_range(1.0..3.0);
        if let Some(pixels) = rig.project(&p_cam) {
            if rig.left().contains(&pixels.left) && rig.right().contains(&pixels.right) {
                return p_cam;
            }
        }
    }
}

/// The ideal pixel of `p` (homogeneous division by `P`).
fn project_with(p: &Matrix3x4<f64>, point: &Vector3<f64>) -> Vector2<f64> {
    let h = p * Vector4::new(point.x, point.y, point.z, 1.0);
    Vector2::new(h.x / h.z, h.y / h.z)
}

fn projection_matrix(cam: &PinholeCamera, r: &Matrix3<f64>, t: &Vector3<f64>) -> Matrix3x4<f64> {
    let mut rt = Matrix3x4::zeros();
    rt.fixed_view_mut::<3, 3>(0, 0).copy_from(r);
    rt.fixed_view_mut::<3, 1>(0, 3).copy_from(t);
    cam.k() * rt
}

fn view(p: Matrix3x4<f64>, pixel: Vector2<f64>) -> View {
    View {
        p,
        pixel,
        cov: Matrix2::identity() * 0.09,
    }
}

#[test]
fn from_hfov_gives_the_published_focal_length() {
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("valid fov");
    assert!((cam.fx() - 554.256).abs() < 1e-3, "fx = {}", cam.fx());
    assert_eq!(cam.fx(), cam.fy());
    assert_eq!((cam.cx(), cam.cy()), (320.0, 240.0));
    assert_eq!((cam.width(), cam.height()), (640, 480));
    let k = cam.k();
    assert_eq!(
        (k[(0, 0)], k[(0, 2)], k[(1, 2)], k[(2, 2)]),
        (cam.fx(), 320.0, 240.0, 1.0)
    );
}

#[test]
fn projection_jacobian_matches_finite_differences() {
    let mut rng = StdRng::seed_from_u64(1);
    let h = 1e-5;
    for cam in [camera(), distorted_camera()] {
        for _ in 0..200 {
            let p = Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-0.8..0.8),
                rng.random_range(1.0..3.0),
            );
            let (px, jac) = cam.project_with_jacobian(&p).expect("in front");
            assert_eq!(Some(px), cam.project(&p));
            for j in 0..3 {
                let mut dp = Vector3::zeros();
                dp[j] = h;
                let plus = cam.project(&(p + dp)).expect("in front");
                let minus = cam.project(&(p - dp)).expect("in front");
                let fd = (plus - minus) / (2.0 * h);
                let err = (fd - jac.column(j)).amax();
                assert!(err <= 1e-6 * jac.amax(), "column {j} at {p}: error {err}");
            }
        }
    }
}

#[test]
fn stereo_projection_jacobian_matches_finite_differences() {
    let mut rng = StdRng::seed_from_u64(2);
    let h = 1e-5;
    let rig = verged_rig(distorted_camera(), distorted_camera());
    for _ in 0..100 {
        let p = random_visible_point(&mut rng, &rig);
        let (pixels, jac) = rig.project_with_jacobian(&p).expect("in front");
        assert_eq!(Some(pixels), rig.project(&p));
        for j in 0..3 {
            let mut dp = Vector3::zeros();
            dp[j] = h;
            let plus = rig.project(&(p + dp)).expect("in front");
            let minus = rig.project(&(p - dp)).expect("in front");
            let fd = Vector4::new(
                plus.left.x - minus.left.x,
                plus.left.y - minus.left.y,
                plus.right.x - minus.right.x,
                plus.right.y - minus.right.y,
            ) / (2.0 * h);
            let err = (fd - jac.column(j)).amax();
            assert!(err <= 1e-6 * jac.amax(), "column {j} at {p}: error {err}");
        }
    }
}

#[test]
fn projection_rejects_points_not_in_front() {
    let cam = distorted_camera();
    assert_eq!(cam.project(&Vector3::new(0.1, 0.0, 0.0)), None);
    assert_eq!(cam.project(&Vector3::new(0.1, 0.0, -1.0)), None);
    assert_eq!(cam.project(&Vector3::new(f64::NAN, 0.0, 1.0)), None);
    assert!(
        cam.project_with_jacobian(&Vector3::new(0.0, 0.0, -1.0))
            .is_none()
    );
    assert!(cam.contains(&Vector2::new(0.0, 479.9)));
    assert!(!cam.contains(&Vector2::new(640.0, 10.0)));
    assert!(!cam.contains(&Vector2::new(f64::NAN, 10.0)));
}

#[test]
fn undistortion_inverts_distortion_over_the_image() {
    let ideal = camera();
    let cam = distorted_camera();
    let k_inv = ideal.k().try_inverse().expect("invertible K");
    let mut worst_px: f64 = 0.0;
    let mut checked = 0;
    // A dense grid of ideal pixels beyond the image border; keep those whose distorted pixel
    // lands in the image.
    for i in 0..=60 {
        for j in 0..=50 {
            let ideal_px = Vector3::new(
                -60.0 + 12.0 * f64::from(i),
                -60.0 + 12.0 * f64::from(j),
                1.0,
            );
            let p_cam = k_inv * ideal_px * 2.0;
            let measured = cam.project(&p_cam).expect("in front");
            if !cam.contains(&measured) {
                continue;
            }
            let truth = ideal.project(&p_cam).expect("in front");
            let undistorted = cam.undistort_pixel(&measured).expect("converges");
            worst_px = worst_px.max((undistorted - truth).amax());
            checked += 1;
        }
    }
    assert!(checked > 2000, "only {checked} pixels checked");
    assert!(worst_px <= 1e-9, "worst undistortion error {worst_px:e} px");
    // Without distortion both functions are the identity.
    let px = Vector2::new(12.5, 400.25);
    assert_eq!(
        ideal.undistort_pixel_with_jacobian(&px),
        Ok((px, Matrix2::identity()))
    );
}

#[test]
fn undistortion_jacobian_matches_finite_differences() {
    let cam = distorted_camera();
    let mut rng = StdRng::seed_from_u64(3);
    let h = 1e-3;
    for _ in 0..200 {
        let px = Vector2::new(rng.random_range(0.0..640.0), rng.random_range(0.0..480.0));
        let (ideal, jac) = cam.undistort_pixel_with_jacobian(&px).expect("converges");
        assert_eq!(Ok(ideal), cam.undistort_pixel(&px));
        for j in 0..2 {
            let mut d = Vector2::zeros();
            d[j] = h;
            let plus = cam.undistort_pixel(&(px + d)).expect("converges");
            let minus = cam.undistort_pixel(&(px - d)).expect("converges");
            let fd = (plus - minus) / (2.0 * h);
            let err = (fd - jac.column(j)).amax();
            assert!(err <= 1e-6 * jac.amax(), "column {j} at {px}: error {err}");
        }
    }
}

#[test]
fn stereo_triangulation_is_exact_on_noise_free_points() {
    let mut rng = StdRng::seed_from_u64(4);
    let rigs = [
        rectified_rig(camera()),
        rectified_rig(distorted_camera()),
        verged_rig(camera(), camera()),
        verged_rig(
            distorted_camera(),
            camera()
                .with_distortion(Distortion {
                    k1: -0.2,
                    ..WEBCAM_DISTORTION
                })
                .expect("finite"),
        ),
    ];
    for rig in rigs {
        for _ in 0..200 {
            let p = random_visible_point(&mut rng, &rig);
            let pixels = rig.project(&p).expect("visible");
            let t = rig
                .triangulate(&pixels.left, &pixels.right, 0.3)
                .expect("triangulates");
            let err = (t.p - p).amax();
            assert!(err <= 1e-9, "error {err:e} m at {p}");
            assert!(
                t.algebraic_residual_rms <= 1e-9,
                "residual {}",
                t.algebraic_residual_rms
            );
        }
    }
}

#[test]
fn linear_triangulation_is_exact_with_three_and_four_views() {
    let mut rng = StdRng::seed_from_u64(5);
    let rig = verged_rig(camera(), camera());
    let (p_left, p_right) = rig.projection_matrices();
    // A third camera above and slightly behind, looking down by 5°; a fourth to the left.
    let (r3, t3) = extrinsics(
        Vector3::new(0.1, -0.25, -0.05),
        Rotation3::from_euler_angles(-5f64.to_radians(), 0.0, 0.0),
    );
    let (r4, t4) = extrinsics(
        Vector3::new(-0.3, 0.05, 0.1),
        Rotation3::from_euler_angles(0.0, 6f64.to_radians(), 2f64.to_radians()),
    );
    let p3 = projection_matrix(&camera(), &r3, &t3);
    let p4 = projection_matrix(&camera(), &r4, &t4);
    for _ in 0..200 {
        let p = random_visible_point(&mut rng, &rig);
        let views = [p_left, p_right, p3, p4].map(|pm| view(pm, project_with(&pm, &p)));
        for n in [2, 3, 4] {
            let t = triangulate_linear(&views[..n]).expect("triangulates");
            let err = (t.p - p).amax();
            assert!(err <= 1e-9, "{n} views: error {err:e} m at {p}");
        }
    }
}

/// Sample mean and covariance of `n` triangulations of `p` from pixels with noise `sigma_px`.
fn monte_carlo(
    rig: &StereoRig,
    p: &Vector3<f64>,
    sigma_px: f64,
    n: usize,
    seed: u64,
) -> Matrix3<f64> {
    let mut rng = StdRng::seed_from_u64(seed);
    let noise = Normal::new(0.0, sigma_px).expect("valid sigma");
    let pixels = rig.project(p).expect("visible");
    let mut sum = Vector3::zeros();
    let mut sum_sq = Matrix3::zeros();
    for _ in 0..n {
        let mut sample = || Vector2::new(noise.sample(&mut rng), noise.sample(&mut rng));
        let left = pixels.left + sample();
        let right = pixels.right + sample();
        let d = rig
            .triangulate(&left, &right, sigma_px)
            .expect("triangulates")
            .p
            - p;
        sum += d;
        sum_sq += d * d.transpose();
    }
    let count = n as f64;
    let mean = sum / count;
    (sum_sq - mean * mean.transpose() * count) / (count - 1.0)
}

fn largest_principal_std(cov: &Matrix3<f64>) -> f64 {
    SymmetricEigen::new(*cov).eigenvalues.max().sqrt()
}

#[test]
fn propagated_covariance_matches_monte_carlo() {
    const SIGMA_PX: f64 = 0.3;
    const SAMPLES: usize = 20_000;
    let cases = [
        (
            "rectified",
            rectified_rig(camera()),
            Vector3::new(0.0, 0.0, 1.5),
        ),
        (
            "rectified",
            rectified_rig(camera()),
            Vector3::new(0.35, -0.25, 2.0),
        ),
        (
            "verged+distortion",
            verged_rig(distorted_camera(), distorted_camera()),
            Vector3::new(0.0, 0.0, 1.5),
        ),
        (
            "verged+distortion",
            verged_rig(distorted_camera(), distorted_camera()),
            Vector3::new(-0.4, 0.3, 2.0),
        ),
        (
            "rectified+distortion",
            rectified_rig(distorted_camera()),
            Vector3::new(0.5, 0.35, 1.5),
        ),
    ];
    for (seed, (name, rig, p)) in cases.into_iter().enumerate() {
        let pixels = rig.project(&p).expect("visible");
        assert!(rig.left().contains(&pixels.left) && rig.right().contains(&pixels.right));
        let TriangulatedPoint { cov, .. } = rig
            .triangulate(&pixels.left, &pixels.right, SIGMA_PX)
            .expect("triangulates");
        let sample = monte_carlo(&rig, &p, SIGMA_PX, SAMPLES, 100 + seed as u64);
        let propagated_std = cov.diagonal().map(f64::sqrt);
        let sample_std = sample.diagonal().map(f64::sqrt);
        let (propagated_max, sample_max) =
            (largest_principal_std(&cov), largest_principal_std(&sample));
        println!(
            "{name} at {:?} m: propagated std (x, y, z) = ({:.3}, {:.3}, {:.3}) mm, \
             sample = ({:.3}, {:.3}, {:.3}) mm; largest principal std {:.3} vs {:.3} mm",
            p.as_slice(),
            1e3 * propagated_std.x,
            1e3 * propagated_std.y,
            1e3 * propagated_std.z,
            1e3 * sample_std.x,
            1e3 * sample_std.y,
            1e3 * sample_std.z,
            1e3 * propagated_max,
            1e3 * sample_max,
        );
        for i in 0..3 {
            let ratio = sample_std[i] / propagated_std[i];
            assert!(
                (ratio - 1.0).abs() < 0.1,
                "{name} at {p}: axis {i} sample/propagated = {ratio}"
            );
        }
        let ratio = sample_max / propagated_max;
        assert!(
            (ratio - 1.0).abs() < 0.1,
            "{name} at {p}: principal sample/propagated = {ratio}"
        );
    }
}

#[test]
fn depth_noise_matches_the_disparity_formula() {
    const SIGMA_PX: f64 = 0.3;
    let rig = rectified_rig(camera());
    for z_m in [1.0, 1.5, 2.0, 3.0] {
        let p = Vector3::new(0.0, 0.0, z_m);
        let pixels = rig.project(&p).expect("visible");
        let t = rig
            .triangulate(&pixels.left, &pixels.right, SIGMA_PX)
            .expect("triangulates");
        // σZ ≈ Z²·σd / (f·b), σd = √2·σ for independent noise in both images.
        let analytic = z_m * z_m * std::f64::consts::SQRT_2 * SIGMA_PX / (F_PX * BASELINE_M);
        let propagated = t.cov[(2, 2)].sqrt();
        println!(
            "Z = {z_m} m: σZ propagated {:.3} mm, analytic {:.3} mm",
            1e3 * propagated,
            1e3 * analytic
        );
        assert!(
            (propagated / analytic - 1.0).abs() < 0.1,
            "Z = {z_m}: {propagated} vs {analytic}"
        );
    }
}

#[test]
fn too_few_views_are_rejected() {
    let rig = rectified_rig(camera());
    let (p_left, _) = rig.projection_matrices();
    let one = [view(p_left, Vector2::new(320.0, 240.0))];
    assert_eq!(
        triangulate_linear(&one),
        Err(TriangulationError::TooFewViews { count: 1 })
    );
    assert_eq!(
        triangulate_linear(&[]),
        Err(TriangulationError::TooFewViews { count: 0 })
    );
}

#[test]
fn nan_pixels_are_rejected() {
    let rig = rectified_rig(distorted_camera());
    let good = Vector2::new(320.0, 240.0);
    let bad = Vector2::new(f64::NAN, 240.0);
    assert!(matches!(
        rig.triangulate(&bad, &good, 0.3),
        Err(StereoError::Undistortion {
            side: Side::Left,
            source: CameraError::NonFinitePixel { .. }
        })
    ));
    assert!(matches!(
        rig.triangulate(&good, &bad, 0.3),
        Err(StereoError::Undistortion {
            side: Side::Right,
            source: CameraError::NonFinitePixel { .. }
        })
    ));
    let (p_left, p_right) = rig.projection_matrices();
    let views = [view(p_left, good), view(p_right, bad)];
    assert!(matches!(
        triangulate_linear(&views),
        Err(TriangulationError::NonFinitePixel { view: 1, .. })
    ));
    let mut p_nan = p_left;
    p_nan[(1, 3)] = f64::INFINITY;
    let views = [view(p_nan, good), view(p_right, good)];
    assert_eq!(
        triangulate_linear(&views),
        Err(TriangulationError::NonFiniteProjection { view: 0 })
    );
}

#[test]
fn bad_pixel_noise_is_rejected() {
    let rig = rectified_rig(camera());
    let px = Vector2::new(330.0, 240.0);
    for sigma_px in [0.0, -0.3, f64::NAN, f64::INFINITY] {
        assert!(matches!(
            rig.triangulate(&px, &px, sigma_px),
            Err(StereoError::InvalidPixelSigma { .. })
        ));
    }
    let not_pd = Matrix2::new(0.09, 0.2, 0.2, 0.09);
    let good = Matrix2::identity() * 0.09;
    assert!(matches!(
        rig.triangulate_with_covariances(&px, &good, &Vector2::new(300.0, 240.0), &not_pd),
        Err(StereoError::Triangulation(
            TriangulationError::InvalidCovariance { view: 1, .. }
        ))
    ));
}

#[test]
fn points_behind_the_cameras_are_rejected() {
    let rig = verged_rig(camera(), camera());
    let (p_left, p_right) = rig.projection_matrices();
    let behind = Vector3::new(0.1, 0.05, -2.0);
    let (left, right) = (
        project_with(&p_left, &behind),
        project_with(&p_right, &behind),
    );
    let views = [view(p_left, left), view(p_right, right)];
    match triangulate_linear(&views) {
        Err(TriangulationError::BehindCamera { view: 0, w }) => {
            assert!((w + 2.0).abs() < 1e-9, "w = {w}")
        }
        other => panic!("expected BehindCamera for view 0, got {other:?}"),
    }
    assert!(matches!(
        rig.triangulate(&left, &right, 0.3),
        Err(StereoError::Triangulation(
            TriangulationError::BehindCamera { view: 0, .. }
        ))
    ));
}

#[test]
fn parallel_rays_are_rejected() {
    // Zero disparity in a rectified rig: both rays point the same way (a point at infinity).
    let rig = rectified_rig(camera());
    let px = Vector2::new(350.0, 200.0);
    assert!(matches!(
        rig.triangulate(&px, &px, 0.3),
        Err(StereoError::Triangulation(TriangulationError::IllConditioned { condition })) if condition > 1e10
    ));
}

#[test]
fn coincident_camera_centres_are_rejected() {
    // Two cameras at the same centre, rotated by 10°: their rays to a point coincide.
    let cam = camera();
    let p = Vector3::new(0.1, -0.05, 2.0);
    let (r, t) = extrinsics(
        Vector3::zeros(),
        Rotation3::from_euler_angles(0.0, 10f64.to_radians(), 0.0),
    );
    let p_a = projection_matrix(&cam, &Matrix3::identity(), &Vector3::zeros());
    let p_b = projection_matrix(&cam, &r, &t);
    let views = [
        view(p_a, project_with(&p_a, &p)),
        view(p_b, project_with(&p_b, &p)),
    ];
    assert!(matches!(
        triangulate_linear(&views),
        Err(TriangulationError::IllConditioned { .. })
    ));
}

#[test]
fn bad_extrinsics_are_rejected() {
    let cam = camera();
    let t = Vector3::new(-0.2, 0.0, 0.0);
    let scaled = Matrix3::identity() * 1.01;
    assert!(matches!(
        StereoRig::new(cam, cam, scaled, t),
        Err(StereoError::NotARotation { .. })
    ));
    let reflection = Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, -1.0));
    match StereoRig::new(cam, cam, reflection, t) {
        Err(StereoError::NotARotation { det, .. }) => assert_eq!(det, -1.0),
        other => panic!("expected NotARotation, got {other:?}"),
    }
    let mut nan = Matrix3::identity();
    nan[(0, 1)] = f64::NAN;
    assert!(matches!(
        StereoRig::new(cam, cam, nan, t),
        Err(StereoError::NonFiniteExtrinsics { .. })
    ));
    assert!(matches!(
        StereoRig::new(cam, cam, Matrix3::identity(), Vector3::zeros()),
        Err(StereoError::ZeroBaseline { .. })
    ));
    // Within tolerance: accepted, re-orthonormalised, baseline kept.
    let nearly = Rotation3::from_euler_angles(0.0, 0.1, 0.0).into_inner() * (1.0 + 1e-8);
    let rig = StereoRig::new(cam, cam, nearly, t).expect("within tolerance");
    assert!((rig.baseline_m() - 0.2).abs() < 1e-15);
}

#[test]
fn bad_intrinsics_are_rejected() {
    assert!(matches!(
        PinholeCamera::new(0.0, 554.0, 320.0, 240.0, 640, 480),
        Err(CameraError::InvalidFocalLength { .. })
    ));
    assert!(matches!(
        PinholeCamera::new(554.0, f64::NAN, 320.0, 240.0, 640, 480),
        Err(CameraError::InvalidFocalLength { .. })
    ));
    assert!(matches!(
        PinholeCamera::new(554.0, 554.0, f64::INFINITY, 240.0, 640, 480),
        Err(CameraError::InvalidPrincipalPoint { .. })
    ));
    assert_eq!(
        PinholeCamera::new(554.0, 554.0, 320.0, 240.0, 0, 480),
        Err(CameraError::InvalidImageSize {
            width: 0,
            height: 480
        })
    );
    for hfov_rad in [0.0, std::f64::consts::PI, f64::NAN] {
        assert!(matches!(
            PinholeCamera::from_hfov(640, 480, hfov_rad),
            Err(CameraError::InvalidFieldOfView { .. })
        ));
    }
    let bad = Distortion {
        k2: f64::NAN,
        ..WEBCAM_DISTORTION
    };
    assert!(matches!(
        camera().with_distortion(bad),
        Err(CameraError::InvalidDistortion { name: "k2", .. })
    ));
}

#[test]
fn undistortion_beyond_the_fold_of_the_model_fails() {
    // x_d = x(1 − 0.5 r²) never exceeds 0.544: a measured pixel at x_d = 1 has no preimage.
    let cam = camera()
        .with_distortion(Distortion {
            k1: -0.5,
            ..Distortion::default()
        })
        .expect("finite");
    let px = Vector2::new(320.0 + F_PX, 240.0);
    assert!(matches!(
        cam.undistort_pixel(&px),
        Err(CameraError::UndistortionNotConverged { .. })
    ));
}
