//! Scenario files: every built-in parses and validates, the default covers the paper's phases,
//! bad files are refused with the source, key and reason, and the script is continuous.

use nalgebra::{Isometry3, Point3, UnitQuaternion, Vector3};
use uvs_sim::scenario::{
    Camera, KINECT_V2_JOINTS, Scenario, ScenarioError, builtin, builtin_names,
};

fn default() -> Scenario {
    Scenario::builtin("default").expect("default scenario is valid")
}

/// A small valid scenario to break in the error tests.
const MINIMAL: &str = r#"
name = "minimal"
description = "test"
duration_s = 10.0

[rig]
position_m = [1.6, -1.2, 0.8]
look_at_m = [0.6, 0.0, 0.3]

[[rig_events]]
t_s = 2.0
duration_s = 1.0
translation_m = [0.1, 0.0, 0.0]

[[rig_events]]
t_s = 5.0
duration_s = 2.0
translation_m = [0.2, 0.3, 0.0]
rpy_deg = [0.0, 0.0, 30.0]

[person]
keyframes = [
  { t_s = 0.0, position_m = [1.3, 0.0], heading_deg = 180.0 },
  { t_s = 5.0, position_m = [1.3, 0.5], heading_deg = 180.0 },
]

[target]
mode = "in_hand"
"#;

fn parse(text: &str) -> Result<Scenario, ScenarioError> {
    Scenario::from_toml_str(text, "test.toml")
}

fn error_text(text: &str) -> String {
    parse(text).expect_err("must be refused").to_string()
}

#[test]
fn every_builtin_parses_validates_and_matches_its_listing() {
    let names: Vec<_> = builtin_names().collect();
    for expected in [
        "default",
        "track",
        "rig-move",
        "human-avoid",
        "table",
        "singularity",
        "self-collision",
        "occlusion",
        "stress",
    ] {
        assert!(
            names.iter().any(|(n, _)| *n == expected),
            "{expected} missing"
        );
    }
    for (name, description) in names {
        let text = builtin(name).expect("listed");
        let s = Scenario::from_toml_str(text, name).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s.name, name);
        assert_eq!(
            s.description, description,
            "{name}: listing and file differ"
        );
        assert!(s.duration_s > 0.0);
        // The script evaluates to finite values over the whole episode.
        let mut t = 0.0;
        while t <= s.duration_s {
            assert!(
                s.person_skeleton(t)
                    .iter()
                    .all(|p| p.iter().all(|v| v.is_finite()))
            );
            assert!(
                s.target_pose(t)
                    .translation
                    .vector
                    .iter()
                    .all(|v| v.is_finite())
            );
            assert!(
                s.rig_pose(t)
                    .translation
                    .vector
                    .iter()
                    .all(|v| v.is_finite())
            );
            t += 0.1;
        }
    }
    assert!(builtin("nope").is_none());
    assert!(matches!(
        Scenario::builtin("nope"),
        Err(ScenarioError::UnknownBuiltin { .. })
    ));
}

#[test]
fn the_builtin_files_load_from_disk_too() {
    let dir = concat!(env!("CARGO_MANIFEST_DIR"), "/../../data/scenarios");
    for (name, _) in builtin_names() {
        let s = Scenario::load(format!("{dir}/{name}.toml")).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(s, Scenario::builtin(name).expect("valid"));
    }
    let e = Scenario::load(format!("{dir}/missing.toml")).expect_err("no such file");
    assert!(e.to_string().contains("missing.toml"), "{e}");
}

fn sample(s: &Scenario, dt: f64) -> impl Iterator<Item = f64> + '_ {
    let n = (s.duration_s / dt).round() as usize;
    (0..=n).map(move |i| i as f64 * dt)
}

#[test]
fn the_default_scenario_covers_every_phase_of_the_experiment() {
    let s = default();
    assert!((50.0..=70.0).contains(&s.duration_s));
    assert!(
        !s.controller.fixed_calibration,
        "starts uncalibrated: no fixed base_T_cam"
    );
    // The target starts in front of the robot, above the table, with the tracking goal (the
    // controller's standoff in front of the marker, along its normal) within reach.
    let pose = s.target_pose(5.0);
    let p0 = pose.translation.vector;
    let standoff = uvs_core::controller::ControllerConfig::default().tracking_standoff_m;
    let goal = p0 + pose.rotation * Vector3::z() * standoff;
    assert!(goal.norm() < 1.0 && p0.z > s.table_height_m, "{p0} {goal}");
    // The person walks while carrying the target.
    let walked = (s.person_skeleton(16.0)[0] - s.person_skeleton(12.0)[0]).norm();
    assert!(walked > 0.5, "walked {walked} m");
    // The target dips below the table top.
    assert!(
        sample(&s, 0.05).any(|t| s.target_pose(t).translation.z < s.table_height_m),
        "never below the table"
    );
    // The target is pulled out of reach.
    assert!(
        sample(&s, 0.05).any(|t| s.target_pose(t).translation.vector.norm() > 1.2),
        "never out of reach"
    );
    // The target comes close to the robot base: the tracking goal within 0.35 m of the J1
    // axis, where the base column's field and margin must keep the arm out.
    let goal_at = |t: f64| {
        let pose = s.target_pose(t);
        pose.translation.vector + pose.rotation * Vector3::z() * standoff
    };
    assert!(
        sample(&s, 0.05).any(|t| goal_at(t).xy().norm() < 0.35),
        "never close to the base"
    );
    // The rig is moved after tracking started, and the episode continues after it.
    let e = s.rig_events.first().expect("a rig event");
    assert!(e.t_s > 30.0 && e.t_s + e.duration_s + 3.0 < s.duration_s);
    let moved = s.rig_pose(s.duration_s).translation.vector - s.rig_pose(0.0).translation.vector;
    assert!(moved.norm() > 0.2);
    // The other (left, non-target) hand passes close to where the arm is tracking: within
    // 0.3 m of the tracking goal.
    let closest = sample(&s, 0.05)
        .map(|t| (s.person_skeleton(t)[7] - goal_at(t)).norm())
        .fold(f64::INFINITY, f64::min);
    assert!(closest < 0.3, "left hand comes only to {closest} m");
}

#[test]
fn the_target_in_hand_follows_the_hand_joint() {
    let s = default();
    for t in [0.0, 5.0, 17.3, 31.0, 45.0] {
        let hand = s.person_skeleton(t)[11];
        let target = s.target_pose(t).translation.vector;
        assert!((hand - target).norm() < 0.1, "t = {t}");
    }
}

#[test]
fn an_unknown_key_is_refused_by_name() {
    let text = MINIMAL.replace("[rig]\n", "[rig]\nfocal_px = 500.0\n");
    let e = error_text(&text);
    assert!(e.contains("focal_px"), "{e}");
    assert!(e.contains("test.toml"), "{e}");
    assert!(e.contains("line"), "TOML position kept: {e}");
    // Inside an inline keyframe too.
    let text = MINIMAL.replace(
        "heading_deg = 180.0 },\n  { t_s = 5.0",
        "heading_deg = 180.0, speed = 1.0 },\n  { t_s = 5.0",
    );
    let err = parse(&text).expect_err("refused");
    assert!(err.to_string().contains("unknown field `speed`"), "{err}");
    match &err {
        ScenarioError::Parse { key, .. } => {
            assert_eq!(key.as_deref(), Some("person.keyframes[0].speed"), "{err}")
        }
        other => panic!("{other}"),
    }
}

#[test]
fn a_missing_key_is_named_at_its_table() {
    // At the top: named by the message, not at the first key of the file.
    let text = MINIMAL
        .lines()
        .filter(|l| !l.starts_with("description"))
        .collect::<Vec<_>>()
        .join("\n");
    let err = parse(&text).expect_err("refused");
    match &err {
        ScenarioError::Parse { key, message, .. } => {
            assert_eq!(key, &None, "{err}");
            assert!(message.contains("missing field `description`"), "{err}");
        }
        other => panic!("{other}"),
    }
    // Inside a table: the table is the key.
    let start = MINIMAL.find("keyframes").expect("has keyframes");
    let end = start + MINIMAL[start..].find("]\n").expect("list ends") + 2;
    let text = format!("{}{}", &MINIMAL[..start], &MINIMAL[end..]);
    let err = parse(&text).expect_err("refused");
    match &err {
        ScenarioError::Parse { key, message, .. } => {
            assert_eq!(key.as_deref(), Some("person"), "{err}");
            assert!(message.contains("missing field `keyframes`"), "{err}");
        }
        other => panic!("{other}"),
    }
}

#[test]
fn a_wrong_type_names_the_key_and_the_expected_type() {
    let text = MINIMAL.replace("duration_s = 10.0", "duration_s = \"ten\"");
    let err = parse(&text).expect_err("refused");
    let e = err.to_string();
    assert!(e.contains("duration_s"), "{e}");
    assert!(e.contains("f64") || e.contains("float"), "{e}");
    assert!(e.contains("line 4"), "{e}");
    let text = MINIMAL.replace(
        "t_s = 5.0\nduration_s = 2.0",
        "t_s = 5.0\nduration_s = true",
    );
    let err = parse(&text).expect_err("refused");
    match &err {
        ScenarioError::Parse { key, .. } => {
            assert_eq!(key.as_deref(), Some("rig_events[1].duration_s"), "{err}")
        }
        other => panic!("{other}"),
    }
}

#[test]
fn an_out_of_range_value_names_the_key_path() {
    let cases = [
        (
            MINIMAL.replace(
                "t_s = 5.0\nduration_s = 2.0",
                "t_s = 5.0\nduration_s = -2.0",
            ),
            "rig_events[1].duration_s",
        ),
        (
            MINIMAL.replace("duration_s = 10.0", "duration_s = 0.0"),
            "duration_s",
        ),
        (
            MINIMAL.replace("[rig]\n", "[rig]\ndetection_probability = 1.5\n"),
            "rig.detection_probability",
        ),
        (
            MINIMAL.replace("[rig]\n", "[rig]\nhfov_deg = nan\n"),
            "rig.hfov_deg",
        ),
        (
            MINIMAL.replace("[rig]\n", "[rig]\npixel_noise_px = -0.1\n"),
            "rig.pixel_noise_px",
        ),
        (
            MINIMAL.replace(
                "[target]\n",
                "[skeleton]\ndropout_probability = -0.5\n[target]\n",
            ),
            "skeleton.dropout_probability",
        ),
        (
            MINIMAL.replace(
                "heading_deg = 180.0 },\n  { t_s = 5.0",
                "heading_deg = inf },\n  { t_s = 5.0",
            ),
            "person.keyframes[0].heading_deg",
        ),
        (
            MINIMAL.replace("t_s = 5.0, position_m", "t_s = 11.0, position_m"),
            "person.keyframes[1].t_s",
        ),
        (
            MINIMAL.replace("mode = \"in_hand\"", "mode = \"keyframes\""),
            "target.keyframes",
        ),
    ];
    for (text, key) in cases {
        let err = parse(&text).expect_err(key);
        let e = err.to_string();
        assert!(e.contains("test.toml"), "{e}");
        assert!(e.contains(&format!("`{key}`")), "expected `{key}` in: {e}");
        assert!(matches!(err, ScenarioError::Invalid { .. }), "{e}");
    }
}

#[test]
fn keyframes_out_of_order_are_refused() {
    let text = MINIMAL.replace("t_s = 5.0, position_m", "t_s = 0.0, position_m");
    let e = error_text(&text);
    assert!(e.contains("person.keyframes[1].t_s"), "{e}");
    assert!(e.contains("increasing"), "{e}");
    // Overlapping rig events.
    let text = MINIMAL.replace("t_s = 5.0\nduration_s = 2.0", "t_s = 2.5\nduration_s = 2.0");
    let e = error_text(&text);
    assert!(e.contains("rig_events[1].t_s"), "{e}");
}

/// Largest joint speed of the scripted skeleton (finite differences at 100 Hz).
fn max_joint_speed(s: &Scenario) -> f64 {
    let dt = 0.01;
    let mut prev = s.person_skeleton(0.0);
    let mut worst: f64 = 0.0;
    for t in sample(s, dt).skip(1) {
        let now = s.person_skeleton(t);
        for j in 0..KINECT_V2_JOINTS {
            worst = worst.max((now[j] - prev[j]).norm() / dt);
        }
        prev = now;
    }
    worst
}

#[test]
fn the_scripted_motion_is_continuous() {
    for (name, _) in builtin_names() {
        let s = Scenario::builtin(name).expect("valid");
        let bound = if name == "stress" { 5.0 } else { 3.0 };
        let v = max_joint_speed(&s);
        assert!(v <= bound, "{name}: a joint moves at {v} m/s");
        // The target too (it is in a hand or on its own keyframes).
        let dt = 0.01;
        let mut prev = s.target_pose(0.0);
        for t in sample(&s, dt).skip(1) {
            let now = s.target_pose(t);
            let speed = (now.translation.vector - prev.translation.vector).norm() / dt;
            let rate = now.rotation.angle_to(&prev.rotation) / dt;
            assert!(
                speed <= bound && rate <= 10.0,
                "{name} at {t}: {speed} m/s, {rate} rad/s"
            );
            prev = now;
        }
    }
}

#[test]
fn the_skeleton_is_a_plausible_body() {
    let s = default();
    for t in [0.0, 10.0, 24.0, 31.0, 40.0] {
        let j = s.person_skeleton(t);
        let floor = s.floor_height_m;
        // Head above the shoulders above the pelvis; feet on the floor.
        assert!(j[3].z > j[20].z && j[20].z > j[0].z, "t = {t}");
        assert!((j[15].z - floor).abs() < 0.05 && (j[19].z - floor).abs() < 0.05);
        // Arm segment lengths are constant (the arm solver keeps its links).
        let upper = (j[5] - j[4]).norm();
        let fore = (j[6] - j[5]).norm();
        assert!(
            (upper - 0.30).abs() < 1e-9 && (fore - 0.26).abs() < 1e-9,
            "t = {t}"
        );
    }
}

#[test]
fn a_carried_rig_move_starts_and_ends_at_the_given_poses() {
    let s = parse(MINIMAL).expect("valid");
    let p0 = s.rig.base_T_cam;
    assert_eq!(s.rig_pose(0.0), p0);
    assert_eq!(s.rig_pose(2.0), p0, "move starts at its t_s");
    let after_first = Isometry3::from_parts(
        (p0.translation.vector + Vector3::new(0.1, 0.0, 0.0)).into(),
        p0.rotation,
    );
    let close = |a: &Isometry3<f64>, b: &Isometry3<f64>| {
        (a.translation.vector - b.translation.vector).norm() < 1e-12
            && a.rotation.angle_to(&b.rotation) < 1e-12
    };
    assert!(close(&s.rig_pose(3.0), &after_first));
    assert!(close(&s.rig_pose(5.0), &after_first));
    let yaw = UnitQuaternion::from_euler_angles(0.0, 0.0, 30f64.to_radians());
    let after_second = Isometry3::from_parts(
        (after_first.translation.vector + Vector3::new(0.2, 0.3, 0.0)).into(),
        yaw * after_first.rotation,
    );
    assert!(close(&s.rig_pose(7.0), &after_second));
    assert!(close(&s.rig_pose(10.0), &after_second));
    // Smooth in between: halfway in time is halfway in space (smoothstep is symmetric), and
    // the camera centre moves on the straight line.
    let mid = s.rig_pose(6.0).translation.vector;
    let expect = (after_first.translation.vector + after_second.translation.vector) / 2.0;
    assert!((mid - expect).norm() < 1e-12);
    // Zero speed at both ends of a carried move.
    let v_start =
        (s.rig_pose(5.001).translation.vector - s.rig_pose(5.0).translation.vector).norm() / 0.001;
    assert!(v_start < 0.01, "{v_start}");
    // The rig looks at its look_at point (camera z axis towards it, image y down).
    let look = Point3::new(0.6, 0.0, 0.3);
    let in_cam = p0.inverse() * look;
    assert!(in_cam.x.abs() < 1e-9 && in_cam.y.abs() < 1e-9 && in_cam.z > 0.0);
    let down_in_cam = p0.inverse_transform_vector(&-Vector3::z());
    assert!(down_in_cam.y > 0.0, "image y points down");
}

#[test]
fn an_instant_rig_move_and_occlusions_switch_at_their_times() {
    let s = Scenario::builtin("rig-move").expect("valid");
    let knock = s.rig_events[0];
    assert_eq!(knock.duration_s, 0.0);
    assert_eq!(s.rig_pose(knock.t_s - 1e-9), s.rig.base_T_cam);
    assert!(
        (s.rig_pose(knock.t_s).translation.vector - s.rig.base_T_cam.translation.vector).norm()
            > 0.09
    );
    let o = Scenario::builtin("occlusion").expect("valid");
    assert!(!o.occluded(11.9, Camera::Left));
    assert!(o.occluded(12.0, Camera::Left) && !o.occluded(12.0, Camera::Right));
    assert!(o.occluded(17.0, Camera::Right) && !o.occluded(17.0, Camera::Left));
    assert!(o.occluded(21.0, Camera::Left) && o.occluded(21.0, Camera::Right));
    assert!(!o.occluded(23.0, Camera::Left));
}

#[test]
fn the_script_is_deterministic() {
    let a = Scenario::builtin("stress").expect("valid");
    let b = Scenario::builtin("stress").expect("valid");
    for t in [0.0, 13.37, 44.7, 60.0] {
        assert_eq!(a.person_skeleton(t), b.person_skeleton(t));
        assert_eq!(a.target_pose(t), b.target_pose(t));
        assert_eq!(a.rig_pose(t), b.rig_pose(t));
    }
}

#[test]
fn defaults_apply_and_reach_the_controller_config() {
    let s = parse(MINIMAL).expect("valid");
    assert_eq!(s.rig.rate_hz, 30.0);
    assert!((s.rig.latency_s - 1.0 / 30.0).abs() < 1e-15, "one frame");
    assert_eq!(s.rig.pixel_noise_px, 0.3);
    assert_eq!(s.rig.rig.left().width(), 640);
    assert_eq!(s.skeleton.noise_m, 0.03);
    assert_eq!(s.skeleton.rate_hz, 30.0);
    assert_eq!(s.q0_rad.len(), 6);
    let c = s.controller_config(uvs_core::controller::ControllerConfig::default());
    assert_eq!(c.table_height_m, Some(0.0));
    assert!(c.fixed_base_T_cam.is_none());
    c.validate().expect("a valid controller config");
}

#[test]
fn controller_overrides_and_a_relative_urdf_are_applied() {
    let text = MINIMAL.replace(
        "[target]\n",
        "[robot]\nurdf = \"../robots/tx90.urdf\"\nq0_deg = [0.0, 15.0, 85.0, 0.0, 80.0, 0.0]\n[controller]\nsafety_filter = \"none\"\nprotective_distance_m = 0.2\nfixed_calibration = true\n[target]\n",
    );
    let s = parse(&text).expect("valid");
    let c = s.controller_config(uvs_core::controller::ControllerConfig::default());
    assert_eq!(c.safety.kind, uvs_core::safety::SafetyFilterKind::None);
    assert_eq!(c.protective_distance_m, 0.2);
    assert_eq!(c.fixed_base_T_cam, Some(s.rig.base_T_cam));
    let dir = std::env::temp_dir().join(format!("uvs-scenario-test-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let file = dir.join("s.toml");
    std::fs::write(&file, &text).expect("write");
    let loaded = Scenario::load(&file).expect("valid");
    assert_eq!(
        loaded.urdf.as_deref(),
        Some(
            dir.join("../robots/tx90.urdf")
                .display()
                .to_string()
                .as_str()
        )
    );
    std::fs::remove_dir_all(&dir).expect("clean up");
    let e = error_text(&MINIMAL.replace(
        "[target]\n",
        "[controller]\nsafety_filter = \"cbf\"\n[target]\n",
    ));
    assert!(e.contains("cbf") && e.contains("qp"), "{e}");
}

// ---------------------------------------------------------------------------------------------
// [randomize]
// ---------------------------------------------------------------------------------------------

fn randomized(table: &str) -> Result<Scenario, ScenarioError> {
    parse(&format!("{MINIMAL}\n[randomize]\n{table}\n"))
}

#[test]
fn a_scenario_without_randomize_draws_itself() {
    let s = parse(MINIMAL).expect("valid");
    assert!(!s.is_randomized());
    let d = s.draw(7).expect("draws");
    assert_eq!(d.scenario, s);
    assert!(d.values.is_empty() && d.marker_error_m.is_none());
}

#[test]
fn draws_are_fixed_by_the_seed_inside_their_ranges_and_applied() {
    let s = randomized(
        "person_height_m = [1.5, 1.9]\nrig_x_m = [-0.2, 0.2]\npixel_noise_px = { mean = 0.8, sd = 0.3, min = 0.4, max = 1.2 }\n\
         camera_latency_s = [0.02, 0.05]\nskeleton_noise_m = [0.01, 0.04]\nmarker_error_mm = [-5, 5]\n\
         q0_offset_deg = [-3, 3]\nrig_event_scale = [0.5, 1.5]\nrig_event_shift_s = [-0.5, 0.5]",
    )
    .expect("valid");
    assert!(s.is_randomized());
    assert_eq!(s.randomized_keys().len(), 9);
    let base = parse(MINIMAL).expect("valid");
    let a = s.draw(3).expect("draws");
    assert_eq!(a, s.draw(3).expect("draws"), "same seed, same cell");
    let b = s.draw(4).expect("draws");
    assert_ne!(a.values, b.values, "another seed, another cell");
    assert!(!a.scenario.is_randomized());
    for (k, v) in &a.values {
        let (lo, hi) = match k.split('[').next().expect("name") {
            "person_height_m" => (1.5, 1.9),
            "rig_x_m" => (-0.2, 0.2),
            "pixel_noise_px" => (0.4, 1.2),
            "camera_latency_s" => (0.02, 0.05),
            "skeleton_noise_m" => (0.01, 0.04),
            "marker_error_mm" => (-5.0, 5.0),
            "q0_offset_deg" => (-3.0, 3.0),
            "rig_event_scale" => (0.5, 1.5),
            "rig_event_shift_s" => (-0.5, 0.5),
            other => panic!("unexpected draw {other}"),
        };
        assert!((lo..=hi).contains(v), "{k} = {v} outside [{lo}, {hi}]");
    }
    // One value per rig move, axis and joint.
    assert_eq!(a.values.len(), 5 + 2 + 2 + 3 + 6);
    let d = &a.scenario;
    assert_eq!(d.person_height_m, a.values["person_height_m"]);
    assert_eq!(d.rig.pixel_noise_px, a.values["pixel_noise_px"]);
    assert_eq!(d.rig.latency_s, a.values["camera_latency_s"]);
    assert_eq!(d.skeleton.noise_m, a.values["skeleton_noise_m"]);
    // The rig moved along x, its aim kept.
    let shift = d.rig.base_T_cam.translation.vector - base.rig.base_T_cam.translation.vector;
    assert!((shift - Vector3::new(a.values["rig_x_m"], 0.0, 0.0)).norm() < 1e-12);
    assert!(
        d.rig
            .base_T_cam
            .rotation
            .angle_to(&base.rig.base_T_cam.rotation)
            < 1e-9
    );
    // The rig moves shifted and scaled, the start joints offset.
    for i in 0..2 {
        let (e, e0) = (&d.rig_events[i], &base.rig_events[i]);
        assert!((e.t_s - e0.t_s - a.values[&format!("rig_event_shift_s[{i}]")]).abs() < 1e-12);
        let scale = a.values[&format!("rig_event_scale[{i}]")];
        assert!((e.translation_m - e0.translation_m * scale).norm() < 1e-12);
    }
    for (i, (q, q0)) in d.q0_rad.iter().zip(&base.q0_rad).enumerate() {
        let offset = a.values[&format!("q0_offset_deg[{i}]")];
        assert!((q - q0 - offset.to_radians()).abs() < 1e-12);
    }
    let e = a.marker_error_m.expect("drawn");
    for i in 0..3 {
        assert!((e[i] - a.values[&format!("marker_error_mm[{i}]")] * 1e-3).abs() < 1e-15);
    }
}

#[test]
fn each_key_draws_from_its_own_stream() {
    let one = randomized("person_height_m = [1.5, 1.9]").expect("valid");
    let two = randomized("person_height_m = [1.5, 1.9]\nrig_y_m = [-0.1, 0.1]").expect("valid");
    for seed in 0..5 {
        assert_eq!(
            one.draw(seed).expect("draws").values["person_height_m"],
            two.draw(seed).expect("draws").values["person_height_m"],
            "adding a key changed another key's draw"
        );
    }
}

#[test]
fn speed_and_path_scales_scale_the_script_about_its_centre() {
    let s =
        randomized("person_speed_scale = [1.5, 1.5]\nhand_path_scale = [2.0, 2.0]").expect("valid");
    let base = parse(MINIMAL).expect("valid");
    let d = s.draw(0).expect("draws").scenario;
    // Two keyframes 0.5 m apart about their centre: 0.75 m apart after, same centre.
    let (a, b) = (&d.person_keyframes[0], &d.person_keyframes[1]);
    assert!(((b.position_m - a.position_m).norm() - 0.75).abs() < 1e-12);
    let centre =
        |k: &[uvs_sim::scenario::PersonKeyframe]| (k[0].position_m + k[1].position_m) / 2.0;
    assert!((centre(&d.person_keyframes) - centre(&base.person_keyframes)).norm() < 1e-12);
    assert_eq!(a.t_s, base.person_keyframes[0].t_s, "the timing is kept");
}

#[test]
fn a_truncated_normal_has_its_mean_and_stays_in_its_bounds() {
    let s = randomized("pixel_noise_px = { mean = 0.8, sd = 0.1, min = 0.5, max = 1.1 }")
        .expect("valid");
    let draws: Vec<f64> = (0..2000)
        .map(|seed| s.draw(seed).expect("draws").values["pixel_noise_px"])
        .collect();
    let n = draws.len() as f64;
    let mean = draws.iter().sum::<f64>() / n;
    let sd = (draws.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / n).sqrt();
    assert!(draws.iter().all(|x| (0.5..=1.1).contains(x)));
    // ±3σ: a normal truncated at ±3 sd keeps its mean and 98.6 % of its sd.
    assert!((mean - 0.8).abs() < 3.0 * 0.1 / n.sqrt(), "mean {mean}");
    assert!((sd - 0.0986).abs() < 0.005, "sd {sd}");
}

#[test]
fn bad_randomize_tables_are_refused_with_the_key_and_the_reason() {
    for (table, key, says) in [
        (
            "speed = [1, 2]",
            "randomize.speed",
            "not a key that can be randomized",
        ),
        (
            "person_height_m = [1.9, 1.5]",
            "randomize.person_height_m",
            "lower end 1.9 exceeds",
        ),
        (
            "person_height_m = [1.0, 1.5]",
            "randomize.person_height_m",
            "not inside the key's range [1.2, 2.2]",
        ),
        (
            "person_height_m = [1.5]",
            "randomize.person_height_m",
            "an array of 1 value",
        ),
        (
            "person_height_m = 1.7",
            "randomize.person_height_m",
            "expected [low, high]",
        ),
        (
            "rig_x_m = [0, \"a\"]",
            "randomize.rig_x_m[1]",
            "expected a number",
        ),
        (
            "rig_x_m = { mean = 0, sd = 1, min = -1 }",
            "randomize.rig_x_m",
            "needs `max`",
        ),
        (
            "rig_x_m = { mean = 0, sd = -1, min = -1, max = 1 }",
            "randomize.rig_x_m.sd",
            "non-negative",
        ),
        (
            "rig_x_m = { mean = 2, sd = 1, min = -1, max = 1 }",
            "randomize.rig_x_m.mean",
            "outside [min, max]",
        ),
        (
            "rig_x_m = { mean = 0, sd = 1, min = -1, max = 1, skew = 2 }",
            "randomize.rig_x_m.skew",
            "unknown key",
        ),
        // The moves are 1 s apart (3 s end to 5 s): shifts spanning 4 s could swap them.
        (
            "rig_event_shift_s = [-2, 2]",
            "randomize.rig_event_shift_s",
            "overlap",
        ),
        (
            "rig_event_shift_s = [-3, 0]",
            "randomize.rig_event_shift_s",
            "before the episode",
        ),
        (
            "rig_event_shift_s = [2, 3.5]",
            "randomize.rig_event_shift_s",
            "after the episode",
        ),
    ] {
        let e = randomized(table).expect_err(table).to_string();
        assert!(
            e.contains(&format!("`{key}`")) && e.contains(says) && e.contains("test.toml"),
            "{table}: {e}"
        );
    }
}

#[test]
fn a_drawn_cell_that_does_not_validate_names_the_seed() {
    // A rig aimed 35° down, tilted 55° further: it would look straight down.
    let text = MINIMAL.replace(
        "look_at_m = [0.6, 0.0, 0.3]",
        "look_at_m = [0.6, -1.2, 0.1]",
    );
    let s = parse(&format!(
        "{text}\n[randomize]\nrig_pitch_deg = [-55.5, -55]\n"
    ))
    .expect("the ranges are valid");
    let e = s.draw(1).expect_err("looks up").to_string();
    assert!(e.contains("seed 1") && e.contains("rig.look_at_m"), "{e}");
}
