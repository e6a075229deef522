//! Simulated seconds per wall second of a scenario with no logging, and where the wall time
//! goes: `cargo bench -p uvs-sim --bench episode [-- SCENARIO]` (default: `default`).
//! Physics is run side by side at the episode default (1 rapier step per tick, 1 solver
//! iteration) and at finer settings (steps × iterations 1 × 4, 2 × 4). Then the controller
//! tick's latency with the calibration re-estimations inside the tick and on the worker
//! thread, and with the safety filter's QP solved by the active-set method or by clarabel,
//! side by side: over every tick, over the ticks of a camera frame, and over the ticks on which
//! the safety filter called no solver.

use uvs_core::controller::ControllerConfig;
use uvs_core::safety::QpSolver;
use uvs_sim::episode::{Episode, EpisodeOptions, Recorder, TickRecord};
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

    println!(
        "\ncontroller tick (µs)            all ticks: p50 / p99 / max     camera-frame ticks: p99 / max   no-solver ticks: p99 / max   solver ticks"
    );
    for (defer, solver) in [
        (false, QpSolver::ActiveSet),
        (true, QpSolver::ActiveSet),
        (true, QpSolver::Clarabel),
    ] {
        let mut controller = ControllerConfig::default();
        controller.safety.solver = solver;
        let mut episode = Episode::new(
            &scenario,
            EpisodeOptions {
                defer_calibration: defer,
                controller,
                ..EpisodeOptions::default()
            },
        )?;
        let mut ticks = Ticks::default();
        match episode.run(&mut ticks) {
            Ok(_) => {}
            Err(never) => match never {},
        }
        let all = Percentiles::of(ticks.all);
        let frames = Percentiles::of(ticks.frame);
        let quiet = Percentiles::of(ticks.no_solver);
        println!(
            "{:<30} {:>7.0} / {:>6.0} / {:>6.0}    {:>20.0} / {:>6.0}   {:>14.0} / {:>6.0}   {:>5.1} %",
            match (defer, solver) {
                (false, _) => "re-estimation in the tick",
                (true, QpSolver::ActiveSet) => "on the worker, QP active-set",
                (true, QpSolver::Clarabel) => "on the worker, QP clarabel",
            },
            all.p50,
            all.p99,
            all.max,
            frames.p99,
            frames.max,
            quiet.p99,
            quiet.max,
            100.0 * ticks.solver_ticks as f64 / all.n as f64,
        );
    }
    Ok(())
}

/// Per-tick controller time, split by what the tick did.
#[derive(Default)]
struct Ticks {
    all: Vec<f64>,
    frame: Vec<f64>,
    no_solver: Vec<f64>,
    solver_ticks: usize,
}

impl Recorder for Ticks {
    type Error = std::convert::Infallible;
    fn record(&mut self, tick: &TickRecord<'_>) -> Result<(), Self::Error> {
        let us = tick.controller_tick_us;
        self.all.push(us);
        if tick.diagnostics.calibration_update.is_some() {
            self.frame.push(us);
        }
        if tick.diagnostics.filter.solves == 0 {
            self.no_solver.push(us);
        } else {
            self.solver_ticks += 1;
        }
        Ok(())
    }
}

struct Percentiles {
    n: usize,
    p50: f64,
    p99: f64,
    max: f64,
}

impl Percentiles {
    fn of(mut v: Vec<f64>) -> Self {
        v.sort_by(f64::total_cmp);
        let at = |p: f64| {
            v.get(((v.len().saturating_sub(1)) as f64 * p).round() as usize)
                .copied()
                .unwrap_or(f64::NAN)
        };
        Self {
            n: v.len(),
            p50: at(0.5),
            p99: at(0.99),
            max: at(1.0),
        }
    }
}
