//! Inverse kinematics against forward kinematics (the pose of a known configuration is the
//! truth), plus the limit, reach and bad-input behaviour.

use nalgebra::{DVector, Isometry3, Translation3, UnitQuaternion, Vector3, Vector6};
use rand::{Rng, SeedableRng, rngs::StdRng};
use uvs_core::ik::{IkError, IkSettings, IkSolver, IkStatus};
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::RobotModel;

fn random_q(model: &RobotModel, rng: &mut StdRng) -> Vec<f64> {
    model
        .lower_limits()
        .iter()
        .zip(model.upper_limits())
        .map(|(lo, hi)| rng.random_range(*lo..*hi))
        .collect()
}

fn quantile(sorted: &[f64], p: f64) -> f64 {
    sorted[((sorted.len() - 1) as f64 * p).round() as usize]
}

#[test]
fn ik_recovers_10000_random_reachable_poses() {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut rng = StdRng::seed_from_u64(10);
    let n = 10_000;
    let (mut converged, mut pos, mut rot, mut iters) = (0, vec![], vec![], vec![]);
    let mut q_out = vec![0.0; 6];
    for _ in 0..n {
        let q_true = random_q(&model, &mut rng);
        kin.forward(&model, &q_true).expect("valid q");
        let target = *kin.tip_pose();
        let mut seed: Vec<f64> = q_true
            .iter()
            .map(|v| v + rng.random_range(-0.5..0.5))
            .collect();
        model.clamp_to_limits(&mut seed);
        let report = ik
            .solve(&model, &target, &seed, &mut q_out)
            .expect("valid input");
        assert!(model.within_limits(&q_out), "q outside limits: {q_out:?}");
        // The report tells the truth about the returned q.
        kin.forward(&model, &q_out).expect("finite q");
        let p_err = (kin.tip_pose().translation.vector - target.translation.vector).norm();
        let r_err = kin.tip_pose().rotation.angle_to(&target.rotation);
        assert!((p_err - report.position_error_m).abs() < 1e-12);
        assert!((r_err - report.rotation_error_rad).abs() < 1e-9);
        if report.status == IkStatus::Converged {
            assert!(p_err <= 1e-6 && r_err <= 1e-6);
            converged += 1;
        }
        pos.push(p_err);
        rot.push(r_err);
        iters.push(report.iterations as f64);
    }
    for v in [&mut pos, &mut rot, &mut iters] {
        v.sort_by(f64::total_cmp);
    }
    let rate = converged as f64 / n as f64;
    eprintln!(
        "IK: {converged}/{n} converged ({:.2} %); position error p50 {:.1e} p99 {:.1e} max {:.1e} m; \
         rotation error p50 {:.1e} p99 {:.1e} max {:.1e} rad; iterations p50 {} p99 {} max {}",
        100.0 * rate,
        quantile(&pos, 0.5),
        quantile(&pos, 0.99),
        quantile(&pos, 1.0),
        quantile(&rot, 0.5),
        quantile(&rot, 0.99),
        quantile(&rot, 1.0),
        quantile(&iters, 0.5),
        quantile(&iters, 0.99),
        quantile(&iters, 1.0),
    );
    assert!(rate >= 0.995, "success rate {rate}");
}

#[test]
fn unreachable_target_is_reported_with_the_closest_configuration() {
    let model = RobotModel::tx90();
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut kin = Kinematics::new(&model);
    let seed = [0.2, 0.3, 0.8, 0.1, 0.6, 0.0];
    let mut q = [0.0; 6];
    // 2.5 m from the shoulder: far beyond the ≈ 1 m reach.
    let target =
        Isometry3::from_parts(Translation3::new(2.5, 0.3, 0.8), UnitQuaternion::identity());
    let report = ik
        .solve(&model, &target, &seed, &mut q)
        .expect("valid input");
    assert_eq!(report.status, IkStatus::Unreachable, "{report:?}");
    assert!(model.within_limits(&q));
    // Closest: the arm stretches towards the target, so the remaining position error is the
    // excess distance beyond the reach, not more than a few cm above it.
    let shoulder = Vector3::new(0.0, 0.0, 0.478);
    let excess = (target.translation.vector - shoulder).norm() - (0.05 + 0.425 + 0.425 + 0.1);
    assert!(report.position_error_m >= excess - 0.06, "{report:?}");
    assert!(
        report.position_error_m <= excess + 0.06,
        "{report:?} vs excess {excess}"
    );
    kin.forward(&model, &seed).expect("valid q");
    let seed_err = (kin.tip_pose().translation.vector - target.translation.vector).norm();
    assert!(report.position_error_m < seed_err);
}

#[test]
fn ik_never_leaves_the_limits_even_when_the_truth_is_outside_them() {
    // Targets made from configurations beyond the limits: the solver must stay inside and say
    // it did not reach them, or find another solution inside.
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut rng = StdRng::seed_from_u64(11);
    let mut q = vec![0.0; 6];
    for _ in 0..500 {
        let mut q_true = random_q(&model, &mut rng);
        q_true[2] = 2.6 + rng.random_range(0.0..0.4); // beyond +145°
        kin.forward(&model, &q_true).expect("valid q");
        let target = *kin.tip_pose();
        let report = ik
            .solve(&model, &target, &q_true, &mut q)
            .expect("valid input");
        assert!(model.within_limits(&q), "{q:?}");
        if report.status == IkStatus::Converged {
            kin.forward(&model, &q).expect("valid q");
            assert!((kin.tip_pose().translation.vector - target.translation.vector).norm() <= 1e-6);
        }
    }
}

#[test]
fn ik_rejects_bad_input() {
    let model = RobotModel::tx90();
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut q = [0.0; 6];
    let good = Isometry3::translation(0.5, 0.0, 0.8);
    let nan = Isometry3::translation(f64::NAN, 0.0, 0.8);
    assert_eq!(
        ik.solve(&model, &nan, &[0.1; 6], &mut q),
        Err(IkError::NonFiniteTarget)
    );
    assert!(matches!(
        ik.solve(&model, &good, &[0.1, f64::NAN, 0.0, 0.0, 0.0, 0.0], &mut q),
        Err(IkError::Configuration(_))
    ));
    assert!(matches!(
        ik.solve(&model, &good, &[0.1; 5], &mut q),
        Err(IkError::Configuration(_))
    ));
    let mut short = [0.0; 5];
    assert!(matches!(
        ik.solve(&model, &good, &[0.1; 6], &mut short),
        Err(IkError::SizeMismatch { .. })
    ));
    let bad = IkSettings {
        rotation_weight: -1.0,
        ..IkSettings::default()
    };
    assert!(matches!(
        IkSolver::new(&model, bad),
        Err(IkError::BadSetting {
            key: "rotation_weight",
            ..
        })
    ));
    let bad = IkSettings {
        position_tolerance_m: f64::NAN,
        ..IkSettings::default()
    };
    assert!(matches!(
        IkSolver::new(&model, bad),
        Err(IkError::BadSetting {
            key: "position_tolerance_m",
            ..
        })
    ));
    let mut qdot = [0.0; 6];
    let mut twist = Vector6::zeros();
    twist[4] = f64::INFINITY;
    assert!(matches!(
        ik.velocity_step(&model, &[0.1; 6], &twist, 0.001, &mut qdot),
        Err(IkError::NonFiniteTwist { index: 4, .. })
    ));
    assert_eq!(
        ik.velocity_step(&model, &[0.1; 6], &Vector6::zeros(), 0.0, &mut qdot),
        Err(IkError::BadTimeStep(0.0))
    );
}

#[test]
fn damping_grows_as_the_smallest_singular_value_falls() {
    let s = IkSettings::default();
    assert_eq!(s.damping(s.singular_threshold), 0.0);
    assert_eq!(s.damping(1.0), 0.0);
    assert!((s.damping(0.0) - s.damping_max).abs() < 1e-15);
    let mut last = 0.0;
    for i in (0..100).rev() {
        let d = s.damping(s.singular_threshold * i as f64 / 100.0);
        assert!(d >= last, "not monotone at {i}");
        last = d;
    }
}

#[test]
fn velocity_step_reproduces_the_twist_away_from_singularities() {
    let model = RobotModel::tx90();
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(12);
    let mut qdot = vec![0.0; 6];
    let mut checked = 0;
    for _ in 0..500 {
        let q = random_q(&model, &mut rng);
        let twist = Vector6::from_fn(|_, _| rng.random_range(-0.05..0.05));
        let report = ik
            .velocity_step(&model, &q, &twist, 1e-3, &mut qdot)
            .expect("valid input");
        assert!(qdot.iter().all(|v| v.is_finite()));
        for (k, v) in qdot.iter().enumerate() {
            assert!(v.abs() <= model.velocity_limits()[k] * (1.0 + 1e-12));
            let next = q[k] + v * 1e-3;
            assert!(
                next >= model.lower_limits()[k] - 1e-12 && next <= model.upper_limits()[k] + 1e-12
            );
        }
        if report.damping == 0.0 && report.velocity_scale == 1.0 && !report.position_limited {
            kin.forward(&model, &q).expect("valid q");
            let produced = kin.tip_jacobian(&model) * DVector::from_column_slice(&qdot);
            assert!((produced - DVector::from_column_slice(twist.as_slice())).norm() < 1e-9);
            checked += 1;
        }
    }
    assert!(checked > 300, "only {checked} undamped steps checked");
}

#[test]
fn velocity_step_scales_to_the_velocity_limits_and_stops_at_position_limits() {
    let model = RobotModel::tx90();
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut qdot = vec![0.0; 6];
    let q = [0.3, 0.4, 1.2, 0.2, 0.9, 0.1];
    // A huge twist: the whole step is scaled, direction kept.
    let twist = Vector6::new(50.0, 0.0, 0.0, 0.0, 0.0, 0.0);
    let report = ik
        .velocity_step(&model, &q, &twist, 1e-3, &mut qdot)
        .expect("valid");
    assert!(report.velocity_scale < 1.0);
    let ratio = qdot
        .iter()
        .zip(model.velocity_limits())
        .map(|(v, m)| v.abs() / m)
        .fold(0.0, f64::max);
    assert!((ratio - 1.0).abs() < 1e-9, "largest speed ratio {ratio}");
    // At the upper limit of joint 3, a twist that needs more q3 leaves q3 where it is.
    let mut at_limit = q;
    at_limit[2] = model.upper_limits()[2];
    let mut kin = Kinematics::new(&model);
    kin.forward(&model, &at_limit).expect("valid");
    let j = kin.tip_jacobian(&model).clone();
    let push = j.column(2).into_owned();
    let report = ik
        .velocity_step(&model, &at_limit, &push, 1e-3, &mut qdot)
        .expect("valid");
    assert!(report.position_limited);
    assert!(qdot[2] <= 0.0, "q3 velocity {}", qdot[2]);
}

#[test]
fn smallest_singular_value_estimate_matches_the_svd() {
    // The damping rule needs σ_min of the weighted Jacobian; the cheap estimate must track it.
    let model = RobotModel::tx90();
    let settings = IkSettings::default();
    let mut ik = IkSolver::new(&model, settings).expect("default settings");
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(13);
    let mut qdot = vec![0.0; 6];
    let w = [
        1.0,
        1.0,
        1.0,
        settings.rotation_weight,
        settings.rotation_weight,
        settings.rotation_weight,
    ];
    let mut q = random_q(&model, &mut rng);
    let mut worst: f64 = 0.0;
    for _ in 0..2000 {
        // A trajectory, as in the control loop: small moves between calls.
        for v in q.iter_mut() {
            *v += rng.random_range(-0.01..0.01);
        }
        model.clamp_to_limits(&mut q);
        let report = ik
            .velocity_step(&model, &q, &Vector6::zeros(), 1e-3, &mut qdot)
            .expect("valid");
        kin.forward(&model, &q).expect("valid");
        let mut jw = kin.tip_jacobian(&model).clone();
        for (r, wr) in w.iter().enumerate() {
            jw.row_mut(r).scale_mut(wr.sqrt());
        }
        let svd = jw.svd(false, false);
        let truth = svd.singular_values.min();
        assert!(
            report.sigma_min >= truth * (1.0 - 1e-6) - 1e-9,
            "{} < {truth}",
            report.sigma_min
        );
        worst = worst.max((report.sigma_min - truth) / truth.max(1e-3));
    }
    eprintln!("σ_min estimate: worst relative overestimate {worst:.2e}");
    assert!(worst < 0.05, "σ_min estimate off by {worst}");
}

/// At a joint limit the step holds that joint and solves the twist again with the others: the
/// weighted twist error is far smaller than when the joint is only clamped in the unconstrained
/// step (which leaves the other joints solving for a motion that no longer happens). Measured:
/// 983 steps at a limit, mean error 0.129 against 2.199, 757 of them at least 10 % better; the
/// re-solve is damped (five joints for a 6-D twist), so a step the clamp happened to leave
/// nearly exact can come out worse.
#[test]
fn velocity_step_at_a_limit_resolves_with_the_other_joints() {
    let model = RobotModel::tx90();
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(31);
    let w = IkSettings::default().row_scale();
    let (lower, upper) = (model.lower_limits().to_vec(), model.upper_limits().to_vec());
    let dt = 1e-3;
    let (mut compared, mut better) = (0, 0);
    let (mut sum_new, mut sum_clamped) = (0.0, 0.0);
    let mut worst: f64 = 0.0;
    let mut qdot = vec![0.0; 6];
    for _ in 0..2000 {
        let mut q = random_q(&model, &mut rng);
        // Put one joint of 1–5 just inside a limit (q1 and q6 have wide ranges).
        let j = rng.random_range(1..5);
        q[j] = if rng.random_bool(0.5) {
            upper[j] - 1e-5
        } else {
            lower[j] + 1e-5
        };
        let twist = Vector6::from_fn(|_, _| rng.random_range(-0.3..0.3));
        kin.forward(&model, &q).expect("valid q");
        let jac = kin.tip_jacobian(&model).clone();
        // The unconstrained least-squares step, clamped joint by joint.
        let jw = {
            let mut m = jac.clone();
            for mut c in m.column_iter_mut() {
                c.component_mul_assign(&w);
            }
            m
        };
        let Some(free) = (jw.transpose() * &jw)
            .try_inverse()
            .map(|inv| inv * jw.transpose() * twist.component_mul(&w))
        else {
            continue;
        };
        let hits = (0..6).any(|i| {
            let next = q[i] + free[i] * dt;
            next > upper[i] || next < lower[i]
        });
        let report = ik
            .velocity_step(&model, &q, &twist, dt, &mut qdot)
            .expect("valid input");
        if !hits || report.velocity_scale < 1.0 {
            continue;
        }
        let clamped = DVector::from_fn(6, |i, _| {
            free[i].clamp((lower[i] - q[i]) / dt, (upper[i] - q[i]) / dt)
        });
        let err = |v: &DVector<f64>| {
            ((&jac * v) - DVector::from_column_slice(twist.as_slice()))
                .component_mul(&DVector::from_column_slice(w.as_slice()))
                .norm()
        };
        let (e_new, e_clamped) = (err(&DVector::from_column_slice(&qdot)), err(&clamped));
        worst = worst.max(e_new / e_clamped.max(1e-12));
        compared += 1;
        better += usize::from(e_new < 0.9 * e_clamped);
        sum_new += e_new;
        sum_clamped += e_clamped;
    }
    eprintln!(
        "{compared} steps at a limit: mean weighted twist error {:.4} held and re-solved, {:.4} clamped; {better} at least 10 % better",
        sum_new / compared as f64,
        sum_clamped / compared as f64
    );
    eprintln!("worst ratio held/clamped {worst:.3}");
    assert!(compared > 100, "only {compared} steps at a limit");
    assert!(sum_new < 0.2 * sum_clamped, "{sum_new} vs {sum_clamped}");
    assert!(2 * better > compared, "{better} of {compared} better");
}
