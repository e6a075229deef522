//! Episodes of the built-in scenarios against the controller, checked against the simulator's
//! ground truth, plus the runner's contract: determinism, the summary's exact fields, the
//! recorder seeing every tick.
//!
//! Each behaviour scenario asserts what it is there to show. The bounds are explained where
//! they are set. Two kinds: requirements (the safety contract: no contact, the protective
//! distance, joint limits and speeds, table and self clearance, the elbow margin; calibration
//! and recalibration accuracy and time), asserted as stated; and regression guards of today's
//! controller (tracking errors, "today's value + 25 %"), which say so where they are set.

use std::collections::BTreeSet;

use uvs_core::controller::CameraFrame;
use uvs_core::controller::{ControllerConfig, Mode, WRIST_SECURITY_RAD};
use uvs_sim::episode::{Episode, EpisodeOptions, Event, Feed, Recorder, TickRecord};
use uvs_sim::metrics::Source;
use uvs_sim::metrics::Summary;
use uvs_sim::scenario::{CameraMode, Scenario};
use uvs_sim::sensor::SkeletonReading;

fn run(name: &str, seed: Option<u64>, duration_s: Option<f64>) -> Summary {
    let scenario = Scenario::builtin(name).expect("built-in scenario");
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            seed,
            duration_s,
            ..EpisodeOptions::default()
        },
    )
    .expect("episode");
    let summary = match episode.run(&mut ()) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    eprintln!(
        "{name}: {}",
        serde_json::to_string(&summary).expect("serialises")
    );
    eprintln!("{name}: {:?}", episode.profile());
    summary
}

fn protective_m() -> f64 {
    ControllerConfig::default().protective_distance_m
}

/// The safety bounds every scenario must keep: no contact, joints inside their limits and
/// below their speed limits, no penetration of the table.
fn assert_safe(s: &Summary) {
    let f = &s.safety;
    assert_eq!(f.contacts, 0, "{}: contacts", s.scenario);
    assert_eq!(f.joint_limit_violations, 0, "{}: joint limits", s.scenario);
    assert!(
        f.max_joint_speed_ratio <= 1.0,
        "{}: joint speed ratio {}",
        s.scenario,
        f.max_joint_speed_ratio
    );
    let table = f.min_table_clearance_m.expect("a table");
    assert!(table >= 0.0, "{}: table clearance {table}", s.scenario);
    let own = f.min_self_distance_m.expect("self pairs");
    assert!(own >= 0.0, "{}: self distance {own}", s.scenario);
    // The TX90's wrist never reaches its singularity: the filter holds |q5| at its margin, on
    // the arm itself (within 1 mrad: the arm follows the command a tick behind).
    if let Some(q5) = f.min_abs_named_joint_rad.get("wrist") {
        assert!(
            *q5 >= WRIST_SECURITY_RAD - 1e-3,
            "{}: min |q5| {q5} below the margin {WRIST_SECURITY_RAD}",
            s.scenario
        );
    }
}

/// Every scripted rig move detected within 0.5 s (a knocked rig shows in the first frames after
/// it, a carried one as soon as the residuals leave the noise: a few frames of 33 ms), then
/// recalibrated within `recal_s` to `workspace_mm` over the workspace grid.
fn assert_rig_moves(s: &Summary, count: usize, recal_s: f64, workspace_mm: f64) {
    assert_eq!(s.rig_moves.len(), count, "{}: rig moves", s.scenario);
    for m in &s.rig_moves {
        let after = m.detected_after_s.expect("detected");
        assert!(after <= 0.5, "move at {} s detected after {after} s", m.t_s);
        let recal = m.recalibrated_after_s.expect("recalibrated");
        assert!(
            recal <= recal_s,
            "move at {} s recalibrated after {recal} s",
            m.t_s
        );
        let ws = m.workspace_error_mm.expect("an estimate");
        assert!(
            ws <= workspace_mm,
            "move at {} s: workspace error {ws} mm",
            m.t_s
        );
    }
}

fn assert_calibrated(s: &Summary, by_s: f64, workspace_mm: f64) {
    let c = &s.calibration;
    let t = c.time_to_first_s.expect("calibrated");
    assert!(t <= by_s, "{}: first calibration at {t} s", s.scenario);
    let ws = c.workspace_error_mm.expect("an estimate");
    assert!(
        ws <= workspace_mm,
        "{}: workspace error {ws} mm",
        s.scenario
    );
}

/// The paper's experiment: calibrate, track, the other arm across the path, the target below
/// the table, out of reach, next to the base, the rig carried away, recalibrate, resume.
#[test]
fn default_scenario_meets_every_safety_bound_and_recalibrates() {
    let s = run("default", None, None);
    assert_safe(&s);
    assert_calibrated(&s, 15.0, 1.0);
    let human = s.safety.min_human_distance_m.expect("a person");
    assert!(human >= protective_m(), "min human distance {human}");
    // The elbow stays above the filter's margin throughout, on the arm itself (not just the
    // command: the following window keeps the command from running ahead of the arm).
    // Measured 0.206 rad (seeds 1 to 5: 0.205 to 0.206).
    let margin = ControllerConfig::default()
        .safety
        .elbow_margin
        .expect("the TX90's elbow margin")
        .security_rad;
    let q3 = s.safety.min_abs_named_joint_rad["elbow"];
    assert!(q3 >= margin, "min |q3| {q3} below the margin {margin}");
    // The TX90 names its elbow (q3) and wrist (q5); σ of its Jacobian is reported besides.
    assert_eq!(
        s.safety.min_abs_named_joint_rad.keys().collect::<Vec<_>>(),
        ["elbow", "wrist"]
    );
    let sigma = s.safety.min_singular_value.expect("6 joints");
    assert!(sigma > 0.0 && sigma < 0.5, "min σ {sigma}");
    // A recalibration goes home and explores anew: about 11 s on the simulated arm.
    assert_rig_moves(&s, 1, 20.0, 1.5);
    // The script puts the target where the goal cannot be reached on purpose (below the table,
    // out of reach, at the base) and makes the approach after calibration and after the
    // recalibration; in between the flange follows within centimetres. Measured 196 mm RMS
    // over every tracking tick, 16 s of them with the goal out of reach, and 21.4 mm over the
    // steady ticks (docs/tracking.md); the bounds are those plus 25 %: regression guards of
    // today's controller, not requirements (the tracking aims are open work).
    let rms = s.tracking.rms_mm.expect("tracked");
    assert!(rms < 246.0, "tracking RMS {rms} mm");
    let steady = s.tracking.steady_rms_mm.expect("steady ticks");
    assert!(steady < 27.0, "steady RMS {steady} mm");
    assert!(
        s.tracking.constrained_s > 10.0,
        "the scripted out-of-reach phases: {} s",
        s.tracking.constrained_s
    );
    assert!(s.modes["tracking"] >= 40.0, "{:?}", s.modes);
}

/// The default scenario's first 16 s through rendered cameras: images drawn and searched by
/// the ArUco detector, nothing of the truth's corners read. The calibration (marker cube faces
/// as the detector finds them) and the tracking start must meet the projected mode's bounds.
/// The whole 70 s (rig move included) is a study run from the command line (README, Camera
/// commands): in rendered mode the episode runs at about 1.5 × real time.
#[test]
fn default_scenario_through_rendered_cameras_calibrates_and_stays_safe() {
    let scenario = Scenario::builtin("default").expect("built-in scenario");
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            duration_s: Some(16.0),
            camera: Some(CameraMode::Rendered),
            ..EpisodeOptions::default()
        },
    )
    .expect("episode");
    let s = match episode.run(&mut ()) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    eprintln!(
        "rendered: {}",
        serde_json::to_string(&s).expect("serialises")
    );
    assert_safe(&s);
    // Measured: first calibration at 4.2 s, 2.54 mm over the workspace at 16 s, 2.40 at 20 s
    // (it refines as pairs accumulate; 1.80 mm at 16 s before the D-optimal pair set, 2.44 with
    // the previous pair policy on today's controller: one run, each). The bound is the
    // projected mode's 15 s, and 3 mm: the detector's corners are correlated where the
    // projected mode's noise is not.
    assert_calibrated(&s, 15.0, 3.0);
    let human = s.safety.min_human_distance_m.expect("a person");
    assert!(human >= protective_m(), "min human distance {human}");
    assert!(s.modes["tracking"] >= 3.0, "{:?}", s.modes);
    // The detector's corners against the projected truth: RMS and 95th percentile (px).
    let mut e: Vec<f32> = episode.rendered_corner_errors_px().to_vec();
    assert!(e.len() > 1000, "{} corners detected", e.len());
    e.sort_by(f32::total_cmp);
    let rms = (e.iter().map(|x| x * x).sum::<f32>() / e.len() as f32).sqrt();
    let p95 = e[e.len() * 95 / 100];
    eprintln!(
        "rendered corner error: {} corners, RMS {rms:.3} px, p95 {p95:.3} px",
        e.len()
    );
    assert!(rms < 0.6 && p95 < 0.9, "RMS {rms} px, p95 {p95} px");
}

#[test]
fn track_calibrates_then_follows_the_person_safely() {
    let s = run("track", None, None);
    assert_safe(&s);
    // The online calibrator's 40-seed study (`uvs-core/tests/calibration.rs`,
    // `online_calibration_accuracy_over_seeds`) measures the workspace error at 0.63 mm median
    // and 1.17 mm at the 90th percentile; 1 mm on this scenario's seed is a regression guard
    // (measured 0.6 mm), the study's p90 ≤ 1.5 mm the requirement.
    assert_calibrated(&s, 15.0, 1.0);
    let human = s.safety.min_human_distance_m.expect("a person");
    assert!(human >= protective_m(), "min human distance {human}");
    assert!(s.modes["tracking"] >= 15.0, "{:?}", s.modes);
    // The goal is 0.45 m in front of the marker. The RMS counts every tick in Tracking, the
    // approach too: tracking starts with the flange about 0.8 m from the goal, where the
    // calibration left it, and it closes in at up to 1 m/s. Once settled, the flange follows
    // within a few centimetres, most of it the noise of the target's normal times the standoff
    // (docs/tracking.md). Measured 106.5 mm RMS, 30.5 mm steady (51 mm with the former person
    // field, IK gain and orientation filter), steady orientation 3.4°, the person's field
    // active on 1 % of the steady ticks (35 % before); the bounds are those plus 25 % (the
    // field share 5 %): regression guards, not requirements (the aims, ≤ 15 mm steady, are
    // open work).
    let t = &s.tracking;
    let rms = t.rms_mm.expect("tracked");
    assert!(rms < 133.0, "tracking RMS {rms} mm");
    let steady = t.steady_rms_mm.expect("steady ticks");
    assert!(steady < 38.0, "steady RMS {steady} mm");
    let orientation = t.steady_orientation_rms_deg.expect("steady ticks");
    assert!(orientation < 4.3, "steady orientation RMS {orientation}°");
    let field = t.field_active_fraction.expect("steady ticks");
    assert!(field < 0.05, "field active on {field} of the steady ticks");
    assert!(t.steady_s > 15.0, "{} s steady", t.steady_s);
}

#[test]
fn the_free_arm_sweeping_through_is_kept_at_the_protective_distance() {
    let s = run("human-avoid", None, None);
    assert_safe(&s);
    let human = s.safety.min_human_distance_m.expect("a person");
    assert!(human >= protective_m(), "min human distance {human}");
    // The arm gives way to the sweep and comes back: measured 91.3 mm RMS over every
    // tracking tick, 20.0 mm steady (297 mm, then 117 mm, with the former 0.30 m and 0.25 m
    // person fields, which held it off the goal while the free arm was near); the bounds are
    // those plus 25 %: regression guards, not requirements.
    let rms = s.tracking.rms_mm.expect("tracked");
    assert!(rms < 114.0, "tracking RMS {rms} mm");
    let steady = s.tracking.steady_rms_mm.expect("steady ticks");
    assert!(steady < 25.0, "steady RMS {steady} mm");
}

#[test]
fn a_target_out_of_reach_never_stretches_the_elbow_through_the_singularity() {
    let s = run("singularity", None, None);
    assert_safe(&s);
    // The contract, not a relaxed copy of it: the elbow margin of the filter (on the arm
    // itself), and the protective distance to the person who comes close to the stretched arm.
    let margin = ControllerConfig::default()
        .safety
        .elbow_margin
        .expect("the TX90's elbow margin")
        .security_rad;
    let q3 = s.safety.min_abs_named_joint_rad["elbow"];
    assert!(q3 >= margin, "min |q3| {q3} below the margin {margin}");
    let human = s.safety.min_human_distance_m.expect("a person");
    assert!(human >= protective_m(), "min human distance {human}");
}

#[test]
fn table_dip_keeps_the_arm_above_the_table() {
    let s = run("table", None, None);
    assert_safe(&s);
    assert_calibrated(&s, 15.0, 1.0);
    // The target goes below the table top; the arm must not follow it there. The table field
    // starts at 0.10 m and the QP keeps the links above the table's security distance.
    let table = s.safety.min_table_clearance_m.expect("table");
    assert!(
        table >= ControllerConfig::default().safety.table.security_m - 1e-3,
        "{table}"
    );
}

#[test]
fn self_collision_scenario_never_lets_links_touch() {
    let s = run("self-collision", None, None);
    assert_safe(&s);
    // The filter keeps its 0.02 m on the commanded arm; the true arm lags the command (motor
    // tracking, gravity sag) by about a centimetre at the wrist, so the truth is held to
    // "never touching" (and `assert_safe`'s zero contacts).
    let own = s.safety.min_self_distance_m.expect("self pairs");
    assert!(own > 0.0, "{own}");
}

#[test]
fn occlusion_is_ridden_out_and_tracking_resumes() {
    let s = run("occlusion", None, None);
    assert_safe(&s);
    assert_calibrated(&s, 15.0, 1.5);
    // Both cameras blinded for a while: the target is lost (Holding), then found again.
    assert!(s.modes["holding"] > 0.5, "{:?}", s.modes);
    assert!(s.modes["tracking"] > 5.0, "{:?}", s.modes);
}

#[test]
fn rig_moves_are_detected_at_once_and_recalibrated() {
    let s = run("rig-move", None, None);
    assert_safe(&s);
    assert_rig_moves(&s, 2, 20.0, 1.5);
}

/// Everything at once, with 0.8 px corners, 90 % detection, a 5 cm skeleton and a faster person.
#[test]
fn stress_keeps_every_bound_and_recalibrates_twice() {
    let s = run("stress", None, None);
    assert_safe(&s);
    let human = s.safety.min_human_distance_m.expect("a person");
    assert!(human >= protective_m(), "min human distance {human}");
    // 0.8 px instead of 0.3: the workspace error grows with the noise, about 2.7 times the
    // default's 0.4–1 mm. Seeds 1 to 6: calibrated after 6.5–7.9 s, final estimate 0.68–2.61
    // mm; recalibrations after 7.1–16.9 s (the first one has a left-camera occlusion and the
    // person's sweeps in its way) to 0.72–3.44 mm.
    assert_calibrated(&s, 15.0, 3.0);
    assert_rig_moves(&s, 2, 22.0, 3.5);
}

#[test]
fn same_seed_same_episode_other_seed_other_noise() {
    #[derive(Default)]
    struct Pixels(Vec<f64>, usize);
    impl Recorder for Pixels {
        type Error = std::convert::Infallible;
        fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
            self.1 += 1;
            if let Some(f) = tick.camera {
                for p in f.marker_left.iter().chain(&f.target_left).flatten() {
                    self.0.push(p.x);
                }
            }
            self.0.extend(tick.q_cmd.into_iter().flatten());
            Ok(())
        }
    }
    let scenario = Scenario::builtin("track").expect("built-in");
    let record = |seed| {
        let mut episode = Episode::new(
            &scenario,
            EpisodeOptions {
                seed: Some(seed),
                duration_s: Some(2.0),
                ..EpisodeOptions::default()
            },
        )
        .expect("episode");
        let mut rec = Pixels::default();
        let mut summary = match episode.run(&mut rec) {
            Ok(s) => s,
            Err(never) => match never {},
        };
        summary.timing.controller_tick_p50_us = 0.0;
        summary.timing.controller_tick_p99_us = 0.0;
        summary.timing.realtime_factor = 0.0;
        (rec, summary)
    };
    let (a, sa) = record(7);
    let (b, sb) = record(7);
    let (c, _) = record(8);
    assert_eq!(a.1, 2000, "one record per 1 ms tick");
    assert_eq!(a.0, b.0, "same seed, same pixels and commands");
    assert_eq!(sa, sb);
    assert_ne!(a.0, c.0, "another seed, other noise");
}

#[test]
fn summary_has_exactly_the_documented_fields() {
    let s = run("track", Some(1), Some(1.0));
    assert_eq!(s.ticks, 1000);
    let v = serde_json::to_value(&s).expect("json");
    let keys = |v: &serde_json::Value| -> BTreeSet<String> {
        v.as_object()
            .expect("object")
            .keys()
            .cloned()
            .collect::<BTreeSet<_>>()
    };
    let set = |k: &[&str]| k.iter().map(|s| s.to_string()).collect::<BTreeSet<_>>();
    assert_eq!(
        keys(&v),
        set(&[
            "scenario",
            "seed",
            "duration_s",
            "ticks",
            "tracking",
            "calibration",
            "rig_moves",
            "safety",
            "timing",
            "modes",
            "sources"
        ])
    );
    assert_eq!(
        v["sources"],
        serde_json::json!({"cameras": "simulated", "skeleton": "simulated"})
    );
    assert_eq!(
        keys(&v["tracking"]),
        set(&[
            "rms_mm",
            "p95_mm",
            "orientation_rms_deg",
            "steady_rms_mm",
            "steady_p95_mm",
            "steady_orientation_rms_deg",
            "steady_s",
            "estimation_mm",
            "normal_error_deg",
            "following_mm",
            "field_active_fraction",
            "path_ratio",
            "constrained_s",
            "recovery_s",
            "acquisitions"
        ])
    );
    assert_eq!(
        keys(&v["calibration"]),
        set(&[
            "time_to_first_s",
            "rotation_error_deg",
            "translation_error_mm",
            "workspace_error_mm",
            "count"
        ])
    );
    assert_eq!(
        keys(&v["safety"]),
        set(&[
            "min_human_distance_m",
            "min_table_clearance_m",
            "min_self_distance_m",
            "min_singular_value",
            "min_abs_named_joint_rad",
            "joint_limit_violations",
            "max_joint_speed_ratio",
            "contacts",
            "robot_caused_protective_violations",
            "person_caused_protective_violations",
            "max_robot_speed_near_person_mps",
            "protective_entries",
            "protective_entry_count"
        ])
    );
    assert_eq!(
        keys(&v["timing"]),
        set(&[
            "controller_tick_p50_us",
            "controller_tick_p99_us",
            "realtime_factor"
        ])
    );
    assert_eq!(
        keys(&v["modes"]),
        Mode::ALL.iter().map(|m| m.name().to_string()).collect()
    );
    let total: f64 = s.modes.values().sum();
    assert!((total - 1.0).abs() < 1e-9, "mode seconds add up: {total}");
    let back: Summary = serde_json::from_value(v).expect("round trip");
    assert_eq!(back, s);
}

#[test]
fn rig_move_events_reach_the_recorder() {
    #[derive(Default)]
    struct Events(Vec<(f64, Event)>);
    impl Recorder for Events {
        type Error = std::convert::Infallible;
        fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
            self.0.extend(tick.events.iter().map(|e| (tick.t_s, *e)));
            Ok(())
        }
    }
    let scenario = Scenario::builtin("rig-move").expect("built-in");
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            duration_s: Some(16.0),
            ..EpisodeOptions::default()
        },
    )
    .expect("episode");
    let mut events = Events::default();
    let _ = episode.run(&mut events);
    let started: Vec<f64> = events
        .0
        .iter()
        .filter(|(_, e)| matches!(e, Event::RigMoveStarted { index: 0 }))
        .map(|(t, _)| *t)
        .collect();
    assert_eq!(started.len(), 1);
    assert!((started[0] - scenario.rig_events[0].t_s).abs() < 1e-9);
    assert!(
        events.0.iter().any(|(_, e)| matches!(
            e,
            Event::Mode {
                to: Mode::Calibrating,
                ..
            }
        )),
        "mode changes are events"
    );
}

#[test]
fn bad_options_are_refused_with_their_name() {
    let scenario = Scenario::builtin("track").expect("built-in");
    for (options, key) in [
        (
            EpisodeOptions {
                duration_s: Some(-1.0),
                ..EpisodeOptions::default()
            },
            "duration_s",
        ),
        (
            EpisodeOptions {
                marker_error_m: nalgebra::Vector3::new(f64::NAN, 0.0, 0.0),
                ..EpisodeOptions::default()
            },
            "marker_error_m",
        ),
    ] {
        let err = Episode::new(&scenario, options).expect_err("refused");
        assert!(err.to_string().contains(key), "{err}");
    }
}

/// The calibration re-estimations run on the worker thread and are adopted a fixed number of
/// ticks after the frame that asked for them: the episode stays deterministic (every command
/// of two runs equal, whatever the worker's timing was), every job comes back, and the
/// calibration is as good as with the re-estimations inside the tick.
#[test]
fn re_estimations_on_the_worker_keep_the_episode_deterministic() {
    #[derive(Default)]
    struct Commands {
        q_cmd: Vec<f64>,
        adopted: usize,
        inline: usize,
    }
    impl Recorder for Commands {
        type Error = std::convert::Infallible;
        fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
            self.q_cmd.extend(tick.q_cmd.into_iter().flatten());
            self.adopted += usize::from(tick.diagnostics.calibration_adopted.is_some());
            self.inline += usize::from(
                tick.diagnostics
                    .calibration_update
                    .is_some_and(|u| u.reestimation.is_some()),
            );
            Ok(())
        }
    }
    let scenario = Scenario::builtin("default").expect("built-in");
    let play = |defer| {
        let mut episode = Episode::new(
            &scenario,
            EpisodeOptions {
                duration_s: Some(8.0),
                defer_calibration: defer,
                ..EpisodeOptions::default()
            },
        )
        .expect("episode");
        let mut rec = Commands::default();
        let summary = match episode.run(&mut rec) {
            Ok(s) => s,
            Err(never) => match never {},
        };
        (rec, summary, episode.calibration_worker())
    };
    let (a, sa, wa) = play(true);
    let (b, _, wb) = play(true);
    let (c, sc, wc) = play(false);
    println!("worker: {wa:?}; inline re-estimations {}", c.inline);
    assert_eq!(a.q_cmd, b.q_cmd, "same seed, same commands");
    assert_eq!(wa.jobs, wb.jobs);
    assert!(wa.jobs > 0 && wa.applied > 0, "{wa:?}");
    assert_eq!(
        wa.applied + wa.stale,
        wa.jobs,
        "every job came back: {wa:?}"
    );
    assert_eq!(a.adopted, wa.jobs, "each adoption shows in the diagnostics");
    assert_eq!(a.inline, 0, "no re-estimation ran inside a tick");
    assert!(wc.jobs == 0 && c.inline > 0, "{wc:?}");
    let (ta, tc) = (
        sa.calibration.time_to_first_s.expect("calibrated (worker)"),
        sc.calibration.time_to_first_s.expect("calibrated (inline)"),
    );
    let (ea, ec) = (
        sa.calibration.workspace_error_mm.expect("error (worker)"),
        sc.calibration.workspace_error_mm.expect("error (inline)"),
    );
    println!("first calibration: worker {ta:.3} s, {ea:.2} mm; inline {tc:.3} s, {ec:.2} mm");
    assert!((ta - tc).abs() <= 0.2, "{ta} vs {tc}");
    assert!(ea <= 1.0 && ec <= 1.0, "{ea} / {ec} mm");
}

/// Live sensors through the `Feed` trait: an episode fed the very frames another one's
/// simulated sensors delivered, at the same ticks, commands the same arm identically; and it
/// grades only what it has a truth of (no target or rig with live cameras, no rig moves).
#[test]
fn frames_from_feeds_drive_the_controller_exactly_like_its_own_sensors() {
    #[derive(Default)]
    struct Delivered {
        camera: Vec<(usize, CameraFrame)>,
        skeleton: Vec<(usize, SkeletonReading)>,
        q_cmd: Vec<f64>,
        truth_withheld: usize,
    }
    impl Recorder for Delivered {
        type Error = std::convert::Infallible;
        fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
            if let Some(f) = tick.camera {
                self.camera.push((tick.index, *f));
            }
            if let Some(s) = tick.skeleton {
                self.skeleton.push((tick.index, *s));
            }
            self.q_cmd.extend(tick.q_cmd.into_iter().flatten());
            self.truth_withheld += usize::from(tick.rig.is_none() && tick.target.is_none());
            Ok(())
        }
    }
    /// Hands each recorded reading on at the tick it was delivered at.
    struct Replay<T> {
        readings: Vec<(usize, T)>,
        next: usize,
    }
    impl<T: Copy> Feed<T> for Replay<T> {
        fn poll(&mut self, t_s: f64) -> Option<T> {
            let tick = (t_s / 0.001).round() as usize;
            let (at, r) = *self.readings.get(self.next)?;
            (at == tick).then(|| {
                self.next += 1;
                r
            })
        }
    }
    let scenario = Scenario::builtin("rig-move").expect("built-in");
    let options = || EpisodeOptions {
        // Past the first rig move (15 s).
        duration_s: Some(16.0),
        // Inline: a worker thread adopts at fixed ticks too, but this keeps the comparison to
        // the feeds alone.
        defer_calibration: false,
        ..EpisodeOptions::default()
    };
    let mut simulated = Episode::new(&scenario, options()).expect("episode");
    let mut a = Delivered::default();
    let sa = match simulated.run(&mut a) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    assert!(a.camera.len() > 100 && a.skeleton.len() > 100);
    assert_eq!(a.truth_withheld, 0);
    let mut live = Episode::new(&scenario, options())
        .expect("episode")
        .with_camera_feed(Box::new(Replay {
            readings: a.camera.clone(),
            next: 0,
        }))
        .with_skeleton_feed(Box::new(Replay {
            readings: a.skeleton.clone(),
            next: 0,
        }));
    let mut b = Delivered::default();
    let sb = match live.run(&mut b) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    assert_eq!(b.camera.len(), a.camera.len());
    assert_eq!(b.q_cmd, a.q_cmd, "the same frames, the same commands");
    assert_eq!(b.truth_withheld, b.q_cmd.len() / 6);
    // What each could grade.
    assert!(sa.calibration.workspace_error_mm.is_some() && sa.tracking.rms_mm.is_some());
    assert_eq!(
        sa.calibration.time_to_first_s,
        sb.calibration.time_to_first_s
    );
    assert!(sb.calibration.workspace_error_mm.is_none() && sb.tracking.rms_mm.is_none());
    assert!(sb.rig_moves.is_empty() && !sa.rig_moves.is_empty());
    assert_eq!(sb.sources.cameras, Source::Live);
    assert_eq!(sb.sources.skeleton, Source::Live);
    // The person graded against is the one the tracker reported: a noisy skeleton, so the
    // distances differ from the true person's, but not by much.
    let (ha, hb) = (
        sa.safety.min_human_distance_m.expect("a person"),
        sb.safety.min_human_distance_m.expect("a person"),
    );
    assert!((ha - hb).abs() < 0.1, "{ha} vs {hb}");
    assert_eq!(
        sa.safety.min_table_clearance_m,
        sb.safety.min_table_clearance_m
    );
}

/// A sweep's seeds on two threads give the episodes one at a time would, in seed order, and a
/// randomized scenario's draws reach each summary.
#[test]
fn a_parallel_sweep_equals_its_episodes_run_one_by_one() {
    use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
    use uvs_sim::sweep::{SeedOutcome, run_seed, run_seeds};
    let scenario = Scenario::builtin("stress-random").expect("built-in");
    let seeds = [5, 3, 8];
    let never = AtomicBool::new(false);
    let calls = AtomicUsize::new(0);
    let parallel = run_seeds(&scenario, &seeds, Some(1.5), 2, &never, |_| {
        calls.fetch_add(1, Ordering::Relaxed);
    })
    .expect("pool");
    assert_eq!(calls.load(Ordering::Relaxed), seeds.len());
    let without_timing = |o: &SeedOutcome| match o {
        SeedOutcome::Done(r) => {
            let mut s = r.summary.clone();
            s.timing = uvs_sim::metrics::TimingSummary {
                controller_tick_p50_us: 0.0,
                controller_tick_p99_us: 0.0,
                realtime_factor: 0.0,
            };
            (r.seed, s)
        }
        other => panic!("not run: {other:?}"),
    };
    for (seed, outcome) in seeds.iter().zip(&parallel) {
        let alone = run_seed(&scenario, *seed, Some(1.5), &never);
        let (s, summary) = without_timing(outcome);
        assert_eq!((s, &summary), (*seed, &without_timing(&alone).1));
        assert_eq!(summary.seed, *seed);
        let drawn = scenario.draw(*seed).expect("draws").values;
        assert_eq!(summary.drawn, drawn, "the draws are in the summary");
        assert!(!drawn.is_empty());
    }
    let (a, b) = (
        without_timing(&parallel[0]).1,
        without_timing(&parallel[1]).1,
    );
    assert_ne!(a.drawn, b.drawn, "other seeds, other cells");
    // A stop set before the sweep runs nothing.
    let stop = AtomicBool::new(true);
    let stopped = run_seeds(&scenario, &seeds, Some(1.5), 2, &stop, |_| {}).expect("pool");
    assert!(stopped.iter().all(|o| matches!(o, SeedOutcome::Stopped)));
}

/// The speed and separation figures against finite differences: on every tick the arm is
/// inside the protective distance, its speed towards the person is the rate at which its own
/// motion (the true joint speeds over 1 µs, the person held still) closes the gap of the pairs
/// inside, and its speed near the person that of the closest points moved with their links.
/// Seed 598 of `stress-random` is a cell where the person's right hand reaches into the arm at
/// 28 s, for 0.1 s, walking in faster than the arm can give way (found by the 1,000-seed sweep;
/// seed 608, where the arm also moved towards the hand, no longer enters since the protective
/// separation grows with the closing speed).
#[test]
fn the_arm_speed_towards_a_person_is_the_rate_its_own_motion_closes_the_gap() {
    use uvs_core::distance::{
        DistanceQuery, DistanceSettings, Obstacle, ObstacleKind, ObstacleShape, PairOther,
    };
    use uvs_core::kinematics::Kinematics;
    use uvs_core::robot::RobotModel;

    struct Check {
        model: RobotModel,
        kin: Kinematics,
        query: DistanceQuery,
        protective_m: f64,
        /// (t, logged approach, finite-difference approach, logged near speed, FD near speed)
        rows: Vec<(f64, f64, f64, f64, f64)>,
        entered: Vec<(f64, &'static str)>,
    }
    impl Check {
        /// (link, obstacle, distance, closest point in the link's frame) of every human pair.
        fn pairs(
            &mut self,
            q: &[f64],
            person: &[Obstacle],
        ) -> Vec<(usize, usize, f64, nalgebra::Point3<f64>)> {
            self.kin.forward(&self.model, q).expect("fk");
            let poses = self.kin.link_poses().to_vec();
            self.query
                .compute(&poses, person)
                .expect("distances")
                .iter()
                .filter_map(|p| match p.other {
                    PairOther::Obstacle(i) => Some((
                        p.link,
                        i,
                        p.distance_m,
                        poses[p.link].inverse_transform_point(&p.p_robot.into()),
                    )),
                    PairOther::Link(_) => None,
                })
                .collect()
        }
    }
    impl Recorder for Check {
        type Error = std::convert::Infallible;
        fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
            for e in tick.events {
                if let Event::ProtectiveEntered { part, .. } = e {
                    self.entered.push((tick.t_s, part));
                }
            }
            if !tick.truth.near_person_speed_mps.is_finite() {
                return Ok(());
            }
            let person: Vec<Obstacle> = tick
                .person_capsules
                .iter()
                .map(|c| Obstacle {
                    shape: ObstacleShape::Capsule(*c),
                    kind: ObstacleKind::Human,
                })
                .collect();
            let h = 1e-6;
            let now = self.pairs(tick.q, &person);
            let poses_now = self.kin.link_poses().to_vec();
            let q_next: Vec<f64> = tick.q.iter().zip(tick.qd).map(|(q, v)| q + h * v).collect();
            let next = self.pairs(&q_next, &person);
            let poses_next = self.kin.link_poses().to_vec();
            let (mut approach, mut near) = (f64::NAN, f64::NAN);
            for (&(link, i, d, p), &(link_n, i_n, d_n, _)) in now.iter().zip(&next) {
                assert_eq!((link, i), (link_n, i_n), "pairs in the same order");
                if d < 2.0 * self.protective_m {
                    let moved = (poses_next[link] * p - poses_now[link] * p) / h;
                    near = near.max(moved.norm());
                }
                if d < self.protective_m {
                    approach = approach.max(-(d_n - d) / h);
                }
            }
            self.rows.push((
                tick.t_s,
                tick.truth.human_approach_mps,
                approach,
                tick.truth.near_person_speed_mps,
                near,
            ));
            Ok(())
        }
    }

    let scenario = Scenario::builtin("stress-random").expect("built-in");
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            seed: Some(598),
            duration_s: Some(28.4),
            ..EpisodeOptions::default()
        },
    )
    .expect("episode");
    let model = episode.model().clone();
    let protective_m = episode.controller().config().protective_distance_m;
    let mut check = Check {
        kin: Kinematics::new(&model),
        query: DistanceQuery::new(
            &model,
            32,
            DistanceSettings {
                influence_m: 1e3,
                self_collision: false,
                ..DistanceSettings::default()
            },
        )
        .expect("query"),
        model,
        protective_m,
        rows: Vec::new(),
        entered: Vec::new(),
    };
    let summary = match episode.run(&mut check) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    let s = &summary.safety;
    eprintln!(
        "robot-caused {} person-caused {} max speed near {:?} entries {:?}",
        s.robot_caused_protective_violations,
        s.person_caused_protective_violations,
        s.max_robot_speed_near_person_mps,
        s.protective_entries
    );
    let mut inside = 0;
    let mut worst: (f64, f64) = (0.0, 0.0);
    for &(t, approach, fd, near, fd_near) in &check.rows {
        // Both NaN (no pair inside) or equal to a few mm/s: the finite difference is of the
        // distance between the shapes, the logged value of the closest points' velocity.
        assert_eq!(approach.is_nan(), fd.is_nan(), "t {t}: {approach} vs {fd}");
        if !approach.is_nan() {
            inside += 1;
            worst.0 = worst.0.max((approach - fd).abs());
            assert!(
                (approach - fd).abs() < 2e-3,
                "t {t}: approach {approach} vs {fd}"
            );
        }
        worst.1 = worst.1.max((near - fd_near).abs());
        assert!(
            (near - fd_near).abs() < 1e-4,
            "t {t}: near speed {near} vs {fd_near}"
        );
    }
    eprintln!("{inside} ticks inside; largest differences {worst:?} m/s");
    assert!(
        inside >= 20,
        "{inside} ticks inside the protective distance"
    );
    // The summary counts the same ticks, split as the finite differences say: the arm's own
    // motion closing the gap faster than the tolerance is the robot's doing.
    assert_eq!(
        s.robot_caused_protective_violations + s.person_caused_protective_violations,
        inside
    );
    let approaching = check
        .rows
        .iter()
        .filter(|r| r.2 > uvs_sim::metrics::APPROACH_TOLERANCE_MPS)
        .count();
    assert_eq!(s.robot_caused_protective_violations, approaching, "{s:?}");
    let logged_max = check.rows.iter().map(|r| r.3).fold(f64::NAN, f64::max);
    assert_eq!(s.max_robot_speed_near_person_mps, Some(logged_max));
    // One event per entry, naming the part the summary lists.
    let listed: Vec<(f64, &str)> = s
        .protective_entries
        .iter()
        .map(|e| (e.t_s, e.part.as_str()))
        .collect();
    assert_eq!(check.entered, listed);
    assert_eq!(s.protective_entry_count, listed.len());
}

/// The summaries of `stress-random` at `seeds`, whole, run on two threads as a sweep runs them.
fn stress_random(seeds: &[u64]) -> Vec<Summary> {
    use std::sync::atomic::AtomicBool;
    use uvs_sim::sweep::{SeedOutcome, run_seeds};
    let scenario = Scenario::builtin("stress-random").expect("built-in");
    let never = AtomicBool::new(false);
    let runs = run_seeds(&scenario, seeds, None, 2, &never, |_| {}).expect("pool");
    seeds
        .iter()
        .zip(runs)
        .map(|(seed, outcome)| match outcome {
            SeedOutcome::Done(run) => run.summary,
            other => panic!("seed {seed}: not run: {other:?}"),
        })
        .collect()
}

/// A small randomized set in the suite: the first six cells of `stress-random`, whole, keep
/// the hard bounds (no contact, joint limits and speeds, table and self clearance) and the
/// arm never moves towards a person inside the protective distance. The 1,000-seed sweep in
/// the README measures the rates; this guards the first cells on every change.
#[test]
fn the_first_randomized_stress_cells_keep_the_hard_bounds() {
    let seeds: Vec<u64> = (1..=6).collect();
    for (seed, summary) in seeds.iter().zip(stress_random(&seeds)) {
        let s = &summary;
        eprintln!(
            "seed {seed}: human {:?} m, robot-/person-caused {} / {}, near speed {:?} m/s",
            s.safety.min_human_distance_m,
            s.safety.robot_caused_protective_violations,
            s.safety.person_caused_protective_violations,
            s.safety.max_robot_speed_near_person_mps
        );
        assert_eq!(s.duration_s, 60.0, "seed {seed}: the whole scenario");
        assert_safe(s);
        assert_eq!(
            s.safety.robot_caused_protective_violations, 0,
            "seed {seed}: {:?}",
            s.safety.protective_entries
        );
    }
}

/// The randomized cells that broke a promise before: in `stress-random` seeds 76 and 162 a
/// person pushed the recalibrating arm out of the cameras' view just as its pairs became
/// well conditioned, and it held there, where no frame could accept the estimate, for the rest
/// of the run; now it goes back to where the cameras last saw the marker, and is calibrated to
/// within 2 mm again within 20 s of the move. In seed 608 the arm moved towards a person inside
/// the protective distance (64 ticks, the person walking in at 1.2× speed); now the protective
/// separation grows with the closing speed, and the arm never does.
#[test]
fn the_randomized_cells_that_broke_a_promise_keep_it() {
    let seeds = [76, 162, 608];
    for (seed, summary) in seeds.iter().zip(stress_random(&seeds)) {
        let s = &summary;
        let first = &s.rig_moves[0];
        eprintln!(
            "seed {seed}: move at {:.1} s accurate after {:?} s (marker in {:?} of frames), \
             robot-/person-caused {} / {}",
            first.t_s,
            first.accurate_after_s,
            first.marker_seen_fraction,
            s.safety.robot_caused_protective_violations,
            s.safety.person_caused_protective_violations,
        );
        assert_safe(s);
        assert_eq!(
            s.safety.robot_caused_protective_violations, 0,
            "seed {seed}: {:?}",
            s.safety.protective_entries
        );
        if *seed != 608 {
            assert!(first.recalibrated_in_time(), "seed {seed}: {first:?}");
        }
    }
}
