//! Rigid registration (eqs. 9–12) against independent truths: generated ground-truth transforms,
//! nalgebra's own SVD for the paper's printed formula and the unguarded Kabsch answer, brute-force
//! perturbation for optimality, data-set repetition for weights, and first-order error theory for
//! noise.

use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};
use rand::rngs::StdRng;
use rand::{Rng, SeedableRng};
use rand_distr::{Distribution, Normal, StandardNormal};
use uvs_core::registration::{
    RegistrationError, RegistrationSettings, RigidFit, rigid_transform, rigid_transform_weighted,
    rigid_transform_with,
};

// ---------------------------------------------------------------- helpers

/// Uniform on SO(3): a normalised 4-D Gaussian is uniform on S³, and S³ → SO(3) preserves Haar
/// measure.
fn random_rotation(rng: &mut StdRng) -> Rotation3<f64> {
    let q = nalgebra::Quaternion::new(
        rng.sample(StandardNormal),
        rng.sample(StandardNormal),
        rng.sample(StandardNormal),
        rng.sample(StandardNormal),
    );
    UnitQuaternion::from_quaternion(q).to_rotation_matrix()
}

fn random_vector(rng: &mut StdRng, half_width: f64) -> Vector3<f64> {
    Vector3::from_fn(|_, _| rng.random_range(-half_width..half_width))
}

fn apply(r: &Rotation3<f64>, t: &Vector3<f64>, a: &[Vector3<f64>]) -> Vec<Vector3<f64>> {
    a.iter().map(|p| r * p + t).collect()
}

/// Rotation angle between two rotations, rad, from ‖R₁ − R₂‖_F = 2√2·sin(θ/2) (accurate near 0,
/// unlike acos of the trace).
fn angle_between(r1: &Rotation3<f64>, r2: &Rotation3<f64>) -> f64 {
    let chord = (r1.matrix() - r2.matrix()).norm() / (2.0 * 2f64.sqrt());
    2.0 * chord.min(1.0).asin()
}

fn fit_ok(result: Result<RigidFit, RegistrationError>) -> RigidFit {
    match result {
        Ok(fit) => fit,
        Err(e) => panic!("registration failed: {e}"),
    }
}

/// Centred cross-covariance M = Σ (a_i − ā)(b_i − b̄)ᵀ (eq. 10), computed independently here.
fn cross_covariance(a: &[Vector3<f64>], b: &[Vector3<f64>]) -> Matrix3<f64> {
    let n = a.len() as f64;
    let am: Vector3<f64> = a.iter().sum::<Vector3<f64>>() / n;
    let bm: Vector3<f64> = b.iter().sum::<Vector3<f64>>() / n;
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - am) * (q - bm).transpose())
        .sum()
}

/// The paper's eq. (11) as printed: R = U diag(1, 1, det(UVᵀ)) Vᵀ, with nalgebra's SVD.
fn printed_eq11(m: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = m.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        panic!("nalgebra SVD returned no vectors");
    };
    let d = (u * v_t).determinant().signum();
    u * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * v_t
}

/// Unguarded Kabsch, R = V Uᵀ (no reflection guard), with nalgebra's SVD.
fn unguarded_kabsch(m: &Matrix3<f64>) -> Matrix3<f64> {
    let svd = m.svd(true, true);
    let (Some(u), Some(v_t)) = (svd.u, svd.v_t) else {
        panic!("nalgebra SVD returned no vectors");
    };
    v_t.transpose() * u.transpose()
}

/// Weighted sum of squared residuals of (R, t = b̄ − R ā): the objective the fit minimises.
fn weighted_sse(r: &Matrix3<f64>, a: &[Vector3<f64>], b: &[Vector3<f64>], w: &[f64]) -> f64 {
    let ws: f64 = w.iter().sum();
    let am: Vector3<f64> = a.iter().zip(w).map(|(p, &wi)| p * wi).sum::<Vector3<f64>>() / ws;
    let bm: Vector3<f64> = b.iter().zip(w).map(|(p, &wi)| p * wi).sum::<Vector3<f64>>() / ws;
    a.iter()
        .zip(b)
        .zip(w)
        .map(|((p, q), &wi)| wi * ((q - bm) - r * (p - am)).norm_squared())
        .sum()
}

fn assert_same_fit(f1: &RigidFit, f2: &RigidFit, tol: f64) {
    let da = angle_between(&f1.rotation(), &f2.rotation());
    let dt = (f1.translation() - f2.translation()).norm();
    assert!(da < tol && dt < tol, "fits differ: {da:e} rad, {dt:e} m");
    assert!(
        (f1.rms_residual - f2.rms_residual).abs() < tol,
        "rms {} vs {}",
        f1.rms_residual,
        f2.rms_residual
    );
    assert!((f1.singular_values_a - f2.singular_values_a).norm() < tol);
    assert!((f1.singular_values_b - f2.singular_values_b).norm() < tol);
}

// ---------------------------------------------------------------- convention

/// A 90° turn about z maps x onto y: the fit must return that turn, not its inverse.
#[test]
fn fit_maps_a_onto_b_not_b_onto_a() {
    let a = [Vector3::zeros(), Vector3::x(), Vector3::y(), Vector3::z()];
    let r = Rotation3::from_axis_angle(&Vector3::z_axis(), std::f64::consts::FRAC_PI_2);
    let t = Vector3::new(0.1, -0.2, 0.3);
    let b = apply(&r, &t, &a);
    let fit = fit_ok(rigid_transform(&a, &b));
    assert!(
        (fit.b_T_a * nalgebra::Point3::new(1.0, 0.0, 0.0)
            - nalgebra::Point3::from(t + Vector3::y()))
        .norm()
            < 1e-12
    );
    assert!(angle_between(&fit.rotation(), &r) < 1e-12);
    // The paper's printed (11) yields the inverse turn on the same data.
    let printed = printed_eq11(&cross_covariance(&a, &b));
    assert!((printed - r.matrix().transpose()).norm() < 1e-9);
}

/// 1,000 random (R, t) and point sets of 3..100 points, no noise.
#[test]
fn noise_free_fit_is_exact_and_printed_eq11_is_the_inverse() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0001);
    let mut worst_r = 0.0_f64;
    let mut worst_t = 0.0_f64;
    let mut worst_printed = 0.0_f64;
    for _ in 0..1000 {
        let n = rng.random_range(3..=100);
        let centre = random_vector(&mut rng, 1.0);
        let a: Vec<_> = (0..n)
            .map(|_| centre + random_vector(&mut rng, 0.5))
            .collect();
        let r = random_rotation(&mut rng);
        let t = random_vector(&mut rng, 2.0);
        let b = apply(&r, &t, &a);
        let fit = fit_ok(rigid_transform(&a, &b));

        let r_fit = fit.rotation();
        worst_r = worst_r.max((r_fit.matrix() - r.matrix()).norm());
        worst_t = worst_t.max((fit.translation() - t).norm());
        // A maps onto B.
        for (p, q) in a.iter().zip(&b) {
            assert!(
                (fit.b_T_a * nalgebra::Point3::from(*p) - nalgebra::Point3::from(*q)).norm() < 1e-9
            );
        }
        assert!(fit.rms_residual < 1e-9);
        // Proper and orthonormal.
        let m = r_fit.matrix();
        assert!((m.transpose() * m - Matrix3::identity()).norm() < 1e-14);
        assert!((m.determinant() - 1.0).abs() < 1e-14);
        // The printed eq. (11) gives Rᵀ, the rotation mapping B onto A.
        let printed = printed_eq11(&cross_covariance(&a, &b));
        worst_printed = worst_printed.max((printed - r.matrix().transpose()).norm());
    }
    println!(
        "noise-free: worst |R̂ − R|_F {worst_r:.2e}, |t̂ − t| {worst_t:.2e} m, printed (11) vs Rᵀ {worst_printed:.2e}"
    );
    assert!(worst_r < 1e-9, "worst rotation error {worst_r:e}");
    assert!(worst_t < 1e-9, "worst translation error {worst_t:e} m");
    // nalgebra's 3×3 SVD squares the conditioning (eigen-decomposition of MᵀM), hence the looser bound.
    assert!(
        worst_printed < 1e-6,
        "printed eq. (11) vs Rᵀ: {worst_printed:e}"
    );
}

#[test]
fn coplanar_points_recover_rotation_exactly() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0002);
    for _ in 0..200 {
        let n = rng.random_range(3..=40);
        let plane = random_rotation(&mut rng);
        let origin = random_vector(&mut rng, 1.0);
        let a: Vec<_> = (0..n)
            .map(|_| {
                origin
                    + plane
                        * Vector3::new(
                            rng.random_range(-0.3..0.3),
                            rng.random_range(-0.2..0.2),
                            0.0,
                        )
            })
            .collect();
        let r = random_rotation(&mut rng);
        let t = random_vector(&mut rng, 1.0);
        let b = apply(&r, &t, &a);
        let fit = fit_ok(rigid_transform(&a, &b));
        let s = fit.singular_values_a;
        assert!(s.z < 1e-12 * s.x, "set is planar: spreads {s:?}");
        assert!(angle_between(&fit.rotation(), &r) < 1e-9);
        assert!((fit.translation() - t).norm() < 1e-9);
    }
}

// ---------------------------------------------------------------- reflection guard

/// B = R·H·A + t with H a mirror across a random plane and A not planar: the best *rotation* is
/// not the mirror. The fit must be proper (det +1) and at least locally optimal, while the
/// unguarded Kabsch answer V Uᵀ is the mirror (det −1, zero error).
#[test]
fn mirrored_data_gives_proper_rotation_at_local_optimum() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0003);
    for _ in 0..20 {
        let a: Vec<_> = (0..30)
            .map(|_| {
                Vector3::new(
                    rng.random_range(-0.3..0.3),
                    rng.random_range(-0.2..0.2),
                    rng.random_range(-0.1..0.1),
                )
            })
            .collect();
        let normal = random_rotation(&mut rng) * Vector3::z();
        let mirror = Matrix3::identity() - 2.0 * normal * normal.transpose();
        let r = random_rotation(&mut rng);
        let t = random_vector(&mut rng, 1.0);
        let b: Vec<_> = a.iter().map(|p| r.matrix() * mirror * p + t).collect();
        let w = vec![1.0; a.len()];

        let fit = fit_ok(rigid_transform(&a, &b));
        let r_fit = *fit.rotation().matrix();
        assert!((r_fit.determinant() - 1.0).abs() < 1e-12);

        let kabsch = unguarded_kabsch(&cross_covariance(&a, &b));
        assert!(
            (kabsch.determinant() + 1.0).abs() < 1e-9,
            "unguarded answer is a reflection"
        );
        assert!((kabsch - r.matrix() * mirror).norm() < 1e-6);
        assert!(weighted_sse(&kabsch, &a, &b, &w) < 1e-12);

        let e0 = weighted_sse(&r_fit, &a, &b, &w);
        assert!(e0 > 1e-4, "a proper rotation cannot fit mirrored data");
        // rms_residual is the same objective.
        assert!((fit.rms_residual - (e0 / a.len() as f64).sqrt()).abs() < 1e-12);
        for _ in 0..200 {
            let axis = random_vector(&mut rng, 1.0).normalize();
            let angle = 10f64.powf(rng.random_range(-4.0..-0.5));
            let perturbed = Rotation3::new(axis * angle).matrix() * r_fit;
            let e = weighted_sse(&perturbed, &a, &b, &w);
            assert!(
                e >= e0 * (1.0 - 1e-12),
                "perturbation by {angle:e} rad lowers the error: {e} < {e0}"
            );
        }
    }
}

/// Analytic case: with A's principal axes q₁, q₂, q₃ (spreads descending) and the mirror across
/// the plane normal to q₃, M = Q diag(c₁, c₂, c₃) · (Q diag(1, 1, −1))ᵀ Rᵀ, so the corrected
/// eq. (11) gives exactly V diag(1, 1, −1) Uᵀ = R: the guard flips the least-spread axis back.
#[test]
fn mirror_across_least_spread_axis_recovers_rotation() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0004);
    let q = random_rotation(&mut rng);
    let spreads = [0.3, 0.2, 0.05];
    let mut a = Vec::new();
    for (k, s) in spreads.iter().enumerate() {
        for sign in [-1.0, 1.0] {
            let mut local = Vector3::zeros();
            local[k] = sign * s;
            a.push(q * local + Vector3::new(0.1, 0.2, 0.7));
        }
    }
    let q3 = q * Vector3::z();
    let mirror = Matrix3::identity() - 2.0 * q3 * q3.transpose();
    let r = random_rotation(&mut rng);
    let t = Vector3::new(0.5, -0.4, 0.3);
    let b: Vec<_> = a.iter().map(|p| r.matrix() * mirror * p + t).collect();
    let fit = fit_ok(rigid_transform(&a, &b));
    assert!(angle_between(&fit.rotation(), &r) < 1e-12);
}

// ---------------------------------------------------------------- weights

fn noisy_pairs(rng: &mut StdRng, n: usize, sigma: f64) -> (Vec<Vector3<f64>>, Vec<Vector3<f64>>) {
    let noise = Normal::new(0.0, sigma).unwrap_or_else(|e| panic!("{e}"));
    let r = random_rotation(rng);
    let t = random_vector(rng, 1.0);
    let a: Vec<_> = (0..n).map(|_| random_vector(rng, 0.2)).collect();
    let b = a
        .iter()
        .map(|p| r * p + t + Vector3::from_fn(|_, _| noise.sample(rng)))
        .collect();
    (a, b)
}

#[test]
fn zero_weight_outlier_is_ignored() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0005);
    let (mut a, mut b) = noisy_pairs(&mut rng, 20, 2e-3);
    let inliers = fit_ok(rigid_transform(&a, &b));
    a.insert(7, Vector3::new(0.1, 0.1, 0.1));
    b.insert(7, Vector3::new(3.0, -2.0, 1.0));
    let mut w = vec![1.0; a.len()];
    w[7] = 0.0;
    let weighted = fit_ok(rigid_transform_weighted(&a, &b, &w));
    assert_same_fit(&weighted, &inliers, 1e-12);
    // Sanity: the outlier does matter when it is not down-weighted.
    let polluted = fit_ok(rigid_transform(&a, &b));
    assert!((polluted.translation() - inliers.translation()).norm() > 1e-2);
}

#[test]
fn integer_weights_equal_repeated_points() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0006);
    for _ in 0..20 {
        let (a, b) = noisy_pairs(&mut rng, 15, 5e-3);
        let w: Vec<f64> = (0..a.len())
            .map(|_| f64::from(rng.random_range(0..=5_u32)))
            .collect();
        let mut a_rep = Vec::new();
        let mut b_rep = Vec::new();
        for ((p, q), &wi) in a.iter().zip(&b).zip(&w) {
            for _ in 0..(wi as usize) {
                a_rep.push(*p);
                b_rep.push(*q);
            }
        }
        let Ok(repeated) = rigid_transform(&a_rep, &b_rep) else {
            continue; // too few distinct points with positive weight for this draw
        };
        let weighted = fit_ok(rigid_transform_weighted(&a, &b, &w));
        assert_same_fit(&weighted, &repeated, 1e-12);
        // Only ratios of weights matter.
        for scale in [1e-200, 1e-3, 1e6, 1e300] {
            let ws: Vec<f64> = w.iter().map(|x| x * scale).collect();
            assert_same_fit(
                &fit_ok(rigid_transform_weighted(&a, &b, &ws)),
                &weighted,
                1e-12,
            );
        }
    }
}

// ---------------------------------------------------------------- noise

/// σ = 1 mm isotropic noise on b, 30 points uniform in a 0.4 m cube centred 0.8 m from a's origin.
///
/// First-order theory. Write R̂ = exp([δθ]ₓ)·R. Linearising the residuals b_i − R̂ a_i − t̂ about the
/// truth, the least-squares estimate of δθ has covariance Σθ = σ² (Σ_i [d_i]ₓᵀ[d_i]ₓ)⁻¹ =
/// σ² (Σ_i |d_i|² I − d_i d_iᵀ)⁻¹ with d_i = R (a_i − ā), and is uncorrelated with the mean noise n̄
/// (because Σ d_i = 0). By eq. (12), t̂ − t = n̄ − δθ × (R ā), so Σt = σ²/N I + [Rā]ₓ Σθ [Rā]ₓᵀ, and
/// the error of the transformed centroid, (t̂ + R̂ ā) − (t + R ā) = n̄, has covariance σ²/N I.
///
/// Checks, over K = 400 trials:
/// 1. δθᵀ Σθ⁻¹ δθ and δtᵀ Σt⁻¹ δt are χ²₃ under the theory, mean 3, standard error of the mean
///    √(6/K) = 0.12: both means must lie in [2.6, 3.4] (±3.3 standard errors).
/// 2. For the cube, E[(a − ā)(a − ā)ᵀ] = s² I with s = 0.4/√12 m, so Σθ ≈ σ²/(2 N s²) I:
///    σθ = 1e-3 / (0.1155·√60) = 1.118e-3 rad per axis, and |δθ| is Maxwell-distributed with
///    median 1.5382·σθ = 1.720e-3 rad (0.0985°). The sample covariance of 30 points scatters
///    around s² I, which inflates the median a little; the median must lie within ±15 %.
/// 3. |n̄| is Maxwell with σ/√N per axis: median 1.5382·1e-3/√30 = 0.281 mm, again ±15 %.
#[test]
fn noise_errors_match_first_order_theory() {
    const SIGMA: f64 = 1e-3;
    const N: usize = 30;
    const K: usize = 400;
    const MAXWELL_MEDIAN: f64 = 1.538_172;
    let mut rng = StdRng::seed_from_u64(0x5eed_0007);
    let noise = Normal::new(0.0, SIGMA).unwrap_or_else(|e| panic!("{e}"));
    let centre = Vector3::new(0.0, 0.0, 0.8);

    let mut chi2_rot = 0.0;
    let mut chi2_trans = 0.0;
    let mut rot_errors = Vec::with_capacity(K);
    let mut trans_errors = Vec::with_capacity(K);
    let mut centroid_errors = Vec::with_capacity(K);
    for _ in 0..K {
        let a: Vec<_> = (0..N)
            .map(|_| centre + random_vector(&mut rng, 0.2))
            .collect();
        let r = random_rotation(&mut rng);
        let t = random_vector(&mut rng, 1.0);
        let b: Vec<_> = a
            .iter()
            .map(|p| r * p + t + Vector3::from_fn(|_, _| noise.sample(&mut rng)))
            .collect();
        let fit = fit_ok(rigid_transform(&a, &b));

        let a_mean: Vector3<f64> = a.iter().sum::<Vector3<f64>>() / N as f64;
        let info: Matrix3<f64> = a
            .iter()
            .map(|p| {
                let d = r * (p - a_mean);
                Matrix3::identity() * d.norm_squared() - d * d.transpose()
            })
            .sum();
        let Some(info_inv) = info.try_inverse() else {
            panic!("singular information matrix");
        };
        let cov_rot = info_inv * SIGMA * SIGMA;
        let c = (r * a_mean).cross_matrix();
        let cov_trans =
            Matrix3::identity() * (SIGMA * SIGMA / N as f64) + c * cov_rot * c.transpose();

        let d_theta = (fit.rotation() * r.inverse()).scaled_axis();
        let d_t = fit.translation() - t;
        let (Some(ir), Some(it)) = (cov_rot.try_inverse(), cov_trans.try_inverse()) else {
            panic!("singular covariance");
        };
        chi2_rot += (d_theta.transpose() * ir * d_theta)[0];
        chi2_trans += (d_t.transpose() * it * d_t)[0];
        rot_errors.push(d_theta.norm());
        trans_errors.push(d_t.norm());
        let fitted_centroid = fit.b_T_a * nalgebra::Point3::from(a_mean);
        centroid_errors.push((fitted_centroid.coords - (r * a_mean + t)).norm());
    }
    let median = |v: &mut Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    let chi2_rot = chi2_rot / K as f64;
    let chi2_trans = chi2_trans / K as f64;
    let rot_median = median(&mut rot_errors);
    let trans_median = median(&mut trans_errors);
    let centroid_median = median(&mut centroid_errors);

    let s = 0.4 / 12f64.sqrt();
    let sigma_theta = SIGMA / (s * (2.0 * N as f64).sqrt());
    let rot_median_theory = MAXWELL_MEDIAN * sigma_theta;
    let centroid_median_theory = MAXWELL_MEDIAN * SIGMA / (N as f64).sqrt();
    println!(
        "noise: mean chi2 rot {chi2_rot:.3}, trans {chi2_trans:.3} (theory 3); median rot error \
         {rot_median:.4e} rad (theory {rot_median_theory:.4e}); median |dt| {trans_median:.4e} m; \
         median centroid error {centroid_median:.4e} m (theory {centroid_median_theory:.4e})"
    );
    assert!(
        (2.6..=3.4).contains(&chi2_rot),
        "rotation chi2 mean {chi2_rot}"
    );
    assert!(
        (2.6..=3.4).contains(&chi2_trans),
        "translation chi2 mean {chi2_trans}"
    );
    let within = |x: f64, theory: f64| (0.85 * theory..=1.15 * theory).contains(&x);
    assert!(
        within(rot_median, rot_median_theory),
        "{rot_median} vs {rot_median_theory}"
    );
    assert!(
        within(centroid_median, centroid_median_theory),
        "{centroid_median} vs {centroid_median_theory}"
    );
}

// ---------------------------------------------------------------- scale robustness

/// Rigid registration is scale-equivariant: scaling both sets by k scales t by k and leaves R.
#[test]
fn tiny_and_huge_coordinates_fit_as_well_as_metres() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0008);
    let a1: Vec<_> = (0..10).map(|_| random_vector(&mut rng, 0.3)).collect();
    let r = random_rotation(&mut rng);
    let t1 = Vector3::new(0.3, 0.1, -0.2);
    for k in [1e-150, 1e-9, 1.0, 1e9, 1e150] {
        let a: Vec<_> = a1.iter().map(|p| p * k).collect();
        let b = apply(&r, &(t1 * k), &a);
        let fit = fit_ok(rigid_transform(&a, &b));
        assert!(angle_between(&fit.rotation(), &r) < 1e-12, "k = {k:e}");
        assert!((fit.translation() / k - t1).norm() < 1e-12, "k = {k:e}");
        assert!((fit.singular_values_a / k - fit.singular_values_b / k).norm() < 1e-12);
    }
    // Far from the origin (a set 1e6 m away, spread 0.3 m): only the offset's rounding remains.
    let offset = Vector3::new(1e6, -2e6, 5e5);
    let a: Vec<_> = a1.iter().map(|p| p + offset).collect();
    let b = apply(&r, &t1, &a);
    let fit = fit_ok(rigid_transform(&a, &b));
    assert!(angle_between(&fit.rotation(), &r) < 1e-8);
}

// ---------------------------------------------------------------- degenerate and bad input

fn expect_degenerate(result: Result<RigidFit, RegistrationError>) -> (Vector3<f64>, Vector3<f64>) {
    match result {
        Err(RegistrationError::Degenerate {
            singular_values_a,
            singular_values_b,
            ..
        }) => (singular_values_a, singular_values_b),
        other => panic!("expected Degenerate, got {other:?}"),
    }
}

#[test]
fn two_points_are_too_few() {
    let a = [Vector3::zeros(), Vector3::x()];
    assert_eq!(
        rigid_transform(&a, &a),
        Err(RegistrationError::TooFewPoints { got: 2 })
    );
    assert_eq!(
        rigid_transform(&[], &[]),
        Err(RegistrationError::TooFewPoints { got: 0 })
    );
}

#[test]
fn collinear_points_are_degenerate() {
    let a = [
        Vector3::zeros(),
        Vector3::new(1.0, 1.0, 0.0),
        Vector3::new(3.0, 3.0, 0.0),
    ];
    let r = Rotation3::new(Vector3::new(0.1, 0.2, 0.3));
    let b = apply(&r, &Vector3::x(), &a);
    let (sa, sb) = expect_degenerate(rigid_transform(&a, &b));
    // Spreads along the line: sqrt(Σ|d|²/3) with d = (−4/3, −1/3, 5/3)·√2 → sqrt(28/9)·… m.
    let expected = (2.0 * (16.0 + 1.0 + 25.0) / 27.0_f64).sqrt();
    assert!((sa.x - expected).abs() < 1e-12 && (sb.x - expected).abs() < 1e-12);
    assert!(sa.y < 1e-12 * sa.x && sb.y < 1e-12 * sb.x);
}

#[test]
fn identical_points_are_degenerate() {
    let p = Vector3::new(0.3, -0.1, 0.7);
    let a = [p; 5];
    let b = [Vector3::new(1.0, 2.0, 3.0); 5];
    let (sa, sb) = expect_degenerate(rigid_transform(&a, &b));
    assert_eq!(sa, Vector3::zeros());
    assert_eq!(sb, Vector3::zeros());
}

/// σ₂/σ₁ = 1e-9 exactly by construction: x = (−1, 0, 1, 0), y = 1e-9·(0, 1, 0, −1) give centred
/// sums Σx² = Σy²/1e-18 = 2 and Σxy = 0. The error must report that ratio, not rounding noise.
#[test]
fn near_collinear_points_are_degenerate_and_report_their_spreads() {
    let mut rng = StdRng::seed_from_u64(0x5eed_0009);
    let frame = random_rotation(&mut rng);
    let origin = Vector3::new(0.2, 0.4, 0.9);
    let local = [(-1.0, 0.0), (0.0, 1.0), (1.0, 0.0), (0.0, -1.0)];
    let a: Vec<_> = local
        .iter()
        .map(|&(x, y)| origin + frame * Vector3::new(0.2 * x, 0.2e-9 * y, 0.0))
        .collect();
    let r = random_rotation(&mut rng);
    let b = apply(&r, &Vector3::new(0.1, 0.0, 0.0), &a);
    let (sa, sb) = expect_degenerate(rigid_transform(&a, &b));
    for s in [sa, sb] {
        assert!((s.x - 0.2 / 2f64.sqrt()).abs() < 1e-12);
        assert!(
            (s.y / s.x / 1e-9 - 1.0).abs() < 1e-3,
            "reported ratio {:e}",
            s.y / s.x
        );
    }
    // The message carries the spreads.
    let msg = rigid_transform(&a, &b)
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(
        msg.contains("1.414e-1") && msg.contains("1.414e-10"),
        "{msg}"
    );
}

/// Above the threshold a thin set is fine. Forming M alone would cost ε/(σ₂/σ₁)² rad of rounding
/// (2e-8 at 1e-4, 9e-6 at 5e-6, 0.01 at 1.5e-7); the Newton polish on the residuals brings the
/// error down to the data's own conditioning, about ε/(σ₂/σ₁). The last case runs at the lowest
/// threshold the settings allow.
#[test]
fn thin_set_above_threshold_still_fits() {
    let mut rng = StdRng::seed_from_u64(0x5eed_000a);
    let floor = RegistrationSettings {
        min_spread_ratio: RegistrationSettings::MIN_SPREAD_RATIO_FLOOR,
    };
    let cases = [
        (1e-4, RegistrationSettings::default(), 1e-10),
        (5e-6, RegistrationSettings::default(), 1e-8),
        (1.5e-7, floor, 1e-6),
    ];
    for (thinness, settings, tol) in cases {
        let mut worst = 0.0_f64;
        for _ in 0..20 {
            let frame = random_rotation(&mut rng);
            let a: Vec<_> = (0..12)
                .map(|_| {
                    let local = Vector3::new(
                        rng.random_range(-0.2..0.2),
                        thinness * rng.random_range(-0.2..0.2),
                        0.2 * thinness * rng.random_range(-0.2..0.2),
                    );
                    frame * local
                })
                .collect();
            let r = random_rotation(&mut rng);
            let b = apply(&r, &Vector3::new(0.0, 0.3, 0.0), &a);
            match rigid_transform_with(&a, &b, None, &settings) {
                Ok(fit) => worst = worst.max(angle_between(&fit.rotation(), &r)),
                // A draw can fall below the threshold; then it must be refused, never misfit.
                Err(RegistrationError::Degenerate {
                    singular_values_a: s,
                    ..
                }) => assert!(s.y < settings.min_spread_ratio * s.x * (1.0 + 1e-6)),
                Err(e) => panic!("{e}"),
            }
        }
        println!("thin set {thinness:e}: worst rotation error {worst:.2e} rad");
        assert!(worst < tol, "thinness {thinness:e}: {worst:e} rad");
    }
}

/// Both sets are spread out, but b is not a rigid image of a: M = 2 e₁e₁ᵀ has rank 1.
#[test]
fn unmatched_pairs_leave_rotation_undetermined() {
    let (x, y, z) = (Vector3::x(), Vector3::y(), Vector3::z());
    let a = [x, -x, y, -y, z, -z];
    let b = [x, -x, y, y, z, z];
    match rigid_transform(&a, &b) {
        Err(RegistrationError::RotationUndetermined {
            relative_cross_singular_values: s,
            ..
        }) => assert!((s - Vector3::new(1.0, 0.0, 0.0)).norm() < 1e-12),
        other => panic!("expected RotationUndetermined, got {other:?}"),
    }
}

#[test]
fn mismatched_lengths_are_refused() {
    let a = [Vector3::zeros(); 4];
    let b = [Vector3::zeros(); 5];
    assert_eq!(
        rigid_transform(&a, &b),
        Err(RegistrationError::LengthMismatch { a: 4, b: 5 })
    );
    let good: Vec<_> = [Vector3::x(), Vector3::y(), Vector3::z(), Vector3::zeros()].into();
    assert_eq!(
        rigid_transform_weighted(&good, &good, &[1.0, 1.0]),
        Err(RegistrationError::WeightCountMismatch {
            weights: 2,
            points: 4
        })
    );
}

#[test]
fn non_finite_points_are_refused() {
    let good = vec![Vector3::x(), Vector3::y(), Vector3::z(), Vector3::zeros()];
    let mut bad = good.clone();
    bad[2].y = f64::NAN;
    match rigid_transform(&good, &bad) {
        Err(RegistrationError::NonFinite {
            set: 'b',
            index: 2,
            point,
        }) => assert!(point[1].is_nan()),
        other => panic!("expected NonFinite b[2], got {other:?}"),
    }
    let mut bad = good.clone();
    bad[3].z = f64::INFINITY;
    let err = rigid_transform(&bad, &good);
    assert_eq!(
        err,
        Err(RegistrationError::NonFinite {
            set: 'a',
            index: 3,
            point: [0.0, 0.0, f64::INFINITY]
        })
    );
    let msg = err.err().map(|e| e.to_string()).unwrap_or_default();
    assert!(msg.contains("a[3]") && msg.contains("inf"), "{msg}");
}

#[test]
fn invalid_weights_are_refused() {
    let p = vec![Vector3::x(), Vector3::y(), Vector3::z(), Vector3::zeros()];
    for (index, value) in [(1, -0.5), (2, f64::NAN), (0, f64::INFINITY)] {
        let mut w = vec![1.0; 4];
        w[index] = value;
        match rigid_transform_weighted(&p, &p, &w) {
            Err(RegistrationError::InvalidWeight { index: i, value: v }) => {
                assert_eq!(i, index);
                assert!(v.to_bits() == value.to_bits());
            }
            other => panic!("expected InvalidWeight, got {other:?}"),
        }
    }
    let msg = rigid_transform_weighted(&p, &p, &[1.0, -0.5, 1.0, 1.0])
        .err()
        .map(|e| e.to_string())
        .unwrap_or_default();
    assert!(msg.contains("weight 1") && msg.contains("-0.5"), "{msg}");
    assert_eq!(
        rigid_transform_weighted(&p, &p, &[0.0; 4]),
        Err(RegistrationError::AllWeightsZero { count: 4 })
    );
    // Two points of positive weight are collinear: degenerate, not a made-up rotation.
    expect_degenerate(rigid_transform_weighted(&p, &p, &[1.0, 1.0, 0.0, 0.0]));
}

#[test]
fn settings_are_validated() {
    assert_eq!(RegistrationSettings::default().validate(), Ok(()));
    let p = vec![Vector3::x(), Vector3::y(), Vector3::z(), Vector3::zeros()];
    // Below 1e-7 the cross-covariance cannot resolve the rotation in f64 (see the field's doc).
    for bad in [0.0, -1e-6, 1e-8, 1.0, f64::NAN, f64::INFINITY] {
        let settings = RegistrationSettings {
            min_spread_ratio: bad,
        };
        assert!(matches!(
            settings.validate(),
            Err(RegistrationError::InvalidSetting {
                name: "min_spread_ratio",
                ..
            })
        ));
        assert!(rigid_transform_with(&p, &p, None, &settings).is_err());
    }
    // A stricter threshold refuses a set the default accepts.
    let thin: Vec<_> = [(-1.0, 0.0), (0.0, 1.0), (1.0, 0.0), (0.0, -1.0)]
        .iter()
        .map(|&(x, y)| Vector3::new(x, 1e-3 * y, 0.0))
        .collect();
    assert!(rigid_transform(&thin, &thin).is_ok());
    let strict = RegistrationSettings {
        min_spread_ratio: 1e-2,
    };
    expect_degenerate(rigid_transform_with(&thin, &thin, None, &strict));
    let identity = fit_ok(rigid_transform(&thin, &thin));
    assert!(identity.translation().norm() < 1e-15 && identity.rotation().angle() < 1e-15);
}
