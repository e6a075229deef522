//! The virtual mass and its potential fields: properties of every force (zero outside its
//! threshold, direction, monotone inside), the analytic steady-state lag of the attraction, the
//! stability of the integration, the orientation rate limit and the config errors.

use nalgebra::{UnitQuaternion, Vector3};
use proptest::prelude::*;
use uvs_core::distance::{ObstacleKind, PairDistance, PairOther};
use uvs_core::impedance::{
    Forces, ImpedanceConfig, ImpedanceError, RobotState, VirtualMass, barrier,
};

const KINDS: [ObstacleKind; 3] = [
    ObstacleKind::Table,
    ObstacleKind::Human,
    ObstacleKind::Static,
];

fn pair(other: PairOther, distance_m: f64, normal: Vector3<f64>) -> PairDistance {
    PairDistance {
        link: 5,
        other,
        distance_m,
        p_robot: Vector3::zeros(),
        p_other: Vector3::zeros(),
        normal,
    }
}

/// A robot far from every singularity and obstacle, with the given pairs and joint values.
fn forces_with(
    config: &ImpedanceConfig,
    mass_at: Vector3<f64>,
    q: &[f64],
    pairs: &[PairDistance],
) -> Forces {
    let robot = RobotState {
        q,
        p_flange: mass_at,
        p_shoulder: Vector3::new(0.05, 0.0, 0.478),
        wrist_column: Vector3::new(0.0, 0.1, 0.0),
        pairs,
        kinds: &KINDS,
    };
    let mass = VirtualMass::at_rest(mass_at, UnitQuaternion::identity());
    mass.forces(config, &mass_at, &Vector3::zeros(), &robot)
}

const SAFE_Q: [f64; 6] = [0.0, 0.3, 1.2, 0.0, 1.0, 0.0];

fn far_point() -> Vector3<f64> {
    Vector3::new(0.7, 0.2, 0.8)
}

fn unit(v: [f64; 3]) -> Vector3<f64> {
    let v = Vector3::from(v);
    v / v.norm()
}

proptest! {
    // Seeded: the same cases on every run and machine; no regression files in the tree.
    #![proptest_config(ProptestConfig {
        cases: 512,
        rng_seed: proptest::test_runner::RngSeed::Fixed(20261213),
        failure_persistence: None,
        ..ProptestConfig::default()
    })]

    #[test]
    fn barrier_is_zero_outside_and_grows_monotonically_inside(
        threshold in 0.01f64..1.0, gain in 0.1f64..100.0, alpha in 0.5f64..50.0,
        a in 0.0f64..1.0, b in 0.0f64..1.0,
    ) {
        let (near, far) = if a < b { (a * threshold, b * threshold) } else { (b * threshold, a * threshold) };
        prop_assert_eq!(barrier(threshold, threshold, gain, alpha), 0.0);
        prop_assert_eq!(barrier(threshold * (1.0 + a), threshold, gain, alpha), 0.0);
        prop_assert!(barrier(near, threshold, gain, alpha) >= barrier(far, threshold, gain, alpha));
        if near < far {
            prop_assert!(barrier(near, threshold, gain, alpha) > barrier(far, threshold, gain, alpha));
        }
        // Continuous at the threshold.
        prop_assert!(barrier(threshold * (1.0 - 1e-9), threshold, gain, alpha) < 1e-6 * gain * alpha);
    }

    #[test]
    fn obstacle_fields_push_along_the_normal_and_grow_as_the_distance_shrinks(
        kind in 0usize..3, n in prop::array::uniform3(-1.0f64..1.0), d1 in -0.05f64..0.6, d2 in -0.05f64..0.6,
    ) {
        prop_assume!(Vector3::from(n).norm() > 0.1);
        let normal = unit(n);
        let config = ImpedanceConfig::default();
        let (barrier_cfg, field): (_, fn(&Forces) -> Vector3<f64>) = match KINDS[kind] {
            ObstacleKind::Table => (config.table, |f| f.table),
            ObstacleKind::Human => (config.human, |f| f.human),
            ObstacleKind::Static => (config.obstacle, |f| f.obstacle),
        };
        let at = |d: f64| {
            forces_with(&config, far_point(), &SAFE_Q, &[pair(PairOther::Obstacle(kind), d, normal)])
        };
        let (f1, f2) = (at(d1), at(d2));
        for (d, f) in [(d1, &f1), (d2, &f2)] {
            let force = field(f);
            if d >= barrier_cfg.threshold {
                prop_assert_eq!(force, Vector3::zeros());
            } else {
                prop_assert!(force.norm() > 0.0);
                prop_assert!((force.normalize() - normal).norm() < 1e-9, "direction");
            }
            // The other fields do not react to this kind.
            let others = f.fields - force - f.elbow - f.wrist - f.base_column;
            prop_assert!(others.norm() < 1e-9);
        }
        if d1 < d2 {
            prop_assert!(field(&f1).norm() >= field(&f2).norm());
        }
    }

    #[test]
    fn self_collision_field_uses_the_nearest_link_pair(d1 in 0.0f64..0.2, d2 in 0.0f64..0.2) {
        let config = ImpedanceConfig::default();
        let pairs = [
            pair(PairOther::Link(1), d1, Vector3::x()),
            pair(PairOther::Link(0), d2, Vector3::y()),
        ];
        let f = forces_with(&config, far_point(), &SAFE_Q, &pairs);
        let (d, n) = if d1 <= d2 { (d1, Vector3::x()) } else { (d2, Vector3::y()) };
        prop_assert_eq!(f.self_distance_m, d);
        let expected = n * config.self_collision.magnitude(d).min(config.max_force_n);
        prop_assert!((f.self_collision - expected).norm() < 1e-12);
    }

    #[test]
    fn elbow_field_pulls_towards_the_shoulder_and_grows_as_q3_nears_zero(q3a in -0.6f64..0.6, q3b in -0.6f64..0.6) {
        let config = ImpedanceConfig::default();
        let shoulder = Vector3::new(0.05, 0.0, 0.478);
        let at = |q3: f64| {
            let mut q = SAFE_Q;
            q[2] = q3;
            forces_with(&config, far_point(), &q, &[])
        };
        let (fa, fb) = (at(q3a), at(q3b));
        for (q3, f) in [(q3a, &fa), (q3b, &fb)] {
            if q3.abs() >= config.elbow.threshold {
                prop_assert_eq!(f.elbow, Vector3::zeros());
            } else {
                let towards = (shoulder - far_point()).normalize();
                prop_assert!((f.elbow.normalize() - towards).norm() < 1e-9);
            }
        }
        if q3a.abs() < q3b.abs() {
            prop_assert!(fa.elbow.norm() >= fb.elbow.norm());
        }
    }

    #[test]
    fn wrist_field_follows_joint_5_away_from_zero(q5 in -0.4f64..0.4) {
        prop_assume!(q5.abs() > 1e-6);
        let config = ImpedanceConfig::default();
        let mut q = SAFE_Q;
        q[4] = q5;
        let f = forces_with(&config, far_point(), &q, &[]);
        if q5.abs() >= config.wrist.threshold {
            prop_assert_eq!(f.wrist, Vector3::zeros());
        } else {
            // wrist_column is +y: the flange moves along +y when q5 grows.
            let expected = Vector3::y() * q5.signum();
            prop_assert!((f.wrist.normalize() - expected).norm() < 1e-9);
        }
    }

    #[test]
    fn base_column_field_pushes_radially_outwards(angle in 0.0f64..std::f64::consts::TAU, r in 0.0f64..0.6, z in 0.2f64..1.2) {
        let config = ImpedanceConfig::default();
        let x = Vector3::new(r * angle.cos(), r * angle.sin(), z);
        let f = forces_with(&config, x, &SAFE_Q, &[]);
        let margin = r - config.base_radius_m;
        prop_assert!((f.base_column_distance_m - margin).abs() < 1e-12);
        if margin >= config.base_column.threshold {
            prop_assert_eq!(f.base_column, Vector3::zeros());
        } else if r > 1e-6 {
            let out = Vector3::new(angle.cos(), angle.sin(), 0.0);
            prop_assert!((f.base_column.normalize() - out).norm() < 1e-9);
        }
    }
}

fn track_constant_velocity(feedforward: bool) -> f64 {
    // The mass chasing a target that moves at constant velocity, fields off (far from all).
    let config = ImpedanceConfig {
        target_feedforward: feedforward,
        ..ImpedanceConfig::default()
    };
    let v = Vector3::new(0.0, 0.25, 0.0);
    let start = far_point();
    let mut mass = VirtualMass::at_rest(start, UnitQuaternion::identity());
    let dt = 1e-3;
    let mut x_t = start;
    for _ in 0..5000 {
        x_t += v * dt;
        let robot = RobotState {
            q: &SAFE_Q,
            p_flange: mass.x,
            p_shoulder: Vector3::new(0.05, 0.0, 0.478),
            wrist_column: Vector3::y(),
            pairs: &[],
            kinds: &KINDS,
        };
        mass.step(&config, &x_t, &v, &UnitQuaternion::identity(), &robot, dt)
            .expect("valid input");
    }
    (x_t - mass.x).y
}

#[test]
fn feedforward_removes_the_lag_of_a_moving_target() {
    let config = ImpedanceConfig::default();
    let lag_paper = track_constant_velocity(false);
    let lag_ff = track_constant_velocity(true);
    // Steady state of m·ẍ = −K(x − x_t) − B·ẋ with x_t = v·t: lag = v·B/K.
    let analytic = 0.25 * config.attraction_damping_ns_per_m / config.attraction_n_per_m;
    eprintln!(
        "lag with the paper's damping {lag_paper:.5} m (analytic {analytic:.5}), with feed-forward {lag_ff:.2e} m"
    );
    assert!(
        (lag_paper - analytic).abs() < 1e-3 * analytic + 1e-6,
        "{lag_paper} vs {analytic}"
    );
    assert!(lag_ff.abs() < 1e-6, "{lag_ff}");
}

#[test]
fn implicit_integration_is_stable_for_stiff_gains() {
    // K/m = 1e6 1/s² at dt = 1 ms: explicit Euler diverges (dt·ω = 1 > 0), the implicit step
    // settles onto the target without overshoot growth.
    let config = ImpedanceConfig {
        attraction_n_per_m: 1e6,
        attraction_damping_ns_per_m: 10.0,
        ..ImpedanceConfig::default()
    };
    let mut mass = VirtualMass::at_rest(far_point(), UnitQuaternion::identity());
    let target = far_point() + Vector3::new(0.1, 0.0, 0.0);
    let robot = RobotState {
        q: &SAFE_Q,
        p_flange: far_point(),
        p_shoulder: Vector3::new(0.05, 0.0, 0.478),
        wrist_column: Vector3::y(),
        pairs: &[],
        kinds: &KINDS,
    };
    let mut worst: f64 = 0.0;
    for i in 0..2000 {
        mass.step(
            &config,
            &target,
            &Vector3::zeros(),
            &UnitQuaternion::identity(),
            &robot,
            1e-3,
        )
        .expect("valid input");
        if i > 10 {
            worst = worst.max((mass.x - target).norm());
        }
    }
    assert!(worst < 0.1, "diverged: {worst}");
    assert!((mass.x - target).norm() < 1e-6);
}

#[test]
fn orientation_follows_the_target_at_the_rate_limit() {
    let config = ImpedanceConfig {
        orientation_offset: UnitQuaternion::identity(),
        ..ImpedanceConfig::default()
    };
    let mut mass = VirtualMass::at_rest(far_point(), UnitQuaternion::identity());
    let goal = UnitQuaternion::from_euler_angles(0.0, 0.0, 1.5);
    let robot = RobotState {
        q: &SAFE_Q,
        p_flange: far_point(),
        p_shoulder: Vector3::new(0.05, 0.0, 0.478),
        wrist_column: Vector3::y(),
        pairs: &[],
        kinds: &KINDS,
    };
    let dt = 1e-3;
    let mut last = mass.orientation;
    for _ in 0..1000 {
        mass.step(&config, &far_point(), &Vector3::zeros(), &goal, &robot, dt)
            .expect("valid");
        assert!(mass.orientation.angle_to(&last) <= config.max_orientation_rate_rad_s * dt + 1e-12);
        last = mass.orientation;
    }
    // After 1 s at 1 rad/s the remaining angle is 0.5 rad.
    assert!((mass.orientation.angle_to(&goal) - 0.5).abs() < 1e-6);
    for _ in 0..600 {
        mass.step(&config, &far_point(), &Vector3::zeros(), &goal, &robot, dt)
            .expect("valid");
    }
    assert!(mass.orientation.angle_to(&goal) < 1e-9);
}

#[test]
fn config_errors_name_the_key_and_bad_input_is_refused() {
    let bad = |c: ImpedanceConfig, key: &str| match c.validate() {
        Err(ImpedanceError::BadConfig { key: k, .. }) => assert_eq!(k, key),
        other => panic!("expected an error for {key}, got {other:?}"),
    };
    let d = ImpedanceConfig::default();
    assert!(d.validate().is_ok());
    bad(ImpedanceConfig { mass_kg: 0.0, ..d }, "mass_kg");
    bad(
        ImpedanceConfig {
            attraction_n_per_m: -1.0,
            ..d
        },
        "attraction_n_per_m",
    );
    bad(
        ImpedanceConfig {
            damping_ns_per_m: f64::NAN,
            ..d
        },
        "damping_ns_per_m",
    );
    let mut c = d;
    c.table.gain_n = -3.0;
    bad(c, "table.gain_n");
    let mut c = d;
    c.human.alpha = 0.0;
    bad(c, "human.alpha");
    let mut c = d;
    c.elbow.threshold = f64::INFINITY;
    bad(c, "elbow.threshold");

    let mut mass = VirtualMass::at_rest(far_point(), UnitQuaternion::identity());
    let robot = RobotState {
        q: &SAFE_Q,
        p_flange: far_point(),
        p_shoulder: Vector3::zeros(),
        wrist_column: Vector3::y(),
        pairs: &[],
        kinds: &KINDS,
    };
    let nan = Vector3::new(f64::NAN, 0.0, 0.0);
    assert_eq!(
        mass.step(
            &d,
            &nan,
            &Vector3::zeros(),
            &UnitQuaternion::identity(),
            &robot,
            1e-3
        ),
        Err(ImpedanceError::NonFinite("target position"))
    );
    assert_eq!(
        mass.step(
            &d,
            &far_point(),
            &Vector3::zeros(),
            &UnitQuaternion::identity(),
            &robot,
            0.0
        ),
        Err(ImpedanceError::BadTimeStep(0.0))
    );
    assert!(
        mass.x.iter().all(|v| v.is_finite()),
        "a refused step leaves the state as it was"
    );
}
