//! The rapier world: dynamics, motors, limits, contacts and the URDF → rapier construction.

use nalgebra::{Point3, Vector3};
use std::time::Instant;
use uvs_core::kinematics::Kinematics;
use uvs_core::robot::{Capsule, RobotModel};
use uvs_sim::episode::EpisodeOptions;
use uvs_sim::world::{ContactOther, World, WorldConfig, WorldError};

/// A bent working pose: shoulder forward, elbow bent, wrist bent. Gravity loads every joint.
const BENT: [f64; 6] = [0.3, 0.6, 1.2, 0.2, 0.8, 0.1];

fn world_at(q0: &[f64], gravity: bool) -> (RobotModel, World) {
    let model = RobotModel::tx90();
    let config = WorldConfig {
        q0: q0.to_vec(),
        gravity: if gravity { [0.0, 0.0, -9.81] } else { [0.0; 3] },
        ..WorldConfig::default()
    };
    let world = World::new(&model, config).expect("valid world");
    (model, world)
}

fn max_err(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Hold `BENT` for 1.5 s; the steady-state error.
fn settle_error(gravity: bool) -> f64 {
    let (_, mut world) = world_at(&BENT, gravity);
    world.set_command(&BENT);
    for _ in 0..1500 {
        world.step();
    }
    max_err(world.q(), &BENT)
}

#[test]
fn arm_sags_under_gravity_and_holds_without_it() {
    let with = settle_error(true);
    let without = settle_error(false);
    eprintln!(
        "steady-state error at BENT: gravity on {with:.3e} rad, gravity off {without:.3e} rad"
    );
    assert!(with < 0.01, "sag {with} rad too large");
    assert!(
        with > 1e-4,
        "no sag ({with} rad): the dynamics are not real"
    );
    assert!(without < 1e-5, "error {without} rad without gravity");
    assert!(with > 100.0 * without);
}

#[test]
fn sinusoid_is_tracked_with_a_lag() {
    let (_, mut world) = world_at(&BENT, true);
    let mut cmd = BENT;
    let mut worst: f64 = 0.0;
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        for (j, c) in cmd.iter_mut().enumerate() {
            *c = BENT[j] + 0.2 * (2.0 * std::f64::consts::PI * 0.5 * t).sin();
        }
        world.set_command(&cmd);
        world.step();
        // Adjacent links overlap by construction; they must not be reported.
        assert!(world.contacts().is_empty(), "{:?}", world.contacts());
        if k > 100 {
            worst = worst.max(max_err(world.q(), &cmd));
        }
    }
    eprintln!("sinusoid (0.2 rad, 0.5 Hz, all joints): max tracking error {worst:.3e} rad");
    assert!(worst > 1e-4, "no lag at all ({worst})");
    assert!(worst < 0.05, "tracking error {worst} rad");
}

/// The episode's cheap physics (one 1 ms step per tick, one solver iteration) follows the
/// kind of command the controller sends (every joint at up to 1.5 rad/s and 7.6 rad/s²) as a
/// world stepped 16 × 4 times finer does, to within 2 mrad; the lag itself is ten times that.
#[test]
fn the_episode_physics_follows_commands_like_a_fine_stepped_world() {
    let model = RobotModel::tx90();
    let run = |substeps: usize, solver_iterations: usize| {
        let config = WorldConfig {
            q0: BENT.to_vec(),
            substeps,
            solver_iterations,
            ..WorldConfig::default()
        };
        let mut world = World::new(&model, config).expect("valid world");
        let mut cmd = BENT;
        let mut out = Vec::with_capacity(2000);
        for k in 0..2000 {
            let t = k as f64 * 1e-3;
            for (j, c) in cmd.iter_mut().enumerate() {
                *c = BENT[j] + 0.3 * (2.0 * std::f64::consts::PI * 0.8 * t).sin();
            }
            world.set_command(&cmd);
            world.step();
            out.push((world.q().to_vec(), cmd));
        }
        out
    };
    let episode = EpisodeOptions::default().world;
    let cheap = run(episode.substeps, episode.solver_iterations);
    let fine = run(16, 4);
    let (mut gap, mut lag): (f64, f64) = (0.0, 0.0);
    for ((q, cmd), (q_fine, _)) in cheap.iter().zip(&fine) {
        gap = gap.max(max_err(q, q_fine));
        lag = lag.max(max_err(q_fine, cmd));
    }
    eprintln!(
        "episode physics vs 16 × 4: largest difference {:.2} mrad; lag behind the command {:.1} mrad",
        gap * 1e3,
        lag * 1e3
    );
    assert!(gap < 2e-3, "{gap} rad from the fine-stepped world");
    assert!(lag > 10.0 * gap, "lag {lag} rad");
}

#[test]
fn motors_keep_working_after_a_pause() {
    let (_, mut world) = world_at(&BENT, true);
    world.set_command(&BENT);
    for _ in 0..2000 {
        world.step();
    }
    let mut moved = BENT;
    moved[0] += 0.5;
    moved[1] -= 0.2;
    moved[5] += 0.5;
    world.set_command(&moved);
    for _ in 0..1500 {
        world.step();
    }
    let err = max_err(world.q(), &moved);
    eprintln!("after a 2 s pause and a new command: error {err:.3e} rad");
    assert!(
        err < 0.01,
        "the arm did not follow after a pause: error {err}"
    );
}

#[test]
fn joint_limits_hold_when_commanded_beyond() {
    let model = RobotModel::tx90();
    let (lo, hi) = (model.lower_limits().to_vec(), model.upper_limits().to_vec());
    let (_, mut world) = world_at(&BENT, true);
    let mut worst_excess: f64 = f64::NEG_INFINITY;
    let mut closest = [f64::INFINITY; 6];
    // Joints 1, 4, 5, 6 to their upper limits, joint 3 to its lower one, shoulder kept.
    let beyond = [
        hi[0] + 1.0,
        BENT[1],
        lo[2] - 1.0,
        hi[3] + 1.0,
        hi[4] + 1.0,
        hi[5] + 1.0,
    ];
    world.set_command(&beyond);
    for _ in 0..2500 {
        world.step();
        for (j, q) in world.q().iter().enumerate() {
            let excess = (q - hi[j]).max(lo[j] - q);
            worst_excess = worst_excess.max(excess);
            closest[j] = closest[j].min(-excess);
        }
    }
    eprintln!(
        "commanded 1 rad beyond the limits: worst excess {worst_excess:.3e} rad, final q {:?}",
        world.q()
    );
    assert!(
        worst_excess <= 0.0,
        "a joint exceeded its limit by {worst_excess} rad"
    );
    // The driven joints did reach their limits.
    for j in [0, 2, 3, 4, 5] {
        assert!(
            closest[j] < 0.02,
            "joint {j} stayed {} rad from its limit",
            closest[j]
        );
    }
}

#[test]
fn human_capsule_through_the_forearm_is_a_contact_naming_the_link() {
    let (model, mut world) = world_at(&BENT, true);
    let forearm = model.link_index("link_4").expect("forearm");
    let mut kin = Kinematics::new(&model);
    kin.forward(&model, &BENT).expect("fk");
    let cap = model.links()[forearm].capsules[0];
    let mid = kin.link_poses()[forearm] * Point3::from(0.5 * (cap.a + cap.b));
    world.set_command(&BENT);
    let mut hits = Vec::new();
    for k in 0..1000 {
        // A vertical forearm-of-a-person capsule sweeping along y through the robot's forearm.
        let y = -0.6 + 1.2 * k as f64 / 1000.0;
        let c = mid.coords + Vector3::new(0.0, y, 0.0);
        let human = Capsule {
            a: c - Vector3::new(0.0, 0.0, 0.15),
            b: c + Vector3::new(0.0, 0.0, 0.15),
            radius: 0.05,
        };
        world.set_human_capsules(&[human]);
        world.step();
        hits.extend(
            world
                .contacts()
                .iter()
                .filter(|e| e.other == ContactOther::Human(0))
                .copied(),
        );
    }
    let deepest = hits.iter().map(|e| e.depth_m).fold(0.0, f64::max);
    let links: std::collections::BTreeSet<usize> = hits.iter().map(|e| e.link).collect();
    eprintln!(
        "human sweep: {} contact-ticks, links {links:?}, {} starts, deepest {deepest:.3e} m",
        hits.len(),
        hits.iter().filter(|e| e.started).count()
    );
    assert!(
        hits.iter().any(|e| e.link == forearm && e.started),
        "no contact with the forearm (link {forearm}) recorded"
    );
    assert!(hits.iter().all(|e| e.time_s > 0.0 && e.depth_m >= 0.0));
}

#[test]
fn table_contact_only_when_the_flange_is_driven_down() {
    let (_, mut world) = world_at(&BENT, true);
    world.set_command(&BENT);
    for _ in 0..500 {
        world.step();
        assert!(
            world.contacts().is_empty(),
            "contacts in a normal pose: {:?}",
            world.contacts()
        );
    }
    // Upper arm forward to horizontal, forearm straight down, wrist straight: the flange goes
    // below the table top.
    let down = [0.0, 1.5, 1.6, 0.0, 0.0, 0.0];
    let mut table_hits = Vec::new();
    for k in 0..2000 {
        let s = (k as f64 / 1000.0).min(1.0);
        let cmd: Vec<f64> = BENT
            .iter()
            .zip(&down)
            .map(|(a, b)| a + s * (b - a))
            .collect();
        world.set_command(&cmd);
        world.step();
        table_hits.extend(
            world
                .contacts()
                .iter()
                .filter(|e| e.other == ContactOther::Table)
                .copied(),
        );
    }
    let links: std::collections::BTreeSet<usize> = table_hits.iter().map(|e| e.link).collect();
    let deepest = table_hits.iter().map(|e| e.depth_m).fold(0.0, f64::max);
    let first = table_hits.first().map(|e| e.time_s);
    eprintln!(
        "driven down: table contacts on links {links:?}, first at {first:?} s, deepest {deepest:.3e} m, final q {:?}",
        world.q()
    );
    assert!(!table_hits.is_empty(), "no table contact");
    assert!(links.iter().all(|&l| l >= 4), "unexpected links {links:?}");
}

#[test]
fn world_link_poses_match_uvs_core_fk() {
    let (model, mut world) = world_at(&BENT, true);
    let mut kin = Kinematics::new(&model);
    let mut worst_t: f64 = 0.0;
    let mut worst_r: f64 = 0.0;
    let mut check = |world: &World| {
        kin.forward(&model, world.q()).expect("fk");
        for (a, b) in kin.link_poses().iter().zip(world.link_poses()) {
            worst_t = worst_t.max((a.translation.vector - b.translation.vector).norm());
            worst_r = worst_r.max(a.rotation.angle_to(&b.rotation));
        }
    };
    check(&world);
    // Moving, under gravity, through varied configurations.
    for k in 0..1200 {
        let t = k as f64 * 1e-3;
        let cmd: Vec<f64> = BENT
            .iter()
            .enumerate()
            .map(|(j, q)| q + 0.6 * (2.0 * t + j as f64).sin())
            .collect();
        world.set_command(&cmd);
        world.step();
        if k % 100 == 0 {
            check(&world);
        }
    }
    eprintln!("FK vs world link poses: {worst_t:.3e} m, {worst_r:.3e} rad");
    assert!(worst_t < 1e-6, "translation mismatch {worst_t} m");
    assert!(worst_r < 1e-6, "rotation mismatch {worst_r} rad");
    assert_eq!(world.link_poses().len(), model.links().len());
}

#[test]
fn config_is_validated_and_parsed_from_toml() {
    let model = RobotModel::tx90();
    let bad = WorldConfig {
        substeps: 0,
        ..WorldConfig::default()
    };
    assert!(matches!(
        World::new(&model, bad),
        Err(WorldError::BadSetting {
            key: "substeps",
            ..
        })
    ));
    let no_iterations = WorldConfig {
        solver_iterations: 0,
        ..WorldConfig::default()
    };
    assert!(matches!(
        World::new(&model, no_iterations),
        Err(WorldError::BadSetting {
            key: "solver_iterations",
            ..
        })
    ));
    let short_q0 = WorldConfig {
        q0: vec![0.0; 3],
        ..WorldConfig::default()
    };
    assert!(matches!(
        World::new(&model, short_q0),
        Err(WorldError::BadSetting { key: "q0", .. })
    ));
    let parsed: WorldConfig =
        toml::from_str("substeps = 2\nsolver_iterations = 3\nmotor_stiffness = 5e3").expect("toml");
    assert_eq!((parsed.substeps, parsed.solver_iterations), (2, 3));
    assert_eq!(parsed.motor_damping, WorldConfig::default().motor_damping);
    assert!(toml::from_str::<WorldConfig>("substep = 2").is_err());
    // Bad commands are refused and leave the command unchanged.
    let (_, mut world) = world_at(&BENT, true);
    assert!(!world.set_command(&[f64::NAN; 6]));
    assert!(!world.set_command(&[0.0; 5]));
    assert_eq!(world.command(), &BENT);
}

#[test]
fn bench_physics_step() {
    let (_, mut world) = world_at(&BENT, true);
    let substeps = world.config().substeps;
    let ticks = 2000;
    let start = Instant::now();
    for k in 0..ticks {
        let t = k as f64 * 1e-3;
        let cmd: Vec<f64> = BENT.iter().map(|q| q + 0.2 * t.sin()).collect();
        world.set_command(&cmd);
        world.step();
    }
    let per_tick = start.elapsed().as_secs_f64() / ticks as f64;
    eprintln!(
        "world.step: {:.1} µs per 1 ms tick ({substeps} substeps, {:.1} µs per rapier step)",
        per_tick * 1e6,
        per_tick * 1e6 / substeps as f64
    );
}

#[test]
fn folding_the_arm_onto_itself_is_a_self_contact() {
    let (_, mut world) = world_at(&BENT, true);
    // Upper arm forward and level, elbow folded back: the wrist comes down onto the base and
    // the shoulder housing.
    let folded = [0.0, 1.5, 2.5, 0.0, 0.0, 0.0];
    let mut pairs = std::collections::BTreeSet::new();
    for k in 0..2000 {
        let s = (k as f64 / 1000.0).min(1.0);
        let cmd: Vec<f64> = BENT
            .iter()
            .zip(&folded)
            .map(|(a, b)| a + s * (b - a))
            .collect();
        world.set_command(&cmd);
        world.step();
        for e in world.contacts() {
            if let ContactOther::Link(j) = e.other {
                pairs.insert((e.link, j));
            }
        }
    }
    eprintln!(
        "folded: self-contact pairs {pairs:?}, final q {:?}",
        world.q()
    );
    assert!(!pairs.is_empty(), "no self contact when folded");
    assert!(
        pairs.iter().all(|(i, j)| j - i >= 3),
        "adjacent pair reported: {pairs:?}"
    );
}
