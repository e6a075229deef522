//! The controller in closed loop on the kinematic TX90 (q follows the command exactly), seen
//! by a simulated stereo rig at 30 Hz with one frame of latency and 0.3 px noise: the target
//! dips below the table, runs out of reach, comes to the base; a person's arm sweeps through
//! the robot; a target circles at 0.25 m/s; and the whole uncalibrated start. Each with the QP
//! filter and, where the comparison is the point, without it.
//!
//! Graded by an independent computation: the distances of the arm at its (exactly followed)
//! configuration to the true person capsules, the table and itself come from the tests' own
//! oracle (`common::oracle`: closed form for the table, convex search for capsule pairs), not
//! from the controller's diagnostics or uvs-core's distance query.

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector2, Vector3};
use rand::{SeedableRng, rngs::StdRng};
use rand_distr::{Distribution, Normal};
use uvs_core::controller::{
    CalibrationStall, CameraFrame, Controller, ControllerConfig, Mode, STALL_AFTER_S,
    SkeletonFrame, TickInput,
};
use uvs_core::human::SkeletonLayout;
use uvs_core::robot::RobotModel;
use uvs_core::safety::SafetyFilterKind;
use uvs_core::stereo::StereoRig;

mod common;
use common::{base_T_cam, oracle, person, rig};

const DT: f64 = 0.001;
const FRAME_TICKS: usize = 33;

/// What a run measured (distances and the flange from the oracle, at the arm's true q).
#[derive(Debug, Default)]
struct Record {
    min_table_m: f64,
    min_human_m: f64,
    min_self_m: f64,
    min_abs_q3: f64,
    max_speed_ratio: f64,
    max_accel_radps2: f64,
    /// Largest acceleration on ticks where the filter widened the bound to brake harder.
    max_emergency_accel_radps2: f64,
    limit_violations: usize,
    /// Flange–target distance (m) per tick in Tracking mode after `settle_s`.
    tracking: Vec<f64>,
    modes: Vec<Mode>,
    flange_min_radius_m: f64,
    faults: usize,
    /// Largest |q_cmd − q| over the joints and ticks (rad).
    max_following_error_rad: f64,
    /// The first tick reporting a calibration stall, and the stall.
    first_stall: Option<(f64, CalibrationStall)>,
}

struct Sim {
    ctrl: Controller,
    model: RobotModel,
    rig: StereoRig,
    truth: Isometry3<f64>,
    noise: Normal<f64>,
    rng: StdRng,
    q: Vec<f64>,
    qdot_prev: Vec<f64>,
    /// From this time (s) on, this joint no longer follows its command (a motor at its effort
    /// limit); the others still follow exactly.
    stall: Option<(usize, f64)>,
    /// The end-effector marker is out of sight in this time interval (s).
    hide_marker: Option<(f64, f64)>,
}

fn start_q() -> Vec<f64> {
    vec![0.0, 0.2, 1.5, 0.0, 1.2, 0.0]
}

impl Sim {
    fn new(mut config: ControllerConfig, seed: u64) -> Self {
        // The targets here are free points, not markers in a hand: track them directly.
        config.tracking_standoff_m = 0.0;
        let model = RobotModel::tx90();
        Self {
            ctrl: Controller::new(model.clone(), rig(), config).expect("valid config"),
            model,
            rig: rig(),
            truth: base_T_cam(),
            noise: Normal::new(0.0, 0.3).expect("valid"),
            rng: StdRng::seed_from_u64(seed),
            q: start_q(),
            qdot_prev: vec![0.0; 6],
            stall: None,
            hide_marker: None,
        }
    }

    fn pixels(&mut self, p_base: &Vector3<f64>) -> (Option<Vector2<f64>>, Option<Vector2<f64>>) {
        let p_cam = (self.truth.inverse() * Point3::from(*p_base)).coords;
        let Some(px) = self.rig.project(&p_cam) else {
            return (None, None);
        };
        let mut n = || {
            Vector2::new(
                self.noise.sample(&mut self.rng),
                self.noise.sample(&mut self.rng),
            )
        };
        let (l, r) = (px.left + n(), px.right + n());
        (
            self.rig.left().contains(&l).then_some(l),
            self.rig.right().contains(&r).then_some(r),
        )
    }

    /// Run for `seconds`: `target(t)` in base (None = not shown), `people(t)` skeletons.
    fn run(
        &mut self,
        seconds: f64,
        settle_s: f64,
        target: impl Fn(f64) -> Option<Vector3<f64>>,
        people: impl Fn(f64) -> Vec<Vec<Vector3<f64>>>,
    ) -> Record {
        let mut rec = Record {
            min_table_m: f64::INFINITY,
            min_human_m: f64::INFINITY,
            min_self_m: f64::INFINITY,
            min_abs_q3: f64::INFINITY,
            flange_min_radius_m: f64::INFINITY,
            ..Record::default()
        };
        let corners = ControllerConfig::default().target_corners;
        let marker = ControllerConfig::default()
            .ee_marker
            .points_flange()
            .to_vec();
        let ticks = (seconds / DT).round() as usize;
        let mut kin = uvs_core::kinematics::Kinematics::new(&self.model);
        let mut past_q: Vec<Vec<f64>> = Vec::new();
        for k in 0..ticks {
            let t = k as f64 * DT;
            past_q.push(self.q.clone());
            let mut frame = CameraFrame::default();
            let camera = if k % FRAME_TICKS == 0 && k >= FRAME_TICKS {
                // One frame of latency: the image was taken FRAME_TICKS ago.
                let t_capture = t - FRAME_TICKS as f64 * DT;
                frame.t_capture_s = t_capture;
                if let Some(p) = target(t_capture) {
                    // The target marker faces the cameras.
                    let facing = UnitQuaternion::face_towards(
                        &(self.truth.translation.vector - p),
                        &Vector3::z(),
                    );
                    for (i, c) in corners.iter().enumerate() {
                        let (l, r) = self.pixels(&(p + facing * c));
                        frame.target_left[i] = l;
                        frame.target_right[i] = r;
                    }
                }
                kin.forward(&self.model, &past_q[k - FRAME_TICKS])
                    .expect("valid");
                let flange = *kin.tip_pose();
                let hidden = self
                    .hide_marker
                    .is_some_and(|(from, to)| (from..to).contains(&t_capture));
                for (i, m) in marker.iter().enumerate().filter(|_| !hidden) {
                    let (l, r) = self.pixels(&(flange * Point3::from(*m)).coords);
                    frame.marker_left[i] = l;
                    frame.marker_right[i] = r;
                }
                Some(frame)
            } else {
                None
            };
            let skeletons = people(t);
            let refs: Vec<&[Vector3<f64>]> = skeletons.iter().map(|s| s.as_slice()).collect();
            // The truth of this tick, before the step: the arm where it is, the person where
            // they are.
            let mut bodies = Vec::new();
            for s in &skeletons {
                let mut out = [uvs_core::robot::Capsule {
                    a: Vector3::zeros(),
                    b: Vector3::zeros(),
                    radius: 0.0,
                }; uvs_core::human::MAX_SEGMENTS];
                let n = uvs_core::human::HumanModel::default()
                    .capsules(s, &mut out)
                    .expect("a whole skeleton");
                bodies.extend_from_slice(&out[..n]);
            }
            let config = self.ctrl.config();
            let truth = oracle::truth(
                &self.model,
                &self.q,
                config.table_height_m,
                config.table_ignored_links,
                config.distance.self_min_joint_gap,
                &bodies,
            );
            kin.forward(&self.model, &self.q).expect("valid");
            let flange_true = kin.tip_pose().translation.vector;
            let skeleton = (k % FRAME_TICKS == 0).then_some(SkeletonFrame {
                t_capture_s: t,
                people: &refs,
            });
            let tick = self.ctrl.step(&TickInput {
                t_s: t,
                q: &self.q,
                camera: camera.as_ref(),
                skeleton,
            });
            let d = *tick.diagnostics;
            let command = tick.command.expect("a command after a valid reading");
            let q_cmd = command.q_cmd.to_vec();
            let qdot = command.qdot_cmd.to_vec();
            assert!(
                q_cmd.iter().chain(&qdot).all(|v| v.is_finite()),
                "NaN command at {t}"
            );
            rec.faults += d.fault.is_some() as usize;
            rec.modes.push(d.mode);
            if rec.first_stall.is_none()
                && let Some(stall) = d.calibration_stall
            {
                rec.first_stall = Some((t, stall));
            }
            rec.min_table_m = rec.min_table_m.min(truth.table_m);
            rec.min_human_m = rec.min_human_m.min(truth.human_m);
            rec.min_self_m = rec.min_self_m.min(truth.self_m);
            rec.min_abs_q3 = rec.min_abs_q3.min(self.q[2].abs());
            let flange = flange_true;
            rec.flange_min_radius_m = rec.flange_min_radius_m.min(flange.xy().norm());
            for j in 0..6 {
                let ratio = qdot[j].abs() / self.model.velocity_limits()[j];
                rec.max_speed_ratio = rec.max_speed_ratio.max(ratio);
                let accel = (qdot[j] - self.qdot_prev[j]).abs() / DT;
                if d.filter.relaxed_acceleration {
                    rec.max_emergency_accel_radps2 = rec.max_emergency_accel_radps2.max(accel);
                } else {
                    rec.max_accel_radps2 = rec.max_accel_radps2.max(accel);
                }
                if q_cmd[j] < self.model.lower_limits()[j] - 1e-12
                    || q_cmd[j] > self.model.upper_limits()[j] + 1e-12
                {
                    rec.limit_violations += 1;
                }
            }
            if t >= settle_s
                && d.mode == Mode::Tracking
                && let Some(p) = target(t)
            {
                rec.tracking.push((flange - p).norm());
            }
            self.qdot_prev = qdot;
            for (j, (q, c)) in self.q.iter_mut().zip(&q_cmd).enumerate() {
                // The kinematic robot follows exactly, but for a stalled joint.
                if !self
                    .stall
                    .is_some_and(|(joint, from)| joint == j && t >= from)
                {
                    *q = *c;
                }
                rec.max_following_error_rad = rec.max_following_error_rad.max((c - *q).abs());
            }
        }
        rec
    }
}

/// A frame in which the rig at its true pose sees the target marker centred at `target`
/// (base frame), noise-free.
fn target_frame(t: f64, target: &Vector3<f64>) -> CameraFrame {
    let (truth, rig) = (base_T_cam(), rig());
    let mut frame = CameraFrame {
        t_capture_s: t,
        ..CameraFrame::default()
    };
    for (i, c) in ControllerConfig::default()
        .target_corners
        .iter()
        .enumerate()
    {
        let p_cam = truth.inverse() * Point3::from(target + c);
        if let Some(px) = rig.project(&p_cam.coords) {
            frame.target_left[i] = Some(px.left);
            frame.target_right[i] = Some(px.right);
        }
    }
    frame
}

fn calibrated(kind: SafetyFilterKind) -> ControllerConfig {
    let mut c = ControllerConfig {
        fixed_base_T_cam: Some(base_T_cam()),
        ..ControllerConfig::default()
    };
    c.safety.kind = kind;
    c
}

fn no_people(_: f64) -> Vec<Vec<Vector3<f64>>> {
    Vec::new()
}

fn assert_limits(rec: &Record, accel_limit: f64) {
    assert_eq!(rec.limit_violations, 0, "joint position limits");
    assert!(
        rec.max_speed_ratio <= 1.0 + 1e-9,
        "speed ratio {}",
        rec.max_speed_ratio
    );
    assert!(
        rec.max_accel_radps2 <= accel_limit * (1.0 + 1e-6) + 1e-6,
        "acceleration {}",
        rec.max_accel_radps2
    );
    let emergency = accel_limit * uvs_core::safety::EMERGENCY_ACCELERATION_FACTOR;
    assert!(
        rec.max_emergency_accel_radps2 <= emergency * (1.0 + 1e-6) + 1e-6,
        "emergency braking {}",
        rec.max_emergency_accel_radps2
    );
    assert_eq!(rec.faults, 0);
}

/// A path through the scenarios of the issue: below the table, out of reach, at the base.
fn dip_below_table(t: f64) -> Option<Vector3<f64>> {
    let z = 0.6 - 0.35 * (t / 2.0).min(2.0); // down to −0.1 m, 0.1 m under the table top
    Some(Vector3::new(0.6, 0.1, z))
}

#[test]
fn table_dip_keeps_clear_of_the_table_with_the_qp() {
    let accel = ControllerConfig::default()
        .safety
        .joint_acceleration_limit_radps2;
    let qp =
        Sim::new(calibrated(SafetyFilterKind::Qp), 1).run(6.0, 1.0, dip_below_table, no_people);
    let none =
        Sim::new(calibrated(SafetyFilterKind::None), 1).run(6.0, 1.0, dip_below_table, no_people);
    let ds = ControllerConfig::default().safety.table.security_m;
    eprintln!(
        "target 0.1 m under the table: min clearance with the QP {:.4} m (d_s {ds}), without {:.4} m",
        qp.min_table_m, none.min_table_m
    );
    assert!(qp.min_table_m >= ds - 1e-4, "{}", qp.min_table_m);
    assert_limits(&qp, accel);
    assert!(qp.modes.iter().skip(100).all(|m| *m == Mode::Tracking));
    // The README's comparison: here the table's potential field alone (the paper's controller,
    // no filter) holds the arm above the table's security distance too; the QP's row is the
    // guarantee for harder cases (the `stress` scenario), not what acts here.
    assert!(
        none.min_table_m >= ds - 1e-4,
        "without the filter: {}",
        none.min_table_m
    );
}

/// A person 0.9 m in front of the robot raises the right arm through the arm's space while
/// walking sideways at 0.3 m/s.
fn sweeping_person(t: f64) -> Vec<Vec<Vector3<f64>>> {
    let y = -0.8 + 0.3 * t;
    let reach = (t / 2.0).min(1.0);
    vec![person(0.90, y, reach)]
}

fn hold_target(_: f64) -> Option<Vector3<f64>> {
    Some(Vector3::new(0.65, 0.0, 0.9))
}

#[test]
fn a_sweeping_arm_is_avoided_with_the_qp_and_hit_without() {
    let accel = ControllerConfig::default()
        .safety
        .joint_acceleration_limit_radps2;
    let mut qp_cfg = calibrated(SafetyFilterKind::Qp);
    qp_cfg.human.clone_from(
        &uvs_core::human::HumanModel::new(SkeletonLayout::KinectV2, Default::default())
            .expect("valid"),
    );
    // With the person's field on (the default), a sweep 0.15 m farther out stays 0.22 m from
    // the arm with or without the filter: the field alone does it. With the field all but
    // off, what is left is the filter's doing.
    let mut none_cfg = calibrated(SafetyFilterKind::None);
    qp_cfg.impedance.human.gain_n = 1e-6;
    none_cfg.impedance.human.gain_n = 1e-6;
    let qp = Sim::new(qp_cfg, 4).run(6.0, 1.0, hold_target, sweeping_person);
    let none = Sim::new(none_cfg, 4).run(6.0, 1.0, hold_target, sweeping_person);
    let ds = ControllerConfig::default().safety.human.security_m;
    let stopped = qp.modes.iter().filter(|m| **m == Mode::Stopped).count();
    eprintln!(
        "sweeping arm: min human distance with the QP {:.4} m (d_s {ds}, {stopped} ticks stopped), without {:.4} m",
        qp.min_human_m, none.min_human_m
    );
    assert!(qp.min_human_m >= ds - 1e-3, "{}", qp.min_human_m);
    assert!(
        none.min_human_m < 0.5 * ds,
        "without the filter the sweep reaches the arm: {}",
        none.min_human_m
    );
    assert_limits(&qp, accel);
}

fn idle(t_s: f64, q: &[f64]) -> TickInput<'_> {
    TickInput {
        t_s,
        q,
        camera: None,
        skeleton: None,
    }
}

/// Before the first valid joint reading there is nothing to command from: every kind of bad
/// first input gives no command (and a fault naming it), and the first valid reading starts
/// the command at the arm's pose — not at the all-zero, singular pose the integrator held
/// before (up to 1.8 rad from this arm).
#[test]
fn bad_input_on_the_first_tick_gives_no_command() {
    use uvs_core::controller::Fault;
    let q = start_q();
    let mut nan = q.clone();
    nan[1] = f64::NAN;
    let mut inf = q.clone();
    inf[4] = f64::INFINITY;
    let short = [0.2; 5];
    let cases: [(&str, f64, &[f64], Fault); 5] = [
        ("NaN joint", 0.0, &nan, Fault::BadJointState),
        ("infinite joint", 0.0, &inf, Fault::BadJointState),
        ("five joints", 0.0, &short, Fault::BadJointState),
        ("NaN time", f64::NAN, &q, Fault::BadTime),
        ("infinite time", f64::INFINITY, &q, Fault::BadTime),
    ];
    for (what, t, bad, fault) in cases {
        let mut ctrl = Controller::new(RobotModel::tx90(), rig(), calibrated(SafetyFilterKind::Qp))
            .expect("valid");
        for k in 0..3 {
            let tick = ctrl.step(&idle(t + k as f64 * DT, bad));
            assert!(tick.command.is_none(), "{what}: a command at tick {k}");
            assert_eq!(tick.diagnostics.fault, Some(fault), "{what}");
        }
        let tick = ctrl.step(&idle(0.01, &q));
        let command = tick.command.expect("a command once the reading is valid");
        assert_eq!(tick.diagnostics.fault, None, "{what}");
        for (c, m) in command.q_cmd.iter().zip(&q) {
            assert!(
                (c - m).abs() < 1e-9,
                "{what}: first command {c} at the arm's {m}"
            );
        }
        assert!(command.qdot_cmd.iter().all(|v| *v == 0.0), "{what}");
    }
}

/// After a valid reading, every bad input is a safe stop from the last command: finite, within
/// the limits, decelerating at the acceleration limit; the fault names the input.
#[test]
fn bad_input_after_a_valid_one_gives_a_safe_stop_never_nan() {
    use uvs_core::controller::Fault;
    let model = RobotModel::tx90();
    let accel = ControllerConfig::default()
        .safety
        .joint_acceleration_limit_radps2;
    let q = start_q();
    let mut nan = q.clone();
    nan[1] = f64::NAN;
    let short = [0.0; 5];
    for (what, t, bad, fault) in [
        ("NaN joint", 1.0, &nan[..], Fault::BadJointState),
        ("five joints", 1.0, &short[..], Fault::BadJointState),
        ("time going backwards", 0.5, &q[..], Fault::BadTime),
        ("NaN time", f64::NAN, &q[..], Fault::BadTime),
    ] {
        let mut ctrl =
            Controller::new(model.clone(), rig(), calibrated(SafetyFilterKind::Qp)).expect("valid");
        // Moving: a target to chase for a second.
        let mut qk = q.clone();
        let mut qdot = vec![0.0; 6];
        let target = Vector3::new(0.4, 0.5, 0.9);
        for k in 0..1000 {
            let t = k as f64 * DT;
            let frame = target_frame(t, &target);
            let tick = ctrl.step(&TickInput {
                t_s: t,
                q: &qk,
                camera: (k % FRAME_TICKS == 0).then_some(&frame),
                skeleton: None,
            });
            let c = tick.command.expect("a command");
            qk.copy_from_slice(c.q_cmd);
            qdot.copy_from_slice(c.qdot_cmd);
        }
        let speed = qdot.iter().map(|v| v.abs()).fold(0.0, f64::max);
        assert!(
            speed > 0.05,
            "{what}: the arm moves before the fault ({speed} rad/s)"
        );
        for k in 0..200 {
            let tick = ctrl.step(&idle(t + k as f64 * DT, bad));
            assert_eq!(tick.diagnostics.fault, Some(fault), "{what}");
            let c = tick.command.expect("the safe stop is a command");
            let limits = model.lower_limits().iter().zip(model.upper_limits());
            for (((q, v), before), (lo, hi)) in
                c.q_cmd.iter().zip(c.qdot_cmd).zip(&qdot).zip(limits)
            {
                assert!(q.is_finite() && v.is_finite(), "{what}");
                assert!((lo..=hi).contains(&q), "{what}");
                let decel = (v - before).abs() / DT;
                assert!(decel <= accel * (1.0 + 1e-9), "{what}: {decel} rad/s²");
                assert!(v.abs() <= before.abs() + 1e-12, "{what}: speeds up");
            }
            qdot.copy_from_slice(c.qdot_cmd);
        }
        assert!(
            qdot.iter().all(|v| *v == 0.0),
            "{what}: at rest after 0.2 s: {qdot:?}"
        );
    }
    let cfg = ControllerConfig {
        dt_s: -1.0,
        ..ControllerConfig::default()
    };
    assert!(Controller::new(RobotModel::tx90(), rig(), cfg).is_err());
}

#[test]
fn a_halted_robot_is_commanded_where_it_is_and_resumes_from_there() {
    use uvs_core::controller::{Fault, Halt};
    let model = RobotModel::tx90();
    let mut ctrl =
        Controller::new(model.clone(), rig(), calibrated(SafetyFilterKind::Qp)).expect("valid");
    let target = Vector3::new(0.4, 0.5, 0.9);
    let frame_at = |t: f64| target_frame(t, &target);
    // Chase the target for a second, the arm following exactly.
    let mut q = start_q();
    for k in 0..1000 {
        let t = k as f64 * DT;
        let frame = frame_at(t);
        let tick = ctrl.step(&TickInput {
            t_s: t,
            q: &q,
            camera: (k % FRAME_TICKS == 0).then_some(&frame),
            skeleton: None,
        });
        q.copy_from_slice(tick.command.expect("a command").q_cmd);
    }
    // The robot is e-stopped and reports a pose 0.1 rad from the last command on joint 1 (it
    // was braked elsewhere): every halted tick commands that pose, at rest.
    let mut reported = q.clone();
    reported[0] += 0.1;
    for k in 1000..1300 {
        let t = k as f64 * DT;
        let frame = frame_at(t);
        let input = TickInput {
            t_s: t,
            q: &reported,
            camera: (k % FRAME_TICKS == 0).then_some(&frame),
            skeleton: None,
        };
        let tick = ctrl.step_halted(&input, Halt::EStopped);
        let d = *tick.diagnostics;
        let c = tick.command.expect("a command");
        assert_eq!(c.q_cmd, &reported[..]);
        assert!(c.qdot_cmd.iter().all(|v| *v == 0.0));
        assert_eq!(
            (d.mode, d.fault, d.halt),
            (
                Mode::Stopped,
                Some(Fault::RobotHalted),
                Some(Halt::EStopped)
            )
        );
        // The target filter keeps running while halted.
        assert!(d.target_base.is_some(), "the target is still tracked");
    }
    // Released: the first commands start at the reported pose (no jump to the old command),
    // and the arm goes back to tracking.
    let mut q = reported.clone();
    let mut tracking = false;
    for k in 1300..2300 {
        let t = k as f64 * DT;
        let frame = frame_at(t);
        let tick = ctrl.step(&TickInput {
            t_s: t,
            q: &q,
            camera: (k % FRAME_TICKS == 0).then_some(&frame),
            skeleton: None,
        });
        let d = *tick.diagnostics;
        let c = tick.command.expect("a command");
        let step = c
            .q_cmd
            .iter()
            .zip(&q)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        let vmax = model
            .velocity_limits()
            .iter()
            .fold(0.0, |m: f64, v| m.max(*v));
        assert!(
            step <= vmax * DT * (1.0 + 1e-9),
            "tick {k}: a jump of {step} rad"
        );
        assert_eq!(d.halt, None);
        tracking |= d.mode == Mode::Tracking;
        q.copy_from_slice(c.q_cmd);
    }
    assert!(tracking, "back to tracking after the release");
}

#[test]
fn circle_tracking_error_with_and_without_feedforward() {
    let with = Sim::new(calibrated(SafetyFilterKind::Qp), 5).run(12.0, 4.0, circle, no_people);
    let mut cfg = calibrated(SafetyFilterKind::Qp);
    cfg.impedance.target_feedforward = false;
    let without = Sim::new(cfg, 5).run(12.0, 4.0, circle, no_people);
    let (a, b) = (rms(&with.tracking), rms(&without.tracking));
    let lag = 0.25
        * ControllerConfig::default()
            .impedance
            .attraction_damping_ns_per_m
        / ControllerConfig::default().impedance.attraction_n_per_m;
    eprintln!(
        "circle at 0.25 m/s: steady-state RMS error {:.1} mm with feed-forward, {:.1} mm without \
         (analytic lag of the paper's damping {:.1} mm)",
        a * 1e3,
        b * 1e3,
        lag * 1e3
    );
    assert!(with.tracking.len() > 7000 && without.tracking.len() > 7000);
    assert!(a < 0.5 * b, "{a} vs {b}");
    assert!(
        b > 0.7 * lag,
        "without feed-forward the mass lags: {b} vs {lag}"
    );
}

/// A shoulder that stalls while the arm tracks a circle (a motor at its effort limit): the
/// command waits within the following window (plus its braking distance) instead of running
/// on with distances computed for an arm that is not there.
#[test]
fn a_stalled_joint_holds_the_command_in_the_following_window() {
    let run = |window: Option<f64>| {
        let mut cfg = calibrated(SafetyFilterKind::Qp);
        cfg.safety.following_window_rad = window;
        let mut sim = Sim::new(cfg, 5);
        sim.stall = Some((1, 5.0));
        sim.run(12.0, 4.0, circle, no_people)
    };
    let (with, without) = (run(Some(0.05)), run(None));
    eprintln!(
        "shoulder stalled at 5 s: largest following error {:.3} rad with the 0.05 rad window, \
         {:.3} rad without",
        with.max_following_error_rad, without.max_following_error_rad
    );
    // At most 0.05 rad plus the braking distance from the circle's joint speeds (< 0.5 rad/s
    // on the shoulder: 0.5²/(2·10) = 0.0125 rad).
    assert!(
        with.max_following_error_rad < 0.05 + 0.0125,
        "{}",
        with.max_following_error_rad
    );
    assert!(
        without.max_following_error_rad > 0.1,
        "the circle needs the shoulder: {}",
        without.max_following_error_rad
    );
    assert_eq!(with.faults, 0);
}

fn circle(t: f64) -> Option<Vector3<f64>> {
    let (r, v) = (0.15, 0.25);
    let w = v / r;
    Some(Vector3::new(
        0.65,
        r * (w * t).cos(),
        0.8 + r * (w * t).sin(),
    ))
}

fn rms(v: &[f64]) -> f64 {
    (v.iter().map(|x| x * x).sum::<f64>() / v.len().max(1) as f64).sqrt()
}
#[test]
fn target_out_of_reach_keeps_the_elbow_bent() {
    let accel = ControllerConfig::default()
        .safety
        .joint_acceleration_limit_radps2;
    let rec = Sim::new(calibrated(SafetyFilterKind::Qp), 2).run(6.0, 1.0, out_of_reach, no_people);
    let none =
        Sim::new(calibrated(SafetyFilterKind::None), 2).run(6.0, 1.0, out_of_reach, no_people);
    let threshold = ControllerConfig::default().impedance.elbow.threshold;
    eprintln!(
        "target out of reach: min |q3| {:.3} rad with the QP, {:.4} rad without (field threshold \
         {threshold} rad)",
        rec.min_abs_q3, none.min_abs_q3
    );
    // The README's comparison: without the filter (the paper's soft field alone) the
    // attraction stretches the elbow into the singularity; the filter's margin row holds it at
    // its security distance.
    assert!(
        none.min_abs_q3 < 0.01,
        "without the filter the elbow reaches the singularity: {}",
        none.min_abs_q3
    );
    let margin = ControllerConfig::default()
        .safety
        .elbow_margin
        .expect("the TX90's elbow margin")
        .security_rad;
    assert!(
        rec.min_abs_q3 >= margin - 1e-3,
        "{} vs {margin}",
        rec.min_abs_q3
    );
    assert_limits(&rec, accel);
}

#[test]
fn target_at_the_base_keeps_the_arm_off_its_own_column() {
    let cfg = ControllerConfig::default();
    let accel = cfg.safety.joint_acceleration_limit_radps2;
    let rec = Sim::new(calibrated(SafetyFilterKind::Qp), 3).run(6.0, 1.0, to_the_base, no_people);
    let none =
        Sim::new(calibrated(SafetyFilterKind::None), 3).run(6.0, 1.0, to_the_base, no_people);
    eprintln!(
        "target at the base: flange radius from the base axis >= {:.3} m, min self distance \
         {:.4} m with the QP; {:.3} m and {:.4} m without",
        rec.flange_min_radius_m, rec.min_self_m, none.flange_min_radius_m, none.min_self_m
    );
    assert!(
        rec.flange_min_radius_m > cfg.impedance.base_radius_m,
        "{}",
        rec.flange_min_radius_m
    );
    assert!(
        rec.min_self_m >= cfg.safety.self_collision.security_m - 1e-4,
        "{}",
        rec.min_self_m
    );
    assert_limits(&rec, accel);
    // The README's comparison: the base-column and self-collision fields alone keep the flange
    // off the column and the links apart here too (within a millimetre of the filtered run).
    assert!(
        none.flange_min_radius_m > cfg.impedance.base_radius_m,
        "without the filter: {}",
        none.flange_min_radius_m
    );
    assert!(
        none.min_self_m > 0.0,
        "without the filter: {}",
        none.min_self_m
    );
}

#[test]
fn uncalibrated_start_calibrates_then_tracks() {
    let mut sim = Sim::new(ControllerConfig::default(), 6);
    let rec = sim.run(30.0, 25.0, hold_target, no_people);
    let first_tracking = rec.modes.iter().position(|m| *m == Mode::Tracking);
    let estimate = sim.ctrl.calibrator().estimate().copied();
    let (rot_deg, trans_mm) = estimate.map_or((f64::NAN, f64::NAN), |e| {
        (
            e.base_T_cam
                .rotation
                .angle_to(&base_T_cam().rotation)
                .to_degrees(),
            (e.base_T_cam.translation.vector - base_T_cam().translation.vector).norm() * 1e3,
        )
    });
    eprintln!(
        "uncalibrated start: tracking from {:?} s, calibration error {rot_deg:.3} deg / {trans_mm:.2} mm, \
         final tracking RMS {:.1} mm",
        first_tracking.map(|k| k as f64 * DT),
        rms(&rec.tracking) * 1e3
    );
    assert_eq!(rec.modes[0], Mode::Uncalibrated);
    assert!(rec.modes.contains(&Mode::Calibrating));
    assert!(first_tracking.is_some(), "never calibrated");
    assert!(rot_deg < 0.2 && trans_mm < 5.0);
    assert!(rms(&rec.tracking) < 0.02, "{}", rms(&rec.tracking));
    // Before calibration, the arm never chased the target.
    let before = first_tracking.unwrap_or(0);
    assert!(rec.modes[..before].iter().all(|m| *m != Mode::Tracking));
}

/// A calibration that cannot finish says why once it has run for `STALL_AFTER_S`: here the
/// cameras never see the marker (it is hidden from the start).
#[test]
fn a_calibration_without_the_marker_in_view_reports_why_it_stalls() {
    let mut sim = Sim::new(ControllerConfig::default(), 7);
    sim.hide_marker = Some((f64::NEG_INFINITY, f64::INFINITY));
    let rec = sim.run(STALL_AFTER_S + 1.0, 0.0, hold_target, no_people);
    assert!(rec.modes.iter().all(|m| *m != Mode::Tracking));
    let (t, stall) = rec.first_stall.expect("a stall reported");
    assert!((t - STALL_AFTER_S).abs() < 2.0 * DT, "reported at {t} s");
    assert_eq!(
        stall,
        CalibrationStall::MarkerRarelySeen { seen_fraction: 0.0 },
        "{stall:?}"
    );
    assert_eq!(stall.name(), "marker_rarely_seen");
}

/// A calibration whose estimates never get precise enough (a limit no estimate meets, and no
/// patience) explores on and says so, with the predicted error and the limit.
#[test]
fn a_calibration_that_is_never_precise_enough_reports_why_it_stalls() {
    let mut config = ControllerConfig::default();
    config.calibrator.max_predicted_error_m = 1e-6;
    config.calibrator.imprecise_patience_s = f64::INFINITY;
    let mut sim = Sim::new(config, 7);
    let rec = sim.run(STALL_AFTER_S + 1.0, 0.0, hold_target, no_people);
    assert!(rec.modes.iter().all(|m| *m != Mode::Tracking));
    assert!(sim.ctrl.calibrator().conditioning().well_conditioned);
    let (t, stall) = rec.first_stall.expect("a stall reported");
    assert!((t - STALL_AFTER_S).abs() < 2.0 * DT, "reported at {t} s");
    let CalibrationStall::EstimateImprecise {
        predicted_error_m,
        limit_m,
    } = stall
    else {
        panic!("{stall:?}");
    };
    assert!(predicted_error_m > 1e-6 && predicted_error_m < 0.01 && limit_m == 1e-6);
    assert_eq!(stall.name(), "estimate_imprecise");
    assert!(stall.to_string().contains("exploring wider"), "{stall}");
}

/// A calibration the marker has not confirmed for `verify_timeout_s` is in doubt: the arm stops
/// chasing the target and goes back to where it calibrated, and tracks again once a frame
/// confirms it. With no timeout the arm would follow the target on an unchecked calibration for
/// ever (a rig moved meanwhile would go unnoticed).
#[test]
fn an_unconfirmed_calibration_stops_the_chase_until_the_marker_confirms_it() {
    let run = |timeout: f64| {
        let cfg = ControllerConfig {
            verify_timeout_s: timeout,
            ..ControllerConfig::default()
        };
        let mut sim = Sim::new(cfg, 6);
        sim.hide_marker = Some((15.0, 30.0));
        sim.run(35.0, 25.0, hold_target, no_people)
    };
    let with = run(5.0);
    let never = run(f64::INFINITY);
    let mode_at = |rec: &Record, t: f64| rec.modes[(t / DT) as usize];
    let suspect_from = with.modes[(15.0 / DT) as usize..]
        .iter()
        .position(|m| *m == Mode::Suspect)
        .map(|k| 15.0 + k as f64 * DT);
    let tracking_again = with.modes[(30.0 / DT) as usize..]
        .iter()
        .position(|m| *m == Mode::Tracking)
        .map(|k| 30.0 + k as f64 * DT);
    eprintln!(
        "marker hidden 15–30 s: in doubt from {suspect_from:?} s, tracking again at \
         {tracking_again:?} s"
    );
    // Calibrated and tracking before the marker disappears, in both runs.
    assert_eq!(mode_at(&with, 14.9), Mode::Tracking);
    assert_eq!(mode_at(&never, 14.9), Mode::Tracking);
    // In doubt 5 s after the last confirming frame (captured just before 15 s).
    let from = suspect_from.expect("in doubt");
    assert!((19.9..20.2).contains(&from), "in doubt from {from} s");
    assert!(
        with.modes[(20.2 / DT) as usize..(30.0 / DT) as usize]
            .iter()
            .all(|m| *m == Mode::Suspect),
        "not chasing while in doubt"
    );
    // The first frames after 30 s confirm it (the rig did not move).
    let again = tracking_again.expect("tracking again");
    assert!(again < 31.0, "tracking again at {again} s");
    assert!(
        never.modes[(15.0 / DT) as usize..]
            .iter()
            .all(|m| *m == Mode::Tracking)
    );
    assert_eq!(with.faults + never.faults, 0);
    // While in doubt the arm went back to the configuration the first calibration started
    // from (the start here), where the rig saw the marker; tracking had taken it elsewhere.
    let off_start = |q: &[f64]| {
        q.iter()
            .zip(start_q())
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max)
    };
    let mut tracking = Sim::new(ControllerConfig::default(), 6);
    tracking.run(14.9, 25.0, hold_target, no_people);
    let mut doubting = Sim::new(
        ControllerConfig {
            verify_timeout_s: 5.0,
            ..ControllerConfig::default()
        },
        6,
    );
    doubting.hide_marker = Some((15.0, 40.0));
    doubting.run(29.0, 25.0, hold_target, no_people);
    eprintln!(
        "joints from the start configuration: {:.3} rad while tracking, {:.4} rad after the \
         trip home",
        off_start(&tracking.q),
        off_start(&doubting.q)
    );
    assert!(off_start(&tracking.q) > 0.1, "tracking left the start");
    // Homing ends within 0.02 rad of it.
    assert!(off_start(&doubting.q) < 0.025, "{:?}", doubting.q);
}

fn out_of_reach(t: f64) -> Option<Vector3<f64>> {
    // Pulled away to 1.7 m from the base, far beyond the ≈1 m reach.
    let s = (t / 3.0).min(1.0);
    Some(Vector3::new(0.6 + 1.1 * s, 0.0, 0.7))
}

fn to_the_base(t: f64) -> Option<Vector3<f64>> {
    // The target comes to the robot's own base column.
    let s = (t / 3.0).min(1.0);
    Some(Vector3::new(0.6 - 0.55 * s, 0.15 - 0.15 * s, 0.7 - 0.2 * s))
}

/// Holding (no target) keeps the flange where it is, orientation included. The mass turns
/// towards `target · orientation_offset`; a hold that passed the flange's own orientation as
/// the "target" kept turning it by the offset, 90°, at the orientation rate limit.
#[test]
fn holding_keeps_the_flange_orientation() {
    let mut ctrl = Controller::new(RobotModel::tx90(), rig(), calibrated(SafetyFilterKind::Qp))
        .expect("valid");
    let model = RobotModel::tx90();
    let mut kin = uvs_core::kinematics::Kinematics::new(&model);
    let mut q = start_q();
    kin.forward(&model, &q).expect("valid q");
    let start = *kin.tip_pose();
    for k in 0..3000 {
        let tick = ctrl.step(&TickInput {
            t_s: k as f64 * DT,
            q: &q,
            camera: None,
            skeleton: None,
        });
        assert_eq!(tick.diagnostics.mode, Mode::Holding);
        q = tick.command.expect("a command").q_cmd.to_vec();
    }
    kin.forward(&model, &q).expect("valid q");
    let end = *kin.tip_pose();
    let turned = end.rotation.angle_to(&start.rotation);
    let moved = (end.translation.vector - start.translation.vector).norm();
    assert!(turned < 1e-3, "turned by {turned} rad while holding");
    assert!(moved < 1e-3, "moved by {moved} m while holding");
}

/// Regression (fail-safe review): a person 1 cm into the arm stopped it; the next frame lost
/// one joint and the person vanished (mode `holding`, no human distance). Now a lost joint is
/// bridged or bounded and the person stays; a person who cannot be placed at all keeps the arm
/// stopped; only a frame that places everyone beyond the protective distance and its
/// hysteresis lets it resume.
#[test]
fn a_person_with_lost_joints_is_never_forgotten() {
    let model = RobotModel::tx90();
    let mut ctrl =
        Controller::new(model.clone(), rig(), calibrated(SafetyFilterKind::Qp)).expect("valid");
    let q = start_q();
    let mut kin = uvs_core::kinematics::Kinematics::new(&model);
    kin.forward(&model, &q).expect("valid q");
    let flange = kin.tip_pose().translation.vector;
    // The person's right hand 1 cm into the flange's capsule: shift the standing person so the
    // hand capsule (radius 0.10 m) reaches there.
    let standing = person(0.9, 0.0, 1.0);
    let shift = flange + Vector3::new(0.12, 0.0, 0.0) - standing[11];
    let body: Vec<Vector3<f64>> = standing.iter().map(|p| p + shift).collect();
    let mut t = 0.0;
    let step = |ctrl: &mut Controller, joints: Option<&[Vector3<f64>]>, t: &mut f64| {
        let people: Vec<&[Vector3<f64>]> = joints.into_iter().collect();
        let frame = SkeletonFrame {
            t_capture_s: *t,
            people: &people,
        };
        let tick = ctrl.step(&TickInput {
            t_s: *t,
            q: &q,
            camera: None,
            skeleton: Some(frame),
        });
        *t += FRAME_TICKS as f64 * DT;
        *tick.diagnostics
    };
    let protective = ControllerConfig::default().protective_distance_m;
    let d = step(&mut ctrl, Some(&body), &mut t);
    assert_eq!(d.mode, Mode::Stopped);
    assert!(
        d.min_human_distance_m < protective,
        "{}",
        d.min_human_distance_m
    );
    // One joint lost, then the hand itself, then all but the pelvis: still there, still stopped.
    for lost in [
        &[9usize][..],
        &[11],
        &[4, 5, 6, 7, 8, 9, 10, 11, 21, 22, 23, 24],
        &(1..25).collect::<Vec<_>>(),
    ] {
        let mut partial = body.clone();
        for &j in lost {
            partial[j] = Vector3::repeat(f64::NAN);
        }
        let d = step(&mut ctrl, Some(&partial), &mut t);
        assert_eq!(d.mode, Mode::Stopped, "lost {lost:?}");
        assert_eq!(d.untracked_joints, lost.len());
        assert_eq!(d.unplaced_people, 0);
        assert!(
            d.min_human_distance_m < protective,
            "lost {lost:?}: min human distance {}",
            d.min_human_distance_m
        );
    }
    // Nothing tracked for longer than the bridge: the person cannot be placed; the arm stays
    // stopped and says why.
    let nothing = vec![Vector3::repeat(f64::NAN); 25];
    let bridge = ControllerConfig::default().human.gaps().max_bridge_s;
    let frames = (bridge / (FRAME_TICKS as f64 * DT)).ceil() as usize + 2;
    let mut last = None;
    for _ in 0..frames {
        last = Some(step(&mut ctrl, Some(&nothing), &mut t));
    }
    let d = last.expect("frames");
    assert_eq!(d.mode, Mode::Stopped);
    assert_eq!(d.unplaced_people, 1);
    // A wrong layout and a third person are no better than a lost one.
    let d = step(&mut ctrl, Some(&body[..20]), &mut t);
    assert_eq!((d.mode, d.unplaced_people), (Mode::Stopped, 1));
    assert_eq!(d.fault, Some(uvs_core::controller::Fault::BadSkeleton));
    // The person placed well away: the arm resumes (holding, no target shown).
    let away: Vec<Vector3<f64>> = standing
        .iter()
        .map(|p| p + Vector3::new(2.0, 0.0, 0.0))
        .collect();
    let d = step(&mut ctrl, Some(&away), &mut t);
    assert_eq!(d.unplaced_people, 0);
    assert_eq!(d.mode, Mode::Holding, "{}", d.min_human_distance_m);
    let crowd = [&away[..], &away[..], &away[..]];
    let tick = ctrl.step(&TickInput {
        t_s: t,
        q: &q,
        camera: None,
        skeleton: Some(SkeletonFrame {
            t_capture_s: t,
            people: &crowd,
        }),
    });
    assert_eq!(
        tick.diagnostics.unplaced_people, 1,
        "a third person cannot be watched"
    );
    assert_eq!(tick.diagnostics.mode, Mode::Stopped);
}

/// `for_model` scales the box a calibration must map accurately with the arm's reach: the
/// TX90's is the default box, an arm half its size (every origin of the TX90's URDF halved) gets
/// the box halved about the base.
#[test]
fn the_calibration_workspace_scales_with_the_arm() {
    use uvs_core::calibration::WorkspaceBox;
    let tx90 = ControllerConfig::default().for_model(&RobotModel::tx90());
    assert_eq!(tx90.calibrator.workspace, WorkspaceBox::TX90_FRONT);
    let urdf = std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../data/robots/tx90.urdf"
    ))
    .expect("the shipped URDF");
    let mut half = String::new();
    let mut rest = urdf.as_str();
    while let Some(i) = rest.find("xyz=\"") {
        let (head, tail) = rest.split_at(i + 5);
        let end = tail.find('"').expect("closed attribute");
        let scaled: Vec<String> = tail[..end]
            .split_whitespace()
            .map(|v| (0.5 * v.parse::<f64>().expect("a number")).to_string())
            .collect();
        half.push_str(head);
        half.push_str(&scaled.join(" "));
        rest = &tail[end..];
    }
    half.push_str(rest);
    let small = RobotModel::from_urdf_str(&half, "half.urdf", Some("base_link"), Some("flange"))
        .expect("valid");
    assert!((small.reach_bound() - 0.5 * RobotModel::tx90().reach_bound()).abs() < 1e-12);
    let w = ControllerConfig::default()
        .for_model(&small)
        .calibrator
        .workspace;
    let expected = WorkspaceBox::TX90_FRONT.scaled(0.5);
    assert!((w.min_base - expected.min_base).norm() < 1e-12, "{w:?}");
    assert!((w.max_base - expected.max_base).norm() < 1e-12, "{w:?}");
}
