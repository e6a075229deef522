//! Benchmarks of the math core: FK, FK + Jacobian, IK (warm and cold), triangulation,
//! registration. Run with `cargo bench -p uvs-core --bench core` (or `make bench`).

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix2, UnitQuaternion, Vector2, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use std::hint::black_box;
use uvs_core::camera::PinholeCamera;
use uvs_core::ik::{IkSettings, IkSolver};
use uvs_core::kinematics::Kinematics;
use uvs_core::registration::rigid_transform;
use uvs_core::robot::RobotModel;
use uvs_core::stereo::StereoRig;
use uvs_core::triangulation::{View, triangulate_linear};

fn random_q(model: &RobotModel, rng: &mut StdRng) -> Vec<f64> {
    model
        .lower_limits()
        .iter()
        .zip(model.upper_limits())
        .map(|(lo, hi)| rng.random_range(*lo..*hi))
        .collect()
}

fn kinematics(c: &mut Criterion) {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut rng = StdRng::seed_from_u64(1);
    let configs: Vec<Vec<f64>> = (0..64).map(|_| random_q(&model, &mut rng)).collect();
    let mut i = 0;
    c.bench_function("fk_tx90", |b| {
        b.iter(|| {
            i = (i + 1) % configs.len();
            kin.forward(&model, black_box(&configs[i])).ok();
            black_box(kin.tip_pose().translation.x)
        })
    });
    c.bench_function("fk_jacobian_tx90", |b| {
        b.iter(|| {
            i = (i + 1) % configs.len();
            kin.forward(&model, black_box(&configs[i])).ok();
            black_box(kin.tip_jacobian(&model)[(0, 0)])
        })
    });
}

fn inverse_kinematics(c: &mut Criterion) {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    let mut ik = IkSolver::new(&model, IkSettings::default()).expect("default settings");
    let mut rng = StdRng::seed_from_u64(2);
    // (target, warm seed: the truth moved by 1 mrad-scale noise as in a control loop, cold seed:
    // within 0.5 rad as in the accuracy test)
    let cases: Vec<_> = (0..256)
        .map(|_| {
            let q = random_q(&model, &mut rng);
            kin.forward(&model, &q).ok();
            let target = *kin.tip_pose();
            let warm: Vec<f64> = q
                .iter()
                .map(|v| v + rng.random_range(-0.01..0.01))
                .collect();
            let cold: Vec<f64> = q.iter().map(|v| v + rng.random_range(-0.5..0.5)).collect();
            (target, warm, cold)
        })
        .collect();
    let mut out = vec![0.0; 6];
    let mut i = 0;
    c.bench_function("ik_tx90_warm", |b| {
        b.iter(|| {
            i = (i + 1) % cases.len();
            let (t, warm, _) = &cases[i];
            black_box(ik.solve(&model, t, warm, &mut out).ok())
        })
    });
    c.bench_function("ik_tx90_cold", |b| {
        b.iter(|| {
            i = (i + 1) % cases.len();
            let (t, _, cold) = &cases[i];
            black_box(ik.solve(&model, t, cold, &mut out).ok())
        })
    });
    let mut qdot = vec![0.0; 6];
    let twist = nalgebra::Vector6::new(0.1, -0.05, 0.02, 0.0, 0.1, 0.0);
    c.bench_function("ik_velocity_step_tx90", |b| {
        b.iter(|| {
            i = (i + 1) % cases.len();
            black_box(
                ik.velocity_step(&model, &cases[i].1, &twist, 1e-3, &mut qdot)
                    .ok(),
            )
        })
    });
}

fn triangulation(c: &mut Criterion) {
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("valid camera");
    let rig = StereoRig::new(
        cam,
        cam,
        nalgebra::Matrix3::identity(),
        Vector3::new(-0.2, 0.0, 0.0),
    )
    .expect("valid rig");
    let (pl, pr) = rig.projection_matrices();
    let mut rng = StdRng::seed_from_u64(3);
    let points: Vec<Vector3<f64>> = (0..4)
        .map(|_| {
            Vector3::new(
                rng.random_range(-0.3..0.3),
                rng.random_range(-0.2..0.2),
                rng.random_range(1.5..2.0),
            )
        })
        .collect();
    let pixels: Vec<(Vector2<f64>, Vector2<f64>)> = points
        .iter()
        .filter_map(|p| rig.project(p).map(|s| (s.left, s.right)))
        .collect();
    let cov = Matrix2::identity() * 0.09;
    let mut group = c.benchmark_group("triangulate");
    for n in [1usize, 4] {
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |b, &n| {
            b.iter(|| {
                for (l, r) in &pixels[..n] {
                    let views = [
                        View {
                            p: pl,
                            pixel: *l,
                            cov,
                        },
                        View {
                            p: pr,
                            pixel: *r,
                            cov,
                        },
                    ];
                    black_box(triangulate_linear(black_box(&views)).ok());
                }
            })
        });
    }
    group.finish();
}

fn registration(c: &mut Criterion) {
    let mut rng = StdRng::seed_from_u64(4);
    let r = UnitQuaternion::from_euler_angles(0.3, -0.2, 1.1);
    let t = Vector3::new(0.4, -0.1, 1.2);
    let mut group = c.benchmark_group("register");
    for n in [10usize, 100, 1000] {
        let a: Vec<Vector3<f64>> = (0..n)
            .map(|_| Vector3::from_fn(|_, _| rng.random_range(-0.2..0.2)))
            .collect();
        let b: Vec<Vector3<f64>> = a.iter().map(|p| r * p + t).collect();
        group.bench_with_input(BenchmarkId::from_parameter(n), &n, |bench, _| {
            bench.iter(|| black_box(rigid_transform(black_box(&a), black_box(&b)).ok()))
        });
    }
    group.finish();
}

criterion_group!(
    benches,
    kinematics,
    inverse_kinematics,
    triangulation,
    registration
);
criterion_main!(benches);
