//! Latency of the control tick, as percentiles (a 1 kHz loop cares about the tail, which
//! criterion's mean hides): the distance queries alone (7 robot capsules against one Kinect v2
//! person of 24 capsules and the table), and a full `Controller::step` with the safety filter
//! off and on, while a person stands close enough that the dampers are active.
//!
//! Run with `cargo bench -p uvs-core --bench tick`. Each figure is measured over 20,000 ticks in
//! one process, one after the other, so their ratios are comparable; the absolute values move
//! with the machine's load.

use nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use std::hint::black_box;
use std::time::Instant;
use uvs_core::camera::PinholeCamera;
use uvs_core::controller::{CameraFrame, Controller, ControllerConfig, SkeletonFrame, TickInput};
use uvs_core::distance::{DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, ObstacleShape};
use uvs_core::human::{HumanModel, MAX_SEGMENTS};
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::{Capsule, RobotModel};
use uvs_core::safety::SafetyFilterKind;
use uvs_core::stereo::StereoRig;

#[path = "../tests/common/mod.rs"]
mod common;
use common::person;

const TICKS: usize = 20_000;

fn report(name: &str, mut us: Vec<f64>) -> (f64, f64) {
    us.sort_by(f64::total_cmp);
    let at = |p: f64| us[((us.len() - 1) as f64 * p).round() as usize];
    let (p50, p99) = (at(0.5), at(0.99));
    println!(
        "{name:<42} p50 {p50:>8.2} µs   p99 {p99:>8.2} µs   max {:>8.2} µs",
        at(1.0)
    );
    (p50, p99)
}

fn main() {
    // `cargo bench` passes `--bench`; `cargo test --benches` runs this binary too: keep it short.
    let ticks = if std::env::args().any(|a| a == "--bench") {
        TICKS
    } else {
        200
    };
    let model = RobotModel::tx90();
    let q = [0.1, 0.3, 1.3, 0.1, 1.0, 0.2];

    // Distance queries alone.
    let mut kin = Kinematics::new(&model);
    kin.forward(&model, &q).expect("valid q");
    let human = HumanModel::default();
    let mut capsules = [Capsule {
        a: Vector3::zeros(),
        b: Vector3::zeros(),
        radius: 0.0,
    }; MAX_SEGMENTS];
    let n = human
        .capsules(&person(1.0, 0.0, 1.0), &mut capsules)
        .expect("valid skeleton");
    let mut obstacles = vec![Obstacle {
        shape: ObstacleShape::HalfSpace {
            point: Vector3::zeros(),
            normal: Vector3::z_axis(),
        },
        kind: ObstacleKind::Table,
    }];
    obstacles.extend(capsules[..n].iter().map(|c| Obstacle {
        shape: ObstacleShape::Capsule(*c),
        kind: ObstacleKind::Human,
    }));
    let mut query =
        DistanceQuery::new(&model, obstacles.len(), DistanceSettings::default()).expect("valid");
    let mut times = Vec::with_capacity(ticks);
    for _ in 0..ticks {
        let start = Instant::now();
        black_box(
            query
                .compute(kin.link_poses(), &obstacles)
                .map(|p| p.len())
                .ok(),
        );
        times.push(start.elapsed().as_secs_f64() * 1e6);
    }
    println!(
        "{} robot capsules, {} obstacles ({} human capsules + table), {} pairs reported",
        query.robot_capsules().count(),
        obstacles.len(),
        n,
        query.pairs().len()
    );
    report("distance queries", times);

    // Full controller ticks, target held, a person 0.5 m in front of the flange.
    let cam = PinholeCamera::from_hfov(640, 480, 60f64.to_radians()).expect("camera");
    let rig =
        StereoRig::new(cam, cam, Matrix3::identity(), Vector3::new(-0.2, 0.0, 0.0)).expect("rig");
    let base_T_cam = Isometry3::from_parts(
        Translation3::new(2.1, 0.0, 1.0),
        UnitQuaternion::face_towards(&Vector3::new(-1.0, 0.0, -0.2), &Vector3::z()),
    );
    // The target sits between the arm and the person, so the arm keeps pressing towards the
    // person and the dampers bind.
    let target = Vector3::new(0.75, -0.1, 1.2);
    let facing =
        UnitQuaternion::face_towards(&(base_T_cam.translation.vector - target), &Vector3::z());
    let mut frame = CameraFrame::default();
    for (i, c) in ControllerConfig::default()
        .target_corners
        .iter()
        .enumerate()
    {
        let p_cam = base_T_cam
            .inverse_transform_point(&(target + facing * c).into())
            .coords;
        if let Some(px) = rig.project(&p_cam) {
            frame.target_left[i] = Some(px.left);
            frame.target_right[i] = Some(px.right);
        }
    }
    let skeleton = person(1.1, 0.0, 1.0);
    let people: [&[Vector3<f64>]; 1] = [&skeleton];
    let mut results = Vec::new();
    for kind in [SafetyFilterKind::None, SafetyFilterKind::Qp] {
        let mut config = ControllerConfig {
            fixed_base_T_cam: Some(base_T_cam),
            ..ControllerConfig::default()
        };
        config.safety.kind = kind;
        let mut controller = Controller::new(model.clone(), rig, config).expect("valid config");
        let mut q_now = q.to_vec();
        let mut times = Vec::with_capacity(ticks);
        let mut solved = 0;
        for k in 0..ticks {
            let t = k as f64 * 1e-3;
            let mut seen = frame;
            seen.t_capture_s = (t - 0.033).max(0.0);
            let input = TickInput {
                t_s: t,
                q: &q_now,
                camera: (k % 33 == 0).then_some(&seen),
                skeleton: (k % 33 == 0).then_some(SkeletonFrame {
                    t_capture_s: k as f64 * 1e-3,
                    people: &people,
                }),
            };
            let start = Instant::now();
            let tick = controller.step(&input);
            times.push(start.elapsed().as_secs_f64() * 1e6);
            solved += (tick.diagnostics.filter.iterations > 0) as usize;
            q_now.copy_from_slice(tick.command.expect("a command after a valid reading").q_cmd);
        }
        let name = match kind {
            SafetyFilterKind::None => "controller tick, safety filter none".to_string(),
            SafetyFilterKind::Qp => format!("controller tick, QP filter (solved {solved} ticks)"),
        };
        results.push(report(&name, times));
    }
    println!(
        "QP filter / none, p99: {:.1}x (aims: p99 <= 30 µs without, <= 200 µs with)",
        results[1].1 / results[0].1
    );
}
