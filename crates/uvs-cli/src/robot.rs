//! `uvs-cli robot-sim` (a simulated robot controller speaking simple_message) and `uvs-cli run`
//! (the controller on a real link, with a cell file).

use std::net::IpAddr;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};
use std::time::{Duration, Instant};

use anyhow::{Context, Result, anyhow, bail};
use serde::Deserialize;
use serde_json::json;
use uvs_core::robot::RobotModel;
use uvs_robot::arm::{LinkArm, LoopStats};
use uvs_robot::client::{LinkConfig, LinkCounters, LinkJoints, RobotLink};
use uvs_robot::sim::{RobotSim, RobotSimConfig, StateMessage};
use uvs_sim::episode::{Episode, EpisodeError, EpisodeOptions};
use uvs_sim::scenario::CameraMode;
use uvs_sim::worker::WorkerStats;

use crate::feeds;
use crate::simulate::{self, Outcome, Play};

/// Arguments of `robot-sim`.
#[derive(clap::Args, Debug)]
pub struct RobotSimArgs {
    /// Address to listen on.
    #[arg(long, default_value = "127.0.0.1")]
    pub bind: IpAddr,
    /// Motion port (simple_message: 11000; 0: any free port, printed).
    #[arg(long, default_value_t = 11000)]
    pub motion_port: u16,
    /// State port (simple_message: 11002; 0: any free port, printed).
    #[arg(long, default_value_t = 11002)]
    pub state_port: u16,
    /// The arm: `tx90` (built in) or a URDF file.
    #[arg(long, default_value = "tx90")]
    pub model: String,
    /// Initial joint angles (degrees, comma-separated, one per joint; default: the TX90's
    /// usual start 0,20,90,0,45,0 for the TX90, zeros for a URDF).
    #[arg(long, allow_hyphen_values = true)]
    pub q0_deg: Option<String>,
    /// Delay of every state message (ms).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub latency_ms: f64,
    /// Uniform jitter of the delay (± ms; messages keep their order).
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub jitter_ms: f64,
    /// Publish JOINT_FEEDBACK (time, positions, velocities) instead of JOINT_POSITION.
    #[arg(long)]
    pub feedback: bool,
    /// Seed of the jitter.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
}

/// The TX90's start in the built-in scenarios (deg).
const TX90_Q0_DEG: [f64; 6] = [0.0, 20.0, 90.0, 0.0, 45.0, 0.0];

/// `path` as the cell file names it: relative to the cell file's directory.
fn beside(cell_dir: Option<&Path>, path: &Path) -> PathBuf {
    match cell_dir {
        Some(dir) if path.is_relative() => dir.join(path),
        _ => path.to_path_buf(),
    }
}

/// `tx90` or a URDF file.
fn load_model(model: &str) -> Result<RobotModel> {
    if model == "tx90" {
        return Ok(RobotModel::tx90());
    }
    let text =
        std::fs::read_to_string(model).map_err(|e| anyhow!("model `{model}`: cannot read: {e}"))?;
    RobotModel::from_urdf_str(&text, model, None, None).map_err(|e| anyhow!("model `{model}`: {e}"))
}

fn parse_q0_deg(text: &str, dof: usize) -> Result<Vec<f64>> {
    let q: Vec<f64> = text
        .split(',')
        .map(|v| {
            v.trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .ok_or_else(|| anyhow!("--q0-deg `{text}`: `{}` is not a finite angle", v.trim()))
        })
        .collect::<Result<_>>()?;
    if q.len() != dof {
        bail!(
            "--q0-deg `{text}`: {} angles for a {dof}-joint arm",
            q.len()
        );
    }
    Ok(q.iter().map(|d| d.to_radians()).collect())
}

/// SIGINT and SIGTERM set the returned flag (and a second one exits at once, as usual).
fn termination_flag() -> Result<Arc<AtomicBool>> {
    use signal_hook::consts::{SIGINT, SIGTERM};
    let flag = Arc::new(AtomicBool::new(false));
    for sig in [SIGINT, SIGTERM] {
        // The second signal terminates at once: a stuck shutdown can still be killed.
        signal_hook::flag::register_conditional_shutdown(sig, 130, flag.clone())
            .context("cannot install the signal handlers")?;
        signal_hook::flag::register(sig, flag.clone())
            .context("cannot install the signal handlers")?;
    }
    Ok(flag)
}

/// `uvs-cli robot-sim`.
pub fn robot_sim(args: &RobotSimArgs) -> Result<Outcome> {
    use signal_hook::consts::{SIGUSR1, SIGUSR2};
    let model = load_model(&args.model)?;
    let q0 = match &args.q0_deg {
        Some(text) => parse_q0_deg(text, model.dof())?,
        None if args.model == "tx90" => TX90_Q0_DEG.iter().map(|d| d.to_radians()).collect(),
        None => vec![0.0; model.dof()],
    };
    let finite_ms = |key: &str, v: f64| {
        if v.is_finite() && (0.0..=10_000.0).contains(&v) {
            Ok(v * 1e-3)
        } else {
            Err(anyhow!("--{key} {v}: expected 0 to 10000 ms"))
        }
    };
    let config = RobotSimConfig {
        bind: args.bind,
        motion_port: args.motion_port,
        state_port: args.state_port,
        q0,
        latency_s: finite_ms("latency-ms", args.latency_ms)?,
        jitter_s: finite_ms("jitter-ms", args.jitter_ms)?,
        state_message: if args.feedback {
            StateMessage::JointFeedback
        } else {
            StateMessage::JointPosition
        },
        seed: args.seed,
        ..RobotSimConfig::default()
    };
    let stop = termination_flag()?;
    let estop_on = Arc::new(AtomicBool::new(false));
    let estop_off = Arc::new(AtomicBool::new(false));
    signal_hook::flag::register(SIGUSR1, estop_on.clone()).context("cannot install SIGUSR1")?;
    signal_hook::flag::register(SIGUSR2, estop_off.clone()).context("cannot install SIGUSR2")?;
    let sim = RobotSim::start(&model, EpisodeOptions::default().world, config)?;
    out!(
        "robot-sim: {} ({} joints): motion port {}, state port {}; Ctrl-C or SIGTERM stops it, \
         SIGUSR1 engages the e-stop, SIGUSR2 releases it",
        if args.model == "tx90" {
            "TX90"
        } else {
            &args.model
        },
        model.dof(),
        sim.motion_addr(),
        sim.state_addr()
    );
    use std::io::Write as _;
    let _ = std::io::stdout().flush();
    while !stop.load(Ordering::SeqCst) {
        if estop_on.swap(false, Ordering::SeqCst) {
            sim.set_estop(true);
            eprintln!("robot-sim: e-stop engaged");
        }
        if estop_off.swap(false, Ordering::SeqCst) {
            sim.set_estop(false);
            eprintln!("robot-sim: e-stop released");
        }
        if !sim.running() {
            bail!("robot-sim: the controller's thread ended unexpectedly");
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    let c = sim.stop();
    out!(
        "robot-sim: stopped; {} points taken ({} refused: {} limits, {} velocity, {} queue full, \
         {} e-stop), {} stops, {} connections ({} refused), {} bad frames",
        c.points_accepted,
        c.refused_limits + c.refused_velocity + c.refused_queue_full + c.refused_estop,
        c.refused_limits,
        c.refused_velocity,
        c.refused_queue_full,
        c.refused_estop,
        c.stops,
        c.connections,
        c.clients_refused,
        c.decode_errors
    );
    Ok(Outcome::Done)
}

/// A cell file (`uvs-cli run --cell`): the robot link, what supplies the script, and the
/// sources of the cameras and the skeleton. `docs/robot.md` documents every key.
#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct CellFile {
    /// Name of the cell (for the output directory).
    name: Option<String>,
    robot: RobotTable,
    #[serde(default)]
    script: ScriptTable,
    #[serde(default)]
    rig: RigTable,
    #[serde(default)]
    cameras: CamerasTable,
    #[serde(default)]
    skeleton: SkeletonTable,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct RobotTable {
    #[serde(default = "default_model")]
    model: String,
    #[serde(default = "default_host")]
    host: String,
    #[serde(default = "default_motion_port")]
    motion_port: u16,
    #[serde(default = "default_state_port")]
    state_port: u16,
    #[serde(default = "default_stream_rate")]
    stream_rate_hz: f64,
    #[serde(default = "default_command_timeout")]
    command_timeout_s: f64,
    /// How long `run` waits for the robot's first joint state.
    #[serde(default = "default_connect_timeout")]
    connect_timeout_s: f64,
}

fn default_model() -> String {
    "tx90".into()
}
fn default_host() -> String {
    "127.0.0.1".into()
}
fn default_motion_port() -> u16 {
    11000
}
fn default_state_port() -> u16 {
    11002
}
fn default_stream_rate() -> f64 {
    250.0
}
fn default_command_timeout() -> f64 {
    0.1
}
fn default_connect_timeout() -> f64 {
    5.0
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct ScriptTable {
    /// A built-in scenario or a scenario file (relative to the cell file).
    #[serde(default = "default_scenario")]
    scenario: String,
    seed: Option<u64>,
}

impl Default for ScriptTable {
    fn default() -> Self {
        Self {
            scenario: default_scenario(),
            seed: None,
        }
    }
}

fn default_scenario() -> String {
    "default".into()
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct RigTable {
    /// A rig file (`uvs-cli calibrate-rig`; relative to the cell file): the cameras'
    /// intrinsics and stereo extrinsics, in place of the script scenario's.
    file: Option<PathBuf>,
}

#[derive(Debug, Deserialize, Default)]
#[serde(deny_unknown_fields)]
struct CamerasTable {
    #[serde(default)]
    source: CameraSource,
    /// Simulated cameras: `projected` or `rendered` (default: the scenario's).
    mode: Option<String>,
    /// Live cameras: the left and right camera (a V4L2 device index for `devices`; a video
    /// file or an image directory, relative to the cell file, for `files`).
    left: Option<String>,
    right: Option<String>,
    /// Live cameras: frame rate (Hz) asked of devices and assumed for image sequences without
    /// `times.csv`.
    #[serde(default = "default_fps")]
    fps: f64,
    /// Live cameras: time from the middle of the exposure to the grab (s).
    #[serde(default = "default_exposure_latency")]
    exposure_latency_s: f64,
}

fn default_fps() -> f64 {
    30.0
}
fn default_exposure_latency() -> f64 {
    0.03
}

#[derive(Debug, Deserialize, Default, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum CameraSource {
    /// No frames.
    #[default]
    None,
    /// Frames synthesised from the robot's reported joints and the script.
    Simulated,
    /// Two V4L2 cameras.
    Devices,
    /// Two video files or image sequences, replayed at their own pace.
    Files,
}

#[derive(Debug, Deserialize)]
#[serde(deny_unknown_fields)]
struct SkeletonTable {
    #[serde(default)]
    source: SkeletonSourceKind,
    /// `udp`: the address and port the tracker's datagrams come to.
    #[serde(default = "default_skeleton_bind")]
    bind: IpAddr,
    #[serde(default = "default_skeleton_port")]
    port: u16,
    /// `file`: the messages to replay, one per line (relative to the cell file).
    file: Option<PathBuf>,
    /// Capture-to-send latency of the tracker (s), for messages without a capture time.
    #[serde(default = "default_skeleton_latency")]
    latency_s: f64,
}

impl Default for SkeletonTable {
    fn default() -> Self {
        Self {
            source: SkeletonSourceKind::None,
            bind: default_skeleton_bind(),
            port: default_skeleton_port(),
            file: None,
            latency_s: default_skeleton_latency(),
        }
    }
}

fn default_skeleton_bind() -> IpAddr {
    IpAddr::from([127, 0, 0, 1])
}
fn default_skeleton_port() -> u16 {
    9750
}
fn default_skeleton_latency() -> f64 {
    0.05
}

#[derive(Debug, Deserialize, Default, Clone, Copy, PartialEq, Eq)]
#[serde(rename_all = "lowercase")]
enum SkeletonSourceKind {
    /// No frames.
    #[default]
    None,
    /// Frames synthesised from the script's person.
    Simulated,
    /// JSON datagrams from a tracker.
    Udp,
    /// A file of the same messages, replayed.
    File,
}

/// The live sensors of a cell, checked before the robot is connected; started once the
/// episode's t = 0 is known.
struct LiveSensors {
    cameras: Option<feeds::CameraFeedConfig>,
    skeleton: Option<(feeds::SkeletonSource, f64)>,
}

fn live_sensors(
    cell: &CellFile,
    cell_dir: Option<&Path>,
    scenario: &uvs_sim::scenario::Scenario,
    at: &dyn Fn(&str) -> String,
) -> Result<LiveSensors> {
    let c = &cell.cameras;
    let live = matches!(c.source, CameraSource::Devices | CameraSource::Files);
    for (key, given) in [("left", c.left.is_some()), ("right", c.right.is_some())] {
        if given && !live {
            bail!(
                "{}: only for source = \"devices\" or \"files\"",
                at(&format!("cameras.{key}"))
            );
        }
    }
    if c.mode.is_some() && c.source != CameraSource::Simulated {
        bail!("{}: only for source = \"simulated\"", at("cameras.mode"));
    }
    let cameras = if live {
        if !(c.fps.is_finite() && (1.0..=1000.0).contains(&c.fps)) {
            bail!("{}: {}: expected 1 to 1000 Hz", at("cameras.fps"), c.fps);
        }
        if !(c.exposure_latency_s.is_finite() && (0.0..=1.0).contains(&c.exposure_latency_s)) {
            bail!(
                "{}: {}: expected 0 to 1 s",
                at("cameras.exposure_latency_s"),
                c.exposure_latency_s
            );
        }
        let files = c.source == CameraSource::Files;
        let side = |key: &str, v: &Option<String>| -> Result<String> {
            let v = v.as_ref().ok_or_else(|| {
                anyhow!(
                    "{}: missing (the {key} camera of source = \"{}\")",
                    at(&format!("cameras.{key}")),
                    if files { "files" } else { "devices" }
                )
            })?;
            let key = format!("cameras.{key}");
            if files {
                let path = beside(cell_dir, Path::new(v));
                if !path.exists() {
                    bail!(
                        "{}: `{}`: no such file or directory",
                        at(&key),
                        path.display()
                    );
                }
                Ok(path.display().to_string())
            } else if !v.is_empty() && v.chars().all(|ch| ch.is_ascii_digit()) {
                let device = format!("/dev/video{v}");
                if !Path::new(&device).exists() {
                    bail!("{}: `{v}`: there is no {device}", at(&key));
                }
                Ok(v.clone())
            } else {
                bail!(
                    "{}: `{v}`: expected a V4L2 device index (`0` for /dev/video0)",
                    at(&key)
                )
            }
        };
        let m = &scenario.markers;
        Some(feeds::CameraFeedConfig {
            left: side("left", &c.left)?,
            right: side("right", &c.right)?,
            files,
            fps: c.fps,
            exposure_latency_s: c.exposure_latency_s,
            dictionary: m.dictionary.clone(),
            ids: uvs_vision::MarkerIds::new(m.target_id, &m.ee_face_ids)
                .map_err(|e| anyhow!("{}: markers: {e}", at("script.scenario")))?,
        })
    } else {
        None
    };
    let k = &cell.skeleton;
    if k.file.is_some() && k.source != SkeletonSourceKind::File {
        bail!("{}: only for source = \"file\"", at("skeleton.file"));
    }
    if !(k.latency_s.is_finite() && (0.0..=1.0).contains(&k.latency_s)) {
        bail!(
            "{}: {}: expected 0 to 1 s",
            at("skeleton.latency_s"),
            k.latency_s
        );
    }
    let skeleton = match k.source {
        SkeletonSourceKind::Udp => Some(feeds::SkeletonSource::Udp((k.bind, k.port).into())),
        SkeletonSourceKind::File => {
            let file = k
                .file
                .as_ref()
                .ok_or_else(|| anyhow!("{}: missing (source = \"file\")", at("skeleton.file")))?;
            Some(feeds::SkeletonSource::File(beside(cell_dir, file)))
        }
        SkeletonSourceKind::None | SkeletonSourceKind::Simulated => None,
    };
    Ok(LiveSensors {
        cameras,
        skeleton: skeleton.map(|s| (s, k.latency_s)),
    })
}

/// Arguments of `run`.
#[derive(clap::Args, Debug)]
pub struct RunArgs {
    /// The cell file (see data/cells/).
    #[arg(long)]
    pub cell: PathBuf,
    /// How long to run (s; default: the script scenario's duration).
    #[arg(long, allow_negative_numbers = true)]
    pub duration: Option<f64>,
    /// Output directory (default: runs/<cell name>).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Overwrite an existing run in the output directory.
    #[arg(long)]
    pub force: bool,
    /// No progress and no summary table.
    #[arg(long)]
    pub quiet: bool,
    /// Serve the run live over the Foxglove WebSocket protocol on IP:PORT (default
    /// 127.0.0.1:8765; port 0: any free port, printed).
    #[arg(long, num_args = 0..=1, default_missing_value = "127.0.0.1:8765", value_name = "ADDR")]
    pub live: Option<String>,
}

fn load_cell(path: &Path) -> Result<CellFile> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| anyhow!("--cell {}: cannot read: {e}", path.display()))?;
    // The error names the key (`skeleton.source: unknown variant ...`) as well as the line.
    let de =
        toml::Deserializer::parse(&text).map_err(|e| anyhow!("--cell {}: {e}", path.display()))?;
    serde_path_to_error::deserialize(de).map_err(|e| {
        let key = e.path().to_string();
        let inner = e.into_inner();
        let line = inner.span().map_or(String::new(), |s| {
            format!(
                " (line {})",
                text[..s.start.min(text.len())].matches('\n').count() + 1
            )
        });
        let message = inner.message().trim().replace('\n', " ");
        let key = if key == "." { "the file" } else { &key };
        anyhow!("--cell {}: {key}{line}: {message}", path.display())
    })
}

/// `uvs-cli run`.
pub fn run(args: &RunArgs) -> Result<Outcome> {
    let live_addr = args
        .live
        .as_deref()
        .map(|text| crate::live::parse_addr(text).map_err(|e| anyhow!("--live {e}")))
        .transpose()?;
    let cell = load_cell(&args.cell)?;
    let cell_dir = args.cell.parent().map(Path::to_path_buf);
    let name = cell.name.clone().unwrap_or_else(|| {
        args.cell
            .file_stem()
            .map_or_else(|| "cell".into(), |s| s.to_string_lossy().into_owned())
    });
    let at = |key: &str| format!("--cell {}: {key}", args.cell.display());
    // The script: a built-in scenario, or a file next to the cell file.
    let script = if cell.script.scenario.ends_with(".toml") {
        beside(cell_dir.as_deref(), Path::new(&cell.script.scenario))
            .display()
            .to_string()
    } else {
        cell.script.scenario.clone()
    };
    let mut scenario = simulate::resolve_scenario(&script)
        .map_err(|e| anyhow!("{}: {e}", at("script.scenario")))?;
    let (model_path, tx90) = (&cell.robot.model, cell.robot.model == "tx90");
    if tx90 {
        if let Some(urdf) = &scenario.urdf {
            bail!(
                "{}: `tx90`, but the script scenario's robot is {urdf}",
                at("robot.model")
            );
        }
    } else {
        // The episode reads the URDF (once); its errors name this key.
        let path = beside(cell_dir.as_deref(), Path::new(model_path));
        if !path.is_file() {
            bail!("{}: `{}`: no such file", at("robot.model"), path.display());
        }
        scenario.urdf = Some(path.display().to_string());
    }
    if let Some(file) = &cell.rig.file {
        let path = beside(cell_dir.as_deref(), file);
        let name = path.display().to_string();
        scenario.rig.rig = uvs_vision::rig_file::RigFile::load(&path)
            .and_then(|f| f.rig(&name))
            .map_err(|e| anyhow!("{}: {e}", at("rig.file")))?;
    }
    let camera = match cell.cameras.mode.as_deref() {
        None => None,
        Some(m) => Some(CameraMode::from_name(m).ok_or_else(|| {
            anyhow!(
                "{}: `{m}`: expected `projected` or `rendered`",
                at("cameras.mode")
            )
        })?),
    };
    if let Some(d) = args.duration
        && !(d.is_finite() && d > 0.0 && d <= 86_400.0)
    {
        bail!("--duration {d}: expected a time in (0, 86400] s");
    }
    let episode = Episode::new(
        &scenario,
        EpisodeOptions {
            seed: cell.script.seed,
            duration_s: args.duration,
            camera,
            cameras: cell.cameras.source == CameraSource::Simulated,
            skeleton: cell.skeleton.source == SkeletonSourceKind::Simulated,
            ..EpisodeOptions::default()
        },
    )
    .map_err(|e| match e {
        EpisodeError::Urdf { .. } | EpisodeError::Robot(_) if !tx90 => {
            anyhow!("{}: {e}", at("robot.model"))
        }
        _ => anyhow!(
            "{}: scenario `{}`: {e}",
            at("script.scenario"),
            scenario.name
        ),
    })?;

    let live = live_sensors(&cell, cell_dir.as_deref(), &scenario, &at)?;
    let r = &cell.robot;
    if !(r.connect_timeout_s.is_finite() && (0.0..=600.0).contains(&r.connect_timeout_s)) {
        bail!(
            "{}: {}: expected 0 to 600 s",
            at("robot.connect_timeout_s"),
            r.connect_timeout_s
        );
    }
    let link = RobotLink::start(
        LinkConfig {
            host: r.host.clone(),
            motion_port: r.motion_port,
            state_port: r.state_port,
            stream_rate_hz: r.stream_rate_hz,
            command_timeout_s: r.command_timeout_s,
            ..LinkConfig::default()
        },
        LinkJoints::of(episode.model()),
        Instant::now(),
    )
    .map_err(|e| anyhow!("{}: {e}", at("[robot]")))?;
    let link = Arc::new(link);
    let (arm, stats) = LinkArm::connect(link.clone(), r.connect_timeout_s).map_err(|why| {
        anyhow!(
            "no joint state from the robot at {}:{} (state) / {} (motion) within {} s: {why:?}",
            r.host,
            r.state_port,
            r.motion_port,
            r.connect_timeout_s
        )
    })?;
    let epoch = arm.epoch();
    let mut episode = episode.with_arm(Box::new(arm));
    // The live sensors start on the episode's clock; a source that does not open stops `run`
    // here, before the first command.
    let mut feed_reports = Vec::new();
    if let Some(config) = live.cameras {
        let source = if config.files { "files" } else { "devices" };
        let feed =
            feeds::camera_feed(config, epoch).map_err(|e| anyhow!("{}: {e}", at("[cameras]")))?;
        feed_reports.push(("cameras", source, feed.counters(), feed.error()));
        episode = episode.with_camera_feed(Box::new(feed));
    }
    if let Some((source, latency_s)) = live.skeleton {
        let name = match source {
            feeds::SkeletonSource::Udp(_) => "udp",
            feeds::SkeletonSource::File(_) => "file",
        };
        let feed = feeds::skeleton_feed(source, latency_s, epoch)
            .map_err(|e| anyhow!("{}: {e}", at("[skeleton]")))?;
        feed_reports.push(("skeleton", name, feed.counters(), feed.error()));
        episode = episode.with_skeleton_feed(Box::new(feed));
    }
    let out = args
        .out
        .clone()
        .unwrap_or_else(|| PathBuf::from("runs").join(&name));
    let interrupt = termination_flag()?;
    let live_server = live_addr.map(simulate::start_live).transpose()?;
    let played = simulate::play(
        &mut episode,
        &Play {
            out: &out,
            force: args.force,
            quiet: args.quiet,
            no_log: false,
            image_rate: 5.0,
            interrupt,
            command: "run",
            wall_clock: true,
            live: live_server.as_ref(),
            pace: None,
        },
    );
    if let Some(live) = live_server {
        live.stop();
    }
    // However the run ended: stop the stream, wait for the arm to stand still (bounded).
    let standstill = stop_and_wait(&link, 2.0);
    let worker = episode.calibration_worker();
    drop(episode);
    let counters = link.counters();
    let played = played?;
    let stats = stats
        .lock()
        .unwrap_or_else(std::sync::PoisonError::into_inner)
        .clone();
    let mut json = serde_json::to_value(&played.summary)?;
    add_link_figures(&mut json, &stats, &counters, standstill);
    add_worker_figures(&mut json, &worker);
    if let (Some(q), Some(timing)) = (
        played.log_queue,
        json.get_mut("timing").and_then(|t| t.as_object_mut()),
    ) {
        timing.insert("log_backlog_max".into(), json!(q.backlog_max));
        timing.insert("log_waits".into(), json!(q.waits));
    }
    for (sensor, source, counters, error) in &feed_reports {
        let mut v = counters.json(source);
        let error = error
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner)
            .clone();
        if let Some(e) = &error {
            eprintln!("warning: the {sensor} stopped during the run: {e}");
            v["error"] = json!(e);
        }
        json[*sensor] = v;
    }
    simulate::finish_outputs(&played, json, &out, args.quiet)?;
    if !args.quiet {
        print_link(&stats, &counters, standstill);
        for (sensor, source, c, _) in &feed_reports {
            let n = |x: &std::sync::atomic::AtomicU64| x.load(Ordering::Relaxed);
            out!(
                "  {:<46} {} ({} pairs) / {} / {}",
                format!("{sensor} ({source}): delivered / dropped / refused"),
                n(&c.delivered),
                n(&c.pairs),
                n(&c.dropped),
                n(&c.refused) + n(&c.refused_clock)
            );
        }
        out!(
            "  {:<46} {} / {} / {} ({} ticks late)",
            "calibration jobs / applied / stale",
            worker.jobs,
            worker.applied,
            worker.stale,
            worker.late_ticks
        );
        simulate::print_outputs(&out, false, &played.plots);
    }
    Ok(played
        .outcome
        .with_verdict("run", &played.summary, &played.info))
}

/// STOP_TRAJECTORY, then wait until the reported joints stop changing (less than 0.1 mrad in
/// 100 ms) or `limit_s` passes; whether the arm stood still.
fn stop_and_wait(link: &RobotLink, limit_s: f64) -> bool {
    link.stop();
    let until = Instant::now() + Duration::from_secs_f64(limit_s);
    let mut q = [0.0; 10];
    let mut prev: Option<[f64; 10]> = None;
    while Instant::now() < until {
        std::thread::sleep(Duration::from_millis(100));
        if link.joints(link.now_s(), &mut q).is_none() {
            continue;
        }
        if let Some(p) = prev
            && p.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-4)
        {
            return true;
        }
        prev = Some(q);
    }
    false
}

fn add_link_figures(
    json: &mut serde_json::Value,
    stats: &LoopStats,
    c: &LinkCounters,
    standstill: bool,
) {
    if let Some(timing) = json.get_mut("timing").and_then(|t| t.as_object_mut()) {
        timing.insert(
            "loop_period_p50_us".into(),
            json!(stats.period.quantile(0.5) * 1e6),
        );
        timing.insert(
            "loop_period_p99_us".into(),
            json!(stats.period.quantile(0.99) * 1e6),
        );
        timing.insert("loop_period_max_us".into(), json!(stats.period.max() * 1e6));
        timing.insert(
            "loop_lateness_p99_us".into(),
            json!(stats.lateness.quantile(0.99) * 1e6),
        );
        timing.insert("deadline_misses".into(), json!(stats.deadline_misses));
        timing.insert("overrun_halts".into(), json!(stats.overrun_halts));
    }
    if let Some(obj) = json.as_object_mut() {
        obj.insert(
            "link".into(),
            json!({
                "points_sent": c.points_sent,
                "stops_sent": c.stops_sent,
                "replies_success": c.replies_success,
                "replies_failure": c.replies_failure,
                "state_messages": c.state_messages,
                "status_messages": c.status_messages,
                "motion_reconnects": c.motion_reconnects,
                "state_reconnects": c.state_reconnects,
                "decode_errors": c.decode_errors,
                "feedback_faults": c.feedback_faults,
                "state_age_p50_ms": stats.state_age.quantile(0.5) * 1e3,
                "state_age_p99_ms": stats.state_age.quantile(0.99) * 1e3,
                "halted_ticks": stats.halted_ticks,
                "standstill_at_end": standstill,
            }),
        );
    }
}

/// The calibration worker's counters, in `timing` (they depend on the machine's load).
fn add_worker_figures(json: &mut serde_json::Value, w: &WorkerStats) {
    if let Some(timing) = json.get_mut("timing").and_then(|t| t.as_object_mut()) {
        timing.insert("calibration_jobs".into(), json!(w.jobs));
        timing.insert("calibration_jobs_applied".into(), json!(w.applied));
        timing.insert("calibration_jobs_stale".into(), json!(w.stale));
        timing.insert("calibration_jobs_late_ticks".into(), json!(w.late_ticks));
    }
}

fn print_link(stats: &LoopStats, c: &LinkCounters, standstill: bool) {
    let row = |k: &str, v: String| out!("  {k:<46} {v}");
    out!("robot link");
    row(
        "loop period p50 / p99 / max",
        format!(
            "{:.0} / {:.0} / {:.0} us",
            stats.period.quantile(0.5) * 1e6,
            stats.period.quantile(0.99) * 1e6,
            stats.period.max() * 1e6
        ),
    );
    row(
        "deadline misses (> 1 ms late)",
        stats.deadline_misses.to_string(),
    );
    row(
        "points sent / refused (FAILURE)",
        format!("{} / {}", c.points_sent, c.replies_failure),
    );
    row(
        "state messages, age p99",
        format!(
            "{} ({:.1} ms)",
            c.state_messages,
            stats.state_age.quantile(0.99) * 1e3
        ),
    );
    row(
        "reconnects motion / state",
        format!("{} / {}", c.motion_reconnects, c.state_reconnects),
    );
    row("ticks halted", stats.halted_ticks.to_string());
    row(
        "arm at standstill at the end",
        if standstill {
            "yes"
        } else {
            "NO (still moving after 2 s)"
        }
        .to_string(),
    );
}
