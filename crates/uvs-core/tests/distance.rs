//! Distance queries against brute force over the shapes' surfaces and analytic geometry.

use nalgebra::{Isometry3, Translation3, Unit, UnitQuaternion, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use uvs_core::distance::{
    DistanceError, DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, ObstacleShape,
    PairOther,
};
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::{Capsule, RobotModel};

fn random_q(model: &RobotModel, rng: &mut StdRng) -> Vec<f64> {
    model
        .lower_limits()
        .iter()
        .zip(model.upper_limits())
        .map(|(lo, hi)| rng.random_range(*lo..*hi))
        .collect()
}

/// Distance from a point to the surface of a capsule (negative inside).
fn point_capsule(p: &Vector3<f64>, c: &Capsule) -> f64 {
    let ab = c.b - c.a;
    let t = ((p - c.a).dot(&ab) / ab.norm_squared().max(1e-300)).clamp(0.0, 1.0);
    (p - (c.a + ab * t)).norm() - c.radius
}

/// Exact distance from a point to a solid box (0 inside).
fn point_box(p: &Vector3<f64>, pose: &Isometry3<f64>, h: &Vector3<f64>) -> f64 {
    let local = pose.inverse_transform_point(&(*p).into()).coords;
    let outside = Vector3::from_fn(|i, _| (local[i].abs() - h[i]).max(0.0));
    outside.norm()
}

/// Brute-force minimum over the robot capsule's segment of `f(point) − radius`, for convex
/// obstacles whose distance function `f` is convex along the segment.
fn brute_min(c: &Capsule, f: impl Fn(&Vector3<f64>) -> f64) -> f64 {
    (0..=20_000)
        .map(|i| f(&(c.a + (c.b - c.a) * (i as f64 / 20_000.0))))
        .fold(f64::INFINITY, f64::min)
        - c.radius
}

fn tx90_query(settings: DistanceSettings) -> (RobotModel, Kinematics, DistanceQuery) {
    let model = RobotModel::tx90();
    let kin = Kinematics::new(&model);
    let query = DistanceQuery::new(&model, 32, settings).expect("valid settings");
    (model, kin, query)
}

fn far() -> DistanceSettings {
    DistanceSettings {
        influence_m: 100.0,
        ..DistanceSettings::default()
    }
}

#[test]
fn capsule_pairs_equal_brute_force_and_their_points_and_normals_agree() {
    let (model, mut kin, mut query) = tx90_query(far());
    let mut rng = StdRng::seed_from_u64(1);
    for _ in 0..100 {
        kin.forward(&model, &random_q(&model, &mut rng))
            .expect("valid");
        let human = Capsule {
            a: Vector3::new(
                rng.random_range(0.3..1.2),
                rng.random_range(-0.6..0.6),
                rng.random_range(0.2..1.4),
            ),
            b: Vector3::new(
                rng.random_range(0.3..1.2),
                rng.random_range(-0.6..0.6),
                rng.random_range(0.2..1.4),
            ),
            radius: rng.random_range(0.03..0.12),
        };
        let obstacles = [Obstacle {
            shape: ObstacleShape::Capsule(human),
            kind: ObstacleKind::Human,
        }];
        let pairs = query
            .compute(kin.link_poses(), &obstacles)
            .expect("valid")
            .to_vec();
        let capsules: Vec<(usize, Capsule)> =
            query.robot_capsules().map(|(l, c)| (l, *c)).collect();
        for (link, robot) in capsules {
            let pair = pairs
                .iter()
                .find(|p| p.link == link && p.other == PairOther::Obstacle(0))
                .expect("every pair reported with a 100 m influence");
            let expected = brute_min(&robot, |p| point_capsule(p, &human));
            assert!(
                (pair.distance_m - expected).abs() < 1e-4,
                "{} vs {expected}",
                pair.distance_m
            );
            // Points on the surfaces, joined along the normal by the distance.
            assert!(point_capsule(&pair.p_robot, &robot).abs() < 1e-9);
            assert!(point_capsule(&pair.p_other, &human).abs() < 1e-9);
            assert!((pair.normal.norm() - 1.0).abs() < 1e-12);
            assert!((pair.p_robot - pair.p_other - pair.normal * pair.distance_m).norm() < 1e-9);
        }
    }
}

#[test]
fn table_and_box_distances_equal_brute_force() {
    let (model, mut kin, mut query) = tx90_query(far());
    let mut rng = StdRng::seed_from_u64(2);
    let table = ObstacleShape::HalfSpace {
        point: Vector3::new(0.0, 0.0, 0.0),
        normal: Unit::new_normalize(Vector3::new(0.0, 0.0, 1.0)),
    };
    let pose = Isometry3::from_parts(
        Translation3::new(0.7, 0.3, 0.4),
        UnitQuaternion::from_euler_angles(0.2, -0.1, 0.7),
    );
    let half = Vector3::new(0.15, 0.1, 0.2);
    let cuboid = ObstacleShape::Cuboid {
        base_T_box: pose,
        half_extents: half,
    };
    let obstacles = [
        Obstacle {
            shape: table,
            kind: ObstacleKind::Table,
        },
        Obstacle {
            shape: cuboid,
            kind: ObstacleKind::Static,
        },
    ];
    let mut checked = 0;
    for _ in 0..100 {
        kin.forward(&model, &random_q(&model, &mut rng))
            .expect("valid");
        let pairs = query
            .compute(kin.link_poses(), &obstacles)
            .expect("valid")
            .to_vec();
        let capsules: Vec<(usize, Capsule)> =
            query.robot_capsules().map(|(l, c)| (l, *c)).collect();
        for ((link, robot), exempt) in capsules.into_iter().zip(model.table_exempt_capsules()) {
            let find = |o| {
                pairs
                    .iter()
                    .find(|p| p.link == link && p.other == PairOther::Obstacle(o))
            };
            // The base and the shoulder stand on the table: no pair, whatever the joints.
            if exempt {
                assert!(link < model.height_fixed_links() && find(0).is_none());
                continue;
            }
            let t = find(0).expect("table pair");
            let expected = brute_min(&robot, |p| p.z);
            assert!(
                (t.distance_m - expected).abs() < 1e-9,
                "table {} vs {expected}",
                t.distance_m
            );
            assert_eq!(t.normal, Vector3::z());
            assert!(t.p_other.z.abs() < 1e-12);
            let expected = brute_min(&robot, |p| point_box(p, &pose, &half));
            if expected > 1e-3 {
                let b = find(1).expect("box pair");
                assert!(
                    (b.distance_m - expected).abs() < 1e-4,
                    "box {} vs {expected}",
                    b.distance_m
                );
                assert!(point_box(&b.p_other, &pose, &half) < 1e-6);
                assert!((b.p_robot - b.p_other - b.normal * b.distance_m).norm() < 1e-6);
                checked += 1;
            }
        }
    }
    assert!(checked > 300, "only {checked} separated box pairs");
}

#[test]
fn moving_the_robot_point_along_the_normal_increases_the_distance() {
    // Shift the obstacle by -ε·n: the distance grows by ε (first order) for every pair kind.
    let (model, mut kin, mut query) = tx90_query(far());
    kin.forward(&model, &[0.3, 0.4, 1.3, 0.2, 0.8, 0.0])
        .expect("valid");
    let human = Capsule {
        a: Vector3::new(0.9, -0.3, 0.6),
        b: Vector3::new(0.9, 0.3, 1.0),
        radius: 0.08,
    };
    let obstacles = [Obstacle {
        shape: ObstacleShape::Capsule(human),
        kind: ObstacleKind::Human,
    }];
    let before = query
        .compute(kin.link_poses(), &obstacles)
        .expect("valid")
        .to_vec();
    let eps = 1e-6;
    for pair in before
        .iter()
        .filter(|p| matches!(p.other, PairOther::Obstacle(_)))
    {
        let moved = Capsule {
            a: human.a - pair.normal * eps,
            b: human.b - pair.normal * eps,
            ..human
        };
        let shifted = [Obstacle {
            shape: ObstacleShape::Capsule(moved),
            kind: ObstacleKind::Human,
        }];
        let after = query.compute(kin.link_poses(), &shifted).expect("valid");
        let same = after
            .iter()
            .find(|p| p.link == pair.link && p.other == pair.other)
            .expect("still there");
        assert!(
            ((same.distance_m - pair.distance_m) / eps - 1.0).abs() < 1e-4,
            "link {}",
            pair.link
        );
    }
}

#[test]
fn pairs_beyond_the_influence_distance_are_skipped() {
    let settings = DistanceSettings {
        influence_m: 0.2,
        ..DistanceSettings::default()
    };
    let (model, mut kin, mut query) = tx90_query(settings);
    let mut rng = StdRng::seed_from_u64(3);
    let mut all = DistanceQuery::new(&model, 4, far()).expect("valid");
    for _ in 0..200 {
        kin.forward(&model, &random_q(&model, &mut rng))
            .expect("valid");
        let person = Capsule {
            a: Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                0.0,
            ),
            b: Vector3::new(
                rng.random_range(-1.0..1.0),
                rng.random_range(-1.0..1.0),
                1.8,
            ),
            radius: 0.2,
        };
        let obstacles = [Obstacle {
            shape: ObstacleShape::Capsule(person),
            kind: ObstacleKind::Human,
        }];
        let near = query
            .compute(kin.link_poses(), &obstacles)
            .expect("valid")
            .to_vec();
        let every = all.compute(kin.link_poses(), &obstacles).expect("valid");
        let expected: Vec<_> = every
            .iter()
            .filter(|p| p.distance_m <= 0.2)
            .copied()
            .collect();
        assert_eq!(near, expected);
    }
}

#[test]
fn self_pairs_skip_links_that_touch_by_construction() {
    let (model, mut kin, mut query) = tx90_query(DistanceSettings {
        influence_m: 10.0,
        ..Default::default()
    });
    let pairs: Vec<(usize, usize)> = query.self_pairs().collect();
    assert!(pairs.iter().all(|(a, b)| b - a >= 3), "{pairs:?}");
    assert!(
        pairs.contains(&(0, 5)) && pairs.contains(&(1, 4)),
        "wrist vs base and shoulder"
    );
    // At a configuration folding the wrist back over the base column the pair is reported with
    // a small distance.
    kin.forward(&model, &[0.0, -0.2, 2.5, 0.0, 1.9, 0.0])
        .expect("valid");
    let d = query.compute(kin.link_poses(), &[]).expect("valid");
    let wrist_base = d
        .iter()
        .filter(|p| p.other == PairOther::Link(5) || p.other == PairOther::Link(6))
        .map(|p| p.distance_m)
        .fold(f64::INFINITY, f64::min);
    assert!(wrist_base < 0.3, "{wrist_base}");
    let none = DistanceQuery::new(
        &model,
        4,
        DistanceSettings {
            self_collision: false,
            ..far()
        },
    )
    .expect("valid");
    assert_eq!(none.self_pairs().count(), 0);
}

#[test]
fn bad_input_is_refused() {
    let (model, mut kin, mut query) = tx90_query(DistanceSettings::default());
    kin.forward(&model, &[0.1; 6]).expect("valid");
    let nan = Obstacle {
        shape: ObstacleShape::Capsule(Capsule {
            a: Vector3::new(f64::NAN, 0.0, 0.0),
            b: Vector3::zeros(),
            radius: 0.1,
        }),
        kind: ObstacleKind::Human,
    };
    assert!(matches!(
        query.compute(kin.link_poses(), &[nan]),
        Err(DistanceError::BadObstacle { index: 0, .. })
    ));
    let flat = Obstacle {
        shape: ObstacleShape::Cuboid {
            base_T_box: Isometry3::identity(),
            half_extents: Vector3::new(0.1, 0.0, 0.1),
        },
        kind: ObstacleKind::Static,
    };
    assert!(matches!(
        query.compute(kin.link_poses(), &[flat]),
        Err(DistanceError::BadObstacle { .. })
    ));
    let many = vec![nan; 33];
    assert!(matches!(
        query.compute(kin.link_poses(), &many),
        Err(DistanceError::TooManyObstacles {
            got: 33,
            capacity: 32
        })
    ));
    assert!(matches!(
        query.compute(&kin.link_poses()[..3], &[]),
        Err(DistanceError::WrongLinkCount { .. })
    ));
    assert!(matches!(
        DistanceQuery::new(
            &model,
            4,
            DistanceSettings {
                influence_m: -1.0,
                ..Default::default()
            }
        ),
        Err(DistanceError::BadSetting {
            key: "influence_m",
            ..
        })
    ));
}
