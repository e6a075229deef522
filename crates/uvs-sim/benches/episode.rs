//! Simulated seconds per wall second of a scenario with no logging, and where the wall time
//! goes: `cargo bench -p uvs-sim --bench episode [-- SCENARIO]` (default: `default`).
//! Physics is run side by side at the episode default (1 rapier step per tick, 1 solver
//! iteration) and at finer settings (steps × iterations 1 × 4, 2 × 4).

use uvs_sim::episode::{Episode, EpisodeOptions};
use uvs_sim::scenario::Scenario;
use uvs_sim::world::WorldConfig;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let name = std::env::args()
        .skip(1)
        .find(|a| !a.starts_with('-'))
        .unwrap_or_else(|| "default".into());
    let scenario = Scenario::builtin(&name)?;
    println!(
        "scenario {name}, {} s simulated, no log",
        scenario.duration_s
    );
    println!(
        "{:>9} {:>9} {:>8} {:>9} {:>11} {:>8} {:>8} {:>8} {:>8}",
        "physics",
        "realtime",
        "wall s",
        "physics",
        "controller",
        "truth",
        "sensors",
        "script",
        "tick p99"
    );
    for (substeps, solver_iterations) in [(1, 1), (1, 4), (2, 4)] {
        let mut episode = Episode::new(
            &scenario,
            EpisodeOptions {
                world: WorldConfig {
                    substeps,
                    solver_iterations,
                    ..WorldConfig::default()
                },
                ..EpisodeOptions::default()
            },
        )?;
        let start = std::time::Instant::now();
        let summary = match episode.run(&mut ()) {
            Ok(s) => s,
            Err(never) => match never {},
        };
        let wall = start.elapsed().as_secs_f64();
        let p = episode.profile();
        let pct = |x: f64| format!("{:.0} %", 100.0 * x / wall);
        println!(
            "{:>9} {:>8.1}x {:>8.1} {:>9} {:>11} {:>8} {:>8} {:>8} {:>5.0} µs",
            format!("{substeps} × {solver_iterations}"),
            summary.timing.realtime_factor,
            wall,
            pct(p.physics_s),
            pct(p.controller_s),
            pct(p.truth_s),
            pct(p.sensors_s),
            pct(p.script_s),
            summary.timing.controller_tick_p99_us
        );
    }
    println!(
        "truth = ground-truth kinematics, distances and metrics; the controller includes its own distances"
    );
    Ok(())
}
