//! `uvs-cli simulate`, `report`, `scenarios` and `check`.

use std::io::IsTerminal;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::Instant;

use anyhow::{Context, Result, anyhow, bail};
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use uvs_sim::episode::{Episode, EpisodeOptions, Recorder};
use uvs_sim::metrics::{Summary, safety_bounds};
use uvs_sim::scenario::{Scenario, builtin_names};

use crate::live::LiveServer;
use crate::log::{McapRecorder, NoLog, QueueStats, RecordError, RunInfo};
use crate::report;

/// Arguments of `simulate`.
#[derive(clap::Args, Debug)]
pub struct SimulateArgs {
    /// A built-in scenario name (see `uvs-cli scenarios`) or a scenario TOML file.
    #[arg(long, default_value = "default")]
    pub scenario: String,
    /// Seed of every random stream (default: the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub seed: Option<u64>,
    /// Simulated time (s; default: the scenario's).
    #[arg(long, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Output directory (default: runs/<scenario>-<seed>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Overwrite an existing run in the output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress and no summary table.
    #[arg(long)]
    pub quiet: bool,
    /// Do not write the MCAP log (nor the plots, which are drawn from it); for benchmarks.
    #[arg(long)]
    pub no_log: bool,
    /// How the cameras see: `projected` (true corners with pixel noise) or `rendered` (images
    /// drawn and searched by the ArUco detector); default: the scenario's `rig.camera`.
    #[arg(long, value_parser = ["projected", "rendered"])]
    pub camera: Option<String>,
    /// Rendered mode: camera images written into the log per second (0: none).
    #[arg(long, default_value_t = 5.0, allow_negative_numbers = true)]
    pub image_rate: f64,
    /// Serve the run live over the Foxglove WebSocket protocol on IP:PORT (default
    /// 127.0.0.1:8765; port 0: any free port, printed). The run is then paced to wall time.
    #[arg(long, num_args = 0..=1, default_missing_value = "127.0.0.1:8765", value_name = "ADDR")]
    pub live: Option<String>,
    /// With --live: simulated seconds per wall-clock second (default 1).
    #[arg(long, allow_negative_numbers = true)]
    pub speed: Option<f64>,
}

/// Arguments of `report`.
#[derive(clap::Args, Debug)]
pub struct ReportArgs {
    /// The run's MCAP log.
    pub mcap: PathBuf,
    /// Where to write summary.json and plots/ (default: the log's directory).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Replace a summary.json or plots/ already in the output directory (a run's own
    /// summary.json, with `run`'s link figures, is otherwise kept).
    #[arg(long)]
    pub force: bool,
    /// No summary table.
    #[arg(long)]
    pub quiet: bool,
}

/// How a command ended, for the exit code.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Outcome {
    /// Done (exit 0).
    Done,
    /// Done, every file written, but a safety bound was not met (exit 1).
    BoundsNotMet,
    /// Stopped by Ctrl-C (files finished; exit 130).
    Interrupted,
}

impl Outcome {
    /// [`Outcome::BoundsNotMet`] for a completed run whose summary misses a safety bound (with
    /// a line on stderr saying so), else `self`.
    pub fn with_verdict(self, command: &str, s: &Summary, info: &RunInfo) -> Self {
        if self == Self::Done && !bounds_met(s, info) {
            eprintln!(
                "{command}: a safety bound was NOT MET (the table and summary.json say which); exit 1"
            );
            Self::BoundsNotMet
        } else {
            self
        }
    }
}

/// A scenario by built-in name or path.
pub fn resolve_scenario(arg: &str) -> Result<Scenario> {
    let path = Path::new(arg);
    let looks_like_path = arg.ends_with(".toml") || arg.contains(std::path::MAIN_SEPARATOR);
    if looks_like_path || (path.is_file() && uvs_sim::scenario::builtin(arg).is_none()) {
        return Scenario::load(path).map_err(|e| anyhow!("{e}"));
    }
    Scenario::builtin(arg).map_err(|_| {
        anyhow!(
            "--scenario `{arg}`: no built-in scenario of that name and no such .toml file (built-ins: {})",
            builtin_names().map(|(n, _)| n).collect::<Vec<_>>().join(", ")
        )
    })
}

pub(crate) fn episode_for(
    source: &str,
    scenario: &Scenario,
    seed: Option<u64>,
    duration: Option<f64>,
    camera: Option<&str>,
) -> Result<Episode> {
    if let Some(d) = duration
        && !(d.is_finite() && d > 0.0 && d <= 86_400.0)
    {
        bail!("--duration {d}: expected a simulated time in (0, 86400] s");
    }
    Episode::new(
        scenario,
        EpisodeOptions {
            seed,
            duration_s: duration,
            camera: camera.and_then(uvs_sim::scenario::CameraMode::from_name),
            ..EpisodeOptions::default()
        },
    )
    // `source` names the file (or the built-in); a robot error names the URDF itself.
    .map_err(|e| match (&e, &scenario.urdf) {
        (uvs_sim::episode::EpisodeError::Robot(_), Some(_)) => {
            anyhow!("{source}: scenario `{}`: robot.urdf: {e}", scenario.name)
        }
        _ => anyhow!("{source}: scenario `{}`: {e}", scenario.name),
    })
}

/// `UVS_PROFILE=1`: where the wall time went, part by part, on stderr.
fn print_profile(command: &str, p: &uvs_sim::episode::Profile, wall_s: f64) {
    let parts = [
        ("script (person, target)", p.script_s),
        ("sensors", p.sensors_s),
        ("controller", p.controller_s),
        ("physics", p.physics_s),
        ("truth and metrics", p.truth_s),
        ("recorder", p.recorder_s),
    ];
    let counted: f64 = parts.iter().map(|(_, s)| s).sum();
    eprintln!("{command}: wall time by part ({wall_s:.2} s in all)");
    for (name, s) in parts.into_iter().chain([(
        "the rest (loop, log, progress)",
        (wall_s - counted).max(0.0),
    )]) {
        let share = if wall_s > 0.0 {
            100.0 * s / wall_s
        } else {
            0.0
        };
        eprintln!("  {name:<32} {s:>8.3} s  {share:>5.1} %");
    }
}

/// Directories created by [`prepare_out_dir`], removed again if the run cannot start.
pub(crate) struct Created(Option<PathBuf>);

impl Created {
    fn undo(&self, out: &Path) {
        match &self.0 {
            Some(top) => {
                let _ = std::fs::remove_dir_all(top);
            }
            None => {
                let _ = std::fs::remove_file(out.join("run.mcap"));
                let _ = std::fs::remove_dir(out.join("plots"));
            }
        }
    }
}

const RUN_FILES: [&str; 2] = ["run.mcap", "summary.json"];

fn prepare_out(out: &Path, force: bool) -> Result<Created> {
    prepare_out_dir(out, force, &RUN_FILES, &[], "a run")
}

/// Make `out` ready for a command's files: `files` and `dirs` (whole) that a previous run left
/// there are refused without `force` and removed with it, and so are the PNGs of `plots/` (the
/// directory too once empty: other files in it are kept). `what` names the previous run in the
/// refusal. A directory created here is removed again by [`Created::undo`].
pub(crate) fn prepare_out_dir(
    out: &Path,
    force: bool,
    files: &[&str],
    dirs: &[&str],
    what: &str,
) -> Result<Created> {
    if out.exists() {
        if !out.is_dir() {
            bail!("--out {}: exists and is not a directory", out.display());
        }
        let existing: Vec<&str> = files
            .iter()
            .chain(dirs)
            .copied()
            .filter(|f| out.join(f).exists())
            .collect();
        if !existing.is_empty() && !force {
            bail!(
                "--out {}: {what} is already there ({}); pass --force to replace it",
                out.display(),
                existing.join(", ")
            );
        }
        for f in files {
            let p = out.join(f);
            if p.exists() {
                std::fs::remove_file(&p)
                    .with_context(|| format!("--out {}: cannot remove", p.display()))?;
            }
        }
        for d in dirs {
            let p = out.join(d);
            if p.exists() {
                std::fs::remove_dir_all(&p)
                    .with_context(|| format!("--out {}: cannot remove", p.display()))?;
            }
        }
        if let Ok(entries) = std::fs::read_dir(out.join("plots")) {
            for e in entries.flatten() {
                if e.path().extension().is_some_and(|x| x == "png") {
                    let _ = std::fs::remove_file(e.path());
                }
            }
            // Gone if it is empty now: a run without a log draws no plots, and leaves no
            // empty plots/ behind.
            let _ = std::fs::remove_dir(out.join("plots"));
        }
        return Ok(Created(None));
    }
    // The top-most directory that does not exist yet: removed again on failure.
    let mut top = out.to_path_buf();
    while let Some(parent) = top.parent() {
        if parent.as_os_str().is_empty() || parent.exists() {
            break;
        }
        top = parent.to_path_buf();
    }
    std::fs::create_dir_all(out)
        .map_err(|e| anyhow!("--out {}: cannot create the directory: {e}", out.display()))?;
    Ok(Created(Some(top)))
}

struct Progress {
    command: &'static str,
    bar: Option<ProgressBar>,
    plain: bool,
    next_plain: usize,
    started: Instant,
    /// The controller's calibration stall was reported (until it clears).
    stall_reported: bool,
}

impl Progress {
    fn new(quiet: bool, total: usize, command: &'static str) -> Self {
        let tty = std::io::stderr().is_terminal();
        let bar = (!quiet && tty).then(|| {
            let bar = ProgressBar::with_draw_target(
                Some(total as u64),
                ProgressDrawTarget::stderr_with_hz(10),
            );
            if let Ok(style) =
                ProgressStyle::with_template("{bar:30.cyan/blue} {percent:>3}% {msg}")
            {
                bar.set_style(style.progress_chars("=> "));
            }
            bar
        });
        Self {
            command,
            bar,
            plain: !quiet && !tty,
            next_plain: 0,
            started: Instant::now(),
            stall_reported: false,
        }
    }

    fn update(&mut self, episode: &Episode) {
        let done = episode.ticks_done();
        let total = episode.ticks_total();
        let t = episode.time_s();
        let wall = self.started.elapsed().as_secs_f64();
        let rtf = if wall > 0.0 { t / wall } else { 0.0 };
        let mode = episode.controller().mode().name();
        let duration = episode.duration_s();
        let stall = episode.controller().calibration_stall();
        if let Some(stall) = stall.filter(|_| !self.stall_reported) {
            let line = format!(
                "{}: calibration unfinished at {t:.1} s ({}): {stall}",
                self.command,
                stall.name()
            );
            match &self.bar {
                Some(bar) => bar.println(line),
                None if self.plain => eprintln!("{line}"),
                None => {}
            }
        }
        self.stall_reported = stall.is_some();
        if let Some(bar) = &self.bar {
            if done % 50 == 0 || done == total {
                bar.set_position(done as u64);
                // Short enough for an 80-column terminal next to the bar.
                bar.set_message(format!("{t:5.1}/{duration:.0} s  RTF {rtf:4.1}  {mode}"));
            }
        } else if self.plain && (done >= self.next_plain || done == total) {
            eprintln!(
                "{}: {:3.0}%  t {t:6.1} / {duration:.1} s   real-time factor {rtf:5.2}   mode {mode}",
                self.command,
                100.0 * done as f64 / total.max(1) as f64
            );
            self.next_plain = done + total.div_ceil(10).max(1);
        }
    }

    fn finish(&self) {
        if let Some(bar) = &self.bar {
            bar.finish_and_clear();
        }
    }
}

pub(crate) fn interrupt_flag() -> Arc<AtomicBool> {
    static FLAG: std::sync::OnceLock<Arc<AtomicBool>> = std::sync::OnceLock::new();
    FLAG.get_or_init(|| {
        let flag = Arc::new(AtomicBool::new(false));
        let f = flag.clone();
        // Without a handler Ctrl-C still kills the process; with one the log is finished.
        let _ = ctrlc::set_handler(move || f.store(true, Ordering::SeqCst));
        flag
    })
    .clone()
}

fn run_loop<R: Recorder<Error = RecordError>>(
    episode: &mut Episode,
    recorder: &mut R,
    progress: &mut Progress,
    pace: Option<f64>,
) -> Result<(), RecordError> {
    progress.update(episode);
    let start = Instant::now();
    let t0 = episode.time_s();
    while !episode.finished() {
        episode.step(recorder)?;
        progress.update(episode);
        if let Some(speed) = pace {
            // Sleep off a lead of more than 2 ms (sleeping every tick would cost more than it
            // paces); behind, run on at full speed.
            let due = (episode.time_s() - t0) / speed;
            let lead = due - start.elapsed().as_secs_f64();
            if lead > 0.002 {
                std::thread::sleep(std::time::Duration::from_secs_f64(lead));
            }
        }
    }
    Ok(())
}

/// `uvs-cli simulate`.
pub fn simulate(args: &SimulateArgs) -> Result<Outcome> {
    let scenario = resolve_scenario(&args.scenario)?;
    if !(args.image_rate.is_finite() && (0.0..=1000.0).contains(&args.image_rate)) {
        bail!(
            "--image-rate {}: expected images per second in [0, 1000]",
            args.image_rate
        );
    }
    let speed = args.speed.unwrap_or(1.0);
    if !(speed.is_finite() && speed > 0.0 && speed <= 1000.0) {
        bail!("--speed {speed}: expected simulated seconds per second in (0, 1000]");
    }
    if args.speed.is_some() && args.live.is_none() {
        bail!("--speed paces a live run: add --live (without it the run goes as fast as it can)");
    }
    let live_addr = match &args.live {
        Some(_) if args.no_log => bail!("--live serves the log's messages: drop --no-log"),
        Some(text) => Some(crate::live::parse_addr(text).map_err(|e| anyhow!("--live {e}"))?),
        None => None,
    };
    let mut episode = episode_for(
        &args.scenario,
        &scenario,
        args.seed,
        args.duration,
        args.camera.as_deref(),
    )?;
    let out = args.out.clone().unwrap_or_else(|| {
        PathBuf::from("runs").join(format!("{}-{}", scenario.name, episode.seed()))
    });
    let live = live_addr.map(start_live).transpose()?;
    let played = play(
        &mut episode,
        &Play {
            out: &out,
            force: args.force,
            quiet: args.quiet,
            no_log: args.no_log,
            image_rate: args.image_rate,
            interrupt: interrupt_flag(),
            command: "simulate",
            wall_clock: false,
            live: live.as_ref(),
            pace: live.as_ref().map(|_| speed),
        },
    )?;
    if let Some(live) = live {
        live.stop();
    }
    let json = serde_json::to_value(&played.summary)?;
    finish_outputs(&played, json, &out, args.quiet)?;
    if !args.quiet {
        out!(
            "\n{:.1} s simulated in {:.1} s of wall time (real-time factor {:.2})",
            played.summary.duration_s,
            played.wall_s,
            played.summary.duration_s / played.wall_s.max(1e-9)
        );
        print_outputs(&out, args.no_log, &played.plots);
    }
    if let Err(why) = &played.plots
        && !args.no_log
    {
        eprintln!("warning: plots not drawn: {why}");
    }
    Ok(played
        .outcome
        .with_verdict("simulate", &played.summary, &played.info))
}

/// How [`play`] runs an episode.
pub(crate) struct Play<'a> {
    pub out: &'a Path,
    pub force: bool,
    pub quiet: bool,
    pub no_log: bool,
    pub image_rate: f64,
    pub interrupt: Arc<AtomicBool>,
    /// The command's name, for its messages.
    pub command: &'static str,
    /// The loop is on the wall clock (`run`): the log never makes it wait
    /// ([`McapRecorder::never_waiting`]).
    pub wall_clock: bool,
    /// Serve the log's messages live as they are written.
    pub live: Option<&'a LiveServer>,
    /// Pace the episode to wall time at this speed (simulated s per s).
    pub pace: Option<f64>,
}

/// Start the live server of `--live ADDR` and say where it listens (on stderr, so that the
/// tables on stdout stay as they are).
pub(crate) fn start_live(addr: std::net::SocketAddr) -> Result<LiveServer> {
    let live = LiveServer::start(addr).map_err(|e| anyhow!("--live {e}"))?;
    eprintln!(
        "live: ws://{0} (watch it with `uvs-cli view ws://{0}`)",
        live.addr()
    );
    Ok(live)
}

/// What [`play`] produced.
pub(crate) struct Played {
    pub summary: Summary,
    pub info: RunInfo,
    pub outcome: Outcome,
    pub wall_s: f64,
    pub plots: Result<Vec<PathBuf>, String>,
    /// How the log's queue behaved (`None` without a log).
    pub log_queue: Option<QueueStats>,
}

/// Run `episode` to its end (or the interrupt), logging every tick to `out/run.mcap` unless
/// `no_log`, and draw the plots from the log.
pub(crate) fn play(episode: &mut Episode, how: &Play<'_>) -> Result<Played> {
    let out = how.out;
    let info = RunInfo::of(episode);
    let created = prepare_out(out, how.force)?;
    let mcap_path = out.join("run.mcap");
    let mut progress = Progress::new(how.quiet, episode.ticks_total(), how.command);
    let wall = Instant::now();
    let (result, mut recorder) = if how.no_log {
        let mut r = NoLog {
            interrupt: how.interrupt.clone(),
        };
        (run_loop(episode, &mut r, &mut progress, how.pace), None)
    } else {
        let created_log = match how.live {
            Some(live) => McapRecorder::create_live(
                &mcap_path,
                episode,
                &info,
                how.interrupt.clone(),
                live.tap(),
            ),
            None => McapRecorder::create(&mcap_path, episode, &info, how.interrupt.clone()),
        };
        let mut r = match created_log {
            Ok(r) if how.wall_clock => r.with_image_rate(how.image_rate).never_waiting(),
            Ok(r) => r.with_image_rate(how.image_rate),
            Err(e) => {
                created.undo(out);
                bail!("--out {}: cannot write the log: {e}", out.display());
            }
        };
        (run_loop(episode, &mut r, &mut progress, how.pace), Some(r))
    };
    progress.finish();
    let wall_s = wall.elapsed().as_secs_f64();
    if std::env::var_os("UVS_PROFILE").is_some() {
        print_profile(how.command, episode.profile(), wall_s);
    }
    let summary = episode.summary();
    let log_queue = recorder.as_ref().map(McapRecorder::queue_stats);
    if let Some(r) = recorder.as_mut() {
        r.finish(Some(&summary), episode.time_s())
            .with_context(|| format!("{}: cannot finish the log", mcap_path.display()))?;
    }
    let outcome = match result {
        Ok(()) => Outcome::Done,
        Err(RecordError::Interrupted) => {
            eprintln!(
                "{}: interrupted at t = {:.3} s; the log and the summary cover the ticks run",
                how.command,
                episode.time_s()
            );
            Outcome::Interrupted
        }
        Err(e) => {
            return Err(anyhow!(
                "{}: {e} (the log was finished)",
                mcap_path.display()
            ));
        }
    };
    let plots = if how.no_log {
        Err("no plots without the log (--no-log)".to_string())
    } else {
        let log = report::read(&mcap_path)?;
        let dir = out.join("plots");
        std::fs::create_dir_all(&dir)
            .with_context(|| format!("{}: cannot create", dir.display()))?;
        crate::plots::draw_all(&log, &log.series, &dir)
    };
    Ok(Played {
        summary,
        info,
        outcome,
        wall_s,
        plots,
        log_queue,
    })
}

/// Write `json` as `out/summary.json` and print the table (unless `quiet`).
pub(crate) fn finish_outputs(
    played: &Played,
    json: serde_json::Value,
    out: &Path,
    quiet: bool,
) -> Result<()> {
    let text = serde_json::to_string_pretty(&json)? + "\n";
    let summary_path = out.join("summary.json");
    std::fs::write(&summary_path, text)
        .with_context(|| format!("{}: cannot write", summary_path.display()))?;
    if !quiet {
        print_table(&played.summary, &played.info);
    }
    Ok(())
}

pub(crate) fn print_outputs(out: &Path, no_log: bool, plots: &Result<Vec<PathBuf>, String>) {
    out!("results in {}/", out.display());
    print_written(no_log, plots);
}

/// The files of [`print_outputs`], without the directory line.
fn print_written(no_log: bool, plots: &Result<Vec<PathBuf>, String>) {
    if !no_log {
        out!(
            "  run.mcap       the log (open it in Foxglove; `uvs-cli report` re-derives the rest)"
        );
    }
    out!("  summary.json   the metrics");
    if let Ok(files) = plots {
        let names: Vec<String> = files
            .iter()
            .filter_map(|p| p.file_name().map(|n| n.to_string_lossy().into_owned()))
            .collect();
        out!("  plots/         {}", names.join(", "));
    }
}

/// `uvs-cli report`: the verdict of the log's summary ([`Outcome::BoundsNotMet`] when a
/// safety bound was not met).
pub fn report_cmd(args: &ReportArgs) -> Result<Outcome> {
    let out = args.out.clone().unwrap_or_else(|| {
        args.mcap
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .map_or_else(|| PathBuf::from("."), Path::to_path_buf)
    });
    // Checked before the log is read: a run's own summary.json (with `run`'s link figures,
    // which the log does not hold) is not replaced by accident.
    for existing in [out.join("summary.json"), out.join("plots")] {
        if existing.exists() && !args.force {
            bail!(
                "{}: already there; pass --force to replace it, or --out DIR",
                existing.display()
            );
        }
    }
    let log = report::read(&args.mcap)?;
    if let Some(damage) = &log.damage {
        eprintln!("warning: {damage}; the summary and plots cover the ticks before it");
    }
    let summary = log.summary.clone();
    let plots = report::write_outputs(&log, &out)?;
    if !args.quiet {
        print_table(&summary, &log.info);
        match &log.logged_summary {
            Some(s) if *s == summary => {
                out!("\nthe re-derived summary equals the one the run logged")
            }
            Some(_) => {
                out!("\nnote: the re-derived summary differs from the one the run logged")
            }
            None => out!("\nthe log has no /uvs/summary (the run did not finish)"),
        }
        out!("wrote in {}/", out.display());
        print_written(true, &plots);
    }
    if let Err(why) = plots {
        eprintln!("warning: plots not drawn: {why}");
    }
    Ok(Outcome::Done.with_verdict("report", &summary, &log.info))
}

/// `uvs-cli scenarios`.
pub fn scenarios() {
    let width = builtin_names().map(|(n, _)| n.len()).max().unwrap_or(0);
    for (name, description) in builtin_names() {
        out!("{name:width$}  {description}");
    }
}

/// `uvs-cli check FILE`.
pub fn check(file: &Path) -> Result<()> {
    let scenario = Scenario::load(file).map_err(|e| anyhow!("{e}"))?;
    // Building the episode checks the URDF, the controller overrides and the sensors too.
    let episode = episode_for(&file.display().to_string(), &scenario, None, None, None)?;
    let links = episode.model().links();
    let capsules: usize = links
        .iter()
        .map(|l| l.capsules.len() - l.tool_capsules)
        .sum();
    let from_meshes: usize = links.iter().map(|l| l.mesh_capsules).sum();
    let skipped: usize = links.iter().map(|l| l.skipped_meshes).sum();
    out!(
        "{}: ok: scenario `{}`, {:.1} s, seed {}, {} DOF, {} collision capsules ({} fitted to \
         meshes, {} meshes skipped), {} rig move(s): {}",
        file.display(),
        scenario.name,
        scenario.duration_s,
        scenario.seed_default,
        episode.model().dof(),
        capsules,
        from_meshes,
        skipped,
        scenario.rig_events.len(),
        scenario.description
    );
    let keys = scenario.randomized_keys();
    if !keys.is_empty() {
        out!("  drawn per seed ([randomize]):");
        for k in keys {
            out!("    {k}");
        }
    }
    for l in links.iter().filter(|l| l.capsules.is_empty()) {
        eprintln!(
            "warning: {}: link `{}` has no collision geometry ({} mesh(es) skipped): \
             nothing keeps it from people, the table or the arm",
            file.display(),
            l.name,
            l.skipped_meshes
        );
    }
    Ok(())
}

fn opt(v: Option<f64>, scale: f64, unit: &str, digits: usize) -> String {
    v.map_or_else(
        || "-".to_string(),
        |x| {
            format!("{:.digits$} {unit}", x * scale)
                .trim_end()
                .to_string()
        },
    )
}

fn mark(ok: bool) -> &'static str {
    if ok { "met" } else { "NOT MET" }
}

/// A table cell for a list: its first few items, and how many more `summary.json` holds.
fn first_few(items: &[String]) -> String {
    const SHOWN: usize = 4;
    match items.len() {
        0 => "-".to_string(),
        n if n <= SHOWN => items.join(", "),
        n => format!(
            "{}, ... ({n} in all, in summary.json)",
            items[..SHOWN].join(", ")
        ),
    }
}

/// The summary as a readable table, each safety bound marked.
pub fn print_table(s: &Summary, info: &RunInfo) {
    out!(
        "\nscenario {} (seed {}): {:.1} s, {} ticks",
        s.scenario,
        s.seed,
        s.duration_s,
        s.ticks
    );
    let row = |k: &str, v: String| out!("  {k:<46} {v}");
    let src = s.sources;
    if src != uvs_sim::metrics::Sources::default() {
        let name = |x: uvs_sim::metrics::Source| format!("{x:?}").to_lowercase();
        out!(
            "sensors: cameras {}, skeleton {}{}",
            name(src.cameras),
            name(src.skeleton),
            if src.cameras == uvs_sim::metrics::Source::Live {
                " (no truth of the target or the rig: their accuracy is not graded)"
            } else {
                ""
            }
        );
    }
    out!("tracking");
    row("position error RMS", opt(s.tracking.rms_mm, 1.0, "mm", 1));
    row("position error p95", opt(s.tracking.p95_mm, 1.0, "mm", 1));
    row(
        "orientation error RMS",
        opt(s.tracking.orientation_rms_deg, 1.0, "deg", 2),
    );
    let t = &s.tracking;
    row(
        &format!("steady ({:.1} s): error RMS / p95", t.steady_s),
        format!(
            "{} / {}",
            opt(t.steady_rms_mm, 1.0, "mm", 1),
            opt(t.steady_p95_mm, 1.0, "mm", 1)
        ),
    );
    row(
        "steady: orientation RMS",
        opt(t.steady_orientation_rms_deg, 1.0, "deg", 2),
    );
    row(
        "steady: estimation / normal / following",
        format!(
            "{} / {} / {}",
            opt(t.estimation_mm, 1.0, "mm", 1),
            opt(t.normal_error_deg, 1.0, "deg", 2),
            opt(t.following_mm, 1.0, "mm", 1)
        ),
    );
    row(
        "steady: field active / path ratio",
        format!(
            "{} / {}",
            opt(t.field_active_fraction, 100.0, "%", 0),
            opt(t.path_ratio, 1.0, "", 2).trim_end()
        ),
    );
    let settle: Vec<String> = t
        .acquisitions
        .iter()
        .map(|a| {
            format!(
                "{:.1} s: {} (floor {})",
                a.t_s,
                opt(a.settle_s, 1.0, "s", 2),
                opt(a.floor_s, 1.0, "s", 2)
            )
        })
        .collect();
    row(
        "acquisitions (at: settled after, move floor)",
        first_few(&settle),
    );
    let recoveries: Vec<String> = t.recovery_s.iter().map(|r| opt(*r, 1.0, "s", 2)).collect();
    row(
        &format!("constrained {:.1} s; recoveries", t.constrained_s),
        first_few(&recoveries),
    );
    out!("calibration");
    row(
        "first calibrated after",
        opt(s.calibration.time_to_first_s, 1.0, "s", 2),
    );
    row(
        "final rotation error",
        opt(s.calibration.rotation_error_deg, 1.0, "deg", 3),
    );
    row(
        "final translation error",
        opt(s.calibration.translation_error_mm, 1.0, "mm", 2),
    );
    row(
        "final workspace error",
        opt(s.calibration.workspace_error_mm, 1.0, "mm", 2),
    );
    row("estimates", s.calibration.count.to_string());
    for (i, m) in s.rig_moves.iter().enumerate() {
        row(
            &format!("rig move {} at {:.1} s", i + 1, m.t_s),
            format!(
                "detected after {}, recalibrated after {}, {} / {}",
                opt(m.detected_after_s, 1.0, "s", 2),
                opt(m.recalibrated_after_s, 1.0, "s", 2),
                opt(m.rotation_error_deg, 1.0, "deg", 3),
                opt(m.workspace_error_mm, 1.0, "mm", 2)
            ),
        );
    }
    out!("safety bounds");
    for b in safety_bounds(s, info.protective_distance_m) {
        let label = match b.name {
            "min_human_distance" => "min human distance",
            "min_table_clearance" => "min table clearance",
            "min_self_distance" => "min link-link distance",
            "contacts" => "contacts",
            "joint_limit_violations" => "joint limit violations",
            _ => "max joint speed / limit",
        };
        let value = match (b.value, b.name) {
            (None, "min_human_distance") => "- (nobody)".to_string(),
            (None, _) => "-".to_string(),
            (Some(v), "contacts" | "joint_limit_violations") => format!("{v:.0}"),
            (Some(v), "max_joint_speed_ratio") => format!("{v:.3}"),
            (Some(v), _) => format!("{v:.3} m"),
        };
        match b.value {
            Some(_) => out!(
                "  {:<46} {value:<14} {}",
                format!("{label} {}", b.limit),
                mark(b.met)
            ),
            None if b.name == "min_human_distance" => row(label, value),
            None => row(&format!("{label} {}", b.limit), value),
        }
    }
    out!(
        "  {:<46} {:<14} {}",
        "all safety bounds",
        "",
        mark(bounds_met(s, info))
    );
    let safety = &s.safety;
    row(
        "inside protective: robot- / person-caused",
        format!(
            "{} / {} ticks, {} entr{}",
            safety.robot_caused_protective_violations,
            safety.person_caused_protective_violations,
            safety.protective_entry_count,
            if safety.protective_entry_count == 1 {
                "y"
            } else {
                "ies"
            }
        ),
    );
    row(
        &format!(
            "max arm speed within {:.2} m of a person",
            2.0 * info.protective_distance_m
        ),
        opt(safety.max_robot_speed_near_person_mps, 1.0, "m/s", 3),
    );
    row(
        "min singular value of the tip Jacobian",
        opt(s.safety.min_singular_value, 1.0, "", 3),
    );
    for named in &info.named_joints {
        let min = s.safety.min_abs_named_joint_rad.get(&named.name).copied();
        let value = opt(min, 1.0, "rad", 3);
        // Against the filter's margin where it holds one (held within 1 mrad: the damper
        // brakes at a_max, and one tick's motion at the margin is below that).
        let value = match (named.margin_rad, min) {
            (Some(m), Some(x)) => {
                let held = if x >= m - 1e-3 { "held" } else { "NOT HELD" };
                format!("{value:<14} margin {m:.3} rad {held}")
            }
            _ => value,
        };
        row(
            &format!("min |q| {} ({})", named.name, named.joint_name),
            value,
        );
    }
    out!("timing");
    row(
        "controller tick p50 / p99",
        format!(
            "{:.1} / {:.1} us",
            s.timing.controller_tick_p50_us, s.timing.controller_tick_p99_us
        ),
    );
    row(
        "real-time factor",
        format!("{:.2}", s.timing.realtime_factor),
    );
    out!("time per mode");
    for (mode, t) in &s.modes {
        if *t > 0.0 {
            row(mode, format!("{t:.2} s"));
        }
    }
}

/// Whether every safety bound of `s` is met ([`safety_bounds`]).
pub fn bounds_met(s: &Summary, info: &RunInfo) -> bool {
    safety_bounds(s, info.protective_distance_m)
        .iter()
        .all(|b| b.met)
}
