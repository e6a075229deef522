//! Many seeds of one scenario on all cores: the engine under `uvs-cli sweep` and `uvs.sweep`.
//!
//! Each seed is an ordinary [`Episode`] with no recorder, so its summary equals
//! `uvs-cli simulate --seed N --no-log` for the same scenario and duration, field for field
//! (timing aside): the episodes are deterministic however the machine is loaded
//! ([`crate::worker::Adopt::AtTick`]), and parallel ones share nothing. The episodes run on a
//! rayon pool of `jobs` threads; each also has its calibration worker thread, which mostly
//! waits.
//!
//! [`Stop`] ends a sweep early (Ctrl-C): the episodes running stop at their next tick and
//! none is started after; the seeds run to the end keep their results.

use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use rayon::prelude::*;

use crate::episode::{Episode, EpisodeError, EpisodeOptions, Recorder, TickRecord};
use crate::metrics::Summary;
use crate::scenario::{Scenario, ScenarioError};

/// One seed's episode, run to its end.
#[derive(Debug, Clone, PartialEq)]
pub struct SeedRun {
    /// The seed.
    pub seed: u64,
    /// Its summary (as `summary.json`).
    pub summary: Summary,
    /// The controller's protective distance to people (m), which the human-distance bound is
    /// graded against.
    pub protective_distance_m: f64,
    /// Wall time of the episode (s).
    pub wall_s: f64,
}

/// What became of a seed.
#[derive(Debug)]
pub enum SeedOutcome {
    /// Run to its end.
    Done(Box<SeedRun>),
    /// Stopped ([`Stop`]) before its end; not a result.
    Stopped,
    /// The episode could not be built.
    Failed(EpisodeError),
}

/// A recorder that ends the episode when the flag is set.
pub struct Stop<'a>(pub &'a AtomicBool);

/// The episode was stopped.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Stopped;

impl Recorder for Stop<'_> {
    type Error = Stopped;
    fn record(&mut self, _: &TickRecord<'_>) -> Result<(), Stopped> {
        if self.0.load(Ordering::Relaxed) {
            Err(Stopped)
        } else {
            Ok(())
        }
    }
}

/// The episode of `seed` (with `duration_s` instead of the scenario's when given), as
/// `uvs-cli simulate --no-log` builds it.
///
/// # Errors
/// The episode refused its scenario or options (e.g. a drawn cell that does not validate).
pub fn episode(
    scenario: &Scenario,
    seed: u64,
    duration_s: Option<f64>,
) -> Result<Episode, EpisodeError> {
    Episode::new(
        scenario,
        EpisodeOptions {
            seed: Some(seed),
            duration_s,
            ..EpisodeOptions::default()
        },
    )
}

/// A seed whose cell does not validate.
#[derive(Debug, thiserror::Error)]
#[error("seed {seed}: {source}")]
pub struct DrawError {
    /// The seed.
    pub seed: u64,
    /// Why its cell was refused.
    pub source: ScenarioError,
}

/// Draw every seed's cell, as a sweep does before it runs anything, so that a cell that does
/// not validate stops it before the first episode.
///
/// # Errors
/// The first seed whose cell does not validate.
pub fn draw_all(scenario: &Scenario, seeds: &[u64]) -> Result<(), DrawError> {
    for &seed in seeds {
        scenario
            .draw(seed)
            .map_err(|source| DrawError { seed, source })?;
    }
    Ok(())
}

/// Run one seed to its end, or until `stop` is set.
pub fn run_seed(
    scenario: &Scenario,
    seed: u64,
    duration_s: Option<f64>,
    stop: &AtomicBool,
) -> SeedOutcome {
    if stop.load(Ordering::Relaxed) {
        return SeedOutcome::Stopped;
    }
    let started = Instant::now();
    let mut episode = match episode(scenario, seed, duration_s) {
        Ok(e) => e,
        Err(e) => return SeedOutcome::Failed(e),
    };
    match episode.run(&mut Stop(stop)) {
        Ok(summary) => SeedOutcome::Done(Box::new(SeedRun {
            seed,
            summary,
            protective_distance_m: episode.controller().config().protective_distance_m,
            wall_s: started.elapsed().as_secs_f64(),
        })),
        Err(Stopped) => SeedOutcome::Stopped,
    }
}

/// Run every seed on a pool of `jobs` threads (at least one), calling `done` as each ends (from
/// the pool's threads, in no particular order). The outcomes come back in the order of `seeds`.
///
/// # Errors
/// The thread pool could not be built.
pub fn run_seeds(
    scenario: &Scenario,
    seeds: &[u64],
    duration_s: Option<f64>,
    jobs: usize,
    stop: &AtomicBool,
    done: impl Fn(&SeedOutcome) + Sync,
) -> Result<Vec<SeedOutcome>, rayon::ThreadPoolBuildError> {
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(jobs.max(1))
        .thread_name(|i| format!("uvs-sweep-{i}"))
        .build()?;
    Ok(pool.install(|| {
        seeds
            .par_iter()
            // One seed per task: an episode takes seconds, so stealing costs nothing.
            .with_max_len(1)
            .map(|&seed| {
                let outcome = run_seed(scenario, seed, duration_s, stop);
                done(&outcome);
                outcome
            })
            .collect()
    }))
}

/// The machine's cores (what `--jobs` defaults to).
pub fn available_jobs() -> usize {
    std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get)
}
