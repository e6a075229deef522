//! The tracking study: the steady following error and its parts over scenarios and seeds, with
//! controller settings changed from the command line, side by side.
//!
//! `cargo run --release -p uvs-sim --example tracking -- [scenarios] [seeds] [key=value ...]`
//!
//! `scenarios` is a comma-separated list of built-in names (default `track,default,human-avoid`),
//! `seeds` a range `a-b` or a list (default `1-5`). Keys: `noise_free=1` (no pixel, skeleton or
//! encoder noise: the floor of the motion layer), `fixed_calibration=1`, and the controller
//! settings `position_gain`, `attraction`, `attraction_damping`, `human_threshold`,
//! `human_gain`, `human_alpha`, `orientation_rw` (the target filter's orientation random walk, rad²/s),
//! `acceleration` (the safety filter's joint acceleration bound, rad/s²), `standoff` (m).
//! Runs two episodes at a time; prints one row per run and the mean of each scenario.

use std::sync::Mutex;

use uvs_core::controller::ControllerConfig;
use uvs_sim::episode::{Episode, EpisodeOptions, Recorder, TickRecord};
use uvs_sim::metrics::Summary;
use uvs_sim::scenario::Scenario;

struct Nothing;

impl Recorder for Nothing {
    type Error = std::convert::Infallible;
    fn record(&mut self, _: &TickRecord<'_>) -> Result<(), Self::Error> {
        Ok(())
    }
}

type Settings = Vec<(String, f64)>;

fn apply(config: &mut ControllerConfig, scenario: &mut Scenario, settings: &Settings) {
    for (key, v) in settings {
        let v = *v;
        match key.as_str() {
            "noise_free" if v != 0.0 => {
                scenario.rig.pixel_noise_px = 0.0;
                scenario.skeleton.noise_m = 0.0;
                scenario.joint_noise_rad = 0.0;
            }
            "fixed_calibration" => scenario.controller.fixed_calibration = v != 0.0,
            "position_gain" => config.position_gain_per_s = v,
            "attraction" => config.impedance.attraction_n_per_m = v,
            "attraction_damping" => config.impedance.attraction_damping_ns_per_m = v,
            "human_threshold" => config.impedance.human.threshold = v,
            "human_gain" => config.impedance.human.gain_n = v,
            "human_alpha" => config.impedance.human.alpha = v,
            "orientation_rw" => config.ekf.orientation_random_walk_rad2_s = v,
            "acceleration" => config.safety.joint_acceleration_limit_radps2 = v,
            "standoff" => config.tracking_standoff_m = v,
            _ => {}
        }
    }
}

const KNOWN: [&str; 12] = [
    "noise_free",
    "fixed_calibration",
    "position_gain",
    "attraction",
    "attraction_damping",
    "human_threshold",
    "human_gain",
    "human_alpha",
    "orientation_rw",
    "acceleration",
    "standoff",
    "",
];

fn run(name: &str, seed: u64, settings: &Settings) -> Result<Summary, String> {
    let mut scenario = Scenario::builtin(name).map_err(|e| e.to_string())?;
    let mut controller = ControllerConfig::default();
    apply(&mut controller, &mut scenario, settings);
    let mut episode = Episode::new(
        &scenario,
        EpisodeOptions {
            seed: Some(seed),
            controller,
            ..EpisodeOptions::default()
        },
    )
    .map_err(|e| e.to_string())?;
    let summary = match episode.run(&mut Nothing) {
        Ok(s) => s,
        Err(never) => match never {},
    };
    if std::env::var_os("UVS_STUDY_EKF").is_some() {
        let f = episode.controller().target_filter();
        eprintln!(
            "{name} {seed}: position {:?}\n  orientation {:?}",
            f.counters(),
            f.orientation_counters()
        );
    }
    Ok(summary)
}

fn seeds(arg: &str) -> Result<Vec<u64>, String> {
    if let Some((a, b)) = arg.split_once('-') {
        let (a, b): (u64, u64) = (
            a.parse().map_err(|_| format!("seed range {arg:?}"))?,
            b.parse().map_err(|_| format!("seed range {arg:?}"))?,
        );
        return Ok((a..=b).collect());
    }
    arg.split(',')
        .map(|s| s.parse().map_err(|_| format!("seed {s:?}")))
        .collect()
}

fn fmt(v: Option<f64>, digits: usize) -> String {
    v.map_or_else(|| "-".into(), |x| format!("{x:.digits$}"))
}

fn main() -> Result<(), String> {
    let mut scenarios = vec!["track".to_string(), "default".into(), "human-avoid".into()];
    let mut seed_list: Vec<u64> = (1..=5).collect();
    let mut settings: Settings = Vec::new();
    for (i, arg) in std::env::args().skip(1).enumerate() {
        if let Some((k, v)) = arg.split_once('=') {
            if !KNOWN.contains(&k) {
                return Err(format!("unknown key {k:?} (known: {})", KNOWN.join(", ")));
            }
            let v: f64 = v.parse().map_err(|_| format!("{arg:?}: not a number"))?;
            settings.push((k.to_string(), v));
        } else if i == 0 {
            scenarios = arg.split(',').map(str::to_string).collect();
        } else {
            seed_list = seeds(&arg)?;
        }
    }
    let jobs: Vec<(String, u64)> = scenarios
        .iter()
        .flat_map(|s| seed_list.iter().map(move |&k| (s.clone(), k)))
        .collect();
    let next = Mutex::new(0usize);
    let results = Mutex::new(Vec::new());
    std::thread::scope(|scope| {
        for _ in 0..2 {
            scope.spawn(|| {
                loop {
                    let job = {
                        let mut n = next.lock().unwrap_or_else(|e| e.into_inner());
                        let j = jobs.get(*n).cloned();
                        *n += 1;
                        j
                    };
                    let Some((name, seed)) = job else { break };
                    let r = run(&name, seed, &settings);
                    results
                        .lock()
                        .unwrap_or_else(|e| e.into_inner())
                        .push((name, seed, r));
                }
            });
        }
    });
    let mut results = results.into_inner().unwrap_or_else(|e| e.into_inner());
    results.sort_by(|a, b| (&a.0, a.1).cmp(&(&b.0, b.1)));
    println!("settings: {settings:?}");
    println!(
        "{:<12} {:>4} {:>7} {:>7} {:>6} {:>6} {:>6} {:>6} {:>5} {:>5} {:>6} {:>6} {:>6} {:>6}",
        "scenario",
        "seed",
        "steady",
        "p95",
        "orient",
        "estim",
        "normal",
        "follow",
        "field",
        "path",
        "settle",
        "recov",
        "human",
        "q5"
    );
    let mut means: Vec<(String, [f64; 6], usize)> = Vec::new();
    for (name, seed, r) in &results {
        let s = match r {
            Ok(s) => s,
            Err(e) => {
                println!("{name:<12} {seed:>4} error: {e}");
                continue;
            }
        };
        let t = &s.tracking;
        let settle = t.acquisitions.first().and_then(|a| a.settle_s);
        let recovery = t
            .recovery_s
            .iter()
            .flatten()
            .copied()
            .fold(None, |m: Option<f64>, r| Some(m.map_or(r, |m| m.max(r))));
        println!(
            "{:<12} {:>4} {:>7} {:>7} {:>6} {:>6} {:>6} {:>6} {:>5} {:>5} {:>6} {:>6} {:>6} {:>6}",
            name,
            seed,
            fmt(t.steady_rms_mm, 1),
            fmt(t.steady_p95_mm, 1),
            fmt(t.steady_orientation_rms_deg, 2),
            fmt(t.estimation_mm, 1),
            fmt(t.normal_error_deg, 2),
            fmt(t.following_mm, 1),
            fmt(t.field_active_fraction, 2),
            fmt(t.path_ratio, 2),
            fmt(settle, 2),
            fmt(recovery, 2),
            fmt(s.safety.min_human_distance_m, 3),
            fmt(s.safety.min_abs_named_joint_rad.get("wrist").copied(), 3),
        );
        let row = [
            t.steady_rms_mm.unwrap_or(f64::NAN),
            t.steady_p95_mm.unwrap_or(f64::NAN),
            t.steady_orientation_rms_deg.unwrap_or(f64::NAN),
            t.estimation_mm.unwrap_or(f64::NAN),
            t.following_mm.unwrap_or(f64::NAN),
            t.path_ratio.unwrap_or(f64::NAN),
        ];
        match means.iter_mut().find(|m| &m.0 == name) {
            Some(m) => {
                m.1.iter_mut().zip(row).for_each(|(a, b)| *a += b);
                m.2 += 1;
            }
            None => means.push((name.clone(), row, 1)),
        }
    }
    println!("mean over seeds: steady RMS, p95, orientation, estimation, following, path ratio");
    for (name, sum, n) in means {
        let m: Vec<String> = sum.iter().map(|v| format!("{:.2}", v / n as f64)).collect();
        println!("{name:<12} {}", m.join("  "));
    }
    Ok(())
}
