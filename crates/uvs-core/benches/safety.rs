//! Benchmark of one safety-filter tick on the TX90 with 0, 4 and 16 damper rows, every damper
//! row violated by the desired command (so the solver runs; with 0 rows the exact shortcut
//! runs), solved by the active-set method (the default) and by clarabel, side by side.
//! Run with `cargo bench -p uvs-core --bench safety`.

// criterion_group! generates an undocumented function.
#![allow(missing_docs)]

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use nalgebra::{Matrix6xX, Vector3};
use rand::{Rng, SeedableRng, rngs::StdRng};
use std::hint::black_box;
use uvs_core::distance::{Obstacle, ObstacleKind, ObstacleShape, PairDistance, PairOther};
use uvs_core::kinematics::{Kinematics, transform_point};
use uvs_core::robot::{Capsule, RobotModel};
use uvs_core::safety::{
    FilterInput, FilterStatus, QpSolver, SafetyFilter, SafetyFilterConfig, static_obstacles,
};

const Q: [f64; 6] = [0.2, 0.3, 1.4, 0.3, 0.9, -0.2];
const DT: f64 = 1e-3;

/// `count` pairs on links 2–6 whose distance the desired command `des` would shrink faster than
/// the damper allows (they sit 0.1 mm outside `d_s`); `q̇ = 0` satisfies them all.
fn binding_pairs(
    model: &RobotModel,
    kin: &Kinematics,
    des: &[f64],
    count: usize,
    d_s: f64,
) -> Vec<PairDistance> {
    let mut rng = StdRng::seed_from_u64(21);
    let mut jac = Matrix6xX::zeros(model.dof());
    let mut pairs = Vec::new();
    while pairs.len() < count {
        let link = 2 + pairs.len() % 5;
        let p_link = Vector3::new(
            rng.random_range(-0.08..0.08),
            rng.random_range(-0.08..0.08),
            rng.random_range(-0.05..0.2),
        );
        kin.point_jacobian(model, link, &p_link, &mut jac)
            .expect("valid link");
        let v = jac.fixed_rows::<3>(0) * nalgebra::DVector::from_row_slice(des);
        let v = Vector3::new(v[0], v[1], v[2]);
        if v.norm() < 1e-3 {
            continue;
        }
        let tilt = Vector3::new(
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
            rng.random_range(-0.3..0.3),
        );
        let normal = (-v.normalize() + tilt).normalize();
        let distance_m = d_s + 1e-4;
        let p_robot = transform_point(&kin.link_poses()[link], &p_link);
        pairs.push(PairDistance {
            link,
            other: PairOther::Obstacle(0),
            distance_m,
            p_robot,
            p_other: p_robot - normal * distance_m,
            normal,
        });
    }
    pairs
}

fn filter_tick(c: &mut Criterion) {
    let model = RobotModel::tx90();
    let mut kin = Kinematics::new(&model);
    kin.forward(&model, &Q).expect("valid q");
    let cfg = SafetyFilterConfig::default();
    let obstacles = [Obstacle {
        shape: ObstacleShape::Capsule(Capsule {
            a: Vector3::zeros(),
            b: Vector3::zeros(),
            radius: 0.0,
        }),
        kind: ObstacleKind::Static,
    }];
    let prev = [0.0; 6];
    // Inside the acceleration bound (a_max·dt = 0.01 rad/s), so only the dampers bind.
    let des = [0.008, -0.006, 0.009, 0.004, 0.008, -0.005];
    let mut out = [0.0; 6];
    let mut group = c.benchmark_group("safety_filter");
    for (count, solver) in [
        (0usize, QpSolver::ActiveSet),
        (4, QpSolver::ActiveSet),
        (16, QpSolver::ActiveSet),
        (4, QpSolver::Clarabel),
        (16, QpSolver::Clarabel),
    ] {
        let mut filter =
            SafetyFilter::new(&model, SafetyFilterConfig { solver, ..cfg }).expect("valid config");
        let name = match solver {
            QpSolver::ActiveSet => format!("{count}"),
            QpSolver::Clarabel => format!("{count}-clarabel"),
        };
        let pairs = binding_pairs(&model, &kin, &des, count, cfg.static_obstacle.security_m);
        let input = FilterInput {
            q: &Q,
            measured: None,
            qdot_prev: &prev,
            qdot_desired: &des,
            pairs: &pairs,
            obstacles: &obstacles,
            dt: DT,
        };
        let report = filter
            .filter(&model, &kin, &input, static_obstacles, &mut out)
            .expect("valid input");
        let expected = if count == 0 {
            FilterStatus::Passed
        } else {
            FilterStatus::Filtered
        };
        assert_eq!(report.status, expected, "{report:?}");
        assert_eq!(report.active_dampers, count);
        println!(
            "safety_filter/{name}: {} damper rows, {} solver steps or iterations",
            report.active_dampers, report.iterations
        );
        group.bench_with_input(BenchmarkId::from_parameter(&name), &count, |b, _| {
            b.iter(|| {
                black_box(
                    filter
                        .filter(&model, &kin, black_box(&input), static_obstacles, &mut out)
                        .ok(),
                )
            })
        });
    }
    group.finish();
}

criterion_group!(benches, filter_tick);
criterion_main!(benches);
