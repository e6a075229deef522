//! `uvs-cli sweep`: many seeds of one scenario on all cores ([`uvs_sim::sweep`]), the results
//! in a table, their aggregate with a confidence bound on each safety bound's failure rate, and
//! histograms; each failing seed is run again with its log so that it can be opened.
//!
//! Files in the output directory:
//! - `results.csv`: one row per seed: `seed`, the drawn values (`drawn.*`), `bounds_met` (1 or
//!   0), then every numeric field of the summary flattened with dots and `[i]`
//!   (`safety.min_human_distance_m`, `rig_moves[1].recalibrated_after_s`); an empty cell is a
//!   field without a value in that run (`null` in its summary, or a list shorter than
//!   another run's);
//! - `aggregate.json`: the runs, per safety bound the failures, the failure rate and its Wilson
//!   95 % upper bound with the failing seeds, and the distributions of the tracking,
//!   calibration, recalibration and safety figures as percentiles;
//! - `plots/`: histograms of the minimum human distance, the table clearance, the steady
//!   tracking error and the recalibration time, bounds and aims drawn in;
//! - `failures/seed-N/`: a failing seed run again with its MCAP log, summary and plots, as
//!   `uvs-cli simulate --seed N` writes them.

use std::collections::BTreeMap;
use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Mutex;
use std::sync::atomic::Ordering;
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use serde_json::{Value, json};
use uvs_sim::metrics::{
    MIN_MARKER_SEEN_FRACTION, RECALIBRATION_TOLERANCE_MM, RECALIBRATION_WINDOW_S, RigMoveSummary,
    Summary, safety_bounds,
};
use uvs_sim::scenario::Scenario;
use uvs_sim::sweep::{SeedOutcome, SeedRun, available_jobs, run_seeds};

use crate::plots::{Histogram, Marker, histogram};
use crate::simulate::{
    Outcome, Play, episode_for, interrupt_flag, play, prepare_out_dir, resolve_scenario,
};

/// Arguments of `sweep`.
#[derive(clap::Args, Debug)]
pub struct SweepArgs {
    /// A built-in scenario name (see `uvs-cli scenarios`) or a scenario TOML file.
    #[arg(long)]
    pub scenario: String,
    /// The seeds: `A-B` (both included), `N`, or a comma-separated list of those (`1-100,250`).
    #[arg(long)]
    pub seeds: String,
    /// Episodes run at once (default: the machine's cores).
    #[arg(long)]
    pub jobs: Option<usize>,
    /// Simulated time of each episode (s; default: the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Output directory (default: runs/sweep-<scenario>-<seeds>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace a sweep already in the output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress bar and no summary.
    #[arg(long)]
    pub quiet: bool,
}

/// The seeds of `--seeds`, in order; duplicates are refused.
pub fn parse_seeds(text: &str) -> Result<Vec<u64>> {
    let bad = |why: String| anyhow!("--seeds {text:?}: {why}");
    if text.trim().is_empty() {
        return Err(bad(
            "empty; expected A-B, N or a comma-separated list".into()
        ));
    }
    let number = |s: &str| {
        s.trim().parse::<u64>().map_err(|_| {
            bad(format!(
                "`{}` is not a seed (an integer in [0, 2^64 - 1])",
                s.trim()
            ))
        })
    };
    let mut seeds = Vec::new();
    for part in text.split(',') {
        if part.trim().is_empty() {
            return Err(bad("an empty item between commas".into()));
        }
        match part.split_once('-') {
            Some((a, b)) => {
                let (a, b) = (number(a)?, number(b)?);
                if a > b {
                    return Err(bad(format!("the range {a}-{b} runs backwards ({a} > {b})")));
                }
                if b - a >= 10_000_000 {
                    return Err(bad(format!("{a}-{b} is more than 10,000,000 seeds")));
                }
                seeds.extend(a..=b);
            }
            None => seeds.push(number(part)?),
        }
    }
    let mut sorted = seeds.clone();
    sorted.sort_unstable();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(bad(format!("seed {} is listed twice", w[0])));
    }
    Ok(seeds)
}

/// The files and directories a sweep writes (removed first by `--force`; and its `plots/*.png`).
const SWEEP_FILES: [&str; 2] = ["results.csv", "aggregate.json"];
const SWEEP_DIRS: [&str; 1] = ["failures"];

/// A seed's result, flattened.
struct Row {
    seed: u64,
    bounds_met: bool,
    fields: Vec<(String, Option<f64>)>,
}

/// Every numeric field of `v` under `prefix`, dotted, `[i]` for list items; `null` is a field
/// without a value; strings are left out, booleans are 0 or 1.
fn flatten(v: &Value, prefix: &str, out: &mut Vec<(String, Option<f64>)>) {
    let join = |k: &str| {
        if prefix.is_empty() {
            k.to_string()
        } else {
            format!("{prefix}.{k}")
        }
    };
    match v {
        Value::Number(n) => out.push((prefix.to_string(), n.as_f64())),
        Value::Bool(b) => out.push((prefix.to_string(), Some(f64::from(u8::from(*b))))),
        Value::Null => out.push((prefix.to_string(), None)),
        Value::String(_) => {}
        Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                flatten(x, &format!("{prefix}[{i}]"), out);
            }
        }
        Value::Object(m) => {
            for (k, x) in m {
                flatten(x, &join(k), out);
            }
        }
    }
}

/// Column order: `drawn.*` first, then the rest, each in natural order (`[10]` after `[9]`).
fn column_key(name: &str) -> (bool, Vec<(String, u64)>) {
    let mut parts = Vec::new();
    let mut rest = name;
    while let Some(open) = rest.find('[') {
        let close = rest[open..].find(']').map_or(rest.len(), |c| open + c);
        let index = rest[open + 1..close].parse().unwrap_or(0);
        parts.push((rest[..open].to_string(), index));
        rest = rest.get(close + 1..).unwrap_or("");
    }
    parts.push((rest.to_string(), 0));
    (!name.starts_with("drawn."), parts)
}

/// A number as the CSV writes it: integers without a point, others in Rust's shortest
/// round-trip form.
fn cell(v: Option<f64>) -> String {
    match v {
        None => String::new(),
        Some(x) if x.fract() == 0.0 && x.abs() < 1e15 => format!("{x:.0}"),
        Some(x) => format!("{x:?}"),
    }
}

fn write_csv(path: &Path, rows: &[Row]) -> Result<()> {
    let mut columns: Vec<String> = rows
        .iter()
        .flat_map(|r| r.fields.iter().map(|(k, _)| k.clone()))
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .filter(|k| k != "seed")
        .collect();
    columns.sort_by_cached_key(|c| column_key(c));
    let split = columns
        .iter()
        .position(|c| !c.starts_with("drawn."))
        .unwrap_or(columns.len());
    let mut text = String::from("seed");
    for c in &columns[..split] {
        text.push(',');
        text.push_str(c);
    }
    text.push_str(",bounds_met");
    for c in &columns[split..] {
        text.push(',');
        text.push_str(c);
    }
    text.push('\n');
    for r in rows {
        let map: BTreeMap<&str, Option<f64>> =
            r.fields.iter().map(|(k, v)| (k.as_str(), *v)).collect();
        let get = |c: &String| cell(map.get(c.as_str()).copied().flatten());
        text.push_str(&r.seed.to_string());
        for c in &columns[..split] {
            text.push(',');
            text.push_str(&get(c));
        }
        text.push_str(if r.bounds_met { ",1" } else { ",0" });
        for c in &columns[split..] {
            text.push(',');
            text.push_str(&get(c));
        }
        text.push('\n');
    }
    std::fs::write(path, text).with_context(|| format!("{}: cannot write", path.display()))
}

/// The two-sided 95 % Wilson score interval's upper end for `k` failures in `n` runs.
pub fn wilson_upper(k: usize, n: usize) -> f64 {
    if n == 0 {
        return 1.0;
    }
    const Z: f64 = 1.959_963_984_540_054;
    let (k, n) = (k as f64, n as f64);
    let p = k / n;
    let z2 = Z * Z;
    let centre = p + z2 / (2.0 * n);
    let spread = Z * (p * (1.0 - p) / n + z2 / (4.0 * n * n)).sqrt();
    ((centre + spread) / (1.0 + z2 / n)).min(1.0)
}

/// The `q`-th percentile (0–100) of sorted values, interpolated linearly between the two
/// nearest ranks (numpy's default).
pub fn percentile(sorted: &[f64], q: f64) -> Option<f64> {
    let n = sorted.len();
    if n == 0 {
        return None;
    }
    let h = (n - 1) as f64 * q / 100.0;
    let (i, f) = (h.floor() as usize, h - h.floor());
    let a = sorted[i.min(n - 1)];
    let b = sorted[(i + 1).min(n - 1)];
    Some(a + (b - a) * f)
}

/// Percentiles of the values present; `missing` counts the runs (or rig moves) without one.
fn distribution(values: &[Option<f64>]) -> Value {
    let mut v: Vec<f64> = values.iter().flatten().copied().collect();
    v.sort_by(f64::total_cmp);
    let p = |q| percentile(&v, q);
    let mean = (!v.is_empty()).then(|| v.iter().sum::<f64>() / v.len() as f64);
    json!({
        "n": v.len(),
        "missing": values.len() - v.len(),
        "min": v.first(),
        "p5": p(5.0),
        "p25": p(25.0),
        "p50": p(50.0),
        "p75": p(75.0),
        "p95": p(95.0),
        "p99": p(99.0),
        "max": v.last(),
        "mean": mean,
    })
}

/// The figures whose distributions `aggregate.json` gives; `[]` pools a list's items (every
/// rig move of every run).
const DISTRIBUTIONS: [&str; 20] = [
    "tracking.rms_mm",
    "tracking.steady_rms_mm",
    "tracking.steady_p95_mm",
    "tracking.estimation_mm",
    "tracking.following_mm",
    "calibration.time_to_first_s",
    "calibration.workspace_error_mm",
    "rig_moves[].detected_after_s",
    "rig_moves[].recalibrated_after_s",
    "rig_moves[].workspace_error_mm",
    "rig_moves[].accurate_after_s",
    "rig_moves[].marker_seen_fraction",
    "safety.min_human_distance_m",
    "safety.min_table_clearance_m",
    "safety.min_self_distance_m",
    "safety.max_joint_speed_ratio",
    "safety.min_singular_value",
    "safety.robot_caused_protective_violations",
    "safety.person_caused_protective_violations",
    "safety.max_robot_speed_near_person_mps",
];

/// The values of a [`DISTRIBUTIONS`] field over the rows' flattened summaries, `[]`
/// standing for every index of a list.
fn values_of(field: &str, rows: &[Row]) -> Vec<Option<f64>> {
    let matches = |key: &str| match field.split_once("[]") {
        Some((list, rest)) => key
            .strip_prefix(list)
            .and_then(|k| k.strip_prefix('['))
            .and_then(|k| k.split_once(']'))
            .is_some_and(|(i, tail)| i.bytes().all(|b| b.is_ascii_digit()) && tail == rest),
        None => key == field,
    };
    rows.iter()
        .flat_map(|r| r.fields.iter().filter(|(k, _)| matches(k)).map(|(_, v)| *v))
        .collect()
}

fn aggregate(
    scenario: &Scenario,
    seeds_arg: &str,
    runs: &[&SeedRun],
    rows: &[Row],
    jobs: usize,
    wall_s: f64,
    stopped: usize,
) -> Value {
    let n = runs.len();
    let protective = runs.first().map_or(0.0, |r| r.protective_distance_m);
    let mut bounds = serde_json::Map::new();
    let per_run: Vec<[uvs_sim::metrics::Bound; 6]> = runs
        .iter()
        .map(|r| safety_bounds(&r.summary, r.protective_distance_m))
        .collect();
    if let Some(first) = per_run.first() {
        for (i, b) in first.iter().enumerate() {
            let failing: Vec<u64> = runs
                .iter()
                .zip(&per_run)
                .filter(|(_, bs)| !bs[i].met)
                .map(|(r, _)| r.seed)
                .collect();
            bounds.insert(
                b.name.to_string(),
                json!({
                    "key": b.key,
                    "limit": b.limit,
                    "failures": failing.len(),
                    "failure_rate": failing.len() as f64 / n as f64,
                    "wilson_upper_95": wilson_upper(failing.len(), n),
                    "failing_seeds": failing,
                }),
            );
        }
    }
    let failing: Vec<u64> = runs
        .iter()
        .zip(&per_run)
        .filter(|(_, bs)| bs.iter().any(|b| !b.met))
        .map(|(r, _)| r.seed)
        .collect();
    // Speed and separation: which runs had the arm move towards a person inside the
    // protective distance, and which had a person walk into it.
    let runs_where = |f: &dyn Fn(&Summary) -> bool| -> Value {
        let seeds: Vec<u64> = runs
            .iter()
            .filter(|r| f(&r.summary))
            .map(|r| r.seed)
            .collect();
        json!({
            "runs": seeds.len(),
            "rate": if n > 0 { seeds.len() as f64 / n as f64 } else { 0.0 },
            "wilson_upper_95": wilson_upper(seeds.len(), n),
            "seeds": seeds,
        })
    };
    let separation = json!({
        "robot_caused": runs_where(&|s| s.safety.robot_caused_protective_violations > 0),
        "person_caused": runs_where(&|s| s.safety.person_caused_protective_violations > 0),
    });
    let recalibration = recalibration(runs);
    let mut distributions = serde_json::Map::new();
    for field in DISTRIBUTIONS {
        distributions.insert(field.to_string(), distribution(&values_of(field, rows)));
    }
    let episode_wall: Vec<Option<f64>> = runs.iter().map(|r| Some(r.wall_s)).collect();
    json!({
        "scenario": scenario.name,
        "randomized": scenario.is_randomized(),
        "seeds": seeds_arg,
        "runs": n,
        "stopped_before_the_end": stopped,
        "duration_s": runs.first().map(|r| r.summary.duration_s),
        "protective_distance_m": protective,
        "all_bounds": {
            "failures": failing.len(),
            "failure_rate": if n > 0 { failing.len() as f64 / n as f64 } else { 0.0 },
            "wilson_upper_95": wilson_upper(failing.len(), n),
            "failing_seeds": failing,
        },
        "bounds": bounds,
        "protective_violations": separation,
        "recalibration": recalibration,
        "distributions": distributions,
        "throughput": {
            "jobs": jobs,
            "wall_s": wall_s,
            "episodes_per_minute": if wall_s > 0.0 { n as f64 * 60.0 / wall_s } else { 0.0 },
            "episode_wall_s": distribution(&episode_wall),
        },
    })
}

fn draw_plots(dir: &Path, runs: &[&SeedRun], rows: &[Row]) -> Result<Vec<PathBuf>, String> {
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: cannot create: {e}", dir.display()))?;
    let protective = runs.first().map_or(0.1, |r| r.protective_distance_m);
    let series = |field: &str, scale: f64| -> Vec<f64> {
        values_of(field, rows)
            .into_iter()
            .map(|v| v.map_or(f64::NAN, |x| x * scale))
            .collect()
    };
    let runs_of = |title, x_desc, values, markers| Histogram {
        title,
        x_desc,
        counted: "runs",
        missing: "without a value",
        values,
        markers,
    };
    let plots = [
        (
            "min_human_distance.png",
            runs_of(
                "minimum arm-person distance",
                "m",
                series("safety.min_human_distance_m", 1.0),
                vec![Marker {
                    label: format!("protective distance {protective:.2} m (bound)"),
                    x: protective,
                }],
            ),
        ),
        (
            "table_clearance.png",
            runs_of(
                "minimum table clearance",
                "m",
                series("safety.min_table_clearance_m", 1.0),
                vec![Marker {
                    label: "the table (bound)".into(),
                    x: 0.0,
                }],
            ),
        ),
        (
            "steady_tracking_error.png",
            Histogram {
                missing: "never settled",
                ..runs_of(
                    "steady tracking error, RMS",
                    "mm",
                    series("tracking.steady_rms_mm", 1.0),
                    vec![Marker {
                        label: "15 mm (aim)".into(),
                        x: 15.0,
                    }],
                )
            },
        ),
        (
            "recalibration_time.png",
            Histogram {
                title: "time from a rig move to the new calibration",
                x_desc: "s",
                counted: "rig moves",
                missing: "never recalibrated",
                values: series("rig_moves[].recalibrated_after_s", 1.0),
                markers: vec![Marker {
                    label: "20 s (aim)".into(),
                    x: 20.0,
                }],
            },
        ),
    ];
    let mut written = Vec::new();
    for (name, h) in &plots {
        let path = dir.join(name);
        histogram(&path, h)?;
        written.push(path);
    }
    Ok(written)
}

/// Progress over the seeds: a bar on a terminal, a line per tenth otherwise.
struct SweepProgress {
    bar: Option<ProgressBar>,
    plain: bool,
    total: usize,
    state: Mutex<(usize, usize, usize)>,
    started: Instant,
}

impl SweepProgress {
    fn new(quiet: bool, total: usize) -> Self {
        let tty = std::io::stderr().is_terminal();
        let bar = (!quiet && tty).then(|| {
            let bar = ProgressBar::with_draw_target(
                Some(total as u64),
                ProgressDrawTarget::stderr_with_hz(4),
            );
            if let Ok(style) = ProgressStyle::with_template(
                "{bar:30.cyan/blue} {pos}/{len} runs  {msg}  ETA {eta}",
            ) {
                bar.set_style(style.progress_chars("=> "));
            }
            bar.set_message("0 failing");
            bar
        });
        Self {
            bar,
            plain: !quiet && !tty,
            total,
            state: Mutex::new((0, 0, 0)),
            started: Instant::now(),
        }
    }

    fn done(&self, outcome: &SeedOutcome) {
        let Ok(mut state) = self.state.lock() else {
            return;
        };
        let (done, failing, next_plain) = &mut *state;
        *done += 1;
        if let SeedOutcome::Done(run) = outcome
            && safety_bounds(&run.summary, run.protective_distance_m)
                .iter()
                .any(|b| !b.met)
        {
            *failing += 1;
        }
        if let Some(bar) = &self.bar {
            bar.set_position(*done as u64);
            bar.set_message(format!("{failing} failing"));
        } else if self.plain && (*done >= *next_plain || *done == self.total) {
            let wall = self.started.elapsed().as_secs_f64();
            let eta = wall / *done as f64 * (self.total - *done) as f64;
            eprintln!(
                "sweep: {done}/{} runs, {failing} failing, {wall:.0} s so far, ETA {eta:.0} s",
                self.total
            );
            *next_plain = *done + self.total.div_ceil(10).max(1);
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

/// `uvs-cli sweep`.
pub fn sweep(args: &SweepArgs) -> Result<Outcome> {
    let scenario = resolve_scenario(&args.scenario)?;
    let seeds = parse_seeds(&args.seeds)?;
    let jobs = match args.jobs {
        Some(0) => bail!("--jobs 0: expected at least one episode at a time"),
        Some(j) => j,
        None => available_jobs(),
    };
    // Every seed's cell is drawn, and the first episode built, before anything is written:
    // a drawn cell that does not validate, or a robot that cannot be built, stops here.
    uvs_sim::sweep::draw_all(&scenario, &seeds).map_err(|e| anyhow!("--seeds: {e}"))?;
    let first = episode_for(
        &args.scenario,
        &scenario,
        seeds.first().copied(),
        args.duration,
        None,
    )?;
    drop(first);
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("runs").join(format!(
            "sweep-{}-{}",
            scenario.name,
            args.seeds.replace(',', "_")
        ))
    });
    prepare_out_dir(&out, args.force, &SWEEP_FILES, &SWEEP_DIRS, "a sweep")?;

    let stop = interrupt_flag();
    let progress = SweepProgress::new(args.quiet, seeds.len());
    let started = Instant::now();
    let outcomes = run_seeds(&scenario, &seeds, args.duration, jobs, &stop, |o| {
        progress.done(o);
    })
    .map_err(|e| anyhow!("cannot start {jobs} worker threads: {e}"))?;
    progress.finish();
    let wall_s = started.elapsed().as_secs_f64();

    let mut runs = Vec::with_capacity(outcomes.len());
    let mut stopped = 0;
    // An episode that could not be built (the first one was, so this is rare): the others'
    // results are still written, then the error is reported.
    let mut broken = Vec::new();
    for (seed, outcome) in seeds.iter().zip(&outcomes) {
        match outcome {
            SeedOutcome::Done(run) => runs.push(&**run),
            SeedOutcome::Stopped => stopped += 1,
            SeedOutcome::Failed(e) => broken.push(format!("seed {seed}: {e}")),
        }
    }
    let rows: Vec<Row> = runs
        .iter()
        .map(|r| {
            let mut fields = Vec::new();
            flatten(&serde_json::to_value(&r.summary)?, "", &mut fields);
            Ok(Row {
                seed: r.seed,
                bounds_met: safety_bounds(&r.summary, r.protective_distance_m)
                    .iter()
                    .all(|b| b.met),
                fields,
            })
        })
        .collect::<Result<_, serde_json::Error>>()?;
    write_csv(&out.join("results.csv"), &rows)?;
    let agg = aggregate(&scenario, &args.seeds, &runs, &rows, jobs, wall_s, stopped);
    let agg_path = out.join("aggregate.json");
    std::fs::write(&agg_path, serde_json::to_string_pretty(&agg)? + "\n")
        .with_context(|| format!("{}: cannot write", agg_path.display()))?;
    let plots = draw_plots(&out.join("plots"), &runs, &rows);

    // Each failing seed again, with its log.
    let failing: Vec<u64> = rows
        .iter()
        .filter(|r| !r.bounds_met)
        .map(|r| r.seed)
        .collect();
    let mut reruns = Vec::new();
    for &seed in &failing {
        if stop.load(Ordering::Relaxed) {
            break;
        }
        let dir = out.join("failures").join(format!("seed-{seed}"));
        let mut episode = episode_for(&args.scenario, &scenario, Some(seed), args.duration, None)?;
        let played = play(
            &mut episode,
            &Play {
                out: &dir,
                force: true,
                quiet: true,
                no_log: false,
                image_rate: 5.0,
                interrupt: stop.clone(),
                command: "sweep",
                wall_clock: false,
                live: None,
                pace: None,
            },
        )?;
        let text = serde_json::to_string_pretty(&played.summary)? + "\n";
        std::fs::write(dir.join("summary.json"), text)
            .with_context(|| format!("{}: cannot write", dir.display()))?;
        let swept = runs.iter().find(|r| r.seed == seed).map(|r| &r.summary);
        if swept.is_some_and(|s| !same_but_timing(s, &played.summary)) {
            eprintln!(
                "warning: seed {seed}: the run with its log differs from the sweep's (not deterministic?)"
            );
        }
        reruns.push(dir);
    }

    if !args.quiet {
        print_overview(&agg, &runs, wall_s, jobs, &out, &plots, &reruns);
    }
    if let Err(why) = &plots {
        eprintln!("warning: plots not drawn: {why}");
    }
    if let Some(first) = broken.first() {
        bail!(
            "{} episode(s) could not be built ({first}); the other seeds' results are in {}",
            broken.len(),
            out.display()
        );
    }
    if stop.load(Ordering::Relaxed) {
        eprintln!(
            "sweep: interrupted: {} of {} seeds run to their end are in the results",
            runs.len(),
            seeds.len()
        );
        return Ok(Outcome::Interrupted);
    }
    if failing.is_empty() {
        Ok(Outcome::Done)
    } else {
        eprintln!(
            "sweep: {} of {} runs missed a safety bound (aggregate.json says which; their logs are in {}); exit 1",
            failing.len(),
            runs.len(),
            out.join("failures").display()
        );
        Ok(Outcome::BoundsNotMet)
    }
}

/// Equal field for field, the wall-clock timing aside.
pub fn same_but_timing(a: &Summary, b: &Summary) -> bool {
    let mut b = b.clone();
    b.timing = a.timing.clone();
    *a == b
}

/// The recalibration promise over every rig move of the runs: of the moves it covers (a window
/// of at least [`RECALIBRATION_WINDOW_S`], the marker seen in at least
/// [`MIN_MARKER_SEEN_FRACTION`] of the frames), how many had the controller calibrated within
/// [`RECALIBRATION_TOLERANCE_MM`] in time, with the Wilson bound on the share that did not.
fn recalibration(runs: &[&SeedRun]) -> Value {
    let moves: Vec<(u64, usize, &RigMoveSummary)> = runs
        .iter()
        .flat_map(|r| {
            r.summary
                .rig_moves
                .iter()
                .enumerate()
                .map(move |(i, m)| (r.seed, i, m))
        })
        .collect();
    let covered: Vec<&(u64, usize, &RigMoveSummary)> = moves
        .iter()
        .filter(|(_, _, m)| m.recalibration_expected())
        .collect();
    let failing: Vec<Value> = covered
        .iter()
        .filter(|(_, _, m)| !m.recalibrated_in_time())
        .map(|(seed, i, m)| {
            json!({
                "seed": seed,
                "move": i,
                "t_s": m.t_s,
                "marker_seen_fraction": m.marker_seen_fraction,
                "recalibrated_after_s": m.recalibrated_after_s,
                "accurate_after_s": m.accurate_after_s,
                "workspace_error_mm": m.workspace_error_mm,
            })
        })
        .collect();
    let (n, k) = (covered.len(), failing.len());
    let times: Vec<Option<f64>> = covered.iter().map(|(_, _, m)| m.accurate_after_s).collect();
    json!({
        "window_s": RECALIBRATION_WINDOW_S,
        "tolerance_mm": RECALIBRATION_TOLERANCE_MM,
        "min_marker_seen_fraction": MIN_MARKER_SEEN_FRACTION,
        "moves": moves.len(),
        "short_window": moves.iter().filter(|(_, _, m)| m.window_s < RECALIBRATION_WINDOW_S).count(),
        "marker_rarely_seen": moves
            .iter()
            .filter(|(_, _, m)| {
                m.window_s >= RECALIBRATION_WINDOW_S && !m.recalibration_expected()
            })
            .count(),
        "covered": n,
        "in_time": n - k,
        "success_rate": if n > 0 { (n - k) as f64 / n as f64 } else { 0.0 },
        "failures": k,
        "failure_wilson_upper_95": wilson_upper(k, n),
        "accurate_after_s": distribution(&times),
        "failing": failing,
    })
}

fn print_overview(
    agg: &Value,
    runs: &[&SeedRun],
    wall_s: f64,
    jobs: usize,
    out: &Path,
    plots: &Result<Vec<PathBuf>, String>,
    reruns: &[PathBuf],
) {
    let n = runs.len();
    out!(
        "{n} runs of {} in {wall_s:.1} s on {jobs} job(s): {:.1} episodes per minute",
        agg["scenario"].as_str().unwrap_or("?"),
        if wall_s > 0.0 {
            n as f64 * 60.0 / wall_s
        } else {
            0.0
        }
    );
    out!("safety bounds                       failures   rate     Wilson 95 % upper");
    if let Some(bounds) = agg["bounds"].as_object() {
        for (name, b) in bounds {
            out!(
                "  {:<32} {:>8}   {:>6.2} %   {:>6.2} %",
                name,
                b["failures"].as_u64().unwrap_or(0),
                100.0 * b["failure_rate"].as_f64().unwrap_or(0.0),
                100.0 * b["wilson_upper_95"].as_f64().unwrap_or(1.0)
            );
        }
    }
    let all = &agg["all_bounds"];
    out!(
        "  {:<32} {:>8}   {:>6.2} %   {:>6.2} %",
        "any bound",
        all["failures"].as_u64().unwrap_or(0),
        100.0 * all["failure_rate"].as_f64().unwrap_or(0.0),
        100.0 * all["wilson_upper_95"].as_f64().unwrap_or(1.0)
    );
    let pv = &agg["protective_violations"];
    out!("inside the protective distance         runs   rate     Wilson 95 % upper");
    for (kind, label) in [
        ("robot_caused", "the arm moving towards a person"),
        ("person_caused", "a person walking into the arm"),
    ] {
        out!(
            "  {:<32} {:>8}   {:>6.2} %   {:>6.2} %",
            label,
            pv[kind]["runs"].as_u64().unwrap_or(0),
            100.0 * pv[kind]["rate"].as_f64().unwrap_or(0.0),
            100.0 * pv[kind]["wilson_upper_95"].as_f64().unwrap_or(1.0)
        );
    }
    let rc = &agg["recalibration"];
    out!(
        "recalibrated to {} mm within {} s       moves   rate     Wilson 95 % upper (missed)",
        rc["tolerance_mm"].as_f64().unwrap_or(0.0),
        rc["window_s"].as_f64().unwrap_or(0.0)
    );
    out!(
        "  {:<32} {:>8}   {:>6.2} %   {:>6.2} %",
        format!("{} of {} covered moves", rc["in_time"], rc["covered"]),
        rc["in_time"].as_u64().unwrap_or(0),
        100.0 * rc["success_rate"].as_f64().unwrap_or(0.0),
        100.0 * rc["failure_wilson_upper_95"].as_f64().unwrap_or(1.0)
    );
    out!(
        "  not covered: {} with a window under {} s, {} with the marker in under {:.0} % of frames",
        rc["short_window"],
        rc["window_s"].as_f64().unwrap_or(0.0),
        rc["marker_rarely_seen"],
        100.0 * rc["min_marker_seen_fraction"].as_f64().unwrap_or(0.0)
    );
    out!(
        "{:<44} {:>10} {:>10} {:>10} {:>8}",
        "distributions",
        "p5",
        "p50",
        "p95",
        "missing"
    );
    if let Some(d) = agg["distributions"].as_object() {
        for (name, x) in d {
            let f = |k: &str| x[k].as_f64().map_or("-".to_string(), |v| format!("{v:.3}"));
            out!(
                "  {:<42} {:>10} {:>10} {:>10} {:>8}",
                name,
                f("p5"),
                f("p50"),
                f("p95"),
                x["missing"].as_u64().unwrap_or(0)
            );
        }
    }
    out!("results in {}/", out.display());
    out!("  results.csv     one row per seed");
    out!("  aggregate.json  failure rates with Wilson bounds, distributions, throughput");
    if let Ok(files) = plots {
        let names: Vec<String> = files
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        out!("  plots/          {}", names.join(", "));
    }
    for r in reruns {
        out!("  {}/  a failing seed with its log", r.display());
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn seeds_parse_and_bad_ones_are_named() {
        assert_eq!(parse_seeds("1-3").expect("ok"), vec![1, 2, 3]);
        assert_eq!(parse_seeds("7").expect("ok"), vec![7]);
        assert_eq!(parse_seeds("5, 1-2").expect("ok"), vec![5, 1, 2]);
        for (bad, says) in [
            ("", "empty"),
            ("3-1", "backwards"),
            ("a-b", "`a` is not a seed"),
            ("1,,2", "empty item"),
            ("1-2,2", "listed twice"),
            ("-1", "`` is not a seed"),
        ] {
            let e = parse_seeds(bad).expect_err(bad).to_string();
            assert!(e.contains(says), "{bad}: {e}");
        }
    }

    #[test]
    fn wilson_bounds_match_the_closed_form_and_a_published_example() {
        // No failures: the upper end is z² / (n + z²).
        let z2 = 1.959_963_984_540_054_f64.powi(2);
        for n in [1, 10, 1000] {
            let expected = z2 / (n as f64 + z2);
            assert!((wilson_upper(0, n) - expected).abs() < 1e-12);
        }
        // Newcombe (1998), Statistics in Medicine 17:857, table I: 81/263 → 0.2553–0.3662.
        assert!((wilson_upper(81, 263) - 0.3662).abs() < 5e-5);
        // All failures: 1.
        assert!((wilson_upper(5, 5) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn percentiles_interpolate_between_ranks() {
        let v = [1.0, 2.0, 3.0, 4.0];
        assert_eq!(percentile(&v, 0.0), Some(1.0));
        assert_eq!(percentile(&v, 100.0), Some(4.0));
        // numpy.percentile([1, 2, 3, 4], 25) = 1.75.
        assert_eq!(percentile(&v, 25.0), Some(1.75));
        assert_eq!(percentile(&[], 50.0), None);
    }

    #[test]
    fn summaries_flatten_with_dots_and_indices_in_natural_order() {
        let v =
            json!({"a": {"b": 1.5, "c": null, "s": "x"}, "l": [{"t": 1}, {"t": 2}], "ok": true});
        let mut out = Vec::new();
        flatten(&v, "", &mut out);
        assert_eq!(
            out,
            vec![
                ("a.b".to_string(), Some(1.5)),
                ("a.c".to_string(), None),
                ("l[0].t".to_string(), Some(1.0)),
                ("l[1].t".to_string(), Some(2.0)),
                ("ok".to_string(), Some(1.0)),
            ]
        );
        let mut cols = vec!["x[10].a", "x[9].a", "drawn.z", "a"];
        cols.sort_by_cached_key(|c| column_key(c));
        assert_eq!(cols, vec!["drawn.z", "a", "x[9].a", "x[10].a"]);
        assert_eq!(cell(Some(3.0)), "3");
        assert_eq!(cell(Some(0.1)), "0.1");
        assert_eq!(cell(Some(1e-7)), "1e-7");
        assert_eq!(cell(None), "");
    }
}
